// The checkpoint body against damage that its checksum does not see (a body edited by hand
// and resealed): every byte of a real checkpoint's body changed, and deleted, one at a time,
// is either refused with an InputError that names the file and a line at or after the
// damage, or accepted as a state that is written back as the same text and resumes. Never
// a crash, never another exception.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/gains.hpp"
#include "optimizer/evolution_session.hpp"
#include "tests/optimizer/checkpoint_reseal.hpp"

namespace firetrack::optimizer {
namespace {

// Both objectives from the first two genes, scaled to [-1, 0]: cheap, so that thousands of
// resumes take little time.
std::vector<std::vector<double>> Cheap(const std::vector<std::vector<double>>& xs) {
  std::vector<std::vector<double>> f;
  for (const std::vector<double>& x : xs) {
    std::vector<double> objectives;
    for (int g = 0; g < 2; ++g) {
      const double lo = core::Gains::LowerBound(g), hi = core::Gains::UpperBound(g);
      objectives.push_back(-std::clamp((x[g] - lo) / (hi - lo), 0.0, 1.0));
    }
    f.push_back(objectives);
  }
  return f;
}

class MemoryStore final : public CheckpointStore {
 public:
  std::optional<std::string> Load() const override { return text; }
  void Save(const std::string& t) override { text = t; }
  std::string label() const override { return "cp.txt"; }
  std::optional<std::string> text;
};

EvolutionSettings Settings(int generations) {
  EvolutionSettings s;
  s.nsga2.population = 8;
  s.nsga2.seed = 3;
  s.generations = generations;
  s.problem = "experiment=sweep";
  return s;
}

// A byte of the same kind: the next digit or hex digit (9 -> a, f -> 0, so a hex number
// stays one), the next letter, a line break for a space and a space for a line break, '0'
// for anything else.
char Similar(char c) {
  if (c >= '0' && c <= '8') return static_cast<char>(c + 1);
  if (c == '9') return 'a';
  if (c >= 'a' && c <= 'e') return static_cast<char>(c + 1);
  if (c == 'f') return '0';
  if (c >= 'g' && c <= 'y') return static_cast<char>(c + 1);
  if (c == 'z') return 'a';
  if (c >= 'A' && c <= 'Y') return static_cast<char>(c + 1);
  if (c == 'Z') return 'A';
  if (c == ' ') return '\n';
  if (c == '\n') return ' ';
  return '0';
}

TEST(CheckpointBodyTest, EveryByteOfARealBodyChangedOrDeletedIsRefusedOnALineOrResumes) {
  MemoryStore store;
  EvolutionSession::Start(Settings(2), Cheap, store).Run();
  const std::string body = test::CheckpointBody(*store.text);
  ASSERT_EQ(test::Reseal(body), *store.text);
  ASSERT_NO_THROW(EvolutionSession::ParseCheckpoint(*store.text, Settings(3), "cp.txt"));
  // The two engine lines (624 words and an index each) are three quarters of the body, and
  // any words below 2^32 with an index <= 624 are a state the engine can be in: a change
  // there is read and checked like any other, but an accepted one is written back only at
  // every 8th byte and resumed only at every 32nd (each takes a millisecond).
  const std::size_t engines_from = body.find("\nnsga2_engine "), engines_to = body.find("\npopulation_engine ");
  const std::size_t engine2_to = body.find('\n', engines_to + 1);
  ASSERT_NE(engine2_to, std::string::npos);
  const auto in_engine = [&](std::size_t i) {
    const std::size_t engine1_to = body.find('\n', engines_from + 1);
    return (i > engines_from && i < engine1_to) || (i > engines_to && i < engine2_to);
  };
  int refused = 0, accepted = 0, resumed = 0;
  std::vector<std::string> failures;  // the first few, not one per byte
  const auto fail = [&failures](const std::string& what) {
    if (failures.size() < 10) failures.push_back(what);
  };
  for (std::size_t i = 0; i < body.size(); ++i) {
    for (const bool erase : {false, true}) {
      std::string changed = body;
      if (erase) {
        changed.erase(i, 1);
      } else {
        changed[i] = Similar(body[i]);
      }
      const std::string file = test::Reseal(changed);
      const std::string where = (erase ? "byte " : "changed byte ") + std::to_string(i) + ": ";
      std::optional<CheckedCheckpoint> checked;
      try {
        checked = EvolutionSession::ParseCheckpoint(file, Settings(3), "cp.txt");
      } catch (const core::InputError& e) {
        ++refused;
        const std::string message = e.what();
        // The line of the damaged byte (of a deleted one: of the byte after it), or a later
        // one where the damage shows (a count, a summary), never the header nor past the end.
        const int damaged = test::LineOfOffset(file, file.size() - changed.size() + i);
        const int lines = static_cast<int>(std::count(file.begin(), file.end(), '\n')) + 1;
        if (e.file() != "cp.txt" || e.key() != "--resume" || e.line() < damaged || e.line() > lines) {
          fail(where + "line " + std::to_string(e.line()) + " (damage on " + std::to_string(damaged) + "): " + message);
        }
        if (message.find('\n') != std::string::npos || message.find("std::") != std::string::npos ||
            message.find("basic_string") != std::string::npos || message.find("archive") != std::string::npos) {
          fail(where + "not one line of firetrack's own: " + message);
        }
        continue;
      }
      // Accepted: a state firetrack could have written (one spelling per value), resumable.
      ++accepted;
      if (in_engine(i) && i % 8 != 0) continue;
      if (test::Reseal(checked->driver->Serialize()) != file) fail(where + "accepted, but written back otherwise");
      if (in_engine(i) && i % 32 != 0) continue;
      ++resumed;
      MemoryStore resumed_store;
      EvolutionSession session = EvolutionSession::Resume(Settings(3), Cheap, resumed_store, std::move(*checked));
      session.Evolve();
      if (session.generation() != 3 || !session.done()) fail(where + "resumed to generation " + std::to_string(session.generation()));
    }
  }
  EXPECT_TRUE(failures.empty()) << failures.size() << " or more, first: " << failures.front();
  // Both outcomes occur: damage to the structure is refused; a changed engine word, ID, gene
  // or wall time that stays in its range is a state firetrack could have reached.
  EXPECT_GT(refused, 5000);
  EXPECT_GT(accepted, 5000);
  EXPECT_GT(resumed, 1000);
}

}  // namespace
}  // namespace firetrack::optimizer
