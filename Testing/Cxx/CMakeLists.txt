# C++ tests of the VTK filters and sources (Google Test).
add_executable(TensorScopeFilterTests
  TestSources.cxx
  TestRateOfStrainTensor.cxx
  TestTensorInvariants.cxx
  TestTensorSmoothing.cxx
  TestBadInput.cxx
  TestComposite.cxx
  TestDegenerateCurves.cxx
  TestNoise.cxx
  TestSurfaces.cxx
  TestHyperstreamlines.cxx
  TestGlyphs.cxx
  TestNRoSy.cxx)
target_link_libraries(TensorScopeFilterTests PRIVATE
  TensorScope::FiltersCore TensorScope::FiltersSources TensorScope::FiltersTopology TensorScope::FiltersStreamlines TensorScope::FiltersGlyphs
  TensorScope::FiltersNRoSy
  TensorScope::Math
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources
  GTest::gtest GTest::gtest_main)
target_compile_options(TensorScopeFilterTests PRIVATE ${TENSORSCOPE_WARNING_FLAGS})
include(GoogleTest)
# (one variable: a list-valued ENVIRONMENT does not survive gtest_discover_tests)
gtest_discover_tests(TensorScopeFilterTests
  TEST_PREFIX "Filters."
  PROPERTIES LABELS "cxx" ENVIRONMENT "TENSORSCOPE_DATA=${TENSORSCOPE_SHARED_DATA}")

# N-RoSy LIC (thesis 4.1, 4.2): vtkNRoSyLIC2D and its regression image.
add_executable(TensorScopeNRoSyLICTests TestNRoSyLIC.cxx)
target_link_libraries(TensorScopeNRoSyLICTests PRIVATE
  TensorScope::FiltersNRoSyLIC TensorScope::Math
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonSystem VTK::IOImage
  GTest::gtest GTest::gtest_main)
target_compile_options(TensorScopeNRoSyLICTests PRIVATE ${TENSORSCOPE_WARNING_FLAGS})
target_compile_definitions(TensorScopeNRoSyLICTests PRIVATE
  TENSORSCOPE_BASELINE_DIR="${TENSORSCOPE_BASELINE_DIR}"
  TENSORSCOPE_TEST_TEMP="${TENSORSCOPE_TEST_TEMP}")
gtest_discover_tests(TensorScopeNRoSyLICTests
  TEST_PREFIX "Filters."
  PROPERTIES LABELS "cxx")

# N-RoSy design filters (Filters/NRoSyDesign), a separate executable.
add_executable(TensorScopeNRoSyDesignTests TestNRoSyDesign.cxx)
target_link_libraries(TensorScopeNRoSyDesignTests PRIVATE
  TensorScope::FiltersNRoSyDesign TensorScope::FiltersNRoSy TensorScope::Math
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonTransforms
  VTK::FiltersCore VTK::FiltersGeneral
  GTest::gtest GTest::gtest_main)
target_compile_options(TensorScopeNRoSyDesignTests PRIVATE ${TENSORSCOPE_WARNING_FLAGS})
gtest_discover_tests(TensorScopeNRoSyDesignTests
  TEST_PREFIX "Filters."
  PROPERTIES LABELS "cxx" ENVIRONMENT "TENSORSCOPE_DATA=${TENSORSCOPE_SHARED_DATA}")

# vtkNRoSySurfaceLICMapper (Rendering/NRoSyLIC): defaults, PrintSelf, bad
# input (the rendering case needs an X display: xvfb-run; skips without).
add_executable(TensorScopeNRoSySurfaceLICTests TestNRoSySurfaceLICMapper.cxx)
target_link_libraries(TensorScopeNRoSySurfaceLICTests PRIVATE
  TensorScope::RenderingNRoSyLIC TensorScope::FiltersNRoSy
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::RenderingCore VTK::RenderingOpenGL2
  GTest::gtest GTest::gtest_main)
target_compile_options(TensorScopeNRoSySurfaceLICTests PRIVATE ${TENSORSCOPE_WARNING_FLAGS})
vtk_module_autoinit(TARGETS TensorScopeNRoSySurfaceLICTests MODULES VTK::RenderingOpenGL2)
gtest_discover_tests(TensorScopeNRoSySurfaceLICTests
  TEST_PREFIX "Rendering."
  PROPERTIES LABELS "cxx;rendering")
