#include "MeanValueCache.h"

#include <cstdint>
#include <cstring>

namespace tqm
{

namespace
{
/// Mixes the bits of `value` into `hash` (by bits, so that only equal inputs collide by design).
template<typename T>
void mix(std::size_t& hash, const T& value)
{
  std::uint64_t bits = 0;
  static_assert(sizeof(T) <= sizeof(bits), "one word at most");
  std::memcpy(&bits, &value, sizeof(T));
  hash ^= std::hash<std::uint64_t>()(bits) + 0x9e3779b97f4a7c15ull + (hash << 6) + (hash >> 2);
}

std::size_t inputHash(const std::vector<Eigen::Vector3d>& V,
  const std::vector<std::array<int, 3>>& F,
  const std::vector<int>& boundary,
  const Eigen::MatrixX2d& boundaryUV,
  EdgeWeights weights)
{
  std::size_t hash = V.size();
  mix(hash, static_cast<int>(weights));
  for (const Eigen::Vector3d& p : V)
  {
    mix(hash, p.x());
    mix(hash, p.y());
    mix(hash, p.z());
  }
  for (const auto& f : F)
  {
    mix(hash, f[0]);
    mix(hash, f[1]);
    mix(hash, f[2]);
  }
  for (int b : boundary)
  {
    mix(hash, b);
  }
  for (Eigen::Index i = 0; i < boundaryUV.size(); ++i)
  {
    mix(hash, boundaryUV.data()[i]);
  }
  return hash;
}
} // namespace

Status MeanValueCache::parametrize(const std::vector<Eigen::Vector3d>& V,
  const std::vector<std::array<int, 3>>& F,
  const std::vector<int>& boundary,
  const Eigen::MatrixX2d& boundaryUV,
  Eigen::MatrixX2d& UV,
  EdgeWeights weights)
{
  const std::size_t hash = inputHash(V, F, boundary, boundaryUV, weights);
  const auto same = [&](const Entry& e)
  {
    return e.Weights == weights && e.V == V && e.F == F && e.Boundary == boundary &&
      e.BoundaryUV.rows() == boundaryUV.rows() && e.BoundaryUV == boundaryUV;
  };
  {
    const std::lock_guard<std::mutex> guard(this->Lock);
    for (auto* generation : { &this->Current, &this->Previous })
    {
      const auto [begin, end] = generation->equal_range(hash);
      for (auto it = begin; it != end; ++it)
      {
        if (same(it->second))
        {
          ++this->Hits;
          UV = it->second.UV;
          if (generation == &this->Previous)
          {
            this->Current.emplace(hash, std::move(it->second));
            this->Previous.erase(it);
          }
          return Status();
        }
      }
    }
    ++this->Misses;
  }
  if (Status st = meanValueParametrization(V, F, boundary, boundaryUV, UV, weights); !st)
  {
    return st;
  }
  const std::lock_guard<std::mutex> guard(this->Lock);
  this->Current.emplace(hash, Entry{ V, F, boundary, boundaryUV, weights, UV });
  return Status();
}

void MeanValueCache::nextBuild()
{
  this->Previous = std::move(this->Current);
  this->Current.clear();
}

Status meanValueParametrization(MeanValueCache* cache,
  const std::vector<Eigen::Vector3d>& V,
  const std::vector<std::array<int, 3>>& F,
  const std::vector<int>& boundary,
  const Eigen::MatrixX2d& boundaryUV,
  Eigen::MatrixX2d& UV,
  EdgeWeights weights)
{
  return cache ? cache->parametrize(V, F, boundary, boundaryUV, UV, weights)
               : meanValueParametrization(V, F, boundary, boundaryUV, UV, weights);
}

} // namespace tqm
