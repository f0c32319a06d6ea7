set(classes
  vtkNRoSySurfaceLICMapper
  vtkNRoSySurfaceLICOverlays)
vtk_module_add_module(TensorScope::RenderingNRoSyLIC
  CLASSES ${classes})
