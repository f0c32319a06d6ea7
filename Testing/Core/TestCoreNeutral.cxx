// Unit tests of the neutral-surface core (tsNeutralSurface.h).
#include "tsNeutralSurface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace
{
using tensorscope::Matrix3;
using tensorscope::Vector3;
namespace ns = tensorscope::neutral;

Matrix3 RandomSymmetric(std::mt19937& rng)
{
  std::normal_distribution<double> g;
  Matrix3 m;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = i; j < 3; ++j)
    {
      m(i, j) = m(j, i) = g(rng);
    }
  }
  return m;
}

double DetDeviator(const Matrix3& t)
{
  return tensorscope::Deviator(t).determinant();
}
}

TEST(NeutralCore, BlossomIsTheDeterminantsPolarForm)
{
  std::mt19937 rng(1);
  for (int k = 0; k < 200; ++k)
  {
    const ns::Tensor6 a = ns::Components(RandomSymmetric(rng));
    const ns::Tensor6 b = ns::Components(RandomSymmetric(rng));
    const ns::Tensor6 c = ns::Components(RandomSymmetric(rng));
    EXPECT_NEAR(ns::DeterminantBlossom(a, a, a), ns::Determinant(a), 1e-12);
    EXPECT_NEAR(ns::DeterminantBlossom(a, b, c), ns::DeterminantBlossom(c, a, b), 1e-12);
    EXPECT_NEAR(ns::DeterminantBlossom(a, b, c), ns::DeterminantBlossom(b, a, c), 1e-12);
    // det(a + s b) = det a + 3 s F(a, a, b) + 3 s^2 F(a, b, b) + s^3 det b
    const double s = 0.37;
    const double expected = ns::Determinant(a) + 3 * s * ns::DeterminantBlossom(a, a, b) +
      3 * s * s * ns::DeterminantBlossom(a, b, b) + s * s * s * ns::Determinant(b);
    EXPECT_NEAR(ns::Determinant(a + s * b), expected, 1e-11);
  }
}

TEST(NeutralCore, BernsteinCoefficientsEvaluateTheCubic)
{
  using BB = tensorscope::bernstein::CubicTetrahedron;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 50; ++k)
  {
    Matrix3 t[4];
    ns::Tensor6 a[4];
    for (int i = 0; i < 4; ++i)
    {
      t[i] = RandomSymmetric(rng);
      a[i] = tensorscope::degenerate::detail::DeviatorComponents(t[i]);
    }
    const BB::Basis c = ns::DeterminantCoefficients(a);
    BB::Point l(u(rng), u(rng), u(rng), u(rng));
    l /= l.sum();
    const Matrix3 tl = l[0] * t[0] + l[1] * t[1] + l[2] * t[2] + l[3] * t[3];
    EXPECT_NEAR(BB::Evaluate(c, l)(0), DetDeviator(tl), 1e-10);
  }
}

TEST(NeutralCore, CullingIsSound)
{
  // A culled tetrahedron has no sign change of det(A) at dense samples.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int culled = 0, kept = 0;
  for (int k = 0; k < 3000; ++k)
  {
    const Matrix3 base = RandomSymmetric(rng);
    const double spread = 0.02 + 0.5 * u(rng);
    Matrix3 t[4];
    ns::Tensor6 a[4];
    for (int i = 0; i < 4; ++i)
    {
      t[i] = base + spread * RandomSymmetric(rng);
      a[i] = tensorscope::degenerate::detail::DeviatorComponents(t[i]);
    }
    const bool byBound = ns::CulledByBound(a);
    const bool byBB = ns::CulledByBernstein(a);
    if (!byBound && !byBB)
    {
      ++kept;
      continue;
    }
    ++culled;
    int positive = 0, negative = 0;
    for (int s = 0; s < 200; ++s)
    {
      Eigen::Vector4d l(u(rng), u(rng), u(rng), u(rng));
      l /= l.sum();
      const double f = DetDeviator(l[0] * t[0] + l[1] * t[1] + l[2] * t[2] + l[3] * t[3]);
      (f > 0 ? positive : negative) += 1;
    }
    EXPECT_TRUE(positive == 0 || negative == 0) << "culled tetrahedron " << k << " has a crossing";
  }
  EXPECT_GT(culled, 1000);
  EXPECT_GT(kept, 100);
}

// The voxel-shared Bernstein test decides exactly as the per-tetrahedron
// one for the 6 Kuhn tetrahedra of a voxel: corners of similar and of very
// different magnitudes (the tetrahedron's own scaling then differs from the
// voxel's by large powers of two), near-culled corners, and zero or
// non-finite corners.
TEST(NeutralCore, VoxelBernsteinDecidesAsEachTetrahedron)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  static const int permutations[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 },
    { 2, 0, 1 }, { 2, 1, 0 } };
  int culled = 0, kept = 0, decisions = 0;
  for (int k = 0; k < 4000; ++k)
  {
    const Matrix3 base = RandomSymmetric(rng);
    const double spread = k % 4 == 0 ? 1.0 : 0.01 + 0.3 * u(rng);
    ns::Tensor6 corner[8];
    for (int c = 0; c < 8; ++c)
    {
      corner[c] = tensorscope::degenerate::detail::DeviatorComponents(base + spread * RandomSymmetric(rng));
      if (k % 5 == 1 && c != 0)
      {
        corner[c] *= std::ldexp(1.0, -20 - static_cast<int>(30 * u(rng))); // tiny against corner 0
      }
    }
    if (k % 7 == 2)
    {
      // Corners along one nearly neutral deviator (det about -1e-10, BB
      // coefficients just beyond the margin in the tetrahedron's own
      // scaling) and a huge corner 3 that only two tetrahedra hold: the
      // other four see the voxel's scaling 2^20 times off their own.
      ns::Tensor6 d;
      d << 1.0, 1e-10 * (1.0 + u(rng)), -1.0, 0.0, 0.0, 0.0;
      for (int c = 0; c < 8; ++c)
      {
        corner[c] = (0.6 + 0.4 * u(rng)) * d;
      }
      corner[3] = std::ldexp(1.0, 20) * tensorscope::degenerate::detail::DeviatorComponents(RandomSymmetric(rng));
    }
    if (k % 97 == 3)
    {
      corner[k % 8].setZero();
    }
    if (k % 101 == 5)
    {
      corner[k % 8][2] = std::numeric_limits<double>::quiet_NaN();
    }
    ns::CornerBernstein bb;
    bb.Reset(corner, 8);
    for (const auto& p : permutations)
    {
      const int ids[4] = { 0, 1 << p[0], (1 << p[0]) | (1 << p[1]), 7 };
      const ns::Tensor6 a[4] = { corner[ids[0]], corner[ids[1]], corner[ids[2]], corner[ids[3]] };
      const bool expected = ns::CulledByBernstein(a);
      ASSERT_EQ(bb.Culled(ids), expected) << "voxel " << k;
      (expected ? culled : kept) += 1;
      ++decisions;
    }
  }
  EXPECT_EQ(decisions, 24000);
  EXPECT_GT(culled, 2000);
  EXPECT_GT(kept, 2000);
}

TEST(NeutralCore, LatticeOfTheMidpointSplit)
{
  for (int level = 0; level <= 3; ++level)
  {
    const ns::Lattice& lt = ns::Lattice::Get(level);
    const int n = 1 << level;
    EXPECT_EQ(static_cast<int>(lt.Points.size()), (n + 1) * (n + 2) * (n + 3) / 6);
    EXPECT_EQ(static_cast<int>(lt.Tets.size()), 1 << (3 * level));
    // The sub-tetrahedra tile the tetrahedron: volumes (in lattice units) sum to n^3.
    double volume = 0.0;
    for (const auto& t : lt.Tets)
    {
      Eigen::Matrix3d m;
      for (int v = 1; v < 4; ++v)
      {
        for (int k = 0; k < 3; ++k)
        {
          m(v - 1, k) = lt.Points[t[v]][k] - lt.Points[t[0]][k];
        }
      }
      EXPECT_NEAR(std::abs(m.determinant()), 1.0, 1e-12); // all of the same size
      volume += std::abs(m.determinant());
    }
    EXPECT_NEAR(volume, double(n * n * n), 1e-9);
  }
}

TEST(NeutralCore, EdgeRootIsOnTheCubic)
{
  std::mt19937 rng(4);
  int found = 0;
  for (int k = 0; k < 2000 && found < 200; ++k)
  {
    const ns::Tensor6 a = tensorscope::degenerate::detail::DeviatorComponents(RandomSymmetric(rng));
    const ns::Tensor6 b = tensorscope::degenerate::detail::DeviatorComponents(RandomSymmetric(rng));
    const double ga = ns::Determinant(a), gb = ns::Determinant(b);
    if ((ga >= 0) == (gb >= 0))
    {
      continue;
    }
    ++found;
    const double t = ns::EdgeRoot(a, b, ga, gb);
    ASSERT_GE(t, 0.0);
    ASSERT_LE(t, 1.0);
    const ns::Tensor6 m = (1 - t) * a + t * b;
    const double scale = std::pow(tensorscope::degenerate::detail::FrobeniusSquared(a) +
        tensorscope::degenerate::detail::FrobeniusSquared(b), 1.5);
    EXPECT_LT(std::abs(ns::Determinant(m)), 1e-13 * scale);
  }
  EXPECT_EQ(found, 200);
}

TEST(NeutralCore, NeighbouringTetrahedraAgreeOnTheirFace)
{
  // Two tetrahedra sharing face (p0, p1, p2), listed in different orders:
  // the surface points on that face are bit-identical, on the regular lattice
  // and with adaptive refinement (whose face points depend on the face only).
  struct Case
  {
    int Level;
    ns::Refinement Refine;
    double Facing; // the fraction of triangles facing the linear side (below)
  };
  const Case cases[] = { { 2, {}, 0.97 }, { 1, { 1e-3, 3 }, 0.9 }, { 0, { 1e-4, 4 }, 0.88 } };
  for (const Case& c : cases)
  {
  SCOPED_TRACE("level " + std::to_string(c.Level) + " refinement " + std::to_string(c.Refine.MaximumDepth));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int tested = 0, triangles = 0, agree = 0;
  for (int k = 0; k < 300; ++k)
  {
    Vector3 p[5];
    Matrix3 t[5];
    for (int i = 0; i < 5; ++i)
    {
      p[i] = Vector3(u(rng), u(rng), u(rng));
      t[i] = RandomSymmetric(rng);
    }
    p[4] = -p[3]; // other side (roughly)
    const Vector3 pa[4] = { p[0], p[1], p[2], p[3] };
    const Matrix3 ta[4] = { t[0], t[1], t[2], t[3] };
    const Vector3 pb[4] = { p[4], p[2], p[0], p[1] };
    const Matrix3 tb[4] = { t[4], t[2], t[0], t[1] };
    ns::TetrahedronSurface sa, sb;
    ns::Workspace ws;
    ns::ExtractInTetrahedron(pa, ta, c.Level, sa, ws, c.Refine);
    ns::ExtractInTetrahedron(pb, tb, c.Level, sb, ws, c.Refine);
    const Vector3 normal = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
    auto onFace = [&](const ns::TetrahedronSurface& s) {
      std::set<std::tuple<double, double, double>> out;
      for (const Vector3& x : s.Points)
      {
        if (std::abs((x - p[0]).dot(normal)) < 1e-12)
        {
          out.emplace(x[0], x[1], x[2]);
        }
      }
      return out;
    };
    const auto fa = onFace(sa), fb = onFace(sb);
    EXPECT_EQ(fa, fb);
    tested += fa.empty() ? 0 : 1;
    // Every point on the cubic; triangles face the linear side.
    for (std::size_t i = 0; i < sa.Points.size(); ++i)
    {
      EXPECT_LT(std::abs(DetDeviator(sa.Tensors[i])), 1e-10 * std::pow(sa.Tensors[i].norm(), 3) + 1e-14);
    }
    for (const auto& tri : sa.Triangles)
    {
      const Vector3 n = (sa.Points[tri[1]] - sa.Points[tri[0]]).cross(sa.Points[tri[2]] - sa.Points[tri[0]]);
      const Vector3 g = sa.Gradients[tri[0]] + sa.Gradients[tri[1]] + sa.Gradients[tri[2]];
      ++triangles;
      agree += n.dot(g) > 0.0 ? 1 : 0;
    }
  }
  EXPECT_GT(tested, 20);
  // Random tensors make a wildly curved cubic; still nearly every triangle
  // faces along the gradient (the linear side). Coarser lattices misorient
  // more (without refinement: level 2 98%, level 1 96%, level 0 90%), and
  // refinement, which splits exactly the strongly curved triangles, weights
  // them more: level 1 refined 91.8%, level 0 refined 90.3%.
  EXPECT_GT(agree, c.Facing * triangles) << agree << " of " << triangles;
  }
}

TEST(NeutralCore, RefinementSplitsCurvedEdgesOntoTheSurface)
{
  // det A = 1/4 - x^2 - y^2 (the cylinder of radius 1/2 about z) in one
  // tetrahedron: refinement brings every edge midpoint within the tolerance
  // (up to the depth limit), every new point lies on the cylinder, and a flat
  // surface (two planes) is left alone.
  Matrix3 t0 = Matrix3::Zero(), tx = Matrix3::Zero(), ty = Matrix3::Zero();
  t0.diagonal() << 1.0, -0.5, -0.5;
  tx.diagonal() << 0.0, 1.0, -1.0;
  ty(1, 2) = ty(2, 1) = 1.0;
  const Vector3 p[4] = { Vector3(0.3, 0.05, 0.0), Vector3(0.7, 0.05, 0.0), Vector3(0.3, 0.45, 0.0),
    Vector3(0.3, 0.05, 0.4) };
  Matrix3 t[4];
  for (int i = 0; i < 4; ++i)
  {
    t[i] = t0 + p[i][0] * tx + p[i][1] * ty;
  }
  auto worst = [](const ns::TetrahedronSurface& s) {
    double w = 0.0;
    for (const auto& tri : s.Triangles)
    {
      for (int k = 0; k < 3; ++k)
      {
        const Vector3 m = 0.5 * (s.Points[tri[k]] + s.Points[tri[(k + 1) % 3]]);
        w = std::max(w, std::abs(m.head<2>().norm() - 0.5));
      }
    }
    return w;
  };
  ns::Workspace ws;
  ns::TetrahedronSurface plain, refined;
  ns::ExtractInTetrahedron(p, t, 0, plain, ws);
  ns::ExtractInTetrahedron(p, t, 0, refined, ws, { 1e-4, 6 });
  EXPECT_GT(worst(plain), 5e-3);
  EXPECT_LT(worst(refined), 1e-4 * 1.01);
  EXPECT_GT(refined.Triangles.size(), 4 * plain.Triangles.size());
  for (const Vector3& x : refined.Points)
  {
    EXPECT_NEAR(x.head<2>().norm(), 0.5, 1e-12);
  }
  // det A = 1/4 - x^2: the plane x = 1/2 crosses the tetrahedron, flat,
  // nothing to split.
  Matrix3 planes[4];
  for (int i = 0; i < 4; ++i)
  {
    planes[i] = t0 + p[i][0] * tx;
  }
  ns::TetrahedronSurface flat, flatRefined;
  ns::ExtractInTetrahedron(p, planes, 0, flat, ws);
  ns::ExtractInTetrahedron(p, planes, 0, flatRefined, ws, { 1e-6, 6 });
  EXPECT_FALSE(flat.Triangles.empty());
  EXPECT_EQ(flat.Triangles.size(), flatRefined.Triangles.size());
}

TEST(NeutralCore, PointDataOnlyForTheKeptPoints)
{
  // Extraction without point data gives the same points and triangles, and
  // PointDataInTetrahedron gives each point the tensor and det gradient the
  // extraction would have stored (random cubic, lattice level 1, refined).
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ns::Workspace ws;
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial)
  {
    Vector3 p[4] = { Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(0, 0, 1) };
    for (auto& x : p)
    {
      x += 0.2 * Vector3(u(rng), u(rng), u(rng));
    }
    Matrix3 t[4];
    for (auto& m : t)
    {
      for (int i = 0; i < 3; ++i)
      {
        for (int j = i; j < 3; ++j)
        {
          m(i, j) = m(j, i) = u(rng);
        }
      }
    }
    ns::TetrahedronSurface full, bare;
    bare.WithPointData = false;
    ns::ExtractInTetrahedron(p, t, 1, full, ws, { 1e-3, 3 });
    ns::ExtractInTetrahedron(p, t, 1, bare, ws, { 1e-3, 3 });
    ASSERT_EQ(full.Points.size(), bare.Points.size());
    ASSERT_EQ(full.Triangles, bare.Triangles);
    EXPECT_TRUE(bare.Tensors.empty() && bare.Gradients.empty());
    ASSERT_EQ(full.Tensors.size(), full.Points.size());
    for (std::size_t i = 0; i < full.Points.size(); ++i)
    {
      EXPECT_EQ(full.Points[i], bare.Points[i]);
      Matrix3 tensor;
      Vector3 gradient;
      ns::PointDataInTetrahedron(p, t, bare.Points[i], tensor, gradient);
      EXPECT_LT((tensor - full.Tensors[i]).norm(), 1e-12 * (1.0 + full.Tensors[i].norm()));
      EXPECT_LT((gradient - full.Gradients[i]).norm(), 1e-10 * (1.0 + full.Gradients[i].norm()));
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
}

namespace
{
using BB = tensorscope::bernstein::CubicTetrahedron;

/// BB coefficients of a cubic f (of barycentric coordinates), interpolated
/// at the 20 domain points alpha / 3.
BB::Basis Interpolate(const std::function<double(const Eigen::Vector4d&)>& f)
{
  Eigen::Matrix<double, 20, 20> m;
  BB::Basis values;
  const auto& triple = BB::GetTables().Triple;
  for (int r = 0; r < BB::Size; ++r)
  {
    Eigen::Vector4d l = Eigen::Vector4d::Zero();
    for (int v : triple[r])
    {
      l[v] += 1.0 / 3.0;
    }
    m.row(r) = BB::BasisAt(l).transpose();
    values[r] = f(l);
  }
  return m.partialPivLu().solve(values);
}

/// Sign changes of f sampled densely along the segment a -> b.
int SignChanges(const BB::Basis& c, const Eigen::Vector4d& a, const Eigen::Vector4d& b)
{
  int changes = 0;
  double previous = BB::BasisAt(a).dot(c);
  for (int i = 1; i <= 400; ++i)
  {
    const double s = i / 400.0;
    const double v = BB::BasisAt((1.0 - s) * a + s * b).dot(c);
    changes += (v >= 0.0) != (previous >= 0.0) ? 1 : 0;
    previous = v;
  }
  return changes;
}
}

TEST(NeutralCore, SheetTestOfAPatches)
{
  using ns::SheetTest;
  auto plane = [](const Eigen::Vector4d& l) { return l[0] - 0.25; };
  auto slab = [](const Eigen::Vector4d& l) { return l[0] + l[1] - 0.5; };
  auto twoPlanes = [](const Eigen::Vector4d& l) { return (l[0] - 0.3) * (l[0] - 0.7); };
  // A small ball about the centroid (barycentric distance), inside.
  auto ball = [](const Eigen::Vector4d& l) {
    return (l - Eigen::Vector4d::Constant(0.25)).squaredNorm() - 0.01;
  };
  EXPECT_EQ(ns::ClassifySheet(Interpolate(plane)), SheetTest::SingleSheet);
  EXPECT_EQ(ns::ClassifySheet(Interpolate(slab)), SheetTest::SingleSheet); // four-sided
  EXPECT_EQ(ns::ClassifySheet(Interpolate(twoPlanes)), SheetTest::Unknown);
  EXPECT_EQ(ns::ClassifySheet(Interpolate(ball)), SheetTest::Unknown);
  EXPECT_EQ(ns::ClassifySheet(BB::Basis::Constant(2.0)), SheetTest::Empty);
  EXPECT_EQ(ns::ClassifySheet(BB::Basis::Constant(-1.0)), SheetTest::Empty);

  // Soundness on random cubics near a plane: SingleSheet means at most one
  // root on every edge, and each side of the zero set connected, sampled on
  // the lattice of step 1/12 (corners of one sign: no other sign at all);
  // Empty means one sign. And the test does certify most of them.
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  constexpr int M = 12;
  std::vector<std::array<int, 4>> lattice;
  for (int i = 0; i <= M; ++i)
  {
    for (int j = 0; i + j <= M; ++j)
    {
      for (int k = 0; i + j + k <= M; ++k)
      {
        lattice.push_back({ i, j, k, M - i - j - k });
      }
    }
  }
  std::map<std::array<int, 4>, int> id;
  for (std::size_t p = 0; p < lattice.size(); ++p)
  {
    id[lattice[p]] = static_cast<int>(p);
  }
  // Neighbours on the lattice: one unit moved between two coordinates.
  std::vector<std::vector<int>> neighbours(lattice.size());
  for (std::size_t p = 0; p < lattice.size(); ++p)
  {
    for (int a = 0; a < 4; ++a)
    {
      for (int b = 0; b < 4; ++b)
      {
        auto q = lattice[p];
        if (a != b && q[a] > 0)
        {
          --q[a];
          ++q[b];
          neighbours[p].push_back(id[q]);
        }
      }
    }
  }
  std::vector<Eigen::Matrix<double, 20, 1>> basis(lattice.size());
  for (std::size_t p = 0; p < lattice.size(); ++p)
  {
    const Eigen::Vector4d l(lattice[p][0], lattice[p][1], lattice[p][2], lattice[p][3]);
    basis[p] = BB::BasisAt(l / M);
  }
  // Components of each sign over the lattice.
  auto components = [&](const BB::Basis& c, int& positive, int& negative) {
    std::vector<int> parent(lattice.size());
    std::vector<char> sign(lattice.size());
    for (std::size_t p = 0; p < lattice.size(); ++p)
    {
      parent[p] = static_cast<int>(p);
      sign[p] = basis[p].dot(c) >= 0.0;
    }
    std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
    for (std::size_t p = 0; p < lattice.size(); ++p)
    {
      for (int o : neighbours[p])
      {
        if (sign[o] == sign[p])
        {
          parent[find(o)] = find(static_cast<int>(p));
        }
      }
    }
    positive = negative = 0;
    for (std::size_t p = 0; p < lattice.size(); ++p)
    {
      if (find(static_cast<int>(p)) == static_cast<int>(p))
      {
        (sign[p] ? positive : negative) += 1;
      }
    }
  };
  int single = 0, empty = 0, unknown = 0;
  for (int k = 0; k < 3000; ++k)
  {
    const Eigen::Vector4d n(g(rng), g(rng), g(rng), g(rng));
    const double offset = 0.5 * g(rng), noise = 0.05 * std::abs(g(rng));
    BB::Basis c = Interpolate([&](const Eigen::Vector4d& l) { return n.dot(l) - offset; });
    for (int m = 0; m < BB::Size; ++m)
    {
      c[m] += noise * g(rng);
    }
    const SheetTest r = ns::ClassifySheet(c);
    single += r == SheetTest::SingleSheet ? 1 : 0;
    empty += r == SheetTest::Empty ? 1 : 0;
    unknown += r == SheetTest::Unknown ? 1 : 0;
    if (r == SheetTest::Unknown)
    {
      continue;
    }
    const int allowed = r == SheetTest::Empty ? 0 : 1;
    int cornersPositive = 0;
    for (int i = 0; i < 4; ++i)
    {
      cornersPositive += c[BB::Index(i, i, i)] >= 0.0 ? 1 : 0;
      for (int j = i + 1; j < 4; ++j)
      {
        EXPECT_LE(SignChanges(c, Eigen::Vector4d::Unit(i), Eigen::Vector4d::Unit(j)), allowed);
      }
    }
    int positive = 0, negative = 0;
    components(c, positive, negative);
    EXPECT_LE(positive, 1);
    EXPECT_LE(negative, 1);
    if (r == SheetTest::Empty || cornersPositive == 0 || cornersPositive == 4)
    {
      EXPECT_EQ(positive + negative, 1) << "a side marching tetrahedra would miss";
    }
  }
  EXPECT_GT(single, 1000);
  EXPECT_GT(empty, 300);
  EXPECT_GT(unknown, 20); // the noise does break some
}

TEST(NeutralCore, SheetLevelFindsASheetCuttingAnEdgeTwice)
{
  // det A = 1/4 - x^2 - y^2 (the cylinder of radius 1/2 about z). All four
  // vertices lie outside it, but the cylinder cuts the edge p0 p1 twice:
  // marching tetrahedra on the corners sees nothing; the A-patch test does
  // not certify the tetrahedron and subdivides until it can, and the sheet
  // it finds lies on the cylinder.
  Matrix3 t0 = Matrix3::Zero(), tx = Matrix3::Zero(), ty = Matrix3::Zero();
  t0.diagonal() << 1.0, -0.5, -0.5;
  tx.diagonal() << 0.0, 1.0, -1.0;
  ty(1, 2) = ty(2, 1) = 1.0;
  const Vector3 p[4] = { Vector3(0.45, -0.3, 0.0), Vector3(0.45, 0.3, 0.0), Vector3(0.9, 0.0, 0.3),
    Vector3(0.9, 0.0, -0.3) };
  Matrix3 t[4];
  ns::Tensor6 dev[4];
  for (int i = 0; i < 4; ++i)
  {
    t[i] = t0 + p[i][0] * tx + p[i][1] * ty;
    dev[i] = tensorscope::degenerate::detail::DeviatorComponents(t[i]);
    ASSERT_LT(ns::Determinant(dev[i]), 0.0); // outside
  }
  ns::Workspace ws;
  ns::TetrahedronSurface coarse;
  ns::ExtractInTetrahedron(p, t, 0, coarse, ws);
  EXPECT_TRUE(coarse.Triangles.empty());
  int unknown = -1;
  EXPECT_EQ(ns::SheetLevel(dev, 0, 0, &unknown), 0);
  EXPECT_GT(unknown, 0); // level 0 cannot certify it
  const int level = ns::SheetLevel(dev, 0, 4, &unknown);
  EXPECT_GE(level, 1);
  EXPECT_EQ(unknown, 0);
  ns::TetrahedronSurface fine;
  ns::ExtractInTetrahedron(p, t, level, fine, ws);
  ASSERT_FALSE(fine.Triangles.empty());
  for (const Vector3& x : fine.Points)
  {
    EXPECT_NEAR(x.head<2>().norm(), 0.5, 1e-9);
  }
  // A single sheet: its triangles form one disk (V - E + F = 1).
  std::set<std::pair<int, int>> edges;
  std::set<int> vertices;
  for (const auto& tri : fine.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      vertices.insert(tri[k]);
      edges.emplace(std::min(tri[k], tri[(k + 1) % 3]), std::max(tri[k], tri[(k + 1) % 3]));
    }
  }
  EXPECT_EQ(static_cast<int>(vertices.size()) - static_cast<int>(edges.size()) +
      static_cast<int>(fine.Triangles.size()),
    1);
}

TEST(NeutralCore, SheetLevelMatchesTheDirectTest)
{
  // SheetLevel shares the polar forms between sub-tetrahedra and skips the
  // sub-tetrahedra of empty ones: the levels and uncertified counts are those
  // of the plain definition (every sub-tetrahedron of every level, its own
  // DeterminantCoefficients), on random deviators whose cubics cross the
  // tetrahedron, for bases 0 and 1 and maximum levels up to 3 (400 random
  // tetrahedra: about 200 finer levels).
  auto direct = [](const ns::Tensor6 dev[4], int level, int maximum, int& unknown) {
    unknown = 0;
    for (int l = level; l <= maximum; ++l)
    {
      const ns::Lattice& lt = ns::Lattice::Get(l);
      int count = 0;
      for (const auto& tv : lt.Tets)
      {
        ns::Tensor6 corner[4];
        for (int v = 0; v < 4; ++v)
        {
          corner[v].setZero();
          for (int k = 0; k < 4; ++k)
          {
            corner[v] += (lt.Points[tv[v]][k] / double(lt.N)) * dev[k];
          }
        }
        count += ns::CulledByBound(corner) ||
            ns::ClassifySheet(ns::DeterminantCoefficients(corner)) != ns::SheetTest::Unknown
          ? 0
          : 1;
      }
      if (l == level)
      {
        unknown = count;
        if (count > ns::MaximumUncertified)
        {
          return level;
        }
      }
      if (count == 0)
      {
        unknown = 0;
        return l;
      }
    }
    return level;
  };
  std::mt19937 rng(11);
  int tested = 0, finer = 0, uncertified = 0;
  for (int trial = 0; trial < 400; ++trial)
  {
    ns::Tensor6 dev[4];
    for (int v = 0; v < 4; ++v)
    {
      dev[v] = tensorscope::degenerate::detail::DeviatorComponents(RandomSymmetric(rng));
    }
    if (ns::CulledByBernstein(dev))
    {
      continue;
    }
    ++tested;
    for (int level : { 0, 1 })
    {
      for (int maximum = level; maximum <= 3; ++maximum)
      {
        int expectedUnknown = -1, unknown = -1;
        const int expected = direct(dev, level, maximum, expectedUnknown);
        ASSERT_EQ(ns::SheetLevel(dev, level, maximum, &unknown), expected)
          << "trial " << trial << " level " << level << " maximum " << maximum;
        ASSERT_EQ(unknown, expectedUnknown) << "trial " << trial;
        finer += expected > level ? 1 : 0;
        uncertified += unknown > 0 ? 1 : 0;
      }
    }
  }
  std::cout << "[ measured ] " << tested << " tetrahedra, " << finer << " finer levels, "
            << uncertified << " uncertified\n";
  EXPECT_GT(tested, 350);
  EXPECT_GT(finer, 100); // the comparison covers the finer levels
  EXPECT_GT(uncertified, 100);
}

TEST(NeutralCore, AdaptiveLevelsMeetOnSharedFaces)
{
  // Two tetrahedra sharing face (p0, p1, p2), each at its own A-patch level:
  // the face and its edges take the finer level, the coarser tetrahedron
  // follows the finer one's curve on it, and the two surfaces meet edge to
  // edge: the same points and the same triangle edges on the face.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int tested = 0, different = 0, presplit = 0;
  for (int k = 0; k < 400 && tested < 60; ++k)
  {
    Vector3 p[5];
    Matrix3 t[5];
    const Matrix3 base = RandomSymmetric(rng), grad[3] = { RandomSymmetric(rng),
      RandomSymmetric(rng), RandomSymmetric(rng) };
    for (int i = 0; i < 5; ++i)
    {
      p[i] = Vector3(u(rng), u(rng), u(rng));
    }
    p[4] = -p[3];
    for (int i = 0; i < 5; ++i)
    {
      t[i] = base + p[i][0] * grad[0] + p[i][1] * grad[1] + p[i][2] * grad[2] +
        0.3 * RandomSymmetric(rng); // not one linear field: the levels differ
    }
    const Vector3 pa[4] = { p[0], p[1], p[2], p[3] };
    const Matrix3 ta[4] = { t[0], t[1], t[2], t[3] };
    const Vector3 pb[4] = { p[4], p[2], p[0], p[1] };
    const Matrix3 tb[4] = { t[4], t[2], t[0], t[1] };
    ns::Tensor6 da[4], db[4];
    for (int i = 0; i < 4; ++i)
    {
      da[i] = tensorscope::degenerate::detail::DeviatorComponents(ta[i]);
      db[i] = tensorscope::degenerate::detail::DeviatorComponents(tb[i]);
    }
    int ua = 0, ub = 0;
    const int la = ns::SheetLevel(da, 0, 3, &ua), lb = ns::SheetLevel(db, 0, 3, &ub);
    if (ua > 0 || ub > 0)
    {
      continue;
    }
    const int shared = std::max(la, lb);
    ns::BoundaryLevels ba, bb;
    ba.Face.fill(la);
    ba.Edge.fill(la);
    bb.Face.fill(lb);
    bb.Edge.fill(lb);
    ba.Face[3] = shared; // opposite p3
    ba.Edge[0] = ba.Edge[1] = ba.Edge[3] = shared; // 01 02 12
    bb.Face[0] = shared; // opposite p4
    bb.Edge[3] = bb.Edge[4] = bb.Edge[5] = shared; // (p2 p0) (p2 p1) (p0 p1)
    ns::TetrahedronSurface sa, sb;
    ns::Workspace ws;
    ns::ExtractInTetrahedron(pa, ta, la, sa, ws, {}, &ba);
    presplit += static_cast<int>(ws.Presplits.size());
    ns::ExtractInTetrahedron(pb, tb, lb, sb, ws, {}, &bb);
    presplit += static_cast<int>(ws.Presplits.size());
    EXPECT_EQ(ws.Mismatches, 0);
    const Vector3 normal = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
    auto onFace = [&](const Vector3& x) { return std::abs((x - p[0]).dot(normal)) < 1e-12; };
    using Key = std::tuple<double, double, double>;
    auto key = [](const Vector3& x) { return Key(x[0], x[1], x[2]); };
    auto faceEdges = [&](const ns::TetrahedronSurface& s) {
      std::set<std::pair<Key, Key>> out;
      for (const auto& tri : s.Triangles)
      {
        for (int r = 0; r < 3; ++r)
        {
          const Vector3& x = s.Points[tri[r]];
          const Vector3& y = s.Points[tri[(r + 1) % 3]];
          if (onFace(x) && onFace(y))
          {
            out.emplace(std::min(key(x), key(y)), std::max(key(x), key(y)));
          }
        }
      }
      return out;
    };
    const auto ea = faceEdges(sa), eb = faceEdges(sb);
    if (ea.empty() && eb.empty())
    {
      continue;
    }
    ++tested;
    different += la != lb ? 1 : 0;
    EXPECT_EQ(ea, eb) << "levels " << la << " and " << lb;
  }
  EXPECT_GE(tested, 40);
  EXPECT_GE(different, 10); // the two levels did differ
  EXPECT_GT(presplit, 0);   // and the coarse side followed the finer curve
}

namespace
{
/// The symmetric matrix of a polar form (tr(M N) = g . N).
Matrix3 PolarMatrix(const ns::Tensor6& g)
{
  Matrix3 m;
  m << g[0], 0.5 * g[3], 0.5 * g[4], 0.5 * g[3], g[1], 0.5 * g[5], 0.5 * g[4], 0.5 * g[5], g[2];
  return m;
}

/// A random traceless symmetric tensor of spectral norm @p norm.
Matrix3 RandomNoise(std::mt19937& rng, double norm)
{
  const Matrix3 d = tensorscope::Deviator(RandomSymmetric(rng));
  Eigen::SelfAdjointEigenSolver<Matrix3> solver(d, Eigen::EigenvaluesOnly);
  return norm / solver.eigenvalues().cwiseAbs().maxCoeff() * d;
}

ns::Tensor6 Dev(const Matrix3& t)
{
  return tensorscope::degenerate::detail::DeviatorComponents(t);
}
}

TEST(NeutralCore, PolarSpreadIsTheSharpBoundOfATracelessPerturbation)
{
  // PolarSpread(g) = lambda_max - lambda_min of the polar form's matrix M, and
  // that is sup tr(M N) over traceless N of unit spectral norm: never
  // exceeded by random N, attained by N = v_max v_max^T - v_min v_min^T.
  std::mt19937 rng(21);
  for (int k = 0; k < 300; ++k)
  {
    const ns::Tensor6 g = ns::Components(RandomSymmetric(rng)) * std::pow(10.0, (k % 7) - 3);
    const Matrix3 m = PolarMatrix(g);
    Eigen::SelfAdjointEigenSolver<Matrix3> solver(m);
    const double expected = solver.eigenvalues()[2] - solver.eigenvalues()[0];
    const double spread = ns::PolarSpread(g);
    ASSERT_NEAR(spread, expected, 1e-12 * std::max(1.0, expected)) << k;
    const Vector3 vmin = solver.eigenvectors().col(0), vmax = solver.eigenvectors().col(2);
    const Matrix3 best = vmax * vmax.transpose() - vmin * vmin.transpose();
    EXPECT_NEAR((m * best).trace(), spread, 1e-12 * std::max(1.0, spread));
    for (int r = 0; r < 20; ++r)
    {
      EXPECT_LE((m * RandomNoise(rng, 1.0)).trace(), spread * (1.0 + 1e-12) + 1e-300);
    }
  }
  EXPECT_EQ(ns::PolarSpread(ns::Components(Matrix3::Identity())), 0.0);
  ns::Tensor6 diag;
  diag << 2.0, -1.0, -1.0, 0.0, 0.0, 0.0;
  EXPECT_NEAR(ns::PolarSpread(diag), 3.0, 1e-14);
  diag << 1.0, 0.0, -1.0, 0.0, 0.0, 0.0;
  EXPECT_NEAR(ns::PolarSpread(diag), 2.0, 1e-14);
  diag[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(ns::PolarSpread(diag)));
  // The cofactor's spread: mu1^2 on the neutral surface (eigenvalues mu, 0, -mu).
  diag << 3.0, 0.0, -3.0, 0.0, 0.0, 0.0;
  EXPECT_NEAR(ns::CofactorSpread(diag), 9.0, 1e-13);
}

TEST(NeutralCore, SurfaceUncertaintyIsHowFarNoiseMovesTheSurface)
{
  // det A = 1/4 - x^2 - y^2 (the cylinder of radius 1/2; deviator
  // [[1, 0, 0], [0, x - 1/2, y], [0, y, -x - 1/2]]). A constant traceless
  // perturbation N of spectral norm e moves the surface along the radius at
  // (1/2, 0, 0) (A = diag(1, 0, -1), |grad det A| = 1) by at most
  // SurfaceUncertainty = e / |grad mu2| = e, to first order, and by that
  // much for the worst N = e (e_y e_y^T - e_x e_x^T), which moves mu2 by e.
  auto deviator = [](double x, double y, const Matrix3& n) {
    Matrix3 a = Matrix3::Zero();
    a(0, 0) = 1.0;
    a(1, 1) = x - 0.5;
    a(2, 2) = -x - 0.5;
    a(1, 2) = a(2, 1) = y;
    return Matrix3(a + n);
  };
  // The root of det along the x axis near 1/2 (bisection).
  auto radius = [&](const Matrix3& n) {
    double lo = 0.3, hi = 0.7;
    const double flo = deviator(lo, 0.0, n).determinant();
    for (int it = 0; it < 200; ++it)
    {
      const double mid = 0.5 * (lo + hi);
      ((deviator(mid, 0.0, n).determinant() > 0.0) == (flo > 0.0) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  const ns::Tensor6 a = Dev(deviator(0.5, 0.0, Matrix3::Zero()));
  const Vector3 gradient(-1.0, 0.0, 0.0); // -2x at x = 1/2
  const double e = 1e-5;
  const double delta = ns::SurfaceUncertainty(a, gradient, e);
  EXPECT_NEAR(delta, e, 1e-15);
  Matrix3 worst = Matrix3::Zero();
  worst(1, 1) = e;
  worst(0, 0) = -e;
  EXPECT_NEAR(std::abs(radius(worst) - 0.5), delta, 1e-3 * delta);
  std::mt19937 rng(22);
  double largest = 0.0;
  for (int k = 0; k < 2000; ++k)
  {
    const double moved = std::abs(radius(RandomNoise(rng, e)) - 0.5);
    EXPECT_LE(moved, delta * (1.0 + 1e-3));
    largest = std::max(largest, moved);
  }
  EXPECT_GT(largest, 0.5 * delta); // (the bound is not loose)
  EXPECT_EQ(ns::SurfaceUncertainty(a, gradient, 0.0), 0.0);
  EXPECT_TRUE(std::isinf(ns::SurfaceUncertainty(a, Vector3::Zero(), e)));
}

TEST(NeutralCore, CoefficientNoiseBoundsWhatNoiseDoesToTheCoefficients)
{
  // Vertex deviators A_i plus noise N_i of spectral norm e: every BB
  // coefficient changes by at most CoefficientNoise, for noise small and
  // large against the field (the terms of order e^2 and e^3 matter there),
  // and the bound is attained to within a factor of a few.
  std::mt19937 rng(23);
  for (double e : { 1e-3, 0.1, 1.0, 10.0 })
  {
    double ratio = 0.0;
    for (int k = 0; k < 400; ++k)
    {
      ns::Tensor6 a[4], b[4];
      for (int i = 0; i < 4; ++i)
      {
        a[i] = Dev(RandomSymmetric(rng));
        b[i] = a[i] + Dev(RandomNoise(rng, e));
      }
      const auto c = ns::DeterminantCoefficients(a), cn = ns::DeterminantCoefficients(b);
      const auto u = ns::CoefficientNoise(a, e);
      for (int m = 0; m < 20; ++m)
      {
        ASSERT_LE(std::abs(cn[m] - c[m]), u[m] * (1.0 + 1e-12)) << "e " << e << " m " << m;
        ratio = std::max(ratio, std::abs(cn[m] - c[m]) / u[m]);
      }
    }
    EXPECT_GT(ratio, 0.2) << "e " << e;
  }
}

TEST(NeutralCore, NoiseLimitedTetrahedraAreNotSubdivided)
{
  // A tetrahedron of pure noise (deviators of the noise floor's size) is
  // noise-limited; a strong field is not, unless the noise is as large. The
  // sheet cutting an edge twice (SheetLevelFindsASheetCuttingAnEdgeTwice),
  // which SheetLevel subdivides without noise, stays at level 0 (reported
  // noise-limited, not uncertified) under noise that can flip all its
  // coefficients, and is subdivided as before under a negligible noise.
  std::mt19937 rng(24);
  int limited = 0;
  for (int k = 0; k < 200; ++k)
  {
    ns::Tensor6 a[4];
    for (int i = 0; i < 4; ++i)
    {
      a[i] = Dev(RandomNoise(rng, 0.01));
    }
    limited += ns::NoiseLimited(a, 0.01) ? 1 : 0;
    EXPECT_FALSE(ns::NoiseLimited(a, 0.0));
  }
  EXPECT_EQ(limited, 200);

  Matrix3 t0 = Matrix3::Zero(), tx = Matrix3::Zero(), ty = Matrix3::Zero();
  t0.diagonal() << 1.0, -0.5, -0.5;
  tx.diagonal() << 0.0, 1.0, -1.0;
  ty(1, 2) = ty(2, 1) = 1.0;
  const Vector3 p[4] = { Vector3(0.45, -0.3, 0.0), Vector3(0.45, 0.3, 0.0), Vector3(0.9, 0.0, 0.3),
    Vector3(0.9, 0.0, -0.3) };
  ns::Tensor6 dev[4];
  for (int i = 0; i < 4; ++i)
  {
    dev[i] = Dev(t0 + p[i][0] * tx + p[i][1] * ty);
  }
  const auto c = ns::DeterminantCoefficients(dev);
  double largest = 0.0;
  for (int m = 0; m < 20; ++m)
  {
    largest = std::max(largest, std::abs(c[m]));
  }
  EXPECT_FALSE(ns::NoiseLimited(dev, 1e-3));
  EXPECT_TRUE(ns::NoiseLimited(dev, largest)); // (each |c| <= 3 e^3 at least)
  int unknown = -1, noiseLimited = -1;
  const int clean = ns::SheetLevel(dev, 0, 4, &unknown, 0.0, &noiseLimited);
  EXPECT_GE(clean, 1);
  EXPECT_EQ(unknown, 0);
  EXPECT_EQ(noiseLimited, 0);
  EXPECT_EQ(ns::SheetLevel(dev, 0, 4, &unknown, 1e-12, &noiseLimited), clean);
  EXPECT_EQ(noiseLimited, 0);
  EXPECT_EQ(ns::SheetLevel(dev, 0, 4, &unknown, largest, &noiseLimited), 0);
  EXPECT_EQ(unknown, 0);
  EXPECT_EQ(noiseLimited, 1);
  // Marching tetrahedra at level 0 sees no sign change; the sheet's lattice
  // at the certified level does.
  EXPECT_FALSE(ns::SignChangeAtLevel(dev, 0));
  EXPECT_TRUE(ns::SignChangeAtLevel(dev, clean));
}

TEST(NeutralCore, SheetLevelWithNoiseMatchesTheDirectTest)
{
  // SheetLevel with noise against the plain definition: a sub-tetrahedron
  // counts as resolved when Empty, a SingleSheet or NoiseLimited (its own
  // coefficients and corner deviators), the children of a noise-limited one
  // are not looked at, and a finer level that fails stops at its first
  // uncertified sub-tetrahedron (children of uncertified ones first, then of
  // single sheets; the rest untested, as Unknown for the next level).
  // Random deviators with a noise of 3% to 30% of their size, bases 0 and 1,
  // maxima up to 3.
  using ST = ns::SheetTest;
  auto direct = [](const ns::Tensor6 dev[4], int level, int maximum, double noise, int& unknown,
                  int& limited) {
    unknown = limited = 0;
    std::vector<ST> parent;
    int atLevel = 0, atLimited = 0;
    for (int l = level; l <= maximum; ++l)
    {
      const ns::Lattice& lt = ns::Lattice::Get(l);
      std::vector<ST> held(lt.Tets.size(), ST::Unknown);
      int count = 0, nl = 0;
      auto test = [&](std::size_t s) {
          const auto& tv = lt.Tets[s];
          ns::Tensor6 corner[4];
          for (int v = 0; v < 4; ++v)
          {
            corner[v].setZero();
            for (int k = 0; k < 4; ++k)
            {
              corner[v] += (lt.Points[tv[v]][k] / double(lt.N)) * dev[k];
            }
          }
          const auto c = ns::DeterminantCoefficients(corner);
          held[s] = ns::CulledByBound(corner) ? ST::Empty : ns::ClassifySheet(c);
          if (held[s] == ST::Unknown && ns::NoiseLimited(c, corner, noise))
          {
            held[s] = ST::NoiseLimited;
          }
          return held[s] == ST::Unknown;
      };
      if (l == level)
      {
        for (std::size_t s = 0; s < lt.Tets.size(); ++s)
        {
          count += test(s) ? 1 : 0;
        }
      }
      else
      {
        for (std::size_t s = 0; s < lt.Tets.size(); ++s)
        {
          if (parent[s / 8] == ST::Empty || parent[s / 8] == ST::NoiseLimited)
          {
            held[s] = parent[s / 8];
          }
        }
        for (ST wanted : { ST::Unknown, ST::SingleSheet })
        {
          for (std::size_t s = 0; s < lt.Tets.size() && count == 0; ++s)
          {
            if (parent[s / 8] == wanted)
            {
              count += test(s) ? 1 : 0;
            }
          }
        }
      }
      for (const ST h : held)
      {
        nl += h == ST::NoiseLimited ? 1 : 0;
      }
      if (l == level)
      {
        atLevel = count;
        atLimited = nl;
        if (count > ns::MaximumUncertified && level > 0)
        {
          break;
        }
      }
      if (count == 0)
      {
        limited = nl;
        return l;
      }
      parent = held;
    }
    unknown = atLevel;
    limited = atLevel > 0 ? 0 : atLimited;
    return level;
  };
  std::mt19937 rng(25);
  int tested = 0, reduced = 0, limitedSeen = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    ns::Tensor6 dev[4];
    for (int v = 0; v < 4; ++v)
    {
      dev[v] = Dev(RandomSymmetric(rng));
    }
    if (ns::CulledByBernstein(dev))
    {
      continue;
    }
    ++tested;
    const double noise = (trial % 3 == 0 ? 0.03 : trial % 3 == 1 ? 0.1 : 0.3);
    for (int level : { 0, 1 })
    {
      for (int maximum = level; maximum <= 3; ++maximum)
      {
        int eu = -1, el = -1, u = -1, nl = -1, u0 = -1;
        const int expected = direct(dev, level, maximum, noise, eu, el);
        ASSERT_EQ(ns::SheetLevel(dev, level, maximum, &u, noise, &nl), expected)
          << "trial " << trial << " level " << level << " maximum " << maximum;
        ASSERT_EQ(u, eu) << "trial " << trial;
        ASSERT_EQ(nl, el) << "trial " << trial;
        reduced += expected < ns::SheetLevel(dev, level, maximum, &u0) ? 1 : 0;
        limitedSeen += nl > 0 ? 1 : 0;
      }
    }
  }
  std::cout << "[ measured ] " << tested << " tetrahedra, " << reduced
            << " levels lowered by the noise, " << limitedSeen << " noise-limited\n";
  EXPECT_GT(tested, 250);
  EXPECT_GT(reduced, 10); // (the comparison covers levels the noise lowers)
  EXPECT_GT(limitedSeen, 50);
}

TEST(NeutralCore, RefinementStopsAtTheNoise)
{
  // The cylinder of RefinementSplitsCurvedEdgesOntoTheSurface (at its points
  // |grad det A| = 2r = 1 and spread(adj A) = 1, so the surface's noise
  // uncertainty is the noise floor e itself). Noise above the plain chords'
  // error (5e-3 and more) leaves the triangles as they are; a smaller noise
  // refines until each edge midpoint is within about max(tolerance, e) of
  // the cylinder, with fewer triangles than without noise.
  Matrix3 t0 = Matrix3::Zero(), tx = Matrix3::Zero(), ty = Matrix3::Zero();
  t0.diagonal() << 1.0, -0.5, -0.5;
  tx.diagonal() << 0.0, 1.0, -1.0;
  ty(1, 2) = ty(2, 1) = 1.0;
  const Vector3 p[4] = { Vector3(0.3, 0.05, 0.0), Vector3(0.7, 0.05, 0.0), Vector3(0.3, 0.45, 0.0),
    Vector3(0.3, 0.05, 0.4) };
  Matrix3 t[4];
  for (int i = 0; i < 4; ++i)
  {
    t[i] = t0 + p[i][0] * tx + p[i][1] * ty;
  }
  auto worst = [](const ns::TetrahedronSurface& s) {
    double w = 0.0;
    for (const auto& tri : s.Triangles)
    {
      for (int k = 0; k < 3; ++k)
      {
        const Vector3 m = 0.5 * (s.Points[tri[k]] + s.Points[tri[(k + 1) % 3]]);
        w = std::max(w, std::abs(m.head<2>().norm() - 0.5));
      }
    }
    return w;
  };
  ns::Workspace ws;
  ns::TetrahedronSurface plain, clean, coarse, fine;
  ns::ExtractInTetrahedron(p, t, 0, plain, ws);
  ns::ExtractInTetrahedron(p, t, 0, clean, ws, { 1e-4, 6, 0.0 });
  ns::ExtractInTetrahedron(p, t, 0, coarse, ws, { 1e-4, 6, 0.05 });
  EXPECT_EQ(coarse.Triangles.size(), plain.Triangles.size());
  EXPECT_EQ(coarse.Points.size(), plain.Points.size());
  const double e = 1e-3;
  ns::ExtractInTetrahedron(p, t, 0, fine, ws, { 1e-4, 6, e });
  EXPECT_GT(fine.Triangles.size(), plain.Triangles.size());
  EXPECT_LT(fine.Triangles.size(), clean.Triangles.size());
  // (a midpoint's distance within the noise is along the projection's line,
  // about the radial distance here; 5% for the curvature over the step)
  EXPECT_LT(worst(fine), 1.05 * e);
  EXPECT_GT(worst(fine), 0.25 * e); // (not refined below the noise)
  for (const Vector3& x : fine.Points)
  {
    EXPECT_NEAR(x.head<2>().norm(), 0.5, 1e-12);
  }
}
