#include "vtkNRoSySingularities.h"

#include "tsNRoSyInput.h"
#include "tsNRoSySingularities.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <atomic>

vtkStandardNewMacro(vtkNRoSySingularities);

class vtkNRoSySingularitiesInternals
{
public:
  tensorscope::NRoSyInput Prepared;
};


//------------------------------------------------------------------------------
vtkNRoSySingularities::vtkNRoSySingularities()
  : Internals(new vtkNRoSySingularitiesInternals)
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

//------------------------------------------------------------------------------
vtkNRoSySingularities::~vtkNRoSySingularities()
{
  delete this->Internals;
}

//------------------------------------------------------------------------------
void vtkNRoSySingularities::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Order: " << this->Order << "\n";
}

//------------------------------------------------------------------------------
int vtkNRoSySingularities::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkNRoSySingularities::RequestData(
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
    vtkErrorMacro("N-RoSy singularities: " << problem << ".");
    return 0;
  }
  if (in.ZeroVectors > 0)
  {
    vtkWarningMacro("N-RoSy singularities: " << in.ZeroVectors
                                             << " vertices have zero-length vectors; their angle counts as 0.");
  }
  const std::vector<tensorscope::RoSySingularity> sing = tensorscope::FindSingularitiesParallel(in);
  this->UpdateProgress(0.9);

  const int n = in.Field.N;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkDoubleArray> index;
  index->SetName("Index");
  vtkNew<vtkIntArray> numerator;
  numerator->SetName("IndexNumerator");
  vtkNew<vtkIntArray> order;
  order->SetName("Order");
  vtkNew<vtkIntArray> sign;
  sign->SetName("Sign");
  vtkNew<vtkIdTypeArray> tri;
  tri->SetName("TriangleId");
  vtkNew<vtkDoubleArray> jac;
  jac->SetName("Jacobian");
  jac->SetNumberOfComponents(4);
  int sum = 0;
  for (const tensorscope::RoSySingularity& s : sing)
  {
    const vtkIdType id = points->InsertNextPoint(s.Position.data());
    verts->InsertNextCell(1, &id);
    index->InsertNextValue(static_cast<double>(s.IndexNumerator) / n);
    numerator->InsertNextValue(s.IndexNumerator);
    order->InsertNextValue(n);
    sign->InsertNextValue(s.IndexNumerator > 0 ? 1 : -1);
    tri->InsertNextValue(s.Triangle);
    jac->InsertNextTuple4(s.Jacobian(0, 0), s.Jacobian(0, 1), s.Jacobian(1, 0), s.Jacobian(1, 1));
    sum += s.IndexNumerator;
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(index);
  pd->AddArray(numerator);
  pd->AddArray(order);
  pd->AddArray(sign);
  pd->AddArray(tri);
  pd->AddArray(jac);
  pd->SetActiveScalars("Index");

  vtkNew<vtkDoubleArray> indexSum;
  indexSum->SetName("IndexSum");
  indexSum->InsertNextValue(static_cast<double>(sum) / n);
  vtkNew<vtkIntArray> numSum;
  numSum->SetName("IndexNumeratorSum");
  numSum->InsertNextValue(sum);
  vtkNew<vtkIntArray> chi;
  chi->SetName("EulerCharacteristic");
  chi->InsertNextValue(in.Mesh.EulerCharacteristic());
  vtkNew<vtkIntArray> boundary;
  boundary->SetName("BoundaryEdges");
  boundary->InsertNextValue(in.Mesh.NumberOfBoundaryEdges);
  // The transport's own Euler characteristic: minus the sum of the triangle
  // holonomy integers. It equals chi on every closed mesh whose one-rings
  // project onto their vertices' tangent planes without folding; the index
  // sum is always N times it.
  std::atomic<int> holonomySum{ 0 };
  vtkSMPTools::For(0, in.Mesh.NumberOfTriangles(), [&](vtkIdType b, vtkIdType e) {
    int local = 0;
    for (vtkIdType t = b; t < e; ++t)
      local += tensorscope::TriangleHolonomyTurns(in.Mesh, in.Frames, static_cast<int>(t));
    holonomySum += local;
  });
  const int holonomy = holonomySum;
  if (in.Mesh.IsClosed() && -holonomy != in.Mesh.EulerCharacteristic())
  {
    vtkWarningMacro("N-RoSy singularities: the discrete transport of this mesh has total curvature 2 pi x "
      << -holonomy << " instead of 2 pi x chi = 2 pi x " << in.Mesh.EulerCharacteristic()
      << " (vertex normals fold some one-rings); the indices sum to N x " << -holonomy << ".");
  }
  vtkNew<vtkIntArray> transportChi;
  transportChi->SetName("TransportEulerCharacteristic");
  transportChi->InsertNextValue(-holonomy);
  output->GetFieldData()->AddArray(transportChi);
  vtkNew<vtkIntArray> zeros;
  zeros->SetName("ZeroVectors");
  zeros->InsertNextValue(in.ZeroVectors);
  vtkFieldData* fd = output->GetFieldData();
  fd->AddArray(indexSum);
  fd->AddArray(numSum);
  fd->AddArray(chi);
  fd->AddArray(boundary);
  fd->AddArray(zeros);
  tensorscope::SetRoSyOrder(output, n);
  return 1;
}
