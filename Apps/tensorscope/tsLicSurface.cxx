#include "tsLicSurface.h"
#include "tsRoSyJob.h"

#include "tsNRoSyInput.h"
#include "vtkNRoSyBasisField.h"
#include "vtkNRoSyMeshSource.h"
#include "vtkNRoSySurfaceLICMapper.h"
#include "vtkNRoSySurfaceLICOverlays.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"
#include "vtkWindowToImageFilter.h"
#include "vtksys/SystemTools.hxx"

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace tensorscope::cli
{
namespace
{
int Fail(const std::string& message)
{
  std::cerr << "tensorscope lic --surface: " << message << "\n";
  return 1;
}

int FieldInt(vtkDataObject* d, const char* name)
{
  vtkDataArray* a = d->GetFieldData() ? d->GetFieldData()->GetArray(name) : nullptr;
  return a && a->GetNumberOfTuples() > 0 ? static_cast<int>(a->GetTuple1(0)) : 0;
}

int DefaultResolution(int type)
{
  switch (type)
  {
    case vtkNRoSyMeshSource::SPHERE:
      return 4;
    case vtkNRoSyMeshSource::TORUS:
      return 24;
    case vtkNRoSyMeshSource::PLANE:
      return 64;
    default:
      return 3;
  }
}

/// A 3D vector field projected onto the tangent planes by
/// vtkNRoSyBasisField: on the sphere the rotation about (0.3, 0.2, 1) (two
/// singularities of index +1), on the torus the ring direction turning twice
/// about the normal along the ring (no singularity), on mesh files a
/// constant direction, else the smooth field of `tensorscope rosy --field
/// smooth`.
vtkSmartPointer<vtkPolyData> ProjectedField(vtkPolyData* mesh, int type, int n)
{
  vtkNew<vtkDoubleArray> v;
  v->SetName("SmoothVectors");
  v->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    if (type == vtkNRoSyMeshSource::SPHERE)
      v->InsertNextTuple3(0.2 * p[2] - p[1], p[0] - 0.3 * p[2], 0.3 * p[1] - 0.2 * p[0]);
    else if (type == vtkNRoSyMeshSource::TORUS)
    {
      const double phi = std::atan2(p[1], p[0]);
      const double along[3] = { -std::sin(phi), std::cos(phi), 0.0 };
      double radial[3] = { p[0] - std::cos(phi), p[1] - std::sin(phi), p[2] };
      const double r = std::sqrt(radial[0] * radial[0] + radial[1] * radial[1] + radial[2] * radial[2]);
      for (double& c : radial)
        c /= r > 0.0 ? r : 1.0;
      const double around[3] = { radial[1] * along[2] - radial[2] * along[1],
        radial[2] * along[0] - radial[0] * along[2], radial[0] * along[1] - radial[1] * along[0] };
      const double c = std::cos(2.0 * phi), t = std::sin(2.0 * phi);
      v->InsertNextTuple3(c * along[0] + t * around[0], c * along[1] + t * around[1], c * along[2] + t * around[2]);
    }
    else if (type < 0)
      v->InsertNextTuple3(1.0, 0.35, 0.2);
    else
    {
      double x[3];
      SmoothField(p, mesh->GetLength(), x);
      v->InsertNextTuple(x);
    }
  }
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(mesh);
  copy->GetPointData()->AddArray(v);
  vtkNew<vtkNRoSyBasisField> make;
  make->SetInputData(copy);
  make->SetOrder(n);
  make->SetModeToProject();
  make->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "SmoothVectors");
  if (!make->GetExecutive()->Update())
    return nullptr;
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(make->GetOutput());
  return out;
}
} // namespace

int RunSurfaceLic(const SurfaceLicOptions& o)
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
    return Fail("no X display (DISPLAY is unset); run under 'xvfb-run -a'");

  // The mesh: procedural (vtkNRoSyMeshSource), the shared bunny, or a file.
  vtkSmartPointer<vtkPolyData> mesh;
  const int type = vtkNRoSyMeshSource::GetMeshTypeFromName(o.Surface.c_str());
  int naturalOrder = 0;
  if (type >= 0)
  {
    vtkNew<vtkNRoSyMeshSource> src;
    src->SetMeshType(type);
    src->SetResolution(o.Resolution >= 0 ? o.Resolution : DefaultResolution(type));
    src->Update();
    mesh = src->GetOutput();
    naturalOrder = FieldInt(mesh, "RoSyOrder");
  }
  else
  {
    std::string path = o.Surface;
    if (path == "bunny")
    {
      const char* data = std::getenv("TENSORSCOPE_DATA");
      if (!data || !*data)
        return Fail("--surface bunny needs TENSORSCOPE_DATA (the shared data folder with meshes/bunny.off)");
      path = std::string(data) + "/meshes/bunny.off";
    }
    if (!vtksys::SystemTools::FileExists(path))
      return Fail("cannot read " + path + ": no such file");
    std::string error;
    mesh = tensorscope::ReadSurfaceMesh(path, error);
    if (!mesh)
      return Fail(error);
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputData(mesh);
    tri->PassVertsOff();
    tri->PassLinesOff();
    tri->Update();
    mesh = tri->GetOutput();
  }
  if (mesh->GetNumberOfPolys() == 0)
    return Fail(o.Surface + " has no triangles");

  // The field: a given array, the natural field of a Platonic solid, else
  // the smooth field projected. The order: --order, the input's RoSyOrder,
  // the natural N, else 4.
  std::string array = o.Array;
  int n = o.Order;
  vtkSmartPointer<vtkPolyData> field = mesh;
  if (!array.empty())
  {
    if (!mesh->GetPointData()->GetArray(array.c_str()))
      return Fail("the mesh has no point array \"" + array + "\"");
    if (n == 0)
      n = FieldInt(mesh, "RoSyOrder") > 0 ? FieldInt(mesh, "RoSyOrder") : 4;
  }
  else if (naturalOrder > 0 && (n == 0 || n == naturalOrder))
  {
    array = "NaturalField";
    n = naturalOrder;
  }
  else
  {
    if (n == 0)
      n = 4;
    if (n < 0)
      return Fail("the order N must be positive (got " + std::to_string(n) + ")");
    field = ProjectedField(mesh, type, n);
    if (!field)
      return Fail("could not make the field (see the error above)");
    array = "RoSyField";
  }
  if (n <= 0)
    return Fail("the order N must be positive (got " + std::to_string(n) + ")");

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(o.Size, o.Size);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.12);
  window->AddRenderer(renderer);

  vtkNew<vtkNRoSySurfaceLICMapper> mapper;
  mapper->SetInputData(field);
  mapper->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, array.c_str());
  mapper->SetOrder(n);
  mapper->SetKernelLength(o.Kernel);
  mapper->SetStepSize(o.Step);
  mapper->SetNoiseTextureSize(o.Noise);
  mapper->SetNoiseSeed(o.Seed);
  mapper->SetContrastCorrection(o.Correction);
  mapper->SetContrastEnhancement(o.Enhancement);
  mapper->SetLighting(o.Lighting);
  mapper->SetNaiveLIC(o.Naive);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
  renderer->AddActor(actor);

  vtkNew<vtkNRoSySurfaceLICOverlays> overlays;
  if (o.Overlays)
  {
    overlays->SetInputData(field);
    overlays->SetInputArrayName(array.c_str());
    overlays->SetOrder(n);
    overlays->SetSeparatrixMaximumLength(0.2 * field->GetLength());
    if (!overlays->Update())
      return Fail("the singularities could not be computed (see the error above)");
    overlays->AddToRenderer(renderer);
  }
  renderer->ResetCamera();
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->Azimuth(o.Azimuth);
  camera->Elevation(o.Elevation);
  camera->OrthogonalizeViewUp();
  camera->Zoom(o.Zoom);
  renderer->ResetCameraClippingRange();
  window->Render();
  if (!mapper->GetLastRenderPainted())
  {
    window->Finalize();
    return Fail("vtkNRoSySurfaceLICMapper painted nothing (see the error above)");
  }

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(o.Output.c_str());
  writer->Write();
  window->Finalize();
  if (writer->GetErrorCode() != 0 || !vtksys::SystemTools::FileExists(o.Output))
    return Fail("cannot write " + o.Output);

  std::cout << "wrote " << o.Output << " (" << o.Size << " x " << o.Size << ", surface " << o.Surface << ", "
            << field->GetNumberOfPolys() << " triangles, field " << array << ", N = " << n << ", M = "
            << mapper->GetNumberOfMemberFields() << ", " << mapper->GetNumberOfLICPasses() << " LIC passes"
            << (o.Naive ? " (naive)" : "") << ", mu = " << mapper->GetLastMean() << ", "
            << mapper->GetLastSurfacePixels() << " surface pixels";
  if (o.Overlays)
    std::cout << ", singularities +" << overlays->GetNumberOfPositiveSingularities() << " -"
              << overlays->GetNumberOfNegativeSingularities() << ", separatrices "
              << overlays->GetNumberOfSeparatrices();
  std::cout << ")\n";
  return 0;
}

} // namespace tensorscope::cli
