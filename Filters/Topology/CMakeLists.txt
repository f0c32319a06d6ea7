set(classes
  vtkDegenerateCurves
  vtkDegenerateCurveTubes
  vtkNeutralSurface
  vtkTracelessSurface)
vtk_module_add_module(TensorScope::FiltersTopology
  CLASSES ${classes}
  SOURCES tsTetrahedralMesh.cxx
  PRIVATE_HEADERS tsTetrahedralMesh.h)
