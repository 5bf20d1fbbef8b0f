#include "LinearSubdivision.h"

namespace tqm
{

Status linearSubdivision(const SurfaceMesh& mesh, SurfaceMesh& refined)
{
  const int nv = mesh.vertexCount();
  Eigen::MatrixX3d V(nv + mesh.edgeCount(), 3);
  V.topRows(nv) = mesh.positions();
  for (int e = 0; e < mesh.edgeCount(); ++e)
  {
    const auto& ev = mesh.edgeVertices(e);
    V.row(nv + e) = 0.5 * (mesh.positions().row(ev[0]) + mesh.positions().row(ev[1]));
  }
  Eigen::MatrixX3i F(4 * mesh.faceCount(), 3);
  for (int f = 0; f < mesh.faceCount(); ++f)
  {
    // Corner c, and the midpoints of the edges at corners c (c to c+1) and c+2 (c+2 to c).
    const int m[3] = {
      nv + mesh.faceEdge(f, 0), nv + mesh.faceEdge(f, 1), nv + mesh.faceEdge(f, 2)
    };
    for (int c = 0; c < 3; ++c)
    {
      F.row(4 * f + c) << mesh.faces()(f, c), m[c], m[(c + 2) % 3];
    }
    F.row(4 * f + 3) << m[0], m[1], m[2];
  }
  return SurfaceMesh::build(V, F, refined);
}

} // namespace tqm
