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
 * and the triangles stay within 0.75% of a cell of it on the closed-form
 * fields of the tests (curvature radii of 5 cells) with the default
 * refinement and no triangle budget; the default budget of 4 triangles per
 * crossed tetrahedron limits the cylinder of the tests (4.6 per crossed
 * tetrahedron at full accuracy) to refinement depth 1, 1.6% of a cell.
 *
 * Output (vtkPolyData, triangles oriented so that their normals point to the
 * linear side). Point data: "Tensor" (the interpolated symmetric tensor),
 * "Trace", "Magnitude" (Frobenius norm), "Determinant" (det T), "Mode"
 * (eq. 2.18, about 0 on the surface), "DeviatorMagnitude",
 * "LinearDirection" (the unit gradient of det(A): it points to the linear
 * side, the planar side is behind it) and, with ComputeNormals, "Normals"
 * (area-weighted, towards the linear side). "Trace" is the active scalar.
 * Field data (in parallel the whole data set's): "Tetrahedra",
 * "CulledTetrahedra" (no neutral point, or below MinimumStrength),
 * "MissingTetrahedra" (a vertex with a NaN or Inf tensor: no field there,
 * no surface), "NoiseTetrahedra" (a vertex below the noise threshold, see
 * below), "AdaptiveTetrahedra" (subdivided beyond SubdivisionLevel),
 * "UncertifiedTetrahedra" (left at their base level with sub-tetrahedra not
 * certified single-sheeted), "NoiseLimitedTetrahedra" (not subdivided
 * because their sheet structure is below the noise, see below),
 * "RaisedTetrahedra" (one level finer for the refinement, or because they
 * could not follow a finer neighbour's face curve), "ChainMismatches" (face
 * curves of a finer neighbour that the coarser side could not follow, left
 * after raising; 0 unless something is wrong), "NoiseFloor",
 * "NoiseFloorSource" (0 estimated from the tensors, 1 the input's field
 * data, 2 the property), "SearchThreshold" (the deviator magnitude below
 * which tetrahedra are skipped), "CrossedTetrahedra", "TriangleBudget",
 * "RefinementDepthUsed" and "SubdivisionLevelUsed" (what the triangle
 * budget left of MaximumRefinementDepth and MaximumSubdivisionLevel).
 *
 * Noise. Measured fields carry noise, and below its level the cubic's zero
 * set is the noise's: refinement and subdivision would resolve it into
 * millions of triangles. The filter works with a noise floor e, the typical
 * spectral norm of the noise in the deviator (NoiseFloor: the property, else
 * the input's field data "NoiseFloor" an upstream filter estimated, else
 * estimated from the tensors by tensorscope::EstimateNoise), the same model
 * as vtkDegenerateCurves. (1) Tetrahedra with a vertex whose deviator
 * magnitude is below MinimumSignalToNoise x e are skipped, as the curves
 * skip them (a region of pure noise is then skipped whole: each vertex of it
 * exceeds three noise floors with a probability of 0.1%). (2) The noise moves
 * the surface by about delta = e spread(adj A) / |grad det A| (to first
 * order; e / |grad mu2| on the surface: the distance over which the medium
 * eigenvalue changes by e): an edge is split by the refinement only where
 * its midpoint is farther from the cubic than both RefinementTolerance x
 * the cell size and delta. (3) A (sub-)tetrahedron whose 20 Bernstein-Bezier
 * coefficients are all within what noise of norm e at its vertices can
 * change them by (their sign pattern, which the A-patch test reads, is then
 * the noise's) is not subdivided: "NoiseLimitedTetrahedra", not
 * uncertified. (4) Whatever remains, the output has at most
 * MaximumTrianglesPerTetrahedron triangles per crossed tetrahedron (a
 * warning says what was reduced). tsNeutralSurface.h derives the bounds.
 *
 * Missing values: tensors with a NaN or Inf component are missing (masked
 * regions, measurement gaps); the tetrahedra touching them take no part and
 * the surface ends at their rim.
 *
 * A field whose deviator is neutral everywhere (e.g. the rate of strain of a
 * planar flow) has no neutral surface but a neutral volume: the filter warns
 * and outputs nothing. Composite inputs are processed block by block; ghost
 * cells are skipped (two ghost layers are requested, for the levels of the
 * adaptive subdivision across piece boundaries and for the noise estimate's
 * stencils), every decision that needs the whole data set (the noise floor,
 * the neutral check, the triangle budget) is taken on all pieces' numbers,
 * and distributed pieces give the serial surface.
 *
 * @warning Bad input (no tensor array, a wrong component count, tensors
 * missing (NaN/Inf) everywhere, an empty or 2D data set) is rejected with an
 * error.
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
   * triangles, without the triangle budget). With a noise floor an edge is
   * also left whole where its midpoint is within the noise's uncertainty of
   * the surface (see NoiseFloor).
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

  ///@{
  /**
   * The noise floor: the typical spectral norm of the noise in the deviator
   * (eigenvalue units; tsNoiseFloor.h). Negative (the default, -1): the
   * input's field data "NoiseFloor" when it has one (written by
   * vtkRateOfStrainTensor or vtkTensorSmoothing), else estimated from the
   * tensors' independent components (tensorscope::EstimateNoise; white noise
   * assumed). 0: an exact field (no noise threshold, refinement and
   * subdivision as without noise).
   */
  vtkSetMacro(NoiseFloor, double);
  vtkGetMacro(NoiseFloor, double);
  ///@}

  ///@{
  /**
   * Tetrahedra with a vertex whose deviator magnitude (Frobenius norm) is
   * below this times the noise floor are skipped, as by vtkDegenerateCurves:
   * the field's type there is indistinguishable from noise, and so is the
   * neutral surface (field data "NoiseTetrahedra"; the surface ends at holes
   * around nearly isotropic regions, the same on every piece). 0 keeps them.
   * Default 3.
   */
  vtkSetClampMacro(MinimumSignalToNoise, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumSignalToNoise, double);
  ///@}

  ///@{
  /**
   * The triangle budget: the output has at most this many triangles per
   * tetrahedron the surface crosses (field data "CrossedTetrahedra": those
   * with a triangle at the base level SubdivisionLevel, and those in which
   * the certified adaptive subdivision finds a piece of the surface). When
   * the adaptive result has more (counted before merging), the surface is
   * extracted again with less refinement depth, then less adaptive
   * subdivision, until it fits (the same steps on every run and piece), and
   * a warning says by how much and what was reduced; field data
   * "TriangleBudget", "RefinementDepthUsed", "SubdivisionLevelUsed". A
   * safety net for noisy data whose noise floor is unknown or
   * underestimated; clean surfaces curved on the scale of a few cells need
   * about 2 to 5 triangles per crossed tetrahedron with the default
   * refinement, so the default leaves them alone, while a surface of noise
   * (tens of triangles per tetrahedron) is cut down. 0: no budget. Default 6.
   */
  vtkSetClampMacro(MaximumTrianglesPerTetrahedron, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaximumTrianglesPerTetrahedron, int);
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
  double NoiseFloor = -1.0;
  double MinimumSignalToNoise = 3.0;
  int MaximumTrianglesPerTetrahedron = 6;

private:
  vtkNeutralSurface(const vtkNeutralSurface&) = delete;
  void operator=(const vtkNeutralSurface&) = delete;
};

#endif
