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
