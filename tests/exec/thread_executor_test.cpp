// The batch seam's threaded executor (docs/design.md section 16): results by index, a failed job
// reported with its index, the same bits whatever the thread count.

#include "exec/thread_executor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "core/error.hpp"

namespace firetrack::exec {
namespace {

// 2000 steps of the logistic map x <- 3.9 x (1 - x) from the payload's first number: chaotic,
// so any change in the order or kind of floating-point operations shows in the last bits.
std::vector<double> Logistic(std::span<const double> p) {
  double x = p[0];
  for (int i = 0; i < 2000; ++i) x = 3.9 * x * (1.0 - x);
  return {x, p[0]};
}

std::vector<Payload> Starts(int n) {
  std::vector<Payload> payloads;
  for (int i = 0; i < n; ++i) payloads.push_back({0.1 + 0.8 * i / n});
  return payloads;
}

TEST(ThreadExecutorTest, ResultsAreInPayloadOrderWhateverFinishesFirst) {
  // The first jobs take longest, so on two threads they finish last.
  const std::vector<Payload> payloads = Starts(8);
  const JobFunction slow_first = [](std::span<const double> p) {
    std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(40 * (1.0 - p[0]))));
    return Logistic(p);
  };
  ThreadExecutor executor(2);
  const std::vector<JobResult> results = executor.Map(payloads, slow_first);
  ASSERT_EQ(results.size(), payloads.size());
  for (std::size_t i = 0; i < payloads.size(); ++i) {
    EXPECT_EQ(results[i].status, JobStatus::kOk);
    EXPECT_EQ(results[i].values, Logistic(payloads[i])) << i;
  }
}

TEST(ThreadExecutorTest, OneAndTwoThreadsGiveTheSameBits) {
  const std::vector<Payload> payloads = Starts(64);
  ThreadExecutor one(1), two(2);
  const std::vector<JobResult> a = one.Map(payloads, Logistic);
  const std::vector<JobResult> b = two.Map(payloads, Logistic);
  for (std::size_t i = 0; i < payloads.size(); ++i) EXPECT_EQ(a[i].values, b[i].values) << i;
}

TEST(ThreadExecutorTest, AFailedJobIsReportedWithItsIndexAndTheOthersStillRun) {
  const JobFunction job = [](std::span<const double> p) -> std::vector<double> {
    if (p[0] == 3.0) throw core::RunError("the potential field is not finite");
    if (p[0] == 5.0) throw std::invalid_argument("bad override");
    return {2.0 * p[0]};
  };
  std::vector<Payload> payloads;
  for (int i = 0; i < 7; ++i) payloads.push_back({static_cast<double>(i)});
  ThreadExecutor executor(2);
  const std::vector<JobResult> results = executor.Map(payloads, job);
  for (int i = 0; i < 7; ++i) {
    if (i == 3 || i == 5) continue;
    EXPECT_EQ(results[i].status, JobStatus::kOk);
    EXPECT_EQ(results[i].values, std::vector<double>{2.0 * i});
  }
  EXPECT_EQ(results[3].status, JobStatus::kRunFailure);
  EXPECT_EQ(results[3].error, "the potential field is not finite");
  EXPECT_TRUE(results[3].values.empty());
  EXPECT_EQ(results[5].status, JobStatus::kError);
  EXPECT_EQ(results[5].error, "bad override");

  // Only kError is fatal by default; the lowest index wins.
  try {
    ThrowOnError(results, false, [](std::size_t i) { return "run " + std::to_string(i); });
    FAIL() << "no JobError";
  } catch (const JobError& e) {
    EXPECT_EQ(e.index(), 5u);
    EXPECT_STREQ(e.what(), "job 5: run 5: bad override");
  }
  try {
    ThrowOnError(results, true);
    FAIL() << "no JobError";
  } catch (const JobError& e) {
    EXPECT_EQ(e.index(), 3u);
    EXPECT_STREQ(e.what(), "job 3: the potential field is not finite");
  }
}

TEST(ThreadExecutorTest, ProgressCountsEveryJobOnceAndNeverRunsTwiceAtOnce) {
  const std::vector<Payload> payloads = Starts(20);
  std::atomic<int> inside{0};
  bool overlapped = false;
  std::vector<std::size_t> done_seen, index_seen;
  ThreadExecutor executor(2);
  executor.Map(payloads, Logistic, [&](std::size_t done, std::size_t total, std::size_t index) {
    if (inside.fetch_add(1) != 0) overlapped = true;
    EXPECT_EQ(total, payloads.size());
    done_seen.push_back(done);
    index_seen.push_back(index);
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    inside.fetch_sub(1);
  });
  EXPECT_FALSE(overlapped);
  ASSERT_EQ(done_seen.size(), payloads.size());
  for (std::size_t k = 0; k < done_seen.size(); ++k) EXPECT_EQ(done_seen[k], k + 1);
  std::sort(index_seen.begin(), index_seen.end());
  for (std::size_t k = 0; k < index_seen.size(); ++k) EXPECT_EQ(index_seen[k], k);
}

TEST(ThreadExecutorTest, RunsAsManyJobsAtOnceAsItHasThreadsAndNoMore) {
  for (unsigned threads : {1u, 2u}) {
    std::atomic<int> running{0}, most{0};
    const JobFunction job = [&](std::span<const double> p) {
      const int now = running.fetch_add(1) + 1;
      int seen = most.load();
      while (now > seen && !most.compare_exchange_weak(seen, now)) {
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      running.fetch_sub(1);
      return std::vector<double>{p[0]};
    };
    ThreadExecutor executor(threads);
    EXPECT_EQ(executor.concurrency(), static_cast<int>(threads));
    executor.Map(Starts(12), job);
    EXPECT_EQ(most.load(), static_cast<int>(threads)) << threads << " threads";
  }
}

TEST(ThreadExecutorTest, MoreThreadsThanTheMachineRunsAreAsManyAsItRuns) {
  // TBB runs at most its default concurrency at once (the CPUs this process may use); an
  // executor asked for 1000 runs that many, as one asked for "one per hardware thread".
  const ThreadExecutor all(0), many(1000);
  EXPECT_EQ(many.concurrency(), all.concurrency());
  EXPECT_GE(many.concurrency(), 1);
  EXPECT_LE(many.concurrency(), static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
}

TEST(ThreadExecutorTest, JobsAreHandedOutInIndexOrder) {
  // Each worker takes the next job not yet taken: one thread starts them 0, 1, 2, ...; two
  // start 0 and 1 first. A batch that puts its longest jobs first is therefore balanced.
  for (unsigned threads : {1u, 2u}) {
    std::mutex m;
    std::vector<int> started;
    const JobFunction job = [&](std::span<const double> p) {
      {
        const std::lock_guard lock(m);
        started.push_back(static_cast<int>(p[0]));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      return std::vector<double>{p[0]};
    };
    std::vector<Payload> payloads;
    for (int i = 0; i < 10; ++i) payloads.push_back({static_cast<double>(i)});
    ThreadExecutor executor(threads);
    executor.Map(payloads, job);
    ASSERT_EQ(started.size(), 10u);
    if (threads == 1) {
      for (int i = 0; i < 10; ++i) EXPECT_EQ(started[i], i);
    } else {
      EXPECT_EQ(std::min(started[0], started[1]), 0);
      EXPECT_EQ(std::max(started[0], started[1]), 1);
    }
  }
}

TEST(ThreadExecutorTest, AnEmptyBatchGivesNoResults) {
  ThreadExecutor executor(2);
  EXPECT_TRUE(executor.Map({}, Logistic).empty());
}

}  // namespace
}  // namespace firetrack::exec
