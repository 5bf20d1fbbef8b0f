/**
 * @class vtkTemplateQuadRemesher
 * @brief The whole method in one filter: a triangle surface and its features in, an all-quad mesh
 * along the features out.
 *
 * Runs vtkBaseTriangulation (which runs vtkHarmonicCellDecomposition), vtkQuadTemplateArrangement
 * and vtkQuadMeshSmoothing with the parameters below, for users who want the result rather than the
 * pipeline (use the stage filters to inspect intermediate results). Errors of any stage are
 * reported as this filter's, with an empty output.
 *
 * Input 0: the triangle mesh (consistently oriented). Input 1: the features (vertex cells: sites;
 * polylines: curves), as for vtkHarmonicCellDecomposition.
 *
 * Output: the smoothed quad mesh, with the arrays of vtkQuadTemplateArrangement and the field data
 * of vtkQuadMeshSmoothing, plus "Resolution" (the one used).
 */
#ifndef vtkTemplateQuadRemesher_h
#define vtkTemplateQuadRemesher_h

#include "TemplateQuadMeshingFiltersModule.h"
#include "vtkSurfaceFeaturesAlgorithm.h"

class TEMPLATEQUADMESHINGFILTERS_EXPORT vtkTemplateQuadRemesher : public vtkSurfaceFeaturesAlgorithm
{
public:
  static vtkTemplateQuadRemesher* New();
  vtkTypeMacro(vtkTemplateQuadRemesher, vtkSurfaceFeaturesAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Stage 2 (see vtkBaseTriangulation). Defaults: AutoInsertSites on, MaxRounds 40,
  /// MaxRefinements 2, MaxPatchAreaRatio 4, FlipAngle 150.
  vtkSetMacro(AutoInsertSites, bool);
  vtkGetMacro(AutoInsertSites, bool);
  vtkBooleanMacro(AutoInsertSites, bool);
  vtkSetClampMacro(MaxRounds, int, 1, 1000);
  vtkGetMacro(MaxRounds, int);
  vtkSetClampMacro(MaxRefinements, int, 0, 4);
  vtkGetMacro(MaxRefinements, int);
  vtkSetClampMacro(MaxPatchAreaRatio, double, 0.0, 100.0);
  vtkGetMacro(MaxPatchAreaRatio, double);
  vtkSetClampMacro(FlipAngle, double, 90.0, 360.0);
  vtkGetMacro(FlipAngle, double);
  ///@}

  ///@{
  /**
   * Stage 3 (see vtkQuadTemplateArrangement). Resolution 0 (the default) chooses it so that the
   * output has about half the input's vertices; MatchingMode default
   * MAXIMUM_WEIGHT_OF_MAXIMUM_CARDINALITY; Mu 0.8; Lambda 10; ConvexPairsOnly on;
   * AdaptiveResolution off; ShortEdgeRatio 0.15; RemoveDoublets on.
   */
  vtkSetClampMacro(Resolution, int, 0, 64);
  vtkGetMacro(Resolution, int);
  vtkSetClampMacro(MatchingMode, int, 0, 2);
  vtkGetMacro(MatchingMode, int);
  vtkSetClampMacro(Mu, double, 0.0, 1.0);
  vtkGetMacro(Mu, double);
  vtkSetClampMacro(Lambda, double, 0.001, 1000.0);
  vtkGetMacro(Lambda, double);
  vtkSetMacro(ConvexPairsOnly, bool);
  vtkGetMacro(ConvexPairsOnly, bool);
  vtkBooleanMacro(ConvexPairsOnly, bool);
  vtkSetMacro(AdaptiveResolution, bool);
  vtkGetMacro(AdaptiveResolution, bool);
  vtkBooleanMacro(AdaptiveResolution, bool);
  vtkSetClampMacro(ShortEdgeRatio, double, 0.0, 1.0);
  vtkGetMacro(ShortEdgeRatio, double);
  vtkSetMacro(RemoveDoublets, bool);
  vtkGetMacro(RemoveDoublets, bool);
  vtkBooleanMacro(RemoveDoublets, bool);
  ///@}

  ///@{
  /// Stage 4 (see vtkQuadMeshSmoothing, which gives the ranges). Defaults: NumberOfIterations 60,
  /// ConvergenceTolerance 0.0075, RelaxationFactor 1, RectangleWeight 0.95, MaxSurfaceDistance
  /// 0.01, and as said below.
  vtkSetClampMacro(NumberOfIterations, int, 0, 1000);
  vtkGetMacro(NumberOfIterations, int);
  /// Coarse to fine (see vtkQuadMeshSmoothing): stage 3 at Resolution / CoarseToFineSplit (which
  /// must divide it), stage 4 splitting every quad into CoarseToFineSplit x CoarseToFineSplit and
  /// smoothing again, SplitIterations averaging and SplitCornerSweeps corner sweeps at most.
  /// CoarseToFineSplit 0 (the default) chooses:
  /// 4 from a resolution of 32, 2 from 24, none below or with AdaptiveResolution (an automatic
  /// resolution moves by 2 to fit; see tqm::coarseToFineSplit), and where that split falls short
  /// (vtkQuadMeshSmoothing::SplitFellShort) the full resolution after all, where that is better
  /// (WholeIsBetter). SplitIterations default 5, SplitCornerSweeps 10.
  vtkSetClampMacro(CoarseToFineSplit, int, 0, 8);
  vtkGetMacro(CoarseToFineSplit, int);
  vtkSetClampMacro(SplitIterations, int, 0, 1000);
  vtkGetMacro(SplitIterations, int);
  vtkSetClampMacro(SplitCornerSweeps, int, 0, 1000);
  vtkGetMacro(SplitCornerSweeps, int);
  vtkSetClampMacro(ConvergenceTolerance, double, 0.0, 1.0);
  vtkGetMacro(ConvergenceTolerance, double);
  vtkSetClampMacro(RelaxationFactor, double, 0.01, 1.0);
  vtkGetMacro(RelaxationFactor, double);
  vtkSetClampMacro(RectangleWeight, double, 0.0, 1.0);
  vtkGetMacro(RectangleWeight, double);
  /// Stage 4's least side ratio of a quad (see vtkQuadMeshSmoothing). Default 0.1.
  vtkSetClampMacro(MinEdgeRatio, double, 0.0, 0.99);
  vtkGetMacro(MinEdgeRatio, double);
  /// Stage 4's corner sweeps after the averaging (see vtkQuadMeshSmoothing; with a coarse-to-fine
  /// split, before it). Default 20.
  vtkSetClampMacro(CornerSweeps, int, 0, 1000);
  vtkGetMacro(CornerSweeps, int);
  vtkSetClampMacro(MaxSurfaceDistance, double, 0.0, 1.0);
  vtkGetMacro(MaxSurfaceDistance, double);
  /// Stage 4's collapse of the folds no move opens (see vtkQuadMeshSmoothing). Default on.
  vtkSetMacro(CollapseFolds, bool);
  vtkGetMacro(CollapseFolds, bool);
  vtkBooleanMacro(CollapseFolds, bool);
  ///@}

  ///@{
  /// Threads for stages 2 and 4 (see vtkBaseTriangulation and vtkQuadMeshSmoothing): 0, the
  /// backend and threads the application chose for VTK, or, in place of its threads where that is
  /// VTK's sequential backend by default (ParaView 5.11's VTK) and VTK_SMP_BACKEND_IN_USE chose
  /// none, std::thread's on every core for these loops only; 1: serially; N: N threads (VTK 9.2 and
  /// later). The output is the same, bit for bit, for every choice. Range [0, 1024], default 0.
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

protected:
  vtkTemplateQuadRemesher() = default;
  ~vtkTemplateQuadRemesher() override = default;

  int ExecuteStage(tqm::SurfaceMesh mesh,
    const tqm::FeatureInput& features,
    vtkPolyData* input,
    vtkPolyData* output) override;

  bool AutoInsertSites = true;
  int MaxRounds = 40;
  int MaxRefinements = 2;
  double MaxPatchAreaRatio = 4.0;
  double FlipAngle = 150.0;
  int Resolution = 0;
  int MatchingMode = 2;
  double Mu = 0.8;
  double Lambda = 10.0;
  bool ConvexPairsOnly = true;
  bool AdaptiveResolution = false;
  double ShortEdgeRatio = 0.15;
  bool RemoveDoublets = true;
  int NumberOfIterations = 60;
  int CoarseToFineSplit = 0;
  int SplitIterations = 5;
  int SplitCornerSweeps = 10;
  double ConvergenceTolerance = 0.0075;
  double RelaxationFactor = 1.0;
  double RectangleWeight = 0.95;
  double MinEdgeRatio = 0.1;
  int CornerSweeps = 20;
  bool CollapseFolds = true;
  double MaxSurfaceDistance = 0.01;
  int NumberOfThreads = 0;

private:
  vtkTemplateQuadRemesher(const vtkTemplateQuadRemesher&) = delete;
  void operator=(const vtkTemplateQuadRemesher&) = delete;
};

#endif
