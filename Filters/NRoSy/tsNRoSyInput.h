/**
 * @file tsNRoSyInput.h
 * @brief The shared input side of the N-RoSy filters: a vtkPolyData
 * triangle surface to a tensorscope::TriangleMesh (with its checks), the field (a
 * 3-component point array of member vectors) to representation vectors, the
 * order N (property or field data "RoSyOrder"), and a reader for the mesh
 * formats of the test data (.off, .obj, .vtp, .vtk).
 */
#ifndef tsNRoSyInput_h
#define tsNRoSyInput_h

#include "TensorScopeFiltersNRoSyModule.h"

#include "tsNRoSy.h"
#include "tsNRoSySingularities.h"
#include "tsTriangleMesh.h"

#include "vtkSmartPointer.h"

#include <functional>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkDataObject;
class vtkInformationVector;
class vtkPolyData;

namespace tensorscope
{

/// The core's "parallel for" on vtkSMPTools.
struct TENSORSCOPEFILTERSNROSY_EXPORT SMPFor
{
  void operator()(int begin, int end, const std::function<void(int, int)>& f) const;
};

/// A checked N-RoSy input.
struct NRoSyInput
{
  tensorscope::TriangleMesh Mesh;
  tensorscope::RoSyConnection Frames;
  tensorscope::RoSyField Field;
  int ZeroVectors = 0;
  std::string ArrayName;
  /// The surface Mesh and Frames were built from (PrepareNRoSyInput reuses
  /// them while the input's points and triangles are the same objects with
  /// the same modification times).
  const void* PointsObject = nullptr;
  const void* PolysObject = nullptr;
  unsigned long long PointsTime = 0, PolysTime = 0;
  bool MeshReady = false;
};

/// The points and triangles of @p input copied into @p mesh (not built; in
/// parallel). Errors: no points, NaN/Inf coordinates, cells other than
/// triangles.
TENSORSCOPEFILTERSNROSY_EXPORT std::string TrianglesFromPolyData(vtkPolyData* input, tensorscope::TriangleMesh& mesh);

/// The triangles of @p input as a tensorscope::TriangleMesh (built). Errors: no
/// points, cells other than triangles (vertices and lines are not allowed
/// either), non-manifold edges, inconsistent orientation, degenerate triangles.
TENSORSCOPEFILTERSNROSY_EXPORT std::string MeshFromPolyData(vtkPolyData* input, tensorscope::TriangleMesh& mesh);

/// The order N: @p order when > 0; 0 means field data "RoSyOrder" of
/// @p input; error when neither gives N >= 1.
TENSORSCOPEFILTERSNROSY_EXPORT std::string ResolveOrder(int order, vtkDataObject* input, int& n);

/**
 * Mesh, frames and field of input array 0 of @p self (@p selected: what
 * GetInputArrayToProcess returned, with its @p association) (a finite 3-component
 * point array of member vectors): MeshFromPolyData, ResolveOrder, array
 * checks; the mesh and frames of a previous call on @p out are reused when
 * the surface is unchanged (see NRoSyInput). Zero vectors are allowed (counted in ZeroVectors): their
 * representation vector is 0 and their angle counts as 0.
 */
TENSORSCOPEFILTERSNROSY_EXPORT std::string PrepareNRoSyInput(vtkAlgorithm* self, vtkDataArray* selected,
  int association, vtkPolyData* input, int order, NRoSyInput& out);

/// Reads a triangle mesh: .off, .obj (positions and faces; own readers),
/// .vtp, .vtk.
/// Null and @p error set on failure.
TENSORSCOPEFILTERSNROSY_EXPORT vtkSmartPointer<vtkPolyData> ReadSurfaceMesh(
  const std::string& path, std::string& error);

/// The singular triangles of @p in (vtkSMPTools over edges, triangles and
/// singularities; in triangle order for any thread count).
TENSORSCOPEFILTERSNROSY_EXPORT std::vector<tensorscope::RoSySingularity> FindSingularitiesParallel(const NRoSyInput& in);

/// Adds field data "RoSyOrder" = @p n to @p output.
TENSORSCOPEFILTERSNROSY_EXPORT void SetRoSyOrder(vtkDataObject* output, int n);

} // namespace tensorscope

#endif
