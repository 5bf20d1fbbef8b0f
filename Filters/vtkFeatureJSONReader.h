/**
 * @class vtkFeatureJSONReader
 * @brief Reads a feature file (JSON) into the feature polydata that the meshing filters take.
 *
 * The format is `{"sites": [s, ...], "curves": [[p, p, ...], ...]}`, where each s or p is a mesh
 * vertex id (an integer) or a position `[x, y, z]`. Both keys are optional; other keys are an error
 * (a misspelt key would otherwise lose features silently).
 *
 * Output: one point per entry, a vertex cell per site and a polyline per curve, and the point-data
 * array "MeshVertexId" (vtkIdType: the vertex id, or -1 for a position). Vertex ids need the mesh
 * to give the points their positions: connect it to the optional input port 0. Without a mesh, a
 * file that uses vertex ids is an error.
 *
 * Errors name the place in the file, for example "curves[2][5]: expected a vertex id or [x, y, z]".
 */
#ifndef vtkFeatureJSONReader_h
#define vtkFeatureJSONReader_h

#include "TemplateQuadMeshingFiltersModule.h"
#include <vtkPolyDataAlgorithm.h>

#include <string>

class TEMPLATEQUADMESHINGFILTERS_EXPORT vtkFeatureJSONReader : public vtkPolyDataAlgorithm
{
public:
  static vtkFeatureJSONReader* New();
  vtkTypeMacro(vtkFeatureJSONReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The JSON file to read. Default: none.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Vertex ids with no mesh connected: an error (on, the default), or (off) points left at the
   * origin, which the meshing filters still place by their "MeshVertexId", with a warning. Off
   * lets a feature file be opened on its own, as ParaView opens files.
   */
  vtkSetMacro(RequireMesh, bool);
  vtkGetMacro(RequireMesh, bool);
  vtkBooleanMacro(RequireMesh, bool);
  ///@}

  /// The mesh the vertex ids refer to (optional input port 0).
  void SetMeshConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetMeshData(vtkDataObject* mesh) { this->SetInputData(0, mesh); }

protected:
  vtkFeatureJSONReader();
  ~vtkFeatureJSONReader() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  bool RequireMesh = true;

private:
  vtkFeatureJSONReader(const vtkFeatureJSONReader&) = delete;
  void operator=(const vtkFeatureJSONReader&) = delete;
};

#endif
