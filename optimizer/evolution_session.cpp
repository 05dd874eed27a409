#include "optimizer/evolution_session.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/fingerprint.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "optimizer/checkpoint_format.hpp"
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

constexpr std::size_t kRecordSize = 6;  // the numbers of ToRecord

GenerationRow FromRecord(const std::vector<double>& v) {
  GenerationRow r;
  r.generation = static_cast<int>(v[0]);
  r.evaluations = static_cast<unsigned long long>(v[1]);
  r.hypervolume = v[2];
  r.best_coverage = v[3];
  r.best_energy = v[4];
  r.wall_s = v[5];
  return r;
}

bool InUnit(double v) { return v >= 0.0 && v <= 1.0; }  // false for NaN too

constexpr std::size_t kQuotedFingerprintBytes = 1000;  // of a fingerprint, in a message

// The per-generation records must be those Record() wrote: one per generation 0..G, the
// evaluations of a population evaluated once per generation, fractions in [0, 1], wall time
// finite and never decreasing, and the last row the summary of the stored population.
std::vector<GenerationRow> CheckedRows(const Nsga2Driver& d, const std::vector<Individual>& pop) {
  const std::vector<std::vector<double>>& records = d.records();
  if (d.generation() < 0 || records.size() != static_cast<std::size_t>(d.generation()) + 1) {
    throw CheckpointError(d.lines().records, "unreadable checkpoint: " + std::to_string(records.size()) +
                                                 " generation records for generation " + std::to_string(d.generation()));
  }
  std::vector<GenerationRow> rows;
  for (std::size_t g = 0; g < records.size(); ++g) {
    const std::vector<double>& v = records[g];
    const std::string which = "unreadable checkpoint: the record of generation " + std::to_string(g);
    if (v.size() != kRecordSize) {
      throw CheckpointError(d.lines().record(g), which + " does not have " + std::to_string(kRecordSize) + " numbers");
    }
    const double evaluations = static_cast<double>(pop.size()) * static_cast<double>(g + 1);
    const double wall_before = rows.empty() ? 0.0 : rows.back().wall_s;
    if (v[0] != static_cast<double>(g) || v[1] != evaluations || !InUnit(v[2]) || !InUnit(v[3]) || !InUnit(v[4]) ||
        !std::isfinite(v[5]) || !(v[5] >= wall_before)) {
      throw CheckpointError(d.lines().record(g),
                            which + " is inconsistent (generation, evaluations, fractions in [0, 1], wall time)");
    }
    rows.push_back(FromRecord(v));
  }
  const GenerationRow now = Summarise(d.generation(), d.evaluations(), pop, rows.back().wall_s);
  const GenerationRow& last = rows.back();
  if (now.evaluations != last.evaluations || now.hypervolume != last.hypervolume ||
      now.best_coverage != last.best_coverage || now.best_energy != last.best_energy) {
    throw CheckpointError(d.lines().record(rows.size() - 1),
                          "unreadable checkpoint: the last generation's record does not summarise its population "
                          "(or the evaluation count is damaged)");
  }
  return rows;
}

// Genes inside core::Gains' bounds (the problem's bounds are those) and both objectives,
// -FC and -RE, in [-1, 0].
void CheckFiretrackPopulation(const Nsga2Driver& d) {
  const auto [lower, upper] = d.population().get_problem().get_bounds();
  if (lower.size() != static_cast<std::size_t>(core::kGeneCount)) {
    throw CheckpointError(d.lines().problem, "unreadable checkpoint: its problem does not have the gains' " +
                                                 std::to_string(core::kGeneCount) + " genes");
  }
  for (int g = 0; g < core::kGeneCount; ++g) {
    if (lower[g] != core::Gains::LowerBound(g) || upper[g] != core::Gains::UpperBound(g)) {
      throw CheckpointError(lower[g] != core::Gains::LowerBound(g) ? d.lines().lower : d.lines().upper,
                            "unreadable checkpoint: its problem's bounds are not the gains' bounds");
    }
  }
  if (d.population().get_problem().get_nf() != 2) {
    throw CheckpointError(d.lines().problem, "unreadable checkpoint: its problem does not have two objectives");
  }
  for (std::size_t i = 0; i < d.population().size(); ++i) {
    for (double f : d.population().get_f()[i]) {
      if (!(f >= -1.0 && f <= 0.0)) {
        throw CheckpointError(d.lines().individual(i), "unreadable checkpoint: individual " + std::to_string(i) +
                                                           " has an objective outside [-1, 0] (coverage and energy "
                                                           "are fractions)");
      }
    }
  }
}

std::shared_ptr<const BatchFitness> Shared(BatchFitness fitness) {
  return std::make_shared<const BatchFitness>(std::move(fitness));
}

}  // namespace

std::string Fingerprint(const EvolutionSettings& s) {
  const Nsga2Settings& o = s.nsga2;
  core::Fingerprint f(s.problem);
  f.Add("population", o.population).Add("cr", o.crossover_probability).Add("m", o.mutation_probability);
  f.Add("eta_c", o.eta_c).Add("eta_m", o.eta_m).Add("seed", o.seed);
  for (const std::string& g : s.initial_names) f.Add("initial", g);
  return f.text();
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

CheckedCheckpoint EvolutionSession::ReadCheckpoint(const EvolutionSettings& settings, const CheckpointStore& store) {
  const std::optional<std::string> text = store.Load();
  if (!text) throw core::InputError(store.label(), 0, "--resume", "no checkpoint to resume from");
  return ParseCheckpoint(*text, settings, store.label());
}

CheckedCheckpoint EvolutionSession::ParseCheckpoint(const std::string& text, const EvolutionSettings& settings,
                                                    const std::string& label) {
  const std::string body = UnsealCheckpoint(text, label);
  CheckedCheckpoint c;
  try {
    c.driver = std::make_unique<Nsga2Driver>(Nsga2Driver::Deserialize(body));
    const std::string expected = Fingerprint(settings);
    if (c.driver->fingerprint() != expected) {
      throw CheckpointError(c.driver->lines().fingerprint,
                            "the checkpoint belongs to another run (" +
                                core::Printable(c.driver->fingerprint(), kQuotedFingerprintBytes) +
                                "), not to this one (" + core::Printable(expected, kQuotedFingerprintBytes) + ")");
    }
    c.driver->Validate(settings.nsga2);
    CheckFiretrackPopulation(*c.driver);
    c.rows = CheckedRows(*c.driver, Individuals(c.driver->population()));
  } catch (const CheckpointError& e) {
    throw core::InputError(label, CheckpointFileLine(e.line()), "--resume", e.what());
  }
  return c;
}

EvolutionSession EvolutionSession::Resume(const EvolutionSettings& settings, BatchFitness fitness,
                                          CheckpointStore& store, CheckedCheckpoint checkpoint) {
  if (!checkpoint.driver) throw std::invalid_argument("EvolutionSession::Resume: an empty checkpoint");
  checkpoint.driver->Attach(Shared(std::move(fitness)));
  EvolutionSession session(settings, std::move(checkpoint.driver), store);
  session.rows_ = std::move(checkpoint.rows);
  if (!session.rows_.empty()) session.wall_before_s_ = session.rows_.back().wall_s;
  return session;
}

void EvolutionSession::Record() {
  const double wall_s = wall_before_s_ + std::chrono::duration<double>(Clock::now() - started_).count();
  rows_.push_back(Summarise(driver_->generation(), driver_->evaluations(), Population(), wall_s));
  driver_->records().push_back(ToRecord(rows_.back()));
  store_->Save(SealCheckpoint(driver_->Serialize()));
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
