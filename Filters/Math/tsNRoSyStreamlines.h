/**
 * @file tsNRoSyStreamlines.h
 * @brief Streamlines of a vertex-based N-RoSy field on a triangle mesh
 * (thesis 3.2.2-3.2.3, 3.5.1): inside a triangle the representation vector
 * is the linear interpolation of its corners (transported into the face
 * plane); at every step the curve follows the member vector closest to its
 * previous direction, walking straight across triangles (edges unfolded).
 * Evenly spaced streamlines after Jobard and Lefer: seeds on the mesh,
 * curves stop near others of the same family. VTK-free, header-only.
 */
#ifndef tsNRoSyStreamlines_h
#define tsNRoSyStreamlines_h

#include "tsNRoSy.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

namespace tensorscope
{

struct RoSyStreamlineOptions
{
  double StepLength = 0.01;  ///< arc length per step
  int MaximumSteps = 2000;
  double MaximumLength = 1e300;
  /// Stop where |w| falls below this (near singularities).
  double MinimumStrength = 1e-12;
  /// Stop when the chosen member turns by more than this per step (rad).
  double MaximumTurn = 1.2;
};

enum class RoSyTermination
{
  Steps,
  Length,
  Boundary,
  WeakField,
  Turn,
  Stopped ///< by the caller's predicate
};

struct RoSyStreamline
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<int> Triangles;
  RoSyTermination Termination = RoSyTermination::Steps;
  double Length = 0.0;
};

/// Tracer over one mesh and field. It caches the face values and frames of
/// the triangles it visited last (a curve visits each triangle for several
/// evaluations), so one tracer must not be used by several threads at once:
/// make one per thread (they are cheap).
class RoSyTracer
{
public:
  RoSyTracer(const TriangleMesh& mesh, const RoSyConnection& frames, const RoSyField& field)
    : Mesh(mesh)
    , Frames(frames)
    , Field(field)
  {
  }

  /// Face values (RoSyField::FaceValues) and face frame of triangle @p t.
  struct Face
  {
    int Triangle = -1;
    std::array<std::complex<double>, 3> W;
    Eigen::Vector3d F1, F2;
  };
  const Face& FaceOf(int t) const
  {
    Face& f = this->Cache[static_cast<unsigned>(t) % CacheSize];
    if (f.Triangle != t)
    {
      f.Triangle = t;
      f.W = Field.FaceValues(Mesh, Frames, t);
      RoSyConnection::FaceFrame(Mesh, t, f.F1, f.F2);
    }
    return f;
  }

  /// Representation vector at barycentric @p l of triangle @p t (face frame).
  std::complex<double> Value(int t, const Eigen::Vector3d& l) const { return Interpolate(FaceOf(t).W, l); }

  /// The member vector of @p sign * S at (t, l) closest to @p previous
  /// (unit, 3D); false when the field is too weak.
  bool Direction(int t, const Eigen::Vector3d& l, const Eigen::Vector3d& previous, double sign, double minStrength,
    Eigen::Vector3d& out) const
  {
    const Face& face = FaceOf(t);
    const std::complex<double> w = Interpolate(face.W, l);
    if (!(std::abs(w) > minStrength))
    {
      return false;
    }
    const Eigen::Vector3d& f1 = face.F1;
    const Eigen::Vector3d& f2 = face.F2;
    const int n = Field.N;
    const double psi = std::arg(w);
    // The member closest to previous: the k nearest to the angle of
    // previous, decided among it and its two neighbours by the dot product
    // (first maximum in k order, as a sweep over all N members would).
    int candidates[3] = { 0, 0, 0 };
    int count = 0;
    if (n <= 3)
    {
      for (int k = 0; k < n; ++k)
        candidates[count++] = k;
    }
    else
    {
      const double phi = std::atan2(sign * previous.dot(f2), sign * previous.dot(f1));
      const int nearest = static_cast<int>(std::lround((n * phi - psi) / RoSyTwoPi));
      const int k0 = ((nearest % n) + n) % n;
      int ks[3] = { (k0 + n - 1) % n, k0, (k0 + 1) % n };
      std::sort(ks, ks + 3);
      for (int k : ks)
        candidates[count++] = k;
    }
    double best = -2.0;
    for (int i = 0; i < count; ++i)
    {
      const double theta = (psi + RoSyTwoPi * candidates[i]) / n;
      const Eigen::Vector3d m = sign * (std::cos(theta) * f1 + std::sin(theta) * f2);
      const double dot = m.dot(previous);
      if (dot > best)
      {
        best = dot;
        out = m;
      }
    }
    return true;
  }

  /// Walks @p length along the straight (unfolded) line from (t, p) in
  /// direction @p d (in the plane of t). Updates t, p and d; false at the
  /// boundary (t, p then at the boundary edge).
  bool Walk(int& t, Eigen::Vector3d& p, Eigen::Vector3d& d, double length) const
  {
    double remaining = length;
    for (int crossing = 0; crossing < 64 && remaining > 0.0; ++crossing)
    {
      const Eigen::Vector3d l = Barycentric(Mesh, t, p);
      const Eigen::Vector3d g = Barycentric(Mesh, t, p + d) - l;
      double sExit = remaining;
      int exitCorner = -1;
      for (int k = 0; k < 3; ++k)
      {
        if (g[k] < -1e-15)
        {
          const double s = std::max(0.0, l[k]) / -g[k];
          if (s < sExit)
          {
            sExit = s;
            exitCorner = k;
          }
        }
      }
      p += sExit * d;
      remaining -= sExit;
      if (exitCorner < 0)
      {
        return true;
      }
      // Leave across the edge opposite exitCorner: edge (exitCorner + 1) % 3.
      const int e = (exitCorner + 1) % 3;
      const int nb = Mesh.Neighbour[t][e];
      if (nb < 0)
      {
        return false;
      }
      const auto& c = Mesh.Triangles[t];
      const Eigen::Vector3d axis = (Mesh.Points[c[(e + 1) % 3]] - Mesh.Points[c[e]]).normalized();
      const Eigen::Vector3d& n0 = Mesh.FaceNormals[t];
      const Eigen::Vector3d& n1 = Mesh.FaceNormals[nb];
      const double angle = std::atan2(axis.dot(n0.cross(n1)), n0.dot(n1));
      d = Eigen::AngleAxisd(angle, axis) * d;
      d = (d - d.dot(n1) * n1).normalized();
      // Snap the point onto the neighbour (it lies on the shared edge).
      Eigen::Vector3d ln = Barycentric(Mesh, nb, p);
      for (int k = 0; k < 3; ++k)
      {
        ln[k] = std::max(0.0, ln[k]);
      }
      ln /= ln.sum();
      const auto& cn = Mesh.Triangles[nb];
      p = ln[0] * Mesh.Points[cn[0]] + ln[1] * Mesh.Points[cn[1]] + ln[2] * Mesh.Points[cn[2]];
      t = nb;
      if (sExit == 0.0 && crossing > 8)
      {
        // Stuck at a vertex: nudge along d.
        p += 1e-9 * length * d;
      }
    }
    return true;
  }

  /// Traces from point @p p of triangle @p t, first direction closest to
  /// @p start, following members of @p sign * S (sign -1: backwards for odd
  /// N). @p stop(point, direction) may end the curve.
  RoSyStreamline Trace(int t, Eigen::Vector3d p, const Eigen::Vector3d& start, double sign,
    const RoSyStreamlineOptions& o,
    const std::function<bool(const Eigen::Vector3d&, const Eigen::Vector3d&)>& stop = {}) const
  {
    if (!stop)
    {
      return TraceWith(t, p, start, sign, o, {});
    }
    return TraceWith(t, p, start, sign, o,
      [&stop](int, const Eigen::Vector3d& q, const Eigen::Vector3d& d) { return stop(q, d); });
  }

  /// Trace() whose predicate @p stop(triangle, point, direction) also gets
  /// the triangle holding the point.
  RoSyStreamline TraceWith(int t, Eigen::Vector3d p, const Eigen::Vector3d& start, double sign,
    const RoSyStreamlineOptions& o,
    const std::function<bool(int, const Eigen::Vector3d&, const Eigen::Vector3d&)>& stop) const
  {
    RoSyStreamline s;
    // Room for the expected number of points (capped: curves usually end early).
    const double expected = std::min(static_cast<double>(o.MaximumSteps), o.MaximumLength / o.StepLength) + 2.0;
    const size_t room = static_cast<size_t>(std::max(2.0, std::min(expected, 4096.0)));
    s.Points.reserve(room);
    s.Triangles.reserve(room);
    s.Points.push_back(p);
    s.Triangles.push_back(t);
    const Eigen::Vector3d& n = Mesh.FaceNormals[t];
    Eigen::Vector3d prev = (start - start.dot(n) * n).normalized();
    for (int step = 0; step < o.MaximumSteps; ++step)
    {
      if (s.Length >= o.MaximumLength)
      {
        s.Termination = RoSyTermination::Length;
        return s;
      }
      Eigen::Vector3d d = prev;
      if (!Direction(t, Barycentric(Mesh, t, p), prev, sign, o.MinimumStrength, d))
      {
        s.Termination = RoSyTermination::WeakField;
        return s;
      }
      if (step > 0 && d.dot(prev) < std::cos(o.MaximumTurn))
      {
        s.Termination = RoSyTermination::Turn;
        return s;
      }
      // Midpoint rule: direction at half a step, then the full step.
      int tm = t;
      Eigen::Vector3d pm = p, dm = d;
      const double h = std::min(o.StepLength, o.MaximumLength - s.Length);
      if (Walk(tm, pm, dm, 0.5 * h))
      {
        Eigen::Vector3d d2 = dm;
        if (Direction(tm, Barycentric(Mesh, tm, pm), dm, sign, o.MinimumStrength, d2))
        {
          // Bring d2 back to the plane of t by the inverse of the walk's
          // unfolding: rotate by the turn from dm to d2 about the normal.
          const Eigen::Vector3d& nm = Mesh.FaceNormals[tm];
          const double turn = std::atan2(nm.dot(dm.cross(d2)), dm.dot(d2));
          d = Eigen::AngleAxisd(turn, Mesh.FaceNormals[t]) * d;
        }
      }
      Eigen::Vector3d dir = d;
      const bool inside = Walk(t, p, dir, h);
      s.Length += (p - s.Points.back()).norm();
      s.Points.push_back(p);
      s.Triangles.push_back(t);
      prev = dir;
      if (!inside)
      {
        s.Termination = RoSyTermination::Boundary;
        return s;
      }
      if (stop && stop(t, p, dir))
      {
        s.Termination = RoSyTermination::Stopped;
        return s;
      }
    }
    s.Termination = RoSyTermination::Steps;
    return s;
  }

  const TriangleMesh& Mesh;
  const RoSyConnection& Frames;
  const RoSyField& Field;

private:
  static constexpr unsigned CacheSize = 16;
  mutable std::array<Face, CacheSize> Cache;
};

/// Options of evenly spaced streamlines.
struct RoSyEvenlySpacedOptions
{
  double Separation = 0.05; ///< seed distance d_sep
  double TestRatio = 0.5;   ///< curves stop at TestRatio * Separation
  RoSyStreamlineOptions Line;
  int MaximumLines = 100000;
};

/// A curve of the evenly spaced set: its family is the member followed.
struct RoSyFamilyLine
{
  std::vector<Eigen::Vector3d> Points;
  int Seed = -1;
};

/**
 * Evenly spaced streamlines: seeds at triangle centroids in a fixed
 * pseudo-random order; a seed is used when no curve point within the
 * separation runs (nearly) parallel to the seed's member; every distinct line
 * direction through the seed (N/2 for even N, N for odd N) is traced both
 * ways and stops near points of nearly parallel curves. Deterministic.
 */
inline std::vector<RoSyFamilyLine> EvenlySpacedStreamlines(
  const TriangleMesh& mesh, const RoSyConnection& frames, const RoSyField& field, const RoSyEvenlySpacedOptions& o)
{
  RoSyTracer tracer(mesh, frames, field);
  const double cell = o.Separation;
  struct Sample
  {
    Eigen::Vector3d P, D;
    int Line;
  };
  std::unordered_map<std::uint64_t, std::vector<Sample>> grid;
  auto key = [cell](const Eigen::Vector3d& p, int dx, int dy, int dz) {
    const auto ix = static_cast<std::int64_t>(std::floor(p.x() / cell)) + dx;
    const auto iy = static_cast<std::int64_t>(std::floor(p.y() / cell)) + dy;
    const auto iz = static_cast<std::int64_t>(std::floor(p.z() / cell)) + dz;
    return (static_cast<std::uint64_t>(ix & 0x1fffff) << 42) | (static_cast<std::uint64_t>(iy & 0x1fffff) << 21) |
      static_cast<std::uint64_t>(iz & 0x1fffff);
  };
  // Lines of the same family: directions within half the member spacing.
  const int n = field.N;
  const double parallel = std::cos(0.5 * RoSyPi / (n % 2 == 0 ? n / 2 : n));
  auto blocked = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& d, double radius, int self) {
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
        {
          auto it = grid.find(key(p, dx, dy, dz));
          if (it == grid.end())
            continue;
          for (const Sample& s : it->second)
          {
            if (s.Line != self && (s.P - p).squaredNorm() < radius * radius && std::abs(s.D.dot(d)) > parallel)
            {
              return true;
            }
          }
        }
    return false;
  };
  std::vector<RoSyFamilyLine> lines;
  const int nt = mesh.NumberOfTriangles();
  // Multiplicative-hash order of the triangles (deterministic).
  std::vector<std::pair<std::uint32_t, int>> order(nt);
  for (int t = 0; t < nt; ++t)
  {
    order[t] = { static_cast<std::uint32_t>(t) * 2654435761u, t };
  }
  std::sort(order.begin(), order.end());
  const int families = n % 2 == 0 ? n / 2 : n;
  for (const auto& entry : order)
  {
    if (static_cast<int>(lines.size()) >= o.MaximumLines)
      break;
    const int t = entry.second;
    const Eigen::Vector3d c = mesh.Centroid(t);
    const std::complex<double> w = tracer.Value(t, Eigen::Vector3d::Constant(1.0 / 3.0));
    if (!(std::abs(w) > o.Line.MinimumStrength))
      continue;
    Eigen::Vector3d f1, f2;
    RoSyConnection::FaceFrame(mesh, t, f1, f2);
    for (int k = 0; k < families; ++k)
    {
      const double theta = (std::arg(w) + RoSyTwoPi * k) / n;
      const Eigen::Vector3d m = std::cos(theta) * f1 + std::sin(theta) * f2;
      if (blocked(c, m, o.Separation, -1))
        continue;
      const int id = static_cast<int>(lines.size());
      auto stop = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& d) {
        return blocked(p, d, o.TestRatio * o.Separation, id);
      };
      const RoSyStreamline fwd = tracer.Trace(t, c, m, 1.0, o.Line, stop);
      const RoSyStreamline bwd = tracer.Trace(t, c, -m, n % 2 == 0 ? 1.0 : -1.0, o.Line, stop);
      RoSyFamilyLine line;
      line.Seed = t;
      line.Points.assign(bwd.Points.rbegin(), bwd.Points.rend());
      line.Points.insert(line.Points.end(), fwd.Points.begin() + 1, fwd.Points.end());
      if (line.Points.size() < 2)
        continue;
      for (size_t i = 0; i < line.Points.size(); ++i)
      {
        const Eigen::Vector3d d = i + 1 < line.Points.size() ? Eigen::Vector3d(line.Points[i + 1] - line.Points[i])
                                                             : Eigen::Vector3d(line.Points[i] - line.Points[i - 1]);
        const double len = d.norm();
        if (len > 0)
          grid[key(line.Points[i], 0, 0, 0)].push_back({ line.Points[i], d / len, id });
      }
      lines.push_back(std::move(line));
    }
  }
  return lines;
}

} // namespace tensorscope

#endif
