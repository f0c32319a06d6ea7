#include "tsNRoSyDesignOutput.h"

#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

namespace tensorscope
{

vtkSmartPointer<vtkDoubleArray> FieldToArray(
  const tensorscope::RoSyConnection& frames, const tensorscope::RoSyField& field, const std::string& name, bool normalize)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name.c_str());
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(field.W.size()));
  for (size_t v = 0; v < field.W.size(); ++v)
  {
    std::complex<double> w = field.W[v];
    if (normalize && std::abs(w) > 0.0)
    {
      w /= std::abs(w);
    }
    const Eigen::Vector3d m = frames.FromFrame(static_cast<int>(v), tensorscope::MemberOf(w, field.N, 0));
    a->SetTuple3(static_cast<vtkIdType>(v), m.x(), m.y(), m.z());
  }
  return a;
}

void AddFieldValue(vtkDataObject* out, const std::string& name, double v)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name.c_str());
  a->InsertNextValue(v);
  out->GetFieldData()->AddArray(a);
}

void AddFieldInt(vtkDataObject* out, const std::string& name, int v)
{
  vtkNew<vtkIntArray> a;
  a->SetName(name.c_str());
  a->InsertNextValue(v);
  out->GetFieldData()->AddArray(a);
}

void AddFieldString(vtkDataObject* out, const std::string& name, const std::string& v)
{
  vtkNew<vtkStringArray> a;
  a->SetName(name.c_str());
  a->InsertNextValue(v);
  out->GetFieldData()->AddArray(a);
}

} // namespace tensorscope
