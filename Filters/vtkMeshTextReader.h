/**
 * @class vtkMeshTextReader
 * @brief Base of the text mesh readers: a file name, no inputs, one vtkPolyData output.
 *
 * RequestData opens FileName and hands the stream to ReadMesh(); a subclass parses it, reporting
 * problems with vtkErrorMacro (naming the line) and returning false, which leaves the output empty.
 * @sa vtkOFFReader vtkIndexedOBJReader
 */
#ifndef vtkMeshTextReader_h
#define vtkMeshTextReader_h

#include "TemplateQuadMeshingFiltersModule.h"
#include <vtkPolyDataAlgorithm.h>

#include <iosfwd>
#include <string>

class TEMPLATEQUADMESHINGFILTERS_EXPORT vtkMeshTextReader : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkMeshTextReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read. Default: none.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

protected:
  vtkMeshTextReader();
  ~vtkMeshTextReader() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Parses the open file into `output`; false (after vtkErrorMacro) on malformed input.
  virtual bool ReadMesh(std::istream& file, vtkPolyData* output) = 0;

  std::string FileName;

private:
  vtkMeshTextReader(const vtkMeshTextReader&) = delete;
  void operator=(const vtkMeshTextReader&) = delete;
};

#endif
