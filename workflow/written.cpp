#include <algorithm>
#include <system_error>

#include "workflow/commands.hpp"

namespace firetrack::workflow {

Written FilesIn(const std::filesystem::path& dir, const std::vector<std::string>& patterns) {
  Written written;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const std::string name = it->path().filename().string();
    const bool match = std::any_of(patterns.begin(), patterns.end(), [&](const std::string& p) {
      return p.starts_with("*") ? name.ends_with(p.substr(1)) : name == p;
    });
    if (match) written.files.push_back(it->path());
  }
  std::sort(written.files.begin(), written.files.end());
  return written;
}

}  // namespace firetrack::workflow
