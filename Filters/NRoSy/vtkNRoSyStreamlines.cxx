#include "vtkNRoSyStreamlines.h"

#include "tsNRoSyInput.h"
#include "tsNRoSyStreamlines.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkCellData.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"

vtkStandardNewMacro(vtkNRoSyStreamlines);

class vtkNRoSyStreamlinesInternals
{
public:
  tensorscope::NRoSyInput Prepared;
};

//------------------------------------------------------------------------------
vtkNRoSyStreamlines::vtkNRoSyStreamlines()
  : Internals(new vtkNRoSyStreamlinesInternals)
{
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
}

//------------------------------------------------------------------------------
vtkNRoSyStreamlines::~vtkNRoSyStreamlines()
{
  delete this->Internals;
}

//------------------------------------------------------------------------------
void vtkNRoSyStreamlines::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Order: " << this->Order << "\n";
  os << indent << "EvenlySpaced: " << this->EvenlySpaced << "\n";
  os << indent << "SeparationDistance: " << this->SeparationDistance << "\n";
  os << indent << "TestDistanceRatio: " << this->TestDistanceRatio << "\n";
  os << indent << "StepLength: " << this->StepLength << "\n";
  os << indent << "MaximumLength: " << this->MaximumLength << "\n";
  os << indent << "MaximumNumberOfSteps: " << this->MaximumNumberOfSteps << "\n";
}

//------------------------------------------------------------------------------
int vtkNRoSyStreamlines::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkNRoSyStreamlines::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkDataSet* seeds =
    inputVector[1]->GetNumberOfInformationObjects() ? vtkDataSet::GetData(inputVector[1], 0) : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  // (selected first: it sets association)
  vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector, association);
  tensorscope::NRoSyInput& in = this->Internals->Prepared;
  std::string problem = tensorscope::PrepareNRoSyInput(this, selected, association, input, this->Order, in);
  const bool even = this->EvenlySpaced || !seeds;
  if (problem.empty() && !even && seeds->GetNumberOfPoints() == 0)
  {
    problem = "the seed input has no points";
  }
  if (!problem.empty())
  {
    vtkErrorMacro("N-RoSy streamlines: " << problem << ".");
    return 0;
  }
  const double h = in.Mesh.MeanEdgeLength();
  const double diagonal = input->GetLength();
  tensorscope::RoSyStreamlineOptions o;
  o.StepLength = this->StepLength * h;
  o.MaximumSteps = this->MaximumNumberOfSteps;
  o.MaximumLength = this->MaximumLength * diagonal;
  const int n = in.Field.N;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdTypeArray> seedId;
  seedId->SetName("SeedId");
  vtkNew<vtkIntArray> family;
  family->SetName("Family");
  auto add = [&](const std::vector<Eigen::Vector3d>& pts, vtkIdType seed, int fam) {
    if (pts.size() < 2)
      return;
    lines->InsertNextCell(static_cast<int>(pts.size()));
    for (const auto& p : pts)
      lines->InsertCellPoint(points->InsertNextPoint(p.data()));
    seedId->InsertNextValue(seed);
    family->InsertNextValue(fam);
  };
  if (even)
  {
    tensorscope::RoSyEvenlySpacedOptions eo;
    eo.Separation = this->SeparationDistance * diagonal;
    eo.TestRatio = this->TestDistanceRatio;
    eo.Line = o;
    for (const auto& l : tensorscope::EvenlySpacedStreamlines(in.Mesh, in.Frames, in.Field, eo))
      add(l.Points, l.Seed, 0);
  }
  else
  {
    vtkNew<vtkStaticCellLocator> locator;
    locator->SetDataSet(input);
    locator->BuildLocator();
    tensorscope::RoSyTracer tracer(in.Mesh, in.Frames, in.Field);
    const int families = n % 2 == 0 ? n / 2 : n;
    for (vtkIdType s = 0; s < seeds->GetNumberOfPoints(); ++s)
    {
      double x[3], closest[3], dist2;
      seeds->GetPoint(s, x);
      vtkIdType cell;
      int sub;
      locator->FindClosestPoint(x, closest, cell, sub, dist2);
      if (cell < 0)
        continue;
      const int t = static_cast<int>(cell);
      const Eigen::Vector3d p(closest[0], closest[1], closest[2]);
      const std::complex<double> w = tracer.Value(t, tensorscope::Barycentric(in.Mesh, t, p));
      Eigen::Vector3d f1, f2;
      tensorscope::RoSyConnection::FaceFrame(in.Mesh, t, f1, f2);
      for (int k = 0; k < families; ++k)
      {
        const double theta = (std::arg(w) + tensorscope::RoSyTwoPi * k) / n;
        const Eigen::Vector3d m = std::cos(theta) * f1 + std::sin(theta) * f2;
        const tensorscope::RoSyStreamline fwd = tracer.Trace(t, p, m, 1.0, o);
        const tensorscope::RoSyStreamline bwd = tracer.Trace(t, p, -m, n % 2 == 0 ? 1.0 : -1.0, o);
        std::vector<Eigen::Vector3d> pts(bwd.Points.rbegin(), bwd.Points.rend());
        pts.insert(pts.end(), fwd.Points.begin() + 1, fwd.Points.end());
        add(pts, s, k);
      }
      if (s % 64 == 0)
      {
        this->UpdateProgress(static_cast<double>(s) / seeds->GetNumberOfPoints());
        if (this->CheckAbort())
          break;
      }
    }
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetCellData()->AddArray(seedId);
  output->GetCellData()->AddArray(family);
  tensorscope::SetRoSyOrder(output, n);
  return 1;
}
