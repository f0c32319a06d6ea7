/**
 * @file tsNRoSyLIC.h
 * @brief Line integral convolution of planar N-RoSy fields (thesis 4.1,
 * 4.2). VTK-free C++17 on Eigen, header-only.
 *
 * The field lives on a regular grid of Width x Height pixels (row-major,
 * pixel centres at integer coordinates, units of pixels) as one
 * representation vector w = R e^{iN theta} per pixel (tsNRoSy.h, eq. 3.1).
 *
 * Our method (4.1):
 *  - decomposition (4.1.1.1): V_{S,phi}(p) is the member of S(p) closest to
 *    the direction phi; on a tie (phi a breaking angle) the member with
 *    theta + 2k pi/N - phi > 0. With the member angle written as
 *    phi + WrapAngle(arg w - N phi) / N the tie rule is exactly WrapAngle's
 *    (-pi, pi] convention. V_k = V_{S, 2k pi/N} (a rotation of V_0 by
 *    2k pi/N), V'_k = V_{S, (2k+1) pi/N} (4.1.1.3); M = N members for odd N,
 *    N/2 for even N (V and -V give the same LIC image);
 *  - one box-kernel LIC per member over one white-noise texture (4.1.1.2),
 *    uniform blending into I and I';
 *  - blending of I and I' (4.1.1.3). The thesis writes the weights as
 *    cos^2 N theta and sin^2 N theta and asks that the weight of I vanish on
 *    I's breaking lines (arg w = pi for V_0) and that of I' on those of V'
 *    (arg w = 0). With arg w = N theta that is cos^2(N theta / 2) for I and
 *    sin^2(N theta / 2) for I': the literal cos^2 N theta would give I its
 *    full weight exactly on its breaking lines. We use the half angle;
 *  - contrast correction (4.1.2, eq. 4.3): P = s sqrt(M) (P - mu) + mu with
 *    mu = 0.5 and the enhancement factor s (1.4 in the thesis, 1 = pure
 *    correction), clamped to [0, 1].
 *
 * The naive N-RoSy LIC (4.2), the baseline of the benchmark: M streamlines
 * per pixel (one per member direction there), and at every integration step
 * the member of the interpolated N-RoSy closest to the previous direction.
 *
 * Optionally (RoSyLICParameters::FastLIC) each member field is convolved with
 * the fast LIC of Stalling and Hege (one long streamline serves every pixel
 * it crosses), which the decomposition into plain vector fields permits.
 *
 * Both integrate with the midpoint rule (RK2) at a fixed step in pixels,
 * interpolate bilinearly, sample the noise at the nearest texel, and stop at
 * the image border or at a zero vector. Rows are independent: any split
 * over threads gives the same bits.
 */
#ifndef tsNRoSyLIC_h
#define tsNRoSyLIC_h

#include "tsNRoSy.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace tensorscope
{

/// A planar N-RoSy field on a regular grid: representation vectors, row-major.
struct RoSyImage
{
  int Width = 0;
  int Height = 0;
  int N = 1;
  std::vector<std::complex<float>> W;

  std::complex<float> At(int x, int y) const { return W[static_cast<size_t>(y) * Width + x]; }

  /// Fills W from member vectors (one per pixel, any member, length = strength).
  void FromMembers(int width, int height, int n, const std::vector<Eigen::Vector2d>& members)
  {
    Width = width;
    Height = height;
    N = n;
    W.resize(members.size());
    for (size_t i = 0; i < members.size(); ++i)
    {
      const std::complex<double> w = RepresentationOf(members[i], n);
      W[i] = std::complex<float>(static_cast<float>(w.real()), static_cast<float>(w.imag()));
    }
  }
};

/// Parameters of the LIC (defaults are those of vtkNRoSyLIC2D).
struct RoSyLICParameters
{
  double KernelLength = 20.0;  ///< total length of the box kernel, pixels
  double StepSize = 0.5;       ///< integration step, pixels
  int NoiseResolution = 0;     ///< noise texels along x; 0: one per pixel
  unsigned Seed = 1;           ///< noise seed
  bool ContrastCorrection = true;
  double ContrastEnhancement = 1.4; ///< s of P = s sqrt(M)(P - mu) + mu
  double Mean = 0.5;                ///< mu
  bool Intermediates = false;       ///< keep I_k, I'_k, I, I', weights
  /// Fast LIC (Stalling and Hege): one long streamline serves every pixel it
  /// crosses (each gets the box average centred at the sample in it, averaged
  /// over its hits), in fixed tiles of FastLICTileRows rows.
  bool FastLIC = false;
  int Threads = 1;                  ///< for the std::thread loop (core only)
};

/// The number of member fields traced: N for odd N, N/2 for even N.
inline int MemberFieldCount(int n)
{
  return n % 2 == 0 ? n / 2 : n;
}

/// Checks a field; an empty string when it can be visualized.
inline std::string CheckRoSyImage(const RoSyImage& f)
{
  if (f.N <= 0)
  {
    return "the order N must be positive (got " + std::to_string(f.N) + ")";
  }
  if (f.Width < 2 || f.Height < 2)
  {
    return "the image must be at least 2 x 2 pixels";
  }
  if (f.W.size() != static_cast<size_t>(f.Width) * f.Height)
  {
    return "the field has " + std::to_string(f.W.size()) + " values for " + std::to_string(f.Width) + " x " +
      std::to_string(f.Height) + " pixels";
  }
  size_t nonFinite = 0;
  bool anyNonZero = false;
  for (const std::complex<float>& w : f.W)
  {
    if (!std::isfinite(w.real()) || !std::isfinite(w.imag()))
    {
      ++nonFinite;
    }
    else if (w.real() != 0.0f || w.imag() != 0.0f)
    {
      anyNonZero = true;
    }
  }
  if (nonFinite > 0)
  {
    return "the field has " + std::to_string(nonFinite) + " non-finite (NaN/Inf) values";
  }
  if (!anyNonZero)
  {
    return "the field is zero everywhere (only singular points): there is no direction to convolve along";
  }
  return {};
}

/// Binary white noise (0 or 1, probability 1/2) of width x height texels.
inline std::vector<float> MakeWhiteNoise(int width, int height, unsigned seed)
{
  std::mt19937 gen(seed);
  std::vector<float> noise(static_cast<size_t>(width) * height);
  uint32_t bits = 0;
  int left = 0;
  for (float& v : noise)
  {
    if (left == 0)
    {
      bits = static_cast<uint32_t>(gen());
      left = 32;
    }
    v = static_cast<float>(bits & 1u);
    bits >>= 1;
    --left;
  }
  return noise;
}

/// The noise texture and its mapping onto the image.
struct RoSyNoise
{
  int Width = 0, Height = 0;
  float ScaleX = 1.0f, ScaleY = 1.0f; // texels per pixel
  std::vector<float> Values;

  void Build(int imageWidth, int imageHeight, int resolution, unsigned seed)
  {
    Width = resolution > 0 ? resolution : imageWidth;
    Height = resolution > 0 ? std::max(1, static_cast<int>(std::lround(double(resolution) * imageHeight / imageWidth)))
                            : imageHeight;
    ScaleX = static_cast<float>(Width) / imageWidth;
    ScaleY = static_cast<float>(Height) / imageHeight;
    Values = MakeWhiteNoise(Width, Height, seed);
  }
  float At(float x, float y) const
  {
    int i = static_cast<int>((x + 0.5f) * ScaleX);
    int j = static_cast<int>((y + 0.5f) * ScaleY);
    i = std::min(std::max(i, 0), Width - 1);
    j = std::min(std::max(j, 0), Height - 1);
    return Values[static_cast<size_t>(j) * Width + i];
  }
};

/// Unit member field V_{S,phi} per pixel (x, y interleaved), with phi = the
/// breaking-angle origin: 0 for V_0, pi/N for V'_0. Zero where w = 0.
inline std::vector<float> DecomposeMemberField(const RoSyImage& f, double phi)
{
  std::vector<float> v(2 * f.W.size());
  const double nphi = f.N * phi;
  for (size_t i = 0; i < f.W.size(); ++i)
  {
    const std::complex<float> w = f.W[i];
    if (w.real() == 0.0f && w.imag() == 0.0f)
    {
      v[2 * i] = v[2 * i + 1] = 0.0f;
      continue;
    }
    // Member angle in (phi - pi/N, phi + pi/N] (4.1.1.1, tie rule).
    const double a = phi + WrapAngle(std::atan2(double(w.imag()), double(w.real())) - nphi) / f.N;
    v[2 * i] = static_cast<float>(std::cos(a));
    v[2 * i + 1] = static_cast<float>(std::sin(a));
  }
  return v;
}

namespace detail
{
/// Bilinear interpolation of a 2-component field at (x, y) inside the grid.
inline void Bilinear2(const float* f, int width, float x, float y, float& ox, float& oy)
{
  const int i = static_cast<int>(x), j = static_cast<int>(y);
  const float fx = x - i, fy = y - j;
  const size_t a = 2 * (static_cast<size_t>(j) * width + i);
  const size_t b = a + 2 * static_cast<size_t>(width);
  const float w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
  ox = w00 * f[a] + w10 * f[a + 2] + w01 * f[b] + w11 * f[b + 2];
  oy = w00 * f[a + 1] + w10 * f[a + 3] + w01 * f[b + 1] + w11 * f[b + 3];
}

/// Field lookups stay inside [0, W-1) x [0, H-1) (the last cell's far edge).
inline bool Inside(float x, float y, int width, int height)
{
  return x >= 0.0f && y >= 0.0f && x < width - 1 && y < height - 1;
}

/// One midpoint (RK2) step of signed length @p hh pixels along @p field
/// from (px, py); false (position unspecified) when the field is undefined
/// or the step leaves the image.
template <typename Field>
inline bool MidpointStep(Field& field, float& px, float& py, float hh, int width, int height)
{
  float ax = 0.0f, ay = 0.0f, bx = 0.0f, by = 0.0f;
  if (!Inside(px, py, width, height) || !field(px, py, ax, ay))
  {
    return false;
  }
  const float mx = px + 0.5f * hh * ax, my = py + 0.5f * hh * ay;
  if (!Inside(mx, my, width, height) || !field(mx, my, bx, by))
  {
    return false;
  }
  px += hh * bx;
  py += hh * by;
  return px >= 0.0f && py >= 0.0f && px <= width - 1 && py <= height - 1;
}
} // namespace detail

/// Box-kernel LIC of the unit vector field @p v (interleaved, e.g. from
/// DecomposeMemberField) rotated by (c, s), for rows [y0, y1). Plain vector
/// LIC: no orientation alignment along the streamline.
inline void VectorLICRows(const float* v, int width, int height, float c, float s, const RoSyNoise& noise,
  double kernelLength, double step, int y0, int y1, float* out)
{
  const int steps = std::max(0, static_cast<int>(std::floor(0.5 * kernelLength / step)));
  const float h = static_cast<float>(step);
  auto field = [&](float x, float y, float& ox, float& oy) {
    float ux, uy;
    detail::Bilinear2(v, width, x, y, ux, uy);
    const float rx = c * ux - s * uy, ry = s * ux + c * uy;
    const float len2 = rx * rx + ry * ry;
    if (!(len2 > 1e-12f))
    {
      return false;
    }
    const float inv = 1.0f / std::sqrt(len2);
    ox = rx * inv;
    oy = ry * inv;
    return true;
  };
  for (int y = y0; y < y1; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      float sum = noise.At(float(x), float(y));
      int count = 1;
      for (int dir = -1; dir <= 1; dir += 2)
      {
        float px = static_cast<float>(x), py = static_cast<float>(y);
        const float hh = dir * h;
        for (int k = 0; k < steps && detail::MidpointStep(field, px, py, hh, width, height); ++k)
        {
          sum += noise.At(px, py);
          ++count;
        }
      }
      out[static_cast<size_t>(y) * width + x] = sum / count;
    }
  }
}

/// Rows per tile of the fast LIC (fixed: results do not depend on threads).
constexpr int FastLICTileRows = 32;

/// Number of fast-LIC tiles of an image of @p height rows.
inline int FastLICTiles(int height)
{
  return (height + FastLICTileRows - 1) / FastLICTileRows;
}

/// Fast box-kernel LIC (Stalling and Hege 1995) of the unit field @p v
/// rotated by (c, s), for tiles [t0, t1): from every pixel of the tile not
/// yet hit, one streamline of K + E samples each way (K the kernel's half
/// length in samples, E = 2K), whose running box averages are deposited in
/// the tile's pixels that its samples within E of the seed fall in.
inline void VectorFastLICTiles(const float* v, int width, int height, float c, float s, const RoSyNoise& noise,
  double kernelLength, double step, int t0, int t1, float* out)
{
  const int K = std::max(0, static_cast<int>(std::floor(0.5 * kernelLength / step)));
  const int E = std::max(1, 2 * K);
  const float h = static_cast<float>(step);
  auto field = [&](float x, float y, float& ox, float& oy) {
    float ux, uy;
    detail::Bilinear2(v, width, x, y, ux, uy);
    const float rx = c * ux - s * uy, ry = s * ux + c * uy;
    const float len2 = rx * rx + ry * ry;
    if (!(len2 > 1e-12f))
    {
      return false;
    }
    const float inv = 1.0f / std::sqrt(len2);
    ox = rx * inv;
    oy = ry * inv;
    return true;
  };
  const int half = K + E;
  std::vector<float> bx(half), by(half), bv(half), fx(half), fy(half), fv(half);
  std::vector<float> X(2 * half + 1), Y(2 * half + 1), P(2 * half + 2);
  // Traces up to `half` samples in direction dir; returns how many.
  auto trace = [&](int x, int y, float dir, float* ox, float* oy, float* ov) {
    float px = static_cast<float>(x), py = static_cast<float>(y);
    const float hh = dir * h;
    int count = 0;
    for (; count < half && detail::MidpointStep(field, px, py, hh, width, height); ++count)
    {
      ox[count] = px;
      oy[count] = py;
      ov[count] = noise.At(px, py);
    }
    return count;
  };
  for (int t = t0; t < t1; ++t)
  {
    const int ya = t * FastLICTileRows, yb = std::min(height, ya + FastLICTileRows);
    std::vector<float> sum(static_cast<size_t>(yb - ya) * width, 0.0f);
    std::vector<int> hits(sum.size(), 0);
    for (int y = ya; y < yb; ++y)
    {
      for (int x = 0; x < width; ++x)
      {
        if (hits[static_cast<size_t>(y - ya) * width + x] > 0)
        {
          continue;
        }
        const int nb = trace(x, y, -1.0f, bx.data(), by.data(), bv.data());
        const int nf = trace(x, y, 1.0f, fx.data(), fy.data(), fv.data());
        const int len = nb + nf + 1, centre = nb;
        P[0] = 0.0f;
        for (int j = 0; j < len; ++j)
        {
          float val;
          if (j < nb)
          {
            X[j] = bx[nb - 1 - j];
            Y[j] = by[nb - 1 - j];
            val = bv[nb - 1 - j];
          }
          else if (j == nb)
          {
            X[j] = static_cast<float>(x);
            Y[j] = static_cast<float>(y);
            val = noise.At(X[j], Y[j]);
          }
          else
          {
            X[j] = fx[j - nb - 1];
            Y[j] = fy[j - nb - 1];
            val = fv[j - nb - 1];
          }
          P[j + 1] = P[j] + val;
        }
        const int ja = std::max(0, centre - E), jb = std::min(len - 1, centre + E);
        for (int j = ja; j <= jb; ++j)
        {
          const int qx = static_cast<int>(std::lround(X[j])), qy = static_cast<int>(std::lround(Y[j]));
          if (qy < ya || qy >= yb || qx < 0 || qx >= width)
          {
            continue;
          }
          const int lo = std::max(0, j - K), hi = std::min(len - 1, j + K);
          const size_t q = static_cast<size_t>(qy - ya) * width + qx;
          sum[q] += (P[hi + 1] - P[lo]) / (hi - lo + 1);
          ++hits[q];
        }
      }
    }
    for (size_t i = 0; i < sum.size(); ++i)
    {
      out[static_cast<size_t>(ya) * width + i] = sum[i] / hits[i];
    }
  }
}

/// Runs f(y0, y1) over row blocks on @p threads std::threads (1: inline).
template <class F>
void ForRows(int height, int threads, F&& f)
{
  threads = std::max(1, std::min(threads, height));
  if (threads == 1)
  {
    f(0, height);
    return;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
  {
    const int a = static_cast<int>(int64_t(height) * t / threads);
    const int b = static_cast<int>(int64_t(height) * (t + 1) / threads);
    pool.emplace_back([&f, a, b] { f(a, b); });
  }
  for (std::thread& th : pool)
  {
    th.join();
  }
}

/// The images of one run.
struct RoSyLICResult
{
  int Width = 0, Height = 0, M = 0;
  std::vector<float> Final;
  // Intermediates (when requested): I_k and I'_k (k < M), I, I', weight of I.
  std::vector<std::vector<float>> Members, ShiftedMembers;
  std::vector<float> I, IShifted, WeightI;
};

/// Weight of I at a pixel (4.1.1.3, half-angle form, see the file comment):
/// cos^2(arg(w)/2) = (1 + cos arg w)/2; 1/2 where w = 0.
inline float BlendWeightI(std::complex<float> w)
{
  const float r = std::abs(w);
  return r > 0.0f ? 0.5f * (1.0f + w.real() / r) : 0.5f;
}

/// Contrast correction (eq. 4.3) with enhancement, clamped to [0, 1].
inline float CorrectContrast(float p, int m, const RoSyLICParameters& prm)
{
  if (!prm.ContrastCorrection)
  {
    return p;
  }
  const float mu = static_cast<float>(prm.Mean);
  const float q = static_cast<float>(prm.ContrastEnhancement * std::sqrt(double(m))) * (p - mu) + mu;
  return std::min(1.0f, std::max(0.0f, q));
}

/// A row-parallel loop: any callable (y0, y1) -> void runner. The default
/// uses ForRows with prm.Threads; vtkNRoSyLIC2D passes vtkSMPTools.
struct StdThreadRows
{
  int Threads = 1;
  template <class F>
  void operator()(int height, F&& f) const
  {
    ForRows(height, Threads, std::forward<F>(f));
  }
};

/// Our N-RoSy LIC (4.1). @p rows: a runner as StdThreadRows. The field must
/// pass CheckRoSyImage.
template <class Rows>
RoSyLICResult NRoSyLIC(const RoSyImage& f, const RoSyLICParameters& prm, const Rows& rows)
{
  RoSyLICResult r;
  r.Width = f.Width;
  r.Height = f.Height;
  const int n = f.N;
  const int m = MemberFieldCount(n);
  r.M = m;
  const size_t np = f.W.size();
  RoSyNoise noise;
  noise.Build(f.Width, f.Height, prm.NoiseResolution, prm.Seed);

  std::vector<float> sumI(np, 0.0f), sumJ(np, 0.0f), img(np);
  for (int set = 0; set < 2; ++set)
  {
    const double phi = set == 0 ? 0.0 : RoSyPi / n;
    const std::vector<float> v0 = DecomposeMemberField(f, phi);
    std::vector<float>& sum = set == 0 ? sumI : sumJ;
    for (int k = 0; k < m; ++k)
    {
      // V_k is V_0 rotated by 2k pi/N (4.1.1.1).
      const float c = static_cast<float>(std::cos(RoSyTwoPi * k / n));
      const float s = static_cast<float>(std::sin(RoSyTwoPi * k / n));
      if (prm.FastLIC)
      {
        rows(FastLICTiles(f.Height), [&](int t0, int t1) {
          VectorFastLICTiles(
            v0.data(), f.Width, f.Height, c, s, noise, prm.KernelLength, prm.StepSize, t0, t1, img.data());
        });
      }
      else
      {
        rows(f.Height, [&](int y0, int y1) {
          VectorLICRows(v0.data(), f.Width, f.Height, c, s, noise, prm.KernelLength, prm.StepSize, y0, y1, img.data());
        });
      }
      for (size_t i = 0; i < np; ++i)
      {
        sum[i] += img[i];
      }
      if (prm.Intermediates)
      {
        (set == 0 ? r.Members : r.ShiftedMembers).push_back(img);
      }
    }
  }
  const float inv = 1.0f / m;
  r.Final.resize(np);
  if (prm.Intermediates)
  {
    r.I.resize(np);
    r.IShifted.resize(np);
    r.WeightI.resize(np);
  }
  for (size_t i = 0; i < np; ++i)
  {
    const float a = sumI[i] * inv, b = sumJ[i] * inv;
    const float w = BlendWeightI(f.W[i]);
    r.Final[i] = CorrectContrast(w * a + (1.0f - w) * b, m, prm);
    if (prm.Intermediates)
    {
      r.I[i] = a;
      r.IShifted[i] = b;
      r.WeightI[i] = w;
    }
  }
  return r;
}

inline RoSyLICResult NRoSyLIC(const RoSyImage& f, const RoSyLICParameters& prm)
{
  return NRoSyLIC(f, prm, StdThreadRows{ prm.Threads });
}

/// The naive N-RoSy LIC of 4.2 for rows [y0, y1): per pixel M streamlines,
/// each step choosing the member of the bilinearly interpolated
/// representation vector closest to the previous direction; the M kernels
/// blended uniformly. Unnormalized (no contrast correction).
inline void NaiveNRoSyLICRows(
  const RoSyImage& f, const RoSyNoise& noise, double kernelLength, double step, int y0, int y1, float* out)
{
  const int width = f.Width, height = f.Height, n = f.N;
  const int m = MemberFieldCount(n);
  const int steps = std::max(0, static_cast<int>(std::floor(0.5 * kernelLength / step)));
  const float h = static_cast<float>(step);
  const float cr = static_cast<float>(std::cos(RoSyTwoPi / n)), sr = static_cast<float>(std::sin(RoSyTwoPi / n));
  const float* w = reinterpret_cast<const float*>(f.W.data());
  // The member closest to (dx, dy) of the N-RoSy interpolated at (x, y).
  auto closest = [&](float x, float y, float dx, float dy, float& ox, float& oy) {
    float wx, wy;
    detail::Bilinear2(w, width, x, y, wx, wy);
    if (!(wx * wx + wy * wy > 1e-24f))
    {
      return false;
    }
    const float theta = std::atan2(wy, wx) / n;
    float mx = std::cos(theta), my = std::sin(theta);
    float best = -2.0f;
    for (int k = 0; k < n; ++k)
    {
      const float d = mx * dx + my * dy;
      if (d > best)
      {
        best = d;
        ox = mx;
        oy = my;
      }
      const float tx = cr * mx - sr * my;
      my = sr * mx + cr * my;
      mx = tx;
    }
    return true;
  };
  for (int y = y0; y < y1; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      const std::complex<float> w0 = f.At(x, y);
      float total = 0.0f;
      const float centre = noise.At(float(x), float(y));
      if (w0 == std::complex<float>(0.0f, 0.0f))
      {
        out[static_cast<size_t>(y) * width + x] = centre;
        continue;
      }
      const float theta0 = std::atan2(w0.imag(), w0.real()) / n;
      for (int k = 0; k < m; ++k)
      {
        const float a = theta0 + static_cast<float>(RoSyTwoPi) * k / n;
        float sum = centre;
        int count = 1;
        for (int dir = -1; dir <= 1; dir += 2)
        {
          // (dx, dy): the previous direction, oriented as the start member;
          // the backward trace steps against it.
          float px = static_cast<float>(x), py = static_cast<float>(y);
          float dx = std::cos(a), dy = std::sin(a);
          const float hh = dir * h;
          for (int s = 0; s < steps; ++s)
          {
            float ax = 0.0f, ay = 0.0f, bx = 0.0f, by = 0.0f;
            if (!detail::Inside(px, py, width, height) || !closest(px, py, dx, dy, ax, ay))
            {
              break;
            }
            const float mx = px + 0.5f * hh * ax, my = py + 0.5f * hh * ay;
            if (!detail::Inside(mx, my, width, height) || !closest(mx, my, ax, ay, bx, by))
            {
              break;
            }
            px += hh * bx;
            py += hh * by;
            dx = bx;
            dy = by;
            if (!(px >= 0.0f && py >= 0.0f && px <= width - 1 && py <= height - 1))
            {
              break;
            }
            sum += noise.At(px, py);
            ++count;
          }
        }
        total += sum / count;
      }
      out[static_cast<size_t>(y) * width + x] = total / m;
    }
  }
}

/// The naive N-RoSy LIC (4.2) with the same contrast correction as ours.
template <class Rows>
std::vector<float> NaiveNRoSyLIC(const RoSyImage& f, const RoSyLICParameters& prm, const Rows& rows)
{
  RoSyNoise noise;
  noise.Build(f.Width, f.Height, prm.NoiseResolution, prm.Seed);
  std::vector<float> out(f.W.size());
  rows(f.Height, [&](int y0, int y1) {
    NaiveNRoSyLICRows(f, noise, prm.KernelLength, prm.StepSize, y0, y1, out.data());
  });
  const int m = MemberFieldCount(f.N);
  for (float& p : out)
  {
    p = CorrectContrast(p, m, prm);
  }
  return out;
}

inline std::vector<float> NaiveNRoSyLIC(const RoSyImage& f, const RoSyLICParameters& prm)
{
  return NaiveNRoSyLIC(f, prm, StdThreadRows{ prm.Threads });
}

/// Local anisotropy: coherence ((l1 - l2)/(l1 + l2))^2 of the structure
/// tensor (central-difference gradients, box window of radius @p radius);
/// 0 where the window has no gradient.
inline std::vector<float> StructureCoherence(const std::vector<float>& img, int width, int height, int radius)
{
  const size_t np = img.size();
  std::vector<double> jxx(np, 0.0), jxy(np, 0.0), jyy(np, 0.0);
  auto at = [&](int x, int y) {
    x = std::min(std::max(x, 0), width - 1);
    y = std::min(std::max(y, 0), height - 1);
    return double(img[static_cast<size_t>(y) * width + x]);
  };
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      const double gx = 0.5 * (at(x + 1, y) - at(x - 1, y));
      const double gy = 0.5 * (at(x, y + 1) - at(x, y - 1));
      const size_t i = static_cast<size_t>(y) * width + x;
      jxx[i] = gx * gx;
      jxy[i] = gx * gy;
      jyy[i] = gy * gy;
    }
  }
  std::vector<float> out(np, 0.0f);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      double a = 0.0, b = 0.0, c = 0.0;
      for (int j = std::max(0, y - radius); j <= std::min(height - 1, y + radius); ++j)
      {
        for (int i = std::max(0, x - radius); i <= std::min(width - 1, x + radius); ++i)
        {
          const size_t k = static_cast<size_t>(j) * width + i;
          a += jxx[k];
          b += jxy[k];
          c += jyy[k];
        }
      }
      const double tr = a + c;
      if (tr > 0.0)
      {
        const double d = std::sqrt((a - c) * (a - c) + 4.0 * b * b);
        out[static_cast<size_t>(y) * width + x] = static_cast<float>((d / tr) * (d / tr));
      }
    }
  }
  return out;
}

} // namespace tensorscope

#endif
