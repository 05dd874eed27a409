// Gains files (models/gains/) and experiment files (models/experiments/): core::GainsParamTable
// and config::ExperimentSchema (config/experiment_schema.hpp) read key by key.

#include "core/param_table.hpp"
#include "config/config_reader.hpp"
#include "config/experiment_schema.hpp"
#include "config/yaml_reader.hpp"

namespace firetrack::config {
namespace {

using detail::Value;

/// A list of names or files of models, each of which must read with `read`.
template <class Read>
void ReadModelList(const Value& list, std::vector<std::string>& out, std::size_t min_size, const std::string& kind,
                   Read read) {
  out.clear();
  for (const Value& item : list.AsList(min_size, detail::kMaxListEntries)) {
    std::string name = item.AsString();
    detail::ReadReferenced(item, name, kind, read);
    out.push_back(std::move(name));
  }
}

constexpr std::size_t kMaxFieldScales = 16;  // optimizer.initial_field_scales entries
constexpr double kMaxFieldScale = 100.0;       // and the largest scale

void ReadScenarioFile(const std::string& name) { ReadScenario(name); }
void ReadGainsFile(const std::string& name) { ReadGains(name); }

}  // namespace

core::Gains ParseGains(const std::string& yaml_text, const std::string& file) {
  return detail::GuardYaml(file, [&] {
    const Value root = detail::LoadRoot(yaml_text, &file);
    core::Gains gains;
    detail::ReadSchema(root, core::GainsParamTable(), gains);
    return gains;
  });
}

core::Gains ReadGains(const std::string& name_or_path) {
  const detail::ModelText model = detail::Resolve(name_or_path, detail::kGainsDir, "gains");
  return ParseGains(model.text, model.label);
}

ExperimentConfig ParseExperiment(const std::string& yaml_text, const std::string& file) {
  return detail::GuardYaml(file, [&] {
    const Value root = detail::LoadRoot(yaml_text, &file);
    ExperimentConfig e;
    using Reader = detail::CustomReader<ExperimentConfig>;
    // Each scenario and gains file named is read here, so a bad one is refused before any run.
    const std::vector<Reader> lists{
        {"train_scenarios",
         [](const Value& v, ExperimentConfig& x) { ReadModelList(v, x.train_scenarios, 1, "scenario", ReadScenarioFile); }},
        {"test_scenarios",
         [](const Value& v, ExperimentConfig& x) { ReadModelList(v, x.test_scenarios, 0, "scenario", ReadScenarioFile); }},
        {"transfer_scenarios",
         [](const Value& v, ExperimentConfig& x) { ReadModelList(v, x.transfer_scenarios, 0, "scenario", ReadScenarioFile); }},
        {"optimizer.initial_gains",
         [](const Value& v, ExperimentConfig& x) { ReadModelList(v, x.optimizer.initial_gains, 0, "gains file", ReadGainsFile); }},
        {"optimizer.initial_field_scales",
         [](const Value& v, ExperimentConfig& x) {
           x.optimizer.initial_field_scales.clear();
           for (const Value& item : v.AsList(0, kMaxFieldScales)) {
             x.optimizer.initial_field_scales.push_back(item.AsNumber(core::OpenClosed(0.0, kMaxFieldScale)));
           }
         }},
    };
    detail::ReadSchema(root, ExperimentSchema(), e, lists);
    return e;
  });
}

ExperimentConfig ReadExperiment(const std::string& name_or_path) {
  const detail::ModelText model = detail::Resolve(name_or_path, detail::kExperimentDir, "experiment");
  return ParseExperiment(model.text, model.label);
}

}  // namespace firetrack::config
