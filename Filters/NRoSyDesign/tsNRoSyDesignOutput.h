/**
 * @file tsNRoSyDesignOutput.h
 * @brief Output helpers of the N-RoSy design filters: a field (representation
 * vectors) as a 3-component point array of member vectors (length: the
 * strength |w|, the convention of Filters/NRoSy), and scalar field data.
 */
#ifndef tsNRoSyDesignOutput_h
#define tsNRoSyDesignOutput_h

#include "TensorScopeFiltersNRoSyDesignModule.h"

#include "tsNRoSy.h"
#include "tsNRoSyStrokes.h"

#include "vtkSmartPointer.h"

#include <string>

class vtkDataObject;
class vtkDoubleArray;
class vtkPolyData;

namespace tensorscope
{

/// Member vector 0 of every vertex of @p field as a point array @p name;
/// unit length when @p normalize (a zero vector gets angle 0 in its frame,
/// the angle vtkNRoSySingularities gives zero vectors).
TENSORSCOPEFILTERSNROSYDESIGN_EXPORT vtkSmartPointer<vtkDoubleArray> FieldToArray(
  const tensorscope::RoSyConnection& frames, const tensorscope::RoSyField& field, const std::string& name, bool normalize);

/// One-value field data arrays.
TENSORSCOPEFILTERSNROSYDESIGN_EXPORT void AddFieldValue(vtkDataObject* out, const std::string& name, double v);
TENSORSCOPEFILTERSNROSYDESIGN_EXPORT void AddFieldInt(vtkDataObject* out, const std::string& name, int v);
TENSORSCOPEFILTERSNROSYDESIGN_EXPORT void AddFieldString(
  vtkDataObject* out, const std::string& name, const std::string& v);

/// Strokes as polylines of @p out (points and lines replaced) with cell
/// data Family, IsSeparatrix, SingularityId, StartEnd, EndEnd
/// (tensorscope::RoSyStrokeEnd codes) and point data Normals (the normal
/// of the triangle under each point: renderers lift the lines off the
/// surface along it).
TENSORSCOPEFILTERSNROSYDESIGN_EXPORT void StrokesToPolyData(const tensorscope::TriangleMesh& mesh,
  const std::vector<tensorscope::RoSyStroke>& strokes, vtkPolyData* out);

} // namespace tensorscope

#endif
