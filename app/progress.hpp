#pragma once
// Progress lines on stderr (what, how far, ETA).

#include <chrono>
#include <filesystem>
#include <string>

#include "exec/executor.hpp"
#include "optimizer/evolution_session.hpp"

namespace firetrack::app {

using Clock = std::chrono::steady_clock;

/// Seconds since `start`.
double SecondsSince(Clock::time_point start);

/// A batch's progress: "LABEL: run DONE/TOTAL (WHAT) done, E s elapsed, ETA R s", where
/// `describe(index)` says WHAT; every `every`-th run and the last.
exec::ProgressFunction BatchProgress(const std::string& label, std::function<std::string(std::size_t)> describe,
                                     std::size_t every = 1);

/// Says on stderr when --threads asked for more threads than the executor runs at once.
void NoteThreads(unsigned requested, const exec::Executor& executor);

/// "LABEL: generation G/T, N evaluations, best FC, best RE, hypervolume, wall, ETA".
void PrintGeneration(const std::string& label, const optimizer::EvolutionSession& session);

}  // namespace firetrack::app
