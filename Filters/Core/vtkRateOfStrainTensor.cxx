#include "vtkRateOfStrainTensor.h"

#include "tsFilterSupport.h"
#include "tsLocalPolynomialFit.h"
#include "tsNoiseEstimate.h"
#include "tsNoiseFloor.h"
#include "tsSymmetricTensor.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkGradientFilter.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkRateOfStrainTensor);

namespace
{
using tensorscope::Matrix3;
using tensorscope::Vector3;

constexpr const char* GradientName = "vtkRateOfStrainTensor_Gradient";
/// The fit's kernel reaches this many standard deviations.
constexpr double FitCutoff = 3.0;

/// The values of a 3-component array as doubles (n x 3).
std::vector<double> AsDoubles(vtkDataArray* a)
{
  const vtkIdType n = a->GetNumberOfTuples();
  std::vector<double> v(static_cast<std::size_t>(3 * n));
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      a->GetTuple(i, &v[3 * i]);
    }
  });
  return v;
}

/// The gradient (9 components, G(i, j) = du_i / dx_j) of the 3-component
/// @p field by vtkGradientFilter (point or cell data, @p association).
vtkSmartPointer<vtkDataArray> FilterGradient(
  vtkAlgorithm* self, vtkDataSet* input, vtkDataArray* field, int association)
{
  vtkSmartPointer<vtkDataSet> copy = vtk::TakeSmartPointer(input->NewInstance());
  copy->ShallowCopy(input);
  // A private, named handle on the field (the input's array is not renamed).
  vtkSmartPointer<vtkDataArray> named = vtk::TakeSmartPointer(field->NewInstance());
  named->ShallowCopy(field);
  named->SetName(GradientName);
  vtkDataSetAttributes* attributes = association == vtkDataObject::FIELD_ASSOCIATION_CELLS
    ? static_cast<vtkDataSetAttributes*>(copy->GetCellData())
    : static_cast<vtkDataSetAttributes*>(copy->GetPointData());
  attributes->AddArray(named);
  vtkNew<vtkGradientFilter> gradients;
  gradients->SetInputData(copy);
  gradients->SetInputArrayToProcess(0, 0, 0, association, GradientName);
  gradients->SetResultArrayName(GradientName);
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(self);
  progress->SetCallback([](vtkObject* caller, unsigned long, void* filter, void*) {
    static_cast<vtkAlgorithm*>(filter)->UpdateProgress(
      0.6 * static_cast<vtkAlgorithm*>(caller)->GetProgress());
  });
  gradients->AddObserver(vtkCommand::ProgressEvent, progress);
  gradients->Update();
  vtkDataSet* result = gradients->GetOutput();
  vtkDataSetAttributes* resultAttributes = association == vtkDataObject::FIELD_ASSOCIATION_CELLS
    ? static_cast<vtkDataSetAttributes*>(result->GetCellData())
    : static_cast<vtkDataSetAttributes*>(result->GetPointData());
  return resultAttributes->GetArray(GradientName);
}

/**
 * The gradient at scale of the 3-component point array @p field (the
 * Gaussian-weighted quadratic fit, tsLocalPolynomialFit.h): on grids of standard
 * deviation @p width cells in index space, with the Jacobian of the points
 * from the same fit (image data: its axes); else of @p width times
 * @p edgeLength in space, over the points within the cutoff. NaN where the
 * valid neighbours do not determine it.
 */
vtkSmartPointer<vtkDoubleArray> FitGradient(
  vtkDataSet* input, vtkDataArray* field, double width, double edgeLength)
{
  const vtkIdType n = input->GetNumberOfPoints();
  auto out = vtkSmartPointer<vtkDoubleArray>::New();
  out->SetNumberOfComponents(9);
  out->SetNumberOfTuples(n);
  double* g = out->GetPointer(0);
  const std::vector<double> values = AsDoubles(field);
  int extent[6];
  if (tensorscope::GridExtent(input, extent))
  {
    const std::array<std::int64_t, 3> dims = { extent[1] - extent[0] + 1, extent[3] - extent[2] + 1,
      extent[5] - extent[4] + 1 };
    std::vector<double> index(static_cast<std::size_t>(9 * n)); // (component, d/d index)
    tensorscope::fit::FitGrid(dims, 3, values.data(), nullptr, width, FitCutoff, index.data(),
      nullptr, tensorscope::SMPRange());
    std::vector<double> jacobian; // d x_a / d index_k per point (curvilinear grids)
    Matrix3 inverseAxes = Matrix3::Identity();
    if (auto* image = vtkImageData::SafeDownCast(input))
    {
      const Eigen::Map<const Vector3> spacing(image->GetSpacing());
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> direction(
        image->GetDirectionMatrix()->GetData());
      inverseAxes = (direction * spacing.asDiagonal()).inverse();
    }
    else
    {
      std::vector<double> xyz(static_cast<std::size_t>(3 * n));
      for (vtkIdType i = 0; i < n; ++i)
      {
        input->GetPoint(i, &xyz[3 * i]);
      }
      jacobian.resize(static_cast<std::size_t>(9 * n));
      tensorscope::fit::FitGrid(dims, 3, xyz.data(), nullptr, width, FitCutoff, jacobian.data(),
        nullptr, tensorscope::SMPRange());
    }
    vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        // Row c: d u_c / d index; chain rule with the inverse Jacobian.
        const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> du(&index[9 * i]);
        Matrix3 inverse = inverseAxes;
        if (!jacobian.empty())
        {
          const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> dx(&jacobian[9 * i]);
          inverse = Matrix3(dx).inverse();
        }
        const Matrix3 grad = Matrix3(du) * inverse;
        Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(g + 9 * i) = grad;
      }
    });
    return out;
  }
  // Other data sets: neighbourhoods in space.
  const double s = width * edgeLength;
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(input);
  locator->BuildLocator();
  std::vector<Vector3> positions(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    input->GetPoint(i, positions[i].data());
  }
  vtkSMPThreadLocalObject<vtkIdList> lists;
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    vtkIdList* ids = lists.Local();
    std::vector<Vector3> offsets;
    std::vector<double> weights, neighbourValues;
    for (vtkIdType i = begin; i < end; ++i)
    {
      locator->FindPointsWithinRadius(FitCutoff * s, positions[i].data(), ids);
      // In increasing id: the same sums whatever the locator's order.
      std::sort(ids->begin(), ids->end());
      offsets.clear();
      weights.clear();
      neighbourValues.clear();
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        const vtkIdType j = ids->GetId(k);
        const double* v = &values[3 * j];
        const bool valid = std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
        const Vector3 d = positions[j] - positions[i];
        offsets.push_back(d);
        weights.push_back(valid ? std::exp(-0.5 * d.squaredNorm() / (s * s)) : 0.0);
        for (int c = 0; c < 3; ++c)
        {
          neighbourValues.push_back(valid ? v[c] : 0.0);
        }
      }
      double row[9];
      tensorscope::fit::FitPoint(offsets, weights, neighbourValues.data(), 3, s, row);
      std::copy_n(row, 9, g + 9 * i); // (component, d/dx): G(i, j) = du_i/dx_j
    }
  });
  return out;
}

/// Point @p i's key for the synthetic noise: the same on every piece.
std::uint64_t SampleKey(vtkDataSet* input, vtkIdType i)
{
  double x[3];
  input->GetPoint(i, x);
  return tensorscope::noise::PositionKey(x);
}
} // namespace

//------------------------------------------------------------------------------
vtkRateOfStrainTensor::vtkRateOfStrainTensor()
{
  // Default input: the active point vectors.
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
    vtkDataSetAttributes::VECTORS);
}

//------------------------------------------------------------------------------
void vtkRateOfStrainTensor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ResultArrayName: " << this->ResultArrayName << "\n";
  os << indent << "ComputeDeviator: " << this->ComputeDeviator << "\n";
  os << indent << "ComputeVorticity: " << this->ComputeVorticity << "\n";
  os << indent << "ComputeDivergence: " << this->ComputeDivergence << "\n";
  os << indent << "SmoothingWidth: " << this->SmoothingWidth << "\n";
  os << indent << "EstimateNoise: " << this->EstimateNoise << "\n";
}

//------------------------------------------------------------------------------
int vtkRateOfStrainTensor::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Gradients at a piece boundary need the cells their stencil reaches: one
  // layer for vtkGradientFilter, the fit's cutoff (cell layers on grids;
  // on other meshes, where layers are not distances, twice that and one).
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int ghosts =
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
  int reach = 1;
  if (this->SmoothingWidth > 0.0)
  {
    const int layers = static_cast<int>(tensorscope::fit::KernelRadius(this->SmoothingWidth, FitCutoff));
    vtkDataObject* input = inInfo->Get(vtkDataObject::DATA_OBJECT());
    const bool grid = input &&
      (input->IsA("vtkImageData") || input->IsA("vtkRectilinearGrid") || input->IsA("vtkStructuredGrid"));
    reach = grid ? layers + 1 : 2 * layers + 1;
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), ghosts + reach);
  return 1;
}

//------------------------------------------------------------------------------
int vtkRateOfStrainTensor::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkDataSet* output = vtkDataSet::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Input and output must be vtkDataSets.");
    return 0;
  }
  const bool distributed = tensorscope::IsDistributed(outputVector);
  vtkMultiProcessController* controller =
    distributed ? vtkMultiProcessController::GetGlobalController() : nullptr;
  const bool emptyPiece = distributed && input->GetNumberOfPoints() == 0;

  // ---- validate (collectively: every piece leaves together on bad input)
  const int allowed[] = { 3, 9, 6, 0 };
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  std::string name;
  vtkDataArray* array = tensorscope::ResolveInputArray(this, 0,
    this->GetInputArrayToProcess(0, inputVector, association), input, allowed, association, name);
  std::string problem;
  if (!emptyPiece)
  {
    problem = tensorscope::CheckNotEmpty(input);
    if (problem.empty())
    {
      problem = tensorscope::CheckArray(
        array, name, tensorscope::AssociationName(association), allowed);
    }
    if (problem.empty() && array->GetNumberOfComponents() == 3)
    {
      problem = tensorscope::CheckVolumetric(input);
    }
    if (problem.empty())
    {
      problem = tensorscope::CheckNotAllMissing(array, name);
    }
    if (problem.empty() && this->SmoothingWidth > 0.0 && array->GetNumberOfComponents() == 3 &&
      association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
    {
      problem = "SmoothingWidth > 0 needs a point-data velocity, and " + name +
        " is cell data (use vtkCellDataToPointData)";
    }
  }
  if (!problem.empty())
  {
    vtkErrorMacro("Rate of strain: " << problem << ".");
  }
  if (tensorscope::AnyProcess(!problem.empty(), controller))
  {
    if (problem.empty())
    {
      vtkErrorMacro("Rate of strain: another piece of the distributed input is invalid.");
    }
    return 0;
  }
  output->ShallowCopy(input);
  const bool isVelocity = !emptyPiece && array->GetNumberOfComponents() == 3;
  const bool cells = association == vtkDataObject::FIELD_ASSOCIATION_CELLS;

  // ---- the gradient operator (vtkGradientFilter or the quadratic fit at scale)
  double edgeLength = 0.0;
  int extent[6];
  if (this->SmoothingWidth > 0.0 && !tensorscope::GridExtent(input, extent))
  {
    // (collective: the mean edge length of all pieces)
    double sum = 0.0;
    long long count = 0;
    if (!emptyPiece)
    {
      std::vector<double> xyz(static_cast<std::size_t>(3 * input->GetNumberOfPoints()));
      for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
      {
        input->GetPoint(i, &xyz[3 * i]);
      }
      tensorscope::EdgeLengths(input, xyz, sum, count);
    }
    if (controller)
    {
      double s = sum;
      long long c = count;
      controller->AllReduce(&s, &sum, 1, vtkCommunicator::SUM_OP);
      controller->AllReduce(&c, &count, 1, vtkCommunicator::SUM_OP);
    }
    edgeLength = count > 0 ? sum / double(count) : 0.0;
  }
  auto gradientOf = [&](vtkDataArray* field) -> vtkSmartPointer<vtkDataArray> {
    if (this->SmoothingWidth > 0.0)
    {
      return FitGradient(input, field, this->SmoothingWidth, edgeLength);
    }
    return FilterGradient(this, input, field, association);
  };
  vtkSmartPointer<vtkDataArray> gradient = array;
  if (isVelocity)
  {
    gradient = gradientOf(array);
    if (!gradient || gradient->GetNumberOfComponents() != 9)
    {
      vtkErrorMacro("Rate of strain: vtkGradientFilter did not produce a velocity gradient.");
      return 0;
    }
  }
  this->UpdateProgress(0.6);
  if (this->CheckAbort())
  {
    return 1;
  }

  // ---- the noise: its level in the input, its floor in the rate of strain
  // (collective; every piece takes part, an empty one with nothing)
  // The estimators need point neighbourhoods: a cell-data field's levels are
  // not estimated (no field data; the topology filters, which need point
  // tensors, estimate from those).
  if (this->EstimateNoise && !cells)
  {
    const int nc = emptyPiece ? 3 : array->GetNumberOfComponents();
    const bool velocityNoise = tensorscope::AnyProcess(isVelocity, controller);
    const std::vector<int> components =
      velocityNoise ? std::vector<int>{ 0, 1, 2 } : tensorscope::IndependentTensorComponents(nc);
    const double sigma = tensorscope::EstimateNoise(emptyPiece ? nullptr : input,
      emptyPiece ? nullptr : array, components, controller)
                           .Sigma;
    double floor = 0.0, traceFloor = 0.0;
    if (velocityNoise)
    {
      // Synthetic white noise of that level, differentiated like the velocity.
      std::vector<double> deviatorNorms, traces;
      if (isVelocity)
      {
        const vtkIdType n = array->GetNumberOfTuples();
        vtkNew<vtkDoubleArray> synthetic;
        synthetic->SetNumberOfComponents(3);
        synthetic->SetNumberOfTuples(n);
        for (vtkIdType i = 0; i < n; ++i)
        {
          double v[3];
          array->GetTuple(i, v);
          const bool valid = std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
          const std::uint64_t key = SampleKey(input, i);
          for (int c = 0; c < 3; ++c)
          {
            synthetic->SetComponent(i, c,
              valid ? sigma * tensorscope::noise::HashedNormal(key, c)
                    : std::numeric_limits<double>::quiet_NaN());
          }
        }
        vtkSmartPointer<vtkDataArray> noiseGradient = gradientOf(synthetic);
        const std::vector<char> owned = tensorscope::OwnedPoints(input);
        deviatorNorms.reserve(n);
        traces.reserve(n);
        for (vtkIdType i = 0; noiseGradient && i < n; ++i)
        {
          if (!owned[i])
          {
            continue;
          }
          double c[9];
          noiseGradient->GetTuple(i, c);
          const Matrix3 s = tensorscope::SymmetricPart(tensorscope::TensorFrom9(c));
          if (s.allFinite())
          {
            deviatorNorms.push_back(tensorscope::noise::DeviatorSpectralNorm(s));
            traces.push_back(std::abs(s.trace()));
          }
        }
      }
      floor = tensorscope::DistributedQuantile(deviatorNorms, 0.5, controller);
      traceFloor = tensorscope::DistributedQuantile(traces, 0.5, controller);
      // Never below what the rounding of the velocity gives a difference
      // quotient over a cell, which no smoothing removes from the
      // arithmetic (an exact field's topology below that is the rounding's).
      const double h = tensorscope::TypicalCellSize(emptyPiece ? nullptr : input, controller);
      const double rounding = tensorscope::RoundingLevel(emptyPiece ? nullptr : array, controller);
      if (h > 0.0 && rounding > 0.0)
      {
        const double g = rounding / (std::sqrt(2.0) * h);
        floor = std::max(floor, tensorscope::noise::MedianDeviatorNorm({ g, g, g }));
        traceFloor = std::max(traceFloor, std::sqrt(1.5) * g * tensorscope::noise::NormalMedianAbsoluteDeviation);
      }
    }
    else
    {
      // A tensor input with white noise in its independent components: the
      // trace's noise is normal with variance 3 sigma^2.
      floor = tensorscope::TensorNoiseFloor(sigma);
      traceFloor = std::sqrt(3.0) * sigma * tensorscope::noise::NormalMedianAbsoluteDeviation;
    }
    if (velocityNoise)
    {
      tensorscope::SetFieldValue(output, tensorscope::VelocityNoiseArrayName, sigma);
    }
    tensorscope::SetFieldValue(output, tensorscope::NoiseFloorArrayName, floor);
    tensorscope::SetFieldValue(output, "TraceNoiseFloor", traceFloor);
  }
  this->UpdateProgress(0.8);
  if (emptyPiece)
  {
    return 1;
  }

  // ---- S = (G + G^T)/2, its deviator, vorticity and divergence; a tuple
  // that is not finite (a missing value, or a gradient that needs one) is
  // missing: NaN in every component
  const vtkIdType n = gradient->GetNumberOfTuples();
  const int nc = gradient->GetNumberOfComponents();
  vtkNew<vtkDoubleArray> strain;
  strain->SetName(this->ResultArrayName.c_str());
  strain->SetNumberOfComponents(9);
  strain->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> deviator;
  deviator->SetName((this->ResultArrayName + "Deviator").c_str());
  deviator->SetNumberOfComponents(9);
  vtkNew<vtkDoubleArray> vorticity;
  vorticity->SetName("Vorticity");
  vorticity->SetNumberOfComponents(3);
  vtkNew<vtkDoubleArray> divergence;
  divergence->SetName("Divergence");
  if (this->ComputeDeviator)
  {
    deviator->SetNumberOfTuples(n);
  }
  if (this->ComputeVorticity)
  {
    vorticity->SetNumberOfTuples(n);
  }
  if (this->ComputeDivergence)
  {
    divergence->SetNumberOfTuples(n);
  }
  const bool doDeviator = this->ComputeDeviator;
  const bool doVorticity = this->ComputeVorticity;
  const bool doDivergence = this->ComputeDivergence;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<char> missing(static_cast<std::size_t>(n), 0);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    double c[9];
    for (vtkIdType i = begin; i < end; ++i)
    {
      gradient->GetTuple(i, c);
      Matrix3 g = tensorscope::TensorFromComponents(c, nc);
      // A missing input value is missing in the output too (at the native
      // scale its central differences would not use it).
      bool inputMissing = false;
      if (isVelocity && this->SmoothingWidth == 0.0)
      {
        double v[3];
        array->GetTuple(i, v);
        inputMissing = !(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]));
      }
      if (inputMissing || !g.allFinite())
      {
        missing[i] = 1;
        g.setConstant(nan);
      }
      const Matrix3 s = tensorscope::SymmetricPart(g);
      tensorscope::TensorTo9(s, strain->GetPointer(9 * i));
      if (doDeviator)
      {
        tensorscope::TensorTo9(tensorscope::Deviator(s), deviator->GetPointer(9 * i));
      }
      if (doVorticity)
      {
        // curl u = (dw/dy - dv/dz, du/dz - dw/dx, dv/dx - du/dy), G(i,j) = du_i/dx_j
        double* w = vorticity->GetPointer(3 * i);
        w[0] = g(2, 1) - g(1, 2);
        w[1] = g(0, 2) - g(2, 0);
        w[2] = g(1, 0) - g(0, 1);
      }
      if (doDivergence)
      {
        divergence->SetValue(i, s.trace());
      }
    }
  });
  const vtkIdType missingTensors = std::count(missing.begin(), missing.end(), char(1));
  tensorscope::SetFieldValue(output, "MissingValues", double(tensorscope::CountMissing(array)));
  tensorscope::SetFieldValue(output, "MissingTensors", double(missingTensors));
  if (this->SmoothingWidth > 0.0)
  {
    tensorscope::SetFieldValue(output, "SmoothingWidth", this->SmoothingWidth);
  }

  // ---- output: the input plus the new arrays
  vtkDataSetAttributes* out = cells ? static_cast<vtkDataSetAttributes*>(output->GetCellData())
                                    : static_cast<vtkDataSetAttributes*>(output->GetPointData());
  out->AddArray(strain);
  if (doDeviator)
  {
    out->AddArray(deviator);
  }
  if (doVorticity)
  {
    out->AddArray(vorticity);
  }
  if (doDivergence)
  {
    out->AddArray(divergence);
  }
  out->SetActiveTensors(strain->GetName());
  this->UpdateProgress(1.0);
  return 1;
}
