/**
 * @file tsNRoSyPeriodJumps.h
 * @brief N-RoSy fields as representation angles with integer period jumps:
 * relaxation of the angles with the jumps fixed, and the cancellation of
 * opposite singularity pairs by moving a jump along a dual path between
 * them. VTK-free C++17 on Eigen, header-only.
 *
 * A vertex-based field w_v = R_v e^{i psi_v} (tsNRoSy.h) has on every edge
 * e = (a, b) the integer turn j_e = round((psi_b - psi_a - N delta_e) / 2 pi)
 * (EdgeTurns, tsNRoSySingularities.h), and triangle t has the index
 * numerator k_t = -sum_{e in t} s_te j_e - N h_t (s_te = +1 where t runs
 * along e from a to b, h_t the holonomy turns): the indices are the
 * coboundary of the jumps. Conversely, for real angles phi_v and integer
 * jumps m_e, the residuals r_e = phi_b - phi_a - N delta_e - 2 pi m_e give
 * the field e^{i phi} the index -sum s_te m_e - N h_t at every triangle
 * whose three residuals are below pi in magnitude: with the jumps fixed,
 * minimising the Dirichlet energy of the angles,
 *   E(phi) = sum_e c_e r_e^2 + sum_v lambda_v (phi_v - tau_v)^2,
 * moves no singularity and creates none as long as no residual reaches pi.
 * This is the mixed-integer formulation of Bommes, Zimmer and Kobbelt
 * (2009) and Ray et al. (2008) with the integers given; thesis 3.3.2
 * relaxes the representation vectors instead, whose Laplacian may open a
 * pair of zeros where the transport turns fast (a triangle of large
 * discrete holonomy, or disagreeing constraints).
 *
 * Pair cancellation (thesis 3.3.2, on the angles): adding s_te to m_e on
 * every edge e that a dual path from a positive singular triangle p to a
 * negative one q crosses (leaving triangle t) lowers k_p by one, raises k_q
 * by one and leaves every triangle between unchanged; relaxing the angles
 * of the vertices around the path with every other vertex fixed then gives
 * a field without the pair, with every other singularity where it was.
 * Each result is measured with the true transport (FindSingularities), so
 * a residual that reached pi shows as a changed index and the edit is
 * refused.
 */
#ifndef tsNRoSyPeriodJumps_h
#define tsNRoSyPeriodJumps_h

#include "tsNRoSy.h"
#include "tsNRoSySingularities.h"
#include "tsNRoSyTopologyEdit.h"
#include "tsTriangleMesh.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <tuple>
#include <vector>

namespace tensorscope
{

/// The period jumps j_e of @p field on every edge (EdgeTurns).
inline LargeVector<int> PeriodJumps(const TriangleMesh& mesh, const RoSyConnection& frames, const RoSyField& field)
{
  const int np = mesh.NumberOfPoints(), ne = mesh.NumberOfEdges();
  LargeVector<double> psi(np);
  for (int v = 0; v < np; ++v)
  {
    psi[v] = std::arg(field.W[v]);
  }
  LargeVector<int> jumps(ne);
  EdgeTurns(mesh, frames, psi, field.N, jumps, 0, ne);
  return jumps;
}

/// The sign s_te with which triangle @p t runs along its edge slot @p e
/// (+1 from Edges[id][0] to Edges[id][1]).
inline int EdgeSignInTriangle(const TriangleMesh& mesh, int t, int e)
{
  return mesh.Triangles[t][e] == mesh.Edges[mesh.EdgeId[t][e]][0] ? 1 : -1;
}

/// Moves one unit of index from triangle @p path.front() to
/// @p path.back() along @p path (edge-adjacent triangles): k of the first
/// drops by one, k of the last rises by one (see the file comment).
/// Returns false (jumps unchanged) if two consecutive triangles are not
/// adjacent.
inline bool MoveJumpAlongPath(const TriangleMesh& mesh, const std::vector<int>& path, LargeVector<int>& jumps)
{
  std::vector<std::pair<int, int>> change;
  for (size_t i = 1; i < path.size(); ++i)
  {
    int slot = -1;
    for (int e = 0; e < 3; ++e)
    {
      slot = mesh.Neighbour[path[i - 1]][e] == path[i] ? e : slot;
    }
    if (slot < 0)
    {
      return false;
    }
    change.emplace_back(mesh.EdgeId[path[i - 1]][slot], EdgeSignInTriangle(mesh, path[i - 1], slot));
  }
  for (const auto& [id, s] : change)
  {
    jumps[id] += s;
  }
  return true;
}

/// A soft target of the angle relaxation: lambda (phi_v - N theta)^2 with the
/// representation angle of @p Value, lifted by 2 pi to the nearest of the
/// unconstrained solution.
struct AngleTarget
{
  int Vertex = -1;
  std::complex<double> Value;
  double Weight = 0.0;
};

/// Minimises E(phi) of the file comment over the vertices with @p freeMask
/// set; the others keep arg(field.W) (their lift: the jumps @p jumps were
/// measured on them). @p edgeWeight: symmetric positive weights c_e (e.g.
/// RoSyRelaxation::EdgeWeights()); @p vertexEdges: the edges of every
/// vertex. Soft targets are lifted to the nearest of the solution without
/// them, then the system is solved again. The free vertices get unit
/// vectors e^{i phi}. Every free vertex must reach a fixed one through free
/// ones.
/// Returns "" or why nothing was written.
inline std::string RelaxAngles(const TriangleMesh& mesh, const RoSyConnection& frames,
  const std::vector<double>& edgeWeight, const std::vector<std::vector<int>>& vertexEdges,
  const LargeVector<int>& jumps, const std::vector<char>& freeMask, const std::vector<AngleTarget>& targets,
  RoSyField& field)
{
  const int np = mesh.NumberOfPoints();
  const int n = field.N;
  if (static_cast<int>(field.W.size()) != np || static_cast<int>(freeMask.size()) != np ||
    static_cast<int>(vertexEdges.size()) != np || static_cast<int>(jumps.size()) != mesh.NumberOfEdges() ||
    static_cast<int>(edgeWeight.size()) != mesh.NumberOfEdges())
  {
    return "the field, the mask and the vertex edges need one entry per vertex, the jumps and the weights one "
           "per edge";
  }
  std::vector<int> unknown(np, -1);
  int nu = 0;
  for (int v = 0; v < np; ++v)
  {
    if (freeMask[v])
    {
      unknown[v] = nu++;
    }
  }
  if (nu == 0)
  {
    return "";
  }
  {
    // Every connected component of the free vertices must touch a fixed
    // vertex, or its angles are determined only up to a constant (searched
    // over the free vertices only: the regions are small).
    std::vector<char> seen(np, 0);
    for (int start = 0; start < np; ++start)
    {
      if (unknown[start] < 0 || seen[start])
      {
        continue;
      }
      bool anchored = false;
      std::vector<int> stack{ start };
      seen[start] = 1;
      while (!stack.empty())
      {
        const int v = stack.back();
        stack.pop_back();
        for (int e : vertexEdges[v])
        {
          const int o = mesh.Edges[e][0] == v ? mesh.Edges[e][1] : mesh.Edges[e][0];
          if (unknown[o] < 0)
          {
            anchored = true;
          }
          else if (!seen[o])
          {
            seen[o] = 1;
            stack.push_back(o);
          }
        }
      }
      if (!anchored)
      {
        return "the free vertices around vertex " + std::to_string(start) + " reach no fixed vertex";
      }
    }
  }
  std::vector<double> lambda(np, 0.0);
  std::vector<std::complex<double>> target(np, { 0.0, 0.0 });
  for (const auto& t : targets)
  {
    if (t.Vertex >= 0 && t.Vertex < np && unknown[t.Vertex] >= 0 && t.Weight > 0.0)
    {
      lambda[t.Vertex] += t.Weight;
      target[t.Vertex] += t.Weight * t.Value;
    }
  }
  // Normal equations: sum_e c_e (phi_b - phi_a - g_e)^2, g_e = N delta_e +
  // 2 pi m_e, fixed vertices moved to the right-hand side.
  auto assemble = [&](bool withTargets, const Eigen::VectorXd* lift, Eigen::SparseMatrix<double>& A,
                    Eigen::VectorXd& b) {
    std::vector<Eigen::Triplet<double>> trip;
    b = Eigen::VectorXd::Zero(nu);
    for (int v = 0; v < np; ++v)
    {
      const int i = unknown[v];
      if (i < 0)
      {
        continue;
      }
      double diag = 0.0;
      for (int e : vertexEdges[v])
      {
        const int a = mesh.Edges[e][0], bb = mesh.Edges[e][1];
        const double c = edgeWeight[e];
        const double g = n * frames.EdgeAngle[e] + RoSyTwoPi * jumps[e];
        const int o = a == v ? bb : a;
        // r_e = phi_b - phi_a - g; d/dphi_v: +r_e (v = b) or -r_e (v = a).
        const double rhsPart = a == v ? -g : g; // phi_v - phi_o = rhsPart
        diag += c;
        if (unknown[o] >= 0)
        {
          trip.emplace_back(i, unknown[o], -c);
        }
        else
        {
          b[i] += c * std::arg(field.W[o]);
        }
        b[i] += c * rhsPart;
      }
      if (withTargets && lambda[v] > 0.0)
      {
        const double phi0 = (*lift)[i];
        const double tau = std::arg(target[v]);
        const double lifted = tau + RoSyTwoPi * std::round((phi0 - tau) / RoSyTwoPi);
        diag += lambda[v];
        b[i] += lambda[v] * lifted;
      }
      trip.emplace_back(i, i, diag);
    }
    A.resize(nu, nu);
    A.setFromTriplets(trip.begin(), trip.end());
  };
  Eigen::SparseMatrix<double> A;
  Eigen::VectorXd b;
  assemble(false, nullptr, A, b);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  if (solver.info() != Eigen::Success)
  {
    return "the angle system could not be factorized";
  }
  Eigen::VectorXd phi = solver.solve(b);
  if (!targets.empty())
  {
    Eigen::SparseMatrix<double> A2;
    Eigen::VectorXd b2;
    assemble(true, &phi, A2, b2);
    solver.compute(A2);
    if (solver.info() != Eigen::Success)
    {
      return "the angle system with targets is singular";
    }
    phi = solver.solve(b2);
  }
  if (!phi.allFinite())
  {
    return "the angle solve is not finite";
  }
  for (int v = 0; v < np; ++v)
  {
    if (unknown[v] >= 0)
    {
      field.W[v] = std::polar(1.0, phi[unknown[v]]);
    }
  }
  return "";
}

/// The index numerators that @p jumps prescribe: k_t = -sum_{e in t} s_te
/// m_e - N h_t (the index of any field with these jumps whose residuals stay
/// below pi, file comment; for PeriodJumps(field), FindSingularities' own).
inline std::vector<int> IndicesOfJumps(
  const TriangleMesh& mesh, const RoSyConnection& frames, const LargeVector<int>& jumps, int n)
{
  std::vector<int> k(mesh.NumberOfTriangles(), 0);
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    for (int e = 0; e < 3; ++e)
    {
      k[t] -= EdgeSignInTriangle(mesh, t, e) * jumps[mesh.EdgeId[t][e]];
    }
    k[t] -= n * TriangleHolonomyTurns(mesh, frames, t);
  }
  return k;
}

/// Gives @p field the index numerators @p target per triangle by period
/// jumps, starting from @p jumps, the field's own (PeriodJumps; its indices,
/// IndicesOfJumps, must have the same sum as @p target): every
/// unit of index that a triangle loses goes along the shortest dual path
/// (TrianglePath) to the nearest triangle that gains one (greedy, closest
/// pairs first; MoveJumpAlongPath), and the angles of the vertices of those
/// paths, dilated by @p rings vertex rings, are relaxed (RelaxAngles, with
/// @p targets) with every other vertex fixed. The result is
/// kept only if the field then has exactly the indices @p target everywhere
/// (measured, FindSingularities): returns "" and writes @p field, or the
/// reason and leaves it bit for bit. @p freeMask receives the relaxed
/// vertices.
inline std::string RealiseIndices(const TriangleMesh& mesh, const RoSyConnection& frames,
  const std::vector<double>& edgeWeight, const std::vector<std::vector<int>>& vertexEdges,
  const std::vector<std::vector<int>>& vertexTriangles, const LargeVector<int>& fieldJumps,
  const std::vector<int>& target, int rings, const std::vector<AngleTarget>& targets, RoSyField& field,
  std::vector<char>* freeMask = nullptr)
{
  const int np = mesh.NumberOfPoints(), nt = mesh.NumberOfTriangles();
  if (static_cast<int>(fieldJumps.size()) != mesh.NumberOfEdges() || static_cast<int>(target.size()) != nt)
  {
    return "the jumps need one entry per edge and the target one per triangle";
  }
  const std::vector<int> current = IndicesOfJumps(mesh, frames, fieldJumps, field.N);
  std::vector<int> losers, gainers;
  for (int t = 0; t < nt; ++t)
  {
    for (int u = target[t]; u < current[t]; ++u)
    {
      losers.push_back(t);
    }
    for (int u = current[t]; u < target[t]; ++u)
    {
      gainers.push_back(t);
    }
  }
  if (losers.size() != gainers.size())
  {
    return "the target indices do not have the field's index sum";
  }
  std::vector<std::tuple<double, int, int>> unitPairs;
  for (size_t i = 0; i < losers.size(); ++i)
  {
    for (size_t j = 0; j < gainers.size(); ++j)
    {
      unitPairs.emplace_back((mesh.Centroid(losers[i]) - mesh.Centroid(gainers[j])).norm(), static_cast<int>(i),
        static_cast<int>(j));
    }
  }
  std::sort(unitPairs.begin(), unitPairs.end());
  std::vector<char> lostDone(losers.size(), 0), gainDone(gainers.size(), 0);
  LargeVector<int> jumps = fieldJumps;
  std::vector<char> mask(np, 0);
  std::vector<int> front;
  auto addTriangle = [&](int t) {
    for (int v : mesh.Triangles[t])
    {
      if (!mask[v])
      {
        mask[v] = 1;
        front.push_back(v);
      }
    }
  };
  for (const auto& [d, i, j] : unitPairs)
  {
    if (lostDone[i] || gainDone[j])
    {
      continue;
    }
    const std::vector<int> path = TrianglePath(mesh, losers[i], gainers[j], [](int) { return true; });
    if (path.empty() || !MoveJumpAlongPath(mesh, path, jumps))
    {
      return "no dual path between triangles " + std::to_string(losers[i]) + " and " + std::to_string(gainers[j]);
    }
    lostDone[i] = gainDone[j] = 1;
    for (int t : path)
    {
      addTriangle(t);
    }
  }
  DilateVertexMask(mesh, vertexTriangles, rings, mask, front);
  RoSyField trial = field;
  const std::string err = RelaxAngles(mesh, frames, edgeWeight, vertexEdges, jumps, mask, targets, trial);
  if (!err.empty())
  {
    return err;
  }
  std::vector<int> measured;
  FindSingularities(mesh, frames, trial, &measured);
  for (int t = 0; t < nt; ++t)
  {
    if (measured[t] != target[t])
    {
      return "a residual reached pi: triangle " + std::to_string(t) + " has index " + std::to_string(measured[t]) +
        " instead of " + std::to_string(target[t]);
    }
  }
  field.W.swap(trial.W);
  if (freeMask)
  {
    freeMask->swap(mask);
  }
  return "";
}

} // namespace tensorscope

#endif
