#include "optimizer/nsga2_driver.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <locale>
#include <new>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include <boost/archive/archive_exception.hpp>
#include <boost/archive/text_iarchive.hpp>
#include <boost/archive/text_oarchive.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/s11n.hpp>

#include <pagmo/batch_evaluators/member_bfe.hpp>

namespace firetrack::optimizer {

namespace {

constexpr unsigned kGenerationsPerCall = 1;  // one generation per evolve() call, checkpointed
constexpr std::size_t kEngineWords = 624;    // std::mt19937's state (pagmo's random engine)

// Fails every std::size_t the archive reads above `bound`. Boost's text archives read each
// collection count and string length as a std::size_t, before they reserve memory for it;
// a real count is at most the archive's length (each element takes at least one byte), so
// a damaged one fails the read instead of asking for gigabytes. pagmo's and Boost's other
// integers (IDs, seeds, counters, versions) have other types and are not bounded here.
class BoundedSizeNumGet final : public std::num_get<char> {
 public:
  explicit BoundedSizeNumGet(unsigned long bound) : bound_(bound) {}

 protected:
  iter_type do_get(iter_type in, iter_type end, std::ios_base& str, std::ios_base::iostate& err,
                   unsigned long& v) const override {
    in = std::num_get<char>::do_get(in, end, str, err, v);
    if (v > bound_) {
      err |= std::ios_base::failbit;
      v = 0;
    }
    return in;
  }

 private:
  unsigned long bound_;
};

[[noreturn]] void Unreadable(const std::string& what) { throw std::runtime_error("unreadable checkpoint: " + what); }

// What a Boost archive exception means for a checkpoint, in words (never the library's text).
std::string ArchiveProblem(const boost::archive::archive_exception& e) {
  switch (e.code) {
    case boost::archive::archive_exception::invalid_signature:
      return "its body is not a Boost text archive";
    case boost::archive::archive_exception::unsupported_version:
    case boost::archive::archive_exception::unsupported_class_version:
      return "its archive was written by another version of Boost or pagmo";
    case boost::archive::archive_exception::unregistered_class:
      return "its archive names a type firetrack does not know";
    case boost::archive::archive_exception::input_stream_error:
      return "its archive ends early or holds a value that does not fit (a count or length longer than the file)";
    default:
      return "its archive is damaged";
  }
}

std::string AlgorithmArchive(const pagmo::nsga2& algorithm) {
  std::ostringstream out;
  {
    boost::archive::text_oarchive ar(out);
    ar << algorithm;
  }
  return out.str();
}

// pagmo's text of a random engine's state (pagmo/s11n.hpp: the engine streamed, "C" locale).
std::string EngineText(const std::mt19937& engine) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << engine;
  return out.str();
}

// True for libstdc++'s text of a std::mt19937: 624 words below 2^32 and the index (<= 624),
// separated by single spaces.
bool IsEngineText(std::string_view text) {
  std::size_t pos = 0;
  for (std::size_t i = 0; i <= kEngineWords; ++i) {
    if (i > 0 && (pos >= text.size() || text[pos++] != ' ')) return false;
    unsigned long long v = 0;
    const auto [end, error] = std::from_chars(text.data() + pos, text.data() + text.size(), v);
    if (error != std::errc{} || v > (i < kEngineWords ? 0xffffffffULL : kEngineWords)) return false;
    pos = static_cast<std::size_t>(end - text.data());
  }
  return pos == text.size();
}

// The algorithm must be the one Nsga2Driver's constructor makes from `s`, up to the state of
// its random engine: compared as archives, the engine's text cut out of both.
void CheckAlgorithm(const pagmo::nsga2& algorithm, const Nsga2Settings& s) {
  pagmo::nsga2 fresh(kGenerationsPerCall, s.crossover_probability, s.eta_c, s.mutation_probability, s.eta_m, s.seed);
  fresh.set_bfe(pagmo::bfe{pagmo::member_bfe{}});
  const std::string expected = AlgorithmArchive(fresh);
  const std::string engine = EngineText(std::mt19937(s.seed));
  const std::size_t at = expected.find(" " + std::to_string(engine.size()) + " " + engine + " ");
  if (at == std::string::npos) throw std::logic_error("Nsga2Driver: pagmo's nsga2 archive has an unknown layout");
  const std::string before = expected.substr(0, at + 1);
  const std::string after = expected.substr(at + 1 + std::to_string(engine.size()).size() + 1 + engine.size());
  const std::string loaded = AlgorithmArchive(algorithm);
  const std::string_view middle = std::string_view(loaded).substr(
      before.size(), loaded.size() >= before.size() + after.size() ? loaded.size() - before.size() - after.size() : 0);
  const std::size_t space = middle.find(' ');
  const bool same = loaded.size() > before.size() + after.size() && loaded.compare(0, before.size(), before) == 0 &&
                    loaded.compare(loaded.size() - after.size(), after.size(), after) == 0 &&
                    space != std::string_view::npos &&
                    middle.substr(0, space) == std::to_string(middle.size() - space - 1) &&
                    IsEngineText(middle.substr(space + 1));
  if (!same) {
    Unreadable("its NSGA-II settings are not those of this run (one generation per call, crossover " +
               std::to_string(s.crossover_probability) + ", eta_c " + std::to_string(s.eta_c) + ", mutation " +
               std::to_string(s.mutation_probability) + ", eta_m " + std::to_string(s.eta_m) + ", seed " +
               std::to_string(s.seed) + "), or its random engine's state is damaged");
  }
}

bool AllFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// The problem pagmo cached in the archive must be the one pagmo derives from its own UDP.
void CheckProblem(const pagmo::problem& loaded) {
  const FitnessProblem* udp = loaded.extract<FitnessProblem>();
  if (udp == nullptr) Unreadable("not a firetrack problem");
  std::optional<pagmo::problem> derived;
  try {
    derived.emplace(*udp);
  } catch (const std::invalid_argument&) {
    Unreadable("the problem's bounds are invalid");
  }
  const pagmo::problem& d = *derived;
  const bool same = loaded.get_bounds() == d.get_bounds() && loaded.get_nobj() == d.get_nobj() &&
                    loaded.get_nec() == d.get_nec() && loaded.get_nic() == d.get_nic() &&
                    loaded.get_nix() == d.get_nix() && loaded.get_c_tol() == d.get_c_tol() &&
                    loaded.has_batch_fitness() == d.has_batch_fitness() && loaded.has_gradient() == d.has_gradient() &&
                    loaded.has_gradient_sparsity() == d.has_gradient_sparsity() &&
                    loaded.has_hessians() == d.has_hessians() &&
                    loaded.has_hessians_sparsity() == d.has_hessians_sparsity() &&
                    loaded.has_set_seed() == d.has_set_seed() && loaded.get_name() == d.get_name() &&
                    loaded.get_thread_safety() == d.get_thread_safety();
  if (!same) Unreadable("the problem's dimensions or bounds do not match its definition");
}

}  // namespace

Nsga2Driver::Nsga2Driver(const FitnessProblem& problem, const Nsga2Settings& s, std::string fingerprint,
                         const std::vector<std::vector<double>>& initial)
    : algorithm_(kGenerationsPerCall, s.crossover_probability, s.eta_c, s.mutation_probability, s.eta_m,
                 s.seed),
      fingerprint_(std::move(fingerprint)) {
  if (s.population < 8 || s.population % 4 != 0) {
    throw std::invalid_argument("Nsga2Driver: population must be a multiple of 4 and >= 8, got " +
                                std::to_string(s.population));
  }
  if (initial.size() >= s.population) {
    throw std::invalid_argument("Nsga2Driver: at most population - 1 initial individuals");
  }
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
  std::string problem;  // what is wrong, empty if nothing
  try {
    std::istringstream in(text);
    in.imbue(std::locale(std::locale::classic(), new BoundedSizeNumGet(text.size())));
    boost::archive::text_iarchive ar(in);
    ar >> d.algorithm_ >> d.population_ >> d.generation_ >> d.fingerprint_ >> d.records_;
    in >> std::ws;
    if (!in.eof()) problem = "bytes after the end of its archive";
  } catch (const boost::archive::archive_exception& e) {
    problem = ArchiveProblem(e);
  } catch (const std::exception&) {
    // std::length_error, std::bad_alloc and the like: their text means nothing to a user.
    problem = "its archive is damaged (a count, length or value that does not fit)";
  }
  // pagmo asserts (also in Debian's release build) that a population it destroys has as many
  // IDs as decision and fitness vectors, and that a problem it uses holds one: a damaged
  // archive can break both, so such a population is replaced before anything touches it.
  if (!d.population_.get_problem().is_valid() || d.population_.get_ID().size() != d.population_.get_x().size() ||
      d.population_.get_ID().size() != d.population_.get_f().size()) {
    d.population_ = pagmo::population{};
    if (problem.empty()) problem = "the population's IDs, decision and fitness vectors differ in number";
  }
  if (!problem.empty()) Unreadable(problem);
  if (d.population_.get_problem().extract<FitnessProblem>() == nullptr) Unreadable("not a firetrack problem");
  d.Attach(std::move(fitness));
  d.algorithm_.set_bfe(pagmo::bfe{pagmo::member_bfe{}});
  return d;
}

void Nsga2Driver::Validate(const Nsga2Settings& s) const {
  CheckAlgorithm(algorithm_, s);
  const pagmo::problem& problem = population_.get_problem();
  CheckProblem(problem);
  const std::size_t n = population_.size();
  if (n != s.population) {
    Unreadable("a population of " + std::to_string(n) + ", but this run's is " + std::to_string(s.population));
  }
  if (population_.get_f().size() != n || population_.get_ID().size() != n) {
    Unreadable("the population's decision and fitness vectors differ in number");
  }
  const auto [lower, upper] = problem.get_bounds();
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<double>& x = population_.get_x()[i];
    if (x.size() != lower.size() || !AllFinite(x)) {
      Unreadable("individual " + std::to_string(i) + " does not have " + std::to_string(lower.size()) +
                 " finite genes");
    }
    for (std::size_t g = 0; g < x.size(); ++g) {
      if (x[g] < lower[g] || x[g] > upper[g]) {
        Unreadable("gene " + std::to_string(g + 1) + " of individual " + std::to_string(i) + " is outside [" +
                   std::to_string(lower[g]) + ", " + std::to_string(upper[g]) + "]");
      }
    }
    const std::vector<double>& f = population_.get_f()[i];
    if (f.size() != problem.get_nf() || !AllFinite(f)) {
      Unreadable("individual " + std::to_string(i) + " does not have " + std::to_string(problem.get_nf()) +
                 " finite objectives");
    }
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
  std::ostringstream out;
  {
    boost::archive::text_oarchive ar(out);
    ar << algorithm_ << population_ << generation_ << fingerprint_ << records_;
  }
  return out.str();
}

}  // namespace firetrack::optimizer
