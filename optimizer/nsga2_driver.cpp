#include "optimizer/nsga2_driver.hpp"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cstdint>
#include <limits>
#include <locale>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include <boost/archive/text_iarchive.hpp>
#include <boost/archive/text_oarchive.hpp>
#include <boost/optional.hpp>
#include <boost/serialization/optional.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/s11n.hpp>

#include <pagmo/batch_evaluators/member_bfe.hpp>

namespace firetrack::optimizer {

namespace {

constexpr unsigned kGenerationsPerCall = 1;  // one generation per evolve() call, checkpointed
constexpr std::size_t kEngineWords = 624;    // std::mt19937's state (pagmo's random engine)
constexpr std::uint64_t kMaxWord = 0xffffffffULL;
constexpr std::uint64_t kMaxSeed = std::numeric_limits<unsigned>::max();
constexpr int kMinPopulation = 8;            // Nsga2Driver's constructor: a multiple of 4, >= 8

// pagmo 2.18's members of nsga2 and population in the order their serialize/save archive
// them (pagmo/algorithms/nsga2.cpp, pagmo/population.hpp), with the same types, so that an
// archive of one of these reads as the pagmo object and back. pagmo keeps the members
// private: the checkpoint reads and writes them through these mirrors, and the mirror of a
// loaded object is checked against the one it was loaded from (Rebuilt), so a pagmo of
// another layout is found at once, as a logic error, never read into wrong members.
struct AlgorithmFields {
  unsigned gen = kGenerationsPerCall;
  double cr = 0.0, eta_c = 0.0, m = 0.0, eta_m = 0.0;
  std::mt19937 engine;  // pagmo::detail::random_engine_type
  unsigned seed = 0;
  unsigned verbosity = 0;
  pagmo::nsga2::log_type log;
  boost::optional<pagmo::bfe> bfe;

  template <typename Archive>
  void serialize(Archive& ar, unsigned /*version*/) {
    pagmo::detail::archive(ar, gen, cr, eta_c, m, eta_m, engine, seed, verbosity, log, bfe);
  }
};

struct PopulationFields {
  pagmo::problem problem;
  std::vector<unsigned long long> ids;
  std::vector<pagmo::vector_double> x, f;
  pagmo::vector_double champion_x, champion_f;  // empty: a multi-objective problem has none
  std::mt19937 engine;
  unsigned seed = 0;

  template <typename Archive>
  void serialize(Archive& ar, unsigned /*version*/) {
    pagmo::detail::archive(ar, problem, ids, x, f, champion_x, champion_f, engine, seed);
  }
};

template <typename T>
std::string Archive(const T& object) {
  std::ostringstream out;
  {
    boost::archive::text_oarchive ar(out);
    ar << object;
  }
  return out.str();
}

// Loads an archive that this file wrote itself (never a file's text).
template <typename T>
void Load(const std::string& archive, T& object) {
  std::istringstream in(archive);
  boost::archive::text_iarchive ar(in);
  ar >> object;
}

// The mirror of a pagmo object: its archive read into the mirror's members.
template <typename Fields, typename T>
Fields FieldsOf(const T& object) {
  Fields fields;
  Load(Archive(object), fields);
  return fields;
}

// A pagmo object loaded from the archive of `fields`; a logic error unless archiving it again
// gives that archive byte for byte (then every member holds what `fields` holds).
template <typename T, typename Fields>
T Rebuilt(const Fields& fields) {
  const std::string archive = Archive(fields);
  T object;
  Load(archive, object);
  if (Archive(object) != archive) {
    throw std::logic_error("Nsga2Driver: pagmo's archive layout is not the one firetrack mirrors (pagmo 2.18)");
  }
  return object;
}

// The C++ standard's text of a random engine's state (624 words and the index), "C" locale:
// what pagmo archives.
std::string EngineText(const std::mt19937& engine) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << engine;
  return out.str();
}

// A line of 624 words below 2^32 and an index <= 624 as the engine whose state they are.
std::mt19937 ReadEngine(BodyLine line) {
  const std::vector<std::uint64_t> words = line.Uints("word", kEngineWords, kMaxWord);
  const std::uint64_t index = line.Uint("index (the 625th number)", kEngineWords);
  line.Done();
  std::string text;
  char digits[24];
  for (const std::uint64_t w : words) {
    text.append(digits, std::to_chars(digits, digits + sizeof digits, w).ptr);
    text += ' ';
  }
  text.append(digits, std::to_chars(digits, digits + sizeof digits, index).ptr);
  std::mt19937 engine;
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  in >> engine;
  if (!in) throw std::logic_error("Nsga2Driver: a checked engine state did not load");
  return engine;  // what it holds is checked with the rest (Rebuilt)
}

double InRange(BodyLine& line, std::string_view name, double lo, double hi, bool hi_open) {
  const double v = line.DoubleField(name);
  if (!(v >= lo && (hi_open ? v < hi : v <= hi))) {
    line.Fail(std::string(name) + " " + std::to_string(v) + " is outside [" + std::to_string(lo) + ", " +
              std::to_string(hi) + (hi_open ? ")" : "]") + ", pagmo's range for it");
  }
  return v;
}

// The population's `size` individual lines: index, pagmo ID, genes (each inside
// [lower, upper]) and objectives; `first_line` gets the first one's line.
void ReadIndividuals(BodyReader& in, std::uint64_t size, const std::vector<double>& lower,
                     const std::vector<double>& upper, std::uint64_t objectives, std::uint64_t body_bytes,
                     int& first_line, PopulationFields& population) {
  const std::uint64_t genes = lower.size();
  for (std::uint64_t i = 0; i < size; ++i) {
    BodyLine line = in.Next("individual");
    if (i == 0) first_line = line.line();
    const std::string who = "individual " + std::to_string(i);
    if (line.Uint("index", body_bytes) != i) line.Fail("its index is not " + std::to_string(i) + ", its place");
    population.ids.push_back(line.UintField("id", std::numeric_limits<unsigned long long>::max()));
    line.Word("x");
    population.x.push_back(line.Doubles("genes", genes));
    for (std::size_t g = 0; g < genes; ++g) {
      const double v = population.x.back()[g];
      if (v < lower[g] || v > upper[g]) {
        line.Fail("gene " + std::to_string(g + 1) + " of " + who + " is outside [" + std::to_string(lower[g]) +
                  ", " + std::to_string(upper[g]) + "]");
      }
    }
    line.Word("f");
    population.f.push_back(line.Doubles("objectives", objectives));
    line.Done();
  }
}

}  // namespace

Nsga2Driver::Nsga2Driver(const FitnessProblem& problem, const Nsga2Settings& s, std::string fingerprint,
                         const std::vector<std::vector<double>>& initial)
    : algorithm_(kGenerationsPerCall, s.crossover_probability, s.eta_c, s.mutation_probability, s.eta_m,
                 s.seed),
      fingerprint_(std::move(fingerprint)),
      settings_(s) {
  if (s.population < kMinPopulation || s.population % 4 != 0) {
    throw std::invalid_argument("Nsga2Driver: population must be a multiple of 4 and >= 8, got " +
                                std::to_string(s.population));
  }
  if (initial.size() >= static_cast<std::size_t>(s.population)) {
    throw std::invalid_argument("Nsga2Driver: at most population - 1 initial individuals");
  }
  if (problem.get_nobj() < 2) throw std::invalid_argument("Nsga2Driver: NSGA-II needs at least two objectives");
  // Every batch goes to the problem's batch_fitness in one call (member_bfe).
  const pagmo::bfe evaluator{pagmo::member_bfe{}};
  algorithm_.set_bfe(evaluator);
  // Random individuals drawn from the seed, evaluated in one batch, then the given ones
  // (evaluated one by one: a batch of one each; there are few).
  population_ = pagmo::population(pagmo::problem(problem), evaluator, s.population - initial.size(), s.seed);
  for (const std::vector<double>& x : initial) population_.push_back(x);
}

Nsga2Driver Nsga2Driver::Deserialize(const std::string& text, std::shared_ptr<const BatchFitness> fitness) {
  Nsga2Driver d;
  CheckpointLines& at = d.lines_;
  BodyReader in(text);
  const std::uint64_t body_bytes = text.size();  // no count can exceed it: each item takes bytes

  BodyLine line = in.Next("fingerprint");
  at.fingerprint = line.line();
  d.fingerprint_ = line.Text("fingerprint");
  line.Done();

  line = in.Next("generation");
  at.generation = line.line();
  d.generation_ = static_cast<int>(line.Uint("generation", INT_MAX));
  line.Done();

  AlgorithmFields algorithm;
  line = in.Next("nsga2");
  at.algorithm = line.line();
  algorithm.cr = InRange(line, "cr", 0.0, 1.0, true);
  algorithm.eta_c = InRange(line, "eta_c", 1.0, 100.0, false);
  algorithm.m = InRange(line, "m", 0.0, 1.0, false);
  algorithm.eta_m = InRange(line, "eta_m", 1.0, 100.0, false);
  algorithm.seed = static_cast<unsigned>(line.UintField("seed", kMaxSeed));
  line.Done();
  line = in.Next("nsga2_engine");
  at.algorithm_engine = line.line();
  algorithm.engine = ReadEngine(line);

  line = in.Next("problem");
  at.problem = line.line();
  const std::string name = line.TextField("name");
  const std::uint64_t genes = line.UintField("genes", body_bytes);
  const std::uint64_t objectives = line.UintField("objectives", std::min<std::uint64_t>(body_bytes, UINT_MAX));
  const std::uint64_t fevals = line.UintField("fevals", std::numeric_limits<std::uint64_t>::max());
  line.Done();
  if (genes < 1) line.Fail("a problem of no genes");
  if (objectives < 2) line.Fail("fewer than two objectives: NSGA-II is multi-objective");
  line = in.Next("lower");
  at.lower = line.line();
  const std::vector<double> lower = line.Doubles("lower bounds", genes);
  line.Done();
  line = in.Next("upper");
  at.upper = line.line();
  const std::vector<double> upper = line.Doubles("upper bounds", genes);
  line.Done();
  for (std::size_t g = 0; g < genes; ++g) {
    if (!(lower[g] < upper[g])) {
      line.Fail("upper bound " + std::to_string(g + 1) + " is not above lower bound " + std::to_string(g + 1) +
                " (NSGA-II needs lower < upper)");
    }
  }

  PopulationFields population;
  line = in.Next("population");
  at.population = line.line();
  const std::uint64_t size = line.UintField("size", body_bytes);
  population.seed = static_cast<unsigned>(line.UintField("seed", kMaxSeed));
  line.Done();
  if (size < kMinPopulation || size % 4 != 0) {
    line.Fail("a population of " + std::to_string(size) + ", not a multiple of 4 of at least 8 (NSGA-II's)");
  }
  line = in.Next("population_engine");
  at.population_engine = line.line();
  population.engine = ReadEngine(line);

  ReadIndividuals(in, size, lower, upper, objectives, body_bytes, at.first_individual, population);

  line = in.Next("records");
  at.records = line.line();
  const std::uint64_t records = line.Uint("count", std::min<std::uint64_t>(body_bytes, INT_MAX));
  line.Done();
  for (std::uint64_t g = 0; g < records; ++g) {
    line = in.Next("record");
    if (line.Uint("index", body_bytes) != g) line.Fail("its index is not " + std::to_string(g) + ", its place");
    d.records_.push_back(line.Doubles("numbers", line.left()));
  }
  line = in.Next("end");
  line.Done();
  in.End();

  // Every field is checked: pagmo's objects from them. The problem's constructors check what
  // is checked above already (bounds, objectives); their refusal is one more safety net.
  try {
    population.problem = pagmo::problem(FitnessProblem(lower, upper, static_cast<unsigned>(objectives), name, nullptr));
  } catch (const std::invalid_argument&) {
    throw CheckpointError(at.problem, "unreadable checkpoint: problem: its bounds or dimensions are not a problem's");
  }
  population.problem.increment_fevals(fevals);
  d.population_ = Rebuilt<pagmo::population>(population);
  d.algorithm_ = Rebuilt<pagmo::nsga2>(algorithm);
  d.settings_ = {static_cast<int>(size), algorithm.cr, algorithm.eta_c, algorithm.m, algorithm.eta_m,
                 algorithm.seed};
  d.Attach(std::move(fitness));
  d.algorithm_.set_bfe(pagmo::bfe{pagmo::member_bfe{}});
  return d;
}

void Nsga2Driver::Validate(const Nsga2Settings& s) const {
  const Nsga2Settings& a = settings_;
  if (a.crossover_probability != s.crossover_probability || a.eta_c != s.eta_c ||
      a.mutation_probability != s.mutation_probability || a.eta_m != s.eta_m || a.seed != s.seed) {
    throw CheckpointError(
        lines_.algorithm,
        "unreadable checkpoint: its NSGA-II settings are not those of this run (one generation per call, crossover " +
            std::to_string(s.crossover_probability) + ", eta_c " + std::to_string(s.eta_c) + ", mutation " +
            std::to_string(s.mutation_probability) + ", eta_m " + std::to_string(s.eta_m) + ", seed " +
            std::to_string(s.seed) + ")");
  }
  const std::size_t n = population_.size();
  if (n != static_cast<std::size_t>(s.population)) {
    throw CheckpointError(lines_.population, "unreadable checkpoint: a population of " + std::to_string(n) +
                                                 ", but this run's is " + std::to_string(s.population));
  }
  if (population_.get_seed() != s.seed) {
    throw CheckpointError(lines_.population, "unreadable checkpoint: a population seeded with " +
                                                 std::to_string(population_.get_seed()) + ", but this run's seed is " +
                                                 std::to_string(s.seed));
  }
}

void Nsga2Driver::Attach(std::shared_ptr<const BatchFitness> fitness) {
  population_.get_problem().extract<FitnessProblem>()->Attach(std::move(fitness));
}

void Nsga2Driver::Evolve() {
  population_ = algorithm_.evolve(population_);
  ++generation_;
}

std::string Nsga2Driver::Serialize() const {
  const AlgorithmFields a = FieldsOf<AlgorithmFields>(algorithm_);
  const PopulationFields p = FieldsOf<PopulationFields>(population_);
  if (a.gen != kGenerationsPerCall || a.verbosity != 0 || !a.log.empty() || !p.champion_x.empty() ||
      !p.champion_f.empty()) {
    throw std::logic_error("Nsga2Driver: a state the checkpoint does not hold (generations per call, verbosity, "
                           "log or champion)");
  }
  const pagmo::problem& problem = p.problem;
  const auto [lower, upper] = problem.get_bounds();
  BodyWriter out;
  out.Line("fingerprint").Token(EscapeText(fingerprint_));
  out.Line("generation").Uint(static_cast<std::uint64_t>(generation_));
  out.Line("nsga2").DoubleField("cr", a.cr).DoubleField("eta_c", a.eta_c).DoubleField("m", a.m);
  out.DoubleField("eta_m", a.eta_m).Field("seed", a.seed);
  out.Line("nsga2_engine").Token(EngineText(a.engine));
  out.Line("problem").Field("name", EscapeText(problem.get_name())).Field("genes", problem.get_nx());
  out.Field("objectives", problem.get_nobj()).Field("fevals", problem.get_fevals());
  out.Line("lower").Doubles(lower);
  out.Line("upper").Doubles(upper);
  out.Line("population").Field("size", p.ids.size()).Field("seed", p.seed);
  out.Line("population_engine").Token(EngineText(p.engine));
  for (std::size_t i = 0; i < p.ids.size(); ++i) {
    out.Line("individual").Uint(i).Field("id", p.ids[i]).Token("x").Doubles(p.x[i]).Token("f").Doubles(p.f[i]);
  }
  out.Line("records").Uint(records_.size());
  for (std::size_t g = 0; g < records_.size(); ++g) out.Line("record").Uint(g).Doubles(records_[g]);
  out.Line("end");
  return out.Finish();
}

}  // namespace firetrack::optimizer
