set(classes
  vtkTracelessGlyphMapper)
vtk_module_add_module(TensorScope::RenderingGlyphs
  CLASSES ${classes})
