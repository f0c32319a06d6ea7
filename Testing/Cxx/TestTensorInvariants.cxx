// vtkTensorInvariants on a linear tensor field with closed-form eigen-structure.
#include "tsTestUtilities.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkLinearTensorFieldSource.h"
#include "vtkPointData.h"
#include "vtkPointDataToCellData.h"
#include "vtkSMPTools.h"
#include "vtkTensorInvariants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

namespace
{
vtkSmartPointer<vtkImageData> DefaultField(int n)
{
  // T = [[x, y, 0], [y, -x, 0], [0, 0, 1]] on [-1, 1]^3: eigenvalues 1, +rho, -rho
  // with rho = sqrt(x^2 + y^2); the eigenvector of 1 is e_z.
  vtkNew<vtkLinearTensorFieldSource> source;
  source->SetDimensions(n, n, 3);
  source->Update();
  return vtkImageData::SafeDownCast(source->GetOutputDataObject(0));
}
}

TEST(TensorInvariants, ClosedFormEigenStructure)
{
  vtkNew<vtkTensorInvariants> invariants;
  invariants->SetInputData(DefaultField(21));
  invariants->Update();
  vtkDataSet* out = invariants->GetOutput();
  vtkPointData* pd = out->GetPointData();
  vtkDataArray* values = pd->GetArray("Eigenvalues");
  vtkDataArray* major = pd->GetArray("MajorEigenvector");
  vtkDataArray* medium = pd->GetArray("MediumEigenvector");
  vtkDataArray* minor = pd->GetArray("MinorEigenvector");
  vtkDataArray* trace = pd->GetArray("Trace");
  vtkDataArray* mode = pd->GetArray("Mode");
  vtkDataArray* cls = pd->GetArray("TensorClass");
  vtkDataArray* disc = pd->GetArray("Discriminant");
  vtkDataArray* det = pd->GetArray("DeviatorDeterminant");
  for (const char* name : { "Magnitude", "DeviatorMagnitude", "LuneRho", "LuneTheta", "LunePhi",
         "LPTypeAngle" })
  {
    ASSERT_NE(pd->GetArray(name), nullptr) << name;
  }
  ASSERT_TRUE(values && major && medium && minor && trace && mode && cls && disc && det);
  int linear = 0, planar = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    const double rho = std::hypot(p[0], p[1]);
    double expected[3] = { 1.0, rho, -rho };
    std::sort(expected, expected + 3, std::greater<double>());
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(values->GetComponent(i, c), expected[c], 1e-14);
    }
    EXPECT_NEAR(trace->GetComponent(i, 0), 1.0, 1e-15);
    // The eigenvector of eigenvalue 1 is +-e_z.
    vtkDataArray* ez = rho < 1.0 ? major : medium;
    if (std::abs(rho - 1.0) > 1e-6)
    {
      EXPECT_NEAR(std::abs(ez->GetComponent(i, 2)), 1.0, 1e-12);
    }
    // Right-handed orthonormal frame.
    double a[3], b[3], c[3];
    major->GetTuple(i, a);
    medium->GetTuple(i, b);
    minor->GetTuple(i, c);
    const double cross[3] = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
      a[0] * b[1] - a[1] * b[0] };
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(cross[k], c[k], 1e-12);
    }
    // 2.2.1: linear iff the deviator's medium eigenvalue (lambda2 - 1/3) < 0.
    const double mediumDeviator = expected[1] - 1.0 / 3.0;
    const int klass = static_cast<int>(cls->GetComponent(i, 0));
    if (mediumDeviator < -1e-9)
    {
      EXPECT_EQ(klass, vtkTensorInvariants::LINEAR);
      EXPECT_GT(mode->GetComponent(i, 0), 0.0);
      ++linear;
    }
    else if (mediumDeviator > 1e-9)
    {
      EXPECT_EQ(klass, vtkTensorInvariants::PLANAR);
      EXPECT_LT(mode->GetComponent(i, 0), 0.0);
      ++planar;
    }
    // Discriminant (eq. 2.22) from the closed-form eigenvalues.
    const double d = (expected[0] - expected[1]) * (expected[1] - expected[2]) *
      (expected[0] - expected[2]);
    EXPECT_NEAR(disc->GetComponent(i, 0), d * d, 1e-12);
    const double m = (expected[0] + expected[1] + expected[2]) / 3.0;
    EXPECT_NEAR(det->GetComponent(i, 0),
      (expected[0] - m) * (expected[1] - m) * (expected[2] - m), 1e-14);
  }
  EXPECT_GT(linear, 0);
  EXPECT_GT(planar, 0);
  // On the z axis (x = y = 0) the tensor is linear degenerate: mode exactly +1.
  int ijk[3] = { 10, 10, 1 };
  const vtkIdType axis = vtkImageData::SafeDownCast(out)->ComputePointId(ijk);
  EXPECT_EQ(mode->GetComponent(axis, 0), 1.0);
  EXPECT_EQ(disc->GetComponent(axis, 0), 0.0);
  EXPECT_NEAR(pd->GetArray("LPTypeAngle")->GetComponent(axis, 0), 2.0 * std::atan(1.0), 1e-15);
  EXPECT_EQ(pd->GetArray("LuneTheta")->GetComponent(axis, 0), -1.0);
}

TEST(TensorInvariants, SixComponentsEqualNine)
{
  vtkSmartPointer<vtkImageData> field = DefaultField(9);
  vtkDataArray* nine = field->GetPointData()->GetArray("Tensor");
  vtkNew<vtkDoubleArray> six;
  six->SetName("Sym");
  six->SetNumberOfComponents(6);
  six->SetNumberOfTuples(nine->GetNumberOfTuples());
  for (vtkIdType i = 0; i < nine->GetNumberOfTuples(); ++i)
  {
    double t[9];
    nine->GetTuple(i, t);
    const double s[6] = { t[0], t[4], t[8], t[1], t[5], t[2] }; // XX YY ZZ XY YZ XZ
    six->SetTuple(i, s);
  }
  field->GetPointData()->AddArray(six);
  auto run = [&](const char* name) {
    vtkNew<vtkTensorInvariants> invariants;
    invariants->SetInputData(field);
    invariants->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name);
    invariants->Update();
    vtkNew<vtkDoubleArray> copy;
    copy->DeepCopy(invariants->GetOutput()->GetPointData()->GetArray("Eigenvalues"));
    return vtkSmartPointer<vtkDoubleArray>(copy);
  };
  auto a = run("Tensor"), b = run("Sym");
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    ASSERT_EQ(a->GetValue(i), b->GetValue(i));
  }
}

TEST(TensorInvariants, CellDataInCellDataOut)
{
  vtkNew<vtkPointDataToCellData> toCells;
  toCells->SetInputData(DefaultField(6));
  vtkNew<vtkTensorInvariants> invariants;
  invariants->SetInputConnection(toCells->GetOutputPort());
  invariants->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "Tensor");
  invariants->Update();
  EXPECT_NE(invariants->GetOutput()->GetCellData()->GetArray("Mode"), nullptr);
  EXPECT_EQ(invariants->GetOutput()->GetPointData()->GetArray("Mode"), nullptr);
}

TEST(TensorInvariants, OptionalOutputsAndThreads)
{
  vtkSmartPointer<vtkImageData> field = DefaultField(33);
  auto run = [&](int threads, bool vectors, bool lune) {
    EXPECT_TRUE(vtkSMPTools::SetBackend("STDThread"));
    vtkSMPTools::Initialize(threads);
    EXPECT_EQ(vtkSMPTools::GetEstimatedNumberOfThreads(), threads);
    vtkNew<vtkTensorInvariants> invariants;
    invariants->SetInputData(field);
    invariants->SetComputeEigenvectors(vectors);
    invariants->SetComputeLuneCoordinates(lune);
    invariants->Update();
    auto out = vtkSmartPointer<vtkImageData>::New();
    out->DeepCopy(invariants->GetOutput());
    return out;
  };
  auto one = run(1, true, true), two = run(2, true, true), bare = run(2, false, false);
  vtkSMPTools::Initialize(0);
  for (const char* name : { "Eigenvalues", "MajorEigenvector", "Mode", "LuneTheta" })
  {
    vtkDataArray* a = one->GetPointData()->GetArray(name);
    vtkDataArray* b = two->GetPointData()->GetArray(name);
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < a->GetNumberOfComponents(); ++c)
      {
        ASSERT_EQ(a->GetComponent(i, c), b->GetComponent(i, c)) << name;
      }
    }
  }
  EXPECT_EQ(bare->GetPointData()->GetArray("MajorEigenvector"), nullptr);
  EXPECT_EQ(bare->GetPointData()->GetArray("LuneRho"), nullptr);
  EXPECT_NE(bare->GetPointData()->GetArray("Mode"), nullptr);
}

TEST(TensorInvariants, PrintSelfListsEveryProperty)
{
  vtkNew<vtkTensorInvariants> filter;
  std::ostringstream s;
  filter->Print(s);
  for (const char* p : { "ComputeEigenvectors", "ComputeLuneCoordinates", "NeutralTolerance" })
  {
    EXPECT_NE(s.str().find(p), std::string::npos) << p;
  }
}
