/**
 * @file tsDegenerateConstraints.h
 * @brief Zheng-Pang's constraint functions of degenerate tensors (thesis
 * 2.2.2, eqs. 2.24-2.25), their blossoms and Bernstein-Bezier coefficients
 * over triangles and tetrahedra, and the culling of cells that cannot contain
 * a degenerate point (6.2). Degenerate curves themselves: tsDegenerateCurves.h.
 *
 * VTK-free; header-only C++17 on Eigen. Everything is computed on deviators
 * (thesis 2.2.1): the seven constraints are invariant under adding an
 * isotropic part, and so are the eigenvectors.
 *
 * Setting. In a tetrahedron with vertex tensors T[4], T(x) = sum_i
 * lambda_i(x) T_i (barycentric lambda). The constraints are homogeneous
 * cubics in the tensor's components, so over a tetrahedron (a triangle) each
 * is a cubic in the barycentric coordinates whose 20 (10) Bernstein-Bezier
 * coefficients are the values of the cubic's blossom (its symmetric trilinear
 * form F, F(T, T, T) = f(T)) at the vertex tensors: c_{ijk} = F(T_i, T_j, T_k)
 * (tsBernstein.h).
 *
 * Tolerances. Internally every cell's tensors are scaled by a power of two so
 * that their largest deviator entry lies in [1/2, 1); the tolerances are
 * relative to that scale.
 */
#ifndef tsDegenerateConstraints_h
#define tsDegenerateConstraints_h

#include "tsBernstein.h"
#include "tsSymmetricTensor.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>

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
  c[0] = t(0, 0) - mean;
  c[1] = t(1, 1) - mean;
  c[2] = t(2, 2) - mean;
  c[3] = 0.5 * (t(0, 1) + t(1, 0));
  c[4] = 0.5 * (t(0, 2) + t(2, 0));
  c[5] = 0.5 * (t(1, 2) + t(2, 1));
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
inline constexpr Monomial ConstraintMonomials[54] = {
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
};

/**
 * G(y, z) with x^T G(y, z) = F(x, y, z), F the blossom (symmetric trilinear
 * form) of each constraint: column k, row a is F_k(e_a, y, z). In particular
 * 3 G(t, t) is the gradient of the constraints at t.
 */
inline Gradient67 PolarGradient(const Tensor6& y, const Tensor6& z)
{
  Gradient67 g = Gradient67::Zero();
  // A constant table: the loop unrolls into straight-line code.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC unroll 54
#endif
  for (const Monomial& m : ConstraintMonomials)
  {
    const double w = m.Coefficient / 6.0;
    g(m.A, m.Constraint) += w * (y[m.B] * z[m.C] + y[m.C] * z[m.B]);
    g(m.B, m.Constraint) += w * (y[m.A] * z[m.C] + y[m.C] * z[m.A]);
    g(m.C, m.Constraint) += w * (y[m.A] * z[m.B] + y[m.B] * z[m.A]);
  }
  return g;
}

/// Scales the tensors (6-component columns) by a power of two so that the
/// largest entry lies in [1/2, 1). False for all-zero or non-finite input.
template <int N>
inline bool ScaleToUnit(Eigen::Matrix<double, 6, N>& a)
{
  const double m = a.cwiseAbs().maxCoeff();
  if (!(m > 0.0) || !std::isfinite(m))
  {
    return false;
  }
  int e = 0;
  std::frexp(m, &e);
  a *= std::ldexp(1.0, -e);
  return true;
}

/// Deviators of N tensors as columns, scaled (ScaleToUnit). False for an
/// all-isotropic or non-finite input.
template <int N>
inline bool NormalizedDeviators(const Matrix3* t, Eigen::Matrix<double, 6, N>& a)
{
  for (int i = 0; i < N; ++i)
  {
    a.col(i) = DeviatorComponents(t[i]);
  }
  return ScaleToUnit<N>(a);
}

/**
 * The cheap bound (Weyl). For x in the simplex, T(x) = T_c + E(x) with T_c
 * the centroid tensor and E(x) = sum_i lambda_i (T_i - T_c). By Weyl's
 * inequalities each eigenvalue gap of T(x) differs from that of T_c by at most
 * the spread lambda_max(E) - lambda_min(E) <= sqrt(2) ||E||_F <= sqrt(2)
 * max_i ||T_i - T_c||_F =: g (the spread is convex). So if both gaps a, b of
 * T_c exceed g, the simplex holds no degenerate point. The gaps are not
 * computed: with q = a^2 + ab + b^2 = 1.5 ||T_c||^2 and m = min(a, b), the
 * discriminant (eq. 2.22, = ||T_c||^6/2 - 27 det(T_c)^2 for the traceless T_c,
 * thesis 2.2.2) is D = (ab(a + b))^2 = m^2 (q - m^2)^2, increasing in m on
 * [0, sqrt(q/3)]; so m > g iff 3 g^2 < q and D > g^2 (q - g^2)^2. No square
 * roots, no eigenvalues. Returns true when this proves the simplex free of
 * degenerate points; the margins cover rounding (the test is invariant under
 * scaling; non-finite input is never culled).
 */
template <int N>
inline bool CulledByBound(const double* a)
{
  // Written out in scalars on the column-major 6 x N components: this is the
  // hot path of the culling.
  auto frobenius = [](const double* x) {
    return x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + 2.0 * (x[3] * x[3] + x[4] * x[4] + x[5] * x[5]);
  };
  double c[6];
  for (int k = 0; k < 6; ++k)
  {
    double sum = 0.0;
    for (int i = 0; i < N; ++i)
    {
      sum += a[6 * i + k];
    }
    c[k] = sum * (1.0 / N);
  }
  double r2 = 0.0;
  for (int i = 0; i < N; ++i)
  {
    double d[6];
    for (int k = 0; k < 6; ++k)
    {
      d[k] = a[6 * i + k] - c[k];
    }
    r2 = std::max(r2, frobenius(d));
  }
  const double s2 = frobenius(c);
  const double q = 1.5 * s2;
  const double g2 = 2.0 * r2 * (1.0 + 1e-12);
  if (!(3.0 * g2 < q))
  {
    return false;
  }
  const double det = c[0] * (c[1] * c[2] - c[5] * c[5]) - c[3] * (c[3] * c[2] - c[5] * c[4]) +
    c[4] * (c[3] * c[5] - c[1] * c[4]);
  const double s6 = s2 * s2 * s2;
  const double d = 0.5 * s6 - 27.0 * det * det;
  const double h = q - g2;
  return d > g2 * h * h + 1e-13 * s6;
}

template <int N>
inline bool CulledByBound(const Eigen::Matrix<double, 6, N>& a)
{
  return CulledByBound<N>(a.data());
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

/// The coefficients @p child = @p m @p c of a sub-simplex, one constraint at a
/// time, stopping at the first constraint that culls (then true; @p child is
/// complete only when false).
template <int N>
inline bool ChildCulledBySigns(const typename bernstein::CubicSimplex<N>::Transform& m,
  const Coefficients<N>& c, Coefficients<N>& child)
{
  for (int k = 0; k < 7; ++k)
  {
    child.col(k).noalias() = m * c.col(k);
    if (child.col(k).minCoeff() > BernsteinMargin || child.col(k).maxCoeff() < -BernsteinMargin)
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
 * called with the tensors, coefficients and region of each surviving simplex
 * at @p maxLevel and returns true to stop the search. Returns true when
 * stopped by @p leaf.
 */
template <int N, typename Leaf>
bool Subdivide(const Eigen::Matrix<double, 6, N>& a, const Coefficients<N>& c,
  const typename bernstein::CubicSimplex<N>::Vertices& region, int level, int maxLevel, Leaf& leaf,
  CullStatistics* stats)
{
  using BB = bernstein::CubicSimplex<N>;
  if (level >= maxLevel)
  {
    return leaf(a, c, region);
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
    Coefficients<N> cc;
    if (ChildCulledBySigns<N>(BB::ChildMatrix(child), c, cc))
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
  // The bound is scale-invariant: tested before scaling, on plain scalars
  // (the common path). Non-finite input fails it and is kept below.
  double raw[6 * N];
  for (int i = 0; i < N; ++i)
  {
    const Matrix3& m = t[i];
    const double mean = (m(0, 0) + m(1, 1) + m(2, 2)) * (1.0 / 3.0);
    double* c = raw + 6 * i;
    c[0] = m(0, 0) - mean;
    c[1] = m(1, 1) - mean;
    c[2] = m(2, 2) - mean;
    c[3] = 0.5 * (m(0, 1) + m(1, 0));
    c[4] = 0.5 * (m(0, 2) + m(2, 0));
    c[5] = 0.5 * (m(1, 2) + m(2, 1));
  }
  if (CulledByBound<N>(raw))
  {
    if (stats)
    {
      ++stats->CulledByBound;
    }
    return false;
  }
  Eigen::Matrix<double, 6, N> a = Eigen::Map<const Eigen::Matrix<double, 6, N>>(raw);
  if (!ScaleToUnit<N>(a))
  {
    if (stats)
    {
      ++stats->Isotropic;
      ++stats->Kept;
    }
    return true; // isotropic everywhere (triple degenerate) or not finite: keep
  }
  const Coefficients<N> c = ConstraintCoefficients<N>(a);
  bool kept = !CulledBySigns<N>(c);
  if (kept)
  {
    auto found = [](const Eigen::Matrix<double, 6, N>&, const Coefficients<N>&,
                   const typename BB::Vertices&) { return true; };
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
 * The 7x2 Jacobian of the constraints at @p t along the directions @p d1 and
 * @p d2 (ConstraintsDerivative for both, from one blossom evaluation).
 */
inline Eigen::Matrix<double, 7, 2> ConstraintsJacobian(const Matrix3& t, const Matrix3& d1, const Matrix3& d2)
{
  const detail::Tensor6 a = detail::DeviatorComponents(t);
  const detail::Gradient67 g = 3.0 * detail::PolarGradient(a, a);
  Eigen::Matrix<double, 7, 2> j;
  j.col(0).noalias() = g.transpose() * detail::DeviatorComponents(d1);
  j.col(1).noalias() = g.transpose() * detail::DeviatorComponents(d2);
  return j;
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

} // namespace degenerate
} // namespace tensorscope

#endif
