/**
 * @file tsNeutralSurface.h
 * @brief The neutral surface of a piecewise-linear symmetric tensor field on
 * tetrahedra (thesis 2.2.1, 6.1.1): the zero set of the deviator's
 * determinant, a cubic in each tetrahedron, extracted crack-free.
 *
 * VTK-free; header-only C++17 on Eigen.
 *
 * A deviator A with eigenvalues mu1 >= mu2 >= mu3 (mu1 + mu2 + mu3 = 0) is
 * neutral when mu2 = 0 (2.2.1), i.e. det(A) = mu1 mu2 mu3 = 0 (away from
 * isotropic points); det(A) > 0 is linear (mu2 < 0, mode > 0, eq. 2.18) and
 * det(A) < 0 planar. In a tetrahedron with vertex deviators A_i the field is
 * A(l) = sum_i l_i A_i (barycentric l), so f(l) = det(A(l)) is a cubic whose
 * Bernstein-Bezier coefficients are the blossom of det at the vertex
 * deviators: c_ijk = F(A_i, A_j, A_k) (tsBernstein.h).
 *
 * Method, and why. A tetrahedron is culled (it holds no neutral point) by a
 * Weyl bound on the centroid deviator, then by the signs of its 20 BB
 * coefficients. A surviving tetrahedron is subdivided regularly, by Level
 * rounds of the 8-child midpoint split of tsBernstein.h, into 8^Level
 * sub-tetrahedra on the lattice of step 1/2^Level; the cubic is evaluated
 * exactly at the lattice points and marching tetrahedra runs on the
 * sub-tetrahedra, with each crossing of a lattice edge solved on the exact
 * cubic along that edge (bracketed Illinois iteration to full precision), so
 * every output vertex lies on the exact surface and only the triangles'
 * chords deviate from it (O(h^2), h the sub-tetrahedron size).
 *
 * The regular split is crack-free by construction: the midpoint split
 * induces on each face the regular 4^Level triangle tiling whatever the
 * vertex order, and each lattice point, lattice value and edge root is
 * computed from the data of the smallest face or edge holding it only, in an
 * order fixed by the vertex positions (lexicographic), so neighbouring
 * tetrahedra produce bit-identical points and the surface is merged exactly,
 * without tolerances.
 *
 * The topology comes from adaptive A-patch subdivision (Luk's A-patches, as
 * the thesis extracts it; SheetLevel): a tetrahedron gets the smallest level
 * at which each of its sub-tetrahedra is empty or a single sheet by the
 * A-patch sign conditions on its 20 BB coefficients, or by monotonicity
 * along a direction (ClassifySheet), which make marching tetrahedra on its
 * corners exact in topology. Levels differ
 * between neighbours; a face or an edge takes the finest level around it
 * (BoundaryLevels), its lattice edges are solved on that finer lattice, and
 * the coarser tetrahedron replaces each of its triangle edges on such a face
 * by the chain of crossings that the finer lattice has there (walked through
 * the face's finer triangles: a single arc, as the coarser side is a single
 * sheet). Both sides then have the same points and the same edges on the
 * face, so the surface still merges exactly and stays crack-free. The
 * coarser side also checks that the finer lattice of such a face or edge
 * changes sign nowhere else (Workspace::Mismatches): on a degenerate surface
 * (one containing a cell edge, where rounding decides the signs) it may,
 * and the filter then extracts the coarser tetrahedron one level finer.
 *
 * Adaptivity comes after the lattice, on the triangles (RefineInTetrahedron):
 * an edge is split at its midpoint's projection onto the exact cubic when the
 * midpoint is too far from it. The decision and the point depend on the edge
 * alone, and an edge lying in a face is projected within the face from the
 * face's data only, so the refinement is conforming across tetrahedra by
 * construction: red-green splits of the triangles, no cracks, still exact
 * merging. The lattice level then only has to resolve the topology, except
 * where the surface leaves a face between two of its points: an edge in the
 * face cannot be split within it there (Workspace::Refused), and the filter
 * extracts that tetrahedron one level finer.
 *
 * Noise. Measured fields carry noise of some spectral norm e in the deviator
 * (the noise floor, tsNoiseFloor.h). It moves the surface by about
 * SurfaceUncertainty = e spread(adj A) / |grad det A| (first order; e /
 * |grad mu2| on the surface), and it can change each BB coefficient by
 * CoefficientNoise. Both adaptive stages stop where they would only resolve
 * the noise: the refinement does not split an edge whose midpoint is within
 * the uncertainty of the surface (Refinement::NoiseFloor), and the A-patch
 * subdivision does not subdivide a (sub-)tetrahedron whose coefficients are
 * all within their noise (NoiseLimited, SheetLevel's noise argument).
 */
#ifndef tsNeutralSurface_h
#define tsNeutralSurface_h

#include "tsBernstein.h"
#include "tsDegenerateConstraints.h"
#include "tsSymmetricTensor.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <mutex>
#include <vector>

namespace tensorscope
{
namespace neutral
{

using Tensor6 = degenerate::detail::Tensor6; ///< xx, yy, zz, xy, xz, yz

/// Symmetric 3x3 tensor as 6 components (xx, yy, zz, xy, xz, yz).
inline Tensor6 Components(const Matrix3& t)
{
  Tensor6 c;
  c << t(0, 0), t(1, 1), t(2, 2), 0.5 * (t(0, 1) + t(1, 0)), 0.5 * (t(0, 2) + t(2, 0)),
    0.5 * (t(1, 2) + t(2, 1));
  return c;
}

/// det of a symmetric tensor in 6 components.
inline double Determinant(const Tensor6& a)
{
  return a[0] * a[1] * a[2] + 2.0 * a[3] * a[4] * a[5] - a[0] * a[5] * a[5] - a[1] * a[4] * a[4] -
    a[2] * a[3] * a[3];
}

/**
 * The polar form of the determinant of symmetric tensors, linear in its
 * third argument: the 6 components G(A, B) with F(A, B, C) = G(A, B) . C,
 * where F is the blossom (symmetric trilinear form, F(A, A, A) = det A).
 * With det = xx yy zz + 2 xy xz yz - xx yz^2 - yy xz^2 - zz xy^2, each
 * monomial p q r becomes the mean of its 6 assignments of the arguments;
 * G collects the coefficients of C's components. G(A, A) = adj(A) / 3.
 */
inline Tensor6 DeterminantPolar(const Tensor6& a, const Tensor6& b)
{
  auto sym = [&](int p, int q) { return a[p] * b[q] + a[q] * b[p]; };
  constexpr double sixth = 1.0 / 6.0, third = 1.0 / 3.0;
  Tensor6 g;
  g[0] = sixth * sym(1, 2) - third * a[5] * b[5];
  g[1] = sixth * sym(0, 2) - third * a[4] * b[4];
  g[2] = sixth * sym(0, 1) - third * a[3] * b[3];
  g[3] = third * (sym(4, 5) - sym(2, 3));
  g[4] = third * (sym(3, 5) - sym(1, 4));
  g[5] = third * (sym(3, 4) - sym(0, 5));
  return g;
}

/// The blossom F(A, B, C) of det (symmetric, trilinear, F(A, A, A) = det A).
inline double DeterminantBlossom(const Tensor6& a, const Tensor6& b, const Tensor6& c)
{
  return DeterminantPolar(a, b).dot(c);
}

/// Mode (eq. 2.18) of a deviator A: 3 sqrt(6) det(A) / ||A||^3; 0 when A = 0.
inline double ModeOfDeviator(const Tensor6& a)
{
  const double n2 = degenerate::detail::FrobeniusSquared(a);
  if (!(n2 > 0.0))
  {
    return 0.0;
  }
  return std::clamp(3.0 * std::sqrt(6.0) * Determinant(a) / (n2 * std::sqrt(n2)), -1.0, 1.0);
}

/// The 20 BB coefficients of det(A(l)) over a tetrahedron with vertex
/// deviators @p a: c_ijk = F(A_i, A_j, A_k) = G(A_i, A_j) . A_k, the 10 polar
/// forms once each.
inline bernstein::CubicTetrahedron::Basis DeterminantCoefficients(const Tensor6 a[4])
{
  using BB = bernstein::CubicTetrahedron;
  const auto& index = BB::GetTables().Index;
  BB::Basis c;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i; j < 4; ++j)
    {
      const Tensor6 g = DeterminantPolar(a[i], a[j]);
      for (int k = j; k < 4; ++k)
      {
        c[index[i][j][k]] = g.dot(a[k]);
      }
    }
  }
  return c;
}

/**
 * The spread lambda_max - lambda_min of the symmetric matrix M that a polar
 * form @p g stands for: the one with tr(M N) = g . N for every symmetric N
 * (components xx yy zz xy xz yz; M has the diagonal g0 g1 g2 and the
 * off-diagonal entries g3 / 2 (xy), g4 / 2 (xz), g5 / 2 (yz)). It is the
 * most a traceless perturbation of unit spectral norm changes tr(M N) by:
 *   sup { tr(M N) : tr N = 0, ||N||_2 <= 1 } = lambda_max(M) - lambda_min(M),
 * because the diagonal of N in M's eigenbasis lies in the hexagon
 * { |n_i| <= 1, n_1 + n_2 + n_3 = 0 } (Schur-Horn), whose vertices are the
 * permutations of (1, -1, 0). Closed form (the trigonometric eigenvalues):
 * with B = M - tr(M)/3 I, p = sqrt(tr(B^2) / 6), r = det(B) / (2 p^3) and
 * phi = acos(r) / 3 in [0, pi/3], the spread is 2 sqrt(3) p sin(phi + pi/3).
 * NaN for non-finite input.
 */
inline double PolarSpread(const Tensor6& g)
{
  const double mean = (g[0] + g[1] + g[2]) / 3.0;
  const double b0 = g[0] - mean, b1 = g[1] - mean, b2 = g[2] - mean;
  const double bxy = 0.5 * g[3], bxz = 0.5 * g[4], byz = 0.5 * g[5];
  const double p2 =
    (b0 * b0 + b1 * b1 + b2 * b2 + 2.0 * (bxy * bxy + bxz * bxz + byz * byz)) / 6.0;
  if (p2 == 0.0)
  {
    return 0.0;
  }
  if (!std::isfinite(p2))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double p = std::sqrt(p2);
  const double det = b0 * b1 * b2 + 2.0 * bxy * bxz * byz - b0 * byz * byz - b1 * bxz * bxz -
    b2 * bxy * bxy;
  const double r = std::clamp(det / (2.0 * p2 * p), -1.0, 1.0);
  constexpr double third = 1.0 / 3.0, sqrt3 = 1.7320508075688772, piThird = 1.0471975511965976;
  return 2.0 * sqrt3 * p * std::sin(third * std::acos(r) + piThird);
}

/// An upper bound of PolarSpread(@p g) without its eigenvalues:
/// 2 sqrt(3) p >= 2 sqrt(3) p sin(phi + pi/3) (equal when the eigenvalues
/// are g, 0, -g about their mean), i.e. sqrt(2) times the Frobenius norm of
/// the matrix's deviator.
inline double PolarSpreadBound(const Tensor6& g)
{
  const double mean = (g[0] + g[1] + g[2]) / 3.0;
  const double b0 = g[0] - mean, b1 = g[1] - mean, b2 = g[2] - mean;
  const double bxy = 0.5 * g[3], bxz = 0.5 * g[4], byz = 0.5 * g[5];
  return std::sqrt(2.0 * (b0 * b0 + b1 * b1 + b2 * b2 + 2.0 * (bxy * bxy + bxz * bxz + byz * byz)));
}

/**
 * The sensitivity of det to the noise, at a deviator @p a: the most a
 * traceless perturbation N of unit spectral norm changes det(A) by, to first
 * order. By Jacobi's formula det(A + N) = det A + tr(adj(A) N) + O(|N|^2),
 * so it is the spread of adj(A) = 3 G(A, A) (PolarSpread). In eigenvalues
 * mu1 >= mu2 >= mu3 of A, adj(A) has mu2 mu3, mu1 mu3, mu1 mu2; on the
 * neutral surface (mu2 = 0, mu3 = -mu1) the spread is mu1^2 = |mu1 mu3|.
 */
inline double CofactorSpread(const Tensor6& a)
{
  return 3.0 * PolarSpread(DeterminantPolar(a, a));
}

/**
 * How far noise moves the neutral surface at a point with deviator @p a and
 * gradient @p gradient of f = det(A), for noise of spectral norm @p noise
 * in the deviator (the noise floor; tsNoiseFloor.h), to first order:
 *   delta = noise * CofactorSpread(A) / |grad f|.
 * The noise changes f by at most noise * CofactorSpread(A) (and by that
 * much for the worst orientation of the noise), and the zero set moves by
 * the change over the gradient. On the surface f = mu1 mu2 mu3 has
 * grad f = mu1 mu3 grad mu2 and the spread is |mu1 mu3|, so delta =
 * noise / |grad mu2|: the distance over which the medium eigenvalue changes
 * by the noise floor, which by Weyl's inequality is the most the noise moves
 * it (2.2.1: the surface is where mu2 = 0). The constant is 1: the noise
 * floor is a typical size (the median norm), so the surface moves by about
 * delta, not at most. Infinite where the gradient vanishes (isotropic points,
 * degenerate curves on the surface); 0 without noise.
 */
inline double SurfaceUncertainty(const Tensor6& a, const Vector3& gradient, double noise)
{
  if (!(noise > 0.0))
  {
    return 0.0;
  }
  const double g = gradient.norm();
  return g > 0.0 ? noise * CofactorSpread(a) / g : std::numeric_limits<double>::infinity();
}

/**
 * How much noise changes the 20 BB coefficients of det over a tetrahedron
 * with vertex deviators @p a, for noise deviators N_i of spectral norm at
 * most @p noise (e) at its vertices. The coefficient c_ijk = F(A_i, A_j, A_k)
 * of the blossom F (trilinear) becomes F(A_i + N_i, A_j + N_j, A_k + N_k);
 * expanding,
 *   |dc_ijk| <= e [S(A_j, A_k) + S(A_i, A_k) + S(A_i, A_j)]
 *             + e^2 (|A_i| + |A_j| + |A_k|) + e^3,
 * with S(B, C) = PolarSpread(G(B, C)) the sharp bound of F(N, B, C) =
 * G(B, C) . N (traceless N, ||N||_2 <= 1), and the terms with two or three
 * noise arguments bounded by |F(X, Y, Z)| <= ||X||_2 ||Y||_2 ||Z||_2 (F is
 * the mean of the six determinants whose columns are X e_1, Y e_2, Z e_3 in
 * some order, each at most the product of its column norms by Hadamard's
 * inequality). |A| is sqrt(2/3) ||A||_F, which bounds the spectral norm of
 * a traceless A. In the order of DeterminantCoefficients.
 */
inline bernstein::CubicTetrahedron::Basis CoefficientNoise(const Tensor6 a[4], double noise)
{
  using BB = bernstein::CubicTetrahedron;
  const auto& index = BB::GetTables().Index;
  double spread[4][4], norm[4];
  for (int i = 0; i < 4; ++i)
  {
    norm[i] = std::sqrt(2.0 / 3.0 * degenerate::detail::FrobeniusSquared(a[i]));
    for (int j = i; j < 4; ++j)
    {
      spread[i][j] = spread[j][i] = PolarSpread(DeterminantPolar(a[i], a[j]));
    }
  }
  const double e = noise, e2 = noise * noise, e3 = e2 * noise;
  BB::Basis u;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i; j < 4; ++j)
    {
      for (int k = j; k < 4; ++k)
      {
        u[index[i][j][k]] = e * (spread[j][k] + spread[i][k] + spread[i][j]) +
          e2 * (norm[i] + norm[j] + norm[k]) + e3;
      }
    }
  }
  return u;
}

/**
 * True when every BB coefficient @p c of det over the tetrahedron with vertex
 * deviators @p a is within what noise of spectral norm @p noise can change it
 * by (CoefficientNoise): the noise can give each coefficient either sign, so
 * which sheets the cubic has in the tetrahedron (6.1.1's A-patch test on the
 * signs) is the noise's, and subdividing to certify them resolves noise.
 * False without noise.
 */
inline bool NoiseLimited(
  const bernstein::CubicTetrahedron::Basis& c, const Tensor6 a[4], double noise)
{
  if (!(noise > 0.0))
  {
    return false;
  }
  // A bound of every u_m first, without the spreads: S(B, C) <= |B| |C|
  // (the Hadamard bound), so u_m <= 3 e M^2 + 3 e^2 M + e^3 with M the
  // largest |A_i|. (Most tetrahedra of a field above the noise fail here.)
  double largest = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    largest = std::max(largest, degenerate::detail::FrobeniusSquared(a[i]));
  }
  const double m = std::sqrt(2.0 / 3.0 * largest);
  const double bound = noise * (3.0 * m * m + noise * (3.0 * m + noise));
  for (int k = 0; k < bernstein::CubicTetrahedron::Size; ++k)
  {
    if (!(std::abs(c[k]) <= bound))
    {
      return false;
    }
  }
  const bernstein::CubicTetrahedron::Basis u = CoefficientNoise(a, noise);
  for (int m = 0; m < bernstein::CubicTetrahedron::Size; ++m)
  {
    if (!(std::abs(c[m]) <= u[m]))
    {
      return false;
    }
  }
  return true;
}

/// NoiseLimited for the tetrahedron's own coefficients.
inline bool NoiseLimited(const Tensor6 a[4], double noise)
{
  return noise > 0.0 && NoiseLimited(DeterminantCoefficients(a), a, noise);
}

/**
 * Weyl bound. For l in the tetrahedron, A(l) = A_c + E(l) with A_c the
 * centroid deviator and ||E(l)||_2 <= r = max_i ||A_i - A_c||_F (convexity),
 * so |mu2(A(l)) - mu2(A_c)| <= r. And |mu2(A_c)| >= 2 |det A_c| / ||A_c||^2
 * (|mu1 mu3| <= (mu1^2 + mu3^2)/2 <= ||A_c||^2/2). So when 2 |det A_c| >
 * r ||A_c||^2, mu2 keeps one strict sign: no neutral point. True when culled.
 * Scale-invariant; a small relative margin covers rounding; non-finite input
 * is never culled.
 */
inline bool CulledByBound(const Tensor6 a[4]);

/// The same bound for a cell whose deviators are convex combinations of the
/// @p count corner deviators @p a (a voxel's 8 corners: all its tetrahedra).
inline bool CulledByBound(const Tensor6* a, int count)
{
  Tensor6 c = a[0];
  for (int i = 1; i < count; ++i)
  {
    c += a[i];
  }
  c *= 1.0 / count;
  double r2 = 0.0;
  for (int i = 0; i < count; ++i)
  {
    r2 = std::max(r2, degenerate::detail::FrobeniusSquared(a[i] - c));
  }
  const double n2 = degenerate::detail::FrobeniusSquared(c);
  const double d = Determinant(c);
  // 2 |d| > r n2  <=>  4 d^2 > r2 n2^2
  return 4.0 * d * d > r2 * n2 * n2 * (1.0 + 1e-9) + 1e-300;
}

inline bool CulledByBound(const Tensor6 a[4])
{
  return CulledByBound(a, 4);
}

/// Absolute margin on the BB coefficients of the scaled deviators (largest
/// entry in [1/2, 1)): culled only when all exceed it with one sign.
constexpr double BernsteinMargin = 1e-12;

/// True when the BB coefficients of det over the tetrahedron all have one
/// strict sign: no neutral point (the BB form's convex hull property).
namespace detail
{
/// The sign test of CulledByBernstein on scaled deviators: the tetrahedron
/// with corners @p ids of @p scaled (their determinants @p det) is culled
/// when all 20 coefficients G(A_i, A_j) . A_k (i <= j <= k) exceed @p margin
/// with one sign. The vertex coefficients are the values det A_i: one of the
/// wrong sign or too small keeps the tetrahedron without the other 16.
/// @p polar(i, j) gives G(scaled[i], scaled[j]).
template <class Polar>
bool BernsteinSignsAgree(
  const Tensor6* scaled, const double* det, const int ids[4], double margin, Polar&& polar)
{
  const double sign = det[ids[0]] > 0.0 ? 1.0 : -1.0;
  for (int i = 0; i < 4; ++i)
  {
    if (!(sign * det[ids[i]] > margin))
    {
      return false;
    }
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i; j < 4; ++j)
    {
      const Tensor6& g = polar(ids[i], ids[j]);
      for (int k = j; k < 4; ++k)
      {
        const double c = g.dot(scaled[ids[k]]);
        lo = std::min(lo, c);
        hi = std::max(hi, c);
      }
    }
  }
  return lo > margin || hi < -margin;
}
} // namespace detail

inline bool CulledByBernstein(const Tensor6 a[4])
{
  Eigen::Matrix<double, 6, 4> s;
  for (int i = 0; i < 4; ++i)
  {
    s.col(i) = a[i];
  }
  if (!degenerate::detail::ScaleToUnit<4>(s))
  {
    return false;
  }
  Tensor6 scaled[4];
  double det[4];
  for (int i = 0; i < 4; ++i)
  {
    scaled[i] = s.col(i);
    det[i] = Determinant(scaled[i]);
  }
  static const int ids[4] = { 0, 1, 2, 3 };
  return detail::BernsteinSignsAgree(
    scaled, det, ids, BernsteinMargin, [&](int i, int j) { return DeterminantPolar(scaled[i], scaled[j]); });
}

/**
 * CulledByBernstein for tetrahedra whose vertices are corners of one cell
 * (a voxel's 6 Kuhn tetrahedra share corners 0 and 7 and 27 of their 60
 * polar forms): the same decisions, bit for bit, with each polar form
 * G(A_i, A_j) of a pair of corners computed once. The corners are scaled
 * once by a power of two for the whole cell; a tetrahedron's own scaling
 * differs from it by another power of two, which scales every coefficient
 * exactly, so comparing with the margin scaled the other way is the same
 * test. Vertices must be given in the same order by every tetrahedron that
 * shares a pair (ascending corner index, as the Kuhn tetrahedra are).
 */
class CornerBernstein
{
public:
  /// The cell's @p count (at most 8) corner deviators; the pointer is kept.
  void Reset(const Tensor6* corners, int count)
  {
    this->Corners = corners;
    this->Count = count;
    this->Have = 0;
    double m = 0.0;
    for (int i = 0; i < count; ++i)
    {
      this->CornerMax[i] = corners[i].cwiseAbs().maxCoeff();
      m = std::max(m, this->CornerMax[i]);
    }
    this->Valid = m > 0.0 && std::isfinite(m);
    if (!this->Valid)
    {
      return;
    }
    std::frexp(m, &this->Exponent);
    const double scale = std::ldexp(1.0, -this->Exponent);
    for (int i = 0; i < count; ++i)
    {
      this->Scaled[i] = corners[i] * scale;
      this->Det[i] = Determinant(this->Scaled[i]);
    }
  }

  /// CulledByBernstein of the tetrahedron with corners @p ids.
  bool Culled(const int ids[4])
  {
    double m = 0.0;
    for (int i = 0; i < 4; ++i)
    {
      m = std::max(m, this->CornerMax[ids[i]]);
    }
    auto direct = [&] {
      const Tensor6 a[4] = { this->Corners[ids[0]], this->Corners[ids[1]], this->Corners[ids[2]],
        this->Corners[ids[3]] };
      return CulledByBernstein(a);
    };
    if (!this->Valid || !(m > 0.0))
    {
      return direct(); // (no scaling for the cell, or an all-zero tetrahedron)
    }
    int e = 0;
    std::frexp(m, &e);
    const int shift = this->Exponent - e;
    if (shift > 60)
    {
      return direct(); // (the cell's scaling would underflow this tetrahedron)
    }
    // c (this cell's scale) = c (the tetrahedron's) * 2^(-3 shift), exactly.
    return detail::BernsteinSignsAgree(this->Scaled, this->Det, ids,
      std::ldexp(BernsteinMargin, -3 * shift),
      [&](int i, int j) -> const Tensor6& { return this->Polar(i, j); });
  }

private:
  const Tensor6& Polar(int a, int b)
  {
    const int key = 8 * a + b;
    if (!(this->Have >> key & 1u))
    {
      this->Polars[key] = DeterminantPolar(this->Scaled[a], this->Scaled[b]);
      this->Have |= std::uint64_t(1) << key;
    }
    return this->Polars[key];
  }

  const Tensor6* Corners = nullptr;
  int Count = 0;
  bool Valid = false;
  int Exponent = 0;
  double CornerMax[8] = {};
  double Det[8] = {};
  Tensor6 Scaled[8];
  Tensor6 Polars[64];
  std::uint64_t Have = 0;
};

/**
 * The lattice of a tetrahedron split Level times into 8 children (midpoint
 * subdivision, tsBernstein.h): lattice points (integer barycentric
 * coordinates summing to N = 2^Level), the unique lattice edges of the
 * sub-tetrahedra, and the sub-tetrahedra as 4 points and 6 edges.
 */
struct Lattice
{
  int Level = 0;
  int N = 1;
  std::vector<std::array<int, 4>> Points;
  std::vector<std::array<int, 2>> Edges;
  std::vector<std::array<int, 4>> Tets;
  std::vector<std::array<int, 6>> TetEdges; ///< edges 01 02 03 12 13 23
  /// The pairs of lattice points (p <= q) of some sub-tetrahedron, and each
  /// sub-tetrahedron's 20 BB coefficients of det as (pair, point): c_m =
  /// G(A_p, A_q) . A_point in the order of DeterminantCoefficients on its
  /// corners (the same values up to rounding: G is symmetric), so the polar
  /// form of a pair is computed once for all the sub-tetrahedra holding it
  /// (SheetLevel: 35 instead of 80 at level 1).
  std::vector<std::array<int, 2>> Pairs;
  std::vector<std::array<std::array<int, 2>, 20>> Coefficients;

  /// Built once per level (thread-safe).
  static const Lattice& Get(int level)
  {
    static std::array<Lattice, 5> lattices;
    static std::once_flag once[5];
    level = std::clamp(level, 0, 4);
    std::call_once(once[level], [level] { lattices[level] = Build(level); });
    return lattices[level];
  }

private:
  static Lattice Build(int level)
  {
    using BB = bernstein::CubicTetrahedron;
    Lattice lt;
    lt.Level = level;
    lt.N = 1 << level;
    using Coord = std::array<int, 4>;
    std::map<Coord, int> index;
    auto pointId = [&](const Coord& c) {
      auto it = index.find(c);
      if (it != index.end())
      {
        return it->second;
      }
      const int id = static_cast<int>(lt.Points.size());
      index.emplace(c, id);
      lt.Points.push_back(c);
      return id;
    };
    // Tetrahedra as 4 integer barycentric points, split level times.
    std::vector<std::array<Coord, 4>> tets(1);
    for (int v = 0; v < 4; ++v)
    {
      tets[0][v] = { 0, 0, 0, 0 };
      tets[0][v][v] = lt.N;
    }
    for (int round = 0; round < level; ++round)
    {
      std::vector<std::array<Coord, 4>> next;
      for (const auto& t : tets)
      {
        for (int child = 0; child < BB::NumberOfChildren; ++child)
        {
          const BB::Vertices& q = BB::ChildVertices(child);
          std::array<Coord, 4> c;
          for (int v = 0; v < 4; ++v)
          {
            for (int k = 0; k < 4; ++k)
            {
              double s = 0.0;
              for (int j = 0; j < 4; ++j)
              {
                s += q(j, v) * t[j][k];
              }
              c[v][k] = static_cast<int>(std::lround(s));
            }
          }
          next.push_back(c);
        }
      }
      tets.swap(next);
    }
    std::map<std::array<int, 2>, int> edgeIndex;
    auto edgeId = [&](int a, int b) {
      const std::array<int, 2> e = { std::min(a, b), std::max(a, b) };
      auto it = edgeIndex.find(e);
      if (it != edgeIndex.end())
      {
        return it->second;
      }
      const int id = static_cast<int>(lt.Edges.size());
      edgeIndex.emplace(e, id);
      lt.Edges.push_back(e);
      return id;
    };
    static const int pairs[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
    for (const auto& t : tets)
    {
      std::array<int, 4> ids;
      for (int v = 0; v < 4; ++v)
      {
        ids[v] = pointId(t[v]);
      }
      std::array<int, 6> edges;
      for (int e = 0; e < 6; ++e)
      {
        edges[e] = edgeId(ids[pairs[e][0]], ids[pairs[e][1]]);
      }
      lt.Tets.push_back(ids);
      lt.TetEdges.push_back(edges);
    }
    std::map<std::array<int, 2>, int> pairIndex;
    const auto& bbIndex = BB::GetTables().Index;
    for (const auto& ids : lt.Tets)
    {
      std::array<std::array<int, 2>, 20> coefficients;
      for (int i = 0; i < 4; ++i)
      {
        for (int j = i; j < 4; ++j)
        {
          const std::array<int, 2> pair = { std::min(ids[i], ids[j]), std::max(ids[i], ids[j]) };
          auto it = pairIndex.find(pair);
          if (it == pairIndex.end())
          {
            it = pairIndex.emplace(pair, static_cast<int>(lt.Pairs.size())).first;
            lt.Pairs.push_back(pair);
          }
          for (int k = j; k < 4; ++k)
          {
            coefficients[bbIndex[i][j][k]] = { it->second, ids[k] };
          }
        }
      }
      lt.Coefficients.push_back(coefficients);
    }
    return lt;
  }
};

/**
 * What the 20 BB coefficients @p c of a cubic over a tetrahedron tell of its
 * zero set there (Luk's A-patches, thesis 6.1.1):
 * - Empty: no sign change (all coefficients >= 0, or all < 0);
 * - SingleSheet: a single sheet that marching tetrahedra on the four corner
 *   values reproduces (at most one root on each edge, a single arc on each
 *   face, a disk inside), proved by the A-patch conditions below or by
 *   monotonicity along a direction (detail::MonotoneSheet, which certifies
 *   the sheets passing close to a corner that no A-patch layering does);
 * - Unknown: neither condition holds (subdivide).
 *
 * A-patch conditions. Group the coefficients in layers m = alpha_j (the
 * three-sided patch of vertex j) or m = alpha_i + alpha_j (the four-sided
 * patch of the edge pair ij | kl). Restricted to a segment from the
 * opposite face (or edge kl) to vertex j (or edge ij), the cubic's
 * univariate BB coefficient d_m is a convex combination of layer m. So when
 * the layers below some k have one sign (layer 0 not all zero) and those
 * above it the other, every such segment has d_0 .. d_3 with one sign change
 * at most, hence at most one root (Descartes' rule for Bernstein forms): the
 * zero set is a graph over the face (edge pair), and so is its trace on
 * every face through j (faces holding both edges). The mixed layer k may be
 * 1, 2 or, for the three-sided patch, 3 (the vertex alone); layer 0 and
 * layer 3 of the four-sided patch are edges and must keep one sign each.
 */
enum class SheetTest
{
  Empty,
  SingleSheet,
  Unknown,
  NoiseLimited ///< (SheetLevel only) Unknown, but below the noise (NoiseLimited())
};

namespace detail
{
/**
 * The second sufficient condition of ClassifySheet: the cubic (BB
 * coefficients @p c) is strictly monotone along a fixed direction in the
 * tetrahedron and, within each face that its zero set meets, along a
 * direction in that face, and has at most one root on each edge. Then no
 * line of that direction meets the zero set twice (no closed piece, no
 * fold: a graph over a plane), no face holds a closed loop, each face holds
 * one arc at most, and the zero set is the single disk that marching
 * tetrahedra on the corner values gives.
 *
 * A derivative along a direction d (barycentric increments, sum 0) is the
 * quadratic with BB coefficients 3 sum_k d_k c_{mu + e_k}, |mu| = 2: one
 * strict sign of these proves the monotonicity (the convex hull property).
 * Tried: the barycentric gradient at the centroid (of the tetrahedron, of
 * the face), the vertex and edge directions. Edges: Descartes' rule on their
 * four coefficients (a zero counts as positive, as for the corners).
 */
inline bool MonotoneSheet(const bernstein::CubicTetrahedron::Basis& c)
{
  using BB = bernstein::CubicTetrahedron;
  const auto& index = BB::GetTables().Index; // (once: the table lookups below are hot)
  // Edges: at most one sign change of c_iii, c_iij, c_ijj, c_jjj.
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      const double e[4] = { c[index[i][i][i]], c[index[i][i][j]], c[index[i][j][j]],
        c[index[j][j][j]] };
      int changes = 0;
      for (int k = 0; k < 3; ++k)
      {
        changes += (e[k] >= 0.0) != (e[k + 1] >= 0.0) ? 1 : 0;
      }
      if (changes > 1)
      {
        return false;
      }
    }
  }
  // The derivative's coefficients along d over the vertices in @p verts
  // (count 3: a face, 4: the tetrahedron): one strict sign?
  auto monotone = [&](const int* verts, int count, const double* d) {
    bool pos = true, neg = true;
    for (int a = 0; a < count && (pos || neg); ++a)
    {
      for (int b = a; b < count && (pos || neg); ++b)
      {
        double q = 0.0;
        for (int k = 0; k < count; ++k)
        {
          q += d[k] * c[index[verts[a]][verts[b]][verts[k]]];
        }
        pos = pos && q > 0.0;
        neg = neg && q < 0.0;
      }
    }
    return pos || neg;
  };
  // Candidate directions over @p count vertices: the barycentric gradient at
  // the centroid (minus its mean), then each vertex's and edge's direction.
  auto anyMonotone = [&](const int* verts, int count) {
    double g[4] = { 0, 0, 0, 0 }, mean = 0.0;
    for (int k = 0; k < count; ++k)
    {
      for (int a = 0; a < count; ++a)
      {
        for (int b = a; b < count; ++b)
        {
          g[k] += (a == b ? 1.0 : 2.0) * c[index[verts[a]][verts[b]][verts[k]]];
        }
      }
      mean += g[k] / count;
    }
    double d[4];
    for (int k = 0; k < count; ++k)
    {
      d[k] = g[k] - mean;
    }
    if (monotone(verts, count, d))
    {
      return true;
    }
    for (int j = 0; j < count; ++j) // towards vertex j
    {
      for (int k = 0; k < count; ++k)
      {
        d[k] = k == j ? 1.0 : -1.0 / (count - 1);
      }
      if (monotone(verts, count, d))
      {
        return true;
      }
    }
    for (int i = 0; i < count; ++i) // along edge i j
    {
      for (int j = i + 1; j < count; ++j)
      {
        for (int k = 0; k < count; ++k)
        {
          d[k] = k == j ? 1.0 : k == i ? -1.0 : 0.0;
        }
        if (monotone(verts, count, d))
        {
          return true;
        }
      }
    }
    return false;
  };
  static const int all[4] = { 0, 1, 2, 3 };
  if (!anyMonotone(all, 4))
  {
    return false;
  }
  for (int o = 0; o < 4; ++o)
  {
    int face[3], n = 0;
    for (int k = 0; k < 4; ++k)
    {
      if (k != o)
      {
        face[n++] = k;
      }
    }
    // A face whose coefficients keep one sign holds no zero.
    bool pos = true, neg = true;
    for (int a = 0; a < 3; ++a)
    {
      for (int b = a; b < 3; ++b)
      {
        for (int k = b; k < 3; ++k)
        {
          const double v = c[index[face[a]][face[b]][face[k]]];
          pos = pos && v >= 0.0;
          neg = neg && v < 0.0;
        }
      }
    }
    if (!(pos || neg) && !anyMonotone(face, 3))
    {
      return false;
    }
  }
  return true;
}
} // namespace detail

inline SheetTest ClassifySheet(const bernstein::CubicTetrahedron::Basis& c)
{
  using BB = bernstein::CubicTetrahedron;
  const auto& triple = BB::GetTables().Triple;
  bool nonNegative = true, negative = true;
  for (int m = 0; m < BB::Size; ++m)
  {
    nonNegative = nonNegative && c[m] >= 0.0;
    negative = negative && c[m] < 0.0;
  }
  if (nonNegative || negative)
  {
    return SheetTest::Empty;
  }
  if (detail::MonotoneSheet(c)) // (the common case: tried first)
  {
    return SheetTest::SingleSheet;
  }
  // Layer of coefficient m for the 7 patch types: vertex j (4), edge pairs
  // 01|23, 02|13, 03|12 (3).
  struct Layers
  {
    std::array<std::array<int, BB::Size>, 7> Of{};
  };
  static const Layers layers = [&triple] {
    Layers l;
    static const int pairs[3][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 } };
    for (int type = 0; type < 7; ++type)
    {
      for (int m = 0; m < BB::Size; ++m)
      {
        for (int v : triple[m])
        {
          l.Of[type][m] += type < 4 ? (v == type ? 1 : 0)
                                    : (v == pairs[type - 4][0] || v == pairs[type - 4][1] ? 1 : 0);
        }
      }
    }
    return l;
  }();
  for (int type = 0; type < 7; ++type)
  {
    // Per layer: all >= 0, all <= 0, some nonzero.
    bool geq[4] = { true, true, true, true }, leq[4] = { true, true, true, true };
    bool nonzero[4] = { false, false, false, false };
    for (int m = 0; m < BB::Size; ++m)
    {
      const int layer = layers.Of[type][m];
      geq[layer] = geq[layer] && c[m] >= 0.0;
      leq[layer] = leq[layer] && c[m] <= 0.0;
      nonzero[layer] = nonzero[layer] || c[m] != 0.0;
    }
    if (!nonzero[0])
    {
      continue;
    }
    const int lastMixed = type < 4 ? 3 : 2;
    for (int sign = 0; sign < 2; ++sign)
    {
      const bool* below = sign == 0 ? geq : leq;
      const bool* above = sign == 0 ? leq : geq;
      for (int k = 1; k <= lastMixed; ++k)
      {
        bool ok = true;
        for (int m = 0; m < 4 && ok; ++m)
        {
          ok = m < k ? below[m] : m > k ? above[m] : true;
        }
        if (ok)
        {
          return SheetTest::SingleSheet;
        }
      }
    }
  }
  return SheetTest::Unknown;
}

/// SheetLevel subdivides a tetrahedron further only when at most this many
/// of its sub-tetrahedra are uncertified at its base level: a small feature
/// (a sheet cutting an edge twice, a small closed piece) touches one or two;
/// more means a surface that is intricate at the cell's scale (a nearly
/// neutral region), which finer levels seldom certify (measured on the
/// tornado at 128^3: about 1% of those certify by level 3, for 2.3 s).
constexpr int MaximumUncertified = 2;

/**
 * Adaptive A-patch subdivision (thesis 6.1.1): the smallest lattice level in
 * [@p level, @p maximumLevel] at which every sub-tetrahedron of the
 * tetrahedron with vertex deviators @p dev is Empty or a SingleSheet
 * (ClassifySheet; a sub-tetrahedron culled by the Weyl bound is empty). When
 * no level up to the maximum certifies them all, subdividing only multiplies
 * triangles without a guarantee (near an isotropic point the surface is a
 * cone at any scale; where the field is nearly neutral throughout, the cubic
 * is noise), so @p level is returned: the tetrahedron stays as it is, with
 * its number of uncertified sub-tetrahedra at @p level in @p unknown (0 when
 * a level certified it). Likewise when more than MaximumUncertified are
 * uncertified at @p level (never at level 0, a single tetrahedron, which is
 * always subdivided). A sub-tetrahedron's coefficients are the blossom at
 * its corner deviators (the field is linear in it).
 *
 * With @p noise > 0 (the noise floor: spectral norm of the noise in the
 * deviator), an uncertified sub-tetrahedron whose 20 coefficients are all
 * within what that noise can change them by (NoiseLimited; the noise of an
 * interpolated deviator is no larger, by convexity) counts as resolved: its
 * sheet structure is below the noise, and its children are not tested (a
 * finer level that fails stops at its first uncertified sub-tetrahedron, as
 * without noise: the sub-tetrahedra after it are untested, and their
 * children are tested at the next level). The level returned is then the
 * smallest at which every sub-tetrahedron is Empty, a SingleSheet or
 * NoiseLimited, and @p noiseLimited receives how many of its
 * sub-tetrahedra are NoiseLimited at that level (0 when none or when
 * uncertified ones remain). With noise 0 the answers are those without it.
 */
inline int SheetLevel(const Tensor6 dev[4], int level, int maximumLevel, int* unknown = nullptr,
  double noise = 0.0, int* noiseLimited = nullptr)
{
  maximumLevel = std::clamp(maximumLevel, 0, 4);
  level = std::clamp(level, 0, maximumLevel);
  auto report = [&](int u, int n) {
    if (unknown)
    {
      *unknown = u;
    }
    if (noiseLimited)
    {
      *noiseLimited = u > 0 ? 0 : n;
    }
  };
  // (reused: the lattice deviators, the polar forms of the lattice's pairs,
  // what the sub-tetrahedra of the previous and of this level hold)
  thread_local std::vector<Tensor6> a, polars;
  thread_local std::vector<char> have;
  thread_local std::vector<SheetTest> parent, held;
  int atLevel = 0, atLevelLimited = 0;
  int first = level;
  if (level == 0) // (the common case first: the tetrahedron itself certified)
  {
    bool certified = CulledByBound(dev), limited = false;
    if (!certified)
    {
      const bernstein::CubicTetrahedron::Basis c = DeterminantCoefficients(dev);
      certified = ClassifySheet(c) != SheetTest::Unknown;
      limited = !certified && NoiseLimited(c, dev, noise);
    }
    if (certified || limited || maximumLevel == 0)
    {
      report(certified || limited ? 0 : 1, limited ? 1 : 0);
      return 0;
    }
    // (level 0 is this answer: one uncertified tetrahedron; level 1 next)
    parent.assign(1, SheetTest::Unknown);
    atLevel = 1;
    first = 1;
  }
  for (int l = first; l <= maximumLevel; ++l)
  {
    const Lattice& lt = Lattice::Get(l);
    const double inv = 1.0 / lt.N;
    a.resize(lt.Points.size());
    for (std::size_t i = 0; i < lt.Points.size(); ++i)
    {
      const auto& c = lt.Points[i];
      a[i] = (c[0] * inv) * dev[0] + (c[1] * inv) * dev[1] + (c[2] * inv) * dev[2] +
        (c[3] * inv) * dev[3];
    }
    polars.resize(lt.Pairs.size());
    have.assign(lt.Pairs.size(), 0);
    // (not tested, as when a level fails early: Unknown, so the next level
    // tests its sub-tetrahedra; the children of an empty or a noise-limited
    // one are so too)
    held.assign(lt.Tets.size(), SheetTest::Unknown);
    for (std::size_t t = 0; l > level && t < lt.Tets.size(); ++t)
    {
      const SheetTest p = parent[t / 8];
      held[t] = p == SheetTest::Empty || p == SheetTest::NoiseLimited ? p : SheetTest::Unknown;
    }
    auto classify = [&](std::size_t t) {
      const auto& tv = lt.Tets[t];
      const Tensor6 corner[4] = { a[tv[0]], a[tv[1]], a[tv[2]], a[tv[3]] };
      if (CulledByBound(corner))
      {
        return SheetTest::Empty;
      }
      bernstein::CubicTetrahedron::Basis c; // DeterminantCoefficients(corner)
      for (int m = 0; m < bernstein::CubicTetrahedron::Size; ++m)
      {
        const auto& pc = lt.Coefficients[t][m];
        if (!have[pc[0]])
        {
          polars[pc[0]] = DeterminantPolar(a[lt.Pairs[pc[0]][0]], a[lt.Pairs[pc[0]][1]]);
          have[pc[0]] = 1;
        }
        c[m] = polars[pc[0]].dot(a[pc[1]]);
      }
      const SheetTest sheet = ClassifySheet(c);
      return sheet == SheetTest::Unknown && NoiseLimited(c, corner, noise) ? SheetTest::NoiseLimited
                                                                           : sheet;
    };
    // Lattice::Build splits each sub-tetrahedron t of a level into 8 t + 0..7
    // of the next: those of an empty one hold no zero either (their BB
    // coefficients are convex combinations of its own) and are not tested;
    // those of an uncertified one go first, as the likeliest to fail. A
    // finer level that fails stops at its first uncertified sub-tetrahedron
    // (the rest untested, their children tested at the next level).
    int count = 0;
    const bool complete = l == level;
    for (int pass = l > level ? 0 : 1; pass < 2 && (count == 0 || complete); ++pass)
    {
      const SheetTest wanted = pass == 0 ? SheetTest::Unknown : SheetTest::SingleSheet;
      for (std::size_t t = 0; t < lt.Tets.size(); ++t)
      {
        if (l > level && parent[t / 8] != wanted)
        {
          continue;
        }
        held[t] = classify(t);
        if (held[t] != SheetTest::Unknown)
        {
          continue;
        }
        ++count;
        if (!complete)
        {
          break; // this level fails (only the first level's count is reported)
        }
      }
    }
    parent.swap(held);
    const int limited = noise > 0.0
      ? static_cast<int>(std::count(parent.begin(), parent.end(), SheetTest::NoiseLimited))
      : 0;
    if (l == level)
    {
      atLevel = count;
      atLevelLimited = limited;
      if (count > MaximumUncertified)
      {
        break;
      }
    }
    if (count == 0)
    {
      report(0, limited);
      return l;
    }
  }
  report(atLevel, atLevelLimited);
  return level;
}

/// True when det changes sign among the lattice points of @p level in the
/// tetrahedron with vertex deviators @p dev (f >= 0 counts as positive, as in
/// the extraction): marching tetrahedra on that lattice gives it a triangle.
inline bool SignChangeAtLevel(const Tensor6 dev[4], int level)
{
  const Lattice& lt = Lattice::Get(level);
  const double inv = 1.0 / lt.N;
  int positive = 0;
  for (const auto& c : lt.Points)
  {
    const Tensor6 x = (c[0] * inv) * dev[0] + (c[1] * inv) * dev[1] + (c[2] * inv) * dev[2] +
      (c[3] * inv) * dev[3];
    positive += Determinant(x) >= 0.0 ? 1 : 0;
  }
  return positive > 0 && positive < static_cast<int>(lt.Points.size());
}

/**
 * The root t of g(t) = det((1 - t) A + t B) where g(0) and g(1) have
 * opposite signs (g(0) >= 0 > g(1) or the reverse): bracketed Illinois
 * (modified false position) iteration with bisection steps, to full double
 * precision. Deterministic: the same (A, B) give the same bits.
 *
 * The result is clamped to [EndMargin, 1 - EndMargin]: a zero at a lattice
 * point (g = 0 exactly there, which counts as positive) would otherwise put
 * the crossings of all its edges on the same point and pinch the surface
 * there; kept a hair inside the edges, they stay distinct and marching
 * tetrahedra's surface stays a manifold (the error, 1e-9 of an edge, is far
 * below any tolerance).
 */
constexpr double EndMargin = 1e-9;

inline double EdgeRoot(const Tensor6& a, const Tensor6& b, double ga, double gb)
{
  // g(t) = det(A + t D), D = B - A, is the cubic with the coefficients
  // det A, 3 F(A, A, D), 3 F(A, D, D), det D (F the blossom): computed once,
  // then evaluated by Horner's rule in the iteration.
  const Tensor6 d = b - a;
  const double c0 = Determinant(a), c1 = 3.0 * DeterminantPolar(a, a).dot(d),
               c2 = 3.0 * DeterminantPolar(d, d).dot(a), c3 = Determinant(d);
  auto g = [&](double t) { return ((c3 * t + c2) * t + c1) * t + c0; };
  auto clamp = [](double t) { return std::clamp(t, EndMargin, 1.0 - EndMargin); };
  if (ga == 0.0)
  {
    return EndMargin;
  }
  if (gb == 0.0)
  {
    return 1.0 - EndMargin;
  }
  double lo = 0.0, hi = 1.0, glo = ga, ghi = gb;
  int side = 0;
  for (int it = 0; it < 200 && hi - lo > 4e-16; ++it)
  {
    double t = (it % 8 == 7) ? 0.5 * (lo + hi) : (lo * ghi - hi * glo) / (ghi - glo);
    if (!(t > lo && t < hi))
    {
      t = 0.5 * (lo + hi);
      if (!(t > lo && t < hi))
      {
        break;
      }
    }
    const double gt = g(t);
    if (gt == 0.0)
    {
      return clamp(t);
    }
    if ((gt > 0.0) == (glo > 0.0))
    {
      lo = t;
      glo = gt;
      if (side == -1)
      {
        ghi *= 0.5;
      }
      side = -1;
    }
    else
    {
      hi = t;
      ghi = gt;
      if (side == 1)
      {
        glo *= 0.5;
      }
      side = 1;
    }
  }
  // The end whose (true) value is smaller.
  return clamp(std::abs(g(lo)) <= std::abs(g(hi)) ? lo : hi);
}

/// The surface inside one tetrahedron: points (on lattice edges), their
/// tensors and the gradient of det(A) there, and triangles oriented so that
/// their normal (right-hand rule) points to the linear side (det A > 0).
/// With WithPointData off only the points and triangles are produced (the
/// rest can be computed for the points that are kept, PointDataInTetrahedron).
struct TetrahedronSurface
{
  std::vector<Vector3> Points;
  std::vector<Matrix3> Tensors;
  std::vector<Vector3> Gradients;
  std::vector<std::array<int, 3>> Triangles;
  bool WithPointData = true;

  void Clear()
  {
    this->Points.clear();
    this->Tensors.clear();
    this->Gradients.clear();
    this->Triangles.clear();
  }
};

namespace detail
{
inline bool Lexicographic(const Vector3& a, const Vector3& b)
{
  return a[0] != b[0] ? a[0] < b[0] : a[1] != b[1] ? a[1] < b[1] : a[2] < b[2];
}

/// The gradient of the (linear) deviator in the tetrahedron @p p with vertex
/// deviators @p dev: dA/dx_k as 6 components, k = 0, 1, 2 (zero when the
/// tetrahedron is degenerate).
inline void DeviatorGradient(const Matrix3& edgesInverse, bool invertible, const Tensor6 dev[4],
  Tensor6 gradient[3]);

inline void DeviatorGradient(const Vector3 p[4], const Tensor6 dev[4], Tensor6 gradient[3])
{
  Matrix3 e, inverse;
  for (int k = 0; k < 3; ++k)
  {
    e.col(k) = p[k + 1] - p[0];
  }
  double det = 0.0;
  bool invertible = false;
  e.computeInverseAndDetWithCheck(inverse, det, invertible, 0.0);
  DeviatorGradient(inverse, invertible, dev, gradient);
}

/// The same from the inverse of the edge matrix (columns p_k - p_0, k = 1..3)
/// when it is already known: with l = E^-1 (x - p_0), A(x) = A_0 +
/// sum_k l_k (A_k - A_0), so dA/dx_j = sum_k (E^-1)_kj (A_k - A_0).
inline void DeviatorGradient(const Matrix3& edgesInverse, bool invertible, const Tensor6 dev[4],
  Tensor6 gradient[3])
{
  for (int j = 0; j < 3; ++j)
  {
    gradient[j].setZero();
  }
  if (!invertible || !edgesInverse.allFinite())
  {
    return;
  }
  for (int k = 0; k < 3; ++k)
  {
    const Tensor6 d = dev[k + 1] - dev[0];
    for (int j = 0; j < 3; ++j)
    {
      gradient[j] += edgesInverse(k, j) * d;
    }
  }
}

/// The gradient of det A at the point whose deviator is @p a: the
/// derivatives tr(adj(A) G_k) = 3 F(A, A, G_k) along the deviator's gradient.
inline Vector3 DeterminantGradient(const Tensor6& a, const Tensor6 gradient[3])
{
  const Tensor6 g = 3.0 * DeterminantPolar(a, a); // (adj(A), once for the three derivatives)
  return Vector3(g.dot(gradient[0]), g.dot(gradient[1]), g.dot(gradient[2]));
}
} // namespace detail

/**
 * What ExtractInTetrahedron stores with a surface point, for points of the
 * tetrahedron with vertices @p p and symmetric tensors @p t: the
 * interpolated tensor and the gradient of det A (the same values up to
 * rounding; for points extracted with WithPointData off). Set up once per
 * tetrahedron, evaluated per point.
 */
class TetrahedronPointData
{
public:
  void Set(const Vector3 p[4], const Matrix3 t[4])
  {
    // With E = [p1 - p0, p2 - p0, p3 - p0]: x = p0 + E l.
    Matrix3 e;
    for (int k = 0; k < 3; ++k)
    {
      e.col(k) = p[k + 1] - p[0];
    }
    double det = 0.0;
    e.computeInverseAndDetWithCheck(this->Inverse, det, this->Invertible, 0.0);
    this->P0 = p[0];
    Tensor6 dev[4];
    for (int i = 0; i < 4; ++i)
    {
      this->T[i] = t[i];
      dev[i] = degenerate::detail::DeviatorComponents(t[i]);
    }
    detail::DeviatorGradient(this->Inverse, this->Invertible, dev, this->Gradient);
  }
  void Evaluate(const Vector3& x, Matrix3& tensor, Vector3& gradient) const
  {
    const Vector3 l = this->Invertible ? Vector3(this->Inverse * (x - this->P0)) : Vector3::Zero();
    tensor = (1.0 - l.sum()) * this->T[0] + l[0] * this->T[1] + l[1] * this->T[2] + l[2] * this->T[3];
    gradient =
      detail::DeterminantGradient(degenerate::detail::DeviatorComponents(tensor), this->Gradient);
  }

private:
  Vector3 P0 = Vector3::Zero();
  Matrix3 Inverse = Matrix3::Zero();
  bool Invertible = false;
  Matrix3 T[4];
  Tensor6 Gradient[3];
};

/// TetrahedronPointData for one point.
inline void PointDataInTetrahedron(const Vector3 p[4], const Matrix3 t[4], const Vector3& x,
  Matrix3& tensor, Vector3& gradient)
{
  TetrahedronPointData data;
  data.Set(p, t);
  data.Evaluate(x, tensor, gradient);
}

namespace detail
{
/**
 * A small open-addressing map from edge keys to (level, point), cleared per
 * tetrahedron without freeing: the refinement's edge table (a node-based map
 * allocated a node per edge). A reference returned by Insert stays valid
 * until the next Insert.
 */
class EdgeTable
{
public:
  void Clear()
  {
    for (std::size_t slot : this->Used)
    {
      this->Keys[slot] = Empty;
    }
    this->Used.clear();
  }
  /// The value of @p key, inserted as @p value when absent.
  std::array<int, 2>& Insert(std::uint64_t key, const std::array<int, 2>& value)
  {
    if (4 * (this->Used.size() + 1) > 3 * this->Keys.size())
    {
      this->Grow();
    }
    const std::size_t mask = this->Keys.size() - 1;
    std::size_t slot = Hash(key) & mask;
    while (this->Keys[slot] != Empty && this->Keys[slot] != key)
    {
      slot = (slot + 1) & mask;
    }
    if (this->Keys[slot] == Empty)
    {
      this->Keys[slot] = key;
      this->Values[slot] = value;
      this->Used.push_back(slot);
    }
    return this->Values[slot];
  }

private:
  static constexpr std::uint64_t Empty = ~std::uint64_t(0); // never a key: a < b
  static std::size_t Hash(std::uint64_t key)
  {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 32);
  }
  void Grow()
  {
    std::vector<std::uint64_t> keys(std::max<std::size_t>(64, 2 * this->Keys.size()), Empty);
    std::vector<std::array<int, 2>> values(keys.size());
    std::vector<std::size_t> used;
    used.reserve(this->Used.size());
    const std::size_t mask = keys.size() - 1;
    for (std::size_t old : this->Used)
    {
      std::size_t slot = Hash(this->Keys[old]) & mask;
      while (keys[slot] != Empty)
      {
        slot = (slot + 1) & mask;
      }
      keys[slot] = this->Keys[old];
      values[slot] = this->Values[old];
      used.push_back(slot);
    }
    this->Keys.swap(keys);
    this->Values.swap(values);
    this->Used.swap(used);
  }
  std::vector<std::uint64_t> Keys;
  std::vector<std::array<int, 2>> Values;
  std::vector<std::size_t> Used;
};
} // namespace detail

/// The field at a lattice point: position, tensor, deviator, det(deviator).
struct LatticeValue
{
  Vector3 X;
  Matrix3 T;
  Tensor6 A;
  double F;
};

/**
 * Per-thread scratch of ExtractInTetrahedron (reuse it across calls).
 */
struct Workspace
{
  std::vector<LatticeValue> Values; ///< at the lattice points
  std::vector<int> EdgePoint;
  std::vector<Eigen::Vector4d> Lambda; ///< barycentric coordinates of the output points
  detail::EdgeTable Split; ///< refinement: edge -> (level, point)
  std::vector<std::array<int, 3>> Work; ///< refinement: triangles to visit
  std::vector<int> PointEdge; ///< lattice edge of each crossing point (-1: none)
  std::vector<std::array<int, 3>> Presplits; ///< edges (a, b) split at given points m
  int Mismatches = 0; ///< face chains that could not be matched (see BoundaryLevels)
  /// Edges the refinement could not split although their midpoint is farther
  /// than the tolerance from the surface (see ProjectMidpoint), in the last
  /// ExtractInTetrahedron: a finer lattice level is needed there.
  int Refused = 0;
  /// The most times the refinement split an edge, over every call since the
  /// caller last reset it (a smaller Refinement::MaximumDepth down to it
  /// gives the same triangles).
  int DeepestSplit = 0;
};

/**
 * Lattice levels on the boundary of one tetrahedron, for adaptive
 * subdivision (SheetLevel): Face[k] for the face opposite vertex k and
 * Edge[e] for the edges 01 02 03 12 13 23 (the vertex order given to
 * ExtractInTetrahedron). Each is the largest level of the tetrahedra
 * sharing that face or edge, so at least the tetrahedron's own level, and an
 * edge's at least that of the faces holding it.
 */
struct BoundaryLevels
{
  std::array<int, 4> Face{};
  std::array<int, 6> Edge{};
};

/**
 * Adaptive refinement of the triangles (see RefineInTetrahedron): an edge
 * whose midpoint lies farther than Tolerance (a length) from the exact
 * surface is split at the midpoint's projection onto it, at most MaximumDepth
 * times along any edge. Tolerance 0 (the default) turns it off. With
 * NoiseFloor > 0 (spectral norm of the noise in the deviator) an edge is split
 * only when its midpoint is also farther from the surface than the noise
 * moves the surface there (SurfaceUncertainty, measured along the projection:
 * detail::ProjectMidpoint): closer, a split follows the noise.
 */
struct Refinement
{
  double Tolerance = 0.0;
  int MaximumDepth = 0;
  double NoiseFloor = 0.0;
};

namespace detail
{
/// The edge between output points @p a and @p b, unordered.
inline std::uint64_t EdgeKey(int a, int b)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
    static_cast<std::uint32_t>(b);
}

/// What the refinement needs of a tetrahedron: positions, tensors, deviators,
/// the canonical vertex order and the deviator's gradient (components).
struct RefinementTetrahedron
{
  const Vector3* P;
  const Matrix3* T;
  const Tensor6* D;
  const int* Order;
  const Tensor6* Gradient;
  Matrix3 Edges; ///< columns p1 - p0, p2 - p0, p3 - p0 (for the interior directions)
  Matrix3 EdgesInverse; ///< its inverse (interior edges are this tetrahedron's alone)
  bool Invertible = false;
};

/// sum_k lambda_k v_k over the vertices in canonical order (so that a point on
/// a face, whose coordinate of the opposite vertex is exactly 0, gets the same
/// bits from both tetrahedra holding the face).
template <typename V>
V Combine(const RefinementTetrahedron& tet, const Eigen::Vector4d& lambda, const V* values)
{
  V sum = lambda[tet.Order[0]] * values[tet.Order[0]];
  for (int k = 1; k < 4; ++k)
  {
    sum += lambda[tet.Order[k]] * values[tet.Order[k]];
  }
  return sum;
}

/**
 * The midpoint of the output points @p a, @p b projected onto the exact
 * cubic det A = 0 by Newton's method along a line: within the face holding
 * both points when there is one (perpendicular to the edge, computed from
 * the face's vertices only, so both tetrahedra sharing it compute the same
 * bits), else along the gradient of det A. True, with the projected point's
 * barycentric coordinates, when the midpoint is farther than @p tolerance
 * from the surface and the projection converges within half the edge's
 * length: then the edge is split there. @p refused is set when the edge
 * cannot be split although its midpoint is farther than the tolerance from
 * the surface (|det A| / |grad det A| there): typically a face edge where
 * the surface leaves the face between the two points, which only a finer
 * lattice follows.
 *
 * With @p noise > 0 (the noise floor) the midpoint must also be farther from
 * the surface than the noise moves the surface along the projection's line:
 * with f(s) = det(A_mid + s dA) and s* its root, split when
 * |s*| > noise CofactorSpread(A(s*)) / |f'(s*)| (SurfaceUncertainty along
 * the line, at the projected point; the line's length unit cancels), and
 * refused only when |det A| > noise CofactorSpread(A) at the midpoint too.
 * Both use the face's data alone for a face edge, as the projection does.
 */
inline bool ProjectMidpoint(const RefinementTetrahedron& tet, const TetrahedronSurface& out,
  const std::vector<Eigen::Vector4d>& lambdas, int a, int b, double tolerance,
  Eigen::Vector4d& lambda, bool* refused = nullptr, double noise = 0.0)
{
  if (Lexicographic(out.Points[b], out.Points[a]))
  {
    std::swap(a, b); // canonical order of the endpoints
  }
  const Eigen::Vector4d& la = lambdas[a];
  const Eigen::Vector4d& lb = lambdas[b];
  const Eigen::Vector4d mid = 0.5 * (la + lb);
  const Vector3 e = out.Points[b] - out.Points[a];
  const double length = e.norm();
  if (!(length > 0.0))
  {
    return false;
  }
  int opposite = -1;
  for (int k = 0; k < 4; ++k)
  {
    if (la[k] == 0.0 && lb[k] == 0.0)
    {
      opposite = k;
      break;
    }
  }
  // An edge that cannot be split: refused if its midpoint is far.
  auto refuse = [&]() {
    if (refused)
    {
      const Tensor6 am = Combine(tet, mid, tet.D);
      const double gn = DeterminantGradient(am, tet.Gradient).norm();
      const double f = std::abs(Determinant(am));
      *refused = f > tolerance * gn &&
        (!(noise > 0.0) || f > noise * 3.0 * PolarSpreadBound(DeterminantPolar(am, am)) ||
          f > noise * CofactorSpread(am));
    }
    return false;
  };
  Eigen::Vector4d step = Eigen::Vector4d::Zero();
  if (opposite >= 0)
  {
    // In the face: d = n x e, as barycentric increments of the face's vertices.
    int f[3], m = 0;
    for (int k = 0; k < 4; ++k)
    {
      if (tet.Order[k] != opposite)
      {
        f[m++] = tet.Order[k];
      }
    }
    const Vector3 u1 = tet.P[f[1]] - tet.P[f[0]], u2 = tet.P[f[2]] - tet.P[f[0]];
    Vector3 d = u1.cross(u2).cross(e);
    const double dn = d.norm();
    if (!(dn > 0.0))
    {
      return refuse();
    }
    d /= dn;
    const double g11 = u1.dot(u1), g12 = u1.dot(u2), g22 = u2.dot(u2);
    const double det = g11 * g22 - g12 * g12;
    if (!(det > 0.0))
    {
      return refuse();
    }
    const double r1 = u1.dot(d), r2 = u2.dot(d);
    const double alpha = (g22 * r1 - g12 * r2) / det, beta = (g11 * r2 - g12 * r1) / det;
    step[f[0]] = -(alpha + beta);
    step[f[1]] = alpha;
    step[f[2]] = beta;
  }
  else
  {
    // Inside: along the gradient of det A at the midpoint.
    Vector3 g = DeterminantGradient(Combine(tet, mid, tet.D), tet.Gradient);
    const double gn = g.norm();
    if (!(gn > 0.0))
    {
      return false;
    }
    g /= gn;
    if (!tet.Invertible)
    {
      return false;
    }
    const Vector3 l = tet.EdgesInverse * g;
    step << -(l[0] + l[1] + l[2]), l[0], l[1], l[2];
  }
  // The Cartesian length of one unit of the step (1 up to rounding).
  const double unit = Combine(tet, step, tet.P).norm();
  const Tensor6 am = Combine(tet, mid, tet.D);
  const Tensor6 da = Combine(tet, step, tet.D);
  // det(am + s da) = c0 + c1 s + c2 s^2 + c3 s^3 (the blossom expansion, as
  // in EdgeRoot): Newton on the scalar cubic.
  const double c0 = Determinant(am), c1 = 3.0 * DeterminantPolar(am, am).dot(da),
               c2 = 3.0 * DeterminantPolar(da, da).dot(am), c3 = Determinant(da);
  double s = 0.0;
  bool converged = false;
  for (int it = 0; it < 40; ++it)
  {
    const double g = ((c3 * s + c2) * s + c1) * s + c0;
    const double dg = (3.0 * c3 * s + 2.0 * c2) * s + c1;
    if (!(std::abs(dg) > 0.0) || !std::isfinite(g))
    {
      return refuse();
    }
    const double ds = g / dg;
    s -= ds;
    if (!(std::abs(s) * unit <= 0.5 * length))
    {
      return refuse();
    }
    if (std::abs(ds) * unit <= 1e-13 * length)
    {
      converged = true;
      break;
    }
    // Newton converges quadratically: once a step is a thousandth of the
    // tolerance and the point is well within it, the converged point is
    // too, and the edge is kept (most edges; the full precision is only
    // needed for the points that are inserted).
    if (std::abs(ds) * unit <= 1e-3 * tolerance &&
      (std::abs(s) + 2.0 * std::abs(ds)) * unit <= 0.5 * tolerance)
    {
      return false;
    }
  }
  if (!converged)
  {
    return refuse();
  }
  if (std::abs(s) * unit <= tolerance)
  {
    return false;
  }
  if (noise > 0.0)
  {
    // |s| unit > delta = noise spread / (|f'(s)| / unit)  <=>  |s f'(s)| > noise spread
    // (the spread's cheap upper bound decides most edges of a field well
    // above the noise)
    const double slope = (3.0 * c3 * s + 2.0 * c2) * s + c1;
    const Tensor6 root = am + s * da;
    const double change = std::abs(s * slope);
    const Tensor6 adj3 = DeterminantPolar(root, root); // adj(A) / 3
    if (!(change > noise * 3.0 * PolarSpreadBound(adj3)) &&
      !(change > noise * 3.0 * PolarSpread(adj3)))
    {
      return false;
    }
  }
  // The point may lie a little outside the face or the tetrahedron (where
  // the surface leaves it between two crossings near its corners); it stays
  // in the face's plane, and on the cubic of this tetrahedron's field.
  lambda = mid + s * step;
  if (opposite >= 0)
  {
    lambda[opposite] = 0.0;
  }
  return true;
}
} // namespace detail

/**
 * Adaptive refinement of the triangles of one tetrahedron (after the lattice
 * extraction): every edge whose midpoint lies farther than the tolerance from
 * the exact surface is split at the midpoint's projection onto it
 * (detail::ProjectMidpoint), and its triangles into 2, 3 or 4 (red-green),
 * recursively, an edge being split at most MaximumDepth times. The decision
 * and the new point depend on the edge alone (its end points, the data of the
 * face holding it, how often it was split), so a face edge is refined the
 * same way from both tetrahedra sharing it: no cracks, exact merging.
 */
inline void RefineInTetrahedron(const detail::RefinementTetrahedron& tet,
  const Refinement& refinement, TetrahedronSurface& out, Workspace& ws)
{
  constexpr int Undecided = -2, Kept = -1;
  ws.Split.Clear();
  ws.Work.clear();
  // Splits given in advance (the chains of finer faces): they keep depth 0,
  // as the same edges have in the tetrahedron beside the face.
  for (const auto& ps : ws.Presplits)
  {
    ws.Split.Insert(detail::EdgeKey(ps[0], ps[1]), std::array<int, 2>{ 0, ps[2] })[1] = ps[2];
  }
  for (auto it = out.Triangles.rbegin(); it != out.Triangles.rend(); ++it)
  {
    ws.Work.push_back({ (*it)[0], (*it)[1], (*it)[2] });
  }
  out.Triangles.clear();
  auto info = [&](int a, int b, int level) -> std::array<int, 2>& {
    return ws.Split.Insert(detail::EdgeKey(a, b), std::array<int, 2>{ level, Undecided });
  };
  auto split = [&](int a, int b) {
    std::array<int, 2>& e = info(a, b, 0);
    if (e[1] != Undecided)
    {
      return e[1];
    }
    e[1] = Kept;
    Eigen::Vector4d lambda;
    bool refused = false;
    if (e[0] < refinement.MaximumDepth && refinement.Tolerance > 0.0 &&
      detail::ProjectMidpoint(
        tet, out, ws.Lambda, a, b, refinement.Tolerance, lambda, &refused, refinement.NoiseFloor))
    {
      const int id = static_cast<int>(out.Points.size());
      const int level = e[0] + 1;
      ws.DeepestSplit = std::max(ws.DeepestSplit, level);
      e[1] = id; // (no insertion since info(a, b): the reference is valid)
      ws.Lambda.push_back(lambda);
      out.Points.push_back(detail::Combine(tet, lambda, tet.P));
      if (out.WithPointData)
      {
        out.Tensors.push_back(detail::Combine(tet, lambda, tet.T));
        out.Gradients.push_back(
          detail::DeterminantGradient(detail::Combine(tet, lambda, tet.D), tet.Gradient));
      }
      info(a, id, level);
      info(id, b, level);
      return id;
    }
    ws.Refused += refused ? 1 : 0;
    return static_cast<int>(Kept);
  };
  auto level = [&](int a, int b) { return info(a, b, 0)[0]; };
  while (!ws.Work.empty())
  {
    const std::array<int, 3> tri = ws.Work.back();
    ws.Work.pop_back();
    const int v[3] = { tri[0], tri[1], tri[2] };
    int m[3];
    int splits = 0;
    for (int k = 0; k < 3; ++k)
    {
      m[k] = split(v[k], v[(k + 1) % 3]); // on edge v[k] v[k+1]
      splits += m[k] >= 0 ? 1 : 0;
    }
    if (splits == 0)
    {
      out.Triangles.push_back({ v[0], v[1], v[2] });
      continue;
    }
    // New edges are one deeper than the deepest edge split here (not than
    // every edge of the triangle: a long new edge beside a much-split one
    // would be left unrefined); every edge is deeper than the edge whose
    // split made it, so the recursion ends at MaximumDepth.
    int inner = 0;
    for (int k = 0; k < 3; ++k)
    {
      if (m[k] >= 0)
      {
        inner = std::max(inner, 1 + level(v[k], v[(k + 1) % 3]));
      }
    }
    auto push = [&](int a, int b, int c) { ws.Work.push_back({ a, b, c }); };
    auto newEdge = [&](int a, int b) { info(a, b, inner); };
    if (splits == 3)
    {
      newEdge(m[0], m[1]);
      newEdge(m[1], m[2]);
      newEdge(m[2], m[0]);
      push(v[0], m[0], m[2]);
      push(m[0], v[1], m[1]);
      push(m[2], m[1], v[2]);
      push(m[0], m[1], m[2]);
      continue;
    }
    // Rotate so that edge 0 (v0 v1) is split, and for two splits edge 1 too
    // (or edge 2: then rotate once more so edges 0 and 1 are the split ones).
    int r = 0;
    if (splits == 1)
    {
      r = m[0] >= 0 ? 0 : m[1] >= 0 ? 1 : 2;
    }
    else
    {
      r = m[2] < 0 ? 0 : m[0] < 0 ? 1 : 2; // the unsplit edge becomes edge 2
    }
    const int a = v[r], b = v[(r + 1) % 3], c = v[(r + 2) % 3];
    const int mab = m[r], mbc = m[(r + 1) % 3];
    if (splits == 1)
    {
      newEdge(mab, c);
      push(a, mab, c);
      push(mab, b, c);
      continue;
    }
    // Corner b cut off; the quad a mab mbc c split along its shorter diagonal.
    newEdge(mab, mbc);
    push(mab, b, mbc);
    if ((out.Points[a] - out.Points[mbc]).squaredNorm() <=
      (out.Points[mab] - out.Points[c]).squaredNorm())
    {
      newEdge(a, mbc);
      push(a, mab, mbc);
      push(a, mbc, c);
    }
    else
    {
      newEdge(mab, c);
      push(a, mab, c);
      push(mab, mbc, c);
    }
  }
}

/**
 * The neutral surface inside the tetrahedron with vertices @p p and symmetric
 * tensors @p t (their deviators are used), with the lattice of @p level.
 * Appends to @p out (cleared first). Every lattice value and edge root is
 * computed in an order fixed by the vertex positions, so tetrahedra sharing a
 * face or an edge produce bit-identical points on it.
 *
 * With @p boundary (adaptive subdivision), a lattice edge on a face or an
 * edge of the tetrahedron is solved at that face's or edge's level: on the
 * sub-edge of that finer lattice where the sign changes. And a triangle edge
 * in a face of a finer level is replaced by the chain of crossings of that
 * face's finer lattice between its ends (the curve the finer tetrahedron
 * beside it produces, found by walking its lattice triangles), so the
 * surfaces of tetrahedra of different levels still meet edge to edge. A
 * chain that cannot be walked (the coarser side is not single-sheeted
 * there) is counted in Workspace::Mismatches and left out.
 */
inline void ExtractInTetrahedron(const Vector3 p[4], const Matrix3 t[4], int level,
  TetrahedronSurface& out, Workspace& ws, const Refinement& refinement = Refinement(),
  const BoundaryLevels* boundary = nullptr)
{
  out.Clear();
  ws.Lambda.clear();
  ws.PointEdge.clear();
  ws.Presplits.clear();
  ws.Refused = 0;
  const Lattice& lt = Lattice::Get(level);
  using Coord = std::array<int, 4>;
  // Vertices in lexicographic order of position: the canonical order.
  int order[4] = { 0, 1, 2, 3 };
  std::sort(order, order + 4, [&](int i, int j) { return detail::Lexicographic(p[i], p[j]); });
  Tensor6 dev[4];
  for (int i = 0; i < 4; ++i)
  {
    dev[i] = degenerate::detail::DeviatorComponents(t[i]);
  }
  // A lattice point of integer coordinates @p c (summing to 1 / inv): only
  // the face/edge holding it contributes, in the canonical order (the same
  // bits at any level: the weights c / 2^level are exact).
  auto evaluate = [&](const Coord& c, double inv) {
    LatticeValue value;
    Vector3& x = value.X;
    Matrix3& m = value.T;
    Tensor6& a = value.A;
    x = Vector3::Zero();
    m = Matrix3::Zero();
    a = Tensor6::Zero();
    bool first = true;
    for (int k = 0; k < 4; ++k)
    {
      const int v = order[k];
      if (c[v] == 0)
      {
        continue;
      }
      const double w = c[v] * inv;
      if (first)
      {
        x = w * p[v];
        a = w * dev[v];
        if (out.WithPointData)
        {
          m = w * t[v];
        }
        first = false;
      }
      else
      {
        x += w * p[v];
        a += w * dev[v];
        if (out.WithPointData)
        {
          m += w * t[v];
        }
      }
    }
    value.F = Determinant(a);
    return value;
  };
  const std::size_t np = lt.Points.size();
  ws.Values.resize(np);
  const double inv = 1.0 / lt.N;
  int positive = 0;
  for (std::size_t i = 0; i < np; ++i)
  {
    ws.Values[i] = evaluate(lt.Points[i], inv);
    positive += ws.Values[i].F >= 0.0 ? 1 : 0;
  }
  if ((positive == 0 || positive == static_cast<int>(np)) && !boundary)
  {
    return; // (with finer faces, their lattices are checked below)
  }
  // The deviator's gradient in this tetrahedron (for the surface gradient),
  // from the inverse of its edge matrix (also the refinement's).
  Matrix3 edges, edgesInverse;
  for (int k = 0; k < 3; ++k)
  {
    edges.col(k) = p[k + 1] - p[0];
  }
  bool invertible = false;
  {
    double det = 0.0;
    edges.computeInverseAndDetWithCheck(edgesInverse, det, invertible, 0.0);
  }
  Tensor6 gradComponents[3];
  detail::DeviatorGradient(edgesInverse, invertible, dev, gradComponents);

  // Local edge between vertices i != j (01 02 03 12 13 23).
  static const int edgeOf[4][4] = { { -1, 0, 1, 2 }, { 0, -1, 3, 4 }, { 1, 3, -1, 5 },
    { 2, 4, 5, -1 } };
  // The level a lattice segment from cu to cv is solved at: its face's or
  // edge's (the coordinates that vanish at both ends tell which).
  auto targetLevel = [&](const Coord& cu, const Coord& cv, int coordLevel) {
    if (!boundary)
    {
      return coordLevel;
    }
    int zeros = 0, zero = -1, others[4], no = 0;
    for (int k = 0; k < 4; ++k)
    {
      if (cu[k] == 0 && cv[k] == 0)
      {
        ++zeros;
        zero = k;
      }
      else
      {
        others[no++] = k;
      }
    }
    const int target = zeros == 2 ? boundary->Edge[edgeOf[others[0]][others[1]]]
      : zeros == 1                 ? boundary->Face[zero]
                                   : coordLevel;
    return std::clamp(target, coordLevel, 4);
  };
  // The crossing on the lattice segment cu -> cv (integer coordinates at
  // coordLevel, values vu and vv of opposite signs): a new output point.
  auto crossing = [&](Coord cu, Coord cv, int coordLevel, LatticeValue v0, LatticeValue v1) {
    const int target = targetLevel(cu, cv, coordLevel);
    const int scale = 1 << (target - coordLevel);
    if (detail::Lexicographic(v1.X, v0.X))
    {
      std::swap(cu, cv);
      std::swap(v0, v1);
    }
    const double fine = 1.0 / (1 << target);
    Coord c0 = cu, step;
    for (int k = 0; k < 4; ++k)
    {
      c0[k] *= scale;
      step[k] = cv[k] - cu[k];
    }
    Coord c1 = c0;
    if (scale > 1)
    {
      // The first sub-edge, from the canonical end, where the sign changes;
      // more than one change (the finer side has them all) is a mismatch.
      Coord ca = c0;
      LatticeValue va = v0;
      const LatticeValue end = v1;
      int changes = 0;
      for (int i = 1; i <= scale; ++i)
      {
        Coord ci = ca;
        for (int k = 0; k < 4; ++k)
        {
          ci[k] += step[k];
        }
        const LatticeValue vi = i == scale ? end : evaluate(ci, fine);
        if ((va.F >= 0.0) != (vi.F >= 0.0))
        {
          if (changes++ == 0)
          {
            c0 = ca;
            v0 = va;
            c1 = ci;
            v1 = vi;
          }
        }
        ca = ci;
        va = vi;
      }
      if (changes != 1)
      {
        ++ws.Mismatches;
      }
      if (detail::Lexicographic(v1.X, v0.X)) // (rounding along a nearly flat edge)
      {
        std::swap(c0, c1);
        std::swap(v0, v1);
      }
    }
    else
    {
      c1 = cv;
    }
    const double s = EdgeRoot(v0.A, v1.A, v0.F, v1.F);
    const int id = static_cast<int>(out.Points.size());
    Eigen::Vector4d l0, l1;
    for (int k = 0; k < 4; ++k)
    {
      l0[k] = c0[k] * fine;
      l1[k] = c1[k] * fine;
    }
    ws.Lambda.push_back((1.0 - s) * l0 + s * l1);
    out.Points.push_back((1.0 - s) * v0.X + s * v1.X);
    ws.PointEdge.push_back(-1);
    if (out.WithPointData)
    {
      out.Tensors.push_back((1.0 - s) * v0.T + s * v1.T);
      out.Gradients.push_back(
        detail::DeterminantGradient((1.0 - s) * v0.A + s * v1.A, gradComponents));
    }
    return id;
  };
  // The point (i, j) of the grid of step 1/m on the lattice triangle c0 c1
  // c2 (integer coordinates m times finer): c0 (m - i - j) + c1 i + c2 j.
  auto gridPoint = [](const Coord& c0, const Coord& c1, const Coord& c2, int m, int i, int j) {
    Coord c;
    for (int q = 0; q < 4; ++q)
    {
      c[q] = c0[q] * (m - i - j) + c1[q] * i + c2[q] * j;
    }
    return c;
  };
  ws.EdgePoint.assign(lt.Edges.size(), -1);
  auto edgePoint = [&](int e) {
    int& id = ws.EdgePoint[e];
    if (id >= 0)
    {
      return id;
    }
    const int u = lt.Edges[e][0], v = lt.Edges[e][1];
    id = crossing(lt.Points[u], lt.Points[v], level, ws.Values[u], ws.Values[v]);
    ws.PointEdge[id] = e;
    return id;
  };
  // The chain of crossings between output points a and b (on two lattice
  // edges of one lattice triangle in face k) on the lattice of the face's
  // finer level, walked through its triangles; appended to ws.Presplits.
  auto chain = [&](int a, int b, int k) {
    const int ea = ws.PointEdge[a], eb = ws.PointEdge[b];
    if (ea < 0 || eb < 0)
    {
      return;
    }
    // The lattice triangle: the three ends of the two edges.
    int corner[3] = { lt.Edges[ea][0], lt.Edges[ea][1], -1 };
    for (int q : lt.Edges[eb])
    {
      if (q != corner[0] && q != corner[1])
      {
        corner[2] = q;
      }
    }
    const int fineLevel = boundary->Face[k];
    const int m = 1 << (fineLevel - level);
    const double fine = 1.0 / (1 << fineLevel);
    // Grid points (i, j), i + j <= m: corner0 (m - i - j) + corner1 i + corner2 j.
    const int count = (m + 1) * (m + 2) / 2;
    auto gridId = [m](int i, int j) { return j * (m + 1) - j * (j - 1) / 2 + i; };
    std::vector<Coord> gc(count);
    std::vector<LatticeValue> gv(count);
    for (int j = 0; j <= m; ++j)
    {
      for (int i = 0; i + j <= m; ++i)
      {
        const int g = gridId(i, j);
        gc[g] = gridPoint(lt.Points[corner[0]], lt.Points[corner[1]], lt.Points[corner[2]], m, i, j);
        gv[g] = evaluate(gc[g], fine);
      }
    }
    auto side = [&](int g, int h) { return (gv[g].F >= 0.0) != (gv[h].F >= 0.0); };
    auto key = [count](int g, int h) { return std::min(g, h) * count + std::max(g, h); };
    // Boundary sub-edges along a lattice edge (its two corners c0, c1) that
    // change sign: exactly one when the coarse triangle is single-sheeted.
    auto boundaryCrossing = [&](int e) {
      int c[2];
      for (int r = 0; r < 2; ++r)
      {
        c[r] = lt.Edges[e][r] == corner[0] ? 0 : lt.Edges[e][r] == corner[1] ? 1 : 2;
      }
      int found = -1, n = 0;
      for (int s = 0; s < m; ++s)
      {
        auto at = [&](int r) { // r steps from corner c[0] towards c[1]
          int w[3]; // weights of corners 0, 1, 2
          w[c[0]] = m - r;
          w[c[1]] = r;
          w[3 - c[0] - c[1]] = 0;
          return gridId(w[1], w[2]);
        };
        if (side(at(s), at(s + 1)))
        {
          found = key(at(s), at(s + 1));
          ++n;
        }
      }
      return n == 1 ? found : -1;
    };
    const int start = boundaryCrossing(ea), stop = boundaryCrossing(eb);
    if (start < 0 || stop < 0)
    {
      ++ws.Mismatches;
      return;
    }
    // Links between the two crossed edges of each grid triangle.
    std::multimap<int, int> links;
    auto triangle = [&](int g0, int g1, int g2) {
      int crossed[3], n = 0;
      const int tri[3] = { g0, g1, g2 };
      for (int r = 0; r < 3; ++r)
      {
        if (side(tri[r], tri[(r + 1) % 3]))
        {
          crossed[n++] = key(tri[r], tri[(r + 1) % 3]);
        }
      }
      if (n == 2)
      {
        links.emplace(crossed[0], crossed[1]);
        links.emplace(crossed[1], crossed[0]);
      }
    };
    for (int j = 0; j < m; ++j)
    {
      for (int i = 0; i + j < m; ++i)
      {
        triangle(gridId(i, j), gridId(i + 1, j), gridId(i, j + 1));
        if (i + j + 1 < m)
        {
          triangle(gridId(i + 1, j), gridId(i + 1, j + 1), gridId(i, j + 1));
        }
      }
    }
    std::vector<int> path = { a };
    int previous = -1, current = start;
    for (int steps = 0; current != stop; ++steps)
    {
      int next = -1, options = 0;
      for (auto range = links.equal_range(current); range.first != range.second; ++range.first)
      {
        if (range.first->second != previous)
        {
          next = range.first->second;
          ++options;
        }
      }
      if (options != 1 || steps > count * 3)
      {
        ++ws.Mismatches;
        return;
      }
      previous = current;
      current = next;
      if (current != stop)
      {
        const int g = current / count, h = current % count;
        path.push_back(crossing(gc[g], gc[h], fineLevel, gv[g], gv[h]));
      }
    }
    path.push_back(b);
    // Any other crossing in the triangle (a second arc or a loop, which a
    // certified coarser side cannot hold but rounding on a degenerate surface
    // can make) has no counterpart on the coarser side: a mismatch too.
    std::size_t crossed = 0;
    for (auto it = links.begin(); it != links.end(); it = links.upper_bound(it->first))
    {
      ++crossed;
    }
    if (crossed != path.size())
    {
      ++ws.Mismatches;
      return;
    }
    // Split (a, b) at the chain's middle point, recursively.
    auto split = [&](auto&& self, int lo, int hi) -> void {
      if (hi - lo < 2)
      {
        return;
      }
      const int mid = (lo + hi) / 2;
      ws.Presplits.push_back({ path[lo], path[hi], path[mid] });
      self(self, lo, mid);
      self(self, mid, hi);
    };
    split(split, 0, static_cast<int>(path.size()) - 1);
  };
  // The face holding output points a and b (both its coordinate 0), if its
  // level is finer than this tetrahedron's.
  auto finerFace = [&](int a, int b) {
    if (!boundary)
    {
      return -1;
    }
    for (int k = 0; k < 4; ++k)
    {
      if (ws.Lambda[a][k] == 0.0 && ws.Lambda[b][k] == 0.0 && boundary->Face[k] > level)
      {
        return k;
      }
    }
    return -1;
  };
  for (std::size_t s = 0; s < lt.Tets.size(); ++s)
  {
    const auto& tv = lt.Tets[s];
    const auto& te = lt.TetEdges[s];
    int pos[4], neg[4], np_ = 0, nn = 0;
    for (int v = 0; v < 4; ++v)
    {
      if (ws.Values[tv[v]].F >= 0.0)
      {
        pos[np_++] = v;
      }
      else
      {
        neg[nn++] = v;
      }
    }
    if (np_ == 0 || nn == 0)
    {
      continue;
    }
    // Direction from the planar (negative) to the linear (positive) corners.
    Vector3 dir = Vector3::Zero();
    for (int k = 0; k < np_; ++k)
    {
      dir += ws.Values[tv[pos[k]]].X / np_;
    }
    for (int k = 0; k < nn; ++k)
    {
      dir -= ws.Values[tv[neg[k]]].X / nn;
    }
    auto edge = [&](int a, int b) { return edgePoint(te[edgeOf[a][b]]); };
    auto emit = [&](int a, int b, int c) {
      if (a == b || b == c || a == c)
      {
        return;
      }
      const Vector3 n = (out.Points[b] - out.Points[a]).cross(out.Points[c] - out.Points[a]);
      if (n.dot(dir) < 0.0)
      {
        std::swap(b, c);
      }
      out.Triangles.push_back({ a, b, c });
    };
    // The edges of a triangle or quad in a finer face get their chains.
    auto chains = [&](const int* q, int n) {
      for (int r = 0; r < n; ++r)
      {
        const int k = finerFace(q[r], q[(r + 1) % n]);
        if (k >= 0)
        {
          chain(q[r], q[(r + 1) % n], k);
        }
      }
    };
    if (np_ == 1 || nn == 1)
    {
      const int lone = np_ == 1 ? pos[0] : neg[0];
      const int* others = np_ == 1 ? neg : pos;
      const int q[3] = { edge(lone, others[0]), edge(lone, others[1]), edge(lone, others[2]) };
      emit(q[0], q[1], q[2]);
      chains(q, 3);
    }
    else
    {
      // Quad p0n0 - p0n1 - p1n1 - p1n0, split along its shorter diagonal.
      const int q0 = edge(pos[0], neg[0]), q1 = edge(pos[0], neg[1]), q2 = edge(pos[1], neg[1]),
                q3 = edge(pos[1], neg[0]);
      if ((out.Points[q0] - out.Points[q2]).squaredNorm() <=
        (out.Points[q1] - out.Points[q3]).squaredNorm())
      {
        emit(q0, q1, q2);
        emit(q0, q2, q3);
      }
      else
      {
        emit(q0, q1, q3);
        emit(q1, q2, q3);
      }
      const int q[4] = { q0, q1, q2, q3 };
      chains(q, 4);
    }
  }
  // A finer face or edge whose lattice changes sign where this tetrahedron's
  // coarser one does not (a second crossing of a lattice edge, a small loop
  // in a lattice triangle: what a certified side cannot hold, but rounding on
  // a degenerate surface can make) has pieces the coarser side lacks: a
  // mismatch. Lattice triangles and edges of one sign are sampled at the
  // finer level (those that change sign are checked by the chains and by
  // the crossings above).
  if (boundary)
  {
    // (a lattice edge is the triangle c0 c1 c0 with j = 0)
    auto uniform = [&](const Coord& c0, const Coord& c1, const Coord& c2, bool triangle,
                     int fineLevel) {
      const int m = 1 << (fineLevel - level);
      const double fine = 1.0 / (1 << fineLevel);
      bool first = true, positive = true;
      for (int j = 0; j <= (triangle ? m : 0); ++j)
      {
        for (int i = 0; i + j <= m; ++i)
        {
          const bool pos = evaluate(gridPoint(c0, c1, c2, m, i, j), fine).F >= 0.0;
          if (first)
          {
            positive = pos;
            first = false;
          }
          else if (pos != positive)
          {
            return false;
          }
        }
      }
      return true;
    };
    auto sameSign = [&](const int* ids, int n) {
      for (int r = 1; r < n; ++r)
      {
        if ((ws.Values[ids[r]].F >= 0.0) != (ws.Values[ids[0]].F >= 0.0))
        {
          return false;
        }
      }
      return true;
    };
    // (a lattice triangle in a face of the tetrahedron belongs to one
    // sub-tetrahedron: each is met once)
    static const int faceOf[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };
    for (const auto& tv : lt.Tets)
    {
      for (const auto& fv : faceOf)
      {
        std::array<int, 3> ids = { tv[fv[0]], tv[fv[1]], tv[fv[2]] };
        for (int k = 0; k < 4; ++k)
        {
          if (boundary->Face[k] <= level || lt.Points[ids[0]][k] != 0 ||
            lt.Points[ids[1]][k] != 0 || lt.Points[ids[2]][k] != 0)
          {
            continue;
          }
          if (!sameSign(ids.data(), 3))
          {
            continue;
          }
          if (!uniform(lt.Points[ids[0]], lt.Points[ids[1]], lt.Points[ids[2]], true,
                boundary->Face[k]))
          {
            ++ws.Mismatches;
          }
        }
      }
    }
    for (const auto& e : lt.Edges)
    {
      const Coord& cu = lt.Points[e[0]];
      const Coord& cv = lt.Points[e[1]];
      const int target = targetLevel(cu, cv, level);
      int zeros = 0;
      for (int k = 0; k < 4; ++k)
      {
        zeros += cu[k] == 0 && cv[k] == 0 ? 1 : 0;
      }
      if (zeros == 2 && target > level && sameSign(e.data(), 2))
      {
        if (!uniform(cu, cv, cu, false, target))
        {
          ++ws.Mismatches;
        }
      }
    }
  }
  const bool refine = refinement.Tolerance > 0.0 && refinement.MaximumDepth > 0;
  if ((refine || !ws.Presplits.empty()) && !out.Triangles.empty())
  {
    const detail::RefinementTetrahedron tet{ p, t, dev, order, gradComponents, edges, edgesInverse,
      invertible };
    RefineInTetrahedron(tet, refinement, out, ws);
  }
}

} // namespace neutral
} // namespace tensorscope

#endif
