#include "control/potential_field.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/rng.hpp"

namespace firetrack::control {
namespace {

using core::Vec3;

// Gains with only the pair starting at 0-based coefficient index `pair` set.
core::Gains OnlyPair(int pair, double ca, double ea, double cb, double eb) {
  core::Gains g;
  g.c[pair] = ca;
  g.e[pair] = ea;
  g.c[pair + 1] = cb;
  g.e[pair + 1] = eb;
  return g;
}

const core::Aoi kAoi{};

TEST(PotentialFieldTest, NeighbourDistanceTermAttractsWithPositiveMagnitude) {
  // c1 d^e1 - c2 d^e2 at d = 100: 2 * 100^0.5 - 3 * 100^-1 = 20 - 0.03 = 19.97 towards j.
  PotentialField pf({}, OnlyPair(0, 2.0, 0.5, 3.0, -1.0));
  const std::vector<Vec3> nbr = {Vec3(160, 280, 120)};  // 60, 80 away: d = 100
  const std::vector<double> nI = {0.0};
  PotentialFieldInput in;
  in.p_WB = Vec3(100, 200, 120);
  in.neighbour_p_WB = nbr;
  in.neighbour_nI = nI;
  const Vec3 f = pf.Resultant(in);
  EXPECT_NEAR(f.x(), 19.97 * 0.6, 1e-12);
  EXPECT_NEAR(f.y(), 19.97 * 0.8, 1e-12);
  EXPECT_NEAR(f.z(), 0.0, 1e-12);  // c9 = c10 = 0
}

TEST(PotentialFieldTest, NeighbourDistanceTermRepelsWhenTheSecondCoefficientDominates) {
  PotentialField pf({}, OnlyPair(0, 0.0, 0.0, 50.0, 1.0));  // -50 d: repulsion
  const std::vector<Vec3> nbr = {Vec3(103, 200, 100)};
  const std::vector<double> nI = {5.0};
  PotentialFieldInput in;
  in.p_WB = Vec3(100, 200, 100);
  in.neighbour_p_WB = nbr;
  in.neighbour_nI = nI;
  const Vec3 f = pf.Resultant(in);
  EXPECT_NEAR(f.x(), -150.0, 1e-9);  // away from j (which lies at +x)
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
}

TEST(PotentialFieldTest, NeighbourIntensityTermUsesTheNeighboursCoveredIntensity) {
  // (c3 nI^e3 - c4 nI^e4) u: (4 * 25^0.5 - 1 * 25^1) = -5 -> repelled from j at -y.
  PotentialField pf({}, OnlyPair(2, 4.0, 0.5, 1.0, 1.0));
  const std::vector<Vec3> nbr = {Vec3(500, 300, 100)};
  const std::vector<double> nI = {25.0};
  PotentialFieldInput in;
  in.p_WB = Vec3(500, 500, 100);
  in.neighbour_p_WB = nbr;
  in.neighbour_nI = nI;
  const Vec3 f = pf.Resultant(in);
  EXPECT_NEAR(f.x(), 0.0, 1e-12);
  EXPECT_NEAR(f.y(), 5.0, 1e-12);
}

TEST(PotentialFieldTest, BoundaryDistanceTermSumsOverTheTargets) {
  // c5 d^1: two targets at +x 30 m and +y 40 m give (0.1 * 30, 0.1 * 40).
  PotentialField pf({}, OnlyPair(4, 0.1, 1.0, 0.0, 0.0));
  const std::vector<core::BoundaryPoint> targets = {{130.0f, 100.0f, 7.0}, {100.0f, 140.0f, 9.0}};
  PotentialFieldInput in;
  in.p_WB = Vec3(100, 100, 100);
  in.targets = targets;
  Vec3 f = pf.Resultant(in);
  EXPECT_NEAR(f.x(), 3.0, 1e-12);
  EXPECT_NEAR(f.y(), 4.0, 1e-12);
  // With a weight (centroid mode) the same targets pull m times as hard.
  in.target_weight = 5.0;
  f = pf.Resultant(in);
  EXPECT_NEAR(f.x(), 15.0, 1e-12);
  EXPECT_NEAR(f.y(), 20.0, 1e-12);
}

TEST(PotentialFieldTest, BoundaryIntensityTermPullsTowardsStrongPoints) {
  // (c7 fI^e7 - c8 fI^e8) = 2 * 16^0.5 - 0 = 8 towards the point at -x.
  PotentialField pf({}, OnlyPair(6, 2.0, 0.5, 0.0, 0.0));
  const std::vector<core::BoundaryPoint> targets = {{50.0f, 100.0f, 16.0}};
  PotentialFieldInput in;
  in.p_WB = Vec3(100, 100, 100);
  in.targets = targets;
  const Vec3 f = pf.Resultant(in);
  EXPECT_NEAR(f.x(), -8.0, 1e-12);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
}

TEST(PotentialFieldTest, AltitudeTermActsAlongZ) {
  // c9 h^e9 - c10 h^e10 at h = 120: 1e4 / 120 - 0.5 = 82.8333...
  PotentialField pf({}, OnlyPair(8, 1e4, -1.0, 0.5, 0.0));
  PotentialFieldInput in;
  in.p_WB = Vec3(100, 100, 120);
  const Vec3 f = pf.Resultant(in);
  EXPECT_NEAR(f.z(), 1e4 / 120.0 - 0.5, 1e-12);
  EXPECT_EQ(f.x(), 0.0);
  EXPECT_EQ(f.y(), 0.0);
}

TEST(PotentialFieldTest, DistancesClampAtOneMetreAndCoincidentObjectsHaveNoDirection) {
  // c6 d^-2 repulsion: at d = 0.25 the magnitude uses d = 1.
  PotentialField pf({}, OnlyPair(4, 0.0, 0.0, 10.0, -2.0));
  std::vector<core::BoundaryPoint> targets = {{100.25f, 100.0f, 1.0}};
  PotentialFieldInput in;
  in.p_WB = Vec3(100, 100, 100);
  in.targets = targets;
  Vec3 f = pf.Resultant(in);
  EXPECT_NEAR(f.x(), -10.0, 1e-9);
  targets[0] = {100.0f, 100.0f, 1.0};
  f = pf.Resultant(in);
  EXPECT_EQ(f, Vec3::Zero());
}

TEST(PotentialFieldTest, SetpointSaturatesSpeedAndClimbRate) {
  PotentialField pf({}, core::Gains{});
  const Vec3 v = pf.Setpoint(Vec3(300, 400, 50), Vec3(1000, 1000, 120), kAoi, 1.0);
  EXPECT_NEAR(v.head<2>().norm(), 5.0, 1e-12);
  EXPECT_NEAR(v.x() / v.y(), 0.75, 1e-12);  // direction kept
  EXPECT_NEAR(v.z(), 2.0, 1e-12);
  const Vec3 w = pf.Setpoint(Vec3(1, -2, -50), Vec3(1000, 1000, 120), kAoi, 1.0);
  EXPECT_NEAR(w.x(), 1.0, 1e-12);
  EXPECT_NEAR(w.y(), -2.0, 1e-12);
  EXPECT_NEAR(w.z(), -2.0, 1e-12);
}

TEST(PotentialFieldTest, SetpointKeepsTheUavInsideTheAltitudeBandAndTheAoi) {
  PotentialField pf({}, core::Gains{});
  // 1 m below the ceiling, asked to climb at 2 m/s: only 1 m/s is left.
  EXPECT_NEAR(pf.Setpoint(Vec3(0, 0, 9), Vec3(500, 500, 149), kAoi, 1.0).z(), 1.0, 1e-12);
  EXPECT_NEAR(pf.Setpoint(Vec3(0, 0, -9), Vec3(500, 500, 100.5), kAoi, 1.0).z(), -0.5, 1e-12);
  // 2 m from the east edge, asked for 5 m/s east.
  const Vec3 v = pf.Setpoint(Vec3(10, 0, 0), Vec3(1998, 500, 120), kAoi, 1.0);
  EXPECT_NEAR(v.x(), 2.0, 1e-12);
  const Vec3 w = pf.Setpoint(Vec3(0, -10, 0), Vec3(500, 1, 120), kAoi, 1.0);
  EXPECT_NEAR(w.y(), -1.0, 1e-12);
}

// A rigid body a gust carried out of the box: the AOI clamp alone asks for (x - limit) / dt
// (300 m/s here); saturated again, the setpoint returns at the speed limit, inwards.
TEST(PotentialFieldTest, AUavFarOutsideTheAoiReturnsAtTheSpeedLimit) {
  PotentialField pf({}, core::Gains{});
  const double dts[] = {1.0, 0.5};
  const Vec3 resultants[] = {Vec3::Zero(), Vec3(-50, 30, 0), Vec3(40, 0, 0), Vec3(0.5, -0.25, 0)};
  struct Case {
    Vec3 p_WB;
    double inward_x, inward_y;  // sign of the component that points back inside, 0: free
  };
  const Case cases[] = {{Vec3(-300, 1000, 120), 1, 0},   {Vec3(2300, 1000, 120), -1, 0},
                        {Vec3(1000, -300, 120), 0, 1},   {Vec3(1000, 2300, 120), 0, -1},
                        {Vec3(-300, -300, 120), 1, 1},   {Vec3(2300, 2300, 120), -1, -1}};
  for (double dt : dts) {
    for (const Vec3& f : resultants) {
      for (const Case& c : cases) {
        const Vec3 v = pf.Setpoint(f, c.p_WB, kAoi, dt);
        const double speed = v.head<2>().norm();
        EXPECT_LE(speed, 5.0 + 1e-12) << c.p_WB.transpose() << " dt " << dt;
        EXPECT_GE(speed, 5.0 - 1e-12) << c.p_WB.transpose() << " dt " << dt;  // at the limit
        // Back inside along every axis it is out on.
        EXPECT_TRUE(c.inward_x == 0 || c.inward_x * v.x() > 0.0) << c.p_WB.transpose() << ": " << v.transpose();
        EXPECT_TRUE(c.inward_y == 0 || c.inward_y * v.y() > 0.0) << c.p_WB.transpose() << ": " << v.transpose();
        EXPECT_LE(std::abs(v.z()), 2.0 + 1e-12);
      }
    }
  }
  // x = -300 m, asked for (-50, 30): the first saturation gives (-5 * 5/sqrt(34),
  // 3 * 5/sqrt(34)); the AOI clamp lifts v_x to 300 m/s; the second saturation scales
  // (300, 15/sqrt(34)) back to 5 m/s.
  const Vec3 v = pf.Setpoint(Vec3(-50, 30, 0), Vec3(-300, 1000, 120), kAoi, 1.0);
  const double vy = 15.0 / std::sqrt(34.0);
  const double scale = 5.0 / std::hypot(300.0, vy);
  EXPECT_NEAR(v.x(), 300.0 * scale, 1e-12);
  EXPECT_NEAR(v.y(), vy * scale, 1e-12);
}

TEST(PotentialFieldTest, AUavFarAboveOrBelowTheAltitudeBandReturnsAtTheClimbLimit) {
  PotentialField pf({}, core::Gains{});
  for (double dt : {1.0, 0.5}) {
    // 250 m above the ceiling, even asked to climb: the band clamp alone says -250 m/s.
    Vec3 v = pf.Setpoint(Vec3(3, -4, 9), Vec3(1000, 1000, 400), kAoi, dt);
    EXPECT_NEAR(v.z(), -2.0, 1e-12);
    EXPECT_NEAR(v.x(), 3.0, 1e-12);  // horizontally inside: untouched
    EXPECT_NEAR(v.y(), -4.0, 1e-12);
    // 80 m below the floor, asked to descend.
    v = pf.Setpoint(Vec3(0, 0, -9), Vec3(1000, 1000, 20), kAoi, dt);
    EXPECT_NEAR(v.z(), 2.0, 1e-12);
    // Both: beyond a corner and below the floor.
    v = pf.Setpoint(Vec3(-9, 9, -9), Vec3(2300, -300, 20), kAoi, dt);
    EXPECT_NEAR(v.z(), 2.0, 1e-12);
    EXPECT_LE(v.head<2>().norm(), 5.0 + 1e-12);
    EXPECT_LT(v.x(), 0.0);
    EXPECT_GT(v.y(), 0.0);
  }
}

// The clamp-only setpoint of 12a003b (before the second saturation), kept here as the
// reference that the kinematic bits are measured against.
Vec3 ClampOnlySetpoint(const PotentialFieldParams& c, const Vec3& f, const Vec3& p, const core::Aoi& aoi,
                       double dt) {
  core::Vec2 v = f.head<2>();
  const double speed = v.norm();
  if (speed > c.max_speed_mps) v *= c.max_speed_mps / speed;
  double vz = std::clamp(f.z(), -c.max_climb_rate_mps, c.max_climb_rate_mps);
  vz = std::clamp(vz, (c.min_altitude_m - p.z()) / dt, (c.max_altitude_m - p.z()) / dt);
  v.x() = std::clamp(v.x(), -p.x() / dt, (aoi.size_x_m - p.x()) / dt);
  v.y() = std::clamp(v.y(), -p.y() / dt, (aoi.size_y_m - p.y()) / dt);
  return {v.x(), v.y(), vz};
}

TEST(PotentialFieldTest, InsideTheBoxTheSecondSaturationChangesNoBit) {
  PotentialField pf({}, core::Gains{});
  // Inside the limits: the resultant itself, bit for bit.
  EXPECT_EQ(pf.Setpoint(Vec3(1.5, -2.25, 0.75), Vec3(1000, 1000, 120), kAoi, 1.0), Vec3(1.5, -2.25, 0.75));
  EXPECT_EQ(pf.Setpoint(Vec3(-3, 4, -2), Vec3(0, 2000, 150), kAoi, 1.0), Vec3(0, 0, -2));  // on a corner
  // Saturated (whose norm may come out one ulp above 5) and clamped at the edges: the same
  // bits as the clamp alone, for positions on, near and inside the edges of box and band.
  core::Rng rng(77);
  const double xs[] = {0.0, 1e-300, 0.3, 2.0, 1000.0, 1998.0, 1999.7, 2000.0};
  const double zs[] = {100.0, 100.3, 125.0, 149.9, 150.0};
  int saturated = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double scale = trial % 3 == 0 ? 3.0 : 50.0;
    const Vec3 f(rng.Uniform(-scale, scale), rng.Uniform(-scale, scale), rng.Uniform(-5.0, 5.0));
    const Vec3 p(trial % 4 == 0 ? rng.Uniform(0.0, 2000.0) : xs[trial % 8],
                 trial % 5 == 0 ? rng.Uniform(0.0, 2000.0) : xs[(trial / 8) % 8], zs[trial % 5]);
    const double dt = trial % 2 ? 1.0 : 0.3;
    const Vec3 expected = ClampOnlySetpoint(pf.params(), f, p, kAoi, dt);
    const Vec3 v = pf.Setpoint(f, p, kAoi, dt);
    ASSERT_EQ(v.x(), expected.x()) << "trial " << trial;
    ASSERT_EQ(v.y(), expected.y()) << "trial " << trial;
    ASSERT_EQ(v.z(), expected.z()) << "trial " << trial;
    saturated += expected.head<2>().norm() > 5.0 ? 1 : 0;
  }
  // The trials include setpoints whose recomputed norm exceeds 5 by rounding: rescaling
  // those again would change their bits.
  EXPECT_GT(saturated, 100);
}

TEST(PotentialFieldTest, RejectsGainsOutsideTheBounds) {
  core::Gains g;
  g.c[3] = 500001.0;
  EXPECT_THROW(PotentialField({}, g), std::invalid_argument);
  g.c[3] = 0.0;
  g.e[7] = -2.5;
  EXPECT_THROW(PotentialField({}, g), std::invalid_argument);
  g.e[7] = std::nan("");
  EXPECT_THROW(PotentialField({}, g), std::invalid_argument);
}

// Random gains at and inside the bounds, exponents at -2 and 2, distances near zero and far:
// the resultant stays finite and the setpoint within its limits.
TEST(PotentialFieldTest, NoNanOrInfForAnyGainsInsideTheBounds) {
  core::Rng rng(2024);
  const double distances[] = {0.0, 1e-12, 1e-9, 1e-6, 0.5, 1.0, 3.0, 299.9, 300.0, 2828.0};
  for (int trial = 0; trial < 2000; ++trial) {
    core::Gains g;
    for (int i = 0; i < core::kGainPairs; ++i) {
      const double r = rng.Uniform01();
      g.c[i] = r < 0.2 ? core::kCoefficientBound : r < 0.4 ? -core::kCoefficientBound
                                                           : rng.Uniform(-5e5, 5e5);
      const double s = rng.Uniform01();
      g.e[i] = s < 0.25 ? 2.0 : s < 0.5 ? -2.0 : rng.Uniform(-2.0, 2.0);
    }
    PotentialField pf({}, g);
    const double d = distances[trial % 10];
    const Vec3 p(1000, 1000, rng.Uniform(100.0, 150.0));
    const std::vector<Vec3> nbr = {p + Vec3(d, 0, 0), p + Vec3(0, -d, 3)};
    const std::vector<double> nI = {0.0, rng.Uniform(0.0, 1e6)};
    const std::vector<core::BoundaryPoint> targets = {
        {static_cast<float>(p.x() + d), static_cast<float>(p.y()), 1e-9},
        {static_cast<float>(p.x()), static_cast<float>(p.y() + 2 * d), rng.Uniform(1.0, 1e5)}};
    PotentialFieldInput in;
    in.p_WB = p;
    in.neighbour_p_WB = nbr;
    in.neighbour_nI = nI;
    in.targets = targets;
    in.target_weight = (trial % 2) ? 5.0 : 1.0;
    const Vec3 f = pf.Resultant(in);
    ASSERT_TRUE(f.allFinite()) << "trial " << trial;
    const Vec3 v = pf.Setpoint(f, p, kAoi, 1.0);
    ASSERT_TRUE(v.allFinite());
    EXPECT_LE(v.head<2>().norm(), 5.0 + 1e-9);
    EXPECT_LE(std::abs(v.z()), 2.0 + 1e-9);
  }
}

// Random gains inside the bounds (every pair active), a UAV and 0..12 neighbours, some at
// the same horizontal position (no direction) or closer than min_distance_m: the resultant
// from magnitudes computed once per pair and per neighbour, as a fleet shares them, equals
// the one computed from the positions and nI, bit for bit.
TEST(PotentialFieldTest, GivenNeighbourMagnitudesGiveTheSameBitsAsComputedOnes) {
  core::Rng rng(77);
  for (int trial = 0; trial < 500; ++trial) {
    core::Gains g;
    for (int i = 0; i < core::kGainPairs; ++i) {
      g.c[i] = rng.Uniform(-5e5, 5e5);
      g.e[i] = rng.Uniform(-2.0, 2.0);
    }
    if (trial % 5 == 0) g.c[2] = g.c[3] = 0.0;  // PF_nI unused
    if (trial % 7 == 0) g.c[0] = g.c[1] = 0.0;  // PF_nd unused
    PotentialField pf({}, g);
    const Vec3 p(rng.Uniform(0, 2000), rng.Uniform(0, 2000), rng.Uniform(100, 150));
    std::vector<Vec3> nbr;
    std::vector<double> nI, nd_magnitude, nI_magnitude;
    for (int j = 0; j < trial % 13; ++j) {
      const double r = j % 4 == 0 ? 0.0 : j % 4 == 1 ? rng.Uniform(0.0, 1.0) : rng.Uniform(0.0, 300.0);
      const double a = rng.Uniform(0.0, 6.283185307179586);
      nbr.push_back(p + Vec3(r * std::cos(a), r * std::sin(a), rng.Uniform(-50, 50)));
      nI.push_back(j % 3 == 0 ? 0.0 : rng.Uniform(0.0, 1e6));
      // As the other UAV computes them: from its side of the pair.
      nd_magnitude.push_back(pf.NeighbourDistanceMagnitude(nbr.back(), p));
      nI_magnitude.push_back(pf.NeighbourIntensityMagnitude(nI.back()));
      ASSERT_EQ(nd_magnitude.back(), pf.NeighbourDistanceMagnitude(p, nbr.back())) << "symmetric, trial " << trial;
    }
    PotentialFieldInput in;
    in.p_WB = p;
    in.neighbour_p_WB = nbr;
    in.neighbour_nI = nI;
    const Vec3 computed = pf.Resultant(in);
    in.neighbour_nd_magnitude = nd_magnitude;
    in.neighbour_nI_magnitude = nI_magnitude;
    const Vec3 given = pf.Resultant(in);
    ASSERT_EQ(given.x(), computed.x()) << "trial " << trial;
    ASSERT_EQ(given.y(), computed.y()) << "trial " << trial;
    ASSERT_EQ(given.z(), computed.z()) << "trial " << trial;
  }
}

TEST(PotentialFieldTest, NeighbourMagnitudesAreTheTermsMagnitudesAndAMiscountedSpanIsRefused) {
  // c1 d^e1 - c2 d^e2 at d = 100: 2 * 100^0.5 - 3 * 100^-1 = 19.97; below 1 m clamped to 1:
  // 2 - 3 = -1; c3 nI^e3 - c4 nI^e4 at nI = 25: 4 * 5 - 25 = -5, below 1e-3 clamped.
  core::Gains g = OnlyPair(0, 2.0, 0.5, 3.0, -1.0);
  g.c[2] = 4.0;
  g.e[2] = 0.5;
  g.c[3] = 1.0;
  g.e[3] = 1.0;
  PotentialField pf({}, g);
  EXPECT_NEAR(pf.NeighbourDistanceMagnitude(Vec3(100, 200, 120), Vec3(160, 280, 100)), 19.97, 1e-12);
  EXPECT_NEAR(pf.NeighbourDistanceMagnitude(Vec3(100, 200, 120), Vec3(100.3, 200.4, 100)), -1.0, 1e-12);
  EXPECT_EQ(pf.NeighbourDistanceMagnitude(Vec3(100, 200, 120), Vec3(100, 200, 150)), 0.0);  // no direction
  EXPECT_NEAR(pf.NeighbourIntensityMagnitude(25.0), -5.0, 1e-12);
  EXPECT_NEAR(pf.NeighbourIntensityMagnitude(0.0), 4.0 * std::sqrt(1e-3) - 1e-3, 1e-15);
  EXPECT_EQ(PotentialField({}, OnlyPair(4, 1.0, 1.0, 0.0, 0.0)).NeighbourIntensityMagnitude(25.0), 0.0);
  const std::vector<Vec3> nbr = {Vec3(160, 280, 120), Vec3(0, 0, 100)};
  const std::vector<double> nI = {1.0, 2.0}, one = {19.97};
  PotentialFieldInput in;
  in.p_WB = Vec3(100, 200, 120);
  in.neighbour_p_WB = nbr;
  in.neighbour_nI = nI;
  in.neighbour_nd_magnitude = one;
  EXPECT_THROW(pf.Resultant(in), std::invalid_argument);
  in.neighbour_nd_magnitude = {};
  in.neighbour_nI_magnitude = one;
  EXPECT_THROW(pf.Resultant(in), std::invalid_argument);
}

// Every term active, with the exponents of shipped and evolved gains, around a UAV with
// three neighbours and five boundary points.
core::Gains AllTerms() {
  core::Gains g;
  g.c = {3.0, 28169.7, 0.7, 0.4, 0.5, 2.0, 0.3, 0.9, 1e4, 5.0};
  g.e = {0.5, -1.07, 0.6, 1.2, 1.0, -0.4, 0.8, 1.1, 1.0, 1.5};
  return g;
}

TEST(PotentialFieldTest, JacobianMatchesCentralDifferencesOfTheResultant) {
  // The analytic derivative against a second method: central differences of Resultant with
  // the neighbours and targets held, h = 1e-4 m (truncation ~h^2 times the third
  // derivative, rounding ~1e-16 |F| / h: both below 1e-6 of the entries' scale here).
  PotentialField pf({}, AllTerms());
  const std::vector<Vec3> nbr = {Vec3(820, 640, 140), Vec3(610, 900, 150), Vec3(760, 720, 130)};
  const std::vector<double> nI = {12.0, 0.0, 3.5};
  const std::vector<core::BoundaryPoint> targets = {
      {700.0f, 610.0f, 4.0}, {705.0f, 640.0f, 9.0}, {690.0f, 660.0f, 0.5}, {720.0f, 590.0f, 2.0}, {680.0f, 700.0f, 7.0}};
  PotentialFieldInput in;
  in.p_WB = Vec3(742.3, 655.1, 131.0);
  in.neighbour_p_WB = nbr;
  in.neighbour_nI = nI;
  in.targets = targets;
  const FieldJacobian j = pf.Jacobian(in);
  const double h = 1e-4;
  for (int axis = 0; axis < 3; ++axis) {
    PotentialFieldInput plus = in, minus = in;
    plus.p_WB[axis] += h;
    minus.p_WB[axis] -= h;
    const Vec3 fd = (pf.Resultant(plus) - pf.Resultant(minus)) / (2 * h);
    if (axis < 2) {
      for (int row = 0; row < 2; ++row) {
        EXPECT_NEAR(j.xy(row, axis), fd[row], 1e-6 * (1.0 + std::abs(fd[row]))) << "row " << row << " axis " << axis;
      }
      EXPECT_NEAR(fd.z(), 0.0, 1e-9);  // F_z depends on the altitude only
    } else {
      EXPECT_NEAR(j.z, fd.z(), 1e-6 * (1.0 + std::abs(fd.z())));
      EXPECT_NEAR(fd.x(), 0.0, 1e-9);  // distances are horizontal
    }
  }
  EXPECT_NEAR(j.xy(0, 1), j.xy(1, 0), 1e-9 * j.xy.norm());  // central terms: a gradient field
}

TEST(PotentialFieldTest, JacobianKeepsOnlyTheBearingsTurnWhereTheDistanceIsClamped) {
  // Closer than min_distance_m (1 m) the magnitude is g(1), constant: only the bearing's
  // turn remains, -(g(1) / d)(I - u u^T); at d = 0.5 along +x that is diag(0, -2 g(1)).
  PotentialField pf({}, OnlyPair(4, 0.5, 2.0, 0.0, 0.0));  // g(d) = 0.5 d^2, g(1) = 0.5
  const std::vector<core::BoundaryPoint> targets = {{100.5f, 100.0f, 1.0}};
  PotentialFieldInput in;
  in.p_WB = Vec3(100, 100, 120);
  in.targets = targets;
  const FieldJacobian j = pf.Jacobian(in);
  EXPECT_NEAR(j.xy(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(j.xy(1, 1), -2.0 * 0.5 / 1.0, 1e-12);
  EXPECT_NEAR(j.xy(0, 1), 0.0, 1e-12);
}

TEST(PotentialFieldTest, ImplicitStepOfALinearAttractionIsTheBackwardEulerStep) {
  // F = -K (p - p_eq) with K = 2.5 (five points pulling with 0.5 d): backward Euler over
  // dt = 1 s moves to p_eq + (p - p_eq) / (1 + K dt), a step of F / 3.5; explicit Euler's
  // F overshoots p_eq by 1.5 (p - p_eq) (the paper's relay once saturated).
  PotentialField pf({}, OnlyPair(4, 0.5, 1.0, 0.0, 0.0));
  const std::vector<core::BoundaryPoint> targets(5, core::BoundaryPoint{300.0f, 400.0f, 1.0});
  PotentialFieldInput in;
  in.p_WB = Vec3(303, 396, 120);
  in.targets = targets;
  const Vec3 f = pf.Resultant(in);
  EXPECT_NEAR(f.x(), -7.5, 1e-12);
  EXPECT_NEAR(f.y(), 10.0, 1e-12);
  const Vec3 v = pf.ImplicitStep(f, pf.Jacobian(in), 1.0);
  EXPECT_NEAR(v.x(), -7.5 / 3.5, 1e-12);
  EXPECT_NEAR(v.y(), 10.0 / 3.5, 1e-12);
  EXPECT_EQ(v.z(), 0.0);
}

TEST(PotentialFieldTest, ImplicitStepLeavesRepellingDirectionsAsThePaperHasThem) {
  // Anisotropic: J = diag(-4, +3) (an attracting x, a repelling y): the step divides F_x by
  // 1 + 4 dt and keeps F_y; rotated by 30 degrees the same holds in the eigenbasis. The
  // altitude term's positive slope leaves F_z alone, a negative one divides it.
  PotentialField pf({}, core::Gains{});
  FieldJacobian j;
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  j.xy = r * Eigen::Vector2d(-4.0, 3.0).asDiagonal() * r.transpose();
  j.z = 2.0;
  const Vec3 f(2.0, -1.0, 1.5);
  const Vec3 v = pf.ImplicitStep(f, j, 0.5);
  const Eigen::Vector2d f_eig = r.transpose() * f.head<2>();
  const Eigen::Vector2d v_eig = r.transpose() * v.head<2>();
  EXPECT_NEAR(v_eig.x(), f_eig.x() / 3.0, 1e-12);
  EXPECT_NEAR(v_eig.y(), f_eig.y(), 1e-12);
  EXPECT_EQ(v.z(), 1.5);
  j.z = -6.0;
  EXPECT_NEAR(pf.ImplicitStep(f, j, 0.5).z(), 1.5 / 4.0, 1e-15);
  // A multiple of the identity (any basis is an eigenbasis).
  j.xy = -2.0 * Eigen::Matrix2d::Identity();
  const Vec3 w = pf.ImplicitStep(f, j, 1.0);
  EXPECT_NEAR(w.x(), 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(w.y(), -1.0 / 3.0, 1e-15);
}

TEST(PotentialFieldTest, ImplicitStepAtAWallHoldsTheBlockedAxisAndSolvesTheOther) {
  // A UAV on the AOI's x = 0 wall, pulled out of the box along -x and along +y, with
  // S = [[-2, 0.5], [0.5, -1]]: x can move only to the wall (v_x = 0 at x = 0), so y is the
  // 1-D backward Euler step of its own stiffness, v_y = F_y / (1 + 1 dt) = 1 at dt = 1 s
  // (the 2x2 step, (I - S)^-1 F = (-5, 4.5) / 5.75, would assume x moves by -0.87 m and give
  // y 0.78). Half a metre inside the wall the blocked axis goes to the wall, -0.5 m/s, and y
  // takes the coupling: (2 + 0.5 (-0.5)) / 2 = 0.875. Far inside the box, and in a corner,
  // the 2x2 step is kept.
  FieldJacobian j;
  j.xy << -2.0, 0.5, 0.5, -1.0;
  const Vec3 f(-3.0, 2.0, 0.0);
  const core::Aoi aoi;
  const Vec3 at_wall = PotentialField::ImplicitStep(f, j, 1.0, Vec3(0.0, 500.0, 120.0), aoi);
  EXPECT_EQ(at_wall.x(), 0.0);
  EXPECT_NEAR(at_wall.y(), 1.0, 1e-15);
  const Vec3 inside = PotentialField::ImplicitStep(f, j, 1.0, Vec3(0.5, 500.0, 120.0), aoi);
  EXPECT_EQ(inside.x(), -0.5);
  EXPECT_NEAR(inside.y(), 0.875, 1e-15);
  const Vec3 free = PotentialField::ImplicitStep(f, j, 1.0);
  EXPECT_NEAR(free.x(), -5.0 / 5.75, 1e-15);
  EXPECT_NEAR(free.y(), 4.5 / 5.75, 1e-15);
  const Vec3 far = PotentialField::ImplicitStep(f, j, 1.0, Vec3(500.0, 500.0, 120.0), aoi);
  EXPECT_EQ(far, free);
  const Vec3 corner = PotentialField::ImplicitStep(Vec3(-3.0, -2.0, 0.0), j, 1.0, Vec3(0.0, 0.0, 120.0), aoi);
  EXPECT_EQ(corner, PotentialField::ImplicitStep(Vec3(-3.0, -2.0, 0.0), j, 1.0));
}

}  // namespace
}  // namespace firetrack::control
