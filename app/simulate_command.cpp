#include "app/simulate_command.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>

#include "core/error.hpp"
#include "fire/fire_history.hpp"
#include "io/atomic_file.hpp"
#include "io/config_reader.hpp"
#include "io/simulation_output.hpp"
#include "sim/flight_model.hpp"
#include "sim/simulation.hpp"

namespace firetrack::app {

namespace {

constexpr int kProgressEverySteps = 500;  // rigid-body runs report progress this often

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

CLI::App* AddSimulateCommand(CLI::App& app, SimulateOptions& o) {
  CLI::App* cmd = app.add_subcommand("simulate", "Fly one scenario with one set of gains");
  cmd->add_option("--scenario", o.scenario, "Scenario name (train-1 ... test-3) or YAML file")->required();
  cmd->add_option("--gains", o.gains, "Gains name (hand-tuned) or YAML file")->required();
  cmd->add_option("--uavs", o.uavs, "Number of UAVs (default: the scenario's)")->check(CLI::Range(1, 200));
  cmd->add_option("--steps", o.steps, "Number of steps (default: the scenario's)")->check(CLI::Range(1, 1000000));
  AddFlightOptions(*cmd, o.flight);
  cmd->add_option("--out", o.out, "Output directory (created if missing)")->required();
  return cmd;
}

void RunSimulate(const SimulateOptions& o) {
  // Read and check every input before anything is written.
  sim::Scenario scenario = io::ReadScenario(o.scenario);
  const core::Gains gains = io::ReadGains(o.gains);
  if (o.uavs > 0) scenario.fleet.uav_count = o.uavs;
  if (o.steps > 0) scenario.steps = o.steps;
  AirframeCache airframes;
  const sim::FlightModel flight = ResolveFlight(o.flight, scenario, airframes);
  const std::filesystem::path out(o.out);
  if (std::filesystem::exists(out) && !std::filesystem::is_directory(out)) {
    throw core::InputError(o.out, 0, "--out", "exists and is not a directory");
  }

  std::cerr << "firetrack simulate: " << scenario.name << ", " << scenario.fleet.uav_count
            << " UAVs, " << scenario.steps << " steps, " << sim::DynamicsName(flight.dynamics) << ", "
            << sim::EnergyModelName(flight.energy) << " energy";
  if (flight.airframe != nullptr) {
    std::cerr << " (" << flight.airframe->name << ", " << scenario.rigid_body.physics_hz << " Hz)";
  }
  std::cerr << "\n";
  const auto fire_start = std::chrono::steady_clock::now();
  const fire::FireHistory history(scenario.fire, scenario.aoi, scenario.steps, scenario.dt_s);
  io::RunProvenance provenance{o.gains, SecondsSince(fire_start)};
  const auto run_start = std::chrono::steady_clock::now();
  std::cerr << "  fire history: " << history.stored_points() << " boundary points in "
            << provenance.fire_history_s << " s\n";

  sim::RunOptions options{.record_trajectory = true, .record_tracks = true};
  if (flight.dynamics == sim::Dynamics::kRigidBody) {
    options.progress = [&](int step) {
      if (step % kProgressEverySteps != 0 || step == 0) return;
      const double elapsed = SecondsSince(run_start);
      std::cerr << "  step " << step << "/" << scenario.steps << ", " << static_cast<int>(elapsed)
                << " s elapsed, ETA " << static_cast<int>(elapsed / step * (scenario.steps - step)) << " s\n";
    };
  }
  const sim::RunResult result = sim::Fly(scenario, gains, history, flight, options);
  const sim::RunMetrics& m = result.metrics;
  std::cerr << "  simulation: " << m.wall_time_s << " s; coverage_final " << m.coverage_final
            << ", coverage_mean " << m.coverage_mean << ", energy_remaining " << m.energy_remaining
            << ", collisions " << m.collisions << ", crashed " << m.crashed << "\n";

  io::EnsureDirectory(out);
  io::WriteSimulationOutputs(out, scenario, gains, history, result, provenance);
  std::cerr << "  wrote " << (out / "metrics.json").string() << ", trajectory.csv, final.png, final.svg"
            << (m.dynamics == sim::Dynamics::kRigidBody ? ", tracking.png, tracking.svg" : "")
            << (m.energy_model == sim::EnergyModel::kPhysical ? ", energy.png, energy.svg" : "") << "\n";
}

}  // namespace firetrack::app
