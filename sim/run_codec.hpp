#pragma once
// A run's result as numbers, and back (the result side of the batch seam, docs/design.md section
// 16). Every double crosses bit for bit. The text of the metrics (scenario and airframe
// names) does not travel: the decoder takes it from the job and the RunContext, which every
// worker shares.

#include <span>
#include <vector>

#include "sim/job.hpp"
#include "sim/run_context.hpp"
#include "sim/simulation.hpp"

namespace firetrack::sim {

/// The numbers of `result`; with `summary_only` only the run's scalar metrics.
std::vector<double> EncodeRunResult(const RunResult& result, bool summary_only);

/// The result `job` gave as `values`. Throws std::invalid_argument for numbers that are no
/// result.
RunResult DecodeRunResult(std::span<const double> values, const Job& job, const RunContext& context);

/// What a job that stopped with core::RunError gives back: the failure, and in the metrics
/// the scenario, fleet size, dynamics and energy model it was to fly.
RunResult FailedRunResult(const Job& job, const RunContext& context, const std::string& failure);

}  // namespace firetrack::sim
