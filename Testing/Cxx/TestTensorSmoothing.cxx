// vtkTensorSmoothing: a linear tensor field is reproduced in the interior on
// image data and on its tetrahedralization, the two agree on a quadratic
// field when their widths are matched, missing values are counted and
// filled, the array is replaced in place, and bad input is an error.
#include "tsGaussianSmoothing.h"
#include "tsTestUtilities.h"

#include "vtkCellData.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkLinearTensorFieldSource.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTensorSmoothing.h"
#include "vtkTriangleFilter.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace
{
const double NaN = std::numeric_limits<double>::quiet_NaN();

/// A general (non-symmetric) linear tensor field on [-1, 1]^3, 17^3 points.
vtkSmartPointer<vtkDataSet> LinearField(int outputType)
{
  vtkNew<vtkLinearTensorFieldSource> source;
  const double t0[9] = { 1, 0.5, -2, 0.25, 3, 0, 1, -1, 0.5 };
  const double tx[9] = { 2, 0, 1, -1, 0.5, 0, 0, 3, -2 };
  const double ty[9] = { 0, -1.5, 0, 1, 0, 2, 0.75, 0, 1 };
  const double tz[9] = { -1, 0, 0.5, 0, 1, -3, 0, 0.25, 0 };
  source->SetT0(t0);
  source->SetTx(tx);
  source->SetTy(ty);
  source->SetTz(tz);
  source->SetDimensions(17, 17, 17);
  source->SetBounds(-1, 1, -1, 1, -1, 1);
  source->SetOutputType(outputType);
  source->Update();
  auto out = vtkSmartPointer<vtkDataSet>::Take(
    vtkDataSet::SafeDownCast(source->GetOutputDataObject(0))->NewInstance());
  out->ShallowCopy(source->GetOutputDataObject(0));
  return out;
}

vtkSmartPointer<vtkDataSet> Smoothed(vtkTensorSmoothing* filter, vtkDataSet* input)
{
  filter->SetInputData(input);
  filter->Update();
  auto out = vtkSmartPointer<vtkDataSet>::Take(filter->GetOutput()->NewInstance());
  out->ShallowCopy(filter->GetOutput());
  return out;
}

double FieldValue(vtkDataSet* data, const char* name)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  return a ? a->GetTuple1(0) : NaN;
}

/// Max |a - b| over the points at least @p margin (world) inside the box [-1, 1]^3.
double InteriorDifference(vtkDataSet* data, vtkDataArray* a, vtkDataArray* b, double margin, int* count)
{
  double worst = 0.0;
  *count = 0;
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    if (std::max({ std::abs(p[0]), std::abs(p[1]), std::abs(p[2]) }) > 1.0 - margin)
    {
      continue;
    }
    ++*count;
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      worst = std::max(worst, std::abs(a->GetComponent(i, c) - b->GetComponent(i, c)));
    }
  }
  return worst;
}

vtkSmartPointer<vtkImageData> Image(int nx, int ny, int nz, int components, const char* name)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double p[3];
    image->GetPoint(i, p);
    for (int c = 0; c < components; ++c)
    {
      a->SetComponent(i, c, 1.0 + (c + 1) * p[0] - 0.5 * c * p[1] + 0.25 * p[2]);
    }
  }
  image->GetPointData()->AddArray(a);
  return image;
}

template <typename Filter>
void ExpectFailure(Filter* filter, vtkDataObject* input, const std::string& expected)
{
  tstest::ErrorObserver errors;
  errors.Watch(filter);
  errors.Watch(filter->GetExecutive());
  filter->SetInputData(input);
  EXPECT_EQ(tstest::UpdateAndReport(filter), 0) << expected;
  EXPECT_TRUE(errors.Contains(expected)) << "wanted '" << expected << "' in: " << errors.All();
  vtkDataSet* out = filter->GetOutput();
  EXPECT_TRUE(!out || out->GetPointData()->GetNumberOfArrays() == 0) << "partial output";
}
} // namespace

TEST(TensorSmoothing, LinearFieldOnImageAndTetrahedra)
{
  auto image = LinearField(vtkLinearTensorFieldSource::IMAGE_DATA);
  auto tets = LinearField(vtkLinearTensorFieldSource::TETRAHEDRA);
  ASSERT_TRUE(tets->IsA("vtkUnstructuredGrid"));
  ASSERT_EQ(image->GetNumberOfPoints(), tets->GetNumberOfPoints());
  vtkNew<vtkTensorSmoothing> smoothImage, smoothTets;
  auto a = Smoothed(smoothImage, image);
  auto b = Smoothed(smoothTets, tets);
  const double h = 2.0 / 16.0;
  // Image: s = 1 cell. Tetrahedra (five per voxel): s = the mean edge length
  // of the cells, (12 h + 18 sqrt(2) h) / 30 per voxel.
  EXPECT_DOUBLE_EQ(FieldValue(a, "SmoothingWidth"), 1.0);
  EXPECT_NEAR(FieldValue(b, "SmoothingWidth"), (12.0 + 18.0 * std::sqrt(2.0)) / 30.0 * h, 1e-12 * h);
  EXPECT_EQ(FieldValue(a, "MissingValues"), 0);
  EXPECT_EQ(FieldValue(b, "UnfilledValues"), 0);
  vtkDataArray* original = image->GetPointData()->GetArray("Tensor");
  vtkDataArray* sa = a->GetPointData()->GetArray("Tensor");
  vtkDataArray* sb = b->GetPointData()->GetArray("Tensor");
  ASSERT_NE(sa, nullptr);
  ASSERT_NE(sb, nullptr);
  EXPECT_EQ(a->GetPointData()->GetTensors(), sa); // still the active tensors
  EXPECT_EQ(b->GetPointData()->GetTensors(), sb);
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); i += 97)
  {
    double p[3], q[3];
    image->GetPoint(i, p);
    tets->GetPoint(i, q);
    ASSERT_EQ(p[0], q[0]); // the same points in the same order
  }
  // Exact (up to rounding) beyond the cutoff from the boundary; the margin
  // of the tetrahedra's ball is Cutoff times their larger width.
  const double margin = 3.0 * FieldValue(b, "SmoothingWidth") + 1e-9;
  int count = 0;
  const double scale = 10.0;
  EXPECT_LE(InteriorDifference(a, sa, original, 3 * h - 1e-9, &count), 1e-12 * scale);
  EXPECT_EQ(count, 11 * 11 * 11);
  EXPECT_LE(InteriorDifference(b, sb, original, margin, &count), 1e-12 * scale);
  EXPECT_GT(count, 200);
  EXPECT_LE(InteriorDifference(a, sa, sb, margin, &count), 1e-12 * scale);
  // Near the boundary the normalized convolution is biased (one-sided).
  EXPECT_GT(std::abs(sa->GetComponent(0, 0) - original->GetComponent(0, 0)), 1e-3);
}

TEST(TensorSmoothing, ImageAndTetrahedraAgreeWithMatchedWidths)
{
  // A quadratic field f = (x^2, -2 y z, x^2 + z^2): where the kernel is
  // whole both give f + s^2 (1, 0, 2) with s the world width, up to the
  // truncation (Cutoff 6: the box's second moment is 1e-7 s^2 below s^2,
  // the ball's about 1e-6 s^2).
  auto image = LinearField(vtkLinearTensorFieldSource::IMAGE_DATA);
  vtkNew<vtkDoubleArray> f;
  f->SetName("F");
  f->SetNumberOfComponents(3);
  f->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double p[3];
    image->GetPoint(i, p);
    f->SetTuple3(i, p[0] * p[0], -2.0 * p[1] * p[2], p[0] * p[0] + p[2] * p[2]);
  }
  image->GetPointData()->AddArray(f);
  vtkNew<vtkDataSetTriangleFilter> triangulate;
  triangulate->SetInputData(image);
  triangulate->Update();
  vtkDataSet* tets = triangulate->GetOutput();
  const double h = 2.0 / 16.0, sigma = 1.0;
  const double meanEdge = (12.0 + 18.0 * std::sqrt(2.0)) / 30.0 * h;
  vtkNew<vtkTensorSmoothing> si, st;
  for (vtkTensorSmoothing* s : { si.Get(), st.Get() })
  {
    s->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "F");
    s->SetCutoff(6.0);
  }
  si->SetStandardDeviation(sigma);
  st->SetStandardDeviation(sigma * h / meanEdge);
  auto a = Smoothed(si, image);
  auto b = Smoothed(st, tets);
  EXPECT_NEAR(FieldValue(b, "SmoothingWidth"), sigma * h, 1e-12 * h);
  const double s2 = sigma * h * sigma * h;
  vtkDataArray* fa = a->GetPointData()->GetArray("F");
  vtkDataArray* fb = b->GetPointData()->GetArray("F");
  double worstA = 0, worstAB = 0;
  int count = 0;
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double p[3];
    image->GetPoint(i, p);
    if (std::max({ std::abs(p[0]), std::abs(p[1]), std::abs(p[2]) }) > 1.0 - 6 * h + 1e-9)
    {
      continue;
    }
    ++count;
    const double want[3] = { f->GetComponent(i, 0) + s2, f->GetComponent(i, 1),
      f->GetComponent(i, 2) + 2 * s2 };
    for (int c = 0; c < 3; ++c)
    {
      worstA = std::max(worstA, std::abs(fa->GetComponent(i, c) - want[c]));
      worstAB = std::max(worstAB, std::abs(fa->GetComponent(i, c) - fb->GetComponent(i, c)));
    }
  }
  EXPECT_GT(count, 100);
  std::printf("quadratic field, s = %g: image vs x^2 + s^2 %.3g, image vs tetrahedra %.3g (s^2 = %.3g)\n",
    sigma * h, worstA, worstAB, s2);
  EXPECT_LE(worstA, 1e-6 * s2);
  EXPECT_LE(worstAB, 1e-5 * s2);
}

TEST(TensorSmoothing, MissingValuesAreCountedAndFilled)
{
  auto image = Image(20, 18, 16, 3, "U");
  vtkDataArray* u = image->GetPointData()->GetArray("U");
  // Scattered: 5 NaN, 2 Inf tuples (one component each).
  const vtkIdType scattered[] = { 0, 17, 400, 2000, 3001, 4500, 5700 };
  for (int t = 0; t < 7; ++t)
  {
    u->SetComponent(scattered[t], t % 3, t < 5 ? NaN : std::numeric_limits<double>::infinity());
  }
  vtkNew<vtkTensorSmoothing> smooth;
  smooth->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "U");
  smooth->ComputeNoiseGainOn();
  auto out = Smoothed(smooth, image);
  EXPECT_EQ(FieldValue(out, "MissingValues"), 7);
  EXPECT_EQ(FieldValue(out, "UnfilledValues"), 0);
  vtkDataArray* s = out->GetPointData()->GetArray("U");
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      ASSERT_TRUE(std::isfinite(s->GetComponent(i, c))) << i;
    }
  }
  // A hole of 9^3 points (2R + 3 with R = 3): its 3^3 middle points stay NaN.
  for (int k = 4; k < 13; ++k)
    for (int j = 4; j < 13; ++j)
      for (int i = 4; i < 13; ++i)
        u->SetComponent(i + 20 * (j + 18 * k), 1, NaN);
  u->Modified();
  out = Smoothed(smooth, image);
  EXPECT_EQ(FieldValue(out, "MissingValues"), 7 + 729 - 0); // none of the scattered ones inside
  EXPECT_EQ(FieldValue(out, "UnfilledValues"), 27);
  s = out->GetPointData()->GetArray("U");
  const vtkIdType middle = 8 + 20 * (8 + 18 * 8);
  EXPECT_TRUE(std::isnan(s->GetComponent(middle, 0)));
  EXPECT_TRUE(std::isnan(out->GetPointData()->GetArray("NoiseGain")->GetTuple1(middle)));
  EXPECT_TRUE(std::isfinite(s->GetComponent(4 + 20 * (8 + 18 * 8), 0))); // a face of the hole
}

TEST(TensorSmoothing, ArrayReplacedInPlaceAndOptions)
{
  auto image = Image(14, 13, 12, 9, "T");
  image->GetPointData()->SetActiveTensors("T");
  vtkNew<vtkIntArray> other;
  other->SetName("Label");
  other->SetNumberOfTuples(image->GetNumberOfPoints());
  other->FillValue(3);
  image->GetPointData()->AddArray(other);
  vtkNew<vtkTensorSmoothing> smooth; // default array: the active tensors
  smooth->SetStandardDeviation(1.5);
  smooth->KeepUnsmoothedOn();
  smooth->ComputeNoiseGainOn();
  auto out = Smoothed(smooth, image);
  vtkPointData* pd = out->GetPointData();
  EXPECT_EQ(pd->GetNumberOfArrays(), 4); // T, Label, T_Unsmoothed, NoiseGain
  ASSERT_NE(pd->GetTensors(), nullptr);
  EXPECT_STREQ(pd->GetTensors()->GetName(), "T");
  EXPECT_NE(pd->GetTensors(), image->GetPointData()->GetArray("T"));
  EXPECT_EQ(pd->GetArray("Label"), other.Get());
  vtkDataArray* kept = pd->GetArray("T_Unsmoothed");
  ASSERT_NE(kept, nullptr);
  EXPECT_EQ(kept->GetTuple(100)[4], image->GetPointData()->GetArray("T")->GetTuple(100)[4]);
  vtkDataArray* gain = pd->GetArray("NoiseGain");
  ASSERT_NE(gain, nullptr);
  const vtkIdType centre = 7 + 14 * (6 + 13 * 6);
  EXPECT_NEAR(gain->GetTuple1(centre), tensorscope::GridInteriorNoiseGain(1.5, 3.0, 3), 1e-15);
  EXPECT_NEAR(gain->GetTuple1(centre), tensorscope::ContinuousNoiseGain(1.5, 3), 0.015 * gain->GetTuple1(centre));
  // Input types: float stays float, integers become double.
  vtkNew<vtkFloatArray> floats;
  floats->DeepCopy(image->GetPointData()->GetArray("T"));
  floats->SetName("T");
  image->GetPointData()->AddArray(floats);
  smooth->KeepUnsmoothedOff();
  out = Smoothed(smooth, image);
  EXPECT_EQ(out->GetPointData()->GetArray("T")->GetDataType(), VTK_FLOAT);
  vtkNew<vtkTensorSmoothing> labels;
  labels->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Label");
  out = Smoothed(labels, image);
  EXPECT_EQ(out->GetPointData()->GetArray("Label")->GetDataType(), VTK_DOUBLE);
  EXPECT_DOUBLE_EQ(out->GetPointData()->GetArray("Label")->GetTuple1(5), 3.0);
}

TEST(TensorSmoothing, ZeroWidthPassesTheArrayThrough)
{
  auto image = Image(6, 6, 6, 3, "U");
  image->GetPointData()->GetArray("U")->SetComponent(3, 0, NaN);
  vtkNew<vtkTensorSmoothing> smooth;
  smooth->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "U");
  smooth->SetStandardDeviation(-2.0); // clamped to 0
  EXPECT_EQ(smooth->GetStandardDeviation(), 0.0);
  auto out = Smoothed(smooth, image);
  EXPECT_EQ(out->GetPointData()->GetArray("U"), image->GetPointData()->GetArray("U"));
  EXPECT_EQ(FieldValue(out, "MissingValues"), 1);
  EXPECT_EQ(FieldValue(out, "UnfilledValues"), 1);
  smooth->SetCutoff(50.0);
  EXPECT_EQ(smooth->GetCutoff(), 10.0);
}

TEST(TensorSmoothing, TwoDimensionalImageAndSurface)
{
  auto flat = Image(20, 16, 1, 3, "U");
  vtkNew<vtkTensorSmoothing> smooth;
  smooth->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "U");
  auto out = Smoothed(smooth, flat);
  vtkDataArray* s = out->GetPointData()->GetArray("U");
  vtkDataArray* u = flat->GetPointData()->GetArray("U");
  const vtkIdType inside = 10 + 20 * 8;
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(s->GetComponent(inside, c), u->GetComponent(inside, c), 1e-12);
  }
  // A triangulated plane: s = the mean edge length of its triangles.
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(20, 20);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  triangles->Update();
  vtkSmartPointer<vtkPolyData> surface = triangles->GetOutput();
  vtkNew<vtkDoubleArray> v;
  v->SetName("V");
  v->SetNumberOfTuples(surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    v->SetValue(i, 2.0 * p[0] - p[1]);
  }
  surface->GetPointData()->AddArray(v);
  smooth->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "V");
  out = Smoothed(smooth, surface);
  const double h = 1.0 / 20.0;
  EXPECT_NEAR(FieldValue(out, "SmoothingWidth"), (2.0 + std::sqrt(2.0)) / 3.0 * h, 1e-12);
  vtkDataArray* sv = out->GetPointData()->GetArray("V");
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    if (std::max(std::abs(p[0]), std::abs(p[1])) < 0.5 - 3.0 * FieldValue(out, "SmoothingWidth") - 1e-9)
    {
      // (float coordinates: the neighbourhoods are symmetric to 1e-8 only)
      EXPECT_NEAR(sv->GetTuple1(i), v->GetValue(i), 1e-7) << i;
    }
  }
}

TEST(TensorSmoothing, MultiBlockIsSmoothedBlockByBlock)
{
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetBlock(0, Image(8, 8, 8, 3, "U"));
  blocks->SetBlock(1, Image(6, 7, 5, 3, "U"));
  vtkNew<vtkTensorSmoothing> smooth;
  smooth->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "U");
  smooth->SetInputData(blocks);
  smooth->Update();
  auto* out = vtkMultiBlockDataSet::SafeDownCast(smooth->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  ASSERT_EQ(out->GetNumberOfBlocks(), 2u);
  for (unsigned b = 0; b < 2; ++b)
  {
    auto* block = vtkDataSet::SafeDownCast(out->GetBlock(b));
    ASSERT_NE(block, nullptr);
    EXPECT_NE(block->GetPointData()->GetArray("U"),
      vtkDataSet::SafeDownCast(blocks->GetBlock(b))->GetPointData()->GetArray("U"));
    EXPECT_NE(block->GetFieldData()->GetArray("MissingValues"), nullptr);
  }
}

TEST(TensorSmoothing, AsksForGhostLevelsAsDeepAsTheKernel)
{
  auto check = [](int outputType, double sigma, double cutoff, int expected) {
    vtkNew<vtkLinearTensorFieldSource> source;
    source->SetOutputType(outputType);
    vtkNew<vtkTensorSmoothing> smooth;
    smooth->SetInputConnection(source->GetOutputPort());
    smooth->SetStandardDeviation(sigma);
    smooth->SetCutoff(cutoff);
    smooth->UpdatePiece(0, 2, 0);
    EXPECT_EQ(source->GetOutputInformation(0)->Get(
                vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS()),
      expected)
      << outputType << " " << sigma << " " << cutoff;
  };
  check(vtkLinearTensorFieldSource::IMAGE_DATA, 1.0, 3.0, 3);
  check(vtkLinearTensorFieldSource::IMAGE_DATA, 1.5, 3.0, 5); // ceil(4.5)
  check(vtkLinearTensorFieldSource::IMAGE_DATA, 0.0, 3.0, 0);
  check(vtkLinearTensorFieldSource::TETRAHEDRA, 1.0, 3.0, 7); // 2 ceil(3) + 1
}

TEST(TensorSmoothing, SameResultForAnyThreadCount)
{
  auto image = LinearField(vtkLinearTensorFieldSource::IMAGE_DATA);
  auto tets = LinearField(vtkLinearTensorFieldSource::TETRAHEDRA);
  vtkDataArray* t = image->GetPointData()->GetArray("Tensor");
  for (vtkIdType i = 0; i < t->GetNumberOfValues(); ++i)
  {
    t->SetComponent(i / 9, i % 9, t->GetComponent(i / 9, i % 9) + std::sin(1.7 * i));
  }
  tets->GetPointData()->AddArray(t);
  auto run = [&](vtkDataSet* input, int threads) {
    EXPECT_TRUE(vtkSMPTools::SetBackend("STDThread"));
    vtkSMPTools::Initialize(threads);
    vtkNew<vtkTensorSmoothing> smooth;
    smooth->ComputeNoiseGainOn();
    auto out = Smoothed(smooth, input);
    vtkNew<vtkDoubleArray> copy;
    copy->DeepCopy(out->GetPointData()->GetArray("Tensor"));
    copy->InsertNextValue(FieldValue(out, "SmoothingWidth"));
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      copy->InsertNextValue(out->GetPointData()->GetArray("NoiseGain")->GetTuple1(i));
    }
    return vtkSmartPointer<vtkDoubleArray>(copy);
  };
  for (vtkDataSet* input : { static_cast<vtkDataSet*>(image), static_cast<vtkDataSet*>(tets) })
  {
    auto one = run(input, 1), two = run(input, 2);
    ASSERT_EQ(one->GetNumberOfValues(), two->GetNumberOfValues());
    for (vtkIdType i = 0; i < one->GetNumberOfValues(); ++i)
    {
      ASSERT_EQ(one->GetValue(i), two->GetValue(i)) << input->GetClassName() << " " << i;
    }
  }
  vtkSMPTools::Initialize(0);
}

TEST(TensorSmoothing, BadInput)
{
  auto image = Image(5, 5, 5, 3, "U");
  {
    vtkNew<vtkTensorSmoothing> f;
    f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Speed");
    ExpectFailure(f.Get(), image, "no point data array 'Speed'");
  }
  {
    // Cell data only.
    auto cells = vtkSmartPointer<vtkImageData>::New();
    cells->SetDimensions(4, 4, 4);
    vtkNew<vtkDoubleArray> c;
    c->SetName("C");
    c->SetNumberOfComponents(3);
    c->SetNumberOfTuples(cells->GetNumberOfCells());
    c->Fill(1.0);
    cells->GetCellData()->AddArray(c);
    vtkNew<vtkTensorSmoothing> f;
    f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "C");
    ExpectFailure(f.Get(), cells, "is cell data; the smoothing needs point data");
    vtkNew<vtkTensorSmoothing> g; // nothing named, no point array: the first cell array fits
    ExpectFailure(g.Get(), cells, "is cell data");
  }
  {
    vtkNew<vtkUnstructuredGrid> empty;
    vtkNew<vtkTensorSmoothing> f;
    ExpectFailure(f.Get(), empty, "empty");
    vtkNew<vtkImageData> emptyImage;
    vtkNew<vtkTensorSmoothing> g;
    ExpectFailure(g.Get(), emptyImage, "empty");
  }
  {
    auto nan = Image(4, 4, 4, 1, "S");
    vtkDataArray* s = nan->GetPointData()->GetArray("S");
    for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
    {
      s->SetTuple1(i, i % 2 ? NaN : std::numeric_limits<double>::infinity());
    }
    vtkNew<vtkTensorSmoothing> f;
    f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "S");
    ExpectFailure(f.Get(), nan, "every value of the array 'S' is missing");
  }
  {
    // Points without cells: no edge length to scale the width.
    vtkNew<vtkPolyData> cloud;
    vtkNew<vtkPoints> pts;
    vtkNew<vtkDoubleArray> s;
    s->SetName("S");
    for (int i = 0; i < 10; ++i)
    {
      pts->InsertNextPoint(i, 0.5 * i, 0);
      s->InsertNextValue(i);
    }
    cloud->SetPoints(pts);
    cloud->GetPointData()->AddArray(s);
    vtkNew<vtkTensorSmoothing> f;
    f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "S");
    ExpectFailure(f.Get(), cloud, "has no cells with edges");
  }
}

TEST(TensorSmoothing, PrintSelfListsEveryProperty)
{
  vtkNew<vtkTensorSmoothing> filter;
  std::ostringstream s;
  filter->Print(s);
  for (const char* p : { "StandardDeviation: 1", "Cutoff: 3", "KeepUnsmoothed: 0", "ComputeNoiseGain: 0" })
  {
    EXPECT_NE(s.str().find(p), std::string::npos) << p;
  }
}
