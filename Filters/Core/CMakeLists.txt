# The algorithms in plain C++ (Eigen, CHOLMOD, Boost.Graph, std): no VTK includes, testable without a pipeline.
set(sources
  AdaptiveResolution.cxx
  BaseDomain.cxx
  BaseTriangulation.cxx
  BaseTriangulationConstruction.cxx
  BaseVertexLabeling.cxx
  ChebyshevCenter.cxx
  CotangentLaplacian.cxx
  CurveJunctions.cxx
  DecompositionTopology.cxx
  EditableTriangleMesh.cxx
  FeatureSet.cxx
  FoldedQuadCollapse.cxx
  GridKey.cxx
  HarmonicCellDecomposition.cxx
  HarmonicSolver.cxx
  IncrementalHarmonicDecomposition.cxx
  LinearSubdivision.cxx
  MaximumWeightMatching.cxx
  MeanValueCache.cxx
  MeanValueParametrization.cxx
  NearestRectangle.cxx
  PatchLayout.cxx
  PositiveDefiniteSolver.cxx
  QuadCorners.cxx
  QuadDoublets.cxx
  QuadMeshRefinement.cxx
  QuadMeshSmoothing.cxx
  QuadMeshStatistics.cxx
  QuadSurfaceDistance.cxx
  QuadTemplates.cxx
  SampleThinning.cxx
  ShortestEdgePath.cxx
  SurfaceMesh.cxx
  SurfaceProjector.cxx
  TangentPlaneSystem.cxx
  TemplateArrangement.cxx
  TemplateQuadMesh.cxx
  WideCornerFlips.cxx)

add_library(TemplateQuadMeshingCore STATIC ${sources})
target_include_directories(TemplateQuadMeshingCore PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/TemplateQuadMeshing/Core>)
target_link_libraries(TemplateQuadMeshingCore PUBLIC Eigen3::Eigen PRIVATE Boost::headers)
target_compile_options(TemplateQuadMeshingCore PRIVATE ${TQM_WARNING_FLAGS})
# Linked into the filters' shared library, whose interface is the VTK classes: hidden, the
# algorithms call each other directly rather than through the PLT as interposable symbols, and
# GCC may inline them within a file (the goal case 8.509G -> 8.279G instructions under callgrind;
# link-time optimization on top of it gained nothing more).
set_target_properties(TemplateQuadMeshingCore PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
if(CHOLMOD_FOUND)
  target_link_libraries(TemplateQuadMeshingCore PRIVATE CHOLMOD::CHOLMOD)
  target_compile_definitions(TemplateQuadMeshingCore PRIVATE TQM_HAVE_CHOLMOD)
endif()
# Eigen's KLU wrapper arrived in Eigen 3.4.
if(KLU_FOUND AND Eigen3_VERSION VERSION_GREATER_EQUAL 3.4)
  target_link_libraries(TemplateQuadMeshingCore PRIVATE KLU::KLU)
  target_compile_definitions(TemplateQuadMeshingCore PRIVATE TQM_HAVE_KLU)
endif()
install(TARGETS TemplateQuadMeshingCore EXPORT TemplateQuadMeshing ARCHIVE DESTINATION lib)
