/**
 * @file tsProceduralMeshes.h
 * @brief Procedural triangle meshes for N-RoSy fields (thesis 3.2.1,
 * Fig. 3.2 and 3.4): plane, disk, sphere, torus, a genus-2 surface, two
 * rounded cubes joined by a bar, and the Platonic solids (flat-subdivided,
 * with their natural N-RoSy fields: one first-order singularity per
 * vertex). VTK-free, header-only.
 */
#ifndef tsProceduralMeshes_h
#define tsProceduralMeshes_h

#include "tsNRoSy.h"
#include "tsTriangleMesh.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace tensorscope
{

/// Square [-size/2, size/2]^2 in the z = 0 plane, @p n x @p n quads split
/// into triangles (alternating diagonals).
inline TriangleMesh MakePlane(int n = 16, double size = 2.0)
{
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m.Points.emplace_back(size * (i / double(n) - 0.5), size * (j / double(n) - 0.5), 0.0);
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      if ((i + j) % 2 == 0)
      {
        m.Triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
        m.Triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
      }
      else
      {
        m.Triangles.push_back({ id(i, j), id(i + 1, j), id(i, j + 1) });
        m.Triangles.push_back({ id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
      }
    }
  return m;
}

/// Unit disk in the z = 0 plane: @p rings rings of 6 r segments.
inline TriangleMesh MakeDisk(int rings = 12, double radius = 1.0)
{
  TriangleMesh m;
  m.Points.emplace_back(0, 0, 0);
  std::vector<int> start(rings + 1, 0);
  for (int r = 1; r <= rings; ++r)
  {
    start[r] = static_cast<int>(m.Points.size());
    for (int k = 0; k < 6 * r; ++k)
    {
      const double a = RoSyTwoPi * k / (6.0 * r);
      m.Points.emplace_back(radius * r / rings * std::cos(a), radius * r / rings * std::sin(a), 0.0);
    }
  }
  // Centre fan, then ring r-1 (6(r-1) points) to ring r (6r points),
  // advancing on the ring whose next point comes first by angle.
  for (int k = 0; k < 6; ++k)
    m.Triangles.push_back({ 0, start[1] + k, start[1] + (k + 1) % 6 });
  for (int r = 2; r <= rings; ++r)
  {
    const int ni = 6 * (r - 1), no = 6 * r;
    int i = 0, o = 0;
    while (i < ni || o < no)
    {
      const double ai = (i + 1) / double(ni), ao = (o + 1) / double(no);
      if (i >= ni || (o < no && ao <= ai))
      {
        m.Triangles.push_back({ start[r - 1] + i % ni, start[r] + o, start[r] + (o + 1) % no });
        ++o;
      }
      else
      {
        m.Triangles.push_back({ start[r - 1] + i % ni, start[r] + o % no, start[r - 1] + (i + 1) % ni });
        ++i;
      }
    }
  }
  return m;
}

/// Icosphere: an icosahedron subdivided @p levels times, on the sphere.
TriangleMesh MakeSphere(int levels = 3, double radius = 1.0);

/// Torus about the z axis, major radius @p R, minor @p r.
inline TriangleMesh MakeTorus(int nu = 48, int nv = 24, double R = 1.0, double r = 0.4)
{
  TriangleMesh m;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j)
    {
      const double u = RoSyTwoPi * i / nu, v = RoSyTwoPi * j / nv;
      m.Points.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j)
    {
      m.Triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      m.Triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  return m;
}

/**
 * The closed surface of a union of unit voxels (cells (i, j, k) of a
 * nx x ny x nz grid for which @p inside is true), every voxel face split into
 * @p split^2 quads, each into two triangles; then @p smoothing Laplacian
 * steps round it. The voxel set must have no edge- or vertex-only contacts.
 */
template <class Inside>
TriangleMesh MakeVoxelSurface(int nx, int ny, int nz, Inside inside, int split = 4, int smoothing = 20)
{
  TriangleMesh m;
  std::map<std::array<int, 3>, int> index;
  const int s = split;
  auto point = [&](int x, int y, int z) {
    const std::array<int, 3> key{ x, y, z };
    auto it = index.find(key);
    if (it != index.end())
      return it->second;
    const int id = static_cast<int>(m.Points.size());
    m.Points.emplace_back(x / double(s), y / double(s), z / double(s));
    index.emplace(key, id);
    return id;
  };
  auto in = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && inside(i, j, k);
  };
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k)
      {
        if (!in(i, j, k))
          continue;
        for (int axis = 0; axis < 3; ++axis)
          for (int side = 0; side < 2; ++side)
          {
            std::array<int, 3> nb{ i, j, k };
            nb[axis] += side ? 1 : -1;
            if (in(nb[0], nb[1], nb[2]))
              continue;
            // Face at coordinate (voxel + side) along axis; u, v the others.
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            const std::array<int, 3> base{ i * s, j * s, k * s };
            for (int a = 0; a < s; ++a)
              for (int b = 0; b < s; ++b)
              {
                int q[4];
                const int du[4] = { 0, 1, 1, 0 }, dv[4] = { 0, 0, 1, 1 };
                for (int c = 0; c < 4; ++c)
                {
                  std::array<int, 3> p = base;
                  p[axis] += side * s;
                  p[u] += a + du[c];
                  p[v] += b + dv[c];
                  q[c] = point(p[0], p[1], p[2]);
                }
                // (u, v, axis) is right-handed: counter-clockwise seen from
                // +axis; reverse for the side facing -axis.
                if (side)
                {
                  m.Triangles.push_back({ q[0], q[1], q[2] });
                  m.Triangles.push_back({ q[0], q[2], q[3] });
                }
                else
                {
                  m.Triangles.push_back({ q[0], q[2], q[1] });
                  m.Triangles.push_back({ q[0], q[3], q[2] });
                }
              }
          }
      }
  // Laplacian smoothing over the edge graph.
  std::vector<std::vector<int>> nbrs(m.Points.size());
  for (const auto& t : m.Triangles)
    for (int e = 0; e < 3; ++e)
    {
      nbrs[t[e]].push_back(t[(e + 1) % 3]);
      nbrs[t[(e + 1) % 3]].push_back(t[e]);
    }
  for (auto& n : nbrs)
  {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  for (int it = 0; it < smoothing; ++it)
  {
    LargeVector<Eigen::Vector3d> next(m.Points.size());
    for (size_t p = 0; p < m.Points.size(); ++p)
    {
      Eigen::Vector3d avg = Eigen::Vector3d::Zero();
      for (int q : nbrs[p])
        avg += m.Points[q];
      avg /= static_cast<double>(nbrs[p].size());
      next[p] = 0.5 * (m.Points[p] + avg);
    }
    m.Points.swap(next);
  }
  return m;
}

/// Genus-2 surface: a rounded plate with two holes (Euler characteristic -2).
inline TriangleMesh MakeGenus2(int split = 3, int smoothing = 20)
{
  return MakeVoxelSurface(5, 3, 1, [](int i, int j, int) { return !(j == 1 && (i == 1 || i == 3)); }, split,
    smoothing);
}

/// Two rounded cubes joined by a bar (thesis Fig. 3.4; genus 0).
inline TriangleMesh MakeTwoCubes(int split = 3, int smoothing = 20)
{
  return MakeVoxelSurface(7, 3, 3,
    [](int i, int j, int k) { return i < 3 || i > 3 || (j == 1 && k == 1); }, split, smoothing);
}

/// The Platonic solids.
enum class PlatonicSolid
{
  Tetrahedron,
  Cube,
  Octahedron,
  Icosahedron,
  Dodecahedron
};

/// Natural order N of a Platonic solid (2 pi over the angle deficit of a
/// vertex, thesis 3.2.1): 2, 4, 3, 6, 10.
inline int NaturalOrder(PlatonicSolid s)
{
  switch (s)
  {
    case PlatonicSolid::Tetrahedron:
      return 2;
    case PlatonicSolid::Cube:
      return 4;
    case PlatonicSolid::Octahedron:
      return 3;
    case PlatonicSolid::Icosahedron:
      return 6;
    case PlatonicSolid::Dodecahedron:
      return 10;
  }
  return 1;
}

/// A polyhedron triangulated: @p mesh, the polygon face of every triangle
/// and the number of original corners (the first vertices of the mesh).
struct Polyhedron
{
  TriangleMesh Mesh;
  std::vector<int> Face;
  int Corners = 0;
};

namespace detail
{
inline std::vector<Eigen::Vector3d> PlatonicVertices(PlatonicSolid s)
{
  const double phi = 0.5 * (1.0 + std::sqrt(5.0));
  std::vector<Eigen::Vector3d> v;
  switch (s)
  {
    case PlatonicSolid::Tetrahedron:
      v = { { 1, 1, 1 }, { 1, -1, -1 }, { -1, 1, -1 }, { -1, -1, 1 } };
      break;
    case PlatonicSolid::Cube:
      for (int i = 0; i < 8; ++i)
        v.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
      break;
    case PlatonicSolid::Octahedron:
      v = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
      break;
    case PlatonicSolid::Icosahedron:
      for (int a : { -1, 1 })
        for (int b : { -1, 1 })
        {
          v.emplace_back(0, a, b * phi);
          v.emplace_back(a, b * phi, 0);
          v.emplace_back(b * phi, 0, a);
        }
      break;
    case PlatonicSolid::Dodecahedron:
      for (int i = 0; i < 8; ++i)
        v.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
      for (int a : { -1, 1 })
        for (int b : { -1, 1 })
        {
          v.emplace_back(0, a * phi, b / phi);
          v.emplace_back(a * phi, b / phi, 0);
          v.emplace_back(b / phi, 0, a * phi);
        }
      break;
  }
  for (auto& p : v)
    p.normalize();
  return v;
}

inline PlatonicSolid Dual(PlatonicSolid s)
{
  switch (s)
  {
    case PlatonicSolid::Tetrahedron:
      return PlatonicSolid::Tetrahedron;
    case PlatonicSolid::Cube:
      return PlatonicSolid::Octahedron;
    case PlatonicSolid::Octahedron:
      return PlatonicSolid::Cube;
    case PlatonicSolid::Icosahedron:
      return PlatonicSolid::Dodecahedron;
    case PlatonicSolid::Dodecahedron:
      return PlatonicSolid::Icosahedron;
  }
  return s;
}
} // namespace detail

/**
 * A Platonic solid inscribed in the unit sphere, its polygons triangulated
 * (faces with more than three corners as a fan about their centre), then
 * flat midpoint-subdivided @p levels times (the surface stays polyhedral).
 */
inline Polyhedron MakePlatonic(PlatonicSolid solid, int levels = 2)
{
  Polyhedron out;
  TriangleMesh& m = out.Mesh;
  {
    const std::vector<Eigen::Vector3d> corners = detail::PlatonicVertices(solid);
    m.Points.assign(corners.begin(), corners.end());
  }
  out.Corners = static_cast<int>(m.Points.size());
  std::vector<Eigen::Vector3d> normals = detail::PlatonicVertices(detail::Dual(solid));
  if (solid == PlatonicSolid::Tetrahedron)
    for (auto& n : normals)
      n = -n;
  int face = 0;
  for (const Eigen::Vector3d& n : normals)
  {
    double best = -2.0;
    for (const auto& p : m.Points)
      best = std::max(best, p.dot(n));
    std::vector<int> corners;
    for (int i = 0; i < out.Corners; ++i)
      if (m.Points[i].dot(n) > best - 1e-9)
        corners.push_back(i);
    // Counter-clockwise about the outward normal.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int i : corners)
      centre += m.Points[i];
    centre /= static_cast<double>(corners.size());
    const Eigen::Vector3d a = (m.Points[corners[0]] - centre).normalized(), b = n.cross(a);
    std::sort(corners.begin(), corners.end(), [&](int x, int y) {
      const Eigen::Vector3d dx = m.Points[x] - centre, dy = m.Points[y] - centre;
      return std::atan2(dx.dot(b), dx.dot(a)) < std::atan2(dy.dot(b), dy.dot(a));
    });
    if (corners.size() == 3)
    {
      m.Triangles.push_back({ corners[0], corners[1], corners[2] });
      out.Face.push_back(face);
    }
    else
    {
      const int c = static_cast<int>(m.Points.size());
      m.Points.push_back(centre);
      for (size_t i = 0; i < corners.size(); ++i)
      {
        m.Triangles.push_back({ c, corners[i], corners[(i + 1) % corners.size()] });
        out.Face.push_back(face);
      }
    }
    ++face;
  }
  for (int l = 0; l < levels; ++l)
  {
    SubdivideMidpoint(m);
    std::vector<int> f;
    f.reserve(out.Face.size() * 4);
    for (int x : out.Face)
      for (int k = 0; k < 4; ++k)
        f.push_back(x);
    out.Face.swap(f);
  }
  return out;
}

/**
 * The natural N-RoSy of a polyhedron (thesis 3.2.1, Fig. 3.2): parallel in
 * every polygon and continuous across edges when the two polygons are
 * unfolded into one plane; developed along a spanning tree of the polygons.
 * Its holonomy about a corner is the angle deficit, a multiple of 2pi/N, so
 * the N-RoSy is consistent everywhere except at the corners. Returns one
 * unit member vector per vertex (from the lowest-numbered polygon at it).
 * @p mesh must be built (TriangleMesh::Build).
 */
inline std::vector<Eigen::Vector3d> NaturalField(const Polyhedron& p)
{
  const TriangleMesh& m = p.Mesh;
  const int nf = 1 + *std::max_element(p.Face.begin(), p.Face.end());
  std::vector<Eigen::Vector3d> dir(nf, Eigen::Vector3d::Zero()), normal(nf, Eigen::Vector3d::Zero());
  std::vector<int> firstTriangle(nf, -1);
  for (int t = 0; t < m.NumberOfTriangles(); ++t)
  {
    if (firstTriangle[p.Face[t]] < 0)
    {
      firstTriangle[p.Face[t]] = t;
      normal[p.Face[t]] = m.FaceNormals[t];
    }
  }
  std::vector<char> done(nf, 0);
  std::vector<int> queue{ 0 };
  const auto& c0 = m.Triangles[firstTriangle[0]];
  dir[0] = (m.Points[c0[1]] - m.Points[c0[0]]).normalized();
  done[0] = 1;
  for (size_t q = 0; q < queue.size(); ++q)
  {
    const int f = queue[q];
    for (int t = 0; t < m.NumberOfTriangles(); ++t)
    {
      if (p.Face[t] != f)
        continue;
      for (int e = 0; e < 3; ++e)
      {
        const int nb = m.Neighbour[t][e];
        if (nb < 0 || done[p.Face[nb]])
          continue;
        const int g = p.Face[nb];
        const auto& c = m.Triangles[t];
        const Eigen::Vector3d a = (m.Points[c[(e + 1) % 3]] - m.Points[c[e]]).normalized();
        const double ca = dir[f].dot(a), sa = dir[f].dot(normal[f].cross(a));
        dir[g] = ca * a + sa * normal[g].cross(a);
        done[g] = 1;
        queue.push_back(g);
      }
    }
  }
  std::vector<int> vertexFace(m.NumberOfPoints(), nf);
  for (int t = 0; t < m.NumberOfTriangles(); ++t)
    for (int k = 0; k < 3; ++k)
      vertexFace[m.Triangles[t][k]] = std::min(vertexFace[m.Triangles[t][k]], p.Face[t]);
  std::vector<Eigen::Vector3d> out(m.NumberOfPoints(), Eigen::Vector3d::Zero());
  for (int v = 0; v < m.NumberOfPoints(); ++v)
    if (vertexFace[v] < nf)
      out[v] = dir[vertexFace[v]];
  return out;
}

inline TriangleMesh MakeSphere(int levels, double radius)
{
  Polyhedron ico = MakePlatonic(PlatonicSolid::Icosahedron, 0);
  TriangleMesh m = ico.Mesh;
  for (auto& p : m.Points)
    p = radius * p.normalized();
  for (int l = 0; l < levels; ++l)
    SubdivideMidpoint(m, true, radius);
  return m;
}

} // namespace tensorscope

#endif
