#include "energy/rotor_power_params.hpp"

#include "core/param_table.hpp"

namespace firetrack::energy {

const core::ParamTable<RotorPowerParams>& RotorPowerParamTable() {
  static const core::ParamTable<RotorPowerParams> table = [] {
    using core::Closed, core::OpenClosed;
    using P = RotorPowerParams;
    core::ParamTable<P> t("power");
    t.Real("induced_power_factor", &P::induced_power_factor, "-", Closed(0, 1),
           "k in (1 + k) T v_i: tip loss and uneven inflow");
    t.Real("profile_drag_coefficient", &P::profile_drag_coefficient, "-", Closed(0, 0.1),
           "delta, mean blade drag coefficient of the profile power (delta / 8) rho s A U_tip^3");
    t.Real("solidity", &P::solidity, "-", Closed(0.001, 1), "s, blade area over disc area");
    t.Real("electrical_efficiency", &P::electrical_efficiency, "-", Closed(0.01, 1),
           "eta, shaft power over battery power (motor x ESC)");
    t.Real("avionics_power_w", &P::avionics_power_w, "W", Closed(0, 1000),
           "constant electrical draw besides the rotors");
    return t;
  }();
  return table;
}

}  // namespace firetrack::energy
