// vtkNeutralSurface and vtkTracelessSurface on the rate of strain of the
// Sullivan vortex and of the tornado at 64^3 and 128^3 (image data; the
// neutral surface on 6 implicit tetrahedra per voxel), 1 and 2 threads
// (issue #4); mode 0 the defaults (the adaptive A-patch subdivision from the
// cells, adaptive refinement), mode 1 lattice level 2 without refinement (the
// default before adaptive refinement), mode 2 plain marching tetrahedra, mode
// 3 the defaults without the adaptive A-patch subdivision, mode 4 the
// previous defaults (lattice level 1, refinement depth 3), mode 5 the
// defaults with NoiseFloor 0 (no noise features), mode 6 that without the
// triangle budget too (the surface before the noise features). Prints time,
// triangles and, for the neutral surface, the
// fraction of tetrahedra culled. The traceless surface of these
// incompressible flows is empty by design (the filter detects a traceless
// field); it is timed on a compressible variant, the rate of strain plus
// x/L times the identity.
// NoisyNeutralSurface: the Sullivan vortex at 56^3 (about 10^6 tetrahedra)
// with white noise of 1% of its largest speed in each velocity component,
// its rate of strain and the neutral surface: mode 0 the defaults (noise
// floor estimated, triangle budget 6), mode 1 the noise features off
// (NoiseFloor 0, no budget: refinement and subdivision on the noise), mode 2
// the budget alone (NoiseFloor 0). Prints time, triangles, crossed
// tetrahedra, the noise floor and the noise-limited and uncertified counts.
//   BenchSurfaces [--benchmark_filter=...]
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNeutralSurface.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRateOfStrainTensor.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkSullivanVortexSource.h"
#include "vtkTornadoSource.h"
#include "vtkTracelessSurface.h"

#include "tsBenchmarkFlows.h"
#include "tsNoiseFloor.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace
{
/// The rate of strain of a flow at n^3 (computed once per flow and size),
/// with a second tensor "Compressible" = RateOfStrain + (x - x_c)/L * max||S|| I.
vtkDataSet* Strain(int flow, int n)
{
  static std::map<std::pair<int, int>, vtkSmartPointer<vtkDataSet>> cache;
  auto& entry = cache[{ flow, n }];
  if (!entry)
  {
    vtkDataSet* strain = tsbench::FlowStrain(flow, n);
    entry = vtk::TakeSmartPointer(strain->NewInstance());
    entry->ShallowCopy(strain);
    vtkDataArray* s = entry->GetPointData()->GetArray("RateOfStrain");
    double range[2];
    s->GetRange(range, -1);
    double b[6];
    entry->GetBounds(b);
    vtkNew<vtkDoubleArray> c;
    c->SetName("Compressible");
    c->SetNumberOfComponents(9);
    c->SetNumberOfTuples(s->GetNumberOfTuples());
    for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
    {
      double t[9], p[3];
      s->GetTuple(i, t);
      entry->GetPoint(i, p);
      const double iso = 0.2 * range[1] * (2.0 * (p[0] - b[0]) / (b[1] - b[0]) - 1.0);
      t[0] += iso;
      t[4] += iso;
      t[8] += iso;
      c->SetTuple(i, t);
    }
    entry->GetPointData()->AddArray(c);
  }
  return entry;
}

double Field(vtkPolyData* out, const char* name)
{
  vtkDataArray* a = out->GetFieldData()->GetArray(name);
  return a ? a->GetComponent(0, 0) : 0.0;
}

void NeutralSurface(benchmark::State& state)
{
  const int flow = static_cast<int>(state.range(0));
  const int n = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  // 0: the defaults (adaptive A-patch subdivision from level 0 up to level
  // 2, adaptive refinement); 1: level 2 without refinement (the default
  // before refinement); 2: plain marching tetrahedra; 3: the defaults without
  // the adaptive subdivision (level 0 everywhere); 4: the previous defaults
  // (base level 1, refinement depth 3); 5: NoiseFloor 0; 6: NoiseFloor 0 and
  // no triangle budget.
  const int mode = static_cast<int>(state.range(3));
  vtkDataSet* input = Strain(flow, n);
  vtkSMPTools::Initialize(threads);
  vtkSmartPointer<vtkPolyData> out;
  for (auto _ : state)
  {
    vtkNew<vtkNeutralSurface> filter;
    if (mode == 1)
    {
      filter->SetSubdivisionLevel(2);
      filter->SetMaximumSubdivisionLevel(2);
      filter->SetMaximumRefinementDepth(0);
    }
    else if (mode == 2)
    {
      filter->SetSubdivisionLevel(0);
      filter->SetMaximumSubdivisionLevel(0);
      filter->SetMaximumRefinementDepth(0);
    }
    else if (mode == 3)
    {
      filter->SetMaximumSubdivisionLevel(filter->GetSubdivisionLevel());
    }
    else if (mode == 4)
    {
      filter->SetSubdivisionLevel(1);
      filter->SetMaximumRefinementDepth(3);
    }
    else if (mode == 5)
    {
      filter->SetNoiseFloor(0.0);
    }
    else if (mode == 6)
    {
      filter->SetNoiseFloor(0.0);
      filter->SetMaximumTrianglesPerTetrahedron(0);
    }
    filter->SetInputData(input);
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RateOfStrain");
    filter->Update();
    out = filter->GetOutput();
  }
  const double tets = Field(out, "Tetrahedra");
  state.SetLabel(flow == 0 ? "sullivan" : "tornado");
  state.counters["triangles"] = double(out->GetNumberOfCells());
  state.counters["tets"] = tets;
  state.counters["culled"] = tets > 0 ? Field(out, "CulledTetrahedra") / tets : 0.0;
  state.counters["adaptive"] = Field(out, "AdaptiveTetrahedra");
  state.counters["uncertified"] = Field(out, "UncertifiedTetrahedra");
  state.counters["raised"] = Field(out, "RaisedTetrahedra");
  state.counters["threads"] = threads;
}

void TracelessSurface(benchmark::State& state)
{
  const int flow = static_cast<int>(state.range(0));
  const int n = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  vtkDataSet* input = Strain(flow, n);
  vtkSMPTools::Initialize(threads);
  vtkSmartPointer<vtkPolyData> out;
  for (auto _ : state)
  {
    vtkNew<vtkTracelessSurface> filter;
    filter->SetInputData(input);
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Compressible");
    filter->Update();
    out = filter->GetOutput();
  }
  state.SetLabel(flow == 0 ? "sullivan+x" : "tornado+x");
  state.counters["triangles"] = double(out->GetNumberOfCells());
  state.counters["threads"] = threads;
}

/// The rate of strain of the Sullivan vortex at n^3 whose velocity has white
/// noise of @p fraction of the largest speed in each component (computed once).
vtkDataSet* NoisyStrain(int n, double fraction)
{
  static std::map<std::pair<int, double>, vtkSmartPointer<vtkDataSet>> cache;
  auto& entry = cache[{ n, fraction }];
  if (!entry)
  {
    vtkNew<vtkSullivanVortexSource> vortex;
    vortex->SetDimensions(n, n, n);
    vortex->SetOutputPrecision(vtkAnalyticFlowSource::DOUBLE_PRECISION);
    vortex->Update();
    vtkNew<vtkImageData> noisy;
    noisy->DeepCopy(vortex->GetOutput());
    vtkDataArray* v = noisy->GetPointData()->GetArray("Velocity");
    double speed = 0.0;
    for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i)
    {
      const double* u = v->GetTuple3(i);
      speed = std::max(speed, std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]));
    }
    for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i)
    {
      double x[3], u[3];
      noisy->GetPoint(i, x);
      v->GetTuple(i, u);
      const std::uint64_t key = tensorscope::noise::PositionKey(x);
      for (int c = 0; c < 3; ++c)
      {
        u[c] += fraction * speed * tensorscope::noise::HashedNormal(key, c);
      }
      v->SetTuple(i, u);
    }
    vtkNew<vtkRateOfStrainTensor> strain;
    strain->SetInputData(noisy);
    strain->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
    strain->Update();
    entry = vtk::TakeSmartPointer(strain->GetOutput()->NewInstance());
    entry->ShallowCopy(strain->GetOutput());
  }
  return entry;
}

void NoisyNeutralSurface(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const int mode = static_cast<int>(state.range(2));
  vtkDataSet* input = NoisyStrain(n, 0.01);
  vtkSMPTools::Initialize(threads);
  vtkSmartPointer<vtkPolyData> out;
  for (auto _ : state)
  {
    vtkNew<vtkNeutralSurface> filter;
    if (mode >= 1)
    {
      filter->SetNoiseFloor(0.0);
    }
    if (mode == 1)
    {
      filter->SetMaximumTrianglesPerTetrahedron(0);
    }
    filter->SetInputData(input);
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RateOfStrain");
    filter->Update();
    out = filter->GetOutput();
  }
  state.SetLabel(mode == 0 ? "sullivan+1% noise, defaults"
      : mode == 1          ? "sullivan+1% noise, noise features off"
                           : "sullivan+1% noise, budget only");
  state.counters["triangles"] = double(out->GetNumberOfCells());
  state.counters["tets"] = Field(out, "Tetrahedra");
  state.counters["crossed"] = Field(out, "CrossedTetrahedra");
  state.counters["noise_floor"] = Field(out, "NoiseFloor");
  state.counters["noise_tets"] = Field(out, "NoiseTetrahedra");
  state.counters["noise_limited"] = Field(out, "NoiseLimitedTetrahedra");
  state.counters["uncertified"] = Field(out, "UncertifiedTetrahedra");
  state.counters["depth"] = Field(out, "RefinementDepthUsed");
  state.counters["threads"] = threads;
}
}

BENCHMARK(NoisyNeutralSurface)
  ->ArgNames({ "n", "threads", "mode" })
  ->ArgsProduct({ { 56 }, { 1, 2 }, { 0, 1, 2 } })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(1);

BENCHMARK(NeutralSurface)
  ->ArgNames({ "flow", "n", "threads", "mode" })
  ->ArgsProduct({ { 0, 1 }, { 64, 128 }, { 1, 2 }, { 0, 1, 2, 3, 4, 5, 6 } })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(1);

BENCHMARK(TracelessSurface)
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
