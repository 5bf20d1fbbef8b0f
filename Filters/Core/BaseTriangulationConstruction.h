// BaseTriangulationConstruction: stage 2's combinatorial part, with the topological guarantee the
// paper lacks.
//
// Runs stage 1 (HarmonicCellDecomposition), splits curve cells at their endpoints
// (BaseVertexLabeling), reads off T (BaseTriangulation) and checks it. Where T is not valid, it
// inserts sites, all problems of a round at once, one site per problem of the cells themselves (a
// cell that is not a disk, two cells meeting twice, a junction that is not a disk or cannot be
// split); the problems of T's edges and fans follow from those and are used only when nothing else
// is wrong. The site is the free vertex farthest along edges from every feature (farthest-point
// insertion) inside the junction, or else inside the cells, concerned. Then stage 1 runs again (one
// factorization per round), until T is valid or MaxRounds is reached (the last valid T, if any,
// stands; once there is one, also when the same cells, named by their base vertices' mesh
// vertices, have a problem in 8 rounds in a row: sites there do not help). Where insertion gets
// stuck (no free vertex left in a junction: the features are denser than the mesh), the mesh is
// split 1-to-4 (LinearSubdivision) and everything starts again, at most MaxRefinements times. With
// AutoInsertSites off it fails at once, naming the problems. Once T is valid, the surface is cut
// into its patches and mapped onto it (PatchLayout); a patch whose map squeezes more than 15 % of
// its area more than 10 times (stage 3's points, spread evenly over the base triangle, would miss
// it: a protrusion) gets a site too, and the rounds go on. Last, edges of T across from patch
// corners wider than FlipAngle, next to curves or the boundary, are flipped where that clearly
// narrows them (WideCornerFlips), and the layout is built again; should that fail, T and the
// layout stay as they were and FlipFailure says why.
#ifndef tqm_BaseTriangulationConstruction_h
#define tqm_BaseTriangulationConstruction_h

#include "BaseTriangulation.h"
#include "DecompositionTopology.h"
#include "HarmonicCellDecomposition.h"
#include "PatchLayout.h"

namespace tqm
{

struct BaseTriangulationOptions
{
  HarmonicCellDecompositionOptions Harmonic;
  /// Insert sites until T is valid. Default: true.
  bool AutoInsertSites = true;
  /// Rounds of insertion before giving up on a mesh. Default: 40.
  int MaxRounds = 40;
  /// When insertion gets stuck (the features are too dense for the mesh), split every triangle in
  /// four and start again, at most this many times. Default: 2.
  int MaxRefinements = 2;
  /// Once T is valid, patches larger than this many times the median patch get a site (and T is
  /// built again), so that quads are of similar sizes. 0: off. Default: 4. (Patches away from
  /// curves with a corner wider than 180 degrees, whose templates would fold, always get one.)
  double MaxPatchAreaRatio = 4.0;
  /// Patch corners wider than this many degrees, next to curves or the boundary, are split by
  /// flipping the edge of T across from them where that clearly narrows them (WideCornerFlips:
  /// slivers along straight creases); 360: never. Default: 150.
  double FlipAngle = 150.0;
  /// Runs the patch layouts' independent maps; empty: serially. The result does not depend on it.
  ParallelExecutor Parallel;
};

/// Stage 1 of the first round, on the input mesh with the user's features only: what a report of
/// the user's decomposition needs (the topology follows from the labels), without running stage 1
/// again.
struct FirstDecomposition
{
  FeatureSet Features;
  std::vector<int> Label;
  DecompositionTopology Topology;   ///< of Label, on the input mesh (the result's may be refined)
  std::vector<int> DegenerateFaces; ///< left out of the Laplacian (zero area)
  double LaplacianSeconds = 0.0, FactorSeconds = 0.0, SolveSeconds = 0.0;
};

struct BaseTriangulationResult
{
  /// The surface T was read from: the input, or its linear subdivision (Refinements times), whose
  /// first vertices are the input's. Every vertex id in the result refers to it.
  SurfaceMesh Mesh;
  int Refinements = 0;
  FeatureSet Features; ///< the features of the last round (inserted sites included)
  HarmonicCellDecompositionResult Harmonic; ///< stage 1 of the last round
  BaseVertexLabeling Labeling;
  BaseTriangulation Triangulation;
  PatchLayout Layout;             ///< the map from Mesh onto T (buildPatchLayout), once T is valid
  std::vector<int> InsertedSites; ///< mesh vertices of the sites added, in order
  int Rounds = 0;                 ///< stage-1 runs, over all refinements
  std::vector<BaseTriangulationProblem> Problems; ///< of the last round (empty on success)
  /// Why flipping T's edges (FlipAngle) failed, T and the layout staying without flips; empty
  /// when it did not.
  std::string FlipFailure;
  FirstDecomposition First;
  /// Wall-clock seconds, over all rounds: features and stage 1; vertex splits, T and its checks;
  /// choosing sites; the patch layout.
  double HarmonicSeconds = 0.0, TriangulationSeconds = 0.0, InsertionSeconds = 0.0,
         LayoutSeconds = 0.0;
};

/// Builds a valid base triangulation, inserting sites where needed.
/// @param[in] mesh  the surface
/// @param[in] input  the user's features
/// @param[in] options  see BaseTriangulationOptions
/// @param[out] result  T and everything it was read from
/// @param[in] progress  called after every round; may be empty
Status constructBaseTriangulation(SurfaceMesh mesh,
  const FeatureInput& input,
  const BaseTriangulationOptions& options,
  BaseTriangulationResult& result,
  const ProgressCallback& progress = ProgressCallback());

} // namespace tqm

#endif
