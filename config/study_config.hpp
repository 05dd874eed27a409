#pragma once
// A sensitivity study file's content (models/studies/*.yaml, docs/design.md section 17): the
// method and its settings, the base point every sample starts from, the outputs, and the
// parameters varied with their bounds and scales. Plain data; keys, units and ranges:
// config::StudySchema (docs/configuration.md, "Study files"); read by config::ReadStudy.

#include <cstdint>
#include <string>
#include <vector>

#include "sensitivity/bootstrap.hpp"
#include "sensitivity/factor.hpp"
#include "sensitivity/morris.hpp"
#include "sensitivity/oat.hpp"
#include "sensitivity/sobol.hpp"
#include "sim/model_kinds.hpp"

namespace firetrack::config {

enum class StudyMethod { kMorris, kSobol, kOat };
enum class StudyModel { kSimulation, kIshigami };

inline constexpr const char* StudyMethodName(StudyMethod m) {
  return m == StudyMethod::kMorris ? "morris" : m == StudyMethod::kSobol ? "sobol" : "oat";
}

/// One varied parameter: its path and bounds (sensitivity::Factor) and where the file gave it.
struct StudyParameter {
  sensitivity::Factor factor;
  int line = 0;          // 1-based line of its entry in the study file
  bool integer = false;  // the key takes integers (OAT only; its values are rounded)
};

struct StudyConfig {
  std::string name = "study";        // label for reports, non-empty
  std::string source = "";           // the file it was read from (messages; not a key)
  StudyMethod method = StudyMethod::kMorris;
  StudyModel model = StudyModel::kSimulation;
  // The base point.
  std::vector<std::string> scenarios{"train-1"};  // names or files, 1 to 100
  std::string gains = "paper-balanced";           // name or file
  std::string airframe = "";                      // name or file; "": each scenario's rigid_body.airframe
  int uav_count = 0;                              // UAVs per run, [0, 200]; 0: each scenario's
  int steps = 0;                                  // steps per run, [0, 1e6]; 0: each scenario's
  std::vector<sim::Dynamics> dynamics{sim::Dynamics::kKinematic};  // 1 or 2 distinct models
  sim::EnergyModel energy = sim::EnergyModel::kIdealised;          // for the rigid-body runs
  enum class FieldMode { kScenario, kPaper, kSmooth };
  FieldMode field_mode = FieldMode::kScenario;    // every run's control.field_mode: each scenario's, or this
  std::vector<std::string> outputs;               // metric names (sim::StudyMetricNames), >= 1
  int replicates = 1;                             // runs per scenario and point, [1, 1000]
  std::uint64_t seed = 1;                         // draws the Morris trajectories and the bootstraps
  sensitivity::MorrisSettings morris;
  sensitivity::SobolSettings sobol;
  bool sobol_second_order = false;                // second-order indices: not computed (must be false)
  sensitivity::OatSettings oat;
  sensitivity::BootstrapSettings bootstrap;
  std::vector<StudyParameter> parameters;         // 1 to 100, distinct names
};

}  // namespace firetrack::config
