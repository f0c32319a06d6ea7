/**
 * @file tsNoiseEstimate.h
 * @brief The white-noise level of a point array of a VTK data set, estimated
 * from the data (tsNoiseFloor.h's estimators), and the noise floor of a
 * tensor field's deviator: shared by the filters that separate noise from
 * features.
 *
 * Structured grids (image data, rectilinear and structured grids) use the
 * fourth differences along the grid axes; other data sets the leverage-
 * corrected residuals of quadratic fits over each point's two-ring
 * neighbourhood (the points of its cells and of their points' cells); the
 * level is their lower quartile over |N(0, 1)|'s, residuals that vanish to
 * rounding left out (tsNoiseFloor.h). NaN and
 * Inf values are missing: stencils and neighbourhoods leave them out. Ghost
 * points are not counted, so that each point of a distributed data set is
 * counted once; large data sets use a deterministic subsample of the centre
 * points (chosen by a hash of the grid index or the position, the same on
 * every piece). The level is never below the rounding of the array's type
 * at its largest value (double: one unit in the last place over sqrt(12);
 * float likewise; integer types: one quantization step over sqrt(12)), so an
 * exact field's topology is not that of its arithmetic. Distributed:
 * collective, every process calls it (an empty piece with a null input),
 * and all get the whole data set's value.
 */
#ifndef tsNoiseEstimate_h
#define tsNoiseEstimate_h

#include "TensorScopeFiltersCoreModule.h"

#include <functional>
#include <string>
#include <vector>

class vtkDataArray;
class vtkDataObject;
class vtkDataSet;
class vtkMultiProcessController;

namespace tensorscope
{

/// The result of EstimateNoise.
struct NoiseEstimate
{
  double Sigma = 0.0;        ///< standard deviation of white noise in each component
  long long Residuals = 0;   ///< residuals it is the median of (all pieces)
};

/**
 * The white-noise standard deviation of @p components of point array
 * @p array of @p input (the components pooled). @p controller non-null: the
 * collective version (every process calls it; @p input may be null or empty
 * on some). No residual at all gives Sigma 0 and Residuals 0.
 */
TENSORSCOPEFILTERSCORE_EXPORT NoiseEstimate EstimateNoise(vtkDataSet* input, vtkDataArray* array,
  const std::vector<int>& components, vtkMultiProcessController* controller);

/**
 * Per point of @p input: 1 when this piece counts it (not a ghost). Point
 * ghosts when present; else, on structured grids, the point whose
 * lowest-corner cell is not a ghost (each cell has one owner, so each point
 * gets one); else a point of an owned cell and of no ghost cell.
 */
TENSORSCOPEFILTERSCORE_EXPORT std::vector<char> OwnedPoints(vtkDataSet* input);

/**
 * The @p q quantile of the finite, non-negative @p values (of the points a
 * piece counts), over all pieces (tsNoiseFloor.h's LogHistogram, so that it
 * equals the serial value). @p controller null: serial. Collective.
 */
TENSORSCOPEFILTERSCORE_EXPORT double DistributedQuantile(
  const std::vector<double>& values, double q, vtkMultiProcessController* controller);

/**
 * The rounding noise of @p array's values: one unit in the last place of its
 * largest magnitude over sqrt(12) (the error of rounding, uniform over one
 * unit) for double and float arrays, one quantization step over sqrt(12)
 * for integer types. Collective (the largest over all pieces).
 */
TENSORSCOPEFILTERSCORE_EXPORT double RoundingLevel(
  vtkDataArray* array, vtkMultiProcessController* controller);

/**
 * A typical cell size of the whole data set: the cube root of its bounding
 * box's volume per cell (ghost cells not counted), all pieces together.
 * Collective; @p input may be null or empty on some pieces.
 */
TENSORSCOPEFILTERSCORE_EXPORT double TypicalCellSize(
  vtkDataSet* input, vtkMultiProcessController* controller);

/// The independent components (xx yy zz xy xz yz) of a 9-component
/// (row-major) or 6-component (XX YY ZZ XY YZ XZ) tensor array.
TENSORSCOPEFILTERSCORE_EXPORT std::vector<int> IndependentTensorComponents(int numberOfComponents);

/**
 * The noise floor of the deviator of a tensor field whose independent
 * components carry white noise of standard deviation @p sigma: the median
 * spectral norm of the noise's deviator (tensorscope::noise::MedianDeviatorNorm).
 */
TENSORSCOPEFILTERSCORE_EXPORT double TensorNoiseFloor(double sigma);

/// Field-data names: the noise floor an upstream filter estimated (a tensor
/// field's deviator, eigenvalue units) and, for velocities, the velocity's noise.
TENSORSCOPEFILTERSCORE_EXPORT extern const char* const NoiseFloorArrayName;     // "NoiseFloor"
TENSORSCOPEFILTERSCORE_EXPORT extern const char* const VelocityNoiseArrayName;  // "VelocityNoise"

/// The value of one-component field-data array @p name of @p data; false when absent.
TENSORSCOPEFILTERSCORE_EXPORT bool GetFieldValue(vtkDataObject* data, const char* name, double& value);
/// Sets (replacing) the one-component double field-data array @p name of @p data.
TENSORSCOPEFILTERSCORE_EXPORT void SetFieldValue(vtkDataObject* data, const char* name, double value);

/**
 * The noise floor a topology filter works with, decided collectively: the
 * property @p requested when >= 0 (source 2); else the input's field data
 * "NoiseFloor", when every piece has it (source 1; the largest value); else
 * estimated from the tensors (source 0, collective through EstimateNoise).
 * @p input may be null on an empty piece. @p controller null: serial.
 */
TENSORSCOPEFILTERSCORE_EXPORT double ResolveNoiseFloor(double requested, vtkDataSet* input,
  vtkDataArray* tensors, vtkMultiProcessController* controller, int& source);

/**
 * The same decision for any noise level: @p requested when >= 0 (source 2),
 * else the input's field data @p fieldName when every piece has it (source
 * 1; the largest), else @p estimate() (source 0), which every piece calls
 * (it may be collective).
 */
TENSORSCOPEFILTERSCORE_EXPORT double ResolveNoiseLevel(double requested, vtkDataObject* input,
  const char* fieldName, const std::function<double()>& estimate,
  vtkMultiProcessController* controller, int& source);

} // namespace tensorscope

#endif
