#pragma once
// Mutable state of one UAV, shared by dynamics, energy, control and sim.

#include "core/types.hpp"

namespace firetrack::core {

/// Why a UAV stopped for good.
enum class CrashCause { kNone, kTilt, kGround, kEnergy };

/// "none", "tilt", "ground", "energy" (the per-UAV `crash_cause` of metrics.json).
constexpr const char* CrashCauseName(CrashCause c) {
  switch (c) {
    case CrashCause::kTilt: return "tilt";
    case CrashCause::kGround: return "ground";
    case CrashCause::kEnergy: return "energy";
    case CrashCause::kNone: break;
  }
  return "none";
}

struct UavState {
  Vec3 p_WB = Vec3::Zero();      // position of the body in W [m]; z is height above flat ground
  Vec3 v_WB = Vec3::Zero();      // velocity of the body in W [m/s]
  Quat q_WB = Quat::Identity();  // attitude (kinematic fleet: always level)
  double max_tilt_rad = 0.0;     // largest tilt of z_B from +z_W so far (rigid body: every physics step)
  double energy_j = 0.0;         // energy left in the battery [J]
  bool crashed = false;          // stopped for good: covers nothing, draws no energy
  CrashCause crash_cause = CrashCause::kNone;
};

}  // namespace firetrack::core
