/**
 * @class vtkHarmonicCellDecomposition
 * @brief Stage 1: decompose a triangle surface into one cell per feature by harmonic functions.
 *
 * For n features (sites and curve segments) the filter solves n Laplace problems with cotangent
 * weights: h_i is 1 on feature i, 0 on every other feature and harmonic elsewhere. Each vertex is
 * labelled with the feature whose function is largest; the cells are the label regions (section 4.1
 * of the paper "Template-based Quadrilateral Meshing"). All problems share one Dirichlet vertex
 * set, so the reduced Laplacian is factored once (CHOLMOD) and the right-hand sides are solved in
 * blocks.
 *
 * Input 0: a surface mesh (vtkPolyData of triangles; polygons and triangle strips are split into
 * triangles first, by tqm::triangulatedSurface, and the output is those triangles; every point
 * used; manifold: every edge in one or two triangles, every point's triangles one fan, no two
 * points at one position; a polygon with no area, its corners repeated, is left out).
 * Input 1: the features as vtkPolyData: each point of a vertex cell is a site, each line or
 * polyline cell a curve. A point with a non-negative "MeshVertexId" point-data value names that
 * mesh vertex; other points are snapped to the nearest corner of the closest triangle and must lie
 * within SnapTolerance of the surface.
 * Consecutive curve points that are not adjacent are joined by the shortest edge path, closed
 * curves are cut into 3 segments, curves are cut where they cross each other or pass through a
 * site (which then goes), and boundary loops become curve segments (see tqm::buildFeatureSet).
 * Features are numbered: sites, then curve segments, then boundary segments.
 *
 * Output: the input mesh (points in input order) with
 *  - point data "FeatureLabel" (int, the cell of the vertex, 0..n-1), "HarmonicMax" (double, in [0,
 * 1]), "FeatureVertex" (int, the feature a vertex is constrained to, or -1), and, with
 *    ComputeHarmonicFields, "HarmonicFields" (n components, h_i at each vertex);
 *  - cell data "LabelCount" (int, distinct labels on the triangle's corners: 1, 2 or 3) and
 * "JunctionId" (int, the cluster of 3-label triangles the triangle belongs to, or -1);
 *  - field data "FeatureCount", "FeatureNames" (one string per feature), "FeatureNotes" (what was
 * done on the user's behalf: curves cut, boundary loops added), per cell "CellVertexCount",
 *    "CellComponentCount", "CellEulerCharacteristic", "CellIsDisk"; "JunctionCellCount" (labels per
 *    junction); "RepeatedInterfaces" (2 components: pairs of cells meeting along more than one
 * interface); "NonDiskCellCount", "NonTriangularJunctionCount", "RepeatedInterfaceCount",
 * "ClosedBallProperty" (1 when a base triangulation can be taken as the dual); "TopologyProblems"
 * (one sentence per problem). Timings are not part of the output (so that the same input gives
 * the same output); the Get...Seconds() accessors report those of the last run.
 *
 * On bad input (vertex or line cells, polygons that cannot be split, non-manifold edges, unreferenced points, invalid features) the
 * filter reports an error naming the element and produces an empty output.
 *
 * @warning Memory is O(#V * BlockSize) unless ComputeHarmonicFields is on (then O(#V * n)).
 * @sa vtkFeatureJSONReader
 */
#ifndef vtkHarmonicCellDecomposition_h
#define vtkHarmonicCellDecomposition_h

#include "TemplateQuadMeshingFiltersModule.h"
#include "vtkSurfaceFeaturesAlgorithm.h"

class TEMPLATEQUADMESHINGFILTERS_EXPORT vtkHarmonicCellDecomposition
  : public vtkSurfaceFeaturesAlgorithm
{
public:
  static vtkHarmonicCellDecomposition* New();
  vtkTypeMacro(vtkHarmonicCellDecomposition, vtkSurfaceFeaturesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Also output every harmonic function as the n-component point array "HarmonicFields", for visual
   * debugging. Default off.
   */
  vtkSetMacro(ComputeHarmonicFields, bool);
  vtkGetMacro(ComputeHarmonicFields, bool);
  vtkBooleanMacro(ComputeHarmonicFields, bool);
  ///@}

  ///@{
  /**
   * Number of right-hand sides solved together, using #V * BlockSize doubles; 0 chooses for the
   * factorization: 4 for the simplicial one (meshes below 50K vertices), 16 for the supernodal
   * one, the fastest measured. Range [0, 1024], default 0.
   */
  vtkSetClampMacro(BlockSize, int, 0, 1024);
  vtkGetMacro(BlockSize, int);
  ///@}

  ///@{
  /// Seconds spent by the last run in the Laplacian, the factorization (with its analysis) and the
  /// solves.
  vtkGetMacro(LaplacianSeconds, double);
  vtkGetMacro(FactorizationSeconds, double);
  vtkGetMacro(SolveSeconds, double);
  ///@}

protected:
  vtkHarmonicCellDecomposition() = default;
  ~vtkHarmonicCellDecomposition() override = default;

  int ExecuteStage(tqm::SurfaceMesh mesh,
    const tqm::FeatureInput& features,
    vtkPolyData* input,
    vtkPolyData* output) override;

  bool ComputeHarmonicFields = false;
  int BlockSize = 0;
  double LaplacianSeconds = 0.0;
  double FactorizationSeconds = 0.0;
  double SolveSeconds = 0.0;

private:
  vtkHarmonicCellDecomposition(const vtkHarmonicCellDecomposition&) = delete;
  void operator=(const vtkHarmonicCellDecomposition&) = delete;
};

#endif
