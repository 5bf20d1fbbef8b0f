/**
 * @class vtkPLYMeshReader
 * @brief Reads the vertices and faces of a PLY file (ASCII or binary), checking everything it
 * reads.
 *
 * vtkPLYReader trusts the file: a face index out of range or a truncated binary body makes it read
 * out of bounds and crash. This reader takes the "x", "y", "z" properties of the "vertex" element
 * and the "vertex_indices" (or "vertex_index") list of the "face" element, skips every other
 * element and property, and fails with an error naming the element on anything malformed: unknown
 * types (a list count must be an integer type), element counts that are not whole numbers or are
 * larger than the file, a header without end_header, coordinates that are not finite numbers (in an
 * ASCII body any value: as the OFF and OBJ readers), list sizes that are not whole, indices out of
 * range, a body that ends early. The body is read at once and decoded from
 * memory (an ASCII body token by token, TextTokens.h), not value by value from a stream.
 */
#ifndef vtkPLYMeshReader_h
#define vtkPLYMeshReader_h

#include "TemplateQuadMeshingFiltersModule.h"
#include "vtkMeshTextReader.h"

class TEMPLATEQUADMESHINGFILTERS_EXPORT vtkPLYMeshReader : public vtkMeshTextReader
{
public:
  static vtkPLYMeshReader* New();
  vtkTypeMacro(vtkPLYMeshReader, vtkMeshTextReader);

protected:
  vtkPLYMeshReader() = default;
  ~vtkPLYMeshReader() override = default;
  bool ReadMesh(std::istream& file, vtkPolyData* output) override;

private:
  vtkPLYMeshReader(const vtkPLYMeshReader&) = delete;
  void operator=(const vtkPLYMeshReader&) = delete;
};

#endif
