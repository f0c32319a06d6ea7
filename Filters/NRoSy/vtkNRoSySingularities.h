/**
 * @class   vtkNRoSySingularities
 * @brief   singularities of an N-RoSy field on a triangle mesh, with fractional index k/N
 *
 * The input is a vtkPolyData of triangles with a 3-component point array
 * (input array 0): one tangent member vector per vertex whose length is the
 * strength R (thesis 3.2.3). The order N is the Order property or, when it
 * is 0, the input's field data "RoSyOrder".
 *
 * Every triangle gets an integer k from the winding of the representation
 * vector (R cos N theta, R sin N theta) along its edges, compared through
 * the parallel transport of the per-vertex tangent frames (eq. 3.16), plus N
 * times the triangle's holonomy (thesis 3.2.1, 3.2.3). k is computed from
 * integers only, so over a closed mesh the indices sum exactly to the Euler
 * characteristic (Poincare-Hopf, eq. 3.7-3.8). A triangle with k != 0
 * holds a singularity of index k/N, placed at the zero of the linear
 * representation field inside it.
 *
 * Output: one vertex per singularity with point arrays Index (k/N),
 * IndexNumerator (k), Order (N), Sign (-1, +1), TriangleId and Jacobian (the
 * 2x2 linearization of the representation field in the triangle's frame,
 * row-major); field data IndexSum, IndexNumeratorSum, EulerCharacteristic,
 * TransportEulerCharacteristic (minus the sum of the triangles' holonomy
 * integers: the index sum is always N times it, and it equals chi on closed
 * meshes whose one-rings project onto their tangent planes without folding;
 * a warning says when it does not), BoundaryEdges, ZeroVectors and RoSyOrder.
 *
 * The prepared mesh (checks, edge map, normals, frames) is kept and reused
 * while the input's points and triangles are the same, unmodified objects:
 * a new field on the same surface costs only the index computation.
 *
 * @warning On meshes with boundary the indices of the interior triangles are
 * computed the same way; their sum then also depends on the field along the
 * boundary and is not chi in general. Zero member vectors count as angle 0
 * (the sum stays exact); the number of such vertices is reported.
 *
 * @sa vtkNRoSySeparatrices vtkNRoSyBasisField
 */
#ifndef vtkNRoSySingularities_h
#define vtkNRoSySingularities_h

#include "TensorScopeFiltersNRoSyModule.h"
#include "vtkPolyDataAlgorithm.h"

class vtkNRoSySingularitiesInternals;

class TENSORSCOPEFILTERSNROSY_EXPORT vtkNRoSySingularities : public vtkPolyDataAlgorithm
{
public:
  static vtkNRoSySingularities* New();
  vtkTypeMacro(vtkNRoSySingularities, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Order N of the field; 0 (the default) takes field data "RoSyOrder". */
  vtkSetMacro(Order, int);
  vtkGetMacro(Order, int);
  ///@}

protected:
  vtkNRoSySingularities();
  ~vtkNRoSySingularities() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Order = 0;

private:
  // The prepared mesh (edge map, normals, frames), reused while the input
  // surface is unchanged (only the field changes, e.g. during design).
  vtkNRoSySingularitiesInternals* Internals;
  vtkNRoSySingularities(const vtkNRoSySingularities&) = delete;
  void operator=(const vtkNRoSySingularities&) = delete;
};

#endif
