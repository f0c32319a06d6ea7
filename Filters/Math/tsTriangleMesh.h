/**
 * @file tsTriangleMesh.h
 * @brief A triangle mesh for N-RoSy fields (thesis 3.2.3): vertices,
 * triangles, the edge map (each triangle's neighbour across each edge),
 * manifold / orientation / boundary checks, Euler characteristic and vertex
 * normals. VTK-free C++17 on Eigen, header-only.
 *
 * Edge @c e of triangle @c t runs from corner @c e to corner @c (e+1)%3.
 */
#ifndef tsTriangleMesh_h
#define tsTriangleMesh_h

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace ts
{

/// A triangle mesh with its connectivity. Fill @c Points and @c Triangles,
/// then call Build(); it returns an empty string or a sentence naming what
/// is wrong (non-manifold edge, inconsistent orientation, degenerate
/// triangle, vertex index out of range).
struct TriangleMesh
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<int, 3>> Triangles;

  // --- filled by Build() ---
  /// Neighbour[t][e]: the triangle across edge e of t, -1 on the boundary.
  std::vector<std::array<int, 3>> Neighbour;
  /// EdgeId[t][e]: index of the undirected edge e of t in [0, NumberOfEdges).
  std::vector<std::array<int, 3>> EdgeId;
  /// Edges[i] = {a, b} with a < b.
  std::vector<std::array<int, 2>> Edges;
  std::vector<Eigen::Vector3d> FaceNormals; ///< unit
  std::vector<double> FaceAreas;
  std::vector<Eigen::Vector3d> VertexNormals; ///< unit, angle-weighted
  int NumberOfBoundaryEdges = 0;
  /// Vertices used by at least one triangle.
  int NumberOfUsedVertices = 0;

  int NumberOfPoints() const { return static_cast<int>(Points.size()); }
  int NumberOfTriangles() const { return static_cast<int>(Triangles.size()); }
  int NumberOfEdges() const { return static_cast<int>(Edges.size()); }
  bool IsClosed() const { return NumberOfBoundaryEdges == 0; }
  /// V - E + F over the vertices that triangles use.
  int EulerCharacteristic() const
  {
    return NumberOfUsedVertices - NumberOfEdges() + NumberOfTriangles();
  }

  /// Builds the connectivity and normals; @p relativeAreaTolerance: a
  /// triangle whose area is below it times the squared mean edge length is
  /// degenerate.
  std::string Build(double relativeAreaTolerance = 1e-12);

  Eigen::Vector3d Centroid(int t) const
  {
    const auto& c = Triangles[t];
    return (Points[c[0]] + Points[c[1]] + Points[c[2]]) / 3.0;
  }
  double MeanEdgeLength() const
  {
    double sum = 0;
    for (const auto& e : Edges)
    {
      sum += (Points[e[1]] - Points[e[0]]).norm();
    }
    return Edges.empty() ? 0.0 : sum / static_cast<double>(Edges.size());
  }
};

inline std::string TriangleMesh::Build(double relativeAreaTolerance)
{
  const int nt = NumberOfTriangles();
  const int np = NumberOfPoints();
  Neighbour.assign(nt, { -1, -1, -1 });
  EdgeId.assign(nt, { -1, -1, -1 });
  Edges.clear();
  FaceNormals.assign(nt, Eigen::Vector3d::Zero());
  FaceAreas.assign(nt, 0.0);
  VertexNormals.assign(np, Eigen::Vector3d::Zero());
  NumberOfBoundaryEdges = 0;
  NumberOfUsedVertices = 0;
  if (nt == 0)
  {
    return "the mesh has no triangles";
  }
  std::vector<char> used(np, 0);
  for (int t = 0; t < nt; ++t)
  {
    const auto& c = Triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      if (c[k] < 0 || c[k] >= np)
      {
        return "triangle " + std::to_string(t) + " has a vertex index out of range";
      }
      used[c[k]] = 1;
    }
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2])
    {
      return "triangle " + std::to_string(t) + " is degenerate (a repeated vertex)";
    }
  }
  for (char u : used)
  {
    NumberOfUsedVertices += u;
  }

  // Half-edges sorted by their undirected key: pairs of matching edges.
  struct HalfEdge
  {
    std::uint64_t Key;
    int Triangle;
    int Edge;
  };
  std::vector<HalfEdge> half(static_cast<size_t>(nt) * 3);
  for (int t = 0; t < nt; ++t)
  {
    for (int e = 0; e < 3; ++e)
    {
      const int a = Triangles[t][e], b = Triangles[t][(e + 1) % 3];
      const std::uint64_t lo = static_cast<std::uint64_t>(std::min(a, b));
      const std::uint64_t hi = static_cast<std::uint64_t>(std::max(a, b));
      half[3 * t + e] = { (lo << 32) | hi, t, e };
    }
  }
  std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.Key < y.Key || (x.Key == y.Key && (x.Triangle < y.Triangle || (x.Triangle == y.Triangle && x.Edge < y.Edge)));
  });
  for (size_t i = 0; i < half.size();)
  {
    size_t j = i + 1;
    while (j < half.size() && half[j].Key == half[i].Key)
    {
      ++j;
    }
    const int a = static_cast<int>(half[i].Key >> 32), b = static_cast<int>(half[i].Key & 0xffffffffu);
    if (j - i > 2)
    {
      return "the mesh is not manifold: edge (" + std::to_string(a) + ", " + std::to_string(b) + ") has " +
        std::to_string(j - i) + " triangles";
    }
    const int id = static_cast<int>(Edges.size());
    Edges.push_back({ a, b });
    EdgeId[half[i].Triangle][half[i].Edge] = id;
    if (j - i == 2)
    {
      const HalfEdge& h0 = half[i];
      const HalfEdge& h1 = half[i + 1];
      if (Triangles[h0.Triangle][h0.Edge] == Triangles[h1.Triangle][h1.Edge])
      {
        return "the triangles are not consistently oriented: triangles " + std::to_string(h0.Triangle) + " and " +
          std::to_string(h1.Triangle) + " run along edge (" + std::to_string(a) + ", " + std::to_string(b) +
          ") in the same direction";
      }
      EdgeId[h1.Triangle][h1.Edge] = id;
      Neighbour[h0.Triangle][h0.Edge] = h1.Triangle;
      Neighbour[h1.Triangle][h1.Edge] = h0.Triangle;
    }
    else
    {
      ++NumberOfBoundaryEdges;
    }
    i = j;
  }

  const double h = MeanEdgeLength();
  const double minArea = relativeAreaTolerance * h * h;
  for (int t = 0; t < nt; ++t)
  {
    const auto& c = Triangles[t];
    const Eigen::Vector3d n = (Points[c[1]] - Points[c[0]]).cross(Points[c[2]] - Points[c[0]]);
    const double area = 0.5 * n.norm();
    if (!(area > minArea))
    {
      return "triangle " + std::to_string(t) + " is degenerate (zero area)";
    }
    FaceAreas[t] = area;
    FaceNormals[t] = n / (2.0 * area);
    // Angle-weighted vertex normals.
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Vector3d u = (Points[c[(k + 1) % 3]] - Points[c[k]]).normalized();
      const Eigen::Vector3d v = (Points[c[(k + 2) % 3]] - Points[c[k]]).normalized();
      const double angle = std::atan2(u.cross(v).norm(), u.dot(v));
      VertexNormals[c[k]] += angle * FaceNormals[t];
    }
  }
  for (int v = 0; v < np; ++v)
  {
    const double len = VertexNormals[v].norm();
    if (used[v] && !(len > 1e-300))
    {
      return "vertex " + std::to_string(v) + " has no defined normal (opposite triangles cancel)";
    }
    VertexNormals[v] = used[v] ? Eigen::Vector3d(VertexNormals[v] / len) : Eigen::Vector3d(0, 0, 1);
  }
  return {};
}

/// Barycentric coordinates of @p p (assumed in or near the plane of triangle
/// @p t) with respect to its corners.
inline Eigen::Vector3d Barycentric(const TriangleMesh& mesh, int t, const Eigen::Vector3d& p)
{
  const auto& c = mesh.Triangles[t];
  const Eigen::Vector3d& a = mesh.Points[c[0]];
  const Eigen::Vector3d e1 = mesh.Points[c[1]] - a, e2 = mesh.Points[c[2]] - a, d = p - a;
  const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2);
  const double r1 = d.dot(e1), r2 = d.dot(e2);
  const double det = d11 * d22 - d12 * d12;
  const double l1 = (d22 * r1 - d12 * r2) / det;
  const double l2 = (d11 * r2 - d12 * r1) / det;
  return Eigen::Vector3d(1.0 - l1 - l2, l1, l2);
}

/// Midpoint (1-to-4) subdivision. When @p projectToSphere, new vertices are
/// moved to the sphere of radius @p radius about the origin.
inline void SubdivideMidpoint(TriangleMesh& mesh, bool projectToSphere = false, double radius = 1.0)
{
  std::vector<std::array<int, 3>> tris;
  tris.reserve(mesh.Triangles.size() * 4);
  std::vector<std::pair<std::uint64_t, int>> mids;
  mids.reserve(mesh.Triangles.size() * 3);
  for (const auto& c : mesh.Triangles)
  {
    for (int e = 0; e < 3; ++e)
    {
      const std::uint64_t lo = static_cast<std::uint64_t>(std::min(c[e], c[(e + 1) % 3]));
      const std::uint64_t hi = static_cast<std::uint64_t>(std::max(c[e], c[(e + 1) % 3]));
      mids.push_back({ (lo << 32) | hi, -1 });
    }
  }
  std::sort(mids.begin(), mids.end());
  mids.erase(std::unique(mids.begin(), mids.end(),
               [](const auto& x, const auto& y) { return x.first == y.first; }),
    mids.end());
  for (auto& m : mids)
  {
    const int a = static_cast<int>(m.first >> 32), b = static_cast<int>(m.first & 0xffffffffu);
    Eigen::Vector3d p = 0.5 * (mesh.Points[a] + mesh.Points[b]);
    if (projectToSphere)
    {
      p = radius * p.normalized();
    }
    m.second = static_cast<int>(mesh.Points.size());
    mesh.Points.push_back(p);
  }
  auto mid = [&](int a, int b) {
    const std::uint64_t lo = static_cast<std::uint64_t>(std::min(a, b));
    const std::uint64_t hi = static_cast<std::uint64_t>(std::max(a, b));
    const std::uint64_t key = (lo << 32) | hi;
    auto it = std::lower_bound(
      mids.begin(), mids.end(), key, [](const auto& x, std::uint64_t k) { return x.first < k; });
    return it->second;
  };
  for (const auto& c : mesh.Triangles)
  {
    const int m01 = mid(c[0], c[1]), m12 = mid(c[1], c[2]), m20 = mid(c[2], c[0]);
    tris.push_back({ c[0], m01, m20 });
    tris.push_back({ m01, c[1], m12 });
    tris.push_back({ m20, m12, c[2] });
    tris.push_back({ m01, m12, m20 });
  }
  mesh.Triangles.swap(tris);
}

} // namespace ts

#endif
