// The bad-input table: each case is a command line with the files it reads, run through the
// firetrack executable. Every case must exit 2 before any run starts, with one message that
// names the file (or "command line"), the line and the key at fault, and leave nothing at
// --out (no directory, no staging directory beside it). The classes: inputs that are not
// regular files, text that is not UTF-8 or too long, files referred to by other files,
// numbers (NaN, infinities, ranges, floors), command-line values, output directories, and
// where an error is located (entries, tabs, YAML structure).

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "tests/test_support.hpp"

namespace {

namespace fs = std::filesystem;

struct BadInput {
  std::string name;
  std::vector<std::pair<std::string, std::string>> files;  // name -> content ("<fifo>", "<dir>", "<17MiB>")
  std::string args;                                        // "{d}" is the case's directory
  std::vector<std::string> mentions;                       // each must be in the message ({d} too)
  std::string out = "{d}/out";                             // --out; "" to give none
};

std::string Expand(std::string text, const std::string& dir) {
  for (std::size_t at = text.find("{d}"); at != std::string::npos; at = text.find("{d}", at + dir.size())) {
    text.replace(at, 3, dir);
  }
  return text;
}

const std::string kZeros = "[0, 0, 0, 0, 0, 0, 0, 0, 0, 0]";
const std::string kGains = "potential_fields:\n  c: " + kZeros + "\n  e: " + kZeros + "\n";
const std::string kScenario = "name: tiny\nsteps: 20\nfire:\n  wind_speed_mps: 5\n";  // line 4: fire.wind_speed_mps
const std::string kSim = "simulate --scenario {d}/s.yaml --gains hand-tuned";
const std::string kSimGains = "simulate --scenario train-1 --gains {d}/g.yaml";
const std::string kSimAirframe = "simulate --scenario train-1 --gains hand-tuned --dynamics rigid-body --airframe {d}/a.yaml";
const std::string kEvolve = "evolve --experiment {d}/e.yaml";

// A scenario whose line 2 is `KEY: VALUE` (top-level) or whose line 3 is `  KEY: VALUE` in SECTION.
std::pair<std::string, std::string> ScenarioWith(const std::string& section, const std::string& line) {
  return {"s.yaml", "name: tiny\n" + (section.empty() ? line + "\n" : section + ":\n  " + line + "\n")};
}
std::pair<std::string, std::string> AirframeWith(const std::string& section, const std::string& line) {
  return {"a.yaml", "name: quad\n" + section + ":\n  " + line + "\n"};
}

// Classes 1 to 3: inputs that are not regular files, text, files other files name.
void AddFileCases(std::vector<BadInput>& c) {
  // 1. Inputs that are not regular files, or too big: refused at once, never read.
  c.push_back({"scenario_dev_zero", {}, "simulate --scenario /dev/zero --gains hand-tuned", {"/dev/zero", "character device"}});
  c.push_back({"gains_dev_null", {}, "simulate --scenario train-1 --gains /dev/null", {"/dev/null", "not a regular file"}});
  c.push_back({"gains_fifo", {{"g.yaml", "<fifo>"}}, kSimGains, {"{d}/g.yaml", "FIFO"}});
  c.push_back({"scenario_fifo", {{"s.yaml", "<fifo>"}}, kSim, {"{d}/s.yaml", "FIFO"}});
  c.push_back({"scenario_directory", {{"s.yaml", "<dir>"}}, kSim, {"{d}/s.yaml", "directory"}});
  // A file that is not there is blamed on the option that named it.
  c.push_back({"scenario_missing_names_its_option", {}, kSim, {"{d}/s.yaml", "key '--scenario'", "cannot open file"}});
  c.push_back({"gains_missing_names_its_option", {}, kSimGains, {"{d}/g.yaml", "key '--gains'", "cannot open file"}});
  c.push_back({"replay_run_dir_missing_names_it", {}, "replay {d}/gone", {"{d}/gone/metrics.json", "key 'RUN_DIR'"}});
  // An --airframe given to a kinematic run is read and checked though not flown.
  c.push_back({"airframe_missing_on_a_kinematic_run", {},
               "simulate --scenario train-1 --gains hand-tuned --airframe {d}/a.yaml", {"{d}/a.yaml", "key '--airframe'"}});
  c.push_back({"experiment_fifo", {{"e.yaml", "<fifo>"}}, kEvolve, {"{d}/e.yaml", "FIFO"}});
  c.push_back({"airframe_dev_zero", {}, "simulate --scenario train-1 --gains hand-tuned --dynamics rigid-body --airframe /dev/zero",
               {"/dev/zero", "character device"}});
  c.push_back({"scenario_over_16_mib", {{"s.yaml", "<17MiB>"}}, kSim, {"{d}/s.yaml", "capped at 16 MiB"}});
  c.push_back({"calibrate_airframe_fifo", {{"a.yaml", "<fifo>"}}, "calibrate --airframe {d}/a.yaml", {"{d}/a.yaml", "FIFO"},
               "{d}/out/quad.yaml"});
  c.push_back({"missing_scenario_file", {}, "simulate --scenario {d}/none.yaml --gains hand-tuned", {"{d}/none.yaml", "cannot open"}});
  c.push_back({"unknown_scenario_name", {}, "simulate --scenario train-9 --gains hand-tuned", {"train-9", "known names"}});

  // 2. Text that is not UTF-8, or too long.
  c.push_back({"scenario_name_invalid_byte", {{"s.yaml", "name: caf\xff\nsteps: 20\n"}}, kSim, {"{d}/s.yaml:1", "'name'", "UTF-8"}});
  c.push_back({"airframe_name_invalid_byte", {{"a.yaml", "description: ok\nname: quad\xc3\x28\n"}}, kSimAirframe,
               {"{d}/a.yaml:2", "'name'", "UTF-8"}});
  c.push_back({"gains_description_invalid", {{"g.yaml", kGains + "description: \xe2\x82\n"}}, kSimGains,
               {"{d}/g.yaml:4", "'description'", "UTF-8"}});
  c.push_back({"overlong_encoding", {{"s.yaml", "steps: 20\nname: a\xc0\xaf\n"}}, kSim, {"{d}/s.yaml:2", "'name'", "UTF-8"}});
  c.push_back({"surrogate_encoding", {{"s.yaml", "steps: 20\nname: a\xed\xa0\x80\n"}}, kSim, {"{d}/s.yaml:2", "'name'", "UTF-8"}});
  c.push_back({"above_u10ffff", {{"s.yaml", "steps: 20\nname: a\xf4\x90\x80\x80\n"}}, kSim, {"{d}/s.yaml:2", "'name'", "UTF-8"}});
  c.push_back({"invalid_byte_in_key", {{"s.yaml", "name: tiny\nfire:\n  wind\xff: 3\n"}}, kSim, {"{d}/s.yaml:3", "fire.wind\\xFF", "UTF-8"}});
  c.push_back({"invalid_byte_in_comment", {{"s.yaml", "name: tiny\n# caf\xe9\nsteps: 20\n"}}, kSim, {"{d}/s.yaml:2", "UTF-8"}});
  c.push_back({"name_of_5000_bytes", {{"s.yaml", "steps: 20\nname: " + std::string(5000, 'x') + "\n"}}, kSim,
               {"{d}/s.yaml:2", "'name'", "capped at 1024 bytes"}});
  c.push_back({"experiment_name_too_long", {{"e.yaml", "name: " + std::string(2000, 'e') + "\n"}}, kEvolve,
               {"{d}/e.yaml:1", "'name'", "capped at 1024 bytes"}});

  // 3. Files another file names: read first, the error naming both.
  c.push_back({"experiment_bad_scenario",
               {{"s.yaml", "name: tiny\nfire:\n  wind_speed_mps: 99\n"}, {"e.yaml", "name: e\ntrain_scenarios: [train-1, {d}/s.yaml]\n"}},
               kEvolve, {"{d}/e.yaml:2", "train_scenarios[1]", "{d}/s.yaml:3", "fire.wind_speed_mps"}});
  c.push_back({"experiment_missing_scenario", {{"e.yaml", "name: e\ntrain_scenarios:\n  - train-1\n  - {d}/gone.yaml\n"}}, kEvolve,
               {"{d}/e.yaml:4", "train_scenarios[1]", "{d}/gone.yaml"}});
  c.push_back({"experiment_test_scenario_unknown", {{"e.yaml", "name: e\ntest_scenarios: [test-1, tset-2]\n"}}, kEvolve,
               {"{d}/e.yaml:2", "test_scenarios[1]", "tset-2", "known names"}});
  c.push_back({"experiment_gains_fifo", {{"g.yaml", "<fifo>"}, {"e.yaml", "name: e\noptimizer:\n  initial_gains: [{d}/g.yaml]\n"}},
               kEvolve, {"{d}/e.yaml:3", "optimizer.initial_gains[0]", "{d}/g.yaml", "FIFO"}});
  c.push_back({"experiment_gains_out_of_bounds",
               {{"g.yaml", "potential_fields:\n  c: " + kZeros + "\n  e: [0, 0, 0, 0, 0, 0, 0, 0, 0, 3]\n"},
                {"e.yaml", "name: e\noptimizer:\n  initial_gains: [{d}/g.yaml]\n"}},
               kEvolve, {"{d}/e.yaml:3", "optimizer.initial_gains[0]", "{d}/g.yaml:3", "potential_fields.e"}});
  c.push_back({"scenario_unknown_airframe_kinematic", {ScenarioWith("rigid_body", "airframe: no-such-quad")}, kSim,
               {"{d}/s.yaml:3", "rigid_body.airframe", "no-such-quad", "known names"}});
  c.push_back({"scenario_airframe_bad_key",
               {{"a.yaml", "name: q\nbody:\n  mass_g: 3\n"}, {"s.yaml", "name: tiny\nrigid_body:\n  airframe: {d}/a.yaml\n"}},
               kSim, {"{d}/s.yaml:3", "rigid_body.airframe", "{d}/a.yaml:3", "body.mass_g"}});
  c.push_back({"evaluate_experiment_scenario_bad_airframe",
               {{"s.yaml", "name: tiny\nrigid_body:\n  airframe: {d}/gone.yaml\n"}, {"e.yaml", "name: e\ntrain_scenarios: [{d}/s.yaml]\n"}},
               "evaluate --gains hand-tuned --experiment {d}/e.yaml", {"{d}/e.yaml:2", "{d}/s.yaml:3", "rigid_body.airframe"}});
  c.push_back({"reproduce_bad_test_scenario",
               {{"s.yaml", "name: tiny\nfleet:\n  uav_count: 0\n"}, {"e.yaml", "name: e\ntest_scenarios: [{d}/s.yaml]\n"}},
               "reproduce --experiment {d}/e.yaml", {"{d}/e.yaml:2", "test_scenarios[0]", "{d}/s.yaml:3", "fleet.uav_count"}});
}

// Class 4: numbers in files.
void AddNumberCases(std::vector<BadInput>& c) {
  // 4. Numbers in files: NaN, infinities, out of range, below the physical floors.
  c.push_back({"dt_denormal", {ScenarioWith("", "dt_s: 1e-320")}, kSim, {"{d}/s.yaml:2", "dt_s", "[0.01, 60]"}});
  c.push_back({"dt_nan", {ScenarioWith("", "dt_s: .nan")}, kSim, {"{d}/s.yaml:2", "dt_s", "finite"}});
  c.push_back({"dt_inf", {ScenarioWith("", "dt_s: .inf")}, kSim, {"{d}/s.yaml:2", "dt_s", "finite"}});
  c.push_back({"number_overflows_double", {ScenarioWith("fire", "wind_speed_mps: 1e400")}, kSim, {"{d}/s.yaml:3", "fire.wind_speed_mps"}});
  c.push_back({"negative_wind", {ScenarioWith("fire", "wind_speed_mps: -1")}, kSim, {"{d}/s.yaml:3", "fire.wind_speed_mps", "[0, 30]"}});
  c.push_back({"spread_rate_zero", {ScenarioWith("fire", "spread_rate_m_per_min: 0")}, kSim,
               {"{d}/s.yaml:3", "fire.spread_rate_m_per_min", "[0.01, 200]"}});
  c.push_back({"mass_below_floor", {AirframeWith("body", "mass_kg: 1e-300")}, kSimAirframe, {"{d}/a.yaml:3", "body.mass_kg", "[0.01, 1000]"}});
  c.push_back({"rotor_radius_nan", {AirframeWith("rotors", "radius_m: .NaN")}, kSimAirframe, {"{d}/a.yaml:3", "rotors.radius_m", "finite"}});
  c.push_back({"capacity_negative_inf", {AirframeWith("battery", "capacity_ah: -.inf")}, kSimAirframe,
               {"{d}/a.yaml:3", "battery.capacity_ah", "finite"}});
  c.push_back({"velocity_loop_rate_zero", {AirframeWith("controller", "velocity_loop_hz: 0")}, kSimAirframe,
               {"{d}/a.yaml:3", "controller.velocity_loop_hz", "[1, 10000]", "got 0"}});
  c.push_back({"attitude_loop_rate_above_range", {AirframeWith("controller", "attitude_loop_hz: 20000")}, kSimAirframe,
               {"{d}/a.yaml:3", "controller.attitude_loop_hz", "[1, 10000]"}});
  c.push_back({"dry_mass_zero", {AirframeWith("body", "dry_mass_kg: 0")}, kSimAirframe, {"{d}/a.yaml:3", "body.dry_mass_kg", "[0.01, 999]"}});
  c.push_back({"dry_mass_above_range", {AirframeWith("body", "dry_mass_kg: 1000")}, kSimAirframe,
               {"{d}/a.yaml:3", "body.dry_mass_kg", "[0.01, 999]"}});
  c.push_back({"specific_energy_in_kwh_per_kg", {AirframeWith("battery", "specific_energy_wh_per_kg: 0.175")}, kSimAirframe,
               {"{d}/a.yaml:3", "battery.specific_energy_wh_per_kg", "[10, 1000]"}});
  c.push_back({"experiment_dt_tiny", {{"e.yaml", "name: e\ndt_s: 0.001\n"}}, kEvolve, {"{d}/e.yaml:2", "dt_s", "[0.01, 60]"}});
  c.push_back({"uav_count_float", {ScenarioWith("fleet", "uav_count: 15.0")}, kSim, {"{d}/s.yaml:3", "fleet.uav_count", "integer"}});
  c.push_back({"uav_count_quoted", {ScenarioWith("fleet", "uav_count: \"15\"")}, kSim, {"{d}/s.yaml:3", "fleet.uav_count", "integer"}});
  c.push_back({"seed_negative", {ScenarioWith("", "seed: -3")}, kSim, {"{d}/s.yaml:2", "seed"}});
  c.push_back({"gain_exponent_out_of_bounds", {{"g.yaml", "potential_fields:\n  c: " + kZeros + "\n  e: [0, 0, 2.5, 0, 0, 0, 0, 0, 0, 0]\n"}},
               kSimGains, {"{d}/g.yaml:3", "potential_fields.e"}});
  c.push_back({"gain_coefficient_out_of_bounds", {{"g.yaml", "potential_fields:\n  c: [600000, 0, 0, 0, 0, 0, 0, 0, 0, 0]\n  e: " + kZeros + "\n"}},
               kSimGains, {"{d}/g.yaml:2", "potential_fields.c", "[-500000, 500000]"}});
  c.push_back({"gains_nine_numbers", {{"g.yaml", "potential_fields:\n  c: [0, 0, 0, 0, 0, 0, 0, 0, 0]\n  e: " + kZeros + "\n"}},
               kSimGains, {"{d}/g.yaml:2", "potential_fields.c", "10 numbers"}});
  c.push_back({"population_not_multiple_of_4", {{"e.yaml", "name: e\noptimizer:\n  population: 10\n"}}, kEvolve,
               {"{d}/e.yaml:3", "optimizer.population"}});
  c.push_back({"physics_hz_below_range", {ScenarioWith("rigid_body", "physics_hz: 10")}, kSim,
               {"{d}/s.yaml:3", "rigid_body.physics_hz", "[50, 10000]"}});
}

// Classes 5 and 6: command-line values and output directories.
void AddCommandLineCases(std::vector<BadInput>& c) {
  // 5. Command-line values: in firetrack's words, naming the option.
  c.push_back({"cli_physics_hz_nan", {}, "simulate --scenario train-1 --gains hand-tuned --physics-hz nan",
               {"command line", "--physics-hz", "finite"}});
  c.push_back({"cli_physics_hz_inf", {}, "simulate --scenario train-1 --gains hand-tuned --physics-hz inf", {"command line", "--physics-hz"}});
  c.push_back({"cli_physics_hz_low", {}, "evaluate --gains hand-tuned --scenarios train-1 --physics-hz 3.7",
               {"command line", "--physics-hz", "[50, 10000]", "got '3.7'"}});
  c.push_back({"cli_uavs_text", {}, "simulate --scenario train-1 --gains hand-tuned --uavs abc",
               {"command line", "--uavs", "expected an integer in [1, 200], got 'abc'"}});
  c.push_back({"cli_uavs_zero", {}, "simulate --scenario train-1 --gains hand-tuned --uavs 0", {"command line", "--uavs", "[1, 200]"}});
  c.push_back({"cli_uavs_fraction", {}, "evaluate --gains hand-tuned --scenarios train-1 --uavs 1.5", {"command line", "--uavs", "integer"}});
  c.push_back({"cli_steps_negative", {}, "simulate --scenario train-1 --gains hand-tuned --steps -1", {"command line", "--steps"}});
  c.push_back({"cli_threads_zero", {}, "evaluate --gains hand-tuned --scenarios train-1 --threads 0", {"command line", "--threads", "[1, 1024]"}});
  c.push_back({"cli_threads_text", {}, "evolve --threads many", {"command line", "--threads", "got 'many'"}});
  c.push_back({"cli_seed_negative", {}, "evolve --seed -1", {"command line", "--seed", "[0, 4294967295]"}});
  c.push_back({"cli_generations_zero", {}, "evolve --generations 0", {"command line", "--generations"}});
  c.push_back({"cli_population_10", {}, "evolve --population 10", {"command line", "--population", "multiple of 4"}});
  c.push_back({"cli_dynamics_unknown", {}, "simulate --scenario train-1 --gains hand-tuned --dynamics fast",
               {"command line", "--dynamics", "kinematic, rigid-body", "got 'fast'"}});
  c.push_back({"cli_energy_unknown", {}, "simulate --scenario train-1 --gains hand-tuned --energy solar", {"command line", "--energy"}});
  c.push_back({"cli_boundary_target_unknown", {}, "evaluate --gains hand-tuned --scenarios train-1 --boundary-target edge",
               {"command line", "--boundary-target", "nearest, centroid"}});
  c.push_back({"cli_physical_energy_kinematic", {}, "simulate --scenario train-1 --gains hand-tuned --energy physical",
               {"command line", "--energy", "rigid-body"}});
  c.push_back({"cli_unknown_command", {}, "fly --scenario train-1", {"command line", "unknown command 'fly'", "simulate"}, ""});
  c.push_back({"cli_no_command", {}, "", {"command line", "no command"}, ""});
  c.push_back({"cli_unknown_option", {}, "simulate --scenario train-1 --gains hand-tuned --bogus 1", {"command line", "--bogus"}});
  c.push_back({"cli_missing_required", {}, "simulate --scenario train-1", {"command line", "--gains"}});
  c.push_back({"cli_calibrate_check_with_out", {}, "calibrate --check", {"command line", "--out", "--check"}, "{d}/out/q.yaml"});
  c.push_back({"cli_calibrate_physics_hz_nan", {}, "calibrate --physics-hz nan", {"command line", "--physics-hz"}, "{d}/out/q.yaml"});
  c.push_back({"cli_scenarios_and_experiment", {}, "evaluate --gains hand-tuned", {"command line", "--scenarios"}});
  c.push_back({"cli_resume_without_checkpoint", {}, "evolve --resume", {"{d}/out/checkpoint.txt", "--resume", "no checkpoint"}});
  c.push_back({"cli_uavs_above_range", {}, "simulate --scenario train-1 --gains hand-tuned --uavs 201", {"command line", "--uavs", "got '201'"}});

  // 6. Output directories: checked before any run.
  c.push_back({"out_empty", {}, "simulate --scenario train-1 --gains hand-tuned --out ''", {"command line", "--out", "empty"}, ""});
  c.push_back({"out_under_a_file", {{"f.txt", "x"}}, "simulate --scenario train-1 --gains hand-tuned", {"{d}/f.txt/out", "--out", "not a directory"},
               "{d}/f.txt/out"});
  c.push_back({"out_is_a_file", {{"f.txt", "x"}}, "evaluate --gains hand-tuned --scenarios train-1", {"{d}/f.txt", "--out", "not a directory"},
               "{d}/f.txt"});
  c.push_back({"out_in_proc", {}, "simulate --scenario train-1 --gains hand-tuned --dynamics rigid-body --out /proc/firetrack-out",
               {"/proc/firetrack-out", "--out"}, ""});
  c.push_back({"evolve_out_in_proc", {}, "evolve --out /proc/firetrack-out", {"/proc/firetrack-out", "--out"}, ""});
  c.push_back({"calibrate_out_is_a_directory", {{"d", "<dir>"}}, "calibrate", {"{d}/d", "--out", "give a file"}, "{d}/d"});
}

// Class 7: where errors are.
void AddLocationCases(std::vector<BadInput>& c) {
  // 7. Where errors are: the entry, the tab, the YAML structure, unknown and missing keys.
  c.push_back({"tab_in_indentation", {{"s.yaml", "name: tiny\nfire:\n\twind_speed_mps: 3\n"}}, kSim, {"{d}/s.yaml:3", "tab"}});
  c.push_back({"tab_deeper", {{"s.yaml", "name: tiny\nfire:\n  wind_speed_mps: 3\n  \tcell_m: 5\n"}}, kSim, {"{d}/s.yaml:4", "tab"}});
  c.push_back({"ocv_not_rising",
               {{"a.yaml", "name: q\nbattery:\n  ocv_curve:\n    - [0, 3.3]\n    - [0.5, 3.7]\n    - [0.4, 3.8]\n    - [1, 4.2]\n"}},
               kSimAirframe, {"{d}/a.yaml:6", "battery.ocv_curve[2]", "increase strictly", "0.4 after 0.5"}});
  c.push_back({"ocv_volts_falling", {{"a.yaml", "name: q\nbattery:\n  ocv_curve: [[0, 3.3], [0.5, 3.7], [1, 3.6]]\n"}}, kSimAirframe,
               {"{d}/a.yaml:3", "battery.ocv_curve[2]", "3.6 after 3.7"}});
  c.push_back({"ocv_not_ending_at_one", {{"a.yaml", "name: q\nbattery:\n  ocv_curve:\n    - [0, 3.3]\n    - [0.9, 4.2]\n"}},
               kSimAirframe, {"{d}/a.yaml:5", "battery.ocv_curve[1]", "end at soc 1"}});
  c.push_back({"ocv_point_of_three", {{"a.yaml", "name: q\nbattery:\n  ocv_curve: [[0, 3.3, 1], [1, 4.2]]\n"}}, kSimAirframe,
               {"{d}/a.yaml:3", "battery.ocv_curve[0]", "2 numbers"}});
  c.push_back({"unknown_key", {{"s.yaml", kScenario + "  wind_gust_mps: 3\n"}}, kSim, {"{d}/s.yaml:5", "fire.wind_gust_mps", "unknown key"}});
  c.push_back({"renamed_key", {AirframeWith("controller", "tilt_max_deg: 30")}, kSimAirframe,
               {"{d}/a.yaml:3", "controller.tilt_max_deg", "max_tilt_deg"}});
  c.push_back({"duplicate_key", {{"s.yaml", "name: tiny\nsteps: 20\nsteps: 30\n"}}, kSim, {"{d}/s.yaml:3", "steps", "duplicate"}});
  c.push_back({"missing_required_name", {{"a.yaml", "body:\n  mass_kg: 1.5\n"}}, kSimAirframe, {"{d}/a.yaml", "name", "missing required key"}});
  c.push_back({"gains_missing_e", {{"g.yaml", "potential_fields:\n  c: " + kZeros + "\n"}}, kSimGains, {"{d}/g.yaml", "potential_fields.e", "missing"}});
  c.push_back({"list_for_number", {ScenarioWith("fire", "wind_speed_mps: [1, 2]")}, kSim, {"{d}/s.yaml:3", "fire.wind_speed_mps", "a list"}});
  c.push_back({"map_for_section_list", {ScenarioWith("fire", "sources: {x_m: 1}")}, kSim, {"{d}/s.yaml:3", "fire.sources"}});
  c.push_back({"truncated_flow_list", {{"s.yaml", "name: tiny\nfire:\n  sources: [{x_m: 10, y_m:"}}, kSim, {"{d}/s.yaml:3", "malformed YAML"}});
  c.push_back({"two_documents", {{"s.yaml", "name: a\n---\nname: b\n"}}, kSim, {"{d}/s.yaml:3", "one YAML document"}});
  c.push_back({"empty_file", {{"s.yaml", ""}}, kSim, {"{d}/s.yaml", "empty"}});
  c.push_back({"top_level_list", {{"s.yaml", "- name: a\n"}}, kSim, {"{d}/s.yaml:1", "top level"}});
  c.push_back({"nested_too_deep", {{"s.yaml", "name: t\nx: " + std::string(40, '[') + std::string(40, ']') + "\n"}}, kSim,
               {"{d}/s.yaml:2", "nested deeper"}});
  c.push_back({"dry_mass_and_mass_both_given",
               {{"a.yaml", "name: quad\nbody:\n  mass_kg: 2\n  dry_mass_kg: 1.2\nbattery:\n  specific_energy_wh_per_kg: 175\n"}},
               kSimAirframe, {"{d}/a.yaml:4", "body.dry_mass_kg", "body.mass_kg", "not both"}});
  c.push_back({"dry_mass_without_specific_energy", {AirframeWith("body", "dry_mass_kg: 1.2")}, kSimAirframe,
               {"{d}/a.yaml:3", "body.dry_mass_kg", "needs battery.specific_energy_wh_per_kg"}});
  c.push_back({"dry_mass_and_pack_too_heavy_to_hover",
               {{"a.yaml", "name: quad\nbody:\n  dry_mass_kg: 3\nbattery:\n  specific_energy_wh_per_kg: 175\n"}}, kSimAirframe,
               {"{d}/a.yaml:3", "body.dry_mass_kg", "cannot hover", "(body.dry_mass_kg + pack mass) x g"}});
  c.push_back({"calibration_free_mass_of_a_coupled_airframe",
               {{"a.yaml", "name: q\nbody:\n  dry_mass_kg: 1.2\nbattery:\n  specific_energy_wh_per_kg: 175\n"}},
               "calibrate --airframe {d}/a.yaml", {"{d}/a.yaml", "calibration.free", "'body.mass_kg' cannot be set", "body.dry_mass_kg"},
               "{d}/out/q.yaml"});
  c.push_back({"calibration_free_unknown_path", {{"a.yaml", "name: q\ncalibration:\n  free: [body.mass_kg, body.colour]\n"}},
               "calibrate --airframe {d}/a.yaml", {"{d}/a.yaml:3", "calibration.free[1]", "body.colour"}, "{d}/out/q.yaml"});
  c.push_back({"calibration_free_empty", {{"a.yaml", "name: q\ncalibration:\n  free: []\n"}}, "calibrate --airframe {d}/a.yaml",
               {"{d}/a.yaml", "calibration.free"}, "{d}/out/q.yaml"});
  c.push_back({"experiment_no_train_scenarios", {{"e.yaml", "name: e\ntrain_scenarios: []\n"}}, kEvolve,
               {"{d}/e.yaml:2", "train_scenarios"}});
  c.push_back({"experiment_too_many_initial_gains", {{"e.yaml", "name: e\noptimizer:\n  population: 8\n  initial_gains: [hand-tuned, hand-tuned, "
                                                                "hand-tuned, hand-tuned, hand-tuned, hand-tuned, hand-tuned, hand-tuned]\n"}},
               kEvolve, {"{d}/e.yaml:4", "optimizer.initial_gains"}});
  c.push_back({"experiment_physical_energy_kinematic", {{"e.yaml", "name: e\nenergy: physical\n"}}, kEvolve,
               {"{d}/e.yaml", "energy", "physical energy needs dynamics rigid-body"}});
  c.push_back({"experiment_dynamics_unknown", {{"e.yaml", "name: e\ndynamics: rigid\n"}}, kEvolve,
               {"{d}/e.yaml:2", "dynamics", "rigid-body"}});
  c.push_back({"evolve_physical_energy_kinematic_flag", {}, "evolve --dynamics kinematic --energy physical",
               {"paper", "--energy", "physical energy needs dynamics rigid-body"}});
  c.push_back({"aoi_not_whole_cells", {{"s.yaml", "name: t\naoi:\n  size_x_m: 1003\n"}}, kSim, {"{d}/s.yaml:3", "aoi.size_x_m", "multiple"}});
}

// 9. Study files (docs/design.md section 17): refused before any fire is built or any run starts.
void AddStudyCases(std::vector<BadInput>& c) {
  const std::string study_head = "name: t\nmethod: morris\noutputs: [coverage_final]\nsteps: 20\n";
  const std::string kStudy = "sensitivity --study {d}/st.yaml";
  c.push_back({"study_bounds_outside_the_key_range",
               {{"st.yaml", study_head + "parameters:\n  - {name: scenario.fire.wind_speed_mps, bounds: [0, 40]}\n"}},
               kStudy, {"{d}/st.yaml:6", "parameters[0].bounds", "[0, 30]"}});
  c.push_back({"study_unknown_output", {{"st.yaml", "name: t\nmethod: oat\noutputs: [coverage]\n"}}, kStudy,
               {"{d}/st.yaml:3", "outputs[0]", "unknown output"}});
  c.push_back({"study_nan_bound", {{"st.yaml", study_head + "parameters:\n  - {name: gains.c5, bounds: [.nan, 1]}\n"}},
               kStudy, {"{d}/st.yaml:6", "parameters[0].bounds[0]"}});
  c.push_back({"study_sample_cannot_fly",
               {{"st.yaml", study_head + "dynamics: rigid-body\nparameters:\n  - {name: airframe.body.mass_kg, bounds: [1, 900]}\n"}},
               kStudy, {"{d}/st.yaml", "parameters", "cannot be flown"}});
  c.push_back({"study_option_for_another_method",
               {{"st.yaml", study_head + "parameters:\n  - {name: gains.c5, bounds: [0, 1]}\n"}},
               kStudy + " --points 4", {"command line", "--points", "applies to method oat"}});
  // Sizes that drive allocation (docs/sensitivity.md, "Limits"), every key in range.
  c.push_back({"study_too_many_points",
               {{"st.yaml", "name: t\nmethod: sobol\noutputs: [coverage_final]\nsobol: {base_samples: 1000000}\n"
                            "parameters:\n  - {name: gains.c5, bounds: [0, 1]}\n  - {name: gains.c2, bounds: [0, 1]}\n"
                            "  - {name: gains.c9, bounds: [0, 1]}\n"}},
               kStudy, {"{d}/st.yaml", "sobol.base_samples", "5000000 points", "at most 2000000"}});
  c.push_back({"study_too_many_runs",
               {{"st.yaml", "name: t\nmethod: oat\noutputs: [coverage_final]\nreplicates: 1000\noat: {points: 10000}\n"
                            "parameters:\n  - {name: gains.c5, bounds: [0, 1]}\n  - {name: gains.c2, bounds: [0, 1]}\n"}},
               kStudy, {"{d}/st.yaml", "key 'replicates'", "= 20000000 runs", "at most 10000000"}});
  c.push_back({"study_too_many_runs_by_option",
               {{"st.yaml", study_head + "parameters:\n  - {name: gains.c5, bounds: [0, 1]}\n"}},
               kStudy + " --trajectories 100000 --replicates 1000", {"{d}/st.yaml", "= 200000000 runs"}});
  // A list names one element; its index and bounds are checked like any key's (issue 22).
  c.push_back({"study_whole_list", {{"st.yaml", study_head + "parameters:\n  - {name: airframe.controller.rate_p, bounds: [1, 2]}\n"}},
               kStudy, {"{d}/st.yaml:6", "parameters[0].name", "is a list of 3 numbers",
                        "airframe.controller.rate_p[0] .. airframe.controller.rate_p[2]"}});
  c.push_back({"study_list_element_unquoted_in_flow_map",
               {{"st.yaml", study_head + "parameters:\n  - {name: airframe.controller.rate_p[0], bounds: [10, 40]}\n"}},
               kStudy, {"{d}/st.yaml:6", "malformed YAML", "quote it (\"airframe.controller.rate_p[0]\")"}});
  c.push_back({"study_list_index_out_of_range",
               {{"st.yaml", study_head + "parameters:\n  - {name: \"airframe.controller.rate_p[3]\", bounds: [1, 2]}\n"}},
               kStudy, {"{d}/st.yaml:6", "parameters[0].name", "airframe.controller.rate_p[3] names no element",
                        "airframe.controller.rate_p[2]"}});
  c.push_back({"study_list_index_malformed",
               {{"st.yaml", study_head + "parameters:\n  - {name: \"airframe.controller.rate_p[0][0]\", bounds: [1, 2]}\n"}},
               kStudy, {"{d}/st.yaml:6", "parameters[0].name", "names no element"}});
  c.push_back({"study_list_element_bounds_outside",
               {{"st.yaml", study_head + "parameters:\n  - {name: \"airframe.controller.rate_p[1]\", bounds: [0, 10]}\n"}},
               kStudy, {"{d}/st.yaml:6", "parameters[0].bounds", "airframe.controller.rate_p[1], [0.001, 200]"}});
  c.push_back({"study_index_on_a_number",
               {{"st.yaml", study_head + "parameters:\n  - {name: \"airframe.body.mass_kg[0]\", bounds: [1, 2]}\n"}},
               kStudy, {"{d}/st.yaml:6", "parameters[0].name", "one number, not a list"}});
  // Extreme bounds are taken on an "any finite" key (docs/sensitivity.md), not past a key's range.
  c.push_back({"study_huge_bounds_on_a_ranged_key",
               {{"st.yaml", study_head + "parameters:\n  - {name: scenario.fire.wind_speed_mps, bounds: [-1e308, 1e308]}\n"}},
               kStudy, {"{d}/st.yaml:6", "parameters[0].bounds", "[0, 30]"}});
  c.push_back({"study_bound_overflows_double",
               {{"st.yaml", study_head + "parameters:\n  - {name: scenario.fire.wind_direction_deg, bounds: [-1e309, 1e308]}\n"}},
               kStudy, {"{d}/st.yaml:6", "parameters[0].bounds[0]"}});
  c.push_back({"study_log_scale_from_zero",
               {{"st.yaml", study_head + "parameters:\n  - {name: scenario.fire.wind_direction_deg, bounds: [0, 1e308], scale: log}\n"}},
               kStudy, {"{d}/st.yaml:6", "parameters[0].bounds", "log scale needs bounds above 0"}});
  c.push_back({"study_resume_without_checkpoint",
               {{"st.yaml", study_head + "parameters:\n  - {name: gains.c5, bounds: [0, 1]}\n"}},
               kStudy + " --resume", {"{d}/out/checkpoint.txt", "no checkpoint"}});
}

// 10. Run directories for `firetrack replay` (the case's directory is the run directory).
void AddReplayCases(std::vector<BadInput>& c) {
  const std::string metrics_head = "{\"scenario\": \"train-1\", \"uav_count\": 1, ";
  const std::string metrics_tail =
      "\"dt_s\": 1, \"dynamics\": \"kinematic\", \"energy_model\": \"idealised\", \"coverage_final\": 1, "
      "\"coverage_mean\": 1, \"energy_remaining\": 1, \"collisions\": 0, \"crashed\": 0, "
      "\"per_uav\": [{\"energy_initial_j\": 1e5, \"crashed_step\": -1}]}";
  const std::string metrics = metrics_head + "\"steps\": 2, " + metrics_tail;
  const std::string header = "step,t_s,uav,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,energy_j,vx_sp_mps,vy_sp_mps,vz_sp_mps\n";
  const std::string row0 = "0,1,0,1000,1000,100,0,0,0,9e4,0,0,0\n";
  const std::string kReplay = "replay {d}";
  const std::string out = "{d}/out/replay.html";
  c.push_back({"replay_no_metrics", {}, kReplay, {"{d}/metrics.json", "cannot open"}, out});
  c.push_back({"replay_metrics_not_json", {{"metrics.json", "{\"scenario\": "}}, kReplay, {"{d}/metrics.json", "not valid JSON"}, out});
  c.push_back({"replay_metrics_missing_steps", {{"metrics.json", metrics_head + metrics_tail}}, kReplay,
               {"{d}/metrics.json", "key 'steps'", "missing"}, out});
  c.push_back({"replay_metrics_nan_like_steps", {{"metrics.json", metrics_head + "\"steps\": \"two\", " + metrics_tail}}, kReplay,
               {"{d}/metrics.json", "key 'steps'", "expected a number"}, out});
  // Found by fuzz_run: a number JSON can write but a double cannot hold.
  c.push_back({"replay_metrics_number_overflow", {{"metrics.json", metrics_head + "\"steps\": 2e400, " + metrics_tail}}, kReplay,
               {"{d}/metrics.json", "not valid JSON", "number overflow"}, out});
  c.push_back({"replay_metrics_unknown_field_mode", {{"metrics.json", metrics_head + "\"steps\": 2, \"field_mode\": \"wavy\", " + metrics_tail}},
               kReplay, {"{d}/metrics.json", "key 'field_mode'", "expected paper or smooth"}, out});
  c.push_back({"replay_no_trajectory", {{"metrics.json", metrics}}, kReplay, {"{d}/trajectory.csv", "cannot open"}, out});
  c.push_back({"replay_trajectory_column_missing", {{"metrics.json", metrics}, {"trajectory.csv", "step,uav,x_m\n"}}, kReplay,
               {"{d}/trajectory.csv:1", "key 'y_m'", "column missing"}, out});
  c.push_back({"replay_trajectory_bad_number",
               {{"metrics.json", metrics}, {"trajectory.csv", header + row0 + "1,2,0,10x0,1000,100,0,0,0,9e4,0,0,0\n"}}, kReplay,
               {"{d}/trajectory.csv:3", "key 'x_m'", "10x0"}, out});
  c.push_back({"replay_trajectory_nan_position",
               {{"metrics.json", metrics}, {"trajectory.csv", header + row0 + "1,2,0,nan,1000,100,0,0,0,9e4,0,0,0\n"}}, kReplay,
               {"{d}/trajectory.csv:3", "key 'x_m'", "finite"}, out});
  c.push_back({"replay_trajectory_too_few_rows", {{"metrics.json", metrics}, {"trajectory.csv", header + row0}}, kReplay,
               {"{d}/trajectory.csv", "1 rows", "need 2"}, out});
  c.push_back({"replay_trajectory_rows_out_of_order",
               {{"metrics.json", metrics}, {"trajectory.csv", header + row0 + row0}}, kReplay,
               {"{d}/trajectory.csv:3", "step-major"}, out});
  c.push_back({"replay_stride_zero", {{"metrics.json", metrics}}, kReplay + " --replay-stride 0", {"command line", "--replay-stride"}, out});
  // Sizes metrics.json claims are checked against the trajectory's lines before anything is
  // sized by them; a column named twice and a NaN power are the trajectory's faults.
  c.push_back({"replay_metrics_claims_a_million_steps",
               {{"metrics.json", metrics_head + "\"steps\": 1000000, " + metrics_tail}, {"trajectory.csv", header + row0 + row0}},
               kReplay, {"{d}/trajectory.csv", "at most 2 rows", "1000000 steps x 1 UAVs need 1000000"}, out});
  c.push_back({"replay_metrics_parse_error_has_a_line", {{"metrics.json", "{\n  \"steps\": 2,\n  \"uav_count\": \n}\n"}},
               kReplay, {"{d}/metrics.json:4", "not valid JSON", "syntax error"}, out});
  // Found by fuzz_run: a header with no newline and no rows (the row count read past the text).
  c.push_back({"replay_trajectory_header_without_newline", {{"metrics.json", metrics}, {"trajectory.csv", header.substr(0, header.size() - 1)}},
               kReplay, {"{d}/trajectory.csv", "at most 0 rows", "need 2"}, out});
  c.push_back({"replay_trajectory_column_twice",
               {{"metrics.json", metrics}, {"trajectory.csv", "step,uav,x_m,y_m,x_m\n"}}, kReplay,
               {"{d}/trajectory.csv:1", "key 'x_m'", "named twice", "columns 3 and 5"}, out});
  const std::string power_header = header.substr(0, header.size() - 1) + ",power_w\n";
  c.push_back({"replay_trajectory_nan_power",
               {{"metrics.json", metrics},
                {"trajectory.csv", power_header + "0,1,0,1000,1000,100,0,0,0,9e4,0,0,0,nan\n" +
                                       "1,2,0,1000,1000,100,0,0,0,9e4,0,0,0,100\n"}},
               kReplay, {"{d}/trajectory.csv:2", "key 'power_w'", "finite"}, out});
  // The optional keys and columns, where present, are checked like the others.
  c.push_back({"replay_metrics_fire_digest_not_a_string",
               {{"metrics.json", metrics_head + "\"steps\": 2, \"fire_digest\": 7, " + metrics_tail}}, kReplay,
               {"{d}/metrics.json", "key 'fire_digest'", "expected a string"}, out});
  c.push_back({"replay_metrics_fire_digest_malformed",
               {{"metrics.json", metrics_head + "\"steps\": 2, \"fire_digest\": \"fnv1a64:12AB\", " + metrics_tail}}, kReplay,
               {"{d}/metrics.json", "key 'fire_digest'", "16 lower-case hex digits", "fnv1a64:12AB"}, out});
  c.push_back({"replay_metrics_gains_file_not_a_string",
               {{"metrics.json", metrics_head + "\"steps\": 2, \"gains_file\": [], " + metrics_tail}}, kReplay,
               {"{d}/metrics.json", "key 'gains_file'", "expected a string"}, out});
  const std::string shaped_header = header.substr(0, header.size() - 1) + ",vx_shaped_mps,vz_shaped_mps\n";
  c.push_back({"replay_trajectory_shaped_columns_incomplete",
               {{"metrics.json", metrics}, {"trajectory.csv", shaped_header + "0,1,0,1000,1000,100,0,0,0,9e4,0,0,0,0,0\n"}},
               kReplay, {"{d}/trajectory.csv:1", "key 'vy_shaped_mps'", "column missing"}, out});
  const std::string shaped_all = header.substr(0, header.size() - 1) + ",vx_shaped_mps,vy_shaped_mps,vz_shaped_mps\n";
  c.push_back({"replay_trajectory_shaped_inf",
               {{"metrics.json", metrics},
                {"trajectory.csv", shaped_all + "0,1,0,1000,1000,100,0,0,0,9e4,0,0,0,0,inf,0\n" +
                                       "1,2,0,1000,1000,100,0,0,0,9e4,0,0,0,0,0,0\n"}},
               kReplay, {"{d}/trajectory.csv:2", "key 'vy_shaped_mps'", "finite"}, out});
  // A digest that is not the rebuilt fire's (train-1 over 2 steps): another scenario's run.
  c.push_back({"replay_fire_digest_of_another_fire",
               {{"metrics.json", metrics_head + "\"steps\": 2, \"fire_digest\": \"fnv1a64:0000000000000000\", " + metrics_tail},
                {"trajectory.csv", header + row0 + "1,2,0,1000,1000,100,0,0,0,9e4,0,0,0\n"}},
               kReplay, {"{d}/metrics.json", "key 'fire_digest'", "is fnv1a64:0000000000000000", "another scenario"}, out});
}

// Outputs that would replace an input or another output, or that the file system cannot hold
// (output/output_paths.hpp): refused before any work.
void AddOutputPathCases(std::vector<BadInput>& c) {
  const std::vector<std::pair<std::string, std::string>> run{{"metrics.json", "{}"}, {"trajectory.csv", "step\n"}};
  c.push_back({"replay_out_is_its_own_trajectory", run, "replay {d}", {"--out", "trajectory.csv", "which this command reads"},
               "{d}/trajectory.csv"});
  auto with_dir = run;
  with_dir.push_back({"page", "<dir>"});
  c.push_back({"replay_out_is_a_directory", with_dir, "replay {d}", {"--out", "is a directory"}, "{d}/page"});
  c.push_back({"replay_out_name_too_long", run, "replay {d}", {"--out", "a file name may have at most 255 bytes"},
               "{d}/new/" + std::string(300, 'r') + ".html"});
  c.push_back({"calibrate_out_and_report_one_file", {}, "calibrate --airframe paper-quad --report {d}/c/q.yaml",
               {"--out", "--report", "give two files"}, "{d}/c/q.yaml"});
  c.push_back({"calibrate_report_is_outs_directory", {}, "calibrate --airframe paper-quad --report {d}/c",
               {"--out", "lies inside --report's file"}, "{d}/c/q.yaml"});
  c.push_back({"calibrate_out_is_its_airframe",
               {{"a.yaml", firetrack::test::ReadAll(FIRETRACK_SOURCE_DIR "/models/airframes/paper-quad.yaml")}},
               "calibrate --airframe {d}/a.yaml", {"--out", "would overwrite --airframe"}, "{d}/a.yaml"});
  std::string deep = "{d}";
  for (int i = 0; i < 3000; ++i) deep += "/a";
  c.push_back({"simulate_out_path_too_long", {}, kSimGains.substr(0, kSimGains.find(" --gains")) + " --gains hand-tuned",
               {"--out", "a path may have at most 4095 bytes"}, deep});
  c.push_back({"evaluate_out_would_overwrite_the_gains", {{"out", "<dir>"}, {"out/evaluation.csv", kGains}},
               "evaluate --gains {d}/out/evaluation.csv --scenarios train-1 --steps 5", {"--out", "would overwrite --gains"},
               "{d}/out"});
}

// Messages: one line, bounded, an option named, no library text.
void AddMessageCases(std::vector<BadInput>& c) {
  // Options that would do nothing in the run asked for: refused, not ignored.
  c.push_back({"replay_stride_without_a_replay", {}, "simulate --scenario train-1 --gains hand-tuned --no-replay --replay-stride 3",
               {"command line", "--no-replay excludes --replay-stride"}});
  c.push_back({"physics_hz_on_a_kinematic_run", {}, "evaluate --gains hand-tuned --scenarios train-1 --physics-hz 800",
               {"command line", "--physics-hz", "a kinematic run has none"}});
  c.push_back({"scenario_option_empty", {}, "simulate --scenario '' --gains hand-tuned", {"command line", "--scenario", "must not be empty"}});
  c.push_back({"gains_option_empty", {}, "evaluate --gains '' --scenarios train-1", {"command line", "--gains", "must not be empty"}});
  c.push_back({"scenario_path_with_a_newline", {}, "simulate --scenario '{d}/a\nb.yaml' --gains hand-tuned",
               {"a\\x0Ab.yaml", "cannot open"}});
  c.push_back({"scenarios_list_with_an_empty_entry", {}, "evaluate --gains hand-tuned --scenarios train-1,,train-2",
               {"command line", "--scenarios", "entry 2", "is empty"}});
  c.push_back({"scenarios_list_with_a_trailing_comma", {}, "evaluate --gains hand-tuned --scenarios train-1,",
               {"--scenarios", "entry 2", "is empty"}});
  c.push_back({"scenario_value_of_200_kb", {{"s.yaml", "name: t\nfire:\n  wind_speed_mps: " + std::string(200000, '9') + "x\n"}},
               kSim, {"{d}/s.yaml:3", "fire.wind_speed_mps", "capped at 1024 bytes"}});
  c.push_back({"scenario_name_of_100_kb", {}, "simulate --gains hand-tuned --scenario " + std::string(100000, 's'),
               {"(100000 bytes) ...sss", "no such file"}});
}

// 11. The wind of rigid-body UAVs (docs/model.md "Wind"; issue 24): negative or non-finite
// intensities, unknown level names, gusts with no length, shear without a reference height.
// Nested sections name their whole key path.
void AddWindCases(std::vector<BadInput>& c) {
  // rigid_body.SECTION with LINES below it (line 4 is the first).
  const auto in = [](const std::string& section, const std::string& lines) {
    return std::pair<std::string, std::string>{"s.yaml", "name: tiny\nrigid_body:\n  " + section + ":\n" + lines};
  };
  const std::string t = "rigid_body.turbulence.";
  c.push_back({"turbulence_w20_negative", {in("turbulence", "    w20_mps: -1\n")}, kSim,
               {"{d}/s.yaml:4", t + "w20_mps", "[0, 100]", "got -1"}});
  c.push_back({"turbulence_w20_nan", {in("turbulence", "    w20_mps: .nan\n")}, kSim, {"{d}/s.yaml:4", t + "w20_mps", "finite"}});
  c.push_back({"turbulence_w20_huge", {in("turbulence", "    w20_mps: 1e9\n")}, kSim, {"{d}/s.yaml:4", t + "w20_mps", "[0, 100]"}});
  c.push_back({"turbulence_level_unknown", {in("turbulence", "    level: extreme\n")}, kSim,
               {"{d}/s.yaml:4", t + "level", "off, light, moderate, severe", "got 'extreme'"}});
  c.push_back({"turbulence_level_and_w20", {in("turbulence", "    level: light\n    w20_mps: 5\n")}, kSim,
               {"{d}/s.yaml:5", t + "w20_mps", t + "level", "not both"}});
  c.push_back({"turbulence_unknown_key", {in("turbulence", "    sigma_mps: 1\n")}, kSim,
               {"{d}/s.yaml:4", t + "sigma_mps", "unknown key", "level, w20_mps"}});
  c.push_back({"turbulence_not_a_map", {{"s.yaml", "name: tiny\nrigid_body:\n  turbulence: moderate\n"}}, kSim,
               {"{d}/s.yaml:3", "rigid_body.turbulence", "map"}});
  const std::string g = "rigid_body.gusts[0].";
  c.push_back({"gust_length_zero", {in("gusts", "    - {start_s: 10, length_m: 0, amplitude_mps: [1, 0, 0]}\n")}, kSim,
               {"{d}/s.yaml:4", g + "length_m", "(0, 100000]", "got 0"}});
  c.push_back({"gust_length_negative", {in("gusts", "    - {start_s: 10, length_m: -5, amplitude_mps: [1, 0, 0]}\n")}, kSim,
               {"{d}/s.yaml:4", g + "length_m", "(0, 100000]", "got -5"}});
  c.push_back({"gust_missing_start", {in("gusts", "    - {length_m: 50, amplitude_mps: [1, 0, 0]}\n")}, kSim,
               {"{d}/s.yaml:4", g + "start_s", "missing required key"}});
  c.push_back({"gust_amplitude_of_two", {in("gusts", "    - {start_s: 10, amplitude_mps: [1, 0]}\n")}, kSim,
               {"{d}/s.yaml:4", g + "amplitude_mps", "3 numbers"}});
  c.push_back({"gust_unknown_key", {in("gusts", "    - {start_s: 10, amplitude_mps: [1, 0, 0], width_m: 3}\n")}, kSim,
               {"{d}/s.yaml:4", g + "width_m", "unknown key", "start_s, length_m, amplitude_mps, direction_deg"}});
  c.push_back({"second_gust_length_zero",
               {in("gusts", "    - start_s: 1\n      amplitude_mps: [1, 0, 0]\n    - start_s: 2\n      length_m: 0\n"
                            "      amplitude_mps: [1, 0, 0]\n")},
               kSim, {"{d}/s.yaml:7", "rigid_body.gusts[1].length_m", "got 0"}});
  c.push_back({"gust_amplitude_nan", {in("gusts", "    - {start_s: 10, amplitude_mps: [1, .nan, 0]}\n")}, kSim,
               {"{d}/s.yaml:4", g + "amplitude_mps[1]", "finite"}});
  const std::string sh = "rigid_body.shear.";
  c.push_back({"shear_power_without_reference_height", {in("shear", "    law: power\n")}, kSim,
               {"{d}/s.yaml:4", sh + "law", "needs " + sh + "reference_height_m"}});
  c.push_back({"shear_log_roughness_at_reference_height",
               {in("shear", "    law: log\n    reference_height_m: 5\n    roughness_length_m: 5\n")}, kSim,
               {"{d}/s.yaml:6", sh + "roughness_length_m", "below " + sh + "reference_height_m = 5", "got 5"}});
  c.push_back({"shear_log_reference_below_default_roughness", {in("shear", "    law: log\n    reference_height_m: 0.04\n")},
               kSim, {"{d}/s.yaml:5", sh + "reference_height_m", "got 0.0457"}});
  c.push_back({"shear_law_unknown", {in("shear", "    law: cubic\n")}, kSim, {"{d}/s.yaml:4", sh + "law", "none, power, log"}});
  c.push_back({"wind_sample_hz_zero", {ScenarioWith("rigid_body", "wind_sample_hz: 0")}, kSim,
               {"{d}/s.yaml:3", "rigid_body.wind_sample_hz", "[1, 10000]", "got 0"}});
}

// The FARSITE-grade fire's inputs (docs/landscapes.md): a 4 x 4 grid of 500 m cells over the
// default AOI, `hole` no data in the cell holding (1250, 1250) m.
std::string Grid(const std::string& value, bool hole = false, const std::string& cell = "500") {
  std::string text = "ncols 4\nnrows 4\nxllcorner 0\nyllcorner 0\ncellsize " + cell + "\nNODATA_value -9999\n";
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) {
      text += (hole && row == 1 && col == 2) ? "-9999" : value;
      text += col < 3 ? " " : "\n";
    }
  }
  return text;
}
void AddFarsiteCases(std::vector<BadInput>& c) {
  const std::string s = "name: tiny\nsteps: 20\nfire:\n  model: farsite\n  landscape: {elevation: z.asc, fuel: f.asc}\n";
  const std::pair<std::string, std::string> z{"z.asc", Grid("700")};
  c.push_back({"farsite_unknown_fuel_number", {{"s.yaml", s}, z, {"f.asc", Grid("7777")}}, kSim,
               {"{d}/f.asc", "fire.landscape.fuel", "fuel model number 7777", "not in the fuel catalogue 'standard'"}});
  c.push_back({"farsite_fuel_grid_of_another_extent", {{"s.yaml", s}, z, {"f.asc", Grid("102", false, "400")}}, kSim,
               {"{d}/f.asc", "fire.landscape.fuel", "its grid (4 x 4 cells of 400 m"}});
  c.push_back({"farsite_no_data_under_the_ignition",
               {{"s.yaml", s + "  ignition_center_m: [1250, 1250]\n"}, z, {"f.asc", Grid("102", true)}}, kSim,
               {"{d}/s.yaml:6", "fire.ignition_center_m", "{d}/f.asc with no data"}});
  c.push_back({"farsite_crs_in_degrees",
               {{"s.yaml", s}, z, {"z.prj", "GEOGCS[\"WGS 84\",DATUM[\"WGS_1984\",SPHEROID[\"WGS 84\",6378137,298.257223563]],"
                                            "PRIMEM[\"Greenwich\",0],UNIT[\"degree\",0.0174532925199433]]"},
                {"f.asc", Grid("102")}},
               kSim, {"{d}/z.asc", "fire.landscape.elevation", "geographic (degrees)"}});
  c.push_back({"farsite_moisture_out_of_range", {{"s.yaml", s + "  moisture: {dead_1h_pct: 0.5}\n"}, z, {"f.asc", Grid("102")}},
               kSim, {"{d}/s.yaml:6", "fire.moisture.dead_1h_pct", "[1, 60]", "got 0.5"}});
  c.push_back({"farsite_ignition_outside_the_landscape",
               {{"s.yaml", s + "  ignitions:\n    - {x_m: 1000, y_m: 2500}\n"}, z, {"f.asc", Grid("102")}}, kSim,
               {"{d}/s.yaml:7", "fire.ignitions[0]", "outside the AOI"}});
  c.push_back({"farsite_perimeter_resolution_below_twice_the_distance",
               {{"s.yaml", s + "  distance_resolution_m: 10\n"}, z, {"f.asc", Grid("102")}}, kSim,
               {"{d}/s.yaml", "fire.perimeter_resolution_m", "at least twice fire.distance_resolution_m", "got 10 and 10"}});
  c.push_back({"farsite_raster_missing", {{"s.yaml", s}, z}, kSim,
               {"{d}/s.yaml:5", "fire.landscape.fuel", "no such raster file: {d}/f.asc"}});
  // The wind rasters (docs/landscapes.md "Wind rasters"): w.asc the speed, a.asc the direction.
  const std::string w = "name: tiny\nsteps: 20\nfire:\n  model: farsite\n"
                        "  landscape: {elevation: z.asc, fuel: f.asc, wind_speed: w.asc, wind_direction: a.asc}\n";
  const std::pair<std::string, std::string> f{"f.asc", Grid("102")}, a{"a.asc", Grid("225")};
  c.push_back({"farsite_wind_speed_without_direction",
               {{"s.yaml", "name: tiny\nsteps: 20\nfire:\n  model: farsite\n"
                           "  landscape: {elevation: z.asc, fuel: f.asc, wind_speed: w.asc}\n"},
                z, f, {"w.asc", Grid("5")}},
               kSim, {"{d}/s.yaml:5", "fire.landscape.wind_speed", "needs fire.landscape.wind_direction", "both or neither"}});
  c.push_back({"farsite_wind_direction_file_missing", {{"s.yaml", w}, z, f, {"w.asc", Grid("5")}}, kSim,
               {"{d}/s.yaml:5", "fire.landscape.wind_direction", "no such raster file: {d}/a.asc"}});
  c.push_back({"farsite_wind_grid_short_of_the_landscape", {{"s.yaml", w}, z, f, {"w.asc", Grid("5", false, "250")},
                                                         {"a.asc", Grid("225", false, "250")}},
               kSim, {"{d}/w.asc", "fire.landscape.wind_speed", "does not cover the landscape"}});
  c.push_back({"farsite_wind_crs_in_degrees",
               {{"s.yaml", w}, z, f, {"w.asc", Grid("5")}, a,
                {"w.prj", "GEOGCS[\"WGS 84\",DATUM[\"WGS_1984\",SPHEROID[\"WGS 84\",6378137,298.257223563]],"
                          "PRIMEM[\"Greenwich\",0],UNIT[\"degree\",0.0174532925199433]]"}},
               kSim, {"{d}/w.asc", "fire.landscape.wind_speed", "geographic (degrees)"}});
  c.push_back({"farsite_wind_speed_out_of_range", {{"s.yaml", w}, z, f, {"w.asc", Grid("31")}, a}, kSim,
               {"{d}/w.asc", "fire.landscape.wind_speed", "wind speed 31 m/s", "outside [0, 30] m/s"}});
  c.push_back({"farsite_wind_no_data_under_the_landscape", {{"s.yaml", w}, z, f, {"w.asc", Grid("5")}, {"a.asc", Grid("225", true)}},
               kSim, {"{d}/a.asc", "fire.landscape.wind_direction", "no data under the landscape cell at (1250, 1250) m"}});
  c.push_back({"farsite_wind_raster_with_a_schedule",
               {{"s.yaml", w + "  wind_schedule:\n    - {start_s: 60, speed_mps: 3, direction_deg: 0}\n"}, z, f,
                {"w.asc", Grid("5")}, a},
               kSim, {"{d}/s.yaml:7", "fire.wind_schedule", "cannot be combined with the wind rasters"}});
}

std::vector<BadInput> Cases() {
  std::vector<BadInput> c;
  AddFarsiteCases(c);
  AddFileCases(c);
  AddNumberCases(c);
  AddCommandLineCases(c);
  AddLocationCases(c);
  AddStudyCases(c);
  AddReplayCases(c);
  AddOutputPathCases(c);
  AddMessageCases(c);
  AddWindCases(c);
  return c;
}

class BadInputTableTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTableTest, ExitsTwoNamingFileLineAndKeyAndLeavesNothingAtOut) {
  const firetrack::test::TempDir temp;
  const std::string d = temp.path().string();
  const BadInput& c = GetParam();
  for (const auto& [name, content] : c.files) {
    const fs::path path = temp.path() / name;
    if (content == "<fifo>") {
      ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
    } else if (content == "<dir>") {
      fs::create_directories(path);
    } else if (content == "<17MiB>") {
      firetrack::test::WriteFile(path, "name: big\n# " + std::string(17u << 20, 'x') + "\n");
    } else {
      firetrack::test::WriteFile(path, Expand(content, d));
    }
  }
  const std::string out = Expand(c.out, d);
  std::string args = Expand(c.args, d);
  if (!out.empty()) args += " --out '" + out + "'";
  const firetrack::test::RunOutcome o = firetrack::test::RunFiretrack(args, temp.path() / "log.txt");
  EXPECT_EQ(o.exit_code, 2) << args << "\n" << o.output;
  for (const std::string& m : c.mentions) {
    EXPECT_NE(o.output.find(Expand(m, d)), std::string::npos) << "'" << Expand(m, d) << "' not in: " << o.output;
  }
  // One message, on one line, and no C++ internals.
  EXPECT_EQ(o.output.find("firetrack: error: "), 0u) << o.output;
  EXPECT_EQ(std::count(o.output.begin(), o.output.end(), '\n'), 1) << o.output;
  EXPECT_LE(o.output.size(), 4200u) << "a bounded message";
  for (const char* internal : {"std::", "vector::", "bad_alloc", "basic_string", "yaml-cpp", "TBB"}) {
    EXPECT_EQ(o.output.find(internal), std::string::npos) << internal << " in: " << o.output;
  }
  // Nothing at --out: no directory (unless it was there before), no staging directory.
  const bool existed = std::any_of(c.files.begin(), c.files.end(), [&](const auto& f) { return Expand("{d}/" + f.first, d) == out; });
  if (!out.empty() && !existed) {
    std::error_code ec;  // a path past PATH_MAX is no file (ENAMETOOLONG), not an exception
    EXPECT_FALSE(fs::exists(out, ec)) << out;
  }
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(temp.path())) {
    EXPECT_EQ(e.path().filename().string().find("staging"), std::string::npos) << e.path();
    EXPECT_EQ(e.path().filename().string().find("probe"), std::string::npos) << e.path();
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInputTableTest, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

TEST(BadInputTableSizeTest, TheTableHoldsAtLeastEightyCases) { EXPECT_GE(Cases().size(), 80u); }

}  // namespace
