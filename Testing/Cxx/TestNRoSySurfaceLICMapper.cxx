// vtkNRoSySurfaceLICMapper (issue #9, thesis 4.1.3): documented defaults,
// clamps, PrintSelf of every property, and bad input (an error each,
// nothing painted, no crash; then a valid field paints, so the checks can
// fail). The rendering cases need an X display (xvfb-run) and skip without.
#include "tsTestUtilities.h"
#include "vtkNRoSyMeshSource.h"
#include "vtkNRoSySurfaceLICMapper.h"

#include "vtkActor.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>

namespace
{
/// The sphere of vtkNRoSyMeshSource with the member array "member":
/// @p vector(p) per point (the rotation about z by default).
vtkSmartPointer<vtkPolyData> Sphere(const std::function<void(const double*, double*)>& vector, int components = 3)
{
  vtkNew<vtkNRoSyMeshSource> src;
  src->SetMeshType(vtkNRoSyMeshSource::SPHERE);
  src->SetResolution(3);
  src->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(src->GetOutput());
  vtkNew<vtkDoubleArray> a;
  a->SetName("member");
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3], v[3] = { 0, 0, 0 };
    mesh->GetPoint(i, p);
    vector(p, v);
    for (int c = 0; c < components; ++c)
      a->SetComponent(i, c, v[c]);
  }
  mesh->GetPointData()->AddArray(a);
  return mesh;
}

void Rotation(const double* p, double* v)
{
  v[0] = -p[1] + 0.3 * p[2];
  v[1] = p[0];
  v[2] = -0.3 * p[0];
}

struct Render
{
  bool Painted = false;
  int Members = 0;
  int Passes = 0;
  std::string Errors;
};

/// One 96^2 off-screen render of @p mesh with the mapper set up by @p setup,
/// in @p shared when given (one X connection for many renders: opening a
/// dozen windows in quick succession failed now and then on a loaded
/// machine), else in a window of its own.
Render Draw(vtkPolyData* mesh, const std::function<void(vtkNRoSySurfaceLICMapper*)>& setup,
  vtkRenderWindow* shared = nullptr)
{
  vtkSmartPointer<vtkRenderWindow> window = shared;
  if (!window)
  {
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(96, 96);
  }
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkNRoSySurfaceLICMapper> mapper;
  tstest::ErrorObserver errors;
  errors.Watch(mapper);
  mapper->SetInputData(mesh);
  mapper->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "member");
  mapper->SetOrder(4);
  mapper->SetKernelLength(6.0);
  setup(mapper);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  renderer->ResetCamera();
  window->Render();
  Render r;
  r.Painted = mapper->GetLastRenderPainted();
  r.Members = mapper->GetNumberOfMemberFields();
  r.Passes = mapper->GetNumberOfLICPasses();
  r.Errors = errors.All();
  window->RemoveRenderer(renderer);
  if (!shared)
  {
    window->Finalize();
  }
  return r;
}

bool HaveDisplay()
{
  const char* d = std::getenv("DISPLAY");
  return d && *d;
}
} // namespace

TEST(NRoSySurfaceLICMapper, Defaults)
{
  vtkNew<vtkNRoSySurfaceLICMapper> m;
  EXPECT_EQ(m->GetOrder(), 0);
  EXPECT_DOUBLE_EQ(m->GetKernelLength(), 20.0);
  EXPECT_DOUBLE_EQ(m->GetStepSize(), 0.5);
  EXPECT_EQ(m->GetNoiseTextureSize(), 0);
  EXPECT_EQ(m->GetNoiseSeed(), 1);
  EXPECT_TRUE(m->GetContrastCorrection());
  EXPECT_DOUBLE_EQ(m->GetContrastEnhancement(), 1.4);
  EXPECT_TRUE(m->GetLighting());
  EXPECT_FALSE(m->GetNaiveLIC());
  EXPECT_EQ(m->GetNumberOfMemberFields(), 0);
  EXPECT_EQ(m->GetNumberOfLICPasses(), 0);
  EXPECT_FALSE(m->GetLastRenderPainted());
  EXPECT_EQ(m->GetLastSurfacePixels(), 0);
}

TEST(NRoSySurfaceLICMapper, Clamps)
{
  vtkNew<vtkNRoSySurfaceLICMapper> m;
  m->SetKernelLength(-3.0);
  EXPECT_DOUBLE_EQ(m->GetKernelLength(), 0.0);
  m->SetStepSize(0.0);
  EXPECT_DOUBLE_EQ(m->GetStepSize(), 0.01);
  m->SetStepSize(1000.0);
  EXPECT_DOUBLE_EQ(m->GetStepSize(), 100.0);
  m->SetNoiseTextureSize(-5);
  EXPECT_EQ(m->GetNoiseTextureSize(), 0);
  m->SetNoiseTextureSize(100000);
  EXPECT_EQ(m->GetNoiseTextureSize(), 8192);
  m->SetContrastEnhancement(-1.0);
  EXPECT_DOUBLE_EQ(m->GetContrastEnhancement(), 0.0);
  m->NaiveLICOn();
  m->LightingOff();
  m->ContrastCorrectionOff();
  EXPECT_TRUE(m->GetNaiveLIC());
  EXPECT_FALSE(m->GetLighting());
  EXPECT_FALSE(m->GetContrastCorrection());
}

TEST(NRoSySurfaceLICMapper, PrintSelfPrintsEveryProperty)
{
  vtkNew<vtkNRoSySurfaceLICMapper> m;
  m->SetOrder(6);
  m->SetKernelLength(33.0);
  m->SetNoiseSeed(77);
  m->NaiveLICOn();
  std::ostringstream os;
  m->Print(os);
  const std::string text = os.str();
  for (const char* p : { "Order: 6", "KernelLength: 33", "StepSize: 0.5", "NoiseTextureSize: 0", "NoiseSeed: 77",
         "ContrastCorrection: On", "ContrastEnhancement: 1.4", "Lighting: On", "NaiveLIC: On",
         "NumberOfMemberFields: 0", "NumberOfLICPasses: 0", "LastRenderPainted: 0", "LastMean:",
         "LastSurfacePixels: 0" })
  {
    EXPECT_NE(text.find(p), std::string::npos) << "PrintSelf lacks \"" << p << "\"";
  }
}

TEST(NRoSySurfaceLICMapper, BadInput)
{
  if (!HaveDisplay())
    GTEST_SKIP() << "no X display (run under xvfb-run -a)";
  const auto none = [](vtkNRoSySurfaceLICMapper*) {};
  struct Case
  {
    const char* What;
    vtkSmartPointer<vtkPolyData> Mesh;
    std::function<void(vtkNRoSySurfaceLICMapper*)> Setup;
    const char* Message;
  };
  auto noArray = Sphere(Rotation);
  noArray->GetPointData()->RemoveArray("member");
  auto twoComponents = Sphere(Rotation, 2);
  auto zero = Sphere([](const double*, double* v) { v[0] = v[1] = v[2] = 0.0; });
  auto nan = Sphere([](const double* p, double* v) {
    Rotation(p, v);
    if (p[2] > 0.5)
      v[0] = std::nan("");
  });
  auto cellArray = Sphere(Rotation);
  {
    vtkNew<vtkDoubleArray> c;
    c->SetName("member");
    c->SetNumberOfComponents(3);
    c->SetNumberOfTuples(cellArray->GetNumberOfCells());
    c->Fill(1.0);
    cellArray->GetPointData()->RemoveArray("member");
    cellArray->GetCellData()->AddArray(c);
  }
  auto pointsOnly = Sphere(Rotation);
  pointsOnly->SetPolys(nullptr);
  const Case cases[] = {
    { "no array", noArray, none, "no member-vector array" },
    { "2 components", twoComponents, none, "components" },
    { "cell array", cellArray,
      [](vtkNRoSySurfaceLICMapper* m) {
        m->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS, "member");
      },
      "must be a point array" },
    { "N = 0 without RoSyOrder", Sphere(Rotation), [](vtkNRoSySurfaceLICMapper* m) { m->SetOrder(0); }, "" },
    { "N = -2", Sphere(Rotation), [](vtkNRoSySurfaceLICMapper* m) { m->SetOrder(-2); }, "" },
    { "zero field", zero, none, "is zero" },
    { "NaN field", nan, none, "non-finite" },
  };
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(96, 96);
  for (const Case& c : cases)
  {
    const Render r = Draw(c.Mesh, c.Setup, window);
    EXPECT_FALSE(r.Painted) << c.What;
    EXPECT_FALSE(r.Errors.empty()) << c.What << ": no error";
    EXPECT_NE(r.Errors.find(c.Message), std::string::npos) << c.What << ": " << r.Errors;
  }
  // An empty mesh and points without triangles: VTK's polydata mapper skips
  // them before this mapper runs (no error, as for any VTK mapper); nothing
  // painted, no crash.
  EXPECT_FALSE(Draw(vtkSmartPointer<vtkPolyData>::New(), none, window).Painted);
  EXPECT_FALSE(Draw(pointsOnly, none, window).Painted);

  // The same mesh with a valid field paints: M = 2, 2M LIC passes, no error;
  // N = 0 takes field data RoSyOrder.
  const Render good = Draw(Sphere(Rotation), none, window);
  EXPECT_TRUE(good.Painted) << good.Errors;
  EXPECT_TRUE(good.Errors.empty()) << good.Errors;
  EXPECT_EQ(good.Members, 2);
  EXPECT_EQ(good.Passes, 4);
  auto withOrder = Sphere(Rotation);
  vtkNew<vtkIntArray> order;
  order->SetName("RoSyOrder");
  order->InsertNextValue(3);
  withOrder->GetFieldData()->AddArray(order);
  const Render three =
    Draw(withOrder, [](vtkNRoSySurfaceLICMapper* m) { m->SetOrder(0); }, window);
  EXPECT_TRUE(three.Painted) << three.Errors;
  EXPECT_EQ(three.Members, 3);
  EXPECT_EQ(three.Passes, 6);
  const Render naive =
    Draw(Sphere(Rotation), [](vtkNRoSySurfaceLICMapper* m) { m->NaiveLICOn(); }, window);
  EXPECT_TRUE(naive.Painted) << naive.Errors;
  EXPECT_EQ(naive.Passes, 1);
  window->Finalize();
}
