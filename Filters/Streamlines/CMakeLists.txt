set(classes
  vtkHyperstreamlines
  vtkHyperstreamlineTubes)
vtk_module_add_module(TensorScope::FiltersStreamlines
  CLASSES ${classes})
