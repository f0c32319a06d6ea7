set(classes
  vtkTracelessSuperquadricGlyphs)
vtk_module_add_module(TensorScope::FiltersGlyphs
  CLASSES ${classes})
