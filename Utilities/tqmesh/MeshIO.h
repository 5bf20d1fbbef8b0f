// MeshIO: reading and writing meshes by file extension, for the command-line tool and the tests.
#ifndef tqmesh_MeshIO_h
#define tqmesh_MeshIO_h

#include <vtkSmartPointer.h>

#include <string>

class vtkAlgorithm;
class vtkPolyData;

namespace tqmesh
{

/// Updates an algorithm; on failure returns false with the algorithm's first error message in
/// `error` (without VTK's "ERROR: In file, line" decoration). The message is caught, not printed.
bool runAlgorithm(vtkAlgorithm* algorithm, std::string& error);

/// Lower-case extension without the dot ("vtp"); "" when there is none.
std::string extensionOf(const std::string& path);

/// Reads .obj, .ply, .stl, .vtp, .vtk or .off. On failure returns null and sets `error` to one
/// line.
vtkSmartPointer<vtkPolyData> readMesh(const std::string& path, std::string& error);

/// Reads a feature file: .json (vertex ids resolved against `mesh`) or any mesh format readMesh()
/// takes.
vtkSmartPointer<vtkPolyData> readFeatures(const std::string& path,
  vtkPolyData* mesh,
  std::string& error);

/// Writes by extension (.vtp keeps every array; .vtk, .obj, .ply, .stl, .off keep what the format
/// holds). The file is written beside the target under a temporary name and renamed into place, so
/// a failure never leaves a partial file at `path`.
bool writeMesh(vtkPolyData* mesh, const std::string& path, std::string& error);

/// Writes text the same way (temporary file, then rename).
bool writeText(const std::string& text, const std::string& path, std::string& error);

} // namespace tqmesh

#endif
