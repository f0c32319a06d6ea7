set(classes
  vtkRateOfStrainTensor
  vtkTensorInvariants
  vtkTensorSmoothing)
vtk_module_add_module(TensorScope::FiltersCore
  CLASSES ${classes}
  SOURCES tsFilterSupport.cxx tsNoiseEstimate.cxx
  NOWRAP_HEADERS tsFilterSupport.h tsLargeArrays.h tsNoiseEstimate.h)
