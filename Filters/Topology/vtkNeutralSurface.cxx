#include "vtkNeutralSurface.h"

#include "tsNeutralSurface.h"
#include "tsSymmetricTensor.h"
#include "tsFilterSupport.h"
#include "tsTetrahedralMesh.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <vector>

vtkStandardNewMacro(vtkNeutralSurface);

namespace
{
using tensorscope::Matrix3;
using tensorscope::Vector3;
namespace ns = tensorscope::neutral;

/// What a block of consecutive surviving tetrahedra contributes.
struct Block
{
  std::vector<Vector3> Points;
  std::vector<Matrix3> Tensors;
  std::vector<Vector3> Gradients;
  std::vector<std::array<vtkIdType, 3>> Triangles; // ids into this block's points
};

/// Ids of the points of @p x merged where their coordinates are equal
/// (exactly: shared points are computed bit-identically); new ids in order of
/// first appearance, so the result does not depend on the thread count.
void MergeExact(const std::vector<Vector3>& x, std::vector<vtkIdType>& merged,
  std::vector<vtkIdType>& representative)
{
  // Sorted by value (coordinates, then index): contiguous keys sort fast.
  struct Key
  {
    double X, Y, Z;
    vtkIdType Id;
    bool operator<(const Key& o) const
    {
      return X != o.X ? X < o.X : Y != o.Y ? Y < o.Y : Z != o.Z ? Z < o.Z : Id < o.Id;
    }
  };
  const vtkIdType n = static_cast<vtkIdType>(x.size());
  std::vector<Key> keys(n);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      keys[i] = { x[i][0], x[i][1], x[i][2], i };
    }
  });
  vtkSMPTools::Sort(keys.begin(), keys.end());
  std::vector<vtkIdType> first(n);
  for (vtkIdType i = 0; i < n;)
  {
    vtkIdType j = i + 1;
    while (j < n && keys[j].X == keys[i].X && keys[j].Y == keys[i].Y && keys[j].Z == keys[i].Z)
    {
      ++j;
    }
    for (vtkIdType k = i; k < j; ++k)
    {
      first[keys[k].Id] = keys[i].Id; // the lowest index: ties sorted by index
    }
    i = j;
  }
  keys.clear();
  keys.shrink_to_fit();
  merged.assign(n, -1);
  representative.clear();
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (first[i] == i)
    {
      merged[i] = static_cast<vtkIdType>(representative.size());
      representative.push_back(i);
    }
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    merged[i] = merged[first[i]];
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkNeutralSurface::vtkNeutralSurface()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::TENSORS);
}

//------------------------------------------------------------------------------
void vtkNeutralSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SubdivisionLevel: " << this->SubdivisionLevel << "\n";
  os << indent << "RefinementTolerance: " << this->RefinementTolerance << "\n";
  os << indent << "MaximumRefinementDepth: " << this->MaximumRefinementDepth << "\n";
  os << indent << "ComputeNormals: " << (this->ComputeNormals ? "On" : "Off") << "\n";
  os << indent << "NeutralTolerance: " << this->NeutralTolerance << "\n";
  os << indent << "MinimumStrength: " << this->MinimumStrength << "\n";
}

//------------------------------------------------------------------------------
int vtkNeutralSurface::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkNeutralSurface::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Neutral surface: the input must be a vtkDataSet.");
    return 0;
  }
  const bool parallel = tensorscope::IsDistributed(outputVector);
  vtkDataArray* tensors = nullptr;
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  std::string name;
  // (selected first: it sets association)
  vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector, association);
  std::string problem = tensorscope::CheckTensorInput(this, selected, association, input, parallel,
    tensors, name, "the surface needs");
  if (!problem.empty())
  {
    vtkErrorMacro("Neutral surface: " << problem << ".");
    return 0;
  }
  // The largest deviator and the cell size of the whole data set (every
  // piece takes part in the reduction, empty ones too).
  double maxDeviator = 0.0, cellSize = 0.0;
  if (input->GetNumberOfPoints() == 0)
  {
    tensorscope::WholeDataScale(nullptr, parallel, maxDeviator, cellSize);
    return 1; // an empty piece of a distributed data set
  }

  tensorscope::TetrahedralMesh mesh;
  problem = tensorscope::BuildTetrahedralMesh(input, tensors, mesh);
  if (!problem.empty())
  {
    vtkErrorMacro("Neutral surface: " << problem << ".");
    return 0;
  }
  tensorscope::WholeDataScale(&mesh, parallel, maxDeviator, cellSize);
  this->UpdateProgress(0.05);
  const double strength = this->MinimumStrength * maxDeviator;
  const double strength2 = strength * strength;
  ns::Refinement refinement;
  refinement.Tolerance = this->RefinementTolerance * cellSize;
  refinement.MaximumDepth = this->MaximumRefinementDepth;

  // Point deviators and the neutral-everywhere check.
  const vtkIdType n = mesh.NumberOfPoints();
  // The mesh's deviators (xx, yy, zz, xy, xz, yz, as ns::Tensor6).
  auto dev = [&](vtkIdType i) { return Eigen::Map<const ns::Tensor6>(mesh.Deviators[i].data()); };
  vtkSMPThreadLocal<double> localMode(0.0);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    double& m = localMode.Local();
    for (vtkIdType i = begin; i < end; ++i)
    {
      m = std::max(m, std::abs(ns::ModeOfDeviator(dev(i))));
    }
  });
  double maxMode = 0.0;
  for (double m : localMode)
  {
    maxMode = std::max(maxMode, m);
  }
  if (maxMode <= this->NeutralTolerance)
  {
    vtkWarningMacro("Neutral surface: the tensor field " << name
                                                         << " is neutral everywhere (|mode| <= "
                                                         << this->NeutralTolerance
                                                         << "): a neutral volume, no surface.");
    return 1;
  }

  // Culling (thesis 6.2 applied to det(A)): chunks of fixed size, survivors
  // in ascending order whatever the thread count.
  const vtkIdType tets = mesh.NumberOfTets;
  const vtkIdType chunk = 1 << 16;
  const vtkIdType chunks = (tets + chunk - 1) / chunk;
  std::vector<std::vector<vtkIdType>> chunkSurvivors(chunks);
  for (vtkIdType c0 = 0; c0 < chunks; c0 += 16)
  {
    const vtkIdType c1 = std::min(chunks, c0 + 16);
    vtkSMPTools::For(c0, c1, 1, [&](vtkIdType begin, vtkIdType end) {
      ns::Tensor6 a[4];
      vtkIdType ids[4];
      for (vtkIdType c = begin; c < end; ++c)
      {
        auto& survivors = chunkSurvivors[c];
        const vtkIdType stop = std::min(tets, (c + 1) * chunk);
        for (vtkIdType t = c * chunk; t < stop; ++t)
        {
          if (mesh.Skipped(t))
          {
            continue;
          }
          mesh.Tet(t, ids);
          double strongest2 = 0.0;
          for (int v = 0; v < 4; ++v)
          {
            a[v] = dev(ids[v]);
            strongest2 = std::max(strongest2, tensorscope::degenerate::detail::FrobeniusSquared(a[v]));
          }
          if (strongest2 < strength2 || ns::CulledByBound(a) || ns::CulledByBernstein(a))
          {
            continue;
          }
          survivors.push_back(t);
        }
      }
    });
    this->UpdateProgress(0.05 + 0.45 * double(c1) / double(chunks));
    if (this->CheckAbort())
    {
      return 1;
    }
  }
  std::vector<vtkIdType> survivors;
  for (const auto& s : chunkSurvivors)
  {
    survivors.insert(survivors.end(), s.begin(), s.end());
  }
  chunkSurvivors.clear();
  vtkIdType skipped = 0;
  for (vtkIdType t = 0; t < tets; ++t)
  {
    skipped += mesh.Skipped(t) ? 1 : 0;
  }

  // Extraction in blocks of surviving tetrahedra.
  const int level = this->SubdivisionLevel;
  const vtkIdType blockSize = 256;
  const vtkIdType blocks = (static_cast<vtkIdType>(survivors.size()) + blockSize - 1) / blockSize;
  std::vector<Block> results(blocks);
  vtkSMPThreadLocal<ns::Workspace> workspaces;
  vtkSMPThreadLocal<ns::TetrahedronSurface> pieces;
  for (vtkIdType b0 = 0; b0 < blocks; b0 += 64)
  {
    const vtkIdType b1 = std::min(blocks, b0 + 64);
    vtkSMPTools::For(b0, b1, 1, [&](vtkIdType begin, vtkIdType end) {
      ns::Workspace& ws = workspaces.Local();
      ns::TetrahedronSurface& piece = pieces.Local();
      Vector3 p[4];
      Matrix3 t[4];
      vtkIdType ids[4];
      for (vtkIdType b = begin; b < end; ++b)
      {
        Block& block = results[b];
        const vtkIdType stop =
          std::min(static_cast<vtkIdType>(survivors.size()), (b + 1) * blockSize);
        for (vtkIdType s = b * blockSize; s < stop; ++s)
        {
          mesh.Tet(survivors[s], ids);
          for (int v = 0; v < 4; ++v)
          {
            p[v] = mesh.Point(ids[v]);
            t[v] = mesh.Tensor(ids[v]);
          }
          ns::ExtractInTetrahedron(p, t, level, piece, ws, refinement);
          const vtkIdType offset = static_cast<vtkIdType>(block.Points.size());
          block.Points.insert(block.Points.end(), piece.Points.begin(), piece.Points.end());
          block.Tensors.insert(block.Tensors.end(), piece.Tensors.begin(), piece.Tensors.end());
          block.Gradients.insert(
            block.Gradients.end(), piece.Gradients.begin(), piece.Gradients.end());
          for (const auto& tri : piece.Triangles)
          {
            block.Triangles.push_back({ offset + tri[0], offset + tri[1], offset + tri[2] });
          }
        }
      }
    });
    this->UpdateProgress(0.5 + 0.35 * double(b1) / double(blocks));
    if (this->CheckAbort())
    {
      return 1;
    }
  }

  // Concatenate in block order and merge the shared points exactly.
  std::vector<Vector3> rawPoints;
  std::vector<vtkIdType> blockFirst(blocks + 1, 0);
  for (vtkIdType b = 0; b < blocks; ++b)
  {
    blockFirst[b + 1] = blockFirst[b] + static_cast<vtkIdType>(results[b].Points.size());
  }
  rawPoints.reserve(blockFirst.back());
  for (const Block& block : results)
  {
    rawPoints.insert(rawPoints.end(), block.Points.begin(), block.Points.end());
  }
  std::vector<vtkIdType> merged, representative;
  MergeExact(rawPoints, merged, representative);
  const vtkIdType pointCount = static_cast<vtkIdType>(representative.size());

  std::vector<std::array<vtkIdType, 3>> triangles;
  for (vtkIdType b = 0; b < blocks; ++b)
  {
    for (const auto& tri : results[b].Triangles)
    {
      const std::array<vtkIdType, 3> m = { merged[blockFirst[b] + tri[0]],
        merged[blockFirst[b] + tri[1]], merged[blockFirst[b] + tri[2]] };
      if (m[0] != m[1] && m[1] != m[2] && m[0] != m[2])
      {
        triangles.push_back(m);
      }
    }
  }
  auto rawTensor = [&](vtkIdType raw) -> const Matrix3& {
    const vtkIdType b = std::upper_bound(blockFirst.begin(), blockFirst.end(), raw) - blockFirst.begin() - 1;
    return results[b].Tensors[raw - blockFirst[b]];
  };
  auto rawGradient = [&](vtkIdType raw) -> const Vector3& {
    const vtkIdType b = std::upper_bound(blockFirst.begin(), blockFirst.end(), raw) - blockFirst.begin() - 1;
    return results[b].Gradients[raw - blockFirst[b]];
  };

  // Output.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(pointCount);
  auto makeArray = [&](const char* arrayName, int components) {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(arrayName);
    a->SetNumberOfComponents(components);
    a->SetNumberOfTuples(pointCount);
    return a;
  };
  auto tensorOut = makeArray("Tensor", 9);
  auto traceOut = makeArray("Trace", 1);
  auto magnitudeOut = makeArray("Magnitude", 1);
  auto determinantOut = makeArray("Determinant", 1);
  auto modeOut = makeArray("Mode", 1);
  auto deviatorOut = makeArray("DeviatorMagnitude", 1);
  auto directionOut = makeArray("LinearDirection", 3);
  vtkSMPTools::For(0, pointCount, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      const vtkIdType r = representative[i];
      points->SetPoint(i, rawPoints[r].data());
      const Matrix3& t = rawTensor(r);
      double t9[9];
      tensorscope::TensorTo9(t, t9);
      tensorOut->SetTypedTuple(i, t9);
      traceOut->SetValue(i, t.trace());
      magnitudeOut->SetValue(i, t.norm());
      determinantOut->SetValue(i, t.determinant());
      const ns::Tensor6 a = tensorscope::degenerate::detail::DeviatorComponents(t);
      modeOut->SetValue(i, ns::ModeOfDeviator(a));
      deviatorOut->SetValue(i, std::sqrt(tensorscope::degenerate::detail::FrobeniusSquared(a)));
      Vector3 g = rawGradient(r);
      const double gn = g.norm();
      if (gn > 0.0)
      {
        g /= gn;
      }
      directionOut->SetTypedTuple(i, g.data());
    }
  });
  vtkNew<vtkCellArray> polys;
  {
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    const vtkIdType nt = static_cast<vtkIdType>(triangles.size());
    offsets->SetNumberOfValues(nt + 1);
    connectivity->SetNumberOfValues(3 * nt);
    for (vtkIdType k = 0; k < nt; ++k)
    {
      offsets->SetValue(k, 3 * k);
      for (int j = 0; j < 3; ++j)
      {
        connectivity->SetValue(3 * k + j, triangles[k][j]);
      }
    }
    offsets->SetValue(nt, 3 * nt);
    polys->SetData(offsets, connectivity);
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(tensorOut);
  pd->AddArray(magnitudeOut);
  pd->AddArray(determinantOut);
  pd->AddArray(modeOut);
  pd->AddArray(deviatorOut);
  pd->AddArray(directionOut);
  pd->SetScalars(traceOut);
  pd->SetTensors(tensorOut);
  if (this->ComputeNormals)
  {
    // Area-weighted (the cross product's length is twice the area).
    std::vector<Vector3> normal(pointCount, Vector3::Zero());
    for (const auto& tri : triangles)
    {
      const Vector3& a = rawPoints[representative[tri[0]]];
      const Vector3& b = rawPoints[representative[tri[1]]];
      const Vector3& c = rawPoints[representative[tri[2]]];
      const Vector3 nrm = (b - a).cross(c - a);
      for (int j = 0; j < 3; ++j)
      {
        normal[tri[j]] += nrm;
      }
    }
    auto normals = makeArray("Normals", 3);
    for (vtkIdType i = 0; i < pointCount; ++i)
    {
      // Where slivers (a crossing a hair off a lattice point, see
      // tsNeutralSurface.h EdgeRoot) dominate the average, the exact
      // direction of the cubic's gradient is used instead.
      const Vector3 exact(Eigen::Map<const Vector3>(directionOut->GetPointer(3 * i)));
      Vector3 v = normal[i];
      const double len = v.norm();
      v = len > 0.0 ? Vector3(v / len) : exact;
      if (v.dot(exact) < 0.5 && exact.squaredNorm() > 0.0)
      {
        v = exact;
      }
      normals->SetTypedTuple(i, v.data());
    }
    pd->SetNormals(normals);
  }
  auto addCount = [&](const char* arrayName, double value) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(arrayName);
    a->InsertNextValue(value);
    output->GetFieldData()->AddArray(a);
  };
  addCount("Tetrahedra", double(tets - skipped));
  addCount("CulledTetrahedra", double(tets - skipped - static_cast<vtkIdType>(survivors.size())));
  this->UpdateProgress(1.0);
  return 1;
}
