// MaximumWeightMatching: Edmonds' weighted matching (blossom algorithm, primal-dual) on a general
// graph, O(V^3), in exact integer arithmetic.
//
// Boost 1.74's maximum_weighted_matching hangs, errs or crashes on the graphs stage 3 needs (see
// the project's platform notes), so this is our own. The algorithm grows alternating trees from
// the unmatched vertices, shrinks odd cycles into blossoms and adjusts the dual variables
// (one per vertex, one per blossom) until an augmenting path of zero reduced cost appears; with
// MaximumCardinality it keeps going while any augmenting path exists, giving the heaviest among the
// matchings of largest size. Weights are integers; duals stay integers because the reduced cost of
// an edge is counted twice (u_i + u_j - 2 w).
#ifndef tqm_MaximumWeightMatching_h
#define tqm_MaximumWeightMatching_h

#include <cstdint>
#include <vector>

namespace tqm
{

struct WeightedEdge
{
  int U = 0, V = 0;
  std::int64_t Weight = 0;
};

enum class MatchingObjective
{
  MaximumWeight,                   ///< heaviest matching of any size
  MaximumWeightMaximumCardinality, ///< heaviest among the largest matchings
};

/// A maximum weight matching.
/// @param[in] vertexCount  vertices 0 .. vertexCount - 1
/// @param[in] edges  no self-loops; weights up to 2^50 in magnitude
/// @param[in] objective  see MatchingObjective
/// @return per vertex its partner, or -1 when unmatched
std::vector<int> maximumWeightMatching(int vertexCount,
  const std::vector<WeightedEdge>& edges,
  MatchingObjective objective);

} // namespace tqm

#endif
