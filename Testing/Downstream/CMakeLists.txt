# Installs TensorScope into a scratch prefix, then builds and runs a tiny
# downstream project against it with find_package(TensorScope), and imports
# the installed Python package.
add_test(NAME Install.Downstream
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
    "-DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project"
    "-DWORK_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary/downstream"
    "-DPYTHON=${Python3_EXECUTABLE}"
    "-DPYTHON_SITE=${TENSORSCOPE_PYTHON_SITE}"
    "-DLIBDIR=${CMAKE_INSTALL_LIBDIR}"
    "-DUSE_PARAVIEW=${TENSORSCOPE_USE_PARAVIEW}"
    "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DPVBATCH=${TENSORSCOPE_PVBATCH}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunDownstream.cmake")
set_tests_properties(Install.Downstream PROPERTIES LABELS "install" TIMEOUT 900)
