// vtkRateOfStrainTensor against analytic strain rates (ABC flow), the
// divergence of divergence-free flows, and its input variants.
#include "tsAnalyticFlows.h"
#include "tsTestUtilities.h"

#include "vtkABCFlowSource.h"
#include "vtkBenardConvectionSource.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkLinearTensorFieldSource.h"
#include "vtkPointData.h"
#include "vtkPointDataToCellData.h"
#include "vtkRateOfStrainTensor.h"
#include "vtkSMPTools.h"
#include "vtkSullivanVortexSource.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace
{
/// max |S - S_exact| / max |S_exact| over points at least `margin` samples from the boundary.
double StrainError(vtkImageData* image, const char* name, int margin)
{
  tensorscope::ABCFlow flow;
  vtkDataArray* s = image->GetPointData()->GetArray(name);
  EXPECT_NE(s, nullptr);
  int dims[3];
  image->GetDimensions(dims);
  double worst = 0.0, largest = 0.0;
  for (int k = margin; k < dims[2] - margin; ++k)
  {
    for (int j = margin; j < dims[1] - margin; ++j)
    {
      for (int i = margin; i < dims[0] - margin; ++i)
      {
        int ijk[3] = { i, j, k };
        const vtkIdType id = image->ComputePointId(ijk);
        double p[3], t[9];
        image->GetPoint(id, p);
        s->GetTuple(id, t);
        const tensorscope::Matrix3 exact = flow.Strain(p);
        const tensorscope::Matrix3 got = tensorscope::TensorFrom9(t);
        worst = std::max(worst, (got - exact).cwiseAbs().maxCoeff());
        largest = std::max(largest, exact.cwiseAbs().maxCoeff());
      }
    }
  }
  return worst / largest;
}

double MaxAbs(vtkDataArray* a)
{
  double m = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      m = std::max(m, std::abs(a->GetComponent(i, c)));
    }
  }
  return m;
}

/// max |div| over interior points (`margin` samples from the boundary).
double InteriorMaxAbs(vtkImageData* image, const char* name, int margin)
{
  vtkDataArray* a = image->GetPointData()->GetArray(name);
  int dims[3];
  image->GetDimensions(dims);
  double m = 0.0;
  for (int k = margin; k < dims[2] - margin; ++k)
    for (int j = margin; j < dims[1] - margin; ++j)
      for (int i = margin; i < dims[0] - margin; ++i)
      {
        int ijk[3] = { i, j, k };
        m = std::max(m, std::abs(a->GetComponent(image->ComputePointId(ijk), 0)));
      }
  return m;
}
}

TEST(RateOfStrain, ABCMatchesAnalyticStrainAt64)
{
  vtkNew<vtkABCFlowSource> abc;
  abc->SetDimensions(64, 64, 64);
  vtkNew<vtkRateOfStrainTensor> strain;
  strain->SetInputConnection(abc->GetOutputPort());
  strain->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  strain->ComputeDeviatorOn();
  strain->Update();
  auto* out = vtkImageData::SafeDownCast(strain->GetOutput());
  ASSERT_NE(out, nullptr);
  const double error = StrainError(out, "RateOfStrain", 1);
  std::cout << "ABC 64^3: relative max error of S in the interior = " << error << "\n";
  EXPECT_LE(error, 1e-2);
  EXPECT_GT(error, 0.0); // finite differences: not exact, so the comparison is real

  // The discrete divergence of ABC flow vanishes to round-off: du/dx, dv/dy,
  // dw/dz are differences of equal numbers.
  vtkDataArray* divergence = out->GetPointData()->GetArray("Divergence");
  ASSERT_NE(divergence, nullptr);
  EXPECT_LE(MaxAbs(divergence), 1e-12);
  // The deviator equals S (traceless) and S is symmetric.
  vtkDataArray* s = out->GetPointData()->GetArray("RateOfStrain");
  vtkDataArray* d = out->GetPointData()->GetArray("RateOfStrainDeviator");
  ASSERT_NE(d, nullptr);
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); i += 97)
  {
    EXPECT_EQ(s->GetComponent(i, 1), s->GetComponent(i, 3));
    EXPECT_EQ(s->GetComponent(i, 2), s->GetComponent(i, 6));
    EXPECT_NEAR(s->GetComponent(i, 1), d->GetComponent(i, 1), 1e-15);
  }
  // Beltrami flow: vorticity = velocity (up to discretization).
  vtkDataArray* w = out->GetPointData()->GetArray("Vorticity");
  vtkDataArray* u = out->GetPointData()->GetArray("Velocity");
  int ijk[3] = { 32, 20, 41 };
  const vtkIdType id = out->ComputePointId(ijk);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(w->GetComponent(id, c), u->GetComponent(id, c), 1e-2);
  }
  EXPECT_STREQ(out->GetPointData()->GetTensors()->GetName(), "RateOfStrain");
}

TEST(RateOfStrain, SullivanDivergenceIsSecondOrderSmall)
{
  // Sullivan's vortex is divergence-free; the discrete divergence is O(h^2).
  double previous = 0.0, previousH = 0.0;
  for (int n : { 33, 65 })
  {
    vtkNew<vtkSullivanVortexSource> source;
    source->SetDimensions(n, n, n);
    vtkNew<vtkRateOfStrainTensor> strain;
    strain->SetInputConnection(source->GetOutputPort());
    strain->Update();
    auto* out = vtkImageData::SafeDownCast(strain->GetOutput());
    const double h = 8.0 / (n - 1);
    const double div = InteriorMaxAbs(out, "Divergence", 1);
    std::cout << "Sullivan " << n << "^3: h = " << h << ", interior max |div| = " << div
              << " = " << div / (h * h) << " h^2\n";
    EXPECT_LT(div / (h * h), 5.0);
    if (previous > 0.0)
    {
      const double order = std::log(previous / div) / std::log(previousH / h);
      std::cout << "  observed order " << order << "\n";
      EXPECT_GT(order, 1.7);
    }
    previous = div;
    previousH = h;
  }
}

TEST(RateOfStrain, BenardIsDivergenceFree)
{
  for (int pattern : { vtkBenardConvectionSource::ROLLS, vtkBenardConvectionSource::HEXAGONS })
  {
    vtkNew<vtkBenardConvectionSource> source;
    source->SetPattern(pattern);
    source->SetDimensions(48, 24, 24);
    vtkNew<vtkRateOfStrainTensor> strain;
    strain->SetInputConnection(source->GetOutputPort());
    strain->Update();
    auto* out = vtkImageData::SafeDownCast(strain->GetOutput());
    const double div = InteriorMaxAbs(out, "Divergence", 1);
    const double scale = MaxAbs(out->GetPointData()->GetArray("RateOfStrain"));
    std::cout << "Benard pattern " << pattern << ": max |div| / max |S| = " << div / scale << "\n";
    EXPECT_LT(div / scale, 1e-2);
  }
}

TEST(RateOfStrain, CellDataAndUnstructuredInput)
{
  vtkNew<vtkABCFlowSource> abc;
  abc->SetDimensions(24, 24, 24);
  // Velocity as cell data.
  vtkNew<vtkPointDataToCellData> toCells;
  toCells->SetInputConnection(abc->GetOutputPort());
  vtkNew<vtkRateOfStrainTensor> cellStrain;
  cellStrain->SetInputConnection(toCells->GetOutputPort());
  cellStrain->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "Velocity");
  cellStrain->Update();
  ASSERT_NE(cellStrain->GetOutput()->GetCellData()->GetArray("RateOfStrain"), nullptr);
  EXPECT_EQ(cellStrain->GetOutput()->GetPointData()->GetArray("RateOfStrain"), nullptr);

  // Tetrahedra: the piecewise-linear gradient, compared with the analytic strain.
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputConnection(abc->GetOutputPort());
  vtkNew<vtkRateOfStrainTensor> strain;
  strain->SetInputConnection(tets->GetOutputPort());
  strain->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  strain->Update();
  vtkDataSet* out = strain->GetOutput();
  vtkDataArray* s = out->GetPointData()->GetArray("RateOfStrain");
  ASSERT_NE(s, nullptr);
  tensorscope::ABCFlow flow;
  double worst = 0.0;
  const double h = 2.0 * 3.14159265358979323846 / 23;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3], t[9];
    out->GetPoint(i, p);
    if (p[0] < h || p[1] < h || p[2] < h || p[0] > 23 * h - h || p[1] > 23 * h - h ||
      p[2] > 23 * h - h)
    {
      continue;
    }
    s->GetTuple(i, t);
    worst = std::max(worst, (tensorscope::TensorFrom9(t) - flow.Strain(p)).cwiseAbs().maxCoeff());
  }
  std::cout << "ABC 24^3 tetrahedra: max |S - S_exact| = " << worst << "\n";
  EXPECT_LT(worst, 0.1 * std::sqrt(3.0)); // first-order accurate on unstructured cells
}

TEST(RateOfStrain, TensorInputGivesItsSymmetricPart)
{
  // A 9-component tensor is read as a velocity gradient: S is its symmetric
  // part, the vorticity comes from its antisymmetric part.
  vtkNew<vtkLinearTensorFieldSource> field;
  field->SetDimensions(3, 3, 3);
  const double t0[9] = { 1, 2, 3, 4, 5, 6, 7, 8, 9 };
  const double zero[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 0 };
  field->SetT0(t0);
  field->SetTx(zero);
  field->SetTy(zero);
  field->SetTz(zero);
  vtkNew<vtkRateOfStrainTensor> strain;
  strain->SetInputConnection(field->GetOutputPort());
  strain->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Tensor");
  strain->Update();
  vtkDataArray* s = strain->GetOutput()->GetPointData()->GetArray("RateOfStrain");
  vtkDataArray* w = strain->GetOutput()->GetPointData()->GetArray("Vorticity");
  ASSERT_NE(s, nullptr);
  const double expected[9] = { 1, 3, 5, 3, 5, 7, 5, 7, 9 };
  for (int c = 0; c < 9; ++c)
  {
    EXPECT_DOUBLE_EQ(s->GetComponent(4, c), expected[c]);
  }
  // curl from G(i,j) = du_i/dx_j: (G21 - G12, G02 - G20, G10 - G01) = (2, -4, 2)
  EXPECT_DOUBLE_EQ(w->GetComponent(4, 0), 8 - 6);
  EXPECT_DOUBLE_EQ(w->GetComponent(4, 1), 3 - 7);
  EXPECT_DOUBLE_EQ(w->GetComponent(4, 2), 4 - 2);
}

TEST(RateOfStrain, SameResultForAnyThreadCount)
{
  auto run = [](int threads) {
    EXPECT_TRUE(vtkSMPTools::SetBackend("STDThread"));
    vtkSMPTools::Initialize(threads);
    EXPECT_EQ(vtkSMPTools::GetEstimatedNumberOfThreads(), threads);
    vtkNew<vtkSullivanVortexSource> source;
    source->SetDimensions(20, 20, 20);
    vtkNew<vtkRateOfStrainTensor> strain;
    strain->SetInputConnection(source->GetOutputPort());
    strain->Update();
    vtkNew<vtkDoubleArray> copy;
    copy->DeepCopy(strain->GetOutput()->GetPointData()->GetArray("RateOfStrain"));
    return vtkSmartPointer<vtkDoubleArray>(copy);
  };
  auto one = run(1), two = run(2);
  vtkSMPTools::Initialize(0);
  ASSERT_EQ(one->GetNumberOfValues(), two->GetNumberOfValues());
  for (vtkIdType i = 0; i < one->GetNumberOfValues(); ++i)
  {
    ASSERT_EQ(one->GetValue(i), two->GetValue(i));
  }
}

TEST(RateOfStrain, PrintSelfListsEveryProperty)
{
  vtkNew<vtkRateOfStrainTensor> filter;
  std::ostringstream s;
  filter->Print(s);
  for (const char* p : { "ResultArrayName", "ComputeDeviator", "ComputeVorticity",
         "ComputeDivergence" })
  {
    EXPECT_NE(s.str().find(p), std::string::npos) << p;
  }
}
