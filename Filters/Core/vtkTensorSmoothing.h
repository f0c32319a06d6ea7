/**
 * @class   vtkTensorSmoothing
 * @brief   Gaussian smoothing of a point array: a tensor or vector field analysed at a scale
 *
 * vtkTensorSmoothing smooths one point array (chosen with
 * SetInputArrayToProcess; default the active point tensors) of any component
 * count: 9- or 6-component tensors, 3-component velocities, scalars. Measured
 * flow data is noisy (thesis 6.4); smoothing at a chosen width lets the
 * tensor topology be analysed at that scale. The output is the input with
 * the smoothed array in place of the original (same name, same attribute
 * role; float arrays stay float, other types become double); everything
 * else passes through.
 *
 * The smoothing is a normalized convolution with a Gaussian of standard
 * deviation s truncated at Cutoff s (tsGaussianSmoothing.h):
 * u_i = sum_j w_ij m_j v_j / sum_j w_ij m_j with m_j = 0 for missing values
 * (a tuple with a NaN or Inf component, or a point flagged HIDDENPOINT in
 * vtkGhostType) and 1 otherwise. Boundaries and holes are therefore not
 * pulled toward zero; a point with no valid value within the cutoff keeps
 * NaN. Missing values are not an error (unless every value is missing):
 * the field data "MissingValues" counts them and "UnfilledValues" counts the
 * output tuples left without a finite value.
 *
 * The width:
 * - vtkImageData, vtkRectilinearGrid, vtkStructuredGrid: s = StandardDeviation
 *   in index units (cells) along every axis, whatever the spacing; separable
 *   passes over the box |di|, |dj|, |dk| <= floor(Cutoff s). 2D and 1D grids
 *   (an axis with one point) are smoothed in their own dimensions.
 * - any other data set (vtkUnstructuredGrid, vtkPolyData, ...): s =
 *   StandardDeviation times the mean edge length of its cells (every edge of
 *   every cell, an edge shared by k cells counted k times; ghost cells left
 *   out; summed in a fixed order, so it does not depend on the number of
 *   threads), over the ball r <= Cutoff s in world coordinates (for surfaces
 *   a Euclidean, not geodesic, ball). A data set without cells that have
 *   edges is rejected.
 * The field data "SmoothingWidth" holds s (index units on grids, a world
 * length otherwise). StandardDeviation 0 passes the array through unchanged.
 *
 * ComputeNoiseGain adds the point array "NoiseGain", the white-noise gain
 * g_i = sum_j (w_ij m_j)^2 / (sum_j w_ij m_j)^2: the factor by which the
 * variance of uncorrelated noise on the input is multiplied at point i. In
 * the interior of a 3D grid it is about (1 / (2 sqrt(pi) s))^3 (0.0225 for
 * s = 1); it grows toward boundaries and holes.
 *
 * In a distributed pipeline (a piece per MPI process) the filter asks for
 * ceil(Cutoff * StandardDeviation) ghost levels on structured grids (one
 * ghost level is one layer of points, so every owned point's box is whole
 * and its value equals the serial result) and 2 ceil(Cutoff *
 * StandardDeviation) + 1 on other data sets (layers of cells: enough where
 * cells are not much thinner than half their mean edge length). The mean
 * edge length and the counts are those of the whole data set (an MPI
 * reduction over the pieces' own cells and points; points on a shared piece
 * boundary that no piece marks as ghosts are counted once on structured
 * grids, by each piece holding them otherwise). A warning says when the
 * pieces come without ghost cells. Composite data is processed block by
 * block.
 *
 * @warning Empty inputs, a missing array and cell arrays (convert with
 * vtkCellDataToPointData) are rejected with an error, as is an array whose
 * values are all missing.
 *
 * @sa vtkRateOfStrainTensor vtkTensorInvariants
 */
#ifndef vtkTensorSmoothing_h
#define vtkTensorSmoothing_h

#include "TensorScopeFiltersCoreModule.h"
#include "vtkDataSetAlgorithm.h"

class TENSORSCOPEFILTERSCORE_EXPORT vtkTensorSmoothing : public vtkDataSetAlgorithm
{
public:
  static vtkTensorSmoothing* New();
  vtkTypeMacro(vtkTensorSmoothing, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Standard deviation of the Gaussian: in cells (index units) on structured
   * grids, in mean cell edge lengths on other data sets. 0 passes the array
   * through unchanged. Default 1. Clamped to >= 0.
   */
  vtkSetClampMacro(StandardDeviation, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(StandardDeviation, double);
  ///@}

  ///@{
  /**
   * Where the kernel ends, in standard deviations (a box of half-width
   * floor(Cutoff StandardDeviation) points on grids, a ball of radius
   * Cutoff s elsewhere). Default 3 (the kernel's weight beyond is below 1 %).
   * Clamped to [0, 10].
   */
  vtkSetClampMacro(Cutoff, double, 0.0, 10.0);
  vtkGetMacro(Cutoff, double);
  ///@}

  ///@{
  /**
   * Also keep the original array, as "<name>_Unsmoothed". Default off.
   */
  vtkSetMacro(KeepUnsmoothed, bool);
  vtkGetMacro(KeepUnsmoothed, bool);
  vtkBooleanMacro(KeepUnsmoothed, bool);
  ///@}

  ///@{
  /**
   * Also output the white-noise variance gain of the smoothing at every
   * point as the point array "NoiseGain" (NaN where the output is). Default
   * off.
   */
  vtkSetMacro(ComputeNoiseGain, bool);
  vtkGetMacro(ComputeNoiseGain, bool);
  vtkBooleanMacro(ComputeNoiseGain, bool);
  ///@}

  ///@{
  /**
   * For a tensor array (6 or 9 components): the noise floor of the smoothed
   * field's deviator, field data "NoiseFloor" (and "TraceNoiseFloor"), which
   * the topology filters take as theirs: the tensors' white-noise level is
   * estimated from the input (tensorscope::EstimateNoise) and a synthetic
   * white noise of that level is smoothed the same way. When the input
   * already has a "NoiseFloor" (e.g. from vtkRateOfStrainTensor, whose noise
   * is not white), that one is scaled by the smoothing's white-noise
   * reduction (conservative: differentiated noise is reduced more). Default
   * on.
   */
  vtkSetMacro(EstimateNoise, bool);
  vtkGetMacro(EstimateNoise, bool);
  vtkBooleanMacro(EstimateNoise, bool);
  ///@}

protected:
  vtkTensorSmoothing();
  ~vtkTensorSmoothing() override = default;

  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double StandardDeviation = 1.0;
  double Cutoff = 3.0;
  bool KeepUnsmoothed = false;
  bool ComputeNoiseGain = false;
  bool EstimateNoise = true;

private:
  vtkTensorSmoothing(const vtkTensorSmoothing&) = delete;
  void operator=(const vtkTensorSmoothing&) = delete;
};

#endif
