#include "energy/idealised_energy.hpp"

#include <cmath>

namespace firetrack::energy {

StepKind ClassifyStep(const IdealisedEnergyParams& params, const core::Vec3& displacement_m) {
  if (std::abs(displacement_m.z()) > params.motion_threshold_m) return StepKind::kAltitude;
  if (displacement_m.head<2>().norm() > params.motion_threshold_m) return StepKind::kLinear;
  return StepKind::kHover;
}

double StepEnergy_j(const IdealisedEnergyParams& params, StepKind kind) {
  switch (kind) {
    case StepKind::kAltitude:
      return params.altitude_energy_j;
    case StepKind::kLinear:
      return params.linear_energy_j;
    case StepKind::kHover:
      break;
  }
  return params.hover_energy_j;
}

}  // namespace firetrack::energy
