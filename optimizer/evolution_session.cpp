#include "optimizer/evolution_session.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"
#include "optimizer/pareto.hpp"

namespace firetrack::optimizer {

namespace {

using Clock = std::chrono::steady_clock;

std::vector<Individual> Individuals(const pagmo::population& pop) {
  std::vector<Individual> out;
  for (std::size_t i = 0; i < pop.size(); ++i) {
    Individual ind;
    ind.gains = core::Gains::FromGenes(pop.get_x()[i]);
    ind.coverage = -pop.get_f()[i][0];
    ind.energy_remaining = -pop.get_f()[i][1];
    out.push_back(ind);
  }
  return out;
}

std::vector<CoverageEnergy> Objectives(const std::vector<Individual>& v) {
  std::vector<CoverageEnergy> out;
  for (const Individual& i : v) out.push_back({i.coverage, i.energy_remaining});
  return out;
}

GenerationRow Summarise(int generation, std::uint64_t evaluations, const std::vector<Individual>& pop,
                        double wall_s) {
  GenerationRow r;
  r.generation = generation;
  r.evaluations = evaluations;
  const std::vector<CoverageEnergy> obj = Objectives(pop);
  std::vector<CoverageEnergy> front;
  for (std::size_t i : NonDominated(obj)) front.push_back(obj[i]);
  r.hypervolume = Hypervolume(front);
  for (const Individual& i : pop) {
    r.best_coverage = std::max(r.best_coverage, i.coverage);
    r.best_energy = std::max(r.best_energy, i.energy_remaining);
  }
  r.wall_s = wall_s;
  return r;
}

// A row as the checkpoint's per-generation record, and back.
std::vector<double> ToRecord(const GenerationRow& r) {
  return {static_cast<double>(r.generation), static_cast<double>(r.evaluations), r.hypervolume,
          r.best_coverage, r.best_energy, r.wall_s};
}

GenerationRow FromRecord(const std::vector<double>& v) {
  if (v.size() != 6) throw std::runtime_error("unreadable checkpoint: a generation record of " +
                                              std::to_string(v.size()) + " numbers");
  GenerationRow r;
  r.generation = static_cast<int>(v[0]);
  r.evaluations = static_cast<unsigned long long>(v[1]);
  r.hypervolume = v[2];
  r.best_coverage = v[3];
  r.best_energy = v[4];
  r.wall_s = v[5];
  return r;
}

std::shared_ptr<const BatchFitness> Shared(BatchFitness fitness) {
  return std::make_shared<const BatchFitness>(std::move(fitness));
}

}  // namespace

std::string Fingerprint(const EvolutionSettings& s) {
  std::ostringstream f;
  f.precision(17);
  const Nsga2Settings& o = s.nsga2;
  f << s.problem << ";population=" << o.population << ";cr=" << o.crossover_probability
    << ";m=" << o.mutation_probability << ";eta_c=" << o.eta_c << ";eta_m=" << o.eta_m << ";seed=" << o.seed
    << ";initial=";
  for (const std::string& g : s.initial_names) f << g << ",";
  return f.str();
}

EvolutionSession::EvolutionSession(const EvolutionSettings& settings, std::unique_ptr<Nsga2Driver> driver,
                                   CheckpointStore& store)
    : settings_(settings), driver_(std::move(driver)), store_(&store), started_(Clock::now()) {}

EvolutionSession EvolutionSession::Start(const EvolutionSettings& settings, BatchFitness fitness,
                                         CheckpointStore& store) {
  const auto started = Clock::now();
  std::vector<double> lower, upper;
  for (int g = 0; g < core::kGeneCount; ++g) {
    lower.push_back(core::Gains::LowerBound(g));
    upper.push_back(core::Gains::UpperBound(g));
  }
  std::vector<std::vector<double>> initial;
  for (const core::Gains& g : settings.initial) initial.push_back(g.ToGenes());
  const FitnessProblem problem(lower, upper, 2, "firetrack", Shared(std::move(fitness)));
  EvolutionSession session(settings,
                           std::make_unique<Nsga2Driver>(problem, settings.nsga2, Fingerprint(settings), initial),
                           store);
  session.started_ = started;  // generation 0's evaluations count into its wall time
  session.Record();
  return session;
}

EvolutionSession EvolutionSession::Resume(const EvolutionSettings& settings, BatchFitness fitness,
                                          CheckpointStore& store) {
  const std::optional<std::string> text = store.Load();
  if (!text) throw core::InputError(store.label(), 0, "--resume", "no checkpoint to resume from");
  std::unique_ptr<Nsga2Driver> driver;
  std::vector<GenerationRow> rows;
  try {
    driver = std::make_unique<Nsga2Driver>(Nsga2Driver::Deserialize(*text, Shared(std::move(fitness))));
    for (const std::vector<double>& r : driver->records()) rows.push_back(FromRecord(r));
  } catch (const std::runtime_error& e) {
    throw core::InputError(store.label(), 0, "--resume", e.what());
  }
  const std::string expected = Fingerprint(settings);
  if (driver->fingerprint() != expected) {
    throw core::InputError(store.label(), 0, "--resume",
                           "the checkpoint belongs to another run (" + driver->fingerprint() +
                               "), not to this one (" + expected + ")");
  }
  EvolutionSession session(settings, std::move(driver), store);
  session.rows_ = std::move(rows);
  if (!session.rows_.empty()) session.wall_before_s_ = session.rows_.back().wall_s;
  return session;
}

void EvolutionSession::Record() {
  const double wall_s = wall_before_s_ + std::chrono::duration<double>(Clock::now() - started_).count();
  rows_.push_back(Summarise(driver_->generation(), driver_->evaluations(), Population(), wall_s));
  driver_->records().push_back(ToRecord(rows_.back()));
  store_->Save(driver_->Serialize());
}

const GenerationRow& EvolutionSession::Evolve() {
  driver_->Evolve();
  Record();
  return rows_.back();
}

void EvolutionSession::Run(const std::function<void(const EvolutionSession&)>& after) {
  if (after) after(*this);
  while (!done()) {
    Evolve();
    if (after) after(*this);
  }
}

double EvolutionSession::elapsed_s() const { return std::chrono::duration<double>(Clock::now() - started_).count(); }

std::vector<Individual> EvolutionSession::Population() const { return Individuals(driver_->population()); }

std::vector<Individual> EvolutionSession::Front() const {
  const std::vector<Individual> pop = Population();
  std::vector<Individual> front;
  for (std::size_t i : NonDominated(Objectives(pop))) front.push_back(pop[i]);
  return front;
}

int EvolutionSession::BalancedIndex() const { return optimizer::BalancedIndex(Objectives(Front())); }

}  // namespace firetrack::optimizer
