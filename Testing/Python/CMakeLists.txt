# Python tests: the wrapped package (python3 and pvpython) and the ParaView plugin (pvpython).
set(site "${CMAKE_BINARY_DIR}/${TQM_PYTHON_SITE}")
set(data "${CMAKE_SOURCE_DIR}/Data")

add_test(NAME Python.Package
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPythonPackage.py" "${data}")
set_tests_properties(Python.Package PROPERTIES ENVIRONMENT "PYTHONPATH=${site}")

if(TQM_USE_PARAVIEW)
  find_program(TQM_PVPYTHON pvpython REQUIRED)
  add_test(NAME Python.PackageInPvpython
    COMMAND "${TQM_PVPYTHON}" --no-mpi "${CMAKE_CURRENT_SOURCE_DIR}/TestPythonPackage.py" "${data}")
  set_tests_properties(Python.PackageInPvpython PROPERTIES ENVIRONMENT "PYTHONPATH=${site}")

  set(plugin "$<TARGET_FILE:TemplateQuadMeshing>")
  add_test(NAME Plugin.Pipeline
    COMMAND "${TQM_PVPYTHON}" --no-mpi "${CMAKE_CURRENT_SOURCE_DIR}/TestPlugin.py"
      "${plugin}" "${data}" "${TQM_SHARED_DATA_DIR}")
  # The image test renders on an X server of its own where xvfb-run is there: once, sharing the
  # one ctest runs under with the other rendering tests, pvpython could not connect to it (and,
  # rarely, to its own: own-display.sh tries such a start again). The pvpython tests never run at
  # the same time either.
  find_program(TQM_XVFB_RUN xvfb-run)
  set(own_display)
  if(TQM_XVFB_RUN)
    set(own_display sh "${CMAKE_CURRENT_SOURCE_DIR}/own-display.sh")
  endif()
  add_test(NAME Plugin.BaselineImage
    COMMAND ${own_display} "${TQM_PVPYTHON}" --no-mpi "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginImage.py"
      "${plugin}" "${data}" "${CMAKE_CURRENT_BINARY_DIR}/Scratch")
  set_tests_properties(Python.PackageInPvpython Plugin.Pipeline Plugin.BaselineImage
    PROPERTIES RESOURCE_LOCK pvpython)
endif()
