/**
 * @class vtkQuadMeshSmoothing
 * @brief Stage 4: smooths the template quad mesh on the input surface without folding it, keeping
 * feature points on their curves.
 *
 * Input 0: the quad mesh (vtkQuadTemplateArrangement's output, with point data "FeatureCurve" and
 * "BaseVertex"). Input 1: the input surface (polygons and strips split into triangles). Input 2:
 * the features (as for vtkHarmonicCellDecomposition).
 *
 * Every iteration moves each point RelaxationFactor of the way to its target and back onto the
 * surface (the closest point). A free point's target lies between the average of its neighbours
 * (even edges) and its places in its quads' nearest rectangles (square corners), RectangleWeight
 * of the way; points inside a feature curve or a boundary segment average their neighbours along
 * it (and, where their quads are well shaped, head for their rectangles' places too) and are
 * projected onto its path; the user's sites and curve
 * ends stay (sites stage 2 inserted move freely). A move that would create a fold-over (a quad
 * turning against the surface, or a corner with non-positive scaled Jacobian) is shortened or
 * dropped, and so is one that would leave a vertex of the surface farther than MaxSurfaceDistance
 * from the quads (the averaging would pull the mesh off tips); the points of quads that far from a
 * surface vertex are pulled towards it. Every SolveInterval-th sweep heads for the averaging's
 * fixed point, solved at once; before and after the sweeps the points of folded quads are
 * untangled, and a fold still left is repaired jointly by the free points around it, and then a
 * quad still below the Jacobian floor (FoldRepairSweeps). Iterations stop early once the points'
 * mean move per sweep over a cycle of SolveInterval sweeps falls below ConvergenceTolerance times
 * the mean edge length. Then CornerSweeps corner sweeps move the points of valid quads toward
 * square corners directly, and last the points of quads folded over a ridge (bent more than 90
 * degrees, which the scaled Jacobian need not see) make short moves to unfold them
 * (UnfoldSweeps). See tqm::smoothQuadMesh. A fold that no move opens (a dart of points pinned by
 * their neighbours) is collapsed along a diagonal, its ends merged, and the mesh smoothed again
 * without averaging sweeps (CollapseFolds; see tqm::collapseFoldsAndSmooth).
 *
 * Output: the quad mesh with its points moved, every array kept (or, with CoarseToFineSplit, the
 * split mesh with the arrays carried over). Field data "SmoothingIterations" (the sweeps done:
 * NumberOfIterations, or fewer when converged; after the split, SplitIterations or fewer, and the
 * sweeps before it in "CoarseSmoothingIterations"), "SmoothingMeanMove" (the last cycle's mean
 * move per sweep, relative to the mean edge), "CornerSweeps" (the corner sweeps done; after the
 * split, on the split mesh, and those before it in "CoarseCornerSweeps"), "RejectedMoves" and
 * "CollapsedFolds" (the quads collapsed; their points and quads dropped, the others keep their
 * arrays, and "ExtraordinaryVertexCount" is counted again), "TurnedEdges" (edges turned where a
 * collapse beside a curve left a quad straight at a curve point), "CoarseToFineSplit",
 * "InvertedQuads" (inverted or flat: a worst corner of 1e-6 or less) and, after a split,
 * "UncoveredSamples" (see SplitFellShort).
 * @sa vtkQuadTemplateArrangement
 */
#ifndef vtkQuadMeshSmoothing_h
#define vtkQuadMeshSmoothing_h

#include "TemplateQuadMeshingFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class TEMPLATEQUADMESHINGFILTERS_EXPORT vtkQuadMeshSmoothing : public vtkPolyDataAlgorithm
{
public:
  static vtkQuadMeshSmoothing* New();
  vtkTypeMacro(vtkQuadMeshSmoothing, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Most sweeps over the points. Range [0, 1000], default 60.
  vtkSetClampMacro(NumberOfIterations, int, 0, 1000);
  vtkGetMacro(NumberOfIterations, int);
  ///@}

  ///@{
  /// Fraction of the way to the target per sweep. Range [0.01, 1], default 1: the
  /// whole way converges twice as fast as half, and the fold checks shorten any move that needs it.
  vtkSetClampMacro(RelaxationFactor, double, 0.01, 1.0);
  vtkGetMacro(RelaxationFactor, double);
  ///@}

  ///@{
  /// Stop when the points' mean move per sweep over a cycle of SolveInterval sweeps falls below
  /// this fraction of the mean edge length. Range [0, 1], default 0.0075 (see
  /// tqm::QuadMeshSmoothingOptions::Tolerance).
  vtkSetClampMacro(ConvergenceTolerance, double, 0.0, 1.0);
  vtkGetMacro(ConvergenceTolerance, double);
  ///@}

  ///@{
  /// No move may leave a vertex of the input surface farther from the quads than this fraction of
  /// the bounding-box diagonal (or than it was before smoothing, if farther), so the mesh keeps
  /// covering tips and ridges; 0 turns the limit off. Range [0, 1], default 0.01.
  vtkSetClampMacro(MaxSurfaceDistance, double, 0.0, 1.0);
  vtkGetMacro(MaxSurfaceDistance, double);
  ///@}

  ///@{
  /// How much each point heads for its places in its quads' nearest rectangles (square
  /// corners, any side ratio) rather than for its neighbours' average (even edges). Range [0, 1],
  /// default 0.95: on the shared meshes the mean corner deviation is 3.1-7.1 degrees lower than
  /// with 0 (the plain averaging), and 0.5-1.5 lower than with 0.85 but on fandisk (0.3 higher)
  /// and mech-holes-shark (equal; see tqm::QuadMeshSmoothingOptions::RectangleWeight); 1 leaves
  /// the edges uneven.
  vtkSetClampMacro(RectangleWeight, double, 0.0, 1.0);
  vtkGetMacro(RectangleWeight, double);
  ///@}

  ///@{
  /// Every this many sweeps (from the first), one sweep heads for the averaging's fixed point,
  /// solved at once in the free points' tangent planes; 0 never. Range [0, 1000], default 2.
  vtkSetClampMacro(SolveInterval, int, 0, 1000);
  vtkGetMacro(SolveInterval, int);
  ///@}

  ///@{
  /// Sweeps of untangling for the points of folded or nearly folded quads before the averaging,
  /// and of poor quads (see PoorQuadJacobian) after it. Range [0, 100], default 10.
  vtkSetClampMacro(UntangleSweeps, int, 0, 100);
  vtkGetMacro(UntangleSweeps, int);
  ///@}

  ///@{
  /// Corner sweeps, after the fold repair (and before the unfolding): every point of valid quads
  /// steps toward the least sum, over the corners it shapes, of their differences from 90 degrees
  /// smoothed near zero (sqrt(r^2 + 0.1^2), r in radians: about |r|; see tqm::smoothQuadMesh; the
  /// averaging squares quads through fitted rectangles, which quads between uneven neighbours
  /// cannot reach); a step is kept where it lowers that sum, folds nothing, keeps the surface
  /// covered and brings no quad below a worst scaled Jacobian of 0.3 (or lower, where it is below
  /// already). All of them run unless one moves nothing. With CoarseToFineSplit, on the coarse
  /// mesh (SplitCornerSweeps on the split one). 0: none. Range [0, 1000], default 20.
  vtkSetClampMacro(CornerSweeps, int, 0, 1000);
  vtkGetMacro(CornerSweeps, int);
  ///@}

  ///@{
  /// At most this many sweeps of the joint repair of folds the untangling leaves: the free points
  /// within three rings of a fold climb together the sum of their quads' worst corners; then as
  /// many of the same around the quads still below JacobianFloor. 0: none.
  /// Range [0, 1000], default 100.
  vtkSetClampMacro(FoldRepairSweeps, int, 0, 1000);
  vtkGetMacro(FoldRepairSweeps, int);
  ///@}

  ///@{
  /// At most this many sweeps, after the corner sweeps, of short moves of the free points of quads
  /// folded over a ridge (bent more than 90 degrees whichever diagonal splits them, tqm::quadBend),
  /// each to the least bend beyond 90 of its quads, none brought below a worst scaled Jacobian of
  /// 0.1 (or below where it is, if lower) and the surface kept covered. With CoarseToFineSplit, on
  /// the split mesh only. 0: none. Range [0, 1000], default 30.
  vtkSetClampMacro(UnfoldSweeps, int, 0, 1000);
  vtkGetMacro(UnfoldSweeps, int);
  ///@}

  ///@{
  /// After the averaging, the free points of quads whose worst corner's scaled Jacobian is below
  /// this go to the Chebyshev centre of their quads' corners where that betters their worst quad
  /// (before it, only points of folded or nearly folded quads, below 0.05, are moved). Range
  /// [0.05, 1], default 0.5.
  vtkSetClampMacro(PoorQuadJacobian, double, 0.05, 1.0);
  vtkGetMacro(PoorQuadJacobian, double);
  ///@}

  ///@{
  /// An averaging move may not bring a quad's worst corner's scaled Jacobian below this, unless
  /// the quad is below it already (then the move may not make it worse): no quad is squeezed into
  /// a sliver. Range [0, 0.5], default 0.02 (0 refuses folds only).
  vtkSetClampMacro(JacobianFloor, double, 0.0, 0.5);
  vtkGetMacro(JacobianFloor, double);
  ///@}

  ///@{
  /// No averaging move or corner step may bring a quad's shortest side below this fraction of its
  /// longest, unless the quad is below it already (then the move may not make it thinner): the
  /// corner measures cannot see a quad squeezed into a strip, which has square corners, and
  /// without it the corner sweeps squeezed rows of quads together (fandisk: 546 of 3500 quads
  /// thinner than 1:100, 1010 than 1:10; with it 6 and 354, 6.16 -> 8.54 degrees from square on
  /// average). See tqm::QuadMeshSmoothingOptions::MinEdgeRatio. Range [0, 0.99], default 0.1 (0:
  /// only the 1:1000 that no move passes but one opening a fold).
  vtkSetClampMacro(MinEdgeRatio, double, 0.0, 0.99);
  vtkGetMacro(MinEdgeRatio, double);
  ///@}

  ///@{
  /// Threads for the sweeps (blocks of points sharing no quad move at once) and the solves: 0,
  /// the backend and threads the application chose for VTK, or, in place of its threads where that
  /// is VTK's sequential backend by default (ParaView 5.11's VTK) and VTK_SMP_BACKEND_IN_USE chose
  /// none, std::thread's on every core for these loops only; 1: serially; N: N threads (VTK 9.2 and
  /// later). The output is the same, bit for bit, for every choice. Range [0, 1024], default 0.
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// Each quad's pull toward its rectangle is weighted by (mean quad area / its area) to this
  /// power, within [1/4, 4]: the pull grows with a quad's area, and without the weight the
  /// smoothing gives up small quads' shapes (narrow patches, around extraordinary points) for
  /// large ones'. Range [0, 2], default 0.75 (0: every quad alike).
  vtkSetClampMacro(SizeCompensation, double, 0.0, 2.0);
  vtkGetMacro(SizeCompensation, double);
  ///@}

  ///@{
  /// Coarse to fine: with CoarseToFineSplit k > 1, the input is smoothed (NumberOfIterations
  /// sweeps at most), every quad is split into k x k (new points placed bilinearly in their quad,
  /// then onto the surface or onto their curve) and the split mesh is smoothed again
  /// (SplitIterations sweeps at most), so the output has k^2 times the input's quads. Templates
  /// nest: stage 3's mesh at a k times coarser resolution, split, has the quads of its mesh at the
  /// finer one (but where a doublet was fixed). The smoothing's rectangle fits settle slowly on
  /// large meshes, sweeps on the coarse mesh cost k^2 times less, and the split mesh starts near
  /// its rest: fertility Loop-subdivided 3 times (140K quads), k = 4 and 10 sweeps after the
  /// split: stage 4 19.0 -> 6.1 s and mean corner deviation 4.98 -> 3.94 degrees. But a coarse
  /// mesh cannot hold thin parts of the surface, which the split mesh then misses too (armadillo
  /// and camelhead, k = 2 from resolution 6 and 8: Hausdorff distance 1.09 and 1.74 % of the
  /// diagonal), and the split of a nearly degenerate quad, or of one spanning a sharp ridge, can
  /// fold where the untangling cannot open it (that 140K-quad case: 3 inverted quads at k = 4;
  /// rocker-arm Loop-subdivided twice: 9), as darts that CollapseFolds then removes, leaving
  /// slivers (worst scaled Jacobian down to 4e-5): for large meshes finely sampled, where
  /// vtkTemplateQuadRemesher and tqmesh choose it by default (see tqm::coarseToFineSplit). The
  /// coarse mesh of a dense input (more than 8 vertices a coarse quad) is held near the surface's
  /// vertices one per cell half its mean edge wide (tqm::onePerCell), the split mesh near every
  /// vertex: the 288K-vertex case's coarse quads had some 30 vertices each to check after every
  /// move. The split mesh gets SplitIterations averaging sweeps at most and SplitCornerSweeps
  /// corner sweeps (as do the collapse passes after it, see CollapseFolds): the coarse sweeps have
  /// done the far moves, and each sweep there costs k^2
  /// times a coarse one (that case, 5 and 10 rather than 10 and 20: stage 4 11.7 -> 7.9 s, 1.85
  /// -> 2.03 degrees; with 24 sites, 22.6 -> 13.0 s, 2.14 -> 2.27 degrees; 5 averaging sweeps
  /// squared corners better than 10, whose pull toward even edges the corner sweeps undo).
  /// Ranges [1, 8], [0, 1000] and [0, 1000], defaults 1 (the input's quads, smoothed), 5 and 10.
  vtkSetClampMacro(CoarseToFineSplit, int, 1, 8);
  vtkGetMacro(CoarseToFineSplit, int);
  vtkSetClampMacro(SplitIterations, int, 0, 1000);
  vtkGetMacro(SplitIterations, int);
  vtkSetClampMacro(SplitCornerSweeps, int, 0, 1000);
  vtkGetMacro(SplitCornerSweeps, int);
  ///@}

  ///@{
  /// Collapse the folds the smoothing leaves where a diagonal allows it (at most one end held: a
  /// free interior end merges into a site, curve or boundary point, which stays; the mesh staying
  /// manifold and its other two corners keeping three edges or more inside, two on the boundary),
  /// then smooth again without
  /// averaging sweeps, three times at most, each pass kept only if it leaves fewer folds: an
  /// all-quad mesh of the same Euler characteristic, one point and one quad fewer per collapse,
  /// and three extraordinary points more. Fandisk turned by 25 degrees kept one inverted quad
  /// without it, camelhead Loop-subdivided twice with 80 sites two, rocker-arm-sharp40 at
  /// resolution 24 one (beside a crease); none with it. Default on.
  vtkSetMacro(CollapseFolds, bool);
  vtkGetMacro(CollapseFolds, bool);
  vtkBooleanMacro(CollapseFolds, bool);
  ///@}

  ///@{
  /// As vtkHarmonicCellDecomposition's: how far feature points given by coordinates may lie from
  /// the surface, relative to its bounding-box diagonal. Range [0, 1], default 0.01.
  vtkSetClampMacro(SnapTolerance, double, 0.0, 1.0);
  vtkGetMacro(SnapTolerance, double);
  ///@}

  /// Whether an output of this filter split coarse to fine and left an inverted quad or a surface
  /// vertex farther than MaxSurfaceDistance from the quads ("InvertedQuads", "UncoveredSamples"):
  /// a coarse mesh can miss thin or crumpled parts of the surface that the split one cannot reach
  /// (camelhead Loop-subdivided twice with 12 sites, split by 4: 1.27 % of the diagonal), where the
  /// templates laid at the full resolution do not. vtkTemplateQuadRemesher and tqmesh then lay and
  /// smooth them so, when they chose the split.
  static bool SplitFellShort(vtkPolyData* output);

  /// Whether `whole`, the templates laid at the full resolution, is better than `split`, a split
  /// that fell short: fewer inverted quads, or as many and `split` uncovered the surface.
  static bool WholeIsBetter(vtkPolyData* split, vtkPolyData* whole);

  /// The input surface (port 1) and the features (port 2).
  void SetSurfaceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSurfaceData(vtkDataObject* surface) { this->SetInputData(1, surface); }
  void SetFeaturesConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }
  void SetFeaturesData(vtkDataObject* features) { this->SetInputData(2, features); }

protected:
  vtkQuadMeshSmoothing();
  ~vtkQuadMeshSmoothing() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfIterations = 60;
  double RelaxationFactor = 1.0;
  double ConvergenceTolerance = 0.0075;
  double MaxSurfaceDistance = 0.01;
  double RectangleWeight = 0.95;
  double SizeCompensation = 0.75;
  int SolveInterval = 2;
  int UntangleSweeps = 10;
  int CornerSweeps = 20;
  int FoldRepairSweeps = 100;
  int UnfoldSweeps = 30;
  double PoorQuadJacobian = 0.5;
  double JacobianFloor = 0.02;
  double MinEdgeRatio = 0.1;
  int NumberOfThreads = 0;
  int CoarseToFineSplit = 1;
  int SplitIterations = 5;
  int SplitCornerSweeps = 10;
  bool CollapseFolds = true;
  double SnapTolerance = 0.01;

private:
  vtkQuadMeshSmoothing(const vtkQuadMeshSmoothing&) = delete;
  void operator=(const vtkQuadMeshSmoothing&) = delete;
};

#endif
