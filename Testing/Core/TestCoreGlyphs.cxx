// Unit tests of tsTensorGlyphs.h (thesis 6.3 "Glyphs", Fig. 6.6): the glyph's
// principal axes are the tensor's eigenvectors (measured on the generated
// surface points), the shape changes continuously along the lune (Hausdorff
// distance of glyphs of nearby tensors), glyphs are convex, linear and
// planar tensors give mirrored glyphs, and degenerate, zero and NaN tensors
// are well defined.
#include "tsTensorGlyphs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace ts = tensorscope;
using ts::Matrix3;
using ts::Vector3;

namespace
{

const double Pi = 3.14159265358979323846;

Matrix3 RandomRotation(std::mt19937_64& rng)
{
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q.toRotationMatrix();
}

/// Tensor R diag(l) R^T.
Matrix3 Tensor(const Matrix3& r, const Vector3& l)
{
  return r * l.asDiagonal() * r.transpose();
}

/// Traceless eigenvalues of unit norm at lune coordinate s in [-1, 1]
/// (s = (b - a) / (a + b) with the gaps a = l1 - l2, b = l2 - l3).
Vector3 LuneEigenvalues(double s)
{
  const double a = 1.0 - s, b = 1.0 + s; // a + b = 2
  Vector3 l(a + b, b, 0.0);              // l1 - l2 = a, l2 - l3 = b
  l -= Vector3::Constant(l.sum() / 3.0);
  return l / l.norm();
}

/// Radial distance from @p p (relative to the glyph center) to the surface of
/// @p g: an upper bound of the Euclidean distance.
double RadialDistance(const ts::GlyphShape& g, const Vector3& p)
{
  const Vector3 u = (g.Frame.transpose() * p).cwiseQuotient(g.Radii);
  const double r = ts::glyph_detail::PNorm2(u[0], u[1], 2.0 / g.Alpha);
  const double f = ts::glyph_detail::PNorm2(r, u[2], 2.0 / g.Beta); // F(u)^(beta/2)
  return f > 0.0 ? p.norm() * std::abs(1.0 - 1.0 / f) : p.norm();
}

/// Upper bound of the Hausdorff distance of two glyph surfaces (vertices of
/// each measured radially to the other's exact surface).
double Hausdorff(const ts::GlyphShape& a, const ts::GlyphShape& b, const ts::GlyphGrid& grid)
{
  double h = 0.0;
  for (const Vector3& p : ts::GlyphSurfacePoints(a, grid))
  {
    h = std::max(h, RadialDistance(b, p));
  }
  for (const Vector3& p : ts::GlyphSurfacePoints(b, grid))
  {
    h = std::max(h, RadialDistance(a, p));
  }
  return h;
}

ts::GlyphOptions Options(ts::GlyphType type, bool traceless = true)
{
  ts::GlyphOptions o;
  o.Type = type;
  o.Traceless = traceless;
  return o;
}

const ts::GlyphType AllTypes[] = { ts::GlyphType::TracelessSuperquadric,
  ts::GlyphType::Superquadric, ts::GlyphType::Ellipsoid, ts::GlyphType::Box };

} // namespace

// The vertex set is symmetric under reflections of the local axes (even theta
// and phi resolutions), so its second moments are diagonal in the glyph's
// frame; the glyph's principal axes must then be the eigenvectors, and its
// extent along e_i must be ScaleFactor |mu_i| (with ScaleByMagnitude).
TEST(GlyphCore, PrincipalAxesAreEigenvectors)
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const ts::GlyphGrid grid = ts::MakeGlyphGrid(32, 16);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial)
  {
    const Matrix3 rot = RandomRotation(rng);
    Vector3 l(u(rng), u(rng), u(rng));
    const Matrix3 t = Tensor(rot, l);
    for (ts::GlyphType type : AllTypes)
    {
      for (bool traceless : { true, false })
      {
        ts::GlyphOptions o = Options(type, traceless);
        o.MinimumRadius = 1e-3;
        const ts::GlyphShape g = ts::ComputeGlyph(t, o);
        ASSERT_TRUE(g.Valid);
        EXPECT_NEAR(g.Frame.determinant(), 1.0, 1e-12);
        const Matrix3& e = g.Invariants.Eigen.Vectors;
        Vector3 mu = g.Invariants.Eigen.Values;
        if (traceless)
        {
          mu -= Vector3::Constant(mu.sum() / 3.0);
        }
        const auto pts = ts::GlyphSurfacePoints(g, grid);
        Matrix3 c = Matrix3::Zero();
        Vector3 extent = Vector3::Zero();
        for (const Vector3& p : pts)
        {
          c += p * p.transpose();
          extent = extent.cwiseMax((e.transpose() * p).cwiseAbs());
        }
        // Moments in the eigenbasis are diagonal.
        const Matrix3 ce = e.transpose() * c * e;
        const double scale = ce.diagonal().cwiseAbs().maxCoeff();
        for (int i = 0; i < 3; ++i)
        {
          for (int j = 0; j < 3; ++j)
          {
            if (i != j)
            {
              EXPECT_LT(std::abs(ce(i, j)), 1e-9 * scale) << "trial " << trial;
            }
          }
        }
        // Principal axes of the point cloud, where its moments are distinct.
        Eigen::SelfAdjointEigenSolver<Matrix3> pca(c);
        const Vector3 m = pca.eigenvalues();
        if (m[1] - m[0] > 1e-3 * m[2] && m[2] - m[1] > 1e-3 * m[2])
        {
          for (int k = 0; k < 3; ++k)
          {
            const double best = (e.transpose() * pca.eigenvectors().col(k)).cwiseAbs().maxCoeff();
            EXPECT_GT(best, 1.0 - 1e-6) << "trial " << trial;
          }
          ++checked;
        }
        // Extents along the eigenvectors are the radii ScaleFactor |mu_i|.
        for (int i = 0; i < 3; ++i)
        {
          const double expected = std::max(std::abs(mu[i]), 1e-3 * mu.cwiseAbs().maxCoeff());
          EXPECT_NEAR(extent[i], expected, 1e-9 * mu.cwiseAbs().maxCoeff()) << "trial " << trial;
        }
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

// Along the lune (s from linear degenerate -1 to planar degenerate +1, unit
// traceless tensors in a fixed random frame), glyphs of nearby tensors are
// close: Hausdorff distance at most a few times the step, and no jump where
// the traceless superquadric switches its axis (s = -1/2, 0, +1/2).
TEST(GlyphCore, ContinuousAlongTheLune)
{
  std::mt19937_64 rng(11);
  const Matrix3 rot = RandomRotation(rng);
  const ts::GlyphGrid grid = ts::MakeGlyphGrid(48, 24);
  for (ts::GlyphType type : AllTypes)
  {
    const ts::GlyphOptions o = Options(type);
    const int steps = 200;
    const double ds = 2.0 / steps;
    double worst = 0.0;
    // Boxes are the one family that is not continuous at degenerate tensors
    // (their square cross-section follows the undefined eigenvectors, the
    // reason for superquadrics, Fig. 6.6): they are measured inside the lune.
    const int skip = type == ts::GlyphType::Box ? 1 : 0;
    ts::GlyphShape previous = ts::ComputeGlyph(Tensor(rot, LuneEigenvalues(-1.0 + skip * ds)), o);
    for (int k = 1 + skip; k <= steps - skip; ++k)
    {
      const double s = -1.0 + k * ds;
      const ts::GlyphShape g = ts::ComputeGlyph(Tensor(rot, LuneEigenvalues(s)), o);
      ASSERT_TRUE(g.Valid);
      worst = std::max(worst, Hausdorff(previous, g, grid));
      previous = g;
    }
    std::cout << "type " << int(type) << ": largest Hausdorff distance per lune step " << ds
              << ": " << worst << "\n";
    EXPECT_LT(worst, 6.0 * ds) << "type " << int(type);
  }
  // No jump across the switches of the traceless superquadric.
  const ts::GlyphOptions o = Options(ts::GlyphType::TracelessSuperquadric);
  for (double s0 : { -0.5, 0.0, 0.5 })
  {
    const double eps = 1e-7;
    const ts::GlyphShape a = ts::ComputeGlyph(Tensor(rot, LuneEigenvalues(s0 - eps)), o);
    const ts::GlyphShape b = ts::ComputeGlyph(Tensor(rot, LuneEigenvalues(s0 + eps)), o);
    EXPECT_LT(Hausdorff(a, b, grid), 1e-5) << "at s = " << s0;
  }
}

// The thesis' shapes at the five tensors of Fig. 6.6 (traceless superquadric).
TEST(GlyphCore, TracelessShapesOfFigure66)
{
  const ts::GlyphOptions o = Options(ts::GlyphType::TracelessSuperquadric);
  // Linear degenerate: cylinder around e1 (round cross-section, flat caps), length 2 x diameter.
  ts::GlyphShape g = ts::ComputeGlyph(Vector3(3, 1, 1).asDiagonal().toDenseMatrix(), o);
  ASSERT_TRUE(g.Valid);
  EXPECT_NEAR(std::abs(g.Frame.col(2).dot(Vector3::UnitX())), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(g.Alpha, 1.0);
  EXPECT_DOUBLE_EQ(g.Beta, o.EdgeSharpness);
  EXPECT_NEAR(g.Radii[2], 2.0 * g.Radii[0], 1e-12);
  EXPECT_NEAR(g.Radii[0], g.Radii[1], 1e-12);
  EXPECT_EQ(g.LinearBand, 1.0);
  EXPECT_EQ(g.PlanarBand, 0.0);
  EXPECT_EQ(g.ColorBlend, -1.0);
  // Neutral: flat disk with normal e2, both bands, neutral color.
  g = ts::ComputeGlyph(Vector3(3, 2, 1).asDiagonal().toDenseMatrix(), o);
  EXPECT_NEAR(std::abs(g.Frame.col(2).dot(Vector3::UnitY())), 1.0, 1e-12);
  EXPECT_NEAR(g.Alpha, 1.0, 1e-12);
  EXPECT_NEAR(g.Radii[2], o.MinimumRadius * g.Radii[0], 1e-12);
  EXPECT_NEAR(g.Radii[0], g.Radii[1], 1e-12);
  EXPECT_EQ(g.LinearBand, 1.0);
  EXPECT_EQ(g.PlanarBand, 1.0);
  EXPECT_NEAR(g.ColorBlend, 0.0, 1e-12);
  // Planar degenerate: cylinder around e3.
  g = ts::ComputeGlyph(Vector3(3, 3, 1).asDiagonal().toDenseMatrix(), o);
  EXPECT_NEAR(std::abs(g.Frame.col(2).dot(Vector3::UnitZ())), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(g.Alpha, 1.0);
  EXPECT_EQ(g.PlanarBand, 1.0);
  EXPECT_EQ(g.LinearBand, 0.0);
  EXPECT_EQ(g.ColorBlend, 1.0);
  // Anisotropic (s = -1/2): a rounded box, alpha = beta.
  g = ts::ComputeGlyph(Tensor(Matrix3::Identity(), LuneEigenvalues(-0.5)), o);
  EXPECT_NEAR(g.Alpha, g.Beta, 1e-12);
}

// Glyphs are convex even for indefinite tensors: midpoints of surface points
// lie inside (F <= 1).
TEST(GlyphCore, Convex)
{
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const ts::GlyphGrid grid = ts::MakeGlyphGrid(24, 12);
  for (int trial = 0; trial < 40; ++trial)
  {
    const Matrix3 t = Tensor(RandomRotation(rng), Vector3(u(rng), u(rng), u(rng)));
    for (ts::GlyphType type : AllTypes)
    {
      for (bool traceless : { true, false })
      {
        const ts::GlyphShape g = ts::ComputeGlyph(t, Options(type, traceless));
        ASSERT_TRUE(g.Valid);
        const auto pts = ts::GlyphSurfacePoints(g, grid);
        const double size = g.Radii.maxCoeff();
        for (std::size_t i = 0; i < pts.size(); i += 7)
        {
          for (std::size_t j = i + 1; j < pts.size(); j += 5)
          {
            const Vector3 mid = 0.5 * (pts[i] + pts[j]);
            const Vector3 uu = (g.Frame.transpose() * mid).cwiseQuotient(g.Radii);
            const double r = ts::glyph_detail::PNorm2(uu[0], uu[1], 2.0 / g.Alpha);
            const double f = ts::glyph_detail::PNorm2(r, uu[2], 2.0 / g.Beta);
            ASSERT_LE(f, 1.0 + 1e-9) << "trial " << trial << " type " << int(type)
                                      << " size " << size;
          }
        }
      }
    }
  }
}

// T and -T: the same surface, with the linear and planar roles swapped.
TEST(GlyphCore, LinearPlanarSymmetry)
{
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const ts::GlyphGrid grid = ts::MakeGlyphGrid(32, 16);
  for (int trial = 0; trial < 50; ++trial)
  {
    const Matrix3 t = Tensor(RandomRotation(rng), Vector3(u(rng), u(rng), u(rng)));
    const ts::GlyphOptions o = Options(ts::GlyphType::TracelessSuperquadric);
    const ts::GlyphShape a = ts::ComputeGlyph(t, o);
    const ts::GlyphShape b = ts::ComputeGlyph(-t, o);
    ASSERT_TRUE(a.Valid && b.Valid);
    EXPECT_LT(Hausdorff(a, b, grid), 1e-9 * a.Radii.maxCoeff());
    EXPECT_NEAR(a.Lune, -b.Lune, 1e-12);
    EXPECT_NEAR(a.ColorBlend, -b.ColorBlend, 1e-12);
    EXPECT_EQ(a.LinearBand, b.PlanarBand);
    EXPECT_EQ(a.PlanarBand, b.LinearBand);
  }
}

// Normals: unit, outward, perpendicular to the surface (finite differences).
TEST(GlyphCore, Normals)
{
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 30; ++trial)
  {
    const Matrix3 t = Tensor(RandomRotation(rng), Vector3(u(rng), u(rng), u(rng)));
    for (ts::GlyphType type : AllTypes)
    {
      const ts::GlyphShape g = ts::ComputeGlyph(t, Options(type));
      for (int k = 0; k < 50; ++k)
      {
        Vector3 d(u(rng), u(rng), u(rng));
        d.normalize();
        Vector3 p, n;
        ts::EvaluateGlyph(g, d, p, n);
        ASSERT_TRUE(p.allFinite() && n.allFinite());
        EXPECT_NEAR(n.norm(), 1.0, 1e-12);
        EXPECT_GT(n.dot(p), 0.0);
        // Tangents from two nearby directions.
        const double h = 1e-6;
        const Vector3 t1 = d.unitOrthogonal();
        const Vector3 t2 = d.cross(t1);
        Vector3 p1, p2, n1;
        ts::EvaluateGlyph(g, (d + h * t1).normalized(), p1, n1);
        ts::EvaluateGlyph(g, (d + h * t2).normalized(), p2, n1);
        const Vector3 c = (p1 - p).cross(p2 - p);
        if (c.norm() > 1e-16)
        {
          EXPECT_GT(std::abs(c.normalized().dot(n)), 0.999) << "type " << int(type);
        }
      }
    }
  }
}

// Degenerate, isotropic, zero and NaN tensors are well defined.
TEST(GlyphCore, SpecialTensors)
{
  const ts::GlyphOptions o = Options(ts::GlyphType::TracelessSuperquadric);
  EXPECT_FALSE(ts::ComputeGlyph(Matrix3::Zero(), o).Valid);
  EXPECT_FALSE(ts::ComputeGlyph(2.0 * Matrix3::Identity(), o).Valid); // zero deviator
  Matrix3 nan = Matrix3::Identity();
  nan(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ts::ComputeGlyph(nan, o).Valid);
  Matrix3 inf = Matrix3::Identity();
  inf(2, 2) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(ts::ComputeGlyph(inf, o).Valid);
  // Without magnitude scaling: an isotropic tensor (with its trace) is a
  // sphere of radius ScaleFactor without bands; the zero tensor has no glyph.
  ts::GlyphOptions fixed = Options(ts::GlyphType::Ellipsoid, false);
  fixed.ScaleByMagnitude = false;
  ts::GlyphShape g = ts::ComputeGlyph(2.0 * Matrix3::Identity(), fixed);
  ASSERT_TRUE(g.Valid);
  EXPECT_NEAR(g.Radii[0], 1.0, 1e-12);
  EXPECT_NEAR(g.Radii[2], 1.0, 1e-12);
  EXPECT_EQ(g.LinearBand + g.PlanarBand, 0.0);
  EXPECT_FALSE(ts::ComputeGlyph(Matrix3::Zero(), fixed).Valid);
  // Clamping: the largest radius is at most MaxRadius.
  ts::GlyphOptions clamped = o;
  clamped.ClampScaling = true;
  clamped.MaxRadius = 0.25;
  g = ts::ComputeGlyph(Vector3(30, 10, 1).asDiagonal().toDenseMatrix(), clamped);
  EXPECT_NEAR(g.Radii.maxCoeff(), 0.25, 1e-12);
  // Degenerate tensors in arbitrary frames: finite points, unit normals.
  std::mt19937_64 rng(1);
  const ts::GlyphGrid grid = ts::MakeGlyphGrid(16, 8);
  for (int k = 0; k < 20; ++k)
  {
    const Matrix3 t = Tensor(RandomRotation(rng), Vector3(1.0, -0.5, -0.5) * (k % 2 ? 1.0 : -1.0));
    for (ts::GlyphType type : AllTypes)
    {
      g = ts::ComputeGlyph(t, Options(type));
      ASSERT_TRUE(g.Valid);
      for (const Vector3& d : grid.Directions)
      {
        Vector3 p, n;
        ts::EvaluateGlyph(g, d, p, n);
        ASSERT_TRUE(p.allFinite() && n.allFinite());
        EXPECT_NEAR(n.norm(), 1.0, 1e-12);
      }
    }
  }
  (void)Pi;
}

// The grid: closed surface (Euler characteristic 2 after merging the poles),
// outward-oriented triangles.
TEST(GlyphCore, Grid)
{
  const ts::GlyphGrid grid = ts::MakeGlyphGrid(12, 6);
  EXPECT_EQ(grid.Directions.size(), std::size_t(12 * 7));
  EXPECT_EQ(grid.Triangles.size(), std::size_t(2 * 12 * 6 - 2 * 12));
  for (const auto& tri : grid.Triangles)
  {
    const Vector3 a = grid.Directions[tri[0]], b = grid.Directions[tri[1]],
                  c = grid.Directions[tri[2]];
    const Vector3 n = (b - a).cross(c - a);
    EXPECT_GT(n.dot(a + b + c), 0.0);
  }
}
