#include "config/embedded_models.hpp"

#include <algorithm>

namespace firetrack::config {

const EmbeddedModel* FindEmbeddedModel(std::string_view path) {
  for (const EmbeddedModel& model : EmbeddedModels()) {
    if (model.path == path) return &model;
  }
  return nullptr;
}

std::vector<std::string> EmbeddedNames(const std::string& dir) {
  constexpr std::string_view kExtension = ".yaml";
  std::string prefix = dir;
  while (!prefix.empty() && prefix.back() == '/') prefix.pop_back();
  prefix += '/';

  std::vector<std::string> names;
  for (const EmbeddedModel& model : EmbeddedModels()) {
    // Only files directly inside `dir`, not in its subdirectories.
    if (!model.path.starts_with(prefix)) continue;
    std::string_view file = model.path.substr(prefix.size());
    if (file.find('/') != std::string_view::npos || !file.ends_with(kExtension)) continue;
    names.emplace_back(file.substr(0, file.size() - kExtension.size()));
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace firetrack::config
