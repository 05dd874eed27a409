#include "energy/rotor_power.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace firetrack::energy {
namespace {

constexpr double kPi = std::numbers::pi;

// docs/design.md section 9's axial descent fit (Leishman / 1.15), in units of v_h.
double AxialFit(double x) {
  return 1.0 - 0.9783 * x - 1.1930 * x * x - 1.4939 * x * x * x - 0.5696 * x * x * x * x;
}

// Glauert's F(v) = v sqrt(V_t^2 + (V_n + v)^2), whose roots satisfy F = v_h^2.
double Glauert(double v, double V_n, double V_t) {
  return v * std::sqrt(V_t * V_t + (V_n + v) * (V_n + v));
}

// Glauert's largest root by a downward scan from -V_n + v_h and bisection: an oracle that
// shares nothing with the Newton solver.
double LargestRootByScan(double v_h, double V_n, double V_t) {
  const double top = -V_n + v_h;
  const int n = 200000;
  double hi = top;
  for (int i = 1; i <= n; ++i) {
    const double v = top * (1.0 - static_cast<double>(i) / n);
    if (Glauert(v, V_n, V_t) <= v_h * v_h) {
      double lo = v;
      for (int k = 0; k < 200; ++k) {
        const double mid = 0.5 * (lo + hi);
        (Glauert(mid, V_n, V_t) > v_h * v_h ? hi : lo) = mid;
      }
      return 0.5 * (lo + hi);
    }
    hi = v;
  }
  return 0.0;
}

double HoverThrust_n(const core::AirframeParams& a) { return a.mass_kg * core::kGravity / 4.0; }

double DiscArea_m2(const core::AirframeParams& a) {
  return kPi * a.rotor_radius_m * a.rotor_radius_m;
}

double HoverInducedVelocity_mps(const core::AirframeParams& a, double thrust_n) {
  return std::sqrt(thrust_n / (2.0 * a.air_density_kg_m3 * DiscArea_m2(a)));
}

// P0 = (delta / 8) rho s A U_tip^3 at rotor speed w.
double ProfilePowerAtZeroEdgewiseFlow_w(const RotorPowerParams& p, const core::AirframeParams& a,
                                        double w_rad_s) {
  const double u = w_rad_s * a.rotor_radius_m;
  return p.profile_drag_coefficient / 8.0 * a.air_density_kg_m3 * p.solidity * DiscArea_m2(a) *
         u * u * u;
}

// ---------------------------------------------------------------------------------------
// Induced velocity

TEST(InducedVelocityTest, ClimbMatchesAxialMomentumTheoryFromAnyStart) {
  // v_i = -v_c/2 + sqrt(v_c^2/4 + v_h^2) to 1e-9 v_h, cold or from poor guesses.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double v_h : {0.5, 4.1, 12.0}) {
    for (double v_c : {0.0, 0.1, 0.5, 1.0, 2.12, 5.0, 10.0, 30.0}) {
      const double expected = -0.5 * v_c + std::sqrt(0.25 * v_c * v_c + v_h * v_h);
      for (double guess : {0.0, -1.0, nan, 1e-6 * v_h, 0.999 * v_h, 50.0 * v_h}) {
        EXPECT_NEAR(InducedVelocity_mps(v_h, v_c, 0.0, guess), expected, 1e-9 * v_h)
            << "v_h " << v_h << " v_c " << v_c << " guess " << guess;
      }
    }
  }
}

TEST(InducedVelocityTest, SolvesGlauertsRelationInClimbAndForwardFlight) {
  // x >= 0: the residual of v_i sqrt(V_t^2 + (V_n + v_i)^2) = v_h^2 follows from
  // |dv| < 1e-9 v_h (F' <= 2 + 3 x + mu in units of v_h): within 1e-8 v_h^2 (1 + x + mu).
  const double v_h = 4.1;
  for (double x : {0.0, 0.05, 0.3, 1.0, 3.0}) {
    for (double mu : {0.0, 0.1, 0.5, 1.0, 2.0, 3.7}) {
      const double v = InducedVelocity_mps(v_h, x * v_h, mu * v_h, 0.0);
      EXPECT_GT(v, 0.0);
      EXPECT_LE(v, v_h);
      EXPECT_NEAR(Glauert(v, x * v_h, mu * v_h), v_h * v_h, 1e-8 * v_h * v_h * (1.0 + x + mu))
          << "x " << x << " mu " << mu;
    }
  }
}

TEST(InducedVelocityTest, FollowsTheAxialFitInDescentWithoutEdgewiseFlow) {
  // mu = 0: v_i = v_ax exactly (the blend weight is 1): the fit for -2 <= x < 0 (and on to
  // -2.0508, where it meets the windmill root), the windmill-brake root below; to 1e-9 v_h.
  const double v_h = 4.1;
  for (double x : {-1e-6, -0.1, -0.5, -0.75, -1.0, -1.5, -1.9, -2.0}) {
    EXPECT_NEAR(InducedVelocity_mps(v_h, x * v_h, 0.0, 0.0), v_h * AxialFit(x), 1e-9 * v_h) << x;
  }
  for (double x : {-2.06, -2.5, -4.0}) {
    const double windmill = -0.5 * x - std::sqrt(0.25 * x * x - 1.0);
    EXPECT_NEAR(InducedVelocity_mps(v_h, x * v_h, 0.0, 0.0), v_h * windmill, 1e-9 * v_h) << x;
  }
}

TEST(InducedVelocityTest, TakesGlauertsLargestRootOnceEdgewiseFlowReachesHoverInflow) {
  // mu >= 1: the blend weight is 0 and v_i = v_glauert, checked against an independent scan, to
  // 1e-7 v_h (the scan's bisection is exact; its grid only has to find the top crossing).
  const double v_h = 4.1;
  for (double x : {-0.2, -0.75, -1.5, -2.0, -3.0, -4.0}) {
    for (double mu : {1.0, 1.5, 2.0}) {
      const double v = InducedVelocity_mps(v_h, x * v_h, mu * v_h, 0.0);
      EXPECT_NEAR(v, LargestRootByScan(v_h, x * v_h, mu * v_h), 1e-7 * v_h)
          << "x " << x << " mu " << mu;
    }
  }
}

TEST(InducedVelocityTest, BlendsGlauertTowardsTheAxialFitBelowMuOne) {
  // v_i = v_glauert + (1 - mu) (v_ax - v_h (-x/2 + sqrt(x^2/4 + 1))), v_glauert from the independent
  // scan, including the multiple-root region below x = -1.76; to 1e-7 v_h.
  const double v_h = 4.1;
  for (double x : {-0.3, -1.0, -1.8, -2.5, -3.0}) {
    for (double mu : {0.1, 0.3, 0.6, 0.9}) {
      const double v_glauert = LargestRootByScan(v_h, x * v_h, mu * v_h) / v_h;
      const double v_ax = x >= -2.0 ? AxialFit(x) : -0.5 * x - std::sqrt(0.25 * x * x - 1.0);
      const double expected = v_glauert + (1.0 - mu) * (v_ax - (-0.5 * x + std::sqrt(0.25 * x * x + 1.0)));
      EXPECT_NEAR(InducedVelocity_mps(v_h, x * v_h, mu * v_h, 0.0), v_h * expected, 1e-7 * v_h)
          << "x " << x << " mu " << mu;
    }
  }
}

TEST(InducedVelocityTest, IsContinuousAcrossZeroNormalVelocityForEveryAdvanceRatio) {
  // DESIGN: continuous at V_n = 0 for every mu. V_n = +-1e-9 v_h: the same v_i to 1e-6 v_h
  // (the slope is about 1, so the two differ by ~2e-9 v_h).
  const double v_h = 4.1;
  for (int j = 0; j <= 200; ++j) {
    const double mu = 0.01 * j;
    const double above = InducedVelocity_mps(v_h, 1e-9 * v_h, mu * v_h, 0.0);
    const double below = InducedVelocity_mps(v_h, -1e-9 * v_h, mu * v_h, 0.0);
    EXPECT_NEAR(above, below, 1e-6 * v_h) << "mu " << mu;
    EXPECT_NEAR(InducedVelocity_mps(v_h, -1e-300, mu * v_h, 0.0),
                InducedVelocity_mps(v_h, 0.0, mu * v_h, 0.0), 1e-8 * v_h)
        << "mu " << mu;
  }
}

TEST(InducedVelocityTest, IsContinuousInNormalVelocityAboveTheMultipleRootRegion) {
  // For x in [-1.7, 3] Glauert's largest root has no fold, so v_i has no jump: on a 5e-4 grid
  // in x, neighbours differ by less than 0.01 v_h (the steepest slope there is 8.1 v_h per
  // unit x, at x = -1.7, mu = 0.66, where the fold below begins to show).
  const double v_h = 4.1;
  for (int j = 0; j <= 40; ++j) {
    const double mu = 0.05 * j;
    double previous = InducedVelocity_mps(v_h, -1.7 * v_h, mu * v_h, 0.0);
    for (int i = 1; i <= 9400; ++i) {
      const double x = -1.7 + 5e-4 * i;
      const double v = InducedVelocity_mps(v_h, x * v_h, mu * v_h, 0.0);
      ASSERT_LT(std::abs(v - previous), 0.01 * v_h) << "x " << x << " mu " << mu;
      previous = v;
    }
  }
}

TEST(InducedVelocityTest, IsContinuousAtMinusTwoWhereTheAxialFitIsBlendedOut) {
  // mu >= 1: v_ax does not enter, so the switch from the fit to the windmill root at x = -2
  // leaves v_i continuous: x = -2 -+ 1e-9 within 1e-6 v_h.
  const double v_h = 4.1;
  for (double mu : {1.0, 1.25, 1.5, 2.0}) {
    const double at = InducedVelocity_mps(v_h, -2.0 * v_h, mu * v_h, 0.0);
    const double below = InducedVelocity_mps(v_h, (-2.0 - 1e-9) * v_h, mu * v_h, 0.0);
    EXPECT_NEAR(at, below, 1e-6 * v_h) << "mu " << mu;
  }
}

TEST(InducedVelocityTest, IsContinuousAtMinusTwoForEveryAdvanceRatio) {
  // DESIGN's fit gives 1.0222 v_h at x = -2, the windmill-brake root 1 v_h; the fit is
  // continued below -2 until it meets the windmill root (docs/model.md), so v_i does not
  // step there for any mu: x = -2 and 1e-9 below within 1e-6 v_h.
  const double v_h = 4.1;
  EXPECT_NEAR(AxialFit(-2.0) - 1.0, 0.0222, 1e-12);
  for (double mu = 0.0; mu <= 2.0 + 1e-12; mu += 0.05) {
    const double at = InducedVelocity_mps(v_h, -2.0 * v_h, mu * v_h, 0.0);
    const double below = InducedVelocity_mps(v_h, (-2.0 - 1e-9) * v_h, mu * v_h, 0.0);
    const double above = InducedVelocity_mps(v_h, (-2.0 + 1e-9) * v_h, mu * v_h, 0.0);
    EXPECT_NEAR(at, below, 1e-6 * v_h) << "mu " << mu;
    EXPECT_NEAR(at, above, 1e-6 * v_h) << "mu " << mu;
  }
}

TEST(InducedVelocityTest, TheAxialValueHandsOverToTheWindmillRootWhereTheyMeet) {
  // Without edgewise flow v_i = v_ax: the fit down to x = -2.0508, where it equals the
  // windmill-brake root -x/2 - sqrt(x^2/4 - 1) (0.7986 v_h), that root below.
  const double v_h = 4.1;
  const double x_meet = -2.050801308812078;
  const auto windmill = [](double x) { return -0.5 * x - std::sqrt(0.25 * x * x - 1.0); };
  EXPECT_NEAR(AxialFit(x_meet), windmill(x_meet), 1e-12);
  for (double x : {-2.01, -2.03, -2.05}) {
    EXPECT_NEAR(InducedVelocity_mps(v_h, x * v_h, 0.0, 0.0), AxialFit(x) * v_h, 1e-9 * v_h) << x;
  }
  for (double x : {-2.06, -2.5, -3.0, -5.0}) {
    EXPECT_NEAR(InducedVelocity_mps(v_h, x * v_h, 0.0, 0.0), windmill(x) * v_h, 1e-9 * v_h) << x;
  }
  EXPECT_NEAR(InducedVelocity_mps(v_h, (x_meet + 1e-9) * v_h, 0.0, 0.0),
              InducedVelocity_mps(v_h, (x_meet - 1e-9) * v_h, 0.0, 0.0), 1e-7 * v_h);
}

TEST(InducedVelocityTest, IsZeroWithoutThrust) {
  for (double V_n : {-5.0, 0.0, 3.0}) {
    for (double V_t : {0.0, 7.0}) {
      const InducedVelocitySolution s = SolveInducedVelocity(0.0, V_n, V_t, 4.0);
      EXPECT_EQ(s.v_i_mps, 0.0);
      EXPECT_EQ(s.newton_iterations, 0);
    }
  }
}

TEST(InducedVelocityTest, WarmStartConvergesInAtMostTwoNewtonSteps) {
  // A physics step's worth of change (thrust +1e-5 relative, V_n and V_t +1e-4 m/s) from the
  // last root: <= 2 Newton steps, and the same v_i as a cold solve to 1e-9 v_h. Away from
  // hover (where v_h is itself close to the root) the cold start takes more steps, so the
  // warm start is what makes it cheap.
  struct Flight {
    const char* name;
    double V_n_mps, V_t_mps;
    bool cold_start_is_far;
  };
  const double v_h = 4.1;
  for (const Flight& f : {Flight{"hover", 0.0, 0.0, false}, Flight{"level 5 m/s", 0.16, 5.0, true},
                          Flight{"climb 2 m/s", 2.0, 0.0, true}, Flight{"sink 2 m/s", -2.0, 0.3, true},
                          Flight{"hover, V_n noise", -1e-4, 1e-3, false}}) {
    const InducedVelocitySolution last = SolveInducedVelocity(v_h, f.V_n_mps, f.V_t_mps, 0.0);
    const double v_h_next = v_h * std::sqrt(1.0 + 1e-5);
    const double V_n_next = f.V_n_mps + 1e-4;
    const double V_t_next = f.V_t_mps + 1e-4;
    const InducedVelocitySolution warm =
        SolveInducedVelocity(v_h_next, V_n_next, V_t_next, last.glauert_root_mps);
    const InducedVelocitySolution cold = SolveInducedVelocity(v_h_next, V_n_next, V_t_next, 0.0);
    EXPECT_LE(warm.newton_iterations, 2) << f.name;
    if (f.cold_start_is_far) {
      EXPECT_GT(cold.newton_iterations, 2) << f.name;
    }
    EXPECT_NEAR(warm.v_i_mps, cold.v_i_mps, 1e-9 * v_h) << f.name;
  }
}

// ---------------------------------------------------------------------------------------
// Rotor power

TEST(RotorPowerTest, HoverCostsIdealInducedPowerTimesOnePlusKPlusProfilePower) {
  // P_shaft = (1 + k) T^1.5 / sqrt(2 rho A) + P0, to 1e-9 relative.
  const RotorPowerParams p;
  const core::AirframeParams a;
  for (double thrust_n : {0.5, HoverThrust_n(a), 10.0}) {
    const double w = a.RotorSpeedFor_rad_s(thrust_n);
    const double p0 = ProfilePowerAtZeroEdgewiseFlow_w(p, a, w);
    const double expected = (1.0 + p.induced_power_factor) * std::pow(thrust_n, 1.5) /
                                std::sqrt(2.0 * a.air_density_kg_m3 * DiscArea_m2(a)) +
                            p0;
    const RotorPowerSample s =
        RotorPower(p, a.air_density_kg_m3, a.rotor_radius_m, thrust_n, w, 0.0, 0.0, 0.0);
    EXPECT_NEAR(s.shaft_w, expected, 1e-9 * expected) << thrust_n;
    EXPECT_NEAR(s.profile_w, p0, 1e-12 * p0);
    EXPECT_EQ(s.climb_w, 0.0);
    EXPECT_NEAR(s.v_i_mps, HoverInducedVelocity_mps(a, thrust_n), 1e-9 * s.v_i_mps);
  }
}

TEST(RotorPowerTest, ProfilePowerGrowsWithEdgewiseFlowAndVanishesWithTheRotor) {
  // profile_w = P0 (1 + 3 V_t^2 / U_tip^2) to 1e-12 relative; w = 0 gives 0 (not 0 x inf).
  const RotorPowerParams p;
  const core::AirframeParams a;
  const double w = 360.0;
  const double u = w * a.rotor_radius_m;
  const double p0 = ProfilePowerAtZeroEdgewiseFlow_w(p, a, w);
  for (double V_t : {1.0, 5.0, 15.0}) {
    const RotorPowerSample s = RotorPower(p, a.air_density_kg_m3, a.rotor_radius_m, 4.0, w, 0.0, V_t, 0.0);
    const double expected = p0 * (1.0 + 3.0 * V_t * V_t / (u * u));
    EXPECT_NEAR(s.profile_w, expected, 1e-12 * expected) << V_t;
  }
  const RotorPowerSample idle = RotorPower(p, a.air_density_kg_m3, a.rotor_radius_m, 0.0, 0.0, 0.0, 10.0, 0.0);
  EXPECT_EQ(idle.profile_w, 0.0);
  EXPECT_EQ(idle.shaft_w, 0.0);
}

TEST(RotorPowerTest, ShaftPowerIsFlooredAtZeroInTheWindmillState) {
  // x = -2.5, mu = 0: v_i = 0.5 v_h, so T V_n + (1 + k) T v_i = -1.925 T v_h outweighs a
  // slow rotor's profile power; no regeneration: P_shaft = 0.
  const RotorPowerParams p;
  const core::AirframeParams a;
  const double thrust_n = 2.0;
  const double v_h = HoverInducedVelocity_mps(a, thrust_n);
  const RotorPowerSample s =
      RotorPower(p, a.air_density_kg_m3, a.rotor_radius_m, thrust_n, 100.0, -2.5 * v_h, 0.0, 0.0);
  EXPECT_NEAR(s.v_i_mps, 0.5 * v_h, 1e-9 * v_h);
  EXPECT_LT(s.climb_w + s.induced_w + s.profile_w, 0.0);
  EXPECT_EQ(s.shaft_w, 0.0);
}

TEST(RotorPowerTest, IsFiniteAndNeverNegativeOverTheOperatingRange) {
  // Thrust [0, 4 x hover], rotor speed [0, w_max], V_n in [-2.5 v_h, 3 v_h] (v_h of the hover
  // thrust where T = 0), V_t in [0, 15] m/s; cold starts and warm starts from the neighbour.
  const RotorPowerParams p;
  const core::AirframeParams a;
  const double hover_n = HoverThrust_n(a);
  int points = 0;
  for (int it = 0; it <= 8; ++it) {
    const double thrust_n = 4.0 * hover_n * it / 8.0;
    const double v_h = HoverInducedVelocity_mps(a, it == 0 ? hover_n : thrust_n);
    for (int iw = 0; iw <= 6; ++iw) {
      const double w = a.rotor_speed_max_rad_s * iw / 6.0;
      for (int it_t = 0; it_t <= 6; ++it_t) {
        const double V_t = 15.0 * it_t / 6.0;
        double guess = 0.0;
        for (int in = 0; in <= 110; ++in) {
          const double V_n = (-2.5 + 5.5 * in / 110.0) * v_h;
          for (double g : {0.0, guess}) {
            const RotorPowerSample s =
                RotorPower(p, a.air_density_kg_m3, a.rotor_radius_m, thrust_n, w, V_n, V_t, g);
            ASSERT_TRUE(std::isfinite(s.v_i_mps) && std::isfinite(s.induced_w) &&
                        std::isfinite(s.climb_w) && std::isfinite(s.profile_w) &&
                        std::isfinite(s.shaft_w))
                << "T " << thrust_n << " w " << w << " V_n " << V_n << " V_t " << V_t;
            ASSERT_GE(s.shaft_w, 0.0);
            ASSERT_GE(s.profile_w, 0.0);
            const double p_elec = ElectricalPower_w(p, 4.0 * s.shaft_w);
            ASSERT_TRUE(std::isfinite(p_elec));
            ASSERT_GE(p_elec, p.avionics_power_w);
            ++points;
          }
          guess = SolveInducedVelocity(v_h, V_n, V_t, guess).glauert_root_mps;
        }
      }
    }
  }
  EXPECT_EQ(points, 9 * 7 * 7 * 111 * 2);
}

TEST(RotorPowerTest, ElectricalPowerIsShaftPowerOverEfficiencyPlusAvionics) {
  RotorPowerParams p;
  p.electrical_efficiency = 0.75;
  p.avionics_power_w = 7.0;
  EXPECT_DOUBLE_EQ(ElectricalPower_w(p, 120.0), 167.0);
  EXPECT_DOUBLE_EQ(ElectricalPower_w(p, 0.0), 7.0);
}

// ---------------------------------------------------------------------------------------
// Hub air velocity

TEST(RotorHubAirVelocityTest, ClimbInStillAirIsAlongTheThrustAxis) {
  const core::AirframeParams a;
  core::RigidBodyState x;
  x.v_WB = core::Vec3(0.0, 0.0, 2.0);
  const HubAirVelocity hub = ComputeHubAirVelocity(x, core::Vec3::Zero(), a);
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(hub.V_n_mps[i], 2.0);
    EXPECT_DOUBLE_EQ(hub.V_t_mps[i], 0.0);
  }
}

TEST(RotorHubAirVelocityTest, HeadwindOnAPitchedBodySplitsAlongAndAcrossTheDiscs) {
  // Holding position nose-down by theta in a 5 m/s headwind (wind towards -x): the air meets
  // the hubs at 5 m/s along x_W, V_n = 5 sin(theta), V_t = 5 cos(theta) (exact to 1e-12).
  const core::AirframeParams a;
  const double theta = 0.2;
  core::RigidBodyState x;
  x.q_WB = core::Quat(Eigen::AngleAxisd(theta, core::Vec3::UnitY()));  // z_B tilts towards +x_W
  const HubAirVelocity hub = ComputeHubAirVelocity(x, core::Vec3(-5.0, 0.0, 0.0), a);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(hub.V_n_mps[i], 5.0 * std::sin(theta), 1e-12);
    EXPECT_NEAR(hub.V_t_mps[i], 5.0 * std::cos(theta), 1e-12);
  }
}

TEST(RotorHubAirVelocityTest, YawRateMovesEveryHubInItsDiscPlane) {
  // w = r z_B: each hub moves at r x arm length, tangentially.
  const core::AirframeParams a;
  core::RigidBodyState x;
  x.w_WB_B = core::Vec3(0.0, 0.0, 1.5);
  const HubAirVelocity hub = ComputeHubAirVelocity(x, core::Vec3::Zero(), a);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(hub.V_n_mps[i], 0.0, 1e-15);
    EXPECT_NEAR(hub.V_t_mps[i], 1.5 * a.arm_length_m, 1e-12);
  }
}

TEST(RotorHubAirVelocityTest, RollRateRaisesTheLeftRotorsAndLowersTheRightOnes) {
  // w = p x_B: hub i moves along z_B at p y_i; FR and RR sit right (y < 0), RL and FL left.
  const core::AirframeParams a;
  const double p = 0.8;
  const double y = a.arm_length_m / std::sqrt(2.0);
  core::RigidBodyState x;
  x.w_WB_B = core::Vec3(p, 0.0, 0.0);
  const HubAirVelocity hub = ComputeHubAirVelocity(x, core::Vec3::Zero(), a);
  const core::Vec4 expected(-p * y, p * y, p * y, -p * y);  // FR, RL, FL, RR
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(hub.V_n_mps[i], expected[i], 1e-12) << i;
    EXPECT_NEAR(hub.V_t_mps[i], 0.0, 1e-12) << i;
  }
}

// ---------------------------------------------------------------------------------------
// The stateful model

TEST(RotorPowerModelTest, HoverCostsFourRotorsOverEfficiencyPlusAvionics) {
  const RotorPowerParams p;
  const core::AirframeParams a;
  RotorPowerModel model(p, a);
  core::RigidBodyState x;
  x.w_rotor_rad_s.setConstant(a.HoverRotorSpeed_rad_s());
  const RotorPowerSample one = RotorPower(p, a.air_density_kg_m3, a.rotor_radius_m,
                                          a.RotorThrust_n(a.HoverRotorSpeed_rad_s()),
                                          a.HoverRotorSpeed_rad_s(), 0.0, 0.0, 0.0);
  const double expected = 4.0 * one.shaft_w / p.electrical_efficiency + p.avionics_power_w;
  EXPECT_NEAR(model.Update_w(x, core::Vec3::Zero()), expected, 1e-12 * expected);
  EXPECT_NEAR(model.electrical_power_w(), expected, 1e-12 * expected);
  for (const RotorPowerSample& s : model.samples()) EXPECT_NEAR(s.shaft_w, one.shaft_w, 1e-12 * one.shaft_w);
}

TEST(RotorPowerModelTest, EachRotorMatchesRotorPowerAtItsHubInManoeuvringFlight) {
  // Tilted, rotating, climbing into a crosswind, with unequal rotor speeds: each sample equals
  // RotorPower at that hub's V_n, V_t and thrust k_f w^2 to 1e-9 relative (the model's V_t^2
  // is not rounded through a square root).
  const RotorPowerParams p;
  const core::AirframeParams a;
  RotorPowerModel model(p, a);
  core::RigidBodyState x;
  x.q_WB = core::Quat(Eigen::AngleAxisd(0.4, core::Vec3::UnitZ()) *
                      Eigen::AngleAxisd(0.15, core::Vec3::UnitY()) *
                      Eigen::AngleAxisd(-0.1, core::Vec3::UnitX()));
  x.v_WB = core::Vec3(4.0, -1.0, 0.5);
  x.w_WB_B = core::Vec3(0.3, -0.5, 0.8);
  x.w_rotor_rad_s = core::Vec4(350.0, 365.0, 372.0, 340.0);
  const core::Vec3 wind_W(2.0, 3.0, 0.0);
  const double p_elec = model.Update_w(x, wind_W);
  const HubAirVelocity hub = ComputeHubAirVelocity(x, wind_W, a);
  double shaft_sum_w = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double w = x.w_rotor_rad_s[i];
    const RotorPowerSample expected = RotorPower(p, a.air_density_kg_m3, a.rotor_radius_m,
                                                 a.RotorThrust_n(w), w, hub.V_n_mps[i],
                                                 hub.V_t_mps[i], 0.0);
    EXPECT_NEAR(model.samples()[i].v_i_mps, expected.v_i_mps, 1e-9 * expected.v_i_mps) << i;
    EXPECT_NEAR(model.samples()[i].shaft_w, expected.shaft_w, 1e-9 * expected.shaft_w) << i;
    shaft_sum_w += model.samples()[i].shaft_w;
  }
  EXPECT_NEAR(p_elec, ElectricalPower_w(p, shaft_sum_w), 1e-12 * p_elec);
}

TEST(RotorPowerModelTest, WarmStartsKeepSteadyFlightAtTwoNewtonStepsPerRotor) {
  // 1 s at 400 Hz of hover (its vertical wobble takes V_n through 0 both ways) and of level
  // flight at 5 m/s, with 0.1 % rotor-speed ripple and a small attitude wobble: each step
  // changes v_i by about 1e-5 relative. After the cold first step every rotor takes <= 2
  // Newton steps. (Manoeuvres that change v_i by 1e-4 per step take 3.)
  const RotorPowerParams p;
  const core::AirframeParams a;
  const double h = 1.0 / 400.0;
  for (double speed_mps : {0.0, 5.0}) {
    RotorPowerModel model(p, a);
    const double tilt = SolveSteadyFlight(p, a, 0.0, speed_mps).tilt_rad;
    for (int k = 0; k < 400; ++k) {
      const double t = k * h;
      core::RigidBodyState x;
      x.q_WB = core::Quat(Eigen::AngleAxisd(tilt + 1e-3 * std::sin(3.0 * t), core::Vec3::UnitY()));
      x.v_WB = core::Vec3(speed_mps, 0.0, 2e-3 * std::sin(4.0 * t));
      x.w_WB_B = core::Vec3(0.0, 3e-3 * std::cos(3.0 * t), 0.0);
      for (int r = 0; r < 4; ++r) {
        x.w_rotor_rad_s[r] = a.HoverRotorSpeed_rad_s() * (1.0 + 1e-3 * std::sin(5.0 * t + r));
      }
      model.Update_w(x, core::Vec3::Zero());
      if (k == 0) continue;
      for (int r = 0; r < 4; ++r) {
        ASSERT_LE(model.newton_iterations()[r], 2)
            << "speed " << speed_mps << " step " << k << " rotor " << r;
      }
    }
  }
}

TEST(RotorPowerModelTest, ResetForgetsTheWarmStart) {
  const RotorPowerParams p;
  const core::AirframeParams a;
  RotorPowerModel model(p, a);
  core::RigidBodyState x;
  x.v_WB = core::Vec3(5.0, 0.0, 0.0);
  x.w_rotor_rad_s.setConstant(a.HoverRotorSpeed_rad_s());
  const double first = model.Update_w(x, core::Vec3::Zero());
  const int cold = model.newton_iterations()[0];
  model.Update_w(x, core::Vec3::Zero());
  EXPECT_EQ(model.newton_iterations()[0], 1);  // the same state: the first step is already < 1e-9 v_h
  model.Reset();
  EXPECT_EQ(model.electrical_power_w(), 0.0);
  EXPECT_EQ(model.Update_w(x, core::Vec3::Zero()), first);
  EXPECT_EQ(model.newton_iterations()[0], cold);
  EXPECT_GT(cold, 2);
}

TEST(RotorPowerModelTest, RejectsParametersOutOfRangeAndNamesTheRange) {
  const core::AirframeParams a;
  auto message = [&](const RotorPowerParams& p, const core::AirframeParams& air) {
    try {
      RotorPowerModel model(p, air);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  RotorPowerParams p;
  p.electrical_efficiency = 0.0;
  EXPECT_NE(message(p, a).find("electrical_efficiency must be in [0.01, 1]"), std::string::npos);
  p = RotorPowerParams{};
  p.induced_power_factor = -0.1;
  EXPECT_NE(message(p, a).find("induced_power_factor must be in [0, 1]"), std::string::npos);
  p = RotorPowerParams{};
  p.solidity = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(p, a).find("solidity must be in [0.001, 1]"), std::string::npos);
  core::AirframeParams bad = a;
  bad.rotor_radius_m = 0.0;
  EXPECT_NE(message(RotorPowerParams{}, bad).find("rotors.radius_m must be in [0.005, 5], got 0"), std::string::npos);
  bad = a;
  bad.air_density_kg_m3 = -1.0;
  EXPECT_NE(message(RotorPowerParams{}, bad).find("air_density_kg_m3 must be in [0.01, 10]"), std::string::npos);
  EXPECT_EQ(message(RotorPowerParams{}, a), "no exception");
}

// ---------------------------------------------------------------------------------------
// Steady flight

TEST(SteadyPowerTest, HoverCarriesTheWeightOnFourLevelRotors) {
  const RotorPowerParams p;
  const core::AirframeParams a;
  const SteadyFlight s = SolveSteadyFlight(p, a, 0.0, 0.0);
  const double thrust_n = HoverThrust_n(a);
  const double w = a.RotorSpeedFor_rad_s(thrust_n);
  const double shaft_w = (1.0 + p.induced_power_factor) * std::pow(thrust_n, 1.5) /
                             std::sqrt(2.0 * a.air_density_kg_m3 * DiscArea_m2(a)) +
                         ProfilePowerAtZeroEdgewiseFlow_w(p, a, w);
  const double expected = 4.0 * shaft_w / p.electrical_efficiency + p.avionics_power_w;
  EXPECT_NEAR(s.thrust_per_rotor_n, thrust_n, 1e-12 * thrust_n);
  EXPECT_EQ(s.tilt_rad, 0.0);
  EXPECT_NEAR(SteadyPower_w(p, a, 0.0, 0.0), expected, 1e-9 * expected);
}

TEST(SteadyPowerTest, ClimbPaysWeightAndVerticalDragTimesTheClimbRate) {
  // 4 T V_n = (m g + 0.5 rho S_top v_c^2) v_c to 1e-12; v_i from axial momentum theory.
  const RotorPowerParams p;
  const core::AirframeParams a;
  const double v_c = 2.12;
  const SteadyFlight s = SolveSteadyFlight(p, a, v_c, 0.0);
  const double thrust_total_n =
      a.mass_kg * core::kGravity + 0.5 * a.air_density_kg_m3 * a.drag_area_top_m2 * v_c * v_c;
  EXPECT_NEAR(4.0 * s.rotor.climb_w, thrust_total_n * v_c, 1e-12 * thrust_total_n * v_c);
  const double v_h = HoverInducedVelocity_mps(a, thrust_total_n / 4.0);
  EXPECT_NEAR(s.rotor.v_i_mps, -0.5 * v_c + std::sqrt(0.25 * v_c * v_c + v_h * v_h), 1e-9 * v_h);
  EXPECT_GT(s.electrical_power_w, SteadyPower_w(p, a, 0.0, 0.0));
}

TEST(SteadyPowerTest, LevelFlightPaysBodyDragTimesSpeedThroughTheTiltedDiscs) {
  // The thrust tilts by atan(D / m g); its share along the airspeed, 4 T V_n, is the drag
  // power 0.5 rho S_side V^3 (to 1e-12 relative).
  const RotorPowerParams p;
  const core::AirframeParams a;
  const double V = 5.0;
  const SteadyFlight s = SolveSteadyFlight(p, a, 0.0, V);
  const double drag_n = 0.5 * a.air_density_kg_m3 * a.drag_area_side_m2 * V * V;
  EXPECT_NEAR(s.tilt_rad, std::atan(drag_n / (a.mass_kg * core::kGravity)), 1e-12);
  EXPECT_NEAR(4.0 * s.rotor.climb_w, drag_n * V, 1e-12 * drag_n * V);
  EXPECT_NEAR(s.V_n_mps * s.V_n_mps + s.V_t_mps * s.V_t_mps, V * V, 1e-12);
}

TEST(SteadyPowerTest, LevelFlightAtFiveMetresPerSecondCostsLessThanHover) {
  // Translational lift: edgewise flow cuts the induced velocity more than drag and profile
  // power add (the paper's 109.44 W level vs 138.24 W hover have the same order).
  const RotorPowerParams p;
  const core::AirframeParams a;
  const SteadyFlight hover = SolveSteadyFlight(p, a, 0.0, 0.0);
  const SteadyFlight level = SolveSteadyFlight(p, a, 0.0, 5.0);
  EXPECT_LT(level.electrical_power_w, hover.electrical_power_w);
  EXPECT_LT(level.rotor.induced_w, hover.rotor.induced_w);
}

TEST(SteadyPowerTest, RejectsNonFiniteSpeedsAndMassOutOfRange) {
  const RotorPowerParams p;
  core::AirframeParams a;
  EXPECT_THROW(SteadyPower_w(p, a, std::numeric_limits<double>::infinity(), 0.0),
               std::invalid_argument);
  a.mass_kg = 0.0;
  EXPECT_THROW(SteadyPower_w(p, a, 0.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace firetrack::energy
