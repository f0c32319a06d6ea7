#include "vtkNRoSyBasisField.h"

#include "tsFilterSupport.h"
#include "tsNRoSyBasisField.h"
#include "tsNRoSyInput.h"

#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>

vtkStandardNewMacro(vtkNRoSyBasisField);

//------------------------------------------------------------------------------
vtkNRoSyBasisField::vtkNRoSyBasisField()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

//------------------------------------------------------------------------------
void vtkNRoSyBasisField::AddElement(double x, double y, double order, double phase, double falloff)
{
  this->Elements.insert(this->Elements.end(), { x, y, order, phase, falloff });
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkNRoSyBasisField::RemoveAllElements()
{
  if (!this->Elements.empty())
  {
    this->Elements.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkNRoSyBasisField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == DESIGN ? "Design" : "Project") << "\n";
  os << indent << "Order: " << this->Order << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
  os << indent << "Elements: " << this->GetNumberOfElements() << "\n";
  for (size_t i = 0; i + 4 < this->Elements.size(); i += 5)
  {
    os << indent.GetNextIndent() << "centre (" << this->Elements[i] << ", " << this->Elements[i + 1]
       << ") order " << this->Elements[i + 2] << " phase " << this->Elements[i + 3] << " falloff "
       << this->Elements[i + 4] << "\n";
  }
}

//------------------------------------------------------------------------------
int vtkNRoSyBasisField::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkDataSet* output = vtkDataSet::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("N-RoSy basis field: the input must be a vtkDataSet.");
    return 0;
  }
  const int n = this->Order;
  std::string problem;
  if (n < 1)
  {
    problem = "the order N is " + std::to_string(n) + "; it must be at least 1";
  }
  if (problem.empty())
  {
    problem = tensorscope::CheckNotEmpty(input);
  }
  if (problem.empty() && this->Mode == DESIGN && this->Elements.empty())
  {
    problem = "no design elements (AddElement)";
  }
  for (size_t i = 0; problem.empty() && i < this->Elements.size(); ++i)
  {
    if (!std::isfinite(this->Elements[i]) || (i % 5 == 2 && this->Elements[i] != std::round(this->Elements[i])))
    {
      problem = "design element " + std::to_string(i / 5) + " has a NaN/Inf value or a non-integer order";
    }
  }
  vtkPolyData* surface = vtkPolyData::SafeDownCast(input);
  tensorscope::TriangleMesh mesh;
  vtkDataArray* source = nullptr;
  std::string name;
  if (problem.empty() && this->Mode == PROJECT)
  {
    if (!surface)
    {
      problem = "projection needs a vtkPolyData surface of triangles";
    }
    else
    {
      problem = tensorscope::MeshFromPolyData(surface, mesh);
    }
    if (problem.empty())
    {
      int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
      vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector, association);
      static const int allowed[] = { 3, 9, 6, 0 };
      source = tensorscope::ResolveInputArray(this, 0, selected, input, allowed, association, name);
      if (source && association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
      {
        problem = "the array " + name + " is cell data; projection needs a point array";
      }
      if (problem.empty())
        problem = tensorscope::CheckArray(source, name, "point", allowed);
      if (problem.empty())
        problem = tensorscope::CheckFinite(source, name);
    }
  }
  if (!problem.empty())
  {
    vtkErrorMacro("N-RoSy basis field: " << problem << ".");
    return 0;
  }

  output->ShallowCopy(input);
  const vtkIdType np = input->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> field;
  field->SetName(this->OutputArrayName.c_str());
  field->SetNumberOfComponents(3);
  field->SetNumberOfTuples(np);
  if (this->Mode == DESIGN)
  {
    std::vector<tensorscope::RoSyDesignElement> el;
    for (size_t i = 0; i + 4 < this->Elements.size(); i += 5)
    {
      tensorscope::RoSyDesignElement e;
      e.Center = Eigen::Vector2d(this->Elements[i], this->Elements[i + 1]);
      e.Order = static_cast<int>(this->Elements[i + 2]);
      e.Phase = this->Elements[i + 3];
      e.Falloff = this->Elements[i + 4];
      el.push_back(e);
    }
    for (vtkIdType i = 0; i < np; ++i)
    {
      double p[3];
      input->GetPoint(i, p);
      const std::complex<double> w = tensorscope::BasisFieldRepresentation(el, n, Eigen::Vector2d(p[0], p[1]));
      const Eigen::Vector2d m = tensorscope::MemberOf(w, n, 0);
      field->SetTuple3(i, m.x(), m.y(), 0.0);
    }
  }
  else
  {
    tensorscope::RoSyConnection frames;
    frames.Build(mesh);
    const int nc = source->GetNumberOfComponents();
    for (vtkIdType i = 0; i < np; ++i)
    {
      double v[9];
      source->GetTuple(i, v);
      std::complex<double> w;
      const int vi = static_cast<int>(i);
      if (nc == 3)
      {
        w = tensorscope::ProjectVector(frames, vi, Eigen::Vector3d(v[0], v[1], v[2]), n);
      }
      else
      {
        Eigen::Matrix3d T;
        if (nc == 9)
          T << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
        else // XX, YY, ZZ, XY, YZ, XZ
          T << v[0], v[3], v[5], v[3], v[1], v[4], v[5], v[4], v[2];
        w = tensorscope::ProjectTensor(frames, vi, T, n);
      }
      const Eigen::Vector3d m = frames.FromFrame(vi, tensorscope::MemberOf(w, n, 0));
      field->SetTuple3(i, m.x(), m.y(), m.z());
    }
  }
  output->GetPointData()->AddArray(field);
  output->GetPointData()->SetActiveVectors(field->GetName());
  tensorscope::SetRoSyOrder(output, n);
  return 1;
}
