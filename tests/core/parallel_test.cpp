// run_chunks: every item once, chunks joined in order whatever the thread count, errors
// carried back to the caller; the helper threads kept between calls.
#include <gtest/gtest.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <mutex>
#include <numeric>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/parallel.h"

namespace {

using namespace inkline;

struct ThreadCount {  // sets the count for one test, then gives the default back
  explicit ThreadCount(int n) { set_thread_count(n); }
  ~ThreadCount() { set_thread_count(0); }
};

// The items [0, n) of each chunk, each chunk writing only its own range.
std::vector<size_t> visit_all(size_t n, size_t min_items, Chunks* used = nullptr) {
  const Chunks c = split_work(n, min_items);
  if (used) *used = c;
  std::vector<size_t> seen(n, 0);
  run_chunks(c, [&](size_t i) {
    for (size_t k = c.begin(i); k < c.end(i); ++k) seen[k] += k + 1;
  });
  return seen;
}

}  // namespace

TEST(parallel, chunks_cover_every_item_once_and_in_order) {
  for (int threads : {1, 2, 3, 8}) {
    ThreadCount t(threads);
    for (size_t n : {0u, 1u, 7u, 64u, 1000u, 12345u}) {
      Chunks c;
      const std::vector<size_t> seen = visit_all(n, 10, &c);
      for (size_t k = 0; k < n; ++k) ASSERT_EQ(seen[k], k + 1) << "n " << n << " threads " << threads;
      ASSERT_GE(c.count, 1u);
      EXPECT_EQ(c.begin(0), 0u);
      EXPECT_EQ(c.end(c.count - 1), n);
      for (size_t i = 0; i + 1 < c.count; ++i) EXPECT_EQ(c.end(i), c.begin(i + 1));
      if (threads == 1 || n < 20) {
        EXPECT_EQ(c.count, 1u) << "no thread for little work";
      }
      for (size_t i = 0; i < c.count && c.count > 1; ++i) EXPECT_GE(c.end(i) - c.begin(i), 10u);
    }
  }
}

TEST(parallel, more_than_one_thread_cuts_large_work_into_chunks) {
  ThreadCount t(2);
  Chunks c;
  visit_all(100000, 100, &c);
  EXPECT_GT(c.count, 2u) << "several chunks a thread";
  ThreadCount one(1);
  visit_all(100000, 100, &c);
  EXPECT_EQ(c.count, 1u);
}

TEST(parallel, the_lowest_chunks_exception_reaches_the_caller) {
  ThreadCount t(2);
  const Chunks c = split_work(1000, 10);
  ASSERT_GT(c.count, 3u);
  try {
    run_chunks(c, [&](size_t i) {
      if (i == 2 || i == 3) throw std::runtime_error("chunk " + std::to_string(i));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "chunk 2");
  }
}

TEST(parallel, zero_means_one_thread_per_core) {
  ThreadCount t(0);
  EXPECT_GE(thread_count(), 1);
  set_thread_count(3);
  EXPECT_EQ(thread_count(), 3);
}

TEST(parallel, helper_threads_are_kept_from_one_call_to_the_next) {
  ThreadCount t(2);
  const Chunks c = split_work(100000, 100);
  ASSERT_GT(c.count, 1u);
  std::mutex m;
  std::set<pid_t> threads;  // kernel thread ids, not reused while the process runs
  for (int call = 0; call < 50; ++call)
    run_chunks(c, [&](size_t) {
      std::this_thread::sleep_for(std::chrono::microseconds(20));  // long enough for a helper to join
      std::lock_guard<std::mutex> lock(m);
      threads.insert(pid_t(syscall(SYS_gettid)));
    });
  // The helpers are the pool's: at most one for each thread that any call of this program has
  // asked for (up to 8, above), where a thread started per call would make about 50.
  EXPECT_GE(threads.size(), 2u) << "a helper took part";
  EXPECT_LE(threads.size(), 8u) << "a thread started per call";
}

TEST(parallel, a_call_from_a_body_or_another_thread_runs_every_chunk) {
  ThreadCount t(3);
  const Chunks outer = split_work(64, 1), inner = split_work(1000, 10);
  std::vector<std::vector<size_t>> sums(outer.count);
  run_chunks(outer, [&](size_t i) {  // nested: the inner calls run on their caller
    std::vector<size_t> seen(inner.count, 0);
    run_chunks(inner, [&](size_t j) { seen[j] += j + 1; });
    sums[i] = seen;
  });
  for (const std::vector<size_t>& seen : sums)
    for (size_t j = 0; j < inner.count; ++j) ASSERT_EQ(seen[j], j + 1);
  // Two threads calling at once: one gets the pool, the other runs its chunks itself.
  std::vector<size_t> a = visit_all(50000, 10), b;
  std::thread other([&] { b = visit_all(50000, 10); });
  const std::vector<size_t> here = visit_all(50000, 10);
  other.join();
  EXPECT_EQ(here, a);
  EXPECT_EQ(b, a);
}

TEST(parallel, an_explicit_thread_count_may_exceed_the_default) {
  ThreadCount t(1);
  Chunks c;
  c.items = c.count = 6;
  std::vector<int> ran(6, 0);
  run_chunks(c, 3, [&](size_t i) { ++ran[i]; });
  EXPECT_EQ(ran, std::vector<int>(6, 1));
}
