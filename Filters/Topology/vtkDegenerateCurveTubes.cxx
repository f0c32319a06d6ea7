#include "vtkDegenerateCurveTubes.h"

#include "vtkDegenerateCurves.h"

#include "vtkAppendPolyData.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkGlyph3D.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTubeFilter.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>

vtkStandardNewMacro(vtkDegenerateCurveTubes);

//------------------------------------------------------------------------------
vtkDegenerateCurveTubes::vtkDegenerateCurveTubes()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
void vtkDegenerateCurveTubes::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TubeRadius: " << this->TubeRadius << "\n";
  os << indent << "SphereRadiusFactor: " << this->SphereRadiusFactor << "\n";
  os << indent << "NumberOfSides: " << this->NumberOfSides << "\n";
}

//------------------------------------------------------------------------------
int vtkDegenerateCurveTubes::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

namespace
{
vtkSmartPointer<vtkUnsignedCharArray> Colors(vtkIdType n)
{
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(n);
  return colors;
}
}

//------------------------------------------------------------------------------
int vtkDegenerateCurveTubes::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* curves = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* transitions =
    inputVector[1]->GetNumberOfInformationObjects() ? vtkPolyData::GetData(inputVector[1], 0) : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!curves)
  {
    vtkErrorMacro("Degenerate curve tubes: input 0 must be vtkDegenerateCurves' curves.");
    return 0;
  }
  if (curves->GetNumberOfPoints() == 0)
  {
    return 1; // no curves: nothing to draw
  }
  vtkDataArray* type = curves->GetPointData()->GetArray("DegenerateType");
  if (!type)
  {
    vtkErrorMacro("Degenerate curve tubes: the input has no \"DegenerateType\" point array; "
                  "connect vtkDegenerateCurves' first output.");
    return 0;
  }
  double radius = this->TubeRadius;
  if (radius <= 0.0)
  {
    double b[6];
    curves->GetBounds(b);
    const double diagonal = std::sqrt(
      (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
    radius = 0.004 * (diagonal > 0 ? diagonal : 1.0);
  }

  vtkNew<vtkPolyData> colored;
  colored->ShallowCopy(curves);
  auto colors = Colors(curves->GetNumberOfPoints());
  for (vtkIdType i = 0; i < curves->GetNumberOfPoints(); ++i)
  {
    double rgb[3];
    vtkDegenerateCurves::GetDegenerateTypeColor(static_cast<int>(type->GetComponent(i, 0)), rgb);
    colors->SetTuple3(i, 255 * rgb[0], 255 * rgb[1], 255 * rgb[2]);
  }
  colored->GetPointData()->Initialize();
  colored->GetCellData()->Initialize();
  colored->GetPointData()->SetScalars(colors);

  vtkNew<vtkTubeFilter> tubes;
  tubes->SetInputData(colored);
  tubes->SetRadius(radius);
  tubes->SetNumberOfSides(this->NumberOfSides);
  tubes->CappingOn();
  tubes->Update();

  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(tubes->GetOutput());
  if (transitions && transitions->GetNumberOfPoints() > 0)
  {
    vtkNew<vtkPolyData> centers;
    centers->SetPoints(transitions->GetPoints());
    auto white = Colors(transitions->GetNumberOfPoints());
    white->Fill(255);
    centers->GetPointData()->SetScalars(white);
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(this->SphereRadiusFactor * radius);
    sphere->SetThetaResolution(16);
    sphere->SetPhiResolution(12);
    vtkNew<vtkGlyph3D> glyphs;
    glyphs->SetInputData(centers);
    glyphs->SetSourceConnection(sphere->GetOutputPort());
    glyphs->SetScaleModeToDataScalingOff();
    glyphs->SetColorModeToColorByScalar();
    glyphs->Update();
    append->AddInputData(glyphs->GetOutput());
  }
  append->Update();
  output->ShallowCopy(append->GetOutput());
  return 1;
}
