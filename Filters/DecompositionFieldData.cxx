#include "DecompositionFieldData.h"

#include "PolyDataAdapters.h"

#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkStringArray.h>

#include <sstream>

namespace tqm
{

namespace
{
/// One sentence per obstacle to taking the dual as a base triangulation.
std::vector<std::string> describeProblems(const DecompositionTopology& topology,
  const FeatureSet& features)
{
  std::vector<std::string> problems;
  for (size_t c = 0; c < topology.Cells.size(); ++c)
  {
    const CellTopology& cell = topology.Cells[c];
    std::ostringstream s;
    s << "cell " << c << " (" << features.describe(static_cast<int>(c)) << ") ";
    if (cell.VertexCount == 0)
    {
      s << "is empty: the segment is a single edge between the ends of other features";
      problems.push_back(s.str());
    }
    else if (!cell.isDisk())
    {
      s << "is not a disk: " << cell.ComponentCount << " component(s), Euler characteristic "
        << cell.EulerCharacteristic;
      problems.push_back(s.str());
    }
  }
  for (size_t j = 0; j < topology.Junctions.size(); ++j)
  {
    const Junction& junction = topology.Junctions[j];
    if (junction.Labels.size() != 3)
    {
      std::ostringstream s;
      s << "junction " << j << " (" << junction.Faces.size() << " triangles, first "
        << junction.Faces[0] << ") touches " << junction.Labels.size() << " cells:";
      for (int label : junction.Labels)
      {
        s << ' ' << label;
      }
      problems.push_back(s.str());
    }
  }
  for (const Interface& i : topology.Interfaces)
  {
    if (i.PieceCount > 1)
    {
      std::ostringstream s;
      s << "cells " << i.CellA << " and " << i.CellB << " meet along " << i.PieceCount
        << " separate interfaces";
      problems.push_back(s.str());
    }
  }
  return problems;
}

} // namespace

void addDecompositionFieldData(vtkFieldData* fd,
  const DecompositionTopology& topology,
  const FeatureSet& features,
  const std::string& prefix)
{
  const auto named = [&prefix](const char* name) { return prefix + name; };
  fd->AddArray(intValue(named("FeatureCount").c_str(), features.size()));
  vtkNew<vtkStringArray> names;
  names->SetName(named("FeatureNames").c_str());
  for (int i = 0; i < features.size(); ++i)
  {
    names->InsertNextValue(features.describe(i));
  }
  fd->AddArray(names);
  vtkNew<vtkStringArray> notes;
  notes->SetName(named("FeatureNotes").c_str());
  for (const std::string& note : features.Notes)
  {
    notes->InsertNextValue(note);
  }
  fd->AddArray(notes);

  std::vector<int> vertexCount, componentCount, euler, disk, junctionCells;
  for (const CellTopology& cell : topology.Cells)
  {
    vertexCount.push_back(cell.VertexCount);
    componentCount.push_back(cell.ComponentCount);
    euler.push_back(cell.EulerCharacteristic);
    disk.push_back(cell.isDisk() ? 1 : 0);
  }
  for (const Junction& junction : topology.Junctions)
  {
    junctionCells.push_back(static_cast<int>(junction.Labels.size()));
  }
  fd->AddArray(intArray(named("CellVertexCount").c_str(), vertexCount));
  fd->AddArray(intArray(named("CellComponentCount").c_str(), componentCount));
  fd->AddArray(intArray(named("CellEulerCharacteristic").c_str(), euler));
  fd->AddArray(intArray(named("CellIsDisk").c_str(), disk));
  fd->AddArray(intArray(named("JunctionCellCount").c_str(), junctionCells));

  vtkNew<vtkIntArray> repeated;
  repeated->SetName(named("RepeatedInterfaces").c_str());
  repeated->SetNumberOfComponents(2);
  for (const Interface& i : topology.Interfaces)
  {
    if (i.PieceCount > 1)
    {
      const int pair[2] = { i.CellA, i.CellB };
      repeated->InsertNextTypedTuple(pair);
    }
  }
  fd->AddArray(repeated);
  fd->AddArray(intValue(named("NonDiskCellCount").c_str(), topology.nonDiskCellCount()));
  fd->AddArray(
    intValue(named("NonTriangularJunctionCount").c_str(), topology.nonTriangularJunctionCount()));
  fd->AddArray(
    intValue(named("RepeatedInterfaceCount").c_str(), topology.repeatedInterfaceCount()));
  fd->AddArray(
    intValue(named("ClosedBallProperty").c_str(), topology.closedBallProperty() ? 1 : 0));

  vtkNew<vtkStringArray> problems;
  problems->SetName(named("TopologyProblems").c_str());
  for (const std::string& p : describeProblems(topology, features))
  {
    problems->InsertNextValue(p);
  }
  fd->AddArray(problems);
}

} // namespace tqm
