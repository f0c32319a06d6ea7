#include "vtkNRoSyTopologyEditor.h"

#include "tsNRoSyDesignOutput.h"
#include "tsNRoSyInput.h"
#include "tsNRoSyTopologyEdit.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkNRoSyTopologyEditor);

//------------------------------------------------------------------------------
vtkNRoSyTopologyEditor::vtkNRoSyTopologyEditor()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

//------------------------------------------------------------------------------
void vtkNRoSyTopologyEditor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Operation: " << (this->Operation == CANCEL_PAIR ? "cancel pair" : "move") << "\n";
  os << indent << "Order: " << this->Order << "\n";
  os << indent << "SingularityIds: " << this->SingularityIds[0] << " " << this->SingularityIds[1] << "\n";
  os << indent << "SelectByPosition: " << this->SelectByPosition << "\n";
  os << indent << "PositionA: " << this->PositionA[0] << " " << this->PositionA[1] << " " << this->PositionA[2] << "\n";
  os << indent << "PositionB: " << this->PositionB[0] << " " << this->PositionB[1] << " " << this->PositionB[2] << "\n";
  os << indent << "Target: " << this->Target[0] << " " << this->Target[1] << " " << this->Target[2] << "\n";
  os << indent << "Region: "
     << (this->Region == CONLEY ? "Conley" : (this->Region == RINGS ? "rings" : "Conley, then rings")) << "\n";
  os << indent << "ConleyMinimumNeighbourhood: " << this->ConleyMinimumNeighbourhood << "\n";
  os << indent << "ConleyMaximumNeighbourhood: " << this->ConleyMaximumNeighbourhood << "\n";
  os << indent << "MinimumRings: " << this->MinimumRings << "\n";
  os << indent << "MaximumRings: " << this->MaximumRings << "\n";
}

//------------------------------------------------------------------------------
int vtkNRoSyTopologyEditor::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkNRoSyTopologyEditor::RequestData(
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
    vtkErrorMacro("N-RoSy topology editor: " << problem << ".");
    return 0;
  }
  if (this->MinimumRings > this->MaximumRings)
  {
    vtkErrorMacro("N-RoSy topology editor: MinimumRings (" << this->MinimumRings << ") exceeds MaximumRings ("
                                                           << this->MaximumRings << ").");
    return 0;
  }
  if (this->ConleyMinimumNeighbourhood > this->ConleyMaximumNeighbourhood)
  {
    vtkErrorMacro("N-RoSy topology editor: ConleyMinimumNeighbourhood ("
      << this->ConleyMinimumNeighbourhood << ") exceeds ConleyMaximumNeighbourhood ("
      << this->ConleyMaximumNeighbourhood << ").");
    return 0;
  }
  const auto sings = tensorscope::FindSingularities(in.Mesh, in.Frames, in.Field);
  const int ns = static_cast<int>(sings.size());
  if (ns == 0)
  {
    vtkErrorMacro("N-RoSy topology editor: the field has no singularity to edit.");
    return 0;
  }
  int ids[2] = { this->SingularityIds[0], this->SingularityIds[1] };
  if (this->SelectByPosition)
  {
    ids[0] = tensorscope::NearestSingularity(sings, Eigen::Vector3d(this->PositionA));
    ids[1] = tensorscope::NearestSingularity(sings, Eigen::Vector3d(this->PositionB));
  }
  const int needed = this->Operation == CANCEL_PAIR ? 2 : 1;
  for (int k = 0; k < needed; ++k)
  {
    if (ids[k] < 0 || ids[k] >= ns)
    {
      vtkErrorMacro("N-RoSy topology editor: singularity id " << ids[k] << " is out of range (the field has " << ns
                                                              << " singularities).");
      return 0;
    }
  }
  tensorscope::TopologyEditOptions opt;
  opt.Region = this->Region;
  opt.ConleyMinimumNeighbourhood = this->ConleyMinimumNeighbourhood;
  opt.ConleyMaximumNeighbourhood = this->ConleyMaximumNeighbourhood;
  opt.MinimumRings = this->MinimumRings;
  opt.MaximumRings = this->MaximumRings;
  opt.Relaxation.N = in.Field.N;
  tensorscope::RoSyTopologyEditor editor(in.Mesh, in.Frames, opt);
  tensorscope::RoSyField field = in.Field;
  const tensorscope::TopologyEditResult res = this->Operation == CANCEL_PAIR
    ? editor.CancelPair(field, sings[ids[0]].Triangle, sings[ids[1]].Triangle)
    : editor.Move(field, sings[ids[0]].Triangle, Eigen::Vector3d(this->Target));
  this->UpdateProgress(0.9);
  output->ShallowCopy(input);
  if (res.Success)
  {
    // Same name and position as the input array; length = strength.
    vtkSmartPointer<vtkDoubleArray> a = tensorscope::FieldToArray(in.Frames, field, selected->GetName(), false);
    output->GetPointData()->AddArray(a); // replaces the array of that name
    output->GetPointData()->SetActiveVectors(selected->GetName());
  }
  else
  {
    vtkWarningMacro("N-RoSy topology editor: " << res.Message);
  }
  tensorscope::AddFieldInt(output, "EditSucceeded", res.Success ? 1 : 0);
  tensorscope::AddFieldString(output, "EditMessage", res.Message);
  tensorscope::AddFieldInt(output, "EditRegionTriangles", res.RegionTriangles);
  tensorscope::AddFieldInt(output, "EditRegionUsed", res.RegionUsed);
  tensorscope::AddFieldString(output, "EditRegionName",
    res.RegionUsed == tensorscope::EditRegion::Conley
      ? "Conley"
      : (res.RegionUsed == tensorscope::EditRegion::Rings ? "Rings" : "None"));
  return 1;
}
