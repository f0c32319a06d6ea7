/**
 * @file tsGaussianSmoothing.h
 * @brief Gaussian smoothing of a point field with any number of components
 * (tensors, vectors, scalars) by normalized convolution, on a structured
 * index grid or on an unstructured point set: the field analysed at a scale
 * (real data, thesis 6.4). VTK-free C++17, header-only.
 *
 * Normalized convolution: every output tuple is
 *
 *     u_i = sum_j w_ij m_j v_j / sum_j w_ij m_j,   w_ij = exp(-r_ij^2 / (2 s^2)),
 *
 * over the points j within the cutoff of i, with m_j = 1 for a valid input
 * point and 0 for a missing one (a non-finite component, or masked out by
 * the caller). Missing points and the outside of the domain carry no weight,
 * so holes and boundaries are not pulled toward zero; a point with no valid
 * point within the cutoff is left missing (NaN in every component).
 *
 * The white-noise gain of point i is g_i = sum_j (w_ij m_j)^2 / (sum_j w_ij m_j)^2,
 * the variance of u_i when the valid v_j are uncorrelated with unit variance.
 * In the interior of a grid it is close to the continuous value
 * (1 / (2 sqrt(pi) s))^d in d dimensions (ContinuousNoiseGain): for s >= 1
 * and the default cutoff the truncated discrete kernel's gain
 * (GridInteriorNoiseGain) is 0 to 1.5 % higher in 3D; it grows toward
 * boundaries and holes (about 1.6^3 times at a corner for s = 1).
 *
 * Grids (SmoothGrid): s in index units; separable passes along x, y, z with
 * the 1D kernel truncated at |k| <= floor(Cutoff s), i.e. a box of
 * (2R + 1)^d points. The sums w m v, w m and w^2 m are carried through the
 * passes and divided at the end, which makes the separable result the exact
 * normalized convolution with the product kernel over that box.
 *
 * Point sets (SmoothPoints): s a world length; the points within the ball
 * r <= Cutoff s, found with a uniform grid hash. On a regular grid this
 * differs from SmoothGrid only by the weight between the ball and the box
 * (about 2 % of the kernel's mass at Cutoff 3, below 1e-7 at Cutoff 6).
 *
 * Every output value is summed by one thread in a fixed order, so the result
 * is bit-identical for any thread count and for any split of the work; a
 * grid point whose box lies inside a sub-grid (a distributed piece with
 * enough ghost layers) gets the same bits on the sub-grid as on the whole.
 */
#ifndef tsGaussianSmoothing_h
#define tsGaussianSmoothing_h

#include "tsHugePages.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace tensorscope
{

/// Runs f(begin, end) once: the default parallel loop of the smoothing. A
/// replacement (e.g. over vtkSMPTools) calls f on disjoint sub-ranges that
/// cover [begin, end), from any threads; the result does not depend on it.
struct SmoothingSerialFor
{
  template <class F>
  void operator()(std::int64_t begin, std::int64_t end, F&& f) const
  {
    if (begin < end)
    {
      f(begin, end);
    }
  }
};

/// What to compute.
struct GaussianSmoothingParameters
{
  /// s: index units for SmoothGrid, a world length for SmoothPoints; 0
  /// returns the valid input values unchanged. Default 1.
  double StandardDeviation = 1.0;
  /// The kernel ends at Cutoff * s (in standard deviations). Default 3.
  double Cutoff = 3.0;
};

/// Counts of one run. The smoothed values (and gains) go to caller buffers.
struct GaussianSmoothingResult
{
  std::int64_t MissingPoints = 0;  ///< input points with m = 0
  std::int64_t UnfilledPoints = 0; ///< output points left NaN (no valid neighbour)
  bool Aborted = false;            ///< the progress callback asked to stop
};

/// Half-width in samples of the grid kernel: floor(cutoff * sigma) (0 for
/// sigma = 0 or cutoff = 0).
inline std::int64_t GaussianKernelRadius(double sigma, double cutoff)
{
  const double r = std::floor(cutoff * sigma);
  return r > 0.0 ? static_cast<std::int64_t>(std::min(r, 1e15)) : 0;
}

/// Unnormalized 1D weights exp(-k^2 / (2 sigma^2)), k = 0..radius (just {1}
/// for a zero radius); normalization happens per point.
inline std::vector<double> GaussianKernel(double sigma, std::int64_t radius)
{
  std::vector<double> w(static_cast<std::size_t>(std::max<std::int64_t>(radius, 0)) + 1, 1.0);
  for (std::size_t k = 1; k < w.size(); ++k)
  {
    const double x = static_cast<double>(k) / sigma;
    w[k] = std::exp(-0.5 * x * x);
  }
  return w;
}

/// White-noise gain of the untruncated continuous Gaussian of standard
/// deviation @p sigma (in sample spacings) in @p dimension dimensions:
/// (1 / (2 sqrt(pi) sigma))^dimension.
inline double ContinuousNoiseGain(double sigma, int dimension)
{
  const double pi = 3.14159265358979323846;
  return std::pow(1.0 / (2.0 * std::sqrt(pi) * sigma), dimension);
}

/// White-noise gain of SmoothGrid at a point whose whole box is valid:
/// (sum_k w_k^2 / (sum_k w_k)^2)^dimension over |k| <= GaussianKernelRadius.
inline double GridInteriorNoiseGain(double sigma, double cutoff, int dimension)
{
  const std::vector<double> w = GaussianKernel(sigma, GaussianKernelRadius(sigma, cutoff));
  double s1 = w[0], s2 = w[0] * w[0];
  for (std::size_t k = 1; k < w.size(); ++k)
  {
    s1 += 2.0 * w[k];
    s2 += 2.0 * w[k] * w[k];
  }
  return std::pow(s2 / (s1 * s1), dimension);
}

namespace detail
{

/// Checks shared by both entry points; empty when fine.
inline std::string CheckSmoothingInput(std::int64_t n, int components, const void* values,
  const void* smoothed, const GaussianSmoothingParameters& p)
{
  if (components < 1)
  {
    return "the number of components must be at least 1 (got " + std::to_string(components) + ")";
  }
  if (n < 0)
  {
    return "the number of points is negative";
  }
  if (n > 0 && (!values || !smoothed))
  {
    return "the input values and the output buffer must not be null";
  }
  if (!(p.StandardDeviation >= 0.0) || !std::isfinite(p.StandardDeviation))
  {
    return "the standard deviation must be finite and >= 0";
  }
  if (!(p.Cutoff >= 0.0) || !std::isfinite(p.Cutoff))
  {
    return "the cutoff must be finite and >= 0";
  }
  return {};
}

/// Resizes @p buffer to @p size uninitialised doubles (huge pages when large;
/// every entry is written, in parallel, before it is read). False when out
/// of memory.
inline bool AllocateWork(UninitializedLargeVector<double>& buffer, std::int64_t size)
{
  try
  {
    buffer.resize(static_cast<std::size_t>(size));
  }
  catch (const std::bad_alloc&)
  {
    return false;
  }
  catch (const std::length_error&)
  {
    return false;
  }
  return true;
}

/// The error message of a failed AllocateWork.
inline std::string OutOfMemory(std::int64_t doubles)
{
  return "out of memory: the smoothing needs " +
    std::to_string(static_cast<long long>(doubles * 8 / (1 << 20)) + 1) + " MiB of work space";
}

/// m_i: the caller's mask (nonzero = usable, null = all) and every component finite.
template <class T>
bool IsValidPoint(const T* values, const unsigned char* mask, std::int64_t i, int nc)
{
  if (mask && !mask[i])
  {
    return false;
  }
  const T* v = values + i * nc;
  for (int c = 0; c < nc; ++c)
  {
    if (!std::isfinite(static_cast<double>(v[c])))
    {
      return false;
    }
  }
  return true;
}

/// Runs @p work(begin, end) over [0, n) in about 16 blocks, each through
/// @p parallelFor, reporting progress as @p base + @p span * done / n between
/// blocks. False when the callback asked to stop.
template <class For, class F>
bool ForInBlocks(std::int64_t n, const For& parallelFor, const std::function<bool(double)>& progress,
  double base, double span, F&& work)
{
  const std::int64_t block = std::max<std::int64_t>(1, (n + 15) / 16);
  for (std::int64_t start = 0; start < n; start += block)
  {
    const std::int64_t stop = std::min(n, start + block);
    parallelFor(start, stop, work);
    if (progress && progress(base + span * static_cast<double>(stop) / static_cast<double>(n)))
    {
      return false;
    }
  }
  return true;
}

/**
 * One 1D pass, in place, along a line of @p length units at @p unitStride
 * doubles from each other; a unit is @p points consecutive grid points of
 * @p channels doubles each. The last channel uses the gain kernel @p w2 when
 * @p hasGain, every other channel @p w. Per value: w_0 x_t, then for
 * d = 1..R, w_d times the neighbours present at t - d and t + d (their sum
 * when both are); the same bits wherever the neighbours are the same.
 * @p scratch holds a copy of the line.
 */
inline void ConvolveLine(double* base, std::int64_t length, std::int64_t points,
  std::int64_t unitStride, int channels, bool hasGain, const std::vector<double>& w,
  const std::vector<double>& w2, std::vector<double>& scratch)
{
  const std::int64_t radius = static_cast<std::int64_t>(w.size()) - 1;
  const std::int64_t width = points * channels;
  const int plain = hasGain ? channels - 1 : channels;
  scratch.resize(static_cast<std::size_t>(length * width));
  for (std::int64_t t = 0; t < length; ++t)
  {
    std::copy_n(base + t * unitStride, width, scratch.data() + t * width);
  }
  for (std::int64_t t = 0; t < length; ++t)
  {
    double* out = base + t * unitStride;
    const double* centre = scratch.data() + t * width;
    for (std::int64_t x = 0; x < points; ++x)
    {
      for (int q = 0; q < plain; ++q)
      {
        out[x * channels + q] = w[0] * centre[x * channels + q];
      }
      if (hasGain)
      {
        out[x * channels + plain] = w2[0] * centre[x * channels + plain];
      }
    }
    const std::int64_t reach = std::min(radius, std::max(t, length - 1 - t));
    for (std::int64_t d = 1; d <= reach; ++d)
    {
      const bool below = t - d >= 0, above = t + d < length;
      const double* lo = centre - d * width;
      const double* hi = centre + d * width;
      const double wd = w[d], w2d = w2[d];
      // q == plain is the gain channel (never reached without gain).
      if (below && above)
      {
        for (std::int64_t o = 0; o < width; o += channels)
        {
          for (int q = 0; q < channels; ++q)
          {
            out[o + q] += (q == plain ? w2d : wd) * (lo[o + q] + hi[o + q]);
          }
        }
      }
      else
      {
        const double* one = below ? lo : hi;
        for (std::int64_t o = 0; o < width; o += channels)
        {
          for (int q = 0; q < channels; ++q)
          {
            out[o + q] += (q == plain ? w2d : wd) * one[o + q];
          }
        }
      }
    }
  }
}

/// u = A / M (NaN where M = 0) and g = Q / M^2 from the work buffer's
/// channels (A: 0..nc-1, M: nc, Q: nc + 1).
template <class U, class For>
bool FinishSmoothing(std::int64_t n, int nc, int channels, const double* work,
  U* smoothed, double* gain, const For& parallelFor, const std::function<bool(double)>& progress,
  double base, GaussianSmoothingResult& result)
{
  std::atomic<std::int64_t> unfilled{ 0 };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool ok = ForInBlocks(n, parallelFor, progress, base, 1.0 - base,
    [&](std::int64_t begin, std::int64_t end) {
      std::int64_t local = 0;
      for (std::int64_t i = begin; i < end; ++i)
      {
        const double* a = work + i * channels;
        const double m = a[nc];
        U* u = smoothed + i * nc;
        if (m > 0.0)
        {
          for (int c = 0; c < nc; ++c)
          {
            u[c] = static_cast<U>(a[c] / m);
          }
        }
        else
        {
          ++local;
          std::fill_n(u, nc, static_cast<U>(nan));
        }
        if (gain)
        {
          gain[i] = m > 0.0 ? a[nc + 1] / (m * m) : nan;
        }
      }
      unfilled += local;
    });
  result.UnfilledPoints = unfilled.load();
  result.Aborted = !ok;
  return ok;
}

} // namespace detail

/**
 * Smooths a field on a structured grid of @p dims points (x fastest, then y,
 * then z; an axis with one point is not smoothed, so 2D and 1D grids are
 * smoothed in their own dimension). @p values holds @p components values per
 * point (T: float or double); @p mask, when not null, is one byte per point,
 * 0 for points to leave out. Writes the smoothed tuples to @p smoothed
 * (components per point; NaN where no valid point is within the box) and,
 * when @p gain is not null, the white-noise gain per point (NaN there too).
 * @p progress(fraction) is called between blocks of work on the calling
 * thread; returning true stops the run (result.Aborted, outputs undefined).
 * Returns an empty string, or a sentence naming what is wrong with the input.
 *
 * Memory: one work buffer of (components + 1, + 1 with gain) doubles per
 * point besides the caller's buffers.
 */
template <class T, class U, class For = SmoothingSerialFor>
std::string SmoothGrid(const std::array<std::int64_t, 3>& dims, int components, const T* values,
  const unsigned char* mask, const GaussianSmoothingParameters& parameters, U* smoothed, double* gain,
  GaussianSmoothingResult& result, const For& parallelFor = For(),
  const std::function<bool(double)>& progress = {})
{
  result = GaussianSmoothingResult();
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
  {
    return "the grid dimensions must be at least 1 (got " + std::to_string(dims[0]) + " x " +
      std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + ")";
  }
  const std::int64_t n = dims[0] * dims[1] * dims[2];
  std::string problem = detail::CheckSmoothingInput(n, components, values, smoothed, parameters);
  if (!problem.empty())
  {
    return problem;
  }
  const int nc = components;
  const bool hasGain = gain != nullptr;
  const int channels = nc + (hasGain ? 2 : 1);
  const double sigma = parameters.StandardDeviation;
  const std::int64_t longest = std::max({ dims[0], dims[1], dims[2] });
  // No neighbour lies beyond the longest axis: a wider kernel adds nothing.
  const std::int64_t radius =
    std::min(GaussianKernelRadius(sigma, parameters.Cutoff), longest - 1);
  const std::vector<double> w = GaussianKernel(sigma, radius);
  std::vector<double> w2(w.size());
  for (std::size_t k = 0; k < w.size(); ++k)
  {
    w2[k] = w[k] * w[k];
  }

  // Passes: initialisation, one per smoothed axis, the division.
  int axes = 0;
  for (int a = 0; a < 3; ++a)
  {
    axes += (dims[a] > 1 && radius > 0) ? 1 : 0;
  }
  const double span = 1.0 / (axes + 2);

  // ---- work buffer: m v, m (and m again for the gain's w^2 sums)
  UninitializedLargeVector<double> work;
  if (!detail::AllocateWork(work, n * channels))
  {
    return detail::OutOfMemory(n * channels);
  }
  std::atomic<std::int64_t> missing{ 0 };
  bool ok = detail::ForInBlocks(n, parallelFor, progress, 0.0, span,
    [&](std::int64_t begin, std::int64_t end) {
      std::int64_t local = 0;
      for (std::int64_t i = begin; i < end; ++i)
      {
        double* a = work.data() + i * channels;
        const bool valid = detail::IsValidPoint(values, mask, i, nc);
        local += valid ? 0 : 1;
        for (int c = 0; c < nc; ++c)
        {
          a[c] = valid ? static_cast<double>(values[i * nc + c]) : 0.0;
        }
        a[nc] = valid ? 1.0 : 0.0;
        if (gain)
        {
          a[nc + 1] = a[nc];
        }
      }
      missing += local;
    });
  result.MissingPoints = missing.load();
  if (!ok)
  {
    result.Aborted = true;
    return {};
  }

  // ---- separable passes. Along x a line is contiguous; along y and z a line
  // is a run of "units", each a block of up to 32 consecutive x-points (all
  // their channels), so that the inner loops read contiguous memory.
  const std::int64_t nx = dims[0], ny = dims[1], nz = dims[2];
  const std::int64_t xBlock = 32;
  const std::int64_t xBlocks = (nx + xBlock - 1) / xBlock;
  int pass = 1;
  for (int axis = 0; axis < 3 && radius > 0; ++axis)
  {
    if (dims[axis] == 1)
    {
      continue;
    }
    std::int64_t lines = 0;
    if (axis == 0)
    {
      lines = ny * nz;
    }
    else
    {
      lines = xBlocks * (axis == 1 ? nz : ny);
    }
    ok = detail::ForInBlocks(lines, parallelFor, progress, span * pass, span,
      [&](std::int64_t begin, std::int64_t end) {
        std::vector<double> scratch;
        for (std::int64_t line = begin; line < end; ++line)
        {
          if (axis == 0)
          {
            double* base = work.data() + line * nx * channels;
            detail::ConvolveLine(base, nx, 1, channels, channels, hasGain, w, w2, scratch);
            continue;
          }
          const std::int64_t xb = line % xBlocks, other = line / xBlocks;
          const std::int64_t x0 = xb * xBlock;
          const std::int64_t width = std::min(xBlock, nx - x0);
          if (axis == 1)
          {
            // along y at z = other
            double* base = work.data() + (other * ny * nx + x0) * channels;
            detail::ConvolveLine(
              base, ny, width, nx * channels, channels, hasGain, w, w2, scratch);
          }
          else
          {
            // along z at y = other
            double* base = work.data() + (other * nx + x0) * channels;
            detail::ConvolveLine(
              base, nz, width, nx * ny * channels, channels, hasGain, w, w2, scratch);
          }
        }
      });
    if (!ok)
    {
      result.Aborted = true;
      return {};
    }
    ++pass;
  }

  detail::FinishSmoothing(
    n, nc, channels, work.data(), smoothed, gain, parallelFor, progress, span * pass, result);
  return {};
}

/**
 * Smooths a field on an unstructured set of @p n points (@p points: x, y, z
 * per point) with the ball r <= Cutoff s around each point (s a world
 * length). Values, mask, outputs, progress and the return value as for
 * SmoothGrid. Neighbours are found with a uniform grid hash of about half
 * the cutoff radius (at most 2n + 64 bins; coarser when the points are
 * sparse in their bounding box); each point sums them bin by bin in a fixed
 * order, points of a bin in increasing index. A zero radius (s or Cutoff 0)
 * keeps every valid value as it is (coincident points are not averaged).
 * Memory: (2 components + 2, + 1 with gain) doubles and 3 indices per point.
 */
template <class T, class U, class For = SmoothingSerialFor>
std::string SmoothPoints(std::int64_t n, const double* points, int components, const T* values,
  const unsigned char* mask, const GaussianSmoothingParameters& parameters, U* smoothed, double* gain,
  GaussianSmoothingResult& result, const For& parallelFor = For(),
  const std::function<bool(double)>& progress = {})
{
  result = GaussianSmoothingResult();
  std::string problem = detail::CheckSmoothingInput(n, components, values, smoothed, parameters);
  if (problem.empty() && n > 0 && !points)
  {
    problem = "the point coordinates must not be null";
  }
  if (!problem.empty())
  {
    return problem;
  }
  double lo[3] = { 0, 0, 0 }, hi[3] = { 0, 0, 0 };
  for (std::int64_t i = 0; i < n; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      const double x = points[3 * i + a];
      if (!std::isfinite(x))
      {
        return "point " + std::to_string(i) + " has a non-finite coordinate";
      }
      lo[a] = i == 0 ? x : std::min(lo[a], x);
      hi[a] = i == 0 ? x : std::max(hi[a], x);
    }
  }
  const int nc = components;
  const int channels = nc + (gain ? 2 : 1);
  const double sigma = parameters.StandardDeviation;
  const double radius = parameters.Cutoff * sigma;
  const double radius2 = radius * radius;
  const double inverse2 = radius > 0.0 ? 1.0 / (2.0 * sigma * sigma) : 0.0;

  // ---- m v and m per point (as in SmoothGrid), read by the sums
  UninitializedLargeVector<double> input, work;
  if (!detail::AllocateWork(input, n * (nc + 1)) || !detail::AllocateWork(work, n * channels))
  {
    return detail::OutOfMemory(n * (nc + 1 + channels));
  }
  std::atomic<std::int64_t> missing{ 0 };
  bool ok = detail::ForInBlocks(n, parallelFor, progress, 0.0, 0.1,
    [&](std::int64_t begin, std::int64_t end) {
      std::int64_t local = 0;
      for (std::int64_t i = begin; i < end; ++i)
      {
        double* a = input.data() + i * (nc + 1);
        const bool valid = detail::IsValidPoint(values, mask, i, nc);
        local += valid ? 0 : 1;
        for (int c = 0; c < nc; ++c)
        {
          a[c] = valid ? static_cast<double>(values[i * nc + c]) : 0.0;
        }
        a[nc] = valid ? 1.0 : 0.0;
      }
      missing += local;
    });
  result.MissingPoints = missing.load();
  if (!ok)
  {
    result.Aborted = true;
    return {};
  }

  // ---- uniform grid hash: bins of size h; the neighbours of a point lie in
  // the bins within `reach` of its own (h * reach >= radius). Half the
  // radius by default (a search volume of 5^3 / 8 radius^3 instead of 27),
  // coarser where that would give more than about 2n bins. A zero radius
  // (sigma or cutoff 0) leaves every valid point alone: one bin, reach 0,
  // and the point itself as its only neighbour.
  int reach = 0;
  double h = 1.0;
  std::int64_t bins[3] = { 1, 1, 1 };
  if (radius > 0.0)
  {
    reach = 2;
    h = radius / reach;
    const double maximumBins = 2.0 * static_cast<double>(n) + 64.0;
    for (;;)
    {
      double total = 1.0;
      for (int a = 0; a < 3; ++a)
      {
        total *= std::floor((hi[a] - lo[a]) / h) + 1.0;
      }
      if (total <= maximumBins)
      {
        break;
      }
      h *= std::max(1.01, std::cbrt(total / maximumBins));
      reach = static_cast<int>(std::ceil(radius / h));
    }
    for (int a = 0; a < 3; ++a)
    {
      bins[a] = static_cast<std::int64_t>(std::floor((hi[a] - lo[a]) / h)) + 1;
    }
  }
  auto binOf = [&](std::int64_t i, int a) -> std::int64_t {
    if (bins[a] == 1)
    {
      return 0;
    }
    const std::int64_t b = static_cast<std::int64_t>(std::floor((points[3 * i + a] - lo[a]) / h));
    return std::min(std::max<std::int64_t>(b, 0), bins[a] - 1);
  };
  const std::int64_t binCount = bins[0] * bins[1] * bins[2];
  std::vector<std::int64_t> first(static_cast<std::size_t>(binCount) + 1, 0);
  std::vector<std::int64_t> sorted(static_cast<std::size_t>(n));
  if (radius > 0.0)
  {
    std::vector<std::int64_t> binIndex(static_cast<std::size_t>(n));
    for (std::int64_t i = 0; i < n; ++i)
    {
      binIndex[i] = binOf(i, 0) + bins[0] * (binOf(i, 1) + bins[1] * binOf(i, 2));
      ++first[binIndex[i] + 1];
    }
    for (std::int64_t b = 0; b < binCount; ++b)
    {
      first[b + 1] += first[b];
    }
    std::vector<std::int64_t> fill(first.begin(), first.end() - 1);
    for (std::int64_t i = 0; i < n; ++i)
    {
      sorted[fill[binIndex[i]]++] = i; // increasing index within a bin
    }
  }

  // ---- sums per point (A, M, Q as in SmoothGrid), then the division
  ok = detail::ForInBlocks(n, parallelFor, progress, 0.1, 0.8,
    [&](std::int64_t begin, std::int64_t end) {
      for (std::int64_t i = begin; i < end; ++i)
      {
        double* acc = work.data() + i * channels;
        std::fill_n(acc, channels, 0.0);
        if (radius == 0.0)
        {
          const double* a = input.data() + i * (nc + 1);
          std::copy_n(a, nc + 1, acc);
          if (gain)
          {
            acc[nc + 1] = a[nc];
          }
          continue;
        }
        const double* p = points + 3 * i;
        std::int64_t b[3];
        for (int a = 0; a < 3; ++a)
        {
          b[a] = binOf(i, a);
        }
        for (std::int64_t bz = std::max<std::int64_t>(b[2] - reach, 0);
             bz <= std::min(b[2] + reach, bins[2] - 1); ++bz)
        {
          for (std::int64_t by = std::max<std::int64_t>(b[1] - reach, 0);
               by <= std::min(b[1] + reach, bins[1] - 1); ++by)
          {
            for (std::int64_t bx = std::max<std::int64_t>(b[0] - reach, 0);
                 bx <= std::min(b[0] + reach, bins[0] - 1); ++bx)
            {
              const std::int64_t bin = bx + bins[0] * (by + bins[1] * bz);
              for (std::int64_t s = first[bin]; s < first[bin + 1]; ++s)
              {
                const std::int64_t j = sorted[s];
                const double* a = input.data() + j * (nc + 1);
                if (a[nc] == 0.0)
                {
                  continue;
                }
                const double* q = points + 3 * j;
                const double dx = q[0] - p[0], dy = q[1] - p[1], dz = q[2] - p[2];
                const double r2 = dx * dx + dy * dy + dz * dz;
                if (r2 > radius2)
                {
                  continue;
                }
                const double wj = std::exp(-r2 * inverse2);
                for (int c = 0; c < nc; ++c)
                {
                  acc[c] += wj * a[c];
                }
                acc[nc] += wj;
                if (gain)
                {
                  acc[nc + 1] += wj * wj;
                }
              }
            }
          }
        }
      }
    });
  if (!ok)
  {
    result.Aborted = true;
    return {};
  }
  detail::FinishSmoothing(
    n, nc, channels, work.data(), smoothed, gain, parallelFor, progress, 0.9, result);
  return {};
}

} // namespace tensorscope

#endif
