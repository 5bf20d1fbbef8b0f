// tqmesh: the command-line front end of TemplateQuadMeshing.
//
//   tqmesh INPUT -f FEATURES -o OUTPUT [--stage harmonic|base|quads|smooth] [--stats STATS.json]
//   [--screenshot PNG] [options: see the usage text below]
//
// Reads the mesh and the features, runs the stages up to --stage, writes the result by extension,
// and optionally a JSON report and an offscreen picture. Errors are one line on stderr and exit
// code 1 (2 for a wrong command line); output files are written under temporary names and renamed
// together at the end, so a failure leaves none behind and replaces no file.
#include "CoarseToFineFallback.h"
#include "MeshIO.h"
#include "PolyDataAdapters.h"
#include "ProcessHeap.h"
#include "QuadTemplates.h"
#include "Rendering.h"
#include "SMPParallelFor.h"
#include "Statistics.h"
#include "Stopwatch.h"

#include "vtkBaseTriangulation.h"
#include "vtkHarmonicCellDecomposition.h"
#include "vtkQuadMeshQuality.h"
#include "vtkQuadMeshSmoothing.h"
#include "vtkQuadTemplateArrangement.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkSMP.h>
#include <vtkSMPTools.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>

namespace
{

const char* const usage =
  "usage: tqmesh INPUT -f FEATURES -o OUTPUT [--stage harmonic|base|quads|smooth]\n"
  "              [--resolution N] [--adaptive-resolution] [--short-edges R]\n"
  "              [--iterations N] [--convergence C] [--corner-sweeps N] [--keep-folds]\n"
  "              [--matching default|weight|cardinality]\n"
  "              [--mu M] [--lambda L] [--nonconvex-pairs] [--keep-doublets]\n"
  "              [--patches PATCHES.vtp]\n"
  "              [--stats STATS.json] [--screenshot PNG] [--harmonic-fields]\n"
  "              [--snap-tolerance T] [--max-surface-distance D] [--rectangle-weight W]\n"
  "              [--min-edge-ratio R] [--flip-angle A] [--coarse-to-fine K]\n"
  "              [--split-iterations N] [--split-corner-sweeps N]\n"
  "              [--threads N]\n"
  "\n"
  "  INPUT               surface mesh: .obj .ply .stl .vtp .vtk .off, or any of them .gz\n"
  "                      (polygons of more than three corners are split into triangles)\n"
  "  -f FEATURES         feature file: .json ({\"sites\": [...], \"curves\": [[...], ...]}), or\n"
  "                      a polydata whose vertex cells are sites and polylines curves (.vtp or\n"
  "                      any INPUT format)\n"
  "  -o OUTPUT           result, format by extension: .vtp (all arrays) .vtk .obj .ply .stl .off\n"
  "  --stage NAME        last stage to run: harmonic (the cell decomposition), base (the\n"
  "                      base triangulation T; .obj .ply .stl .off get its triangles) or quads\n"
  "                      (the all-quad mesh of templates on T) or smooth (that mesh smoothed\n"
  "                      on the surface, all four stages) [smooth]\n"
  "  --iterations N      most smoothing sweeps (fewer once converged), 0-1000 [60]\n"
  "  --convergence C     smoothing has converged when the points move less than C of the\n"
  "                      mean edge per sweep (on average over a solved and a local sweep);\n"
  "                      0: every sweep runs [0.0075]\n"
  "  --corner-sweeps N   sweeps, last, that move every point toward square corners directly\n"
  "                      (fewer only when one moves nothing), 0-1000 [20]\n"
  "  --keep-folds        leave the folds smoothing cannot open rather than collapsing them\n"
  "                      (merging the ends of a diagonal, a free one into a held one: one\n"
  "                      point and one quad fewer, three extraordinary points more)\n"
  "  --coarse-to-fine K  lay the templates at 1/K of the resolution, smooth, split every quad\n"
  "                      into K x K and smooth again (--split-iterations and\n"
  "                      --split-corner-sweeps sweeps at most; --corner-sweeps before it):\n"
  "                      faster and squarer where the surface is finely sampled; thin parts a\n"
  "                      coarse mesh cannot hold are missed. K must divide the resolution, 1-8;\n"
  "                      0: 4 from a resolution of 32, 2 from 24, else 1 (an automatic\n"
  "                      resolution moves by 2 to fit; not with --adaptive-resolution) [0]\n"
  "  --split-iterations N  most smoothing sweeps after the split, 0-1000 [5]\n"
  "  --split-corner-sweeps N  corner sweeps after the split, 0-1000 [10]\n"
  "  --max-surface-distance D  no smoothing move leaves an input vertex farther than D from\n"
  "                      the quads (relative to the bounding-box diagonal; 0: no limit) [0.01]\n"
  "  --rectangle-weight W  smoothing toward each quad's nearest rectangle (square corners)\n"
  "                      rather than toward even edges, 0-1 [0.95]\n"
  "  --min-edge-ratio R  no smoothing move makes a quad's shortest side less than R times its\n"
  "                      longest (or shorter, if it is already): square corners alone let\n"
  "                      rows of quads be squeezed into strips; none passes 1:1000 (but to\n"
  "                      open a fold); 0: only that, 0-0.99 [0.1]\n"
  "  --resolution N      quad edges per edge of T, 1-64 (even where a triangle stays\n"
  "                      unpaired, unless adaptive) [automatic: about half the input's\n"
  "                      vertices]\n"
  "  --adaptive-resolution  quad edges by T's edge lengths (the resolution on an edge of\n"
  "                      mean length): squarer quads on average on CAD models with long\n"
  "                      and short creases, fewer strips, but poorer worst quads\n"
  "  --short-edges R     without --adaptive-resolution: edges of T shorter than R times\n"
  "                      the mean get fewer quad edges (slivers of T between close base\n"
  "                      vertices); 0: the resolution on every edge, 0-1 [0.15]\n"
  "  --matching M        default (heaviest among the pairings with fewest\n"
  "                      unpaired triangles), weight (heaviest, the paper's) or cardinality\n"
  "  --mu M, --lambda L  pairing weight: orthogonality against planarity [0.8], sharpness [10]\n"
  "  --nonconvex-pairs   also pair triangles whose quad has a corner over ~172 degrees (the\n"
  "                      paper's pairing; their templates fold there)\n"
  "  --keep-doublets     keep the templates' doublets (interior points with two quads, both\n"
  "                      nearly 180 degrees there) rather than merging their quads (or, at a\n"
  "                      user's site or a curve point, rotating an edge to give it a third)\n"
  "  --flip-angle A      split patch corners wider than A degrees next to curves or the\n"
  "                      boundary by flipping the edge of T across from them, where that\n"
  "                      clearly narrows them (slivers along straight creases), 90-360\n"
  "                      (360: never) [150]\n"
  "  --patches FILE      after stage 2: also write the patch layout (the surface cut into\n"
  "                      one patch per triangle of T, with BaseTriangle and BaseCoordinates)\n"
  "  --stats FILE        write sizes, decomposition topology and stage times as JSON\n"
  "  --screenshot PNG    render the result offscreen (needs an X display, e.g. xvfb-run): the\n"
  "                      cells, the patches (--stage base) or the quads by template\n"
  "  --harmonic-fields   with --stage harmonic: also output every harmonic function (array\n"
  "                      HarmonicFields)\n"
  "  --threads N         threads for the loops that can share the work (vtkSMPTools: VTK's\n"
  "                      default backend, std::thread where that is sequential, or the one\n"
  "                      VTK_SMP_BACKEND_IN_USE names); the result is the same for every N\n"
  "                      [all cores]\n"
  "  --snap-tolerance T  max distance of feature points from the mesh, relative to the\n"
  "                      bounding-box diagonal [0.01]\n"
  "\n"
  "Environment: TQMESH_SYSTEM_HEAP=1 keeps the C library's malloc defaults (tqmesh otherwise\n"
  "reuses freed memory and asks for huge pages: the same result, 10-20 % faster).\n";

struct Options
{
  std::string Input, Features, Output, Stage = "smooth", Stats, Screenshot, Patches;
  std::string Matching = "default";
  int Resolution = 0; // automatic
  int Iterations = 60;
  int CoarseToFineSplit = 0; // automatic
  int SplitIterations = 5;
  int SplitCornerSweeps = 10;
  int CornerSweeps = 20;
  int Threads = 0; // all cores
  double Convergence = 0.0075;
  double Mu = 0.8, Lambda = 10.0;
  bool HarmonicFields = false;
  bool ConvexPairsOnly = true;
  bool AdaptiveResolution = false;
  double ShortEdgeRatio = 0.15;
  bool RemoveDoublets = true;
  bool CollapseFolds = true;
  double SnapTolerance = 0.01;
  double MaxSurfaceDistance = 0.01;
  double RectangleWeight = 0.95;
  double MinEdgeRatio = 0.1;
  double FlipAngle = 150.0;
};

/// vtkSMPTools with `threads` threads (0: all cores), on a parallel backend: VTK's default (TBB in
/// Debian's VTK 9.1), or std::thread where that is the sequential one (ParaView 5.11's VTK), unless
/// the environment chose one.
void useThreads(int threads)
{
#if defined(VTK_SMP_ENABLE_STDTHREAD) && VTK_SMP_ENABLE_STDTHREAD
  if (tqm::sequentialBackendByDefault())
  {
    vtkSMPTools::SetBackend("STDThread");
  }
#endif
  vtkSMPTools::Initialize(threads);
}

/// No output is named twice (both would get one temporary file) or over an input (it would replace
/// what the run read). The input and the features may be one file.
bool distinctFiles(const Options& options, std::string& error)
{
  const std::pair<const char*, const std::string*> files[] = { { "the input", &options.Input },
    { "-f", &options.Features },
    { "-o", &options.Output },
    { "--patches", &options.Patches },
    { "--screenshot", &options.Screenshot },
    { "--stats", &options.Stats } };
  constexpr size_t inputs = 2;
  std::map<std::filesystem::path, const char*> named;
  for (size_t k = 0; k < std::size(files); ++k)
  {
    const auto& [option, name] = files[k];
    if (name->empty())
    {
      continue;
    }
    // Made absolute first: weakly_canonical leaves a relative path relative when its first part
    // does not exist, so "q.vtp" and "./q.vtp" would differ. One that cannot be resolved is
    // compared as written.
    std::error_code ignored;
    std::filesystem::path path =
      std::filesystem::weakly_canonical(std::filesystem::absolute(*name, ignored), ignored);
    if (path.empty())
    {
      path = std::filesystem::path(*name).lexically_normal();
    }
    const auto [at, added] = named.emplace(path, option);
    if (!added && k >= inputs)
    {
      error = *name + " is named by both " + at->second + " and " + option;
      return false;
    }
  }
  return true;
}

bool parseArguments(int argc, char* argv[], Options& options, std::string& error)
{
  std::string tolerance, resolution, shortEdges, mu, lambda, iterations, convergence, distance,
    rectangle, edgeRatio, flip, split, splitIterations, splitCornerSweeps, cornerSweeps, threads;
  const std::map<std::string, std::string*> valued = { { "-f", &options.Features },
    { "--features", &options.Features },
    { "-o", &options.Output },
    { "--output", &options.Output },
    { "--stage", &options.Stage },
    { "--stats", &options.Stats },
    { "--screenshot", &options.Screenshot },
    { "--patches", &options.Patches },
    { "--snap-tolerance", &tolerance },
    { "--resolution", &resolution },
    { "--short-edges", &shortEdges },
    { "--matching", &options.Matching },
    { "--mu", &mu },
    { "--lambda", &lambda },
    { "--iterations", &iterations },
    { "--convergence", &convergence },
    { "--max-surface-distance", &distance },
    { "--rectangle-weight", &rectangle },
    { "--min-edge-ratio", &edgeRatio },
    { "--flip-angle", &flip },
    { "--coarse-to-fine", &split },
    { "--split-iterations", &splitIterations },
    { "--split-corner-sweeps", &splitCornerSweeps },
    { "--corner-sweeps", &cornerSweeps },
    { "--threads", &threads } };
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const auto option = valued.find(arg);
    if (option != valued.end())
    {
      if (i + 1 >= argc)
      {
        error = arg + " needs a value";
        return false;
      }
      *option->second = argv[++i];
    }
    else if (arg == "--harmonic-fields")
    {
      options.HarmonicFields = true;
    }
    else if (arg == "--nonconvex-pairs")
    {
      options.ConvexPairsOnly = false;
    }
    else if (arg == "--adaptive-resolution")
    {
      options.AdaptiveResolution = true;
    }
    else if (arg == "--keep-doublets")
    {
      options.RemoveDoublets = false;
    }
    else if (arg == "--keep-folds")
    {
      options.CollapseFolds = false;
    }
    else if (!arg.empty() && arg[0] == '-')
    {
      error = "unknown option " + arg;
      return false;
    }
    else if (options.Input.empty())
    {
      options.Input = arg;
    }
    else
    {
      error = "unexpected argument " + arg;
      return false;
    }
  }
  const auto number =
    [&error](const std::string& text, const char* name, double lo, double hi, double& value)
  {
    char* end = nullptr;
    value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !(value >= lo && value <= hi))
    {
      std::ostringstream message;
      message << name << " needs a number from " << lo << " to " << hi << ", not '" << text << "'";
      error = message.str();
      return false;
    }
    return true;
  };
  if (options.Input.empty() || options.Features.empty() || options.Output.empty())
  {
    error = "INPUT, -f FEATURES and -o OUTPUT are required";
    return false;
  }
  if (options.Stage != "harmonic" && options.Stage != "base" && options.Stage != "quads" &&
    options.Stage != "smooth")
  {
    error = "unknown stage '" + options.Stage + "' (available: harmonic, base, quads, smooth)";
    return false;
  }
  double n = options.Resolution, sweeps = options.Iterations, k = options.CoarseToFineSplit,
         fineSweeps = options.SplitIterations, fineCorners = options.SplitCornerSweeps,
         corners = options.CornerSweeps, threadCount = options.Threads;
  if ((!tolerance.empty() && !number(tolerance, "--snap-tolerance", 0, 1, options.SnapTolerance)) ||
    (!resolution.empty() && !number(resolution, "--resolution", 1, 64, n)) ||
    (!shortEdges.empty() && !number(shortEdges, "--short-edges", 0, 1, options.ShortEdgeRatio)) ||
    (!mu.empty() && !number(mu, "--mu", 0, 1, options.Mu)) ||
    (!lambda.empty() && !number(lambda, "--lambda", 0.001, 1000, options.Lambda)) ||
    (!iterations.empty() && !number(iterations, "--iterations", 0, 1000, sweeps)) ||
    (!convergence.empty() && !number(convergence, "--convergence", 0, 1, options.Convergence)) ||
    (!distance.empty() &&
      !number(distance, "--max-surface-distance", 0, 1, options.MaxSurfaceDistance)) ||
    (!rectangle.empty() &&
      !number(rectangle, "--rectangle-weight", 0, 1, options.RectangleWeight)) ||
    (!edgeRatio.empty() && !number(edgeRatio, "--min-edge-ratio", 0, 0.99, options.MinEdgeRatio)) ||
    (!flip.empty() && !number(flip, "--flip-angle", 90, 360, options.FlipAngle)) ||
    (!split.empty() && !number(split, "--coarse-to-fine", 0, 8, k)) ||
    (!splitIterations.empty() &&
      !number(splitIterations, "--split-iterations", 0, 1000, fineSweeps)) ||
    (!splitCornerSweeps.empty() &&
      !number(splitCornerSweeps, "--split-corner-sweeps", 0, 1000, fineCorners)) ||
    (!cornerSweeps.empty() && !number(cornerSweeps, "--corner-sweeps", 0, 1000, corners)) ||
    (!threads.empty() && !number(threads, "--threads", 1, 1024, threadCount)))
  {
    return false;
  }
  for (const auto& [value, name] : { std::pair<double, const char*>(n, "--resolution"),
         { sweeps, "--iterations" },
         { k, "--coarse-to-fine" },
         { fineSweeps, "--split-iterations" },
         { fineCorners, "--split-corner-sweeps" },
         { corners, "--corner-sweeps" },
         { threadCount, "--threads" } })
  {
    if (value != static_cast<int>(value))
    {
      error = std::string(name) + " needs a whole number";
      return false;
    }
  }
  options.Resolution = static_cast<int>(n);
  options.Iterations = static_cast<int>(sweeps);
  options.CoarseToFineSplit = static_cast<int>(k);
  options.SplitIterations = static_cast<int>(fineSweeps);
  options.SplitCornerSweeps = static_cast<int>(fineCorners);
  options.CornerSweeps = static_cast<int>(corners);
  options.Threads = static_cast<int>(threadCount);
  if (options.Matching != "default" && options.Matching != "weight" &&
    options.Matching != "cardinality")
  {
    error = "unknown matching '" + options.Matching + "' (available: default, weight, cardinality)";
    return false;
  }
  if (!options.Patches.empty() && options.Stage == "harmonic")
  {
    error = "--patches needs a stage after harmonic";
    return false;
  }
  if (options.HarmonicFields && options.Stage != "harmonic")
  {
    error = "--harmonic-fields needs --stage harmonic (later stages output other meshes)";
    return false;
  }
  // A given resolution the split does not divide fails now rather than after stage 2.
  if (options.Stage == "smooth" && options.Resolution > 0 && options.CoarseToFineSplit > 0)
  {
    int coarse = 0;
    const tqm::Status st =
      tqm::coarseTemplateResolution(options.Resolution, options.CoarseToFineSplit, coarse);
    if (!st)
    {
      error = st.message();
      return false;
    }
  }
  return distinctFiles(options, error);
}

/// Prints VTK's warnings as one line each. Errors are caught where they arise
/// (tqmesh::runAlgorithm); the pipeline's own follow-up reports ("returned failure for request")
/// are dropped.
class WarningOutputWindow : public vtkOutputWindow
{
public:
  static WarningOutputWindow* New();
  vtkTypeMacro(WarningOutputWindow, vtkOutputWindow);

  void DisplayWarningText(const char* text) override
  {
    std::string message = text;
    const size_t prefix = message.find("): ");
    message = prefix != std::string::npos ? message.substr(prefix + 3) : message;
    std::cerr << "tqmesh: warning: " << message.substr(0, message.find_last_not_of('\n') + 1)
              << "\n";
  }
  void DisplayGenericWarningText(const char* text) override { this->DisplayWarningText(text); }
  void DisplayErrorText(const char*) override {}
  void DisplayText(const char*) override {}
  void DisplayDebugText(const char*) override {}
};
vtkStandardNewMacro(WarningOutputWindow);

/// A progress bar on stderr, drawn only on a terminal.
void showProgress(vtkObject* caller, unsigned long, void* label, void* data)
{
  (void)caller;
  if (!::isatty(STDERR_FILENO))
  {
    return;
  }
  const double progress = *static_cast<double*>(data);
  const int width = 30;
  const int filled = static_cast<int>(progress * width + 0.5);
  std::fprintf(stderr,
    "\r%-10s [%s%s] %3d%%",
    static_cast<const char*>(label),
    std::string(filled, '#').c_str(),
    std::string(width - filled, '.').c_str(),
    static_cast<int>(progress * 100 + 0.5));
  if (progress >= 1.0)
  {
    std::fprintf(stderr, "\n");
  }
}

int fail(const std::string& message)
{
  std::cerr << "tqmesh: error: " << message << "\n";
  return 1;
}

} // namespace

int main(int argc, char* argv[])
{
  const char* systemHeap = std::getenv("TQMESH_SYSTEM_HEAP");
  if (!systemHeap || !*systemHeap)
  {
    tqmesh::configureProcessHeap(); // one pipeline, then exit: reuse memory, huge pages
  }
  Options options;
  std::string error;
  if (argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help"))
  {
    std::cout << usage;
    return 0;
  }
  if (!parseArguments(argc, argv, options, error))
  {
    std::cerr << "tqmesh: error: " << error << " (see tqmesh --help)\n";
    return 2;
  }
  if (!options.Screenshot.empty() && !tqmesh::haveDisplay())
  {
    return fail("--screenshot needs an X display; run under xvfb-run -a");
  }
  // The outputs' formats and folders are checked before the work, not after it.
  if (!tqmesh::checkOutputPath(options.Output, tqmesh::meshExtensions(), error) ||
    (!options.Patches.empty() &&
      !tqmesh::checkOutputPath(options.Patches, tqmesh::meshExtensions(), error)) ||
    (!options.Screenshot.empty() &&
      !tqmesh::checkOutputPath(options.Screenshot, { "png" }, error)) ||
    (!options.Stats.empty() && !tqmesh::checkOutputPath(options.Stats, {}, error)))
  {
    return fail(error);
  }
  useThreads(options.Threads);
  // Errors reach the user as one line: VTK's logger must not print them as well.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<WarningOutputWindow> messages;
  vtkOutputWindow::SetInstance(messages);

  tqmesh::Statistics stats;
  tqm::Stopwatch clock;
  vtkSmartPointer<vtkPolyData> mesh = tqmesh::readMesh(options.Input, error);
  if (!mesh)
  {
    return fail(error);
  }
  tqm::TriangulatedCells cells;
  if (const tqm::Status st = tqm::triangulatedSurface(mesh, mesh, cells); !st)
  {
    return fail(options.Input + ": " + st.message());
  }
  if (cells.Split > 0)
  {
    std::cerr << "tqmesh: split " << cells.Split
              << " polygons of more than three corners (or strips) of the input into triangles\n";
  }
  if (cells.Dropped > 0)
  {
    std::cerr << "tqmesh: " << cells.droppedNote() << "\n";
  }
  vtkSmartPointer<vtkPolyData> features = tqmesh::readFeatures(options.Features, mesh, error);
  if (!features)
  {
    return fail(error);
  }
  stats.setInput(mesh, features);
  stats.addStageTime("read", clock.lap());

  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(showProgress);
  // Runs a stage with the progress bar under its name; false with `error` set when it fails.
  const auto runStage = [&](vtkAlgorithm* stage, const char* name)
  {
    progress->SetClientData(const_cast<char*>(name));
    stage->AddObserver(vtkCommand::ProgressEvent, progress);
    return tqmesh::runAlgorithm(stage, error);
  };
  // Stages 1 and 2 read the surface and the features themselves.
  const auto feed = [&](vtkSurfaceFeaturesAlgorithm* stage)
  {
    stage->SetInputData(0, mesh);
    stage->SetInputData(1, features);
    stage->SetSnapTolerance(options.SnapTolerance);
  };
  vtkPolyData* result = nullptr;
  vtkNew<vtkHarmonicCellDecomposition> harmonic;
  vtkNew<vtkBaseTriangulation> base;
  if (options.Stage == "harmonic")
  {
    feed(harmonic);
    harmonic->SetComputeHarmonicFields(options.HarmonicFields);
    if (!runStage(harmonic, "harmonic"))
    {
      return fail(error);
    }
    result = harmonic->GetOutput();
    stats.setDecomposition(result);
    stats.setHarmonicTimings(harmonic->GetLaplacianSeconds(),
      harmonic->GetFactorizationSeconds(),
      harmonic->GetSolveSeconds());
    stats.addStageTime("harmonic", clock.lap());
  }
  else
  {
    // Stage 2 runs stage 1 itself, and reports the user's first decomposition ("Initial..."):
    // no need to run it here too.
    feed(base);
    base->SetFlipAngle(options.FlipAngle);
    if (!runStage(base, "base"))
    {
      return fail(error);
    }
    result = base->GetOutput();
    stats.setDecomposition(result, "Initial");
    stats.setHarmonicTimings(base->GetInitialLaplacianSeconds(),
      base->GetInitialFactorizationSeconds(),
      base->GetInitialSolveSeconds());
    stats.setBaseTimings(base->GetHarmonicSeconds(),
      base->GetTriangulationSeconds(),
      base->GetInsertionSeconds(),
      base->GetLayoutSeconds());
    stats.setBaseTriangulation(result, base->GetPatchLayout());
    stats.addStageTime("base", clock.lap());
  }
  vtkNew<vtkQuadTemplateArrangement> quads;
  int split = 1, resolution = 0; // coarse to fine from this resolution
  if (options.Stage == "quads" || options.Stage == "smooth")
  {
    quads->SetInputConnection(0, base->GetOutputPort(0));
    quads->SetPatchLayoutConnection(base->GetOutputPort(1));
    resolution = options.Resolution > 0
      ? options.Resolution
      : tqm::automaticTemplateResolution(static_cast<int>(mesh->GetNumberOfPoints()),
          static_cast<int>(base->GetOutput()->GetNumberOfPolys()));
    // Coarse to fine: stage 3 at the coarse resolution, stage 4 splits the quads.
    int coarse = resolution;
    if (options.Stage == "smooth")
    {
      split = tqm::coarseToFineSplit(
        options.CoarseToFineSplit, options.AdaptiveResolution, options.Resolution == 0, resolution);
    }
    if (const tqm::Status st = tqm::coarseTemplateResolution(resolution, split, coarse); !st)
    {
      return fail(st.message());
    }
    quads->SetResolution(coarse);
    quads->SetMatchingMode(options.Matching == "cardinality"
        ? vtkQuadTemplateArrangement::MAXIMUM_CARDINALITY
        : (options.Matching == "weight"
              ? vtkQuadTemplateArrangement::MAXIMUM_WEIGHT
              : vtkQuadTemplateArrangement::MAXIMUM_WEIGHT_OF_MAXIMUM_CARDINALITY));
    quads->SetMu(options.Mu);
    quads->SetLambda(options.Lambda);
    quads->SetConvexPairsOnly(options.ConvexPairsOnly);
    quads->SetAdaptiveResolution(options.AdaptiveResolution);
    quads->SetShortEdgeRatio(options.ShortEdgeRatio);
    quads->SetRemoveDoublets(options.RemoveDoublets);
    if (!runStage(quads, "quads"))
    {
      return fail(error);
    }
    result = quads->GetOutput();
    stats.setQuadMesh(result);
    stats.addStageTime("quads", clock.lap());
  }
  vtkNew<vtkQuadMeshSmoothing> smoothing;
  vtkNew<vtkQuadMeshQuality> measure;
  if (options.Stage == "smooth")
  {
    smoothing->SetInputConnection(0, quads->GetOutputPort());
    smoothing->SetSurfaceData(mesh);
    smoothing->SetFeaturesData(features);
    smoothing->SetSnapTolerance(options.SnapTolerance);
    smoothing->SetNumberOfIterations(options.Iterations);
    smoothing->SetCoarseToFineSplit(split);
    smoothing->SetSplitIterations(options.SplitIterations);
    smoothing->SetSplitCornerSweeps(options.SplitCornerSweeps);
    smoothing->SetConvergenceTolerance(options.Convergence);
    smoothing->SetMaxSurfaceDistance(options.MaxSurfaceDistance);
    smoothing->SetRectangleWeight(options.RectangleWeight);
    smoothing->SetMinEdgeRatio(options.MinEdgeRatio);
    smoothing->SetCornerSweeps(options.CornerSweeps);
    smoothing->SetCollapseFolds(options.CollapseFolds);
    if (!runStage(smoothing, "smooth"))
    {
      return fail(error);
    }
    vtkNew<vtkPolyData> smoothed;
    const tqm::SplitFallback fallback = tqm::layWholeIfSplitFellShort(
      split > 1 && options.CoarseToFineSplit == 0,
      resolution,
      quads,
      smoothing,
      [&](vtkAlgorithm* stage)
      { return runStage(stage, stage == quads.GetPointer() ? "quads" : "smooth"); },
      smoothed);
    if (fallback == tqm::SplitFallback::Failed)
    {
      return fail(error);
    }
    if (fallback != tqm::SplitFallback::NotNeeded)
    {
      std::cerr << "tqmesh: coarse to fine left a fold or a surface vertex uncovered; kept "
                << (fallback == tqm::SplitFallback::WholeKept ? "the templates laid at resolution "
                                                              : "it, not those at resolution ")
                << resolution << "\n";
    }
    stats.addStageTime("smooth", clock.lap());
    measure->SetInputData(0, smoothed);
    measure->SetSurfaceData(mesh);
    measure->SetFeaturesData(features);
    measure->SetSnapTolerance(options.SnapTolerance);
    if (!tqmesh::runAlgorithm(measure, error))
    {
      return fail(error);
    }
    result = measure->GetOutput();
    stats.setQuadMesh(result);
    stats.setQuality(result);
    stats.addStageTime("quality", clock.lap());
  }

  // Everything is written under temporary names first and renamed at the end: all or nothing (a
  // failure names the user's file, not the temporary one).
  tqmesh::StagedOutputs outputs;
  if (!tqmesh::writeMesh(result, outputs.stage(options.Output), error))
  {
    return fail("cannot write " + options.Output);
  }
  if (!options.Patches.empty() &&
    !tqmesh::writeMesh(base->GetPatchLayout(), outputs.stage(options.Patches), error))
  {
    return fail("cannot write " + options.Patches);
  }
  stats.addStageTime("write", clock.lap());
  if (!options.Screenshot.empty())
  {
    auto window = options.Stage == "quads" || options.Stage == "smooth"
      ? tqmesh::renderQuadMesh(result, 1000, 750)
      : (options.Stage == "base" ? tqmesh::renderPatchLayout(base->GetPatchLayout(), 1000, 750)
                                 : tqmesh::renderCellDecomposition(result, 1000, 750));
    if (!tqmesh::writePNG(window, outputs.stage(options.Screenshot), error))
    {
      return fail("cannot write " + options.Screenshot);
    }
    stats.addStageTime("screenshot", clock.lap());
  }
  if (!options.Stats.empty() &&
    !tqmesh::writeText(stats.toJSON(), outputs.stage(options.Stats), error))
  {
    return fail("cannot write " + options.Stats);
  }
  if (!outputs.commit(error))
  {
    return fail(error);
  }
  std::cout << stats.summary() << std::flush;
  return 0;
}
