#pragma once
// Work split over the machine's cores. A stage hands run_chunks a count of independent items
// (feature edges, image rows); each chunk is a contiguous range, chunks are taken in turn by
// up to thread_count() threads, and the stage combines the chunks' results in chunk order, so
// that its output does not depend on how many threads ran it (tests/core/parallel_test.cpp,
// and byte-identical files from --threads 1 and 2: tests/cli/threads_test.cpp).
#include <cstddef>
#include <functional>

namespace inkline {

/// Threads the stages may use: set once by the program (--threads; 0 = one per core, the
/// default). 1 runs every stage on the calling thread.
void set_thread_count(int threads);
int thread_count();

/// [begin, end) of chunk i of n items cut into `count` near-equal contiguous ranges.
struct Chunks {
  size_t items = 0, count = 1;
  size_t begin(size_t i) const { return items * i / count; }
  size_t end(size_t i) const { return items * (i + 1) / count; }
};

/// n items cut for the threads: one chunk when they are fewer than 2 × min_items (not worth a
/// thread) or when one thread runs; otherwise about 8 chunks a thread (a dense region does not
/// hold one thread up), each of at least min_items.
Chunks split_work(size_t n, size_t min_items);

/// Calls body(i) for every chunk i of c, on up to thread_count() threads (the caller's among
/// them), and returns when all have run. An exception thrown by a body is rethrown here (the
/// lowest chunk's, after every started chunk has finished).
void run_chunks(const Chunks& c, const std::function<void(size_t chunk)>& body);
/// The same on up to `threads` threads (the caller's among them) instead of thread_count().
/// The helper threads are kept from one call to the next (no thread is started per call); a
/// call made while another is running (from a body, or another thread) runs on its caller.
void run_chunks(const Chunks& c, int threads, const std::function<void(size_t chunk)>& body);

}  // namespace inkline
