/**
 * @file tsGeometryAwareNRoSy.h
 * @brief Automatic geometry-aware N-RoSy fields with singularity clustering
 * (thesis 3.4). VTK-free C++17 on Eigen, header-only.
 *
 * Pipeline:
 *  1. Curvature (tsCurvatureTensor.h, Meyer et al.). Vertices with the
 *     largest rho covering StrongAreaFraction (35%) of the area are "strong";
 *     the strong cylindrical ones (pi/8 <= |phi| <= 3pi/8) are hard
 *     constraints: the maximum direction theta where phi > 0, the minimum
 *     direction theta + pi/2 where phi < 0 (Fig. 3.10).
 *  2. A target curvature K-bar. The holonomy H_t of every triangle (the
 *     discrete Gauss curvature of the transport of tsNRoSy.h) is smoothed by
 *     CurvatureSmoothing sum-preserving diffusion steps over the triangle
 *     adjacency. The transport angles are corrected by the least-norm edge
 *     angles c = d^T (d d^T)^{-1} (K-bar - H) (d: triangle-edge incidence;
 *     d d^T is the dual-graph Laplacian, solved by SimplicialLDLT with one
 *     triangle pinned), so that every triangle's holonomy becomes K-bar_t:
 *     fields relaxed with this connection behave as if the surface had the
 *     Gauss curvature K-bar (the role of Ray et al.'s solver in the thesis).
 *     The initial field is the relaxation (tsNRoSyRelaxation.h) with the
 *     constraints of 1 under this connection. Indices are always measured
 *     with the true transport (tsNRoSySingularities.h), so they sum to chi.
 *  3. Singularity graph: a geodesic Voronoi diagram of the singular
 *     triangles (multi-source Dijkstra over the triangle adjacency, centroid
 *     distances); its dual edges, with length d(a) + |c_t c_o| + d(b) over
 *     the closest pair of Voronoi-neighbour triangles. Edges are collapsed
 *     shortest first while one is shorter than d_sing (default 0.1 x the
 *     bounding-box diagonal): the merged node carries the index sum (also
 *     when it is 0) and sits on the path between the two, at the fraction
 *     |K(p1)| / (|K(p0)| + |K(p1)|) from p0 (closer to the larger |K|).
 *  4. K-bar is set to 2 pi k / N on the triangle of every remaining node and
 *     0 elsewhere; the field is re-solved under that connection in the region
 *     R = {p : d(p, V_collapse) < d_sing} (V_collapse: the vertices of the
 *     triangles of the collapsed nodes) with the field fixed outside, the
 *     directional constraints ignored (as in the thesis).
 *  5. Verification: the final field has fewer singularities than the
 *     initial one and no two closer than d_sing. If the local re-solve misses
 *     that, the field is re-solved on the whole surface under the K-bar
 *     connection with the constraints of 1 as soft constraints (reported in
 *     the result: UsedGlobalSolve).
 *  6. Pairs of opposite first-order singularities still closer than d_sing
 *     are cancelled with the topology editor (tsNRoSyTopologyEdit.h), closest
 *     first (CancelClosePairs; counted in Cancellations).
 */
#ifndef tsGeometryAwareNRoSy_h
#define tsGeometryAwareNRoSy_h

#include "tsCurvatureTensor.h"
#include "tsNRoSy.h"
#include "tsNRoSyRelaxation.h"
#include "tsNRoSySingularities.h"
#include "tsNRoSyTopologyEdit.h"
#include "tsTriangleMesh.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <string>
#include <vector>

namespace tensorscope
{

struct GeometryAwareOptions
{
  int N = 4;
  double StrongAreaFraction = 0.35;
  /// d_sing; <= 0: 0.1 x the bounding-box diagonal.
  double SingularityDistance = 0.0;
  int CurvatureSmoothing = 10;
  /// Weight of the soft constraints of the global fallback solve.
  double FallbackConstraintWeight = 0.05;
  RelaxationWeights Weights = RelaxationWeights::MeanValue;
  /// Cancel +-1/N pairs still closer than d_sing at the end (topology editor).
  bool CancelClosePairs = false; // slow (many local solves); off by default
};

/// A node of the singularity graph.
struct SingularityNode
{
  int Triangle = -1;
  int Index = 0; ///< numerator k (index k/N)
};

struct GeometryAwareResult
{
  std::string Error; ///< empty on success
  std::string Note;  ///< what happened (fallbacks)
  RoSyField Initial, Final;
  std::vector<CurvatureAtVertex> Curvature;
  std::vector<char> Constrained; ///< per vertex
  std::vector<std::complex<double>> ConstraintValue; ///< per vertex (0 if not)
  std::vector<char> Region; ///< per vertex: re-solved in step 4
  std::vector<SingularityNode> Nodes; ///< after clustering
  int Collapses = 0;
  /// Singular triangles of the initial field; clusters of the final field
  /// (ClusterSingularities: a higher-order singularity counts once).
  int InitialSingularities = 0, FinalSingularities = 0;
  double SingularityDistance = 0.0;
  double MinimumFinalDistance = 0.0; ///< geodesic (dual graph), inf if < 2
  bool UsedGlobalSolve = false;
  int Cancellations = 0; ///< close pairs cancelled in the clean-up
};

/// Signed holonomy of every triangle, wrapped: H_t = S_t - 2 pi h_t.
inline std::vector<double> TriangleHolonomy(const TriangleMesh& mesh, const std::vector<double>& edgeAngle)
{
  std::vector<double> h(mesh.NumberOfTriangles());
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    double s = 0.0;
    for (int e = 0; e < 3; ++e)
    {
      const int id = mesh.EdgeId[t][e];
      s += (mesh.Triangles[t][e] == mesh.Edges[id][0] ? 1.0 : -1.0) * edgeAngle[id];
    }
    h[t] = s - RoSyTwoPi * TurnsOf(s);
  }
  return h;
}

/// Transport angles whose triangle holonomies are @p target (least-norm
/// correction of @p mesh's connection; sum of target - holonomy must be 0
/// on closed meshes).
inline std::vector<double> ConnectionForCurvature(
  const TriangleMesh& mesh, const RoSyConnection& frames, const std::vector<double>& target)
{
  const int nt = mesh.NumberOfTriangles();
  const std::vector<double> h = TriangleHolonomy(mesh, frames.EdgeAngle);
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd rhs(nt - 1);
  for (int t = 1; t < nt; ++t)
  {
    rhs[t - 1] = target[t] - h[t];
    trip.emplace_back(t - 1, t - 1, 3.0);
    for (int o : mesh.Neighbour[t])
    {
      if (o > 0)
      {
        trip.emplace_back(t - 1, o - 1, -1.0);
      }
    }
  }
  Eigen::SparseMatrix<double> L(nt - 1, nt - 1);
  L.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(L);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(nt);
  if (solver.info() == Eigen::Success)
  {
    y.tail(nt - 1) = solver.solve(rhs);
  }
  std::vector<double> angle = frames.EdgeAngle;
  for (int t = 0; t < nt; ++t)
  {
    for (int e = 0; e < 3; ++e)
    {
      const int id = mesh.EdgeId[t][e];
      angle[id] += (mesh.Triangles[t][e] == mesh.Edges[id][0] ? 1.0 : -1.0) * y[t];
    }
  }
  return angle;
}

/// Multi-source Dijkstra over the triangle adjacency (centroid distances).
inline void TriangleDistances(const TriangleMesh& mesh, const std::vector<int>& sources, std::vector<double>& dist,
  std::vector<int>& owner)
{
  const int nt = mesh.NumberOfTriangles();
  dist.assign(nt, std::numeric_limits<double>::infinity());
  owner.assign(nt, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  for (size_t i = 0; i < sources.size(); ++i)
  {
    if (dist[sources[i]] > 0.0)
    {
      dist[sources[i]] = 0.0;
      owner[sources[i]] = static_cast<int>(i);
      pq.push({ 0.0, sources[i] });
    }
  }
  while (!pq.empty())
  {
    const auto [d, t] = pq.top();
    pq.pop();
    if (d > dist[t])
    {
      continue;
    }
    for (int o : mesh.Neighbour[t])
    {
      if (o < 0)
      {
        continue;
      }
      const double nd = d + (mesh.Centroid(o) - mesh.Centroid(t)).norm();
      if (nd < dist[o])
      {
        dist[o] = nd;
        owner[o] = owner[t];
        pq.push({ nd, o });
      }
    }
  }
}

/// Edges of the singularity graph (dual of the geodesic Voronoi diagram of
/// @p nodes' triangles): (length, a, b), sorted by length.
inline std::vector<std::tuple<double, int, int>> SingularityGraph(
  const TriangleMesh& mesh, const std::vector<SingularityNode>& nodes)
{
  std::vector<int> src;
  for (const auto& n : nodes)
  {
    src.push_back(n.Triangle);
  }
  std::vector<double> dist;
  std::vector<int> owner;
  TriangleDistances(mesh, src, dist, owner);
  std::map<std::pair<int, int>, double> best;
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    for (int o : mesh.Neighbour[t])
    {
      if (o < 0 || owner[t] < 0 || owner[o] < 0 || owner[t] == owner[o])
      {
        continue;
      }
      const double len = dist[t] + (mesh.Centroid(o) - mesh.Centroid(t)).norm() + dist[o];
      const auto key = std::minmax(owner[t], owner[o]);
      auto it = best.find(key);
      if (it == best.end() || len < it->second)
      {
        best[key] = len;
      }
    }
  }
  // Nodes sharing a triangle are at distance 0.
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    for (size_t j = i + 1; j < nodes.size(); ++j)
    {
      if (nodes[i].Triangle == nodes[j].Triangle)
      {
        best[{ static_cast<int>(i), static_cast<int>(j) }] = 0.0;
      }
    }
  }
  std::vector<std::tuple<double, int, int>> edges;
  for (const auto& [k, v] : best)
  {
    edges.emplace_back(v, k.first, k.second);
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

/// Singularities grouped by shared vertices: singular triangles that share
/// a vertex form one cluster (a higher-order singularity of a vertex-based
/// field, or a tight pair); the cluster's triangle is its first, its index
/// the sum.
inline std::vector<SingularityNode> ClusterSingularities(
  const TriangleMesh& mesh, const std::vector<RoSySingularity>& sings)
{
  const int m = static_cast<int>(sings.size());
  std::vector<int> parent(m);
  for (int i = 0; i < m; ++i)
  {
    parent[i] = i;
  }
  std::function<int(int)> find = [&](int i) { return parent[i] == i ? i : parent[i] = find(parent[i]); };
  std::map<int, int> byVertex;
  for (int i = 0; i < m; ++i)
  {
    for (int v : mesh.Triangles[sings[i].Triangle])
    {
      auto it = byVertex.find(v);
      if (it == byVertex.end())
      {
        byVertex[v] = i;
      }
      else
      {
        parent[find(i)] = find(it->second);
      }
    }
  }
  std::map<int, SingularityNode> roots;
  for (int i = 0; i < m; ++i)
  {
    auto& nd = roots[find(i)];
    if (nd.Triangle < 0)
    {
      nd.Triangle = sings[i].Triangle;
    }
    nd.Index += sings[i].IndexNumerator;
  }
  std::vector<SingularityNode> out;
  for (const auto& [k, v] : roots)
  {
    out.push_back(v);
  }
  return out;
}

/// Runs the pipeline of thesis 3.4 on a closed, connected mesh.
inline GeometryAwareResult GeometryAwareField(
  const TriangleMesh& mesh, const RoSyConnection& frames, const GeometryAwareOptions& opt)
{
  GeometryAwareResult res;
  const int np = mesh.NumberOfPoints();
  const int nt = mesh.NumberOfTriangles();
  const int n = opt.N;
  if (n < 1)
  {
    res.Error = "the symmetry order N must be at least 1";
    return res;
  }
  {
    const std::string err = CheckDesignMesh(mesh, true);
    if (!err.empty())
    {
      res.Error = err;
      return res;
    }
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& c : mesh.Triangles)
  {
    for (int v : c)
    {
      lo = lo.cwiseMin(mesh.Points[v]);
      hi = hi.cwiseMax(mesh.Points[v]);
    }
  }
  const double dsing = opt.SingularityDistance > 0.0 ? opt.SingularityDistance : 0.1 * (hi - lo).norm();
  res.SingularityDistance = dsing;

  // 1. Curvature and constraints.
  res.Curvature = ComputeCurvature(mesh, frames);
  std::vector<int> order;
  double totalArea = 0.0;
  for (int v = 0; v < np; ++v)
  {
    if (res.Curvature[v].Area > 0.0)
    {
      order.push_back(v);
      totalArea += res.Curvature[v].Area;
    }
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return res.Curvature[a].Rho > res.Curvature[b].Rho || (res.Curvature[a].Rho == res.Curvature[b].Rho && a < b);
  });
  res.Constrained.assign(np, 0);
  res.ConstraintValue.assign(np, { 0.0, 0.0 });
  std::vector<RelaxationConstraint> cons;
  double acc = 0.0;
  for (int v : order)
  {
    if (acc >= opt.StrongAreaFraction * totalArea)
    {
      break;
    }
    acc += res.Curvature[v].Area;
    const CurvatureAtVertex& c = res.Curvature[v];
    const double a = std::abs(c.Phi);
    if (a >= RoSyPi / 8.0 && a <= 3.0 * RoSyPi / 8.0)
    {
      const double dir = c.Phi > 0.0 ? c.Theta : c.Theta + 0.5 * RoSyPi;
      res.Constrained[v] = 1;
      res.ConstraintValue[v] = std::polar(1.0, n * dir);
      cons.push_back({ v, res.ConstraintValue[v], 0.0 });
    }
  }
  if (cons.empty())
  {
    // No strongly curved cylindrical region (e.g. a sphere): one direction
    // at the most anisotropic vertex fixes the field's rotation.
    int best = order.empty() ? 0 : order.front();
    double an = -1.0;
    for (int v : order)
    {
      const double d = res.Curvature[v].Kappa1 - res.Curvature[v].Kappa2;
      if (d > an)
      {
        an = d;
        best = v;
      }
    }
    res.Constrained[best] = 1;
    res.ConstraintValue[best] = std::polar(1.0, n * res.Curvature[best].Theta);
    cons.push_back({ best, res.ConstraintValue[best], 0.0 });
    res.Note += "no strongly curved cylindrical region: one direction constraint at vertex " +
      std::to_string(best) + ". ";
  }

  // 2. Smoothed K-bar and the initial field.
  std::vector<double> kbar = TriangleHolonomy(mesh, frames.EdgeAngle);
  for (int it = 0; it < opt.CurvatureSmoothing; ++it)
  {
    std::vector<double> next = kbar;
    for (int t = 0; t < nt; ++t)
    {
      for (int o : mesh.Neighbour[t])
      {
        next[t] += 0.25 * (kbar[o] - kbar[t]); // symmetric exchange: sum kept
      }
    }
    kbar.swap(next);
  }
  RelaxationOptions ropt;
  ropt.N = n;
  ropt.Weights = opt.Weights;
  {
    const std::vector<double> conn = ConnectionForCurvature(mesh, frames, kbar);
    RoSyRelaxation relax(mesh, frames, ropt, &conn);
    const std::string err = relax.Solve(cons, res.Initial);
    if (!err.empty())
    {
      res.Error = "initial field: " + err;
      return res;
    }
  }
  const auto initialSings = FindSingularities(mesh, frames, res.Initial);
  res.InitialSingularities = static_cast<int>(initialSings.size());

  // Gauss curvature density per triangle (for the merge position).
  std::vector<double> gauss(nt, 0.0);
  for (int t = 0; t < nt; ++t)
  {
    for (int v : mesh.Triangles[t])
    {
      gauss[t] += std::abs(res.Curvature[v].GaussCurvature) / 3.0;
    }
  }

  // 3. Clustering.
  for (const auto& s : initialSings)
  {
    res.Nodes.push_back({ s.Triangle, s.IndexNumerator });
  }
  std::vector<int> collapsedTriangles;
  while (res.Nodes.size() >= 2)
  {
    const auto edges = SingularityGraph(mesh, res.Nodes);
    if (edges.empty() || std::get<0>(edges.front()) >= dsing)
    {
      break;
    }
    const int a = std::get<1>(edges.front()), b = std::get<2>(edges.front());
    const SingularityNode na = res.Nodes[a], nb = res.Nodes[b];
    collapsedTriangles.push_back(na.Triangle);
    collapsedTriangles.push_back(nb.Triangle);
    int merged = na.Triangle;
    if (na.Triangle != nb.Triangle)
    {
      const std::vector<int> path = TrianglePath(mesh, na.Triangle, nb.Triangle, [](int) { return true; });
      const double k0 = gauss[na.Triangle], k1 = gauss[nb.Triangle];
      const double s = k0 + k1 > 0.0 ? k1 / (k0 + k1) : 0.5;
      double total = 0.0;
      for (size_t i = 1; i < path.size(); ++i)
      {
        total += (mesh.Centroid(path[i]) - mesh.Centroid(path[i - 1])).norm();
      }
      double run = 0.0;
      merged = path.empty() ? na.Triangle : path.back();
      for (size_t i = 1; i < path.size(); ++i)
      {
        run += (mesh.Centroid(path[i]) - mesh.Centroid(path[i - 1])).norm();
        if (run >= s * total)
        {
          merged = path[i];
          break;
        }
      }
    }
    res.Nodes.erase(res.Nodes.begin() + std::max(a, b));
    res.Nodes.erase(res.Nodes.begin() + std::min(a, b));
    res.Nodes.push_back({ merged, na.Index + nb.Index });
    ++res.Collapses;
  }

  res.Final = res.Initial;
  res.Region.assign(np, 0);
  auto minimumDistance = [&](const std::vector<RoSySingularity>& s) {
    const std::vector<SingularityNode> nodes = ClusterSingularities(mesh, s);
    const auto e = SingularityGraph(mesh, nodes);
    return e.empty() ? std::numeric_limits<double>::infinity() : std::get<0>(e.front());
  };
  if (res.Collapses > 0)
  {
    // 4. K-bar from the nodes, local re-solve in R.
    // A vertex-based linear triangle holds at most index +-1/N: a node of
    // higher order sits on a vertex (the merged triangle's first corner),
    // its K-bar spread over the vertex's triangles by angle, and the field
    // is 0 there (its triangles then carry the index; ClusterSingularities
    // reports them as one singularity).
    std::vector<double> target(nt, 0.0);
    std::vector<RelaxationConstraint> zeros;
    std::vector<std::vector<int>> vertexTriangles(np);
    for (int t = 0; t < nt; ++t)
    {
      for (int v : mesh.Triangles[t])
      {
        vertexTriangles[v].push_back(t);
      }
    }
    for (const auto& nd : res.Nodes)
    {
      if (std::abs(nd.Index) <= 1)
      {
        target[nd.Triangle] += RoSyTwoPi * nd.Index / n;
        continue;
      }
      const int v = mesh.Triangles[nd.Triangle][0];
      double total = 0.0;
      std::vector<double> ang;
      for (int t : vertexTriangles[v])
      {
        const auto& c = mesh.Triangles[t];
        const int k = c[0] == v ? 0 : (c[1] == v ? 1 : 2);
        const Eigen::Vector3d a = mesh.Points[c[(k + 1) % 3]] - mesh.Points[v];
        const Eigen::Vector3d b = mesh.Points[c[(k + 2) % 3]] - mesh.Points[v];
        ang.push_back(std::atan2(a.cross(b).norm(), a.dot(b)));
        total += ang.back();
      }
      for (size_t i = 0; i < ang.size(); ++i)
      {
        target[vertexTriangles[v][i]] += RoSyTwoPi * nd.Index / n * ang[i] / total;
      }
      zeros.push_back({ v, { 0.0, 0.0 }, 0.0 });
    }
    const std::vector<double> conn = ConnectionForCurvature(mesh, frames, target);
    RoSyRelaxation relax(mesh, frames, ropt, &conn);
    std::vector<int> seeds;
    for (int t : collapsedTriangles)
    {
      seeds.push_back(t);
    }
    std::vector<double> dist;
    std::vector<int> owner;
    TriangleDistances(mesh, seeds, dist, owner);
    int nfree = 0;
    for (int t = 0; t < nt; ++t)
    {
      if (dist[t] < dsing)
      {
        for (int v : mesh.Triangles[t])
        {
          nfree += res.Region[v] ? 0 : 1;
          res.Region[v] = 1;
        }
      }
    }
    std::vector<RelaxationConstraint> none = zeros;
    if (nfree == np)
    {
      none.insert(none.end(), cons.begin(), cons.end()); // R is everything: anchors
    }
    RoSyField local;
    std::string err = relax.Solve(none, local, &res.Region, &res.Initial);
    bool ok = err.empty();
    if (ok)
    {
      const auto s = FindSingularities(mesh, frames, local);
      ok = static_cast<int>(ClusterSingularities(mesh, s).size()) < res.InitialSingularities &&
        !(minimumDistance(s) < dsing);
      if (ok)
      {
        res.Final = local;
      }
    }
    if (!ok)
    {
      // 5. Global fallback.
      std::vector<RelaxationConstraint> soft = cons;
      for (auto& c : soft)
      {
        c.Weight = opt.FallbackConstraintWeight;
      }
      soft.insert(soft.end(), zeros.begin(), zeros.end());
      RoSyField global;
      err = relax.Solve(soft, global);
      if (!err.empty())
      {
        res.Error = "final field: " + err;
        return res;
      }
      res.Final = global;
      res.UsedGlobalSolve = true;
      res.Note += "the local re-solve left singularities closer than d_sing; re-solved globally. ";
    }
  }
  // 6. Clean-up: opposite first-order singularities still closer than
  // d_sing are cancelled with the topology editor (tsNRoSyTopologyEdit.h).
  if (opt.CancelClosePairs)
  {
    TopologyEditOptions eopt;
    eopt.Relaxation = ropt;
    RoSyTopologyEditor editor(mesh, frames, eopt);
    std::vector<std::pair<int, int>> failed;
    for (int attempt = 0; attempt < 200; ++attempt)
    {
      const auto sings = FindSingularities(mesh, frames, res.Final);
      std::vector<int> src;
      for (const auto& x : sings)
      {
        src.push_back(x.Triangle);
      }
      double best = dsing;
      int ba = -1, bb = -1;
      for (size_t i = 0; i < sings.size(); ++i)
      {
        if (sings[i].IndexNumerator != 1)
        {
          continue;
        }
        std::vector<double> dist;
        std::vector<int> owner;
        TriangleDistances(mesh, { sings[i].Triangle }, dist, owner);
        for (size_t j = 0; j < sings.size(); ++j)
        {
          const std::pair<int, int> key(sings[i].Triangle, sings[j].Triangle);
          if (sings[j].IndexNumerator == -1 && dist[sings[j].Triangle] < best &&
            std::find(failed.begin(), failed.end(), key) == failed.end())
          {
            best = dist[sings[j].Triangle];
            ba = sings[i].Triangle;
            bb = sings[j].Triangle;
          }
        }
      }
      if (ba < 0)
      {
        break;
      }
      const TopologyEditResult er = editor.CancelPair(res.Final, ba, bb);
      if (er.Success)
      {
        ++res.Cancellations;
      }
      else
      {
        failed.emplace_back(ba, bb);
      }
    }
  }
  const auto finalSings = FindSingularities(mesh, frames, res.Final);
  res.FinalSingularities = static_cast<int>(ClusterSingularities(mesh, finalSings).size());
  res.MinimumFinalDistance = minimumDistance(finalSings);
  return res;
}

} // namespace tensorscope

#endif
