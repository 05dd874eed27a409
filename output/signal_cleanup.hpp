#pragma once
// What a run leaves when it is stopped by a signal (README, "Exit codes" and "Output directories").
//
// The temporaries a run makes (a StagedOutput's staging directory and the parents it
// created, WriteFileAtomic's `FILE.tmp-PID`, CheckWritableDirectory's probe) are registered
// while they exist. On SIGINT, SIGTERM or SIGHUP the run removes them, says so in one line,
// and dies of the same signal: a shell reports 128 + its number (130, 143, 129). SIGXFSZ is
// ignored, so that a write past `ulimit -f` fails with EFBIG ("File too large") and takes
// the ordinary error path (exit 1, one message, the staging directory removed).
//
// One signal path, and why it has this shape: the handler only stores the signal number in
// a lock-free atomic and posts a semaphore, both async-signal-safe; a watcher thread waits
// on the semaphore and does the work with ordinary calls (std::filesystem, the registry's
// mutex), which a handler may not. The watcher does not race the threads that write: every
// output operation (a write and its rename, a commit, a staging directory's creation or
// removal) holds an OutputOperation; the watcher first stops new ones, then waits for those
// under way (at most 3 s), so that it removes a consistent set and nothing is created after
// it. A run killed without a chance to clean (SIGKILL, a power cut) leaves its temporaries;
// their names carry the PID, and RemoveLeftovers clears them on the next run into the same
// --out once that PID is no live process. A signal in the first ~0.1 s, before main has
// installed the handlers, has its default action; nothing is staged yet then.

#include <sys/types.h>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace firetrack::output {

/// Where the one-line notices go: the cleanup after a signal, leftovers removed.
using NoticeSink = std::function<void(const std::string&)>;

/// Installs the handlers of SIGINT, SIGTERM and SIGHUP (a signal ignored at start, as
/// nohup ignores SIGHUP, stays ignored), ignores SIGXFSZ, and starts the watcher thread.
/// Once, from main, after MPI is initialised (its threads exist then, and a handler serves
/// every thread); later calls do nothing. Without it (the unit tests) the registry still
/// tracks paths, and a signal has its default action.
void InstallSignalCleanup(NoticeSink notice);

/// A path removed if the process is stopped by a signal while the registration lives.
class SignalCleanup {
 public:
  enum class Kind {
    kTree,            // a file, or a directory with everything in it
    kEmptyDirectory,  // a directory only if empty (the parents a StagedOutput created)
  };

  SignalCleanup() = default;
  SignalCleanup(std::filesystem::path path, Kind kind);
  /// Unregisters (the path itself is left alone).
  ~SignalCleanup() { Release(); }
  SignalCleanup(SignalCleanup&& other) noexcept : id_(other.id_) { other.id_ = 0; }
  SignalCleanup& operator=(SignalCleanup&& other) noexcept;
  SignalCleanup(const SignalCleanup&) = delete;
  SignalCleanup& operator=(const SignalCleanup&) = delete;

  /// Unregisters now: the path was committed or removed.
  void Release();

 private:
  unsigned long long id_ = 0;  // 0: nothing registered
};

/// Held for the length of one output operation (write + rename, commit, creation or
/// removal of a staging directory). Once a signal has arrived, a new operation on a thread
/// that holds none waits for the end of the process, so that nothing is created after the
/// cleanup; nested operations on one thread go on.
class OutputOperation {
 public:
  OutputOperation();
  ~OutputOperation();
  OutputOperation(const OutputOperation&) = delete;
  OutputOperation& operator=(const OutputOperation&) = delete;
};

/// The paths registered now, oldest first (for the tests).
std::vector<std::filesystem::path> RegisteredCleanups();

/// The mkdtemp pattern of this process's staging directory: `.firetrack-staging-PID-XXXXXX`
/// inside an existing output directory (`beside_name` empty), else
/// `.NAME.firetrack-staging-PID-XXXXXX` beside output NAME.
std::string StagingDirPattern(std::string_view beside_name);
/// The mkdtemp pattern of this process's writability probe: `.firetrack-probe-PID-XXXXXX`.
std::string ProbeDirPattern();

/// The path a user knows for `path`: a component that is a staging directory's name is
/// taken out (`OUT/.firetrack-staging-PID-XXXXXX/f.csv` -> `OUT/f.csv`) or replaced by the
/// output it stands beside (`/tmp/.fz.firetrack-staging-PID-XXXXXX/f.csv` ->
/// `/tmp/fz/f.csv`), so that a message names the file the run was to leave. Other paths
/// come back as they are.
std::filesystem::path ShownPath(const std::filesystem::path& path);

/// The PID in `name` if it is the name of a temporary. Inside an output directory
/// (`beside_name` empty): `.firetrack-staging-PID-XXXXXX`, `.firetrack-probe-PID-XXXXXX`
/// (XXXXXX: 6 letters or digits, as mkdtemp makes them) and `FILE.tmp-PID` (FILE not
/// empty). Beside output NAME (`beside_name` NAME): `.NAME.firetrack-staging-PID-XXXXXX`
/// only. PID: 1 to 10 digits, > 0.
std::optional<pid_t> LeftoverPid(std::string_view name, std::string_view beside_name = {});

/// Removes what killed runs left for output directory `out`: inside it (if it is a
/// directory, not below it) the entries LeftoverPid accepts, and in its parent the staging
/// directories beside it, where the PID is no live process (kill(PID, 0) fails with ESRCH).
/// Directories for the staging and probe names, regular files for `.tmp-PID`; a symlink or
/// another kind is left, and so is every other name. Failures are ignored (another run may
/// be removing the same). Nothing on a process whose file output is off (an MPI worker).
/// Returns what it removed and reports it to the notice sink.
std::vector<std::filesystem::path> RemoveLeftovers(const std::filesystem::path& out);

}  // namespace firetrack::output
