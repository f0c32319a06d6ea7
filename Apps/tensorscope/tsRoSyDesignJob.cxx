#include "tsRoSyDesignJob.h"

#include "tsNRoSyInput.h"
#include "vtkCurvatureTensor.h"
#include "vtkGeometryAwareNRoSy.h"
#include "vtkNRoSyMeshSource.h"
#include "vtkNRoSySingularities.h"

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataWriter.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace tensorscope::cli
{
namespace
{
const char* const DesignUsage =
  "usage: tensorscope rosy-design [options]\n"
  "  N-RoSy field design on surfaces (thesis 3.3-3.4).\n"
  "  --mesh sphere|torus|FILE  a procedural mesh or a .off/.obj/.vtp/.vtk file (default sphere)\n"
  "  --method KIND       geometry (geometry-aware field with singularity clustering, 3.4;\n"
  "                      default) or curvature (principal-direction N-RoSy, N = 2 or 4)\n"
  "  --order N           order of the field (default 4)\n"
  "  --d-sing D          singularity distance of --method geometry (default 0.1 x bbox diagonal)\n"
  "  --output FILE.vtp   the surface with the field (default design.vtp)\n"
  "  --help              this text\n";

int DesignFail(const std::string& message, int code)
{
  std::cerr << "tensorscope rosy-design: " << message << "\n";
  if (code == 2)
    std::cerr << DesignUsage;
  return code;
}
} // namespace

int RunRoSyDesign(int argc, char* argv[])
{
  std::string mesh = "sphere", method = "geometry", output = "design.vtp";
  int order = 4;
  double dsing = 0.0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--help" || a == "-h")
    {
      std::cout << DesignUsage;
      return 0;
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
    else if (a == "--output")
      output = v;
    else
      return DesignFail("unknown option " + a, 2);
  }
  if (order < 1)
    return DesignFail("--order must be at least 1", 2);
  if (method != "geometry" && method != "curvature")
    return DesignFail("unknown method " + method, 2);
  vtkSmartPointer<vtkPolyData> surface;
  if (mesh == "sphere" || mesh == "torus")
  {
    vtkNew<vtkNRoSyMeshSource> src;
    src->SetMeshType(mesh == "sphere" ? vtkNRoSyMeshSource::SPHERE : vtkNRoSyMeshSource::TORUS);
    src->SetResolution(mesh == "sphere" ? 4 : 12);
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
    filter = g;
  }
  else
  {
    if (order != 2 && order != 4)
      return DesignFail("--method curvature needs --order 2 or 4", 2);
    auto c = vtkSmartPointer<vtkCurvatureTensor>::New();
    c->SetOutputRoSyOrder(order);
    c->SmoothRoSyFieldOn();
    filter = c;
  }
  filter->SetInputData(surface);
  if (filter->GetExecutive()->Update() != 1)
    return DesignFail("the design filter failed (see the message above)", 1);
  vtkNew<vtkNRoSySingularities> sing;
  sing->SetInputConnection(filter->GetOutputPort());
  sing->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RoSyField");
  sing->Update();
  std::cout << "singularities: " << sing->GetOutput()->GetNumberOfPoints() << ", index sum "
            << sing->GetOutput()->GetFieldData()->GetArray("IndexSum")->GetComponent(0, 0) << "\n";
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName(output.c_str());
  w->SetInputConnection(filter->GetOutputPort());
  w->SetDataModeToBinary();
  if (w->Write() != 1)
    return DesignFail("cannot write " + output, 1);
  std::cout << "wrote " << output << "\n";
  return 0;
}

} // namespace tensorscope::cli
