/**
 * @file tsNRoSySingularities.h
 * @brief Singularities of a vertex-based N-RoSy field on a triangle mesh
 * (thesis 3.2.1, 3.2.3): the index k/N of every triangle from the winding of
 * the representation vector with parallel transport, the location of the
 * zero of the linear representation field inside the triangle and its
 * linearization (the Jacobian DS used for separatrices, eq. 3.10).
 *
 * Exactness. For an edge (a, b) let D = psi_b - psi_a - N delta_ab (the
 * change of the representation angle relative to the transport) and
 * j = round(D / 2pi), so that D - 2pi j is the wrapped difference. For a
 * triangle let H = the signed sum of its edges' transport angles and
 * h = round(H / 2pi): H - 2pi h is the triangle's holonomy (its discrete
 * Gaussian curvature). The winding of the representation vector around the
 * triangle plus N times the holonomy is 2pi k with the integer
 *   k = -(sum of signed j) - N h,
 * computed from integers only. Over a closed mesh the j cancel edge by edge,
 * so sum k = -N sum h = N chi whenever the holonomies sum to 2 pi chi (the
 * discrete Gauss-Bonnet theorem of the transport, true when every one-ring
 * projects onto its vertex's tangent plane without folding and no triangle
 * turns a vector by pi or more). Zero vectors count as angle 0.
 */
#ifndef tsNRoSySingularities_h
#define tsNRoSySingularities_h

#include "tsNRoSy.h"

#include <Eigen/Dense>

#include <complex>
#include <vector>

namespace ts
{

/// A singular triangle.
struct RoSySingularity
{
  int Triangle = -1;
  int IndexNumerator = 0; ///< k: the index is k / N
  Eigen::Vector3d Position = Eigen::Vector3d::Zero();
  Eigen::Vector3d Barycentric = Eigen::Vector3d::Constant(1.0 / 3.0);
  /// Jacobian of the representation field at the singularity in the face
  /// frame (f1, f2) of the triangle: w(x) ~ DS x (eq. 3.10's a, b, c, d).
  Eigen::Matrix2d Jacobian = Eigen::Matrix2d::Zero();
  Eigen::Vector3d F1 = Eigen::Vector3d::UnitX(), F2 = Eigen::Vector3d::UnitY();
};

/// Per-edge integer turns j (see the file comment).
inline void EdgeTurns(
  const TriangleMesh& mesh, const RoSyConnection& frames, const RoSyField& field, std::vector<int>& turns, int begin, int end)
{
  for (int i = begin; i < end; ++i)
  {
    const int a = mesh.Edges[i][0], b = mesh.Edges[i][1];
    const double d = std::arg(field.W[b]) - std::arg(field.W[a]) - field.N * frames.EdgeAngle[i];
    turns[i] = TurnsOf(d);
  }
}

/// Index numerator k of triangle @p t from the edge turns.
inline int TriangleIndex(const TriangleMesh& mesh, const RoSyConnection& frames, const std::vector<int>& turns, int n, int t)
{
  int sumJ = 0;
  double holonomy = 0.0;
  for (int e = 0; e < 3; ++e)
  {
    const int id = mesh.EdgeId[t][e];
    const int sign = mesh.Triangles[t][e] == mesh.Edges[id][0] ? 1 : -1;
    sumJ += sign * turns[id];
    holonomy += sign * frames.EdgeAngle[id];
  }
  return -sumJ - n * TurnsOf(holonomy);
}

/// The holonomy integer h of triangle @p t (sum over a closed mesh: -chi).
inline int TriangleHolonomyTurns(const TriangleMesh& mesh, const RoSyConnection& frames, int t)
{
  double holonomy = 0.0;
  for (int e = 0; e < 3; ++e)
  {
    const int id = mesh.EdgeId[t][e];
    const int sign = mesh.Triangles[t][e] == mesh.Edges[id][0] ? 1 : -1;
    holonomy += sign * frames.EdgeAngle[id];
  }
  return TurnsOf(holonomy);
}

/// Locates the singularity of triangle @p t: the zero of the linear
/// interpolation of the corner representation vectors (transported to the
/// face frame), clamped into the triangle; and the Jacobian there.
inline void LocateSingularity(const TriangleMesh& mesh, const RoSyConnection& frames, const RoSyField& field, RoSySingularity& s)
{
  const int t = s.Triangle;
  const auto& c = mesh.Triangles[t];
  const auto w = field.FaceValues(mesh, frames, t);
  RoSyConnection::FaceFrame(mesh, t, s.F1, s.F2);
  Eigen::Matrix2d dx, dw;
  for (int k = 1; k < 3; ++k)
  {
    const Eigen::Vector3d d = mesh.Points[c[k]] - mesh.Points[c[0]];
    dx.col(k - 1) << d.dot(s.F1), d.dot(s.F2);
    dw.col(k - 1) << (w[k] - w[0]).real(), (w[k] - w[0]).imag();
  }
  // w(l1, l2) = w0 + dw (l1, l2)^T = 0.
  Eigen::Vector3d l(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0);
  const double det = dw.determinant();
  if (std::abs(det) > 1e-300)
  {
    const Eigen::Vector2d l12 = dw.inverse() * Eigen::Vector2d(-w[0].real(), -w[0].imag());
    l << 1.0 - l12.x() - l12.y(), l12.x(), l12.y();
    if (!l.allFinite())
    {
      l.setConstant(1.0 / 3.0);
    }
    // Clamp into the triangle.
    for (int k = 0; k < 3; ++k)
    {
      l[k] = std::max(0.0, l[k]);
    }
    l /= l.sum();
  }
  s.Barycentric = l;
  s.Position = l[0] * mesh.Points[c[0]] + l[1] * mesh.Points[c[1]] + l[2] * mesh.Points[c[2]];
  // Jacobian with respect to face coordinates: DS = dw dx^-1.
  s.Jacobian = dw * dx.inverse();
}

/// All singular triangles (k != 0) in triangle order. Optionally returns
/// the index numerator of every triangle.
inline std::vector<RoSySingularity> FindSingularities(const TriangleMesh& mesh, const RoSyConnection& frames,
  const RoSyField& field, std::vector<int>* triangleIndex = nullptr)
{
  std::vector<int> turns(mesh.NumberOfEdges());
  EdgeTurns(mesh, frames, field, turns, 0, mesh.NumberOfEdges());
  std::vector<RoSySingularity> out;
  if (triangleIndex)
  {
    triangleIndex->assign(mesh.NumberOfTriangles(), 0);
  }
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const int k = TriangleIndex(mesh, frames, turns, field.N, t);
    if (triangleIndex)
    {
      (*triangleIndex)[t] = k;
    }
    if (k != 0)
    {
      RoSySingularity s;
      s.Triangle = t;
      s.IndexNumerator = k;
      LocateSingularity(mesh, frames, field, s);
      out.push_back(s);
    }
  }
  return out;
}

} // namespace ts

#endif
