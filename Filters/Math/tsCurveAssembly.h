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
 * GapJoins closes the gaps that a cell-wise extraction leaves in a curve
 * where it misses a crossing (near nearly isotropic spots, non-generic
 * placements): degenerate curves of a generic field are closed or end on the
 * boundary (thesis 2.2.2), so two open-curve ends inside the domain that are
 * mutually close and of the same kind are one curve broken apart.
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
#include <limits>
#include <tuple>
#include <unordered_set>
#include <utility>
#include <vector>

namespace tensorscope
{

struct AssembledCurve
{
  std::vector<std::int64_t> Points; ///< point ids in order (a closed curve does not repeat its first)
  bool Closed = false;
};

/// Each segment as (smaller id, larger id), self-loops dropped, sorted, and
/// duplicates (reversed ones too) removed.
inline void NormalizeSegments(std::vector<std::pair<std::int64_t, std::int64_t>>& segments)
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
}

/**
 * Joins @p segments (pairs of point ids, duplicates and reversed duplicates
 * ignored, self-loops dropped) into curves.
 */
inline std::vector<AssembledCurve> AssembleCurves(
  std::vector<std::pair<std::int64_t, std::int64_t>> segments)
{
  NormalizeSegments(segments);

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
 * The points where exactly one open curve of @p curves ends (an end, not a
 * junction where several meet), ascending.
 */
inline std::vector<std::int64_t> SingleEnds(const std::vector<AssembledCurve>& curves)
{
  std::vector<std::int64_t> all;
  for (const AssembledCurve& c : curves)
  {
    if (!c.Closed && c.Points.size() >= 2)
    {
      all.push_back(c.Points.front());
      all.push_back(c.Points.back());
    }
  }
  std::sort(all.begin(), all.end());
  std::vector<std::int64_t> single;
  for (std::size_t i = 0; i < all.size();)
  {
    std::size_t j = i + 1;
    while (j < all.size() && all[j] == all[i])
    {
      ++j;
    }
    if (j - i == 1)
    {
      single.push_back(all[i]);
    }
    i = j;
  }
  return single;
}

/**
 * Segments joining ends of the open @p curves across gaps. An end qualifies
 * when @p endInside(id) (it lies inside the searched domain, not on its
 * boundary) and no other curve ends there (not a junction). Two qualifying
 * ends of equal @p kind(id) closer than @p maxGap are candidates; they are
 * taken greedily by increasing distance (ties by ids: deterministic), each end
 * at most once. The two ends of one curve close it only when the curve has at
 * least 4 points and is longer than twice the gap (not a speck). The
 * optional @p allowed(a, b) can refuse a pair of ends.
 * @p position(id) returns an Eigen::Vector3d.
 */
template <typename Position, typename EndInside, typename Kind, typename Allowed>
std::vector<std::pair<std::int64_t, std::int64_t>> GapJoins(
  const std::vector<AssembledCurve>& curves, const Position& position, const EndInside& endInside,
  const Kind& kind, double maxGap, const Allowed& allowed)
{
  std::vector<std::pair<std::int64_t, std::int64_t>> joins;
  if (!(maxGap > 0.0))
  {
    return joins;
  }
  struct End
  {
    std::int64_t Id;
    std::size_t Curve;
    double X;
  };
  std::vector<End> ends;
  const std::vector<std::int64_t> single = SingleEnds(curves);
  std::vector<double> lengths(curves.size(), 0.0);
  for (std::size_t k = 0; k < curves.size(); ++k)
  {
    const AssembledCurve& c = curves[k];
    if (c.Closed || c.Points.size() < 2)
    {
      continue;
    }
    for (std::size_t i = 0; i + 1 < c.Points.size(); ++i)
    {
      lengths[k] += (position(c.Points[i + 1]) - position(c.Points[i])).norm();
    }
    for (std::int64_t id : { c.Points.front(), c.Points.back() })
    {
      if (endInside(id) && std::binary_search(single.begin(), single.end(), id))
      {
        ends.push_back({ id, k, position(id)[0] });
      }
    }
  }
  std::sort(ends.begin(), ends.end(), [](const End& a, const End& b) {
    return a.X != b.X ? a.X < b.X : a.Id < b.Id;
  });
  struct Candidate
  {
    double Distance;
    std::size_t A, B;
  };
  std::vector<Candidate> candidates;
  for (std::size_t a = 0; a < ends.size(); ++a)
  {
    for (std::size_t b = a + 1; b < ends.size() && ends[b].X - ends[a].X <= maxGap; ++b)
    {
      if (kind(ends[a].Id) != kind(ends[b].Id) || !allowed(ends[a].Id, ends[b].Id))
      {
        continue;
      }
      const double d = (position(ends[b].Id) - position(ends[a].Id)).norm();
      if (d > maxGap)
      {
        continue;
      }
      if (ends[a].Curve == ends[b].Curve &&
        (curves[ends[a].Curve].Points.size() < 4 || lengths[ends[a].Curve] <= 2.0 * d))
      {
        continue;
      }
      candidates.push_back({ d, a, b });
    }
  }
  std::sort(candidates.begin(), candidates.end(), [&](const Candidate& p, const Candidate& q) {
    if (p.Distance != q.Distance)
    {
      return p.Distance < q.Distance;
    }
    const auto pk = std::minmax(ends[p.A].Id, ends[p.B].Id), qk = std::minmax(ends[q.A].Id, ends[q.B].Id);
    return pk < qk;
  });
  std::vector<char> taken(ends.size(), 0);
  for (const Candidate& c : candidates)
  {
    if (!taken[c.A] && !taken[c.B])
    {
      taken[c.A] = taken[c.B] = 1;
      joins.emplace_back(ends[c.A].Id, ends[c.B].Id);
    }
  }
  return joins;
}

/// Counts of what PruneBranches removed.
struct PrunedBranches
{
  int Duplicates = 0; ///< second branches between the same two junctions
  int Spurs = 0;      ///< short branches from a junction to a free end
};

/**
 * Removes the branches that a cell-wise extraction adds to a curve where the
 * field is non-generic: degenerate curves of a generic field are 1-manifolds
 * (thesis 2.2.2) and do not branch, but a curve lying in a face (a symmetry
 * plane, the boundary) and tangent to its degenerate plane is found both in
 * the face and, a fraction of a cell away, through the cells beside it. Two
 * kinds are removed, repeatedly, until none is left:
 * - a duplicate: of two open curves between the same two junctions, the
 *   longer one when every one of its points lies within @p tolerance of the
 *   other (the two are one curve found twice);
 * - a spur: an open curve from a junction to a free end (degree 1) no longer
 *   than @p tolerance, as long as the junction keeps two other branches.
 * At most one branch per junction goes per pass (the shortest spur first),
 * so the result does not depend on the order of the curves. Returns the
 * remaining segments; @p counts (optional) receives what was removed.
 * Nothing is removed when @p tolerance <= 0.
 */
template <typename Position>
std::vector<std::pair<std::int64_t, std::int64_t>> PruneBranches(
  std::vector<std::pair<std::int64_t, std::int64_t>> segments, const Position& position,
  double tolerance, PrunedBranches* counts = nullptr)
{
  PrunedBranches removed;
  NormalizeSegments(segments);
  auto length = [&](const AssembledCurve& c) {
    double l = 0.0;
    for (std::size_t i = 0; i + 1 < c.Points.size(); ++i)
    {
      l += (position(c.Points[i + 1]) - position(c.Points[i])).norm();
    }
    return l;
  };
  // Largest distance of a point of @p a to the polyline @p b.
  auto within = [&](const AssembledCurve& a, const AssembledCurve& b) {
    for (std::int64_t id : a.Points)
    {
      const Eigen::Vector3d x = position(id);
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i + 1 < b.Points.size() && best > tolerance; ++i)
      {
        const Eigen::Vector3d p = position(b.Points[i]), e = position(b.Points[i + 1]) - p;
        const double ee = e.squaredNorm();
        const double t = ee > 0.0 ? std::clamp((x - p).dot(e) / ee, 0.0, 1.0) : 0.0;
        best = std::min(best, (p + t * e - x).norm());
      }
      if (!(best <= tolerance))
      {
        return false;
      }
    }
    return true;
  };
  while (tolerance > 0.0)
  {
    std::vector<AssembledCurve> curves = AssembleCurves(segments);
    std::vector<std::int64_t> ends;
    for (const auto& s : segments)
    {
      ends.push_back(s.first);
      ends.push_back(s.second);
    }
    std::sort(ends.begin(), ends.end());
    auto degree = [&](std::int64_t id) {
      const auto r = std::equal_range(ends.begin(), ends.end(), id);
      return static_cast<int>(r.second - r.first);
    };
    struct Branch
    {
      std::int64_t A, B; ///< ends, A <= B (for a spur, A is the junction)
      double Length;
      std::size_t Curve;
      bool Spur;
    };
    std::vector<Branch> branches;
    for (std::size_t k = 0; k < curves.size(); ++k)
    {
      const AssembledCurve& c = curves[k];
      if (c.Closed || c.Points.size() < 2)
      {
        continue;
      }
      const std::int64_t a = c.Points.front(), b = c.Points.back();
      const int da = degree(a), db = degree(b);
      if (da > 2 && db > 2 && a != b)
      {
        branches.push_back({ std::min(a, b), std::max(a, b), length(c), k, false });
      }
      else if ((da > 2 && db == 1) || (da == 1 && db > 2))
      {
        const double l = length(c);
        if (l <= tolerance)
        {
          branches.push_back({ da > 2 ? a : b, da > 2 ? b : a, l, k, true });
        }
      }
    }
    // Candidates in a fixed order: spurs before duplicates, shortest first.
    std::sort(branches.begin(), branches.end(), [](const Branch& p, const Branch& q) {
      if (p.Spur != q.Spur)
      {
        return p.Spur;
      }
      if (p.Spur)
      {
        return p.Length != q.Length ? p.Length < q.Length : std::tie(p.A, p.B) < std::tie(q.A, q.B);
      }
      return std::tie(p.A, p.B, p.Length) < std::tie(q.A, q.B, q.Length);
    });
    std::unordered_set<std::int64_t> touched; // junctions that lost a branch in this pass
    std::vector<std::size_t> drop;
    auto isTouched = [&](std::int64_t id) { return touched.count(id) > 0; };
    for (std::size_t i = 0; i < branches.size(); ++i)
    {
      const Branch& br = branches[i];
      if (br.Spur)
      {
        // The junction has degree >= 3, so it keeps at least two branches.
        if (!isTouched(br.A))
        {
          touched.insert(br.A);
          drop.push_back(br.Curve);
          ++removed.Spurs;
        }
        continue;
      }
      // The longer branches of a group with the same two junctions, each
      // against the shortest one (the first of the group).
      if (i > 0 && !branches[i - 1].Spur && branches[i - 1].A == br.A && branches[i - 1].B == br.B)
      {
        continue; // handled with the first of its group
      }
      for (std::size_t j = i + 1;
           j < branches.size() && branches[j].A == br.A && branches[j].B == br.B; ++j)
      {
        if (!isTouched(br.A) && !isTouched(br.B) &&
          within(curves[branches[j].Curve], curves[br.Curve]))
        {
          touched.insert(br.A);
          touched.insert(br.B);
          drop.push_back(branches[j].Curve);
          ++removed.Duplicates;
        }
      }
    }
    if (drop.empty())
    {
      break;
    }
    std::vector<std::pair<std::int64_t, std::int64_t>> gone;
    for (std::size_t k : drop)
    {
      const auto& p = curves[k].Points;
      for (std::size_t i = 0; i + 1 < p.size(); ++i)
      {
        gone.emplace_back(std::min(p[i], p[i + 1]), std::max(p[i], p[i + 1]));
      }
    }
    std::sort(gone.begin(), gone.end());
    segments.erase(std::remove_if(segments.begin(), segments.end(),
                     [&](const auto& s) { return std::binary_search(gone.begin(), gone.end(), s); }),
      segments.end());
  }
  if (counts)
  {
    *counts = removed;
  }
  return segments;
}

/// GapJoins with every pair of ends allowed.
template <typename Position, typename EndInside, typename Kind>
std::vector<std::pair<std::int64_t, std::int64_t>> GapJoins(
  const std::vector<AssembledCurve>& curves, const Position& position, const EndInside& endInside,
  const Kind& kind, double maxGap)
{
  return GapJoins(curves, position, endInside, kind, maxGap,
    [](std::int64_t, std::int64_t) { return true; });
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
