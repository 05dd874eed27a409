#include "app/study.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>

#include "app/evolution.hpp"
#include "app/progress.hpp"
#include "core/error.hpp"
#include "app/parallel.hpp"
#include "output/atomic_file.hpp"
#include "config/config_reader.hpp"
#include "output/evolution_output.hpp"
#include "output/signal_cleanup.hpp"
#include "output/staged_output.hpp"
#include "output/study_output.hpp"
#include "sensitivity/ishigami.hpp"
#include "sensitivity/noise_floor.hpp"
#include "sensitivity/study_session.hpp"
#include "sim/parameter_paths.hpp"
#include "sim/study.hpp"
#include "workflow/study_files.hpp"

namespace firetrack::app {

namespace {

namespace fs = std::filesystem;
using config::StudyConfig;
using config::StudyMethod;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kCheckpointName = "checkpoint.txt";
constexpr std::size_t kJobsPerWorkerPerBlock = 4;  // a block keeps every worker busy
constexpr std::size_t kMaxCheckpoints = 200;       // blocks are merged beyond this many
constexpr double kProgressEvery_s = 2.0;           // progress lines at most this often
constexpr std::uint64_t kBootstrapSeedOffset = 1;  // bootstrap draws: seed + 1 (the design uses seed)
constexpr std::string_view kAirframePrefix = "airframe.";
constexpr std::string_view kScenarioPrefix = "scenario.";

/// The design: unit coordinates, physical values, the rows as run (OAT: NaN for the factors
/// at the base point), and the rows of one group (a trajectory, base row or sweep).
struct Design {
  Eigen::MatrixXd unit;
  Eigen::MatrixXd physical;
  std::vector<std::vector<double>> run_rows;
  std::size_t group_rows = 1;
  std::vector<double> oat_base;
};

std::vector<sensitivity::Factor> Factors(const StudyConfig& c) {
  std::vector<sensitivity::Factor> factors;
  for (const config::StudyParameter& p : c.parameters) factors.push_back(p.factor);
  return factors;
}

/// Each base scenario as the study flies it: its fleet size and steps replaced when given.
std::vector<sim::Scenario> BaseScenarios(const StudyConfig& c) {
  std::vector<sim::Scenario> scenarios;
  for (const std::string& name : c.scenarios) {
    sim::Scenario s = config::ReadScenario(name);
    if (c.uav_count > 0) s.fleet.uav_count = c.uav_count;
    if (c.steps > 0) s.steps = c.steps;
    if (const core::Verdict v = sim::ScenarioVerdict(s)) {
      throw core::InputError(c.source, 0, "uav_count", "scenario " + name + " with the study's fleet and steps: " + v->message);
    }
    scenarios.push_back(std::move(s));
  }
  return scenarios;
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

/// The base point's value of each parameter (OAT's other factors): the first scenario's,
/// its airframe's, the gains'; the middle of the bounds for the Ishigami model.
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

/// Everything the rows' outputs depend on, as text (the checkpoint's fingerprint).
std::string Fingerprint(const StudyConfig& c, const Design& d, const std::vector<std::string>& outputs) {
  // Appends, not operator+ chains: GCC 12 at -O3 warns falsely (-Wrestrict) on those.
  std::string text = config::StudyMethodName(c.method);
  const auto word = [&text](const std::string& key, const std::string& value) {
    text += ' ';
    text += key;
    text += ' ';
    text += value;
  };
  word("model", std::to_string(static_cast<int>(c.model)));
  for (const std::string& s : c.scenarios) word("scenario", s);
  word("gains", c.gains);
  word("airframe", c.airframe);
  word("uavs", std::to_string(c.uav_count));
  word("steps", std::to_string(c.steps));
  word("energy", std::to_string(static_cast<int>(c.energy)));
  word("replicates", std::to_string(c.replicates));
  for (sim::Dynamics dyn : c.dynamics) word("dynamics", std::to_string(static_cast<int>(dyn)));
  for (const std::string& o : outputs) word("output", o);
  for (const std::vector<double>& row : d.run_rows) {
    for (double v : row) word("x", std::to_string(std::bit_cast<std::uint64_t>(v)));
  }
  return text;
}

/// Refuses a design with a row the scenarios or airframes cannot fly, before any run.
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

/// "LABEL: point P/N, run R/M, E s elapsed, ETA S s", at most every kProgressEvery_s.
class StudyProgress {
 public:
  StudyProgress(std::string label, std::size_t rows, std::size_t jobs_per_point)
      : label_(std::move(label)), rows_(rows), jobs_per_point_(jobs_per_point) {}
  void StartBlock(std::size_t rows_done) { rows_done_ = rows_done; }
  void Run(std::size_t done_in_block, std::size_t block_total) {
    ++runs_;
    const double elapsed = SecondsSince(start_);
    if (elapsed - last_ < kProgressEvery_s && done_in_block != block_total) return;
    last_ = elapsed;
    const std::size_t total = rows_ * jobs_per_point_, done = rows_done_ * jobs_per_point_ + done_in_block;
    const double eta = elapsed / static_cast<double>(runs_) * static_cast<double>(total - std::min(total, done));
    std::cerr << label_ << ": point " << std::min(rows_, rows_done_ + done_in_block / jobs_per_point_) << "/" << rows_
              << ", run " << done << "/" << total << ", " << static_cast<int>(elapsed) << " s elapsed, ETA "
              << static_cast<int>(eta) << " s\n";
  }
  std::size_t runs() const { return runs_; }
  double elapsed_s() const { return SecondsSince(start_); }

 private:
  std::string label_;
  std::size_t rows_, jobs_per_point_, rows_done_ = 0, runs_ = 0;
  Clock::time_point start_ = Clock::now();
  double last_ = -1e9;
};

/// The rows of one block through the batch seam: a sim::StudyEvaluator or the Ishigami function
/// (whose NaN entries, an OAT row's factors at the base point, take `base_values`).
sensitivity::RowsFunction MakeRowsFunction(const sim::StudyEvaluator* evaluator, exec::Executor& executor,
                                           StudyProgress& progress, const std::vector<double>& base_values) {
  if (evaluator != nullptr) {
    return [evaluator, &executor, &progress](const std::vector<std::vector<double>>& rows) {
      const std::vector<sim::PointOutputs> points = evaluator->EvaluateRows(
          rows, executor, [&progress](std::size_t done, std::size_t total, std::size_t) { progress.Run(done, total); });
      std::vector<sensitivity::RowOutputs> out;
      for (const sim::PointOutputs& p : points) out.push_back({p.mean, p.std, p.failed_runs});
      return out;
    };
  }
  return [&executor, &progress, base_values](const std::vector<std::vector<double>>& rows) {
    const exec::JobFunction ishigami = [base_values](std::span<const double> x) {
      const auto at = [&](std::size_t i) { return std::isnan(x[i]) && i < base_values.size() ? base_values[i] : x[i]; };
      return std::vector<double>{sensitivity::Ishigami(at(0), at(1), at(2))};
    };
    const std::vector<exec::JobResult> done = executor.Map(
        std::vector<exec::Payload>(rows.begin(), rows.end()), ishigami,
        [&progress](std::size_t d, std::size_t total, std::size_t) { progress.Run(d, total); });
    exec::ThrowOnError(done, true);
    std::vector<sensitivity::RowOutputs> out;
    for (const exec::JobResult& r : done) out.push_back({r.values, {kNaN}, 0});
    return out;
  };
}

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
      x.noise_floor = sensitivity::MorrisNoiseFloor(se, sensitivity::MorrisDelta(c.morris.levels));
      for (int i = 0; i < k; ++i) x.below_noise[static_cast<std::size_t>(i)] = x.morris.mu_star[static_cast<std::size_t>(i)] < x.noise_floor;
      break;
    case StudyMethod::kSobol: {
      x.sobol = sensitivity::AnalyzeSobol(k, y, c.bootstrap, seed);
      double mean = 0.0, var = 0.0;
      for (double v : y) mean += v / static_cast<double>(y.size());
      for (double v : y) var += (v - mean) * (v - mean) / static_cast<double>(y.size());
      x.output_variance = var;
      x.noise_floor = sensitivity::SobolNoiseFloor(se, var);
      for (int i = 0; i < k; ++i) x.below_noise[static_cast<std::size_t>(i)] = x.sobol.st[static_cast<std::size_t>(i)] < x.noise_floor;
      break;
    }
    case StudyMethod::kOat:
      x.oat = sensitivity::AnalyzeOat(k, c.oat.points, y);
      x.noise_floor = sensitivity::OatNoiseFloor(se);
      for (int i = 0; i < k; ++i) x.below_noise[static_cast<std::size_t>(i)] = x.oat.range[static_cast<std::size_t>(i)] < x.noise_floor;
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

}  // namespace

// Resumed points flown again to check the checkpoint against its run (first, middle, last).
constexpr std::size_t kVerifiedRows = 3;

StudySummary RunStudy(const StudyConfig& c, unsigned threads, bool resume, const fs::path& out, const std::string& label) {
  const bool simulation = c.model == config::StudyModel::kSimulation;
  std::optional<sim::StudyBase> base;
  if (simulation) base = MakeBase(c);
  const Design design = MakeDesign(c, BaseValues(c, base ? &*base : nullptr));
  if (base) CheckDesign(c, *base, design);  // every sample, before any work
  const std::vector<std::string> outputs = base ? sim::StudyOutputNames(*base) : c.outputs;
  const std::size_t jobs_per_point = base ? sim::StudyJobsPerPoint(*base) : 1;
  output::FileCheckpoint store(out / kCheckpointName);
  const std::unique_ptr<exec::Executor> executor_owner = MakeExecutor(threads);
  exec::Executor& executor = *executor_owner;
  sensitivity::StudySession session(Fingerprint(c, design, outputs), design.run_rows, outputs.size(),
                                    BlockRows(design, jobs_per_point, executor.concurrency()));
  session.set_max_failed_runs(static_cast<int>(jobs_per_point));
  if (base) session.set_output_domains(sim::StudyOutputDomains(*base));
  if (resume) session.Resume(store);  // read and checked before anything is built or written
  output::CheckWritableDirectory(out.string());
  // The fires, built once and shared by every run on every thread.
  std::unique_ptr<sim::StudyEvaluator> evaluator;
  if (base) evaluator = std::make_unique<sim::StudyEvaluator>(*base);
  if (resume && session.rows_done() > 0) {  // the checkpoint against its run, before anything is written
    StudyProgress check(label + " (checking the checkpoint)", kVerifiedRows, jobs_per_point);
    session.VerifyResumed(MakeRowsFunction(evaluator.get(), executor, check, design.oat_base), store.label(), kVerifiedRows);
  }
  output::EnsureDirectory(out);
  output::RemoveLeftovers(out);  // temporaries of a run killed before it could clean up
  output::RemoveFile(out / kDoneMarker);
  StudySummary summary{design.run_rows.size(), session.rows_done(), 0, 0.0};
  if (resume) std::cerr << label << ": resuming after point " << session.rows_done() << "/" << summary.rows << "\n";
  StudyProgress progress(label, design.run_rows.size(), jobs_per_point);
  progress.StartBlock(session.rows_done());
  session.Run(MakeRowsFunction(evaluator.get(), executor, progress, design.oat_base), store,
              [&progress](const sensitivity::StudySession& s) { progress.StartBlock(s.rows_done()); });
  summary.runs = progress.runs();
  summary.wall_s = progress.elapsed_s();
  output::StudyOutcome o;
  o.config = &c;
  o.factors = Factors(c);
  o.samples = design.physical;
  o.outputs = outputs;
  for (const sensitivity::RowOutputs& r : session.outputs()) {
    o.mean.push_back(r.mean);
    o.std.push_back(r.std);
    o.failed_runs.push_back(r.failed_runs);
  }
  for (std::size_t i = 0; i < outputs.size(); ++i) o.indices.push_back(Analyze(c, design, o, i));
  o.oat_base = design.oat_base;
  o.base_description = BaseDescription(c, base ? &*base : nullptr);
  o.jobs_per_point = static_cast<int>(jobs_per_point);
  o.wall_s = summary.wall_s;
  o.threads = static_cast<unsigned>(executor.concurrency());
  workflow::WriteStudyOutputs(out, o);
  output::WriteFileAtomic(out / kDoneMarker, "firetrack sensitivity: complete, " + std::to_string(summary.rows) + " points\n");
  return summary;
}

}  // namespace firetrack::app
