/**
 * @file tsFilterSupport.h
 * @brief Input validation shared by TensorScope filters: the checks behind
 * their error messages (empty input, missing or malformed arrays, non-finite
 * values, grids that are not volumetric).
 *
 * Each check returns an empty string when the input is fine and otherwise a
 * sentence naming the problem, which the filter passes to vtkErrorMacro.
 */
#ifndef tsFilterSupport_h
#define tsFilterSupport_h

#include "TensorScopeFiltersCoreModule.h"
#include "vtkSMPTools.h"
#include "vtkType.h"

#include <cstdint>

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkDataSet;
class vtkInformationVector;
class vtkMultiProcessController;

namespace tensorscope
{

/// Human-readable name of input array @p idx of @p algorithm: its FIELD_NAME
/// in quotes, or its attribute type when it was selected by attribute.
TENSORSCOPEFILTERSCORE_EXPORT std::string InputArrayName(vtkAlgorithm* algorithm, int idx);

/**
 * The array to process: @p selected, what GetInputArrayToProcess(idx, ...)
 * returned (with its @p association). When no array name was given (the
 * default attribute selection with no active attribute, or an empty name as
 * an unset ParaView property leaves it), the first point array, else cell
 * array, whose component count is in @p allowedComponents (a 0-terminated
 * list, in order of preference). Updates @p association and sets @p name (for
 * messages). Null when nothing fits.
 */
TENSORSCOPEFILTERSCORE_EXPORT vtkDataArray* ResolveInputArray(vtkAlgorithm* algorithm, int idx,
  vtkDataArray* selected, vtkDataSet* input, const int* allowedComponents, int& association,
  std::string& name);

/// "point" or "cell" for a vtkDataObject::FieldAssociations value.
TENSORSCOPEFILTERSCORE_EXPORT const char* AssociationName(int association);

/// Error if the data set has no points.
TENSORSCOPEFILTERSCORE_EXPORT std::string CheckNotEmpty(vtkDataSet* input);

/// Error unless the data set has 3D cells (or is a grid of dimension 3):
/// derivatives in all three directions need volumetric cells.
TENSORSCOPEFILTERSCORE_EXPORT std::string CheckVolumetric(vtkDataSet* input);

/// Error if @p array is null (missing) or its component count is not one of
/// @p allowed (a list terminated by 0).
TENSORSCOPEFILTERSCORE_EXPORT std::string CheckArray(vtkDataArray* array, const std::string& name,
  const char* association, const int* allowedComponents);

/// Error if @p array holds NaN or Inf values; names how many and the first.
TENSORSCOPEFILTERSCORE_EXPORT std::string CheckFinite(vtkDataArray* array, const std::string& name);

/// Tuples of @p array with a NaN or Inf component: missing values (masked
/// solid regions, PIV gaps, absorbing layers), not a reason to refuse data.
TENSORSCOPEFILTERSCORE_EXPORT vtkIdType CountMissing(vtkDataArray* array);

/// Error if every tuple of @p array is missing (NaN or Inf): nothing is left.
TENSORSCOPEFILTERSCORE_EXPORT std::string CheckNotAllMissing(vtkDataArray* array, const std::string& name);

/**
 * The checks of a tensor-field filter's input (tsFilterSupport.h): a
 * non-empty volumetric data set with a 9- or 6-component point tensor array
 * (input array 0 of @p self) that is not missing everywhere (tuples with
 * NaN or Inf are missing values: the filters leave out the cells touching
 * them). An empty piece of a distributed data set
 * passes when @p emptyPieceAllowed. @p what names the result in the message
 * for cell data (e.g. "the surface needs"). Sets @p tensors and @p name;
 * returns an error message or an empty string.
 */
TENSORSCOPEFILTERSCORE_EXPORT std::string CheckTensorInput(vtkAlgorithm* self, vtkDataArray* selected, int association,
  vtkDataSet* input, bool emptyPieceAllowed, vtkDataArray*& tensors, std::string& name,
  const char* what = "the filter needs");

/**
 * Sum and number of the edge lengths of the cells of @p input that are not
 * ghost (DUPLICATECELL) or hidden cells, with @p xyz the point coordinates
 * (x, y, z per point). Sums run over fixed blocks of cells in order, then
 * over the blocks in order: the same bits for any number of threads. (The
 * width unit of the smoothing filters on data sets that are not grids: the
 * mean edge length.)
 */
TENSORSCOPEFILTERSCORE_EXPORT void EdgeLengths(
  vtkDataSet* input, const std::vector<double>& xyz, double& sum, long long& count);

/// The point extent of image data, rectilinear and structured grids; false
/// for other data sets.
TENSORSCOPEFILTERSCORE_EXPORT bool GridExtent(vtkDataSet* input, int extent[6]);

/// True when @p flag holds on any process (all of them when @p controller is
/// null: just @p flag). Collective: lets every process leave together when
/// one of them meets bad input, so none waits in a later collective.
TENSORSCOPEFILTERSCORE_EXPORT bool AnyProcess(bool flag, vtkMultiProcessController* controller);

/// vtkSMPTools::For as the parallel loop of the VTK-free cores (their
/// `parallelFor(begin, end, f)` parameter).
struct SMPRange
{
  template <class F>
  void operator()(std::int64_t begin, std::int64_t end, F&& f) const
  {
    vtkSMPTools::For(static_cast<vtkIdType>(begin), static_cast<vtkIdType>(end),
      [&f](vtkIdType b, vtkIdType e) { f(static_cast<std::int64_t>(b), static_cast<std::int64_t>(e)); });
  }
};

/// True when the pipeline asks for one of several pieces under an MPI
/// controller with several processes (a serial pipeline inside an MPI program
/// must not enter collectives).
TENSORSCOPEFILTERSCORE_EXPORT bool IsDistributed(vtkInformationVector* outputVector);

} // namespace tensorscope

#endif
