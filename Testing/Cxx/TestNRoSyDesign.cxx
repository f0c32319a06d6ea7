// Filter tests of Filters/NRoSyDesign (thesis 3.3-3.4): vtkNRoSyRelaxation,
// vtkCurvatureTensor, vtkNRoSyTopologyEditor, vtkGeometryAwareNRoSy and the
// applications of 3.5 (vtkNRoSyHatching, vtkNRoSyRemeshingLines), with
// one test per bad-input case.
#include "tsTestUtilities.h"

#include "vtkCurvatureTensor.h"
#include "vtkGeometryAwareNRoSy.h"
#include "vtkNRoSyHatching.h"
#include "vtkNRoSyMeshSource.h"
#include "vtkNRoSyRelaxation.h"
#include "vtkNRoSyRemeshingLines.h"
#include "vtkNRoSySingularities.h"
#include "vtkNRoSyTopologyEditor.h"

#include "tsNRoSyInput.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

namespace
{

/// True when arrays @p a and @p b hold the same doubles bit for bit (a
/// failed edit must restore its input exactly).
::testing::AssertionResult BitIdentical(vtkDataArray* a, vtkDataArray* b)
{
  if (a->GetNumberOfTuples() != b->GetNumberOfTuples() || a->GetNumberOfComponents() != b->GetNumberOfComponents())
  {
    return ::testing::AssertionFailure() << "different sizes";
  }
  for (vtkIdType v = 0; v < a->GetNumberOfTuples(); ++v)
  {
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      const double x = a->GetComponent(v, c), y = b->GetComponent(v, c);
      if (std::memcmp(&x, &y, sizeof(double)) != 0)
      {
        return ::testing::AssertionFailure() << "tuple " << v << " component " << c << ": " << x << " vs " << y;
      }
    }
  }
  return ::testing::AssertionSuccess();
}

vtkSmartPointer<vtkPolyData> Mesh(int type, int resolution)
{
  vtkNew<vtkNRoSyMeshSource> src;
  src->SetMeshType(type);
  src->SetResolution(resolution);
  src->Update();
  vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(src->GetOutput());
  return out;
}

void AddConstraints(vtkPolyData* pd, const std::vector<vtkIdType>& ids, const double dir[3])
{
  vtkNew<vtkIntArray> mask;
  mask->SetName("ConstraintMask");
  mask->SetNumberOfTuples(pd->GetNumberOfPoints());
  mask->Fill(0);
  vtkNew<vtkDoubleArray> vec;
  vec->SetName("ConstraintVectors");
  vec->SetNumberOfComponents(3);
  vec->SetNumberOfTuples(pd->GetNumberOfPoints());
  vec->Fill(0.0);
  for (vtkIdType id : ids)
  {
    mask->SetValue(id, 1);
    vec->SetTuple(id, dir);
  }
  pd->GetPointData()->AddArray(mask);
  pd->GetPointData()->AddArray(vec);
}

template <typename F>
void ExpectFailure(F* f, const std::string& expected)
{
  tstest::ErrorObserver errors;
  errors.Watch(f);
  errors.Watch(f->GetExecutive());
  EXPECT_EQ(tstest::UpdateAndReport(f), 0) << expected;
  EXPECT_TRUE(errors.Contains(expected)) << "wanted '" << expected << "' in: " << errors.All();
  EXPECT_EQ(f->GetOutput()->GetNumberOfPoints(), 0) << "partial output";
}

int SingularityCount(vtkPolyData* field, int& indexSum)
{
  vtkNew<vtkNRoSySingularities> s;
  s->SetInputData(field);
  s->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  s->Update();
  indexSum = vtkArrayDownCast<vtkIntArray>(s->GetOutput()->GetFieldData()->GetArray("IndexNumeratorSum"))->GetValue(0);
  return static_cast<int>(s->GetOutput()->GetNumberOfPoints());
}

TEST(NRoSyDesignFilters, RelaxationPlaneConstantAndConstraintsExact)
{
  auto plane = Mesh(vtkNRoSyMeshSource::PLANE, 12);
  const double dir[3] = { std::cos(0.4), std::sin(0.4), 0.0 };
  AddConstraints(plane, { 0, 40 }, dir);
  vtkNew<vtkNRoSyRelaxation> relax;
  relax->SetInputData(plane);
  relax->SetOrder(4);
  relax->Update();
  vtkDataArray* f = relax->GetOutput()->GetPointData()->GetArray("RoSyField");
  ASSERT_NE(f, nullptr);
  double maxDev = 0.0;
  for (vtkIdType v = 0; v < f->GetNumberOfTuples(); ++v)
  {
    double x[3];
    f->GetTuple(v, x);
    // Any member of the 4-RoSy: the angle of x mod pi/2 equals 0.4.
    const double a = std::remainder(std::atan2(x[1], x[0]) - 0.4, 0.5 * 3.14159265358979323846);
    maxDev = std::max(maxDev, std::abs(a));
    EXPECT_NEAR(std::hypot(x[0], x[1]), 1.0, 1e-9);
  }
  EXPECT_LT(maxDev, 1e-9);
  EXPECT_EQ(vtkArrayDownCast<vtkIntArray>(relax->GetOutput()->GetFieldData()->GetArray("RoSyOrder"))->GetValue(0), 4);
}

TEST(NRoSyDesignFilters, RelaxationSphereIndexSumAndSingularElements)
{
  auto sphere = Mesh(vtkNRoSyMeshSource::SPHERE, 3);
  const double dir[3] = { 0.0, 0.0, 1.0 };
  AddConstraints(sphere, { 5 }, dir); // vertex 5 is not at a pole of z
  for (int n : { 1, 4, 6 })
  {
    vtkNew<vtkNRoSyRelaxation> relax;
    relax->SetInputData(sphere);
    relax->SetOrder(n);
    relax->AddSingularElement(100, 1, 0.0);
    relax->AddSingularElement(400, -1, 0.0);
    relax->Update();
    int sum = 0;
    EXPECT_GT(SingularityCount(relax->GetOutput(), sum), 0);
    EXPECT_EQ(sum, 2 * n); // sum of k/N = chi = 2
  }
}

TEST(NRoSyDesignFilters, RelaxationLocalKeepsOutside)
{
  auto sphere = Mesh(vtkNRoSyMeshSource::SPHERE, 3);
  const double dir[3] = { 1.0, 0.0, 0.0 };
  AddConstraints(sphere, { 7 }, dir);
  vtkNew<vtkNRoSyRelaxation> first;
  first->SetInputData(sphere);
  first->Update();
  vtkNew<vtkPolyData> withRegion;
  withRegion->DeepCopy(first->GetOutput());
  vtkNew<vtkIntArray> region;
  region->SetName("RelaxationRegion");
  region->SetNumberOfTuples(withRegion->GetNumberOfPoints());
  for (vtkIdType v = 0; v < withRegion->GetNumberOfPoints(); ++v)
  {
    region->SetValue(v, withRegion->GetPoint(v)[2] > 0.6 ? 1 : 0);
  }
  withRegion->GetPointData()->AddArray(region);
  withRegion->GetPointData()->RemoveArray("ConstraintMask");
  vtkNew<vtkNRoSyRelaxation> local;
  local->SetInputData(withRegion);
  local->LocalRelaxationOn();
  local->Update();
  vtkDataArray* a = withRegion->GetPointData()->GetArray("RoSyField");
  vtkDataArray* b = local->GetOutput()->GetPointData()->GetArray("RoSyField");
  ASSERT_NE(b, nullptr);
  for (vtkIdType v = 0; v < a->GetNumberOfTuples(); ++v)
  {
    if (!region->GetValue(v))
    {
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_NEAR(a->GetComponent(v, c), b->GetComponent(v, c), 1e-12);
      }
    }
  }
}

TEST(NRoSyDesignFilters, BadInputRelaxation)
{
  const double dir[3] = { 1.0, 0.0, 0.0 };
  {
    // No constraint.
    vtkNew<vtkNRoSyRelaxation> f;
    f->SetInputData(Mesh(vtkNRoSyMeshSource::SPHERE, 2));
    ExpectFailure(f.Get(), "no constraint");
  }
  {
    // Disconnected components, constraint on one: unreachable.
    auto a = Mesh(vtkNRoSyMeshSource::SPHERE, 2);
    auto b = Mesh(vtkNRoSyMeshSource::SPHERE, 2);
    vtkNew<vtkTransform> t;
    t->Translate(3, 0, 0);
    vtkNew<vtkTransformPolyDataFilter> tf;
    tf->SetInputData(b);
    tf->SetTransform(t);
    vtkNew<vtkAppendPolyData> app;
    app->AddInputData(a);
    app->AddInputConnection(tf->GetOutputPort());
    app->Update();
    vtkNew<vtkPolyData> two;
    two->DeepCopy(app->GetOutput());
    AddConstraints(two, { 0 }, dir);
    vtkNew<vtkNRoSyRelaxation> f;
    f->SetInputData(two);
    ExpectFailure(f.Get(), "do not reach");
  }
  {
    // Degenerate triangle.
    vtkNew<vtkPolyData> pd;
    vtkNew<vtkPoints> pts;
    pts->InsertNextPoint(0, 0, 0);
    pts->InsertNextPoint(1, 0, 0);
    pts->InsertNextPoint(2, 0, 0);
    pts->InsertNextPoint(0, 1, 0);
    vtkNew<vtkCellArray> tris;
    const vtkIdType t0[3] = { 1, 0, 2 }, t1[3] = { 0, 1, 3 };
    tris->InsertNextCell(3, t1);
    tris->InsertNextCell(3, t0);
    pd->SetPoints(pts);
    pd->SetPolys(tris);
    AddConstraints(pd, { 0 }, dir);
    vtkNew<vtkNRoSyRelaxation> f;
    f->SetInputData(pd);
    ExpectFailure(f.Get(), "degenerate");
  }
  {
    // Singular element outside the mesh.
    vtkNew<vtkNRoSyRelaxation> f;
    f->SetInputData(Mesh(vtkNRoSyMeshSource::SPHERE, 2));
    f->AddSingularElement(1000000, 1, 0.0);
    ExpectFailure(f.Get(), "not in the mesh");
  }
  {
    // Constraint vector normal to the surface.
    auto s = Mesh(vtkNRoSyMeshSource::PLANE, 4);
    const double normal[3] = { 0.0, 0.0, 1.0 };
    AddConstraints(s, { 3 }, normal);
    vtkNew<vtkNRoSyRelaxation> f;
    f->SetInputData(s);
    ExpectFailure(f.Get(), "normal to the surface");
  }
}

TEST(NRoSyDesignFilters, CurvatureTensorSphere)
{
  auto sphere = Mesh(vtkNRoSyMeshSource::SPHERE, 4);
  vtkNew<vtkCurvatureTensor> c;
  c->SetInputData(sphere);
  c->SetOutputRoSyOrder(4);
  c->SmoothRoSyFieldOn();
  c->Update();
  vtkPointData* pd = c->GetOutput()->GetPointData();
  vtkDataArray* k = pd->GetArray("PrincipalCurvatures");
  vtkDataArray* cls = pd->GetArray("SurfaceClass");
  ASSERT_NE(k, nullptr);
  ASSERT_NE(cls, nullptr);
  ASSERT_NE(pd->GetArray("RoSyField"), nullptr);
  for (vtkIdType v = 0; v < k->GetNumberOfTuples(); ++v)
  {
    EXPECT_NEAR(k->GetComponent(v, 0), 1.0, 0.02);
    EXPECT_NEAR(k->GetComponent(v, 1), 1.0, 0.02);
    EXPECT_EQ(cls->GetComponent(v, 0), 1.0); // elliptic
  }
  int sum = 0;
  SingularityCount(c->GetOutput(), sum);
  EXPECT_EQ(sum, 8);
}

// TensorSmoothing on a torus (radii 1 and 0.4) whose vertices are moved
// along their normals by deterministic noise of 4% of the minor radius: the
// minimum direction is the azimuthal one (k = cos v / (R + r cos v) < 1 / r
// everywhere). Two smoothing passes bring the raw per-vertex directions
// measurably closer to it; 0 (the default) leaves the output as it was.
TEST(NRoSyDesignFilters, CurvatureTensorSmoothingSteadiesNoisyDirections)
{
  auto torus = Mesh(vtkNRoSyMeshSource::TORUS, 12);
  vtkPoints* pts = torus->GetPoints();
  for (vtkIdType v = 0; v < pts->GetNumberOfPoints(); ++v)
  {
    double p[3];
    pts->GetPoint(v, p);
    const double rho = std::hypot(p[0], p[1]);
    const double c[3] = { p[0] / rho, p[1] / rho, 0.0 }; // tube centre direction
    const double n[3] = { p[0] - c[0], p[1] - c[1], p[2] };
    const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double noise = 0.016 * std::sin(12.9898 * v + 78.233 * std::sin(0.5 * v));
    for (int k = 0; k < 3; ++k)
    {
      p[k] += noise * n[k] / nn;
    }
    pts->SetPoint(v, p);
  }
  auto meanError = [&](int smoothing) {
    vtkNew<vtkCurvatureTensor> c;
    c->SetInputData(torus);
    c->SetTensorSmoothing(smoothing);
    c->Update();
    vtkDataArray* dir = c->GetOutput()->GetPointData()->GetArray("MinimumDirection");
    EXPECT_NE(dir, nullptr);
    double sum = 0.0;
    for (vtkIdType v = 0; dir && v < dir->GetNumberOfTuples(); ++v)
    {
      double p[3], d[3];
      torus->GetPoint(v, p);
      dir->GetTuple(v, d);
      const double rho = std::hypot(p[0], p[1]);
      const double dot = (-p[1] * d[0] + p[0] * d[1]) / rho; // against the azimuthal direction
      sum += std::acos(std::min(1.0, std::abs(dot)));
    }
    return dir ? sum / double(dir->GetNumberOfTuples()) * 180.0 / M_PI : 1e9;
  };
  const double raw = meanError(0), smoothed = meanError(2);
  EXPECT_GT(raw, 10.0); // the noise matters at this scale
  std::cout << "minimum direction error (degrees): raw " << raw << ", smoothed " << smoothed << "\n";
  EXPECT_LT(smoothed, 0.6 * raw);
  vtkNew<vtkCurvatureTensor> d;
  EXPECT_EQ(d->GetTensorSmoothing(), 0);
}

TEST(NRoSyDesignFilters, BadInputCurvature)
{
  vtkNew<vtkCurvatureTensor> c;
  c->SetInputData(Mesh(vtkNRoSyMeshSource::SPHERE, 2));
  c->SetOutputRoSyOrder(3);
  ExpectFailure(c.Get(), "OutputRoSyOrder");
  vtkNew<vtkCurvatureTensor> e;
  e->SetInputData(vtkNew<vtkPolyData>().Get());
  ExpectFailure(e.Get(), "Curvature tensor");
}

// A 4-RoSy on a sphere with a designed +1/-1 pair close together.
vtkSmartPointer<vtkPolyData> PairField(vtkIdType& plus, vtkIdType& minus)
{
  auto sphere = Mesh(vtkNRoSyMeshSource::SPHERE, 4);
  tensorscope::TriangleMesh m;
  EXPECT_EQ(tensorscope::MeshFromPolyData(sphere, m), "");
  // Triangles near (0,0,1) and (0.35,0,1)/|.|.
  auto nearest = [&](Eigen::Vector3d p) {
    p.normalize();
    int best = 0;
    for (int t = 0; t < m.NumberOfTriangles(); ++t)
    {
      if ((m.Centroid(t) - p).norm() < (m.Centroid(best) - p).norm())
      {
        best = t;
      }
    }
    return best;
  };
  plus = nearest(Eigen::Vector3d(0, 0, 1));
  minus = nearest(Eigen::Vector3d(0.35, 0, 1));
  const double dir[3] = { 1.0, 0.0, 0.0 };
  AddConstraints(sphere, { m.Triangles[nearest(Eigen::Vector3d(0, 0, -1))][0] }, dir);
  vtkNew<vtkNRoSyRelaxation> relax;
  relax->SetInputData(sphere);
  relax->AddSingularElement(plus, 1, 0.0);
  relax->AddSingularElement(minus, -1, 0.0);
  relax->Update();
  vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(relax->GetOutput());
  out->GetPointData()->RemoveArray("ConstraintMask");
  return out;
}

TEST(NRoSyDesignFilters, TopologyEditorCancelsByPosition)
{
  vtkIdType plus, minus;
  auto field = PairField(plus, minus);
  int sumBefore = 0;
  const int before = SingularityCount(field, sumBefore);
  vtkNew<vtkNRoSyTopologyEditor> ed;
  ed->SetInputData(field);
  ed->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  ed->SelectByPositionOn();
  ed->SetPositionA(0, 0, 1);
  ed->SetPositionB(Eigen::Vector3d(0.35, 0, 1).normalized().data());
  ed->Update();
  vtkPolyData* out = ed->GetOutput();
  EXPECT_EQ(vtkArrayDownCast<vtkIntArray>(out->GetFieldData()->GetArray("EditSucceeded"))->GetValue(0), 1);
  int sumAfter = 0;
  EXPECT_EQ(SingularityCount(out, sumAfter), before - 2);
  EXPECT_EQ(sumAfter, sumBefore);
  EXPECT_EQ(sumAfter, 8);
}

TEST(NRoSyDesignFilters, TopologyEditorMoves)
{
  vtkIdType plus, minus;
  auto field = PairField(plus, minus);
  int sumBefore = 0;
  const int before = SingularityCount(field, sumBefore);
  vtkNew<vtkNRoSyTopologyEditor> ed;
  ed->SetInputData(field);
  ed->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  ed->SetOperationToMove();
  ed->SelectByPositionOn();
  ed->SetPositionA(0, 0, 1);
  const Eigen::Vector3d target = Eigen::Vector3d(-0.3, 0.4, 1.0).normalized();
  ed->SetTarget(target.data());
  ed->Update();
  vtkPolyData* out = ed->GetOutput();
  ASSERT_EQ(vtkArrayDownCast<vtkIntArray>(out->GetFieldData()->GetArray("EditSucceeded"))->GetValue(0), 1);
  int sumAfter = 0;
  EXPECT_EQ(SingularityCount(out, sumAfter), before);
  EXPECT_EQ(sumAfter, 8);
  vtkNew<vtkNRoSySingularities> s;
  s->SetInputData(out);
  s->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  s->Update();
  double best = 1e300;
  for (vtkIdType i = 0; i < s->GetOutput()->GetNumberOfPoints(); ++i)
  {
    best = std::min(best, (Eigen::Vector3d(s->GetOutput()->GetPoint(i)) - target).norm());
  }
  EXPECT_LT(best, 0.15); // mean edge length ~0.077: within one triangle
}

TEST(NRoSyDesignFilters, TopologyEditorFailureRestoresInput)
{
  vtkIdType plus, minus;
  auto field = PairField(plus, minus);
  vtkNew<vtkNRoSyTopologyEditor> ed;
  ed->SetInputData(field);
  ed->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  ed->SetRegionToRings();
  ed->SetMinimumRings(0);
  ed->SetMaximumRings(0); // no interior vertex: every attempt fails verification
  ed->SelectByPositionOn();
  ed->SetPositionA(0, 0, 1);
  ed->SetPositionB(Eigen::Vector3d(0.35, 0, 1).normalized().data());
  ed->Update();
  vtkPolyData* out = ed->GetOutput();
  EXPECT_EQ(vtkArrayDownCast<vtkIntArray>(out->GetFieldData()->GetArray("EditSucceeded"))->GetValue(0), 0);
  EXPECT_TRUE(BitIdentical(field->GetPointData()->GetArray("RoSyField"), out->GetPointData()->GetArray("RoSyField")));
}

// Region: the Conley block by default (field data says so), the rings on
// request; Conley only with neighbourhoods too small to isolate the pair
// fails and leaves the field untouched.
TEST(NRoSyDesignFilters, TopologyEditorRegion)
{
  vtkIdType plus, minus;
  auto field = PairField(plus, minus);
  int sumBefore = 0;
  const int before = SingularityCount(field, sumBefore);
  auto run = [&](int region, int maxNeighbourhood) {
    vtkNew<vtkNRoSyTopologyEditor> ed;
    EXPECT_EQ(ed->GetRegion(), vtkNRoSyTopologyEditor::CONLEY_THEN_RINGS);
    ed->SetInputData(field);
    ed->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
    ed->SetRegion(region);
    ed->SetConleyMaximumNeighbourhood(maxNeighbourhood);
    ed->SelectByPositionOn();
    ed->SetPositionA(0, 0, 1);
    ed->SetPositionB(Eigen::Vector3d(0.35, 0, 1).normalized().data());
    ed->Update();
    std::ostringstream os;
    ed->Print(os);
    EXPECT_NE(os.str().find("ConleyMaximumNeighbourhood: " + std::to_string(maxNeighbourhood)), std::string::npos);
    vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
    out->ShallowCopy(ed->GetOutput());
    return out;
  };
  auto intField = [](vtkPolyData* out, const char* name) {
    return vtkArrayDownCast<vtkIntArray>(out->GetFieldData()->GetArray(name))->GetValue(0);
  };
  auto name = [](vtkPolyData* out) {
    return vtkArrayDownCast<vtkStringArray>(out->GetFieldData()->GetAbstractArray("EditRegionName"))->GetValue(0);
  };
  {
    auto out = run(vtkNRoSyTopologyEditor::CONLEY_THEN_RINGS, 8);
    ASSERT_EQ(intField(out, "EditSucceeded"), 1);
    EXPECT_EQ(intField(out, "EditRegionUsed"), vtkNRoSyTopologyEditor::CONLEY);
    EXPECT_EQ(name(out), "Conley");
    EXPECT_GT(intField(out, "EditRegionTriangles"), 0);
    int sumAfter = 0;
    EXPECT_EQ(SingularityCount(out, sumAfter), before - 2);
    EXPECT_EQ(sumAfter, sumBefore);
  }
  {
    auto out = run(vtkNRoSyTopologyEditor::RINGS, 8);
    ASSERT_EQ(intField(out, "EditSucceeded"), 1);
    EXPECT_EQ(intField(out, "EditRegionUsed"), vtkNRoSyTopologyEditor::RINGS);
    EXPECT_EQ(name(out), "Rings");
  }
  {
    // 1-ring neighbourhoods: the thin block's re-solve keeps a singularity.
    auto out = run(vtkNRoSyTopologyEditor::CONLEY, 1);
    EXPECT_EQ(intField(out, "EditSucceeded"), 0);
    EXPECT_EQ(intField(out, "EditRegionUsed"), 0);
    EXPECT_EQ(name(out), "None");
    EXPECT_TRUE(
      BitIdentical(field->GetPointData()->GetArray("RoSyField"), out->GetPointData()->GetArray("RoSyField")));
    // ... and with the rings as fallback the same request succeeds.
    auto fallback = run(vtkNRoSyTopologyEditor::CONLEY_THEN_RINGS, 1);
    EXPECT_EQ(intField(fallback, "EditSucceeded"), 1);
    EXPECT_EQ(intField(fallback, "EditRegionUsed"), vtkNRoSyTopologyEditor::RINGS);
  }
}

TEST(NRoSyDesignFilters, BadInputTopologyEditor)
{
  vtkIdType plus, minus;
  auto field = PairField(plus, minus);
  vtkNew<vtkNRoSyTopologyEditor> ed;
  ed->SetInputData(field);
  ed->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  ed->SetSingularityIds(0, 100000);
  ExpectFailure(ed.Get(), "out of range");
  ed->SetSingularityIds(0, 1);
  ed->SetConleyMinimumNeighbourhood(5);
  ed->SetConleyMaximumNeighbourhood(2);
  ExpectFailure(ed.Get(), "ConleyMinimumNeighbourhood");
  vtkNew<vtkNRoSyTopologyEditor> none;
  none->SetInputData(Mesh(vtkNRoSyMeshSource::SPHERE, 2));
  none->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  ExpectFailure(none.Get(), "N-RoSy topology editor");
}

TEST(NRoSyDesignFilters, GeometryAwareBumpy)
{
  const char* data = std::getenv("TENSORSCOPE_DATA");
  const std::string path = std::string(data ? data : "") + "/meshes/bumpy.off";
  if (!data || !std::ifstream(path))
  {
    GTEST_SKIP() << "no " << path;
  }
  std::string err;
  auto mesh = tensorscope::ReadSurfaceMesh(path, err);
  ASSERT_TRUE(mesh) << err;
  for (int n : { 4, 6 })
  {
    vtkNew<vtkGeometryAwareNRoSy> g;
    g->SetInputData(mesh);
    g->SetOrder(n);
    g->Update();
    vtkFieldData* fd = g->GetOutput()->GetFieldData();
    const int initial = vtkArrayDownCast<vtkIntArray>(fd->GetArray("InitialSingularities"))->GetValue(0);
    const int final = vtkArrayDownCast<vtkIntArray>(fd->GetArray("FinalSingularities"))->GetValue(0);
    EXPECT_LT(final, initial);
    EXPECT_GE(fd->GetArray("MinimumSingularityDistance")->GetComponent(0, 0),
      fd->GetArray("SingularityDistance")->GetComponent(0, 0));
    int sum = 0;
    SingularityCount(g->GetOutput(), sum);
    EXPECT_EQ(sum, 2 * n);
    // Unit length everywhere, the centres of the sampled singular elements
    // too; constraint vectors only at the constrained vertices.
    vtkPointData* pd = g->GetOutput()->GetPointData();
    vtkDataArray* field = pd->GetArray("RoSyField");
    vtkDataArray* cons = pd->GetArray("ConstraintVectors");
    vtkDataArray* mask = pd->GetArray("ConstraintMask");
    ASSERT_TRUE(field && cons && mask);
    for (vtkIdType v = 0; v < field->GetNumberOfTuples(); ++v)
    {
      double f[3], c[3];
      field->GetTuple(v, f);
      cons->GetTuple(v, c);
      ASSERT_NEAR(std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]), 1.0, 1e-12) << "vertex " << v;
      ASSERT_NEAR(std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]), mask->GetComponent(v, 0), 1e-12);
    }
    // Smoothed constraints (default 2) sit some degrees from the raw
    // directions; without smoothing the two deviations are one.
    EXPECT_EQ(g->GetCurvatureTensorSmoothing(), 2);
    ASSERT_NE(fd->GetArray("RawMeanDeviation"), nullptr);
    ASSERT_NE(fd->GetArray("RawConstraintDeviation"), nullptr);
    EXPECT_GT(fd->GetArray("RawConstraintDeviation")->GetComponent(0, 0), 0.5);
    EXPECT_LT(fd->GetArray("MeanDeviation")->GetComponent(0, 0), 10.0);
    g->SetCurvatureTensorSmoothing(0);
    g->Update();
    fd = g->GetOutput()->GetFieldData();
    EXPECT_EQ(fd->GetArray("RawConstraintDeviation")->GetComponent(0, 0), 0.0);
    EXPECT_EQ(fd->GetArray("RawMeanDeviation")->GetComponent(0, 0),
      fd->GetArray("MeanDeviation")->GetComponent(0, 0));
  }
}

// PairSmoothingHolonomy, PairSmoothingCascade and PeriodJumpCancellation
// reach the core: on the cow (N = 4) the smoothing under the true transport
// without the cascade and the period jumps leaves more singular triangles
// (opposite pairs side by side) than the defaults without the period jumps,
// and these more than the defaults; the criteria hold in all three.
TEST(NRoSyDesignFilters, GeometryAwarePairSmoothingOptions)
{
  const char* data = std::getenv("TENSORSCOPE_DATA");
  const std::string path = std::string(data ? data : "") + "/meshes/cow.off";
  if (!data || !std::ifstream(path))
  {
    GTEST_SKIP() << "no " << path;
  }
  std::string err;
  auto mesh = tensorscope::ReadSurfaceMesh(path, err);
  ASSERT_TRUE(mesh) << err;
  int counts[3] = { 0, 0, 0 }; // defaults, no period jumps, none of the three
  for (int config : { 0, 1, 2 })
  {
    vtkNew<vtkGeometryAwareNRoSy> g;
    g->SetInputData(mesh);
    g->SetOrder(4);
    EXPECT_EQ(g->GetPairSmoothingHolonomy(), 3);
    EXPECT_TRUE(g->GetPairSmoothingCascade());
    EXPECT_TRUE(g->GetPeriodJumpCancellation());
    EXPECT_EQ(g->GetPeriodJumpRings(), 5);
    if (config >= 1)
    {
      g->PeriodJumpCancellationOff();
    }
    if (config == 2)
    {
      g->SetPairSmoothingHolonomy(0);
      g->PairSmoothingCascadeOff();
    }
    g->Update();
    vtkFieldData* fd = g->GetOutput()->GetFieldData();
    EXPECT_LT(fd->GetArray("MeanDeviation")->GetComponent(0, 0), 10.0);
    EXPECT_GE(fd->GetArray("MinimumSingularityDistance")->GetComponent(0, 0),
      fd->GetArray("SingularityDistance")->GetComponent(0, 0));
    const int edits = static_cast<int>(fd->GetArray("PeriodJumpCancellations")->GetComponent(0, 0));
    if (config == 0)
    {
      EXPECT_GT(edits, 0);
    }
    else
    {
      EXPECT_EQ(edits, 0);
    }
    int sum = 0;
    counts[config] = SingularityCount(g->GetOutput(), sum);
    EXPECT_EQ(sum, 8);
  }
  std::cout << "cow N = 4 singular triangles: defaults " << counts[0] << ", no period jumps " << counts[1]
            << ", true transport, no cascade, no period jumps " << counts[2] << "\n";
  // (measured: 92, 110 and 128)
  EXPECT_LT(counts[0] + 10, counts[1]);
  EXPECT_LT(counts[1] + 10, counts[2]);
}

TEST(NRoSyDesignFilters, BadInputGeometryAware)
{
  vtkNew<vtkGeometryAwareNRoSy> open;
  open->SetInputData(Mesh(vtkNRoSyMeshSource::PLANE, 6));
  ExpectFailure(open.Get(), "open");
  auto a = Mesh(vtkNRoSyMeshSource::SPHERE, 2);
  vtkNew<vtkTransform> t;
  t->Translate(3, 0, 0);
  vtkNew<vtkTransformPolyDataFilter> tf;
  tf->SetInputData(Mesh(vtkNRoSyMeshSource::SPHERE, 2));
  tf->SetTransform(t);
  vtkNew<vtkAppendPolyData> app;
  app->AddInputData(a);
  app->AddInputConnection(tf->GetOutputPort());
  vtkNew<vtkGeometryAwareNRoSy> two;
  two->SetInputConnection(app->GetOutputPort());
  ExpectFailure(two.Get(), "connected component");
}

// The principal cross field of a torus (vtkCurvatureTensor, N = 4).
vtkSmartPointer<vtkPolyData> TorusCrossField(int order)
{
  vtkNew<vtkCurvatureTensor> c;
  c->SetInputData(Mesh(vtkNRoSyMeshSource::TORUS, 4));
  c->SetOutputRoSyOrder(order);
  c->Update();
  vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(c->GetOutput());
  return out;
}

TEST(NRoSyDesignFilters, HatchingTorus)
{
  vtkNew<vtkNRoSyHatching> h;
  h->SetInputData(TorusCrossField(4));
  h->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  h->SetLightDirection(0.3, 0.5, 1.0);
  h->Update();
  vtkPolyData* out = h->GetOutput();
  ASSERT_GT(out->GetNumberOfCells(), 20);
  auto* family = vtkArrayDownCast<vtkIntArray>(out->GetCellData()->GetArray("Family"));
  auto* meanTone = vtkArrayDownCast<vtkDoubleArray>(out->GetCellData()->GetArray("MeanTone"));
  auto* tone = vtkArrayDownCast<vtkDoubleArray>(out->GetPointData()->GetArray("Tone"));
  ASSERT_TRUE(family && meanTone && tone);
  EXPECT_EQ(tone->GetNumberOfTuples(), out->GetNumberOfPoints());
  int counts[2] = { 0, 0 };
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    const int f = family->GetValue(c);
    ASSERT_TRUE(f == 0 || f == 1);
    ++counts[f];
    // cross hatches live in the dark (tone < CrossThreshold), hatches below white
    EXPECT_LT(meanTone->GetValue(c), f == 1 ? h->GetCrossThreshold() : h->GetWhiteThreshold());
  }
  EXPECT_GT(counts[0], 0);
  EXPECT_GT(counts[1], 0);
  // Without cross hatching: family 0 only, and exactly the same hatches.
  vtkNew<vtkNRoSyHatching> single;
  single->SetInputData(h->GetInput());
  single->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  single->SetLightDirection(0.3, 0.5, 1.0);
  single->CrossHatchingOff();
  single->Update();
  EXPECT_EQ(single->GetOutput()->GetNumberOfCells(), counts[0]);
  EXPECT_EQ(vtkArrayDownCast<vtkIntArray>(out->GetFieldData()->GetArray("RoSyOrder"))->GetValue(0), 4);
}

TEST(NRoSyDesignFilters, BadInputHatching)
{
  vtkNew<vtkNRoSyHatching> none;
  none->SetInputData(Mesh(vtkNRoSyMeshSource::TORUS, 2));
  none->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  ExpectFailure(none.Get(), "N-RoSy hatching");
  auto field = TorusCrossField(4);
  vtkNew<vtkNRoSyHatching> three;
  three->SetInputData(field);
  three->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  three->SetOrder(3);
  ExpectFailure(three.Get(), "2-RoSy or 4-RoSy");
  vtkNew<vtkNRoSyHatching> dark;
  dark->SetInputData(field);
  dark->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  dark->SetLightDirection(0, 0, 0);
  ExpectFailure(dark.Get(), "light direction");
  vtkNew<vtkNRoSyHatching> spacing;
  spacing->SetInputData(field);
  spacing->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  spacing->SetMinimumSeparation(0.2);
  spacing->SetMaximumSeparation(0.1);
  ExpectFailure(spacing.Get(), "exceeds MaximumSeparation");
}

TEST(NRoSyDesignFilters, RemeshingLinesTwoCubes)
{
  vtkNew<vtkGeometryAwareNRoSy> g;
  g->SetInputData(Mesh(vtkNRoSyMeshSource::TWO_CUBES, 3));
  g->SetOrder(4);
  vtkNew<vtkNRoSyRemeshingLines> r;
  r->SetInputConnection(g->GetOutputPort());
  r->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  r->SetSeparationDistance(0.04);
  ASSERT_EQ(tstest::UpdateAndReport(r.Get()), 1);
  vtkPolyData* out = r->GetOutput();
  vtkFieldData* fd = out->GetFieldData();
  const int ns = vtkArrayDownCast<vtkIntArray>(fd->GetArray("NumberOfSingularities"))->GetValue(0);
  const int nsep = vtkArrayDownCast<vtkIntArray>(fd->GetArray("NumberOfSeparatrices"))->GetValue(0);
  EXPECT_GT(ns, 0);
  EXPECT_GE(nsep, ns); // at least one separatrix per singularity
  auto* isSep = vtkArrayDownCast<vtkIntArray>(out->GetCellData()->GetArray("IsSeparatrix"));
  auto* sid = vtkArrayDownCast<vtkIntArray>(out->GetCellData()->GetArray("SingularityId"));
  auto* e0 = vtkArrayDownCast<vtkIntArray>(out->GetCellData()->GetArray("StartEnd"));
  auto* e1 = vtkArrayDownCast<vtkIntArray>(out->GetCellData()->GetArray("EndEnd"));
  ASSERT_TRUE(isSep && sid && e0 && e1);
  std::vector<int> per(ns, 0);
  int regular = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    if (isSep->GetValue(c))
    {
      ASSERT_GE(sid->GetValue(c), 0);
      ASSERT_LT(sid->GetValue(c), ns);
      ++per[sid->GetValue(c)];
    }
    else
    {
      EXPECT_EQ(sid->GetValue(c), -1);
      ++regular;
    }
    // ends: singularity (0), boundary (1) or separation (2)
    EXPECT_LE(e0->GetValue(c), 2);
    EXPECT_LE(e1->GetValue(c), 2);
  }
  EXPECT_GT(regular, 10);
  for (int i = 0; i < ns; ++i)
    EXPECT_GE(per[i], 1) << "singularity " << i;
  // Without separatrices: none flagged.
  r->IncludeSeparatricesOff();
  r->Update();
  EXPECT_EQ(vtkArrayDownCast<vtkIntArray>(r->GetOutput()->GetFieldData()->GetArray("NumberOfSeparatrices"))->GetValue(0), 0);
}

TEST(NRoSyDesignFilters, BadInputRemeshingLines)
{
  vtkNew<vtkNRoSyRemeshingLines> none;
  none->SetInputData(Mesh(vtkNRoSyMeshSource::SPHERE, 2));
  none->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  ExpectFailure(none.Get(), "N-RoSy remeshing lines");
}

} // namespace
