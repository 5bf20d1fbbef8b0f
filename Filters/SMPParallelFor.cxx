#include "SMPParallelFor.h"

#include <vtkSMPTools.h>
#include <vtkVersionMacros.h>

#include <cstdlib>
#include <string>
#include <thread>

// vtkSMPTools::LocalScope, and backends chosen at run time, came with VTK 9.2 (Debian's VTK 9.1
// has TBB as its only backend: its loops are parallel as they are).
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 0) && defined(VTK_SMP_ENABLE_STDTHREAD) &&       \
  VTK_SMP_ENABLE_STDTHREAD
#define TQM_HAVE_SMP_LOCAL_SCOPE 1
#endif

namespace tqm
{

namespace
{
/// A vtkSMPTools::For over [0, count) in ranges of `grain`, calling work on each.
void smpFor(int count, int grain, const RangeWork& work)
{
  vtkSMPTools::For(0,
    count,
    grain,
    [&work](vtkIdType begin, vtkIdType end)
    { work(static_cast<int>(begin), static_cast<int>(end)); });
}

#ifdef TQM_HAVE_SMP_LOCAL_SCOPE
/// The executor running the loops on `backend` with `threads` threads (0: every core).
ParallelExecutor scoped(int threads, const std::string& backend)
{
  return [threads, backend](int count, int grain, const RangeWork& work)
  {
    vtkSMPTools::LocalScope(
      vtkSMPTools::Config{ threads, backend, false }, [&]() { smpFor(count, grain, work); });
  };
}
#endif
} // namespace

bool sequentialBackendByDefault()
{
#if defined(VTK_SMP_ENABLE_STDTHREAD) && VTK_SMP_ENABLE_STDTHREAD
  const char* chosen = std::getenv("VTK_SMP_BACKEND_IN_USE");
  return (!chosen || !*chosen) && std::string(vtkSMPTools::GetBackend()) == "Sequential";
#else
  return false;
#endif
}

ParallelExecutor smpParallelFor(int threads)
{
  if (threads == 1)
  {
    return {};
  }
#ifdef TQM_HAVE_SMP_LOCAL_SCOPE
  if (sequentialBackendByDefault())
  {
    const int cores = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
    return cores > 1 ? scoped(threads, "STDThread") : ParallelExecutor();
  }
  if (threads > 1)
  {
    return std::string(vtkSMPTools::GetBackend()) == "Sequential"
      ? ParallelExecutor()
      : scoped(threads, vtkSMPTools::GetBackend());
  }
#endif
  if (vtkSMPTools::GetEstimatedNumberOfThreads() <= 1)
  {
    return {};
  }
  return smpFor;
}

} // namespace tqm
