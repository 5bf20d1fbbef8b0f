// DecompositionFieldData: the report of a harmonic cell decomposition as field data, shared by
// stage 1 (its own decomposition) and stage 2 (the user's first decomposition, before any site
// was inserted, under names starting with "Initial").
#ifndef DecompositionFieldData_h
#define DecompositionFieldData_h

#include "DecompositionTopology.h"
#include "FeatureSet.h"

#include <string>

class vtkFieldData;

namespace tqm
{

/// Adds, each name preceded by `prefix`: FeatureCount, FeatureNames, FeatureNotes; per cell
/// CellVertexCount, CellComponentCount, CellEulerCharacteristic, CellIsDisk; per junction
/// JunctionCellCount; RepeatedInterfaces (pairs of cells); NonDiskCellCount,
/// NonTriangularJunctionCount, RepeatedInterfaceCount, ClosedBallProperty; and TopologyProblems,
/// one sentence per obstacle to taking the dual as a base triangulation.
void addDecompositionFieldData(vtkFieldData* fd,
  const DecompositionTopology& topology,
  const FeatureSet& features,
  const std::string& prefix = std::string());

} // namespace tqm

#endif
