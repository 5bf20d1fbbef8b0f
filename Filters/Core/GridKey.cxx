#include "GridKey.h"

#include <algorithm>
#include <cstddef>

namespace tqm
{

void sortByKey(std::vector<std::pair<std::int64_t, int>>& pairs)
{
  constexpr int Bits = 16, Buckets = 1 << Bits;
  std::vector<std::pair<std::int64_t, int>> other(pairs.size());
  std::vector<size_t> start(Buckets + 1);
  for (int shift = 0; shift < 64; shift += Bits)
  {
    std::fill(start.begin(), start.end(), 0);
    for (const auto& p : pairs)
    {
      ++start[((p.first >> shift) & (Buckets - 1)) + 1];
    }
    if (start[1] == pairs.size())
    {
      continue; // every key has this digit 0 (the top one, mostly): nothing moves
    }
    for (int b = 0; b < Buckets; ++b)
    {
      start[b + 1] += start[b];
    }
    for (const auto& p : pairs)
    {
      other[start[(p.first >> shift) & (Buckets - 1)]++] = p;
    }
    pairs.swap(other);
  }
}

} // namespace tqm
