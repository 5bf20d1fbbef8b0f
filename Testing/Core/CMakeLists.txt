# Unit tests of the pure C++ algorithms: no VTK.
add_executable(TestCore
  TestBaseTriangulation.cxx
  TestChebyshevCenter.cxx
  TestColumnBlocks.cxx
  TestCotangentLaplacian.cxx
  TestCurveJunctions.cxx
  TestEditableTriangleMesh.cxx
  TestFeatureSet.cxx
  TestFoldedQuadCollapse.cxx
  TestHarmonicCellDecomposition.cxx
  TestLinearSubdivision.cxx
  TestMaximumWeightMatching.cxx
  TestMeanValueParametrization.cxx
  TestMeshes.cxx
  TestQuadCorners.cxx
  TestQuadDoublets.cxx
  TestSampleThinning.cxx
  TestSurfaceMesh.cxx
  TestTemplateQuadMesh.cxx
  TestWideCornerFlips.cxx)
target_link_libraries(TestCore PRIVATE TemplateQuadMeshingCore GTest::gtest GTest::gtest_main)
target_compile_options(TestCore PRIVATE ${TQM_WARNING_FLAGS})
gtest_discover_tests(TestCore DISCOVERY_TIMEOUT 60)
