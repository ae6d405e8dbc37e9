// configure_allocator undoes what libsuperlu_dist sets at load (no mapped blocks, no trimming):
// a freed large block must go back to the system. The test first applies superlu_dist's two
// settings itself, so it checks configure_allocator's effect even when PETSc is not linked.
#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "core/allocator.hpp"

namespace {

// Resident set of this process in KiB (Linux /proc).
long resident_kib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

// How much of a touched block of `mib` MiB stays resident after free, in KiB.
long resident_after_free(size_t mib) {
  const size_t kBytes = mib << 20;
  char* block = static_cast<char*>(std::malloc(kBytes));
  std::memset(block, 1, kBytes);
  asm volatile("" : : "r"(block) : "memory");  // the block escapes: the compiler may not elide it
  const long with_block = resident_kib();
  std::free(block);
  const long after = resident_kib();
  EXPECT_GT(with_block, static_cast<long>(kBytes >> 10)) << "the block was not resident: the measurement is void";
  return after - (with_block - static_cast<long>(kBytes >> 10));
}

}  // namespace

TEST(Allocator, FreedLargeBlocksReturnToTheSystem) {
  if (resident_kib() < 0) GTEST_SKIP() << "no /proc/self/status";
  mallopt(M_MMAP_MAX, 0);  // what libsuperlu_dist's static initializer does
  mallopt(M_TRIM_THRESHOLD, -1);
  // Sanity check of the measurement: with those settings the block stays (32 MiB = 32768 KiB;
  // half of it is far above the few KiB that other allocations move).
  EXPECT_GT(resident_after_free(32), 16384);
  tfsph::configure_allocator();
  // A larger block than the first, so the heap's free 32 MiB chunk cannot serve it.
  EXPECT_LT(resident_after_free(48), 16384);
}
