// Statistics: what `tqmesh --stats` reports (JSON) and what it prints at the end of a run.
#ifndef tqmesh_Statistics_h
#define tqmesh_Statistics_h

#include <string>
#include <utility>
#include <vector>

#include <vtk_jsoncpp.h>

class vtkPolyData;

namespace tqmesh
{

class Statistics
{
public:
  /// Input size: vertices, triangles, Euler characteristic; feature sites and curves as given.
  void setInput(vtkPolyData* mesh, vtkPolyData* features);
  /// Stage 1: feature count and the topology report from the field data of
  /// vtkHarmonicCellDecomposition, or of vtkBaseTriangulation with the prefix "Initial" (its
  /// report of the user's decomposition).
  void setDecomposition(vtkPolyData* decomposition, const std::string& prefix = std::string());
  /// Stage 1's solver timings.
  void setHarmonicTimings(double laplacian, double factorization, double solves);
  /// Stage 2's phases ("baseSeconds"), summed over its rounds.
  void setBaseTimings(double harmonic, double triangulation, double insertion, double layout);
  /// Stage 2: counts of T, its Euler characteristic, the inserted sites and rounds, and the size
  /// of the patch layout (vtkBaseTriangulation's two outputs).
  void setBaseTriangulation(vtkPolyData* triangulation, vtkPolyData* patches);
  /// Stage 3: pairs, singular templates, quads, points, extraordinary vertices
  /// (vtkQuadTemplateArrangement); after stage 4 also its coarse-to-fine split and collapsed folds.
  void setQuadMesh(vtkPolyData* quads);
  /// The final mesh's quality (vtkQuadMeshQuality's field data).
  void setQuality(vtkPolyData* measured);
  void addStageTime(const std::string& stage, double seconds);

  std::string toJSON() const;
  /// A few lines for the terminal: sizes, topology verdict, stage times.
  std::string summary() const;

private:
  Json::Value Root{ Json::objectValue };
  std::vector<std::pair<std::string, double>> Times;
};

} // namespace tqmesh

#endif
