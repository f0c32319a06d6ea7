set(classes
  vtkNRoSyBasisField
  vtkNRoSyGlyphs
  vtkNRoSyMeshSource
  vtkNRoSySeparatrices
  vtkNRoSySingularities
  vtkNRoSyStreamlines)
vtk_module_add_module(TensorScope::FiltersNRoSy
  CLASSES ${classes}
  SOURCES tsNRoSyInput.cxx
  NOWRAP_HEADERS tsNRoSyInput.h)
