#include "vtkNRoSyRemeshingLines.h"

#include "tsNRoSyDesignOutput.h"
#include "tsNRoSyInput.h"
#include "tsNRoSyStrokes.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkNRoSyRemeshingLines);

//------------------------------------------------------------------------------
vtkNRoSyRemeshingLines::vtkNRoSyRemeshingLines()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

//------------------------------------------------------------------------------
void vtkNRoSyRemeshingLines::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Order: " << this->Order << "\n";
  os << indent << "SeparationDistance: " << this->SeparationDistance << "\n";
  os << indent << "TestDistanceRatio: " << this->TestDistanceRatio << "\n";
  os << indent << "IncludeSeparatrices: " << this->IncludeSeparatrices << "\n";
  os << indent << "ReferenceDirection: " << this->ReferenceDirection[0] << " " << this->ReferenceDirection[1] << " "
     << this->ReferenceDirection[2] << "\n";
  os << indent << "StepLength: " << this->StepLength << "\n";
  os << indent << "MaximumNumberOfSteps: " << this->MaximumNumberOfSteps << "\n";
}

//------------------------------------------------------------------------------
int vtkNRoSyRemeshingLines::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkNRoSyRemeshingLines::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector, association);
  tensorscope::NRoSyInput in;
  const std::string problem = tensorscope::PrepareNRoSyInput(this, selected, association, input, this->Order, in);
  if (!problem.empty())
  {
    vtkErrorMacro("N-RoSy remeshing lines: " << problem << ".");
    return 0;
  }
  const double diagonal = input->GetLength();
  tensorscope::RoSyRemeshingOptions o;
  o.Separation = this->SeparationDistance * diagonal;
  o.ReferenceDirection = Eigen::Vector3d(this->ReferenceDirection);
  o.Separatrices = this->IncludeSeparatrices;
  o.Placement.TestRatio = this->TestDistanceRatio;
  o.Placement.Line.StepLength = this->StepLength * in.Mesh.MeanEdgeLength();
  o.Placement.Line.MaximumSteps = this->MaximumNumberOfSteps;
  auto progress = [this](double f) {
    this->UpdateProgress(f);
    return this->CheckAbort();
  };
  const tensorscope::RoSyRemeshingResult res = tensorscope::RemeshingLines(in.Mesh, in.Frames, in.Field, o, progress);
  if (!res.Error.empty())
  {
    vtkErrorMacro("N-RoSy remeshing lines: " << res.Error << ".");
    return 0;
  }
  tensorscope::StrokesToPolyData(in.Mesh, res.Lines, output);
  int separatrices = 0;
  for (const auto& l : res.Lines)
    separatrices += l.Separatrix ? 1 : 0;
  tensorscope::SetRoSyOrder(output, in.Field.N);
  tensorscope::AddFieldInt(output, "NumberOfSingularities", static_cast<int>(res.Singularities.size()));
  tensorscope::AddFieldInt(output, "NumberOfSeparatrices", separatrices);
  return 1;
}
