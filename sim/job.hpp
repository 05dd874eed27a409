#pragma once
// A job and a batch (docs/design.md section 16): one run of the co-simulation, described by
// numbers so that it can cross the batch seam (exec/): which scenario and airframe of the
// RunContext, the gains, the dynamics and energy model, the run length, the replicate, and
// what to record.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/gains.hpp"
#include "exec/executor.hpp"
#include "sim/model_kinds.hpp"

namespace firetrack::sim {

struct Airframe;
struct Scenario;

/// What a job's result keeps beyond the metrics.
struct JobRecording {
  bool trajectory = false;    // every UAV's state after every step (trajectory.csv)
  bool tracks = false;        // every UAV's horizontal path (figures)
  bool summary_only = false;  // only the run's scalar metrics: no per-UAV summaries and no
                              // energy series (fitness evaluations, which need two numbers)
};

/// A key of the job's scenario or airframe set to a value (docs/design.md sections 16 and 17): the
/// key's dotted path behind "scenario." or "airframe." ("scenario.fleet.uav_count",
/// "airframe.body.mass_kg"), the value in the key's unit.
struct Override {
  std::string path;
  double value = 0.0;
};

struct Job {
  std::size_t scenario = 0;                  // index into the RunContext's scenarios
  core::Gains gains;
  std::vector<Override> overrides;           // applied in order to copies of the scenario and airframe
  Dynamics dynamics = Dynamics::kKinematic;
  EnergyModel energy = EnergyModel::kIdealised;  // kPhysical needs kRigidBody
  int airframe = -1;                         // index into the RunContext's airframes; -1: the scenario's
                                             // (RunContext::scenario_airframe); rigid body needs one
  int steps = 0;                             // 0: the scenario's; else 1 .. its fire history's steps
  int replicate = 0;                         // > 0: launch positions jittered (sim::DeployFleet)
  JobRecording record;
};

/// The jobs of one batch; results come back by index.
using Batch = std::vector<Job>;

/// The job as numbers, and back; DecodeJob throws std::invalid_argument for numbers that
/// are no job.
exec::Payload EncodeJob(const Job& job);
Job DecodeJob(std::span<const double> payload);

/// Applies a "scenario." override to `scenario`, or an "airframe." one to `airframe`, through
/// the parameter paths (sim/parameter_paths.hpp: the rest of the path is the key's path in
/// its file, the value in the key's unit). Throws std::invalid_argument for a path of the
/// other kind, an unknown or non-numeric key, or a value outside the key's range.
void ApplyScenarioOverride(const Override& o, Scenario& scenario);
void ApplyAirframeOverride(const Override& o, Airframe& airframe);

/// True for a path behind "airframe.".
bool IsAirframePath(const std::string& path);

/// True for a "scenario." path the fire history depends on: the seed, steps, dt_s and every
/// aoi and fire key. A job cannot override those (its fire history is its RunContext's):
/// JobScenario refuses them; a study builds the scenario with them first.
bool AffectsFireHistory(std::string_view path);

}  // namespace firetrack::sim
