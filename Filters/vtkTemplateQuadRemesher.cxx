// vtkTemplateQuadRemesher: the stage filters chained, their errors and progress forwarded.
#include "vtkTemplateQuadRemesher.h"

#include "CoarseToFineFallback.h"
#include "PolyDataAdapters.h"
#include "QuadTemplates.h"
#include "SurfaceMesh.h"
#include "vtkBaseTriangulation.h"
#include "vtkQuadMeshSmoothing.h"
#include "vtkQuadTemplateArrangement.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <string>

vtkStandardNewMacro(vtkTemplateQuadRemesher);

namespace
{
/// Keeps the first error a stage reports.
void keepError(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* message = static_cast<std::string*>(clientData);
  if (message->empty() && callData)
  {
    // VTK's text is "ERROR: In file, line n\nclass (address): message": keep the message.
    const std::string text = static_cast<const char*>(callData);
    const size_t start = text.find("): ");
    *message = start == std::string::npos ? text : text.substr(start + 3);
    message->erase(message->find_last_not_of("\n") + 1);
  }
}

/// The part [Start, End] of the remesher's progress that one stage's progress fills.
struct ProgressSpan
{
  vtkAlgorithm* Owner;
  double Start, End;
};

void forwardProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  const auto* span = static_cast<const ProgressSpan*>(clientData);
  const double progress = *static_cast<const double*>(callData);
  span->Owner->UpdateProgress(span->Start + progress * (span->End - span->Start));
}
} // namespace

int vtkTemplateQuadRemesher::ExecuteStage(tqm::SurfaceMesh mesh,
  const tqm::FeatureInput&,
  vtkPolyData* input,
  vtkPolyData* output)
{
  // The stages build their own meshes from the input: this one (checked by the superclass) need
  // not stay beside them.
  const int inputVertices = mesh.vertexCount();
  mesh = tqm::SurfaceMesh();
  vtkPolyData* features = vtkPolyData::SafeDownCast(this->GetInputDataObject(1, 0));
  vtkNew<vtkPolyData> surface;
  surface->ShallowCopy(input);
  std::string error;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetCallback(keepError);
  onError->SetClientData(&error);
  ProgressSpan span{ this, 0.0, 0.0 };
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetCallback(forwardProgress);
  onProgress->SetClientData(&span);
  const auto run = [&](vtkAlgorithm* stage, double done)
  {
    span.Start = span.End;
    span.End = done;
    if (!stage->HasObserver(vtkCommand::ErrorEvent, onError)) // a fallback runs stages again
    {
      stage->AddObserver(vtkCommand::ErrorEvent, onError);
      stage->AddObserver(vtkCommand::ProgressEvent, onProgress);
    }
    if (stage->GetExecutive()->Update() == 1 && error.empty())
    {
      this->UpdateProgress(done);
      return true;
    }
    vtkErrorMacro(<< (error.empty() ? std::string("a stage failed") : error));
    return false;
  };

  vtkNew<vtkBaseTriangulation> base;
  base->SetInputData(0, surface);
  base->SetFeaturesData(features);
  base->SetSnapTolerance(this->SnapTolerance);
  base->SetClampNegativeWeights(this->ClampNegativeWeights);
  base->SetAutoInsertSites(this->AutoInsertSites);
  base->SetMaxRounds(this->MaxRounds);
  base->SetMaxRefinements(this->MaxRefinements);
  base->SetMaxPatchAreaRatio(this->MaxPatchAreaRatio);
  base->SetFlipAngle(this->FlipAngle);
  base->SetNumberOfThreads(this->NumberOfThreads);
  if (!run(base, 0.5))
  {
    return 0;
  }
  int resolution = this->Resolution > 0
    ? this->Resolution
    : tqm::automaticTemplateResolution(
        inputVertices, static_cast<int>(base->GetOutput()->GetNumberOfPolys()));
  const int split = tqm::coarseToFineSplit(
    this->CoarseToFineSplit, this->AdaptiveResolution, this->Resolution == 0, resolution);
  int coarse = resolution;
  if (const tqm::Status st = tqm::coarseTemplateResolution(resolution, split, coarse); !st)
  {
    vtkErrorMacro(<< st.message());
    return 0;
  }
  vtkNew<vtkQuadTemplateArrangement> quads;
  quads->SetInputConnection(0, base->GetOutputPort(0));
  quads->SetPatchLayoutConnection(base->GetOutputPort(1));
  quads->SetResolution(coarse);
  quads->SetMatchingMode(this->MatchingMode);
  quads->SetMu(this->Mu);
  quads->SetLambda(this->Lambda);
  quads->SetConvexPairsOnly(this->ConvexPairsOnly);
  quads->SetAdaptiveResolution(this->AdaptiveResolution);
  quads->SetShortEdgeRatio(this->ShortEdgeRatio);
  quads->SetRemoveDoublets(this->RemoveDoublets);
  if (!run(quads, 0.6))
  {
    return 0;
  }
  vtkNew<vtkQuadMeshSmoothing> smoothing;
  smoothing->SetInputConnection(0, quads->GetOutputPort());
  smoothing->SetSurfaceData(surface);
  smoothing->SetFeaturesData(features);
  smoothing->SetSnapTolerance(this->SnapTolerance);
  smoothing->SetNumberOfIterations(this->NumberOfIterations);
  smoothing->SetCoarseToFineSplit(split);
  smoothing->SetSplitIterations(this->SplitIterations);
  smoothing->SetSplitCornerSweeps(this->SplitCornerSweeps);
  smoothing->SetNumberOfThreads(this->NumberOfThreads);
  smoothing->SetCollapseFolds(this->CollapseFolds);
  smoothing->SetConvergenceTolerance(this->ConvergenceTolerance);
  smoothing->SetRelaxationFactor(this->RelaxationFactor);
  smoothing->SetRectangleWeight(this->RectangleWeight);
  smoothing->SetMinEdgeRatio(this->MinEdgeRatio);
  smoothing->SetCornerSweeps(this->CornerSweeps);
  smoothing->SetMaxSurfaceDistance(this->MaxSurfaceDistance);
  if (!run(smoothing, 1.0))
  {
    return 0;
  }
  vtkNew<vtkPolyData> result;
  if (tqm::layWholeIfSplitFellShort(
        split > 1 && this->CoarseToFineSplit == 0,
        resolution,
        quads,
        smoothing,
        [&](vtkAlgorithm* stage) { return run(stage, 1.0); },
        result) == tqm::SplitFallback::Failed)
  {
    return 0;
  }
  output->ShallowCopy(result);
  output->GetFieldData()->AddArray(tqm::intValue("Resolution", resolution));
  return 1;
}

void vtkTemplateQuadRemesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AutoInsertSites: " << (this->AutoInsertSites ? "On" : "Off") << "\n";
  os << indent << "MaxRounds: " << this->MaxRounds << "\n";
  os << indent << "MaxRefinements: " << this->MaxRefinements << "\n";
  os << indent << "MaxPatchAreaRatio: " << this->MaxPatchAreaRatio << "\n";
  os << indent << "FlipAngle: " << this->FlipAngle << "\n";
  os << indent << "Resolution: " << this->Resolution << (this->Resolution ? "" : " (automatic)")
     << "\n";
  os << indent << "MatchingMode: " << this->MatchingMode << "\n";
  os << indent << "Mu: " << this->Mu << "\n";
  os << indent << "Lambda: " << this->Lambda << "\n";
  os << indent << "ConvexPairsOnly: " << (this->ConvexPairsOnly ? "On" : "Off") << "\n";
  os << indent << "AdaptiveResolution: " << (this->AdaptiveResolution ? "On" : "Off") << "\n";
  os << indent << "ShortEdgeRatio: " << this->ShortEdgeRatio << "\n";
  os << indent << "RemoveDoublets: " << (this->RemoveDoublets ? "On" : "Off") << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "CoarseToFineSplit: " << this->CoarseToFineSplit << "\n";
  os << indent << "SplitIterations: " << this->SplitIterations << "\n";
  os << indent << "SplitCornerSweeps: " << this->SplitCornerSweeps << "\n";
  os << indent << "CollapseFolds: " << (this->CollapseFolds ? "On" : "Off") << "\n";
  os << indent << "ConvergenceTolerance: " << this->ConvergenceTolerance << "\n";
  os << indent << "RelaxationFactor: " << this->RelaxationFactor << "\n";
  os << indent << "RectangleWeight: " << this->RectangleWeight << "\n";
  os << indent << "MinEdgeRatio: " << this->MinEdgeRatio << "\n";
  os << indent << "CornerSweeps: " << this->CornerSweeps << "\n";
  os << indent << "MaxSurfaceDistance: " << this->MaxSurfaceDistance << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
