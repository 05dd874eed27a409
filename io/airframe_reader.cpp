// Airframe files (models/airframes/): sim::AirframeSchema read key by key.

#include <algorithm>
#include <array>

#include "io/config_reader.hpp"
#include "io/yaml_reader.hpp"
#include "sim/steady_flight.hpp"

namespace firetrack::io {
namespace {

using detail::Value;

/// battery.ocv_curve: 2 to 1000 pairs [soc, cell_v], soc in [0, 1], cell_v in [0.1, 10].
void ReadOcvCurve(const Value& list, sim::Airframe& a) {
  a.battery.ocv_curve.clear();
  for (const Value& point : list.AsList(2, detail::kMaxListEntries)) {
    const std::vector<double> row = point.AsNumbers(2, core::kAnyFinite);
    if (!core::Closed(0, 1).Contains(row[0])) point.Fail("soc must be in [0, 1], got " + core::FormatNumber(row[0]));
    if (!core::Closed(0.1, 10).Contains(row[1])) {
      point.Fail("cell_v must be in [0.1, 10], got " + core::FormatNumber(row[1]));
    }
    a.battery.ocv_curve.push_back({row[0], row[1]});
  }
}

/// calibration.free: distinct paths of real-valued airframe keys, at most one per regime.
void ReadFreeParameters(const Value& list, sim::Airframe& a) {
  std::vector<std::string>& free = a.calibration.free;
  free.clear();
  for (const Value& item : list.AsList(0, sim::kCalibrationRegimes)) {
    std::string name = item.AsString();
    if (const std::string problem = sim::CalibrationParameterProblem(name); !problem.empty()) item.Fail(problem);
    if (std::find(free.begin(), free.end(), name) != free.end()) item.Fail("'" + name + "' is listed twice");
    free.push_back(std::move(name));
  }
}

}  // namespace

sim::Airframe ParseAirframe(const std::string& yaml_text, const std::string& file) {
  const Value root = detail::LoadRoot(yaml_text, &file);
  sim::Airframe a;
  a.source = file;
  detail::ReadSchema(root, sim::AirframeSchema(), a,
                     {{"battery.ocv_curve", ReadOcvCurve}, {"calibration.free", ReadFreeParameters}});
  return a;
}

AirframeSource ReadAirframeSource(const std::string& name_or_path) {
  detail::ModelText model = detail::Resolve(name_or_path, detail::kAirframeDir, "airframe");
  return {std::move(model.text), std::move(model.label)};
}

sim::Airframe ReadAirframe(const std::string& name_or_path) {
  const detail::ModelText model = detail::Resolve(name_or_path, detail::kAirframeDir, "airframe");
  return ParseAirframe(model.text, model.label);
}

}  // namespace firetrack::io
