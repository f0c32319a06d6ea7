// Unit tests of tsGaussianSmoothing.h: normalized Gaussian convolution on
// grids and point sets. Expected values are closed forms (a linear field is
// reproduced where the kernel is whole, x^2 gains the kernel's second
// moment, a constant stays constant around holes, white noise keeps the
// variance gain (1 / (2 sqrt(pi) sigma))^d) or independent brute-force sums,
// never the functions under test.
#include "tsGaussianSmoothing.h"

#include "tsCoreTestScale.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <thread>
#include <vector>

namespace ts = tensorscope;

namespace
{

const double NaN = std::numeric_limits<double>::quiet_NaN();

using Dims = std::array<std::int64_t, 3>;

std::int64_t Count(const Dims& d)
{
  return d[0] * d[1] * d[2];
}

std::int64_t Id(const Dims& d, std::int64_t i, std::int64_t j, std::int64_t k)
{
  return i + d[0] * (j + d[1] * k);
}

/// Splits a range into @p threads parts, each run on its own std::thread.
struct ThreadFor
{
  int Threads = 1;
  template <class F>
  void operator()(std::int64_t begin, std::int64_t end, F&& f) const
  {
    std::vector<std::thread> pool;
    for (int t = 0; t < Threads; ++t)
    {
      const std::int64_t a = begin + (end - begin) * t / Threads;
      const std::int64_t b = begin + (end - begin) * (t + 1) / Threads;
      if (a < b)
      {
        pool.emplace_back([&f, a, b] { f(a, b); });
      }
    }
    for (auto& th : pool)
    {
      th.join();
    }
  }
};

struct GridRun
{
  std::vector<double> Values;
  std::vector<double> Gain;
  ts::GaussianSmoothingResult Result;
};

template <class For = ts::SmoothingSerialFor>
GridRun RunGrid(const Dims& dims, int nc, const std::vector<double>& v, double sigma, double cutoff,
  const unsigned char* mask = nullptr, const For& loop = For())
{
  GridRun run;
  run.Values.assign(static_cast<std::size_t>(Count(dims) * nc), -1.0);
  run.Gain.assign(static_cast<std::size_t>(Count(dims)), -1.0);
  ts::GaussianSmoothingParameters p;
  p.StandardDeviation = sigma;
  p.Cutoff = cutoff;
  const std::string problem = ts::SmoothGrid(
    dims, nc, v.data(), mask, p, run.Values.data(), run.Gain.data(), run.Result, loop);
  EXPECT_EQ(problem, "");
  return run;
}

template <class For = ts::SmoothingSerialFor>
GridRun RunPoints(const std::vector<double>& xyz, int nc, const std::vector<double>& v, double sigma,
  double cutoff, const unsigned char* mask = nullptr, const For& loop = For())
{
  const std::int64_t n = static_cast<std::int64_t>(xyz.size() / 3);
  GridRun run;
  run.Values.assign(static_cast<std::size_t>(n * nc), -1.0);
  run.Gain.assign(static_cast<std::size_t>(n), -1.0);
  ts::GaussianSmoothingParameters p;
  p.StandardDeviation = sigma;
  p.Cutoff = cutoff;
  const std::string problem = ts::SmoothPoints(
    n, xyz.data(), nc, v.data(), mask, p, run.Values.data(), run.Gain.data(), run.Result, loop);
  EXPECT_EQ(problem, "");
  return run;
}

/// The point coordinates of a grid with spacing @p h (x fastest).
std::vector<double> GridPoints(const Dims& d, double h)
{
  std::vector<double> xyz;
  for (std::int64_t k = 0; k < d[2]; ++k)
    for (std::int64_t j = 0; j < d[1]; ++j)
      for (std::int64_t i = 0; i < d[0]; ++i)
      {
        xyz.push_back(h * static_cast<double>(i));
        xyz.push_back(h * static_cast<double>(j));
        xyz.push_back(h * static_cast<double>(k));
      }
  return xyz;
}

std::vector<double> Noise(std::int64_t values, std::uint64_t seed)
{
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> v(static_cast<std::size_t>(values));
  for (double& x : v)
  {
    x = normal(engine);
  }
  return v;
}

/// sum_{|k| <= R} k^2 w_k / sum w_k for w_k = exp(-k^2 / (2 s^2)), summed here.
double SecondMoment(double sigma, double cutoff)
{
  const int r = static_cast<int>(std::floor(cutoff * sigma));
  double s0 = 0, s2 = 0;
  for (int k = -r; k <= r; ++k)
  {
    const double w = std::exp(-0.5 * k * k / (sigma * sigma));
    s0 += w;
    s2 += w * k * k;
  }
  return s2 / s0;
}

bool SameBits(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

} // namespace

TEST(CoreSmoothing, KernelRadiusAndGains)
{
  EXPECT_EQ(ts::GaussianKernelRadius(1.0, 3.0), 3);
  EXPECT_EQ(ts::GaussianKernelRadius(1.5, 3.0), 4);
  EXPECT_EQ(ts::GaussianKernelRadius(0.0, 3.0), 0);
  EXPECT_EQ(ts::GaussianKernelRadius(2.0, 0.0), 0);
  const std::vector<double> w = ts::GaussianKernel(2.0, 3);
  ASSERT_EQ(w.size(), 4u);
  EXPECT_DOUBLE_EQ(w[0], 1.0);
  EXPECT_DOUBLE_EQ(w[3], std::exp(-9.0 / 8.0));
  EXPECT_EQ(ts::GaussianKernel(0.0, 0).size(), 1u);
  // The discrete truncated gain approaches the continuous one for sigma >= 1.
  for (double sigma : { 1.0, 1.5, 2.0, 3.0 })
  {
    const double discrete = ts::GridInteriorNoiseGain(sigma, 3.0, 3);
    const double continuous = ts::ContinuousNoiseGain(sigma, 3);
    // Truncation at 3 sigma raises the gain by up to 1.5 % (3D) ...
    EXPECT_GT(discrete / continuous, 1.0) << sigma;
    EXPECT_LT(discrete / continuous, 1.015) << sigma;
    // ... and sampling alone changes it by about 1e-4 at sigma = 1.
    const double wide = ts::GridInteriorNoiseGain(sigma, 8.0, 1);
    EXPECT_NEAR(wide * 2.0 * std::sqrt(M_PI) * sigma, 1.0, 2e-4) << sigma;
  }
}

TEST(CoreSmoothing, LinearFieldExactInTheInteriorBiasedAtTheBoundary)
{
  const Dims d = { 24, 20, 18 };
  const int nc = 3;
  const double a[nc] = { 0.5, -2.0, 7.0 };
  const double b[nc][3] = { { 1.0, 0.25, -0.5 }, { -3.0, 2.0, 0.125 }, { 0.0, 0.0, 4.0 } };
  std::vector<double> v(Count(d) * nc);
  for (std::int64_t k = 0; k < d[2]; ++k)
    for (std::int64_t j = 0; j < d[1]; ++j)
      for (std::int64_t i = 0; i < d[0]; ++i)
        for (int c = 0; c < nc; ++c)
          v[Id(d, i, j, k) * nc + c] = a[c] + b[c][0] * i + b[c][1] * j + b[c][2] * k;
  const double sigma = 1.5, cutoff = 3.0;
  const std::int64_t r = ts::GaussianKernelRadius(sigma, cutoff); // 4
  GridRun run = RunGrid(d, nc, v, sigma, cutoff);
  EXPECT_EQ(run.Result.MissingPoints, 0);
  EXPECT_EQ(run.Result.UnfilledPoints, 0);
  double worst = 0.0;
  for (std::int64_t k = r; k < d[2] - r; ++k)
    for (std::int64_t j = r; j < d[1] - r; ++j)
      for (std::int64_t i = r; i < d[0] - r; ++i)
        for (int c = 0; c < nc; ++c)
        {
          const std::int64_t q = Id(d, i, j, k) * nc + c;
          worst = std::max(worst, std::abs(run.Values[q] - v[q]));
        }
  EXPECT_LE(worst, 1e-12 * 100.0);

  // At the face i = 0 (interior in j, k) only the side k >= 0 of the kernel
  // is there: the value is that of the kernel's one-sided mean offset.
  double s0 = 0, s1 = 0;
  for (int t = 0; t <= r; ++t)
  {
    const double w = std::exp(-0.5 * t * t / (sigma * sigma));
    s0 += w;
    s1 += w * t;
  }
  const double offset = s1 / s0;
  EXPECT_GT(offset, 0.5); // a real bias: the boundary is not reproduced
  const std::int64_t j = 10, k = 9;
  for (int c = 0; c < nc; ++c)
  {
    const double want = a[c] + b[c][0] * offset + b[c][1] * j + b[c][2] * k;
    EXPECT_NEAR(run.Values[Id(d, 0, j, k) * nc + c], want, 1e-12 * 100.0) << c;
  }
}

TEST(CoreSmoothing, QuadraticGainsTheKernelsSecondMoment)
{
  const Dims d = { 34, 32, 30 };
  const double c0[3] = { 16.5, 15.0, 14.25 };
  std::vector<double> v(Count(d));
  for (std::int64_t k = 0; k < d[2]; ++k)
    for (std::int64_t j = 0; j < d[1]; ++j)
      for (std::int64_t i = 0; i < d[0]; ++i)
      {
        const double x = i - c0[0], y = j - c0[1], z = k - c0[2];
        v[Id(d, i, j, k)] = x * x + 2.0 * y * y - z * z;
      }
  for (double cutoff : { 3.0, 6.0 })
  {
    const double sigma = 2.0;
    const std::int64_t r = ts::GaussianKernelRadius(sigma, cutoff);
    const double m2 = SecondMoment(sigma, cutoff);
    // The truncation lowers the second moment below sigma^2 (2.7 % at 3 sigma).
    EXPECT_NEAR(m2, sigma * sigma, (cutoff == 3.0 ? 0.03 : 1e-6) * sigma * sigma);
    GridRun run = RunGrid(d, 1, v, sigma, cutoff);
    double worst = 0.0;
    int checked = 0;
    for (std::int64_t k = r; k < d[2] - r; ++k)
      for (std::int64_t j = r; j < d[1] - r; ++j)
        for (std::int64_t i = r; i < d[0] - r; ++i)
        {
          const std::int64_t q = Id(d, i, j, k);
          worst = std::max(worst, std::abs(run.Values[q] - (v[q] + (1.0 + 2.0 - 1.0) * m2)));
          ++checked;
        }
    EXPECT_GT(checked, 100);
    EXPECT_LE(worst, 1e-10) << cutoff;
  }
}

TEST(CoreSmoothing, ConstantFieldWithHolesStaysConstant)
{
  const Dims d = { 22, 20, 19 };
  const int nc = 2;
  const double value[nc] = { 3.25, -1.5 };
  std::vector<double> v(Count(d) * nc);
  std::vector<unsigned char> mask(Count(d), 1);
  for (std::int64_t p = 0; p < Count(d); ++p)
  {
    v[p * nc] = value[0];
    v[p * nc + 1] = value[1];
  }
  std::mt19937_64 engine(7);
  std::int64_t missing = 0;
  auto knock = [&](std::int64_t p, int how) {
    if (!std::isfinite(v[p * nc]) || !std::isfinite(v[p * nc + 1]) || !mask[p])
      return;
    ++missing;
    if (how == 0)
      v[p * nc] = NaN; // one component is enough
    else if (how == 1)
      v[p * nc + 1] = std::numeric_limits<double>::infinity();
    else
      mask[p] = 0;
  };
  // Scattered holes (NaN, Inf, masked) ...
  for (int t = 0; t < 600; ++t)
  {
    knock(static_cast<std::int64_t>(engine() % static_cast<std::uint64_t>(Count(d))), t % 3);
  }
  // ... and a cube of side 2R + 3 with no valid point: its 3^3 middle points
  // have no valid neighbour in their box.
  const double sigma = 1.0, cutoff = 3.0;
  const std::int64_t r = ts::GaussianKernelRadius(sigma, cutoff);
  const std::int64_t side = 2 * r + 3, lo = 5;
  for (std::int64_t k = lo; k < lo + side; ++k)
    for (std::int64_t j = lo; j < lo + side; ++j)
      for (std::int64_t i = lo; i < lo + side; ++i)
        knock(Id(d, i, j, k), 0);
  GridRun run = RunGrid(d, nc, v, sigma, cutoff, mask.data());
  EXPECT_EQ(run.Result.MissingPoints, missing);

  // Brute force: a point is unfilled iff its box holds no valid point.
  auto valid = [&](std::int64_t p) {
    return mask[p] && std::isfinite(v[p * nc]) && std::isfinite(v[p * nc + 1]);
  };
  std::int64_t unfilled = 0;
  double worst = 0.0;
  for (std::int64_t k = 0; k < d[2]; ++k)
    for (std::int64_t j = 0; j < d[1]; ++j)
      for (std::int64_t i = 0; i < d[0]; ++i)
      {
        bool any = false;
        for (std::int64_t c = std::max<std::int64_t>(k - r, 0); c <= std::min(k + r, d[2] - 1) && !any; ++c)
          for (std::int64_t b = std::max<std::int64_t>(j - r, 0); b <= std::min(j + r, d[1] - 1) && !any; ++b)
            for (std::int64_t a = std::max<std::int64_t>(i - r, 0); a <= std::min(i + r, d[0] - 1) && !any; ++a)
              any = valid(Id(d, a, b, c));
        const std::int64_t p = Id(d, i, j, k);
        if (!any)
        {
          ++unfilled;
          EXPECT_TRUE(std::isnan(run.Values[p * nc]) && std::isnan(run.Values[p * nc + 1]));
          EXPECT_TRUE(std::isnan(run.Gain[p]));
          continue;
        }
        for (int c = 0; c < nc; ++c)
        {
          worst = std::max(worst, std::abs(run.Values[p * nc + c] - value[c]) / std::abs(value[c]));
        }
        EXPECT_GT(run.Gain[p], 0.0);
        EXPECT_LE(run.Gain[p], 1.0);
      }
  EXPECT_EQ(unfilled, 27);
  EXPECT_EQ(run.Result.UnfilledPoints, unfilled);
  // Holes included: constant up to rounding.
  EXPECT_LE(worst, 4 * std::numeric_limits<double>::epsilon());
  // The middle of the cube stays missing; its face points are filled.
  EXPECT_TRUE(std::isnan(run.Values[Id(d, lo + r + 1, lo + r + 1, lo + r + 1) * nc]));
  EXPECT_DOUBLE_EQ(run.Values[Id(d, lo, lo + r + 1, lo + r + 1) * nc], value[0]);
}

TEST(CoreSmoothing, WhiteNoiseVarianceMatchesTheGain)
{
  // Full size 96^3: the sample variance of the smoothed noise over the
  // interior has a relative standard error of about 1-3 % (its samples are
  // correlated over a few sigma); a fixed seed makes the test repeatable.
  const std::int64_t size = tstest::CoreTestScale() < 1.0 ? 64 : 96;
  const Dims d = { size, size, size };
  const std::vector<double> v = Noise(Count(d), 20240611);
  for (double sigma : { 1.0, 1.5, 2.0 })
  {
    const double cutoff = 3.0;
    const std::int64_t r = ts::GaussianKernelRadius(sigma, cutoff);
    GridRun run = RunGrid(d, 1, v, sigma, cutoff);
    double sum = 0, sum2 = 0, n = 0, gainWorst = 0;
    const double interiorGain = ts::GridInteriorNoiseGain(sigma, cutoff, 3);
    for (std::int64_t k = r; k < d[2] - r; ++k)
      for (std::int64_t j = r; j < d[1] - r; ++j)
        for (std::int64_t i = r; i < d[0] - r; ++i)
        {
          const std::int64_t q = Id(d, i, j, k);
          sum += run.Values[q];
          sum2 += run.Values[q] * run.Values[q];
          n += 1;
          gainWorst = std::max(gainWorst, std::abs(run.Gain[q] / interiorGain - 1.0));
        }
    const double mean = sum / n;
    const double variance = sum2 / n - mean * mean;
    const double predicted = ts::ContinuousNoiseGain(sigma, 3);
    std::printf("sigma %.1f: white-noise variance after smoothing %.6g, predicted (1/(2 sqrt(pi) sigma))^3 "
                "= %.6g (ratio %.4f), discrete truncated gain %.6g\n",
      sigma, variance, predicted, variance / predicted, interiorGain);
    // (Other seeds give ratios 0.99-1.02 to the discrete gain; this one is
    // among the high ones at sigma 2.)
    EXPECT_NEAR(variance / interiorGain, 1.0, 0.08) << sigma;
    EXPECT_NEAR(variance / predicted, 1.0, 0.08) << sigma;
    EXPECT_LE(gainWorst, 1e-12) << sigma;
    // Toward the boundary fewer points carry the weight: the gain grows.
    EXPECT_GT(run.Gain[Id(d, 0, d[1] / 2, d[2] / 2)], 1.5 * interiorGain);
    EXPECT_GT(run.Gain[0], 3.5 * interiorGain); // a corner: about 1.6^3 at sigma 1
  }
}

TEST(CoreSmoothing, TwoDimensionalGridIsSmoothedInTwoDimensions)
{
  const Dims d = { 30, 20, 1 };
  std::vector<double> v(Count(d));
  for (std::int64_t j = 0; j < d[1]; ++j)
    for (std::int64_t i = 0; i < d[0]; ++i)
      v[Id(d, i, j, 0)] = 2.0 + 0.5 * i - 0.25 * j;
  const double sigma = 1.25, cutoff = 3.0;
  const std::int64_t r = ts::GaussianKernelRadius(sigma, cutoff);
  GridRun run = RunGrid(d, 1, v, sigma, cutoff);
  for (std::int64_t j = r; j < d[1] - r; ++j)
    for (std::int64_t i = r; i < d[0] - r; ++i)
    {
      const std::int64_t q = Id(d, i, j, 0);
      EXPECT_NEAR(run.Values[q], v[q], 1e-12);
      EXPECT_NEAR(run.Gain[q], ts::GridInteriorNoiseGain(sigma, cutoff, 2), 1e-15);
    }
}

TEST(CoreSmoothing, ZeroWidthCopiesTheValidValues)
{
  const Dims d = { 5, 4, 3 };
  std::vector<double> v = Noise(Count(d) * 2, 3);
  v[7] = NaN;
  for (double sigma : { 0.0, 0.2 }) // 0.2 * 3 < 1: radius 0 as well
  {
    GridRun run = RunGrid(d, 2, v, sigma, 3.0);
    for (std::size_t q = 0; q < v.size(); ++q)
    {
      if (q / 2 == 3)
        EXPECT_TRUE(std::isnan(run.Values[q]));
      else
        EXPECT_EQ(run.Values[q], v[q]);
    }
    EXPECT_EQ(run.Gain[0], 1.0);
    EXPECT_EQ(run.Result.MissingPoints, 1);
    EXPECT_EQ(run.Result.UnfilledPoints, 1);
    GridRun points = RunPoints(GridPoints(d, 1.0), 2, v, sigma, 3.0);
    EXPECT_TRUE(SameBits(points.Values, run.Values));
  }
  GridRun alone = RunPoints(GridPoints(d, 1.0), 2, v, 1.0, 0.0);
  EXPECT_EQ(alone.Values[0], v[0]);
  EXPECT_EQ(alone.Gain[0], 1.0);
}

TEST(CoreSmoothing, PointSetAgreesWithTheGridOnARegularGrid)
{
  // The grid's kernel is a box, the point set's a ball: at Cutoff 6 the
  // weight between them is below 1e-7 of the total, at Cutoff 3 about 2 %.
  const Dims d = { 16, 14, 12 };
  const double h = 0.5; // world spacing: the point set's sigma is h times the grid's
  const int nc = 2;
  std::vector<double> v = Noise(Count(d) * nc, 11);
  std::vector<unsigned char> mask(Count(d), 1);
  for (std::int64_t p = 0; p < Count(d); p += 37)
    mask[p] = 0;
  v[5 * nc + 1] = NaN;
  const std::vector<double> xyz = GridPoints(d, h);
  const double sigma = 1.2;
  GridRun grid = RunGrid(d, nc, v, sigma, 6.0, mask.data());
  GridRun points = RunPoints(xyz, nc, v, sigma * h, 6.0, mask.data());
  EXPECT_EQ(grid.Result.MissingPoints, points.Result.MissingPoints);
  double worst = 0.0, gainWorst = 0.0;
  for (std::size_t q = 0; q < grid.Values.size(); ++q)
    worst = std::max(worst, std::abs(grid.Values[q] - points.Values[q]));
  for (std::size_t p = 0; p < grid.Gain.size(); ++p)
    gainWorst = std::max(gainWorst, std::abs(grid.Gain[p] / points.Gain[p] - 1.0));
  EXPECT_LE(worst, 1e-6);
  EXPECT_LE(gainWorst, 1e-6);

  GridRun grid3 = RunGrid(d, nc, v, sigma, 3.0, mask.data());
  GridRun points3 = RunPoints(xyz, nc, v, sigma * h, 3.0, mask.data());
  double worst3 = 0.0;
  for (std::size_t q = 0; q < grid3.Values.size(); ++q)
    worst3 = std::max(worst3, std::abs(grid3.Values[q] - points3.Values[q]));
  std::printf("grid (box) vs point set (ball) on a regular grid, unit noise: max |difference| %.3g at "
              "Cutoff 6, %.3g at Cutoff 3\n", worst, worst3);
  EXPECT_GT(worst3, 1e-3); // the shapes differ visibly at the default cutoff

  // A linear field is exact in the interior for both shapes.
  std::vector<double> lin(Count(d));
  for (std::int64_t p = 0; p < Count(d); ++p)
    lin[p] = 1.0 + 2.0 * xyz[3 * p] - 3.0 * xyz[3 * p + 1] + 0.5 * xyz[3 * p + 2];
  GridRun pl = RunPoints(xyz, 1, lin, sigma * h, 3.0);
  const std::int64_t r = ts::GaussianKernelRadius(sigma, 3.0);
  for (std::int64_t k = r; k < d[2] - r; ++k)
    for (std::int64_t j = r; j < d[1] - r; ++j)
      for (std::int64_t i = r; i < d[0] - r; ++i)
        EXPECT_NEAR(pl.Values[Id(d, i, j, k)], lin[Id(d, i, j, k)], 1e-12);
}

TEST(CoreSmoothing, PointSetEqualsBruteForce)
{
  std::mt19937_64 engine(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  struct Case
  {
    int N;
    double Scale[3];
    double Sigma;
  };
  // Dense; sparse in a huge box (the hash coarsens its bins); flat (z = 0).
  const Case cases[] = { { 500, { 3.0, 2.0, 1.0 }, 0.3 }, { 60, { 1000.0, 800.0, 900.0 }, 0.1 },
    { 300, { 2.0, 2.0, 0.0 }, 0.25 } };
  for (const Case& c : cases)
  {
    std::vector<double> xyz(3 * c.N);
    for (int i = 0; i < c.N; ++i)
      for (int a = 0; a < 3; ++a)
        xyz[3 * i + a] = c.Scale[a] * u(engine);
    // A few points coincide.
    for (int a = 0; a < 3; ++a)
      xyz[3 * 1 + a] = xyz[a];
    const int nc = 3;
    std::vector<double> v = Noise(c.N * nc, 5);
    v[4 * nc] = NaN;
    std::vector<unsigned char> mask(c.N, 1);
    mask[9] = 0;
    const double cutoff = 3.0;
    GridRun run = RunPoints(xyz, nc, v, c.Sigma, cutoff, mask.data());
    EXPECT_EQ(run.Result.MissingPoints, 2);
    std::int64_t unfilled = 0;
    for (int i = 0; i < c.N; ++i)
    {
      double a[nc] = { 0, 0, 0 }, m = 0, q = 0;
      for (int j = 0; j < c.N; ++j)
      {
        if (j == 4 || j == 9)
          continue;
        double r2 = 0;
        for (int t = 0; t < 3; ++t)
          r2 += (xyz[3 * j + t] - xyz[3 * i + t]) * (xyz[3 * j + t] - xyz[3 * i + t]);
        if (r2 > cutoff * cutoff * c.Sigma * c.Sigma)
          continue;
        const double w = std::exp(-r2 / (2 * c.Sigma * c.Sigma));
        for (int t = 0; t < nc; ++t)
          a[t] += w * v[j * nc + t];
        m += w;
        q += w * w;
      }
      if (m == 0)
      {
        ++unfilled;
        EXPECT_TRUE(std::isnan(run.Values[i * nc]));
        continue;
      }
      for (int t = 0; t < nc; ++t)
        EXPECT_NEAR(run.Values[i * nc + t], a[t] / m, 1e-12) << i;
      EXPECT_NEAR(run.Gain[i], q / (m * m), 1e-12) << i;
    }
    EXPECT_EQ(run.Result.UnfilledPoints, unfilled);
  }
}

TEST(CoreSmoothing, BitIdenticalForAnyThreadCount)
{
  // (Smaller under AddressSanitizer; odd sizes so that the ranges split unevenly.)
  const Dims d = tstest::CoreTestScale() < 1.0 ? Dims{ 23, 19, 13 } : Dims{ 37, 29, 23 };
  const int nc = 9;
  std::vector<double> v = Noise(Count(d) * nc, 17);
  v[100 * nc + 3] = NaN;
  const std::vector<double> xyz = GridPoints(d, 0.1);
  const GridRun g1 = RunGrid(d, nc, v, 1.3, 3.0, nullptr, ThreadFor{ 1 });
  const GridRun p1 = RunPoints(xyz, nc, v, 0.13, 3.0, nullptr, ThreadFor{ 1 });
  for (int threads : { 2, 3, 8 })
  {
    const GridRun g = RunGrid(d, nc, v, 1.3, 3.0, nullptr, ThreadFor{ threads });
    EXPECT_TRUE(SameBits(g.Values, g1.Values)) << threads;
    EXPECT_TRUE(SameBits(g.Gain, g1.Gain)) << threads;
    const GridRun p = RunPoints(xyz, nc, v, 0.13, 3.0, nullptr, ThreadFor{ threads });
    EXPECT_TRUE(SameBits(p.Values, p1.Values)) << threads;
    EXPECT_TRUE(SameBits(p.Gain, p1.Gain)) << threads;
  }
  const GridRun serial = RunGrid(d, nc, v, 1.3, 3.0);
  EXPECT_TRUE(SameBits(serial.Values, g1.Values));
}

TEST(CoreSmoothing, SubGridGivesTheSameBitsWhereItsBoxIsWhole)
{
  // What a distributed piece with R ghost layers relies on: a point whose
  // box lies in the sub-grid gets the same bits there as on the whole grid.
  const Dims d = { 26, 22, 20 };
  const int nc = 6;
  std::vector<double> v = Noise(Count(d) * nc, 23);
  v[Id(d, 12, 10, 9) * nc] = NaN;
  const double sigma = 1.0, cutoff = 3.0;
  const std::int64_t r = ts::GaussianKernelRadius(sigma, cutoff);
  const GridRun whole = RunGrid(d, nc, v, sigma, cutoff);
  const std::int64_t lo[3] = { 0, 4, 3 }, hi[3] = { 17, 21, 15 }; // inclusive; touches x = 0, y = 21
  const Dims s = { hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1 };
  std::vector<double> sub(Count(s) * nc);
  for (std::int64_t k = 0; k < s[2]; ++k)
    for (std::int64_t j = 0; j < s[1]; ++j)
      for (std::int64_t i = 0; i < s[0]; ++i)
        std::copy_n(&v[Id(d, i + lo[0], j + lo[1], k + lo[2]) * nc], nc, &sub[Id(s, i, j, k) * nc]);
  const GridRun part = RunGrid(s, nc, sub, sigma, cutoff);
  int compared = 0, differ = 0;
  for (std::int64_t k = 0; k < s[2]; ++k)
    for (std::int64_t j = 0; j < s[1]; ++j)
      for (std::int64_t i = 0; i < s[0]; ++i)
      {
        const std::int64_t g[3] = { i + lo[0], j + lo[1], k + lo[2] };
        const std::int64_t l[3] = { i, j, k };
        bool whole_box = true;
        for (int a = 0; a < 3; ++a)
        {
          whole_box = whole_box && (l[a] >= r || g[a] == l[a]) && (s[a] - 1 - l[a] >= r || g[a] == d[a] - 1);
        }
        const double* x = &part.Values[Id(s, i, j, k) * nc];
        const double* y = &whole.Values[Id(d, g[0], g[1], g[2]) * nc];
        if (whole_box)
        {
          ++compared;
          EXPECT_EQ(std::memcmp(x, y, nc * sizeof(double)), 0) << i << " " << j << " " << k;
        }
        else
        {
          differ += x[0] != y[0] ? 1 : 0;
        }
      }
  EXPECT_GT(compared, 500);
  EXPECT_GT(differ, 100); // near the cut the sub-grid alone differs
}

TEST(CoreSmoothing, FloatInputAndOutput)
{
  const Dims d = { 12, 10, 8 };
  std::vector<float> v(Count(d) * 3);
  for (std::size_t q = 0; q < v.size(); ++q)
    v[q] = static_cast<float>(q % 7) - 2.5f;
  v[0] = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> out(v.size());
  ts::GaussianSmoothingResult result;
  ts::GaussianSmoothingParameters p;
  EXPECT_EQ(ts::SmoothGrid(d, 3, v.data(), nullptr, p, out.data(), nullptr, result), "");
  EXPECT_EQ(result.MissingPoints, 1);
  EXPECT_EQ(result.UnfilledPoints, 0);
  std::vector<double> vd(v.begin(), v.end());
  GridRun ref = RunGrid(d, 3, vd, 1.0, 3.0);
  for (std::size_t q = 0; q < v.size(); ++q)
    EXPECT_EQ(out[q], static_cast<float>(ref.Values[q]));
}

TEST(CoreSmoothing, ProgressAndAbort)
{
  const Dims d = { 20, 20, 20 };
  std::vector<double> v = Noise(Count(d), 1), out(Count(d));
  ts::GaussianSmoothingParameters p;
  ts::GaussianSmoothingResult result;
  std::vector<double> seen;
  auto record = [&](double f) {
    seen.push_back(f);
    return false;
  };
  EXPECT_EQ(ts::SmoothGrid(d, 1, v.data(), nullptr, p, out.data(), nullptr, result,
              ts::SmoothingSerialFor(), record), "");
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_NEAR(seen.back(), 1.0, 1e-12);
  EXPECT_FALSE(result.Aborted);
  auto stop = [](double) { return true; };
  EXPECT_EQ(ts::SmoothGrid(d, 1, v.data(), nullptr, p, out.data(), nullptr, result,
              ts::SmoothingSerialFor(), stop), "");
  EXPECT_TRUE(result.Aborted);
  const std::vector<double> xyz = GridPoints(d, 1.0);
  EXPECT_EQ(ts::SmoothPoints(Count(d), xyz.data(), 1, v.data(), nullptr, p, out.data(), nullptr,
              result, ts::SmoothingSerialFor(), stop), "");
  EXPECT_TRUE(result.Aborted);
}

TEST(CoreSmoothing, BadInput)
{
  std::vector<double> v(8, 1.0), out(8);
  ts::GaussianSmoothingParameters p;
  ts::GaussianSmoothingResult result;
  const Dims d = { 2, 2, 2 };
  EXPECT_NE(ts::SmoothGrid(Dims{ 0, 2, 2 }, 1, v.data(), nullptr, p, out.data(), nullptr, result)
              .find("dimensions"), std::string::npos);
  EXPECT_NE(ts::SmoothGrid(d, 0, v.data(), nullptr, p, out.data(), nullptr, result).find("components"),
    std::string::npos);
  EXPECT_NE(ts::SmoothGrid(d, 1, static_cast<const double*>(nullptr), nullptr, p, out.data(), nullptr,
              result).find("null"), std::string::npos);
  p.StandardDeviation = -1.0;
  EXPECT_NE(ts::SmoothGrid(d, 1, v.data(), nullptr, p, out.data(), nullptr, result).find("standard deviation"),
    std::string::npos);
  p.StandardDeviation = 1.0;
  p.Cutoff = NaN;
  EXPECT_NE(ts::SmoothGrid(d, 1, v.data(), nullptr, p, out.data(), nullptr, result).find("cutoff"),
    std::string::npos);
  p.Cutoff = 3.0;
  std::vector<double> xyz = GridPoints(d, 1.0);
  xyz[5] = std::numeric_limits<double>::infinity();
  EXPECT_NE(ts::SmoothPoints(8, xyz.data(), 1, v.data(), nullptr, p, out.data(), nullptr, result)
              .find("point 1 has a non-finite coordinate"), std::string::npos);
  EXPECT_NE(ts::SmoothPoints(8, static_cast<const double*>(nullptr), 1, v.data(), nullptr, p, out.data(),
              nullptr, result).find("coordinates"), std::string::npos);
  // No points: nothing to do, no error.
  EXPECT_EQ(ts::SmoothPoints(0, xyz.data(), 1, v.data(), nullptr, p, out.data(), nullptr, result), "");
  // Every value missing: all NaN, not an error (the caller decides).
  std::vector<double> nan(8, NaN);
  EXPECT_EQ(ts::SmoothGrid(d, 1, nan.data(), nullptr, p, out.data(), nullptr, result), "");
  EXPECT_EQ(result.MissingPoints, 8);
  EXPECT_EQ(result.UnfilledPoints, 8);
}
