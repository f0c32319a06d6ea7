// Unit tests of the VTK-free N-RoSy LIC core (Filters/Math/tsNRoSyLIC.h):
// thesis 4.1 (decomposition, blending, artifact reduction, contrast
// correction) and 4.2 (naive N-RoSy LIC).
#include "tsNRoSyLIC.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <complex>
#include <vector>

namespace
{
using tensorscope::RoSyPi;

tensorscope::RoSyImage ConstantField(int size, int n, double memberAngle)
{
  tensorscope::RoSyImage f;
  f.Width = f.Height = size;
  f.N = n;
  f.W.assign(static_cast<size_t>(size) * size, std::polar(1.0f, static_cast<float>(n * memberAngle)));
  return f;
}

struct Moments
{
  double Mean = 0, Std = 0, Skew = 0, ExcessKurtosis = 0;
};

Moments MomentsOf(const std::vector<float>& v)
{
  Moments m;
  for (float x : v)
  {
    m.Mean += x;
  }
  m.Mean /= v.size();
  double m2 = 0, m3 = 0, m4 = 0;
  for (float x : v)
  {
    const double d = x - m.Mean;
    m2 += d * d;
    m3 += d * d * d;
    m4 += d * d * d * d;
  }
  m2 /= v.size();
  m3 /= v.size();
  m4 /= v.size();
  m.Std = std::sqrt(m2);
  m.Skew = m3 / (m2 * m.Std);
  m.ExcessKurtosis = m4 / (m2 * m2) - 3.0;
  return m;
}

/// Pixels farther than @p margin from the border (full kernels only).
std::vector<float> Interior(const std::vector<float>& img, int size, int margin)
{
  std::vector<float> out;
  for (int y = margin; y < size - margin; ++y)
  {
    for (int x = margin; x < size - margin; ++x)
    {
      out.push_back(img[static_cast<size_t>(y) * size + x]);
    }
  }
  return out;
}

tensorscope::RoSyLICParameters Plain(double kernel = 20.0)
{
  tensorscope::RoSyLICParameters p;
  p.KernelLength = kernel;
  p.StepSize = 1.0;
  p.ContrastCorrection = false;
  p.Intermediates = true;
  return p;
}
} // namespace

TEST(NRoSyLIC, DecompositionBreakingAngleRule)
{
  // One pixel per angle: V_0 is the member within (-pi/N, pi/N] of 0, V'_0
  // the member within (0, 2pi/N] (phi = pi/N); both are members of S.
  for (int n = 1; n <= 6; ++n)
  {
    tensorscope::RoSyImage f;
    f.Width = 64;
    f.Height = 1;
    f.N = n;
    for (int i = 0; i < 64; ++i)
    {
      f.W.push_back(std::polar(2.0f, static_cast<float>(-RoSyPi + 2.0 * RoSyPi * (i + 0.5) / 64)));
    }
    // The tie: arg w = pi exactly is a breaking angle of V_0 (members at
    // +-pi/N): the positive one is taken.
    f.W.push_back(std::complex<float>(-1.0f, 0.0f));
    f.Width = 65;
    const std::vector<float> v = tensorscope::DecomposeMemberField(f, 0.0);
    const std::vector<float> vs = tensorscope::DecomposeMemberField(f, RoSyPi / n);
    for (int i = 0; i < f.Width; ++i)
    {
      const double a = std::atan2(v[2 * i + 1], v[2 * i]);
      const double as = std::atan2(vs[2 * i + 1], vs[2 * i]);
      EXPECT_NEAR(std::hypot(v[2 * i], v[2 * i + 1]), 1.0, 1e-6);
      EXPECT_GT(a, -RoSyPi / n - 1e-6);
      EXPECT_LE(a, RoSyPi / n + 1e-6);
      const double as0 = tensorscope::WrapAngle(as - RoSyPi / n);
      EXPECT_GT(as0, -RoSyPi / n - 1e-6);
      EXPECT_LE(as0, RoSyPi / n + 1e-6);
      // Members of S: N a = arg w (mod 2 pi).
      const double argw = std::arg(f.W[i]);
      EXPECT_NEAR(std::abs(tensorscope::WrapAngle(n * a - argw)), 0.0, 1e-4) << "n=" << n << " i=" << i;
      EXPECT_NEAR(std::abs(tensorscope::WrapAngle(n * as - argw)), 0.0, 1e-4) << "n=" << n << " i=" << i;
    }
    EXPECT_NEAR(std::atan2(v[2 * 64 + 1], v[2 * 64]), RoSyPi / n, 1e-6) << "tie rule, n=" << n;
  }
}

TEST(NRoSyLIC, ConstantFieldStatistics)
{
  // Fig. 4.5: pixel values ~ normal with mean 0.5; sigma falls as l grows.
  double lastStd = 1.0;
  for (double kernel : { 4.0, 10.0, 20.0, 40.0 })
  {
    const tensorscope::RoSyLICResult r = tensorscope::NRoSyLIC(ConstantField(160, 1, 0.3), Plain(kernel));
    const Moments m = MomentsOf(Interior(r.Final, 160, 20));
    std::printf("kernel %4.0f px: mean %.4f sigma %.4f skew %.3f excess kurtosis %.3f\n", kernel, m.Mean, m.Std, m.Skew,
      m.ExcessKurtosis);
    EXPECT_NEAR(m.Mean, 0.5, 0.01) << "kernel " << kernel;
    EXPECT_LT(m.Std, 0.9 * lastStd) << "kernel " << kernel;
    lastStd = m.Std;
    if (kernel >= 10.0)
    {
      EXPECT_LT(std::abs(m.Skew), 0.15) << "kernel " << kernel;
      EXPECT_LT(std::abs(m.ExcessKurtosis), 0.4) << "kernel " << kernel;
    }
  }
}

TEST(NRoSyLIC, BlendingShrinksStdAndCorrectionRestoresIt)
{
  // Eq. 4.1-4.3: blending M images divides sigma by ~sqrt(M); the
  // correction with enhancement 1 restores it within 5%. (N = 6 has the
  // members of N = 3 and M = 3, as N = 3.)
  for (int n : { 3, 4 })
  {
    const int m = tensorscope::MemberFieldCount(n);
    // Two member lines share the centre pixel, 1 of ~L: kernels of 40
    // pixels keep that correlation near 1/40.
    const tensorscope::RoSyImage f = ConstantField(128, n, 0.3);
    const tensorscope::RoSyLICResult r = tensorscope::NRoSyLIC(f, Plain(40.0));
    ASSERT_EQ(static_cast<int>(r.Members.size()), m);
    double memberStd = 0.0;
    for (const auto& img : r.Members)
    {
      memberStd += MomentsOf(Interior(img, 128, 20)).Std / m;
    }
    const Moments blended = MomentsOf(Interior(r.I, 128, 20));
    EXPECT_NEAR(blended.Std * std::sqrt(double(m)) / memberStd, 1.0, 0.1) << "n=" << n;
    EXPECT_NEAR(blended.Mean, 0.5, 0.01);

    tensorscope::RoSyLICParameters corrected = Plain(40.0);
    corrected.Intermediates = false;
    corrected.ContrastCorrection = true;
    corrected.ContrastEnhancement = 1.0;
    const Moments c = MomentsOf(Interior(tensorscope::NRoSyLIC(f, corrected).Final, 128, 20));
    std::printf("N=%d M=%d: sigma(I_k)=%.4f sigma(I) sqrt(M)/sigma(I_k)=%.3f corrected/sigma(I_k)=%.3f\n", n, m,
      memberStd, blended.Std * std::sqrt(double(m)) / memberStd, c.Std / memberStd);
    EXPECT_NEAR(c.Std / memberStd, 1.0, 0.05) << "n=" << n;
    EXPECT_NEAR(c.Mean, 0.5, 0.01);

    // Enhancement 1.4 (the thesis' default) widens it further.
    std::vector<float> enhanced = r.I;
    corrected.ContrastEnhancement = 1.4;
    for (float& p : enhanced)
    {
      p = tensorscope::CorrectContrast(p, m, corrected);
    }
    EXPECT_NEAR(MomentsOf(Interior(enhanced, 128, 20)).Std / memberStd, 1.4, 0.1) << "enhancement, n=" << n;
  }
}

TEST(NRoSyLIC, OrderOneIsVectorLIC)
{
  // N = 1: one member field, no breaking line, I = I' = vector LIC.
  tensorscope::RoSyImage f;
  f.Width = 96;
  f.Height = 80;
  f.N = 1;
  std::vector<float> v;
  for (int y = 0; y < f.Height; ++y)
  {
    for (int x = 0; x < f.Width; ++x)
    {
      // A centre around (30, 40): circular streamlines.
      const std::complex<float> w(-(y - 40.3f), x - 30.2f);
      f.W.push_back(w);
      const float r = std::abs(w);
      v.push_back(w.real() / r);
      v.push_back(w.imag() / r);
    }
  }
  ASSERT_TRUE(tensorscope::CheckRoSyImage(f).empty());
  tensorscope::RoSyLICParameters p = Plain();
  const tensorscope::RoSyLICResult r = tensorscope::NRoSyLIC(f, p);
  tensorscope::RoSyNoise noise;
  noise.Build(f.Width, f.Height, 0, p.Seed);
  std::vector<float> reference(f.W.size());
  tensorscope::VectorLICRows(v.data(), f.Width, f.Height, 1.0f, 0.0f, noise, p.KernelLength, p.StepSize, 0, f.Height,
    reference.data());
  double maxDiff = 0.0;
  for (size_t i = 0; i < reference.size(); ++i)
  {
    maxDiff = std::max(maxDiff, double(std::abs(r.Final[i] - reference[i])));
  }
  EXPECT_LT(maxDiff, 1e-5);
  // The naive method with one member is the same vector LIC.
  const std::vector<float> naive = tensorscope::NaiveNRoSyLIC(f, p);
  double meanDiff = 0.0;
  for (size_t i = 0; i < reference.size(); ++i)
  {
    meanDiff += std::abs(naive[i] - reference[i]) / reference.size();
  }
  EXPECT_LT(meanDiff, 0.01);
}

TEST(NRoSyLIC, OrderTwoIsTensorLIC)
{
  // N = 2: the result equals tensor LIC (orientation-free tracing of the
  // major eigenvector lines, here the naive method's +-closest rule) on a
  // saddle-free line field, and stays close on one with breaking lines.
  tensorscope::RoSyImage f;
  f.Width = f.Height = 96;
  f.N = 2;
  for (int y = 0; y < f.Height; ++y)
  {
    for (int x = 0; x < f.Width; ++x)
    {
      // Line angle from 0.3 to 1.3 rad: arg w in (0.6, 2.6), no breaking line.
      const double theta = 0.3 + 1.0 * x / (f.Width - 1) + 0.2 * std::sin(0.05 * y);
      f.W.push_back(std::polar(1.0f, static_cast<float>(2.0 * theta)));
    }
  }
  tensorscope::RoSyLICParameters p = Plain();
  const tensorscope::RoSyLICResult r = tensorscope::NRoSyLIC(f, p);
  const std::vector<float> tensor = tensorscope::NaiveNRoSyLIC(f, p);
  double meanDiff = 0.0;
  for (size_t i = 0; i < tensor.size(); ++i)
  {
    meanDiff += std::abs(r.Final[i] - tensor[i]) / tensor.size();
    EXPECT_NEAR(r.I[i], r.IShifted[i], 1e-5);
  }
  EXPECT_LT(meanDiff, 0.01);

  // A field sweeping through the breaking line of V_0 (vertical lines).
  for (auto& w : f.W)
  {
    w = std::polar(1.0f, 2.0f * (std::arg(w) / 2.0f + 0.6f));
  }
  const tensorscope::RoSyLICResult r2 = tensorscope::NRoSyLIC(f, p);
  const std::vector<float> tensor2 = tensorscope::NaiveNRoSyLIC(f, p);
  double meanDiffFinal = 0.0, meanDiffI = 0.0;
  for (size_t i = 0; i < tensor2.size(); ++i)
  {
    meanDiffFinal += std::abs(r2.Final[i] - tensor2[i]) / tensor2.size();
    meanDiffI += std::abs(r2.I[i] - tensor2[i]) / tensor2.size();
  }
  EXPECT_LT(meanDiffFinal, 0.02);
  EXPECT_LT(meanDiffFinal, 0.7 * meanDiffI);
}

/// Oriented coherence: (n.J.n - t.J.t) / (n.J.n + t.J.t) of the structure
/// tensor J (box window of radius @p radius) with t the expected line
/// direction @p angle and n its normal: 1 for a LIC image streaked exactly
/// along the field, 0 for isotropic noise, < 0 when streaked across it.
double OrientedCoherence(const std::vector<float>& img, int size, int x, int y, int radius, double angle)
{
  const double tx = std::cos(angle), ty = std::sin(angle);
  double tt = 0.0, nn = 0.0;
  for (int j = y - radius; j <= y + radius; ++j)
  {
    for (int i = x - radius; i <= x + radius; ++i)
    {
      const double gx = 0.5 * (img[j * size + i + 1] - img[j * size + i - 1]);
      const double gy = 0.5 * (img[(j + 1) * size + i] - img[(j - 1) * size + i]);
      const double gt = gx * tx + gy * ty, gn = -gx * ty + gy * tx;
      tt += gt * gt;
      nn += gn * gn;
    }
  }
  return (nn - tt) / (nn + tt);
}

TEST(NRoSyLIC, ArtifactReductionAlongBreakingLines)
{
  // 4.1.1.3: along the breaking line of V_0 (the centre row, where one
  // member turns through the breaking angle pi/N) I alone is streaked in
  // wrong directions; the blend of I and I' is not. Measured for N = 2 by
  // the oriented coherence along the line field, and for N = 2, 4, 6 by the
  // distance to the naive N-RoSy LIC, which has no breaking lines.
  for (int n : { 2, 4, 6 })
  {
    const int size = 128;
    tensorscope::RoSyImage f;
    f.Width = f.Height = size;
    f.N = n;
    auto theta = [&](int y) { return RoSyPi / n + (0.8 * RoSyPi / n) * (y - 63.5) / 63.5; };
    for (int y = 0; y < size; ++y)
    {
      for (int x = 0; x < size; ++x)
      {
        f.W.push_back(std::polar(1.0f, static_cast<float>(n * theta(y))));
      }
    }
    const tensorscope::RoSyLICResult r = tensorscope::NRoSyLIC(f, Plain());
    const std::vector<float> naive = tensorscope::NaiveNRoSyLIC(f, Plain());
    double bandI = 0, restI = 0, bandF = 0, restF = 0, cohBandI = 0, cohRestI = 0, cohBandF = 0, cohRestF = 0;
    int nb = 0, nr = 0, cb = 0, cr = 0;
    for (int y = 16; y < size - 16; ++y)
    {
      for (int x = 16; x < size - 16; ++x)
      {
        const size_t i = static_cast<size_t>(y) * size + x;
        const double dI = std::abs(r.I[i] - naive[i]), dF = std::abs(r.Final[i] - naive[i]);
        const bool band = std::abs(y - 63.5) < 3, rest = std::abs(y - 63.5) > 12;
        (band ? bandI : restI) += band || rest ? dI : 0.0;
        (band ? bandF : restF) += band || rest ? dF : 0.0;
        nb += band;
        nr += rest;
        if (n == 2 && x % 4 == 0 && (band || rest))
        {
          const double cI = OrientedCoherence(r.I, size, x, y, 3, theta(y));
          const double cF = OrientedCoherence(r.Final, size, x, y, 3, theta(y));
          (band ? cohBandI : cohRestI) += cI;
          (band ? cohBandF : cohRestF) += cF;
          (band ? cb : cr) += 1;
        }
      }
    }
    bandI /= nb;
    restI /= nr;
    bandF /= nb;
    restF /= nr;
    EXPECT_GT(bandI, 2.0 * restI + 0.01) << "n=" << n << ": I alone has the artifact";
    EXPECT_LT(bandF, 1.5 * restF + 0.01) << "n=" << n << ": the blended image has not";
    if (n == 2)
    {
      cohBandI /= cb;
      cohRestI /= cr;
      cohBandF /= cb;
      cohRestF /= cr;
      EXPECT_GT(cohRestI, 0.5);
      EXPECT_LT(cohBandI, 0.8 * cohRestI) << "I alone: anisotropy lost on the breaking line";
      EXPECT_GE(cohBandF, 0.95 * cohRestF) << "final image: not lower on the breaking line";
    }
  }
}

TEST(NRoSyLIC, NaiveMatchesOursOnConstantField)
{
  // Straight streamlines: both methods convolve along the same lines.
  for (int n : { 2, 3, 4, 6 })
  {
    const tensorscope::RoSyImage f = ConstantField(64, n, 0.2);
    tensorscope::RoSyLICParameters p = Plain();
    const tensorscope::RoSyLICResult r = tensorscope::NRoSyLIC(f, p);
    const std::vector<float> naive = tensorscope::NaiveNRoSyLIC(f, p);
    double meanDiff = 0.0;
    for (size_t i = 0; i < naive.size(); ++i)
    {
      meanDiff += std::abs(naive[i] - r.I[i]) / naive.size();
    }
    EXPECT_LT(meanDiff, 0.005) << "n=" << n;
  }
}

TEST(NRoSyLIC, DeterministicOverThreads)
{
  tensorscope::RoSyImage f = ConstantField(64, 4, 0.1);
  for (size_t i = 0; i < f.W.size(); ++i)
  {
    const int x = static_cast<int>(i % 64), y = static_cast<int>(i / 64);
    f.W[i] = std::complex<float>(float(x - 20), float(y - 33)) * std::complex<float>(float(x - 40), -float(y - 30));
  }
  tensorscope::RoSyLICParameters p;
  p.Threads = 1;
  const auto a = tensorscope::NRoSyLIC(f, p).Final;
  p.Threads = 3;
  const auto b = tensorscope::NRoSyLIC(f, p).Final;
  EXPECT_EQ(a, b);
  EXPECT_EQ(tensorscope::NaiveNRoSyLIC(f, p), tensorscope::NaiveNRoSyLIC(f, tensorscope::RoSyLICParameters()));
}

TEST(NRoSyLIC, BadAndSingularFields)
{
  tensorscope::RoSyImage f = ConstantField(16, 4, 0.0);
  EXPECT_TRUE(tensorscope::CheckRoSyImage(f).empty());
  f.N = 0;
  EXPECT_NE(tensorscope::CheckRoSyImage(f).find("order N must be positive"), std::string::npos);
  f.N = -3;
  EXPECT_FALSE(tensorscope::CheckRoSyImage(f).empty());
  f.N = 4;
  std::fill(f.W.begin(), f.W.end(), std::complex<float>(0.0f, 0.0f));
  EXPECT_NE(tensorscope::CheckRoSyImage(f).find("zero everywhere"), std::string::npos);
  f.W[5] = std::complex<float>(std::nanf(""), 0.0f);
  EXPECT_NE(tensorscope::CheckRoSyImage(f).find("non-finite"), std::string::npos);
  f.W.pop_back();
  EXPECT_NE(tensorscope::CheckRoSyImage(f).find("values for"), std::string::npos);

  // Isolated singularities (exact zeros at pixels, a +1/4 and a -1/4 one):
  // finite output in [0, 1] everywhere, the zero pixels keep their noise.
  tensorscope::RoSyImage s;
  s.Width = s.Height = 33;
  s.N = 4;
  for (int y = 0; y < 33; ++y)
  {
    for (int x = 0; x < 33; ++x)
    {
      s.W.push_back(std::complex<float>(float(x - 8), float(y - 16)) * std::complex<float>(float(x - 24), -float(y - 16)));
    }
  }
  ASSERT_TRUE(tensorscope::CheckRoSyImage(s).empty());
  for (bool naive : { false, true })
  {
    const std::vector<float> out = naive ? tensorscope::NaiveNRoSyLIC(s, tensorscope::RoSyLICParameters()) : tensorscope::NRoSyLIC(s, tensorscope::RoSyLICParameters()).Final;
    for (float v : out)
    {
      EXPECT_TRUE(std::isfinite(v));
      EXPECT_GE(v, 0.0f);
      EXPECT_LE(v, 1.0f);
    }
  }
}

TEST(NRoSyLIC, FastLICAgreesWithPerPixelKernels)
{
  // Streamline reuse: same statistics as per-pixel kernels, strongly
  // correlated images, and tiles fixed so that threads do not matter.
  tensorscope::RoSyImage f = ConstantField(128, 4, 0.3);
  for (size_t i = 0; i < f.W.size(); ++i)
  {
    const float x = static_cast<float>(i % 128), y = static_cast<float>(i / 128);
    f.W[i] = std::complex<float>(x - 40.5f, y - 60.5f) * std::complex<float>(x - 90.5f, -(y - 70.5f));
  }
  tensorscope::RoSyLICParameters p = Plain();
  const tensorscope::RoSyLICResult slow = tensorscope::NRoSyLIC(f, p);
  p.FastLIC = true;
  const tensorscope::RoSyLICResult fast = tensorscope::NRoSyLIC(f, p);
  const Moments a = MomentsOf(Interior(slow.Final, 128, 12)), b = MomentsOf(Interior(fast.Final, 128, 12));
  EXPECT_NEAR(b.Mean, 0.5, 0.01);
  EXPECT_NEAR(b.Std / a.Std, 1.0, 0.25);
  double cov = 0.0;
  for (size_t i = 0; i < f.W.size(); ++i)
  {
    cov += (slow.Final[i] - a.Mean) * (fast.Final[i] - b.Mean) / f.W.size();
  }
  EXPECT_GT(cov / (a.Std * b.Std), 0.6);
  p.Threads = 3;
  EXPECT_EQ(tensorscope::NRoSyLIC(f, p).Final, fast.Final);
}
