// Unit tests of tsNRoSyStrokes.h (thesis 3.5): pen-and-ink hatching and the
// streamline seeds of quad-dominant remeshing.
#include "tsCurvatureTensor.h"
#include "tsGeometryAwareNRoSy.h"
#include "tsNRoSy.h"
#include "tsNRoSySeparatrices.h"
#include "tsNRoSySingularities.h"
#include "tsNRoSyStrokes.h"
#include "tsProceduralMeshes.h"
#include "tsTriangleMesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>
#include <vector>

namespace
{
namespace ts = tensorscope;
using ts::RoSyPi;

ts::TriangleMesh Built(ts::TriangleMesh m)
{
  EXPECT_EQ(m.Build(), "");
  return m;
}

// The principal cross field (N = 4) or line field (N = 2) of a mesh.
ts::RoSyField PrincipalField(const ts::TriangleMesh& mesh, const ts::RoSyConnection& frames, int n)
{
  const auto curv = ts::ComputeCurvature(mesh, frames);
  ts::RoSyField f;
  f.N = n;
  for (const auto& c : curv)
    f.W.push_back(ts::PrincipalRepresentation(c, n, false));
  return f;
}

// Angle (degrees) between a stroke segment and the nearest member of the
// field at the segment's midpoint (linear interpolation in the triangle of
// the segment's first point, as the tracer uses).
double MeanMemberDeviation(const ts::TriangleMesh& mesh, const ts::RoSyConnection& frames, const ts::RoSyField& field,
  const std::vector<ts::RoSyStroke>& strokes, int& segments)
{
  const ts::RoSyTracer tracer(mesh, frames, field);
  double sum = 0.0;
  segments = 0;
  for (const auto& s : strokes)
  {
    for (size_t i = 0; i + 1 < s.Points.size(); ++i)
    {
      const int t = s.Triangles[i];
      if (s.Triangles[i + 1] != t)
        continue; // one triangle per segment: no unfolding needed
      const Eigen::Vector3d d = (s.Points[i + 1] - s.Points[i]);
      if (d.norm() < 1e-12)
        continue;
      const Eigen::Vector3d mid = 0.5 * (s.Points[i] + s.Points[i + 1]);
      const std::complex<double> w = tracer.Value(t, ts::Barycentric(mesh, t, mid));
      Eigen::Vector3d f1, f2;
      ts::RoSyConnection::FaceFrame(mesh, t, f1, f2);
      double best = 180.0;
      for (int k = 0; k < field.N; ++k)
      {
        const double th = (std::arg(w) + ts::RoSyTwoPi * k) / field.N;
        const Eigen::Vector3d m = std::cos(th) * f1 + std::sin(th) * f2;
        best = std::min(best, std::acos(std::min(1.0, m.dot(d.normalized()))) * 180.0 / RoSyPi);
      }
      sum += best;
      ++segments;
    }
  }
  return segments ? sum / segments : 0.0;
}

struct PointSample
{
  Eigen::Vector3d P, D;
  int Line;
  double Radius; // required distance to parallel samples of other lines
};

// Interior points of all strokes (the stop point at each end excluded), with
// their polyline tangents.
std::vector<PointSample> InteriorSamples(
  const std::vector<ts::RoSyStroke>& strokes, const std::function<double(const ts::RoSyStroke&, size_t)>& radius)
{
  std::vector<PointSample> out;
  for (size_t l = 0; l < strokes.size(); ++l)
  {
    const auto& s = strokes[l];
    for (size_t i = 1; i + 1 < s.Points.size(); ++i)
    {
      const Eigen::Vector3d d = s.Points[i + 1] - s.Points[i - 1];
      if (d.norm() < 1e-12)
        continue;
      out.push_back({ s.Points[i], d.normalized(), static_cast<int>(l), radius(s, i) });
    }
  }
  return out;
}

// Pairs of interior points of different lines closer than the smaller of
// their radii with tangents within @p parallelDeg: violations of the evenly
// spaced criterion (brute force on a sweep along x).
int SpacingViolations(std::vector<PointSample> pts, double parallelDeg, const std::function<bool(const PointSample&,
  const PointSample&)>& skip = {})
{
  std::sort(pts.begin(), pts.end(), [](const PointSample& a, const PointSample& b) { return a.P.x() < b.P.x(); });
  double maxR = 0.0;
  for (const auto& p : pts)
    maxR = std::max(maxR, p.Radius);
  const double c = std::cos(parallelDeg * RoSyPi / 180.0);
  int bad = 0;
  for (size_t i = 0; i < pts.size(); ++i)
    for (size_t j = i + 1; j < pts.size() && pts[j].P.x() - pts[i].P.x() < maxR; ++j)
    {
      if (pts[i].Line == pts[j].Line || std::abs(pts[i].D.dot(pts[j].D)) < c)
        continue;
      const double r = std::min(pts[i].Radius, pts[j].Radius);
      if ((pts[i].P - pts[j].P).norm() < r * (1.0 - 1e-9) && !(skip && skip(pts[i], pts[j])))
        ++bad;
    }
  return bad;
}

TEST(NRoSyHatching, TorusCrossField)
{
  const ts::TriangleMesh mesh = Built(ts::MakeTorus(96, 48, 1.0, 0.4));
  ts::RoSyConnection frames;
  frames.Build(mesh);
  const ts::RoSyField field = PrincipalField(mesh, frames, 4);
  ts::RoSyHatchingOptions o;
  o.LightDirection = Eigen::Vector3d(0.3, 0.5, 1.0);
  o.MinimumSeparation = 0.03;
  o.MaximumSeparation = 0.12;
  o.Placement.Line.StepLength = 0.25 * mesh.MeanEdgeLength();
  const auto res = ts::HatchStrokes(mesh, frames, field, o);
  ASSERT_EQ(res.Error, "");
  int fam[2] = { 0, 0 };
  for (const auto& s : res.Strokes)
    ++fam[s.Family];
  EXPECT_GT(fam[0], 50);
  EXPECT_GT(fam[1], 50);

  // Strokes follow the field.
  int segments = 0;
  const double dev = MeanMemberDeviation(mesh, frames, field, res.Strokes, segments);
  EXPECT_GT(segments, 1000);
  EXPECT_LT(dev, 2.0) << "mean angle to the nearest member (degrees)";
  std::printf("torus hatching: %d hatches, %d cross hatches, mean deviation %.3f deg over %d segments\n", fam[0],
    fam[1], dev, segments);

  // Spacing: no two interior points of different, nearly parallel strokes
  // closer than TestRatio * d(tone) (the smaller of the two).
  const double step = o.Placement.Line.StepLength;
  auto radius = [&](const ts::RoSyStroke& s, size_t i) {
    const double tone = ts::ToneAt(mesh, res.Tone, s.Triangles[i], ts::Barycentric(mesh, s.Triangles[i], s.Points[i]));
    const double f = std::min(1.0, tone / o.WhiteThreshold);
    // minus one step: the stop test runs once per step
    return o.Placement.TestRatio * (o.MinimumSeparation + (o.MaximumSeparation - o.MinimumSeparation) * f) - step;
  };
  const auto samples = InteriorSamples(res.Strokes, radius);
  EXPECT_EQ(SpacingViolations(samples, 30.0), 0);

  // Cross-hatches only in the dark, hatches only below white; darker is denser.
  double dark = 0.0, light = 0.0; // stroke length per area
  std::vector<double> area(2, 0.0);
  for (int t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const double tone = ts::ToneAt(mesh, res.Tone, t, Eigen::Vector3d::Constant(1.0 / 3.0));
    if (tone < 0.35)
      area[0] += mesh.FaceAreas[t];
    else if (tone > 0.6 && tone < 0.85)
      area[1] += mesh.FaceAreas[t];
  }
  ASSERT_GT(area[0], 0.0);
  ASSERT_GT(area[1], 0.0);
  int outside = 0;
  for (const auto& s : res.Strokes)
  {
    for (size_t i = 0; i + 1 < s.Points.size(); ++i)
    {
      const double tone =
        ts::ToneAt(mesh, res.Tone, s.Triangles[i], ts::Barycentric(mesh, s.Triangles[i], s.Points[i]));
      if (i > 0 && tone >= (s.Family == 1 ? o.CrossThreshold : o.WhiteThreshold))
        ++outside;
      const double len = (s.Points[i + 1] - s.Points[i]).norm();
      if (tone < 0.35)
        dark += len;
      else if (tone > 0.6 && tone < 0.85)
        light += len;
    }
  }
  EXPECT_EQ(outside, 0);
  dark /= area[0];
  light /= area[1];
  // (measured: 3.26)
  std::printf("ink per area: dark %.2f, light %.2f (ratio %.2f)\n", dark, light, dark / light);
  EXPECT_GT(dark, 2.5 * light) << "ink per area: dark " << dark << ", light " << light;
}

TEST(NRoSyHatching, LineField)
{
  // N = 2: the cross-hatches follow the perpendicular line field.
  const ts::TriangleMesh mesh = Built(ts::MakeTorus(64, 32, 1.0, 0.4));
  ts::RoSyConnection frames;
  frames.Build(mesh);
  const ts::RoSyField field = PrincipalField(mesh, frames, 2);
  ts::RoSyHatchingOptions o;
  o.LightDirection = Eigen::Vector3d(0.0, 0.6, 1.0);
  o.MinimumSeparation = 0.04;
  o.MaximumSeparation = 0.15;
  o.Placement.Line.StepLength = 0.25 * mesh.MeanEdgeLength();
  const auto res = ts::HatchStrokes(mesh, frames, field, o);
  ASSERT_EQ(res.Error, "");
  std::vector<ts::RoSyStroke> fam[2];
  for (const auto& s : res.Strokes)
    fam[s.Family].push_back(s);
  ASSERT_FALSE(fam[0].empty());
  ASSERT_FALSE(fam[1].empty());
  ts::RoSyField perpendicular = field;
  for (auto& w : perpendicular.W)
    w = -w;
  int segments = 0;
  EXPECT_LT(MeanMemberDeviation(mesh, frames, field, fam[0], segments), 2.0);
  EXPECT_LT(MeanMemberDeviation(mesh, frames, perpendicular, fam[1], segments), 2.0);
  // ... and not the other way round (they are perpendicular).
  EXPECT_GT(MeanMemberDeviation(mesh, frames, field, fam[1], segments), 60.0);
}

TEST(NRoSyHatching, BadInput)
{
  const ts::TriangleMesh mesh = Built(ts::MakeSphere(2, 1.0));
  ts::RoSyConnection frames;
  frames.Build(mesh);
  ts::RoSyField f;
  f.N = 3;
  f.W.assign(mesh.NumberOfPoints(), { 1.0, 0.0 });
  ts::RoSyHatchingOptions o;
  EXPECT_NE(ts::HatchStrokes(mesh, frames, f, o).Error.find("2-RoSy or 4-RoSy"), std::string::npos);
  f.N = 4;
  o.LightDirection.setZero();
  EXPECT_NE(ts::HatchStrokes(mesh, frames, f, o).Error.find("light direction"), std::string::npos);
  o.LightDirection = Eigen::Vector3d::UnitZ();
  o.MinimumSeparation = 0.2;
  o.MaximumSeparation = 0.1;
  EXPECT_NE(ts::HatchStrokes(mesh, frames, f, o).Error.find("separations"), std::string::npos);
  o.MaximumSeparation = 0.3;
  f.W.pop_back();
  EXPECT_NE(ts::HatchStrokes(mesh, frames, f, o).Error.find("one value per vertex"), std::string::npos);
}

// A 4-RoSy field with singularities on the two rounded cubes of Fig. 3.4:
// the geometry-aware field of 3.4.
struct CubesCase
{
  ts::TriangleMesh Mesh;
  ts::RoSyConnection Frames;
  ts::RoSyField Field;
};

const CubesCase& TwoCubes()
{
  static CubesCase c = [] {
    CubesCase k;
    k.Mesh = Built(ts::MakeTwoCubes());
    k.Frames.Build(k.Mesh);
    ts::GeometryAwareOptions opt;
    opt.N = 4;
    const auto res = ts::GeometryAwareField(k.Mesh, k.Frames, opt);
    EXPECT_EQ(res.Error, "");
    k.Field = res.Final;
    return k;
  }();
  return c;
}

TEST(NRoSyRemeshingLines, TwoCubes)
{
  const CubesCase& c = TwoCubes();
  const double diagonal = [&] {
    Eigen::AlignedBox3d box;
    for (const auto& p : c.Mesh.Points)
      box.extend(p);
    return box.diagonal().norm();
  }();
  ts::RoSyRemeshingOptions o;
  o.Separation = 0.04 * diagonal;
  o.Placement.Line.StepLength = 0.25 * c.Mesh.MeanEdgeLength();
  o.Placement.Line.MaximumSteps = 100000;
  const auto res = ts::RemeshingLines(c.Mesh, c.Frames, c.Field, o);
  ASSERT_EQ(res.Error, "");
  ASSERT_FALSE(res.Singularities.empty());
  int sum = 0;
  for (const auto& s : res.Singularities)
    sum += s.IndexNumerator;
  EXPECT_EQ(sum, 4 * c.Mesh.EulerCharacteristic());

  // Every singularity has all its separatrices (eq. 3.10) in the output: N + 1
  // for first-order negative ones, an odd number <= N + 1 for positive ones.
  std::vector<int> perSingularity(res.Singularities.size(), 0);
  int regular = 0;
  for (const auto& l : res.Lines)
  {
    if (l.Separatrix)
      ++perSingularity[l.Singularity];
    else
      ++regular;
    EXPECT_GE(l.Points.size(), 2u);
  }
  for (size_t i = 0; i < res.Singularities.size(); ++i)
  {
    const int k = res.Singularities[i].IndexNumerator;
    const int expected =
      static_cast<int>(ts::SeparatrixDirections(res.Singularities[i].Jacobian, 4).size());
    EXPECT_EQ(perSingularity[i], expected) << "singularity " << i;
    EXPECT_EQ(res.SeparatrixCount[i], expected);
    if (k == -1)
      EXPECT_EQ(expected, 5) << "singularity " << i;
    else if (k == 1)
    {
      EXPECT_EQ(expected % 2, 1);
      EXPECT_LE(expected, 5);
    }
    EXPECT_GE(expected, 1);
  }
  EXPECT_GT(regular, 10);

  // Every line ends on a singularity, a boundary or a separation stop.
  int other = 0;
  for (const auto& l : res.Lines)
    for (auto e : l.Ends)
      if (e != ts::RoSyStrokeEnd::Singularity && e != ts::RoSyStrokeEnd::Boundary &&
        e != ts::RoSyStrokeEnd::Separation)
        ++other;
  EXPECT_EQ(other, 0);

  // Lines follow the field.
  int segments = 0;
  const double dev = MeanMemberDeviation(c.Mesh, c.Frames, c.Field, res.Lines, segments);
  EXPECT_LT(dev, 2.0);

  // Evenly spaced, away from the singularities (where separatrices meet).
  const double rs = std::max(0.25 * o.Separation, 2.0 * o.Placement.Line.StepLength);
  auto nearSingular = [&](const Eigen::Vector3d& p) {
    for (const auto& s : res.Singularities)
      if ((s.Position - p).norm() < rs * 1.5)
        return true;
    return false;
  };
  const double step = o.Placement.Line.StepLength;
  auto radius = [&](const ts::RoSyStroke&, size_t) { return o.Placement.TestRatio * o.Separation - step; };
  const auto samples = InteriorSamples(res.Lines, radius);
  EXPECT_EQ(SpacingViolations(samples, 30.0,
              [&](const PointSample& a, const PointSample& b) { return nearSingular(a.P) || nearSingular(b.P); }),
    0);

  // The two families cross at (nearly) right angles: close points of
  // different lines away from the singularities.
  double sumDev = 0.0;
  int crossings = 0;
  auto sorted = samples;
  std::sort(sorted.begin(), sorted.end(), [](const PointSample& a, const PointSample& b) { return a.P.x() < b.P.x(); });
  for (size_t i = 0; i < sorted.size(); ++i)
    for (size_t j = i + 1; j < sorted.size() && sorted[j].P.x() - sorted[i].P.x() < 0.5 * step; ++j)
    {
      const auto& a = sorted[i];
      const auto& b = sorted[j];
      if (a.Line == b.Line || (a.P - b.P).norm() > 0.5 * step || nearSingular(a.P))
        continue;
      sumDev += std::abs(90.0 - std::acos(std::min(1.0, std::abs(a.D.dot(b.D)))) * 180.0 / RoSyPi);
      ++crossings;
    }
  std::printf("two cubes: %zu singularities, %zu lines (%d regular), deviation %.3f deg, %d crossing samples, mean "
              "deviation from 90 deg %.2f\n",
    res.Singularities.size(), res.Lines.size(), regular, dev, crossings, sumDev / std::max(1, crossings));
  EXPECT_GT(crossings, 50);
  EXPECT_LT(sumDev / std::max(1, crossings), 5.0) << "mean deviation from 90 degrees at crossings";
}

TEST(NRoSyRemeshingLines, BadInput)
{
  const ts::TriangleMesh mesh = Built(ts::MakeSphere(2, 1.0));
  ts::RoSyConnection frames;
  frames.Build(mesh);
  ts::RoSyField f;
  f.N = 0;
  f.W.assign(mesh.NumberOfPoints(), { 1.0, 0.0 });
  ts::RoSyRemeshingOptions o;
  EXPECT_NE(ts::RemeshingLines(mesh, frames, f, o).Error.find("order"), std::string::npos);
  f.N = 4;
  o.Separation = 0.0;
  EXPECT_NE(ts::RemeshingLines(mesh, frames, f, o).Error.find("separation"), std::string::npos);
}

} // namespace
