#include "config/study_schema.hpp"

#include <cmath>
#include <algorithm>
#include <optional>
#include <stdexcept>

#include "core/gains.hpp"
#include "core/param_table.hpp"
#include "sim/parameter_paths.hpp"
#include "sim/study.hpp"

namespace firetrack::config {
namespace {

constexpr std::string_view kScenarioPrefix = "scenario.";
constexpr std::string_view kAirframePrefix = "airframe.";
constexpr double kMaxExactInteger = 9007199254740992.0;  // 2^53: larger integer ranges are seeds
const std::vector<std::string> kIshigamiFactors{"x1", "x2", "x3"};
constexpr const char* kIshigamiOutput = "y";

core::ParamVerdict On(std::vector<std::string> keys, std::string message) {
  return core::ParamVerdict{std::move(keys), std::move(message)};
}

bool HasRigidBody(const StudyConfig& s) {
  for (sim::Dynamics d : s.dynamics) {
    if (d == sim::Dynamics::kRigidBody) return true;
  }
  return false;
}

core::Verdict MethodVerdict(const StudyConfig& s) {
  if (s.morris.levels % 2 != 0) {
    return On({"morris.levels"}, "morris.levels must be even (the step Delta = p / (2 (p - 1)) then lies on the grid), got " +
                                     std::to_string(s.morris.levels));
  }
  if (s.sobol_second_order) {
    return On({"sobol.second_order"}, "second-order Sobol indices are not computed by this version; set "
                                      "sobol.second_order: false");
  }
  if (s.method != StudyMethod::kOat) {
    for (const StudyParameter& p : s.parameters) {
      if (p.integer) {
        return On({"parameters", "method"}, "parameter " + p.factor.name + " takes integers; only method oat varies "
                                            "integer keys (Morris and Sobol need a continuous factor)");
      }
    }
  }
  return std::nullopt;
}

core::Verdict ModelVerdict(const StudyConfig& s) {
  if (s.model == StudyModel::kIshigami) {
    std::vector<std::string> names;
    for (const StudyParameter& p : s.parameters) names.push_back(p.factor.name);
    if (names != kIshigamiFactors) {
      return On({"parameters", "model"}, "model ishigami takes the parameters x1, x2, x3 in this order, got " +
                                             core::FormatList(names));
    }
    if (s.outputs != std::vector<std::string>{kIshigamiOutput}) {
      return On({"outputs", "model"}, "model ishigami has the one output y");
    }
    return std::nullopt;
  }
  for (const StudyParameter& p : s.parameters) {
    if (std::find(kIshigamiFactors.begin(), kIshigamiFactors.end(), p.factor.name) != kIshigamiFactors.end()) {
      return On({"parameters", "model"}, "parameter " + p.factor.name + " is a factor of model ishigami, not a path "
                                         "of the simulation");
    }
  }
  const bool physical = s.energy == sim::EnergyModel::kPhysical;
  if (physical && !HasRigidBody(s)) {
    return On({"energy", "dynamics"}, "energy physical needs rigid-body among the dynamics");
  }
  for (const std::string& o : s.outputs) {
    if (sim::StudyMetricNeedsPhysical(o) && !physical) {
      return On({"outputs", "energy"}, "output " + o + " needs energy: physical");
    }
  }
  return std::nullopt;
}

// Why `key` (the part of study path `path` after its prefix) resolves to no number, in the
// study's words; "" when it resolves. A list names one element: "airframe.controller.rate_p[0]".
std::string KeyProblem(const std::string& path, std::string_view key, bool scenario) {
  const auto info_of = [scenario](std::string_view k) { return scenario ? sim::ScenarioKeyInfo(k) : sim::AirframeKeyInfo(k); };
  const std::string_view base = key.substr(0, key.find('['));
  std::optional<core::ParamKeyInfo> list;  // set when `base` names a list of numbers
  try {
    const core::ParamKeyInfo first = info_of(std::string(base) + "[0]");
    if (first.kind == core::ParamKind::kVector) list = first;
  } catch (const std::invalid_argument&) {
    // No list: the lookup of `key` below says what it is.
  }
  try {
    info_of(key);
    return {};
  } catch (const std::invalid_argument& e) {
    if (!list) return std::string(scenario ? "no scenario key: " : "no airframe key: ") + e.what();
  }
  // A list without an element, or with one it does not have: name them all.
  const std::string list_path = path.substr(0, path.size() - key.size()) + std::string(base);
  const std::string count = std::to_string(list->size) + " numbers";
  const std::string elements = list_path + "[0] .. " + list_path + "[" + std::to_string(list->size - 1) + "]";
  if (base.size() == key.size()) return list_path + " is a list of " + count + ": name one element, " + elements;
  return path + " names no element of " + list_path + " (" + count + "): " + elements;
}

std::string RangeProblem(const sensitivity::Factor& f, const core::ParamKeyInfo& info, std::string_view path) {
  if (!info.range.Contains(f.lo) || !info.range.Contains(f.hi)) {
    return "bounds [" + core::FormatNumber(f.lo) + ", " + core::FormatNumber(f.hi) + "] leave the range of " +
           std::string(path) + ", " + info.range.ToString();
  }
  return {};
}

}  // namespace

std::string StudyParameterProblem(const sensitivity::Factor& f, bool& integer) {
  integer = false;
  const std::string& path = f.name;
  if (std::find(kIshigamiFactors.begin(), kIshigamiFactors.end(), path) != kIshigamiFactors.end()) return {};
  if (sim::IsGainsPath(path)) {
    const int gene = sim::GainsPathGene(path);
    if (gene < 0) return "'" + path + "' names no gene: gains.c1 .. gains.c10, gains.e1 .. gains.e10";
    const bool c = gene < core::kGainPairs;
    const std::string key = std::string(c ? "potential_fields.c[" : "potential_fields.e[") +
                            std::to_string(gene % core::kGainPairs) + "]";
    return RangeProblem(f, core::GainsParamTable().Info(key), path);
  }
  const bool scenario = path.starts_with(kScenarioPrefix), airframe = path.starts_with(kAirframePrefix);
  if (!scenario && !airframe) {
    return "'" + path + "' is no parameter path: gains.cN / gains.eN, scenario.KEY or airframe.KEY (docs/sensitivity.md)";
  }
  const std::string_view key = std::string_view(path).substr(scenario ? kScenarioPrefix.size() : kAirframePrefix.size());
  if (const std::string problem = KeyProblem(path, key, scenario); !problem.empty()) return problem;
  const core::ParamKeyInfo info = scenario ? sim::ScenarioKeyInfo(key) : sim::AirframeKeyInfo(key);
  if (info.kind == core::ParamKind::kChoice) return path + " is a choice, not a number a study can vary";
  // A list's element (KeyProblem let only "KEY[i]" through) is a real with the list's range.
  if (info.kind != core::ParamKind::kReal && info.kind != core::ParamKind::kInteger &&
      info.kind != core::ParamKind::kVector) {
    return path + " is not a number";
  }
  if (info.kind == core::ParamKind::kInteger) {
    if (info.range.hi > kMaxExactInteger) return path + " is a seed, not a parameter";
    integer = true;
  }
  return RangeProblem(f, info, path);
}

const core::ParamTable<StudyConfig>& StudySchema() {
  static const core::ParamTable<StudyConfig> table = [] {
    using core::Closed;
    using S = StudyConfig;
    core::ParamTable<S> t;
    t.Text("name", &S::name, "label for reports").Required();
    t.IgnoredText("description", "free text");
    t.Choice("method", &S::method, {"morris", "sobol", "oat"}, "the sensitivity method (docs/design.md section 17)")
        .Required();
    t.Choice("model", &S::model, {"simulation", "ishigami"},
             "what a point runs: the co-simulation, or the Ishigami function (a = 7, b = 0.1) as an analytic check");
    t.Custom("scenarios", "-", "list of 1 to 100 scenario names or files", "the base point's scenarios; a point's "
             "output is the mean over them", [](const S& s) { return core::FormatList(s.scenarios); });
    t.Text("gains", &S::gains, "the base point's gains (name or file)");
    t.Text("airframe", &S::airframe, "the base point's airframe (name or file) for rigid-body runs")
        .DefaultNote("each scenario's `rigid_body.airframe`");
    t.Integer("uav_count", &S::uav_count, Closed(0, 200), "UAVs per run; 0: each scenario's `fleet.uav_count`");
    t.Integer("steps", &S::steps, Closed(0, 1e6), "steps per run; 0: each scenario's `steps`");
    t.Custom("dynamics", "-", "`kinematic`, `rigid-body` or a list of both",
             "how the fleet moves; with both, every output is reported per model (`coverage_final_kinematic`, "
             "`coverage_final_rigid_body`)",
             [](const S& s) {
               std::vector<std::string> names;
               for (sim::Dynamics d : s.dynamics) names.emplace_back(sim::DynamicsName(d));
               return names.size() == 1 ? names[0] : core::FormatList(names);
             });
    t.Choice("energy", &S::energy, {"idealised", "physical"}, "how the rigid-body runs pay for flight (kinematic runs: idealised)");
    t.Choice("field_mode", &S::field_mode, {"scenario", "paper", "smooth"},
             "the potential field's mode in every run: each scenario's `control.field_mode`, or `paper` / `smooth` "
             "(docs/model.md, \"Field modes\")");
    t.Custom("outputs", "-", "list of 1 to 50 metric names of metrics.json",
             "coverage_final, coverage_mean, energy_remaining, energy_remaining_physical, mean_power_w, "
             "tracking_error_mps, ... (docs/sensitivity.md)",
             [](const S& s) { return core::FormatList(s.outputs); })
        .Required();
    t.Integer("replicates", &S::replicates, Closed(1, 1000),
              "runs per scenario and point; replicate r > 0 jitters the launch by a seeded 1 m normal draw");
    t.Unsigned("seed", &S::seed, "draws the Morris trajectories and the bootstrap resamples");
    t.Custom("parameters", "-", "list of 1 to 100 maps {name, bounds: [lo, hi], scale: linear or log}",
             "the factors: paths into the base point (docs/sensitivity.md)",
             [](const S& s) { return std::to_string(s.parameters.size()) + " factors"; })
        .Required();
    t.Embed(sensitivity::MorrisParamTable(), &S::morris);
    t.Embed(sensitivity::SobolParamTable(), &S::sobol);
    t.InSection("sobol");
    t.Choice("second_order", &S::sobol_second_order, {"false", "true"}, "second-order indices (not computed: false)");
    t.Embed(sensitivity::OatParamTable(), &S::oat);
    t.Embed(sensitivity::BootstrapParamTable(), &S::bootstrap);
    t.AddCheck(MethodVerdict);
    t.AddCheck(ModelVerdict);
    return t;
  }();
  return table;
}

StudySize StudySizeOf(const StudyConfig& s) {
  StudySize z;
  const double k = static_cast<double>(s.parameters.size());
  switch (s.method) {
    case StudyMethod::kMorris:
      z.points = static_cast<double>(s.morris.trajectories) * (k + 1.0);
      z.key = "morris.trajectories";
      break;
    case StudyMethod::kSobol:
      z.points = static_cast<double>(s.sobol.base_samples) * (k + 2.0);
      z.key = "sobol.base_samples";
      break;
    case StudyMethod::kOat:
      z.points = static_cast<double>(s.oat.points) * k;
      z.key = "oat.points";
      break;
  }
  z.runs = s.model == StudyModel::kIshigami
               ? z.points
               : z.points * static_cast<double>(s.scenarios.size()) * static_cast<double>(s.replicates) *
                     static_cast<double>(s.dynamics.size());
  const auto n = [](double v) { return core::FormatNumber(v); };
  if (z.points > static_cast<double>(kMaxStudyPoints)) {
    z.problem = "the design has " + n(z.points) + " points; a study may have at most " +
                n(static_cast<double>(kMaxStudyPoints)) + " (docs/sensitivity.md, \"Limits\")";
  } else if (z.runs > static_cast<double>(kMaxStudyRuns)) {
    z.problem = n(z.points) + " points x " + n(z.runs / z.points) + " runs each (scenarios x replicates x dynamics) = " +
                n(z.runs) + " runs; a study may have at most " + n(static_cast<double>(kMaxStudyRuns)) +
                " (docs/sensitivity.md, \"Limits\")";
    z.key = "replicates";
  }
  return z;
}

}  // namespace firetrack::config
