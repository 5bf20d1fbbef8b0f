#include "ProcessHeap.h"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace tqmesh
{

std::size_t defaultHeapReserve()
{
  constexpr std::uint64_t GiB = std::uint64_t(1) << 30;
  constexpr std::uint64_t largestPad = INT_MAX; // M_TOP_PAD is an int
#if defined(__GLIBC__)
  const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
  const std::uint64_t memory = pages > 0 && pageSize > 0
    ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize)
    : 2 * GiB;
  return static_cast<std::size_t>(std::clamp(memory / 2, GiB, largestPad));
#else
  return static_cast<std::size_t>(GiB);
#endif
}

bool configureProcessHeap(std::size_t reserve)
{
#if defined(__GLIBC__) && defined(MADV_HUGEPAGE)
  // Every block from the heap, and the heap never trimmed: a freed block is reused, not unmapped.
  if (!mallopt(M_MMAP_MAX, 0) || !mallopt(M_TRIM_THRESHOLD, -1))
  {
    return false;
  }
  // Grow the heap ahead: one allocation larger than the free top makes malloc extend it by the
  // allocation plus the pad.
  const int pad = static_cast<int>(std::min<std::size_t>(reserve, INT_MAX));
  if (!mallopt(M_TOP_PAD, pad))
  {
    return false;
  }
  const auto begin = reinterpret_cast<std::uintptr_t>(sbrk(0));
  void* volatile probe = std::malloc(std::size_t(16) << 20); // volatile: not optimized away
  const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0));
  std::free(probe);
  // Later growth in small steps again: a request of the reserve each time could fail where memory
  // is limited (strict overcommit, RLIMIT_DATA), and malloc would fall back to mapping.
  mallopt(M_TOP_PAD, 2 << 20);
  constexpr std::uintptr_t hugePage = std::uintptr_t(2) << 20;
  const std::uintptr_t first = (begin + hugePage - 1) & ~(hugePage - 1);
  constexpr auto failed = static_cast<std::uintptr_t>(-1); // what sbrk returns on failure
  // The heap did not grow where sbrk says (malloc fell back to mapping memory): nothing to mark.
  if (begin == failed || end == failed || end <= first)
  {
    return false;
  }
  return madvise(reinterpret_cast<void*>(first), end - first, MADV_HUGEPAGE) == 0;
#else
  (void)reserve;
  return false;
#endif
}

} // namespace tqmesh
