/**
 * @file tsSullivanVortex.h
 * @brief Sullivan's two-cell vortex, an exact solution of the incompressible
 * Navier-Stokes equations (R. D. Sullivan, J. Aero/Space Sci. 26, 1959;
 * thesis 6.4.1, Fig. 6.1 and 6.7).
 *
 * In cylindrical coordinates (r, theta, z) around the vortex axis, with
 * eta = alpha r^2 / (2 nu):
 *
 *   v_r     = -alpha r + (2 nu / r) f(eta),      f(eta) = 3 (1 - exp(-eta))
 *   v_z     = 2 alpha z (1 - f'(eta)),           f'(eta) = 3 exp(-eta)
 *   v_theta = Gamma / (2 pi r) g(eta) / g(inf)
 *   g(eta)  = int_0^eta exp(-t + 3 int_0^t (1 - exp(-s))/s ds) dt
 *
 * alpha is the axial strain rate, nu the kinematic viscosity and Gamma the
 * circulation at infinity. Near the axis (eta < ln 3) the flow goes outward and
 * down, far away inward and up. The field is divergence-free.
 *
 * g is tabulated once on [0, 64] (beyond, g equals g(inf) to double precision)
 * with 12-point Gauss-Legendre quadrature per interval of the integrand
 * h = g', and evaluated by quintic Hermite interpolation from g, g' and g''.
 */
#ifndef tsSullivanVortex_h
#define tsSullivanVortex_h

#include <array>
#include <cmath>
#include <vector>

namespace tensorscope
{

namespace sullivan
{

/// Ein(t) = int_0^t (1 - exp(-s))/s ds (the entire exponential integral).
inline double Ein(double t)
{
  if (t <= 0.0)
  {
    return 0.0;
  }
  if (t < 4.0)
  {
    // Ein(t) = sum_{k>=1} (-1)^(k+1) t^k / (k k!)
    double term = t; // (-1)^(k+1) t^k / k!
    double sum = 0.0;
    for (int k = 1; k < 80; ++k)
    {
      const double add = term / k;
      sum += add;
      if (std::abs(add) < 1e-17 * std::abs(sum))
      {
        break;
      }
      term *= -t / (k + 1);
    }
    return sum;
  }
  // Ein(t) = gamma + ln t + E1(t); E1 by its continued fraction (modified
  // Lentz), which converges quickly for t >= 1.
  const double eulerGamma = 0.57721566490153286061;
  const double tiny = 1e-300;
  double bb = t + 1.0;
  double c = 1.0 / tiny;
  double d = 1.0 / bb;
  double h = d;
  for (int i = 1; i < 200; ++i)
  {
    const double an = -double(i) * double(i);
    bb += 2.0;
    d = 1.0 / (an * d + bb);
    c = bb + an / c;
    const double del = c * d;
    h *= del;
    if (std::abs(del - 1.0) < 1e-16)
    {
      break;
    }
  }
  const double e1 = h * std::exp(-t);
  return eulerGamma + std::log(t) + e1;
}

/// The integrand h(t) = g'(t) = exp(-t + 3 Ein(t)).
inline double GPrime(double t)
{
  return std::exp(-t + 3.0 * Ein(t));
}

/// g''(t) = h(t) (-1 + 3 (1 - exp(-t)) / t), with the limit 2 at t = 0.
inline double GSecond(double t)
{
  const double q = t > 1e-8 ? -std::expm1(-t) / t : 1.0 - 0.5 * t;
  return GPrime(t) * (-1.0 + 3.0 * q);
}

/// 12-point Gauss-Legendre quadrature of g' over [lo, hi].
inline double IntegrateGPrime(double lo, double hi)
{
  static const std::array<double, 6> x = { 0.1252334085114689154724414, 0.3678314989981801937526915,
    0.5873179542866174472967024, 0.7699026741943046870368938, 0.9041172563704748566784659,
    0.9815606342467192506905491 };
  static const std::array<double, 6> w = { 0.2491470458134027850005624, 0.2334925365383548087608499,
    0.2031674267230659217490645, 0.1600783285433462263346525, 0.1069393259953184309602547,
    0.0471753363865118271946160 };
  const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  double sum = 0.0;
  for (int i = 0; i < 6; ++i)
  {
    sum += w[i] * (GPrime(mid - half * x[i]) + GPrime(mid + half * x[i]));
  }
  return half * sum;
}

/// Tabulated g(eta) (see the file comment).
class GTable
{
public:
  static const GTable& Instance()
  {
    static const GTable table;
    return table;
  }

  double Evaluate(double eta) const
  {
    if (eta <= 0.0)
    {
      return 0.0;
    }
    if (eta >= EtaMax)
    {
      return this->G.back();
    }
    const double u = eta / Step;
    std::size_t k = static_cast<std::size_t>(u);
    if (k >= this->G.size() - 1)
    {
      k = this->G.size() - 2;
    }
    const double s = u - double(k);
    // Quintic Hermite basis on [0, 1].
    const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
    // (h00 = 1 - h01 is folded into the increment form below.)
    const double h10 = s - 6 * s3 + 8 * s4 - 3 * s5;
    const double h20 = 0.5 * (s2 - 3 * s3 + 3 * s4 - s5);
    const double h01 = 10 * s3 - 15 * s4 + 6 * s5;
    const double h11 = -4 * s3 + 7 * s4 - 3 * s5;
    const double h21 = 0.5 * (s3 - 2 * s4 + s5);
    const double dt = Step;
    // Written as G[k] plus an increment (h00 + h01 = 1): far out, where the
    // increments fall below the rounding of g, this keeps g monotone.
    return this->G[k] +
      (h01 * (this->G[k + 1] - this->G[k]) + h10 * dt * this->D1[k] + h20 * dt * dt * this->D2[k] +
        h11 * dt * this->D1[k + 1] + h21 * dt * dt * this->D2[k + 1]);
  }

  /// g(infinity).
  double Infinity() const { return this->G.back(); }

  static constexpr double EtaMax = 64.0;
  static constexpr double Step = 1.0 / 32.0;

private:
  GTable()
  {
    const std::size_t n = static_cast<std::size_t>(EtaMax / Step) + 1;
    this->G.resize(n);
    this->D1.resize(n);
    this->D2.resize(n);
    double g = 0.0;
    for (std::size_t k = 0; k < n; ++k)
    {
      const double t = double(k) * Step;
      if (k > 0)
      {
        g += IntegrateGPrime(t - Step, t);
      }
      this->G[k] = g;
      this->D1[k] = GPrime(t);
      this->D2[k] = GSecond(t);
    }
  }
  std::vector<double> G, D1, D2;
};

} // namespace sullivan

/// One Sullivan vortex with its axis parallel to z through (CenterX, CenterY).
struct SullivanVortex
{
  double Alpha = 1.0;       ///< axial strain rate
  double Viscosity = 1.0;   ///< kinematic viscosity nu
  double Circulation = 1.0; ///< Gamma, circulation at infinity
  double CenterX = 0.0;
  double CenterY = 0.0;

  /// Velocity at (x, y, z).
  void Evaluate(const double p[3], double v[3]) const
  {
    const double dx = p[0] - this->CenterX, dy = p[1] - this->CenterY;
    const double r = std::sqrt(dx * dx + dy * dy);
    const double eta = this->Alpha * r * r / (2.0 * this->Viscosity);
    const double pi = 3.14159265358979323846;
    double vr = 0.0, vt = 0.0;
    if (r > 0.0)
    {
      const auto& g = sullivan::GTable::Instance();
      vr = -this->Alpha * r + 6.0 * this->Viscosity * (-std::expm1(-eta)) / r;
      vt = this->Circulation / (2.0 * pi * r) * g.Evaluate(eta) / g.Infinity();
    }
    const double cx = r > 0.0 ? dx / r : 0.0, cy = r > 0.0 ? dy / r : 0.0;
    v[0] = vr * cx - vt * cy;
    v[1] = vr * cy + vt * cx;
    v[2] = 2.0 * this->Alpha * p[2] * (1.0 - 3.0 * std::exp(-eta));
  }
};

} // namespace tensorscope

#endif
