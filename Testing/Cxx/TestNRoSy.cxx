// N-RoSy filters (Filters/NRoSy): procedural meshes, basis fields,
// singularities (Poincare-Hopf on procedural and shared meshes), Platonic
// natural fields, separatrices, streamlines, glyphs and bad input.
#include "tsTestUtilities.h"

#include "tsNRoSyInput.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNRoSyBasisField.h"
#include "vtkNRoSyGlyphs.h"
#include "vtkNRoSyMeshSource.h"
#include "vtkNRoSySeparatrices.h"
#include "vtkNRoSySingularities.h"
#include "vtkNRoSyStreamlines.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

namespace
{
vtkSmartPointer<vtkPolyData> Mesh(int type, int resolution)
{
  vtkNew<vtkNRoSyMeshSource> src;
  src->SetMeshType(type);
  src->SetResolution(resolution);
  src->Update();
  return src->GetOutput();
}

// A smooth 3D vector field on the points, as array "V".
void AddSmoothVectors(vtkPolyData* mesh, double phase)
{
  vtkNew<vtkDoubleArray> v;
  v->SetName("V");
  v->SetNumberOfComponents(3);
  double b[6];
  mesh->GetBounds(b);
  const double s = 4.0 / std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    const double x = s * p[0], y = s * p[1], z = s * p[2];
    v->InsertNextTuple3(std::sin(y + phase) + 0.3 * z, std::cos(1.3 * z - phase) - 0.2 * x, std::sin(0.7 * x + 2 * phase));
  }
  mesh->GetPointData()->AddArray(v);
}

int FieldInt(vtkDataObject* d, const char* name)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(d->GetFieldData()->GetAbstractArray(name));
  return a ? static_cast<int>(a->GetTuple1(0)) : -9999;
}

vtkSmartPointer<vtkPolyData> Singularities(vtkPolyData* mesh, const char* array, int order)
{
  vtkNew<vtkNRoSySingularities> f;
  f->SetInputData(mesh);
  f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, array);
  f->SetOrder(order);
  EXPECT_EQ(tstest::UpdateAndReport(f), 1);
  return f->GetOutput();
}
} // namespace

TEST(NRoSyFilters, MeshSourceEulerCharacteristics)
{
  const int chi[] = { 1, 1, 2, 0, -2, 2, 2, 2, 2, 2, 2 };
  for (int type = vtkNRoSyMeshSource::PLANE; type <= vtkNRoSyMeshSource::DODECAHEDRON; ++type)
  {
    auto m = Mesh(type, 2);
    EXPECT_GT(m->GetNumberOfPolys(), 0) << vtkNRoSyMeshSource::GetMeshTypeName(type);
    EXPECT_EQ(FieldInt(m, "EulerCharacteristic"), chi[type]) << vtkNRoSyMeshSource::GetMeshTypeName(type);
  }
}

TEST(NRoSyFilters, PoincareHopfProceduralProjected)
{
  vtkSMPTools::SetBackend("STDThread");
  for (int type : { vtkNRoSyMeshSource::SPHERE, vtkNRoSyMeshSource::TORUS, vtkNRoSyMeshSource::GENUS2,
         vtkNRoSyMeshSource::TWO_CUBES })
  {
    auto m = Mesh(type, 3);
    AddSmoothVectors(m, 0.4);
    const int chi = FieldInt(m, "EulerCharacteristic");
    for (int n = 1; n <= 6; ++n)
    {
      vtkNew<vtkNRoSyBasisField> proj;
      proj->SetInputData(m);
      proj->SetModeToProject();
      proj->SetOrder(n);
      proj->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "V");
      ASSERT_EQ(tstest::UpdateAndReport(proj), 1);
      auto s = Singularities(vtkPolyData::SafeDownCast(proj->GetOutput()), "RoSyField", 0);
      EXPECT_EQ(FieldInt(s, "IndexNumeratorSum"), n * chi) << vtkNRoSyMeshSource::GetMeshTypeName(type) << " N=" << n;
      EXPECT_EQ(FieldInt(s, "EulerCharacteristic"), chi);
      EXPECT_EQ(FieldInt(s, "RoSyOrder"), n);
      vtkDataArray* idx = s->GetPointData()->GetArray("Index");
      vtkDataArray* num = s->GetPointData()->GetArray("IndexNumerator");
      ASSERT_NE(idx, nullptr);
      for (vtkIdType i = 0; i < s->GetNumberOfPoints(); ++i)
        EXPECT_DOUBLE_EQ(idx->GetTuple1(i), num->GetTuple1(i) / n);
    }
  }
}

TEST(NRoSyFilters, TensorProjectionSphere)
{
  auto m = Mesh(vtkNRoSyMeshSource::SPHERE, 3);
  vtkNew<vtkDoubleArray> t;
  t->SetName("T");
  t->SetNumberOfComponents(6);
  for (vtkIdType i = 0; i < m->GetNumberOfPoints(); ++i)
  {
    double p[3];
    m->GetPoint(i, p);
    t->InsertNextTuple6(p[0], 2 * p[1] * p[1], -p[2], 0.5 * p[0] * p[1], 0.3, p[2] * p[0]);
  }
  m->GetPointData()->AddArray(t);
  for (int n : { 2, 4 })
  {
    vtkNew<vtkNRoSyBasisField> proj;
    proj->SetInputData(m);
    proj->SetModeToProject();
    proj->SetOrder(n);
    proj->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "T");
    ASSERT_EQ(tstest::UpdateAndReport(proj), 1);
    auto s = Singularities(vtkPolyData::SafeDownCast(proj->GetOutput()), "RoSyField", 0);
    EXPECT_EQ(FieldInt(s, "IndexNumeratorSum"), 2 * n);
    EXPECT_GT(s->GetNumberOfPoints(), 0);
  }
}

TEST(NRoSyFilters, PlatonicNaturalFields)
{
  const int corners[] = { 4, 8, 6, 12, 20 };
  for (int type = vtkNRoSyMeshSource::TETRAHEDRON; type <= vtkNRoSyMeshSource::DODECAHEDRON; ++type)
  {
    auto m = Mesh(type, 2);
    const int n = FieldInt(m, "RoSyOrder");
    auto s = Singularities(m, "NaturalField", 0);
    ASSERT_EQ(s->GetNumberOfPoints(), corners[type - vtkNRoSyMeshSource::TETRAHEDRON]);
    vtkDataArray* idx = s->GetPointData()->GetArray("Index");
    vtkDataArray* tri = s->GetPointData()->GetArray("TriangleId");
    const int nc = corners[type - vtkNRoSyMeshSource::TETRAHEDRON];
    std::vector<int> hits(nc, 0);
    for (vtkIdType i = 0; i < s->GetNumberOfPoints(); ++i)
    {
      EXPECT_DOUBLE_EQ(idx->GetTuple1(i), 1.0 / n);
      // The singular triangle touches a corner (the corners are the source's
      // first points); every corner has one.
      vtkIdType npts;
      const vtkIdType* pts;
      m->GetCellPoints(static_cast<vtkIdType>(tri->GetTuple1(i)), npts, pts);
      for (vtkIdType k = 0; k < npts; ++k)
        if (pts[k] < nc)
          ++hits[pts[k]];
    }
    for (int h : hits)
      EXPECT_EQ(h, 1);
    EXPECT_EQ(FieldInt(s, "IndexNumeratorSum"), 2 * n);
  }
}

TEST(NRoSyFilters, BasisFieldAndSeparatrices)
{
  vtkSMPTools::SetBackend("STDThread");
  auto plane = Mesh(vtkNRoSyMeshSource::PLANE, 40);
  for (int n = 1; n <= 6; ++n)
  {
    vtkNew<vtkNRoSyBasisField> design;
    design->SetInputData(plane);
    design->SetOrder(n);
    design->AddElement(0.11, -0.07, -1, 0.3, 0.5);
    ASSERT_EQ(tstest::UpdateAndReport(design), 1);
    auto field = vtkPolyData::SafeDownCast(design->GetOutput());
    auto s = Singularities(field, "RoSyField", 0);
    ASSERT_EQ(s->GetNumberOfPoints(), 1) << n;
    double p[3];
    s->GetPoint(0, p);
    EXPECT_LT(std::hypot(p[0] - 0.11, p[1] + 0.07), 0.05);
    EXPECT_DOUBLE_EQ(s->GetPointData()->GetArray("Index")->GetTuple1(0), -1.0 / n);
    EXPECT_EQ(s->GetPointData()->GetArray("Sign")->GetTuple1(0), -1);

    vtkNew<vtkNRoSySeparatrices> sep;
    sep->SetInputData(field);
    sep->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
    ASSERT_EQ(tstest::UpdateAndReport(sep), 1);
    vtkPolyData* lines = sep->GetOutput();
    // A first-order negative singularity: N + 1 separatrices (N + 1
    // outgoing and N + 1 incoming for odd N).
    EXPECT_EQ(lines->GetNumberOfLines(), n % 2 ? 2 * (n + 1) : n + 1) << n;
    vtkDataArray* in = lines->GetCellData()->GetArray("Incoming");
    int incoming = 0;
    for (vtkIdType c = 0; c < lines->GetNumberOfLines(); ++c)
      incoming += static_cast<int>(in->GetTuple1(c));
    EXPECT_EQ(incoming, n % 2 ? n + 1 : 0);
    EXPECT_EQ(FieldInt(lines, "RoSyOrder"), n);
    EXPECT_GT(lines->GetNumberOfPoints(), 10 * lines->GetNumberOfLines());
  }
}

TEST(NRoSyFilters, StreamlinesAndGlyphs)
{
  auto sphere = Mesh(vtkNRoSyMeshSource::SPHERE, 3);
  AddSmoothVectors(sphere, 0.1);
  vtkNew<vtkNRoSyBasisField> proj;
  proj->SetInputData(sphere);
  proj->SetModeToProject();
  proj->SetOrder(4);
  proj->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "V");
  proj->Update();
  vtkNew<vtkNRoSyStreamlines> even;
  even->SetInputConnection(proj->GetOutputPort());
  even->SetSeparationDistance(0.08);
  ASSERT_EQ(tstest::UpdateAndReport(even), 1);
  EXPECT_GT(even->GetOutput()->GetNumberOfLines(), 10);
  for (vtkIdType i = 0; i < even->GetOutput()->GetNumberOfPoints(); i += 7)
  {
    double p[3];
    even->GetOutput()->GetPoint(i, p);
    EXPECT_NEAR(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), 1.0, 0.01);
  }
  // Seeded: two families (N/2) per seed.
  vtkNew<vtkPolyData> seeds;
  vtkNew<vtkPoints> sp;
  sp->InsertNextPoint(1, 0, 0);
  sp->InsertNextPoint(0, 0.7, 0.7);
  seeds->SetPoints(sp);
  vtkNew<vtkNRoSyStreamlines> seeded;
  seeded->SetInputConnection(proj->GetOutputPort());
  seeded->SetInputData(1, seeds);
  ASSERT_EQ(tstest::UpdateAndReport(seeded), 1);
  EXPECT_EQ(seeded->GetOutput()->GetNumberOfLines(), 4);

  vtkNew<vtkNRoSyGlyphs> glyphs;
  glyphs->SetInputConnection(proj->GetOutputPort());
  glyphs->ArrowsOff();
  ASSERT_EQ(tstest::UpdateAndReport(glyphs), 1);
  EXPECT_EQ(glyphs->GetOutput()->GetNumberOfLines(), 4 * sphere->GetNumberOfPoints());
}

// Poincare-Hopf on the shared meshes (Euler characteristics from their
// README), N = 1..6; the open chipped torus is processed (boundary
// reported).
TEST(NRoSyFilters, SharedMeshes)
{
  const char* data = std::getenv("TENSORSCOPE_DATA");
  const std::string dir = data ? std::string(data) + "/meshes/" : std::string();
  std::string error;
  if (dir.empty() || !tensorscope::ReadSurfaceMesh(dir + "sphere.obj", error))
  {
    GTEST_SKIP() << "shared meshes not found (TENSORSCOPE_DATA)";
  }
  vtkSMPTools::SetBackend("STDThread");
  const std::pair<const char*, int> meshes[] = { { "sphere.obj", 2 }, { "bumpy.off", 2 }, { "bunny.off", 2 },
    { "cow.off", 2 }, { "fandisk.off", 2 }, { "torus.obj", 0 }, { "rocker-arm2500.obj", 0 }, { "eight.off", -2 } };
  for (const auto& [name, chi] : meshes)
  {
    auto mesh = tensorscope::ReadSurfaceMesh(dir + name, error);
    ASSERT_NE(mesh, nullptr) << error;
    AddSmoothVectors(mesh, 0.7);
    for (int n = 1; n <= 6; ++n)
    {
      vtkNew<vtkNRoSyBasisField> proj;
      proj->SetInputData(mesh);
      proj->SetModeToProject();
      proj->SetOrder(n);
      proj->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "V");
      ASSERT_EQ(tstest::UpdateAndReport(proj), 1) << name;
      auto s = Singularities(vtkPolyData::SafeDownCast(proj->GetOutput()), "RoSyField", 0);
      EXPECT_EQ(FieldInt(s, "EulerCharacteristic"), chi) << name;
      EXPECT_EQ(FieldInt(s, "BoundaryEdges"), 0) << name;
      EXPECT_EQ(FieldInt(s, "TransportEulerCharacteristic"), chi) << name;
      EXPECT_EQ(FieldInt(s, "IndexNumeratorSum"), n * chi) << name << " N=" << n;
    }
  }
  auto chipped = tensorscope::ReadSurfaceMesh(dir + "chipped-torus.obj", error);
  ASSERT_NE(chipped, nullptr) << error;
  AddSmoothVectors(chipped, 0.2);
  auto s = Singularities(chipped, "V", 4);
  EXPECT_EQ(FieldInt(s, "EulerCharacteristic"), -1);
  EXPECT_EQ(FieldInt(s, "BoundaryEdges"), 20);
}

namespace
{
template <typename Filter>
void ExpectNRoSyFailure(vtkPolyData* input, const char* array, int order, const std::string& expected)
{
  vtkNew<Filter> f;
  tstest::ErrorObserver errors;
  errors.Watch(f);
  errors.Watch(f->GetExecutive());
  f->SetInputData(input);
  f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, array);
  f->SetOrder(order);
  EXPECT_EQ(tstest::UpdateAndReport(f), 0) << expected;
  EXPECT_TRUE(errors.Contains(expected)) << "wanted '" << expected << "' in: " << errors.All();
  EXPECT_EQ(f->GetOutput()->GetNumberOfPoints(), 0) << "partial output";
}

template <typename Filter>
void ExpectAllFail(vtkPolyData* input, const char* array, int order, const std::string& expected)
{
  ExpectNRoSyFailure<vtkNRoSySingularities>(input, array, order, expected);
  ExpectNRoSyFailure<vtkNRoSySeparatrices>(input, array, order, expected);
  ExpectNRoSyFailure<vtkNRoSyStreamlines>(input, array, order, expected);
  ExpectNRoSyFailure<vtkNRoSyGlyphs>(input, array, order, expected);
  (void)sizeof(Filter);
}

vtkSmartPointer<vtkPolyData> WithVectors(vtkSmartPointer<vtkPolyData> m)
{
  AddSmoothVectors(m, 0.0);
  return m;
}
} // namespace

TEST(NRoSyFilters, BadInputNonTriangleCells)
{
  vtkNew<vtkPolyData> quad;
  vtkNew<vtkPoints> p;
  p->InsertNextPoint(0, 0, 0);
  p->InsertNextPoint(1, 0, 0);
  p->InsertNextPoint(1, 1, 0);
  p->InsertNextPoint(0, 1, 0);
  quad->SetPoints(p);
  vtkNew<vtkCellArray> polys;
  const vtkIdType ids[4] = { 0, 1, 2, 3 };
  polys->InsertNextCell(4, ids);
  quad->SetPolys(polys);
  auto q = WithVectors(quad.GetPointer());
  ExpectAllFail<int>(q, "V", 4, "cell 0 has 4 points");
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(2, ids);
  auto withLine = vtkSmartPointer<vtkPolyData>::New();
  withLine->DeepCopy(q);
  withLine->SetLines(lines);
  ExpectAllFail<int>(withLine, "V", 4, "line");
}

TEST(NRoSyFilters, BadInputNonManifoldAndDegenerate)
{
  vtkNew<vtkPolyData> fin;
  vtkNew<vtkPoints> p;
  p->InsertNextPoint(0, 0, 0);
  p->InsertNextPoint(1, 0, 0);
  p->InsertNextPoint(0, 1, 0);
  p->InsertNextPoint(0, -1, 0);
  p->InsertNextPoint(0, 0, 1);
  fin->SetPoints(p);
  vtkNew<vtkCellArray> polys;
  const vtkIdType t0[3] = { 0, 1, 2 }, t1[3] = { 1, 0, 3 }, t2[3] = { 0, 1, 4 };
  polys->InsertNextCell(3, t0);
  polys->InsertNextCell(3, t1);
  polys->InsertNextCell(3, t2);
  fin->SetPolys(polys);
  ExpectAllFail<int>(WithVectors(fin.GetPointer()), "V", 4, "not manifold");

  vtkNew<vtkPolyData> flat;
  vtkNew<vtkPoints> q;
  q->InsertNextPoint(0, 0, 0);
  q->InsertNextPoint(1, 0, 0);
  q->InsertNextPoint(2, 0, 0);
  flat->SetPoints(q);
  vtkNew<vtkCellArray> one;
  one->InsertNextCell(3, t0);
  flat->SetPolys(one);
  ExpectAllFail<int>(WithVectors(flat.GetPointer()), "V", 4, "degenerate");
}

TEST(NRoSyFilters, BadInputOrderAndArrays)
{
  auto sphere = WithVectors(Mesh(vtkNRoSyMeshSource::SPHERE, 1));
  ExpectAllFail<int>(sphere, "V", -2, "must be at least 1");
  ExpectAllFail<int>(sphere, "V", 0, "no field data \"RoSyOrder\"");
  ExpectAllFail<int>(sphere, "Missing", 4, "Missing");
  vtkNew<vtkDoubleArray> two;
  two->SetName("Two");
  two->SetNumberOfComponents(2);
  two->SetNumberOfTuples(sphere->GetNumberOfPoints());
  two->Fill(1.0);
  sphere->GetPointData()->AddArray(two);
  ExpectAllFail<int>(sphere, "Two", 4, "2 components");
  auto nan = vtkSmartPointer<vtkPolyData>::New();
  nan->DeepCopy(sphere);
  nan->GetPointData()->GetArray("V")->SetComponent(3, 1, std::nan(""));
  ExpectAllFail<int>(nan, "V", 4, "NaN or Inf");
  vtkNew<vtkPolyData> empty;
  ExpectAllFail<int>(empty, "V", 4, "no points");

  // Basis field: N <= 0, no elements.
  vtkNew<vtkNRoSyBasisField> design;
  tstest::ErrorObserver errors;
  errors.Watch(design);
  errors.Watch(design->GetExecutive());
  design->SetInputData(sphere);
  design->SetOrder(0);
  design->AddElement(0, 0, 1, 0, 1);
  EXPECT_EQ(tstest::UpdateAndReport(design), 0);
  EXPECT_TRUE(errors.Contains("must be at least 1"));
  design->SetOrder(2);
  design->RemoveAllElements();
  EXPECT_EQ(tstest::UpdateAndReport(design), 0);
  EXPECT_TRUE(errors.Contains("no design elements"));
}

// Zero vectors: documented handling (angle 0, counted), the sum stays exact.
TEST(NRoSyFilters, ZeroVectorsAreCounted)
{
  auto sphere = WithVectors(Mesh(vtkNRoSyMeshSource::SPHERE, 2));
  vtkDataArray* v = sphere->GetPointData()->GetArray("V");
  for (vtkIdType i = 0; i < 10; ++i)
    v->SetTuple3(i * 7, 0, 0, 0);
  vtkNew<vtkNRoSySingularities> f;
  f->SetInputData(sphere);
  f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "V");
  f->SetOrder(3);
  f->GlobalWarningDisplayOff();
  ASSERT_EQ(tstest::UpdateAndReport(f), 1);
  EXPECT_EQ(FieldInt(f->GetOutput(), "ZeroVectors"), 10);
  EXPECT_EQ(FieldInt(f->GetOutput(), "IndexNumeratorSum"), 6);
}

// The prepared mesh is reused while the surface is unchanged: a new field on
// the same points and triangles, then moved points, give what a fresh
// filter gives.
TEST(NRoSyFilters, PreparedMeshIsReusedOnlyForTheSameSurface)
{
  auto sphere = WithVectors(Mesh(vtkNRoSyMeshSource::SPHERE, 3));
  vtkNew<vtkNRoSySingularities> reused;
  reused->SetInputData(sphere);
  reused->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "V");
  reused->SetOrder(2);
  ASSERT_EQ(tstest::UpdateAndReport(reused), 1);
  auto compare = [&](const char* what) {
    auto fresh = Singularities(sphere, "V", 2);
    vtkPolyData* a = reused->GetOutput();
    ASSERT_EQ(a->GetNumberOfPoints(), fresh->GetNumberOfPoints()) << what;
    for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
    {
      double p[3], q[3];
      a->GetPoint(i, p);
      fresh->GetPoint(i, q);
      EXPECT_EQ(p[0], q[0]) << what;
      EXPECT_EQ(p[1], q[1]) << what;
      EXPECT_EQ(p[2], q[2]) << what;
    }
    EXPECT_EQ(FieldInt(a, "IndexNumeratorSum"), 4) << what;
  };
  compare("first run");
  vtkDataArray* v = sphere->GetPointData()->GetArray("V");
  for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i)
  {
    double t[3];
    v->GetTuple(i, t);
    v->SetTuple3(i, t[1], -t[0] + 0.3, t[2]);
  }
  v->Modified();
  ASSERT_EQ(tstest::UpdateAndReport(reused), 1);
  compare("new field");
  vtkPoints* pts = sphere->GetPoints();
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pts->GetPoint(i, p);
    pts->SetPoint(i, 1.5 * p[0], p[1], 0.7 * p[2]);
  }
  pts->Modified();
  ASSERT_EQ(tstest::UpdateAndReport(reused), 1);
  compare("moved points");
}

// The streamline and glyph filters keep their prepared surface too: after
// the points move, a second run gives what fresh filters give.
TEST(NRoSyFilters, StreamlinesAndGlyphsFollowAMovedSurface)
{
  auto sphere = Mesh(vtkNRoSyMeshSource::SPHERE, 3);
  AddSmoothVectors(sphere, 0.1);
  sphere->GetPointData()->SetActiveVectors("V");
  auto lines = [&](vtkPolyDataAlgorithm* f) {
    f->SetInputData(sphere);
    return tstest::UpdateAndReport(f);
  };
  vtkNew<vtkNRoSyStreamlines> streamlines;
  streamlines->SetOrder(4);
  streamlines->EvenlySpacedOn();
  streamlines->SetSeparationDistance(0.1);
  vtkNew<vtkNRoSyGlyphs> glyphs;
  glyphs->SetOrder(4);
  ASSERT_EQ(lines(streamlines), 1);
  ASSERT_EQ(lines(glyphs), 1);
  vtkPoints* pts = sphere->GetPoints();
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pts->GetPoint(i, p);
    pts->SetPoint(i, 1.5 * p[0], p[1], 0.7 * p[2]);
  }
  pts->Modified();
  ASSERT_EQ(tstest::UpdateAndReport(streamlines), 1);
  ASSERT_EQ(tstest::UpdateAndReport(glyphs), 1);
  vtkNew<vtkNRoSyStreamlines> freshStreamlines;
  freshStreamlines->SetOrder(4);
  freshStreamlines->EvenlySpacedOn();
  freshStreamlines->SetSeparationDistance(0.1);
  vtkNew<vtkNRoSyGlyphs> freshGlyphs;
  freshGlyphs->SetOrder(4);
  ASSERT_EQ(lines(freshStreamlines), 1);
  ASSERT_EQ(lines(freshGlyphs), 1);
  for (auto pair : { std::make_pair(streamlines->GetOutput(), freshStreamlines->GetOutput()),
         std::make_pair(glyphs->GetOutput(), freshGlyphs->GetOutput()) })
  {
    vtkPolyData* a = pair.first;
    vtkPolyData* b = pair.second;
    ASSERT_GT(a->GetNumberOfPoints(), 100);
    ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
    double worst = 0.0;
    bool stretched = false;
    for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
    {
      double p[3], q[3];
      a->GetPoint(i, p);
      b->GetPoint(i, q);
      worst = std::max({ worst, std::abs(p[0] - q[0]), std::abs(p[1] - q[1]), std::abs(p[2] - q[2]) });
      stretched = stretched || std::abs(p[0]) > 1.1;
    }
    EXPECT_EQ(worst, 0.0);
    EXPECT_TRUE(stretched); // the moved surface, not the cached one
  }
}
