#include "vtkRateOfStrainTensor.h"

#include "tsFilterSupport.h"
#include "tsSymmetricTensor.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkGradientFilter.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

vtkStandardNewMacro(vtkRateOfStrainTensor);

namespace
{
constexpr const char* GradientName = "vtkRateOfStrainTensor_Gradient";
}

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
}

//------------------------------------------------------------------------------
int vtkRateOfStrainTensor::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Gradients at a piece boundary need the neighbouring layer of cells.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int ghosts =
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), ghosts + 1);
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

  // ---- validate
  const int allowed[] = { 3, 9, 6, 0 };
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  std::string name;
  vtkDataArray* array = tensorscope::ResolveInputArray(this, 0,
    this->GetInputArrayToProcess(0, inputVector, association), input, allowed, association, name);
  std::string problem = tensorscope::CheckNotEmpty(input);
  if (problem.empty())
  {
    problem = tensorscope::CheckArray(
      array, name, tensorscope::AssociationName(association), allowed);
  }
  const bool isVelocity = array && array->GetNumberOfComponents() == 3;
  if (problem.empty() && isVelocity)
  {
    problem = tensorscope::CheckVolumetric(input);
  }
  if (problem.empty())
  {
    problem = tensorscope::CheckFinite(array, name);
  }
  if (!problem.empty())
  {
    vtkErrorMacro("Rate of strain: " << problem << ".");
    return 0;
  }

  // ---- velocity gradient (vtkGradientFilter), or the given tensor
  vtkSmartPointer<vtkDataArray> gradient = array;
  if (isVelocity)
  {
    vtkSmartPointer<vtkDataSet> copy = vtk::TakeSmartPointer(input->NewInstance());
    copy->ShallowCopy(input);
    // A private, named handle on the velocity (the input's array is not renamed).
    vtkSmartPointer<vtkDataArray> velocity = vtk::TakeSmartPointer(array->NewInstance());
    velocity->ShallowCopy(array);
    velocity->SetName(GradientName);
    vtkDataSetAttributes* attributes = association == vtkDataObject::FIELD_ASSOCIATION_CELLS
      ? static_cast<vtkDataSetAttributes*>(copy->GetCellData())
      : static_cast<vtkDataSetAttributes*>(copy->GetPointData());
    attributes->AddArray(velocity);

    vtkNew<vtkGradientFilter> gradients;
    gradients->SetInputData(copy);
    gradients->SetInputArrayToProcess(0, 0, 0, association, GradientName);
    gradients->SetResultArrayName(GradientName);
    vtkNew<vtkCallbackCommand> progress;
    progress->SetClientData(this);
    progress->SetCallback([](vtkObject* caller, unsigned long, void* self, void*) {
      auto* filter = static_cast<vtkRateOfStrainTensor*>(self);
      filter->UpdateProgress(0.8 * static_cast<vtkAlgorithm*>(caller)->GetProgress());
    });
    gradients->AddObserver(vtkCommand::ProgressEvent, progress);
    gradients->Update();
    vtkDataSet* result = gradients->GetOutput();
    vtkDataSetAttributes* resultAttributes = association == vtkDataObject::FIELD_ASSOCIATION_CELLS
      ? static_cast<vtkDataSetAttributes*>(result->GetCellData())
      : static_cast<vtkDataSetAttributes*>(result->GetPointData());
    gradient = resultAttributes->GetArray(GradientName);
    if (!gradient || gradient->GetNumberOfComponents() != 9)
    {
      vtkErrorMacro("Rate of strain: vtkGradientFilter did not produce a velocity gradient.");
      return 0;
    }
  }
  if (this->CheckAbort())
  {
    return 1;
  }

  // ---- S = (G + G^T)/2, its deviator, vorticity and divergence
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
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    double c[9];
    for (vtkIdType i = begin; i < end; ++i)
    {
      gradient->GetTuple(i, c);
      const tensorscope::Matrix3 g = tensorscope::TensorFromComponents(c, nc);
      const tensorscope::Matrix3 s = tensorscope::SymmetricPart(g);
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

  // ---- output: the input plus the new arrays
  output->ShallowCopy(input);
  vtkDataSetAttributes* out = association == vtkDataObject::FIELD_ASSOCIATION_CELLS
    ? static_cast<vtkDataSetAttributes*>(output->GetCellData())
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
