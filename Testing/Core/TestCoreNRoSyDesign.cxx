// Unit tests of the VTK-free N-RoSy design core (thesis 3.3-3.4):
// tsNRoSyRelaxation.h, tsCurvatureTensor.h, tsNRoSyTopologyEdit.h,
// tsNRoSyPeriodJumps.h, tsGeometryAwareNRoSy.h.
#include "tsCurvatureTensor.h"
#include "tsGeometryAwareNRoSy.h"
#include "tsNRoSy.h"
#include "tsNRoSyBasisField.h"
#include "tsNRoSyPeriodJumps.h"
#include "tsNRoSyRelaxation.h"
#include "tsNRoSySingularities.h"
#include "tsNRoSyTopologyEdit.h"
#include "tsProceduralMeshes.h"
#include "tsSmoothedAggregation.h"
#include "tsTriangleMesh.h"

#include "tsCoreTestScale.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <random>
#include <string>

namespace
{
using tensorscope::RoSyPi;

// Open cylinder about the z axis, radius r, height h, nu x nv vertices,
// quads split along alternating diagonals.
tensorscope::TriangleMesh MakeCylinder(int nu, int nv, double r, double h)
{
  tensorscope::TriangleMesh m;
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      // Rows offset by half a step: near-equilateral triangles.
      const double u = tensorscope::RoSyTwoPi * (i + 0.5 * (j % 2)) / nu;
      m.Points.emplace_back(r * std::cos(u), r * std::sin(u), h * j / (nv - 1));
    }
  }
  auto id = [&](int i, int j) { return j * nu + (i + nu) % nu; };
  for (int j = 0; j + 1 < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      if (j % 2 == 0)
      {
        m.Triangles.push_back({ id(i, j), id(i + 1, j), id(i, j + 1) });
        m.Triangles.push_back({ id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
      }
      else
      {
        m.Triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
        m.Triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      }
    }
  }
  return m;
}

tensorscope::TriangleMesh Built(tensorscope::TriangleMesh m)
{
  const std::string err = m.Build();
  EXPECT_EQ(err, "");
  return m;
}

int IndexSum(const std::vector<tensorscope::RoSySingularity>& s)
{
  int sum = 0;
  for (const auto& x : s)
  {
    sum += x.IndexNumerator;
  }
  return sum;
}

// --- relaxation -----------------------------------------------------------

TEST(NRoSyRelaxation, ConstantFieldOnPlaneStaysConstant)
{
  const tensorscope::TriangleMesh mesh = Built(tensorscope::MakePlane(16, 2.0));
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  for (int n : { 1, 2, 4, 6 })
  {
    for (auto solver : { tensorscope::RelaxationSolver::LDLT, tensorscope::RelaxationSolver::BiCGSTAB,
           tensorscope::RelaxationSolver::ConjugateGradient, tensorscope::RelaxationSolver::Multigrid })
    {
      tensorscope::RelaxationOptions opt;
      opt.N = n;
      opt.Solver = solver;
      tensorscope::RoSyRelaxation relax(mesh, frames, opt);
      const std::complex<double> c = std::polar(1.0, n * 0.3);
      std::vector<tensorscope::RelaxationConstraint> cons{ { 0, c, 0.0 }, { 100, c, 0.0 }, { 250, c, 1.0 } };
      tensorscope::RoSyField field;
      ASSERT_EQ(relax.Solve(cons, field), "");
      double maxDev = 0.0;
      for (const auto& w : field.W)
      {
        maxDev = std::max(maxDev, std::abs(w - c));
      }
      EXPECT_LT(maxDev, 1e-8) << "N=" << n;
      EXPECT_TRUE(tensorscope::FindSingularities(mesh, frames, field).empty());
    }
  }
}

TEST(NRoSyRelaxation, ConstraintsReproducedExactly)
{
  const tensorscope::TriangleMesh mesh = Built(tensorscope::MakeSphere(3, 1.0));
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> vert(0, mesh.NumberOfPoints() - 1);
  std::uniform_real_distribution<double> ang(-RoSyPi, RoSyPi);
  for (auto solver : { tensorscope::RelaxationSolver::LDLT, tensorscope::RelaxationSolver::BiCGSTAB,
         tensorscope::RelaxationSolver::ConjugateGradient, tensorscope::RelaxationSolver::Multigrid })
  {
    tensorscope::RelaxationOptions opt;
    opt.N = 4;
    opt.Solver = solver;
    tensorscope::RoSyRelaxation relax(mesh, frames, opt);
    std::vector<tensorscope::RelaxationConstraint> cons;
    for (int i = 0; i < 5; ++i)
    {
      cons.push_back({ vert(rng), std::polar(1.0 + i, ang(rng)), 0.0 });
    }
    tensorscope::RoSyField field;
    ASSERT_EQ(relax.Solve(cons, field), "");
    for (const auto& c : cons)
    {
      EXPECT_EQ(field.W[c.Vertex], c.Value);
    }
  }
}

TEST(NRoSyRelaxation, SphereSingularitiesSumToTwo)
{
  const tensorscope::TriangleMesh mesh = Built(tensorscope::MakeSphere(3, 1.0));
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  for (int n = 1; n <= 6; ++n)
  {
    tensorscope::RelaxationOptions opt;
    opt.N = n;
    tensorscope::RoSyRelaxation relax(mesh, frames, opt);
    std::vector<tensorscope::RelaxationConstraint> cons{ { 0, { 1.0, 0.0 }, 0.0 }, { 300, { 0.0, 1.0 }, 0.0 } };
    tensorscope::RoSyField field;
    ASSERT_EQ(relax.Solve(cons, field), "");
    const auto sing = tensorscope::FindSingularities(mesh, frames, field);
    EXPECT_FALSE(sing.empty());
    EXPECT_EQ(IndexSum(sing), 2 * n) << "N=" << n; // sum k/N = chi = 2
  }
}

TEST(NRoSyRelaxation, CholmodAndEigenFactorizationsAgree)
{
  // The direct solve gives the same field with CHOLMOD's supernodal LL^T and
  // with Eigen's SimplicialLDLT (up to rounding), hard and soft constraints,
  // and the second solve (reused analysis) too. Without CHOLMOD both are
  // SimplicialLDLT and the test checks the reuse alone.
  const tensorscope::TriangleMesh mesh = Built(tensorscope::MakeSphere(4, 1.0));
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  std::vector<tensorscope::RelaxationConstraint> cons{ { 0, { 1.0, 0.0 }, 0.0 },
    { 700, { 0.0, 1.0 }, 0.0 }, { 1500, { -0.6, 0.8 }, 0.5 } };
  tensorscope::RelaxationOptions opt;
  opt.N = 4;
  tensorscope::RelaxationOptions eigenOnly = opt;
  eigenOnly.UseCholmod = false;
  tensorscope::RoSyRelaxation a(mesh, frames, opt), b(mesh, frames, eigenOnly);
  for (int round = 0; round < 2; ++round)
  {
    tensorscope::RoSyField fa, fb;
    ASSERT_EQ(a.Solve(cons, fa), "");
    ASSERT_EQ(b.Solve(cons, fb), "");
    EXPECT_EQ(a.LastTimings().AnalysisReused, round == 1);
    double worst = 0.0, largest = 0.0;
    for (std::size_t v = 0; v < fa.W.size(); ++v)
    {
      worst = std::max(worst, std::abs(fa.W[v] - fb.W[v]));
      largest = std::max(largest, std::abs(fb.W[v]));
    }
    EXPECT_GT(largest, 0.5);
    EXPECT_LT(worst, 1e-10 * largest) << "round " << round;
    EXPECT_EQ(fa.W[0], cons[0].Value); // hard constraints exactly
    for (auto& k : cons)
    {
      k.Value *= std::polar(1.0, 0.7);
    }
  }
  // A free region without any constraint is singular: reported, not solved.
  tensorscope::RoSyField none;
  EXPECT_NE(a.Solve({}, none), "");
}

TEST(NRoSyRelaxation, SingularElementConstraintGivesItsIndex)
{
  const tensorscope::TriangleMesh mesh = Built(tensorscope::MakeSphere(3, 1.0));
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  for (int order : { 1, -1 })
  {
    tensorscope::RelaxationOptions opt;
    opt.N = 4;
    tensorscope::RoSyRelaxation relax(mesh, frames, opt);
    const int t = 123;
    auto cons = tensorscope::SingularElementConstraints(mesh, frames, t, order, 4, 0.2);
    tensorscope::RoSyField field;
    ASSERT_EQ(relax.Solve(cons, field), "");
    std::vector<int> index;
    const auto sing = tensorscope::FindSingularities(mesh, frames, field, &index);
    EXPECT_EQ(index[t], order);
    EXPECT_EQ(IndexSum(sing), 8);
  }
}

TEST(NRoSyRelaxation, LocalRelaxationKeepsOutsideBitForBit)
{
  const tensorscope::TriangleMesh mesh = Built(tensorscope::MakeSphere(3, 1.0));
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  tensorscope::RelaxationOptions opt;
  opt.N = 4;
  tensorscope::RoSyRelaxation relax(mesh, frames, opt);
  tensorscope::RoSyField initial;
  initial.N = 4;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ang(-RoSyPi, RoSyPi);
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    initial.W.push_back(std::polar(1.0, ang(rng)));
  }
  std::vector<char> mask(mesh.NumberOfPoints(), 0);
  int nfree = 0;
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (mesh.Points[v].z() > 0.5)
    {
      mask[v] = 1;
      ++nfree;
    }
  }
  ASSERT_GT(nfree, 10);
  tensorscope::RoSyField field;
  ASSERT_EQ(relax.Solve({}, field, &mask, &initial), "");
  int changed = 0;
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (!mask[v])
    {
      EXPECT_EQ(field.W[v], initial.W[v]);
    }
    else
    {
      changed += field.W[v] != initial.W[v];
    }
  }
  EXPECT_EQ(changed, nfree);
  // The harmonic interior is smoother than the random input.
  auto roughness = [&](const tensorscope::RoSyField& f) {
    double s = 0.0;
    for (int e = 0; e < mesh.NumberOfEdges(); ++e)
    {
      const int a = mesh.Edges[e][0], b = mesh.Edges[e][1];
      if (mask[a] && mask[b])
      {
        s += std::norm(f.W[b] - std::polar(1.0, 4 * frames.EdgeAngle[e]) * f.W[a]);
      }
    }
    return s;
  };
  EXPECT_LT(roughness(field), 0.2 * roughness(initial));
}

TEST(NRoSyRelaxation, UnreachableConstraintsAreReported)
{
  // Two spheres in one mesh, a constraint on the first only.
  tensorscope::TriangleMesh a = tensorscope::MakeSphere(2, 1.0);
  const tensorscope::TriangleMesh b = tensorscope::MakeSphere(2, 1.0);
  const int off = a.NumberOfPoints();
  for (const auto& p : b.Points)
  {
    a.Points.push_back(p + Eigen::Vector3d(3, 0, 0));
  }
  for (const auto& t : b.Triangles)
  {
    a.Triangles.push_back({ t[0] + off, t[1] + off, t[2] + off });
  }
  const tensorscope::TriangleMesh mesh = Built(a);
  EXPECT_NE(tensorscope::CheckDesignMesh(mesh, true).find("connected component"), std::string::npos);
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  tensorscope::RelaxationOptions opt;
  tensorscope::RoSyRelaxation relax(mesh, frames, opt);
  tensorscope::RoSyField field;
  const std::string err = relax.Solve({ { 0, { 1.0, 0.0 }, 0.0 } }, field);
  EXPECT_NE(err.find("do not reach"), std::string::npos) << err;
  EXPECT_TRUE(field.W.empty()); // not written
  EXPECT_NE(relax.Solve({}, field).find("do not reach"), std::string::npos);
  EXPECT_NE(relax.Solve({ { -3, { 1.0, 0.0 }, 0.0 } }, field).find("not a vertex"), std::string::npos);
  // Open mesh where a closed one is required.
  const tensorscope::TriangleMesh plane = Built(tensorscope::MakePlane(4, 1.0));
  EXPECT_NE(tensorscope::CheckDesignMesh(plane, true).find("open"), std::string::npos);
  EXPECT_EQ(tensorscope::CheckDesignMesh(plane, false), "");
}

// --- multigrid (tsSmoothedAggregation.h) -----------------------------------

// Largest |a - b| over the vertices, and the largest |b|.
std::pair<double, double> FieldDifference(const tensorscope::RoSyField& a, const tensorscope::RoSyField& b)
{
  double worst = 0.0, largest = 0.0;
  for (std::size_t v = 0; v < a.W.size(); ++v)
  {
    worst = std::max(worst, std::abs(a.W[v] - b.W[v]));
    largest = std::max(largest, std::abs(b.W[v]));
  }
  return { worst, largest };
}

TEST(NRoSyRelaxation, MultigridMatchesDirectSolve)
{
  // CG with the smoothed-aggregation V-cycle (relative residual 1e-10, the
  // default Tolerance) reproduces the direct solve to 1e-8 of the field's
  // size, hard and soft constraints, on a sphere and on a torus subdivided
  // twice; the second solve (other constraint values) reuses the whole
  // hierarchy, the third (another soft weight) its aggregation; a local
  // relaxation too.
  tensorscope::TriangleMesh torus = tensorscope::MakeTorus(32, 16, 1.0, 0.4);
  tensorscope::SubdivideMidpoint(torus);
  tensorscope::SubdivideMidpoint(torus);
  const std::vector<tensorscope::TriangleMesh> meshes{ Built(tensorscope::MakeSphere(5, 1.0)), Built(torus) };
  for (std::size_t m = 0; m < meshes.size(); ++m)
  {
    const tensorscope::TriangleMesh& mesh = meshes[m];
    tensorscope::RoSyConnection frames;
    frames.Build(mesh);
    const int np = mesh.NumberOfPoints();
    std::vector<tensorscope::RelaxationConstraint> cons{ { 0, { 1.0, 0.0 }, 0.0 },
      { np / 3, { 0.0, 1.0 }, 0.0 }, { (2 * np) / 3, { -0.6, 0.8 }, 0.5 }, { np - 1, { 0.3, -0.2 }, 2.0 } };
    tensorscope::RelaxationOptions direct;
    direct.N = 4;
    tensorscope::RelaxationOptions multi = direct;
    multi.Solver = tensorscope::RelaxationSolver::Multigrid;
    tensorscope::RoSyRelaxation a(mesh, frames, direct), b(mesh, frames, multi);
    for (int round = 0; round < 3; ++round)
    {
      tensorscope::RoSyField fa, fb;
      ASSERT_EQ(a.Solve(cons, fa), "");
      ASSERT_EQ(b.Solve(cons, fb), "");
      const auto [worst, largest] = FieldDifference(fb, fa);
      EXPECT_GT(largest, 0.5);
      EXPECT_LT(worst, 1e-8 * largest) << "mesh " << m << " round " << round;
      EXPECT_EQ(fb.W[0], cons[0].Value); // hard constraints exactly
      EXPECT_GT(b.Iterations(), 0);
      EXPECT_LT(b.Iterations(), 40) << "mesh " << m << " round " << round;
      ASSERT_NE(b.MultigridHierarchy(), nullptr);
      EXPECT_GE(b.MultigridHierarchy()->NumberOfLevels(), 2);
      EXPECT_EQ(b.LastTimings().AnalysisReused, round > 0);
      EXPECT_EQ(b.LastTimings().HierarchyReused, round == 1);
      for (auto& k : cons)
      {
        k.Value *= std::polar(1.0, 0.7);
      }
      if (round == 1)
      {
        cons.back().Weight = 0.25; // the matrix changes, not its pattern
      }
    }
    // Local relaxation: other unknowns, a fresh hierarchy.
    tensorscope::RoSyField initial;
    ASSERT_EQ(a.Solve(cons, initial), "");
    std::vector<char> mask(np, 0);
    for (int v = 0; v < np; ++v)
    {
      mask[v] = mesh.Points[v].z() > 0.1;
    }
    tensorscope::RoSyField la, lb;
    ASSERT_EQ(a.Solve({}, la, &mask, &initial), "");
    ASSERT_EQ(b.Solve({}, lb, &mask, &initial), "");
    EXPECT_FALSE(b.LastTimings().AnalysisReused);
    const auto [worst, largest] = FieldDifference(lb, la);
    EXPECT_LT(worst, 1e-8 * largest) << "mesh " << m << " local";
  }
}

TEST(NRoSyRelaxation, MultigridIterationsDoNotGrowWithSubdivision)
{
  // Mesh-independent convergence, the point of multigrid: the icosphere
  // subdivided 1, 2 and 3 more times (2.6e3, 1.0e4, 4.1e4 vertices, the last
  // with three levels) takes about the same number of iterations (12 each
  // when written), where diagonally preconditioned CG doubles them with
  // every subdivision.
  std::vector<int> iterations;
  int jacobiFirst = 0, jacobiLast = 0;
  for (int level = 4; level <= 6; ++level)
  {
    const tensorscope::TriangleMesh mesh = Built(tensorscope::MakeSphere(level, 1.0));
    tensorscope::RoSyConnection frames;
    frames.Build(mesh);
    const std::vector<tensorscope::RelaxationConstraint> cons{ { 0, { 1.0, 0.0 }, 0.0 },
      { 300, { 0.0, 1.0 }, 0.0 }, { 400, { -0.6, 0.8 }, 0.5 } };
    for (auto solver : { tensorscope::RelaxationSolver::Multigrid, tensorscope::RelaxationSolver::ConjugateGradient })
    {
      if (solver == tensorscope::RelaxationSolver::ConjugateGradient && level == 5)
      {
        continue;
      }
      tensorscope::RelaxationOptions opt;
      opt.N = 4;
      opt.Solver = solver;
      tensorscope::RoSyRelaxation relax(mesh, frames, opt);
      tensorscope::RoSyField field;
      ASSERT_EQ(relax.Solve(cons, field), "");
      if (solver == tensorscope::RelaxationSolver::Multigrid)
      {
        iterations.push_back(relax.Iterations());
        if (level == 6)
        {
          EXPECT_GE(relax.MultigridHierarchy()->NumberOfLevels(), 3);
        }
      }
      else
      {
        (level == 4 ? jacobiFirst : jacobiLast) = relax.Iterations();
      }
    }
  }
  for (int it : iterations)
  {
    EXPECT_GT(it, 0);
    EXPECT_LT(it, 25);
  }
  EXPECT_LE(*std::max_element(iterations.begin(), iterations.end()) -
      *std::min_element(iterations.begin(), iterations.end()), 4);
  EXPECT_GT(jacobiLast, 2 * jacobiFirst); // (what multigrid avoids)
}

// Graph Laplacian (cotangent-free: unit weights) of @p mesh with the first
// @p fixed vertices eliminated as Dirichlet points; full storage.
Eigen::SparseMatrix<double> GraphLaplacian(const tensorscope::TriangleMesh& mesh, int fixed)
{
  const int n = mesh.NumberOfPoints() - fixed;
  std::vector<Eigen::Triplet<double>> t;
  std::vector<double> diag(n, 0.0);
  for (const auto& e : mesh.Edges)
  {
    const int a = e[0] - fixed, b = e[1] - fixed;
    if (a >= 0)
      diag[a] += 1.0;
    if (b >= 0)
      diag[b] += 1.0;
    if (a >= 0 && b >= 0)
    {
      t.emplace_back(a, b, -1.0);
      t.emplace_back(b, a, -1.0);
    }
  }
  for (int i = 0; i < n; ++i)
    t.emplace_back(i, i, diag[i]);
  Eigen::SparseMatrix<double> m(n, n);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

TEST(SmoothedAggregation, RealLaplacianIsClassicAggregation)
{
  // On a real graph Laplacian (negative off-diagonals) the transported
  // tentative columns are constant on each aggregate: classic smoothed
  // aggregation. As an Eigen CG preconditioner it converges in a bounded
  // number of iterations, from full storage and from the lower triangle
  // alone, to the direct solution; the same matrix as a complex one gives
  // the same hierarchy and solution.
  const tensorscope::TriangleMesh mesh = Built(tensorscope::MakeSphere(6, 1.0));
  const Eigen::SparseMatrix<double> full = GraphLaplacian(mesh, 12);
  const int n = static_cast<int>(full.rows());
  Eigen::VectorXd rhs(n);
  for (int i = 0; i < n; ++i)
    rhs[i] = std::sin(0.01 * i) + (i % 7 == 0 ? 1.0 : 0.0);
  using SA = tensorscope::SmoothedAggregation<double>;
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper, SA> cg;
  cg.setTolerance(1e-10);
  cg.compute(full);
  ASSERT_EQ(cg.info(), Eigen::Success);
  const SA& sa = cg.preconditioner();
  ASSERT_GE(sa.NumberOfLevels(), 3);
  EXPECT_LT(sa.OperatorComplexity(), 2.0);
  // Classic SA: the near-null vector B starts constant; each tentative
  // column is B on its aggregate, normalised; the next level's B holds the
  // columns' norms.
  std::vector<double> b(sa.LevelSize(0), 1.0);
  for (int l = 0; l + 1 < sa.NumberOfLevels(); ++l)
  {
    std::vector<double> norm(sa.LevelSize(l + 1), 0.0);
    for (std::size_t i = 0; i < sa.Aggregates(l).size(); ++i)
    {
      const int g = sa.Aggregates(l)[i];
      ASSERT_GE(g, 0); // every node has a strong neighbour here
      norm[g] += b[i] * b[i];
    }
    for (double& x : norm)
      x = std::sqrt(x);
    for (std::size_t i = 0; i < sa.Aggregates(l).size(); ++i)
    {
      EXPECT_NEAR(sa.TentativeValues(l)[i], b[i] / norm[sa.Aggregates(l)[i]], 1e-14)
        << "level " << l << " node " << i;
    }
    b = norm;
  }
  const Eigen::VectorXd x = cg.solve(rhs);
  ASSERT_EQ(cg.info(), Eigen::Success);
  EXPECT_LT(cg.iterations(), 25);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(full);
  const Eigen::VectorXd exact = ldlt.solve(rhs);
  EXPECT_LT((x - exact).norm(), 1e-8 * exact.norm());
  // The lower triangle alone, as ConjugateGradient<..., Lower, ...> passes it.
  const Eigen::SparseMatrix<double> lower = full.triangularView<Eigen::Lower>();
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower, SA> cgLower(lower);
  cgLower.setTolerance(1e-10);
  const Eigen::VectorXd y = cgLower.solve(rhs);
  EXPECT_EQ(cgLower.iterations(), cg.iterations());
  EXPECT_LT((y - x).norm(), 1e-12 * x.norm());
  // Complex with a zero imaginary part: the same numbers.
  using C = std::complex<double>;
  const Eigen::SparseMatrix<C> complexFull = full.cast<C>();
  Eigen::ConjugateGradient<Eigen::SparseMatrix<C>, Eigen::Lower | Eigen::Upper, tensorscope::SmoothedAggregation<C>> cgc(
    complexFull);
  cgc.setTolerance(1e-10);
  const Eigen::VectorXcd z = cgc.solve(rhs.cast<C>());
  EXPECT_EQ(cgc.iterations(), cg.iterations());
  EXPECT_LT((z.real() - x).norm(), 1e-12 * x.norm());
  EXPECT_LT(z.imag().norm(), 1e-14 * x.norm());
  // The same matrix again: nothing rebuilt; scaled: aggregation kept.
  cg.factorize(full);
  EXPECT_EQ(cg.preconditioner().LastReuse(), SA::Reuse::All);
  const Eigen::SparseMatrix<double> scaled = 2.0 * full;
  cg.factorize(scaled);
  EXPECT_EQ(cg.preconditioner().LastReuse(), SA::Reuse::Aggregation);
  EXPECT_LT((cg.solve(rhs) - 0.5 * exact).norm(), 1e-8 * exact.norm());
}

TEST(SmoothedAggregation, BadInputIsReported)
{
  using SA = tensorscope::SmoothedAggregation<std::complex<double>>;
  using M = Eigen::SparseMatrix<std::complex<double>>;
  SA sa;
  sa.compute(M(0, 0));
  EXPECT_EQ(sa.info(), Eigen::InvalidInput);
  sa.compute(M(3, 4));
  EXPECT_EQ(sa.info(), Eigen::InvalidInput);
  // A zero, a negative and a non-finite diagonal entry.
  const tensorscope::TriangleMesh mesh = Built(tensorscope::MakeSphere(4, 1.0));
  const Eigen::SparseMatrix<std::complex<double>> good = GraphLaplacian(mesh, 1).cast<std::complex<double>>();
  sa.compute(good);
  EXPECT_EQ(sa.info(), Eigen::Success);
  for (const double d : { 0.0, -1.0, std::nan("") })
  {
    M bad = good;
    bad.coeffRef(5, 5) = d;
    sa.compute(bad);
    EXPECT_EQ(sa.info(), Eigen::NumericalIssue) << d;
  }
  // The relaxation: no constraint at all (a singular system) is refused
  // before any solve, as for the other solvers.
  const tensorscope::TriangleMesh sphere = Built(tensorscope::MakeSphere(3, 1.0));
  tensorscope::RoSyConnection frames;
  frames.Build(sphere);
  tensorscope::RelaxationOptions opt;
  opt.Solver = tensorscope::RelaxationSolver::Multigrid;
  tensorscope::RoSyRelaxation relax(sphere, frames, opt);
  tensorscope::RoSyField field;
  EXPECT_NE(relax.Solve({}, field).find("do not reach"), std::string::npos);
  EXPECT_TRUE(field.W.empty());
  ASSERT_EQ(relax.Solve({ { 0, { 1.0, 0.0 }, 0.0 } }, field), "");
}

// --- curvature ------------------------------------------------------------

double AngleBetweenLines(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const double c = std::abs(a.normalized().dot(b.normalized()));
  return std::acos(std::min(1.0, c)) * 180.0 / RoSyPi;
}

TEST(CurvatureTensor, Sphere)
{
  for (double radius : { 0.5, 2.0 })
  {
    const tensorscope::TriangleMesh mesh = Built(tensorscope::MakeSphere(4, radius));
    tensorscope::RoSyConnection frames;
    frames.Build(mesh);
    const auto curv = tensorscope::ComputeCurvature(mesh, frames);
    double maxErr = 0.0;
    for (const auto& c : curv)
    {
      maxErr = std::max({ maxErr, std::abs(c.Kappa1 * radius - 1.0), std::abs(c.Kappa2 * radius - 1.0) });
      EXPECT_EQ(tensorscope::ClassifyCurvature(c.Rho, c.Phi, 1e-3), tensorscope::SurfaceClass::Elliptic);
      EXPECT_NEAR(c.Phi, RoSyPi / 2, 0.05);
    }
    EXPECT_LT(maxErr, 0.02) << "radius " << radius;
  }
}

TEST(CurvatureTensor, Cylinder)
{
  const double r = 0.5;
  const tensorscope::TriangleMesh mesh = Built(MakeCylinder(64, 60, r, 3.0));
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  const auto curv = tensorscope::ComputeCurvature(mesh, frames);
  double maxErr1 = 0.0, maxErr2 = 0.0, maxAngle = 0.0;
  int count = 0;
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    const Eigen::Vector3d& p = mesh.Points[v];
    if (p.z() < 0.3 || p.z() > 2.7)
    {
      continue;
    }
    ++count;
    const auto& c = curv[v];
    maxErr1 = std::max(maxErr1, std::abs(c.Kappa1 * r - 1.0));
    maxErr2 = std::max(maxErr2, std::abs(c.Kappa2 * r));
    // Maximum curvature direction: around the axis.
    maxAngle = std::max(maxAngle, AngleBetweenLines(c.E1, Eigen::Vector3d(-p.y(), p.x(), 0.0)));
    EXPECT_EQ(tensorscope::ClassifyCurvature(c.Rho, c.Phi, 1e-3), tensorscope::SurfaceClass::Cylindrical);
    EXPECT_NEAR(c.Phi, RoSyPi / 4, 0.03);
  }
  EXPECT_GT(count, 1000);
  EXPECT_LT(maxErr1, 0.02);
  EXPECT_LT(maxErr2, 0.02);
  EXPECT_LT(maxAngle, 5.0);
}

TEST(CurvatureTensor, Torus)
{
  const double R = 1.0, r = 0.4;
  const tensorscope::TriangleMesh mesh = Built(tensorscope::MakeTorus(160, 64, R, r));
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  const auto curv = tensorscope::ComputeCurvature(mesh, frames);
  double maxErr = 0.0, maxAngle = 0.0;
  int hyperbolic = 0, elliptic = 0;
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    const Eigen::Vector3d& p = mesh.Points[v];
    const double rxy = std::hypot(p.x(), p.y());
    const double cosv = (rxy - R) / r;
    const double k1 = 1.0 / r, k2 = cosv / (R + r * cosv);
    const auto& c = curv[v];
    // Relative to the largest curvature (k2 passes through 0).
    maxErr = std::max({ maxErr, std::abs(c.Kappa1 - k1) / k1, std::abs(c.Kappa2 - k2) / k1 });
    // kappa1 = 1/r along the tube circle: perpendicular to the parallel.
    maxAngle = std::max(maxAngle, AngleBetweenLines(c.E2, Eigen::Vector3d(-p.y(), p.x(), 0.0)));
    const auto cls = tensorscope::ClassifyCurvature(c.Rho, c.Phi, 1e-3);
    hyperbolic += cls == tensorscope::SurfaceClass::Hyperbolic;
    elliptic += cls == tensorscope::SurfaceClass::Elliptic;
  }
  EXPECT_LT(maxErr, 0.02);
  EXPECT_LT(maxAngle, 5.0);
  // phi = atan((k1 + k2)/(k1 - k2)): inner equator k2 = -1/0.6: hyperbolic;
  // outer k2 = 1/1.4: phi ~ 1.04 cylindrical-ish; no elliptic points.
  EXPECT_GT(hyperbolic, 0);
  EXPECT_EQ(elliptic, 0);
}

TEST(CurvatureTensor, ClassificationThresholds)
{
  double rho, phi;
  tensorscope::CurvatureRhoPhi(1.0, 1.0, rho, phi);
  EXPECT_EQ(tensorscope::ClassifyCurvature(rho, phi, 0.1), tensorscope::SurfaceClass::Elliptic);
  tensorscope::CurvatureRhoPhi(1.0, 0.0, rho, phi);
  EXPECT_NEAR(phi, RoSyPi / 4, 1e-12);
  EXPECT_EQ(tensorscope::ClassifyCurvature(rho, phi, 0.1), tensorscope::SurfaceClass::Cylindrical);
  tensorscope::CurvatureRhoPhi(0.0, -1.0, rho, phi);
  EXPECT_EQ(tensorscope::ClassifyCurvature(rho, phi, 0.1), tensorscope::SurfaceClass::Cylindrical);
  tensorscope::CurvatureRhoPhi(1.0, -1.0, rho, phi);
  EXPECT_EQ(tensorscope::ClassifyCurvature(rho, phi, 0.1), tensorscope::SurfaceClass::Hyperbolic);
  tensorscope::CurvatureRhoPhi(-1.0, -1.0, rho, phi);
  EXPECT_EQ(tensorscope::ClassifyCurvature(rho, phi, 0.1), tensorscope::SurfaceClass::Elliptic);
  tensorscope::CurvatureRhoPhi(0.01, 0.0, rho, phi);
  EXPECT_EQ(tensorscope::ClassifyCurvature(rho, phi, 0.1), tensorscope::SurfaceClass::Planar);
}

TEST(CurvatureTensor, PrincipalCrossFieldOnCylinderIsSmooth)
{
  const tensorscope::TriangleMesh mesh = Built(MakeCylinder(48, 40, 0.5, 2.0));
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  const auto curv = tensorscope::ComputeCurvature(mesh, frames);
  for (int n : { 2, 4 })
  {
    tensorscope::RoSyField f;
    f.N = n;
    for (const auto& c : curv)
    {
      f.W.push_back(tensorscope::PrincipalRepresentation(c, n, false));
    }
    EXPECT_TRUE(tensorscope::FindSingularities(mesh, frames, f).empty());
  }
}

// SmoothCurvature (tsCurvatureTensor.h): averaging the tensors over a few
// rings keeps the principal curvatures and directions of smooth surfaces
// (the tolerances of the tests above) and is the identity for 0 iterations.
TEST(CurvatureTensor, SmoothingKeepsSphereCylinderTorus)
{
  for (const int iterations : { 1, 2, 3 })
  {
    for (double radius : { 0.5, 2.0 })
    {
      const tensorscope::TriangleMesh mesh = Built(tensorscope::MakeSphere(4, radius));
      tensorscope::RoSyConnection frames;
      frames.Build(mesh);
      double maxErr = 0.0;
      for (const auto& c : tensorscope::ComputeCurvature(mesh, frames, iterations))
      {
        maxErr = std::max({ maxErr, std::abs(c.Kappa1 * radius - 1.0), std::abs(c.Kappa2 * radius - 1.0) });
        EXPECT_EQ(tensorscope::ClassifyCurvature(c.Rho, c.Phi, 1e-3), tensorscope::SurfaceClass::Elliptic);
      }
      EXPECT_LT(maxErr, 0.02) << "radius " << radius << ", " << iterations << " iterations";
    }
    {
      const double r = 0.5;
      const tensorscope::TriangleMesh mesh = Built(MakeCylinder(64, 60, r, 3.0));
      tensorscope::RoSyConnection frames;
      frames.Build(mesh);
      const auto curv = tensorscope::ComputeCurvature(mesh, frames, iterations);
      double maxErr1 = 0.0, maxErr2 = 0.0, maxAngle = 0.0;
      for (int v = 0; v < mesh.NumberOfPoints(); ++v)
      {
        const Eigen::Vector3d& p = mesh.Points[v];
        if (p.z() < 0.3 || p.z() > 2.7) // the open ends, a few rings more than unsmoothed
        {
          continue;
        }
        const auto& c = curv[v];
        maxErr1 = std::max(maxErr1, std::abs(c.Kappa1 * r - 1.0));
        maxErr2 = std::max(maxErr2, std::abs(c.Kappa2 * r));
        maxAngle = std::max(maxAngle, AngleBetweenLines(c.E1, Eigen::Vector3d(-p.y(), p.x(), 0.0)));
        EXPECT_EQ(tensorscope::ClassifyCurvature(c.Rho, c.Phi, 1e-3), tensorscope::SurfaceClass::Cylindrical);
      }
      EXPECT_LT(maxErr1, 0.02) << iterations << " iterations";
      EXPECT_LT(maxErr2, 0.02) << iterations << " iterations";
      EXPECT_LT(maxAngle, 5.0) << iterations << " iterations";
    }
    {
      const double R = 1.0, r = 0.4;
      const tensorscope::TriangleMesh mesh = Built(tensorscope::MakeTorus(160, 64, R, r));
      tensorscope::RoSyConnection frames;
      frames.Build(mesh);
      const auto curv = tensorscope::ComputeCurvature(mesh, frames, iterations);
      double maxErr = 0.0, maxAngle = 0.0;
      for (int v = 0; v < mesh.NumberOfPoints(); ++v)
      {
        const Eigen::Vector3d& p = mesh.Points[v];
        const double cosv = (std::hypot(p.x(), p.y()) - R) / r;
        const double k1 = 1.0 / r, k2 = cosv / (R + r * cosv);
        const auto& c = curv[v];
        maxErr = std::max({ maxErr, std::abs(c.Kappa1 - k1) / k1, std::abs(c.Kappa2 - k2) / k1 });
        maxAngle = std::max(maxAngle, AngleBetweenLines(c.E2, Eigen::Vector3d(-p.y(), p.x(), 0.0)));
      }
      EXPECT_LT(maxErr, 0.02) << iterations << " iterations";
      EXPECT_LT(maxAngle, 5.0) << iterations << " iterations";
    }
  }
  const tensorscope::TriangleMesh mesh = Built(tensorscope::MakeTorus(48, 24, 1.0, 0.4));
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  const auto raw = tensorscope::ComputeCurvature(mesh, frames);
  const auto same = tensorscope::ComputeCurvature(mesh, frames, 0);
  ASSERT_EQ(same.size(), raw.size());
  for (size_t v = 0; v < raw.size(); ++v)
  {
    EXPECT_EQ(same[v].Theta, raw[v].Theta);
    EXPECT_EQ(same[v].Kappa1, raw[v].Kappa1);
    EXPECT_EQ(same[v].Tensor, raw[v].Tensor);
  }
}

// On a noisy mesh (a torus, vertices moved along the normal by up to 0.1
// mean edge lengths) the smoothed principal directions agree better with
// their neighbours (after transport) and with the true ones.
TEST(CurvatureTensor, SmoothingReducesDirectionNoise)
{
  const double R = 1.0, r = 0.4;
  tensorscope::TriangleMesh mesh = tensorscope::MakeTorus(96, 40, R, r);
  const tensorscope::TriangleMesh clean = Built(mesh);
  const double h = clean.MeanEdgeLength();
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> noise(-0.1 * h, 0.1 * h);
  std::vector<Eigen::Vector3d> truth(mesh.Points.size());
  for (size_t v = 0; v < mesh.Points.size(); ++v)
  {
    const Eigen::Vector3d p = mesh.Points[v];
    truth[v] = Eigen::Vector3d(-p.y(), p.x(), 0.0); // the parallel: minimum direction
    const Eigen::Vector3d c(R * p.x() / std::hypot(p.x(), p.y()), R * p.y() / std::hypot(p.x(), p.y()), 0.0);
    mesh.Points[v] += noise(rng) * (p - c).normalized();
  }
  mesh = Built(mesh);
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  // Mean angle (degrees) between the maximum directions of the two ends of
  // every edge, transported, and mean angle to the true directions.
  auto measure = [&](const std::vector<tensorscope::CurvatureAtVertex>& curv, double& neighbours, double& error) {
    neighbours = 0.0;
    for (int e = 0; e < mesh.NumberOfEdges(); ++e)
    {
      const int a = mesh.Edges[e][0], b = mesh.Edges[e][1];
      const double d = tensorscope::WrapAngle(2.0 * (curv[a].Theta + frames.EdgeAngle[e] - curv[b].Theta));
      neighbours += std::abs(d) / 2.0 * 180.0 / RoSyPi;
    }
    neighbours /= mesh.NumberOfEdges();
    error = 0.0;
    for (int v = 0; v < mesh.NumberOfPoints(); ++v)
    {
      error += AngleBetweenLines(curv[v].E2, truth[v]);
    }
    error /= mesh.NumberOfPoints();
  };
  const auto raw = tensorscope::ComputeCurvature(mesh, frames);
  double rawNeighbours = 0.0, rawError = 0.0;
  measure(raw, rawNeighbours, rawError);
  double previous = rawNeighbours;
  for (const int iterations : { 1, 2, 3 })
  {
    double neighbours = 0.0, error = 0.0;
    measure(tensorscope::SmoothCurvature(mesh, frames, raw, iterations), neighbours, error);
    std::printf("[ info ] noisy torus, %d iterations: neighbours %.2f deg (raw %.2f), error %.2f deg (raw %.2f)\n",
      iterations, neighbours, rawNeighbours, error, rawError);
    EXPECT_LT(neighbours, previous) << iterations << " iterations";
    EXPECT_LT(error, rawError) << iterations << " iterations";
    previous = neighbours;
    if (iterations == 2)
    {
      // Measured: 43.7 -> 4.6 degrees between neighbours, 32.0 -> 9.3 to
      // the true directions.
      EXPECT_GT(rawNeighbours, 40.0);
      EXPECT_LT(neighbours, 6.0);
      EXPECT_GT(rawError, 30.0);
      EXPECT_LT(error, 11.0);
    }
  }
}

// --- topology editing -----------------------------------------------------

struct EditFixture
{
  tensorscope::TriangleMesh Mesh;
  tensorscope::RoSyConnection Frames;
  tensorscope::RoSyField Field;
  int Plus = -1, Minus = -1;
};

// A 4-RoSy on a sphere relaxed from a +1 and a -1 singular element close
// together and a direction far away.
EditFixture MakeEditFixture(int n = 4)
{
  EditFixture f;
  f.Mesh = Built(tensorscope::MakeSphere(4, 1.0));
  f.Frames.Build(f.Mesh);
  f.Plus = tensorscope::NearestTriangle(f.Mesh, Eigen::Vector3d(0.0, 0.0, 1.0));
  f.Minus = tensorscope::NearestTriangle(f.Mesh, Eigen::Vector3d(0.35, 0.0, 1.0).normalized());
  tensorscope::RelaxationOptions opt;
  opt.N = n;
  tensorscope::RoSyRelaxation relax(f.Mesh, f.Frames, opt);
  auto cons = tensorscope::SingularElementConstraints(f.Mesh, f.Frames, f.Plus, 1, n);
  auto minus = tensorscope::SingularElementConstraints(f.Mesh, f.Frames, f.Minus, -1, n);
  cons.insert(cons.end(), minus.begin(), minus.end());
  cons.push_back({ tensorscope::NearestTriangle(f.Mesh, Eigen::Vector3d(0, 0, -1)) >= 0 ? f.Mesh.Triangles[tensorscope::NearestTriangle(f.Mesh, Eigen::Vector3d(0, 0, -1))][0] : 0, { 1.0, 0.0 }, 0.0 });
  EXPECT_EQ(relax.Solve(cons, f.Field), "");
  return f;
}

TEST(NRoSyTopologyEdit, CancellationRemovesExactlyThePair)
{
  for (int n : { 1, 4, 6 })
  {
    EditFixture f = MakeEditFixture(n);
    std::vector<int> index;
    const auto before = tensorscope::FindSingularities(f.Mesh, f.Frames, f.Field, &index);
    ASSERT_EQ(index[f.Plus], 1);
    ASSERT_EQ(index[f.Minus], -1);
    ASSERT_EQ(IndexSum(before), 2 * n);
    tensorscope::TopologyEditOptions opt;
    opt.Relaxation.N = n;
    tensorscope::RoSyTopologyEditor editor(f.Mesh, f.Frames, opt);
    const auto res = editor.CancelPair(f.Field, f.Plus, f.Minus);
    ASSERT_TRUE(res.Success) << res.Message;
    const auto after = tensorscope::FindSingularities(f.Mesh, f.Frames, f.Field);
    ASSERT_EQ(after.size() + 2, before.size()) << "N=" << n;
    EXPECT_EQ(IndexSum(after), 2 * n); // Poincare-Hopf
    size_t j = 0;
    for (const auto& s : before)
    {
      if (s.Triangle == f.Plus || s.Triangle == f.Minus)
      {
        continue;
      }
      ASSERT_LT(j, after.size());
      EXPECT_EQ(after[j].Triangle, s.Triangle); // same triangle: within one
      EXPECT_EQ(after[j].IndexNumerator, s.IndexNumerator);
      ++j;
    }
  }
}

// tsNRoSyPeriodJumps.h: the indices are the coboundary of the period jumps
// (the file comment's formula against FindSingularities' own count).
TEST(NRoSyPeriodJumps, JumpsGiveTheIndices)
{
  for (int n : { 1, 4, 6 })
  {
    EditFixture f = MakeEditFixture(n);
    std::vector<int> index;
    const auto sings = tensorscope::FindSingularities(f.Mesh, f.Frames, f.Field, &index);
    ASSERT_FALSE(sings.empty());
    const auto jumps = tensorscope::PeriodJumps(f.Mesh, f.Frames, f.Field);
    EXPECT_EQ(tensorscope::IndicesOfJumps(f.Mesh, f.Frames, jumps, n), index) << "N=" << n;
    // Moving one unit along a dual path: -1 at its start, +1 at its end.
    auto moved = jumps;
    const std::vector<int> path =
      tensorscope::TrianglePath(f.Mesh, f.Plus, f.Minus, [](int) { return true; });
    ASSERT_GE(path.size(), 2u);
    ASSERT_TRUE(tensorscope::MoveJumpAlongPath(f.Mesh, path, moved));
    std::vector<int> expected = index;
    --expected[f.Plus];
    ++expected[f.Minus];
    EXPECT_EQ(tensorscope::IndicesOfJumps(f.Mesh, f.Frames, moved, n), expected) << "N=" << n;
    // Not a path of adjacent triangles: refused, jumps unchanged.
    auto refused = jumps;
    EXPECT_FALSE(tensorscope::MoveJumpAlongPath(f.Mesh, { f.Plus, f.Minus }, refused));
    EXPECT_EQ(refused, jumps);
  }
}

// RelaxAngles on a plane: a constant field with its boundary fixed stays
// constant (the Dirichlet energy of the angles is zero there), and a soft
// target pulls the field towards it without a singularity.
TEST(NRoSyPeriodJumps, RelaxAnglesOnPlane)
{
  const tensorscope::TriangleMesh mesh = Built(tensorscope::MakePlane(16, 2.0));
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  for (int n : { 1, 4, 6 })
  {
    tensorscope::RelaxationOptions ro;
    ro.N = n;
    const tensorscope::RoSyRelaxation relax(mesh, frames, ro);
    tensorscope::RoSyField field;
    field.N = n;
    const std::complex<double> c = std::polar(1.0, n * 0.3);
    field.W.assign(mesh.NumberOfPoints(), c);
    std::vector<char> freeMask(mesh.NumberOfPoints(), 0);
    int inner = 0;
    for (int v = 0; v < mesh.NumberOfPoints(); ++v)
    {
      const Eigen::Vector3d& p = mesh.Points[v];
      freeMask[v] = std::abs(p.x()) < 0.9 && std::abs(p.y()) < 0.9;
      inner += freeMask[v];
    }
    ASSERT_GT(inner, 100);
    const auto jumps = tensorscope::PeriodJumps(mesh, frames, field);
    tensorscope::RoSyField out = field;
    ASSERT_EQ(tensorscope::RelaxAngles(mesh, frames, relax.EdgeWeights(), relax.EdgesOfVertices(), jumps, freeMask,
                {}, out),
      "");
    double maxDev = 0.0;
    for (const auto& w : out.W)
    {
      maxDev = std::max(maxDev, std::abs(w - c));
    }
    EXPECT_LT(maxDev, 1e-12) << "N=" << n;
    // A target of another angle at the centre: the field turns towards it
    // there, continuously (no singularity), and the fixed vertices keep
    // their values bit for bit.
    int centre = 0;
    for (int v = 0; v < mesh.NumberOfPoints(); ++v)
    {
      centre = mesh.Points[v].norm() < mesh.Points[centre].norm() ? v : centre;
    }
    const std::complex<double> t = std::polar(1.0, n * 0.3 + 1.0);
    tensorscope::RoSyField pulled = field;
    ASSERT_EQ(tensorscope::RelaxAngles(mesh, frames, relax.EdgeWeights(), relax.EdgesOfVertices(), jumps, freeMask,
                { { centre, t, 10.0 } }, pulled),
      "");
    const double turned = std::arg(pulled.W[centre] / c);
    EXPECT_GT(turned, 0.1) << "N=" << n; // measured 0.27 of the 1.0
    EXPECT_LT(turned, 0.9) << "N=" << n;
    EXPECT_TRUE(tensorscope::FindSingularities(mesh, frames, pulled).empty()) << "N=" << n;
    for (int v = 0; v < mesh.NumberOfPoints(); ++v)
    {
      if (!freeMask[v])
      {
        EXPECT_EQ(pulled.W[v], field.W[v]);
      }
    }
    // Bad input: every vertex free without a target (the angles are
    // determined up to a constant), a mask of the wrong size; the field is
    // left as it was.
    tensorscope::RoSyField same = field;
    const std::vector<char> all(mesh.NumberOfPoints(), 1);
    EXPECT_NE(tensorscope::RelaxAngles(mesh, frames, relax.EdgeWeights(), relax.EdgesOfVertices(), jumps, all, {}, same),
      "");
    EXPECT_NE(tensorscope::RelaxAngles(mesh, frames, relax.EdgeWeights(), relax.EdgesOfVertices(), jumps,
                std::vector<char>(3, 1), {}, same),
      "");
    EXPECT_EQ(same.W, field.W);
  }
}

// RealiseIndices cancels the fixture's +1/-1 pair on the angles: the pair
// is gone, every other singular triangle keeps its place and index
// (Poincare-Hopf), the vertices outside the relaxed region keep their
// values bit for bit; targets it cannot realise are refused and leave the
// field as it was.
TEST(NRoSyPeriodJumps, RealiseIndicesCancelsAPair)
{
  for (int n : { 1, 4, 6 })
  {
    EditFixture f = MakeEditFixture(n);
    const int np = f.Mesh.NumberOfPoints(), nt = f.Mesh.NumberOfTriangles();
    std::vector<std::vector<int>> vertexTriangles(np);
    for (int t = 0; t < nt; ++t)
    {
      for (int v : f.Mesh.Triangles[t])
      {
        vertexTriangles[v].push_back(t);
      }
    }
    tensorscope::RelaxationOptions ro;
    ro.N = n;
    const tensorscope::RoSyRelaxation relax(f.Mesh, f.Frames, ro);
    std::vector<int> index;
    const auto before = tensorscope::FindSingularities(f.Mesh, f.Frames, f.Field, &index);
    ASSERT_EQ(index[f.Plus], 1);
    ASSERT_EQ(index[f.Minus], -1);
    std::vector<int> target = index;
    target[f.Plus] = target[f.Minus] = 0;
    tensorscope::RoSyField field = f.Field;
    std::vector<char> freeMask;
    const auto jumps = tensorscope::PeriodJumps(f.Mesh, f.Frames, f.Field);
    ASSERT_EQ(tensorscope::RealiseIndices(f.Mesh, f.Frames, relax.EdgeWeights(), relax.EdgesOfVertices(),
                vertexTriangles, jumps, target, 2, {}, field, &freeMask),
      "")
      << "N=" << n;
    std::vector<int> after;
    const auto sings = tensorscope::FindSingularities(f.Mesh, f.Frames, field, &after);
    EXPECT_EQ(after, target) << "N=" << n;
    EXPECT_EQ(sings.size() + 2, before.size()) << "N=" << n;
    EXPECT_EQ(IndexSum(sings), 2 * n);
    int relaxed = 0;
    for (int v = 0; v < np; ++v)
    {
      relaxed += freeMask[v];
      if (!freeMask[v])
      {
        EXPECT_EQ(field.W[v], f.Field.W[v]);
      }
    }
    EXPECT_GT(relaxed, 3);
    EXPECT_LT(relaxed, np / 4);
    // Refused: another index sum, and a +2 on a single triangle (its
    // residuals would have to turn by 4 pi around it, so one passes pi).
    for (int bad = 0; bad < 2; ++bad)
    {
      std::vector<int> t2 = index;
      if (bad == 0)
      {
        t2[f.Plus] = 0;
      }
      else
      {
        t2[f.Plus] = 2;
        t2[f.Minus] = -2;
      }
      tensorscope::RoSyField same = f.Field;
      const std::string err = tensorscope::RealiseIndices(f.Mesh, f.Frames, relax.EdgeWeights(),
        relax.EdgesOfVertices(), vertexTriangles, jumps, t2, 2, {}, same);
      EXPECT_NE(err.find(bad == 0 ? "index sum" : "residual reached pi"), std::string::npos) << err;
      EXPECT_EQ(same.W, f.Field.W);
    }
  }
}

TEST(NRoSyTopologyEdit, MovementMovesExactlyOneSingularity)
{
  EditFixture f = MakeEditFixture(4);
  std::vector<int> index;
  const auto before = tensorscope::FindSingularities(f.Mesh, f.Frames, f.Field, &index);
  tensorscope::TopologyEditOptions opt;
  tensorscope::RoSyTopologyEditor editor(f.Mesh, f.Frames, opt);
  const Eigen::Vector3d target = Eigen::Vector3d(-0.3, 0.4, 1.0).normalized();
  const int targetTriangle = tensorscope::NearestTriangle(f.Mesh, target);
  const auto res = editor.Move(f.Field, f.Plus, target);
  ASSERT_TRUE(res.Success) << res.Message;
  std::vector<int> after;
  const auto sAfter = tensorscope::FindSingularities(f.Mesh, f.Frames, f.Field, &after);
  EXPECT_EQ(sAfter.size(), before.size());
  EXPECT_EQ(IndexSum(sAfter), 8);
  EXPECT_EQ(after[f.Plus], 0);
  int arrived = 0, changed = 0;
  for (int t = 0; t < f.Mesh.NumberOfTriangles(); ++t)
  {
    if (after[t] != index[t])
    {
      ++changed;
      if (t != f.Plus)
      {
        EXPECT_EQ(after[t], 1);
        EXPECT_TRUE(tensorscope::TrianglesTouch(f.Mesh, t, targetTriangle));
        ++arrived;
      }
    }
  }
  EXPECT_EQ(arrived, 1);
  EXPECT_EQ(changed, 2);
  // The moved singularity lies within one triangle of the target.
  const int moved = tensorscope::NearestSingularity(sAfter, target);
  EXPECT_LT((sAfter[moved].Position - target).norm(), 3.0 * f.Mesh.MeanEdgeLength());
}

TEST(NRoSyTopologyEdit, FailedEditsRestoreTheInputBitForBit)
{
  EditFixture f = MakeEditFixture(4);
  const tensorscope::RoSyField original = f.Field;
  std::vector<int> index;
  const auto sings = tensorscope::FindSingularities(f.Mesh, f.Frames, f.Field, &index);
  int otherPlus = -1;
  for (const auto& s : sings)
  {
    if (s.IndexNumerator == 1 && s.Triangle != f.Plus)
    {
      otherPlus = s.Triangle;
    }
  }
  ASSERT_GE(otherPlus, 0);
  {
    tensorscope::TopologyEditOptions opt;
    tensorscope::RoSyTopologyEditor editor(f.Mesh, f.Frames, opt);
    // Two positive singularities cannot cancel.
    auto res = editor.CancelPair(f.Field, f.Plus, otherPlus);
    EXPECT_FALSE(res.Success);
    EXPECT_NE(res.Message.find("+1/N and a -1/N"), std::string::npos) << res.Message;
    // Moving a regular triangle.
    res = editor.Move(f.Field, 0 == f.Plus ? 1 : (index[0] == 0 ? 0 : 2), Eigen::Vector3d(1, 0, 0));
    EXPECT_FALSE(res.Success);
  }
  {
    // A rings region without interior vertices: the solve and the
    // verification run and fail for every region tried.
    tensorscope::TopologyEditOptions opt;
    opt.Region = tensorscope::EditRegion::Rings;
    opt.MinimumRings = 0;
    opt.MaximumRings = 0;
    tensorscope::RoSyTopologyEditor editor(f.Mesh, f.Frames, opt);
    const auto res = editor.CancelPair(f.Field, f.Plus, f.Minus);
    EXPECT_FALSE(res.Success);
    EXPECT_NE(res.Message.find("unchanged"), std::string::npos) << res.Message;
  }
  ASSERT_EQ(f.Field.W.size(), original.W.size());
  EXPECT_EQ(f.Field.N, original.N);
  EXPECT_EQ(0, std::memcmp(f.Field.W.data(), original.W.data(), sizeof(std::complex<double>) * original.W.size()));
}

// The region of a successful edit holds @p a and @p b, no other singular
// triangle of @p index, and is connected (edge adjacency).
void ExpectIsolatingRegion(const tensorscope::TriangleMesh& mesh, const std::vector<int>& region,
  const std::vector<int>& index, int a, int b)
{
  const int nt = mesh.NumberOfTriangles();
  std::vector<char> in(nt, 0);
  for (int t : region)
  {
    ASSERT_GE(t, 0);
    ASSERT_LT(t, nt);
    in[t] = 1;
  }
  EXPECT_TRUE(in[a]);
  EXPECT_TRUE(in[b]);
  for (int t = 0; t < nt; ++t)
  {
    if (t != a && t != b && index[t] != 0)
    {
      EXPECT_FALSE(in[t]) << "the region holds the singular triangle " << t;
    }
  }
  std::vector<char> seen(nt, 0);
  std::vector<int> stack{ region.front() };
  seen[region.front()] = 1;
  size_t count = 0;
  while (!stack.empty())
  {
    const int t = stack.back();
    stack.pop_back();
    ++count;
    for (int o : mesh.Neighbour[t])
    {
      if (o >= 0 && in[o] && !seen[o])
      {
        seen[o] = 1;
        stack.push_back(o);
      }
    }
  }
  EXPECT_EQ(count, region.size()) << "the region is not connected";
}

TEST(NRoSyTopologyEdit, ConleyRegionIsolatesThePairAndCancels)
{
  for (int n : { 1, 4 })
  {
    EditFixture f = MakeEditFixture(n);
    std::vector<int> index;
    const auto before = tensorscope::FindSingularities(f.Mesh, f.Frames, f.Field, &index);
    tensorscope::TopologyEditOptions opt; // default: Conley, then rings
    opt.Relaxation.N = n;
    ASSERT_EQ(opt.Region, tensorscope::EditRegion::Conley | tensorscope::EditRegion::Rings);
    tensorscope::RoSyTopologyEditor editor(f.Mesh, f.Frames, opt);
    // Either order of the pair.
    const auto res = editor.CancelPair(f.Field, f.Minus, f.Plus);
    ASSERT_TRUE(res.Success) << res.Message;
    EXPECT_EQ(res.RegionUsed, tensorscope::EditRegion::Conley) << res.Message;
    EXPECT_EQ(res.ConleyProblem, "");
    EXPECT_EQ(res.RegionTriangles, static_cast<int>(res.Region.size()));
    EXPECT_GT(res.FreeVertices, 0);
    ExpectIsolatingRegion(f.Mesh, res.Region, index, f.Plus, f.Minus);
    // A local edit: the block is a small part of the sphere.
    EXPECT_LT(res.RegionTriangles, f.Mesh.NumberOfTriangles() / 4);
    std::vector<int> after;
    const auto sAfter = tensorscope::FindSingularities(f.Mesh, f.Frames, f.Field, &after);
    EXPECT_EQ(sAfter.size() + 2, before.size());
    EXPECT_EQ(IndexSum(sAfter), 2 * n);
    for (int t = 0; t < f.Mesh.NumberOfTriangles(); ++t)
    {
      EXPECT_EQ(after[t], t == f.Plus || t == f.Minus ? 0 : index[t]) << "triangle " << t;
    }
  }
}

TEST(NRoSyTopologyEdit, ConleyRegionMovesOneSingularity)
{
  EditFixture f = MakeEditFixture(4);
  std::vector<int> index;
  const auto before = tensorscope::FindSingularities(f.Mesh, f.Frames, f.Field, &index);
  tensorscope::TopologyEditOptions opt;
  opt.Region = tensorscope::EditRegion::Conley; // no fallback
  tensorscope::RoSyTopologyEditor editor(f.Mesh, f.Frames, opt);
  const Eigen::Vector3d target = Eigen::Vector3d(-0.3, 0.4, 1.0).normalized();
  const int targetTriangle = tensorscope::NearestTriangle(f.Mesh, target);
  const auto res = editor.Move(f.Field, f.Plus, target);
  ASSERT_TRUE(res.Success) << res.Message;
  EXPECT_EQ(res.RegionUsed, tensorscope::EditRegion::Conley);
  ExpectIsolatingRegion(f.Mesh, res.Region, index, f.Plus, targetTriangle);
  std::vector<int> after;
  const auto sAfter = tensorscope::FindSingularities(f.Mesh, f.Frames, f.Field, &after);
  EXPECT_EQ(sAfter.size(), before.size());
  EXPECT_EQ(IndexSum(sAfter), 8);
  EXPECT_EQ(after[f.Plus], 0);
  int changed = 0;
  for (int t = 0; t < f.Mesh.NumberOfTriangles(); ++t)
  {
    if (after[t] != index[t] && t != f.Plus)
    {
      ++changed;
      EXPECT_EQ(after[t], 1);
      EXPECT_TRUE(tensorscope::TrianglesTouch(f.Mesh, t, targetTriangle));
    }
  }
  EXPECT_EQ(changed, 1);
  const int moved = tensorscope::NearestSingularity(sAfter, target);
  EXPECT_LT((sAfter[moved].Position - target).norm(), 3.0 * f.Mesh.MeanEdgeLength());
}

TEST(NRoSyTopologyEdit, RingsTakeOverWhenConleyFails)
{
  // N = 6: every flow block of the designed pair also holds another
  // singularity, so the Conley region is refused and the rings are used.
  EditFixture f = MakeEditFixture(6);
  const tensorscope::RoSyField original = f.Field;
  std::vector<int> index;
  tensorscope::FindSingularities(f.Mesh, f.Frames, f.Field, &index);
  tensorscope::TopologyEditOptions opt;
  opt.Relaxation.N = 6;
  {
    opt.Region = tensorscope::EditRegion::Conley;
    tensorscope::RoSyTopologyEditor editor(f.Mesh, f.Frames, opt);
    const auto res = editor.CancelPair(f.Field, f.Plus, f.Minus);
    EXPECT_FALSE(res.Success);
    EXPECT_EQ(res.RegionUsed, 0);
    EXPECT_NE(res.ConleyProblem.find("another singularity"), std::string::npos) << res.ConleyProblem;
    EXPECT_NE(res.Message.find("unchanged"), std::string::npos) << res.Message;
    ASSERT_EQ(f.Field.W.size(), original.W.size());
    EXPECT_EQ(0, std::memcmp(f.Field.W.data(), original.W.data(), sizeof(std::complex<double>) * original.W.size()));
  }
  opt.Region = tensorscope::EditRegion::Conley | tensorscope::EditRegion::Rings;
  tensorscope::RoSyTopologyEditor editor(f.Mesh, f.Frames, opt);
  const auto res = editor.CancelPair(f.Field, f.Plus, f.Minus);
  ASSERT_TRUE(res.Success) << res.Message;
  EXPECT_EQ(res.RegionUsed, tensorscope::EditRegion::Rings);
  EXPECT_GE(res.Rings, opt.MinimumRings);
  EXPECT_NE(res.ConleyProblem, "");
  EXPECT_NE(res.Message.find("the Conley region failed"), std::string::npos) << res.Message;
  ExpectIsolatingRegion(f.Mesh, res.Region, index, f.Plus, f.Minus);
  std::vector<int> after;
  tensorscope::FindSingularities(f.Mesh, f.Frames, f.Field, &after);
  for (int t = 0; t < f.Mesh.NumberOfTriangles(); ++t)
  {
    EXPECT_EQ(after[t], t == f.Plus || t == f.Minus ? 0 : index[t]) << "triangle " << t;
  }
}

TEST(NRoSyTopologyEdit, RingsOnlyIsTheCombinatorialRegion)
{
  EditFixture f = MakeEditFixture(4);
  tensorscope::TopologyEditOptions opt;
  opt.Region = tensorscope::EditRegion::Rings;
  tensorscope::RoSyTopologyEditor editor(f.Mesh, f.Frames, opt);
  const auto res = editor.CancelPair(f.Field, f.Plus, f.Minus);
  ASSERT_TRUE(res.Success) << res.Message;
  EXPECT_EQ(res.RegionUsed, tensorscope::EditRegion::Rings);
  EXPECT_EQ(res.ConleyProblem, ""); // not tried
}

// --- geometry-aware fields (thesis 3.4) --------------------------------------

// Minimal .off reader (triangles only) for the shared meshes.
bool ReadOff(const std::string& path, tensorscope::TriangleMesh& m)
{
  std::ifstream in(path);
  std::string head;
  int nv = 0, nf = 0, ne = 0;
  if (!(in >> head >> nv >> nf >> ne) || head != "OFF")
  {
    return false;
  }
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
    if (k != 3)
    {
      return false;
    }
    m.Triangles.push_back({ a, b, c });
  }
  return static_cast<bool>(in);
}

// Minimal .obj reader (v / f lines; polygons fanned) for the shared meshes.
bool ReadObj(const std::string& path, tensorscope::TriangleMesh& m)
{
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
  {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "v")
    {
      double x, y, z;
      ls >> x >> y >> z;
      m.Points.emplace_back(x, y, z);
    }
    else if (key == "f")
    {
      std::vector<int> ids;
      std::string tok;
      while (ls >> tok)
      {
        ids.push_back(std::stoi(tok.substr(0, tok.find('/'))) - 1);
      }
      for (size_t k = 2; k < ids.size(); ++k)
      {
        m.Triangles.push_back({ ids[0], ids[k - 1], ids[k] });
      }
    }
  }
  return !m.Triangles.empty();
}

// Mean deviation (degrees, modulo 2 pi / N) of the final field from the
// constraint directions at the constrained vertices (the strong cylindrical
// regions of step 1, where the direction is the principal one).
double MeanConstraintDeviation(const tensorscope::GeometryAwareResult& res, int n)
{
  double dev = 0.0;
  int count = 0;
  for (size_t v = 0; v < res.Constrained.size(); ++v)
  {
    if (res.Constrained[v])
    {
      dev += std::abs(std::arg(res.Final.W[v] / res.ConstraintValue[v])) / n;
      ++count;
    }
  }
  return count > 0 ? dev / count * 180.0 / RoSyPi : 0.0;
}

// Every closed mesh of ../shared/data/meshes, N = 4 and 6, against the
// criteria of issue #8: index sum N chi; fewer singularities than the
// initial field (when it had a pair closer than d_sing, otherwise the field
// is kept); no two closer than d_sing (dual-graph geodesic distance between
// singularity clusters, see tsGeometryAwareNRoSy.h); mean deviation from the
// principal (constraint) direction at the constrained vertices below 10
// degrees. The cases that still miss a criterion are listed below and
// checked against their measured figures so that a regression
// shows; a listed case that starts to pass fails too (update the list).
TEST(GeometryAwareNRoSy, SharedMeshes)
{
  const char* env = std::getenv("TENSORSCOPE_DATA");
  const std::string dir = std::string(env ? env : TENSORSCOPE_SHARED_DATA_DIR) + "/meshes/";
  const char* files[] = { "sphere.obj", "bumpy.off", "bunny.off", "cow.off", "fandisk.off", "torus.obj",
    "rocker-arm2500.obj", "eight.off" };
  struct Miss
  {
    const char* File;
    int N;
    bool Distance, Alignment;
  };
  // None at present; add { file, N, distance, alignment } entries
  // for cases that miss.
  const std::vector<Miss> misses = {};
  // The raw singular triangles of the final field (what the singularity
  // filter shows): opposite-sign pairs closer than the clustering linkage
  // (2.5 mean edge lengths; OppositeSingularityPairs), as measured.
  // Step 8 (SmoothOppositePairs) removes those whose cancellation keeps the
  // clusters and their distance; step 9 (SwarmRounds) cancels the swarms that
  // hide singularities closer than d_sing and collapses those, where the
  // criteria and the deviation budget allow it (the cow keeps most of its
  // pairs: the collapse re-solves raise the deviation). With the default
  // CurvatureTensorSmoothing (2; with the raw tensors: cow 284 / 1387,
  // fandisk N = 6 9, rocker-arm 0 / 23), PairSmoothingHolonomy (3; with
  // the true transport in steps 8-9: bunny N = 6 2, cow 93 / 314, fandisk
  // N = 6 58, rocker-arm 1 / 5) and PairSmoothingCascade (without it: bunny
  // N = 6 2, cow 68 / 167) and SwarmAccumulate (step 15; without it:
  // fandisk N = 6 62) and PeriodJumpCancellation (step 16; without it:
  // bunny N = 6 1, cow 50 / 82, fandisk N = 6 36, rocker-arm N = 6 2).
  // Exact, so that a regression, or a fix, shows:
  // update the list and docs/nrosy-design.md together.
  struct Pairs
  {
    const char* File;
    int N;
    size_t Count;
  };
  const Pairs pairs[] = { { "sphere.obj", 4, 0 }, { "sphere.obj", 6, 0 }, { "bumpy.off", 4, 0 }, { "bumpy.off", 6, 0 },
    { "bunny.off", 4, 0 }, { "bunny.off", 6, 0 }, { "cow.off", 4, 27 },
    { "cow.off", 6, 62 }, { "fandisk.off", 4, 0 }, { "fandisk.off", 6, 4 },
    { "torus.obj", 4, 0 }, { "torus.obj", 6, 0 }, { "rocker-arm2500.obj", 4, 0 },
    { "rocker-arm2500.obj", 6, 0 }, { "eight.off", 4, 0 }, { "eight.off", 6, 0 } };
  // Under AddressSanitizer (CoreTestScale < 1) only the small meshes: the
  // large ones take minutes in a sanitized Debug build.
  const char* large[] = { "bunny.off", "cow.off", "fandisk.off", "rocker-arm2500.obj", "eight.off" };
  const bool all = tstest::CoreTestScale() >= 1.0;
  int tested = 0;
  for (const char* file : files)
  {
    tensorscope::TriangleMesh mesh;
    const std::string path = dir + file;
    if (!std::ifstream(path) ||
      (!all && std::find_if(std::begin(large), std::end(large), [&](const char* l) {
        return std::strcmp(l, file) == 0;
      }) != std::end(large)))
    {
      continue;
    }
    const bool obj = path.substr(path.size() - 4) == ".obj";
    ASSERT_TRUE(obj ? ReadObj(path, mesh) : ReadOff(path, mesh)) << file;
    ASSERT_EQ(mesh.Build(), "");
    tensorscope::RoSyConnection frames;
    frames.Build(mesh);
    for (int n : { 4, 6 })
    {
      tensorscope::GeometryAwareOptions opt;
      opt.N = n;
      const auto res = tensorscope::GeometryAwareField(mesh, frames, opt);
      ASSERT_EQ(res.Error, "") << file;
      ++tested;
      const auto sings = tensorscope::FindSingularities(mesh, frames, res.Final);
      EXPECT_EQ(IndexSum(sings), n * mesh.EulerCharacteristic()) << file << " N=" << n;
      const size_t opposite =
        tensorscope::OppositeSingularityPairs(mesh, sings, opt.ClusterLinkage * mesh.MeanEdgeLength()).size();
      const auto listed = std::find_if(std::begin(pairs), std::end(pairs),
        [&](const Pairs& p) { return std::string(p.File) == file && p.N == n; });
      ASSERT_NE(listed, std::end(pairs)) << file << " N=" << n << ": list its opposite pairs";
      EXPECT_EQ(opposite, listed->Count) << file << " N=" << n << ": opposite-sign singular triangles within "
                                         << opt.ClusterLinkage << " mean edge lengths (" << sings.size()
                                         << " singular triangles)";
      if (res.Collapses > 0)
      {
        EXPECT_LT(res.FinalSingularities, res.InitialSingularities) << file << " N=" << n;
      }
      else
      {
        EXPECT_EQ(res.FinalSingularities, res.InitialSingularities) << file << " N=" << n;
      }
      const double dev = MeanConstraintDeviation(res, n);
      EXPECT_NEAR(res.MeanDeviation, dev, 1e-9) << file << " N=" << n;
      bool distanceMiss = false, alignmentMiss = false;
      for (const auto& m : misses)
      {
        if (std::string(m.File) == file && m.N == n)
        {
          distanceMiss = m.Distance;
          alignmentMiss = m.Alignment;
        }
      }
      const bool distanceOk = res.MinimumFinalDistance >= res.SingularityDistance;
      const bool alignmentOk = dev < 10.0;
      EXPECT_NE(distanceOk, distanceMiss) << file << " N=" << n << ": min distance " << res.MinimumFinalDistance
                                          << " / d_sing " << res.SingularityDistance;
      EXPECT_NE(alignmentOk, alignmentMiss) << file << " N=" << n << ": mean deviation " << dev << " deg";
      // Known misses must not get much worse than measured.
      EXPECT_LT(dev, 25.0) << file << " N=" << n;
      // Against the raw (unsmoothed) principal directions at the same
      // vertices: reported, bounded by the deviation plus what the smoothing
      // moved the constraints.
      std::printf("[ info ] %s N=%d: deviation %.2f deg, from the raw directions %.2f deg (constraints %.2f deg "
                  "from them)\n",
        file, n, dev, res.RawMeanDeviation, res.RawConstraintDeviation);
      EXPECT_LE(res.RawMeanDeviation, dev + res.RawConstraintDeviation + 1e-9) << file << " N=" << n;
      EXPECT_LT(res.RawMeanDeviation, 20.0) << file << " N=" << n;
    }
  }
  if (tested == 0)
  {
    GTEST_SKIP() << "TENSORSCOPE_DATA/meshes not available";
  }
  // The open mesh is refused.
  tensorscope::TriangleMesh open;
  if (ReadObj(dir + "chipped-torus.obj", open))
  {
    ASSERT_EQ(open.Build(), "");
    tensorscope::RoSyConnection frames;
    frames.Build(open);
    const auto res = tensorscope::GeometryAwareField(open, frames, tensorscope::GeometryAwareOptions());
    EXPECT_NE(res.Error.find("open"), std::string::npos) << res.Error;
  }
}

// OppositeSingularityPairs: a +1 and a -1 triangle side by side are a pair,
// the same two far apart are not, two same-sign neighbours are not.
TEST(GeometryAwareNRoSy, OppositePairs)
{
  const tensorscope::TriangleMesh mesh = Built(tensorscope::MakeSphere(4, 1.0));
  const int a = tensorscope::NearestTriangle(mesh, Eigen::Vector3d(1.0, 0.0, 0.0));
  const int b = mesh.Neighbour[a][0];
  const int c = tensorscope::NearestTriangle(mesh, Eigen::Vector3d(-1.0, 0.0, 0.0));
  std::vector<tensorscope::RoSySingularity> s(3);
  s[0].Triangle = a;
  s[0].IndexNumerator = 1;
  s[1].Triangle = b;
  s[1].IndexNumerator = -1;
  s[2].Triangle = c;
  s[2].IndexNumerator = -1;
  const double linkage = 2.5 * mesh.MeanEdgeLength();
  const auto p = tensorscope::OppositeSingularityPairs(mesh, s, linkage);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], std::make_pair(0, 1));
  s[1].IndexNumerator = 1;
  EXPECT_TRUE(tensorscope::OppositeSingularityPairs(mesh, s, linkage).empty());
}

// ../shared/data/meshes/@p file (TENSORSCOPE_DATA; .off or .obj); false
// when absent.
bool ReadSharedMesh(const std::string& file, tensorscope::TriangleMesh& mesh)
{
  const char* env = std::getenv("TENSORSCOPE_DATA");
  const std::string path = std::string(env ? env : TENSORSCOPE_SHARED_DATA_DIR) + "/meshes/" + file;
  const bool obj = path.size() > 4 && path.substr(path.size() - 4) == ".obj";
  return std::ifstream(path) && (obj ? ReadObj(path, mesh) : ReadOff(path, mesh));
}

// A shared mesh with its frames and the clustering linkage of the
// geometry-aware defaults (2.5 mean edge lengths).
struct SharedCase
{
  tensorscope::TriangleMesh Mesh;
  tensorscope::RoSyConnection Frames;
  double Linkage = 0.0;
  /// Opposite pairs of singular triangles of @p f within the linkage.
  size_t Pairs(const tensorscope::RoSyField& f) const
  {
    return tensorscope::OppositeSingularityPairs(Mesh, tensorscope::FindSingularities(Mesh, Frames, f), Linkage)
      .size();
  }
};

// ../shared/data/meshes/@p file into @p c; false when absent.
bool LoadSharedCase(const std::string& file, SharedCase& c)
{
  if (!ReadSharedMesh(file, c.Mesh))
  {
    return false;
  }
  EXPECT_EQ(c.Mesh.Build(), "");
  c.Frames.Build(c.Mesh);
  c.Linkage = 2.5 * c.Mesh.MeanEdgeLength();
  return true;
}

// ../shared/data/meshes/bumpy.off; false when absent.
bool ReadBumpy(tensorscope::TriangleMesh& mesh)
{
  return ReadSharedMesh("bumpy.off", mesh);
}

// Step 8 on bumpy (fast): without it the final field holds opposite
// singular triangles side by side (N = 4: 25 pairs, N = 6: 2, with the raw
// curvature tensors, CurvatureTensorSmoothing 0; N = 6 with the default
// smoothing: 212); with it none, and the four criteria still hold. With
// step 8's smoothing under the true transport (PairSmoothingHolonomy 0),
// where it was measured.
TEST(GeometryAwareNRoSy, SmoothOppositePairsOnBumpy)
{
  tensorscope::TriangleMesh mesh;
  if (!ReadBumpy(mesh))
  {
    GTEST_SKIP() << "bumpy.off not available";
  }
  ASSERT_EQ(mesh.Build(), "");
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  const double linkage = 2.5 * mesh.MeanEdgeLength();
  for (int n : { 4, 6 })
  {
    tensorscope::GeometryAwareOptions opt;
    opt.N = n;
    opt.CurvatureTensorSmoothing = 0;
    opt.PairSmoothingHolonomy = 0; // the true transport, where it was measured
    opt.PairSmoothingCascade.clear();
    opt.SmoothOppositePairs = false;
    const auto off = tensorscope::GeometryAwareField(mesh, frames, opt);
    ASSERT_EQ(off.Error, "");
    EXPECT_EQ(off.PairSmoothings, 0);
    const auto offPairs =
      tensorscope::OppositeSingularityPairs(mesh, tensorscope::FindSingularities(mesh, frames, off.Final), linkage);
    EXPECT_EQ(offPairs.size(), n == 4 ? 25u : 2u) << "N=" << n;
    opt.SmoothOppositePairs = true;
    const auto on = tensorscope::GeometryAwareField(mesh, frames, opt);
    ASSERT_EQ(on.Error, "");
    const auto sings = tensorscope::FindSingularities(mesh, frames, on.Final);
    EXPECT_TRUE(tensorscope::OppositeSingularityPairs(mesh, sings, linkage).empty()) << "N=" << n;
    EXPECT_GT(on.PairSmoothings, 0) << "N=" << n;
    EXPECT_LT(sings.size(), tensorscope::FindSingularities(mesh, frames, off.Final).size()) << "N=" << n;
    EXPECT_EQ(IndexSum(sings), 2 * n);
    EXPECT_LT(on.FinalSingularities, on.InitialSingularities);
    EXPECT_GE(on.MinimumFinalDistance, on.SingularityDistance);
    EXPECT_LT(on.MeanDeviation, 10.0);
    // Only the smoothed regions changed: the initial field is the same.
    EXPECT_EQ(on.Initial.W, off.Initial.W);
  }
}

// CurvatureTensorSmoothing on bumpy (fast): 0 gives the raw tensors (the
// deviation from the raw directions is the deviation); with smoothing the
// constraints are the directions of SmoothCurvature, the hard-constrained
// initial field deviates from the raw ones by exactly what the smoothing
// moved them, and the criteria hold.
TEST(GeometryAwareNRoSy, CurvatureTensorSmoothingOnBumpy)
{
  tensorscope::TriangleMesh mesh;
  if (!ReadBumpy(mesh))
  {
    GTEST_SKIP() << "bumpy.off not available";
  }
  ASSERT_EQ(mesh.Build(), "");
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  for (int n : { 4, 6 })
  {
    tensorscope::GeometryAwareOptions opt;
    opt.N = n;
    opt.CurvatureTensorSmoothing = 0;
    const auto raw = tensorscope::GeometryAwareField(mesh, frames, opt);
    ASSERT_EQ(raw.Error, "");
    EXPECT_EQ(raw.RawMeanDeviation, raw.MeanDeviation) << "N=" << n;
    EXPECT_EQ(raw.RawConstraintDeviation, 0.0) << "N=" << n;
    opt.CurvatureTensorSmoothing = 2;
    const auto res = tensorscope::GeometryAwareField(mesh, frames, opt);
    ASSERT_EQ(res.Error, "");
    const auto smoothed =
      tensorscope::SmoothCurvature(mesh, frames, tensorscope::ComputeCurvature(mesh, frames), 2);
    int constrained = 0;
    for (int v = 0; v < mesh.NumberOfPoints(); ++v)
    {
      EXPECT_EQ(res.Curvature[v].Theta, smoothed[v].Theta);
      if (res.Constrained[v])
      {
        ++constrained;
        const double turn = smoothed[v].Phi > 0.0 ? 0.0 : 0.5 * RoSyPi;
        EXPECT_NEAR(std::abs(res.ConstraintValue[v] - std::polar(1.0, n * (smoothed[v].Theta + turn))), 0.0, 1e-12);
      }
    }
    EXPECT_GT(constrained, 100) << "N=" << n;
    EXPECT_GT(res.RawConstraintDeviation, 0.0) << "N=" << n;
    EXPECT_NEAR(tensorscope::ConstraintDeviation(res.Constrained, res.RawConstraintValue, n, res.Initial),
      res.RawConstraintDeviation, 1e-6) << "N=" << n;
    EXPECT_EQ(IndexSum(tensorscope::FindSingularities(mesh, frames, res.Final)), 2 * n);
    EXPECT_LT(res.FinalSingularities, res.InitialSingularities);
    EXPECT_GE(res.MinimumFinalDistance, res.SingularityDistance);
    EXPECT_LT(res.MeanDeviation, 10.0);
    EXPECT_LT(res.RawMeanDeviation, 10.0);
  }
}

// Two of the alignment's options on bumpy N = 6 (fast), as documented:
// AlignmentCancelsPairs off cancels nothing (default: 7 tight pairs
// cancelled), AlignmentHard keeps hard constraints (the kept weight is
// infinite); both keep the criteria. (AlignmentAddsSingularities,
// AlignmentRounds, ConeHolonomy and AlignmentConeHolonomy change nothing on
// bumpy, the sphere or eight: they act on the larger meshes only.) With the
// raw curvature tensors (CurvatureTensorSmoothing 0), where these figures
// were measured.
TEST(GeometryAwareNRoSy, AlignmentOptionsOnBumpy)
{
  tensorscope::TriangleMesh mesh;
  if (!ReadBumpy(mesh))
  {
    GTEST_SKIP() << "bumpy.off not available";
  }
  ASSERT_EQ(mesh.Build(), "");
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  tensorscope::GeometryAwareOptions opt;
  opt.N = 6;
  opt.CurvatureTensorSmoothing = 0;
  const auto base = tensorscope::GeometryAwareField(mesh, frames, opt);
  ASSERT_EQ(base.Error, "");
  EXPECT_EQ(base.Cancellations, 7);
  EXPECT_EQ(base.AlignmentWeight, 1.0);
  auto criteria = [&](const tensorscope::GeometryAwareResult& r, const char* what) {
    EXPECT_EQ(IndexSum(tensorscope::FindSingularities(mesh, frames, r.Final)), 12) << what;
    EXPECT_LT(r.FinalSingularities, r.InitialSingularities) << what;
    EXPECT_GE(r.MinimumFinalDistance, r.SingularityDistance) << what;
    EXPECT_LT(r.MeanDeviation, 10.0) << what;
  };
  criteria(base, "default");
  tensorscope::GeometryAwareOptions o = opt;
  o.AlignmentCancelsPairs = false;
  const auto noCancel = tensorscope::GeometryAwareField(mesh, frames, o);
  ASSERT_EQ(noCancel.Error, "");
  EXPECT_EQ(noCancel.Cancellations, 0);
  EXPECT_NE(noCancel.Final.W, base.Final.W);
  criteria(noCancel, "AlignmentCancelsPairs off");
  o = opt;
  o.AlignmentHard = true;
  const auto hard = tensorscope::GeometryAwareField(mesh, frames, o);
  ASSERT_EQ(hard.Error, "");
  EXPECT_TRUE(std::isinf(hard.AlignmentWeight));
  EXPECT_NE(hard.Final.W, base.Final.W);
  criteria(hard, "AlignmentHard");
}

// Step 9 (SwarmRounds) on rocker-arm2500 N = 4 (fast, about 0.5 s a run):
// step 8 alone leaves 4 opposite pairs (a swarm whose cancellation brings two
// same-sign singularities closer than d_sing); step 9 cancels them, collapses
// what they hid and leaves none, with the four criteria kept. SwarmDeviation
// below the deviation step 9 would reach keeps the field of step 8, bit for
// bit. With the raw curvature tensors (CurvatureTensorSmoothing 0) and the
// true transport in steps 8-9 (PairSmoothingHolonomy 0): with the default
// tensor smoothing step 8 leaves 1 pair there, which step 9 keeps (none
// with the default PairSmoothingHolonomy).
TEST(GeometryAwareNRoSy, SwarmRoundsOnRockerArm)
{
  SharedCase c;
  if (!LoadSharedCase("rocker-arm2500.obj", c))
  {
    GTEST_SKIP() << "rocker-arm2500.obj not available";
  }
  const auto& mesh = c.Mesh;
  const auto& frames = c.Frames;
  auto pairs = [&](const tensorscope::GeometryAwareResult& r) { return c.Pairs(r.Final); };
  tensorscope::GeometryAwareOptions opt;
  opt.N = 4;
  opt.CurvatureTensorSmoothing = 0;
  opt.PairSmoothingHolonomy = 0; // the true transport, where it was measured
  opt.PairSmoothingCascade.clear();
  opt.PeriodJumpCancellation = false; // step 9 alone
  opt.SwarmRounds = 0;
  const auto off = tensorscope::GeometryAwareField(mesh, frames, opt);
  ASSERT_EQ(off.Error, "");
  EXPECT_EQ(off.SwarmRounds, 0);
  EXPECT_GT(off.PairSmoothings, 0);
  EXPECT_EQ(pairs(off), 4u);
  opt.SwarmRounds = tensorscope::GeometryAwareOptions().SwarmRounds;
  const auto on = tensorscope::GeometryAwareField(mesh, frames, opt);
  ASSERT_EQ(on.Error, "");
  EXPECT_GE(on.SwarmRounds, 1);
  EXPECT_EQ(pairs(on), 0u);
  EXPECT_GT(on.Collapses, off.Collapses); // the exposed singularities merged
  EXPECT_EQ(IndexSum(tensorscope::FindSingularities(mesh, frames, on.Final)), 0); // chi = 0
  EXPECT_LT(on.FinalSingularities, on.InitialSingularities);
  EXPECT_LE(on.FinalSingularities, off.FinalSingularities);
  EXPECT_GE(on.MinimumFinalDistance, on.SingularityDistance);
  EXPECT_LT(on.MeanDeviation, 10.0);
  EXPECT_LT(on.MeanDeviation, off.MeanDeviation + opt.PairSmoothingDeviation);
  EXPECT_EQ(on.Initial.W, off.Initial.W);
  // SwarmDeviation: an iteration above it is not kept.
  opt.SwarmDeviation = 0.5 * (off.MeanDeviation + on.MeanDeviation);
  ASSERT_LT(off.MeanDeviation, on.MeanDeviation);
  const auto capped = tensorscope::GeometryAwareField(mesh, frames, opt);
  ASSERT_EQ(capped.Error, "");
  EXPECT_EQ(capped.SwarmRounds, 0);
  EXPECT_EQ(capped.Final.W, off.Final.W);
}

// PairSmoothingHolonomy (step 13, about 1 s): the cow N = 4 with step 8's
// smoothing under the true transport (PairSmoothingHolonomy 0, as before,
// without the cascade of step 14) keeps 93 opposite pairs, and smoothing that field once more under the true
// transport cancels none (the smooth field is singular at the triangles with
// N |H_t| > pi). Under the connection of the holonomy diffused by 3 steps the
// same call cancels pairs in 6 regions (93 -> 48) with the criteria kept.
TEST(GeometryAwareNRoSy, PairSmoothingHolonomyOnCow)
{
  SharedCase c;
  if (!LoadSharedCase("cow.off", c))
  {
    GTEST_SKIP() << "cow.off not available";
  }
  const auto& mesh = c.Mesh;
  const auto& frames = c.Frames;
  const double linkage = c.Linkage;
  const int n = 4;
  auto pairs = [&](const tensorscope::RoSyField& f) { return c.Pairs(f); };
  tensorscope::GeometryAwareOptions opt;
  opt.N = n;
  opt.PairSmoothingHolonomy = 0;
  opt.PairSmoothingCascade.clear();
  opt.PeriodJumpCancellation = false; // steps 8-9 alone
  const auto res = tensorscope::GeometryAwareField(mesh, frames, opt);
  ASSERT_EQ(res.Error, "");
  ASSERT_EQ(pairs(res.Final), 93u);
  std::vector<std::vector<int>> vertexTriangles(mesh.NumberOfPoints());
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    for (int v : mesh.Triangles[t])
    {
      vertexTriangles[v].push_back(t);
    }
  }
  tensorscope::RelaxationOptions ropt;
  ropt.N = n;
  auto smooth = [&](const std::vector<double>* connection, tensorscope::RoSyField& f) {
    return tensorscope::SmoothOppositeSingularityPairs(mesh, frames, ropt, vertexTriangles, linkage,
      res.SingularityDistance, opt.PairSmoothingRings, res.InitialSingularities - 1, res.Constrained,
      res.ConstraintValue, opt.PairSmoothingDeviation, f, connection);
  };
  tensorscope::RoSyField same = res.Final;
  EXPECT_EQ(smooth(nullptr, same), 0);
  EXPECT_EQ(same.W, res.Final.W);
  const std::vector<double> diffused = tensorscope::ConnectionForCurvature(
    mesh, frames, tensorscope::SmoothedHolonomy(mesh, frames, 3));
  tensorscope::RoSyField cancelled = res.Final;
  EXPECT_EQ(smooth(&diffused, cancelled), 6);
  EXPECT_EQ(pairs(cancelled), 48u);
  const auto sings = tensorscope::FindSingularities(mesh, frames, cancelled);
  EXPECT_EQ(IndexSum(sings), n * mesh.EulerCharacteristic());
  double minDistance = 0.0;
  EXPECT_LT(tensorscope::ClusterLayout(mesh, sings, linkage, minDistance), static_cast<size_t>(res.InitialSingularities));
  EXPECT_GE(minDistance, res.SingularityDistance);
  EXPECT_LT(tensorscope::ConstraintDeviation(res.Constrained, res.ConstraintValue, n, cancelled), 10.0);
}

// PairSmoothingCascade (step 14, two runs, 4-5.5 s on the loaded 2-core
// machine): on the cow N = 4 steps 8-9
// under the diffused holonomy leave 68 opposite pairs; step 8 once more
// under the holonomy diffused by 10, 5, 2, 1 steps and the true transport
// leaves 50, with the criteria kept; the initial field is the same.
TEST(GeometryAwareNRoSy, PairSmoothingCascadeOnCow)
{
  SharedCase c;
  if (!LoadSharedCase("cow.off", c))
  {
    GTEST_SKIP() << "cow.off not available";
  }
  const auto& mesh = c.Mesh;
  const auto& frames = c.Frames;
  const int n = 4;
  auto pairs = [&](const tensorscope::RoSyField& f) { return c.Pairs(f); };
  tensorscope::GeometryAwareOptions opt;
  opt.N = n;
  opt.PairSmoothingCascade.clear();
  opt.PeriodJumpCancellation = false; // step 14 alone
  const auto off = tensorscope::GeometryAwareField(mesh, frames, opt);
  ASSERT_EQ(off.Error, "");
  EXPECT_EQ(pairs(off.Final), 68u);
  opt.PairSmoothingCascade = tensorscope::GeometryAwareOptions().PairSmoothingCascade;
  ASSERT_FALSE(opt.PairSmoothingCascade.empty());
  const auto on = tensorscope::GeometryAwareField(mesh, frames, opt);
  ASSERT_EQ(on.Error, "");
  EXPECT_EQ(pairs(on.Final), 50u);
  EXPECT_GT(on.PairSmoothings, off.PairSmoothings);
  EXPECT_EQ(on.Initial.W, off.Initial.W);
  EXPECT_EQ(IndexSum(tensorscope::FindSingularities(mesh, frames, on.Final)), n * mesh.EulerCharacteristic());
  EXPECT_LT(on.FinalSingularities, on.InitialSingularities);
  EXPECT_GE(on.MinimumFinalDistance, on.SingularityDistance);
  EXPECT_LT(on.MeanDeviation, 10.0);
}

// SpreadDiskZeros (step 4, fast): two antipodal nodes of index 4/4 on a
// sphere (their sum is 2 chi), the whole sphere re-solved. The sampled
// element of a disk aliases on its inner rings: 16 singular triangles, 12 of
// index +1/4 and 4 of index -1/4, 24 opposite pairs. The spiral of
// SpiralDiskElement gives the 8 first-order zeros of index +1/4 and no pair,
// still two clusters of index 4/4. N = 6, two nodes of 6/6: fewer pairs
// (54 -> 12), the same two clusters.
// PeriodJumpCancellation (step 16, two runs of about 1 s): rocker-arm2500
// N = 6 keeps 2 opposite pairs after steps 8-15; step 16, which runs last,
// cancels both on the angles (the second together with a pair at twice the
// linkage: cancelled alone it brings two clusters closer than d_sing) and
// leaves every other singular triangle where it was, with the criteria
// kept.
TEST(GeometryAwareNRoSy, PeriodJumpCancellationOnRockerArm)
{
  SharedCase c;
  if (!LoadSharedCase("rocker-arm2500.obj", c))
  {
    GTEST_SKIP() << "rocker-arm2500.obj not available";
  }
  const auto& mesh = c.Mesh;
  const auto& frames = c.Frames;
  tensorscope::GeometryAwareOptions opt;
  opt.N = 6;
  ASSERT_TRUE(opt.PeriodJumpCancellation);
  opt.PeriodJumpCancellation = false;
  const auto off = tensorscope::GeometryAwareField(mesh, frames, opt);
  ASSERT_EQ(off.Error, "");
  EXPECT_EQ(off.PeriodJumpCancellations, 0);
  opt.PeriodJumpCancellation = true;
  const auto on = tensorscope::GeometryAwareField(mesh, frames, opt);
  ASSERT_EQ(on.Error, "");
  std::vector<int> before, after;
  const auto s0 = tensorscope::FindSingularities(mesh, frames, off.Final, &before);
  const auto s1 = tensorscope::FindSingularities(mesh, frames, on.Final, &after);
  EXPECT_EQ(c.Pairs(off.Final), 2u);
  EXPECT_EQ(c.Pairs(on.Final), 0u);
  EXPECT_EQ(on.PeriodJumpCancellations, 2);
  // Exactly three +1/6 and three -1/6 triangles gone (the two pairs and the
  // one at twice the linkage); every other one unchanged.
  int gone = 0, moved = 0, plus = 0;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    if (after[t] != before[t])
    {
      gone += after[t] == 0 && std::abs(before[t]) == 1;
      plus += before[t] == 1;
      ++moved;
    }
  }
  EXPECT_EQ(gone, 6);
  EXPECT_EQ(moved, 6);
  EXPECT_EQ(plus, 3);
  EXPECT_EQ(s1.size() + 6, s0.size());
  EXPECT_EQ(IndexSum(s1), 0); // chi = 0
  EXPECT_EQ(on.FinalSingularities + 1, off.FinalSingularities); // the +-1 clusters at twice the linkage
  EXPECT_LT(on.FinalSingularities, on.InitialSingularities);
  EXPECT_GE(on.MinimumFinalDistance, on.SingularityDistance);
  EXPECT_LT(on.MeanDeviation, 10.0);
  EXPECT_EQ(on.Initial.W, off.Initial.W);
}

TEST(GeometryAwareNRoSy, SpreadDiskZerosOnSphere)
{
  const tensorscope::TriangleMesh mesh = Built(tensorscope::MakeSphere(4, 1.0));
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  const int np = mesh.NumberOfPoints();
  std::vector<std::vector<int>> vertexTriangles(np);
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    for (int v : mesh.Triangles[t])
    {
      vertexTriangles[v].push_back(t);
    }
  }
  const double linkage = 2.5 * mesh.MeanEdgeLength();
  const int a = tensorscope::NearestTriangle(mesh, Eigen::Vector3d(0.1, 0.2, 1.0).normalized());
  const int b = tensorscope::NearestTriangle(mesh, Eigen::Vector3d(-0.1, 0.1, -1.0).normalized());
  struct Result
  {
    size_t Raw = 0, Negative = 0, Pairs = 0;
    std::vector<tensorscope::SingularityNode> Clusters;
  };
  auto run = [&](int n, bool spread) {
    tensorscope::GeometryAwareOptions opt;
    opt.N = n;
    opt.SpreadDiskZeros = spread;
    tensorscope::RelaxationOptions ropt;
    ropt.N = n;
    tensorscope::RoSyField current;
    current.W.assign(np, { 1.0, 0.0 });
    const std::vector<tensorscope::SingularityNode> nodes = { { a, n }, { b, n } };
    std::vector<char> all(np, 1), region;
    tensorscope::RoSyField out;
    EXPECT_EQ(tensorscope::ResolveAroundNodes(mesh, frames, ropt, opt, 10.0, vertexTriangles, nodes, { a, b }, {}, {},
                0.0, current, out, region, &all),
      "");
    const auto sings = tensorscope::FindSingularities(mesh, frames, out);
    Result r;
    r.Raw = sings.size();
    r.Negative = static_cast<size_t>(std::count_if(
      sings.begin(), sings.end(), [](const tensorscope::RoSySingularity& s) { return s.IndexNumerator < 0; }));
    r.Pairs = tensorscope::OppositeSingularityPairs(mesh, sings, linkage).size();
    r.Clusters = tensorscope::ClusterSingularities(mesh, sings, linkage);
    EXPECT_EQ(IndexSum(sings), 2 * n);
    return r;
  };
  const Result sampled = run(4, false), spiral = run(4, true);
  EXPECT_EQ(sampled.Raw, 16u);
  EXPECT_EQ(sampled.Negative, 4u);
  EXPECT_EQ(sampled.Pairs, 24u);
  EXPECT_EQ(spiral.Raw, 8u);
  EXPECT_EQ(spiral.Negative, 0u);
  EXPECT_EQ(spiral.Pairs, 0u);
  for (const Result* r : { &sampled, &spiral })
  {
    ASSERT_EQ(r->Clusters.size(), 2u);
    EXPECT_EQ(r->Clusters[0].Index, 4);
    EXPECT_EQ(r->Clusters[1].Index, 4);
  }
  const Result sampled6 = run(6, false), spiral6 = run(6, true);
  EXPECT_EQ(sampled6.Pairs, 54u);
  EXPECT_EQ(spiral6.Pairs, 12u);
  EXPECT_EQ(spiral6.Clusters.size(), 2u);
  // Nodes of order |k| <= 2 keep the sampled element, bit for bit.
  tensorscope::GeometryAwareOptions on;
  on.N = 4;
  on.SpreadDiskZeros = true;
  tensorscope::RelaxationOptions ropt;
  ropt.N = 4;
  tensorscope::RoSyField current, f0, f1;
  current.W.assign(np, { 1.0, 0.0 });
  std::vector<char> all(np, 1), region;
  const std::vector<tensorscope::SingularityNode> low = { { a, 2 }, { b, 2 }, { mesh.Neighbour[a][0], 2 },
    { mesh.Neighbour[b][0], 2 } };
  ASSERT_EQ(tensorscope::ResolveAroundNodes(mesh, frames, ropt, on, 10.0, vertexTriangles, low, { a, b }, {}, {}, 0.0,
              current, f1, region, &all),
    "");
  ASSERT_EQ(tensorscope::ResolveAroundNodes(mesh, frames, ropt, tensorscope::GeometryAwareOptions(), 10.0,
              vertexTriangles, low, { a, b }, {}, {}, 0.0, current, f0, region, &all),
    "");
  EXPECT_EQ(f0.W, f1.W);
}

// The clustering fix: a cancelled pair (index-0 node) leaves the singularity
// graph, so two singularities on either side of it are collapsed too.
TEST(GeometryAwareNRoSy, CancelledNodeLeavesTheGraph)
{
  const tensorscope::TriangleMesh mesh = Built(tensorscope::MakeSphere(4, 1.0));
  std::vector<double> gauss(mesh.NumberOfTriangles(), 1.0);
  const int a = tensorscope::NearestTriangle(mesh, Eigen::Vector3d(1.0, -0.05, 0.0).normalized());
  const int b = tensorscope::NearestTriangle(mesh, Eigen::Vector3d(1.0, 0.05, 0.0).normalized());
  const int c = tensorscope::NearestTriangle(mesh, Eigen::Vector3d(1.0, -0.35, 0.0).normalized());
  const int d = tensorscope::NearestTriangle(mesh, Eigen::Vector3d(1.0, 0.35, 0.0).normalized());
  // +1 and -1 close together (cancelled first), two +1 on either side of
  // them, about 0.7 apart: with d_sing 0.9 those two must end as one
  // index-2 node after two collapses (a kept index-0 node would take a
  // third collapse and stay in the graph).
  std::vector<tensorscope::SingularityNode> nodes = { { a, 1 }, { b, -1 }, { c, 1 }, { d, 1 } };
  std::vector<int> collapsed;
  const int k = tensorscope::CollapseSingularityGraph(mesh, gauss, 0.9, nodes, collapsed);
  EXPECT_EQ(k, 2);
  ASSERT_EQ(nodes.size(), 1u);
  EXPECT_EQ(nodes[0].Index, 2);
}

// Linkage clustering: same-sign singular triangles within the linkage form
// one singularity; farther ones stay apart.
TEST(GeometryAwareNRoSy, ClusterLinkage)
{
  const tensorscope::TriangleMesh mesh = Built(tensorscope::MakeSphere(4, 1.0));
  const int a = tensorscope::NearestTriangle(mesh, Eigen::Vector3d(1.0, 0.0, 0.0));
  const int b = tensorscope::NearestTriangle(mesh, Eigen::Vector3d(1.0, 0.2, 0.0).normalized());
  const int c = tensorscope::NearestTriangle(mesh, Eigen::Vector3d(-1.0, 0.0, 0.0));
  std::vector<tensorscope::RoSySingularity> s(3);
  s[0].Triangle = a;
  s[0].IndexNumerator = 1;
  s[1].Triangle = b;
  s[1].IndexNumerator = 1;
  s[2].Triangle = c;
  s[2].IndexNumerator = -1;
  const double h = mesh.MeanEdgeLength();
  EXPECT_EQ(tensorscope::ClusterSingularities(mesh, s, 0.0).size(), 3u);
  const auto cl = tensorscope::ClusterSingularities(mesh, s, 0.3);
  ASSERT_EQ(cl.size(), 2u) << "mean edge " << h;
  int sum2 = 0;
  for (const auto& x : cl)
  {
    sum2 += x.Index == 2;
  }
  EXPECT_EQ(sum2, 1);
}

TEST(GeometryAwareNRoSy, CurvatureConnectionHasTheTargetHolonomy)
{
  const tensorscope::TriangleMesh mesh = Built(tensorscope::MakeSphere(3, 1.0));
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  std::vector<double> target(mesh.NumberOfTriangles(), 0.0);
  std::vector<int> tris;
  for (int sx : { -1, 1 })
  {
    for (int sy : { -1, 1 })
    {
      for (int sz : { -1, 1 })
      {
        const int t = tensorscope::NearestTriangle(mesh, Eigen::Vector3d(sx, sy, sz).normalized());
        tris.push_back(t);
        target[t] = tensorscope::RoSyTwoPi / 4; // K-bar: 2 pi k / N with k = 1, N = 4
      }
    }
  }
  const auto conn = tensorscope::ConnectionForCurvature(mesh, frames, target);
  const auto h = tensorscope::TriangleHolonomy(mesh, conn);
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    EXPECT_NEAR(h[t], target[t], 1e-9);
  }
  tensorscope::RelaxationOptions opt;
  opt.N = 4;
  tensorscope::RoSyRelaxation relax(mesh, frames, opt, &conn);
  tensorscope::RoSyField field;
  ASSERT_EQ(relax.Solve({ { 0, { 1.0, 0.0 }, 0.0 } }, field), "");
  // The field behaves as if all curvature sat at the 8 triangles: exactly
  // one +1/4 singularity in each (a cube's corners).
  const auto sings = tensorscope::FindSingularities(mesh, frames, field);
  ASSERT_EQ(sings.size(), 8u);
  for (const auto& s : sings)
  {
    EXPECT_EQ(s.IndexNumerator, 1);
    EXPECT_NE(std::find(tris.begin(), tris.end(), s.Triangle), tris.end());
  }
}

TEST(GeometryAwareNRoSy, OpenOrDisconnectedMeshIsRefused)
{
  const tensorscope::TriangleMesh plane = Built(tensorscope::MakePlane(8, 1.0));
  tensorscope::RoSyConnection frames;
  frames.Build(plane);
  const auto res = tensorscope::GeometryAwareField(plane, frames, tensorscope::GeometryAwareOptions());
  EXPECT_NE(res.Error.find("open"), std::string::npos) << res.Error;
  EXPECT_TRUE(res.Final.W.empty());
}

} // namespace
