#include "vtkNRoSyHatching.h"

#include "tsNRoSyDesignOutput.h"
#include "tsNRoSyInput.h"
#include "tsNRoSyStrokes.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkNRoSyHatching);

//------------------------------------------------------------------------------
vtkNRoSyHatching::vtkNRoSyHatching()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

//------------------------------------------------------------------------------
void vtkNRoSyHatching::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Order: " << this->Order << "\n";
  os << indent << "LightDirection: " << this->LightDirection[0] << " " << this->LightDirection[1] << " "
     << this->LightDirection[2] << "\n";
  os << indent << "Ambient: " << this->Ambient << "\n";
  os << indent << "MinimumSeparation: " << this->MinimumSeparation << "\n";
  os << indent << "MaximumSeparation: " << this->MaximumSeparation << "\n";
  os << indent << "WhiteThreshold: " << this->WhiteThreshold << "\n";
  os << indent << "CrossThreshold: " << this->CrossThreshold << "\n";
  os << indent << "CrossHatching: " << this->CrossHatching << "\n";
  os << indent << "TestDistanceRatio: " << this->TestDistanceRatio << "\n";
  os << indent << "StepLength: " << this->StepLength << "\n";
  os << indent << "MaximumLength: " << this->MaximumLength << "\n";
  os << indent << "MaximumNumberOfSteps: " << this->MaximumNumberOfSteps << "\n";
}

//------------------------------------------------------------------------------
int vtkNRoSyHatching::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkNRoSyHatching::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector, association);
  tensorscope::NRoSyInput in;
  std::string problem = tensorscope::PrepareNRoSyInput(this, selected, association, input, this->Order, in);
  if (problem.empty() && this->MinimumSeparation > this->MaximumSeparation)
  {
    problem = "MinimumSeparation (" + std::to_string(this->MinimumSeparation) + ") exceeds MaximumSeparation (" +
      std::to_string(this->MaximumSeparation) + ")";
  }
  if (!problem.empty())
  {
    vtkErrorMacro("N-RoSy hatching: " << problem << ".");
    return 0;
  }
  const double diagonal = input->GetLength();
  tensorscope::RoSyHatchingOptions o;
  o.LightDirection = Eigen::Vector3d(this->LightDirection);
  o.Ambient = this->Ambient;
  o.MinimumSeparation = this->MinimumSeparation * diagonal;
  o.MaximumSeparation = this->MaximumSeparation * diagonal;
  o.WhiteThreshold = this->WhiteThreshold;
  o.CrossThreshold = this->CrossThreshold;
  o.CrossHatching = this->CrossHatching;
  o.Placement.TestRatio = this->TestDistanceRatio;
  o.Placement.Line.StepLength = this->StepLength * in.Mesh.MeanEdgeLength();
  o.Placement.Line.MaximumLength = this->MaximumLength * diagonal;
  o.Placement.Line.MaximumSteps = this->MaximumNumberOfSteps;
  auto progress = [this](double f) {
    this->UpdateProgress(0.5 * f);
    return this->CheckAbort();
  };
  const tensorscope::RoSyHatchingResult res = tensorscope::HatchStrokes(in.Mesh, in.Frames, in.Field, o, progress);
  if (!res.Error.empty())
  {
    vtkErrorMacro("N-RoSy hatching: " << res.Error << ".");
    return 0;
  }
  vtkNew<vtkDoubleArray> tone;
  tone->SetName("Tone");
  vtkNew<vtkDoubleArray> meanTone;
  meanTone->SetName("MeanTone");
  tensorscope::StrokesToPolyData(in.Mesh, res.Strokes, output);
  for (const auto& s : res.Strokes)
  {
    double sum = 0.0;
    for (size_t i = 0; i < s.Points.size(); ++i)
    {
      const int t = s.Triangles[i];
      const double v = tensorscope::ToneAt(in.Mesh, res.Tone, t, tensorscope::Barycentric(in.Mesh, t, s.Points[i]));
      tone->InsertNextValue(v);
      sum += v;
    }
    meanTone->InsertNextValue(sum / static_cast<double>(s.Points.size()));
  }
  output->GetPointData()->AddArray(tone);
  output->GetPointData()->SetActiveScalars("Tone");
  output->GetCellData()->AddArray(meanTone);
  // Hatches have no separatrix or end arrays: drop them.
  for (const char* name : { "IsSeparatrix", "SingularityId", "StartEnd", "EndEnd" })
    output->GetCellData()->RemoveArray(name);
  tensorscope::SetRoSyOrder(output, in.Field.N);
  return 1;
}
