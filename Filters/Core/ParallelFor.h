// ParallelFor: how the geometry runs a loop whose iterations are independent, without knowing the
// threads that run it.
//
// The algorithms here stay free of VTK; the VTK filters hand them an executor built on
// vtkSMPTools (SMPParallelFor), so the threads are those the application chose for VTK. Every
// loop run this way writes only its own iterations' slots and reads nothing another iteration
// writes, and any sum is taken afterwards in index order: the results are the same, bit for bit,
// whatever the executor, the number of threads or how it splits the range.
#ifndef tqm_ParallelFor_h
#define tqm_ParallelFor_h

#include <functional>

namespace tqm
{

/// The body of a loop over [begin, end).
using RangeWork = std::function<void(int begin, int end)>;

/// Runs work over [0, count) in ranges of about `grain` iterations, possibly at once and in any
/// order, and returns when all are done. Empty: serially.
using ParallelExecutor = std::function<void(int count, int grain, const RangeWork& work)>;

/// Runs work over [0, count) with `executor`, or serially when it is empty or the range holds
/// fewer than two ranges of `grain` (starting threads would cost more than they save).
inline void parallelFor(const ParallelExecutor& executor,
  int count,
  int grain,
  const RangeWork& work)
{
  if (count <= 0)
  {
    return;
  }
  if (executor && count >= 2 * grain)
  {
    executor(count, grain, work);
  }
  else
  {
    work(0, count);
  }
}

} // namespace tqm

#endif
