# The `tensorscope` Python package: the wrapped modules plus __init__.py,
# which imports every wrapped class into the package namespace.
set(_imports "")
foreach (_module IN LISTS TENSORSCOPE_PYTHON_MODULES)
  vtk_module_get_property("${_module}" PROPERTY LIBRARY_OUTPUT_NAME VARIABLE _library)
  if (NOT _library)
    vtk_module_get_property("${_module}" PROPERTY OUTPUT_NAME VARIABLE _library)
  endif ()
  string(APPEND _imports "from .${_library} import *  # ${_module}\n")
endforeach ()
set(TENSORSCOPE_PYTHON_IMPORTS "${_imports}")
set(TENSORSCOPE_VERSION "${PROJECT_VERSION}")
configure_file(tensorscope/__init__.py.in
  "${CMAKE_BINARY_DIR}/${TENSORSCOPE_PYTHON_SITE}/tensorscope/__init__.py" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/${TENSORSCOPE_PYTHON_SITE}/tensorscope/__init__.py"
  DESTINATION "${TENSORSCOPE_PYTHON_SITE}/tensorscope" COMPONENT python)
# N-RoSy LIC on surfaces for pvbatch / pvpython scripts (thesis 4.1.3).
configure_file(tensorscope/nrosy_surface_lic.py
  "${CMAKE_BINARY_DIR}/${TENSORSCOPE_PYTHON_SITE}/tensorscope/nrosy_surface_lic.py" COPYONLY)
install(FILES "${CMAKE_BINARY_DIR}/${TENSORSCOPE_PYTHON_SITE}/tensorscope/nrosy_surface_lic.py"
  DESTINATION "${TENSORSCOPE_PYTHON_SITE}/tensorscope" COMPONENT python)
# Pictures of the N-RoSy design applications (thesis 3.5).
configure_file(tensorscope/nrosy_pictures.py
  "${CMAKE_BINARY_DIR}/${TENSORSCOPE_PYTHON_SITE}/tensorscope/nrosy_pictures.py" COPYONLY)
install(FILES "${CMAKE_BINARY_DIR}/${TENSORSCOPE_PYTHON_SITE}/tensorscope/nrosy_pictures.py"
  DESTINATION "${TENSORSCOPE_PYTHON_SITE}/tensorscope" COMPONENT python)
