/**
 * @file tsBernstein.h
 * @brief Cubic polynomials over a triangle or a tetrahedron in
 * Bernstein-Bezier form: multi-indices, evaluation, subdivision by blossoming
 * (thesis 6.2, the culling and isolation of degenerate curves).
 *
 * VTK-free. A cubic p over a simplex with N vertices (N = 3: triangle, N = 4:
 * tetrahedron) is written in the barycentric coordinates l as
 *   p(l) = sum_{|alpha| = 3} c_alpha B_alpha(l),  B_alpha = 3!/alpha! l^alpha,
 * with 10 (N = 3) or 20 (N = 4) coefficients. A multi-index alpha is stored
 * as the sorted vertex triple (i <= j <= k) that it counts; the coefficient
 * c_{ijk} is the value of the polynomial's blossom (the symmetric trilinear
 * form F with F(l, l, l) = p(l)) at the vertices (e_i, e_j, e_k).
 *
 * Subdivision: on a sub-simplex with vertices q_0..q_{N-1} (barycentric
 * coordinates in the parent) the coefficients are c'_{ijk} = F(q_i, q_j, q_k),
 * a fixed linear map c' = M c (the matrix form of de Casteljau's algorithm).
 * For a sub-simplex inside the parent, M has non-negative entries and rows
 * summing to 1, so repeated subdivision does not amplify rounding errors.
 * The standard children split at the edge midpoints: 4 triangles, or 8
 * tetrahedra (4 corners and the inner octahedron cut along one diagonal);
 * their matrices have dyadic entries and are exact.
 */
#ifndef tsBernstein_h
#define tsBernstein_h

#include <Eigen/Dense>

#include <array>

namespace tensorscope
{
namespace bernstein
{

template <int N>
struct CubicSimplex
{
  static_assert(N == 3 || N == 4, "cubics over triangles (N = 3) or tetrahedra (N = 4)");

  /// Number of Bernstein-Bezier coefficients: 10 or 20.
  static constexpr int Size = N * (N + 1) * (N + 2) / 6;
  /// Children of one midpoint subdivision step: 4 triangles or 8 tetrahedra.
  static constexpr int NumberOfChildren = N == 3 ? 4 : 8;

  using Point = Eigen::Matrix<double, N, 1>;    ///< barycentric coordinates
  using Vertices = Eigen::Matrix<double, N, N>; ///< columns: barycentric vertices of a sub-simplex
  using Transform = Eigen::Matrix<double, Size, Size>;
  using Basis = Eigen::Matrix<double, Size, 1>;

  struct Tables
  {
    std::array<std::array<int, 3>, Size> Triple{};  ///< multi-index -> sorted vertex triple
    std::array<double, Size> Multiplicity{};        ///< 3!/alpha!: 1, 3 or 6
    std::array<std::array<std::array<int, N>, N>, N> Index{}; ///< any vertex triple -> multi-index
    std::array<Vertices, NumberOfChildren> ChildVertices;
    std::array<Transform, NumberOfChildren> ChildMatrix;
  };

  /// The (static, thread-safe, built once) index tables and child matrices.
  static const Tables& GetTables()
  {
    static const Tables tables = BuildTables();
    return tables;
  }

  /// Multi-index of the vertex triple (i, j, k), in any order.
  static int Index(int i, int j, int k) { return GetTables().Index[i][j][k]; }

  /// The Bernstein basis B_alpha(l) = 3!/alpha! l^alpha at @p l.
  static Basis BasisAt(const Point& l)
  {
    const Tables& tb = GetTables();
    Basis b;
    for (int m = 0; m < Size; ++m)
    {
      const auto& t = tb.Triple[m];
      b[m] = tb.Multiplicity[m] * l[t[0]] * l[t[1]] * l[t[2]];
    }
    return b;
  }

  /// Value at @p l of the polynomials whose coefficients are the columns of @p c.
  template <typename Derived>
  static Eigen::Matrix<double, 1, Derived::ColsAtCompileTime> Evaluate(
    const Eigen::MatrixBase<Derived>& c, const Point& l)
  {
    return BasisAt(l).transpose() * c;
  }

  /**
   * The map c' = M c from the coefficients on this simplex to those on the
   * sub-simplex whose vertices are the columns of @p q (blossoming:
   * c'_{ijk} = F(q_i, q_j, q_k)).
   */
  static Transform SubdivisionMatrix(const Vertices& q) { return MatrixFor(GetTables(), q); }

  /// Vertices (columns, barycentric in the parent) of child @p child of the midpoint subdivision.
  static const Vertices& ChildVertices(int child) { return GetTables().ChildVertices[child]; }
  /// Subdivision matrix of child @p child.
  static const Transform& ChildMatrix(int child) { return GetTables().ChildMatrix[child]; }

private:
  static Transform MatrixFor(const Tables& tb, const Vertices& q)
  {
    Transform mat = Transform::Zero();
    for (int row = 0; row < Size; ++row)
    {
      const auto& t = tb.Triple[row];
      for (int a = 0; a < N; ++a)
      {
        for (int b = 0; b < N; ++b)
        {
          for (int c = 0; c < N; ++c)
          {
            mat(row, tb.Index[a][b][c]) += q(a, t[0]) * q(b, t[1]) * q(c, t[2]);
          }
        }
      }
    }
    return mat;
  }

  static Tables BuildTables()
  {
    Tables tb;
    int m = 0;
    for (int i = 0; i < N; ++i)
    {
      for (int j = i; j < N; ++j)
      {
        for (int k = j; k < N; ++k)
        {
          tb.Triple[m] = { i, j, k };
          tb.Multiplicity[m] = (i == j && j == k) ? 1.0 : (i == j || j == k) ? 3.0 : 6.0;
          const int perm[6][3] = { { i, j, k }, { i, k, j }, { j, i, k }, { j, k, i }, { k, i, j },
            { k, j, i } };
          for (const auto& p : perm)
          {
            tb.Index[p[0]][p[1]][p[2]] = m;
          }
          ++m;
        }
      }
    }
    // Midpoint subdivision. Points as barycentric columns.
    auto corner = [](int i) {
      Point p = Point::Zero();
      p[i] = 1.0;
      return p;
    };
    auto mid = [&](int i, int j) -> Point { return 0.5 * (corner(i) + corner(j)); };
    std::array<std::array<Point, N>, NumberOfChildren> children;
    if constexpr (N == 3)
    {
      children[0] = { corner(0), mid(0, 1), mid(0, 2) };
      children[1] = { mid(0, 1), corner(1), mid(1, 2) };
      children[2] = { mid(0, 2), mid(1, 2), corner(2) };
      children[3] = { mid(1, 2), mid(0, 2), mid(0, 1) };
    }
    else
    {
      children[0] = { corner(0), mid(0, 1), mid(0, 2), mid(0, 3) };
      children[1] = { mid(0, 1), corner(1), mid(1, 2), mid(1, 3) };
      children[2] = { mid(0, 2), mid(1, 2), corner(2), mid(2, 3) };
      children[3] = { mid(0, 3), mid(1, 3), mid(2, 3), corner(3) };
      // The octahedron m01 m02 m03 m12 m13 m23 cut along the diagonal m02-m13;
      // its equator m01 - m03 - m23 - m12 gives the other vertex pairs.
      children[4] = { mid(0, 2), mid(1, 3), mid(0, 1), mid(0, 3) };
      children[5] = { mid(0, 2), mid(1, 3), mid(0, 3), mid(2, 3) };
      children[6] = { mid(0, 2), mid(1, 3), mid(2, 3), mid(1, 2) };
      children[7] = { mid(0, 2), mid(1, 3), mid(1, 2), mid(0, 1) };
    }
    for (int c = 0; c < NumberOfChildren; ++c)
    {
      for (int v = 0; v < N; ++v)
      {
        tb.ChildVertices[c].col(v) = children[c][v];
      }
    }
    // The child matrices need the index tables, which are complete now.
    for (int c = 0; c < NumberOfChildren; ++c)
    {
      tb.ChildMatrix[c] = MatrixFor(tb, tb.ChildVertices[c]);
    }
    return tb;
  }
};

using CubicTriangle = CubicSimplex<3>;
using CubicTetrahedron = CubicSimplex<4>;

} // namespace bernstein
} // namespace tensorscope

#endif
