#include "env/vector_environment.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace firetrack::env {

VectorEnvironment::VectorEnvironment(const sim::Scenario& scenario, const fire::FireHistory& history,
                                     const sim::FlightModel& flight, int count, unsigned threads, EnvOptions options)
    : threads_(threads) {
  if (count < 1 || count > 4096) {
    throw std::invalid_argument("num_envs: expected 1 .. 4096, got " + std::to_string(count));
  }
  for (int k = 0; k < count; ++k) envs_.push_back(std::make_unique<Environment>(scenario, history, flight, options));
  replicate_.assign(static_cast<std::size_t>(count), 0);
}

void VectorEnvironment::Reset(int first_replicate, std::span<double> obs) {
  if (obs.size() != ObservationSize() * envs_.size()) throw std::invalid_argument("reset: observation array of the wrong size");
  if (first_replicate < 0) throw std::invalid_argument("reset: the seed must be >= 0");
  threads_.ForEach(envs_.size(), [&](std::size_t k) {
    replicate_[k] = first_replicate + static_cast<int>(k);
    envs_[k]->Reset(replicate_[k]);
    envs_[k]->Observe(obs.subspan(k * ObservationSize(), ObservationSize()));
  });
  NoteReplicates();
}

void VectorEnvironment::NoteReplicates() {
  for (int r : replicate_) next_unused_ = std::max(next_unused_, r + 1);
}

void VectorEnvironment::FieldCommands(const control::PotentialField& field, std::span<double> commands) {
  if (commands.size() != CommandSize() * envs_.size()) throw std::invalid_argument("field commands: array of the wrong size");
  threads_.ForEach(envs_.size(), [&](std::size_t k) {
    envs_[k]->FieldCommands(field, commands.subspan(k * CommandSize(), CommandSize()));
  });
}

void VectorEnvironment::Step(std::span<const double> commands, std::span<double> obs, std::span<double> rewards,
                             std::span<std::uint8_t> terminated, std::span<std::uint8_t> truncated) {
  const std::size_t k_count = envs_.size();
  if (commands.size() != CommandSize() * k_count || obs.size() != ObservationSize() * k_count ||
      rewards.size() != k_count || terminated.size() != k_count || truncated.size() != k_count) {
    throw std::invalid_argument("step: an array of the wrong size");
  }
  threads_.ForEach(k_count, [&](std::size_t k) {
    Environment& e = *envs_[k];
    if (!e.started()) throw std::logic_error("step: reset the environments first");
    if (e.done()) {
      replicate_[k] += static_cast<int>(k_count);
      e.Reset(replicate_[k]);
      rewards[k] = 0.0;
      terminated[k] = truncated[k] = 0;
    } else {
      StepOutcome o;
      try {
        o = e.Step(commands.subspan(k * CommandSize(), CommandSize()));
      } catch (const std::invalid_argument& error) {
        throw std::invalid_argument("environment " + std::to_string(k) + ": " + error.what());
      }
      rewards[k] = o.reward;
      terminated[k] = o.terminated ? 1 : 0;
      truncated[k] = o.truncated ? 1 : 0;
    }
    e.Observe(obs.subspan(k * ObservationSize(), ObservationSize()));
  });
  NoteReplicates();
}

}  // namespace firetrack::env
