#include "CoarseToFineFallback.h"

#include "vtkQuadMeshSmoothing.h"
#include "vtkQuadTemplateArrangement.h"

#include <vtkPolyData.h>

namespace tqm
{

SplitFallback layWholeIfSplitFellShort(bool chosenSplit,
  int resolution,
  vtkQuadTemplateArrangement* quads,
  vtkQuadMeshSmoothing* smoothing,
  const std::function<bool(vtkAlgorithm*)>& run,
  vtkPolyData* result)
{
  result->ShallowCopy(smoothing->GetOutput());
  if (!chosenSplit || !vtkQuadMeshSmoothing::SplitFellShort(result))
  {
    return SplitFallback::NotNeeded;
  }
  result->DeepCopy(smoothing->GetOutput()); // the next run rewrites the filter's output
  quads->SetResolution(resolution);
  smoothing->SetCoarseToFineSplit(1);
  if (!run(quads) || !run(smoothing))
  {
    return SplitFallback::Failed;
  }
  if (!vtkQuadMeshSmoothing::WholeIsBetter(result, smoothing->GetOutput()))
  {
    return SplitFallback::SplitKept;
  }
  result->ShallowCopy(smoothing->GetOutput());
  return SplitFallback::WholeKept;
}

} // namespace tqm
