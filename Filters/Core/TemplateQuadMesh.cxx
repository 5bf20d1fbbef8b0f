#include "TemplateQuadMesh.h"

#include "EdgeKey.h"

#include <algorithm>
#include <map>
#include <string>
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
  if (Status st = checkUniformResolution(arrangement.Partner, n); !st)
  {
    return st;
  }
  return buildTemplateQuadMesh(domain, arrangement, std::vector<int>(domain.Edges.size(), n), mesh);
}

Status buildTemplateQuadMesh(const BaseDomain& domain,
  const TemplateArrangement& arrangement,
  const std::vector<int>& segments,
  QuadMesh& mesh)
{
  mesh = QuadMesh();
  if (segments.size() != domain.Edges.size() ||
    std::any_of(segments.begin(), segments.end(), [](int s) { return s < 1; }))
  {
    return Status::Error("every edge of T needs at least one segment");
  }
  const EdgeSegments segmentsOf = [&](int a, int b)
  {
    const int e = domain.findEdge(a, b);
    return e < 0 ? 0 : segments[e];
  };
  const int nt = static_cast<int>(domain.Triangles.size());
  std::vector<QuadTemplate> templates;
  for (int t = 0; t < nt; ++t)
  {
    const int u = arrangement.Partner[t];
    if (u > t)
    {
      const std::array<int, 4> q = pairQuad(domain.Triangles, t, u); // (a, d, b, c)
      const std::string pair =
        "triangles " + std::to_string(t) + " and " + std::to_string(u) + " of T are paired";
      if (q[0] < 0 || segmentsOf(q[0], q[2]) == 0)
      {
        return Status::Error(pair + " but share no edge of T");
      }
      const int n1 = segmentsOf(q[0], q[1]), n2 = segmentsOf(q[0], q[3]);
      if (n1 != segmentsOf(q[3], q[2]) || n2 != segmentsOf(q[1], q[2]) || n1 == 0 || n2 == 0)
      {
        return Status::Error(pair + ", but their quad's opposite sides have different segments");
      }
      if (segmentsOf(q[0], q[2]) % n1 != 0 || segmentsOf(q[0], q[2]) % n2 != 0)
      {
        return Status::Error(pair + ", but the segments of their shared edge are no multiple of " +
          std::to_string(n1) + " and " + std::to_string(n2));
      }
      templates.push_back(regularTemplate(domain.Triangles, t, u, segmentsOf));
    }
  }
  for (int t = 0; t < nt; ++t)
  {
    const auto& c = domain.Triangles[t];
    if (arrangement.Partner[t] < 0)
    {
      if (!singularTemplateFits(
            segmentsOf(c[0], c[1]), segmentsOf(c[1], c[2]), segmentsOf(c[2], c[0])))
      {
        return Status::Error("triangle " + std::to_string(t) +
          " of T is unpaired and its sides' segments do not fit the singular template");
      }
      templates.push_back(singularTemplate(domain.Triangles, t, segmentsOf));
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
        x = domain.edgePoint(e, static_cast<double>(p.Step) / segments[e]);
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

/// Per point: on an edge that only one quad uses.
std::vector<char> boundaryPoints(const QuadMesh& mesh)
{
  return boundaryPoints(mesh.Points.size(), mesh.Quads);
}

int extraordinaryPointCount(size_t pointCount, const std::vector<std::array<int, 4>>& quads)
{
  std::vector<int> valence(pointCount, 0);
  for (const auto& q : quads)
  {
    for (int v : q)
    {
      ++valence[v];
    }
  }
  const std::vector<char> onBoundary = boundaryPoints(pointCount, quads);
  int extraordinary = 0;
  for (size_t v = 0; v < pointCount; ++v)
  {
    extraordinary += !onBoundary[v] && valence[v] != 4;
  }
  return extraordinary;
}

std::vector<char> boundaryPoints(size_t pointCount, const std::vector<std::array<int, 4>>& quads)
{
  std::vector<std::uint64_t> edges;
  edges.reserve(4 * quads.size());
  for (const auto& q : quads)
  {
    for (int c = 0; c < 4; ++c)
    {
      edges.push_back(edgeKey(q[c], q[(c + 1) % 4]));
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<char> boundary(pointCount, 0);
  for (size_t i = 0; i < edges.size();)
  {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i])
    {
      ++j;
    }
    if (j - i == 1)
    {
      boundary[edges[i] >> 32] = boundary[edges[i] & 0xffffffffu] = 1;
    }
    i = j;
  }
  return boundary;
}

} // namespace tqm
