#pragma once
// The paper's per-step energy model (Table I, docs/design.md section 9).

#include "core/types.hpp"
#include "energy/idealised_energy_params.hpp"

namespace firetrack::energy {

enum class StepKind { kHover, kLinear, kAltitude };

/// Altitude if |dz| > threshold, else linear if the horizontal move > threshold, else hover.
StepKind ClassifyStep(const IdealisedEnergyParams& params, const core::Vec3& displacement_m);

/// Energy one step of that kind costs [J].
double StepEnergy_j(const IdealisedEnergyParams& params, StepKind kind);

/// Shortcut: StepEnergy_j(ClassifyStep(...)).
inline double StepEnergy_j(const IdealisedEnergyParams& params, const core::Vec3& displacement_m) {
  return StepEnergy_j(params, ClassifyStep(params, displacement_m));
}

}  // namespace firetrack::energy
