#include "vtkNRoSyLIC2D.h"

#include "tsFilterSupport.h"
#include "tsNRoSyLIC.h"

#include "vtkCellArray.h"
#include "vtkCharArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkNRoSyLIC2D);

//------------------------------------------------------------------------------
vtkNRoSyLIC2D::vtkNRoSyLIC2D()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

//------------------------------------------------------------------------------
void vtkNRoSyLIC2D::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Order: " << this->Order << "\n";
  os << indent << "KernelLength: " << this->KernelLength << "\n";
  os << indent << "StepSize: " << this->StepSize << "\n";
  os << indent << "NoiseResolution: " << this->NoiseResolution << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "ContrastCorrection: " << this->ContrastCorrection << "\n";
  os << indent << "ContrastEnhancement: " << this->ContrastEnhancement << "\n";
  os << indent << "OutputIntermediates: " << this->OutputIntermediates << "\n";
  os << indent << "Naive: " << this->Naive << "\n";
  os << indent << "FastLIC: " << this->FastLIC << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
}

//------------------------------------------------------------------------------
int vtkNRoSyLIC2D::FillInputPortInformation(int, vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkNRoSyLIC2D::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    int extent[6];
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  }
  else
  {
    const int extent[6] = { 0, this->Resolution - 1, 0, this->Resolution - 1, 0, 0 };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  }
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkNRoSyLIC2D::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The convolution needs the whole field.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

namespace
{
/// Row runner for the core: vtkSMPTools over row chunks, with progress and
/// abort between chunks (after an abort no further rows are computed).
struct SMPRows
{
  std::function<bool(double)> Progress; // returns false to abort
  int Passes = 1;
  mutable int Pass = 0;
  mutable bool Aborted = false;

  template <class F>
  void operator()(int height, F&& f) const
  {
    const int chunks = 8;
    for (int c = 0; c < chunks && !this->Aborted; ++c)
    {
      const int y0 = height * c / chunks, y1 = height * (c + 1) / chunks;
      vtkSMPTools::For(y0, y1, [&](vtkIdType a, vtkIdType b) { f(static_cast<int>(a), static_cast<int>(b)); });
      if (!this->Progress((this->Pass + (c + 1.0) / chunks) / this->Passes))
      {
        this->Aborted = true;
      }
    }
    ++this->Pass;
  }
};

vtkSmartPointer<vtkFloatArray> FloatArray(const char* name, const std::vector<float>& values)
{
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), a->GetPointer(0));
  return a;
}

/// Representation vectors of a planar mesh rasterized onto the image
/// (linear interpolation over each triangle, eq. 3.1); mask 1 inside.
std::string RasterizeMesh(vtkPolyData* mesh, vtkDataArray* vectors, int n, int res, tensorscope::RoSyImage& field,
  std::vector<char>& mask, double origin[3], double& spacing)
{
  if (!mesh->GetPolys() || mesh->GetPolys()->GetNumberOfCells() == 0)
  {
    return "the mesh has no triangles (polygons)";
  }
  double b[6];
  mesh->GetBounds(b);
  const double dx = b[1] - b[0], dy = b[3] - b[2], dz = b[5] - b[4];
  const double diag = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (dz > 1e-6 * diag)
  {
    return "the mesh is not planar in a plane of constant z (z spans " + std::to_string(dz) + " of a diagonal " +
      std::to_string(diag) + ")";
  }
  if (!(std::max(dx, dy) > 0.0))
  {
    return "the mesh has no area (its x and y bounds are degenerate)";
  }
  spacing = std::max(dx, dy) / (res - 1);
  origin[0] = 0.5 * (b[0] + b[1]) - 0.5 * spacing * (res - 1);
  origin[1] = 0.5 * (b[2] + b[3]) - 0.5 * spacing * (res - 1);
  origin[2] = b[4];
  field.Width = field.Height = res;
  field.N = n;
  field.W.assign(static_cast<size_t>(res) * res, std::complex<float>(0.0f, 0.0f));
  mask.assign(field.W.size(), 0);

  const vtkIdType np = mesh->GetNumberOfPoints();
  std::vector<std::complex<double>> w(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    w[i] = tensorscope::RepresentationOf(Eigen::Vector2d(vectors->GetComponent(i, 0), vectors->GetComponent(i, 1)), n);
  }
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    for (vtkIdType k = 1; k + 1 < npts; ++k) // fan triangulation
    {
      const vtkIdType c[3] = { ids[0], ids[k], ids[k + 1] };
      Eigen::Vector2d p[3];
      for (int j = 0; j < 3; ++j)
      {
        double x[3];
        mesh->GetPoint(c[j], x);
        p[j] = Eigen::Vector2d((x[0] - origin[0]) / spacing, (x[1] - origin[1]) / spacing);
      }
      const double det = (p[1] - p[0]).x() * (p[2] - p[0]).y() - (p[1] - p[0]).y() * (p[2] - p[0]).x();
      if (det == 0.0)
      {
        continue;
      }
      const int x0 = std::max(0, static_cast<int>(std::floor(std::min({ p[0].x(), p[1].x(), p[2].x() }))));
      const int x1 = std::min(res - 1, static_cast<int>(std::ceil(std::max({ p[0].x(), p[1].x(), p[2].x() }))));
      const int y0 = std::max(0, static_cast<int>(std::floor(std::min({ p[0].y(), p[1].y(), p[2].y() }))));
      const int y1 = std::min(res - 1, static_cast<int>(std::ceil(std::max({ p[0].y(), p[1].y(), p[2].y() }))));
      for (int y = y0; y <= y1; ++y)
      {
        for (int x = x0; x <= x1; ++x)
        {
          const Eigen::Vector2d q(x, y);
          const Eigen::Vector2d d = q - p[0], e1 = p[1] - p[0], e2 = p[2] - p[0];
          const double l1 = (d.x() * e2.y() - d.y() * e2.x()) / det;
          const double l2 = (e1.x() * d.y() - e1.y() * d.x()) / det;
          const double l0 = 1.0 - l1 - l2;
          const double eps = -1e-9;
          if (l0 < eps || l1 < eps || l2 < eps)
          {
            continue;
          }
          const std::complex<double> v = l0 * w[c[0]] + l1 * w[c[1]] + l2 * w[c[2]];
          const size_t i = static_cast<size_t>(y) * res + x;
          field.W[i] = std::complex<float>(static_cast<float>(v.real()), static_cast<float>(v.imag()));
          mask[i] = 1;
        }
      }
    }
  }
  return {};
}
} // namespace

//------------------------------------------------------------------------------
int vtkNRoSyLIC2D::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("N-RoSy LIC: the input must be image data or a planar triangle mesh (vtkPolyData).");
    return 0;
  }
  output->Initialize();

  const int allowed[] = { 3, 2, 0 };
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  std::string name;
  vtkDataArray* vectors = tensorscope::ResolveInputArray(this, 0,
    this->GetInputArrayToProcess(0, inputVector, association), input, allowed, association, name);
  std::string problem = tensorscope::CheckNotEmpty(input);
  if (problem.empty())
  {
    problem = tensorscope::CheckArray(vectors, name, tensorscope::AssociationName(association), allowed);
  }
  if (problem.empty() && association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    problem = "the field " + name + " must be point data (one member vector per point), not cell data";
  }
  if (problem.empty())
  {
    problem = tensorscope::CheckFinite(vectors, name);
  }
  int n = this->Order;
  if (problem.empty() && n == 0)
  {
    vtkDataArray* order = input->GetFieldData() ? input->GetFieldData()->GetArray("RoSyOrder") : nullptr;
    if (!order || order->GetNumberOfTuples() < 1)
    {
      problem = "the order N is not set (Order is 0 and the input has no field data array RoSyOrder)";
    }
    else
    {
      n = static_cast<int>(order->GetComponent(0, 0));
    }
  }
  if (problem.empty() && n <= 0)
  {
    problem = "the order N must be positive (got " + std::to_string(n) + ")";
  }

  tensorscope::RoSyImage field;
  std::vector<char> mask;
  double origin[3] = { 0, 0, 0 }, spacing[3] = { 1, 1, 1 };
  int dims[3] = { 0, 0, 1 };
  vtkImageData* image = vtkImageData::SafeDownCast(input);
  if (problem.empty() && image)
  {
    image->GetDimensions(dims);
    image->GetOrigin(origin);
    image->GetSpacing(spacing);
    if (dims[2] != 1 || dims[0] < 2 || dims[1] < 2)
    {
      problem = "the image must be one slice in the XY plane of at least 2 x 2 points (dimensions " +
        std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + ")";
    }
    else
    {
      // Member vectors in pixel units (eq. 3.1 on the pixel grid).
      std::vector<Eigen::Vector2d> members(static_cast<size_t>(dims[0]) * dims[1]);
      for (vtkIdType i = 0; i < static_cast<vtkIdType>(members.size()); ++i)
      {
        members[i] =
          Eigen::Vector2d(vectors->GetComponent(i, 0) / spacing[0], vectors->GetComponent(i, 1) / spacing[1]);
      }
      field.FromMembers(dims[0], dims[1], n, members);
    }
  }
  else if (problem.empty())
  {
    vtkPolyData* mesh = vtkPolyData::SafeDownCast(input);
    double s = 1.0;
    problem = mesh ? RasterizeMesh(mesh, vectors, n, this->Resolution, field, mask, origin, s)
                   : "the input must be image data or a planar triangle mesh (vtkPolyData)";
    spacing[0] = spacing[1] = s;
    dims[0] = dims[1] = this->Resolution;
  }
  if (problem.empty())
  {
    problem = tensorscope::CheckRoSyImage(field);
  }
  if (!problem.empty())
  {
    vtkErrorMacro("N-RoSy LIC: " << problem << ".");
    return 0;
  }

  tensorscope::RoSyLICParameters prm;
  prm.KernelLength = this->KernelLength;
  prm.StepSize = this->StepSize;
  prm.NoiseResolution = this->NoiseResolution;
  prm.Seed = static_cast<unsigned>(this->Seed);
  prm.ContrastCorrection = this->ContrastCorrection;
  prm.ContrastEnhancement = this->ContrastEnhancement;
  prm.Intermediates = this->OutputIntermediates && !this->Naive;
  prm.FastLIC = this->FastLIC;
  const int m = tensorscope::MemberFieldCount(n);
  SMPRows rows;
  rows.Passes = this->Naive ? 1 : 2 * m;
  rows.Progress = [this](double f) {
    this->UpdateProgress(f);
    return !this->CheckAbort();
  };
  tensorscope::RoSyLICResult result;
  if (this->Naive)
  {
    result.Final = tensorscope::NaiveNRoSyLIC(field, prm, rows);
  }
  else
  {
    result = tensorscope::NRoSyLIC(field, prm, rows);
  }
  if (rows.Aborted)
  {
    return 1; // aborted: leave the output empty
  }

  output->SetOrigin(origin);
  output->SetSpacing(spacing);
  output->SetDimensions(dims[0], dims[1], 1);
  if (!mask.empty())
  {
    for (size_t i = 0; i < mask.size(); ++i)
    {
      if (!mask[i])
      {
        result.Final[i] = 0.0f;
      }
    }
    vtkNew<vtkCharArray> valid;
    valid->SetName("vtkValidPointMask");
    valid->SetNumberOfTuples(static_cast<vtkIdType>(mask.size()));
    std::copy(mask.begin(), mask.end(), valid->GetPointer(0));
    output->GetPointData()->AddArray(valid);
  }
  output->GetPointData()->SetScalars(FloatArray("LIC", result.Final));
  if (prm.Intermediates)
  {
    for (int k = 0; k < m; ++k)
    {
      output->GetPointData()->AddArray(FloatArray(("I" + std::to_string(k)).c_str(), result.Members[k]));
      output->GetPointData()->AddArray(FloatArray(("IPrime" + std::to_string(k)).c_str(), result.ShiftedMembers[k]));
    }
    output->GetPointData()->AddArray(FloatArray("I", result.I));
    output->GetPointData()->AddArray(FloatArray("IPrime", result.IShifted));
    output->GetPointData()->AddArray(FloatArray("WeightI", result.WeightI));
  }
  vtkNew<vtkIntArray> order;
  order->SetName("RoSyOrder");
  order->InsertNextValue(n);
  output->GetFieldData()->AddArray(order);
  return 1;
}
