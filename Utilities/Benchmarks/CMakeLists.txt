# Google Benchmark programs: speed is measured here, never by timed tests.
add_library(tqmBenchmarkCases STATIC BenchmarkCases.cxx)
target_link_libraries(tqmBenchmarkCases PUBLIC
  tqmeshCommon TemplateQuadMeshingCore TemplateQuadMeshing::Filters VTK::FiltersModeling
  VTK::FiltersSources
  benchmark::benchmark)
# The benchmarks reach into the module's private adapter header to time the core without a pipeline.
target_include_directories(tqmBenchmarkCases PUBLIC "${CMAKE_SOURCE_DIR}/Filters")
target_compile_definitions(tqmBenchmarkCases PRIVATE TQM_SHARED_DATA_DIR="${TQM_SHARED_DATA_DIR}")
target_compile_options(tqmBenchmarkCases PRIVATE ${TQM_WARNING_FLAGS})

foreach(name BenchmarkHarmonicCellDecomposition BenchmarkBaseTriangulation BenchmarkMaximumWeightMatching
  BenchmarkTemplateQuadMesh BenchmarkQuadMeshSmoothing BenchmarkTemplateQuadRemesher)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE tqmBenchmarkCases)
  target_compile_options(${name} PRIVATE ${TQM_WARNING_FLAGS})
endforeach()
