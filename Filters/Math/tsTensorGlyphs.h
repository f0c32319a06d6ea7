/**
 * @file tsTensorGlyphs.h
 * @brief Tensor glyph shapes of thesis 6.3 ("Glyphs", Fig. 6.6): the traceless
 * superquadric glyph and, for comparison, ellipsoids, boxes and Kindlmann's
 * superquadrics, as one parametric surface that the CPU filter
 * (vtkTracelessSuperquadricGlyphs) and the GPU mapper's vertex shader
 * (vtkTracelessGlyphMapper) evaluate with the same formula.
 *
 * VTK-free. Every glyph is a superquadric in a local frame (columns of
 * GlyphShape::Frame, a rotation):
 *   F(q) = (|qx|^(2/alpha) + |qy|^(2/alpha))^(alpha/beta) + |qz|^(2/beta) = 1
 * scaled by the radii along the local axes; local z is the superquadric's
 * axis, alpha the roundness of its cross-section, beta of its profile
 * (1: round, -> 0: square). alpha, beta <= 1 keep it convex. F is
 * homogeneous of degree 2/beta, so a unit direction d of a shared sphere grid
 * maps to the surface point q = d F(d)^(-beta/2) (radial parametrisation:
 * vertices spread over flat faces and round parts alike); the normal is
 * diag(1/radii) grad F(q) in the local frame.
 *
 * The traceless superquadric glyph (our reading of 6.3 and Fig. 6.6). With
 * mu the eigenvalues (of the deviator when the trace is removed), radii
 * proportional to |mu_i| along the eigenvectors e_i and the lune coordinate
 * s = LuneTheta in [-1, 1] (-1 linear degenerate, 0 neutral, +1 planar
 * degenerate, tsTensorInvariants.h):
 * - s = -1: a cylinder around e1 (round cross-section alpha = 1, flat caps
 *   beta = EdgeSharpness): for the deviator mu ~ (2, -1, -1) it is twice as
 *   long as wide;
 * - s = 0: radii (1, 0, 1) and a coin with normal e2 (cylinder around e2,
 *   alpha = 1 in the e1-e3 plane): the flat neutral disk;
 * - in between the cross-section squares off (alpha decreases linearly in s)
 *   until alpha = beta at s = -1/2, a box with rounded corners and edges that
 *   is the same for either choice of axis, where the axis switches from e1
 *   to e2; then alpha grows again to the round coin: the shape is continuous
 *   in s (in the Hausdorff distance);
 * - the planar side mirrors it with e3 in place of e1: since |mu| is the same
 *   for mu and -mu, a planar tensor's glyph is the linear glyph of -T with e1
 *   and e3 swapped (symmetry between linear and planar tensors).
 * A floor on the radii (MinimumRadius times the largest) keeps the neutral
 * disk and thin boxes visible. Colors (Fig. 6.6 caption, DESIGN.md): the body
 * is linear / planar / neutral colored (a blend across |s| < NeutralWidth so
 * the color is continuous too); bands mark the faces whose eigenvalues share
 * a sign: linear tensors (mu2, mu3 < 0) carry a band around e1 across the e2
 * and e3 faces (the "loop around the middle" of the degenerate cylinder),
 * planar tensors (mu1, mu2 > 0) a band around e3, and near-neutral tensors
 * both (the two loops of the disk).
 */
#ifndef tsTensorGlyphs_h
#define tsTensorGlyphs_h

#include "tsTensorInvariants.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace tensorscope
{

/// Glyph families of Fig. 6.6 (rows 1-4).
enum class GlyphType : int
{
  TracelessSuperquadric = 0, ///< thesis 6.3 (row 4)
  Superquadric = 1,          ///< Kindlmann's superquadric (row 3)
  Ellipsoid = 2,             ///< row 1
  Box = 3                    ///< row 2
};

/// Options of the glyph shape.
struct GlyphOptions
{
  GlyphType Type = GlyphType::TracelessSuperquadric;
  /// Use the deviator (the trace removed, Fig. 6.6 row 4) instead of the tensor.
  bool Traceless = true;
  /// Profile roundness beta of the traceless superquadric (the rounding of its
  /// edges); also the sharpness of Box glyphs' edges is EdgeSharpness / 2.
  double EdgeSharpness = 0.3;
  /// Kindlmann's sharpness gamma (Superquadric glyphs).
  double Gamma = 3.0;
  /// Smallest radius relative to the largest (thickness of flat glyphs).
  double MinimumRadius = 0.1;
  /// Width of the neutral color blend in the lune coordinate |s|.
  double NeutralWidth = 0.1;
  /// Half width of the bands relative to the glyph's radius along the axis.
  double BandWidth = 0.15;
  /// Size: radii = ScaleFactor |mu_i| with ScaleByMagnitude (clamped so the
  /// largest radius is at most MaxRadius when ClampScaling), else
  /// ScaleFactor |mu_i| / max|mu|.
  double ScaleFactor = 1.0;
  bool ScaleByMagnitude = true;
  bool ClampScaling = false;
  double MaxRadius = 1.0;
};

/// One glyph: frame, radii, exponents and color parameters.
struct GlyphShape
{
  /// False when the glyph has no shape (zero tensor, or zero deviator when
  /// the trace is removed) or the tensor is not finite: no glyph is drawn.
  bool Valid = false;
  /// Columns: local x, y, z axes (a rotation, det = +1); local z is the axis.
  Matrix3 Frame = Matrix3::Identity();
  Vector3 Radii = Vector3::Ones();
  double Alpha = 1.0; ///< cross-section roundness
  double Beta = 1.0;  ///< profile roundness
  /// Lune coordinate s used for shape and color (-1 linear .. +1 planar).
  double Lune = 0.0;
  /// Local axis index (0, 1, 2) of e1 and of e3, for the bands.
  int MajorAxis = 2;
  int MinorAxis = 0;
  /// Band weights (0 or 1): the linear band around e1, the planar around e3.
  double LinearBand = 0.0;
  double PlanarBand = 0.0;
  /// Body color blend: -1 linear color, 0 neutral, +1 planar color.
  double ColorBlend = 0.0;
  /// Invariants of the tensor (not of the deviator).
  TensorInvariants Invariants;
};

namespace glyph_detail
{
inline double Clamp01(double x)
{
  return std::clamp(x, 0.0, 1.0);
}

/// (|a|^p + |b|^p)^(1/p) for p >= 2 without overflow: max (1 + (min/max)^p)^(1/p).
inline double PNorm2(double a, double b, double p)
{
  a = std::abs(a);
  b = std::abs(b);
  const double hi = std::max(a, b);
  if (hi == 0.0)
  {
    return 0.0;
  }
  const double lo = std::min(a, b);
  return hi * std::pow(1.0 + std::pow(lo / hi, p), 1.0 / p);
}

/// Frame whose local (x, y, z) are the eigenvectors (e[i], e[j], e[k]) for a
/// cyclic (i, j, k): a rotation whenever e is one.
inline Matrix3 CyclicFrame(const Matrix3& e, int axis)
{
  Matrix3 f;
  f.col(2) = e.col(axis);
  f.col(0) = e.col((axis + 1) % 3);
  f.col(1) = e.col((axis + 2) % 3);
  return f;
}

/// Local index of eigenvector @p eig in CyclicFrame(e, axis).
inline int LocalIndex(int axis, int eig)
{
  if (eig == axis)
  {
    return 2;
  }
  return eig == (axis + 1) % 3 ? 0 : 1;
}
} // namespace glyph_detail

/// Smallest exponent used (keeps powers finite in float on the GPU).
constexpr double GlyphMinimumExponent = 0.05;

/**
 * The glyph of tensor @p t (any 3x3; its symmetric part is used). Not valid
 * for non-finite tensors and for zero (used) tensors: the zero tensor, and
 * isotropic tensors when the trace is removed. An isotropic tensor with its
 * trace is a sphere.
 */
inline GlyphShape ComputeGlyph(const Matrix3& t, const GlyphOptions& o)
{
  using namespace glyph_detail;
  GlyphShape g;
  if (!t.allFinite())
  {
    return g;
  }
  g.Invariants = ComputeInvariants(t);
  const TensorInvariants& inv = g.Invariants;
  const Matrix3& e = inv.Eigen.Vectors;
  Vector3 mu = inv.Eigen.Values;
  if (o.Traceless)
  {
    mu -= Vector3::Constant(mu.sum() / 3.0);
  }
  const Vector3 absMu = mu.cwiseAbs();
  const double largest = absMu.maxCoeff();
  double size = o.ScaleFactor;
  if (o.ScaleByMagnitude)
  {
    size *= largest;
    if (o.ClampScaling)
    {
      size = std::min(size, o.MaxRadius);
    }
  }
  if (!(largest > 0.0) || !(size > 0.0) || !std::isfinite(size))
  {
    return g; // zero (used) tensor: no shape to show
  }
  const double minRadius = std::clamp(o.MinimumRadius, 1e-3, 1.0);
  Vector3 rel = absMu / largest;
  for (int i = 0; i < 3; ++i)
  {
    rel[i] = std::max(rel[i], minRadius);
  }
  // Lune coordinate: shape class of the deviator (same for T and its deviator).
  const double s = inv.LuneTheta;
  g.Lune = s;
  const double beta0 = std::clamp(o.EdgeSharpness, GlyphMinimumExponent, 1.0);

  int axis = 2; // eigenvector index along the local z axis
  double alpha = 1.0, beta = 1.0;
  switch (o.Type)
  {
    case GlyphType::TracelessSuperquadric:
    {
      // v in [0, 1]: 0 degenerate, 1 neutral, on either side of the lune.
      const double v = 1.0 - std::abs(s);
      const int end = s <= 0.0 ? 0 : 2; // e1 for linear, e3 for planar
      beta = beta0;
      if (v <= 0.5)
      {
        axis = end;
        alpha = 1.0 - (1.0 - beta0) * (2.0 * v);
      }
      else
      {
        axis = 1;
        alpha = beta0 + (1.0 - beta0) * (2.0 * v - 1.0);
      }
      break;
    }
    case GlyphType::Superquadric:
    {
      // Kindlmann (2004): cl, cp of |lambda| sorted (Westin), gamma sharpness.
      Vector3 l = absMu;
      std::array<int, 3> order = { 0, 1, 2 };
      std::sort(order.begin(), order.end(), [&](int i, int j) { return l[i] > l[j]; });
      const double sum = l.sum();
      const double l1 = l[order[0]], l2 = l[order[1]], l3 = l[order[2]];
      const double cl = sum > 0.0 ? (l1 - l2) / sum : 0.0;
      const double cp = sum > 0.0 ? 2.0 * (l2 - l3) / sum : 0.0;
      const double gamma = std::max(o.Gamma, 0.0);
      if (cl >= cp)
      {
        axis = order[0];
        alpha = std::pow(1.0 - cp, gamma);
        beta = std::pow(1.0 - cl, gamma);
      }
      else
      {
        axis = order[2];
        alpha = std::pow(1.0 - cl, gamma);
        beta = std::pow(1.0 - cp, gamma);
      }
      break;
    }
    case GlyphType::Ellipsoid:
      axis = 2;
      alpha = beta = 1.0;
      break;
    case GlyphType::Box:
      axis = 2;
      alpha = beta = std::max(GlyphMinimumExponent, beta0 / 2.0);
      break;
  }
  g.Alpha = std::clamp(alpha, GlyphMinimumExponent, 1.0);
  g.Beta = std::clamp(beta, GlyphMinimumExponent, 1.0);
  g.Frame = CyclicFrame(e, axis);
  for (int c = 0; c < 3; ++c)
  {
    // local c is eigenvector (axis + 1 + c) % 3 for c = 0, 1 and axis for c = 2
    const int eig = c == 2 ? axis : (axis + 1 + c) % 3;
    g.Radii[c] = size * rel[eig];
  }
  g.MajorAxis = LocalIndex(axis, 0);
  g.MinorAxis = LocalIndex(axis, 2);
  // Colors: the body blends to neutral within NeutralWidth of s = 0.
  const double w = o.NeutralWidth > 0.0 ? Clamp01(std::abs(s) / o.NeutralWidth) : 1.0;
  g.ColorBlend = s < 0.0 ? -w : (s > 0.0 ? w : 0.0);
  g.LinearBand = s <= o.NeutralWidth ? 1.0 : 0.0;
  g.PlanarBand = s >= -o.NeutralWidth ? 1.0 : 0.0;
  if (inv.Eigen.Values[0] - inv.Eigen.Values[2] <= 0.0)
  {
    g.LinearBand = g.PlanarBand = 0.0; // isotropic: no eigenvectors to mark
  }
  g.Valid = true;
  return g;
}

/// Unit superquadric point on the ray of direction @p d (any nonzero vector).
inline Vector3 SuperquadricPoint(const Vector3& d, double alpha, double beta)
{
  using namespace glyph_detail;
  // F(d)^(beta/2) = ||(||(dx, dy)||_(2/alpha), dz)||_(2/beta).
  const double r = PNorm2(d[0], d[1], 2.0 / alpha);
  const double f = PNorm2(r, d[2], 2.0 / beta);
  return d / f;
}

/// Outward gradient direction of F at the unit superquadric point @p q (unnormalised).
inline Vector3 SuperquadricGradient(const Vector3& q, double alpha, double beta)
{
  const double ax = std::abs(q[0]), ay = std::abs(q[1]), az = std::abs(q[2]);
  // r = (|x|^(2/a) + |y|^(2/a))^(a/2) <= ~1.4; dF/dx ~ r^(2/b - 2/a) |x|^(2/a - 1).
  const double r = glyph_detail::PNorm2(ax, ay, 2.0 / alpha);
  Vector3 n;
  if (r > 0.0)
  {
    const double common = std::pow(r, 2.0 / beta - 1.0);
    n[0] = std::copysign(common * std::pow(ax / r, 2.0 / alpha - 1.0), q[0]);
    n[1] = std::copysign(common * std::pow(ay / r, 2.0 / alpha - 1.0), q[1]);
  }
  else
  {
    n[0] = n[1] = 0.0;
  }
  n[2] = std::copysign(std::pow(az, 2.0 / beta - 1.0), q[2]);
  return n;
}

/// World position (relative to the glyph center) and unit normal of the glyph
/// for the unit direction @p d of the shared sphere grid.
inline void EvaluateGlyph(const GlyphShape& g, const Vector3& d, Vector3& point, Vector3& normal)
{
  const Vector3 q = SuperquadricPoint(d, g.Alpha, g.Beta);
  point = g.Frame * q.cwiseProduct(g.Radii);
  Vector3 n = g.Frame * SuperquadricGradient(q, g.Alpha, g.Beta).cwiseQuotient(g.Radii);
  const double len = n.norm();
  normal = len > 0.0 ? Vector3(n / len) : Vector3(g.Frame.col(2));
}

/// Band weight (0 or 1) of the unit superquadric point @p q: on the linear band
/// (|q along e1| < BandWidth) or the planar band (|q along e3| < BandWidth).
/// Returns -1 for the linear band, +1 for the planar band, 0 for none.
inline int GlyphBand(const GlyphShape& g, const Vector3& q, double bandWidth)
{
  if (g.LinearBand > 0.0 && std::abs(q[g.MajorAxis]) < bandWidth)
  {
    return -1;
  }
  if (g.PlanarBand > 0.0 && std::abs(q[g.MinorAxis]) < bandWidth)
  {
    return 1;
  }
  return 0;
}

/// Colors of the glyphs (RGB in [0, 1]): linear, planar, neutral and how much
/// of white the body holds (the bands are saturated).
struct GlyphPalette
{
  Vector3 Linear = Vector3(0.13, 0.70, 0.20);
  Vector3 Planar = Vector3(0.85, 0.16, 0.12);
  Vector3 Neutral = Vector3(0.55, 0.55, 0.55);
  double Lightness = 0.45;
};

/// Body color: the neutral color blended towards the linear or planar one.
inline Vector3 GlyphBodyColor(const GlyphShape& g, const GlyphPalette& p)
{
  const double w = std::abs(g.ColorBlend);
  const Vector3 side = g.ColorBlend < 0.0 ? p.Linear : p.Planar;
  const Vector3 c = (1.0 - w) * p.Neutral + w * side;
  return (1.0 - p.Lightness) * c + p.Lightness * Vector3::Ones();
}

/// Color of a point with band value @p band (GlyphBand).
inline Vector3 GlyphPointColor(const GlyphShape& g, const GlyphPalette& p, int band)
{
  return band < 0 ? p.Linear : (band > 0 ? p.Planar : GlyphBodyColor(g, p));
}

/// The shared (theta, phi) sphere grid: unit directions, theta (around z) in
/// [0, 2 pi) with @p thetaResolution columns, phi in [0, pi] with
/// @p phiResolution + 1 rows (the poles repeated per column, so every
/// quad is regular). Triangles index the directions (counter-clockwise seen
/// from outside).
struct GlyphGrid
{
  std::vector<Vector3> Directions;
  std::vector<std::array<int, 3>> Triangles;
  int ThetaResolution = 0;
  int PhiResolution = 0;
  /// Octant symmetry: Directions[v] = Signs[v] * Unique[Canonical[v]]
  /// (componentwise, exactly), Unique holding the distinct |directions|. Since
  /// a glyph is symmetric under reflections of its local axes, the points and
  /// normals of the Unique directions give all others by sign flips.
  std::vector<Vector3> Unique;
  std::vector<int> Canonical;
  std::vector<Vector3> Signs;
};

inline GlyphGrid MakeGlyphGrid(int thetaResolution, int phiResolution)
{
  GlyphGrid grid;
  thetaResolution = std::max(3, thetaResolution);
  phiResolution = std::max(2, phiResolution);
  grid.ThetaResolution = thetaResolution;
  grid.PhiResolution = phiResolution;
  const double pi = 3.14159265358979323846;
  for (int j = 0; j <= phiResolution; ++j)
  {
    const double phi = pi * j / phiResolution;
    for (int i = 0; i < thetaResolution; ++i)
    {
      const double theta = 2.0 * pi * i / thetaResolution;
      grid.Directions.emplace_back(
        std::sin(phi) * std::cos(theta), std::sin(phi) * std::sin(theta), std::cos(phi));
    }
  }
  // Distinct |directions| (to 1e-12: mirrored angles round differently).
  std::map<std::array<long long, 3>, int> seen;
  grid.Canonical.resize(grid.Directions.size());
  grid.Signs.resize(grid.Directions.size());
  for (std::size_t v = 0; v < grid.Directions.size(); ++v)
  {
    const Vector3 d = grid.Directions[v];
    const Vector3 a = d.cwiseAbs();
    const std::array<long long, 3> key = { std::llround(a[0] * 1e12), std::llround(a[1] * 1e12),
      std::llround(a[2] * 1e12) };
    auto found = seen.find(key);
    if (found == seen.end())
    {
      found = seen.emplace(key, static_cast<int>(grid.Unique.size())).first;
      grid.Unique.push_back(a);
    }
    grid.Canonical[v] = found->second;
    grid.Signs[v] = Vector3(d[0] < 0.0 ? -1.0 : 1.0, d[1] < 0.0 ? -1.0 : 1.0, d[2] < 0.0 ? -1.0 : 1.0);
    grid.Directions[v] = grid.Signs[v].cwiseProduct(grid.Unique[found->second]);
  }
  auto id = [&](int i, int j) { return j * thetaResolution + (i % thetaResolution); };
  for (int j = 0; j < phiResolution; ++j)
  {
    for (int i = 0; i < thetaResolution; ++i)
    {
      // phi grows downwards from the north pole: (i, j), (i, j+1), (i+1, j+1)
      // is counter-clockwise seen from outside.
      if (j > 0)
      {
        grid.Triangles.push_back({ id(i, j), id(i, j + 1), id(i + 1, j) });
      }
      if (j < phiResolution - 1)
      {
        grid.Triangles.push_back({ id(i + 1, j), id(i, j + 1), id(i + 1, j + 1) });
      }
    }
  }
  return grid;
}

/// Surface points of the glyph over @p grid (relative to its center).
inline std::vector<Vector3> GlyphSurfacePoints(const GlyphShape& g, const GlyphGrid& grid)
{
  std::vector<Vector3> pts;
  pts.reserve(grid.Directions.size());
  Vector3 p, n;
  for (const Vector3& d : grid.Directions)
  {
    EvaluateGlyph(g, d, p, n);
    pts.push_back(p);
  }
  return pts;
}

} // namespace tensorscope

#endif
