set(classes
  vtkAnalyticFlowSource
  vtkABCFlowSource
  vtkBenardConvectionSource
  vtkLinearTensorFieldSource
  vtkSullivanVortexSource
  vtkTornadoSource)
vtk_module_add_module(TensorScope::FiltersSources
  CLASSES ${classes})
