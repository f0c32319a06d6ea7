#include "tsRoSyDesignJob.h"

#include "tsNRoSyInput.h"
#include "tsRoSyPicture.h"
#include "vtkCurvatureTensor.h"
#include "vtkGeometryAwareNRoSy.h"
#include "vtkNRoSyHatching.h"
#include "vtkNRoSyMeshSource.h"
#include "vtkNRoSyRelaxation.h"
#include "vtkNRoSyRemeshingLines.h"
#include "vtkNRoSySingularities.h"
#include "vtkNRoSyTopologyEditor.h"

#include "vtkAbstractArray.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkGlyph3D.h"
#include "vtkLight.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkWarpVector.h"
#include "vtkWindowToImageFilter.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkVariant.h"
#include "vtkXMLPolyDataWriter.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace tensorscope::cli
{
namespace
{
const char* const DesignUsage =
  "usage: tensorscope rosy-design [options]\n"
  "  N-RoSy field design on surfaces (thesis 3.3-3.4).\n"
  "  --mesh sphere|torus|two-cubes|FILE  a procedural mesh (two-cubes: Fig. 3.4) or a\n"
  "                      .off/.obj/.vtp/.vtk file (default sphere)\n"
  "  --method KIND       geometry (geometry-aware field with singularity clustering, 3.4;\n"
  "                      default), curvature (principal-direction N-RoSy, N = 2 or 4) or\n"
  "                      relax (the smoothest field with the --constraint and\n"
  "                      --singular-element design elements, 3.3.1)\n"
  "  --constraint X,Y,Z,DX,DY,DZ[,W]  --method relax: the field at the vertex nearest to\n"
  "                      X,Y,Z has a member along DX,DY,DZ (projected on the surface); W > 0\n"
  "                      makes it a soft constraint of that weight (repeatable)\n"
  "  --singular-element X,Y,Z,K  --method relax: a singularity of index K/N at the triangle\n"
  "                      whose centroid is nearest to X,Y,Z (repeatable)\n"
  "  --cancel X1,Y1,Z1,X2,Y2,Z2  then cancel the +1/N and -1/N singularities nearest to the\n"
  "                      two points (topology editing, 3.3.2)\n"
  "  --move X,Y,Z,TX,TY,TZ  then move the singularity nearest to X,Y,Z to TX,TY,TZ\n"
  "  --edit-region KIND  region of --cancel / --move: conley (the isolating block of 3.3.2),\n"
  "                      rings (triangle rings around the path) or auto (conley, then rings;\n"
  "                      default). A refused edit leaves the field as it was, writes it and\n"
  "                      exits with status 3\n"
  "  --order N           order of the field (default 4)\n"
  "  --d-sing D          singularity distance of --method geometry (default 0.1 x bbox diagonal)\n"
  "  --curvature-smoothing K  one-ring smoothing passes over the curvature tensors of\n"
  "                      --method geometry (its constraints; default 2) or curvature\n"
  "                      (default 0: the per-vertex tensors)\n"
  "  --output FILE.vtp   the surface with the field (default design.vtp)\n"
  "  --hatching          pen-and-ink hatch strokes of the field (3.5.1; N = 2 or 4): writes\n"
  "                      --lines (default hatching.vtp)\n"
  "  --remeshing         evenly spaced streamlines with the separatrices (quad-remeshing\n"
  "                      seeds, 3.5.2): writes --lines (default remeshing.vtp)\n"
  "  --light X,Y,Z       direction towards the light of --hatching (default 1,1,1)\n"
  "  --separation D      line spacing in bbox diagonals: --remeshing d_sep (default 0.03),\n"
  "                      --hatching the spacing in the light (default 0.04; 1/4 of it in the dark)\n"
  "  --lines FILE.vtp    where the lines of --hatching / --remeshing go\n"
  "  --picture FILE.png  render the surface with the lines (and singularities)\n"
  "  --help              this text\n";

/// Exactly @p count comma-separated numbers (or @p count + 1 when @p optional).
bool ParseNumbers(const char* text, std::size_t count, bool optional, std::vector<double>& out)
{
  out.clear();
  std::string rest = text;
  while (!rest.empty())
  {
    const std::size_t comma = rest.find(',');
    const std::string item = rest.substr(0, comma);
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0')
      return false;
    out.push_back(v);
    rest = comma == std::string::npos ? std::string() : rest.substr(comma + 1);
    if (comma != std::string::npos && rest.empty())
      return false;
  }
  return out.size() == count || (optional && out.size() == count + 1);
}

/// The triangle whose centroid is nearest to @p x (as the Python examples pick it).
vtkIdType NearestTriangle(vtkPolyData* surface, const std::vector<double>& x)
{
  vtkIdType best = -1;
  double bestDistance = 0.0;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    vtkCell* cell = surface->GetCell(c);
    if (cell->GetNumberOfPoints() != 3)
      continue;
    double d = 0.0;
    for (int j = 0; j < 3; ++j)
    {
      double centre = 0.0;
      for (int k = 0; k < 3; ++k)
        centre += surface->GetPoint(cell->GetPointId(k))[j] / 3.0;
      d += (centre - x[j]) * (centre - x[j]);
    }
    if (best < 0 || d < bestDistance)
    {
      best = c;
      bestDistance = d;
    }
  }
  return best;
}

int DesignFail(const std::string& message, int code)
{
  std::cerr << "tensorscope rosy-design: " << message << "\n";
  if (code == 2)
    std::cerr << DesignUsage;
  return code;
}
/// The shaded surface with @p lines over it: black ink on white paper lit
/// from @p light (hatching) or lines colored by family with green
/// separatrices and the singularities (red +, blue -) (remeshing).
void RenderLines(vtkPolyData* surface, vtkPolyData* lines, vtkPolyData* sing, bool hatching, const double light[3],
  const std::string& file)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  auto add = [&](vtkPolyData* p, double r, double g, double b, double width) {
    return AddFlatActor(renderer, p, r, g, b, width);
  };
  // Lines lifted off the surface along their Normals (0.2% of the diagonal).
  auto lifted = [&](vtkPolyData* p) {
    vtkNew<vtkWarpVector> warp;
    warp->SetInputData(p);
    warp->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Normals");
    warp->SetScaleFactor(0.002 * surface->GetLength());
    warp->Update();
    vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
    out->ShallowCopy(warp->GetOutput());
    return out;
  };
  vtkActor* paper = add(surface, 1.0, 1.0, 1.0, 1);
  if (hatching)
  {
    paper->GetProperty()->SetAmbient(0.55);
    paper->GetProperty()->SetDiffuse(0.45);
    add(lifted(lines), 0.05, 0.05, 0.05, 1.5);
  }
  else
  {
    paper->GetProperty()->SetColor(0.85, 0.85, 0.8);
    // family 0 blue, 1 orange, separatrices green
    for (int part = 0; part < 3; ++part)
    {
      vtkNew<vtkPolyData> sel;
      vtkNew<vtkPoints> pts;
      vtkNew<vtkCellArray> cells;
      vtkNew<vtkDoubleArray> normals;
      normals->SetName("Normals");
      normals->SetNumberOfComponents(3);
      vtkDataArray* inNormals = lines->GetPointData()->GetArray("Normals");
      vtkDataArray* fam = lines->GetCellData()->GetArray("Family");
      vtkDataArray* sep = lines->GetCellData()->GetArray("IsSeparatrix");
      for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
      {
        const bool isSep = sep && sep->GetTuple1(c) != 0;
        const int which = isSep ? 2 : (fam && fam->GetTuple1(c) != 0 ? 1 : 0);
        if (which != part)
          continue;
        vtkCell* cell = lines->GetCell(c);
        cells->InsertNextCell(cell->GetNumberOfPoints());
        for (vtkIdType k = 0; k < cell->GetNumberOfPoints(); ++k)
        {
          cells->InsertCellPoint(pts->InsertNextPoint(lines->GetPoint(cell->GetPointId(k))));
          normals->InsertNextTuple(inNormals->GetTuple(cell->GetPointId(k)));
        }
      }
      sel->SetPoints(pts);
      sel->SetLines(cells);
      sel->GetPointData()->AddArray(normals);
      const double colors[3][3] = { { 0.15, 0.3, 0.75 }, { 0.9, 0.5, 0.1 }, { 0.1, 0.6, 0.2 } };
      add(lifted(sel), colors[part][0], colors[part][1], colors[part][2], part == 2 ? 3.0 : 1.5);
    }
    AddSingularitySpheres(renderer, sing, 0.012 * surface->GetLength());
  }
  double b[6];
  surface->GetBounds(b);
  AimObliqueCamera(renderer, b);
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  if (hatching)
  {
    // The light of the tone, fixed in the scene.
    renderer->RemoveAllLights();
    vtkNew<vtkLight> l;
    l->SetLightTypeToSceneLight();
    l->SetPosition(c[0] + light[0], c[1] + light[1], c[2] + light[2]);
    l->SetFocalPoint(c);
    l->SetPositional(false);
    renderer->AddLight(l);
  }
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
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

bool WritePolyData(vtkPolyData* p, const std::string& file)
{
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName(file.c_str());
  w->SetInputData(p);
  w->SetDataModeToBinary();
  return w->Write() == 1;
}
} // namespace

int RunRoSyDesign(int argc, char* argv[])
{
  std::string mesh = "sphere", method = "geometry", output = "design.vtp", linesFile, picture;
  int order = 4;
  int curvatureSmoothing = -1; // (-1: the filter's default)
  double dsing = 0.0, separation = 0.0;
  double light[3] = { 1.0, 1.0, 1.0 };
  bool hatching = false, remeshing = false;
  std::vector<std::vector<double>> constraints, elements;
  std::vector<double> cancel, move, numbers;
  std::string editRegion = "auto";
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--help" || a == "-h")
    {
      std::cout << DesignUsage;
      return 0;
    }
    if (a == "--hatching" || a == "--remeshing")
    {
      (a == "--hatching" ? hatching : remeshing) = true;
      continue;
    }
    const char* v = value();
    if (!v)
      return DesignFail("option " + a + " needs a value", 2);
    if (a == "--mesh")
      mesh = v;
    else if (a == "--method")
      method = v;
    else if (a == "--order")
      order = std::atoi(v);
    else if (a == "--d-sing")
      dsing = std::atof(v);
    else if (a == "--curvature-smoothing")
    {
      char* end = nullptr;
      const long k = std::strtol(v, &end, 10);
      if (*v == '\0' || *end != '\0' || k < 0 || k > 1000)
        return DesignFail("--curvature-smoothing needs an integer K in [0, 1000]", 2);
      curvatureSmoothing = static_cast<int>(k);
    }
    else if (a == "--output")
      output = v;
    else if (a == "--lines")
      linesFile = v;
    else if (a == "--picture")
      picture = v;
    else if (a == "--separation")
      separation = std::atof(v);
    else if (a == "--constraint")
    {
      if (!ParseNumbers(v, 6, true, numbers))
        return DesignFail("--constraint needs X,Y,Z,DX,DY,DZ or X,Y,Z,DX,DY,DZ,W", 2);
      constraints.push_back(numbers);
    }
    else if (a == "--singular-element")
    {
      if (!ParseNumbers(v, 4, false, numbers) || numbers[3] != static_cast<int>(numbers[3]) || numbers[3] == 0)
        return DesignFail("--singular-element needs X,Y,Z,K with a non-zero integer K", 2);
      elements.push_back(numbers);
    }
    else if (a == "--cancel")
    {
      if (!ParseNumbers(v, 6, false, cancel))
        return DesignFail("--cancel needs X1,Y1,Z1,X2,Y2,Z2", 2);
    }
    else if (a == "--move")
    {
      if (!ParseNumbers(v, 6, false, move))
        return DesignFail("--move needs X,Y,Z,TX,TY,TZ", 2);
    }
    else if (a == "--edit-region")
      editRegion = v;
    else if (a == "--light")
    {
      if (std::sscanf(v, "%lf,%lf,%lf", &light[0], &light[1], &light[2]) != 3)
        return DesignFail("--light needs X,Y,Z", 2);
    }
    else
      return DesignFail("unknown option " + a, 2);
  }
  if (hatching && remeshing)
    return DesignFail("--hatching and --remeshing exclude each other", 2);
  if ((hatching || remeshing) && separation < 0.0)
    return DesignFail("--separation must be positive", 2);
  if (!picture.empty() && !hatching && !remeshing)
    return DesignFail("--picture needs --hatching or --remeshing", 2);
  if (hatching && order != 2 && order != 4)
    return DesignFail("--hatching needs --order 2 or 4", 2);
  if (order < 1)
    return DesignFail("--order must be at least 1", 2);
  if (method != "geometry" && method != "curvature" && method != "relax")
    return DesignFail("unknown method " + method, 2);
  if (method == "relax" && curvatureSmoothing >= 0)
    return DesignFail("--curvature-smoothing needs --method geometry or curvature", 2);
  if (method == "relax" && constraints.empty() && elements.empty())
    return DesignFail("--method relax needs at least one --constraint or --singular-element", 2);
  if (method != "relax" && (!constraints.empty() || !elements.empty()))
    return DesignFail("--constraint and --singular-element need --method relax", 2);
  if (!cancel.empty() && !move.empty())
    return DesignFail("--cancel and --move exclude each other (one edit per run)", 2);
  if (editRegion != "auto" && editRegion != "conley" && editRegion != "rings")
    return DesignFail("--edit-region needs conley, rings or auto", 2);
  vtkSmartPointer<vtkPolyData> surface;
  if (mesh == "sphere" || mesh == "torus" || mesh == "two-cubes")
  {
    vtkNew<vtkNRoSyMeshSource> src;
    src->SetMeshType(mesh == "sphere" ? vtkNRoSyMeshSource::SPHERE
        : mesh == "torus"             ? vtkNRoSyMeshSource::TORUS
                                      : vtkNRoSyMeshSource::TWO_CUBES);
    src->SetResolution(mesh == "sphere" ? 4 : mesh == "torus" ? 12 : 3);
    src->Update();
    surface = src->GetOutput();
  }
  else
  {
    std::string err;
    surface = tensorscope::ReadSurfaceMesh(mesh, err);
    if (!surface)
      return DesignFail(err, 1);
  }
  vtkSmartPointer<vtkPolyDataAlgorithm> filter;
  if (method == "geometry")
  {
    auto g = vtkSmartPointer<vtkGeometryAwareNRoSy>::New();
    g->SetOrder(order);
    g->SetSingularityDistance(dsing);
    if (curvatureSmoothing >= 0)
      g->SetCurvatureTensorSmoothing(curvatureSmoothing);
    filter = g;
  }
  else if (method == "relax")
  {
    // The design elements on the nearest vertices / triangles (eq. 3.15-3.16).
    auto r = vtkSmartPointer<vtkNRoSyRelaxation>::New();
    r->SetOrder(order);
    if (!constraints.empty())
    {
      const vtkIdType n = surface->GetNumberOfPoints();
      vtkNew<vtkDoubleArray> mask, vectors, weights;
      mask->SetName("ConstraintMask");
      vectors->SetName("ConstraintVectors");
      weights->SetName("ConstraintWeight");
      vectors->SetNumberOfComponents(3);
      mask->SetNumberOfTuples(n);
      vectors->SetNumberOfTuples(n);
      weights->SetNumberOfTuples(n);
      mask->Fill(0.0);
      vectors->Fill(0.0);
      weights->Fill(0.0);
      for (const auto& c : constraints)
      {
        const vtkIdType v = surface->FindPoint(c[0], c[1], c[2]);
        mask->SetValue(v, 1.0);
        vectors->SetTuple3(v, c[3], c[4], c[5]);
        weights->SetValue(v, c.size() > 6 ? c[6] : 0.0); // (<= 0: hard)
      }
      surface->GetPointData()->AddArray(mask);
      surface->GetPointData()->AddArray(vectors);
      surface->GetPointData()->AddArray(weights);
      r->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "ConstraintVectors");
    }
    for (const auto& e : elements)
      r->AddSingularElement(NearestTriangle(surface, e), static_cast<int>(e[3]), 0.0);
    filter = r;
  }
  else
  {
    if (order != 2 && order != 4)
      return DesignFail("--method curvature needs --order 2 or 4", 2);
    auto c = vtkSmartPointer<vtkCurvatureTensor>::New();
    c->SetOutputRoSyOrder(order);
    c->SmoothRoSyFieldOn();
    if (curvatureSmoothing >= 0)
      c->SetTensorSmoothing(curvatureSmoothing);
    filter = c;
  }
  filter->SetInputData(surface);
  if (filter->GetExecutive()->Update() != 1)
    return DesignFail("the design filter failed (see the message above)", 1);
  // Topology editing (3.3.2) of the designed field.
  int status = 0;
  if (!cancel.empty() || !move.empty())
  {
    auto edit = vtkSmartPointer<vtkNRoSyTopologyEditor>::New();
    edit->SetInputConnection(filter->GetOutputPort());
    edit->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
    edit->SetOrder(order);
    edit->SelectByPositionOn();
    edit->SetRegion(editRegion == "conley" ? vtkNRoSyTopologyEditor::CONLEY
        : editRegion == "rings"             ? vtkNRoSyTopologyEditor::RINGS
                                            : vtkNRoSyTopologyEditor::CONLEY_THEN_RINGS);
    if (!cancel.empty())
    {
      edit->SetOperationToCancelPair();
      edit->SetPositionA(cancel.data());
      edit->SetPositionB(cancel.data() + 3);
    }
    else
    {
      edit->SetOperationToMove();
      edit->SetPositionA(move.data());
      edit->SetTarget(move.data() + 3);
    }
    if (edit->GetExecutive()->Update() != 1)
      return DesignFail("the topology edit failed (see the message above)", 1);
    vtkFieldData* fd = edit->GetOutput()->GetFieldData();
    auto value = [&](const char* name) {
      vtkAbstractArray* a = fd->GetAbstractArray(name);
      return a && a->GetNumberOfValues() > 0 ? a->GetVariantValue(0) : vtkVariant();
    };
    const bool ok = value("EditSucceeded").ToInt() == 1;
    std::cout << (cancel.empty() ? "move: " : "cancellation: ") << (ok ? "done" : "refused, field unchanged")
              << " (region " << value("EditRegionName").ToString() << ", "
              << value("EditRegionTriangles").ToInt() << " triangles): " << value("EditMessage").ToString()
              << "\n";
    status = ok ? 0 : 3;
    filter = edit;
  }
  vtkNew<vtkNRoSySingularities> sing;
  sing->SetInputConnection(filter->GetOutputPort());
  sing->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  sing->Update();
  std::cout << "singularities: " << sing->GetOutput()->GetNumberOfPoints() << ", index sum "
            << sing->GetOutput()->GetFieldData()->GetArray("IndexSum")->GetComponent(0, 0) << "\n";
  if (method == "geometry")
  {
    // The geometry-aware criteria (thesis 3.4) as the filter measured them.
    vtkFieldData* fd = vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0))->GetFieldData();
    auto number = [&](const char* name) {
      vtkDataArray* a = fd->GetArray(name);
      return a ? a->GetComponent(0, 0) : 0.0;
    };
    std::cout << "geometry-aware: " << number("FinalSingularities") << " singularities (clusters; "
              << number("InitialSingularities") << " initially), closest "
              << number("MinimumSingularityDistance") << " / d_sing " << number("SingularityDistance")
              << ", mean deviation " << number("MeanDeviation") << " degrees ("
              << number("RawMeanDeviation") << " from the raw principal directions), "
              << number("PeriodJumpCancellations") << " opposite pairs cancelled on the angles\n";
  }
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName(output.c_str());
  w->SetInputConnection(filter->GetOutputPort());
  w->SetDataModeToBinary();
  if (w->Write() != 1)
    return DesignFail("cannot write " + output, 1);
  std::cout << "wrote " << output << "\n";
  if (!hatching && !remeshing)
    return status;
  vtkSmartPointer<vtkPolyDataAlgorithm> app;
  if (hatching)
  {
    auto h = vtkSmartPointer<vtkNRoSyHatching>::New();
    h->SetLightDirection(light);
    if (separation > 0.0)
    {
      h->SetMaximumSeparation(separation);
      h->SetMinimumSeparation(0.25 * separation);
    }
    app = h;
  }
  else
  {
    auto r = vtkSmartPointer<vtkNRoSyRemeshingLines>::New();
    if (separation > 0.0)
      r->SetSeparationDistance(separation);
    app = r;
  }
  app->SetInputConnection(filter->GetOutputPort());
  app->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  if (app->GetExecutive()->Update() != 1)
    return DesignFail(std::string(hatching ? "hatching" : "remeshing lines") + " failed (see the message above)", 1);
  vtkPolyData* lines = app->GetOutput();
  if (hatching)
  {
    int cross = 0;
    vtkDataArray* fam = lines->GetCellData()->GetArray("Family");
    for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
      cross += fam->GetTuple1(c) != 0 ? 1 : 0;
    std::cout << "hatch strokes: " << lines->GetNumberOfCells() - cross << ", cross hatches " << cross << "\n";
  }
  else
  {
    std::cout << "remeshing lines: " << lines->GetNumberOfCells() << ", separatrices "
              << lines->GetFieldData()->GetArray("NumberOfSeparatrices")->GetComponent(0, 0) << "\n";
  }
  if (linesFile.empty())
    linesFile = hatching ? "hatching.vtp" : "remeshing.vtp";
  if (!WritePolyData(lines, linesFile))
    return DesignFail("cannot write " + linesFile, 1);
  std::cout << "wrote " << linesFile << "\n";
  if (!picture.empty())
  {
    RenderLines(vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0)), lines, sing->GetOutput(), hatching, light,
      picture);
    std::cout << "picture: " << picture << "\n";
  }
  return status;
}

} // namespace tensorscope::cli
