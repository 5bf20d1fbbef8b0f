/**
 * @class vtkIndexedOBJReader
 * @brief Reads the vertices and faces of a Wavefront OBJ file, keeping the file's vertex numbering.
 *
 * vtkOBJReader duplicates a vertex wherever its normal or texture coordinate differs between faces, so
 * vertex ids in feature files (which count the file's "v" lines) would no longer match, and the surface
 * would fall apart into pieces. This reader keeps point i = the i-th "v" line and ignores normals, texture
 * coordinates, groups and materials. Faces may have any number of corners ("f a/b/c ..."; negative
 * indices count from the end). A malformed line gives an error naming it and an empty output.
 */
#ifndef vtkIndexedOBJReader_h
#define vtkIndexedOBJReader_h

#include "TemplateQuadMeshingFiltersModule.h"
#include <vtkPolyDataAlgorithm.h>

#include <string>

class TEMPLATEQUADMESHINGFILTERS_EXPORT vtkIndexedOBJReader : public vtkPolyDataAlgorithm
{
public:
  static vtkIndexedOBJReader* New();
  vtkTypeMacro(vtkIndexedOBJReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read. Default: none.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

protected:
  vtkIndexedOBJReader();
  ~vtkIndexedOBJReader() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;

private:
  vtkIndexedOBJReader(const vtkIndexedOBJReader&) = delete;
  void operator=(const vtkIndexedOBJReader&) = delete;
};

#endif
