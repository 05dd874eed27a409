#include "app/reproduce_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <tuple>

#include "app/experiment_runs.hpp"
#include "app/flight_options.hpp"
#include "core/error.hpp"
#include "energy/rotor_power.hpp"
#include "io/atomic_file.hpp"
#include "io/config_reader.hpp"
#include "io/simulation_output.hpp"
#include "sim/flight_model.hpp"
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


// Mean of the first `window` values of `v` divided by `per` (0 if empty).
double HeadMean(const std::vector<double>& v, std::size_t window, double per) {
  const std::size_t n = std::min(window, v.size());
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) sum += v[k];
  return n > 0 && per > 0.0 ? sum / static_cast<double>(n) / per : 0.0;
}

// The report's section on rigid-body flights paid for by the batteries and by Table I.
void WritePhysicsSection(std::ostringstream& md, const io::ExperimentConfig& e, const sim::ScenarioSet& set,
                         const std::vector<EvaluationOutcome>& kinematic, const JobIndex& idx,
                         const std::vector<EvaluationJob>& jobs, const std::vector<EvaluationOutcome>& rigid,
                         const std::vector<int>& rigid15, const std::vector<int>& rigid8, std::size_t n_all) {
  const sim::Airframe& airframe = *jobs.front().flight.airframe;
  const double run_s = e.steps * e.dt_s;
  const double e0 = set.scenario(0).energy.initial_energy_j;
  struct Row {
    double wind_mps, speed_mps, power_w, ideal_power_w, kin_ideal_power_w, climb_power_w;
  };
  const auto row = [&](int j, std::size_t i, const EvaluationOutcome& kin) {
    const sim::RunMetrics& m = rigid[j].metrics;
    Row r{};
    r.wind_mps = sim::WindOnUavs_W(set.scenario(i)).norm();
    r.speed_mps = m.uav_count > 0 ? m.distance_flown_m / (m.uav_count * run_s) : 0.0;
    r.power_w = m.mean_power_w;
    r.ideal_power_w = (1.0 - m.energy_remaining_idealised) * e0 / run_s;
    r.kin_ideal_power_w = (1.0 - kin.metrics.energy_remaining) * e0 / run_s;
    r.climb_power_w = HeadMean(rigid[j].fleet_energy.power_w, 60, m.uav_count);
    return r;
  };
  md << "## Rigid-body flight: idealised against physical energy\n\n"
     << "The balanced gains flown again under rigid-body dynamics (airframe `" << airframe.name << "`, "
     << set.scenario(0).rigid_body.physics_hz << " Hz physics, the scenario's wind on the UAVs), each flight paid "
        "for twice: by the batteries (rotor power sampled at "
     << Fmt("%.0f", std::min(set.scenario(0).rigid_body.power_sample_hz, set.scenario(0).rigid_body.physics_hz))
     << " Hz, DESIGN section 9) and, on the same path, by Table I's per-step rule. The airframe's calibration targets are Table I's constants: hover "
     << Fmt("%.2f", airframe.calibration.hover_target_w) << " W, climb at "
     << Fmt("%.2f", airframe.calibration.climb_rate_mps) << " m/s " << Fmt("%.2f", airframe.calibration.climb_target_w)
     << " W, level flight at " << Fmt("%.0f", airframe.calibration.level_speed_mps) << " m/s "
     << Fmt("%.2f", airframe.calibration.level_target_w) << " W; its steady-flight power model gives "
     << Fmt("%.2f", energy::SteadyPower_w(airframe.power, airframe.physics, 0.0, 0.0)) << ", "
     << Fmt("%.2f", energy::SteadyPower_w(airframe.power, airframe.physics, airframe.calibration.climb_rate_mps, 0.0))
     << " and " << Fmt("%.2f", energy::SteadyPower_w(airframe.power, airframe.physics, 0.0,
                                                      airframe.calibration.level_speed_mps))
     << " W. The kinematic columns repeat the tables above. Power is per UAV, averaged over the run; "
        "\"first 60 s\" covers the climb from the launch altitude to the fleet's working altitude.\n\n";
  std::vector<std::pair<std::size_t, Row>> rows15;
  for (const auto& [uavs, list, kin_idx] :
       {std::tuple{e.uav_count, &rigid15, &idx.nearest15}, std::tuple{e.ablation_uav_count, &rigid8, &idx.nearest8}}) {
    md << "### " << uavs << " UAVs\n\n"
       << "| scenario | wind [m/s] | FC kinematic | FC rigid body | RE kinematic, Table I | RE rigid body, Table I "
          "| RE rigid body, physical | power, Table I on the rigid path [W] | power, physical [W] | physical, first "
          "60 s [W] | mean speed [m/s] | tracking error [m/s] | crashed |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < n_all; ++i) {
      const int j = (*list)[i];
      const EvaluationOutcome& kin = kinematic[(*kin_idx)[i]];
      const sim::RunMetrics& m = rigid[j].metrics;
      if (!rigid[j].failure.empty()) {
        md << "| " << set.scenario(i).name << " | failed: " << rigid[j].failure << " |||||||||||\n";
        continue;
      }
      const Row r = row(j, i, kin);
      if (uavs == e.uav_count) rows15.emplace_back(i, r);
      md << "| " << set.scenario(i).name << " | " << Fmt("%.1f", r.wind_mps) << " | " << Pct(kin.metrics.coverage_final)
         << " | " << Pct(m.coverage_final) << " | " << Pct(kin.metrics.energy_remaining) << " | "
         << Pct(m.energy_remaining_idealised) << " | " << Pct(m.energy_remaining_physical) << " | "
         << Fmt("%.1f", r.ideal_power_w) << " | " << Fmt("%.1f", r.power_w) << " | " << Fmt("%.1f", r.climb_power_w)
         << " | " << Fmt("%.2f", r.speed_mps) << " | " << Fmt("%.2f", m.tracking_error_mps) << " | " << m.crashed
         << " |\n";
    }
    md << "\n";
  }
  if (rows15.empty()) return;
  // Largest coverage difference between the kinematic and the rigid-body flight, per fleet size.
  const auto max_fc_gap = [&](const std::vector<int>& list, const std::vector<int>& kin_idx) {
    double gap = 0.0;
    for (std::size_t i = 0; i < n_all; ++i) {
      if (!rigid[list[i]].failure.empty()) continue;
      gap = std::max(gap, std::abs(rigid[list[i]].metrics.coverage_final - kinematic[kin_idx[i]].metrics.coverage_final));
    }
    return gap;
  };

  // The paragraph: numbers from the 15-UAV runs.
  double power = 0.0, ideal = 0.0, kin_ideal = 0.0, speed = 0.0, climb = 0.0;
  auto windiest = rows15.front(), calmest = rows15.front();
  for (const auto& [i, r] : rows15) {
    power += r.power_w;
    ideal += r.ideal_power_w;
    kin_ideal += r.kin_ideal_power_w;
    speed += r.speed_mps;
    climb += r.climb_power_w;
    if (r.wind_mps > windiest.second.wind_mps) windiest = {i, r};
    if (r.wind_mps < calmest.second.wind_mps) calmest = {i, r};
  }
  const double k = static_cast<double>(rows15.size());
  power /= k, ideal /= k, kin_ideal /= k, speed /= k, climb /= k;
  const double steady_at_speed = energy::SteadyPower_w(airframe.power, airframe.physics, 0.0, speed);
  const double steady_hover = energy::SteadyPower_w(airframe.power, airframe.physics, 0.0, 0.0);
  md << "**Where and why they differ** (" << e.uav_count << " UAVs, means over the six scenarios):\n\n"
     << "- **Table I on a rigid-body path.** The rule charges " << Fmt("%.2f", set.scenario(0).energy.altitude_energy_j)
     << " J for any step whose altitude changed by more than 1 mm. A kinematic UAV holds its altitude exactly, "
        "so on kinematic paths the rule charges " << Fmt("%.1f", kin_ideal) << " W; a rigid body never holds it to "
        "a millimetre, so on the same gains' rigid-body paths nearly every step counts as a climb and the rule "
        "charges " << Fmt("%.1f", ideal) << " W, leaving almost nothing: Table I's classification is an artefact "
        "of idealised motion.\n"
     << "- **Translational lift makes motion cheaper than hovering.** The batteries pay " << Fmt("%.1f", power)
     << " W on average, between the level-flight and hover calibration points; the UAVs fly at "
     << Fmt("%.2f", speed) << " m/s on average, where steady level flight of this airframe costs "
     << Fmt("%.1f", steady_at_speed) << " W against " << Fmt("%.1f", steady_hover) << " W hovering. What the "
        "batteries pay above the steady value is the manoeuvring below.\n"
     << "- **Wind on the UAVs.** Holding station in wind is forward flight through the air: the windiest scenario ("
     << set.scenario(windiest.first).name << ", " << Fmt("%.1f", windiest.second.wind_mps) << " m/s) draws "
     << Fmt("%.1f", windiest.second.power_w) << " W per UAV, the calmest (" << set.scenario(calmest.first).name << ", "
     << Fmt("%.1f", calmest.second.wind_mps) << " m/s) " << Fmt("%.1f", calmest.second.power_w)
     << " W. Table I does not see the wind at all.\n"
     << "- **Climbs.** In the first 60 s the fleet climbs from the launch altitude and spreads out, and the "
        "batteries pay " << Fmt("%.1f", climb) << " W per UAV; Table I's climb step costs "
     << Fmt("%.2f", set.scenario(0).energy.altitude_energy_j)
     << " J whatever the climb rate, while rotor power grows with it (T V_n).\n"
     << "- **Controller activity.** Every acceleration the cascade commands to follow the potential field is thrust "
        "above the weight and is paid for by the batteries; the mean tracking errors in the tables show how busy "
        "the controller is. Table I charges a step the same however it was flown.\n"
     << "- **Coverage.** The rigid bodies lag their setpoints, so they fly other paths than the kinematic points: "
        "final FC differs by at most " << Pct(max_fc_gap(rigid15, idx.nearest15)) << " with " << e.uav_count
     << " UAVs and " << Pct(max_fc_gap(rigid8, idx.nearest8)) << " with " << e.ablation_uav_count
     << ", where a thin fleet makes the last step's coverage sensitive to where each UAV happens to be.\n\n";
}

}  // namespace

CLI::App* AddReproduceCommand(CLI::App& app, ReproduceOptions& o) {
  CLI::App* cmd = app.add_subcommand("reproduce", "Run the paper's whole experiment and write report.md");
  cmd->add_option("--experiment", o.experiment, "Experiment name (paper) or YAML file")->capture_default_str();
  cmd->add_option("--threads", o.threads, "Threads (default: one per core)")->check(CLI::Range(1u, 1024u));
  cmd->add_option("--out", o.out, "Output directory (created if missing)")->capture_default_str();
  cmd->add_flag("--kinematic-only", o.kinematic_only,
                "Skip the rigid-body flights that compare idealised and physical energy");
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
  std::vector<sim::Scenario> read;
  for (const std::string& n : names) read.push_back(io::ReadScenario(n));
  // The rigid-body comparison flies each scenario's own airframe, read (and checked) now.
  AirframeCache airframes;
  std::vector<const sim::Airframe*> scenario_airframe;
  if (!o.kinematic_only) {
    for (const sim::Scenario& s : read) scenario_airframe.push_back(&airframes.Get(s.rigid_body.airframe));
  }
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

  // 2b. The same balanced gains under rigid-body dynamics, every scenario, both fleet sizes;
  //     each flight is paid for by the batteries and, on the same path, by Table I's rule.
  const auto physics_start = Clock::now();
  std::vector<EvaluationJob> rigid_jobs;
  std::vector<int> rigid15, rigid8;
  if (!o.kinematic_only) {
    for (std::size_t i = 0; i < set->size(); ++i) {
      for (int uavs : {e.uav_count, e.ablation_uav_count}) {
        (uavs == e.uav_count ? rigid15 : rigid8).push_back(static_cast<int>(rigid_jobs.size()));
        EvaluationJob job{i, uavs, balanced.gains, "balanced", control::BoundaryTarget::kNearest, false};
        job.flight = {sim::Dynamics::kRigidBody, scenario_airframe[i], sim::EnergyModel::kPhysical};
        rigid_jobs.push_back(job);
      }
    }
    std::cerr << "reproduce: flying " << rigid_jobs.size() << " rigid-body runs with physical energy\n";
  }
  const std::vector<EvaluationOutcome> rigid =
      rigid_jobs.empty() ? std::vector<EvaluationOutcome>{} : RunEvaluations(*set, rigid_jobs, o.threads, "reproduce: physics");
  if (!rigid_jobs.empty()) {
    WriteEvaluationCsv(out / "evaluation-rigid-body.csv", *set, rigid_jobs, rigid, labels);
  }
  const double physics_s = SecondsSince(physics_start);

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
      const std::string stem = figure_name(jobs[j].scenario, jobs[j].uav_count);
      io::RenderRunFigure(out / "figures" / (stem + ".png"), out / "figures" / (stem + ".svg"),
                          JobScenario(*set, jobs[j]), set->history(jobs[j].scenario), r);
    }
  }
  for (int j : rigid15) {
    if (!rigid[j].failure.empty()) continue;
    const std::string stem = "energy-" + figure_name(rigid_jobs[j].scenario, rigid_jobs[j].uav_count);
    io::RenderEnergyFigure(out / "figures" / (stem + ".png"), out / "figures" / (stem + ".svg"),
                           rigid[j].metrics, rigid[j].fleet_energy);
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
     << " evaluation runs " << Fmt("%.1f", eval_s) << " s, " << rigid_jobs.size() << " rigid-body runs "
     << Fmt("%.1f", physics_s) << " s, figures " << Fmt("%.1f", fig_s) << " s; total "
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
     << " in RE. The rigid-body section below pays for the same flights physically.\n"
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

  if (!rigid_jobs.empty()) WritePhysicsSection(md, e, *set, runs, idx, rigid_jobs, rigid, rigid15, rigid8, n_all);

  md << "## Figures\n\n";
  for (std::size_t i = 0; i < n_all; ++i) {
    md << "### " << set->scenario(i).name << "\n\n";
    for (int uavs : {e.uav_count, e.ablation_uav_count}) {
      md << "![" << figure_name(i, uavs) << "](figures/" << figure_name(i, uavs) << ".png)\n";
    }
    if (!rigid15.empty()) {
      md << "![energy-" << figure_name(i, e.uav_count) << "](figures/energy-" << figure_name(i, e.uav_count)
         << ".png)\n";
    }
    md << "\n";
  }
  md << "All runs: `evaluation.csv`; the evolution: `evolve/generations.csv`, `evolve/front.csv`, "
        "`evolve/population.csv`"
     << (rigid_jobs.empty() ? "" : "; the rigid-body runs: `evaluation-rigid-body.csv`") << ".\n";
  io::WriteFileAtomic(out / "report.md", md.str());

  std::cerr << "reproduce: time: training fires " << Fmt("%.1f", evo.fire_history_s) << " s, evolution "
            << Fmt("%.1f", evo.evolution_s) << " s, all fires " << Fmt("%.1f", fire_s) << " s, evaluations "
            << Fmt("%.1f", eval_s) << " s, rigid-body runs " << Fmt("%.1f", physics_s) << " s, figures "
            << Fmt("%.1f", fig_s) << " s, total " << Fmt("%.1f", total_s)
            << " s\nreproduce: wrote " << (out / "report.md").string() << "\n";
}

}  // namespace firetrack::app
