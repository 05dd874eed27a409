#include "control/potential_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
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

}  // namespace
}  // namespace firetrack::control
