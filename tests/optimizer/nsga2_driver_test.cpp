#include "optimizer/nsga2_driver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <utility>

#include <boost/archive/text_oarchive.hpp>
#include <pagmo/s11n.hpp>

#include "exec/thread_executor.hpp"

#include <pagmo/utils/hypervolume.hpp>

#include "optimizer/pareto.hpp"

namespace firetrack::optimizer {
namespace {

// ZDT1 (30 variables in [0, 1]): f1 = x1, f2 = g (1 - sqrt(f1 / g)), g = 1 + 9 mean(x2..x30).
// Its true front f2 = 1 - sqrt(f1) has hypervolume 120 + 2/3 against (11, 11).
std::vector<double> Zdt1(const std::vector<double>& x) {
  double sum = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) sum += x[i];
  const double g = 1.0 + 9.0 * sum / static_cast<double>(x.size() - 1);
  return {x[0], g * (1.0 - std::sqrt(x[0] / g))};
}

// ZDT1 of every decision vector of a batch, each a job of `executor` (the batch seam).
std::shared_ptr<const BatchFitness> Zdt1Batch(exec::Executor& executor) {
  return std::make_shared<const BatchFitness>([&executor](const std::vector<std::vector<double>>& xs) {
    const std::vector<exec::JobResult> done =
        executor.Map(xs, [](std::span<const double> x) { return Zdt1({x.begin(), x.end()}); });
    std::vector<std::vector<double>> f;
    for (const exec::JobResult& r : done) f.push_back(r.values);
    return f;
  });
}

exec::ThreadExecutor& Threads(unsigned n) {
  static exec::ThreadExecutor one(1), two(2);
  return n == 1 ? one : two;
}

FitnessProblem Zdt1Problem(unsigned threads = 1) {
  return FitnessProblem(std::vector<double>(30, 0.0), std::vector<double>(30, 1.0), 2, "ZDT1",
                        Zdt1Batch(Threads(threads)));
}

Nsga2Settings Settings() {
  Nsga2Settings s;
  s.population = 20;
  s.seed = 42;
  return s;
}

double HypervolumeAgainst11(const pagmo::population& pop) {
  std::vector<pagmo::vector_double> points;
  for (const auto& f : pop.get_f()) points.push_back(f);
  return pagmo::hypervolume(points, true).compute({11.0, 11.0});
}

TEST(Nsga2DriverTest, ReachesTheZdt1HypervolumeInTwentyGenerations) {
  Nsga2Driver d(Zdt1Problem(), Settings(), "zdt1");
  EXPECT_EQ(d.evaluations(), 20u);
  for (int g = 0; g < 20; ++g) d.Evolve();
  EXPECT_EQ(d.generation(), 20);
  EXPECT_EQ(d.evaluations(), 20u + 20u * 20u);
  EXPECT_GT(HypervolumeAgainst11(d.population()), 100.0);
  EXPECT_LT(HypervolumeAgainst11(d.population()), 120.0 + 2.0 / 3.0);
}

TEST(Nsga2DriverTest, OneAndTwoThreadsGiveTheSameFront) {
  Nsga2Driver a(Zdt1Problem(1), Settings(), "zdt1");
  Nsga2Driver b(Zdt1Problem(2), Settings(), "zdt1");
  for (int g = 0; g < 10; ++g) {
    a.Evolve();
    b.Evolve();
  }
  EXPECT_EQ(a.population().get_x(), b.population().get_x());
  EXPECT_EQ(a.population().get_f(), b.population().get_f());
}

TEST(Nsga2DriverTest, AResumedRunFollowsTheUninterruptedOneBitForBit) {
  Nsga2Driver straight(Zdt1Problem(2), Settings(), "zdt1");
  for (int g = 0; g < 12; ++g) straight.Evolve();

  Nsga2Driver first(Zdt1Problem(2), Settings(), "zdt1");
  for (int g = 0; g < 5; ++g) first.Evolve();
  first.records().push_back({5.0, 1.5});
  const std::string checkpoint = first.Serialize();
  // The killed process is gone; a new one loads the checkpoint, with another thread count.
  Nsga2Driver resumed = Nsga2Driver::Deserialize(checkpoint, Zdt1Batch(Threads(1)));
  EXPECT_EQ(resumed.generation(), 5);
  EXPECT_EQ(resumed.fingerprint(), "zdt1");
  EXPECT_EQ(resumed.records(), (std::vector<std::vector<double>>{{5.0, 1.5}}));
  for (int g = 5; g < 12; ++g) resumed.Evolve();
  EXPECT_EQ(resumed.population().get_x(), straight.population().get_x());
  EXPECT_EQ(resumed.population().get_f(), straight.population().get_f());
  EXPECT_EQ(resumed.evaluations(), straight.evaluations());
}

TEST(Nsga2DriverTest, RejectsAPopulationPagmoCannotUse) {
  Nsga2Settings s = Settings();
  s.population = 10;
  EXPECT_THROW(Nsga2Driver(Zdt1Problem(), s, "zdt1"), std::invalid_argument);
  s.population = 4;
  EXPECT_THROW(Nsga2Driver(Zdt1Problem(), s, "zdt1"), std::invalid_argument);
}

TEST(Nsga2DriverTest, GarbageCheckpointIsRejected) {
  EXPECT_THROW(Nsga2Driver::Deserialize("not an archive", Zdt1Batch(Threads(1))), std::runtime_error);
}

TEST(Nsga2DriverTest, ValidateAcceptsItsOwnStateAndRefusesOtherSettings) {
  Nsga2Driver first(Zdt1Problem(), Settings(), "zdt1");
  for (int g = 0; g < 3; ++g) first.Evolve();
  const Nsga2Driver loaded = Nsga2Driver::Deserialize(first.Serialize());
  EXPECT_NO_THROW(loaded.Validate(Settings()));
  const auto refused = [&](Nsga2Settings s) {
    try {
      loaded.Validate(s);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Nsga2Settings s = Settings();
  s.population = 24;
  EXPECT_NE(refused(s).find("a population of 20, but this run's is 24"), std::string::npos) << refused(s);
  for (auto change : {+[](Nsga2Settings& o) { o.seed = 43; }, +[](Nsga2Settings& o) { o.eta_m = 20.0; },
                      +[](Nsga2Settings& o) { o.crossover_probability = 0.9; }}) {
    s = Settings();
    change(s);
    EXPECT_NE(refused(s).find("NSGA-II settings are not those of this run"), std::string::npos) << refused(s);
  }
}

// pagmo's own archive of each object: every member, the random engines and IDs included.
template <typename T>
std::string PagmoArchive(const T& object) {
  std::ostringstream out;
  {
    boost::archive::text_oarchive ar(out);
    ar << object;
  }
  return out.str();
}

TEST(Nsga2DriverTest, ARoundTripRestoresEveryBitAndWritesTheSameText) {
  Nsga2Driver first(Zdt1Problem(), Settings(), "zdt1 \n%", {std::vector<double>(30, 0.25)});
  for (int g = 0; g < 3; ++g) first.Evolve();
  first.records() = {{0.5, -0.0}, {}, {1e-300, 4.9e-324, -1.7976931348623157e308}};
  const std::string text = first.Serialize();
  const Nsga2Driver loaded = Nsga2Driver::Deserialize(text);
  // pagmo's archives of the algorithm (settings, engine, seed, verbosity, log, evaluator)
  // and of the population (problem with its counters, IDs, vectors, engine, seed) are the
  // same bytes: nothing was lost or rounded.
  EXPECT_EQ(PagmoArchive(loaded.algorithm()), PagmoArchive(first.algorithm()));
  EXPECT_EQ(PagmoArchive(loaded.population()), PagmoArchive(first.population()));
  EXPECT_EQ(loaded.generation(), 3);
  EXPECT_EQ(loaded.fingerprint(), "zdt1 \n%");
  EXPECT_EQ(loaded.evaluations(), 20u * 4u);
  ASSERT_EQ(loaded.records().size(), 3u);
  EXPECT_TRUE(std::signbit(loaded.records()[0][1]));
  EXPECT_EQ(loaded.records()[2], first.records()[2]);
  // One spelling for each value: the loaded state is written as the same text.
  EXPECT_EQ(loaded.Serialize(), text);
  EXPECT_NE(text.find("fingerprint zdt1%20%0A%25\n"), std::string::npos) << text.substr(0, 80);
}

TEST(Nsga2DriverTest, TheAlgorithmsEngineSurvivesTheRoundTrip) {
  Nsga2Driver a(Zdt1Problem(), Settings(), "zdt1");
  for (int g = 0; g < 2; ++g) a.Evolve();
  Nsga2Driver b = Nsga2Driver::Deserialize(a.Serialize(), Zdt1Batch(Threads(1)));
  // The same random draws from here on: the next generations are the same bits.
  for (int g = 0; g < 3; ++g) {
    a.Evolve();
    b.Evolve();
    EXPECT_EQ(a.Serialize(), b.Serialize()) << "generation " << a.generation();
  }
}

// A body refused by Deserialize: its message and line.
std::pair<std::string, int> Refused(const std::string& body) {
  try {
    Nsga2Driver::Deserialize(body);
  } catch (const CheckpointError& e) {
    return {e.what(), e.line()};
  }
  return {"", 0};
}

// Was a Boost archive broken inside the problem's own members (found by fuzz_checkpoint, a
// leak); now a bound is a token of the "lower" line, checked before any object exists.
TEST(Nsga2DriverTest, ABrokenBoundIsRefusedOnItsLine) {
  const std::string text = Nsga2Driver(Zdt1Problem(), Settings(), "zdt1").Serialize();
  const std::size_t lower = text.find("\nlower ");
  ASSERT_NE(lower, std::string::npos);
  std::string broken = text;
  broken[lower + 7] = '_';  // the first bound's first digit
  const auto [message, line] = Refused(broken);
  EXPECT_NE(message.find("unreadable checkpoint: lower: lower bounds 1 '_"), std::string::npos) << message;
  EXPECT_EQ(line, 6);  // fingerprint, generation, nsga2, nsga2_engine, problem, lower
  std::string inverted = text;
  const std::size_t upper = text.find("\nupper ");
  inverted.replace(upper + 7, 16, "0000000000000000");  // upper bound 1: 0, as the lower one
  EXPECT_NE(Refused(inverted).first.find("upper bound 1 is not above lower bound 1"), std::string::npos)
      << Refused(inverted).first;
}

// Was a population with fewer IDs than decision vectors (found by fuzz_checkpoint, an abort
// in pagmo's ~population); now a population's size is checked against its lines.
TEST(Nsga2DriverTest, APopulationOfAnotherSizeThanItsLinesIsRefused) {
  const std::string text = Nsga2Driver(Zdt1Problem(), Settings(), "zdt1").Serialize();
  std::string fewer = text;
  const std::size_t last = fewer.find("\nindividual 19 ");
  fewer.erase(last, fewer.find('\n', last + 1) - last);
  EXPECT_NE(Refused(fewer).first.find("expected an 'individual' line, found 'records'"), std::string::npos)
      << Refused(fewer).first;
  std::string bigger = text;
  bigger.replace(bigger.find("population size=20 "), 19, "population size=24 ");
  EXPECT_NE(Refused(bigger).first.find("expected an 'individual' line, found 'records'"), std::string::npos);
  std::string odd = text;
  odd.replace(odd.find("population size=20 "), 19, "population size=18 ");
  EXPECT_NE(Refused(odd).first.find("a population of 18, not a multiple of 4"), std::string::npos);
  std::string swapped = text;
  swapped.replace(swapped.find("\nindividual 3 "), 14, "\nindividual 4 ");
  EXPECT_NE(Refused(swapped).first.find("its index is not 3"), std::string::npos);
}

TEST(Nsga2DriverTest, EveryLineIsCheckedToItsEnd) {
  const std::string text = Nsga2Driver(Zdt1Problem(), Settings(), "zdt1").Serialize();
  EXPECT_NE(Refused(text + "x\n").first.find("more text after its 'end' line"), std::string::npos);
  EXPECT_NE(Refused(text.substr(0, text.size() - 1)).first.find("does not end with a line break"), std::string::npos);
  std::string extra = text;
  extra.replace(extra.find("\ngeneration 0\n"), 14, "\ngeneration 0 0\n");
  EXPECT_NE(Refused(extra).first.find("generation: 1 more token than it should have, from '0'"), std::string::npos)
      << Refused(extra).first;
  std::string spaced = text;
  spaced.replace(spaced.find("\ngeneration 0\n"), 14, "\ngeneration  0\n");
  EXPECT_NE(Refused(spaced).first.find("an empty token"), std::string::npos);
  std::string zero = text;
  zero.replace(zero.find("\ngeneration 0\n"), 14, "\ngeneration 00\n");
  EXPECT_NE(Refused(zero).first.find("without leading zeros"), std::string::npos);
  std::string escape = text;
  escape.replace(0, 16, "fingerprint zdt%31");  // '1' needs no escape: one spelling only
  EXPECT_NE(Refused(escape).first.find("is not a text with each byte"), std::string::npos) << Refused(escape).first;
  EXPECT_EQ(Refused(text).first, "");
}

}  // namespace
}  // namespace firetrack::optimizer
