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
 * Scale (SmoothingWidth > 0): the velocity gradient is the linear part of
 * the Gaussian-weighted least-squares quadratic fit around every point
 * (second-order normalized convolution, tsLocalPolynomialFit.h), of standard
 * deviation SmoothingWidth cells: in index units on image data, rectilinear
 * and structured grids (the fit of the coordinates gives the Jacobian, so
 * the chain rule is exact for linear fields), SmoothingWidth times the mean
 * edge length of the cells on other data sets. Inside the data it equals the
 * linear fit's gradient and averages white noise over about
 * (2 sqrt(pi) s)^3 samples; at boundaries, walls and holes it stays exact
 * for quadratic fields, where the linear fit would give the slope of the
 * neighbours' centroid and smoothing then differencing would bend even
 * linear fields.
 *
 * Noise (EstimateNoise, on by default): the velocity's white-noise level is
 * estimated from the data before it is differentiated (tsNoiseEstimate.h:
 * fourth differences on grids, quadratic-fit residuals elsewhere) and
 * pushed through the very same gradient (a synthetic white noise of that
 * level, hashed from the point positions, differentiated like the
 * velocity): field data "VelocityNoise" (its standard deviation), "NoiseFloor"
 * (the median spectral norm of the noise's rate-of-strain deviator, which the
 * topology filters take as their noise floor) and "TraceNoiseFloor" (the
 * median |trace| of the noise's rate of strain, for vtkTracelessSurface). For
 * a tensor input the levels come from its independent components.
 *
 * Missing values: velocity tuples with a NaN or Inf component are missing
 * (masked solid regions, PIV gaps); they and the points whose gradient
 * needs them get NaN tensors (with SmoothingWidth > 0 only the points left
 * without valid neighbours), which the topology filters leave out. Field data
 * "MissingValues" and "MissingTensors" count them; an array missing
 * everywhere is an error.
 *
 * Composite inputs (multiblock, partitioned) are processed block by block. In
 * parallel the filter asks for the ghost levels its gradient reaches (one,
 * or the fit's cutoff) so that gradients at piece boundaries equal those of
 * a serial run.
 *
 * @warning The input must be volumetric: a 3D grid or a data set with 3D
 * cells. Empty inputs, missing arrays, arrays with other component counts and
 * arrays missing everywhere are rejected with an error.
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

  ///@{
  /**
   * Standard deviation, in cells, of the Gaussian-weighted fit whose
   * gradient is taken (see the class comment); 0 (the default) uses
   * vtkGradientFilter's. Needs a point-data velocity.
   */
  vtkSetClampMacro(SmoothingWidth, double, 0.0, 64.0);
  vtkGetMacro(SmoothingWidth, double);
  ///@}

  ///@{
  /**
   * Estimate the input's noise and the noise floor of the rate of strain
   * (field data "VelocityNoise", "NoiseFloor", "TraceNoiseFloor"). It costs a
   * second gradient computation. Default on.
   */
  vtkSetMacro(EstimateNoise, bool);
  vtkGetMacro(EstimateNoise, bool);
  vtkBooleanMacro(EstimateNoise, bool);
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
  double SmoothingWidth = 0.0;
  bool EstimateNoise = true;

private:
  vtkRateOfStrainTensor(const vtkRateOfStrainTensor&) = delete;
  void operator=(const vtkRateOfStrainTensor&) = delete;
};

#endif
