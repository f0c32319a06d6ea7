/**
 * @class   vtkRateOfStrainTensor
 * @brief   rate-of-strain tensor, vorticity and divergence of a velocity field
 *
 * vtkRateOfStrainTensor computes, from a 3-component velocity array u (point
 * or cell data, chosen with SetInputArrayToProcess), the rate-of-strain
 * tensor S = (grad u + grad u^T) / 2 (thesis 6.4.1), stored as a 9-component
 * row-major point (or cell) array. Optionally it also outputs the deviator
 * S - trace(S)/3 I, the vorticity vector curl u and the divergence
 * div u = trace(S). Gradients are those of vtkGradientFilter.
 *
 * Instead of a velocity, the input array may be a general 3x3 tensor
 * (9 components, row-major) read as a velocity gradient, or a symmetric tensor
 * (6 components XX, YY, ZZ, XY, YZ, XZ); the output is then its symmetric part
 * (and the vorticity of its antisymmetric part).
 *
 * Composite inputs (multiblock, partitioned) are processed block by block. In
 * parallel the filter asks for one extra ghost level so that gradients at
 * piece boundaries equal those of a serial run.
 *
 * @warning The input must be volumetric: a 3D grid or a data set with 3D
 * cells. Empty inputs, missing arrays, arrays with other component counts and
 * arrays with NaN/Inf values are rejected with an error.
 *
 * @sa vtkGradientFilter vtkTensorInvariants
 */
#ifndef vtkRateOfStrainTensor_h
#define vtkRateOfStrainTensor_h

#include "TensorScopeFiltersCoreModule.h"
#include "vtkDataSetAlgorithm.h"

#include <string>

class TENSORSCOPEFILTERSCORE_EXPORT vtkRateOfStrainTensor : public vtkDataSetAlgorithm
{
public:
  static vtkRateOfStrainTensor* New();
  vtkTypeMacro(vtkRateOfStrainTensor, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Name of the output rate-of-strain array. Default "RateOfStrain".
   */
  vtkSetStdStringFromCharMacro(ResultArrayName);
  vtkGetCharFromStdStringMacro(ResultArrayName);
  ///@}

  ///@{
  /**
   * Also output the deviator S - trace(S)/3 I as "<ResultArrayName>Deviator".
   * Default off.
   */
  vtkSetMacro(ComputeDeviator, bool);
  vtkGetMacro(ComputeDeviator, bool);
  vtkBooleanMacro(ComputeDeviator, bool);
  ///@}

  ///@{
  /**
   * Also output the vorticity vector (curl u) as "Vorticity". Default on.
   */
  vtkSetMacro(ComputeVorticity, bool);
  vtkGetMacro(ComputeVorticity, bool);
  vtkBooleanMacro(ComputeVorticity, bool);
  ///@}

  ///@{
  /**
   * Also output the divergence (trace of S) as "Divergence". Default on.
   */
  vtkSetMacro(ComputeDivergence, bool);
  vtkGetMacro(ComputeDivergence, bool);
  vtkBooleanMacro(ComputeDivergence, bool);
  ///@}

protected:
  vtkRateOfStrainTensor();
  ~vtkRateOfStrainTensor() override = default;

  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string ResultArrayName = "RateOfStrain";
  bool ComputeDeviator = false;
  bool ComputeVorticity = true;
  bool ComputeDivergence = true;

private:
  vtkRateOfStrainTensor(const vtkRateOfStrainTensor&) = delete;
  void operator=(const vtkRateOfStrainTensor&) = delete;
};

#endif
