#include "config/farsite_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>

#include "config/embedded_models.hpp"
#include "core/param_table.hpp"
#include "config/config_reader.hpp"
#include "fire/fuel_model.hpp"
#include "fire/landscape.hpp"
#include "landscape/landscape_reader.hpp"

namespace firetrack::config::detail {
namespace {

namespace fs = std::filesystem;

std::string Number(double v) { return core::FormatNumber(v); }
std::string Point(const core::Vec2& p) {
  std::string s = "(";  // appends, not an operator+ chain: GCC 12 warns falsely (-Wrestrict) on that
  s += Number(p.x());
  s += ", ";
  s += Number(p.y());
  s += ')';
  return s;
}

// The node at a path of map keys below the root, as a Value for messages (its line): the
// deepest node of the path that is given.
Value At(const Value& root, std::initializer_list<const char*> path) {
  YAML::Node node = root.node();
  std::string key;
  for (const char* k : path) {
    // A key not given keeps its parent's node (and line). reset, not =: a YAML::Node's
    // operator= writes into the node it refers to.
    const YAML::Node& parent = node;
    if (parent.IsMap() && parent[k]) node.reset(YAML::Node(parent[k]));
    if (!key.empty()) key += '.';
    key += k;
  }
  return Value(&root.file(), node, key, root.line());
}

// A raster the scenario names, resolved beside the scenario: a file on disk (an absolute
// path as it is), or an embedded raster for an embedded scenario.
landscape::RasterSource RasterAt(const Value& at, const ScenarioPlace& place, const std::string& given) {
  landscape::RasterSource source;
  source.key = at.key();
  const fs::path path(given);
  if (place.embedded && path.is_relative()) {
    const std::string inside = (place.dir / path).lexically_normal().generic_string();
    const EmbeddedModel* raster = FindEmbeddedModel(inside);
    if (!raster) at.Fail("no embedded raster " + inside + " (the scenario is embedded: its rasters are too)");
    source.label = inside + " (embedded)";
    source.text = raster->text;
    if (const EmbeddedModel* prj = FindEmbeddedModel(fs::path(inside).replace_extension(".prj").generic_string()))
      source.prj_text = prj->text;
    return source;
  }
  source.path = (path.is_absolute() ? path : (place.dir / path).lexically_normal()).string();
  source.label = source.path;
  std::error_code error;
  if (!fs::is_regular_file(source.path, error)) at.Fail("no such raster file: " + source.path);
  return source;
}

// The landscape must cover the AOI: the fire and the UAVs' boundary live inside it.
void CheckCoversAoi(const landscape::RasterSource& elevation, const fire::Landscape& l, const core::Aoi& aoi) {
  constexpr double kTolerance_m = 1e-6;
  const fire::GridGeometry& g = l.grid;
  if (g.origin.x() > kTolerance_m || g.origin.y() > kTolerance_m || g.max_x() < aoi.size_x_m - kTolerance_m ||
      g.max_y() < aoi.size_y_m - kTolerance_m) {
    throw core::InputError(elevation.label, 0, elevation.key,
                           "the landscape covers [" + Number(g.origin.x()) + ", " + Number(g.max_x()) + "] x [" +
                               Number(g.origin.y()) + ", " + Number(g.max_y()) + "] m in W, not the whole AOI [0, " +
                               Number(aoi.size_x_m) + "] x [0, " + Number(aoi.size_y_m) + "] m");
  }
}

// An ignition point must lie in the AOI, on a cell with fuel and elevation data.
void CheckIgnitionPoint(const Value& at, const core::Vec2& p, const fire::Landscape& l, const core::Aoi& aoi,
                        const landscape::RasterSource& elevation, const landscape::RasterSource& fuel) {
  if (!aoi.Contains(p)) {
    at.Fail("the ignition at " + Point(p) + " lies outside the AOI [0, " + Number(aoi.size_x_m) + "] x [0, " +
            Number(aoi.size_y_m) + "] m");
  }
  const std::size_t c = l.grid.CellIndexAt(p);
  if (l.fuel[c] == fire::Landscape::kNoFuel) at.Fail("the ignition at " + Point(p) + " lies on a cell of " + fuel.label + " with no data");
  if (std::isnan(l.elevation_m[c])) {
    at.Fail("the ignition at " + Point(p) + " lies on a cell of " + elevation.label + " with no data");
  }
}

void CheckIgnitions(const Value& root, const sim::Scenario& s, const fire::Landscape& l,
                    const landscape::RasterSource& elevation, const landscape::RasterSource& fuel) {
  const fire::FarsiteParams& f = s.fire.farsite;
  if (f.ignitions.empty()) {
    CheckIgnitionPoint(At(root, {"fire", "ignition_center_m"}), s.fire.ignition_center_m, l, s.aoi, elevation, fuel);
    return;
  }
  const YAML::Node list = root.node()["fire"]["ignitions"];
  for (std::size_t i = 0; i < f.ignitions.size(); ++i) {
    const Value at(&root.file(), list[i], "fire.ignitions[" + std::to_string(i) + "]", root.line());
    const fire::IgnitionSpec& g = f.ignitions[i];
    const core::Vec2 start(g.x_m, g.y_m);
    CheckIgnitionPoint(at, start, l, s.aoi, elevation, fuel);
    if (g.line_length_m > 0.0) {
      const core::Vec2 end =
          start + g.line_length_m * core::Vec2(std::cos(g.line_direction_rad), std::sin(g.line_direction_rad));
      CheckIgnitionPoint(at, end, l, s.aoi, elevation, fuel);
    }
  }
}

// The fuel catalogue: a name among models/fuels/, or a file beside the scenario.
fire::FuelCatalog ReadCatalogue(const Value& at, const ScenarioPlace& place, const std::string& given) {
  const fs::path path(given);
  const std::string resolved =
      IsPlainName(given) || path.is_absolute() || place.embedded ? given : (place.dir / path).lexically_normal().string();
  std::optional<fire::FuelCatalog> catalogue;
  ReadReferenced(at, resolved, "fuel catalogue", [&](const std::string& name) { catalogue = ReadFuelModels(name); });
  return std::move(*catalogue);
}

// Every fuel number of the landscape is a model of the catalogue.
void CheckFuelNumbers(const landscape::RasterSource& fuel, const fire::Landscape& l, const fire::FuelCatalog& catalogue,
                      const std::string& catalogue_name) {
  for (const int number : landscape::DistinctFuels(l)) {
    if (catalogue.FindNumber(number)) continue;
    const auto it = std::find(l.fuel.begin(), l.fuel.end(), static_cast<std::int16_t>(number));
    const std::size_t c = static_cast<std::size_t>(it - l.fuel.begin());
    const int ix = static_cast<int>(c % static_cast<std::size_t>(l.grid.nx));
    const int row = l.grid.ny - 1 - static_cast<int>(c / static_cast<std::size_t>(l.grid.nx));
    throw core::InputError(fuel.label, 0, fuel.key,
                           "fuel model number " + std::to_string(number) + " (first at column " + std::to_string(ix) +
                               ", row " + std::to_string(row) + " from the north) is not in the fuel catalogue '" +
                               catalogue_name + "'");
  }
}

// A gridded wind has data under every cell that burns (fuel and elevation data, a burnable
// fuel model): no data is only allowed where no fire goes.
void CheckWindData(const landscape::LandscapeFiles& files, const fire::Landscape& l, const fire::FuelCatalog& catalogue) {
  for (std::size_t c = 0; c < l.wind.size(); ++c) {
    const fire::OpenWind& w = l.wind[c];
    if (std::isfinite(w.speed_mps) && std::isfinite(w.direction_rad)) continue;
    if (l.fuel[c] == fire::Landscape::kNoFuel || std::isnan(l.elevation_m[c])) continue;
    const fire::FuelModel* model = catalogue.FindNumber(l.fuel[c]);
    if (!model || !model->burnable()) continue;
    const landscape::RasterSource& file = std::isfinite(w.speed_mps) ? *files.wind_direction : *files.wind_speed;
    const int ix = static_cast<int>(c % static_cast<std::size_t>(l.grid.nx));
    const int iy = static_cast<int>(c / static_cast<std::size_t>(l.grid.nx));
    const core::Vec2 centre = l.grid.origin + l.grid.cell_m * core::Vec2(ix + 0.5, iy + 0.5);
    throw core::InputError(file.label, 0, file.key,
                           "no data under the landscape cell at " + Point(centre) + " m in W, whose fuel model " +
                               std::to_string(l.fuel[c]) + " burns: a wind raster needs data under every cell that burns");
  }
}

}  // namespace

void LoadFarsiteInputs(const Value& root, const ScenarioPlace& place, sim::Scenario& s) {
  fire::FarsiteParams& f = s.fire.farsite;
  if (s.fire.model != fire::FireModel::kFarsite) return;
  const Value model = At(root, {"fire", "model"});
  if (f.elevation.empty()) model.Fail("fire.model farsite needs fire.landscape.elevation");
  if (f.fuel.empty()) model.Fail("fire.model farsite needs fire.landscape.fuel");
  landscape::LandscapeFiles files;
  files.elevation = RasterAt(At(root, {"fire", "landscape", "elevation"}), place, f.elevation);
  files.fuel = RasterAt(At(root, {"fire", "landscape", "fuel"}), place, f.fuel);
  if (!f.canopy_cover.empty()) files.canopy_cover = RasterAt(At(root, {"fire", "landscape", "canopy_cover"}), place, f.canopy_cover);
  // The wind rasters come as a pair, without fire.wind_schedule (fire::FarsiteParamTable's check).
  if (!f.wind_speed.empty()) files.wind_speed = RasterAt(At(root, {"fire", "landscape", "wind_speed"}), place, f.wind_speed);
  if (!f.wind_direction.empty()) {
    files.wind_direction = RasterAt(At(root, {"fire", "landscape", "wind_direction"}), place, f.wind_direction);
  }
  auto l = std::make_shared<fire::Landscape>(landscape::ReadLandscape(files));
  CheckCoversAoi(files.elevation, *l, s.aoi);
  CheckIgnitions(root, s, *l, files.elevation, files.fuel);
  auto fuels = std::make_shared<fire::FuelCatalog>(ReadCatalogue(At(root, {"fire", "fuels"}), place, f.fuels));
  CheckFuelNumbers(files.fuel, *l, *fuels, f.fuels);
  CheckWindData(files, *l, *fuels);
  f.inputs.landscape = std::move(l);
  f.inputs.fuels = std::move(fuels);
}

}  // namespace firetrack::config::detail
