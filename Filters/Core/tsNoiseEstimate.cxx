#include "tsNoiseEstimate.h"

#include "tsFilterSupport.h"
#include "tsNoiseFloor.h"

#include "vtkCellData.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRectilinearGrid.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace tensorscope
{
const char* const NoiseFloorArrayName = "NoiseFloor";
const char* const VelocityNoiseArrayName = "VelocityNoise";

namespace
{
/// Centres used at most (a deterministic subsample beyond): the median of
/// this many residuals is within a fraction of a percent of the whole's.
constexpr long long MaximumStructuredCentres = 1LL << 21;
constexpr long long MaximumScatteredCentres = 1LL << 15;

/// Reads component c of tuple i, fast for double and float arrays.
struct ValueReader
{
  explicit ValueReader(vtkDataArray* a)
    : Array(a)
    , Doubles(vtkDoubleArray::FastDownCast(a))
    , Floats(vtkFloatArray::FastDownCast(a))
    , Width(a ? a->GetNumberOfComponents() : 0)
  {
  }
  double operator()(vtkIdType i, int c) const
  {
    if (this->Doubles)
    {
      return this->Doubles->GetPointer(0)[i * this->Width + c];
    }
    if (this->Floats)
    {
      return this->Floats->GetPointer(0)[i * this->Width + c];
    }
    return this->Array->GetComponent(i, c);
  }
  vtkDataArray* Array;
  vtkDoubleArray* Doubles;
  vtkFloatArray* Floats;
  int Width;
};

std::vector<char> OwnedPointsOf(vtkDataSet* input, const int* extent)
{
  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<char> owned(n, 1);
  vtkUnsignedCharArray* cellGhosts = input->GetCellGhostArray();
  if (!cellGhosts)
  {
    // No ghost cells: a serial data set, or pieces without ghosts (which
    // cannot tell their shared points apart).
    if (vtkUnsignedCharArray* ghosts = input->GetPointGhostArray())
    {
      for (vtkIdType i = 0; i < n; ++i)
      {
        owned[i] = (ghosts->GetValue(i) & vtkDataSetAttributes::DUPLICATEPOINT) ? 0 : 1;
      }
    }
    return owned;
  }
  auto ghostCell = [&](vtkIdType c) {
    return (cellGhosts->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL) != 0;
  };
  if (extent)
  {
    // Structured pieces share their boundary planes: a point belongs to the
    // piece that owns its lowest-corner cell (each cell has one owner).
    const vtkIdType d[3] = { extent[1] - extent[0] + 1, extent[3] - extent[2] + 1,
      extent[5] - extent[4] + 1 };
    const vtkIdType c[3] = { std::max<vtkIdType>(d[0] - 1, 1), std::max<vtkIdType>(d[1] - 1, 1),
      std::max<vtkIdType>(d[2] - 1, 1) };
    for (vtkIdType i = 0; i < n; ++i)
    {
      const vtkIdType x = std::min(i % d[0], c[0] - 1), y = std::min((i / d[0]) % d[1], c[1] - 1),
                      z = std::min(i / (d[0] * d[1]), c[2] - 1);
      owned[i] = ghostCell(x + c[0] * (y + c[1] * z)) ? 0 : 1;
    }
    return owned;
  }
  // Other pieces: a point belongs to the piece that owns, of the cells
  // holding it, the one with the lexicographically smallest centroid (every
  // piece with a ghost layer sees the same cells around a shared point).
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(input))
  {
    grid->BuildLinks();
  }
  else if (auto* poly = vtkPolyData::SafeDownCast(input))
  {
    poly->BuildLinks();
  }
  std::vector<Vector3> centroid(static_cast<std::size_t>(input->GetNumberOfCells()));
  {
    vtkNew<vtkIdList> ids;
    for (vtkIdType cell = 0; cell < input->GetNumberOfCells(); ++cell)
    {
      input->GetCellPoints(cell, ids);
      Vector3 sum = Vector3::Zero();
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        double x[3];
        input->GetPoint(ids->GetId(k), x);
        sum += Vector3(x[0], x[1], x[2]);
      }
      centroid[cell] = sum / double(std::max<vtkIdType>(1, ids->GetNumberOfIds()));
    }
  }
  vtkNew<vtkIdList> cells;
  for (vtkIdType i = 0; i < n; ++i)
  {
    input->GetPointCells(i, cells);
    vtkIdType first = -1;
    for (vtkIdType k = 0; k < cells->GetNumberOfIds(); ++k)
    {
      const vtkIdType c = cells->GetId(k);
      if (first < 0 ||
        std::lexicographical_compare(centroid[c].data(), centroid[c].data() + 3,
          centroid[first].data(), centroid[first].data() + 3))
      {
        first = c;
      }
    }
    owned[i] = first >= 0 && !ghostCell(first) ? 1 : 0;
  }
  return owned;
}

double AllReduce(vtkMultiProcessController* controller, double value, int op)
{
  if (!controller)
  {
    return value;
  }
  double out = value;
  controller->AllReduce(&value, &out, 1, op);
  return out;
}

long long AllReduceSum(vtkMultiProcessController* controller, long long value)
{
  if (!controller)
  {
    return value;
  }
  long long out = value;
  controller->AllReduce(&value, &out, 1, vtkCommunicator::SUM_OP);
  return out;
}
} // namespace

NoiseEstimate EstimateNoise(vtkDataSet* input, vtkDataArray* array,
  const std::vector<int>& components, vtkMultiProcessController* controller)
{
  const bool have = input && array && input->GetNumberOfPoints() > 0 &&
    array->GetNumberOfTuples() == input->GetNumberOfPoints();
  const vtkIdType n = have ? input->GetNumberOfPoints() : 0;
  const ValueReader value(have ? array : nullptr);
  int extent[6] = { 0, -1, 0, -1, 0, -1 };
  const bool structured = have && GridExtent(input, extent);
  const std::vector<char> owned = have ? OwnedPointsOf(input, structured ? extent : nullptr)
                                       : std::vector<char>();
  std::vector<char> valid(n, 1);
  double largest = 0.0;
  long long centres = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c : components)
    {
      const double v = value(i, c);
      if (!std::isfinite(v))
      {
        valid[i] = 0;
      }
      else
      {
        largest = std::max(largest, std::abs(v));
      }
    }
    centres += owned[i] && valid[i] ? 1 : 0;
  }
  // The histogram's range: residuals of either kind stay below 4 times the
  // largest value (|fourth difference| / sqrt(70) <= 16 / sqrt(70) max|f|; a
  // fit's residual is a combination of the values of similar size).
  const double top = 4.0 * AllReduce(controller, largest, vtkCommunicator::MAX_OP);
  // Structured and scattered data may meet across pieces of a composite
  // data set; each subsamples by its own rule.
  const long long total = AllReduceSum(controller, centres);
  const long long limit = structured ? MaximumStructuredCentres : MaximumScatteredCentres;
  const std::uint64_t stride = static_cast<std::uint64_t>(std::max<long long>(1, (total + limit - 1) / limit));

  noise::LogHistogram histogram(top);
  if (n > 0 && top > 0.0)
  {
    const int nc = static_cast<int>(components.size());
    auto read = [&](long long p, int k) { return value(p, components[k]); };
    auto isValid = [&](long long p) { return valid[p] != 0; };
    if (structured)
    {
      const std::array<long long, 3> dims = { extent[1] - extent[0] + 1, extent[3] - extent[2] + 1,
        extent[5] - extent[4] + 1 };
      // The subsample by global grid index, the same on every piece.
      auto counted = [&](long long p) {
        if (!owned[p])
        {
          return false;
        }
        if (stride == 1)
        {
          return true;
        }
        const std::uint64_t key = (std::uint64_t(p % dims[0] + extent[0]) * 73856093ULL) ^
          (std::uint64_t((p / dims[0]) % dims[1] + extent[2]) * 19349663ULL) ^
          (std::uint64_t(p / (dims[0] * dims[1]) + extent[4]) * 83492791ULL);
        return noise::detail::Mix(key) % stride == 0;
      };
      noise::StructuredResiduals(dims, nc, read, isValid, counted,
        [&](double r) { histogram.Add(std::abs(r)); });
    }
    else
    {
      std::vector<Vector3> positions(n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        input->GetPoint(i, positions[i].data());
      }
      std::vector<vtkIdType> chosen;
      for (vtkIdType i = 0; i < n; ++i)
      {
        if (owned[i] && valid[i] &&
          (stride == 1 || noise::PositionKey(positions[i].data()) % stride == 0))
        {
          chosen.push_back(i);
        }
      }
      if (auto* grid = vtkUnstructuredGrid::SafeDownCast(input))
      {
        grid->BuildLinks();
      }
      else if (auto* poly = vtkPolyData::SafeDownCast(input))
      {
        poly->BuildLinks();
      }
      // Two-ring neighbourhoods and fits, in parallel; residuals in the
      // order of the centres (the histogram's counts do not depend on it).
      std::vector<std::vector<double>> residuals(chosen.size());
      vtkSMPTools::For(0, static_cast<vtkIdType>(chosen.size()), [&](vtkIdType begin, vtkIdType end) {
        vtkNew<vtkIdList> cells, points, cells2, points2;
        std::vector<long long> ring;
        for (vtkIdType k = begin; k < end; ++k)
        {
          const vtkIdType centre = chosen[k];
          ring.clear();
          input->GetPointCells(centre, cells);
          for (vtkIdType c = 0; c < cells->GetNumberOfIds(); ++c)
          {
            input->GetCellPoints(cells->GetId(c), points);
            for (vtkIdType q = 0; q < points->GetNumberOfIds(); ++q)
            {
              ring.push_back(points->GetId(q));
            }
          }
          std::sort(ring.begin(), ring.end());
          ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
          const std::vector<long long> first = ring;
          for (long long p : first)
          {
            input->GetPointCells(p, cells2);
            for (vtkIdType c = 0; c < cells2->GetNumberOfIds(); ++c)
            {
              input->GetCellPoints(cells2->GetId(c), points2);
              for (vtkIdType q = 0; q < points2->GetNumberOfIds(); ++q)
              {
                ring.push_back(points2->GetId(q));
              }
            }
          }
          std::sort(ring.begin(), ring.end());
          ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
          ring.erase(std::remove_if(ring.begin(), ring.end(),
                       [&](long long p) { return p == centre || !valid[p]; }),
            ring.end());
          noise::QuadraticFitResidual(positions, centre, ring, nc, read,
            [&](double r) { residuals[k].push_back(std::abs(r)); });
        }
      });
      for (const auto& r : residuals)
      {
        for (double x : r)
        {
          histogram.Add(x);
        }
      }
    }
  }
  if (controller && top > 0.0)
  {
    std::vector<long long> merged(histogram.Counts().size(), 0);
    controller->AllReduce(histogram.Counts().data(), merged.data(),
      static_cast<vtkIdType>(merged.size()), vtkCommunicator::SUM_OP);
    histogram.Counts() = merged;
  }
  NoiseEstimate estimate;
  estimate.Residuals = histogram.Total();
  estimate.Sigma = noise::StandardDeviationFromResiduals(histogram);
  // Never below the rounding of the input's values (an exact field's
  // topology below that is the arithmetic's).
  estimate.Sigma = std::max(estimate.Sigma, RoundingLevel(have ? array : nullptr, controller));
  return estimate;
}

double RoundingLevel(vtkDataArray* array, vtkMultiProcessController* controller)
{
  double largest = 0.0;
  for (int c = 0; array && c < array->GetNumberOfComponents(); ++c)
  {
    double r[2];
    array->GetFiniteRange(r, c);
    if (r[0] <= r[1])
    {
      largest = std::max({ largest, std::abs(r[0]), std::abs(r[1]) });
    }
  }
  largest = AllReduce(controller, largest, vtkCommunicator::MAX_OP);
  // (the array's type, the same on every piece; an empty piece has none)
  const int type = static_cast<int>(
    AllReduce(controller, array ? double(array->GetDataType()) : 0.0, vtkCommunicator::MAX_OP));
  if (!(largest > 0.0))
  {
    return 0.0;
  }
  int exponent = 0;
  std::frexp(largest, &exponent); // largest = m 2^exponent, m in [1/2, 1)
  const double ulp = type == VTK_FLOAT ? std::ldexp(1.0, exponent - 24)
    : (type == VTK_DOUBLE || type == 0) ? std::ldexp(1.0, exponent - 53)
                                        : 1.0; // integer samples: one quantization step
  return ulp / std::sqrt(12.0);
}

double TypicalCellSize(vtkDataSet* input, vtkMultiProcessController* controller)
{
  double b[6] = { 0, -1, 0, -1, 0, -1 };
  long long cells = 0;
  if (input && input->GetNumberOfPoints() > 0)
  {
    input->GetBounds(b);
    vtkUnsignedCharArray* ghosts = input->GetCellGhostArray();
    for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
    {
      cells += ghosts && (ghosts->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL) ? 0 : 1;
    }
  }
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    const bool valid = b[2 * a] <= b[2 * a + 1];
    lo[a] = -AllReduce(controller, valid ? -b[2 * a] : -1e300, vtkCommunicator::MAX_OP);
    hi[a] = AllReduce(controller, valid ? b[2 * a + 1] : -1e300, vtkCommunicator::MAX_OP);
  }
  cells = AllReduceSum(controller, cells);
  if (cells == 0 || !(hi[0] >= lo[0]))
  {
    return 0.0;
  }
  const double extent[3] = { hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] };
  const double volume = extent[0] * extent[1] * extent[2];
  const double diagonal = std::sqrt(extent[0] * extent[0] + extent[1] * extent[1] + extent[2] * extent[2]);
  return volume > 0.0 ? std::cbrt(volume / double(cells)) : diagonal / std::cbrt(double(cells));
}

std::vector<char> OwnedPoints(vtkDataSet* input)
{
  int extent[6];
  return OwnedPointsOf(input, GridExtent(input, extent) ? extent : nullptr);
}

double DistributedQuantile(
  const std::vector<double>& values, double q, vtkMultiProcessController* controller)
{
  double largest = 0.0;
  for (double v : values)
  {
    if (std::isfinite(v))
    {
      largest = std::max(largest, v);
    }
  }
  const double top = AllReduce(controller, largest, vtkCommunicator::MAX_OP);
  if (!(top > 0.0))
  {
    return 0.0;
  }
  noise::LogHistogram histogram(top);
  for (double v : values)
  {
    if (std::isfinite(v))
    {
      histogram.Add(v);
    }
  }
  if (controller)
  {
    std::vector<long long> merged(histogram.Counts().size(), 0);
    controller->AllReduce(histogram.Counts().data(), merged.data(),
      static_cast<vtkIdType>(merged.size()), vtkCommunicator::SUM_OP);
    histogram.Counts() = merged;
  }
  return histogram.Quantile(q);
}

std::vector<int> IndependentTensorComponents(int numberOfComponents)
{
  if (numberOfComponents == 9)
  {
    return { 0, 4, 8, 1, 2, 5 };
  }
  return { 0, 1, 2, 3, 5, 4 };
}

double TensorNoiseFloor(double sigma)
{
  static const double unit = noise::MedianDeviatorNorm({ 1.0, 1.0, 1.0 }, true);
  return sigma * unit;
}

bool GetFieldValue(vtkDataObject* data, const char* name, double& value)
{
  vtkFieldData* fd = data ? data->GetFieldData() : nullptr;
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  if (!a || a->GetNumberOfTuples() < 1)
  {
    return false;
  }
  value = a->GetComponent(0, 0);
  return std::isfinite(value);
}

void SetFieldValue(vtkDataObject* data, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(1);
  a->SetValue(0, value);
  data->GetFieldData()->RemoveArray(name);
  data->GetFieldData()->AddArray(a);
}

double ResolveNoiseLevel(double requested, vtkDataObject* input, const char* fieldName,
  const std::function<double()>& estimate, vtkMultiProcessController* controller, int& source)
{
  if (requested >= 0.0)
  {
    source = 2;
    return requested;
  }
  double upstream = 0.0;
  const bool local = GetFieldValue(input, fieldName, upstream) && upstream >= 0.0;
  // Every piece must take the same branch (the estimate is collective).
  const double all = AllReduce(controller, local ? 1.0 : 0.0, vtkCommunicator::MIN_OP);
  const double value = AllReduce(controller, local ? upstream : 0.0, vtkCommunicator::MAX_OP);
  if (all > 0.0)
  {
    source = 1;
    return value;
  }
  source = 0;
  return estimate();
}

double ResolveNoiseFloor(double requested, vtkDataSet* input, vtkDataArray* tensors,
  vtkMultiProcessController* controller, int& source)
{
  return ResolveNoiseLevel(requested, input, NoiseFloorArrayName, [&]() {
    const int nc = tensors ? tensors->GetNumberOfComponents() : 9;
    return TensorNoiseFloor(
      EstimateNoise(input, tensors, IndependentTensorComponents(nc), controller).Sigma);
  }, controller, source);
}

} // namespace tensorscope
