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

#include "tsHugePages.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace tensorscope
{

/// Runs f(begin, end) once: the default "parallel for" of the core.
struct SerialFor
{
  template <class F>
  void operator()(int begin, int end, F&& f) const
  {
    if (begin < end)
      f(begin, end);
  }
};

/// A triangle mesh with its connectivity. Fill @c Points and @c Triangles,
/// then call Build(); it returns an empty string or a sentence naming what
/// is wrong (non-manifold edge, inconsistent orientation, degenerate
/// triangle, vertex index out of range).
struct TriangleMesh
{
  LargeVector<Eigen::Vector3d> Points;
  LargeVector<std::array<int, 3>> Triangles;

  // --- filled by Build() ---
  /// Neighbour[t][e]: the triangle across edge e of t, -1 on the boundary.
  LargeVector<std::array<int, 3>> Neighbour;
  /// EdgeId[t][e]: index of the undirected edge e of t in [0, NumberOfEdges).
  LargeVector<std::array<int, 3>> EdgeId;
  /// Edges[i] = {a, b} with a < b.
  LargeVector<std::array<int, 2>> Edges;
  LargeVector<Eigen::Vector3d> FaceNormals; ///< unit
  LargeVector<double> FaceAreas;
  LargeVector<Eigen::Vector3d> VertexNormals; ///< unit, angle-weighted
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
  /// degenerate. @p parallelFor(begin, end, f) runs f(b, e) over sub-ranges
  /// (SerialFor, or e.g. a vtkSMPTools wrapper); the result does not depend
  /// on it.
  template <class For = SerialFor>
  std::string Build(double relativeAreaTolerance = 1e-12, const For& parallelFor = For());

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

template <class For>
std::string TriangleMesh::Build(double relativeAreaTolerance, const For& parallelFor)
{
  const int nt = NumberOfTriangles();
  const int np = NumberOfPoints();
  // Every entry below is written by the parallel passes (first touch in
  // parallel); Eigen vectors are not initialised by resize().
  Neighbour.assign(nt, { -1, -1, -1 });
  EdgeId.assign(nt, { -1, -1, -1 });
  Edges.clear();
  FaceNormals.clear();
  FaceNormals.resize(nt);
  FaceAreas.assign(nt, 0.0);
  VertexNormals.clear();
  VertexNormals.resize(np);
  NumberOfBoundaryEdges = 0;
  NumberOfUsedVertices = 0;
  if (nt == 0)
  {
    return "the mesh has no triangles";
  }
  // Corners by vertex (CSR): counts, offsets, lists.
  LargeVector<int> cornerStart(static_cast<size_t>(np) + 1, 0);
  for (int t = 0; t < nt; ++t)
  {
    const auto& c = Triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      if (c[k] < 0 || c[k] >= np)
      {
        return "triangle " + std::to_string(t) + " has a vertex index out of range";
      }
      ++cornerStart[c[k] + 1];
    }
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2])
    {
      return "triangle " + std::to_string(t) + " is degenerate (a repeated vertex)";
    }
  }
  for (int v = 0; v < np; ++v)
  {
    NumberOfUsedVertices += cornerStart[v + 1] > 0 ? 1 : 0;
    cornerStart[v + 1] += cornerStart[v];
  }
  LargeVector<int> corners(static_cast<size_t>(nt) * 3);
  {
    std::vector<int> fill(cornerStart.begin(), cornerStart.end() - 1);
    for (int t = 0; t < nt; ++t)
      for (int k = 0; k < 3; ++k)
        corners[fill[Triangles[t][k]]++] = 3 * t + k;
  }

  // Edges, numbered in the order of (lower vertex, higher vertex). The
  // half-edges whose lower vertex is v are gathered from v's corners: corner
  // (t, k) at v starts half-edge k (v -> c[k+1]) and ends half-edge k+2
  // (c[k+2] -> v). Sorted by (higher vertex, half-edge), equal higher
  // vertices form one edge. One pass over the vertices (in parallel: each
  // half-edge belongs to exactly one vertex's list, so no two vertices write
  // one slot) counts v's edges, links the neighbours and stores in EdgeId the
  // edge's rank among v's edges; a pass over the triangles then adds v's
  // first edge number (prefix sums) and fills Edges. The first problem in
  // vertex order is reported, as a serial sweep would.
  using HalfEdge = std::pair<int, int>; // (higher vertex, 3t + e)
  auto gather = [&](int v, std::vector<HalfEdge>& list) {
    list.clear();
    for (int i = cornerStart[v]; i < cornerStart[v + 1]; ++i)
    {
      const int t = corners[i] / 3, k = corners[i] % 3;
      const auto& c = Triangles[t];
      const int next = c[(k + 1) % 3], prev = c[(k + 2) % 3];
      if (next > v)
        list.push_back({ next, 3 * t + k });
      if (prev > v)
        list.push_back({ prev, 3 * t + (k + 2) % 3 });
    }
    // Insertion sort: the lists are short (about six half-edges).
    if (list.size() > 32)
    {
      std::sort(list.begin(), list.end());
      return;
    }
    for (size_t i = 1; i < list.size(); ++i)
    {
      const HalfEdge x = list[i];
      size_t j = i;
      for (; j > 0 && x < list[j - 1]; --j)
        list[j] = list[j - 1];
      list[j] = x;
    }
  };
  LargeVector<int> edgeStart(static_cast<size_t>(np) + 1, 0);
  std::vector<char> problem(np, 0);
  std::vector<int> boundary(np, 0);
  parallelFor(0, np, [&](int begin, int end) {
    std::vector<HalfEdge> list;
    for (int v = begin; v < end; ++v)
    {
      gather(v, list);
      const int m = static_cast<int>(list.size());
      int rank = 0;
      for (int i = 0; i < m; ++rank)
      {
        int j = i + 1;
        while (j < m && list[j].first == list[i].first)
          ++j;
        const int t0 = list[i].second / 3, e0 = list[i].second % 3;
        if (j - i > 2 ||
          (j - i == 2 && Triangles[t0][e0] == Triangles[list[i + 1].second / 3][list[i + 1].second % 3]))
        {
          problem[v] = 1;
        }
        EdgeId[t0][e0] = rank;
        if (j - i == 2)
        {
          const int t1 = list[i + 1].second / 3, e1 = list[i + 1].second % 3;
          EdgeId[t1][e1] = rank;
          Neighbour[t0][e0] = t1;
          Neighbour[t1][e1] = t0;
        }
        else if (j - i == 1)
        {
          ++boundary[v];
        }
        i = j;
      }
      edgeStart[v + 1] = rank;
    }
  });
  for (int v = 0; v < np; ++v)
  {
    if (!problem[v])
      continue;
    std::vector<HalfEdge> list;
    gather(v, list);
    const int m = static_cast<int>(list.size());
    for (int i = 0; i < m;)
    {
      const int b = list[i].first;
      int j = i + 1;
      while (j < m && list[j].first == b)
        ++j;
      if (j - i > 2)
      {
        return "the mesh is not manifold: edge (" + std::to_string(v) + ", " + std::to_string(b) + ") has " +
          std::to_string(j - i) + " triangles";
      }
      const int t0 = list[i].second / 3, e0 = list[i].second % 3;
      if (j - i == 2)
      {
        const int t1 = list[i + 1].second / 3, e1 = list[i + 1].second % 3;
        if (Triangles[t0][e0] == Triangles[t1][e1])
        {
          return "the triangles are not consistently oriented: triangles " + std::to_string(t0) + " and " +
            std::to_string(t1) + " run along edge (" + std::to_string(v) + ", " + std::to_string(b) +
            ") in the same direction";
        }
      }
      i = j;
    }
  }
  for (int v = 0; v < np; ++v)
  {
    edgeStart[v + 1] += edgeStart[v];
    NumberOfBoundaryEdges += boundary[v];
  }
  Edges.resize(static_cast<size_t>(edgeStart[np]));
  // Edge numbers from the ranks; each edge is written once, from its
  // boundary half-edge or from the higher-numbered of its two triangles.
  parallelFor(0, nt, [&](int begin, int end) {
    for (int t = begin; t < end; ++t)
    {
      const auto& c = Triangles[t];
      for (int e = 0; e < 3; ++e)
      {
        const int a = std::min(c[e], c[(e + 1) % 3]), b = std::max(c[e], c[(e + 1) % 3]);
        const int id = edgeStart[a] + EdgeId[t][e];
        EdgeId[t][e] = id;
        if (Neighbour[t][e] < t)
        {
          Edges[id] = { a, b };
        }
      }
    }
  });

  const double h = MeanEdgeLength();
  const double minArea = relativeAreaTolerance * h * h;
  // Face normals and areas, and the angle at each corner (for the vertex
  // normals below): the cross product of any two edges of a triangle has
  // length 2A, so corner k's angle is atan2(2A, u.w) with u, w its edges.
  LargeVector<double> cornerAngle(static_cast<size_t>(nt) * 3);
  parallelFor(0, nt, [&](int begin, int end) {
    for (int t = begin; t < end; ++t)
    {
      const auto& c = Triangles[t];
      const Eigen::Vector3d edge[3] = { Points[c[1]] - Points[c[0]], Points[c[2]] - Points[c[1]],
        Points[c[0]] - Points[c[2]] };
      const Eigen::Vector3d n = edge[0].cross(-edge[2]);
      const double twiceArea = n.norm();
      FaceAreas[t] = 0.5 * twiceArea;
      FaceNormals[t] = twiceArea > 0.0 ? Eigen::Vector3d(n / twiceArea) : Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k)
      {
        cornerAngle[3 * t + k] = std::atan2(twiceArea, -edge[k].dot(edge[(k + 2) % 3]));
      }
    }
  });
  for (int t = 0; t < nt; ++t)
  {
    if (!(FaceAreas[t] > minArea))
    {
      return "triangle " + std::to_string(t) + " is degenerate (zero area)";
    }
  }
  // Angle-weighted vertex normals (area weighting folds the projected
  // one-rings of some real meshes, e.g. the cow, breaking the discrete
  // Gauss-Bonnet property that Poincare-Hopf relies on).
  std::vector<char> bad(np, 0);
  parallelFor(0, np, [&](int begin, int end) {
    for (int v = begin; v < end; ++v)
    {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int i = cornerStart[v]; i < cornerStart[v + 1]; ++i)
      {
        sum += cornerAngle[corners[i]] * FaceNormals[corners[i] / 3];
      }
      const double len = sum.norm();
      const bool used = cornerStart[v + 1] > cornerStart[v];
      bad[v] = used && !(len > 1e-300);
      VertexNormals[v] = used && len > 1e-300 ? Eigen::Vector3d(sum / len) : Eigen::Vector3d(0, 0, 1);
    }
  });
  for (int v = 0; v < np; ++v)
  {
    if (bad[v])
    {
      return "vertex " + std::to_string(v) + " has no defined normal (opposite triangles cancel)";
    }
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
  LargeVector<std::array<int, 3>> tris;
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

/// Grows the vertex set @p mask by @p rings vertex rings (vertices that
/// share a triangle; @p vertexTriangles: the triangles of every vertex),
/// starting from @p front, the vertices last added, which it leaves as the
/// outermost ring.
inline void DilateVertexMask(const TriangleMesh& mesh, const std::vector<std::vector<int>>& vertexTriangles,
  int rings, std::vector<char>& mask, std::vector<int>& front)
{
  for (int r = 0; r < rings; ++r)
  {
    std::vector<int> next;
    for (int v : front)
    {
      for (int t : vertexTriangles[v])
      {
        for (int w : mesh.Triangles[t])
        {
          if (!mask[w])
          {
            mask[w] = 1;
            next.push_back(w);
          }
        }
      }
    }
    front.swap(next);
  }
}

} // namespace tensorscope

#endif
