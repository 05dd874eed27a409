#include "control/motor_mixer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/rng.hpp"
#include "tests/control/quadrotor_test_plant.hpp"

namespace firetrack::control {
namespace {

using core::Vec3;
using core::Vec4;
using test::RotorWrench;

const core::AirframeParams kAirframe{};
const double kFMin = kAirframe.RotorThrust_n(kAirframe.rotor_speed_min_rad_s);  // 0.36 N
const double kFMax = kAirframe.RotorThrust_n(kAirframe.rotor_speed_max_rad_s);  // 10.50 N
const double kWeight = kAirframe.mass_kg * core::kGravity;                        // 17.78 N

// Every command lies within the airframe's speed limits.
void ExpectWithinSpeedLimits(const Allocation& a) {
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(std::isfinite(a.w_rad_s[i]));
    EXPECT_GE(a.w_rad_s[i], kAirframe.rotor_speed_min_rad_s);
    EXPECT_LE(a.w_rad_s[i], kAirframe.rotor_speed_max_rad_s);
  }
}

TEST(MotorMixerTest, UnsaturatedCommandsReproduceTheRequestedThrustAndTorque) {
  // Inverse property against the geometry of core::AirframeParams (not the mixer's matrix).
  const MotorMixer mixer(kAirframe);
  core::Rng rng(7);
  for (int k = 0; k < 1000; ++k) {
    const double T = rng.Uniform(0.3, 0.7) * mixer.full_thrust_n();
    const Vec3 tau(rng.Uniform(-0.5, 0.5), rng.Uniform(-0.5, 0.5), rng.Uniform(-0.05, 0.05));
    const Allocation a = mixer.Allocate(T, tau);
    ASSERT_FALSE(a.saturated()) << "k = " << k;
    const Vec4 wrench = RotorWrench(kAirframe, a.w_rad_s);
    EXPECT_NEAR(wrench[0], T, 1e-9);
    EXPECT_NEAR(wrench[1], tau.x(), 1e-9);
    EXPECT_NEAR(wrench[2], tau.y(), 1e-9);
    EXPECT_NEAR(wrench[3], tau.z(), 1e-9);
  }
}

TEST(MotorMixerTest, ForwardMapAgreesWithTheAirframeGeometry) {
  const MotorMixer mixer(kAirframe);
  const Vec4 w(300.0, 350.0, 280.0, 410.0);
  const Vec4 f = kAirframe.thrust_coefficient * w.cwiseProduct(w);
  const Vec4 expected = RotorWrench(kAirframe, w);
  EXPECT_LT((mixer.Wrench(f) - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(MotorMixerTest, TorqueSignsSpeedUpTheRotorsThePhysicsSays) {
  const MotorMixer mixer(kAirframe);
  const double T = kWeight;
  // +tau_x (roll right side down, FLU): the left rotors (RL, FL at y > 0) push harder.
  Vec4 w = mixer.Allocate(T, Vec3(0.2, 0.0, 0.0)).w_rad_s;
  EXPECT_GT(w[1], w[0]);
  EXPECT_GT(w[2], w[3]);
  // +tau_y (nose down): the rear rotors (RL, RR at x < 0) push harder.
  w = mixer.Allocate(T, Vec3(0.0, 0.2, 0.0)).w_rad_s;
  EXPECT_GT(w[1], w[0]);
  EXPECT_GT(w[3], w[2]);
  // +tau_z (yaw left): the CW rotors (FL, RR), whose reaction is +k_m w^2, spin faster.
  w = mixer.Allocate(T, Vec3(0.0, 0.0, 0.02)).w_rad_s;
  EXPECT_GT(w[2], w[0]);
  EXPECT_GT(w[3], w[1]);
}

TEST(MotorMixerTest, RollPitchSaturationKeepsTheCollectiveAndScalesTheTorque) {
  const MotorMixer mixer(kAirframe);
  const Vec3 tau(3.0, -4.0, 0.0);  // far beyond the ~3.9 N m the hover collective leaves
  const Allocation a = mixer.Allocate(kWeight, tau);
  ASSERT_TRUE(a.saturated());
  EXPECT_FALSE(a.collective_clamped);
  EXPECT_GT(a.roll_pitch_scale, 0.0);
  EXPECT_LT(a.roll_pitch_scale, 1.0);
  const Vec4 wrench = RotorWrench(kAirframe, a.w_rad_s);
  EXPECT_NEAR(wrench[0], kWeight, 1e-9);
  EXPECT_NEAR(wrench[1], a.roll_pitch_scale * tau.x(), 1e-9);
  EXPECT_NEAR(wrench[2], a.roll_pitch_scale * tau.y(), 1e-9);
  // The largest factor: some rotor sits on a limit.
  const double lowest = a.thrust_n.minCoeff(), highest = a.thrust_n.maxCoeff();
  EXPECT_TRUE(std::abs(lowest - kFMin) < 1e-9 || std::abs(highest - kFMax) < 1e-9);
  ExpectWithinSpeedLimits(a);
}

TEST(MotorMixerTest, YawGetsOnlyTheRoomRollAndPitchLeave) {
  const MotorMixer mixer(kAirframe);
  const Vec3 tau(0.5, 0.3, 5.0);  // roll/pitch fit, the yaw request is ~17x the authority
  const Allocation a = mixer.Allocate(kWeight, tau);
  EXPECT_EQ(a.roll_pitch_scale, 1.0);
  EXPECT_GT(a.yaw_scale, 0.0);
  EXPECT_LT(a.yaw_scale, 1.0);
  const Vec4 wrench = RotorWrench(kAirframe, a.w_rad_s);
  EXPECT_NEAR(wrench[0], kWeight, 1e-9);
  EXPECT_NEAR(wrench[1], tau.x(), 1e-9);
  EXPECT_NEAR(wrench[2], tau.y(), 1e-9);
  EXPECT_NEAR(wrench[3], a.yaw_scale * tau.z(), 1e-9);
  ExpectWithinSpeedLimits(a);
}

TEST(MotorMixerTest, TheScaleIsOneUpToTheLimitAndContinuousBeyondIt) {
  // Roll torque tau: the mixer adds +-tau / (4 |y|) to two rotors each, so at the hover
  // collective f = W / 4 the rotors reach f_min at tau* = 4 |y| (f - f_min) (f_min is nearer
  // than f_max: 4.1 N against 6.1 N). Up to tau* the scale is 1 and the torque delivered
  // whole; beyond it the scale is tau* / tau (the rotors pinned at f_min), continuous at
  // tau*. Checked on a grid through tau* to 1e-9 relative, and at tau* (1 +- 1e-12).
  const MotorMixer mixer(kAirframe);
  const double f = 0.25 * kWeight;
  const double arm_y = std::abs(kAirframe.RotorPosition_B(0).y());
  const double tau_star = 4.0 * arm_y * (f - kFMin);
  ASSERT_LT(f - kFMin, kFMax - f);
  for (double ratio : {0.5, 0.9, 0.999, 1.0 - 1e-12, 1.0 + 1e-12, 1.001, 1.1, 2.0, 10.0}) {
    const double tau = ratio * tau_star;
    const Allocation a = mixer.Allocate(kWeight, Vec3(tau, 0.0, 0.0));
    const double expected = std::min(1.0, tau_star / tau);
    EXPECT_NEAR(a.roll_pitch_scale, expected, 1e-9) << ratio;
    EXPECT_EQ(a.yaw_scale, 1.0) << ratio;
    EXPECT_GE(a.thrust_n.minCoeff(), kFMin) << ratio;
    EXPECT_LE(a.thrust_n.maxCoeff(), kFMax) << ratio;
    EXPECT_NEAR(RotorWrench(kAirframe, a.w_rad_s)[1], expected * tau, 1e-9 * tau_star) << ratio;
    if (ratio < 1.0 - 1e-9) {
      EXPECT_EQ(a.roll_pitch_scale, 1.0) << ratio;
      EXPECT_FALSE(a.saturated()) << ratio;
    }
    if (ratio > 1.0 + 1e-9) {
      EXPECT_TRUE(a.saturated()) << ratio;
      EXPECT_NEAR(a.thrust_n.minCoeff(), kFMin, 1e-12 * kFMax) << ratio;
    }
  }
}

TEST(MotorMixerTest, CollectiveBeyondTheRotorRangeIsClampedBeforeAnyTorque) {
  const MotorMixer mixer(kAirframe);
  const Allocation high = mixer.Allocate(10.0 * kWeight, Vec3(0.3, 0.0, 0.0));
  EXPECT_TRUE(high.collective_clamped);
  EXPECT_EQ(high.roll_pitch_scale, 0.0);  // no room left above full thrust
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(high.w_rad_s[i], kAirframe.rotor_speed_max_rad_s, 1e-9);
  const Allocation low = mixer.Allocate(-5.0, Vec3(0.0, 0.0, -0.01));
  EXPECT_TRUE(low.collective_clamped);
  EXPECT_EQ(low.yaw_scale, 0.0);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(low.w_rad_s[i], kAirframe.rotor_speed_min_rad_s, 1e-9);
}

TEST(MotorMixerTest, CommandsNeverLeaveTheSpeedLimitsWhateverTheRequest) {
  const MotorMixer mixer(kAirframe);
  core::Rng rng(11);
  for (int k = 0; k < 5000; ++k) {
    const double scale = std::pow(10.0, rng.Uniform(-3.0, 4.0));
    const double T = rng.Uniform(-0.5, 2.0) * mixer.full_thrust_n();
    const Vec3 tau = scale * Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    const Allocation a = mixer.Allocate(T, tau);
    ExpectWithinSpeedLimits(a);
    // Thrust priority: the collective survives whenever it was achievable.
    if (!a.collective_clamped) {
      EXPECT_NEAR(RotorWrench(kAirframe, a.w_rad_s)[0], T, 1e-9 * mixer.full_thrust_n());
    }
    EXPECT_GE(a.roll_pitch_scale, 0.0);
    EXPECT_LE(a.roll_pitch_scale, 1.0);
    EXPECT_GE(a.yaw_scale, 0.0);
    EXPECT_LE(a.yaw_scale, 1.0);
  }
}

TEST(MotorMixerTest, ConstructorRejectsAnAirframeThatCannotBeAllocated) {
  core::AirframeParams a;
  a.arm_length_m = 0.0;
  EXPECT_THROW(MotorMixer{a}, std::invalid_argument);
  a = {};
  a.torque_coefficient = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(MotorMixer{a}, std::invalid_argument);
  a = {};
  a.rotor_speed_max_rad_s = a.rotor_speed_min_rad_s;
  try {
    MotorMixer m(a);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("need rotors.speed_min_rad_s < rotors.speed_max_rad_s"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace firetrack::control
