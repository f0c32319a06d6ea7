// Unit tests of tsSullivanVortex.h and tsAnalyticFlows.h. Reference values
// come from the tests' own computations: exact rational series for Ein,
// Gauss-Legendre quadrature (nodes computed here) for Ein and g, the
// closed-form velocity fields written out again, finite differences, and
// single-precision values of Crawfis' gen_tornado formula computed outside
// this repository.
#include "tsAnalyticFlows.h"
#include "tsSullivanVortex.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

namespace ts = tensorscope;
using ts::Matrix3;
using ts::Vector3;

namespace
{

const double Pi = 3.14159265358979323846;

/// n-point Gauss-Legendre rule on [-1, 1], nodes by Newton's method on P_n.
class GaussLegendre
{
public:
  explicit GaussLegendre(int n)
    : X(n)
    , W(n)
  {
    for (int i = 0; i < (n + 1) / 2; ++i)
    {
      double z = std::cos(Pi * (i + 0.75) / (n + 0.5));
      double dp = 0.0;
      for (int iteration = 0; iteration < 100; ++iteration)
      {
        double p1 = 1.0, p2 = 0.0;
        for (int j = 1; j <= n; ++j)
        {
          const double p3 = p2;
          p2 = p1;
          p1 = ((2.0 * j - 1.0) * z * p2 - (j - 1.0) * p3) / j;
        }
        dp = n * (z * p1 - p2) / (z * z - 1.0);
        const double previous = z;
        z = previous - p1 / dp;
        if (std::abs(z - previous) < 1e-16)
        {
          break;
        }
      }
      this->X[i] = -z;
      this->X[n - 1 - i] = z;
      this->W[i] = this->W[n - 1 - i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }

  template <typename F>
  double Integrate(const F& f, double lo, double hi) const
  {
    const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    double sum = 0.0;
    for (std::size_t i = 0; i < this->X.size(); ++i)
    {
      sum += this->W[i] * f(mid + half * this->X[i]);
    }
    return half * sum;
  }

  std::vector<double> X, W;
};

const GaussLegendre& GL20()
{
  static const GaussLegendre rule(20);
  return rule;
}

/// (1 - exp(-s)) / s, the integrand of Ein.
double EinIntegrand(double s)
{
  return -std::expm1(-s) / s;
}

/// Ein(t) by composite 20-point Gauss-Legendre on panels of width <= 1/4.
double EinQuadrature(double t)
{
  if (t <= 0.0)
  {
    return 0.0;
  }
  const int m = std::max(1, int(std::ceil(t / 0.25)));
  double sum = 0.0;
  for (int k = 0; k < m; ++k)
  {
    sum += GL20().Integrate(EinIntegrand, t * k / m, t * (k + 1) / m);
  }
  return sum;
}

/**
 * g(eta) = int_0^eta exp(-t + 3 Ein(t)) dt, advanced panel by panel (width
 * <= 1/4) with 20-point Gauss-Legendre; Ein at each node is Ein at the panel
 * start plus its own 20-point rule. Independent of sullivan::Ein/GPrime.
 */
class GReference
{
public:
  double At(double eta)
  {
    if (eta < this->T)
    {
      this->T = this->Ein = this->G = 0.0;
    }
    while (this->T < eta)
    {
      const double lo = this->T, hi = std::min(eta, lo + 0.25);
      const double e0 = this->Ein;
      this->G += GL20().Integrate(
        [lo, e0](double t) { return std::exp(-t + 3.0 * (e0 + GL20().Integrate(EinIntegrand, lo, t))); }, lo, hi);
      this->Ein += GL20().Integrate(EinIntegrand, lo, hi);
      this->T = hi;
    }
    return this->G;
  }

private:
  double T = 0.0, Ein = 0.0, G = 0.0;
};

double GInfinityReference()
{
  static const double value = GReference().At(90.0); // integrand < 1e-31 beyond
  return value;
}

/// Sullivan's velocity written out again (header's doc comment, Sullivan 1959).
void SullivanReference(const ts::SullivanVortex& s, const double p[3], double gOfEta, double v[3])
{
  const double dx = p[0] - s.CenterX, dy = p[1] - s.CenterY;
  const double r = std::hypot(dx, dy);
  const double eta = s.Alpha * r * r / (2.0 * s.Viscosity);
  const double vr = -s.Alpha * r + 2.0 * s.Viscosity / r * 3.0 * (1.0 - std::exp(-eta));
  const double vt = s.Circulation / (2.0 * Pi * r) * gOfEta / GInfinityReference();
  const double vz = 2.0 * s.Alpha * p[2] * (1.0 - 3.0 * std::exp(-eta));
  v[0] = vr * dx / r - vt * dy / r;
  v[1] = vr * dy / r + vt * dx / r;
  v[2] = vz;
}

template <typename Field>
Vector3 Velocity(const Field& f, const Vector3& p)
{
  double v[3];
  f.Evaluate(p.data(), v);
  return Vector3(v[0], v[1], v[2]);
}

/// Central-difference velocity gradient G(i, j) = d u_i / d x_j.
template <typename Field>
Matrix3 FiniteDifferenceGradient(const Field& f, const Vector3& p, double h)
{
  Matrix3 g;
  for (int j = 0; j < 3; ++j)
  {
    Vector3 a = p, b = p;
    a[j] += h;
    b[j] -= h;
    g.col(j) = (Velocity(f, a) - Velocity(f, b)) / (2.0 * h);
  }
  return g;
}

template <typename Field>
double FiniteDifferenceDivergence(const Field& f, const Vector3& p, double h)
{
  return FiniteDifferenceGradient(f, p, h).trace();
}

} // namespace

// ---------------------------------------------------------------------------
// Sullivan vortex

TEST(SullivanVortex, EinKnownValues)
{
  // Ein(t) = sum_{k>=1} (-1)^(k+1) t^k / (k k!), summed in exact rational
  // arithmetic (Python fractions) and rounded to 17 digits.
  struct Known
  {
    double T, Value;
  };
  const Known known[] = {
    { 1e-6, 9.9999975000005555554e-7 },
    { 0.1, 0.097554530326877842669 },
    { 0.5, 0.44384207911774836294 },
    { 1.0, 0.79659959929705313428 },
    { 2.0, 1.3192633561695392896 },
    { 3.0, 1.6888763346638395894 },
    { 3.9, 1.9424593633183521753 },
    { 4.0, 1.9672893784312723859 },
    { 4.1, 1.9915515192478646904 },
    { 5.0, 2.1878018729269085610 },
    { 10.0, 2.8798049148645082299 },
    { 20.0, 3.5729479385538791069 },
    { 30.0, 3.9784130465636912576 },
    { 64.0, 4.7360987482612047171 },
    { 70.0, 4.8257109069508918497 },
  };
  for (const Known& k : known)
  {
    EXPECT_NEAR(ts::sullivan::Ein(k.T), k.Value, 1e-14 * k.Value) << "t = " << k.T;
    // The tests' own quadrature, used as reference below, agrees too.
    EXPECT_NEAR(EinQuadrature(k.T), k.Value, 1e-14 * k.Value) << "t = " << k.T;
  }
  EXPECT_EQ(ts::sullivan::Ein(0.0), 0.0);
  // Ein(t) = t - t^2/4 + ... for small t.
  EXPECT_NEAR(ts::sullivan::Ein(1e-10), 1e-10 - 0.25e-20, 1e-30);
}

TEST(SullivanVortex, EinMatchesQuadrature)
{
  std::mt19937_64 rng(61);
  std::uniform_real_distribution<double> u(0.0, 80.0);
  std::vector<double> ts_ = { 1e-300, 1e-12, 1e-3, 0.25, 3.999999, 4.0, 4.000001, 7.5, 40.0, 63.9, 80.0 };
  for (int i = 0; i < 500; ++i)
  {
    ts_.push_back(u(rng));
  }
  for (double t : ts_)
  {
    const double expected = EinQuadrature(t);
    ASSERT_NEAR(ts::sullivan::Ein(t), expected, 1e-14 * expected + 1e-300) << "t = " << t;
  }
  // Both branches meet at t = 4 (series below, continued fraction above).
  const double below = ts::sullivan::Ein(std::nextafter(4.0, 0.0));
  const double above = ts::sullivan::Ein(4.0);
  EXPECT_NEAR(below, above, 4e-15 * above);
  // Ein' = (1 - exp(-t))/t (central differences).
  for (double t : { 0.3, 2.0, 3.99, 4.01, 9.0, 50.0 })
  {
    const double h = 1e-5;
    EXPECT_NEAR((ts::sullivan::Ein(t + h) - ts::sullivan::Ein(t - h)) / (2.0 * h), EinIntegrand(t), 1e-9) << t;
  }
}

TEST(SullivanVortex, GPrimeAndGSecond)
{
  EXPECT_EQ(ts::sullivan::GPrime(0.0), 1.0);
  EXPECT_NEAR(ts::sullivan::GSecond(0.0), 2.0, 1e-15);
  // Near 0: g' = 1 + 2 t + 5/4 t^2 + ..., g'' = 2 + 5/2 t + ...
  EXPECT_NEAR(ts::sullivan::GPrime(1e-9), 1.0 + 2e-9, 1e-15);
  EXPECT_NEAR(ts::sullivan::GSecond(1e-9), 2.0 + 2.5e-9, 1e-14);
  EXPECT_NEAR(ts::sullivan::GSecond(1e-7), 2.0 + 2.5e-7, 1e-13);
  for (double t : { 1e-4, 0.5, 1.0, 2.5, 4.0, 10.0, 30.0, 60.0 })
  {
    const double expected = std::exp(-t + 3.0 * EinQuadrature(t));
    EXPECT_NEAR(ts::sullivan::GPrime(t), expected, 1e-13 * expected) << t;
    const double h = 1e-5 * std::max(1.0, t);
    const double fd = (ts::sullivan::GPrime(t + h) - ts::sullivan::GPrime(t - h)) / (2.0 * h);
    EXPECT_NEAR(ts::sullivan::GSecond(t), fd, 1e-8 * std::max(1.0, expected)) << t;
  }
  // g'' vanishes where 3 (1 - exp(-t)) / t = 1, i.e. g' is largest there.
  // Its root t* solves t = 3 (1 - exp(-t)); bisect in the test.
  double lo = 1.0, hi = 5.0;
  for (int i = 0; i < 200; ++i)
  {
    const double mid = 0.5 * (lo + hi);
    (3.0 * (1.0 - std::exp(-mid)) - mid > 0.0 ? lo : hi) = mid;
  }
  EXPECT_NEAR(ts::sullivan::GSecond(lo), 0.0, 1e-12);
  EXPECT_GT(ts::sullivan::GSecond(lo - 0.1), 0.0);
  EXPECT_LT(ts::sullivan::GSecond(lo + 0.1), 0.0);
}

TEST(SullivanVortex, GTableMatchesQuadrature)
{
  const auto& table = ts::sullivan::GTable::Instance();
  std::vector<double> etas = { 1e-200, 1e-12, 1e-6, 1e-3, 1.0 / 64.0, 1.0 / 32.0, 0.0312, 0.5, 1.0, 2.0,
    std::log(3.0), 2.8214, 5.0, 10.0, 20.0, 31.99, 40.0, 50.0, 63.99, 64.0, 64.01, 66.0, 69.999 };
  std::mt19937_64 rng(62);
  std::uniform_real_distribution<double> u(0.0, 70.0);
  for (int i = 0; i < 400; ++i)
  {
    etas.push_back(u(rng));
  }
  std::uniform_real_distribution<double> small(-8.0, 0.0);
  for (int i = 0; i < 50; ++i)
  {
    etas.push_back(std::pow(10.0, small(rng)));
  }
  std::sort(etas.begin(), etas.end());
  GReference reference;
  double worst = 0.0;
  for (double eta : etas)
  {
    const double expected = reference.At(eta);
    const double actual = table.Evaluate(eta);
    ASSERT_TRUE(std::isfinite(actual)) << eta;
    worst = std::max(worst, std::abs(actual - expected) / expected);
    EXPECT_NEAR(actual, expected, 1e-10 * expected) << "eta = " << eta;
  }
  std::cout << "max relative error of g(eta) on (0, 70): " << worst << "\n";
  EXPECT_EQ(table.Evaluate(0.0), 0.0);
  EXPECT_EQ(table.Evaluate(-1.0), 0.0);
  // g(eta) = eta + eta^2 + ... near 0.
  EXPECT_NEAR(table.Evaluate(1e-7), 1e-7 + 1e-14, 1e-20);
}

TEST(SullivanVortex, GInfinityFiniteAndMonotone)
{
  const auto& table = ts::sullivan::GTable::Instance();
  const double gInf = table.Infinity();
  ASSERT_TRUE(std::isfinite(gInf));
  EXPECT_NEAR(gInf, GInfinityReference(), 1e-12 * gInf);
  EXPECT_EQ(table.Evaluate(1e3), gInf);
  EXPECT_EQ(table.Evaluate(std::numeric_limits<double>::infinity()), gInf);
  EXPECT_NEAR(table.Evaluate(64.0), gInf, 1e-15 * gInf);

  // Non-decreasing on a fine grid (also across the table's end, eta = 64),
  // strictly increasing where g' is well above the rounding of g (eta < 30),
  // never above g(inf).
  double previous = 0.0;
  for (int i = 1; i <= 700000; ++i)
  {
    const double eta = i * 1e-4;
    const double g = table.Evaluate(eta);
    if (eta < 30.0)
    {
      ASSERT_GT(g, previous) << "eta = " << eta;
    }
    else
    {
      ASSERT_GE(g, previous) << "eta = " << eta;
    }
    ASSERT_LE(g, gInf) << "eta = " << eta;
    previous = g;
  }
}

TEST(SullivanVortex, VelocityMatchesClosedForm)
{
  std::vector<ts::SullivanVortex> vortices(3);
  vortices[1].Alpha = 0.5;
  vortices[1].Viscosity = 0.02;
  vortices[1].Circulation = 3.0;
  vortices[1].CenterX = 0.3;
  vortices[1].CenterY = -0.2;
  vortices[2].Alpha = 2.0;
  vortices[2].Viscosity = 0.5;
  vortices[2].Circulation = -1.5;
  vortices[2].CenterX = -1.0;
  std::mt19937_64 rng(63);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const ts::SullivanVortex& s : vortices)
  {
    const double core = std::sqrt(2.0 * s.Viscosity / s.Alpha); // eta = (r / core)^2
    struct Sample
    {
      double P[3];
      double Eta;
    };
    std::vector<Sample> samples;
    for (int i = 0; i < 40; ++i)
    {
      const double rho = 1e-3 + 8.3 * unit(rng) * unit(rng); // eta up to ~70
      const double angle = 2.0 * Pi * unit(rng);
      Sample smp;
      smp.P[0] = s.CenterX + rho * core * std::cos(angle);
      smp.P[1] = s.CenterY + rho * core * std::sin(angle);
      smp.P[2] = 4.0 * unit(rng) - 2.0;
      const double dx = smp.P[0] - s.CenterX, dy = smp.P[1] - s.CenterY;
      smp.Eta = s.Alpha * (dx * dx + dy * dy) / (2.0 * s.Viscosity);
      samples.push_back(smp);
    }
    std::sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.Eta < b.Eta; });
    GReference g;
    for (const Sample& smp : samples)
    {
      double expected[3], actual[3];
      SullivanReference(s, smp.P, g.At(smp.Eta), expected);
      s.Evaluate(smp.P, actual);
      const double scale = std::max(1.0, std::sqrt(expected[0] * expected[0] + expected[1] * expected[1] +
                                                   expected[2] * expected[2]));
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_NEAR(actual[c], expected[c], 1e-9 * scale) << "component " << c << " eta " << smp.Eta;
      }
    }
  }
}

TEST(SullivanVortex, AxisAndSigns)
{
  ts::SullivanVortex s;
  s.Alpha = 1.5;
  s.Viscosity = 0.1;
  s.Circulation = 2.0;
  s.CenterX = 0.25;
  s.CenterY = -0.5;
  // On the axis at z = 0 the velocity vanishes; elsewhere on the axis it is
  // axial, v_z = 2 alpha z (1 - 3) = -4 alpha z (down above z = 0).
  const double origin[3] = { s.CenterX, s.CenterY, 0.0 };
  double v[3];
  s.Evaluate(origin, v);
  EXPECT_EQ(v[0], 0.0);
  EXPECT_EQ(v[1], 0.0);
  EXPECT_EQ(v[2], 0.0);
  const double up[3] = { s.CenterX, s.CenterY, 0.7 };
  s.Evaluate(up, v);
  EXPECT_EQ(v[0], 0.0);
  EXPECT_EQ(v[1], 0.0);
  EXPECT_NEAR(v[2], -4.0 * s.Alpha * 0.7, 1e-15);

  // Near the axis: v_r ~ 2 alpha r (outward), v_theta ~ Gamma alpha r / (4 pi nu g(inf)).
  const double gInf = GInfinityReference();
  ts::SullivanVortex centred = s;
  centred.CenterX = centred.CenterY = 0.0;
  for (double r : { 1e-6, 1e-100 })
  {
    const double p[3] = { r, 0.0, 0.3 };
    centred.Evaluate(p, v);
    EXPECT_NEAR(v[0] / r, 2.0 * s.Alpha, 1e-9) << r;
    EXPECT_NEAR(v[1] / r, s.Circulation * s.Alpha / (4.0 * Pi * s.Viscosity * gInf), 1e-9) << r;
  }

  // v_z changes sign on the cylinder eta = ln 3 (down inside, up outside for z > 0).
  const double r3 = std::sqrt(2.0 * s.Viscosity * std::log(3.0) / s.Alpha);
  const double on[3] = { s.CenterX, s.CenterY + r3, 1.0 };
  s.Evaluate(on, v);
  EXPECT_NEAR(v[2], 0.0, 1e-14);
  const double inside[3] = { s.CenterX, s.CenterY + 0.9 * r3, 1.0 };
  s.Evaluate(inside, v);
  EXPECT_LT(v[2], 0.0);
  const double outside[3] = { s.CenterX, s.CenterY + 1.1 * r3, 1.0 };
  s.Evaluate(outside, v);
  EXPECT_GT(v[2], 0.0);
  // Far away: inflow, v_r -> -alpha r, and v_theta -> Gamma / (2 pi r).
  const double far[3] = { s.CenterX + 20.0, s.CenterY, 0.0 };
  s.Evaluate(far, v);
  EXPECT_NEAR(v[0], -s.Alpha * 20.0 + 6.0 * s.Viscosity / 20.0, 1e-12);
  EXPECT_NEAR(v[1], s.Circulation / (2.0 * Pi * 20.0), 1e-14);
}

TEST(SullivanVortex, DivergenceFree)
{
  std::vector<ts::SullivanVortex> vortices(3);
  vortices[1].Alpha = 0.5;
  vortices[1].Viscosity = 0.02;
  vortices[1].Circulation = 3.0;
  vortices[1].CenterX = 0.3;
  vortices[1].CenterY = -0.2;
  vortices[2].Alpha = 2.0;
  vortices[2].Viscosity = 0.5;
  vortices[2].Circulation = -1.5;
  std::mt19937_64 rng(64);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst = 0.0;
  for (const ts::SullivanVortex& s : vortices)
  {
    const double core = std::sqrt(2.0 * s.Viscosity / s.Alpha);
    for (int i = 0; i < 2000; ++i)
    {
      const double rho = 0.05 + 6.0 * unit(rng);
      const double angle = 2.0 * Pi * unit(rng);
      const Vector3 p(s.CenterX + rho * core * std::cos(angle), s.CenterY + rho * core * std::sin(angle),
        4.0 * unit(rng) - 2.0);
      const double div = FiniteDifferenceDivergence(s, p, 1e-4);
      worst = std::max(worst, std::abs(div));
      ASSERT_LE(std::abs(div), 1e-6) << p.transpose();
    }
  }
  std::cout << "max |div u| (h = 1e-4): " << worst << "\n";
}

TEST(SullivanVortex, AzimuthalSymmetry)
{
  ts::SullivanVortex s;
  s.Alpha = 0.8;
  s.Viscosity = 0.3;
  s.Circulation = 5.0;
  s.CenterX = 1.0;
  s.CenterY = 2.0;
  std::mt19937_64 rng(65);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 1000; ++i)
  {
    const double r = 4.0 * unit(rng) + 1e-3, a = 2.0 * Pi * unit(rng), b = 2.0 * Pi * unit(rng);
    const double z = 2.0 * unit(rng) - 1.0;
    const Vector3 p(s.CenterX + r * std::cos(a), s.CenterY + r * std::sin(a), z);
    const Vector3 q(s.CenterX + r * std::cos(a + b), s.CenterY + r * std::sin(a + b), z);
    Matrix3 rot;
    rot << std::cos(b), -std::sin(b), 0, std::sin(b), std::cos(b), 0, 0, 0, 1;
    const Vector3 vp = Velocity(s, p), vq = Velocity(s, q);
    ASSERT_LE((rot * vp - vq).norm(), 1e-12 * std::max(1.0, vp.norm())) << p.transpose();
    // Radial, azimuthal and axial components depend on r (and z) only.
    const Vector3 er(std::cos(a), std::sin(a), 0), et(-std::sin(a), std::cos(a), 0);
    const Vector3 er2(std::cos(a + b), std::sin(a + b), 0), et2(-std::sin(a + b), std::cos(a + b), 0);
    ASSERT_NEAR(vp.dot(er), vq.dot(er2), 1e-12 * std::max(1.0, vp.norm()));
    ASSERT_NEAR(vp.dot(et), vq.dot(et2), 1e-12 * std::max(1.0, vp.norm()));
  }
}

// ---------------------------------------------------------------------------
// ABC flow

TEST(ABCFlow, GradientMatchesFiniteDifferences)
{
  std::mt19937_64 rng(71);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<ts::ABCFlow> flows(2);
  flows[1].A = 0.7;
  flows[1].B = -1.3;
  flows[1].C = 2.1;
  EXPECT_DOUBLE_EQ(flows[0].A, std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(flows[0].B, std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(flows[0].C, 1.0);
  for (const ts::ABCFlow& f : flows)
  {
    for (int i = 0; i < 1000; ++i)
    {
      const Vector3 p = 4.0 * Pi * Vector3(unit(rng), unit(rng), unit(rng)) - Vector3::Constant(2.0 * Pi);
      const Matrix3 g = f.Gradient(p.data());
      const Matrix3 fd = FiniteDifferenceGradient(f, p, 1e-5);
      ASSERT_LE((g - fd).cwiseAbs().maxCoeff(), 1e-7) << p.transpose();
      // Velocity itself, written out again.
      const Vector3 v = Velocity(f, p);
      ASSERT_NEAR(v[0], f.A * std::sin(p[2]) + f.C * std::cos(p[1]), 1e-15);
      ASSERT_NEAR(v[1], f.B * std::sin(p[0]) + f.A * std::cos(p[2]), 1e-15);
      ASSERT_NEAR(v[2], f.C * std::sin(p[1]) + f.B * std::cos(p[0]), 1e-15);
    }
  }
}

TEST(ABCFlow, BeltramiAndDivergenceFree)
{
  std::mt19937_64 rng(72);
  std::uniform_real_distribution<double> unit(-10.0, 10.0);
  ts::ABCFlow f;
  for (int i = 0; i < 1000; ++i)
  {
    const Vector3 p(unit(rng), unit(rng), unit(rng));
    const Matrix3 g = FiniteDifferenceGradient(f, p, 1e-5);
    const Vector3 curl(g(2, 1) - g(1, 2), g(0, 2) - g(2, 0), g(1, 0) - g(0, 1));
    ASSERT_LE((curl - Velocity(f, p)).cwiseAbs().maxCoeff(), 1e-7) << p.transpose();
    ASSERT_LE(std::abs(g.trace()), 1e-7);
  }
}

TEST(ABCFlow, StrainSymmetricTraceless)
{
  std::mt19937_64 rng(73);
  std::uniform_real_distribution<double> unit(-10.0, 10.0);
  ts::ABCFlow f;
  f.A = 1.1;
  f.B = 0.6;
  f.C = -0.9;
  for (int i = 0; i < 1000; ++i)
  {
    const Vector3 p(unit(rng), unit(rng), unit(rng));
    const Matrix3 s = f.Strain(p.data());
    EXPECT_EQ(s, s.transpose());
    EXPECT_EQ(s.trace(), 0.0);
    const Matrix3 fd = FiniteDifferenceGradient(f, p, 1e-5);
    EXPECT_LE((s - 0.5 * (fd + fd.transpose())).cwiseAbs().maxCoeff(), 1e-7);
    // Off-diagonal entries as documented.
    EXPECT_NEAR(s(0, 1), 0.5 * (f.B * std::cos(p[0]) - f.C * std::sin(p[1])), 1e-15);
    EXPECT_NEAR(s(0, 2), 0.5 * (f.A * std::cos(p[2]) - f.B * std::sin(p[0])), 1e-15);
    EXPECT_NEAR(s(1, 2), 0.5 * (f.C * std::cos(p[1]) - f.A * std::sin(p[2])), 1e-15);
  }
}

// ---------------------------------------------------------------------------
// Tornado

TEST(TornadoFlow, MatchesReferenceValues)
{
  // Crawfis' gen_tornado in single precision (float variables, double
  // literals, as in tornadoSrc.c) at grid points x = i/64 etc. (a 65^3 grid,
  // exact in float), computed outside the repository. Pairs marked "|" are
  // neighbours on both sides of the magnitude discontinuity |r - d| = r2.
  struct Sample
  {
    double X, Y, Z;
    int Time;
    double V[3];
  };
  const Sample samples[] = {
    { 32 / 64.0, 32 / 64.0, 32 / 64.0, 0, { -0.00587983243, -0.210409105, 0.011354859 } },
    { 10 / 64.0, 50 / 64.0, 20 / 64.0, 1, { -0.0386470482, 0.0155991539, 0 } },
    { 60 / 64.0, 5 / 64.0, 40 / 64.0, 17, { 0.0488527827, -0.0228914674, 0 } },
    { 33 / 64.0, 33 / 64.0, 8 / 64.0, 50, { 0.211401924, -0.116563067, 0.0427850038 } },
    { 20 / 64.0, 40 / 64.0, 4 / 64.0, 100, { 0.0518402904, 0.0461811163, 0.00228902884 } },
    { 0 / 64.0, 0 / 64.0, 0 / 64.0, 0, { -0.00603247713, -0.0966396034, -0.000732792018 } },
    { 64 / 64.0, 64 / 64.0, 64 / 64.0, 1000, { 0.11198616, -0.0121792322, 0 } },
    { 5 / 64.0, 60 / 64.0, 56 / 64.0, 17, { -0.0134795913, 0.0762134194, 0 } },
    { 31 / 64.0, 30 / 64.0, 2 / 64.0, 3, { -0.149174839, 0.0507350937, 0.0105788885 } },
    // | inside (|r - d| < r2) and outside
    { 47 / 64.0, 16 / 64.0, 16 / 64.0, 0, { 0.0136187393, -0.0343874656, 9.70325709e-06 } },
    { 48 / 64.0, 16 / 64.0, 16 / 64.0, 0, { 0.019895833, -0.0317987688, -1.70559099e-06 } },
    // | outside, inside
    { 4 / 64.0, 12 / 64.0, 48 / 64.0, 0, { -0.0521247163, -0.027107412, 0 } },
    { 5 / 64.0, 12 / 64.0, 48 / 64.0, 0, { -0.0530870929, -0.0218298193, 0 } },
    // | outside, inside
    { 42 / 64.0, 16 / 64.0, 64 / 64.0, 17, { -0.0541622303, -0.142831981, 0 } },
    { 43 / 64.0, 16 / 64.0, 64 / 64.0, 17, { -0.122504175, -0.269812137, 0 } },
    // | inside, outside
    { 48 / 64.0, 8 / 64.0, 32 / 64.0, 100, { 0.0201647319, -0.0358133018, 0 } },
    { 49 / 64.0, 8 / 64.0, 32 / 64.0, 100, { 0.0245546959, -0.0340519957, 0 } },
    // | inside, outside
    { 25 / 64.0, 24 / 64.0, 64 / 64.0, 100, { -0.237327531, 0.18205902, 0 } },
    { 26 / 64.0, 24 / 64.0, 64 / 64.0, 100, { -0.132089898, 0.0763104185, 0 } },
    // | outside, inside
    { 29 / 64.0, 64 / 64.0, 48 / 64.0, 0, { -0.0143834576, 0.0562027618, 0 } },
    { 30 / 64.0, 64 / 64.0, 48 / 64.0, 0, { -0.0111094741, 0.0565918013, 0 } },
  };
  for (const Sample& s : samples)
  {
    ts::TornadoFlow f;
    f.Time = s.Time;
    const double p[3] = { s.X, s.Y, s.Z };
    double v[3];
    f.Evaluate(p, v);
    const double norm = std::sqrt(s.V[0] * s.V[0] + s.V[1] * s.V[1] + s.V[2] * s.V[2]);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(v[c], s.V[c], 1e-5 * norm)
        << "component " << c << " at (" << s.X * 64 << ", " << s.Y * 64 << ", " << s.Z * 64 << ")/64, t = " << s.Time;
      if (s.V[c] == 0.0)
      {
        EXPECT_EQ(v[c], 0.0); // z0 clamped to zero
      }
    }
  }
}

TEST(TornadoFlow, StructureAndDiscontinuity)
{
  std::mt19937_64 rng(81);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 1000; ++i)
  {
    ts::TornadoFlow f;
    f.Time = std::floor(200.0 * unit(rng));
    const double z = unit(rng);
    const double xc = 0.5 + 0.1 * std::sin(0.04 * f.Time + 10.0 * z);
    const double yc = 0.5 + 0.1 * std::cos(0.03 * f.Time + 3.0 * z);
    const double p[3] = { unit(rng), unit(rng), z };
    double v[3];
    f.Evaluate(p, v);
    // The radial part around the funnel centre is always 0.1 d; v_z is zero
    // where d z >= 0.1 (z0 clamped).
    const double dx = p[0] - xc, dy = p[1] - yc, d = std::hypot(dx, dy);
    ASSERT_NEAR((v[0] * dx + v[1] * dy) / d, 0.1 * d, 1e-12);
    if (d * z >= 0.1)
    {
      ASSERT_EQ(v[2], 0.0);
    }
  }

  // At the inner edge of the band (d = r - r2, where r > r2) the swirl jumps
  // by the factor (0.8 - r2) : 1 (the reference's documented discontinuity).
  for (double z : { 0.8, 0.9, 1.0 })
  {
    ts::TornadoFlow f;
    f.Time = 5.0;
    const double xc = 0.5 + 0.1 * std::sin(0.04 * f.Time + 10.0 * z);
    const double yc = 0.5 + 0.1 * std::cos(0.03 * f.Time + 3.0 * z);
    const double r = 0.1 + 0.4 * z * z + 0.1 * z * std::sin(8.0 * z);
    const double r2 = 0.2 + 0.1 * z;
    ASSERT_GT(r, r2);
    const double c = std::cos(0.7), s = std::sin(0.7);
    double swirl[2];
    for (int side = 0; side < 2; ++side)
    {
      const double d = r - r2 + (side == 0 ? 1e-7 : -1e-7);
      const double p[3] = { xc + d * c, yc + d * s, z };
      double v[3];
      f.Evaluate(p, v);
      swirl[side] = (v[0] * s - v[1] * c) / d; // scale: v = scale (dy, -dx) + 0.1 (dx, dy)
    }
    EXPECT_NEAR(swirl[1] / swirl[0], 0.8 - r2, 1e-5) << "z = " << z;
    EXPECT_GT(swirl[0], 0.0);
  }
}

// ---------------------------------------------------------------------------
// Benard convection

namespace
{
std::vector<ts::BenardConvection> BenardCases()
{
  std::vector<ts::BenardConvection> cases;
  for (int pattern = 0; pattern < 2; ++pattern)
  {
    for (int variant = 0; variant < 3; ++variant)
    {
      ts::BenardConvection b;
      b.CellPattern = pattern ? ts::BenardConvection::Pattern::Hexagons : ts::BenardConvection::Pattern::Rolls;
      if (variant == 1)
      {
        b.Depth = 2.5;
        b.Amplitude = 0.3;
      }
      else if (variant == 2)
      {
        b.Depth = 0.7;
        b.Wavenumber = 3.0;
        b.Amplitude = -1.7;
      }
      cases.push_back(b);
    }
  }
  return cases;
}
} // namespace

TEST(BenardConvection, DivergenceFree)
{
  std::mt19937_64 rng(91);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const ts::BenardConvection& b : BenardCases())
  {
    for (int i = 0; i < 1000; ++i)
    {
      const Vector3 p(20.0 * unit(rng) - 10.0, 20.0 * unit(rng) - 10.0, b.Depth * unit(rng));
      ASSERT_LE(std::abs(FiniteDifferenceDivergence(b, p, 1e-5)), 1e-7)
        << "pattern " << int(b.CellPattern) << " at " << p.transpose();
    }
  }
}

TEST(BenardConvection, StressFreePlates)
{
  std::mt19937_64 rng(92);
  std::uniform_real_distribution<double> unit(-10.0, 10.0);
  for (const ts::BenardConvection& b : BenardCases())
  {
    double largestTangential = 0.0;
    for (int i = 0; i < 500; ++i)
    {
      const double x = unit(rng), y = unit(rng);
      for (double z : { 0.0, b.Depth })
      {
        const Vector3 p(x, y, z);
        const Vector3 v = Velocity(b, p);
        // No flow through the plates; the flow there is tangential.
        EXPECT_NEAR(v[2], 0.0, 1e-15);
        largestTangential = std::max(largestTangential, std::hypot(v[0], v[1]));
        // Stress-free: d u_h / d z = 0 at the plates.
        const double h = 1e-5;
        const Vector3 dv = (Velocity(b, Vector3(x, y, z + h)) - Velocity(b, Vector3(x, y, z - h))) / (2.0 * h);
        EXPECT_NEAR(dv[0], 0.0, 1e-9);
        EXPECT_NEAR(dv[1], 0.0, 1e-9);
        // Temperature: 1 at the bottom, 0 at the top.
        EXPECT_NEAR(b.Temperature(p.data()), z == 0.0 ? 1.0 : 0.0, 1e-15);
      }
      EXPECT_EQ(b.Temperature(Vector3(x, y, 0.0).data()), 1.0);
    }
    // The plates slip: the horizontal velocity there is not zero.
    EXPECT_GT(largestTangential, 0.3 * std::abs(b.Amplitude) * Pi / b.Depth / b.EffectiveWavenumber());
  }
}

TEST(BenardConvection, Periodicity)
{
  std::mt19937_64 rng(93);
  std::uniform_real_distribution<double> unit(-5.0, 5.0);
  for (const ts::BenardConvection& b : BenardCases())
  {
    const double k = b.EffectiveWavenumber();
    const bool rolls = b.CellPattern == ts::BenardConvection::Pattern::Rolls;
    const double px = rolls ? 2.0 * Pi / k : 4.0 * Pi / k;
    const double py = 4.0 * Pi / (std::sqrt(3.0) * k);
    double halfPeriodDifference = 0.0;
    for (int i = 0; i < 500; ++i)
    {
      const Vector3 p(unit(rng), unit(rng), b.Depth * (0.5 + 0.1 * unit(rng)));
      const Vector3 v = Velocity(b, p);
      EXPECT_LE((Velocity(b, p + Vector3(px, 0, 0)) - v).norm(), 1e-12);
      EXPECT_LE((Velocity(b, p - Vector3(3.0 * px, 0, 0)) - v).norm(), 1e-12);
      EXPECT_LE((Velocity(b, p + Vector3(0, py, 0)) - v).norm(), 1e-12);
      if (rolls)
      {
        EXPECT_LE((Velocity(b, p + Vector3(0, unit(rng), 0)) - v).norm(), 1e-15); // rolls: y-invariant
      }
      halfPeriodDifference =
        std::max(halfPeriodDifference, (Velocity(b, p + Vector3(0.5 * px, 0, 0)) - v).norm());
    }
    // Half the period is not a period.
    EXPECT_GT(halfPeriodDifference, 0.1 * std::abs(b.Amplitude));
  }
}

TEST(BenardConvection, WavenumberAndPlanform)
{
  ts::BenardConvection b;
  EXPECT_DOUBLE_EQ(b.EffectiveWavenumber(), Pi / std::sqrt(2.0));
  b.Depth = 2.5;
  EXPECT_DOUBLE_EQ(b.EffectiveWavenumber(), Pi / (std::sqrt(2.0) * 2.5));
  // k_c minimises Ra(k) = (pi^2/d^2 + k^2)^3 / k^2 (stress-free plates,
  // in units of d): Ra(k_c) = 27 pi^4 / 4.
  const auto ra = [](double kd) { return std::pow(Pi * Pi + kd * kd, 3) / (kd * kd); };
  const double kc = b.EffectiveWavenumber() * b.Depth;
  EXPECT_NEAR(ra(kc), 27.0 * std::pow(Pi, 4) / 4.0, 1e-10);
  EXPECT_GT(ra(kc * 1.01), ra(kc));
  EXPECT_GT(ra(kc * 0.99), ra(kc));
  b.Wavenumber = 1.7;
  EXPECT_EQ(b.EffectiveWavenumber(), 1.7);

  std::mt19937_64 rng(94);
  std::uniform_real_distribution<double> unit(-5.0, 5.0);
  for (const ts::BenardConvection& c : BenardCases())
  {
    const double k = c.EffectiveWavenumber();
    const bool hex = c.CellPattern == ts::BenardConvection::Pattern::Hexagons;
    for (int i = 0; i < 300; ++i)
    {
      const double x = unit(rng), y = unit(rng);
      double phi, px, py;
      c.Planform(x, y, phi, px, py);
      // Planform gradient by central differences, and laplacian = -k^2 phi.
      const double h = 1e-5, h2 = 1e-3;
      double f[4], g[4], unused1, unused2;
      c.Planform(x + h, y, f[0], unused1, unused2);
      c.Planform(x - h, y, f[1], unused1, unused2);
      c.Planform(x, y + h, f[2], unused1, unused2);
      c.Planform(x, y - h, f[3], unused1, unused2);
      EXPECT_NEAR(px, (f[0] - f[1]) / (2 * h), 1e-8);
      EXPECT_NEAR(py, (f[2] - f[3]) / (2 * h), 1e-8);
      c.Planform(x + h2, y, g[0], unused1, unused2);
      c.Planform(x - h2, y, g[1], unused1, unused2);
      c.Planform(x, y + h2, g[2], unused1, unused2);
      c.Planform(x, y - h2, g[3], unused1, unused2);
      EXPECT_NEAR((g[0] + g[1] + g[2] + g[3] - 4.0 * phi) / (h2 * h2), -k * k * phi, 1e-5 * k * k * k * k);
      // w = W sin(pi z / d) phi; the temperature perturbation is in phase.
      const double z = c.Depth * 0.3;
      const Vector3 v = Velocity(c, Vector3(x, y, z));
      EXPECT_NEAR(v[2], c.Amplitude * std::sin(Pi * 0.3) * phi, 1e-14);
      EXPECT_NEAR(c.Temperature(Vector3(x, y, z).data()) - (1.0 - 0.3), v[2], 1e-14);
      if (hex)
      {
        // Hexagonal cells: phi is invariant under rotations by 60 degrees.
        const double a = Pi / 3.0;
        double rotated, unused3, unused4;
        c.Planform(std::cos(a) * x - std::sin(a) * y, std::sin(a) * x + std::cos(a) * y, rotated, unused3, unused4);
        EXPECT_NEAR(rotated, phi, 1e-12);
        EXPECT_LE(phi, 1.0 + 1e-15);
        EXPECT_GE(phi, -0.5 - 1e-15); // min of the hexagonal planform: -1/2
      }
      else
      {
        EXPECT_NEAR(phi, std::cos(k * x), 1e-15);
      }
    }
    // Upflow at the cell centre (0, 0).
    double phi0, px0, py0;
    c.Planform(0.0, 0.0, phi0, px0, py0);
    EXPECT_EQ(phi0, 1.0);
    EXPECT_EQ(px0, 0.0);
    EXPECT_EQ(py0, 0.0);
    EXPECT_NEAR(Velocity(c, Vector3(0, 0, 0.5 * c.Depth))[2], c.Amplitude, 1e-15);
  }
}
