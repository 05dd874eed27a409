// The evolution session (optimizer/evolution_session): generation 0 and every later one
// recorded and checkpointed, a resume that ends with the bits of an uninterrupted run, and
// the checks that refuse another run's checkpoint.

#include "optimizer/evolution_session.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "tests/optimizer/checkpoint_reseal.hpp"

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
  store.text = "firetrack-checkpoint garbage";
  EXPECT_THROW(EvolutionSession::Resume(Settings(3), Zdt1OnGenes, store), core::InputError);
}

TEST(EvolutionSessionTest, TheFingerprintNamesTheProblemTheSettingsAndTheWarmStart) {
  EvolutionSettings s = Settings(3);
  s.initial_names = {"hand-tuned"};
  const std::string f = Fingerprint(s);
  EXPECT_EQ(f.rfind("experiment=zdt1 population 12 cr ", 0), 0u) << f;
  EXPECT_NE(f.find(" seed 5 initial hand-tuned"), std::string::npos) << f;
  s.nsga2.eta_m = 20.0;
  EXPECT_NE(Fingerprint(s), f);
}

TEST(EvolutionSessionTest, TheTestsOwnDigestIsFnv1a64) {
  EXPECT_EQ(test::IndependentFnv1a64("a"), 0xaf63dc4c8601ec8cULL);  // published test vector
  EXPECT_EQ(test::IndependentFnv1a64("foobar"), 0x85944171f73967e8ULL);
}

// A stored two-generation run, the fitness counting its calls, and the refusal of a resume.
class CheckpointRefusalTest : public ::testing::Test {
 protected:
  void SetUp() override {
    EvolutionSession s = EvolutionSession::Start(Settings(2), Zdt1OnGenes, store_);
    s.Run();
    population_ = s.Population();
    body_ = test::CheckpointBody(*store_.text);
    ASSERT_EQ(test::Reseal(body_), *store_.text);  // the test's header is firetrack's
  }
  // The message with which resuming from `text` is refused; fails the test if it is not, or
  // if anything was evaluated.
  std::string Refusal(const std::string& text) {
    MemoryStore store;
    store.text = text;
    int calls = 0;
    const BatchFitness counting = [&calls](const std::vector<std::vector<double>>& xs) {
      ++calls;
      return Zdt1OnGenes(xs);
    };
    std::string message;
    try {
      EvolutionSession::Resume(Settings(4), counting, store).Run();
      ADD_FAILURE() << "resumed";
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.file(), "memory");
      EXPECT_EQ(e.key(), "--resume");
      message = e.what();
    }
    EXPECT_EQ(calls, 0);
    EXPECT_EQ(store.saves, 0);
    for (const char* raw : {"vector::", "bad_alloc", "basic_string", "input stream error", "std::"}) {
      EXPECT_EQ(message.find(raw), std::string::npos) << message;
    }
    return message;
  }

  MemoryStore store_;
  std::vector<Individual> population_;
  std::string body_;
};

TEST_F(CheckpointRefusalTest, ADigitChangedInRangeIsRefusedByTheChecksum) {
  const double gene = population_[3].gains.c[4];
  const std::string spelled = test::CheckpointDouble(gene);
  // The tenth hex digit (mantissa bits 24..27) changed: still well inside [-5e5, 5e5].
  std::string changed = spelled;
  changed[9] = changed[9] == '5' ? '6' : '5';
  const std::string tampered = test::ReplaceOnce(*store_.text, spelled, changed);
  EXPECT_NE(Refusal(tampered).find("checksum does not match"), std::string::npos) << Refusal(tampered);
  EXPECT_NE(Refusal(store_.text->substr(0, store_.text->size() / 2)).find("truncated"), std::string::npos);
  EXPECT_NE(Refusal(body_).find("not a firetrack checkpoint"), std::string::npos) << Refusal(body_);
}

TEST_F(CheckpointRefusalTest, AResealedGeneOutsideTheGainsBoundsIsRefusedOnItsLine) {
  const std::string spelled = test::CheckpointDouble(population_[2].gains.c[0]);
  const std::string file = test::Reseal(test::ReplaceOnce(body_, spelled, test::CheckpointDouble(6e5)));
  const std::string message = Refusal(file);
  EXPECT_NE(message.find("gene 1 of individual 2 is outside"), std::string::npos) << message;
  const int line = test::LineStartingWith(file, "individual 2 ");
  ASSERT_GT(line, 0);
  EXPECT_EQ(message.rfind("memory:" + std::to_string(line) + ": key '--resume': ", 0), 0u) << message;
  const std::string nan = Refusal(test::Reseal(test::ReplaceOnce(body_, spelled, "7ff8000000000000")));
  EXPECT_NE(nan.find("is not finite"), std::string::npos) << nan;
  const std::string decimal = Refusal(test::Reseal(test::ReplaceOnce(body_, spelled, "1.5")));
  EXPECT_NE(decimal.find("'1.5' is not a number as 16 lower-case hex digits"), std::string::npos) << decimal;
}

TEST_F(CheckpointRefusalTest, AResealedObjectiveOutOfRangeIsRefused) {
  // Individual 1's -FC, the first number after the " f " of its line.
  const std::size_t line_at = body_.find("\nindividual 1 ");
  ASSERT_NE(line_at, std::string::npos);
  const std::size_t f_at = body_.find(" f ", line_at);
  const std::string spelled = test::CheckpointDouble(-population_[1].coverage);
  ASSERT_EQ(body_.substr(f_at + 3, 16), spelled);
  const std::string message =
      Refusal(test::Reseal(test::ReplaceOnce(body_, " f " + spelled, " f " + test::CheckpointDouble(-1.5), line_at)));
  EXPECT_NE(message.find("outside [-1, 0]"), std::string::npos) << message;
}

TEST_F(CheckpointRefusalTest, AResealedGenerationCountOtherThanTheRecordsIsRefused) {
  const std::string message = Refusal(test::Reseal(test::ReplaceOnce(body_, "\ngeneration 2\n", "\ngeneration 5\n")));
  EXPECT_NE(message.find("3 generation records for generation 5"), std::string::npos) << message;
}

TEST_F(CheckpointRefusalTest, AResealedAlgorithmOfOtherSettingsIsRefused) {
  // The crossover probability 0.95 in the nsga2 line, made 0.9: a valid probability.
  const std::string message = Refusal(test::Reseal(
      test::ReplaceOnce(body_, "cr=" + test::CheckpointDouble(0.95), "cr=" + test::CheckpointDouble(0.9))));
  EXPECT_NE(message.find("NSGA-II settings are not those of this run"), std::string::npos) << message;
  EXPECT_EQ(message.rfind("memory:4: key '--resume': ", 0), 0u) << message;  // header, fingerprint, generation
  const std::string out_of_range = Refusal(test::Reseal(
      test::ReplaceOnce(body_, "cr=" + test::CheckpointDouble(0.95), "cr=" + test::CheckpointDouble(1.0))));
  EXPECT_NE(out_of_range.find("cr 1.000000 is outside [0.000000, 1.000000)"), std::string::npos) << out_of_range;
}

TEST_F(CheckpointRefusalTest, AResealedCountLargerThanTheFileIsRefusedWithoutAllocatingIt) {
  const std::string huge = "4611686018427387904";
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"\nrecords 3\n", "\nrecords " + huge + "\n"},
                                 {"population size=12 ", "population size=" + huge + " "},
                                 {" genes=20 ", " genes=" + huge + " "}}) {
    const std::string message = Refusal(test::Reseal(test::ReplaceOnce(body_, from, to)));
    EXPECT_NE(message.find("'" + huge + "' is not an integer in [0, "), std::string::npos) << message;
  }
  // A count within the file's length but beyond its lines: refused at the first missing one.
  const std::string message = Refusal(test::Reseal(test::ReplaceOnce(body_, "\nrecords 3\n", "\nrecords 900\n")));
  EXPECT_NE(message.find("expected a 'record' line, found 'end'"), std::string::npos) << message;
}

TEST_F(CheckpointRefusalTest, AResealedEngineOutsideItsRangeIsRefused) {
  const std::size_t at = body_.find("\nnsga2_engine ");
  ASSERT_NE(at, std::string::npos);
  const std::size_t first_word = at + 14;
  const std::size_t end_word = body_.find(' ', first_word);
  std::string big = body_;
  big.replace(first_word, end_word - first_word, "4294967296");  // 2^32
  EXPECT_NE(Refusal(test::Reseal(big)).find("word 1 of 624 '4294967296' is not an integer in [0, 4294967295]"),
            std::string::npos)
      << Refusal(test::Reseal(big));
  const std::size_t line_end = body_.find('\n', first_word);
  const std::size_t index_at = body_.rfind(' ', line_end) + 1;
  std::string index = body_;
  index.replace(index_at, line_end - index_at, "625");
  EXPECT_NE(Refusal(test::Reseal(index)).find("index (the 625th number) '625' is not an integer in [0, 624]"),
            std::string::npos)
      << Refusal(test::Reseal(index));
  std::string short_engine = body_;
  short_engine.erase(index_at - 1, line_end - index_at + 1);  // 624 numbers: the index is missing
  EXPECT_NE(Refusal(test::Reseal(short_engine)).find("the line ends before its index"), std::string::npos)
      << Refusal(test::Reseal(short_engine));
}

TEST_F(CheckpointRefusalTest, AnotherRunsFingerprintIsRefusedOnItsLine) {
  const std::string message = Refusal(test::Reseal(test::ReplaceOnce(body_, "%20seed%205", "%20seed%206")));
  EXPECT_EQ(message.rfind("memory:2: key '--resume': the checkpoint belongs to another run", 0), 0u) << message;
}

}  // namespace
}  // namespace firetrack::optimizer
