#include "control/potential_field_params.hpp"

#include "core/param_table.hpp"

namespace firetrack::control {

const core::ParamTable<PotentialFieldParams>& PotentialFieldParamTable() {
  static const core::ParamTable<PotentialFieldParams> table = [] {
    using core::Closed, core::OpenClosed, core::ClosedOpen;
    using P = PotentialFieldParams;
    core::ParamTable<P> t("control");
    t.Integer("boundary_points", &P::boundary_points, Closed(1, 100), "m: boundary points each UAV is attracted by");
    t.Choice("boundary_target", &P::boundary_target, {"nearest", "centroid"},
             "`nearest`: one term per point (the paper); `centroid`: one term of weight m towards the centroid of "
             "the UAV's points");
    t.Choice("field_mode", &P::field_mode, {"paper", "smooth"},
             "`paper`: the saturated resultant is the setpoint (the paper; a relay at equilibrium); `smooth`: the "
             "same terms over a continuous association, stepped implicitly and filtered, without the relay "
             "(docs/model.md, \"Field modes\")");
    t.Real("neighbour_range_m", &P::neighbour_range_m, "m", Closed(0, 1e5),
           "air-to-air range for neighbours, horizontal, inclusive (Table I)");
    t.Real("max_speed_mps", &P::max_speed_mps, "m/s", Closed(0.01, 50),
           "horizontal speed limit of the setpoint (Table I)");
    t.Real("max_climb_rate_mps", &P::max_climb_rate_mps, "m/s", Closed(0.01, 20), "vertical speed limit, both ways");
    t.Real("min_altitude_m", &P::min_altitude_m, "m", ClosedOpen(1, 1e4),
           "lowest allowed altitude (paper section V)")
        .Note("below `max_altitude_m`");
    t.Real("max_altitude_m", &P::max_altitude_m, "m", Closed(2, 1e4), "highest allowed altitude");
    t.AddCheck([](const P& c) -> core::Verdict {
      if (c.min_altitude_m < c.max_altitude_m) return std::nullopt;
      return core::ParamVerdict{{"control.min_altitude_m", "control.max_altitude_m"},
                                "need control.min_altitude_m < control.max_altitude_m, got " +
                                    core::FormatNumber(c.min_altitude_m) + " and " +
                                    core::FormatNumber(c.max_altitude_m)};
    });
    return t;
  }();
  return table;
}

}  // namespace firetrack::control
