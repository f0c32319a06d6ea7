#include "vtkTracelessSurface.h"

#include "tsNeutralSurface.h"
#include "tsSymmetricTensor.h"
#include "tsFilterSupport.h"

#include "vtkCellData.h"
#include "vtkCommunicator.h"
#include "vtkContour3DLinearGrid.h"
#include "vtkContourFilter.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkExtractCells.h"
#include "vtkFlyingEdges3D.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkTracelessSurface);

//------------------------------------------------------------------------------
vtkTracelessSurface::vtkTracelessSurface()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::TENSORS);
}

//------------------------------------------------------------------------------
void vtkTracelessSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TraceTolerance: " << this->TraceTolerance << "\n";
  os << indent << "ComputeNormals: " << (this->ComputeNormals ? "On" : "Off") << "\n";
}

//------------------------------------------------------------------------------
int vtkTracelessSurface::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkTracelessSurface::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Traceless surface: the input must be a vtkDataSet.");
    return 0;
  }
  const bool parallel = tensorscope::IsDistributed(outputVector);
  vtkDataArray* tensors = nullptr;
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  std::string name;
  // (selected first: it sets association)
  vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector, association);
  const std::string problem = tensorscope::CheckTensorInput(this, selected, association, input, parallel,
    tensors, name, "the surface needs");
  if (!problem.empty())
  {
    vtkErrorMacro("Traceless surface: " << problem << ".");
    return 0;
  }

  // Trace, symmetric tensor (9 components) and the largest |trace| and ||T||.
  const vtkIdType n = input->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> trace;
  trace->SetName("Trace");
  trace->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> tensor9;
  tensor9->SetName("Tensor");
  tensor9->SetNumberOfComponents(9);
  tensor9->SetNumberOfTuples(n);
  struct Extremes
  {
    double Trace = 0.0;
    double Magnitude = 0.0;
  };
  vtkSMPThreadLocal<Extremes> local;
  const int nc = n > 0 ? tensors->GetNumberOfComponents() : 9;
  // Ghost points (another piece owns them) do not count in the extremes: a
  // downstream filter's ghost request may bring points whose derived values
  // (a gradient at the outer ghost layer) are one-sided.
  vtkUnsignedCharArray* pointGhosts = input->GetPointGhostArray();
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    Extremes& e = local.Local();
    double c[9];
    for (vtkIdType i = begin; i < end; ++i)
    {
      tensors->GetTuple(i, c);
      const tensorscope::Matrix3 t =
        tensorscope::SymmetricPart(tensorscope::TensorFromComponents(c, nc));
      double t9[9];
      tensorscope::TensorTo9(t, t9);
      tensor9->SetTypedTuple(i, t9);
      trace->SetValue(i, t.trace());
      if (pointGhosts && (pointGhosts->GetValue(i) & vtkDataSetAttributes::DUPLICATEPOINT))
      {
        continue;
      }
      e.Trace = std::max(e.Trace, std::abs(t.trace()));
      e.Magnitude = std::max(e.Magnitude, t.norm());
    }
  });
  double extremes[2] = { 0.0, 0.0 };
  for (const Extremes& e : local)
  {
    extremes[0] = std::max(extremes[0], e.Trace);
    extremes[1] = std::max(extremes[1], e.Magnitude);
  }
  if (parallel)
  {
    double global[2] = { 0.0, 0.0 };
    vtkMultiProcessController::GetGlobalController()->AllReduce(
      extremes, global, 2, vtkCommunicator::MAX_OP);
    extremes[0] = global[0];
    extremes[1] = global[1];
  }
  if (n == 0)
  {
    return 1; // an empty piece of a distributed data set
  }
  if (extremes[0] <= this->TraceTolerance * extremes[1])
  {
    vtkWarningMacro("Traceless surface: the tensor field "
      << name << " is traceless everywhere (max |trace| = " << extremes[0] << " <= "
      << this->TraceTolerance << " max ||T|| = " << this->TraceTolerance * extremes[1]
      << "; e.g. the rate of strain of a divergence-free flow): a traceless volume, no surface.");
    return 1;
  }
  this->UpdateProgress(0.2);

  // The contour's input: the structure, the trace and the tensor; cells that
  // another piece owns (duplicate ghosts) removed.
  vtkSmartPointer<vtkDataSet> copy = vtk::TakeSmartPointer(input->NewInstance());
  copy->CopyStructure(input);
  copy->GetPointData()->AddArray(tensor9);
  copy->GetPointData()->SetScalars(trace);
  vtkSmartPointer<vtkDataSet> contourInput = copy;
  if (vtkUnsignedCharArray* ghosts = input->GetCellGhostArray())
  {
    vtkNew<vtkIdList> owned;
    for (vtkIdType c = 0; c < ghosts->GetNumberOfTuples(); ++c)
    {
      if (!(ghosts->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL))
      {
        owned->InsertNextId(c);
      }
    }
    if (owned->GetNumberOfIds() < input->GetNumberOfCells())
    {
      vtkNew<vtkExtractCells> extract;
      extract->SetInputData(copy);
      extract->SetCellList(owned);
      extract->Update();
      contourInput = extract->GetOutput();
    }
  }

  vtkSmartPointer<vtkPolyData> surface;
  auto* grid = vtkUnstructuredGrid::SafeDownCast(contourInput);
  bool allTets = false;
  if (grid)
  {
    allTets = true;
    vtkUnsignedCharArray* types = grid->GetDistinctCellTypesArray();
    for (vtkIdType i = 0; i < types->GetNumberOfTuples(); ++i)
    {
      allTets = allTets && types->GetValue(i) == VTK_TETRA;
    }
  }
  if (vtkImageData::SafeDownCast(contourInput))
  {
    vtkNew<vtkFlyingEdges3D> contour;
    contour->SetInputData(contourInput);
    contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Trace");
    contour->SetValue(0, 0.0);
    contour->SetComputeNormals(this->ComputeNormals);
    contour->ComputeGradientsOff();
    contour->ComputeScalarsOn();
    contour->InterpolateAttributesOn();
    contour->Update();
    surface = contour->GetOutput();
  }
  else if (allTets)
  {
    vtkNew<vtkContour3DLinearGrid> contour;
    contour->SetInputData(contourInput);
    contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Trace");
    contour->SetValue(0, 0.0);
    contour->MergePointsOn();
    contour->InterpolateAttributesOn();
    contour->SetComputeNormals(this->ComputeNormals);
    contour->ComputeScalarsOn();
    contour->Update();
    surface = vtkPolyData::SafeDownCast(contour->GetOutputDataObject(0));
  }
  else
  {
    vtkNew<vtkContourFilter> contour;
    contour->SetInputData(contourInput);
    contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Trace");
    contour->SetValue(0, 0.0);
    contour->ComputeNormalsOff();
    contour->ComputeScalarsOn();
    contour->Update();
    surface = vtkPolyData::SafeDownCast(contour->GetOutputDataObject(0));
    if (surface && this->ComputeNormals)
    {
      vtkNew<vtkPolyDataNormals> normals;
      normals->SetInputData(surface);
      normals->SplittingOff();
      normals->ConsistencyOn();
      normals->Update();
      surface = normals->GetOutput();
    }
  }
  if (!surface)
  {
    vtkErrorMacro("Traceless surface: contouring produced no polygonal output.");
    return 0;
  }
  this->UpdateProgress(0.8);

  output->ShallowCopy(surface);
  output->GetCellData()->Initialize();
  vtkPointData* pd = output->GetPointData();
  vtkDataArray* t9 = pd->GetArray("Tensor");
  const vtkIdType m = output->GetNumberOfPoints();
  if (m > 0 && !t9)
  {
    vtkErrorMacro("Traceless surface: contouring lost the tensor array.");
    output->Initialize();
    return 0;
  }
  auto makeArray = [&](const char* arrayName) {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(arrayName);
    a->SetNumberOfTuples(m);
    return a;
  };
  auto magnitude = makeArray("Magnitude");
  auto determinant = makeArray("Determinant");
  auto mode = makeArray("Mode");
  auto deviator = makeArray("DeviatorMagnitude");
  auto traceOut = makeArray("Trace");
  vtkSMPTools::For(0, m, [&](vtkIdType begin, vtkIdType end) {
    double c[9];
    for (vtkIdType i = begin; i < end; ++i)
    {
      t9->GetTuple(i, c);
      const tensorscope::Matrix3 t = tensorscope::TensorFrom9(c);
      traceOut->SetValue(i, t.trace());
      magnitude->SetValue(i, t.norm());
      determinant->SetValue(i, t.determinant());
      const auto a = tensorscope::degenerate::detail::DeviatorComponents(t);
      mode->SetValue(i, tensorscope::neutral::ModeOfDeviator(a));
      deviator->SetValue(i, std::sqrt(tensorscope::degenerate::detail::FrobeniusSquared(a)));
    }
  });
  pd->RemoveArray("Trace");
  pd->AddArray(traceOut);
  pd->AddArray(magnitude);
  pd->AddArray(determinant);
  pd->AddArray(deviator);
  pd->SetScalars(mode);
  pd->SetTensors(t9);
  this->UpdateProgress(1.0);
  return 1;
}
