// Bad input: every case gets a vtkErrorMacro naming the problem, RequestData
// fails (the executive reports 0) and the output holds no partial result.
#include "tsTestUtilities.h"

#include "vtkABCFlowSource.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkLinearTensorFieldSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRateOfStrainTensor.h"
#include "vtkSullivanVortexSource.h"
#include "vtkTensorInvariants.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <limits>

namespace
{
vtkSmartPointer<vtkImageData> Image(int nx, int ny, int nz, int components, const char* name)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    a->SetValue(i, 0.01 * (i % 17));
  }
  image->GetPointData()->AddArray(a);
  return image;
}

/// Runs @p filter on @p input asking for array @p name; expects failure with
/// an error containing @p expected.
template <typename Filter>
void ExpectFailure(vtkDataObject* input, const char* name, const std::string& expected)
{
  vtkNew<Filter> filter;
  tstest::ErrorObserver errors;
  errors.Watch(filter);
  errors.Watch(filter->GetExecutive());
  filter->SetInputData(input);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name);
  EXPECT_EQ(tstest::UpdateAndReport(filter), 0) << expected;
  EXPECT_TRUE(errors.Contains(expected)) << "wanted '" << expected << "' in: " << errors.All();
  vtkDataSet* out = filter->GetOutput();
  EXPECT_TRUE(!out || out->GetPointData()->GetNumberOfArrays() == 0) << "partial output";
}
}

TEST(BadInput, MissingArray)
{
  auto image = Image(4, 4, 4, 3, "Velocity");
  ExpectFailure<vtkRateOfStrainTensor>(image, "Speed", "no point data array 'Speed'");
  ExpectFailure<vtkTensorInvariants>(image, "Stress", "no point data array 'Stress'");
}

TEST(BadInput, UnsetArrayFallsBackToAFittingArray)
{
  // An empty array name (as an unset ParaView property leaves it) and no
  // active vectors: the first 3-component point array is used.
  auto image = Image(5, 5, 5, 3, "U");
  vtkNew<vtkRateOfStrainTensor> strain;
  strain->SetInputData(image);
  strain->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "");
  EXPECT_EQ(tstest::UpdateAndReport(strain), 1);
  EXPECT_NE(strain->GetOutput()->GetPointData()->GetArray("RateOfStrain"), nullptr);
  // Nothing that fits: a clear error.
  auto flat = Image(5, 5, 5, 2, "Q");
  ExpectFailure<vtkRateOfStrainTensor>(flat, "", "no input array selected");
  ExpectFailure<vtkTensorInvariants>(image, "", "no input array selected");
}

TEST(BadInput, WrongComponentCount)
{
  auto image = Image(4, 4, 4, 2, "Velocity");
  ExpectFailure<vtkRateOfStrainTensor>(image, "Velocity", "has 2 components; expected 3, 6 or 9");
  auto vectors = Image(4, 4, 4, 3, "Velocity");
  ExpectFailure<vtkTensorInvariants>(vectors, "Velocity", "has 3 components; expected 6 or 9");
}

TEST(BadInput, NonFiniteValues)
{
  // Missing everywhere is an error; a few NaN/Inf values are missing values
  // (tested with the filters that leave them out).
  for (double bad : { std::numeric_limits<double>::quiet_NaN(),
         std::numeric_limits<double>::infinity() })
  {
    auto image = Image(4, 4, 4, 3, "Velocity");
    image->GetPointData()->GetArray("Velocity")->Fill(bad);
    ExpectFailure<vtkRateOfStrainTensor>(image, "Velocity",
      "every one of the 64 tuples of input array 'Velocity' is NaN or Inf (missing)");
    auto tensors = Image(4, 4, 4, 9, "T");
    tensors->GetPointData()->GetArray("T")->Fill(bad);
    ExpectFailure<vtkTensorInvariants>(tensors, "T", "is NaN or Inf (missing): nothing is left");
  }
}

TEST(BadInput, EmptyDataSet)
{
  vtkNew<vtkUnstructuredGrid> empty;
  ExpectFailure<vtkRateOfStrainTensor>(empty, "Velocity", "empty");
  ExpectFailure<vtkTensorInvariants>(empty, "T", "empty");
  vtkNew<vtkImageData> emptyImage;
  ExpectFailure<vtkRateOfStrainTensor>(emptyImage, "Velocity", "empty");
}

TEST(BadInput, TwoDimensionalImage)
{
  auto flat = Image(8, 8, 1, 3, "Velocity");
  ExpectFailure<vtkRateOfStrainTensor>(flat, "Velocity", "2D grid (dimensions 8 x 8 x 1)");
  // Invariants are pointwise: a 2D image of tensors is valid input.
  auto tensors = Image(8, 8, 1, 9, "T");
  vtkNew<vtkTensorInvariants> invariants;
  invariants->SetInputData(tensors);
  invariants->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "T");
  EXPECT_EQ(tstest::UpdateAndReport(invariants), 1);
  EXPECT_NE(invariants->GetOutput()->GetPointData()->GetArray("Mode"), nullptr);
}

TEST(BadInput, PolyDataWithoutCells)
{
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> velocity;
  velocity->SetName("Velocity");
  velocity->SetNumberOfComponents(3);
  for (int i = 0; i < 10; ++i)
  {
    points->InsertNextPoint(i, i * i, 0.5 * i);
    velocity->InsertNextTuple3(1, 0, 0);
  }
  cloud->SetPoints(points);
  cloud->GetPointData()->AddArray(velocity);
  ExpectFailure<vtkRateOfStrainTensor>(cloud, "Velocity", "has 10 points but no cells");
}

TEST(BadInput, SurfaceCellsOnly)
{
  // A triangle surface: no derivative across it, so no 3D rate of strain.
  vtkNew<vtkPolyData> surface;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(0, 1, 0);
  surface->SetPoints(points);
  vtkNew<vtkCellArray> triangles;
  const vtkIdType ids[3] = { 0, 1, 2 };
  triangles->InsertNextCell(3, ids);
  surface->SetPolys(triangles);
  vtkNew<vtkDoubleArray> velocity;
  velocity->SetName("Velocity");
  velocity->SetNumberOfComponents(3);
  velocity->SetNumberOfTuples(3);
  velocity->Fill(1.0);
  surface->GetPointData()->AddArray(velocity);
  ExpectFailure<vtkRateOfStrainTensor>(surface, "Velocity", "only 2D cells");
}

TEST(BadInput, SourceParameters)
{
  vtkNew<vtkSullivanVortexSource> sullivan;
  tstest::ErrorObserver errors;
  errors.Watch(sullivan);
  errors.Watch(sullivan->GetExecutive());
  sullivan->SetViscosity(-1.0);
  EXPECT_EQ(tstest::UpdateAndReport(sullivan), 0);
  EXPECT_TRUE(errors.Contains("Alpha and Viscosity must be positive")) << errors.All();

  vtkNew<vtkABCFlowSource> abc;
  errors.Watch(abc);
  errors.Watch(abc->GetExecutive());
  abc->SetDimensions(0, 4, 4);
  EXPECT_EQ(tstest::UpdateAndReport(abc), 0);
  EXPECT_TRUE(errors.Contains("Dimensions must be at least 1")) << errors.All();
  abc->SetDimensions(4, 4, 4);
  abc->SetBounds(1, 0, 0, 1, 0, 1);
  EXPECT_EQ(tstest::UpdateAndReport(abc), 0);
  EXPECT_TRUE(errors.Contains("min < max")) << errors.All();

  vtkNew<vtkLinearTensorFieldSource> linear;
  errors.Watch(linear);
  errors.Watch(linear->GetExecutive());
  linear->SetDimensions(1, 4, 4);
  EXPECT_EQ(tstest::UpdateAndReport(linear), 0);
  EXPECT_TRUE(errors.Contains("Dimensions must be >= 2")) << errors.All();
}
