#include "vtkNRoSyGlyphs.h"

#include "tsNRoSyInput.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkNRoSyGlyphs);

class vtkNRoSyGlyphsInternals
{
public:
  tensorscope::NRoSyInput Prepared;
};

//------------------------------------------------------------------------------
vtkNRoSyGlyphs::vtkNRoSyGlyphs()
  : Internals(new vtkNRoSyGlyphsInternals)
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

//------------------------------------------------------------------------------
vtkNRoSyGlyphs::~vtkNRoSyGlyphs()
{
  delete this->Internals;
}

//------------------------------------------------------------------------------
void vtkNRoSyGlyphs::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Order: " << this->Order << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "Stride: " << this->Stride << "\n";
  os << indent << "ScaleByStrength: " << this->ScaleByStrength << "\n";
  os << indent << "Arrows: " << this->Arrows << "\n";
}

//------------------------------------------------------------------------------
int vtkNRoSyGlyphs::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkNRoSyGlyphs::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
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
    vtkErrorMacro("N-RoSy glyphs: " << problem << ".");
    return 0;
  }
  const int n = in.Field.N;
  double largest = 0.0;
  for (const auto& w : in.Field.W)
    largest = std::max(largest, std::abs(w));
  const double length = this->Scale * in.Mesh.MeanEdgeLength();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> member;
  member->SetName("Member");
  for (int v = 0; v < in.Mesh.NumberOfPoints(); v += this->Stride)
  {
    const double r = std::abs(in.Field.W[v]);
    if (!(r > 0.0))
      continue;
    const double len = this->ScaleByStrength && largest > 0 ? length * r / largest : length;
    const Eigen::Vector3d& p = in.Mesh.Points[v];
    for (int k = 0; k < n; ++k)
    {
      const Eigen::Vector3d d = in.Field.Member(in.Frames, v, k) / r;
      const Eigen::Vector3d tip = p + len * d;
      const vtkIdType a = points->InsertNextPoint(p.data());
      const vtkIdType b = points->InsertNextPoint(tip.data());
      if (this->Arrows)
      {
        const Eigen::Vector3d side = in.Frames.Normal[v].cross(d);
        const Eigen::Vector3d h1 = tip - 0.25 * len * d + 0.12 * len * side;
        const Eigen::Vector3d h2 = tip - 0.25 * len * d - 0.12 * len * side;
        const vtkIdType c = points->InsertNextPoint(h1.data());
        const vtkIdType e = points->InsertNextPoint(h2.data());
        const vtkIdType ids[5] = { a, b, c, b, e };
        lines->InsertNextCell(5, ids);
      }
      else
      {
        const vtkIdType ids[2] = { a, b };
        lines->InsertNextCell(2, ids);
      }
      member->InsertNextValue(k);
    }
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->AddArray(member);
  tensorscope::SetRoSyOrder(output, n);
  return 1;
}
