#include "output/signal_cleanup.hpp"

#include <semaphore.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <limits>
#include <mutex>
#include <shared_mutex>
#include <system_error>
#include <thread>
#include <utility>

#include "output/atomic_file.hpp"

namespace firetrack::output {
namespace fs = std::filesystem;

namespace {

constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};
constexpr auto kDrain = std::chrono::seconds(3);  // longest wait for the output operations under way
constexpr std::size_t kTempSuffixChars = 6;       // mkdtemp's XXXXXX
constexpr std::size_t kMaxPidDigits = 10;
constexpr std::string_view kStagingTag = ".firetrack-staging-";
constexpr std::string_view kProbeTag = ".firetrack-probe-";
constexpr std::string_view kTempTag = ".tmp-";

struct Entry {
  unsigned long long id = 0;
  fs::path path;
  SignalCleanup::Kind kind = SignalCleanup::Kind::kTree;
};

struct Registry {
  std::mutex mutex;                    // guards entries, next_id and notice
  std::vector<Entry> entries;          // oldest first
  unsigned long long next_id = 1;
  NoticeSink notice;
  std::shared_timed_mutex operations;  // shared: an output operation; exclusive: the cleanup
};

// Never destroyed: the watcher may need it while the static destructors run at exit.
Registry& TheRegistry() {
  static Registry* const registry = new Registry;
  return *registry;
}

static_assert(std::atomic<int>::is_always_lock_free, "the handler stores into it");
std::atomic<int> caught_signal{0};  // the first stop signal caught; 0: none yet
std::atomic<bool> stopping{false};  // set by the watcher: no new output operation starts
sem_t wake;                         // posted by the handler, waited on by the watcher
thread_local int operations_held = 0;

// The handler: async-signal-safe calls only (a lock-free atomic, sem_post).
void OnStopSignal(int sig) {
  int none = 0;
  caught_signal.compare_exchange_strong(none, sig);
  ::sem_post(&wake);
}

std::string SignalName(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "signal " + std::to_string(sig);
  }
}

// Removes one registered path; true when there was something to remove.
bool RemoveEntry(const Entry& e) {
  std::error_code ec;
  if (e.kind == SignalCleanup::Kind::kEmptyDirectory) return fs::remove(e.path, ec);  // kept when not empty
  const std::uintmax_t removed = fs::remove_all(e.path, ec);
  return !ec && removed > 0;
}

// Ends the process with the default action of `sig`, as if the handler had never been there.
[[noreturn]] void DieOf(int sig) {
  struct sigaction action {};
  action.sa_handler = SIG_DFL;
  sigemptyset(&action.sa_mask);
  ::sigaction(sig, &action, nullptr);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, sig);
  ::pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
  ::raise(sig);
  ::_exit(128 + sig);  // not reached: the default action of the stop signals ends the process
}

// The watcher thread: waits for a stop signal, lets the output operations under way end,
// removes the registered paths (newest first: files before their directories), reports.
void Watch() {
  while (::sem_wait(&wake) != 0) {
  }
  const int sig = caught_signal.load();
  stopping.store(true);
  Registry& r = TheRegistry();
  const bool drained = r.operations.try_lock_for(kDrain);  // held until the process ends
  std::string removed;
  NoticeSink notice;
  {
    const std::lock_guard lock(r.mutex);
    for (auto it = r.entries.rbegin(); it != r.entries.rend(); ++it) {
      if (!RemoveEntry(*it)) continue;
      if (!removed.empty()) removed += ", ";
      removed += it->path.string();
    }
    r.entries.clear();
    notice = r.notice;
  }
  std::string line = "firetrack: stopped by " + SignalName(sig) + "; ";
  line += removed.empty() ? "this run had nothing staged" : "removed what this run had staged: " + removed;
  if (!drained) line += " (an output operation was still under way after 3 s)";
  if (notice) notice(line);
  DieOf(sig);
}

void InstallHandlers() {
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  ::sigaction(SIGXFSZ, &ignore, nullptr);  // writes past `ulimit -f` fail with EFBIG instead
  for (const int sig : kStopSignals) {
    struct sigaction old {};
    ::sigaction(sig, nullptr, &old);
    if ((old.sa_flags & SA_SIGINFO) == 0 && old.sa_handler == SIG_IGN) continue;  // nohup's SIGHUP
    struct sigaction action {};
    action.sa_handler = OnStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    ::sigaction(sig, &action, nullptr);
  }
}

std::optional<pid_t> ParsePid(std::string_view digits) {
  if (digits.empty() || digits.size() > kMaxPidDigits) return std::nullopt;
  long long value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  if (value <= 0 || value > std::numeric_limits<pid_t>::max()) return std::nullopt;
  return static_cast<pid_t>(value);
}

// The PID of "PID-XXXXXX", the end of a staging or probe directory's name.
std::optional<pid_t> PidBeforeSuffix(std::string_view rest) {
  const std::size_t dash = rest.find('-');
  if (dash == std::string_view::npos) return std::nullopt;
  const std::string_view suffix = rest.substr(dash + 1);
  const auto alnum = [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  if (suffix.size() != kTempSuffixChars || !std::all_of(suffix.begin(), suffix.end(), alnum)) return std::nullopt;
  return ParsePid(rest.substr(0, dash));
}

struct Leftover {
  pid_t pid = 0;
  bool directory = true;  // a staging or probe directory; false: a `.tmp-PID` file
};

std::optional<Leftover> MatchLeftover(std::string_view name, std::string_view beside_name) {
  const auto directory = [](std::optional<pid_t> pid) {
    return pid ? std::optional<Leftover>(Leftover{*pid, true}) : std::nullopt;
  };
  if (!beside_name.empty()) {
    std::string prefix = ".";
    prefix += beside_name;
    prefix += kStagingTag;
    return name.starts_with(prefix) ? directory(PidBeforeSuffix(name.substr(prefix.size()))) : std::nullopt;
  }
  if (name.starts_with(kStagingTag)) return directory(PidBeforeSuffix(name.substr(kStagingTag.size())));
  if (name.starts_with(kProbeTag)) return directory(PidBeforeSuffix(name.substr(kProbeTag.size())));
  const std::size_t tag = name.rfind(kTempTag);
  if (tag == std::string_view::npos || tag == 0) return std::nullopt;
  const std::optional<pid_t> pid = ParsePid(name.substr(tag + kTempTag.size()));
  return pid ? std::optional<Leftover>(Leftover{*pid, false}) : std::nullopt;
}

bool IsDeadProcess(pid_t pid) { return ::kill(pid, 0) == -1 && errno == ESRCH; }

// Appends to `removed` the leftovers of dead processes in `dir` (inside patterns, or the
// staging directories beside `beside_name`), removing them.
void RemoveLeftoversIn(const fs::path& dir, std::string_view beside_name, std::vector<fs::path>& removed) {
  std::error_code ec;
  std::vector<fs::path> doomed;
  for (fs::directory_iterator it(dir.empty() ? fs::path(".") : dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::optional<Leftover> match = MatchLeftover(it->path().filename().string(), beside_name);
    if (!match || !IsDeadProcess(match->pid)) continue;
    std::error_code status_ec;
    const fs::file_status status = it->symlink_status(status_ec);
    if (status_ec || (match->directory ? !fs::is_directory(status) : !fs::is_regular_file(status))) continue;
    doomed.push_back(it->path());
  }
  for (const fs::path& p : doomed) {
    std::error_code remove_ec;
    if (fs::remove_all(p, remove_ec) > 0 && !remove_ec) removed.push_back(p);
  }
}

}  // namespace

void InstallSignalCleanup(NoticeSink notice) {
  static std::once_flag once;
  std::call_once(once, [&notice] {
    {
      const std::lock_guard lock(TheRegistry().mutex);
      TheRegistry().notice = std::move(notice);
    }
    if (::sem_init(&wake, 0, 0) != 0) return;  // no watcher: the signals keep their default action
    std::thread(Watch).detach();
    InstallHandlers();
  });
}

SignalCleanup::SignalCleanup(fs::path path, Kind kind) {
  Registry& r = TheRegistry();
  const std::lock_guard lock(r.mutex);
  id_ = r.next_id++;
  r.entries.push_back({id_, std::move(path), kind});
}

SignalCleanup& SignalCleanup::operator=(SignalCleanup&& other) noexcept {
  if (this != &other) {
    Release();
    id_ = std::exchange(other.id_, 0);
  }
  return *this;
}

void SignalCleanup::Release() {
  if (id_ == 0) return;
  Registry& r = TheRegistry();
  const std::lock_guard lock(r.mutex);
  std::erase_if(r.entries, [this](const Entry& e) { return e.id == id_; });
  id_ = 0;
}

OutputOperation::OutputOperation() {
  if (operations_held == 0) {
    // After a stop signal the watcher ends the process; nothing new may start before it.
    while (stopping.load()) ::pause();
    TheRegistry().operations.lock_shared();
  }
  ++operations_held;
}

OutputOperation::~OutputOperation() {
  if (--operations_held == 0) TheRegistry().operations.unlock_shared();
}

std::vector<fs::path> RegisteredCleanups() {
  Registry& r = TheRegistry();
  const std::lock_guard lock(r.mutex);
  std::vector<fs::path> paths;
  for (const Entry& e : r.entries) paths.push_back(e.path);
  return paths;
}

std::string StagingDirPattern(std::string_view beside_name) {
  std::string pattern;
  if (!beside_name.empty()) {
    pattern += '.';
    pattern += beside_name;
  }
  pattern += kStagingTag;
  pattern += std::to_string(static_cast<long long>(::getpid()));
  pattern += "-XXXXXX";
  return pattern;
}

std::string ProbeDirPattern() {
  std::string pattern(kProbeTag);
  pattern += std::to_string(static_cast<long long>(::getpid()));
  pattern += "-XXXXXX";
  return pattern;
}

std::optional<pid_t> LeftoverPid(std::string_view name, std::string_view beside_name) {
  const std::optional<Leftover> match = MatchLeftover(name, beside_name);
  return match ? std::optional<pid_t>(match->pid) : std::nullopt;
}

std::vector<fs::path> RemoveLeftovers(const fs::path& out) {
  std::vector<fs::path> removed;
  if (!FileOutput()) return removed;  // an MPI worker rank: rank 0 owns the files
  std::error_code ec;
  if (fs::is_directory(out, ec)) RemoveLeftoversIn(out, {}, removed);
  const fs::path name = out.filename();
  if (!name.empty() && name != "." && name != "..") RemoveLeftoversIn(out.parent_path(), name.string(), removed);
  if (removed.empty()) return removed;
  std::string line = "firetrack: removed what a killed run left: ";
  for (std::size_t i = 0; i < removed.size(); ++i) line += (i > 0 ? ", " : "") + removed[i].string();
  NoticeSink notice;
  {
    const std::lock_guard lock(TheRegistry().mutex);
    notice = TheRegistry().notice;
  }
  if (notice) notice(line);
  return removed;
}

fs::path ShownPath(const fs::path& path) {
  fs::path shown;
  bool changed = false;
  for (const fs::path& part : path) {
    const std::string name = part.string();
    const std::size_t tag = name.find(kStagingTag);
    if (tag == 0) {  // inside the output directory: the files land beside it
      changed = true;
    } else if (tag != std::string::npos && tag > 1 && name[0] == '.') {  // ".NAME" + tag: stands for NAME
      shown /= name.substr(1, tag - 1);
      changed = true;
    } else {
      shown /= part;
    }
  }
  return changed ? shown : path;
}

}  // namespace firetrack::output
