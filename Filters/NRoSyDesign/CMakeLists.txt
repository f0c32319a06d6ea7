set(classes
  vtkCurvatureTensor
  vtkGeometryAwareNRoSy
  vtkNRoSyHatching
  vtkNRoSyRelaxation
  vtkNRoSyRemeshingLines
  vtkNRoSyTopologyEditor)
vtk_module_add_module(TensorScope::FiltersNRoSyDesign
  CLASSES ${classes}
  SOURCES tsNRoSyDesignOutput.cxx
  NOWRAP_HEADERS tsNRoSyDesignOutput.h)
