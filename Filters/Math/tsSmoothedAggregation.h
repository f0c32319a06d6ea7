/**
 * @file tsSmoothedAggregation.h
 * @brief Smoothed-aggregation algebraic multigrid (Vanek, Mandel, Brezina
 * 1996) for sparse Hermitian positive definite matrices, complex or real,
 * as a preconditioner of Eigen's ConjugateGradient (one symmetric V-cycle
 * per application). Written for the connection Laplacian of the N-RoSy
 * relaxation (tsNRoSyRelaxation.h, thesis eq. 3.15-3.16). VTK-free C++17 on
 * Eigen, header-only, serial and deterministic.
 *
 *   Eigen::ConjugateGradient<Eigen::SparseMatrix<std::complex<double>>,
 *     Eigen::Lower | Eigen::Upper, tensorscope::SmoothedAggregation<std::complex<double>>> cg;
 *
 * Set-up, level by level until at most CoarsestSize unknowns remain:
 *  - strength of connection: j is a strong neighbour of i when
 *    |a_ij| >= theta sqrt(|a_ii a_jj|) (StrengthThreshold);
 *  - greedy aggregation, nodes visited breadth first over the strong graph
 *    from node 0: a node whose strong neighbours are all free roots an
 *    aggregate of itself and them; every other node joins the aggregate of
 *    its strongest strong neighbour so aggregated; nodes without strong
 *    neighbours stay out (the smoother alone handles them);
 *  - tentative prolongator, one column per aggregate, from the local
 *    near-null vector of a connection Laplacian: the off-diagonals are
 *    a_ji = -c_ij T_ji, with T_ji the transport from i to j (|T| = 1,
 *    eq. 3.16), and a smooth field is parallel, w_j = T_ji w_i. So the
 *    phase is propagated down the aggregate's breadth-first tree of strong
 *    edges (root, its neighbours, the joined nodes),
 *    b_j = b_i (-a_ji) / |a_ji|, b_root = 1, and the column normalised.
 *    The sizes are those of the level's near-null vector: 1 on the finest,
 *    the norms of the columns before normalisation on the next (as classic
 *    SA carries its near-null vector down). For a real graph Laplacian
 *    (a_ji < 0) b is that vector itself: classic SA. The coarse unknown of
 *    an aggregate is one complex number: its field transported to the root;
 *  - prolongator smoothing P = (I - omega D^-1 A) P_tent,
 *    omega = 4 / (3 rho(D^-1 A)), rho from power iterations (Rayleigh
 *    quotients, a lower bound; capped by Gershgorin's bound);
 *  - Galerkin coarse operator A_c = P^H A P (made exactly Hermitian);
 *  - on the coarsest level a sparse LDL^T (Eigen's SimplicialLDLT).
 * Application: a V-cycle with Sweeps forward Gauss-Seidel sweeps before the
 * coarse correction and as many backward sweeps after, so the
 * preconditioner is Hermitian positive definite as CG requires.
 *
 * compute(A) builds everything; factorize(A) with a matrix of the pattern
 * of the last one keeps the aggregates and tentative prolongators of every
 * level and recomputes the rest (and does nothing when A is the very same
 * matrix: LastReuse() says which happened). A matrix without entries above its
 * diagonal is taken as the lower triangle of a Hermitian one (as
 * ConjugateGradient<..., Eigen::Lower, ...> passes it), one without entries
 * below as the upper triangle; otherwise the whole matrix is used.
 * solve() uses work vectors held by the object: one solve at a time.
 */
#ifndef tsSmoothedAggregation_h
#define tsSmoothedAggregation_h

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <vector>

namespace tensorscope
{

struct SmoothedAggregationOptions
{
  double StrengthThreshold = 0.08; ///< theta of the strength of connection
  int CoarsestSize = 2000;        ///< direct solve at or below this many unknowns
  int MaximumLevels = 12;
  int Sweeps = 1;                 ///< Gauss-Seidel sweeps before and after the coarse correction
  int PowerIterations = 10;       ///< for rho(D^-1 A) of the prolongator smoothing
  bool SmoothProlongator = true;  ///< false: unsmoothed (plain) aggregation
};

template <typename ScalarT>
class SmoothedAggregation
{
public:
  using Scalar = ScalarT;
  using RealScalar = typename Eigen::NumTraits<Scalar>::Real;
  using StorageIndex = int;
  using RowMatrix = Eigen::SparseMatrix<Scalar, Eigen::RowMajor, int>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  enum
  {
    ColsAtCompileTime = Eigen::Dynamic,
    MaxColsAtCompileTime = Eigen::Dynamic
  };
  /// What the last factorize()/compute() did.
  enum class Reuse
  {
    None,        ///< built from scratch (aggregation included)
    Aggregation, ///< same pattern: aggregates kept, operators recomputed
    All          ///< same matrix: nothing recomputed
  };

  SmoothedAggregation() = default;
  template <typename MatType>
  explicit SmoothedAggregation(const MatType& a)
  {
    this->compute(a);
  }

  void SetOptions(const SmoothedAggregationOptions& o) { this->Options = o; }
  const SmoothedAggregationOptions& GetOptions() const { return this->Options; }

  Eigen::Index rows() const { return this->Levels.empty() ? 0 : this->Levels[0].A.rows(); }
  Eigen::Index cols() const { return this->rows(); }

  /// Builds the hierarchy (the aggregation depends on the values too).
  template <typename MatType>
  SmoothedAggregation& analyzePattern(const MatType& a)
  {
    this->Build(a, false);
    return *this;
  }

  /// Keeps the aggregation where @p a has the pattern of the last matrix.
  template <typename MatType>
  SmoothedAggregation& factorize(const MatType& a)
  {
    this->Build(a, true);
    return *this;
  }

  template <typename MatType>
  SmoothedAggregation& compute(const MatType& a)
  {
    this->Build(a, false);
    return *this;
  }

  Eigen::ComputationInfo info() const { return this->Info; }
  Reuse LastReuse() const { return this->Reused; }

  /// Number of levels (1: the direct solve alone), unknowns and stored
  /// entries of each.
  int NumberOfLevels() const { return static_cast<int>(this->Levels.size()); }
  Eigen::Index LevelSize(int l) const { return this->Levels[l].A.rows(); }
  Eigen::Index LevelNonZeros(int l) const { return this->Levels[l].A.nonZeros(); }
  /// Aggregate of each node of level @p l (-1: in none) and the value of
  /// the tentative prolongator there (the transported, normalised local
  /// near-null vector); empty on the coarsest level.
  const std::vector<int>& Aggregates(int l) const { return this->Levels[l].Aggregate; }
  const std::vector<Scalar>& TentativeValues(int l) const { return this->Levels[l].Tentative; }
  /// Sum of the stored entries of all levels over those of the finest.
  double OperatorComplexity() const
  {
    double s = 0.0;
    for (const Level& l : this->Levels)
    {
      s += static_cast<double>(l.A.nonZeros());
    }
    return this->Levels.empty() ? 0.0 : s / static_cast<double>(this->Levels[0].A.nonZeros());
  }

  template <typename Rhs>
  const Eigen::Solve<SmoothedAggregation, Rhs> solve(const Eigen::MatrixBase<Rhs>& b) const
  {
    eigen_assert(this->Info == Eigen::Success && "SmoothedAggregation is not initialized");
    eigen_assert(b.rows() == this->rows());
    return Eigen::Solve<SmoothedAggregation, Rhs>(*this, b.derived());
  }

  /// One V-cycle from a zero guess, column by column.
  template <typename Rhs, typename Dest>
  void _solve_impl(const Rhs& b, Dest& x) const
  {
    x.resize(b.rows(), b.cols());
    for (Eigen::Index c = 0; c < b.cols(); ++c)
    {
      this->Levels[0].B = b.col(c);
      this->Cycle(0);
      x.col(c) = this->Levels[0].X;
    }
  }

private:
  struct Level
  {
    RowMatrix A; // full Hermitian
    Eigen::Matrix<RealScalar, Eigen::Dynamic, 1> InvDiag;
    // To the next level: aggregate of each node (-1: none), the value of
    // the tentative prolongator there, the smoothed prolongator.
    std::vector<int> Aggregate;
    std::vector<Scalar> Tentative;
    // Size of the near-null vector at each node (empty: 1) and at each
    // aggregate, the norm of its column before normalisation (classic SA's
    // coarse near-null vector).
    std::vector<RealScalar> Magnitude, CoarseMagnitude;
    int NumberOfAggregates = 0;
    RowMatrix P;
    mutable Vector B, X, R; // work vectors
  };

  static RealScalar Real(const Scalar& s) { return Eigen::numext::real(s); }
  static Scalar Conj(const Scalar& s) { return Eigen::numext::conj(s); }

  template <typename MatType>
  static RowMatrix FullMatrix(const MatType& mat)
  {
    // The caller's storage: lower triangle, upper triangle or full.
    RowMatrix a = mat;
    a.makeCompressed();
    bool lower = false, upper = false;
    for (int i = 0; i < a.outerSize(); ++i)
    {
      for (typename RowMatrix::InnerIterator it(a, i); it; ++it)
      {
        lower = lower || it.col() < i;
        upper = upper || it.col() > i;
      }
    }
    if (lower && !upper)
    {
      a = RowMatrix(a.template selfadjointView<Eigen::Lower>());
    }
    else if (upper && !lower)
    {
      a = RowMatrix(a.template selfadjointView<Eigen::Upper>());
    }
    a.makeCompressed();
    return a;
  }

  static bool SamePattern(const RowMatrix& a, const RowMatrix& b)
  {
    return a.rows() == b.rows() && a.cols() == b.cols() && a.nonZeros() == b.nonZeros() &&
      std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr()) &&
      std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
  }

  /// True when @p m is stored exactly as the finest level (full, compressed,
  /// row-major) with the same pattern and values: compared without a copy.
  template <typename MatType>
  bool SameAsFinest(const MatType& m) const
  {
    if constexpr (std::is_base_of<Eigen::SparseCompressedBase<MatType>, MatType>::value &&
      static_cast<bool>(MatType::IsRowMajor) && std::is_same<typename MatType::StorageIndex, int>::value &&
      std::is_same<typename MatType::Scalar, Scalar>::value)
    {
      if (this->Levels.empty() || !m.isCompressed())
      {
        return false;
      }
      const RowMatrix& f = this->Levels[0].A;
      return m.rows() == f.rows() && m.cols() == f.cols() && m.nonZeros() == f.nonZeros() &&
        std::equal(f.outerIndexPtr(), f.outerIndexPtr() + f.outerSize() + 1, m.outerIndexPtr()) &&
        std::equal(f.innerIndexPtr(), f.innerIndexPtr() + f.nonZeros(), m.innerIndexPtr()) &&
        std::equal(f.valuePtr(), f.valuePtr() + f.nonZeros(), m.valuePtr());
    }
    else
    {
      (void)m;
      return false;
    }
  }

  template <typename MatType>
  void Build(const MatType& mat, bool keepAggregation)
  {
    if (keepAggregation && this->Info == Eigen::Success && this->SameAsFinest(mat))
    {
      this->Reused = Reuse::All;
      return;
    }
    RowMatrix a = FullMatrix(mat);
    this->Reused = Reuse::None;
    if (a.rows() != a.cols() || a.rows() == 0)
    {
      this->Levels.clear();
      this->Info = Eigen::InvalidInput;
      return;
    }
    if (keepAggregation && this->Info == Eigen::Success && !this->Levels.empty() &&
      SamePattern(a, this->Levels[0].A))
    {
      if (std::equal(a.valuePtr(), a.valuePtr() + a.nonZeros(), this->Levels[0].A.valuePtr()))
      {
        this->Reused = Reuse::All;
        return;
      }
      this->Reused = Reuse::Aggregation;
    }
    else
    {
      this->Levels.clear();
    }
    const bool keep = this->Reused == Reuse::Aggregation;
    this->Info = Eigen::Success;
    if (!keep)
    {
      // (Eigen 3.4's SparseMatrix has no move: no reallocation of levels.)
      this->Levels.reserve(static_cast<std::size_t>(std::max(1, this->Options.MaximumLevels)) + 1);
      this->Levels.emplace_back();
    }
    this->Levels[0].A.swap(a);
    for (std::size_t l = 0;; ++l)
    {
      Level& level = this->Levels[l];
      if (!this->SetDiagonal(level))
      {
        this->Levels.clear();
        this->Info = Eigen::NumericalIssue;
        return;
      }
      const bool coarsest = keep ? l + 1 == this->Levels.size()
                                 : (level.A.rows() <= this->Options.CoarsestSize ||
                                     static_cast<int>(l) + 1 >= this->Options.MaximumLevels ||
                                     !this->Aggregate(level));
      if (coarsest)
      {
        level.Aggregate.clear();
        level.Tentative.clear();
        level.P.resize(0, 0);
        this->Levels.resize(l + 1);
        break;
      }
      if (!keep)
      {
        this->Levels.emplace_back();
        this->Levels[l + 1].Magnitude.swap(this->Levels[l].CoarseMagnitude);
      }
      this->Prolongator(this->Levels[l], this->Levels[l + 1].A);
    }
    // Coarsest: sparse LDL^T of the lower triangle.
    Level& last = this->Levels.back();
    const Eigen::SparseMatrix<Scalar, Eigen::ColMajor, int> lowerPart =
      Eigen::SparseMatrix<Scalar, Eigen::ColMajor, int>(last.A).template triangularView<Eigen::Lower>();
    this->Direct.reset(new Eigen::SimplicialLDLT<Eigen::SparseMatrix<Scalar, Eigen::ColMajor, int>, Eigen::Lower>());
    this->Direct->compute(lowerPart);
    if (this->Direct->info() != Eigen::Success || (this->Direct->vectorD().real().array() <= RealScalar(0)).any() ||
      !this->Direct->vectorD().allFinite())
    {
      this->Levels.clear();
      this->Direct.reset();
      this->Info = Eigen::NumericalIssue;
      return;
    }
    for (Level& l : this->Levels)
    {
      l.B.resize(l.A.rows());
      l.X.resize(l.A.rows());
      l.R.resize(l.A.rows());
    }
  }

  /// Inverse diagonal; false unless the diagonal is real, positive, finite.
  static bool SetDiagonal(Level& level)
  {
    const RowMatrix& a = level.A;
    const int n = static_cast<int>(a.rows());
    level.InvDiag.setZero(n);
    for (int i = 0; i < n; ++i)
    {
      for (typename RowMatrix::InnerIterator it(a, i); it; ++it)
      {
        if (it.col() == i)
        {
          level.InvDiag[i] = RealScalar(1) / Real(it.value());
        }
      }
      if (!(level.InvDiag[i] > RealScalar(0)) || !std::isfinite(level.InvDiag[i]))
      {
        return false;
      }
    }
    return true;
  }

  /// Strength, aggregation and tentative prolongator of @p level; false
  /// when it does not coarsen (no aggregate, or nearly as many as nodes).
  bool Aggregate(Level& level) const
  {
    const RowMatrix& a = level.A;
    const int n = static_cast<int>(a.rows());
    const int* outer = a.outerIndexPtr();
    const int* inner = a.innerIndexPtr();
    const Scalar* val = a.valuePtr();
    const RealScalar theta2 = static_cast<RealScalar>(this->Options.StrengthThreshold * this->Options.StrengthThreshold);
    // Strong connections: |a_ij|^2 >= theta^2 a_ii a_jj (and a_ij != 0).
    std::vector<char> strong(a.nonZeros(), 0);
    for (int i = 0; i < n; ++i)
    {
      for (int k = outer[i]; k < outer[i + 1]; ++k)
      {
        const int j = inner[k];
        const RealScalar m = Eigen::numext::abs2(val[k]);
        strong[k] = j != i && m > RealScalar(0) && m * level.InvDiag[i] * level.InvDiag[j] >= theta2;
      }
    }
    std::vector<int>& agg = level.Aggregate;
    std::vector<Scalar>& b = level.Tentative;
    agg.assign(n, -1);
    b.assign(n, Scalar(0));
    int count = 0;
    // Phase 1: roots with all strong neighbours free, visited breadth first
    // over the strong graph (from node 0, then the next one not reached) so
    // that roots pack closely whatever the numbering: in index order the
    // coarse vertices of a midpoint-subdivided mesh, which come first, make
    // aggregates twice too wide (16 nodes instead of 7-9) and CG take
    // several times the iterations.
    std::vector<int> order;
    order.reserve(n);
    {
      std::vector<char> seen(n, 0);
      for (int s = 0; s < n; ++s)
      {
        if (seen[s])
        {
          continue;
        }
        seen[s] = 1;
        order.push_back(s);
        for (std::size_t h = order.size() - 1; h < order.size(); ++h)
        {
          const int i = order[h];
          for (int k = outer[i]; k < outer[i + 1]; ++k)
          {
            if (strong[k] && !seen[inner[k]])
            {
              seen[inner[k]] = 1;
              order.push_back(inner[k]);
            }
          }
        }
      }
    }
    for (const int i : order)
    {
      bool free = true, any = false;
      for (int k = outer[i]; k < outer[i + 1] && free; ++k)
      {
        if (strong[k])
        {
          any = true;
          free = agg[inner[k]] < 0;
        }
      }
      if (!free || !any || agg[i] >= 0)
      {
        continue;
      }
      agg[i] = count;
      b[i] = Scalar(1);
      for (int k = outer[i]; k < outer[i + 1]; ++k)
      {
        if (strong[k])
        {
          // Transport from i to j: -a_ji / |a_ji| = conj(-a_ij) / |a_ij|.
          agg[inner[k]] = count;
          b[inner[k]] = -Conj(val[k]) / std::abs(val[k]);
        }
      }
      ++count;
    }
    // Phase 2: the rest join their strongest aggregated neighbour (of phase 1).
    const std::vector<int> first = agg;
    for (int i = 0; i < n; ++i)
    {
      if (first[i] >= 0)
      {
        continue;
      }
      int best = -1;
      RealScalar bestStrength = RealScalar(0);
      for (int k = outer[i]; k < outer[i + 1]; ++k)
      {
        const RealScalar m = Eigen::numext::abs2(val[k]) * level.InvDiag[inner[k]];
        if (strong[k] && first[inner[k]] >= 0 && m > bestStrength)
        {
          best = k;
          bestStrength = m;
        }
      }
      if (best >= 0)
      {
        agg[i] = first[inner[best]];
        // Transport from j to i: -a_ij / |a_ij|.
        b[i] = b[inner[best]] * (-val[best] / std::abs(val[best]));
      }
    }
    // (Every node left has no strong neighbour: see the header comment.)
    level.NumberOfAggregates = count;
    if (count == 0 || count > 0.9 * n)
    {
      return false;
    }
    // Phases times the near-null vector's size, columns normalised.
    std::vector<RealScalar>& norm = level.CoarseMagnitude;
    norm.assign(count, RealScalar(0));
    for (int i = 0; i < n; ++i)
    {
      if (agg[i] >= 0)
      {
        if (!level.Magnitude.empty())
        {
          b[i] *= level.Magnitude[i];
        }
        norm[agg[i]] += Eigen::numext::abs2(b[i]);
      }
    }
    for (RealScalar& x : norm)
    {
      x = std::sqrt(x);
    }
    for (int i = 0; i < n; ++i)
    {
      if (agg[i] >= 0)
      {
        b[i] /= norm[agg[i]];
      }
    }
    return true;
  }

  /// rho(D^-1 A) from Rayleigh quotients of power iterations (a lower
  /// bound), capped by Gershgorin's bound max_i sum_j |a_ij| / a_ii.
  RealScalar SpectralRadius(const Level& level) const
  {
    const RowMatrix& a = level.A;
    const int n = static_cast<int>(a.rows());
    RealScalar gershgorin = RealScalar(0);
    for (int i = 0; i < n; ++i)
    {
      RealScalar s = RealScalar(0);
      for (typename RowMatrix::InnerIterator it(a, i); it; ++it)
      {
        s += std::abs(it.value());
      }
      gershgorin = std::max(gershgorin, s * level.InvDiag[i]);
    }
    // Deterministic start vector (a linear congruential sequence).
    Vector v(n), w(n);
    std::uint64_t state = 0x9E3779B97F4A7C15ull;
    auto next = [&state]() {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      return static_cast<RealScalar>(static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0) - 0.5);
    };
    for (int i = 0; i < n; ++i)
    {
      v[i] = Scalar(next()); // (real: a real matrix stored as complex gives the same rho)
    }
    RealScalar rho = RealScalar(0);
    for (int it = 0; it < std::max(1, this->Options.PowerIterations); ++it)
    {
      w.noalias() = a * v;
      // Rayleigh quotient of D^-1/2 A D^-1/2 at D^1/2 v: v^H A v / v^H D v.
      RealScalar num = Real(v.dot(w)), den = RealScalar(0);
      for (int i = 0; i < n; ++i)
      {
        den += Eigen::numext::abs2(v[i]) / level.InvDiag[i];
      }
      if (den > RealScalar(0))
      {
        rho = std::max(rho, num / den);
      }
      v = level.InvDiag.template cast<Scalar>().cwiseProduct(w);
      const RealScalar norm = v.norm();
      if (!(norm > RealScalar(0)))
      {
        break;
      }
      v /= norm;
    }
    return rho > RealScalar(0) ? std::min(rho, gershgorin) : gershgorin;
  }

  /// Compressed row-major matrix from its arrays (inner indices sorted
  /// per row).
  static void Assign(RowMatrix& m, int rows, int cols, const std::vector<int>& outer, const std::vector<int>& inner,
    const std::vector<Scalar>& value)
  {
    m.resize(rows, cols);
    m.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
    std::copy(outer.begin(), outer.end(), m.outerIndexPtr());
    std::copy(inner.begin(), inner.end(), m.innerIndexPtr());
    std::copy(value.begin(), value.end(), m.valuePtr());
  }

  /// Sums the entries of one sparse row by column (Gustavson): appends a
  /// new column to (Inner, Value) or adds to its entry; Clear() resets the
  /// dense index for the row's columns from @p start.
  struct RowAccumulator
  {
    std::vector<int> Where; ///< per column: position in the row, -1 when absent
    std::vector<int>& Inner;
    std::vector<Scalar>& Value;

    RowAccumulator(int columns, std::vector<int>& inner, std::vector<Scalar>& value)
      : Where(columns, -1)
      , Inner(inner)
      , Value(value)
    {
    }
    void Add(int column, const Scalar& v)
    {
      if (Where[column] < 0)
      {
        Where[column] = static_cast<int>(Inner.size());
        Inner.push_back(column);
        Value.push_back(v);
      }
      else
      {
        Value[Where[column]] += v;
      }
    }
    void Clear(std::size_t start)
    {
      for (std::size_t k = start; k < Inner.size(); ++k)
      {
        Where[Inner[k]] = -1;
      }
    }
  };

  /// Smoothed prolongator of @p level (from its aggregation) and the
  /// Galerkin operator P^H A P of the next level. Hand-written row-by-row
  /// products (Gustavson): Eigen's sparse products reallocate their result
  /// as it grows, which costs more than the arithmetic here.
  void Prolongator(Level& level, RowMatrix& coarse) const
  {
    const RowMatrix& a = level.A;
    const int n = static_cast<int>(a.rows());
    const int nc = level.NumberOfAggregates;
    const int* outer = a.outerIndexPtr();
    const int* inner = a.innerIndexPtr();
    const Scalar* val = a.valuePtr();
    const std::vector<int>& agg = level.Aggregate;
    const std::vector<Scalar>& t = level.Tentative;
    // P = (I - omega D^-1 A) P_tent: row i gathers (delta_ij - omega a_ij / a_ii) t_j
    // into column agg[j].
    const RealScalar omega = this->Options.SmoothProlongator
      ? RealScalar(4) / (RealScalar(3) * this->SpectralRadius(level))
      : RealScalar(0);
    std::vector<int> pOuter(n + 1, 0), pInner;
    std::vector<Scalar> pValue;
    pInner.reserve(static_cast<std::size_t>(a.nonZeros()) / 2 + n);
    pValue.reserve(pInner.capacity());
    RowAccumulator pRow(nc, pInner, pValue);
    for (int i = 0; i < n; ++i)
    {
      const int start = static_cast<int>(pInner.size());
      if (agg[i] >= 0)
      {
        pRow.Add(agg[i], t[i]);
      }
      if (omega != RealScalar(0))
      {
        const RealScalar s = -omega * level.InvDiag[i];
        for (int k = outer[i]; k < outer[i + 1]; ++k)
        {
          if (agg[inner[k]] >= 0)
          {
            pRow.Add(agg[inner[k]], s * val[k] * t[inner[k]]);
          }
        }
      }
      SortRow(pInner, pValue, start);
      pRow.Clear(start);
      pOuter[i + 1] = static_cast<int>(pInner.size());
    }
    Assign(level.P, n, nc, pOuter, pInner, pValue);
    // P^H (rows: aggregates), for the rows of P^H A.
    const RowMatrix ph = level.P.adjoint();
    // A_c = (P^H A) P row by row: row I of P^H A in a fine accumulator,
    // then times P in a coarse one.
    std::vector<int> cOuter(nc + 1, 0), cInner, fineInner;
    std::vector<Scalar> cValue, fineValue;
    cInner.reserve(static_cast<std::size_t>(nc) * 24);
    cValue.reserve(cInner.capacity());
    RowAccumulator fineRow(n, fineInner, fineValue), coarseRow(nc, cInner, cValue);
    const int* hOuter = ph.outerIndexPtr();
    const int* hInner = ph.innerIndexPtr();
    const Scalar* hVal = ph.valuePtr();
    const int* pOuterIndex = level.P.outerIndexPtr();
    const int* pInnerIndex = level.P.innerIndexPtr();
    const Scalar* pVal = level.P.valuePtr();
    for (int c = 0; c < nc; ++c)
    {
      fineInner.clear();
      fineValue.clear();
      for (int h = hOuter[c]; h < hOuter[c + 1]; ++h)
      {
        const int i = hInner[h];
        for (int k = outer[i]; k < outer[i + 1]; ++k)
        {
          fineRow.Add(inner[k], hVal[h] * val[k]);
        }
      }
      fineRow.Clear(0);
      const int start = static_cast<int>(cInner.size());
      for (std::size_t f = 0; f < fineInner.size(); ++f)
      {
        const int j = fineInner[f];
        for (int k = pOuterIndex[j]; k < pOuterIndex[j + 1]; ++k)
        {
          coarseRow.Add(pInnerIndex[k], fineValue[f] * pVal[k]);
        }
      }
      SortRow(cInner, cValue, start);
      coarseRow.Clear(start);
      cOuter[c + 1] = static_cast<int>(cInner.size());
    }
    // Exactly Hermitian (the pattern is symmetric): average each pair.
    for (int r = 0; r < nc; ++r)
    {
      for (int k = cOuter[r]; k < cOuter[r + 1]; ++k)
      {
        const int col = cInner[k];
        if (col == r)
        {
          cValue[k] = Scalar(Real(cValue[k]));
        }
        else if (col > r)
        {
          const auto first = cInner.begin() + cOuter[col], last = cInner.begin() + cOuter[col + 1];
          const auto it = std::lower_bound(first, last, r);
          if (it != last && *it == r)
          {
            Scalar& mirror = cValue[it - cInner.begin()];
            const Scalar mean = RealScalar(0.5) * (cValue[k] + Conj(mirror));
            cValue[k] = mean;
            mirror = Conj(mean);
          }
        }
      }
    }
    Assign(coarse, nc, nc, cOuter, cInner, cValue);
  }

  /// Sorts the entries of one row (from @p start) by column.
  static void SortRow(std::vector<int>& inner, std::vector<Scalar>& value, int start)
  {
    // Insertion sort: rows hold a few dozen entries.
    for (std::size_t k = start + 1; k < inner.size(); ++k)
    {
      const int c = inner[k];
      const Scalar v = value[k];
      std::size_t m = k;
      for (; m > static_cast<std::size_t>(start) && inner[m - 1] > c; --m)
      {
        inner[m] = inner[m - 1];
        value[m] = value[m - 1];
      }
      inner[m] = c;
      value[m] = v;
    }
  }

  /// Gauss-Seidel sweep on A x = b, forward or backward.
  static void Sweep(const Level& level, const Vector& b, Vector& x, bool forward)
  {
    const int n = static_cast<int>(level.A.rows());
    const int* outer = level.A.outerIndexPtr();
    const int* inner = level.A.innerIndexPtr();
    const Scalar* val = level.A.valuePtr();
    for (int s = 0; s < n; ++s)
    {
      const int i = forward ? s : n - 1 - s;
      Scalar r = b[i];
      for (int k = outer[i]; k < outer[i + 1]; ++k)
      {
        r -= val[k] * x[inner[k]];
      }
      x[i] += r * level.InvDiag[i];
    }
  }

  void Cycle(std::size_t l) const
  {
    const Level& level = this->Levels[l];
    if (l + 1 == this->Levels.size())
    {
      level.X = this->Direct->solve(level.B);
      return;
    }
    const Level& next = this->Levels[l + 1];
    level.X.setZero();
    for (int s = 0; s < this->Options.Sweeps; ++s)
    {
      Sweep(level, level.B, level.X, true);
    }
    // Restriction of the residual: B_c = P^H (b - A x).
    const int n = static_cast<int>(level.A.rows());
    {
      const int* outer = level.A.outerIndexPtr();
      const int* inner = level.A.innerIndexPtr();
      const Scalar* val = level.A.valuePtr();
      for (int i = 0; i < n; ++i)
      {
        Scalar r = level.B[i];
        for (int k = outer[i]; k < outer[i + 1]; ++k)
        {
          r -= val[k] * level.X[inner[k]];
        }
        level.R[i] = r;
      }
    }
    const int* pOuter = level.P.outerIndexPtr();
    const int* pInner = level.P.innerIndexPtr();
    const Scalar* pVal = level.P.valuePtr();
    next.B.setZero();
    for (int i = 0; i < n; ++i)
    {
      for (int k = pOuter[i]; k < pOuter[i + 1]; ++k)
      {
        next.B[pInner[k]] += Conj(pVal[k]) * level.R[i];
      }
    }
    this->Cycle(l + 1);
    for (int i = 0; i < n; ++i)
    {
      Scalar c = Scalar(0);
      for (int k = pOuter[i]; k < pOuter[i + 1]; ++k)
      {
        c += pVal[k] * next.X[pInner[k]];
      }
      level.X[i] += c;
    }
    for (int s = 0; s < this->Options.Sweeps; ++s)
    {
      Sweep(level, level.B, level.X, false);
    }
  }

  SmoothedAggregationOptions Options;
  std::vector<Level> Levels;
  std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<Scalar, Eigen::ColMajor, int>, Eigen::Lower>> Direct;
  Eigen::ComputationInfo Info = Eigen::InvalidInput;
  Reuse Reused = Reuse::None;
};

} // namespace tensorscope

#endif
