#include "sim/scenario.hpp"

#include "core/param_table.hpp"

namespace firetrack::sim {
namespace {

std::string Number(double x) { return core::FormatNumber(x); }

core::Verdict LaunchInsideTheAoi(const Scenario& s) {
  if (s.fleet.launch_at_ignition || s.aoi.Contains(s.fleet.launch_center_m)) return std::nullopt;
  return core::ParamVerdict{{"aoi.size_x_m", "aoi.size_y_m", "fleet.launch_center_m"},
                            "fleet.launch_center_m must lie inside the AOI [0, " + Number(s.aoi.size_x_m) +
                                "] x [0, " + Number(s.aoi.size_y_m) + "], got [" +
                                Number(s.fleet.launch_center_m.x()) + ", " + Number(s.fleet.launch_center_m.y()) +
                                "]"};
}

core::Verdict StartInsideTheBand(const Scenario& s) {
  const control::PotentialFieldParams& c = s.control;
  if (s.fleet.start_altitude_m >= c.min_altitude_m && s.fleet.start_altitude_m <= c.max_altitude_m) {
    return std::nullopt;
  }
  return core::ParamVerdict{{"fleet.start_altitude_m", "control.min_altitude_m", "control.max_altitude_m"},
                            "fleet.start_altitude_m must lie in [control.min_altitude_m, control.max_altitude_m] = [" +
                                Number(c.min_altitude_m) + ", " + Number(c.max_altitude_m) + "], got " +
                                Number(s.fleet.start_altitude_m)};
}

}  // namespace

const core::ParamTable<FleetParams>& FleetParamTable() {
  static const core::ParamTable<FleetParams> table = [] {
    using core::Closed, core::OpenClosed;
    using F = FleetParams;
    core::ParamTable<F> t("fleet");
    t.Integer("uav_count", &F::uav_count, Closed(1, 200), "number of UAVs n (Table I: 15)");
    t.Real("start_altitude_m", &F::start_altitude_m, "m", Closed(1, 1e4),
           "deployment altitude = initial coverage radius")
        .Note("within [`control.min_altitude_m`, `control.max_altitude_m`]");
    t.Vector("launch_center_m", &F::launch_center_m, "m", core::kAnyFinite,
             "centre of the hexagonal launch packing; giving it stops launching at the ignition centre")
        .RangeText("point inside the AOI")
        .DefaultNote("the ignition centre")
        .AfterSet([](F& f) { f.launch_at_ignition = false; });
    t.Real("collision_distance_m", &F::collision_distance_m, "m", Closed(0, 100),
           "kinematic runs: UAV centres closer than this count as a collision");
    return t;
  }();
  return table;
}

const core::ParamTable<RigidBodySettings>& RigidBodyParamTable() {
  static const core::ParamTable<RigidBodySettings> table = [] {
    using core::Closed;
    using R = RigidBodySettings;
    core::ParamTable<R> t("rigid_body");
    t.Text("airframe", &R::airframe,
           "the vehicle flown under `--dynamics rigid-body` (`--airframe` overrides it)")
        .RangeText("airframe name or file");
    t.Real("physics_hz", &R::physics_hz, "Hz", Closed(50, 10000),
           "fixed physics and low-level control rate; `dt_s x physics_hz` is rounded to whole steps "
           "(`--physics-hz` overrides it)");
    t.Real("wind_on_uav_scale", &R::wind_on_uav_scale, "-", Closed(0, 10),
           "the UAVs feel the fire's wind (`fire.wind_speed_mps` towards `fire.wind_direction_deg`) times this; "
           "0 flies in still air");
    t.Real("power_sample_hz", &R::power_sample_hz, "Hz", Closed(1, 10000),
           "physical energy: the rotor power model is evaluated every round(physics_hz / this) physics steps (at "
           "least every step) and held in between; 100 at 400 Hz physics changes a run's mean power by about 1e-5 "
           "and quarters the model's cost (docs/model.md)");
    t.Real("wind_sample_hz", &R::wind_sample_hz, "Hz", Closed(1, 10000),
           "with turbulence, gusts or shear: each UAV's wind is sampled every round(physics_hz / this) physics steps "
           "(at least every step) and held in between (docs/model.md, \"Wind\")");
    t.Custom("gusts", "-", "list of 0 to 1000 gusts",
             "discrete 1-cosine gusts (MIL-F-8785C), each met by every UAV at its start time",
             [](const R& r) { return r.gusts.empty() ? std::string("none") : std::to_string(r.gusts.size()) + " gusts"; },
             [](const R& r) -> core::Verdict {
               for (std::size_t i = 0; i < r.gusts.size(); ++i) {
                 if (core::Verdict v = wind::GustParamTable().CheckAll(r.gusts[i])) {
                   v->message = "rigid_body.gusts[" + std::to_string(i) + "]." + v->message;
                   for (std::string& key : v->keys) key = "rigid_body.gusts";
                   return v;
                 }
               }
               return std::nullopt;
             });
    t.DocRows(wind::GustParamTable(), "rigid_body.gusts[i]");
    t.Embed(wind::TurbulenceParamTable(), &R::turbulence, "rigid_body");
    t.Embed(wind::ShearParamTable(), &R::shear, "rigid_body");
    return t;
  }();
  return table;
}

const core::ParamTable<Scenario>& ScenarioParamTable() {
  static const core::ParamTable<Scenario> table = [] {
    using core::Closed, core::OpenClosed;
    core::ParamTable<Scenario> t;
    t.Text("name", &Scenario::name, "scenario name used in outputs").Required();
    t.Unsigned("seed", [](auto& s) -> auto& { return s.fire.seed; },
               "draws the heat sources (positions, intensities)");
    t.Integer("steps", &Scenario::steps, Closed(1, 1e6), "high-level steps per run (paper: 6000)");
    t.Real("dt_s", &Scenario::dt_s, "s", Closed(0.01, 60), "high-level time step (the paper's \"time step\")");
    return t;
  }();
  return table;
}

const core::ParamTable<Scenario>& ScenarioSchema() {
  static const core::ParamTable<Scenario> table = [] {
    core::ParamTable<Scenario> t = ScenarioParamTable();
    t.Embed(core::AoiParamTable(), &Scenario::aoi);
    t.Embed(fire::FireParamTable(), &Scenario::fire);
    t.Embed(FleetParamTable(), &Scenario::fleet);
    t.Embed(control::PotentialFieldParamTable(), &Scenario::control);
    t.Embed(energy::IdealisedEnergyParamTable(), &Scenario::energy);
    t.Embed(RigidBodyParamTable(), &Scenario::rigid_body);
    t.AddCheck([](const Scenario& s) { return fire::FireAoiVerdict(s.fire, s.aoi); });
    t.AddCheck(LaunchInsideTheAoi);
    t.AddCheck(StartInsideTheBand);
    return t;
  }();
  return table;
}

core::Verdict ScenarioVerdict(const Scenario& scenario) { return ScenarioSchema().CheckAll(scenario); }

}  // namespace firetrack::sim
