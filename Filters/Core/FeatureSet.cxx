#include "FeatureSet.h"

#include "ShortestEdgePath.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace tqm
{

namespace
{

/// Cuts a path (open, or closed with first == last) into `pieces` sub-paths of about equal length.
/// Needs at least `pieces` edges.
std::vector<std::vector<int>> cutByLength(const SurfaceMesh& mesh,
  const std::vector<int>& path,
  int pieces)
{
  std::vector<double> along(path.size(), 0.0);
  for (size_t i = 1; i < path.size(); ++i)
  {
    along[i] =
      along[i - 1] + (mesh.positions().row(path[i]) - mesh.positions().row(path[i - 1])).norm();
  }
  const int edges = static_cast<int>(path.size()) - 1;
  // Two edges per piece where there are enough, so that every piece has an inner vertex (its own
  // cell).
  const int least = edges >= 2 * pieces ? 2 : 1;
  std::vector<int> cuts{ 0 };
  for (int k = 1; k < pieces; ++k)
  {
    const double goal = along.back() * k / pieces;
    int i = cuts.back() + least;
    while (i < edges && along[i] < goal)
    {
      ++i;
    }
    cuts.push_back(std::min(i, edges - least * (pieces - k)));
  }
  cuts.push_back(edges);
  std::vector<std::vector<int>> result;
  for (int k = 0; k < pieces; ++k)
  {
    result.emplace_back(path.begin() + cuts[k], path.begin() + cuts[k + 1] + 1);
  }
  return result;
}

/// A path cut at every inner position k where cutsAt(k): the pieces, each from one cut (or end) to
/// the next.
std::vector<std::vector<int>> cutPath(const std::vector<int>& path,
  const std::function<bool(size_t)>& cutsAt)
{
  std::vector<std::vector<int>> pieces;
  std::vector<int> piece{ path.front() };
  for (size_t k = 1; k < path.size(); ++k)
  {
    piece.push_back(path[k]);
    if (k + 1 < path.size() && cutsAt(k))
    {
      pieces.push_back(piece);
      piece.assign(1, path[k]);
    }
  }
  pieces.push_back(std::move(piece));
  return pieces;
}

/// Cuts curve segments where they touch a boundary loop at an inner vertex (the boundary is a curve
/// too, and curves may only meet at endpoints). Stretches that run along boundary edges are not
/// cut.
std::vector<std::vector<int>> cutAtBoundaryContacts(const SurfaceMesh& mesh,
  const std::vector<std::vector<int>>& segments,
  const std::vector<int>& loopOf)
{
  auto boundaryEdge = [&](int a, int b) { return mesh.isBoundaryEdge(mesh.findEdge(a, b)); };
  std::vector<std::vector<int>> result;
  for (const std::vector<int>& segment : segments)
  {
    for (std::vector<int>& piece :
      cutPath(segment,
        [&](size_t i)
        {
          return loopOf[segment[i]] >= 0 &&
            !(boundaryEdge(segment[i - 1], segment[i]) && boundaryEdge(segment[i], segment[i + 1]));
        }))
    {
      result.push_back(std::move(piece));
    }
  }
  return result;
}

Status checkVertexId(int id, int vertexCount, const std::string& what)
{
  if (id < 0 || id >= vertexCount)
  {
    std::ostringstream msg;
    msg << what << ": vertex id " << id << " is out of range (the mesh has " << vertexCount
        << " vertices)";
    return Status::Error(msg.str());
  }
  return Status();
}

/// Boundary segments of one loop: the boundary edges not followed by user curves, cut at every
/// vertex a user curve touches, and split until the loop carries at least 3 segments.
std::vector<std::vector<int>> boundarySegments(const SurfaceMesh& mesh,
  const std::vector<int>& loop,
  const std::vector<char>& curveEdge,
  const std::vector<char>& breakVertex)
{
  const int m = static_cast<int>(loop.size());
  auto edgeAt = [&](int i) { return mesh.findEdge(loop[i % m], loop[(i + 1) % m]); };
  auto isBreak = [&](int i)
  { return breakVertex[loop[i % m]] || curveEdge[edgeAt(i)] != curveEdge[edgeAt(i + m - 1)]; };
  int start = -1;
  for (int i = 0; i < m && start < 0; ++i)
  {
    if (isBreak(i))
    {
      start = i;
    }
  }
  std::vector<std::vector<int>> stretches;
  int followed = 0; // runs of boundary edges along user curves
  if (start < 0)
  {
    if (curveEdge[edgeAt(0)])
    {
      return stretches; // the whole loop is a user curve
    }
    std::vector<int> closed(loop.begin(), loop.end());
    closed.push_back(loop.front());
    return cutByLength(mesh, closed, 3);
  }
  std::vector<int> current;
  for (int k = 0; k < m; ++k)
  {
    const int i = start + k;
    if (curveEdge[edgeAt(i)])
    {
      followed += curveEdge[edgeAt(i + m - 1)] ? 0 : 1; // count each run once, at its start
      continue;
    }
    if (current.empty())
    {
      current.push_back(loop[i % m]);
    }
    current.push_back(loop[(i + 1) % m]);
    if (isBreak(i + 1))
    {
      stretches.push_back(std::move(current));
      current.clear();
    }
  }
  // A lone stretch from a break back to itself is a closed curve; otherwise split the longest
  // stretches.
  if (stretches.size() == 1 && followed == 0 && stretches[0].front() == stretches[0].back())
  {
    return cutByLength(mesh, stretches[0], 3);
  }
  while (static_cast<int>(stretches.size()) + followed < 3)
  {
    auto longest = std::max_element(stretches.begin(),
      stretches.end(),
      [&](const std::vector<int>& a, const std::vector<int>& b)
      { return pathLength(mesh, a) < pathLength(mesh, b); });
    if (longest == stretches.end() || longest->size() < 3)
    {
      break;
    }
    auto halves = cutByLength(mesh, *longest, 2);
    *longest = halves[1];
    stretches.insert(longest, halves[0]);
  }
  return stretches;
}

} // namespace

Status curvePath(const SurfaceMesh& mesh,
  const std::vector<int>& controls,
  const std::string& name,
  std::vector<int>& path)
{
  std::vector<int> points;
  for (int v : controls)
  {
    if (points.empty() || points.back() != v)
    {
      points.push_back(v);
    }
  }
  if (points.size() < 2)
  {
    return Status::Error(name + " has fewer than two distinct points");
  }
  path.assign(1, points.front());
  std::vector<int> hop;
  for (size_t i = 1; i < points.size(); ++i)
  {
    if (!shortestEdgePath(mesh, points[i - 1], points[i], hop))
    {
      std::ostringstream msg;
      msg << name << ": no edge path joins vertex " << points[i - 1] << " to vertex " << points[i]
          << " (they lie in different connected components)";
      return Status::Error(msg.str());
    }
    path.insert(path.end(), hop.begin() + 1, hop.end());
  }
  const bool closed = path.front() == path.back();
  std::vector<int> sorted(path.begin() + (closed ? 1 : 0), path.end());
  std::sort(sorted.begin(), sorted.end());
  const auto repeat = std::adjacent_find(sorted.begin(), sorted.end());
  if (repeat != sorted.end())
  {
    std::ostringstream msg;
    msg << name << " intersects itself at vertex " << *repeat;
    return Status::Error(msg.str());
  }
  if (closed && path.size() < 4)
  {
    return Status::Error(name + " is closed but has fewer than 3 edges");
  }
  return Status();
}

int FeatureSet::siteCount() const
{
  return static_cast<int>(std::count_if(this->Features.begin(),
    this->Features.end(),
    [](const Feature& f) { return f.Kind == FeatureKind::Site; }));
}

std::vector<std::vector<Eigen::Vector3d>> FeatureSet::paths(const Eigen::MatrixX3d& positions) const
{
  std::vector<std::vector<Eigen::Vector3d>> lines(this->Features.size());
  for (size_t i = 0; i < this->Features.size(); ++i)
  {
    for (int v : this->Features[i].Vertices)
    {
      lines[i].push_back(positions.row(v).transpose());
    }
  }
  return lines;
}

std::string FeatureSet::describe(int feature) const
{
  const Feature& f = this->Features[feature];
  std::ostringstream name;
  switch (f.Kind)
  {
    case FeatureKind::Site:
      name << "site " << f.Source;
      break;
    case FeatureKind::Curve:
      name << "curve " << f.Source;
      break;
    case FeatureKind::Boundary:
      name << "boundary loop " << f.Source;
      break;
  }
  if (f.SegmentCount > 1)
  {
    name << " (segment " << f.Segment + 1 << " of " << f.SegmentCount << ")";
  }
  return name.str();
}

namespace
{
/// Numbers the segments of each source (site, curve, boundary loop) again, in order, after cuts.
void numberSegments(std::vector<Feature>& features)
{
  std::map<std::pair<FeatureKind, int>, int> count;
  for (const Feature& f : features)
  {
    ++count[{ f.Kind, f.Source }];
  }
  std::map<std::pair<FeatureKind, int>, int> next;
  for (Feature& f : features)
  {
    f.Segment = next[{ f.Kind, f.Source }]++;
    f.SegmentCount = count[{ f.Kind, f.Source }];
  }
}

/// The steps of buildFeatureSet(), sharing the mesh, the output and the boundary bookkeeping.
class FeatureSetBuilder
{
public:
  FeatureSetBuilder(const SurfaceMesh& mesh, FeatureSet& features)
    : Mesh(mesh)
    , Features(features)
    , LoopOf(mesh.vertexCount(), -1)
  {
    const auto& loops = mesh.boundaryLoops();
    for (size_t l = 0; l < loops.size(); ++l)
    {
      for (int v : loops[l])
      {
        this->LoopOf[v] = static_cast<int>(l);
      }
    }
  }

  /// A site on a boundary loop cannot have a cell of its own (the loop is a curve); the loop is cut
  /// there instead, which makes it a base vertex all the same.
  Status addSites(const std::vector<int>& sites)
  {
    std::map<int, int> siteAt; // vertex -> site
    for (size_t s = 0; s < sites.size(); ++s)
    {
      const std::string name = "site " + std::to_string(s);
      if (Status st = checkVertexId(sites[s], this->Mesh.vertexCount(), name); !st)
      {
        return st;
      }
      const int v = sites[s];
      const auto [it, inserted] = siteAt.emplace(v, static_cast<int>(s));
      if (!inserted)
      {
        std::ostringstream msg;
        msg << "sites " << it->second << " and " << s << " are both at vertex " << v;
        return Status::Error(msg.str());
      }
      if (this->LoopOf[v] >= 0)
      {
        this->BoundarySites[v] = static_cast<int>(s);
        this->Features.Notes.push_back(name + " (vertex " + std::to_string(v) +
          ") lies on boundary loop " + std::to_string(this->LoopOf[v]) +
          ": the loop is cut there instead");
        continue;
      }
      this->append(FeatureKind::Site, static_cast<int>(s), { { v } });
    }
    return Status();
  }

  Status addCurves(const std::vector<std::vector<int>>& curves)
  {
    for (size_t c = 0; c < curves.size(); ++c)
    {
      const std::string name = "curve " + std::to_string(c);
      for (size_t p = 0; p < curves[c].size(); ++p)
      {
        const std::string point = name + ", point " + std::to_string(p);
        if (Status st = checkVertexId(curves[c][p], this->Mesh.vertexCount(), point); !st)
        {
          return st;
        }
      }
      std::vector<int> path;
      if (Status st = curvePath(this->Mesh, curves[c], name, path); !st)
      {
        return st;
      }
      std::vector<std::vector<int>> segments{ path };
      if (path.front() == path.back())
      {
        segments = cutByLength(this->Mesh, path, 3);
        this->Features.Notes.push_back(name + " is closed: cut into 3 segments");
      }
      const size_t uncut = segments.size();
      segments = cutAtBoundaryContacts(this->Mesh, segments, this->LoopOf);
      if (segments.size() > uncut)
      {
        this->Features.Notes.push_back(name +
          " meets the boundary away from its ends: cut there into " +
          std::to_string(segments.size()) + " segments");
      }
      this->append(FeatureKind::Curve, static_cast<int>(c), std::move(segments));
    }
    return Status();
  }

  /// Curves that cross or touch away from their ends are cut there, and so is a curve through a
  /// site, which then goes (the cut makes its vertex a base vertex all the same): on a triangle
  /// mesh, edge paths cross only at common vertices, so afterwards curves and sites meet at curve
  /// ends only. Fails where two curve segments run along a common edge (T would have that edge
  /// twice).
  Status cutAtCrossings()
  {
    FeatureSet& fs = this->Features;
    std::vector<int> passing(this->Mesh.vertexCount(), 0);  // curve segments through each vertex
    std::vector<int> curveAt(this->Mesh.vertexCount(), -1); // the first one's curve
    std::vector<int> edgeCurve(this->Mesh.edgeCount(), -1);
    for (int i = 0; i < fs.size(); ++i)
    {
      const Feature& f = fs.Features[i];
      for (size_t k = 0; f.Kind == FeatureKind::Curve && k < f.Vertices.size(); ++k)
      {
        ++passing[f.Vertices[k]];
        curveAt[f.Vertices[k]] = curveAt[f.Vertices[k]] < 0 ? f.Source : curveAt[f.Vertices[k]];
        const int e = k > 0 ? this->Mesh.findEdge(f.Vertices[k - 1], f.Vertices[k]) : -1;
        if (e >= 0 && edgeCurve[e] >= 0)
        {
          std::ostringstream msg;
          msg << fs.describe(edgeCurve[e]) << " and " << fs.describe(i)
              << " both run along the edge from vertex " << f.Vertices[k - 1] << " to vertex "
              << f.Vertices[k];
          return Status::Error(msg.str());
        }
        if (e >= 0)
        {
          edgeCurve[e] = i;
        }
      }
    }
    std::vector<char> site(this->Mesh.vertexCount(), 0);
    for (const Feature& f : fs.Features)
    {
      if (f.Kind == FeatureKind::Site)
      {
        site[f.Vertices.front()] = 1;
      }
    }
    for (const auto& cut : this->BoundarySites)
    {
      site[cut.first] = 1;
    }
    std::vector<Feature> result;
    std::map<int, int> cuts; // curve -> cuts made
    for (const Feature& f : fs.Features)
    {
      const int v = f.Vertices.front();
      if (f.Kind == FeatureKind::Site && passing[v] > 0)
      {
        this->Features.Notes.push_back("site " + std::to_string(f.Source) + " (vertex " +
          std::to_string(v) + ") lies on curve " + std::to_string(curveAt[v]) +
          ": the curve has an end there instead");
        continue;
      }
      if (f.Kind != FeatureKind::Curve)
      {
        result.push_back(f);
        continue;
      }
      std::vector<std::vector<int>> pieces = cutPath(
        f.Vertices, [&](size_t k) { return passing[f.Vertices[k]] > 1 || site[f.Vertices[k]]; });
      if (pieces.size() > 1)
      {
        cuts[f.Source] += static_cast<int>(pieces.size()) - 1;
      }
      for (std::vector<int>& path : pieces)
      {
        result.push_back(f);
        result.back().Vertices = std::move(path);
      }
    }
    numberSegments(result);
    fs.Features.swap(result);
    for (const auto& [c, count] : cuts)
    {
      this->Features.Notes.push_back("curve " + std::to_string(c) +
        " crosses or touches other curves or sites away from its ends: cut there, at " +
        std::to_string(count) + (count == 1 ? " vertex" : " vertices"));
    }
    return Status();
  }

  /// Boundary loops, after the user curves (cut at the sites on loops, see cutAtCrossings): their
  /// edges and vertices decide where loops are cut. Fails where a loop touches itself (a
  /// non-manifold boundary vertex).
  Status addBoundaries()
  {
    const auto& loops = this->Mesh.boundaryLoops();
    for (size_t l = 0; l < loops.size(); ++l)
    {
      std::vector<int> sorted(loops[l]);
      std::sort(sorted.begin(), sorted.end());
      const auto repeat = std::adjacent_find(sorted.begin(), sorted.end());
      if (repeat != sorted.end())
      {
        std::ostringstream msg;
        msg << "boundary loop " << l << " passes twice through vertex " << *repeat
            << " (two holes touch there: a non-manifold vertex)";
        return Status::Error(msg.str());
      }
    }
    std::vector<char> curveEdge(this->Mesh.edgeCount(), 0);
    std::vector<char> breakVertex(this->Mesh.vertexCount(), 0);
    for (const auto& cut : this->BoundarySites)
    {
      breakVertex[cut.first] = 1;
    }
    for (const Feature& f : this->Features.Features)
    {
      for (size_t i = 0; f.Kind == FeatureKind::Curve && i < f.Vertices.size(); ++i)
      {
        breakVertex[f.Vertices[i]] = 1;
        if (i > 0)
        {
          curveEdge[this->Mesh.findEdge(f.Vertices[i - 1], f.Vertices[i])] = 1;
        }
      }
    }
    for (size_t l = 0; l < loops.size(); ++l)
    {
      auto segments = boundarySegments(this->Mesh, loops[l], curveEdge, breakVertex);
      if (!segments.empty())
      {
        std::ostringstream note;
        note << "boundary loop " << l << " (" << loops[l].size() << " vertices) added as "
             << segments.size() << " curve segments";
        this->Features.Notes.push_back(note.str());
      }
      this->append(FeatureKind::Boundary, static_cast<int>(l), std::move(segments));
    }
    return Status();
  }

  /// Two segments joining the same two ends would be a double edge of the base triangulation: the
  /// later one (a boundary segment, where there is one) is cut at its middle.
  void cutDoubleSegments()
  {
    std::vector<Feature> result;
    std::map<std::pair<int, int>, size_t> ends; // (end, end) -> index in result
    auto cut = [&](const Feature& f)
    {
      std::vector<Feature> halves;
      for (std::vector<int>& half : cutByLength(this->Mesh, f.Vertices, 2))
      {
        halves.push_back(f);
        halves.back().Vertices = std::move(half);
      }
      return halves;
    };
    for (size_t i = 0; i < this->Features.Features.size(); ++i)
    {
      const Feature& f = this->Features.Features[i];
      const auto key = std::minmax(f.Vertices.front(), f.Vertices.back());
      const auto earlier = f.Kind == FeatureKind::Site ? ends.end() : ends.find(key);
      if (earlier == ends.end())
      {
        if (f.Kind != FeatureKind::Site)
        {
          ends[key] = result.size();
        }
        result.push_back(f);
        continue;
      }
      // Cut the later segment, or the earlier one where the later is a single edge.
      Feature& other = result[earlier->second];
      const bool cutLater = f.Vertices.size() >= 3 || other.Vertices.size() < 3;
      const Feature& victim = cutLater ? f : other;
      this->Features.Notes.push_back(this->Features.describe(static_cast<int>(i)) +
        " joins the same two ends as an earlier segment: " +
        (victim.Vertices.size() >= 3 ? "cut at the middle of one of them" : "left as it is"));
      if (victim.Vertices.size() < 3)
      {
        result.push_back(f);
        continue;
      }
      std::vector<Feature> halves = cut(victim);
      if (cutLater)
      {
        result.insert(result.end(), halves.begin(), halves.end());
      }
      else
      {
        other = halves[0];
        result.insert(result.begin() + static_cast<long>(earlier->second) + 1, halves[1]);
        for (auto& entry : ends)
        {
          entry.second += entry.second > earlier->second ? 1 : 0;
        }
        result.push_back(f);
      }
    }
    numberSegments(result);
    this->Features.Features.swap(result);
  }

  /// Fills VertexFeature, checking what cutAtCrossings made so: no site on a curve, curves meeting
  /// at endpoints only (boundary segments are cut at every vertex a curve touches).
  Status assignVertices()
  {
    FeatureSet& fs = this->Features;
    fs.VertexFeature.assign(this->Mesh.vertexCount(), -1);
    std::vector<char> endpointOfOwner(this->Mesh.vertexCount(), 0);
    for (int i = 0; i < fs.size(); ++i)
    {
      const Feature& f = fs.Features[i];
      for (size_t k = 0; k < f.Vertices.size(); ++k)
      {
        const int v = f.Vertices[k];
        const bool endpoint = f.Kind != FeatureKind::Site && (k == 0 || k + 1 == f.Vertices.size());
        const int owner = fs.VertexFeature[v];
        if (owner < 0)
        {
          fs.VertexFeature[v] = i;
          endpointOfOwner[v] = endpoint;
          continue;
        }
        std::ostringstream msg;
        if (fs.Features[owner].Kind == FeatureKind::Site)
        {
          msg << fs.describe(owner) << " (vertex " << v << ") lies on " << fs.describe(i);
          return Status::Error(msg.str());
        }
        if (!endpoint || !endpointOfOwner[v])
        {
          msg << fs.describe(owner) << " and " << fs.describe(i) << " share vertex " << v
              << ", which is not an endpoint of both";
          return Status::Error(msg.str());
        }
      }
    }
    return Status();
  }

  /// Every connected component needs a feature, or its harmonic problems have no boundary
  /// condition.
  Status checkComponents() const
  {
    std::vector<char> featured(this->Mesh.componentCount(), 0);
    for (int v = 0; v < this->Mesh.vertexCount(); ++v)
    {
      featured[this->Mesh.vertexComponents()[v]] |= this->Features.VertexFeature[v] >= 0;
    }
    for (int v = 0; v < this->Mesh.vertexCount(); ++v)
    {
      const int component = this->Mesh.vertexComponents()[v];
      if (!featured[component])
      {
        std::ostringstream msg;
        msg << "connected component " << component << " (containing vertex " << v
            << ") has no feature";
        return Status::Error(msg.str());
      }
    }
    return Status();
  }

private:
  void append(FeatureKind kind, int source, std::vector<std::vector<int>> segments)
  {
    for (size_t k = 0; k < segments.size(); ++k)
    {
      Feature f;
      f.Kind = kind;
      f.Vertices = std::move(segments[k]);
      f.Source = source;
      f.Segment = static_cast<int>(k);
      f.SegmentCount = static_cast<int>(segments.size());
      this->Features.Features.push_back(std::move(f));
    }
  }

  const SurfaceMesh& Mesh;
  FeatureSet& Features;
  std::vector<int> LoopOf;          // vertex -> boundary loop, or -1
  std::map<int, int> BoundarySites; // vertex where a site cuts a boundary loop -> that site
};
} // namespace

Status buildFeatureSet(const SurfaceMesh& mesh, const FeatureInput& input, FeatureSet& features)
{
  features = FeatureSet();
  features.Notes = input.Notes;
  FeatureSetBuilder builder(mesh, features);
  Status st = builder.addSites(input.Sites);
  st = st ? builder.addCurves(input.Curves) : st;
  st = st ? builder.cutAtCrossings() : st;
  st = st ? builder.addBoundaries() : st;
  if (st)
  {
    builder.cutDoubleSegments();
  }
  st = st ? builder.assignVertices() : st;
  st = st ? builder.checkComponents() : st;
  if (st && features.size() < 4)
  {
    std::ostringstream msg;
    msg << "only " << features.size() << " features (" << features.siteCount() << " sites, "
        << features.curveCount()
        << " curve segments); at least 4 are needed for a base triangulation";
    st = Status::Error(msg.str());
  }
  return st;
}

} // namespace tqm
