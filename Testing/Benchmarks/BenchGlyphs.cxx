// Tensor glyphs (issue #5): vtkTracelessSuperquadricGlyphs against VTK's
// vtkTensorGlyph with a vtkSuperquadricSource of the same theta / phi
// resolution, on the same 10^5 and 10^6 random tensors at random points, in
// the same run. Prints the time to generate, the output's memory (bytes of
// geometry and point data) and the ratios.
//   BenchGlyphs [--benchmark_filter=...]
#include "vtkTracelessSuperquadricGlyphs.h"

#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkSuperquadricSource.h"
#include "vtkTensorGlyph.h"
#include "vtkTimerLog.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <random>
#include <utility>

#include "tsBenchmarkTensors.h"

namespace
{
using tsbench::RandomTensorPoints;

/// Seconds and output KiB of the last run of each method, per (n, resolution).
std::map<std::pair<vtkIdType, int>, std::pair<double, double>> Ours, Theirs;

void Report(vtkIdType n, int res)
{
  const auto key = std::make_pair(n, res);
  if (Ours.count(key) && Theirs.count(key))
  {
    const auto o = Ours[key], t = Theirs[key];
    std::printf("glyphs %lld res %dx%d: vtkTracelessSuperquadricGlyphs %.3f s %.0f MiB, "
                "vtkTensorGlyph+vtkSuperquadricSource %.3f s %.0f MiB: %.1fx faster, %.2fx memory\n",
      static_cast<long long>(n), res, res / 2, o.first, o.second / 1024.0, t.first,
      t.second / 1024.0, t.first / o.first, o.second / t.second);
  }
}

void TracelessGlyphs(benchmark::State& state)
{
  const vtkIdType n = state.range(0);
  const int res = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  vtkPolyData* input = RandomTensorPoints(n);
  vtkSMPTools::Initialize(threads);
  double seconds = 0.0, kib = 0.0, points = 0.0;
  for (auto _ : state)
  {
    vtkNew<vtkTracelessSuperquadricGlyphs> glyphs;
    glyphs->SetInputData(input);
    glyphs->SetThetaResolution(res);
    glyphs->SetPhiResolution(res / 2);
    glyphs->SetScaleFactor(0.5);
    const double start = vtkTimerLog::GetUniversalTime();
    glyphs->Update();
    seconds = vtkTimerLog::GetUniversalTime() - start;
    kib = double(glyphs->GetOutput()->GetActualMemorySize());
    points = double(glyphs->GetOutput()->GetNumberOfPoints());
  }
  state.counters["glyphs/s"] =
    benchmark::Counter(double(n), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["points"] = points;
  state.counters["MiB"] = kib / 1024.0;
  state.counters["threads"] = threads;
  if (threads == 2)
  {
    Ours[{ n, res }] = { seconds, kib };
    Report(n, res);
  }
}

void VTKTensorGlyph(benchmark::State& state)
{
  const vtkIdType n = state.range(0);
  const int res = static_cast<int>(state.range(1));
  vtkPolyData* input = RandomTensorPoints(n);
  double seconds = 0.0, kib = 0.0, points = 0.0;
  for (auto _ : state)
  {
    vtkNew<vtkSuperquadricSource> source;
    source->SetThetaResolution(res);
    source->SetPhiResolution(res / 2);
    source->SetThetaRoundness(0.3);
    source->SetPhiRoundness(0.3);
    vtkNew<vtkTensorGlyph> glyphs;
    glyphs->SetInputData(input);
    glyphs->SetSourceConnection(source->GetOutputPort());
    glyphs->SetScaleFactor(0.5);
    const double start = vtkTimerLog::GetUniversalTime();
    glyphs->Update();
    seconds = vtkTimerLog::GetUniversalTime() - start;
    kib = double(glyphs->GetOutput()->GetActualMemorySize());
    points = double(glyphs->GetOutput()->GetNumberOfPoints());
  }
  state.counters["glyphs/s"] =
    benchmark::Counter(double(n), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["points"] = points;
  state.counters["MiB"] = kib / 1024.0;
  Theirs[{ n, res }] = { seconds, kib };
  Report(n, res);
}
} // namespace

// 10^5 glyphs at 16 x 8 and 10^6 glyphs at 8 x 4 (memory: 10^6 glyphs of
// 16 x 8 would need ~9 GB for our output plus ~14 GB for vtkTensorGlyph's).
BENCHMARK(TracelessGlyphs)
  ->ArgNames({ "glyphs", "res", "threads" })
  ->Args({ 100000, 16, 1 })
  ->Args({ 100000, 16, 2 })
  ->Args({ 1000000, 8, 1 })
  ->Args({ 1000000, 8, 2 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(1);
BENCHMARK(VTKTensorGlyph)
  ->ArgNames({ "glyphs", "res" })
  ->Args({ 100000, 16 })
  ->Args({ 1000000, 8 })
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
