#include "vtkNRoSyMeshSource.h"

#include "tsNRoSyInput.h"
#include "tsProceduralMeshes.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cstring>

vtkStandardNewMacro(vtkNRoSyMeshSource);

namespace
{
const char* const MeshNames[] = { "plane", "disk", "sphere", "torus", "genus2", "two-cubes", "tetrahedron", "cube",
  "octahedron", "icosahedron", "dodecahedron" };
}

//------------------------------------------------------------------------------
vtkNRoSyMeshSource::vtkNRoSyMeshSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
const char* vtkNRoSyMeshSource::GetMeshTypeName(int type)
{
  return type >= PLANE && type <= DODECAHEDRON ? MeshNames[type] : nullptr;
}

//------------------------------------------------------------------------------
int vtkNRoSyMeshSource::GetMeshTypeFromName(const char* name)
{
  for (int i = PLANE; name && i <= DODECAHEDRON; ++i)
  {
    if (std::strcmp(name, MeshNames[i]) == 0)
      return i;
  }
  return -1;
}

//------------------------------------------------------------------------------
void vtkNRoSyMeshSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MeshType: " << GetMeshTypeName(this->MeshType) << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
}

//------------------------------------------------------------------------------
int vtkNRoSyMeshSource::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  const int r = this->Resolution;
  tensorscope::TriangleMesh mesh;
  tensorscope::Polyhedron poly;
  bool platonic = false;
  switch (this->MeshType)
  {
    case PLANE:
      mesh = tensorscope::MakePlane(r > 0 ? r : 16);
      break;
    case DISK:
      mesh = tensorscope::MakeDisk(std::max(1, r));
      break;
    case SPHERE:
      mesh = tensorscope::MakeSphere(r);
      break;
    case TORUS:
      mesh = tensorscope::MakeTorus(4 * std::max(2, r), 2 * std::max(2, r));
      break;
    case GENUS2:
      mesh = tensorscope::MakeGenus2(std::max(1, r));
      break;
    case TWO_CUBES:
      mesh = tensorscope::MakeTwoCubes(std::max(1, r));
      break;
    default:
      poly = tensorscope::MakePlatonic(static_cast<tensorscope::PlatonicSolid>(this->MeshType - TETRAHEDRON), r);
      mesh = poly.Mesh;
      platonic = true;
      break;
  }
  const std::string problem = mesh.Build();
  if (!problem.empty())
  {
    vtkErrorMacro("N-RoSy mesh source: " << problem << ".");
    return 0;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.NumberOfPoints());
  for (int i = 0; i < mesh.NumberOfPoints(); ++i)
    points->SetPoint(i, mesh.Points[i].data());
  vtkNew<vtkCellArray> polys;
  for (const auto& t : mesh.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  if (platonic)
  {
    poly.Mesh = mesh;
    const std::vector<Eigen::Vector3d> f = tensorscope::NaturalField(poly);
    vtkNew<vtkDoubleArray> field;
    field->SetName("NaturalField");
    field->SetNumberOfComponents(3);
    field->SetNumberOfTuples(mesh.NumberOfPoints());
    for (int i = 0; i < mesh.NumberOfPoints(); ++i)
      field->SetTuple(i, f[i].data());
    output->GetPointData()->AddArray(field);
    output->GetPointData()->SetActiveVectors("NaturalField");
    tensorscope::SetRoSyOrder(output, tensorscope::NaturalOrder(static_cast<tensorscope::PlatonicSolid>(this->MeshType - TETRAHEDRON)));
  }
  vtkNew<vtkIntArray> chi;
  chi->SetName("EulerCharacteristic");
  chi->InsertNextValue(mesh.EulerCharacteristic());
  output->GetFieldData()->AddArray(chi);
  return 1;
}
