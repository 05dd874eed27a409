// libFuzzer target: the checkpoint reader of `evolve --resume`, the whole load path: file text
// -> header and checksum (optimizer::UnsealCheckpoint) -> the line-oriented body, every
// field checked (Nsga2Driver::Deserialize) -> fingerprint and state checks
// (EvolutionSession::ParseCheckpoint). The first input byte chooses what the rest is: even,
// the file as it is; odd, a checkpoint body, which the target seals with a right header
// (length and checksum), so that the body's reader and the checks behind the checksum are
// fuzzed too. core::InputError is the expected outcome for a bad file. A checkpoint that is
// accepted must be one firetrack could have written: written back, it is the same bytes
// (each value has one spelling), and it resumes for one generation with a cheap stand-in
// fitness; either failing is a finding (a trap), as is a crash or any other exception.
//
// The seeds in corpus/checkpoint/ are checkpoints of kExperiment (docs/fuzzing.md says how
// they were made); the settings here are that experiment's, so their fingerprint matches.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/gains.hpp"
#include "config/config_reader.hpp"
#include "output/evolution_output.hpp"
#include "optimizer/checkpoint_format.hpp"
#include "optimizer/evolution_session.hpp"
#include "config/evolution_settings.hpp"

namespace {

using namespace firetrack;

constexpr char kExperiment[] =
    "name: fuzz\n"
    "uav_count: 2\n"
    "steps: 20\n"
    "train_scenarios: [train-1]\n"
    "test_scenarios: [test-1]\n"
    "ablation_uav_count: 1\n"
    "optimizer:\n"
    "  population: 8\n"
    "  generations: 2\n"
    "  seed: 3\n";

const optimizer::EvolutionSettings& Settings() {
  static const optimizer::EvolutionSettings settings =
      config::EvolutionSettingsOf(config::ParseExperiment(kExperiment, "fuzz-experiment.yaml"));
  return settings;
}

// A stand-in for the simulation: both objectives from the first two genes, in [-1, 0].
std::vector<std::vector<double>> CheapFitness(const std::vector<std::vector<double>>& xs) {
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

class MemoryStore final : public optimizer::CheckpointStore {
 public:
  std::optional<std::string> Load() const override { return text_; }
  void Save(const std::string& text) override { text_ = text; }
  std::string label() const override { return "checkpoint.txt"; }

 private:
  std::optional<std::string> text_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  const std::string text = (data[0] & 1) != 0 ? optimizer::SealCheckpoint(rest) : rest;
  MemoryStore store;
  std::optional<optimizer::CheckedCheckpoint> checked;
  try {
    checked = optimizer::EvolutionSession::ParseCheckpoint(text, Settings(), store.label());
  } catch (const core::InputError&) {
    return 0;  // refused, as a bad checkpoint should be
  }
  // Accepted: it must be a checkpoint this run could have written, and behave as one.
  if (optimizer::SealCheckpoint(checked->driver->Serialize()) != text) __builtin_trap();
  optimizer::EvolutionSession session =
      optimizer::EvolutionSession::Resume(Settings(), CheapFitness, store, std::move(*checked));
  session.Evolve();
  static_cast<void>(session.Front());
  static_cast<void>(session.BalancedIndex());
  return 0;
}
