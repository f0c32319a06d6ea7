// Unit tests of tsNoiseFloor.h (noise estimation from the data, the noise
// floor of a deviator), tsLocalPolynomialFit.h (the gradient at a scale) and
// tsCurveSignificance.h (the robustness bound of a degenerate curve from the
// winding of its index, eq. 5.3). Known answers:
// white noise of a known standard deviation added to smooth fields; closed
// forms of the half gap around a degenerate line (d = r), a pair of wedges
// (index +1 in all) and a wedge-trisector pair (index 0 in all).
#include "tsCurveSignificance.h"
#include "tsLocalPolynomialFit.h"
#include "tsNoiseFloor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <vector>

namespace
{
using tensorscope::Matrix3;
using tensorscope::Vector3;
namespace noise = tensorscope::noise;
namespace dg = tensorscope::degenerate;

double ExactMedian(std::vector<double> v)
{
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

TEST(LogHistogram, QuantilesMatchTheDataAndMergeExactly)
{
  std::mt19937_64 rng(3);
  std::lognormal_distribution<double> dist(0.0, 2.0);
  std::vector<double> a(20000), b(30001);
  for (double& x : a)
  {
    x = dist(rng);
  }
  for (double& x : b)
  {
    x = dist(rng);
  }
  std::vector<double> all(a);
  all.insert(all.end(), b.begin(), b.end());
  const double top = *std::max_element(all.begin(), all.end());
  noise::LogHistogram ha(top), hb(top), hall(top);
  for (double x : a)
  {
    ha.Add(x);
  }
  for (double x : b)
  {
    hb.Add(x);
  }
  for (double x : all)
  {
    hall.Add(x);
  }
  ha.Merge(hb);
  EXPECT_EQ(ha.Counts(), hall.Counts());
  EXPECT_EQ(ha.Total(), static_cast<long long>(all.size()));
  EXPECT_NEAR(ha.Quantile(0.5) / ExactMedian(all), 1.0, 0.01);
  // Zeros and NaN: zeros count in bin 0, NaN is not counted.
  noise::LogHistogram z(1.0);
  z.Add(0.0);
  z.Add(std::nan(""));
  EXPECT_EQ(z.Total(), 1);
  EXPECT_EQ(z.Quantile(0.5), 0.0);
  EXPECT_EQ(noise::LogHistogram().Quantile(0.5), 0.0);
}

// Fourth differences: white noise of sigma = 0.3 on a smooth field is
// estimated within 3%; the smooth field alone gives a level orders of
// magnitude below its amplitude; a cubic gives exactly nothing.
TEST(NoiseFloor, StructuredResidualsEstimateWhiteNoise)
{
  const std::array<long long, 3> dims = { 40, 36, 32 };
  const long long n = dims[0] * dims[1] * dims[2];
  auto smooth = [&](long long p) {
    const double x = double(p % dims[0]) / 10.0, y = double((p / dims[0]) % dims[1]) / 10.0,
                 z = double(p / (dims[0] * dims[1])) / 10.0;
    return 5.0 * std::sin(x) * std::cos(0.7 * y) + 2.0 * z * z;
  };
  std::vector<double> f(n), g(n), cubic(n);
  for (long long p = 0; p < n; ++p)
  {
    const double x = double(p % dims[0]);
    f[p] = smooth(p) + 0.3 * noise::HashedNormal(std::uint64_t(p), 0);
    g[p] = smooth(p);
    cubic[p] = 0.01 * x * x * x - x;
  }
  auto estimate = [&](const std::vector<double>& v, const std::vector<char>* valid) {
    std::vector<double> r;
    noise::StructuredResiduals(
      dims, 1, [&](long long p, int) { return v[p]; },
      [&](long long p) { return !valid || (*valid)[p]; }, [](long long) { return true; },
      [&](double x) { r.push_back(std::abs(x)); });
    noise::LogHistogram h(*std::max_element(r.begin(), r.end()));
    for (double x : r)
    {
      h.Add(x);
    }
    return noise::StandardDeviationFromResiduals(h);
  };
  EXPECT_NEAR(estimate(f, nullptr), 0.3, 0.3 * 0.03);
  EXPECT_LT(estimate(g, nullptr), 1e-3);
  std::vector<double> r;
  noise::StructuredResiduals(
    dims, 1, [&](long long p, int) { return cubic[p]; }, [](long long) { return true; },
    [](long long) { return true; }, [&](double x) { r.push_back(std::abs(x)); });
  EXPECT_LT(*std::max_element(r.begin(), r.end()), 1e-12);
  // Missing values (every 7th point) only remove stencils.
  std::vector<char> valid(n, 1);
  for (long long p = 0; p < n; p += 7)
  {
    valid[p] = 0;
    f[p] = std::nan("");
  }
  EXPECT_NEAR(estimate(f, &valid), 0.3, 0.3 * 0.05);
}

// The quadratic fit's standardized residual on scattered points: white noise
// estimated within 5%, a quadratic field reproduced exactly.
TEST(NoiseFloor, QuadraticFitResidualEstimatesWhiteNoise)
{
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  const int m = 14;
  std::vector<Vector3> positions;
  for (int k = 0; k < m; ++k)
  {
    for (int j = 0; j < m; ++j)
    {
      for (int i = 0; i < m; ++i)
      {
        positions.emplace_back(i + jitter(rng), j + jitter(rng), k + jitter(rng));
      }
    }
  }
  const long long n = static_cast<long long>(positions.size());
  std::vector<double> noisy(n), quadratic(n);
  for (long long p = 0; p < n; ++p)
  {
    const Vector3& x = positions[p];
    quadratic[p] = 1.0 + x[0] - 2.0 * x[1] * x[2] + 0.5 * x[2] * x[2];
    noisy[p] = quadratic[p] + 0.2 * noise::HashedNormal(std::uint64_t(p), 1);
  }
  std::vector<double> rn, rq;
  for (long long p = 0; p < n; ++p)
  {
    std::vector<long long> neighbours;
    for (long long q = 0; q < n; ++q)
    {
      if (q != p && (positions[q] - positions[p]).norm() < 2.1)
      {
        neighbours.push_back(q);
      }
    }
    noise::QuadraticFitResidual(positions, p, neighbours, 1,
      [&](long long q, int) { return noisy[q]; }, [&](double r) { rn.push_back(std::abs(r)); });
    noise::QuadraticFitResidual(positions, p, neighbours, 1,
      [&](long long q, int) { return quadratic[q]; }, [&](double r) { rq.push_back(std::abs(r)); });
  }
  ASSERT_GT(rn.size(), std::size_t(n / 2));
  EXPECT_LT(*std::max_element(rq.begin(), rq.end()), 1e-9);
  EXPECT_NEAR(ExactMedian(rn) / noise::NormalMedianAbsoluteDeviation, 0.2, 0.2 * 0.05);
  // Too few neighbours, or all on a plane: nothing.
  std::vector<double> none;
  noise::QuadraticFitResidual(positions, 0, { 1, 2, 3 }, 1,
    [&](long long q, int) { return noisy[q]; }, [&](double r) { none.push_back(r); });
  std::vector<Vector3> flat;
  for (int i = 0; i < 30; ++i)
  {
    flat.emplace_back(i % 6, i / 6, 0.0);
  }
  std::vector<long long> all;
  for (long long q = 1; q < 30; ++q)
  {
    all.push_back(q);
  }
  noise::QuadraticFitResidual(flat, 0, all, 1, [](long long, int) { return 1.0; },
    [&](double r) { none.push_back(r); });
  EXPECT_TRUE(none.empty());
}

TEST(NoiseFloor, HashedNormalIsStandardAndDeterministic)
{
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i)
  {
    const double z = noise::HashedNormal(std::uint64_t(i) * 7919u, i % 3);
    sum += z;
    sum2 += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
  const double x[3] = { 0.25, -1.5, 3.0 }, y[3] = { 0.25, -1.5, 3.0 }, mz[3] = { -0.0, 1.0, 2.0 },
               pz[3] = { 0.0, 1.0, 2.0 };
  EXPECT_EQ(noise::PositionKey(x), noise::PositionKey(y));
  EXPECT_EQ(noise::PositionKey(mz), noise::PositionKey(pz));
  EXPECT_EQ(noise::HashedNormal(noise::PositionKey(x), 2), noise::HashedNormal(noise::PositionKey(y), 2));
}

// MedianDeviatorNorm against an independent sample (std::normal_distribution).
TEST(NoiseFloor, MedianDeviatorNormMatchesAnIndependentSample)
{
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  const std::array<double, 3> sigma = { 1.0, 2.0, 0.5 };
  std::vector<double> gradientNorms, symmetricNorms;
  for (int i = 0; i < 40000; ++i)
  {
    Matrix3 g, s;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        g(r, c) = sigma[c] * normal(rng);
      }
    }
    for (int r = 0; r < 3; ++r)
    {
      for (int c = r; c < 3; ++c)
      {
        s(r, c) = s(c, r) = normal(rng);
      }
    }
    gradientNorms.push_back(noise::DeviatorSpectralNorm(0.5 * (g + g.transpose())));
    symmetricNorms.push_back(noise::DeviatorSpectralNorm(s));
  }
  EXPECT_NEAR(noise::MedianDeviatorNorm(sigma) / ExactMedian(gradientNorms), 1.0, 0.02);
  EXPECT_NEAR(noise::MedianDeviatorNorm({ 1.0, 1.0, 1.0 }, true) / ExactMedian(symmetricNorms), 1.0,
    0.02);
  EXPECT_NEAR(noise::MedianDeviatorNorm({ 2.0, 4.0, 1.0 }) / noise::MedianDeviatorNorm(sigma), 2.0,
    1e-9);
}

// A linear degenerate line along x with half gap d = r exactly: the bound is
// the largest radius, winding +-1.
Matrix3 LineField(const Vector3& q)
{
  Matrix3 d;
  d << 10.0, 0.0, 0.0, 0.0, -5.0 + q[1], q[2], 0.0, q[2], -5.0 - q[1];
  return d;
}

TEST(CurveSignificance, LineRobustnessIsTheLargestRadius)
{
  const Vector3 x(0.3, 0.0, 0.0);
  auto field = [](const Vector3& q, Matrix3& d) {
    d = LineField(q);
    return true;
  };
  const dg::RobustnessBound b =
    dg::LocalRobustness(x, Vector3::UnitX(), true, LineField(x), 0.5, field);
  EXPECT_NEAR(b.Value, 2.0, 1e-9); // radius 4 cells of 0.5
  EXPECT_EQ(std::abs(b.Winding), 1);
  EXPECT_NEAR(b.Radius, 2.0, 1e-12);
  // The domain ends 1.2 from the line: radii 0.25, 0.5 and 1 are used.
  auto bounded = [](const Vector3& q, Matrix3& d) {
    d = LineField(q);
    return q[1] < 1.2;
  };
  const dg::RobustnessBound c =
    dg::LocalRobustness(x, Vector3::UnitX(), true, LineField(x), 0.5, bounded);
  EXPECT_NEAR(c.Value, 1.0, 1e-9);
  // A tilted tangent (a circle not normal to the line) still links it.
  const dg::RobustnessBound tilted =
    dg::LocalRobustness(x, Vector3(1.0, 0.3, 0.2).normalized(), true, LineField(x), 0.5, field);
  EXPECT_EQ(std::abs(tilted.Winding), 1);
  EXPECT_GT(tilted.Value, 1.5);
}

// The pair block alpha + i beta = (y + i z - a)(y + i z + a) (two wedges,
// index +1 together) or (w - a) conj(w + a) (a wedge and a trisector, 0).
Matrix3 PairField(const Vector3& q, double a, bool cancelling)
{
  const std::complex<double> w(q[1], q[2]);
  const std::complex<double> f = cancelling ? (w - a) * std::conj(w + a) : (w - a) * (w + a);
  Matrix3 d;
  d << 100.0, 0.0, 0.0, 0.0, -50.0 + f.real(), f.imag(), 0.0, f.imag(), -50.0 - f.real();
  return d;
}

TEST(CurveSignificance, SameSignPairsAreRobustCancellingPairsAreNot)
{
  const double a = 0.2;
  const Vector3 x(0.0, a, 0.0);
  auto wedges = [&](const Vector3& q, Matrix3& d) {
    d = PairField(q, a, false);
    return true;
  };
  const dg::RobustnessBound w =
    dg::LocalRobustness(x, Vector3::UnitX(), true, PairField(x, a, false), 1.0, wedges);
  // Radius 4 around (a, 0): min |w^2 - a^2| over the circle is (4 - 2a) 4.
  EXPECT_EQ(std::abs(w.Winding), 2);
  EXPECT_NEAR(w.Value, (4.0 - 2.0 * a) * 4.0, 0.05 * 16.0);
  // Wedge and trisector 2 cells apart: the circles up to radius 1 enclose
  // one crossing; radius 2 encloses both (winding 0) and stops the growth.
  const double b = 1.0;
  const Vector3 y(0.0, b, 0.0);
  auto pair = [&](const Vector3& q, Matrix3& d) {
    d = PairField(q, b, true);
    return true;
  };
  const dg::RobustnessBound c =
    dg::LocalRobustness(y, Vector3::UnitX(), true, PairField(y, b, true), 1.0, pair);
  EXPECT_EQ(std::abs(c.Winding), 1);
  EXPECT_NEAR(c.Radius, 1.0, 1e-12);
  EXPECT_NEAR(c.Value, 1.0 * (2.0 * b - 1.0), 0.05); // min |w - b| |w + b| on |w - b| = 1
}

TEST(CurveSignificance, NoIndexNoBoundAndTheMedian)
{
  // A field without a degenerate curve inside the circles: no bound.
  auto uniform = [](const Vector3& q, Matrix3& d) {
    d << 10.0, 0.0, 0.0, 0.0, -4.0 + 0.01 * q[1], 0.0, 0.0, 0.0, -6.0;
    return true;
  };
  Matrix3 d0;
  uniform(Vector3::Zero(), d0);
  EXPECT_EQ(dg::LocalRobustness(Vector3::Zero(), Vector3::UnitX(), true, d0, 1.0, uniform).Value, 0.0);
  EXPECT_EQ(dg::CurveSignificance({}, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(dg::CurveSignificance({ 0.0, 3.0, 6.0, 9.0, 1000.0 }, 2.0), 3.0);
  EXPECT_DOUBLE_EQ(dg::CurveSignificance({ 2.0, 4.0 }, 1.0), 3.0);
  EXPECT_EQ(dg::CurveSignificance({ 1.0 }, 0.0), std::numeric_limits<double>::max());
}

// Signal residuals (a checkerboard of amplitude 1, rough at the grid scale,
// over 40% of the grid) raise the larger residuals: the lower quartile is
// much less affected than the median (for 40% the expected factors are
// 1.72 and 2.05 of the noise; for pure noise both are exact).
TEST(NoiseFloor, LowerQuartileResistsSignalResiduals)
{
  const std::array<long long, 3> dims = { 40, 40, 40 };
  const long long n = dims[0] * dims[1] * dims[2];
  std::vector<double> f(n);
  for (long long p = 0; p < n; ++p)
  {
    const long long i = p % dims[0], j = (p / dims[0]) % dims[1], k = p / (dims[0] * dims[1]);
    const double layer = i < 16 ? (((i + j + k) % 2) ? 1.0 : -1.0) : 0.0;
    f[p] = layer + 0.05 * noise::HashedNormal(std::uint64_t(p), 0);
  }
  std::vector<double> r;
  noise::StructuredResiduals(
    dims, 1, [&](long long p, int) { return f[p]; }, [](long long) { return true; },
    [](long long) { return true; }, [&](double x) { r.push_back(std::abs(x)); });
  noise::LogHistogram h(*std::max_element(r.begin(), r.end()));
  for (double x : r)
  {
    h.Add(x);
  }
  const double quartile = noise::StandardDeviationFromResiduals(h) / 0.05;
  const double median = ExactMedian(r) / noise::NormalMedianAbsoluteDeviation / 0.05;
  EXPECT_LT(quartile, 1.9);
  EXPECT_GT(median, 2.0);
}

// The Gaussian-weighted fit: exact for linear fields everywhere (corners,
// faces, around holes), NaN where the valid samples span no 3D
// neighbourhood, and white noise averaged (its slope's variance is the
// weighted least-squares one of the linear fit).
TEST(LocalPolynomialFit, ExactForLinearFieldsAtBoundariesAndHoles)
{
  const std::array<std::int64_t, 3> dims = { 12, 9, 7 };
  const std::int64_t n = dims[0] * dims[1] * dims[2];
  std::vector<double> v(2 * n);
  std::vector<unsigned char> mask(n, 1);
  for (std::int64_t p = 0; p < n; ++p)
  {
    const double x = double(p % dims[0]), y = double((p / dims[0]) % dims[1]),
                 z = double(p / (dims[0] * dims[1]));
    v[2 * p] = 1.0 + 2.0 * x - 3.0 * y + 0.5 * z;
    v[2 * p + 1] = -x + 4.0 * z;
    if (p % 11 == 3)
    {
      mask[p] = 0; // holes
      v[2 * p] = 1e30;
    }
  }
  v[2 * 5] = std::nan(""); // a missing value: left out without a mask
  std::vector<double> g(6 * n), value(2 * n);
  auto serial = [](std::int64_t b, std::int64_t e, auto&& f) { f(b, e); };
  tensorscope::fit::FitGrid(dims, 2, v.data(), mask.data(), 1.5, 3.0, g.data(), value.data(), serial);
  double worst = 0.0;
  for (std::int64_t p = 0; p < n; ++p)
  {
    const double expected[6] = { 2.0, -3.0, 0.5, -1.0, 0.0, 4.0 };
    for (int k = 0; k < 6; ++k)
    {
      worst = std::max(worst, std::abs(g[6 * p + k] - expected[k]));
    }
    const double x = double(p % dims[0]), y = double((p / dims[0]) % dims[1]),
                 z = double(p / (dims[0] * dims[1]));
    worst = std::max(worst, std::abs(value[2 * p] - (1.0 + 2.0 * x - 3.0 * y + 0.5 * z)));
  }
  EXPECT_LT(worst, 1e-9);
  // A flat grid (one z layer) cannot determine d/dz: NaN.
  const std::array<std::int64_t, 3> flat = { 6, 6, 1 };
  std::vector<double> w(36, 1.0), gf(3 * 36);
  tensorscope::fit::FitGrid(flat, 1, w.data(), nullptr, 1.0, 3.0, gf.data(), nullptr, serial);
  EXPECT_TRUE(std::isnan(gf[0]));
  // FitPoint on scattered offsets: exact for a linear field; too few points: NaN.
  std::vector<Vector3> offsets = { Vector3::Zero(), Vector3(1, 0, 0), Vector3(0, 1, 0),
    Vector3(0, 0, 1), Vector3(-0.5, 0.3, 0.2), Vector3(0.1, -0.7, 0.4) };
  std::vector<double> weights(offsets.size(), 1.0), values;
  for (const Vector3& d : offsets)
  {
    values.push_back(3.0 + d.dot(Vector3(1.5, -2.0, 0.25)));
  }
  double grad[3];
  ASSERT_TRUE(tensorscope::fit::FitPoint(offsets, weights, values.data(), 1, 1.0, grad));
  EXPECT_NEAR(grad[0], 1.5, 1e-12);
  EXPECT_NEAR(grad[1], -2.0, 1e-12);
  EXPECT_NEAR(grad[2], 0.25, 1e-12);
  EXPECT_FALSE(tensorscope::fit::FitPoint({ Vector3::Zero(), Vector3(1, 0, 0) }, { 1.0, 1.0 },
    values.data(), 1, 1.0, grad));
  EXPECT_TRUE(std::isnan(grad[0]));
}

TEST(LocalPolynomialFit, AveragesWhiteNoise)
{
  const std::array<std::int64_t, 3> dims = { 48, 48, 48 };
  const std::int64_t n = dims[0] * dims[1] * dims[2];
  std::vector<double> v(n);
  for (std::int64_t p = 0; p < n; ++p)
  {
    v[p] = noise::HashedNormal(std::uint64_t(p), 0);
  }
  const double s = 2.0;
  std::vector<double> g(3 * n);
  auto serial = [](std::int64_t b, std::int64_t e, auto&& f) { f(b, e); };
  tensorscope::fit::FitGrid(dims, 1, v.data(), nullptr, s, 3.0, g.data(), nullptr, serial);
  // The interior slope along x: sum w x v / sum w x^2 with the product
  // kernel; its variance is sum w^2 x^2 / (sum w x^2)^2 times the other
  // axes' sum w^2 / (sum w)^2.
  double w1 = 0, w2 = 0, x2 = 0, wx2 = 0;
  for (int d = -6; d <= 6; ++d)
  {
    const double w = std::exp(-0.5 * d * d / (s * s));
    w1 += w;
    w2 += w * w;
    x2 += w * d * d;
    wx2 += w * w * d * d;
  }
  const double predicted = wx2 / (x2 * x2) * std::pow(w2 / (w1 * w1), 2);
  double sum2 = 0.0;
  long long count = 0;
  for (std::int64_t k = 8; k < 40; ++k)
  {
    for (std::int64_t j = 8; j < 40; ++j)
    {
      for (std::int64_t i = 8; i < 40; ++i)
      {
        const double gx = g[3 * (i + 48 * (j + 48 * k))];
        sum2 += gx * gx;
        ++count;
      }
    }
  }
  EXPECT_NEAR(sum2 / double(count) / predicted, 1.0, 0.1);
}

// The quadratic fit's point: exact for quadratic fields at the boundary and
// around holes too, where a linear fit's slope is that of the neighbours'
// centroid (about s inside); the linear fit where fewer than three layers
// leave the curvature undetermined; the same result whatever the slabs.
TEST(LocalPolynomialFit, ExactForQuadraticFieldsAtBoundariesAndHoles)
{
  const std::array<std::int64_t, 3> dims = { 13, 10, 8 };
  const std::int64_t n = dims[0] * dims[1] * dims[2];
  auto f = [](double x, double y, double z) {
    return 1.0 + 2.0 * x - 3.0 * y + 0.5 * z + 0.3 * x * x - 0.2 * y * z + 0.1 * z * z - 0.05 * x * y;
  };
  auto grad = [](double x, double y, double z) {
    return Vector3(2.0 + 0.6 * x - 0.05 * y, -3.0 - 0.2 * z - 0.05 * x, 0.5 - 0.2 * y + 0.2 * z);
  };
  std::vector<double> v(n);
  std::vector<unsigned char> mask(n, 1);
  for (std::int64_t p = 0; p < n; ++p)
  {
    const double x = double(p % dims[0]), y = double((p / dims[0]) % dims[1]),
                 z = double(p / (dims[0] * dims[1]));
    v[p] = f(x, y, z);
    mask[p] = p % 13 == 5 ? 0 : 1; // holes
  }
  auto serial = [](std::int64_t b, std::int64_t e, auto&& fn) { fn(b, e); };
  for (double s : { 0.5, 1.5 })
  {
    std::vector<double> g(3 * n);
    tensorscope::fit::FitGrid(dims, 1, v.data(), mask.data(), s, 3.0, g.data(), nullptr, serial);
    double worst = 0.0;
    for (std::int64_t p = 0; p < n; ++p)
    {
      const double x = double(p % dims[0]), y = double((p / dims[0]) % dims[1]),
                   z = double(p / (dims[0] * dims[1]));
      worst = std::max(worst, (Eigen::Map<const Vector3>(&g[3 * p]) - grad(x, y, z)).norm());
    }
    EXPECT_LT(worst, 1e-8) << "s = " << s;
    // Slabs of a few planes give the very same numbers.
    std::vector<double> sliced(3 * n);
    tensorscope::fit::FitGrid(dims, 1, v.data(), mask.data(), s, 3.0, sliced.data(), nullptr, serial,
      std::int64_t(45) * dims[0] * dims[1] * 8 * 6);
    EXPECT_EQ(sliced, g) << "s = " << s;
  }
  // Complete data (no mask, no missing value) takes the per-class solution:
  // exact too, and the general path's numbers where one missing value far
  // away sends the grid there.
  for (double s : { 0.5, 1.5 })
  {
    std::vector<double> g(3 * n), general(3 * n);
    tensorscope::fit::FitGrid(dims, 1, v.data(), nullptr, s, 3.0, g.data(), nullptr, serial);
    std::vector<double> holed = v;
    holed[n - 1] = std::nan(""); // the far corner
    tensorscope::fit::FitGrid(dims, 1, holed.data(), nullptr, s, 3.0, general.data(), nullptr, serial);
    const std::int64_t r = tensorscope::fit::KernelRadius(s, 3.0);
    double worst = 0.0, apart = 0.0;
    for (std::int64_t p = 0; p < n; ++p)
    {
      const std::int64_t x = p % dims[0], y = (p / dims[0]) % dims[1], z = p / (dims[0] * dims[1]);
      worst = std::max(worst, (Eigen::Map<const Vector3>(&g[3 * p]) - grad(x, y, z)).norm());
      if (std::max({ dims[0] - 1 - x, dims[1] - 1 - y, dims[2] - 1 - z }) > r)
      {
        apart = std::max(apart, (Eigen::Map<const Vector3>(&g[3 * p]) - Eigen::Map<const Vector3>(&general[3 * p])).norm());
      }
    }
    EXPECT_LT(worst, 1e-8) << "s = " << s;
    EXPECT_LT(apart, 1e-10) << "s = " << s;
  }
  // Two layers along z: no curvature there, the linear fit (exact for a
  // linear field, finite).
  const std::array<std::int64_t, 3> thin = { 7, 6, 2 };
  std::vector<double> lin(7 * 6 * 2), gl(3 * lin.size());
  for (std::size_t p = 0; p < lin.size(); ++p)
  {
    lin[p] = 4.0 - double(p % 7) + 2.5 * double((p / 7) % 6) + 3.0 * double(p / 42);
  }
  tensorscope::fit::FitGrid(thin, 1, lin.data(), nullptr, 1.0, 3.0, gl.data(), nullptr, serial);
  for (std::size_t p = 0; p < lin.size(); ++p)
  {
    EXPECT_NEAR(gl[3 * p], -1.0, 1e-10);
    EXPECT_NEAR(gl[3 * p + 1], 2.5, 1e-10);
    EXPECT_NEAR(gl[3 * p + 2], 3.0, 1e-10);
  }
  // FitPoint: a one-sided scattered neighbourhood (a wall at z = 0 below
  // the point) of a quadratic field, exact.
  std::vector<Vector3> offsets;
  std::vector<double> weights, values;
  for (int i = -2; i <= 2; ++i)
  {
    for (int j = -2; j <= 2; ++j)
    {
      for (int k = 0; k <= 3; ++k)
      {
        const Vector3 d(0.5 * i + 0.05 * j, 0.5 * j - 0.03 * k, 0.5 * k + 0.02 * i);
        offsets.push_back(d);
        weights.push_back(std::exp(-0.5 * d.squaredNorm() / 0.49));
        values.push_back(f(d[0], d[1], d[2]));
      }
    }
  }
  double gp[3];
  ASSERT_TRUE(tensorscope::fit::FitPoint(offsets, weights, values.data(), 1, 0.7, gp));
  EXPECT_LT((Eigen::Map<const Vector3>(gp) - grad(0, 0, 0)).norm(), 1e-9);
}

} // namespace
