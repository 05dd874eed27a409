#pragma once
// The paper's per-step energy constants (Table I), docs/design.md section 9: the scenario file's
// energy section. Keys, units and ranges: IdealisedEnergyParamTable() (docs/configuration.md).

#include "core/param_table_fwd.hpp"

namespace firetrack::energy {

struct IdealisedEnergyParams {
  double initial_energy_j = 1e6;      // E_t per UAV [J], (0, 1e12] (Table I)
  double hover_energy_j = 138.24;     // per step without motion [J], [0, 1e9] (Table I)
  double altitude_energy_j = 164.16;  // per step with an altitude change [J], [0, 1e9] (Table I)
  double linear_energy_j = 109.44;    // per step with horizontal motion only [J], [0, 1e9] (Table I)
  double motion_threshold_m = 1e-3;   // a displacement above this counts as motion [m] (not a YAML key)
};

/// The scenario file's energy keys (energy/idealised_energy_params.cpp).
const core::ParamTable<IdealisedEnergyParams>& IdealisedEnergyParamTable();

}  // namespace firetrack::energy
