/**
 * @file tsNRoSyTopologyEdit.h
 * @brief Topological editing of a vertex-based N-RoSy field (thesis 3.3.2):
 * cancellation of a pair of first-order singularities of opposite sign and
 * movement of one singularity to a target point, on the representation
 * vector field. VTK-free C++17 on Eigen, header-only.
 *
 * The representation field. A +-1/N singularity of the N-RoSy is a zero of
 * index +-1 of its representation vector field w (eq. 3.1-3.3), so both edits
 * are vector-field edits of w (thesis 3.3.2, after Zhang et al. 2006). w is
 * a vector field only against a frame field (its angle is N times the
 * member's angle against the frame), so the flow is read in a chart around
 * the pair: the frame of triangle t is a fixed tangent vector a of the first
 * member's face projected onto the plane of t (smooth, no zero where the
 * normal stays within 60 degrees of that face's, the chart; triangles
 * outside it are never entered). In t the flow is the linear interpolation
 * of the corners' w carried into the face frame (RoSyField::FaceValues) and
 * read against that frame, i.e. times e^{-i(N-1) beta_t}, beta_t the angle
 * of the frame in the face frame (for N = 1 the chart changes nothing). Its
 * zeros and their indices are those of the N-RoSy's representation field.
 * A constant turn e^{i phi} of w (the "field rotation" of 3.3.2) commutes
 * with the transport and turns the flow by phi everywhere.
 *
 * Conley region (EditRegion::Conley, tried first by default). The isolating
 * block of 3.3.2: R = R+ ∩ R-, R+ the forward flow region of a neighbourhood
 * of the source-like member, R- the backward flow region of a neighbourhood
 * of the other member. Forward/backward for the pair: the field is turned by
 * phi = arg(d) - arg(DS d), DS the linearisation of the flow at the +1/N
 * singularity s+ (tsNRoSySingularities.h; beta = 0 there) and d the
 * direction from s+ towards the -1/N singularity s- in the face of s+; then
 * d is an eigenvector of the turned DS with a positive eigenvalue, and
 * det DS > 0 makes s+ a source (a node) whose flow leaves it towards s-
 * (Fig. 3.6 top left). "Forward" is the flow of the turned field from s+,
 * "backward" its reverse from s-, which is a saddle for every turn; R then
 * holds the orbits from s+ to s-. For a move, s is the singularity to move
 * (either sign: for a saddle d becomes an outgoing separatrix direction) and
 * the target triangle takes the place of s-: R holds the orbits from s to
 * the target. The flow regions are those of the combinatorial flow on
 * triangles (an outer approximation): t -> o across their common edge when
 * the turned flow leaves t through that edge anywhere (the linear field's
 * outward component is positive at one of the edge's endpoints).
 * Neighbourhoods: k vertex rings around each triangle (never a triangle
 * that touches another singularity), k = ConleyMaximumNeighbourhood (8)
 * down to ConleyMinimumNeighbourhood (1): larger blocks first, as 3.3.2
 * prefers R2 over R1 (smoother results); in practice the Laplace re-solve
 * fails in the thin blocks of small k. R is the connected component (edge
 * adjacency) holding s+ of R+ ∩ R- together with the triangles around the
 * two members (so that their corners are unknowns), with its holes that
 * contain no singularity filled. It is used only if it holds both triangles
 * and no other singular triangle; otherwise, and when the verified edit
 * fails for every k, the rings region below is used (when EditRegion::Rings
 * is allowed).
 *
 * Rings region (EditRegion::Rings). Built combinatorially: the shortest path
 * of triangles between the two singular triangles (dual graph, centroid
 * distances, avoiding every other singular triangle), dilated by r rings of
 * vertex-adjacent triangles (r = MinimumRings ... MaximumRings), never
 * taking a triangle that touches another singularity.
 *
 * Unknowns. For either region: its interior vertices (all their triangles in
 * the region) that are not corners of another singular triangle; every other
 * vertex keeps its value, so every other singularity keeps its index and its
 * position bit for bit.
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
 * the next region is tried; when none works the field is left untouched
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

/// The edit regions (bit flags: TopologyEditOptions::Region allows a set of
/// them; Conley is tried before Rings).
struct EditRegion
{
  enum : int
  {
    Conley = 1, ///< flow-based isolating block (see the file comment)
    Rings = 2   ///< shortest triangle path + rings
  };
};

struct TopologyEditOptions
{
  /// Allowed regions; default: Conley, falling back to Rings.
  int Region = EditRegion::Conley | EditRegion::Rings;
  int MinimumRings = 1;
  int MaximumRings = 8;
  /// Neighbourhood sizes (vertex rings around each triangle of the pair)
  /// of the Conley region, tried from the largest down.
  int ConleyMinimumNeighbourhood = 1;
  int ConleyMaximumNeighbourhood = 8;
  RelaxationOptions Relaxation;
};

struct TopologyEditResult
{
  bool Success = false;
  std::string Message;
  int RegionUsed = 0;      ///< EditRegion::Conley or ::Rings; 0 when no region worked
  int Rings = 0;           ///< Rings: rings around the path; Conley: neighbourhood rings k
  int RegionTriangles = 0; ///< size of the region that worked
  int FreeVertices = 0;
  std::vector<int> Region; ///< its triangles, ascending
  /// Why the Conley region was not used ("" when it was or was not allowed).
  std::string ConleyProblem;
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

/// The combinatorial flow of the representation vector field of @p field,
/// turned by e^{i @p phi}, in the chart of the unit tangent vector @p axis of
/// the face of triangle @p root (file comment): the frame of triangle t is
/// @p axis projected onto its plane, and the flow vector of t at a corner is
/// the representation vector read against that frame, i.e. the face value
/// times e^{-i(N-1) beta_t} (beta_t: angle of the frame in the face frame).
/// Triangles whose normal is more than 60 degrees from that of @p root are
/// outside the chart (entry 0xff: never entered). Bit e of entry t is set
/// when the flow leaves t through its edge e (corners e, e+1) somewhere:
/// the outward component of the linear face field is positive at one of
/// the edge's endpoints (an outer approximation of the flow; an edge can
/// carry both directions).
inline std::vector<unsigned char> TriangleFlowExits(const TriangleMesh& mesh, const RoSyConnection& frames,
  const RoSyField& field, double phi, int root, const Eigen::Vector3d& axis)
{
  const int nt = mesh.NumberOfTriangles();
  const Eigen::Vector3d n0 = mesh.FaceNormals[root];
  std::vector<unsigned char> exits(nt, 0xff);
  for (int t = 0; t < nt; ++t)
  {
    const Eigen::Vector3d& nf = mesh.FaceNormals[t];
    if (!(nf.dot(n0) > 0.5))
    {
      continue;
    }
    exits[t] = 0;
    const auto w = field.FaceValues(mesh, frames, t);
    Eigen::Vector3d f1, f2;
    RoSyConnection::FaceFrame(mesh, t, f1, f2);
    const Eigen::Vector3d e = axis - axis.dot(nf) * nf;
    const double beta = std::atan2(e.dot(f2), e.dot(f1));
    const std::complex<double> turn = std::polar(1.0, phi - (field.N - 1) * beta);
    const auto& c = mesh.Triangles[t];
    double flux[3][2];
    for (int k = 0; k < 3; ++k)
    {
      // Outward normal of edge k in the face frame: d x n.
      const Eigen::Vector3d out = (mesh.Points[c[(k + 1) % 3]] - mesh.Points[c[k]]).cross(nf);
      const Eigen::Vector2d o(out.dot(f1), out.dot(f2));
      for (int j = 0; j < 2; ++j)
      {
        const std::complex<double> v = turn * w[(k + j) % 3];
        flux[k][j] = v.real() * o.x() + v.imag() * o.y();
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      if (flux[k][0] > 0.0 || flux[k][1] > 0.0)
      {
        exits[t] = static_cast<unsigned char>(exits[t] | (1u << k));
      }
    }
  }
  return exits;
}

/// Triangles reached from the triangles with @p seed set along the
/// combinatorial flow @p exits (TriangleFlowExits), inside its chart: forward
/// (the flow region of the seed) or backward (that of the reversed flow).
inline std::vector<char> FlowRegion(
  const TriangleMesh& mesh, const std::vector<unsigned char>& exits, const std::vector<char>& seed, bool forward)
{
  const int nt = mesh.NumberOfTriangles();
  std::vector<char> reached(nt, 0);
  std::vector<int> stack;
  for (int t = 0; t < nt; ++t)
  {
    if (seed[t] && exits[t] != 0xff)
    {
      reached[t] = 1;
      stack.push_back(t);
    }
  }
  while (!stack.empty())
  {
    const int t = stack.back();
    stack.pop_back();
    for (int e = 0; e < 3; ++e)
    {
      const int o = mesh.Neighbour[t][e];
      if (o < 0 || reached[o] || exits[o] == 0xff)
      {
        continue;
      }
      bool step = false;
      if (forward)
      {
        step = (exits[t] >> e) & 1u;
      }
      else
      {
        for (int f = 0; f < 3; ++f)
        {
          step = step || (mesh.Neighbour[o][f] == t && ((exits[o] >> f) & 1u));
        }
      }
      if (step)
      {
        reached[o] = 1;
        stack.push_back(o);
      }
    }
  }
  return reached;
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
    return index[ta] == 1 ? this->Edit(field, index, ta, tb, -1, 0) : this->Edit(field, index, tb, ta, -1, 0);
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
  /// Common region/solve/verify loop: the Conley region (when allowed),
  /// then the rings around the path from @p t0 to @p t1 (when allowed).
  /// When @p target >= 0 a singular element of order @p order is placed
  /// there. For a cancellation @p t0 is the +1/N member.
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
    RoSyRelaxation relax(this->Mesh, this->Frames, this->Options.Relaxation);
    std::string lastProblem = "no region tried";
    RoSyField trial;
    std::vector<char> inRegion;
    if (this->Options.Region & EditRegion::Conley)
    {
      // Chart axis: the first axis of the face frame of t0 (beta = 0 there,
      // so the flow at t0 is the face field and DS its linearisation).
      Eigen::Vector3d f1, f2;
      RoSyConnection::FaceFrame(this->Mesh, t0, f1, f2);
      const std::vector<unsigned char> exits =
        TriangleFlowExits(this->Mesh, this->Frames, field, this->PairTurn(field, t0, t1, target), t0, f1);
      std::string conleyProblem = "no neighbourhood size tried";
      std::vector<char> previous;
      for (int k = this->Options.ConleyMaximumNeighbourhood; k >= this->Options.ConleyMinimumNeighbourhood; --k)
      {
        if (!this->ConleyRegion(exits, index, t0, t1, k, touchesOther, inRegion, conleyProblem))
        {
          continue;
        }
        if (inRegion == previous)
        {
          continue; // the same block as for a larger neighbourhood: already failed
        }
        previous = inRegion;
        int nfree = 0;
        if (this->TryRegion(relax, field, index, inRegion, blockedVertex, t0, t1, target, order, trial, nfree,
              conleyProblem))
        {
          field.W.swap(trial.W);
          this->Report(res, EditRegion::Conley, k, inRegion, nfree);
          res.Message = "done with the Conley region of " + std::to_string(res.RegionTriangles) +
            " triangles (flow regions of " + std::to_string(k) + "-ring neighbourhoods)";
          return res;
        }
      }
      res.ConleyProblem = conleyProblem;
      lastProblem = "Conley region: " + conleyProblem;
    }
    if (!(this->Options.Region & EditRegion::Rings))
    {
      res.Message = "the edit failed (" + lastProblem + "); the field is unchanged";
      return res;
    }
    const std::vector<int> path = TrianglePath(this->Mesh, t0, t1, [&](int t) { return !touchesOther(t); });
    if (path.empty())
    {
      res.Message = "no path of triangles joins the two triangles without touching another singularity";
      if (!res.ConleyProblem.empty())
      {
        res.Message += " (Conley region: " + res.ConleyProblem + ")";
      }
      return res;
    }
    for (int rings = this->Options.MinimumRings; rings <= this->Options.MaximumRings; ++rings)
    {
      // Region: the path dilated by rings of vertex-adjacent triangles.
      inRegion.assign(nt, 0);
      std::vector<int> front = path;
      for (int t : path)
      {
        inRegion[t] = 1;
      }
      this->Dilate(inRegion, front, rings, touchesOther);
      int nfree = 0;
      if (this->TryRegion(
            relax, field, index, inRegion, blockedVertex, t0, t1, target, order, trial, nfree, lastProblem))
      {
        field.W.swap(trial.W);
        this->Report(res, EditRegion::Rings, rings, inRegion, nfree);
        res.Message = "done with a region of " + std::to_string(res.RegionTriangles) + " triangles (" +
          std::to_string(rings) + " rings around the path)";
        if (!res.ConleyProblem.empty())
        {
          res.Message += "; the Conley region failed: " + res.ConleyProblem;
        }
        return res;
      }
    }
    res.Message = "the edit failed for every region tried (last: " + lastProblem + "); the field is unchanged";
    return res;
  }

  /// Adds @p rings rings of vertex-adjacent triangles around @p front to
  /// @p inRegion, never a triangle for which @p skip is true.
  template <class Skip>
  void Dilate(std::vector<char>& inRegion, std::vector<int> front, int rings, const Skip& skip) const
  {
    for (int r = 0; r < rings; ++r)
    {
      std::vector<int> next;
      for (int t : front)
      {
        for (int v : this->Mesh.Triangles[t])
        {
          for (int o : this->VertexTriangles[v])
          {
            if (!inRegion[o] && !skip(o))
            {
              inRegion[o] = 1;
              next.push_back(o);
            }
          }
        }
      }
      front.swap(next);
    }
  }

  /// The turn phi of the representation field that makes the direction d
  /// from the singularity of @p t0 towards @p t1 (or towards the target
  /// triangle) an eigenvector of the turned linearisation e^{i phi} DS with
  /// a positive eigenvalue: phi = arg(d) - arg(DS d) (file comment).
  double PairTurn(const RoSyField& field, int t0, int t1, int target) const
  {
    RoSySingularity s;
    s.Triangle = t0;
    LocateSingularity(this->Mesh, this->Frames, field, s);
    Eigen::Vector3d towards = this->Mesh.Centroid(target >= 0 ? target : t1);
    if (target < 0)
    {
      RoSySingularity o;
      o.Triangle = t1;
      LocateSingularity(this->Mesh, this->Frames, field, o);
      towards = o.Position;
    }
    const Eigen::Vector3d d3 = towards - s.Position;
    const Eigen::Vector2d d(d3.dot(s.F1), d3.dot(s.F2));
    const Eigen::Vector2d jd = s.Jacobian * d;
    if (!(d.norm() > 0.0) || !(jd.norm() > 0.0) || !jd.allFinite())
    {
      return 0.0;
    }
    return std::atan2(d.y(), d.x()) - std::atan2(jd.y(), jd.x());
  }

  /// The Conley region for neighbourhoods of @p k rings (file comment):
  /// false with @p problem when it does not isolate the pair.
  template <class Skip>
  bool ConleyRegion(const std::vector<unsigned char>& exits, const std::vector<int>& index, int t0, int t1, int k,
    const Skip& touchesOther, std::vector<char>& region, std::string& problem) const
  {
    const int nt = this->Mesh.NumberOfTriangles();
    auto neighbourhood = [&](int t) {
      std::vector<char> m(nt, 0);
      m[t] = 1;
      this->Dilate(m, { t }, k, touchesOther);
      return m;
    };
    const std::vector<char> forward = FlowRegion(this->Mesh, exits, neighbourhood(t0), true);
    const std::vector<char> backward = FlowRegion(this->Mesh, exits, neighbourhood(t1), false);
    std::vector<char> near0(nt, 0), near1(nt, 0);
    near0[t0] = near1[t1] = 1;
    this->Dilate(near0, { t0 }, 1, touchesOther);
    this->Dilate(near1, { t1 }, 1, touchesOther);
    // R+ ∩ R- with the triangles around the two members (so that their
    // corners are unknowns), and its connected component holding t0.
    auto inBlock = [&](int t) { return (forward[t] && backward[t]) || near0[t] || near1[t]; };
    region.assign(nt, 0);
    std::vector<int> stack{ t0 };
    region[t0] = 1;
    while (!stack.empty())
    {
      const int t = stack.back();
      stack.pop_back();
      for (int o : this->Mesh.Neighbour[t])
      {
        if (o >= 0 && !region[o] && inBlock(o))
        {
          region[o] = 1;
          stack.push_back(o);
        }
      }
    }
    if (!region[t1])
    {
      problem = "the flow regions (" + std::to_string(k) +
        "-ring neighbourhoods) do not join the two triangles: no connecting orbit";
      return false;
    }
    // Fill the holes: components of the complement without a singular
    // triangle or a boundary edge, except the largest one.
    std::vector<int> comp(nt, -1);
    std::vector<int> size;
    std::vector<char> closedEmpty;
    for (int t = 0; t < nt; ++t)
    {
      if (region[t] || comp[t] >= 0)
      {
        continue;
      }
      const int id = static_cast<int>(size.size());
      size.push_back(0);
      closedEmpty.push_back(1);
      comp[t] = id;
      stack.assign(1, t);
      while (!stack.empty())
      {
        const int u = stack.back();
        stack.pop_back();
        ++size[id];
        if (index[u] != 0)
        {
          closedEmpty[id] = 0;
        }
        for (int o : this->Mesh.Neighbour[u])
        {
          if (o < 0)
          {
            closedEmpty[id] = 0;
          }
          else if (!region[o] && comp[o] < 0)
          {
            comp[o] = id;
            stack.push_back(o);
          }
        }
      }
    }
    const int largest =
      size.empty() ? -1 : static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
    for (int t = 0; t < nt; ++t)
    {
      if (comp[t] >= 0 && comp[t] != largest && closedEmpty[comp[t]])
      {
        region[t] = 1;
      }
    }
    for (int t = 0; t < nt; ++t)
    {
      if (region[t] && index[t] != 0 && t != t0 && t != t1)
      {
        problem = "the flow region (" + std::to_string(k) + "-ring neighbourhoods) holds another singularity (triangle " +
          std::to_string(t) + ")";
        return false;
      }
    }
    return true;
  }

  /// Free vertices of @p inRegion, constraints, local solve into @p trial and
  /// verification; false with @p problem when any of them fails.
  bool TryRegion(const RoSyRelaxation& relax, const RoSyField& field, const std::vector<int>& index,
    const std::vector<char>& inRegion, const std::vector<char>& blockedVertex, int t0, int t1, int target, int order,
    RoSyField& trial, int& nfree, std::string& problem) const
  {
    const int np = this->Mesh.NumberOfPoints();
    const int n = field.N;
    std::vector<char> freeMask(np, 0);
    nfree = 0;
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
        problem = "the target triangle is not inside the region";
        return false;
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
      problem = "the region has no interior vertex";
      return false;
    }
    const std::string err = relax.Solve(cons, trial, &freeMask, &field);
    if (!err.empty())
    {
      problem = err;
      return false;
    }
    std::vector<int> newIndex;
    FindSingularities(this->Mesh, this->Frames, trial, &newIndex);
    return this->Verify(index, newIndex, t0, t1, target, order, problem);
  }

  void Report(TopologyEditResult& res, int region, int rings, const std::vector<char>& inRegion, int nfree) const
  {
    res.Success = true;
    res.RegionUsed = region;
    res.Rings = rings;
    res.FreeVertices = nfree;
    res.Region.clear();
    for (int t = 0; t < this->Mesh.NumberOfTriangles(); ++t)
    {
      if (inRegion[t])
      {
        res.Region.push_back(t);
      }
    }
    res.RegionTriangles = static_cast<int>(res.Region.size());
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
