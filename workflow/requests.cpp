#include "workflow/requests.hpp"

#include <stdexcept>
#include <string>

#include "config/experiment_schema.hpp"
#include "config/study_schema.hpp"
#include "sim/scenario.hpp"

namespace firetrack::workflow {

namespace {

template <class S>
core::Range RangeIn(const core::ParamTable<S>& table, std::string_view path) {
  const auto* entry = table.Find(path);
  if (entry == nullptr) throw std::logic_error("KeyRange: no key " + std::string(path));
  return entry->range;
}

}  // namespace

core::Range KeyRange(KeyFile file, std::string_view path) {
  switch (file) {
    case KeyFile::kScenario: return RangeIn(sim::ScenarioSchema(), path);
    case KeyFile::kExperiment: return RangeIn(config::ExperimentSchema(), path);
    case KeyFile::kStudy: return RangeIn(config::StudySchema(), path);
  }
  throw std::logic_error("KeyRange: unknown file");
}

}  // namespace firetrack::workflow
