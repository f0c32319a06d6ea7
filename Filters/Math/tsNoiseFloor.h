/**
 * @file tsNoiseFloor.h
 * @brief The noise level of a sampled field, estimated from the data, and the
 * noise floor of a tensor field's deviator derived from it.
 *
 * VTK-free. Measured fields carry noise; topology computed below its level
 * is the noise's, not the field's. The estimators here are robust (medians of
 * calibrated residuals), so features, edges and a minority of outliers do not
 * bias them:
 *
 * - **Structured grids** (StructuredResiduals): along each axis, the fourth
 *   difference of five consecutive valid samples,
 *   (f(-2) - 4 f(-1) + 6 f(0) - 4 f(1) + f(2)) / sqrt(70). For white noise of
 *   standard deviation sigma each residual has standard deviation sigma; a
 *   smooth field contributes h^4 f'''' only, orders of magnitude less than a
 *   first or second difference would, so a clean analytic field has a noise
 *   level near its rounding and discretization error, not its curvature.
 * - **Any point set** (QuadraticFitResidual): the residual at a point of the
 *   least-squares quadratic (10 coefficients) fitted over the point and its
 *   neighbours, divided by sqrt(1 - h), h the point's leverage (the hat
 *   matrix diagonal), which again gives standard deviation sigma for white
 *   noise; a smooth field contributes its third-order terms.
 *
 * sigma = (lower quartile of |residual|) / 0.3186 (the lower quartile of
 * |N(0, 1)|), over all points, components and axes, leaving out residuals
 * that vanish to rounding (exactly constant or polynomial regions, e.g. a
 * zero velocity in solid cells, say nothing about noise). Where signal or
 * model error adds to the noise (steep layers, shocks, a coarse grid's
 * interpolation), it raises the larger residuals, which move the lower
 * quartile much less than the median (with a fraction f of the residuals
 * raised far above the noise, the quartile stands at the noise's
 * 0.25 / (1 - f) quantile, the median at its 0.5 / (1 - f) one: for f = 0.4
 * 1.72 and 2.05 times the noise). For pure white noise both agree. The quartile comes from a LogHistogram, whose counts add
 * up exactly across the pieces of a distributed data set, so every piece
 * gets the serial value.
 *
 * The noise floor of a tensor field is the median spectral norm of the
 * deviator of the noise tensor, in the units of the eigenvalues: the size of
 * the perturbation the noise is (an eps-perturbation in spectral norm moves
 * each eigenvalue by at most eps). MedianDeviatorNorm gives it for noise of
 * given standard deviations (of a rate of strain from the velocity's noise,
 * or of a tensor with independent noisy components).
 */
#ifndef tsNoiseFloor_h
#define tsNoiseFloor_h

#include "tsSymmetricTensor.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace tensorscope
{
namespace noise
{

/// Median absolute deviation of a standard normal variable: sigma = MAD / this.
constexpr double NormalMedianAbsoluteDeviation = 0.6744897501960817;
/// The lower quartile of |N(0, 1)| (the 62.5th percentile of N(0, 1)).
constexpr double NormalLowerQuartileAbsolute = 0.31863936396437515;

/**
 * A histogram of non-negative values on logarithmic bins, for quantiles
 * that merge exactly: pieces of a distributed data set add their Counts()
 * (all with the same Top(), e.g. the maximum over all pieces) and get the
 * quantiles of the whole. Bins cover [Top() 10^-Decades, Top()] with a
 * relative width of 10^(Decades / Bins) - 1 (0.9%); smaller values (and
 * zeros) fall into bin 0, larger ones into the last bin.
 */
class LogHistogram
{
public:
  static constexpr int Bins = 4096;
  static constexpr double Decades = 16.0;

  LogHistogram() = default;
  explicit LogHistogram(double top)
    : Top_(top > 0.0 && std::isfinite(top) ? top : 0.0)
    , Counts_(Bins + 1, 0)
  {
  }

  double Top() const { return this->Top_; }
  std::vector<long long>& Counts() { return this->Counts_; }
  const std::vector<long long>& Counts() const { return this->Counts_; }

  void Add(double value)
  {
    if (this->Counts_.empty() || !(value >= 0.0))
    {
      return; // no range, or NaN
    }
    ++this->Counts_[this->Bin(value)];
  }
  void Merge(const LogHistogram& other)
  {
    for (std::size_t i = 0; i < this->Counts_.size() && i < other.Counts_.size(); ++i)
    {
      this->Counts_[i] += other.Counts_[i];
    }
  }
  long long Total() const
  {
    long long n = 0;
    for (long long c : this->Counts_)
    {
      n += c;
    }
    return n;
  }
  /// The @p q quantile (0..1), interpolated geometrically within its bin; 0
  /// for an empty histogram or one that falls in bin 0. With
  /// @p withoutZeros, of the values above bin 0 only (0 when there are none).
  double Quantile(double q, bool withoutZeros = false) const
  {
    const long long total = this->Total() - (withoutZeros && !this->Counts_.empty() ? this->Counts_[0] : 0);
    if (total == 0 || this->Top_ <= 0.0)
    {
      return 0.0;
    }
    const double target = std::clamp(q, 0.0, 1.0) * double(total);
    double below = 0.0;
    for (int b = withoutZeros ? 1 : 0; b <= Bins; ++b)
    {
      const double c = double(this->Counts_[b]);
      if (c > 0.0 && below + c >= target)
      {
        if (b == 0)
        {
          return 0.0;
        }
        const double f = std::clamp((target - below) / c, 0.0, 1.0);
        return this->Top_ * std::pow(10.0, -Decades * (1.0 - (double(b - 1) + f) / Bins));
      }
      below += c;
    }
    return this->Top_;
  }

private:
  int Bin(double value) const
  {
    if (!(value > this->Top_ * std::pow(10.0, -Decades)))
    {
      return 0;
    }
    const double x = (Decades + std::log10(value / this->Top_)) / Decades * Bins;
    return 1 + std::clamp(static_cast<int>(x), 0, Bins - 1);
  }

  double Top_ = 0.0;
  std::vector<long long> Counts_;
};

/**
 * Calls @p visit(double residual) for every fourth-difference residual of a
 * structured grid of @p dims points (x fastest) with @p components values a
 * point, read by @p value(point, component). Only stencils of five points for
 * which @p valid(point) holds, centred on a point for which @p counted(point)
 * holds (e.g. not a ghost: each piece of a distributed grid counts its own
 * points), contribute. Axes with fewer than five points give nothing.
 */
template <typename Value, typename Valid, typename Counted, typename Visit>
void StructuredResiduals(const std::array<long long, 3>& dims, int components, Value&& value,
  Valid&& valid, Counted&& counted, Visit&& visit)
{
  const double scale = 1.0 / std::sqrt(70.0);
  const long long stride[3] = { 1, dims[0], dims[0] * dims[1] };
  for (int axis = 0; axis < 3; ++axis)
  {
    if (dims[axis] < 5)
    {
      continue;
    }
    const long long s = stride[axis];
    for (long long k = 0; k < dims[2]; ++k)
    {
      for (long long j = 0; j < dims[1]; ++j)
      {
        for (long long i = 0; i < dims[0]; ++i)
        {
          const long long ijk[3] = { i, j, k };
          if (ijk[axis] < 2 || ijk[axis] + 2 >= dims[axis])
          {
            continue;
          }
          const long long p = i + dims[0] * (j + dims[1] * k);
          if (!counted(p) || !valid(p - 2 * s) || !valid(p - s) || !valid(p) || !valid(p + s) ||
            !valid(p + 2 * s))
          {
            continue;
          }
          for (int c = 0; c < components; ++c)
          {
            visit(scale *
              (value(p - 2 * s, c) - 4.0 * value(p - s, c) + 6.0 * value(p, c) -
                4.0 * value(p + s, c) + value(p + 2 * s, c)));
          }
        }
      }
    }
  }
}

/**
 * The standardized residual of point @p center's values among @p neighbours
 * (indices into @p positions, not including @p center) under the
 * least-squares quadratic fitted over the center and its neighbours, for each
 * of @p components values read by @p value(point, component), passed to
 * @p visit(double). Standardized: divided by sqrt(1 - h), h the leverage of
 * the centre. Nothing is visited when the neighbourhood cannot determine a
 * quadratic (fewer than 12 points, or a rank-deficient fit, e.g. points on a
 * plane) or the centre has no residual degree of freedom (h near 1).
 */
template <typename Value, typename Visit>
void QuadraticFitResidual(const std::vector<Vector3>& positions, long long center,
  const std::vector<long long>& neighbours, int components, Value&& value, Visit&& visit)
{
  const Eigen::Index n = static_cast<Eigen::Index>(neighbours.size()) + 1;
  if (n < 12)
  {
    return;
  }
  // Design matrix in coordinates scaled by the neighbourhood's radius (for
  // conditioning): 1, x, y, z, x^2, y^2, z^2, xy, xz, yz.
  double radius = 0.0;
  for (long long q : neighbours)
  {
    radius = std::max(radius, (positions[q] - positions[center]).norm());
  }
  if (!(radius > 0.0))
  {
    return;
  }
  Eigen::MatrixXd x(n, 10);
  for (Eigen::Index r = 0; r < n; ++r)
  {
    const Vector3 d = r == 0 ? Vector3::Zero()
                             : Vector3((positions[neighbours[r - 1]] - positions[center]) / radius);
    x.row(r) << 1.0, d[0], d[1], d[2], d[0] * d[0], d[1] * d[1], d[2] * d[2], d[0] * d[1],
      d[0] * d[2], d[1] * d[2];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
  if (qr.rank() < 10)
  {
    return;
  }
  // Leverage of the centre: e0^T (X^T X)^-1 e0 = ||R^-T P^T e0||^2.
  const Eigen::MatrixXd r = qr.matrixR().topLeftCorner(10, 10).triangularView<Eigen::Upper>();
  Eigen::VectorXd e0 = Eigen::VectorXd::Zero(10);
  e0[0] = 1.0;
  const Eigen::VectorXd pe = qr.colsPermutation().transpose() * e0;
  const Eigen::VectorXd y = r.transpose().triangularView<Eigen::Lower>().solve(pe);
  const double leverage = y.squaredNorm();
  if (!(leverage < 1.0 - 1e-6))
  {
    return;
  }
  const double scale = 1.0 / std::sqrt(1.0 - leverage);
  Eigen::VectorXd f(n);
  for (int c = 0; c < components; ++c)
  {
    f[0] = value(center, c);
    for (Eigen::Index k = 1; k < n; ++k)
    {
      f[k] = value(neighbours[k - 1], c);
    }
    const Eigen::VectorXd coefficients = qr.solve(f);
    visit(scale * (f[0] - coefficients[0]));
  }
}

/// sigma from the histogram of |residuals|: their lower quartile, of those
/// that do not vanish to rounding, over |N(0, 1)|'s (see the file comment).
inline double StandardDeviationFromResiduals(const LogHistogram& absoluteResiduals)
{
  return absoluteResiduals.Quantile(0.25, true) / NormalLowerQuartileAbsolute;
}

namespace detail
{
/// SplitMix64: a well-mixed 64-bit hash (the same on every platform).
inline std::uint64_t Mix(std::uint64_t z)
{
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
inline double Uniform(std::uint64_t bits)
{
  return (double(bits >> 11) + 0.5) * (1.0 / 9007199254740992.0); // (0, 1)
}
} // namespace detail

/**
 * A standard normal number determined by @p key and @p component alone (a
 * hash, Box-Muller): synthetic white noise that is the same on every piece
 * and thread for the same key (e.g. a hash of a point's coordinates).
 */
inline double HashedNormal(std::uint64_t key, int component)
{
  const std::uint64_t a = detail::Mix(key ^ detail::Mix(std::uint64_t(component) + 1));
  const std::uint64_t b = detail::Mix(a);
  const double u1 = detail::Uniform(a), u2 = detail::Uniform(b);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

/// A key of a point's coordinates (their bit patterns), for HashedNormal.
inline std::uint64_t PositionKey(const double x[3])
{
  std::uint64_t key = 0x243f6a8885a308d3ULL;
  for (int k = 0; k < 3; ++k)
  {
    const double v = x[k] == 0.0 ? 0.0 : x[k]; // -0 and +0 alike
    std::uint64_t bits = 0;
    static_assert(sizeof bits == sizeof v, "64-bit doubles");
    std::copy_n(reinterpret_cast<const unsigned char*>(&v), sizeof v,
      reinterpret_cast<unsigned char*>(&bits));
    key = detail::Mix(key ^ bits);
  }
  return key;
}

/// Spectral norm (largest |eigenvalue|) of the deviator of symmetric @p s.
inline double DeviatorSpectralNorm(const Matrix3& s)
{
  const Vector3 values = Decompose(s).Values;
  const double mean = values.sum() / 3.0;
  return std::max(std::abs(values[0] - mean), std::abs(values[2] - mean));
}

/**
 * The median spectral norm of the deviator of the symmetric part of a random
 * 3x3 matrix G whose entries are independent normals with standard deviation
 * @p columnSigma[k] in column k: the noise floor of a rate of strain
 * S = (G + G^T) / 2 computed from a velocity with white noise by a gradient
 * operator whose derivative along axis k has noise standard deviation
 * columnSigma[k] (for central differences sigma / (sqrt(2) h_k)). With
 * @p symmetric true, G is instead a symmetric tensor with six independent
 * entries of standard deviation columnSigma[0] (a tensor measured with
 * independent noise in its components). A fixed quasi-random sample
 * (deterministic, 20001 draws) gives the median to about 1%.
 */
inline double MedianDeviatorNorm(const std::array<double, 3>& columnSigma, bool symmetric = false)
{
  constexpr int samples = 20001;
  std::vector<double> norms(samples);
  for (int i = 0; i < samples; ++i)
  {
    Matrix3 g;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        g(r, c) = HashedNormal(std::uint64_t(i), 3 * r + c) *
          (symmetric ? columnSigma[0] : columnSigma[c]);
      }
    }
    if (symmetric)
    {
      g = g.triangularView<Eigen::Upper>();
      g = (g + g.transpose()).eval();
      g.diagonal() *= 0.5;
    }
    norms[i] = DeviatorSpectralNorm(0.5 * (g + g.transpose()));
  }
  std::nth_element(norms.begin(), norms.begin() + samples / 2, norms.end());
  return norms[samples / 2];
}

} // namespace noise
} // namespace tensorscope

#endif
