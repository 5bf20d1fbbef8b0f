#include "BaseVertexLabeling.h"

#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <tuple>

namespace tqm
{

void baseVertexLabeling(const SurfaceMesh& mesh,
  const FeatureSet& features,
  const std::vector<int>& featureLabel,
  BaseVertexLabeling& labeling)
{
  const int nv = mesh.vertexCount();
  const Eigen::MatrixX3d& V = mesh.positions();
  labeling = BaseVertexLabeling();
  labeling.FeatureEnds.assign(features.size(), { -1, -1 });

  // Base vertices in feature order: a site's vertex, a segment's two ends (once each).
  std::map<int, int> baseAt; // mesh vertex -> base vertex
  auto baseVertexOf = [&](int vertex, int feature)
  {
    const auto [it, inserted] = baseAt.emplace(vertex, static_cast<int>(labeling.Vertices.size()));
    if (inserted)
    {
      labeling.Vertices.push_back({ vertex, feature });
    }
    return it->second;
  };
  for (int i = 0; i < features.size(); ++i)
  {
    const Feature& f = features.Features[i];
    labeling.FeatureEnds[i][0] = baseVertexOf(f.Vertices.front(), i);
    if (f.Kind != FeatureKind::Site)
    {
      labeling.FeatureEnds[i][1] = baseVertexOf(f.Vertices.back(), i);
    }
  }

  // Arc-length position along its curve of every curve vertex, then spread to the whole cell by a
  // multi-source Dijkstra that never leaves the cell: each vertex takes the position of its nearest
  // curve vertex. Ties in distance go to the smaller position, so the result depends only on the
  // input.
  std::vector<double> position(nv, -1.0), distance(nv, std::numeric_limits<double>::infinity());
  using Entry = std::tuple<double, double, int>; // distance, position, vertex
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::vector<double> length(features.size(), 0.0);
  for (int i = 0; i < features.size(); ++i)
  {
    const Feature& f = features.Features[i];
    double along = 0.0;
    for (size_t k = 0; k < f.Vertices.size(); ++k)
    {
      if (k > 0)
      {
        along += (V.row(f.Vertices[k]) - V.row(f.Vertices[k - 1])).norm();
      }
      const int v = f.Vertices[k];
      if (f.Kind != FeatureKind::Site && featureLabel[v] == i && distance[v] > 0.0)
      {
        distance[v] = 0.0;
        position[v] = along;
        queue.emplace(0.0, along, v);
      }
    }
    length[i] = along;
  }
  while (!queue.empty())
  {
    const auto [d, s, v] = queue.top();
    queue.pop();
    if (d > distance[v] || (d == distance[v] && s != position[v]))
    {
      continue;
    }
    for (const int* n = mesh.neighborsBegin(v); n != mesh.neighborsEnd(v); ++n)
    {
      if (featureLabel[*n] != featureLabel[v])
      {
        continue;
      }
      const double nd = d + (V.row(*n) - V.row(v)).norm();
      if (nd < distance[*n] || (nd == distance[*n] && s < position[*n]))
      {
        distance[*n] = nd;
        position[*n] = s;
        queue.emplace(nd, s, *n);
      }
    }
  }

  labeling.Label.assign(nv, -1);
  for (int v = 0; v < nv; ++v)
  {
    const int feature = featureLabel[v];
    const std::array<int, 2>& ends = labeling.FeatureEnds[feature];
    if (features.Features[feature].Kind == FeatureKind::Site || position[v] < 0.0)
    {
      labeling.Label[v] = ends[0];
    }
    else
    {
      labeling.Label[v] = position[v] <= 0.5 * length[feature] ? ends[0] : ends[1];
    }
  }
}

} // namespace tqm
