#include "vtkLinearTensorFieldSource.h"

#include "tsAnalyticFlows.h"

#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkExtentTranslator.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkLinearTensorFieldSource);

//------------------------------------------------------------------------------
vtkLinearTensorFieldSource::vtkLinearTensorFieldSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
void vtkLinearTensorFieldSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto print = [&](const char* label, const double* v, int n) {
    os << indent << label << ":";
    for (int i = 0; i < n; ++i)
    {
      os << " " << v[i];
    }
    os << "\n";
  };
  print("T0", this->T0, 9);
  print("Tx", this->Tx, 9);
  print("Ty", this->Ty, 9);
  print("Tz", this->Tz, 9);
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << "\n";
  print("Bounds", this->Bounds, 6);
  os << indent << "OutputType: " << (this->OutputType == TETRAHEDRA ? "Tetrahedra" : "ImageData")
     << "\n";
  os << indent << "TensorArrayName: " << this->TensorArrayName << "\n";
}

//------------------------------------------------------------------------------
void vtkLinearTensorFieldSource::EvaluateTensor(const double x[3], double t[9])
{
  tensorscope::LinearTensorField field;
  field.T0 = tensorscope::TensorFrom9(this->T0);
  field.Tx = tensorscope::TensorFrom9(this->Tx);
  field.Ty = tensorscope::TensorFrom9(this->Ty);
  field.Tz = tensorscope::TensorFrom9(this->Tz);
  tensorscope::TensorTo9(field.Evaluate(x), t);
}

//------------------------------------------------------------------------------
int vtkLinearTensorFieldSource::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkLinearTensorFieldSource::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* current = outInfo->Get(vtkDataObject::DATA_OBJECT());
  const char* wanted = this->OutputType == TETRAHEDRA ? "vtkUnstructuredGrid" : "vtkImageData";
  if (!current || !current->IsA(wanted))
  {
    vtkSmartPointer<vtkDataObject> output;
    if (this->OutputType == TETRAHEDRA)
    {
      output = vtkSmartPointer<vtkUnstructuredGrid>::New();
    }
    else
    {
      output = vtkSmartPointer<vtkImageData>::New();
    }
    outInfo->Set(vtkDataObject::DATA_OBJECT(), output);
  }
  return 1;
}

namespace
{
void Geometry(const int dims[3], const double bounds[6], double origin[3], double spacing[3])
{
  for (int a = 0; a < 3; ++a)
  {
    origin[a] = bounds[2 * a];
    spacing[a] = (bounds[2 * a + 1] - bounds[2 * a]) / (dims[a] - 1);
  }
}
}

//------------------------------------------------------------------------------
int vtkLinearTensorFieldSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  for (int a = 0; a < 3; ++a)
  {
    if (this->Dimensions[a] < 2 || !(this->Bounds[2 * a + 1] > this->Bounds[2 * a]))
    {
      vtkErrorMacro("Linear tensor field: Dimensions must be >= 2 and Bounds min < max on every "
                    "axis; axis "
        << a << " has " << this->Dimensions[a] << " points over [" << this->Bounds[2 * a] << ", "
        << this->Bounds[2 * a + 1] << "].");
      return 0;
    }
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (this->OutputType == IMAGE_DATA)
  {
    double origin[3], spacing[3];
    Geometry(this->Dimensions, this->Bounds, origin, spacing);
    int extent[6] = { 0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0,
      this->Dimensions[2] - 1 };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
    outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
    outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  }
  else
  {
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
    outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkLinearTensorFieldSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int extent[6] = { 0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0,
    this->Dimensions[2] - 1 };
  if (this->OutputType == IMAGE_DATA)
  {
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  }
  else
  {
    // This piece's block of voxels.
    const int piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
    const int pieces = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
    const int whole[6] = { extent[0], extent[1], extent[2], extent[3], extent[4], extent[5] };
    vtkNew<vtkExtentTranslator> translator;
    translator->PieceToExtentThreadSafe(piece, pieces, 0, const_cast<int*>(whole), extent,
      vtkExtentTranslator::BLOCK_MODE, 0);
  }

  double origin[3], spacing[3];
  Geometry(this->Dimensions, this->Bounds, origin, spacing);
  vtkNew<vtkImageData> image;
  image->SetExtent(extent);
  image->SetOrigin(origin);
  image->SetSpacing(spacing);
  const vtkIdType n = image->GetNumberOfPoints();

  tensorscope::LinearTensorField field;
  field.T0 = tensorscope::TensorFrom9(this->T0);
  field.Tx = tensorscope::TensorFrom9(this->Tx);
  field.Ty = tensorscope::TensorFrom9(this->Ty);
  field.Tz = tensorscope::TensorFrom9(this->Tz);
  vtkNew<vtkDoubleArray> tensors;
  tensors->SetName(this->TensorArrayName.c_str());
  tensors->SetNumberOfComponents(9);
  tensors->SetNumberOfTuples(n);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    double p[3];
    for (vtkIdType id = begin; id < end; ++id)
    {
      image->GetPoint(id, p);
      tensorscope::TensorTo9(field.Evaluate(p), tensors->GetPointer(9 * id));
    }
  });
  image->GetPointData()->SetTensors(tensors);

  if (this->OutputType == IMAGE_DATA)
  {
    vtkImageData::GetData(outInfo)->ShallowCopy(image);
    return 1;
  }
  if (extent[1] < extent[0] || image->GetNumberOfCells() == 0)
  {
    return 1; // an empty piece
  }
  vtkNew<vtkDataSetTriangleFilter> tetrahedralize;
  tetrahedralize->SetInputData(image);
  tetrahedralize->Update();
  vtkUnstructuredGrid::GetData(outInfo)->ShallowCopy(tetrahedralize->GetOutput());
  return 1;
}
