/**
 * @file tsNRoSyBasisField.h
 * @brief N-RoSy design by blending basis fields in the plane (thesis 3.3.1,
 * eq. 3.14), and projection of 3D vectors and symmetric 2-tensors onto the
 * tangent planes of a surface mesh as N-RoSy fields. VTK-free, header-only.
 */
#ifndef tsNRoSyBasisField_h
#define tsNRoSyBasisField_h

#include "tsNRoSy.h"

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <vector>

namespace tensorscope
{

/// A design element of eq. 3.14.
struct RoSyDesignElement
{
  Eigen::Vector2d Center = Eigen::Vector2d::Zero();
  /// Order L: 0 regular (a direction), +-1 first-order singular elements.
  int Order = 0;
  /// Phase theta_0 (radians): the direction of a regular element; turns a
  /// source into a sink or a centre for N = 1.
  double Phase = 0.0;
  /// Falloff d: the strength decays as exp(-d rho^2).
  double Falloff = 0.0;
  /// Scale of the element's contribution (1 in eq. 3.14).
  double Strength = 1.0;
};

/// Representation vector of the blended basis field at @p p (eq. 3.14):
/// sum_i s_i exp(-d_i rho^2) e^{i(L_i theta + N theta_0,i)}, with (rho,
/// theta) the polar coordinates about element i's centre. The angle of a
/// singular element at its own centre is taken as 0 (the field has a zero
/// there only in the limit: it is discontinuous at the centre).
inline std::complex<double> BasisFieldRepresentation(
  const std::vector<RoSyDesignElement>& elements, int n, const Eigen::Vector2d& p)
{
  std::complex<double> w(0.0, 0.0);
  for (const RoSyDesignElement& e : elements)
  {
    const Eigen::Vector2d d = p - e.Center;
    const double rho2 = d.squaredNorm();
    const double theta = rho2 > 0.0 ? std::atan2(d.y(), d.x()) : 0.0;
    const double weight = e.Strength * std::exp(-e.Falloff * rho2);
    if (e.Order != 0 && rho2 == 0.0)
    {
      continue; // undefined direction at a singular element's centre
    }
    w += std::polar(weight, e.Order * theta + n * e.Phase);
  }
  return w;
}

/// Representation vector of the N-RoSy of a 3D vector @p v at vertex @p i
/// (its tangent part; strength |v|).
inline std::complex<double> ProjectVector(const RoSyConnection& frames, int i, const Eigen::Vector3d& v, int n)
{
  const Eigen::Vector2d c = frames.ToFrame(i, v);
  const double len = v.norm(), clen = c.norm();
  return clen > 0.0 ? RepresentationOf(c * (len / clen), n) : std::complex<double>(0.0, 0.0);
}

/// Representation vector of the 2-RoSy (major eigenvector direction) of the
/// symmetric tensor @p T restricted to the tangent plane at vertex @p i:
/// ((T11 - T22)/2, T12) in the vertex frame, whose length (lambda1 -
/// lambda2)/2 is the anisotropy and whose angle is twice that of the major
/// eigenvector. With @p n = 4 the cross field of the two eigenvectors:
/// angle doubled again, same strength. Other @p n: the major eigenvector as
/// member vector of an N-RoSy.
inline std::complex<double> ProjectTensor(const RoSyConnection& frames, int i, const Eigen::Matrix3d& T, int n)
{
  const Eigen::Vector3d& e1 = frames.E1[i];
  const Eigen::Vector3d& e2 = frames.E2[i];
  const Eigen::Matrix3d S = 0.5 * (T + T.transpose());
  const double t11 = e1.dot(S * e1), t22 = e2.dot(S * e2), t12 = e1.dot(S * e2);
  const std::complex<double> w2(0.5 * (t11 - t22), t12);
  if (n == 2)
  {
    return w2;
  }
  const double r = std::abs(w2);
  if (!(r > 0.0))
  {
    return { 0.0, 0.0 };
  }
  if (n == 4)
  {
    return std::polar(r, 2.0 * std::arg(w2));
  }
  return std::polar(r, n * 0.5 * std::arg(w2));
}

/// A 3D design element for fields on surfaces (projected onto the tangent
/// planes, in the spirit of van Wijk's 3D basis fields): the vector
/// exp(-d |x - c|^2) (A (x - c) + b).
struct SpatialDesignElement
{
  Eigen::Vector3d Center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d B = Eigen::Vector3d::Zero();
  double Falloff = 0.0;
};

inline Eigen::Vector3d SpatialDesignVector(const std::vector<SpatialDesignElement>& elements, const Eigen::Vector3d& x)
{
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (const SpatialDesignElement& e : elements)
  {
    const Eigen::Vector3d d = x - e.Center;
    v += std::exp(-e.Falloff * d.squaredNorm()) * (e.A * d + e.B);
  }
  return v;
}

} // namespace tensorscope

#endif
