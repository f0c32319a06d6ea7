/**
 * @file tsDegenerateCurves.h
 * @brief Degenerate curves of 3D symmetric tensor fields, piecewise linear on
 * tetrahedra (thesis 2.2.2, 6.1.2, 6.2): degenerate points on faces (BB
 * isolation, then Gauss-Newton on Zheng-Pang's constraints), their
 * classification (linear / planar, wedge / trisector, tangent), curve
 * segments through a tetrahedron and transition points. The constraints and
 * the culling are in tsDegenerateConstraints.h.
 *
 * VTK-free; header-only C++17 on Eigen; all on deviators (thesis 2.2.1).
 * Tolerances are relative to each cell's tensors, scaled by a power of two so
 * that their largest deviator entry lies in [1/2, 1).
 */
#ifndef tsDegenerateCurves_h
#define tsDegenerateCurves_h

#include "tsBernstein.h"
#include "tsDegenerateConstraints.h"
#include "tsSymmetricTensor.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace tensorscope
{
namespace degenerate
{

namespace detail
{

/// Tolerance in barycentric coordinates for points on the boundary of a face.
constexpr double BoundaryTolerance = 1e-9;
/// Face points this close to an edge (barycentric) are moved onto it when the
/// edge's own solution is a degenerate point (curves crossing mesh edges).
constexpr double EdgeSnapTolerance = 1e-5;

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

/// The Gauss-Newton step: the least-squares solution of j step = -f. Where j
/// is well conditioned (cond(j) below about 1e6) from the 2x2 normal
/// equations, in closed form; otherwise the minimum-norm solution by Eigen's
/// complete orthogonal decomposition (rank-revealing, so that a rank-deficient
/// j gives a finite step).
inline Eigen::Vector2d LeastSquaresStep(const Eigen::Matrix<double, 7, 2>& j, const Vector7& f)
{
  const double a = j.col(0).squaredNorm(), b = j.col(0).dot(j.col(1)), c = j.col(1).squaredNorm();
  const double det = a * c - b * b;
  const double trace = a + c;
  if (det > 1e-12 * trace * trace)
  {
    const double g0 = -j.col(0).dot(f), g1 = -j.col(1).dot(f);
    return Eigen::Vector2d((c * g0 - b * g1) / det, (a * g1 - b * g0) / det);
  }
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
 * when the residual does not vanish (1e-6 relative: lenient, as the face's
 * point was within 1e-9 of the edge).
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
  if (!std::isfinite(s))
  {
    return false;
  }
  const Matrix3 at = a0 + s * e;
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

/**
 * The seven constraints on the face a(b) = a0 + b1 e1 + b2 e2 as cubics in
 * the power basis of (b1, b2): column m of P holds the coefficients of the
 * monomial m in 1, b1, b2, b1^2, b1 b2, b2^2, b1^3, b1^2 b2, b1 b2^2, b2^3,
 * expanded from the blossom F (f(x) = F(x, x, x)). Evaluating the values and
 * the 7x2 Jacobian costs three 7x10 products, a fraction of the blossom at
 * every Newton step.
 */
struct FaceCubic
{
  Eigen::Matrix<double, 7, 10> P;

  FaceCubic(const Matrix3& a0, const Matrix3& e1, const Matrix3& e2)
  {
    const Tensor6 x0 = DeviatorComponents(a0), x1 = DeviatorComponents(e1),
                  x2 = DeviatorComponents(e2);
    const Gradient67 g00 = PolarGradient(x0, x0), g11 = PolarGradient(x1, x1),
                     g22 = PolarGradient(x2, x2), g12 = PolarGradient(x1, x2);
    auto f = [](const Tensor6& x, const Gradient67& g) { return Vector7(g.transpose() * x); };
    this->P.col(0) = f(x0, g00);
    this->P.col(1) = 3.0 * f(x1, g00);
    this->P.col(2) = 3.0 * f(x2, g00);
    this->P.col(3) = 3.0 * f(x0, g11);
    this->P.col(4) = 6.0 * f(x0, g12);
    this->P.col(5) = 3.0 * f(x0, g22);
    this->P.col(6) = f(x1, g11);
    this->P.col(7) = 3.0 * f(x2, g11);
    this->P.col(8) = 3.0 * f(x1, g22);
    this->P.col(9) = f(x2, g22);
  }

  /// Values @p f and Jacobian @p j (columns: d/db1, d/db2) at @p b.
  void Evaluate(const Eigen::Vector2d& b, Vector7& f, Eigen::Matrix<double, 7, 2>& j) const
  {
    const double u = b[0], v = b[1];
    Eigen::Matrix<double, 10, 3> m;
    m.col(0) << 1.0, u, v, u * u, u * v, v * v, u * u * u, u * u * v, u * v * v, v * v * v;
    m.col(1) << 0.0, 1.0, 0.0, 2.0 * u, v, 0.0, 3.0 * u * u, 2.0 * u * v, v * v, 0.0;
    m.col(2) << 0.0, 0.0, 1.0, 0.0, u, 2.0 * v, 0.0, u * u, 2.0 * u * v, 3.0 * v * v;
    const Eigen::Matrix<double, 7, 3> r = this->P.lazyProduct(m);
    f = r.col(0);
    j = r.rightCols<2>();
  }
};

/// Gauss-Newton for the constraints (@p cubic) in the barycentric unknowns
/// (b1, b2) of a face. Returns the final (b1, b2). Gives up early (the
/// result then fails the convergence test) when the iterate leaves the
/// triangle by more than half its size, or when the residual has not halved
/// in 8 iterations (a local minimum of ||f||, not a root; near a root, even a
/// double one where the curve touches the face, it at least halves).
inline Eigen::Vector2d FaceNewton(const FaceCubic& cubic, Eigen::Vector2d b)
{
  double reference = std::numeric_limits<double>::infinity();
  int sinceHalved = 0;
  Vector7 f;
  Eigen::Matrix<double, 7, 2> j;
  for (int it = 0; it < 60; ++it)
  {
    cubic.Evaluate(b, f, j);
    const double residual = f.norm();
    if (residual <= 0.5 * reference)
    {
      reference = residual;
      sinceHalved = 0;
    }
    else if (++sinceHalved >= 8)
    {
      break;
    }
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
    if (!(len > 1e-14) || std::min({ b[0], b[1], 1.0 - b[0] - b[1] }) < -0.5)
    {
      break;
    }
  }
  return b;
}

/// Further subdivision levels below maxLevel for leaves whose initial guess
/// does not converge (DegeneratePointsOnTriangle).
constexpr int ExtraFaceLevels = 3;

/// The face solver of DegeneratePointsOnTriangle.
class FaceSolver
{
public:
  using BB = bernstein::CubicTriangle;
  using Tensors = Eigen::Matrix<double, 6, 3>;

  explicit FaceSolver(const Matrix3 t[3])
    : T(t)
  {
  }

  void Run(int maxLevel)
  {
    if (!NormalizedDeviators<3>(this->T, this->A) || CulledByBound<3>(this->A))
    {
      return;
    }
    const Coefficients<3> c = ConstraintCoefficients<3>(this->A);
    if (CulledBySigns<3>(c))
    {
      return;
    }
    this->A0 = FromComponents(this->A.col(0));
    this->E1 = FromComponents(this->A.col(1)) - this->A0;
    this->E2 = FromComponents(this->A.col(2)) - this->A0;
    this->Cubic = FaceCubic(this->A0, this->E1, this->E2);
    this->Deepest = maxLevel + ExtraFaceLevels;
    auto leaf = [&](const Tensors& a, const Coefficients<3>& cc, const BB::Vertices& region) {
      this->Solve(a, cc, region, maxLevel, false);
      return false;
    };
    Subdivide<3>(this->A, c, BB::Vertices::Identity(), 0, maxLevel, leaf, nullptr);
  }

  std::vector<Vector3> Points; ///< barycentric, unsorted

private:
  /// Newton from the centre of the leaf (skipped when the leaf holds a point
  /// found already). Where it does not converge to a point of the triangle,
  /// the leaf's surviving children are tried, down to Deepest. Where it
  /// converges to a point outside the leaf, the leaf may still hold another
  /// one (two piercings close together): its children are tried once more
  /// (@p secondary), without going deeper when they converge.
  void Solve(const Tensors& a, const Coefficients<3>& c, const BB::Vertices& region, int level, bool secondary)
  {
    const BB::Vertices inverse = region.inverse();
    for (const Vector3& b : this->Points)
    {
      // Barycentric coordinates of b in the leaf.
      if ((inverse * b).minCoeff() >= -1e-9)
      {
        return;
      }
    }
    Vector3 found;
    const bool converged = this->TryFrom(region.rowwise().mean(), found);
    if (level >= this->Deepest)
    {
      return;
    }
    if (converged)
    {
      if (secondary || (inverse * found).minCoeff() >= -1e-9)
      {
        return;
      }
      secondary = true;
    }
    for (int child = 0; child < BB::NumberOfChildren; ++child)
    {
      const BB::Vertices& q = BB::ChildVertices(child);
      const Tensors ac = a * q;
      if (CulledByBound<3>(ac))
      {
        continue;
      }
      Coefficients<3> cc;
      if (!ChildCulledBySigns<3>(BB::ChildMatrix(child), c, cc))
      {
        this->Solve(ac, cc, region * q, level + 1, secondary);
      }
    }
  }

  /// Gauss-Newton from the barycentric point @p start; true when it converges
  /// to a point of the triangle (@p found; recorded unless a duplicate).
  bool TryFrom(const Vector3& start, Vector3& found)
  {
    const double tol = BoundaryTolerance;
    const Eigen::Vector2d s = FaceNewton(*this->Cubic, start.tail<2>());
    Vector3 b(1.0 - s[0] - s[1], s[0], s[1]);
    const Matrix3 at = this->A0 + s[0] * this->E1 + s[1] * this->E2;
    if (!b.allFinite() || b.minCoeff() < -tol || !Converged(Constraints(at), at))
    {
      return false;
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
      if (!SolveOnEdge(this->T[i], this->T[j], b[j] / (b[i] + b[j]), wi, wj) || wi < -tol || wj < -tol)
      {
        return false;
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
    else if (b.minCoeff() <= EdgeSnapTolerance)
    {
      // Within Newton's accuracy of an edge: if the curve crosses the edge
      // itself (the edge's own 1D solution, near this one, satisfies the
      // strict test), take that point, which every face around the edge
      // finds identically; otherwise keep the face point.
      Eigen::Index z = 0;
      b.minCoeff(&z);
      const int zi = static_cast<int>(z), i = (zi + 1) % 3, j = (zi + 2) % 3;
      const double s = b[j] / (b[i] + b[j]);
      double wi = 0.0, wj = 0.0;
      if (SolveOnEdge(this->T[i], this->T[j], s, wi, wj) && wi > tol && wj > tol &&
        std::abs(wj - s) <= 100.0 * EdgeSnapTolerance)
      {
        Vector3 e = Vector3::Zero();
        e[i] = wi;
        e[j] = wj;
        const Matrix3 ae = this->A0 + e[1] * this->E1 + e[2] * this->E2;
        if (Converged(Constraints(ae), ae))
        {
          b = e;
        }
      }
    }
    found = b;
    if (std::none_of(this->Points.begin(), this->Points.end(),
          [&](const Vector3& o) { return (o - b).cwiseAbs().maxCoeff() < 1e-7; }))
    {
      this->Points.push_back(b);
    }
    return true;
  }

  const Matrix3* T;
  Tensors A;
  Matrix3 A0, E1, E2;
  std::optional<FaceCubic> Cubic;
  int Deepest = 0;
};

} // namespace detail

/**
 * Degenerate points on the triangle with vertex tensors @p t (where the curves
 * pierce a face). BB subdivision of the triangle (as TriangleMayBeDegenerate,
 * down to @p maxLevel, clamped to [0, MaximumSubdivisionLevel]) gives initial
 * guesses, the centroids of the surviving leaves; from each, Gauss-Newton on
 * the 7 constraints in the 2 barycentric unknowns (Zheng and Pang's method;
 * least-squares steps by Eigen's complete orthogonal decomposition). A leaf
 * that holds a point found already is skipped; a leaf whose guess does not
 * converge to a point of the triangle is subdivided further (up to
 * detail::ExtraFaceLevels more levels) and its surviving children tried (a
 * guess may fall into a local minimum of ||f|| when the leaf is large). A
 * converged point (||f|| <= 1e-8 ||A||^3 + 1e-13, scaled) is kept when inside
 * the triangle up to 1e-9 in the barycentrics. Points within 1e-9 of an edge
 * are put on the edge and solved there in 1D (detail::SolveOnEdge), points
 * within 1e-9 of two edges are put on the vertex, so that points on edges and
 * vertices depend only on those tensors and come out the same from every face
 * sharing them. Points within 1e-5 of an edge are moved onto it when the
 * edge's own 1D solution nearby passes the strict test (a curve crossing the
 * edge: Newton on the face may stop 1e-7 beside it, differently per face).
 * Duplicates (1e-7 apart in the barycentrics) are merged; two
 * piercings closer than a leaf whose guess converges to one of them are
 * reported as one. Returns barycentric coordinates (b0, b1, b2), sum 1, sorted
 * lexicographically. A triangle whose deviators all vanish (isotropic) gives
 * nothing.
 */
inline std::vector<Vector3> DegeneratePointsOnTriangle(const Matrix3 t[3], int maxLevel)
{
  detail::FaceSolver solver(t);
  solver.Run(std::clamp(maxLevel, 0, MaximumSubdivisionLevel));
  std::vector<Vector3> out = std::move(solver.Points);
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
  // J P = Q R (Eigen's column-pivoting Householder QR): the right singular
  // vectors of J are P times those of the 3x3 R (Eigen's Jacobi SVD).
  const Eigen::ColPivHouseholderQR<Eigen::Matrix<double, 7, 3>> qr(SpatialJacobian(a, g));
  const Matrix3 r = qr.matrixQR().topRows<3>().triangularView<Eigen::Upper>();
  const Eigen::JacobiSVD<Matrix3> svd(r, Eigen::ComputeFullV);
  Vector3 tangent = qr.colsPermutation() * Vector3(svd.matrixV().col(2));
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
  for (int it = 0; it < 30; ++it)
  {
    const Matrix3 a = field.At(x0 + uv[0] * e1 + uv[1] * e2);
    Eigen::Vector2d step = LeastSquaresStep(ConstraintsJacobian(a, d1, d2), Constraints(a));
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
 * tangent) through the tetrahedron: predictor step (at most 1/8 of the
 * tetrahedron's size), Gauss-Newton correction in the plane normal to the
 * tangent, step halving where the correction fails or exceeds a tenth of the
 * step or the tangent turns by more than 20 degrees. Returns true with the
 * exit point (the curve point where it leaves the tetrahedron, by bisection
 * of the last step's length to 1e-6 of the size) in @p exit.
 */
inline bool TraceThroughTetrahedron(const AffineField& field, const Barycentric& bary,
  const Matrix3 g[3], double size, const Vector3& start, Vector3 direction, Vector3& exit)
{
  const double hMax = size / 8.0;
  const double cosMax = std::cos(20.0 * 3.14159265358979323846 / 180.0);
  double h = size / 64.0;
  Vector3 x = start;
  // One step of length s from x: predictor along the tangent, Gauss-Newton
  // correction in the plane normal to it. Fails when the correction fails or
  // moves far (towards another branch?) or the tangent turns too much.
  auto advance = [&](double s, Vector3& xn, Vector3& tn) {
    const Vector3 xp = x + s * direction;
    if (!ProjectOntoCurve(field, xp, direction, s, xn) || (xn - xp).norm() > 0.1 * s)
    {
      return false;
    }
    tn = CurveTangent(field.At(xn), g);
    if (tn.dot(direction) < 0.0)
    {
      tn = -tn;
    }
    return tn.dot(direction) >= cosMax;
  };
  for (int step = 0; step < 4000; ++step)
  {
    Vector3 xn, tn;
    if (!advance(h, xn, tn))
    {
      h *= 0.5;
      if (h < 1e-7 * size)
      {
        return false;
      }
      continue;
    }
    if (bary(xn).minCoeff() < 0.0)
    {
      // The curve leaves within this step: bisect the step length for the
      // point where it crosses the boundary.
      double lo = 0.0, hi = h;
      exit = xn;
      for (int it = 0; it < 60 && hi - lo > 1e-6 * size; ++it)
      {
        const double mid = 0.5 * (lo + hi);
        Vector3 xm, tm;
        if (!advance(mid, xm, tm))
        {
          break;
        }
        if (bary(xm).minCoeff() >= 0.0)
        {
          lo = mid;
        }
        else
        {
          hi = mid;
          exit = xm;
        }
      }
      return true;
    }
    x = xn;
    direction = tn;
    h = std::min(hMax, 2.0 * h);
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
 * nearest to the exit, provided that lies within 1e-3 of the tetrahedron's
 * longest edge (a farther one means a face point is missing or the trace
 * went astray). When a pair has been found and the two points left have not
 * been tried yet, they are joined without tracing (the curve's other
 * passage). No point is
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
  int left = n; // points not joined yet
  for (int i = 0; i < n; ++i)
  {
    if (joined[i])
    {
      continue;
    }
    if (left == 2 && !pairs.empty())
    {
      // The last two (the curve's other passage through the tetrahedron),
      // unless the other one was tried already (then it is a curve end).
      const int j = static_cast<int>(std::find(joined.begin() + i + 1, joined.end(), 0) - joined.begin());
      if (j < n)
      {
        pairs.emplace_back(i, j);
        break;
      }
    }
    {
      // Not on a curve (up to a loose tolerance): nothing to trace from.
      const Matrix3 a = field.At(points[i]);
      const double m = a.norm();
      if (!(Constraints(a).norm() <= 1e-6 * m * m * m + 1e-12))
      {
        continue;
      }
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
      double best = 1e-3 * size;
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
      left -= 2;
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
 * to b - a (kept when within half the segment's length of it), Delta is
 * evaluated there, and its sign change is located by the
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
    // The projection is kept only when it stays near the segment (where the
    // field is poorly conditioned Gauss-Newton can wander off, even out of
    // the domain).
    const Vector3 x0 = a + s * d;
    if (!detail::ProjectOntoCurve(field, x0, d, length, x) || !((x - x0).norm() <= 0.5 * length))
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
