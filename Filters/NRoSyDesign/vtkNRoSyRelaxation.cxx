#include "vtkNRoSyRelaxation.h"

#include "tsNRoSyDesignOutput.h"
#include "tsNRoSyInput.h"
#include "tsNRoSyRelaxation.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>

vtkStandardNewMacro(vtkNRoSyRelaxation);

//------------------------------------------------------------------------------
vtkNRoSyRelaxation::vtkNRoSyRelaxation()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "ConstraintVectors");
  this->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
}

//------------------------------------------------------------------------------
void vtkNRoSyRelaxation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Order: " << this->Order << "\n";
  static const char* const solvers[] = { "LDLT", "BiCGSTAB", "CG", "Multigrid", "Automatic" };
  os << indent << "Solver: " << (this->Solver >= LDLT && this->Solver <= AUTOMATIC ? solvers[this->Solver] : "?")
     << "\n";
  os << indent << "Weights: " << (this->Weights == MEAN_VALUE ? "mean value" : "cotangent") << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "NormalizeOutput: " << this->NormalizeOutput << "\n";
  os << indent << "LocalRelaxation: " << this->LocalRelaxation << "\n";
  os << indent << "ConstraintMaskArrayName: " << this->ConstraintMaskArrayName << "\n";
  os << indent << "ConstraintWeightArrayName: " << this->ConstraintWeightArrayName << "\n";
  os << indent << "RegionArrayName: " << this->RegionArrayName << "\n";
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
  os << indent << "SingularElements: " << this->Elements.size() << "\n";
  for (const auto& e : this->Elements)
  {
    os << indent.GetNextIndent() << "triangle " << e.Triangle << " order " << e.Order << " angle " << e.Angle
       << "\n";
  }
}

//------------------------------------------------------------------------------
void vtkNRoSyRelaxation::AddSingularElement(vtkIdType triangle, int order, double angle)
{
  this->Elements.push_back({ triangle, order, angle });
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkNRoSyRelaxation::AddSingularElementValues(double triangle, double order, double angle)
{
  this->AddSingularElement(
    static_cast<vtkIdType>(std::llround(triangle)), static_cast<int>(std::lround(order)), angle);
}

//------------------------------------------------------------------------------
void vtkNRoSyRelaxation::RemoveAllSingularElements()
{
  if (!this->Elements.empty())
  {
    this->Elements.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkNRoSyRelaxation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkNRoSyRelaxation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  tensorscope::TriangleMesh mesh;
  std::string problem = tensorscope::MeshFromPolyData(input, mesh);
  if (!problem.empty())
  {
    vtkErrorMacro("N-RoSy relaxation: " << problem << ".");
    return 0;
  }
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  const int n = this->Order;
  const vtkIdType np = input->GetNumberOfPoints();
  vtkPointData* pd = input->GetPointData();

  std::vector<tensorscope::RelaxationConstraint> cons;
  vtkDataArray* mask = pd->GetArray(this->ConstraintMaskArrayName.c_str());
  if (mask)
  {
    int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    vtkDataArray* vectors = this->GetInputArrayToProcess(0, inputVector, association);
    if (!vectors || association != vtkDataObject::FIELD_ASSOCIATION_POINTS || vectors->GetNumberOfComponents() != 3)
    {
      vtkErrorMacro("N-RoSy relaxation: the constraint mask '"
        << this->ConstraintMaskArrayName << "' needs a 3-component point array of constraint vectors (input array 0).");
      return 0;
    }
    vtkDataArray* weight = pd->GetArray(this->ConstraintWeightArrayName.c_str());
    for (vtkIdType v = 0; v < np; ++v)
    {
      if (mask->GetComponent(v, 0) == 0.0)
      {
        continue;
      }
      double x[3];
      vectors->GetTuple(v, x);
      const Eigen::Vector3d vec(x[0], x[1], x[2]);
      const Eigen::Vector2d c = frames.ToFrame(static_cast<int>(v), vec);
      if (!vec.allFinite() || !(c.norm() > 1e-12 * std::max(1.0, vec.norm())))
      {
        vtkErrorMacro("N-RoSy relaxation: the constraint vector at point "
          << v << " is zero, non-finite or normal to the surface.");
        return 0;
      }
      const double w = weight ? weight->GetComponent(v, 0) : 0.0;
      cons.push_back({ static_cast<int>(v), tensorscope::RepresentationOf(c * (vec.norm() / c.norm()), n), w > 0.0 ? w : 0.0 });
    }
  }
  for (const auto& e : this->Elements)
  {
    if (e.Triangle < 0 || e.Triangle >= mesh.NumberOfTriangles())
    {
      vtkErrorMacro("N-RoSy relaxation: singular element triangle " << e.Triangle << " is not in the mesh ("
                                                                    << mesh.NumberOfTriangles() << " triangles).");
      return 0;
    }
    if (e.Order == 0 || std::abs(e.Order) > 1)
    {
      vtkErrorMacro("N-RoSy relaxation: singular elements are first order (+1 or -1), not " << e.Order << ".");
      return 0;
    }
    const auto c = tensorscope::SingularElementConstraints(mesh, frames, static_cast<int>(e.Triangle), e.Order, n, e.Angle);
    cons.insert(cons.end(), c.begin(), c.end());
  }

  std::vector<char> region;
  tensorscope::RoSyField initial;
  if (this->LocalRelaxation)
  {
    vtkDataArray* reg = pd->GetArray(this->RegionArrayName.c_str());
    int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    vtkDataArray* field = this->GetInputArrayToProcess(1, inputVector, association);
    if (!reg || !field || field->GetNumberOfComponents() != 3)
    {
      vtkErrorMacro("N-RoSy relaxation: local relaxation needs the point array '"
        << this->RegionArrayName << "' and a 3-component input field (input array 1).");
      return 0;
    }
    region.resize(np);
    std::vector<Eigen::Vector3d> members(np);
    for (vtkIdType v = 0; v < np; ++v)
    {
      region[v] = reg->GetComponent(v, 0) != 0.0;
      double x[3];
      field->GetTuple(v, x);
      members[v] = Eigen::Vector3d(x[0], x[1], x[2]);
    }
    initial.FromMembers(frames, members, n);
  }
  else if (cons.empty())
  {
    vtkErrorMacro("N-RoSy relaxation: no constraint (set '" << this->ConstraintMaskArrayName
                                                            << "' and constraint vectors, or add singular elements).");
    return 0;
  }
  this->UpdateProgress(0.2);

  tensorscope::RelaxationOptions opt;
  opt.N = n;
  switch (this->Solver)
  {
    case LDLT:
      opt.Solver = tensorscope::RelaxationSolver::LDLT;
      break;
    case BICGSTAB:
      opt.Solver = tensorscope::RelaxationSolver::BiCGSTAB;
      break;
    case CONJUGATE_GRADIENT:
      opt.Solver = tensorscope::RelaxationSolver::ConjugateGradient;
      break;
    case MULTIGRID:
      opt.Solver = tensorscope::RelaxationSolver::Multigrid;
      break;
    default:
      opt.Solver = tensorscope::RelaxationSolver::Automatic;
  }
  opt.Weights = this->Weights == MEAN_VALUE ? tensorscope::RelaxationWeights::MeanValue : tensorscope::RelaxationWeights::Cotangent;
  opt.Tolerance = this->Tolerance;
  tensorscope::RoSyRelaxation relax(mesh, frames, opt);
  tensorscope::RoSyField result;
  problem = relax.Solve(cons, result, this->LocalRelaxation ? &region : nullptr,
    this->LocalRelaxation ? &initial : nullptr);
  if (!problem.empty())
  {
    vtkErrorMacro("N-RoSy relaxation: " << problem << ".");
    return 0;
  }
  this->UpdateProgress(0.9);
  output->ShallowCopy(input);
  output->GetPointData()->AddArray(tensorscope::FieldToArray(frames, result, this->OutputArrayName, this->NormalizeOutput));
  output->GetPointData()->SetActiveVectors(this->OutputArrayName.c_str());
  tensorscope::SetRoSyOrder(output, n);
  return 1;
}
