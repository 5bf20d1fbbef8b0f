// MeshIO: reading and writing meshes by file extension, for the command-line tool and the tests.
#ifndef tqmesh_MeshIO_h
#define tqmesh_MeshIO_h

#include <vtkSmartPointer.h>

#include <string>
#include <utility>
#include <vector>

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
/// holds). A failed write removes what it left at `path`.
bool writeMesh(vtkPolyData* mesh, const std::string& path, std::string& error);

/// Writes a text file.
bool writeText(const std::string& text, const std::string& path, std::string& error);

/// Whether `path` can be written, checked before the work that fills it: its extension is one of
/// `extensions` (lower-case, no dot; empty: any), and a file can be made beside it (made and
/// removed at once, under the temporary name StagedOutputs would use).
bool checkOutputPath(const std::string& path,
  const std::vector<std::string>& extensions,
  std::string& error);

/// The extensions writeMesh knows.
const std::vector<std::string>& meshExtensions();

/// Output files written under temporary names beside their targets ("out.partial-PID.vtp") and
/// renamed into place together by commit(), all or none; whatever is not committed is removed when
/// the object goes away, so a run that fails half-way leaves no output behind and replaces no file.
class StagedOutputs
{
public:
  StagedOutputs() = default;
  StagedOutputs(const StagedOutputs&) = delete;
  StagedOutputs& operator=(const StagedOutputs&) = delete;
  ~StagedOutputs();

  /// The temporary name to write `target` to (same extension, so writers pick the same format).
  std::string stage(const std::string& target);
  /// Renames every staged file into place; fails without a change when a target is a folder, and
  /// should a rename fail, puts back the files the earlier ones replaced (moved aside meanwhile).
  bool commit(std::string& error);

private:
  std::vector<std::pair<std::string, std::string>> Files; // (temporary, target)
};

} // namespace tqmesh

#endif
