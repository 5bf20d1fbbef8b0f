// SampleThinning: a sparser set of surface samples, one per cell of a uniform grid.
//
// Stage 4 keeps the quads within a distance of every input vertex. Before a coarse-to-fine split
// the coarse quads are k times larger than the output's, and a dense input puts dozens of its
// vertices on each: checking them all after every move was half of the coarse smoothing's time on
// a 288K-vertex input. The coarse mesh only has to come near the surface (the split mesh is held
// to every vertex), so it is checked against the first vertex of each grid cell instead.
#ifndef tqm_SampleThinning_h
#define tqm_SampleThinning_h

#include <Eigen/Core>

#include <vector>

namespace tqm
{

/// The points that come first (lowest index) in their cell of a grid of cubes `spacing` wide
/// (at least 1 / (2^21 - 1) of the points' extent), in index order; all of them when `spacing` is
/// not positive.
std::vector<Eigen::Vector3d> onePerCell(const std::vector<Eigen::Vector3d>& points, double spacing);

} // namespace tqm

#endif
