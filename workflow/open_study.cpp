#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/text.hpp"
#include "exec/thread_executor.hpp"
#include "sensitivity/ishigami.hpp"
#include "sim/batch.hpp"
#include "workflow/parallel.hpp"
#include "workflow/study.hpp"

namespace firetrack::workflow {

namespace {

constexpr std::size_t kRowsPerBlockPerThread = 4;  // rows between two looks at the stop flag

}  // namespace

OpenStudy::OpenStudy(config::StudyConfig study) : config_(std::move(study)) {
  if (config_.model == config::StudyModel::kSimulation) base_ = MakeBase(config_);
  design_ = MakeDesign(config_, BaseValues(config_, base_ ? &*base_ : nullptr));
  if (base_) CheckDesign(config_, *base_, design_);
  outputs_ = base_ ? sim::StudyOutputNames(*base_) : config_.outputs;
  if (base_) evaluator_ = std::make_unique<sim::StudyEvaluator>(*base_);
}

OpenStudy::~OpenStudy() = default;

output::StudyOutcome OpenStudy::OutcomeOf() const {
  output::StudyOutcome o;
  o.config = &config_;
  o.factors = Factors(config_);
  o.samples = design_.physical;
  o.outputs = outputs_;
  o.oat_base = design_.oat_base;
  o.jobs_per_point = base_ ? static_cast<int>(sim::StudyJobsPerPoint(*base_)) : 1;
  o.base_description = BaseDescription(config_, base_ ? &*base_ : nullptr);
  return o;
}

std::string OpenStudy::ProblemJson() const { return output::ProblemJson(OutcomeOf()); }

void OpenStudy::CheckRows(std::vector<std::vector<double>>& rows) const {
  const std::size_t k = config_.parameters.size();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].size() != k) {
      throw core::InputError("", 0, "X", "row " + std::to_string(r) + " has " + std::to_string(rows[r].size()) +
                                             " values, the study has " + std::to_string(k) + " parameters");
    }
    for (std::size_t i = 0; i < k; ++i) {
      const config::StudyParameter& p = config_.parameters[i];
      const sensitivity::Factor& f = p.factor;
      double& v = rows[r][i];
      if (std::isnan(v)) {
        v = design_.oat_base.empty() ? BaseValues(config_, base_ ? &*base_ : nullptr)[i] : design_.oat_base[i];
      }
      if (p.integer) v = std::round(v);
      if (!(v >= f.lo && v <= f.hi)) {
        throw core::InputError("", 0, f.name, "row " + std::to_string(r) + ": " + core::FormatNumber(v) +
                                                  " is outside the bounds [" + core::FormatNumber(f.lo) + ", " +
                                                  core::FormatNumber(f.hi) + "]");
      }
    }
    if (base_) {
      try {
        sim::CheckStudyRow(*base_, rows[r]);
      } catch (const std::invalid_argument& e) {
        throw core::InputError("", 0, "X", "row " + std::to_string(r) + ": " + e.what());
      }
    }
  }
}

std::vector<sim::PointOutputs> OpenStudy::Evaluate(std::vector<std::vector<double>> rows, unsigned threads,
                                                   const std::function<void(std::size_t, std::size_t)>& progress,
                                                   const std::atomic<bool>* stop) const {
  CheckRows(rows);
  std::vector<sim::PointOutputs> out;
  out.reserve(rows.size());
  if (!evaluator_) {  // the Ishigami function: no runs
    for (const std::vector<double>& x : rows) {
      out.push_back({{sensitivity::Ishigami(x[0], x[1], x[2])}, {std::numeric_limits<double>::quiet_NaN()}, 0});
    }
    if (progress) progress(rows.size(), rows.size());
    return out;
  }
  const std::unique_ptr<exec::Executor> executor = MakeExecutor(threads, [](const std::string&) {});
  const std::size_t block = kRowsPerBlockPerThread * static_cast<std::size_t>(std::max(1, executor->concurrency()));
  for (std::size_t first = 0; first < rows.size(); first += block) {
    if (stop != nullptr && stop->load()) throw sim::BatchStopped();
    const std::size_t last = std::min(rows.size(), first + block);
    const std::vector<std::vector<double>> part(rows.begin() + static_cast<std::ptrdiff_t>(first),
                                                rows.begin() + static_cast<std::ptrdiff_t>(last));
    for (sim::PointOutputs& p : evaluator_->EvaluateRows(part, *executor)) out.push_back(std::move(p));
    if (progress) progress(last, rows.size());
  }
  return out;
}

std::vector<output::StudyOutputIndices> OpenStudy::Analyze(const std::vector<std::vector<double>>& mean,
                                                           const std::vector<std::vector<double>>& std) const {
  const std::size_t rows = design_.run_rows.size();
  if (mean.size() != rows || (!std.empty() && std.size() != rows)) {
    throw core::InputError("", 0, "Y", "expected " + std::to_string(rows) + " rows (the study's design), got " +
                                           std::to_string(mean.size()));
  }
  output::StudyOutcome o = OutcomeOf();
  for (std::size_t r = 0; r < rows; ++r) {
    if (mean[r].size() != outputs_.size() || (!std.empty() && std[r].size() != outputs_.size())) {
      throw core::InputError("", 0, "Y", "row " + std::to_string(r) + ": expected " + std::to_string(outputs_.size()) +
                                             " outputs");
    }
    o.mean.push_back(mean[r]);
    o.std.push_back(std.empty() ? std::vector<double>(outputs_.size(), std::numeric_limits<double>::quiet_NaN()) : std[r]);
    o.failed_runs.push_back(0);
  }
  std::vector<output::StudyOutputIndices> out;
  for (std::size_t i = 0; i < outputs_.size(); ++i) out.push_back(workflow::Analyze(config_, design_, o, i));
  return out;
}

}  // namespace firetrack::workflow
