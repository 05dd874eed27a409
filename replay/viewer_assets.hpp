#pragma once
// The replay page's source files (viewer/*.html, *.css, *.js), embedded at build time by
// cmake/EmbedViewer.cmake.

#include <optional>
#include <string_view>

namespace firetrack::replay {

/// The text of viewer/`name` (e.g. "replay.js") as built into the program, or nullopt.
std::optional<std::string_view> ViewerFile(std::string_view name);

}  // namespace firetrack::replay
