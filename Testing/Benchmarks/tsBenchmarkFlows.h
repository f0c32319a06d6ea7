/**
 * @file tsBenchmarkFlows.h
 * @brief The benchmarks' input: the rate of strain of the Sullivan vortex
 * (flow 0) or the tornado (flow 1) at n^3, computed once per flow and size.
 */
#ifndef tsBenchmarkFlows_h
#define tsBenchmarkFlows_h

#include "vtkDataSet.h"
#include "vtkNew.h"
#include "vtkRateOfStrainTensor.h"
#include "vtkSmartPointer.h"
#include "vtkSullivanVortexSource.h"
#include "vtkTornadoSource.h"

#include <map>
#include <utility>

namespace tsbench
{

/// The rate of strain ("RateOfStrain") of flow @p flow (0 Sullivan, 1 tornado) at n^3.
inline vtkDataSet* FlowStrain(int flow, int n)
{
  static std::map<std::pair<int, int>, vtkSmartPointer<vtkDataSet>> cache;
  auto& entry = cache[{ flow, n }];
  if (!entry)
  {
    vtkSmartPointer<vtkAnalyticFlowSource> source;
    if (flow == 0)
    {
      source = vtkSmartPointer<vtkSullivanVortexSource>::New();
    }
    else
    {
      source = vtkSmartPointer<vtkTornadoSource>::New();
    }
    source->SetDimensions(n, n, n);
    vtkNew<vtkRateOfStrainTensor> strain;
    strain->SetInputConnection(source->GetOutputPort());
    strain->Update();
    entry = vtk::TakeSmartPointer(strain->GetOutput()->NewInstance());
    entry->ShallowCopy(strain->GetOutput());
  }
  return entry;
}

} // namespace tsbench

#endif
