/**
 * @class vtkBaseTriangulation
 * @brief Stage 2: the base triangulation T of a surface with features, with automatic site
 * insertion.
 *
 * T has one vertex per site and per curve-segment endpoint. It is read off the harmonic cell
 * decomposition (vtkHarmonicCellDecomposition, which this filter runs itself) as its dual: curve
 * cells are split at their endpoints (the vertex splits of section 4.2 of the paper "Template-based
 * Quadrilateral Meshing"), and every face whose corners lie in three cells, the point where the
 * three meet, becomes a triangle. Unlike the paper, T is guaranteed to be what the later stages
 * need: a closed 2-manifold (or one bounded by the mesh's boundary loops) with the surface's Euler
 * characteristic, consistently oriented with it, in which every curve segment is one edge. Where
 * the decomposition does not give that, the filter inserts sites (farthest-point insertion in the
 * offending cells) and decomposes again, until it does (AutoInsertSites) or fails with an error
 * naming the offending cells. Last, edges of T across from patch corners wider than FlipAngle,
 * next to curves or the boundary, are flipped where that clearly narrows them (the slivers along
 * straight creases); should the layout fail with the flips, T stays without them and a warning
 * says why.
 *
 * Input 0: the triangle mesh (consistently oriented), for example the output of stage 1.
 * Input 1: the features, as for vtkHarmonicCellDecomposition.
 *
 * Output 0: T as vtkPolyData: points at the base vertices; line cells for T's edges and triangles
 * for its faces (in VTK's order: all lines, then all triangles). Cell data "CurveId" (int): on an
 * edge, the feature index of the curve segment it reproduces (numbered as in stage 1's
 * FeatureNames: inserted sites do not shift it), -1 for a free edge, -2 for a boundary segment; -1
 * on triangles. "Flipped" (int): 1 on a triangle an edge flip made, 0 on other triangles and
 * on lines. Point data "FeatureIndex" (int: the site, or the first curve segment
 * ending there; -1 for inserted sites), "MeshVertexId" (vtkIdType: the surface vertex), "Inserted"
 * (int: 1 for sites the filter added). Field data "InsertedSiteCount", "Rounds" (stage-1 runs),
 * "Refinements" (1-to-4 splits of the mesh), "FlipCount" and "EulerCharacteristic"; and the report
 * of the user's own decomposition (the first round's, before any site was inserted) under
 * vtkHarmonicCellDecomposition's field-data names preceded by "Initial" ("InitialFeatureCount",
 * "InitialClosedBallProperty", "InitialTopologyProblems", ...). Timings are not part of the output
 * (the same input gives the same output): GetInitial...Seconds() report that first stage 1's.
 *
 * Output 1, the patch layout (the map from the surface onto T): the surface, refined where the
 * paths between base vertices cross its triangles, cut into one disk per triangle of T (a patch),
 * each a separate piece: a point on a patch boundary is repeated in every patch it bounds. Cell
 * data "BaseTriangle" (int: the triangle of T, the index among T's triangles) and "InputTriangle"
 * (int: the surface triangle the cell lies in). Point data "BaseCoordinates" (3 doubles:
 * barycentric coordinates in the base triangle, weights of its corners in T's order) and
 * "OriginalPointId" (vtkIdType: the point of the refined surface, whose first points are the
 * input's; equal ids are one surface point). Field data "InvertedTriangleCount" (cells with no
 * positive area in their base triangle: 0 when the map is one-to-one, which the filter checks). The
 * paths meet only at base vertices, and a curve segment's path is the curve's own.
 * @sa vtkHarmonicCellDecomposition
 */
#ifndef vtkBaseTriangulation_h
#define vtkBaseTriangulation_h

#include "TemplateQuadMeshingFiltersModule.h"
#include "vtkSurfaceFeaturesAlgorithm.h"

class TEMPLATEQUADMESHINGFILTERS_EXPORT vtkBaseTriangulation : public vtkSurfaceFeaturesAlgorithm
{
public:
  static vtkBaseTriangulation* New();
  vtkTypeMacro(vtkBaseTriangulation, vtkSurfaceFeaturesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Insert sites until T is valid; off: fail with an error naming the offending cells. Default on.
   */
  vtkSetMacro(AutoInsertSites, bool);
  vtkGetMacro(AutoInsertSites, bool);
  vtkBooleanMacro(AutoInsertSites, bool);
  ///@}

  ///@{
  /// Rounds of site insertion on one mesh before giving up (once a valid T is kept, sooner where
  /// the same cells have a problem in 8 rounds in a row). Range [1, 1000], default 40.
  vtkSetClampMacro(MaxRounds, int, 1, 1000);
  vtkGetMacro(MaxRounds, int);
  ///@}

  ///@{
  /**
   * Where site insertion gets stuck because the features are denser than the mesh, split every
   * triangle in four and start again, at most this many times. The mesh of the output's
   * "MeshVertexId" is then the refined one, whose first vertices are the input's. Range [0, 4],
   * default 2.
   */
  vtkSetClampMacro(MaxRefinements, int, 0, 4);
  vtkGetMacro(MaxRefinements, int);
  ///@}

  ///@{
  /**
   * Once T is valid, patches larger than this many times the median patch get a site and T is
   * built again (at most 6 times; should that lead nowhere the last valid T is kept), so that the
   * templates give quads of similar sizes. 0 turns it off. Range [0, 100], default 4. (Patches away
   * from curves with a corner wider than 180 degrees, whose templates would fold, get a site too.)
   */
  vtkSetClampMacro(MaxPatchAreaRatio, double, 0.0, 100.0);
  vtkGetMacro(MaxPatchAreaRatio, double);
  ///@}

  ///@{
  /**
   * Once the sites are in, a patch corner wider than this many degrees, next to a curve or the
   * boundary, is split by flipping the edge of T across from it into one from the corner, where
   * that clearly narrows it (the corners
   * the flip merges stay below 130 degrees and 30 narrower): the slivers T gets where base vertices
   * lie along one straight crease. T is then no longer quite the dual of the cells. 360 turns it
   * off. Range [90, 360], default 150.
   */
  vtkSetClampMacro(FlipAngle, double, 90.0, 360.0);
  vtkGetMacro(FlipAngle, double);
  ///@}

  ///@{
  /// Threads for the patch layout's patches: 0, the backend and threads the application chose for
  /// VTK, or, in place of its threads where that is VTK's sequential backend by default
  /// (ParaView 5.11's VTK) and VTK_SMP_BACKEND_IN_USE chose none, std::thread's on every core for
  /// these loops only; 1: serially; N: N threads (VTK 9.2 and later). The output is the same, bit
  /// for bit, for every choice. Range [0, 1024], default 0.
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /// The number of edges of T the last run flipped (see FlipAngle).
  vtkGetMacro(Flips, int);

  /// The patch layout (output port 1).
  vtkPolyData* GetPatchLayout();

  ///@{
  /// Wall-clock seconds of the last run's first stage 1 (the user's features alone): the cotangent
  /// Laplacian, its factorization, the solves.
  vtkGetMacro(InitialLaplacianSeconds, double);
  vtkGetMacro(InitialFactorizationSeconds, double);
  vtkGetMacro(InitialSolveSeconds, double);
  ///@}

  ///@{
  /// Wall-clock seconds of the last run's phases, summed over its rounds: the harmonic functions
  /// (stage 1 and its incremental updates), labelling and extracting T, choosing the sites to
  /// insert, and the patch layouts (built for every valid T, which an improvement may follow).
  vtkGetMacro(HarmonicSeconds, double);
  vtkGetMacro(TriangulationSeconds, double);
  vtkGetMacro(InsertionSeconds, double);
  vtkGetMacro(LayoutSeconds, double);
  ///@}

protected:
  vtkBaseTriangulation();
  ~vtkBaseTriangulation() override = default;

  int ExecuteStage(tqm::SurfaceMesh mesh,
    const tqm::FeatureInput& features,
    vtkPolyData* input,
    vtkPolyData* output) override;

  bool AutoInsertSites = true;
  int MaxRounds = 40;
  int MaxRefinements = 2;
  double MaxPatchAreaRatio = 4.0;
  double FlipAngle = 150.0;
  int NumberOfThreads = 0;
  int Flips = 0;
  double InitialLaplacianSeconds = 0.0;
  double InitialFactorizationSeconds = 0.0;
  double InitialSolveSeconds = 0.0;
  double HarmonicSeconds = 0.0;
  double TriangulationSeconds = 0.0;
  double InsertionSeconds = 0.0;
  double LayoutSeconds = 0.0;

private:
  vtkBaseTriangulation(const vtkBaseTriangulation&) = delete;
  void operator=(const vtkBaseTriangulation&) = delete;
};

#endif
