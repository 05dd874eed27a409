#include "energy/idealised_energy_params.hpp"

#include "core/param_table.hpp"

namespace firetrack::energy {

const core::ParamTable<IdealisedEnergyParams>& IdealisedEnergyParamTable() {
  static const core::ParamTable<IdealisedEnergyParams> table = [] {
    using core::Closed, core::OpenClosed;
    using P = IdealisedEnergyParams;
    core::ParamTable<P> t("energy");
    t.Real("initial_energy_j", &P::initial_energy_j, "J", Closed(1, 1e12), "energy per UAV at launch (Table I)");
    t.Real("hover_energy_j", &P::hover_energy_j, "J", Closed(0, 1e9), "cost of a step without motion (Table I)");
    t.Real("altitude_energy_j", &P::altitude_energy_j, "J", Closed(0, 1e9),
           "cost of a step with an altitude change (Table I)");
    t.Real("linear_energy_j", &P::linear_energy_j, "J", Closed(0, 1e9),
           "cost of a step with horizontal motion only (Table I)");
    return t;
  }();
  return table;
}

}  // namespace firetrack::energy
