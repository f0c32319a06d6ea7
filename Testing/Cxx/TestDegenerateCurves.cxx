// vtkDegenerateCurves on linear tensor fields with closed-form degenerate
// curves, its invariance, its bad-input handling and the tube helper.
#include "tsTestUtilities.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDegenerateCurveTubes.h"
#include "vtkDegenerateCurves.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkLinearTensorFieldSource.h"
#include "vtkLookupTable.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <sstream>

namespace
{
struct Field
{
  double T0[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 1 };
  double Tx[9] = { 1, 0, 0, 0, -1, 0, 0, 0, 0 };
  double Ty[9] = { 0, 1, 0, 1, 0, 0, 0, 0, 0 };
  double Tz[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 0 };
};

vtkSmartPointer<vtkLinearTensorFieldSource> Source(const Field& f, int n, bool tets,
  const double bounds[6] = nullptr)
{
  auto s = vtkSmartPointer<vtkLinearTensorFieldSource>::New();
  s->SetT0(const_cast<double*>(f.T0));
  s->SetTx(const_cast<double*>(f.Tx));
  s->SetTy(const_cast<double*>(f.Ty));
  s->SetTz(const_cast<double*>(f.Tz));
  s->SetDimensions(n, n, n);
  if (bounds)
  {
    s->SetBounds(const_cast<double*>(bounds));
  }
  if (tets)
  {
    s->SetOutputTypeToTetrahedra();
  }
  return s;
}

struct Result
{
  vtkSmartPointer<vtkPolyData> Curves, Transitions;
};

Result Extract(vtkAlgorithm* source)
{
  vtkNew<vtkDegenerateCurves> curves;
  curves->SetInputConnection(source->GetOutputPort());
  curves->Update();
  Result r;
  r.Curves = vtkSmartPointer<vtkPolyData>::New();
  r.Curves->DeepCopy(curves->GetOutput(0));
  r.Transitions = vtkSmartPointer<vtkPolyData>::New();
  r.Transitions->DeepCopy(curves->GetOutput(1));
  return r;
}

/// Max distance of the curve points from the line c + s d.
double DistanceToLine(vtkPolyData* curves, const Eigen::Vector3d& c, const Eigen::Vector3d& d)
{
  double worst = 0.0;
  for (vtkIdType i = 0; i < curves->GetNumberOfPoints(); ++i)
  {
    double p[3];
    curves->GetPoint(i, p);
    const Eigen::Vector3d x = Eigen::Vector3d(p[0], p[1], p[2]) - c;
    worst = std::max(worst, (x - x.dot(d.normalized()) * d.normalized()).norm());
  }
  return worst;
}

int Only(vtkPolyData* curves, const char* name)
{
  vtkDataArray* a = curves->GetPointData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  double range[2];
  a->GetRange(range);
  EXPECT_EQ(range[0], range[1]) << name << " varies along the curve";
  return static_cast<int>(range[0]);
}
}

TEST(DegenerateCurves, StraightLinearWedge)
{
  // T = [[x, y, 0], [y, -x, 0], [0, 0, 1]] on [-0.5, 0.5]^3: the z axis,
  // linear (eigenvalues 1, 0, 0), wedge (alpha = x, beta = y).
  // An even number of samples keeps the axis off the grid lines (a curve
  // lying exactly along mesh edges is not generic).
  for (bool tets : { false, true })
  {
    auto source = Source(Field(), 8, tets);
    Result r = Extract(source);
    ASSERT_EQ(r.Curves->GetNumberOfCells(), 1) << "tets " << tets;
    const double cell = 1.0 / 7;
    EXPECT_LT(DistanceToLine(r.Curves, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()),
      1e-3 * cell);
    double b[6];
    r.Curves->GetBounds(b);
    EXPECT_NEAR(b[4], -0.5, 1e-9);
    EXPECT_NEAR(b[5], 0.5, 1e-9);
    EXPECT_EQ(Only(r.Curves, "LinearPlanar"), 0);
    EXPECT_EQ(Only(r.Curves, "WedgeTrisector"), 1);
    EXPECT_EQ(Only(r.Curves, "DegenerateType"), vtkDegenerateCurves::LINEAR_WEDGE);
    vtkCellData* cd = r.Curves->GetCellData();
    EXPECT_EQ(cd->GetArray("Closed")->GetComponent(0, 0), 0);
    EXPECT_NEAR(cd->GetArray("Length")->GetComponent(0, 0), 1.0, 1e-9);
    EXPECT_EQ(cd->GetArray("NumberOfTransitionPoints")->GetComponent(0, 0), 0);
    EXPECT_EQ(r.Transitions->GetNumberOfPoints(), 0);
    // The non-degenerate eigenvector is e_z, the tangent too.
    vtkDataArray* e = r.Curves->GetPointData()->GetArray("NonDegenerateEigenvector");
    vtkDataArray* t = r.Curves->GetPointData()->GetArray("Tangent");
    for (vtkIdType i = 0; i < r.Curves->GetNumberOfPoints(); ++i)
    {
      EXPECT_NEAR(std::abs(e->GetComponent(i, 2)), 1.0, 1e-9);
      EXPECT_NEAR(std::abs(t->GetComponent(i, 2)), 1.0, 1e-6);
    }
  }
}

TEST(DegenerateCurves, TrisectorAndPlanarLabels)
{
  Field trisector;
  trisector.Ty[1] = trisector.Ty[3] = -1.0; // beta = -y
  Result r = Extract(Source(trisector, 8, false));
  ASSERT_EQ(r.Curves->GetNumberOfCells(), 1);
  EXPECT_EQ(Only(r.Curves, "DegenerateType"), vtkDegenerateCurves::LINEAR_TRISECTOR);

  Field planar;
  planar.T0[8] = -1.0; // eigenvalues 0, 0, -1 on the axis
  r = Extract(Source(planar, 8, false));
  ASSERT_EQ(r.Curves->GetNumberOfCells(), 1);
  EXPECT_EQ(Only(r.Curves, "DegenerateType"), vtkDegenerateCurves::PLANAR_WEDGE);
  EXPECT_LT(DistanceToLine(r.Curves, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()), 1e-9);

  Field planarTrisector = planar;
  planarTrisector.Ty[1] = planarTrisector.Ty[3] = -1.0;
  r = Extract(Source(planarTrisector, 8, false));
  ASSERT_EQ(r.Curves->GetNumberOfCells(), 1);
  EXPECT_EQ(Only(r.Curves, "DegenerateType"), vtkDegenerateCurves::PLANAR_TRISECTOR);
}

TEST(DegenerateCurves, NoCurvesWithoutDegeneracy)
{
  Field constant;
  std::fill(constant.Tx, constant.Tx + 9, 0.0);
  std::fill(constant.Ty, constant.Ty + 9, 0.0);
  constant.T0[0] = 3.0; // diag(3, 0, 1): well separated
  Result r = Extract(Source(constant, 6, false));
  EXPECT_EQ(r.Curves->GetNumberOfCells(), 0);

  Field separated;
  const double d[9] = { 3, 0, 0, 0, 0, 0, 0, 0, -3 };
  std::copy(d, d + 9, separated.T0);
  for (double* g : { separated.Tx, separated.Ty, separated.Tz })
  {
    std::fill(g, g + 9, 0.0);
  }
  separated.Tx[1] = separated.Tx[3] = 0.2;
  separated.Tz[0] = 0.3;
  r = Extract(Source(separated, 10, true));
  EXPECT_EQ(r.Curves->GetNumberOfCells(), 0);

  // Isotropic everywhere: triple degenerate, reported as such, no curves.
  Field isotropic;
  const double iso[9] = { 2, 0, 0, 0, 2, 0, 0, 0, 2 };
  std::copy(iso, iso + 9, isotropic.T0);
  std::fill(isotropic.Tx, isotropic.Tx + 9, 0.0);
  std::fill(isotropic.Ty, isotropic.Ty + 9, 0.0);
  r = Extract(Source(isotropic, 5, false));
  EXPECT_EQ(r.Curves->GetNumberOfCells(), 0);
  vtkDataArray* triple = r.Curves->GetFieldData()->GetArray("TripleDegenerateTetrahedra");
  ASSERT_NE(triple, nullptr);
  EXPECT_EQ(triple->GetComponent(0, 0), 4.0 * 4 * 4 * 6); // 6 Kuhn tetrahedra per voxel
}

TEST(DegenerateCurves, RotationAndTranslation)
{
  // T'(x) = R T(R^T (x - c)) R^T: the curve is the line c + s R e_z, same labels.
  const Eigen::Matrix3d R =
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 0.5).normalized()).toRotationMatrix();
  const Eigen::Vector3d c(0.05, -0.08, 0.1);
  Field base;
  auto M = [](const double* v) {
    Eigen::Matrix3d m;
    m << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
    return m;
  };
  const Eigen::Matrix3d Tk[3] = { M(base.Tx), M(base.Ty), M(base.Tz) };
  Eigen::Matrix3d t0 = R * M(base.T0) * R.transpose();
  Eigen::Matrix3d tj[3];
  for (int j = 0; j < 3; ++j)
  {
    tj[j].setZero();
    for (int k = 0; k < 3; ++k)
    {
      tj[j] += R(j, k) * R * Tk[k] * R.transpose();
    }
    t0 -= c[j] * tj[j];
  }
  Field rotated;
  auto store = [](const Eigen::Matrix3d& m, double* v) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        v[3 * i + j] = m(i, j);
  };
  store(t0, rotated.T0);
  store(tj[0], rotated.Tx);
  store(tj[1], rotated.Ty);
  store(tj[2], rotated.Tz);
  // Small enough that the cylinder where the base field is degenerate
  // everywhere (distance 1 from the axis) stays outside.
  const double bounds[6] = { -0.35, 0.35, -0.35, 0.35, -0.35, 0.35 };
  Result r = Extract(Source(rotated, 11, false, bounds));
  ASSERT_EQ(r.Curves->GetNumberOfCells(), 1);
  EXPECT_LT(DistanceToLine(r.Curves, c, R * Eigen::Vector3d::UnitZ()), 1e-3 * 0.07);
  EXPECT_EQ(Only(r.Curves, "DegenerateType"), vtkDegenerateCurves::LINEAR_WEDGE);
}

TEST(DegenerateCurves, SameResultForAnyThreadCount)
{
  auto run = [](int threads) {
    EXPECT_TRUE(vtkSMPTools::SetBackend("STDThread"));
    vtkSMPTools::Initialize(threads);
    EXPECT_EQ(vtkSMPTools::GetEstimatedNumberOfThreads(), threads);
    Field f;
    f.Tz[2] = f.Tz[6] = 0.4; // couple z: a curved network
    return Extract(Source(f, 9, false));
  };
  Result a = run(1), b = run(2);
  vtkSMPTools::Initialize(0);
  ASSERT_EQ(a.Curves->GetNumberOfPoints(), b.Curves->GetNumberOfPoints());
  for (vtkIdType i = 0; i < a.Curves->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a.Curves->GetPoint(i, p);
    b.Curves->GetPoint(i, q);
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_EQ(p[k], q[k]);
    }
  }
}

TEST(DegenerateCurves, BadInput)
{
  auto fail = [](vtkDataObject* input, const char* array, const std::string& expected) {
    vtkNew<vtkDegenerateCurves> curves;
    tstest::ErrorObserver errors;
    errors.Watch(curves);
    errors.Watch(curves->GetExecutive());
    curves->SetInputData(input);
    if (array)
    {
      curves->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, array);
    }
    EXPECT_EQ(tstest::UpdateAndReport(curves), 0) << expected;
    EXPECT_TRUE(errors.Contains(expected)) << "wanted '" << expected << "' in " << errors.All();
    EXPECT_EQ(curves->GetOutput()->GetNumberOfPoints(), 0);
  };
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 4, 4);
  auto add = [&](const char* name, int components, double value) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(components);
    a->SetNumberOfTuples(64);
    a->Fill(value);
    image->GetPointData()->AddArray(a);
  };
  add("Velocity", 3, 1.0);
  fail(image, "Tensor", "no point data array 'Tensor'");
  fail(image, "Velocity", "has 3 components; expected 6 or 9");
  // Missing everywhere is an error (partly missing values are left out).
  add("Bad", 9, std::numeric_limits<double>::quiet_NaN());
  fail(image, "Bad", "NaN or Inf (missing): nothing is left");
  vtkNew<vtkImageData> empty;
  fail(empty, "Tensor", "empty");
  vtkNew<vtkImageData> flat;
  flat->SetDimensions(5, 5, 1);
  vtkNew<vtkDoubleArray> t;
  t->SetName("T");
  t->SetNumberOfComponents(9);
  t->SetNumberOfTuples(25);
  t->Fill(0.5);
  flat->GetPointData()->AddArray(t);
  fail(flat, "T", "2D grid");
}

TEST(DegenerateCurves, TubesColoredByType)
{
  auto source = Source(Field(), 8, false);
  vtkNew<vtkDegenerateCurves> curves;
  curves->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkDegenerateCurveTubes> tubes;
  tubes->SetInputConnection(curves->GetOutputPort(0));
  tubes->SetTransitionPointsConnection(curves->GetOutputPort(1));
  tubes->Update();
  vtkPolyData* out = tubes->GetOutput();
  ASSERT_GT(out->GetNumberOfCells(), 0);
  vtkDataArray* colors = out->GetPointData()->GetArray("Colors");
  ASSERT_NE(colors, nullptr);
  double rgb[3];
  vtkDegenerateCurves::GetDegenerateTypeColor(vtkDegenerateCurves::LINEAR_WEDGE, rgb);
  EXPECT_NEAR(colors->GetComponent(0, 1), 255 * rgb[1], 1.0);
  vtkSmartPointer<vtkLookupTable> table =
    vtk::TakeSmartPointer(vtkDegenerateCurves::NewDegenerateTypeLookupTable());
  EXPECT_EQ(table->GetNumberOfAnnotatedValues(), 4);
  std::ostringstream s;
  curves->Print(s);
  for (const char* p : { "MaximumSubdivisionLevel", "TripleDegenerateThreshold", "MinimumLength",
         "MinimumStrength" })
  {
    EXPECT_NE(s.str().find(p), std::string::npos) << p;
  }
}

TEST(DegenerateCurves, CurvedCurveWithTransitionPoints)
{
  // T = [[x, y, k1 z], [y, -x, k2 z], [k1 z, k2 z, 1]] with k1 = -4, k2 = 0 is
  // degenerate exactly on the curve y = 0, x = (w - 1)/2, w = sqrt(1 + 32 z^2),
  // with transition points where w = k1/(k1 + 1) = 4/3: (1/6, 0, +-sqrt(7/288))
  // (closed form derived for the core tests). The bounds keep clear of the
  // field's other degenerate sets (x <= -1, the circle x^2 + y^2 = 1 at z = 0).
  Field curved;
  curved.Tz[2] = curved.Tz[6] = -4.0;
  const double bounds[6] = { -0.3, 0.6, -0.3, 0.3, -0.3, 0.3 };
  auto s = Source(curved, 12, false, bounds);
  s->SetDimensions(19, 14, 14);
  Result r = Extract(s);
  ASSERT_EQ(r.Curves->GetNumberOfCells(), 1);
  double worst = 0.0;
  for (vtkIdType i = 0; i < r.Curves->GetNumberOfPoints(); ++i)
  {
    double p[3];
    r.Curves->GetPoint(i, p);
    const double w = std::sqrt(1.0 + 32.0 * p[2] * p[2]);
    worst = std::max({ worst, std::abs(p[1]), std::abs(p[0] - 0.5 * (w - 1.0)) });
  }
  const double cell = 0.9 / 18;
  EXPECT_LT(worst, 1e-3 * cell) << "distance to the closed-form curve";

  // Exactly the two transition points, where the curve is tangent to the
  // degenerate plane (Zheng, Parlett, Pang 2005).
  ASSERT_EQ(r.Transitions->GetNumberOfPoints(), 2);
  const double zt = std::sqrt(7.0 / 288.0);
  for (vtkIdType i = 0; i < 2; ++i)
  {
    double p[3];
    r.Transitions->GetPoint(i, p);
    EXPECT_NEAR(p[0], 1.0 / 6.0, 1e-3 * cell);
    EXPECT_NEAR(std::abs(p[2]), zt, 1e-3 * cell);
    EXPECT_NEAR(p[1], 0.0, 1e-9);
  }
  EXPECT_EQ(r.Curves->GetCellData()->GetArray("NumberOfTransitionPoints")->GetComponent(0, 0), 2);
  // Between the transitions the type is constant and differs from outside;
  // the tangent is perpendicular to the non-degenerate eigenvector only near them.
  vtkDataArray* wt = r.Curves->GetPointData()->GetArray("WedgeTrisector");
  vtkDataArray* e = r.Curves->GetPointData()->GetArray("NonDegenerateEigenvector");
  vtkDataArray* t = r.Curves->GetPointData()->GetArray("Tangent");
  int inside = 0, outside = 0;
  for (vtkIdType i = 0; i < r.Curves->GetNumberOfPoints(); ++i)
  {
    double p[3];
    r.Curves->GetPoint(i, p);
    const int type = static_cast<int>(wt->GetComponent(i, 0));
    if (std::abs(p[2]) < zt - 0.01)
    {
      inside = inside == 0 ? type : inside;
      EXPECT_EQ(type, inside) << "z = " << p[2];
    }
    else if (std::abs(p[2]) > zt + 0.01)
    {
      outside = outside == 0 ? type : outside;
      EXPECT_EQ(type, outside) << "z = " << p[2];
    }
    double ev[3], tv[3];
    e->GetTuple(i, ev);
    t->GetTuple(i, tv);
    const double dot = std::abs(ev[0] * tv[0] + ev[1] * tv[1] + ev[2] * tv[2]);
    if (std::abs(std::abs(p[2]) - zt) > 0.05)
    {
      EXPECT_GT(dot, 1e-3) << "a tangency away from the transition points at z = " << p[2];
    }
  }
  EXPECT_EQ(inside, -outside);
}
