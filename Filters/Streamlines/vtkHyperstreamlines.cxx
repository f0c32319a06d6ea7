#include "vtkHyperstreamlines.h"

#include "tsFilterSupport.h"
#include "tsNoiseEstimate.h"
#include "tsHyperstreamline.h"
#include "tsSymmetricTensor.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <atomic>
#include <climits>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkHyperstreamlines);

namespace
{
using tensorscope::Matrix3;
using tensorscope::Vector3;
namespace hs = tensorscope::hyperstreamline;

/// The tensor point array read as symmetric tensors (float or double arrays
/// directly, others through a double copy).
struct TensorValues
{
  const double* Doubles = nullptr;
  const float* Floats = nullptr;
  int Components = 9;
  vtkSmartPointer<vtkDataArray> Keep;

  void Init(vtkDataArray* array)
  {
    this->Components = array->GetNumberOfComponents();
    if (auto* d = vtkDoubleArray::FastDownCast(array))
    {
      this->Doubles = d->GetPointer(0);
    }
    else if (auto* f = vtkFloatArray::FastDownCast(array))
    {
      this->Floats = f->GetPointer(0);
    }
    else
    {
      auto copy = vtkSmartPointer<vtkDoubleArray>::New();
      copy->DeepCopy(array);
      this->Keep = copy;
      this->Doubles = copy->GetPointer(0);
    }
  }
  /// acc (xx yy zz xy yz xz) += w T(id), symmetric part.
  template <typename T>
  static void AddFrom(const T* c, int nc, double w, double acc[6])
  {
    if (nc == 6)
    {
      for (int i = 0; i < 6; ++i)
      {
        acc[i] += w * double(c[i]);
      }
      return;
    }
    acc[0] += w * double(c[0]);
    acc[1] += w * double(c[4]);
    acc[2] += w * double(c[8]);
    acc[3] += w * 0.5 * (double(c[1]) + double(c[3]));
    acc[4] += w * 0.5 * (double(c[5]) + double(c[7]));
    acc[5] += w * 0.5 * (double(c[2]) + double(c[6]));
  }
  void Add(vtkIdType id, double w, double acc[6]) const
  {
    const vtkIdType offset = id * this->Components;
    if (this->Doubles)
    {
      AddFrom(this->Doubles + offset, this->Components, w, acc);
    }
    else
    {
      AddFrom(this->Floats + offset, this->Components, w, acc);
    }
  }
  static Matrix3 ToMatrix(const double s[6]) { return tensorscope::TensorFrom6(s); }
};

/// True for the cells of a piece that another piece owns.
inline bool IsGhost(const unsigned char* ghosts, vtkIdType cell)
{
  return ghosts && (ghosts[cell] & vtkDataSetAttributes::DUPLICATECELL);
}

/// Trilinear interpolation on an axis-aligned vtkImageData (thread-safe).
struct ImageField
{
  const TensorValues* Tensors = nullptr;
  const unsigned char* Ghosts = nullptr; ///< cell ghost flags (distributed pieces)
  double Origin[3], Spacing[3]; ///< of the whole image (vtkImageData's origin)
  int First[3];                 ///< the first index of this piece's extent
  int Dims[3];
  void Reset() {}
  /// The cell holding @p p (lower corner @p i0, local coordinates @p f); false outside.
  bool Locate(const Vector3& p, int i0[3], double f[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      // Index space of the whole image, then of this piece: subtracting the
      // integer First is exact, so every piece interpolates bit for bit as
      // one process does (lines handed over between pieces take the same steps).
      const double u = (p[a] - this->Origin[a]) / this->Spacing[a] - this->First[a];
      const double n = this->Dims[a] - 1;
      if (!(u >= -1e-9 && u <= n + 1e-9)) // also rejects NaN
      {
        return false;
      }
      int i = static_cast<int>(std::floor(u));
      i = std::min(std::max(i, 0), this->Dims[a] - 2);
      i0[a] = i;
      f[a] = std::min(std::max(u - i, 0.0), 1.0);
    }
    return true;
  }
  bool operator()(const Vector3& p, Matrix3& t) const
  {
    int i0[3];
    double f[3];
    if (!this->Locate(p, i0, f))
    {
      return false;
    }
    double acc[6] = { 0, 0, 0, 0, 0, 0 };
    const vtkIdType sx = 1, sy = this->Dims[0], sz = vtkIdType(this->Dims[0]) * this->Dims[1];
    const vtkIdType base = i0[0] + sy * i0[1] + sz * i0[2];
    for (int c = 0; c < 8; ++c)
    {
      const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
      const double w =
        (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]);
      if (w != 0.0)
      {
        this->Tensors->Add(base + dx * sx + dy * sy + dz * sz, w, acc);
      }
    }
    t = TensorValues::ToMatrix(acc);
    return t.allFinite(); // a missing value ends a line as the boundary does
  }
  /// In a cell of this piece (ghost cells included).
  bool Inside(const Vector3& p) const
  {
    int i0[3];
    double f[3];
    return this->Locate(p, i0, f);
  }
  /// In a cell this piece owns (not a ghost cell).
  bool Owned(const Vector3& p) const
  {
    int i0[3];
    double f[3];
    if (!this->Locate(p, i0, f))
    {
      return false;
    }
    const vtkIdType cell =
      i0[0] + vtkIdType(this->Dims[0] - 1) * (i0[1] + vtkIdType(this->Dims[1] - 1) * i0[2]);
    return !IsGhost(this->Ghosts, cell);
  }
};

/// Number of points a cell's interpolation weights cover: the corners of the
/// linear types (files may list more node ids, e.g. 20 for a hexahedron of
/// which VTK uses the first 8), else all points.
int InterpolatedPoints(vtkGenericCell* cell)
{
  switch (cell->GetCellType())
  {
    case VTK_TETRA:
      return 4;
    case VTK_PYRAMID:
      return 5;
    case VTK_WEDGE:
      return 6;
    case VTK_VOXEL:
    case VTK_HEXAHEDRON:
      return 8;
    default:
      return static_cast<int>(cell->GetNumberOfPoints());
  }
}

/// Interpolation in the cells of any data set: a shared static cell locator,
/// per-object cell and weights, and the last cell tried first. One object per
/// thread; Reset() before each line keeps lines independent of each other
/// (bit-identical for any thread count).
struct CellField
{
  vtkDataSet* Input = nullptr;
  vtkStaticCellLocator* Locator = nullptr;
  const TensorValues* Tensors = nullptr;
  const unsigned char* Ghosts = nullptr; ///< cell ghost flags (distributed pieces)
  vtkNew<vtkGenericCell> Cell;
  vtkIdType Last = -1;
  std::vector<double> Weights;

  void Init(vtkDataSet* input, vtkStaticCellLocator* locator, const TensorValues* tensors)
  {
    this->Input = input;
    this->Locator = locator;
    this->Tensors = tensors;
    this->Weights.assign(std::max(8, input->GetMaxCellSize()) + 8, 0.0);
  }
  void Reset() { this->Last = -1; }
  /// The cell holding @p p (this->Cell, weights in this->Weights); -1 outside.
  vtkIdType Locate(const Vector3& p)
  {
    double x[3] = { p[0], p[1], p[2] }, closest[3], pcoords[3], dist2 = 0.0;
    int subId = 0;
    if (!p.allFinite())
    {
      return -1;
    }
    if (this->Last >= 0 &&
      this->Cell->EvaluatePosition(x, closest, subId, pcoords, dist2, this->Weights.data()) == 1)
    {
      return this->Last;
    }
    this->Last = this->Locator->FindCell(x, 0.0, this->Cell, subId, pcoords, this->Weights.data());
    return this->Last;
  }
  bool operator()(const Vector3& p, Matrix3& t)
  {
    if (this->Locate(p) < 0)
    {
      return false;
    }
    double acc[6] = { 0, 0, 0, 0, 0, 0 };
    const int n = std::min<int>(InterpolatedPoints(this->Cell), this->Cell->GetNumberOfPoints());
    for (int i = 0; i < n; ++i)
    {
      this->Tensors->Add(this->Cell->GetPointId(i), this->Weights[i], acc);
    }
    t = TensorValues::ToMatrix(acc);
    return t.allFinite(); // a missing value ends a line as the boundary does
  }
  bool Inside(const Vector3& p) { return this->Locate(p) >= 0; }
  bool Owned(const Vector3& p)
  {
    const vtkIdType cell = this->Locate(p);
    return cell >= 0 && !IsGhost(this->Ghosts, cell);
  }
};

/// The mean cell size: image spacing (geometric mean over the 3D axes) or
/// the cube root of the bounding-box volume per cell.
double CellSize(vtkDataSet* input)
{
  if (auto* image = vtkImageData::SafeDownCast(input))
  {
    const double* s = image->GetSpacing();
    return std::cbrt(std::abs(s[0] * s[1] * s[2]));
  }
  double b[6];
  input->GetBounds(b);
  const double volume = (b[1] - b[0]) * (b[3] - b[2]) * (b[5] - b[4]);
  const vtkIdType cells = std::max<vtkIdType>(1, input->GetNumberOfCells());
  double size = std::cbrt(volume / double(cells));
  if (!(size > 0.0))
  {
    size = input->GetLength() / std::cbrt(double(cells));
  }
  return size > 0.0 ? size : 1.0;
}

/// One output polyline: a whole line, or (distributed) the part of a line
/// that one piece traced, with the whole line's stop reasons and length.
struct OutputLine
{
  const std::vector<hs::LinePoint>* Points = nullptr;
  vtkIdType Seed = -1;
  int BackwardReason = hs::NotIntegrated;
  int ForwardReason = hs::NotIntegrated;
  double Length = 0.0;
  /// A closed orbit (a stop reason ClosedOrbit).
  bool Closed() const
  {
    return this->BackwardReason == hs::ClosedOrbit || this->ForwardReason == hs::ClosedOrbit;
  }
  /// The polyline repeats its first point id instead of its last point: a
  /// closed orbit held whole (it ends exactly where it starts).
  bool ReusesFirstPoint() const
  {
    return this->Closed() && this->Points->size() >= 3 &&
      this->Points->front().Position == this->Points->back().Position;
  }
};

/// The output of all lines, in order.
void BuildOutput(const std::vector<OutputLine>& lines, int field, vtkPolyData* output)
{
  vtkIdType total = 0; // points
  vtkIdType ids = 0;   // point ids of the polylines
  vtkIdType kept = 0;
  for (const OutputLine& l : lines)
  {
    if (l.Points->size() >= 2)
    {
      ids += static_cast<vtkIdType>(l.Points->size());
      total += static_cast<vtkIdType>(l.Points->size()) - (l.ReusesFirstPoint() ? 1 : 0);
      ++kept;
    }
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(total);
  auto vectorArray = [&](const char* name, int components) {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name);
    a->SetNumberOfComponents(components);
    a->SetNumberOfTuples(total);
    return a;
  };
  auto values = vectorArray("Eigenvalues", 3);
  auto tangent = vectorArray("Tangent", 3);
  auto t1 = vectorArray("TransverseEigenvector1", 3);
  auto t2 = vectorArray("TransverseEigenvector2", 3);
  auto tvalues = vectorArray("TransverseEigenvalues", 2);
  auto arc = vectorArray("ArcLength", 1);
  auto intArray = [&](const char* name) {
    auto a = vtkSmartPointer<vtkIntArray>::New();
    a->SetName(name);
    a->SetNumberOfTuples(kept);
    return a;
  };
  auto seedArray = vtkSmartPointer<vtkIdTypeArray>::New();
  seedArray->SetName("SeedId");
  seedArray->SetNumberOfTuples(kept);
  auto fieldArray = intArray("EigenvectorField");
  auto backward = intArray("StopReasonBackward");
  auto forward = intArray("StopReasonForward");
  auto closed = intArray("Closed");
  auto length = vtkSmartPointer<vtkDoubleArray>::New();
  length->SetName("Length");
  length->SetNumberOfTuples(kept);
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(kept, ids);
  const int o1 = field == hs::Major ? hs::Medium : hs::Major;
  const int o2 = field == hs::Minor ? hs::Medium : hs::Minor;
  vtkIdType next = 0, cell = 0;
  for (const OutputLine& l : lines)
  {
    const std::vector<hs::LinePoint>& linePoints = *l.Points;
    if (linePoints.size() < 2)
    {
      continue;
    }
    cells->InsertNextCell(static_cast<vtkIdType>(linePoints.size()));
    // A closed line is written without the copy of its seed that closes it
    // (the first point of an orbit traced backward, else the last), and the
    // polyline starts and ends on the seed's id.
    const bool reuse = l.ReusesFirstPoint();
    const bool closedBackward = reuse && linePoints.front().ArcLength != 0.0;
    const std::size_t begin = closedBackward ? 1 : 0;
    const std::size_t end = linePoints.size() - (reuse && !closedBackward ? 1 : 0);
    const vtkIdType seedId = closedBackward ? next + vtkIdType(end - begin) - 1 : next;
    if (closedBackward)
    {
      cells->InsertCellPoint(seedId);
    }
    Vector3 previous1 = Vector3::Zero();
    for (std::size_t i = begin; i < end; ++i, ++next)
    {
      const hs::LinePoint& q = linePoints[i];
      cells->InsertCellPoint(next);
      points->SetPoint(next, q.Position.data());
      values->SetTuple(next, q.Frame.Values.data());
      tangent->SetTuple(next, q.Tangent.data());
      // Transverse frame: signs continuous along the line, right-handed.
      Vector3 e1 = q.Frame.Vectors.col(o1);
      if (i > begin && e1.dot(previous1) < 0.0)
      {
        e1 = -e1;
      }
      previous1 = e1;
      const Vector3 e2 = q.Tangent.cross(e1);
      t1->SetTuple(next, e1.data());
      t2->SetTuple(next, e2.data());
      tvalues->SetTuple2(next, q.Frame.Values[o1], q.Frame.Values[o2]);
      arc->SetValue(next, q.ArcLength);
    }
    if (reuse && !closedBackward)
    {
      cells->InsertCellPoint(seedId); // closed: ends on its first point
    }
    seedArray->SetValue(cell, l.Seed);
    fieldArray->SetValue(cell, field);
    backward->SetValue(cell, l.BackwardReason);
    forward->SetValue(cell, l.ForwardReason);
    closed->SetValue(cell, l.Closed() ? 1 : 0);
    length->SetValue(cell, l.Length);
    ++cell;
  }
  output->SetPoints(points);
  output->SetLines(cells);
  output->GetPointData()->AddArray(values);
  output->GetPointData()->AddArray(tangent);
  output->GetPointData()->AddArray(t1);
  output->GetPointData()->AddArray(t2);
  output->GetPointData()->AddArray(tvalues);
  output->GetPointData()->AddArray(arc);
  output->GetPointData()->SetActiveScalars("Eigenvalues");
  output->GetPointData()->SetActiveVectors("Tangent");
  output->GetCellData()->AddArray(seedArray);
  output->GetCellData()->AddArray(fieldArray);
  output->GetCellData()->AddArray(backward);
  output->GetCellData()->AddArray(forward);
  output->GetCellData()->AddArray(closed);
  output->GetCellData()->AddArray(length);
}

/// @p local from every rank, concatenated in rank order.
std::vector<double> AllGatherDoubles(vtkMultiProcessController* c, const std::vector<double>& local)
{
  const int size = c->GetNumberOfProcesses();
  long long mine = static_cast<long long>(local.size());
  std::vector<long long> counts(size, 0);
  c->AllGather(&mine, counts.data(), 1);
  std::vector<vtkIdType> lengths(size), offsets(size);
  vtkIdType total = 0;
  for (int k = 0; k < size; ++k)
  {
    offsets[k] = total;
    lengths[k] = static_cast<vtkIdType>(counts[k]);
    total += lengths[k];
  }
  std::vector<double> all(static_cast<std::size_t>(std::max<vtkIdType>(total, 1)), 0.0);
  const double none = 0.0;
  c->AllGatherV(local.empty() ? &none : local.data(), all.data(), static_cast<vtkIdType>(mine),
    lengths.data(), offsets.data());
  all.resize(static_cast<std::size_t>(total));
  return all;
}

/// The part of a line one piece traced, in the order of the arc length.
struct Segment
{
  vtkIdType Seed = -1;
  std::vector<hs::LinePoint> Points;
};

/// One direction of a line to be continued on another piece.
struct Pending
{
  vtkIdType Seed = -1;
  int Forward = 1; ///< 1 forward, 0 backward
  int Edge = 0;    ///< 0: entered a ghost cell (its owner goes on); 1: met the piece's edge
  int From = 0;    ///< the rank where it stopped
  hs::IntegrationState State; ///< (its History is not sent: see Delta)
  /// The points of the closed-orbit history this piece added (all of them
  /// on the first piece): every rank appends them to its copy of the
  /// direction's history, so the history reaches each rank once.
  std::vector<hs::OrbitHistory::Entry> Delta;

  static constexpr int Header = 22;
  static constexpr int EntrySize = 7;
  void Pack(std::vector<double>& out) const
  {
    const hs::IntegrationState& st = this->State;
    const double v[Header] = { double(this->Seed), double(this->Forward), double(this->Edge),
      double(this->From), st.Position[0], st.Position[1], st.Position[2], st.Direction[0],
      st.Direction[1], st.Direction[2], st.Step, st.Length, double(st.Steps), st.Seed[0],
      st.Seed[1], st.Seed[2], st.SeedDirection[0], st.SeedDirection[1], st.SeedDirection[2],
      st.Turning, st.LeftSeed ? 1.0 : 0.0, double(this->Delta.size()) };
    out.insert(out.end(), v, v + Header);
    for (const hs::OrbitHistory::Entry& e : this->Delta)
    {
      const double w[EntrySize] = { e.Position[0], e.Position[1], e.Position[2], e.Tangent[0],
        e.Tangent[1], e.Tangent[2], e.Turning };
      out.insert(out.end(), w, w + EntrySize);
    }
  }
  /// The record at @p v (of at most @p available doubles); @p used receives its size.
  static Pending Unpack(const double* v, std::size_t available, std::size_t& used)
  {
    Pending q;
    used = available;
    if (available < std::size_t(Header))
    {
      return q;
    }
    q.Seed = static_cast<vtkIdType>(v[0]);
    q.Forward = static_cast<int>(v[1]);
    q.Edge = static_cast<int>(v[2]);
    q.From = static_cast<int>(v[3]);
    q.State.Position = Vector3(v[4], v[5], v[6]);
    q.State.Direction = Vector3(v[7], v[8], v[9]);
    q.State.Step = v[10];
    q.State.Length = v[11];
    q.State.Steps = static_cast<int>(v[12]);
    q.State.Seed = Vector3(v[13], v[14], v[15]);
    q.State.SeedDirection = Vector3(v[16], v[17], v[18]);
    q.State.Turning = v[19];
    q.State.LeftSeed = v[20] != 0.0;
    const std::size_t entries = static_cast<std::size_t>(v[21]);
    const std::size_t size = Header + EntrySize * entries;
    if (size > available)
    {
      return q;
    }
    used = size;
    q.Delta.resize(entries);
    for (std::size_t i = 0; i < entries; ++i)
    {
      const double* w = v + Header + EntrySize * i;
      q.Delta[i].Position = Vector3(w[0], w[1], w[2]);
      q.Delta[i].Tangent = Vector3(w[3], w[4], w[5]);
      q.Delta[i].Turning = w[6];
    }
    return q;
  }
};

/// What the pieces traced together, as seen by one rank.
struct DistributedLines
{
  std::vector<Segment> Segments;                ///< this rank's parts, by seed and arc length
  std::vector<int> BackwardReason, ForwardReason; ///< per seed, over all ranks
  std::vector<double> Length;                   ///< per seed, over all ranks
  vtkIdType Seeds = 0, Outside = 0, Degenerate = 0;
};

/**
 * Lines from source seeds on a distributed data set, identical to the lines
 * of one process. Every rank gets every seed; the lowest rank owning a seed
 * (a non-ghost cell holds it) traces it until the line enters a ghost cell
 * (another rank's cell) or meets the edge of the piece. The rank owning the
 * point where it stopped (or, at a piece edge, any other rank holding it)
 * goes on from the exact integration state (tsHyperstreamline.h Continue),
 * so the steps are those of one process; rounds of exchange go on until no
 * line is left to continue. A pending direction carries the points it added
 * to its closed-orbit history; every rank keeps each direction's history
 * (appended in the order of the rounds, as one tracer builds it), and the
 * rank that goes on starts from it, so closed orbits and limit cycles are
 * detected as in one process. Stop reasons are reduced per line; where a
 * direction closed (ClosedOrbit with both directions traced), the parts of
 * the other direction are dropped as one process never traces them
 * (tsHyperstreamline.h Trace), then lengths are reduced.
 * @p withField(body) calls body(field) with a field of this piece
 * (interpolation, Inside(p), Owned(p)); @p hasData false for an empty piece.
 */
template <typename WithField>
void TraceDistributed(vtkMultiProcessController* controller, vtkDataSet* seeds, bool hasData,
  const WithField& withField, const hs::Options& options, DistributedLines& result)
{
  const int rank = controller->GetLocalProcessId();
  std::vector<double> localSeeds;
  if (seeds)
  {
    for (vtkIdType i = 0; i < seeds->GetNumberOfPoints(); ++i)
    {
      double x[3];
      seeds->GetPoint(i, x);
      localSeeds.insert(localSeeds.end(), x, x + 3);
    }
  }
  const std::vector<double> all = AllGatherDoubles(controller, localSeeds);
  const vtkIdType n = static_cast<vtkIdType>(all.size() / 3);
  result.Seeds = n;
  result.BackwardReason.assign(n, hs::NotIntegrated);
  result.ForwardReason.assign(n, hs::NotIntegrated);
  result.Length.assign(n, 0.0);
  if (n == 0)
  {
    return;
  }
  auto seedPoint = [&](vtkIdType i) { return Vector3(all[3 * i], all[3 * i + 1], all[3 * i + 2]); };

  // Lowest claiming rank wins (claims computed in parallel, reduced with MIN).
  auto claim = [&](vtkIdType count, const auto& claims) {
    std::vector<int> mine(count, INT_MAX), owner(count, INT_MAX);
    if (hasData && count > 0)
    {
      vtkSMPTools::For(0, count, [&](vtkIdType first, vtkIdType last) {
        withField([&](auto& field) {
          for (vtkIdType i = first; i < last; ++i)
          {
            mine[i] = claims(field, i) ? rank : INT_MAX;
          }
        });
      });
    }
    if (count > 0)
    {
      controller->AllReduce(mine.data(), owner.data(), count, vtkCommunicator::MIN_OP);
    }
    return owner;
  };
  const std::vector<int> seedOwner =
    claim(n, [&](auto& field, vtkIdType i) { return field.Owned(seedPoint(i)); });

  std::vector<int> backward(n, hs::NotIntegrated), forward(n, hs::NotIntegrated);
  std::vector<Pending> pending;
  vtkIdType degenerate = 0;
  auto setReason = [&](vtkIdType seed, int isForward, int reason) {
    (isForward ? forward : backward)[seed] = reason;
  };
  auto keep = [&](Segment&& segment) {
    if (segment.Points.size() >= 2)
    {
      result.Segments.push_back(std::move(segment));
    }
  };
  // Every rank's copy of the closed-orbit history of each handed-over direction.
  std::map<std::pair<vtkIdType, int>, hs::OrbitHistory> histories;
  const double historyCell =
    hs::OrbitHistoryCell(options, hs::ClosedOrbitTolerance(options));
  // What a direction that stopped here with @p reason becomes; @p known:
  // the size of its history on every rank before this piece traced it.
  auto stopped = [&](vtkIdType seed, int isForward, hs::StopReason reason,
                   hs::IntegrationState& state, bool progressed, std::size_t known) {
    if (reason == hs::HandedOver || (reason == hs::OutOfDomain && progressed))
    {
      Pending q;
      q.Seed = seed;
      q.Forward = isForward;
      q.Edge = reason == hs::OutOfDomain ? 1 : 0;
      q.From = rank;
      const std::vector<hs::OrbitHistory::Entry>& entries = state.History.GetEntries();
      q.Delta.assign(entries.begin() + std::min(known, entries.size()), entries.end());
      state.History = hs::OrbitHistory();
      q.State = state;
      pending.push_back(std::move(q));
    }
    else
    {
      setReason(seed, isForward, reason);
    }
  };

  // The seeds this rank owns.
  {
    std::vector<vtkIdType> mine;
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (seedOwner[i] == rank)
      {
        mine.push_back(i);
      }
    }
    const vtkIdType m = static_cast<vtkIdType>(mine.size());
    std::vector<hs::Line> lines(m);
    std::vector<std::array<hs::IntegrationState, 2>> ends(m);
    vtkSMPTools::For(0, m, [&](vtkIdType first, vtkIdType last) {
      withField([&](auto& field) {
        hs::Tracer<std::remove_reference_t<decltype(field)>> tracer(field, options);
        tracer.SetLeaveTest([&field](const Vector3& p) { return !field.Owned(p); });
        for (vtkIdType k = first; k < last; ++k)
        {
          field.Reset();
          lines[k] = tracer.Trace(seedPoint(mine[k]), {}, ends[k].data());
        }
      });
    });
    for (vtkIdType k = 0; k < m; ++k)
    {
      const vtkIdType seed = mine[k];
      hs::Line& line = lines[k];
      if (!line.SeedValid)
      {
        ++degenerate;
        setReason(seed, 0, line.BackwardReason);
        setReason(seed, 1, line.ForwardReason);
        continue;
      }
      if (options.IntegrationDirection != hs::Forward)
      {
        stopped(seed, 0, line.BackwardReason, ends[k][0], true, 0);
      }
      if (options.IntegrationDirection != hs::Backward)
      {
        stopped(seed, 1, line.ForwardReason, ends[k][1], true, 0);
      }
      Segment segment;
      segment.Seed = seed;
      segment.Points = std::move(line.Points);
      keep(std::move(segment));
    }
  }

  // Rounds of hand-over until no line is left to continue.
  for (int round = 0;; ++round)
  {
    std::vector<double> packed;
    for (const Pending& q : pending)
    {
      q.Pack(packed);
    }
    pending.clear();
    const std::vector<double> gathered = AllGatherDoubles(controller, packed);
    if (gathered.empty())
    {
      break;
    }
    std::vector<Pending> items;
    for (std::size_t offset = 0; offset < gathered.size();)
    {
      std::size_t used = 0;
      items.push_back(
        Pending::Unpack(gathered.data() + offset, gathered.size() - offset, used));
      offset += used;
      // Every rank extends its copy of the direction's history alike.
      Pending& q = items.back();
      if (options.DetectClosedOrbits)
      {
        auto it = histories.try_emplace(std::make_pair(q.Seed, q.Forward), historyCell).first;
        for (const hs::OrbitHistory::Entry& e : q.Delta)
        {
          it->second.Add(e);
        }
      }
      q.Delta.clear();
    }
    const vtkIdType count = static_cast<vtkIdType>(items.size());
    const std::vector<int> owner = claim(count, [&](auto& field, vtkIdType j) {
      const Pending& q = items[j];
      return q.Edge ? (q.From != rank && field.Inside(q.State.Position))
                    : field.Owned(q.State.Position);
    });
    std::vector<vtkIdType> mine;
    for (vtkIdType j = 0; j < count; ++j)
    {
      if (owner[j] == rank)
      {
        mine.push_back(j);
      }
      else if (owner[j] == INT_MAX && items[j].From == rank)
      {
        // Nobody holds the point: the line has reached the domain's boundary.
        setReason(items[j].Seed, items[j].Forward, hs::OutOfDomain);
      }
    }
    const vtkIdType m = static_cast<vtkIdType>(mine.size());
    std::vector<Segment> parts(m);
    std::vector<hs::StopReason> reasons(m, hs::NotIntegrated);
    std::vector<hs::IntegrationState> states(m);
    std::vector<int> progressed(m, 0);
    std::vector<std::size_t> known(m, 0);
    for (vtkIdType k = 0; k < m; ++k)
    {
      const Pending& q = items[mine[k]];
      states[k] = q.State;
      auto it = histories.find(std::make_pair(q.Seed, q.Forward));
      if (it != histories.end())
      {
        states[k].History = it->second; // the points before, as one tracer has them
        known[k] = it->second.GetEntries().size();
      }
    }
    vtkSMPTools::For(0, m, [&](vtkIdType first, vtkIdType last) {
      withField([&](auto& field) {
        hs::Tracer<std::remove_reference_t<decltype(field)>> tracer(field, options);
        tracer.SetLeaveTest([&field](const Vector3& p) { return !field.Owned(p); });
        for (vtkIdType k = first; k < last; ++k)
        {
          const Pending& q = items[mine[k]];
          const double sign = q.Forward ? 1.0 : -1.0;
          field.Reset();
          hs::LinePoint start;
          start.Position = q.State.Position;
          tracer.Sample(start.Position, start.Frame);
          start.Tangent = q.State.Direction;
          start.ArcLength = sign * q.State.Length;
          std::vector<hs::LinePoint> points{ start };
          reasons[k] = tracer.Continue(states[k], sign, points, {});
          progressed[k] = states[k].Steps > q.State.Steps;
          if (!q.Forward)
          {
            std::reverse(points.begin(), points.end());
            for (hs::LinePoint& point : points)
            {
              point.Tangent = -point.Tangent;
            }
          }
          parts[k].Seed = q.Seed;
          parts[k].Points = std::move(points);
        }
      });
    });
    for (vtkIdType k = 0; k < m; ++k)
    {
      const Pending& q = items[mine[k]];
      stopped(q.Seed, q.Forward, reasons[k], states[k], progressed[k] != 0, known[k]);
      keep(std::move(parts[k]));
    }
    if (round > 100000)
    {
      break; // cannot happen: every hand-over follows progress along a line
    }
  }

  // Per line over all ranks: stop reasons (set by the one rank where each
  // direction ended), closed orbits kept once, and arc-length extent.
  controller->AllReduce(backward.data(), result.BackwardReason.data(), n, vtkCommunicator::MAX_OP);
  controller->AllReduce(forward.data(), result.ForwardReason.data(), n, vtkCommunicator::MAX_OP);
  if (options.IntegrationDirection == hs::Both)
  {
    // As Trace: a closed backward direction is the orbit (the forward
    // direction is not traced), else a closed forward one is.
    std::vector<int> drop(n, 0); // 1: the forward points, -1: the backward points
    for (vtkIdType i = 0; i < n; ++i)
    {
      int& b = result.BackwardReason[i];
      int& f = result.ForwardReason[i];
      if (b == hs::ClosedOrbit || f == hs::ClosedOrbit)
      {
        drop[i] = b == hs::ClosedOrbit ? 1 : -1;
        b = f = hs::ClosedOrbit;
      }
    }
    std::vector<Segment> kept;
    for (Segment& segment : result.Segments)
    {
      const int d = drop[segment.Seed];
      if (d != 0)
      {
        auto& points = segment.Points;
        points.erase(std::remove_if(points.begin(), points.end(),
                       [d](const hs::LinePoint& q) { return d * q.ArcLength > 0.0; }),
          points.end());
      }
      if (segment.Points.size() >= 2)
      {
        kept.push_back(std::move(segment));
      }
    }
    result.Segments = std::move(kept);
  }
  std::vector<double> lowArc(n, std::numeric_limits<double>::infinity());
  std::vector<double> highArc(n, -std::numeric_limits<double>::infinity());
  for (const Segment& segment : result.Segments)
  {
    for (const hs::LinePoint& q : segment.Points)
    {
      lowArc[segment.Seed] = std::min(lowArc[segment.Seed], q.ArcLength);
      highArc[segment.Seed] = std::max(highArc[segment.Seed], q.ArcLength);
    }
  }
  std::vector<double> low(n), high(n);
  controller->AllReduce(lowArc.data(), low.data(), n, vtkCommunicator::MIN_OP);
  controller->AllReduce(highArc.data(), high.data(), n, vtkCommunicator::MAX_OP);
  for (vtkIdType i = 0; i < n; ++i)
  {
    result.Length[i] = high[i] > low[i] ? high[i] - low[i] : 0.0;
  }
  long long localDegenerate = degenerate, totalDegenerate = 0;
  controller->AllReduce(&localDegenerate, &totalDegenerate, 1, vtkCommunicator::SUM_OP);
  result.Degenerate = static_cast<vtkIdType>(totalDegenerate);
  result.Outside = static_cast<vtkIdType>(std::count(seedOwner.begin(), seedOwner.end(), INT_MAX));
  std::stable_sort(result.Segments.begin(), result.Segments.end(),
    [](const Segment& a, const Segment& b) {
      return a.Seed != b.Seed ? a.Seed < b.Seed
                              : a.Points.front().ArcLength < b.Points.front().ArcLength;
    });
}
} // namespace

//------------------------------------------------------------------------------
vtkHyperstreamlines::vtkHyperstreamlines()
{
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::TENSORS);
}

//------------------------------------------------------------------------------
void vtkHyperstreamlines::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* fields[] = { "Major", "Medium", "Minor" };
  static const char* directions[] = { "Forward", "Backward", "Both" };
  os << indent << "EigenvectorField: " << fields[this->EigenvectorField] << "\n";
  os << indent << "SeedingMode: " << (this->SeedingMode == SOURCE ? "Source" : "EvenlySpaced")
     << "\n";
  os << indent << "SeparationDistance: " << this->SeparationDistance << "\n";
  os << indent << "TestDistanceRatio: " << this->TestDistanceRatio << "\n";
  os << indent << "StepSize: " << this->StepSize << "\n";
  os << indent << "MinimumStep: " << this->MinimumStep << "\n";
  os << indent << "MaximumStep: " << this->MaximumStep << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaximumLength: " << this->MaximumLength << "\n";
  os << indent << "MaximumNumberOfSteps: " << this->MaximumNumberOfSteps << "\n";
  os << indent << "DegenerateThreshold: " << this->DegenerateThreshold << "\n";
  os << indent << "NoiseFloor: " << this->NoiseFloor << "\n";
  os << indent << "MinimumSignalToNoise: " << this->MinimumSignalToNoise << "\n";
  os << indent << "UseEigenvalueRange: " << this->UseEigenvalueRange << "\n";
  os << indent << "EigenvalueRange: " << this->EigenvalueRange[0] << " "
     << this->EigenvalueRange[1] << "\n";
  os << indent << "IntegrationDirection: " << directions[this->IntegrationDirection] << "\n";
  os << indent << "DetectClosedOrbits: " << this->DetectClosedOrbits << "\n";
  os << indent << "ClosedOrbitTolerance: " << this->ClosedOrbitTolerance << "\n";
}

//------------------------------------------------------------------------------
int vtkHyperstreamlines::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkHyperstreamlines::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // In a distributed pipeline a line is handed to the piece owning the cell it
  // enters; two ghost layers hold the Runge-Kutta stages of a step (up to one
  // cell long by default) taken from the last owned cell.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int ghosts =
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), ghosts + 2);
  return 1;
}

//------------------------------------------------------------------------------
int vtkHyperstreamlines::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkDataSet* seeds = inputVector[1]->GetNumberOfInformationObjects()
    ? vtkDataSet::GetData(inputVector[1], 0)
    : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Hyperstreamlines: the input must be a vtkDataSet.");
    return 0;
  }
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const bool distributed = tensorscope::IsDistributed(outputVector);
  const bool hasData = input->GetNumberOfPoints() > 0;

  // ---- validate (in a distributed pipeline every rank learns whether any
  // rank rejected its piece, and all return together)
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  std::string name;
  vtkDataArray* tensors = nullptr;
  // (selected first: it sets association)
  vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector, association);
  std::string problem = tensorscope::CheckTensorInput(this, selected, association, input,
    distributed, tensors, name, "hyperstreamlines need");
  double largest = 0.0;
  if (problem.empty() && tensors)
  {
    for (int c = 0; c < tensors->GetNumberOfComponents(); ++c)
    {
      const double* r = tensors->GetRange(c);
      largest = std::max({ largest, std::abs(r[0]), std::abs(r[1]) });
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
    vtkErrorMacro("Hyperstreamlines: " << problem << ".");
    return 0;
  }
  if (distributed)
  {
    double global = largest;
    controller->AllReduce(&largest, &global, 1, vtkCommunicator::MAX_OP);
    largest = global;
  }
  // The noise floor (collective) and the deviator below which lines stop.
  int noiseSource = 0;
  const double noiseFloor = tensorscope::ResolveNoiseFloor(this->NoiseFloor,
    hasData ? input : nullptr, hasData ? tensors : nullptr, distributed ? controller : nullptr,
    noiseSource);
  if (largest == 0.0)
  {
    problem = "the tensor array " + name + " is zero everywhere; it has no eigenvectors to follow";
  }
  else if (this->SeedingMode == SOURCE && !seeds)
  {
    problem = "SeedingMode is Source but no seed source is connected to input port 1 "
              "(SetSourceConnection), or choose EvenlySpaced seeding";
  }
  else if (!distributed && this->SeedingMode == SOURCE && seeds->GetNumberOfPoints() == 0)
  {
    problem = "the seed source has no points";
  }
  if (!problem.empty())
  {
    vtkErrorMacro("Hyperstreamlines: " << problem << ".");
    return 0;
  }

  // ---- interpolation
  TensorValues values;
  if (hasData)
  {
    values.Init(tensors);
  }
  double bounds[6] = { 0, 0, 0, 0, 0, 0 };
  if (hasData)
  {
    input->GetBounds(bounds);
  }
  const unsigned char* ghosts = nullptr;
  if (vtkUnsignedCharArray* g = hasData ? input->GetCellGhostArray() : nullptr)
  {
    ghosts = g->GetPointer(0);
  }
  auto* image = vtkImageData::SafeDownCast(input);
  double cellSize = hasData ? CellSize(input) : 1.0;
  double wholeBounds[6]; // of all pieces
  std::copy(bounds, bounds + 6, wholeBounds);
  double diagonal = hasData ? input->GetLength() : 0.0;
  if (distributed)
  {
    // The whole data set's cell size and diagonal (the units of the step
    // lengths and the default separation), as one process would see them.
    const double lowest = -std::numeric_limits<double>::infinity();
    double local[8], global[8];
    for (int a = 0; a < 3; ++a)
    {
      local[2 * a] = hasData ? -bounds[2 * a] : lowest;
      local[2 * a + 1] = hasData ? bounds[2 * a + 1] : lowest;
    }
    local[6] = hasData && image ? cellSize : 0.0;
    long long owned = 0, allOwned = 0;
    for (vtkIdType c = 0; hasData && c < input->GetNumberOfCells(); ++c)
    {
      owned += IsGhost(ghosts, c) ? 0 : 1;
    }
    controller->AllReduce(local, global, 7, vtkCommunicator::MAX_OP);
    controller->AllReduce(&owned, &allOwned, 1, vtkCommunicator::SUM_OP);
    const double dx = global[1] + global[0], dy = global[3] + global[2], dz = global[5] + global[4];
    for (int a = 0; a < 3; ++a)
    {
      wholeBounds[2 * a] = -global[2 * a];
      wholeBounds[2 * a + 1] = global[2 * a + 1];
    }
    diagonal = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (global[6] > 0.0)
    {
      cellSize = global[6]; // image spacing, the same on every piece
    }
    else if (allOwned > 0 && dx * dy * dz > 0.0)
    {
      cellSize = std::cbrt(dx * dy * dz / double(allOwned));
    }
  }
  const double separation =
    this->SeparationDistance > 0.0 ? this->SeparationDistance : diagonal / 20.0;

  hs::Options options;
  options.Field = this->EigenvectorField;
  options.InitialStep = this->StepSize * cellSize;
  options.MinimumStep = this->MinimumStep * cellSize;
  options.MaximumStep = this->MaximumStep * cellSize;
  options.Tolerance = this->Tolerance * cellSize;
  options.MaximumLength = this->MaximumLength;
  options.MaximumNumberOfSteps = this->MaximumNumberOfSteps;
  options.DegenerateThreshold = this->DegenerateThreshold;
  options.MinimumDeviator = this->MinimumSignalToNoise * noiseFloor;
  options.UseEigenvalueRange = this->UseEigenvalueRange;
  options.EigenvalueRange[0] = this->EigenvalueRange[0];
  options.EigenvalueRange[1] = this->EigenvalueRange[1];
  options.IntegrationDirection = this->IntegrationDirection;
  options.DetectClosedOrbits = this->DetectClosedOrbits;
  options.ClosedOrbitTolerance = this->ClosedOrbitTolerance * cellSize;
  double orbitTolerance = this->DetectClosedOrbits ? options.ClosedOrbitTolerance : 0.0;
  if (this->SeedingMode == EVENLY_SPACED)
  {
    const double cap = 0.5 * this->TestDistanceRatio * separation;
    options.MaximumStep = std::min(options.MaximumStep, cap);
    options.MinimumStep = std::min(options.MinimumStep, options.MaximumStep);
    options.InitialStep = std::min(options.InitialStep, options.MaximumStep);
  }

  bool axisAligned = false;
  if (image && hasData)
  {
    vtkMatrix3x3* direction = image->GetDirectionMatrix();
    axisAligned = direction->IsIdentity() && image->GetSpacing()[0] > 0 &&
      image->GetSpacing()[1] > 0 && image->GetSpacing()[2] > 0;
  }
  vtkSmartPointer<vtkStaticCellLocator> locator;
  if (hasData && !axisAligned)
  {
    locator = vtkSmartPointer<vtkStaticCellLocator>::New();
    locator->SetDataSet(input);
    locator->BuildLocator();
    vtkNew<vtkGenericCell> warm;
    input->GetCell(0, warm); // builds any lazy structures before threads use them
  }
  this->UpdateProgress(0.05);

  std::vector<hs::Line> lines;
  std::vector<OutputLine> outputLines;
  vtkIdType rejected = 0;
  // Runs @p body with a field callable (image fast path or cells).
  auto withField = [&](auto&& body) {
    if (axisAligned)
    {
      ImageField field;
      field.Tensors = &values;
      field.Ghosts = ghosts;
      image->GetOrigin(field.Origin);
      image->GetSpacing(field.Spacing);
      image->GetDimensions(field.Dims);
      int extent[6];
      image->GetExtent(extent);
      for (int a = 0; a < 3; ++a)
      {
        field.First[a] = extent[2 * a];
      }
      body(field);
    }
    else
    {
      CellField field;
      field.Init(input, locator, &values);
      field.Ghosts = ghosts;
      body(field);
    }
  };
  auto reportSeeds = [&](vtkIdType n, vtkIdType outsideCount) {
    if (outsideCount == n)
    {
      vtkErrorMacro("Hyperstreamlines: none of the " << n
                                                     << " seeds lies inside the domain (bounds "
                                                     << wholeBounds[0] << " " << wholeBounds[1]
                                                     << ", " << wholeBounds[2] << " "
                                                     << wholeBounds[3] << ", " << wholeBounds[4]
                                                     << " " << wholeBounds[5] << ").");
      return false;
    }
    if (rejected > 0)
    {
      vtkWarningMacro("Hyperstreamlines: " << rejected << " of " << n
                                           << " seeds were outside the domain (" << outsideCount
                                           << ") or at degenerate points; they start no line.");
    }
    return true;
  };

  DistributedLines distributedLines;
  if (this->SeedingMode == SOURCE && distributed)
  {
    TraceDistributed(controller, seeds, hasData, withField, options, distributedLines);
    const vtkIdType n = distributedLines.Seeds;
    if (n == 0)
    {
      vtkErrorMacro("Hyperstreamlines: the seed source has no points (on any piece).");
      return 0;
    }
    rejected = distributedLines.Outside + distributedLines.Degenerate;
    if (!reportSeeds(n, distributedLines.Outside))
    {
      return 0;
    }
    for (const Segment& segment : distributedLines.Segments)
    {
      OutputLine l;
      l.Points = &segment.Points;
      l.Seed = segment.Seed;
      l.BackwardReason = distributedLines.BackwardReason[segment.Seed];
      l.ForwardReason = distributedLines.ForwardReason[segment.Seed];
      l.Length = distributedLines.Length[segment.Seed];
      outputLines.push_back(l);
    }
  }
  else if (this->SeedingMode == SOURCE)
  {
    const vtkIdType n = seeds->GetNumberOfPoints();
    lines.resize(n);
    std::vector<unsigned char> outside(n, 0);
    const vtkIdType batch = 2048;
    bool aborted = false;
    for (vtkIdType begin = 0; begin < n && !aborted; begin += batch)
    {
      const vtkIdType end = std::min(n, begin + batch);
      vtkSMPTools::For(begin, end, [&](vtkIdType first, vtkIdType last) {
        withField([&](auto& field) {
          hs::Tracer<std::remove_reference_t<decltype(field)>> tracer(field, options);
          for (vtkIdType i = first; i < last; ++i)
          {
            double x[3];
            seeds->GetPoint(i, x);
            field.Reset();
            lines[i] = tracer.Trace(Vector3(x[0], x[1], x[2]));
            outside[i] = lines[i].SeedValid ? 0 : (lines[i].ForwardReason == hs::OutOfDomain ? 1 : 2);
          }
        });
      });
      this->UpdateProgress(0.05 + 0.9 * double(end) / double(n));
      aborted = this->CheckAbort();
    }
    if (aborted)
    {
      return 1;
    }
    vtkIdType outsideCount = 0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      rejected += outside[i] != 0;
      outsideCount += outside[i] == 1;
    }
    if (!reportSeeds(n, outsideCount))
    {
      return 0;
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      OutputLine l;
      l.Points = &lines[i].Points;
      l.Seed = i;
      l.BackwardReason = lines[i].BackwardReason;
      l.ForwardReason = lines[i].ForwardReason;
      l.Length = lines[i].Length();
      outputLines.push_back(l);
    }
  }
  else if (hasData)
  {
    // Evenly spaced: sequential, each piece on its own (a distributed piece
    // places lines in the cells it owns; they stop at its ghost cells).
    hs::SeedingOptions seeding;
    seeding.Separation = separation;
    seeding.TestRatio = this->TestDistanceRatio;
    std::copy(bounds, bounds + 6, seeding.Bounds);
    std::vector<Vector3> initial;
    if (seeds)
    {
      for (vtkIdType i = 0; i < seeds->GetNumberOfPoints(); ++i)
      {
        double x[3];
        seeds->GetPoint(i, x);
        initial.emplace_back(x[0], x[1], x[2]);
      }
    }
    int counter = 0;
    auto abort = [&]() {
      if (++counter % 64 == 0)
      {
        this->UpdateProgress(0.5);
        return this->CheckAbort();
      }
      return false;
    };
    withField([&](auto& field) {
      hs::Tracer<std::remove_reference_t<decltype(field)>> tracer(field, options);
      if (distributed && ghosts)
      {
        tracer.SetLeaveTest([&field](const Vector3& p) { return !field.Owned(p); });
      }
      lines = hs::EvenlySpacedLines(tracer, seeding, initial, this->EigenvectorField, abort);
      if (this->DetectClosedOrbits)
      {
        orbitTolerance = tracer.GetClosedOrbitTolerance(); // capped by the test distance
      }
    });
    if (this->GetAbortExecute())
    {
      return 1;
    }
    for (const hs::Line& line : lines)
    {
      OutputLine l;
      l.Points = &line.Points;
      l.BackwardReason = line.BackwardReason;
      l.ForwardReason = line.ForwardReason;
      l.Length = line.Length();
      outputLines.push_back(l);
    }
  }

  BuildOutput(outputLines, this->EigenvectorField, output);
  auto addValue = [&](const char* n, double value) { tensorscope::SetFieldValue(output, n, value); };
  vtkNew<vtkIntArray> fieldValue;
  fieldValue->SetName("EigenvectorField");
  fieldValue->InsertNextValue(this->EigenvectorField);
  output->GetFieldData()->AddArray(fieldValue);
  addValue("CellSize", cellSize);
  addValue("SeparationDistance", this->SeedingMode == EVENLY_SPACED ? separation : 0.0);
  addValue("ClosedOrbitTolerance", orbitTolerance);
  addValue("RejectedSeeds", double(rejected));
  addValue(tensorscope::NoiseFloorArrayName, noiseFloor);
  addValue("NoiseFloorSource", double(noiseSource));
  this->UpdateProgress(1.0);
  return 1;
}
