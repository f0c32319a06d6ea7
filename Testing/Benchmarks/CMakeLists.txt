# Benchmarks (Google Benchmark). Not tests: run them by hand, e.g.
#   build/bin/BenchFlowToTensors
find_package(benchmark REQUIRED)
add_executable(BenchFlowToTensors BenchFlowToTensors.cxx)
target_link_libraries(BenchFlowToTensors PRIVATE
  TensorScope::FiltersCore TensorScope::FiltersSources
  VTK::CommonCore VTK::CommonDataModel benchmark::benchmark)
target_compile_options(BenchFlowToTensors PRIVATE ${TENSORSCOPE_WARNING_FLAGS})

add_executable(BenchDegenerateCurves BenchDegenerateCurves.cxx)
target_link_libraries(BenchDegenerateCurves PRIVATE
  TensorScope::FiltersCore TensorScope::FiltersSources TensorScope::FiltersTopology
  VTK::CommonCore VTK::CommonDataModel benchmark::benchmark)
target_compile_options(BenchDegenerateCurves PRIVATE ${TENSORSCOPE_WARNING_FLAGS})

add_executable(BenchSurfaces BenchSurfaces.cxx)
target_link_libraries(BenchSurfaces PRIVATE
  TensorScope::FiltersCore TensorScope::FiltersSources TensorScope::FiltersTopology
  TensorScope::Math
  VTK::CommonCore VTK::CommonDataModel benchmark::benchmark)
target_compile_options(BenchSurfaces PRIVATE ${TENSORSCOPE_WARNING_FLAGS})
# The main job on the shared real data and a noisy 10^6-tetrahedron flow:
#   TENSORSCOPE_DATA=../shared/data build/bin/BenchAnalyze
add_executable(BenchAnalyze BenchAnalyze.cxx)
target_link_libraries(BenchAnalyze PRIVATE tensorscope_analyze benchmark::benchmark)
target_compile_options(BenchAnalyze PRIVATE ${TENSORSCOPE_WARNING_FLAGS})
vtk_module_autoinit(TARGETS BenchAnalyze MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)

add_executable(BenchHyperstreamlines BenchHyperstreamlines.cxx)
target_link_libraries(BenchHyperstreamlines PRIVATE
  TensorScope::FiltersCore TensorScope::FiltersSources TensorScope::FiltersStreamlines
  VTK::CommonCore VTK::CommonDataModel benchmark::benchmark)
target_compile_options(BenchHyperstreamlines PRIVATE ${TENSORSCOPE_WARNING_FLAGS})
add_executable(BenchGlyphs BenchGlyphs.cxx)
target_link_libraries(BenchGlyphs PRIVATE
  TensorScope::FiltersGlyphs
  VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::FiltersCore VTK::FiltersSources
  benchmark::benchmark)
target_compile_options(BenchGlyphs PRIVATE ${TENSORSCOPE_WARNING_FLAGS})
add_executable(BenchGlyphMapper BenchGlyphMapper.cxx)
target_link_libraries(BenchGlyphMapper PRIVATE
  TensorScope::FiltersGlyphs TensorScope::RenderingGlyphs
  VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::RenderingCore VTK::RenderingOpenGL2
  benchmark::benchmark)
target_compile_options(BenchGlyphMapper PRIVATE ${TENSORSCOPE_WARNING_FLAGS})

add_executable(BenchNRoSyLIC BenchNRoSyLIC.cxx)
target_link_libraries(BenchNRoSyLIC PRIVATE
  TensorScope::FiltersNRoSyLIC TensorScope::Math
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel benchmark::benchmark)
target_compile_options(BenchNRoSyLIC PRIVATE ${TENSORSCOPE_WARNING_FLAGS})
add_executable(BenchNRoSy BenchNRoSy.cxx)
target_link_libraries(BenchNRoSy PRIVATE
  TensorScope::FiltersNRoSy TensorScope::Math
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel benchmark::benchmark)
target_compile_options(BenchNRoSy PRIVATE ${TENSORSCOPE_WARNING_FLAGS})

# N-RoSy design (VTK-free core): relaxation on the subdivided bunny, one
# cancellation edit. TENSORSCOPE_DATA=... build/bin/BenchNRoSyDesign
add_executable(BenchNRoSyDesign BenchNRoSyDesign.cxx)
target_link_libraries(BenchNRoSyDesign PRIVATE TensorScope::Math benchmark::benchmark)
target_compile_options(BenchNRoSyDesign PRIVATE ${TENSORSCOPE_WARNING_FLAGS})

# N-RoSy LIC on surfaces (GPU mapper, ours vs naive): xvfb-run -a build/bin/BenchNRoSySurfaceLIC
add_executable(BenchNRoSySurfaceLIC BenchNRoSySurfaceLIC.cxx)
target_link_libraries(BenchNRoSySurfaceLIC PRIVATE
  TensorScope::RenderingNRoSyLIC TensorScope::Math
  VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::RenderingCore VTK::RenderingOpenGL2
  benchmark::benchmark)
target_compile_options(BenchNRoSySurfaceLIC PRIVATE ${TENSORSCOPE_WARNING_FLAGS})
