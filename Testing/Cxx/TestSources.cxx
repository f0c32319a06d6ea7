// Analytic sources: geometry, values equal to the closed forms at the sample
// points, sub-extents, tetrahedral output of the linear tensor field.
#include "tsAnalyticFlows.h"
#include "tsSullivanVortex.h"
#include "tsTestUtilities.h"

#include "vtkABCFlowSource.h"
#include "vtkBenardConvectionSource.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLinearTensorFieldSource.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkSullivanVortexSource.h"
#include "vtkTornadoSource.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <sstream>

namespace
{
double MaxDifference(vtkImageData* image, const char* name,
  const std::function<void(const double*, double*)>& exact)
{
  vtkDataArray* a = image->GetPointData()->GetArray(name);
  EXPECT_NE(a, nullptr);
  double worst = 0.0, p[3], v[3], e[3];
  for (vtkIdType i = 0; a && i < image->GetNumberOfPoints(); ++i)
  {
    image->GetPoint(i, p);
    a->GetTuple(i, v);
    exact(p, e);
    for (int c = 0; c < 3; ++c)
    {
      worst = std::max(worst, std::abs(v[c] - e[c]));
    }
  }
  return worst;
}
}

TEST(Sources, SullivanGeometryAndClosedForm)
{
  vtkNew<vtkSullivanVortexSource> source;
  source->SetDimensions(17, 17, 9);
  source->Update();
  vtkImageData* image = source->GetOutput();
  double b[6];
  image->GetBounds(b);
  EXPECT_DOUBLE_EQ(b[0], -4.0);
  EXPECT_DOUBLE_EQ(b[1], 4.0);
  EXPECT_DOUBLE_EQ(b[4], 0.0);
  EXPECT_DOUBLE_EQ(b[5], 4.0);
  EXPECT_EQ(image->GetNumberOfPoints(), 17 * 17 * 9);
  ASSERT_NE(image->GetPointData()->GetVectors(), nullptr);
  EXPECT_STREQ(image->GetPointData()->GetVectors()->GetName(), "Velocity");

  // Closed form of thesis 6.4.1 written out here: v_r, v_theta, v_z.
  const auto& g = tensorscope::sullivan::GTable::Instance();
  const double gamma = 10.0, pi = 3.14159265358979323846;
  auto exact = [&](const double* p, double* v) {
    const double r = std::hypot(p[0], p[1]);
    const double eta = r * r / 2.0;
    const double vr = r > 0 ? -r + (2.0 / r) * 3.0 * (1.0 - std::exp(-eta)) : 0.0;
    const double vt = r > 0 ? gamma / (2.0 * pi * r) * g.Evaluate(eta) / g.Infinity() : 0.0;
    v[0] = r > 0 ? (vr * p[0] - vt * p[1]) / r : 0.0;
    v[1] = r > 0 ? (vr * p[1] + vt * p[0]) / r : 0.0;
    v[2] = 2.0 * p[2] * (1.0 - 3.0 * std::exp(-eta));
  };
  EXPECT_LT(MaxDifference(image, "Velocity", exact), 1e-12);

  // The flow of Fig. 6.7: inward far from the axis, outward and down near it.
  double v[3];
  const double far[3] = { 3.5, 0.0, 1.0 }, near[3] = { 0.3, 0.0, 1.0 };
  source->EvaluateVelocityAt(far, v);
  EXPECT_LT(v[0], 0.0);
  EXPECT_GT(v[2], 0.0);
  source->EvaluateVelocityAt(near, v);
  EXPECT_GT(v[0], 0.0);
  EXPECT_LT(v[2], 0.0);
  EXPECT_GT(v[1], 0.0); // counterclockwise for a positive circulation
}

TEST(Sources, TwoSullivanVorticesSuperpose)
{
  vtkNew<vtkSullivanVortexSource> source;
  source->TwoVorticesOn();
  source->SetVortexCenter(-2.0, 0.0);
  source->SetSecondVortexCenter(2.0, 1.0);
  source->SetSecondCirculation(-5.0);
  tensorscope::SullivanVortex a, b;
  a.Circulation = 10.0;
  a.CenterX = -2.0;
  b.Circulation = -5.0;
  b.CenterX = 2.0;
  b.CenterY = 1.0;
  const double p[3] = { 0.7, -0.4, 1.3 };
  double v[3], va[3], vb[3];
  ASSERT_TRUE(source->EvaluateVelocityAt(p, v));
  a.Evaluate(p, va);
  b.Evaluate(p, vb);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(v[c], va[c] + vb[c], 1e-14);
  }
}

TEST(Sources, ABCMatchesFormula)
{
  vtkNew<vtkABCFlowSource> source;
  source->SetDimensions(9, 9, 9);
  source->Update();
  const double a = std::sqrt(3.0), b = std::sqrt(2.0), c = 1.0;
  auto exact = [&](const double* p, double* v) {
    v[0] = a * std::sin(p[2]) + c * std::cos(p[1]);
    v[1] = b * std::sin(p[0]) + a * std::cos(p[2]);
    v[2] = c * std::sin(p[1]) + b * std::cos(p[0]);
  };
  EXPECT_LT(MaxDifference(source->GetOutput(), "Velocity", exact), 1e-14);
  double bounds[6];
  source->GetOutput()->GetBounds(bounds);
  EXPECT_NEAR(bounds[1], 2.0 * 3.14159265358979323846, 1e-14);
}

TEST(Sources, TornadoSamplesTheReferenceGrid)
{
  // gen_tornado samples x = i/(n-1); the default bounds [0,1]^3 give the same points.
  const int n = 12;
  vtkNew<vtkTornadoSource> source;
  source->SetDimensions(n, n, n);
  source->SetTime(7);
  source->Update();
  vtkImageData* image = source->GetOutput();
  tensorscope::TornadoFlow flow;
  flow.Time = 7;
  vtkDataArray* velocity = image->GetPointData()->GetArray("Velocity");
  ASSERT_NE(velocity, nullptr);
  double worst = 0.0;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double p[3] = { i / (n - 1.0), j / (n - 1.0), k / (n - 1.0) };
        double e[3], v[3];
        flow.Evaluate(p, e);
        velocity->GetTuple(i + n * (j + n * k), v);
        for (int c = 0; c < 3; ++c)
        {
          worst = std::max(worst, std::abs(v[c] - e[c]));
        }
      }
    }
  }
  EXPECT_LT(worst, 1e-15);
}

TEST(Sources, SubExtentEqualsWholeExtent)
{
  vtkNew<vtkSullivanVortexSource> whole;
  whole->SetDimensions(10, 11, 12);
  whole->Update();
  vtkNew<vtkSullivanVortexSource> part;
  part->SetDimensions(10, 11, 12);
  int extent[6] = { 2, 7, 0, 10, 5, 11 };
  part->UpdateExtent(extent);
  vtkImageData* piece = part->GetOutput();
  int got[6];
  piece->GetExtent(got);
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_EQ(got[i], extent[i]);
  }
  vtkDataArray* pv = piece->GetPointData()->GetArray("Velocity");
  vtkDataArray* wv = whole->GetOutput()->GetPointData()->GetArray("Velocity");
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      for (int i = extent[0]; i <= extent[1]; ++i)
      {
        int ijk[3] = { i, j, k };
        const vtkIdType a = piece->ComputePointId(ijk), b = whole->GetOutput()->ComputePointId(ijk);
        for (int c = 0; c < 3; ++c)
        {
          ASSERT_EQ(pv->GetComponent(a, c), wv->GetComponent(b, c));
        }
      }
    }
  }
}

TEST(Sources, SinglePrecisionOutput)
{
  vtkNew<vtkABCFlowSource> source;
  source->SetDimensions(4, 4, 4);
  source->SetOutputPrecision(vtkAlgorithm::SINGLE_PRECISION);
  source->Update();
  EXPECT_EQ(source->GetOutput()->GetPointData()->GetArray("Velocity")->GetDataType(), VTK_FLOAT);
}

TEST(Sources, BenardHasTemperatureAndCriticalWavenumber)
{
  vtkNew<vtkBenardConvectionSource> source;
  source->SetDimensions(9, 5, 5);
  source->Update();
  EXPECT_NEAR(source->GetEffectiveWavenumber(), 3.14159265358979323846 / std::sqrt(2.0), 1e-15);
  vtkDataArray* t = source->GetOutput()->GetPointData()->GetArray("Temperature");
  ASSERT_NE(t, nullptr);
  double range[2];
  t->GetRange(range);
  EXPECT_GE(range[0], -1.0 - 1e-12);
  EXPECT_LE(range[1], 2.0 + 1e-12);
  source->SetPatternToHexagons();
  const double centre[3] = { 0.0, 0.0, 0.5 };
  double v[3];
  source->EvaluateVelocityAt(centre, v);
  EXPECT_NEAR(v[2], 1.0, 1e-14); // hexagon centre rises at full amplitude
}

TEST(Sources, LinearTensorFieldImageAndTetrahedra)
{
  vtkNew<vtkLinearTensorFieldSource> source;
  source->SetDimensions(5, 4, 3);
  source->Update();
  auto* image = vtkImageData::SafeDownCast(source->GetOutputDataObject(0));
  ASSERT_NE(image, nullptr);
  vtkDataArray* t = image->GetPointData()->GetTensors();
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->GetNumberOfComponents(), 9);
  double p[3], v[9];
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    image->GetPoint(i, p);
    t->GetTuple(i, v);
    // default: [[x, y, 0], [y, -x, 0], [0, 0, 1]]
    EXPECT_DOUBLE_EQ(v[0], p[0]);
    EXPECT_DOUBLE_EQ(v[1], p[1]);
    EXPECT_DOUBLE_EQ(v[3], p[1]);
    EXPECT_DOUBLE_EQ(v[4], -p[0]);
    EXPECT_DOUBLE_EQ(v[8], 1.0);
  }

  source->SetOutputTypeToTetrahedra();
  source->Update();
  auto* tets = vtkUnstructuredGrid::SafeDownCast(source->GetOutputDataObject(0));
  ASSERT_NE(tets, nullptr);
  EXPECT_EQ(tets->GetNumberOfCells(), (4 * 3 * 2) * 5); // 5 tetrahedra per voxel
  EXPECT_EQ(tets->GetCellType(0), VTK_TETRA);
  EXPECT_EQ(tets->GetNumberOfPoints(), 5 * 4 * 3);
  ASSERT_NE(tets->GetPointData()->GetArray("Tensor"), nullptr);
}

TEST(Sources, PrintSelfListsEveryProperty)
{
  vtkNew<vtkSullivanVortexSource> sullivan;
  std::ostringstream s;
  sullivan->Print(s);
  for (const char* p : { "Alpha", "Viscosity", "Circulation", "VortexCenter", "TwoVortices",
         "SecondVortexCenter", "SecondCirculation", "Dimensions", "Bounds", "VelocityArrayName",
         "OutputPrecision" })
  {
    EXPECT_NE(s.str().find(p), std::string::npos) << p;
  }
  vtkNew<vtkLinearTensorFieldSource> linear;
  std::ostringstream l;
  linear->Print(l);
  for (const char* p : { "T0", "Tx", "Ty", "Tz", "Dimensions", "Bounds", "OutputType",
         "TensorArrayName" })
  {
    EXPECT_NE(l.str().find(p), std::string::npos) << p;
  }
}
