/**
 * @file tsNRoSyRelaxation.h
 * @brief N-RoSy field design by relaxation (thesis 3.3.1, eq. 3.15-3.16):
 * the discrete Laplace equation on the representation vectors with parallel
 * transport, hard and soft constraints (directions at vertices, first-order
 * singular elements around triangles), global or local (inside a region with
 * the field fixed outside). VTK-free C++17 on Eigen, header-only.
 *
 * The unknowns are the complex representation vectors w_i of tsNRoSy.h (in
 * the vertex frames of a RoSyConnection). Transport along edge (a, b) turns
 * a representation vector by N delta_ab (RoSyConnection::EdgeAngle, eq. 3.16).
 *
 * Two formulations (RelaxationOptions::Solver):
 *  - LDLT: the minimiser of the discrete Dirichlet energy
 *      E(w) = sum_edges c_ab |w_b - e^{i N delta_ab} w_a|^2
 *    with symmetric edge weights c_ab (the two mean-value weights of the edge
 *    averaged, or clamped cotangent weights). Its normal equations are a
 *    Hermitian connection Laplacian; with at least one constraint per
 *    connected free region it is positive definite, so a sparse Cholesky
 *    factorization solves it directly: CHOLMOD's supernodal LL^T (complex,
 *    through Eigen's CholmodSupport) where TensorScope is built with
 *    SuiteSparse (HasCholmod(), cmake/tsFindCholmod.cmake), else Eigen's
 *    SimplicialLDLT (AMD ordering). Row i of the normal equations is
 *    eq. 3.15 with the weights c_ij / sum_j c_ij. Exact (no tolerance) and
 *    robust; see Testing/Benchmarks/BenchNRoSyDesign.cxx and README for the
 *    timings against BiCGSTAB and CG.
 *  - BiCGSTAB: eq. 3.15 literally (row-normalised mean-value coordinates,
 *    not symmetric), as in the thesis, with Eigen's BiCGSTAB and a diagonal
 *    preconditioner; initial guess: the input field where given.
 *  - ConjugateGradient: the symmetric system of LDLT with Eigen's CG and a
 *    diagonal preconditioner (initial guess as for BiCGSTAB): no fill-in,
 *    fast with a good initial guess (local relaxation); residual
 *    Tolerance, not exact.
 *  - Multigrid: the same system by CG preconditioned by one V-cycle of
 *    smoothed-aggregation algebraic multigrid (tsSmoothedAggregation.h:
 *    one complex column per aggregate, the phase parallel-transported along
 *    the aggregate's tree of strong edges). About 12-15 iterations to the
 *    relative residual Tolerance (1e-10) on every mesh measured, from
 *    3.5e3 to 8.9e5 unknowns (mesh-independent), and the field of the
 *    direct solve to 1e-11-1e-10. The hierarchy is kept: the next Solve()
 *    with the same unknowns and matrix (other constraint values) reuses it
 *    whole, with other soft weights its aggregation.
 *  - Automatic (default): LDLT up to MultigridAbove (2e4) unknowns, where
 *    it takes a few tenths of a second at most and is exact, Multigrid
 *    above.
 *
 * Where the time goes (Testing/Benchmarks/BenchNRoSyDesign.cxx, stage
 * timings in RelaxationTimings): assembly is a few percent; the direct solve
 * is the symbolic analysis (ordering, elimination tree) and the numeric
 * factorization, whose fill grows faster than n (nnz(L) = 2.5e6 at 5.6e4
 * unknowns, 1.4e7 at 2.2e5), so its time grows roughly like n^1.5. The
 * supernodal factorization does the same arithmetic as the simplicial one
 * in dense BLAS blocks: about 2.5-3x faster on these meshes (the first
 * factorization of a process also pays for touching its fresh memory).
 * Measured alternatives (Eigen 3.4): SimplicialLLT as fast as LDLT; the real
 * 2n x 2n SPD form 2-4x slower (4x the fill); SparseLU (supernodal, COLAMD)
 * 3x slower; METIS or coordinate nested-dissection orderings save
 * factorization time but cost as much in analysis for a single solve; CG
 * with a diagonal or IncompleteCholesky preconditioner needs 200-500
 * iterations at 5.6e4-1.2e5 unknowns and is no faster there (faster only at
 * 2e5 and up, and not exact). The direct solve's symbolic analysis is kept
 * and reused by the next Solve() with the same unknowns.
 * Multigrid (BM_Relaxation solver 4 against CHOLMOD, one BLAS thread,
 * load average 2.5-2.8, tolerance 1e-8, first / second solve): 5.6e4
 * unknowns 0.15 / 0.09 s against 0.53 / 0.24 s, 1.2e5 0.31 / 0.18 s
 * against 1.44 / 0.69 s, 2.2e5 0.68 / 0.41 s against 2.55 / 1.30 s, 8.9e5
 * 4.7 / 3.1 s against 17.6 / 5.8 s; 10-12 iterations, set-up about 40% of
 * the first solve. At tolerance 1e-10 (12-15 iterations) the field differs
 * from the direct one by 1.3e-11 to 3.3e-11 (|w| <= 1).
 *
 * Constraints reproduce exactly: constrained vertices are not unknowns.
 * Soft constraints add lambda_i |w_i - c_i|^2 to the energy.
 */
#ifndef tsNRoSyRelaxation_h
#define tsNRoSyRelaxation_h

#include "tsNRoSy.h"
#include "tsSmoothedAggregation.h"
#include "tsTriangleMesh.h"

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <Eigen/SparseCholesky>
#if TENSORSCOPE_HAS_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <algorithm>
#include <cmath>
#include <complex>
#include <chrono>
#include <deque>
#include <memory>
#include <string>
#include <vector>

namespace tensorscope
{

/// Edge weights of the Laplacian.
enum class RelaxationWeights
{
  MeanValue, ///< mean-value coordinates (thesis), symmetrised for LDLT
  Cotangent  ///< cotangent weights, clamped at a small positive value
};

enum class RelaxationSolver
{
  LDLT,              ///< symmetric energy, sparse Cholesky
  BiCGSTAB,          ///< eq. 3.15 literally, iterative
  ConjugateGradient, ///< symmetric energy, CG with a diagonal preconditioner
  Multigrid,         ///< symmetric energy, CG with a smoothed-aggregation V-cycle
  Automatic          ///< LDLT up to RelaxationOptions::MultigridAbove unknowns, Multigrid above (default)
};

struct RelaxationOptions
{
  int N = 4;
  RelaxationWeights Weights = RelaxationWeights::MeanValue;
  RelaxationSolver Solver = RelaxationSolver::Automatic;
  double Tolerance = 1e-10; ///< iterative solvers only
  int MaximumIterations = 20000; ///< iterative solvers only
  /// LDLT: CHOLMOD's supernodal Cholesky where TensorScope is built with it
  /// (HasCholmod()), else (or when false) Eigen's SimplicialLDLT.
  bool UseCholmod = true;
  /// Multigrid: the hierarchy's settings (tsSmoothedAggregation.h).
  SmoothedAggregationOptions Multigrid;
  /// Automatic: the direct solve (exact) up to this many unknowns, where it
  /// takes under about 0.2 s, multigrid above (2.5-4x faster from 5.6e4
  /// unknowns on, see the header comment).
  int MultigridAbove = 20000;
};

/// True when the relaxation can use CHOLMOD (TensorScope built with
/// SuiteSparse, cmake/tsFindCholmod.cmake).
constexpr bool HasCholmod()
{
#if TENSORSCOPE_HAS_CHOLMOD
  return true;
#else
  return false;
#endif
}

/// Wall-clock seconds of the stages of the last RoSyRelaxation::Solve()
/// (processor time would count CHOLMOD's BLAS threads twice).
struct RelaxationTimings
{
  double Setup = 0.0;         ///< vertex states, reachability check, unknown numbering
  double Assembly = 0.0;      ///< triplets and setFromTriplets (Multigrid: rows written directly)
  double Analysis = 0.0;      ///< LDLT: symbolic analysis (AMD ordering, elimination tree); 0 when reused
  double Factorization = 0.0; ///< LDLT: numeric factorization; iterative: preconditioner (Multigrid: hierarchy)
  double Solution = 0.0;      ///< triangular solves or iterations
  /// LDLT: symbolic analysis kept; Multigrid: aggregation kept (and the
  /// whole hierarchy when the matrix is unchanged, HierarchyReused).
  bool AnalysisReused = false;
  bool HierarchyReused = false;
};

/// A constraint on one vertex: its representation vector. Weight <= 0: hard
/// (reproduced exactly); > 0: soft with that weight (relative to the
/// Laplacian's diagonal at the vertex).
struct RelaxationConstraint
{
  int Vertex = -1;
  std::complex<double> Value{ 1.0, 0.0 };
  double Weight = 0.0;
};

/// Hard constraints making triangle @p t a singular element of order
/// @p order (index order/N; first order: +-1) about its centroid: the value
/// e^{i(L alpha + N theta0)} with alpha the angle of (x_v - centroid) in
/// the face frame of @p t (RoSyConnection::FaceFrame), carried to the frame
/// of each corner by the vertex-to-face rotation (so that the element does
/// not depend on how the vertex frames happen to be turned).
inline std::vector<RelaxationConstraint> SingularElementConstraints(
  const TriangleMesh& mesh, const RoSyConnection& frames, int t, int order, int n, double theta0 = 0.0)
{
  std::vector<RelaxationConstraint> out;
  const Eigen::Vector3d c = mesh.Centroid(t);
  Eigen::Vector3d f1, f2;
  RoSyConnection::FaceFrame(mesh, t, f1, f2);
  for (int k = 0; k < 3; ++k)
  {
    const int v = mesh.Triangles[t][k];
    const Eigen::Vector3d d = mesh.Points[v] - c;
    const double alpha = std::atan2(d.dot(f2), d.dot(f1));
    const double toFace = frames.VertexToFaceAngle(mesh, t, v);
    out.push_back({ v, std::polar(1.0, order * alpha + n * theta0 - n * toFace), 0.0 });
  }
  return out;
}

/// Relaxation on one mesh. Weights are computed once; Solve() may be called
/// repeatedly with other constraints or regions.
class RoSyRelaxation
{
public:
  /// @p edgeAngle: transport angles (default: frames.EdgeAngle); a modified
  /// connection (tsGeometryAwareNRoSy.h) is passed here.
  RoSyRelaxation(const TriangleMesh& mesh, const RoSyConnection& frames, const RelaxationOptions& options,
    const std::vector<double>* edgeAngle = nullptr)
    : Mesh(mesh)
    , Frames(frames)
    , Options(options)
    , EdgeAngle(edgeAngle ? *edgeAngle : std::vector<double>(frames.EdgeAngle.begin(), frames.EdgeAngle.end()))
  {
    this->ComputeWeights();
  }

  /// Solves for the field. @p constraints: hard/soft constraints. @p freeMask
  /// (optional, one char per vertex): local relaxation, only vertices with a
  /// non-zero entry are unknowns; all others keep their value in @p initial
  /// (required then). Without @p freeMask every unconstrained vertex is an
  /// unknown. Returns "" or a sentence naming the problem; @p out is only
  /// written on success.
  std::string Solve(const std::vector<RelaxationConstraint>& constraints, RoSyField& out,
    const std::vector<char>* freeMask = nullptr, const RoSyField* initial = nullptr) const
  {
    using Clock = std::chrono::steady_clock;
    auto since = [](Clock::time_point t0) {
      return std::chrono::duration<double>(Clock::now() - t0).count();
    };
    Clock::time_point stage = Clock::now();
    this->Timings = RelaxationTimings();
    const int np = this->Mesh.NumberOfPoints();
    const int n = this->Options.N;
    if (n < 1)
    {
      return "the symmetry order N must be at least 1";
    }
    if (freeMask && (!initial || static_cast<int>(initial->W.size()) != np ||
                      static_cast<int>(freeMask->size()) != np))
    {
      return "local relaxation needs a region mask and an input field with one value per vertex";
    }
    // Vertex state: 0 fixed (initial or unused), 1 free, 2 hard-constrained.
    std::vector<std::complex<double>> value(np, { 0.0, 0.0 });
    std::vector<char> state(np, 0);
    std::vector<double> softWeight(np, 0.0);
    std::vector<std::complex<double>> softValue(np, { 0.0, 0.0 });
    std::vector<char> used(np, 0);
    for (const auto& c : this->Mesh.Triangles)
    {
      used[c[0]] = used[c[1]] = used[c[2]] = 1;
    }
    for (int v = 0; v < np; ++v)
    {
      if (initial && static_cast<int>(initial->W.size()) == np)
      {
        value[v] = initial->W[v];
      }
      state[v] = used[v] && (!freeMask || (*freeMask)[v]) ? 1 : 0;
    }
    for (const RelaxationConstraint& c : constraints)
    {
      if (c.Vertex < 0 || c.Vertex >= np || !used[c.Vertex])
      {
        return "constraint at vertex " + std::to_string(c.Vertex) + " is not a vertex of the mesh";
      }
      if (!std::isfinite(c.Value.real()) || !std::isfinite(c.Value.imag()))
      {
        return "constraint at vertex " + std::to_string(c.Vertex) + " has a non-finite value";
      }
      if (c.Weight > 0.0)
      {
        softWeight[c.Vertex] += c.Weight;
        softValue[c.Vertex] += c.Weight * c.Value;
      }
      else
      {
        state[c.Vertex] = 2;
        value[c.Vertex] = c.Value;
      }
    }
    // Every free vertex must reach a fixed or soft-constrained vertex through
    // free vertices; otherwise its component is undetermined.
    {
      std::vector<char> reached(np, 0);
      std::deque<int> queue;
      for (int v = 0; v < np; ++v)
      {
        if (used[v] && (state[v] != 1 || softWeight[v] > 0.0))
        {
          reached[v] = 1;
          queue.push_back(v);
        }
      }
      while (!queue.empty())
      {
        const int v = queue.front();
        queue.pop_front();
        for (int e : this->VertexEdges[v])
        {
          const int o = this->Mesh.Edges[e][0] == v ? this->Mesh.Edges[e][1] : this->Mesh.Edges[e][0];
          if (!reached[o] && state[o] == 1)
          {
            reached[o] = 1;
            queue.push_back(o);
          }
        }
      }
      int unreached = 0, first = -1;
      for (int v = 0; v < np; ++v)
      {
        if (state[v] == 1 && !reached[v])
        {
          first = first < 0 ? v : first;
          ++unreached;
        }
      }
      if (unreached > 0)
      {
        return "the constraints do not reach " + std::to_string(unreached) +
          " vertices (e.g. vertex " + std::to_string(first) +
          "): a connected component of the free region has no constraint";
      }
    }
    std::vector<int> unknown(np, -1);
    int nu = 0;
    for (int v = 0; v < np; ++v)
    {
      if (state[v] == 1)
      {
        unknown[v] = nu++;
      }
    }
    out.N = n;
    out.W.assign(value.begin(), value.end());
    if (nu == 0)
    {
      return {};
    }
    this->Timings.Setup = since(stage);
    stage = Clock::now();
    // Normalise soft weights by the Laplacian diagonal so that weight 1 means
    // "as strong as the neighbours".
    using C = std::complex<double>;
    Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(nu);
    // The symmetric (Hermitian) energy: LDLT and CG; only the lower triangle
    // is stored.
    RelaxationSolver method = this->Options.Solver;
    if (method == RelaxationSolver::Automatic)
    {
      method = nu > this->Options.MultigridAbove ? RelaxationSolver::Multigrid : RelaxationSolver::LDLT;
    }
    this->LastSolver = method;
    const bool ldlt = method != RelaxationSolver::BiCGSTAB;
    // Multigrid: both triangles, row-major (the hierarchy's own storage),
    // written row by row (rows come in vertex order) without triplets.
    const bool multigrid = method == RelaxationSolver::Multigrid;
    std::vector<Eigen::Triplet<C>> triplets;
    std::vector<int> rowOuter, rowInner;
    std::vector<C> rowValue;
    if (multigrid)
    {
      rowOuter.reserve(static_cast<size_t>(nu) + 1);
      rowOuter.push_back(0);
      rowInner.reserve(static_cast<size_t>(nu) * 7);
      rowValue.reserve(static_cast<size_t>(nu) * 7);
    }
    else
    {
      triplets.reserve(static_cast<size_t>(nu) * 7);
    }
    auto entry = [&](int r, int c, const C& v) {
      if (multigrid)
      {
        rowInner.push_back(c);
        rowValue.push_back(v);
      }
      else
      {
        triplets.emplace_back(r, c, v);
      }
    };
    for (int v = 0; v < np; ++v)
    {
      const int row = unknown[v];
      if (row < 0)
      {
        continue;
      }
      double diag = 0.0;
      for (int e : this->VertexEdges[v])
      {
        diag += ldlt ? this->SymWeight[e] : this->DirWeight(e, v);
      }
      const double lambda = softWeight[v] * diag;
      const double scale = ldlt ? 1.0 : 1.0 / (diag + lambda);
      entry(row, row, (diag + lambda) * scale);
      if (softWeight[v] > 0.0)
      {
        rhs[row] += (softValue[v] / softWeight[v]) * lambda * scale;
      }
      for (int e : this->VertexEdges[v])
      {
        const int a = this->Mesh.Edges[e][0], b = this->Mesh.Edges[e][1];
        const int o = a == v ? b : a;
        // T_vo: from o to v: a -> b turns by e^{i N delta}.
        const C t = std::polar(1.0, (v == b ? 1.0 : -1.0) * n * this->EdgeAngle[e]);
        const double w = (ldlt ? this->SymWeight[e] : this->DirWeight(e, v)) * scale;
        if (unknown[o] >= 0)
        {
          if (!ldlt || multigrid || unknown[o] < row)
          {
            entry(row, unknown[o], -w * t);
          }
        }
        else
        {
          rhs[row] += w * t * value[o];
        }
      }
      if (multigrid)
      {
        // Columns in order (insertion sort of a short row).
        for (size_t k = rowOuter.back() + 1; k < rowInner.size(); ++k)
        {
          for (size_t m = k; m > static_cast<size_t>(rowOuter.back()) && rowInner[m - 1] > rowInner[m]; --m)
          {
            std::swap(rowInner[m - 1], rowInner[m]);
            std::swap(rowValue[m - 1], rowValue[m]);
          }
        }
        rowOuter.push_back(static_cast<int>(rowInner.size()));
      }
    }
    Eigen::SparseMatrix<C> A(nu, nu);
    Eigen::SparseMatrix<C, Eigen::RowMajor> fullA;
    if (multigrid)
    {
      fullA.resize(nu, nu);
      fullA.resizeNonZeros(static_cast<Eigen::Index>(rowInner.size()));
      std::copy(rowOuter.begin(), rowOuter.end(), fullA.outerIndexPtr());
      std::copy(rowInner.begin(), rowInner.end(), fullA.innerIndexPtr());
      std::copy(rowValue.begin(), rowValue.end(), fullA.valuePtr());
      std::vector<int>().swap(rowInner);
      std::vector<C>().swap(rowValue);
    }
    else
    {
      A.setFromTriplets(triplets.begin(), triplets.end());
    }
    std::vector<Eigen::Triplet<C>>().swap(triplets);
    this->Timings.Assembly = since(stage);
    stage = Clock::now();
    Eigen::VectorXcd x;
    Eigen::VectorXcd guess(nu);
    for (int v = 0; v < np; ++v)
    {
      if (unknown[v] >= 0)
      {
        guess[unknown[v]] = value[v];
      }
    }
    if (multigrid)
    {
      // CG preconditioned by one V-cycle. The hierarchy is kept: the next
      // Solve() with the same unknowns reuses it whole when the matrix is
      // unchanged (other constraint values), its aggregation when only
      // values changed (other soft weights).
      const bool keep = this->KeptUnknowns == unknown && this->MultigridSolver;
      if (!keep)
      {
        this->ReleaseKept();
        this->MultigridSolver.reset(new MultigridCG());
        this->MultigridSolver->preconditioner().SetOptions(this->Options.Multigrid);
      }
      MultigridCG& solver = *this->MultigridSolver;
      solver.setTolerance(this->Options.Tolerance);
      solver.setMaxIterations(this->Options.MaximumIterations);
      if (keep)
      {
        solver.factorize(fullA);
      }
      else
      {
        solver.compute(fullA);
      }
      using Reuse = SmoothedAggregation<C>::Reuse;
      this->Timings.AnalysisReused = keep && solver.preconditioner().LastReuse() != Reuse::None;
      this->Timings.HierarchyReused = keep && solver.preconditioner().LastReuse() == Reuse::All;
      this->Timings.Factorization = since(stage);
      stage = Clock::now();
      if (solver.preconditioner().info() != Eigen::Success)
      {
        this->ReleaseKept();
        return "the multigrid hierarchy could not be built (is every free region constrained?)";
      }
      this->KeptUnknowns = unknown;
      x = solver.solveWithGuess(rhs, guess);
      this->Timings.Solution = since(stage);
      this->LastIterations = static_cast<int>(solver.iterations());
      if (solver.info() != Eigen::Success)
      {
        return "multigrid conjugate gradients did not converge (" + std::to_string(solver.iterations()) +
          " iterations, error " + std::to_string(solver.error()) + ")";
      }
    }
    else if (method == RelaxationSolver::ConjugateGradient)
    {
      Eigen::ConjugateGradient<Eigen::SparseMatrix<C>, Eigen::Lower> solver;
      solver.setTolerance(this->Options.Tolerance);
      solver.setMaxIterations(this->Options.MaximumIterations);
      solver.compute(A);
      this->Timings.Factorization = since(stage);
      stage = Clock::now();
      x = solver.solveWithGuess(rhs, guess);
      this->Timings.Solution = since(stage);
      this->LastIterations = static_cast<int>(solver.iterations());
      if (solver.info() != Eigen::Success)
      {
        return "conjugate gradients did not converge (" + std::to_string(solver.iterations()) + " iterations, error " +
          std::to_string(solver.error()) + ")";
      }
    }
    else if (ldlt)
    {
      // The symbolic analysis (AMD ordering, elimination tree, column
      // counts: about a third of the cost) depends only on the set of
      // unknowns: it is kept and reused while that set stays the same
      // (repeated solves with other constraint values or soft weights).
      const bool cholmod = HasCholmod() && this->Options.UseCholmod;
      this->Timings.AnalysisReused = this->KeptUnknowns == unknown &&
        (cholmod ? this->HasSupernodal() : static_cast<bool>(this->Cholesky));
      // Solves with whichever factorization is kept; false on failure.
      auto direct = [&](auto& solver, bool analyse) {
        if (analyse)
        {
          solver.analyzePattern(A);
          this->KeptUnknowns = unknown;
        }
        this->Timings.Analysis = since(stage);
        stage = Clock::now();
        solver.factorize(A);
        this->Timings.Factorization = since(stage);
        stage = Clock::now();
        if (solver.info() != Eigen::Success)
        {
          return false;
        }
        x = solver.solve(rhs);
        this->Timings.Solution = since(stage);
        return solver.info() == Eigen::Success;
      };
      bool solved = false;
#if TENSORSCOPE_HAS_CHOLMOD
      if (cholmod)
      {
        if (!this->Timings.AnalysisReused)
        {
          this->ReleaseKept(); // (one kept factorization, for KeptUnknowns)
          this->Supernodal.reset(new SupernodalCholesky());
          this->Supernodal->cholmod().print = 0; // failures are reported below
        }
        solved = direct(*this->Supernodal, !this->Timings.AnalysisReused);
      }
#endif
      if (!cholmod)
      {
        if (!this->Timings.AnalysisReused)
        {
          this->ReleaseKept(); // (one kept factorization, for KeptUnknowns)
          this->Cholesky.reset(new Eigen::SimplicialLDLT<Eigen::SparseMatrix<C>, Eigen::Lower>());
        }
        solved = direct(*this->Cholesky, !this->Timings.AnalysisReused);
      }
      if (!solved)
      {
        this->ReleaseKept();
        return "the relaxation system could not be factorised (is every free region constrained?)";
      }
      this->LastIterations = 1;
    }
    else
    {
      Eigen::BiCGSTAB<Eigen::SparseMatrix<C, Eigen::RowMajor>> solver;
      Eigen::SparseMatrix<C, Eigen::RowMajor> Ar = A;
      solver.setTolerance(this->Options.Tolerance);
      solver.setMaxIterations(this->Options.MaximumIterations);
      solver.compute(Ar);
      this->Timings.Factorization = since(stage);
      stage = Clock::now();
      x = solver.solveWithGuess(rhs, guess);
      this->Timings.Solution = since(stage);
      this->LastIterations = static_cast<int>(solver.iterations());
      if (solver.info() != Eigen::Success)
      {
        return "BiCGSTAB did not converge (" + std::to_string(solver.iterations()) + " iterations, error " +
          std::to_string(solver.error()) + ")";
      }
    }
    if (!x.allFinite())
    {
      return "the relaxation produced non-finite values";
    }
    for (int v = 0; v < np; ++v)
    {
      if (unknown[v] >= 0)
      {
        out.W[v] = x[unknown[v]];
      }
    }
    return {};
  }

  /// Iterations of the last solve (1 for LDLT).
  int Iterations() const { return this->LastIterations; }
  /// The solver of the last solve (Automatic resolved).
  RelaxationSolver LastSolverUsed() const { return this->LastSolver; }
  /// Multigrid: the hierarchy of the last solve (levels, sizes), else null.
  const SmoothedAggregation<std::complex<double>>* MultigridHierarchy() const
  {
    return this->MultigridSolver ? &this->MultigridSolver->preconditioner() : nullptr;
  }
  /// Stage times of the last solve.
  const RelaxationTimings& LastTimings() const { return this->Timings; }
  const std::vector<double>& EdgeWeights() const { return this->SymWeight; }
  const std::vector<std::vector<int>>& EdgesOfVertices() const { return this->VertexEdges; }

private:
  void ComputeWeights()
  {
    const int ne = this->Mesh.NumberOfEdges();
    const int np = this->Mesh.NumberOfPoints();
    this->SymWeight.assign(ne, 0.0);
    this->WeightLow.assign(ne, 0.0);
    this->WeightHigh.assign(ne, 0.0);
    this->VertexEdges.assign(np, {});
    for (int e = 0; e < ne; ++e)
    {
      this->VertexEdges[this->Mesh.Edges[e][0]].push_back(e);
      this->VertexEdges[this->Mesh.Edges[e][1]].push_back(e);
    }
    for (int t = 0; t < this->Mesh.NumberOfTriangles(); ++t)
    {
      const auto& c = this->Mesh.Triangles[t];
      double angle[3];
      for (int k = 0; k < 3; ++k)
      {
        const Eigen::Vector3d u = this->Mesh.Points[c[(k + 1) % 3]] - this->Mesh.Points[c[k]];
        const Eigen::Vector3d v = this->Mesh.Points[c[(k + 2) % 3]] - this->Mesh.Points[c[k]];
        angle[k] = std::atan2(u.cross(v).norm(), u.dot(v));
      }
      for (int k = 0; k < 3; ++k)
      {
        const int e = this->Mesh.EdgeId[t][k];
        const int i = c[k], j = c[(k + 1) % 3];
        if (this->Options.Weights == RelaxationWeights::MeanValue)
        {
          // Mean-value coordinates (Floater): at i, tan(alpha/2) / |x_i - x_j|
          // for each triangle at the edge, alpha the angle at i.
          const double len = (this->Mesh.Points[j] - this->Mesh.Points[i]).norm();
          const double wi = std::tan(0.5 * angle[k]) / len;
          const double wj = std::tan(0.5 * angle[(k + 1) % 3]) / len;
          (i < j ? this->WeightLow[e] : this->WeightHigh[e]) += wi;
          (i < j ? this->WeightHigh[e] : this->WeightLow[e]) += wj;
          this->SymWeight[e] += 0.5 * (wi + wj);
        }
        else
        {
          // Cotangent of the angle opposite the edge, halved.
          const double w = 0.5 / std::tan(angle[(k + 2) % 3]);
          this->SymWeight[e] += w;
          this->WeightLow[e] += w;
          this->WeightHigh[e] += w;
        }
      }
    }
    if (this->Options.Weights == RelaxationWeights::Cotangent)
    {
      for (int e = 0; e < ne; ++e)
      {
        this->SymWeight[e] = std::max(this->SymWeight[e], 1e-6);
        this->WeightLow[e] = this->WeightHigh[e] = this->SymWeight[e];
      }
    }
  }

  /// Weight of edge @p e in the row of vertex @p v (eq. 3.15, not symmetric).
  double DirWeight(int e, int v) const
  {
    return this->Mesh.Edges[e][0] == v ? this->WeightLow[e] : this->WeightHigh[e];
  }

  const TriangleMesh& Mesh;
  const RoSyConnection& Frames;
  RelaxationOptions Options;
  std::vector<double> EdgeAngle;
  std::vector<double> SymWeight, WeightLow, WeightHigh;
  std::vector<std::vector<int>> VertexEdges;
  mutable int LastIterations = 0;
  mutable RelaxationSolver LastSolver = RelaxationSolver::LDLT;
  mutable RelaxationTimings Timings;
  // LDLT: the factorization of the last solve and its unknown numbering
  // (its symbolic analysis is reused for the same unknowns). Solve() is
  // therefore not safe to call from several threads on one object.
  mutable std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<std::complex<double>>, Eigen::Lower>> Cholesky;
#if TENSORSCOPE_HAS_CHOLMOD
  using SupernodalCholesky =
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<std::complex<double>>, Eigen::Lower>;
  mutable std::unique_ptr<SupernodalCholesky> Supernodal;
  bool HasSupernodal() const { return static_cast<bool>(this->Supernodal); }
#else
  bool HasSupernodal() const { return false; }
#endif
  // Multigrid: CG with its kept hierarchy.
  using MultigridCG = Eigen::ConjugateGradient<Eigen::SparseMatrix<std::complex<double>, Eigen::RowMajor>,
    Eigen::Lower | Eigen::Upper, SmoothedAggregation<std::complex<double>>>;
  mutable std::unique_ptr<MultigridCG> MultigridSolver;
  // The unknowns of the kept factorization or hierarchy (one at a time).
  mutable std::vector<int> KeptUnknowns;
  void ReleaseKept() const
  {
    this->Cholesky.reset();
#if TENSORSCOPE_HAS_CHOLMOD
    this->Supernodal.reset();
#endif
    this->MultigridSolver.reset();
    this->KeptUnknowns.clear();
  }
};

/// Mesh connectivity check for the design filters: closed (if required),
/// one connected component. Returns "" or the problem.
inline std::string CheckDesignMesh(const TriangleMesh& mesh, bool requireClosed)
{
  if (requireClosed && !mesh.IsClosed())
  {
    return "the mesh is open (" + std::to_string(mesh.NumberOfBoundaryEdges) +
      " boundary edges) but a closed surface is required";
  }
  const int nt = mesh.NumberOfTriangles();
  std::vector<char> seen(nt, 0);
  std::deque<int> queue{ 0 };
  seen[0] = 1;
  int count = 1;
  while (!queue.empty())
  {
    const int t = queue.front();
    queue.pop_front();
    for (int o : mesh.Neighbour[t])
    {
      if (o >= 0 && !seen[o])
      {
        seen[o] = 1;
        ++count;
        queue.push_back(o);
      }
    }
  }
  if (count != nt)
  {
    return "the mesh has more than one connected component (" + std::to_string(nt - count) +
      " of its triangles are not connected to triangle 0)";
  }
  return {};
}

} // namespace tensorscope

#endif
