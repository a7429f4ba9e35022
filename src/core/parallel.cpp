#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace inkline {
namespace {

std::atomic<int> g_threads{0};  // 0: one per core

constexpr size_t kChunksPerThread = 8;

}  // namespace

void set_thread_count(int threads) { g_threads = std::max(0, threads); }

int thread_count() {
  const int t = g_threads.load();
  if (t > 0) return t;
  return int(std::max(1u, std::thread::hardware_concurrency()));
}

Chunks split_work(size_t n, size_t min_items) {
  Chunks c;
  c.items = n;
  const size_t threads = size_t(thread_count());
  min_items = std::max<size_t>(1, min_items);
  if (threads <= 1 || n < 2 * min_items) return c;
  c.count = std::clamp<size_t>(n / min_items, 1, threads * kChunksPerThread);
  return c;
}

void run_chunks(const Chunks& c, const std::function<void(size_t chunk)>& body) {
  const size_t threads = std::min(c.count, size_t(thread_count()));
  if (threads <= 1) {
    for (size_t i = 0; i < c.count; ++i) body(i);
    return;
  }
  std::atomic<size_t> next{0};
  std::vector<std::exception_ptr> errors(c.count);
  auto work = [&] {
    for (size_t i; (i = next.fetch_add(1)) < c.count;) {
      try {
        body(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> helpers;
  helpers.reserve(threads - 1);
  try {
    for (size_t t = 1; t < threads; ++t) helpers.emplace_back(work);
  } catch (const std::system_error&) {
    // No more threads to be had: those started and this one take every chunk.
  }
  work();
  for (std::thread& h : helpers) h.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace inkline
