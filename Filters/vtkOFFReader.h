/**
 * @class vtkOFFReader
 * @brief Reads Object File Format (.off) polygon meshes into vtkPolyData.
 *
 * Accepts the ASCII "OFF" header (optionally "COFF"/"NOFF" variants, whose extra per-vertex values are
 * skipped), '#' comments, and faces with any number of corners (written as polygons). Vertex colours and
 * face colours are ignored. A malformed file gives an error naming the line and an empty output.
 */
#ifndef vtkOFFReader_h
#define vtkOFFReader_h

#include "TemplateQuadMeshingFiltersModule.h"
#include <vtkPolyDataAlgorithm.h>

#include <string>

class TEMPLATEQUADMESHINGFILTERS_EXPORT vtkOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkOFFReader* New();
  vtkTypeMacro(vtkOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read. Default: none.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

protected:
  vtkOFFReader();
  ~vtkOFFReader() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;

private:
  vtkOFFReader(const vtkOFFReader&) = delete;
  void operator=(const vtkOFFReader&) = delete;
};

#endif
