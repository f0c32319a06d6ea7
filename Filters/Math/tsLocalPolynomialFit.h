/**
 * @file tsLocalPolynomialFit.h
 * @brief Derivatives of a sampled field at a scale: the Gaussian-weighted
 * least-squares quadratic fit around every point (second-order normalized
 * convolution, Knutsson and Westin 1993), on a structured grid or over given
 * neighbourhoods. VTK-free C++17, header-only.
 *
 * At a point x0 the fit minimizes sum_j w_j m_j (v_j - p(x_j - x0))^2 over
 * the polynomials p of degree <= 2, with Gaussian weights
 * w_j = exp(-|x_j - x0|^2 / (2 s^2)) and m_j = 1 for valid samples, 0 for
 * missing ones (NaN, masked). The gradient at scale s is p's linear part.
 *
 * Why degree 2 for a first derivative (local polynomial regression: the
 * degree minus the derivative's order odd, Fan and Gijbels 1996): where the
 * valid neighbours surround the point symmetrically the quadratic terms are
 * orthogonal to the linear ones, so the gradient is that of the linear fit,
 * with the same noise; where they do not (the domain's boundary, walls,
 * holes) the linear fit's slope belongs to the neighbours' weighted centroid,
 * up to s inside, which moves boundary features (a symmetry plane's curves
 * leave the plane), while the quadratic fit stays exact for quadratic
 * fields there. Where the neighbours do not determine a quadratic (fewer
 * than three layers along an axis, too few scattered points) the linear fit
 * is used; where they do not span three dimensions the gradient is NaN.
 * For white noise the interior fit averages over about (2 sqrt(pi) s)^3
 * samples.
 *
 * Grids (FitGrid): s in index units, the kernel truncated to the box
 * |offset_k| <= KernelRadius(s). The normal equations need the weighted
 * moments of m of degree <= 4 (35) and those of m v of degree <= 2 (10 per
 * component); with the product kernel every moment is a separable
 * correlation, computed in three 1D passes, slab by slab along the slowest
 * axis to bound memory. Results are in index space: the caller multiplies
 * by the inverse of the grid's Jacobian (for image data its axes; for
 * curvilinear grids the fit of the coordinates themselves, the same
 * operator, so the chain rule is exact for fields linear in space).
 */
#ifndef tsLocalPolynomialFit_h
#define tsLocalPolynomialFit_h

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

/// Half-width of the grid kernel: floor(cutoff s), at least 2 for s > 0 (a
/// point on the boundary then sees the three layers a quadratic needs).
inline std::int64_t KernelRadius(double sigma, double cutoff)
{
  const double r = std::floor(cutoff * sigma);
  return sigma > 0.0 ? std::max<std::int64_t>(2, static_cast<std::int64_t>(std::min(r, 1e6))) : 0;
}

namespace detail
{
/// The 10 monomials of degree <= 2 in (x, y, z): the fit's basis; the first
/// four are the linear fit's.
constexpr int Basis[10][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 2, 0, 0 },
  { 0, 2, 0 }, { 0, 0, 2 }, { 1, 1, 0 }, { 1, 0, 1 }, { 0, 1, 1 } };

/// Index of the monomial x^a y^b z^c (a + b + c <= 4) among the 35 mask
/// moments, in the order of MaskOrders.
constexpr int MomentIndex(int a, int b, int c)
{
  // Degree d block starts at C(d + 2, 3); inside, by decreasing a then b.
  const int d = a + b + c;
  const int start = d * (d + 1) * (d + 2) / 6;
  const int rest = d - a; // b + c
  const int offset = (d - a) * (d - a + 1) / 2 + (rest - b);
  return start + offset;
}

/// The orders of the 35 moments, the inverse of MomentIndex.
struct MomentTable
{
  int Orders[35][3];
  constexpr MomentTable()
    : Orders()
  {
    for (int d = 0; d <= 4; ++d)
    {
      for (int a = d; a >= 0; --a)
      {
        for (int b = d - a; b >= 0; --b)
        {
          const int k = MomentIndex(a, b, d - a - b);
          Orders[k][0] = a;
          Orders[k][1] = b;
          Orders[k][2] = d - a - b;
        }
      }
    }
  }
};
constexpr MomentTable Moments{};

/// line[t] = sum_{|d| <= R, 0 <= t + d < n} w(d) (d / s)^order line[t + d],
/// in place along a line of @p n values @p stride apart.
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

/// Whether an LDLT factorization is of a positive definite matrix, its
/// pivots above @p relative times the largest diagonal entry.
template <class LDLT, class Matrix>
bool Determined(const LDLT& ldlt, const Matrix& g, double relative)
{
  const double scale = g.diagonal().maxCoeff();
  return scale > 0.0 && ldlt.info() == Eigen::Success && ldlt.isPositive() &&
    ldlt.vectorD().minCoeff() > relative * scale;
}

/// Relative pivot below which a fit counts as undetermined, in units where
/// the offsets are scaled by s: the quadratic fit needs a clearly determined
/// curvature (else it would amplify noise), the linear one only a span.
constexpr double QuadraticPivot = 1e-6;
constexpr double LinearPivot = 1e-9;

/// Solves the fit from the Gram matrix @p g (10 x 10, basis order) and the
/// right-hand sides @p r (10 x components): the quadratic fit where
/// determined, else the linear one (the leading 4 x 4 block), else NaN.
/// Writes the constant and the linear coefficients to @p a (4 x components).
template <class RHS, class Out>
void Solve(const Eigen::Matrix<double, 10, 10>& g, const RHS& r, int components, Out& a)
{
  const Eigen::LDLT<Eigen::Matrix<double, 10, 10>> quadratic(g);
  if (Determined(quadratic, g, QuadraticPivot))
  {
    for (int c = 0; c < components; ++c)
    {
      a.col(c) = quadratic.solve(r.col(c)).template head<4>();
    }
    return;
  }
  const Eigen::Matrix4d g4 = g.template topLeftCorner<4, 4>();
  const Eigen::LDLT<Eigen::Matrix4d> linear(g4);
  const bool ok = Determined(linear, g4, LinearPivot);
  for (int c = 0; c < components; ++c)
  {
    if (ok)
    {
      a.col(c) = linear.solve(Eigen::Vector4d(r.col(c).template head<4>()));
    }
    else
    {
      a.col(c).setConstant(std::numeric_limits<double>::quiet_NaN());
    }
  }
}
} // namespace detail

/// Bytes of work memory FitGrid keeps by default (more only where one slab
/// of 3 KernelRadius + 1 planes needs it).
constexpr std::int64_t FitGridMemory = std::int64_t(256) << 20;

/**
 * The Gaussian-weighted quadratic fit of a structured grid field (see the
 * file comment). @p dims points (x fastest), @p components values per point
 * in @p values (n x components), @p mask one byte per point (null: all
 * valid; values that are not finite are missing anyway). Writes
 * @p gradient (n x components x 3: d/di, d/dj, d/dk of each component, index
 * units) and, when not null, @p value (n x components, the fitted value).
 * @p parallelFor (begin, end, f) runs f over sub-ranges; each output is
 * computed by one thread in a fixed order, and the slabs (of at most
 * @p memory bytes of work) do not change any sum, so the result depends on
 * neither.
 *
 * Without missing samples the mask moments are products of 1D sums that
 * depend only on a point's distances to the grid's faces (up to the kernel
 * radius), so the normal equations are solved once per such class of
 * points and only the 10 value moments per component are correlated.
 */
template <class For>
void FitGrid(const std::array<std::int64_t, 3>& dims, int components, const double* values,
  const unsigned char* mask, double sigma, double cutoff, double* gradient, double* value,
  const For& parallelFor, std::int64_t memory = FitGridMemory)
{
  const std::int64_t n = dims[0] * dims[1] * dims[2];
  if (n == 0)
  {
    return;
  }
  const int nc = components;
  auto validAt = [&](std::int64_t q) {
    bool valid = !mask || mask[q];
    for (int c = 0; c < nc && valid; ++c)
    {
      valid = std::isfinite(values[q * nc + c]);
    }
    return valid;
  };
  bool complete = true;
  for (std::int64_t q = 0; q < n && complete; ++q)
  {
    complete = validAt(q);
  }
  const int maskChannels = complete ? 0 : 35;
  const int channels = maskChannels + 10 * nc;
  const std::int64_t radius = KernelRadius(sigma, cutoff);
  // Offsets in units of s: moments of order up to 4 stay of one size.
  std::vector<double> kernels[5];
  for (int o = 0; o < 5; ++o)
  {
    kernels[o].resize(static_cast<std::size_t>(2 * radius + 1));
    for (std::int64_t d = -radius; d <= radius; ++d)
    {
      const double x = double(d) / sigma;
      kernels[o][d + radius] = std::exp(-0.5 * x * x) * std::pow(x, o);
    }
  }
  // Complete data: per axis, the class of each index (its distances to the
  // two faces, clamped at the radius) and each class's 1D moments; per
  // combination of classes, the rows of the solution operator giving the
  // constant and the gradient (4 x 10; NaN where undetermined).
  std::array<std::vector<int>, 3> classOf;
  std::array<std::vector<std::array<double, 5>>, 3> classMoments;
  std::vector<Eigen::Matrix<double, 4, 10>> operators;
  if (complete)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      std::vector<std::pair<std::int64_t, std::int64_t>> keys;
      classOf[axis].resize(static_cast<std::size_t>(dims[axis]));
      for (std::int64_t t = 0; t < dims[axis]; ++t)
      {
        const std::pair<std::int64_t, std::int64_t> key(
          std::min(t, radius), std::min(dims[axis] - 1 - t, radius));
        auto found = std::find(keys.begin(), keys.end(), key);
        if (found == keys.end())
        {
          keys.push_back(key);
          std::array<double, 5> m{};
          for (int o = 0; o < 5; ++o)
          {
            for (std::int64_t d = -key.first; d <= key.second; ++d)
            {
              m[o] += kernels[o][d + radius];
            }
          }
          classMoments[axis].push_back(m);
          found = keys.end() - 1;
        }
        classOf[axis][t] = static_cast<int>(found - keys.begin());
      }
    }
    const std::size_t cx = classMoments[0].size(), cy = classMoments[1].size(),
                      cz = classMoments[2].size();
    operators.resize(cx * cy * cz);
    for (std::size_t z = 0; z < cz; ++z)
    {
      for (std::size_t y = 0; y < cy; ++y)
      {
        for (std::size_t x = 0; x < cx; ++x)
        {
          Eigen::Matrix<double, 10, 10> g;
          for (int i = 0; i < 10; ++i)
          {
            for (int j = 0; j < 10; ++j)
            {
              const int* a = detail::Basis[i];
              const int* b = detail::Basis[j];
              g(i, j) = classMoments[0][x][a[0] + b[0]] * classMoments[1][y][a[1] + b[1]] *
                classMoments[2][z][a[2] + b[2]];
            }
          }
          detail::Solve(g, Eigen::Matrix<double, 10, 10>::Identity(), 10,
            operators[(z * cy + y) * cx + x]);
        }
      }
    }
  }
  // Slabs of output planes along k, each with its R planes of halo.
  const std::int64_t plane = dims[0] * dims[1];
  const std::int64_t planeBytes = std::int64_t(channels) * plane * std::int64_t(sizeof(double));
  const std::int64_t thickness = std::min<std::int64_t>(
    dims[2], std::max<std::int64_t>(radius + 1, memory / planeBytes - 2 * radius));
  std::vector<double> work;
  for (std::int64_t k0 = 0; k0 < dims[2]; k0 += thickness)
  {
    const std::int64_t k1 = std::min(dims[2], k0 + thickness);
    const std::int64_t w0 = std::max<std::int64_t>(0, k0 - radius);
    const std::int64_t w1 = std::min(dims[2], k1 + radius);
    const std::int64_t m = (w1 - w0) * plane; // window points
    const std::int64_t base = w0 * plane;     // the window's first point
    // Channel c of window point p at work[c * m + p]: contiguous lines along x.
    work.assign(static_cast<std::size_t>(channels) * m, 0.0);
    parallelFor(0, m, [&](std::int64_t begin, std::int64_t end) {
      for (std::int64_t p = begin; p < end; ++p)
      {
        const std::int64_t q = base + p;
        if (!complete && !validAt(q))
        {
          continue;
        }
        for (int c = 0; c < maskChannels; ++c)
        {
          work[c * m + p] = 1.0;
        }
        for (int c = 0; c < nc; ++c)
        {
          for (int b = 0; b < 10; ++b)
          {
            work[(maskChannels + 10 * c + b) * m + p] = values[q * nc + c];
          }
        }
      }
    });
    const std::int64_t windowDims[3] = { dims[0], dims[1], w1 - w0 };
    const std::int64_t stride[3] = { 1, dims[0], plane };
    for (int axis = 0; axis < 3; ++axis)
    {
      const std::int64_t length = windowDims[axis];
      const std::int64_t lines = m / length;
      parallelFor(0, static_cast<std::int64_t>(channels) * lines, [&](std::int64_t begin, std::int64_t end) {
        std::vector<double> scratch;
        for (std::int64_t item = begin; item < end; ++item)
        {
          const int c = static_cast<int>(item / lines);
          const std::int64_t line = item % lines;
          // The line's first point: the other two indices from `line`.
          std::int64_t first = line;
          if (axis == 0)
          {
            first = line * dims[0];
          }
          else if (axis == 1)
          {
            first = (line / dims[0]) * plane + line % dims[0];
          }
          const int order = c < maskChannels ? detail::Moments.Orders[c][axis]
                                             : detail::Basis[(c - maskChannels) % 10][axis];
          detail::CorrelateLine(work.data() + c * m + first, length, stride[axis], kernels, order, scratch);
        }
      });
    }
    // Normal equations per output point of the slab.
    const std::int64_t offset = (k0 - w0) * plane;
    parallelFor(k0 * plane, k1 * plane, [&](std::int64_t begin, std::int64_t end) {
      Eigen::Matrix<double, 10, 10> g;
      Eigen::Matrix<double, 10, Eigen::Dynamic> r(10, nc);
      Eigen::Matrix<double, 4, Eigen::Dynamic> a(4, nc);
      for (std::int64_t q = begin; q < end; ++q)
      {
        const std::int64_t p = q - k0 * plane + offset;
        for (int i = 0; i < 10; ++i)
        {
          for (int c = 0; c < nc; ++c)
          {
            r(i, c) = work[(maskChannels + 10 * c + i) * m + p];
          }
        }
        if (complete)
        {
          const std::size_t x = classOf[0][q % dims[0]], y = classOf[1][(q / dims[0]) % dims[1]],
                            z = classOf[2][q / plane];
          a.noalias() = operators[(z * classMoments[1].size() + y) * classMoments[0].size() + x] * r;
        }
        else
        {
          for (int i = 0; i < 10; ++i)
          {
            for (int j = 0; j < 10; ++j)
            {
              const int* u = detail::Basis[i];
              const int* v = detail::Basis[j];
              g(i, j) = work[detail::MomentIndex(u[0] + v[0], u[1] + v[1], u[2] + v[2]) * m + p];
            }
          }
          detail::Solve(g, r, nc, a);
        }
        for (int c = 0; c < nc; ++c)
        {
          double* out = gradient + (q * nc + c) * 3;
          for (int k = 0; k < 3; ++k)
          {
            out[k] = a(1 + k, c) / sigma; // back from units of s to index units
          }
          if (value)
          {
            value[q * nc + c] = a(0, c);
          }
        }
      }
    });
  }
}

/**
 * The Gaussian-weighted quadratic fit at one point from its neighbourhood:
 * offsets @p offsets (neighbour minus centre positions, the centre itself
 * included with offset 0), weights @p weights (Gaussian times validity),
 * values @p values (offsets.size() x components), @p scale the Gaussian's s
 * (offsets are measured in it, for the fit's conditioning). Writes the
 * gradient (components x 3) to @p gradient; the linear fit where the
 * neighbours do not determine a quadratic; false (NaN written) where they
 * do not span three dimensions.
 */
inline bool FitPoint(const std::vector<Eigen::Vector3d>& offsets, const std::vector<double>& weights,
  const double* values, int components, double scale, double* gradient)
{
  Eigen::Matrix<double, 10, 10> g = Eigen::Matrix<double, 10, 10>::Zero();
  Eigen::Matrix<double, 10, Eigen::Dynamic> r = Eigen::Matrix<double, 10, Eigen::Dynamic>::Zero(10, components);
  const double unit = scale > 0.0 ? 1.0 / scale : 1.0;
  for (std::size_t j = 0; j < offsets.size(); ++j)
  {
    const double w = weights[j];
    if (!(w > 0.0))
    {
      continue;
    }
    const Eigen::Vector3d d = offsets[j] * unit;
    Eigen::Matrix<double, 10, 1> phi;
    phi << 1.0, d[0], d[1], d[2], d[0] * d[0], d[1] * d[1], d[2] * d[2], d[0] * d[1], d[0] * d[2],
      d[1] * d[2];
    g.noalias() += w * phi * phi.transpose();
    for (int c = 0; c < components; ++c)
    {
      r.col(c) += w * values[j * components + c] * phi;
    }
  }
  Eigen::Matrix<double, 4, Eigen::Dynamic> a(4, components);
  detail::Solve(g, r, components, a);
  for (int c = 0; c < components; ++c)
  {
    for (int k = 0; k < 3; ++k)
    {
      gradient[3 * c + k] = a(1 + k, c) * unit;
    }
  }
  return std::isfinite(gradient[0]);
}

} // namespace fit
} // namespace tensorscope

#endif
