#include "vtkTensorInvariants.h"

#include "tsFilterSupport.h"
#include "tsTensorInvariants.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkTensorInvariants);

//------------------------------------------------------------------------------
vtkTensorInvariants::vtkTensorInvariants()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
    vtkDataSetAttributes::TENSORS);
}

//------------------------------------------------------------------------------
void vtkTensorInvariants::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ComputeEigenvectors: " << this->ComputeEigenvectors << "\n";
  os << indent << "ComputeLuneCoordinates: " << this->ComputeLuneCoordinates << "\n";
  os << indent << "NeutralTolerance: " << this->NeutralTolerance << "\n";
}

namespace
{
vtkSmartPointer<vtkDoubleArray> NewArray(const char* name, int components, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(n);
  return a;
}
}

//------------------------------------------------------------------------------
int vtkTensorInvariants::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkDataSet* output = vtkDataSet::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Input and output must be vtkDataSets.");
    return 0;
  }

  const int allowed[] = { 9, 6, 0 };
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  std::string name;
  vtkDataArray* tensors = tensorscope::ResolveInputArray(this, 0,
    this->GetInputArrayToProcess(0, inputVector, association), input, allowed, association, name);
  std::string problem = tensorscope::CheckNotEmpty(input);
  if (problem.empty())
  {
    problem =
      tensorscope::CheckArray(tensors, name, tensorscope::AssociationName(association), allowed);
  }
  if (problem.empty())
  {
    problem = tensorscope::CheckNotAllMissing(tensors, name);
  }
  if (!problem.empty())
  {
    vtkErrorMacro("Tensor invariants: " << problem << ".");
    return 0;
  }

  const vtkIdType n = tensors->GetNumberOfTuples();
  const int nc = tensors->GetNumberOfComponents();
  auto eigenvalues = NewArray("Eigenvalues", 3, n);
  auto major = NewArray("MajorEigenvector", 3, this->ComputeEigenvectors ? n : 0);
  auto medium = NewArray("MediumEigenvector", 3, this->ComputeEigenvectors ? n : 0);
  auto minor = NewArray("MinorEigenvector", 3, this->ComputeEigenvectors ? n : 0);
  auto trace = NewArray("Trace", 1, n);
  auto magnitude = NewArray("Magnitude", 1, n);
  auto deviatorMagnitude = NewArray("DeviatorMagnitude", 1, n);
  auto mode = NewArray("Mode", 1, n);
  auto rho = NewArray("LuneRho", 1, this->ComputeLuneCoordinates ? n : 0);
  auto theta = NewArray("LuneTheta", 1, this->ComputeLuneCoordinates ? n : 0);
  auto phi = NewArray("LunePhi", 1, this->ComputeLuneCoordinates ? n : 0);
  auto lpAngle = NewArray("LPTypeAngle", 1, n);
  auto discriminant = NewArray("Discriminant", 1, n);
  auto determinant = NewArray("DeviatorDeterminant", 1, n);
  vtkNew<vtkIntArray> tensorClass;
  tensorClass->SetName("TensorClass");
  tensorClass->SetNumberOfTuples(n);

  const bool doVectors = this->ComputeEigenvectors;
  const bool doLune = this->ComputeLuneCoordinates;
  const double tolerance = this->NeutralTolerance;
  // Work in chunks so that progress and abort are checked between them.
  const vtkIdType chunk = std::max<vtkIdType>(n / 20, 4096);
  for (vtkIdType start = 0; start < n; start += chunk)
  {
    const vtkIdType stop = std::min(n, start + chunk);
    vtkSMPTools::For(start, stop, [&](vtkIdType begin, vtkIdType end) {
      double c[9];
      for (vtkIdType i = begin; i < end; ++i)
      {
        tensors->GetTuple(i, c);
        const tensorscope::Matrix3 t = tensorscope::TensorFromComponents(c, nc);
        if (!t.allFinite())
        {
          // A missing value: NaN invariants, class -1.
          const double nan = std::numeric_limits<double>::quiet_NaN();
          std::fill_n(eigenvalues->GetPointer(3 * i), 3, nan);
          if (doVectors)
          {
            std::fill_n(major->GetPointer(3 * i), 3, nan);
            std::fill_n(medium->GetPointer(3 * i), 3, nan);
            std::fill_n(minor->GetPointer(3 * i), 3, nan);
          }
          for (vtkDoubleArray* a : { trace.Get(), magnitude.Get(), deviatorMagnitude.Get(),
                 mode.Get(), lpAngle.Get(), discriminant.Get(), determinant.Get() })
          {
            a->SetValue(i, nan);
          }
          if (doLune)
          {
            rho->SetValue(i, nan);
            theta->SetValue(i, nan);
            phi->SetValue(i, nan);
          }
          tensorClass->SetValue(i, -1);
          continue;
        }
        const tensorscope::TensorInvariants inv = tensorscope::ComputeInvariants(t, tolerance);
        std::copy_n(inv.Eigen.Values.data(), 3, eigenvalues->GetPointer(3 * i));
        if (doVectors)
        {
          std::copy_n(inv.Eigen.Vectors.col(0).data(), 3, major->GetPointer(3 * i));
          std::copy_n(inv.Eigen.Vectors.col(1).data(), 3, medium->GetPointer(3 * i));
          std::copy_n(inv.Eigen.Vectors.col(2).data(), 3, minor->GetPointer(3 * i));
        }
        trace->SetValue(i, inv.Trace);
        magnitude->SetValue(i, inv.Magnitude);
        deviatorMagnitude->SetValue(i, inv.DeviatorMagnitude);
        mode->SetValue(i, inv.Mode);
        if (doLune)
        {
          rho->SetValue(i, inv.LuneRho);
          theta->SetValue(i, inv.LuneTheta);
          phi->SetValue(i, inv.LunePhi);
        }
        lpAngle->SetValue(i, inv.LPTypeAngle);
        discriminant->SetValue(i, inv.Discriminant);
        determinant->SetValue(i, inv.DeviatorDeterminant);
        tensorClass->SetValue(i, static_cast<int>(inv.Class));
      }
    });
    this->UpdateProgress(static_cast<double>(stop) / n);
    if (this->CheckAbort())
    {
      return 1; // aborted: leave the output empty rather than half filled
    }
  }

  output->ShallowCopy(input);
  vtkDataSetAttributes* out = association == vtkDataObject::FIELD_ASSOCIATION_CELLS
    ? static_cast<vtkDataSetAttributes*>(output->GetCellData())
    : static_cast<vtkDataSetAttributes*>(output->GetPointData());
  out->AddArray(eigenvalues);
  if (doVectors)
  {
    out->AddArray(major);
    out->AddArray(medium);
    out->AddArray(minor);
  }
  for (vtkDataArray* a : { trace.Get(), magnitude.Get(), deviatorMagnitude.Get(), mode.Get() })
  {
    out->AddArray(a);
  }
  if (doLune)
  {
    out->AddArray(rho);
    out->AddArray(theta);
    out->AddArray(phi);
  }
  out->AddArray(lpAngle);
  out->AddArray(discriminant);
  out->AddArray(determinant);
  out->AddArray(tensorClass);
  return 1;
}
