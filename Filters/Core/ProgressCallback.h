// ProgressCallback: how long-running algorithms report progress to their caller (a VTK filter's
// UpdateProgress, the CLI's bar) and learn that it wants them to stop.
#ifndef tqm_ProgressCallback_h
#define tqm_ProgressCallback_h

#include <functional>

namespace tqm
{

/// Progress in [0, 1]; return false to abort.
using ProgressCallback = std::function<bool(double)>;

} // namespace tqm

#endif
