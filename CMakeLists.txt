# TensorScope: tensor-field design, analysis and visualization for VTK/ParaView.
#
# One configure builds the VTK modules, their Python wrapping, the ParaView
# plugin (when ParaView is found) and the `tensorscope` command-line program.
#
#   cmake -S . -B build -DPython3_EXECUTABLE=/usr/bin/python3
#     finds ParaView 5.11 and builds everything against its bundled VTK;
#   cmake -S . -B build -DTENSORSCOPE_USE_PARAVIEW=OFF -DVTK_DIR=<vtk cmake dir>
#     builds the modules, Python package and CLI against a plain VTK.
cmake_minimum_required(VERSION 3.16)
project(TensorScope VERSION 0.1.0 LANGUAGES C CXX
  DESCRIPTION "Tensor and N-RoSy field topology for VTK and ParaView")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
include(CTest)

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(TENSORSCOPE_USE_PARAVIEW "Build against ParaView (and its plugin); OFF uses a plain VTK" ON)
option(TENSORSCOPE_WRAP_PYTHON "Wrap the modules for Python (package `tensorscope`)" ON)
option(TENSORSCOPE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(TENSORSCOPE_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

# Compiler warnings apply to the project's own targets only.
set(TENSORSCOPE_WARNING_FLAGS -Wall -Wextra)
if (TENSORSCOPE_WARNINGS_AS_ERRORS)
  list(APPEND TENSORSCOPE_WARNING_FLAGS -Werror)
endif ()

set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")

# Installed binaries find each other (lib/, bin/, the Python package and the
# plugin folder all sit under the prefix) and the VTK they were linked with.
set(CMAKE_INSTALL_RPATH "$ORIGIN;$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../../..")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

# ---------------------------------------------------------------------------
# VTK / ParaView
set(_tensorscope_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMisc CommonSystem
  FiltersCore FiltersGeneral FiltersGeometry FiltersExtraction FiltersModeling FiltersSources
  IOCore IOLegacy IOXML IOParallelXML IOExodus IOImage IOParallel IOEnSight ImagingCore
  RenderingCore RenderingOpenGL2 RenderingLICOpenGL2 glew RenderingFreeType RenderingAnnotation InteractionStyle
  ParallelCore)
if (TENSORSCOPE_USE_PARAVIEW)
  find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager)
  # ParaView's VTK: same components, found through ParaView.
  find_package(VTK REQUIRED COMPONENTS ${_tensorscope_vtk_components}
    HINTS "${ParaView_DIR}/vtk")
else ()
  find_package(VTK 9.1 REQUIRED COMPONENTS ${_tensorscope_vtk_components})
endif ()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/tsFindCholmod.cmake")

if (TENSORSCOPE_WRAP_PYTHON)
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development)
  set(TENSORSCOPE_PYTHON_SITE "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages")
endif ()

# ---------------------------------------------------------------------------
# VTK modules
set(TENSORSCOPE_CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/TensorScope")
vtk_module_find_modules(_tensorscope_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Filters")
vtk_module_find_modules(_tensorscope_rendering_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Rendering")
list(APPEND _tensorscope_module_files ${_tensorscope_rendering_module_files})
vtk_module_scan(
  MODULE_FILES        ${_tensorscope_module_files}
  REQUEST_MODULES     TensorScope::Math TensorScope::FiltersCore TensorScope::FiltersSources
                      TensorScope::FiltersTopology TensorScope::FiltersStreamlines
                      TensorScope::FiltersGlyphs TensorScope::RenderingGlyphs
                      TensorScope::FiltersNRoSyLIC TensorScope::FiltersNRoSy
                      TensorScope::FiltersNRoSyDesign TensorScope::RenderingNRoSyLIC
  PROVIDES_MODULES    TENSORSCOPE_MODULES
  WANT_BY_DEFAULT     ON
  ENABLE_TESTS        OFF
  HIDE_MODULES_FROM_CACHE ON)
vtk_module_build(
  MODULES             ${TENSORSCOPE_MODULES}
  INSTALL_EXPORT      TensorScope
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/tensorscope"
  CMAKE_DESTINATION   "${TENSORSCOPE_CMAKE_DESTINATION}"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "${PROJECT_VERSION_MAJOR}"
  USE_EXTERNAL        ON)
foreach (_module IN LISTS TENSORSCOPE_MODULES)
  if (NOT _module STREQUAL "TensorScope::Math") # header-only
    vtk_module_compile_options("${_module}" PRIVATE ${TENSORSCOPE_WARNING_FLAGS})
  endif ()
endforeach ()

if (TENSORSCOPE_WRAP_PYTHON)
  vtk_module_wrap_python(
    MODULES             ${TENSORSCOPE_MODULES}
    TARGET              TensorScope::Python
    WRAPPED_MODULES     TENSORSCOPE_PYTHON_MODULES
    INSTALL_EXPORT      TensorScopePython
    PYTHON_PACKAGE      "tensorscope"
    MODULE_DESTINATION  "${TENSORSCOPE_PYTHON_SITE}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    CMAKE_DESTINATION   "${TENSORSCOPE_CMAKE_DESTINATION}"
    INSTALL_HEADERS     OFF
    BUILD_STATIC        OFF)
  add_subdirectory(Wrapping/Python)
endif ()

# ---------------------------------------------------------------------------
# ParaView plugin
if (TENSORSCOPE_USE_PARAVIEW)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/paraview-plugin/paraview.plugin"
    PROVIDES_PLUGINS  TENSORSCOPE_PLUGINS
    ENABLE_BY_DEFAULT ON
    HIDE_PLUGINS_FROM_CACHE ON)
  paraview_plugin_build(
    PLUGINS           ${TENSORSCOPE_PLUGINS}
    TARGET            TensorScope::ParaViewPlugins
    INSTALL_EXPORT    TensorScopePlugins
    CMAKE_DESTINATION "${TENSORSCOPE_CMAKE_DESTINATION}"
    LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
    AUTOLOAD          "")
endif ()

# ---------------------------------------------------------------------------
# Command-line program, tests, benchmarks, CMake package
add_subdirectory(Apps)
add_subdirectory(cmake)
if (BUILD_TESTING)
  add_subdirectory(Testing)
  # `cmake --build build --target check`: the whole suite under an X server.
  find_program(TENSORSCOPE_XVFB_RUN xvfb-run)
  if (TENSORSCOPE_XVFB_RUN)
    set(_tensorscope_check_command "${TENSORSCOPE_XVFB_RUN}" -a "${CMAKE_CTEST_COMMAND}")
  else ()
    set(_tensorscope_check_command "${CMAKE_CTEST_COMMAND}")
  endif ()
  add_custom_target(check
    COMMAND ${_tensorscope_check_command} --output-on-failure
    WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
    USES_TERMINAL
    COMMENT "Running the TensorScope test suite")
endif ()

# A small environment script to use the build tree without installing:
#   source build/tensorscope-env.sh
configure_file(cmake/tensorscope-env.sh.in "${CMAKE_BINARY_DIR}/tensorscope-env.sh" @ONLY)

install(FILES LICENSE README.md DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/tensorscope")
