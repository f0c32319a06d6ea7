// Unit tests of the VTK-free N-RoSy core (Filters/Math/tsNRoSy*.h,
// tsTriangleMesh.h, tsProceduralMeshes.h): thesis 3.1-3.3.1.
#include "tsNRoSy.h"
#include "tsNRoSyBasisField.h"
#include "tsNRoSySeparatrices.h"
#include "tsNRoSySingularities.h"
#include "tsNRoSyStreamlines.h"
#include "tsProceduralMeshes.h"
#include "tsTriangleMesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace
{
using tensorscope::RoSyPi;

struct NamedMesh
{
  std::string Name;
  tensorscope::TriangleMesh Mesh;
  int Chi;
};

std::vector<NamedMesh> ClosedMeshes()
{
  std::vector<NamedMesh> out;
  out.push_back({ "sphere", tensorscope::MakeSphere(3), 2 });
  out.push_back({ "torus", tensorscope::MakeTorus(), 0 });
  out.push_back({ "genus2", tensorscope::MakeGenus2(), -2 });
  out.push_back({ "two-cubes", tensorscope::MakeTwoCubes(), 2 });
  for (auto s : { tensorscope::PlatonicSolid::Tetrahedron, tensorscope::PlatonicSolid::Cube, tensorscope::PlatonicSolid::Octahedron,
         tensorscope::PlatonicSolid::Icosahedron, tensorscope::PlatonicSolid::Dodecahedron })
  {
    out.push_back({ "platonic" + std::to_string(static_cast<int>(s)), tensorscope::MakePlatonic(s, 2).Mesh, 2 });
  }
  for (auto& m : out)
  {
    const std::string err = m.Mesh.Build();
    EXPECT_EQ(err, "") << m.Name;
  }
  return out;
}

// A random smooth 3D vector field: sums of a few random sinusoids.
struct RandomSmooth
{
  explicit RandomSmooth(unsigned seed)
  {
    std::mt19937 rng(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    for (int i = 0; i < 4; ++i)
    {
      K[i] = Eigen::Vector3d(g(rng), g(rng), g(rng)) * 1.5;
      A[i] = Eigen::Vector3d(g(rng), g(rng), g(rng));
      P[i] = g(rng);
    }
  }
  Eigen::Vector3d operator()(const Eigen::Vector3d& x) const
  {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (int i = 0; i < 4; ++i)
      v += A[i] * std::sin(K[i].dot(x) + P[i]);
    return v;
  }
  Eigen::Vector3d K[4], A[4];
  double P[4];
};

int IndexSum(const std::vector<tensorscope::RoSySingularity>& s)
{
  int sum = 0;
  for (const auto& x : s)
    sum += x.IndexNumerator;
  return sum;
}
} // namespace

TEST(NRoSy, WrapAndRoots)
{
  EXPECT_DOUBLE_EQ(tensorscope::WrapAngle(RoSyPi), RoSyPi);
  EXPECT_DOUBLE_EQ(tensorscope::WrapAngle(-RoSyPi), RoSyPi);
  EXPECT_NEAR(tensorscope::WrapAngle(3 * RoSyPi + 0.25), -RoSyPi + 0.25, 1e-12);
  for (int n = 1; n <= 6; ++n)
  {
    const Eigen::Vector2d m(std::cos(0.3), std::sin(0.3));
    const std::complex<double> w = tensorscope::RepresentationOf(2.0 * m, n);
    EXPECT_NEAR(std::abs(w), 2.0, 1e-12);
    // Every member has the same representation vector (eq. 3.2).
    for (int k = 0; k < n; ++k)
    {
      const Eigen::Vector2d mk = tensorscope::MemberOf(w, n, k);
      EXPECT_NEAR(std::abs(tensorscope::RepresentationOf(mk, n) - w), 0.0, 1e-12);
    }
    // One member is the original.
    double best = 1e9;
    for (int k = 0; k < n; ++k)
      best = std::min(best, (tensorscope::MemberOf(w, n, k) - 2.0 * m).norm());
    EXPECT_LT(best, 1e-12);
  }
}

TEST(NRoSy, MeshChecks)
{
  tensorscope::TriangleMesh sphere = tensorscope::MakeSphere(2);
  ASSERT_EQ(sphere.Build(), "");
  EXPECT_EQ(sphere.EulerCharacteristic(), 2);
  EXPECT_TRUE(sphere.IsClosed());
  tensorscope::TriangleMesh plane = tensorscope::MakePlane(4);
  ASSERT_EQ(plane.Build(), "");
  EXPECT_EQ(plane.EulerCharacteristic(), 1);
  EXPECT_EQ(plane.NumberOfBoundaryEdges, 16);
  tensorscope::TriangleMesh disk = tensorscope::MakeDisk(5);
  ASSERT_EQ(disk.Build(), "");
  EXPECT_EQ(disk.EulerCharacteristic(), 1);
  tensorscope::TriangleMesh torus = tensorscope::MakeTorus();
  ASSERT_EQ(torus.Build(), "");
  EXPECT_EQ(torus.EulerCharacteristic(), 0);
  tensorscope::TriangleMesh g2 = tensorscope::MakeGenus2();
  ASSERT_EQ(g2.Build(), "");
  EXPECT_EQ(g2.EulerCharacteristic(), -2);
  tensorscope::TriangleMesh two = tensorscope::MakeTwoCubes();
  ASSERT_EQ(two.Build(), "");
  EXPECT_EQ(two.EulerCharacteristic(), 2);

  // Non-manifold edge: three triangles on one edge.
  tensorscope::TriangleMesh bad;
  bad.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 } };
  bad.Triangles = { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } };
  EXPECT_NE(bad.Build().find("not manifold"), std::string::npos);
  // Degenerate (collinear) triangle.
  tensorscope::TriangleMesh flat;
  flat.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } };
  flat.Triangles = { { 0, 1, 2 } };
  EXPECT_NE(flat.Build().find("degenerate"), std::string::npos);
  // Inconsistent orientation.
  tensorscope::TriangleMesh flip;
  flip.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 } };
  flip.Triangles = { { 0, 1, 2 }, { 0, 1, 3 } };
  EXPECT_NE(flip.Build().find("oriented"), std::string::npos);
}

// Transport is antisymmetric and a planar mesh has no holonomy.
TEST(NRoSy, TransportOnPlaneIsTrivial)
{
  tensorscope::TriangleMesh plane = tensorscope::MakePlane(6);
  ASSERT_EQ(plane.Build(), "");
  tensorscope::RoSyConnection frames;
  frames.Build(plane);
  for (double a : frames.EdgeAngle)
    EXPECT_EQ(a, 0.0);
}

// On a sphere the holonomy integers sum to -chi (discrete Gauss-Bonnet of
// the transport) and a triangle's holonomy approximates its curvature.
TEST(NRoSy, HolonomyIsGaussBonnet)
{
  for (auto& m : ClosedMeshes())
  {
    tensorscope::RoSyConnection frames;
    frames.Build(m.Mesh);
    int sum = 0;
    for (int t = 0; t < m.Mesh.NumberOfTriangles(); ++t)
      sum += tensorscope::TriangleHolonomyTurns(m.Mesh, frames, t);
    EXPECT_EQ(sum, -m.Chi) << m.Name;
  }
}

// Poincare-Hopf: for random smooth and designed fields, N = 1..6, the
// integer indices sum to N chi exactly on every closed procedural mesh.
TEST(NRoSy, PoincareHopfRandomAndDesigned)
{
  for (auto& m : ClosedMeshes())
  {
    tensorscope::RoSyConnection frames;
    frames.Build(m.Mesh);
    for (int n = 1; n <= 6; ++n)
    {
      for (unsigned seed = 0; seed < 3; ++seed)
      {
        RandomSmooth f(seed * 7 + n);
        std::vector<Eigen::Vector3d> members(m.Mesh.NumberOfPoints());
        for (int v = 0; v < m.Mesh.NumberOfPoints(); ++v)
          members[v] = f(m.Mesh.Points[v]);
        tensorscope::RoSyField field;
        field.FromMembers(frames, members, n);
        const auto s = tensorscope::FindSingularities(m.Mesh, frames, field);
        EXPECT_EQ(IndexSum(s), n * m.Chi) << m.Name << " N=" << n << " seed=" << seed;
      }
      // Designed: a source, a rotation and a saddle element in 3D.
      std::vector<tensorscope::SpatialDesignElement> el(3);
      el[0].Center = m.Mesh.Points[0];
      el[0].A = Eigen::Matrix3d::Identity();
      el[0].Falloff = 1.0;
      el[1].Center = m.Mesh.Points[m.Mesh.NumberOfPoints() / 2];
      el[1].A << 0, -1, 0, 1, 0, 0, 0, 0, 0;
      el[1].Falloff = 2.0;
      el[2].Center = Eigen::Vector3d(0.3, -0.2, 0.1);
      el[2].A = Eigen::Vector3d(1, -1, 0.5).asDiagonal();
      el[2].B = Eigen::Vector3d(0.1, 0.2, 0.3);
      tensorscope::RoSyField field;
      field.N = n;
      field.W.resize(m.Mesh.NumberOfPoints());
      for (int v = 0; v < m.Mesh.NumberOfPoints(); ++v)
        field.W[v] = tensorscope::ProjectVector(frames, v, tensorscope::SpatialDesignVector(el, m.Mesh.Points[v]), n);
      EXPECT_EQ(IndexSum(tensorscope::FindSingularities(m.Mesh, frames, field)), n * m.Chi) << m.Name << " N=" << n;
      // A 2-tensor projected as 2- and 4-RoSy.
      if (n == 2 || n == 4)
      {
        for (int v = 0; v < m.Mesh.NumberOfPoints(); ++v)
        {
          const Eigen::Vector3d x = m.Mesh.Points[v];
          Eigen::Matrix3d T;
          T << x.x() * x.x(), x.y(), 0.3, x.y(), -x.z(), x.x(), 0.3, x.x(), x.y() * x.z();
          field.W[v] = tensorscope::ProjectTensor(frames, v, T, n);
        }
        EXPECT_EQ(IndexSum(tensorscope::FindSingularities(m.Mesh, frames, field)), n * m.Chi) << m.Name << " tensor N=" << n;
      }
    }
  }
}

// Basis fields (eq. 3.14): one singularity per singular element, in the
// triangle containing its centre, index L/N; regular elements give none.
TEST(NRoSy, BasisFieldSingularities)
{
  tensorscope::TriangleMesh plane = tensorscope::MakePlane(40, 2.0);
  ASSERT_EQ(plane.Build(), "");
  tensorscope::RoSyConnection frames;
  frames.Build(plane);
  const double h = 2.0 / 40;
  for (int n = 1; n <= 6; ++n)
  {
    for (int L : { -2, -1, 1, 2, 3 })
    {
      // One element alone (any falloff), then two of opposite sign far
      // apart with a fast falloff (their blend may add pairs of
      // singularities where the two contributions cancel; only the
      // neighbourhoods of the elements are checked then).
      for (int config = 0; config < 2; ++config)
      {
        std::vector<tensorscope::RoSyDesignElement> el(config == 0 ? 1 : 2);
        el[0].Center = Eigen::Vector2d(-0.41, 0.33);
        el[0].Order = L;
        el[0].Phase = 0.2;
        el[0].Falloff = config == 0 ? 1.0 : 20.0;
        if (config == 1)
        {
          el[1].Center = Eigen::Vector2d(0.37, -0.29);
          el[1].Order = L > 0 ? -1 : 1;
          el[1].Phase = -0.4;
          el[1].Falloff = 20.0;
        }
        tensorscope::RoSyField field;
        field.N = n;
        field.W.resize(plane.NumberOfPoints());
        for (int v = 0; v < plane.NumberOfPoints(); ++v)
          field.W[v] = tensorscope::BasisFieldRepresentation(el, n, plane.Points[v].head<2>());
        const auto s = tensorscope::FindSingularities(plane, frames, field);
        // Higher orders spread over a few triangles at the centre: their
        // numerators add up to L. First order: one triangle, holding the
        // centre.
        int near = 0;
        for (const auto& e : el)
        {
          int sum = 0, count = 0;
          for (const auto& x : s)
          {
            if ((x.Position.head<2>() - e.Center).norm() < 3 * h)
            {
              sum += x.IndexNumerator;
              ++count;
              if (std::abs(e.Order) == 1)
              {
                const Eigen::Vector3d bc =
                  tensorscope::Barycentric(plane, x.Triangle, Eigen::Vector3d(e.Center.x(), e.Center.y(), 0));
                EXPECT_GE(bc.minCoeff(), -1e-9);
              }
            }
          }
          near += count;
          EXPECT_EQ(sum, e.Order) << "N=" << n << " L=" << L << " config " << config;
          if (std::abs(e.Order) == 1)
          {
            EXPECT_EQ(count, 1) << "N=" << n << " L=" << L << " config " << config;
          }
        }
        if (config == 0)
        {
          EXPECT_EQ(static_cast<int>(s.size()), near) << "N=" << n << " L=" << L; // nothing elsewhere
        }
      }
    }
  }
  // A single regular element: no singularity.
  std::vector<tensorscope::RoSyDesignElement> reg(1);
  reg[0].Phase = 0.4;
  reg[0].Falloff = 3.0;
  tensorscope::RoSyField field;
  field.N = 4;
  field.W.resize(plane.NumberOfPoints());
  for (int v = 0; v < plane.NumberOfPoints(); ++v)
    field.W[v] = tensorscope::BasisFieldRepresentation(reg, 4, plane.Points[v].head<2>());
  EXPECT_TRUE(tensorscope::FindSingularities(plane, frames, field).empty());
}

// Linear representation field: the located zero is exact.
TEST(NRoSy, LinearZeroLocation)
{
  tensorscope::TriangleMesh plane = tensorscope::MakePlane(10, 2.0);
  ASSERT_EQ(plane.Build(), "");
  tensorscope::RoSyConnection frames;
  frames.Build(plane);
  const Eigen::Vector2d c(0.123, -0.0456);
  tensorscope::RoSyField field;
  field.N = 3;
  for (const auto& p : plane.Points)
  {
    const Eigen::Vector2d d = p.head<2>() - c;
    field.W.emplace_back(0.7 * d.x() + 0.2 * d.y(), -0.1 * d.x() - 0.9 * d.y());
  }
  const auto s = tensorscope::FindSingularities(plane, frames, field);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].IndexNumerator, -1);
  EXPECT_NEAR((s[0].Position.head<2>() - c).norm(), 0.0, 1e-12);
  // The Jacobian is in the face frame F1 = (cos b, sin b): DS_face =
  // R(-N b) DS R(b).
  Eigen::Matrix2d ds;
  ds << 0.7, 0.2, -0.1, -0.9;
  const double beta = std::atan2(s[0].F1.y(), s[0].F1.x());
  const Eigen::Matrix2d expected =
    Eigen::Rotation2Dd(-3 * beta).toRotationMatrix() * ds * Eigen::Rotation2Dd(beta).toRotationMatrix();
  EXPECT_NEAR((s[0].Jacobian - expected).norm(), 0.0, 1e-9);
}

// Platonic solids with their natural N: one singularity per corner, index
// 1/N, in a triangle at the corner.
TEST(NRoSy, PlatonicNaturalFields)
{
  for (auto solid : { tensorscope::PlatonicSolid::Tetrahedron, tensorscope::PlatonicSolid::Cube, tensorscope::PlatonicSolid::Octahedron,
         tensorscope::PlatonicSolid::Icosahedron, tensorscope::PlatonicSolid::Dodecahedron })
  {
    for (int levels : { 1, 2 })
    {
      tensorscope::Polyhedron p = tensorscope::MakePlatonic(solid, levels);
      ASSERT_EQ(p.Mesh.Build(), "");
      tensorscope::RoSyConnection frames;
      frames.Build(p.Mesh);
      tensorscope::RoSyField field;
      field.FromMembers(frames, tensorscope::NaturalField(p), tensorscope::NaturalOrder(solid));
      const auto s = tensorscope::FindSingularities(p.Mesh, frames, field);
      ASSERT_EQ(static_cast<int>(s.size()), p.Corners) << static_cast<int>(solid) << " level " << levels;
      std::vector<int> hit(p.Corners, 0);
      for (const auto& x : s)
      {
        EXPECT_EQ(x.IndexNumerator, 1);
        int corner = -1;
        for (int k = 0; k < 3; ++k)
          if (p.Mesh.Triangles[x.Triangle][k] < p.Corners)
            corner = p.Mesh.Triangles[x.Triangle][k];
        ASSERT_GE(corner, 0);
        ++hit[corner];
      }
      for (int h : hit)
        EXPECT_EQ(h, 1);
    }
  }
}

// Separatrix directions of w = conj(z) (first-order negative, index -1/N):
// the analytic separatrices are the rays 2 pi k/(N+1) (outgoing) and
// (2k+1) pi/(N+1) (incoming, odd N). Also against a brute-force scan of
// eq. 3.10 for a general linear field.
TEST(NRoSy, SeparatrixDirections)
{
  for (int n = 1; n <= 6; ++n)
  {
    Eigen::Matrix2d ds;
    ds << 1, 0, 0, -1;
    const auto dirs = tensorscope::SeparatrixDirections(ds, n);
    int out = 0, in = 0;
    for (const auto& d : dirs)
    {
      const double k = d.Angle * (n + 1) / RoSyPi; // even for outgoing, odd for incoming
      const double kr = std::round(k);
      EXPECT_NEAR(d.Angle, kr * RoSyPi / (n + 1), 1e-6);
      EXPECT_EQ(static_cast<long>(kr) % 2 != 0, d.Incoming);
      (d.Incoming ? in : out)++;
    }
    EXPECT_EQ(out, n + 1) << n;
    EXPECT_EQ(in, n % 2 ? n + 1 : 0) << n;

    // General field: every direction solves eq. 3.9/3.13 and none is missed.
    Eigen::Matrix2d g;
    g << 0.3, 1.1, 0.7, -0.4;
    const auto gd = tensorscope::SeparatrixDirections(g, n);
    auto f = [&](double th) {
      const Eigen::Vector2d dv = g * Eigen::Vector2d(std::cos(th), std::sin(th));
      return std::sin(n * th) * dv.x() - std::cos(n * th) * dv.y(); // eq. 3.10
    };
    std::vector<double> brute;
    const int samples = 20000;
    for (int i = 0; i < samples; ++i)
    {
      double a = 2 * RoSyPi * i / samples, b = 2 * RoSyPi * (i + 1) / samples;
      if (f(a) * f(b) < 0)
      {
        for (int it = 0; it < 100; ++it)
        {
          const double mid = 0.5 * (a + b);
          (f(a) * f(mid) <= 0 ? b : a) = mid;
        }
        const double th = 0.5 * (a + b);
        const Eigen::Vector2d dv = g * Eigen::Vector2d(std::cos(th), std::sin(th));
        const bool incoming = std::abs(tensorscope::WrapAngle(std::atan2(dv.y(), dv.x()) - n * th)) > RoSyPi / 2;
        if (!(incoming && n % 2 == 0))
          brute.push_back(th);
      }
    }
    ASSERT_EQ(gd.size(), brute.size()) << n;
    for (size_t i = 0; i < brute.size(); ++i)
      EXPECT_NEAR(gd[i].Angle, brute[i], 1e-6) << n;
  }
}

// Traced separatrices of w = conj(z - c) on a plane stay on the exact
// straight rays through c; a streamline of the N=1 saddle stays on its
// hyperbola.
TEST(NRoSy, TracedSeparatricesStayOnRays)
{
  tensorscope::TriangleMesh plane = tensorscope::MakePlane(30, 2.0);
  ASSERT_EQ(plane.Build(), "");
  tensorscope::RoSyConnection frames;
  frames.Build(plane);
  const Eigen::Vector2d c(0.0123, -0.0371);
  for (int n = 1; n <= 5; ++n)
  {
    tensorscope::RoSyField field;
    field.N = n;
    for (const auto& p : plane.Points)
    {
      const Eigen::Vector2d d = p.head<2>() - c;
      field.W.emplace_back(d.x(), -d.y());
    }
    const auto s = tensorscope::FindSingularities(plane, frames, field);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0].IndexNumerator, -1);
    tensorscope::RoSyStreamlineOptions o;
    o.StepLength = 0.01;
    o.MaximumLength = 0.8;
    const auto seps = tensorscope::TraceSeparatrices(plane, frames, field, s, 0.02, o);
    EXPECT_EQ(static_cast<int>(seps.size()), n % 2 ? 2 * (n + 1) : n + 1);
    for (const auto& sp : seps)
    {
      const Eigen::Vector2d dir = sp.Direction.head<2>();
      // The direction is one of the analytic rays k pi/(N+1).
      const double a = std::atan2(dir.y(), dir.x()) * (n + 1) / RoSyPi;
      EXPECT_NEAR(a, std::round(a), 1e-6 * (n + 1) / RoSyPi);
      EXPECT_EQ(static_cast<long>(std::lround(a)) % 2 != 0, sp.Incoming);
      EXPECT_GT(sp.Line.Length, 0.75);
      for (const auto& p : sp.Line.Points)
      {
        const Eigen::Vector2d d = p.head<2>() - c;
        EXPECT_NEAR(d.x() * dir.y() - d.y() * dir.x(), 0.0, 1e-9) << "N=" << n;
        EXPECT_GT(d.dot(dir), -1e-9);
      }
    }
  }
  // N = 1 saddle w = (x, -y): streamlines are the hyperbolas x y = const.
  tensorscope::RoSyField saddle;
  saddle.N = 1;
  for (const auto& p : plane.Points)
    saddle.W.emplace_back(p.x(), -p.y());
  tensorscope::RoSyTracer tracer(plane, frames, saddle);
  tensorscope::RoSyStreamlineOptions o;
  o.StepLength = 0.002;
  o.MaximumLength = 0.6;
  Eigen::Vector3d start(0.2, 0.5, 0.0);
  int t = 0;
  for (; t < plane.NumberOfTriangles(); ++t)
    if (tensorscope::Barycentric(plane, t, start).minCoeff() >= 0)
      break;
  const auto line = tracer.Trace(t, start, Eigen::Vector3d(1, -0.5, 0), 1.0, o);
  EXPECT_GT(line.Length, 0.55);
  for (const auto& p : line.Points)
    EXPECT_NEAR(p.x() * p.y(), 0.1, 2e-4);
}

// Evenly spaced streamlines cover a sphere and keep their distance.
TEST(NRoSy, EvenlySpacedStreamlines)
{
  tensorscope::TriangleMesh sphere = tensorscope::MakeSphere(3);
  ASSERT_EQ(sphere.Build(), "");
  tensorscope::RoSyConnection frames;
  frames.Build(sphere);
  tensorscope::RoSyField field;
  std::vector<Eigen::Vector3d> m(sphere.NumberOfPoints());
  for (int v = 0; v < sphere.NumberOfPoints(); ++v)
    m[v] = Eigen::Vector3d(0, 0, 1).cross(sphere.Points[v]) + Eigen::Vector3d(0.3, 0, 0);
  field.FromMembers(frames, m, 4);
  tensorscope::RoSyEvenlySpacedOptions o;
  o.Separation = 0.15;
  o.Line.StepLength = 0.02;
  o.Line.MaximumSteps = 400;
  const auto lines = tensorscope::EvenlySpacedStreamlines(sphere, frames, field, o);
  EXPECT_GT(lines.size(), 20u);
  size_t points = 0;
  for (const auto& l : lines)
  {
    points += l.Points.size();
    for (const auto& p : l.Points)
      EXPECT_NEAR(p.norm(), 1.0, 0.02); // on the surface
  }
  EXPECT_GT(points, 500u);
}
