// Scenario files (models/scenarios/): sim::ScenarioSchema read key by key.

#include "config/config_reader.hpp"
#include "config/yaml_reader.hpp"

namespace firetrack::config {
namespace {

using detail::Value;

constexpr std::size_t kMaxSources = 10000;  // explicit heat sources
constexpr std::size_t kMaxGusts = 1000;

/// A list of min_size to max_size maps, each of `table`'s keys.
template <class T>
std::vector<T> ReadMaps(const Value& list, const core::ParamTable<T>& table, std::size_t min_size,
                        std::size_t max_size) {
  std::vector<T> out;
  for (const Value& item : list.AsList(min_size, max_size)) {
    detail::MapReader m(item);
    detail::GivenKeys unused;
    T element;
    detail::ReadEntries(m, table, "", element, unused);
    m.Finish();
    out.push_back(element);
  }
  return out;
}

/// fire.sources: 1 to 10000 maps of fire::HeatSourceParamTable's keys.
void ReadSources(const Value& list, sim::Scenario& s) {
  s.fire.sources = ReadMaps(list, fire::HeatSourceParamTable(), 1, kMaxSources);
}

/// rigid_body.gusts: 0 to 1000 maps of wind::GustParamTable's keys.
void ReadGusts(const Value& list, sim::Scenario& s) {
  s.rigid_body.gusts = ReadMaps(list, wind::GustParamTable(), 0, kMaxGusts);
}

}  // namespace

sim::Scenario ParseScenario(const std::string& yaml_text, const std::string& file) {
  return detail::GuardYaml(file, [&] {
    const Value root = detail::LoadRoot(yaml_text, &file);
    sim::Scenario s;
    s.source = file;
    detail::ReadSchema(root, sim::ScenarioSchema(), s, {{"fire.sources", ReadSources}, {"rigid_body.gusts", ReadGusts}});
    // The airframe it names is read now, in a kinematic run too (a bad one is bad input).
    const YAML::Node rigid_body = root.node()["rigid_body"];
    if (rigid_body && rigid_body.IsMap() && rigid_body["airframe"]) {
      const Value at(&file, rigid_body["airframe"], "rigid_body.airframe", root.line());
      detail::ReadReferenced(at, s.rigid_body.airframe, "airframe", [](const std::string& name) { ReadAirframe(name); });
    }
    return s;
  });
}

sim::Scenario ReadScenario(const std::string& name_or_path) {
  const detail::ModelText model = detail::Resolve(name_or_path, detail::kScenarioDir, "scenario");
  return ParseScenario(model.text, model.label);
}

}  // namespace firetrack::config
