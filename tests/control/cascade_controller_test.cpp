#include "control/cascade_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/rng.hpp"
#include "tests/control/quadrotor_test_plant.hpp"

namespace firetrack::control {
namespace {

using core::Quat;
using core::Vec3;
using core::Vec4;

constexpr double kH = 1.0 / 400.0;  // physics step of the rigid-body fleet [s]
constexpr double kPi = std::numbers::pi;
const core::AirframeParams kAirframe{};
const double kWeight = kAirframe.mass_kg * core::kGravity;  // 17.78 N

Quat Yaw(double yaw_rad) { return Quat(Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ())); }
double TiltOf(const Quat& q) { return std::acos(std::clamp(q.toRotationMatrix()(2, 2), -1.0, 1.0)); }
double YawOf(const Quat& q) {
  const core::Mat3 R = q.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}
double AngleBetween(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * kPi)); }
double AngleFromVertical(const Vec3& F) { return std::atan2(F.head<2>().norm(), F.z()); }

// Level, at rest at 100 m, rotors at hover speed.
core::RigidBodyState HoverState(double yaw_rad = 0.0) {
  core::RigidBodyState s;
  s.p_WB = Vec3(0.0, 0.0, 100.0);
  s.q_WB = Yaw(yaw_rad);
  s.w_rotor_rad_s.setConstant(kAirframe.HoverRotorSpeed_rad_s());
  return s;
}

Quat RandomQuat(core::Rng& rng) {
  Quat q(rng.Normal(0, 1), rng.Normal(0, 1), rng.Normal(0, 1), rng.Normal(0, 1));
  return q.normalized();
}

core::RigidBodyState RandomState(core::Rng& rng) {
  core::RigidBodyState s;
  s.p_WB = Vec3(rng.Uniform(0, 2000), rng.Uniform(0, 2000), rng.Uniform(0, 200));
  s.q_WB = RandomQuat(rng);
  s.v_WB = Vec3(rng.Uniform(-10, 10), rng.Uniform(-10, 10), rng.Uniform(-5, 5));
  s.w_WB_B = Vec3(rng.Uniform(-3, 3), rng.Uniform(-3, 3), rng.Uniform(-3, 3));
  s.w_rotor_rad_s = Vec4::Constant(kAirframe.HoverRotorSpeed_rad_s());
  return s;
}

// Closed loop: the controller flies the test plant for `seconds` towards v_sp_W, calling
// visit(t_s, state) after every step (t_s counted from the start of this call).
template <class Visit>
void Fly(test::QuadrotorTestPlant& plant, CascadeController& controller, const Vec3& v_sp_W,
         double seconds, Visit&& visit) {
  const int steps = static_cast<int>(std::lround(seconds / kH));
  for (int k = 1; k <= steps; ++k) {
    const Vec4 w = controller.Update(plant.state(), v_sp_W, kH);
    ASSERT_TRUE(w.allFinite()) << "at t = " << k * kH << " s";
    plant.Step(w, kH);
    visit(k * kH, plant.state());
  }
}

// Horizontal step response towards v_sp (horizontal), from the plant's current state.
struct StepResponse {
  double settle_s = 0.0;      // last time |v_xy - v_sp_xy| exceeded 2 % of |v_sp_xy|
  double overshoot = 0.0;     // max progress past the target along the step, / |step|
  double overshoot_mps = 0.0; // the same in m/s
  double max_cross_mps = 0.0; // max speed across the step direction
  double max_tilt_rad = 0.0;
};
StepResponse FlyStep(test::QuadrotorTestPlant& plant, CascadeController& controller,
                     const Vec3& v_sp_W, double seconds) {
  const core::Vec2 target = v_sp_W.head<2>();
  const core::Vec2 start = plant.state().v_WB.head<2>();
  const double jump = (target - start).norm();
  const core::Vec2 dir = (target - start) / jump;
  StepResponse r;
  Fly(plant, controller, v_sp_W, seconds, [&](double t, const core::RigidBodyState& s) {
    const core::Vec2 v = s.v_WB.head<2>();
    if ((v - target).norm() > 0.02 * target.norm()) r.settle_s = t;
    r.overshoot_mps = std::max(r.overshoot_mps, (v - target).dot(dir));
    r.overshoot = r.overshoot_mps / jump;
    r.max_cross_mps = std::max(r.max_cross_mps, std::abs(dir.x() * v.y() - dir.y() * v.x()));
    r.max_tilt_rad = std::max(r.max_tilt_rad, TiltOf(s.q_WB));
  });
  return r;
}

// ---------------------------------------------------------------------------------------
// Open loop: one Update at a time.

TEST(CascadeControllerTest, AtRestAndLevelItCommandsTheWeightAndNoTorque) {
  CascadeController c({}, kAirframe);
  const core::RigidBodyState s = HoverState(0.7);
  c.Reset(s);
  const Vec4 w = c.Update(s, Vec3::Zero(), kH);
  const Vec4 wrench = test::RotorWrench(kAirframe, w);
  EXPECT_NEAR(wrench[0] / kWeight, 1.0, 1e-9);
  EXPECT_NEAR(wrench[1], 0.0, 1e-9);
  EXPECT_NEAR(wrench[2], 0.0, 1e-9);
  EXPECT_NEAR(wrench[3], 0.0, 1e-9);
  EXPECT_FALSE(c.mixer_saturated());
}

TEST(CascadeControllerTest, NegatedQuaternionGivesTheSameCommand) {
  // q and -q are the same attitude (Bullet may hand either); the error must not flip.
  core::Rng rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    CascadeController a({}, kAirframe), b({}, kAirframe);
    core::RigidBodyState s = RandomState(rng);
    core::RigidBodyState s_neg = s;
    s_neg.q_WB.coeffs() = -s.q_WB.coeffs();
    a.Reset(s);
    b.Reset(s_neg);
    for (int k = 0; k < 5; ++k) {
      const Vec3 v_sp(rng.Uniform(-5, 5), rng.Uniform(-5, 5), rng.Uniform(-2, 2));
      const Vec4 wa = a.Update(s, v_sp, kH);
      const Vec4 wb = b.Update(s_neg, v_sp, kH);
      for (int i = 0; i < 4; ++i) ASSERT_NEAR(wa[i], wb[i], 1e-12) << "trial " << trial;
      // The next state: same perturbation for both.
      s.q_WB = (s.q_WB * Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()))).normalized();
      s.w_WB_B += Vec3(0.1, -0.2, 0.05);
      s_neg = s;
      s_neg.q_WB.coeffs() = -s.q_WB.coeffs();
    }
  }
}

TEST(CascadeControllerTest, ResetHoldsTheYawOfTheStateEvenWhenTheNoseIsVertical) {
  CascadeController c({}, kAirframe);
  // Tilted 20 degrees, yaw 2.5 rad: the held heading is x_B's horizontal direction.
  core::RigidBodyState s = HoverState();
  s.q_WB = Yaw(2.5) * Quat(Eigen::AngleAxisd(0.35, Vec3(0.0, 1.0, 0.0)));
  c.Reset(s);
  EXPECT_NEAR(std::atan2(c.heading_W().y(), c.heading_W().x()), 2.5, 1e-12);
  // The setpoint of a level hover keeps that yaw.
  c.Update(HoverState(2.5), Vec3::Zero(), kH);
  EXPECT_NEAR(AngleBetween(YawOf(c.q_sp_WB()), 2.5), 0.0, 1e-12);
  EXPECT_NEAR(TiltOf(c.q_sp_WB()), 0.0, 1e-12);
  // Nose straight down: x_B has no horizontal part, the heading comes from y_B.
  s.q_WB = Yaw(-1.2) * Quat(Eigen::AngleAxisd(kPi / 2.0, Vec3::UnitY()));
  c.Reset(s);
  EXPECT_NEAR(std::atan2(c.heading_W().y(), c.heading_W().x()), -1.2, 1e-9);
}

TEST(CascadeControllerTest, TiltLimitHoldsForAHugeHorizontalSetpoint) {
  const CascadeParams p;
  const double full_thrust = 4.0 * kAirframe.RotorThrust_n(kAirframe.rotor_speed_max_rad_s);
  core::Rng rng(5);
  for (int trial = 0; trial < 500; ++trial) {
    CascadeController c(p, kAirframe);
    const core::RigidBodyState s = RandomState(rng);
    c.Reset(s);
    const double heading = rng.Uniform(-kPi, kPi);
    const Vec3 v_sp(1e4 * std::cos(heading), 1e4 * std::sin(heading), rng.Uniform(-10, 10));
    c.Update(s, v_sp, kH);
    const Vec3& F = c.thrust_sp_W();
    EXPECT_LE(AngleFromVertical(F), p.max_tilt_rad + 1e-9) << "trial " << trial;
    EXPECT_LE(F.norm(), p.thrust_max_fraction * full_thrust * (1.0 + 1e-12));
    EXPECT_GE(F.z(), p.thrust_min_fraction * full_thrust * (1.0 - 1e-12));
    // PX4 style: the horizontal part is shrunk, not turned (I = 0 and D = 0 right after Reset).
    // When the vertical demand alone exceeds T_max nothing is left for the horizontal part.
    const core::Vec2 e_xy = v_sp.head<2>() - s.v_WB.head<2>();
    const core::Vec2 F_xy = F.head<2>();
    if (F_xy.norm() > 0.0) {
      EXPECT_NEAR((e_xy.x() * F_xy.y() - e_xy.y() * F_xy.x()) / (e_xy.norm() * F_xy.norm()), 0.0, 1e-9);
      EXPECT_GT(e_xy.dot(F_xy), 0.0);
    } else {
      EXPECT_NEAR(F.z(), p.thrust_max_fraction * full_thrust, 1e-9);
    }
    // The attitude setpoint points z_B along the thrust.
    EXPECT_LT((c.q_sp_WB() * Vec3::UnitZ() - F.normalized()).norm(), 1e-12);
  }
}

TEST(CascadeControllerTest, VerticalPriorityKeepsTheVerticalThrustWhenTheCollectiveSaturates) {
  const CascadeParams p;
  const double thrust_max = p.thrust_max_fraction * 4.0 * kAirframe.RotorThrust_n(kAirframe.rotor_speed_max_rad_s);
  const core::RigidBodyState s = HoverState();
  // 1.5 m/s up asks F_z = m (6 x 1.5 + g) = 35.7 N, above T_max cos(tilt_max) = 31.0 N: the
  // collective, not the tilt, limits the horizontal part, and F_z stays what was asked.
  {
    CascadeController c(p, kAirframe);
    c.Reset(s);
    c.Update(s, Vec3(30.0, 0.0, 1.5), kH);
    const double F_z_asked = kAirframe.mass_kg * (p.velocity_z_p * 1.5 + core::kGravity);
    EXPECT_NEAR(c.thrust_sp_W().z() / F_z_asked, 1.0, 1e-12);
    EXPECT_NEAR(c.thrust_sp_W().norm() / thrust_max, 1.0, 1e-12);
  }
  // 3 m/s up asks more than T_max vertically: all of T_max goes up, nothing sideways.
  {
    CascadeController c(p, kAirframe);
    c.Reset(s);
    c.Update(s, Vec3(30.0, -10.0, 3.0), kH);
    EXPECT_NEAR(c.thrust_sp_W().z() / thrust_max, 1.0, 1e-12);
    EXPECT_EQ(c.thrust_sp_W().head<2>().norm(), 0.0);
  }
}

TEST(CascadeControllerTest, VerticalSetpointIsClampedToTheDescentAndAscentRates) {
  const CascadeParams p;
  // Flying at v_z already, so that the vertical error (not the thrust limit) decides.
  auto command = [&](double v_z, double v_sp_z) {
    core::RigidBodyState s = HoverState(0.4);
    s.v_WB = Vec3(0.0, 0.0, v_z);
    CascadeController c(p, kAirframe);
    c.Reset(s);
    return c.Update(s, Vec3(1.0, 2.0, v_sp_z), kH);
  };
  const double down = p.max_descent_rate_mps, up = p.max_ascent_rate_mps;
  EXPECT_EQ(command(-down, -50.0), command(-down, -down));
  EXPECT_NE(command(-down, -down), command(-down, -0.9 * down));
  EXPECT_EQ(command(up, 50.0), command(up, up));
  EXPECT_NE(command(up, up), command(up, 0.9 * up));
}

TEST(CascadeControllerTest, TorqueIsInertiaTimesAngularAccelerationPlusTheGyroscopicTerm) {
  // Level hover on the setpoint, spinning: w_sp = 0, I = 0 and no rate change since Reset,
  // so alpha = -K_p w and tau = J alpha + w x J w.
  const CascadeParams p;
  CascadeController c(p, kAirframe);
  core::RigidBodyState s = HoverState();
  s.w_WB_B = Vec3(0.4, -0.6, 0.9);
  c.Reset(s);
  c.Update(s, Vec3::Zero(), kH);
  const Vec3& J = kAirframe.inertia_kg_m2;
  const Vec3 w = s.w_WB_B;
  const Vec3 expected = J.cwiseProduct(-p.rate_p.cwiseProduct(w)) + w.cross(J.cwiseProduct(w));
  EXPECT_LT((c.tau_sp_B() - expected).norm(), 1e-12);
  EXPECT_LT(c.w_sp_B().norm(), 1e-12);
}

TEST(CascadeControllerTest, DerivativeTermsActOnTheMeasurementNotTheSetpoint) {
  // Each loop's D against the same controller without it, over two Updates: a setpoint
  // jump, then a measured change dv, dw between the Updates.
  const Vec3 v_sp(0.5, -0.3, 0.2), dv(0.01, -0.02, 0.005), dw(0.002, 0.003, -0.001);
  auto fly_two_steps = [&](const CascadeParams& p, Vec3* accel0, Vec3* tau0) {
    CascadeController c(p, kAirframe);
    core::RigidBodyState s = HoverState();
    c.Reset(s);
    c.Update(s, v_sp, kH);
    *accel0 = c.accel_sp_W();
    *tau0 = c.tau_sp_B();
    s.v_WB += dv;
    s.w_WB_B += dw;
    c.Update(s, v_sp, kH);
    return c;
  };
  Vec3 a0, t0, a0_d, t0_d;
  const CascadeController plain = fly_two_steps({}, &a0, &t0);
  CascadeParams vel_d;
  vel_d.velocity_xy_d = 0.1;
  vel_d.velocity_z_d = 0.2;
  const CascadeController with_vel_d = fly_two_steps(vel_d, &a0_d, &t0_d);
  EXPECT_LT((a0_d - a0).norm(), 1e-12);  // no kick from the setpoint jump
  const Vec3 k_v(vel_d.velocity_xy_d, vel_d.velocity_xy_d, vel_d.velocity_z_d);
  EXPECT_LT((with_vel_d.accel_sp_W() - plain.accel_sp_W() + k_v.cwiseProduct(dv) / kH).norm(), 1e-9);
  CascadeParams rate_d;
  rate_d.rate_d = Vec3(0.05, 0.05, 0.02);
  const CascadeController with_rate_d = fly_two_steps(rate_d, &a0_d, &t0_d);
  EXPECT_LT((t0_d - t0).norm(), 1e-12);
  const Vec3 tau_d = -kAirframe.inertia_kg_m2.cwiseProduct(rate_d.rate_d.cwiseProduct(dw)) / kH;
  EXPECT_LT((with_rate_d.tau_sp_B() - plain.tau_sp_B() - tau_d).norm(), 1e-12);
}

TEST(CascadeControllerTest, RateIntegratorFreezesWhileTheMixerSaturated) {
  CascadeController c({}, kAirframe);
  core::RigidBodyState s = HoverState();
  c.Reset(s);
  // A small rate error: the mixer copes, and the integrator moves.
  s.w_WB_B = Vec3(0.1, -0.1, 0.05);
  c.Update(s, Vec3::Zero(), kH);
  ASSERT_FALSE(c.mixer_saturated());
  const Vec3 i1 = c.rate_integral();
  EXPECT_GT(i1.norm(), 0.0);
  // A violent tumble: integrates once more (the previous step was fine), saturates the mixer...
  s.w_WB_B = Vec3(30.0, -30.0, 5.0);
  c.Update(s, Vec3::Zero(), kH);
  ASSERT_TRUE(c.mixer_saturated());
  const Vec3 i2 = c.rate_integral();
  EXPECT_GT((i2 - i1).norm(), 0.0);
  // ...and from then on the integrator holds.
  c.Update(s, Vec3::Zero(), kH);
  EXPECT_EQ(c.rate_integral(), i2);
}

TEST(CascadeControllerTest, CommandsStayFiniteAndWithinTheSpeedLimitsForWildStates) {
  core::Rng rng(13);
  CascadeController c({}, kAirframe);
  for (int trial = 0; trial < 5000; ++trial) {
    core::RigidBodyState s = RandomState(rng);
    s.v_WB *= rng.Uniform(0, 100);
    s.w_WB_B *= rng.Uniform(0, 30);
    if (trial % 50 == 0) c.Reset(s);
    const Vec3 v_sp = std::pow(10.0, rng.Uniform(-2, 6)) *
                      Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    const Vec4 w = c.Update(s, v_sp, std::pow(10.0, rng.Uniform(-5, -1)));
    ASSERT_TRUE(w.allFinite()) << "trial " << trial;
    EXPECT_GE(w.minCoeff(), kAirframe.rotor_speed_min_rad_s);
    EXPECT_LE(w.maxCoeff(), kAirframe.rotor_speed_max_rad_s);
    ASSERT_TRUE(c.velocity_integral().allFinite());
    ASSERT_TRUE(c.rate_integral().allFinite());
    ASSERT_TRUE(c.q_sp_WB().coeffs().allFinite());
  }
}

TEST(CascadeControllerTest, ConstructorRejectsOutOfRangeParametersNamingTheRange) {
  auto message = [](const CascadeParams& p, const core::AirframeParams& a = kAirframe) {
    try {
      CascadeController c(p, a);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  CascadeParams p;
  p.velocity_xy_p = 0.0;
  EXPECT_NE(message(p).find("velocity_xy_p must be in [0.01, 50]"), std::string::npos) << message(p);
  p = {};
  p.max_tilt_rad = kPi / 2.0;
  EXPECT_NE(message(p).find("controller.max_tilt_deg must be in [1, 80], got 90"), std::string::npos) << message(p);
  p = {};
  p.rate_i.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(p).find("controller.rate_i[1] must be in [0, 1000], got nan"), std::string::npos) << message(p);
  p = {};
  p.thrust_min_fraction = 0.5;
  p.thrust_max_fraction = 0.4;
  EXPECT_NE(message(p).find("need controller.thrust_min_fraction < controller.thrust_max_fraction"), std::string::npos)
      << message(p);
  p = {};
  p.thrust_max_fraction = 0.4;  // 16.8 N < 18.64 N weight: cannot hover
  EXPECT_NE(message(p).find("the airframe cannot hover"), std::string::npos) << message(p);
  p = {};
  p.thrust_min_fraction = 0.5;  // 21 N > 17.9 N weight: cannot descend
  EXPECT_NE(message(p).find("the controller cannot descend"), std::string::npos) << message(p);
  core::AirframeParams a;
  a.mass_kg = -1.0;
  EXPECT_NE(message({}, a).find("mass_kg must be in [0.01, 1000]"), std::string::npos) << message({}, a);
  a = {};
  a.thrust_coefficient = 0.0;
  EXPECT_NE(message({}, a).find("CascadeController: rotors.thrust_coefficient must be in [1e-10, 1], got 0"),
            std::string::npos)
      << message({}, a);
}

TEST(CascadeControllerTest, TheRateLimitsAreAtMost1000DegreesPerSecond) {
  // One range for the YAML key and the constructor: (0, 1000] deg/s, held in rad/s.
  const double k1000_deg_s = 1000.0 * (kPi / 180.0);  // 17.45 rad/s, as the reader stores 1000 deg/s
  CascadeParams p;
  p.rate_roll_pitch_max_rad_s = k1000_deg_s;
  p.rate_yaw_max_rad_s = k1000_deg_s;
  EXPECT_NO_THROW(CascadeController(p, kAirframe));
  p.rate_roll_pitch_max_rad_s = std::nextafter(k1000_deg_s, 2.0 * k1000_deg_s);
  EXPECT_THROW(CascadeController(p, kAirframe), std::invalid_argument);
  p = {};
  p.rate_yaw_max_rad_s = 19.0;  // 1089 deg/s: inside the old (0, 20] rad/s, outside (0, 1000] deg/s
  try {
    CascadeController c(p, kAirframe);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("controller.rate_yaw_max_deg_s must be in [1, 1000], got 1088.6"),
              std::string::npos)
        << e.what();
  }
}

TEST(CascadeControllerTest, UpdateRejectsANonPositiveStep) {
  CascadeController c({}, kAirframe);
  EXPECT_THROW(c.Update(HoverState(), Vec3::Zero(), 0.0), std::invalid_argument);
  EXPECT_THROW(c.Update(HoverState(), Vec3::Zero(), std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
}

// ---------------------------------------------------------------------------------------
// Closed loop against tests/control/quadrotor_test_plant.hpp at 400 Hz.

TEST(CascadeControllerTest, HoverFromADisturbedAttitudeHoldsAltitudeWithin5cmFor60s) {
  core::RigidBodyState s0 = HoverState(0.5);
  s0.q_WB = s0.q_WB * Quat(Eigen::AngleAxisd(0.2, Vec3(1.0, 1.0, 0.0).normalized()));
  s0.w_WB_B = Vec3(1.0, -0.5, 0.3);
  test::QuadrotorTestPlant plant(kAirframe, s0);
  plant.set_flip_quaternion_sign(true);
  CascadeController c({}, kAirframe);
  c.Reset(plant.state());
  double max_dz = 0.0;
  Fly(plant, c, Vec3::Zero(), 60.0, [&](double, const core::RigidBodyState& s) {
    max_dz = std::max(max_dz, std::abs(s.p_WB.z() - s0.p_WB.z()));
  });
  EXPECT_LT(max_dz, 0.05);
  EXPECT_LT(plant.state().v_WB.norm(), 1e-3);
  EXPECT_LT(TiltOf(plant.state().q_WB), 1e-3);
}

TEST(CascadeControllerTest, HorizontalVelocityStepSettlesWithin3sAndOvershootsAtMost10Percent) {
  test::QuadrotorTestPlant plant(kAirframe, HoverState());
  CascadeController c({}, kAirframe);
  c.Reset(plant.state());
  const Vec3 v_sp(5.0 * std::cos(0.3), 5.0 * std::sin(0.3), 0.0);
  const StepResponse r = FlyStep(plant, c, v_sp, 20.0);
  EXPECT_LE(r.settle_s, 3.0);
  EXPECT_LE(r.overshoot, 0.10);
  EXPECT_LT(r.max_cross_mps, 0.1);
  EXPECT_LE(r.max_tilt_rad, c.params().max_tilt_rad + 2.0 * kPi / 180.0);
  RecordProperty("settle_s", std::to_string(r.settle_s));
  RecordProperty("overshoot", std::to_string(r.overshoot));
}

TEST(CascadeControllerTest, StepAtAYawOf170DegreesWorksWhicheverSignTheQuaternionHas) {
  // +170 deg with the plant handing out -q every other step; -170 deg, where Eigen's
  // matrix-to-quaternion conversion gives the setpoint the opposite sign to the state.
  for (const auto& [yaw_deg, flip] : {std::pair{170.0, true}, std::pair{-170.0, false}}) {
    SCOPED_TRACE(yaw_deg);
    const double yaw = yaw_deg * kPi / 180.0;
    test::QuadrotorTestPlant plant(kAirframe, HoverState(yaw));
    plant.set_flip_quaternion_sign(flip);
    CascadeController c({}, kAirframe);
    c.Reset(plant.state());
    const StepResponse r = FlyStep(plant, c, Vec3(0.0, -5.0, 0.0), 20.0);
    EXPECT_LE(r.settle_s, 3.0);
    EXPECT_LE(r.overshoot, 0.10);
    EXPECT_LE(r.max_tilt_rad, c.params().max_tilt_rad + 2.0 * kPi / 180.0);
    EXPECT_LT(AngleBetween(YawOf(plant.state().q_WB), yaw), 1.0 * kPi / 180.0);
  }
}

TEST(CascadeControllerTest, CrosswindOf5mpsIsRejectedWithin5s) {
  test::QuadrotorTestPlant plant(kAirframe, HoverState(0.2));
  plant.set_wind_W(Vec3(-3.0, 4.0, 0.0));  // 5 m/s
  CascadeController c({}, kAirframe);
  c.Reset(plant.state());
  double max_error_after_5s = 0.0;
  Fly(plant, c, Vec3::Zero(), 30.0, [&](double t, const core::RigidBodyState& s) {
    if (t >= 5.0) max_error_after_5s = std::max(max_error_after_5s, s.v_WB.norm());
  });
  EXPECT_LT(max_error_after_5s, 0.1);
  RecordProperty("max_error_after_5s_mps", std::to_string(max_error_after_5s));
}

TEST(CascadeControllerTest, ImpossibleClimbSaturatesWithoutNanFlipOrIntegratorRunaway) {
  CascadeParams p;
  p.max_ascent_rate_mps = 60.0;  // let 50 m/s through to the loop
  test::QuadrotorTestPlant plant(kAirframe, HoverState(0.3));
  CascadeController c(p, kAirframe);
  c.Reset(plant.state());
  double max_tilt = 0.0, max_int = 0.0;
  Fly(plant, c, Vec3(0.0, 0.0, 50.0), 30.0, [&](double, const core::RigidBodyState& s) {
    max_tilt = std::max(max_tilt, TiltOf(s.q_WB));
    max_int = std::max(max_int, c.velocity_integral().norm());
  });
  EXPECT_LT(max_tilt, 2.0 * kPi / 180.0);
  EXPECT_LT(max_int, 1.0);  // the clamp is 5 m/s^2: the anti-windup, not the clamp, holds it
  EXPECT_LT(c.rate_integral().norm(), 1.0);
  // Saturated at T_max: terminal climb where T_max - m g = 0.5 rho S_top v^2.
  const double thrust_max = p.thrust_max_fraction * 4.0 * kAirframe.RotorThrust_n(kAirframe.rotor_speed_max_rad_s);
  const double v_terminal = std::sqrt(2.0 * (thrust_max - kWeight) /
                                      (kAirframe.air_density_kg_m3 * kAirframe.drag_area_top_m2));
  EXPECT_NEAR(plant.state().v_WB.z() / v_terminal, 1.0, 0.01);
  // Back to hover: recovers within 5 s.
  double last_off = 0.0;
  Fly(plant, c, Vec3::Zero(), 10.0, [&](double t, const core::RigidBodyState& s) {
    if (s.v_WB.norm() > 0.1) last_off = t;
  });
  EXPECT_LE(last_off, 5.0);
}

TEST(CascadeControllerTest, ImpossibleHorizontalSetpointKeepsTheIntegratorsBoundedAndRecovers) {
  const CascadeParams p;
  test::QuadrotorTestPlant plant(kAirframe, HoverState());
  CascadeController c(p, kAirframe);
  c.Reset(plant.state());
  double max_int = 0.0;
  Fly(plant, c, Vec3(50.0, 0.0, 0.0), 60.0, [&](double, const core::RigidBodyState&) {
    max_int = std::max(max_int, c.velocity_integral().norm());
  });
  EXPECT_LT(max_int, 1.0);  // far inside the 5 m/s^2 clamp
  // At the tilt limit with F_z = m g: terminal speed where m g tan(tilt) = 0.5 rho S_side v^2.
  const double v_terminal = std::sqrt(2.0 * kWeight * std::tan(p.max_tilt_rad) /
                                      (kAirframe.air_density_kg_m3 * kAirframe.drag_area_side_m2));
  EXPECT_NEAR(plant.state().v_WB.x() / v_terminal, 1.0, 0.01);
  // Reachable again: back to 5 m/s without large overshoot.
  const StepResponse r = FlyStep(plant, c, Vec3(5.0, 0.0, 0.0), 20.0);
  EXPECT_LE(r.overshoot_mps, 0.5);  // below 5 m/s by <= 10 %
  EXPECT_LE(r.settle_s, 6.0);
}

TEST(CascadeControllerTest, BackCalculationBoundsTheIntegratorWhenItAloneSaturatesTheTilt) {
  // A wind 0.9 m/s beyond the airspeed the tilt limit can hold (31.95 m/s with the
  // calibrated side drag area): the UAV drifts at ~0.9 m/s, a P demand below the limit, so
  // only the integrator pushes past it.
  const CascadeParams p;
  const double a_max = core::kGravity * std::tan(p.max_tilt_rad);  // 6.87 m/s^2
  const double airspeed_max = std::sqrt(2.0 * kWeight * std::tan(p.max_tilt_rad) /
                                        (kAirframe.air_density_kg_m3 * kAirframe.drag_area_side_m2));
  const double wind = airspeed_max + 0.9;
  auto fly = [wind](double anti_windup_scale, double* max_int, double* drift) {
    CascadeParams p;
    p.anti_windup_scale = anti_windup_scale;
    p.velocity_integrator_max_mps2 = 20.0;  // out of the way
    test::QuadrotorTestPlant plant(kAirframe, HoverState());
    plant.set_wind_W(Vec3(wind, 0.0, 0.0));
    CascadeController c(p, kAirframe);
    c.Reset(plant.state());
    *max_int = 0.0;
    Fly(plant, c, Vec3::Zero(), 60.0, [&](double, const core::RigidBodyState&) {
      *max_int = std::max(*max_int, c.velocity_integral().norm());
    });
    *drift = plant.state().v_WB.x();
    // The wind drops to 10 m/s: the integrator must unwind.
    plant.set_wind_W(Vec3(10.0, 0.0, 0.0));
    double last_off = 0.0;
    Fly(plant, c, Vec3::Zero(), 30.0, [&](double t, const core::RigidBodyState& s) {
      if (s.v_WB.norm() > 0.1) last_off = t;
    });
    return last_off;
  };
  double max_int = 0.0, drift = 0.0;
  const double recovery_s = fly(p.anti_windup_scale, &max_int, &drift);
  EXPECT_NEAR(drift, wind - airspeed_max, 0.01 * airspeed_max);
  EXPECT_LT(max_int, a_max);
  EXPECT_LT(recovery_s, 15.0);
  // Without the back-calculation the same flight winds the integrator up to its clamp.
  double max_int_no_aw = 0.0;
  fly(0.0, &max_int_no_aw, &drift);
  EXPECT_NEAR(max_int_no_aw, 20.0, 1e-9);
}

}  // namespace
}  // namespace firetrack::control
