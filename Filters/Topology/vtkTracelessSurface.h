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
 * (vtkContour3DLinearGrid is threaded and keeps whichever copy of a merged
 * point a thread meets first: on tetrahedral grids the order of the points
 * and their last bits vary from run to run; the surface is the same.)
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
 * by block; ghost cells are removed before contouring (one ghost layer is
 * requested, for the fits below), so distributed pieces give the serial
 * surface.
 *
 * Noise. A measured trace carries noise, and wherever the trace's signal is
 * weak its zero set is the noise's. The surface is kept only where it is
 * significant: at the points where the trace changes across the cells
 * around them by at least MinimumSignalToNoise times the trace's noise
 * floor, the change being that of the trace's least-squares linear fit over
 * the point and its neighbours (the points of its cells), |g . (x_j - x_i)|
 * at most, so that the fit's gradient carries a fraction of the noise; a
 * triangle is kept when its three points lie on edges between such points
 * (evaluated per output point: a mask interpolated by the contouring).
 * The trace noise floor is NoiseFloor, else the input's field data
 * "TraceNoiseFloor" (vtkRateOfStrainTensor writes it: the median |trace| of
 * the noise), else estimated from the trace as white noise: its standard
 * deviation sigma (tensorscope::EstimateNoise) times 0.674, the median of
 * |N(0, 1)|, so that it too is the median |trace| of the noise.
 *
 * Missing values: points whose tensor has a NaN or Inf component take no
 * part; the surface in the cells touching them is left out.
 *
 * Field data (in parallel the whole data set's): "TraceNoiseFloor",
 * "NoiseFloorSource" (0 estimated, 1 the input's field data, 2 the
 * property), "SearchThreshold" (the change below which the surface is left
 * out: MinimumSignalToNoise x TraceNoiseFloor), "MissingCells" (cells
 * touching a missing point) and "InsignificantTriangles" (left out).
 *
 * @warning Bad input (no tensor array, a wrong component count, tensors
 * missing (NaN/Inf) everywhere, an empty or 2D data set) is rejected with an
 * error.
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

  ///@{
  /**
   * The trace's noise floor: the typical |trace| of the noise (the median).
   * Negative (the default, -1): the input's field data "TraceNoiseFloor" when
   * it has one (written by vtkRateOfStrainTensor), else estimated from the
   * trace (white noise assumed; see the class description). 0: an exact
   * field (the whole zero set is kept).
   */
  vtkSetMacro(NoiseFloor, double);
  vtkGetMacro(NoiseFloor, double);
  ///@}

  ///@{
  /**
   * The surface is kept where the trace changes across the cells around its
   * points by at least this many trace noise floors (see the class
   * description); elsewhere the zero set is the noise's. 0 keeps the whole
   * zero set. Default 3.
   */
  vtkSetClampMacro(MinimumSignalToNoise, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumSignalToNoise, double);
  ///@}

protected:
  vtkTracelessSurface();
  ~vtkTracelessSurface() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double TraceTolerance = 0.02;
  bool ComputeNormals = true;
  double NoiseFloor = -1.0;
  double MinimumSignalToNoise = 3.0;

private:
  vtkTracelessSurface(const vtkTracelessSurface&) = delete;
  void operator=(const vtkTracelessSurface&) = delete;
};

#endif
