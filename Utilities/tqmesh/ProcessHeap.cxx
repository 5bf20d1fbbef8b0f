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
  auto* const begin = static_cast<char*>(sbrk(0));
  void* volatile probe = std::malloc(std::size_t(16) << 20); // volatile: not optimized away
  auto* const end = static_cast<char*>(sbrk(0));
  std::free(probe);
  constexpr std::uintptr_t hugePage = std::uintptr_t(2) << 20;
  auto* const first = reinterpret_cast<char*>(
    (reinterpret_cast<std::uintptr_t>(begin) + hugePage - 1) & ~(hugePage - 1));
  // The heap did not grow where sbrk says (malloc fell back to mapping memory): nothing to mark.
  if (begin == reinterpret_cast<char*>(-1) || end <= first)
  {
    return false;
  }
  return madvise(first, static_cast<std::size_t>(end - first), MADV_HUGEPAGE) == 0;
#else
  (void)reserve;
  return false;
#endif
}

} // namespace tqmesh
