#include "MeshIO.h"

#include "vtkFeatureJSONReader.h"
#include "vtkIndexedOBJReader.h"
#include "vtkOFFReader.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkPLYReader.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sys/stat.h>
#include <unistd.h>

namespace tqmesh
{

namespace
{
bool fileExists(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

bool writeOFF(vtkPolyData* mesh, const std::string& path)
{
  std::ofstream out(path);
  out << "OFF\n" << mesh->GetNumberOfPoints() << ' ' << mesh->GetNumberOfPolys() << " 0\n";
  out << std::setprecision(17);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  }
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    out << n;
    for (vtkIdType k = 0; k < n; ++k)
    {
      out << ' ' << ids[k];
    }
    out << '\n';
  }
  out.close();
  return static_cast<bool>(out);
}

std::string temporaryNameFor(const std::string& path)
{
  return path + ".partial-" + std::to_string(::getpid());
}

bool moveIntoPlace(const std::string& temporary, const std::string& path, std::string& error)
{
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    error = "cannot write " + path;
    return false;
  }
  return true;
}
} // namespace

bool runAlgorithm(vtkAlgorithm* algorithm, std::string& error)
{
  std::string first;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&first);
  onError->SetCallback([](vtkObject*, unsigned long, void* target, void* text) {
    std::string& message = *static_cast<std::string*>(target);
    if (message.empty() && text)
    {
      // "ERROR: In file, line N\nvtkClass (0x...): message\n\n": keep the message.
      message = static_cast<const char*>(text);
      const size_t prefix = message.find("): ");
      message = prefix != std::string::npos ? message.substr(prefix + 3) : message;
      message = message.substr(0, message.find_last_not_of("\n") + 1);
    }
  });
  const unsigned long tag = algorithm->AddObserver(vtkCommand::ErrorEvent, onError);
  const int status = algorithm->GetExecutive()->Update();
  algorithm->RemoveObserver(tag);
  if (status == 1 && first.empty())
  {
    return true;
  }
  error = first.empty() ? std::string(algorithm->GetClassName()) + " failed" : first;
  return false;
}

std::string extensionOf(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return "";
  }
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

vtkSmartPointer<vtkPolyData> readMesh(const std::string& path, std::string& error)
{
  if (!fileExists(path))
  {
    error = "cannot open " + path;
    return nullptr;
  }
  const std::string ext = extensionOf(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == "obj")
  {
    auto r = vtkSmartPointer<vtkIndexedOBJReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == "ply")
  {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == "stl")
  {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == "vtp")
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == "vtk")
  {
    auto r = vtkSmartPointer<vtkPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == "off")
  {
    auto r = vtkSmartPointer<vtkOFFReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else
  {
    error = path + ": unknown mesh format '." + ext + "' (use .obj, .ply, .stl, .vtp, .vtk or .off)";
    return nullptr;
  }
  if (!runAlgorithm(reader, error))
  {
    return nullptr;
  }
  vtkPolyData* output = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!output || output->GetNumberOfPoints() == 0)
  {
    error = path + ": no mesh in this file";
    return nullptr;
  }
  return output;
}

vtkSmartPointer<vtkPolyData> readFeatures(const std::string& path, vtkPolyData* mesh, std::string& error)
{
  if (extensionOf(path) != "json")
  {
    return readMesh(path, error);
  }
  if (!fileExists(path))
  {
    error = "cannot open " + path;
    return nullptr;
  }
  vtkNew<vtkFeatureJSONReader> reader;
  reader->SetFileName(path.c_str());
  reader->SetMeshData(mesh);
  if (!runAlgorithm(reader, error))
  {
    return nullptr;
  }
  return reader->GetOutput();
}

bool writeMesh(vtkPolyData* mesh, const std::string& path, std::string& error)
{
  const std::string ext = extensionOf(path);
  const std::string temporary = temporaryNameFor(path);
  bool written = false;
  if (ext == "vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(mesh);
    w->SetFileName(temporary.c_str());
    w->SetDataModeToAppended();
    w->SetCompressorTypeToZLib();
    written = w->Write() == 1;
  }
  else if (ext == "vtk")
  {
    vtkNew<vtkPolyDataWriter> w;
    w->SetInputData(mesh);
    w->SetFileName(temporary.c_str());
    w->SetFileTypeToBinary();
    written = w->Write() == 1;
  }
  else if (ext == "obj")
  {
    vtkNew<vtkOBJWriter> w;
    w->SetInputData(mesh);
    w->SetFileName(temporary.c_str());
    written = w->Write() == 1;
  }
  else if (ext == "ply")
  {
    vtkNew<vtkPLYWriter> w;
    w->SetInputData(mesh);
    w->SetFileName(temporary.c_str());
    w->SetFileTypeToBinary();
    written = w->Write() == 1;
  }
  else if (ext == "stl")
  {
    vtkNew<vtkSTLWriter> w;
    w->SetInputData(mesh);
    w->SetFileName(temporary.c_str());
    w->SetFileTypeToBinary();
    written = w->Write() == 1;
  }
  else if (ext == "off")
  {
    written = writeOFF(mesh, temporary);
  }
  else
  {
    error = path + ": unknown output format '." + ext + "' (use .vtp, .vtk, .obj, .ply, .stl or .off)";
    return false;
  }
  if (!written || !fileExists(temporary))
  {
    std::remove(temporary.c_str());
    error = "cannot write " + path;
    return false;
  }
  return moveIntoPlace(temporary, path, error);
}

bool writeText(const std::string& text, const std::string& path, std::string& error)
{
  const std::string temporary = temporaryNameFor(path);
  std::ofstream out(temporary);
  out << text;
  out.close();
  if (!out)
  {
    std::remove(temporary.c_str());
    error = "cannot write " + path;
    return false;
  }
  return moveIntoPlace(temporary, path, error);
}

} // namespace tqmesh
