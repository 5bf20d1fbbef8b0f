// SMPParallelFor: the core's loops of independent iterations (ParallelFor) run by vtkSMPTools, on
// the backend and with the threads the application chose for VTK.
#ifndef SMPParallelFor_h
#define SMPParallelFor_h

#include "ParallelFor.h"

namespace tqm
{

/// An executor running its ranges through vtkSMPTools::For; empty (serial) when vtkSMPTools has a
/// single thread, as with its sequential backend.
ParallelExecutor smpParallelFor();

} // namespace tqm

#endif
