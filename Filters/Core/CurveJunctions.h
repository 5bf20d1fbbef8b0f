// CurveJunctions: curves that end a few edges short of another curve, joined to it.
//
// Crease detectors stop a crease where its last edges fall below their angle threshold, so a
// crease that meets another one in the middle (a T-junction of a CAD model) often ends an edge or
// two before it. Left so, the end is a base vertex beside the other curve's long edge of T, and
// the triangle of T between them is a sliver: on fandisk's shared creases one such end, 0.032
// beside a crease 0.81 long (T's corners 171, 5 and 4 degrees), held 9 % of the quad mesh's corner
// deviation. joinCurveEnds() cuts the other curve at the vertex nearest to the end and adds a
// curve along the gap, so that the two meet as the model's edges do (fandisk: 12.1 -> 9.9
// degrees). The features keep every vertex they had; the new curve only adds one the quad mesh
// follows.
//
// An end e is joined to curve c when c does not pass through e, the shortest edge path from e to
// a vertex m inside c runs through vertices on no curve, site nor boundary and is at most three
// times as long as e's mean edge, and both parts of c at m are at least four times as long as that
// path (a true junction, not two ends close together). Ends are taken in increasing vertex order,
// each joined once, to the nearest such m (ties to the smaller vertex); the first part of c keeps
// its index, the second part and the new curve are appended.
#ifndef tqm_CurveJunctions_h
#define tqm_CurveJunctions_h

#include "FeatureSet.h"

#include <string>
#include <vector>

namespace tqm
{

/// Joins the curve ends of `input` that nearly meet another curve (see above), in place. Curves
/// whose control vertices cannot be resolved into a path are left for buildFeatureSet to report.
/// @param[in] mesh  the surface
/// @param[in,out] input  sites and curves as vertex ids
/// @param[out] notes  one line per join, for logs
void joinCurveEnds(const SurfaceMesh& mesh, FeatureInput& input, std::vector<std::string>& notes);

} // namespace tqm

#endif
