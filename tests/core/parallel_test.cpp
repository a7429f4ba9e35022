// run_chunks: every item once, chunks joined in order whatever the thread count, errors
// carried back to the caller.
#include <gtest/gtest.h>

#include <numeric>
#include <stdexcept>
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
