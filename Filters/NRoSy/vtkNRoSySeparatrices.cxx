#include "vtkNRoSySeparatrices.h"

#include "tsNRoSyInput.h"
#include "tsNRoSySeparatrices.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

vtkStandardNewMacro(vtkNRoSySeparatrices);

class vtkNRoSySeparatricesInternals
{
public:
  tensorscope::NRoSyInput Prepared;
};

//------------------------------------------------------------------------------
vtkNRoSySeparatrices::vtkNRoSySeparatrices()
  : Internals(new vtkNRoSySeparatricesInternals)
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

//------------------------------------------------------------------------------
vtkNRoSySeparatrices::~vtkNRoSySeparatrices()
{
  delete this->Internals;
}

//------------------------------------------------------------------------------
void vtkNRoSySeparatrices::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Order: " << this->Order << "\n";
  os << indent << "StepLength: " << this->StepLength << "\n";
  os << indent << "SeedOffset: " << this->SeedOffset << "\n";
  os << indent << "MaximumLength: " << this->MaximumLength << "\n";
  os << indent << "MaximumNumberOfSteps: " << this->MaximumNumberOfSteps << "\n";
  os << indent << "IncludeIncoming: " << this->IncludeIncoming << "\n";
}

//------------------------------------------------------------------------------
int vtkNRoSySeparatrices::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkNRoSySeparatrices::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  // (selected first: it sets association)
  vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector, association);
  tensorscope::NRoSyInput& in = this->Internals->Prepared;
  const std::string problem = tensorscope::PrepareNRoSyInput(this, selected, association, input, this->Order, in);
  if (!problem.empty())
  {
    vtkErrorMacro("N-RoSy separatrices: " << problem << ".");
    return 0;
  }
  const std::vector<tensorscope::RoSySingularity> sing = tensorscope::FindSingularitiesParallel(in);
  const double h = in.Mesh.MeanEdgeLength();
  tensorscope::RoSyStreamlineOptions o;
  o.StepLength = this->StepLength * h;
  o.MaximumSteps = this->MaximumNumberOfSteps;
  o.MaximumLength = this->MaximumLength * input->GetLength();
  // Per singularity, in parallel; concatenated in singularity order.
  std::vector<std::vector<tensorscope::RoSySeparatrix>> per(sing.size());
  vtkSMPTools::For(0, static_cast<vtkIdType>(sing.size()), 1, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
      per[i] = tensorscope::TraceSeparatrices(in.Mesh, in.Frames, in.Field, sing, this->SeedOffset * h, o,
        static_cast<int>(i), static_cast<int>(i + 1));
  });

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdTypeArray> singId;
  singId->SetName("SingularityId");
  vtkNew<vtkIntArray> incoming;
  incoming->SetName("Incoming");
  vtkNew<vtkIntArray> order;
  order->SetName("Order");
  vtkNew<vtkIntArray> numerator;
  numerator->SetName("IndexNumerator");
  vtkNew<vtkDoubleArray> length;
  length->SetName("Length");
  for (size_t i = 0; i < per.size(); ++i)
  {
    for (const tensorscope::RoSySeparatrix& s : per[i])
    {
      if (s.Incoming && !this->IncludeIncoming)
        continue;
      lines->InsertNextCell(static_cast<int>(s.Line.Points.size()));
      for (const auto& p : s.Line.Points)
        lines->InsertCellPoint(points->InsertNextPoint(p.data()));
      singId->InsertNextValue(static_cast<vtkIdType>(i));
      incoming->InsertNextValue(s.Incoming ? 1 : 0);
      order->InsertNextValue(in.Field.N);
      numerator->InsertNextValue(sing[i].IndexNumerator);
      length->InsertNextValue(s.Line.Length);
    }
  }
  output->SetPoints(points);
  output->SetLines(lines);
  vtkCellData* cd = output->GetCellData();
  cd->AddArray(singId);
  cd->AddArray(incoming);
  cd->AddArray(order);
  cd->AddArray(numerator);
  cd->AddArray(length);
  tensorscope::SetRoSyOrder(output, in.Field.N);
  return 1;
}
