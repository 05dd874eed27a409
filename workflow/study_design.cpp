#include "workflow/study_design.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <string_view>

#include "config/config_reader.hpp"
#include "core/error.hpp"
#include "core/fingerprint.hpp"
#include "core/param_table.hpp"
#include "sensitivity/morris.hpp"
#include "sensitivity/noise_floor.hpp"
#include "sensitivity/oat.hpp"
#include "sensitivity/sobol.hpp"
#include "sim/parameter_paths.hpp"
#include "workflow/flight.hpp"

namespace firetrack::workflow {

namespace {

using config::StudyConfig;
using config::StudyMethod;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kJobsPerWorkerPerBlock = 4;  // a block keeps every worker busy
constexpr std::size_t kMaxCheckpoints = 200;       // blocks are merged beyond this many
constexpr std::uint64_t kBootstrapSeedOffset = 1;  // bootstrap draws: seed + 1 (the design uses seed)
constexpr std::string_view kAirframePrefix = "airframe.";
constexpr std::string_view kScenarioPrefix = "scenario.";

/// Each base scenario as the study flies it: its fleet size and steps replaced when given.
std::vector<sim::Scenario> BaseScenarios(const StudyConfig& c) {
  std::vector<sim::Scenario> scenarios;
  for (const std::string& name : c.scenarios) {
    sim::Scenario s = config::ReadScenario(name);
    const char* field_mode = c.field_mode == StudyConfig::FieldMode::kPaper    ? "paper"
                             : c.field_mode == StudyConfig::FieldMode::kSmooth ? "smooth"
                                                                               : "";
    ApplyOverrides({.uavs = c.uav_count, .steps = c.steps, .physics_hz = 0.0, .boundary_target = "", .field_mode = field_mode}, s);
    if (const core::Verdict v = sim::ScenarioVerdict(s)) {
      throw core::InputError(c.source, 0, "uav_count", "scenario " + name + " with the study's fleet and steps: " + v->message);
    }
    scenarios.push_back(std::move(s));
  }
  return scenarios;
}

}  // namespace

std::vector<sensitivity::Factor> Factors(const StudyConfig& c) {
  std::vector<sensitivity::Factor> factors;
  for (const config::StudyParameter& p : c.parameters) factors.push_back(p.factor);
  return factors;
}

sim::StudyBase MakeBase(const StudyConfig& c) {
  sim::StudyBase base;
  base.scenarios = BaseScenarios(c);
  for (const sim::Scenario& s : base.scenarios) {
    base.airframes.push_back(config::ReadAirframe(c.airframe.empty() ? s.rigid_body.airframe : c.airframe));
  }
  base.gains = config::ReadGains(c.gains);
  for (sim::Dynamics d : c.dynamics) {
    const sim::EnergyModel e = d == sim::Dynamics::kRigidBody ? c.energy : sim::EnergyModel::kIdealised;
    std::string label = sim::DynamicsName(d);
    std::replace(label.begin(), label.end(), '-', '_');
    base.variants.push_back({d, e, label});
  }
  base.replicates = c.replicates;
  for (const config::StudyParameter& p : c.parameters) base.parameters.push_back(p.factor.name);
  base.metrics = c.outputs;
  return base;
}

std::vector<double> BaseValues(const StudyConfig& c, const sim::StudyBase* base) {
  std::vector<double> values;
  for (const config::StudyParameter& p : c.parameters) {
    const std::string& path = p.factor.name;
    if (base == nullptr) {
      values.push_back(sensitivity::FromUnit(p.factor, 0.5));
    } else if (const int gene = sim::GainsPathGene(path); gene >= 0) {
      values.push_back(base->gains.ToGenes()[static_cast<std::size_t>(gene)]);
    } else if (sim::IsAirframePath(path)) {
      const std::string_view key = std::string_view(path).substr(kAirframePrefix.size());
      values.push_back(sim::AirframeValue(base->airframes.front(), key));
    } else {
      const std::string_view key = std::string_view(path).substr(kScenarioPrefix.size());
      values.push_back(sim::ScenarioValue(base->scenarios.front(), key));
    }
  }
  return values;
}

Design MakeDesign(const StudyConfig& c, const std::vector<double>& base_values) {
  const std::vector<sensitivity::Factor> factors = Factors(c);
  const int k = static_cast<int>(factors.size());
  Design d;
  switch (c.method) {
    case StudyMethod::kMorris:
      d.unit = sensitivity::MorrisSample(k, c.morris, c.seed);
      d.group_rows = static_cast<std::size_t>(k + 1);
      break;
    case StudyMethod::kSobol:
      d.unit = sensitivity::SaltelliSample(k, c.sobol);
      d.group_rows = static_cast<std::size_t>(k + 2);
      break;
    case StudyMethod::kOat: {
      Eigen::VectorXd base_u(k);
      for (int i = 0; i < k; ++i) {
        const auto f = static_cast<std::size_t>(i);
        base_u[i] = sensitivity::ToUnit(factors[f], base_values[f]);
      }
      d.unit = sensitivity::OatSample(base_u, c.oat);
      d.group_rows = static_cast<std::size_t>(c.oat.points);
      d.oat_base = base_values;
      break;
    }
  }
  d.physical = sensitivity::ToPhysical(factors, d.unit);
  for (Eigen::Index r = 0; r < d.physical.rows(); ++r) {
    std::vector<double> row(static_cast<std::size_t>(k));
    for (int i = 0; i < k; ++i) {
      const bool at_base = c.method == StudyMethod::kOat && r / c.oat.points != i;
      if (at_base) d.physical(r, i) = base_values[static_cast<std::size_t>(i)];
      if (c.parameters[static_cast<std::size_t>(i)].integer) d.physical(r, i) = std::round(d.physical(r, i));
      row[static_cast<std::size_t>(i)] = at_base ? kNaN : d.physical(r, i);
    }
    d.run_rows.push_back(std::move(row));
  }
  return d;
}

std::string Fingerprint(const StudyConfig& c, const Design& d, const std::vector<std::string>& outputs) {
  core::Fingerprint f(config::StudyMethodName(c.method));
  f.Add("model", static_cast<int>(c.model));
  for (const std::string& s : c.scenarios) f.Add("scenario", s);
  f.Add("gains", c.gains).Add("airframe", c.airframe).Add("uavs", c.uav_count).Add("steps", c.steps);
  f.Add("energy", static_cast<int>(c.energy)).Add("replicates", c.replicates);
  // Only when given, so that the fingerprints (and checkpoints) of studies without it keep their text.
  if (c.field_mode != StudyConfig::FieldMode::kScenario) f.Add("field_mode", static_cast<int>(c.field_mode));
  for (sim::Dynamics dyn : c.dynamics) f.Add("dynamics", static_cast<int>(dyn));
  for (const std::string& o : outputs) f.Add("output", o);
  for (const std::vector<double>& row : d.run_rows) {
    for (double v : row) f.Add("x", std::bit_cast<std::uint64_t>(v));
  }
  return f.text();
}

void CheckDesign(const StudyConfig& c, const sim::StudyBase& base, const Design& d) {
  for (std::size_t r = 0; r < d.run_rows.size(); ++r) {
    try {
      sim::CheckStudyRow(base, d.run_rows[r]);
    } catch (const std::invalid_argument& e) {
      std::string values;
      for (std::size_t i = 0; i < c.parameters.size(); ++i) {
        const double x = d.physical(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(i));
        if (i > 0) values += ", ";
        values += c.parameters[i].factor.name;
        values += " = ";
        values += core::FormatNumber(x);
      }
      throw core::InputError(c.source, c.parameters.front().line, "parameters",
                             "sample row " + std::to_string(r) + " (" + values + ") cannot be flown: " + e.what() +
                                 "; narrow the bounds");
    }
  }
}

// An effect below the floor, but not exactly zero: an output that never changed is no noise.
bool BelowFloor(double importance, double floor) { return importance < floor && importance != 0.0; }

output::StudyOutputIndices Analyze(const StudyConfig& c, const Design& d, const output::StudyOutcome& o, std::size_t output) {
  output::StudyOutputIndices x;
  x.output = o.outputs[output];
  std::vector<double> y, s;
  for (std::size_t r = 0; r < o.mean.size(); ++r) {
    y.push_back(o.mean[r][output]);
    s.push_back(o.std[r][output]);
  }
  const int k = static_cast<int>(o.factors.size());
  const double se = sensitivity::RmsStandardError(s, c.replicates);
  const std::uint64_t seed = c.seed + kBootstrapSeedOffset;
  x.below_noise.assign(o.factors.size(), false);
  x.rms_standard_error = se;
  switch (c.method) {
    case StudyMethod::kMorris:
      x.morris = sensitivity::AnalyzeMorris(d.unit, y, c.bootstrap, seed);
      x.noise_floor = sensitivity::MorrisNoiseFloor(se, sensitivity::MorrisDelta(c.morris.levels), c.morris.trajectories);
      for (int i = 0; i < k; ++i) x.below_noise[static_cast<std::size_t>(i)] = BelowFloor(x.morris.mu_star[static_cast<std::size_t>(i)], x.noise_floor);
      break;
    case StudyMethod::kSobol: {
      x.sobol = sensitivity::AnalyzeSobol(k, y, c.bootstrap, seed);
      double mean = 0.0, var = 0.0;
      for (double v : y) mean += v / static_cast<double>(y.size());
      for (double v : y) var += (v - mean) * (v - mean) / static_cast<double>(y.size());
      x.output_variance = var;
      x.noise_floor = sensitivity::SobolNoiseFloor(se, var);
      for (int i = 0; i < k; ++i) x.below_noise[static_cast<std::size_t>(i)] = BelowFloor(x.sobol.st[static_cast<std::size_t>(i)], x.noise_floor);
      break;
    }
    case StudyMethod::kOat:
      x.oat = sensitivity::AnalyzeOat(k, c.oat.points, y);
      x.noise_floor = sensitivity::OatNoiseFloor(se);
      for (int i = 0; i < k; ++i) x.below_noise[static_cast<std::size_t>(i)] = BelowFloor(x.oat.range[static_cast<std::size_t>(i)], x.noise_floor);
      break;
  }
  return x;
}

std::size_t BlockRows(const Design& d, std::size_t jobs_per_point, int concurrency) {
  const std::size_t groups = d.run_rows.size() / d.group_rows;
  const std::size_t group_jobs = d.group_rows * jobs_per_point;
  const std::size_t busy = kJobsPerWorkerPerBlock * static_cast<std::size_t>(std::max(1, concurrency));
  const std::size_t per_block = std::max({std::size_t{1}, (busy + group_jobs - 1) / group_jobs,
                                          (groups + kMaxCheckpoints - 1) / kMaxCheckpoints});
  return per_block * d.group_rows;
}

std::vector<std::string> BaseDescription(const StudyConfig& c, const sim::StudyBase* base) {
  if (base == nullptr) return {"model: the Ishigami function (a = 7, b = 0.1)"};
  std::vector<std::string> lines;
  std::string scenarios;
  for (const sim::Scenario& s : base->scenarios) scenarios += (scenarios.empty() ? "" : ", ") + s.name;
  lines.push_back("scenarios: " + scenarios + " (" + std::to_string(base->scenarios.front().fleet.uav_count) +
                  " UAVs, " + std::to_string(base->scenarios.front().steps) + " steps)");
  lines.push_back("gains: " + c.gains);
  std::string variants;
  for (const sim::StudyVariant& v : base->variants) {
    variants += (variants.empty() ? "" : ", ") + std::string(sim::DynamicsName(v.dynamics)) + " with " +
                sim::EnergyModelName(v.energy) + " energy";
  }
  lines.push_back("flight: " + variants);
  if (std::find(c.dynamics.begin(), c.dynamics.end(), sim::Dynamics::kRigidBody) != c.dynamics.end()) {
    lines.push_back("airframe: " + base->airframes.front().name);
  }
  lines.push_back("replicates: " + std::to_string(c.replicates) + " per scenario and point");
  return lines;
}

}  // namespace firetrack::workflow
