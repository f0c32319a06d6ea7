// N-RoSy LIC on surfaces on the GPU (issue #9, thesis 4.1.3, 4.2, Table 4.1):
// milliseconds per 512^2 frame of vtkNRoSySurfaceLICMapper, our method
// (2M GPU line integral convolutions of member fields, blending, contrast
// correction) against its naive mode (one fragment pass branching to the
// closest of N members at every step), N = 2, 3, 4, 6, on tori of 12.5K, 50K
// and 200K triangles (tsProceduralMeshes.h), same field, kernel 20 px, step
// 0.5 px, in the same run. The camera turns by 5 degrees each frame; the
// first frame (shader compilation, upload) is not timed. Needs an X server
// (xvfb-run -a build/bin/BenchNRoSySurfaceLIC); under Mesa llvmpipe the
// "GPU" is the CPU, so the figures measure software rendering.
#include "vtkNRoSySurfaceLICMapper.h"

#include "tsProceduralMeshes.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

namespace
{
namespace ts = tensorscope;

// Torus of 2 nu nv triangles, nu = 2 nv; member: the tangent part of a fixed
// direction (singular at the extrema and saddles of the height along it).
vtkSmartPointer<vtkPolyData> Torus(int nv)
{
  ts::TriangleMesh mesh = ts::MakeTorus(2 * nv, nv);
  mesh.Build();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> member;
  member->SetName("member");
  member->SetNumberOfComponents(3);
  const Eigen::Vector3d d(0.35, 0.25, 1.0);
  for (int i = 0; i < mesh.NumberOfPoints(); ++i)
  {
    points->InsertNextPoint(mesh.Points[i].data());
    const Eigen::Vector3d& n = mesh.VertexNormals[i];
    const Eigen::Vector3d t = d - d.dot(n) * n;
    member->InsertNextTuple(t.data());
  }
  vtkNew<vtkCellArray> cells;
  for (const auto& t : mesh.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    cells->InsertNextCell(3, ids);
  }
  pd->SetPoints(points);
  pd->SetPolys(cells);
  pd->GetPointData()->AddArray(member);
  return pd;
}

vtkRenderWindow* Window()
{
  static vtkSmartPointer<vtkRenderWindow> window;
  if (!window)
  {
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(512, 512);
  }
  return window;
}

// ms per frame: [triangles][N][naive]
std::map<std::tuple<long, int, int>, double> Times;

void SurfaceLIC(benchmark::State& state)
{
  const int nv = static_cast<int>(state.range(0));
  const int n = static_cast<int>(state.range(1));
  const bool naive = state.range(2) != 0;
  static std::map<int, vtkSmartPointer<vtkPolyData>> meshes;
  if (!meshes.count(nv))
  {
    meshes[nv] = Torus(nv);
  }
  vtkPolyData* mesh = meshes[nv];
  vtkNew<vtkNRoSySurfaceLICMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "member");
  mapper->SetOrder(n);
  mapper->SetNaiveLIC(naive);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkRenderWindow* window = Window();
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(35.0);
  renderer->GetActiveCamera()->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();
  window->Render(); // first frame: shaders, upload
  window->WaitForCompletion();
  const int frames = 3;
  double seconds = 0.0;
  for (auto _ : state)
  {
    const double start = vtkTimerLog::GetUniversalTime();
    for (int f = 0; f < frames; ++f)
    {
      renderer->GetActiveCamera()->Azimuth(5.0);
      window->Render();
    }
    window->WaitForCompletion();
    seconds = (vtkTimerLog::GetUniversalTime() - start) / frames;
  }
  if (!mapper->GetLastRenderPainted())
  {
    state.SkipWithError("the mapper painted nothing");
  }
  window->RemoveRenderer(renderer);
  const long triangles = static_cast<long>(mesh->GetNumberOfPolys());
  state.counters["triangles"] = double(triangles);
  state.counters["ms_per_frame"] = 1000.0 * seconds;
  Times[std::make_tuple(triangles, n, naive ? 1 : 0)] = 1000.0 * seconds;
}

void Args(benchmark::internal::Benchmark* b)
{
  for (int nv : { 56, 112, 224 })
  {
    for (int n : { 2, 3, 4, 6 })
    {
      for (int naive : { 0, 1 })
      {
        b->Args({ nv, n, naive });
      }
    }
  }
}
} // namespace

BENCHMARK(SurfaceLIC)
  ->ArgNames({ "nv", "N", "naive" })
  ->Apply(Args)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(1);

int main(int argc, char** argv)
{
  vtkSMPTools::SetBackend("STDThread"); // Debian's default backend is Sequential
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("\n512^2, kernel 20 px, step 0.5 px; ms per frame (3 frames after a warm-up)\n");
  std::printf("| triangles | N | ours (2M LICs) | naive | naive / ours |\n|---|---|---|---|---|\n");
  for (const auto& kv : Times)
  {
    if (std::get<2>(kv.first) != 0)
    {
      continue;
    }
    const auto naiveKey = std::make_tuple(std::get<0>(kv.first), std::get<1>(kv.first), 1);
    if (!Times.count(naiveKey))
    {
      continue;
    }
    const double ours = kv.second, naive = Times[naiveKey];
    std::printf("| %ld | %d | %.1f | %.1f | %.2f |\n", std::get<0>(kv.first), std::get<1>(kv.first), ours, naive,
      naive / ours);
  }
  return 0;
}
