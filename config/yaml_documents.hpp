#pragma once
// Included by config/*.cpp only: it exposes yaml-cpp. The documents of a YAML text, loaded with a
// guard against a yaml-cpp 0.7 hang.

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace firetrack::config::detail {

/// YAML::LoadAll(text), but a text on which yaml-cpp's parser stops advancing throws
/// YAML::ParserException at the token it is stuck on instead of hanging: yaml-cpp 0.7's
/// LoadAll loops forever, growing its list of empty documents, on a ',' outside a flow
/// collection (upstream issue 1040; found by fuzz_scenario, fuzz_gains, fuzz_experiment and
/// fuzz_airframe). Throws what LoadAll throws otherwise.
std::vector<YAML::Node> LoadDocuments(const std::string& text);

}  // namespace firetrack::config::detail
