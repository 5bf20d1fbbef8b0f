#include "SurfaceProjector.h"

#include "GridKey.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tqm
{

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p,
  const Eigen::Vector3d& a,
  const Eigen::Vector3d& b,
  const Eigen::Vector3d& c)
{
  // By the Voronoi regions of the triangle's vertices, edges and face.
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return a;
  }
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    return a + (d1 / (d1 - d3)) * ab;
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    return a + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double denominator = va + vb + vc;
  if (!(std::abs(denominator) > 0.0))
  {
    return a; // a degenerate triangle
  }
  return a + ab * (vb / denominator) + ac * (vc / denominator);
}

namespace
{
/// The closest point to p of segment k of a polyline, as its parameter along the segment, within
/// [lo, hi].
double segmentParameter(const std::vector<Eigen::Vector3d>& line,
  size_t k,
  const Eigen::Vector3d& p,
  double lo = 0.0,
  double hi = 1.0)
{
  const Eigen::Vector3d d = line[k + 1] - line[k];
  const double len2 = d.squaredNorm();
  return std::clamp(len2 > 0.0 ? (p - line[k]).dot(d) / len2 : 0.0, lo, hi);
}
} // namespace

Eigen::Vector3d closestPointOnPolyline(const std::vector<Eigen::Vector3d>& line,
  const Eigen::Vector3d& p)
{
  return closestPointOnPolylineNear(line, line.front(), p, std::numeric_limits<double>::infinity());
}

namespace
{
/// The arc length at every point of a polyline, from its first.
std::vector<double> arcLengths(const std::vector<Eigen::Vector3d>& line)
{
  std::vector<double> arc(line.size(), 0.0);
  for (size_t k = 1; k < line.size(); ++k)
  {
    arc[k] = arc[k - 1] + (line[k] - line[k - 1]).norm();
  }
  return arc;
}

/// The arc length of the polyline's point closest to p.
double arcLengthAt(const std::vector<Eigen::Vector3d>& line,
  const std::vector<double>& arc,
  const Eigen::Vector3d& p)
{
  double nearest = std::numeric_limits<double>::infinity(), at = 0.0;
  for (size_t k = 0; k + 1 < line.size(); ++k)
  {
    const double s = segmentParameter(line, k, p);
    const double d = (p - (line[k] + s * (line[k + 1] - line[k]))).squaredNorm();
    if (d < nearest)
    {
      nearest = d;
      at = arc[k] + s * (arc[k + 1] - arc[k]);
    }
  }
  return at;
}

/// Whether a polyline is a loop: its last point its first.
bool closedPolyline(const std::vector<Eigen::Vector3d>& line)
{
  return line.size() > 2 && line.front() == line.back();
}
} // namespace

Eigen::Vector3d pointAlongPolyline(const std::vector<Eigen::Vector3d>& line,
  const Eigen::Vector3d& from,
  const Eigen::Vector3d& to,
  double t)
{
  if (line.size() < 2)
  {
    return line.front();
  }
  const std::vector<double> arc = arcLengths(line);
  const double total = arc.back();
  const double start = arcLengthAt(line, arc, from);
  double length = arcLengthAt(line, arc, to) - start;
  const bool closed = closedPolyline(line);
  if (closed)
  {
    // The shorter way round.
    length -= length > 0.5 * total ? total : (length < -0.5 * total ? -total : 0.0);
  }
  double s = start + t * length;
  if (closed)
  {
    s += s > total ? -total : (s < 0.0 ? total : 0.0); // over the seam
  }
  s = std::clamp(s, 0.0, total);
  const size_t k = std::clamp<size_t>(
    std::upper_bound(arc.begin(), arc.end(), s) - arc.begin(), 1, line.size() - 1);
  const double piece = arc[k] - arc[k - 1];
  const double u = piece > 0.0 ? std::clamp((s - arc[k - 1]) / piece, 0.0, 1.0) : 0.0;
  return line[k - 1] + u * (line[k] - line[k - 1]);
}

Eigen::Vector3d closestPointOnPolylineNear(const std::vector<Eigen::Vector3d>& line,
  const Eigen::Vector3d& from,
  const Eigen::Vector3d& p,
  double reach)
{
  if (line.size() < 2)
  {
    return line.front();
  }
  // Arc length at every point; where `from` is, unless every segment is within reach.
  const std::vector<double> arc = arcLengths(line);
  const double total = arc.back();
  const bool closed = closedPolyline(line);
  if (closed && 2.0 * reach >= total)
  {
    reach = std::numeric_limits<double>::infinity(); // the window holds the whole loop
  }
  const double at = reach < total ? arcLengthAt(line, arc, from) : 0.0;
  // The window [at - reach, at + reach] of arc length, repeated a turn either way when closed.
  Eigen::Vector3d best = from;
  double bestDistance = std::numeric_limits<double>::infinity();
  const bool wraps = closed && reach < total;
  for (int turn = wraps ? -1 : 0; turn <= (wraps ? 1 : 0); ++turn)
  {
    const double first = at - reach + turn * total, last = at + reach + turn * total;
    for (size_t k = 0; k + 1 < line.size(); ++k)
    {
      const double length = arc[k + 1] - arc[k];
      if (arc[k + 1] < first || arc[k] > last)
      {
        continue;
      }
      const double lo = length > 0.0 ? std::max(0.0, (first - arc[k]) / length) : 0.0;
      const double hi = length > 0.0 ? std::min(1.0, (last - arc[k]) / length) : 1.0;
      const double s = segmentParameter(line, k, p, lo, hi);
      const Eigen::Vector3d q = line[k] + s * (line[k + 1] - line[k]);
      if ((p - q).squaredNorm() < bestDistance)
      {
        bestDistance = (p - q).squaredNorm();
        best = q;
      }
    }
  }
  return best;
}

namespace
{
/// Whether p's closest point q on triangle `corner` lies inside it, farther from its edges than
/// |p - q| (and a sliver of the triangle's size more, against rounding). Then, if no face around
/// the triangle reaches over it (Unshadowed), none holds a point as near: a point x has
/// |x - p| >= |x' - q| for x' its foot on the triangle's plane, and x' lies outside the triangle.
bool insideFarFromEdges(const Eigen::Vector3d& p,
  const Eigen::Vector3d& q,
  const std::array<Eigen::Vector3d, 3>& corner)
{
  const Eigen::Vector3d n = (corner[1] - corner[0]).cross(corner[2] - corner[0]);
  const double twiceArea = n.norm();
  const double reach = (p - q).norm() + 1e-8 * std::sqrt(twiceArea);
  for (int k = 0; k < 3; ++k)
  {
    const Eigen::Vector3d edge = corner[(k + 2) % 3] - corner[(k + 1) % 3];
    // The distance from q to the line of the edge, signed positive inside.
    const double inside = (edge.cross(q - corner[(k + 1) % 3])).dot(n) / twiceArea / edge.norm();
    if (!(inside > reach))
    {
      return false;
    }
  }
  return twiceArea > 0.0;
}

/// Whether triangle g, seen along f's normal, covers part of f's inside (more than `slack` deep):
/// a separating axis among the six edges' normals in f's plane says not.
bool reachesOver(const std::array<Eigen::Vector3d, 3>& f,
  const std::array<Eigen::Vector3d, 3>& g,
  double slack)
{
  const Eigen::Vector3d n = (f[1] - f[0]).cross(f[2] - f[0]).normalized();
  const auto flat = [&](const Eigen::Vector3d& x) -> Eigen::Vector3d
  { return x - f[0] - (x - f[0]).dot(n) * n; };
  std::array<Eigen::Vector3d, 3> a, b;
  for (int k = 0; k < 3; ++k)
  {
    a[k] = flat(f[k]);
    b[k] = flat(g[k]);
  }
  for (const auto* t : { &a, &b })
  {
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Vector3d axis = n.cross((*t)[(k + 1) % 3] - (*t)[k]);
      if (!(axis.norm() > 0.0))
      {
        continue;
      }
      double loA = 1e300, hiA = -1e300, loB = 1e300, hiB = -1e300;
      for (int c = 0; c < 3; ++c)
      {
        loA = std::min(loA, axis.dot(a[c]));
        hiA = std::max(hiA, axis.dot(a[c]));
        loB = std::min(loB, axis.dot(b[c]));
        hiB = std::max(hiB, axis.dot(b[c]));
      }
      const double margin = slack * axis.norm();
      if (hiA <= loB + margin || hiB <= loA + margin)
      {
        return false; // apart, or touching along an edge or at a corner
      }
    }
  }
  return true;
}

} // namespace

Eigen::Vector3i SurfaceProjector::cellOf(const Eigen::Vector3d& p) const
{
  return ((p - this->Origin) / this->CellSize).array().floor().cast<int>();
}

std::vector<int> SurfaceProjector::queryOrder(const std::vector<Eigen::Vector3d>& points) const
{
  std::vector<std::pair<std::int64_t, int>> keyed(points.size());
  for (size_t i = 0; i < points.size(); ++i)
  {
    const Eigen::Vector3i cell = this->cellOf(points[i]);
    keyed[i] = { gridKey(cell.x(), cell.y(), cell.z()), static_cast<int>(i) };
  }
  sortByKey(keyed);
  std::vector<int> order(points.size());
  for (size_t i = 0; i < points.size(); ++i)
  {
    order[i] = keyed[i].second;
  }
  return order;
}

SurfaceProjector::SurfaceProjector(const SurfaceMesh& mesh)
  : Mesh(mesh)
{
  const Eigen::MatrixX3d& V = mesh.positions();
  const Eigen::MatrixX3i& F = mesh.faces();
  if (mesh.faceCount() == 0)
  {
    return;
  }
  this->Corners.resize(mesh.faceCount());
  for (int f = 0; f < mesh.faceCount(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      this->Corners[f][c] = V.row(F(f, c)).transpose();
    }
  }
  this->Origin = V.colwise().minCoeff().transpose();
  double edges = 0.0;
  for (int e = 0; e < mesh.edgeCount(); ++e)
  {
    const auto& ev = mesh.edgeVertices(e);
    edges += (V.row(ev[0]) - V.row(ev[1])).norm();
  }
  const double extent = (V.colwise().maxCoeff() - V.colwise().minCoeff()).maxCoeff();
  // About 1.5 edges a cell, but at most 2^20 cells along the box.
  this->CellSize = std::max(1.5 * edges / std::max(1, mesh.edgeCount()), extent / (1 << 20));
  this->CellSize = this->CellSize > 0.0 ? this->CellSize : 1.0;
  std::vector<std::pair<std::int64_t, int>> binned;
  for (int f = 0; f < mesh.faceCount(); ++f)
  {
    Eigen::Vector3d lo = V.row(F(f, 0)), hi = lo;
    for (int c = 1; c < 3; ++c)
    {
      lo = lo.cwiseMin(V.row(F(f, c)).transpose());
      hi = hi.cwiseMax(V.row(F(f, c)).transpose());
    }
    const Eigen::Vector3i a = this->cellOf(lo), b = this->cellOf(hi);
    for (int z = a.z(); z <= b.z(); ++z)
    {
      for (int y = a.y(); y <= b.y(); ++y)
      {
        for (int x = a.x(); x <= b.x(); ++x)
        {
          binned.emplace_back(gridKey(x, y, z), f);
        }
      }
    }
  }
  sortByKey(binned);
  for (const auto& [k, f] : binned)
  {
    if (this->CellKeys.empty() || this->CellKeys.back() != k)
    {
      this->CellKeys.push_back(k);
      this->CellStart.push_back(static_cast<int>(this->CellFaces.size()));
    }
    this->CellFaces.push_back(f);
  }
  this->CellStart.push_back(static_cast<int>(this->CellFaces.size()));
  this->VertexFaceStart.assign(mesh.vertexCount() + 1, 0);
  for (int f = 0; f < mesh.faceCount(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      ++this->VertexFaceStart[F(f, c) + 1];
    }
  }
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    this->VertexFaceStart[v + 1] += this->VertexFaceStart[v];
  }
  this->VertexFaces.resize(this->VertexFaceStart.back());
  std::vector<int> fill(this->VertexFaceStart.begin(), this->VertexFaceStart.end() - 1);
  for (int f = 0; f < mesh.faceCount(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      this->VertexFaces[fill[F(f, c)]++] = f;
    }
  }
  // Measured when first asked (unshadowed()).
  this->Unshadowed = std::make_unique<std::atomic<signed char>[]>(mesh.faceCount());
  for (int f = 0; f < mesh.faceCount(); ++f)
  {
    this->Unshadowed[f].store(-1, std::memory_order_relaxed);
  }
  this->BallCenter.resize(mesh.faceCount());
  this->BallRadius.resize(mesh.faceCount());
  for (int f = 0; f < mesh.faceCount(); ++f)
  {
    const auto& c = this->Corners[f];
    this->BallCenter[f] = (c[0] + c[1] + c[2]) / 3.0;
    this->BallRadius[f] = std::max({ (c[0] - this->BallCenter[f]).norm(),
      (c[1] - this->BallCenter[f]).norm(),
      (c[2] - this->BallCenter[f]).norm() });
  }
}

SurfaceProjector::FaceRange SurfaceProjector::facesAround(int f) const
{
  std::call_once(this->FacesAroundListed, [this]() { this->listFacesAround(); });
  const int* at = this->FacesAround.data();
  return { at + this->FacesAroundStart[f], at + this->FacesAroundStart[f + 1] };
}

void SurfaceProjector::listFacesAround() const
{
  const Eigen::MatrixX3i& F = this->Mesh.faces();
  const int nf = this->Mesh.faceCount();
  this->FacesAroundStart.assign(nf + 1, 0);
  this->FacesAround.clear();
  // Room for the lists before duplicates go, so that the array is not regrown, and copied, as it
  // fills: each face lists its corners' faces, and a vertex of valence d is a corner of d faces.
  size_t room = 0;
  for (int v = 0; v < this->Mesh.vertexCount(); ++v)
  {
    const size_t valence = this->VertexFaceStart[v + 1] - this->VertexFaceStart[v];
    room += valence * valence;
  }
  this->FacesAround.reserve(room);
  std::vector<int> around;
  for (int f = 0; f < nf; ++f)
  {
    around.clear();
    for (int c = 0; c < 3; ++c)
    {
      const int v = F(f, c);
      around.insert(around.end(),
        this->VertexFaces.begin() + this->VertexFaceStart[v],
        this->VertexFaces.begin() + this->VertexFaceStart[v + 1]);
    }
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    this->FacesAround.insert(this->FacesAround.end(), around.begin(), around.end());
    this->FacesAroundStart[f + 1] = static_cast<int>(this->FacesAround.size());
  }
}

bool SurfaceProjector::unshadowed(int f) const
{
  signed char known = this->Unshadowed[f].load(std::memory_order_relaxed);
  if (known < 0)
  {
    const auto& corner = this->Corners[f];
    const double slack =
      1e-9 * std::sqrt((corner[1] - corner[0]).cross(corner[2] - corner[0]).norm());
    const FaceRange around = this->facesAround(f);
    known = std::none_of(around.begin(),
      around.end(),
      [&](int g) { return g != f && reachesOver(corner, this->Corners[g], slack); });
    this->Unshadowed[f].store(known, std::memory_order_relaxed);
  }
  return known > 0;
}

Eigen::Vector3d SurfaceProjector::closestPointNear(const Eigen::Vector3d& p,
  int& face,
  Eigen::Vector3d& normal) const
{
  if (face < 0 || face >= this->Mesh.faceCount())
  {
    return this->closestPoint(p, face, normal);
  }
  const auto& own = this->Corners[face];
  Eigen::Vector3d closest = closestPointOnTriangle(p, own[0], own[1], own[2]);
  // Whether `closest`, on face f, is where a walk from f stays.
  const auto settled = [&](int f)
  { return insideFarFromEdges(p, closest, this->Corners[f]) && this->unshadowed(f); };
  if (settled(face))
  {
    normal = (own[1] - own[0]).cross(own[2] - own[0]).normalized();
    return closest; // the walk would stay: no face around comes that near (the common case)
  }
  // The coordinates' size, for a margin against rounding in the balls' test.
  const double scale = 1e-12 * p.cwiseAbs().maxCoeff();
  for (int step = 0; step < 16; ++step)
  {
    // The nearest of the faces around, ties to the smaller face: starting from the face itself,
    // a face whose ball is farther than the best so far (by more than rounding) cannot win.
    double best = (closest - p).squaredNorm(), bestDistance = std::sqrt(best);
    int next = face;
    for (int f : this->facesAround(face))
    {
      const double reach = bestDistance + this->BallRadius[f];
      if ((this->BallCenter[f] - p).norm() > reach * (1.0 + 1e-9) + scale)
      {
        continue;
      }
      const auto& corner = this->Corners[f];
      const Eigen::Vector3d q = closestPointOnTriangle(p, corner[0], corner[1], corner[2]);
      const double d = (q - p).squaredNorm();
      if (d < best || (d == best && f < next))
      {
        best = d;
        bestDistance = std::sqrt(d);
        closest = q;
        next = f;
      }
    }
    if (next == face)
    {
      break;
    }
    face = next;
    if (settled(face))
    {
      break; // the next step would stay, as above
    }
  }
  const auto& corner = this->Corners[face];
  normal = (corner[1] - corner[0]).cross(corner[2] - corner[0]).normalized();
  return closest;
}

Eigen::Vector3d SurfaceProjector::closestPoint(const Eigen::Vector3d& p,
  int& face,
  Eigen::Vector3d& normal) const
{
  double best = std::numeric_limits<double>::infinity(), bestDistance = best;
  Eigen::Vector3d closest = p;
  face = -1;
  // The coordinates' size, for a margin against rounding in the balls' test.
  const double scale = 1e-12 * p.cwiseAbs().maxCoeff();
  const auto consider = [&](int f)
  {
    // A face whose ball is farther than the best so far (by more than rounding) cannot win: most
    // faces of the cells searched after the first, at a triangle test's fraction of the cost.
    if ((this->BallCenter[f] - p).norm() >
      (bestDistance + this->BallRadius[f]) * (1.0 + 1e-9) + scale)
    {
      return;
    }
    const auto& corner = this->Corners[f];
    const Eigen::Vector3d q = closestPointOnTriangle(p, corner[0], corner[1], corner[2]);
    const double d = (q - p).squaredNorm();
    if (d < best || (d == best && f < face))
    {
      best = d;
      bestDistance = std::sqrt(d);
      closest = q;
      face = f;
    }
  };
  const Eigen::Vector3i centre = this->cellOf(p);
  constexpr int maxRing = 8;
  int ring = 0;
  for (; ring <= maxRing; ++ring)
  {
    // Every point outside the shells searched so far is at least this far from p.
    const double reach = std::max(0, ring - 1) * this->CellSize;
    if (face >= 0 && reach * reach > best)
    {
      break;
    }
    for (int z = centre.z() - ring; z <= centre.z() + ring; ++z)
    {
      for (int y = centre.y() - ring; y <= centre.y() + ring; ++y)
      {
        for (int x = centre.x() - ring; x <= centre.x() + ring; ++x)
        {
          if (std::max(
                { std::abs(x - centre.x()), std::abs(y - centre.y()), std::abs(z - centre.z()) }) !=
            ring)
          {
            continue; // inside the shell: seen
          }
          // A cell whose box is farther than the best so far holds nothing closer.
          const Eigen::Vector3d low = this->Origin + this->CellSize * Eigen::Vector3d(x, y, z);
          const Eigen::Vector3d gap =
            (low - p).cwiseMax(p - low - Eigen::Vector3d::Constant(this->CellSize)).cwiseMax(0.0);
          if (face >= 0 && gap.squaredNorm() > best)
          {
            continue;
          }
          const auto it =
            std::lower_bound(this->CellKeys.begin(), this->CellKeys.end(), gridKey(x, y, z));
          if (it == this->CellKeys.end() || *it != gridKey(x, y, z))
          {
            continue;
          }
          const size_t c = static_cast<size_t>(it - this->CellKeys.begin());
          for (int i = this->CellStart[c]; i < this->CellStart[c + 1]; ++i)
          {
            consider(this->CellFaces[i]);
          }
        }
      }
    }
  }
  if (ring > maxRing && (face < 0 || std::pow((maxRing - 1) * this->CellSize, 2) <= best))
  {
    for (int f = 0; f < this->Mesh.faceCount(); ++f) // far from the surface: every triangle
    {
      consider(f);
    }
  }
  const auto& corner = this->Corners[face];
  normal = (corner[1] - corner[0]).cross(corner[2] - corner[0]).normalized();
  return closest;
}

} // namespace tqm
