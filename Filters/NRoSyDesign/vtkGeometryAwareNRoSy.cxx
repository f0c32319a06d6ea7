#include "vtkGeometryAwareNRoSy.h"

#include "tsGeometryAwareNRoSy.h"
#include "tsNRoSyDesignOutput.h"
#include "tsNRoSyInput.h"

#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkGeometryAwareNRoSy);

//------------------------------------------------------------------------------
void vtkGeometryAwareNRoSy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Order: " << this->Order << "\n";
  os << indent << "StrongAreaFraction: " << this->StrongAreaFraction << "\n";
  os << indent << "SingularityDistance: " << this->SingularityDistance << "\n";
  os << indent << "CurvatureSmoothing: " << this->CurvatureSmoothing << "\n";
  os << indent << "CurvatureTensorSmoothing: " << this->CurvatureTensorSmoothing << "\n";
  os << indent << "CancelClosePairs: " << this->CancelClosePairs << "\n";
  os << indent << "MaximumRounds: " << this->MaximumRounds << "\n";
  os << indent << "AlignmentWeight: " << this->AlignmentWeight << "\n";
  os << indent << "AlignmentIterations: " << this->AlignmentIterations << "\n";
  os << indent << "AlignmentRelease: " << this->AlignmentRelease << "\n";
  os << indent << "ConeFallback: " << this->ConeFallback << "\n";
  os << indent << "GlobalFallback: " << this->GlobalFallback << "\n";
  os << indent << "SmoothOppositePairs: " << this->SmoothOppositePairs << "\n";
  os << indent << "PairSmoothingRings: " << this->PairSmoothingRings << "\n";
  os << indent << "PairSmoothingDeviation: " << this->PairSmoothingDeviation << "\n";
  os << indent << "PairSmoothingHolonomy: " << this->PairSmoothingHolonomy << "\n";
  os << indent << "PairSmoothingCascade: " << (this->PairSmoothingCascade ? "On" : "Off") << "\n";
  os << indent << "SwarmAccumulate: " << (this->SwarmAccumulate ? "On" : "Off") << "\n";
  os << indent << "PeriodJumpCancellation: " << (this->PeriodJumpCancellation ? "On" : "Off") << "\n";
  os << indent << "PeriodJumpRings: " << this->PeriodJumpRings << "\n";
  os << indent << "SwarmRounds: " << this->SwarmRounds << "\n";
  os << indent << "SwarmDeviation: " << this->SwarmDeviation << "\n";
  os << indent << "SpreadDiskZeros: " << this->SpreadDiskZeros << "\n";
}

//------------------------------------------------------------------------------
int vtkGeometryAwareNRoSy::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkGeometryAwareNRoSy::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  tensorscope::TriangleMesh mesh;
  std::string problem = tensorscope::MeshFromPolyData(input, mesh);
  if (problem.empty())
  {
    problem = tensorscope::CheckDesignMesh(mesh, true);
  }
  if (!problem.empty())
  {
    vtkErrorMacro("Geometry-aware N-RoSy: " << problem << ".");
    return 0;
  }
  tensorscope::RoSyConnection frames;
  frames.Build(mesh);
  tensorscope::GeometryAwareOptions opt;
  opt.N = this->Order;
  opt.StrongAreaFraction = this->StrongAreaFraction;
  opt.SingularityDistance = this->SingularityDistance;
  opt.CurvatureSmoothing = this->CurvatureSmoothing;
  opt.CurvatureTensorSmoothing = this->CurvatureTensorSmoothing;
  opt.CancelClosePairs = this->CancelClosePairs;
  opt.MaximumRounds = this->MaximumRounds;
  opt.AlignmentWeight = this->AlignmentWeight;
  opt.AlignmentIterations = this->AlignmentIterations;
  opt.AlignmentRelease = this->AlignmentRelease;
  opt.ConeFallback = this->ConeFallback;
  opt.GlobalFallback = this->GlobalFallback;
  opt.SmoothOppositePairs = this->SmoothOppositePairs;
  opt.PairSmoothingRings = this->PairSmoothingRings;
  opt.PairSmoothingDeviation = this->PairSmoothingDeviation;
  opt.PairSmoothingHolonomy = this->PairSmoothingHolonomy;
  opt.SwarmAccumulate = this->SwarmAccumulate;
  if (!this->PairSmoothingCascade)
  {
    opt.PairSmoothingCascade.clear();
  }
  opt.PeriodJumpCancellation = this->PeriodJumpCancellation;
  opt.PeriodJumpRings = this->PeriodJumpRings;
  opt.SwarmRounds = this->SwarmRounds;
  opt.SwarmDeviation = this->SwarmDeviation;
  opt.SpreadDiskZeros = this->SpreadDiskZeros;
  this->UpdateProgress(0.1);
  const tensorscope::GeometryAwareResult res = tensorscope::GeometryAwareField(mesh, frames, opt);
  if (!res.Error.empty())
  {
    vtkErrorMacro("Geometry-aware N-RoSy: " << res.Error << ".");
    return 0;
  }
  this->UpdateProgress(0.9);
  output->ShallowCopy(input);
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(tensorscope::FieldToArray(frames, res.Final, "RoSyField", true));
  pd->AddArray(tensorscope::FieldToArray(frames, res.Initial, "InitialRoSyField", true));
  const vtkIdType np = input->GetNumberOfPoints();
  vtkNew<vtkIntArray> mask;
  mask->SetName("ConstraintMask");
  mask->SetNumberOfTuples(np);
  vtkNew<vtkIntArray> region;
  region->SetName("RelaxationRegion");
  region->SetNumberOfTuples(np);
  tensorscope::RoSyField cons;
  cons.N = this->Order;
  cons.W.assign(res.ConstraintValue.begin(), res.ConstraintValue.end());
  for (vtkIdType v = 0; v < np; ++v)
  {
    mask->SetValue(v, res.Constrained[v]);
    region->SetValue(v, res.Region[v]);
  }
  pd->AddArray(mask);
  pd->AddArray(region);
  // (unit at the constrained vertices, zero elsewhere)
  pd->AddArray(tensorscope::FieldToArray(frames, cons, "ConstraintVectors", false));
  pd->SetActiveVectors("RoSyField");
  tensorscope::SetRoSyOrder(output, this->Order);
  tensorscope::AddFieldInt(output, "InitialSingularities", res.InitialSingularities);
  tensorscope::AddFieldInt(output, "FinalSingularities", res.FinalSingularities);
  tensorscope::AddFieldInt(output, "Collapses", res.Collapses);
  tensorscope::AddFieldInt(output, "Rounds", res.Rounds);
  tensorscope::AddFieldValue(output, "AlignmentWeight", res.AlignmentWeight);
  tensorscope::AddFieldValue(output, "SingularityDistance", res.SingularityDistance);
  tensorscope::AddFieldValue(output, "MinimumSingularityDistance", res.MinimumFinalDistance);
  tensorscope::AddFieldValue(output, "MeanDeviation", res.MeanDeviation);
  tensorscope::AddFieldValue(output, "RawMeanDeviation", res.RawMeanDeviation);
  tensorscope::AddFieldValue(output, "RawConstraintDeviation", res.RawConstraintDeviation);
  tensorscope::AddFieldInt(output, "Cancellations", res.Cancellations);
  tensorscope::AddFieldInt(output, "PairSmoothings", res.PairSmoothings);
  tensorscope::AddFieldInt(output, "SwarmRounds", res.SwarmRounds);
  tensorscope::AddFieldInt(output, "PeriodJumpCancellations", res.PeriodJumpCancellations);
  tensorscope::AddFieldInt(output, "UsedGlobalSolve", res.UsedGlobalSolve ? 1 : 0);
  if (!res.Note.empty())
  {
    vtkDebugMacro("Geometry-aware N-RoSy: " << res.Note);
  }
  return 1;
}
