/**
 * @class vtkQuadMeshQuality
 * @brief Measures a quad mesh: per-quad scaled Jacobian and corner angles (vtkMeshQuality), point
 * valences, and the statistics the project reports, as field data.
 *
 * Input 0: the quad mesh (for example vtkQuadMeshSmoothing's output). Input 1 (optional): the input
 * surface, for the two-sided Hausdorff distance. Input 2 (optional, with input 1): the features,
 * for the alignment error of the quad points marked on curves (point data "FeatureCurve").
 *
 * Output: the quad mesh with cell data "ScaledJacobian", "MinAngle", "MaxAngle" (degrees),
 * "EdgeRatio" (longest side over shortest), "Bend" (degrees between the normals of the quad's two
 * triangles, see tqm::quadBend) and point data "Valence" (edges at the point); field data
 * "MinScaledJacobian", "MeanScaledJacobian", "ScaledJacobianBelow03", "ScaledJacobianBelow0"
 * (quad counts), "MinCornerAngle", "MaxCornerAngle", "MaxEdgeRatio", "EdgeRatioAbove10" (quads
 * longer than ten times their width, which no corner measure sees), "MaxBend", "FoldedOverQuads"
 * (bent more than 90 degrees: folded over a ridge, which the scaled Jacobian, measured against
 * the quad's mean normal, does not see), "MeanCornerDeviation",
 * "P95CornerDeviation", "MaxCornerDeviation" (degrees from 90), "ExtraordinaryVertexCount"
 * (interior valence other than 4), "IrregularBoundaryVertexCount" (boundary valence other than 3),
 * "ValenceHistogram" (tuples of valence and count), and with the surface
 * "RelativeHausdorffDistance", and with the features too "RelativeFeatureAlignmentError"
 * (fractions of the surface's bounding-box diagonal).
 */
#ifndef vtkQuadMeshQuality_h
#define vtkQuadMeshQuality_h

#include "TemplateQuadMeshingFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class TEMPLATEQUADMESHINGFILTERS_EXPORT vtkQuadMeshQuality : public vtkPolyDataAlgorithm
{
public:
  static vtkQuadMeshQuality* New();
  vtkTypeMacro(vtkQuadMeshQuality, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetSurfaceData(vtkDataObject* surface) { this->SetInputData(1, surface); }
  void SetFeaturesData(vtkDataObject* features) { this->SetInputData(2, features); }

  ///@{
  /**
   * How far a feature point given by coordinates may lie from the surface, as a fraction of the
   * mesh's bounding-box diagonal: the stages' SnapTolerance, so that the features snap to the same
   * vertices here. Range [0, 1] (values outside are clamped), default 0.01.
   */
  vtkSetClampMacro(SnapTolerance, double, 0.0, 1.0);
  vtkGetMacro(SnapTolerance, double);
  ///@}

protected:
  vtkQuadMeshQuality();
  ~vtkQuadMeshQuality() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double SnapTolerance = 0.01;

private:
  vtkQuadMeshQuality(const vtkQuadMeshQuality&) = delete;
  void operator=(const vtkQuadMeshQuality&) = delete;
};

#endif
