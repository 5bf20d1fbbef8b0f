// MeanValueCache: mean value maps remembered by their exact input.
//
// Site insertion builds the patch layout again after every round that judges a valid T, and the
// edge flips build it once more at the end. Most cells and patches come out the same each time
// (the same faces, positions and boundary), so their maps can be reused. A map is found by a hash
// of its whole input and given back only when the input equals the stored one value for value, so
// the result is exactly what meanValueParametrization would compute. The cache keeps the maps
// asked for since the last nextBuild() and in the build before; older ones are dropped.
#ifndef tqm_MeanValueCache_h
#define tqm_MeanValueCache_h

#include "MeanValueParametrization.h"

#include <cstddef>
#include <mutex>
#include <unordered_map>

namespace tqm
{

class MeanValueCache
{
public:
  /// meanValueParametrization of this input: the stored map when there is one, else computed
  /// (and stored when it succeeds). Several threads may ask at once (the map is computed outside
  /// the lock).
  Status parametrize(const std::vector<Eigen::Vector3d>& V,
    const std::vector<std::array<int, 3>>& F,
    const std::vector<int>& boundary,
    const Eigen::MatrixX2d& boundaryUV,
    Eigen::MatrixX2d& UV,
    EdgeWeights weights);

  /// Starts a new build: the maps not asked for in the build now ending are dropped.
  void nextBuild();

  int hits() const { return this->Hits; }
  int misses() const { return this->Misses; }

private:
  struct Entry
  {
    std::vector<Eigen::Vector3d> V;
    std::vector<std::array<int, 3>> F;
    std::vector<int> Boundary;
    Eigen::MatrixX2d BoundaryUV;
    EdgeWeights Weights;
    Eigen::MatrixX2d UV;
  };
  std::unordered_multimap<std::size_t, Entry> Current, Previous;
  int Hits = 0, Misses = 0;
  std::mutex Lock; ///< over Current, Previous and the counts
};

/// meanValueParametrization, through `cache` when it is not null.
Status meanValueParametrization(MeanValueCache* cache,
  const std::vector<Eigen::Vector3d>& V,
  const std::vector<std::array<int, 3>>& F,
  const std::vector<int>& boundary,
  const Eigen::MatrixX2d& boundaryUV,
  Eigen::MatrixX2d& UV,
  EdgeWeights weights);

} // namespace tqm

#endif
