// EdgeKey: an unordered pair of vertex indices as one 64-bit number (the smaller index in the high
// half), so that sets, hash tables and sorted lists of edges compare plain integers.
#ifndef tqm_EdgeKey_h
#define tqm_EdgeKey_h

#include <algorithm>
#include <cstdint>

namespace tqm
{

/// The key of the edge between vertices a and b (either order), both non-negative.
inline std::uint64_t edgeKey(int a, int b)
{
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
    static_cast<std::uint32_t>(std::max(a, b));
}

} // namespace tqm

#endif
