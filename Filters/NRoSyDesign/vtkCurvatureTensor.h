/**
 * @class   vtkCurvatureTensor
 * @brief   discrete curvature tensor of a triangle mesh (Meyer et al.), principal curvatures and directions, (rho, phi, theta) of eq. 3.17
 *
 * See tsCurvatureTensor.h for the method: mixed Voronoi areas, cotangent
 * mean curvature normal, angle-deficit Gauss curvature, principal
 * directions from the least-squares tensor of the edges' normal curvatures.
 * Curvatures are signed against the angle-weighted vertex normals (positive
 * on a sphere whose triangles are oriented outwards). With TensorSmoothing
 * the tensors are averaged over that many area-weighted one-ring passes
 * (the traceless part transported with the connection), which steadies the
 * directions of coarse or noisy meshes.
 *
 * Output: the input with point arrays
 *  - CurvatureTensor (9 components, T = k1 e1 e1^T + k2 e2 e2^T),
 *  - PrincipalCurvatures (2: k1 >= k2), MaximumDirection, MinimumDirection
 *    (3 each, unit), MeanCurvature, GaussCurvature,
 *  - Rho, Phi, Theta (eq. 3.17: rho = |(k1, k2)|, phi = atan((k1+k2)/(k1-k2))
 *    in [-pi/2, pi/2], theta in [0, pi) in the vertex frame of Filters/NRoSy),
 *  - SurfaceClass (int, Fig. 3.9: 0 planar (rho < PlanarThreshold),
 *    1 elliptic (|phi| > 3pi/8), 2 hyperbolic (|phi| < pi/8), 3 cylindrical),
 *  - with OutputRoSyOrder 2 or 4: "RoSyField", the N-RoSy of the principal
 *    directions (2: line field of the maximum direction; 4: the cross field of
 *    both, Hertzmann-Zorin), unit length; field data RoSyOrder. With
 *    SmoothRoSyField the N-RoSy is relaxed globally (tsNRoSyRelaxation.h)
 *    with every vertex a soft constraint of weight SmoothingWeight times its
 *    anisotropy (|k1 - k2| over the largest, at least 1e-3), so umbilic and
 *    flat regions follow their neighbours.
 *
 * Errors: no triangles, non-manifold, inconsistently oriented, degenerate
 * triangles.
 *
 * @sa vtkGeometryAwareNRoSy
 */
#ifndef vtkCurvatureTensor_h
#define vtkCurvatureTensor_h

#include "TensorScopeFiltersNRoSyDesignModule.h"
#include "vtkPolyDataAlgorithm.h"

class TENSORSCOPEFILTERSNROSYDESIGN_EXPORT vtkCurvatureTensor : public vtkPolyDataAlgorithm
{
public:
  static vtkCurvatureTensor* New();
  vtkTypeMacro(vtkCurvatureTensor, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** delta of Fig. 3.9 (1/length). Default 0: 0.1 / bounding-box diagonal. */
  vtkSetClampMacro(PlanarThreshold, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(PlanarThreshold, double);
  ///@}

  ///@{
  /** Area-weighted one-ring smoothing passes over the curvature tensors
   * (tsCurvatureTensor.h, SmoothCurvature); every output array comes from
   * the smoothed tensors. Default 0: the per-vertex tensors of Meyer et al.
   * (vtkGeometryAwareNRoSy uses 2 for its constraints). */
  vtkSetClampMacro(TensorSmoothing, int, 0, 1000);
  vtkGetMacro(TensorSmoothing, int);
  ///@}

  ///@{
  /** 0 (default): no N-RoSy output; 2: principal line field; 4: cross field. */
  vtkSetMacro(OutputRoSyOrder, int);
  vtkGetMacro(OutputRoSyOrder, int);
  ///@}

  ///@{
  /** Smooth the principal N-RoSy globally. Default off. */
  vtkSetMacro(SmoothRoSyField, bool);
  vtkGetMacro(SmoothRoSyField, bool);
  vtkBooleanMacro(SmoothRoSyField, bool);
  ///@}

  ///@{
  /** Soft-constraint weight of the smoothing. Default 0.1. */
  vtkSetClampMacro(SmoothingWeight, double, 1e-6, 1e6);
  vtkGetMacro(SmoothingWeight, double);
  ///@}

protected:
  vtkCurvatureTensor() = default;
  ~vtkCurvatureTensor() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double PlanarThreshold = 0.0;
  int TensorSmoothing = 0;
  int OutputRoSyOrder = 0;
  bool SmoothRoSyField = false;
  double SmoothingWeight = 0.1;

private:
  vtkCurvatureTensor(const vtkCurvatureTensor&) = delete;
  void operator=(const vtkCurvatureTensor&) = delete;
};

#endif
