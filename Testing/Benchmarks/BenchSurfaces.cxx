// vtkNeutralSurface and vtkTracelessSurface on the rate of strain of the
// Sullivan vortex and of the tornado at 64^3 and 128^3 (image data; the
// neutral surface on 6 implicit tetrahedra per voxel), 1 and 2 threads
// (issue #4); mode 0 the defaults (the adaptive A-patch subdivision from the
// cells, adaptive refinement), mode 1 lattice level 2 without refinement (the
// default before adaptive refinement), mode 2 plain marching tetrahedra, mode
// 3 the defaults without the adaptive A-patch subdivision, mode 4 the
// previous defaults (lattice level 1, refinement depth 3). Prints time,
// triangles and, for the neutral surface, the
// fraction of tetrahedra culled. The traceless surface of these
// incompressible flows is empty by design (the filter detects a traceless
// field); it is timed on a compressible variant, the rate of strain plus
// x/L times the identity.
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

#include <benchmark/benchmark.h>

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
  // (base level 1, refinement depth 3).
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
}

BENCHMARK(NeutralSurface)
  ->ArgNames({ "flow", "n", "threads", "mode" })
  ->ArgsProduct({ { 0, 1 }, { 64, 128 }, { 1, 2 }, { 0, 1, 2, 3, 4 } })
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
