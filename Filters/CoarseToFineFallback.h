// CoarseToFineFallback: what vtkTemplateQuadRemesher and tqmesh do when a coarse-to-fine split
// they chose falls short (vtkQuadMeshSmoothing::SplitFellShort): the templates laid at the full
// resolution and smoothed whole, and the better of the two kept (WholeIsBetter).
#ifndef tqm_CoarseToFineFallback_h
#define tqm_CoarseToFineFallback_h

#include <functional>

class vtkAlgorithm;
class vtkPolyData;
class vtkQuadMeshSmoothing;
class vtkQuadTemplateArrangement;

namespace tqm
{

enum class SplitFallback
{
  NotNeeded, ///< no split chosen, or it did not fall short
  SplitKept, ///< laid whole, no better
  WholeKept,
  Failed, ///< a stage failed (`run` said so)
};

/// `result` receives the smoothing's output, or, where a split chosen for it (`chosenSplit`)
/// fell short, the better of it and of the templates laid at `resolution` and smoothed whole;
/// `run` updates one stage (quads or smoothing) and says whether it succeeded.
SplitFallback layWholeIfSplitFellShort(bool chosenSplit,
  int resolution,
  vtkQuadTemplateArrangement* quads,
  vtkQuadMeshSmoothing* smoothing,
  const std::function<bool(vtkAlgorithm*)>& run,
  vtkPolyData* result);

} // namespace tqm

#endif
