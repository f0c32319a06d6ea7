# TensorScope tests. Run the whole suite with an X server for rendering:
#   xvfb-run -a ctest --test-dir build --output-on-failure
# (or `cmake --build build --target check`).
#
# Every test gets these environment variables:
#   TENSORSCOPE_DATA      ../shared/data (real meshes/fields; tests skip when absent)
#   TENSORSCOPE_BASELINE  Testing/Data/Baseline
#   TENSORSCOPE_TEMP      a scratch folder in the build tree
#   PYTHONPATH            the build tree's Python package
set(TENSORSCOPE_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
  "Folder with the shared real meshes and fields (tests skip when absent)")
set(TENSORSCOPE_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")
set(TENSORSCOPE_TEST_TEMP "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${TENSORSCOPE_TEST_TEMP}")
set(TENSORSCOPE_TEST_ENVIRONMENT
  "TENSORSCOPE_DATA=${TENSORSCOPE_SHARED_DATA}"
  "TENSORSCOPE_BASELINE=${TENSORSCOPE_BASELINE_DIR}"
  "TENSORSCOPE_TEMP=${TENSORSCOPE_TEST_TEMP}"
  "TENSORSCOPE_BINARY_DIR=${CMAKE_BINARY_DIR}"
  "TENSORSCOPE_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  "TENSORSCOPE_CLI=$<TARGET_FILE:tensorscope>"
  "TENSORSCOPE_PYTHON=${Python3_EXECUTABLE}")
if (TENSORSCOPE_WRAP_PYTHON)
  list(APPEND TENSORSCOPE_TEST_ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/${TENSORSCOPE_PYTHON_SITE}")
endif ()
if (TENSORSCOPE_USE_PARAVIEW)
  list(APPEND TENSORSCOPE_TEST_ENVIRONMENT
    "TENSORSCOPE_PLUGIN=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/TensorScope/TensorScope.so")
endif ()

# tensorscope_add_python_test(NAME <name> SCRIPT <file.py> [LABELS ...])
function (tensorscope_add_python_test)
  cmake_parse_arguments(PARSE_ARGV 0 _t "" "NAME;SCRIPT;TIMEOUT" "LABELS;ARGS")
  if (NOT TENSORSCOPE_WRAP_PYTHON)
    return ()
  endif ()
  add_test(NAME "${_t_NAME}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${_t_SCRIPT}" ${_t_ARGS})
  set_tests_properties("${_t_NAME}" PROPERTIES
    ENVIRONMENT "${TENSORSCOPE_TEST_ENVIRONMENT}"
    LABELS "python;${_t_LABELS}"
    SKIP_RETURN_CODE 125)
  if (_t_TIMEOUT)
    set_tests_properties("${_t_NAME}" PROPERTIES TIMEOUT "${_t_TIMEOUT}")
  endif ()
endfunction ()

find_package(GTest REQUIRED)
add_subdirectory(Core)
add_subdirectory(Cxx)
add_subdirectory(Python)
if (TENSORSCOPE_USE_PARAVIEW)
  add_subdirectory(ParaView)
  add_subdirectory(MPI)
endif ()
add_subdirectory(Downstream)
if (TENSORSCOPE_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif ()
