#include "vtkHyperstreamlines.h"

#include "tsFilterSupport.h"
#include "tsHyperstreamline.h"
#include "tsSymmetricTensor.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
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
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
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

/// Trilinear interpolation on an axis-aligned vtkImageData (thread-safe).
struct ImageField
{
  const TensorValues* Tensors = nullptr;
  double Origin[3], Spacing[3];
  int Dims[3];
  void Reset() {}
  bool operator()(const Vector3& p, Matrix3& t) const
  {
    int i0[3];
    double f[3];
    for (int a = 0; a < 3; ++a)
    {
      const double u = (p[a] - this->Origin[a]) / this->Spacing[a];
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
    return true;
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
  bool operator()(const Vector3& p, Matrix3& t)
  {
    double x[3] = { p[0], p[1], p[2] }, closest[3], pcoords[3], dist2 = 0.0;
    int subId = 0;
    bool found = false;
    if (!p.allFinite())
    {
      return false;
    }
    if (this->Last >= 0 &&
      this->Cell->EvaluatePosition(x, closest, subId, pcoords, dist2, this->Weights.data()) == 1)
    {
      found = true;
    }
    if (!found)
    {
      const vtkIdType id =
        this->Locator->FindCell(x, 0.0, this->Cell, subId, pcoords, this->Weights.data());
      if (id < 0)
      {
        this->Last = -1;
        return false;
      }
      this->Last = id;
    }
    double acc[6] = { 0, 0, 0, 0, 0, 0 };
    const int n = std::min<int>(InterpolatedPoints(this->Cell), this->Cell->GetNumberOfPoints());
    for (int i = 0; i < n; ++i)
    {
      this->Tensors->Add(this->Cell->GetPointId(i), this->Weights[i], acc);
    }
    t = TensorValues::ToMatrix(acc);
    return true;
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

/// The output of all lines, in order.
void BuildOutput(const std::vector<hs::Line>& lines, const std::vector<vtkIdType>& seedIds,
  int field, vtkPolyData* output)
{
  vtkIdType total = 0;
  vtkIdType kept = 0;
  for (const hs::Line& l : lines)
  {
    if (l.Points.size() >= 2)
    {
      total += static_cast<vtkIdType>(l.Points.size());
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
  auto length = vtkSmartPointer<vtkDoubleArray>::New();
  length->SetName("Length");
  length->SetNumberOfTuples(kept);
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(kept, total);
  const int o1 = field == hs::Major ? hs::Medium : hs::Major;
  const int o2 = field == hs::Minor ? hs::Medium : hs::Minor;
  vtkIdType next = 0, cell = 0;
  for (std::size_t li = 0; li < lines.size(); ++li)
  {
    const hs::Line& l = lines[li];
    if (l.Points.size() < 2)
    {
      continue;
    }
    cells->InsertNextCell(static_cast<vtkIdType>(l.Points.size()));
    Vector3 previous1 = Vector3::Zero();
    for (std::size_t i = 0; i < l.Points.size(); ++i, ++next)
    {
      const hs::LinePoint& q = l.Points[i];
      cells->InsertCellPoint(next);
      points->SetPoint(next, q.Position.data());
      values->SetTuple(next, q.Frame.Values.data());
      tangent->SetTuple(next, q.Tangent.data());
      // Transverse frame: signs continuous along the line, right-handed.
      Vector3 e1 = q.Frame.Vectors.col(o1);
      if (i > 0 && e1.dot(previous1) < 0.0)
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
    seedArray->SetValue(cell, seedIds[li]);
    fieldArray->SetValue(cell, field);
    backward->SetValue(cell, l.BackwardReason);
    forward->SetValue(cell, l.ForwardReason);
    length->SetValue(cell, l.Length());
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
  output->GetCellData()->AddArray(length);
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
  os << indent << "UseEigenvalueRange: " << this->UseEigenvalueRange << "\n";
  os << indent << "EigenvalueRange: " << this->EigenvalueRange[0] << " "
     << this->EigenvalueRange[1] << "\n";
  os << indent << "IntegrationDirection: " << directions[this->IntegrationDirection] << "\n";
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

  // ---- validate
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  std::string name;
  vtkDataArray* tensors = nullptr;
  // (selected first: it sets association)
  vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector, association);
  std::string problem = tensorscope::CheckTensorInput(this, selected, association, input, false,
    tensors, name, "hyperstreamlines need");
  if (problem.empty())
  {
    double largest = 0.0;
    for (int c = 0; c < tensors->GetNumberOfComponents(); ++c)
    {
      const double* r = tensors->GetRange(c);
      largest = std::max({ largest, std::abs(r[0]), std::abs(r[1]) });
    }
    if (largest == 0.0)
    {
      problem = "the tensor array " + name +
        " is zero everywhere; it has no eigenvectors to follow";
    }
  }
  if (problem.empty() && this->SeedingMode == SOURCE && !seeds)
  {
    problem = "SeedingMode is Source but no seed source is connected to input port 1 "
              "(SetSourceConnection), or choose EvenlySpaced seeding";
  }
  if (problem.empty() && this->SeedingMode == SOURCE && seeds->GetNumberOfPoints() == 0)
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
  values.Init(tensors);
  const double cellSize = CellSize(input);
  double bounds[6];
  input->GetBounds(bounds);
  const double diagonal = input->GetLength();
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
  options.UseEigenvalueRange = this->UseEigenvalueRange;
  options.EigenvalueRange[0] = this->EigenvalueRange[0];
  options.EigenvalueRange[1] = this->EigenvalueRange[1];
  options.IntegrationDirection = this->IntegrationDirection;
  if (this->SeedingMode == EVENLY_SPACED)
  {
    const double cap = 0.5 * this->TestDistanceRatio * separation;
    options.MaximumStep = std::min(options.MaximumStep, cap);
    options.MinimumStep = std::min(options.MinimumStep, options.MaximumStep);
    options.InitialStep = std::min(options.InitialStep, options.MaximumStep);
  }

  auto* image = vtkImageData::SafeDownCast(input);
  bool axisAligned = false;
  if (image)
  {
    vtkMatrix3x3* direction = image->GetDirectionMatrix();
    axisAligned = direction->IsIdentity() && image->GetSpacing()[0] > 0 &&
      image->GetSpacing()[1] > 0 && image->GetSpacing()[2] > 0;
  }
  vtkSmartPointer<vtkStaticCellLocator> locator;
  if (!axisAligned)
  {
    locator = vtkSmartPointer<vtkStaticCellLocator>::New();
    locator->SetDataSet(input);
    locator->BuildLocator();
    vtkNew<vtkGenericCell> warm;
    input->GetCell(0, warm); // builds any lazy structures before threads use them
  }
  this->UpdateProgress(0.05);

  std::vector<hs::Line> lines;
  std::vector<vtkIdType> seedIds;
  vtkIdType rejected = 0;
  // Runs @p body with a field callable (image fast path or cells).
  auto withField = [&](auto&& body) {
    if (axisAligned)
    {
      ImageField field;
      field.Tensors = &values;
      image->GetOrigin(field.Origin);
      image->GetSpacing(field.Spacing);
      image->GetDimensions(field.Dims);
      int extent[6];
      image->GetExtent(extent);
      for (int a = 0; a < 3; ++a)
      {
        field.Origin[a] += extent[2 * a] * field.Spacing[a];
      }
      body(field);
    }
    else
    {
      CellField field;
      field.Init(input, locator, &values);
      body(field);
    }
  };

  if (this->SeedingMode == SOURCE)
  {
    const vtkIdType n = seeds->GetNumberOfPoints();
    lines.resize(n);
    seedIds.resize(n);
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
            seedIds[i] = i;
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
    if (outsideCount == n)
    {
      vtkErrorMacro("Hyperstreamlines: none of the " << n
                                                     << " seeds lies inside the domain (bounds "
                                                     << bounds[0] << " " << bounds[1] << ", "
                                                     << bounds[2] << " " << bounds[3] << ", "
                                                     << bounds[4] << " " << bounds[5] << ").");
      return 0;
    }
    if (rejected > 0)
    {
      vtkWarningMacro("Hyperstreamlines: " << rejected << " of " << n
                                           << " seeds were outside the domain (" << outsideCount
                                           << ") or at degenerate points; they start no line.");
    }
  }
  else
  {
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
      lines = hs::EvenlySpacedLines(tracer, seeding, initial, this->EigenvectorField, abort);
    });
    if (this->GetAbortExecute())
    {
      return 1;
    }
    seedIds.assign(lines.size(), -1);
  }

  BuildOutput(lines, seedIds, this->EigenvectorField, output);
  auto addValue = [&](const char* n, double value) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(n);
    a->InsertNextValue(value);
    output->GetFieldData()->AddArray(a);
  };
  vtkNew<vtkIntArray> fieldValue;
  fieldValue->SetName("EigenvectorField");
  fieldValue->InsertNextValue(this->EigenvectorField);
  output->GetFieldData()->AddArray(fieldValue);
  addValue("CellSize", cellSize);
  addValue("SeparationDistance", this->SeedingMode == EVENLY_SPACED ? separation : 0.0);
  addValue("RejectedSeeds", double(rejected));
  this->UpdateProgress(1.0);
  return 1;
}
