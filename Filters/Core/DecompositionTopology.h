// DecompositionTopology: is a vertex labelling a cell decomposition whose dual is a triangulation?
//
// From the labels alone (no geometry):
//  - cells: cell i is the subcomplex of the vertices labelled i (with the edges and faces they
//    span); it is a disk when it is connected and its Euler characteristic V - E + F is 1;
//  - junctions: faces whose corners carry 3 or more labels, grouped into clusters of faces
//    sharing edges; a junction is dual to a base triangle only when it carries exactly 3 labels;
//  - interfaces: for each pair of labels, the edges joining the two, grouped into pieces of edges
//    sharing a face; two cells may meet along at most one piece.
// The dual is a triangulation homeomorphic to the surface only when all three hold (the closed-ball
// property); stage 2 repairs the decomposition where it does not.
#ifndef tqm_DecompositionTopology_h
#define tqm_DecompositionTopology_h

#include "SurfaceMesh.h"

#include <vector>

namespace tqm
{

struct CellTopology
{
  int VertexCount = 0;
  int ComponentCount = 0;
  int EulerCharacteristic = 0;
  bool isDisk() const { return this->ComponentCount == 1 && this->EulerCharacteristic == 1; }
};

struct Junction
{
  std::vector<int> Faces;  ///< increasing
  std::vector<int> Labels; ///< the distinct labels on their corners, increasing
};

struct Interface
{
  int CellA = 0, CellB = 0; ///< CellA < CellB
  int EdgeCount = 0;
  int PieceCount = 0;
  /// When the cells meet more than once: the edges of the piece with fewest edges (where a new
  /// site separates them most cheaply), increasing.
  std::vector<int> SmallestPiece;
};

struct DecompositionTopology
{
  std::vector<CellTopology> Cells;   ///< one per label
  std::vector<int> FaceLabelCount;   ///< #F: distinct labels on the face's corners (1, 2 or 3)
  std::vector<int> FaceJunction;     ///< #F: the junction the face belongs to, or -1
  std::vector<Junction> Junctions;   ///< ordered by smallest face
  std::vector<Interface> Interfaces; ///< every pair of cells that meet, ordered by (CellA, CellB)

  int nonDiskCellCount() const;
  int nonTriangularJunctionCount() const;
  int repeatedInterfaceCount() const;
  /// True when every cell is a disk, every junction carries 3 labels and no two cells meet twice.
  bool closedBallProperty() const
  {
    return this->nonDiskCellCount() == 0 && this->nonTriangularJunctionCount() == 0 &&
      this->repeatedInterfaceCount() == 0;
  }
};

/// Analyses a labelling.
/// @param[in] mesh  the surface
/// @param[in] labels  #V labels in [0, cellCount)
/// @param[in] cellCount  number of labels
/// @param[out] topology  the report
void decompositionTopology(const SurfaceMesh& mesh,
  const std::vector<int>& labels,
  int cellCount,
  DecompositionTopology& topology);

} // namespace tqm

#endif
