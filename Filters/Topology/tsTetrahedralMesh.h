/**
 * @file tsTetrahedralMesh.h
 * @brief (private to TensorScope::FiltersTopology) The piecewise-linear
 * tetrahedral view of a data set with a tensor point array, shared by the
 * surface filters (vtkNeutralSurface).
 *
 * Structured data (images, rectilinear and structured grids) is split
 * implicitly: every voxel into the six tetrahedra of the Kuhn (Freudenthal)
 * triangulation around its main diagonal, which is translation invariant, so
 * neighbouring voxels and neighbouring pieces of a distributed grid share
 * their faces exactly. Unstructured tetrahedral grids are used as they are;
 * other data sets are tetrahedralized by vtkDataSetTriangleFilter. Cells
 * marked as duplicate ghosts are flagged so that a piece skips what another
 * piece owns. (vtkDegenerateCurves has the same split inline.)
 */
#ifndef tsTetrahedralMesh_h
#define tsTetrahedralMesh_h

#include "tsSymmetricTensor.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkDataSet;
class vtkInformationVector;
class vtkUnstructuredGrid;

namespace tensorscope
{

struct TetrahedralMesh
{
  vtkSmartPointer<vtkUnstructuredGrid> Grid; ///< explicit tetrahedra (unstructured input)
  std::vector<vtkIdType> Connectivity;
  bool Structured = false; ///< implicit Kuhn tetrahedra of a structured grid
  vtkIdType Dims[3] = { 0, 0, 0 };

  vtkIdType NumberOfTets = 0;
  std::vector<Vector3> Points;
  std::vector<Matrix3> Tensors;        ///< symmetric part of the input tensors
  std::vector<unsigned char> SkipCell; ///< per input cell: a ghost another piece owns

  /// The 4 point ids of tetrahedron @p t.
  void Tet(vtkIdType t, vtkIdType ids[4]) const
  {
    if (!this->Structured)
    {
      for (int v = 0; v < 4; ++v)
      {
        ids[v] = this->Connectivity[4 * t + v];
      }
      return;
    }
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

  /// The input cell a tetrahedron comes from.
  vtkIdType Cell(vtkIdType t) const { return this->Structured ? t / 6 : t; }

  /// True when tetrahedron @p t belongs to a ghost cell.
  bool Skipped(vtkIdType t) const { return !this->SkipCell.empty() && this->SkipCell[this->Cell(t)]; }

  /// A typical edge length (bounding-box diagonal over the cube root of the voxel count).
  double CellSize() const;
};

/// Builds the tetrahedral view of @p input with the (9- or 6-component) point
/// tensors @p tensors. Returns an error message, or an empty string.
std::string BuildTetrahedralMesh(vtkDataSet* input, vtkDataArray* tensors, TetrahedralMesh& mesh);

/**
 * The checks of a tensor-field filter's input (tsFilterSupport.h): a
 * non-empty volumetric data set with a finite 9- or 6-component point tensor
 * array (input array 0 of @p self). An empty piece of a distributed data set
 * passes when @p emptyPieceAllowed. Sets @p tensors and @p name; returns an
 * error message or an empty string.
 */
std::string CheckTensorInput(vtkAlgorithm* self, vtkDataArray* selected, int association,
  vtkDataSet* input, bool emptyPieceAllowed, vtkDataArray*& tensors, std::string& name);

/// True when the pipeline asks for one of several pieces under an MPI
/// controller with several processes (a serial pipeline inside an MPI program
/// must not enter collectives).
bool IsDistributed(vtkInformationVector* outputVector);

} // namespace tensorscope

#endif
