// Helpers shared by the VTK-level tests: where the data is, and catching VTK errors.
#ifndef tqm_TestUtilities_h
#define tqm_TestUtilities_h

#include <vtkCommand.h>
#include <vtkSmartPointer.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

class vtkObject;
class vtkPolyData;
namespace tqm
{
class SurfaceMesh;
}

namespace tqm::test
{

/// A file in the project's Data/ folder.
std::string dataFile(const std::string& relative);
/// A file in ../shared/data, or "" when the shared data is not there (tests then skip).
std::string sharedFile(const std::string& relative);
/// A path in the running test's own scratch folder, build/Testing/Filters/Scratch/Suite.Test/
/// (created on demand).
std::string scratchFile(const std::string& name);

/// Every shared mesh with a feature file: (mesh file, feature file name without ".json").
const std::vector<std::pair<std::string, std::string>>& sharedFeatureCases();
/// Reads a shared mesh and its feature file (through tqmesh's readers); false, with `error`, if
/// not.
bool readSharedCase(const std::pair<std::string, std::string>& sharedCase,
  vtkSmartPointer<vtkPolyData>& mesh,
  vtkSmartPointer<vtkPolyData>& features,
  std::string& error);

/// Calls `visit` with every shared case read (its name, mesh, features and the mesh as a
/// tqm::SurfaceMesh), failing the test for a case that cannot be read; false, visiting nothing,
/// when ../shared/data is not here.
bool forEachSharedCase(const std::function<void(const std::string& name,
    vtkPolyData* mesh,
    vtkPolyData* features,
    const tqm::SurfaceMesh& surface)>& visit);

/// The bundled default model and its features (features resolved through vtkFeatureJSONReader).
vtkSmartPointer<vtkPolyData> readHexnut();
vtkSmartPointer<vtkPolyData> readHexnutFeatures(vtkPolyData* mesh);
/// Stages 2 and 3 through the pipeline (vtkBaseTriangulation into vtkQuadTemplateArrangement);
/// mode is a vtkQuadTemplateArrangement::MatchingModes value, -1 for the default. Without adaptive
/// resolution every edge of T gets `resolution` quad edges (ShortEdgeRatio 0), as the tests that
/// count them expect.
vtkSmartPointer<vtkPolyData> templateQuadMesh(vtkPolyData* mesh,
  vtkPolyData* features,
  int resolution = 4,
  int mode = -1,
  bool convexPairsOnly = true,
  bool adaptiveResolution = false);

/// A cube's surface of n x n quads a face, outward, its points shared and at integer positions in
/// [0, n]^3; `corners` gets the ids of its eight corners.
vtkSmartPointer<vtkPolyData> quadCube(int n, std::vector<int>& corners);

/// Records the error messages an object raises (instead of printing them).
class ErrorCatcher : public vtkCommand
{
public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override;
  /// Starts listening on an object.
  void watch(vtkObject* object);
  std::string Messages;
};

} // namespace tqm::test

#endif
