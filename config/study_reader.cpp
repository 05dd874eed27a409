// Study files (models/studies/, docs/design.md section 17): config::StudySchema read key by key; the
// scenarios, gains and airframe a study names are read too, and every parameter is checked
// against its key's range, so a bad study is refused before any run.

#include <algorithm>
#include <stdexcept>

#include "config/config_reader.hpp"
#include "config/study_schema.hpp"
#include "config/yaml_reader.hpp"
#include "sim/study.hpp"

namespace firetrack::config {
namespace {

using detail::Value;

constexpr std::size_t kMaxScenarios = 100;
constexpr std::size_t kMaxOutputs = 50;
constexpr std::size_t kMaxParameters = 100;
constexpr std::size_t kBoundCount = 2;
constexpr const char* kIshigamiOutput = "y";

void ReadScenarios(const Value& list, StudyConfig& s) {
  s.scenarios.clear();
  for (const Value& item : list.AsList(1, kMaxScenarios)) {
    std::string name = item.AsString();
    detail::ReadReferenced(item, name, "scenario", [](const std::string& n) { ReadScenario(n); });
    s.scenarios.push_back(std::move(name));
  }
}

sim::Dynamics ReadDynamicsName(const Value& v) {
  const std::vector<std::string> names{sim::DynamicsName(sim::Dynamics::kKinematic),
                                       sim::DynamicsName(sim::Dynamics::kRigidBody)};
  return static_cast<sim::Dynamics>(v.AsChoice(names));
}

void ReadDynamics(const Value& v, StudyConfig& s) {
  s.dynamics.clear();
  if (!v.node().IsSequence()) {
    s.dynamics.push_back(ReadDynamicsName(v));
    return;
  }
  for (const Value& item : v.AsList(1, 2)) {
    const sim::Dynamics d = ReadDynamicsName(item);
    if (std::find(s.dynamics.begin(), s.dynamics.end(), d) != s.dynamics.end()) item.Fail("listed twice");
    s.dynamics.push_back(d);
  }
}

void ReadOutputs(const Value& list, StudyConfig& s) {
  s.outputs.clear();
  const std::vector<std::string>& known = sim::StudyMetricNames();
  for (const Value& item : list.AsList(1, kMaxOutputs)) {
    std::string name = item.AsString();
    for (const sim::RenamedStudyOutput& r : sim::RenamedStudyOutputs()) {
      if (name == r.former) item.Fail("output '" + name + "' is now '" + r.now + "' (" + r.why + ")");
    }
    if (name != kIshigamiOutput && std::find(known.begin(), known.end(), name) == known.end()) {
      item.Fail("unknown output '" + name + "'; outputs: " + detail::Join(known) + " (model ishigami: y)");
    }
    if (std::find(s.outputs.begin(), s.outputs.end(), name) != s.outputs.end()) item.Fail("listed twice");
    s.outputs.push_back(std::move(name));
  }
}

StudyParameter ReadParameter(const Value& item) {
  detail::MapReader m(item);
  StudyParameter p;
  p.line = item.line();
  const detail::Given name = m.Get("name", detail::Presence::kRequired);
  const detail::Given bounds = m.Get("bounds", detail::Presence::kRequired);
  const detail::Given scale = m.Get("scale");
  m.Finish();
  p.factor.name = name->AsString();
  const std::vector<double> b = bounds->AsNumbers(kBoundCount, core::kAnyFinite);
  p.factor.lo = b[0];
  p.factor.hi = b[1];
  if (scale) p.factor.scale = scale->AsChoice({"linear", "log"}) == 0 ? sensitivity::Scale::kLinear : sensitivity::Scale::kLog;
  if (!(p.factor.lo < p.factor.hi)) bounds->Fail("bounds must be [lo, hi] with lo < hi");
  if (p.factor.scale == sensitivity::Scale::kLog && !(p.factor.lo > 0.0)) {
    bounds->Fail("a log scale needs bounds above 0, got lo = " + core::FormatNumber(p.factor.lo));
  }
  if (const std::string problem = StudyParameterProblem(p.factor, p.integer); !problem.empty()) {
    (problem.find("bounds") == 0 ? *bounds : *name).Fail(problem);
  }
  return p;
}

void ReadParameters(const Value& list, StudyConfig& s) {
  s.parameters.clear();
  for (const Value& item : list.AsList(1, kMaxParameters)) {
    StudyParameter p = ReadParameter(item);
    for (const StudyParameter& other : s.parameters) {
      if (other.factor.name == p.factor.name) item.Fail("parameter " + p.factor.name + " is listed twice");
    }
    s.parameters.push_back(std::move(p));
  }
}

// The gains and airframe files the study names, read now (a bad one is bad input).
void ReadNamedModels(const Value& root, const StudyConfig& s) {
  if (s.model != StudyModel::kSimulation) return;
  const auto referenced = [&](const char* key, const std::string& name, const std::string& kind, auto read) {
    const YAML::Node node = root.node()[key];
    const Value at(&root.file(), node ? node : root.node(), node ? key : "", root.line());
    detail::ReadReferenced(at, name, kind, read);
  };
  referenced("gains", s.gains, "gains file", [](const std::string& n) { ReadGains(n); });
  if (!s.airframe.empty()) referenced("airframe", s.airframe, "airframe", [](const std::string& n) { ReadAirframe(n); });
}

}  // namespace

StudyConfig ParseStudy(const std::string& yaml_text, const std::string& file) {
  return detail::GuardYaml(file, [&] {
    const Value root = detail::LoadRoot(yaml_text, &file);
    StudyConfig s;
    s.source = file;
    using Reader = detail::CustomReader<StudyConfig>;
    const std::vector<Reader> custom{{"scenarios", ReadScenarios},
                                     {"dynamics", ReadDynamics},
                                     {"outputs", ReadOutputs},
                                     {"parameters", ReadParameters}};
    detail::ReadSchema(root, StudySchema(), s, custom);
    ReadNamedModels(root, s);
    return s;
  });
}

StudyConfig ReadStudy(const std::string& name_or_path) {
  const detail::ModelText model = detail::Resolve(name_or_path, detail::kStudyDir, "study");
  return ParseStudy(model.text, model.label);
}

}  // namespace firetrack::config
