// Rendering: offscreen pictures of stage outputs, shared by `tqmesh --screenshot` and the image
// tests.
#ifndef tqmesh_Rendering_h
#define tqmesh_Rendering_h

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;
class vtkRenderWindow;

namespace tqmesh
{

/// A render window (offscreen, width x height) showing a stage-1 output: triangles inside one cell
/// in that cell's colour (point data "FeatureLabel"), triangles between two cells darkened,
/// junction triangles (3 labels) black. The camera looks from a fixed direction, so pictures are
/// reproducible. Needs an X display (run under xvfb-run on a headless machine).
vtkSmartPointer<vtkRenderWindow> renderCellDecomposition(vtkPolyData* decomposition,
  int width,
  int height);

/// A render window showing a base triangulation (vtkBaseTriangulation's output): light triangles,
/// edges that reproduce curves red, boundary segments blue, free edges black.
vtkSmartPointer<vtkRenderWindow> renderBaseTriangulation(vtkPolyData* triangulation,
  int width,
  int height);

/// A render window showing a patch layout (vtkBaseTriangulation's output 1): every patch in its
/// own colour (cell data "BaseTriangle"), the paths between base vertices black.
vtkSmartPointer<vtkRenderWindow> renderPatchLayout(vtkPolyData* patches, int width, int height);

/// A render window showing a quad mesh (vtkQuadTemplateArrangement's or a later stage's output):
/// every template in its own colour (cell data "TemplatePatch"), the quad edges dark, extraordinary
/// vertices marked (valence 3 blue, 5 red, others black).
vtkSmartPointer<vtkRenderWindow> renderQuadMesh(vtkPolyData* quads, int width, int height);

/// Renders a window into a PNG file.
bool writePNG(vtkRenderWindow* window, const std::string& path, std::string& error);

/// True when an X display is available for rendering.
bool haveDisplay();

} // namespace tqmesh

#endif
