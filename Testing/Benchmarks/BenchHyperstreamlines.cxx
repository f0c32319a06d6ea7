// vtkHyperstreamlines on the rate of strain of the 128^3 tornado (issue #6):
// 10^4 seeds (uniformly random in the box, fixed sequence), major lines in
// both directions, 1 and 2 threads, closed-orbit detection on (the default)
// and off. Prints time, lines per second, the total number of line points
// and the lines closed (closed orbits) or stopped on a limit cycle.
//   BenchHyperstreamlines [--benchmark_filter=...]
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkHyperstreamlines.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRateOfStrainTensor.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTornadoSource.h"

#include "tsBenchmarkFlows.h"

#include <benchmark/benchmark.h>

namespace
{
vtkSmartPointer<vtkPolyData> Seeds(vtkDataSet* field, int count)
{
  double b[6];
  field->GetBounds(b);
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(1);
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(count);
  for (int i = 0; i < count; ++i)
  {
    double x[3];
    for (int a = 0; a < 3; ++a)
    {
      x[a] = random->GetRangeValue(b[2 * a], b[2 * a + 1]);
      random->Next();
    }
    points->SetPoint(i, x);
  }
  auto seeds = vtkSmartPointer<vtkPolyData>::New();
  seeds->SetPoints(points);
  return seeds;
}

void Hyperstreamlines(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  const int count = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  const bool orbits = state.range(3) != 0;
  vtkDataSet* input = tsbench::FlowStrain(1, n);
  auto seeds = Seeds(input, count);
  vtkSMPTools::Initialize(threads);
  vtkSmartPointer<vtkPolyData> lines;
  for (auto _ : state)
  {
    vtkNew<vtkHyperstreamlines> filter;
    filter->SetInputData(input);
    filter->SetSourceData(seeds);
    filter->SetSeedingModeToSource();
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RateOfStrain");
    filter->SetMaximumNumberOfSteps(1000);
    filter->SetDetectClosedOrbits(orbits);
    filter->Update();
    lines = filter->GetOutput();
  }
  state.SetLabel("tornado major");
  state.counters["lines/s"] = benchmark::Counter(
    double(lines->GetNumberOfCells()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["lines"] = double(lines->GetNumberOfCells());
  state.counters["points"] = double(lines->GetNumberOfPoints());
  state.counters["threads"] = threads;
  double closed = 0.0, cycles = 0.0;
  vtkDataArray* isClosed = lines->GetCellData()->GetArray("Closed");
  vtkDataArray* back = lines->GetCellData()->GetArray("StopReasonBackward");
  vtkDataArray* fwd = lines->GetCellData()->GetArray("StopReasonForward");
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    closed += isClosed->GetComponent(c, 0);
    cycles += back->GetComponent(c, 0) == vtkHyperstreamlines::LIMIT_CYCLE ||
      fwd->GetComponent(c, 0) == vtkHyperstreamlines::LIMIT_CYCLE;
  }
  state.counters["closed"] = closed;
  state.counters["limit cycles"] = cycles;
}
}

BENCHMARK(Hyperstreamlines)
  ->ArgNames({ "n", "seeds", "threads", "orbits" })
  ->ArgsProduct({ { 128 }, { 10000 }, { 1, 2 }, { 1, 0 } })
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
