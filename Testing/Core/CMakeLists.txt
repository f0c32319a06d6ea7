# Unit tests of the VTK-free math core (Filters/Math: header-only C++17 on
# Eigen). Two ways to build them:
#
#  - from the main build (Testing/CMakeLists.txt adds this folder after
#    find_package(GTest)); the headers come with the TensorScope::Math target;
#  - on their own, e.g. under sanitizers:
#      cmake -S Testing/Core -B build-core-asan -DCMAKE_BUILD_TYPE=Debug \
#        -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all"
#      cmake --build build-core-asan -j2
#      ctest --test-dir build-core-asan --output-on-failure
#
# Test names start with "Core.". The randomised eigen-decomposition test runs
# 10^6 tensors; builds with AddressSanitizer run a fifth of that. The
# environment variable TENSORSCOPE_CORE_TEST_SCALE (a factor, e.g. 0.1), or
# the CMake variable of the same name, which sets it for ctest, overrides this.
if (CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.16)
  project(TensorScopeCoreTests C CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif ()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(GTest REQUIRED)
  enable_testing()

  add_library(tensorscope_core_math INTERFACE)
  target_include_directories(tensorscope_core_math
    INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/../../Filters/Math")
  target_link_libraries(tensorscope_core_math INTERFACE Eigen3::Eigen)
  include("${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/tsFindCholmod.cmake")
  tensorscope_use_cholmod(tensorscope_core_math INTERFACE)
  set(_core_math_target tensorscope_core_math)
  set(_core_warning_flags -Wall -Wextra)
else ()
  set(_core_math_target TensorScope::Math)
  set(_core_warning_flags ${TENSORSCOPE_WARNING_FLAGS})
endif ()

include(GoogleTest)

add_executable(TensorScopeCoreTests
  TestCoreTensor.cxx
  TestCoreFlows.cxx
  TestCoreDegenerate.cxx
  TestCoreNeutral.cxx
  TestCoreHyperstreamlines.cxx
  TestCoreCurves.cxx
  TestCoreGlyphs.cxx
  TestCoreNRoSy.cxx
  TestCoreNRoSyLIC.cxx
  TestCoreNRoSyDesign.cxx
  TestCoreNRoSyStrokes.cxx
  TestCoreHugePages.cxx
  TestCoreNoise.cxx
  TestCoreSmoothing.cxx)
target_link_libraries(TensorScopeCoreTests
  PRIVATE ${_core_math_target} GTest::gtest GTest::gtest_main)
target_compile_options(TensorScopeCoreTests PRIVATE ${_core_warning_flags})
# Real meshes for the tests that use them (they skip when the folder is
# absent); TENSORSCOPE_DATA in the environment overrides it.
if (NOT DEFINED TENSORSCOPE_SHARED_DATA)
  set(TENSORSCOPE_SHARED_DATA "${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/data")
endif ()
target_compile_definitions(TensorScopeCoreTests PRIVATE
  TENSORSCOPE_SHARED_DATA_DIR="${TENSORSCOPE_SHARED_DATA}")

set(_core_test_properties LABELS "core" TIMEOUT 600)
if (DEFINED TENSORSCOPE_CORE_TEST_SCALE)
  list(APPEND _core_test_properties
    ENVIRONMENT "TENSORSCOPE_CORE_TEST_SCALE=${TENSORSCOPE_CORE_TEST_SCALE}")
endif ()
# The data folder is compiled in (above), so TENSORSCOPE_TEST_ENVIRONMENT is
# not needed (and a list-valued ENVIRONMENT does not survive
# gtest_discover_tests).
gtest_discover_tests(TensorScopeCoreTests
  TEST_PREFIX "Core."
  DISCOVERY_TIMEOUT 120
  PROPERTIES ${_core_test_properties})
