/**
 * @class vtkSurfaceFeaturesAlgorithm
 * @brief Base of the meshing stages: a triangle surface on port 0, its features on port 1.
 *
 * RequestData splits the surface's polygons and strips into triangles (tqm::triangulatedSurface;
 * the subclass gets the triangles as its input polydata), checks and converts both inputs
 * (tqm::SurfaceMesh, tqm::FeatureInput; see vtkHarmonicCellDecomposition for the feature
 * conventions), reports bad input with vtkErrorMacro and an empty output, and otherwise hands them
 * to the subclass's ExecuteStage().
 */
#ifndef vtkSurfaceFeaturesAlgorithm_h
#define vtkSurfaceFeaturesAlgorithm_h

#include "TemplateQuadMeshingFiltersModule.h"
#include <vtkPolyDataAlgorithm.h>

#include <vector>

namespace tqm
{
class SurfaceMesh;
struct FeatureInput;
}

class TEMPLATEQUADMESHINGFILTERS_EXPORT vtkSurfaceFeaturesAlgorithm : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkSurfaceFeaturesAlgorithm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Connect the features (vtkPolyData) to port 1.
  void SetFeaturesConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetFeaturesData(vtkDataObject* features) { this->SetInputData(1, features); }

  ///@{
  /**
   * How far a feature point given by coordinates may lie from the surface, as a fraction of the
   * mesh's bounding-box diagonal. Range [0, 1] (values outside are clamped), default 0.01.
   */
  vtkSetClampMacro(SnapTolerance, double, 0.0, 1.0);
  vtkGetMacro(SnapTolerance, double);
  ///@}

  ///@{
  /**
   * Clamp negative cotangent weights (edges opposite obtuse angles) to zero, so that the harmonic
   * functions obey the discrete maximum principle on any mesh. Default on.
   */
  vtkSetMacro(ClampNegativeWeights, bool);
  vtkGetMacro(ClampNegativeWeights, bool);
  vtkBooleanMacro(ClampNegativeWeights, bool);
  ///@}

protected:
  vtkSurfaceFeaturesAlgorithm();
  ~vtkSurfaceFeaturesAlgorithm() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// The stage itself, on validated inputs; returns 0 (after vtkErrorMacro) on failure. The mesh
  /// is the stage's own, to keep or let go: stage 2 moves it into its result (at 288K vertices a
  /// copy was 50 MB), the composite drops it before its stages run.
  virtual int ExecuteStage(tqm::SurfaceMesh mesh,
    const tqm::FeatureInput& features,
    vtkPolyData* input,
    vtkPolyData* output) = 0;

  /// The warning for triangles of no area the Laplacian left out (tqm's DegenerateFaces), if any.
  void WarnOfDegenerateFaces(const std::vector<int>& faces);

  double SnapTolerance = 0.01;
  bool ClampNegativeWeights = true;

private:
  vtkSurfaceFeaturesAlgorithm(const vtkSurfaceFeaturesAlgorithm&) = delete;
  void operator=(const vtkSurfaceFeaturesAlgorithm&) = delete;
};

#endif
