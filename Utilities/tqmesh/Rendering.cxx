#include "Rendering.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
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
    const unsigned char value[3] = { static_cast<unsigned char>(255 * rgb[0] + 0.5),
      static_cast<unsigned char>(255 * rgb[1] + 0.5),
      static_cast<unsigned char>(255 * rgb[2] + 0.5) };
    colors->SetTypedTuple(c, value);
  }
  shown->GetCellData()->SetScalars(colors);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(shown);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUseCellData();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.25);
  actor->GetProperty()->SetDiffuse(0.75);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30.0);
  renderer->GetActiveCamera()->Elevation(25.0);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.15);

  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetSize(width, height);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->Render();
  return window;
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
