#include "vtkNRoSySurfaceLICOverlays.h"

#include "vtkNRoSySeparatrices.h"
#include "vtkNRoSySingularities.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkGlyph3D.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkTubeFilter.h"

#include <cmath>
#include <utility>

vtkStandardNewMacro(vtkNRoSySurfaceLICOverlays);

namespace
{
vtkSmartPointer<vtkActor> ColoredActor(double r, double g, double b)
{
  auto actor = vtkSmartPointer<vtkActor>::New();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->ScalarVisibilityOff();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetSpecular(0.3);
  actor->GetProperty()->SetSpecularPower(30.0);
  return actor;
}
} // namespace

vtkNRoSySurfaceLICOverlays::vtkNRoSySurfaceLICOverlays()
{
  this->Positive = ColoredActor(1.0, 1.0, 0.0);
  this->Negative = ColoredActor(0.0, 1.0, 1.0);
  this->SeparatrixTubes = ColoredActor(1.0, 0.0, 0.0);
}

vtkNRoSySurfaceLICOverlays::~vtkNRoSySurfaceLICOverlays()
{
  this->SetInputArrayName(nullptr);
}

void vtkNRoSySurfaceLICOverlays::SetInputData(vtkPolyData* input)
{
  if (this->Input != input)
  {
    this->Input = input;
    this->Modified();
  }
}

vtkPolyData* vtkNRoSySurfaceLICOverlays::GetInput()
{
  return this->Input;
}

vtkActor* vtkNRoSySurfaceLICOverlays::GetPositiveSingularityActor()
{
  return this->Positive;
}

vtkActor* vtkNRoSySurfaceLICOverlays::GetNegativeSingularityActor()
{
  return this->Negative;
}

vtkActor* vtkNRoSySurfaceLICOverlays::GetSeparatrixActor()
{
  return this->SeparatrixTubes;
}

bool vtkNRoSySurfaceLICOverlays::Update()
{
  this->NumberOfPositiveSingularities = this->NumberOfNegativeSingularities = this->NumberOfSeparatrices = 0;
  for (vtkActor* a : { this->Positive.Get(), this->Negative.Get(), this->SeparatrixTubes.Get() })
  {
    vtkPolyDataMapper::SafeDownCast(a->GetMapper())->SetInputData(vtkNew<vtkPolyData>());
  }
  if (!this->Input)
  {
    vtkErrorMacro("no input surface");
    return false;
  }
  const int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkNew<vtkNRoSySingularities> singularities;
  singularities->SetInputData(this->Input);
  singularities->SetOrder(this->Order);
  vtkNew<vtkNRoSySeparatrices> separatrices;
  separatrices->SetInputData(this->Input);
  separatrices->SetOrder(this->Order);
  separatrices->SetMaximumLength(this->SeparatrixMaximumLength);
  for (vtkAlgorithm* f : { static_cast<vtkAlgorithm*>(singularities), static_cast<vtkAlgorithm*>(separatrices) })
  {
    if (this->InputArrayName)
    {
      f->SetInputArrayToProcess(0, 0, 0, association, this->InputArrayName);
    }
    else
    {
      f->SetInputArrayToProcess(0, 0, 0, association, vtkDataSetAttributes::VECTORS);
    }
  }
  singularities->Update();
  if (singularities->GetErrorCode() != 0 || !singularities->GetOutput()->GetPointData()->GetArray("Sign"))
  {
    vtkErrorMacro("the singularities of the field could not be computed (see the errors above)");
    return false;
  }
  double bounds[6];
  this->Input->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) + (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double sphere = this->SphereRadius > 0.0 ? this->SphereRadius : 0.012 * diagonal;
  const double tube = this->TubeRadius > 0.0 ? this->TubeRadius : 0.003 * diagonal;

  vtkPolyData* found = singularities->GetOutput();
  vtkDataArray* sign = found->GetPointData()->GetArray("Sign");
  vtkNew<vtkPoints> positive, negative;
  for (vtkIdType i = 0; i < found->GetNumberOfPoints(); ++i)
  {
    (sign->GetTuple1(i) > 0 ? positive.Get() : negative.Get())->InsertNextPoint(found->GetPoint(i));
  }
  this->NumberOfPositiveSingularities = static_cast<int>(positive->GetNumberOfPoints());
  this->NumberOfNegativeSingularities = static_cast<int>(negative->GetNumberOfPoints());
  vtkNew<vtkSphereSource> ball;
  ball->SetRadius(sphere);
  ball->SetThetaResolution(16);
  ball->SetPhiResolution(12);
  for (auto pair : { std::make_pair(positive.Get(), this->Positive.Get()), std::make_pair(negative.Get(), this->Negative.Get()) })
  {
    vtkNew<vtkPolyData> centres;
    centres->SetPoints(pair.first);
    vtkNew<vtkGlyph3D> glyphs;
    glyphs->SetInputData(centres);
    glyphs->SetSourceConnection(ball->GetOutputPort());
    glyphs->ScalingOff();
    glyphs->OrientOff();
    glyphs->Update();
    vtkPolyDataMapper::SafeDownCast(pair.second->GetMapper())->SetInputData(glyphs->GetOutput());
  }
  if (this->Separatrices && found->GetNumberOfPoints() > 0)
  {
    separatrices->Update();
    if (separatrices->GetErrorCode() == 0)
    {
      vtkPolyData* lines = separatrices->GetOutput();
      this->NumberOfSeparatrices = static_cast<int>(lines->GetNumberOfLines());
      vtkNew<vtkTubeFilter> tubes;
      tubes->SetInputData(lines);
      tubes->SetRadius(tube);
      tubes->SetNumberOfSides(8);
      tubes->CappingOn();
      tubes->Update();
      vtkPolyDataMapper::SafeDownCast(this->SeparatrixTubes->GetMapper())->SetInputData(tubes->GetOutput());
    }
  }
  return true;
}

void vtkNRoSySurfaceLICOverlays::AddToRenderer(vtkRenderer* ren)
{
  if (!ren)
  {
    return;
  }
  ren->AddActor(this->Positive);
  ren->AddActor(this->Negative);
  ren->AddActor(this->SeparatrixTubes);
}

void vtkNRoSySurfaceLICOverlays::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Input: " << this->Input.Get() << "\n";
  os << indent << "InputArrayName: " << (this->InputArrayName ? this->InputArrayName : "(active vectors)") << "\n";
  os << indent << "Order: " << this->Order << "\n";
  os << indent << "SphereRadius: " << this->SphereRadius << "\n";
  os << indent << "TubeRadius: " << this->TubeRadius << "\n";
  os << indent << "Separatrices: " << (this->Separatrices ? "On" : "Off") << "\n";
  os << indent << "SeparatrixMaximumLength: " << this->SeparatrixMaximumLength << "\n";
  os << indent << "NumberOfPositiveSingularities: " << this->NumberOfPositiveSingularities << "\n";
  os << indent << "NumberOfNegativeSingularities: " << this->NumberOfNegativeSingularities << "\n";
  os << indent << "NumberOfSeparatrices: " << this->NumberOfSeparatrices << "\n";
}
