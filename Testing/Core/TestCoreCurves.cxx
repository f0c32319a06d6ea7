// Curve assembly and line-field winding (tsCurveAssembly.h).
#include "tsCurveAssembly.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using tensorscope::AssembleCurves;
using tensorscope::LineFieldWinding;

TEST(CurveAssembly, OpenChainClosedLoopAndDuplicates)
{
  // 10-11-12-13 open; 20-21-22-20 closed; duplicates, reversed duplicates and
  // a self-loop that must be ignored; segments in shuffled order.
  std::vector<std::pair<std::int64_t, std::int64_t>> s = { { 12, 11 }, { 20, 21 }, { 13, 12 },
    { 10, 11 }, { 22, 20 }, { 11, 12 }, { 21, 22 }, { 21, 20 }, { 5, 5 } };
  std::shuffle(s.begin(), s.end(), std::mt19937(7));
  const auto curves = AssembleCurves(s);
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_FALSE(curves[0].Closed);
  EXPECT_EQ(curves[0].Points, (std::vector<std::int64_t>{ 10, 11, 12, 13 }));
  EXPECT_TRUE(curves[1].Closed);
  EXPECT_EQ(curves[1].Points.size(), 3u);
  EXPECT_EQ(curves[1].Points[0], 20);
}

TEST(CurveAssembly, JunctionSplitsCurves)
{
  // A Y: three branches meet at 0.
  const auto curves = AssembleCurves({ { 0, 1 }, { 1, 2 }, { 0, 3 }, { 0, 4 }, { 4, 5 } });
  ASSERT_EQ(curves.size(), 3u);
  std::size_t points = 0;
  for (const auto& c : curves)
  {
    EXPECT_FALSE(c.Closed);
    points += c.Points.size();
  }
  EXPECT_EQ(points, 3u + 2u + 3u);
}

TEST(CurveAssembly, Deterministic)
{
  std::vector<std::pair<std::int64_t, std::int64_t>> s;
  for (int i = 0; i < 50; ++i)
  {
    s.emplace_back(i, i + 1);
  }
  auto a = AssembleCurves(s);
  std::shuffle(s.begin(), s.end(), std::mt19937(3));
  auto b = AssembleCurves(s);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].Points, b[0].Points);
}

// A circle of 40 points cut into arcs by missing segments: the gaps inside
// the domain are closed (one loop again); ends on the boundary, ends of the
// other kind, junctions and the two ends of a speck are left alone.
TEST(CurveAssembly, GapJoinsCloseBrokenCurves)
{
  std::vector<Eigen::Vector3d> x;
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < 40; ++i)
  {
    x.emplace_back(std::cos(2 * pi * i / 40), std::sin(2 * pi * i / 40), 0.0);
  }
  const double step = 2 * std::sin(pi / 40); // distance of neighbours
  std::vector<std::pair<std::int64_t, std::int64_t>> s;
  for (int i = 0; i < 40; ++i)
  {
    if (i != 9 && i != 29) // two gaps: 9-10 and 29-30
    {
      s.emplace_back(i, (i + 1) % 40);
    }
  }
  auto position = [&](std::int64_t id) { return x[id]; };
  auto inside = [](std::int64_t) { return true; };
  auto sameKind = [](std::int64_t) { return 0; };
  auto broken = AssembleCurves(s);
  ASSERT_EQ(broken.size(), 2u);
  auto joins = tensorscope::GapJoins(broken, position, inside, sameKind, 1.5 * step);
  ASSERT_EQ(joins.size(), 2u);
  auto t = s;
  t.insert(t.end(), joins.begin(), joins.end());
  auto whole = AssembleCurves(t);
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_TRUE(whole[0].Closed);
  EXPECT_EQ(whole[0].Points.size(), 40u);
  // Gaps wider than the limit stay open.
  EXPECT_TRUE(tensorscope::GapJoins(broken, position, inside, sameKind, 0.9 * step).empty());
  // An end on the boundary is not joined (the other gap still is).
  auto notTen = [](std::int64_t id) { return id != 10; };
  joins = tensorscope::GapJoins(broken, position, notTen, sameKind, 1.5 * step);
  ASSERT_EQ(joins.size(), 1u);
  EXPECT_EQ(std::minmax(joins[0].first, joins[0].second), std::minmax<std::int64_t>(29, 30));
  // A refused pair is not joined (the other gap still is).
  joins = tensorscope::GapJoins(broken, position, inside, sameKind, 1.5 * step,
    [](std::int64_t a, std::int64_t b) { return std::min(a, b) != 9; });
  ASSERT_EQ(joins.size(), 1u);
  EXPECT_EQ(std::minmax(joins[0].first, joins[0].second), std::minmax<std::int64_t>(29, 30));
  // Ends of different kinds (linear / planar) are not joined.
  auto kind = [](std::int64_t id) { return id >= 10 && id <= 29 ? 1 : 0; };
  EXPECT_TRUE(tensorscope::GapJoins(broken, position, inside, kind, 1.5 * step).empty());
  // One arc alone closes on itself when long enough; a 3-point speck does not.
  std::vector<std::pair<std::int64_t, std::int64_t>> arc;
  for (int i = 0; i < 39; ++i)
  {
    arc.emplace_back(i, i + 1);
  }
  EXPECT_EQ(tensorscope::GapJoins(AssembleCurves(arc), position, inside, sameKind, 1.5 * step).size(), 1u);
  EXPECT_TRUE(tensorscope::GapJoins(AssembleCurves({ { 0, 1 }, { 1, 2 } }), position, inside, sameKind, 10.0).empty());
  // A junction (three curves end at 0) is not an end.
  auto y = AssembleCurves({ { 0, 1 }, { 0, 2 }, { 0, 3 } });
  auto joinsY = tensorscope::GapJoins(y, position, inside, sameKind, 10.0);
  for (const auto& j : joinsY)
  {
    EXPECT_NE(j.first, 0);
    EXPECT_NE(j.second, 0);
  }
}

TEST(LineFieldWinding, KnownWindings)
{
  const double pi = 3.14159265358979323846;
  const int n = 64;
  std::vector<Eigen::Vector3d> loop;
  for (int i = 0; i < n; ++i)
  {
    const double a = 2 * pi * i / n;
    loop.emplace_back(std::cos(a), std::sin(a), 0.3);
  }
  auto field = [&](auto direction) {
    std::vector<Eigen::Vector3d> f;
    for (int i = 0; i < n; ++i)
    {
      f.push_back(direction(2 * pi * i / n));
    }
    return f;
  };
  // Constant direction: 0. Tangent of a circle: 2 (i.e. 2 pi). A line field
  // turning by half a turn (Moebius-like): 1. Opposite sense: -1. Signs of the
  // vectors flipping at random must not matter.
  EXPECT_EQ(LineFieldWinding(loop, field([](double) { return Eigen::Vector3d(1, 0, 0); })), 0);
  EXPECT_EQ(LineFieldWinding(loop, field([](double a) {
    return Eigen::Vector3d(-std::sin(a), std::cos(a), 0.2);
  })), 2);
  EXPECT_EQ(LineFieldWinding(loop, field([](double a) {
    return Eigen::Vector3d(std::cos(a / 2), std::sin(a / 2), 0);
  })), 1);
  EXPECT_EQ(LineFieldWinding(loop, field([](double a) {
    return Eigen::Vector3d(std::cos(-a / 2), std::sin(-a / 2), 0);
  })), -1);
  std::mt19937 random(11);
  auto flipped = field([](double a) { return Eigen::Vector3d(-std::sin(a), std::cos(a), 0); });
  for (auto& v : flipped)
  {
    if (random() % 2)
    {
      v = -v;
    }
  }
  double residual = 1.0;
  EXPECT_EQ(LineFieldWinding(loop, flipped, &residual), 2);
  EXPECT_LT(residual, 1e-9);
  // Reversing the loop's orientation keeps the winding (normal flips too).
  std::reverse(loop.begin(), loop.end());
  std::reverse(flipped.begin(), flipped.end());
  EXPECT_EQ(LineFieldWinding(loop, flipped), 2);
}

// A circle of 40 points (ids 0-39) found twice in places, as a curve in a
// face tangent to its degenerate plane is: a second branch between points 4
// and 8 a tenth of a step beside the circle (ids 100-102), and short spurs
// from points 15 and 30 (ids 200-201, 300). PruneBranches leaves the circle
// alone, as one closed loop, in any segment order; a genuine crossing of two
// long lines and a spur longer than the tolerance are kept; tolerance 0
// changes nothing.
TEST(CurveAssembly, PruneBranchesLeavesOneLoop)
{
  std::vector<Eigen::Vector3d> x(400, Eigen::Vector3d::Zero());
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < 40; ++i)
  {
    x[i] = Eigen::Vector3d(std::cos(2 * pi * i / 40), std::sin(2 * pi * i / 40), 0.0);
  }
  const double step = 2 * std::sin(pi / 40);
  for (int k = 0; k < 3; ++k)
  {
    x[100 + k] = x[5 + k] + Eigen::Vector3d(0, 0, 0.1 * step);
  }
  x[200] = x[15] + Eigen::Vector3d(0, 0, 0.3 * step);
  x[201] = x[200] + Eigen::Vector3d(0.2 * step, 0, 0.2 * step);
  x[300] = x[30] + Eigen::Vector3d(0, 0, 0.5 * step);
  std::vector<std::pair<std::int64_t, std::int64_t>> s;
  for (int i = 0; i < 40; ++i)
  {
    s.emplace_back(i, (i + 1) % 40);
  }
  const std::vector<std::pair<std::int64_t, std::int64_t>> extra = { { 4, 100 }, { 100, 101 },
    { 101, 102 }, { 102, 8 }, { 15, 200 }, { 200, 201 }, { 30, 300 } };
  s.insert(s.end(), extra.begin(), extra.end());
  auto position = [&](std::int64_t id) { return x[id]; };
  ASSERT_EQ(AssembleCurves(s).size(), 7u); // split at the junctions 4, 8, 15 and 30
  for (unsigned seed : { 1u, 2u, 3u })
  {
    std::shuffle(s.begin(), s.end(), std::mt19937(seed));
    tensorscope::PrunedBranches counts;
    const auto kept = tensorscope::PruneBranches(s, position, step, &counts);
    EXPECT_EQ(counts.Duplicates, 1);
    EXPECT_EQ(counts.Spurs, 2);
    const auto curves = AssembleCurves(kept);
    ASSERT_EQ(curves.size(), 1u);
    EXPECT_TRUE(curves[0].Closed);
    std::vector<std::int64_t> ids = curves[0].Points;
    std::sort(ids.begin(), ids.end());
    ASSERT_EQ(ids.size(), 40u);
    EXPECT_EQ(ids.back(), 39); // the circle's own points, not the branch's
  }
  // The branch is kept when it lies farther from the circle than the
  // tolerance, and so is a spur longer than it.
  tensorscope::PrunedBranches counts;
  auto kept = tensorscope::PruneBranches(s, position, 0.05 * step, &counts);
  EXPECT_EQ(counts.Duplicates, 0);
  EXPECT_EQ(counts.Spurs, 0);
  EXPECT_EQ(AssembleCurves(kept).size(), 7u);
  kept = tensorscope::PruneBranches(s, position, 0.55 * step, &counts);
  EXPECT_EQ(counts.Duplicates, 1);
  EXPECT_EQ(counts.Spurs, 1); // 30-300 (0.5 step) goes, 15-200-201 (0.58) stays
  EXPECT_EQ(AssembleCurves(kept).size(), 2u);
  EXPECT_EQ(tensorscope::PruneBranches(s, position, 0.0).size(), s.size());
  // Two long lines crossing at one point (a junction of degree 4) and a
  // three-branch star whose branches are all spurs: the crossing is left
  // whole, the star keeps two branches.
  std::vector<Eigen::Vector3d> y(32, Eigen::Vector3d::Zero());
  std::vector<std::pair<std::int64_t, std::int64_t>> cross;
  for (int i = 0; i < 10; ++i)
  {
    y[i] = Eigen::Vector3d(i - 5.0, 0, 0);
    y[10 + i] = Eigen::Vector3d(0, i - 5.0, 0);
  }
  y[15] = y[5]; // the crossing is point 5
  for (int i = 0; i + 1 < 10; ++i)
  {
    cross.emplace_back(i, i + 1);
    cross.emplace_back(i == 5 ? 5 : 10 + i, i + 1 == 5 ? 5 : 11 + i);
  }
  auto py = [&](std::int64_t id) { return y[id]; };
  tensorscope::PrunedBranches c2;
  EXPECT_EQ(tensorscope::PruneBranches(cross, py, 1.0, &c2).size(), 18u);
  EXPECT_EQ(c2.Spurs + c2.Duplicates, 0);
  y[20] = Eigen::Vector3d(100, 0, 0);
  y[21] = Eigen::Vector3d(100.3, 0, 0);
  y[22] = Eigen::Vector3d(100, 0.4, 0);
  y[23] = Eigen::Vector3d(100, 0, 0.5);
  const auto star = tensorscope::PruneBranches({ { 20, 21 }, { 20, 22 }, { 20, 23 } }, py, 1.0, &c2);
  EXPECT_EQ(c2.Spurs, 1);
  ASSERT_EQ(star.size(), 2u);
  EXPECT_EQ(star[0], (std::pair<std::int64_t, std::int64_t>(20, 22))); // the shortest went
}
