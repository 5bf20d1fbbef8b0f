// SMPParallelFor: the core's loops of independent iterations (ParallelFor) run by vtkSMPTools.
//
// With a filter's NumberOfThreads at 0 they take the backend and the threads the application chose
// for VTK, but where that is VTK's sequential backend by default (ParaView 5.11's VTK) and the
// environment chose none (VTK_SMP_BACKEND_IN_USE), std::thread's backend on every core, for the
// loops' time only (vtkSMPTools::LocalScope): ParaView and pvpython users get the cores without
// starting ParaView with that variable, and the rest of the application's VTK keeps its backend.
// 1 runs them serially; N > 1 on N threads of a parallel backend. The results are the same for
// every choice (see ParallelFor.h).
#ifndef SMPParallelFor_h
#define SMPParallelFor_h

#include "ParallelFor.h"

namespace tqm
{

/// Whether vtkSMPTools runs on its sequential backend only because that is VTK's default (as in
/// ParaView 5.11's VTK): VTK_SMP_BACKEND_IN_USE chose none. False where VTK has no backend to
/// choose at run time.
bool sequentialBackendByDefault();

/// An executor running its ranges through vtkSMPTools::For as above, for `threads` threads (0:
/// see above); empty (serial) where that comes to a single thread.
ParallelExecutor smpParallelFor(int threads = 0);

} // namespace tqm

#endif
