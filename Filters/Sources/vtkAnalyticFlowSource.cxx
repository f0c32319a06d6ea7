#include "vtkAnalyticFlowSource.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <vector>

//------------------------------------------------------------------------------
vtkAnalyticFlowSource::vtkAnalyticFlowSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
void vtkAnalyticFlowSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  os << indent << "Bounds:";
  for (double b : this->Bounds)
  {
    os << " " << b;
  }
  os << "\n";
  os << indent << "VelocityArrayName: " << this->VelocityArrayName << "\n";
  os << indent << "OutputPrecision: " << this->OutputPrecision << "\n";
}

//------------------------------------------------------------------------------
bool vtkAnalyticFlowSource::EvaluateVelocityAt(const double x[3], double v[3])
{
  const std::string problem = this->PrepareEvaluation();
  if (!problem.empty())
  {
    vtkErrorMacro(<< this->GetClassName() << ": " << problem << ".");
    v[0] = v[1] = v[2] = 0.0;
    return false;
  }
  this->EvaluateVelocity(x, v);
  return true;
}

namespace
{
void Geometry(const int dims[3], const double bounds[6], double origin[3], double spacing[3])
{
  for (int a = 0; a < 3; ++a)
  {
    origin[a] = bounds[2 * a];
    spacing[a] = dims[a] > 1 ? (bounds[2 * a + 1] - bounds[2 * a]) / (dims[a] - 1) : 1.0;
  }
}
}

//------------------------------------------------------------------------------
int vtkAnalyticFlowSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  for (int a = 0; a < 3; ++a)
  {
    if (this->Dimensions[a] < 1)
    {
      vtkErrorMacro("Dimensions must be at least 1 along each axis; got "
        << this->Dimensions[0] << " x " << this->Dimensions[1] << " x " << this->Dimensions[2]
        << ".");
      return 0;
    }
    if (!(this->Bounds[2 * a + 1] > this->Bounds[2 * a]) && this->Dimensions[a] > 1)
    {
      vtkErrorMacro("Bounds must satisfy min < max on every axis with more than one point; axis "
        << a << " has [" << this->Bounds[2 * a] << ", " << this->Bounds[2 * a + 1] << "].");
      return 0;
    }
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  double origin[3], spacing[3];
  Geometry(this->Dimensions, this->Bounds, origin, spacing);
  int extent[6] = { 0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0,
    this->Dimensions[2] - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo,
    this->OutputPrecision == DOUBLE_PRECISION ? VTK_DOUBLE : VTK_FLOAT, 3);
  return 1;
}

//------------------------------------------------------------------------------
int vtkAnalyticFlowSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  const std::string problem = this->PrepareEvaluation();
  if (!problem.empty())
  {
    vtkErrorMacro(<< this->GetClassName() << ": " << problem << ".");
    return 0;
  }

  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  double origin[3], spacing[3];
  Geometry(this->Dimensions, this->Bounds, origin, spacing);
  output->SetExtent(extent);
  output->SetOrigin(origin);
  output->SetSpacing(spacing);

  const vtkIdType nx = extent[1] - extent[0] + 1, ny = extent[3] - extent[2] + 1,
                  nz = extent[5] - extent[4] + 1;
  const vtkIdType n = nx * ny * nz;
  auto newArray = [&](const char* name, int components) {
    vtkSmartPointer<vtkDataArray> a;
    if (this->OutputPrecision == DOUBLE_PRECISION)
    {
      a = vtkSmartPointer<vtkDoubleArray>::New();
    }
    else
    {
      a = vtkSmartPointer<vtkFloatArray>::New();
    }
    a->SetName(name);
    a->SetNumberOfComponents(components);
    a->SetNumberOfTuples(n);
    return a;
  };
  vtkSmartPointer<vtkDataArray> velocity = newArray(this->VelocityArrayName.c_str(), 3);
  std::vector<vtkSmartPointer<vtkDataArray>> scalars;
  for (int f = 0; f < this->GetNumberOfScalarFields(); ++f)
  {
    scalars.push_back(newArray(this->GetScalarFieldName(f), 1));
  }

  // Sample slab by slab (z), in parallel within a slab group, so that progress
  // and abort are handled between groups.
  const vtkIdType slabsPerStep = std::max<vtkIdType>(1, nz / 20);
  for (vtkIdType k0 = 0; k0 < nz; k0 += slabsPerStep)
  {
    const vtkIdType k1 = std::min(nz, k0 + slabsPerStep);
    vtkSMPTools::For(k0 * nx * ny, k1 * nx * ny, [&](vtkIdType begin, vtkIdType end) {
      double p[3], v[3];
      for (vtkIdType id = begin; id < end; ++id)
      {
        const vtkIdType i = id % nx, j = (id / nx) % ny, k = id / (nx * ny);
        p[0] = origin[0] + spacing[0] * (extent[0] + i);
        p[1] = origin[1] + spacing[1] * (extent[2] + j);
        p[2] = origin[2] + spacing[2] * (extent[4] + k);
        this->EvaluateVelocity(p, v);
        velocity->SetTuple(id, v);
        for (std::size_t f = 0; f < scalars.size(); ++f)
        {
          scalars[f]->SetComponent(id, 0, this->EvaluateScalarField(static_cast<int>(f), p));
        }
      }
    });
    this->UpdateProgress(static_cast<double>(k1) / nz);
    if (this->CheckAbort())
    {
      output->Initialize();
      return 1;
    }
  }
  output->GetPointData()->SetVectors(velocity);
  for (auto& s : scalars)
  {
    output->GetPointData()->AddArray(s);
  }
  return 1;
}
