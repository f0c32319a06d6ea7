/**
 * @class   vtkNeutralSurface
 * @brief   the neutral surface of a 3D symmetric tensor field: where its
 *          deviator's medium eigenvalue vanishes
 *
 * vtkNeutralSurface extracts the neutral surface of a tensor field (9- or
 * 6-component point array, chosen with SetInputArrayToProcess; default the
 * active point tensors): the set where the deviator A is neutral, i.e. its
 * medium eigenvalue is zero, equivalently det(A) = 0 (thesis 2.2.1, 6.1.1).
 * It separates the linear region (det A > 0, mode > 0) from the planar one
 * (det A < 0, mode < 0). The field is interpolated piecewise linearly on
 * tetrahedra (structured grids split implicitly into 6 Kuhn tetrahedra per
 * voxel, other cells tetrahedralized), where det(A) is a cubic.
 *
 * Method: a tetrahedron is culled by a Weyl bound on its centroid deviator
 * and then by the signs of the 20 Bernstein-Bezier coefficients of the cubic;
 * the others are subdivided (the 8-child midpoint split) where the A-patch
 * test finds a piece that may hold more than a single sheet, from
 * SubdivisionLevel (0: the cells) up to MaximumSubdivisionLevel, and the
 * cubic's zero set is extracted by marching tetrahedra with every crossing
 * solved on the exact cubic along its edge; then triangle edges whose
 * midpoints are farther than RefinementTolerance from the exact surface are
 * split at their projection onto it, adaptively (tsNeutralSurface.h). A
 * tetrahedron where that projection cannot follow the surface within a face
 * (the surface leaves the face between two of its points, as a cylinder
 * through grid lines does) is extracted again one level finer. Points on
 * shared faces are computed from the face's data alone, so the surface is
 * crack-free and merged exactly; output vertices lie on the exact surface,
 * and with the defaults the triangles stay within 0.75% of a cell of it on
 * the closed-form fields of the tests (curvature radii of 5 cells).
 *
 * Output (vtkPolyData, triangles oriented so that their normals point to the
 * linear side). Point data: "Tensor" (the interpolated symmetric tensor),
 * "Trace", "Magnitude" (Frobenius norm), "Determinant" (det T), "Mode"
 * (eq. 2.18, about 0 on the surface), "DeviatorMagnitude",
 * "LinearDirection" (the unit gradient of det(A): it points to the linear
 * side, the planar side is behind it) and, with ComputeNormals, "Normals"
 * (area-weighted, towards the linear side). "Trace" is the active scalar.
 * Field data: "Tetrahedra", "CulledTetrahedra", "AdaptiveTetrahedra"
 * (subdivided beyond SubdivisionLevel), "UncertifiedTetrahedra" (left at
 * their base level with sub-tetrahedra not certified single-sheeted),
 * "RaisedTetrahedra" (one level finer for the refinement, or because they
 * could not follow a finer neighbour's face curve) and "ChainMismatches"
 * (face curves of a finer neighbour that the coarser side could not follow,
 * left after raising; 0 unless something is wrong).
 *
 * A field whose deviator is neutral everywhere (e.g. the rate of strain of a
 * planar flow) has no neutral surface but a neutral volume: the filter warns
 * and outputs nothing. Composite inputs are processed block by block; ghost
 * cells are skipped (two ghost layers are requested, for the levels of the
 * adaptive subdivision across piece boundaries), so distributed pieces give
 * the serial surface.
 *
 * @warning Bad input (no tensor array, a wrong component count, NaN/Inf
 * tensors, an empty or 2D data set) is rejected with an error.
 *
 * @sa vtkTracelessSurface vtkDegenerateCurves vtkTensorInvariants
 */
#ifndef vtkNeutralSurface_h
#define vtkNeutralSurface_h

#include "TensorScopeFiltersTopologyModule.h"
#include "vtkPolyDataAlgorithm.h"

class TENSORSCOPEFILTERSTOPOLOGY_EXPORT vtkNeutralSurface : public vtkPolyDataAlgorithm
{
public:
  static vtkNeutralSurface* New();
  vtkTypeMacro(vtkNeutralSurface, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Rounds of regular midpoint subdivision of each tetrahedron the surface
   * crosses before marching (each edge split into 2^SubdivisionLevel): the
   * least level of every tetrahedron. Alone (MaximumSubdivisionLevel not
   * above it) it sets the smallest feature whose topology is resolved:
   * sheets and loops that cross no lattice edge of a tetrahedron are
   * missed; the adaptive subdivision below raises it where that may happen.
   * 0 is marching tetrahedra on the input cells, and with the adaptive
   * subdivision the A-patch method of the thesis (subdivide only where a
   * piece is not certified single-sheeted). The geometric accuracy is left
   * to the adaptive refinement below. Default 0 (1 gives about twice the
   * triangles for a little more accuracy, and follows surfaces that leave a
   * face between two of its points without the raised level).
   */
  vtkSetClampMacro(SubdivisionLevel, int, 0, 4);
  vtkGetMacro(SubdivisionLevel, int);
  ///@}

  ///@{
  /**
   * Adaptive A-patch subdivision (thesis 6.1.1, after Luk): a tetrahedron
   * one or two of whose sub-tetrahedra at SubdivisionLevel are not certified
   * empty or a single sheet (by the A-patch sign conditions on their 20
   * Bernstein-Bezier coefficients, or by monotonicity along a direction; what
   * they may hold: several sheets, a sheet cutting an edge twice, a small
   * closed piece) is subdivided further, to the first level up to this one at
   * which all its sub-tetrahedra are certified. Its faces and edges take the
   * finest level of the tetrahedra around them, and the coarser side follows
   * the finer side's curve on a shared face, so the surface stays
   * crack-free. A tetrahedron that no level certifies (near an isotropic
   * point, in a nearly neutral region), and a finer one beside it, keeps
   * its base level; field data "UncertifiedTetrahedra" counts them. The base
   * level is SubdivisionLevel, one more for a certified tetrahedron whose
   * refinement cannot split a triangle edge whose midpoint is farther than
   * the tolerance from the surface (the surface leaves the face between the
   * edge's ends) and for a coarser tetrahedron that cannot follow a finer
   * neighbour's face curve (only on degenerate surfaces, where rounding
   * decides signs); those are extracted again, and "RaisedTetrahedra"
   * counts them. A value not above SubdivisionLevel turns it all off.
   * Default 2.
   */
  vtkSetClampMacro(MaximumSubdivisionLevel, int, 0, 4);
  vtkGetMacro(MaximumSubdivisionLevel, int);
  ///@}

  ///@{
  /**
   * Adaptive refinement: a triangle edge whose midpoint is farther than
   * RefinementTolerance x the cell size from the exact cubic surface is split
   * at the midpoint's projection onto it, and its triangles with it, until
   * every edge passes or has been split MaximumRefinementDepth times. Only the
   * curved parts of the surface get small triangles; decisions depend on an
   * edge alone, so the surface stays crack-free and merges exactly. A
   * tolerance or a depth of 0 turns refinement off. Defaults 3e-3 and 4
   * (chord errors below 0.75% of the cell size on a cylinder of radius 5
   * cells and a general cubic, with a fifth to a tenth of regular level 2's
   * triangles).
   */
  vtkSetClampMacro(RefinementTolerance, double, 0.0, 1.0);
  vtkGetMacro(RefinementTolerance, double);
  vtkSetClampMacro(MaximumRefinementDepth, int, 0, 8);
  vtkGetMacro(MaximumRefinementDepth, int);
  ///@}

  ///@{
  /**
   * Compute area-weighted point normals (pointing to the linear side).
   * Default on.
   */
  vtkSetMacro(ComputeNormals, bool);
  vtkGetMacro(ComputeNormals, bool);
  vtkBooleanMacro(ComputeNormals, bool);
  ///@}

  ///@{
  /**
   * The field is reported as neutral everywhere (a warning, empty output)
   * when |mode| (eq. 2.18) stays below this value at every point. Default 1e-6.
   */
  vtkSetClampMacro(NeutralTolerance, double, 0.0, 1.0);
  vtkGetMacro(NeutralTolerance, double);
  ///@}

  ///@{
  /**
   * Tetrahedra whose vertices all have a deviator magnitude below this
   * fraction of the largest over the data (all pieces) are skipped: the
   * surface is kept only where the field is strong enough for its
   * linear/planar type to matter (real flows are neutral somewhere almost
   * everywhere their strain is weak). The surface then ends at holes whose
   * rims are the same on every piece. Default 0 (the whole surface).
   */
  vtkSetClampMacro(MinimumStrength, double, 0.0, 1.0);
  vtkGetMacro(MinimumStrength, double);
  ///@}

protected:
  vtkNeutralSurface();
  ~vtkNeutralSurface() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SubdivisionLevel = 0;
  int MaximumSubdivisionLevel = 2;
  double RefinementTolerance = 3e-3;
  int MaximumRefinementDepth = 4;
  bool ComputeNormals = true;
  double NeutralTolerance = 1e-6;
  double MinimumStrength = 0.0;

private:
  vtkNeutralSurface(const vtkNeutralSurface&) = delete;
  void operator=(const vtkNeutralSurface&) = delete;
};

#endif
