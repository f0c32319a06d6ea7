/**
 * @file tsDegenerateCurves.h
 * @brief Degenerate curves of 3D symmetric tensor fields, piecewise linear on
 * tetrahedra: Zheng-Pang's constraint functions (thesis 2.2.2, eqs.
 * 2.24-2.25), Bernstein-Bezier culling and isolation (6.2), degenerate points
 * on faces, their classification (linear / planar, wedge / trisector), curve
 * segments through a tetrahedron and transition points (2.2.2, 6.1.2).
 *
 * VTK-free; header-only C++17 on Eigen. Everything is computed on deviators
 * (thesis 2.2.1): the seven constraints are invariant under adding an
 * isotropic part, and so are the eigenvectors.
 *
 * Setting. In a tetrahedron with vertex positions p[4] and vertex tensors
 * T[4], T(x) = sum_i lambda_i(x) T_i (barycentric lambda). The constraints are
 * homogeneous cubics in the tensor's components, so over a tetrahedron (a
 * triangle) each is a cubic in the barycentric coordinates whose 20 (10)
 * Bernstein-Bezier coefficients are the values of the cubic's blossom (its
 * symmetric trilinear form F, F(T, T, T) = f(T)) at the vertex tensors:
 * c_{ijk} = F(T_i, T_j, T_k) (tsBernstein.h).
 *
 * Tolerances. Internally every cell's tensors are scaled by a power of two so
 * that their largest deviator entry lies in [1/2, 1); the tolerances below
 * are relative to that scale.
 */
#ifndef tsDegenerateCurves_h
#define tsDegenerateCurves_h

#include "tsBernstein.h"
#include "tsSymmetricTensor.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace tensorscope
{
namespace degenerate
{

using Vector7 = Eigen::Matrix<double, 7, 1>;

/**
 * eq. 2.24: the seven cubic constraint functions (fx, fy1, fy2, fy3, fz1, fz2,
 * fz3) of the symmetric part of @p t, evaluated on its deviator (they are
 * invariant under adding an isotropic part). All vanish iff the tensor is
 * degenerate; eq. 2.25: fx^2 + fy1^2 + fy2^2 + fy3^2 + 15 (fz1^2 + fz2^2 +
 * fz3^2) is the discriminant D (eq. 2.22).
 */
inline Vector7 Constraints(const Matrix3& t)
{
  const Matrix3 a = Deviator(SymmetricPart(t));
  const double t00 = a(0, 0), t11 = a(1, 1), t22 = a(2, 2);
  const double t01 = a(0, 1), t02 = a(0, 2), t12 = a(1, 2);
  const double s00 = t00 * t00, s11 = t11 * t11, s22 = t22 * t22;
  const double s01 = t01 * t01, s02 = t02 * t02, s12 = t12 * t12;
  Vector7 f;
  f[0] = t00 * (s11 - s22) + t00 * (s01 - s02) + t11 * (s22 - s00) + t11 * (s12 - s01) +
    t22 * (s00 - s11) + t22 * (s02 - s12);
  f[1] = t12 * (2.0 * (s12 - s00) - (s02 + s01) + 2.0 * (t11 * t00 + t22 * t00 - t11 * t22)) +
    t01 * t02 * (2.0 * t00 - t22 - t11);
  f[2] = t02 * (2.0 * (s02 - s11) - (s01 + s12) + 2.0 * (t22 * t11 + t00 * t11 - t22 * t00)) +
    t12 * t01 * (2.0 * t11 - t00 - t22);
  f[3] = t01 * (2.0 * (s01 - s22) - (s12 + s02) + 2.0 * (t00 * t22 + t11 * t22 - t00 * t11)) +
    t02 * t12 * (2.0 * t22 - t11 - t00);
  f[4] = t12 * (s02 - s01) + t01 * t02 * (t11 - t22);
  f[5] = t02 * (s01 - s12) + t12 * t01 * (t22 - t00);
  f[6] = t01 * (s12 - s02) + t02 * t12 * (t00 - t11);
  return f;
}

/// eq. 2.25: the discriminant as the weighted sum of squares of the constraints.
inline double DiscriminantFromConstraints(const Vector7& f)
{
  return f.head<4>().squaredNorm() + 15.0 * f.tail<3>().squaredNorm();
}

namespace detail
{

/// Symmetric tensor as 6 components in the order xx, yy, zz, xy, xz, yz.
using Tensor6 = Eigen::Matrix<double, 6, 1>;
/// Partial derivatives (rows: the 6 components) of the 7 constraints.
using Gradient67 = Eigen::Matrix<double, 6, 7>;

inline Tensor6 DeviatorComponents(const Matrix3& t)
{
  const double mean = (t(0, 0) + t(1, 1) + t(2, 2)) / 3.0;
  Tensor6 c;
  c << t(0, 0) - mean, t(1, 1) - mean, t(2, 2) - mean, 0.5 * (t(0, 1) + t(1, 0)),
    0.5 * (t(0, 2) + t(2, 0)), 0.5 * (t(1, 2) + t(2, 1));
  return c;
}

inline Matrix3 FromComponents(const Tensor6& c)
{
  Matrix3 m;
  m << c[0], c[3], c[4], c[3], c[1], c[5], c[4], c[5], c[2];
  return m;
}

/// ||T||_F^2 of a symmetric tensor in 6 components (off-diagonals count twice).
inline double FrobeniusSquared(const Tensor6& c)
{
  return c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + 2.0 * (c[3] * c[3] + c[4] * c[4] + c[5] * c[5]);
}

inline double Determinant(const Tensor6& c)
{
  return c[0] * (c[1] * c[2] - c[5] * c[5]) - c[3] * (c[3] * c[2] - c[5] * c[4]) +
    c[4] * (c[3] * c[5] - c[1] * c[4]);
}

/// One monomial coef * x_a x_b x_c of a constraint (components as in Tensor6).
struct Monomial
{
  signed char Constraint;
  signed char Coefficient;
  unsigned char A, B, C;
};

/// eq. 2.24 expanded into monomials: 0 xx, 1 yy, 2 zz, 3 xy, 4 xz, 5 yz.
inline const std::array<Monomial, 54>& ConstraintMonomials()
{
  static const std::array<Monomial, 54> table = { {
    // fx
    { 0, 1, 0, 1, 1 }, { 0, -1, 0, 2, 2 }, { 0, 1, 0, 3, 3 }, { 0, -1, 0, 4, 4 },
    { 0, 1, 1, 2, 2 }, { 0, -1, 1, 0, 0 }, { 0, 1, 1, 5, 5 }, { 0, -1, 1, 3, 3 },
    { 0, 1, 2, 0, 0 }, { 0, -1, 2, 1, 1 }, { 0, 1, 2, 4, 4 }, { 0, -1, 2, 5, 5 },
    // fy1
    { 1, 2, 5, 5, 5 }, { 1, -2, 5, 0, 0 }, { 1, -1, 5, 4, 4 }, { 1, -1, 5, 3, 3 },
    { 1, 2, 5, 1, 0 }, { 1, 2, 5, 2, 0 }, { 1, -2, 5, 1, 2 }, { 1, 2, 3, 4, 0 },
    { 1, -1, 3, 4, 2 }, { 1, -1, 3, 4, 1 },
    // fy2
    { 2, 2, 4, 4, 4 }, { 2, -2, 4, 1, 1 }, { 2, -1, 4, 3, 3 }, { 2, -1, 4, 5, 5 },
    { 2, 2, 4, 2, 1 }, { 2, 2, 4, 0, 1 }, { 2, -2, 4, 2, 0 }, { 2, 2, 5, 3, 1 },
    { 2, -1, 5, 3, 0 }, { 2, -1, 5, 3, 2 },
    // fy3
    { 3, 2, 3, 3, 3 }, { 3, -2, 3, 2, 2 }, { 3, -1, 3, 5, 5 }, { 3, -1, 3, 4, 4 },
    { 3, 2, 3, 0, 2 }, { 3, 2, 3, 1, 2 }, { 3, -2, 3, 0, 1 }, { 3, 2, 4, 5, 2 },
    { 3, -1, 4, 5, 1 }, { 3, -1, 4, 5, 0 },
    // fz1, fz2, fz3
    { 4, 1, 5, 4, 4 }, { 4, -1, 5, 3, 3 }, { 4, 1, 3, 4, 1 }, { 4, -1, 3, 4, 2 },
    { 5, 1, 4, 3, 3 }, { 5, -1, 4, 5, 5 }, { 5, 1, 5, 3, 2 }, { 5, -1, 5, 3, 0 },
    { 6, 1, 3, 5, 5 }, { 6, -1, 3, 4, 4 }, { 6, 1, 4, 5, 0 }, { 6, -1, 4, 5, 1 },
  } };
  return table;
}

/**
 * G(y, z) with x^T G(y, z) = F(x, y, z), F the blossom (symmetric trilinear
 * form) of each constraint: column k, row a is F_k(e_a, y, z). In particular
 * 3 G(t, t) is the gradient of the constraints at t.
 */
inline Gradient67 PolarGradient(const Tensor6& y, const Tensor6& z)
{
  Gradient67 g = Gradient67::Zero();
  for (const Monomial& m : ConstraintMonomials())
  {
    const double w = m.Coefficient / 6.0;
    g(m.A, m.Constraint) += w * (y[m.B] * z[m.C] + y[m.C] * z[m.B]);
    g(m.B, m.Constraint) += w * (y[m.A] * z[m.C] + y[m.C] * z[m.A]);
    g(m.C, m.Constraint) += w * (y[m.A] * z[m.B] + y[m.B] * z[m.A]);
  }
  return g;
}

/// Deviators of @p count tensors as columns, scaled by a power of two so that
/// the largest entry lies in [1/2, 1). False for an all-zero (isotropic) or
/// non-finite input.
template <int N>
inline bool NormalizedDeviators(const Matrix3* t, Eigen::Matrix<double, 6, N>& a, int* exponent = nullptr)
{
  for (int i = 0; i < N; ++i)
  {
    a.col(i) = DeviatorComponents(t[i]);
  }
  const double m = a.cwiseAbs().maxCoeff();
  if (!(m > 0.0) || !std::isfinite(m))
  {
    return false;
  }
  int e = 0;
  std::frexp(m, &e);
  a *= std::ldexp(1.0, -e);
  if (exponent)
  {
    *exponent = e;
  }
  return true;
}

/**
 * The cheap bound (Weyl). For x in the simplex, T(x) = T_c + E(x) with T_c
 * the centroid tensor and E(x) = sum_i lambda_i (T_i - T_c). By Weyl's
 * inequalities each eigenvalue gap of T(x) differs from that of T_c by at most
 * the spread lambda_max(E) - lambda_min(E) <= sqrt(2) ||E||_F <= sqrt(2)
 * max_i ||T_i - T_c||_F =: g (the spread is convex). So if both gaps of T_c
 * exceed g, the simplex holds no degenerate point. The gaps are not computed:
 * for a traceless T_c with q = a^2 + ab + b^2 = 1.5 ||T_c||^2 fixed, the
 * discriminant D = (a b (a + b))^2 = ||T_c||^6/2 - 27 det(T_c)^2 (thesis 2.2.2)
 * grows with the smaller gap, so min(a, b) > g iff D > (g M (g + M))^2 with
 * M = (sqrt(4 q - 3 g^2) - g)/2 the larger gap that goes with a smaller gap g.
 * Returns true when this proves the simplex free of degenerate points; the
 * margins cover rounding (tensors of size about 1).
 */
template <int N>
inline bool CulledByBound(const Eigen::Matrix<double, 6, N>& a)
{
  const Tensor6 c = a.rowwise().sum() * (1.0 / N);
  double r2 = 0.0;
  for (int i = 0; i < N; ++i)
  {
    r2 = std::max(r2, FrobeniusSquared(a.col(i) - c));
  }
  const double s2 = FrobeniusSquared(c);
  const double q = 1.5 * s2;
  const double g2 = 2.0 * r2 * (1.0 + 1e-12);
  if (!(3.0 * g2 < q))
  {
    return false;
  }
  const double g = std::sqrt(g2);
  const double larger = 0.5 * (std::sqrt(4.0 * q - 3.0 * g2) - g);
  const double h = g * larger * (g + larger);
  const double det = Determinant(c);
  const double s6 = s2 * s2 * s2;
  const double d = 0.5 * s6 - 27.0 * det * det;
  return d > h * h + 1e-13 * s6;
}

/// Absolute margin on the (scaled) BB coefficients: a constraint culls only
/// when all its coefficients exceed it in magnitude with one sign. It covers
/// the rounding of the blossom and of the subdivision (about 1e-13).
constexpr double BernsteinMargin = 1e-11;

template <int N>
using Coefficients = Eigen::Matrix<double, bernstein::CubicSimplex<N>::Size, 7>;

/// The BB coefficients (rows: multi-indices, columns: constraints) of the
/// seven constraints over the simplex with vertex tensors (6-component
/// columns) @p a: c_{ijk} = F(a_i, a_j, a_k).
template <int N>
inline Coefficients<N> ConstraintCoefficients(const Eigen::Matrix<double, 6, N>& a)
{
  using BB = bernstein::CubicSimplex<N>;
  Coefficients<N> c;
  for (int j = 0; j < N; ++j)
  {
    for (int k = j; k < N; ++k)
    {
      const Gradient67 g = PolarGradient(a.col(j), a.col(k));
      for (int i = 0; i <= j; ++i)
      {
        c.row(BB::Index(i, j, k)) = a.col(i).transpose() * g;
      }
    }
  }
  return c;
}

/// True when some constraint's coefficients all have one strict sign (beyond the margin).
template <int N>
inline bool CulledBySigns(const Coefficients<N>& c)
{
  for (int k = 0; k < 7; ++k)
  {
    if (c.col(k).minCoeff() > BernsteinMargin || c.col(k).maxCoeff() < -BernsteinMargin)
    {
      return true;
    }
  }
  return false;
}

} // namespace detail

/// Counters of the culling (optional).
struct CullStatistics
{
  std::size_t Calls = 0;            ///< simplices tested
  std::size_t Isotropic = 0;        ///< all vertex deviators zero (or not finite): kept
  std::size_t CulledByBound = 0;    ///< culled by the cheap (Weyl) bound at the root
  std::size_t CulledByBernstein = 0;///< culled by the BB signs, at the root or after subdivision
  std::size_t Kept = 0;             ///< may be degenerate
  std::size_t SubSimplices = 0;     ///< sub-simplices visited by the subdivision
};

/// Deepest subdivision level used (deeper requests are clamped).
constexpr int MaximumSubdivisionLevel = 12;

namespace detail
{

/**
 * Depth-first BB subdivision below the simplex with scaled vertex tensors
 * @p a, coefficients @p c and vertices @p region (barycentric in the root).
 * Sub-simplices are culled by the cheap bound, then by the signs; @p leaf is
 * called with the region of each surviving simplex at @p maxLevel and returns
 * true to stop the search. Returns true when stopped by @p leaf.
 */
template <int N, typename Leaf>
bool Subdivide(const Eigen::Matrix<double, 6, N>& a, const Coefficients<N>& c,
  const typename bernstein::CubicSimplex<N>::Vertices& region, int level, int maxLevel, Leaf& leaf,
  CullStatistics* stats)
{
  using BB = bernstein::CubicSimplex<N>;
  if (level >= maxLevel)
  {
    return leaf(region);
  }
  for (int child = 0; child < BB::NumberOfChildren; ++child)
  {
    const typename BB::Vertices& q = BB::ChildVertices(child);
    const Eigen::Matrix<double, 6, N> ac = a * q;
    if (stats)
    {
      ++stats->SubSimplices;
    }
    if (CulledByBound<N>(ac))
    {
      continue;
    }
    const Coefficients<N> cc = BB::ChildMatrix(child) * c;
    if (CulledBySigns<N>(cc))
    {
      continue;
    }
    const typename BB::Vertices r = region * q;
    if (Subdivide<N>(ac, cc, r, level + 1, maxLevel, leaf, stats))
    {
      return true;
    }
  }
  return false;
}

template <int N>
inline bool MayBeDegenerate(const Matrix3* t, int maxLevel, CullStatistics* stats)
{
  using BB = bernstein::CubicSimplex<N>;
  if (stats)
  {
    ++stats->Calls;
  }
  Eigen::Matrix<double, 6, N> a;
  if (!NormalizedDeviators<N>(t, a))
  {
    if (stats)
    {
      ++stats->Isotropic;
      ++stats->Kept;
    }
    return true; // isotropic everywhere (triple degenerate) or not finite: keep
  }
  if (CulledByBound<N>(a))
  {
    if (stats)
    {
      ++stats->CulledByBound;
    }
    return false;
  }
  const Coefficients<N> c = ConstraintCoefficients<N>(a);
  bool kept = !CulledBySigns<N>(c);
  if (kept)
  {
    auto found = [](const typename BB::Vertices&) { return true; };
    kept = Subdivide<N>(a, c, BB::Vertices::Identity(), 0,
      std::clamp(maxLevel, 0, MaximumSubdivisionLevel), found, stats);
  }
  if (stats)
  {
    ++(kept ? stats->Kept : stats->CulledByBernstein);
  }
  return kept;
}

} // namespace detail

/**
 * d/ds Constraints(t + s dt) at s = 0 (on the deviators). Since the
 * constraints are homogeneous cubics, this is 3 F(t, t, dt) with F their
 * blossom.
 */
inline Vector7 ConstraintsDerivative(const Matrix3& t, const Matrix3& dt)
{
  const detail::Tensor6 a = detail::DeviatorComponents(t);
  const detail::Tensor6 d = detail::DeviatorComponents(dt);
  return 3.0 * (d.transpose() * detail::PolarGradient(a, a)).transpose();
}

/**
 * Culling (thesis 6.2). True when the linear field over the tetrahedron with
 * vertex tensors @p t may contain a degenerate point; false only when it
 * provably cannot (up to rounding, covered by margins). First the cheap bound
 * (detail::CulledByBound: eigenvalue gaps of the centroid tensor against a
 * Weyl bound on the variation), then the Bernstein-Bezier test: the seven
 * constraints are cubics in the barycentric coordinates with 20 BB
 * coefficients each; if all coefficients of some constraint have one strict
 * sign the tetrahedron is culled; otherwise it is subdivided into 8 by its
 * edge midpoints (coefficients by blossoming) down to @p maxLevel (clamped to
 * [0, MaximumSubdivisionLevel]) and the sub-tetrahedra are culled the same
 * way; true if any leaf survives. Never culls a tetrahedron that contains a
 * degenerate point (also on its boundary). The common path (culled by the
 * bound) allocates nothing. Tetrahedra whose deviators all vanish are kept.
 */
inline bool TetrahedronMayBeDegenerate(const Matrix3 t[4], int maxLevel, CullStatistics* stats)
{
  return detail::MayBeDegenerate<4>(t, maxLevel, stats);
}
inline bool TetrahedronMayBeDegenerate(const Matrix3 t[4], int maxLevel)
{
  return detail::MayBeDegenerate<4>(t, maxLevel, nullptr);
}

/// Same for a triangle (10 BB coefficients per constraint, 4 children per subdivision).
inline bool TriangleMayBeDegenerate(const Matrix3 t[3], int maxLevel, CullStatistics* stats)
{
  return detail::MayBeDegenerate<3>(t, maxLevel, stats);
}
inline bool TriangleMayBeDegenerate(const Matrix3 t[3], int maxLevel)
{
  return detail::MayBeDegenerate<3>(t, maxLevel, nullptr);
}

namespace detail
{

/// Tolerance in barycentric coordinates for points on the boundary of a face.
constexpr double BoundaryTolerance = 1e-9;

/// Accepts a solution of the constraints at the (scaled) deviator @p a with
/// residual @p f: relative to ||a||^3, with an absolute floor for points where
/// the deviator nearly vanishes (near triple degeneracy).
inline bool Converged(const Vector7& f, const Matrix3& a)
{
  const double n = a.norm();
  return f.norm() <= 1e-8 * n * n * n + 1e-13;
}

/// Lexicographic order of the components: orients an edge independently of the face.
inline bool LexicographicLess(const Matrix3& x, const Matrix3& y)
{
  for (int i = 0; i < 9; ++i)
  {
    if (x(i / 3, i % 3) != y(i / 3, i % 3))
    {
      return x(i / 3, i % 3) < y(i / 3, i % 3);
    }
  }
  return false;
}

/// The Gauss-Newton step: the minimum-norm least-squares solution of
/// j step = -f (Eigen's complete orthogonal decomposition, rank-revealing, so
/// that a rank-deficient j gives a finite step).
inline Eigen::Vector2d LeastSquaresStep(const Eigen::Matrix<double, 7, 2>& j, const Vector7& f)
{
  Eigen::CompleteOrthogonalDecomposition<Eigen::Matrix<double, 7, 2>> cod;
  cod.setThreshold(1e-10);
  cod.compute(j);
  return cod.solve(-f);
}

/// Gauss-Newton for the constraints along the segment a0 + s e (1 unknown).
inline double EdgeNewton(const Matrix3& a0, const Matrix3& e, double s)
{
  for (int it = 0; it < 60; ++it)
  {
    const Matrix3 a = a0 + s * e;
    const Vector7 f = Constraints(a);
    const Vector7 j = ConstraintsDerivative(a, e);
    const double jj = j.squaredNorm();
    if (!(jj > 0.0))
    {
      break;
    }
    const double step = std::clamp(-j.dot(f) / jj, -0.25, 0.25);
    s += step;
    if (!(std::abs(step) > 1e-15))
    {
      break;
    }
  }
  return s;
}

/**
 * The degenerate point on the edge with tensors @p ti, @p tj nearest to the
 * start @p sj (the weight of tj). The result (weights wi, wj, wi + wj = 1)
 * depends only on the two tensors: the edge is oriented by the lexicographic
 * order of its tensors, scaled by its own tensors, and the converged weight is
 * rounded to a 2^-24 grid and polished by a fixed Gauss-Newton iteration, so
 * that every face sharing the edge gets the same numbers bit for bit (unless
 * two faces' solutions straddle a grid line, with probability ~1e-9). False
 * when the residual does not vanish.
 */
inline bool SolveOnEdge(const Matrix3& ti, const Matrix3& tj, double sj, double& wi, double& wj)
{
  const bool swap = LexicographicLess(tj, ti);
  const Matrix3 t[2] = { swap ? tj : ti, swap ? ti : tj };
  double s = swap ? 1.0 - sj : sj; // weight of t[1]
  Eigen::Matrix<double, 6, 2> a;
  if (!NormalizedDeviators<2>(t, a))
  {
    return false;
  }
  const Matrix3 a0 = FromComponents(a.col(0));
  const Matrix3 e = FromComponents(a.col(1)) - a0;
  s = EdgeNewton(a0, e, s);
  if (!std::isfinite(s))
  {
    return false;
  }
  s = EdgeNewton(a0, e, std::ldexp(std::nearbyint(std::ldexp(s, 24)), -24));
  const Matrix3 at = a0 + s * e;
  if (!std::isfinite(s))
  {
    return false;
  }
  const Vector7 f = Constraints(at);
  const double n = at.norm();
  if (!(f.norm() <= 1e-6 * n * n * n + 1e-12))
  {
    return false;
  }
  const double w1 = s, w0 = 1.0 - s;
  wi = swap ? w1 : w0;
  wj = swap ? w0 : w1;
  return true;
}

/// Gauss-Newton for the constraints in the barycentric unknowns (b1, b2) of the
/// scaled face a0 + b1 e1 + b2 e2. Returns the final (b1, b2).
inline Eigen::Vector2d FaceNewton(
  const Matrix3& a0, const Matrix3& e1, const Matrix3& e2, Eigen::Vector2d b)
{
  Eigen::Matrix<double, 7, 2> j;
  for (int it = 0; it < 60; ++it)
  {
    const Matrix3 a = a0 + b[0] * e1 + b[1] * e2;
    const Vector7 f = Constraints(a);
    j.col(0) = ConstraintsDerivative(a, e1);
    j.col(1) = ConstraintsDerivative(a, e2);
    Eigen::Vector2d step = LeastSquaresStep(j, f);
    const double len = step.norm();
    if (!std::isfinite(len))
    {
      break;
    }
    if (len > 0.25)
    {
      step *= 0.25 / len;
    }
    b += step;
    if (!(len > 1e-14))
    {
      break;
    }
  }
  return b;
}

} // namespace detail

/**
 * Degenerate points on the triangle with vertex tensors @p t (where the curves
 * pierce a face). BB subdivision of the triangle (as TriangleMayBeDegenerate,
 * down to @p maxLevel) gives initial guesses, the centroids of the surviving
 * leaves (a leaf that already holds a found point is skipped); from each,
 * Gauss-Newton on the 7 constraints in the 2 barycentric unknowns (Zheng and
 * Pang's method; the least-squares steps by Eigen's SVD). A converged point
 * (||f|| <= 1e-8 ||A||^3, scaled) is kept when inside the triangle up to
 * 1e-9 in the barycentrics. Points within 1e-9 of an edge are put on the edge
 * and solved there in 1D (detail::SolveOnEdge), points within 1e-9 of two
 * edges are put on the vertex, so that points on edges and vertices depend
 * only on those tensors and come out the same from every face sharing them.
 * Duplicates (1e-7 apart) are merged. Returns barycentric coordinates
 * (b0, b1, b2), sum 1, sorted lexicographically. A triangle whose deviators
 * all vanish (isotropic) gives nothing.
 */
inline std::vector<Vector3> DegeneratePointsOnTriangle(const Matrix3 t[3], int maxLevel)
{
  using BB = bernstein::CubicTriangle;
  std::vector<Vector3> out;
  Eigen::Matrix<double, 6, 3> a;
  if (!detail::NormalizedDeviators<3>(t, a) || detail::CulledByBound<3>(a))
  {
    return out;
  }
  const detail::Coefficients<3> c = detail::ConstraintCoefficients<3>(a);
  if (detail::CulledBySigns<3>(c))
  {
    return out;
  }
  std::vector<BB::Vertices> leaves;
  auto collect = [&](const BB::Vertices& region) {
    leaves.push_back(region);
    return false;
  };
  detail::Subdivide<3>(a, c, BB::Vertices::Identity(), 0,
    std::clamp(maxLevel, 0, MaximumSubdivisionLevel), collect, nullptr);

  const Matrix3 a0 = detail::FromComponents(a.col(0));
  const Matrix3 e1 = detail::FromComponents(a.col(1)) - a0;
  const Matrix3 e2 = detail::FromComponents(a.col(2)) - a0;
  const double tol = detail::BoundaryTolerance;
  auto contains = [](const BB::Vertices& region, const Vector3& b) {
    // Barycentric coordinates of b in the leaf.
    const Vector3 l = region.fullPivLu().solve(b);
    return l.minCoeff() >= -1e-9;
  };
  for (const BB::Vertices& region : leaves)
  {
    if (std::any_of(out.begin(), out.end(), [&](const Vector3& b) { return contains(region, b); }))
    {
      continue;
    }
    const Vector3 centre = region.rowwise().mean();
    const Eigen::Vector2d s = detail::FaceNewton(a0, e1, e2, centre.tail<2>());
    Vector3 b(1.0 - s[0] - s[1], s[0], s[1]);
    if (!b.allFinite() || b.minCoeff() < -tol ||
      !detail::Converged(Constraints(a0 + s[0] * e1 + s[1] * e2), a0 + s[0] * e1 + s[1] * e2))
    {
      continue;
    }
    int onBoundary = 0, zero = -1;
    for (int i = 0; i < 3; ++i)
    {
      if (b[i] <= tol)
      {
        ++onBoundary;
        zero = i;
      }
    }
    if (onBoundary >= 2)
    {
      Eigen::Index v = 0;
      b.maxCoeff(&v);
      b.setZero();
      b[v] = 1.0;
    }
    else if (onBoundary == 1)
    {
      const int i = (zero + 1) % 3, j = (zero + 2) % 3;
      double wi = 0.0, wj = 0.0;
      if (!detail::SolveOnEdge(t[i], t[j], b[j] / (b[i] + b[j]), wi, wj))
      {
        continue;
      }
      if (wi < -tol || wj < -tol)
      {
        continue;
      }
      b[zero] = 0.0;
      b[i] = wi;
      b[j] = wj;
      if (wi <= tol || wj <= tol)
      {
        const int v = wi > wj ? i : j;
        b.setZero();
        b[v] = 1.0;
      }
    }
    if (std::none_of(out.begin(), out.end(),
          [&](const Vector3& o) { return (o - b).cwiseAbs().maxCoeff() < 1e-7; }))
    {
      out.push_back(b);
    }
  }
  std::sort(out.begin(), out.end(), [](const Vector3& x, const Vector3& y) {
    return std::lexicographical_compare(x.data(), x.data() + 3, y.data(), y.data() + 3);
  });
  return out;
}

/// Classification of a degenerate point of a field with value t and constant
/// spatial gradient grad[k] = dT/dx_k.
struct PointClassification
{
  bool Linear = false;   ///< linear (lambda2 = lambda3 of the deviator, det > 0) or planar
  Vector3 NonDegenerate = Vector3::UnitZ(); ///< unit non-degenerate eigenvector e, canonical sign
  /// Delmarcelle-Hesselink delta of the tensor projected onto the degenerate
  /// plane (normal e): alpha = (Tuu - Tvv)/2, beta = Tuv in an orthonormal frame
  /// (u, v) of the plane, delta = d(alpha)/du d(beta)/dv - d(alpha)/dv
  /// d(beta)/du; > 0 wedge, < 0 trisector; independent of the frame.
  double Delta = 0.0;
  /// Unit curve tangent: the null direction of the 7x3 Jacobian of the
  /// constraints (its smallest right singular vector), canonical sign.
  Vector3 Tangent = Vector3::UnitZ();
  double Strength = 0.0; ///< ||deviator|| (Frobenius) at the point
};

namespace detail
{

/// Linear / planar and the non-degenerate eigenvector of the deviator @p a.
inline bool NonDegenerateDirection(const Matrix3& a, Vector3& e)
{
  const EigenDecomposition ed = Decompose(a);
  const bool linear = ed.Values[0] - ed.Values[1] > ed.Values[1] - ed.Values[2];
  e = linear ? ed.Vectors.col(0) : ed.Vectors.col(2);
  CanonicalSign(e);
  return linear;
}

/// The delta of PointClassification for the non-degenerate direction @p e and
/// the gradient @p g of the field.
inline double DeltaFor(const Vector3& e, const Matrix3 g[3])
{
  const Vector3 u = e.unitOrthogonal();
  const Vector3 v = e.cross(u);
  const Matrix3 du = u[0] * g[0] + u[1] * g[1] + u[2] * g[2];
  const Matrix3 dv = v[0] * g[0] + v[1] * g[1] + v[2] * g[2];
  const double alphaU = 0.5 * (u.dot(du * u) - v.dot(du * v));
  const double alphaV = 0.5 * (u.dot(dv * u) - v.dot(dv * v));
  const double betaU = u.dot(du * v);
  const double betaV = u.dot(dv * v);
  return alphaU * betaV - alphaV * betaU;
}

/// Jacobian (7x3) of the constraints in space at the deviator @p a.
inline Eigen::Matrix<double, 7, 3> SpatialJacobian(const Matrix3& a, const Matrix3 g[3])
{
  const Tensor6 c = DeviatorComponents(a);
  const Gradient67 pg = 3.0 * PolarGradient(c, c);
  Eigen::Matrix<double, 7, 3> j;
  for (int k = 0; k < 3; ++k)
  {
    j.col(k) = (DeviatorComponents(g[k]).transpose() * pg).transpose();
  }
  return j;
}

/// Unit null direction of the spatial Jacobian (canonical sign).
inline Vector3 CurveTangent(const Matrix3& a, const Matrix3 g[3])
{
  // J = Q R: the right singular vectors of J are those of the 3x3 R (Eigen's
  // Householder QR, then its Jacobi SVD).
  const Eigen::HouseholderQR<Eigen::Matrix<double, 7, 3>> qr(SpatialJacobian(a, g));
  const Matrix3 r = qr.matrixQR().topRows<3>().triangularView<Eigen::Upper>();
  const Eigen::JacobiSVD<Matrix3> svd(r, Eigen::ComputeFullV);
  Vector3 tangent = svd.matrixV().col(2);
  CanonicalSign(tangent);
  return tangent;
}

/// A linear (affine) tensor field in space, scaled: T(x) = T0 + sum_k (x - X0)_k G[k].
struct AffineField
{
  Vector3 X0 = Vector3::Zero();
  Matrix3 T0 = Matrix3::Zero();
  Matrix3 G[3] = { Matrix3::Zero(), Matrix3::Zero(), Matrix3::Zero() };

  Matrix3 At(const Vector3& x) const
  {
    const Vector3 d = x - this->X0;
    return this->T0 + d[0] * this->G[0] + d[1] * this->G[1] + d[2] * this->G[2];
  }
  Matrix3 Along(const Vector3& d) const { return d[0] * this->G[0] + d[1] * this->G[1] + d[2] * this->G[2]; }

  /// Deviators of t0 and g, scaled by the power of two that brings the largest
  /// entry of @p t0 and @p t1 (the field at two points) into [1/2, 1).
  void Set(const Vector3& x0, const Matrix3& t0, const Matrix3 g[3], const Matrix3& t1)
  {
    const double m = std::max(Deviator(SymmetricPart(t0)).cwiseAbs().maxCoeff(),
      Deviator(SymmetricPart(t1)).cwiseAbs().maxCoeff());
    int e = 0;
    if (m > 0.0 && std::isfinite(m))
    {
      std::frexp(m, &e);
    }
    const double s = std::ldexp(1.0, -e);
    this->X0 = x0;
    this->T0 = s * Deviator(SymmetricPart(t0));
    for (int k = 0; k < 3; ++k)
    {
      this->G[k] = s * Deviator(SymmetricPart(g[k]));
    }
  }
};

/**
 * Gauss-Newton onto the degenerate curve within the plane through @p x0
 * normal to @p n (2 unknowns), steps clamped to @p maxStep. @p x: the result.
 * True when converged (detail::Converged).
 */
inline bool ProjectOntoCurve(
  const AffineField& field, const Vector3& x0, const Vector3& n, double maxStep, Vector3& x)
{
  const Vector3 e1 = n.unitOrthogonal();
  const Vector3 e2 = n.normalized().cross(e1);
  const Matrix3 d1 = field.Along(e1), d2 = field.Along(e2);
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();
  Eigen::Matrix<double, 7, 2> j;
  for (int it = 0; it < 60; ++it)
  {
    const Matrix3 a = field.At(x0 + uv[0] * e1 + uv[1] * e2);
    const Vector7 f = Constraints(a);
    j.col(0) = ConstraintsDerivative(a, d1);
    j.col(1) = ConstraintsDerivative(a, d2);
    Eigen::Vector2d step = LeastSquaresStep(j, f);
    const double len = step.norm();
    if (!std::isfinite(len))
    {
      return false;
    }
    if (len > maxStep)
    {
      step *= maxStep / len;
    }
    uv += step;
    if (!(len > 1e-14 * maxStep))
    {
      break;
    }
  }
  x = x0 + uv[0] * e1 + uv[1] * e2;
  const Matrix3 a = field.At(x);
  return Converged(Constraints(a), a);
}

} // namespace detail

/**
 * Classification of a degenerate point with tensor @p t and field gradient
 * @p grad (grad[k] = dT/dx_k). Linear when lambda1 - lambda2 > lambda2 -
 * lambda3 of the deviator (then e is the major eigenvector, else the minor);
 * e gets the canonical sign of CanonicalSign (for the minor eigenvector this
 * may differ from Decompose's cross-product sign).
 */
inline PointClassification Classify(const Matrix3& t, const Matrix3 grad[3])
{
  PointClassification c;
  const Matrix3 a = Deviator(SymmetricPart(t));
  c.Strength = a.norm();
  c.Linear = detail::NonDegenerateDirection(a, c.NonDegenerate);
  Matrix3 g[3];
  for (int k = 0; k < 3; ++k)
  {
    g[k] = Deviator(SymmetricPart(grad[k]));
  }
  c.Delta = detail::DeltaFor(c.NonDegenerate, g);
  c.Tangent = detail::CurveTangent(a, g);
  return c;
}

/**
 * The gradient of the linear field over a tetrahedron: grad[k] = dT/dx_k from
 * vertex positions @p p and tensors @p t (T(p_i) = t_i; solved with Eigen's
 * full-pivoting LU). A degenerate (flat) tetrahedron gives zero gradients.
 */
inline void LinearFieldGradient(const Vector3 p[4], const Matrix3 t[4], Matrix3 grad[3])
{
  Matrix3 e; // rows: edge vectors p_i - p_0
  Eigen::Matrix<double, 3, 9> rhs;
  for (int i = 0; i < 3; ++i)
  {
    e.row(i) = (p[i + 1] - p[0]).transpose();
    const Matrix3 d = t[i + 1] - t[0];
    for (int c = 0; c < 9; ++c)
    {
      rhs(i, c) = d(c / 3, c % 3);
    }
  }
  const Eigen::FullPivLU<Matrix3> lu(e);
  if (!lu.isInvertible())
  {
    for (int k = 0; k < 3; ++k)
    {
      grad[k].setZero();
    }
    return;
  }
  const Eigen::Matrix<double, 3, 9> g = lu.solve(rhs); // row k: d/dx_k of the 9 components
  for (int k = 0; k < 3; ++k)
  {
    for (int c = 0; c < 9; ++c)
    {
      grad[k](c / 3, c % 3) = g(k, c);
    }
  }
}

namespace detail
{

/// Barycentric coordinates in a tetrahedron (an affine map from space).
struct Barycentric
{
  Vector3 P0;
  Matrix3 Inverse; // rows: gradients of lambda_1..3
  bool Valid = false;

  explicit Barycentric(const Vector3 p[4])
    : P0(p[0])
  {
    Matrix3 e;
    for (int i = 0; i < 3; ++i)
    {
      e.col(i) = p[i + 1] - p[0];
    }
    const Eigen::FullPivLU<Matrix3> lu(e);
    this->Valid = lu.isInvertible();
    this->Inverse = this->Valid ? Matrix3(lu.inverse()) : Matrix3::Zero();
  }
  Eigen::Vector4d operator()(const Vector3& x) const
  {
    const Vector3 l = this->Inverse * (x - this->P0);
    return Eigen::Vector4d(1.0 - l.sum(), l[0], l[1], l[2]);
  }
  Vector3 GradientOf(int i) const
  {
    return i == 0 ? Vector3(-this->Inverse.colwise().sum().transpose())
                  : Vector3(this->Inverse.row(i - 1).transpose());
  }
};

/**
 * Traces the degenerate curve from @p start along @p direction (a unit
 * tangent) through the tetrahedron: predictor step, Gauss-Newton correction
 * in the plane normal to the tangent, step halving where the correction is
 * large, fails or the tangent turns by more than 30 degrees. Returns true
 * with the exit point (where the chord of the last step leaves the
 * tetrahedron) in @p exit.
 */
inline bool TraceThroughTetrahedron(const AffineField& field, const Barycentric& bary,
  const Matrix3 g[3], double size, const Vector3& start, Vector3 direction, Vector3& exit)
{
  const double hMax = size / 32.0;
  double h = hMax;
  Vector3 x = start;
  Eigen::Vector4d lx = bary(x);
  for (int step = 0; step < 2000; ++step)
  {
    const Vector3 xp = x + h * direction;
    Vector3 xn;
    bool ok = ProjectOntoCurve(field, xp, direction, h, xn) && (xn - xp).norm() <= 0.5 * h;
    Vector3 tn = Vector3::Zero();
    if (ok)
    {
      tn = CurveTangent(field.At(xn), g);
      if (tn.dot(direction) < 0.0)
      {
        tn = -tn;
      }
      ok = tn.dot(direction) >= std::cos(30.0 * 3.14159265358979323846 / 180.0);
    }
    if (!ok)
    {
      h *= 0.5;
      if (h < 1e-7 * size)
      {
        return false;
      }
      continue;
    }
    const Eigen::Vector4d ln = bary(xn);
    if (ln.minCoeff() < 0.0)
    {
      double t = 1.0;
      for (int i = 0; i < 4; ++i)
      {
        if (ln[i] < 0.0)
        {
          t = std::min(t, lx[i] > 0.0 ? lx[i] / (lx[i] - ln[i]) : 0.0);
        }
      }
      exit = x + t * (xn - x);
      return true;
    }
    x = xn;
    lx = ln;
    direction = tn;
    h = std::min(hMax, 1.5 * h);
  }
  return false;
}

} // namespace detail

/**
 * Inside one tetrahedron (positions @p p, tensors @p t): given the degenerate
 * points found on its faces (positions @p points), the pairs of indices of
 * points joined by a degenerate curve segment through the tetrahedron. With
 * exactly 2 points they are joined. With more, each point in turn (skipping
 * those already joined) is traced into the tetrahedron along +-Tangent
 * (detail::TraceThroughTetrahedron; the direction entering through its face
 * first) until the curve leaves, and joined with the unjoined face point
 * nearest to the exit, provided that lies within 5% of the tetrahedron's
 * longest edge (a farther one means a face point is missing). No point is
 * joined twice; points left over are curve ends (returned unpaired).
 */
inline std::vector<std::pair<int, int>> ConnectFacePoints(
  const Vector3 p[4], const Matrix3 t[4], const std::vector<Vector3>& points)
{
  std::vector<std::pair<int, int>> pairs;
  const int n = static_cast<int>(points.size());
  if (n < 2)
  {
    return pairs;
  }
  if (n == 2)
  {
    pairs.emplace_back(0, 1);
    return pairs;
  }
  const detail::Barycentric bary(p);
  if (!bary.Valid)
  {
    return pairs;
  }
  Matrix3 grad[3];
  LinearFieldGradient(p, t, grad);
  detail::AffineField field;
  field.Set(p[0], t[0], grad, t[1]);
  double size = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      size = std::max(size, (p[i] - p[j]).norm());
    }
  }
  std::vector<char> joined(n, 0);
  for (int i = 0; i < n; ++i)
  {
    if (joined[i])
    {
      continue;
    }
    const Vector3 tangent = detail::CurveTangent(field.At(points[i]), field.G);
    // The face the point lies on: the smallest barycentric coordinate.
    Eigen::Index face = 0;
    bary(points[i]).minCoeff(&face);
    const double inward = bary.GradientOf(int(face)).dot(tangent);
    const double first = inward >= 0.0 ? 1.0 : -1.0;
    int partner = -1;
    for (const double sign : { first, -first })
    {
      Vector3 exit;
      if (!detail::TraceThroughTetrahedron(field, bary, field.G, size, points[i], sign * tangent, exit) ||
        (exit - points[i]).norm() <= 1e-6 * size)
      {
        continue;
      }
      double best = 0.05 * size;
      for (int j = 0; j < n; ++j)
      {
        const double d = (points[j] - exit).norm();
        if (j != i && !joined[j] && d < best)
        {
          best = d;
          partner = j;
        }
      }
      if (partner >= 0)
      {
        break;
      }
    }
    if (partner >= 0)
    {
      joined[i] = joined[partner] = 1;
      pairs.emplace_back(i, partner);
    }
  }
  return pairs;
}

/**
 * Transition point on the segment @p a - @p b (positions with tensors @p ta,
 * @p tb on a degenerate curve whose classifications' Delta have opposite
 * signs) in the linear field with gradient @p grad: the point where the
 * degenerate plane is tangent to the curve (Tangent . NonDegenerate = 0,
 * equivalently Delta = 0: to first order the curve's tangent is grad(alpha) x
 * grad(beta), whose component along e is Delta). The field is the one with
 * gradient grad through the midpoint with tensor (ta + tb)/2. For s in [0, 1]
 * the point a + s (b - a) is projected onto the curve within the plane normal
 * to b - a, Delta is evaluated there, and its sign change is located by the
 * Illinois (modified regula falsi) method; returns the projected point. If
 * Delta has the same sign at both ends, the end with the smaller |Delta|.
 */
inline Vector3 TransitionPoint(
  const Vector3& a, const Vector3& b, const Matrix3& ta, const Matrix3& tb, const Matrix3 grad[3])
{
  const Vector3 d = b - a;
  const double length = d.norm();
  if (!(length > 0.0))
  {
    return a;
  }
  detail::AffineField field;
  field.Set(0.5 * (a + b), 0.5 * (ta + tb), grad, ta);
  auto delta = [&](double s, Vector3& x) {
    const Vector3 x0 = a + s * d;
    if (!detail::ProjectOntoCurve(field, x0, d, length, x))
    {
      x = x0;
    }
    Vector3 e;
    detail::NonDegenerateDirection(field.At(x), e);
    return detail::DeltaFor(e, field.G);
  };
  Vector3 xlo, xhi, x;
  double lo = 0.0, hi = 1.0;
  double flo = delta(lo, xlo), fhi = delta(hi, xhi);
  if (flo == 0.0)
  {
    return xlo;
  }
  if (fhi == 0.0)
  {
    return xhi;
  }
  if ((flo > 0.0) == (fhi > 0.0))
  {
    return std::abs(flo) <= std::abs(fhi) ? xlo : xhi;
  }
  // Illinois: regula falsi that halves the stale end's value when the same end
  // is kept twice. flo, fhi may be so scaled; best tracks the true values.
  Vector3 best = std::abs(flo) <= std::abs(fhi) ? xlo : xhi;
  double bestValue = std::min(std::abs(flo), std::abs(fhi));
  int side = 0;
  for (int it = 0; it < 200 && hi - lo > 1e-14; ++it)
  {
    double s = (lo * fhi - hi * flo) / (fhi - flo);
    if (!(s > lo && s < hi))
    {
      s = 0.5 * (lo + hi);
    }
    const double fs = delta(s, x);
    if (std::abs(fs) <= bestValue)
    {
      best = x;
      bestValue = std::abs(fs);
    }
    if (fs == 0.0)
    {
      break;
    }
    if ((fs > 0.0) == (flo > 0.0))
    {
      lo = s;
      flo = fs;
      if (side == -1)
      {
        fhi *= 0.5;
      }
      side = -1;
    }
    else
    {
      hi = s;
      fhi = fs;
      if (side == 1)
      {
        flo *= 0.5;
      }
      side = 1;
    }
  }
  return best;
}

} // namespace degenerate
} // namespace tensorscope

#endif
