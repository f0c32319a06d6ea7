// vtkDegenerateCurves on the Sullivan vortex and the tornado at 64^3 and
// 128^3 (image data, tetrahedralized implicitly: 6 tetrahedra per voxel),
// 1 and 2 threads (issue #3). Prints time, tetrahedra per second, the
// fraction of tetrahedra culled and the number of curves.
//   BenchDegenerateCurves [--benchmark_filter=...]
#include "vtkDataArray.h"
#include "vtkDegenerateCurves.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRateOfStrainTensor.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkSullivanVortexSource.h"
#include "vtkTornadoSource.h"

#include "tsBenchmarkFlows.h"

#include <benchmark/benchmark.h>

#include <map>
#include <utility>

namespace
{
double Field(vtkPolyData* curves, const char* name)
{
  vtkDataArray* a = curves->GetFieldData()->GetArray(name);
  return a ? a->GetComponent(0, 0) : 0.0;
}

void DegenerateCurves(benchmark::State& state)
{
  const int flow = static_cast<int>(state.range(0));
  const int n = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  vtkDataSet* input = tsbench::FlowStrain(flow, n);
  vtkSMPTools::Initialize(threads);
  vtkSmartPointer<vtkPolyData> curves;
  for (auto _ : state)
  {
    vtkNew<vtkDegenerateCurves> filter;
    filter->SetInputData(input);
    filter->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RateOfStrain");
    filter->Update();
    curves = filter->GetOutput();
  }
  const double tets = Field(curves, "Tetrahedra");
  state.SetLabel(flow == 0 ? "sullivan" : "tornado");
  state.counters["tets/s"] = benchmark::Counter(tets, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["tets"] = tets;
  state.counters["culled"] = tets > 0 ? Field(curves, "CulledTetrahedra") / tets : 0.0;
  state.counters["curves"] = double(curves->GetNumberOfCells());
  state.counters["threads"] = threads;
}
}

BENCHMARK(DegenerateCurves)
  ->ArgNames({ "flow", "n", "threads" })
  ->ArgsProduct({ { 0, 1 }, { 64, 128 }, { 1, 2 } })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(1);

int main(int argc, char** argv)
{
  vtkSMPTools::SetBackend("STDThread"); // Debian's default backend is Sequential
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
