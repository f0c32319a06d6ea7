// N-RoSy singularity extraction and separatrix tracing (issue #7) on the
// bunny (../shared/data/meshes/bunny.off) midpoint-subdivided 4 times
// (6966 x 4^4 = 1.78 million triangles), a 4-RoSy projected from a smooth 3D
// vector field; 1 and 2 threads. Skips when the mesh is absent. Prints the
// time of the whole filter (mesh checks, edge map, frames, indices,
// locations), the singularity and separatrix counts.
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

#include <cmath>
#include <cstdlib>
#include <string>

namespace
{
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
}
} // namespace

BENCHMARK(Singularities)->ArgNames({ "threads" })->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(SingularitiesNewField)->ArgNames({ "threads" })->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK(SingularitiesOnPreparedMesh)->ArgNames({ "threads" })->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK(Separatrices)->ArgNames({ "threads" })->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

int main(int argc, char** argv)
{
  vtkSMPTools::SetBackend("STDThread"); // Debian's default backend is Sequential
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
