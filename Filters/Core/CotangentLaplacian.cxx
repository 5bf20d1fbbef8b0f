#include "CotangentLaplacian.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace tqm
{

void cotangentLaplacian(const SurfaceMesh& mesh,
  const CotangentLaplacianOptions& options,
  Eigen::SparseMatrix<double>& L,
  CotangentLaplacianReport& report)
{
  const Eigen::MatrixX3d& V = mesh.positions();
  const Eigen::MatrixX3i& F = mesh.faces();
  std::vector<double> weight(mesh.edgeCount(), 0.0);
  std::vector<char> supported(mesh.edgeCount(), 0);
  report.DegenerateFaces.clear();

  for (int f = 0; f < mesh.faceCount(); ++f)
  {
    const Eigen::Vector3d p[3] = { V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2)) };
    const double twiceArea = (p[1] - p[0]).cross(p[2] - p[0]).norm();
    const double longest = std::max(
      { (p[1] - p[0]).squaredNorm(), (p[2] - p[1]).squaredNorm(), (p[0] - p[2]).squaredNorm() });
    if (!(twiceArea > options.DegenerateFaceTolerance * 2.0 * longest))
    {
      report.DegenerateFaces.push_back(f);
      continue;
    }
    // The edge at corner c joins corners c and c+1; its opposite angle is at corner c+2.
    for (int c = 0; c < 3; ++c)
    {
      const Eigen::Vector3d u = p[c] - p[(c + 2) % 3];
      const Eigen::Vector3d w = p[(c + 1) % 3] - p[(c + 2) % 3];
      const int e = mesh.faceEdge(f, c);
      weight[e] += 0.5 * u.dot(w) / twiceArea; // cot = (u.w) / |u x w|
      supported[e] = 1;
    }
  }

  double sum = 0.0;
  int count = 0;
  for (int e = 0; e < mesh.edgeCount(); ++e)
  {
    if (options.ClampNegativeWeights && weight[e] < 0.0)
    {
      weight[e] = 0.0;
    }
    if (supported[e])
    {
      sum += std::abs(weight[e]);
      ++count;
    }
  }
  const double floor = 1e-8 * (count > 0 && sum > 0.0 ? sum / count : 1.0);

  // Column v holds v's sorted neighbours and v itself: the pattern is the mesh's adjacency, so the
  // compressed storage is filled directly, in order (setFromTriplets would sort it again).
  const int nv = mesh.vertexCount();
  L.resize(nv, nv);
  L.resizeNonZeros(2 * mesh.edgeCount() + nv);
  int* outer = L.outerIndexPtr();
  int* inner = L.innerIndexPtr();
  double* value = L.valuePtr();
  int k = 0;
  for (int v = 0; v < nv; ++v)
  {
    outer[v] = k;
    const int count = static_cast<int>(mesh.neighborsEnd(v) - mesh.neighborsBegin(v));
    int diagonal = -1;
    double sum = 0.0;
    for (int i = 0; i < count; ++i)
    {
      const int n = mesh.neighborsBegin(v)[i];
      if (diagonal < 0 && n > v)
      {
        diagonal = k++;
      }
      const int e = mesh.neighborEdge(v, i);
      const double w = supported[e] ? weight[e] : floor;
      inner[k] = n;
      value[k++] = -w;
      sum += w;
    }
    if (diagonal < 0)
    {
      diagonal = k++;
    }
    inner[diagonal] = v;
    value[diagonal] = sum;
  }
  outer[nv] = k;
}

} // namespace tqm
