set(classes
  vtkNRoSyLIC2D)
vtk_module_add_module(TensorScope::FiltersNRoSyLIC
  CLASSES ${classes})
