/**
 * @file tsNRoSy.h
 * @brief N-RoSy fields on triangle meshes (thesis 3.1, 3.2.3, 3.3.1):
 * per-vertex tangent frames, parallel transport along edges (eq. 3.16),
 * representation vectors (eq. 3.1-3.3), angle wrapping, N-th roots and
 * member vectors. VTK-free C++17 on Eigen, header-only.
 *
 * A field is vertex-based: at every vertex one complex number, the
 * representation vector w = R e^{iN theta} (eq. 3.1-3.2) in that vertex's
 * tangent frame (E1, E2). Values at two vertices are compared through the
 * discrete parallel transport of the edge between them: a tangent vector at
 * vertex a at angle phi (frame a) corresponds to the vector at angle
 * phi + delta at vertex b, where delta is the angle of the edge measured in
 * frame b minus the angle measured in frame a (the geodesic-angle transport
 * behind eq. 3.16); a representation vector turns by N delta.
 */
#ifndef tsNRoSy_h
#define tsNRoSy_h

#include "tsTriangleMesh.h"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

namespace tensorscope
{

constexpr double RoSyPi = 3.14159265358979323846;
constexpr double RoSyTwoPi = 2.0 * RoSyPi;

/// An angle wrapped to (-pi, pi].
inline double WrapAngle(double a)
{
  a = std::remainder(a, RoSyTwoPi); // [-pi, pi]
  if (a <= -RoSyPi)
  {
    a += RoSyTwoPi;
  }
  return a;
}

/// The nearest integer to @p x / 2pi (ties away from zero).
inline int TurnsOf(double x)
{
  return static_cast<int>(std::lround(x / RoSyTwoPi));
}

/// Representation vector (eq. 3.1-3.2) of the N-RoSy with member @p member
/// (2D, in a tangent frame): R e^{iN theta}, R = |member|.
inline std::complex<double> RepresentationOf(const Eigen::Vector2d& member, int n)
{
  const double r = member.norm();
  if (!(r > 0.0))
  {
    return { 0.0, 0.0 };
  }
  return std::polar(r, n * std::atan2(member.y(), member.x()));
}

/// Member vector k (0 <= k < N) of the N-RoSy with representation @p w:
/// the N-th roots of the direction, R (cos(theta + 2k pi/N), sin(...))
/// with theta = arg(w)/N (eq. 3.1).
inline Eigen::Vector2d MemberOf(std::complex<double> w, int n, int k)
{
  const double theta = (std::arg(w) + RoSyTwoPi * k) / n;
  const double r = std::abs(w);
  return Eigen::Vector2d(r * std::cos(theta), r * std::sin(theta));
}

/// Tangent frames at the vertices and the transport angle of every edge.
struct RoSyConnection
{
  LargeVector<Eigen::Vector3d> E1, E2, Normal;
  /// Transport angle of edge i (Edges[i] = {a, b}, a < b): angle phi at a
  /// corresponds to phi + EdgeAngle[i] at b.
  LargeVector<double> EdgeAngle;

  /// Frames from the mesh's vertex normals: E1 is the coordinate axis least
  /// aligned with the normal, projected onto the tangent plane.
  template <class For = SerialFor>
  void Build(const TriangleMesh& mesh, const For& parallelFor = For())
  {
    const int np = mesh.NumberOfPoints();
    E1.resize(np);
    E2.resize(np);
    Normal = mesh.VertexNormals;
    parallelFor(0, np, [&](int begin, int end) {
      for (int v = begin; v < end; ++v)
      {
        const Eigen::Vector3d& n = Normal[v];
        int axis = 0;
        n.cwiseAbs().minCoeff(&axis);
        Eigen::Vector3d a = Eigen::Vector3d::Unit(axis);
        E1[v] = (a - a.dot(n) * n).normalized();
        E2[v] = n.cross(E1[v]);
      }
    });
    const int ne = mesh.NumberOfEdges();
    EdgeAngle.resize(ne);
    parallelFor(0, ne, [&](int begin, int end) {
    for (int i = begin; i < end; ++i)
    {
      const int a = mesh.Edges[i][0], b = mesh.Edges[i][1];
      const Eigen::Vector3d d = mesh.Points[b] - mesh.Points[a];
      const Eigen::Vector2d da(d.dot(E1[a]), d.dot(E2[a]));
      const Eigen::Vector2d db(d.dot(E1[b]), d.dot(E2[b]));
      const double len = d.norm();
      if (da.norm() > 1e-6 * len && db.norm() > 1e-6 * len)
      {
        // The angle from da to db, in (-pi, pi]: one atan2 of their cross
        // and dot products instead of the difference of two angles.
        const double angle = std::atan2(da.x() * db.y() - da.y() * db.x(), da.dot(db));
        EdgeAngle[i] = angle <= -RoSyPi ? angle + RoSyTwoPi : angle;
      }
      else
      {
        // Edge along a normal: transport by the rotation taking normal a to b.
        const Eigen::Vector3d e = Eigen::Quaterniond::FromTwoVectors(Normal[a], Normal[b]) * E1[a];
        EdgeAngle[i] = std::atan2(e.dot(E2[b]), e.dot(E1[b]));
      }
    }
    });
  }

  /// 2D coordinates of the tangent part of @p v at vertex @p i.
  Eigen::Vector2d ToFrame(int i, const Eigen::Vector3d& v) const
  {
    return Eigen::Vector2d(v.dot(E1[i]), v.dot(E2[i]));
  }
  /// 3D vector of frame coordinates @p c at vertex @p i.
  Eigen::Vector3d FromFrame(int i, const Eigen::Vector2d& c) const { return c.x() * E1[i] + c.y() * E2[i]; }

  /// Angle of the rotation taking frame @p vertex into the plane of
  /// triangle @p t (minimal rotation of the vertex normal onto the face
  /// normal), measured against the face frame (FaceE1, FaceE2).
  double VertexToFaceAngle(const TriangleMesh& mesh, int t, int vertex) const
  {
    const Eigen::Vector3d& nf = mesh.FaceNormals[t];
    const Eigen::Vector3d e = Eigen::Quaterniond::FromTwoVectors(Normal[vertex], nf) * E1[vertex];
    Eigen::Vector3d f1, f2;
    FaceFrame(mesh, t, f1, f2);
    return std::atan2(e.dot(f2), e.dot(f1));
  }

  /// The face frame of triangle @p t: f1 along its first edge.
  static void FaceFrame(const TriangleMesh& mesh, int t, Eigen::Vector3d& f1, Eigen::Vector3d& f2)
  {
    const auto& c = mesh.Triangles[t];
    f1 = (mesh.Points[c[1]] - mesh.Points[c[0]]).normalized();
    f2 = mesh.FaceNormals[t].cross(f1);
  }
};

/// A vertex-based N-RoSy field: order N and the representation vectors
/// (in the vertex frames of a RoSyConnection).
struct RoSyField
{
  int N = 1;
  LargeVector<std::complex<double>> W;

  /// The representation vector of the 3D member @p member at vertex @p v:
  /// its tangent part gives the direction, its full length the strength R;
  /// 0 for a vector without tangent part.
  static std::complex<double> RepresentationAt(const RoSyConnection& frames, int v, const Eigen::Vector3d& member, int n)
  {
    const Eigen::Vector2d c = frames.ToFrame(v, member);
    const double len = member.norm();
    const double clen = c.norm();
    return clen > 0.0 ? RepresentationOf(c * (len / clen), n) : std::complex<double>(0.0, 0.0);
  }

  /// From 3D member vectors (one per vertex): their tangent parts give the
  /// direction, their full length the strength R. Zero vectors give w = 0.
  /// @p parallelFor as in TriangleMesh::Build.
  template <class For = SerialFor>
  void FromMembers(const RoSyConnection& frames, const std::vector<Eigen::Vector3d>& members, int n,
    const For& parallelFor = For())
  {
    N = n;
    W.resize(members.size());
    parallelFor(0, static_cast<int>(members.size()), [&](int begin, int end) {
      for (int v = begin; v < end; ++v)
        W[v] = RepresentationAt(frames, v, members[v], n);
    });
  }

  /// Member vector @p k at vertex @p v, in 3D.
  Eigen::Vector3d Member(const RoSyConnection& frames, int v, int k = 0) const
  {
    return frames.FromFrame(v, MemberOf(W[v], N, k));
  }

  /// The representation vectors of the corners of triangle @p t transported
  /// into its face frame (RoSyConnection::FaceFrame).
  std::array<std::complex<double>, 3> FaceValues(
    const TriangleMesh& mesh, const RoSyConnection& frames, int t) const
  {
    std::array<std::complex<double>, 3> out;
    for (int k = 0; k < 3; ++k)
    {
      const int v = mesh.Triangles[t][k];
      out[k] = W[v] * std::polar(1.0, N * frames.VertexToFaceAngle(mesh, t, v));
    }
    return out;
  }
};

/// Linear interpolation of face values at barycentric coordinates.
inline std::complex<double> Interpolate(const std::array<std::complex<double>, 3>& w, const Eigen::Vector3d& l)
{
  return l[0] * w[0] + l[1] * w[1] + l[2] * w[2];
}

} // namespace tensorscope

#endif
