#include "sim/study.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "core/param_table.hpp"
#include "sim/batch.hpp"
#include "sim/parameter_paths.hpp"

namespace firetrack::sim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDegPerRad = 180.0 / std::numbers::pi;  // tilt outputs in degrees, as metrics.json
constexpr std::string_view kGainsPrefix = "gains.";
constexpr std::string_view kScenarioPrefix = "scenario.";

constexpr double kInf = std::numeric_limits<double>::infinity();

struct MetricEntry {
  const char* name;
  double (*get)(const RunMetrics&);
  bool needs_physical;
  StudyOutputDomain domain;  // every value a run can give (NaN aside: a failed run)
};

constexpr StudyOutputDomain kShare{0.0, 1.0};           // fractions and coverages
constexpr StudyOutputDomain kNonNegative{0.0, kInf};  // sizes, counts, powers drawn
constexpr StudyOutputDomain kAny{-kInf, kInf};

// metrics.json's scalar numbers, in its order (wall_time_s left out: it is the machine's).
const std::vector<MetricEntry>& Metrics() {
  static const std::vector<MetricEntry> metrics = {
      {"coverage_final", [](const RunMetrics& m) { return m.coverage_final; }, false, kShare},
      {"coverage_mean", [](const RunMetrics& m) { return m.coverage_mean; }, false, kShare},
      {"coverage_points_final", [](const RunMetrics& m) { return m.coverage_points_final; }, false, kShare},
      {"energy_remaining", [](const RunMetrics& m) { return m.energy_remaining; }, false, kShare},
      {"energy_remaining_idealised", [](const RunMetrics& m) { return m.energy_remaining_idealised; }, false, kShare},
      {"energy_remaining_physical", [](const RunMetrics& m) { return m.energy_remaining_physical; }, true, kShare},
      {"energy_remaining_uncrashed", [](const RunMetrics& m) { return m.energy_remaining_uncrashed; }, false, kShare},
      {"mean_power_w", [](const RunMetrics& m) { return m.mean_power_w; }, false, kNonNegative},
      {"collisions", [](const RunMetrics& m) { return static_cast<double>(m.collisions); }, false, kNonNegative},
      {"crashed", [](const RunMetrics& m) { return static_cast<double>(m.crashed); }, false, kNonNegative},
      {"min_separation_m", [](const RunMetrics& m) { return m.min_separation_m; }, false, kNonNegative},
      {"distance_flown_m", [](const RunMetrics& m) { return m.distance_flown_m; }, false, kNonNegative},
      {"tracking_error_mps", [](const RunMetrics& m) { return m.tracking_error_mps; }, false, kNonNegative},
      {"max_tilt_deg", [](const RunMetrics& m) { return m.max_tilt_rad * kDegPerRad; }, false, kNonNegative},
      {"time_outside_aoi_s", [](const RunMetrics& m) { return m.time_outside_aoi_s; }, false, kNonNegative},
      {"setpoint_reversal_fraction", [](const RunMetrics& m) { return m.setpoint_reversal_fraction; }, false, kShare},
      {"setpoint_saturation_fraction", [](const RunMetrics& m) { return m.setpoint_saturation_fraction; }, false, kShare},
      {"tilt_p50_deg", [](const RunMetrics& m) { return m.tilt_p50_rad * kDegPerRad; }, false, kNonNegative},
      {"tilt_p90_deg", [](const RunMetrics& m) { return m.tilt_p90_rad * kDegPerRad; }, false, kNonNegative},
      {"steady_power_w", [](const RunMetrics& m) { return m.steady_power_w; }, true, kNonNegative},
      {"unsteady_power_w", [](const RunMetrics& m) { return m.unsteady_power_w; }, true, kAny},
  };
  return metrics;
}

const MetricEntry* FindMetric(std::string_view name) {
  for (const MetricEntry& m : Metrics()) {
    if (name == m.name) return &m;
  }
  return nullptr;
}

// The fire-affecting values of a row as the bits of each double (NaN: the base value), which
// select its fire histories. Bits, not doubles: NaN compares unordered with everything, so a
// map keyed by doubles would take every row with a NaN for one and the same fire.
using FireKey = std::vector<std::uint64_t>;

}  // namespace

const std::vector<std::string>& StudyMetricNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const MetricEntry& m : Metrics()) out.emplace_back(m.name);
    return out;
  }();
  return names;
}

const std::vector<RenamedStudyOutput>& RenamedStudyOutputs() {
  static const std::vector<RenamedStudyOutput> renamed = {
      {"max_tilt_rad", "max_tilt_deg", "in degrees, as metrics.json's max_tilt_deg"}};
  return renamed;
}

std::vector<StudyOutputDomain> StudyOutputDomains(const StudyBase& base) {
  std::vector<StudyOutputDomain> domains;
  for (std::size_t v = 0; v < base.variants.size(); ++v) {
    for (const std::string& m : base.metrics) {
      const MetricEntry* entry = FindMetric(m);
      domains.push_back(entry != nullptr ? entry->domain : kAny);
    }
  }
  return domains;
}

bool StudyMetricNeedsPhysical(std::string_view name) {
  const MetricEntry* m = FindMetric(name);
  return m != nullptr && m->needs_physical;
}

double StudyMetric(const RunMetrics& metrics, std::string_view name) {
  const MetricEntry* m = FindMetric(name);
  if (m == nullptr) throw std::invalid_argument("unknown study metric '" + std::string(name) + "'");
  return m->get(metrics);
}

bool IsGainsPath(std::string_view path) { return path.starts_with(kGainsPrefix); }

int GainsPathGene(std::string_view path) {
  if (!IsGainsPath(path)) return -1;
  const std::string_view gene = path.substr(kGainsPrefix.size());
  if (gene.size() < 2 || gene.size() > 3 || (gene[0] != 'c' && gene[0] != 'e')) return -1;
  int n = 0;
  for (char ch : gene.substr(1)) {
    if (ch < '0' || ch > '9') return -1;
    n = 10 * n + (ch - '0');
  }
  if (gene[1] == '0' || n < 1 || n > core::kGainPairs) return -1;
  return (gene[0] == 'c' ? 0 : core::kGainPairs) + n - 1;
}

StudyEvaluator::StudyEvaluator(StudyBase base) : base_(std::move(base)) {
  if (base_.scenarios.empty()) throw std::invalid_argument("study: no scenario");
  if (base_.airframes.size() != base_.scenarios.size()) throw std::invalid_argument("study: one airframe per scenario");
  if (base_.variants.empty()) throw std::invalid_argument("study: no dynamics");
  if (base_.replicates < 1) throw std::invalid_argument("study: replicates must be >= 1");
  for (const StudyVariant& v : base_.variants) {
    if (v.energy == EnergyModel::kPhysical && v.dynamics != Dynamics::kRigidBody) {
      throw std::invalid_argument("study: physical energy needs rigid-body dynamics");
    }
  }
  for (const std::string& m : base_.metrics) {
    if (FindMetric(m) == nullptr) throw std::invalid_argument("study: unknown metric '" + m + "'");
  }
  for (const std::string& p : base_.parameters) {
    if (GainsPathGene(p) < 0 && !p.starts_with(kScenarioPrefix) && !IsAirframePath(p)) {
      throw std::invalid_argument("study: parameter '" + p + "' is no gains., scenario. or airframe. path");
    }
  }
  for (const Scenario& s : base_.scenarios) context_.AddScenario(s);
  for (const Airframe& a : base_.airframes) context_.AddAirframe(a);
}

namespace {

// One row split by what each value sets.
struct RowJobs {
  core::Gains gains;
  std::vector<Override> overrides;       // scenario keys the fire does not depend on, and airframe keys
  std::vector<Override> fire_overrides;  // scenario keys it does
  FireKey fire_key;                      // their values' bits, one per parameter (NaN's where none)
};

RowJobs PlanRow(const StudyBase& base, const std::vector<double>& row) {
  if (row.size() != base.parameters.size()) throw std::invalid_argument("study: a row of the wrong length");
  RowJobs jobs;
  jobs.fire_key.assign(row.size(), std::bit_cast<std::uint64_t>(kNaN));
  std::vector<double> genes = base.gains.ToGenes();
  for (std::size_t i = 0; i < row.size(); ++i) {
    const std::string& path = base.parameters[i];
    if (std::isnan(row[i])) continue;  // the base value
    if (const int gene = GainsPathGene(path); gene >= 0) {
      genes[static_cast<std::size_t>(gene)] = row[i];
    } else if (AffectsFireHistory(path)) {
      jobs.fire_overrides.push_back({path, row[i]});
      jobs.fire_key[i] = std::bit_cast<std::uint64_t>(row[i]);
    } else {
      jobs.overrides.push_back({path, row[i]});
    }
  }
  jobs.gains = core::Gains::FromGenes(genes);
  return jobs;
}

}  // namespace

std::vector<std::string> StudyOutputNames(const StudyBase& base) {
  std::vector<std::string> names;
  for (const StudyVariant& v : base.variants) {
    for (const std::string& m : base.metrics) names.push_back(base.variants.size() > 1 ? m + "_" + v.label : m);
  }
  return names;
}

std::size_t StudyJobsPerPoint(const StudyBase& base) {
  return base.variants.size() * base.scenarios.size() * static_cast<std::size_t>(base.replicates);
}

void CheckStudyRow(const StudyBase& base, const std::vector<double>& row) {
  const RowJobs jobs = PlanRow(base, row);
  for (std::size_t s = 0; s < base.scenarios.size(); ++s) {
    Scenario scenario = base.scenarios[s];
    for (const Override& o : jobs.fire_overrides) ApplyScenarioOverride(o, scenario);
    Airframe airframe = base.airframes[s];
    for (const Override& o : jobs.overrides) {
      if (IsAirframePath(o.path)) {
        ApplyAirframeOverride(o, airframe);
      } else {
        ApplyScenarioOverride(o, scenario);
      }
    }
    core::RequireValid("scenario " + scenario.name, ScenarioVerdict(scenario));
    core::RequireValid("airframe " + airframe.name, AirframeVerdict(airframe));
  }
}

namespace {

// The fires of a block's rows that change the fire: one set of scenarios per distinct value
// set, and the airframes (a context holds both).
struct BlockFires {
  RunContext context;
  std::map<FireKey, std::size_t> first;  // fire key -> index of its first scenario in `context`
};

BlockFires BuildFires(const StudyBase& base, const std::vector<RowJobs>& plans) {
  BlockFires fires;
  for (const Airframe& a : base.airframes) fires.context.AddAirframe(a);
  for (const RowJobs& plan : plans) {
    if (plan.fire_overrides.empty() || fires.first.contains(plan.fire_key)) continue;
    fires.first[plan.fire_key] = fires.context.scenario_count();
    for (const Scenario& b : base.scenarios) {
      Scenario scenario = b;
      for (const Override& o : plan.fire_overrides) ApplyScenarioOverride(o, scenario);
      core::RequireValid("scenario " + scenario.name, ScenarioVerdict(scenario));
      fires.context.AddScenario(std::move(scenario));
    }
  }
  return fires;
}

// The jobs of one row, variant-major, then scenario, then replicate; `first` is the index of
// its first scenario in the context it flies in.
void AppendRowJobs(const StudyBase& base, const RowJobs& plan, std::size_t first, Batch& batch) {
  for (const StudyVariant& v : base.variants) {
    for (std::size_t s = 0; s < base.scenarios.size(); ++s) {
      for (int r = 0; r < base.replicates; ++r) {
        Job job;
        job.scenario = first + s;
        job.gains = plan.gains;
        job.overrides = plan.overrides;
        job.dynamics = v.dynamics;
        job.energy = v.energy;
        job.airframe = v.dynamics == Dynamics::kRigidBody ? static_cast<int>(s) : -1;
        job.replicate = r;
        job.record.summary_only = true;
        batch.push_back(std::move(job));
      }
    }
  }
}

// One point's outputs from its runs (in AppendRowJobs' order): per replicate the mean over
// the scenarios, then the mean and standard deviation over the replicates, in a fixed order.
PointOutputs Summarise(const StudyBase& base, const std::vector<const RunResult*>& runs) {
  const std::size_t n_scenarios = base.scenarios.size(), replicates = static_cast<std::size_t>(base.replicates);
  const std::size_t n_metrics = base.metrics.size();
  PointOutputs point;
  point.mean.assign(base.variants.size() * n_metrics, 0.0);
  point.std.assign(base.variants.size() * n_metrics, kNaN);
  std::size_t run = 0;
  for (std::size_t v = 0; v < base.variants.size(); ++v) {
    // per_replicate[m][r]: mean over scenarios of metric m in replicate r.
    std::vector<std::vector<double>> per_replicate(n_metrics, std::vector<double>(replicates, 0.0));
    for (std::size_t s = 0; s < n_scenarios; ++s) {
      for (std::size_t r = 0; r < replicates; ++r, ++run) {
        const RunResult& result = *runs[run];
        if (!result.failure.empty()) ++point.failed_runs;
        for (std::size_t m = 0; m < n_metrics; ++m) {
          const double value = result.failure.empty() ? StudyMetric(result.metrics, base.metrics[m]) : kNaN;
          per_replicate[m][r] += value / static_cast<double>(n_scenarios);
        }
      }
    }
    for (std::size_t m = 0; m < n_metrics; ++m) {
      double sum = 0.0, ss = 0.0;
      for (double y : per_replicate[m]) sum += y;
      const double mean = sum / static_cast<double>(replicates);
      for (double y : per_replicate[m]) ss += (y - mean) * (y - mean);
      point.mean[v * n_metrics + m] = mean;
      if (replicates > 1) point.std[v * n_metrics + m] = std::sqrt(ss / static_cast<double>(replicates - 1));
    }
  }
  return point;
}

}  // namespace

std::vector<PointOutputs> StudyEvaluator::EvaluateRows(const std::vector<std::vector<double>>& rows,
                                                       exec::Executor& executor,
                                                       const exec::ProgressFunction& progress) const {
  std::vector<RowJobs> plans;
  for (const std::vector<double>& row : rows) plans.push_back(PlanRow(base_, row));
  // Rows that change the fire fly fires built for them; the others the base fires.
  const BlockFires fires = BuildFires(base_, plans);
  Batch on_base, on_fires;
  for (const RowJobs& plan : plans) {
    if (plan.fire_overrides.empty()) {
      AppendRowJobs(base_, plan, 0, on_base);
    } else {
      AppendRowJobs(base_, plan, fires.first.at(plan.fire_key), on_fires);
    }
  }
  const std::size_t total = on_base.size() + on_fires.size();
  const auto part = [&](std::size_t offset) -> exec::ProgressFunction {
    if (!progress) return {};
    return [&progress, offset, total](std::size_t done, std::size_t, std::size_t index) {
      progress(offset + done, total, index);
    };
  };
  const std::vector<RunResult> base_results = RunBatch(context_, on_base, executor, part(0));
  const std::vector<RunResult> fire_results = RunBatch(fires.context, on_fires, executor, part(on_base.size()));
  std::vector<PointOutputs> out;
  std::size_t next_base = 0, next_fire = 0;
  const std::size_t per_point = jobs_per_point();
  for (const RowJobs& plan : plans) {
    const bool own_fire = !plan.fire_overrides.empty();
    std::size_t& next = own_fire ? next_fire : next_base;
    const std::vector<RunResult>& results = own_fire ? fire_results : base_results;
    std::vector<const RunResult*> runs;
    for (std::size_t j = 0; j < per_point; ++j) runs.push_back(&results[next++]);
    out.push_back(Summarise(base_, runs));
  }
  return out;
}

}  // namespace firetrack::sim
