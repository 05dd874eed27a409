#include "config/experiment_schema.hpp"

#include "core/param_table.hpp"
#include "optimizer/nsga2_settings.hpp"

namespace firetrack::config {
namespace {

core::Verdict PopulationVerdict(const OptimizerSection& o) {
  const int population = o.nsga2.population;
  if (o.initial_gains.size() >= static_cast<std::size_t>(population)) {
    return core::ParamVerdict{{"optimizer.initial_gains", "optimizer.population"},
                              "optimizer.initial_gains may have at most population - 1 = " +
                                  std::to_string(population - 1) + " entries, got " +
                                  std::to_string(o.initial_gains.size())};
  }
  if (InitialCount(o) >= static_cast<std::size_t>(population)) {
    return core::ParamVerdict{{"optimizer.initial_field_scales", "optimizer.initial_gains", "optimizer.population"},
                              "optimizer.initial_gains x (1 + initial_field_scales) = " +
                                  std::to_string(InitialCount(o)) + " warm-start individuals, at most population - 1 = " +
                                  std::to_string(population - 1)};
  }
  return std::nullopt;
}

core::Verdict FlightVerdict(const ExperimentConfig& e) {
  if (const std::string problem = FlightProblem(e); !problem.empty()) {
    return core::ParamVerdict{{"energy", "dynamics"}, problem};
  }
  return std::nullopt;
}

}  // namespace

std::size_t InitialCount(const OptimizerSection& o) {
  return o.initial_gains.size() * (1 + o.initial_field_scales.size());
}

core::Gains ScaleField(const core::Gains& gains, double scale) {
  core::Gains scaled = gains;
  for (int i = 0; i < kScaledFieldCoefficients; ++i) scaled.c[static_cast<std::size_t>(i)] *= scale;
  return scaled;
}

std::string FlightProblem(const ExperimentConfig& e) {
  if (e.energy == sim::EnergyModel::kPhysical && e.dynamics != sim::Dynamics::kRigidBody) {
    return "physical energy needs dynamics rigid-body (it integrates rotor power)";
  }
  return {};
}

const core::ParamTable<OptimizerSection>& OptimizerParamTable() {
  static const core::ParamTable<OptimizerSection> table = [] {
    using core::Closed;
    using O = OptimizerSection;
    core::ParamTable<O> t("optimizer");
    t.Embed(optimizer::Nsga2ParamTable(), &O::nsga2);
    t.Integer("generations", &O::generations, Closed(1, 100000), "generations evolved (Table I: 20)");
    t.Custom("initial_gains", "-", "list of gains names or files, at most population - 1",
             "placed in the initial population in place of as many random individuals (see below)",
             [](const O& o) {
               std::string text = "`";
               text += core::FormatList(o.initial_gains);
               text += "`";
               return text;
             });
    t.Custom("initial_field_scales", "-", "list of numbers in (0, 100]",
             "each initial gains set enters again per scale, c1..c8 times the scale (see below)",
             [](const O& o) {
               std::string text = "`[";
               for (std::size_t i = 0; i < o.initial_field_scales.size(); ++i) {
                 text += (i ? ", " : "") + core::FormatNumber(o.initial_field_scales[i]);
               }
               text += "]`";
               return text;
             });
    t.AddCheck(PopulationVerdict);
    return t;
  }();
  return table;
}

const core::ParamTable<ExperimentConfig>& ExperimentSchema() {
  static const core::ParamTable<ExperimentConfig> table = [] {
    using core::Closed, core::OpenClosed;
    using E = ExperimentConfig;
    core::ParamTable<E> t;
    t.Text("name", &E::name, "label for reports");
    t.Integer("uav_count", &E::uav_count, Closed(1, 200),
              "UAVs in every run; replaces each scenario's `fleet.uav_count` (Table I: 15)");
    t.Integer("steps", &E::steps, Closed(1, 1e6), "steps per run; replaces each scenario's `steps` (paper: 6000)");
    t.Real("dt_s", &E::dt_s, "s", Closed(0.01, 60), "time step; replaces each scenario's `dt_s`");
    t.Custom("train_scenarios", "-", "list of 1 to 1000 scenario names or files",
             "the fitness averages (FC, RE) over these",
             [](const E& e) { return core::FormatList(e.train_scenarios); });
    t.Custom("test_scenarios", "-", "list of 0 to 1000 scenario names or files",
             "flown with the evolved gains only, never trained on",
             [](const E& e) { return core::FormatList(e.test_scenarios); });
    t.Custom("transfer_scenarios", "-", "list of 0 to 1000 scenario names or files",
             "fires the gains were not tuned for (e.g. the FARSITE-grade `ridge`): reproduce flies the tuned gains "
             "on them at the nearest-point rule and reports how they fare (docs/outputs.md, \"reproduce\")",
             [](const E& e) { return core::FormatList(e.transfer_scenarios); });
    t.Integer("ablation_uav_count", &E::ablation_uav_count, Closed(1, 200),
              "fleet size of the reduced-fleet comparison (paper: 8)");
    t.Choice("dynamics", &E::dynamics, {"kinematic", "rigid-body"},
             "how every run's fleet moves: the paper's instant velocity, or Bullet rigid bodies under the "
             "cascade (each scenario's `rigid_body.airframe`)");
    t.Choice("energy", &E::energy, {"idealised", "physical"},
             "how every run pays: Table I's constants, or rotor power into the battery (rigid-body only)");
    t.Choice("field_mode", &E::field_mode, {"scenario", "paper", "smooth"},
             "the potential field's mode in every run: each scenario's `control.field_mode`, or `paper` / "
             "`smooth` for all (docs/model.md, \"Field modes\")");
    t.AddCheck(FlightVerdict);
    t.Embed(OptimizerParamTable(), &E::optimizer);
    return t;
  }();
  return table;
}

}  // namespace firetrack::config
