set(classes
  vtkDegenerateCurves
  vtkDegenerateCurveTubes)
vtk_module_add_module(TensorScope::FiltersTopology
  CLASSES ${classes})
