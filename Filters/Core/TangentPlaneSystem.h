// TangentPlaneSystem: the linear system of stage 4's solved sweeps. The free points move in their
// tangent planes (two unknowns each) to the minimum of
//   (1 - w) * sum over edges of |p_u - p_v|^2
//   + w * sum over the fitted quads of f_q sum over corners |p_c - centroid - offset_c|^2,
// the other points held: the first term evens the edges, the second pulls every quad toward a
// rectangle shape fitted to it (NearestRectangle) and carried with its centroid, f_q the quad's
// factor (RectangleShapes::Weight). The scalar weight
// between two points never changes (but for which quads are fitted); only the tangent frames do.
// So the pattern (per unknown, its partners: its slots), and which slot every edge's and every
// quad's weights go to, are found once; each solve fills in the weights and runs conjugate
// gradients on the matrix as frames times weights times frames, never assembled.
#ifndef tqm_TangentPlaneSystem_h
#define tqm_TangentPlaneSystem_h

#include "ParallelFor.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace tqm
{

/// The mean of a quad's corners.
inline Eigen::Vector3d quadCentroid(const std::vector<Eigen::Vector3d>& points,
  const std::array<int, 4>& quad)
{
  return (points[quad[0]] + points[quad[1]] + points[quad[2]] + points[quad[3]]) / 4.0;
}

/// Per quad, the shape it is pulled toward: its corners less their centroid, whether it has one,
/// and a factor on its pull (none: 1).
struct RectangleShapes
{
  std::vector<std::array<Eigen::Vector3d, 4>> Offsets;
  std::vector<char> Fitted;
  std::vector<double> Weight;
};

class TangentPlaneSystem
{
public:
  /// @param neighbors  per point, the points it shares an edge with (symmetric between unknowns)
  /// @param quads  the quads
  /// @param unknown  per point, its index among the moving points, or -1 when held
  /// @param unknowns  how many points move
  TangentPlaneSystem(const std::vector<std::vector<int>>& neighbors,
    const std::vector<std::array<int, 4>>& quads,
    const std::vector<int>& unknown,
    int unknowns);

  /// Where the minimum puts every point (the held ones where they are), each moving point in the
  /// plane through it normal to its unit `pointNormal`, for edge weight 1 - w and quad weight w,
  /// w in [0, 1], to a relative residual of `tolerance`. False when the solve fails. The matrix
  /// products run on `parallel` (the result does not depend on it).
  bool solve(const std::vector<Eigen::Vector3d>& points,
    const std::vector<Eigen::Vector3d>& pointNormal,
    const RectangleShapes& rectangles,
    double w,
    double tolerance,
    std::vector<Eigen::Vector3d>& target,
    const ParallelExecutor& parallel = {});

private:
  int slotOf(int a, int b) const;
  /// Preconditioned conjugate gradients on the system of the frames and the scalar weights (per
  /// slot), from x = 0 to a relative residual of `tolerance` (or MaxIterations); false when they
  /// break down.
  bool conjugateGradients(const std::vector<Eigen::Matrix<double, 3, 2>>& frame,
    const std::vector<double>& weight,
    const Eigen::VectorXd& b,
    double tolerance,
    Eigen::VectorXd& x,
    const ParallelExecutor& parallel) const;

  static constexpr int MaxIterations = 2000;

  const std::vector<std::vector<int>>& Neighbors;
  const std::vector<std::array<int, 4>>& Quads;
  const std::vector<int>& Unknown;
  const int Unknowns;
  std::vector<int> SlotStart, Partner;       ///< per unknown, its partners' unknowns (its slots)
  std::vector<int> DiagonalSlot;             ///< per unknown, its own slot
  std::vector<std::vector<int>> EdgeSlot;    ///< per point, per neighbour: the edge's slot, or -1
  std::vector<std::array<int, 16>> QuadSlot; ///< per quad, per corner pair: its slot, or -1
};

} // namespace tqm

#endif
