#include "vtkNeutralSurface.h"

#include "tsNeutralSurface.h"
#include "tsSymmetricTensor.h"
#include "tsFilterSupport.h"
#include "tsLargeArrays.h"
#include "tsNoiseEstimate.h"
#include "tsTetrahedralMesh.h"

#include "vtkCellArray.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <numeric>
#include <type_traits>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkNeutralSurface);

namespace
{
using tensorscope::Matrix3;
using tensorscope::Vector3;
namespace ns = tensorscope::neutral;

/// What a block of at most 256 consecutive surviving tetrahedra contributes:
/// only what merging needs (positions, and for each point which of the
/// block's tetrahedra made it); the point data is computed afterwards for
/// the merged points alone. The arrays live in the extracting thread's
/// arena (tensorscope::LargeArena): thousands of small heap blocks would
/// each be fresh 4 KiB pages.
struct Block
{
  const Vector3* Points = nullptr;
  const std::uint8_t* Tet = nullptr; // index of the point's tetrahedron in the block
  const std::array<std::int32_t, 3>* Triangles = nullptr; // ids into this block's points
  vtkIdType NumberOfPoints = 0, NumberOfTriangles = 0;
  vtkIdType Kept = 0; // triangles left after merging
  int Mismatches = 0; // face chains that could not be walked (ns::Workspace)
};
constexpr vtkIdType BlockSize = 256;

/// Faces and edges of the mesh by their sorted point ids (adaptive levels).
using FaceKey = std::array<vtkIdType, 3>;
using EdgeKey = std::array<vtkIdType, 2>;
struct KeyHash
{
  template <std::size_t N>
  std::size_t operator()(const std::array<vtkIdType, N>& k) const
  {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (vtkIdType v : k)
    {
      h = (h ^ static_cast<std::uint64_t>(v)) * 0xBF58476D1CE4E5B9ull;
      h ^= h >> 31;
    }
    return static_cast<std::size_t>(h);
  }
};
EdgeKey SortedEdge(vtkIdType a, vtkIdType b)
{
  return { std::min(a, b), std::max(a, b) };
}
/// Face k of a tetrahedron (points @p ids): the one opposite vertex k.
FaceKey FaceOf(const vtkIdType ids[4], int k)
{
  FaceKey f = { ids[(k + 1) % 4], ids[(k + 2) % 4], ids[(k + 3) % 4] };
  std::sort(f.begin(), f.end());
  return f;
}

/// Ids of the points of @p blocks (numbered consecutively in block order,
/// @p first[b] the first of block b) merged where their coordinates are equal
/// (exactly: shared points are computed bit-identically): @p merged[raw] the
/// new id, new ids in order of first appearance, so the result does not depend
/// on the thread count; @p representative[new] the first raw point of each.
///
/// Every step is parallel (vtkSMPTools' sort is serial with the STDThread
/// backend): the points are scattered, in raw order, into buckets by a hash
/// of their coordinates, so that equal points share a bucket; each bucket is
/// sorted on its own; then the representatives are numbered by a prefix sum.
void MergeExact(const std::vector<Block>& blocks, const std::vector<vtkIdType>& first,
  tensorscope::LargeVector<vtkIdType>& merged, tensorscope::LargeVector<vtkIdType>& representative)
{
  struct Key
  {
    double X, Y, Z;
    vtkIdType Id;
    bool operator<(const Key& o) const
    {
      return X != o.X ? X < o.X : Y != o.Y ? Y < o.Y : Z != o.Z ? Z < o.Z : Id < o.Id;
    }
    bool SamePoint(const Key& o) const { return X == o.X && Y == o.Y && Z == o.Z; }
  };
  const vtkIdType n = first.back();
  const vtkIdType blockCount = static_cast<vtkIdType>(blocks.size());
  merged.resize(n);
  representative.clear();
  if (n == 0)
  {
    return;
  }
  // About 2048 points a bucket, at most 4096 buckets; the raw points in 64
  // parts of consecutive blocks.
  int bucketBits = 0;
  while (bucketBits < 12 && (vtkIdType(2048) << bucketBits) < n)
  {
    ++bucketBits;
  }
  const std::size_t buckets = std::size_t(1) << bucketBits;
  const vtkIdType parts = std::min<vtkIdType>(64, blockCount);
  std::vector<vtkIdType> partBlock(parts + 1);
  for (vtkIdType p = 0; p <= parts; ++p)
  {
    partBlock[p] = p * blockCount / parts;
  }
  auto bucketOf = [&](const Vector3& x) -> std::size_t {
    if (bucketBits == 0)
    {
      return 0;
    }
    std::uint64_t h = 0;
    for (int k = 0; k < 3; ++k)
    {
      const double v = x[k] + 0.0; // -0 and +0 are one coordinate
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      h = (h ^ bits) * 0x9E3779B97F4A7C15ull;
      h ^= h >> 29;
    }
    return static_cast<std::size_t>(h >> (64 - bucketBits));
  };
  // Counts per part and bucket, then each (bucket, part) range's start.
  std::vector<vtkIdType> start(parts * buckets, 0);
  vtkSMPTools::For(0, parts, 1, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType p = begin; p < end; ++p)
    {
      vtkIdType* count = start.data() + p * buckets;
      for (vtkIdType b = partBlock[p]; b < partBlock[p + 1]; ++b)
      {
        for (vtkIdType i = 0; i < blocks[b].NumberOfPoints; ++i)
        {
          ++count[bucketOf(blocks[b].Points[i])];
        }
      }
    }
  });
  std::vector<vtkIdType> bucketFirst(buckets + 1, 0);
  {
    vtkIdType sum = 0;
    for (std::size_t k = 0; k < buckets; ++k)
    {
      bucketFirst[k] = sum;
      for (vtkIdType p = 0; p < parts; ++p)
      {
        const vtkIdType c = start[p * buckets + k];
        start[p * buckets + k] = sum;
        sum += c;
      }
    }
    bucketFirst[buckets] = sum;
  }
  // The scatter stores where each point is (8 bytes), not its key: the
  // keys of one bucket are gathered into a reused per-thread buffer, so the
  // merge's only large temporary is this array (uninitialised: every entry
  // is written).
  struct Where
  {
    std::int32_t Block;
    std::uint32_t Local;
  };
  std::unique_ptr<Where, decltype(&std::free)> whereBuffer(
    static_cast<Where*>(tensorscope::AllocateLarge(sizeof(Where) * static_cast<std::size_t>(n))),
    &std::free);
  if (!whereBuffer)
  {
    throw std::bad_alloc();
  }
  Where* where = whereBuffer.get();
  vtkSMPTools::For(0, parts, 1, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType p = begin; p < end; ++p)
    {
      vtkIdType* next = start.data() + p * buckets;
      for (vtkIdType b = partBlock[p]; b < partBlock[p + 1]; ++b)
      {
        for (vtkIdType i = 0; i < blocks[b].NumberOfPoints; ++i)
        {
          where[next[bucketOf(blocks[b].Points[i])]++] = { static_cast<std::int32_t>(b),
            static_cast<std::uint32_t>(i) };
        }
      }
    }
  });
  // merged[raw] = the lowest raw index with the same coordinates (ties are
  // sorted by index).
  vtkSMPThreadLocal<std::vector<Key>> scratch;
  vtkSMPTools::For(0, static_cast<vtkIdType>(buckets), 1, [&](vtkIdType begin, vtkIdType end) {
    std::vector<Key>& keys = scratch.Local();
    for (vtkIdType k = begin; k < end; ++k)
    {
      keys.clear();
      for (vtkIdType e = bucketFirst[k]; e < bucketFirst[k + 1]; ++e)
      {
        const Vector3& x = blocks[where[e].Block].Points[where[e].Local];
        keys.push_back({ x[0], x[1], x[2], first[where[e].Block] + where[e].Local });
      }
      Key* lo = keys.data();
      Key* hi = lo + keys.size();
      std::sort(lo, hi);
      for (Key* i = lo; i < hi;)
      {
        Key* j = i + 1;
        while (j < hi && j->SamePoint(*i))
        {
          ++j;
        }
        for (Key* m = i; m < j; ++m)
        {
          merged[m->Id] = i->Id;
        }
        i = j;
      }
    }
  });
  whereBuffer.reset();
  // New ids in ascending raw order: count the representatives of each part,
  // number them, then point every other raw point at its representative's
  // new id (encoded negative in between, so the two passes do not race).
  std::vector<vtkIdType> partRepresentatives(parts + 1, 0);
  vtkSMPTools::For(0, parts, 1, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType p = begin; p < end; ++p)
    {
      vtkIdType c = 0;
      for (vtkIdType i = first[partBlock[p]]; i < first[partBlock[p + 1]]; ++i)
      {
        c += merged[i] == i ? 1 : 0;
      }
      partRepresentatives[p + 1] = c;
    }
  });
  for (vtkIdType p = 0; p < parts; ++p)
  {
    partRepresentatives[p + 1] += partRepresentatives[p];
  }
  representative.resize(partRepresentatives[parts]);
  vtkSMPTools::For(0, parts, 1, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType p = begin; p < end; ++p)
    {
      vtkIdType id = partRepresentatives[p];
      for (vtkIdType i = first[partBlock[p]]; i < first[partBlock[p + 1]]; ++i)
      {
        if (merged[i] == i)
        {
          representative[id] = i;
          merged[i] = id++;
        }
        else
        {
          merged[i] = -merged[i] - 1;
        }
      }
    }
  });
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      if (merged[i] < 0)
      {
        merged[i] = merged[-merged[i] - 1];
      }
    }
  });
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
  os << indent << "MaximumSubdivisionLevel: " << this->MaximumSubdivisionLevel << "\n";
  os << indent << "RefinementTolerance: " << this->RefinementTolerance << "\n";
  os << indent << "MaximumRefinementDepth: " << this->MaximumRefinementDepth << "\n";
  os << indent << "ComputeNormals: " << (this->ComputeNormals ? "On" : "Off") << "\n";
  os << indent << "NeutralTolerance: " << this->NeutralTolerance << "\n";
  os << indent << "MinimumStrength: " << this->MinimumStrength << "\n";
  os << indent << "NoiseFloor: " << this->NoiseFloor << "\n";
  os << indent << "MinimumSignalToNoise: " << this->MinimumSignalToNoise << "\n";
  os << indent << "MaximumTrianglesPerTetrahedron: " << this->MaximumTrianglesPerTetrahedron
     << "\n";
}

//------------------------------------------------------------------------------
int vtkNeutralSurface::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Two ghost layers when the subdivision is adaptive: a distributed piece
  // then knows the levels of the tetrahedra beyond its boundary faces and
  // edges, and of their neighbours (which may keep them at the base level),
  // and meets the neighbouring piece's surface as one process does. Two too
  // when the noise floor is estimated: the estimate's stencils (fourth
  // differences, two-ring fits) reach two points beyond a piece's own.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int ghosts =
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
  const bool adaptive = this->MaximumSubdivisionLevel > this->SubdivisionLevel;
  const bool estimated = this->NoiseFloor < 0.0;
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(),
    ghosts + (adaptive || estimated ? 2 : 0));
  return 1;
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
  // Distributed when the pipeline asks for one of several pieces (a serial
  // pipeline inside an MPI program must not enter collectives). Every piece,
  // an empty one too, then reaches every collective below in the same order:
  // the scale, the noise floor, the neutral check, each extraction round's
  // triangle count and the final counts.
  const bool parallel = tensorscope::IsDistributed(outputVector);
  vtkMultiProcessController* controller =
    parallel ? vtkMultiProcessController::GetGlobalController() : nullptr;
  const bool reporter = !controller || controller->GetLocalProcessId() == 0;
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
  const bool emptyPiece = input->GetNumberOfPoints() == 0; // (of a distributed data set)
  tensorscope::TetrahedralMesh mesh; // (no points, no tetrahedra on an empty piece)
  if (!emptyPiece)
  {
    problem = tensorscope::BuildTetrahedralMesh(input, tensors, mesh, /*storeDeviators=*/false);
    if (!problem.empty())
    {
      vtkErrorMacro("Neutral surface: " << problem << ".");
      return 0;
    }
  }
  // The largest deviator and the cell size of the whole data set, and the
  // noise floor (collective).
  double maxDeviator = 0.0, cellSize = 0.0;
  tensorscope::WholeDataScale(emptyPiece ? nullptr : &mesh, parallel, maxDeviator, cellSize);
  int noiseSource = 0;
  const double noiseFloor = tensorscope::ResolveNoiseFloor(this->NoiseFloor,
    emptyPiece ? nullptr : input, emptyPiece ? nullptr : tensors, controller, noiseSource);
  this->UpdateProgress(0.05);
  // Tetrahedra with a vertex whose deviator is below the noise threshold are
  // noise (as for vtkDegenerateCurves: a tetrahedron of pure noise keeps all
  // four vertices above three noise floors with a probability of about
  // 1e-12, against 0.4% for one vertex); those whose vertices are all below
  // the search threshold (the larger of it and the MinimumStrength fraction
  // of the largest deviator) too weak to matter.
  const double noiseThreshold = this->MinimumSignalToNoise * noiseFloor;
  const double searchThreshold = std::max(this->MinimumStrength * maxDeviator, noiseThreshold);
  const double noise2 = noiseThreshold * noiseThreshold;
  const double strength2 = searchThreshold * searchThreshold;
  ns::Refinement refinement;
  refinement.Tolerance = this->RefinementTolerance * cellSize;
  refinement.MaximumDepth = this->MaximumRefinementDepth;
  refinement.NoiseFloor = noiseFloor;

  // Point deviators and the neutral-everywhere check.
  const vtkIdType n = mesh.NumberOfPoints();
  // The mesh's deviators (xx, yy, zz, xy, xz, yz, as ns::Tensor6).
  auto dev = [&](vtkIdType i) {
    return ns::Tensor6(Eigen::Map<const ns::Tensor6>(mesh.DeviatorAt(i).data()));
  };
  // The vertex deviators of tetrahedron t.
  auto deviators = [&](vtkIdType t, ns::Tensor6 a[4]) {
    vtkIdType ids[4];
    mesh.Tet(t, ids);
    for (int v = 0; v < 4; ++v)
    {
      a[v] = dev(ids[v]);
    }
  };
  // Only whether some |mode| exceeds the tolerance matters: a field that is
  // not neutral everywhere usually shows it at its first points, so the
  // scan stops at the first that does (missing points have mode 0). The
  // whole data set decides, so that every piece goes on or none.
  double maxMode = 0.0;
  for (vtkIdType i = 0; i < n && maxMode <= this->NeutralTolerance; ++i)
  {
    maxMode = std::max(maxMode, std::abs(ns::ModeOfDeviator(dev(i))));
  }
  if (controller)
  {
    double global = maxMode;
    controller->AllReduce(&maxMode, &global, 1, vtkCommunicator::MAX_OP);
    maxMode = global;
  }
  if (maxMode <= this->NeutralTolerance)
  {
    if (reporter)
    {
      vtkWarningMacro("Neutral surface: the tensor field "
        << name << " is neutral everywhere (|mode| <= " << this->NeutralTolerance
        << "): a neutral volume, no surface.");
    }
    return 1;
  }

  // Culling (thesis 6.2 applied to det(A)): chunks of fixed size, survivors
  // in ascending order whatever the thread count. Tetrahedra with a missing
  // vertex, and those with a vertex below the noise threshold, are counted
  // apart.
  const vtkIdType tets = mesh.NumberOfTets;
  // The largest and the smallest squared Frobenius norm of the vertex deviators.
  auto strongest = [](const ns::Tensor6 a[4]) {
    double s = 0.0;
    for (int v = 0; v < 4; ++v)
    {
      s = std::max(s, tensorscope::degenerate::detail::FrobeniusSquared(a[v]));
    }
    return s;
  };
  auto noisy = [&](const ns::Tensor6 a[4]) {
    bool below = false;
    for (int v = 0; v < 4; ++v)
    {
      below = below || tensorscope::degenerate::detail::FrobeniusSquared(a[v]) < noise2;
    }
    return below;
  };
  // Too weak at every vertex, or the Weyl bound holds: no neutral point.
  auto weakOrBounded = [&](ns::Tensor6 a[4]) {
    return strongest(a) < strength2 || ns::CulledByBound(a);
  };
  auto keep = [&](ns::Tensor6 a[4]) {
    return !(noisy(a) || weakOrBounded(a) || ns::CulledByBernstein(a));
  };
  // Explicit tetrahedra in chunks of 2^16; structured meshes (no stored
  // deviators) voxel by voxel, in chunks of 2^14 voxels: the 8 corner
  // deviators are computed once for the voxel's 6 Kuhn tetrahedra (the
  // path 0 -> e_p0 -> e_p0 + e_p1 -> (1,1,1), as TetrahedralMesh::Tet), and
  // the 4 shared with the previous voxel of the row are reused.
  const bool voxels = mesh.Structured && mesh.Deviators.empty();
  const vtkIdType chunk = voxels ? (1 << 14) : (1 << 16);
  const vtkIdType units = voxels ? tets / 6 : tets;
  const vtkIdType chunks = (units + chunk - 1) / chunk;
  std::vector<std::vector<vtkIdType>> chunkSurvivors(chunks);
  std::vector<vtkIdType> chunkMissing(chunks, 0), chunkNoise(chunks, 0);
  // One tetrahedron of chunk c from its stored or interpolated deviators:
  // missing, below the noise, or kept.
  auto classify = [&](vtkIdType c, vtkIdType t, ns::Tensor6 a[4]) {
    if (mesh.TetMissing(t))
    {
      ++chunkMissing[c];
      return;
    }
    deviators(t, a);
    if (noisy(a))
    {
      ++chunkNoise[c];
    }
    else if (keep(a))
    {
      chunkSurvivors[c].push_back(t);
    }
  };
  auto cullTets = [&](vtkIdType c) {
    ns::Tensor6 a[4];
    const vtkIdType stop = std::min(tets, (c + 1) * chunk);
    for (vtkIdType t = c * chunk; t < stop; ++t)
    {
      if (!mesh.Skipped(t))
      {
        classify(c, t, a);
      }
    }
  };
  auto cullVoxels = [&](vtkIdType c, auto&& deviatorOf) {
    static const int permutations[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 },
      { 2, 0, 1 }, { 2, 1, 0 } };
    auto& found = chunkSurvivors[c];
    const vtkIdType cx = mesh.Dims[0] - 1;
    const vtkIdType stop = std::min(units, (c + 1) * chunk);
    ns::Tensor6 corner[8], a[4];
    double norm2[8];
    ns::CornerBernstein bb;
    vtkIdType previous = -2;
    for (vtkIdType v = c * chunk; v < stop; ++v)
    {
      if (!mesh.SkipCell.empty() && mesh.SkipCell[v])
      {
        continue;
      }
      const vtkIdType base = mesh.VoxelOrigin(v);
      // A voxel with a missing corner: tetrahedron by tetrahedron.
      bool missingCorner = false;
      for (int k = 0; k < 8 && !mesh.Missing.empty(); ++k)
      {
        missingCorner = missingCorner || mesh.Missing[base + mesh.CornerOffset(k)];
      }
      if (missingCorner)
      {
        for (vtkIdType t = 6 * v; t < 6 * v + 6; ++t)
        {
          classify(c, t, a);
        }
        previous = -2;
        continue;
      }
      const bool next = previous == v - 1 && v % cx != 0; // the same row, one step on
      for (int k = 0; k < 8; ++k)
      {
        corner[k] = (next && !(k & 1)) ? corner[k | 1] : deviatorOf(base + mesh.CornerOffset(k));
      }
      previous = v;
      // The noise tetrahedra (a vertex below the noise threshold), then whole
      // voxels: too weak at every corner, or the bound holds over the convex
      // hull of the 8 corner deviators.
      double strongest2 = 0.0;
      for (int k = 0; k < 8; ++k)
      {
        norm2[k] = tensorscope::degenerate::detail::FrobeniusSquared(corner[k]);
        strongest2 = std::max(strongest2, norm2[k]);
      }
      int ids[6][4];
      bool noise[6];
      for (int k = 0; k < 6; ++k)
      {
        const int* p = permutations[k];
        // (ascending corner indices, as CornerBernstein needs)
        ids[k][0] = 0;
        ids[k][1] = 1 << p[0];
        ids[k][2] = (1 << p[0]) | (1 << p[1]);
        ids[k][3] = 7;
        noise[k] = std::min(std::min(norm2[ids[k][0]], norm2[ids[k][1]]),
                     std::min(norm2[ids[k][2]], norm2[ids[k][3]])) < noise2;
        chunkNoise[c] += noise[k] ? 1 : 0;
      }
      if (strongest2 < strength2 || ns::CulledByBound(corner, 8))
      {
        continue;
      }
      bb.Reset(corner, 8);
      for (int k = 0; k < 6; ++k)
      {
        if (noise[k])
        {
          continue;
        }
        for (int w = 0; w < 4; ++w)
        {
          a[w] = corner[ids[k][w]];
        }
        // (the Bernstein test with the voxel's shared polar forms)
        if (!(weakOrBounded(a) || bb.Culled(ids[k])))
        {
          found.push_back(6 * v + k);
        }
      }
    }
  };
  // (the deviators exactly as TetrahedralMesh::DeviatorAt computes them)
  auto cullChunk = [&](vtkIdType c) {
    if (!voxels)
    {
      cullTets(c);
      return;
    }
    const int nc = mesh.TensorArray->GetNumberOfComponents();
    if (auto* d = vtkDoubleArray::FastDownCast(mesh.TensorArray))
    {
      const double* values = d->GetPointer(0);
      cullVoxels(c, [&](vtkIdType id) {
        return ns::Tensor6(Eigen::Map<const ns::Tensor6>(
          tensorscope::TetrahedralMesh::DeviatorOfComponents(values + nc * id, nc).data()));
      });
    }
    else
    {
      cullVoxels(c, dev);
    }
  };
  for (vtkIdType c0 = 0; c0 < chunks; c0 += 16)
  {
    const vtkIdType c1 = std::min(chunks, c0 + 16);
    vtkSMPTools::For(c0, c1, 1, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType c = begin; c < end; ++c)
      {
        cullChunk(c);
      }
    });
    this->UpdateProgress(0.05 + 0.4 * double(c1) / double(chunks));
    if (this->CheckAbort())
    {
      return 1;
    }
  }
  std::vector<vtkIdType> survivors;
  vtkIdType missingTets = 0, noiseTets = 0;
  for (vtkIdType c = 0; c < chunks; ++c)
  {
    survivors.insert(survivors.end(), chunkSurvivors[c].begin(), chunkSurvivors[c].end());
    missingTets += chunkMissing[c];
    noiseTets += chunkNoise[c];
  }
  chunkSurvivors.clear();
  vtkIdType skipped = 0;
  for (vtkIdType t = 0; t < tets; ++t)
  {
    skipped += mesh.Skipped(t) ? 1 : 0;
  }

  // Adaptive A-patch subdivision (thesis 6.1.1): each surviving tetrahedron
  // gets the smallest level at which every sub-tetrahedron is empty, a
  // single sheet or, with a noise floor, noise-limited (its coefficients
  // within the noise: ns::SheetLevel; it stays at its base level,
  // uncertified, when no level up to the maximum achieves that). A coarser
  // tetrahedron follows a finer neighbour's curve on their shared face,
  // which takes a certified coarser side: so a finer tetrahedron sharing a
  // face with an uncertified or noise-limited one takes its level too, and
  // is then counted like it (repeated through the finer ones). Then a face
  // or an edge gets the largest level of the tetrahedra around it. Ghost
  // tetrahedra (another piece extracts them) take part, for distributed
  // pieces. The base level is SubdivisionLevel, one more for the tetrahedra
  // whose refinement could not follow the surface within a face (found by
  // the extraction below).
  const int level = this->SubdivisionLevel;
  const int requestedMaxLevel = std::max(level, this->MaximumSubdivisionLevel);
  int maxLevel = requestedMaxLevel; // (lowered by the triangle budget)
  const vtkIdType owned = static_cast<vtkIdType>(survivors.size());
  std::vector<vtkIdType> all(survivors.begin(), survivors.end()); // then the ghosts
  if (requestedMaxLevel > level && skipped > 0)
  {
    ns::Tensor6 a[4];
    for (vtkIdType t = 0; t < tets; ++t)
    {
      if (mesh.Skipped(t) && !mesh.TetMissing(t))
      {
        deviators(t, a);
        if (keep(a))
        {
          all.push_back(t);
        }
      }
    }
  }
  const vtkIdType allCount = static_cast<vtkIdType>(all.size());
  // (the survivors first: levels[s] is survivor s's)
  std::vector<std::int8_t> levels(allCount, static_cast<std::int8_t>(level));
  std::vector<std::int8_t> sheetLevel(allCount); // SheetLevel's answer
  // What SheetLevel left: 0 certified, 1 uncertified, 2 noise-limited; and
  // after the revert cascade (the kinds the counts and the budget use).
  std::vector<char> sheetUnsure(allCount, 0), unsure(allCount, 0);
  std::vector<char> raised(allCount, 0); // levels added to the base (see below)
  vtkIdType uncertified = 0, noiseLimited = 0, adaptive = 0, raisedCount = 0;
  std::unordered_map<FaceKey, std::int8_t, KeyHash> faceLevel;
  std::unordered_map<EdgeKey, std::int8_t, KeyHash> edgeLevel;
  std::vector<char> touched; // per point: a vertex of a finer tetrahedron
  auto sheetLevels = [&](const std::vector<char>* only) {
    vtkSMPTools::For(0, allCount, [&](vtkIdType begin, vtkIdType end) {
      ns::Tensor6 a[4];
      for (vtkIdType s = begin; s < end; ++s)
      {
        if (only && !(*only)[s])
        {
          continue;
        }
        deviators(all[s], a);
        int unknown = 0, limited = 0;
        sheetLevel[s] = static_cast<std::int8_t>(
          ns::SheetLevel(a, level + raised[s], maxLevel, &unknown, noiseFloor, &limited));
        sheetUnsure[s] = unknown > 0 ? 1 : limited > 0 ? 2 : 0;
      }
    });
  };
  auto facesOf = [&](vtkIdType s, FaceKey f[4]) {
    vtkIdType ids[4];
    mesh.Tet(all[s], ids);
    for (int k = 0; k < 4; ++k)
    {
      f[k] = FaceOf(ids, k);
    }
  };
  // From SheetLevel's answers: the revert cascade, the counts, the levels of
  // the faces and edges.
  auto assignLevels = [&]() {
    levels = sheetLevel;
    unsure = sheetUnsure;
    // The finer tetrahedra by face; those beside an uncertified one revert.
    std::unordered_multimap<FaceKey, vtkIdType, KeyHash> finerByFace;
    FaceKey f[4];
    for (vtkIdType s = 0; s < allCount; ++s)
    {
      if (levels[s] > level)
      {
        facesOf(s, f);
        for (const FaceKey& k : f)
        {
          finerByFace.emplace(k, s);
        }
      }
    }
    // (only uncertified tetrahedra with a vertex of a finer one can share a
    // face with it)
    std::vector<vtkIdType> queue;
    if (!finerByFace.empty())
    {
      std::vector<char> finerVertex(mesh.NumberOfPoints(), 0);
      for (const auto& entry : finerByFace)
      {
        for (const vtkIdType id : entry.first)
        {
          finerVertex[id] = 1;
        }
      }
      for (vtkIdType s = 0; s < allCount; ++s)
      {
        if (unsure[s])
        {
          vtkIdType ids[4];
          mesh.Tet(all[s], ids);
          if (finerVertex[ids[0]] || finerVertex[ids[1]] || finerVertex[ids[2]] || finerVertex[ids[3]])
          {
            queue.push_back(s);
          }
        }
      }
    }
    while (!queue.empty())
    {
      const vtkIdType s = queue.back();
      queue.pop_back();
      facesOf(s, f);
      for (const FaceKey& k : f)
      {
        for (auto range = finerByFace.equal_range(k); range.first != range.second; ++range.first)
        {
          const vtkIdType o = range.first->second;
          if (levels[o] > levels[s])
          {
            levels[o] = levels[s];
            unsure[o] = unsure[s];
            queue.push_back(o);
          }
        }
      }
    }
    adaptive = uncertified = noiseLimited = raisedCount = 0;
    for (vtkIdType s = 0; s < owned; ++s)
    {
      adaptive += levels[s] > level ? 1 : 0;
      uncertified += unsure[s] == 1 ? 1 : 0;
      noiseLimited += unsure[s] == 2 ? 1 : 0;
      raisedCount += raised[s] > 0 && levels[s] > level ? 1 : 0; // (kept raised)
    }
    faceLevel.clear();
    edgeLevel.clear();
    touched.clear();
    for (vtkIdType s = 0; s < allCount; ++s)
    {
      if (levels[s] <= level)
      {
        continue;
      }
      vtkIdType ids[4];
      mesh.Tet(all[s], ids);
      if (touched.empty())
      {
        touched.assign(mesh.NumberOfPoints(), 0);
      }
      for (int i = 0; i < 4; ++i)
      {
        touched[ids[i]] = 1;
        for (int j = i + 1; j < 4; ++j)
        {
          auto& e = edgeLevel[SortedEdge(ids[i], ids[j])];
          e = std::max(e, levels[s]);
        }
        auto& fl = faceLevel[FaceOf(ids, i)];
        fl = std::max(fl, levels[s]);
      }
    }
  };

  // The levels of a tetrahedron's faces and edges (nullptr: all its own).
  auto boundaryOf = [&](vtkIdType survivor, const vtkIdType ids[4], ns::BoundaryLevels& b) {
    const int own = levels[survivor];
    if (touched.empty() ||
      !(touched[ids[0]] || touched[ids[1]] || touched[ids[2]] || touched[ids[3]]))
    {
      return static_cast<const ns::BoundaryLevels*>(nullptr);
    }
    bool finer = false;
    static const int pairs[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
    for (int e = 0; e < 6; ++e)
    {
      auto it = edgeLevel.find(SortedEdge(ids[pairs[e][0]], ids[pairs[e][1]]));
      b.Edge[e] = std::max<int>(own, it == edgeLevel.end() ? own : it->second);
      finer = finer || b.Edge[e] > own;
    }
    for (int k = 0; k < 4; ++k)
    {
      auto it = faceLevel.find(FaceOf(ids, k));
      b.Face[k] = std::max<int>(own, it == faceLevel.end() ? own : it->second);
    }
    return finer ? &b : static_cast<const ns::BoundaryLevels*>(nullptr);
  };

  // Extraction in blocks of surviving tetrahedra. A thread collects a
  // block in its own (reused) buffers and stores it at its exact size: the
  // first touch of fresh memory, not arithmetic, is what large outputs cost.
  const vtkIdType blocks = (static_cast<vtkIdType>(survivors.size()) + BlockSize - 1) / BlockSize;
  std::vector<Block> results(blocks);
  std::vector<char> hasTriangles(owned, 0); // per survivor, in the last extraction
  struct Collected
  {
    std::vector<Vector3> Points;
    std::vector<std::uint8_t> Tet;
    std::vector<std::array<std::int32_t, 3>> Triangles;
  };
  struct Scratch
  {
    ns::Workspace Work;
    ns::TetrahedronSurface Piece;
    Collected Collect;
    ns::Workspace ProbeWork; // (refusedAlone)
    ns::TetrahedronSurface ProbePiece;
  };
  // The blocks' storage, one arena per thread, kept until the point data is
  // written.
  // (a pointer each: thread-local exemplars are copied, arenas are not)
  vtkSMPThreadLocal<std::shared_ptr<tensorscope::LargeArena>> arenas;
  auto tetrahedronOf = [&](vtkIdType t, Vector3 p[4], Matrix3 tensor[4], vtkIdType ids[4]) {
    mesh.Tet(t, ids);
    for (int v = 0; v < 4; ++v)
    {
      p[v] = mesh.Point(ids[v]);
      tensor[v] = mesh.Tensor(ids[v]);
    }
  };
  auto tetrahedron = [&](vtkIdType survivor, Vector3 p[4], Matrix3 t[4], vtkIdType ids[4]) {
    tetrahedronOf(survivors[survivor], p, t, ids);
  };
  vtkIdType mismatches = 0, triangles = 0, crossed = 0;
  int deepest = 0; // ns::Workspace::DeepestSplit over the pieces
  int depthUsed = refinement.MaximumDepth;
  {
    vtkSMPThreadLocal<Scratch> scratch; // (freed after the extraction)
    // Whether the tetrahedron (p, t) on its own, at the base level and
    // without its neighbours' levels (the same answer in every piece),
    // refuses a split.
    auto refusedAlone = [&](const Vector3 p[4], const Matrix3 t[4], const ns::Refinement& r) -> char {
      Scratch& sc = scratch.Local();
      sc.ProbePiece.WithPointData = false;
      ns::ExtractInTetrahedron(p, t, level, sc.ProbePiece, sc.ProbeWork, r);
      return sc.ProbeWork.Refused > 0 ? 1 : 0;
    };
    std::vector<char> mismatched(owned, 0); // a face chain could not be walked
    // Extracts the blocks (all, or those of @p redo) with @p r; with
    // @p probe, notes the tetrahedra to raise.
    auto extract = [&](const std::vector<char>* redo, const ns::Refinement& r, bool probe,
                     double progress0, double progress1) {
      for (vtkIdType b0 = 0; b0 < blocks; b0 += 64)
      {
        const vtkIdType b1 = std::min(blocks, b0 + 64);
        vtkSMPTools::For(b0, b1, 1, [&](vtkIdType begin, vtkIdType end) {
          Scratch& sc = scratch.Local();
          sc.Piece.WithPointData = false;
          Collected& collect = sc.Collect;
          auto& arenaPointer = arenas.Local();
          if (!arenaPointer)
          {
            arenaPointer = std::make_shared<tensorscope::LargeArena>();
          }
          tensorscope::LargeArena& arena = *arenaPointer;
          Vector3 p[4];
          Matrix3 t[4];
          vtkIdType ids[4];
          ns::BoundaryLevels boundary;
          for (vtkIdType b = begin; b < end; ++b)
          {
            if (redo && !(*redo)[b])
            {
              continue;
            }
            collect.Points.clear();
            collect.Tet.clear();
            collect.Triangles.clear();
            const int mismatchesBefore = sc.Work.Mismatches;
            const vtkIdType start = b * BlockSize;
            const vtkIdType stop =
              std::min(static_cast<vtkIdType>(survivors.size()), start + BlockSize);
            for (vtkIdType s = start; s < stop; ++s)
            {
              tetrahedron(s, p, t, ids);
              const ns::BoundaryLevels* bl = boundaryOf(s, ids, boundary);
              const int before = sc.Work.Mismatches;
              ns::ExtractInTetrahedron(p, t, levels[s], sc.Piece, sc.Work, r, bl);
              mismatched[s] = sc.Work.Mismatches > before ? 1 : 0;
              hasTriangles[s] = sc.Piece.Triangles.empty() ? 0 : 1;
              if (probe && levels[s] == level && !sheetUnsure[s])
              {
                // (without finer neighbours this extraction is the probe)
                raised[s] = bl ? refusedAlone(p, t, r) : (sc.Work.Refused > 0 ? 1 : 0);
              }
              const auto offset = static_cast<std::int32_t>(collect.Points.size());
              collect.Points.insert(
                collect.Points.end(), sc.Piece.Points.begin(), sc.Piece.Points.end());
              collect.Tet.resize(collect.Points.size(), static_cast<std::uint8_t>(s - start));
              for (const auto& tri : sc.Piece.Triangles)
              {
                collect.Triangles.push_back({ offset + tri[0], offset + tri[1], offset + tri[2] });
              }
            }
            Block& block = results[b];
            block.NumberOfPoints = static_cast<vtkIdType>(collect.Points.size());
            block.NumberOfTriangles = static_cast<vtkIdType>(collect.Triangles.size());
            block.Points = arena.Copy(collect.Points.data(), collect.Points.size());
            block.Tet = arena.Copy(collect.Tet.data(), collect.Tet.size());
            block.Triangles = arena.Copy(collect.Triangles.data(), collect.Triangles.size());
            block.Mismatches = sc.Work.Mismatches - mismatchesBefore;
          }
        });
        this->UpdateProgress(progress0 + (progress1 - progress0) * double(b1) / double(blocks));
        if (this->CheckAbort())
        {
          return false;
        }
      }
      return true;
    };
    // A fresh extraction of every block (the previous blocks' storage freed).
    auto resetBlocks = [&]() {
      for (auto& arena : arenas)
      {
        arena.reset();
      }
      for (Scratch& sc : scratch)
      {
        sc.Work.DeepestSplit = 0;
      }
    };
    // The adaptive levels for maxLevel and an extraction with @p r: the
    // tetrahedra whose refinement refuses a split are raised, and those that
    // cannot follow a finer neighbour's face curve, then extracted again.
    auto adaptiveExtraction = [&](const ns::Refinement& r, double progress0, double progress1) {
      resetBlocks();
      std::fill(raised.begin(), raised.end(), 0);
      const bool adaptiveOn = maxLevel > level;
      if (adaptiveOn)
      {
        sheetLevels(nullptr);
        assignLevels();
      }
      else
      {
        std::fill(levels.begin(), levels.end(), static_cast<std::int8_t>(level));
        std::fill(sheetUnsure.begin(), sheetUnsure.end(), 0);
        std::fill(unsure.begin(), unsure.end(), 0);
        adaptive = uncertified = noiseLimited = raisedCount = 0;
        faceLevel.clear();
        edgeLevel.clear();
        touched.clear();
      }
      // Certified tetrahedra at the base level are raised where their
      // refinement refuses a split (ns::Workspace::Refused).
      const bool probe =
        adaptiveOn && level + 1 <= maxLevel && r.Tolerance > 0.0 && r.MaximumDepth > 0;
      const double progressMid = progress0 + 0.8 * (progress1 - progress0);
      if (!extract(nullptr, r, probe, progress0, progressMid))
      {
        return false;
      }
      // The ghosts' answers (the pieces beside this one decide theirs alike).
      if (probe)
      {
        vtkSMPTools::For(owned, allCount, [&](vtkIdType begin, vtkIdType end) {
          Vector3 p[4];
          Matrix3 t[4];
          vtkIdType ids[4];
          for (vtkIdType s = begin; s < end; ++s)
          {
            if (levels[s] == level && !sheetUnsure[s])
            {
              tetrahedronOf(all[s], p, t, ids);
              raised[s] = refusedAlone(p, t, r);
            }
          }
        });
      }
      // Raised tetrahedra: their levels again, then the blocks whose
      // tetrahedra changed level or touch one that did. A coarser tetrahedron
      // that cannot walk a finer neighbour's face chain (a degenerate surface,
      // such as one containing a cell edge, where rounding decides the signs)
      // is raised too, at most three more times.
      std::vector<char> changed(raised.begin(), raised.end());
      for (vtkIdType s = 0; adaptiveOn && s < owned; ++s)
      {
        if (mismatched[s] && !raised[s])
        {
          raised[s] = changed[s] = 1;
        }
      }
      for (int round = 0; adaptiveOn && round < 4; ++round)
      {
        if (std::find(changed.begin(), changed.end(), 1) == changed.end())
        {
          break;
        }
        const std::vector<std::int8_t> before(levels);
        sheetLevels(&changed);
        assignLevels();
        std::vector<char> moved(mesh.NumberOfPoints(), 0); // vertices of changed tetrahedra
        for (vtkIdType s = 0; s < allCount; ++s)
        {
          if (levels[s] != before[s])
          {
            vtkIdType ids[4];
            mesh.Tet(all[s], ids);
            for (const vtkIdType id : ids)
            {
              moved[id] = 1;
            }
          }
        }
        std::vector<char> redo(blocks, 0);
        for (vtkIdType s = 0; s < owned; ++s)
        {
          vtkIdType ids[4];
          mesh.Tet(survivors[s], ids);
          if (moved[ids[0]] || moved[ids[1]] || moved[ids[2]] || moved[ids[3]])
          {
            redo[s / BlockSize] = 1;
          }
        }
        if (!extract(&redo, r, false, progressMid, progress1))
        {
          return false;
        }
        std::fill(changed.begin(), changed.end(), 0);
        for (vtkIdType s = 0; s < owned; ++s)
        {
          if (mismatched[s] && level + raised[s] < maxLevel)
          {
            ++raised[s];
            changed[s] = 1;
          }
        }
      }
      return true;
    };
    // This round's triangles (before merging: an upper bound of the
    // output's) and deepest split, over all pieces.
    auto countTriangles = [&]() {
      vtkIdType local = 0;
      for (const Block& block : results)
      {
        local += block.NumberOfTriangles;
      }
      int localDeepest = 0;
      for (Scratch& sc : scratch)
      {
        localDeepest = std::max(localDeepest, sc.Work.DeepestSplit);
      }
      triangles = local;
      deepest = localDeepest;
      if (controller)
      {
        controller->AllReduce(&local, &triangles, 1, vtkCommunicator::SUM_OP);
        controller->AllReduce(&localDeepest, &deepest, 1, vtkCommunicator::MAX_OP);
      }
    };
    if (!adaptiveExtraction(refinement, 0.45, 0.8))
    {
      return 1;
    }
    countTriangles();
    // The tetrahedra the surface crosses: those with a triangle at the base
    // level (SubdivisionLevel), and those in which the certified adaptive
    // subdivision finds a piece of it (a feature thinner than a cell).
    {
      vtkIdType local = 0;
      ns::Tensor6 a[4];
      for (vtkIdType s = 0; s < owned; ++s)
      {
        if (!hasTriangles[s])
        {
          continue;
        }
        if (levels[s] == level || unsure[s] == 0)
        {
          ++local;
          continue;
        }
        deviators(survivors[s], a);
        local += ns::SignChangeAtLevel(a, level) ? 1 : 0;
      }
      crossed = local;
      if (controller)
      {
        controller->AllReduce(&local, &crossed, 1, vtkCommunicator::SUM_OP);
      }
    }
    // The triangle budget: less refinement depth, then less subdivision,
    // until the surface fits (the same decisions on every piece: the counts
    // are the whole data set's). A depth above the deepest split made gives
    // the same triangles, so the first step goes below it; down to depth 1
    // the adaptive levels stay (blocks extracted again), depth 0 and each
    // lower subdivision level are a fresh adaptive extraction.
    const vtkIdType budget =
      this->MaximumTrianglesPerTetrahedron > 0 ? this->MaximumTrianglesPerTetrahedron * crossed : 0;
    const vtkIdType firstTriangles = triangles;
    int depth = refinement.MaximumDepth;
    while (budget > 0 && triangles > budget && (depth > 0 || maxLevel > level))
    {
      ns::Refinement r = refinement;
      bool ok = true;
      if (depth > 0)
      {
        depth = std::min(depth, std::max(deepest, 1)) - 1;
        r.MaximumDepth = depth;
        if (depth > 0)
        {
          resetBlocks();
          ok = extract(nullptr, r, false, 0.8, 0.85);
        }
        else
        {
          ok = adaptiveExtraction(r, 0.8, 0.85);
        }
      }
      else
      {
        --maxLevel;
        r.MaximumDepth = 0;
        ok = adaptiveExtraction(r, 0.8, 0.85);
      }
      if (!ok)
      {
        return 1;
      }
      countTriangles();
    }
    depthUsed = depth;
    if (budget > 0 && firstTriangles > budget && reporter)
    {
      vtkWarningMacro("Neutral surface: "
        << firstTriangles << " triangles exceed the budget of "
        << this->MaximumTrianglesPerTetrahedron << " per crossed tetrahedron (" << budget
        << " for " << crossed << " tetrahedra); extracted again with MaximumRefinementDepth "
        << depth << " (instead of " << refinement.MaximumDepth << ") and MaximumSubdivisionLevel "
        << maxLevel << " (instead of " << requestedMaxLevel << "): " << triangles << " triangles"
        << (triangles > budget ? ", still above the budget (no refinement and no adaptive "
                                 "subdivision left to remove)"
                               : "")
        << ".");
    }
  }
  for (const Block& block : results)
  {
    mismatches += block.Mismatches;
  }

  // Merge the shared points exactly (raw points numbered in block order).
  std::vector<vtkIdType> blockFirst(blocks + 1, 0);
  for (vtkIdType b = 0; b < blocks; ++b)
  {
    blockFirst[b + 1] = blockFirst[b] + results[b].NumberOfPoints;
  }
  tensorscope::LargeVector<vtkIdType> merged, representative;
  MergeExact(results, blockFirst, merged, representative);
  const vtkIdType pointCount = static_cast<vtkIdType>(representative.size());
  auto blockOf = [&](vtkIdType raw) {
    return static_cast<vtkIdType>(
      std::upper_bound(blockFirst.begin(), blockFirst.end(), raw) - blockFirst.begin() - 1);
  };

  // Triangles: those not collapsed by the merge, straight into the cell
  // array (32-bit ids where they fit), in block order.
  vtkSMPTools::For(0, blocks, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType b = begin; b < end; ++b)
    {
      vtkIdType kept = 0;
      for (vtkIdType j = 0; j < results[b].NumberOfTriangles; ++j)
      {
        const auto& tri = results[b].Triangles[j];
        const vtkIdType m0 = merged[blockFirst[b] + tri[0]], m1 = merged[blockFirst[b] + tri[1]],
                        m2 = merged[blockFirst[b] + tri[2]];
        kept += (m0 != m1 && m1 != m2 && m0 != m2) ? 1 : 0;
      }
      results[b].Kept = kept;
    }
  });
  std::vector<vtkIdType> triangleFirst(blocks + 1, 0);
  for (vtkIdType b = 0; b < blocks; ++b)
  {
    triangleFirst[b + 1] = triangleFirst[b] + results[b].Kept;
  }
  const vtkIdType triangleCount = triangleFirst.back();
  vtkNew<vtkCellArray> polys;
  auto fillCells = [&](auto* offsets, auto* connectivity) {
    using Id = typename std::remove_pointer_t<decltype(offsets)>::ValueType;
    tensorscope::AllocateLargeArray(offsets, 1, triangleCount + 1);
    tensorscope::AllocateLargeArray(connectivity, 1, 3 * triangleCount);
    Id* off = offsets->GetPointer(0);
    Id* conn = connectivity->GetPointer(0);
    vtkSMPTools::For(0, blocks, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType b = begin; b < end; ++b)
      {
        vtkIdType k = triangleFirst[b];
        for (vtkIdType j = 0; j < results[b].NumberOfTriangles; ++j)
        {
          const auto& tri = results[b].Triangles[j];
          const vtkIdType m0 = merged[blockFirst[b] + tri[0]], m1 = merged[blockFirst[b] + tri[1]],
                          m2 = merged[blockFirst[b] + tri[2]];
          if (m0 != m1 && m1 != m2 && m0 != m2)
          {
            off[k] = static_cast<Id>(3 * k);
            conn[3 * k] = static_cast<Id>(m0);
            conn[3 * k + 1] = static_cast<Id>(m1);
            conn[3 * k + 2] = static_cast<Id>(m2);
            ++k;
          }
        }
      }
    });
    off[triangleCount] = static_cast<Id>(3 * triangleCount);
    polys->SetData(offsets, connectivity);
  };
  if (3 * triangleCount < static_cast<vtkIdType>(VTK_TYPE_INT32_MAX))
  {
    vtkNew<vtkTypeInt32Array> offsets, connectivity;
    fillCells(offsets.Get(), connectivity.Get());
  }
  else
  {
    vtkNew<vtkTypeInt64Array> offsets, connectivity;
    fillCells(offsets.Get(), connectivity.Get());
  }

  // Output points and their data, computed from each point's tetrahedron.
  vtkNew<vtkPoints> points;
  {
    vtkNew<vtkDoubleArray> xyzArray;
    tensorscope::AllocateLargeArray(xyzArray.Get(), 3, pointCount);
    points->SetData(xyzArray);
  }
  auto makeArray = [&](const char* arrayName, int components) {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(arrayName);
    tensorscope::AllocateLargeArray(a.Get(), components, pointCount);
    return a;
  };
  auto tensorOut = makeArray("Tensor", 9);
  auto traceOut = makeArray("Trace", 1);
  auto magnitudeOut = makeArray("Magnitude", 1);
  auto determinantOut = makeArray("Determinant", 1);
  auto modeOut = makeArray("Mode", 1);
  auto deviatorOut = makeArray("DeviatorMagnitude", 1);
  auto directionOut = makeArray("LinearDirection", 3);
  double* xyz = vtkDoubleArray::SafeDownCast(points->GetData())->GetPointer(0);
  vtkSMPTools::For(0, pointCount, [&](vtkIdType begin, vtkIdType end) {
    Vector3 p[4];
    Matrix3 t[4];
    ns::TetrahedronPointData data;
    vtkIdType last = -1;
    // Representatives ascend, so their blocks do: one search, then steps.
    vtkIdType b = blockOf(representative[begin]);
    for (vtkIdType i = begin; i < end; ++i)
    {
      const vtkIdType r = representative[i];
      while (r >= blockFirst[b + 1])
      {
        ++b;
      }
      const Vector3& x = results[b].Points[r - blockFirst[b]];
      const vtkIdType survivor = b * BlockSize + results[b].Tet[r - blockFirst[b]];
      if (survivor != last)
      {
        vtkIdType ids[4];
        tetrahedron(survivor, p, t, ids);
        data.Set(p, t);
        last = survivor;
      }
      Matrix3 tensor;
      Vector3 g;
      data.Evaluate(x, tensor, g);
      std::copy_n(x.data(), 3, xyz + 3 * i);
      double t9[9];
      tensorscope::TensorTo9(tensor, t9);
      tensorOut->SetTypedTuple(i, t9);
      traceOut->SetValue(i, tensor.trace());
      magnitudeOut->SetValue(i, tensor.norm());
      determinantOut->SetValue(i, tensor.determinant());
      const ns::Tensor6 a = tensorscope::degenerate::detail::DeviatorComponents(tensor);
      modeOut->SetValue(i, ns::ModeOfDeviator(a));
      deviatorOut->SetValue(i, std::sqrt(tensorscope::degenerate::detail::FrobeniusSquared(a)));
      const double gn = g.norm();
      if (gn > 0.0)
      {
        g /= gn;
      }
      directionOut->SetTypedTuple(i, g.data());
    }
  });
  std::vector<Block>().swap(results);
  for (auto& arena : arenas)
  {
    arena.reset();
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
    // Area-weighted (the cross product's length is twice the area),
    // accumulated in triangle order.
    auto normals = makeArray("Normals", 3);
    normals->Fill(0.0);
    double* nrm = normals->GetPointer(0);
    auto corner = [&](vtkIdType id) { return Eigen::Map<const Vector3>(xyz + 3 * id); };
    polys->Visit([&](auto& state) {
      const auto* conn = state.GetConnectivity()->GetPointer(0);
      for (vtkIdType k = 0; k < triangleCount; ++k)
      {
        const vtkIdType c[3] = { static_cast<vtkIdType>(conn[3 * k]),
          static_cast<vtkIdType>(conn[3 * k + 1]), static_cast<vtkIdType>(conn[3 * k + 2]) };
        const Vector3 n = (corner(c[1]) - corner(c[0])).cross(corner(c[2]) - corner(c[0]));
        for (const vtkIdType v : c)
        {
          Eigen::Map<Vector3>(nrm + 3 * v) += n;
        }
      }
    });
    vtkSMPTools::For(0, pointCount, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        // Where slivers (a crossing a hair off a lattice point, see
        // tsNeutralSurface.h EdgeRoot) dominate the average, the exact
        // direction of the cubic's gradient is used instead.
        const Vector3 exact(Eigen::Map<const Vector3>(directionOut->GetPointer(3 * i)));
        Eigen::Map<Vector3> v(nrm + 3 * i);
        const double len = v.norm();
        if (len > 0.0)
        {
          v /= len;
        }
        else
        {
          v = exact;
        }
        if (v.dot(exact) < 0.5 && exact.squaredNorm() > 0.0)
        {
          v = exact;
        }
      }
    });
    pd->SetNormals(normals);
  }
  // Counts (in parallel the whole data set's: ghost tetrahedra are counted
  // by the piece that owns them).
  vtkIdType counts[9] = { tets - skipped, tets - skipped - missingTets - noiseTets - owned,
    missingTets, noiseTets, adaptive, uncertified, noiseLimited, raisedCount, mismatches };
  if (controller)
  {
    vtkIdType global[9];
    controller->AllReduce(counts, global, 9, vtkCommunicator::SUM_OP);
    std::copy_n(global, 9, counts);
  }
  static const char* const countNames[9] = { "Tetrahedra", "CulledTetrahedra",
    "MissingTetrahedra", "NoiseTetrahedra", "AdaptiveTetrahedra", "UncertifiedTetrahedra",
    "NoiseLimitedTetrahedra", "RaisedTetrahedra", "ChainMismatches" };
  for (int k = 0; k < 9; ++k)
  {
    tensorscope::SetFieldValue(output, countNames[k], double(counts[k]));
  }
  tensorscope::SetFieldValue(output, tensorscope::NoiseFloorArrayName, noiseFloor);
  tensorscope::SetFieldValue(output, "NoiseFloorSource", double(noiseSource));
  tensorscope::SetFieldValue(output, "SearchThreshold", searchThreshold);
  tensorscope::SetFieldValue(output, "CrossedTetrahedra", double(crossed));
  tensorscope::SetFieldValue(output, "TriangleBudget",
    this->MaximumTrianglesPerTetrahedron > 0 ? double(this->MaximumTrianglesPerTetrahedron) * crossed
                                             : 0.0);
  tensorscope::SetFieldValue(output, "RefinementDepthUsed", double(depthUsed));
  tensorscope::SetFieldValue(output, "SubdivisionLevelUsed", double(maxLevel));
  this->UpdateProgress(1.0);
  return 1;
}
