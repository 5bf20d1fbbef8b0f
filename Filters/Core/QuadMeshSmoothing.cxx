#include "QuadMeshSmoothing.h"

#include "ChebyshevCenter.h"
#include "CornerAngle.h"
#include "NearestRectangle.h"
#include "QuadSurfaceDistance.h"
#include "SurfaceProjector.h"
#include "TangentFrame.h"
#include "TangentPlaneSystem.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <limits>
#include <optional>
#include <tuple>

namespace tqm
{

namespace
{
/// Quads whose worst corner's scaled Jacobian is below this are folded or nearly so: the only ones
/// untangled before the averaging, and after it the only ones whose points make short moves.
constexpr double NearlyFolded = 0.05;

/// Quads whose worst corner's scaled Jacobian is at most this are poor: a curve point of a poor
/// quad averages its neighbours alone, and the corner sweeps bring no quad below it.
constexpr double PoorCorner = 0.3;
/// Points whose quads all have a worst corner at or above this are held to MinEdgeRatio; a
/// poorer quad's corners come first (at JacobianFloor, 0.02, fandisk turned by 70 degrees kept a
/// fold and a sample 1.11 % of the diagonal away; at 0.3 fandisk kept 91 quads thinner than 1:100
/// rather than 25).
constexpr double EdgeRatioHeldFrom = 0.1;

/// The unfolding moves (QuadMeshSmoothingOptions::UnfoldSweeps) of quads folded over a ridge
/// (FoldedOverBend) bring no quad's worst corner below this.
constexpr double UnfoldFloor = 0.1;

constexpr double RightAngle = 1.57079632679489661923;

/// The corner sweeps' steps are this many times the Gauss-Newton step (successive
/// over-relaxation: a point's own step undershoots, its neighbours moving after it). With the
/// squared differences, the nine shared cases' mean corner deviation summed 46.09 at 1, 44.93 at
/// 1.3, 44.05 at 1.6, 43.81 at 1.75 and 1.9, 45.11 at 2.5 (20 sweeps; at 1.6, 10 sweeps 45.49).
/// With cornerPenalty's (reweighted steps, see cornerWeight) 46.72 at 1.4, 45.40 at 1.8, 45.06 at
/// 1.95, 45.25 at 2.3, 45.56 at 2.7. Each step is kept only where it lowers the penalty (see
/// straightenPoint), which is what makes steps this long safe.
constexpr double CornerOverRelaxation = 1.95;

/// The corner sweeps' penalty on a corner's difference r from a right angle is
/// sqrt(r^2 + s^2) with s this many radians (about 5.7 degrees): |r| for large differences, as
/// the mean corner deviation counts them, squared near zero so the steps stay smooth. Squared
/// differences let a few corners far from square outweigh many close to it. Against them (at
/// over-relaxation 1.8) the nine shared cases summed 47.11 -> 47.09 at s = 0.01, 46.13 at 0.02,
/// 45.94 at 0.03, 45.58 at 0.05, 45.43 at 0.07, 45.40 at 0.1, 45.51 at 0.13, 45.82 at 0.2.
constexpr double CornerPenaltyScale = 0.1;

/// The corner sweeps' penalty on difference r (see CornerPenaltyScale).
double cornerPenalty(double r)
{
  return std::sqrt(r * r + CornerPenaltyScale * CornerPenaltyScale);
}

/// The weight of difference r in a reweighted Gauss-Newton step on cornerPenalty, P'(r) / r: the
/// weighted squares' gradient is the penalty's, so their step is a descent direction of it (the
/// step of the quadratic that bounds the penalty from above, as the square root is concave in
/// r^2).
double cornerWeight(double r)
{
  return 1.0 / cornerPenalty(r);
}

/// The surface's normal over a quad: the mean of its points' surface normals.
Eigen::Vector3d quadNormal(const std::vector<Eigen::Vector3d>& pointNormal,
  const std::array<int, 4>& q)
{
  const Eigen::Vector3d n =
    pointNormal[q[0]] + pointNormal[q[1]] + pointNormal[q[2]] + pointNormal[q[3]];
  const double length = n.norm();
  return length > 0.0 ? Eigen::Vector3d(n / length) : n;
}

/// `count` unit directions evenly around the tangent plane of normal n, the first along its frame.
std::vector<Eigen::Vector3d> tangentDirections(const Eigen::Vector3d& n, int count)
{
  const Eigen::Matrix<double, 3, 2> frame = tangentFrame(n);
  std::vector<Eigen::Vector3d> directions;
  for (int k = 0; k < count; ++k)
  {
    const double angle = k * 3.14159265358979323846 / (count / 2.0);
    directions.push_back(frame * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  return directions;
}

/// Whether a side of the quad has (next to) no length: two of its points made one, which no move
/// may do, even to a quad already folded.
bool hasCollapsedSide(const std::vector<Eigen::Vector3d>& points, const std::array<int, 4>& q)
{
  double perimeter = 0.0, shortest = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 4; ++c)
  {
    const double side = (points[q[(c + 1) % 4]] - points[q[c]]).norm();
    perimeter += side;
    shortest = std::min(shortest, side);
  }
  return !(shortest > 1e-9 * perimeter);
}

/// No move brings a quad's shortest side below this share of its longest, or, where it is below
/// already, shorter, but to open a fold. The moves exempt from MinEdgeRatio (the points of poor
/// quads, those pulled to cover the surface) and the untangling, fold repair and unfolding, which
/// look at corners alone, squeezed quads to 1:260000 before (fertility Loop-subdivided three times
/// at resolution 16; 1:7300 on fandisk): a thin rectangle has square corners.
constexpr double SqueezeLimit = 1e-3;

/// A quad as it was before a move: valid (not inverted) or not, and the edge ratio (edgeRatio) a
/// move may not bring it below (0: any).
struct QuadBefore
{
  bool Valid;
  double Ratio;
};

/// Whether a move broke the quad: it inverted a quad that was not inverted, collapsed a side, or
/// squeezed it below `before.Ratio`. Stage 4 never does any of them.
bool brokenBy(const std::vector<Eigen::Vector3d>& points,
  const std::array<int, 4>& q,
  const QuadBefore& before)
{
  return (before.Valid && !(ownWorstCorner(points, q) > 0.0)) || hasCollapsedSide(points, q) ||
    (before.Ratio > 0.0 && edgeRatio(points, q) < before.Ratio);
}

/// The quality of a quad of this vector area whose own worst corner (ownWorstCorner) is `own`:
/// that, or below -1 when its normal opposes the surface's normal n, the lower the more of its
/// area faces away, counted in `areaUnit` (so that the ranking, and the result, do not depend on
/// the model's units).
double worstCorner(const Eigen::Vector3d& area,
  double own,
  const Eigen::Vector3d& n,
  double areaUnit)
{
  const double alignment = area.dot(n);
  return alignment > 0.0 ? own : -1.0 - std::abs(alignment) / areaUnit;
}

/// The quality of a quad (see above).
double worstCorner(const std::vector<Eigen::Vector3d>& points,
  const std::array<int, 4>& q,
  const Eigen::Vector3d& n,
  double areaUnit)
{
  const Eigen::Vector3d area = quadVectorArea(points, q);
  return worstCorner(area, ownWorstCorner(points, q, area), n, areaUnit);
}
/// The move of point v, in its tangent plane (normal n), to where the corners of its quads (those
/// it is a side of) are as far from folding as they can be: each such corner is a triangle
/// (v, a, b) whose signed area is linear in v's place, so positive on one side of the line ab. A
/// box of twice the ring's size bounds the search. False when that place is no deeper than where v
/// is.
bool deepestPlace(const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads,
  const std::vector<int>& around,
  int v,
  const Eigen::Vector3d& n,
  Eigen::Vector3d& move)
{
  const Eigen::Matrix<double, 3, 2> frame = tangentFrame(n);
  const auto flat = [&](int u) -> Eigen::Vector2d
  { return frame.transpose() * (points[u] - points[v]); };
  std::vector<HalfPlane> halfPlanes;
  double reach = 0.0;
  const auto positiveSide = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b)
  {
    // Twice the area of (x, a, b) is cross(a, b) + x . (a_y - b_y, b_x - a_x).
    const Eigen::Vector2d normal(a.y() - b.y(), b.x() - a.x());
    const double length = normal.norm();
    if (length > 0.0)
    {
      halfPlanes.push_back({ normal / length, (a.x() * b.y() - a.y() * b.x()) / length });
    }
    reach = std::max({ reach, a.norm(), b.norm() });
  };
  for (int q : around)
  {
    const auto& quad = quads[q];
    const int c = static_cast<int>(std::find(quad.begin(), quad.end(), v) - quad.begin());
    const Eigen::Vector2d next = flat(quad[(c + 1) % 4]), opposite = flat(quad[(c + 2) % 4]),
                          previous = flat(quad[(c + 3) % 4]);
    positiveSide(next, previous);     // the corner at v
    positiveSide(next, opposite);     // the corner at the next point
    positiveSide(opposite, previous); // the corner at the previous point
  }
  for (const Eigen::Vector2d& side : { Eigen::Vector2d(1, 0),
         Eigen::Vector2d(-1, 0),
         Eigen::Vector2d(0, 1),
         Eigen::Vector2d(0, -1) })
  {
    halfPlanes.push_back({ -side, 2.0 * reach });
  }
  double depth, now = std::numeric_limits<double>::infinity();
  for (const HalfPlane& h : halfPlanes)
  {
    now = std::min(now, h.Offset); // at the point itself, the origin
  }
  Eigen::Vector2d center;
  if (!(reach > 0.0 && chebyshevCenter(halfPlanes, center, depth) && depth > now))
  {
    return false;
  }
  move = frame * center;
  return true;
}

/// Stage 4's coverage of the surface: every surface sample belongs to its nearest quad, and no
/// move may take it farther from the quads around the moved point than the limit (or than it was,
/// if farther), so the averaging cannot pull the mesh off tips and ridges it cannot follow; the
/// points of a quad farther than the limit from one of its samples are pulled towards it (by twice
/// the gap; a point on a curve by the whole way to the sample, which its curve's projection turns
/// into a slide along the curve).
class SurfaceCoverage
{
public:
  SurfaceCoverage(const std::vector<std::array<int, 4>>& quads,
    const std::vector<std::vector<int>>& around,
    const std::vector<Eigen::Vector3d>& samples,
    const std::vector<PointConstraint>& constraints,
    double limit)
    : Quads(quads)
    , Around(around)
    , Constraints(constraints)
    , Samples(samples)
    , Limit(limit)
    , QuadSamples(quads.size())
    , QuadSlack(quads.size(), 0.0)
    , Pull(around.size(), Eigen::Vector3d::Zero())
    , PullGap(around.size(), 0.0)
  {
    // Computed distances err by a few units in the last place of the coordinates (more for
    // slivers): the bound must clear the limit by more than that.
    double largest = 0.0;
    for (const Eigen::Vector3d& x : samples)
    {
      largest = std::max(largest, x.cwiseAbs().maxCoeff());
    }
    this->Rounding = 1e-9 * limit + 1e-12 * largest;
  }

  /// Every sample to its nearest quad (looked up on `parallel`); fails when the quads are no
  /// surface. Held to its own quad (`own`), a sample beyond the limit from it must not get farther
  /// from it; else from the quads around the moved point, so a sample may pass to a neighbour of
  /// its quad. Either way moved() hands a sample its quad has left beyond the limit to a nearer
  /// quad around the moved point.
  Status assign(const std::vector<Eigen::Vector3d>& points,
    const ParallelExecutor& parallel,
    bool own = false)
  {
    this->HoldToOwnQuad = own;
    this->SampleDistance.assign(
      this->Samples.size(), std::numeric_limits<double>::infinity()); // not measured yet
    return nearestQuads(points, this->Quads, this->Samples, this->SampleQuad, nullptr, parallel);
  }

  /// Samples follow the quads: once a sweep, each not within the limit of its quad steps to the
  /// nearest quad sharing a point with it (points move little in a sweep); the pulls are renewed.
  /// A sample whose distance when last measured, plus how far its quad's points have moved since,
  /// is within the limit stays without a test, that sum its distance's bound. The samples are
  /// measured on `parallel`, then listed (and pull) in their order.
  void follow(const std::vector<Eigen::Vector3d>& points, const ParallelExecutor& parallel)
  {
    for (auto& list : this->QuadSamples)
    {
      list.clear();
    }
    std::fill(this->Pull.begin(), this->Pull.end(), Eigen::Vector3d::Zero());
    std::fill(this->PullGap.begin(), this->PullGap.end(), 0.0);
    const int count = static_cast<int>(this->SampleQuad.size());
    this->SampleGap.resize(count);
    constexpr int grain = 8192;
    parallelFor(parallel,
      count,
      grain,
      [&](int begin, int end)
      {
        for (int s = begin; s < end; ++s)
        {
          this->measureSample(points, s);
        }
      });
    for (int s = 0; s < count; ++s)
    {
      if (this->SampleQuad[s] < 0)
      {
        continue;
      }
      this->QuadSamples[this->SampleQuad[s]].push_back(s);
      if (!(this->SampleDistance[s] > this->Limit))
      {
        continue;
      }
      const auto& quad = this->Quads[this->SampleQuad[s]];
      // The quad's points are pulled towards the sample by twice the gap (toward the sample with
      // the largest gap, if several): the averaging, which drew them away, takes about half of it
      // back.
      const Eigen::Vector3d& gap = this->SampleGap[s];
      for (int v : quad)
      {
        if (gap.norm() <= this->PullGap[v])
        {
          continue;
        }
        // A curve point slides to where its curve passes closest to the sample: twice the gap
        // would be across the curve, not along it.
        this->PullGap[v] = gap.norm();
        this->Pull[v] =
          this->Constraints[v].Kind >= 0 ? Eigen::Vector3d(this->Samples[s] - points[v]) : gap;
      }
    }
    std::fill(this->QuadSlack.begin(), this->QuadSlack.end(), 0.0);
  }

  /// Whether moving v from `old` to its place in `points` kept the samples of the quads around it
  /// covered. (v is put back at `old` for a moment to compare.)
  bool kept(std::vector<Eigen::Vector3d>& points, int v, const Eigen::Vector3d& old) const
  {
    const double step = (points[v] - old).norm();
    for (int q : this->Around[v])
    {
      for (int s : this->QuadSamples[q])
      {
        // A distance to a quad grows no faster than the quad's points move: the sample's, as last
        // measured, plus their movement since and this step, still within the limit (less a
        // rounding margin) needs no test.
        const double bound = this->SampleDistance[s] + this->QuadSlack[q] + step;
        if (bound <= this->Limit - this->Rounding)
        {
          continue;
        }
        const double toOwn = distanceToQuad(this->Samples[s], points, this->Quads[q]);
        if (toOwn <= this->Limit)
        {
          continue; // the common case, one quad's test
        }
        const auto distance = [&]()
        {
          return this->HoldToOwnQuad ? distanceToQuad(this->Samples[s], points, this->Quads[q])
                                     : this->distanceAround(points, s, v);
        };
        const double after = this->HoldToOwnQuad ? toOwn : distance();
        if (after > this->Limit)
        {
          const Eigen::Vector3d moved = points[v];
          points[v] = old;
          const double before = distance();
          points[v] = moved;
          if (after > before)
          {
            return false;
          }
        }
      }
    }
    return true;
  }

  /// Where point v is pulled, relative to where it is.
  const Eigen::Vector3d& pull(int v) const { return this->Pull[v]; }

  /// Point v made a move of this length, to where it is in `points`: the quads around it may have
  /// moved as far. A sample of theirs now beyond the limit from its quad passes at once to a quad
  /// around v that is nearer (the first within the limit, else the nearest): kept() lets a
  /// sample's quad move away from it while a neighbouring quad covers it, and until follow() found
  /// the sample there, that neighbour's moves were not checked against it (fandisk turned by 10
  /// degrees: 1.058 % of the diagonal from the surface after the last untangling, whose moves no
  /// averaging pull follows, and 1.028 % at the end).
  void moved(const std::vector<Eigen::Vector3d>& points, int v, double distance)
  {
    for (int q : this->Around[v])
    {
      this->QuadSlack[q] += distance;
    }
    if (distance == 0.0)
    {
      return;
    }
    for (int q : this->Around[v])
    {
      std::vector<int>& list = this->QuadSamples[q];
      for (size_t i = 0; i < list.size();)
      {
        const int s = list[i];
        if (this->SampleDistance[s] + this->QuadSlack[q] <= this->Limit - this->Rounding)
        {
          ++i;
          continue;
        }
        double nearest = distanceToQuad(this->Samples[s], points, this->Quads[q]);
        int to = q;
        for (size_t k = 0; k < this->Around[v].size() && nearest > this->Limit; ++k)
        {
          const int r = this->Around[v][k];
          if (r == q)
          {
            continue;
          }
          const double d = distanceToQuad(this->Samples[s], points, this->Quads[r]);
          if (d < nearest)
          {
            nearest = d;
            to = r;
          }
        }
        if (to == q)
        {
          // Measured now: a tighter bound, which spares the next tests until q moves that far.
          this->SampleDistance[s] = nearest - this->QuadSlack[q];
          ++i;
          continue;
        }
        // Measured now: its bound grows from here with to's later moves only.
        this->SampleQuad[s] = to;
        this->SampleDistance[s] = nearest - this->QuadSlack[to];
        this->QuadSamples[to].push_back(s);
        list.erase(list.begin() + static_cast<std::ptrdiff_t>(i));
      }
    }
  }

private:
  /// follow() for sample s alone: its quad, its distance (or bound), and twice its gap when it is
  /// beyond the limit.
  void measureSample(const std::vector<Eigen::Vector3d>& points, int s)
  {
    const int current = this->SampleQuad[s];
    if (current < 0)
    {
      return;
    }
    const double bound = this->SampleDistance[s] + this->QuadSlack[current];
    if (bound <= this->Limit - this->Rounding)
    {
      this->SampleDistance[s] = bound;
      return;
    }
    double nearest = distanceToQuad(this->Samples[s], points, this->Quads[current]);
    for (int c = 0; c < 4 && nearest > this->Limit; ++c)
    {
      for (int q : this->Around[this->Quads[current][c]])
      {
        const double d = distanceToQuad(this->Samples[s], points, this->Quads[q]);
        if (d < nearest)
        {
          nearest = d;
          this->SampleQuad[s] = q;
        }
      }
    }
    this->SampleDistance[s] = nearest;
    if (nearest > this->Limit)
    {
      this->SampleGap[s] = 2.0 *
        (this->Samples[s] -
          closestPointOnQuad(this->Samples[s], points, this->Quads[this->SampleQuad[s]]));
    }
  }

  /// The distance from sample s to the quads around v.
  double distanceAround(const std::vector<Eigen::Vector3d>& points, int s, int v) const
  {
    double nearest = std::numeric_limits<double>::infinity();
    for (int q : this->Around[v])
    {
      nearest = std::min(nearest, distanceToQuad(this->Samples[s], points, this->Quads[q]));
    }
    return nearest;
  }

  const std::vector<std::array<int, 4>>& Quads;
  const std::vector<std::vector<int>>& Around; ///< the quads at every point
  const std::vector<PointConstraint>& Constraints;
  const std::vector<Eigen::Vector3d>& Samples;
  const double Limit;
  bool HoldToOwnQuad = false;                ///< see assign()
  std::vector<int> SampleQuad;               ///< per sample, -1 when coverage is off
  std::vector<std::vector<int>> QuadSamples; ///< per quad
  /// Per quad, how far its points have moved since the last follow(), together (a bound on how
  /// much the distances to it can have grown); per sample, its distance to its quad when last
  /// measured (or a bound on it) less its quad's slack then, so that SampleDistance + QuadSlack
  /// bounds the distance now (infinite until measured).
  std::vector<double> SampleDistance, QuadSlack;
  double Rounding = 0.0;                  ///< how much clear of the limit a bound must be
  std::vector<Eigen::Vector3d> Pull;      ///< per point
  std::vector<double> PullGap;            ///< per point, twice the gap its pull is for
  std::vector<Eigen::Vector3d> SampleGap; ///< per sample beyond the limit: twice its gap
};

/// One run of smoothQuadMesh: the points, what they may do, and one method per step.
class QuadMeshSmoother
{
public:
  QuadMeshSmoother(std::vector<Eigen::Vector3d>& points,
    const std::vector<std::array<int, 4>>& quads,
    const std::vector<PointConstraint>& constraints,
    const std::vector<std::vector<Eigen::Vector3d>>& polylines,
    const SurfaceProjection& project,
    const std::vector<Eigen::Vector3d>& surfaceSamples,
    const QuadMeshSmoothingOptions& options,
    const ProgressCallback& progress)
    : Points(points)
    , Quads(quads)
    , Constraints(constraints)
    , Polylines(polylines)
    , Project(project)
    , Options(options)
    , Progress(progress)
    , N(static_cast<int>(points.size()))
    , Neighbors(points.size())
    , Around(points.size())
    , PointNormal(points.size())
    , PointFace(points.size(), -1)
    , Coverage(quads, this->Around, surfaceSamples, constraints, options.MaxSurfaceDistance)
    , QuadWorst(quads.size(), 0.0)
    , QuadMeasured(quads.size(), Measured::Stale)
    , Unknown(points.size(), -1)
  {
    this->findNeighbors();
    this->colorBlocks();
    const double unit = this->meanEdgeLength();
    this->AreaUnit = std::isnormal(unit * unit) ? unit * unit : 1.0;
    this->SweepMove.assign(this->N, Skipped);
    for (int v = 0; v < this->N; ++v)
    {
      project(points[v], this->PointFace[v], this->PointNormal[v]);
    }
    // The free points are the unknowns of the solved sweeps (TangentPlaneSystem), curve and fixed
    // points held: local averaging converges slowly on the long waves, a sweep toward the
    // solution takes them at once.
    for (int v = 0; v < this->N; ++v)
    {
      if (constraints[v].Kind == PointConstraint::Free && !this->Neighbors[v].empty())
      {
        this->Unknown[v] = this->Unknowns++;
      }
    }
  }

  Status run(QuadMeshSmoothingReport& report)
  {
    if (this->Options.MaxSurfaceDistance > 0.0)
    {
      if (const Status st = this->Coverage.assign(this->Points, this->Options.Parallel); !st)
      {
        return Status::Error(
          "the quads do not form a surface to measure distances to: " + st.message());
      }
    }
    // Folds first worked out, so the averaging starts from (and keeps) as many valid quads as it
    // can; then again after it.
    if (!this->untangle(Phase::FirstUntangling) || !this->average(report) ||
      !this->untangle(Phase::LastUntangling))
    {
      return Status::Error("smoothing cancelled");
    }
    // The folds first; then, as a region of its own, the slivers below JacobianFloor (from stage
    // 3, or from a split on coarse to fine) and the folds still left: seeded with both at once, the
    // climb gave camelhead Loop-subdivided twice 4 inverted quads rather than 2.
    this->repairFolds(0.0);
    if (this->Options.JacobianFloor > 0.0)
    {
      this->repairFolds(this->Options.JacobianFloor);
    }
    // Then the corner sweeps, which neither move the points of folded quads nor fold any: they
    // change no fold the repair would see (run before it, they left camelhead Loop-subdivided
    // twice with 4 inverted quads rather than 2); last the unfolding of the quads folded over a
    // ridge, which no corner measure sees.
    if (!this->straighten(report))
    {
      return Status::Error("smoothing cancelled");
    }
    this->unfold();
    return Status();
  }

private:
  /// Neighbours along quad edges; a point on a curve keeps only those on the same curve or fixed.
  void findNeighbors()
  {
    for (size_t q = 0; q < this->Quads.size(); ++q)
    {
      for (int c = 0; c < 4; ++c)
      {
        const int a = this->Quads[q][c], b = this->Quads[q][(c + 1) % 4];
        this->Neighbors[a].push_back(b);
        this->Neighbors[b].push_back(a);
        this->Around[a].push_back(static_cast<int>(q));
      }
    }
    for (int v = 0; v < this->N; ++v)
    {
      auto& list = this->Neighbors[v];
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
      const int kind = this->Constraints[v].Kind;
      if (kind >= 0)
      {
        list.erase(std::remove_if(list.begin(),
                     list.end(),
                     [&](int u)
                     {
                       return this->Constraints[u].Kind != kind &&
                         this->Constraints[u].Kind != PointConstraint::Fixed;
                     }),
          list.end());
      }
    }
  }

  /// Puts point v, moving from `from`, at the place of `target` it may take: on its curve, or on
  /// the surface. On its curve: the nearest place within four times the move along the curve (the
  /// foot of the target is at most twice the move away in space, and a curve turning by less than
  /// 120 degrees is at most twice as long as its chord), so no point jumps to another stretch of a
  /// curve that loops or turns back.
  void placePoint(int v, const Eigen::Vector3d& from, const Eigen::Vector3d& target)
  {
    const int kind = this->Constraints[v].Kind;
    if (kind >= 0)
    {
      this->Points[v] = closestPointOnPolylineNear(
        this->Polylines[kind], from, target, 4.0 * (target - from).norm());
      this->Project(this->Points[v], this->PointFace[v], this->PointNormal[v]);
    }
    else
    {
      this->Points[v] = this->Project(target, this->PointFace[v], this->PointNormal[v]);
    }
  }

  /// Where the averaging moves point v. A free point moves in its tangent plane only (the normal
  /// part of the Laplacian shrinks the mesh across thin parts), to the average of its neighbours
  /// laid into that plane at their true distances: plain projection shortens the neighbours on
  /// the more curved side, which slides the mesh off protrusions and shaves them.
  Eigen::Vector3d neighborAverage(int v) const
  {
    const Eigen::Vector3d& n = this->PointNormal[v];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int u : this->Neighbors[v])
    {
      const Eigen::Vector3d edge = this->Points[u] - this->Points[v];
      if (this->Constraints[v].Kind != PointConstraint::Free)
      {
        sum += edge;
        continue;
      }
      const Eigen::Vector3d tangential = edge - edge.dot(n) * n;
      const double length = tangential.norm();
      if (length > 0.0)
      {
        sum += (edge.norm() / length) * tangential;
      }
    }
    return this->Points[v] + sum / static_cast<double>(this->Neighbors[v].size());
  }

  /// Every valid quad's nearest rectangle (nearestRectangle, in the plane normal to the quad's own
  /// normal: the surface's normals at a curve's points may be another face's), as a shape to put at
  /// the quad's centroid: fitted once a sweep, and followed by the quad's centroid within it. A
  /// quad folded, or turned against the surface, gets none: its fit would hold the fold.
  void fitRectangles()
  {
    const int m = static_cast<int>(this->Quads.size());
    this->Rectangles.Offsets.resize(m);
    this->Rectangles.Fitted.assign(m, 0);
    this->Rectangles.Weight.assign(m, 1.0);
    std::vector<Eigen::Vector3d> own(m); // the quads' vector areas: their sizes and planes
    constexpr int grain = 4096;
    parallelFor(this->Options.Parallel,
      m,
      grain,
      [&](int begin, int end)
      {
        for (int q = begin; q < end; ++q)
        {
          own[q] = quadVectorArea(this->Points, this->Quads[q]);
        }
      });
    if (this->Options.SizeCompensation > 0.0 && m > 0)
    {
      // A quad's pull scales with its area (its corners' offsets squared): weighted back by the
      // mean area over its own, small quads' shapes count as much as large ones'.
      double mean = 0.0;
      for (int q = 0; q < m; ++q)
      {
        mean += own[q].norm() / m;
      }
      constexpr double bound = 4.0; // 3, 6 and 10 let one of stage 3's folds on fandisk stay
      for (int q = 0; q < m; ++q)
      {
        const double area = own[q].norm();
        const double ratio = area > 0.0 ? mean / area : bound;
        this->Rectangles.Weight[q] =
          std::clamp(std::pow(ratio, this->Options.SizeCompensation), 1.0 / bound, bound);
      }
    }
    parallelFor(this->Options.Parallel,
      m,
      grain,
      [&](int begin, int end)
      {
        for (int q = begin; q < end; ++q)
        {
          this->fitRectangle(q, own[q]);
        }
      });
  }

  /// Quad q's nearest rectangle, where it is valid and along the surface; `area` is its vector
  /// area.
  void fitRectangle(int q, const Eigen::Vector3d& area)
  {
    this->measure(q);
    if (!(this->QuadWorst[q] > 0.0)) // positive only when valid and along the surface
    {
      return;
    }
    const auto& quad = this->Quads[q];
    const std::array<Eigen::Vector3d, 4> rectangle = nearestRectangle({ this->Points[quad[0]],
                                                                        this->Points[quad[1]],
                                                                        this->Points[quad[2]],
                                                                        this->Points[quad[3]] },
      area.normalized());
    const Eigen::Vector3d centroid = this->centroid(q);
    for (int c = 0; c < 4; ++c)
    {
      this->Rectangles.Offsets[q][c] = rectangle[c] - centroid;
    }
    this->Rectangles.Fitted[q] = 1;
  }

  Eigen::Vector3d centroid(int q) const { return quadCentroid(this->Points, this->Quads[q]); }

  /// Where the averaging moves point v: a free point between its neighbours' average and the mean
  /// of its places in its quads' rectangles (RectangleWeight of the way). So does a curve point
  /// (placePoint puts it back on its curve), but only when none of its quads is poor (worst
  /// corner's scaled Jacobian 0.3 or less): moving it along the curve moves the quads on both
  /// sides, and a sliver's rectangle would drag it into the sliver fans along fandisk's curves. A
  /// point of a folded quad (which has no rectangle) takes the plain average: the rectangles of the
  /// quads around a fold pulled its points into places where untangling could not undo it
  /// (fandisk kept one of stage 3's folds at weight 0.85 and 0.9, before this rule).
  Eigen::Vector3d averagingTarget(int v) const
  {
    const double w = this->Options.RectangleWeight;
    const int kind = this->Constraints[v].Kind;
    const auto fitted = [&](int q) { return this->Rectangles.Fitted[q] != 0; };
    const auto wellShaped = [&](int q) { return this->QuadWorst[q] > PoorCorner; };
    const auto& around = this->Around[v];
    if (kind == PointConstraint::Fixed || !(w > 0.0) ||
      !std::all_of(around.begin(), around.end(), fitted) ||
      (kind >= 0 && !std::all_of(around.begin(), around.end(), wellShaped)))
    {
      return this->neighborAverage(v);
    }
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double weights = 0.0;
    for (int q : around)
    {
      const auto& quad = this->Quads[q];
      const double f = this->Rectangles.Weight[q];
      sum += f *
        (this->centroid(q) +
          this->Rectangles.Offsets[q][std::find(quad.begin(), quad.end(), v) - quad.begin()]);
      weights += f;
    }
    // Weighted as in the solved sweeps' energy (TangentPlaneSystem): each edge 1 - w, each quad w
    // times its size compensation;
    // so a free point heads for the same place in both. (A curve point's edges are those along its
    // curve only, so its quads weigh more: 0.97 at w = 0.95 inside a curve.)
    const double edges = (1.0 - w) * static_cast<double>(this->Neighbors[v].size());
    const double quads = w * weights;
    return (edges * this->neighborAverage(v) + w * sum) / (edges + quads);
  }

  /// The worst corner of quad q, against the surface's normal over it (worstCorner).
  double surfaceWorst(const std::array<int, 4>& q) const
  {
    return worstCorner(this->Points, q, quadNormal(this->PointNormal, q), this->AreaUnit);
  }

  /// The worst corner of v's k-th quad, against the surface's normal over it.
  double worstAround(int v, int k) const
  {
    return this->surfaceWorst(this->Quads[this->Around[v][k]]);
  }

  /// Makes QuadWorst[q] and QuadMeasured[q] current (they stay so until a point of q moves).
  void measure(int q)
  {
    if (this->QuadMeasured[q] == Measured::Stale)
    {
      this->record(q, this->surfaceWorst(this->Quads[q]));
    }
  }

  /// Keeps quad q's worst corner, measured where it is now, and its validity: a positive worst
  /// corner is the quad's own, so only a non-positive one needs the own corners measured.
  void record(int q, double worst)
  {
    this->QuadWorst[q] = worst;
    this->QuadMeasured[q] = worst > 0.0 || ownWorstCorner(this->Points, this->Quads[q]) > 0.0
      ? Measured::Valid
      : Measured::Invalid;
  }

  /// Point v moved other than by moveToward: its quads' measures are stale.
  void forget(int v)
  {
    for (int q : this->Around[v])
    {
      this->QuadMeasured[q] = Measured::Stale;
    }
  }

  /// The parts of the run, in order, for progress: the untanglings move only the points of poor
  /// quads, so their sweeps are quick; the averaging's and the corner sweeps' take the time (20
  /// corner sweeps about half as long as the averaging's 60). The fold repair reports nothing.
  enum class Phase
  {
    FirstUntangling,
    Averaging,
    LastUntangling,
    Straightening,
  };

  /// Progress: `done` of phase `phase`, the untanglings 5 % each, the averaging 60 %, the corner
  /// sweeps 30 %. A phase
  /// that ends before its last sweep (converged, or nothing left to untangle) reports done = 1, so
  /// the bar goes on from the next phase's start. False when cancelled.
  bool advance(Phase phase, double done)
  {
    constexpr double start[] = { 0.0, 0.05, 0.65, 0.7 }, length[] = { 0.05, 0.6, 0.05, 0.3 };
    const int k = static_cast<int>(phase);
    return !this->Progress || this->Progress(start[k] + length[k] * std::min(1.0, done));
  }

  /// Untangling: every point of a quad still folded (or nearly; after the averaging, of a poor
  /// quad) goes to its deepest place (deepestPlace) when that betters its worst quad, else, if its
  /// worst quad is folded or nearly, tries short moves in its tangent plane (along its curve, for
  /// curve points) and keeps the one that most improves its worst quad; so folds are worked out
  /// locally. False when cancelled.
  bool untangle(Phase phase)
  {
    this->Coverage.follow(this->Points, this->Options.Parallel); // coverage holds here too
    // Before the averaging only folds (and near folds) matter: it moves every point again.
    const double wanted =
      phase == Phase::LastUntangling ? this->Options.PoorQuadJacobian : NearlyFolded;
    // Before the averaging every point of a bad quad may make short moves; after it, only those
    // whose worst quad is folded or nearly (see untanglePoint).
    const double shortMovesBelow =
      phase == Phase::LastUntangling ? NearlyFolded : std::numeric_limits<double>::infinity();
    for (int sweep = 0; sweep < this->Options.UntangleSweeps; ++sweep)
    {
      std::vector<char> bad(this->N, 0);
      bool any = false;
      for (int q = 0; q < static_cast<int>(this->Quads.size()); ++q)
      {
        this->measure(q); // kept from the quad's last move when it has not moved since
        if (this->QuadWorst[q] < wanted)
        {
          for (int v : this->Quads[q])
          {
            bad[v] = this->Constraints[v].Kind != PointConstraint::Fixed;
            any = any || bad[v];
          }
        }
      }
      if (!any)
      {
        break;
      }
      for (int v = 0; v < this->N; ++v)
      {
        if (bad[v] && !this->Neighbors[v].empty())
        {
          this->untanglePoint(v, shortMovesBelow);
        }
      }
      if (!this->advance(phase, static_cast<double>(sweep + 1) / this->Options.UntangleSweeps))
      {
        return false;
      }
    }
    return this->advance(phase, 1.0);
  }

  /// Per quad around point v: whether it is valid (not inverted) now, and the edge ratio a move of
  /// v must keep it at (SqueezeLimit, or its own if lower), unless `squeeze` or a quad around v is
  /// inverted: opening a fold comes first.
  std::vector<QuadBefore> quadsAround(int v, bool squeeze = false) const
  {
    std::vector<QuadBefore> before;
    for (int q : this->Around[v])
    {
      const auto& quad = this->Quads[q];
      before.push_back({ ownWorstCorner(this->Points, quad) > 0.0,
        std::min(SqueezeLimit, edgeRatio(this->Points, quad)) });
      squeeze = squeeze || !before.back().Valid;
    }
    for (QuadBefore& quad : before)
    {
      quad.Ratio = squeeze ? 0.0 : quad.Ratio;
    }
    return before;
  }

  /// The mean length of point v's edges.
  double meanEdgeLength(int v) const
  {
    double length = 0.0;
    for (int u : this->Neighbors[v])
    {
      length += (this->Points[u] - this->Points[v]).norm();
    }
    return length / static_cast<double>(this->Neighbors[v].size());
  }

  /// Moves point v from where it is by each step (times `length`) along each direction and leaves
  /// it at the move that most raises `value` above `current`, or where it was; with `keepCovered`,
  /// only moves that keep the surface covered count. Returns the value where v is left.
  double takeBestShortMove(int v,
    const std::vector<Eigen::Vector3d>& directions,
    std::initializer_list<double> steps,
    double length,
    bool keepCovered,
    double current,
    const std::function<double()>& value)
  {
    const Eigen::Vector3d old = this->Points[v], oldNormal = this->PointNormal[v];
    const int oldFace = this->PointFace[v];
    Eigen::Vector3d best = old, bestNormal = oldNormal;
    int bestFace = oldFace;
    for (const Eigen::Vector3d& direction : directions)
    {
      for (const double step : steps)
      {
        this->PointFace[v] = oldFace;
        this->placePoint(v, old, old + step * length * direction);
        const double q = value();
        if (q > current && (!keepCovered || this->Coverage.kept(this->Points, v, old)))
        {
          current = q;
          best = this->Points[v];
          bestNormal = this->PointNormal[v];
          bestFace = this->PointFace[v];
        }
      }
    }
    this->Points[v] = best;
    this->PointNormal[v] = bestNormal;
    this->PointFace[v] = bestFace;
    this->Coverage.moved(this->Points, v, (best - old).norm());
    this->forget(v);
    return current;
  }

  /// A fold the untanglings leave is pinned: each of its points' moves that would open it folds
  /// one of that point's other quads, and those quads' points are held by theirs. So the free
  /// points within three rings of the folds (the quads whose worst corner is not above `below`)
  /// climb together, by short moves in their tangent planes, the sum over their quads of
  /// min(worst corner, 0.3): a point whose quads are all better than that stays, one next to a
  /// poor quad makes room for it, and a fold's own points open it once there is room. No move
  /// inverts a valid quad or collapses a side, nor uncovers the surface but for points of inverted
  /// quads (as in the untangling). Sweeps stop once every quad of the region is at JacobianFloor or
  /// better, nothing moves, or 10 sweeps bring nothing better; the region is left as at its best
  /// sweep (the fewest inverted quads, then the deepest worst corner, or with `below` above 0 the
  /// least its quads lack of JacobianFloor), so no worse than it was.
  void repairFolds(double below)
  {
    std::vector<char> inRegion(this->N, 0);
    std::vector<int> region;
    const auto include = [&](const std::array<int, 4>& quad)
    {
      for (int u : quad)
      {
        if (!inRegion[u])
        {
          inRegion[u] = 1;
          region.push_back(u);
        }
      }
    };
    for (const auto& quad : this->Quads)
    {
      if (!(ownWorstCorner(this->Points, quad) > below))
      {
        include(quad);
      }
    }
    for (int ring = 0; ring < 3 && !region.empty(); ++ring)
    {
      const size_t end = region.size();
      for (size_t i = 0; i < end; ++i)
      {
        for (int q : this->Around[region[i]])
        {
          include(this->Quads[q]);
        }
      }
    }
    std::sort(region.begin(), region.end()); // an order that does not depend on how it was found
    std::vector<int> regionQuads;            // the quads its points move
    for (int v : region)
    {
      regionQuads.insert(regionQuads.end(), this->Around[v].begin(), this->Around[v].end());
    }
    std::sort(regionQuads.begin(), regionQuads.end());
    regionQuads.erase(std::unique(regionQuads.begin(), regionQuads.end()), regionQuads.end());
    // The climb can trade a fold's depth for its neighbours' shapes and back: the best sweep is
    // the one with the fewest inverted quads, then, for folds, the deepest worst corner, for
    // slivers the least they lack of JacobianFloor summed (a fold the climb cannot open is the
    // worst corner, and would hide every sliver it raises).
    const double floor = this->Options.JacobianFloor;
    const auto measureRegion = [&]()
    {
      int inverted = 0;
      double worst = 1.0, lacking = 0.0;
      for (int q : regionQuads)
      {
        const double corner = ownWorstCorner(this->Points, this->Quads[q]);
        inverted += !(corner > 0.0);
        worst = std::min(worst, corner);
        lacking += std::max(0.0, floor - corner);
      }
      return std::make_tuple(-inverted, below > 0.0 ? -lacking : worst, worst); // larger is better
    };
    const auto save = [&](std::vector<Eigen::Vector3d>& points,
                        std::vector<Eigen::Vector3d>& normals,
                        std::vector<int>& faces)
    {
      points.clear();
      normals.clear();
      faces.clear();
      for (int v : region)
      {
        points.push_back(this->Points[v]);
        normals.push_back(this->PointNormal[v]);
        faces.push_back(this->PointFace[v]);
      }
    };
    std::vector<Eigen::Vector3d> bestPoints, bestNormals;
    std::vector<int> bestFaces;
    save(bestPoints, bestNormals, bestFaces);
    auto best = measureRegion();
    // A region with a fold (an inverted quad, as measureRegion counts them) may squeeze its quads
    // past SqueezeLimit to open it; one of slivers only may not.
    const bool squeeze = std::get<0>(best) < 0;
    bool moved = true;
    for (int sweep = 0, sinceBest = 0;
         sweep < this->Options.FoldRepairSweeps && moved && sinceBest < 10 && !region.empty();
         ++sweep)
    {
      moved = false;
      for (int v : region)
      {
        if (this->Constraints[v].Kind == PointConstraint::Free && !this->Neighbors[v].empty())
        {
          moved = this->climbFromFold(v, squeeze) || moved;
        }
      }
      const auto now = measureRegion();
      ++sinceBest;
      if (now > best)
      {
        best = now;
        sinceBest = 0;
        save(bestPoints, bestNormals, bestFaces);
      }
      if (std::get<2>(now) >= floor)
      {
        break;
      }
    }
    for (size_t i = 0; i < region.size(); ++i)
    {
      const int v = region[i];
      const double distance = (bestPoints[i] - this->Points[v]).norm();
      this->Points[v] = bestPoints[i];
      this->Coverage.moved(this->Points, v, distance);
      this->PointNormal[v] = bestNormals[i];
      this->PointFace[v] = bestFaces[i];
      this->forget(v);
    }
  }

  /// The quads folded over a ridge (bent beyond FoldedOverBend) that no corner measure sees: their
  /// free points, in order, make the short move that most lowers the bend beyond FoldedOverBend
  /// of their quads, none of which may break or fall below UnfoldFloor (or below its worst corner
  /// now, if lower), measured against the surface, the surface kept covered; UnfoldSweeps sweeps,
  /// or until none moves.
  void unfold()
  {
    if (this->Options.UnfoldSweeps <= 0)
    {
      return;
    }
    std::vector<char> inRegion(this->N, 0);
    std::vector<int> region;
    for (const auto& quad : this->Quads)
    {
      if (quadBend(this->Points, quad) > FoldedOverBend)
      {
        for (int u : quad)
        {
          if (!inRegion[u] && this->Constraints[u].Kind == PointConstraint::Free &&
            !this->Neighbors[u].empty())
          {
            inRegion[u] = 1;
            region.push_back(u);
          }
        }
      }
    }
    std::sort(region.begin(), region.end()); // found in quad order; moved in point order
    bool moved = !region.empty();
    for (int sweep = 0; sweep < this->Options.UnfoldSweeps && moved; ++sweep)
    {
      moved = false;
      for (int v : region)
      {
        moved = this->unfoldPoint(v) || moved;
      }
    }
  }

  /// One move of unfold() for free point v; true when v moved.
  bool unfoldPoint(int v)
  {
    const std::vector<int>& around = this->Around[v];
    const std::vector<QuadBefore> was = this->quadsAround(v);
    // Per quad around: its worst corner against its own normal and against the surface (turned
    // against it: below -1), each to stay at UnfoldFloor or, where it is below already, where it is
    // (against the surface alone, a quad already turned could be flattened: mech-holes-shark at
    // resolution 32 kept a quad at 5e-14). No MinEdgeRatio: opening a fold comes first, as for the
    // points of poor quads (held to it, rocker-arm-sharp kept 7 of its 17 rather than 5).
    const auto worstOf = [&](int q)
    {
      const auto& quad = this->Quads[q];
      const Eigen::Vector3d area = quadVectorArea(this->Points, quad);
      const double own = ownWorstCorner(this->Points, quad, area);
      return std::make_pair(
        own, worstCorner(area, own, quadNormal(this->PointNormal, quad), this->AreaUnit));
    };
    std::vector<std::pair<double, double>> floor;
    for (int q : around)
    {
      const auto [own, surface] = worstOf(q);
      floor.emplace_back(std::min(UnfoldFloor, own), std::min(UnfoldFloor, surface));
    }
    const auto excess = [&]()
    {
      double sum = 0.0;
      for (size_t k = 0; k < around.size(); ++k)
      {
        const auto& quad = this->Quads[around[k]];
        const auto [own, surface] = worstOf(around[k]);
        if (brokenBy(this->Points, quad, was[k]) || own < floor[k].first ||
          surface < floor[k].second)
        {
          return -std::numeric_limits<double>::infinity();
        }
        sum += std::max(0.0, quadBend(this->Points, quad) - FoldedOverBend);
      }
      return -sum; // larger is better
    };
    const double before = excess();
    if (!(before < 0.0))
    {
      return false; // none of v's quads is folded over
    }
    return this->takeBestShortMove(v,
             tangentDirections(this->PointNormal[v], 16),
             { 0.3, 0.1, 0.03, 0.01 },
             this->meanEdgeLength(v),
             true,
             before,
             excess) > before;
  }

  /// One step of repairFolds for free point v: the best of short moves for the sum of its quads'
  /// worst corners, each counted up to 0.3, squeezing quads past SqueezeLimit only when `squeeze`.
  /// True when v moved.
  bool climbFromFold(int v, bool squeeze)
  {
    constexpr double enough = 0.3; // 0.5 left one more of the Loop-subdivided rocker-arm's folds
    const std::vector<QuadBefore> was = this->quadsAround(v, squeeze);
    const auto score = [&]()
    {
      double sum = 0.0;
      for (size_t k = 0; k < this->Around[v].size(); ++k)
      {
        const auto& quad = this->Quads[this->Around[v][k]];
        if (brokenBy(this->Points, quad, was[k]))
        {
          return -std::numeric_limits<double>::infinity();
        }
        sum += std::min(enough, ownWorstCorner(this->Points, quad));
      }
      return sum;
    };
    const double before = score();
    if (before >= enough * static_cast<double>(this->Around[v].size()))
    {
      return false; // every quad of v is good enough
    }
    const bool keepCovered =
      std::all_of(was.begin(), was.end(), [](const QuadBefore& q) { return q.Valid; });
    // Sixteen directions in the tangent plane, finer steps than the untangling's: the folds left
    // are among slivers.
    return this->takeBestShortMove(v,
             tangentDirections(this->PointNormal[v], 16),
             { 0.3, 0.1, 0.03, 0.01, 0.003, 0.001 },
             this->meanEdgeLength(v),
             keepCovered,
             before,
             score) > before;
  }

  /// The unit direction of curve point v's curve where it is (zero when none): a nudge of a tenth
  /// of `length` towards a neighbour on the curve, projected back onto the curve within twice the
  /// nudge (its own stretch, as placePoint keeps it).
  Eigen::Vector3d curveDirection(int v, double length) const
  {
    const Eigen::Vector3d& p = this->Points[v];
    const Eigen::Vector3d toward = (this->Points[this->Neighbors[v][0]] - p).normalized();
    const Eigen::Vector3d along =
      closestPointOnPolylineNear(
        this->Polylines[this->Constraints[v].Kind], p, p + 0.1 * length * toward, 0.2 * length) -
      p;
    return along.norm() > 0.0 ? Eigen::Vector3d(along.normalized()) : Eigen::Vector3d::Zero();
  }

  /// Untangles point v; short moves only when its worst quad is below `shortMovesBelow`.
  void untanglePoint(int v, double shortMovesBelow)
  {
    // The worst quad around v; a place that inverts a quad that was not, collapses a side or
    // squeezes a quad past SqueezeLimit (brokenBy) is never better.
    const std::vector<QuadBefore> was = this->quadsAround(v);
    const auto quality = [&]()
    {
      double worst = 1.0;
      for (size_t k = 0; k < this->Around[v].size(); ++k)
      {
        if (brokenBy(this->Points, this->Quads[this->Around[v][k]], was[k]))
        {
          return -std::numeric_limits<double>::infinity();
        }
        worst = std::min(worst, this->worstAround(v, static_cast<int>(k)));
      }
      return worst;
    };
    const double length = this->meanEdgeLength(v);
    const Eigen::Vector3d old = this->Points[v], oldNormal = this->PointNormal[v];
    const int oldFace = this->PointFace[v];
    const double bestQuality = quality();
    // An inverted quad is worse than an uncovered vertex: coverage binds only points whose quads
    // are all valid (nearly folded ones).
    const bool keepCovered = bestQuality > 0.0;
    const int kind = this->Constraints[v].Kind;
    // Directions: eight in the tangent plane, or the two along the curve.
    std::vector<Eigen::Vector3d> directions;
    if (kind >= 0)
    {
      const Eigen::Vector3d along = this->curveDirection(v, length);
      if (!along.isZero(0.0))
      {
        directions = { along, -along };
      }
    }
    else
    {
      directions = tangentDirections(oldNormal, 8);
    }
    // First the place deepest inside the half-planes of its quads' corners, in the tangent plane
    // (on a flat region each corner's sign is linear in the point, so this undoes any fold the
    // point alone can): taken when it gets deeper than where the point is and its worst quad
    // better.
    Eigen::Vector3d move;
    if (kind == PointConstraint::Free &&
      deepestPlace(this->Points, this->Quads, this->Around[v], v, this->PointNormal[v], move))
    {
      this->placePoint(v, old, old + move);
      if (quality() > bestQuality && (!keepCovered || this->Coverage.kept(this->Points, v, old)))
      {
        this->Coverage.moved(this->Points, v, (this->Points[v] - old).norm());
        this->forget(v);
        return;
      }
      this->Points[v] = old;
      this->PointNormal[v] = oldNormal;
      this->PointFace[v] = oldFace;
    }
    // Else the best of short moves in every direction, after the averaging only for a point of a
    // quad folded or nearly: for merely poor quads these moves, which look at the worst quad only,
    // made the rest worse (fandisk's mean corner deviation 15.3 -> 17.0 degrees,
    // mech-holes-shark 11.5 -> 12.4). Without directions the point stays where it was.
    if (!(bestQuality < shortMovesBelow))
    {
      directions.clear();
    }
    this->takeBestShortMove(
      v, directions, { 0.3, 0.1, 0.03 }, length, keepCovered, bestQuality, quality);
  }

  /// The averaging sweeps, every SolveInterval-th toward the solved fixed point; false when
  /// cancelled.
  bool average(QuadMeshSmoothingReport& report)
  {
    std::vector<Eigen::Vector3d> relaxed;
    std::optional<TangentPlaneSystem> system; // set up at the first solved sweep
    double cycleMoved = 0.0;                  // the moves' lengths since the last solved sweep
    long cycleMoves = 0;                      // and how many points could move
    for (int iteration = 0; iteration < this->Options.Iterations; ++iteration)
    {
      this->Coverage.follow(this->Points, this->Options.Parallel);
      if (this->Options.RectangleWeight > 0.0)
      {
        this->fitRectangles();
      }
      bool global = this->Unknowns > 0 && this->Options.SolveInterval > 0 &&
        iteration % this->Options.SolveInterval == 0;
      if (global && !system)
      {
        system.emplace(this->Neighbors, this->Quads, this->Unknown, this->Unknowns);
      }
      global = global &&
        system->solve(this->Points,
          this->PointNormal,
          this->Rectangles,
          this->Options.RectangleWeight,
          this->Options.SolveTolerance,
          relaxed,
          this->Options.Parallel);
      this->sweepBlocks([&](int v, std::vector<double>& after)
        { return this->sweepPoint(v, global, relaxed, after); });
      double largest = 0.0;
      for (const double moved : this->SweepMove)
      {
        if (moved == Skipped)
        {
          continue;
        }
        ++cycleMoves;
        report.RejectedMoves += moved < 0.0;
        largest = std::max(largest, moved);
        cycleMoved += std::max(0.0, moved);
      }
      report.Iterations = iteration + 1;
      report.LastMove = largest;
      if (!this->advance(
            Phase::Averaging, static_cast<double>(iteration + 1) / this->Options.Iterations))
      {
        return false;
      }
      // Converged when the points' mean move per sweep over a cycle (a solved sweep and the local
      // ones up to the next) is below Tolerance of the mean edge. (The largest move is no test: a
      // few points at the surface-distance limit, pulled and pushed back, move half an edge every
      // sweep.) The last sweeps report theirs even when they end no cycle.
      const bool cycleEnds = (iteration + 1) % std::max(1, this->Options.SolveInterval) == 0;
      if (cycleEnds || iteration + 1 == this->Options.Iterations)
      {
        report.MeanMove = cycleMoves > 0 ? cycleMoved / (cycleMoves * this->meanEdgeLength()) : 0.0;
        if (cycleEnds && report.MeanMove < this->Options.Tolerance)
        {
          break;
        }
        cycleMoved = 0.0;
        cycleMoves = 0;
      }
    }
    return this->advance(Phase::Averaging, 1.0);
  }

  /// One sweep over the movable points: SweepMove[v] = move(v, scratch), the length point v
  /// moved (-1 when it stayed). Blocks of one colour share no quad, so their moves are
  /// independent: they run on Parallel, a block's points one after another, a task per block
  /// (a colour of one block runs alone); each point's move is kept to be summed in the points'
  /// order.
  void sweepBlocks(const std::function<double(int v, std::vector<double>& scratch)>& move)
  {
    // A block (BlockSize points, a few hundred microseconds of moves) is work enough for a task:
    // in ranges of 8 the goal's 4.8K quads (37 blocks in 11 colours, 1-6 each) swept on one thread
    // whatever the threads (stage 4 on 2 threads: 0.67-0.81 s, ranges of one block 0.54-0.69 s).
    constexpr int blocksPerRange = 1;
    for (const std::vector<int>& blocks : this->BlockColors)
    {
      parallelFor(this->Options.Parallel,
        static_cast<int>(blocks.size()),
        blocksPerRange,
        [&](int begin, int end)
        {
          std::vector<double> scratch; // moveToward's, per quad around the point
          for (int i = begin; i < end; ++i)
          {
            for (int v : this->Blocks[blocks[i]])
            {
              this->SweepMove[v] = move(v, scratch);
            }
          }
        });
    }
  }

  /// The corner sweeps, before the unfolding: every movable point steps (Gauss-Newton,
  /// over-relaxed, reweighted, in its tangent plane or along its curve) toward the least sum of
  /// cornerPenalty over the differences from 90 degrees of the corners it shapes, those at it and
  /// at its two neighbours in each of its quads. The averaging squares quads through their
  /// rectangles, which a quad between uneven neighbours cannot reach; the corners themselves are
  /// what the statistics measure. A step is kept only where it lowers that sum, under the
  /// averaging's guards (moveToward), with no quad brought below PoorCorner (else the sum trades a
  /// sliver's corner for its neighbours': the worst quads of seven of the nine shared cases fell to
  /// the floor of 0.02). CornerSweeps sweeps, unless one moves nothing (their moves shrink slowly:
  /// no tolerance stops them well). False when cancelled.
  bool straighten(QuadMeshSmoothingReport& report)
  {
    // Every sample to its nearest quad afresh, and held to it (see SurfaceCoverage::assign). The
    // quads are those assign() took at the start, so it cannot fail here (if it did, no sweeps).
    if (this->Options.MaxSurfaceDistance > 0.0 && this->Options.CornerSweeps > 0 &&
      !this->Coverage.assign(this->Points, this->Options.Parallel, true))
    {
      return this->advance(Phase::Straightening, 1.0);
    }
    for (int sweep = 0; sweep < this->Options.CornerSweeps; ++sweep)
    {
      this->Coverage.follow(this->Points, this->Options.Parallel);
      this->sweepBlocks(
        [&](int v, std::vector<double>& after) { return this->straightenPoint(v, after); });
      double moved = 0.0;
      for (const double m : this->SweepMove)
      {
        moved += std::max(0.0, m);
      }
      report.CornerSweeps = sweep + 1;
      if (!this->advance(
            Phase::Straightening, static_cast<double>(sweep + 1) / this->Options.CornerSweeps))
      {
        return false;
      }
      if (!(moved > 0.0))
      {
        break;
      }
    }
    return this->advance(Phase::Straightening, 1.0);
  }

  /// Calls f(a, b, c, role) for each corner point v shapes, cornerAngle(a, b, c), in one order:
  /// in each of its quads its own corner (v is a: role 0), the next point's (v is b: 1) and the
  /// previous point's (v is c: 2).
  template<class F>
  void forEachShapedCorner(int v, F&& f) const
  {
    for (int q : this->Around[v])
    {
      const auto& quad = this->Quads[q];
      const int c = static_cast<int>(std::find(quad.begin(), quad.end(), v) - quad.begin());
      const Eigen::Vector3d& next = this->Points[quad[(c + 1) % 4]];
      const Eigen::Vector3d& opposite = this->Points[quad[(c + 2) % 4]];
      const Eigen::Vector3d& previous = this->Points[quad[(c + 3) % 4]];
      const Eigen::Vector3d& p = this->Points[v];
      f(p, previous, next, 0);
      f(next, p, opposite, 1);
      f(previous, opposite, p, 2);
    }
  }

  /// The sum of cornerPenalty over the differences from a right angle of the corners point v
  /// shapes.
  double cornerEnergy(int v) const
  {
    double sum = 0.0;
    this->forEachShapedCorner(v,
      [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, int)
      {
        const double angle = cornerAngle(a, b, c) - RightAngle;
        sum += cornerPenalty(angle);
      });
    return sum;
  }

  /// One corner step of point v (see straighten): the length moved, -1 when it stays. Points of
  /// folded quads, or of quads turned against the surface, stay: their angles mean nothing.
  double straightenPoint(int v, std::vector<double>& after)
  {
    for (int q : this->Around[v])
    {
      this->measure(q);
      if (!(this->QuadWorst[q] > 0.0))
      {
        return -1.0;
      }
    }
    Eigen::Matrix<double, 3, 2> basis = Eigen::Matrix<double, 3, 2>::Zero();
    const double length = this->meanEdgeLength(v);
    if (this->Constraints[v].Kind == PointConstraint::Free)
    {
      basis = tangentFrame(this->PointNormal[v]);
    }
    else
    {
      basis.col(0) = this->curveDirection(v, length);
    }
    // The residuals (corner angle less a right angle) and their gradients in v's directions,
    // weighted for cornerPenalty, and their penalties summed as cornerEnergy sums them (the same
    // bits).
    Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
    Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
    double before = 0.0;
    this->forEachShapedCorner(v,
      [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, int role)
      {
        // v at a side's end moves that end; v at the corner moves it against both.
        Eigen::Vector3d gradient;
        if (role == 1)
        {
          gradient = cornerAngleGradient(a, b, c);
        }
        else if (role == 2)
        {
          gradient = cornerAngleGradient(a, c, b);
        }
        else
        {
          gradient = -cornerAngleGradient(a, b, c) - cornerAngleGradient(a, c, b);
        }
        const Eigen::Vector2d j = basis.transpose() * gradient;
        const double residual = cornerAngle(a, b, c) - RightAngle;
        const double weight = cornerWeight(residual);
        normal += weight * j * j.transpose();
        rhs += weight * residual * j;
        before += cornerPenalty(residual);
      });
    const Eigen::Vector3d& p = this->Points[v];
    // A little damping, and steps of at most half an edge: where the corners barely change with
    // the point, Gauss-Newton would send it far.
    normal.diagonal().array() += 1e-6 * normal.trace() + 1e-300;
    if (basis.col(1).isZero(0.0))
    {
      normal(1, 1) = 1.0; // a curve point: one direction only
    }
    Eigen::Vector3d step = CornerOverRelaxation * basis * normal.ldlt().solve(-rhs);
    // Exactly zero (Eigen's isZero() is |x| <= 1e-12: a length, so one model's steps but not the
    // same model's in other units).
    if (!step.allFinite() || step.isZero(0.0))
    {
      return -1.0;
    }
    if (step.norm() > 0.5 * length)
    {
      step *= 0.5 * length / step.norm();
    }
    return this->moveToward(
      v, p + step, after, [&]() { return this->cornerEnergy(v) < before; }, PoorCorner);
  }

  /// One averaging move of point v (a solved sweep's target when `global`): the length moved, -1
  /// when it stays.
  double sweepPoint(int v,
    bool global,
    const std::vector<Eigen::Vector3d>& relaxed,
    std::vector<double>& after)
  {
    // A point pulled toward an uncovered sample takes the local target: against the solved one,
    // which moves all its neighbours too, the pull does not win (mech-holes-shark kept a sample at
    // 1.31 % of the diagonal, rather than within 1 %, solving every 2 sweeps). A curve point so
    // pulled heads for the sample alone: the average of its neighbours along the curve draws it
    // back (mech-holes-shark's boundary spike stayed at 1.14 %).
    const Eigen::Vector3d& pull = this->Coverage.pull(v);
    const bool solved = global && this->Unknown[v] >= 0 && pull.isZero(0.0);
    Eigen::Vector3d target = this->Points[v];
    if (this->Constraints[v].Kind < 0 || pull.isZero(0.0))
    {
      target = solved ? relaxed[v] : this->averagingTarget(v);
    }
    target += pull;
    return this->moveToward(v, target, after);
  }

  /// The movable points (not fixed, in a quad) in blocks of BlockSize consecutive ones, and the
  /// blocks by colour, no two blocks of a colour sharing a quad; greedy in order, so the same on
  /// every run. Stage 3 numbers a template's points together, so a block is a piece of surface, and
  /// each thread writes memory of its own (two threads 1.8 times faster than one at 288K vertices;
  /// blocks grown breadth first over the edges, their points scattered in memory, 1.2 times).
  void colorBlocks()
  {
    constexpr size_t BlockSize = 128;
    const auto movable = [&](int v)
    { return this->Constraints[v].Kind != PointConstraint::Fixed && !this->Neighbors[v].empty(); };
    std::vector<int> block(this->N, -1);
    for (int v = 0; v < this->N; ++v)
    {
      if (!movable(v))
      {
        continue;
      }
      if (this->Blocks.empty() || this->Blocks.back().size() >= BlockSize)
      {
        this->Blocks.emplace_back();
      }
      block[v] = static_cast<int>(this->Blocks.size()) - 1;
      this->Blocks.back().push_back(v);
    }
    std::vector<std::vector<int>> conflicts(this->Blocks.size());
    for (const auto& quad : this->Quads)
    {
      for (int a : quad)
      {
        for (int c : quad)
        {
          if (block[a] >= 0 && block[c] >= 0 && block[a] != block[c] &&
            std::find(conflicts[block[a]].begin(), conflicts[block[a]].end(), block[c]) ==
              conflicts[block[a]].end())
          {
            conflicts[block[a]].push_back(block[c]);
          }
        }
      }
    }
    std::vector<int> color(this->Blocks.size(), -1);
    std::vector<char> taken;
    for (size_t b = 0; b < this->Blocks.size(); ++b)
    {
      taken.assign(taken.size(), 0);
      for (int c : conflicts[b])
      {
        if (color[c] >= 0)
        {
          taken.resize(std::max(taken.size(), static_cast<size_t>(color[c]) + 1), 0);
          taken[color[c]] = 1;
        }
      }
      color[b] = static_cast<int>(std::find(taken.begin(), taken.end(), 0) - taken.begin());
      if (color[b] >= static_cast<int>(this->BlockColors.size()))
      {
        this->BlockColors.resize(color[b] + 1);
      }
      this->BlockColors[color[b]].push_back(static_cast<int>(b));
    }
  }

  double meanEdgeLength() const { return tqm::meanEdgeLength(this->Points, this->Quads); }

  /// Moves point v toward `target` (Relaxation of the way, else half of that, up to four times)
  /// unless that folds a quad around it, brings one below `floor` (JacobianFloor if none; or
  /// lower, where it is below already) or below MinEdgeRatio (likewise), uncovers the surface or
  /// is not `better`; the length moved, or -1 when it stays.
  double moveToward(int v,
    const Eigen::Vector3d& target,
    std::vector<double>& after,
    const std::function<bool()>& better = {},
    std::optional<double> floor = {})
  {
    const double lowest = floor.value_or(this->Options.JacobianFloor);
    const std::vector<int>& around = this->Around[v];
    const int m = static_cast<int>(around.size());
    // The corner quality of the quads around the point before the move (kept in QuadWorst and
    // QuadMeasured until a move is accepted), and after it.
    for (int k = 0; k < m; ++k)
    {
      this->measure(around[k]);
    }
    after.resize(m);
    // The edge ratio a quad must keep: MinEdgeRatio (SqueezeLimit at least), or its own before the
    // move if lower. Only SqueezeLimit for a point pulled toward an uncovered sample (covering the
    // surface comes first: fandisk turned by 10 degrees was left 1.19 % of the diagonal from it)
    // or of a poor quad (see EdgeRatioHeldFrom); none for a point of a quad nearly folded (opening
    // it comes first: held to SqueezeLimit, fandisk turned by 25 degrees kept an inverted quad).
    const auto below = [&](double limit)
    {
      return std::any_of(
        around.begin(), around.end(), [&](int q) { return !(this->QuadWorst[q] >= limit); });
    };
    const bool held = this->Coverage.pull(v).isZero(0.0) && !below(EdgeRatioHeldFrom);
    const double ratioFloor =
      below(NearlyFolded) ? 0.0 : std::max(SqueezeLimit, held ? this->Options.MinEdgeRatio : 0.0);
    const Eigen::Vector3d old = this->Points[v], oldNormal = this->PointNormal[v];
    // Whether quad q keeps its edge ratio; its ratio before the move is needed (v put back for a
    // moment) only when the one after is below the floor, which is rare.
    const auto keepsRatio = [&](int q)
    {
      if (!(ratioFloor > 0.0))
      {
        return true; // no floor here: nothing to measure
      }
      const double ratio = edgeRatio(this->Points, this->Quads[q]);
      if (ratio >= ratioFloor)
      {
        return true;
      }
      const Eigen::Vector3d moved = this->Points[v];
      this->Points[v] = old;
      const double before = edgeRatio(this->Points, this->Quads[q]);
      this->Points[v] = moved;
      return ratio >= before;
    };
    const int oldFace = this->PointFace[v];
    double step = this->Options.Relaxation;
    for (int attempt = 0; attempt < 5; ++attempt, step *= 0.5)
    {
      this->PointFace[v] = oldFace;
      this->placePoint(v, old, old + step * (target - old));
      bool accepted = true;
      for (int k = 0; k < m && accepted; ++k)
      {
        after[k] = this->worstAround(v, k);
        const int q = around[k];
        accepted = after[k] > 0.0
          ? (after[k] >= lowest || after[k] >= this->QuadWorst[q])
          : (after[k] >= this->QuadWorst[q] &&
              !brokenBy(this->Points,
                this->Quads[q],
                { this->QuadMeasured[q] == Measured::Valid, 0.0 })); // ratio: keepsRatio
        accepted = accepted && keepsRatio(q);
      }
      if (accepted && (!better || better()) && this->Coverage.kept(this->Points, v, old))
      {
        const double distance = (this->Points[v] - old).norm();
        this->Coverage.moved(this->Points, v, distance);
        for (int k = 0; k < m; ++k)
        {
          this->record(around[k], after[k]);
        }
        return distance;
      }
    }
    this->Points[v] = old;
    this->PointNormal[v] = oldNormal;
    this->PointFace[v] = oldFace;
    return -1.0;
  }

  std::vector<Eigen::Vector3d>& Points;
  const std::vector<std::array<int, 4>>& Quads;
  const std::vector<PointConstraint>& Constraints;
  const std::vector<std::vector<Eigen::Vector3d>>& Polylines;
  const SurfaceProjection& Project;
  const QuadMeshSmoothingOptions& Options;
  const ProgressCallback& Progress;
  const int N;
  std::vector<std::vector<int>> Neighbors, Around; ///< per point: its neighbours, its quads
  /// The surface normal at every point, for judging fold-overs against the surface (a quad's own
  /// normal flips with the quad), and the face it was projected onto.
  std::vector<Eigen::Vector3d> PointNormal;
  std::vector<int> PointFace;
  SurfaceCoverage Coverage;   ///< off when MaxSurfaceDistance is 0
  RectangleShapes Rectangles; ///< fitted at the start of every averaging sweep
  /// Per quad, its worst corner against the surface (worstCorner) and whether it is valid
  /// (ownWorstCorner > 0), as measured where its points are, unless stale.
  enum class Measured : signed char
  {
    Stale,
    Valid,
    Invalid,
  };
  std::vector<double> QuadWorst;
  std::vector<Measured> QuadMeasured;
  double AreaUnit = 1.0; ///< the square of the mean edge length at the start (see worstCorner)
  /// The averaging sweeps' blocks of points and the blocks by colour (colorBlocks), and per point
  /// its last move (length, -1 when it stayed; Skipped, from the start, when it may not move: every
  /// other point is in a block, so each sweep writes it).
  std::vector<std::vector<int>> Blocks, BlockColors;
  std::vector<double> SweepMove;
  static constexpr double Skipped = -2.0;
  std::vector<int> Unknown; ///< per point: its index in the solved sweeps, or -1
  int Unknowns = 0;
};

} // namespace

Status smoothQuadMesh(std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads,
  const std::vector<PointConstraint>& constraints,
  const std::vector<std::vector<Eigen::Vector3d>>& polylines,
  const SurfaceProjection& project,
  const std::vector<Eigen::Vector3d>& surfaceSamples,
  const QuadMeshSmoothingOptions& options,
  QuadMeshSmoothingReport& report,
  const ProgressCallback& progress)
{
  report = QuadMeshSmoothingReport();
  const int n = static_cast<int>(points.size());
  if (static_cast<int>(constraints.size()) != n)
  {
    return Status::Error("one constraint per point is needed");
  }
  if (!(options.RectangleWeight >= 0.0 && options.RectangleWeight <= 1.0))
  {
    return Status::Error("the rectangle weight must be in [0, 1]");
  }
  if (!(options.SizeCompensation >= 0.0 && options.SizeCompensation <= 2.0))
  {
    return Status::Error("the size compensation must be in [0, 2]");
  }
  if (!(options.SolveTolerance > 0.0 && options.SolveTolerance < 1.0))
  {
    return Status::Error("the solve tolerance must be in (0, 1)");
  }
  if (!(options.MinEdgeRatio >= 0.0 && options.MinEdgeRatio < 1.0))
  {
    return Status::Error("the least edge ratio must be in [0, 1)");
  }
  for (const PointConstraint& c : constraints)
  {
    if (c.Kind >= static_cast<int>(polylines.size()) || (c.Kind >= 0 && polylines[c.Kind].empty()))
    {
      return Status::Error("a point names a curve that has no polyline");
    }
  }
  QuadMeshSmoother smoother(
    points, quads, constraints, polylines, project, surfaceSamples, options, progress);
  return smoother.run(report);
}

} // namespace tqm
