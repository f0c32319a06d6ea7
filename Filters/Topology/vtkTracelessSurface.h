/**
 * @class   vtkTracelessSurface
 * @brief   the traceless surface of a 3D symmetric tensor field: where trace(T) = 0
 *
 * vtkTracelessSurface extracts the zero set of the trace of a tensor field
 * (9- or 6-component point array, chosen with SetInputArrayToProcess; default
 * the active point tensors): the surface that separates isotropic expansion
 * from contraction (thesis 6.1.1: the traceless bisector phi = 0 of the
 * eigenvalue manifold). The trace of a piecewise-linear field is linear in each
 * cell, so the surface is a plane inside each tetrahedron; it is extracted by
 * VTK's contouring of a "Trace" point array: vtkFlyingEdges3D on images,
 * vtkContour3DLinearGrid on tetrahedral grids, vtkContourFilter otherwise.
 * The input tensors are interpolated to the surface.
 *
 * Output (vtkPolyData, triangles with normals). Point data: "Tensor" (the
 * interpolated symmetric tensor), "Trace" (about 0), "Magnitude",
 * "Determinant", "Mode" (eq. 2.18; the active scalar: the surface is meant to
 * be colored by mode, thesis 6.1.1), "DeviatorMagnitude", "Normals".
 *
 * The rate of strain of an incompressible (divergence-free) flow, e.g. the ABC
 * or Sullivan flows, is traceless everywhere: there is no surface but a
 * traceless volume. When |trace| stays below TraceTolerance times the largest
 * tensor magnitude at every point, the filter warns and outputs nothing
 * instead of contouring rounding noise. Composite inputs are processed block
 * by block; ghost cells are removed before contouring, so distributed pieces
 * give the serial surface.
 *
 * @warning Bad input (no tensor array, a wrong component count, NaN/Inf
 * tensors, an empty or 2D data set) is rejected with an error.
 *
 * @sa vtkNeutralSurface vtkTensorInvariants
 */
#ifndef vtkTracelessSurface_h
#define vtkTracelessSurface_h

#include "TensorScopeFiltersTopologyModule.h"
#include "vtkPolyDataAlgorithm.h"

class TENSORSCOPEFILTERSTOPOLOGY_EXPORT vtkTracelessSurface : public vtkPolyDataAlgorithm
{
public:
  static vtkTracelessSurface* New();
  vtkTypeMacro(vtkTracelessSurface, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The field is reported as traceless everywhere (a warning, empty output)
   * when |trace| <= TraceTolerance * max ||T|| at every point (max over the
   * whole, possibly distributed, data set). Default 0.02: the discrete
   * divergence of a sampled incompressible flow is a truncation error, O(h^2):
   * for the Sullivan vortex 0.9% of the largest strain at 32^3, 0.2% at 64^3.
   */
  vtkSetClampMacro(TraceTolerance, double, 0.0, 1.0);
  vtkGetMacro(TraceTolerance, double);
  ///@}

  ///@{
  /** Compute point normals. Default on. */
  vtkSetMacro(ComputeNormals, bool);
  vtkGetMacro(ComputeNormals, bool);
  vtkBooleanMacro(ComputeNormals, bool);
  ///@}

protected:
  vtkTracelessSurface();
  ~vtkTracelessSurface() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double TraceTolerance = 0.02;
  bool ComputeNormals = true;

private:
  vtkTracelessSurface(const vtkTracelessSurface&) = delete;
  void operator=(const vtkTracelessSurface&) = delete;
};

#endif
