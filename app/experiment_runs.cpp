#include "app/experiment_runs.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <numbers>
#include <sstream>
#include <thread>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/config_reader.hpp"
#include "io/csv_writer.hpp"
#include "io/front_figure.hpp"
#include "optimizer/fitness_problem.hpp"
#include "optimizer/nsga2_driver.hpp"
#include "optimizer/pareto.hpp"
#include "sim/simulation.hpp"

namespace firetrack::app {

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

constexpr const char* kCheckpoint = "checkpoint.txt";

// What makes two evolutions the same run: a resume must match it.
std::string Fingerprint(const io::ExperimentConfig& e) {
  std::ostringstream f;
  f.precision(17);
  f << "experiment=" << e.name << ";train=";
  for (const std::string& s : e.train_scenarios) f << s << ",";
  const io::OptimizerConfig& o = e.optimizer;
  f << ";uavs=" << e.uav_count << ";steps=" << e.steps << ";dt=" << e.dt_s << ";population=" << o.population
    << ";cr=" << o.crossover_probability << ";m=" << o.mutation_probability << ";eta_c=" << o.eta_c
    << ";eta_m=" << o.eta_m << ";seed=" << o.seed << ";initial=";
  for (const std::string& g : o.initial_gains) f << g << ",";
  return f.str();
}

std::vector<io::Individual> Individuals(const pagmo::population& pop) {
  std::vector<io::Individual> out;
  for (std::size_t i = 0; i < pop.size(); ++i) {
    io::Individual ind;
    ind.gains = core::Gains::FromGenes(pop.get_x()[i]);
    ind.coverage = -pop.get_f()[i][0];
    ind.energy_remaining = -pop.get_f()[i][1];
    out.push_back(ind);
  }
  return out;
}

std::vector<optimizer::CoverageEnergy> Objectives(const std::vector<io::Individual>& v) {
  std::vector<optimizer::CoverageEnergy> out;
  for (const io::Individual& i : v) out.push_back({i.coverage, i.energy_remaining});
  return out;
}

io::GenerationRow Summarise(int generation, std::uint64_t evaluations, const std::vector<io::Individual>& pop,
                            double wall_s) {
  io::GenerationRow r;
  r.generation = generation;
  r.evaluations = evaluations;
  const std::vector<optimizer::CoverageEnergy> obj = Objectives(pop);
  std::vector<optimizer::CoverageEnergy> front;
  for (std::size_t i : optimizer::NonDominated(obj)) front.push_back(obj[i]);
  r.hypervolume = optimizer::Hypervolume(front);
  for (const io::Individual& i : pop) {
    r.best_coverage = std::max(r.best_coverage, i.coverage);
    r.best_energy = std::max(r.best_energy, i.energy_remaining);
  }
  r.wall_s = wall_s;
  return r;
}

std::vector<double> ToRecord(const io::GenerationRow& r) {
  return {static_cast<double>(r.generation), static_cast<double>(r.evaluations), r.hypervolume,
          r.best_coverage, r.best_energy, r.wall_s};
}

io::GenerationRow FromRecord(const std::vector<double>& v) {
  io::GenerationRow r;
  r.generation = static_cast<int>(v.at(0));
  r.evaluations = static_cast<unsigned long long>(v.at(1));
  r.hypervolume = v.at(2);
  r.best_coverage = v.at(3);
  r.best_energy = v.at(4);
  r.wall_s = v.at(5);
  return r;
}

std::string ReadText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

sim::Scenario ExperimentScenario(const std::string& name_or_path, int uav_count, int steps, double dt_s) {
  sim::Scenario s = io::ReadScenario(name_or_path);
  s.fleet.uav_count = uav_count;
  s.steps = steps;
  s.dt_s = dt_s;
  return s;
}

std::shared_ptr<const sim::ScenarioSet> BuildScenarioSet(const std::vector<std::string>& names,
                                                         const io::ExperimentConfig& e) {
  auto set = std::make_shared<sim::ScenarioSet>();
  for (const std::string& n : names) set->Add(ExperimentScenario(n, e.uav_count, e.steps, e.dt_s));
  return set;
}

EvolutionOutcome RunEvolution(const EvolveSettings& settings, const std::filesystem::path& out) {
  const io::ExperimentConfig& e = settings.experiment;
  const std::string& label = settings.label;
  EvolutionOutcome outcome;
  const auto start = Clock::now();
  const std::filesystem::path checkpoint = out / kCheckpoint;
  if (settings.resume && !std::filesystem::exists(checkpoint)) {
    throw core::InputError(checkpoint.string(), 0, "--resume", "no checkpoint to resume from");
  }
  io::EnsureDirectory(out);  // only now: a refused resume leaves nothing behind

  // The training fires, built once and shared by every evaluation on every thread.
  std::shared_ptr<const sim::ScenarioSet> train = BuildScenarioSet(e.train_scenarios, e);
  outcome.fire_history_s = SecondsSince(start);
  auto fitness = std::make_shared<const optimizer::FitnessFunction>(
      [train](const std::vector<double>& genes) -> std::vector<double> {
        const sim::MeanObjectives m = sim::EvaluateMean(*train, core::Gains::FromGenes(genes));
        return {-m.coverage, -m.energy_remaining};  // both minimised
      });

  std::vector<double> lower, upper;
  for (int g = 0; g < core::kGeneCount; ++g) {
    lower.push_back(core::Gains::LowerBound(g));
    upper.push_back(core::Gains::UpperBound(g));
  }
  const std::string fingerprint = Fingerprint(e);
  std::unique_ptr<optimizer::Nsga2Driver> driver;
  double wall_before = 0.0;  // wall time of earlier invocations of a resumed run
  if (settings.resume) {
    try {
      driver = std::make_unique<optimizer::Nsga2Driver>(
          optimizer::Nsga2Driver::Deserialize(ReadText(checkpoint), fitness, settings.threads));
    } catch (const std::runtime_error& err) {
      throw core::InputError(checkpoint.string(), 0, "--resume", err.what());
    }
    if (driver->fingerprint() != fingerprint) {
      throw core::InputError(checkpoint.string(), 0, "--resume",
                             "the checkpoint belongs to another run (" + driver->fingerprint() +
                                 "), not to this one (" + fingerprint + ")");
    }
    for (const std::vector<double>& r : driver->records()) outcome.generations.push_back(FromRecord(r));
    if (!outcome.generations.empty()) wall_before = outcome.generations.back().wall_s;
    std::cerr << label << ": resuming after generation " << driver->generation() << "\n";
  } else {
    optimizer::Nsga2Settings s;
    s.population = static_cast<unsigned>(e.optimizer.population);
    s.crossover_probability = e.optimizer.crossover_probability;
    s.mutation_probability = e.optimizer.mutation_probability;
    s.eta_c = e.optimizer.eta_c;
    s.eta_m = e.optimizer.eta_m;
    s.seed = e.optimizer.seed;
    s.threads = settings.threads;
    if (e.optimizer.initial_gains.size() >= s.population) {
      throw core::InputError("", 0, "optimizer.initial_gains",
                             "at most population - 1 = " + std::to_string(s.population - 1) + " entries, got " +
                                 std::to_string(e.optimizer.initial_gains.size()));
    }
    std::vector<std::vector<double>> initial;
    for (const std::string& g : e.optimizer.initial_gains) initial.push_back(io::ReadGains(g).ToGenes());
    const optimizer::FitnessProblem problem(lower, upper, 2, "firetrack " + e.name, fitness);
    driver = std::make_unique<optimizer::Nsga2Driver>(problem, s, fingerprint, initial);
    const io::GenerationRow row =
        Summarise(0, driver->evaluations(), Individuals(driver->population()), SecondsSince(start));
    outcome.generations.push_back(row);
    driver->records().push_back(ToRecord(row));
    io::WriteFileAtomic(checkpoint, driver->Serialize());
  }

  auto report = [&](const io::GenerationRow& r) {
    const int done = r.generation;
    const double per_gen = done > 0 ? (r.wall_s - outcome.generations.front().wall_s) / std::max(1, done) : 0.0;
    char line[256];
    std::snprintf(line, sizeof line,
                  "%s: generation %d/%d, %llu evaluations, best FC %.4f, best RE %.4f, "
                  "hypervolume %.5f, %.1f s, ETA %.0f s",
                  label.c_str(), done, e.optimizer.generations, r.evaluations, r.best_coverage,
                  r.best_energy, r.hypervolume, r.wall_s,
                  per_gen * std::max(0, e.optimizer.generations - done));
    std::cerr << line << "\n";
  };
  report(outcome.generations.back());

  const auto evolve_start = Clock::now();
  while (driver->generation() < e.optimizer.generations) {
    driver->Evolve();
    const io::GenerationRow row = Summarise(driver->generation(), driver->evaluations(),
                                            Individuals(driver->population()),
                                            wall_before + SecondsSince(start));
    outcome.generations.push_back(row);
    driver->records().push_back(ToRecord(row));
    io::WriteFileAtomic(checkpoint, driver->Serialize());  // after every generation
    io::WriteGenerationsCsv(out / "generations.csv", outcome.generations);
    report(row);
  }
  outcome.evolution_s = SecondsSince(evolve_start);
  outcome.evaluations = driver->evaluations();

  // Results of the last generation.
  outcome.population = Individuals(driver->population());
  const std::vector<optimizer::CoverageEnergy> obj = Objectives(outcome.population);
  for (std::size_t i : optimizer::NonDominated(obj)) outcome.front.push_back(outcome.population[i]);
  outcome.balanced = optimizer::BalancedIndex(Objectives(outcome.front));

  io::WriteGenerationsCsv(out / "generations.csv", outcome.generations);
  io::WriteIndividualsCsv(out / "front.csv", outcome.front);
  io::WriteIndividualsCsv(out / "population.csv", outcome.population);
  const io::Individual& b = outcome.front.at(static_cast<std::size_t>(outcome.balanced));
  char description[200];
  std::snprintf(description, sizeof description,
                "balanced solution of NSGA-II on %s, seed %u, generation %d: mean FC %.6f, RE %.6f",
                e.name.c_str(), e.optimizer.seed, driver->generation(), b.coverage, b.energy_remaining);
  io::WriteFileAtomic(out / "balanced.yaml", io::GainsYaml(b.gains, e.name + "-balanced", description));

  io::FrontFigure fig;
  for (const io::Individual& i : outcome.population) fig.population.push_back({i.coverage, i.energy_remaining});
  for (const io::Individual& i : outcome.front) fig.front.push_back({i.coverage, i.energy_remaining});
  fig.balanced = outcome.balanced;
  fig.title = "NSGA-II front, " + e.name + " experiment, generation " + std::to_string(driver->generation());
  fig.subtitle = "population " + std::to_string(e.optimizer.population) + ", seed " +
                 std::to_string(e.optimizer.seed) + ", mean over " +
                 std::to_string(e.train_scenarios.size()) + " training scenarios, " +
                 std::to_string(e.uav_count) + " UAVs";
  io::RenderFrontFigure(fig, out / "front.png", out / "front.svg");
  return outcome;
}

sim::Scenario JobScenario(const sim::ScenarioSet& set, const EvaluationJob& job) {
  sim::Scenario s = set.scenario(job.scenario);
  s.fleet.uav_count = job.uav_count;
  if (job.boundary_target) s.control.boundary_target = *job.boundary_target;
  return s;
}

std::vector<EvaluationOutcome> RunEvaluations(const sim::ScenarioSet& set,
                                              const std::vector<EvaluationJob>& jobs, unsigned threads,
                                              const std::string& progress_label) {
  std::vector<EvaluationOutcome> outcomes(jobs.size());
  const auto start = std::chrono::steady_clock::now();
  std::atomic<std::size_t> finished{0};
  std::mutex progress_mutex;
  auto run = [&](std::size_t i) {
    const EvaluationJob& job = jobs[i];
    const sim::Scenario s = JobScenario(set, job);
    try {
      sim::RunResult r = sim::Fly(s, job.gains, set.history(job.scenario), job.flight,
                                  sim::RunOptions{.record_tracks = job.record_tracks});
      outcomes[i].metrics = std::move(r.metrics);
      outcomes[i].tracks = std::move(r.tracks);
      outcomes[i].fleet_energy = std::move(r.fleet_energy);
    } catch (const core::RunError& err) {
      outcomes[i].failure = err.what();
      outcomes[i].metrics.scenario = s.name;
      outcomes[i].metrics.uav_count = s.fleet.uav_count;
      outcomes[i].metrics.dynamics = job.flight.dynamics;
      outcomes[i].metrics.energy_model = job.flight.energy;
    }
    const std::size_t done = ++finished;
    if (!progress_label.empty() && job.flight.dynamics == sim::Dynamics::kRigidBody) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double eta = elapsed / static_cast<double>(done) * static_cast<double>(jobs.size() - done);
      const std::lock_guard lock(progress_mutex);
      std::cerr << progress_label << ": run " << done << "/" << jobs.size() << " (" << s.name << ", "
                << s.fleet.uav_count << " UAVs, rigid body) done, " << static_cast<int>(elapsed)
                << " s elapsed, ETA " << static_cast<int>(eta) << " s\n";
    }
  };
  const unsigned n = threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  tbb::task_arena arena(static_cast<int>(n));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, jobs.size(), 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) run(i);
                      },
                      tbb::simple_partitioner());
  });
  return outcomes;
}

void WriteEvaluationCsv(const std::filesystem::path& path, const sim::ScenarioSet& set,
                        const std::vector<EvaluationJob>& jobs,
                        const std::vector<EvaluationOutcome>& outcomes,
                        const std::vector<std::string>& set_labels) {
  io::CsvWriter csv({"scenario", "uav_count", "dynamics", "energy_model", "coverage_final", "coverage_mean",
                     "energy_remaining", "collisions", "crashed", "coverage_points_final", "min_separation_m",
                     "boundary_target", "set", "gains", "failure", "tracking_error_mps", "max_tilt_deg",
                     "physics_hz", "airframe", "energy_remaining_idealised", "energy_remaining_physical",
                     "mean_power_w"});
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const sim::RunMetrics& m = outcomes[i].metrics;
    const std::string& name = set.scenario(jobs[i].scenario).name;
    csv.Add(name).Add(jobs[i].uav_count).Add(sim::DynamicsName(jobs[i].flight.dynamics));
    csv.Add(sim::EnergyModelName(jobs[i].flight.energy));
    csv.Add(m.coverage_final).Add(m.coverage_mean).Add(m.energy_remaining).Add(m.collisions).Add(m.crashed);
    csv.Add(m.coverage_points_final).Add(m.min_separation_m);
    const bool centroid = JobScenario(set, jobs[i]).control.boundary_target == control::BoundaryTarget::kCentroid;
    csv.Add(centroid ? "centroid" : "nearest");
    csv.Add(jobs[i].scenario < set_labels.size() ? set_labels[jobs[i].scenario] : std::string());
    csv.Add(jobs[i].gains_label).Add(outcomes[i].failure);
    csv.Add(m.tracking_error_mps).Add(m.max_tilt_rad * 180.0 / std::numbers::pi).Add(m.physics_hz);
    csv.Add(jobs[i].flight.airframe != nullptr ? jobs[i].flight.airframe->name : std::string());
    csv.Add(m.energy_remaining_idealised).Add(m.energy_remaining_physical).Add(m.mean_power_w).EndRow();
  }
  csv.Save(path);
}

}  // namespace firetrack::app
