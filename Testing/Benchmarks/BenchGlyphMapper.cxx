// GPU tensor glyphs (issue #5): time to the first rendered frame and memory
// of vtkTracelessGlyphMapper against vtkTracelessSuperquadricGlyphs +
// vtkPolyDataMapper (the same glyphs as CPU geometry), 10^5 glyphs at
// 16 x 8 and 10^6 glyphs at 8 x 4, on the same random tensors in the same
// run. Needs an X server (xvfb-run -a build/bin/BenchGlyphMapper); under
// Mesa llvmpipe the "GPU" is the CPU, so the frame times measure software
// rasterisation.
#include "vtkTracelessGlyphMapper.h"
#include "vtkTracelessSuperquadricGlyphs.h"

#include "vtkActor.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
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

std::map<std::pair<vtkIdType, int>, std::pair<double, double>> Gpu, Cpu;

void Report(vtkIdType n, int res)
{
  const auto key = std::make_pair(n, res);
  if (Gpu.count(key) && Cpu.count(key))
  {
    const auto g = Gpu[key], c = Cpu[key];
    std::printf("glyphs %lld res %dx%d: first frame mapper %.3f s, filter + vtkPolyDataMapper "
                "%.3f s (%.1fx); memory mapper %.1f MiB, filter geometry %.1f MiB (%.0fx less)\n",
      static_cast<long long>(n), res, res / 2, g.first, c.first, c.first / g.first,
      g.second / 1048576.0, c.second / 1048576.0, c.second / g.second);
  }
}

double FirstFrame(vtkActor* actor)
{
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(800, 600);
  window->AddRenderer(renderer);
  const double start = vtkTimerLog::GetUniversalTime();
  window->Render(); // updates the pipeline, uploads and draws
  window->WaitForCompletion();
  const double seconds = vtkTimerLog::GetUniversalTime() - start;
  window->Finalize();
  return seconds;
}

void GlyphMapper(benchmark::State& state)
{
  const vtkIdType n = state.range(0);
  const int res = static_cast<int>(state.range(1));
  vtkPolyData* input = RandomTensorPoints(n);
  double seconds = 0.0, bytes = 0.0, build = 0.0;
  for (auto _ : state)
  {
    vtkNew<vtkTracelessGlyphMapper> mapper;
    mapper->SetInputData(input);
    mapper->GetGlyphSettings()->SetThetaResolution(res);
    mapper->GetGlyphSettings()->SetPhiResolution(res / 2);
    mapper->GetGlyphSettings()->SetScaleFactor(0.5);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    seconds = FirstFrame(actor);
    bytes = double(mapper->GetGPUMemorySize());
    build = mapper->GetBuildTime();
  }
  state.counters["build_s"] = build;
  state.counters["MiB"] = bytes / 1048576.0;
  Gpu[{ n, res }] = { seconds, bytes };
  Report(n, res);
}

void FilterAndPolyDataMapper(benchmark::State& state)
{
  const vtkIdType n = state.range(0);
  const int res = static_cast<int>(state.range(1));
  vtkPolyData* input = RandomTensorPoints(n);
  double seconds = 0.0, bytes = 0.0;
  for (auto _ : state)
  {
    const double start = vtkTimerLog::GetUniversalTime();
    vtkNew<vtkTracelessSuperquadricGlyphs> glyphs;
    glyphs->SetInputData(input);
    glyphs->SetThetaResolution(res);
    glyphs->SetPhiResolution(res / 2);
    glyphs->SetScaleFactor(0.5);
    glyphs->CopyInvariantsOff(); // geometry, normals and colors only
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(glyphs->GetOutputPort());
    mapper->SetColorModeToDirectScalars();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    FirstFrame(actor); // includes the filter's execution
    seconds = vtkTimerLog::GetUniversalTime() - start;
    bytes = 1024.0 * double(glyphs->GetOutput()->GetActualMemorySize());
  }
  state.counters["MiB"] = bytes / 1048576.0;
  Cpu[{ n, res }] = { seconds, bytes };
  Report(n, res);
}
} // namespace

BENCHMARK(GlyphMapper)
  ->ArgNames({ "glyphs", "res" })
  ->Args({ 100000, 16 })
  ->Args({ 1000000, 8 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(1);
BENCHMARK(FilterAndPolyDataMapper)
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
