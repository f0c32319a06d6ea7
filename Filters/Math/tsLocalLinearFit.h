/**
 * @file tsLocalLinearFit.h
 * @brief Derivatives of a sampled field at a scale: the Gaussian-weighted
 * least-squares linear fit around every point (first-order normalized
 * convolution, Knutsson and Westin 1993), on a structured grid or over given
 * neighbourhoods. VTK-free C++17, header-only.
 *
 * At a point x0 the fit minimizes sum_j w_j m_j (v_j - a - b . (x_j - x0))^2
 * with Gaussian weights w_j = exp(-|x_j - x0|^2 / (2 s^2)) and m_j = 1 for
 * valid samples, 0 for missing ones (NaN, masked). b is the gradient at scale
 * s, a the first-order smoothed value. Unlike smoothing then differencing it
 * is exact for linear fields everywhere, at the domain's boundary and around
 * holes too, so walls and masked regions bias neither the gradient nor the
 * topology computed from it; for white noise it averages over about
 * (2 sqrt(pi) s)^3 samples.
 *
 * Grids (FitGrid): s in index units, the kernel truncated to the box
 * |offset_k| <= floor(cutoff s). The 4x4 normal equations need the weighted
 * moments of m of degree <= 2 (10) and those of m v of degree <= 1 (4 per
 * component); with the product kernel every moment is a separable
 * correlation, computed in three 1D passes. Results are in index space: the
 * caller multiplies by the inverse of the grid's Jacobian (for image data its
 * axes; for curvilinear grids the fit of the coordinates themselves, the same
 * operator, so the chain rule is exact for fields linear in space).
 * Points whose valid neighbours do not span three dimensions get NaN.
 */
#ifndef tsLocalLinearFit_h
#define tsLocalLinearFit_h

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace tensorscope
{
namespace fit
{

/// Half-width of the grid kernel: floor(cutoff s), at least 1 for s > 0.
inline std::int64_t KernelRadius(double sigma, double cutoff)
{
  const double r = std::floor(cutoff * sigma);
  return sigma > 0.0 ? std::max<std::int64_t>(1, static_cast<std::int64_t>(std::min(r, 1e6))) : 0;
}

namespace detail
{
// Moment orders (x, y, z) of the 10 mask channels and the 4 value channels.
constexpr int MaskOrders[10][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
  { 2, 0, 0 }, { 0, 2, 0 }, { 0, 0, 2 }, { 1, 1, 0 }, { 1, 0, 1 }, { 0, 1, 1 } };
constexpr int ValueOrders[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };

/// line[t] = sum_{|d| <= R, 0 <= t + d < n} w(d) d^order line[t + d], in
/// place along a line of @p n values @p stride apart (@p scratch: a copy).
inline void CorrelateLine(double* line, std::int64_t n, std::int64_t stride,
  const std::vector<double>* kernels, int order, std::vector<double>& scratch)
{
  const std::vector<double>& k = kernels[order]; // k[d + R]
  const std::int64_t radius = static_cast<std::int64_t>(k.size() / 2);
  scratch.resize(static_cast<std::size_t>(n));
  for (std::int64_t t = 0; t < n; ++t)
  {
    scratch[t] = line[t * stride];
  }
  for (std::int64_t t = 0; t < n; ++t)
  {
    const std::int64_t lo = std::max<std::int64_t>(-radius, -t);
    const std::int64_t hi = std::min<std::int64_t>(radius, n - 1 - t);
    double s = 0.0;
    for (std::int64_t d = lo; d <= hi; ++d)
    {
      s += k[d + radius] * scratch[t + d];
    }
    line[t * stride] = s;
  }
}
} // namespace detail

/**
 * The Gaussian-weighted linear fit of a structured grid field (see the file
 * comment). @p dims points (x fastest), @p components values per point in
 * @p values (n x components), @p mask one byte per point (null: all valid;
 * values that are not finite are missing anyway). Writes @p gradient
 * (n x components x 3: d/di, d/dj, d/dk of each component, index units) and,
 * when not null, @p value (n x components, the fitted value). @p parallelFor
 * (begin, end, f) runs f over sub-ranges; each output is computed by one
 * thread in a fixed order, so the result does not depend on it.
 */
template <class For>
void FitGrid(const std::array<std::int64_t, 3>& dims, int components, const double* values,
  const unsigned char* mask, double sigma, double cutoff, double* gradient, double* value,
  const For& parallelFor)
{
  const std::int64_t n = dims[0] * dims[1] * dims[2];
  const int nc = components;
  const int channels = 10 + 4 * nc;
  const std::int64_t radius = KernelRadius(sigma, cutoff);
  std::vector<double> kernels[3];
  for (int o = 0; o < 3; ++o)
  {
    kernels[o].resize(static_cast<std::size_t>(2 * radius + 1));
    for (std::int64_t d = -radius; d <= radius; ++d)
    {
      const double x = double(d);
      kernels[o][d + radius] = std::exp(-0.5 * x * x / (sigma * sigma)) * std::pow(x, o);
    }
  }
  // Channel c of point p at work[c * n + p]: contiguous lines along x.
  std::vector<double> work(static_cast<std::size_t>(channels) * n);
  parallelFor(0, n, [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t p = begin; p < end; ++p)
    {
      bool valid = !mask || mask[p];
      for (int c = 0; c < nc && valid; ++c)
      {
        valid = std::isfinite(values[p * nc + c]);
      }
      for (int c = 0; c < 10; ++c)
      {
        work[c * n + p] = valid ? 1.0 : 0.0;
      }
      for (int c = 0; c < nc; ++c)
      {
        for (int q = 0; q < 4; ++q)
        {
          work[(10 + 4 * c + q) * n + p] = valid ? values[p * nc + c] : 0.0;
        }
      }
    }
  });
  const std::int64_t stride[3] = { 1, dims[0], dims[0] * dims[1] };
  for (int axis = 0; axis < 3; ++axis)
  {
    const std::int64_t length = dims[axis];
    const std::int64_t lines = n / length;
    parallelFor(0, static_cast<std::int64_t>(channels) * lines, [&](std::int64_t begin, std::int64_t end) {
      std::vector<double> scratch;
      for (std::int64_t item = begin; item < end; ++item)
      {
        const int c = static_cast<int>(item / lines);
        const std::int64_t line = item % lines;
        // The line's first point: the other two indices from `line`.
        std::int64_t first = 0;
        if (axis == 0)
        {
          first = line * dims[0];
        }
        else if (axis == 1)
        {
          first = (line / dims[0]) * dims[0] * dims[1] + line % dims[0];
        }
        else
        {
          first = line;
        }
        const int order =
          c < 10 ? detail::MaskOrders[c][axis] : detail::ValueOrders[(c - 10) % 4][axis];
        detail::CorrelateLine(work.data() + c * n + first, length, stride[axis], kernels, order,
          scratch);
      }
    });
  }
  // Normal equations per point.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  parallelFor(0, n, [&](std::int64_t begin, std::int64_t end) {
    Eigen::Matrix4d g;
    Eigen::Vector4d r;
    for (std::int64_t p = begin; p < end; ++p)
    {
      auto m = [&](int c) { return work[c * n + p]; };
      g << m(0), m(1), m(2), m(3), m(1), m(4), m(7), m(8), m(2), m(7), m(5), m(9), m(3), m(8), m(9),
        m(6);
      const Eigen::LDLT<Eigen::Matrix4d> ldlt(g);
      // A fit needs valid samples spanning 3D: the moment matrix positive
      // definite, not merely positive semi-definite to rounding.
      const double scale = g.diagonal().maxCoeff();
      const bool ok = m(0) > 0.0 && ldlt.info() == Eigen::Success && ldlt.isPositive() &&
        ldlt.vectorD().minCoeff() > 1e-9 * scale;
      for (int c = 0; c < nc; ++c)
      {
        double* out = gradient + (p * nc + c) * 3;
        if (!ok)
        {
          out[0] = out[1] = out[2] = nan;
          if (value)
          {
            value[p * nc + c] = nan;
          }
          continue;
        }
        for (int q = 0; q < 4; ++q)
        {
          r[q] = work[(10 + 4 * c + q) * n + p];
        }
        const Eigen::Vector4d a = ldlt.solve(r);
        out[0] = a[1];
        out[1] = a[2];
        out[2] = a[3];
        if (value)
        {
          value[p * nc + c] = a[0];
        }
      }
    }
  });
}

/**
 * The Gaussian-weighted linear fit at one point from its neighbourhood:
 * offsets @p offsets (neighbour minus centre positions, the centre itself
 * included with offset 0), weights @p weights (Gaussian times validity),
 * values @p values (offsets.size() x components). Writes the gradient
 * (components x 3) to @p gradient; false (NaN written) when the weighted
 * offsets do not span three dimensions.
 */
inline bool FitPoint(const std::vector<Eigen::Vector3d>& offsets, const std::vector<double>& weights,
  const double* values, int components, double* gradient)
{
  Eigen::Matrix4d g = Eigen::Matrix4d::Zero();
  Eigen::Matrix<double, 4, Eigen::Dynamic> r = Eigen::Matrix<double, 4, Eigen::Dynamic>::Zero(4, components);
  for (std::size_t j = 0; j < offsets.size(); ++j)
  {
    const double w = weights[j];
    if (!(w > 0.0))
    {
      continue;
    }
    const Eigen::Vector4d phi(1.0, offsets[j][0], offsets[j][1], offsets[j][2]);
    g.noalias() += w * phi * phi.transpose();
    for (int c = 0; c < components; ++c)
    {
      r.col(c) += w * values[j * components + c] * phi;
    }
  }
  const Eigen::LDLT<Eigen::Matrix4d> ldlt(g);
  const double scale = g.diagonal().maxCoeff();
  const bool ok = scale > 0.0 && ldlt.info() == Eigen::Success && ldlt.isPositive() &&
    ldlt.vectorD().minCoeff() > 1e-9 * scale;
  for (int c = 0; c < components; ++c)
  {
    if (!ok)
    {
      std::fill_n(gradient + 3 * c, 3, std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    const Eigen::Vector4d a = ldlt.solve(Eigen::Vector4d(r.col(c)));
    gradient[3 * c] = a[1];
    gradient[3 * c + 1] = a[2];
    gradient[3 * c + 2] = a[3];
  }
  return ok;
}

} // namespace fit
} // namespace tensorscope

#endif
