/**
 * @file tsNRoSyStrokes.h
 * @brief The applications of thesis 3.5 on evenly spaced N-RoSy streamlines:
 * pen-and-ink hatching (3.5.1, after Hertzmann and Zorin: hatches follow a
 * 4-RoSy cross field, their density follows the diffuse shading, a second
 * family cross-hatches the dark regions) and the streamline seeds of
 * quad-dominant remeshing (3.5.2, Fig. 3.4 and 3.15: both families of a
 * 4-RoSy field, evenly spaced, with the separatrices of every singularity
 * included). VTK-free, header-only.
 *
 * Placement (Jobard and Lefer, as in tsNRoSyStreamlines.h): seeds at
 * triangle centroids in a fixed pseudo-random order; a seed is used when no
 * sample of a nearly parallel line lies within the separation d(p); a line
 * stops when it comes within TestRatio * d(p) of a nearly parallel sample of
 * another line, or of itself more than 2 d(p) back along its arc (no
 * spirals). "Nearly parallel": within half the angle between line
 * directions (45 degrees for N = 4), so the two families never block each
 * other (hatches of family 0 keep their distance from hatches of any
 * direction, see HatchStrokes). The thesis gives no formula for the hatch density; here
 * d(tone) = dmin + (dmax - dmin) * min(1, tone / white), with the Lambert
 * tone ambient + (1 - ambient) max(0, n.l) interpolated from the vertices.
 */
#ifndef tsNRoSyStrokes_h
#define tsNRoSyStrokes_h

#include "tsNRoSySeparatrices.h"
#include "tsNRoSySingularities.h"
#include "tsNRoSyStreamlines.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <functional>
#include <limits>
#include <unordered_map>
#include <vector>

namespace tensorscope
{

/// Why one end of a stroke ended.
enum class RoSyStrokeEnd
{
  Singularity = 0, ///< at (within the singular radius of) a singularity
  Boundary = 1,    ///< at the mesh boundary
  Separation = 2,  ///< near a parallel line (evenly spaced criterion)
  Tone = 3,        ///< left the tone range of its family (hatching)
  Other = 4        ///< step or length limit, weak field, sharp turn
};

/// One output line.
struct RoSyStroke
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<int> Triangles; ///< per point
  int Family = 0;
  int Seed = -1;          ///< seed triangle (-1 for separatrices)
  int Singularity = -1;   ///< separatrices: index into the singularity list
  bool Separatrix = false;
  RoSyStrokeEnd Ends[2] = { RoSyStrokeEnd::Other, RoSyStrokeEnd::Other }; ///< first point, last point
};

/// Spatial hash of line samples: point, unit tangent, line id, arc position.
class RoSyLineSamples
{
public:
  explicit RoSyLineSamples(double cell)
    : Cell(cell > 0.0 ? cell : 1.0)
  {
  }

  void Add(const Eigen::Vector3d& p, const Eigen::Vector3d& d, int line, double arc)
  {
    Grid[Key(p, 0, 0, 0)].push_back({ p, d, line, arc });
  }

  /// Removes the samples of @p line near the points @p pts.
  void Remove(const std::vector<Eigen::Vector3d>& pts, int line)
  {
    for (const auto& p : pts)
    {
      auto it = Grid.find(Key(p, 0, 0, 0));
      if (it == Grid.end())
        continue;
      auto& v = it->second;
      v.erase(std::remove_if(v.begin(), v.end(), [line](const Sample& s) { return s.Line == line; }), v.end());
    }
  }

  /**
   * True when a sample within @p radius (<= the cell size) has a tangent
   * with |cos| > @p parallel to @p d and belongs to another line, or to line
   * @p self at an arc position more than @p selfGap from @p arc.
   */
  bool Near(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double radius, double parallel, int self = -1,
    double arc = 0.0, double selfGap = std::numeric_limits<double>::infinity()) const
  {
    const double r2 = radius * radius;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
        {
          auto it = Grid.find(Key(p, dx, dy, dz));
          if (it == Grid.end())
            continue;
          for (const Sample& s : it->second)
          {
            if ((s.P - p).squaredNorm() >= r2 || std::abs(s.D.dot(d)) <= parallel)
              continue;
            if (s.Line != self || std::abs(s.Arc - arc) > selfGap)
              return true;
          }
        }
    return false;
  }

  double CellSize() const { return Cell; }

private:
  struct Sample
  {
    Eigen::Vector3d P, D;
    int Line;
    double Arc;
  };
  std::uint64_t Key(const Eigen::Vector3d& p, int dx, int dy, int dz) const
  {
    const auto ix = static_cast<std::int64_t>(std::floor(p.x() / Cell)) + dx;
    const auto iy = static_cast<std::int64_t>(std::floor(p.y() / Cell)) + dy;
    const auto iz = static_cast<std::int64_t>(std::floor(p.z() / Cell)) + dz;
    return (static_cast<std::uint64_t>(ix & 0x1fffff) << 42) | (static_cast<std::uint64_t>(iy & 0x1fffff) << 21) |
      static_cast<std::uint64_t>(iz & 0x1fffff);
  }
  double Cell;
  std::unordered_map<std::uint64_t, std::vector<Sample>> Grid;
};

/// cos of half the angle between neighbouring line directions of an
/// N-RoSy (N/2 directions for even N, N for odd N): the "nearly parallel"
/// threshold.
inline double RoSyParallelCosine(int n)
{
  const int lines = n % 2 == 0 ? n / 2 : n;
  return std::cos(0.5 * RoSyPi / lines);
}

/// The N/2 (even N) or N (odd N) line directions of @p tracer's field at
/// the centroid of @p t, unit 3D vectors in the face plane.
inline std::vector<Eigen::Vector3d> RoSyLineDirections(const RoSyTracer& tracer, int t, double minStrength)
{
  std::vector<Eigen::Vector3d> out;
  const std::complex<double> w = tracer.Value(t, Eigen::Vector3d::Constant(1.0 / 3.0));
  if (!(std::abs(w) > minStrength))
    return out;
  Eigen::Vector3d f1, f2;
  RoSyConnection::FaceFrame(tracer.Mesh, t, f1, f2);
  const int n = tracer.Field.N;
  const int lines = n % 2 == 0 ? n / 2 : n;
  for (int k = 0; k < lines; ++k)
  {
    const double theta = (std::arg(w) + RoSyTwoPi * k) / n;
    out.push_back(std::cos(theta) * f1 + std::sin(theta) * f2);
  }
  return out;
}

/// Options of the shared placement.
struct RoSyPlacementOptions
{
  double TestRatio = 0.5; ///< lines stop at TestRatio * d(p) from parallel lines
  /// Ends within this distance of a singularity count as "at the
  /// singularity"; no samples are kept inside it (separatrices meet there).
  double SingularRadius = 0.0;
  RoSyStreamlineOptions Line;
  int MaximumLines = 100000;
};

/**
 * The evenly spaced placement shared by hatching and remeshing. Rules:
 * Separation(t, l) = d at a point; Allowed(family, t, l): the family may be
 * drawn there (a line stops with RoSyStrokeEnd::Tone where it may not);
 * SeedDirection(family, t, dir): the direction of @p family at the centroid
 * of t (false: no seed). Singularity positions classify ends.
 */
class RoSyStrokePlacer
{
public:
  using SeparationRule = std::function<double(int, const Eigen::Vector3d&)>;
  using AllowedRule = std::function<bool(int, int, const Eigen::Vector3d&)>;
  using SeedRule = std::function<bool(int, int, Eigen::Vector3d&)>;

  RoSyStrokePlacer(const TriangleMesh& mesh, double maximumSeparation, const RoSyPlacementOptions& o,
    std::vector<Eigen::Vector3d> singularPoints = {})
    : Mesh(mesh)
    , Options(o)
    , Samples(std::max(maximumSeparation, 1e-300))
    , SingularPoints(std::move(singularPoints))
  {
  }

  /// Index of the singular point within SingularRadius of @p p, else -1.
  int NearSingularity(const Eigen::Vector3d& p) const
  {
    const double r2 = Options.SingularRadius * Options.SingularRadius;
    for (size_t i = 0; i < SingularPoints.size(); ++i)
      if ((SingularPoints[i] - p).squaredNorm() < r2)
        return static_cast<int>(i);
    return -1;
  }

  /// Adds the samples of a finished line (skipping the singular disks).
  void AddLine(const RoSyStroke& s, int id)
  {
    double arc = 0.0;
    for (size_t i = 0; i < s.Points.size(); ++i)
    {
      if (i > 0)
        arc += (s.Points[i] - s.Points[i - 1]).norm();
      const Eigen::Vector3d d = Tangent(s.Points, i);
      if (d.squaredNorm() > 0.0 && NearSingularity(s.Points[i]) < 0)
        Samples.Add(s.Points[i], d, id, arc);
    }
  }

  /**
   * Traces and adds the separatrix of singularity @p si (position @p s)
   * in direction @p dir (eq. 3.10; incoming: following -S, odd N): from
   * the singularity moved @p offset along dir, it stops (outside its own
   * singularity's disk) where it enters another singularity's disk (end:
   * Singularity, the singular point appended) or comes within TestRatio *
   * @p separation of a parallel line or of itself further back
   * (Separation); otherwise the trace's termination decides. The first
   * point is the singularity.
   */
  void AddSeparatrix(const RoSyTracer& tracer, const RoSySingularity& s, int si, const RoSySeparatrixDirection& dir,
    double offset, int family, double separation, double parallel, std::vector<RoSyStroke>& out)
  {
    RoSyStroke stroke;
    stroke.Separatrix = true;
    stroke.Singularity = si;
    stroke.Family = family;
    stroke.Ends[0] = RoSyStrokeEnd::Singularity;
    const int id = static_cast<int>(out.size());
    const Eigen::Vector3d v = std::cos(dir.Angle) * s.F1 + std::sin(dir.Angle) * s.F2;
    int t = s.Triangle;
    Eigen::Vector3d p = s.Position, d = v;
    RoSyStreamline line;
    RoSyStrokeEnd why = RoSyStrokeEnd::Other;
    int reached = -1;
    if (tracer.Walk(t, p, d, offset))
    {
      double arc = offset;
      Eigen::Vector3d last = p;
      bool leftHome = NearSingularity(p) != si;
      auto stop = [&](int, const Eigen::Vector3d& q, const Eigen::Vector3d& dq) {
        arc += (q - last).norm();
        last = q;
        const int near = NearSingularity(q);
        if (near != si)
          leftHome = true;
        if (leftHome && near >= 0 && near != si)
        {
          reached = near;
          why = RoSyStrokeEnd::Singularity;
          return true;
        }
        if (near >= 0)
          return false; // inside its own disk: no samples, no test
        if (Samples.Near(q, dq, Options.TestRatio * separation, parallel, id, arc, 2.0 * separation))
        {
          why = RoSyStrokeEnd::Separation;
          return true;
        }
        Samples.Add(q, dq, id, arc);
        return false;
      };
      line = tracer.TraceWith(t, p, d, dir.Incoming ? -1.0 : 1.0, Options.Line, stop);
      if (line.Termination != RoSyTermination::Stopped)
        why = EndOf(line.Termination, NearSingularity(line.Points.back()) >= 0 && NearSingularity(line.Points.back()) != si);
    }
    else
    {
      line.Points = { p };
      line.Triangles = { t };
      why = RoSyStrokeEnd::Boundary;
    }
    stroke.Points.push_back(s.Position);
    stroke.Triangles.push_back(s.Triangle);
    stroke.Points.insert(stroke.Points.end(), line.Points.begin(), line.Points.end());
    stroke.Triangles.insert(stroke.Triangles.end(), line.Triangles.begin(), line.Triangles.end());
    if (reached >= 0)
    {
      stroke.Points.push_back(SingularPoints[reached]);
      stroke.Triangles.push_back(stroke.Triangles.back());
    }
    stroke.Ends[1] = why;
    out.push_back(std::move(stroke));
  }

  /**
   * Evenly spaced lines of the families @p families (tried in this order
   * at every seed) traced on @p tracers[family] (one tracer per family: for
   * N = 2 the cross family follows the rotated field).
   */
  void Place(const std::vector<const RoSyTracer*>& tracers, const std::vector<int>& families,
    const SeparationRule& separation, const AllowedRule& allowed, const SeedRule& seed, double parallel,
    std::vector<RoSyStroke>& out, const std::function<bool(double)>& progress = {})
  {
    const int nt = Mesh.NumberOfTriangles();
    std::vector<std::pair<std::uint32_t, int>> order(nt);
    for (int t = 0; t < nt; ++t)
      order[t] = { static_cast<std::uint32_t>(t) * 2654435761u, t };
    std::sort(order.begin(), order.end());
    const Eigen::Vector3d centre = Eigen::Vector3d::Constant(1.0 / 3.0);
    int done = 0;
    for (const auto& entry : order)
    {
      if (static_cast<int>(out.size()) >= Options.MaximumLines)
        break;
      if (progress && (++done % 512) == 0 && progress(static_cast<double>(done) / nt))
        break;
      const int t = entry.second;
      const Eigen::Vector3d c = Mesh.Centroid(t);
      if (NearSingularity(c) >= 0)
        continue;
      const double dsep = separation(t, centre);
      for (int family : families)
      {
        if (!allowed(family, t, centre))
          continue;
        Eigen::Vector3d m;
        if (!seed(family, t, m) || Samples.Near(c, m, dsep, parallel))
          continue;
        const RoSyTracer& tracer = *tracers[family];
        const int n = tracer.Field.N;
        const int id = static_cast<int>(out.size());
        RoSyStroke stroke;
        stroke.Family = family;
        stroke.Seed = t;
        // Both halves; samples enter the grid as they are traced (self
        // avoidance), arc positions negative on the backward half.
        RoSyStrokeEnd why[2] = { RoSyStrokeEnd::Other, RoSyStrokeEnd::Other };
        std::vector<Eigen::Vector3d> added;
        RoSyStreamline halves[2];
        for (int h = 0; h < 2; ++h)
        {
          const double arcSign = h == 0 ? 1.0 : -1.0;
          double arc = 0.0;
          Eigen::Vector3d last = c;
          RoSyStrokeEnd* reason = &why[h];
          auto stop = [&](int tt, const Eigen::Vector3d& p, const Eigen::Vector3d& d) {
            arc += (p - last).norm();
            last = p;
            const Eigen::Vector3d l = Barycentric(Mesh, tt, p);
            if (!allowed(family, tt, l))
            {
              *reason = RoSyStrokeEnd::Tone;
              return true;
            }
            if (NearSingularity(p) >= 0)
            {
              *reason = RoSyStrokeEnd::Singularity;
              return true;
            }
            const double ds = separation(tt, l);
            if (Samples.Near(p, d, Options.TestRatio * ds, parallel, id, arcSign * arc, 2.0 * ds))
            {
              *reason = RoSyStrokeEnd::Separation;
              return true;
            }
            Samples.Add(p, d, id, arcSign * arc);
            added.push_back(p);
            return false;
          };
          const Eigen::Vector3d start = h == 0 ? m : Eigen::Vector3d(-m);
          const double sign = h == 0 || n % 2 == 0 ? 1.0 : -1.0;
          halves[h] = tracer.TraceWith(t, c, start, sign, Options.Line, stop);
          if (halves[h].Termination != RoSyTermination::Stopped)
            why[h] = EndOf(halves[h].Termination, NearSingularity(halves[h].Points.back()) >= 0);
          if (h == 0)
          {
            // The seed sample (after the forward half: it would block it).
            Samples.Add(c, m, id, 0.0);
            added.push_back(c);
          }
        }
        stroke.Points.assign(halves[1].Points.rbegin(), halves[1].Points.rend());
        stroke.Triangles.assign(halves[1].Triangles.rbegin(), halves[1].Triangles.rend());
        stroke.Points.insert(stroke.Points.end(), halves[0].Points.begin() + 1, halves[0].Points.end());
        stroke.Triangles.insert(stroke.Triangles.end(), halves[0].Triangles.begin() + 1, halves[0].Triangles.end());
        stroke.Ends[0] = why[1];
        stroke.Ends[1] = why[0];
        if (stroke.Points.size() < 2)
        {
          Samples.Remove(added, id);
          continue;
        }
        out.push_back(std::move(stroke));
      }
    }
  }

  static Eigen::Vector3d Tangent(const std::vector<Eigen::Vector3d>& pts, size_t i)
  {
    if (pts.size() < 2)
      return Eigen::Vector3d::Zero();
    const Eigen::Vector3d d = i + 1 < pts.size() ? Eigen::Vector3d(pts[i + 1] - pts[i])
                                                 : Eigen::Vector3d(pts[i] - pts[i - 1]);
    const double len = d.norm();
    return len > 0.0 ? Eigen::Vector3d(d / len) : Eigen::Vector3d::Zero();
  }

  static RoSyStrokeEnd EndOf(RoSyTermination t, bool nearSingularity)
  {
    if (t == RoSyTermination::Boundary)
      return RoSyStrokeEnd::Boundary;
    if (nearSingularity)
      return RoSyStrokeEnd::Singularity;
    return RoSyStrokeEnd::Other;
  }

  const TriangleMesh& Mesh;
  RoSyPlacementOptions Options;
  RoSyLineSamples Samples;
  std::vector<Eigen::Vector3d> SingularPoints;
};

//------------------------------------------------------------------------------
// Pen-and-ink hatching (3.5.1)

struct RoSyHatchingOptions
{
  Eigen::Vector3d LightDirection = Eigen::Vector3d(1.0, 1.0, 1.0); ///< towards the light
  double Ambient = 0.1;
  double MinimumSeparation = 0.01; ///< d at tone 0 (length)
  double MaximumSeparation = 0.04; ///< d at tone >= WhiteThreshold (length)
  double WhiteThreshold = 0.9;     ///< no hatches where tone >= this
  double CrossThreshold = 0.45;    ///< cross-hatches where tone < this
  bool CrossHatching = true;
  RoSyPlacementOptions Placement;
};

/// Lambert tone of every vertex: ambient + (1 - ambient) max(0, n . l).
inline std::vector<double> HatchingTone(const TriangleMesh& mesh, const Eigen::Vector3d& light, double ambient)
{
  const Eigen::Vector3d l = light.normalized();
  std::vector<double> tone(mesh.NumberOfPoints());
  for (int v = 0; v < mesh.NumberOfPoints(); ++v)
    tone[v] = ambient + (1.0 - ambient) * std::max(0.0, mesh.VertexNormals[v].dot(l));
  return tone;
}

/// Tone at barycentric @p l of triangle @p t.
inline double ToneAt(const TriangleMesh& mesh, const std::vector<double>& tone, int t, const Eigen::Vector3d& l)
{
  const auto& c = mesh.Triangles[t];
  return l[0] * tone[c[0]] + l[1] * tone[c[1]] + l[2] * tone[c[2]];
}

struct RoSyHatchingResult
{
  std::string Error;
  std::vector<RoSyStroke> Strokes; ///< family 0: hatches; 1: cross-hatches
  std::vector<double> Tone;        ///< per vertex
};

/**
 * Hatch strokes of a 2-RoSy or 4-RoSy field: family 0 everywhere the tone
 * is below WhiteThreshold, the hatch member at a seed being the line
 * direction most nearly perpendicular to the light's tangent part (the
 * strokes run along the shading contours); family 1 (the other member of a
 * 4-RoSy, the perpendicular line field -w of a 2-RoSy) where the tone is
 * below CrossThreshold. Spacing d(tone) (see the file comment).
 */
inline RoSyHatchingResult HatchStrokes(
  const TriangleMesh& mesh, const RoSyConnection& frames, const RoSyField& field, const RoSyHatchingOptions& o,
  const std::function<bool(double)>& progress = {})
{
  RoSyHatchingResult res;
  if (field.N != 2 && field.N != 4)
  {
    res.Error = "hatching needs a 2-RoSy or 4-RoSy field (N = " + std::to_string(field.N) + ")";
    return res;
  }
  if (!(o.LightDirection.norm() > 0.0) || !o.LightDirection.allFinite())
  {
    res.Error = "the light direction is zero or not finite";
    return res;
  }
  if (!(o.MinimumSeparation > 0.0) || !(o.MaximumSeparation >= o.MinimumSeparation))
  {
    res.Error = "the separations must satisfy 0 < minimum <= maximum";
    return res;
  }
  if (static_cast<int>(field.W.size()) != mesh.NumberOfPoints())
  {
    res.Error = "the field does not have one value per vertex";
    return res;
  }
  res.Tone = HatchingTone(mesh, o.LightDirection, o.Ambient);
  const std::vector<double>& tone = res.Tone;
  const Eigen::Vector3d light = o.LightDirection.normalized();
  RoSyField cross = field;
  if (field.N == 2)
  {
    for (auto& w : cross.W)
      w = -w; // eq. 3.1: a quarter turn of a line field multiplies w by e^{i pi}
  }
  const RoSyTracer t0(mesh, frames, field), t1(mesh, frames, cross);
  const std::vector<const RoSyTracer*> tracers = { &t0, &t1 };
  const double minStrength = o.Placement.Line.MinimumStrength;
  auto separation = [&](int t, const Eigen::Vector3d& l) {
    const double s = std::min(1.0, std::max(0.0, ToneAt(mesh, tone, t, l) / o.WhiteThreshold));
    return o.MinimumSeparation + (o.MaximumSeparation - o.MinimumSeparation) * s;
  };
  auto allowed = [&](int family, int t, const Eigen::Vector3d& l) {
    const double v = ToneAt(mesh, tone, t, l);
    return family == 0 ? v < o.WhiteThreshold : v < o.CrossThreshold;
  };
  auto seed = [&](int family, int t, Eigen::Vector3d& dir) {
    const Eigen::Vector3d& n = mesh.FaceNormals[t];
    // The reference: perpendicular to the light's tangent part.
    Eigen::Vector3d ref = n.cross(light - light.dot(n) * n);
    if (field.N == 2)
    {
      const auto d = RoSyLineDirections(*tracers[family], t, minStrength);
      if (d.empty())
        return false;
      dir = d[0];
      return true;
    }
    const auto d = RoSyLineDirections(t0, t, minStrength);
    if (d.size() != 2)
      return false;
    const int hatch = ref.squaredNorm() > 1e-24 && std::abs(d[1].dot(ref)) > std::abs(d[0].dot(ref)) ? 1 : 0;
    dir = d[family == 0 ? hatch : 1 - hatch];
    return true;
  };
  RoSyStrokePlacer placer(mesh, o.MaximumSeparation, o.Placement);
  // Hatches keep their distance from hatches of any direction (where the
  // local hatch member flips, strokes end instead of forming a grid);
  // cross hatches only from parallel lines (they cross the hatches).
  placer.Place(tracers, { 0 }, separation, allowed, seed, -1.0, res.Strokes, progress);
  if (o.CrossHatching)
  {
    placer.Place(tracers, { 1 }, separation, allowed, seed, RoSyParallelCosine(4), res.Strokes, progress);
  }
  return res;
}

//------------------------------------------------------------------------------
// Quad-dominant remeshing seeds (3.5.2)

struct RoSyRemeshingOptions
{
  double Separation = 0.05; ///< d_sep (length)
  /// Reference axis of the family labels: family 0 is the line direction
  /// closer to its tangent part (a labelling convention only).
  Eigen::Vector3d ReferenceDirection = Eigen::Vector3d::UnitX();
  double SeparatrixOffset = 0.0; ///< first step off the singularity (<= 0: half a mean edge)
  bool Separatrices = true;
  RoSyPlacementOptions Placement;
};

struct RoSyRemeshingResult
{
  std::string Error;
  std::vector<RoSySingularity> Singularities;
  std::vector<int> SeparatrixCount; ///< per singularity: directions of eq. 3.10
  std::vector<RoSyStroke> Lines;    ///< separatrices first, then the regular lines
};

/**
 * Evenly spaced streamlines of both families with the separatrices of every
 * singularity (eq. 3.10) traced first and kept whole up to their first
 * meeting with another singularity, a parallel line, or the boundary; the
 * regular lines then fill the surface around them.
 */
inline RoSyRemeshingResult RemeshingLines(const TriangleMesh& mesh, const RoSyConnection& frames,
  const RoSyField& field, const RoSyRemeshingOptions& o, const std::function<bool(double)>& progress = {})
{
  RoSyRemeshingResult res;
  if (field.N < 1)
  {
    res.Error = "the symmetry order N must be at least 1";
    return res;
  }
  if (!(o.Separation > 0.0))
  {
    res.Error = "the separation must be positive";
    return res;
  }
  if (static_cast<int>(field.W.size()) != mesh.NumberOfPoints())
  {
    res.Error = "the field does not have one value per vertex";
    return res;
  }
  const int n = field.N;
  const RoSyTracer tracer(mesh, frames, field);
  res.Singularities = FindSingularities(mesh, frames, field);
  std::vector<Eigen::Vector3d> singular;
  for (const auto& s : res.Singularities)
    singular.push_back(s.Position);
  RoSyPlacementOptions po = o.Placement;
  if (!(po.SingularRadius > 0.0))
    po.SingularRadius = std::max(0.25 * o.Separation, 2.0 * po.Line.StepLength);
  RoSyStrokePlacer placer(mesh, o.Separation, po, singular);
  const double parallel = RoSyParallelCosine(n);
  const Eigen::Vector3d ref = o.ReferenceDirection;
  auto label = [&](int t, const Eigen::Vector3d& d) {
    if (n % 2 != 0 || n / 2 != 2)
      return 0;
    const Eigen::Vector3d& nf = mesh.FaceNormals[t];
    const Eigen::Vector3d r = ref - ref.dot(nf) * nf;
    const auto dirs = RoSyLineDirections(tracer, t, 0.0);
    if (dirs.size() != 2 || r.squaredNorm() < 1e-24)
      return 0;
    const int closer = std::abs(dirs[0].dot(r)) >= std::abs(dirs[1].dot(r)) ? 0 : 1;
    return std::abs(d.dot(dirs[closer])) >= std::abs(d.dot(dirs[1 - closer])) ? 0 : 1;
  };
  res.SeparatrixCount.assign(res.Singularities.size(), 0);
  if (o.Separatrices)
  {
    // The directions and start of TraceSeparatrices (tsNRoSySeparatrices.h),
    // traced here with the placement's stop test.
    const double offset = o.SeparatrixOffset > 0.0 ? o.SeparatrixOffset : 0.5 * mesh.MeanEdgeLength();
    for (size_t i = 0; i < res.Singularities.size(); ++i)
    {
      const RoSySingularity& s = res.Singularities[i];
      for (const RoSySeparatrixDirection& dir : SeparatrixDirections(s.Jacobian, n))
      {
        ++res.SeparatrixCount[i];
        const Eigen::Vector3d v = std::cos(dir.Angle) * s.F1 + std::sin(dir.Angle) * s.F2;
        placer.AddSeparatrix(tracer, s, static_cast<int>(i), dir, offset, label(s.Triangle, v), o.Separation,
          parallel, res.Lines);
      }
      if (progress && progress(0.5 * static_cast<double>(i) / res.Singularities.size()))
        return res;
    }
  }
  const int lines = n % 2 == 0 ? n / 2 : n;
  std::vector<int> families;
  for (int k = 0; k < lines; ++k)
    families.push_back(k);
  const std::vector<const RoSyTracer*> tracers(lines, &tracer);
  auto separation = [&](int, const Eigen::Vector3d&) { return o.Separation; };
  auto allowed = [](int, int, const Eigen::Vector3d&) { return true; };
  auto seed = [&](int family, int t, Eigen::Vector3d& dir) {
    const auto d = RoSyLineDirections(tracer, t, po.Line.MinimumStrength);
    if (d.empty())
      return false;
    if (static_cast<int>(d.size()) == 2)
    {
      // family 0: the direction labelled 0 by the reference axis.
      const int first = label(t, d[0]) == 0 ? 0 : 1;
      dir = d[family == 0 ? first : 1 - first];
      return true;
    }
    dir = d[family % d.size()];
    return true;
  };
  placer.Place(tracers, families, separation, allowed, seed, parallel, res.Lines, progress);
  return res;
}

} // namespace tensorscope

#endif
