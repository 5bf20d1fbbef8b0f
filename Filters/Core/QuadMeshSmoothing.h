// QuadMeshSmoothing: stage 4, vertex optimization of the template quad mesh on the input surface
// (paper section 6), with guarantees the paper lacks.
//
// Every iteration moves each point a fraction (Relaxation) of the way to its target, then back
// onto where it must stay. A free point's target blends the average of its neighbours (which
// evens the edges) with the mean of its places in its quads' nearest rectangles, fitted at the
// start of the sweep and carried along with each quad's centroid (RectangleWeight): plain
// averaging keeps the shear the templates inherit from T's uneven triangles, a rectangle has
// square corners whatever its side ratio. Folded quads get no rectangle. Points are put back:
//  - free points onto the surface (the caller's closest-point projection);
//  - points inside a feature curve (or a boundary segment) blend the average of their neighbours
//    along the curve with their rectangles' places when all their quads are fitted and none is
//    poor (else the average alone), and are projected onto the curve's polyline, so they slide
//    along it (a point of a folded quad, free or not, takes the average alone);
//  - fixed points (base vertices: sites and curve ends) do not move.
// A move that would turn a quad around the point against the surface's normal, or give it a corner
// with non-positive scaled Jacobian (against the quad's own normal, as vtkMeshQuality measures it),
// where it had none, or make an already bad quad worse, is halved up to four times and otherwise
// dropped: no fold-overs are created. So is a move that leaves a surface sample (a vertex of the
// input) farther than MaxSurfaceDistance from the quads around the point (in the corner sweeps,
// from its own nearest quad, found afresh before them; a sample passes to a nearer quad as soon as
// a move takes its own beyond the limit), and farther than before:
// averaging alone slides the mesh off tips and thin ridges, shaving them; and the points of a quad
// farther than that from its nearest samples are pulled towards them (a curve point straight to
// where its curve passes closest, leaving its average aside).
// A sweep moves the points block by block, one colour of blocks after another (no two blocks of a
// colour share a quad, so their moves are independent and run at once on Parallel), each block's
// points in order: the result is the same whatever runs the blocks.
// Free points average their neighbours laid into their tangent plane at their true distances;
// every SolveInterval sweeps they head for the averaging's fixed point (edges and rectangles), one
// sparse solve instead (but those pulled toward an uncovered sample).
// Iterations stop early when the points' mean move over a cycle of SolveInterval sweeps falls
// below Tolerance of the mean edge length. Before and after them, the
// points of quads folded or nearly so (worst scaled Jacobian below 0.05) are untangled
// (UntangleSweeps sweeps): a free point goes to the Chebyshev centre of the half-planes its quads'
// corners need in its tangent plane when that betters its worst quad, else every point tries short
// moves in its tangent plane (along its curve) and keeps the best for its worst quad; coverage
// binds these moves too, except for points with an inverted quad (a fold is worse). After the
// averaging, free points of poor quads (worst scaled Jacobian below PoorQuadJacobian) also go to
// that Chebyshev centre where it betters their worst quad. An averaging move is refused where it
// would fold a quad or bring one below JacobianFloor (a sliver the untangling might not open).
// Then folds the untanglings leave (pinned by the quads around them) are worked out jointly: the
// free points within three rings of them climb, by short moves, the sum of their quads' worst
// corners (FoldRepairSweeps sweeps); then so do those around the quads still below JacobianFloor
// (slivers) and any fold left, in a region of their own. Then corner sweeps (CornerSweeps): every
// point of valid quads takes an over-relaxed Gauss-Newton step, in its tangent plane or along its
// curve, toward the least sum of sqrt(r^2 + 0.1^2) over the differences r (radians) from 90 degrees
// of the corners it shapes (near |r|, which the mean corner deviation sums), kept
// where it lowers that sum under the averaging's guards and brings no quad below a worst corner of
// 0.3 (or lower, where it is below already). The rectangles square each quad on its own; these
// sweeps trade corners between neighbours, which is what a quad between uneven neighbours needs.
// Then the free points of quads folded over a ridge (quadBend over 90 degrees, which the scaled
// Jacobian need not see) make short moves to unfold them (UnfoldSweeps).
#ifndef tqm_QuadMeshSmoothing_h
#define tqm_QuadMeshSmoothing_h

#include "ParallelFor.h"
#include "ProgressCallback.h"
#include "QuadCorners.h"
#include "Status.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <vector>

namespace tqm
{

struct QuadMeshSmoothingOptions
{
  int Iterations = 60;     ///< at most this many sweeps
  double Relaxation = 1.0; ///< fraction of the way to the target, in (0, 1]
  /// Stop when the points' mean move per sweep over a cycle (a solved sweep and the local ones up
  /// to the next; every sweep when SolveInterval is 0) falls below this fraction of the mean edge
  /// length. The rectangles' fits and the solves
  /// converge slowly (like as-rigid-as-possible's local and global steps): on the shared cases
  /// 30 sweeps left 0.1-0.6 degrees of mean corner deviation that 60 take (armadillo 8.1 -> 7.5,
  /// rocker-arm-sites 8.0 -> 7.6; fertility Loop-subdivided 3 times 9.4 -> 7.7; at rectangle
  /// weight 0.85); at 0.0075 and weight 0.95 camelhead, fandisk and mech-holes-shark use all 60,
  /// the other shared cases stop after 38-56.
  double Tolerance = 0.0075;
  /// Every this many sweeps (from the first), one sweep moves the free points toward the
  /// averaging's fixed point, solved at once in their tangent planes (the long waves local
  /// averaging is slow to smooth out); 0: never.
  int SolveInterval = 2;
  /// The solved sweeps stop their conjugate gradients at this relative residual: the local sweeps
  /// finish the job, and the next solve comes soon. 1e-3 took twice the iterations for the same
  /// quality (fertility Loop-subdivided 3 times, 140K quads: stage 4 20.6 -> 15.6 s at 1e-2); a
  /// factorization took 3 s at 290K unknowns.
  double SolveTolerance = 1e-2;
  /// How much each quad is pulled toward its nearest rectangle (which squares its corners
  /// whatever its side ratio) against the pull of the plain averaging toward equal edges, in
  /// [0, 1]; both in the local sweeps and in the solved ones. With the sweeps run to convergence,
  /// 0.95 against 0.85: armadillo 7.5 -> 6.3 degrees, camelhead 5.3 -> 4.3, eight 5.5 -> 4.2,
  /// fertility 8.5 -> 7.9, rocker-arm 9.8 -> 8.5 and 7.6 -> 6.1, the hex nut 7.8 -> 6.1, fandisk
  /// 18.9 -> 19.2. 1 leaves the edges uneven (fandisk 22.5, mech-holes-shark 17.0); 0.90-0.94
  /// keep one of stage 3's folds on fandisk (a sliver over an unmarked crease), 0.95-0.97 none.
  double RectangleWeight = 0.95;
  /// Each quad's pull toward its rectangle is weighted by (mean quad area / its area) to this
  /// power, within [1/4, 4], in [0, 2]; 0: every quad alike. The pull grows with a quad's area, so
  /// alike the averaging gave up the shapes of small quads (narrow patches, around extraordinary
  /// points) for those of large ones: at 0.75 against 0, mean corner deviation fandisk 13.91 ->
  /// 12.28 degrees, rocker-arm 8.32 -> 7.86 and 5.98 -> 5.65, armadillo 6.20 -> 5.81, eight 4.19 ->
  /// 3.91, fertility 7.80 -> 7.68 and Loop-subdivided 3 times 5.54 -> 4.98, bunny 5.62 -> 5.69;
  /// 0.5 and 1 were 2 and 1 degrees worse summed over the nine shared cases, 1.5 worse still.
  double SizeCompensation = 0.75;
  /// Sweeps of local moves for the points of folded or nearly folded quads (worst scaled
  /// Jacobian below 0.05) before the averaging, and of poor quads too (below PoorQuadJacobian)
  /// after it.
  int UntangleSweeps = 10;
  /// Corner sweeps, after the fold repair (0: none; fewer only when one moves nothing): each point
  /// steps toward the least smoothed absolute differences from 90 degrees of the corners it
  /// shapes (see above; at over-relaxation 1.8, 10, 20, 30 and 40 sweeps summed 47.17, 45.40,
  /// 44.68 and 44.26 over the nine shared cases). Of squared differences, 20 against none, before
  /// MinEdgeRatio (some of it strips, see there): mean corner deviation fandisk 9.45 -> 6.16
  /// degrees, mech-holes-shark 9.73 -> 7.38, armadillo 5.87 -> 3.72, the nine shared cases
  /// summed 59.98 -> 43.73, no more folds, no worst quad below 0.3 that was above it; not
  /// over-relaxed, 10 and 40 sweeps summed 47.75 and 44.72 against 46.09. With the averaging's
  /// floor (JacobianFloor) rather than 0.3 the worst quads of seven of the nine fell to it; run
  /// before the last untangling they summed 46.93, before the fold repair they left camelhead
  /// Loop-subdivided twice with 4 inverted quads rather than 2.
  int CornerSweeps = 20;
  /// At most this many sweeps of the joint repair of the folds the untanglings leave, and as many
  /// again of the slivers below JacobianFloor (0: none).
  /// The fandisk rotated by 10 and 70 degrees, with adaptive resolution, and mech-holes-shark with
  /// adaptive resolution kept one or two inverted quads without it, none with it; rocker-arm
  /// Loop-subdivided twice, coarse to fine (4), 9 -> 1.
  int FoldRepairSweeps = 100;
  /// At most this many sweeps, after the corner sweeps, of short moves of the free points of quads
  /// folded over a ridge (bent more than 90 degrees whichever diagonal splits them, see quadBend:
  /// the scaled Jacobian, measured against a quad's own mean normal, passes them), to the least
  /// bend beyond 90 of their quads, no quad's worst corner against the surface brought below 0.1
  /// (or below where it is, if lower) and the surface kept covered (0: none). On the nine shared
  /// cases 35 such quads -> 10 (rocker-arm-sharp 17 -> 5, across thin walls), the mean corner
  /// deviation summed 47.33 -> 47.60 degrees (an unfolded quad's corners are no longer square),
  /// the worst quads as before or better but fertility's. With no floor on the worst corners the
  /// worst quads fell to 0.02-0.05; not lowering any, 35 -> 35; held to MinEdgeRatio, 14.
  int UnfoldSweeps = 30;
  /// After the averaging, the free points of quads whose worst corner's scaled Jacobian is below
  /// this go to their deepest place (as in the untangling) when that betters their worst quad, in
  /// [0.05, 1]; short moves stay for points of folded or nearly folded quads (below 0.05).
  /// Against 0.05, 0.5 lowered the mean corner deviation on seven of the nine shared cases
  /// (fandisk 17.1 -> 15.2 degrees, mech-holes-shark 12.6 -> 11.5, rocker-arm 8.42 -> 8.31 and
  /// 6.15 -> 5.98, armadillo 6.30 -> 6.15; bunny and eight 0.04 and 0.02 higher) and left fewer
  /// quads below 0.3 on all (armadillo 85 -> 45, fandisk 447 -> 301, mech-holes-shark 152 ->
  /// 105). 0.3 and 0.4 did a little less, 1 was worse on the smooth models. Short moves for
  /// poor quads too raised the worst quads more but kept fandisk at 17.0.
  double PoorQuadJacobian = 0.5;
  /// An averaging move may not bring a quad's worst corner (scaled Jacobian against the surface)
  /// below this, unless the quad is below it already (then the move may not make it worse), in
  /// [0, 0.5]. With 0 (folds refused, nothing more) the averaging could squeeze a quad into a
  /// sliver whose points the untangling then cannot move without uncovering the surface: scaled
  /// Jacobians of 1e-12 on armadillo's finger, 0.0004 on rocker-arm-sharp, 0.0000 on fandisk.
  /// 0.02 kept every shared case's worst quad at 0.02 or better (fandisk's mean corner deviation
  /// 15.2 -> 13.9 degrees, mech-holes-shark 11.5 -> 11.0, the others within 0.05); 0.05 and 0.1
  /// left one of stage 3's folds on fandisk (neighbours could no longer make room), 0.01 and 0.03
  /// kept fandisk at 15.4 and 14.5.
  double JacobianFloor = 0.02;
  /// An averaging move or a corner step may not bring a quad's shortest side below this fraction
  /// of its longest, unless the quad is below it already (then the move may not make it worse), in
  /// [0, 1). The corner measures cannot see a quad squeezed into a strip (a thin rectangle has
  /// square corners), and without it the corner sweeps squeezed rows of quads together where that
  /// squared corners: quads thinner than 1:100, none from stage 3, fandisk 546 of 3500,
  /// mech-holes-shark 279, rocker-arm 396 and 206, armadillo 593, every shared case some (the dark
  /// bands of a picture); thinner than 1:10, fandisk 1010 (stage 3: 208), armadillo 1260. 0.1 left
  /// 0-6 below 1:100 and fandisk 354, armadillo 56 below 1:10; the mean corner deviation rose on
  /// the CAD models (fandisk 6.16 -> 8.54 degrees, mech-holes-shark 7.38 -> 9.02, rocker-arm-sharp
  /// 5.79 -> 6.02: what their strips had bought) and by 0.1 at most on the others. 0.05 left
  /// fandisk 1025 and armadillo 1150 quads below 1:10 (6.86 and 3.72 degrees), 0.2 and 0.3 held
  /// the averaging back (fandisk 14.2, 17.3), the corner sweeps alone held at 0.1 kept the
  /// averaging's strips (fandisk 75 below 1:100). The points of poor quads (below a scaled
  /// Jacobian of 0.1) and those pulled toward uncovered samples are held only to 1:1000, which no
  /// move of stage 4 passes but one opening a fold (the untangling, the fold repair and the
  /// unfolding included; before, fandisk had a quad at 1:7300, fertility Loop-subdivided three
  /// times at resolution 16 one at 1:260000). 0: only that 1:1000.
  double MinEdgeRatio = 0.1;
  /// A move may not leave a surface sample farther than this (absolute length) from the quads
  /// around the moved point, nor farther than it was if it already is; 0 lets the mesh go
  /// anywhere.
  double MaxSurfaceDistance = 0.0;
  /// Runs the loops whose iterations are independent (a sweep's blocks of one colour, fitting the
  /// rectangles, following the samples, the solves' vector steps); empty: serially. The result
  /// does not depend on it.
  ParallelExecutor Parallel;
};

struct QuadMeshSmoothingReport
{
  int Iterations = 0;    ///< sweeps done
  int RejectedMoves = 0; ///< averaging moves dropped (a fold-over, or the surface uncovered)
  int CornerSweeps = 0;  ///< corner sweeps done
  double LastMove = 0.0; ///< largest move of the last sweep
  /// The last cycle's mean move per sweep, relative to the mean edge length (0 with no sweep).
  double MeanMove = 0.0;
};

/// How a point may move.
struct PointConstraint
{
  static constexpr int Free = -1;
  static constexpr int Fixed = -2;
  /// Free, Fixed, or the index of the polyline the point must stay on.
  int Kind = Free;
};

/// Projects a point onto the surface: the closest point, and the surface's unit normal there.
/// `hint` is the point's face from its last projection (-1 at first), updated: a projection may
/// search near it only, since points move little between sweeps.
using SurfaceProjection =
  std::function<Eigen::Vector3d(const Eigen::Vector3d&, int& hint, Eigen::Vector3d&)>;

/// Smooths a quad mesh in place.
/// @param[in,out] points  the quad mesh's points
/// @param[in] quads  its quads, consistently oriented
/// @param[in] constraints  per point
/// @param[in] polylines  the curves points may slide on
/// @param[in] project  the surface projection
/// @param[in] surfaceSamples  points of the surface the quads must stay near (its vertices)
/// @param[in] options  see QuadMeshSmoothingOptions
/// @param[out] report  what was done
/// @param[in] progress  called after every sweep; returning false stops with an error
Status smoothQuadMesh(std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 4>>& quads,
  const std::vector<PointConstraint>& constraints,
  const std::vector<std::vector<Eigen::Vector3d>>& polylines,
  const SurfaceProjection& project,
  const std::vector<Eigen::Vector3d>& surfaceSamples,
  const QuadMeshSmoothingOptions& options,
  QuadMeshSmoothingReport& report,
  const ProgressCallback& progress = ProgressCallback());

} // namespace tqm

#endif
