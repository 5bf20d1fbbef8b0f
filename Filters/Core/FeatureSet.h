// FeatureSet: the sites and curve segments that a quad mesh must follow, resolved on a mesh.
//
// Input (FeatureInput) is what a user gives, as mesh vertex ids: sites, and curves as lists of
// control vertices. buildFeatureSet() turns it into features, each a site (one vertex) or a curve
// segment (a path along mesh edges whose two ends become base-triangulation vertices):
//  - consecutive control vertices that are not adjacent are joined by the shortest edge path;
//  - a closed curve (first control vertex equal to the last) is cut into 3 segments of equal
//    length;
//  - every boundary loop of the mesh becomes curve segments (at least 3 per loop), cut where user
//    curves meet it and skipping the boundary edges that user curves already follow;
//  - a site on a boundary loop cuts the loop there instead of becoming a cell of its own, and a
//    curve that touches a boundary loop away from its ends is cut there;
//  - curves that cross or touch away from their ends are cut there (edge paths cross only at
//    common vertices), and so is a curve through a site, which then goes (the curve's end at its
//    vertex is a base vertex all the same);
//  - a segment joining the same two ends as an earlier one (which would make a double edge of the
//    base triangulation) is cut at its middle.
// Features are numbered sites first (in input order), then user curve segments, then boundary
// segments.
//
// Validation, each failure naming the feature: vertex id out of range, two sites on one vertex, a
// curve with fewer than two distinct points or no edge path, a self-intersecting curve, two curves
// along a common edge, a mesh component without features, fewer than 4 features.
#ifndef tqm_FeatureSet_h
#define tqm_FeatureSet_h

#include "Status.h"
#include "SurfaceMesh.h"

#include <string>
#include <vector>

namespace tqm
{

struct FeatureInput
{
  std::vector<int> Sites;
  std::vector<std::vector<int>> Curves;
  /// What was done on the user's behalf while reading them (curve ends joined), for logs; the
  /// feature set starts its notes with these.
  std::vector<std::string> Notes = {};
};

enum class FeatureKind
{
  Site,
  Curve,
  Boundary,
};

struct Feature
{
  FeatureKind Kind = FeatureKind::Site;
  /// A site: its vertex. A curve segment: its path, endpoints first and last.
  std::vector<int> Vertices;
  /// Index of the input site or curve, or of the boundary loop.
  int Source = 0;
  /// For a curve cut into segments (closed curve, boundary loop), the segment number; otherwise 0.
  int Segment = 0;
  /// Number of segments the source was cut into (1 when not cut).
  int SegmentCount = 1;
};

class FeatureSet
{
public:
  std::vector<Feature> Features;
  /// #V: the feature each vertex belongs to, or -1. A vertex shared by curve segments (a common
  /// endpoint) belongs to the first of them.
  std::vector<int> VertexFeature;
  /// What was done on the user's behalf (curves cut, boundary loops added), for logs.
  std::vector<std::string> Notes;

  int size() const { return static_cast<int>(this->Features.size()); }
  int siteCount() const;
  int curveCount() const { return this->size() - this->siteCount(); }

  /// A name for messages: "site 2", "curve 5", "curve 5 (segment 2 of 3)", "boundary loop 1
  /// (segment 1 of 3)".
  std::string describe(int feature) const;

  /// Every feature's vertices as a polyline of positions (a site: one point).
  std::vector<std::vector<Eigen::Vector3d>> paths(const Eigen::MatrixX3d& positions) const;
};

/// Joins control vertices into one edge path (shortest edge paths between consecutive ones);
/// fails, naming `name`, on unreachable hops and self-intersections.
Status curvePath(const SurfaceMesh& mesh,
  const std::vector<int>& controls,
  const std::string& name,
  std::vector<int>& path);

/// Resolves and validates features on a mesh (see the file comment).
/// @param[in] mesh  the surface
/// @param[in] input  sites and curve control points as vertex ids
/// @param[out] features  the features; unspecified when the status is an error
Status buildFeatureSet(const SurfaceMesh& mesh, const FeatureInput& input, FeatureSet& features);

} // namespace tqm

#endif
