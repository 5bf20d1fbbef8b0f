#include "vtkMeshTextReader.h"

#include <vtkInformationVector.h>
#include <vtkPolyData.h>

#include <fstream>

vtkMeshTextReader::vtkMeshTextReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkMeshTextReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize(); // a failure leaves an empty output, never the last file's mesh
  std::ifstream file(this->FileName);
  if (!file)
  {
    vtkErrorMacro(<< "cannot open " << this->FileName);
    return 0;
  }
  if (!this->ReadMesh(file, output))
  {
    output->Initialize(); // what ReadMesh had set before it failed
    return 0;
  }
  return 1;
}

void vtkMeshTextReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
