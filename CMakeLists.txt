cmake_minimum_required(VERSION 3.16)
project(TemplateQuadMeshing VERSION 0.1.0 LANGUAGES C CXX)

# Template-based quadrilateral meshing as four VTK filters, a command-line tool, Python wrapping and a
# ParaView plugin.
#
# Two configurations:
#  - TQM_USE_PARAVIEW=ON (default): build against ParaView 5.11's own VTK, so that the module, the CLI, the
#    tests, the Python package and the plugin share one VTK.
#  - TQM_USE_PARAVIEW=OFF: build against a plain VTK (Debian's libvtk9-dev); no plugin.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(TQM_USE_PARAVIEW "Build against ParaView's VTK, and the ParaView plugin" ON)
option(TQM_WRAP_PYTHON "Wrap the filters for Python (package templatequadmeshing)" ON)
option(BUILD_TESTING "Build the tests" ON)
option(TQM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
set(TQM_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
  "Meshes and feature files made by others; tests and benchmarks that need them skip when absent")

if(TQM_USE_PARAVIEW)
  # Must come first: it points VTK_DIR at ParaView's VTK. Listing components avoids the Qt requirement.
  find_package(ParaView 5.11 REQUIRED
    COMPONENTS RemotingCore RemotingServerManager RemotingClientServerStream)
endif()

set(TQM_VTK_COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMisc FiltersCore FiltersGeneral FiltersModeling FiltersVerdict
  FiltersSources IOCore IOGeometry IOLegacy IOPLY IOXML IOImage jsoncpp zlib
  RenderingCore RenderingOpenGL2 InteractionStyle TestingRendering)
if(TQM_WRAP_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
  list(APPEND TQM_VTK_COMPONENTS Python WrappingPythonCore)
endif()
find_package(VTK 9.1 REQUIRED COMPONENTS ${TQM_VTK_COMPONENTS})
message(STATUS "TemplateQuadMeshing: VTK ${VTK_VERSION} from ${VTK_DIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CHOLMOD)
find_package(KLU)
find_package(Boost 1.74 REQUIRED)

# Warnings on for our own code only.
set(TQM_WARNING_FLAGS -Wall -Wextra)

include(CTest)
include(GNUInstallDirs)

add_subdirectory(Filters/Core)

vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES TemplateQuadMeshing::Filters
  PROVIDES_MODULES tqm_modules
  ENABLE_TESTS OFF)
set(BUILD_SHARED_LIBS ON)
vtk_module_build(
  MODULES ${tqm_modules}
  ENABLE_WRAPPING ON
  INSTALL_EXPORT TemplateQuadMeshing
  HEADERS_DESTINATION "include/TemplateQuadMeshing"
  CMAKE_DESTINATION "lib/cmake/TemplateQuadMeshing"
  LICENSE_DESTINATION "share/licenses/TemplateQuadMeshing")

if(TQM_WRAP_PYTHON)
  # build/lib/python3/site-packages/templatequadmeshing: put build/lib/python3/site-packages on PYTHONPATH.
  set(TQM_PYTHON_SITE "${CMAKE_INSTALL_LIBDIR}/python3/site-packages")
  vtk_module_wrap_python(
    MODULES ${tqm_modules}
    TARGET TemplateQuadMeshing::Python
    PYTHON_PACKAGE templatequadmeshing
    MODULE_DESTINATION "${TQM_PYTHON_SITE}"
    BUILD_STATIC OFF
    INSTALL_HEADERS OFF
    INSTALL_EXPORT TemplateQuadMeshingPython)
  configure_file(Filters/templatequadmeshing.py
    "${CMAKE_BINARY_DIR}/${TQM_PYTHON_SITE}/templatequadmeshing/__init__.py" COPYONLY)
  install(FILES Filters/templatequadmeshing.py
    DESTINATION "${TQM_PYTHON_SITE}/templatequadmeshing" RENAME __init__.py)
endif()

add_subdirectory(Utilities/tqmesh)

if(TQM_USE_PARAVIEW)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugins/ParaView/paraview.plugin"
    PROVIDES_PLUGINS tqm_plugins
    ENABLE_BY_DEFAULT ON)
  # build/lib/paraview-5.11/plugins/TemplateQuadMeshing/TemplateQuadMeshing.so
  paraview_plugin_build(
    PLUGINS ${tqm_plugins}
    LIBRARY_SUBDIRECTORY "paraview-5.11/plugins")
endif()

if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(Testing)
endif()

if(TQM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(Utilities/Benchmarks)
endif()
