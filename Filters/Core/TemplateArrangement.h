// TemplateArrangement: which triangles of the base triangulation T are paired into quads (paper
// section 5.2-5.3).
//
// The restricted dual graph has a node per triangle of T and an edge per edge of T that two
// triangles share and that is not an alignment edge (a feature curve or a boundary segment, which
// quads must follow) nor ends at a vertex of only three triangles (pairing across it would leave a
// valence-2 point there, a flat corner; on the shared meshes this removes about 40 % of the folded
// quads), and, with ConvexPairsOnly, not shared by two triangles whose quad would have a corner
// of more than 172 degrees: the template's grid folds at such a corner. The angle is T's straight
// triangles' (smoothing moves the quad's sides), except where both of the quad's sides at the
// corner follow curves or the boundary: they fix the angle, and it is measured on the surface, in
// the patches (a concave corner between two curves shows only there). A matching on it pairs
// triangles: a pair gets the regular template (a quad whose diagonal is the shared edge), an
// unmatched triangle the singular one. The weight of a pair (paper Eq. 3-5) rewards a quad with
// right angles (o: the mean sine of its four corner angles) that is flat (p: (1 + n_a . n_b) / 2):
// w = exp(-Lambda (1 - (Mu o + (1 - Mu) p))).
#ifndef tqm_TemplateArrangement_h
#define tqm_TemplateArrangement_h

#include "Status.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace tqm
{

enum class MatchingMode
{
  MaximumCardinality, ///< fewest singular triangles, weights ignored (Edmonds, Boost.Graph)
  MaximumWeight,      ///< the paper's: heaviest matching, whatever its size
  /// Heaviest among the matchings of maximum cardinality: never more singular triangles than
  /// MaximumCardinality (each costs an extraordinary vertex), and the best quads among those.
  MaximumWeightOfMaximumCardinality,
};

struct TemplateArrangementOptions
{
  MatchingMode Mode = MatchingMode::MaximumWeightOfMaximumCardinality;
  /// Orthogonality against planarity, in [0, 1]. The paper's 0.5 gave corners 0-2 degrees less
  /// square on the shared cases, with as many or more extraordinary vertices.
  double Mu = 0.8;
  double Lambda = 10.0;        ///< sharpness of the weight, > 0
  bool ConvexPairsOnly = true; ///< never pair two triangles into a (nearly) non-convex quad
};

struct TemplateArrangement
{
  /// Per triangle of T: the triangle it is paired with, or -1 (singular).
  std::vector<int> Partner;
  /// The restricted dual graph's edges (triangle pairs, smaller first) and their weights.
  std::vector<std::array<int, 2>> DualEdges;
  std::vector<double> DualWeights;
  int PairCount = 0;
  int SingularCount = 0;
};

/// The weight of pairing triangles (a, b, c) and (b, a, d) across their edge (a, b).
double pairingWeight(const Eigen::Vector3d& a,
  const Eigen::Vector3d& b,
  const Eigen::Vector3d& c,
  const Eigen::Vector3d& d,
  const TemplateArrangementOptions& options);

/// Pairs the triangles of T.
/// @param[in] positions  base vertex positions
/// @param[in] triangles  T's triangles, consistently oriented
/// @param[in] cornerAngles  per triangle, its angles at its corners on the surface (radians)
/// @param[in] alignmentEdges  edges of T that must stay template edges (curves, boundary)
/// @param[in] options  see TemplateArrangementOptions
/// @param[out] arrangement  the pairing
Status arrangeTemplates(const std::vector<Eigen::Vector3d>& positions,
  const std::vector<std::array<int, 3>>& triangles,
  const std::vector<std::array<double, 3>>& cornerAngles,
  const std::vector<std::array<int, 2>>& alignmentEdges,
  const TemplateArrangementOptions& options,
  TemplateArrangement& arrangement);

} // namespace tqm

#endif
