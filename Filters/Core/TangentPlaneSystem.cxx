#include "TangentPlaneSystem.h"

#include "TangentFrame.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

namespace tqm
{

TangentPlaneSystem::TangentPlaneSystem(const std::vector<std::vector<int>>& neighbors,
  const std::vector<std::array<int, 4>>& quads,
  const std::vector<int>& unknown,
  int unknowns)
  : Neighbors(neighbors)
  , Quads(quads)
  , Unknown(unknown)
  , Unknowns(unknowns)
  , EdgeSlot(neighbors.size())
  , QuadSlot(quads.size())
{
  // Per unknown, the unknowns it is coupled with (itself, its neighbours, its quads' other
  // corners), sorted: the rows of its two columns, two per partner.
  std::vector<std::vector<int>> partners(unknowns);
  for (size_t v = 0; v < neighbors.size(); ++v)
  {
    if (unknown[v] >= 0)
    {
      partners[unknown[v]].push_back(unknown[v]);
      for (int u : neighbors[v])
      {
        if (unknown[u] >= 0)
        {
          partners[unknown[v]].push_back(unknown[u]);
        }
      }
    }
  }
  for (const auto& quad : quads)
  {
    for (int a : quad)
    {
      for (int b : quad)
      {
        if (unknown[a] >= 0 && unknown[b] >= 0)
        {
          partners[unknown[a]].push_back(unknown[b]);
        }
      }
    }
  }
  this->SlotStart.assign(unknowns + 1, 0);
  for (int j = 0; j < unknowns; ++j)
  {
    auto& list = partners[j];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    this->SlotStart[j + 1] = this->SlotStart[j] + static_cast<int>(list.size());
    this->Partner.insert(this->Partner.end(), list.begin(), list.end());
  }
  this->DiagonalSlot.resize(unknowns);
  for (int j = 0; j < unknowns; ++j)
  {
    this->DiagonalSlot[j] = this->slotOf(j, j);
  }
  for (size_t v = 0; v < neighbors.size(); ++v)
  {
    for (int u : neighbors[v])
    {
      this->EdgeSlot[v].push_back(
        unknown[v] >= 0 && unknown[u] >= 0 ? this->slotOf(unknown[v], unknown[u]) : -1);
    }
  }
  for (size_t q = 0; q < quads.size(); ++q)
  {
    for (int c = 0; c < 4; ++c)
    {
      for (int d = 0; d < 4; ++d)
      {
        const int a = unknown[quads[q][c]], b = unknown[quads[q][d]];
        this->QuadSlot[q][4 * c + d] = a >= 0 && b >= 0 ? this->slotOf(a, b) : -1;
      }
    }
  }
}

bool TangentPlaneSystem::solve(const std::vector<Eigen::Vector3d>& points,
  const std::vector<Eigen::Vector3d>& pointNormal,
  const RectangleShapes& rectangles,
  double w,
  double tolerance,
  std::vector<Eigen::Vector3d>& target,
  const ParallelExecutor& parallel)
{
  const int n = static_cast<int>(points.size());
  std::vector<Eigen::Matrix<double, 3, 2>> frame(this->Unknowns);
  for (int v = 0; v < n; ++v)
  {
    if (this->Unknown[v] >= 0)
    {
      frame[this->Unknown[v]] = tangentFrame(pointNormal[v]);
    }
  }
  // The scalar weights and the right-hand side: the edges'...
  std::vector<double> weight(this->Partner.size(), 0.0);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(2 * this->Unknowns);
  for (int v = 0; v < n; ++v)
  {
    const int i = this->Unknown[v];
    if (i < 0)
    {
      continue;
    }
    // A small pull to the current place keeps the system definite where no held point is near.
    double diagonal = 1e-9;
    for (size_t k = 0; k < this->Neighbors[v].size(); ++k)
    {
      const int u = this->Neighbors[v][k];
      diagonal += 1.0 - w;
      b.segment<2>(2 * i) -= (1.0 - w) * frame[i].transpose() * (points[v] - points[u]);
      if (this->EdgeSlot[v][k] >= 0)
      {
        weight[this->EdgeSlot[v][k]] -= 1.0 - w;
      }
    }
    weight[this->DiagonalSlot[i]] += diagonal;
  }
  // ... and the fitted quads': their corners less their centroid against the rectangle's
  // corners less theirs; the centring is a projection, so the normal matrix is I - 1/4.
  for (size_t q = 0; w > 0.0 && q < this->Quads.size(); ++q)
  {
    if (!rectangles.Fitted[q])
    {
      continue;
    }
    const auto& quad = this->Quads[q];
    const double wq = w * (rectangles.Weight.empty() ? 1.0 : rectangles.Weight[q]);
    const Eigen::Vector3d centroid = quadCentroid(points, quad);
    for (int c = 0; c < 4; ++c)
    {
      const int i = this->Unknown[quad[c]];
      if (i < 0)
      {
        continue;
      }
      b.segment<2>(2 * i) -=
        wq * frame[i].transpose() * (points[quad[c]] - centroid - rectangles.Offsets[q][c]);
      for (int d = 0; d < 4; ++d)
      {
        if (this->QuadSlot[q][4 * c + d] >= 0)
        {
          weight[this->QuadSlot[q][4 * c + d]] += wq * ((c == d ? 1.0 : 0.0) - 0.25);
        }
      }
    }
  }
  Eigen::VectorXd x;
  if (!this->conjugateGradients(frame, weight, b, tolerance, x, parallel))
  {
    return false;
  }
  target = points;
  for (int v = 0; v < n; ++v)
  {
    if (this->Unknown[v] >= 0)
    {
      target[v] += frame[this->Unknown[v]] * x.segment<2>(2 * this->Unknown[v]);
    }
  }
  return true;
}

bool TangentPlaneSystem::conjugateGradients(const std::vector<Eigen::Matrix<double, 3, 2>>& frame,
  const std::vector<double>& weight,
  const Eigen::VectorXd& b,
  double tolerance,
  Eigen::VectorXd& x,
  const ParallelExecutor& parallel) const
{
  // The matrix is F^T (W kron I_3) F, W the scalar weights by slot and F the block diagonal of
  // the frames: applied as such, it reads the scalar weights once, not 2 x 2 blocks (four times
  // the memory traffic). Its diagonal is W's, the frames being orthonormal: the Jacobi
  // preconditioner.
  //
  // The vectors are swept in blocks of unknowns, one pass per step of an iteration; each block's
  // share of a dot product is summed on its own, and the shares in block order, so the sums are
  // the same whatever runs the blocks (Parallel, from 16 blocks, about 31K unknowns, on).
  const int m = this->Unknowns;
  constexpr int Block = 2048, ParallelBlocks = 8;
  const int blockCount = (m + Block - 1) / Block;
  const auto eachBlock = [&](const std::function<void(int k, int begin, int end)>& step)
  {
    parallelFor(parallel,
      blockCount,
      ParallelBlocks,
      [&](int first, int last)
      {
        for (int k = first; k < last; ++k)
        {
          step(k, k * Block, std::min(m, (k + 1) * Block));
        }
      });
  };
  std::vector<double> share(blockCount), squares(blockCount);
  const auto sum = [](const std::vector<double>& parts)
  { return std::accumulate(parts.begin(), parts.end(), 0.0); };
  std::vector<double> inverseDiagonal(m);
  for (int i = 0; i < m; ++i)
  {
    inverseDiagonal[i] = 1.0 / weight[this->DiagonalSlot[i]];
  }
  x.setZero(2 * m);
  Eigen::VectorXd r = b, p = Eigen::VectorXd::Zero(2 * m), q(2 * m);
  std::vector<Eigen::Vector3d> lifted(m); // F p
  // r's norm and its preconditioned one (r^T D^-1 r).
  const auto measureResidual = [&](int k, int begin, int end)
  {
    double rz = 0.0, rr = 0.0;
    for (int i = begin; i < end; ++i)
    {
      const double squared = r.segment<2>(2 * i).squaredNorm();
      rz += inverseDiagonal[i] * squared;
      rr += squared;
    }
    share[k] = rz;
    squares[k] = rr;
  };
  eachBlock(measureResidual);
  double rz = sum(share), rr = sum(squares);
  const double threshold = tolerance * tolerance * rr;
  if (!(threshold > 0.0))
  {
    return std::isfinite(threshold);
  }
  double beta = 0.0;
  for (int iteration = 0; iteration < this->MaxIterations && rr > threshold; ++iteration)
  {
    // p = D^-1 r + beta p, lifted onto the surface by the frames; then q = A p and p^T q (W is
    // symmetric: row j holds j's slots).
    eachBlock(
      [&](int, int begin, int end)
      {
        for (int i = begin; i < end; ++i)
        {
          p.segment<2>(2 * i) =
            inverseDiagonal[i] * r.segment<2>(2 * i) + beta * p.segment<2>(2 * i);
          lifted[i] = frame[i] * p.segment<2>(2 * i);
        }
      });
    eachBlock(
      [&](int k, int begin, int end)
      {
        double pq = 0.0;
        for (int j = begin; j < end; ++j)
        {
          Eigen::Vector3d total = Eigen::Vector3d::Zero();
          for (int slot = this->SlotStart[j]; slot < this->SlotStart[j + 1]; ++slot)
          {
            total += weight[slot] * lifted[this->Partner[slot]];
          }
          q.segment<2>(2 * j) = frame[j].transpose() * total;
          pq += p.segment<2>(2 * j).dot(q.segment<2>(2 * j));
        }
        share[k] = pq;
      });
    const double alpha = rz / sum(share);
    if (!std::isfinite(alpha))
    {
      return false;
    }
    eachBlock(
      [&](int k, int begin, int end)
      {
        x.segment(2 * begin, 2 * (end - begin)) += alpha * p.segment(2 * begin, 2 * (end - begin));
        r.segment(2 * begin, 2 * (end - begin)) -= alpha * q.segment(2 * begin, 2 * (end - begin));
        measureResidual(k, begin, end);
      });
    const double next = sum(share);
    rr = sum(squares);
    beta = next / rz;
    rz = next;
  }
  return true;
}

int TangentPlaneSystem::slotOf(int a, int b) const
{
  const auto begin = this->Partner.begin() + this->SlotStart[a];
  const auto end = this->Partner.begin() + this->SlotStart[a + 1];
  return static_cast<int>(std::lower_bound(begin, end, b) - this->Partner.begin());
}

} // namespace tqm
