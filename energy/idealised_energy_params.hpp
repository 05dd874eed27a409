#pragma once
// The paper's per-step energy constants (Table I), DESIGN section 9.

namespace firetrack::energy {

struct IdealisedEnergyParams {
  double initial_energy_j = 1e6;      // E_t per UAV [J]
  double hover_energy_j = 138.24;     // per step without motion [J]
  double altitude_energy_j = 164.16;  // per step with an altitude change [J]
  double linear_energy_j = 109.44;    // per step with horizontal motion only [J]
  double motion_threshold_m = 1e-3;   // a displacement above this counts as motion [m]
};

}  // namespace firetrack::energy
