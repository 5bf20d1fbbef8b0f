/**
 * @class vtkQuadTemplateArrangement
 * @brief Stage 3: pairs the triangles of the base triangulation by graph matching and lays quad
 * templates on them, giving an all-quad mesh on the surface.
 *
 * Input 0: the base triangulation T (vtkBaseTriangulation's output 0: points, edges as lines with
 * cell data "CurveId", triangles). Input 1: its patch layout (vtkBaseTriangulation's output 1, with
 * "BaseTriangle" and "BaseCoordinates").
 *
 * The restricted dual graph of T (its triangles, joined across every edge that is neither a feature
 * curve nor a boundary segment) is matched; a matched pair gets the regular template, a quad grid
 * of Resolution x Resolution whose diagonal is their shared edge, an unmatched triangle the
 * singular one, three Resolution/2 x Resolution/2 grids meeting at its centre (with
 * AdaptiveResolution, counts by the edges' lengths instead). Points on T's
 * vertices and edges are shared by the templates on both sides, and placed on the surface through
 * the patches (on an edge: along its path by arc length, so points of a curve edge lie on the
 * curve).
 *
 * Output: the quads. Cell data "BaseTriangle" (the triangle of T holding the quad's centre),
 * "TemplateType" (0 regular, 1 singular), "TemplatePatch" (the template: matched pairs first, then
 * unmatched triangles). Point data "FeatureCurve" (the curve segment a point lies inside, as T's
 * "CurveId": -2 on a boundary segment, -1 elsewhere) and
 * "BaseVertex" (the base vertex it is, or -1). Field data "PairCount", "SingularCount",
 * "MergedDoubletCount" and "RotatedDoubletCount" (see RemoveDoublets) and
 * "ExtraordinaryVertexCount" (points of valence other than 4, the boundary excepted).
 *
 * With an odd Resolution and an unmatched triangle the filter fails naming the triangle (the
 * singular template needs an even Resolution). Edges of T much shorter than the others get fewer
 * (ShortEdgeRatio). With AdaptiveResolution every edge of T gets its own count instead (by its
 * length; the grids become rectangular and the singular template's side points move off the
 * midpoints), and any Resolution works.
 * @sa vtkBaseTriangulation
 */
#ifndef vtkQuadTemplateArrangement_h
#define vtkQuadTemplateArrangement_h

#include "TemplateQuadMeshingFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class TEMPLATEQUADMESHINGFILTERS_EXPORT vtkQuadTemplateArrangement : public vtkPolyDataAlgorithm
{
public:
  static vtkQuadTemplateArrangement* New();
  vtkTypeMacro(vtkQuadTemplateArrangement, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MatchingModes
  {
    MAXIMUM_CARDINALITY = 0, ///< fewest singular templates, weights ignored
    MAXIMUM_WEIGHT = 1,      ///< the paper's: the heaviest matching of any size
    /// the heaviest among the matchings with fewest singular templates
    MAXIMUM_WEIGHT_OF_MAXIMUM_CARDINALITY = 2,
  };

  ///@{
  /// How triangles are paired. Default MAXIMUM_WEIGHT_OF_MAXIMUM_CARDINALITY.
  vtkSetClampMacro(MatchingMode, int, MAXIMUM_CARDINALITY, MAXIMUM_WEIGHT_OF_MAXIMUM_CARDINALITY);
  vtkGetMacro(MatchingMode, int);
  ///@}

  ///@{
  /// Quad edges per edge of T (with AdaptiveResolution: on an edge of T's mean length). Range
  /// [1, 64], default 4.
  vtkSetClampMacro(Resolution, int, 1, 64);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /// Give every edge of T quad edges by its length (Resolution times the square root of its
  /// length over the mean; equal on the opposite sides of every paired quad, even around unpaired
  /// triangles; see tqm::adaptiveResolution) instead of Resolution on every edge (the paper's).
  /// Squarer quads where T's triangles are uneven (mech-holes-shark after smoothing: mean corner
  /// deviation 14.3 -> 11.2 degrees), but on fandisk some quads the smoothing cannot untangle, on
  /// the hex nut less square ones (6.1 -> 7.2), and on smooth models no gain. Default off.
  vtkSetMacro(AdaptiveResolution, bool);
  vtkGetMacro(AdaptiveResolution, bool);
  vtkBooleanMacro(AdaptiveResolution, bool);
  ///@}

  ///@{
  /// Without AdaptiveResolution: the edges of T shorter than this fraction of T's mean edge length
  /// (on average over the edges a chain of paired quads ties together) get fewer quad edges than
  /// Resolution, Resolution times the square root of their length over that fraction (at least 1,
  /// or 2 around an unpaired triangle; tqm::shortEdgeResolution); the others get Resolution. A
  /// sliver of T between base vertices close together otherwise gets as many quads as a large
  /// triangle, all of them degenerate (mech-holes-shark after smoothing: mean corner deviation
  /// 10.5 -> 9.7 degrees, rocker-arm-sharp 7.86 -> 7.75; the other shared cases have no edge that
  /// short and stay as they were). 0: Resolution on every edge (the paper's). Range [0, 1],
  /// default 0.15.
  vtkSetClampMacro(ShortEdgeRatio, double, 0.0, 1.0);
  vtkGetMacro(ShortEdgeRatio, double);
  ///@}

  ///@{
  /// Weight of orthogonality against planarity in the pairing weight (paper Eq. 3). Range [0, 1],
  /// default 0.8 (the paper's 0.5 gave less square corners on the shared meshes).
  vtkSetClampMacro(Mu, double, 0.0, 1.0);
  vtkGetMacro(Mu, double);
  ///@}

  ///@{
  /// Sharpness of the pairing weight (paper Eq. 3). Range [0.001, 1000], default 10.
  vtkSetClampMacro(Lambda, double, 0.001, 1000.0);
  vtkGetMacro(Lambda, double);
  ///@}

  ///@{
  /// Never pair two triangles of T whose quad would have a corner wider than about 172 degrees
  /// (the regular template folds there; they get singular templates instead), measured on the
  /// surface where curves or the boundary fix both of the quad's sides at the corner (a concave
  /// corner between two curves), on T's straight triangles elsewhere. Default on; off is the
  /// paper's pairing.
  vtkSetMacro(ConvexPairsOnly, bool);
  vtkGetMacro(ConvexPairsOnly, bool);
  vtkBooleanMacro(ConvexPairsOnly, bool);
  ///@}

  ///@{
  /// Remove the doublets (interior points with two quads, which share both of their edges: each
  /// has a corner of about 180 degrees there; the templates make one at an inner base vertex of
  /// four triangles of T whose two pairs' diagonals both end there, tqm::removeDoublets): merge
  /// the two quads into one and drop the point, or, where the point is a user's feature (a base
  /// vertex not marked in T's "Inserted" point data) or lies on a curve, rotate an edge of the
  /// two quads so that it gets a third one. Default on; off leaves the templates as they are.
  vtkSetMacro(RemoveDoublets, bool);
  vtkGetMacro(RemoveDoublets, bool);
  vtkBooleanMacro(RemoveDoublets, bool);
  ///@}

  /// The patch layout (input 1).
  void SetPatchLayoutConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetPatchLayoutData(vtkDataObject* patches) { this->SetInputData(1, patches); }

protected:
  vtkQuadTemplateArrangement();
  ~vtkQuadTemplateArrangement() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int MatchingMode = MAXIMUM_WEIGHT_OF_MAXIMUM_CARDINALITY;
  int Resolution = 4;
  bool AdaptiveResolution = false;
  double ShortEdgeRatio = 0.15;
  double Mu = 0.8;
  double Lambda = 10.0;
  bool ConvexPairsOnly = true;
  bool RemoveDoublets = true;

private:
  vtkQuadTemplateArrangement(const vtkQuadTemplateArrangement&) = delete;
  void operator=(const vtkQuadTemplateArrangement&) = delete;
};

#endif
