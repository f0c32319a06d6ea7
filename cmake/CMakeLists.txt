# The installable CMake package: find_package(TensorScope) in a downstream
# project gives the TensorScope::<Module> targets.
include(CMakePackageConfigHelpers)
set(TENSORSCOPE_VTK_DIR "${VTK_DIR}")
# The VTK components the modules depend on (public and private), for the
# package config's find_dependency(VTK).
set(_components "")
foreach (_module IN LISTS TENSORSCOPE_MODULES)
  foreach (_kind IN ITEMS depends private_depends)
    # Recorded by vtk_module_scan from the vtk.module files.
    get_property(_deps GLOBAL PROPERTY "_vtk_module_${_module}_${_kind}")
    foreach (_dep IN LISTS _deps)
      if (_dep MATCHES "^VTK::(.*)$")
        list(APPEND _components "${CMAKE_MATCH_1}")
      endif ()
    endforeach ()
  endforeach ()
endforeach ()
list(REMOVE_DUPLICATES _components)
string(REPLACE ";" " " TENSORSCOPE_VTK_LINK_COMPONENTS "${_components}")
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
