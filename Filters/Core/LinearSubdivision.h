// LinearSubdivision: every triangle split into four at its edge midpoints.
//
// Vertex i of the input stays vertex i; the midpoint of edge e becomes vertex #V + e. The refined
// surface is the same piecewise-linear surface, so features given by vertex ids keep their meaning,
// and an edge path of the input is, through the midpoints, the shortest edge path of the output
// between the same vertices. Used where the mesh is too coarse for the features (several junctions
// inside one triangle).
#ifndef tqm_LinearSubdivision_h
#define tqm_LinearSubdivision_h

#include "SurfaceMesh.h"

namespace tqm
{

/// @param[in] mesh  the surface
/// @param[out] refined  4 #F triangles, oriented like their parents
Status linearSubdivision(const SurfaceMesh& mesh, SurfaceMesh& refined);

} // namespace tqm

#endif
