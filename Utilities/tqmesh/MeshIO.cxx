#include "MeshIO.h"

#include "vtkFeatureJSONReader.h"
#include "vtkIndexedOBJReader.h"
#include "vtkOFFReader.h"
#include "vtkPLYMeshReader.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtk_zlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <map>
#include <regex>
#include <sys/stat.h>
#include <cstdlib>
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

bool isFolder(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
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

template<typename Reader>
vtkSmartPointer<vtkAlgorithm> makeReader(const std::string& path)
{
  auto reader = vtkSmartPointer<Reader>::New();
  reader->SetFileName(path.c_str());
  return reader;
}

/// Writes with a VTK writer, after an optional setting such as binary mode.
template<typename Writer>
bool writeWith(vtkPolyData* mesh, const std::string& path, void (*configure)(Writer*) = nullptr)
{
  vtkNew<Writer> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(path.c_str());
  if (configure)
  {
    configure(writer);
  }
  return writer->Write() == 1;
}

/// XML with every array, in raw LZ4 blocks: the 288K-vertex case's 140K quads in 0.03 s and 11 MB,
/// where base64 zlib blocks took 0.37 s and 12 MB (ParaView and VTK since 8.2 read both).
bool writeVTP(vtkPolyData* mesh, const std::string& path)
{
  return writeWith<vtkXMLPolyDataWriter>(mesh,
    path,
    [](vtkXMLPolyDataWriter* w)
    {
      w->SetDataModeToAppended();
      w->EncodeAppendedDataOff();
      w->SetCompressorTypeToLZ4();
    });
}

/// Whether `path`'s extension is one of `extensions` (lower-case, no dot; empty: any); else `error`
/// says which there are.
bool knownFormat(const std::string& path,
  const std::vector<std::string>& extensions,
  std::string& error)
{
  const std::string ext = extensionOf(path);
  if (extensions.empty() ||
    std::find(extensions.begin(), extensions.end(), ext) != extensions.end())
  {
    return true;
  }
  std::string list;
  for (size_t k = 0; k < extensions.size(); ++k)
  {
    list += (k == 0 ? "." : (k + 1 == extensions.size() ? " or ." : ", .")) + extensions[k];
  }
  error = path +
    (ext.empty() ? ": no extension to choose the output format by"
                 : ": unknown output format '." + ext + "'") +
    " (use " + list + ")";
  return false;
}

/// "out.ply" -> "out.partial-PID.ply": beside the target, same extension (some writers,
/// vtkPLYWriter among them, append their own extension otherwise).
std::string temporaryNameFor(const std::string& path)
{
  const std::string ext = extensionOf(path);
  const std::string stem = ext.empty() ? path : path.substr(0, path.size() - ext.size() - 1);
  return stem + ".partial-" + std::to_string(::getpid()) + (ext.empty() ? "" : "." + ext);
}

} // namespace

bool runAlgorithm(vtkAlgorithm* algorithm, std::string& error)
{
  std::string first;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&first);
  onError->SetCallback(
    [](vtkObject*, unsigned long, void* target, void* text)
    {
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
  int status = 0;
  try
  {
    status = algorithm->GetExecutive()->Update();
  }
  catch (
    const std::exception& e) // some readers throw on corrupt files (std::length_error from PLY)
  {
    first = std::string(algorithm->GetClassName()) + " failed: " + e.what();
  }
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
  std::transform(
    ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

/// vtkSTLReader trusts a binary file's triangle count (and aborts when the allocation fails): check
/// that the file holds the triangles it announces. ASCII files ("solid ... facet") pass.
bool plausibleSTL(const std::string& path, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  std::string head(1024, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  if (head.compare(0, 5, "solid") == 0 && head.find("facet") != std::string::npos)
  {
    return true;
  }
  struct stat info;
  ::stat(path.c_str(), &info);
  const unsigned char* count = reinterpret_cast<const unsigned char*>(head.data()) + 80;
  const unsigned long long triangles = head.size() < 84 ? 0
                                                        : count[0] | (count[1] << 8) |
      (count[2] << 16) | (static_cast<unsigned long long>(count[3]) << 24);
  if (head.size() < 84 || triangles == 0 ||
    84 + 50 * triangles > static_cast<unsigned long long>(info.st_size))
  {
    error =
      path + ": not a valid STL file (a binary STL must hold the triangles its header counts)";
    return false;
  }
  return true;
}

/// Legacy VTK headers declare counts that vtkPolyDataReader allocates for before reading (and VTK
/// aborts when that fails): every declared count must fit in the file, one byte an element at
/// least.
bool plausibleHeaderCounts(const std::string& path, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  std::string head(1 << 16, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  struct stat info;
  ::stat(path.c_str(), &info);
  const std::regex declaration(
    "(?:POINTS|VERTICES|LINES|POLYGONS|TRIANGLE_STRIPS|CELLS|POINT_DATA|CELL_DATA)\\s+(\\d+)");
  for (auto it = std::sregex_iterator(head.begin(), head.end(), declaration);
       it != std::sregex_iterator();
       ++it)
  {
    const std::string digits = (*it)[1].str();
    if (digits.size() > 15 || std::stoull(digits) > static_cast<unsigned long long>(info.st_size))
    {
      error = path + ": the header declares " + digits + " elements, more than the file can hold";
      return false;
    }
  }
  return true;
}

/// Decompresses a gzip file into a temporary file with the inner extension; "" on failure.
std::string gunzipToTemporary(const std::string& path, const std::string& innerExtension)
{
  std::string name = "/tmp/tqmesh-XXXXXX." + innerExtension;
  const int fd = ::mkstemps(name.data(), static_cast<int>(innerExtension.size()) + 1);
  gzFile in = gzopen(path.c_str(), "rb");
  if (fd < 0 || !in)
  {
    if (fd >= 0)
    {
      ::close(fd);
      std::remove(name.c_str());
    }
    if (in)
    {
      gzclose(in);
    }
    return "";
  }
  char buffer[1 << 16];
  int n = 0;
  bool ok = true;
  while (ok && (n = gzread(in, buffer, sizeof(buffer))) > 0)
  {
    ok = ::write(fd, buffer, static_cast<size_t>(n)) == n;
  }
  ok = ok && n == 0;
  gzclose(in);
  ::close(fd);
  if (!ok)
  {
    std::remove(name.c_str());
    return "";
  }
  return name;
}

vtkSmartPointer<vtkPolyData> readMesh(const std::string& path, std::string& error)
{
  // "mesh.stl.gz": read the decompressed copy.
  if (extensionOf(path) == "gz")
  {
    const std::string inner = extensionOf(path.substr(0, path.size() - 3));
    if (!fileExists(path))
    {
      error = "cannot open " + path;
      return nullptr;
    }
    const std::string plain = gunzipToTemporary(path, inner);
    if (plain.empty())
    {
      error = path + ": cannot decompress (not a gzip file?)";
      return nullptr;
    }
    vtkSmartPointer<vtkPolyData> mesh = readMesh(plain, error);
    std::remove(plain.c_str());
    if (!mesh)
    {
      error = path + ": " +
        error.substr(error.find(": ") == std::string::npos ? 0 : error.find(": ") + 2);
    }
    return mesh;
  }
  using Factory = vtkSmartPointer<vtkAlgorithm> (*)(const std::string&);
  static const std::map<std::string, Factory> readers = { { "obj",
                                                            &makeReader<vtkIndexedOBJReader> },
    { "ply", &makeReader<vtkPLYMeshReader> },
    { "stl", &makeReader<vtkSTLReader> },
    { "vtp", &makeReader<vtkXMLPolyDataReader> },
    { "vtk", &makeReader<vtkPolyDataReader> },
    { "off", &makeReader<vtkOFFReader> } };
  if (!fileExists(path))
  {
    error = "cannot open " + path;
    return nullptr;
  }
  const std::string ext = extensionOf(path);
  if ((ext == "stl" && !plausibleSTL(path, error)) ||
    (ext == "vtk" && !plausibleHeaderCounts(path, error)))
  {
    return nullptr;
  }
  const auto factory = readers.find(ext);
  if (factory == readers.end())
  {
    error =
      path + ": unknown mesh format '." + ext + "' (use .obj, .ply, .stl, .vtp, .vtk or .off)";
    return nullptr;
  }
  vtkSmartPointer<vtkAlgorithm> reader = factory->second(path);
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

vtkSmartPointer<vtkPolyData> readFeatures(const std::string& path,
  vtkPolyData* mesh,
  std::string& error)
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
  using Writer = bool (*)(vtkPolyData*, const std::string&);
  static const std::map<std::string, Writer> writers = { { "vtp", &writeVTP },
    { "vtk",
      [](vtkPolyData* m, const std::string& p)
      {
        return writeWith<vtkPolyDataWriter>(
          m, p, [](vtkPolyDataWriter* w) { w->SetFileTypeToBinary(); });
      } },
    { "obj", [](vtkPolyData* m, const std::string& p) { return writeWith<vtkOBJWriter>(m, p); } },
    { "ply",
      [](vtkPolyData* m, const std::string& p) {
        return writeWith<vtkPLYWriter>(m, p, [](vtkPLYWriter* w) { w->SetFileTypeToBinary(); });
      } },
    { "stl",
      [](vtkPolyData* m, const std::string& p) {
        return writeWith<vtkSTLWriter>(m, p, [](vtkSTLWriter* w) { w->SetFileTypeToBinary(); });
      } },
    { "off", &writeOFF } };
  const std::string ext = extensionOf(path);
  const auto writer = writers.find(ext);
  // Surface formats get the surface: polygons only (T's edge cells are for .vtp and .vtk).
  vtkNew<vtkPolyData> polygons;
  if (ext != "vtp" && ext != "vtk" && mesh->GetNumberOfLines() > 0)
  {
    polygons->SetPoints(mesh->GetPoints());
    polygons->SetPolys(mesh->GetPolys());
    mesh = polygons;
  }
  if (writer == writers.end())
  {
    knownFormat(path, meshExtensions(), error);
    return false;
  }
  if (!writer->second(mesh, path) || !fileExists(path))
  {
    std::remove(path.c_str());
    error = "cannot write " + path;
    return false;
  }
  return true;
}

const std::vector<std::string>& meshExtensions()
{
  static const std::vector<std::string> extensions = { "vtp", "vtk", "obj", "ply", "stl", "off" };
  return extensions;
}

bool checkOutputPath(const std::string& path,
  const std::vector<std::string>& extensions,
  std::string& error)
{
  if (!knownFormat(path, extensions, error))
  {
    return false;
  }
  if (isFolder(path))
  {
    error = "cannot write " + path + " (it is a folder)";
    return false;
  }
  const std::string probe = temporaryNameFor(path);
  std::ofstream out(probe);
  const bool writable = static_cast<bool>(out);
  out.close();
  std::remove(probe.c_str());
  if (!writable)
  {
    error = "cannot write " + path + " (" + std::strerror(errno) + ")";
    return false;
  }
  return true;
}

bool writeText(const std::string& text, const std::string& path, std::string& error)
{
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out)
  {
    std::remove(path.c_str());
    error = "cannot write " + path;
    return false;
  }
  return true;
}

StagedOutputs::~StagedOutputs()
{
  for (const auto& file : this->Files)
  {
    std::remove(file.first.c_str());
  }
}

std::string StagedOutputs::stage(const std::string& target)
{
  const std::string temporary = temporaryNameFor(target);
  this->Files.emplace_back(temporary, target);
  return temporary;
}

bool StagedOutputs::commit(std::string& error)
{
  for (const auto& file : this->Files)
  {
    if (isFolder(file.second))
    {
      error = "cannot write " + file.second + " (it is a folder)";
      return false;
    }
  }
  // All or nothing: what is at a target is kept under a second name (a hard link, so the rename
  // that follows still replaces it in one step), and should a later rename fail, the new files go
  // and the old ones come back.
  const auto present = [](const std::string& path)
  {
    struct stat info;
    return ::lstat(path.c_str(), &info) == 0;
  };
  // Placed in order, so the files placed before a failure are the first `placed`.
  std::vector<std::string> aside(this->Files.size()); // per file: where its target's old one is
  size_t placed = 0;
  for (; placed < this->Files.size(); ++placed)
  {
    const auto& [temporary, target] = this->Files[placed];
    if (present(target))
    {
      std::string& kept = aside[placed];
      kept = target + ".previous-" + std::to_string(::getpid());
      for (int k = 1; present(kept); ++k)
      {
        kept = target + ".previous-" + std::to_string(::getpid()) + "-" + std::to_string(k);
      }
      // Where hard links are not to be had, the old file is moved aside instead.
      if (::link(target.c_str(), kept.c_str()) != 0 &&
        std::rename(target.c_str(), kept.c_str()) != 0)
      {
        error = "cannot write " + target + " (" + std::strerror(errno) + ")";
        kept.clear();
        break;
      }
    }
    if (std::rename(temporary.c_str(), target.c_str()) != 0)
    {
      error = "cannot write " + target + " (" + std::strerror(errno) + ")";
      break;
    }
  }
  const bool complete = placed == this->Files.size();
  for (size_t k = 0; k < this->Files.size(); ++k)
  {
    const std::string& target = this->Files[k].second;
    if (aside[k].empty())
    {
      if (!complete && k < placed)
      {
        std::remove(target.c_str()); // new: nothing to put back
      }
      continue;
    }
    // Back in place (the same file, if its rename never came: then the link just goes).
    if (!complete && std::rename(aside[k].c_str(), target.c_str()) != 0)
    {
      error += "; the previous " + target + " is kept as " + aside[k];
      continue;
    }
    if (present(aside[k]))
    {
      std::remove(aside[k].c_str());
    }
  }
  if (complete)
  {
    this->Files.clear();
  }
  return complete;
}

} // namespace tqmesh
