#include "vtkDegenerateCurves.h"

#include "tsTetrahedralMesh.h"

#include "tsCurveAssembly.h"
#include "tsCurveSignificance.h"
#include "tsDegenerateCurves.h"
#include "tsFilterSupport.h"
#include "tsNoiseEstimate.h"
#include "tsSymmetricTensor.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommunicator.h"
#include "vtkImageData.h"
#include "vtkMultiProcessController.h"
#include "vtkRectilinearGrid.h"
#include "vtkStructuredGrid.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkFloatArray.h"
#include "vtkMatrix3x3.h"
#include "vtkPointSet.h"
#include "vtkDataSet.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkStaticPointLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <vector>

vtkStandardNewMacro(vtkDegenerateCurves);

namespace
{
using tensorscope::Matrix3;
using tensorscope::Vector3;
namespace dg = tensorscope::degenerate;

using TetMesh = tensorscope::TetrahedralMesh;

/// The faces of a tetrahedron, as ids into its 4 vertices.
constexpr int FaceVertices[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };

using Face = std::array<vtkIdType, 3>;

/// A face with its vertices in a canonical order (by global key), so that
/// every tetrahedron and every piece solves it identically.
Face CanonicalFace(const TetMesh& mesh, const vtkIdType* tet, int f)
{
  Face face = { tet[FaceVertices[f][0]], tet[FaceVertices[f][1]], tet[FaceVertices[f][2]] };
  std::sort(face.begin(), face.end(),
    [&](vtkIdType a, vtkIdType b) { return mesh.GlobalKey(a) < mesh.GlobalKey(b); });
  return face;
}

/**
 * True when the degenerate curve through the interior face point with
 * barycentric coordinates @p b runs inside the face (the in-face Jacobian of
 * the constraints is rank deficient) rather than piercing it. That happens in
 * symmetric data, e.g. a curve in a diagonal plane of the grid; such a curve
 * is represented by its crossings of the face's edges instead.
 */
bool RunsInsideFace(const Matrix3 t[3], const Vector3& b)
{
  const double inside = 1e-9;
  if (b.minCoeff() <= inside)
  {
    return false; // on an edge or a vertex: kept
  }
  const Matrix3 a = b[0] * t[0] + b[1] * t[1] + b[2] * t[2];
  Eigen::Matrix<double, 7, 2> jacobian;
  jacobian.col(0) = dg::ConstraintsDerivative(a, t[1] - t[0]);
  jacobian.col(1) = dg::ConstraintsDerivative(a, t[2] - t[0]);
  // Singular values from the 2x2 Gram matrix: sigma_min^2 <= 1e-12 sigma_max^2.
  const Eigen::Matrix2d gram = jacobian.transpose() * jacobian;
  const Eigen::Vector2d lambda = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(gram).eigenvalues();
  return lambda[0] <= 1e-12 * lambda[1];
}

/// What one piece contributes: degenerate points (position, tensor, field
/// gradient of a tetrahedron holding it) and the segments between them.
struct Soup
{
  std::vector<Vector3> Positions;
  std::vector<Matrix3> Tensors;
  std::vector<std::array<Matrix3, 3>> Gradients;
  std::vector<std::pair<std::int64_t, std::int64_t>> Segments;
  /// Per point: 1 when every face holding it is shared by two searched
  /// tetrahedra (a curve ending there ends inside the searched domain).
  std::vector<unsigned char> Interior;
  /// Per point: the robustness bound (tsCurveSignificance.h; 0: none).
  std::vector<double> Robustness;
};
} // namespace

//------------------------------------------------------------------------------
vtkDegenerateCurves::vtkDegenerateCurves()
{
  this->SetNumberOfOutputPorts(3);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
    vtkDataSetAttributes::TENSORS);
}

//------------------------------------------------------------------------------
void vtkDegenerateCurves::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumSubdivisionLevel: " << this->MaximumSubdivisionLevel << "\n";
  os << indent << "TripleDegenerateThreshold: " << this->TripleDegenerateThreshold << "\n";
  os << indent << "MinimumLength: " << this->MinimumLength << "\n";
  os << indent << "MinimumStrength: " << this->MinimumStrength << "\n";
  os << indent << "MaximumGap: " << this->MaximumGap << "\n";
  os << indent << "NoiseFloor: " << this->NoiseFloor << "\n";
  os << indent << "MinimumSignificance: " << this->MinimumSignificance << "\n";
  os << indent << "MinimumSignalToNoise: " << this->MinimumSignalToNoise << "\n";
  os << indent << "MaximumSignificanceRadius: " << this->MaximumSignificanceRadius << "\n";
}

//------------------------------------------------------------------------------
void vtkDegenerateCurves::GetDegenerateTypeColor(int type, double rgb[3])
{
  // thesis 6.3: linear wedge green, linear trisector blue, planar wedge
  // yellow, planar trisector red.
  static const double colors[4][3] = { { 0.10, 0.70, 0.20 }, { 0.15, 0.35, 0.95 },
    { 0.98, 0.85, 0.10 }, { 0.90, 0.12, 0.12 } };
  const int t = type < 0 || type > 3 ? 0 : type;
  std::copy_n(colors[t], 3, rgb);
}

//------------------------------------------------------------------------------
vtkLookupTable* vtkDegenerateCurves::NewDegenerateTypeLookupTable()
{
  vtkLookupTable* table = vtkLookupTable::New();
  table->IndexedLookupOn();
  table->SetNumberOfTableValues(4);
  const char* names[4] = { "linear wedge", "linear trisector", "planar wedge",
    "planar trisector" };
  for (int t = 0; t < 4; ++t)
  {
    double rgb[3];
    GetDegenerateTypeColor(t, rgb);
    table->SetTableValue(t, rgb[0], rgb[1], rgb[2], 1.0);
    table->SetAnnotation(vtkVariant(t), names[t]);
  }
  return table;
}

//------------------------------------------------------------------------------
int vtkDegenerateCurves::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Ghost layers: one tells a distributed piece whether the faces on its
  // boundary are shared with searched tetrahedra of the neighbouring piece
  // (where curve ends may be joined, see MaximumGap), as one process does;
  // the robustness circles of points near the boundary reach
  // MaximumSignificanceRadius cells beyond it.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int ghosts =
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
  const int circles = static_cast<int>(std::ceil(this->MaximumSignificanceRadius)) + 1;
  inInfo->Set(
    vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), ghosts + std::max(1, circles));
  return 1;
}

//------------------------------------------------------------------------------
int vtkDegenerateCurves::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 2 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkDegenerateCurves::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

namespace
{
/**
 * Simulation of genericity: a vertex whose deviator is degenerate to rounding
 * (constraints of eq. 2.24 at most 1e-10 ||A||^3, i.e. an eigenvalue gap
 * below about 1e-10 ||A||) gets a traceless perturbation of 1e-6 ||A|| in a
 * fixed generic direction, so that curves through vertices
 * or along edges (symmetry axes of a grid, exactly degenerate data) pass
 * near them instead, where faces see isolated points. The perturbation
 * depends only on the vertex's tensor, so every face, cell and piece sees the same;
 * curve positions move by about 1e-6 of the field's length scale. The
 * output tensors are the input's, unperturbed.
 */
void PerturbDegenerateVertices(TetMesh& mesh)
{
  const vtkIdType n = static_cast<vtkIdType>(mesh.Deviators.size());
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      const Matrix3 a = mesh.Deviator(i);
      const double m = a.norm();
      if (!(m > 0.0) || !(dg::Constraints(a).norm() <= 1e-10 * m * m * m))
      {
        continue;
      }
      // One fixed, generic traceless direction for every vertex: along a
      // degenerate line of vertices the curve is shifted consistently to one
      // side (per-vertex random directions would make it zig-zag around the
      // edges at the scale of the perturbation).
      static const double r[5] = { 0.6180339887, -0.2360679775, 0.4142135624, 0.7320508076, -0.5857864376 };
      double* c = mesh.Deviators[i].data();
      const double e = 1e-6 * m;
      c[0] += e * (r[0] - r[1]);
      c[1] += e * (r[1] - r[2]);
      c[2] += e * (r[2] - r[0]);
      c[3] += e * r[3];
      c[4] += e * r[4];
      c[5] += e * 0.5 * (r[3] - r[4]);
    }
  });
}

/// Merges points closer than @p tolerance; returns old -> new ids and the
/// representative (old) id of each new point, in order of first appearance.
void MergePositions(const std::vector<Vector3>& positions, double tolerance,
  std::vector<vtkIdType>& merged, std::vector<vtkIdType>& representative)
{
  const vtkIdType n = static_cast<vtkIdType>(positions.size());
  merged.assign(n, 0);
  representative.clear();
  if (n == 0)
  {
    return;
  }
  vtkNew<vtkPoints> raw;
  raw->SetDataTypeToDouble();
  raw->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    raw->SetPoint(i, positions[i].data());
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(raw);
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  std::vector<vtkIdType> mergeMap(n);
  locator->MergePoints(tolerance, mergeMap.data());
  std::vector<vtkIdType> compact(n, -1);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const vtkIdType r = mergeMap[i];
    if (compact[r] < 0)
    {
      compact[r] = static_cast<vtkIdType>(representative.size());
      representative.push_back(r);
    }
    merged[i] = compact[r];
  }
}

/// Gathers every piece's soup on process 0 (positions merged there later).
void GatherSoup(vtkMultiProcessController* controller, Soup& soup)
{
  const int rank = controller->GetLocalProcessId();
  const int ranks = controller->GetNumberOfProcesses();
  vtkNew<vtkDoubleArray> points;
  constexpr int width = 41; // 3 position + 9 tensor + 27 gradient + interior flag + robustness
  points->SetNumberOfComponents(width);
  points->SetNumberOfTuples(static_cast<vtkIdType>(soup.Positions.size()));
  for (std::size_t i = 0; i < soup.Positions.size(); ++i)
  {
    double* r = points->GetPointer(width * static_cast<vtkIdType>(i));
    std::copy_n(soup.Positions[i].data(), 3, r);
    std::copy_n(soup.Tensors[i].data(), 9, r + 3);
    for (int k = 0; k < 3; ++k)
    {
      std::copy_n(soup.Gradients[i][k].data(), 9, r + 12 + 9 * k);
    }
    r[39] = soup.Interior[i];
    r[40] = soup.Robustness[i];
  }
  vtkNew<vtkIdTypeArray> segments;
  segments->SetNumberOfComponents(2);
  segments->SetNumberOfTuples(static_cast<vtkIdType>(soup.Segments.size()));
  for (std::size_t i = 0; i < soup.Segments.size(); ++i)
  {
    segments->SetTypedComponent(static_cast<vtkIdType>(i), 0, soup.Segments[i].first);
    segments->SetTypedComponent(static_cast<vtkIdType>(i), 1, soup.Segments[i].second);
  }
  vtkIdType counts[2] = { points->GetNumberOfTuples(), segments->GetNumberOfTuples() };
  std::vector<vtkIdType> allCounts(2 * ranks, 0);
  controller->Gather(counts, allCounts.data(), 2, 0);
  vtkNew<vtkDoubleArray> allPoints;
  vtkNew<vtkIdTypeArray> allSegments;
  controller->GatherV(points, allPoints, 0);
  controller->GatherV(segments, allSegments, 0);
  soup = Soup();
  if (rank != 0)
  {
    return;
  }
  const vtkIdType totalPoints = allPoints->GetNumberOfValues() / width;
  soup.Positions.resize(totalPoints);
  soup.Tensors.resize(totalPoints);
  soup.Gradients.resize(totalPoints);
  soup.Interior.resize(totalPoints);
  soup.Robustness.resize(totalPoints);
  for (vtkIdType i = 0; i < totalPoints; ++i)
  {
    const double* r = allPoints->GetPointer(width * i);
    soup.Interior[i] = r[39] != 0.0 ? 1 : 0;
    soup.Robustness[i] = r[40];
    soup.Positions[i] = Vector3(r[0], r[1], r[2]);
    soup.Tensors[i] = Eigen::Map<const Matrix3>(r + 3);
    for (int k = 0; k < 3; ++k)
    {
      soup.Gradients[i][k] = Eigen::Map<const Matrix3>(r + 12 + 9 * k);
    }
  }
  vtkIdType pointOffset = 0, segment = 0;
  for (int p = 0; p < ranks; ++p)
  {
    for (vtkIdType s = 0; s < allCounts[2 * p + 1]; ++s, ++segment)
    {
      soup.Segments.emplace_back(allSegments->GetValue(2 * segment) + pointOffset,
        allSegments->GetValue(2 * segment + 1) + pointOffset);
    }
    pointOffset += allCounts[2 * p];
  }
}
} // namespace

namespace
{
/// What the search skips and how the robustness of its points is measured.
struct SearchSettings
{
  /// Tetrahedra with a vertex whose deviator norm is at most this are not
  /// searched (nearly isotropic, or indistinguishable from the noise).
  double Threshold = 0.0;
  /// The part of it that is the triple-degenerate threshold (what is above
  /// it and below Threshold is below the noise).
  double IsotropicThreshold = 0.0;
  dg::RobustnessOptions Circles;
  /// A box domain: circles continue into its mirror image (Lo, Hi: the whole
  /// data set's box).
  bool Mirror = false;
  Vector3 Lo = Vector3::Zero(), Hi = Vector3::Zero();
};

/// This piece's contribution: culling, face points, segments (thesis 6.2),
/// and the robustness of every point. False when aborted.
bool ExtractSegments(vtkDegenerateCurves* self, const TetMesh& mesh, const SearchSettings& settings,
  double cellSize, Soup& soup, vtkIdType& culledCount, std::vector<vtkIdType>& tripleTets,
  vtkIdType& noiseCount, vtkIdType& missingCount)
{
  // Culling (thesis 6.2), in parallel; survivors in ascending order.
  const double tripleThreshold = settings.Threshold;
  const int level = self->GetMaximumSubdivisionLevel();
  vtkSMPThreadLocal<std::vector<vtkIdType>> localSurvivors;
  vtkSMPThreadLocal<std::vector<vtkIdType>> localGhostSurvivors;
  vtkSMPThreadLocal<std::vector<vtkIdType>> localTriple;
  vtkSMPThreadLocal<vtkIdType> localSkipped(0);
  vtkSMPThreadLocal<vtkIdType> localNoise(0);
  vtkSMPThreadLocal<vtkIdType> localMissing(0);
  // Structured meshes are culled a voxel at a time first: the linear field
  // of each of its 6 tetrahedra takes values in the convex hull of the
  // voxel's 8 tensors, so the cheap bound over those 8 culls all 6 at once
  // (unless a vertex is nearly isotropic, when the tetrahedra are counted
  // one by one as below).
  const vtkIdType tetsPerItem = mesh.Structured ? 6 : 1;
  const vtkIdType items = mesh.NumberOfTets / tetsPerItem;
  const vtkIdType chunk = std::max<vtkIdType>(items / 20, 65536 / tetsPerItem);
  for (vtkIdType start = 0; start < items; start += chunk)
  {
    const vtkIdType stop = std::min(items, start + chunk);
    vtkSMPTools::For(start, stop, [&](vtkIdType begin, vtkIdType end) {
      auto& survivors = localSurvivors.Local();
      auto& ghostSurvivors = localGhostSurvivors.Local();
      auto& triple = localTriple.Local();
      vtkIdType& skipped = localSkipped.Local();
      Matrix3 t[4];
      vtkIdType ids[4];
      double voxel[6 * 8];
      for (vtkIdType item = begin; item < end; ++item)
      {
        // A ghost (another piece owns it) is not searched; it is culled like
        // the others only to tell which faces of this piece's tetrahedra are
        // shared with a searched tetrahedron (the ends of curves, below).
        const bool ghost = !mesh.SkipCell.empty() && mesh.SkipCell[mesh.Cell(item * tetsPerItem)];
        if (ghost)
        {
          skipped += tetsPerItem;
        }
        if (mesh.Structured)
        {
          bool anyNearlyIsotropic = false;
          const vtkIdType base = mesh.VoxelOrigin(item);
          for (int c = 0; c < 8; ++c)
          {
            const double* d = mesh.Deviators[base + mesh.CornerOffset(c)].data();
            std::copy_n(d, 6, voxel + 6 * c);
            const double norm2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] +
              2.0 * (d[3] * d[3] + d[4] * d[4] + d[5] * d[5]);
            // (a missing corner, NaN, is looked at tetrahedron by tetrahedron)
            anyNearlyIsotropic = anyNearlyIsotropic || !(norm2 > tripleThreshold * tripleThreshold);
          }
          if (!anyNearlyIsotropic && dg::detail::CulledByBound<8>(voxel))
          {
            continue;
          }
        }
        for (vtkIdType k = item * tetsPerItem; k < (item + 1) * tetsPerItem; ++k)
        {
          if (mesh.TetMissing(k))
          {
            localMissing.Local() += ghost ? 0 : 1;
            continue; // a missing value at a vertex: no field here
          }
          mesh.Tet(k, ids);
          bool nearlyIsotropic = false;
          for (int v = 0; v < 4; ++v)
          {
            t[v] = mesh.Deviator(ids[v]);
            nearlyIsotropic = nearlyIsotropic || t[v].norm() <= tripleThreshold;
          }
          if (nearlyIsotropic)
          {
            if (!ghost)
            {
              triple.push_back(k);
              bool isotropic = false;
              for (int v = 0; v < 4; ++v)
              {
                isotropic = isotropic || t[v].norm() <= settings.IsotropicThreshold;
              }
              localNoise.Local() += isotropic ? 0 : 1;
            }
          }
          else if (dg::TetrahedronMayBeDegenerate(t, level))
          {
            (ghost ? ghostSurvivors : survivors).push_back(k);
          }
        }
      }
    });
    self->UpdateProgress(0.1 + 0.5 * double(stop) / double(items));
    if (self->CheckAbort())
    {
      return false;
    }
  }
  std::vector<vtkIdType> survivors;
  for (auto& s : localSurvivors)
  {
    survivors.insert(survivors.end(), s.begin(), s.end());
  }
  std::sort(survivors.begin(), survivors.end());
  vtkIdType skipped = 0;
  tripleTets.clear();
  for (auto& t : localTriple)
  {
    tripleTets.insert(tripleTets.end(), t.begin(), t.end());
  }
  std::sort(tripleTets.begin(), tripleTets.end());
  const vtkIdType tripleCount = static_cast<vtkIdType>(tripleTets.size());
  for (vtkIdType t : localSkipped)
  {
    skipped += t;
  }
  noiseCount = 0;
  for (vtkIdType t : localNoise)
  {
    noiseCount += t;
  }
  missingCount = 0;
  for (vtkIdType t : localMissing)
  {
    missingCount += t;
  }
  culledCount = mesh.NumberOfTets - skipped - tripleCount - missingCount -
    static_cast<vtkIdType>(survivors.size());

  // Degenerate points on the faces of the surviving tets, each face once.
  std::vector<Face> faces;
  faces.reserve(4 * survivors.size());
  for (vtkIdType k : survivors)
  {
    vtkIdType ids[4];
    mesh.Tet(k, ids);
    for (int f = 0; f < 4; ++f)
    {
      faces.push_back(CanonicalFace(mesh, ids, f));
    }
  }
  std::sort(faces.begin(), faces.end());
  // The faces of the ghost tetrahedra that would be searched: in a
  // distributed data set with a ghost layer, each face of this piece is then
  // seen as one process sees it.
  std::vector<Face> ghostFaces;
  for (auto& g : localGhostSurvivors)
  {
    for (vtkIdType k : g)
    {
      vtkIdType ids[4];
      mesh.Tet(k, ids);
      for (int f = 0; f < 4; ++f)
      {
        ghostFaces.push_back(CanonicalFace(mesh, ids, f));
      }
    }
  }
  std::sort(ghostFaces.begin(), ghostFaces.end());
  // Whether two searched tetrahedra share each face (if not, it lies on the
  // boundary of the domain, of the nearly isotropic region, of the culled
  // tetrahedra, or of a piece without ghost cells).
  std::vector<unsigned char> faceShared;
  {
    std::size_t unique = 0;
    for (std::size_t i = 0; i < faces.size();)
    {
      std::size_t j = i + 1;
      while (j < faces.size() && faces[j] == faces[i])
      {
        ++j;
      }
      faceShared.push_back(
        j - i >= 2 || std::binary_search(ghostFaces.begin(), ghostFaces.end(), faces[i]) ? 1 : 0);
      faces[unique++] = faces[i];
      i = j;
    }
    faces.resize(unique);
  }
  std::vector<std::vector<Vector3>> facePoints(faces.size()); // barycentric
  // Small grains: the cost per face varies a lot (most have no point).
  vtkSMPTools::For(0, static_cast<vtkIdType>(faces.size()), 256, [&](vtkIdType begin, vtkIdType end) {
    Matrix3 t[3];
    for (vtkIdType f = begin; f < end; ++f)
    {
      for (int v = 0; v < 3; ++v)
      {
        t[v] = mesh.Deviator(faces[f][v]);
      }
      facePoints[f] = dg::DegeneratePointsOnTriangle(t, level);
      auto& found = facePoints[f];
      found.erase(std::remove_if(found.begin(), found.end(),
                    [&](const Vector3& b) { return RunsInsideFace(t, b); }),
        found.end());
    }
  });
  self->UpdateProgress(0.75);
  if (self->CheckAbort())
  {
    return false;
  }

  // Positions and tensors of the face points, merged across faces (points on
  // shared edges come out equal).
  std::vector<vtkIdType> faceFirst(faces.size() + 1, 0);
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    faceFirst[f + 1] = faceFirst[f] + static_cast<vtkIdType>(facePoints[f].size());
  }
  std::vector<Vector3> rawPosition(faceFirst.back());
  std::vector<Matrix3> rawTensor(faceFirst.back());
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    for (std::size_t i = 0; i < facePoints[f].size(); ++i)
    {
      const Vector3& b = facePoints[f][i];
      Vector3 x = Vector3::Zero();
      Matrix3 t = Matrix3::Zero();
      for (int v = 0; v < 3; ++v)
      {
        x += b[v] * mesh.Point(faces[f][v]);
        t += b[v] * mesh.Tensor(faces[f][v]);
      }
      rawPosition[faceFirst[f] + i] = x;
      rawTensor[faceFirst[f] + i] = t;
    }
  }
  std::vector<vtkIdType> merged, representative;
  MergePositions(rawPosition, 1e-7 * cellSize, merged, representative);
  const vtkIdType pointCount = static_cast<vtkIdType>(representative.size());

  // Segments through the surviving tets.
  auto faceIndex = [&](const Face& face) {
    return static_cast<std::size_t>(
      std::lower_bound(faces.begin(), faces.end(), face) - faces.begin());
  };
  vtkSMPThreadLocal<std::vector<std::pair<std::int64_t, std::int64_t>>> localSegments;
  vtkSMPTools::For(0, static_cast<vtkIdType>(survivors.size()), 256, [&](vtkIdType begin, vtkIdType end) {
    auto& segments = localSegments.Local();
    std::vector<vtkIdType> ids;
    std::vector<Vector3> positions;
    Vector3 p[4];
    Matrix3 t[4];
    vtkIdType tet[4];
    for (vtkIdType s = begin; s < end; ++s)
    {
      mesh.Tet(survivors[s], tet);
      ids.clear();
      for (int f = 0; f < 4; ++f)
      {
        const std::size_t fi = faceIndex(CanonicalFace(mesh, tet, f));
        for (vtkIdType r = faceFirst[fi]; r < faceFirst[fi + 1]; ++r)
        {
          ids.push_back(merged[r]);
        }
      }
      std::sort(ids.begin(), ids.end());
      ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
      if (ids.size() < 2)
      {
        continue;
      }
      positions.clear();
      for (vtkIdType id : ids)
      {
        positions.push_back(rawPosition[representative[id]]);
      }
      for (int v = 0; v < 4; ++v)
      {
        p[v] = mesh.Point(tet[v]);
        t[v] = mesh.Deviator(tet[v]);
      }
      for (const auto& pair : dg::ConnectFacePoints(p, t, positions))
      {
        segments.emplace_back(ids[pair.first], ids[pair.second]);
      }
    }
  });
  for (auto& s : localSegments)
  {
    soup.Segments.insert(soup.Segments.end(), s.begin(), s.end());
  }
  std::sort(soup.Segments.begin(), soup.Segments.end());

  // Each point's field gradient, from the lowest surviving tet holding it.
  std::vector<vtkIdType> owner(pointCount, std::numeric_limits<vtkIdType>::max());
  for (vtkIdType k : survivors)
  {
    vtkIdType tet[4];
    mesh.Tet(k, tet);
    for (int f = 0; f < 4; ++f)
    {
      const std::size_t fi = faceIndex(CanonicalFace(mesh, tet, f));
      for (vtkIdType r = faceFirst[fi]; r < faceFirst[fi + 1]; ++r)
      {
        owner[merged[r]] = std::min(owner[merged[r]], k);
      }
    }
  }
  soup.Positions.resize(pointCount);
  soup.Tensors.resize(pointCount);
  soup.Gradients.resize(pointCount);
  soup.Interior.assign(pointCount, 1);
  soup.Robustness.assign(pointCount, 0.0);
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    if (!faceShared[f])
    {
      for (vtkIdType r = faceFirst[f]; r < faceFirst[f + 1]; ++r)
      {
        soup.Interior[merged[r]] = 0;
      }
    }
  }
  vtkSMPTools::For(0, pointCount, [&](vtkIdType begin, vtkIdType end) {
    Vector3 p[4];
    Matrix3 t[4];
    vtkIdType tet[4];
    for (vtkIdType i = begin; i < end; ++i)
    {
      mesh.Tet(owner[i], tet);
      for (int v = 0; v < 4; ++v)
      {
        p[v] = mesh.Point(tet[v]);
        t[v] = mesh.Deviator(tet[v]);
      }
      soup.Positions[i] = rawPosition[representative[i]];
      soup.Tensors[i] = rawTensor[representative[i]];
      dg::LinearFieldGradient(p, t, soup.Gradients[i].data());
    }
  });
  self->UpdateProgress(0.8);
  if (self->CheckAbort())
  {
    return false;
  }

  // Robustness (tsCurveSignificance.h): circles around each point, of radii
  // in units of the cell size there (the cube root of six times its
  // tetrahedron's volume: a voxel's edge for structured grids).
  const tensorscope::TetrahedralField field(mesh);
  auto deviatorAt = [&](const Vector3& q, Matrix3& d) {
    if (!settings.Mirror)
    {
      return field.Deviator(q, d);
    }
    Vector3 r = q, sign = Vector3::Ones();
    for (int a = 0; a < 3; ++a)
    {
      if (r[a] < settings.Lo[a])
      {
        r[a] = 2.0 * settings.Lo[a] - r[a];
        sign[a] = -1.0;
      }
      else if (r[a] > settings.Hi[a])
      {
        r[a] = 2.0 * settings.Hi[a] - r[a];
        sign[a] = -1.0;
      }
    }
    if (!field.Deviator(r, d))
    {
      return false;
    }
    d = sign.asDiagonal() * d * sign.asDiagonal(); // the reflected tensor
    return true;
  };
  // Each point's tetrahedron for the robustness: the one holding a point a
  // hair off it in a fixed direction (the other way on the boundary), which
  // every piece with a ghost layer finds alike, unlike the lowest tetrahedron
  // this piece searched. Its linear field gives the curve's direction (the
  // constraints' null direction) and its size the circles' unit: the cube
  // root of six times its volume (a voxel's edge for structured grids).
  const Vector3 skew = Vector3(1.0, 2.0, 3.0).normalized() * (1e-7 * cellSize);
  vtkSMPTools::For(0, pointCount, 64, [&](vtkIdType begin, vtkIdType end) {
    Vector3 p[4];
    Matrix3 t[4];
    vtkIdType tet[4];
    for (vtkIdType i = begin; i < end; ++i)
    {
      vtkIdType probe = field.Locate(soup.Positions[i] + skew);
      if (probe < 0)
      {
        probe = field.Locate(soup.Positions[i] - skew);
      }
      mesh.Tet(probe >= 0 ? probe : owner[i], tet);
      for (int v = 0; v < 4; ++v)
      {
        p[v] = mesh.Point(tet[v]);
        t[v] = mesh.Deviator(tet[v]);
      }
      Matrix3 edges;
      for (int v = 0; v < 3; ++v)
      {
        edges.col(v) = p[v + 1] - p[0];
      }
      const double size = std::cbrt(std::abs(edges.determinant()));
      Matrix3 gradient[3];
      dg::LinearFieldGradient(p, t, gradient);
      const Matrix3 deviator = tensorscope::Deviator(soup.Tensors[i]);
      const dg::PointClassification c = dg::Classify(deviator, gradient);
      soup.Robustness[i] = dg::LocalRobustness(
        soup.Positions[i], c.Tangent, c.Linear, deviator, size, deviatorAt, settings.Circles)
                             .Value;
    }
  });
  self->UpdateProgress(0.85);
  return true;
}

/// The tetrahedra @p tets (ascending) of @p mesh as an unstructured grid
/// with the point array "DeviatorMagnitude" (the nearly isotropic region).
void BuildRegion(const TetMesh& mesh, const std::vector<vtkIdType>& tets, vtkUnstructuredGrid* out)
{
  std::vector<vtkIdType> used;
  used.reserve(4 * tets.size());
  for (vtkIdType k : tets)
  {
    vtkIdType ids[4];
    mesh.Tet(k, ids);
    used.insert(used.end(), ids, ids + 4);
  }
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(used.size()));
  vtkNew<vtkDoubleArray> magnitude;
  magnitude->SetName("DeviatorMagnitude");
  magnitude->SetNumberOfTuples(static_cast<vtkIdType>(used.size()));
  for (std::size_t i = 0; i < used.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), mesh.Point(used[i]).data());
    magnitude->SetValue(static_cast<vtkIdType>(i), mesh.Deviator(used[i]).norm());
  }
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(static_cast<vtkIdType>(tets.size()), 4 * static_cast<vtkIdType>(tets.size()));
  for (vtkIdType k : tets)
  {
    vtkIdType ids[4];
    mesh.Tet(k, ids);
    for (vtkIdType& id : ids)
    {
      id = static_cast<vtkIdType>(std::lower_bound(used.begin(), used.end(), id) - used.begin());
    }
    cells->InsertNextCell(4, ids);
  }
  out->SetPoints(points);
  out->SetCells(VTK_TETRA, cells);
  out->GetPointData()->AddArray(magnitude);
}



/// Distance to the boundary of the domain, for ends near it: a box's faces,
/// or (any other whole data set) its boundary surface (vtkDataSetSurfaceFilter),
/// extracted and put in a cell locator on first use only.
class BoundaryDistance
{
public:
  /// A box-shaped domain (image, rectilinear grid).
  explicit BoundaryDistance(const Eigen::AlignedBox3d& box)
    : Box(box)
    , IsBox(true)
  {
  }
  /// The boundary surface of @p input.
  explicit BoundaryDistance(vtkDataSet* input)
    : Input(input)
  {
  }
  double operator()(const Vector3& x)
  {
    if (this->IsBox)
    {
      return std::min((x - this->Box.min()).minCoeff(), (this->Box.max() - x).minCoeff());
    }
    if (!this->Locator)
    {
      vtkNew<vtkDataSetSurfaceFilter> surface;
      surface->SetInputData(this->Input);
      surface->Update();
      this->Surface = surface->GetOutput();
      this->Locator = vtkSmartPointer<vtkStaticCellLocator>::New();
      this->Locator->SetDataSet(this->Surface);
      if (this->Surface->GetNumberOfCells() > 0)
      {
        this->Locator->BuildLocator();
      }
    }
    if (this->Surface->GetNumberOfCells() == 0)
    {
      return std::numeric_limits<double>::infinity();
    }
    double p[3] = { x[0], x[1], x[2] }, closest[3], d2 = 0.0;
    vtkIdType cell = -1;
    int sub = 0;
    this->Locator->FindClosestPoint(p, closest, cell, sub, d2);
    return std::sqrt(d2);
  }

private:
  Eigen::AlignedBox3d Box;
  bool IsBox = false;
  vtkDataSet* Input = nullptr;
  vtkSmartPointer<vtkPolyData> Surface;
  vtkSmartPointer<vtkStaticCellLocator> Locator;
};

/// All pieces' points merged (@p gathered: the soups of several pieces),
/// curves assembled, classified and written out. @p boundary: the distance
/// to the domain's boundary (null: unknown, as for the pieces of a
/// distributed unstructured grid).
void AssembleOutput(vtkDegenerateCurves* self, const Soup& raw, bool gathered,
  double maxDeviator, double searchThreshold, double noiseFloor, double cellSize,
  BoundaryDistance* boundary, vtkPolyData* curvesOut, vtkPolyData* transitionsOut)
{
  using Types = vtkDegenerateCurves::DegenerateTypes;
  // Merge the points of all pieces. One piece's points were merged with the
  // same tolerance already (kept points lie farther apart than it): the
  // identity.
  std::vector<vtkIdType> merged, representative;
  if (gathered)
  {
    MergePositions(raw.Positions, 1e-7 * cellSize, merged, representative);
  }
  else
  {
    merged.resize(raw.Positions.size());
    std::iota(merged.begin(), merged.end(), vtkIdType(0));
    representative = merged;
  }
  const vtkIdType pointCount = static_cast<vtkIdType>(representative.size());
  std::vector<std::pair<std::int64_t, std::int64_t>> segments;
  segments.reserve(raw.Segments.size());
  for (const auto& s : raw.Segments)
  {
    segments.emplace_back(merged[s.first], merged[s.second]);
  }
  auto position = [&](std::int64_t id) -> const Vector3& { return raw.Positions[representative[id]]; };
  auto tensor = [&](std::int64_t id) -> const Matrix3& { return raw.Tensors[representative[id]]; };
  auto gradient = [&](std::int64_t id) { return raw.Gradients[representative[id]].data(); };

  // Classification of every point.
  std::vector<dg::PointClassification> info(pointCount);
  vtkSMPTools::For(0, pointCount, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      info[i] = dg::Classify(tensorscope::Deviator(tensor(i)), gradient(i));
    }
  });

  // Curves, with the gaps a cell-wise extraction leaves closed (GapJoins in
  // tsCurveAssembly.h): an end lies inside the searched domain when every
  // face holding its point is shared by two searched tetrahedra (each piece
  // that found the point checks the faces of its own tetrahedra, with its
  // ghost cells as neighbours; all must agree).
  std::vector<unsigned char> interior(pointCount, raw.Interior.empty() ? 0 : 1);
  for (std::size_t r = 0; r < merged.size() && !raw.Interior.empty(); ++r)
  {
    interior[merged[r]] &= raw.Interior[r];
  }
  // A loop smaller than a cell that crosses one face twice: the two
  // tetrahedra beside the face both find its two points and connect them, so
  // the same segment comes twice, as a curve of two points on its own. It is
  // a fragment (removed below whatever its length, unless MaximumGap is 0:
  // no repair), not a piece of a broken curve to be joined.
  std::vector<std::pair<std::int64_t, std::int64_t>> doubled;
  {
    std::vector<std::pair<std::int64_t, std::int64_t>> keys;
    keys.reserve(segments.size());
    for (const auto& sg : segments)
    {
      if (sg.first != sg.second)
      {
        keys.emplace_back(std::min(sg.first, sg.second), std::max(sg.first, sg.second));
      }
    }
    std::sort(keys.begin(), keys.end());
    for (std::size_t i = 0; i + 1 < keys.size(); ++i)
    {
      if (keys[i] == keys[i + 1] && (doubled.empty() || doubled.back() != keys[i]))
      {
        doubled.push_back(keys[i]);
      }
    }
  }
  // Branches where a non-generic curve was found twice (PruneBranches in
  // tsCurveAssembly.h), before the gaps are looked at.
  tensorscope::PrunedBranches pruned;
  segments = tensorscope::PruneBranches(
    std::move(segments), position, self->GetMaximumGap() * cellSize, &pruned);
  std::vector<tensorscope::AssembledCurve> curves = tensorscope::AssembleCurves(segments);
  std::vector<unsigned char> faceLoop(pointCount, 0);
  for (const auto& c : curves)
  {
    if (!c.Closed && c.Points.size() == 2 &&
      std::binary_search(doubled.begin(), doubled.end(),
        std::make_pair(std::min(c.Points[0], c.Points[1]), std::max(c.Points[0], c.Points[1]))))
    {
      faceLoop[c.Points[0]] = faceLoop[c.Points[1]] = 1;
    }
  }
  // The gaps: first between the pieces of broken curves; then a face loop
  // may still bridge a gap between two of them (a curve that runs close to a
  // face and crosses it twice there), but two face loops are never joined.
  auto kind = [&](std::int64_t id) { return info[id].Linear ? 0 : 1; };
  auto joins = tensorscope::GapJoins(curves, position,
    [&](std::int64_t id) { return interior[id] != 0 && !faceLoop[id]; }, kind,
    self->GetMaximumGap() * cellSize);
  if (!joins.empty())
  {
    segments.insert(segments.end(), joins.begin(), joins.end());
    curves = tensorscope::AssembleCurves(segments);
  }
  const bool anyFaceLoop = std::find(faceLoop.begin(), faceLoop.end(), 1) != faceLoop.end();
  const auto bridges = !anyFaceLoop
    ? decltype(joins)()
    : tensorscope::GapJoins(
        curves, position, [&](std::int64_t id) { return interior[id] != 0; }, kind,
        self->GetMaximumGap() * cellSize,
        [&](std::int64_t a, std::int64_t b) { return !(faceLoop[a] && faceLoop[b]); });
  if (!bridges.empty())
  {
    segments.insert(segments.end(), bridges.begin(), bridges.end());
    curves = tensorscope::AssembleCurves(segments);
    joins.insert(joins.end(), bridges.begin(), bridges.end());
  }
  std::vector<std::pair<std::int64_t, std::int64_t>> joinKeys;
  if (!joins.empty())
  {
    for (const auto& j : joins)
    {
      joinKeys.emplace_back(std::min(j.first, j.second), std::max(j.first, j.second));
    }
    std::sort(joinKeys.begin(), joinKeys.end());
  }
  auto isJoin = [&](std::int64_t a, std::int64_t b) {
    const std::pair<std::int64_t, std::int64_t> key(std::min(a, b), std::max(a, b));
    return std::binary_search(joinKeys.begin(), joinKeys.end(), key);
  };
  // Ends still inside the domain after joining (not junctions). An end where
  // the interpolated deviator is below the search threshold lies in the
  // region not searched (nearly isotropic or below the noise; the cells
  // detect it at their vertices only, so thin triple-degenerate lines, like
  // those of Benard's rolls, slip through): it ends on the region's boundary,
  // not dangling.
  const std::vector<std::int64_t> singleEnds = tensorscope::SingleEnds(curves);
  const double tripleStrength = searchThreshold;
  std::vector<unsigned char> insideEnd(pointCount, 0); // (for the fragments below)
  std::vector<unsigned char> dangling(pointCount, 0);
  for (std::int64_t id : singleEnds)
  {
    insideEnd[id] = interior[id];
    dangling[id] = interior[id] && !(info[id].Strength < tripleStrength);
  }
  // Linear and planar curves meet only at triple-degenerate points, where the
  // deviator vanishes (Zheng, Parlett & Pang 2005), which a cell-wise search
  // cannot resolve. A linear and a planar end within MaximumGap of each other,
  // each within half the gap of a zero of the deviator by the first-order
  // estimate ||A|| / ||grad A||, end at such a point: they are not dangling.
  std::vector<unsigned char> tripleEnd(pointCount, 0);
  {
    const double gap = self->GetMaximumGap() * cellSize;
    auto nearZero = [&](std::int64_t id) {
      const Matrix3* g = gradient(id);
      double g2 = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        g2 += tensorscope::Deviator(tensorscope::SymmetricPart(g[k])).squaredNorm();
      }
      return info[id].Strength <= 0.5 * gap * std::sqrt(g2);
    };
    std::vector<std::int64_t> open;
    for (std::int64_t id : singleEnds)
    {
      if (dangling[id] && nearZero(id))
      {
        open.push_back(id);
      }
    }
    std::sort(open.begin(), open.end(), [&](std::int64_t a, std::int64_t b) {
      return position(a)[0] != position(b)[0] ? position(a)[0] < position(b)[0] : a < b;
    });
    for (std::size_t a = 0; a < open.size(); ++a)
    {
      for (std::size_t b = a + 1; b < open.size() && position(open[b])[0] - position(open[a])[0] <= gap; ++b)
      {
        if (info[open[a]].Linear != info[open[b]].Linear &&
          (position(open[b]) - position(open[a])).norm() <= gap)
        {
          tripleEnd[open[a]] = tripleEnd[open[b]] = 1;
        }
      }
    }
    for (std::int64_t id : open)
    {
      dangling[id] = tripleEnd[id] ? 0 : dangling[id];
    }
  }
  // Ends within the gap of the domain's boundary: a curve leaving the domain
  // whose last crossing was missed.
  std::vector<unsigned char> nearBoundary(pointCount, 0);
  if (boundary)
  {
    const double gap = self->GetMaximumGap() * cellSize;
    for (std::int64_t id : singleEnds)
    {
      if (dangling[id] && (*boundary)(position(id)) <= gap)
      {
        nearBoundary[id] = 1;
        dangling[id] = 0;
      }
    }
  }
  long long danglingEnds = 0, fragments = 0, tripleEnds = 0, nearBoundaryEnds = 0;
  long long insignificant = 0;
  auto robustness = [&](std::int64_t id) { return raw.Robustness[representative[id]]; };

  // Output arrays.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  auto makeArray = [](const char* n, int components) {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(n);
    a->SetNumberOfComponents(components);
    return a;
  };
  auto makeInt = [](const char* n) {
    auto a = vtkSmartPointer<vtkIntArray>::New();
    a->SetName(n);
    return a;
  };
  auto tensorOut = makeArray("Tensor", 9);
  auto traceOut = makeArray("Trace", 1);
  auto magnitudeOut = makeArray("Magnitude", 1);
  auto eigenOut = makeArray("NonDegenerateEigenvector", 3);
  auto tangentOut = makeArray("Tangent", 3);
  auto strengthOut = makeArray("Strength", 1);
  auto deltaOut = makeArray("Delta", 1);
  auto lpOut = makeInt("LinearPlanar");
  auto wtOut = makeInt("WedgeTrisector");
  auto endTypeOut = makeInt("EndType");
  auto robustnessOut = makeArray("Robustness", 1);
  auto significanceOut = makeArray("Significance", 1);
  auto typeOut = makeInt("DegenerateType");
  auto curveIdOut = makeInt("CurveId");
  auto closedOut = makeInt("Closed");
  auto curveLpOut = makeInt("LinearPlanar");
  auto lengthOut = makeArray("Length", 1);
  auto transitionsCountOut = makeInt("NumberOfTransitionPoints");
  auto meanStrengthOut = makeArray("MeanStrength", 1);
  auto windingOut = makeInt("Winding");
  auto joinedOut = makeInt("JoinedGaps");
  auto curveRobustnessOut = makeArray("Robustness", 1);
  auto curveSignificanceOut = makeArray("Significance", 1);

  vtkNew<vtkPoints> transitionPoints;
  transitionPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> transitionVerts;
  auto transitionCurve = makeInt("CurveId");
  auto transitionLp = makeInt("LinearPlanar");
  auto transitionEigen = makeArray("NonDegenerateEigenvector", 3);

  // Transition points of every curve, in parallel: between neighbours whose
  // wedge/trisector type differs.
  std::vector<std::vector<std::pair<std::size_t, Vector3>>> curveTransitions(curves.size());
  vtkSMPTools::For(0, static_cast<vtkIdType>(curves.size()), 16, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType k = begin; k < end; ++k)
    {
      const auto& curve = curves[k];
      const std::size_t n = curve.Points.size();
      const std::size_t pairs = n < 2 ? 0 : (curve.Closed ? n : n - 1);
      for (std::size_t i = 0; i < pairs; ++i)
      {
        const std::int64_t a = curve.Points[i], b = curve.Points[(i + 1) % n];
        if ((info[a].Delta > 0.0) != (info[b].Delta > 0.0))
        {
          curveTransitions[k].emplace_back(i,
            dg::TransitionPoint(position(a), position(b), tensorscope::Deviator(tensor(a)),
              tensorscope::Deviator(tensor(b)), gradient(a)));
        }
      }
    }
  });

  int curveId = 0;
  for (std::size_t k = 0; k < curves.size(); ++k)
  {
    const auto& curve = curves[k];
    const std::size_t n = curve.Points.size();
    if (n < 2)
    {
      continue;
    }
    double length = 0.0, strength = 0.0;
    int linear = 0, joined = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::int64_t id = curve.Points[i];
      strength += info[id].Strength;
      linear += info[id].Linear ? 1 : 0;
      if (i + 1 < n || curve.Closed)
      {
        length += (position(curve.Points[(i + 1) % n]) - position(id)).norm();
        joined += joinKeys.empty() ? 0 : (isJoin(id, curve.Points[(i + 1) % n]) ? 1 : 0);
      }
    }
    strength /= double(n);
    if (!curve.Closed &&
      ((insideEnd[curve.Points.front()] && insideEnd[curve.Points.back()] &&
         length < self->GetMaximumGap() * cellSize) ||
        (n == 2 && faceLoop[curve.Points.front()] && faceLoop[curve.Points.back()] &&
          self->GetMaximumGap() > 0.0)))
    {
      // A fragment shorter than a gap, inside the domain at both ends: what
      // the cells resolve of a loop smaller than a cell; whatever its length
      // for two crossings of one face, seen from both sides as one segment.
      ++fragments;
      continue;
    }
    if (!curve.Closed)
    {
      danglingEnds += dangling[curve.Points.front()] + dangling[curve.Points.back()];
      tripleEnds += tripleEnd[curve.Points.front()] + tripleEnd[curve.Points.back()];
      nearBoundaryEnds += nearBoundary[curve.Points.front()] + nearBoundary[curve.Points.back()];
    }
    if (length < self->GetMinimumLength() || strength < self->GetMinimumStrength() * maxDeviator)
    {
      continue;
    }
    // Significance: the median robustness of the points over the noise floor.
    std::vector<double> bounds(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      bounds[i] = robustness(curve.Points[i]);
    }
    const double curveRobustness = dg::CurveSignificance(bounds, 1.0);
    const double significance = dg::CurveSignificance(std::move(bounds), noiseFloor);
    if (significance < self->GetMinimumSignificance())
    {
      ++insignificant;
      continue;
    }
    const bool curveLinear = 2 * linear >= int(n);

    // Transition points (computed above).
    int transitions = 0;
    for (const auto& [i, x] : curveTransitions[k])
    {
      const vtkIdType tp = transitionPoints->InsertNextPoint(x.data());
      transitionVerts->InsertNextCell(1, &tp);
      transitionCurve->InsertNextValue(curveId);
      transitionLp->InsertNextValue(curveLinear ? 0 : 1);
      transitionEigen->InsertNextTuple(info[curve.Points[i]].NonDegenerate.data());
      ++transitions;
    }

    // Winding of the non-degenerate eigenvector field along a loop (eq. 5.3).
    int winding = 0;
    if (curve.Closed)
    {
      std::vector<Vector3> loop, field;
      for (std::int64_t id : curve.Points)
      {
        loop.push_back(position(id));
        field.push_back(info[id].NonDegenerate);
      }
      winding = tensorscope::LineFieldWinding(loop, field);
    }

    const vtkIdType first = points->GetNumberOfPoints();
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::int64_t id = curve.Points[i];
      const Matrix3& t = tensor(id);
      const dg::PointClassification& c = info[id];
      points->InsertNextPoint(position(id).data());
      double t9[9];
      tensorscope::TensorTo9(t, t9);
      tensorOut->InsertNextTuple(t9);
      traceOut->InsertNextValue(t.trace());
      magnitudeOut->InsertNextValue(t.norm());
      eigenOut->InsertNextTuple(c.NonDegenerate.data());
      tangentOut->InsertNextTuple(c.Tangent.data());
      strengthOut->InsertNextValue(c.Strength);
      robustnessOut->InsertNextValue(robustness(id));
      significanceOut->InsertNextValue(noiseFloor > 0.0
          ? robustness(id) / noiseFloor
          : (robustness(id) > 0.0 ? std::numeric_limits<double>::max() : 0.0));
      deltaOut->InsertNextValue(c.Delta);
      lpOut->InsertNextValue(c.Linear ? 0 : 1);
      const bool wedge = c.Delta > 0.0;
      wtOut->InsertNextValue(wedge ? 1 : -1);
      typeOut->InsertNextValue(c.Linear
          ? (wedge ? Types::LINEAR_WEDGE : Types::LINEAR_TRISECTOR)
          : (wedge ? Types::PLANAR_WEDGE : Types::PLANAR_TRISECTOR));
      int endType = vtkDegenerateCurves::NOT_AN_END;
      if (!curve.Closed && (i == 0 || i + 1 == n))
      {
        endType = !std::binary_search(singleEnds.begin(), singleEnds.end(), id)
          ? vtkDegenerateCurves::JUNCTION_END
          : tripleEnd[id]    ? vtkDegenerateCurves::TRIPLE_DEGENERATE_END
          : nearBoundary[id] ? vtkDegenerateCurves::NEAR_BOUNDARY_END
          : dangling[id]     ? vtkDegenerateCurves::DANGLING_END
                             : vtkDegenerateCurves::BOUNDARY_END;
      }
      endTypeOut->InsertNextValue(endType);
    }
    lines->InsertNextCell(static_cast<vtkIdType>(n + (curve.Closed ? 1 : 0)));
    for (std::size_t i = 0; i < n; ++i)
    {
      lines->InsertCellPoint(first + static_cast<vtkIdType>(i));
    }
    if (curve.Closed)
    {
      lines->InsertCellPoint(first);
    }
    curveIdOut->InsertNextValue(curveId);
    closedOut->InsertNextValue(curve.Closed ? 1 : 0);
    curveLpOut->InsertNextValue(curveLinear ? 0 : 1);
    lengthOut->InsertNextValue(length);
    transitionsCountOut->InsertNextValue(transitions);
    meanStrengthOut->InsertNextValue(strength);
    windingOut->InsertNextValue(winding);
    joinedOut->InsertNextValue(joined);
    curveRobustnessOut->InsertNextValue(curveRobustness);
    curveSignificanceOut->InsertNextValue(significance);
    ++curveId;
  }

  curvesOut->SetPoints(points);
  curvesOut->SetLines(lines);
  vtkPointData* pd = curvesOut->GetPointData();
  for (vtkDataArray* a : std::initializer_list<vtkDataArray*>{ tensorOut, traceOut, magnitudeOut,
         eigenOut, tangentOut, strengthOut, deltaOut, lpOut, wtOut, endTypeOut, robustnessOut,
         significanceOut })
  {
    pd->AddArray(a);
  }
  pd->SetScalars(typeOut);
  pd->SetTensors(tensorOut);
  vtkCellData* cd = curvesOut->GetCellData();
  for (vtkDataArray* a : std::initializer_list<vtkDataArray*>{ curveIdOut, closedOut, curveLpOut,
         lengthOut, transitionsCountOut, meanStrengthOut, windingOut, joinedOut,
         curveRobustnessOut, curveSignificanceOut })
  {
    cd->AddArray(a);
  }
  // Before the length / strength filters: what the extraction left.
  tensorscope::SetFieldValue(curvesOut, "JoinedGaps", double(joins.size()));
  tensorscope::SetFieldValue(curvesOut, "RemovedFragments", double(fragments));
  tensorscope::SetFieldValue(curvesOut, "RemovedDuplicateBranches", double(pruned.Duplicates));
  tensorscope::SetFieldValue(curvesOut, "RemovedSpurs", double(pruned.Spurs));
  tensorscope::SetFieldValue(curvesOut, "DanglingEnds", double(danglingEnds));
  tensorscope::SetFieldValue(curvesOut, "TripleDegenerateEnds", double(tripleEnds));
  tensorscope::SetFieldValue(curvesOut, "NearBoundaryEnds", double(nearBoundaryEnds));
  tensorscope::SetFieldValue(curvesOut, "InsignificantCurves", double(insignificant));
  transitionsOut->SetPoints(transitionPoints);
  transitionsOut->SetVerts(transitionVerts);
  transitionsOut->GetPointData()->AddArray(transitionCurve);
  transitionsOut->GetPointData()->AddArray(transitionLp);
  transitionsOut->GetPointData()->AddArray(transitionEigen);
}
} // namespace

//------------------------------------------------------------------------------
int vtkDegenerateCurves::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkPolyData* curvesOut = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* transitionsOut = vtkPolyData::GetData(outputVector, 1);
  vtkUnstructuredGrid* regionOut = vtkUnstructuredGrid::GetData(outputVector, 2);
  if (!input || !curvesOut || !transitionsOut || !regionOut)
  {
    vtkErrorMacro("Degenerate curves: the input must be a vtkDataSet.");
    return 0;
  }
  // Distributed when the pipeline asks for one of several pieces (a serial
  // pipeline inside an MPI program must not enter collectives).
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const bool parallel = tensorscope::IsDistributed(outputVector);

  // ---- validate (an empty piece of a distributed data set is fine)
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  std::string name;
  vtkDataArray* tensors = nullptr;
  const bool emptyPiece = parallel && input->GetNumberOfPoints() == 0;
  // (selected first: it sets association)
  vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector, association);
  std::string problem = tensorscope::CheckTensorInput(this, selected, association, input, parallel,
    tensors, name, "degenerate curves need");
  if (!problem.empty())
  {
    vtkErrorMacro("Degenerate curves: " << problem << ".");
    return 0;
  }

  // ---- this piece: mesh (the largest deviator and the cell size are global)
  TetMesh mesh;
  double maxDeviator = 0.0, cellSize = 0.0;
  if (!emptyPiece)
  {
    problem = tensorscope::BuildTetrahedralMesh(input, tensors, mesh);
    if (!problem.empty())
    {
      vtkErrorMacro("Degenerate curves: " << problem << ".");
      return 0;
    }
    PerturbDegenerateVertices(mesh);
    this->UpdateProgress(0.1);
  }
  // (a box-shaped domain's box: for ends near its boundary; the whole data
  // set's in parallel)
  const bool boxDomain = vtkImageData::SafeDownCast(input) || vtkRectilinearGrid::SafeDownCast(input);
  Vector3 boxLo, boxHi;
  tensorscope::WholeDataScale(
    emptyPiece ? nullptr : &mesh, parallel, maxDeviator, cellSize, &boxLo, &boxHi);
  const Eigen::AlignedBox3d box(boxLo, boxHi);

  // ---- the noise floor (collective) and what is not searched below it
  int noiseSource = 0;
  const double noiseFloor = tensorscope::ResolveNoiseFloor(this->NoiseFloor,
    emptyPiece ? nullptr : input, emptyPiece ? nullptr : tensors, parallel ? controller : nullptr,
    noiseSource);
  SearchSettings settings;
  settings.IsotropicThreshold = this->TripleDegenerateThreshold * maxDeviator;
  settings.Threshold =
    std::max(settings.IsotropicThreshold, this->MinimumSignalToNoise * noiseFloor);
  settings.Circles.Radii.clear();
  for (double r = 0.5; r <= this->MaximumSignificanceRadius * (1.0 + 1e-12); r *= 2.0)
  {
    settings.Circles.Radii.push_back(r);
  }
  // A box domain (its cells fill its bounding box, whatever the grid type)
  // is mirrored at its faces.
  double volume = 0.0;
  auto* image = vtkImageData::SafeDownCast(input);
  bool axisAligned = true; // (a rotated image's box is not its domain)
  for (int e = 0; image && e < 9; ++e)
  {
    axisAligned = axisAligned && image->GetDirectionMatrix()->GetData()[e] == (e % 4 == 0 ? 1.0 : 0.0);
  }
  if (!emptyPiece && !(image && axisAligned))
  {
    vtkSMPThreadLocal<double> localVolume(0.0);
    vtkSMPTools::For(0, mesh.NumberOfTets, [&](vtkIdType begin, vtkIdType end) {
      double& v = localVolume.Local();
      vtkIdType ids[4];
      for (vtkIdType t = begin; t < end; ++t)
      {
        if (!mesh.Skipped(t))
        {
          mesh.Tet(t, ids);
          Matrix3 edges;
          for (int k = 0; k < 3; ++k)
          {
            edges.col(k) = mesh.Point(ids[k + 1]) - mesh.Point(ids[0]);
          }
          v += std::abs(edges.determinant()) / 6.0;
        }
      }
    });
    for (double v : localVolume)
    {
      volume += v;
    }
  }
  if (parallel && !(image && axisAligned))
  {
    double local = volume;
    controller->AllReduce(&local, &volume, 1, vtkCommunicator::SUM_OP);
  }
  settings.Mirror = (image && axisAligned) ||
    (!(image && axisAligned) && volume >= (1.0 - 1e-9) * (boxHi - boxLo).prod());
  settings.Lo = boxLo;
  settings.Hi = boxHi;

  // ---- culling, face points, segments; the nearly isotropic region
  Soup soup;
  std::vector<vtkIdType> tripleTets;
  vtkIdType culled = 0, noiseTets = 0, missingTets = 0;
  if (!emptyPiece &&
    !ExtractSegments(this, mesh, settings, cellSize, soup, culled, tripleTets, noiseTets, missingTets))
  {
    return 1; // aborted
  }
  BuildRegion(mesh, tripleTets, regionOut);
  vtkIdType triple = static_cast<vtkIdType>(tripleTets.size());
  if (parallel)
  {
    // (ghost tetrahedra are counted by the piece that owns them)
    vtkIdType local[5] = { emptyPiece ? 0 : mesh.NumberOfOwnedTets(), culled, triple, noiseTets,
      missingTets },
              global[5] = { 0, 0, 0, 0, 0 };
    controller->AllReduce(local, global, 5, vtkCommunicator::SUM_OP);
    mesh.NumberOfTets = global[0];
    culled = global[1];
    triple = global[2];
    noiseTets = global[3];
    missingTets = global[4];
    GatherSoup(controller, soup);
    if (controller->GetLocalProcessId() != 0)
    {
      return 1; // the curves are assembled, whole, on process 0
    }
  }
  // The boundary: the box's faces; else the data set's boundary surface,
  // known whole only in serial (a piece's surface includes its cut faces).
  BoundaryDistance boxDistance(box), surfaceDistance(input);
  BoundaryDistance* boundary =
    boxDomain ? &boxDistance : (parallel || emptyPiece ? nullptr : &surfaceDistance);
  AssembleOutput(this, soup, parallel, maxDeviator, settings.Threshold, noiseFloor, cellSize,
    boundary, curvesOut, transitionsOut);
  tensorscope::SetFieldValue(curvesOut, "Tetrahedra", double(mesh.NumberOfTets));
  tensorscope::SetFieldValue(curvesOut, "CulledTetrahedra", double(culled));
  tensorscope::SetFieldValue(curvesOut, "TripleDegenerateTetrahedra", double(triple));
  tensorscope::SetFieldValue(curvesOut, "NoiseTetrahedra", double(noiseTets));
  tensorscope::SetFieldValue(curvesOut, "MissingTetrahedra", double(missingTets));
  tensorscope::SetFieldValue(curvesOut, tensorscope::NoiseFloorArrayName, noiseFloor);
  tensorscope::SetFieldValue(curvesOut, "NoiseFloorSource", double(noiseSource));
  tensorscope::SetFieldValue(curvesOut, "SearchThreshold", settings.Threshold);
  tensorscope::SetFieldValue(curvesOut, "MinimumSignificance", this->MinimumSignificance);
  this->UpdateProgress(1.0);
  return 1;
}

