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

namespace tensorscope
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

/// Per-edge integer turns j (see the file comment) of edges [begin, end),
/// from the representation angles @p psi (arg of each vertex's w).
inline void EdgeTurns(const TriangleMesh& mesh, const RoSyConnection& frames, const LargeVector<double>& psi, int n,
  LargeVector<int>& turns, int begin, int end)
{
  for (int i = begin; i < end; ++i)
  {
    const int a = mesh.Edges[i][0], b = mesh.Edges[i][1];
    turns[i] = TurnsOf(psi[b] - psi[a] - n * frames.EdgeAngle[i]);
  }
}

/// Index numerator k of triangle @p t from the edge turns.
inline int TriangleIndex(const TriangleMesh& mesh, const RoSyConnection& frames, const LargeVector<int>& turns, int n, int t)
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
/// @p parallelFor as in TriangleMesh::Build; the output does not depend on it.
template <class For = SerialFor>
std::vector<RoSySingularity> FindSingularities(const TriangleMesh& mesh, const RoSyConnection& frames,
  const RoSyField& field, std::vector<int>* triangleIndex = nullptr, const For& parallelFor = For())
{
  const int np = mesh.NumberOfPoints(), ne = mesh.NumberOfEdges(), nt = mesh.NumberOfTriangles();
  LargeVector<double> psi(np);
  parallelFor(0, np, [&](int b, int e) {
    for (int v = b; v < e; ++v)
      psi[v] = std::arg(field.W[v]);
  });
  LargeVector<int> turns(ne);
  parallelFor(0, ne, [&](int b, int e) { EdgeTurns(mesh, frames, psi, field.N, turns, b, e); });
  LargeVector<int> k(nt);
  parallelFor(0, nt, [&](int b, int e) {
    for (int t = b; t < e; ++t)
      k[t] = TriangleIndex(mesh, frames, turns, field.N, t);
  });
  std::vector<RoSySingularity> out;
  for (int t = 0; t < nt; ++t)
  {
    if (k[t] != 0)
    {
      RoSySingularity s;
      s.Triangle = t;
      s.IndexNumerator = k[t];
      out.push_back(s);
    }
  }
  parallelFor(0, static_cast<int>(out.size()), [&](int b, int e) {
    for (int i = b; i < e; ++i)
      LocateSingularity(mesh, frames, field, out[i]);
  });
  if (triangleIndex)
  {
    triangleIndex->assign(k.begin(), k.end());
  }
  return out;
}

} // namespace tensorscope

#endif
