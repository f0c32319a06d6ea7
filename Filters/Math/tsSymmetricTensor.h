/**
 * @file tsSymmetricTensor.h
 * @brief Symmetric 3x3 tensors: component layouts, deviator, sorted
 * eigen-decomposition (thesis 2.2.1).
 *
 * VTK-free. Two storage layouts are understood:
 * - 9 components, row-major (VTK's tensor arrays): T00 T01 T02 T10 ... T22;
 * - 6 components in ParaView's symmetric order: XX, YY, ZZ, XY, YZ, XZ.
 *
 * The eigen-decomposition uses Eigen's SelfAdjointEigenSolver: the closed-form
 * `computeDirect` where its result verifies to round-off (residual and
 * orthogonality), else the iterative solver (Householder tridiagonalisation
 * and implicit symmetric QR), because the closed form loses accuracy at and
 * near repeated eigenvalues. The trace is removed first (thesis 2.2.1: T and
 * its deviator have the same eigenvectors), which keeps the eigenvalue
 * differences accurate when the isotropic part dominates.
 */
#ifndef tsSymmetricTensor_h
#define tsSymmetricTensor_h

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tensorscope
{

using Matrix3 = Eigen::Matrix3d;
using Vector3 = Eigen::Vector3d;

/// Tensor from 9 row-major components (any numeric type).
template <typename T>
inline Matrix3 TensorFrom9(const T* c)
{
  Matrix3 m;
  m << double(c[0]), double(c[1]), double(c[2]), double(c[3]), double(c[4]), double(c[5]),
    double(c[6]), double(c[7]), double(c[8]);
  return m;
}

/// Symmetric tensor from 6 components in ParaView's order XX, YY, ZZ, XY, YZ, XZ.
template <typename T>
inline Matrix3 TensorFrom6(const T* c)
{
  Matrix3 m;
  m << double(c[0]), double(c[3]), double(c[5]), double(c[3]), double(c[1]), double(c[4]),
    double(c[5]), double(c[4]), double(c[2]);
  return m;
}

/// Tensor from 6 or 9 components; any other count is a programming error.
template <typename T>
inline Matrix3 TensorFromComponents(const T* c, int numberOfComponents)
{
  return numberOfComponents == 6 ? TensorFrom6(c) : TensorFrom9(c);
}

/// Writes the 9 row-major components.
template <typename T>
inline void TensorTo9(const Matrix3& m, T* c)
{
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      c[3 * i + j] = static_cast<T>(m(i, j));
    }
  }
}

/// Symmetric part (T + T^T)/2.
inline Matrix3 SymmetricPart(const Matrix3& m)
{
  return 0.5 * (m + m.transpose());
}

/// Deviator A = T - trace(T)/3 I (thesis 2.2.1).
inline Matrix3 Deviator(const Matrix3& m)
{
  return m - (m.trace() / 3.0) * Matrix3::Identity();
}

/// Sorted eigen-decomposition of a symmetric tensor.
struct EigenDecomposition
{
  /// Eigenvalues, sorted lambda1 >= lambda2 >= lambda3.
  Vector3 Values = Vector3::Zero();
  /// Columns: major, medium, minor unit eigenvectors; a right-handed frame
  /// (minor = major x medium), each with a deterministic sign (its component of
  /// largest magnitude is positive; the minor follows from the cross product).
  Matrix3 Vectors = Matrix3::Identity();
};

/// Makes the vector's largest-magnitude component positive (ties: the first).
inline void CanonicalSign(Eigen::Ref<Vector3> v)
{
  Eigen::Index k = 0;
  v.cwiseAbs().maxCoeff(&k);
  if (v[k] < 0.0)
  {
    v = -v;
  }
}

/**
 * Eigen-decomposition of the symmetric part of @p t.
 * Accurate at and near repeated eigenvalues: residuals ||T v - lambda v|| are
 * a few ulps of ||T|| and the vectors are orthonormal to round-off. The zero
 * tensor gives zero eigenvalues and the identity frame.
 */
inline EigenDecomposition Decompose(const Matrix3& t)
{
  EigenDecomposition out;
  const Matrix3 s = SymmetricPart(t);
  const double mean = s.trace() / 3.0;
  const Matrix3 a = s - mean * Matrix3::Identity();
  const double scale = a.cwiseAbs().maxCoeff();
  if (scale == 0.0)
  {
    out.Values.setConstant(mean);
    return out; // isotropic (or zero): every frame is an eigenframe
  }
  Vector3 values;
  Matrix3 vectors;
  if (a(0, 1) == 0.0 && a(0, 2) == 0.0 && a(1, 2) == 0.0)
  {
    // Diagonal: the eigen-decomposition is exact.
    values = a.diagonal();
    vectors.setIdentity();
  }
  else
  {
    // Fast closed form first; it is accepted only when its residual and
    // orthogonality are at round-off level, which fails near repeated
    // eigenvalues. Then the iterative solver (tridiagonalisation + implicit
    // QR) is used, which is accurate there too.
    Eigen::SelfAdjointEigenSolver<Matrix3> solver;
    solver.computeDirect(a);
    values = solver.eigenvalues();
    vectors = solver.eigenvectors();
    const double tolerance = 64.0 * std::numeric_limits<double>::epsilon();
    const double residual = (a * vectors - vectors * values.asDiagonal()).cwiseAbs().maxCoeff();
    const double orthogonality =
      (vectors.transpose() * vectors - Matrix3::Identity()).cwiseAbs().maxCoeff();
    if (!(residual <= tolerance * scale) || !(orthogonality <= tolerance))
    {
      solver.compute(a, Eigen::ComputeEigenvectors);
      values = solver.eigenvalues();
      vectors = solver.eigenvectors();
    }
  }
  // Sort descending: lambda1 >= lambda2 >= lambda3.
  int order[3] = { 0, 1, 2 };
  std::sort(order, order + 3, [&](int i, int j) { return values[i] > values[j]; });
  for (int i = 0; i < 3; ++i)
  {
    out.Values[i] = values[order[i]] + mean;
    out.Vectors.col(i) = vectors.col(order[i]);
  }
  CanonicalSign(out.Vectors.col(0));
  CanonicalSign(out.Vectors.col(1));
  out.Vectors.col(2) = out.Vectors.col(0).cross(out.Vectors.col(1));
  return out;
}

} // namespace tensorscope

#endif
