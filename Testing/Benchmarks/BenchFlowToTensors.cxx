// Rate of strain + tensor invariants on Crawfis' tornado at 128^3 (issue #2),
// with 1 and 2 threads. Prints points per second for each stage and for both.
// The rate of strain at the native scale and at SmoothingWidth 2 (the local
// quadratic fit), both with the noise estimate (the default).
// Also the Gaussian smoothing of the 9-component rate of strain at
// StandardDeviation 1 and 2 (vtkTensorSmoothing).
//   BenchFlowToTensors [--benchmark_filter=...] [--dims=N]
#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkRateOfStrainTensor.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTensorInvariants.h"
#include "vtkTensorSmoothing.h"
#include "vtkTornadoSource.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
int Dims = 128;

vtkImageData* Tornado()
{
  static vtkSmartPointer<vtkImageData> data;
  if (!data)
  {
    vtkNew<vtkTornadoSource> source;
    source->SetDimensions(Dims, Dims, Dims);
    source->Update();
    data = vtkSmartPointer<vtkImageData>::New();
    data->ShallowCopy(source->GetOutput());
  }
  return data;
}

void Report(benchmark::State& state, vtkIdType points)
{
  state.SetItemsProcessed(state.iterations() * points);
  state.counters["points/s"] =
    benchmark::Counter(double(points), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["threads"] = double(state.range(0));
}

void RateOfStrain(benchmark::State& state)
{
  vtkSMPTools::Initialize(static_cast<int>(state.range(0)));
  vtkImageData* input = Tornado();
  for (auto _ : state)
  {
    vtkNew<vtkRateOfStrainTensor> strain;
    strain->SetInputData(input);
    strain->SetSmoothingWidth(double(state.range(1)));
    strain->Update();
    benchmark::DoNotOptimize(strain->GetOutput());
  }
  Report(state, input->GetNumberOfPoints());
  state.counters["width"] = double(state.range(1));
}

void Invariants(benchmark::State& state)
{
  vtkSMPTools::Initialize(static_cast<int>(state.range(0)));
  vtkNew<vtkRateOfStrainTensor> strain;
  strain->SetInputData(Tornado());
  strain->Update();
  vtkSmartPointer<vtkDataSet> tensors = strain->GetOutput();
  for (auto _ : state)
  {
    vtkNew<vtkTensorInvariants> invariants;
    invariants->SetInputData(tensors);
    invariants->Update();
    benchmark::DoNotOptimize(invariants->GetOutput());
  }
  Report(state, tensors->GetNumberOfPoints());
}

void RateOfStrainAndInvariants(benchmark::State& state)
{
  vtkSMPTools::Initialize(static_cast<int>(state.range(0)));
  vtkImageData* input = Tornado();
  for (auto _ : state)
  {
    vtkNew<vtkRateOfStrainTensor> strain;
    strain->SetInputData(input);
    vtkNew<vtkTensorInvariants> invariants;
    invariants->SetInputConnection(strain->GetOutputPort());
    invariants->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RateOfStrain");
    invariants->Update();
    benchmark::DoNotOptimize(invariants->GetOutput());
  }
  Report(state, input->GetNumberOfPoints());
}

void Smoothing(benchmark::State& state)
{
  vtkSMPTools::Initialize(static_cast<int>(state.range(0)));
  vtkNew<vtkRateOfStrainTensor> strain;
  strain->SetInputData(Tornado());
  strain->Update();
  vtkSmartPointer<vtkDataSet> tensors = strain->GetOutput();
  for (auto _ : state)
  {
    vtkNew<vtkTensorSmoothing> smooth;
    smooth->SetInputData(tensors);
    smooth->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RateOfStrain");
    smooth->SetStandardDeviation(static_cast<double>(state.range(1)));
    smooth->Update();
    benchmark::DoNotOptimize(smooth->GetOutput());
  }
  Report(state, tensors->GetNumberOfPoints());
  state.counters["sigma"] = double(state.range(1));
}
}

BENCHMARK(RateOfStrain)->Args({ 1, 0 })->Args({ 2, 0 })->Args({ 1, 2 })->Args({ 2, 2 })->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(Invariants)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(RateOfStrainAndInvariants)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(Smoothing)->Args({ 1, 1 })->Args({ 2, 1 })->Args({ 1, 2 })->Args({ 2, 2 })
  ->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv)
{
  for (int i = 1; i < argc; ++i)
  {
    if (std::strncmp(argv[i], "--dims=", 7) == 0)
    {
      Dims = std::atoi(argv[i] + 7);
    }
  }
  vtkSMPTools::SetBackend("STDThread"); // Debian's default backend is Sequential
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
