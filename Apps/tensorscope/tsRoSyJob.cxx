#include "tsRoSyJob.h"

#include "tsNRoSyInput.h"
#include "tsRoSyPicture.h"

#include "vtkActor.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkGlyph3D.h"
#include "vtkNRoSyBasisField.h"
#include "vtkNRoSyGlyphs.h"
#include "vtkNRoSyMeshSource.h"
#include "vtkNRoSySeparatrices.h"
#include "vtkNRoSySingularities.h"
#include "vtkNRoSyStreamlines.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkCamera.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLPolyDataWriter.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace tensorscope::cli
{
namespace
{
const char* const Usage =
  "usage: tensorscope rosy [options]\n"
  "  N-RoSy fields on planes and surfaces (thesis 3.1-3.3.1).\n"
  "  --mesh NAME|FILE    plane, disk, sphere, torus, genus2, two-cubes, tetrahedron, cube,\n"
  "                      octahedron, icosahedron, dodecahedron, or a .off/.obj/.vtp/.vtk file\n"
  "                      (default sphere)\n"
  "  --resolution R      resolution of a procedural mesh (default 3)\n"
  "  --order N           order of the field (default: the Platonic solid's natural N, else 4)\n"
  "  --field KIND        natural (Platonic solids), design (planar elements), smooth\n"
  "                      (a smooth 3D vector field projected; default), or the name of a\n"
  "                      3-component point array of the mesh file\n"
  "  --element x,y,L,phase,falloff   a design element (repeatable; --field design)\n"
  "  --streamlines       also evenly spaced streamlines\n"
  "  --separation S      their separation in bounding-box diagonals (default 0.03)\n"
  "  --output-dir DIR    write field.vtp, singularities.vtp, separatrices.vtp\n"
  "                      [, streamlines.vtp] there (default: current folder)\n"
  "  --picture FILE.png  render the surface, glyphs, singularities (red +, blue -) and separatrices\n"
  "  --help              this text\n";

int Fail(const std::string& message, int code)
{
  std::cerr << "tensorscope rosy: " << message << "\n";
  if (code == 2)
    std::cerr << Usage;
  return code;
}

bool Write(vtkPolyData* data, const std::string& path)
{
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName(path.c_str());
  w->SetInputData(data);
  w->SetDataModeToBinary();
  return w->Write() == 1;
}

int FieldInt(vtkDataObject* d, const char* name)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(d->GetFieldData()->GetAbstractArray(name));
  return a ? static_cast<int>(a->GetTuple1(0)) : 0;
}

void Render(vtkPolyData* field, vtkPolyData* glyphs, vtkPolyData* sing, vtkPolyData* seps, vtkPolyData* lines,
  const std::string& file)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  auto add = [&](vtkPolyData* p, double r, double g, double b, double width) {
    return AddFlatActor(renderer, p, r, g, b, width);
  };
  add(field, 0.85, 0.85, 0.8, 1);
  add(glyphs, 0.3, 0.3, 0.35, 1);
  if (lines)
    add(lines, 0.2, 0.2, 0.6, 1);
  add(seps, 0.1, 0.55, 0.2, 3);
  AddSingularitySpheres(renderer, sing, 0.012 * field->GetLength());
  AimObliqueCamera(renderer, field->GetBounds());
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->Zoom(1.2);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(800, 800);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> w;
  w->SetFileName(file.c_str());
  w->SetInputConnection(grab->GetOutputPort());
  w->Write();
}
} // namespace

int RunRoSy(int argc, char* argv[])
{
  std::string meshName = "sphere", fieldKind = "smooth", outDir = ".", picture;
  int resolution = 3, order = 0;
  bool streamlines = false;
  double separation = 0.03;
  std::vector<std::vector<double>> elements;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc)
        return false;
      out = argv[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h")
    {
      std::cout << Usage;
      return 0;
    }
    else if (a == "--streamlines")
      streamlines = true;
    else if (!value(v))
      return Fail("option " + a + " needs a value or is unknown", 2);
    else if (a == "--mesh")
      meshName = v;
    else if (a == "--field")
      fieldKind = v;
    else if (a == "--output-dir")
      outDir = v;
    else if (a == "--picture")
      picture = v;
    else if (a == "--resolution" || a == "--order" || a == "--separation")
    {
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      if (!end || *end || !std::isfinite(x))
        return Fail("bad number for " + a + ": " + v, 2);
      if (a == "--resolution")
        resolution = static_cast<int>(x);
      else if (a == "--order")
      {
        order = static_cast<int>(x);
        if (order < 1 || order != x)
          return Fail("--order must be an integer N >= 1, got " + v, 2);
      }
      else
        separation = x;
    }
    else if (a == "--element")
    {
      std::vector<double> e;
      std::stringstream ss(v);
      std::string item;
      while (std::getline(ss, item, ','))
        e.push_back(std::strtod(item.c_str(), nullptr));
      if (e.size() != 5)
        return Fail("--element needs x,y,L,phase,falloff: " + v, 2);
      elements.push_back(e);
    }
    else
      return Fail("unknown option " + a, 2);
  }

  // Mesh.
  vtkSmartPointer<vtkPolyData> mesh;
  const int type = vtkNRoSyMeshSource::GetMeshTypeFromName(meshName.c_str());
  int naturalOrder = 0;
  if (type >= 0)
  {
    vtkNew<vtkNRoSyMeshSource> src;
    src->SetMeshType(type);
    src->SetResolution(resolution);
    src->Update();
    mesh = src->GetOutput();
    naturalOrder = FieldInt(mesh, "RoSyOrder");
  }
  else
  {
    std::string error;
    mesh = tensorscope::ReadSurfaceMesh(meshName, error);
    if (!mesh)
      return Fail(error, 1);
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputData(mesh);
    tri->PassVertsOff();
    tri->PassLinesOff();
    tri->Update();
    mesh = tri->GetOutput();
  }
  const int n = order > 0 ? order : (naturalOrder > 0 && fieldKind == "natural" ? naturalOrder : 4);

  // Field.
  vtkSmartPointer<vtkPolyData> field = vtkSmartPointer<vtkPolyData>::New();
  std::string arrayName = "RoSyField";
  if (fieldKind == "natural")
  {
    if (!naturalOrder)
      return Fail("--field natural needs a Platonic solid mesh", 2);
    field->ShallowCopy(mesh);
    arrayName = "NaturalField";
    tensorscope::SetRoSyOrder(field, n);
  }
  else if (fieldKind == "design" || fieldKind == "smooth")
  {
    vtkNew<vtkNRoSyBasisField> make;
    make->SetInputData(mesh);
    make->SetOrder(n);
    if (fieldKind == "design")
    {
      if (elements.empty())
        elements.push_back({ 0, 0, 1, 0, 1 });
      for (const auto& e : elements)
        make->AddElement(e[0], e[1], e[2], e[3], e[4]);
    }
    else
    {
      vtkNew<vtkDoubleArray> v;
      v->SetName("SmoothVectors");
      v->SetNumberOfComponents(3);
      for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
      {
        double p[3], x[3];
        mesh->GetPoint(i, p);
        SmoothField(p, mesh->GetLength(), x);
        v->InsertNextTuple(x);
      }
      auto copy = vtkSmartPointer<vtkPolyData>::New();
      copy->ShallowCopy(mesh);
      copy->GetPointData()->AddArray(v);
      make->SetInputData(copy);
      make->SetModeToProject();
      make->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "SmoothVectors");
    }
    if (!make->GetExecutive()->Update())
      return Fail("could not make the field (see the error above)", 1);
    field->ShallowCopy(make->GetOutput());
  }
  else
  {
    if (!mesh->GetPointData()->GetArray(fieldKind.c_str()))
      return Fail("the mesh has no point array \"" + fieldKind + "\"", 1);
    field->ShallowCopy(mesh);
    arrayName = fieldKind;
    tensorscope::SetRoSyOrder(field, n);
  }

  vtkNew<vtkNRoSySingularities> sing;
  sing->SetInputData(field);
  sing->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, arrayName.c_str());
  if (!sing->GetExecutive()->Update())
    return Fail("singularity extraction failed (see the error above)", 1);
  vtkNew<vtkNRoSySeparatrices> sep;
  sep->SetInputData(field);
  sep->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, arrayName.c_str());
  sep->SetMaximumLength(0.5);
  if (!sep->GetExecutive()->Update())
    return Fail("separatrix tracing failed (see the error above)", 1);
  vtkNew<vtkNRoSyStreamlines> lines;
  if (streamlines)
  {
    lines->SetInputData(field);
    lines->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, arrayName.c_str());
    lines->SetSeparationDistance(separation);
    if (!lines->GetExecutive()->Update())
      return Fail("streamline tracing failed (see the error above)", 1);
  }
  vtkPolyData* s = sing->GetOutput();
  std::cout << "mesh: " << meshName << ", " << field->GetNumberOfPoints() << " vertices, "
            << field->GetNumberOfPolys() << " triangles, Euler characteristic " << FieldInt(s, "EulerCharacteristic")
            << ", boundary edges " << FieldInt(s, "BoundaryEdges") << "\n";
  std::cout << "field: " << arrayName << ", N = " << FieldInt(s, "RoSyOrder") << "\n";
  std::cout << "singularities: " << s->GetNumberOfPoints() << ", index sum " << FieldInt(s, "IndexNumeratorSum")
            << "/" << FieldInt(s, "RoSyOrder") << "\n";
  std::cout << "separatrices: " << sep->GetOutput()->GetNumberOfLines() << "\n";
  if (streamlines)
    std::cout << "streamlines: " << lines->GetOutput()->GetNumberOfLines() << "\n";
  bool ok = Write(field, outDir + "/field.vtp") && Write(s, outDir + "/singularities.vtp") &&
    Write(sep->GetOutput(), outDir + "/separatrices.vtp");
  if (ok && streamlines)
    ok = Write(lines->GetOutput(), outDir + "/streamlines.vtp");
  if (!ok)
    return Fail("could not write the .vtp files into " + outDir, 1);
  if (!picture.empty())
  {
    vtkNew<vtkNRoSyGlyphs> glyphs;
    glyphs->SetInputData(field);
    glyphs->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, arrayName.c_str());
    glyphs->SetScale(0.45);
    glyphs->ArrowsOff();
    glyphs->SetStride(std::max<vtkIdType>(1, field->GetNumberOfPoints() / 4000));
    glyphs->Update();
    Render(field, glyphs->GetOutput(), s, sep->GetOutput(), streamlines ? lines->GetOutput() : nullptr, picture);
    std::cout << "picture: " << picture << "\n";
  }
  return 0;
}

void SmoothField(const double p[3], double length, double v[3])
{
  const double s = 4.0 / length;
  v[0] = std::sin(s * p[1]) + 0.3 * s * p[2];
  v[1] = std::cos(1.3 * s * p[2]) - 0.2 * s * p[0];
  v[2] = std::sin(0.7 * s * p[0] + 1.0);
}

} // namespace tensorscope::cli
