// vtkNeutralSurface and vtkTracelessSurface against closed-form surfaces of
// linear tensor fields (piecewise-linear interpolation reproduces them
// exactly), on images and on tetrahedra; topology, sides, determinism and
// bad input.
#include "tsLargeArrays.h"
#include "tsNoiseEstimate.h"
#include "tsNoiseFloor.h"
#include "tsTestUtilities.h"

#include "vtkABCFlowSource.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkLinearTensorFieldSource.h"
#include "vtkNeutralSurface.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRateOfStrainTensor.h"
#include "vtkSMPTools.h"
#include "vtkSullivanVortexSource.h"
#include "vtkTornadoSource.h"
#include "vtkTracelessSurface.h"
#include "vtkTypeInt32Array.h"
#include "vtkUnstructuredGrid.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <vector>

namespace
{
using Vec = Eigen::Vector3d;
using Mat = Eigen::Matrix3d;

/// A linear field T(x) = T0 + x Tx + y Ty + z Tz (row-major 9-vectors).
struct LinearField
{
  std::array<double, 9> T0{}, Tx{}, Ty{}, Tz{};
  Mat At(const Vec& x) const
  {
    Mat m;
    for (int c = 0; c < 9; ++c)
    {
      m(c / 3, c % 3) = T0[c] + x[0] * Tx[c] + x[1] * Ty[c] + x[2] * Tz[c];
    }
    return m;
  }
  /// det of the deviator (the neutral cubic) and the mode's sign at x.
  double DetDeviator(const Vec& x) const
  {
    const Mat t = At(x);
    return (t - t.trace() / 3.0 * Mat::Identity()).determinant();
  }
  vtkSmartPointer<vtkLinearTensorFieldSource> Source(int dims, double lo, double hi, int type) const
  {
    auto s = vtkSmartPointer<vtkLinearTensorFieldSource>::New();
    s->SetT0(const_cast<double*>(this->T0.data()));
    s->SetTx(const_cast<double*>(this->Tx.data()));
    s->SetTy(const_cast<double*>(this->Ty.data()));
    s->SetTz(const_cast<double*>(this->Tz.data()));
    s->SetDimensions(dims, dims, dims);
    s->SetBounds(lo, hi, lo, hi, lo, hi);
    s->SetOutputType(type);
    return s;
  }
};

std::array<double, 9> Diag(double a, double b, double c)
{
  return { a, 0, 0, 0, b, 0, 0, 0, c };
}

/// Cylinder: deviator [[1, 0, 0], [0, x - 1/2, y], [0, y, -x - 1/2]] plus a
/// varying isotropic part; det(A) = 1/4 - x^2 - y^2 (linear inside).
LinearField Cylinder()
{
  LinearField f;
  f.T0 = Diag(1.3, -0.2, -0.2);
  f.Tx = Diag(0, 1, -1);
  f.Ty = { 0, 0, 0, 0, 0, 1, 0, 1, 0 };
  f.Tz = Diag(0.2, 0.2, 0.2);
  return f;
}

/// Two planes: deviator diag(1, b, -1 - b), b = 0.8 x + 0.3 y + 0.2 z + 0.05,
/// det(A) = -b (1 + b): neutral on b = 0 and b = -1, linear between them.
LinearField TwoPlanes()
{
  LinearField f;
  f.T0 = Diag(1, 0.05, -1.05);
  f.Tx = Diag(0, 0.8, -0.8);
  f.Ty = Diag(0, 0.3, -0.3);
  f.Tz = Diag(0, 0.2, -0.2);
  return f;
}

struct MeshTopology
{
  vtkIdType Vertices = 0, Edges = 0, Triangles = 0;
  int Components = 0;
  int NonManifoldEdges = 0;
  std::vector<std::array<vtkIdType, 2>> BoundaryEdges;
  int Euler() const { return int(this->Vertices - this->Edges + this->Triangles); }
};

std::vector<std::array<vtkIdType, 3>> Triangles(vtkPolyData* pd)
{
  std::vector<std::array<vtkIdType, 3>> out;
  vtkCellArray* polys = pd->GetPolys();
  vtkIdType n;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    EXPECT_EQ(n, 3);
    out.push_back({ ids[0], ids[1], ids[2] });
  }
  return out;
}

MeshTopology Topology(vtkPolyData* pd)
{
  MeshTopology t;
  const auto tris = Triangles(pd);
  t.Vertices = pd->GetNumberOfPoints();
  t.Triangles = static_cast<vtkIdType>(tris.size());
  std::map<std::array<vtkIdType, 2>, int> edges;
  std::vector<vtkIdType> parent(t.Vertices);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<vtkIdType(vtkIdType)> find = [&](vtkIdType i) {
    return parent[i] == i ? i : parent[i] = find(parent[i]);
  };
  for (const auto& tri : tris)
  {
    for (int e = 0; e < 3; ++e)
    {
      vtkIdType a = tri[e], b = tri[(e + 1) % 3];
      parent[find(a)] = find(b);
      if (a > b)
      {
        std::swap(a, b);
      }
      ++edges[{ a, b }];
    }
  }
  t.Edges = static_cast<vtkIdType>(edges.size());
  for (const auto& e : edges)
  {
    if (e.second == 1)
    {
      t.BoundaryEdges.push_back(e.first);
    }
    else if (e.second > 2)
    {
      ++t.NonManifoldEdges;
    }
  }
  for (vtkIdType i = 0; i < t.Vertices; ++i)
  {
    t.Components += find(i) == i ? 1 : 0;
  }
  return t;
}

Vec Point(vtkPolyData* pd, vtkIdType i)
{
  double p[3];
  pd->GetPoint(i, p);
  return Vec(p[0], p[1], p[2]);
}

/// Largest distance to the exact surface over the vertices, the edge
/// midpoints and the centroids of the triangles.
double MaxDistance(vtkPolyData* pd, const std::function<double(const Vec&)>& distance)
{
  double worst = 0.0;
  for (const auto& tri : Triangles(pd))
  {
    const Vec a = Point(pd, tri[0]), b = Point(pd, tri[1]), c = Point(pd, tri[2]);
    const Vec samples[5] = { a, 0.5 * (a + b), 0.5 * (b + c), 0.5 * (a + c), (a + b + c) / 3.0 };
    for (const Vec& x : samples)
    {
      worst = std::max(worst, distance(x));
    }
  }
  return worst;
}

bool OnBox(const Vec& x, double lo, double hi)
{
  for (int k = 0; k < 3; ++k)
  {
    if (std::abs(x[k] - lo) < 1e-9 || std::abs(x[k] - hi) < 1e-9)
    {
      return true;
    }
  }
  return false;
}

/// Every edge with one triangle lies on the domain's boundary (no cracks).
void ExpectWatertightInside(vtkPolyData* pd, const MeshTopology& t, double lo, double hi)
{
  EXPECT_EQ(t.NonManifoldEdges, 0);
  int inner = 0;
  for (const auto& e : t.BoundaryEdges)
  {
    inner += OnBox(0.5 * (Point(pd, e[0]) + Point(pd, e[1])), lo, hi) ? 0 : 1;
  }
  EXPECT_EQ(inner, 0) << "open edges inside the domain (cracks)";
}

/// The mode has opposite signs on the two sides: linear (det A > 0) ahead of
/// "LinearDirection" and of the normals, planar behind.
void ExpectSides(vtkPolyData* pd, const LinearField& f, double step)
{
  vtkDataArray* dir = pd->GetPointData()->GetArray("LinearDirection");
  vtkDataArray* normals = pd->GetPointData()->GetNormals();
  ASSERT_NE(dir, nullptr);
  ASSERT_NE(normals, nullptr);
  int checked = 0, wrong = 0;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); i += 7)
  {
    const Vec x = Point(pd, i);
    const Vec d(dir->GetTuple3(i));
    const Vec n(normals->GetTuple3(i));
    const double ahead = f.DetDeviator(x + step * d), behind = f.DetDeviator(x - step * d);
    wrong += (ahead > 0.0 && behind < 0.0) ? 0 : 1;
    wrong += n.dot(d) > 0.5 ? 0 : 1;
    ++checked;
  }
  EXPECT_GT(checked, 10);
  EXPECT_EQ(wrong, 0);
}

class WarningObserver
{
public:
  WarningObserver()
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* self, void* text) {
      static_cast<WarningObserver*>(self)->Messages += text ? static_cast<const char*>(text) : "";
    });
  }
  void Watch(vtkObject* o) { o->AddObserver(vtkCommand::WarningEvent, this->Callback); }
  std::string Messages;

private:
  vtkNew<vtkCallbackCommand> Callback;
};
} // namespace

TEST(NeutralSurface, CylinderOnImageAndTetrahedra)
{
  const LinearField f = Cylinder();
  for (int type : { 0, 1 })
  {
    auto source = f.Source(21, -1.0, 1.0, type);
    vtkNew<vtkNeutralSurface> neutral;
    neutral->SetInputConnection(source->GetOutputPort());
    // (no triangle budget: the refinement's full accuracy; the default budget
    // is TriangleBudgetOnACleanCylinder's)
    neutral->SetMaximumTrianglesPerTetrahedron(0);
    ASSERT_EQ(tstest::UpdateAndReport(neutral), 1);
    vtkPolyData* out = neutral->GetOutput();
    ASSERT_GT(out->GetNumberOfCells(), 1000);
    const double cell = 0.1;
    const double d = MaxDistance(out, [](const Vec& x) { return std::abs(x.head<2>().norm() - 0.5); });
    EXPECT_LE(d, 0.01 * cell) << "type " << type;
    const MeshTopology t = Topology(out);
    EXPECT_EQ(t.Components, 1);
    EXPECT_EQ(t.Euler(), 0); // an annulus: the cylinder cut by z = +-1
    ExpectWatertightInside(out, t, -1.0, 1.0);
    ExpectSides(out, f, 0.02);
    for (const char* name : { "Tensor", "Trace", "Magnitude", "Determinant", "Mode",
           "DeviatorMagnitude", "LinearDirection", "Normals" })
    {
      EXPECT_NE(out->GetPointData()->GetArray(name), nullptr) << name;
    }
    // On the surface: neutral (mode 0), and the interpolated tensor is the field's.
    vtkDataArray* mode = out->GetPointData()->GetArray("Mode");
    vtkDataArray* trace = out->GetPointData()->GetArray("Trace");
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); i += 11)
    {
      EXPECT_NEAR(mode->GetTuple1(i), 0.0, 1e-6);
      EXPECT_NEAR(trace->GetTuple1(i), f.At(Point(out, i)).trace(), 1e-6);
    }
  }
}

TEST(NeutralSurface, DegenerateCylinderRaisesCoarserSides)
{
  // The cylinder through grid lines: the field's determinant is 0 up to
  // rounding along whole cell edges, so rounding decides the signs there and
  // a coarser tetrahedron beside a subdivided one may see no sign change
  // where the finer face lattice has one. Those tetrahedra are raised (and
  // extracted again) until no face curve is left unmatched: the surface
  // stays watertight without the refinement too (before the raise: 16
  // mismatched chains, 29 open edges).
  const LinearField f = Cylinder();
  auto source = f.Source(21, -1.0, 1.0, 0);
  for (int depth : { 0, 4 })
  {
    SCOPED_TRACE("depth " + std::to_string(depth));
    vtkNew<vtkNeutralSurface> neutral;
    neutral->SetInputConnection(source->GetOutputPort());
    neutral->SetMaximumRefinementDepth(depth);
    ASSERT_EQ(tstest::UpdateAndReport(neutral), 1);
    vtkPolyData* out = neutral->GetOutput();
    auto count = [&](const char* name) {
      vtkDataArray* a = out->GetFieldData()->GetArray(name);
      return a ? a->GetTuple1(0) : -1.0;
    };
    EXPECT_GT(count("RaisedTetrahedra"), 0.0);
    EXPECT_EQ(count("ChainMismatches"), 0.0);
    const MeshTopology t = Topology(out);
    EXPECT_EQ(t.Components, 1);
    EXPECT_EQ(t.Euler(), 0);
    ExpectWatertightInside(out, t, -1.0, 1.0);
  }
}

TEST(NeutralSurface, TwoPlanes)
{
  const LinearField f = TwoPlanes();
  const Vec g(0.8, 0.3, 0.2);
  for (int type : { 0, 1 })
  {
    auto source = f.Source(16, -1.5, 1.5, type);
    vtkNew<vtkNeutralSurface> neutral;
    neutral->SetInputConnection(source->GetOutputPort());
    ASSERT_EQ(tstest::UpdateAndReport(neutral), 1);
    vtkPolyData* out = neutral->GetOutput();
    const double cell = 3.0 / 15.0;
    const double d = MaxDistance(out, [&](const Vec& x) {
      const double b = g.dot(x) + 0.05;
      return std::min(std::abs(b), std::abs(b + 1.0)) / g.norm();
    });
    EXPECT_LE(d, 0.01 * cell);
    EXPECT_LE(d, 1e-6); // planes are reproduced exactly (up to the float points of the tetrahedra)
    const MeshTopology t = Topology(out);
    EXPECT_EQ(t.Components, 2);
    EXPECT_EQ(t.Euler(), 2); // two disks
    ExpectWatertightInside(out, t, -1.5, 1.5);
    ExpectSides(out, f, 0.05);
  }
}

TEST(NeutralSurface, GeneralLinearFieldSeparatesLinearFromPlanar)
{
  LinearField f;
  f.T0 = { 0.4, 0.3, -0.2, 0.3, -0.1, 0.5, -0.2, 0.5, 0.2 };
  f.Tx = { 0.9, 0.1, 0.0, 0.1, -0.4, 0.2, 0.0, 0.2, 0.3 };
  f.Ty = { -0.2, 0.6, 0.1, 0.6, 0.5, 0.0, 0.1, 0.0, -0.1 };
  f.Tz = { 0.1, 0.0, 0.7, 0.0, 0.2, -0.3, 0.7, -0.3, -0.5 };
  auto source = f.Source(25, -1.0, 1.0, 0);
  vtkNew<vtkNeutralSurface> neutral;
  neutral->SetInputConnection(source->GetOutputPort());
  ASSERT_EQ(tstest::UpdateAndReport(neutral), 1);
  vtkPolyData* out = neutral->GetOutput();
  ASSERT_GT(out->GetNumberOfCells(), 500);
  // Distance to the exact cubic: |f| / |grad f| (first order, f exact and smooth here).
  const double cell = 2.0 / 24.0;
  const double d = MaxDistance(out, [&](const Vec& x) {
    const double h = 1e-6;
    Vec grad;
    for (int k = 0; k < 3; ++k)
    {
      Vec e = Vec::Zero();
      e[k] = h;
      grad[k] = (f.DetDeviator(x + e) - f.DetDeviator(x - e)) / (2 * h);
    }
    return std::abs(f.DetDeviator(x)) / std::max(grad.norm(), 1e-12);
  });
  EXPECT_LE(d, 0.01 * cell);
  const MeshTopology t = Topology(out);
  ExpectWatertightInside(out, t, -1.0, 1.0);
  ExpectSides(out, f, 0.01);
}

TEST(NeutralSurface, AdaptiveRefinementIsAccurateWithFewerTriangles)
{
  // The cylinder of radius 5 cells (through grid lines, where the surface
  // leaves the faces between two of their points) and a general curved
  // cubic: the defaults (A-patch subdivision from the cells, refinement, one
  // level more where the refinement cannot follow the surface within a face)
  // meet the 1% bound with fewer triangles than lattice level 1 with
  // refinement (the previous defaults) and far fewer than the regular level
  // 2, and stay crack-free. Without the raised level, the chords across the
  // cylinder's grid lines stay 5% of a cell off. (Without the triangle
  // budget, which would limit the cylinder's refinement: see
  // TriangleBudgetOnACleanCylinder.)
  struct Run
  {
    vtkIdType Triangles;
    double Distance;
    double Raised;
  };
  auto run = [](vtkAlgorithm* source, int level, int depth, int maxLevel,
               const std::function<double(const Vec&)>& distance, double lo, double hi) {
    vtkNew<vtkNeutralSurface> neutral;
    neutral->SetInputConnection(source->GetOutputPort());
    neutral->SetMaximumTrianglesPerTetrahedron(0);
    if (level >= 0)
    {
      neutral->SetSubdivisionLevel(level);
      neutral->SetMaximumRefinementDepth(depth);
      neutral->SetMaximumSubdivisionLevel(maxLevel);
    }
    EXPECT_EQ(tstest::UpdateAndReport(neutral), 1);
    vtkPolyData* out = neutral->GetOutput();
    if (level < 0)
    {
      ExpectWatertightInside(out, Topology(out), lo, hi);
    }
    vtkDataArray* raised = out->GetFieldData()->GetArray("RaisedTetrahedra");
    return Run{ out->GetNumberOfCells(), MaxDistance(out, distance),
      raised ? raised->GetTuple1(0) : -1.0 };
  };
  LinearField general;
  general.T0 = { 0.4, 0.3, -0.2, 0.3, -0.1, 0.5, -0.2, 0.5, 0.2 };
  general.Tx = { 0.9, 0.1, 0.0, 0.1, -0.4, 0.2, 0.0, 0.2, 0.3 };
  general.Ty = { -0.2, 0.6, 0.1, 0.6, 0.5, 0.0, 0.1, 0.0, -0.1 };
  general.Tz = { 0.1, 0.0, 0.7, 0.0, 0.2, -0.3, 0.7, -0.3, -0.5 };
  auto generalDistance = [&](const Vec& x) {
    const double h = 1e-6;
    Vec grad;
    for (int k = 0; k < 3; ++k)
    {
      Vec e = Vec::Zero();
      e[k] = h;
      grad[k] = (general.DetDeviator(x + e) - general.DetDeviator(x - e)) / (2 * h);
    }
    return std::abs(general.DetDeviator(x)) / std::max(grad.norm(), 1e-12);
  };
  auto cylinderDistance = [](const Vec& x) { return std::abs(x.head<2>().norm() - 0.5); };
  for (int type : { 0, 1 })
  {
    for (int field : { 0, 1 })
    {
      SCOPED_TRACE("type " + std::to_string(type) + " field " + std::to_string(field));
      auto source = field == 0 ? Cylinder().Source(21, -1.0, 1.0, type) : general.Source(25, -1.0, 1.0, type);
      const double cell = field == 0 ? 0.1 : 2.0 / 24.0;
      const std::function<double(const Vec&)> distance =
        field == 0 ? std::function<double(const Vec&)>(cylinderDistance) : generalDistance;
      const Run defaults = run(source, -1, 0, 0, distance, -1.0, 1.0);
      const Run level2 = run(source, 2, 0, 2, distance, -1.0, 1.0);
      const Run level1 = run(source, 1, 0, 1, distance, -1.0, 1.0);
      const Run level1Refined = run(source, 1, 3, 2, distance, -1.0, 1.0);
      const Run level0Refined = run(source, 0, 4, 0, distance, -1.0, 1.0);
      EXPECT_LE(defaults.Distance, 0.01 * cell);
      EXPECT_LT(defaults.Distance, 0.6 * level1.Distance); // refinement pays off
      EXPECT_LT(defaults.Triangles, level1Refined.Triangles);
      EXPECT_LT(defaults.Triangles, 0.5 * level2.Triangles);
      if (type == 0 && field == 0)
      {
        EXPECT_GT(level0Refined.Distance, 0.04 * cell); // chords across the grid lines
        EXPECT_GT(defaults.Raised, 0.0);
      }
      std::cout << "[ measured ] type " << type << " field " << field << ": defaults "
                << defaults.Triangles << " triangles, " << 100 * defaults.Distance / cell
                << "% of a cell, " << defaults.Raised << " raised; level 1 refined "
                << level1Refined.Triangles << ", " << 100 * level1Refined.Distance / cell
                << "%; level 0 refined, not adaptive " << level0Refined.Triangles << ", "
                << 100 * level0Refined.Distance / cell << "%; level 2 " << level2.Triangles
                << ", " << 100 * level2.Distance / cell << "%; level 1 " << level1.Triangles
                << ", " << 100 * level1.Distance / cell << "%\n";
    }
  }
}

TEST(NeutralSurface, AdaptiveSubdivisionResolvesACylinderThinnerThanACell)
{
  // The cylinder of radius 1/2 on grids of 0.83 and 0.625 spacing (bounds
  // exact in float): at 0.83 no grid point lies inside it, so marching
  // tetrahedra on the cells (level 0) cannot see a surface that only cuts
  // edges twice; adaptive A-patch subdivision
  // from level 0 finds the annulus whole (one component, Euler 0, no cracks,
  // every vertex on the cylinder), with every sub-tetrahedron certified
  // single-sheeted and every finer face curve followed by its coarser side.
  auto count = [](vtkPolyData* pd, const char* name) {
    vtkDataArray* a = pd->GetFieldData()->GetArray(name);
    return a ? a->GetTuple1(0) : -1.0;
  };
  for (int dims : { 4, 5 })
  {
    for (int type : { 0, 1 })
    {
      SCOPED_TRACE("dims " + std::to_string(dims) + " type " + std::to_string(type));
      auto source = Cylinder().Source(dims, -1.25, 1.25, type);
      auto extract = [&](int maxLevel) {
        auto neutral = vtkSmartPointer<vtkNeutralSurface>::New();
        neutral->SetInputConnection(source->GetOutputPort());
        // (a feature only the subdivision finds: no triangle budget, which
        // counts the crossed tetrahedra at the base level)
        neutral->SetMaximumTrianglesPerTetrahedron(0);
        neutral->SetSubdivisionLevel(0);
        neutral->SetMaximumSubdivisionLevel(maxLevel);
        EXPECT_EQ(tstest::UpdateAndReport(neutral), 1);
        return vtkSmartPointer<vtkPolyData>(neutral->GetOutput());
      };
      vtkSmartPointer<vtkPolyData> plain = extract(0), adaptive = extract(4);
      const MeshTopology tp = Topology(plain), ta = Topology(adaptive);
      std::cout << "[ measured ] dims " << dims << " type " << type << ": level 0 "
                << tp.Triangles << " triangles, " << tp.Components << " components, Euler "
                << tp.Euler() << "; adaptive " << ta.Triangles << " triangles, "
                << count(adaptive, "AdaptiveTetrahedra") << " tetrahedra subdivided\n";
      EXPECT_EQ(count(plain, "AdaptiveTetrahedra"), 0.0);
      EXPECT_GT(count(adaptive, "AdaptiveTetrahedra"), 0.0);
      EXPECT_EQ(count(adaptive, "UncertifiedTetrahedra"), 0.0);
      EXPECT_EQ(count(adaptive, "ChainMismatches"), 0.0);
      EXPECT_EQ(ta.Components, 1);
      EXPECT_EQ(ta.Euler(), 0);
      ExpectWatertightInside(adaptive, ta, -1.25, 1.25);
      EXPECT_LE(MaxDistance(adaptive, [](const Vec& x) { return std::abs(x.head<2>().norm() - 0.5); }),
        0.01 * 2.5 / (dims - 1));
      // Level 0 alone gets the topology wrong on at least one of them.
      if (dims == 4)
      {
        int cracks = 0;
        for (const auto& e : tp.BoundaryEdges)
        {
          cracks += OnBox(0.5 * (Point(plain, e[0]) + Point(plain, e[1])), -1.25, 1.25) ? 0 : 1;
        }
        EXPECT_TRUE(tp.Components != 1 || tp.Euler() != 0 || cracks > 0);
      }
    }
  }
}

TEST(NeutralSurface, AdaptiveSubdivisionOnTheTornadoStaysWatertight)
{
  // A real flow's rate of strain has both: tetrahedra that finer levels
  // certify (subdivided) and nearly neutral ones no level certifies (left at
  // level 1, with the finer ones beside them). The surface stays a manifold
  // without cracks inside the domain, and every finer face curve is followed.
  vtkNew<vtkTornadoSource> tornado;
  tornado->SetDimensions(32, 32, 32);
  vtkNew<vtkRateOfStrainTensor> strain;
  strain->SetInputConnection(tornado->GetOutputPort());
  vtkNew<vtkNeutralSurface> neutral;
  neutral->SetInputConnection(strain->GetOutputPort());
  neutral->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RateOfStrain");
  ASSERT_EQ(tstest::UpdateAndReport(neutral), 1);
  vtkPolyData* out = neutral->GetOutput();
  auto count = [&](const char* name) {
    vtkDataArray* a = out->GetFieldData()->GetArray(name);
    return a ? a->GetTuple1(0) : -1.0;
  };
  EXPECT_GT(count("AdaptiveTetrahedra"), 50.0);
  EXPECT_GT(count("UncertifiedTetrahedra"), 1000.0);
  EXPECT_EQ(count("ChainMismatches"), 0.0);
  double b[6];
  tornado->GetOutput()->GetBounds(b);
  for (int k = 1; k < 3; ++k) // a cube (OnBox takes one interval for all axes)
  {
    ASSERT_EQ(b[2 * k], b[0]);
    ASSERT_EQ(b[2 * k + 1], b[1]);
  }
  ExpectWatertightInside(out, Topology(out), b[0], b[1]);
}

TEST(NeutralSurface, SameResultForAnyThreadCount)
{
  vtkNew<vtkSullivanVortexSource> vortex;
  vortex->SetDimensions(32, 32, 32);
  vtkNew<vtkRateOfStrainTensor> strain;
  strain->SetInputConnection(vortex->GetOutputPort());
  strain->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  strain->Update();
  std::vector<vtkSmartPointer<vtkPolyData>> results;
  for (int threads : { 1, 2 })
  {
    EXPECT_TRUE(vtkSMPTools::SetBackend("STDThread"));
    vtkSMPTools::Initialize(threads);
    vtkNew<vtkNeutralSurface> neutral;
    neutral->SetInputData(strain->GetOutput());
    neutral->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RateOfStrain");
    neutral->Update();
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->DeepCopy(neutral->GetOutput());
    results.push_back(copy);
  }
  vtkSMPTools::Initialize(0);
  ASSERT_GT(results[0]->GetNumberOfCells(), 100);
  ASSERT_EQ(results[0]->GetNumberOfPoints(), results[1]->GetNumberOfPoints());
  ASSERT_EQ(results[0]->GetNumberOfCells(), results[1]->GetNumberOfCells());
  for (vtkIdType i = 0; i < results[0]->GetNumberOfPoints(); ++i)
  {
    ASSERT_EQ(Point(results[0], i), Point(results[1], i)) << i; // bit-identical
  }
  EXPECT_EQ(Triangles(results[0]), Triangles(results[1]));
  // A closed-up surface inside the domain: no cracks.
  double b[6];
  results[0]->GetBounds(b);
  const MeshTopology t = Topology(results[0]);
  EXPECT_EQ(t.NonManifoldEdges, 0);
}

// Output arrays in huge-page buffers (tsLargeArrays.h): owned by the
// array, usable like any other (resize, copy, free).
TEST(LargeArrays, AllocatedArraysBehaveAsVTKArrays)
{
  vtkNew<vtkDoubleArray> a;
  ASSERT_TRUE(tensorscope::AllocateLargeArray(a.Get(), 3, 1 << 20)); // 24 MiB
  EXPECT_EQ(a->GetNumberOfComponents(), 3);
  EXPECT_EQ(a->GetNumberOfTuples(), 1 << 20);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a->GetPointer(0)) % tensorscope::HugePageSize, 0u);
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    a->SetTuple3(i, i, -i, 0.5 * i);
  }
  vtkNew<vtkDoubleArray> copy;
  copy->DeepCopy(a);
  EXPECT_EQ(copy->GetTuple3(777)[1], -777.0);
  a->InsertNextTuple3(1, 2, 3); // grows the buffer (realloc of a free()-able block)
  EXPECT_EQ(a->GetNumberOfTuples(), (1 << 20) + 1);
  EXPECT_EQ(a->GetTuple3(12345)[0], 12345.0);
  a->Resize(10);
  EXPECT_EQ(a->GetTuple3(9)[2], 4.5);
  vtkNew<vtkTypeInt32Array> small;
  ASSERT_TRUE(tensorscope::AllocateLargeArray(small.Get(), 1, 7)); // below the threshold
  EXPECT_EQ(small->GetNumberOfTuples(), 7);
  small->SetValue(6, 42);
  EXPECT_EQ(small->GetValue(6), 42);
}

TEST(NeutralSurface, LargeOutputsLiveInHugePageBuffers)
{
  vtkNew<vtkSullivanVortexSource> vortex;
  vortex->SetDimensions(64, 64, 64);
  vtkNew<vtkRateOfStrainTensor> strain;
  strain->SetInputConnection(vortex->GetOutputPort());
  strain->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  vtkNew<vtkNeutralSurface> neutral;
  neutral->SetInputConnection(strain->GetOutputPort());
  neutral->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RateOfStrain");
  neutral->SetSubdivisionLevel(1); // (a denser surface than the defaults')
  neutral->Update();
  vtkPolyData* out = neutral->GetOutput();
  ASSERT_GT(out->GetNumberOfPoints(), 100000);
  // Every output array of at least HugePageThreshold bytes (here the
  // 9-component tensors; points, normals and cells are 3.6 MB) is 2 MiB
  // aligned.
  int large = 0;
  auto check = [&](vtkDataArray* array) {
    const auto bytes = static_cast<std::size_t>(array->GetNumberOfValues()) * array->GetDataTypeSize();
    if (bytes >= tensorscope::HugePageThreshold)
    {
      ++large;
      EXPECT_EQ(reinterpret_cast<std::uintptr_t>(array->GetVoidPointer(0)) % tensorscope::HugePageSize, 0u)
        << array->GetName();
    }
  };
  check(out->GetPoints()->GetData());
  check(out->GetPolys()->GetConnectivityArray());
  for (int i = 0; i < out->GetPointData()->GetNumberOfArrays(); ++i)
  {
    check(out->GetPointData()->GetArray(i));
  }
  EXPECT_GE(large, 1);
  // The same surface as a copy in ordinary VTK arrays.
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(out);
  EXPECT_EQ(Triangles(copy), Triangles(out));
  const MeshTopology t = Topology(out);
  EXPECT_EQ(t.NonManifoldEdges, 0);
}

TEST(NeutralSurface, NeutralEverywhereWarnsAndOutputsNothing)
{
  // Deviator diag(a, 0, -a): the rate of strain of a planar shear is like this.
  LinearField f;
  f.T0 = Diag(1.5, 0.5, -0.5);
  f.Tx = Diag(1, 0, -1);
  auto source = f.Source(6, -0.5, 0.5, 0);
  vtkNew<vtkNeutralSurface> neutral;
  WarningObserver warnings;
  warnings.Watch(neutral);
  neutral->SetInputConnection(source->GetOutputPort());
  EXPECT_EQ(tstest::UpdateAndReport(neutral), 1);
  EXPECT_EQ(neutral->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_NE(warnings.Messages.find("neutral everywhere"), std::string::npos) << warnings.Messages;
}

TEST(TracelessSurface, PlaneOnImageAndTetrahedra)
{
  LinearField f = Cylinder(); // trace 0.9 + 0.6 z: traceless on z = -1.5
  f.T0 = Diag(0.4, 0.1, -0.2);
  f.Tx = Diag(0.5, 0.2, -0.2);
  f.Ty = { 0, 0.3, 0, 0.3, -0.3, 0, 0, 0, 0 };
  f.Tz = Diag(0.2, 0.2, -0.1);
  // trace = 0.3 + 0.5 x - 0.3 y + 0.3 z
  const Vec g(0.5, -0.3, 0.3);
  for (int type : { 0, 1 })
  {
    auto source = f.Source(17, -1.0, 1.0, type);
    vtkNew<vtkTracelessSurface> traceless;
    traceless->SetInputConnection(source->GetOutputPort());
    ASSERT_EQ(tstest::UpdateAndReport(traceless), 1);
    vtkPolyData* out = traceless->GetOutput();
    ASSERT_GT(out->GetNumberOfCells(), 100);
    const double d =
      MaxDistance(out, [&](const Vec& x) { return std::abs(g.dot(x) + 0.3) / g.norm(); });
    EXPECT_LE(d, 0.01 * 2.0 / 16.0);
    EXPECT_LE(d, 1e-6);
    const MeshTopology t = Topology(out);
    EXPECT_EQ(t.Components, 1);
    EXPECT_EQ(t.Euler(), 1); // a polygon
    ExpectWatertightInside(out, t, -1.0, 1.0);
    vtkPointData* pd = out->GetPointData();
    ASSERT_NE(pd->GetScalars(), nullptr);
    EXPECT_STREQ(pd->GetScalars()->GetName(), "Mode");
    for (const char* name : { "Tensor", "Trace", "Magnitude", "Determinant", "DeviatorMagnitude" })
    {
      EXPECT_NE(pd->GetArray(name), nullptr) << name;
    }
    // Mode against the exact field at the points.
    vtkDataArray* mode = pd->GetArray("Mode");
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); i += 5)
    {
      const Mat t3 = f.At(Point(out, i));
      const Mat a = t3 - t3.trace() / 3.0 * Mat::Identity();
      const double exact = 3.0 * std::sqrt(6.0) * a.determinant() / std::pow(a.norm(), 3);
      EXPECT_NEAR(mode->GetTuple1(i), exact, 1e-6);
    }
  }
}

TEST(TracelessSurface, DivergenceFreeFlowsWarnAndOutputNothing)
{
  vtkNew<vtkABCFlowSource> abc;
  abc->SetDimensions(24, 24, 24);
  vtkNew<vtkSullivanVortexSource> sullivan;
  sullivan->SetDimensions(32, 32, 32);
  for (vtkAlgorithm* flow : std::initializer_list<vtkAlgorithm*>{ abc, sullivan })
  {
    vtkNew<vtkRateOfStrainTensor> strain;
    strain->SetInputConnection(flow->GetOutputPort());
    strain->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
    vtkNew<vtkTracelessSurface> traceless;
    WarningObserver warnings;
    warnings.Watch(traceless);
    traceless->SetInputConnection(strain->GetOutputPort());
    traceless->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RateOfStrain");
    EXPECT_EQ(tstest::UpdateAndReport(traceless), 1);
    EXPECT_EQ(traceless->GetOutput()->GetNumberOfCells(), 0) << flow->GetClassName();
    EXPECT_NE(warnings.Messages.find("traceless everywhere"), std::string::npos)
      << flow->GetClassName() << ": " << warnings.Messages;
  }
}

namespace
{
vtkSmartPointer<vtkImageData> TensorImage(int nx, int ny, int nz, int components)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  vtkNew<vtkDoubleArray> a;
  a->SetName("T");
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    a->SetValue(i, 0.01 * (i % 17) - 0.05);
  }
  image->GetPointData()->AddArray(a);
  return image;
}

template <typename Filter>
void ExpectSurfaceFailure(vtkDataObject* input, const char* name, const std::string& expected)
{
  vtkNew<Filter> filter;
  tstest::ErrorObserver errors;
  errors.Watch(filter);
  errors.Watch(filter->GetExecutive());
  filter->SetInputData(input);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name);
  EXPECT_EQ(tstest::UpdateAndReport(filter), 0) << expected;
  EXPECT_TRUE(errors.Contains(expected)) << "wanted '" << expected << "' in: " << errors.All();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0) << "partial output";
}

template <typename Filter>
void BadInputCases(const std::string& prefix)
{
  auto image = TensorImage(5, 5, 5, 9);
  ExpectSurfaceFailure<Filter>(image, "Stress", prefix + ": no point data array 'Stress'");
  auto vectors = TensorImage(5, 5, 5, 3);
  ExpectSurfaceFailure<Filter>(vectors, "T", "has 3 components; expected 6 or 9");
  // A tensor missing at some points (NaN or Inf) is a missing value, not an
  // error; missing everywhere, nothing is left.
  for (double bad :
    { std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity() })
  {
    auto partly = TensorImage(5, 5, 5, 6);
    partly->GetPointData()->GetArray("T")->SetComponent(7, 2, bad);
    vtkNew<Filter> filter;
    tstest::ErrorObserver errors;
    errors.Watch(filter);
    filter->SetInputData(partly);
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "T");
    EXPECT_EQ(tstest::UpdateAndReport(filter), 1) << errors.All();
    vtkPolyData* out = filter->GetOutput();
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      ASSERT_TRUE(Point(out, i).allFinite()) << i;
    }
    auto all = TensorImage(5, 5, 5, 6);
    all->GetPointData()->GetArray("T")->Fill(bad);
    ExpectSurfaceFailure<Filter>(all, "T",
      "every one of the 125 tuples of input array 'T' is NaN or Inf (missing): nothing is left "
      "to analyze");
  }
  vtkNew<vtkUnstructuredGrid> empty;
  ExpectSurfaceFailure<Filter>(empty, "T", "empty");
  auto flat = TensorImage(8, 8, 1, 9);
  ExpectSurfaceFailure<Filter>(flat, "T", "2D grid (dimensions 8 x 8 x 1)");
}
} // namespace

TEST(NeutralSurface, BadInput)
{
  BadInputCases<vtkNeutralSurface>("Neutral surface");
}

TEST(TracelessSurface, BadInput)
{
  BadInputCases<vtkTracelessSurface>("Traceless surface");
}

// ---------------------------------------------------------------------------
// Noise and missing values.
namespace
{
/// @p data with white noise of standard deviation @p sigma added to the six
/// independent components of its 9-component tensor array @p name (kept
/// symmetric; deterministic: a hash of each point's position), at the points
/// where @p where holds.
vtkSmartPointer<vtkDataSet> WithTensorNoise(vtkDataSet* data, const char* name, double sigma,
  const std::function<bool(const Vec&)>& where = nullptr)
{
  vtkSmartPointer<vtkDataSet> copy = vtk::TakeSmartPointer(data->NewInstance());
  copy->DeepCopy(data);
  vtkDataArray* t = copy->GetPointData()->GetArray(name);
  static const int pairs[6][2] = { { 0, 0 }, { 1, 1 }, { 2, 2 }, { 0, 1 }, { 0, 2 }, { 1, 2 } };
  for (vtkIdType i = 0; i < copy->GetNumberOfPoints(); ++i)
  {
    double x[3], v[9];
    copy->GetPoint(i, x);
    if (where && !where(Vec(x[0], x[1], x[2])))
    {
      continue;
    }
    t->GetTuple(i, v);
    const std::uint64_t key = tensorscope::noise::PositionKey(x);
    for (int c = 0; c < 6; ++c)
    {
      const double e = sigma * tensorscope::noise::HashedNormal(key, c);
      v[3 * pairs[c][0] + pairs[c][1]] += e;
      if (pairs[c][0] != pairs[c][1])
      {
        v[3 * pairs[c][1] + pairs[c][0]] += e;
      }
    }
    t->SetTuple(i, v);
  }
  return copy;
}

double FieldValue(vtkDataObject* out, const char* name)
{
  double v = -1.0;
  return tensorscope::GetFieldValue(out, name, v) ? v : -1.0;
}

struct Extraction
{
  vtkSmartPointer<vtkPolyData> Surface;
  double Seconds = 0.0;
  std::string Warnings;
};

/// The neutral surface of @p input (tensor array @p name) with @p setup applied.
Extraction Neutral(vtkDataSet* input, const char* name,
  const std::function<void(vtkNeutralSurface*)>& setup = nullptr)
{
  vtkNew<vtkNeutralSurface> neutral;
  WarningObserver warnings;
  warnings.Watch(neutral);
  neutral->SetInputData(input);
  neutral->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name);
  if (setup)
  {
    setup(neutral);
  }
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(tstest::UpdateAndReport(neutral), 1);
  Extraction e;
  e.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  e.Surface = vtkSmartPointer<vtkPolyData>::New();
  e.Surface->ShallowCopy(neutral->GetOutput());
  e.Warnings = warnings.Messages;
  return e;
}

/// The cylinder's field (21^3 points on [-1, 1]) for x < 0.25 and an
/// isotropic tensor (no deviator: no signal) beyond, with white noise of
/// @p sigma everywhere: a measured volume whose flow fills part of it.
vtkSmartPointer<vtkDataSet> CylinderBesideNoise(double sigma)
{
  auto source = Cylinder().Source(21, -1.0, 1.0, 0);
  source->Update();
  vtkSmartPointer<vtkDataSet> field = vtk::TakeSmartPointer(
    vtkDataSet::SafeDownCast(source->GetOutputDataObject(0))->NewInstance());
  field->DeepCopy(source->GetOutputDataObject(0));
  vtkDataArray* t = field->GetPointData()->GetArray("Tensor");
  for (vtkIdType i = 0; i < field->GetNumberOfPoints(); ++i)
  {
    double x[3];
    field->GetPoint(i, x);
    if (x[0] > 0.25)
    {
      const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
      t->SetTuple(i, identity);
    }
  }
  return WithTensorNoise(field, "Tensor", sigma);
}

/// The quantile @p q of @p values.
double Quantile(std::vector<double> values, double q)
{
  if (values.empty())
  {
    return 0.0;
  }
  const auto k = static_cast<std::size_t>(q * double(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}
} // namespace

TEST(NeutralSurface, NoisyCylinderStaysWithinTheNoiseUncertainty)
{
  // The cylinder det A = 1/4 - r^2 (21^3 points on [-1, 1], cell 0.1) with
  // white noise of sigma = 0.03 in each independent tensor component. On
  // the cylinder |grad det A| = 1 and spread(adj A) = 1, so the noise moves
  // the surface by about delta = NoiseFloor (tsNeutralSurface.h
  // SurfaceUncertainty), here 0.6 cells. With the noise floor estimated from
  // the tensors: the estimate is TensorNoiseFloor(sigma) within 10%, the
  // surface stays within the noise's uncertainty of the exact cylinder
  // (measured: median 0.21 delta, 99% 1.1 delta, max 1.6 delta), has at most
  // 4 triangles per crossed tetrahedron without the budget having to step
  // in, and less than half the triangles of the noise features off
  // (NoiseFloor 0: refinement and subdivision on the noise; measured 6562
  // and 16040).
  const double sigma = 0.03;
  auto source = Cylinder().Source(21, -1.0, 1.0, 0);
  source->Update();
  auto noisy = WithTensorNoise(vtkDataSet::SafeDownCast(source->GetOutputDataObject(0)), "Tensor", sigma);
  const Extraction with = Neutral(noisy, "Tensor");
  const Extraction without = Neutral(noisy, "Tensor", [](vtkNeutralSurface* f) {
    f->SetNoiseFloor(0.0);
    f->SetMaximumTrianglesPerTetrahedron(0);
  });
  vtkPolyData* out = with.Surface;
  const double floor = FieldValue(out, "NoiseFloor");
  EXPECT_EQ(FieldValue(out, "NoiseFloorSource"), 0.0);
  EXPECT_NEAR(floor, tensorscope::TensorNoiseFloor(sigma), 0.1 * tensorscope::TensorNoiseFloor(sigma));
  EXPECT_NEAR(FieldValue(out, "SearchThreshold"), 3.0 * floor, 1e-12);
  const double delta = floor; // (|grad det A| = spread(adj A) = 1 on the cylinder)
  std::vector<double> distance;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    distance.push_back(std::abs(Point(out, i).head<2>().norm() - 0.5));
  }
  const double crossed = FieldValue(out, "CrossedTetrahedra");
  const vtkIdType n = out->GetNumberOfCells(), n0 = without.Surface->GetNumberOfCells();
  std::cout << "[ measured ] noise floor " << floor << " (sigma " << sigma << "); distance / delta: median "
            << Quantile(distance, 0.5) / delta << ", 99% " << Quantile(distance, 0.99) / delta
            << ", max " << Quantile(distance, 1.0) / delta << "; " << n << " triangles ("
            << with.Seconds << " s) for " << crossed << " crossed tetrahedra, "
            << FieldValue(out, "NoiseLimitedTetrahedra") << " noise-limited, "
            << FieldValue(out, "UncertifiedTetrahedra") << " uncertified; noise features off: " << n0
            << " triangles (" << without.Seconds << " s), "
            << FieldValue(without.Surface, "UncertifiedTetrahedra") << " uncertified\n";
  EXPECT_LE(Quantile(distance, 0.5), 0.5 * delta);
  EXPECT_LE(Quantile(distance, 0.99), 2.0 * delta);
  EXPECT_LE(Quantile(distance, 1.0), 3.0 * delta);
  EXPECT_GT(crossed, 1000.0);
  EXPECT_LE(double(n), 4.0 * crossed);
  EXPECT_GT(FieldValue(out, "NoiseLimitedTetrahedra"), 0.0);
  EXPECT_EQ(FieldValue(out, "UncertifiedTetrahedra"), 0.0);
  EXPECT_EQ(FieldValue(out, "RefinementDepthUsed"), 4.0); // (the budget was not needed)
  EXPECT_TRUE(with.Warnings.empty()) << with.Warnings;
  EXPECT_LT(2 * n, n0);
  const MeshTopology t = Topology(out);
  EXPECT_EQ(t.NonManifoldEdges, 0);
  ExpectWatertightInside(out, t, -1.0, 1.0);
}

TEST(NeutralSurface, PureNoiseGivesNoSurface)
{
  // A tensor field without deviatoric signal (isotropic, T = (1 + x) I) plus
  // white noise: every tetrahedron is noise, and there is no surface; with
  // the noise features off the noise's own surface fills the volume, 32
  // triangles per tetrahedron (the size of the noise does not matter: the
  // cubic of pure noise is scale-free). Beside the cylinder's field in the
  // same data set (CylinderBesideNoise), the cylinder keeps its surface up to
  // the first cell of noise, and the noise has none.
  LinearField iso;
  iso.T0 = Diag(1, 1, 1);
  iso.Tx = Diag(1, 1, 1);
  auto source = iso.Source(17, -1.0, 1.0, 0);
  source->Update();
  auto noisy = WithTensorNoise(vtkDataSet::SafeDownCast(source->GetOutputDataObject(0)), "Tensor", 0.01);
  const Extraction with = Neutral(noisy, "Tensor");
  const Extraction without = Neutral(noisy, "Tensor", [](vtkNeutralSurface* f) {
    f->SetNoiseFloor(0.0);
    f->SetMaximumTrianglesPerTetrahedron(0);
  });
  EXPECT_EQ(with.Surface->GetNumberOfCells(), 0);
  EXPECT_GT(double(without.Surface->GetNumberOfCells()), 20.0 * FieldValue(without.Surface, "Tetrahedra"));
  EXPECT_EQ(FieldValue(with.Surface, "NoiseTetrahedra"), FieldValue(with.Surface, "Tetrahedra"));

  const Extraction half = Neutral(CylinderBesideNoise(0.01), "Tensor");
  vtkPolyData* out = half.Surface;
  ASSERT_GT(out->GetNumberOfCells(), 500);
  double largestX = -1.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    largestX = std::max(largestX, Point(out, i)[0]);
  }
  EXPECT_LE(largestX, 0.2 + 1e-9); // (nothing in the noise, which starts at x = 0.3)
  EXPECT_GE(largestX, 0.15);       // (the cylinder up to the noise's first cell)
  // Open edges on the box, or at the rim where the noise begins.
  const MeshTopology t = Topology(out);
  EXPECT_EQ(t.NonManifoldEdges, 0);
  int inner = 0;
  for (const auto& e : t.BoundaryEdges)
  {
    const Vec m = 0.5 * (Point(out, e[0]) + Point(out, e[1]));
    inner += OnBox(m, -1.0, 1.0) || m[0] > 0.1 ? 0 : 1;
  }
  EXPECT_EQ(inner, 0);
}

TEST(NeutralSurface, TriangleBudgetReducesAndWarns)
{
  // The cylinder beside a region of pure noise with the noise features off
  // (NoiseFloor 0): refinement on the noise's surface gives far more than 6
  // triangles per crossed tetrahedron, so the surface is extracted again with
  // less refinement until it fits, with a warning saying how many and what
  // was reduced; the same surface for 1 and 2 threads, still crack-free. A
  // budget of 1 also removes the adaptive subdivision; budget 0 is none.
  auto noisy = CylinderBesideNoise(0.01);
  const Extraction unlimited = Neutral(noisy, "Tensor", [](vtkNeutralSurface* f) {
    f->SetNoiseFloor(0.0);
    f->SetMaximumTrianglesPerTetrahedron(0);
  });
  std::vector<Extraction> budgeted;
  for (int threads : { 1, 2 })
  {
    EXPECT_TRUE(vtkSMPTools::SetBackend("STDThread"));
    vtkSMPTools::Initialize(threads);
    budgeted.push_back(Neutral(noisy, "Tensor", [](vtkNeutralSurface* f) { f->SetNoiseFloor(0.0); }));
  }
  vtkSMPTools::Initialize(0);
  vtkPolyData* out = budgeted[0].Surface;
  const double crossed = FieldValue(out, "CrossedTetrahedra");
  const vtkIdType n = out->GetNumberOfCells(), n0 = unlimited.Surface->GetNumberOfCells();
  std::cout << "[ measured ] noise features off: " << n0 << " triangles without a budget ("
            << unlimited.Seconds << " s), " << n << " with the default budget ("
            << budgeted[0].Seconds << " s, refinement depth "
            << FieldValue(out, "RefinementDepthUsed") << ", subdivision level "
            << FieldValue(out, "SubdivisionLevelUsed") << ") for " << crossed
            << " crossed tetrahedra\n  " << budgeted[0].Warnings << "\n";
  EXPECT_GT(double(n0), 10.0 * crossed);
  EXPECT_LE(double(n), 6.0 * crossed);
  EXPECT_EQ(FieldValue(out, "TriangleBudget"), 6.0 * crossed);
  EXPECT_LT(FieldValue(out, "RefinementDepthUsed"), 4.0);
  EXPECT_EQ(FieldValue(unlimited.Surface, "TriangleBudget"), 0.0);
  EXPECT_EQ(FieldValue(unlimited.Surface, "RefinementDepthUsed"), 4.0);
  EXPECT_TRUE(unlimited.Warnings.empty()) << unlimited.Warnings;
  const std::string& w = budgeted[0].Warnings;
  EXPECT_NE(w.find(std::to_string(n0) + " triangles exceed the budget of 6 per crossed tetrahedron"),
    std::string::npos)
    << w;
  EXPECT_NE(w.find("MaximumRefinementDepth"), std::string::npos) << w;
  EXPECT_NE(w.find(": " + std::to_string(n) + " triangles"), std::string::npos) << w;
  ASSERT_EQ(out->GetNumberOfPoints(), budgeted[1].Surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    ASSERT_EQ(Point(out, i), Point(budgeted[1].Surface, i)) << i;
  }
  EXPECT_EQ(Triangles(out), Triangles(budgeted[1].Surface));
  EXPECT_EQ(budgeted[0].Warnings.substr(budgeted[0].Warnings.find("Neutral surface")),
    budgeted[1].Warnings.substr(budgeted[1].Warnings.find("Neutral surface")));
  ExpectWatertightInside(out, Topology(out), -1.0, 1.0);

  // One triangle per crossed tetrahedron: no refinement and no adaptive
  // subdivision left (marching tetrahedra gives one or two a tetrahedron).
  const Extraction tight = Neutral(noisy, "Tensor", [](vtkNeutralSurface* f) {
    f->SetNoiseFloor(0.0);
    f->SetMaximumTrianglesPerTetrahedron(1);
  });
  EXPECT_EQ(FieldValue(tight.Surface, "RefinementDepthUsed"), 0.0);
  EXPECT_EQ(FieldValue(tight.Surface, "SubdivisionLevelUsed"), 0.0);
  EXPECT_LE(double(tight.Surface->GetNumberOfCells()), 2.0 * crossed);
  EXPECT_NE(tight.Warnings.find("still above the budget"), std::string::npos) << tight.Warnings;
  ExpectWatertightInside(tight.Surface, Topology(tight.Surface), -1.0, 1.0);
}

TEST(NeutralSurface, TriangleBudgetOnACleanCylinder)
{
  // The clean cylinder of radius 5 cells needs 4.6 triangles per crossed
  // tetrahedron for the refinement's 0.75% of a cell: the default budget of 6
  // leaves it alone; a budget of 4 limits it to refinement depth 1 (1.3% of a
  // cell on the image, 1.6% on tetrahedra), with the warning, crack-free.
  for (int type : { 0, 1 })
  {
    auto source = Cylinder().Source(21, -1.0, 1.0, type);
    source->Update();
    auto* input = vtkDataSet::SafeDownCast(source->GetOutputDataObject(0));
    const Extraction whole = Neutral(input, "Tensor");
    EXPECT_EQ(FieldValue(whole.Surface, "RefinementDepthUsed"), 4.0);
    EXPECT_EQ(whole.Warnings.find("exceed the budget"), std::string::npos) << whole.Warnings;
    const Extraction e = Neutral(input, "Tensor",
      [](vtkNeutralSurface* f) { f->SetMaximumTrianglesPerTetrahedron(4); });
    vtkPolyData* out = e.Surface;
    const double crossed = FieldValue(out, "CrossedTetrahedra");
    EXPECT_LE(double(out->GetNumberOfCells()), 4.0 * crossed);
    EXPECT_EQ(FieldValue(out, "RefinementDepthUsed"), 1.0);
    EXPECT_NE(e.Warnings.find("exceed the budget"), std::string::npos) << e.Warnings;
    const double d = MaxDistance(out, [](const Vec& x) { return std::abs(x.head<2>().norm() - 0.5); });
    EXPECT_LE(d, 0.02 * 0.1);
    ExpectWatertightInside(out, Topology(out), -1.0, 1.0);
  }
}

TEST(NeutralSurface, MissingValuesLeaveAHole)
{
  // The cylinder with the tensors missing (NaN, or Inf) in a ball around
  // (0.5, 0, 0), on the surface: the tetrahedra touching a missing point
  // take no part (field data MissingTetrahedra, exactly those), the surface
  // elsewhere is the one without missing values (every triangle of it that
  // does not touch the ball), and it is open only at the ball's rim.
  for (int type : { 0, 1 })
  {
    SCOPED_TRACE("type " + std::to_string(type));
    auto source = Cylinder().Source(21, -1.0, 1.0, type);
    source->Update();
    auto* clean = vtkDataSet::SafeDownCast(source->GetOutputDataObject(0));
    vtkSmartPointer<vtkDataSet> holed = vtk::TakeSmartPointer(clean->NewInstance());
    holed->DeepCopy(clean);
    const Vec centre(0.5, 0.0, 0.0);
    const double radius = 0.25;
    vtkDataArray* t = holed->GetPointData()->GetArray("Tensor");
    std::vector<char> missing(holed->GetNumberOfPoints(), 0);
    for (vtkIdType i = 0; i < holed->GetNumberOfPoints(); ++i)
    {
      double x[3];
      holed->GetPoint(i, x);
      if ((Vec(x[0], x[1], x[2]) - centre).norm() < radius)
      {
        t->SetComponent(i, i % 9, i % 2 ? std::numeric_limits<double>::quiet_NaN()
                                       : std::numeric_limits<double>::infinity());
        missing[i] = 1;
      }
    }
    auto options = [](vtkNeutralSurface* f) { f->SetMaximumTrianglesPerTetrahedron(0); };
    const Extraction whole = Neutral(clean, "Tensor", options);
    const Extraction part = Neutral(holed, "Tensor", options);
    vtkPolyData* out = part.Surface;
    // The expected count: tetrahedra (6 per voxel, or the grid's cells) with a missing vertex.
    vtkIdType expected = 0;
    if (auto* image = vtkImageData::SafeDownCast(holed))
    {
      int d[3];
      image->GetDimensions(d);
      for (int k = 0; k + 1 < d[2]; ++k)
        for (int j = 0; j + 1 < d[1]; ++j)
          for (int i = 0; i + 1 < d[0]; ++i)
          {
            // Kuhn tetrahedra all hold corners 0 and 7; corners 1..6 each lie in two.
            auto at = [&](int c) {
              return missing[(i + (c & 1)) + d[0] * ((j + (c >> 1 & 1)) + d[1] * (k + (c >> 2 & 1)))] != 0;
            };
            static const int perm[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 },
              { 2, 0, 1 }, { 2, 1, 0 } };
            for (const auto& p : perm)
            {
              const int c1 = 1 << p[0], c2 = c1 | (1 << p[1]);
              expected += (at(0) || at(c1) || at(c2) || at(7)) ? 1 : 0;
            }
          }
    }
    else
    {
      vtkNew<vtkIdList> ids;
      for (vtkIdType c = 0; c < holed->GetNumberOfCells(); ++c)
      {
        holed->GetCellPoints(c, ids);
        bool any = false;
        for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
        {
          any = any || missing[ids->GetId(k)];
        }
        expected += any ? 1 : 0;
      }
    }
    EXPECT_GT(expected, 100);
    EXPECT_EQ(FieldValue(out, "MissingTetrahedra"), double(expected));
    EXPECT_EQ(FieldValue(whole.Surface, "MissingTetrahedra"), 0.0);
    ASSERT_GT(out->GetNumberOfCells(), 1000);
    ASSERT_LT(out->GetNumberOfCells(), whole.Surface->GetNumberOfCells());
    // Every triangle is finite and on the cylinder, outside the ball; those of
    // the whole surface farther than a cell diagonal from the ball are all kept.
    using Key = std::array<double, 9>;
    auto keys = [](vtkPolyData* pd, const std::function<bool(const Vec&)>& use) {
      std::set<Key> k;
      for (const auto& tri : Triangles(pd))
      {
        std::array<std::array<double, 3>, 3> v;
        Vec c = Vec::Zero();
        for (int r = 0; r < 3; ++r)
        {
          const Vec x = Point(pd, tri[r]);
          c += x / 3.0;
          v[r] = { x[0], x[1], x[2] };
        }
        if (!use(c))
        {
          continue;
        }
        std::sort(v.begin(), v.end());
        k.insert({ v[0][0], v[0][1], v[0][2], v[1][0], v[1][1], v[1][2], v[2][0], v[2][1], v[2][2] });
      }
      return k;
    };
    const double far = radius + 0.1 * std::sqrt(3.0);
    auto away = [&](const Vec& c) { return (c - centre).norm() > far; };
    const std::set<Key> kept = keys(out, [](const Vec&) { return true; });
    int lost = 0;
    for (const Key& k : keys(whole.Surface, away))
    {
      lost += kept.count(k) ? 0 : 1;
    }
    EXPECT_EQ(lost, 0);
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      const Vec x = Point(out, i);
      ASSERT_TRUE(x.allFinite());
      EXPECT_GE((x - centre).norm(), radius - 1e-9);
    }
    // Open edges: on the box, or at the hole's rim (within a cell diagonal).
    const MeshTopology topo = Topology(out);
    EXPECT_EQ(topo.NonManifoldEdges, 0);
    int inner = 0;
    for (const auto& e : topo.BoundaryEdges)
    {
      const Vec m = 0.5 * (Point(out, e[0]) + Point(out, e[1]));
      inner += OnBox(m, -1.0, 1.0) || (m - centre).norm() < far ? 0 : 1;
    }
    EXPECT_EQ(inner, 0);
  }
}

TEST(NeutralSurface, NoisySullivanVortexDoesNotBlowUp)
{
  // The blow-up at a moderate size: the Sullivan vortex (40^3
  // points) with white noise of 1% of the largest speed in each velocity
  // component, its rate of strain, the neutral surface. With the noise
  // features off (NoiseFloor 0, no budget) refinement and subdivision run on
  // the noise (measured: 2.5 M triangles, 86 K uncertified tetrahedra, 3.7 s);
  // with the defaults (the noise floor vtkRateOfStrainTensor estimates from
  // the velocity; the weak outer flow is below three noise floors) the
  // surface has at most 4 triangles per crossed tetrahedron and a fraction of
  // the triangles (10.5 K, 0.07 s).
  vtkNew<vtkSullivanVortexSource> vortex;
  vortex->SetDimensions(40, 40, 40);
  vortex->SetOutputPrecision(vtkAnalyticFlowSource::DOUBLE_PRECISION);
  vortex->Update();
  vtkSmartPointer<vtkImageData> noisy = vtkSmartPointer<vtkImageData>::New();
  noisy->DeepCopy(vortex->GetOutput());
  vtkDataArray* v = noisy->GetPointData()->GetArray("Velocity");
  double speed = 0.0;
  for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i)
  {
    speed = std::max(speed, Vec(v->GetTuple3(i)).norm());
  }
  const double sigma = 0.01 * speed;
  for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i)
  {
    double x[3], u[3];
    noisy->GetPoint(i, x);
    v->GetTuple(i, u);
    const std::uint64_t key = tensorscope::noise::PositionKey(x);
    for (int c = 0; c < 3; ++c)
    {
      u[c] += sigma * tensorscope::noise::HashedNormal(key, c);
    }
    v->SetTuple(i, u);
  }
  vtkNew<vtkRateOfStrainTensor> strain;
  strain->SetInputData(noisy);
  strain->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  strain->Update();
  vtkDataSet* input = strain->GetOutput();
  const Extraction before = Neutral(input, "RateOfStrain", [](vtkNeutralSurface* f) {
    f->SetNoiseFloor(0.0);
    f->SetMaximumTrianglesPerTetrahedron(0);
  });
  const Extraction after = Neutral(input, "RateOfStrain");
  vtkPolyData* out = after.Surface;
  const double crossed = FieldValue(out, "CrossedTetrahedra");
  const vtkIdType n = out->GetNumberOfCells(), n0 = before.Surface->GetNumberOfCells();
  std::cout << "[ measured ] Sullivan 40^3, velocity noise 1% of " << speed << ": noise features off "
            << n0 << " triangles, " << FieldValue(before.Surface, "UncertifiedTetrahedra")
            << " uncertified, " << before.Seconds << " s; defaults " << n << " triangles for "
            << crossed << " crossed tetrahedra (noise floor " << FieldValue(out, "NoiseFloor")
            << ", " << FieldValue(out, "NoiseTetrahedra") << " noise, "
            << FieldValue(out, "NoiseLimitedTetrahedra") << " noise-limited, "
            << FieldValue(out, "UncertifiedTetrahedra") << " uncertified, refinement depth "
            << FieldValue(out, "RefinementDepthUsed") << "), " << after.Seconds << " s\n";
  EXPECT_GT(FieldValue(out, "NoiseFloor"), 0.0);
  EXPECT_GT(n, 1000);
  EXPECT_LE(double(n), 4.0 * crossed);
  EXPECT_LT(3 * n, n0);
  EXPECT_LT(FieldValue(out, "UncertifiedTetrahedra"), 0.5 * FieldValue(before.Surface, "UncertifiedTetrahedra"));
  const MeshTopology t = Topology(out);
  EXPECT_EQ(t.NonManifoldEdges, 0);
}

namespace
{
/// The traceless surface of @p input (tensor array "Tensor") with @p setup applied.
Extraction Traceless(vtkDataSet* input, const std::function<void(vtkTracelessSurface*)>& setup = nullptr)
{
  vtkNew<vtkTracelessSurface> traceless;
  WarningObserver warnings;
  warnings.Watch(traceless);
  traceless->SetInputData(input);
  traceless->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Tensor");
  if (setup)
  {
    setup(traceless);
  }
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(tstest::UpdateAndReport(traceless), 1);
  Extraction e;
  e.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  e.Surface = vtkSmartPointer<vtkPolyData>::New();
  e.Surface->ShallowCopy(traceless->GetOutput());
  e.Warnings = warnings.Messages;
  return e;
}

/// The compressible linear field of PlaneOnImageAndTetrahedra (trace 0.3 +
/// 0.5 x - 0.3 y + 0.3 z, traceless on a plane) for x < 0.25, and beyond it
/// a traceless (deviatoric) one: no trace signal, only the noise's.
LinearField CompressibleField()
{
  LinearField f;
  f.T0 = Diag(0.4, 0.1, -0.2);
  f.Tx = Diag(0.5, 0.2, -0.2);
  f.Ty = { 0, 0.3, 0, 0.3, -0.3, 0, 0, 0, 0 };
  f.Tz = Diag(0.2, 0.2, -0.1);
  return f;
}
} // namespace

TEST(TracelessSurface, NoisyFieldKeepsThePlaneAndDropsThePureNoise)
{
  // 17^3 points on [-1, 1] (cell 0.125): the compressible linear field's
  // deviator, and its trace t(x) = 0.3 + 0.5 x - 0.3 y + 0.3 z times a
  // weight w(x) that is 1 for x < -0.75 and falls smoothly (smoothstep) to 0
  // at x = 0.25: beyond it no trace signal at all, only the noise's (white
  // noise of sigma = 0.005 in each independent component everywhere: trace
  // noise sqrt(3) sigma, noise floor 0.674 of that). The zero set of t w is
  // the plane t = 0 where w > 0. With the trace noise floor estimated: the
  // floor within 10%; the plane kept whole where the signal is full
  // (x < -0.5), each kept point within a few noise displacements
  // (trace noise / |grad(t w)|) of it, and nothing of the noise's zero set
  // beyond x = 0.25 + a cell; with MinimumSignalToNoise 0 the noise's zero
  // set fills that region.
  const Vec g(0.5, -0.3, 0.3);
  const LinearField f = CompressibleField();
  auto weight = [](double x) {
    const double u = std::clamp(0.25 - x, 0.0, 1.0);
    return u * u * (3.0 - 2.0 * u);
  };
  for (int type : { 0, 1 })
  {
    SCOPED_TRACE("type " + std::to_string(type));
    auto source = f.Source(17, -1.0, 1.0, type);
    source->Update();
    vtkSmartPointer<vtkDataSet> field = vtk::TakeSmartPointer(
      vtkDataSet::SafeDownCast(source->GetOutputDataObject(0))->NewInstance());
    field->DeepCopy(source->GetOutputDataObject(0));
    vtkDataArray* t = field->GetPointData()->GetArray("Tensor");
    for (vtkIdType i = 0; i < field->GetNumberOfPoints(); ++i)
    {
      double x[3];
      field->GetPoint(i, x);
      const Mat m = f.At(Vec(x[0], x[1], x[2]));
      const double iso = weight(x[0]) * m.trace() / 3.0;
      Mat scaled = m - m.trace() / 3.0 * Mat::Identity() + iso * Mat::Identity();
      double v[9];
      for (int c = 0; c < 9; ++c)
      {
        v[c] = scaled(c / 3, c % 3);
      }
      t->SetTuple(i, v);
    }
    const double sigma = 0.005;
    auto noisy = WithTensorNoise(field, "Tensor", sigma);
    // (the same surface on 1 and 2 threads: bit for bit on the image; on
    // tetrahedra vtkContour3DLinearGrid's threaded merge orders and rounds
    // the points differently from run to run, see vtkTracelessSurface.h)
    std::vector<Extraction> threaded;
    for (int threads : { 1, 2 })
    {
      EXPECT_TRUE(vtkSMPTools::SetBackend("STDThread"));
      vtkSMPTools::Initialize(threads);
      threaded.push_back(Traceless(noisy));
    }
    vtkSMPTools::Initialize(0);
    ASSERT_EQ(threaded[0].Surface->GetNumberOfPoints(), threaded[1].Surface->GetNumberOfPoints());
    ASSERT_EQ(threaded[0].Surface->GetNumberOfCells(), threaded[1].Surface->GetNumberOfCells());
    for (vtkIdType i = 0; type == 0 && i < threaded[0].Surface->GetNumberOfPoints(); ++i)
    {
      ASSERT_EQ(Point(threaded[0].Surface, i), Point(threaded[1].Surface, i)) << i;
    }
    if (type == 0)
    {
      EXPECT_EQ(Triangles(threaded[0].Surface), Triangles(threaded[1].Surface));
    }
    const Extraction& kept = threaded[1];
    const Extraction all = Traceless(noisy, [](vtkTracelessSurface* s) { s->SetMinimumSignalToNoise(0.0); });
    vtkPolyData* out = kept.Surface;
    const double floor = FieldValue(out, "TraceNoiseFloor");
    const double expectedFloor = tensorscope::noise::NormalMedianAbsoluteDeviation * std::sqrt(3.0) * sigma;
    EXPECT_NEAR(floor, expectedFloor, 0.1 * expectedFloor);
    EXPECT_EQ(FieldValue(out, "NoiseFloorSource"), 0.0);
    EXPECT_NEAR(FieldValue(out, "SearchThreshold"), 3.0 * floor, 1e-15);
    int inNoise = 0, inNoiseAll = 0;
    double worst = 0.0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      const Vec x = Point(out, i);
      inNoise += x[0] > 0.25 + 0.125 ? 1 : 0;
      // The plane's displacement by the noise there: trace noise (its
      // standard deviation) over |grad (t w)| = w |g| on the plane.
      const double displacement = std::sqrt(3.0) * sigma / (weight(x[0]) * g.norm());
      worst = std::max(worst, std::abs(g.dot(x) + 0.3) / g.norm() / displacement);
    }
    for (vtkIdType i = 0; i < all.Surface->GetNumberOfPoints(); ++i)
    {
      inNoiseAll += Point(all.Surface, i)[0] > 0.25 + 0.125 ? 1 : 0;
    }
    auto area = [](vtkPolyData* pd, const std::function<bool(const Vec&)>& where) {
      double a = 0.0;
      for (const auto& tri : Triangles(pd))
      {
        const Vec p0 = Point(pd, tri[0]), p1 = Point(pd, tri[1]), p2 = Point(pd, tri[2]);
        if (where((p0 + p1 + p2) / 3.0))
        {
          a += 0.5 * (p1 - p0).cross(p2 - p0).norm();
        }
      }
      return a;
    };
    auto full = [](const Vec& c) { return c[0] < -0.5; };
    const double keptArea = area(out, full), allArea = area(all.Surface, full);
    std::cout << "[ measured ] type " << type << ": trace noise floor " << floor << " (expected "
              << expectedFloor << "); " << out->GetNumberOfCells() << " triangles kept, "
              << FieldValue(out, "InsignificantTriangles") << " dropped (" << kept.Seconds
              << " s); worst distance " << worst << " noise displacements; " << inNoiseAll
              << " points beyond x = 0.375 with MinimumSignalToNoise 0, " << inNoise
              << " kept; plane area for x < -0.5 " << keptArea << " of " << allArea << "\n";
    EXPECT_EQ(inNoise, 0);
    EXPECT_GT(inNoiseAll, 500);
    EXPECT_LE(worst, 5.0);
    EXPECT_NEAR(keptArea, allArea, 1e-6 * allArea); // (float points on tetrahedra)
    EXPECT_GT(keptArea, 0.5);
    EXPECT_GT(FieldValue(out, "InsignificantTriangles"), 1000.0);
    EXPECT_EQ(FieldValue(all.Surface, "InsignificantTriangles"), 0.0);
  }
}

TEST(TracelessSurface, MissingValuesAreLeftOut)
{
  // The plane of the compressible linear field (no noise) with the tensors
  // missing in a ball on it: the cells touching a missing point give nothing
  // (MissingCells, exactly those), the rest of the plane is the one without
  // missing values, and every output value is finite.
  const Vec g(0.5, -0.3, 0.3);
  const LinearField f = CompressibleField();
  const Vec centre = -0.3 / g.squaredNorm() * g; // (on the plane)
  const double radius = 0.3;
  for (int type : { 0, 1 })
  {
    SCOPED_TRACE("type " + std::to_string(type));
    auto source = f.Source(17, -1.0, 1.0, type);
    source->Update();
    auto* clean = vtkDataSet::SafeDownCast(source->GetOutputDataObject(0));
    vtkSmartPointer<vtkDataSet> holed = vtk::TakeSmartPointer(clean->NewInstance());
    holed->DeepCopy(clean);
    vtkDataArray* t = holed->GetPointData()->GetArray("Tensor");
    std::vector<char> missing(holed->GetNumberOfPoints(), 0);
    for (vtkIdType i = 0; i < holed->GetNumberOfPoints(); ++i)
    {
      double x[3];
      holed->GetPoint(i, x);
      if ((Vec(x[0], x[1], x[2]) - centre).norm() < radius)
      {
        t->SetComponent(i, 4, i % 2 ? std::numeric_limits<double>::quiet_NaN()
                                   : -std::numeric_limits<double>::infinity());
        missing[i] = 1;
      }
    }
    vtkIdType expected = 0;
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < holed->GetNumberOfCells(); ++c)
    {
      holed->GetCellPoints(c, ids);
      bool any = false;
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        any = any || missing[ids->GetId(k)];
      }
      expected += any ? 1 : 0;
    }
    const Extraction whole = Traceless(clean);
    const Extraction part = Traceless(holed);
    vtkPolyData* out = part.Surface;
    EXPECT_GT(expected, 20);
    EXPECT_EQ(FieldValue(out, "MissingCells"), double(expected));
    EXPECT_EQ(FieldValue(whole.Surface, "MissingCells"), 0.0);
    ASSERT_GT(out->GetNumberOfCells(), 100);
    EXPECT_LT(out->GetNumberOfCells(), whole.Surface->GetNumberOfCells());
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      const Vec x = Point(out, i);
      ASSERT_TRUE(x.allFinite());
      EXPECT_GE((x - centre).norm(), radius - 1e-9);
      EXPECT_LE(std::abs(g.dot(x) + 0.3), 1e-6);
      for (const char* array : { "Mode", "Trace", "Magnitude", "Determinant", "DeviatorMagnitude" })
      {
        ASSERT_TRUE(std::isfinite(out->GetPointData()->GetArray(array)->GetTuple1(i))) << array;
      }
    }
    // Away from the ball (beyond a cell diagonal) the same triangles.
    auto count = [&](vtkPolyData* pd) {
      int c = 0;
      for (const auto& tri : Triangles(pd))
      {
        const Vec m = (Point(pd, tri[0]) + Point(pd, tri[1]) + Point(pd, tri[2])) / 3.0;
        c += (m - centre).norm() > radius + 0.125 * std::sqrt(3.0) ? 1 : 0;
      }
      return c;
    };
    EXPECT_EQ(count(out), count(whole.Surface));
  }
}
