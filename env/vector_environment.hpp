#pragma once
// K environments of one scenario stepped together on threads (docs/python.md, "Vectorised"),
// writing into arrays the caller owns: observations K x uav_count x row_size, rewards and
// episode ends K. An environment whose episode ended resets on the next Step (Gymnasium's
// next-step autoreset): that step ignores its commands and returns its first observation with
// reward 0. Episode e of environment k flies replicate first + k + K x e, so no two episodes
// share their draws; results do not depend on the thread count.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "env/environment.hpp"
#include "exec/thread_executor.hpp"

namespace firetrack::env {

class VectorEnvironment {
 public:
  /// `count` environments in [1, 4096] on `threads` threads (0: one per core); the scenario,
  /// history and flight must outlive it.
  VectorEnvironment(const sim::Scenario& scenario, const fire::FireHistory& history, const sim::FlightModel& flight,
                    int count, unsigned threads, EnvOptions options = {});

  int count() const { return static_cast<int>(envs_.size()); }
  Environment& at(int k) { return *envs_.at(static_cast<std::size_t>(k)); }
  const ObservationLayout& layout() const { return envs_.front()->layout(); }
  int uav_count() const { return envs_.front()->uav_count(); }

  /// One more than the largest replicate flown so far (0 before any): a reset there shares
  /// no draws with any episode before it.
  int next_unused_replicate() const { return next_unused_; }

  /// Every environment's first episode, replicates first + k; observations into `obs`.
  void Reset(int first_replicate, std::span<double> obs);
  /// Each environment's field commands for `field` (K x uav_count x 3).
  void FieldCommands(const control::PotentialField& field, std::span<double> commands);
  /// One step of each (commands K x uav_count x 3), or its reset if its episode had ended.
  void Step(std::span<const double> commands, std::span<double> obs, std::span<double> rewards,
            std::span<std::uint8_t> terminated, std::span<std::uint8_t> truncated);

 private:
  void NoteReplicates();
  std::size_t CommandSize() const { return static_cast<std::size_t>(uav_count()) * 3; }
  std::size_t ObservationSize() const { return static_cast<std::size_t>(uav_count()) * layout().row_size(); }

  std::vector<std::unique_ptr<Environment>> envs_;
  std::vector<int> replicate_;  // per environment: its current episode's replicate
  int next_unused_ = 0;
  exec::ThreadExecutor threads_;
};

}  // namespace firetrack::env
