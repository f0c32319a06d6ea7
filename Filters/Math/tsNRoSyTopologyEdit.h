/**
 * @file tsNRoSyTopologyEdit.h
 * @brief Topological editing of a vertex-based N-RoSy field (thesis 3.3.2):
 * cancellation of a pair of first-order singularities of opposite sign and
 * movement of one singularity to a target point, on the representation
 * vector field. VTK-free C++17 on Eigen, header-only.
 *
 * Region. The thesis (after Zhang et al.) encloses the pair in the
 * intersection of a forward and a backward flow region (a Conley isolating
 * block). Here the region is built combinatorially: the shortest path of
 * triangles between the two singular triangles (dual graph, centroid
 * distances, avoiding every other singular triangle), dilated by r rings of
 * vertex-adjacent triangles (r = 1, 2, ... MaximumRings), never taking a
 * triangle that touches another singularity. The unknowns are the region's
 * interior vertices (all their triangles in the region); every other vertex
 * keeps its value, so every triangle outside the region keeps its index and
 * its singularity position bit for bit.
 *
 * Solve and verify. The field is relaxed inside the region with the values
 * on its boundary fixed (tsNRoSyRelaxation.h, local relaxation); for a move
 * the target triangle's corners are additionally fixed to a first-order
 * singular element of the moved index, its phase fitted to the field there.
 * The exact singularity extraction of tsNRoSySingularities.h then checks
 * that exactly the intended change happened (cancellation: the two
 * triangles lose their singularity and no other triangle changes; move: the
 * singularity left its triangle and exactly one triangle within one
 * triangle of the target, sharing a vertex with it, has its index). If not,
 * the next ring count is tried; when none works the field is left untouched
 * (bit for bit) and the result reports the failure.
 */
#ifndef tsNRoSyTopologyEdit_h
#define tsNRoSyTopologyEdit_h

#include "tsNRoSy.h"
#include "tsNRoSyRelaxation.h"
#include "tsNRoSySingularities.h"
#include "tsTriangleMesh.h"

#include <Eigen/Dense>

#include <algorithm>
#include <complex>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <vector>

namespace tensorscope
{

struct TopologyEditOptions
{
  int MinimumRings = 1;
  int MaximumRings = 8;
  RelaxationOptions Relaxation;
};

struct TopologyEditResult
{
  bool Success = false;
  std::string Message;
  int Rings = 0;           ///< rings of the region that worked
  int RegionTriangles = 0; ///< size of that region
  int FreeVertices = 0;
};

/// The singularity nearest to @p p (Euclidean), -1 when there is none.
inline int NearestSingularity(const std::vector<RoSySingularity>& s, const Eigen::Vector3d& p)
{
  int best = -1;
  double bd = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < s.size(); ++i)
  {
    const double d = (s[i].Position - p).squaredNorm();
    if (d < bd)
    {
      bd = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

/// The triangle whose closest point is nearest to @p p (ties: lower id).
inline int NearestTriangle(const TriangleMesh& mesh, const Eigen::Vector3d& p)
{
  int best = -1;
  double bd = std::numeric_limits<double>::infinity();
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    // Closest point: project onto the plane, clamp barycentrics, fall back
    // to the nearest corner / edge point via clamping (adequate for search).
    const Eigen::Vector3d n = mesh.FaceNormals[t];
    const Eigen::Vector3d q = p - (p - mesh.Points[mesh.Triangles[t][0]]).dot(n) * n;
    Eigen::Vector3d l = Barycentric(mesh, t, q);
    for (int k = 0; k < 3; ++k)
    {
      l[k] = std::max(0.0, l[k]);
    }
    l /= l.sum();
    const auto& c = mesh.Triangles[t];
    const Eigen::Vector3d x = l[0] * mesh.Points[c[0]] + l[1] * mesh.Points[c[1]] + l[2] * mesh.Points[c[2]];
    const double d = (x - p).squaredNorm();
    if (d < bd)
    {
      bd = d;
      best = t;
    }
  }
  return best;
}

/// Whether triangles @p a and @p b share a vertex (or are equal).
inline bool TrianglesTouch(const TriangleMesh& mesh, int a, int b)
{
  for (int i : mesh.Triangles[a])
  {
    for (int j : mesh.Triangles[b])
    {
      if (i == j)
      {
        return true;
      }
    }
  }
  return false;
}

/// Shortest path of edge-adjacent triangles from @p from to @p to (centroid
/// distances) through triangles for which @p allowed is true. Empty if none.
inline std::vector<int> TrianglePath(
  const TriangleMesh& mesh, int from, int to, const std::function<bool(int)>& allowed)
{
  const int nt = mesh.NumberOfTriangles();
  std::vector<double> dist(nt, std::numeric_limits<double>::infinity());
  std::vector<int> prev(nt, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  dist[from] = 0.0;
  pq.push({ 0.0, from });
  while (!pq.empty())
  {
    const auto [d, t] = pq.top();
    pq.pop();
    if (d > dist[t])
    {
      continue;
    }
    if (t == to)
    {
      break;
    }
    for (int o : mesh.Neighbour[t])
    {
      if (o < 0 || !(o == to || allowed(o)))
      {
        continue;
      }
      const double nd = d + (mesh.Centroid(o) - mesh.Centroid(t)).norm();
      if (nd < dist[o])
      {
        dist[o] = nd;
        prev[o] = t;
        pq.push({ nd, o });
      }
    }
  }
  std::vector<int> path;
  if (!(dist[to] < std::numeric_limits<double>::infinity()))
  {
    return path;
  }
  for (int t = to; t >= 0; t = prev[t])
  {
    path.push_back(t);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

/// The editor: mesh, frames and options; edits a field in place.
class RoSyTopologyEditor
{
public:
  RoSyTopologyEditor(const TriangleMesh& mesh, const RoSyConnection& frames, const TopologyEditOptions& options)
    : Mesh(mesh)
    , Frames(frames)
    , Options(options)
  {
    this->VertexTriangles.assign(mesh.NumberOfPoints(), {});
    for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
    {
      for (int v : mesh.Triangles[t])
      {
        this->VertexTriangles[v].push_back(t);
      }
    }
  }

  /// Cancels the singularities of triangles @p ta and @p tb (indices +1/N
  /// and -1/N in either order). @p field is changed only on success.
  TopologyEditResult CancelPair(RoSyField& field, int ta, int tb) const
  {
    TopologyEditResult res;
    std::vector<int> index;
    const auto sings = FindSingularities(this->Mesh, this->Frames, field, &index);
    const int nt = this->Mesh.NumberOfTriangles();
    if (ta < 0 || tb < 0 || ta >= nt || tb >= nt || ta == tb)
    {
      res.Message = "cancellation needs two different triangles of the mesh";
      return res;
    }
    if (!((index[ta] == 1 && index[tb] == -1) || (index[ta] == -1 && index[tb] == 1)))
    {
      res.Message = "cancellation needs a +1/N and a -1/N singularity; the triangles have indices " +
        std::to_string(index[ta]) + "/N and " + std::to_string(index[tb]) + "/N";
      return res;
    }
    return this->Edit(field, index, ta, tb, -1, 0);
  }

  /// Moves the singularity of triangle @p ts (first order) to the triangle
  /// nearest to @p target.
  TopologyEditResult Move(RoSyField& field, int ts, const Eigen::Vector3d& target) const
  {
    TopologyEditResult res;
    std::vector<int> index;
    FindSingularities(this->Mesh, this->Frames, field, &index);
    if (ts < 0 || ts >= this->Mesh.NumberOfTriangles() || std::abs(index[ts]) != 1)
    {
      res.Message = "movement needs a first-order singularity (index +-1/N); triangle " + std::to_string(ts) +
        (ts >= 0 && ts < this->Mesh.NumberOfTriangles() ? " has index " + std::to_string(index[ts]) + "/N"
                                                         : " is not in the mesh");
      return res;
    }
    const int tt = NearestTriangle(this->Mesh, target);
    if (tt == ts)
    {
      res.Success = true;
      res.Message = "the singularity is already in the target triangle";
      return res;
    }
    for (int t = 0; t < this->Mesh.NumberOfTriangles(); ++t)
    {
      if (t != ts && index[t] != 0 && TrianglesTouch(this->Mesh, t, tt))
      {
        res.Message = "the target touches another singularity (triangle " + std::to_string(t) + ")";
        return res;
      }
    }
    return this->Edit(field, index, ts, tt, tt, index[ts]);
  }

private:
  /// Common region/solve/verify loop. Path from @p t0 to @p t1; when
  /// @p target >= 0 a singular element of order @p order is placed there.
  TopologyEditResult Edit(RoSyField& field, const std::vector<int>& index, int t0, int t1, int target, int order) const
  {
    TopologyEditResult res;
    const int nt = this->Mesh.NumberOfTriangles();
    const int np = this->Mesh.NumberOfPoints();
    // Vertices of other singular triangles stay fixed.
    std::vector<char> blockedVertex(np, 0);
    for (int t = 0; t < nt; ++t)
    {
      if (index[t] != 0 && t != t0 && t != t1)
      {
        for (int v : this->Mesh.Triangles[t])
        {
          blockedVertex[v] = 1;
        }
      }
    }
    auto touchesOther = [&](int t) {
      for (int v : this->Mesh.Triangles[t])
      {
        if (blockedVertex[v])
        {
          return true;
        }
      }
      return false;
    };
    const std::vector<int> path = TrianglePath(this->Mesh, t0, t1, [&](int t) { return !touchesOther(t); });
    if (path.empty())
    {
      res.Message = "no path of triangles joins the two triangles without touching another singularity";
      return res;
    }
    RoSyRelaxation relax(this->Mesh, this->Frames, this->Options.Relaxation);
    const int n = field.N;
    std::string lastProblem = "no region tried";
    for (int rings = this->Options.MinimumRings; rings <= this->Options.MaximumRings; ++rings)
    {
      // Region: the path dilated by rings of vertex-adjacent triangles.
      std::vector<char> inRegion(nt, 0);
      std::vector<int> front = path;
      for (int t : path)
      {
        inRegion[t] = 1;
      }
      for (int r = 0; r < rings; ++r)
      {
        std::vector<int> next;
        for (int t : front)
        {
          for (int v : this->Mesh.Triangles[t])
          {
            for (int o : this->VertexTriangles[v])
            {
              if (!inRegion[o] && !touchesOther(o))
              {
                inRegion[o] = 1;
                next.push_back(o);
              }
            }
          }
        }
        front.swap(next);
      }
      std::vector<char> freeMask(np, 0);
      int nfree = 0, ntri = 0;
      for (int t = 0; t < nt; ++t)
      {
        ntri += inRegion[t];
      }
      for (int v = 0; v < np; ++v)
      {
        if (this->VertexTriangles[v].empty() || blockedVertex[v])
        {
          continue;
        }
        bool interior = true;
        for (int t : this->VertexTriangles[v])
        {
          interior = interior && inRegion[t];
        }
        freeMask[v] = interior ? 1 : 0;
        nfree += interior;
      }
      std::vector<RelaxationConstraint> cons;
      if (target >= 0)
      {
        bool cornersFree = true;
        for (int v : this->Mesh.Triangles[target])
        {
          cornersFree = cornersFree && freeMask[v];
        }
        if (!cornersFree)
        {
          lastProblem = "the target triangle is not inside the region";
          continue;
        }
        // Singular element of the moved index, phase fitted to the field at
        // the target's corners: e^{i L alpha_v} z, z = sum conj(e_v) w_v.
        cons = SingularElementConstraints(this->Mesh, this->Frames, target, order, n, 0.0);
        std::complex<double> z(0.0, 0.0);
        double mag = 0.0;
        for (const auto& c : cons)
        {
          z += std::conj(c.Value) * field.W[c.Vertex];
          mag += std::abs(field.W[c.Vertex]) / 3.0;
        }
        const std::complex<double> phase = std::abs(z) > 0.0 ? z / std::abs(z) : std::complex<double>(1.0, 0.0);
        for (auto& c : cons)
        {
          c.Value *= phase * (mag > 0.0 ? mag : 1.0);
        }
      }
      if (nfree == 0)
      {
        lastProblem = "the region has no interior vertex";
        continue;
      }
      RoSyField trial;
      const std::string err = relax.Solve(cons, trial, &freeMask, &field);
      if (!err.empty())
      {
        lastProblem = err;
        continue;
      }
      std::vector<int> newIndex;
      FindSingularities(this->Mesh, this->Frames, trial, &newIndex);
      if (this->Verify(index, newIndex, t0, t1, target, order, lastProblem))
      {
        field.W.swap(trial.W);
        res.Success = true;
        res.Rings = rings;
        res.RegionTriangles = ntri;
        res.FreeVertices = nfree;
        res.Message = "done with a region of " + std::to_string(ntri) + " triangles (" + std::to_string(rings) +
          " rings around the path)";
        return res;
      }
    }
    res.Message = "the edit failed for every region tried (last: " + lastProblem + "); the field is unchanged";
    return res;
  }

  bool Verify(const std::vector<int>& before, const std::vector<int>& after, int t0, int t1, int target, int order,
    std::string& problem) const
  {
    const int nt = this->Mesh.NumberOfTriangles();
    long sumBefore = 0, sumAfter = 0;
    int moved = -1;
    for (int t = 0; t < nt; ++t)
    {
      sumBefore += before[t];
      sumAfter += after[t];
      int expected = before[t];
      if (target < 0 && (t == t0 || t == t1))
      {
        expected = 0;
      }
      if (target >= 0 && t == t0)
      {
        expected = 0;
      }
      if (after[t] == expected)
      {
        continue;
      }
      if (target >= 0 && after[t] == order && before[t] == 0 && moved < 0 && TrianglesTouch(this->Mesh, t, target))
      {
        moved = t;
        continue;
      }
      problem = "triangle " + std::to_string(t) + " would have index " + std::to_string(after[t]) +
        "/N instead of " + std::to_string(expected) + "/N";
      return false;
    }
    if (target >= 0 && moved < 0)
    {
      problem = "the singularity did not arrive at the target";
      return false;
    }
    if (sumBefore != sumAfter)
    {
      problem = "the index sum would change (Poincare-Hopf)";
      return false;
    }
    return true;
  }

  const TriangleMesh& Mesh;
  const RoSyConnection& Frames;
  TopologyEditOptions Options;
  std::vector<std::vector<int>> VertexTriangles;
};

} // namespace tensorscope

#endif
