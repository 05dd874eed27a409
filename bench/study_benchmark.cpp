// Sensitivity-study throughput (issue 12), on the shipped gains study
// (models/studies/gains-morris.yaml: ten genes, three training scenarios, two replicates,
// so 6 runs of 15 UAVs per point), shortened to 1000 steps per run so that one Morris
// trajectory (11 points, 66 runs) is one iteration:
//  - BM_GainsStudyPoints/threads:T: points per second through sim::StudyEvaluator on T
//    threads (compare 1 and 2: they run side by side in this process);
//  - BM_StudyOverhead: the same trajectory run twice per iteration, once as bare runs
//    (sim::RunJob in a loop, no payloads, no executor) and once through the study machinery
//    (jobs, payloads, the batch seam on one thread, result decoding, means and standard
//    deviations); overhead_pct = (study - bare) / bare x 100 (target < 1 %).

#include <benchmark/benchmark.h>

#include <chrono>
#include <string>
#include <vector>

#include "exec/thread_executor.hpp"
#include "config/config_reader.hpp"
#include "sensitivity/factor.hpp"
#include "sensitivity/morris.hpp"
#include "sim/batch.hpp"
#include "sim/study.hpp"

namespace {

using namespace firetrack;

constexpr int kSteps = 1000;  // per run (the shipped study flies 6000)

struct GainsStudy {
  config::StudyConfig config = config::ReadStudy("gains-morris");
  sim::StudyBase base;
  std::vector<std::vector<double>> rows;  // one Morris trajectory, physical values

  GainsStudy() {
    for (const std::string& name : config.scenarios) {
      sim::Scenario s = config::ReadScenario(name);
      s.steps = kSteps;
      base.scenarios.push_back(s);
      base.airframes.push_back(config::ReadAirframe(s.rigid_body.airframe));
    }
    base.gains = config::ReadGains(config.gains);
    base.variants = {{sim::Dynamics::kKinematic, sim::EnergyModel::kIdealised, "kinematic"}};
    base.replicates = config.replicates;
    std::vector<sensitivity::Factor> factors;
    for (const config::StudyParameter& p : config.parameters) {
      base.parameters.push_back(p.factor.name);
      factors.push_back(p.factor);
    }
    base.metrics = config.outputs;
    sensitivity::MorrisSettings one = config.morris;
    one.trajectories = 2;  // the smallest design; its first trajectory is run
    const Eigen::MatrixXd x = sensitivity::ToPhysical(
        factors, sensitivity::MorrisSample(static_cast<int>(factors.size()), one, config.seed));
    for (Eigen::Index r = 0; r <= static_cast<Eigen::Index>(factors.size()); ++r) {
      rows.emplace_back(x.row(r).data(), x.row(r).data() + x.cols());
    }
  }
};

const GainsStudy& Study() {
  static const GainsStudy study;
  return study;
}

void BM_GainsStudyPoints(benchmark::State& state) {
  const GainsStudy& study = Study();
  const sim::StudyEvaluator evaluator(study.base);
  exec::ThreadExecutor executor(static_cast<unsigned>(state.range(0)));
  double coverage = 0.0;
  for (auto _ : state) coverage = evaluator.EvaluateRows(study.rows, executor).front().mean.front();
  state.counters["points_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * study.rows.size()), benchmark::Counter::kIsRate);
  state.counters["runs_per_point"] = static_cast<double>(evaluator.jobs_per_point());
  state.counters["coverage_final_row0"] = coverage;
}

void BM_StudyOverhead(benchmark::State& state) {
  const GainsStudy& study = Study();
  const sim::StudyEvaluator evaluator(study.base);
  sim::RunContext context;
  for (const sim::Scenario& s : study.base.scenarios) context.AddScenario(s);
  exec::ThreadExecutor executor(1);
  using Clock = std::chrono::steady_clock;
  Clock::duration bare{}, machinery{};
  double sink = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (const std::vector<double>& row : study.rows) {
      std::vector<double> genes = study.base.gains.ToGenes();
      for (std::size_t i = 0; i < row.size(); ++i) genes[static_cast<std::size_t>(sim::GainsPathGene(study.base.parameters[i]))] = row[i];
      for (std::size_t s = 0; s < context.scenario_count(); ++s) {
        for (int r = 0; r < study.base.replicates; ++r) {
          sim::Job job;
          job.scenario = s;
          job.gains = core::Gains::FromGenes(genes);
          job.replicate = r;
          job.record.summary_only = true;
          sink += sim::RunJob(context, job).metrics.coverage_final;
        }
      }
    }
    const auto t1 = Clock::now();
    sink += evaluator.EvaluateRows(study.rows, executor).front().mean.front();
    const auto t2 = Clock::now();
    bare += t1 - t0;
    machinery += t2 - t1;
  }
  const double bare_s = std::chrono::duration<double>(bare).count();
  const double study_s = std::chrono::duration<double>(machinery).count();
  state.counters["bare_s_per_point"] = bare_s / static_cast<double>(state.iterations() * study.rows.size());
  state.counters["study_s_per_point"] = study_s / static_cast<double>(state.iterations() * study.rows.size());
  state.counters["overhead_pct"] = (study_s - bare_s) / bare_s * 100.0;
  state.counters["checksum"] = sink > 0.0 ? 1.0 : 0.0;
}

}  // namespace

BENCHMARK(BM_GainsStudyPoints)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StudyOverhead)->Unit(benchmark::kMillisecond)->Iterations(3);
