#include "SMPParallelFor.h"

#include <vtkSMPTools.h>

namespace tqm
{

ParallelExecutor smpParallelFor()
{
  if (vtkSMPTools::GetEstimatedNumberOfThreads() <= 1)
  {
    return {};
  }
  return [](int count, int grain, const RangeWork& work)
  {
    vtkSMPTools::For(0,
      count,
      grain,
      [&work](vtkIdType begin, vtkIdType end)
      { work(static_cast<int>(begin), static_cast<int>(end)); });
  };
}

} // namespace tqm
