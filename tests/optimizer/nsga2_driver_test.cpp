#include "optimizer/nsga2_driver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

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

// Found by fuzz_checkpoint: an archive that breaks inside the problem's own members (here a
// bound spelled "1.0_+00", so the objective count after it cannot be read) used to leak the
// half-loaded problem (Boost 1.74 frees no object it loads through a pointer when loading
// its members throws); LeakSanitizer (scripts/test.sh --sanitize) reported it.
TEST(Nsga2DriverTest, AnArchiveBrokenInsideTheProblemIsRefusedWithoutALeak) {
  const std::string text = Nsga2Driver(Zdt1Problem(), Settings(), "zdt1").Serialize();
  const std::string whole = "1.00000000000000000e+00 2 ";  // the last upper bound, then the objective count
  const std::size_t at = text.find(whole);
  ASSERT_NE(at, std::string::npos);
  std::string broken = text;
  broken[at + 19] = '_';
  try {
    Nsga2Driver::Deserialize(broken);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("unreadable checkpoint"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(Nsga2Driver::Deserialize(text).Validate(Settings()));
}

// Found by fuzz_checkpoint: an archive whose population has fewer IDs than decision vectors
// (here its first ID cut out and the count lowered) made pagmo's ~population assertion
// abort the process (Debian's libpagmo keeps its asserts) when the refused driver was
// destroyed.
TEST(Nsga2DriverTest, APopulationOfMismatchedVectorsIsRefusedWithoutAbort) {
  const Nsga2Driver d(Zdt1Problem(), Settings(), "zdt1");
  const std::string text = d.Serialize();
  const std::string ids = " 20 0 " + std::to_string(d.population().get_ID()[0]) + " ";
  const std::size_t at = text.find(ids);
  ASSERT_NE(at, std::string::npos);
  std::string broken = text;
  broken.replace(at, ids.size(), " 19 0 ");
  try {
    Nsga2Driver::Deserialize(broken);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("IDs, decision and fitness vectors differ in number"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace firetrack::optimizer
