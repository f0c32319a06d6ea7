#include "tsNRoSyDesignOutput.h"

#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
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
    if (normalize)
    {
      // A zero vector (the centre of a sampled singular element r^|k|
      // e^{i k alpha}) has no direction: it gets angle 0 in its frame, the
      // angle vtkNRoSySingularities gives a zero vector, so the output is
      // unit length and has the same singularities.
      w = std::abs(w) > 0.0 ? w / std::abs(w) : std::complex<double>(1.0, 0.0);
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

void StrokesToPolyData(
  const tensorscope::TriangleMesh& mesh, const std::vector<tensorscope::RoSyStroke>& strokes, vtkPolyData* out)
{
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> family, separatrix, singularity, startEnd, endEnd;
  family->SetName("Family");
  separatrix->SetName("IsSeparatrix");
  singularity->SetName("SingularityId");
  startEnd->SetName("StartEnd");
  endEnd->SetName("EndEnd");
  for (const auto& s : strokes)
  {
    lines->InsertNextCell(static_cast<vtkIdType>(s.Points.size()));
    for (size_t i = 0; i < s.Points.size(); ++i)
    {
      lines->InsertCellPoint(points->InsertNextPoint(s.Points[i].data()));
      normals->InsertNextTuple(mesh.FaceNormals[s.Triangles[i]].data());
    }
    family->InsertNextValue(s.Family);
    separatrix->InsertNextValue(s.Separatrix ? 1 : 0);
    singularity->InsertNextValue(s.Singularity);
    startEnd->InsertNextValue(static_cast<int>(s.Ends[0]));
    endEnd->InsertNextValue(static_cast<int>(s.Ends[1]));
  }
  out->SetPoints(points);
  out->SetLines(lines);
  out->GetPointData()->SetNormals(normals);
  for (vtkIntArray* a : { family.Get(), separatrix.Get(), singularity.Get(), startEnd.Get(), endEnd.Get() })
    out->GetCellData()->AddArray(a);
}

} // namespace tensorscope
