// Unit tests of tsHyperstreamline.h: the Dormand-Prince tracer on fields with
// known eigenvector lines, sign alignment, the stop criteria, closed orbits
// and limit cycles, and the evenly spaced placement (Jobard-Lefer in 3D) on
// slabs and circles.
#include "tsHyperstreamline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

namespace ts = tensorscope;
namespace hs = tensorscope::hyperstreamline;
using ts::Matrix3;
using ts::Vector3;

namespace
{
const double Pi = 3.14159265358979323846;

/// Major eigenvector field circular around the z axis: T = v v^T + c e_z e_z^T
/// with v = (-y, x, 0): eigenvalues r^2 (tangential), c (axial), 0 (radial).
struct CircularField
{
  double C = 0.25;
  bool operator()(const Vector3& p, Matrix3& t) const
  {
    const Vector3 v(-p[1], p[0], 0.0);
    t = v * v.transpose();
    t(2, 2) += this->C;
    return std::abs(p[0]) <= 2.0 && std::abs(p[1]) <= 2.0 && std::abs(p[2]) <= 1.0;
  }
};

/// T = d d^T / |d|^2 + Epsilon I with d = e_theta + Kappa (R0 - r) e_r in the
/// box |x|, |y| <= 2, |z| <= 1: Kappa = 0 gives circular major lines around
/// the z axis (a small isotropic part: eigenvalues 1 + Epsilon, Epsilon,
/// Epsilon); Kappa > 0 lines that spiral onto the circle r = R0 along +d (in
/// from outside, out from inside) and away from it along -d.
struct SpiralField
{
  double Kappa = 0.0;
  double R0 = 1.0;
  double Epsilon = 0.1;
  bool operator()(const Vector3& p, Matrix3& t) const
  {
    const double r = std::hypot(p[0], p[1]);
    const Vector3 er = r > 0.0 ? Vector3(p[0] / r, p[1] / r, 0.0) : Vector3(1.0, 0.0, 0.0);
    const Vector3 et(-er[1], er[0], 0.0);
    const Vector3 d = (et + this->Kappa * (this->R0 - r) * er).normalized();
    t = d * d.transpose() + this->Epsilon * Matrix3::Identity();
    return std::abs(p[0]) <= 2.0 && std::abs(p[1]) <= 2.0 && std::abs(p[2]) <= 1.0;
  }
};

/// A field in a box whose major eigenvector n(p) = (cos a, sin a, 0) turns
/// with a = 2x + y: curved lines in every z plane.
struct TurningField
{
  bool operator()(const Vector3& p, Matrix3& t) const
  {
    const double a = 2.0 * p[0] + p[1];
    const Vector3 n(std::cos(a), std::sin(a), 0.0);
    const Vector3 m(-n[1], n[0], 0.0);
    t = 3.0 * n * n.transpose() + 2.0 * m * m.transpose();
    t(2, 2) += 1.0;
    return p.cwiseAbs().maxCoeff() <= 1.0;
  }
};

/// The default field of vtkLinearTensorFieldSource on [-0.5, 0.5]^3:
/// T = [[x, y, 0], [y, -x, 0], [0, 0, 1]], linear degenerate on the z axis.
struct LinearField
{
  bool operator()(const Vector3& p, Matrix3& t) const
  {
    t << p[0], p[1], 0.0, p[1], -p[0], 0.0, 0.0, 0.0, 1.0;
    return p.cwiseAbs().maxCoeff() <= 0.5;
  }
};

/// A slab [0, 2] x [0, 2] x [0, 0.6]; the major eigenvector turns with z
/// (angle k z) in the xy plane, the minor is e_z.
struct SlabField
{
  double K = 0.0;
  bool operator()(const Vector3& p, Matrix3& t) const
  {
    const double a = this->K * p[2];
    const Vector3 n(std::cos(a), std::sin(a), 0.0);
    const Vector3 m(-n[1], n[0], 0.0);
    t = 3.0 * n * n.transpose() + 2.0 * m * m.transpose();
    t(2, 2) += 1.0;
    return p[0] >= 0.0 && p[0] <= 2.0 && p[1] >= 0.0 && p[1] <= 2.0 && p[2] >= 0.0 && p[2] <= 0.6;
  }
};

double SegmentDistance(const Vector3& p, const Vector3& a, const Vector3& b)
{
  const Vector3 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

/// Distance from @p p to the polyline @p line.
double LineDistance(const Vector3& p, const hs::Line& line)
{
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.Points.size(); ++i)
  {
    best = std::min(best, SegmentDistance(p, line.Points[i].Position, line.Points[i + 1].Position));
  }
  if (line.Points.size() == 1)
  {
    best = (p - line.Points[0].Position).norm();
  }
  return best;
}

/// Turns about the z axis along the polyline (unwrapped polar angle / 2 pi).
double Turns(const hs::Line& line)
{
  double angle = 0.0;
  for (std::size_t i = 1; i < line.Points.size(); ++i)
  {
    const Vector3& a = line.Points[i - 1].Position;
    const Vector3& b = line.Points[i].Position;
    angle += std::atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]);
  }
  return std::abs(angle) / (2.0 * Pi);
}

/// Options as vtkHyperstreamlines sets them for a cell size @p h (defaults).
hs::Options CellOptions(double h)
{
  hs::Options o;
  o.InitialStep = 0.5 * h;
  o.MinimumStep = 0.01 * h;
  o.MaximumStep = h;
  o.Tolerance = 1e-4 * h;
  o.ClosedOrbitTolerance = 0.1 * h;
  return o;
}

void ExpectNoReversal(const hs::Line& line)
{
  for (std::size_t i = 1; i < line.Points.size(); ++i)
  {
    const Vector3 chord = line.Points[i].Position - line.Points[i - 1].Position;
    ASSERT_GT(line.Points[i].Tangent.dot(line.Points[i - 1].Tangent), 0.0) << "tangent flip at " << i;
    ASSERT_GT(chord.dot(line.Points[i].Tangent), 0.0) << "chord against tangent at " << i;
    ASSERT_GT(chord.dot(line.Points[i - 1].Tangent), 0.0) << "chord against tangent at " << i;
  }
}
} // namespace

TEST(Hyperstreamline, RelativeGap)
{
  EXPECT_DOUBLE_EQ(hs::RelativeGap(Vector3(1, 1, 1), hs::Major), 0.0);
  EXPECT_DOUBLE_EQ(hs::RelativeGap(Vector3(0, 0, 0), hs::Minor), 0.0);
  EXPECT_DOUBLE_EQ(hs::RelativeGap(Vector3(2, -1, -1), hs::Minor), 0.0);
  EXPECT_NEAR(hs::RelativeGap(Vector3(2, -1, -1), hs::Major), 3.0 / std::sqrt(6.0), 1e-15);
  EXPECT_DOUBLE_EQ(hs::RelativeGap(Vector3(2, -1, -1), hs::Medium), 0.0);
  EXPECT_NEAR(hs::RelativeGap(Vector3(1, 0, -1), hs::Medium), 1.0 / std::sqrt(2.0), 1e-15);
}

TEST(Hyperstreamline, CircularFieldFullRevolution)
{
  // Cell size h = 0.05: steps from 0.5 h, error per step <= 1e-7 h.
  const double h = 0.05;
  CircularField field;
  hs::Options o;
  o.Field = hs::Major;
  o.InitialStep = 0.5 * h;
  o.MinimumStep = 1e-3 * h;
  o.MaximumStep = 2.0 * h;
  o.Tolerance = 1e-7 * h;
  o.IntegrationDirection = hs::Forward;
  o.DetectClosedOrbits = false; // the integration itself over exactly one turn
  for (double radius : { 0.7, 1.0, 1.5 })
  {
    o.MaximumLength = 2.0 * Pi * radius;
    hs::Tracer<CircularField> tracer(field, o);
    const hs::Line line = tracer.Trace(Vector3(radius, 0.0, 0.25));
    ASSERT_TRUE(line.SeedValid);
    EXPECT_EQ(line.ForwardReason, hs::MaximumLength);
    EXPECT_EQ(line.BackwardReason, hs::NotIntegrated);
    ASSERT_GT(line.Points.size(), 20u);
    double worst = 0.0, worstZ = 0.0;
    for (const hs::LinePoint& q : line.Points)
    {
      worst = std::max(worst, std::abs(std::hypot(q.Position[0], q.Position[1]) - radius));
      worstZ = std::max(worstZ, std::abs(q.Position[2] - 0.25));
      // the stored frame is the decomposition there: the tangent is the major
      EXPECT_NEAR(std::abs(q.Tangent.dot(q.Frame.Vectors.col(0))), 1.0, 1e-12);
    }
    EXPECT_LE(worst, 1e-3 * h) << "radius " << radius;
    std::cout << "radius " << radius << ": largest deviation " << worst / h << " cell sizes over "
              << line.Points.size() << " points\n";
    EXPECT_LE(worstZ, 1e-12);
    // A full revolution ends where it started.
    EXPECT_LE((line.Points.back().Position - line.Points.front().Position).norm(), 1e-3 * h);
    EXPECT_NEAR(line.Length(), 2.0 * Pi * radius, 1e-9);
    ExpectNoReversal(line);
  }
}

TEST(Hyperstreamline, BothDirectionsAndOrder)
{
  CircularField field;
  hs::Options o;
  o.InitialStep = 0.01;
  o.MaximumStep = 0.05;
  o.Tolerance = 1e-8;
  o.MaximumLength = 1.0;
  hs::Tracer<CircularField> tracer(field, o);
  const hs::Line line = tracer.Trace(Vector3(1.0, 0.0, 0.0));
  ASSERT_TRUE(line.SeedValid);
  EXPECT_EQ(line.ForwardReason, hs::MaximumLength);
  EXPECT_EQ(line.BackwardReason, hs::MaximumLength);
  EXPECT_NEAR(line.Length(), 2.0, 1e-9);
  // arc length increases along the polyline, through 0 at the seed
  for (std::size_t i = 1; i < line.Points.size(); ++i)
  {
    EXPECT_GT(line.Points[i].ArcLength, line.Points[i - 1].ArcLength);
  }
  ExpectNoReversal(line);
}

TEST(Hyperstreamline, NoSignFlips)
{
  TurningField field;
  hs::Options o;
  o.InitialStep = 0.05;
  o.MaximumStep = 0.2; // large steps: stages see strongly turned eigenvectors
  o.Tolerance = 1e-4;
  for (int f : { hs::Major, hs::Medium })
  {
    o.Field = f;
    hs::Tracer<TurningField> tracer(field, o);
    for (double y = -0.8; y <= 0.8; y += 0.4)
    {
      const hs::Line line = tracer.Trace(Vector3(0.1, y, 0.3));
      ASSERT_TRUE(line.SeedValid);
      EXPECT_EQ(line.ForwardReason, hs::OutOfDomain);
      EXPECT_EQ(line.BackwardReason, hs::OutOfDomain);
      ExpectNoReversal(line);
      // Stays tangent to the chosen eigenvector field (up to the tolerance).
      for (const hs::LinePoint& q : line.Points)
      {
        const double a = 2.0 * q.Position[0] + q.Position[1];
        const Vector3 n = f == hs::Major ? Vector3(std::cos(a), std::sin(a), 0.0)
                                         : Vector3(-std::sin(a), std::cos(a), 0.0);
        EXPECT_NEAR(std::abs(q.Tangent.dot(n)), 1.0, 1e-12);
      }
    }
  }
}

TEST(Hyperstreamline, StopsAtBoundary)
{
  LinearField field;
  hs::Options o;
  o.Field = hs::Major; // e_z everywhere: straight up and down
  o.MinimumStep = 1e-4;
  hs::Tracer<LinearField> tracer(field, o);
  const hs::Line line = tracer.Trace(Vector3(0.2, 0.1, 0.0));
  EXPECT_EQ(line.ForwardReason, hs::OutOfDomain);
  EXPECT_EQ(line.BackwardReason, hs::OutOfDomain);
  EXPECT_NEAR(line.Points.front().Position[2], -0.5, 1e-4);
  EXPECT_NEAR(line.Points.back().Position[2], 0.5, 1e-4);
}

TEST(Hyperstreamline, StopsAtDegenerateCurve)
{
  // Medium eigenvector of the linear field: along +-e_x on the positive x
  // axis (radial), so lines from there run into the degenerate z axis.
  LinearField field;
  hs::Options o;
  o.Field = hs::Medium;
  o.InitialStep = 0.05;
  o.MinimumStep = 1e-4;
  o.MaximumStep = 0.1;
  o.Tolerance = 1e-6;
  hs::Tracer<LinearField> tracer(field, o);
  const double cell = 0.1; // the 11^3 grid of vtkLinearTensorFieldSource
  for (double z : { -0.3, 0.0, 0.4 })
  {
    const hs::Line line = tracer.Trace(Vector3(0.3, 0.0, z));
    ASSERT_TRUE(line.SeedValid);
    const bool backwardIn = line.Points.front().Position[0] < 0.3;
    const hs::LinePoint& inner = backwardIn ? line.Points.front() : line.Points.back();
    const hs::StopReason innerReason = backwardIn ? line.BackwardReason : line.ForwardReason;
    EXPECT_EQ(innerReason, hs::Degenerate);
    EXPECT_LE(std::hypot(inner.Position[0], inner.Position[1]), cell);
    EXPECT_NEAR(inner.Position[2], z, 1e-12);
    ExpectNoReversal(line);
  }
  // A seed on the axis itself is rejected as degenerate.
  const hs::Line onAxis = tracer.Trace(Vector3(0.0, 0.0, 0.1));
  EXPECT_FALSE(onAxis.SeedValid);
  EXPECT_EQ(onAxis.ForwardReason, hs::Degenerate);
}

TEST(Hyperstreamline, BadSeedsAndZeroTensors)
{
  LinearField field;
  hs::Options o;
  hs::Tracer<LinearField> tracer(field, o);
  const hs::Line outside = tracer.Trace(Vector3(2.0, 0.0, 0.0));
  EXPECT_FALSE(outside.SeedValid);
  EXPECT_TRUE(outside.Points.empty());
  EXPECT_EQ(outside.ForwardReason, hs::OutOfDomain);
  auto zero = [](const Vector3&, Matrix3& t) {
    t.setZero();
    return true;
  };
  hs::Tracer<decltype(zero)> zeroTracer(zero, o);
  const hs::Line z = zeroTracer.Trace(Vector3(0.0, 0.0, 0.0));
  EXPECT_FALSE(z.SeedValid);
  EXPECT_EQ(z.ForwardReason, hs::Degenerate);
  // A field that becomes zero halfway: the line stops (degenerate) before.
  auto half = [](const Vector3& p, Matrix3& t) {
    t.setZero();
    if (p[0] < 0.5)
    {
      t.diagonal() << 3.0, 2.0, 1.0;
    }
    return std::abs(p[0]) <= 1.0;
  };
  hs::Tracer<decltype(half)> halfTracer(half, o);
  const hs::Line hl = halfTracer.Trace(Vector3(0.0, 0.0, 0.0));
  EXPECT_EQ(hl.ForwardReason, hs::Degenerate);
  EXPECT_EQ(hl.BackwardReason, hs::OutOfDomain);
  EXPECT_LT(hl.Points.back().Position[0], 0.5);
  EXPECT_GT(hl.Points.back().Position[0], 0.49);
}

TEST(Hyperstreamline, EigenvalueRangeAndLimits)
{
  // The medium eigenvalue of the linear field is r: stop where r > 0.2.
  LinearField field;
  hs::Options o;
  o.Field = hs::Medium;
  o.UseEigenvalueRange = true;
  o.EigenvalueRange[0] = 0.05;
  o.EigenvalueRange[1] = 0.2;
  o.MinimumStep = 1e-5;
  hs::Tracer<LinearField> tracer(field, o);
  const hs::Line line = tracer.Trace(Vector3(0.1, 0.0, 0.0));
  EXPECT_EQ(line.ForwardReason, hs::EigenvalueRange);
  EXPECT_EQ(line.BackwardReason, hs::EigenvalueRange);
  EXPECT_NEAR(line.Points.front().Frame.Values[1], 0.05, 1e-3);
  EXPECT_NEAR(line.Points.back().Frame.Values[1], 0.2, 1e-3);
  o.UseEigenvalueRange = false;
  o.MaximumNumberOfSteps = 3;
  o.MaximumStep = 0.01;
  o.InitialStep = 0.01;
  hs::Tracer<LinearField> limited(field, o);
  const hs::Line few = limited.Trace(Vector3(0.1, 0.0, 0.0));
  EXPECT_EQ(few.ForwardReason, hs::MaximumSteps);
  EXPECT_EQ(few.Points.size(), 7u);
}

namespace
{
/// Minimum distance between different lines and the largest distance from a
/// probe point of the slab interior to the nearest line.
void SlabStatistics(const std::vector<hs::Line>& lines, double& minSeparation, double& maxGap)
{
  minSeparation = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < lines.size(); ++i)
  {
    for (std::size_t j = 0; j < lines.size(); ++j)
    {
      if (i == j)
      {
        continue;
      }
      for (const hs::LinePoint& q : lines[i].Points)
      {
        minSeparation = std::min(minSeparation, LineDistance(q.Position, lines[j]));
      }
    }
  }
  maxGap = 0.0;
  for (double z = 0.05; z < 0.6; z += 0.1)
  {
    for (double y = 0.05; y < 2.0; y += 0.1)
    {
      for (double x = 0.05; x < 2.0; x += 0.1)
      {
        double nearest = std::numeric_limits<double>::infinity();
        for (const hs::Line& line : lines)
        {
          nearest = std::min(nearest, LineDistance(Vector3(x, y, z), line));
        }
        maxGap = std::max(maxGap, 2.0 * nearest); // diameter of the empty ball
      }
    }
  }
}
} // namespace

TEST(Hyperstreamline, EvenlySpacedSlab)
{
  for (double k : { 0.0, 2.0 })
  {
    SlabField field;
    field.K = k;
    hs::Options o;
    o.InitialStep = 0.05;
    o.MaximumStep = 0.05; // at most d_test / 2
    o.MinimumStep = 1e-4;
    o.Tolerance = 1e-6;
    hs::Tracer<SlabField> tracer(field, o);
    hs::SeedingOptions seeding;
    seeding.Separation = 0.2;
    seeding.TestRatio = 0.5;
    const double bounds[6] = { 0, 2, 0, 2, 0, 0.6 };
    std::copy(bounds, bounds + 6, seeding.Bounds);
    const std::vector<hs::Line> lines =
      hs::EvenlySpacedLines(tracer, seeding, std::vector<Vector3>(), hs::Major);
    ASSERT_GT(lines.size(), 10u);
    double minSeparation = 0.0, maxGap = 0.0;
    SlabStatistics(lines, minSeparation, maxGap);
    std::cout << "slab k=" << k << ": " << lines.size() << " lines, minimum separation "
              << minSeparation / seeding.Separation << " d_sep, largest gap "
              << maxGap / seeding.Separation << " d_sep\n";
    EXPECT_GE(minSeparation, 0.5 * seeding.Separation) << "k " << k;
    EXPECT_LE(maxGap, 2.0 * seeding.Separation) << "k " << k;
    for (const hs::Line& line : lines)
    {
      ExpectNoReversal(line);
    }
    // Deterministic.
    const std::vector<hs::Line> again =
      hs::EvenlySpacedLines(tracer, seeding, std::vector<Vector3>(), hs::Major);
    ASSERT_EQ(again.size(), lines.size());
    for (std::size_t i = 0; i < lines.size(); ++i)
    {
      ASSERT_EQ(again[i].Points.size(), lines[i].Points.size());
      EXPECT_EQ(again[i].Points.back().Position, lines[i].Points.back().Position);
    }
  }
}

TEST(Hyperstreamline, EvenlySpacedClosedLoops)
{
  // Circular lines: every loop closes on itself (TooClose) instead of
  // winding around forever.
  CircularField field;
  hs::Options o;
  o.InitialStep = 0.05;
  o.MaximumStep = 0.1;
  o.Tolerance = 1e-6;
  o.MaximumNumberOfSteps = 100000;
  hs::Tracer<CircularField> tracer(field, o);
  hs::SeedingOptions seeding;
  seeding.Separation = 0.25;
  const double bounds[6] = { -1.5, 1.5, -1.5, 1.5, -0.25, 0.25 };
  std::copy(bounds, bounds + 6, seeding.Bounds);
  const std::vector<hs::Line> lines =
    hs::EvenlySpacedLines(tracer, seeding, { Vector3(1.0, 0.0, 0.0) }, hs::Major);
  ASSERT_GT(lines.size(), 3u);
  // Each loop is a closed orbit: traced backward once round, ended on its seed.
  EXPECT_EQ(lines[0].BackwardReason, hs::ClosedOrbit);
  EXPECT_EQ(lines[0].ForwardReason, hs::ClosedOrbit);
  EXPECT_EQ(lines[0].Points.front().Position, lines[0].Points.back().Position);
  EXPECT_EQ(lines[0].Points.back().Position, Vector3(1.0, 0.0, 0.0));
  EXPECT_NEAR(lines[0].Length(), 2.0 * Pi, 0.01 * 2.0 * Pi);
  // tau capped at a tenth of d_test
  EXPECT_LE(tracer.GetClosedOrbitTolerance(), 0.1 * seeding.TestRatio * seeding.Separation);
  int closed = 0;
  for (const hs::Line& line : lines)
  {
    if (line.BackwardReason == hs::ClosedOrbit)
    {
      ++closed;
      EXPECT_EQ(line.Points.front().Position, line.Points.back().Position);
      const double r = std::hypot(line.Points.back().Position[0], line.Points.back().Position[1]);
      EXPECT_NEAR(line.Length(), 2.0 * Pi * r, 0.01 * 2.0 * Pi * r);
    }
    EXPECT_NE(line.ForwardReason, hs::MaximumSteps);
    EXPECT_NE(line.BackwardReason, hs::MaximumSteps);
    ExpectNoReversal(line);
  }
  std::cout << lines.size() << " evenly spaced circular lines, " << closed << " closed orbits\n";
  EXPECT_GE(closed, 3);
  // Different lines keep their distance: closing does not cross a neighbour.
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < lines.size(); ++i)
  {
    for (std::size_t j = i + 1; j < lines.size(); ++j)
    {
      for (const hs::LinePoint& q : lines[i].Points)
      {
        nearest = std::min(nearest, LineDistance(q.Position, lines[j]));
      }
    }
  }
  EXPECT_GE(nearest, seeding.TestRatio * seeding.Separation - tracer.GetClosedOrbitTolerance());

  // Without closed-orbit detection the first loop stops short of its seed.
  o.DetectClosedOrbits = false;
  hs::Tracer<CircularField> open(field, o);
  const std::vector<hs::Line> unclosed =
    hs::EvenlySpacedLines(open, seeding, { Vector3(1.0, 0.0, 0.0) }, hs::Major);
  ASSERT_FALSE(unclosed.empty());
  EXPECT_EQ(unclosed[0].BackwardReason, hs::TooClose);
  EXPECT_EQ(unclosed[0].ForwardReason, hs::TooClose);
  EXPECT_LT(unclosed[0].Length(), 2.0 * Pi * 1.0 + 0.25);
}

// A line handed over between tracers that own complementary half spaces (as
// the pieces of a distributed data set do) takes exactly the steps of one
// tracer that owns everything: same points, bit for bit, and the same stop.
TEST(Hyperstreamline, HandOverContinuesExactly)
{
  TurningField field;
  hs::Options o;
  o.InitialStep = 0.02;
  o.MaximumStep = 0.02;
  o.Tolerance = 1e-7;
  o.MaximumLength = 3.0;
  o.IntegrationDirection = hs::Forward;
  hs::Tracer<TurningField> whole(field, o);
  const Vector3 seed(0.05, 0.1, 0.3);
  const hs::Line serial = whole.Trace(seed);
  ASSERT_TRUE(serial.SeedValid);
  ASSERT_GT(serial.Points.size(), 20u);

  // Tracer k owns the slabs where floor(4 x + 3 y) has parity k.
  auto owner = [](const Vector3& p) { return int(std::floor(4.0 * p[0] + 3.0 * p[1])) & 1; };
  hs::Tracer<TurningField> part0(field, o), part1(field, o);
  part0.SetLeaveTest([&](const Vector3& p) { return owner(p) != 0; });
  part1.SetLeaveTest([&](const Vector3& p) { return owner(p) != 1; });
  hs::Tracer<TurningField>* parts[2] = { &part0, &part1 };
  ASSERT_EQ(owner(seed), 0);
  hs::IntegrationState ends[2];
  hs::Line first = part0.Trace(seed, hs::Tracer<TurningField>::StopTest(), ends);
  ASSERT_TRUE(first.SeedValid);
  std::vector<hs::LinePoint> points = first.Points;
  hs::StopReason reason = first.ForwardReason;
  hs::IntegrationState state = ends[1];
  int handovers = 0;
  while (reason == hs::HandedOver && handovers < 1000)
  {
    ++handovers;
    reason = parts[owner(state.Position)]->Continue(state, 1.0, points, {});
  }
  EXPECT_GE(handovers, 3);
  EXPECT_EQ(reason, serial.ForwardReason);
  ASSERT_EQ(points.size(), serial.Points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    EXPECT_EQ(points[i].Position, serial.Points[i].Position) << "point " << i;
    EXPECT_EQ(points[i].ArcLength, serial.Points[i].ArcLength) << "point " << i;
  }
  // A seed in a region the tracer does not own starts no line.
  const hs::Line foreign = part1.Trace(seed);
  EXPECT_FALSE(foreign.SeedValid);
  EXPECT_EQ(foreign.ForwardReason, hs::HandedOver);
}

// Closed orbits: a line on a circular major field closes after exactly one
// turn, on its seed (first point == last point), with ClosedOrbit in both
// directions and the length of the circle; without detection it winds round
// until the number of steps runs out.
TEST(Hyperstreamline, ClosedOrbitStopsAfterOneTurn)
{
  const double h = 0.05; // cell size
  SpiralField field;     // Kappa = 0: T = e_theta e_theta^T + 0.1 I
  for (double radius : { 0.3, 1.0, 1.7 })
  {
    const Vector3 seed(radius * std::cos(0.4), radius * std::sin(0.4), 0.2);
    hs::Options o = CellOptions(h);
    hs::Tracer<SpiralField> tracer(field, o);
    EXPECT_DOUBLE_EQ(tracer.GetClosedOrbitTolerance(), 0.1 * h);
    const hs::Line line = tracer.Trace(seed);
    ASSERT_TRUE(line.SeedValid);
    EXPECT_EQ(line.BackwardReason, hs::ClosedOrbit) << radius;
    EXPECT_EQ(line.ForwardReason, hs::ClosedOrbit) << radius;
    ASSERT_GT(line.Points.size(), 10u);
    EXPECT_EQ(line.Points.front().Position, line.Points.back().Position) << radius;
    EXPECT_EQ(line.Points.back().Position, seed);
    const double circle = 2.0 * Pi * radius;
    EXPECT_NEAR(line.Length(), circle, 0.01 * circle) << radius;
    EXPECT_NEAR(Turns(line), 1.0, 0.01) << radius;
    // Traced backward (the first direction): arc lengths from -L to 0.
    EXPECT_DOUBLE_EQ(line.Points.back().ArcLength, 0.0);
    EXPECT_LT(line.Points.front().ArcLength, 0.0);
    ExpectNoReversal(line);
    std::cout << "radius " << radius << ": closed after " << Turns(line) << " turns, length error "
              << (line.Length() - circle) / circle << ", " << line.Points.size() << " points\n";

    // One direction only: the same orbit traced forward, arc lengths 0 to L.
    o.IntegrationDirection = hs::Forward;
    hs::Tracer<SpiralField> forward(field, o);
    const hs::Line f = forward.Trace(seed);
    EXPECT_EQ(f.ForwardReason, hs::ClosedOrbit);
    EXPECT_EQ(f.BackwardReason, hs::NotIntegrated);
    EXPECT_EQ(f.Points.front().Position, seed);
    EXPECT_EQ(f.Points.back().Position, seed);
    EXPECT_NEAR(f.Points.back().ArcLength, circle, 0.01 * circle);
    EXPECT_NEAR(f.Points.back().Tangent.dot(f.Points.front().Tangent), 1.0, 1e-12);

    // Without detection: round and round until MaximumNumberOfSteps.
    o.IntegrationDirection = hs::Both;
    o.DetectClosedOrbits = false;
    hs::Tracer<SpiralField> open(field, o);
    const hs::Line wound = open.Trace(seed);
    EXPECT_EQ(wound.ForwardReason, hs::MaximumSteps);
    EXPECT_GT(Turns(wound), 10.0);
    std::cout << "radius " << radius << " without detection: " << Turns(wound) << " turns\n";
  }
}

// A line that spirals onto a limit cycle (r = R0) stops once it runs along
// its previous turn, within about two turns, with LimitCycle (not closed).
// With Kappa = 0.5 the distance to the cycle shrinks by e^(-pi) per turn:
// the turns are closer than tau = 0.1 cell after about 2.2 turns. From
// outside, the other direction spirals away from the cycle and leaves the box.
TEST(Hyperstreamline, LimitCycleStopsWithinTwoTurns)
{
  const double h = 0.05;
  SpiralField field;
  field.Kappa = 0.5;
  hs::Tracer<SpiralField> tracer(field, CellOptions(h));
  for (double r : { 1.2, 0.8 })
  {
    const hs::Line line = tracer.Trace(Vector3(r, 0.0, -0.3));
    ASSERT_TRUE(line.SeedValid);
    // The direction along +d converges onto the cycle; which one that is
    // depends on the seed's eigenvector sign: the one that ends near R0.
    const Vector3& back = line.Points.front().Position;
    const bool forwardIn = std::abs(std::hypot(line.Points.back().Position[0],
                             line.Points.back().Position[1]) - field.R0) <
      std::abs(std::hypot(back[0], back[1]) - field.R0);
    const hs::StopReason in = forwardIn ? line.ForwardReason : line.BackwardReason;
    const hs::StopReason out = forwardIn ? line.BackwardReason : line.ForwardReason;
    EXPECT_EQ(in, hs::LimitCycle) << r;
    EXPECT_NE(out, hs::ClosedOrbit) << r;
    if (r > field.R0)
    {
      EXPECT_EQ(out, hs::OutOfDomain);
    }
    // The converging part alone, from the seed to where it stopped.
    hs::Line part;
    for (const hs::LinePoint& q : line.Points)
    {
      if (forwardIn ? q.ArcLength >= 0.0 : q.ArcLength <= 0.0)
      {
        part.Points.push_back(q);
      }
    }
    const double turns = Turns(part);
    const Vector3& end = forwardIn ? part.Points.back().Position : part.Points.front().Position;
    std::cout << "seed radius " << r << ": limit cycle after " << turns << " turns, at radius "
              << std::hypot(end[0], end[1]) << "; the other direction stopped with " << out
              << "\n";
    EXPECT_GT(turns, 1.5) << r;
    EXPECT_LT(turns, 2.5) << r;
    EXPECT_NEAR(std::hypot(end[0], end[1]), field.R0, 2.0 * 0.1 * h) << r;
    EXPECT_NE(line.Points.front().Position, line.Points.back().Position);
    ExpectNoReversal(line);
  }
}

// Straight lines (a constant tensor): the same lines and stop reasons with
// and without closed-orbit detection.
TEST(Hyperstreamline, StraightLinesUnchangedByOrbitDetection)
{
  auto constant = [](const Vector3& p, Matrix3& t) {
    t << 3.0, 0.5, 0.0, 0.5, 2.0, 0.0, 0.0, 0.0, 1.0;
    return p.cwiseAbs().maxCoeff() <= 1.0;
  };
  hs::Options o = CellOptions(0.05);
  hs::Tracer<decltype(constant)> with(constant, o);
  o.DetectClosedOrbits = false;
  hs::Tracer<decltype(constant)> without(constant, o);
  for (const Vector3& seed : { Vector3(0.0, 0.0, 0.0), Vector3(0.3, -0.7, 0.9) })
  {
    const hs::Line a = with.Trace(seed);
    const hs::Line b = without.Trace(seed);
    EXPECT_EQ(a.BackwardReason, hs::OutOfDomain);
    EXPECT_EQ(a.ForwardReason, hs::OutOfDomain);
    EXPECT_EQ(b.BackwardReason, hs::OutOfDomain);
    EXPECT_EQ(b.ForwardReason, hs::OutOfDomain);
    ASSERT_EQ(a.Points.size(), b.Points.size());
    for (std::size_t i = 0; i < a.Points.size(); ++i)
    {
      EXPECT_EQ(a.Points[i].Position, b.Points[i].Position);
    }
  }
}

// Closed orbits and limit cycles of lines handed over between tracers that
// own complementary regions: detected at the same point as by one tracer.
TEST(Hyperstreamline, OrbitDetectionSurvivesHandOver)
{
  for (double kappa : { 0.0, 0.5 })
  {
    SpiralField field;
    field.Kappa = kappa;
    hs::Options o = CellOptions(0.05);
    o.IntegrationDirection = hs::Forward;
    hs::Tracer<SpiralField> whole(field, o);
    const Vector3 seed(1.2, 0.1, 0.0);
    hs::Line serial = whole.Trace(seed);
    if (serial.ForwardReason != hs::ClosedOrbit && serial.ForwardReason != hs::LimitCycle)
    {
      o.IntegrationDirection = hs::Backward; // the converging sense
      hs::Tracer<SpiralField> other(field, o);
      serial = other.Trace(seed);
    }
    const bool forward = o.IntegrationDirection == hs::Forward;
    const hs::StopReason serialReason = forward ? serial.ForwardReason : serial.BackwardReason;
    EXPECT_EQ(serialReason, kappa == 0.0 ? hs::ClosedOrbit : hs::LimitCycle);
    // Tracer k owns the sectors where floor(6 angle / 2 pi) has parity k.
    auto owner = [](const Vector3& p) {
      return int(std::floor(3.0 * (std::atan2(p[1], p[0]) + Pi) / Pi)) & 1;
    };
    hs::Tracer<SpiralField> part0(field, o), part1(field, o);
    part0.SetLeaveTest([&](const Vector3& p) { return owner(p) != 0; });
    part1.SetLeaveTest([&](const Vector3& p) { return owner(p) != 1; });
    hs::Tracer<SpiralField>* parts[2] = { &part0, &part1 };
    const int first = owner(seed);
    hs::IntegrationState ends[2];
    const hs::Line start = parts[first]->Trace(seed, hs::Tracer<SpiralField>::StopTest(), ends);
    ASSERT_TRUE(start.SeedValid);
    std::vector<hs::LinePoint> points = start.Points;
    if (!forward)
    {
      std::reverse(points.begin(), points.end()); // in the order of travel
    }
    hs::StopReason reason = forward ? start.ForwardReason : start.BackwardReason;
    hs::IntegrationState state = ends[forward ? 1 : 0];
    int handovers = 0;
    while (reason == hs::HandedOver && handovers < 1000)
    {
      ++handovers;
      reason = parts[owner(state.Position)]->Continue(state, forward ? 1.0 : -1.0, points, {});
    }
    EXPECT_GE(handovers, 6) << kappa;
    EXPECT_EQ(reason, serialReason) << kappa;
    ASSERT_EQ(points.size(), serial.Points.size()) << kappa;
    const std::size_t n = points.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      const hs::LinePoint& q = serial.Points[forward ? i : n - 1 - i];
      EXPECT_EQ(points[i].Position, q.Position) << "point " << i;
      EXPECT_EQ(points[i].ArcLength, q.ArcLength) << "point " << i;
    }
  }
}
