# tqmesh, the command-line tool. Its I/O, statistics, rendering and heap policy live in a small
# library that the tests and the benchmarks use too (the heap policy: tqmesh only).
add_library(tqmeshCommon STATIC MeshIO.cxx ProcessHeap.cxx Rendering.cxx Statistics.cxx)
target_include_directories(tqmeshCommon PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tqmeshCommon PUBLIC
  TemplateQuadMeshing::Filters VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOGeometry
  VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::IOImage VTK::jsoncpp VTK::zlib VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::InteractionStyle)
target_link_libraries(tqmeshCommon PRIVATE TemplateQuadMeshingCore) # EdgeKey
target_compile_options(tqmeshCommon PRIVATE ${TQM_WARNING_FLAGS})
vtk_module_autoinit(TARGETS tqmeshCommon MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

add_executable(tqmesh tqmesh.cxx)
target_link_libraries(tqmesh PRIVATE tqmeshCommon TemplateQuadMeshingCore)
target_compile_options(tqmesh PRIVATE ${TQM_WARNING_FLAGS})
