#include "tsTetrahedralMesh.h"

#include "tsFilterSupport.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkAlgorithm.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRectilinearGrid.h"
#include "vtkSMPTools.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>

namespace tensorscope
{

double TetrahedralMesh::CellSize() const
{
  if (this->Points.empty())
  {
    return 0.0;
  }
  Vector3 lo = this->Points[0], hi = this->Points[0];
  for (const Vector3& p : this->Points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (this->Structured)
  {
    // The largest spacing along any axis.
    double h = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      if (this->Dims[a] > 1)
      {
        h = std::max(h, (hi[a] - lo[a]) / double(this->Dims[a] - 1));
      }
    }
    return h;
  }
  return (hi - lo).norm() / std::cbrt(std::max(1.0, double(this->NumberOfTets) / 6.0));
}

std::string BuildTetrahedralMesh(vtkDataSet* input, vtkDataArray* tensors, TetrahedralMesh& mesh)
{
  int extent[6] = { 0, -1, 0, -1, 0, -1 };
  bool structured = false;
  if (auto* image = vtkImageData::SafeDownCast(input))
  {
    image->GetExtent(extent);
    structured = true;
  }
  else if (auto* rect = vtkRectilinearGrid::SafeDownCast(input))
  {
    rect->GetExtent(extent);
    structured = true;
  }
  else if (auto* sgrid = vtkStructuredGrid::SafeDownCast(input))
  {
    sgrid->GetExtent(extent);
    structured = true;
  }
  vtkDataSet* geometry = input;
  vtkDataArray* meshTensors = tensors;
  vtkSmartPointer<vtkUnstructuredGrid> tetrahedralized;
  if (structured)
  {
    mesh.Structured = true;
    for (int a = 0; a < 3; ++a)
    {
      mesh.Dims[a] = extent[2 * a + 1] - extent[2 * a] + 1;
    }
    mesh.NumberOfTets = 6 * std::max<vtkIdType>(0, mesh.Dims[0] - 1) *
      std::max<vtkIdType>(0, mesh.Dims[1] - 1) * std::max<vtkIdType>(0, mesh.Dims[2] - 1);
  }
  else
  {
    auto* grid = vtkUnstructuredGrid::SafeDownCast(input);
    bool allTets = grid != nullptr;
    if (grid)
    {
      vtkUnsignedCharArray* types = grid->GetDistinctCellTypesArray();
      for (vtkIdType i = 0; i < types->GetNumberOfTuples(); ++i)
      {
        allTets = allTets && types->GetValue(i) == VTK_TETRA;
      }
    }
    if (!allTets)
    {
      vtkSmartPointer<vtkDataSet> copy = vtk::TakeSmartPointer(input->NewInstance());
      copy->CopyStructure(input);
      vtkSmartPointer<vtkDataArray> named = vtk::TakeSmartPointer(tensors->NewInstance());
      named->ShallowCopy(tensors);
      named->SetName("tsTetrahedralMesh_Tensor");
      copy->GetPointData()->AddArray(named);
      if (vtkUnsignedCharArray* ghosts = input->GetCellGhostArray())
      {
        copy->GetCellData()->AddArray(ghosts);
      }
      vtkNew<vtkDataSetTriangleFilter> tetrahedralize;
      tetrahedralize->SetInputData(copy);
      tetrahedralize->TetrahedraOnlyOn();
      tetrahedralize->Update();
      tetrahedralized = tetrahedralize->GetOutput();
      grid = tetrahedralized;
      meshTensors = grid->GetPointData()->GetArray("tsTetrahedralMesh_Tensor");
      if (!meshTensors)
      {
        return "tetrahedralization lost the tensor array";
      }
    }
    mesh.Grid = grid;
    geometry = grid;
    mesh.NumberOfTets = grid->GetNumberOfCells();
    mesh.Connectivity.resize(4 * mesh.NumberOfTets);
    vtkDataArray* connectivity = grid->GetCells()->GetConnectivityArray();
    vtkSMPTools::For(0, 4 * mesh.NumberOfTets, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        mesh.Connectivity[i] = static_cast<vtkIdType>(connectivity->GetComponent(i, 0));
      }
    });
  }

  if (vtkUnsignedCharArray* ghosts = geometry->GetCellGhostArray())
  {
    mesh.SkipCell.resize(geometry->GetNumberOfCells());
    for (vtkIdType c = 0; c < geometry->GetNumberOfCells(); ++c)
    {
      mesh.SkipCell[c] = (ghosts->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL) ? 1 : 0;
    }
  }

  const vtkIdType n = geometry->GetNumberOfPoints();
  mesh.Points.resize(n);
  mesh.Tensors.resize(n);
  if (n == 0)
  {
    return {};
  }
  const int nc = meshTensors->GetNumberOfComponents();
  double first[3];
  geometry->GetPoint(0, first); // builds any lazy structure first
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    double c[9], p[3];
    for (vtkIdType i = begin; i < end; ++i)
    {
      meshTensors->GetTuple(i, c);
      geometry->GetPoint(i, p);
      mesh.Points[i] = Vector3(p[0], p[1], p[2]);
      mesh.Tensors[i] = SymmetricPart(TensorFromComponents(c, nc));
    }
  });
  return {};
}

std::string CheckTensorInput(vtkAlgorithm* self, vtkDataArray* selected, int association,
  vtkDataSet* input, bool emptyPieceAllowed, vtkDataArray*& tensors, std::string& name)
{
  const int allowed[] = { 9, 6, 0 };
  tensors = ResolveInputArray(self, 0, selected, input, allowed, association, name);
  if (emptyPieceAllowed && input->GetNumberOfPoints() == 0)
  {
    return {};
  }
  std::string problem = CheckNotEmpty(input);
  if (problem.empty())
  {
    problem = CheckArray(tensors, name, AssociationName(association), allowed);
  }
  if (problem.empty() && association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    problem = "the tensor array " + name +
      " is cell data; the surface needs point data (use vtkCellDataToPointData)";
  }
  if (problem.empty())
  {
    problem = CheckVolumetric(input);
  }
  if (problem.empty())
  {
    problem = CheckFinite(tensors, name);
  }
  return problem;
}

bool IsDistributed(vtkInformationVector* outputVector)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int pieces = outputVector->GetInformationObject(0)->Get(
    vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
  return controller && controller->GetNumberOfProcesses() > 1 && pieces > 1;
}

} // namespace tensorscope
