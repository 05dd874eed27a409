#pragma once
// The files a FARSITE-grade scenario names (docs/landscapes.md): the landscape rasters and the
// fuel catalogue, resolved beside the scenario, read and checked against each other, the AOI
// and the ignitions before any run. Internal to config/.

#include <filesystem>
#include <string>

#include "config/yaml_reader.hpp"
#include "sim/scenario.hpp"

namespace firetrack::config::detail {

/// Where a scenario's relative file names resolve.
struct ScenarioPlace {
  std::string label;            // the scenario as messages name it
  std::filesystem::path dir;    // its directory: on disk, or inside the embedded models ("models/scenarios")
  bool embedded = false;        // dir is an embedded directory
};

/// For fire.model farsite: reads the rasters and the fuel catalogue `s` names into
/// s.fire.farsite.inputs. Throws core::InputError naming the scenario, the line and the key
/// when a named file does not exist; naming the raster and its key for what is wrong inside
/// one (landscape::ReadLandscape), for a fuel number the catalogue lacks and for an AOI the
/// landscape does not cover; naming the ignition's key when an ignition lies outside the AOI
/// or on a cell without fuel or elevation data; naming a wind raster and its key for what
/// ReadLandscape refuses in it and for no data under a cell that burns.
void LoadFarsiteInputs(const Value& root, const ScenarioPlace& place, sim::Scenario& s);

}  // namespace firetrack::config::detail
