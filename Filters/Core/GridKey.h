// GridKey: the cells of a uniform grid as integer keys, and (key, index) pairs sorted by key: how
// the surface projector bins its faces and orders its queries, and how samples are thinned to one
// a cell.
#ifndef tqm_GridKey_h
#define tqm_GridKey_h

#include <cstdint>
#include <utility>
#include <vector>

namespace tqm
{

/// Cell (x, y, z) as a key of 21 bits an axis, each offset by 2^20 so that negative indices are
/// keys too: distinct for cells less than 2^21 apart along every axis.
inline std::int64_t gridKey(int x, int y, int z)
{
  const auto part = [](int i) { return static_cast<std::int64_t>(i + (1 << 20)) & 0x1FFFFF; };
  return (part(x) << 42) | (part(y) << 21) | part(z);
}

/// Sorts (key, index) pairs by key, keeping their order within a key: as std::sort of the pairs
/// when they come in increasing index order, but by radix (16 bits a pass over the keys' 63),
/// some 8 times fewer instructions than std::sort at 200K pairs.
void sortByKey(std::vector<std::pair<std::int64_t, int>>& pairs);

} // namespace tqm

#endif
