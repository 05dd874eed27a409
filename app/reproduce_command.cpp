#include "app/reproduce_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/experiment_runs.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/config_reader.hpp"
#include "io/simulation_output.hpp"
#include "sim/simulation.hpp"

namespace firetrack::app {

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}
std::string Pct(double fraction) { return Fmt("%.1f %%", 100.0 * fraction); }
std::string Frac(double v) { return Fmt("%.4f", v); }

// The paper's reported numbers (section V): FC and RE per scenario, 15 UAVs.
struct PaperRow {
  double coverage;
  double energy_remaining;
};
constexpr PaperRow kPaperTrain[] = {{1.0, 0.822}, {1.0, 0.699}, {1.0, 0.668}};
constexpr PaperRow kPaperTest[] = {{1.0, 0.797}, {1.0, 0.775}, {1.0, 0.797}};
constexpr double kPaperAblationCoverage = 0.88;  // "about 88 %", 8 UAVs, all six scenarios
constexpr double kPaperAblationEnergy = 0.763;
constexpr double kPaperBalancedRe = 0.72;        // the picked front member (1, 0.72)

// Indices of the jobs of one kind, by scenario.
struct JobIndex {
  std::vector<int> nearest15, nearest8, centroid15, centroid8, hand15;
};

double Mean(const std::vector<EvaluationOutcome>& o, const std::vector<int>& idx, std::size_t from,
            std::size_t to, double sim::RunMetrics::*field) {
  double sum = 0.0;
  for (std::size_t i = from; i < to; ++i) sum += o[idx[i]].metrics.*field;
  return to > from ? sum / static_cast<double>(to - from) : 0.0;
}

}  // namespace

CLI::App* AddReproduceCommand(CLI::App& app, ReproduceOptions& o) {
  CLI::App* cmd = app.add_subcommand("reproduce", "Run the paper's whole experiment and write report.md");
  cmd->add_option("--experiment", o.experiment, "Experiment name (paper) or YAML file")->capture_default_str();
  cmd->add_option("--threads", o.threads, "Threads (default: one per core)")->check(CLI::Range(1u, 1024u));
  cmd->add_option("--out", o.out, "Output directory (created if missing)")->capture_default_str();
  return cmd;
}

void RunReproduce(const ReproduceOptions& o) {
  const auto start = Clock::now();
  EvolveSettings settings;
  settings.experiment = io::ReadExperiment(o.experiment);
  settings.threads = o.threads;
  settings.label = "reproduce: evolve";
  const io::ExperimentConfig& e = settings.experiment;
  // Every scenario is read (and checked) before anything is written.
  std::vector<std::string> names = e.train_scenarios;
  names.insert(names.end(), e.test_scenarios.begin(), e.test_scenarios.end());
  for (const std::string& n : names) io::ReadScenario(n);
  const std::filesystem::path out(o.out);
  if (std::filesystem::exists(out) && !std::filesystem::is_directory(out)) {
    throw core::InputError(o.out, 0, "--out", "exists and is not a directory");
  }
  io::EnsureDirectory(out / "evolve");
  io::EnsureDirectory(out / "figures");

  // 1. Evolve on the training scenarios.
  const EvolutionOutcome evo = RunEvolution(settings, out / "evolve");
  const io::Individual& balanced = evo.front.at(static_cast<std::size_t>(evo.balanced));
  io::WriteFileAtomic(out / "balanced.yaml",
                      io::GainsYaml(balanced.gains, e.name + "-balanced",
                                    "balanced solution of firetrack reproduce, experiment " + e.name +
                                        ", seed " + std::to_string(e.optimizer.seed)));

  // 2. Fly the balanced gains on every scenario with both fleet sizes and both boundary
  //    targets, and the hand-tuned gains for reference.
  const auto eval_start = Clock::now();
  std::shared_ptr<const sim::ScenarioSet> set = BuildScenarioSet(names, e);
  const double fire_s = SecondsSince(eval_start);
  const core::Gains hand = io::ReadGains("hand-tuned");
  std::vector<EvaluationJob> jobs;
  JobIndex idx;
  auto add = [&](std::vector<int>& into, std::size_t scenario, int uavs, const core::Gains& g,
                 const std::string& label, control::BoundaryTarget target, bool tracks) {
    into.push_back(static_cast<int>(jobs.size()));
    jobs.push_back({scenario, uavs, g, label, target, tracks});
  };
  for (std::size_t i = 0; i < set->size(); ++i) {
    using control::BoundaryTarget;
    add(idx.nearest15, i, e.uav_count, balanced.gains, "balanced", BoundaryTarget::kNearest, true);
    add(idx.nearest8, i, e.ablation_uav_count, balanced.gains, "balanced", BoundaryTarget::kNearest, true);
    add(idx.centroid15, i, e.uav_count, balanced.gains, "balanced", BoundaryTarget::kCentroid, false);
    add(idx.centroid8, i, e.ablation_uav_count, balanced.gains, "balanced", BoundaryTarget::kCentroid, false);
    add(idx.hand15, i, e.uav_count, hand, "hand-tuned", BoundaryTarget::kNearest, false);
  }
  std::cerr << "reproduce: evaluating " << jobs.size() << " runs\n";
  const std::vector<EvaluationOutcome> runs = RunEvaluations(*set, jobs, o.threads);
  std::vector<std::string> labels;
  for (std::size_t i = 0; i < set->size(); ++i) labels.push_back(i < e.train_scenarios.size() ? "train" : "test");
  WriteEvaluationCsv(out / "evaluation.csv", *set, jobs, runs, labels);
  const double eval_s = SecondsSince(eval_start) - fire_s;

  // 3. Figures of every scenario, both fleet sizes.
  const auto fig_start = Clock::now();
  auto figure_name = [&](std::size_t i, int uavs) {
    return set->scenario(i).name + "-" + std::to_string(uavs) + "uav";
  };
  for (const std::vector<int>* kind : {&idx.nearest15, &idx.nearest8}) {
    for (int j : *kind) {
      if (!runs[j].failure.empty()) continue;
      sim::RunResult r;
      r.metrics = runs[j].metrics;
      r.tracks = runs[j].tracks;
      r.final_states = runs[j].final_states;
      const std::string stem = figure_name(jobs[j].scenario, jobs[j].uav_count);
      io::RenderRunFigure(out / "figures" / (stem + ".png"), out / "figures" / (stem + ".svg"),
                          JobScenario(*set, jobs[j]), set->history(jobs[j].scenario), r);
    }
  }
  const double fig_s = SecondsSince(fig_start);
  const double total_s = SecondsSince(start);

  // 4. The report.
  const std::size_t n_train = e.train_scenarios.size(), n_all = set->size();
  const double bound = 1.0 - e.steps * std::min({set->scenario(0).energy.linear_energy_j,
                                                  set->scenario(0).energy.hover_energy_j,
                                                  set->scenario(0).energy.altitude_energy_j}) /
                                 set->scenario(0).energy.initial_energy_j;
  std::ostringstream md;
  md << "# Reproduction of \"Multi Objective UAV Network Deployment for Dynamic Fire Coverage\"\n\n"
     << "Written by `firetrack reproduce` (experiment `" << e.name << "`, NSGA-II seed " << e.optimizer.seed
     << ", population " << e.optimizer.population << ", " << e.optimizer.generations << " generations, "
     << evo.evaluations << " evaluations of " << n_train << " training scenarios each; " << e.uav_count
     << " UAVs, " << e.steps << " steps of " << e.dt_s << " s; kinematic dynamics, Table I energy).\n\n";
  if (!e.optimizer.initial_gains.empty()) {
    md << "Initial population: " << static_cast<std::size_t>(e.optimizer.population) - e.optimizer.initial_gains.size()
       << " random individuals drawn from the seed, plus the gains";
    for (const std::string& g : e.optimizer.initial_gains) md << " `" << g << "`";
    md << " (a warm start; the paper does not say how its population began, see docs/optimizer.md).\n\n";
  }
  md
     << "Time: training fires " << Fmt("%.1f", evo.fire_history_s) << " s, evolution "
     << Fmt("%.1f", evo.evolution_s) << " s, all fires " << Fmt("%.1f", fire_s) << " s, " << jobs.size()
     << " evaluation runs " << Fmt("%.1f", eval_s) << " s, figures " << Fmt("%.1f", fig_s) << " s; total "
     << Fmt("%.1f", total_s) << " s.\n\n";

  md << "## Balanced solution\n\n"
     << "The front of the last generation has " << evo.front.size() << " members; the balanced one (FC >= 0.99 "
     << "with the highest RE, else the highest FC) has mean training FC " << Frac(balanced.coverage)
     << " and RE " << Frac(balanced.energy_remaining) << " (the paper picked (1, " << kPaperBalancedRe
     << ")). Its gains are in `balanced.yaml`; the front is below.\n\n"
     << "![front](evolve/front.png)\n\n";

  auto table = [&](const std::string& title, std::size_t from, std::size_t to, const PaperRow* paper) {
    md << "## " << title << "\n\n"
       << "| scenario | paper FC | paper RE | our FC | our RE | our mean FC | our points covered |\n"
       << "|---|---|---|---|---|---|---|\n";
    for (std::size_t i = from; i < to; ++i) {
      const EvaluationOutcome& r = runs[idx.nearest15[i]];
      md << "| " << set->scenario(i).name << " | " << (paper ? Pct(paper[i - from].coverage) : "-") << " | "
         << (paper ? Pct(paper[i - from].energy_remaining) : "-") << " | "
         << (r.failure.empty() ? Pct(r.metrics.coverage_final) : "failed") << " | "
         << Pct(r.metrics.energy_remaining) << " | " << Pct(r.metrics.coverage_mean) << " | "
         << Pct(r.metrics.coverage_points_final) << " |\n";
    }
    md << "\n";
  };
  const bool paper_layout = n_train == 3 && n_all == 6;
  table("Training scenarios, " + std::to_string(e.uav_count) + " UAVs", 0, n_train,
        paper_layout ? kPaperTrain : nullptr);
  table("Testing scenarios, " + std::to_string(e.uav_count) + " UAVs", n_train, n_all,
        paper_layout ? kPaperTest : nullptr);

  const double fc8 = Mean(runs, idx.nearest8, 0, n_all, &sim::RunMetrics::coverage_final);
  const double re8 = Mean(runs, idx.nearest8, 0, n_all, &sim::RunMetrics::energy_remaining);
  md << "## Reduced fleet, " << e.ablation_uav_count << " UAVs, all scenarios\n\n"
     << "| scenario | our FC | our RE | our mean FC |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < n_all; ++i) {
    const EvaluationOutcome& r = runs[idx.nearest8[i]];
    md << "| " << set->scenario(i).name << " | " << Pct(r.metrics.coverage_final) << " | "
       << Pct(r.metrics.energy_remaining) << " | " << Pct(r.metrics.coverage_mean) << " |\n";
  }
  md << "| **mean** | **" << Pct(fc8) << "** (paper: about " << Pct(kPaperAblationCoverage) << ") | **"
     << Pct(re8) << "** (paper: " << Pct(kPaperAblationEnergy) << ") | |\n\n";

  md << "## Boundary target: nearest points (paper) against the centroid of the associated points\n\n"
     << "| scenario | FC nearest, " << e.uav_count << " | FC centroid, " << e.uav_count << " | FC nearest, "
     << e.ablation_uav_count << " | FC centroid, " << e.ablation_uav_count << " | FC hand-tuned, "
     << e.uav_count << " |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < n_all; ++i) {
    md << "| " << set->scenario(i).name << " | " << Pct(runs[idx.nearest15[i]].metrics.coverage_final) << " | "
       << Pct(runs[idx.centroid15[i]].metrics.coverage_final) << " | "
       << Pct(runs[idx.nearest8[i]].metrics.coverage_final) << " | "
       << Pct(runs[idx.centroid8[i]].metrics.coverage_final) << " | "
       << Pct(runs[idx.hand15[i]].metrics.coverage_final) << " |\n";
  }
  const double fc15 = Mean(runs, idx.nearest15, 0, n_all, &sim::RunMetrics::coverage_final);
  const double fc15c = Mean(runs, idx.centroid15, 0, n_all, &sim::RunMetrics::coverage_final);
  const double fc8c = Mean(runs, idx.centroid8, 0, n_all, &sim::RunMetrics::coverage_final);
  const double mean8 = Mean(runs, idx.nearest8, 0, n_all, &sim::RunMetrics::coverage_mean);
  const double mean8c = Mean(runs, idx.centroid8, 0, n_all, &sim::RunMetrics::coverage_mean);
  md << "| **mean** | **" << Pct(fc15) << "** | **" << Pct(fc15c) << "** | **" << Pct(fc8) << "** | **"
     << Pct(fc8c) << "** | |\n\n";

  const double re15 = Mean(runs, idx.nearest15, 0, n_all, &sim::RunMetrics::energy_remaining);
  md << "## Discussion of the differences\n\n"
     << "- **Remaining energy cannot match.** With Table I's constants every step costs at least "
     << Fmt("%.2f", std::min({set->scenario(0).energy.linear_energy_j, set->scenario(0).energy.hover_energy_j,
                              set->scenario(0).energy.altitude_energy_j}))
     << " J, so after " << e.steps << " steps no UAV can keep more than " << Pct(bound)
     << " of its " << Fmt("%.0f", set->scenario(0).energy.initial_energy_j)
     << " J. Our RE is " << Pct(re15) << " on average with " << e.uav_count
     << " UAVs, at that bound, while the paper reports 66.8 % to 82.2 %: those figures cannot come from Table I as "
        "printed (a shorter charged time, a per-minute reading of \"J/t\", or another energy model would be needed; "
        "the paper does not say). Table I also makes hovering (138.24 J) dearer than flying level (109.44 J), so a "
        "UAV saves energy by moving; only climbs (164.16 J) are worth avoiding.\n"
     << "- **The energy objective is nearly flat**, so NSGA-II in effect optimises coverage alone: every "
        "individual that flies level all the time scores the same RE, and the front spans only "
     << Fmt("%.4f", evo.front.empty() ? 0.0 : evo.front.front().energy_remaining - evo.front.back().energy_remaining)
     << " in RE. The physical energy model of a later milestone makes the trade-off real.\n"
     << "- **Coverage.** The paper reports 100 % on all six scenarios; ours is " << Pct(fc15)
     << " on average with " << e.uav_count << " UAVs (the tables above). The paper does not publish its "
        "scenarios' wind directions, speeds, spread rates or ignition patterns, nor its boundary weighting in "
        "detail, so our six scenarios (documented in docs/configuration.md) are stand-ins; FC here is weighted by "
        "the accumulated fire influence, which favours the old edges of the fire over its head (the unweighted "
        "share of points covered is given beside it).\n"
     << "- **Reduced fleet.** With " << e.ablation_uav_count << " UAVs the same gains cover " << Pct(fc8)
     << " at the last step (mean over the run " << Pct(mean8) << "), against the paper's about 88 %; RE is "
     << Pct(re8) << " against 76.3 %, for the reason above.\n"
     << "- **Nearest points against centroid.** Acting on the centroid of a UAV's associated points (a Lloyd "
        "step) instead of its " << set->scenario(0).control.boundary_points << " nearest points gives "
     << Pct(fc15c) << " against " << Pct(fc15) << " with " << e.uav_count << " UAVs and " << Pct(fc8c) << " against "
     << Pct(fc8) << " with " << e.ablation_uav_count << " (mean over the run: " << Pct(mean8c) << " against "
     << Pct(mean8) << "). The gains were evolved for the nearest-point rule.\n"
     << "- **Optimiser.** We use pagmo's NSGA-II with the paper's population, generations, crossover and mutation "
        "rates; the distribution indices (eta_c " << e.optimizer.eta_c << ", eta_m " << e.optimizer.eta_m
     << ") and the seed are ours, as the paper gives none"
     << (e.optimizer.initial_gains.empty()
             ? std::string(".")
             : std::string("; so is the warm start of the initial population (docs/optimizer.md lists every "
                           "seed tried with and without it, and says what the balanced solution then is)."))
     << "\n\n";

  md << "## Figures\n\n";
  for (std::size_t i = 0; i < n_all; ++i) {
    md << "### " << set->scenario(i).name << "\n\n";
    for (int uavs : {e.uav_count, e.ablation_uav_count}) {
      md << "![" << figure_name(i, uavs) << "](figures/" << figure_name(i, uavs) << ".png)\n";
    }
    md << "\n";
  }
  md << "All runs: `evaluation.csv`; the evolution: `evolve/generations.csv`, `evolve/front.csv`, "
        "`evolve/population.csv`.\n";
  io::WriteFileAtomic(out / "report.md", md.str());

  std::cerr << "reproduce: time: training fires " << Fmt("%.1f", evo.fire_history_s) << " s, evolution "
            << Fmt("%.1f", evo.evolution_s) << " s, all fires " << Fmt("%.1f", fire_s) << " s, evaluations "
            << Fmt("%.1f", eval_s) << " s, figures " << Fmt("%.1f", fig_s) << " s, total " << Fmt("%.1f", total_s)
            << " s\nreproduce: wrote " << (out / "report.md").string() << "\n";
}

}  // namespace firetrack::app
