/**
 * @file tsLargeArrays.h
 * @brief VTK arrays whose storage is a huge-page buffer (tsHugePages.h):
 * large filter outputs (points, point data, cell arrays) are written once
 * right after allocation, and on Linux with transparent huge pages in
 * "madvise" mode their first touch costs about 20x less (README,
 * Performance). The array owns the buffer (VTK_DATA_ARRAY_FREE).
 */
#ifndef tsLargeArrays_h
#define tsLargeArrays_h

#include "tsHugePages.h"

#include <vtkAbstractArray.h>
#include <vtkType.h>

#include <cstddef>

namespace tensorscope
{

/// Gives @p array (a vtkAOSDataArrayTemplate, e.g. vtkDoubleArray,
/// vtkTypeInt32Array) @p tuples uninitialised tuples of @p components
/// values in a huge-page buffer. False (the array unchanged) when out of
/// memory (the array then has the tuples of an ordinary allocation, or
/// VTK's own out-of-memory error).
template <class ArrayT>
bool AllocateLargeArray(ArrayT* array, int components, vtkIdType tuples)
{
  using Value = typename ArrayT::ValueType;
  const vtkIdType values = static_cast<vtkIdType>(components) * tuples;
  void* buffer = AllocateLarge(static_cast<std::size_t>(values) * sizeof(Value));
  if (!buffer)
  {
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(tuples);
    return false;
  }
  array->SetNumberOfComponents(components);
  array->SetArray(static_cast<Value*>(buffer), values, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return true;
}

} // namespace tensorscope

#endif
