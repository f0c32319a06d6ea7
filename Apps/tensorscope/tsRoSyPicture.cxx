#include "tsRoSyPicture.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkGlyph3D.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

namespace tensorscope::cli
{

vtkActor* AddFlatActor(vtkRenderer* renderer, vtkPolyData* poly, double r, double g, double b,
  double width)
{
  vtkNew<vtkPolyDataMapper> m;
  m->SetInputData(poly);
  m->ScalarVisibilityOff();
  vtkNew<vtkActor> a;
  a->SetMapper(m);
  a->GetProperty()->SetColor(r, g, b);
  a->GetProperty()->SetLineWidth(width);
  renderer->AddActor(a);
  return a; // (the renderer holds it)
}

void AddSingularitySpheres(vtkRenderer* renderer, vtkPolyData* singularities, double radius)
{
  vtkNew<vtkSphereSource> ball;
  ball->SetRadius(radius);
  vtkDataArray* s = singularities->GetPointData()->GetArray("Sign");
  for (int sign : { 1, -1 })
  {
    vtkNew<vtkPoints> pts;
    for (vtkIdType i = 0; s && i < singularities->GetNumberOfPoints(); ++i)
    {
      if (s->GetTuple1(i) == sign)
      {
        pts->InsertNextPoint(singularities->GetPoint(i));
      }
    }
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(pts);
    vtkNew<vtkGlyph3D> g;
    g->SetInputData(poly);
    g->SetSourceConnection(ball->GetOutputPort());
    g->Update();
    AddFlatActor(renderer, g->GetOutput(), sign > 0 ? 0.85 : 0.1, 0.15, sign > 0 ? 0.1 : 0.85, 1);
  }
}

void AimObliqueCamera(vtkRenderer* renderer, const double b[6])
{
  vtkCamera* camera = renderer->GetActiveCamera();
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  camera->SetPosition(c[0] + 2.2, c[1] - 3.0, c[2] + 2.0);
  camera->SetFocalPoint(c);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera();
}

} // namespace tensorscope::cli
