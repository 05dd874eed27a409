// firetrack: UAV fleets tracking a spreading wildfire boundary (DESIGN.md).
// Entry point: parses the command line, runs one subcommand, maps failures to exit codes
// (0 success, 1 run failure, 2 bad usage or bad input).

#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/calibrate_command.hpp"
#include "app/cli_checks.hpp"
#include "app/evaluate_command.hpp"
#include "app/evolve_command.hpp"
#include "app/reproduce_command.hpp"
#include "app/sensitivity_command.hpp"
#include "app/simulate_command.hpp"
#include "core/error.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitRunFailure = 1;
constexpr int kExitBadInput = 2;

}  // namespace

int main(int argc, char** argv) {
  using namespace firetrack;
  CLI::App app{"firetrack: potential-field UAV fleets tracking a spreading wildfire"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "firetrack 0.1.0");
  app::SimulateOptions simulate;
  CLI::App* simulate_cmd = app::AddSimulateCommand(app, simulate);
  app::EvaluateOptions evaluate;
  CLI::App* evaluate_cmd = app::AddEvaluateCommand(app, evaluate);
  app::EvolveOptions evolve;
  CLI::App* evolve_cmd = app::AddEvolveCommand(app, evolve);
  app::ReproduceOptions reproduce;
  CLI::App* reproduce_cmd = app::AddReproduceCommand(app, reproduce);
  app::CalibrateOptions calibrate;
  CLI::App* calibrate_cmd = app::AddCalibrateCommand(app, calibrate);
  app::SensitivityOptions sensitivity;
  CLI::App* sensitivity_cmd = app::AddSensitivityCommand(app, sensitivity);

  // Usage errors in firetrack's words: "firetrack: error: command line: --uavs: expected ...".
  const auto usage_error = [](const std::string& message) {
    std::cerr << "firetrack: error: command line: " << message << "\n";
    return kExitBadInput;
  };
  std::vector<std::string> commands;
  for (const CLI::App* c : app.get_subcommands([](const CLI::App*) { return true; })) commands.push_back(c->get_name());
  if (const std::string problem = app::CommandProblem(argc, argv, commands); !problem.empty()) {
    return usage_error(problem);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return usage_error(std::string(e.what()) + " (firetrack COMMAND --help lists the options)");
  }

  try {
    if (*simulate_cmd) app::RunSimulate(simulate);
    if (*evaluate_cmd) app::RunEvaluate(evaluate);
    if (*evolve_cmd) app::RunEvolve(evolve);
    if (*reproduce_cmd) app::RunReproduce(reproduce);
    if (*calibrate_cmd) app::RunCalibrate(calibrate);
    if (*sensitivity_cmd) app::RunSensitivity(sensitivity);
  } catch (const core::InputError& e) {
    std::cerr << "firetrack: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const core::RunError& e) {
    std::cerr << "firetrack: run failed: " << e.what() << "\n";
    return kExitRunFailure;
  } catch (const std::bad_alloc&) {
    std::cerr << "firetrack: run failed: out of memory\n";
    return kExitRunFailure;
  } catch (const std::length_error&) {
    std::cerr << "firetrack: run failed: out of memory (a table grew past its largest size)\n";
    return kExitRunFailure;
  } catch (const std::exception& e) {
    std::cerr << "firetrack: run failed: " << e.what() << "\n";
    return kExitRunFailure;
  }
  return kExitOk;
}
