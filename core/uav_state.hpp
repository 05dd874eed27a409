#pragma once
// Mutable state of one UAV, shared by dynamics, energy, control and sim.

#include "core/types.hpp"

namespace firetrack::core {

struct UavState {
  Vec3 p_WB = Vec3::Zero();  // position of the body in W [m]; z is height above flat ground
  Vec3 v_WB = Vec3::Zero();  // velocity of the body in W [m/s]
  double energy_j = 0.0;     // energy left in the battery [J]
  bool crashed = false;      // stopped for good: covers nothing, draws no energy
};

}  // namespace firetrack::core
