// Noise and significance across the filters: the rate of strain's noise
// estimate and noise floor, the gradient at a scale (exact for linear fields
// at boundaries and holes), missing values, and the degenerate curves'
// significance on a line of known robustness, exact and noisy. Known
// answers: white noise of a given standard deviation (hashed, so fixed),
// linear fields, the closed-form half gap d = r around the z axis of
// T = [[x, y, 0], [y, -x, 0], [0, 0, 1]].
#include "tsTestUtilities.h"

#include "tsNoiseEstimate.h"
#include "tsNoiseFloor.h"

#include "vtkCellData.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDegenerateCurves.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkLinearTensorFieldSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRateOfStrainTensor.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace
{
namespace noise = tensorscope::noise;
using tensorscope::Matrix3;

double Field(vtkDataObject* data, const char* name)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  return a ? a->GetComponent(0, 0) : std::numeric_limits<double>::quiet_NaN();
}

/// An n^3 image of spacing h with the velocity A x + sigma * (hashed noise).
vtkSmartPointer<vtkImageData> VelocityImage(int n, double h, const Matrix3& a, double sigma)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetSpacing(h, h, h);
  vtkNew<vtkDoubleArray> u;
  u->SetName("Velocity");
  u->SetNumberOfComponents(3);
  u->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double x[3];
    image->GetPoint(i, x);
    const Eigen::Vector3d v = a * Eigen::Vector3d(x[0], x[1], x[2]);
    for (int c = 0; c < 3; ++c)
    {
      u->SetComponent(i, c, v[c] + sigma * noise::HashedNormal(std::uint64_t(i) * 3 + 17, c));
    }
  }
  image->GetPointData()->AddArray(u);
  image->GetPointData()->SetActiveVectors("Velocity");
  return image;
}

vtkSmartPointer<vtkDataSet> Strain(vtkDataSet* input, double width = 0.0, bool noise = true)
{
  vtkNew<vtkRateOfStrainTensor> f;
  f->SetInputData(input);
  f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  f->SetSmoothingWidth(width);
  f->SetEstimateNoise(noise);
  f->Update();
  return f->GetOutput();
}

double MedianDeviatorNorm(vtkDataSet* strain)
{
  vtkDataArray* s = strain->GetPointData()->GetArray("RateOfStrain");
  std::vector<double> v;
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    double c[9];
    s->GetTuple(i, c);
    v.push_back(noise::DeviatorSpectralNorm(tensorscope::TensorFrom9(c)));
  }
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

const Matrix3 A = (Matrix3() << 0.5, 1.0, -0.25, 0.0, -0.3, 2.0, 0.75, 0.1, -0.2).finished();
} // namespace

// The velocity's noise is estimated before differentiation; the noise floor
// is that noise through the same gradient: the median deviator norm of the
// rate of strain of pure noise, at the native scale and at 2 cells.
TEST(Noise, RateOfStrainEstimatesVelocityNoiseAndItsFloor)
{
  const double sigma = 0.01;
  for (double width : { 0.0, 2.0 })
  {
    auto noisy = VelocityImage(40, 0.1, A, sigma);
    auto strain = Strain(noisy, width);
    EXPECT_NEAR(Field(strain, "VelocityNoise"), sigma, 0.03 * sigma) << "width " << width;
    // The floor against pure noise of that sigma through the filter.
    auto pure = Strain(VelocityImage(40, 0.1, Matrix3::Zero(), sigma), width, false);
    EXPECT_NEAR(Field(strain, "NoiseFloor") / MedianDeviatorNorm(pure), 1.0, 0.05)
      << "width " << width;
    EXPECT_GT(Field(strain, "TraceNoiseFloor"), 0.0);
  }
  // An exact linear field: no residual; the level is the rounding of the
  // doubles (one unit in the last place of the largest value over sqrt 12),
  // and the floor what that gives a difference quotient over a cell.
  auto image = VelocityImage(16, 0.1, A, 0.0);
  auto exact = Strain(image);
  vtkDataArray* u = image->GetPointData()->GetArray("Velocity");
  EXPECT_DOUBLE_EQ(Field(exact, "VelocityNoise"), tensorscope::RoundingLevel(u, nullptr));
  EXPECT_GT(Field(exact, "NoiseFloor"), 0.0);
  EXPECT_LT(Field(exact, "NoiseFloor"), 1e-14);
}

// The Gaussian-weighted linear fit reproduces a linear field's gradient at
// every point, boundary and holes included, on images and tetrahedra.
TEST(Noise, GradientAtAScaleIsExactForLinearFields)
{
  auto image = VelocityImage(14, 0.25, A, 0.0);
  vtkDataArray* u = image->GetPointData()->GetArray("Velocity");
  for (vtkIdType hole : { vtkIdType(0), vtkIdType(700), vtkIdType(701), vtkIdType(1500) })
  {
    u->SetComponent(hole, 1, std::numeric_limits<double>::quiet_NaN());
  }
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputData(image);
  tets->Update();
  const Matrix3 expected = 0.5 * (A + A.transpose());
  for (vtkDataSet* input : { static_cast<vtkDataSet*>(image), static_cast<vtkDataSet*>(tets->GetOutput()) })
  {
    auto strain = Strain(input, 1.5);
    vtkDataArray* s = strain->GetPointData()->GetArray("RateOfStrain");
    double worst = 0.0;
    for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
    {
      double c[9];
      s->GetTuple(i, c);
      worst = std::max(worst, (tensorscope::TensorFrom9(c) - expected).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst, 1e-9) << input->GetClassName();
    EXPECT_EQ(Field(strain, "MissingValues"), 4.0);
    EXPECT_EQ(Field(strain, "MissingTensors"), 0.0); // the fit fills single holes
    EXPECT_EQ(Field(strain, "SmoothingWidth"), 1.5);
  }
}

// Missing values at the native scale: the point and the tensors whose
// central differences need it are NaN; the curves leave their tetrahedra out.
TEST(Noise, MissingValuesAreLeftOut)
{
  auto image = VelocityImage(10, 0.1, A, 0.0);
  const vtkIdType hole = 5 + 10 * (5 + 10 * 5);
  image->GetPointData()->GetArray("Velocity")->SetComponent(hole, 0, std::nan(""));
  auto strain = Strain(image);
  EXPECT_EQ(Field(strain, "MissingValues"), 1.0);
  EXPECT_EQ(Field(strain, "MissingTensors"), 7.0); // the point and its 6 neighbours
  vtkNew<vtkDegenerateCurves> curves;
  curves->SetInputData(strain);
  curves->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RateOfStrain");
  tstest::ErrorObserver errors;
  errors.Watch(curves);
  curves->Update();
  EXPECT_TRUE(errors.Messages.empty()) << errors.All();
  EXPECT_GT(Field(curves->GetOutput(), "MissingTetrahedra"), 0.0);
}

namespace
{
/// T = [[x, y, 0], [y, -x, 0], [0, 0, 1]] on an n^3 image of [-0.5, 0.5]^3 plus
/// white noise of @p sigma in its six independent components (degenerate on
/// the z axis, linear wedge, half gap d = r).
vtkSmartPointer<vtkImageData> LineField(int n, double sigma, double signal = 1.0)
{
  vtkNew<vtkLinearTensorFieldSource> source;
  double t0[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 1 }, tx[9] = { 1, 0, 0, 0, -1, 0, 0, 0, 0 },
         ty[9] = { 0, 1, 0, 1, 0, 0, 0, 0, 0 }, tz[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 0 };
  for (int k = 0; k < 9; ++k)
  {
    tx[k] *= signal;
    ty[k] *= signal;
  }
  source->SetT0(t0);
  source->SetTx(tx);
  source->SetTy(ty);
  source->SetTz(tz);
  source->SetDimensions(n, n, n);
  source->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(source->GetOutput());
  vtkDataArray* t = image->GetPointData()->GetTensors();
  for (vtkIdType i = 0; i < t->GetNumberOfTuples(); ++i)
  {
    double c[9];
    t->GetTuple(i, c);
    const int pairs[6][2] = { { 0, 0 }, { 1, 1 }, { 2, 2 }, { 0, 1 }, { 1, 2 }, { 0, 2 } };
    for (int k = 0; k < 6; ++k)
    {
      const double e = sigma * noise::HashedNormal(std::uint64_t(i) + 99, k);
      c[3 * pairs[k][0] + pairs[k][1]] += e;
      if (pairs[k][0] != pairs[k][1])
      {
        c[3 * pairs[k][1] + pairs[k][0]] += e;
      }
    }
    t->SetTuple(i, c);
  }
  return image;
}

vtkSmartPointer<vtkDegenerateCurves> Curves(vtkDataSet* input, double minimumSignificance = 3.0)
{
  auto curves = vtkSmartPointer<vtkDegenerateCurves>::New();
  curves->SetInputData(input);
  curves->SetMinimumSignificance(minimumSignificance);
  curves->Update();
  return curves;
}
} // namespace

TEST(Noise, CurveSignificanceOfAnExactAndANoisyLine)
{
  // Exact: no noise but the rounding's, the curve significant; the z axis's
  // robustness is its half gap at the largest circle, 4 cells (d = r).
  auto exact = Curves(LineField(21, 0.0));
  vtkPolyData* out = exact->GetOutput();
  ASSERT_EQ(out->GetNumberOfCells(), 1);
  EXPECT_GT(Field(out, "NoiseFloor"), 0.0);
  EXPECT_LT(Field(out, "NoiseFloor"), 1e-15);
  EXPECT_EQ(Field(out, "NoiseFloorSource"), 0.0);
  EXPECT_GT(out->GetCellData()->GetArray("Significance")->GetComponent(0, 0), 1e12);
  const double cell = 1.0 / 20.0;
  EXPECT_NEAR(out->GetCellData()->GetArray("Robustness")->GetComponent(0, 0), 4.0 * cell, 0.05 * cell);
  // Noisy: the floor estimated within 10% of white noise's, the axis still
  // significant (4 cells over the floor), noise curves not.
  const double sigma = 0.004;
  auto noisy = Curves(LineField(21, sigma), 0.0);
  vtkPolyData* all = noisy->GetOutput();
  const double floor = Field(all, "NoiseFloor");
  EXPECT_NEAR(floor / tensorscope::TensorNoiseFloor(sigma), 1.0, 0.1);
  vtkDataArray* significance = all->GetCellData()->GetArray("Significance");
  vtkDataArray* length = all->GetCellData()->GetArray("Length");
  int significant = 0;
  for (vtkIdType c = 0; c < all->GetNumberOfCells(); ++c)
  {
    if (significance->GetComponent(c, 0) >= 3.0)
    {
      ++significant;
      EXPECT_GT(length->GetComponent(c, 0), 0.9); // the axis (length 1), not a noise loop
    }
  }
  EXPECT_EQ(significant, 1);
  auto kept = Curves(LineField(21, sigma));
  EXPECT_EQ(kept->GetOutput()->GetNumberOfCells(), 1);
  EXPECT_EQ(Field(kept->GetOutput(), "InsignificantCurves"), double(all->GetNumberOfCells() - 1));
  // Transition points only on the kept curve.
  vtkDataArray* ids = kept->GetOutput(1)->GetPointData()->GetArray("CurveId");
  for (vtkIdType i = 0; ids && i < ids->GetNumberOfTuples(); ++i)
  {
    EXPECT_EQ(ids->GetComponent(i, 0), 0.0);
  }
}

// Pure noise: nothing significant, most tetrahedra below the noise.
TEST(Noise, PureNoiseHasNoSignificantCurve)
{
  auto pure = Curves(LineField(21, 0.05, 0.0), 0.0);
  vtkPolyData* all = pure->GetOutput();
  EXPECT_GT(all->GetNumberOfCells(), 0);
  vtkDataArray* significance = all->GetCellData()->GetArray("Significance");
  for (vtkIdType c = 0; c < all->GetNumberOfCells(); ++c)
  {
    EXPECT_LT(significance->GetComponent(c, 0), 3.0);
  }
  EXPECT_EQ(Curves(LineField(21, 0.05, 0.0))->GetOutput()->GetNumberOfCells(), 0);
}

// Where the noise floor comes from: the property, the input's field data,
// else the tensors.
TEST(Noise, NoiseFloorSources)
{
  auto field = LineField(15, 0.004);
  auto given = vtkSmartPointer<vtkDegenerateCurves>::New();
  given->SetInputData(field);
  given->SetNoiseFloor(0.5);
  given->Update();
  EXPECT_EQ(Field(given->GetOutput(), "NoiseFloor"), 0.5);
  EXPECT_EQ(Field(given->GetOutput(), "NoiseFloorSource"), 2.0);
  tensorscope::SetFieldValue(field, "NoiseFloor", 0.25);
  auto upstream = Curves(field);
  EXPECT_EQ(Field(upstream->GetOutput(), "NoiseFloor"), 0.25);
  EXPECT_EQ(Field(upstream->GetOutput(), "NoiseFloorSource"), 1.0);
  // The search threshold: 3 noise floors (the triple-degenerate one is 1e-3
  // of the largest deviator, about 1.4 here).
  EXPECT_DOUBLE_EQ(Field(upstream->GetOutput(), "SearchThreshold"), 0.75);
}

// The estimator on fields without noise or without values: no residual, a
// zero level, no crash.
TEST(Noise, EstimatorOnConstantZeroAndMissingFields)
{
  auto image = VelocityImage(8, 0.1, Matrix3::Zero(), 0.0);
  vtkDataArray* u = image->GetPointData()->GetArray("Velocity");
  const std::vector<int> xyz = { 0, 1, 2 };
  tensorscope::NoiseEstimate zero = tensorscope::EstimateNoise(image, u, xyz, nullptr);
  EXPECT_EQ(zero.Sigma, 0.0);
  EXPECT_EQ(zero.Residuals, 0);
  u->Fill(3.5); // a constant: no residual, the level is its rounding
  u->Modified();
  EXPECT_DOUBLE_EQ(tensorscope::EstimateNoise(image, u, xyz, nullptr).Sigma,
    std::ldexp(1.0, 2 - 53) / std::sqrt(12.0));
  u->Fill(std::nan(""));
  u->Modified();
  EXPECT_EQ(tensorscope::EstimateNoise(image, u, xyz, nullptr).Residuals, 0);
  EXPECT_EQ(tensorscope::EstimateNoise(nullptr, nullptr, xyz, nullptr).Residuals, 0);
  vtkNew<vtkImageData> empty;
  EXPECT_EQ(tensorscope::EstimateNoise(empty, u, xyz, nullptr).Residuals, 0);
  // The filters refuse a field missing everywhere, with a message.
  vtkNew<vtkRateOfStrainTensor> f;
  f->SetInputData(image);
  f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Velocity");
  tstest::ErrorObserver errors;
  errors.Watch(f);
  EXPECT_EQ(tstest::UpdateAndReport(f), 0);
  EXPECT_TRUE(errors.Contains("NaN or Inf (missing): nothing is left")) << errors.All();
}
