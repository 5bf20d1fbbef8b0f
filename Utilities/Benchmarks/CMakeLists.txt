# Google Benchmark programs: speed is measured here, never by timed tests.
add_executable(BenchmarkHarmonicCellDecomposition BenchmarkHarmonicCellDecomposition.cxx)
target_link_libraries(BenchmarkHarmonicCellDecomposition PRIVATE
  tqmeshCommon TemplateQuadMeshingCore TemplateQuadMeshing::Filters VTK::FiltersModeling benchmark::benchmark)
# The benchmark reaches into the module's private adapter header to time the core without the pipeline.
target_include_directories(BenchmarkHarmonicCellDecomposition PRIVATE "${CMAKE_SOURCE_DIR}/Filters")
target_compile_definitions(BenchmarkHarmonicCellDecomposition PRIVATE
  TQM_SHARED_DATA_DIR="${TQM_SHARED_DATA_DIR}")
target_compile_options(BenchmarkHarmonicCellDecomposition PRIVATE ${TQM_WARNING_FLAGS})
