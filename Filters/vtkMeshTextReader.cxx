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
  std::ifstream file(this->FileName);
  if (!file)
  {
    vtkErrorMacro(<< "cannot open " << this->FileName);
    return 0;
  }
  if (!this->ReadMesh(file, output))
  {
    output->Initialize();
    return 0;
  }
  return 1;
}

void vtkMeshTextReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
