#include "output/staged_output.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <string_view>
#include <system_error>

#include "core/error.hpp"
#include "core/text.hpp"
#include "output/atomic_file.hpp"
#include "output/output_paths.hpp"
#include "output/signal_cleanup.hpp"

namespace firetrack::output {
namespace fs = std::filesystem;

namespace {

// Appends, not operator+ chains: GCC 12 at -O3 warns falsely (-Wrestrict) on those.
std::string Concat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (const std::string_view part : parts) out.append(part);
  return out;
}

// `out` without a trailing separator ("out/" -> "out").
fs::path Normalised(const std::string& out) {
  fs::path p = fs::path(out).lexically_normal();
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

// Creates `dir`'s missing ancestors and `dir`, outermost first, returning those it created.
// Throws InputError naming `out` and the first one that cannot be made.
std::vector<fs::path> CreateMissing(const fs::path& dir, const std::string& out, const std::string& key) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = dir; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    missing.insert(missing.begin(), p);
    if (p == p.parent_path()) break;
  }
  std::vector<fs::path> created;
  for (const fs::path& p : missing) {
    if (::mkdir(p.c_str(), 0777) != 0) {
      const std::string reason = std::strerror(errno);
      for (auto it = created.rbegin(); it != created.rend(); ++it) fs::remove(*it, ec);
      throw core::InputError(out, 0, key,
                             Concat({"cannot create directory '", core::EscapeInvalidUtf8(p.string()), "': ", reason}));
    }
    created.push_back(p);
  }
  const fs::path probe = dir.empty() ? fs::path(".") : dir;
  if (!fs::is_directory(probe, ec)) {
    throw core::InputError(out, 0, key, Concat({"'", core::EscapeInvalidUtf8(probe.string()), "' is not a directory"}));
  }
  return created;
}

// mkdtemp of `pattern` (ending in XXXXXX); InputError naming `out` if it fails.
fs::path MakeTempDir(const fs::path& pattern, const std::string& out, const std::string& key) {
  std::string buffer = pattern.string();
  if (::mkdtemp(buffer.data()) == nullptr) {
    const std::string dir = pattern.parent_path().empty() ? "." : core::EscapeInvalidUtf8(pattern.parent_path().string());
    throw core::InputError(out, 0, key, Concat({"cannot create anything in '", dir, "': ", std::strerror(errno)}));
  }
  return buffer;
}

// Renames every entry of `from` into `to` (both directories), merging subdirectories.
void MergeInto(const fs::path& from, const fs::path& to) {
  for (const fs::directory_entry& entry : fs::directory_iterator(from)) {
    const fs::path target = to / entry.path().filename();
    std::error_code ec;
    if (entry.is_directory() && fs::is_directory(target, ec)) {
      MergeInto(entry.path(), target);
      fs::remove(entry.path(), ec);
      continue;
    }
    fs::rename(entry.path(), target, ec);
    if (ec) throw core::RunError(Concat({"cannot move '", target.string(), "' into place: ", ec.message()}));
  }
}

// The process's umask, read without changing it (umask(2) would, for every thread).
mode_t CurrentUmask() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("Umask:", 0) == 0) return static_cast<mode_t>(std::strtoul(line.c_str() + 6, nullptr, 8));
  }
  return 022;
}

// The staged files under `stage` (regular files, recursively, sorted) as they will be named
// under `out`.
std::vector<fs::path> StagedFiles(const fs::path& stage, const fs::path& out) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(stage, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec)) files.push_back(out / it->path().lexically_relative(stage));
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

StagedOutput::StagedOutput(const std::string& out, std::string key) : out_(Normalised(out)) {
  if (out.empty()) throw core::InputError("", 0, key, "is empty; give a directory");
  CheckPathLimits(out, key);
  std::error_code ec;
  const fs::file_status status = fs::status(out_, ec);
  out_existed_ = fs::exists(status);
  if (out_existed_ && !fs::is_directory(status)) throw core::InputError(out, 0, key, "exists and is not a directory");
  if (!FileOutput()) {  // a worker rank: rank 0 stages and commits; nothing is written here
    stage_ = out_;
    committed_ = true;
    return;
  }
  const OutputOperation operation;  // a stop signal's cleanup sees no half-made staging directory
  RemoveLeftovers(out_);            // of runs killed before they could clean up
  if (out_existed_) {
    stage_ = MakeTempDir(out_ / StagingDirPattern(""), out, key);
    cleanups_.emplace_back(stage_, SignalCleanup::Kind::kTree);
    return;
  }
  const fs::path parent = out_.parent_path();
  created_parents_ = CreateMissing(parent, out, key);
  for (const fs::path& p : created_parents_) cleanups_.emplace_back(p, SignalCleanup::Kind::kEmptyDirectory);
  try {
    stage_ = MakeTempDir((parent.empty() ? fs::path(".") : parent) / StagingDirPattern(out_.filename().string()), out,
                         key);
  } catch (...) {
    for (auto it = created_parents_.rbegin(); it != created_parents_.rend(); ++it) fs::remove(*it, ec);
    throw;
  }
  cleanups_.emplace_back(stage_, SignalCleanup::Kind::kTree);
  // mkdtemp makes it 0700; renamed into place it becomes --out, which should have the mode
  // any new directory gets.
  ::chmod(stage_.c_str(), 0777 & ~CurrentUmask());
}

StagedOutput::~StagedOutput() {
  if (committed_) return;
  const OutputOperation operation;
  std::error_code ignored;
  fs::remove_all(stage_, ignored);
  for (auto it = created_parents_.rbegin(); it != created_parents_.rend(); ++it) fs::remove(*it, ignored);
  cleanups_.clear();
}

std::vector<fs::path> StagedOutput::Commit() {
  if (!FileOutput()) return {};
  const OutputOperation operation;  // a stop signal's cleanup waits for the files to be in place
  std::vector<fs::path> files = StagedFiles(stage_, out_);
  std::error_code ec;
  if (!out_existed_ && !fs::exists(out_, ec)) {
    fs::rename(stage_, out_, ec);
    if (ec) throw core::RunError(Concat({"cannot move the outputs into '", out_.string(), "': ", ec.message()}));
  } else {
    MergeInto(stage_, out_);
    fs::remove(stage_, ec);
  }
  committed_ = true;
  cleanups_.clear();
  return files;
}

void CheckWritableDirectory(const std::string& dir, const std::string& key) {
  if (dir.empty()) throw core::InputError("", 0, key, "is empty; give a directory");
  CheckPathLimits(dir, key);
  const fs::path path = Normalised(dir);
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec)) {
    throw core::InputError(dir, 0, key, "exists and is not a directory");
  }
  if (!FileOutput()) return;
  const OutputOperation operation;
  CreateMissing(path, dir, key);
  const fs::path probe = MakeTempDir(path / ProbeDirPattern(), dir, key);
  const SignalCleanup cleanup(probe, SignalCleanup::Kind::kTree);
  fs::remove(probe, ec);
}

}  // namespace firetrack::output
