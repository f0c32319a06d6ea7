// Tests of vtkNRoSyLIC2D (thesis 4.1, 4.2): image and planar-mesh input,
// agreement with the VTK-free core, intermediates, thread independence, bad
// input, and the regression image of a planar 4-RoSy with several
// singularities (Fig. 4.1) against Testing/Data/Baseline.
#include "tsNRoSyLICPicture.h"
#include "tsTestUtilities.h"
#include "vtkNRoSyLIC2D.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"
#include "vtksys/SystemTools.hxx"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace
{
/// Image data (points at the pixels of [-1, 1]^2) carrying member vector 0 of
/// @p f as the 3-component point array "member".
vtkSmartPointer<vtkImageData> ToImage(const tensorscope::RoSyImage& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(f.Width, f.Height, 1);
  image->SetOrigin(-1.0, -1.0, 0.0);
  image->SetSpacing(2.0 / (f.Width - 1), 2.0 / (f.Height - 1), 1.0);
  vtkNew<vtkDoubleArray> v;
  v->SetName("member");
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(static_cast<vtkIdType>(f.W.size()));
  for (size_t i = 0; i < f.W.size(); ++i)
  {
    const Eigen::Vector2d m = tensorscope::MemberOf(std::complex<double>(f.W[i].real(), f.W[i].imag()), f.N, 0);
    v->SetTuple3(static_cast<vtkIdType>(i), m.x(), m.y(), 0.0);
  }
  image->GetPointData()->AddArray(v);
  return image;
}

vtkFloatArray* Array(vtkImageData* image, const char* name)
{
  return vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray(name));
}

/// A triangulated square [-1, 1]^2 of n x n quads at height z (bent by
/// @p bend along x) with a constant member vector @p m.
vtkSmartPointer<vtkPolyData> PlanarMesh(int n, double z, double bend, const Eigen::Vector2d& m, bool withArray = true)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> v;
  v->SetName("member");
  v->SetNumberOfComponents(3);
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const double x = -1.0 + 2.0 * i / n, y = -1.0 + 2.0 * j / n;
      points->InsertNextPoint(x, y, z + bend * x * x);
      v->InsertNextTuple3(m.x(), m.y(), 0.0);
    }
  }
  vtkNew<vtkCellArray> polys;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      const vtkIdType t0[3] = { a, b, c }, t1[3] = { a, c, d };
      polys->InsertNextCell(3, t0);
      polys->InsertNextCell(3, t1);
    }
  }
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  if (withArray)
  {
    mesh->GetPointData()->AddArray(v);
  }
  return mesh;
}

class NRoSyLIC2D : public ::testing::Test
{
protected:
  void SetUp() override
  {
    vtkSMPTools::SetBackend("STDThread");
    vtkSMPTools::Initialize(2);
  }
};
} // namespace

TEST_F(NRoSyLIC2D, ImageInputMatchesCore)
{
  const tensorscope::RoSyImage f = tensorscope::SampleBasisField(tensorscope::Figure41Design(), 4, 64);
  vtkNew<vtkNRoSyLIC2D> lic;
  lic->SetInputData(ToImage(f));
  lic->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "member");
  lic->SetOrder(4);
  lic->SetKernelLength(12.0);
  lic->OutputIntermediatesOn();
  ASSERT_EQ(tstest::UpdateAndReport(lic), 1);
  vtkImageData* out = lic->GetOutput();
  int dims[3];
  out->GetDimensions(dims);
  EXPECT_EQ(dims[0], 64);
  EXPECT_EQ(dims[1], 64);
  EXPECT_EQ(dims[2], 1);
  EXPECT_DOUBLE_EQ(out->GetOrigin()[0], -1.0);
  EXPECT_NEAR(out->GetSpacing()[0], 2.0 / 63, 1e-12);
  vtkFloatArray* result = Array(out, "LIC");
  ASSERT_NE(result, nullptr);
  EXPECT_EQ(out->GetPointData()->GetScalars(), result);
  for (const char* name : { "I0", "I1", "IPrime0", "IPrime1", "I", "IPrime", "WeightI" })
  {
    EXPECT_NE(Array(out, name), nullptr) << name;
  }
  EXPECT_EQ(Array(out, "I2"), nullptr) << "M = N/2 = 2 member images for N = 4";
  EXPECT_EQ(out->GetFieldData()->GetArray("RoSyOrder")->GetComponent(0, 0), 4);

  // The filter is a thin adapter of the core (members -> representation
  // vectors in pixel units: same angles here up to the aspect 1).
  tensorscope::RoSyLICParameters p;
  p.KernelLength = 12.0;
  const tensorscope::RoSyLICResult core = tensorscope::NRoSyLIC(f, p);
  double maxDiff = 0.0;
  for (vtkIdType i = 0; i < result->GetNumberOfTuples(); ++i)
  {
    maxDiff = std::max(maxDiff, double(std::abs(result->GetValue(i) - core.Final[i])));
  }
  EXPECT_LT(maxDiff, 1e-3);

  // Order from field data.
  vtkNew<vtkIntArray> order;
  order->SetName("RoSyOrder");
  order->InsertNextValue(4);
  auto image = ToImage(f);
  image->GetFieldData()->AddArray(order);
  vtkNew<vtkNRoSyLIC2D> lic2;
  lic2->SetInputData(image);
  lic2->SetKernelLength(12.0);
  ASSERT_EQ(tstest::UpdateAndReport(lic2), 1) << "first 3-component array and RoSyOrder";
  vtkFloatArray* result2 = Array(lic2->GetOutput(), "LIC");
  for (vtkIdType i = 0; i < result->GetNumberOfTuples(); i += 97)
  {
    EXPECT_EQ(result2->GetValue(i), result->GetValue(i));
  }

  // Naive baseline through the filter.
  lic2->NaiveOn();
  ASSERT_EQ(tstest::UpdateAndReport(lic2), 1);
  const std::vector<float> naive = tensorscope::NaiveNRoSyLIC(f, p);
  vtkFloatArray* result3 = Array(lic2->GetOutput(), "LIC");
  double naiveDiff = 0.0, naiveToOurs = 0.0;
  for (vtkIdType i = 0; i < result3->GetNumberOfTuples(); ++i)
  {
    naiveDiff = std::max(naiveDiff, double(std::abs(result3->GetValue(i) - naive[i])));
    naiveToOurs += std::abs(result3->GetValue(i) - result->GetValue(i)) / result3->GetNumberOfTuples();
  }
  EXPECT_LT(naiveDiff, 1e-3);
  EXPECT_GT(naiveToOurs, 1e-3) << "the naive result is a different image";
}

TEST_F(NRoSyLIC2D, ThreadIndependent)
{
  const tensorscope::RoSyImage f = tensorscope::SampleBasisField(tensorscope::Figure41Design(), 3, 80);
  std::vector<float> first;
  for (int threads : { 1, 2, 3 })
  {
    vtkSMPTools::Initialize(threads);
    vtkNew<vtkNRoSyLIC2D> lic;
    lic->SetInputData(ToImage(f));
    lic->SetOrder(3);
    ASSERT_EQ(tstest::UpdateAndReport(lic), 1);
    vtkFloatArray* r = Array(lic->GetOutput(), "LIC");
    std::vector<float> v(r->GetPointer(0), r->GetPointer(0) + r->GetNumberOfTuples());
    if (first.empty())
    {
      first = v;
    }
    EXPECT_EQ(v, first) << threads << " threads";
  }
}

TEST_F(NRoSyLIC2D, PlanarMeshInput)
{
  // A constant 4-RoSy on a rectangle-shaped mesh (z = 0.5): output
  // Resolution^2 pixels, mask inside, mean 0.5 inside, 0 outside.
  vtkNew<vtkNRoSyLIC2D> lic;
  auto mesh = PlanarMesh(8, 0.5, 0.0, Eigen::Vector2d(std::cos(0.3), std::sin(0.3)));
  lic->SetInputData(mesh);
  lic->SetOrder(4);
  lic->SetResolution(96);
  lic->ContrastCorrectionOff();
  ASSERT_EQ(tstest::UpdateAndReport(lic), 1);
  vtkImageData* out = lic->GetOutput();
  int dims[3];
  out->GetDimensions(dims);
  EXPECT_EQ(dims[0], 96);
  EXPECT_EQ(dims[1], 96);
  EXPECT_NEAR(out->GetOrigin()[2], 0.5, 1e-12);
  auto* mask = out->GetPointData()->GetArray("vtkValidPointMask");
  ASSERT_NE(mask, nullptr);
  vtkFloatArray* r = Array(out, "LIC");
  double sum = 0.0;
  int inside = 0;
  for (vtkIdType i = 0; i < r->GetNumberOfTuples(); ++i)
  {
    if (mask->GetComponent(i, 0) != 0)
    {
      sum += r->GetValue(i);
      ++inside;
    }
  }
  EXPECT_EQ(inside, 96 * 96) << "the square mesh covers the square image";
  EXPECT_NEAR(sum / inside, 0.5, 0.02);
}

TEST_F(NRoSyLIC2D, BadInput)
{
  const tensorscope::RoSyImage f = tensorscope::SampleBasisField(tensorscope::Figure41Design(), 4, 16);
  struct Case
  {
    const char* What;
    vtkSmartPointer<vtkDataObject> Input;
    int Order;
    const char* Message;
  };
  std::vector<Case> cases;
  // Zero field (only singular points).
  {
    auto image = ToImage(f);
    auto* v = image->GetPointData()->GetArray("member");
    for (vtkIdType i = 0; i < v->GetNumberOfTuples(); ++i)
    {
      v->SetTuple3(i, 0, 0, 0);
    }
    cases.push_back({ "zero field", image, 4, "zero everywhere" });
  }
  cases.push_back({ "N = 0 without RoSyOrder", ToImage(f), 0, "order N is not set" });
  cases.push_back({ "N < 0", ToImage(f), -2, "order N must be positive" });
  {
    auto image = ToImage(f);
    image->GetPointData()->RemoveArray("member");
    cases.push_back({ "missing array", image, 4, "N-RoSy LIC" });
  }
  {
    auto image = ToImage(f);
    image->GetPointData()->GetArray("member")->SetComponent(3, 1, std::nan(""));
    cases.push_back({ "NaN", image, 4, "NaN" });
  }
  {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(4, 4, 3);
    vtkNew<vtkDoubleArray> v;
    v->SetName("member");
    v->SetNumberOfComponents(3);
    v->SetNumberOfTuples(48);
    v->Fill(1.0);
    image->GetPointData()->AddArray(v);
    cases.push_back({ "3D image", image, 4, "one slice in the XY plane" });
  }
  cases.push_back(
    { "non-planar mesh", PlanarMesh(4, 0.0, 0.3, Eigen::Vector2d(1.0, 0.0)), 4, "not planar" });
  cases.push_back(
    { "mesh without the field array", PlanarMesh(4, 0.0, 0.0, Eigen::Vector2d(1.0, 0.0), false), 4, "N-RoSy LIC" });
  cases.push_back({ "empty input", vtkSmartPointer<vtkPolyData>::New(), 4, "N-RoSy LIC" });
  cases.push_back({ "empty image", vtkSmartPointer<vtkImageData>::New(), 4, "N-RoSy LIC" });
  for (const Case& c : cases)
  {
    vtkNew<vtkNRoSyLIC2D> lic;
    tstest::ErrorObserver errors;
    errors.Watch(lic);
    errors.Watch(lic->GetExecutive());
    lic->SetInputData(c.Input);
    lic->SetOrder(c.Order);
    lic->SetResolution(16);
    EXPECT_EQ(tstest::UpdateAndReport(lic), 0) << c.What;
    EXPECT_TRUE(errors.Contains(c.Message)) << c.What << ": " << errors.All();
    EXPECT_EQ(lic->GetOutput()->GetNumberOfPoints(), 0) << c.What;
  }
}

TEST_F(NRoSyLIC2D, RegressionPlanar4RoSy)
{
  // Fig. 4.1: a planar 4-RoSy with several singularities, positive ones
  // yellow, negative ones cyan (found by the mesh core).
  const int size = 256;
  const std::vector<tensorscope::RoSyDesignElement> design = tensorscope::Figure41Design();
  const tensorscope::RoSyImage f = tensorscope::SampleBasisField(design, 4, size);
  const std::vector<tensorscope::PixelSingularity> singularities = tensorscope::BasisFieldSingularities(design, 4, size);
  int positive = 0, negative = 0;
  for (const auto& s : singularities)
  {
    (s.IndexNumerator > 0 ? positive : negative) += 1;
    EXPECT_EQ(std::abs(s.IndexNumerator), 1) << "first-order design elements: index +-1/4";
  }
  EXPECT_EQ(positive, 3);
  EXPECT_EQ(negative, 2);

  vtkNew<vtkNRoSyLIC2D> lic;
  lic->SetInputData(ToImage(f));
  lic->SetOrder(4);
  lic->SetKernelLength(16.0);
  ASSERT_EQ(tstest::UpdateAndReport(lic), 1);
  vtkFloatArray* r = Array(lic->GetOutput(), "LIC");
  std::vector<float> values(r->GetPointer(0), r->GetPointer(0) + r->GetNumberOfTuples());
  const std::vector<uint8_t> rgb = tensorscope::LICPicture(values, size, size, singularities, 4.0);

  vtkNew<vtkImageData> picture;
  picture->SetDimensions(size, size, 1);
  picture->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::copy(rgb.begin(), rgb.end(), static_cast<uint8_t*>(picture->GetScalarPointer()));
  const std::string baseline = std::string(TENSORSCOPE_BASELINE_DIR) + "/TestNRoSyLICPlanar4RoSy.png";
  const std::string produced = std::string(TENSORSCOPE_TEST_TEMP) + "/TestNRoSyLICPlanar4RoSy.png";
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(picture);
  writer->SetFileName(produced.c_str());
  writer->Write();
  ASSERT_TRUE(vtksys::SystemTools::FileExists(baseline)) << "no baseline; new image in " << produced;
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(baseline.c_str());
  reader->Update();
  vtkImageData* base = reader->GetOutput();
  int dims[3];
  base->GetDimensions(dims);
  ASSERT_EQ(dims[0], size);
  ASSERT_EQ(dims[1], size);
  ASSERT_EQ(base->GetNumberOfScalarComponents(), 3);
  const auto* b = static_cast<const uint8_t*>(base->GetScalarPointer());
  double meanDiff = 0.0;
  size_t bad = 0;
  for (size_t i = 0; i < rgb.size(); ++i)
  {
    const int d = std::abs(int(rgb[i]) - int(b[i]));
    meanDiff += d / double(rgb.size());
    bad += d > 40;
  }
  EXPECT_LT(meanDiff, 1.0) << "new image in " << produced;
  EXPECT_LT(bad, rgb.size() / 200) << "new image in " << produced;
}
