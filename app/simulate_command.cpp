#include "app/simulate_command.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>

#include "app/cli_checks.hpp"
#include "app/progress.hpp"
#include "app/replay_command.hpp"
#include "output/output_paths.hpp"
#include "output/staged_output.hpp"
#include "config/config_reader.hpp"
#include "output/simulation_output.hpp"
#include "sim/batch.hpp"
#include "workflow/simulation_files.hpp"

namespace firetrack::app {

namespace {

constexpr int kProgressEverySteps = 500;  // rigid-body runs report progress this often

}  // namespace

CLI::App* AddSimulateCommand(CLI::App& app, SimulateOptions& o) {
  CLI::App* cmd = app.add_subcommand("simulate", "Fly one scenario with one set of gains");
  cmd->add_option("--scenario", o.scenario, "Scenario name (train-1 ... test-3) or YAML file")->required()->check(NonEmpty());
  cmd->add_option("--gains", o.gains, "Gains name (hand-tuned) or YAML file")->required()->check(NonEmpty());
  cmd->add_option("--uavs", o.uavs, "Number of UAVs (default: the scenario's)")->check(IntegerIn(1, 200));
  cmd->add_option("--steps", o.steps, "Number of steps (default: the scenario's)")->check(IntegerIn(1, 1000000));
  cmd->add_option("--replicate", o.replicate,
                  "Launch-jitter replicate: 0 (default) the scenario's launch, R > 0 each launch position moved by a "
                  "seeded Normal(0, 1 m) draw per axis, as reproduce's and the studies' replicate R")
      ->check(IntegerIn(0, 1000000));
  AddFlightOptions(*cmd, o.flight);
  AddReplayOptions(*cmd, o.no_replay, o.replay_stride);
  cmd->add_option("--out", o.out, "Output directory (created if missing)")->required();
  return cmd;
}

void RunSimulate(const SimulateOptions& o) {
  // Read and check every input before anything is written.
  sim::Scenario scenario = config::ReadScenario(o.scenario);
  sim::Job job;
  job.gains = config::ReadGains(o.gains);
  job.record = {.trajectory = true, .tracks = true};
  job.replicate = o.replicate;
  if (o.uavs > 0) scenario.fleet.uav_count = o.uavs;
  if (o.steps > 0) scenario.steps = o.steps;
  sim::RunContext context;
  FlightResolver(o.flight).Resolve(scenario, job, context);
  output::PathPlan paths;
  paths.Input(o.scenario, "--scenario");
  paths.Input(o.gains, "--gains");
  paths.Input(o.flight.airframe, "--airframe");
  paths.OutputDirectory(o.out, "--out", output::written::kSimulate);
  paths.Check();
  output::StagedOutput staged(o.out);  // --out checked (and writable) before the run
  const std::filesystem::path& out = staged.out();

  std::cerr << "firetrack simulate: " << scenario.name << ", " << scenario.fleet.uav_count << " UAVs, "
            << scenario.steps << " steps, " << sim::DynamicsName(job.dynamics) << ", "
            << sim::EnergyModelName(job.energy) << " energy";
  if (job.airframe >= 0) {
    std::cerr << " (" << context.airframe(job.airframe).name << ", " << scenario.rigid_body.physics_hz << " Hz)";
  }
  std::cerr << "\n";
  const auto fire_start = Clock::now();
  job.scenario = context.AddScenario(scenario);
  const output::RunProvenance provenance{o.gains, SecondsSince(fire_start)};
  std::cerr << "  fire history: " << provenance.fire_history_s << " s\n";

  const auto run_start = Clock::now();
  const auto progress = [&](int step) {
    if (job.dynamics != sim::Dynamics::kRigidBody || step % kProgressEverySteps != 0) return;
    const double elapsed = SecondsSince(run_start);
    std::cerr << "  step " << step << "/" << scenario.steps << ", " << static_cast<int>(elapsed)
              << " s elapsed, ETA " << static_cast<int>(elapsed / step * (scenario.steps - step)) << " s\n";
  };
  const sim::RunResult result = sim::RunJob(context, job, progress);
  const sim::RunMetrics& m = result.metrics;
  std::cerr << "  simulation: " << m.wall_time_s << " s; coverage_final " << m.coverage_final
            << ", coverage_mean " << m.coverage_mean << ", energy_remaining " << m.energy_remaining
            << ", collisions " << m.collisions << ", crashed " << m.crashed << "; setpoint reversals "
            << m.setpoint_reversal_fraction << ", saturated " << m.setpoint_saturation_fraction;
  if (m.dynamics == sim::Dynamics::kRigidBody) {
    std::cerr << ", tilt p50/p90 " << m.tilt_p50_rad * 180.0 / std::numbers::pi << "/"
              << m.tilt_p90_rad * 180.0 / std::numbers::pi << " deg";
  }
  if (std::isfinite(m.steady_power_w)) {
    std::cerr << ", power " << m.mean_power_w << " W (steady " << m.steady_power_w << ", unsteady "
              << m.unsteady_power_w << ")";
  }
  if (m.time_outside_aoi_s > 0.0) {
    std::cerr << ", time_outside_aoi_s " << m.time_outside_aoi_s << " (beyond the AOI by more than the coverage radius)";
  }
  std::cerr << "\n";

  workflow::WriteSimulationOutputs(staged.dir(), context.scenario(job.scenario), job.gains, context.history(job.scenario), result,
                             provenance, {.write = !o.no_replay, .stride = o.replay_stride});
  staged.Commit();
  std::cerr << "  wrote " << (out / "metrics.json").string() << ", trajectory.csv, final.png, final.svg"
            << (m.dynamics == sim::Dynamics::kRigidBody ? ", tracking.png, tracking.svg" : "")
            << (m.energy_model == sim::EnergyModel::kPhysical ? ", energy.png, energy.svg" : "")
            << (o.no_replay ? "" : ", replay.html (open it in a browser)") << "\n";
}

}  // namespace firetrack::app
