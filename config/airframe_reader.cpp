// Airframe files (models/airframes/): sim::AirframeSchema read key by key.

#include <algorithm>
#include <array>

#include "config/config_reader.hpp"
#include "config/yaml_reader.hpp"
#include "sim/steady_flight.hpp"

namespace firetrack::config {
namespace {

using detail::Value;

/// battery.ocv_curve: 2 to 1000 pairs [soc, cell_v], soc in [0, 1], cell_v in [0.1, 10].
/// The curve's order (energy::BatteryParamsVerdict's rules) is checked here too, entry by
/// entry, so that the message names the entry at fault and its line.
void ReadOcvCurve(const Value& list, sim::Airframe& a) {
  auto& curve = a.battery.ocv_curve;
  curve.clear();
  const std::vector<Value> points = list.AsList(2, detail::kMaxListEntries);
  for (const Value& point : points) {
    const std::vector<double> row = point.AsNumbers(2, core::kAnyFinite);
    const auto number = [](double v) { return core::FormatNumber(v); };
    if (!core::Closed(0, 1).Contains(row[0])) point.Fail("soc must be in [0, 1], got " + number(row[0]));
    if (!core::Closed(0.1, 10).Contains(row[1])) point.Fail("cell_v must be in [0.1, 10], got " + number(row[1]));
    if (curve.empty() && row[0] != 0.0) point.Fail("the curve must start at soc 0, got " + number(row[0]));
    if (!curve.empty() && !(row[0] > curve.back().soc)) {
      point.Fail("soc must increase strictly along the curve, got " + number(row[0]) + " after " +
                 number(curve.back().soc));
    }
    if (!curve.empty() && row[1] < curve.back().cell_v) {
      point.Fail("cell_v must not decrease with soc, got " + number(row[1]) + " after " + number(curve.back().cell_v));
    }
    curve.push_back({row[0], row[1]});
  }
  if (curve.back().soc != 1.0) {
    points.back().Fail("the curve must end at soc 1, got " + core::FormatNumber(curve.back().soc));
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
  return detail::GuardYaml(file, [&] {
    const Value root = detail::LoadRoot(yaml_text, &file);
    sim::Airframe a;
    a.source = file;
    detail::ReadSchema(root, sim::AirframeSchema(), a,
                       {{"battery.ocv_curve", ReadOcvCurve}, {"calibration.free", ReadFreeParameters}});
    return a;
  });
}

AirframeSource ReadAirframeSource(const std::string& name_or_path) {
  detail::ModelText model = detail::Resolve(name_or_path, detail::kAirframeDir, "airframe");
  return {std::move(model.text), std::move(model.label)};
}

sim::Airframe ReadAirframe(const std::string& name_or_path) {
  const detail::ModelText model = detail::Resolve(name_or_path, detail::kAirframeDir, "airframe");
  return ParseAirframe(model.text, model.label);
}

}  // namespace firetrack::config
