// ChebyshevCenter: the point deepest inside a set of half-planes, by exhaustive search of the
// vertices of the linear program "maximize t subject to n.x + c >= t" (its optimum is where three
// constraints are tight). Meant for the dozen or so constraints around one mesh point; the cost
// grows with the fourth power of their number.
#ifndef tqm_ChebyshevCenter_h
#define tqm_ChebyshevCenter_h

#include <Eigen/Core>

#include <vector>

namespace tqm
{

/// The half-plane Normal . x + Offset >= 0; Normal of unit length (which makes the value a
/// distance, and which chebyshevCenter's test for three constraints meeting in a point assumes).
struct HalfPlane
{
  Eigen::Vector2d Normal;
  double Offset = 0.0;
};

/// The point maximizing the smallest Normal . x + Offset: the centre of the largest circle inside
/// the half-planes when they bound a polygon, else the point violating them least. `depth`
/// receives that smallest value (negative when the half-planes have no common point). The problem
/// must be bounded (add a box around the region of interest). False when no three constraints
/// meet in a point.
bool chebyshevCenter(const std::vector<HalfPlane>& halfPlanes,
  Eigen::Vector2d& center,
  double& depth);

} // namespace tqm

#endif
