/**
 * @file tsNRoSySeparatrices.h
 * @brief Separatrices of N-RoSy singularities (thesis 3.2.2): directions
 * from the linearization DS = [a b; c d] of the representation field
 * (eq. 3.10; the incoming ones of odd N from eq. 3.13), and their tracing
 * from a point close to the singularity. VTK-free, header-only.
 *
 * With z = e^{i theta} and DS v = A z + B conj(z) (A = ((a+d) + i(c-b))/2,
 * B = ((a-d) + i(c+b))/2), eq. 3.10, Im(e^{iN theta} conj(DS v)) = 0,
 * becomes conj(B) u^{N+1} + conj(A) u^N - A u - B = 0 with u = z^2: the
 * (N+1)-degree polynomial of the thesis, whose roots on the unit circle give
 * the separatrix lines. A ray theta is outgoing when N theta = arg(DS v)
 * (eq. 3.9) and incoming when N theta = arg(DS v) + pi (eq. 3.13). For even
 * N only the outgoing rays are trajectories (separatrices have no
 * direction); for odd N both kinds are kept.
 */
#ifndef tsNRoSySeparatrices_h
#define tsNRoSySeparatrices_h

#include "tsNRoSySingularities.h"
#include "tsNRoSyStreamlines.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

namespace tensorscope
{

struct RoSySeparatrixDirection
{
  double Angle = 0.0; ///< in the frame of the linearization
  bool Incoming = false;
};

/// Separatrix directions of the linear representation field w = DS x of an
/// N-RoSy (eq. 3.10 / 3.13), sorted by angle in [0, 2pi). Empty when DS is
/// singular-valued zero or degenerate so that every direction qualifies.
inline std::vector<RoSySeparatrixDirection> SeparatrixDirections(const Eigen::Matrix2d& ds, int n)
{
  using C = std::complex<double>;
  const double a = ds(0, 0), b = ds(0, 1), c = ds(1, 0), d = ds(1, 1);
  const C A(0.5 * (a + d), 0.5 * (c - b));
  const C B(0.5 * (a - d), 0.5 * (c + b));
  // Coefficients, highest degree first: u^{N+1}, u^N, ..., u^0.
  std::vector<C> coeff(n + 2, C(0.0, 0.0));
  coeff[0] = std::conj(B);
  coeff[1] += std::conj(A);
  coeff[n] += -A;
  coeff[n + 1] += -B;
  // Strip vanishing leading coefficients (roots at infinity are not on the
  // unit circle; by the symmetry u -> 1/conj(u) neither are the matching
  // zero roots, stripped below).
  const double scale = std::max(std::abs(A), std::abs(B));
  if (!(scale > 0.0))
  {
    return {};
  }
  size_t lead = 0;
  while (lead < coeff.size() && std::abs(coeff[lead]) <= 1e-14 * scale)
    ++lead;
  size_t tail = coeff.size();
  while (tail > lead && std::abs(coeff[tail - 1]) <= 1e-14 * scale)
    --tail;
  std::vector<C> p(coeff.begin() + lead, coeff.begin() + tail);
  std::vector<C> roots;
  const int degree = static_cast<int>(p.size()) - 1;
  if (degree >= 1)
  {
    // Companion matrix of the monic polynomial.
    Eigen::MatrixXcd companion = Eigen::MatrixXcd::Zero(degree, degree);
    for (int i = 0; i < degree; ++i)
    {
      companion(0, i) = -p[i + 1] / p[0];
      if (i + 1 < degree)
        companion(i + 1, i) = 1.0;
    }
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> solver(companion, false);
    for (int i = 0; i < degree; ++i)
      roots.push_back(solver.eigenvalues()[i]);
  }
  // f(theta) = Im(e^{iN theta} conj(DS v)), refined by Newton's method.
  auto f = [&](double th, double& df) {
    const C z = std::polar(1.0, th);
    const C dv = A * z + B * std::conj(z);
    const C ddv = C(0, 1) * (A * z - B * std::conj(z));
    const C e = std::polar(1.0, n * th);
    const C g = e * std::conj(dv);
    const C dg = C(0, n) * e * std::conj(dv) + e * std::conj(ddv);
    df = dg.imag();
    return g.imag();
  };
  std::vector<double> lines;
  for (const C& u : roots)
  {
    if (std::abs(std::abs(u) - 1.0) > 1e-3)
      continue;
    double th = 0.5 * std::arg(u);
    for (int it = 0; it < 8; ++it)
    {
      double df = 0.0;
      const double v = f(th, df);
      if (!(std::abs(df) > 1e-300))
        break;
      const double step = v / df;
      th -= step;
      if (std::abs(step) < 1e-15)
        break;
    }
    th = std::fmod(th, RoSyPi);
    if (th < 0)
      th += RoSyPi;
    bool dup = false;
    for (double l : lines)
    {
      const double diff = std::abs(WrapAngle(2.0 * (l - th)));
      if (diff < 1e-7)
        dup = true;
    }
    if (!dup)
      lines.push_back(th);
  }
  std::vector<RoSySeparatrixDirection> out;
  for (double line : lines)
  {
    for (int r = 0; r < 2; ++r)
    {
      const double th = line + r * RoSyPi;
      const C z = std::polar(1.0, th);
      const C dv = A * z + B * std::conj(z);
      const double g = WrapAngle(std::arg(dv) - n * th);
      const bool incoming = std::abs(g) > 0.5 * RoSyPi;
      if (incoming && n % 2 == 0)
        continue;
      out.push_back({ th, incoming });
    }
  }
  std::sort(out.begin(), out.end(),
    [](const RoSySeparatrixDirection& x, const RoSySeparatrixDirection& y) { return x.Angle < y.Angle; });
  return out;
}

/// A traced separatrix.
struct RoSySeparatrix
{
  int Singularity = -1;
  bool Incoming = false;
  double Angle = 0.0; ///< in the singularity's face frame
  Eigen::Vector3d Direction = Eigen::Vector3d::Zero(); ///< unit, 3D
  RoSyStreamline Line;
};

/**
 * Traces the separatrices of @p singularities: from the singularity's
 * position moved by @p offset (a length) along each direction, following
 * the field (outgoing) or its negative (incoming). The first point of each
 * curve is the singularity itself.
 */
inline std::vector<RoSySeparatrix> TraceSeparatrices(const TriangleMesh& mesh, const RoSyConnection& frames,
  const RoSyField& field, const std::vector<RoSySingularity>& singularities, double offset,
  const RoSyStreamlineOptions& options, int begin = 0, int end = -1)
{
  RoSyTracer tracer(mesh, frames, field);
  std::vector<RoSySeparatrix> out;
  if (end < 0)
    end = static_cast<int>(singularities.size());
  for (int i = begin; i < end; ++i)
  {
    const RoSySingularity& s = singularities[i];
    for (const RoSySeparatrixDirection& dir : SeparatrixDirections(s.Jacobian, field.N))
    {
      const Eigen::Vector3d v = std::cos(dir.Angle) * s.F1 + std::sin(dir.Angle) * s.F2;
      int t = s.Triangle;
      Eigen::Vector3d p = s.Position, d = v;
      RoSySeparatrix sep;
      sep.Singularity = i;
      sep.Incoming = dir.Incoming;
      sep.Angle = dir.Angle;
      sep.Direction = v;
      if (tracer.Walk(t, p, d, offset))
      {
        sep.Line = tracer.Trace(t, p, d, dir.Incoming ? -1.0 : 1.0, options);
      }
      else
      {
        sep.Line.Points = { p };
        sep.Line.Triangles = { t };
        sep.Line.Termination = RoSyTermination::Boundary;
      }
      sep.Line.Points.insert(sep.Line.Points.begin(), s.Position);
      sep.Line.Triangles.insert(sep.Line.Triangles.begin(), s.Triangle);
      sep.Line.Length += offset;
      out.push_back(std::move(sep));
    }
  }
  return out;
}

} // namespace tensorscope

#endif
