// Composite inputs (multiblock, partitioned) are processed block by block and
// keep their structure.
#include "tsTestUtilities.h"

#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkRateOfStrainTensor.h"
#include "vtkSullivanVortexSource.h"
#include "vtkTensorInvariants.h"

#include <gtest/gtest.h>

namespace
{
vtkSmartPointer<vtkImageData> Block(double x0)
{
  vtkNew<vtkSullivanVortexSource> source;
  source->SetDimensions(8, 8, 8);
  source->SetBounds(x0, x0 + 2, -1, 1, 0, 2);
  source->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(source->GetOutput());
  return image;
}

vtkDataObject* RunPipeline(vtkDataObject* input, vtkNew<vtkRateOfStrainTensor>& strain,
  vtkNew<vtkTensorInvariants>& invariants)
{
  strain->SetInputData(input);
  invariants->SetInputConnection(strain->GetOutputPort());
  invariants->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "RateOfStrain");
  invariants->Update();
  return invariants->GetOutputDataObject(0);
}
}

TEST(Composite, MultiBlockKeepsStructure)
{
  vtkNew<vtkMultiBlockDataSet> input;
  vtkNew<vtkMultiBlockDataSet> nested;
  nested->SetBlock(0, Block(0.0));
  input->SetBlock(0, Block(-3.0));
  input->SetBlock(1, nested);
  input->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "left");
  vtkNew<vtkRateOfStrainTensor> strain;
  vtkNew<vtkTensorInvariants> invariants;
  auto* out = vtkMultiBlockDataSet::SafeDownCast(RunPipeline(input, strain, invariants));
  ASSERT_NE(out, nullptr);
  ASSERT_EQ(out->GetNumberOfBlocks(), 2u);
  EXPECT_STREQ(out->GetMetaData(0u)->Get(vtkCompositeDataSet::NAME()), "left");
  auto* first = vtkDataSet::SafeDownCast(out->GetBlock(0));
  auto* inner = vtkMultiBlockDataSet::SafeDownCast(out->GetBlock(1));
  ASSERT_NE(first, nullptr);
  ASSERT_NE(inner, nullptr);
  auto* second = vtkDataSet::SafeDownCast(inner->GetBlock(0));
  ASSERT_NE(second, nullptr);
  for (vtkDataSet* ds : { first, static_cast<vtkDataSet*>(second) })
  {
    EXPECT_NE(ds->GetPointData()->GetArray("RateOfStrain"), nullptr);
    EXPECT_NE(ds->GetPointData()->GetArray("Mode"), nullptr);
    EXPECT_EQ(ds->GetNumberOfPoints(), 512);
  }
}

TEST(Composite, PartitionedDataSetCollectionKeepsStructure)
{
  vtkNew<vtkPartitionedDataSetCollection> input;
  vtkNew<vtkPartitionedDataSet> a, b;
  a->SetPartition(0, Block(0.0));
  a->SetPartition(1, Block(2.0));
  b->SetPartition(0, Block(-2.0));
  input->SetPartitionedDataSet(0, a);
  input->SetPartitionedDataSet(1, b);
  vtkNew<vtkRateOfStrainTensor> strain;
  vtkNew<vtkTensorInvariants> invariants;
  auto* out = vtkPartitionedDataSetCollection::SafeDownCast(RunPipeline(input, strain, invariants));
  ASSERT_NE(out, nullptr);
  ASSERT_EQ(out->GetNumberOfPartitionedDataSets(), 2u);
  EXPECT_EQ(out->GetNumberOfPartitions(0), 2u);
  EXPECT_EQ(out->GetNumberOfPartitions(1), 1u);
  for (unsigned int p = 0; p < 2; ++p)
  {
    auto* ds = vtkDataSet::SafeDownCast(out->GetPartition(0, p));
    ASSERT_NE(ds, nullptr);
    EXPECT_NE(ds->GetPointData()->GetArray("Eigenvalues"), nullptr);
  }
}
