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
