// src/cli/memory.cpp, the program's allocator, which this test program links too: large blocks
// start on a huge page and ask for huge pages; freed memory is used again without faults.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr size_t kHugePage = size_t{2} << 20;

// Minor page faults of this thread so far.
long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return u.ru_minflt;
}

// The kernel's transparent huge page mode: "always", "madvise" or "never" ("" if unknown).
std::string thp_mode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string all;
  std::getline(in, all);
  const size_t a = all.find('['), b = all.find(']');
  return a == std::string::npos || b == std::string::npos ? "" : all.substr(a + 1, b - a - 1);
}

// AnonHugePages [kB] of the mapping of /proc/self/smaps that holds address p.
long huge_kb_at(const void* p) {
  std::ifstream in("/proc/self/smaps");
  const uintptr_t at = reinterpret_cast<uintptr_t>(p);
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-') {  // a mapping's first line: LO-HI ...
      inside = lo <= at && at < hi;
    } else if (inside && line.rfind("AnonHugePages:", 0) == 0) {
      return std::stol(line.substr(14));
    }
  }
  return -1;
}

}  // namespace

#if !INKLINE_PROGRAM_ALLOCATOR
TEST(memory, left_to_the_sanitizer) { GTEST_SKIP() << "the sanitizers own malloc and operator new"; }
#else

TEST(memory, a_large_block_starts_on_a_huge_page) {
  for (size_t bytes : {kHugePage, 3 * kHugePage + 5, 40 * kHugePage}) {
    std::vector<char> v(bytes);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(v.data()) % kHugePage, 0u) << bytes << " bytes";
  }
  std::vector<char> small(1000);
  EXPECT_NE(small.data(), nullptr);
}

TEST(memory, a_large_block_is_mapped_on_huge_pages) {
  const std::string mode = thp_mode();
  if (mode != "always" && mode != "madvise") GTEST_SKIP() << "transparent huge pages: " << mode;
  std::vector<char> v(8 * kHugePage, 1);
  EXPECT_GE(huge_kb_at(v.data()), 2048) << "no huge page in the block's mapping";
}

TEST(memory, freed_memory_is_used_again_without_faults) {
  const size_t bytes = 12 * kHugePage;  // below the mmap threshold: from the heap
  {
    std::vector<char> first(bytes, 1);
  }
  const long before = minor_faults();
  std::vector<char> again(bytes, 2);
  EXPECT_LE(minor_faults() - before, 2) << "the freed block was given back and faulted in again";
}

#endif
