/**
 * @file tsCurveAssembly.h
 * @brief Segments to whole curves, and the winding of a line field along a
 * closed curve (thesis 6.1.2, 5.3).
 *
 * VTK-free. AssembleCurves joins segments (pairs of point ids) into maximal
 * chains: open curves run between points of degree 1 (or junctions of degree
 * > 2, where a network branches), closed curves are cycles of degree-2
 * points. The result is deterministic: curves are ordered by their smallest
 * start id and traversed from it.
 *
 * LineFieldWinding measures how often an unoriented direction field (an
 * eigenvector field, defined up to sign) turns along a closed curve, in units
 * of pi: the vectors are projected onto the plane that best fits the curve
 * (normal: the curve's vector area), and the signed angle increments, each
 * taken in (-pi/2, pi/2] because the field has no sign, are summed. For a
 * planar loop this is the winding of eq. 5.3, rho(gamma) / pi = d_w - d_t.
 */
#ifndef tsCurveAssembly_h
#define tsCurveAssembly_h

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace tensorscope
{

struct AssembledCurve
{
  std::vector<std::int64_t> Points; ///< point ids in order (a closed curve does not repeat its first)
  bool Closed = false;
};

/**
 * Joins @p segments (pairs of point ids, duplicates and reversed duplicates
 * ignored, self-loops dropped) into curves.
 */
inline std::vector<AssembledCurve> AssembleCurves(
  std::vector<std::pair<std::int64_t, std::int64_t>> segments)
{
  for (auto& s : segments)
  {
    if (s.first > s.second)
    {
      std::swap(s.first, s.second);
    }
  }
  segments.erase(std::remove_if(segments.begin(), segments.end(),
                   [](const auto& s) { return s.first == s.second; }),
    segments.end());
  std::sort(segments.begin(), segments.end());
  segments.erase(std::unique(segments.begin(), segments.end()), segments.end());

  // Adjacency in compressed form: for each point (compacted), its segments.
  std::vector<std::int64_t> ids;
  ids.reserve(2 * segments.size());
  for (const auto& s : segments)
  {
    ids.push_back(s.first);
    ids.push_back(s.second);
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  auto index = [&](std::int64_t id) {
    return static_cast<std::size_t>(std::lower_bound(ids.begin(), ids.end(), id) - ids.begin());
  };
  std::vector<std::vector<std::size_t>> incident(ids.size()); // segment indices
  for (std::size_t k = 0; k < segments.size(); ++k)
  {
    incident[index(segments[k].first)].push_back(k);
    incident[index(segments[k].second)].push_back(k);
  }
  std::vector<char> used(segments.size(), 0);
  std::vector<AssembledCurve> curves;

  auto walk = [&](std::size_t start, std::size_t firstSegment) {
    AssembledCurve curve;
    curve.Points.push_back(ids[start]);
    std::size_t current = start;
    std::size_t segment = firstSegment;
    while (true)
    {
      used[segment] = 1;
      const auto& s = segments[segment];
      const std::size_t next = index(s.first) == current ? index(s.second) : index(s.first);
      if (next == start)
      {
        curve.Closed = true;
        break;
      }
      curve.Points.push_back(ids[next]);
      current = next;
      if (incident[current].size() != 2)
      {
        break; // an end point or a junction
      }
      const std::size_t a = incident[current][0], b = incident[current][1];
      segment = used[a] ? b : a;
      if (used[segment])
      {
        break;
      }
    }
    curves.push_back(std::move(curve));
  };

  // Open curves first: from every end point or junction, along unused segments.
  for (std::size_t p = 0; p < ids.size(); ++p)
  {
    if (incident[p].size() != 2)
    {
      for (std::size_t segment : incident[p])
      {
        if (!used[segment])
        {
          walk(p, segment);
        }
      }
    }
  }
  // What is left are cycles.
  for (std::size_t p = 0; p < ids.size(); ++p)
  {
    for (std::size_t segment : incident[p])
    {
      if (!used[segment])
      {
        walk(p, segment);
      }
    }
  }
  return curves;
}

/**
 * Winding, in units of pi, of the unoriented vectors @p field[i] given at the
 * points @p points[i] of a closed curve (see the file comment). Returns the
 * rounded integer; @p residual (optional) receives the distance of the raw
 * sum from it, a measure of how well the field was resolved.
 */
inline int LineFieldWinding(const std::vector<Eigen::Vector3d>& points,
  const std::vector<Eigen::Vector3d>& field, double* residual = nullptr)
{
  const std::size_t n = points.size();
  if (n < 3 || field.size() != n)
  {
    if (residual)
    {
      *residual = 0.0;
    }
    return 0;
  }
  // Vector area of the loop: its normal is the best-fit plane's.
  Eigen::Vector3d area = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i)
  {
    area += points[i].cross(points[(i + 1) % n]);
  }
  Eigen::Vector3d normal = area.norm() > 0 ? area.normalized() : Eigen::Vector3d::UnitZ();
  Eigen::Vector3d u = normal.unitOrthogonal();
  Eigen::Vector3d v = normal.cross(u);
  const double pi = 3.14159265358979323846;
  double total = 0.0;
  double previous = std::atan2(field[0].dot(v), field[0].dot(u));
  for (std::size_t i = 1; i <= n; ++i)
  {
    const Eigen::Vector3d& f = field[i % n];
    const double angle = std::atan2(f.dot(v), f.dot(u));
    double step = angle - previous;
    // An unoriented direction: the increment is defined modulo pi.
    step = std::remainder(step, pi);
    total += step;
    previous = angle;
  }
  const double turns = total / pi;
  const int winding = static_cast<int>(std::lround(turns));
  if (residual)
  {
    *residual = std::abs(turns - winding);
  }
  return winding;
}

} // namespace tensorscope

#endif
