// vtkTracelessSuperquadricGlyphs: glyph counts and arrays, orientation on the
// output geometry, sampling, 6- and 9-component input, deterministic output
// for any thread count, and one test per bad-input case.
#include "tsTestUtilities.h"

#include "vtkTracelessSuperquadricGlyphs.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkCellData.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>

namespace
{
/// Points on a line, one tensor R diag(l) R^T each (random frames, eigenvalues).
vtkSmartPointer<vtkPolyData> RandomTensors(int n, int components, unsigned seed = 1)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkDoubleArray> t;
  t->SetName("Stress");
  t->SetNumberOfComponents(components);
  for (int i = 0; i < n; ++i)
  {
    pts->InsertNextPoint(3.0 * i, 0.0, 0.0);
    Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
    q.normalize();
    const Eigen::Matrix3d r = q.toRotationMatrix();
    const Eigen::Vector3d l(g(rng), g(rng), g(rng));
    const Eigen::Matrix3d m = r * l.asDiagonal() * r.transpose();
    if (components == 9)
    {
      double c[9];
      for (int a = 0; a < 9; ++a)
      {
        c[a] = m(a / 3, a % 3);
      }
      t->InsertNextTuple(c);
    }
    else
    {
      const double c[6] = { m(0, 0), m(1, 1), m(2, 2), m(0, 1), m(1, 2), m(0, 2) };
      t->InsertNextTuple(c);
    }
  }
  pd->SetPoints(pts);
  pd->GetPointData()->AddArray(t);
  return pd;
}

vtkSmartPointer<vtkPolyData> RunGlyphs(vtkDataObject* input, vtkTracelessSuperquadricGlyphs* f)
{
  f->SetInputData(input);
  f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Stress");
  f->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(f->GetOutput());
  return out;
}

void ExpectFailure(vtkDataObject* input, const char* name, const std::string& expected)
{
  vtkNew<vtkTracelessSuperquadricGlyphs> filter;
  tstest::ErrorObserver errors;
  errors.Watch(filter);
  errors.Watch(filter->GetExecutive());
  filter->SetInputData(input);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name);
  EXPECT_EQ(tstest::UpdateAndReport(filter), 0) << expected;
  EXPECT_TRUE(errors.Contains(expected)) << "wanted '" << expected << "' in: " << errors.All();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0) << "partial output";
}
} // namespace

TEST(Glyphs, CountsArraysAndOrientation)
{
  vtkSMPTools::SetBackend("STDThread");
  auto input = RandomTensors(50, 9);
  vtkNew<vtkTracelessSuperquadricGlyphs> f;
  f->SetThetaResolution(16);
  f->SetPhiResolution(8);
  auto out = RunGlyphs(input, f);
  const vtkIdType ppg = 16 * 9;
  ASSERT_EQ(out->GetNumberOfPoints(), 50 * ppg);
  EXPECT_EQ(out->GetNumberOfPolys(), 50 * (2 * 16 * 8 - 2 * 16));
  for (const char* name : { "Normals", "GlyphColors", "GlyphBand", "InputPointId", "Trace",
         "Magnitude", "DeviatorMagnitude", "Mode", "LuneTheta", "LunePhi", "TensorClass" })
  {
    EXPECT_NE(out->GetPointData()->GetArray(name), nullptr) << name;
  }
  // Orientation measured on the output: each glyph's extent along the
  // eigenvectors of its (traceless) tensor is |mu_i| (radii floor 0.1 max).
  vtkDataArray* t = input->GetPointData()->GetArray("Stress");
  vtkDataArray* ids = out->GetPointData()->GetArray("InputPointId");
  for (vtkIdType gi = 0; gi < 50; ++gi)
  {
    const vtkIdType id = static_cast<vtkIdType>(ids->GetTuple1(gi * ppg));
    EXPECT_EQ(id, gi);
    double c[9];
    t->GetTuple(id, c);
    Eigen::Matrix3d m;
    m << c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8];
    m -= Eigen::Matrix3d::Identity() * (m.trace() / 3.0);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(m);
    const Eigen::Vector3d mu = es.eigenvalues();
    const double big = mu.cwiseAbs().maxCoeff();
    double center[3];
    input->GetPoint(id, center);
    Eigen::Vector3d extent = Eigen::Vector3d::Zero();
    for (vtkIdType v = gi * ppg; v < (gi + 1) * ppg; ++v)
    {
      double p[3];
      out->GetPoint(v, p);
      const Eigen::Vector3d d(p[0] - center[0], p[1] - center[1], p[2] - center[2]);
      extent = extent.cwiseMax((es.eigenvectors().transpose() * d).cwiseAbs());
    }
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_NEAR(extent[i], std::max(std::abs(mu[i]), 0.1 * big),
        1e-5 * big + 1e-6 * (1.0 + std::abs(center[0]))) << "glyph " << gi;
    }
  }
}

TEST(Glyphs, SixAndNineComponentsAgree)
{
  vtkNew<vtkTracelessSuperquadricGlyphs> a, b;
  auto outA = RunGlyphs(RandomTensors(20, 9, 4), a);
  auto outB = RunGlyphs(RandomTensors(20, 6, 4), b);
  ASSERT_EQ(outA->GetNumberOfPoints(), outB->GetNumberOfPoints());
  for (vtkIdType i = 0; i < outA->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    outA->GetPoint(i, p);
    outB->GetPoint(i, q);
    ASSERT_NEAR(p[0], q[0], 1e-5);
    ASSERT_NEAR(p[1], q[1], 1e-5);
    ASSERT_NEAR(p[2], q[2], 1e-5);
  }
}

TEST(Glyphs, DeterministicForAnyThreadCount)
{
  auto input = RandomTensors(3000, 9, 8);
  vtkSMPTools::SetBackend("Sequential");
  vtkNew<vtkTracelessSuperquadricGlyphs> a;
  auto one = RunGlyphs(input, a);
  vtkSMPTools::SetBackend("STDThread");
  vtkNew<vtkTracelessSuperquadricGlyphs> b;
  auto many = RunGlyphs(input, b);
  ASSERT_EQ(one->GetNumberOfPoints(), many->GetNumberOfPoints());
  vtkDataArray* pa = one->GetPoints()->GetData();
  vtkDataArray* pb = many->GetPoints()->GetData();
  for (vtkIdType i = 0; i < pa->GetNumberOfValues(); ++i)
  {
    ASSERT_EQ(pa->GetVariantValue(i).ToDouble(), pb->GetVariantValue(i).ToDouble());
  }
}

TEST(Glyphs, Sampling)
{
  auto input = RandomTensors(1000, 9, 2);
  vtkNew<vtkTracelessSuperquadricGlyphs> f;
  f->SetThetaResolution(4);
  f->SetPhiResolution(2);
  const vtkIdType ppg = 4 * 3;
  std::vector<vtkIdType> ids;
  f->SetSamplingModeToStride();
  f->SetStride(7);
  f->SampleIds(1000, ids);
  ASSERT_EQ(ids.size(), std::size_t(143));
  EXPECT_EQ(ids[1], 7);
  EXPECT_EQ(RunGlyphs(input, f)->GetNumberOfPoints(), 143 * ppg);
  for (int mode : { vtkTracelessSuperquadricGlyphs::RANDOM, vtkTracelessSuperquadricGlyphs::JITTERED })
  {
    f->SetSamplingMode(mode);
    for (vtkIdType k : { 10, 400, 900, 5000 })
    {
      f->SetMaximumNumberOfGlyphs(k);
      f->SampleIds(1000, ids);
      const std::set<vtkIdType> distinct(ids.begin(), ids.end());
      EXPECT_EQ(ids.size(), std::size_t(std::min<vtkIdType>(k, 1000))) << mode;
      EXPECT_EQ(distinct.size(), ids.size());
      EXPECT_TRUE(std::is_sorted(ids.begin(), ids.end()));
      EXPECT_GE(*distinct.begin(), 0);
      EXPECT_LT(*distinct.rbegin(), 1000);
      if (mode == vtkTracelessSuperquadricGlyphs::JITTERED && k < 1000)
      {
        // one per stratum
        for (vtkIdType j = 0; j < k; ++j)
        {
          EXPECT_GE(ids[j], j * 1000 / k);
          EXPECT_LT(ids[j], (j + 1) * 1000 / k);
        }
      }
    }
    // Same seed, same sample; another seed, another one.
    f->SetMaximumNumberOfGlyphs(50);
    std::vector<vtkIdType> again, other;
    f->SampleIds(1000, ids);
    f->SampleIds(1000, again);
    f->SetSeed(99);
    f->SampleIds(1000, other);
    f->SetSeed(0);
    EXPECT_EQ(ids, again);
    EXPECT_NE(ids, other);
  }
  f->SetSamplingModeToRandom();
  f->SetMaximumNumberOfGlyphs(25);
  EXPECT_EQ(RunGlyphs(input, f)->GetNumberOfPoints(), 25 * ppg);
}

TEST(Glyphs, ZeroDegenerateAndNaNTensors)
{
  // zero, isotropic, linear degenerate, planar degenerate, NaN, Inf
  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkDoubleArray> t;
  t->SetName("Stress");
  t->SetNumberOfComponents(6);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double rows[6][6] = { { 0, 0, 0, 0, 0, 0 }, { 2, 2, 2, 0, 0, 0 }, { 3, 1, 1, 0, 0, 0 },
    { 3, 3, 1, 0, 0, 0 }, { nan, 1, 1, 0, 0, 0 }, { 1, 1, inf, 0, 0, 0 } };
  for (int i = 0; i < 6; ++i)
  {
    pts->InsertNextPoint(i, 0, 0);
    t->InsertNextTuple(rows[i]);
  }
  pd->SetPoints(pts);
  pd->GetPointData()->AddArray(t);
  vtkNew<vtkTracelessSuperquadricGlyphs> f;
  int warnings = 0;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(&warnings);
  cb->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  f->AddObserver(vtkCommand::WarningEvent, cb);
  auto out = RunGlyphs(pd, f);
  const vtkIdType ppg = 16 * 9;
  EXPECT_EQ(warnings, 1); // the two non-finite tensors, one message
  EXPECT_EQ(out->GetNumberOfPoints(), 2 * ppg); // the two degenerate ones
  EXPECT_EQ(out->GetFieldData()->GetArray("SkippedGlyphs")->GetTuple1(0), 4);
  vtkDataArray* n = out->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double v[3];
    n->GetTuple(i, v);
    ASSERT_NEAR(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), 1.0, 1e-5);
  }
  // The degenerate glyphs carry their band: linear (-1) on the first, planar (+1) on the second.
  vtkDataArray* bands = out->GetPointData()->GetArray("GlyphBand");
  std::set<int> first, second;
  for (vtkIdType i = 0; i < ppg; ++i)
  {
    first.insert(int(bands->GetTuple1(i)));
    second.insert(int(bands->GetTuple1(ppg + i)));
  }
  EXPECT_EQ(first, (std::set<int>{ -1, 0 }));
  EXPECT_EQ(second, (std::set<int>{ 0, 1 }));
  // With the trace, the isotropic tensor gets a glyph (a sphere); the zero tensor never.
  f->ScaleByMagnitudeOff();
  f->TracelessOff();
  EXPECT_EQ(RunGlyphs(pd, f)->GetNumberOfPoints(), 3 * ppg);
}

TEST(Glyphs, BadInputMissingArray)
{
  ExpectFailure(RandomTensors(3, 9), "Strain", "no point data array 'Strain'");
}

TEST(Glyphs, BadInputWrongComponents)
{
  auto pd = RandomTensors(3, 9);
  vtkNew<vtkDoubleArray> v;
  v->SetName("Velocity");
  v->SetNumberOfComponents(3);
  v->SetNumberOfTuples(3);
  v->Fill(1.0);
  pd->GetPointData()->AddArray(v);
  ExpectFailure(pd, "Velocity", "has 3 components; expected 6 or 9");
}

TEST(Glyphs, BadInputEmpty)
{
  vtkNew<vtkPolyData> empty;
  ExpectFailure(empty, "Stress", "no points");
}

TEST(Glyphs, BadInputCellData)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(3, 3, 3);
  vtkNew<vtkDoubleArray> t;
  t->SetName("Stress");
  t->SetNumberOfComponents(9);
  t->SetNumberOfTuples(image->GetNumberOfCells());
  t->Fill(1.0);
  image->GetCellData()->AddArray(t);
  vtkNew<vtkTracelessSuperquadricGlyphs> filter;
  tstest::ErrorObserver errors;
  errors.Watch(filter);
  errors.Watch(filter->GetExecutive());
  filter->SetInputData(image);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "Stress");
  EXPECT_EQ(tstest::UpdateAndReport(filter), 0);
  EXPECT_TRUE(errors.Contains("cell data")) << errors.All();
}

TEST(Glyphs, CompositeBlockByBlock)
{
  vtkNew<vtkMultiBlockDataSet> mb;
  mb->SetBlock(0, RandomTensors(10, 9, 3));
  mb->SetBlock(1, RandomTensors(7, 6, 5));
  vtkNew<vtkTracelessSuperquadricGlyphs> f;
  f->SetInputData(mb);
  f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Stress");
  f->Update();
  auto* out = vtkMultiBlockDataSet::SafeDownCast(f->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  ASSERT_EQ(out->GetNumberOfBlocks(), 2u);
  EXPECT_EQ(vtkPolyData::SafeDownCast(out->GetBlock(0))->GetNumberOfPoints(), 10 * 16 * 9);
  EXPECT_EQ(vtkPolyData::SafeDownCast(out->GetBlock(1))->GetNumberOfPoints(), 7 * 16 * 9);
}
