#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace inkline {
namespace {

std::atomic<int> g_threads{0};  // 0: one per core

constexpr size_t kChunksPerThread = 8;

// Threads kept waiting for work, so that a stage pays no thread start (tens of microseconds
// each, a frame's visibility a few hundred) every time it runs. One job at a time: the caller
// takes items too, and the helpers woken for it take the rest as they get to run, so a helper
// that starts late (a busy machine) finds less to do instead of being waited for. A second
// run while one is going (another thread's, or a body's own) is refused, and the caller then
// runs its items alone. The pool lives as long as the process: its threads block on the
// condition variable until it ends (never joined, so exit() from anywhere cannot wait on them).
class WorkerPool {
 public:
  static WorkerPool& instance() {
    static WorkerPool* pool = new WorkerPool;  // never destroyed: see above
    return *pool;
  }

  // Calls item(i) for every i in [0, n) once, on this thread and up to `helpers` others;
  // returns when all have run, true. False (nothing run) when a job is already going.
  // item must not throw.
  bool run(size_t n, size_t helpers, const std::function<void(size_t)>& item) {
    if (busy_.exchange(true)) return false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      while (threads_ < helpers && start_thread()) {
      }
      job_ = &item;
      items_ = n;
      next_ = 0;
      wanted_ = std::min(helpers, threads_);
      ++generation_;
    }
    wake_.notify_all();
    take_items(item, n);
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wanted_ = 0;  // a helper not yet awake stays out of this job
      done_.wait(lock, [&] { return working_ == 0; });
      job_ = nullptr;
    }
    busy_ = false;
    return true;
  }

 private:
  void take_items(const std::function<void(size_t)>& item, size_t n) {
    for (size_t i; (i = next_.fetch_add(1)) < n;) item(i);
  }

  bool start_thread() {  // with mutex_ held
    try {
      std::thread(&WorkerPool::serve, this).detach();
    } catch (const std::system_error&) {
      return false;  // no more threads to be had: fewer helpers
    }
    ++threads_;
    return true;
  }

  void serve() {
    uint64_t seen = 0;
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return generation_ != seen && wanted_ > 0; });
      seen = generation_;
      --wanted_;
      ++working_;
      const std::function<void(size_t)>& item = *job_;
      const size_t n = items_;
      lock.unlock();
      take_items(item, n);
      lock.lock();
      if (--working_ == 0) done_.notify_one();
    }
  }

  std::atomic<bool> busy_{false};
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  size_t threads_ = 0;  // started, all alive
  // The job (under mutex_, but for next_):
  const std::function<void(size_t)>* job_ = nullptr;
  size_t items_ = 0;
  std::atomic<size_t> next_{0};
  size_t wanted_ = 0;   // helpers still to join it
  size_t working_ = 0;  // helpers in it
  uint64_t generation_ = 0;
};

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
  run_chunks(c, thread_count(), body);
}

void run_chunks(const Chunks& c, int threads, const std::function<void(size_t chunk)>& body) {
  const size_t helpers = std::min(c.count, size_t(std::max(1, threads))) - (c.count > 0 ? 1 : 0);
  std::vector<std::exception_ptr> errors(c.count);
  auto one = [&](size_t i) {
    try {
      body(i);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  };
  if (helpers == 0 || !WorkerPool::instance().run(c.count, helpers, one))
    for (size_t i = 0; i < c.count; ++i) one(i);
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace inkline
