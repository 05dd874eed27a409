#pragma once
// Atomic output files (docs/design.md section 13): every result file is written to a temporary file
// in the same directory and renamed over its final name, so a reader never sees half a
// file and a killed run leaves either the old file or the new one.

#include <filesystem>
#include <string_view>

namespace firetrack::output {

/// Turns this process's file output on or off (on by default). In an MPI job (docs/design.md section
/// 16) rank 0 owns every file: the workers run the same command in step with it and turn
/// their output off, so that WriteFileAtomic, EnsureDirectory, RemoveFile, StagedOutput and
/// CheckWritableDirectory touch no file there (their read-only checks still run). Set once,
/// before any work.
void SetFileOutput(bool on);
/// Whether this process writes files.
bool FileOutput();

/// Removes `path` if it exists (a stale marker); a failure is ignored, as a missing file is.
void RemoveFile(const std::filesystem::path& path);

/// The temporary name WriteFileAtomic uses for `path`: `<path>.tmp-<pid>`, same directory.
std::filesystem::path TempPathFor(const std::filesystem::path& path);

/// Writes `content` to `path` atomically: writes and flushes `<path>.tmp-<pid>`, then
/// renames it over `path` (replacing an existing file). On any failure the temporary file
/// is removed and core::RunError is thrown naming `path` and the system's reason. The
/// parent directory must exist (see EnsureDirectory).
void WriteFileAtomic(const std::filesystem::path& path, std::string_view content);

/// Creates `dir` and its missing parents (an existing directory is fine). Throws
/// core::RunError naming `dir` when it cannot be created or exists as a non-directory.
void EnsureDirectory(const std::filesystem::path& dir);

}  // namespace firetrack::output
