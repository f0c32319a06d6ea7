#include "tsTetrahedralMesh.h"

#include "tsFilterSupport.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkRectilinearGrid.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tensorscope
{
namespace
{
/// The point coordinates of @p geometry into @p mesh: for image data its
/// origin and axes (index to position), otherwise every point (in parallel,
/// point sets read through their typed arrays).
void FillPoints(vtkDataSet* geometry, TetrahedralMesh& mesh)
{
  const vtkIdType n = geometry->GetNumberOfPoints();
  if (auto* image = vtkImageData::SafeDownCast(geometry))
  {
    int extent[6];
    image->GetExtent(extent);
    const Eigen::Map<const Vector3> spacing(image->GetSpacing());
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> direction(
      image->GetDirectionMatrix()->GetData());
    mesh.ImageAxes = direction * spacing.asDiagonal();
    mesh.ImageOrigin = Eigen::Map<const Vector3>(image->GetOrigin()) +
      mesh.ImageAxes * Vector3(extent[0], extent[2], extent[4]);
    return;
  }
  std::vector<Vector3>& points = mesh.Points;
  points.resize(n);
  if (auto* set = vtkPointSet::SafeDownCast(geometry))
  {
    if (vtkPoints* p = set->GetPoints())
    {
      auto fill = [&](auto* array) {
        const auto range = vtk::DataArrayTupleRange<3>(array);
        vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
          for (vtkIdType i = begin; i < end; ++i)
          {
            const auto x = range[i];
            points[i] = Vector3(x[0], x[1], x[2]);
          }
        });
      };
      if (auto* d = vtkDoubleArray::FastDownCast(p->GetData()))
      {
        fill(d);
      }
      else if (auto* f = vtkFloatArray::FastDownCast(p->GetData()))
      {
        fill(f);
      }
      else
      {
        fill(p->GetData());
      }
      return;
    }
  }
  geometry->GetPoint(0, points[0].data()); // builds any lazy structure first
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      geometry->GetPoint(i, points[i].data());
    }
  });
}

/// The deviators of the symmetric parts of @p tensors into @p deviators (in
/// parallel), with each thread's largest Frobenius norm in @p localMax
/// (over finite deviators) and its count of missing ones (a NaN or Inf
/// component) in @p localMissing. With @p deviators empty only the largest
/// norm and the count are computed.
void FillDeviators(vtkDataArray* tensors, UninitializedLargeVector<std::array<double, 6>>& deviators,
  vtkSMPThreadLocal<double>& localMax, vtkSMPThreadLocal<vtkIdType>& localMissing)
{
  const int nc = tensors->GetNumberOfComponents();
  const bool store = !deviators.empty();
  auto fill = [&](auto* array) {
    const auto range = vtk::DataArrayTupleRange(array);
    vtkSMPTools::For(0, tensors->GetNumberOfTuples(), [&](vtkIdType begin, vtkIdType end) {
      double c[9];
      double& m = localMax.Local();
      for (vtkIdType i = begin; i < end; ++i)
      {
        const auto tuple = range[i];
        std::copy(tuple.begin(), tuple.end(), c);
        const Matrix3 d = TetrahedralMesh::DeviatorMatrix(c, nc);
        if (store)
        {
          deviators[i] = TetrahedralMesh::Pack(d);
        }
        const double norm = d.norm();
        if (std::isfinite(norm))
        {
          m = std::max(m, norm);
        }
        else
        {
          ++localMissing.Local();
        }
      }
    });
  };
  if (auto* d = vtkDoubleArray::FastDownCast(tensors))
  {
    fill(d);
  }
  else if (auto* f = vtkFloatArray::FastDownCast(tensors))
  {
    fill(f);
  }
  else
  {
    fill(tensors);
  }
}

/// The faces of the linear 3D cells, as vertex cycles (-1: a triangle).
struct CellFaces
{
  int Count;
  int Corners;
  int Face[6][4];
};
const CellFaces* FacesOf(int type)
{
  static const CellFaces hexahedron = { 6, 8,
    { { 0, 4, 7, 3 }, { 1, 2, 6, 5 }, { 0, 1, 5, 4 }, { 3, 7, 6, 2 }, { 0, 3, 2, 1 }, { 4, 5, 6, 7 } } };
  static const CellFaces voxel = { 6, 8,
    { { 0, 2, 6, 4 }, { 1, 3, 7, 5 }, { 0, 1, 5, 4 }, { 2, 3, 7, 6 }, { 0, 1, 3, 2 }, { 4, 5, 7, 6 } } };
  static const CellFaces wedge = { 5, 6,
    { { 0, 1, 2, -1 }, { 3, 4, 5, -1 }, { 0, 1, 4, 3 }, { 1, 2, 5, 4 }, { 2, 0, 3, 5 } } };
  static const CellFaces pyramid = { 5, 5,
    { { 0, 1, 2, 3 }, { 0, 1, 4, -1 }, { 1, 2, 4, -1 }, { 2, 3, 4, -1 }, { 3, 0, 4, -1 } } };
  switch (type)
  {
    case VTK_HEXAHEDRON:
      return &hexahedron;
    case VTK_VOXEL:
      return &voxel;
    case VTK_WEDGE:
      return &wedge;
    case VTK_PYRAMID:
      return &pyramid;
    default:
      return nullptr;
  }
}

/**
 * Tetrahedra of a grid of linear cells (tetrahedra, hexahedra, voxels,
 * wedges, pyramids; only their corner points are used, as VTK's linear cells
 * do): tetrahedra as they are; every other cell is split into the tetrahedra
 * joining its centroid (a new point, tensor the mean of the corners) to its
 * faces, quadrilaterals cut along the diagonal through their corner that is
 * first in the lexicographic order of the positions. The cut depends only on
 * the face, so neighbouring cells (also on other pieces) agree. False (and
 * nothing done) when another cell type is present.
 */
bool SplitLinearCells(vtkUnstructuredGrid* grid, vtkDataArray* tensors, TetrahedralMesh& mesh)
{
  vtkUnsignedCharArray* types = grid->GetDistinctCellTypesArray();
  for (vtkIdType i = 0; i < types->GetNumberOfTuples(); ++i)
  {
    if (types->GetValue(i) != VTK_TETRA && !FacesOf(types->GetValue(i)))
    {
      return false;
    }
  }
  const vtkIdType n = grid->GetNumberOfPoints();
  const int nc = tensors->GetNumberOfComponents();
  vtkNew<vtkDoubleArray> extended; // input tensors, then the centroids'
  extended->SetNumberOfComponents(nc);
  extended->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double c[9];
    tensors->GetTuple(i, c);
    extended->SetTypedTuple(i, c);
  }
  std::vector<Vector3> points(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    grid->GetPoint(i, points[i].data());
  }
  auto before = [&](vtkIdType a, vtkIdType b) {
    return std::lexicographical_compare(
      points[a].data(), points[a].data() + 3, points[b].data(), points[b].data() + 3);
  };
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < grid->GetNumberOfCells(); ++cell)
  {
    grid->GetCellPoints(cell, ids);
    const int type = grid->GetCellType(cell);
    if (type == VTK_TETRA)
    {
      for (int v = 0; v < 4; ++v)
      {
        mesh.Connectivity.push_back(ids->GetId(v));
      }
      mesh.TetToCell.push_back(cell);
      continue;
    }
    const CellFaces* faces = FacesOf(type);
    const vtkIdType centroid = static_cast<vtkIdType>(points.size());
    Vector3 x = Vector3::Zero();
    double mean[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 0 };
    for (int v = 0; v < faces->Corners; ++v)
    {
      const vtkIdType id = ids->GetId(v);
      x += points[id];
      double c[9];
      tensors->GetTuple(id, c);
      for (int k = 0; k < nc; ++k)
      {
        mean[k] += c[k] / faces->Corners;
      }
    }
    points.push_back(x / faces->Corners);
    extended->InsertNextTypedTuple(mean);
    auto tet = [&](vtkIdType a, vtkIdType b, vtkIdType c) {
      mesh.Connectivity.insert(mesh.Connectivity.end(), { a, b, c, centroid });
      mesh.TetToCell.push_back(cell);
    };
    for (int f = 0; f < faces->Count; ++f)
    {
      const int* q = faces->Face[f];
      const vtkIdType a = ids->GetId(q[0]), b = ids->GetId(q[1]), c = ids->GetId(q[2]);
      if (q[3] < 0)
      {
        tet(a, b, c);
        continue;
      }
      const vtkIdType d = ids->GetId(q[3]);
      vtkIdType first = a;
      for (vtkIdType v : { b, c, d })
      {
        first = before(v, first) ? v : first;
      }
      if (first == a || first == c)
      {
        tet(a, b, c);
        tet(a, c, d);
      }
      else
      {
        tet(b, c, d);
        tet(b, d, a);
      }
    }
  }
  mesh.NumberOfTets = static_cast<vtkIdType>(mesh.TetToCell.size());
  mesh.Points = std::move(points);
  mesh.TensorArray = extended;
  return true;
}
} // namespace

std::string BuildTetrahedralMesh(
  vtkDataSet* input, vtkDataArray* tensors, TetrahedralMesh& mesh, bool storeDeviators)
{
  int extent[6] = { 0, -1, 0, -1, 0, -1 };
  bool structured = false;
  if (auto* image = vtkImageData::SafeDownCast(input))
  {
    image->GetExtent(extent);
    structured = true;
  }
  else if (auto* rect = vtkRectilinearGrid::SafeDownCast(input))
  {
    rect->GetExtent(extent);
    structured = true;
  }
  else if (auto* sgrid = vtkStructuredGrid::SafeDownCast(input))
  {
    sgrid->GetExtent(extent);
    structured = true;
  }
  vtkDataSet* geometry = input;
  vtkDataArray* meshTensors = tensors;
  vtkSmartPointer<vtkUnstructuredGrid> tetrahedralized;
  if (structured)
  {
    mesh.Structured = true;
    for (int a = 0; a < 3; ++a)
    {
      mesh.Dims[a] = extent[2 * a + 1] - extent[2 * a] + 1;
      mesh.Origin[a] = extent[2 * a];
    }
    mesh.NumberOfTets = 6 * (mesh.Dims[0] - 1) * (mesh.Dims[1] - 1) * (mesh.Dims[2] - 1);
  }
  else
  {
    auto* grid = vtkUnstructuredGrid::SafeDownCast(input);
    bool allTets = grid != nullptr;
    if (grid)
    {
      vtkUnsignedCharArray* types = grid->GetDistinctCellTypesArray();
      for (vtkIdType i = 0; i < types->GetNumberOfTuples(); ++i)
      {
        allTets = allTets && types->GetValue(i) == VTK_TETRA;
      }
    }
    const bool split = !allTets && grid && SplitLinearCells(grid, tensors, mesh);
    if (!allTets && !split)
    {
      vtkSmartPointer<vtkDataSet> copy = vtk::TakeSmartPointer(input->NewInstance());
      copy->CopyStructure(input);
      vtkSmartPointer<vtkDataArray> named = vtk::TakeSmartPointer(tensors->NewInstance());
      named->ShallowCopy(tensors);
      named->SetName("vtkDegenerateCurves_Tensor");
      copy->GetPointData()->AddArray(named);
      vtkNew<vtkDataSetTriangleFilter> tetrahedralize;
      tetrahedralize->SetInputData(copy);
      tetrahedralize->TetrahedraOnlyOn();
      tetrahedralize->Update();
      tetrahedralized = tetrahedralize->GetOutput();
      grid = tetrahedralized;
      meshTensors = grid->GetPointData()->GetArray("vtkDegenerateCurves_Tensor");
      if (!meshTensors)
      {
        return "tetrahedralization lost the tensor array";
      }
    }
    mesh.Grid = grid;
    geometry = grid;
  }
  if (mesh.Grid && mesh.TetToCell.empty())
  {
    vtkUnstructuredGrid* grid = mesh.Grid;
    mesh.NumberOfTets = grid->GetNumberOfCells();
    mesh.Connectivity.resize(4 * mesh.NumberOfTets);
    vtkDataArray* connectivity = grid->GetCells()->GetConnectivityArray();
    vtkSMPTools::For(0, 4 * mesh.NumberOfTets, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        mesh.Connectivity[i] = static_cast<vtkIdType>(connectivity->GetComponent(i, 0));
      }
    });
  }

  // Cells another piece owns (ghosts) are skipped; tetrahedra map to the
  // cells of `geometry` (TetMesh::Cell).
  if (vtkUnsignedCharArray* ghosts = geometry->GetCellGhostArray())
  {
    mesh.SkipCell.resize(geometry->GetNumberOfCells());
    for (vtkIdType c = 0; c < geometry->GetNumberOfCells(); ++c)
    {
      mesh.SkipCell[c] = (ghosts->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL) ? 1 : 0;
    }
  }

  if (!mesh.TensorArray)
  {
    mesh.TensorArray = meshTensors;
    FillPoints(geometry, mesh);
  } // else: SplitLinearCells set both, with the cells' centroids appended
  if (storeDeviators || !mesh.Structured)
  {
    mesh.Deviators.resize(mesh.TensorArray->GetNumberOfTuples());
  }
  vtkSMPThreadLocal<double> localMax(0.0);
  vtkSMPThreadLocal<vtkIdType> localMissing(0);
  FillDeviators(mesh.TensorArray, mesh.Deviators, localMax, localMissing);
  for (double m : localMax)
  {
    mesh.MaxDeviator = std::max(mesh.MaxDeviator, m);
  }
  for (vtkIdType m : localMissing)
  {
    mesh.MissingPoints += m;
  }
  if (mesh.MissingPoints > 0)
  {
    // Missing values (NaN or Inf): the tetrahedra touching them take no part.
    const vtkIdType n = mesh.NumberOfPoints();
    mesh.Missing.assign(n, 0);
    vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const std::array<double, 6> d = mesh.DeviatorAt(i);
        for (double v : d)
        {
          mesh.Missing[i] = mesh.Missing[i] || !std::isfinite(v);
        }
      }
    });
  }
  return {};
}

void TetrahedralMesh::Bounds(Vector3& lo, Vector3& hi) const
{
  const TetrahedralMesh& mesh = *this;
  lo = mesh.Point(0);
  hi = lo;
  auto add = [&](const Vector3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  if (mesh.Points.empty())
  {
    // image data: the corners
    for (int c = 0; c < 8; ++c)
    {
      add(mesh.Point(((c & 1) ? mesh.Dims[0] - 1 : 0) +
        mesh.Dims[0] * (((c & 2) ? mesh.Dims[1] - 1 : 0) + mesh.Dims[1] * ((c & 4) ? mesh.Dims[2] - 1 : 0))));
    }
  }
  for (const Vector3& p : mesh.Points)
  {
    add(p);
  }
}

vtkIdType TetrahedralMesh::NumberOfOwnedTets() const
{
  if (this->SkipCell.empty())
  {
    return this->NumberOfTets;
  }
  vtkIdType owned = 0;
  for (vtkIdType t = 0; t < this->NumberOfTets; ++t)
  {
    owned += this->Skipped(t) ? 0 : 1;
  }
  return owned;
}

double TetrahedralMesh::CellSize(const Vector3& lo, const Vector3& hi, vtkIdType tets)
{
  return (hi - lo).norm() / std::cbrt(std::max(1.0, double(tets) / 6.0));
}

double TetrahedralMesh::CellSize() const
{
  Vector3 lo, hi;
  this->Bounds(lo, hi);
  return CellSize(lo, hi, this->NumberOfTets);
}

void WholeDataScale(const TetrahedralMesh* mesh, bool distributed, double& maxDeviator,
  double& cellSize, Vector3* boxLo, Vector3* boxHi)
{
  maxDeviator = mesh ? mesh->MaxDeviator : 0.0;
  cellSize = mesh ? mesh->CellSize() : 0.0;
  if (!distributed)
  {
    if (mesh && boxLo && boxHi)
    {
      mesh->Bounds(*boxLo, *boxHi);
    }
    return;
  }
  const double none = -std::numeric_limits<double>::infinity();
  double local[7] = { maxDeviator, none, none, none, none, none, none }, global[7];
  long long owned = 0, allOwned = 0;
  if (mesh)
  {
    Vector3 lo, hi;
    mesh->Bounds(lo, hi);
    for (int a = 0; a < 3; ++a)
    {
      local[1 + a] = -lo[a];
      local[4 + a] = hi[a];
    }
    owned = mesh->NumberOfOwnedTets();
  }
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  controller->AllReduce(local, global, 7, vtkCommunicator::MAX_OP);
  controller->AllReduce(&owned, &allOwned, 1, vtkCommunicator::SUM_OP);
  maxDeviator = global[0];
  const Vector3 lo(-global[1], -global[2], -global[3]), hi(global[4], global[5], global[6]);
  cellSize = TetrahedralMesh::CellSize(lo, hi, static_cast<vtkIdType>(allOwned));
  if (boxLo && boxHi)
  {
    *boxLo = lo;
    *boxHi = hi;
  }
}

} // namespace tensorscope

namespace tensorscope
{

TetrahedralField::TetrahedralField(const TetrahedralMesh& mesh)
  : Mesh(mesh)
{
  if (mesh.NumberOfTets == 0)
  {
    return;
  }
  if (mesh.Structured && mesh.Points.empty())
  {
    this->Image = true;
    this->InverseAxes = mesh.ImageAxes.inverse();
    return;
  }
  Vector3 hi;
  mesh.Bounds(this->Lo, hi);
  const Vector3 extent = (hi - this->Lo).cwiseMax(Vector3::Constant(1e-300));
  // About one tetrahedron per grid cell.
  this->Step = std::cbrt(extent.prod() / double(mesh.NumberOfTets)) * 1.5;
  if (!(this->Step > 0.0) || !std::isfinite(this->Step))
  {
    this->Step = extent.maxCoeff();
  }
  for (int a = 0; a < 3; ++a)
  {
    this->Size[a] = std::clamp<long long>(
      static_cast<long long>(std::ceil(extent[a] / this->Step)), 1, 1 << 20);
  }
  const long long cells = this->Size[0] * this->Size[1] * this->Size[2];
  auto range = [&](vtkIdType t, long long lo[3], long long up[3]) {
    vtkIdType ids[4];
    mesh.Tet(t, ids);
    Vector3 a = mesh.Point(ids[0]), b = a;
    for (int v = 1; v < 4; ++v)
    {
      a = a.cwiseMin(mesh.Point(ids[v]));
      b = b.cwiseMax(mesh.Point(ids[v]));
    }
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::clamp<long long>(
        static_cast<long long>(std::floor((a[k] - this->Lo[k]) / this->Step)), 0, this->Size[k] - 1);
      up[k] = std::clamp<long long>(
        static_cast<long long>(std::floor((b[k] - this->Lo[k]) / this->Step)), 0, this->Size[k] - 1);
    }
  };
  this->Start.assign(cells + 1, 0);
  for (int pass = 0; pass < 2; ++pass)
  {
    std::vector<long long> fill;
    if (pass == 1)
    {
      for (long long c = 0; c < cells; ++c)
      {
        this->Start[c + 1] += this->Start[c];
      }
      this->Items.resize(this->Start[cells]);
      fill.assign(this->Start.begin(), this->Start.end() - 1);
    }
    for (vtkIdType t = 0; t < mesh.NumberOfTets; ++t)
    {
      long long lo[3], up[3];
      range(t, lo, up);
      for (long long z = lo[2]; z <= up[2]; ++z)
      {
        for (long long y = lo[1]; y <= up[1]; ++y)
        {
          for (long long x = lo[0]; x <= up[0]; ++x)
          {
            const long long c = x + this->Size[0] * (y + this->Size[1] * z);
            if (pass == 0)
            {
              ++this->Start[c + 1];
            }
            else
            {
              this->Items[fill[c]++] = t;
            }
          }
        }
      }
    }
  }
}

vtkIdType TetrahedralField::Locate(const Vector3& x, double weights[4]) const
{
  const TetrahedralMesh& mesh = this->Mesh;
  if (mesh.NumberOfTets == 0)
  {
    return -1;
  }
  constexpr double slack = 1e-9;
  if (this->Image)
  {
    // Index coordinates; the voxel and, from the order of the fractions,
    // the Kuhn tetrahedron along the path 0 -> e_p0 -> e_p0 + e_p1 -> (1,1,1)
    // (TetrahedralMesh::Tet's numbering).
    const Vector3 u = this->InverseAxes * (x - mesh.ImageOrigin);
    vtkIdType corner[3];
    double f[3];
    for (int a = 0; a < 3; ++a)
    {
      const double top = double(mesh.Dims[a] - 1);
      if (!(u[a] >= -slack && u[a] <= top + slack) || mesh.Dims[a] < 2)
      {
        return -1;
      }
      corner[a] = std::clamp<vtkIdType>(static_cast<vtkIdType>(std::floor(u[a])), 0, mesh.Dims[a] - 2);
      f[a] = std::clamp(u[a] - double(corner[a]), 0.0, 1.0);
    }
    int p[3] = { 0, 1, 2 };
    std::sort(p, p + 3, [&](int a, int b) { return f[a] > f[b] || (f[a] == f[b] && a < b); });
    static const int permutations[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 },
      { 2, 0, 1 }, { 2, 1, 0 } };
    int which = 0;
    for (int k = 0; k < 6; ++k)
    {
      if (permutations[k][0] == p[0] && permutations[k][1] == p[1])
      {
        which = k;
      }
    }
    if (weights)
    {
      weights[0] = 1.0 - f[p[0]];
      weights[1] = f[p[0]] - f[p[1]];
      weights[2] = f[p[1]] - f[p[2]];
      weights[3] = f[p[2]];
    }
    const vtkIdType cx = mesh.Dims[0] - 1, cy = mesh.Dims[1] - 1;
    return 6 * (corner[0] + cx * (corner[1] + cy * corner[2])) + which;
  }
  long long cell[3];
  for (int k = 0; k < 3; ++k)
  {
    const double c = std::floor((x[k] - this->Lo[k]) / this->Step);
    if (!(c >= -1.0 && c <= double(this->Size[k])))
    {
      return -1;
    }
    cell[k] = std::clamp<long long>(static_cast<long long>(c), 0, this->Size[k] - 1);
  }
  const long long c = cell[0] + this->Size[0] * (cell[1] + this->Size[1] * cell[2]);
  for (long long i = this->Start[c]; i < this->Start[c + 1]; ++i)
  {
    vtkIdType ids[4];
    mesh.Tet(this->Items[i], ids);
    const Vector3 p0 = mesh.Point(ids[0]);
    Matrix3 m;
    for (int v = 0; v < 3; ++v)
    {
      m.col(v) = mesh.Point(ids[v + 1]) - p0;
    }
    if (!(std::abs(m.determinant()) > 0.0))
    {
      continue;
    }
    const Vector3 b = Eigen::PartialPivLU<Matrix3>(m).solve(x - p0);
    if (b.minCoeff() < -slack || b.sum() > 1.0 + slack)
    {
      continue;
    }
    if (weights)
    {
      weights[0] = 1.0 - b.sum();
      weights[1] = b[0];
      weights[2] = b[1];
      weights[3] = b[2];
    }
    return this->Items[i];
  }
  return -1;
}

bool TetrahedralField::Deviator(const Vector3& x, Matrix3& deviator) const
{
  double w[4];
  const vtkIdType t = this->Locate(x, w);
  if (t < 0 || this->Mesh.TetMissing(t))
  {
    return false;
  }
  vtkIdType ids[4];
  this->Mesh.Tet(t, ids);
  deviator = w[0] * this->Mesh.Deviator(ids[0]);
  for (int v = 1; v < 4; ++v)
  {
    deviator += w[v] * this->Mesh.Deviator(ids[v]);
  }
  return true;
}

} // namespace tensorscope
