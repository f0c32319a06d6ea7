// Unit tests of tsSymmetricTensor.h and tsTensorInvariants.h: layouts, sorted
// eigen-decomposition, mode (eqs. 2.18-2.21), discriminant (eqs. 2.22-2.23),
// LP-type angle (eq. 5.1), lune coordinates (6.1.1) and the linear / planar /
// neutral class (2.2.1). Expected values are computed here by independent
// means (traces of powers, determinants, constructed eigenframes), never by
// the functions under test.
#include "tsAnalyticFlows.h"
#include "tsSymmetricTensor.h"
#include "tsTensorInvariants.h"

#include "tsCoreTestScale.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <string>

namespace ts = tensorscope;
using ts::Matrix3;
using ts::Vector3;

namespace
{

const double Pi = 3.14159265358979323846;
const double HalfPi = 0.5 * Pi;

/// Number of random tensors for the big randomised tests: @p full scaled by
/// tstest::CoreTestScale() (at least 1000).
std::size_t TestCount(std::size_t full)
{
  return std::max<std::size_t>(1000, static_cast<std::size_t>(double(full) * tstest::CoreTestScale()));
}

std::string Format(const Matrix3& m)
{
  std::ostringstream os;
  os << std::setprecision(17) << "[" << m.row(0) << "; " << m.row(1) << "; " << m.row(2) << "]";
  return os.str();
}

class Random
{
public:
  explicit Random(std::uint64_t seed)
    : Engine(seed)
  {
  }
  double Uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(this->Engine); }
  double Normal() { return std::normal_distribution<double>(0.0, 1.0)(this->Engine); }
  int Integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(this->Engine); }

  /// Uniformly distributed rotation (unit quaternion from 4 normal deviates).
  Matrix3 Rotation()
  {
    double w, x, y, z, n;
    do
    {
      w = this->Normal();
      x = this->Normal();
      y = this->Normal();
      z = this->Normal();
      n = std::sqrt(w * w + x * x + y * y + z * z);
    } while (n < 1e-3);
    w /= n;
    x /= n;
    y /= n;
    z /= n;
    Matrix3 r;
    r << 1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w), //
      2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),   //
      2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y);
    return r;
  }

  /// Symmetric tensor with entries uniform in [-1, 1].
  Matrix3 Symmetric()
  {
    Matrix3 m;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = i; j < 3; ++j)
      {
        m(i, j) = m(j, i) = this->Uniform(-1.0, 1.0);
      }
    }
    return m;
  }

  Matrix3 General()
  {
    Matrix3 m;
    for (int i = 0; i < 9; ++i)
    {
      m(i / 3, i % 3) = this->Uniform(-1.0, 1.0);
    }
    return m;
  }

  std::mt19937_64 Engine;
};

/// R diag(d) R^T, symmetrised exactly.
Matrix3 FromEigen(const Matrix3& r, const Vector3& d)
{
  const Matrix3 m = r * d.asDiagonal() * r.transpose();
  return 0.5 * (m + m.transpose());
}

/// Tests' own textbook mode: sqrt(2) mu3 / mu2^(3/2) with mu2, mu3 of eqs.
/// 2.19-2.21 from traces of powers of the deviator (sum_i (lambda_i - mu1)^k
/// = trace(A^k)), no eigenvalues involved.
double TextbookMode(const Matrix3& t)
{
  const Matrix3 s = 0.5 * (t + t.transpose());
  const Matrix3 a = s - (s.trace() / 3.0) * Matrix3::Identity();
  const Matrix3 a2 = a * a;
  const double mu2 = a2.trace() / 3.0;
  const double mu3 = (a2 * a).trace() / 3.0;
  return std::sqrt(2.0) * mu3 / std::pow(mu2, 1.5);
}

// ---------------------------------------------------------------------------
// Eigen-decomposition on many random tensors

enum Kind
{
  Generic = 0,
  LinearRepeated,  // R diag(a, b, b) R^T, a > b
  PlanarRepeated,  // R diag(a, a, b) R^T, a > b
  NearlyRepeated,  // spread 1e-12 (relative) in one pair
  LargeIsotropic,  // c I + small deviator, |c| = 1e6
  ExactIsotropic,  // c I
  Zero,
  NumberOfKinds
};

const char* KindName(int k)
{
  static const char* names[] = { "generic", "linear repeated", "planar repeated", "nearly repeated",
    "large isotropic part", "exactly isotropic", "zero" };
  return names[k];
}

struct KindStats
{
  std::size_t Count = 0;
  std::size_t Failures = 0;
  double MaxResidual = 0.0;      // max_i ||T v_i - lambda_i v_i|| / ||T||
  double MaxOrthogonality = 0.0; // ||V^T V - I||
  double MaxDeterminant = 0.0;   // |det V - 1|
  double MaxValueError = 0.0;    // |lambda_i - expected_i| / ||T|| (known spectra)
  double MaxFrameError = 0.0;    // large isotropic part: ||v_i -+ R e_i||
};

} // namespace

TEST(SymmetricTensor, DecomposeRandomTensors)
{
  const std::size_t n = TestCount(1000000);
  Random rng(0x5eed7e5503ULL);
  std::array<KindStats, NumberOfKinds> stats;
  int reported = 0;

  for (std::size_t i = 0; i < n; ++i)
  {
    // Kinds in turn; generic ones twice as often.
    const int slot = int(i % (NumberOfKinds + 1));
    const int kind = slot == NumberOfKinds ? Generic : slot;
    // Half of the tensors get a scale 10^u, u uniform in [-100, 100].
    const double scale = (i / (NumberOfKinds + 1)) % 2 ? std::pow(10.0, rng.Uniform(-100.0, 100.0)) : 1.0;

    Matrix3 t;
    Vector3 expected = Vector3::Zero();
    bool known = true;
    Matrix3 frame = Matrix3::Identity();
    double isotropic = 0.0;
    switch (kind)
    {
      case Generic:
        t = scale * rng.Symmetric();
        known = false;
        break;
      case LinearRepeated:
      case PlanarRepeated:
      {
        double a = rng.Uniform(-1.0, 1.0), b = rng.Uniform(-1.0, 1.0);
        if (a < b)
        {
          std::swap(a, b);
        }
        expected = kind == LinearRepeated ? Vector3(a, b, b) : Vector3(a, a, b);
        expected *= scale;
        t = FromEigen(rng.Rotation(), expected);
        break;
      }
      case NearlyRepeated:
      {
        double a = rng.Uniform(0.1, 1.0) * (rng.Integer(0, 1) ? 1.0 : -1.0);
        double c = rng.Uniform(-2.0, 2.0);
        const double b = a * (1.0 + 1e-12 * rng.Uniform(0.5, 1.0)); // spread ~1e-12 relative
        std::array<double, 3> l = { a, b, c };
        std::sort(l.begin(), l.end(), [](double x, double y) { return x > y; });
        expected = scale * Vector3(l[0], l[1], l[2]);
        t = FromEigen(rng.Rotation(), expected);
        break;
      }
      case LargeIsotropic:
      {
        // Well separated deviator eigenvalues (gaps >= 0.4) so that the frame
        // is determined to ~1e-9 by the stored entries.
        std::array<double, 3> l = { rng.Uniform(0.6, 1.0), rng.Uniform(-0.2, 0.2), rng.Uniform(-1.0, -0.6) };
        isotropic = rng.Integer(0, 1) ? 1e6 : -1e6;
        frame = rng.Rotation();
        expected = Vector3(l[0], l[1], l[2]); // of the deviator part; checked below
        t = scale * (isotropic * Matrix3::Identity() + FromEigen(frame, expected));
        expected = scale * (expected + Vector3::Constant(isotropic));
        break;
      }
      case ExactIsotropic:
      {
        const double c = scale * rng.Uniform(-1.0, 1.0);
        t = c * Matrix3::Identity();
        expected.setConstant(c);
        break;
      }
      case Zero:
      default:
        t.setZero();
        break;
    }

    const ts::EigenDecomposition e = ts::Decompose(t);
    const double norm = t.norm();
    KindStats& st = stats[kind];
    ++st.Count;
    const Vector3& l = e.Values;
    const Matrix3& v = e.Vectors;

    double residual = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      residual = std::max(residual, (t * v.col(k) - l[k] * v.col(k)).norm());
    }
    residual = norm > 0.0 ? residual / norm : residual;
    const double orthogonality = (v.transpose() * v - Matrix3::Identity()).norm();
    const double determinant = std::abs(v.determinant() - 1.0);
    double valueError = 0.0;
    if (known)
    {
      valueError = (l - expected).cwiseAbs().maxCoeff();
      valueError = norm > 0.0 ? valueError / norm : valueError;
    }
    double frameError = 0.0;
    if (kind == LargeIsotropic)
    {
      for (int k = 0; k < 3; ++k)
      {
        const Vector3 r = frame.col(k);
        frameError = std::max(frameError, std::min((v.col(k) - r).norm(), (v.col(k) + r).norm()));
      }
    }
    // Deterministic signs: the largest-magnitude component of the major and
    // medium eigenvectors is positive.
    bool signs = true;
    for (int k = 0; k < 2; ++k)
    {
      Eigen::Index m = 0;
      v.col(k).cwiseAbs().maxCoeff(&m);
      signs = signs && v(m, k) > 0.0;
    }
    const bool sorted = l[0] >= l[1] && l[1] >= l[2];
    const bool finite = l.allFinite() && v.allFinite();
    bool ok = finite && sorted && signs && residual <= 1e-9 && orthogonality <= 1e-12 && determinant <= 1e-12 &&
      valueError <= 1e-12 && frameError <= 1e-8;
    if (kind == Zero)
    {
      ok = ok && l == Vector3::Zero() && v == Matrix3::Identity();
    }

    st.MaxResidual = std::max(st.MaxResidual, residual);
    st.MaxOrthogonality = std::max(st.MaxOrthogonality, orthogonality);
    st.MaxDeterminant = std::max(st.MaxDeterminant, determinant);
    st.MaxValueError = std::max(st.MaxValueError, valueError);
    st.MaxFrameError = std::max(st.MaxFrameError, frameError);
    if (!ok)
    {
      ++st.Failures;
      if (reported++ < 5)
      {
        ADD_FAILURE() << KindName(kind) << " tensor #" << i << " T = " << Format(t) << std::setprecision(17)
                      << "\n  values " << l.transpose() << " expected " << expected.transpose()
                      << "\n  residual " << residual << " orthogonality " << orthogonality << " |det-1| "
                      << determinant << " value error " << valueError << " frame error " << frameError
                      << " sorted " << sorted << " signs " << signs;
      }
    }
  }

  for (int k = 0; k < NumberOfKinds; ++k)
  {
    const KindStats& st = stats[k];
    EXPECT_GT(st.Count, 0u) << KindName(k);
    EXPECT_EQ(st.Failures, 0u) << KindName(k);
    std::cout << std::setw(22) << KindName(k) << ": " << std::setw(7) << st.Count << " tensors, max residual/||T|| "
              << st.MaxResidual << ", ||V^T V - I|| " << st.MaxOrthogonality << ", |det V - 1| " << st.MaxDeterminant
              << ", eigenvalue error/||T|| " << st.MaxValueError << ", frame error " << st.MaxFrameError << "\n";
  }
  EXPECT_LE(stats[Generic].MaxResidual, 1e-9);
}

TEST(SymmetricTensor, DecomposeUsesSymmetricPart)
{
  Random rng(11);
  for (int i = 0; i < 1000; ++i)
  {
    const Matrix3 m = rng.General();
    const Matrix3 s = 0.5 * (m + m.transpose());
    const ts::EigenDecomposition a = ts::Decompose(m), b = ts::Decompose(s);
    EXPECT_EQ(a.Values, b.Values);
    EXPECT_EQ(a.Vectors, b.Vectors);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_LE((s * a.Vectors.col(k) - a.Values[k] * a.Vectors.col(k)).norm(), 1e-14 * s.norm());
    }
  }
}

TEST(SymmetricTensor, DecomposeSpecialCases)
{
  // Zero: zero eigenvalues and the identity frame.
  const ts::EigenDecomposition z = ts::Decompose(Matrix3::Zero());
  EXPECT_EQ(z.Values, Vector3::Zero());
  EXPECT_EQ(z.Vectors, Matrix3::Identity());

  // Isotropic: the common eigenvalue, any frame (here the identity).
  const ts::EigenDecomposition iso = ts::Decompose(-2.5 * Matrix3::Identity());
  EXPECT_EQ(iso.Values, Vector3::Constant(-2.5));
  EXPECT_EQ(iso.Vectors, Matrix3::Identity());

  // Diagonal, unsorted: sorted values, permuted axes with positive signs.
  Matrix3 d = Vector3(1.0, 3.0, -2.0).asDiagonal();
  const ts::EigenDecomposition e = ts::Decompose(d);
  EXPECT_LE((e.Values - Vector3(3.0, 1.0, -2.0)).norm(), 1e-15);
  Matrix3 expected;
  expected << 0, 1, 0, //
    1, 0, 0,           //
    0, 0, -1;          // minor = major x medium = e_y x e_x = -e_z
  EXPECT_LE((e.Vectors - expected).norm(), 1e-15);
  EXPECT_NEAR(e.Vectors.determinant(), 1.0, 1e-15);

  // 2x2 block with a known rotation.
  const double c = std::cos(0.3), s = std::sin(0.3);
  Matrix3 r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  const ts::EigenDecomposition f = ts::Decompose(FromEigen(r, Vector3(5.0, 2.0, 1.0)));
  EXPECT_NEAR(f.Values[0], 5.0, 1e-14);
  EXPECT_NEAR(f.Values[1], 2.0, 1e-14);
  EXPECT_NEAR(f.Values[2], 1.0, 1e-14);
  EXPECT_LE((f.Vectors.col(0) - Vector3(c, s, 0)).norm(), 1e-14);
  EXPECT_LE((f.Vectors.col(1) - Vector3(-s, c, 0)).norm(), 1e-14);
  EXPECT_LE((f.Vectors.col(2) - Vector3(0, 0, 1)).norm(), 1e-14);
}

// ---------------------------------------------------------------------------
// Layouts

TEST(SymmetricTensor, Layouts)
{
  // ParaView's symmetric order: XX, YY, ZZ, XY, YZ, XZ.
  const double six[6] = { 1, 2, 3, 4, 5, 6 };
  const Matrix3 m6 = ts::TensorFrom6(six);
  Matrix3 e6;
  e6 << 1, 4, 6, //
    4, 2, 5,     //
    6, 5, 3;
  EXPECT_EQ(m6, e6);
  const float six32[6] = { 1.5f, -2.0f, 3.25f, 0.5f, -0.75f, 8.0f };
  Matrix3 e6f;
  e6f << 1.5, 0.5, 8.0, //
    0.5, -2.0, -0.75,   //
    8.0, -0.75, 3.25;
  EXPECT_EQ(ts::TensorFrom6(six32), e6f);
  EXPECT_EQ(ts::TensorFromComponents(six, 6), e6);

  // VTK's 9 components, row-major (a non-symmetric tensor shows the order).
  const double nine[9] = { 1, 2, 3, 4, 5, 6, 7, 8, 9 };
  Matrix3 e9;
  e9 << 1, 2, 3, //
    4, 5, 6,     //
    7, 8, 9;
  EXPECT_EQ(ts::TensorFrom9(nine), e9);
  EXPECT_EQ(ts::TensorFromComponents(nine, 9), e9);
  const int nineInt[9] = { 1, 2, 3, 4, 5, 6, 7, 8, 9 };
  EXPECT_EQ(ts::TensorFrom9(nineInt), e9);

  // Round trips.
  Random rng(5);
  for (int i = 0; i < 100; ++i)
  {
    double c[9], back[9];
    float cf[9], backf[9];
    for (int k = 0; k < 9; ++k)
    {
      c[k] = rng.Uniform(-1e3, 1e3);
      cf[k] = float(c[k]);
    }
    ts::TensorTo9(ts::TensorFrom9(c), back);
    ts::TensorTo9(ts::TensorFrom9(cf), backf);
    for (int k = 0; k < 9; ++k)
    {
      EXPECT_EQ(back[k], c[k]);
      EXPECT_EQ(backf[k], cf[k]);
    }
    // 6 -> 9 -> matrix gives the same symmetric tensor.
    ts::TensorTo9(ts::TensorFrom6(c), back);
    EXPECT_EQ(ts::TensorFrom9(back), ts::TensorFrom6(c));
    EXPECT_EQ(back[1], c[3]); // XY
    EXPECT_EQ(back[5], c[4]); // YZ
    EXPECT_EQ(back[2], c[5]); // XZ
    EXPECT_EQ(back[6], c[5]);
  }

  // Symmetric part and deviator.
  const Matrix3 s = ts::SymmetricPart(e9);
  EXPECT_EQ(s, s.transpose());
  EXPECT_EQ(s(0, 1), 3.0);
  EXPECT_EQ(s(0, 2), 5.0);
  EXPECT_EQ(s(1, 2), 7.0);
  EXPECT_EQ(s.diagonal(), e9.diagonal());
  const Matrix3 dev = ts::Deviator(e9);
  EXPECT_NEAR(dev.trace(), 0.0, 1e-14);
  EXPECT_EQ(dev(0, 0), 1.0 - 5.0);
  EXPECT_EQ(dev(0, 1), 2.0);
}

// ---------------------------------------------------------------------------
// Mode and class

TEST(TensorInvariants, ModeOfDegenerateAndNeutralTensors)
{
  Random rng(21);
  const std::size_t count = TestCount(20000);
  for (std::size_t i = 0; i < count; ++i)
  {
    const Matrix3 r = rng.Rotation();
    const double s = rng.Uniform(0.01, 100.0);
    const double iso = s * rng.Uniform(-10.0, 10.0);
    const Matrix3 id = iso * Matrix3::Identity();

    const Matrix3 linear = FromEigen(r, s * Vector3(2.0, -1.0, -1.0)) + id;
    const ts::TensorInvariants li = ts::ComputeInvariants(linear);
    EXPECT_EQ(li.Mode, 1.0) << Format(linear);
    EXPECT_EQ(li.Class, ts::TensorClass::Linear);
    EXPECT_NEAR(li.LPTypeAngle, HalfPi, 1e-12);
    EXPECT_NEAR(li.LuneTheta, -1.0, 1e-12);

    const Matrix3 planar = FromEigen(r, s * Vector3(1.0, 1.0, -2.0)) + id;
    const ts::TensorInvariants pi = ts::ComputeInvariants(planar);
    EXPECT_EQ(pi.Mode, -1.0) << Format(planar);
    EXPECT_EQ(pi.Class, ts::TensorClass::Planar);
    EXPECT_NEAR(pi.LPTypeAngle, -HalfPi, 1e-12);
    EXPECT_NEAR(pi.LuneTheta, 1.0, 1e-12);

    const Matrix3 neutral = FromEigen(r, s * Vector3(1.0, 0.0, -1.0)) + id;
    const ts::TensorInvariants ni = ts::ComputeInvariants(neutral, 1e-10);
    EXPECT_LE(std::abs(ni.Mode), 1e-12) << Format(neutral);
    EXPECT_EQ(ni.Class, ts::TensorClass::Neutral);
    EXPECT_LE(std::abs(ni.LPTypeAngle), 1e-12);
    EXPECT_LE(std::abs(ni.LuneTheta), 1e-12);
    if (::testing::Test::HasFailure())
    {
      break;
    }
  }

  // Unrotated: the gaps are exact, so are all shape quantities.
  const ts::TensorInvariants l = ts::ComputeInvariants(Vector3(2.0, -1.0, -1.0).asDiagonal().toDenseMatrix());
  EXPECT_EQ(l.Mode, 1.0);
  EXPECT_DOUBLE_EQ(l.LPTypeAngle, HalfPi);
  EXPECT_EQ(l.LuneTheta, -1.0);
  EXPECT_EQ(l.Class, ts::TensorClass::Linear);
  const ts::TensorInvariants p = ts::ComputeInvariants(Vector3(1.0, -2.0, 1.0).asDiagonal().toDenseMatrix());
  EXPECT_EQ(p.Mode, -1.0);
  EXPECT_DOUBLE_EQ(p.LPTypeAngle, -HalfPi);
  EXPECT_EQ(p.LuneTheta, 1.0);
  EXPECT_EQ(p.Class, ts::TensorClass::Planar);
  const ts::TensorInvariants n = ts::ComputeInvariants(Vector3(-1.0, 0.0, 1.0).asDiagonal().toDenseMatrix());
  EXPECT_EQ(n.Mode, 0.0);
  EXPECT_EQ(n.LPTypeAngle, 0.0);
  EXPECT_EQ(n.LuneTheta, 0.0);
  EXPECT_EQ(n.Class, ts::TensorClass::Neutral);
}

TEST(TensorInvariants, ModeMatchesTextbookFormula)
{
  Random rng(22);
  const std::size_t n = TestCount(100000);
  std::size_t linear = 0, planar = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const Matrix3 t = rng.Symmetric() + rng.Uniform(-3.0, 3.0) * Matrix3::Identity();
    const ts::TensorInvariants inv = ts::ComputeInvariants(t);
    const double expected = TextbookMode(t);
    ASSERT_NEAR(inv.Mode, expected, 1e-10) << Format(t);
    ASSERT_LE(std::abs(inv.Mode), 1.0);

    // Class from the sign of the deviator's medium eigenvalue; independently,
    // det(A) = lambda1 lambda2 lambda3 has the opposite sign (lambda1 > 0 > lambda3).
    const Matrix3 a = ts::Deviator(t);
    Eigen::SelfAdjointEigenSolver<Matrix3> solver(a, Eigen::EigenvaluesOnly);
    const double medium = solver.eigenvalues()[1];
    const double det = a.determinant();
    const double an = a.norm();
    if (std::abs(medium) > 1e-8 * an && std::abs(det) > 1e-8 * an * an * an)
    {
      const ts::TensorClass expectedClass = medium < 0.0 ? ts::TensorClass::Linear : ts::TensorClass::Planar;
      ASSERT_EQ(inv.Class, expectedClass) << Format(t);
      ASSERT_EQ(det > 0.0, expectedClass == ts::TensorClass::Linear) << Format(t);
      ASSERT_EQ(inv.Mode > 0.0, expectedClass == ts::TensorClass::Linear) << Format(t);
      (expectedClass == ts::TensorClass::Linear ? linear : planar)++;
    }
    // The gaps formula agrees with mode = 3 sqrt(6) det(A / ||A||) too.
    ASSERT_NEAR(inv.Mode, 3.0 * std::sqrt(6.0) * det / (an * an * an), 1e-10);
  }
  EXPECT_GT(linear, n / 10);
  EXPECT_GT(planar, n / 10);
}

TEST(TensorInvariants, ModeFromGaps)
{
  EXPECT_EQ(ts::ModeFromGaps(0.0, 0.0), 0.0);
  EXPECT_EQ(ts::ModeFromGaps(1.0, 0.0), 1.0);
  EXPECT_EQ(ts::ModeFromGaps(0.0, 1.0), -1.0);
  EXPECT_EQ(ts::ModeFromGaps(2.0, 2.0), 0.0);
  // Gaps (3, 1): eigenvalues (4, 1, 0) -> deviator (7, -2, -5)/3.
  EXPECT_NEAR(ts::ModeFromGaps(3.0, 1.0), TextbookMode(Vector3(4.0, 1.0, 0.0).asDiagonal().toDenseMatrix()), 1e-15);
  // Scale invariance, also at the ends of the double range.
  Random rng(23);
  for (int i = 0; i < 1000; ++i)
  {
    const double a = rng.Uniform(0.0, 1.0), b = rng.Uniform(0.0, 1.0);
    const double m = ts::ModeFromGaps(a, b);
    EXPECT_NEAR(ts::ModeFromGaps(1e-300 * a, 1e-300 * b), m, 1e-14);
    EXPECT_NEAR(ts::ModeFromGaps(1e300 * a, 1e300 * b), m, 1e-14);
    EXPECT_NEAR(ts::ModeFromGaps(b, a), -m, 1e-15); // antisymmetric
    EXPECT_EQ(ts::ClassifyFromGaps(a, b), a > b ? ts::TensorClass::Linear : ts::TensorClass::Planar);
  }
  EXPECT_EQ(ts::ClassifyFromGaps(1.0, 1.0), ts::TensorClass::Neutral);
  EXPECT_EQ(ts::ClassifyFromGaps(1.0, 1.0 + 1e-9), ts::TensorClass::Planar);
  EXPECT_EQ(ts::ClassifyFromGaps(1.0, 1.0 + 1e-9, 1e-8), ts::TensorClass::Neutral);
  EXPECT_EQ(ts::ClassifyFromGaps(0.0, 0.0), ts::TensorClass::Neutral);
}

TEST(TensorInvariants, ZeroAndIsotropicTensors)
{
  for (double c : { 0.0, 1.0, -3.0, 1e-200, 1e200 })
  {
    const ts::TensorInvariants inv = ts::ComputeInvariants(c * Matrix3::Identity());
    EXPECT_EQ(inv.Mode, 0.0) << c;
    EXPECT_EQ(inv.Class, ts::TensorClass::Neutral) << c;
    EXPECT_EQ(inv.LPTypeAngle, 0.0) << c;
    EXPECT_EQ(inv.LuneTheta, 0.0) << c;
    EXPECT_EQ(inv.Discriminant, 0.0) << c;
    EXPECT_EQ(inv.DeviatorMagnitude, 0.0) << c;
    EXPECT_EQ(inv.DeviatorDeterminant, 0.0) << c;
  }
  const ts::TensorInvariants zero = ts::ComputeInvariants(Matrix3::Zero());
  EXPECT_EQ(zero.Magnitude, 0.0);
  EXPECT_EQ(zero.LuneRho, 0.0);
  EXPECT_EQ(zero.LunePhi, 0.0);
  EXPECT_EQ(zero.Trace, 0.0);
}

// ---------------------------------------------------------------------------
// Discriminant

TEST(TensorInvariants, Discriminant)
{
  Random rng(31);
  const std::size_t n = TestCount(100000);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const Matrix3 t = rng.Symmetric() + rng.Uniform(-1.0, 1.0) * Matrix3::Identity();
    const Matrix3 a = ts::Deviator(t);
    const double an = a.norm();
    const double det = a.determinant();
    const double traceless = std::pow(an, 6) / 2.0 - 27.0 * det * det;
    // Well conditioned only: D not much smaller than the terms that cancel,
    // in ||A||^6/2 - 27 det(A)^2 and in eq. 2.23 (P, Q, R of T).
    const double p = t.trace(), q = 0.5 * (p * p - (t * t).trace()), r = t.determinant();
    const double largestTerm = std::max({ std::abs(q * q * p * p), std::abs(4 * r * p * p * p),
      std::abs(4 * q * q * q), std::abs(18 * p * q * r), std::abs(27 * r * r), std::pow(an, 6) });
    if (traceless < 1e-3 * largestTerm)
    {
      continue;
    }
    ++checked;
    const ts::TensorInvariants inv = ts::ComputeInvariants(t);
    const double fromInvariants = ts::DiscriminantFromInvariants(t);
    ASSERT_NEAR(inv.Discriminant, fromInvariants, 1e-8 * traceless) << Format(t);
    ASSERT_NEAR(inv.Discriminant, traceless, 1e-8 * traceless) << Format(t);
    ASSERT_NEAR(inv.DeviatorDeterminant, det, 1e-12 * an * an * an) << Format(t);
    ASSERT_NEAR(inv.DeviatorMagnitude, an, 1e-13 * an);
    // Shift invariance of eq. 2.23.
    ASSERT_NEAR(ts::DiscriminantFromInvariants(a), fromInvariants, 1e-8 * traceless);
  }
  EXPECT_GT(checked, n / 5);

  // eq. 2.23 by hand: eigenvalues (3, 1, -1): D = 2^2 2^2 4^2 = 256.
  EXPECT_EQ(ts::DiscriminantFromInvariants(Vector3(3.0, 1.0, -1.0).asDiagonal().toDenseMatrix()), 256.0);
  EXPECT_EQ(ts::ComputeInvariants(Vector3(1.0, 3.0, -1.0).asDiagonal().toDenseMatrix()).Discriminant, 256.0);

  // Exactly degenerate diagonal tensors: exactly zero both ways.
  for (const Vector3& d : { Vector3(3, 1, 1), Vector3(2, 2, -5), Vector3(-1, 4, -1), Vector3(4, 4, 4),
         Vector3(0, 0, 0), Vector3(0.1, 0.1, 0.7) })
  {
    const Matrix3 t = d.asDiagonal();
    EXPECT_EQ(ts::ComputeInvariants(t).Discriminant, 0.0) << d.transpose();
    if (d != Vector3(0.1, 0.1, 0.7))
    {
      EXPECT_EQ(ts::DiscriminantFromInvariants(t), 0.0) << d.transpose(); // integer arithmetic
    }
  }
  // Rotated degenerate tensors: zero to round-off in the gaps form.
  for (int i = 0; i < 1000; ++i)
  {
    const Matrix3 t = FromEigen(rng.Rotation(), Vector3(1.0, -0.5, -0.5));
    EXPECT_LE(ts::ComputeInvariants(t).Discriminant, 1e-28);
  }
}

// ---------------------------------------------------------------------------
// LP-type angle (eq. 5.1) and lune (6.1.1)

TEST(TensorInvariants, LPTypeAngleAndLune)
{
  Random rng(41);
  const std::size_t n = TestCount(100000);
  for (std::size_t i = 0; i < n; ++i)
  {
    const Matrix3 t = rng.Symmetric() + rng.Uniform(-2.0, 2.0) * Matrix3::Identity();
    const ts::TensorInvariants inv = ts::ComputeInvariants(t);
    Eigen::SelfAdjointEigenSolver<Matrix3> solver(t, Eigen::EigenvaluesOnly);
    const double l1 = solver.eigenvalues()[2], l2 = solver.eigenvalues()[1], l3 = solver.eigenvalues()[0];
    if (l1 - l2 < 1e-6 || l2 - l3 < 1e-6)
    {
      continue;
    }
    // eq. 5.1
    ASSERT_NEAR(inv.LPTypeAngle, 2.0 * std::atan((l1 - l2) / (l2 - l3)) - HalfPi, 1e-9) << Format(t);
    ASSERT_LE(std::abs(inv.LPTypeAngle), HalfPi);
    // theta: (2 lambda2 - (lambda1 + lambda3)) / (lambda1 - lambda3)
    ASSERT_NEAR(inv.LuneTheta, (2.0 * l2 - (l1 + l3)) / (l1 - l3), 1e-9) << Format(t);
    // rho = magnitude = Frobenius norm; phi = sqrt(3) mean / rho
    ASSERT_NEAR(inv.LuneRho, t.norm(), 1e-14 * t.norm());
    ASSERT_EQ(inv.LuneRho, inv.Magnitude);
    ASSERT_NEAR(inv.LunePhi, t.trace() / (std::sqrt(3.0) * t.norm()), 1e-13);
    ASSERT_NEAR(inv.Trace, t.trace(), 1e-15);
    // Same sign for the class, the mode, the LP-type angle and -theta.
    const int sign = inv.Class == ts::TensorClass::Linear ? 1 : (inv.Class == ts::TensorClass::Planar ? -1 : 0);
    ASSERT_EQ(sign, (inv.Mode > 0) - (inv.Mode < 0));
    ASSERT_EQ(sign, (inv.LPTypeAngle > 0) - (inv.LPTypeAngle < 0));
    ASSERT_EQ(sign, (inv.LuneTheta < 0) - (inv.LuneTheta > 0));
  }

  // phi: +1 positive isotropic, -1 negative isotropic, 0 traceless.
  EXPECT_DOUBLE_EQ(ts::ComputeInvariants(2.0 * Matrix3::Identity()).LunePhi, 1.0);
  EXPECT_DOUBLE_EQ(ts::ComputeInvariants(-3.0 * Matrix3::Identity()).LunePhi, -1.0);
  EXPECT_DOUBLE_EQ(ts::ComputeInvariants(2.0 * Matrix3::Identity()).LuneRho, 2.0 * std::sqrt(3.0));
  for (int i = 0; i < 1000; ++i)
  {
    const Matrix3 a = ts::Deviator(rng.Symmetric());
    const ts::TensorInvariants inv = ts::ComputeInvariants(a);
    EXPECT_LE(std::abs(inv.LunePhi), 1e-14);
    EXPECT_NEAR(inv.LuneRho, a.norm(), 1e-14 * a.norm());
    EXPECT_NEAR(inv.DeviatorMagnitude, a.norm(), 1e-14 * a.norm());
  }
  EXPECT_EQ(ts::ComputeInvariants(Vector3(3.0, 0.0, -3.0).asDiagonal().toDenseMatrix()).LunePhi, 0.0);

  // Non-symmetric input: the symmetric part's invariants.
  Matrix3 m;
  m << 1, 2, 0, //
    0, 1, 0,    //
    0, 0, 1;
  const ts::TensorInvariants inv = ts::ComputeInvariants(m);
  EXPECT_NEAR(inv.Magnitude, ts::SymmetricPart(m).norm(), 1e-15);
  EXPECT_NEAR(inv.Eigen.Values[0], 2.0, 1e-15);
  EXPECT_NEAR(inv.Eigen.Values[1], 1.0, 1e-15);
  EXPECT_NEAR(inv.Eigen.Values[2], 0.0, 1e-15);
  EXPECT_EQ(inv.Trace, 3.0);
}

// ---------------------------------------------------------------------------
// Linear tensor field

TEST(LinearTensorField, Evaluate)
{
  Random rng(51);
  ts::LinearTensorField f;
  f.T0 = rng.Symmetric();
  f.Tx = rng.Symmetric();
  f.Ty = rng.General();
  f.Tz = rng.Symmetric();
  const double origin[3] = { 0, 0, 0 };
  EXPECT_EQ(f.Evaluate(origin), f.T0);
  const double ex[3] = { 1, 0, 0 }, ey[3] = { 0, 1, 0 }, ez[3] = { 0, 0, 1 };
  EXPECT_EQ(f.Evaluate(ex), f.T0 + f.Tx);
  EXPECT_EQ(f.Evaluate(ey), f.T0 + f.Ty);
  EXPECT_EQ(f.Evaluate(ez), f.T0 + f.Tz);
  for (int i = 0; i < 1000; ++i)
  {
    const double p[3] = { rng.Uniform(-10, 10), rng.Uniform(-10, 10), rng.Uniform(-10, 10) };
    Matrix3 expected;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        expected(r, c) = f.T0(r, c) + p[0] * f.Tx(r, c) + p[1] * f.Ty(r, c) + p[2] * f.Tz(r, c);
      }
    }
    EXPECT_LE((f.Evaluate(p) - expected).cwiseAbs().maxCoeff(), 1e-14);
  }
  // A default field is zero everywhere.
  const double p[3] = { 1.5, -2.0, 3.0 };
  EXPECT_EQ(ts::LinearTensorField().Evaluate(p), Matrix3::Zero());
}
