// Downstream use of TensorScope: ABC flow -> rate of strain -> invariants.
#include "vtkABCFlowSource.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRateOfStrainTensor.h"
#include "vtkTensorInvariants.h"

#include <cmath>
#include <iostream>

int main()
{
  vtkNew<vtkABCFlowSource> abc;
  abc->SetDimensions(16, 16, 16);
  vtkNew<vtkRateOfStrainTensor> strain;
  strain->SetInputConnection(abc->GetOutputPort());
  vtkNew<vtkTensorInvariants> invariants;
  invariants->SetInputConnection(strain->GetOutputPort());
  invariants->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RateOfStrain");
  invariants->Update();
  vtkDataArray* trace = invariants->GetOutput()->GetPointData()->GetArray("Trace");
  if (!trace)
  {
    std::cerr << "no Trace array\n";
    return 1;
  }
  double range[2];
  trace->GetRange(range);
  const bool zero = std::abs(range[0]) < 1e-12 && std::abs(range[1]) < 1e-12;
  std::cout << (zero ? "trace of S = 0" : "trace of S != 0") << " on "
            << trace->GetNumberOfTuples() << " points\n";
  return zero ? 0 : 1;
}
