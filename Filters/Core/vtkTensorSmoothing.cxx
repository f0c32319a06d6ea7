#include "vtkTensorSmoothing.h"

#include "tsFilterSupport.h"
#include "tsGaussianSmoothing.h"
#include "tsLargeArrays.h"
#include "tsNoiseEstimate.h"
#include "tsNoiseFloor.h"
#include "tsSymmetricTensor.h"

#include "vtkCellType.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGenericCell.h"
#include "vtkHexahedron.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPyramid.h"
#include "vtkRectilinearGrid.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"
#include "vtkTetra.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVoxel.h"
#include "vtkWedge.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkTensorSmoothing);

namespace
{

using SMPLoop = tensorscope::SMPRange;

/// Point dimensions and extent of the three structured types; false otherwise.
bool StructuredGrid(vtkDataSet* input, int dims[3], int extent[6])
{
  if (auto* image = vtkImageData::SafeDownCast(input))
  {
    image->GetDimensions(dims);
    image->GetExtent(extent);
    return true;
  }
  if (auto* rect = vtkRectilinearGrid::SafeDownCast(input))
  {
    rect->GetDimensions(dims);
    rect->GetExtent(extent);
    return true;
  }
  if (auto* grid = vtkStructuredGrid::SafeDownCast(input))
  {
    grid->GetDimensions(dims);
    grid->GetExtent(extent);
    return true;
  }
  return false;
}

/// The ghost levels the filter asks for (see the class comment).
int GhostLevels(double standardDeviation, double cutoff, bool structured)
{
  const double layers = std::ceil(cutoff * standardDeviation);
  const double wanted = structured ? layers : 2.0 * layers + 1.0;
  return static_cast<int>(std::min(wanted, 10000.0)); // far beyond any useful width
}

/// Runs the core on @p values (T) writing @p out (U).
template <class T, class U>
std::string Smooth(bool structured, const std::array<std::int64_t, 3>& dims,
  const std::vector<double>& xyz, int nc, const T* values, const unsigned char* mask,
  const tensorscope::GaussianSmoothingParameters& parameters, U* out, double* gain,
  tensorscope::GaussianSmoothingResult& result, const std::function<bool(double)>& progress)
{
  if (structured)
  {
    return tensorscope::SmoothGrid(
      dims, nc, values, mask, parameters, out, gain, result, SMPLoop(), progress);
  }
  return tensorscope::SmoothPoints(static_cast<std::int64_t>(xyz.size() / 3), xyz.data(), nc,
    values, mask, parameters, out, gain, result, SMPLoop(), progress);
}

/// finite(i): whether every component of tuple i of @p array is finite,
/// reading float and double arrays directly (the counts below visit every
/// tuple, twice).
template <class F>
void WithFiniteTest(vtkDataArray* array, F&& body)
{
  const int nc = array->GetNumberOfComponents();
  auto test = [nc](const auto* v) {
    return [v, nc](vtkIdType i) {
      for (int c = 0; c < nc; ++c)
      {
        if (!std::isfinite(static_cast<double>(v[i * nc + c])))
        {
          return false;
        }
      }
      return true;
    };
  };
  if (auto* floats = vtkFloatArray::FastDownCast(array))
  {
    body(test(floats->GetPointer(0)));
  }
  else if (auto* doubles = vtkDoubleArray::FastDownCast(array))
  {
    body(test(doubles->GetPointer(0)));
  }
  else
  {
    body([array, nc](vtkIdType i) {
      for (int c = 0; c < nc; ++c)
      {
        if (!std::isfinite(array->GetComponent(i, c)))
        {
          return false;
        }
      }
      return true;
    });
  }
}

void AddCount(vtkFieldData* fd, const char* name, long long value)
{
  vtkNew<vtkIdTypeArray> a;
  a->SetName(name);
  a->InsertNextValue(static_cast<vtkIdType>(value));
  fd->AddArray(a);
}

} // namespace

//------------------------------------------------------------------------------
vtkTensorSmoothing::vtkTensorSmoothing()
{
  // Default input: the active point tensors (else the first 9-, 6-, 3- or
  // 1-component point array).
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
    vtkDataSetAttributes::TENSORS);
}

//------------------------------------------------------------------------------
void vtkTensorSmoothing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StandardDeviation: " << this->StandardDeviation << "\n";
  os << indent << "Cutoff: " << this->Cutoff << "\n";
  os << indent << "KeepUnsmoothed: " << this->KeepUnsmoothed << "\n";
  os << indent << "ComputeNoiseGain: " << this->ComputeNoiseGain << "\n";
  os << indent << "EstimateNoise: " << this->EstimateNoise << "\n";
}

//------------------------------------------------------------------------------
int vtkTensorSmoothing::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Every owned point needs the points within the cutoff: ghost layers as
  // deep as the kernel (structured grids: one level is one layer of points).
  // Before the input exists (or for composite input) the larger request.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* input = inInfo->Get(vtkDataObject::DATA_OBJECT());
  const bool structured = vtkImageData::SafeDownCast(input) ||
    vtkRectilinearGrid::SafeDownCast(input) || vtkStructuredGrid::SafeDownCast(input);
  const int ghosts =
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(),
    ghosts + GhostLevels(this->StandardDeviation, this->Cutoff, structured));
  return 1;
}

//------------------------------------------------------------------------------
int vtkTensorSmoothing::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkDataSet* output = vtkDataSet::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Tensor smoothing: the input and output must be vtkDataSets.");
    return 0;
  }
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const bool distributed = tensorscope::IsDistributed(outputVector);
  const vtkIdType n = input->GetNumberOfPoints();
  const bool hasData = n > 0;

  // ---- validate (in a distributed pipeline every rank learns whether any
  // rank rejected its piece, and all return together)
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  std::string name;
  vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector, association);
  const int preferred[] = { 9, 6, 3, 1, 0 };
  vtkDataArray* array =
    tensorscope::ResolveInputArray(this, 0, selected, input, preferred, association, name);
  std::string problem;
  if (hasData || !distributed)
  {
    problem = tensorscope::CheckNotEmpty(input);
    if (problem.empty() && !array)
    {
      problem = tensorscope::CheckArray(
        nullptr, name, tensorscope::AssociationName(association), preferred);
    }
    if (problem.empty() && association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
    {
      problem = "the array " + name +
        " is cell data; the smoothing needs point data (use vtkCellDataToPointData)";
    }
  }
  auto anyRank = [&](bool local) {
    return tensorscope::AnyProcess(local, distributed ? controller : nullptr);
  };
  if (anyRank(!problem.empty()))
  {
    if (problem.empty())
    {
      problem = "another piece of the distributed input was rejected (see its error)";
    }
    vtkErrorMacro("Tensor smoothing: " << problem << ".");
    return 0;
  }
  const int nc = hasData ? array->GetNumberOfComponents() : 1;

  // ---- the grid, or the point coordinates
  int dims[3] = { 1, 1, 1 }, extent[6] = { 0, 0, 0, 0, 0, 0 };
  const bool structured = StructuredGrid(input, dims, extent);
  std::vector<double> xyz;
  if (!structured && hasData)
  {
    xyz.resize(static_cast<std::size_t>(3 * n));
    vtkPointSet* pointSet = vtkPointSet::SafeDownCast(input);
    vtkDataArray* coordinates =
      pointSet && pointSet->GetPoints() ? pointSet->GetPoints()->GetData() : nullptr;
    if (coordinates)
    {
      vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
        for (vtkIdType i = b; i < e; ++i)
        {
          coordinates->GetTuple(i, &xyz[3 * i]);
        }
      });
    }
    else
    {
      for (vtkIdType i = 0; i < n; ++i)
      {
        input->GetPoint(i, &xyz[3 * i]);
      }
    }
  }

  // ---- the points this piece counts: not ghosts (DUPLICATEPOINT); on a
  // structured piece also not its upper owned plane along an axis unless
  // that is the whole extent's, which the next piece owns as well.
  vtkUnsignedCharArray* pointGhosts = hasData ? input->GetPointGhostArray() : nullptr;
  const unsigned char* ghost = pointGhosts ? pointGhosts->GetPointer(0) : nullptr;
  std::vector<unsigned char> counted(static_cast<std::size_t>(n), 1);
  std::vector<unsigned char> mask;
  bool anyHidden = false, anyGhost = false;
  for (vtkIdType i = 0; ghost && i < n; ++i)
  {
    anyGhost = anyGhost || (ghost[i] & vtkDataSetAttributes::DUPLICATEPOINT);
    anyHidden = anyHidden || (ghost[i] & vtkDataSetAttributes::HIDDENPOINT);
    counted[i] = (ghost[i] & vtkDataSetAttributes::DUPLICATEPOINT) ? 0 : 1;
  }
  if (anyHidden)
  {
    mask.resize(static_cast<std::size_t>(n));
    for (vtkIdType i = 0; i < n; ++i)
    {
      mask[i] = (ghost[i] & vtkDataSetAttributes::HIDDENPOINT) ? 0 : 1;
    }
  }
  if (structured && distributed && hasData)
  {
    int whole[6];
    std::copy(extent, extent + 6, whole);
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
    if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    }
    int top[3] = { -1, -1, -1 }; // highest owned local index per axis
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (counted[i])
      {
        const int ijk[3] = { static_cast<int>(i % dims[0]),
          static_cast<int>((i / dims[0]) % dims[1]), static_cast<int>(i / (dims[0] * dims[1])) };
        for (int a = 0; a < 3; ++a)
        {
          top[a] = std::max(top[a], ijk[a]);
        }
      }
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      const int ijk[3] = { static_cast<int>(i % dims[0]),
        static_cast<int>((i / dims[0]) % dims[1]), static_cast<int>(i / (dims[0] * dims[1])) };
      for (int a = 0; a < 3 && counted[i]; ++a)
      {
        if (ijk[a] == top[a] && extent[2 * a] + top[a] != whole[2 * a + 1])
        {
          counted[i] = 0;
        }
      }
    }
  }

  // ---- counts of the whole data set: missing and valid values, cell edges
  std::atomic<long long> missingCount{ 0 }, validCount{ 0 };
  if (hasData)
  {
    WithFiniteTest(array, [&](auto finite) {
      vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
        long long missing = 0, valid = 0;
        for (vtkIdType i = b; i < e; ++i)
        {
          if (counted[i])
          {
            const bool ok = finite(i);
            missing += ok ? 0 : 1;
            valid += ok && (mask.empty() || mask[i]) ? 1 : 0;
          }
        }
        missingCount += missing;
        validCount += valid;
      });
    });
  }
  double edgeSum = 0.0;
  long long edgeCount = 0;
  if (!structured && hasData)
  {
    tensorscope::EdgeLengths(input, xyz, edgeSum, edgeCount);
  }
  long long counts[4] = { missingCount.load(), validCount.load(), edgeCount, hasData ? 1 : 0 };
  if (distributed)
  {
    long long global[4];
    controller->AllReduce(counts, global, 4, vtkCommunicator::SUM_OP);
    std::copy(global, global + 4, counts);
    double globalSum = edgeSum;
    controller->AllReduce(&edgeSum, &globalSum, 1, vtkCommunicator::SUM_OP);
    edgeSum = globalSum;
  }
  const long long missing = counts[0], valid = counts[1];
  edgeCount = counts[2];
  if (counts[3] == 0)
  {
    vtkErrorMacro("Tensor smoothing: the input data set is empty (it has no points).");
    return 0;
  }
  if (valid == 0)
  {
    vtkErrorMacro("Tensor smoothing: every value of the array " << name
                                                               << " is missing (NaN, Inf or hidden "
                                                                  "points); nothing to smooth.");
    return 0;
  }
  if (!structured && edgeCount == 0 && this->StandardDeviation > 0.0)
  {
    vtkErrorMacro("Tensor smoothing: the input "
      << input->GetClassName()
      << " has no cells with edges; on a data set that is not a structured grid the width is "
         "StandardDeviation times the mean edge length of its cells.");
    return 0;
  }
  const int requested = GhostLevels(this->StandardDeviation, this->Cutoff, structured);
  if (distributed && counts[3] > 1 && hasData && requested > 0 && !anyGhost &&
    !input->GetCellGhostArray())
  {
    vtkWarningMacro("Tensor smoothing: this piece of the distributed input has no ghost cells ("
      << requested
      << " ghost levels were asked for); values within the smoothing radius of piece boundaries "
         "differ from a serial run. Generate ghost cells upstream (e.g. Ghost Cells Generator).");
  }

  // ---- smoothing
  const double width = structured ? this->StandardDeviation
                                  : this->StandardDeviation * (edgeSum / std::max(edgeCount, 1LL));
  tensorscope::GaussianSmoothingParameters parameters;
  parameters.StandardDeviation = width;
  parameters.Cutoff = this->Cutoff;
  const bool copy = this->StandardDeviation == 0.0;
  vtkSmartPointer<vtkDataArray> smoothed;
  vtkNew<vtkDoubleArray> gain;
  gain->SetName("NoiseGain");
  if (this->ComputeNoiseGain)
  {
    tensorscope::AllocateLargeArray(gain.Get(), 1, n);
  }
  int aborted = 0;
  if (copy)
  {
    smoothed = array;
    // The gain of "no smoothing": 1 where the value is usable.
    if (this->ComputeNoiseGain && hasData)
    {
      WithFiniteTest(array, [&](auto finite) {
        for (vtkIdType i = 0; i < n; ++i)
        {
          const bool ok = finite(i) && (mask.empty() || mask[i]);
          gain->SetValue(i, ok ? 1.0 : std::numeric_limits<double>::quiet_NaN());
        }
      });
    }
  }
  else if (hasData)
  {
    const bool isFloat = array->GetDataType() == VTK_FLOAT;
    smoothed = vtk::TakeSmartPointer(
      vtkDataArray::CreateDataArray(isFloat ? VTK_FLOAT : VTK_DOUBLE));
    smoothed->SetName(array->GetName() ? array->GetName() : "Smoothed");
    // Huge pages (tsLargeArrays.h): the core's parallel division touches it first.
    if (isFloat)
    {
      tensorscope::AllocateLargeArray(vtkFloatArray::FastDownCast(smoothed), nc, n);
    }
    else
    {
      tensorscope::AllocateLargeArray(vtkDoubleArray::FastDownCast(smoothed), nc, n);
    }
    smoothed->CopyComponentNames(array);
    const std::array<std::int64_t, 3> gridDims = { dims[0], dims[1], dims[2] };
    const unsigned char* maskData = mask.empty() ? nullptr : mask.data();
    double* gainData = this->ComputeNoiseGain ? gain->GetPointer(0) : nullptr;
    auto progress = [this](double f) {
      this->UpdateProgress(0.05 + 0.9 * f);
      return this->CheckAbort();
    };
    tensorscope::GaussianSmoothingResult result;
    auto* floats = vtkFloatArray::FastDownCast(array);
    auto* doubles = vtkDoubleArray::FastDownCast(array);
    if (isFloat && floats)
    {
      problem = Smooth(structured, gridDims, xyz, nc, floats->GetPointer(0), maskData, parameters,
        vtkFloatArray::FastDownCast(smoothed)->GetPointer(0), gainData, result, progress);
    }
    else if (doubles)
    {
      problem = Smooth(structured, gridDims, xyz, nc, doubles->GetPointer(0), maskData, parameters,
        vtkDoubleArray::FastDownCast(smoothed)->GetPointer(0), gainData, result, progress);
    }
    else
    {
      // Other value types (and non-contiguous layouts) through a double copy.
      std::vector<double> values(static_cast<std::size_t>(n * nc));
      vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
        for (vtkIdType i = b; i < e; ++i)
        {
          array->GetTuple(i, &values[i * nc]);
        }
      });
      if (isFloat)
      {
        problem = Smooth(structured, gridDims, xyz, nc, values.data(), maskData, parameters,
          vtkFloatArray::FastDownCast(smoothed)->GetPointer(0), gainData, result, progress);
      }
      else
      {
        problem = Smooth(structured, gridDims, xyz, nc, values.data(), maskData, parameters,
          vtkDoubleArray::FastDownCast(smoothed)->GetPointer(0), gainData, result, progress);
      }
    }
    aborted = result.Aborted ? 1 : 0;
  }
  // One rank's problem or abort ends every rank here (the reduction below
  // must be reached by all of them).
  if (anyRank(!problem.empty()))
  {
    vtkErrorMacro("Tensor smoothing: "
      << (problem.empty() ? "another piece of the distributed input failed (see its error)"
                          : problem)
      << ".");
    return 0;
  }
  if (anyRank(aborted != 0))
  {
    return 1; // aborted: leave the output empty rather than half filled
  }

  // ---- output tuples left without a finite value
  std::atomic<long long> unfilledCount{ 0 };
  if (hasData)
  {
    WithFiniteTest(smoothed, [&](auto finite) {
      vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
        long long local = 0;
        for (vtkIdType i = b; i < e; ++i)
        {
          local += counted[i] && !finite(i) ? 1 : 0;
        }
        unfilledCount += local;
      });
    });
  }
  long long unfilled = unfilledCount.load();
  if (distributed)
  {
    long long global = unfilled;
    controller->AllReduce(&unfilled, &global, 1, vtkCommunicator::SUM_OP);
    unfilled = global;
  }

  // ---- the noise floor of the smoothed tensors (collective)
  const bool tensor = anyRank(hasData && (nc == 6 || nc == 9));
  double noiseFloor = -1.0, traceFloor = -1.0;
  if (this->EstimateNoise && tensor)
  {
    vtkMultiProcessController* collective = distributed ? controller : nullptr;
    const int tc = hasData ? nc : 9;
    const double sigma = tensorscope::EstimateNoise(hasData ? input : nullptr,
      hasData ? array : nullptr, tensorscope::IndependentTensorComponents(tc), collective)
                           .Sigma;
    // White noise in the six independent components, smoothed the same way.
    std::vector<double> norms, traces;
    if (hasData)
    {
      std::vector<double> noise(static_cast<std::size_t>(n * nc)), smoothedNoise(noise.size());
      WithFiniteTest(array, [&](auto finite) {
        for (vtkIdType i = 0; i < n; ++i)
        {
          double x[3];
          input->GetPoint(i, x);
          const std::uint64_t key = tensorscope::noise::PositionKey(x);
          double c6[6]; // xx yy zz xy yz xz
          for (int c = 0; c < 6; ++c)
          {
            c6[c] = finite(i) ? sigma * tensorscope::noise::HashedNormal(key, c)
                              : std::numeric_limits<double>::quiet_NaN();
          }
          double* t = &noise[i * nc];
          if (nc == 6)
          {
            std::copy_n(c6, 6, t);
          }
          else
          {
            const double full[9] = { c6[0], c6[3], c6[5], c6[3], c6[1], c6[4], c6[5], c6[4], c6[2] };
            std::copy_n(full, 9, t);
          }
        }
      });
      tensorscope::GaussianSmoothingResult noiseResult;
      const std::array<std::int64_t, 3> gridDims = { dims[0], dims[1], dims[2] };
      if (copy)
      {
        smoothedNoise = noise;
      }
      else
      {
        Smooth(structured, gridDims, xyz, nc, noise.data(), mask.empty() ? nullptr : mask.data(),
          parameters, smoothedNoise.data(), nullptr, noiseResult, {});
      }
      for (vtkIdType i = 0; i < n; ++i)
      {
        const tensorscope::Matrix3 t = tensorscope::SymmetricPart(
          tensorscope::TensorFromComponents(&smoothedNoise[i * nc], nc));
        if (counted[i] && t.allFinite())
        {
          norms.push_back(tensorscope::noise::DeviatorSpectralNorm(t));
          traces.push_back(std::abs(t.trace()));
        }
      }
    }
    noiseFloor = tensorscope::DistributedQuantile(norms, 0.5, collective);
    traceFloor = tensorscope::DistributedQuantile(traces, 0.5, collective);
    // Never below the rounding of the input tensors, which the smoothing's
    // arithmetic keeps.
    const double rounding = tensorscope::RoundingLevel(hasData ? array : nullptr, collective);
    noiseFloor = std::max(noiseFloor, tensorscope::TensorNoiseFloor(rounding));
    traceFloor = std::max(traceFloor, std::sqrt(3.0) * rounding * tensorscope::noise::NormalMedianAbsoluteDeviation);
    double upstream = 0.0;
    const bool hasUpstream = tensorscope::GetFieldValue(input, tensorscope::NoiseFloorArrayName, upstream);
    if (!anyRank(!hasUpstream && hasData) && tensorscope::TensorNoiseFloor(sigma) > 0.0)
    {
      // Every piece has the upstream floor: scale it by the white-noise reduction.
      const double reduction = noiseFloor / tensorscope::TensorNoiseFloor(sigma);
      double all = hasUpstream ? upstream : 0.0;
      if (distributed)
      {
        double local = all;
        controller->AllReduce(&local, &all, 1, vtkCommunicator::MAX_OP);
      }
      noiseFloor = all * reduction;
      double upstreamTrace = 0.0;
      traceFloor = tensorscope::GetFieldValue(input, "TraceNoiseFloor", upstreamTrace)
        ? upstreamTrace * reduction
        : traceFloor;
    }
  }

  // ---- output: the input with the smoothed array in the original's place
  output->ShallowCopy(input);
  if (hasData)
  {
    vtkPointData* pd = output->GetPointData();
    int attribute = -1;
    for (int a = 0; a < vtkDataSetAttributes::NUM_ATTRIBUTES; ++a)
    {
      if (pd->GetAbstractAttribute(a) == array)
      {
        attribute = a;
      }
    }
    if (this->KeepUnsmoothed)
    {
      vtkSmartPointer<vtkDataArray> original = vtk::TakeSmartPointer(array->NewInstance());
      original->ShallowCopy(array);
      original->SetName(((array->GetName() ? array->GetName() : "Smoothed") +
        std::string("_Unsmoothed")).c_str());
      pd->AddArray(original);
    }
    if (smoothed != array)
    {
      if (array->GetName())
      {
        pd->AddArray(smoothed); // replaces the array of that name, in its place
      }
      else if (attribute >= 0)
      {
        pd->SetAttribute(smoothed, attribute);
      }
      else
      {
        pd->AddArray(smoothed);
      }
    }
    if (this->ComputeNoiseGain)
    {
      pd->AddArray(gain);
    }
  }
  vtkFieldData* fd = output->GetFieldData();
  AddCount(fd, "MissingValues", missing);
  AddCount(fd, "UnfilledValues", unfilled);
  vtkNew<vtkDoubleArray> widthArray;
  widthArray->SetName("SmoothingWidth");
  widthArray->InsertNextValue(width);
  fd->AddArray(widthArray);
  if (noiseFloor >= 0.0)
  {
    tensorscope::SetFieldValue(output, tensorscope::NoiseFloorArrayName, noiseFloor);
    tensorscope::SetFieldValue(output, "TraceNoiseFloor", traceFloor);
  }
  this->UpdateProgress(1.0);
  return 1;
}
