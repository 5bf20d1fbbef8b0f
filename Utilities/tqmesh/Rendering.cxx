#include "Rendering.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkCellArray.h>
#include <vtkFeatureEdges.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <map>
#include <vector>
#include <cstdio>
#include <cstdlib>

namespace tqmesh
{

namespace
{
/// A well-spread colour for label k: hues stepped by the golden angle, two saturation levels.
void labelColor(int k, double rgb[3])
{
  const double hue = std::fmod(k * 0.618033988749895, 1.0) * 6.0;
  const double s = (k % 2) ? 0.55 : 0.8;
  const double v = (k % 3) ? 0.95 : 0.8;
  const int sector = static_cast<int>(hue) % 6;
  const double f = hue - std::floor(hue);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  const double table[6][3] = {
    { v, t, p }, { q, v, p }, { p, v, t }, { p, q, v }, { t, p, v }, { v, p, q }
  };
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = table[sector][c];
  }
}

std::array<unsigned char, 3> byteColor(const double rgb[3])
{
  return { static_cast<unsigned char>(255 * rgb[0] + 0.5),
    static_cast<unsigned char>(255 * rgb[1] + 0.5),
    static_cast<unsigned char>(255 * rgb[2] + 0.5) };
}

/// A copy of the cells coloured by an integer cell array (grey without it).
vtkSmartPointer<vtkPolyData> coloredByLabel(vtkPolyData* data, const char* name)
{
  vtkDataArray* label = data->GetCellData()->GetArray(name);
  auto shown = vtkSmartPointer<vtkPolyData>::New();
  shown->CopyStructure(data);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(data->GetNumberOfCells());
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c)
  {
    double rgb[3] = { 0.7, 0.7, 0.7 };
    if (label)
    {
      labelColor(static_cast<int>(label->GetComponent(c, 0)), rgb);
    }
    colors->SetTypedTuple(c, byteColor(rgb).data());
  }
  shown->GetCellData()->SetScalars(colors);
  return shown;
}

/// An actor colouring cells by their direct RGB cell scalars.
vtkSmartPointer<vtkActor> coloredActor(vtkPolyData* data)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUseCellData();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.25);
  actor->GetProperty()->SetDiffuse(0.75);
  return actor;
}

/// The zoom that brings every point of the actors' data within `fill` of the view's half-width and
/// half-height, from the camera as it is: in perspective a zoom scales the projected positions
/// about the view's centre. ResetCamera fits the bounding sphere, loose for flat models; zoomed a
/// fixed 1.15 past it, the corners of boxy ones were cut off.
double zoomToFit(vtkRenderer* renderer,
  std::initializer_list<vtkActor*> actors,
  double aspect,
  double fill)
{
  vtkMatrix4x4* projection =
    renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0);
  double extent = 0.0;
  for (vtkActor* actor : actors)
  {
    vtkPolyData* data = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInputAsDataSet());
    for (vtkIdType i = 0; data && i < data->GetNumberOfPoints(); ++i)
    {
      double point[4] = { 0.0, 0.0, 0.0, 1.0 }, seen[4];
      data->GetPoint(i, point);
      projection->MultiplyPoint(point, seen);
      if (seen[3] > 0.0)
      {
        extent = std::max({ extent, std::abs(seen[0] / seen[3]), std::abs(seen[1] / seen[3]) });
      }
    }
  }
  return extent > 0.0 ? fill / extent : 1.0;
}

/// An offscreen window on a white background, seen from a fixed direction, rendered once.
vtkSmartPointer<vtkRenderWindow> windowShowing(std::initializer_list<vtkActor*> actors,
  int width,
  int height)
{
  vtkNew<vtkRenderer> renderer;
  for (vtkActor* actor : actors)
  {
    renderer->AddActor(actor);
  }
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30.0);
  renderer->GetActiveCamera()->Elevation(25.0);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(
    zoomToFit(renderer, actors, static_cast<double>(width) / height, 0.9));
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->Render();
  return window;
}
} // namespace

vtkSmartPointer<vtkRenderWindow> renderCellDecomposition(vtkPolyData* decomposition,
  int width,
  int height)
{
  vtkDataArray* labels = decomposition->GetPointData()->GetArray("FeatureLabel");
  vtkNew<vtkPolyData> shown;
  shown->CopyStructure(decomposition);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(decomposition->GetNumberOfCells());
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < decomposition->GetNumberOfCells(); ++c)
  {
    decomposition->GetCellPoints(c, npts, pts);
    double rgb[3] = { 0.7, 0.7, 0.7 };
    if (labels && npts == 3)
    {
      const int a = static_cast<int>(labels->GetComponent(pts[0], 0));
      const int b = static_cast<int>(labels->GetComponent(pts[1], 0));
      const int d = static_cast<int>(labels->GetComponent(pts[2], 0));
      const int distinct = 1 + (b != a) + (d != a && d != b);
      labelColor(a == b || a == d ? a : b, rgb);
      const double shade = distinct == 1 ? 1.0 : (distinct == 2 ? 0.45 : 0.0);
      for (double& x : rgb)
      {
        x *= shade;
      }
    }
    colors->SetTypedTuple(c, byteColor(rgb).data());
  }
  shown->GetCellData()->SetScalars(colors);
  return windowShowing({ coloredActor(shown) }, width, height);
}

vtkSmartPointer<vtkRenderWindow> renderBaseTriangulation(vtkPolyData* triangulation,
  int width,
  int height)
{
  vtkNew<vtkPolyData> faces, edges;
  faces->SetPoints(triangulation->GetPoints());
  faces->SetPolys(triangulation->GetPolys());
  edges->SetPoints(triangulation->GetPoints());
  edges->SetLines(triangulation->GetLines());
  vtkDataArray* curve = triangulation->GetCellData()->GetArray("CurveId");
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(edges->GetNumberOfCells());
  const unsigned char red[3] = { 220, 30, 30 }, blue[3] = { 30, 60, 220 }, black[3] = { 0, 0, 0 };
  for (vtkIdType e = 0; e < edges->GetNumberOfCells(); ++e)
  {
    const int id = curve ? static_cast<int>(curve->GetComponent(e, 0)) : -1; // lines come first
    colors->SetTypedTuple(e, id >= 0 ? red : (id == -2 ? blue : black));
  }
  edges->GetCellData()->SetScalars(colors);
  vtkNew<vtkPolyDataMapper> surfaceMapper;
  surfaceMapper->SetInputData(faces);
  vtkNew<vtkActor> surface;
  surface->SetMapper(surfaceMapper);
  surface->GetProperty()->SetColor(0.85, 0.85, 0.8);
  vtkSmartPointer<vtkActor> lines = coloredActor(edges);
  lines->GetProperty()->SetLineWidth(3.0);
  return windowShowing({ surface, lines }, width, height);
}

vtkSmartPointer<vtkRenderWindow> renderPatchLayout(vtkPolyData* patches, int width, int height)
{
  vtkSmartPointer<vtkPolyData> shown = coloredByLabel(patches, "BaseTriangle");
  // Every patch is a separate piece, so the paths are the boundary edges.
  vtkNew<vtkFeatureEdges> paths;
  paths->SetInputData(shown);
  paths->BoundaryEdgesOn();
  paths->FeatureEdgesOff();
  paths->NonManifoldEdgesOff();
  paths->ManifoldEdgesOff();
  paths->ColoringOff();
  paths->Update();
  vtkNew<vtkPolyDataMapper> pathMapper;
  pathMapper->SetInputConnection(paths->GetOutputPort());
  pathMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> pathActor;
  pathActor->SetMapper(pathMapper);
  pathActor->GetProperty()->SetColor(0.0, 0.0, 0.0);
  pathActor->GetProperty()->SetLineWidth(2.0);
  vtkSmartPointer<vtkActor> surface = coloredActor(shown);
  surface->GetMapper()->SetResolveCoincidentTopologyToPolygonOffset();
  return windowShowing({ surface, pathActor }, width, height);
}

vtkSmartPointer<vtkRenderWindow> renderQuadMesh(vtkPolyData* quads, int width, int height)
{
  vtkSmartPointer<vtkActor> surface = coloredActor(coloredByLabel(quads, "TemplatePatch"));
  surface->GetProperty()->EdgeVisibilityOn();
  surface->GetProperty()->SetEdgeColor(0.15, 0.15, 0.15);
  // Extraordinary vertices: interior points with other than 4 edges, blue for 3, red for 5,
  // black otherwise.
  std::map<std::pair<vtkIdType, vtkIdType>, int> uses;
  vtkIdType npts;
  const vtkIdType* pts;
  for (vtkIdType c = 0; c < quads->GetNumberOfCells(); ++c)
  {
    quads->GetCellPoints(c, npts, pts);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      ++uses[std::minmax(pts[k], pts[(k + 1) % npts])];
    }
  }
  std::vector<int> valence(quads->GetNumberOfPoints(), 0);
  std::vector<char> onBoundary(quads->GetNumberOfPoints(), 0);
  for (const auto& [edge, count] : uses)
  {
    ++valence[edge.first];
    ++valence[edge.second];
    if (count == 1)
    {
      onBoundary[edge.first] = onBoundary[edge.second] = 1;
    }
  }
  vtkNew<vtkPoints> marks;
  vtkNew<vtkCellArray> vertices;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  for (vtkIdType v = 0; v < quads->GetNumberOfPoints(); ++v)
  {
    if (onBoundary[v] || valence[v] == 4 || valence[v] == 0)
    {
      continue;
    }
    const vtkIdType id = marks->InsertNextPoint(quads->GetPoint(v));
    vertices->InsertNextCell(1, &id);
    const double rgb[3] = { valence[v] > 4 ? 0.86 : 0.0, 0.1, valence[v] == 3 ? 0.86 : 0.0 };
    colors->InsertNextTypedTuple(byteColor(rgb).data());
  }
  vtkNew<vtkPolyData> extraordinary;
  extraordinary->SetPoints(marks);
  extraordinary->SetVerts(vertices);
  extraordinary->GetCellData()->SetScalars(colors);
  vtkSmartPointer<vtkActor> points = coloredActor(extraordinary);
  points->GetProperty()->SetPointSize(9.0);
  points->GetProperty()->RenderPointsAsSpheresOn();
  return windowShowing({ surface, points }, width, height);
}

bool writePNG(vtkRenderWindow* window, const std::string& path, std::string& error)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    std::remove(path.c_str());
    error = "cannot write " + path;
    return false;
  }
  return true;
}

bool haveDisplay()
{
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

} // namespace tqmesh
