// The evolution session (optimizer/evolution_session): generation 0 and every later one
// recorded and checkpointed, a resume that ends with the bits of an uninterrupted run, and
// the checks that refuse another run's checkpoint.

#include "optimizer/evolution_session.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"

namespace firetrack::optimizer {
namespace {

// ZDT1 on the 20 genes scaled to [0, 1], as (-FC, -RE) are minimised: "FC" = 1 - f1,
// "RE" = 1 - f2, so the front trades one against the other.
std::vector<std::vector<double>> Zdt1OnGenes(const std::vector<std::vector<double>>& xs) {
  std::vector<std::vector<double>> out;
  for (const std::vector<double>& x : xs) {
    std::vector<double> u(x.size());
    for (int g = 0; g < core::kGeneCount; ++g) {
      u[g] = (x[g] - core::Gains::LowerBound(g)) / (core::Gains::UpperBound(g) - core::Gains::LowerBound(g));
    }
    double sum = 0.0;
    for (std::size_t i = 1; i < u.size(); ++i) sum += u[i];
    const double g = 1.0 + 9.0 * sum / static_cast<double>(u.size() - 1);
    const double f1 = u[0], f2 = g * (1.0 - std::sqrt(u[0] / g));
    out.push_back({-(1.0 - f1), -(1.0 - f2 / 10.0)});
  }
  return out;
}

class MemoryStore final : public CheckpointStore {
 public:
  std::optional<std::string> Load() const override { return text; }
  void Save(const std::string& t) override {
    text = t;
    ++saves;
  }
  std::string label() const override { return "memory"; }
  std::optional<std::string> text;
  int saves = 0;
};

EvolutionSettings Settings(int generations) {
  EvolutionSettings s;
  s.nsga2.population = 12;
  s.nsga2.seed = 5;
  s.generations = generations;
  s.problem = "experiment=zdt1";
  return s;
}

TEST(EvolutionSessionTest, EveryGenerationIsRecordedAndCheckpointed) {
  MemoryStore store;
  EvolutionSession s = EvolutionSession::Start(Settings(4), Zdt1OnGenes, store);
  EXPECT_EQ(s.generation(), 0);
  EXPECT_EQ(store.saves, 1);
  int calls = 0;
  s.Run([&](const EvolutionSession&) { ++calls; });
  EXPECT_EQ(calls, 5);  // once at the start, once per generation
  EXPECT_EQ(store.saves, 5);
  ASSERT_EQ(s.generations().size(), 5u);
  for (int g = 0; g <= 4; ++g) {
    EXPECT_EQ(s.generations()[g].generation, g);
    EXPECT_EQ(s.generations()[g].evaluations, 12u * (g + 1));  // pagmo's bfe counts each once
  }
  // The front is non-dominated and the balanced member is on it.
  const std::vector<Individual> front = s.Front();
  ASSERT_FALSE(front.empty());
  for (const Individual& a : front) {
    for (const Individual& b : front) {
      EXPECT_FALSE(b.coverage > a.coverage && b.energy_remaining > a.energy_remaining);
    }
  }
  EXPECT_GE(s.BalancedIndex(), 0);
  EXPECT_LT(s.BalancedIndex(), static_cast<int>(front.size()));
}

TEST(EvolutionSessionTest, AResumedRunEndsWithTheBitsOfAnUninterruptedOne) {
  MemoryStore straight_store, killed_store;
  EvolutionSession straight = EvolutionSession::Start(Settings(6), Zdt1OnGenes, straight_store);
  straight.Run();
  EvolutionSession first = EvolutionSession::Start(Settings(2), Zdt1OnGenes, killed_store);
  first.Run();
  // A new process: the checkpoint is all that is left, and the target is raised.
  EvolutionSession resumed = EvolutionSession::Resume(Settings(6), Zdt1OnGenes, killed_store);
  EXPECT_EQ(resumed.generation(), 2);
  EXPECT_EQ(resumed.generations().size(), 3u);
  resumed.Run();
  const std::vector<Individual> a = straight.Population(), b = resumed.Population();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].gains.ToGenes(), b[i].gains.ToGenes());
    EXPECT_EQ(a[i].coverage, b[i].coverage);
    EXPECT_EQ(a[i].energy_remaining, b[i].energy_remaining);
  }
  EXPECT_EQ(resumed.evaluations(), straight.evaluations());
  EXPECT_EQ(resumed.generations().back().hypervolume, straight.generations().back().hypervolume);
}

TEST(EvolutionSessionTest, AnotherRunsCheckpointOrNoneIsABadInput) {
  MemoryStore empty;
  EXPECT_THROW(EvolutionSession::Resume(Settings(3), Zdt1OnGenes, empty), core::InputError);
  MemoryStore store;
  EvolutionSession::Start(Settings(1), Zdt1OnGenes, store).Run();
  EvolutionSettings other = Settings(3);
  other.nsga2.seed = 6;
  try {
    EvolutionSession::Resume(other, Zdt1OnGenes, store);
    FAIL() << "no InputError";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.key(), "--resume");
    EXPECT_NE(std::string(e.what()).find("another run"), std::string::npos) << e.what();
  }
  store.text = "22 serialization::archive garbage";
  EXPECT_THROW(EvolutionSession::Resume(Settings(3), Zdt1OnGenes, store), core::InputError);
}

TEST(EvolutionSessionTest, TheFingerprintNamesTheProblemTheSettingsAndTheWarmStart) {
  EvolutionSettings s = Settings(3);
  s.initial_names = {"hand-tuned"};
  const std::string f = Fingerprint(s);
  EXPECT_EQ(f.rfind("experiment=zdt1;population=12;", 0), 0u) << f;
  EXPECT_NE(f.find(";seed=5;initial=hand-tuned,"), std::string::npos) << f;
  s.nsga2.eta_m = 20.0;
  EXPECT_NE(Fingerprint(s), f);
}

}  // namespace
}  // namespace firetrack::optimizer
