// Benchmarks of N-RoSy field design (thesis 3.3): relaxation (eq. 3.15-3.16)
// on the bunny of ../shared/data/meshes midpoint-subdivided to 5.6e4, 2.2e5
// and 8.9e5 vertices (midpoint levels bracketing 1e5 and nearest 1e6:
// 3485 -> 13.9k -> 55.7k -> 223k -> 891k vertices) and the fandisk
// subdivided twice (116k vertices, the nearest to 1e5), with the LDLT
// (CHOLMOD's supernodal Cholesky where TensorScope is built with
// SuiteSparse, else Eigen's SimplicialLDLT, also timed on its own),
// BiCGSTAB, CG and multigrid-preconditioned CG (tsSmoothedAggregation.h:
// set-up in factor_ms, iterations in solve_ms, levels) solvers; the
// wall-clock time of each stage (counters in ms: setup, assembly, analysis,
// factorization, solution) of the first solve and of a second solve with
// other constraint values (LDLT reuses its symbolic analysis, Multigrid its
// hierarchy); the load average; one pair-cancellation edit. CHOLMOD's BLAS
// may use both cores (OPENBLAS_NUM_THREADS=1 for one); Eigen's solvers are
// sequential.
// Also the applications of 3.5 (tsNRoSyStrokes.h): hatching of the
// principal cross field and remeshing lines of a relaxed 4-RoSy, on the
// bunny at 3.5e3 and 5.6e4 vertices.
// Run by hand: TENSORSCOPE_DATA=/path/to/data build/bin/BenchNRoSyDesign
// (without the data the bunny is replaced by an icosphere of similar size).
#include "tsCurvatureTensor.h"
#include "tsNRoSyRelaxation.h"
#include "tsNRoSySingularities.h"
#include "tsNRoSyStrokes.h"
#include "tsNRoSyTopologyEdit.h"
#include "tsProceduralMeshes.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace
{

double LoadAverage()
{
  double load[1] = { -1.0 };
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

tensorscope::TriangleMesh Bunny(int levels, const char* name = "bunny.off")
{
  tensorscope::TriangleMesh m;
  const char* data = std::getenv("TENSORSCOPE_DATA");
  std::ifstream in(std::string(data ? data : "") + "/meshes/" + name);
  std::string head;
  int nv = 0, nf = 0, ne = 0;
  if (data && in >> head >> nv >> nf >> ne)
  {
    for (int i = 0; i < nv; ++i)
    {
      double x, y, z;
      in >> x >> y >> z;
      m.Points.emplace_back(x, y, z);
    }
    for (int i = 0; i < nf; ++i)
    {
      int k, a, b, c;
      in >> k >> a >> b >> c;
      m.Triangles.push_back({ a, b, c });
    }
  }
  else
  {
    m = tensorscope::MakeSphere(4, 1.0);
  }
  for (int l = 0; l < levels; ++l)
  {
    tensorscope::SubdivideMidpoint(m);
  }
  m.Build();
  return m;
}

struct Cached
{
  tensorscope::TriangleMesh Mesh;
  tensorscope::RoSyConnection Frames;
};

Cached& Get(int levels, int mesh)
{
  static std::map<int, std::unique_ptr<Cached>> cache;
  auto& c = cache[10 * mesh + levels];
  if (!c)
  {
    c = std::make_unique<Cached>();
    c->Mesh = Bunny(levels, mesh == 1 ? "fandisk.off" : "bunny.off");
    c->Frames.Build(c->Mesh);
  }
  return *c;
}

std::vector<tensorscope::RelaxationConstraint> SomeConstraints(const tensorscope::TriangleMesh& m, int n)
{
  std::vector<tensorscope::RelaxationConstraint> cons;
  for (int i = 0; i < 10; ++i)
  {
    cons.push_back({ static_cast<int>((static_cast<long>(i) * 7919 * 104729) % m.NumberOfPoints()),
      std::polar(1.0, n * 0.37 * i), 0.0 });
  }
  return cons;
}

void BM_Relaxation(benchmark::State& state)
{
  Cached& c = Get(static_cast<int>(state.range(0)), static_cast<int>(state.range(2)));
  tensorscope::RelaxationOptions opt;
  opt.N = 4;
  const int solver = static_cast<int>(state.range(1));
  opt.Solver = (solver == 0 || solver == 3) ? tensorscope::RelaxationSolver::LDLT
    : (solver == 1 ? tensorscope::RelaxationSolver::BiCGSTAB
                   : (solver == 4 ? tensorscope::RelaxationSolver::Multigrid
                                  : tensorscope::RelaxationSolver::ConjugateGradient));
  opt.UseCholmod = solver != 3;
  opt.Tolerance = 1e-8;
  auto cons = SomeConstraints(c.Mesh, 4);
  tensorscope::RoSyField field;
  tensorscope::RelaxationTimings first, second;
  int levels = 0, secondIterations = 0;
  for (auto _ : state)
  {
    tensorscope::RoSyRelaxation relax(c.Mesh, c.Frames, opt);
    std::string err = relax.Solve(cons, field);
    first = relax.LastTimings();
    state.counters["iterations"] = relax.Iterations();
    // A second solve, other values at the same vertices.
    for (auto& k : cons)
      k.Value *= std::polar(1.0, 0.5);
    if (err.empty())
      err = relax.Solve(cons, field);
    second = relax.LastTimings();
    secondIterations = relax.Iterations();
    levels = relax.MultigridHierarchy() ? relax.MultigridHierarchy()->NumberOfLevels() : 0;
    if (!err.empty())
    {
      state.SkipWithError(err.c_str());
      break;
    }
    benchmark::DoNotOptimize(field.W.data());
  }
  auto ms = [](double s) { return 1000.0 * s; };
  state.counters["setup_ms"] = ms(first.Setup);
  state.counters["assembly_ms"] = ms(first.Assembly);
  state.counters["analysis_ms"] = ms(first.Analysis);
  state.counters["factor_ms"] = ms(first.Factorization);
  state.counters["solve_ms"] = ms(first.Solution);
  state.counters["first_ms"] =
    ms(first.Setup + first.Assembly + first.Analysis + first.Factorization + first.Solution);
  state.counters["second_ms"] =
    ms(second.Setup + second.Assembly + second.Analysis + second.Factorization + second.Solution);
  state.counters["vertices"] = c.Mesh.NumberOfPoints();
  state.counters["load"] = LoadAverage();
  state.counters["cholmod"] = (solver == 0 && tensorscope::HasCholmod()) ? 1 : 0;
  state.counters["second_iterations"] = secondIterations;
  state.counters["second_factor_ms"] = ms(second.Factorization);
  state.counters["levels"] = levels; // multigrid
}
// (the time column: weights + first solve + second solve)
BENCHMARK(BM_Relaxation)
  // solver 0 LDLT (CHOLMOD's supernodal Cholesky where built with it), 1
  // BiCGSTAB, 2 CG, 3 LDLT with Eigen's SimplicialLDLT (the fallback), 4
  // Multigrid (CG with a smoothed-aggregation V-cycle)
  ->ArgNames({ "subdiv", "solver", "fandisk" })
  ->Args({ 2, 0, 0 })
  ->Args({ 2, 3, 0 })
  ->Args({ 2, 2, 0 })
  ->Args({ 2, 0, 1 })
  ->Args({ 2, 3, 1 })
  ->Args({ 2, 2, 1 })
  ->Args({ 3, 0, 0 })
  ->Args({ 3, 3, 0 })
  ->Args({ 3, 1, 0 })
  ->Args({ 3, 2, 0 })
  ->Args({ 4, 0, 0 })
  ->Args({ 4, 2, 0 })
  ->Args({ 2, 4, 0 })
  ->Args({ 2, 4, 1 })
  ->Args({ 3, 4, 0 })
  ->Args({ 4, 4, 0 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(1);

// One cancellation edit on an icosphere of 4.1e4 / 1.6e5 vertices (subdivision
// 6 / 7): a +1/4 and a -1/4 singular element designed 0.1 apart near the north
// pole, a direction at the south pole, relaxed; the pair is cancelled. (On
// the bunny the relaxed fields' pairs sit in clusters of singularities; see
// README.)
void BM_Cancellation(benchmark::State& state)
{
  static std::map<int, std::unique_ptr<Cached>> spheres;
  auto& cs = spheres[static_cast<int>(state.range(0))];
  if (!cs)
  {
    cs = std::make_unique<Cached>();
    cs->Mesh = tensorscope::MakeSphere(static_cast<int>(state.range(0)), 1.0);
    cs->Mesh.Build();
    cs->Frames.Build(cs->Mesh);
  }
  Cached& c = *cs;
  tensorscope::RelaxationOptions opt;
  opt.N = 4;
  tensorscope::RoSyRelaxation relax(c.Mesh, c.Frames, opt);
  const int a = tensorscope::NearestTriangle(c.Mesh, Eigen::Vector3d(0, 0, 1));
  const int b = tensorscope::NearestTriangle(c.Mesh, Eigen::Vector3d(0.1, 0, 1).normalized());
  auto cons = tensorscope::SingularElementConstraints(c.Mesh, c.Frames, a, 1, 4);
  const auto minus = tensorscope::SingularElementConstraints(c.Mesh, c.Frames, b, -1, 4);
  cons.insert(cons.end(), minus.begin(), minus.end());
  cons.push_back({ c.Mesh.Triangles[tensorscope::NearestTriangle(c.Mesh, Eigen::Vector3d(0, 0, -1))][0], { 1.0, 0.0 }, 0.0 });
  tensorscope::RoSyField designed;
  relax.Solve(cons, designed);
  // range(1): the allowed regions (tensorscope::EditRegion bits; 3 =
  // Conley, then rings: the default; 2 = rings only).
  tensorscope::TopologyEditOptions eopt;
  eopt.Region = static_cast<int>(state.range(1));
  tensorscope::RoSyTopologyEditor editor(c.Mesh, c.Frames, eopt);
  for (auto _ : state)
  {
    state.PauseTiming();
    tensorscope::RoSyField field = designed;
    state.ResumeTiming();
    const auto res = editor.CancelPair(field, a, b);
    if (!res.Success)
    {
      state.SkipWithError(res.Message.c_str());
      break;
    }
    state.counters["region_triangles"] = res.RegionTriangles;
    state.counters["free_vertices"] = res.FreeVertices;
    state.counters["region_used"] = res.RegionUsed; // 1 Conley, 2 rings
  }
  state.counters["vertices"] = c.Mesh.NumberOfPoints();
  state.counters["load"] = LoadAverage();
}
BENCHMARK(BM_Cancellation)
  ->ArgNames({ "sphere_level", "region" })
  ->Args({ 6, tensorscope::EditRegion::Conley | tensorscope::EditRegion::Rings })
  ->Args({ 6, tensorscope::EditRegion::Rings })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(3);

double Diagonal(const tensorscope::TriangleMesh& m)
{
  Eigen::AlignedBox3d box;
  for (const auto& p : m.Points)
    box.extend(p);
  return box.diagonal().norm();
}

void BM_Hatching(benchmark::State& state)
{
  Cached& c = Get(static_cast<int>(state.range(0)), 0);
  tensorscope::RoSyField field;
  field.N = 4;
  for (const auto& k : tensorscope::ComputeCurvature(c.Mesh, c.Frames))
    field.W.push_back(tensorscope::PrincipalRepresentation(k, 4, false));
  const double d = Diagonal(c.Mesh);
  tensorscope::RoSyHatchingOptions o;
  o.LightDirection = Eigen::Vector3d(1.0, -0.6, 1.2);
  o.MinimumSeparation = 0.005 * d;
  o.MaximumSeparation = 0.02 * d;
  o.Placement.Line.StepLength = 0.25 * c.Mesh.MeanEdgeLength();
  o.Placement.Line.MaximumLength = d;
  for (auto _ : state)
  {
    const auto res = tensorscope::HatchStrokes(c.Mesh, c.Frames, field, o);
    state.counters["strokes"] = static_cast<double>(res.Strokes.size());
  }
  state.counters["vertices"] = c.Mesh.NumberOfPoints();
}
BENCHMARK(BM_Hatching)->ArgName("levels")->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_RemeshingLines(benchmark::State& state)
{
  Cached& c = Get(static_cast<int>(state.range(0)), 0);
  tensorscope::RelaxationOptions ro;
  ro.N = 4;
  tensorscope::RoSyRelaxation relax(c.Mesh, c.Frames, ro);
  tensorscope::RoSyField field;
  relax.Solve(SomeConstraints(c.Mesh, 4), field);
  tensorscope::RoSyRemeshingOptions o;
  o.Separation = 0.02 * Diagonal(c.Mesh);
  o.Placement.Line.StepLength = 0.25 * c.Mesh.MeanEdgeLength();
  o.Placement.Line.MaximumSteps = 20000;
  for (auto _ : state)
  {
    const auto res = tensorscope::RemeshingLines(c.Mesh, c.Frames, field, o);
    state.counters["lines"] = static_cast<double>(res.Lines.size());
    state.counters["singularities"] = static_cast<double>(res.Singularities.size());
  }
  state.counters["vertices"] = c.Mesh.NumberOfPoints();
}
BENCHMARK(BM_RemeshingLines)->ArgName("levels")->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1);

} // namespace

BENCHMARK_MAIN();
