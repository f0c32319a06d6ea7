# The installable CMake package: find_package(TensorScope) in a downstream
# project gives the TensorScope::<Module> targets.
include(CMakePackageConfigHelpers)
set(TENSORSCOPE_VTK_DIR "${VTK_DIR}")
configure_package_config_file(TensorScopeConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${TENSORSCOPE_CMAKE_DESTINATION}/TensorScopeConfig.cmake"
  INSTALL_DESTINATION "${TENSORSCOPE_CMAKE_DESTINATION}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${TENSORSCOPE_CMAKE_DESTINATION}/TensorScopeConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
vtk_module_export_find_packages(
  CMAKE_DESTINATION "${TENSORSCOPE_CMAKE_DESTINATION}"
  FILE_NAME         "TensorScope-vtk-module-find-packages.cmake"
  MODULES           ${TENSORSCOPE_MODULES})
install(FILES
  "${CMAKE_BINARY_DIR}/${TENSORSCOPE_CMAKE_DESTINATION}/TensorScopeConfig.cmake"
  "${CMAKE_BINARY_DIR}/${TENSORSCOPE_CMAKE_DESTINATION}/TensorScopeConfigVersion.cmake"
  DESTINATION "${TENSORSCOPE_CMAKE_DESTINATION}")
