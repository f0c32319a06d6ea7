#include "vtkCurvatureTensor.h"

#include "tsCurvatureTensor.h"
#include "tsNRoSyDesignOutput.h"
#include "tsNRoSyInput.h"
#include "tsNRoSyRelaxation.h"

#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkCurvatureTensor);

//------------------------------------------------------------------------------
void vtkCurvatureTensor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PlanarThreshold: " << this->PlanarThreshold << "\n";
  os << indent << "TensorSmoothing: " << this->TensorSmoothing << "\n";
  os << indent << "OutputRoSyOrder: " << this->OutputRoSyOrder << "\n";
  os << indent << "SmoothRoSyField: " << this->SmoothRoSyField << "\n";
  os << indent << "SmoothingWeight: " << this->SmoothingWeight << "\n";
}

//------------------------------------------------------------------------------
int vtkCurvatureTensor::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkCurvatureTensor::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (this->OutputRoSyOrder != 0 && this->OutputRoSyOrder != 2 && this->OutputRoSyOrder != 4)
  {
    vtkErrorMacro("Curvature tensor: OutputRoSyOrder must be 0, 2 or 4, not " << this->OutputRoSyOrder << ".");
    return 0;
  }
  tensorscope::TriangleMesh mesh;
  const std::string problem = tensorscope::MeshFromPolyData(input, mesh);
  if (!problem.empty())
  {
    vtkErrorMacro("Curvature tensor: " << problem << ".");
    return 0;
  }
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  const std::vector<tensorscope::CurvatureAtVertex> curv = tensorscope::ComputeCurvature(mesh, frames, this->TensorSmoothing);
  this->UpdateProgress(0.5);
  double bounds[6];
  input->GetBounds(bounds);
  const double diag =
    std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) + (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double delta = this->PlanarThreshold > 0.0 ? this->PlanarThreshold : 0.1 / std::max(diag, 1e-300);

  const vtkIdType np = input->GetNumberOfPoints();
  auto make = [np](const char* name, int comps) {
    vtkSmartPointer<vtkDoubleArray> a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name);
    a->SetNumberOfComponents(comps);
    a->SetNumberOfTuples(np);
    return a;
  };
  auto tensor = make("CurvatureTensor", 9);
  auto principal = make("PrincipalCurvatures", 2);
  auto emax = make("MaximumDirection", 3);
  auto emin = make("MinimumDirection", 3);
  auto mean = make("MeanCurvature", 1);
  auto gauss = make("GaussCurvature", 1);
  auto rho = make("Rho", 1);
  auto phi = make("Phi", 1);
  auto theta = make("Theta", 1);
  vtkNew<vtkIntArray> cls;
  cls->SetName("SurfaceClass");
  cls->SetNumberOfTuples(np);
  for (vtkIdType v = 0; v < np; ++v)
  {
    const auto& c = curv[v];
    tensor->SetTuple(v, c.Tensor.data()); // symmetric: storage order irrelevant
    principal->SetTuple2(v, c.Kappa1, c.Kappa2);
    emax->SetTuple3(v, c.E1.x(), c.E1.y(), c.E1.z());
    emin->SetTuple3(v, c.E2.x(), c.E2.y(), c.E2.z());
    mean->SetValue(v, c.MeanCurvature);
    gauss->SetValue(v, c.GaussCurvature);
    rho->SetValue(v, c.Rho);
    phi->SetValue(v, c.Phi);
    theta->SetValue(v, c.Theta);
    cls->SetValue(v, c.Area > 0.0 ? static_cast<int>(tensorscope::ClassifyCurvature(c.Rho, c.Phi, delta)) : 0);
  }
  output->ShallowCopy(input);
  vtkPointData* opd = output->GetPointData();
  for (vtkDataArray* a : { static_cast<vtkDataArray*>(tensor), static_cast<vtkDataArray*>(principal),
         static_cast<vtkDataArray*>(emax), static_cast<vtkDataArray*>(emin), static_cast<vtkDataArray*>(mean),
         static_cast<vtkDataArray*>(gauss), static_cast<vtkDataArray*>(rho), static_cast<vtkDataArray*>(phi),
         static_cast<vtkDataArray*>(theta), static_cast<vtkDataArray*>(cls.Get()) })
  {
    opd->AddArray(a);
  }
  opd->SetActiveScalars("Rho");
  if (this->OutputRoSyOrder != 0)
  {
    const int n = this->OutputRoSyOrder;
    tensorscope::RoSyField field;
    field.N = n;
    for (const auto& c : curv)
    {
      field.W.push_back(tensorscope::PrincipalRepresentation(c, n, false));
    }
    if (this->SmoothRoSyField)
    {
      double maxAniso = 0.0;
      for (const auto& c : curv)
      {
        maxAniso = std::max(maxAniso, c.Kappa1 - c.Kappa2);
      }
      std::vector<tensorscope::RelaxationConstraint> cons;
      for (vtkIdType v = 0; v < np; ++v)
      {
        // Umbilic / flat vertices keep a small weight (1e-3) so that the
        // solve stays anchored on a sphere.
        const double a = maxAniso > 0.0 ? (curv[v].Kappa1 - curv[v].Kappa2) / maxAniso : 0.0;
        if (curv[v].Area > 0.0)
        {
          cons.push_back({ static_cast<int>(v), field.W[v], this->SmoothingWeight * std::max(a, 1e-3) });
        }
      }
      tensorscope::RelaxationOptions opt;
      opt.N = n;
      tensorscope::RoSyRelaxation relax(mesh, frames, opt);
      tensorscope::RoSyField smooth;
      const std::string err = cons.empty() ? std::string("the surface has no anisotropic vertex")
                                           : relax.Solve(cons, smooth);
      if (!err.empty())
      {
        vtkErrorMacro("Curvature tensor: smoothing the principal field: " << err << ".");
        output->Initialize();
        return 0;
      }
      field = smooth;
    }
    opd->AddArray(tensorscope::FieldToArray(frames, field, "RoSyField", true));
    opd->SetActiveVectors("RoSyField");
    tensorscope::SetRoSyOrder(output, n);
  }
  return 1;
}
