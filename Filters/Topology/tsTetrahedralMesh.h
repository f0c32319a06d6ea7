/**
 * @file tsTetrahedralMesh.h
 * @brief (private to TensorScope::FiltersTopology) The piecewise-linear
 * tetrahedral view of a data set with a tensor point array, shared by
 * vtkDegenerateCurves and vtkNeutralSurface.
 */
#ifndef tsTetrahedralMesh_h
#define tsTetrahedralMesh_h

#include "tsHugePages.h"
#include "tsSymmetricTensor.h"

#include "vtkDataArray.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"
#include "vtkUnstructuredGrid.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

class vtkDataSet;

namespace tensorscope
{

/**
 * The tetrahedra the field is interpolated on. Structured data (images,
 * rectilinear and structured grids) is split implicitly: every voxel into the
 * six tetrahedra of the Kuhn (Freudenthal) triangulation around its main
 * diagonal, which is translation invariant, so neighbouring voxels and
 * neighbouring pieces of a distributed grid share their faces exactly.
 * Unstructured tetrahedral grids are used as they are; linear hexahedra,
 * voxels, wedges and pyramids are split about their centroids (quadrilateral
 * faces cut by a rule that depends only on the face); other data sets are
 * tetrahedralized by vtkDataSetTriangleFilter.
 */
struct TetrahedralMesh
{
  // explicit tetrahedra
  vtkSmartPointer<vtkUnstructuredGrid> Grid;
  std::vector<vtkIdType> Connectivity;
  // implicit (structured) tetrahedra
  bool Structured = false;
  vtkIdType Dims[3] = { 0, 0, 0 };
  vtkIdType Origin[3] = { 0, 0, 0 }; // global index of the first point (extent minimum)

  vtkIdType NumberOfTets = 0;
  std::vector<Vector3> Points; // empty for image data (computed by Point)
  /// xx yy zz xy xz yz: what topology is computed on (huge pages; resize()
  /// leaves it unwritten for FillDeviators)
  UninitializedLargeVector<std::array<double, 6>> Deviators;
  // image data: point = ImageOrigin + ImageAxes * index
  Vector3 ImageOrigin = Vector3::Zero();
  Matrix3 ImageAxes = Matrix3::Identity();

  Vector3 Point(vtkIdType id) const
  {
    if (!this->Points.empty())
    {
      return this->Points[id];
    }
    const Vector3 ijk(double(id % this->Dims[0]), double((id / this->Dims[0]) % this->Dims[1]),
      double(id / (this->Dims[0] * this->Dims[1])));
    return this->ImageOrigin + this->ImageAxes * ijk;
  }
  Matrix3 Deviator(vtkIdType id) const
  {
    const std::array<double, 6> d = this->DeviatorAt(id);
    const double* c = d.data();
    Matrix3 m;
    m << c[0], c[3], c[4], c[3], c[1], c[5], c[4], c[5], c[2];
    return m;
  }
  /// The deviator of the symmetric part of tensor components @p c (9 or 6 of
  /// them, @p nc) as xx yy zz xy xz yz.
  static std::array<double, 6> DeviatorOfComponents(const double* c, int nc)
  {
    return Pack(DeviatorMatrix(c, nc));
  }
  static Matrix3 DeviatorMatrix(const double* c, int nc)
  {
    return tensorscope::Deviator(SymmetricPart(TensorFromComponents(c, nc)));
  }
  static std::array<double, 6> Pack(const Matrix3& d)
  {
    return { d(0, 0), d(1, 1), d(2, 2), d(0, 1), d(0, 2), d(1, 2) };
  }
  /// The deviator at point @p id: stored, or computed from the tensors when
  /// the mesh was built without stored deviators.
  std::array<double, 6> DeviatorAt(vtkIdType id) const
  {
    if (!this->Deviators.empty())
    {
      return this->Deviators[id];
    }
    double c[9];
    this->TensorArray->GetTuple(id, c);
    return DeviatorOfComponents(c, this->TensorArray->GetNumberOfComponents());
  }
  vtkSmartPointer<vtkDataArray> TensorArray; // the input tensors on Points
  std::vector<unsigned char> SkipCell; // per input cell: ghost (another piece owns it)
  /// Per mesh point: 1 where the tensor is missing (a NaN or Inf component);
  /// empty when none is. Tetrahedra with a missing vertex take no part.
  std::vector<unsigned char> Missing;
  vtkIdType MissingPoints = 0;
  double MaxDeviator = 0.0; ///< over the points that are not missing

  /// True when a vertex of tetrahedron @p t is missing.
  bool TetMissing(vtkIdType t) const
  {
    if (this->Missing.empty())
    {
      return false;
    }
    vtkIdType ids[4];
    this->Tet(t, ids);
    return this->Missing[ids[0]] || this->Missing[ids[1]] || this->Missing[ids[2]] ||
      this->Missing[ids[3]];
  }

  void Tet(vtkIdType t, vtkIdType ids[4]) const
  {
    if (!this->Structured)
    {
      std::copy_n(this->Connectivity.data() + 4 * t, 4, ids);
      return;
    }
    // Kuhn triangulation: permutation p of the axes; the path 0 -> e_p0 ->
    // e_p0 + e_p1 -> (1,1,1) through the voxel.
    static const int permutations[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 },
      { 2, 0, 1 }, { 2, 1, 0 } };
    const vtkIdType voxel = t / 6;
    const int* p = permutations[t % 6];
    const vtkIdType cx = this->Dims[0] - 1, cy = this->Dims[1] - 1;
    vtkIdType ijk[3] = { voxel % cx, (voxel / cx) % cy, voxel / (cx * cy) };
    auto id = [&](const vtkIdType* c) { return c[0] + this->Dims[0] * (c[1] + this->Dims[1] * c[2]); };
    ids[0] = id(ijk);
    for (int step = 0; step < 3; ++step)
    {
      ++ijk[p[step]];
      ids[step + 1] = id(ijk);
    }
  }

  /// The symmetric part of the input tensor at point @p id.
  Matrix3 Tensor(vtkIdType id) const
  {
    double c[9];
    this->TensorArray->GetTuple(id, c);
    return SymmetricPart(
      TensorFromComponents(c, this->TensorArray->GetNumberOfComponents()));
  }

  /// Structured: the first point of voxel @p v, and the offset of its corner
  /// @p c (bits: +x, +y, +z) from it.
  vtkIdType VoxelOrigin(vtkIdType v) const
  {
    const vtkIdType cx = this->Dims[0] - 1, cy = this->Dims[1] - 1;
    return v % cx + this->Dims[0] * ((v / cx) % cy + this->Dims[1] * (v / (cx * cy)));
  }
  vtkIdType CornerOffset(int c) const
  {
    return (c & 1) + this->Dims[0] * (((c >> 1) & 1) + this->Dims[1] * ((c >> 2) & 1));
  }

  /// The input cell a tetrahedron comes from (for ghost skipping).
  vtkIdType Cell(vtkIdType t) const
  {
    return this->Structured ? t / 6 : (this->TetToCell.empty() ? t : this->TetToCell[t]);
  }
  std::vector<vtkIdType> TetToCell; // explicit tetrahedra of split cells

  /// True when tetrahedron @p t belongs to a ghost cell (another piece owns it).
  bool Skipped(vtkIdType t) const { return !this->SkipCell.empty() && this->SkipCell[this->Cell(t)]; }

  /// Points of the mesh (the input's, then the centroids of split cells).
  vtkIdType NumberOfPoints() const
  {
    return this->TensorArray ? this->TensorArray->GetNumberOfTuples() : 0;
  }

  /// A typical edge length: the bounding-box diagonal over the cube root of
  /// the voxel count (tetrahedra / 6).
  double CellSize() const;
  /// The same for a box and a number of tetrahedra (of a whole distributed data set).
  static double CellSize(const Vector3& lo, const Vector3& hi, vtkIdType tets);
  /// The bounding box of the points.
  void Bounds(Vector3& lo, Vector3& hi) const;
  /// Tetrahedra not in ghost cells.
  vtkIdType NumberOfOwnedTets() const;

  /// A key of a point that is the same on every piece of a distributed grid.
  std::int64_t GlobalKey(vtkIdType id) const
  {
    if (!this->Structured)
    {
      return id;
    }
    const vtkIdType i = id % this->Dims[0], j = (id / this->Dims[0]) % this->Dims[1],
                    k = id / (this->Dims[0] * this->Dims[1]);
    // Wide enough for any grid that fits in memory.
    return ((k + this->Origin[2]) * 2097152 + (j + this->Origin[1])) * 2097152 + (i + this->Origin[0]);
  }
};

/**
 * The piecewise-linear deviator field of a TetrahedralMesh at any point (for
 * probes off the mesh's vertices, e.g. the circles of a curve's robustness,
 * tsCurveSignificance.h): on image data through the point's voxel and its
 * Kuhn tetrahedron, in constant time; on other meshes through a uniform grid
 * of the tetrahedra's bounding boxes. Ghost tetrahedra are included (a piece
 * sees its ghost layers' field). Thread-safe once built; the mesh must
 * outlive it.
 */
class TetrahedralField
{
public:
  explicit TetrahedralField(const TetrahedralMesh& mesh);
  /// The deviator at @p x; false where no tetrahedron of the mesh holds it.
  bool Deviator(const Vector3& x, Matrix3& deviator) const;
  /// The tetrahedron holding @p x (the first found: on a face either one), or
  /// -1; @p weights (optional) its barycentric weights of x.
  vtkIdType Locate(const Vector3& x, double weights[4] = nullptr) const;

private:
  const TetrahedralMesh& Mesh;
  bool Image = false;
  Matrix3 InverseAxes = Matrix3::Identity();
  // The grid of other meshes: cell c holds Items[Start[c]..Start[c + 1]).
  Vector3 Lo = Vector3::Zero();
  double Step = 1.0;
  long long Size[3] = { 0, 0, 0 };
  std::vector<long long> Start;
  std::vector<vtkIdType> Items;
};

/**
 * Builds the tetrahedral view of @p input with the (9- or 6-component) point
 * tensors @p tensors: points, deviators, ghost flags and the largest
 * deviator norm (the tensors themselves are read through Tensor()). Returns
 * an error message, or an empty string. With @p storeDeviators false a
 * structured mesh keeps no Deviators array (DeviatorAt computes them): for
 * callers that read each deviator a few times only, where 48 bytes a point
 * of fresh memory cost more than the arithmetic.
 */
std::string BuildTetrahedralMesh(
  vtkDataSet* input, vtkDataArray* tensors, TetrahedralMesh& mesh, bool storeDeviators = true);

/**
 * The largest deviator norm and the cell size (TetrahedralMesh::CellSize) of
 * the whole data set: those of @p mesh, or, when @p distributed, reduced over
 * all pieces (their box and their owned tetrahedra), so that every piece gets
 * what one process computes for the whole. @p mesh is null on an empty
 * piece. Collective when distributed. @p lo, @p hi (optional) receive the
 * whole data set's bounding box.
 */
void WholeDataScale(const TetrahedralMesh* mesh, bool distributed, double& maxDeviator,
  double& cellSize, Vector3* lo = nullptr, Vector3* hi = nullptr);

} // namespace tensorscope

#endif
