// N-RoSy singularity extraction and separatrix tracing (issue #7) on the
// bunny (../shared/data/meshes/bunny.off) midpoint-subdivided 4 times
// (6966 x 4^4 = 1.78 million triangles), a 4-RoSy projected from a smooth 3D
// vector field; 1 and 2 threads. Skips when the mesh is absent. Prints the
// time of the whole filter (mesh checks, edge map, frames, indices,
// locations), the time of each core stage (SingularityStages: counters in
// ms), the singularity and separatrix counts, and the load average of the
// machine (1 minute) when each benchmark ran.
//   BenchNRoSy [--benchmark_filter=...]
#include "tsNRoSyInput.h"
#include "tsTriangleMesh.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNRoSyBasisField.h"
#include "vtkNRoSySeparatrices.h"
#include "vtkNRoSySingularities.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
double LoadAverage()
{
  double load[1] = { -1.0 };
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

double Seconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

vtkPolyData* Bunny()
{
  static vtkSmartPointer<vtkPolyData> field;
  static bool tried = false;
  if (tried)
    return field;
  tried = true;
  const char* data = std::getenv("TENSORSCOPE_DATA");
  const std::string path = std::string(data ? data : "../shared/data") + "/meshes/bunny.off";
  std::string error;
  auto bunny = tensorscope::ReadSurfaceMesh(path, error);
  if (!bunny)
    return nullptr;
  tensorscope::TriangleMesh mesh;
  if (!tensorscope::MeshFromPolyData(bunny, mesh).empty())
    return nullptr;
  for (int l = 0; l < 4; ++l)
    tensorscope::SubdivideMidpoint(mesh);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.NumberOfPoints());
  vtkNew<vtkDoubleArray> v;
  v->SetName("V");
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(mesh.NumberOfPoints());
  double lo = 1e300, hi = -1e300;
  for (const auto& p : mesh.Points)
  {
    lo = std::min(lo, p.minCoeff());
    hi = std::max(hi, p.maxCoeff());
  }
  const double s = 12.0 / (hi - lo);
  for (int i = 0; i < mesh.NumberOfPoints(); ++i)
  {
    const auto& p = mesh.Points[i];
    points->SetPoint(i, p.data());
    v->SetTuple3(i, std::sin(s * p.y()) + 0.3 * s * p.z(), std::cos(1.3 * s * p.z()), std::sin(0.7 * s * p.x()));
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : mesh.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  poly->SetPoints(points);
  poly->SetPolys(polys);
  poly->GetPointData()->AddArray(v);
  vtkNew<vtkNRoSyBasisField> proj;
  proj->SetInputData(poly);
  proj->SetModeToProject();
  proj->SetOrder(4);
  proj->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "V");
  proj->Update();
  field = vtkPolyData::SafeDownCast(proj->GetOutput());
  return field;
}

void Singularities(benchmark::State& state)
{
  vtkPolyData* field = Bunny();
  if (!field)
  {
    state.SkipWithError("bunny.off not found (TENSORSCOPE_DATA)");
    return;
  }
  const int threads = static_cast<int>(state.range(0));
  vtkSMPTools::Initialize(threads);
  vtkIdType count = 0;
  for (auto _ : state)
  {
    vtkNew<vtkNRoSySingularities> f;
    f->SetInputData(field);
    f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
    f->Update();
    count = f->GetOutput()->GetNumberOfPoints();
  }
  state.counters["triangles"] = static_cast<double>(field->GetNumberOfPolys());
  state.counters["singularities"] = static_cast<double>(count);
  state.counters["threads"] = threads;
  state.counters["load"] = LoadAverage();
}

/// A new field on the same surface, same filter: the filter reuses its
/// prepared mesh (edge map, normals, frames).
void SingularitiesNewField(benchmark::State& state)
{
  vtkPolyData* field = Bunny();
  if (!field)
  {
    state.SkipWithError("bunny.off not found (TENSORSCOPE_DATA)");
    return;
  }
  const int threads = static_cast<int>(state.range(0));
  vtkSMPTools::Initialize(threads);
  vtkNew<vtkNRoSySingularities> f;
  f->SetInputData(field);
  f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  f->Update(); // prepares the mesh
  vtkDataArray* a = field->GetPointData()->GetArray("RoSyField");
  vtkIdType count = 0;
  for (auto _ : state)
  {
    a->Modified(); // a "new" field
    f->Update();
    count = f->GetOutput()->GetNumberOfPoints();
  }
  state.counters["singularities"] = static_cast<double>(count);
  state.counters["threads"] = threads;
  state.counters["load"] = LoadAverage();
}

/// The index computation alone (the field changes, the mesh stays): mesh,
/// edge map, normals, frames and transport prepared once.
void SingularitiesOnPreparedMesh(benchmark::State& state)
{
  vtkPolyData* field = Bunny();
  if (!field)
  {
    state.SkipWithError("bunny.off not found (TENSORSCOPE_DATA)");
    return;
  }
  static tensorscope::NRoSyInput in;
  if (in.Mesh.NumberOfTriangles() == 0)
  {
    tensorscope::MeshFromPolyData(field, in.Mesh);
    in.Frames.Build(in.Mesh, tensorscope::SMPFor());
    vtkDataArray* a = field->GetPointData()->GetArray("RoSyField");
    std::vector<Eigen::Vector3d> m(in.Mesh.NumberOfPoints());
    for (int i = 0; i < in.Mesh.NumberOfPoints(); ++i)
      a->GetTuple(i, m[i].data());
    in.Field.FromMembers(in.Frames, m, 4);
  }
  const int threads = static_cast<int>(state.range(0));
  vtkSMPTools::Initialize(threads);
  size_t count = 0;
  for (auto _ : state)
  {
    count = tensorscope::FindSingularitiesParallel(in).size();
  }
  state.counters["singularities"] = static_cast<double>(count);
  state.counters["threads"] = threads;
  state.counters["load"] = LoadAverage();
}

/// The core stages of the filter, each timed (wall clock, ms, mean over the
/// iterations): copying points and triangles (convert), the connectivity,
/// checks and normals (mesh), frames and transport angles (frames), the
/// representation vectors (field), indices and locations (singularities).
void SingularityStages(benchmark::State& state)
{
  vtkPolyData* field = Bunny();
  if (!field)
  {
    state.SkipWithError("bunny.off not found (TENSORSCOPE_DATA)");
    return;
  }
  const int threads = static_cast<int>(state.range(0));
  vtkSMPTools::Initialize(threads);
  vtkDataArray* a = field->GetPointData()->GetArray("RoSyField");
  std::vector<Eigen::Vector3d> members(field->GetNumberOfPoints());
  for (vtkIdType i = 0; i < field->GetNumberOfPoints(); ++i)
    a->GetTuple(i, members[i].data());
  double convert = 0, build = 0, frames = 0, rep = 0, find = 0;
  size_t count = 0;
  int iterations = 0;
  for (auto _ : state)
  {
    tensorscope::NRoSyInput in;
    const double t0 = Seconds();
    tensorscope::TrianglesFromPolyData(field, in.Mesh);
    const double t1 = Seconds();
    in.Mesh.Build(1e-12, tensorscope::SMPFor());
    const double t2 = Seconds();
    in.Frames.Build(in.Mesh, tensorscope::SMPFor());
    const double t3 = Seconds();
    in.Field.FromMembers(in.Frames, members, 4, tensorscope::SMPFor());
    const double t4 = Seconds();
    count = tensorscope::FindSingularitiesParallel(in).size();
    const double t5 = Seconds();
    convert += t1 - t0;
    build += t2 - t1;
    frames += t3 - t2;
    rep += t4 - t3;
    find += t5 - t4;
    ++iterations;
  }
  const double ms = 1000.0 / std::max(1, iterations);
  state.counters["convert_ms"] = convert * ms;
  state.counters["mesh_ms"] = build * ms;
  state.counters["frames_ms"] = frames * ms;
  state.counters["field_ms"] = rep * ms;
  state.counters["singularities_ms"] = find * ms;
  state.counters["singularities"] = static_cast<double>(count);
  state.counters["threads"] = threads;
  state.counters["load"] = LoadAverage();
}

void Separatrices(benchmark::State& state)
{
  vtkPolyData* field = Bunny();
  if (!field)
  {
    state.SkipWithError("bunny.off not found (TENSORSCOPE_DATA)");
    return;
  }
  const int threads = static_cast<int>(state.range(0));
  vtkSMPTools::Initialize(threads);
  vtkIdType count = 0, points = 0;
  for (auto _ : state)
  {
    vtkNew<vtkNRoSySeparatrices> f;
    f->SetInputData(field);
    f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
    f->SetMaximumLength(0.2);
    f->SetStepLength(1.0);
    f->Update();
    count = f->GetOutput()->GetNumberOfLines();
    points = f->GetOutput()->GetNumberOfPoints();
  }
  state.counters["separatrices"] = static_cast<double>(count);
  state.counters["points"] = static_cast<double>(points);
  state.counters["threads"] = threads;
  state.counters["load"] = LoadAverage();
}
/// Separatrices of a new field on the same surface, same filter (the
/// prepared mesh is reused): the tracing and the singularities alone.
void SeparatricesNewField(benchmark::State& state)
{
  vtkPolyData* field = Bunny();
  if (!field)
  {
    state.SkipWithError("bunny.off not found (TENSORSCOPE_DATA)");
    return;
  }
  const int threads = static_cast<int>(state.range(0));
  vtkSMPTools::Initialize(threads);
  vtkNew<vtkNRoSySeparatrices> f;
  f->SetInputData(field);
  f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  f->SetMaximumLength(0.2);
  f->SetStepLength(1.0);
  f->Update(); // prepares the mesh
  vtkDataArray* a = field->GetPointData()->GetArray("RoSyField");
  vtkIdType count = 0, points = 0;
  for (auto _ : state)
  {
    a->Modified();
    f->Update();
    count = f->GetOutput()->GetNumberOfLines();
    points = f->GetOutput()->GetNumberOfPoints();
  }
  state.counters["separatrices"] = static_cast<double>(count);
  state.counters["points"] = static_cast<double>(points);
  state.counters["threads"] = threads;
  state.counters["load"] = LoadAverage();
}
} // namespace

BENCHMARK(SingularityStages)->ArgNames({ "threads" })->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(Singularities)->ArgNames({ "threads" })->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(SingularitiesNewField)->ArgNames({ "threads" })->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK(SingularitiesOnPreparedMesh)->ArgNames({ "threads" })->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK(Separatrices)->ArgNames({ "threads" })->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(SeparatricesNewField)->ArgNames({ "threads" })->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

int main(int argc, char** argv)
{
  vtkSMPTools::SetBackend("STDThread"); // Debian's default backend is Sequential
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
