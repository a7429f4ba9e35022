// How the inkline program asks the kernel for memory.
//
// A frame's big arrays (a million-triangle mesh's positions, faces and edges, the ID image's
// pixels, hatching's images) are written front to back right after they are allocated. The
// kernel maps fresh memory a 4 KiB page at a time, a page fault each, and zeroes it; on a
// virtual machine a fault costs microseconds, and they were about 40 % of the 1 M-triangle
// frame at 2048² and of a hatched 640×480 frame (docs/performance.md, "Memory"). Two rules:
//
// - Freed memory is kept for the next frame instead of being given back to the kernel and
//   faulted in again: blocks below kMmapThresholdBytes come from malloc's heap, and its top
//   is not trimmed below kTrimThresholdBytes. (The peak is the same; the process does not
//   shrink after it until it ends.)
// - A block of at least a huge page (2 MiB) starts on one, spans whole ones, and asks for
//   transparent huge pages (madvise MADV_HUGEPAGE; the kernel's usual setting gives them only
//   to memory that asks), so it is mapped 2 MiB a fault. glibc's `glibc.malloc.hugetlb=1`
//   tunable does the same for all of malloc.
//
// Only the inkline program, its tests and benchmarks link this file (a program using the
// libraries keeps its own allocator), and not in the sanitizer builds, whose run-times own
// malloc and operator new (CMakeLists.txt). A kernel without transparent huge pages ignores
// the advice.
#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>

namespace {

constexpr int kMmapThresholdBytes = 32 << 20;  // glibc's largest: bigger blocks are mapped
constexpr int kTrimThresholdBytes = 1 << 30;   // free heap kept at its top

const bool kept_for_reuse = [] {
  mallopt(M_MMAP_THRESHOLD, kMmapThresholdBytes);
  mallopt(M_TRIM_THRESHOLD, kTrimThresholdBytes);
  return true;
}();

// Smallest block put on huge pages [bytes]: one huge page.
constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

// A block of at least kHugePageBytes starts on a huge page and spans whole ones, so that none
// of it is left to 4 KiB faults at a ragged start or end, and asks for huge pages. (glibc's
// aligned_alloc takes it from an mmap'd chunk a huge page longer, or from its heap; free()
// gives it back either way. The untouched alignment slack costs no memory.)
void* allocate_huge(std::size_t n) {
  if (n > SIZE_MAX - kHugePageBytes) return nullptr;
  const std::size_t bytes = (n + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
  void* p = std::aligned_alloc(kHugePageBytes, bytes);
  if (p != nullptr) madvise(p, bytes, MADV_HUGEPAGE);
  return p;
}

void* allocate(std::size_t n) {
  void* p;
  while ((p = n >= kHugePageBytes ? allocate_huge(n) : std::malloc(n == 0 ? 1 : n)) == nullptr) {
    const std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
  return p;
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
