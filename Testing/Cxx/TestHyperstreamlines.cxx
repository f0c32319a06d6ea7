// vtkHyperstreamlines and vtkHyperstreamlineTubes (issue #6): lines on a
// sampled circular eigenvector field, closed orbits and limit cycles, the
// stop at the degenerate axis of the linear field, threads, evenly spaced
// seeding, tetrahedral meshes, composite input, tubes and every kind of bad
// input.
#include "tsTestUtilities.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDelaunay3D.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkHyperstreamlineTubes.h"
#include "vtkHyperstreamlines.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkLinearTensorFieldSource.h"
#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRateOfStrainTensor.h"
#include "vtkSMPTools.h"
#include "vtkTornadoSource.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace
{
/// T = v v^T + c e_z e_z^T, v = (-y, x, 0): circular major eigenvector lines.
void CircularTensor(const double p[3], double t[9], double c = 0.25)
{
  const double v[3] = { -p[1], p[0], 0.0 };
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      t[3 * i + j] = v[i] * v[j];
    }
  }
  t[8] += c;
}

vtkSmartPointer<vtkDoubleArray> TensorArray(vtkDataSet* ds, const char* name)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(9);
  a->SetNumberOfTuples(ds->GetNumberOfPoints());
  for (vtkIdType i = 0; i < ds->GetNumberOfPoints(); ++i)
  {
    double p[3], t[9];
    ds->GetPoint(i, p);
    CircularTensor(p, t);
    a->SetTuple(i, t);
  }
  return a;
}

/// [-2, 2]^2 x [-0.2, 0.2] with spacing 0.05 and the circular field.
vtkSmartPointer<vtkImageData> CircularImage(double spacing = 0.05)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  const int n = static_cast<int>(std::lround(4.0 / spacing)) + 1;
  image->SetDimensions(n, n, 9);
  image->SetOrigin(-2.0, -2.0, -0.2);
  image->SetSpacing(spacing, spacing, 0.05);
  image->GetPointData()->SetTensors(TensorArray(image, "T"));
  return image;
}

vtkSmartPointer<vtkPolyData> Seeds(std::initializer_list<std::array<double, 3>> points)
{
  auto seeds = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> p;
  for (const auto& x : points)
  {
    p->InsertNextPoint(x.data());
  }
  seeds->SetPoints(p);
  return seeds;
}

/// A ball of radius 1 filled with tetrahedra (Delaunay of shells of points),
/// with the circular field.
vtkSmartPointer<vtkUnstructuredGrid> Ball(int shells = 6)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkMinimalStandardRandomSequence> random; // jitter: no cospherical sets inside
  random->SetSeed(3);
  points->InsertNextPoint(0, 0, 0);
  for (int s = 1; s <= shells; ++s)
  {
    const int rings = 3 * s + 2;
    for (int i = 0; i <= rings; ++i)
    {
      const double theta = vtkMath::Pi() * i / rings;
      const int around = std::max(1, static_cast<int>(std::lround(2 * rings * std::sin(theta))));
      for (int j = 0; j < around; ++j)
      {
        const double phi = 2 * vtkMath::Pi() * (j + 0.5 * (i % 2)) / around;
        const double r = s == shells ? 1.0 : (s + random->GetRangeValue(-0.25, 0.25)) / shells;
        random->Next();
        points->InsertNextPoint(r * std::sin(theta) * std::cos(phi),
          r * std::sin(theta) * std::sin(phi), r * std::cos(theta));
      }
    }
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkDelaunay3D> delaunay;
  delaunay->SetInputData(cloud);
  delaunay->Update();
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->ShallowCopy(delaunay->GetOutput());
  grid->GetPointData()->SetTensors(TensorArray(grid, "T"));
  return grid;
}

vtkSmartPointer<vtkPolyData> Trace(vtkDataObject* input, vtkDataSet* seeds,
  const std::function<void(vtkHyperstreamlines*)>& configure = {})
{
  vtkNew<vtkHyperstreamlines> filter;
  filter->SetInputData(input);
  if (seeds)
  {
    filter->SetSourceData(seeds);
    filter->SetSeedingModeToSource();
  }
  if (configure)
  {
    configure(filter);
  }
  EXPECT_EQ(tstest::UpdateAndReport(filter), 1);
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(filter->GetOutput());
  return out;
}

void ExpectNoTangentReversal(vtkPolyData* lines)
{
  vtkDataArray* tangent = lines->GetPointData()->GetArray("Tangent");
  ASSERT_NE(tangent, nullptr);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    lines->GetCellPoints(c, ids);
    for (vtkIdType k = 1; k < ids->GetNumberOfIds(); ++k)
    {
      double a[3], b[3], p[3], q[3];
      tangent->GetTuple(ids->GetId(k - 1), a);
      tangent->GetTuple(ids->GetId(k), b);
      lines->GetPoint(ids->GetId(k - 1), p);
      lines->GetPoint(ids->GetId(k), q);
      const double chord[3] = { q[0] - p[0], q[1] - p[1], q[2] - p[2] };
      ASSERT_GT(vtkMath::Dot(a, b), 0.0) << "line " << c << " point " << k;
      ASSERT_GT(vtkMath::Dot(chord, b), 0.0) << "line " << c << " point " << k;
    }
  }
}
} // namespace

TEST(Hyperstreamlines, CircularFieldOnAnImage)
{
  const double h = 0.05;
  auto image = CircularImage(h);
  auto seeds = Seeds({ { { 1.0, 0.0, 0.0 } }, { { 0.0, -1.5, 0.1 } }, { { -0.6, 0.0, -0.05 } } });
  const double radii[3] = { 1.0, 1.5, 0.6 };
  auto lines = Trace(image, seeds, [&](vtkHyperstreamlines* f) {
    f->SetIntegrationDirection(vtkHyperstreamlines::FORWARD);
    f->SetTolerance(1e-7);
    f->SetMaximumNumberOfSteps(100000);
    f->SetMaximumLength(0.0);
  });
  ASSERT_EQ(lines->GetNumberOfCells(), 3);
  // MaximumLength unset: full revolutions bounded by a length per line.
  for (int which = 0; which < 3; ++which)
  {
    auto one = Trace(image, Seeds({ { { seeds->GetPoint(which)[0], seeds->GetPoint(which)[1],
                                    seeds->GetPoint(which)[2] } } }),
      [&](vtkHyperstreamlines* f) {
        f->SetIntegrationDirection(vtkHyperstreamlines::FORWARD);
        f->SetTolerance(1e-7);
        f->SetMaximumLength(2.0 * vtkMath::Pi() * radii[which]);
        f->SetDetectClosedOrbits(false); // the integration over exactly one turn
      });
    ASSERT_EQ(one->GetNumberOfCells(), 1);
    double worst = 0.0;
    for (vtkIdType i = 0; i < one->GetNumberOfPoints(); ++i)
    {
      const double* p = one->GetPoint(i);
      worst = std::max(worst, std::abs(std::hypot(p[0], p[1]) - radii[which]));
    }
    EXPECT_LE(worst, 1e-3 * h) << "radius " << radii[which];
    std::cout << "radius " << radii[which] << ": largest deviation " << worst / h
              << " cell sizes over " << one->GetNumberOfPoints() << " points\n";
    double a[3], b[3];
    one->GetPoint(0, a);
    one->GetPoint(one->GetNumberOfPoints() - 1, b);
    EXPECT_LE(std::hypot(a[0] - b[0], a[1] - b[1]), 1e-3 * h);
    EXPECT_EQ(one->GetCellData()->GetArray("StopReasonForward")->GetComponent(0, 0),
      vtkHyperstreamlines::MAXIMUM_LENGTH);
    EXPECT_NEAR(one->GetCellData()->GetArray("Length")->GetComponent(0, 0),
      2.0 * vtkMath::Pi() * radii[which], 1e-9);
    ExpectNoTangentReversal(one);
  }
  ExpectNoTangentReversal(lines);
  // Arrays of the output.
  for (const char* name : { "Eigenvalues", "Tangent", "TransverseEigenvector1",
         "TransverseEigenvector2", "TransverseEigenvalues", "ArcLength" })
  {
    EXPECT_NE(lines->GetPointData()->GetArray(name), nullptr) << name;
  }
  for (const char* name : { "SeedId", "EigenvectorField", "StopReasonBackward",
         "StopReasonForward", "Closed", "Length" })
  {
    EXPECT_NE(lines->GetCellData()->GetArray(name), nullptr) << name;
  }
  // Eigenvalues along the line: r^2, c, 0; frame orthonormal and right-handed.
  vtkDataArray* values = lines->GetPointData()->GetArray("Eigenvalues");
  vtkDataArray* t = lines->GetPointData()->GetArray("Tangent");
  vtkDataArray* e1 = lines->GetPointData()->GetArray("TransverseEigenvector1");
  vtkDataArray* e2 = lines->GetPointData()->GetArray("TransverseEigenvector2");
  for (vtkIdType i = 0; i < lines->GetNumberOfPoints(); i += 7)
  {
    const double* p = lines->GetPoint(i);
    const double r2 = p[0] * p[0] + p[1] * p[1];
    EXPECT_NEAR(values->GetComponent(i, 0), r2, 2e-3);
    EXPECT_NEAR(values->GetComponent(i, 1), 0.25, 1e-9);
    double a[3], b[3], c[3], cross[3];
    t->GetTuple(i, a);
    e1->GetTuple(i, b);
    e2->GetTuple(i, c);
    vtkMath::Cross(a, b, cross);
    EXPECT_NEAR(vtkMath::Dot(cross, c), 1.0, 1e-9);
    EXPECT_NEAR(std::abs(b[2]), 1.0, 1e-9); // medium: the axis
  }
}

namespace
{
/// The point ids of line @p c.
std::vector<vtkIdType> LineIds(vtkPolyData* lines, vtkIdType c)
{
  vtkNew<vtkIdList> ids;
  lines->GetCellPoints(c, ids);
  return std::vector<vtkIdType>(ids->begin(), ids->end());
}

double CellValue(vtkPolyData* lines, const char* name, vtkIdType c)
{
  vtkDataArray* a = lines->GetCellData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a ? a->GetComponent(c, 0) : -1.0;
}

/// [-2, 2]^2 x [-0.2, 0.2], spacing 0.05, T = d d^T / |d|^2 + 0.1 I with
/// d = e_theta + kappa (1 - r) e_r: lines spiralling onto the circle r = 1.
vtkSmartPointer<vtkImageData> SpiralImage(double kappa)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(81, 81, 9);
  image->SetOrigin(-2.0, -2.0, -0.2);
  image->SetSpacing(0.05, 0.05, 0.05);
  vtkNew<vtkDoubleArray> t;
  t->SetName("T");
  t->SetNumberOfComponents(9);
  t->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double p[3];
    image->GetPoint(i, p);
    const double r = std::hypot(p[0], p[1]);
    const double er[2] = { r > 0 ? p[0] / r : 1.0, r > 0 ? p[1] / r : 0.0 };
    double d[3] = { -er[1] + kappa * (1.0 - r) * er[0], er[0] + kappa * (1.0 - r) * er[1], 0.0 };
    vtkMath::Normalize(d);
    double c[9];
    for (int a = 0; a < 3; ++a)
    {
      for (int b = 0; b < 3; ++b)
      {
        c[3 * a + b] = d[a] * d[b] + (a == b ? 0.1 : 0.0);
      }
    }
    t->SetTuple(i, c);
  }
  image->GetPointData()->SetTensors(t);
  return image;
}
} // namespace

// Closed orbits (the major lines of the circular field, radius > 0.5): one
// turn, both stop reasons CLOSED_ORBIT, Closed 1, the polyline ends on its
// first point, the length of the circle; a straight axial line (radius <
// 0.5, where the major eigenvector is e_z) is unchanged; the same for one
// and two threads; without detection the circles wind on.
TEST(Hyperstreamlines, ClosedOrbitsOnAnImage)
{
  const double h = 0.05;
  auto image = CircularImage(h);
  const double radii[4] = { 0.8, 1.2, 1.7, 0.3 };
  auto seeds = Seeds({ { { 0.8, 0.0, 0.0 } }, { { 0.0, 1.2, 0.1 } },
    { { -1.7 * std::cos(0.3), -1.7 * std::sin(0.3), -0.05 } }, { { 0.3, 0.0, 0.0 } } });
  auto lines = Trace(image, seeds);
  ASSERT_EQ(lines->GetNumberOfCells(), 4);
  EXPECT_DOUBLE_EQ(
    lines->GetFieldData()->GetArray("ClosedOrbitTolerance")->GetComponent(0, 0), 0.1 * h);
  for (vtkIdType c = 0; c < 3; ++c)
  {
    const std::vector<vtkIdType> ids = LineIds(lines, c);
    ASSERT_GT(ids.size(), 20u);
    EXPECT_EQ(CellValue(lines, "StopReasonBackward", c), vtkHyperstreamlines::CLOSED_ORBIT);
    EXPECT_EQ(CellValue(lines, "StopReasonForward", c), vtkHyperstreamlines::CLOSED_ORBIT);
    EXPECT_EQ(CellValue(lines, "Closed", c), 1);
    EXPECT_EQ(ids.front(), ids.back()) << "line " << c << " is not closed";
    // the other ids are distinct points
    std::vector<vtkIdType> sorted(ids.begin(), ids.end() - 1);
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::unique(sorted.begin(), sorted.end()), sorted.end());
    const double circle = 2.0 * vtkMath::Pi() * radii[c];
    EXPECT_NEAR(CellValue(lines, "Length", c), circle, 0.01 * circle);
    double polyline = 0.0, worst = 0.0;
    for (std::size_t k = 1; k < ids.size(); ++k)
    {
      double a[3], b[3];
      lines->GetPoint(ids[k - 1], a);
      lines->GetPoint(ids[k], b);
      polyline += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      worst = std::max(worst, std::abs(std::hypot(b[0], b[1]) - radii[c]));
    }
    EXPECT_NEAR(polyline, circle, 0.01 * circle);
    EXPECT_LE(worst, 0.01 * h);
    // It starts and ends on the seed, arc length 0; the rest runs to -Length
    // (traced backward, the first direction).
    double first[3];
    lines->GetPoint(ids.front(), first);
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_EQ(first[a], seeds->GetPoint(c)[a]);
    }
    vtkDataArray* arc = lines->GetPointData()->GetArray("ArcLength");
    EXPECT_EQ(arc->GetComponent(ids.front(), 0), 0.0);
    EXPECT_NEAR(arc->GetComponent(ids[1], 0), -CellValue(lines, "Length", c), 1.5 * h);
    EXPECT_LT(arc->GetComponent(ids[ids.size() - 2], 0), 0.0);
    std::cout << "radius " << radii[c] << ": closed, " << ids.size() - 1 << " points, length error "
              << (CellValue(lines, "Length", c) - circle) / circle << "\n";
  }
  // The axial line: out of the domain both ways, not closed.
  const std::vector<vtkIdType> axial = LineIds(lines, 3);
  EXPECT_EQ(CellValue(lines, "StopReasonBackward", 3), vtkHyperstreamlines::OUT_OF_DOMAIN);
  EXPECT_EQ(CellValue(lines, "StopReasonForward", 3), vtkHyperstreamlines::OUT_OF_DOMAIN);
  EXPECT_EQ(CellValue(lines, "Closed", 3), 0);
  EXPECT_NE(axial.front(), axial.back());
  ExpectNoTangentReversal(lines);

  // Forward only: the orbit traced forward, ArcLength from 0 to Length.
  auto forward = Trace(image, Seeds({ { { 0.0, 1.2, 0.1 } } }),
    [](vtkHyperstreamlines* f) { f->SetIntegrationDirection(vtkHyperstreamlines::FORWARD); });
  ASSERT_EQ(forward->GetNumberOfCells(), 1);
  {
    const std::vector<vtkIdType> ids = LineIds(forward, 0);
    vtkDataArray* arc = forward->GetPointData()->GetArray("ArcLength");
    EXPECT_EQ(CellValue(forward, "StopReasonForward", 0), vtkHyperstreamlines::CLOSED_ORBIT);
    EXPECT_EQ(CellValue(forward, "StopReasonBackward", 0), vtkHyperstreamlines::NOT_INTEGRATED);
    EXPECT_EQ(CellValue(forward, "Closed", 0), 1);
    ASSERT_GT(ids.size(), 3u);
    EXPECT_EQ(ids.front(), ids.back());
    EXPECT_EQ(arc->GetComponent(ids.front(), 0), 0.0);
    EXPECT_GT(arc->GetComponent(ids[1], 0), 0.0);
    EXPECT_NEAR(arc->GetComponent(ids[ids.size() - 2], 0), CellValue(forward, "Length", 0), 1.5 * h);
    EXPECT_EQ(forward->GetNumberOfPoints(), vtkIdType(ids.size()) - 1);
  }

  // Without detection: MaximumNumberOfSteps, many turns, not closed.
  auto open = Trace(image, seeds, [](vtkHyperstreamlines* f) {
    f->SetDetectClosedOrbits(false);
    f->SetMaximumNumberOfSteps(3000);
  });
  ASSERT_EQ(open->GetNumberOfCells(), 4);
  EXPECT_EQ(open->GetFieldData()->GetArray("ClosedOrbitTolerance")->GetComponent(0, 0), 0.0);
  for (vtkIdType c = 0; c < 3; ++c)
  {
    EXPECT_EQ(CellValue(open, "StopReasonForward", c), vtkHyperstreamlines::MAXIMUM_STEPS);
    EXPECT_EQ(CellValue(open, "Closed", c), 0);
    const double turns = CellValue(open, "Length", c) / (2.0 * vtkMath::Pi() * radii[c]);
    EXPECT_GT(turns, 5.0);
    std::cout << "radius " << radii[c] << " without detection: " << turns << " turns\n";
  }

  // Many seeds on circles: the same output for one and two threads.
  vtkNew<vtkPoints> ring;
  for (int i = 0; i < 60; ++i)
  {
    const double r = 0.6 + 0.021 * i, a = 0.37 * i;
    ring->InsertNextPoint(r * std::cos(a), r * std::sin(a), -0.15 + 0.005 * i);
  }
  vtkNew<vtkPolyData> many;
  many->SetPoints(ring);
  const std::string backend = vtkSMPTools::GetBackend() ? vtkSMPTools::GetBackend() : "";
  vtkSMPTools::SetBackend("STDThread");
  vtkSmartPointer<vtkPolyData> results[2];
  for (int threads : { 1, 2 })
  {
    vtkSMPTools::Initialize(threads);
    results[threads - 1] = Trace(image, many);
  }
  vtkSMPTools::Initialize(0);
  if (!backend.empty())
  {
    vtkSMPTools::SetBackend(backend.c_str());
  }
  ASSERT_EQ(results[0]->GetNumberOfCells(), 60);
  ASSERT_EQ(results[0]->GetNumberOfPoints(), results[1]->GetNumberOfPoints());
  for (vtkIdType i = 0; i < results[0]->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    results[0]->GetPoint(i, p);
    results[1]->GetPoint(i, q);
    ASSERT_TRUE(p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) << "point " << i;
  }
  for (vtkIdType c = 0; c < 60; ++c)
  {
    EXPECT_EQ(LineIds(results[0], c), LineIds(results[1], c));
    EXPECT_EQ(CellValue(results[0], "Closed", c), 1) << "seed " << c;
  }

  // Tubes around closed lines.
  vtkNew<vtkHyperstreamlineTubes> tubes;
  tubes->SetInputData(lines);
  tubes->SetRadius(0.02);
  ASSERT_EQ(tstest::UpdateAndReport(tubes), 1);
  EXPECT_GT(tubes->GetOutput()->GetNumberOfPolys(), 0);
}

// A spiral onto the circle r = 1: the converging direction stops with
// LIMIT_CYCLE near the circle, the line is not closed; the other direction
// spirals out of the image.
TEST(Hyperstreamlines, LimitCycleOnAnImage)
{
  auto image = SpiralImage(0.5);
  auto lines = Trace(image, Seeds({ { { 1.3, 0.0, 0.0 } } }));
  ASSERT_EQ(lines->GetNumberOfCells(), 1);
  const double back = CellValue(lines, "StopReasonBackward", 0);
  const double fwd = CellValue(lines, "StopReasonForward", 0);
  const bool forwardIn = fwd == vtkHyperstreamlines::LIMIT_CYCLE;
  EXPECT_EQ(forwardIn ? fwd : back, vtkHyperstreamlines::LIMIT_CYCLE);
  EXPECT_EQ(forwardIn ? back : fwd, vtkHyperstreamlines::OUT_OF_DOMAIN);
  EXPECT_EQ(CellValue(lines, "Closed", 0), 0);
  const std::vector<vtkIdType> ids = LineIds(lines, 0);
  EXPECT_NE(ids.front(), ids.back());
  double end[3];
  lines->GetPoint(forwardIn ? ids.back() : ids.front(), end);
  EXPECT_NEAR(std::hypot(end[0], end[1]), 1.0, 0.02);
  ExpectNoTangentReversal(lines);
}

// Evenly spaced seeding on the circular field: the loops close too (reason
// CLOSED_ORBIT, Closed 1, polylines ending on their first point), with tau at
// most a tenth of the test distance, and lines still keep their distance.
TEST(Hyperstreamlines, EvenlySpacedClosedOrbits)
{
  auto image = CircularImage(0.05);
  const double d = 0.3;
  auto lines = Trace(image, nullptr, [&](vtkHyperstreamlines* f) {
    f->SetSeedingModeToEvenlySpaced();
    f->SetSeparationDistance(d);
    f->SetClosedOrbitTolerance(1.0); // 0.05 world units: capped at 0.1 d_test = 0.015
  });
  ASSERT_GT(lines->GetNumberOfCells(), 5);
  const double tau = lines->GetFieldData()->GetArray("ClosedOrbitTolerance")->GetComponent(0, 0);
  EXPECT_DOUBLE_EQ(tau, 0.1 * 0.5 * d);
  int closed = 0;
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    const std::vector<vtkIdType> ids = LineIds(lines, c);
    const bool isClosed = CellValue(lines, "Closed", c) == 1;
    EXPECT_EQ(isClosed, CellValue(lines, "StopReasonBackward", c) == vtkHyperstreamlines::CLOSED_ORBIT);
    EXPECT_EQ(isClosed, ids.front() == ids.back()) << "line " << c;
    if (isClosed)
    {
      ++closed;
      EXPECT_EQ(CellValue(lines, "StopReasonForward", c), vtkHyperstreamlines::CLOSED_ORBIT);
      double p[3];
      lines->GetPoint(ids.front(), p);
      const double circle = 2.0 * vtkMath::Pi() * std::hypot(p[0], p[1]);
      EXPECT_NEAR(CellValue(lines, "Length", c), circle, 0.01 * circle);
    }
  }
  std::cout << lines->GetNumberOfCells() << " evenly spaced lines, " << closed << " closed\n";
  EXPECT_GE(closed, 3);
  ExpectNoTangentReversal(lines);
}

TEST(Hyperstreamlines, PrintSelfListsEveryProperty)
{
  vtkNew<vtkHyperstreamlines> filter;
  std::ostringstream s;
  filter->Print(s);
  for (const char* p : { "EigenvectorField", "SeedingMode", "SeparationDistance",
         "TestDistanceRatio", "StepSize", "MinimumStep", "MaximumStep", "Tolerance",
         "MaximumLength", "MaximumNumberOfSteps", "DegenerateThreshold", "UseEigenvalueRange",
         "EigenvalueRange", "IntegrationDirection", "DetectClosedOrbits", "ClosedOrbitTolerance" })
  {
    EXPECT_NE(s.str().find(std::string(p) + ":"), std::string::npos) << p;
  }
  EXPECT_TRUE(filter->GetDetectClosedOrbits());
  EXPECT_DOUBLE_EQ(filter->GetClosedOrbitTolerance(), 0.1);
}

TEST(Hyperstreamlines, StopsAtTheDegenerateAxisOfTheLinearField)
{
  for (int type : { vtkLinearTensorFieldSource::IMAGE_DATA, vtkLinearTensorFieldSource::TETRAHEDRA })
  {
    vtkNew<vtkLinearTensorFieldSource> source;
    source->SetOutputType(type);
    source->Update();
    auto seeds = Seeds({ { { 0.3, 0.0, -0.3 } }, { { 0.3, 0.0, 0.0 } }, { { 0.25, 0.0, 0.35 } } });
    auto lines = Trace(source->GetOutputDataObject(0), seeds,
      [](vtkHyperstreamlines* f) { f->SetEigenvectorFieldToMedium(); });
    ASSERT_EQ(lines->GetNumberOfCells(), 3) << type;
    vtkDataArray* back = lines->GetCellData()->GetArray("StopReasonBackward");
    vtkDataArray* fwd = lines->GetCellData()->GetArray("StopReasonForward");
    vtkNew<vtkIdList> ids;
    const double cell = 0.1;
    for (vtkIdType c = 0; c < 3; ++c)
    {
      lines->GetCellPoints(c, ids);
      double first[3], last[3];
      lines->GetPoint(ids->GetId(0), first);
      lines->GetPoint(ids->GetId(ids->GetNumberOfIds() - 1), last);
      const bool firstInner = std::hypot(first[0], first[1]) < std::hypot(last[0], last[1]);
      const double* inner = firstInner ? first : last;
      const double reason = (firstInner ? back : fwd)->GetComponent(c, 0);
      const double outerReason = (firstInner ? fwd : back)->GetComponent(c, 0);
      EXPECT_EQ(reason, vtkHyperstreamlines::DEGENERATE) << type;
      EXPECT_EQ(outerReason, vtkHyperstreamlines::OUT_OF_DOMAIN) << type;
      EXPECT_LE(std::hypot(inner[0], inner[1]), cell) << type;
    }
    ExpectNoTangentReversal(lines);
  }
}

TEST(Hyperstreamlines, SameResultForOneAndTwoThreads)
{
  vtkNew<vtkTornadoSource> tornado;
  tornado->SetDimensions(24, 24, 24);
  vtkNew<vtkRateOfStrainTensor> strain;
  strain->SetInputConnection(tornado->GetOutputPort());
  strain->Update();
  vtkDataSet* field = vtkDataSet::SafeDownCast(strain->GetOutputDataObject(0));
  double b[6];
  field->GetBounds(b);
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(7);
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 300; ++i)
  {
    double x[3];
    for (int a = 0; a < 3; ++a)
    {
      x[a] = random->GetRangeValue(b[2 * a], b[2 * a + 1]);
      random->Next();
    }
    points->InsertNextPoint(x);
  }
  vtkNew<vtkPolyData> seeds;
  seeds->SetPoints(points);
  const std::string backend = vtkSMPTools::GetBackend() ? vtkSMPTools::GetBackend() : "";
  vtkSMPTools::SetBackend("STDThread");
  vtkSmartPointer<vtkPolyData> results[2];
  for (int threads : { 1, 2 })
  {
    vtkSMPTools::Initialize(threads);
    results[threads - 1] = Trace(field, seeds, [](vtkHyperstreamlines* f) {
      f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RateOfStrain");
      f->SetMaximumNumberOfSteps(300);
    });
  }
  vtkSMPTools::Initialize(0);
  if (!backend.empty())
  {
    vtkSMPTools::SetBackend(backend.c_str());
  }
  ASSERT_GT(results[0]->GetNumberOfCells(), 200);
  ASSERT_EQ(results[0]->GetNumberOfPoints(), results[1]->GetNumberOfPoints());
  ASSERT_EQ(results[0]->GetNumberOfCells(), results[1]->GetNumberOfCells());
  for (vtkIdType i = 0; i < results[0]->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    results[0]->GetPoint(i, p);
    results[1]->GetPoint(i, q);
    ASSERT_TRUE(p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) << "point " << i;
  }
  ExpectNoTangentReversal(results[0]);
}

TEST(Hyperstreamlines, EvenlySpacedSeeding)
{
  // Constant field in a slab: straight major lines along x, evenly spaced.
  vtkNew<vtkImageData> slab;
  slab->SetDimensions(21, 21, 7);
  slab->SetSpacing(0.1, 0.1, 0.1);
  vtkNew<vtkDoubleArray> t;
  t->SetName("T");
  t->SetNumberOfComponents(6);
  t->SetNumberOfTuples(slab->GetNumberOfPoints());
  for (vtkIdType i = 0; i < t->GetNumberOfTuples(); ++i)
  {
    const double c[6] = { 3, 2, 1, 0, 0, 0 };
    t->SetTuple(i, c);
  }
  slab->GetPointData()->AddArray(t); // not the active tensors: found by its component count
  const double d = 0.2;
  auto lines = Trace(slab, nullptr, [&](vtkHyperstreamlines* f) {
    f->SetSeedingModeToEvenlySpaced();
    f->SetSeparationDistance(d);
  });
  ASSERT_GT(lines->GetNumberOfCells(), 20);
  EXPECT_DOUBLE_EQ(lines->GetFieldData()->GetArray("SeparationDistance")->GetComponent(0, 0), d);
  // Lines along x; their (y, z) positions are at least d / 2 apart.
  vtkNew<vtkIdList> ids;
  std::vector<std::array<double, 2>> yz;
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    lines->GetCellPoints(c, ids);
    double p[3], q[3];
    lines->GetPoint(ids->GetId(0), p);
    lines->GetPoint(ids->GetId(ids->GetNumberOfIds() - 1), q);
    EXPECT_NEAR(p[1], q[1], 1e-12);
    EXPECT_NEAR(p[2], q[2], 1e-12);
    yz.push_back({ { p[1], p[2] } });
  }
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < yz.size(); ++i)
  {
    for (std::size_t j = i + 1; j < yz.size(); ++j)
    {
      nearest = std::min(nearest, std::hypot(yz[i][0] - yz[j][0], yz[i][1] - yz[j][1]));
    }
  }
  EXPECT_GE(nearest, 0.5 * d);
}

TEST(Hyperstreamlines, TetrahedralBall)
{
  auto ball = Ball();
  ASSERT_GT(ball->GetNumberOfCells(), 100);
  auto lines = Trace(ball, nullptr, [](vtkHyperstreamlines* f) { f->SetSeparationDistance(0.2); });
  ASSERT_GT(lines->GetNumberOfCells(), 5);
  for (vtkIdType i = 0; i < lines->GetNumberOfPoints(); ++i)
  {
    const double* p = lines->GetPoint(i);
    EXPECT_LE(vtkMath::Norm(p), 1.0 + 1e-9);
  }
  ExpectNoTangentReversal(lines);
  // Seeds: lines on the circles stay close to their radius (piecewise
  // linear field on coarse tetrahedra: a few percent).
  auto seeded = Trace(ball, Seeds({ { { 0.75, 0.0, 0.0 } } }), [](vtkHyperstreamlines* f) {
    f->SetMaximumLength(vtkMath::Pi() * 0.75);
  });
  ASSERT_EQ(seeded->GetNumberOfCells(), 1);
  for (vtkIdType i = 0; i < seeded->GetNumberOfPoints(); ++i)
  {
    const double* p = seeded->GetPoint(i);
    EXPECT_NEAR(std::hypot(p[0], p[1]), 0.75, 0.05);
  }
}

TEST(Hyperstreamlines, CompositeInputBlockByBlock)
{
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetBlock(0, CircularImage(0.1));
  blocks->SetBlock(1, Ball(4));
  vtkNew<vtkHyperstreamlines> filter;
  filter->SetInputData(blocks);
  filter->SetSeparationDistance(0.4);
  ASSERT_EQ(tstest::UpdateAndReport(filter), 1);
  auto* out = vtkMultiBlockDataSet::SafeDownCast(filter->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  ASSERT_EQ(out->GetNumberOfBlocks(), 2u);
  for (unsigned int b = 0; b < 2; ++b)
  {
    auto* lines = vtkPolyData::SafeDownCast(out->GetBlock(b));
    ASSERT_NE(lines, nullptr);
    EXPECT_GT(lines->GetNumberOfCells(), 0);
  }
}

TEST(Hyperstreamlines, Tubes)
{
  auto image = CircularImage(0.1);
  auto lines = Trace(image, Seeds({ { { 1.0, 0.0, 0.0 } }, { { 1.5, 0.0, 0.0 } } }),
    [](vtkHyperstreamlines* f) { f->SetMaximumLength(2.0); });
  ASSERT_EQ(lines->GetNumberOfCells(), 2);
  const vtkIdType n = lines->GetNumberOfPoints();
  for (int shape : { vtkHyperstreamlineTubes::SQUARE, vtkHyperstreamlineTubes::ELLIPTICAL })
  {
    for (bool taper : { false, true })
    {
      vtkNew<vtkHyperstreamlineTubes> tubes;
      tubes->SetInputData(lines);
      tubes->SetTubeShape(shape);
      tubes->SetTapering(taper);
      tubes->SetRadius(0.05);
      ASSERT_EQ(tstest::UpdateAndReport(tubes), 1);
      vtkPolyData* out = tubes->GetOutput();
      const int sides = shape == vtkHyperstreamlineTubes::SQUARE ? 4 : 12;
      EXPECT_EQ(out->GetNumberOfPolys(), sides * (n - 2) + 4);
      vtkDataArray* normals = out->GetPointData()->GetNormals();
      ASSERT_NE(normals, nullptr);
      EXPECT_NE(out->GetPointData()->GetArray("Eigenvalues"), nullptr);
      EXPECT_NE(out->GetCellData()->GetArray("SeedId"), nullptr);
      // Every tube vertex is within the radius of the line (square: the
      // corner at sqrt(2) r); normals are unit length.
      for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
      {
        const double* p = out->GetPoint(i);
        const double dr = std::hypot(p[0], p[1]);
        const double off = std::min(std::abs(dr - 1.0), std::abs(dr - 1.5));
        EXPECT_LE(std::hypot(off, p[2]), std::sqrt(2.0) * 0.05 + 1e-3);
        double v[3];
        normals->GetTuple(i, v);
        EXPECT_NEAR(vtkMath::Norm(v), 1.0, 1e-5);
      }
      if (shape == vtkHyperstreamlineTubes::SQUARE && !taper)
      {
        // Faces follow the transverse eigenvectors: the axial (medium) one
        // is e_z, so two faces are horizontal at z = +-r.
        double zmax = 0.0;
        for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
        {
          zmax = std::max(zmax, std::abs(out->GetPoint(i)[2]));
        }
        EXPECT_NEAR(zmax, 0.05, 1e-6);
      }
    }
  }
  // Not hyperstreamlines: an error.
  vtkNew<vtkPolyData> plain;
  plain->SetPoints(lines->GetPoints());
  plain->SetLines(lines->GetLines());
  vtkNew<vtkHyperstreamlineTubes> tubes;
  tstest::ErrorObserver errors;
  errors.Watch(tubes);
  errors.Watch(tubes->GetExecutive());
  tubes->SetInputData(plain);
  EXPECT_EQ(tstest::UpdateAndReport(tubes), 0);
  EXPECT_TRUE(errors.Contains("TransverseEigenvector1")) << errors.All();
}

namespace
{
void ExpectFailure(vtkDataObject* input, vtkDataSet* seeds, const std::string& expected,
  const std::function<void(vtkHyperstreamlines*)>& configure = {})
{
  vtkNew<vtkHyperstreamlines> filter;
  tstest::ErrorObserver errors;
  errors.Watch(filter);
  errors.Watch(filter->GetExecutive());
  filter->SetInputData(input);
  if (seeds)
  {
    filter->SetSourceData(seeds);
    filter->SetSeedingModeToSource();
  }
  if (configure)
  {
    configure(filter);
  }
  EXPECT_EQ(tstest::UpdateAndReport(filter), 0) << expected;
  EXPECT_TRUE(errors.Contains(expected)) << "wanted '" << expected << "' in: " << errors.All();
  vtkPolyData* out = filter->GetOutput();
  EXPECT_TRUE(!out || out->GetNumberOfPoints() == 0) << "partial output";
}
} // namespace

TEST(Hyperstreamlines, BadInput)
{
  auto image = CircularImage(0.2);
  auto inside = Seeds({ { { 1.0, 0.0, 0.0 } } });
  // no tensor array
  vtkNew<vtkImageData> bare;
  bare->SetDimensions(4, 4, 4);
  ExpectFailure(bare, inside, "no input array selected");
  ExpectFailure(image, inside, "no point data array 'Stress'", [](vtkHyperstreamlines* f) {
    f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Stress");
  });
  // wrong component count
  vtkNew<vtkImageData> wrong;
  wrong->DeepCopy(image);
  vtkNew<vtkDoubleArray> four;
  four->SetName("Q");
  four->SetNumberOfComponents(4);
  four->SetNumberOfTuples(wrong->GetNumberOfPoints());
  four->Fill(1.0);
  wrong->GetPointData()->AddArray(four);
  ExpectFailure(wrong, inside, "has 4 components; expected 6 or 9", [](vtkHyperstreamlines* f) {
    f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Q");
  });
  // NaN / Inf everywhere: nothing to trace (a few are missing values, which
  // end lines as the boundary does)
  for (double bad : { std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity() })
  {
    vtkNew<vtkImageData> nan;
    nan->DeepCopy(image);
    nan->GetPointData()->GetTensors()->Fill(bad);
    ExpectFailure(nan, inside, "NaN or Inf (missing): nothing is left");
  }
  // zero tensors
  vtkNew<vtkImageData> zero;
  zero->DeepCopy(image);
  zero->GetPointData()->GetTensors()->Fill(0.0);
  ExpectFailure(zero, inside, "is zero everywhere");
  ExpectFailure(zero, nullptr, "is zero everywhere");
  // seeds outside the domain
  ExpectFailure(image, Seeds({ { { 5.0, 0.0, 0.0 } }, { { 0.0, 9.0, 0.0 } } }),
    "none of the 2 seeds lies inside the domain");
  // source mode without a source, or an empty one
  ExpectFailure(image, nullptr, "no seed source is connected",
    [](vtkHyperstreamlines* f) { f->SetSeedingModeToSource(); });
  vtkNew<vtkPolyData> noSeeds;
  ExpectFailure(image, noSeeds, "the seed source has no points");
  // empty grid
  vtkNew<vtkUnstructuredGrid> empty;
  ExpectFailure(empty, inside, "empty");
  // 2D grid
  vtkNew<vtkImageData> flat;
  flat->SetDimensions(5, 5, 1);
  flat->GetPointData()->SetTensors(TensorArray(flat, "T"));
  ExpectFailure(flat, inside, "2D grid");
  // cell data
  vtkNew<vtkImageData> cells;
  cells->SetDimensions(4, 4, 4);
  vtkNew<vtkDoubleArray> ct;
  ct->SetName("C");
  ct->SetNumberOfComponents(9);
  ct->SetNumberOfTuples(cells->GetNumberOfCells());
  ct->Fill(1.0);
  cells->GetCellData()->AddArray(ct);
  ExpectFailure(cells, inside, "is cell data", [](vtkHyperstreamlines* f) {
    f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "C");
  });
}

TEST(Hyperstreamlines, SomeSeedsOutsideOrDegenerate)
{
  // A warning, the good seeds traced; partly zero tensors end lines (degenerate).
  auto image = CircularImage(0.1);
  vtkDataArray* t = image->GetPointData()->GetTensors();
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    if (image->GetPoint(i)[0] < -0.5)
    {
      const double z[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 0 };
      t->SetTuple(i, z);
    }
  }
  vtkNew<vtkHyperstreamlines> filter;
  filter->SetInputData(image);
  filter->SetSourceData(Seeds({ { { 1.0, 0.0, 0.0 } }, { { 7.0, 0.0, 0.0 } }, { { -1.0, 0.0, 0.0 } } }));
  filter->SetSeedingModeToSource();
  int warnings = 0;
  vtkNew<vtkCallbackCommand> onWarning;
  onWarning->SetClientData(&warnings);
  onWarning->SetCallback(
    [](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
  filter->AddObserver(vtkCommand::WarningEvent, onWarning);
  ASSERT_EQ(tstest::UpdateAndReport(filter), 1);
  EXPECT_EQ(warnings, 1);
  vtkPolyData* out = filter->GetOutput();
  ASSERT_EQ(out->GetNumberOfCells(), 1);
  EXPECT_EQ(out->GetCellData()->GetArray("SeedId")->GetComponent(0, 0), 0);
  EXPECT_EQ(out->GetFieldData()->GetArray("RejectedSeeds")->GetComponent(0, 0), 2);
  // The zero region is below the noise floor (the field's own residuals):
  // the lines stop where it starts, below the noise; without the noise
  // threshold they stop at the zero tensors, degenerate.
  EXPECT_EQ(out->GetCellData()->GetArray("StopReasonForward")->GetComponent(0, 0),
    vtkHyperstreamlines::BELOW_NOISE);
  EXPECT_EQ(out->GetCellData()->GetArray("StopReasonBackward")->GetComponent(0, 0),
    vtkHyperstreamlines::BELOW_NOISE);
  EXPECT_GT(out->GetFieldData()->GetArray("NoiseFloor")->GetComponent(0, 0), 0.0);
  filter->SetMinimumSignalToNoise(0.0);
  ASSERT_EQ(tstest::UpdateAndReport(filter), 1);
  out = filter->GetOutput();
  EXPECT_EQ(out->GetCellData()->GetArray("StopReasonForward")->GetComponent(0, 0),
    vtkHyperstreamlines::DEGENERATE);
  EXPECT_EQ(out->GetCellData()->GetArray("StopReasonBackward")->GetComponent(0, 0),
    vtkHyperstreamlines::DEGENERATE);
}
