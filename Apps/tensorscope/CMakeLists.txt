# The `tensorscope` command-line program. The analysis job is a library of
# its own, which the job's benchmark (Testing/Benchmarks/BenchAnalyze) links.
add_library(tensorscope_analyze STATIC
  tsCommandLine.cxx
  tsAnalyzeJob.cxx
  tsAnalyzeSummary.cxx
  tsAnalyzeSupport.cxx
  tsReaders.cxx
  tsProgressBar.cxx
  tsPicture.cxx)
target_include_directories(tensorscope_analyze PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tensorscope_analyze PUBLIC
  TensorScope::FiltersCore
  TensorScope::FiltersSources
  TensorScope::FiltersTopology
  TensorScope::FiltersStreamlines
  TensorScope::FiltersGlyphs
  TensorScope::Math
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersGeometry VTK::FiltersModeling VTK::FiltersSources
  VTK::IOLegacy VTK::IOXML VTK::IOParallelXML VTK::IOExodus VTK::IOImage
  VTK::IOParallel VTK::IOEnSight
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::RenderingAnnotation VTK::InteractionStyle)
target_compile_options(tensorscope_analyze PRIVATE ${TENSORSCOPE_WARNING_FLAGS})
target_compile_definitions(tensorscope_analyze PRIVATE TENSORSCOPE_VERSION="${PROJECT_VERSION}")
set_target_properties(tensorscope_analyze PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(tensorscope
  main.cxx
  tsLicCommand.cxx
  tsLicSurface.cxx
  tsRoSyJob.cxx
  tsRoSyPicture.cxx
  tsRoSyDesignJob.cxx)
# (the analysis library brings the filters and VTK modules it links publicly)
target_link_libraries(tensorscope PRIVATE
  tensorscope_analyze
  TensorScope::FiltersNRoSyLIC
  TensorScope::RenderingNRoSyLIC
  TensorScope::FiltersNRoSy
  TensorScope::FiltersNRoSyDesign)
target_compile_options(tensorscope PRIVATE ${TENSORSCOPE_WARNING_FLAGS})
target_compile_definitions(tensorscope PRIVATE TENSORSCOPE_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS tensorscope MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
install(TARGETS tensorscope RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
