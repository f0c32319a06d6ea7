// Unit tests of tsBernstein.h, tsDegenerateConstraints.h and
// tsDegenerateCurves.h: the constraint functions (eqs. 2.24-2.25),
// Bernstein-Bezier coefficients and subdivision, culling (thesis 6.2),
// degenerate points on faces, classification
// (linear / planar, wedge / trisector), curve segments through tetrahedra and
// transition points. Known answers come from fields whose degenerate curves
// are known in closed form:
//  - T(x) = [[x, y, 0], [y, -x, 0], [0, 0, 1]]: degenerate exactly on the z
//    axis, linear wedge; with T01 = -y a linear trisector; with T22 = -1 a
//    planar wedge; rotated and translated copies.
//  - the same plus z K, K = [[0, 0, k1], [0, 0, k2], [k1, k2, 0]]: T - mu I is
//    of rank one (a linear degenerate point) exactly on the curve
//      x = (k1^2 - k2^2)(w - 1)/(2 kappa), y = k1 k2 (w - 1)/kappa,
//      w = sqrt(1 + 2 kappa z^2), kappa = k1^2 + k2^2,
//    with non-degenerate eigenvector ~ (k1 z, k2 z, (1 + w)/2); the tangent
//    (x', y', 1) is perpendicular to it (a transition point) where
//    w = k1/(k1 + 1), which exists for k1 < -1 (k1 = -4: w = 4/3,
//    z = +-sqrt(7/288), x = 1/6 for k2 = 0).
// Away from these, the first fields are also degenerate on the cylinder
// x^2 + y^2 = 1 and the second on a branch at x <= -1 (k2 = 0) and on the
// circle x^2 + y^2 = 1 in z = 0; the tests stay clear of them.
#include "tsBernstein.h"
#include "tsDegenerateConstraints.h"
#include "tsDegenerateCurves.h"
#include "tsSymmetricTensor.h"
#include "tsTensorInvariants.h"

#include "tsCoreTestScale.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace ts = tensorscope;
namespace dg = tensorscope::degenerate;
namespace bb = tensorscope::bernstein;
using ts::Matrix3;
using ts::Vector3;

namespace
{

/// @p full scaled by tstest::CoreTestScale() (at least 50).
int TestCount(int full)
{
  return std::max(50, static_cast<int>(full * tstest::CoreTestScale()));
}

class Random
{
public:
  explicit Random(std::uint64_t seed)
    : Engine(seed)
  {
  }
  double Uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(this->Engine); }
  double Normal() { return std::normal_distribution<double>(0.0, 1.0)(this->Engine); }

  Matrix3 Rotation()
  {
    Eigen::Quaterniond q(this->Normal(), this->Normal(), this->Normal(), this->Normal());
    q.normalize();
    return q.toRotationMatrix();
  }
  Vector3 Direction()
  {
    Vector3 v(this->Normal(), this->Normal(), this->Normal());
    return v.normalized();
  }
  Vector3 InBall(double r)
  {
    Vector3 v;
    do
    {
      v = Vector3(this->Uniform(-1, 1), this->Uniform(-1, 1), this->Uniform(-1, 1));
    } while (v.squaredNorm() > 1.0);
    return r * v;
  }
  Matrix3 Symmetric()
  {
    Matrix3 m;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = i; j < 3; ++j)
      {
        m(i, j) = m(j, i) = this->Uniform(-1.0, 1.0);
      }
    }
    return m;
  }
  /// Random barycentric coordinates (uniform on the simplex).
  template <int N>
  Eigen::Matrix<double, N, 1> Barycentric()
  {
    Eigen::Matrix<double, N, 1> l;
    for (int i = 0; i < N; ++i)
    {
      l[i] = -std::log(this->Uniform(1e-12, 1.0));
    }
    return l / l.sum();
  }

  std::mt19937_64 Engine;
};

Matrix3 FromEigen(const Matrix3& r, const Vector3& d)
{
  const Matrix3 m = r * d.asDiagonal() * r.transpose();
  return 0.5 * (m + m.transpose());
}

/// A linear tensor field T(x) = T0 + sum_k x_k G[k].
struct LinearField
{
  Matrix3 T0 = Matrix3::Zero();
  Matrix3 G[3] = { Matrix3::Zero(), Matrix3::Zero(), Matrix3::Zero() };

  Matrix3 At(const Vector3& x) const { return this->T0 + x[0] * this->G[0] + x[1] * this->G[1] + x[2] * this->G[2]; }

  /// T'(x) = R T(R^T (x - c)) R^T.
  LinearField Transformed(const Matrix3& r, const Vector3& c) const
  {
    LinearField out;
    for (int j = 0; j < 3; ++j)
    {
      Matrix3 g = Matrix3::Zero();
      for (int k = 0; k < 3; ++k)
      {
        g += r(j, k) * (r * this->G[k] * r.transpose());
      }
      out.G[j] = 0.5 * (g + g.transpose());
    }
    out.T0 = r * this->T0 * r.transpose();
    for (int j = 0; j < 3; ++j)
    {
      out.T0 -= c[j] * out.G[j];
    }
    out.T0 = 0.5 * (out.T0 + out.T0.transpose());
    return out;
  }
};

/// [[x, y, 0], [y, -x, 0], [0, 0, t22]] (+ z K): with beta = +-y.
LinearField AxisField(double betaSign, double t22, double k1 = 0.0, double k2 = 0.0)
{
  LinearField f;
  f.T0(2, 2) = t22;
  f.G[0](0, 0) = 1.0;
  f.G[0](1, 1) = -1.0;
  f.G[1](0, 1) = f.G[1](1, 0) = betaSign;
  f.G[2](0, 2) = f.G[2](2, 0) = k1;
  f.G[2](1, 2) = f.G[2](2, 1) = k2;
  return f;
}

/// The closed-form curve of AxisField(1, 1, k1, k2) (see the file comment).
struct CurvedCurve
{
  double K1, K2;
  double Kappa() const { return this->K1 * this->K1 + this->K2 * this->K2; }
  double W(double z) const { return std::sqrt(1.0 + 2.0 * this->Kappa() * z * z); }
  Vector3 Point(double z) const
  {
    const double w1 = this->W(z) - 1.0;
    return Vector3((this->K1 * this->K1 - this->K2 * this->K2) * w1 / (2.0 * this->Kappa()),
      this->K1 * this->K2 * w1 / this->Kappa(), z);
  }
  Vector3 Tangent(double z) const
  {
    const double w = this->W(z);
    return Vector3((this->K1 * this->K1 - this->K2 * this->K2) * z / w, 2.0 * this->K1 * this->K2 * z / w, 1.0)
      .normalized();
  }
  Vector3 NonDegenerate(double z) const
  {
    return Vector3(this->K1 * z, this->K2 * z, 0.5 * (1.0 + this->W(z))).normalized();
  }
  /// z > 0 of the transition points (k1 < -1).
  double TransitionZ() const
  {
    const double w = this->K1 / (this->K1 + 1.0);
    return std::sqrt((w * w - 1.0) / (2.0 * this->Kappa()));
  }
};

/// Expected delta, computed here from scratch in an arbitrary frame (u, v)
/// of the plane normal to e (any orthonormal frame must give the same).
double DeltaInFrame(const Vector3& e, const Matrix3 g[3], double angle)
{
  Vector3 u0 = e.cross(std::abs(e[0]) < 0.6 ? Vector3::UnitX() : Vector3::UnitY()).normalized();
  Vector3 v0 = e.cross(u0);
  const Vector3 u = std::cos(angle) * u0 + std::sin(angle) * v0;
  const Vector3 v = e.cross(u);
  auto along = [&](const Vector3& d) { return Matrix3(d[0] * g[0] + d[1] * g[1] + d[2] * g[2]); };
  const Matrix3 du = along(u), dv = along(v);
  const double au = 0.5 * (u.dot(du * u) - v.dot(du * v)), av = 0.5 * (u.dot(dv * u) - v.dot(dv * v));
  const double bu = u.dot(du * v), bv = u.dot(dv * v);
  return au * bv - av * bu;
}

/// Parallel up to sign.
double SignlessDistance(const Vector3& a, const Vector3& b)
{
  return std::min((a - b).norm(), (a + b).norm());
}

/// A tetrahedron that contains @p x with barycentric coordinates @p l: random
/// offsets d_i in a ball of radius @p r, p_i = x + d_i - sum_j l_j d_j.
void TetAround(Random& rng, const Vector3& x, const Eigen::Vector4d& l, double r, Vector3 p[4])
{
  Vector3 d[4];
  Vector3 mean = Vector3::Zero();
  for (int i = 0; i < 4; ++i)
  {
    d[i] = rng.InBall(r);
    mean += l[i] * d[i];
  }
  for (int i = 0; i < 4; ++i)
  {
    p[i] = x + d[i] - mean;
  }
}

const int TetFaces[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };

/// Degenerate points on the 4 faces of a tetrahedron as positions, merged.
std::vector<Vector3> FacePoints(const Vector3 p[4], const Matrix3 t[4], int level)
{
  std::vector<Vector3> out;
  for (const auto& f : TetFaces)
  {
    const Matrix3 tf[3] = { t[f[0]], t[f[1]], t[f[2]] };
    for (const Vector3& b : dg::DegeneratePointsOnTriangle(tf, level))
    {
      const Vector3 x = b[0] * p[f[0]] + b[1] * p[f[1]] + b[2] * p[f[2]];
      if (std::none_of(out.begin(), out.end(), [&](const Vector3& y) { return (x - y).norm() < 1e-9; }))
      {
        out.push_back(x);
      }
    }
  }
  return out;
}

} // namespace

// ---------------------------------------------------------------------------
// Constraint functions (eqs. 2.24, 2.25)

TEST(DegenerateConstraints, VanishOnDegenerateTensors)
{
  Random rng(11);
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i)
  {
    const Matrix3 r = rng.Rotation();
    const double s = std::pow(10.0, rng.Uniform(-3, 3));
    const double iso = rng.Uniform(-2, 2) * s;
    const Vector3 d = (i % 2 ? Vector3(2, -1, -1) : Vector3(1, 1, -2)) * s;
    const Matrix3 t = FromEigen(r, d) + iso * Matrix3::Identity();
    const double n = t.norm();
    const double f = dg::Constraints(t).cwiseAbs().maxCoeff() / (n * n * n);
    worst = std::max(worst, f);
    EXPECT_LE(f, 1e-12) << "rotated degenerate tensor " << i;
  }
  std::printf("[ info ] max |f| / ||T||^3 on rotated degenerate tensors: %.2e\n", worst);

  // Generic: eigenvalues (1, 0.2, -1.3), rotated; D > 0 so some constraint is not zero.
  for (int i = 0; i < 200; ++i)
  {
    const Matrix3 t = FromEigen(rng.Rotation(), Vector3(1.0, 0.2, -1.3));
    EXPECT_GT(dg::Constraints(t).norm(), 1e-2);
  }
  // The isotropic part does not matter.
  const Matrix3 g = rng.Symmetric();
  EXPECT_LE((dg::Constraints(g) - dg::Constraints(g + 5.0 * Matrix3::Identity())).norm(), 1e-13);
}

TEST(DegenerateConstraints, SumOfSquaresIsTheDiscriminant)
{
  // eq. 2.25 against eq. 2.22 evaluated from the eigenvalue gaps of the deviator.
  Random rng(12);
  double worst = 0.0;
  for (int i = 0; i < TestCount(20000); ++i)
  {
    const Matrix3 t = rng.Symmetric() + rng.Uniform(-3, 3) * Matrix3::Identity();
    const double d = ts::ComputeInvariants(t).Discriminant;
    const double fromConstraints = dg::DiscriminantFromConstraints(dg::Constraints(t));
    const double rel = std::abs(fromConstraints - d) / d;
    worst = std::max(worst, rel);
    ASSERT_LE(rel, 1e-10) << "tensor " << i;
  }
  std::printf("[ info ] eq. 2.25 vs discriminant, max relative difference: %.2e\n", worst);
  // And against the textbook invariant form (eq. 2.23) for a well-conditioned tensor.
  const Matrix3 t = FromEigen(rng.Rotation(), Vector3(2.0, 0.5, -1.0));
  EXPECT_NEAR(dg::DiscriminantFromConstraints(dg::Constraints(t)), ts::DiscriminantFromInvariants(t),
    1e-12 * ts::DiscriminantFromInvariants(t));
  EXPECT_NEAR(ts::DiscriminantFromInvariants(t), 1.5 * 1.5 * 1.5 * 1.5 * 3.0 * 3.0, 1e-11);
}

TEST(DegenerateConstraints, DerivativeMatchesFiniteDifferences)
{
  // The constraints are cubic in s, so the central difference D(h) = f' + c h^2
  // exactly; Richardson extrapolation (4 D(h/2) - D(h))/3 removes the error.
  Random rng(13);
  double worst = 0.0;
  for (int i = 0; i < TestCount(2000); ++i)
  {
    const Matrix3 t = rng.Symmetric(), dt = rng.Symmetric();
    auto central = [&](double h) {
      return Eigen::Matrix<double, 7, 1>((dg::Constraints(t + h * dt) - dg::Constraints(t - h * dt)) / (2.0 * h));
    };
    const double h = 1e-2;
    const Eigen::Matrix<double, 7, 1> fd = (4.0 * central(0.5 * h) - central(h)) / 3.0;
    const Eigen::Matrix<double, 7, 1> d = dg::ConstraintsDerivative(t, dt);
    const double err = (fd - d).norm() / std::max(1.0, d.norm());
    worst = std::max(worst, err);
    ASSERT_LE(err, 1e-11) << "pair " << i;
  }
  std::printf("[ info ] ConstraintsDerivative vs finite differences, max error: %.2e\n", worst);
}

// ---------------------------------------------------------------------------
// Bernstein-Bezier form

template <int N>
void CheckBasics()
{
  using BB = bb::CubicSimplex<N>;
  Random rng(20 + N);
  // Partition of unity, and the index tables.
  for (int i = 0; i < 100; ++i)
  {
    EXPECT_NEAR(BB::BasisAt(rng.Barycentric<N>()).sum(), 1.0, 1e-15);
  }
  for (int m = 0; m < BB::Size; ++m)
  {
    const auto& t = BB::GetTables().Triple[m];
    EXPECT_EQ(BB::Index(t[2], t[0], t[1]), m);
  }
  // Child matrices: non-negative, rows sum to 1; child vertices cover the
  // parent (their volumes add up to the parent's).
  double volume = 0.0;
  for (int c = 0; c < BB::NumberOfChildren; ++c)
  {
    EXPECT_GE(BB::ChildMatrix(c).minCoeff(), 0.0);
    EXPECT_LE((BB::ChildMatrix(c).rowwise().sum() - BB::Basis::Ones()).cwiseAbs().maxCoeff(), 1e-15);
    volume += std::abs(BB::ChildVertices(c).determinant());
  }
  EXPECT_NEAR(volume, 1.0, 1e-15);
}

TEST(Bernstein, Basics)
{
  CheckBasics<3>();
  CheckBasics<4>();
}

template <int N>
void CheckCoefficients(std::uint64_t seed)
{
  using BB = bb::CubicSimplex<N>;
  Random rng(seed);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial)
  {
    Matrix3 t[N];
    Eigen::Matrix<double, 6, N> a;
    for (int i = 0; i < N; ++i)
    {
      t[i] = rng.Symmetric() + rng.Uniform(-1, 1) * Matrix3::Identity();
      a.col(i) = dg::detail::DeviatorComponents(t[i]);
    }
    const dg::detail::Coefficients<N> c = dg::detail::ConstraintCoefficients<N>(a);
    // The vertex coefficients are the constraint values there.
    for (int i = 0; i < N; ++i)
    {
      EXPECT_LE((c.row(BB::Index(i, i, i)).transpose() - dg::Constraints(t[i])).norm(), 1e-13);
    }
    for (int k = 0; k < 20; ++k)
    {
      // Barycentric points, also outside the simplex (the polynomial identity holds everywhere).
      Eigen::Matrix<double, N, 1> l = k < 10 ? rng.template Barycentric<N>() : Eigen::Matrix<double, N, 1>::Random();
      l[N - 1] = 1.0 - l.head(N - 1).sum();
      Matrix3 tl = Matrix3::Zero();
      for (int i = 0; i < N; ++i)
      {
        tl += l[i] * t[i];
      }
      const Eigen::Matrix<double, 7, 1> f = dg::Constraints(tl);
      const Eigen::Matrix<double, 7, 1> p = BB::Evaluate(c, l).transpose();
      const double scale = std::max(f.norm(), 1e-3);
      const double err = (f - p).norm() / scale;
      worst = std::max(worst, err);
      ASSERT_LE(err, 1e-12) << "N " << N << " trial " << trial;
    }
  }
  std::printf("[ info ] BB coefficients (N = %d) reproduce the constraints: max relative error %.2e\n", N, worst);
}

TEST(Bernstein, CoefficientsReproduceTheConstraints)
{
  CheckCoefficients<3>(31);
  CheckCoefficients<4>(32);
}

template <int N>
void CheckSubdivision(std::uint64_t seed)
{
  using BB = bb::CubicSimplex<N>;
  Random rng(seed);
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial)
  {
    Matrix3 t[N];
    Eigen::Matrix<double, 6, N> a;
    for (int i = 0; i < N; ++i)
    {
      t[i] = rng.Symmetric();
      a.col(i) = dg::detail::DeviatorComponents(t[i]);
    }
    const dg::detail::Coefficients<N> c = dg::detail::ConstraintCoefficients<N>(a);
    // Three levels down a random path of standard children, and one random sub-simplex.
    typename BB::Vertices region = BB::Vertices::Identity();
    dg::detail::Coefficients<N> cc = c;
    for (int level = 0; level < 4; ++level)
    {
      typename BB::Vertices q;
      if (level < 3)
      {
        const int child = std::min(BB::NumberOfChildren - 1, int(rng.Uniform(0, BB::NumberOfChildren)));
        q = BB::ChildVertices(child);
        cc = BB::ChildMatrix(child) * cc;
      }
      else
      {
        for (int v = 0; v < N; ++v)
        {
          q.col(v) = rng.template Barycentric<N>();
        }
        cc = BB::SubdivisionMatrix(q) * cc;
      }
      region = region * q;
      // The sub-simplex's polynomial at mu equals the parent's at region * mu,
      for (int k = 0; k < 10; ++k)
      {
        const Eigen::Matrix<double, N, 1> mu = rng.template Barycentric<N>();
        const Eigen::Matrix<double, 7, 1> sub = BB::Evaluate(cc, mu).transpose();
        const Eigen::Matrix<double, 7, 1> parent = BB::Evaluate(c, region * mu).transpose();
        const double err = (sub - parent).norm() / std::max(parent.norm(), 1e-3);
        worst = std::max(worst, err);
        ASSERT_LE(err, 1e-12);
      }
      // and the coefficients are those of the interpolated vertex tensors.
      const Eigen::Matrix<double, 6, N> sa = a * region;
      EXPECT_LE((dg::detail::ConstraintCoefficients<N>(sa) - cc).cwiseAbs().maxCoeff(), 1e-13);
    }
  }
  std::printf("[ info ] BB subdivision (N = %d) reproduces the cubic: max relative error %.2e\n", N, worst);
}

TEST(Bernstein, SubdivisionReproducesTheCubic)
{
  CheckSubdivision<3>(41);
  CheckSubdivision<4>(42);
}

// ---------------------------------------------------------------------------
// Culling

namespace
{

/// Random points on known degenerate curves with the fields that have them.
struct KnownPoint
{
  LinearField Field;
  Vector3 X;
};

KnownPoint RandomKnownPoint(Random& rng, int kind)
{
  KnownPoint k;
  const Matrix3 r = rng.Rotation();
  const Vector3 c = rng.InBall(2.0);
  switch (kind % 4)
  {
    case 0:
    case 1:
    case 2:
    {
      const LinearField base = kind % 4 == 0 ? AxisField(1, 1) : kind % 4 == 1 ? AxisField(-1, 1) : AxisField(1, -1);
      const double scale = std::pow(10.0, rng.Uniform(-2, 2));
      LinearField f = base.Transformed(r, c);
      f.T0 *= scale;
      for (auto& g : f.G)
      {
        g *= scale;
      }
      f.T0 += rng.Uniform(-3, 3) * scale * Matrix3::Identity(); // an isotropic part
      k.Field = f;
      k.X = c + r * Vector3(0, 0, rng.Uniform(-0.5, 0.5));
      break;
    }
    default:
    {
      const CurvedCurve curve{ rng.Uniform(-5, 5), rng.Uniform(-2, 2) };
      k.Field = AxisField(1, 1, curve.K1, curve.K2).Transformed(r, c);
      k.X = c + r * curve.Point(rng.Uniform(-0.4, 0.4));
      break;
    }
  }
  return k;
}

} // namespace

TEST(DegenerateCulling, NeverCullsADegeneratePoint)
{
  // Random tetrahedra and triangles around points of known curves: inside, on
  // a face, on an edge, at a vertex; sizes 1e-3 .. 1; subdivision levels 0..4.
  Random rng(51);
  const int n = TestCount(3000);
  dg::CullStatistics stats;
  int failures = 0;
  for (int i = 0; i < n; ++i)
  {
    const KnownPoint k = RandomKnownPoint(rng, i);
    Eigen::Vector4d l = rng.Barycentric<4>();
    switch (i % 5)
    {
      case 1: l[3] = 0.0; break;               // on a face
      case 2: l[2] = l[3] = 0.0; break;        // on an edge
      case 3: l = Eigen::Vector4d(1, 0, 0, 0); // a vertex
        break;
      default: break;
    }
    l /= l.sum();
    const double size = std::pow(10.0, rng.Uniform(-3, 0));
    Vector3 p[4];
    TetAround(rng, k.X, l, size, p);
    Matrix3 t[4];
    for (int v = 0; v < 4; ++v)
    {
      t[v] = k.Field.At(p[v]);
    }
    const int level = i % 5;
    if (!dg::TetrahedronMayBeDegenerate(t, level, &stats))
    {
      ++failures;
      ADD_FAILURE() << "tet " << i << " with a degenerate point culled (level " << level << ")";
    }
    // The face through the point (l[0] > 0, so use vertices 0, 1, 2 in the plane of the point).
    // A triangle through the point (inside, on an edge or at a vertex).
    Eigen::Vector3d lt = i % 5 == 3 ? Eigen::Vector3d(1, 0, 0) : rng.Barycentric<3>();
    if (i % 5 == 2)
    {
      lt[2] = 0.0;
      lt /= lt.sum();
    }
    Vector3 q[3], dq[3];
    Vector3 mean = Vector3::Zero();
    for (int v = 0; v < 3; ++v)
    {
      dq[v] = rng.InBall(size);
      mean += lt[v] * dq[v];
    }
    for (int v = 0; v < 3; ++v)
    {
      q[v] = k.X + dq[v] - mean;
    }
    Matrix3 tt[3] = { k.Field.At(q[0]), k.Field.At(q[1]), k.Field.At(q[2]) };
    if (!dg::TriangleMayBeDegenerate(tt, level))
    {
      ++failures;
      ADD_FAILURE() << "triangle " << i << " with a degenerate point culled";
    }
  }
  EXPECT_EQ(failures, 0);
  std::printf("[ info ] %d tets and triangles with a degenerate point: none culled; sub-tets visited: %zu\n", n,
    stats.SubSimplices);
}

TEST(DegenerateCulling, CullsWellSeparatedFields)
{
  // T = diag(3, 0, -3) + a small linear variation: every tet is culled.
  Random rng(52);
  const int n = TestCount(20000);
  dg::CullStatistics separated;
  LinearField f;
  f.T0 = Vector3(3, 0, -3).asDiagonal();
  for (auto& g : f.G)
  {
    g = 0.2 * rng.Symmetric();
  }
  for (int i = 0; i < n; ++i)
  {
    const Vector3 x = rng.InBall(1.0);
    const double size = rng.Uniform(0.05, 0.5);
    Vector3 p[4];
    for (auto& v : p)
    {
      v = x + rng.InBall(size);
    }
    Matrix3 t[4];
    for (int v = 0; v < 4; ++v)
    {
      t[v] = f.At(p[v]);
    }
    dg::TetrahedronMayBeDegenerate(t, 3, &separated);
  }
  std::printf("[ info ] diag(3,0,-3) + small variation: %zu tets, culled by the bound %.4f, by BB %.4f, kept %.4f\n",
    separated.Calls, double(separated.CulledByBound) / separated.Calls,
    double(separated.CulledByBernstein) / separated.Calls, double(separated.Kept) / separated.Calls);
  EXPECT_EQ(separated.Kept, 0u);
  EXPECT_GT(separated.CulledByBound, separated.Calls * 9 / 10);

  // Tets near the straight degenerate line that do not contain it (checked:
  // the origin is outside the projection of the tet onto the xy plane), at 0.2
  // to 1.5 times their size from it: the bound alone proves few of them empty;
  // BB subdivision proves more with depth.
  const LinearField line = AxisField(1, 1);
  auto projectionHoldsOrigin = [](const Vector3 p[4]) {
    for (int a = 0; a < 4; ++a)
    {
      const Eigen::Vector2d u = p[(a + 1) % 4].head<2>(), v = p[(a + 2) % 4].head<2>(), w = p[(a + 3) % 4].head<2>();
      auto cross = [](const Eigen::Vector2d& x, const Eigen::Vector2d& y) { return x[0] * y[1] - x[1] * y[0]; };
      const double c1 = cross(v - u, -u), c2 = cross(w - v, -v), c3 = cross(u - w, -w);
      if ((c1 >= 0 && c2 >= 0 && c3 >= 0) || (c1 <= 0 && c2 <= 0 && c3 <= 0))
      {
        return true;
      }
    }
    return false;
  };
  double previous = -1.0;
  for (int level = 0; level <= 5; ++level)
  {
    Random local(53);
    dg::CullStatistics near;
    for (int i = 0; i < TestCount(2000); ++i)
    {
      const double size = local.Uniform(0.01, 0.1);
      const double angle = local.Uniform(0, 6.283185307179586);
      const double dist = local.Uniform(0.2, 1.5) * size;
      const Vector3 x(dist * std::cos(angle), dist * std::sin(angle), local.Uniform(-1, 1));
      Vector3 p[4];
      for (auto& v : p)
      {
        v = x + local.InBall(size);
      }
      if (projectionHoldsOrigin(p))
      {
        continue;
      }
      Matrix3 t[4];
      for (int v = 0; v < 4; ++v)
      {
        t[v] = line.At(p[v]);
      }
      dg::TetrahedronMayBeDegenerate(t, level, &near);
    }
    const double culled = 1.0 - double(near.Kept) / near.Calls;
    std::printf("[ info ] %zu tets near the degenerate line, level %d: culled %.4f (bound %.4f, BB %.4f)\n",
      near.Calls, level, culled, double(near.CulledByBound) / near.Calls,
      double(near.CulledByBernstein) / near.Calls);
    EXPECT_GE(culled, previous);
    EXPECT_GT(near.CulledByBernstein, near.Calls / 10); // BB proves many that the bound cannot
    previous = culled;
  }
  EXPECT_GT(previous, 0.98); // at level 5
}

TEST(DegenerateCulling, SpecialInput)
{
  // Isotropic everywhere (triple degenerate): kept; nothing isolated on a face.
  const Matrix3 iso[4] = { 2.0 * Matrix3::Identity(), -1.0 * Matrix3::Identity(), Matrix3::Zero(),
    5.0 * Matrix3::Identity() };
  dg::CullStatistics stats;
  EXPECT_TRUE(dg::TetrahedronMayBeDegenerate(iso, 3, &stats));
  EXPECT_EQ(stats.Isotropic, 1u);
  EXPECT_TRUE(dg::TriangleMayBeDegenerate(iso, 3));
  EXPECT_TRUE(dg::DegeneratePointsOnTriangle(iso, 3).empty());
  // Not finite: kept (never culled), no points, no crash.
  Matrix3 bad[4] = { Matrix3::Identity(), Matrix3::Zero(), Matrix3::Zero(), Matrix3::Zero() };
  bad[1](0, 1) = bad[1](1, 0) = std::nan("");
  bad[2](2, 2) = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(dg::TetrahedronMayBeDegenerate(bad, 3));
  EXPECT_TRUE(dg::DegeneratePointsOnTriangle(bad, 3).empty());
  // Scale invariance of the culling, down to tiny and up to huge tensors.
  Random rng(54);
  for (int i = 0; i < 200; ++i)
  {
    Matrix3 t[4];
    for (auto& m : t)
    {
      m = rng.Symmetric();
    }
    const bool reference = dg::TetrahedronMayBeDegenerate(t, 2);
    for (const double scale : { 0x1p-300, 0x1p-40, 0x1p40, 0x1p300 })
    {
      Matrix3 ts[4];
      for (int v = 0; v < 4; ++v)
      {
        ts[v] = scale * t[v];
      }
      EXPECT_EQ(dg::TetrahedronMayBeDegenerate(ts, 2), reference) << "scale " << scale;
    }
  }
}

// ---------------------------------------------------------------------------
// Known straight curves: classification

TEST(DegenerateClassify, StraightLines)
{
  Random rng(61);
  struct Case
  {
    LinearField Field;
    bool Linear;
    double Delta;
  };
  const Case cases[] = { { AxisField(1, 1), true, 1.0 }, { AxisField(-1, 1), true, -1.0 },
    { AxisField(1, -1), false, 1.0 }, { AxisField(-1, -1), false, -1.0 } };
  for (const Case& c : cases)
  {
    for (int i = 0; i < 50; ++i)
    {
      // Identity first, then random rotations and translations.
      const Matrix3 r = i == 0 ? Matrix3::Identity() : rng.Rotation();
      const Vector3 centre = i == 0 ? Vector3::Zero() : rng.InBall(3.0);
      const LinearField f = c.Field.Transformed(r, centre);
      const Vector3 x = centre + r * Vector3(0, 0, rng.Uniform(-0.5, 0.5));
      const dg::PointClassification pc = dg::Classify(f.At(x), f.G);
      EXPECT_EQ(pc.Linear, c.Linear);
      EXPECT_NEAR(pc.Delta, c.Delta, 1e-12);
      EXPECT_LE(SignlessDistance(pc.NonDegenerate, r.col(2)), 1e-12);
      EXPECT_LE(SignlessDistance(pc.Tangent, r.col(2)), 1e-10);
      EXPECT_NEAR(pc.NonDegenerate.norm(), 1.0, 1e-14);
      // The strength: ||deviator of diag(0, 0, +-1)|| = sqrt(2/3).
      EXPECT_NEAR(pc.Strength, std::sqrt(2.0 / 3.0), 1e-12);
      // Delta does not depend on the frame (u, v) of the degenerate plane.
      for (const double angle : { 0.3, 1.1, 2.5 })
      {
        EXPECT_NEAR(DeltaInFrame(pc.NonDegenerate, f.G, angle), pc.Delta, 1e-12);
      }
      // Canonical signs: largest component positive.
      Eigen::Index k = 0;
      pc.NonDegenerate.cwiseAbs().maxCoeff(&k);
      EXPECT_GT(pc.NonDegenerate[k], 0.0);
      pc.Tangent.cwiseAbs().maxCoeff(&k);
      EXPECT_GT(pc.Tangent[k], 0.0);
    }
  }
  // Delta scales with the gradient squared and is frame-independent for a
  // generic gradient too.
  const LinearField f = AxisField(1, 1);
  Matrix3 g[3];
  for (auto& gk : g)
  {
    gk = rng.Symmetric();
  }
  const dg::PointClassification pc = dg::Classify(f.T0, g);
  for (const double angle : { 0.0, 0.7, 2.0, 4.0 })
  {
    EXPECT_NEAR(DeltaInFrame(pc.NonDegenerate, g, angle), pc.Delta, 1e-12);
  }
}

TEST(DegenerateClassify, LinearFieldGradient)
{
  Random rng(62);
  for (int i = 0; i < 200; ++i)
  {
    LinearField f;
    f.T0 = rng.Symmetric();
    for (auto& g : f.G)
    {
      g = rng.Symmetric();
    }
    Vector3 p[4];
    Matrix3 t[4];
    for (int v = 0; v < 4; ++v)
    {
      p[v] = rng.InBall(1.0);
      t[v] = f.At(p[v]);
    }
    Matrix3 g[3];
    dg::LinearFieldGradient(p, t, g);
    const double volume = std::abs((p[1] - p[0]).dot((p[2] - p[0]).cross(p[3] - p[0])));
    const double tol = 1e-13 / std::max(volume, 1e-3);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_LE((g[k] - f.G[k]).cwiseAbs().maxCoeff(), tol) << "tet " << i;
    }
  }
  // A flat tetrahedron: zero gradients.
  const Vector3 p[4] = { Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(1, 1, 0) };
  const Matrix3 t[4] = { Matrix3::Identity(), Matrix3::Zero(), Matrix3::Identity(), Matrix3::Zero() };
  Matrix3 g[3];
  dg::LinearFieldGradient(p, t, g);
  for (const auto& gk : g)
  {
    EXPECT_EQ(gk, Matrix3::Zero());
  }
}

// ---------------------------------------------------------------------------
// Degenerate points on faces

TEST(DegenerateFacePoints, StraightLinePiercings)
{
  Random rng(71);
  int pierced = 0, missed = 0;
  double worst = 0.0;
  const int n = TestCount(1000);
  for (int i = 0; i < n; ++i)
  {
    const Matrix3 r = rng.Rotation();
    const Vector3 c = rng.InBall(2.0);
    const LinearField f = AxisField(i % 2 ? 1 : -1, i % 3 ? 1 : -1).Transformed(r, c);
    // A random triangle; the line x = c + s r e_z pierces its plane at a known point.
    Vector3 q[3];
    const Vector3 centre = c + r * Vector3(rng.Uniform(-0.2, 0.2), rng.Uniform(-0.2, 0.2), rng.Uniform(-1, 1));
    for (auto& v : q)
    {
      v = centre + rng.InBall(0.5);
    }
    const Vector3 n = (q[1] - q[0]).cross(q[2] - q[0]);
    const Vector3 dir = r.col(2);
    if (std::abs(n.normalized().dot(dir)) < 0.05)
    {
      continue; // nearly parallel: skip
    }
    const double s = n.dot(q[0] - c) / n.dot(dir);
    const Vector3 x = c + s * dir;
    // Barycentric coordinates of x (independent: areas).
    const Vector3 b((q[1] - x).cross(q[2] - x).dot(n) / n.squaredNorm(),
      (q[2] - x).cross(q[0] - x).dot(n) / n.squaredNorm(), (q[0] - x).cross(q[1] - x).dot(n) / n.squaredNorm());
    const Matrix3 t[3] = { f.At(q[0]), f.At(q[1]), f.At(q[2]) };
    const std::vector<Vector3> found = dg::DegeneratePointsOnTriangle(t, 3);
    if (b.minCoeff() > 1e-6)
    {
      ++pierced;
      ASSERT_EQ(found.size(), 1u) << "pierced triangle " << i << ", expected b = " << b.transpose();
      const double err = (found[0] - b).cwiseAbs().maxCoeff();
      worst = std::max(worst, err);
      EXPECT_LE(err, 1e-9);
      EXPECT_NEAR(found[0].sum(), 1.0, 1e-15);
    }
    else if (b.minCoeff() < -1e-6)
    {
      ++missed;
      EXPECT_TRUE(found.empty()) << "triangle " << i << " not pierced, found " << found.size();
    }
  }
  std::printf("[ info ] %d pierced triangles (max barycentric error %.2e), %d not pierced\n", pierced, worst, missed);
  EXPECT_GT(pierced, n / 10);
  EXPECT_GT(missed, n / 10);

  // A triangle parallel to the line, close to it: nothing.
  const LinearField f = AxisField(1, 1);
  const Matrix3 t[3] = { f.At(Vector3(0.01, -0.2, -0.3)), f.At(Vector3(0.01, 0.3, -0.2)), f.At(Vector3(0.01, 0.0, 0.4)) };
  EXPECT_TRUE(dg::DegeneratePointsOnTriangle(t, 4).empty());
}

TEST(DegenerateFacePoints, EdgesAndVerticesAreShared)
{
  Random rng(72);
  for (int i = 0; i < TestCount(300); ++i)
  {
    const Matrix3 r = rng.Rotation();
    const Vector3 c = rng.InBall(1.0);
    const LinearField f = AxisField(i % 2 ? 1 : -1, 1).Transformed(r, c);
    // An edge a-b crossing the line at x (weights 1 - u, u), two triangles on it
    // with their vertices in different orders.
    const Vector3 x = c + r * Vector3(0, 0, rng.Uniform(-0.5, 0.5));
    const Vector3 w = rng.Direction();
    const double u = rng.Uniform(0.1, 0.9);
    const double len = rng.Uniform(0.05, 0.6);
    const Vector3 a = x - u * len * w, b = x + (1.0 - u) * len * w;
    const Vector3 pc = x + len * rng.Direction(), pd = x + len * rng.Direction();
    const Matrix3 ta = f.At(a), tb = f.At(b);
    const Matrix3 t1[3] = { ta, tb, f.At(pc) };
    const Matrix3 t2[3] = { f.At(pd), tb, ta };
    const std::vector<Vector3> p1 = dg::DegeneratePointsOnTriangle(t1, 3);
    const std::vector<Vector3> p2 = dg::DegeneratePointsOnTriangle(t2, 3);
    ASSERT_EQ(p1.size(), 1u) << "case " << i;
    ASSERT_EQ(p2.size(), 1u) << "case " << i;
    // Bit for bit the same weights on the shared edge, exactly 0 on the third vertex.
    EXPECT_EQ(p1[0][0], p2[0][2]);
    EXPECT_EQ(p1[0][1], p2[0][1]);
    EXPECT_EQ(p1[0][2], 0.0);
    EXPECT_EQ(p2[0][0], 0.0);
    // The weights of a (1 - u) and b (u) are the crossing's, up to the
    // accuracy of the edge's 1D solve.
    EXPECT_NEAR(p1[0][1], u, 1e-9);
  }
  // A vertex on the line: every triangle of a fan around it reports exactly that vertex.
  const LinearField f = AxisField(1, -1);
  const Vector3 v(0, 0, 0.1);
  for (int i = 0; i < 20; ++i)
  {
    const Vector3 q1 = v + 0.3 * rng.Direction(), q2 = v + 0.3 * rng.Direction();
    const Matrix3 t[3] = { f.At(q1), f.At(v), f.At(q2) };
    const std::vector<Vector3> p = dg::DegeneratePointsOnTriangle(t, 3);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0], Vector3(0, 1, 0));
  }
}

TEST(DegenerateFacePoints, CurvedCurveOnPlanes)
{
  // The curve of AxisField(1, 1, k1, k2) pierces every plane z = z0 (the
  // field solver finds it on a triangle in that plane) and rotated planes.
  Random rng(73);
  double worst = 0.0;
  for (int i = 0; i < TestCount(400); ++i)
  {
    const CurvedCurve curve{ rng.Uniform(-5, 5), rng.Uniform(-3, 3) };
    const LinearField f = AxisField(1, 1, curve.K1, curve.K2);
    const double z = rng.Uniform(-0.4, 0.4);
    const Vector3 x = curve.Point(z);
    // A triangle in the plane z around x (x at barycentric l).
    const Eigen::Vector3d l = rng.Barycentric<3>();
    Vector3 q[3], d[3];
    const double size = rng.Uniform(0.01, 0.3);
    for (auto& v : d)
    {
      v = rng.InBall(size);
      v[2] = 0.0;
    }
    const Vector3 mean = l[0] * d[0] + l[1] * d[1] + l[2] * d[2];
    for (int v = 0; v < 3; ++v)
    {
      q[v] = x + d[v] - mean;
    }
    const Matrix3 t[3] = { f.At(q[0]), f.At(q[1]), f.At(q[2]) };
    const std::vector<Vector3> found = dg::DegeneratePointsOnTriangle(t, 3);
    // The other curve branch (x <= -1) is far away; exactly one point.
    ASSERT_EQ(found.size(), 1u) << "k1 " << curve.K1 << " k2 " << curve.K2 << " z " << z;
    const Vector3 y = found[0][0] * q[0] + found[0][1] * q[1] + found[0][2] * q[2];
    worst = std::max(worst, (y - x).norm());
    EXPECT_LE((y - x).norm(), 1e-9);
    EXPECT_LE((found[0] - l).cwiseAbs().maxCoeff(), 1e-9);
    // Classification there: linear, e and tangent as in closed form.
    const dg::PointClassification pc = dg::Classify(f.At(y), f.G);
    EXPECT_TRUE(pc.Linear);
    EXPECT_LE(SignlessDistance(pc.NonDegenerate, curve.NonDegenerate(z)), 1e-9);
    EXPECT_LE(SignlessDistance(pc.Tangent, curve.Tangent(z)), 1e-8);
  }
  std::printf("[ info ] curved curve on planes z = const: max position error %.2e\n", worst);

  // A long thin triangle (25 units) with the piercing near one end: the
  // Newton guess from the level-3 leaves falls into a local minimum of ||f||;
  // the deeper subdivision of those leaves finds the point.
  const CurvedCurve curve{ 0.73489053586678477, -0.76660279108225948 };
  const LinearField f = AxisField(1, 1, curve.K1, curve.K2);
  const double z = -0.23944208536413311;
  const Vector3 q[3] = { Vector3(2.0964417430568791, -25.050042577779038, z),
    Vector3(0.16722267462229673, 0.029070816159147202, z), Vector3(-0.023777260566813875, 0.13488661177350586, z) };
  const Matrix3 t[3] = { f.At(q[0]), f.At(q[1]), f.At(q[2]) };
  const std::vector<Vector3> found = dg::DegeneratePointsOnTriangle(t, 3);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_LE((found[0][0] * q[0] + found[0][1] * q[1] + found[0][2] * q[2] - curve.Point(z)).norm(), 1e-9);
}

// ---------------------------------------------------------------------------
// Transition points

TEST(DegenerateTransition, KnownTransitionPoints)
{
  const CurvedCurve curve{ -4.0, 0.0 };
  const double zStar = curve.TransitionZ();
  EXPECT_NEAR(zStar, std::sqrt(7.0 / 288.0), 1e-15);
  const Vector3 expected(1.0 / 6.0, 0.0, zStar);
  EXPECT_LE((curve.Point(zStar) - expected).norm(), 1e-15);
  const LinearField base = AxisField(1, 1, curve.K1, curve.K2);

  // Found numerically, independently of the closed form: the curve point on
  // planes z = const by the face solver, classified. Delta and Tangent . e
  // (oriented continuously) change sign between the same two planes; bisection
  // on z of the sign of Tangent . e then locates the transition points.
  struct OnPlane
  {
    bool Found = false;
    Vector3 X;
    double Delta = 0.0, Dot = 0.0;
  };
  auto onPlane = [&](double z) {
    OnPlane out;
    const Vector3 q[3] = { Vector3(-0.4, -1.0, z), Vector3(1.8, 0.0, z), Vector3(-0.4, 1.0, z) };
    const Matrix3 t[3] = { base.At(q[0]), base.At(q[1]), base.At(q[2]) };
    const std::vector<Vector3> found = dg::DegeneratePointsOnTriangle(t, 3);
    if (found.size() != 1)
    {
      return out;
    }
    out.Found = true;
    out.X = found[0][0] * q[0] + found[0][1] * q[1] + found[0][2] * q[2];
    const dg::PointClassification pc = dg::Classify(base.At(out.X), base.G);
    const Vector3 tangent = pc.Tangent[2] < 0.0 ? Vector3(-pc.Tangent) : pc.Tangent; // along +z
    const Vector3 e = pc.NonDegenerate[2] < 0.0 ? Vector3(-pc.NonDegenerate) : pc.NonDegenerate;
    out.Delta = pc.Delta;
    out.Dot = tangent.dot(e);
    return out;
  };
  std::vector<Vector3> numerical;
  {
    const int planes = 200;
    OnPlane prev;
    double prevZ = 0.0;
    for (int i = 0; i <= planes; ++i)
    {
      // Planes off z = 0, where the field is also degenerate on the circle x^2 + y^2 = 1.
      const double z = -0.45 + 0.9 * (i + 1.0 / 3.0) / double(planes);
      const OnPlane now = onPlane(z);
      ASSERT_TRUE(now.Found) << "z " << z;
      EXPECT_EQ(now.Delta > 0.0, std::abs(z) < zStar) << "z " << z; // wedge for |z| < z*
      if (i > 0 && (now.Delta > 0.0) != (prev.Delta > 0.0))
      {
        EXPECT_NE(now.Dot > 0.0, prev.Dot > 0.0) << "z " << z;
        double lo = prevZ, hi = z;
        const bool loPositive = prev.Dot > 0.0;
        OnPlane mid;
        for (int it = 0; it < 60 && hi - lo > 1e-13; ++it)
        {
          mid = onPlane(0.5 * (lo + hi));
          ASSERT_TRUE(mid.Found);
          ((mid.Dot > 0.0) == loPositive ? lo : hi) = 0.5 * (lo + hi);
        }
        numerical.push_back(mid.X);
        EXPECT_NEAR(std::abs(0.5 * (lo + hi)), zStar, 1e-9);
      }
      prev = now;
      prevZ = z;
    }
    ASSERT_EQ(numerical.size(), 2u);
    std::printf("[ info ] transition points by bisection on planes: z = %.12f, %.12f (closed form +-%.12f)\n",
      numerical[0][2], numerical[1][2], zStar);
  }

  // TransitionPoint from curve points around +-z*, in the field, rotated and translated copies.
  Random rng(81);
  for (int i = 0; i < 30; ++i)
  {
    const Matrix3 r = i == 0 ? Matrix3::Identity() : rng.Rotation();
    const Vector3 c = i == 0 ? Vector3::Zero() : rng.InBall(2.0);
    const LinearField f = base.Transformed(r, c);
    for (const double sign : { 1.0, -1.0 })
    {
      const double z0 = sign * zStar + rng.Uniform(-0.04, -0.005), z1 = sign * zStar + rng.Uniform(0.005, 0.04);
      const Vector3 a = c + r * curve.Point(z0), b = c + r * curve.Point(z1);
      const dg::PointClassification ca = dg::Classify(f.At(a), f.G), cb = dg::Classify(f.At(b), f.G);
      ASSERT_NE(ca.Delta > 0.0, cb.Delta > 0.0);
      const Vector3 x = dg::TransitionPoint(a, b, f.At(a), f.At(b), f.G);
      const Vector3 want = c + r * curve.Point(sign * zStar);
      EXPECT_LE((x - want).norm(), 1e-9) << "case " << i << " sign " << sign;
      EXPECT_LE((x - (c + r * numerical[sign > 0 ? 1 : 0])).norm(), 1e-8);
      // There the tangent lies in the degenerate plane.
      const dg::PointClassification px = dg::Classify(f.At(x), f.G);
      EXPECT_LE(std::abs(px.Tangent.dot(px.NonDegenerate)), 1e-8);
      EXPECT_LE(std::abs(curve.Tangent(sign * zStar).dot(curve.NonDegenerate(sign * zStar))), 1e-14);
      // Delta changes sign exactly there: just before and after.
      for (const double dz : { 1e-6, -1e-6 })
      {
        const double zz = sign * zStar + dz;
        const double d = dg::Classify(f.At(c + r * curve.Point(zz)), f.G).Delta;
        // Wedge for |z| < z*, trisector beyond.
        EXPECT_EQ(d > 0.0, std::abs(zz) < zStar) << "z " << zz;
      }
    }
  }
  // Same signs at both ends: the end with the smaller |Delta|.
  const Vector3 a = curve.Point(0.0), b = curve.Point(0.05);
  EXPECT_LE((dg::TransitionPoint(a, b, base.At(a), base.At(b), base.G) - b).norm(), 1e-9);
}

// ---------------------------------------------------------------------------
// Curve segments through tetrahedra

TEST(DegenerateConnect, StraightLineThroughTetrahedra)
{
  Random rng(91);
  int tested = 0;
  const int n = TestCount(300);
  for (int i = 0; i < n; ++i)
  {
    const Matrix3 r = rng.Rotation();
    const Vector3 c = rng.InBall(1.0);
    const LinearField f = AxisField(i % 2 ? 1 : -1, i % 3 ? 1 : -1).Transformed(r, c);
    const Vector3 x = c + r * Vector3(0, 0, rng.Uniform(-0.3, 0.3));
    Vector3 p[4];
    TetAround(rng, x, rng.Barycentric<4>(), rng.Uniform(0.05, 0.3), p);
    Matrix3 t[4];
    for (int v = 0; v < 4; ++v)
    {
      t[v] = f.At(p[v]);
    }
    std::vector<Vector3> points = FacePoints(p, t, 3);
    ASSERT_EQ(points.size(), 2u) << "tet " << i; // entry and exit of the line
    for (const Vector3& y : points)
    {
      // On the line.
      const Vector3 local = r.transpose() * (y - c);
      EXPECT_LE(std::hypot(local[0], local[1]), 1e-9);
    }
    // Tangent: the line direction, at both points.
    Matrix3 g[3];
    dg::LinearFieldGradient(p, t, g);
    for (const Vector3& y : points)
    {
      EXPECT_LE(SignlessDistance(dg::Classify(f.At(y), g).Tangent, r.col(2)), 1e-8);
    }
    auto pairs = dg::ConnectFacePoints(p, t, points);
    ASSERT_EQ(pairs.size(), 1u);
    // With a third, spurious point on a face (not on the curve): the tracing
    // joins the real pair and leaves the spurious one unpaired.
    const Vector3 spurious = (p[1] + p[2] + p[3]) / 3.0;
    if ((spurious - points[0]).norm() < 0.2 * (p[1] - p[2]).norm() ||
      (spurious - points[1]).norm() < 0.2 * (p[1] - p[2]).norm())
    {
      continue;
    }
    const int where = i % 3;
    points.insert(points.begin() + std::min<int>(where, 2), spurious);
    const int s = std::min<int>(where, 2);
    pairs = dg::ConnectFacePoints(p, t, points);
    ASSERT_EQ(pairs.size(), 1u) << "tet " << i;
    EXPECT_NE(pairs[0].first, s);
    EXPECT_NE(pairs[0].second, s);
    // Spurious points first and last: after the real pair, the two left are
    // the last one and one tried already; they are not joined.
    const Vector3 spurious2 = (p[0] + p[1] + p[2]) / 3.0;
    if ((spurious2 - points[s == 0 ? 1 : 0]).norm() >= 0.2 * (p[1] - p[2]).norm() &&
      (spurious2 - points[s == 2 ? 1 : 2]).norm() >= 0.2 * (p[1] - p[2]).norm())
    {
      std::vector<Vector3> four = points;
      std::rotate(four.begin(), four.begin() + s, four.begin() + s + 1); // spurious first
      four.push_back(spurious2);
      pairs = dg::ConnectFacePoints(p, t, four);
      ASSERT_EQ(pairs.size(), 1u) << "tet " << i;
      EXPECT_EQ(std::min(pairs[0].first, pairs[0].second), 1);
      EXPECT_EQ(std::max(pairs[0].first, pairs[0].second), 2);
    }
    ++tested;
  }
  EXPECT_GT(tested, n / 2);
}

TEST(DegenerateConnect, TwoCurvePiecesInOneTetrahedron)
{
  // The curve of AxisField(1, 1, -4, 0) is x = (sqrt(1 + 32 z^2) - 1)/2 in the
  // plane y = 0, with its apex at the origin. This thin tetrahedron lies at
  // x in [0.1, 0.55] and misses the apex, so the curve passes through it twice:
  // for z in about [0.149, 0.251] and [-0.251, -0.149] (checked below).
  const CurvedCurve curve{ -4.0, 0.0 };
  const LinearField base = AxisField(1, 1, curve.K1, curve.K2);
  const Vector3 p0[4] = { Vector3(0.1, -0.15, -0.6), Vector3(0.1, 0.15, 0.6), Vector3(0.55, -0.3, 0.05),
    Vector3(0.55, 0.3, -0.05) };
  Random rng(92);
  for (int i = 0; i < 10; ++i)
  {
    const Matrix3 r = i == 0 ? Matrix3::Identity() : rng.Rotation();
    const Vector3 c = i == 0 ? Vector3::Zero() : rng.InBall(1.0);
    const LinearField f = base.Transformed(r, c);
    Vector3 p[4];
    Matrix3 t[4];
    for (int v = 0; v < 4; ++v)
    {
      p[v] = c + r * p0[v];
      t[v] = f.At(p[v]);
    }
    // The construction: two pieces of the curve inside.
    const dg::detail::Barycentric bary(p);
    int pieces = 0;
    bool inside = false;
    for (int k = 0; k <= 10000; ++k)
    {
      const bool now = bary(c + r * curve.Point(-0.5 + k * 1e-4)).minCoeff() >= 0.0;
      pieces += now && !inside;
      inside = now;
    }
    ASSERT_EQ(pieces, 2);
    EXPECT_TRUE(dg::TetrahedronMayBeDegenerate(t, 3));

    std::vector<Vector3> points = FacePoints(p, t, 3);
    ASSERT_EQ(points.size(), 4u);
    std::vector<double> z;
    for (const Vector3& y : points)
    {
      const Vector3 local = r.transpose() * (y - c);
      EXPECT_LE((local - curve.Point(local[2])).norm(), 1e-9);
      z.push_back(local[2]);
    }
    const auto pairs = dg::ConnectFacePoints(p, t, points);
    ASSERT_EQ(pairs.size(), 2u);
    for (const auto& pr : pairs)
    {
      // Joined within one piece: same side of z = 0.
      EXPECT_EQ(z[pr.first] > 0.0, z[pr.second] > 0.0);
    }
    EXPECT_NE(z[pairs[0].first] > 0.0, z[pairs[1].first] > 0.0);
  }
}
