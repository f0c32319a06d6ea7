/**
 * @file tsTensorInvariants.h
 * @brief Invariants of a symmetric 3x3 tensor: trace, magnitudes, mode,
 * eigenvalue-manifold (lune) coordinates, LP-type angle, discriminant and the
 * linear / planar / neutral class (thesis 2.2.1, 5.2, 6.1.1).
 *
 * VTK-free. All quantities that describe shape (mode, lune theta, LP-type
 * angle, discriminant) are computed from the eigenvalue gaps
 * a = lambda1 - lambda2 >= 0 and b = lambda2 - lambda3 >= 0 of the sorted
 * eigenvalues. Written in the gaps, the formulas have no cancellation, so
 * they are exact where the tensor is degenerate (a or b is zero) or neutral
 * (a == b) and stay accurate close to those sets.
 */
#ifndef tsTensorInvariants_h
#define tsTensorInvariants_h

#include "tsSymmetricTensor.h"

#include <algorithm>
#include <cmath>

namespace tensorscope
{

/// Linear / planar / neutral classification of the deviator (thesis 2.2.1).
enum class TensorClass : int
{
  Neutral = 0, ///< lambda2(deviator) == 0, also isotropic tensors
  Linear = 1,  ///< lambda2(deviator) < 0, i.e. lambda1 - lambda2 > lambda2 - lambda3
  Planar = 2   ///< lambda2(deviator) > 0
};

struct TensorInvariants
{
  EigenDecomposition Eigen;
  double Trace = 0.0;              ///< P = lambda1 + lambda2 + lambda3
  double Magnitude = 0.0;          ///< ||T|| (Frobenius norm of the symmetric part)
  double DeviatorMagnitude = 0.0;  ///< ||A||, A the deviator
  double Mode = 0.0;               ///< eq. 2.18; +1 linear degenerate, -1 planar degenerate
  double LuneRho = 0.0;            ///< 6.1.1: rho = ||(lambda1, lambda2, lambda3)||
  double LuneTheta = 0.0;          ///< 6.1.1: -1 linear degenerate, 0 neutral, +1 planar degenerate
  double LunePhi = 0.0;            ///< 6.1.1: -1/+1 isotropic contraction/expansion, 0 traceless
  double LPTypeAngle = 0.0;        ///< eq. 5.1: t in [-pi/2, pi/2], +pi/2 linear, -pi/2 planar
  double Discriminant = 0.0;       ///< eq. 2.22 of the deviator (= ||A||^6/2 - 27 det(A)^2)
  double DeviatorDeterminant = 0.0;///< det(A)
  TensorClass Class = TensorClass::Neutral;
};

/**
 * Mode (eq. 2.18, skewness of the eigenvalues) from the eigenvalue gaps
 * a = lambda1 - lambda2, b = lambda2 - lambda3. With mu2, mu3 of eqs. 2.19-2.21,
 * sqrt(2) mu3 / mu2^(3/2) = (a - b)(2a + b)(a + 2b) / (2 (a^2 + ab + b^2)^(3/2)).
 * Exactly +1 for b == 0, -1 for a == 0, 0 for a == b; 0 for isotropic tensors.
 */
inline double ModeFromGaps(double a, double b)
{
  if (a <= 0.0 && b <= 0.0)
  {
    return 0.0;
  }
  if (b <= 0.0)
  {
    return 1.0;
  }
  if (a <= 0.0)
  {
    return -1.0;
  }
  // Scale by the larger gap to avoid overflow/underflow.
  const double s = std::max(a, b);
  const double x = a / s, y = b / s;
  const double q = x * x + x * y + y * y;
  double m = (x - y) * (2.0 * x + y) * (x + 2.0 * y) / (2.0 * q * std::sqrt(q));
  if (std::abs(m) > 0.5)
  {
    // Near the degenerate ends the rounded factors above leave |m| a few ulps
    // off 1. There 1 - |m| = e / (1 + |m|) with e = 1 - m^2 =
    // 27 (x y (x + y))^2 / (4 q^3) (eq. 2.22 over ||A||^6), free of
    // cancellation, so m rounds to exactly +-1 when the smaller gap is tiny.
    const double p = x * y * (x + y);
    const double e = 27.0 * p * p / (4.0 * q * q * q);
    m = std::copysign(1.0 - e / (1.0 + std::abs(m)), m);
  }
  return std::clamp(m, -1.0, 1.0);
}

/**
 * Linear / planar / neutral class from the eigenvalue gaps (thesis 2.2.1:
 * lambda2 of the deviator is (b - a)/3). A tensor is neutral when
 * |a - b| <= tolerance * (a + b); tolerance 0 keeps only exact ties neutral.
 */
inline TensorClass ClassifyFromGaps(double a, double b, double tolerance = 0.0)
{
  if (std::abs(a - b) <= tolerance * (a + b))
  {
    return TensorClass::Neutral;
  }
  return a > b ? TensorClass::Linear : TensorClass::Planar;
}

/**
 * Invariants of the symmetric part of @p t. The deviator's determinant and
 * discriminant are those of A = T - trace(T)/3 I: topology is a property of the
 * deviator (thesis 2.2.1). @p neutralTolerance as in ClassifyFromGaps.
 */
inline TensorInvariants ComputeInvariants(const Matrix3& t, double neutralTolerance = 0.0)
{
  TensorInvariants inv;
  inv.Eigen = Decompose(t);
  const Vector3& l = inv.Eigen.Values;
  const double a = std::max(0.0, l[0] - l[1]);
  const double b = std::max(0.0, l[1] - l[2]);
  const double mean = l.sum() / 3.0;

  inv.Trace = SymmetricPart(t).trace();
  inv.Magnitude = l.norm();
  const Vector3 dev = l - Vector3::Constant(mean);
  inv.DeviatorMagnitude = dev.norm();
  inv.DeviatorDeterminant = dev[0] * dev[1] * dev[2];
  inv.Mode = ModeFromGaps(a, b);

  // Eigenvalue manifold (6.1.1): rho = magnitude; theta = (2 lambda2 -
  // (lambda1 + lambda3)) normalised by lambda1 - lambda3 = a + b, so that the
  // lune's left edge (linear degenerate) is -1, its right edge (planar
  // degenerate) +1 and its vertical bisector (neutral) 0; phi = the isotropic
  // part lambda_mean relative to the magnitude, sqrt(3) mean / rho, so that its
  // corners (isotropic tensors) are -1 and +1 and the traceless bisector 0.
  inv.LuneRho = inv.Magnitude;
  inv.LuneTheta = (a + b) > 0.0 ? std::clamp((b - a) / (a + b), -1.0, 1.0) : 0.0;
  inv.LunePhi =
    inv.Magnitude > 0.0 ? std::clamp(std::sqrt(3.0) * mean / inv.Magnitude, -1.0, 1.0) : 0.0;

  // eq. 5.1: t = 2 atan((lambda1 - lambda2)/(lambda2 - lambda3)) - pi/2.
  const double halfPi = 2.0 * std::atan(1.0);
  inv.LPTypeAngle = (a + b) > 0.0 ? 2.0 * std::atan2(a, b) - halfPi : 0.0;

  // eq. 2.22 (equal to eq. 2.23 and, for the deviator, to ||A||^6/2 - 27 R^2),
  // evaluated from the gaps: no cancellation near degenerate points.
  const double c = a + b;
  inv.Discriminant = (a * b * c) * (a * b * c);

  inv.Class = ClassifyFromGaps(a, b, neutralTolerance);
  return inv;
}

/// Discriminant of eq. 2.23 evaluated from the invariants P, Q, R of @p t
/// (the textbook form; cancels near degenerate points, used to cross-check).
inline double DiscriminantFromInvariants(const Matrix3& t)
{
  const Matrix3 s = SymmetricPart(t);
  const double p = s.trace();
  const double q = 0.5 * (p * p - (s * s).trace());
  const double r = s.determinant();
  return q * q * p * p - 4.0 * r * p * p * p - 4.0 * q * q * q + 18.0 * p * q * r - 27.0 * r * r;
}

} // namespace tensorscope

#endif
