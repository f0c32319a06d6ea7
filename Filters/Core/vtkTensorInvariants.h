/**
 * @class   vtkTensorInvariants
 * @brief   eigenvalues, eigenvectors and invariants of a symmetric tensor field
 *
 * vtkTensorInvariants reads a tensor array (point or cell data, 9 components
 * row-major as VTK stores tensors, or 6 components in ParaView's symmetric
 * order XX, YY, ZZ, XY, YZ, XZ; chosen with SetInputArrayToProcess, default the
 * active point tensors) and adds, for its symmetric part T:
 *
 * - "Eigenvalues" (3 components, lambda1 >= lambda2 >= lambda3) and
 *   "MajorEigenvector", "MediumEigenvector", "MinorEigenvector" (unit vectors
 *   forming a right-handed frame; see ComputeEigenvectors);
 * - "Trace", "Magnitude" (||T||), "DeviatorMagnitude" (||T - trace/3 I||);
 * - "Mode": the skewness of the eigenvalues, eq. 2.18 (+1 linear degenerate,
 *   0 neutral, -1 planar degenerate);
 * - "LuneRho", "LuneTheta", "LunePhi": coordinates on the eigenvalue manifold
 *   of section 6.1.1 (rho the magnitude; theta -1 linear degenerate, 0 neutral,
 *   +1 planar degenerate; phi -1 / +1 isotropic contraction / expansion, 0
 *   traceless; see ComputeLuneCoordinates);
 * - "LPTypeAngle": t = 2 atan((lambda1 - lambda2)/(lambda2 - lambda3)) - pi/2,
 *   eq. 5.1 (+pi/2 linear, 0 neutral, -pi/2 planar);
 * - "Discriminant": eq. 2.22 of the deviator, zero exactly at degenerate
 *   tensors (equal to ||A||^6/2 - 27 det(A)^2 for the deviator A);
 * - "DeviatorDeterminant": det(A), zero on the neutral surface;
 * - "TensorClass": 0 neutral, 1 linear, 2 planar (thesis 2.2.1: the sign of
 *   the deviator's medium eigenvalue; see NeutralTolerance).
 *
 * The eigen-solver stays accurate at and near repeated eigenvalues (see
 * tsSymmetricTensor.h). Computation is parallel (vtkSMPTools) and its result
 * does not depend on the number of threads. Composite inputs are processed
 * block by block.
 *
 * Missing values: a tensor with a NaN or Inf component gets NaN invariants
 * and class -1 (masked regions of measured data are not a reason to refuse
 * the data set).
 *
 * @warning Empty inputs, missing arrays, arrays with other than 6 or 9
 * components and arrays whose values are all missing are rejected with an
 * error.
 *
 * @sa vtkRateOfStrainTensor vtkTensorGlyph
 */
#ifndef vtkTensorInvariants_h
#define vtkTensorInvariants_h

#include "TensorScopeFiltersCoreModule.h"
#include "vtkDataSetAlgorithm.h"

class TENSORSCOPEFILTERSCORE_EXPORT vtkTensorInvariants : public vtkDataSetAlgorithm
{
public:
  static vtkTensorInvariants* New();
  vtkTypeMacro(vtkTensorInvariants, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of the "TensorClass" output array.
  enum TensorClasses
  {
    NEUTRAL = 0,
    LINEAR = 1,
    PLANAR = 2
  };

  ///@{
  /**
   * Output the three eigenvector arrays. Default on.
   */
  vtkSetMacro(ComputeEigenvectors, bool);
  vtkGetMacro(ComputeEigenvectors, bool);
  vtkBooleanMacro(ComputeEigenvectors, bool);
  ///@}

  ///@{
  /**
   * Output the eigenvalue-manifold coordinates LuneRho, LuneTheta, LunePhi.
   * Default on.
   */
  vtkSetMacro(ComputeLuneCoordinates, bool);
  vtkGetMacro(ComputeLuneCoordinates, bool);
  vtkBooleanMacro(ComputeLuneCoordinates, bool);
  ///@}

  ///@{
  /**
   * Relative tolerance of the neutral class: a tensor is classified neutral
   * when |(lambda1 - lambda2) - (lambda2 - lambda3)| <= NeutralTolerance *
   * (lambda1 - lambda3); isotropic tensors are always neutral. Default 1e-6.
   */
  vtkSetClampMacro(NeutralTolerance, double, 0.0, 1.0);
  vtkGetMacro(NeutralTolerance, double);
  ///@}

protected:
  vtkTensorInvariants();
  ~vtkTensorInvariants() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool ComputeEigenvectors = true;
  bool ComputeLuneCoordinates = true;
  double NeutralTolerance = 1e-6;

private:
  vtkTensorInvariants(const vtkTensorInvariants&) = delete;
  void operator=(const vtkTensorInvariants&) = delete;
};

#endif
