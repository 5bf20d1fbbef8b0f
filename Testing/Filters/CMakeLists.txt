# Tests of the VTK filters, the readers, the rendering and the command-line tool.
add_executable(TestFilters
  TestBaseTriangulation.cxx
  TestBaselineImages.cxx
  TestCommandLine.cxx
  TestHarmonicCellDecompositionFilter.cxx
  TestQuadTemplateArrangement.cxx
  TestReaders.cxx
  TestSharedMeshes.cxx
  TestUtilities.cxx)
# The solver-independence test drives the core through the module's private adapters.
target_include_directories(TestFilters PRIVATE "${CMAKE_SOURCE_DIR}/Filters")
target_link_libraries(TestFilters PRIVATE
  tqmeshCommon TemplateQuadMeshingCore TemplateQuadMeshing::Filters VTK::TestingRendering VTK::IOXML GTest::gtest GTest::gtest_main)
target_compile_definitions(TestFilters PRIVATE
  TQM_DATA_DIR="${CMAKE_SOURCE_DIR}/Data"
  TQM_SHARED_DATA_DIR="${TQM_SHARED_DATA_DIR}"
  TQM_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/Scratch"
  TQMESH_EXECUTABLE="$<TARGET_FILE:tqmesh>")
target_compile_options(TestFilters PRIVATE ${TQM_WARNING_FLAGS})
vtk_module_autoinit(TARGETS TestFilters MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
add_dependencies(TestFilters tqmesh)
gtest_discover_tests(TestFilters DISCOVERY_TIMEOUT 60)
