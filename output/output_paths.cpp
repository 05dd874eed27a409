#include "output/output_paths.hpp"

#include <algorithm>
#include <initializer_list>
#include <string_view>
#include <system_error>

#include "core/error.hpp"
#include "core/text.hpp"

namespace firetrack::output {
namespace fs = std::filesystem;

namespace {

// Absolute and lexically normal, with symbolic links resolved as far as the path exists.
fs::path Resolved(const fs::path& p) {
  std::error_code ec;
  fs::path absolute = fs::absolute(p, ec);
  if (ec) absolute = p;
  fs::path canonical = fs::weakly_canonical(absolute, ec);
  if (ec) canonical = absolute.lexically_normal();
  if (!canonical.has_filename() && canonical.has_parent_path() && canonical != canonical.root_path()) {
    canonical = canonical.parent_path();  // "dir/" -> "dir"
  }
  return canonical;
}

// One file: the same resolved path, or two existing names of one inode (a hard link).
bool SameFile(const fs::path& a, const fs::path& b) {
  if (a == b) return true;
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

// `inner` lies strictly below `outer`.
bool Below(const fs::path& inner, const fs::path& outer) {
  const fs::path rel = inner.lexically_relative(outer);
  return !rel.empty() && *rel.begin() != ".." && rel != ".";
}

// Appends, not operator+ chains: GCC 12 at -O3 warns falsely (-Wrestrict) on those.
std::string Concat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (const std::string_view part : parts) out.append(part);
  return out;
}

// A path in a message: whole up to kQuotedPathBytes, else its end; as FILE, up to kFilePathBytes.
constexpr std::size_t kQuotedPathBytes = 160, kFilePathBytes = 512;

std::string Quoted(const fs::path& p) { return Concat({"'", core::PrintablePath(p.string(), kQuotedPathBytes), "'"}); }

[[noreturn]] void Refuse(const fs::path& given, const std::string& key, const std::string& message) {
  throw core::InputError(core::PrintablePath(given.string(), kFilePathBytes), 0, key, message);
}

}  // namespace

void CheckPathLimits(const std::string& path, const std::string& key) {
  if (path.size() > kMaxPathBytes) {
    throw core::InputError(core::PrintablePath(path, kFilePathBytes), 0, key,
                           Concat({"is ", std::to_string(path.size()), " bytes long; a path may have at most ",
                                   std::to_string(kMaxPathBytes), " bytes"}));
  }
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t end = path.find('/', start);
    if (end == std::string::npos) end = path.size();
    if (end - start > kMaxNameBytes) {
      throw core::InputError(core::PrintablePath(path, kFilePathBytes), 0, key,
                             Concat({"has a name of ", std::to_string(end - start), " bytes ('",
                                     core::Printable(path.substr(start, end - start), 40),
                                     "'); a file name may have at most ", std::to_string(kMaxNameBytes), " bytes"}));
    }
    start = end + 1;
  }
}

void PathPlan::Input(const fs::path& file, const std::string& key) {
  std::error_code ec;
  if (fs::is_regular_file(file, ec)) inputs_.push_back({Resolved(file), file, key});  // an embedded name is no file
}

void PathPlan::OutputFile(const fs::path& file, const std::string& key) {
  CheckPathLimits(file.string(), key);
  files_.push_back({Resolved(file), file, key});
}

void PathPlan::OutputDirectory(const fs::path& dir, const std::string& key, std::vector<std::string> names,
                               std::vector<std::string> subdirectories) {
  CheckPathLimits(dir.string(), key);
  directories_.push_back({{Resolved(dir), dir, key}, std::move(names), std::move(subdirectories)});
}

namespace {

// `name` matches `pattern`, in which '*' stands for any run of characters.
bool Matches(std::string_view pattern, std::string_view name) {
  const std::size_t star = pattern.find('*');
  if (star == std::string_view::npos) return pattern == name;
  if (name.size() < star || name.substr(0, star) != pattern.substr(0, star)) return false;
  const std::string_view rest = pattern.substr(star + 1);
  for (std::size_t i = star; i <= name.size(); ++i) {
    if (Matches(rest, name.substr(i))) return true;
  }
  return false;
}

// Whether `file` is one that output directory `d` writes: one of its names directly in it,
// or anything under one of its subdirectories (or the subdirectory itself).
template <class Directory>
bool Writes(const Directory& d, const fs::path& file) {
  const fs::path& dir = d.entry.path;
  if (file.parent_path() == dir) {
    const std::string name = file.filename().string();
    for (const std::string& pattern : d.names) {
      if (Matches(pattern, name)) return true;
    }
  }
  for (const std::string& sub : d.subdirectories) {
    if (file == dir / sub || Below(file, dir / sub)) return true;
  }
  return false;
}

}  // namespace

void PathPlan::Check() const {
  std::error_code ec;
  for (const Entry& f : files_) {
    if (fs::is_directory(f.path, ec)) Refuse(f.given, f.key, "is a directory; give a file");
  }
  for (const Directory& d : directories_) {
    if (fs::exists(d.entry.path, ec) && !fs::is_directory(d.entry.path, ec)) {
      Refuse(d.entry.given, d.entry.key, "exists and is not a directory");
    }
  }
  for (std::size_t i = 0; i < files_.size(); ++i) {
    const Entry& f = files_[i];
    for (std::size_t j = 0; j < files_.size(); ++j) {
      if (j == i) continue;
      const Entry& g = files_[j];
      if (j > i && SameFile(f.path, g.path)) Refuse(f.given, f.key, Concat({"is also ", g.key, "'s path; give two files"}));
      if (Below(f.path, g.path)) Refuse(f.given, f.key, Concat({"lies inside ", g.key, "'s file ", Quoted(g.given)}));
    }
    for (const Directory& d : directories_) {
      if (f.path == d.entry.path || Below(d.entry.path, f.path)) {
        Refuse(f.given, f.key, Concat({"is ", d.entry.key, "'s directory ", Quoted(d.entry.given), " or contains it"}));
      }
      if (Writes(d, f.path)) Refuse(f.given, f.key, Concat({"is a file ", d.entry.key, " writes; give another path"}));
    }
    for (const Entry& in : inputs_) {
      if (SameFile(f.path, in.path)) {
        Refuse(f.given, f.key, Concat({"would overwrite ", in.key, " ", Quoted(in.given), ", which this command reads"}));
      }
    }
  }
  for (const Directory& d : directories_) {
    for (const Entry& in : inputs_) {
      if (Writes(d, in.path)) {
        Refuse(d.entry.given, d.entry.key,
               Concat({"would overwrite ", in.key, " ", Quoted(in.given), ", which this command reads; give another directory"}));
      }
    }
  }
}

}  // namespace firetrack::output
