// keep_freed_heap_memory (glibc): a 64 MB block, above the largest mmap threshold glibc allows
// (32 MB), comes from the heap, and freeing it leaves the memory in the process.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "pfem/heap_policy.hpp"

namespace tf::pfem {
namespace {

TEST(HeapPolicy, ServesLargeBlocksFromTheHeapAndKeepsThemWhenFreed) {
#if !defined(__GLIBC__)
  GTEST_SKIP() << "the policy is glibc's mallopt";
#else
  keep_freed_heap_memory();
  constexpr std::size_t size = std::size_t{64} << 20;
  const struct mallinfo2 before = mallinfo2();
  char* volatile block = static_cast<char*>(std::malloc(size));
  ASSERT_NE(block, nullptr);
  std::memset(block, 1, size);
  const struct mallinfo2 held = mallinfo2();
  EXPECT_EQ(held.hblkhd, before.hblkhd) << "the block was mmapped";
  EXPECT_GE(held.arena, before.arena + size);
  std::free(block);
  const struct mallinfo2 after = mallinfo2();
  EXPECT_GE(after.arena, before.arena + size) << "the heap was trimmed";
#endif
}

}  // namespace
}  // namespace tf::pfem
