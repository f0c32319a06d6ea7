/**
 * @file tsCurveSignificance.h
 * @brief How robust a degenerate curve is: the smallest perturbation of the
 * tensor field that could remove it near a point, as a lower bound from the
 * index of the curve (thesis 2.2.2, 5.3), and its significance over the
 * noise floor.
 *
 * VTK-free. A degenerate curve is numerically stable (thesis 2.2.2): in the
 * plane normal to its non-degenerate eigenvector n the pair of coalescing
 * eigenvectors has a singularity of index +-1/2 where the curve crosses
 * (wedge or trisector), and the winding of that line field along a loop
 * around the crossing is the sum of the indices inside (the argument of eq.
 * 5.3). Along a loop gamma where the half gap d = (lambda2 - lambda3) / 2
 * (linear curves) or (lambda1 - lambda2) / 2 (planar curves) stays positive,
 * the eigenvector of the pair that stays simple (minor, resp. major) is
 * defined; a perturbation P of the field with ||P(x)||_2 < min_gamma d
 * anywhere keeps it defined (each eigenvalue moves by at most ||P||_2, the
 * half gap by at most ||P||_2), so the winding along gamma cannot change, and
 * a nonzero winding forces a degenerate point of the same type inside gamma.
 * So no perturbation smaller than min_gamma d removes the curve from the disc
 * that gamma bounds: that minimum is a lower bound of the curve's robustness
 * there (in the spirit of Wang and Hotz's robustness of 2D tensor topology,
 * and of Jankowai, Wang and Hotz 2019).
 *
 * LocalRobustness evaluates it on circles around a curve point, in the plane
 * normal to the curve's tangent, of growing radii (in cell sizes): the
 * largest bound over the circles whose winding is nonzero and keeps the sign
 * first seen (the disc may grow into a cluster of crossings of one sign,
 * which cannot cancel, but not into one that cancels this one). For a curve
 * whose half gap grows linearly, d = s r, the bound at radius R is s R: R
 * over the distance the noise can move the curve. Significance = robustness
 * / noise floor (tsNoiseFloor.h): a curve of significance 3 moves, under
 * noise of the floor's size, by at most a third of the circles' largest
 * radius, and cannot vanish under it.
 */
#ifndef tsCurveSignificance_h
#define tsCurveSignificance_h

#include "tsSymmetricTensor.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace tensorscope
{
namespace degenerate
{

/// Circles of LocalRobustness.
struct RobustnessOptions
{
  /// Radii in cell sizes, ascending. The disc must show the curve's own index
  /// at one of the radii up to FirstRadiusLimit.
  std::vector<double> Radii = { 0.5, 1.0, 2.0, 4.0 };
  double FirstRadiusLimit = 1.0;
  /// Samples on each circle.
  int Samples = 32;
};

/// The bound of LocalRobustness and the circle that gave it.
struct RobustnessBound
{
  double Value = 0.0;  ///< min half gap on the circle (tensor units); 0: none found
  int Winding = 0;     ///< winding of the pair's simple eigenvector, units of pi
  double Radius = 0.0; ///< the circle's radius (world units)
};

namespace detail
{
/// The half gap of the coalescing pair and its eigenvector that stays
/// simple: (minor, (lambda2 - lambda3) / 2) for linear curves, (major,
/// (lambda1 - lambda2) / 2) for planar ones.
inline double PairHalfGap(const Matrix3& deviator, bool linear, Vector3& simple)
{
  const EigenDecomposition e = Decompose(deviator);
  simple = linear ? e.Vectors.col(2) : e.Vectors.col(0);
  return linear ? 0.5 * (e.Values[1] - e.Values[2]) : 0.5 * (e.Values[0] - e.Values[1]);
}
} // namespace detail

/**
 * Lower bound of the perturbation that removes the degenerate curve through
 * @p x (unit @p tangent, @p linear or planar, deviator @p deviatorAtX) from
 * a disc around it; see the file comment. @p cellSize scales the radii.
 * @p field(q, deviator) gives the (interpolated) deviator at q and returns
 * false where the field is not known (outside the domain): a circle reaching
 * there is not used, and no larger one either. Arcs along which the line
 * field turns by more than pi/4 between samples are bisected (up to 4
 * times). A circle is not used where it cannot resolve the winding: its line
 * field still turns by more than pi/3 between two samples (it passes through
 * another degenerate point, to rounding), its projection onto the plane
 * normal to the non-degenerate eigenvector at @p x nearly vanishes, or the
 * total is not within a quarter of an integer (the non-degenerate direction
 * moved too far).
 */
template <typename Field>
RobustnessBound LocalRobustness(const Vector3& x, const Vector3& tangent, bool linear,
  const Matrix3& deviatorAtX, double cellSize, Field&& field,
  const RobustnessOptions& options = RobustnessOptions())
{
  RobustnessBound best;
  if (!(cellSize > 0.0) || !(tangent.norm() > 0.0) || options.Samples < 8)
  {
    return best;
  }
  constexpr double pi = 3.141592653589793;
  // The plane of the pair at x: normal to the non-degenerate eigenvector.
  const EigenDecomposition at = Decompose(deviatorAtX);
  const Vector3 n = linear ? at.Vectors.col(0) : at.Vectors.col(2);
  const Vector3 b1 = n.unitOrthogonal(), b2 = n.cross(b1);
  // The circles' plane: normal to the curve.
  const Vector3 t = tangent.normalized();
  const Vector3 c1 = t.unitOrthogonal(), c2 = t.cross(c1);
  struct Sample
  {
    double Psi = 0.0; ///< angle of the projected pair eigenvector
    double Gap = 0.0; ///< half gap of the pair
    bool Inside = false, Projects = false;
  };
  // The circle of radius r at angle theta.
  auto sample = [&](double radius, double theta) {
    Sample out;
    Matrix3 d;
    out.Inside = field(Vector3(x + radius * (std::cos(theta) * c1 + std::sin(theta) * c2)), d);
    if (out.Inside)
    {
      Vector3 v;
      out.Gap = detail::PairHalfGap(d, linear, v);
      const double p1 = v.dot(b1), p2 = v.dot(b2);
      out.Projects = std::hypot(p1, p2) > 0.5;
      out.Psi = std::atan2(p2, p1);
    }
    return out;
  };
  const int m = options.Samples;
  int sign = 0;
  for (double radiusInCells : options.Radii)
  {
    const double radius = radiusInCells * cellSize;
    // The line field's turn along the circle, modulo pi per step; an arc whose
    // step exceeds pi/4 is bisected (up to 4 times: a circle passing near
    // another degenerate point turns fast there), the gaps' minimum over all
    // samples.
    double minimum = std::numeric_limits<double>::infinity(), total = 0.0;
    bool usable = true, outside = false;
    std::vector<std::pair<double, Sample>> ring(m);
    for (int k = 0; k < m && usable; ++k)
    {
      const double theta = 2.0 * pi * k / m;
      ring[k] = { theta, sample(radius, theta) };
      outside = outside || !ring[k].second.Inside;
      usable = ring[k].second.Inside && ring[k].second.Projects;
    }
    if (outside)
    {
      return best; // outside the domain: neither this circle nor larger ones
    }
    for (int k = 0; k < m && usable; ++k)
    {
      // Arc from sample k to k + 1, refined where it turns too fast.
      std::vector<std::pair<double, Sample>> arc = { ring[k],
        { k + 1 < m ? ring[k + 1].first : 2.0 * pi, ring[(k + 1) % m].second } };
      for (int depth = 0; depth < 4; ++depth)
      {
        std::vector<std::pair<double, Sample>> finer = { arc.front() };
        bool refined = false;
        for (std::size_t j = 0; j + 1 < arc.size() && usable; ++j)
        {
          const double step = std::remainder(arc[j + 1].second.Psi - arc[j].second.Psi, pi);
          if (std::abs(step) > pi / 4.0)
          {
            const double mid = 0.5 * (arc[j].first + arc[j + 1].first);
            const Sample s = sample(radius, mid);
            if (!s.Inside)
            {
              return best;
            }
            usable = s.Projects;
            finer.emplace_back(mid, s);
            refined = true;
          }
          finer.push_back(arc[j + 1]);
        }
        arc.swap(finer);
        if (!refined || !usable)
        {
          break;
        }
      }
      for (std::size_t j = 0; j + 1 < arc.size() && usable; ++j)
      {
        const double step = std::remainder(arc[j + 1].second.Psi - arc[j].second.Psi, pi);
        usable = std::abs(step) <= pi / 3.0;
        total += step;
        minimum = std::min(minimum, arc[j].second.Gap);
      }
    }
    const double turns = total / pi;
    const int winding = static_cast<int>(std::lround(turns));
    usable = usable && std::abs(turns - winding) < 0.25 && winding != 0 &&
      (sign == 0 || (winding > 0) == (sign > 0)) && minimum > 0.0;
    if (!usable)
    {
      if (sign != 0 || radiusInCells >= options.FirstRadiusLimit)
      {
        break; // the disc no longer isolates this curve's index
      }
      continue;
    }
    sign = winding;
    if (minimum > best.Value)
    {
      best.Value = minimum;
      best.Winding = winding;
      best.Radius = radius;
    }
  }
  return best;
}

/// The significance of a curve from its points' robustness values: their
/// median (robust to the transition points, where the bound drops to 0, and
/// to stretches through noise) over @p noiseFloor; 0 for no points. A zero
/// noise floor (an exact field) makes every robust curve infinitely
/// significant: the largest finite double is returned then.
inline double CurveSignificance(std::vector<double> robustness, double noiseFloor)
{
  if (robustness.empty())
  {
    return 0.0;
  }
  const std::size_t mid = robustness.size() / 2;
  std::nth_element(robustness.begin(), robustness.begin() + mid, robustness.end());
  double median = robustness[mid];
  if (robustness.size() % 2 == 0)
  {
    median = 0.5 * (median + *std::max_element(robustness.begin(), robustness.begin() + mid));
  }
  if (!(noiseFloor > 0.0))
  {
    return median > 0.0 ? std::numeric_limits<double>::max() : 0.0;
  }
  return median / noiseFloor;
}

} // namespace degenerate
} // namespace tensorscope

#endif
