#pragma once
// Where a workflow says what it does (docs/design.md section 13): progress lines (what, how
// far, ETA), the summary of a run and the files written, one line per call of a
// ProgressSink. The command line prints them on stderr; a library caller may keep them.

#include <chrono>
#include <functional>
#include <sstream>
#include <string>

#include "exec/executor.hpp"
#include "optimizer/evolution_session.hpp"

namespace firetrack::workflow {

/// Takes one line (no newline at its end).
using ProgressSink = std::function<void(const std::string& line)>;

/// A line built with <<, handed to the sink when the Line ends (at the end of the statement
/// for a temporary: `Line(say) << "evaluate: " << n << " runs";`); text with newlines goes as
/// one call per line. Numbers are formatted as an std::ostream formats them by default.
class Line {
 public:
  explicit Line(const ProgressSink& sink) : sink_(sink) {}
  ~Line() {
    if (!sink_) return;
    const std::string text = text_.str();
    std::size_t begin = 0;
    for (std::size_t end = text.find('\n'); end != std::string::npos; end = text.find('\n', begin)) {
      sink_(text.substr(begin, end - begin));
      begin = end + 1;
    }
    if (begin < text.size() || begin == 0) sink_(text.substr(begin));
  }
  Line(const Line&) = delete;
  Line& operator=(const Line&) = delete;
  template <typename T>
  Line& operator<<(const T& value) {
    text_ << value;
    return *this;
  }

 private:
  const ProgressSink& sink_;
  std::ostringstream text_;
};

using Clock = std::chrono::steady_clock;

/// Seconds since `start`.
double SecondsSince(Clock::time_point start);

/// A batch's progress: "LABEL: run DONE/TOTAL (WHAT) done, E s elapsed, ETA R s", where
/// `describe(index)` says WHAT; every `every`-th run and the last.
exec::ProgressFunction BatchProgress(const ProgressSink& say, const std::string& label,
                                     std::function<std::string(std::size_t)> describe, std::size_t every = 1);

/// Says when --threads asked for more threads than the executor runs at once.
void NoteThreads(const ProgressSink& say, unsigned requested, const exec::Executor& executor);

/// "LABEL: generation G/T, N evaluations, best FC, best RE, hypervolume, wall, ETA".
void SayGeneration(const ProgressSink& say, const std::string& label, const optimizer::EvolutionSession& session);

}  // namespace firetrack::workflow
