#pragma once
// The benchmarks' clock: thread CPU time, not wall time. These machines are shared, and a
// descheduled thread should not count (what the thread runs still competes for caches and
// memory). A std::chrono clock, so durations and casts work as with steady_clock.

#include <time.h>

#include <chrono>

namespace firetrack::bench {

struct ThreadCpuClock {
  using duration = std::chrono::nanoseconds;
  using rep = duration::rep;
  using period = duration::period;
  using time_point = std::chrono::time_point<ThreadCpuClock, duration>;
  static constexpr bool is_steady = true;
  static time_point now() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return time_point(duration(static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec));
  }
};

}  // namespace firetrack::bench
