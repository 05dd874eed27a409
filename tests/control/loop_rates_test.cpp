// Loop rates of the cascade (docs/design.md section 8): the velocity and attitude loops run every
// max(1, round(1 / (rate h))) physics steps and hold their outputs in between, the rate loop
// and the mixer every step; rates at or above the physics rate are the single-rate cascade,
// bit for bit. Flown against the small plant of quadrotor_test_plant.hpp.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "control/cascade_controller.hpp"
#include "tests/control/quadrotor_test_plant.hpp"

namespace firetrack::control {
namespace {

using core::Vec3;
using core::Vec4;

constexpr double kH = 1.0 / 400.0;  // physics step of the rigid-body fleet [s]
const core::AirframeParams kAirframe{};

bool SameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool SameBits(const Vec4& a, const Vec4& b) {
  for (int i = 0; i < 4; ++i) {
    if (!SameBits(a[i], b[i])) return false;
  }
  return true;
}

// Level at 100 m, at rest, rotors at hover, yawed by 0.4 rad (so no axis is trivially zero).
core::RigidBodyState Start() {
  core::RigidBodyState s;
  s.p_WB = Vec3(0.0, 0.0, 100.0);
  s.q_WB = core::Quat(Eigen::AngleAxisd(0.4, Vec3::UnitZ()));
  s.w_rotor_rad_s.setConstant(kAirframe.HoverRotorSpeed_rad_s());
  return s;
}

// The setpoint at step k of a manoeuvre: a 5 m/s step, a turn, a climb, a reversal.
Vec3 Manoeuvre(int k) {
  if (k < 800) return Vec3(5.0, 0.0, 0.0);
  if (k < 1600) return Vec3(0.0, 5.0, 2.0);
  return Vec3(-3.0, -4.0, -1.0);
}

// The rotor commands of `steps` closed-loop steps of the manoeuvre under `params`.
std::vector<Vec4> Commands(const CascadeParams& params, int steps) {
  CascadeController c(params, kAirframe);
  test::QuadrotorTestPlant plant(kAirframe, Start());
  c.Reset(plant.state());
  std::vector<Vec4> w(static_cast<std::size_t>(steps));
  for (int k = 0; k < steps; ++k) {
    w[static_cast<std::size_t>(k)] = c.Update(plant.state(), Manoeuvre(k), kH);
    plant.Step(w[static_cast<std::size_t>(k)], kH);
  }
  return w;
}

TEST(LoopRatesTest, StepsPerUpdateRoundsThePeriodToWholePhysicsSteps) {
  EXPECT_EQ(CascadeController::StepsPerUpdate(0.0, kH), 1);       // not given: every step
  EXPECT_EQ(CascadeController::StepsPerUpdate(400.0, kH), 1);     // the physics rate
  EXPECT_EQ(CascadeController::StepsPerUpdate(10000.0, kH), 1);   // above it: still every step
  EXPECT_EQ(CascadeController::StepsPerUpdate(200.0, kH), 2);
  EXPECT_EQ(CascadeController::StepsPerUpdate(100.0, kH), 4);
  EXPECT_EQ(CascadeController::StepsPerUpdate(150.0, kH), 3);     // 2.67 steps: 133 Hz
  EXPECT_EQ(CascadeController::StepsPerUpdate(1.0, kH), 400);
  EXPECT_EQ(CascadeController::StepsPerUpdate(100.0, 1.0 / 1000.0), 10);
}

TEST(LoopRatesTest, RatesAtOrAboveThePhysicsRateGiveTheSingleRateCascadeBitForBit) {
  const CascadeParams single;  // no rates given: every loop every step
  ASSERT_EQ(single.velocity_loop_hz, 0.0);
  ASSERT_EQ(single.attitude_loop_hz, 0.0);
  const std::vector<Vec4> reference = Commands(single, 2400);
  for (const double hz : {400.0, 450.0, 10000.0}) {
    CascadeParams p;
    p.velocity_loop_hz = hz;
    p.attitude_loop_hz = hz;
    const std::vector<Vec4> w = Commands(p, 2400);
    for (std::size_t k = 0; k < w.size(); ++k) {
      ASSERT_TRUE(SameBits(w[k], reference[k])) << "at " << hz << " Hz, step " << k;
    }
  }
}

TEST(LoopRatesTest, SlowerOuterLoopsChangeTheCommands) {
  // The converse: the test above would pass if the keys did nothing.
  CascadeParams p;
  p.velocity_loop_hz = 100.0;
  p.attitude_loop_hz = 200.0;
  const std::vector<Vec4> reference = Commands(CascadeParams{}, 400);
  const std::vector<Vec4> w = Commands(p, 400);
  int differing = 0;
  for (std::size_t k = 0; k < w.size(); ++k) differing += SameBits(w[k], reference[k]) ? 0 : 1;
  EXPECT_GT(differing, 300);
}

TEST(LoopRatesTest, EachOuterLoopRunsOncePerPeriodAndHoldsItsOutputInBetween) {
  CascadeParams p;
  p.velocity_loop_hz = 100.0;  // every 4th step at 400 Hz
  p.attitude_loop_hz = 200.0;  // every 2nd step
  CascadeController c(p, kAirframe);
  test::QuadrotorTestPlant plant(kAirframe, Start());
  c.Reset(plant.state());
  EXPECT_EQ(c.velocity_updates(), 0);
  EXPECT_EQ(c.attitude_updates(), 0);
  Vec3 thrust_sp = Vec3::Zero(), w_sp = Vec3::Zero();
  core::Quat q_sp = core::Quat::Identity();
  Vec4 w_prev = Vec4::Zero();
  int rotor_changes = 0;
  for (int k = 0; k < 2400; ++k) {
    const long velocity_before = c.velocity_updates(), attitude_before = c.attitude_updates();
    const Vec4 w = c.Update(plant.state(), Manoeuvre(k), kH);
    const bool velocity_ran = c.velocity_updates() == velocity_before + 1;
    const bool attitude_ran = c.attitude_updates() == attitude_before + 1;
    // On the first step after Reset and every period after it, never in between.
    EXPECT_EQ(velocity_ran, k % 4 == 0) << "step " << k;
    EXPECT_EQ(attitude_ran, k % 2 == 0) << "step " << k;
    if (!velocity_ran) {
      EXPECT_EQ(c.thrust_sp_W(), thrust_sp) << "step " << k;  // held, exactly
      EXPECT_EQ(c.q_sp_WB().coeffs(), q_sp.coeffs()) << "step " << k;
    }
    if (!attitude_ran) {
      EXPECT_EQ(c.w_sp_B(), w_sp) << "step " << k;
    }
    EXPECT_EQ(c.collective_sp_n(), c.thrust_sp_W().norm());
    thrust_sp = c.thrust_sp_W();
    q_sp = c.q_sp_WB();
    w_sp = c.w_sp_B();
    // The rate loop and the mixer act on every step.
    if (!SameBits(w, w_prev)) ++rotor_changes;
    w_prev = w;
    plant.Step(w, kH);
  }
  EXPECT_EQ(c.velocity_updates(), 600);
  EXPECT_EQ(c.attitude_updates(), 1200);
  EXPECT_GT(rotor_changes, 2300);
  // Reset starts the count and the phase again.
  c.Reset(plant.state());
  EXPECT_EQ(c.velocity_updates(), 0);
  c.Update(plant.state(), Vec3::Zero(), kH);
  EXPECT_EQ(c.velocity_updates(), 1);
  EXPECT_EQ(c.attitude_updates(), 1);
}

TEST(LoopRatesTest, TheVelocityIntegratorIntegratesOverTheTimeSinceItsLastRun) {
  // At rest in hover with a constant 1 m/s error along x, the integrator gains K_i x error x
  // elapsed time per run: after 1 s, K_i x 1 m/s x 1 s whatever the rate (the first run
  // after Reset integrates over its own step, h). A fixed state keeps the error constant.
  for (const double hz : {0.0, 100.0, 50.0}) {
    CascadeParams p;
    p.velocity_loop_hz = hz;
    CascadeController c(p, kAirframe);
    const core::RigidBodyState s = Start();
    c.Reset(s);
    for (int k = 0; k < 400; ++k) c.Update(s, Vec3(1.0, 0.0, 0.0), kH);
    const int every = CascadeController::StepsPerUpdate(hz, kH);
    // Runs at steps 0, every, 2 every, ...: the last one at 400 - every covers up to it.
    const double integrated_s = kH + (400 - every) * kH;
    EXPECT_NEAR(c.velocity_integral().x(), p.velocity_xy_i * 1.0 * integrated_s, 1e-12) << hz << " Hz";
    EXPECT_EQ(c.velocity_integral().y(), 0.0);
  }
}

TEST(LoopRatesTest, OuterLoopsAt100And200HzStillSettleAFiveMetrePerSecondStep) {
  // docs/design.md section 8's target on the test plant: within +-2 % in <= 3 s, <= 10 % overshoot.
  CascadeParams p;
  p.velocity_loop_hz = 100.0;
  p.attitude_loop_hz = 200.0;
  CascadeController c(p, kAirframe);
  test::QuadrotorTestPlant plant(kAirframe, Start());
  c.Reset(plant.state());
  double settle_s = 0.0, peak_mps = 0.0;
  for (int k = 1; k <= 4000; ++k) {  // 10 s
    plant.Step(c.Update(plant.state(), Vec3(5.0, 0.0, 0.0), kH), kH);
    const double v = plant.state().v_WB.x();
    peak_mps = std::max(peak_mps, v);
    if (std::abs(v - 5.0) > 0.02 * 5.0 || std::abs(plant.state().v_WB.y()) > 0.02 * 5.0) settle_s = k * kH;
  }
  EXPECT_LE(settle_s, 3.0);
  EXPECT_LE(peak_mps, 5.5);
}

}  // namespace
}  // namespace firetrack::control
