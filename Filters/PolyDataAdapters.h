// PolyDataAdapters: conversions between vtkPolyData and the core's plain types, shared by the
// filters.
#ifndef PolyDataAdapters_h
#define PolyDataAdapters_h

#include "FeatureSet.h"
#include "SurfaceMesh.h"

#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class vtkCellArray;
class vtkPoints;
class vtkPolyData;

namespace tqm
{

/// What triangulatedSurface did to the input's cells.
struct TriangulatedCells
{
  vtkIdType Split = 0;   ///< polygons of more than three corners, and strips, split into triangles
  vtkIdType Dropped = 0; ///< polygons left out: fewer than three distinct corners, so no area

  /// The line saying what was left out (for a warning or the tool's output); empty when nothing.
  std::string droppedNote() const;
};

/// The surface as triangles: `input` itself when it has no strip, no polygon of more than three
/// corners and none using a point twice in a row, else a copy with those split (each polygon by
/// vtkPolygon::Triangulate, each strip into its triangles less the repeated-point ones strips turn
/// with) and, of each polygon, the corners that repeat the one before taken out: (a, b, b, c) is
/// the triangle (a, b, c), and (a, a, b), a triangle of a welded sliver, has no area and is left
/// out. The points, their ids and every point, cell and field array stay (a triangle takes its
/// cell's values), so features given by vertex id still hold; triangles are numbered in the order
/// of their cells. Vertex and line cells, and polygons of fewer than three corners, leave `input`
/// as it is for surfaceMeshFromPolyData to reject. Fails naming the first polygon that cannot be
/// split (it crosses itself, say).
/// @param[out] surface  the triangles (`input` itself when nothing changed)
/// @param[out] cells  how many cells were split and left out
Status triangulatedSurface(vtkPolyData* input,
  vtkSmartPointer<vtkPolyData>& surface,
  TriangulatedCells& cells);

/// Builds a SurfaceMesh from a triangle-only polydata (see triangulatedSurface), point ids kept.
/// Fails on any vertex, line, strip or non-triangle polygon cell, naming the first, and on every
/// SurfaceMesh::build() failure.
Status surfaceMeshFromPolyData(vtkPolyData* input, SurfaceMesh& mesh);

/// Reads features from a polydata: every point of a vertex cell is a site, every line or polyline
/// cell a curve (its points in order). A point with a non-negative value in the point-data array
/// "MeshVertexId" names that mesh vertex; every other point is snapped to the nearest corner of the
/// closest triangle and must lie within `tolerance` times the bounding-box diagonal of the surface.
/// @param[in] features  the feature polydata
/// @param[in] surface  the mesh polydata that `mesh` was built from
/// @param[in] mesh  the mesh
/// @param[in] tolerance  relative to the bounding-box diagonal
/// @param[out] input  sites and curve control points as vertex ids
Status featureInputFromPolyData(vtkPolyData* features,
  vtkPolyData* surface,
  const SurfaceMesh& mesh,
  double tolerance,
  FeatureInput& input);

/// A named int array holding `values` (one component).
vtkSmartPointer<vtkIntArray> intArray(const char* name, const std::vector<int>& values);

/// A named double array holding `values` (one component).
vtkSmartPointer<vtkDoubleArray> doubleArray(const char* name, const std::vector<double>& values);

/// A named one-value int array, for field data.
vtkSmartPointer<vtkIntArray> intValue(const char* name, int value);

/// A named one-value double array, for field data.
vtkSmartPointer<vtkDoubleArray> doubleValue(const char* name, double value);

/// Both inputs of a meshing filter: the surface (surfaceMeshFromPolyData) and the user's features
/// (featureInputFromPolyData). Messages about the features start with "invalid features: ".
Status meshAndFeaturesFromPolyData(vtkPolyData* surface,
  vtkPolyData* features,
  double tolerance,
  SurfaceMesh& mesh,
  FeatureInput& input);

/// Fails unless `array` (named in the message as `what`, e.g. "input 0's point data FeatureCurve")
/// has a value for each of `count` elements (`elements`: "points", "cells"): arrays a user built
/// by hand are read by element id.
Status checkValueCount(vtkDataArray* array,
  vtkIdType count,
  const std::string& what,
  const char* elements);

/// The points and quads of a quad mesh; fails naming the first cell that is not a quad.
Status quadMeshFromPolyData(vtkPolyData* polyData,
  std::vector<Eigen::Vector3d>& points,
  std::vector<std::array<int, 4>>& quads);

/// Double-precision vtkPoints holding `points`.
vtkSmartPointer<vtkPoints> pointsOf(const std::vector<Eigen::Vector3d>& points);

/// A cell array of the quads, in order.
vtkSmartPointer<vtkCellArray> quadCellsOf(const std::vector<std::array<int, 4>>& quads);

} // namespace tqm

#endif
