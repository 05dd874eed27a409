#include "io/evolution_output.hpp"

#include <charconv>
#include <cstdio>
#include <sstream>
#include <system_error>

#include "core/error.hpp"
#include "core/param_table.hpp"
#include "io/atomic_file.hpp"
#include "io/config_reader.hpp"
#include "io/csv_writer.hpp"
#include "io/experiment_schema.hpp"
#include "io/front_figure.hpp"
#include "io/input_file.hpp"

namespace firetrack::io {

namespace {

std::string Shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string List(const std::array<double, core::kGainPairs>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ", ";
    out += Shortest(values[i]);
  }
  out += ']';
  return out;
}

// YAML double-quoted scalar.
std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch == '\n' ? ' ' : ch;
  }
  return out + "\"";
}

}  // namespace

std::string GainsYaml(const core::Gains& gains, const std::string& name, const std::string& description) {
  std::string out = "# Potential-field gains (c1..c10, e1..e10 in the paper's chromosome order), written by firetrack.\n";
  out += "name: ";
  out += Quoted(name);
  out += "\ndescription: ";
  out += Quoted(description);
  out += "\npotential_fields:\n  c: ";
  out += List(gains.c);
  out += "\n  e: ";
  out += List(gains.e);
  out += "\n";
  return out;
}

void WriteIndividualsCsv(const std::filesystem::path& path, const std::vector<optimizer::Individual>& individuals) {
  std::vector<std::string> header = {"coverage", "energy_remaining"};
  for (const char* prefix : {"c", "e"}) {
    for (int i = 1; i <= core::kGainPairs; ++i) header.push_back(std::string(prefix).append(std::to_string(i)));
  }
  CsvWriter csv(std::move(header));
  for (const optimizer::Individual& ind : individuals) {
    csv.Add(ind.coverage).Add(ind.energy_remaining);
    for (double c : ind.gains.c) csv.Add(c);
    for (double e : ind.gains.e) csv.Add(e);
    csv.EndRow();
  }
  csv.Save(path);
}

void WriteGenerationsCsv(const std::filesystem::path& path, const std::vector<optimizer::GenerationRow>& rows) {
  CsvWriter csv({"generation", "evaluations", "hypervolume", "best_coverage", "best_energy", "wall_s"});
  for (const optimizer::GenerationRow& r : rows) {
    csv.Add(r.generation).Add(r.evaluations).Add(r.hypervolume).Add(r.best_coverage).Add(r.best_energy)
        .Add(r.wall_s).EndRow();
  }
  csv.Save(path);
}

std::optional<std::string> FileCheckpoint::Load() const {
  std::error_code error;
  if (std::filesystem::status(path_, error).type() == std::filesystem::file_type::not_found) return std::nullopt;
  return ReadInputFile(path_.string(), "--resume", kMaxCheckpointBytes);  // a regular file, capped
}

void FileCheckpoint::Save(const std::string& text) { WriteFileAtomic(path_, text); }

optimizer::EvolutionSettings EvolutionSettingsOf(const ExperimentConfig& e) {
  optimizer::EvolutionSettings s;
  const OptimizerConfig& o = e.optimizer;
  s.nsga2.population = static_cast<unsigned>(o.population);
  s.nsga2.crossover_probability = o.crossover_probability;
  s.nsga2.mutation_probability = o.mutation_probability;
  s.nsga2.eta_c = o.eta_c;
  s.nsga2.eta_m = o.eta_m;
  s.nsga2.seed = o.seed;
  s.generations = o.generations;
  for (const std::string& g : o.initial_gains) s.initial.push_back(ReadGains(g));
  s.initial_names = o.initial_gains;
  // The field-scaled warm starts follow, named NAME*SCALE in the fingerprint (docs/optimizer.md).
  for (std::size_t i = 0; i < o.initial_gains.size(); ++i) {
    for (const double scale : o.initial_field_scales) {
      s.initial.push_back(ScaleField(s.initial[i], scale));
      s.initial_names.push_back(o.initial_gains[i] + "*" + core::FormatNumber(scale));
    }
  }
  std::ostringstream problem;
  problem.precision(17);
  problem << "experiment=" << e.name << ";train=";
  for (const std::string& name : e.train_scenarios) problem << name << ",";
  problem << ";uavs=" << e.uav_count << ";steps=" << e.steps << ";dt=" << e.dt_s;
  // Kinematic, idealised runs keep the fingerprint they always had; other flights are named.
  if (e.dynamics != sim::Dynamics::kKinematic || e.energy != sim::EnergyModel::kIdealised) {
    problem << ";dynamics=" << sim::DynamicsName(e.dynamics) << ";energy=" << sim::EnergyModelName(e.energy);
  }
  // Likewise the field mode, when the experiment sets one; rigid-body runs now score a
  // crashed UAV's unspent energy as spent, which an older checkpoint did not.
  if (const auto field_mode = ExperimentFieldMode(e)) problem << ";field_mode=" << sim::FieldModeName(*field_mode);
  if (e.dynamics == sim::Dynamics::kRigidBody) problem << ";crashed_energy=spent";
  s.problem = problem.str();
  return s;
}

void WriteEvolutionOutputs(const std::filesystem::path& dir, const optimizer::EvolutionSession& session,
                           const ExperimentConfig& e) {
  const std::vector<optimizer::Individual> population = session.Population();
  const std::vector<optimizer::Individual> front = session.Front();
  const int balanced = session.BalancedIndex();
  WriteGenerationsCsv(dir / "generations.csv", session.generations());
  WriteIndividualsCsv(dir / "front.csv", front);
  WriteIndividualsCsv(dir / "population.csv", population);
  const optimizer::Individual& b = front.at(static_cast<std::size_t>(balanced));
  char description[200];
  std::snprintf(description, sizeof description,
                "balanced solution of NSGA-II on %s, seed %u, generation %d: mean FC %.6f, RE %.6f", e.name.c_str(),
                e.optimizer.seed, session.generation(), b.coverage, b.energy_remaining);
  WriteFileAtomic(dir / "balanced.yaml", GainsYaml(b.gains, e.name + "-balanced", description));

  FrontFigure fig;
  for (const optimizer::Individual& i : population) fig.population.push_back({i.coverage, i.energy_remaining});
  for (const optimizer::Individual& i : front) fig.front.push_back({i.coverage, i.energy_remaining});
  fig.balanced = balanced;
  fig.title = "NSGA-II front, " + e.name + " experiment, generation " + std::to_string(session.generation());
  fig.subtitle = "population " + std::to_string(e.optimizer.population) + ", seed " +
                 std::to_string(e.optimizer.seed) + ", mean over " + std::to_string(e.train_scenarios.size()) +
                 " training scenarios, " + std::to_string(e.uav_count) + " UAVs, " + std::to_string(e.steps) + " steps, " +
                 sim::DynamicsName(e.dynamics) + ", " + sim::EnergyModelName(e.energy) + " energy";
  RenderFrontFigure(fig, dir / "front.png", dir / "front.svg");
}

}  // namespace firetrack::io
