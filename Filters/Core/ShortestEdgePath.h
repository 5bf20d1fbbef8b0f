// ShortestEdgePath: the shortest path along mesh edges between two vertices (Dijkstra, Euclidean
// edge lengths). Ties are broken by vertex index, so the path depends only on the mesh.
#ifndef tqm_ShortestEdgePath_h
#define tqm_ShortestEdgePath_h

#include "SurfaceMesh.h"

#include <vector>

namespace tqm
{

/// @param[in] mesh  the mesh
/// @param[in] source, target  vertex indices
/// @param[out] path  the vertices from source to target inclusive (just {source} when they are
/// equal)
/// @return false when target cannot be reached from source (path is then empty)
bool shortestEdgePath(const SurfaceMesh& mesh, int source, int target, std::vector<int>& path);

/// Length of a vertex path.
double pathLength(const SurfaceMesh& mesh, const std::vector<int>& path);

} // namespace tqm

#endif
