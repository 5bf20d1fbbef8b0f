#include "TemplateQuadMesh.h"

#include <map>
#include <tuple>

namespace tqm
{

Status buildTemplateQuadMesh(const BaseDomain& domain,
  const TemplateArrangement& arrangement,
  int n,
  QuadMesh& mesh)
{
  mesh = QuadMesh();
  if (n < 1)
  {
    return Status::Error("the resolution must be at least 1");
  }
  const int nt = static_cast<int>(domain.Triangles.size());
  if (arrangement.SingularCount > 0 && n % 2 != 0)
  {
    for (int t = 0; t < nt; ++t)
    {
      if (arrangement.Partner[t] < 0)
      {
        return Status::Error("triangle " + std::to_string(t) +
          " of T is unpaired and its singular template needs an even resolution, not " +
          std::to_string(n));
      }
    }
  }
  std::vector<QuadTemplate> templates;
  for (int t = 0; t < nt; ++t)
  {
    if (arrangement.Partner[t] > t)
    {
      templates.push_back(regularTemplate(domain.Triangles, t, arrangement.Partner[t], n));
    }
  }
  for (int t = 0; t < nt; ++t)
  {
    if (arrangement.Partner[t] < 0)
    {
      templates.push_back(singularTemplate(domain.Triangles, t, n));
    }
  }

  // Shared points by where they are: (kind, a, b, step) for base vertices and edge steps; points
  // inside a template are its own.
  std::map<std::tuple<int, int, int, int>, int> shared;
  for (size_t k = 0; k < templates.size(); ++k)
  {
    const QuadTemplate& q = templates[k];
    std::vector<int> id(q.Points.size());
    for (size_t i = 0; i < q.Points.size(); ++i)
    {
      const TemplatePoint& p = q.Points[i];
      std::tuple<int, int, int, int> key{ -1, static_cast<int>(k), static_cast<int>(i), 0 };
      if (p.Kind == TemplatePoint::Where::BaseVertex)
      {
        key = { 0, p.Vertex, 0, 0 };
      }
      else if (p.Kind == TemplatePoint::Where::BaseEdge)
      {
        key = { 1, p.Edge[0], p.Edge[1], p.Step };
      }
      const auto [it, inserted] = shared.emplace(key, static_cast<int>(mesh.Points.size()));
      id[i] = it->second;
      if (!inserted)
      {
        continue;
      }
      int curve = -1, baseVertex = -1;
      Eigen::Vector3d x;
      if (p.Kind == TemplatePoint::Where::BaseVertex)
      {
        x = domain.Vertices[p.Vertex];
        baseVertex = p.Vertex;
      }
      else if (p.Kind == TemplatePoint::Where::BaseEdge)
      {
        const int e = domain.findEdge(p.Edge[0], p.Edge[1]);
        if (e < 0)
        {
          return Status::Error("a template point lies on no edge of T");
        }
        x = domain.edgePoint(e, static_cast<double>(p.Step) / n);
        curve = domain.EdgeCurve[e] >= -2 ? domain.EdgeCurve[e] : -1;
      }
      else
      {
        x = domain.insidePoint(p.Triangle, p.Barycentric);
      }
      mesh.Points.push_back(x);
      mesh.PointCurve.push_back(curve);
      mesh.PointBaseVertex.push_back(baseVertex);
    }
    for (size_t c = 0; c < q.Quads.size(); ++c)
    {
      const auto& quad = q.Quads[c];
      mesh.Quads.push_back({ id[quad[0]], id[quad[1]], id[quad[2]], id[quad[3]] });
      mesh.QuadTriangle.push_back(q.QuadTriangle[c]);
      mesh.QuadTemplateType.push_back(q.Type);
      mesh.QuadTemplate.push_back(static_cast<int>(k));
    }
  }
  return Status();
}

} // namespace tqm
