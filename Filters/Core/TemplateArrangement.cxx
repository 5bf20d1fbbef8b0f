#include "TemplateArrangement.h"

#include "CornerAngle.h"
#include "MaximumWeightMatching.h"

#include <Eigen/Geometry>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/max_cardinality_matching.hpp>

#include <cmath>
#include <map>
#include <set>

namespace tqm
{

namespace
{
std::vector<int> cardinalityMatching(int n, const std::vector<std::array<int, 2>>& edges)
{
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
  Graph g(n);
  for (const auto& e : edges)
  {
    boost::add_edge(e[0], e[1], g);
  }
  std::vector<boost::graph_traits<Graph>::vertex_descriptor> mate(n);
  boost::edmonds_maximum_cardinality_matching(g, &mate[0]);
  std::vector<int> partner(n, -1);
  for (int v = 0; v < n; ++v)
  {
    if (mate[v] != boost::graph_traits<Graph>::null_vertex())
    {
      partner[v] = static_cast<int>(mate[v]);
    }
  }
  return partner;
}
} // namespace

double pairingWeight(const Eigen::Vector3d& a,
  const Eigen::Vector3d& b,
  const Eigen::Vector3d& c,
  const Eigen::Vector3d& d,
  const TemplateArrangementOptions& options)
{
  // The quad (a, d, b, c): corners c and d are single triangle corners, a and b the sums of two.
  const double o = (std::sin(cornerAngle(c, a, b)) + std::sin(cornerAngle(d, b, a)) +
                     std::sin(cornerAngle(a, b, c) + cornerAngle(a, d, b)) +
                     std::sin(cornerAngle(b, c, a) + cornerAngle(b, a, d))) /
    4.0;
  const Eigen::Vector3d na = (b - a).cross(c - a).normalized();
  const Eigen::Vector3d nb = (a - b).cross(d - b).normalized();
  const double p = 0.5 * (1.0 + na.dot(nb));
  return std::exp(-options.Lambda * (1.0 - (options.Mu * o + (1.0 - options.Mu) * p)));
}

Status arrangeTemplates(const std::vector<Eigen::Vector3d>& positions,
  const std::vector<std::array<int, 3>>& triangles,
  const std::vector<std::array<double, 3>>& cornerAngles,
  const std::vector<std::array<int, 2>>& alignmentEdges,
  const TemplateArrangementOptions& options,
  TemplateArrangement& arrangement)
{
  arrangement = TemplateArrangement();
  if (!(options.Lambda > 0.0) || !(options.Mu >= 0.0 && options.Mu <= 1.0))
  {
    return Status::Error("Lambda must be positive and Mu in [0, 1]");
  }
  if (cornerAngles.size() != triangles.size())
  {
    return Status::Error("corner angles are needed for every triangle of T");
  }
  std::set<std::pair<int, int>> aligned;
  for (const auto& e : alignmentEdges)
  {
    aligned.insert(std::minmax(e[0], e[1]));
  }
  // Directed edge (a, b) -> the triangle using it, for the partner across every edge.
  std::map<std::pair<int, int>, int> triangleOf;
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      triangleOf[{ triangles[t][c], triangles[t][(c + 1) % 3] }] = static_cast<int>(t);
    }
  }
  // A pair's shared edge costs each of its ends one quad: at a vertex of three triangles that
  // leaves a valence-2 point, a degenerate corner. Such edges are not matched.
  std::map<int, int> degree;
  for (const auto& t : triangles)
  {
    for (int v : t)
    {
      ++degree[v];
    }
  }
  std::vector<std::int64_t> scaled;
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = triangles[t][c], b = triangles[t][(c + 1) % 3];
      const auto other = triangleOf.find({ b, a });
      if (aligned.count(std::minmax(a, b)) || other == triangleOf.end() || degree[a] <= 3 ||
        degree[b] <= 3 || other->second <= static_cast<int>(t))
      {
        continue; // an alignment edge, a boundary, or seen from the other side
      }
      const int u = other->second;
      const auto& ut = triangles[u];
      const int dc = ut[0] != a && ut[0] != b ? 0 : (ut[1] != a && ut[1] != b ? 1 : 2);
      const int cv = triangles[t][(c + 2) % 3], d = ut[dc];
      const Eigen::Vector3d &pa = positions[a], &pb = positions[b], &pc = positions[cv],
                            &pd = positions[d];
      // The pair's corner at a sums t's corner c and u's corner at a (u = (b, a, d): b follows d).
      // Where both of the quad's sides there are alignment edges (curves, boundary), they fix that
      // angle, and the surface's (the patches') counts: a concave corner between two curves shows
      // only there.
      // Elsewhere smoothing moves the sides, and T's straight triangles judge better.
      const auto curvesAt = [&](int x)
      { return aligned.count(std::minmax(x, cv)) && aligned.count(std::minmax(x, d)); };
      const double atA = curvesAt(a) ? cornerAngles[t][c] + cornerAngles[u][(dc + 2) % 3]
                                     : cornerAngle(pa, pb, pc) + cornerAngle(pa, pd, pb);
      const double atB = curvesAt(b) ? cornerAngles[t][(c + 1) % 3] + cornerAngles[u][(dc + 1) % 3]
                                     : cornerAngle(pb, pc, pa) + cornerAngle(pb, pa, pd);
      constexpr double widestCorner = 3.0; // radians, about 172 degrees
      if (options.ConvexPairsOnly && (atA > widestCorner || atB > widestCorner))
      {
        continue;
      }
      const double w = pairingWeight(pa, pb, pc, pd, options);
      arrangement.DualEdges.push_back({ static_cast<int>(t), u });
      arrangement.DualWeights.push_back(w);
      scaled.push_back(std::llround(w * (1 << 30))); // w in (0, 1]: exact integers for the matcher
    }
  }
  const int n = static_cast<int>(triangles.size());
  if (options.Mode == MatchingMode::MaximumCardinality)
  {
    arrangement.Partner = cardinalityMatching(n, arrangement.DualEdges);
  }
  else
  {
    std::vector<WeightedEdge> edges;
    for (size_t k = 0; k < scaled.size(); ++k)
    {
      edges.push_back({ arrangement.DualEdges[k][0], arrangement.DualEdges[k][1], scaled[k] });
    }
    arrangement.Partner = maximumWeightMatching(n,
      edges,
      options.Mode == MatchingMode::MaximumWeight
        ? MatchingObjective::MaximumWeight
        : MatchingObjective::MaximumWeightMaximumCardinality);
  }
  for (int t = 0; t < n; ++t)
  {
    arrangement.PairCount += arrangement.Partner[t] > t;
    arrangement.SingularCount += arrangement.Partner[t] < 0;
  }
  return Status();
}

} // namespace tqm
