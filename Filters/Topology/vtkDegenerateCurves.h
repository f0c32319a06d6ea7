/**
 * @class   vtkDegenerateCurves
 * @brief   degenerate curves of a 3D symmetric tensor field, classified
 *
 * vtkDegenerateCurves extracts the degenerate curves of the deviator of a
 * tensor field (9- or 6-component point array, chosen with
 * SetInputArrayToProcess; default the active point tensors): the curves along
 * which two eigenvalues are equal (thesis 2.2.2). The field is interpolated
 * piecewise linearly on tetrahedra: tetrahedral grids are used as they are,
 * other data sets are split into tetrahedra first (images and structured grids
 * with a consistent pattern, other cells by their own triangulation), by
 * vtkDataSetTriangleFilter.
 *
 * Method (thesis 6.2): in every tetrahedron the seven cubic constraint
 * functions of eq. 2.24 are written in Bernstein-Bezier form; a tetrahedron
 * (or sub-tetrahedron, up to MaximumSubdivisionLevel) where the coefficients of
 * one constraint all have one strict sign holds no degenerate point and is
 * culled. On the faces of the remaining tetrahedra the degenerate points are
 * found by Newton's method from Bernstein-Bezier initial guesses; each face is
 * solved once, so neighbouring tetrahedra see the same points. Vertices
 * whose tensor is degenerate to rounding are perturbed by 1e-6 of their
 * deviator (a direction hashed from the position, the same on every piece),
 * so that curves through vertices or along edges come out whole. Points are
 * joined through the tetrahedra (tracing along the curve tangent where a
 * tetrahedron holds more than two) and the segments assembled into whole
 * curves: loops closed, open curves ending on the boundary.
 *
 * Output 0 (vtkPolyData, one polyline per curve). Point data: "Tensor" (the
 * interpolated tensor), "Trace", "Magnitude", "NonDegenerateEigenvector",
 * "Tangent", "Strength" (deviator magnitude), "LinearPlanar" (0 linear,
 * 1 planar), "WedgeTrisector" (+1 wedge, -1 trisector), "EndType"
 * (EndTypes: what each end of an open curve is), "Delta" (the
 * Delmarcelle-Hesselink discriminant of the tensor projected onto the
 * degenerate plane: > 0 wedge, < 0 trisector) and "DegenerateType" with the
 * colors of thesis 6.3: LINEAR_WEDGE (green), LINEAR_TRISECTOR (blue),
 * PLANAR_WEDGE (yellow), PLANAR_TRISECTOR (red); see GetDegenerateTypeColor()
 * and NewDegenerateTypeLookupTable(). Cell data (per curve): "CurveId",
 * "Closed", "LinearPlanar", "Length", "NumberOfTransitionPoints", "MeanStrength",
 * "Winding": for closed curves the winding, in units of pi, of the
 * non-degenerate eigenvector field along the curve (eq. 5.3: d_w - d_t of the
 * curves linked to it); 0 for open curves; and "JoinedGaps" (see MaximumGap).
 *
 * Output 1 (vtkPolyData, vertices): the transition points, where the
 * wedge/trisector type changes along a curve, i.e. where the degenerate plane
 * is tangent to the curve (Zheng, Parlett and Pang 2005), with "CurveId",
 * "LinearPlanar" and "NonDegenerateEigenvector".
 *
 * Regions where the deviator nearly vanishes (at a vertex, at most
 * TripleDegenerateThreshold times its maximum over the whole data set, all
 * pieces together) are (nearly) triple-degenerate: a tetrahedron with such a
 * vertex is not searched for curves (every direction is nearly an
 * eigenvector there and the curves would be a tangle of noise) but counted
 * (field data "TripleDegenerateTetrahedra") and output as the region (output
 * 2, vtkUnstructuredGrid: those tetrahedra with the point array
 * "DeviatorMagnitude"; in parallel each piece holds its own part). An end
 * of a curve where the interpolated deviator is below the same threshold
 * lies in that region too (thin triple-degenerate lines have no such
 * vertex): a BOUNDARY_END, not dangling.
 * MinimumLength and MinimumStrength filter the curves. Composite inputs are processed block by block.
 *
 * Noise and significance. Measured fields carry noise, and below its level
 * the curves are the noise's (a heap of small loops). The filter works with
 * a noise floor: the typical spectral norm of the noise in the deviator (see
 * NoiseFloor: the property, else the input's field data "NoiseFloor" that
 * vtkRateOfStrainTensor or vtkTensorSmoothing estimated from the velocity or
 * tensors before they were differentiated or smoothed, else estimated here
 * from the tensors by tensorscope::EstimateNoise). Tetrahedra with a vertex
 * whose deviator (Frobenius norm) is below MinimumSignalToNoise times the
 * noise floor are not searched, like the nearly isotropic ones (the region of
 * output 2, field data "NoiseTetrahedra" of them). Every curve point gets a
 * robustness (point data "Robustness"): a lower bound of the perturbation of
 * the field, in eigenvalue units, that removes the curve there, from the
 * winding of the curve's index on circles around it of up to
 * MaximumSignificanceRadius cells (tsCurveSignificance.h; thesis 2.2.2 and
 * eq. 5.3); point data "Significance" is robustness over the noise floor.
 * A curve's "Significance" (cell data; "Robustness" likewise) is the median
 * over its points; curves below MinimumSignificance are dropped (field data
 * "InsignificantCurves" counts them), with their transition points. Circles
 * leaving a box domain (image data, rectilinear grids) continue into its
 * mirror image, the field reflected with it (as if the boundary were a
 * symmetry plane); on other domains a circle that leaves the data is not
 * used. Field data "NoiseFloor", "NoiseFloorSource" (0 estimated from the
 * tensors, 1 the input's field data, 2 the property), "SearchThreshold" (the
 * deviator magnitude below which tetrahedra are not searched) and
 * "MinimumSignificance" record what was used.
 *
 * @warning Bad input (no tensor array, a wrong component count, NaN/Inf
 * tensors, an empty or 2D data set) is rejected with an error.
 *
 * @sa vtkTensorInvariants vtkDegenerateCurveTubes vtkLinearTensorFieldSource
 */
#ifndef vtkDegenerateCurves_h
#define vtkDegenerateCurves_h

#include "TensorScopeFiltersTopologyModule.h"
#include "vtkPolyDataAlgorithm.h"

class vtkLookupTable;

class TENSORSCOPEFILTERSTOPOLOGY_EXPORT vtkDegenerateCurves : public vtkPolyDataAlgorithm
{
public:
  static vtkDegenerateCurves* New();
  vtkTypeMacro(vtkDegenerateCurves, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of the "DegenerateType" point array (thesis 6.3 colors).
  enum DegenerateTypes
  {
    LINEAR_WEDGE = 0,     ///< green
    LINEAR_TRISECTOR = 1, ///< blue
    PLANAR_WEDGE = 2,     ///< yellow
    PLANAR_TRISECTOR = 3  ///< red
  };

  /// Values of the "EndType" point array: what the end of an open curve is.
  enum EndTypes
  {
    NOT_AN_END = 0,            ///< a point inside a curve, or of a closed curve
    BOUNDARY_END = 1,          ///< on the domain's boundary or the triple-degenerate region's
    JUNCTION_END = 2,          ///< where another curve ends or passes too
    TRIPLE_DEGENERATE_END = 3, ///< meets a curve of the other linear/planar type (see MaximumGap)
    DANGLING_END = 4,          ///< inside the domain: a break the extraction left
    NEAR_BOUNDARY_END = 5      ///< within MaximumGap of a box domain's boundary (see MaximumGap)
  };

  /// RGB in [0, 1] of a DegenerateTypes value (thesis 6.3).
  static void GetDegenerateTypeColor(int type, double rgb[3]);

  /// A categorical lookup table for "DegenerateType" with the colors and
  /// annotations of thesis 6.3. The caller owns the result.
  static vtkLookupTable* NewDegenerateTypeLookupTable();

  ///@{
  /**
   * Bernstein-Bezier subdivision depth of the culling test of each
   * tetrahedron and of the initial-guess search on each face. Default 3.
   */
  vtkSetClampMacro(MaximumSubdivisionLevel, int, 0, 8);
  vtkGetMacro(MaximumSubdivisionLevel, int);
  ///@}

  ///@{
  /**
   * Tetrahedra with a vertex whose deviator magnitude is at most this
   * fraction of the maximum over the data are treated as a triple-degenerate
   * region: skipped and output on port 2. Default 1e-3.
   */
  vtkSetClampMacro(TripleDegenerateThreshold, double, 0.0, 1.0);
  vtkGetMacro(TripleDegenerateThreshold, double);
  ///@}

  ///@{
  /**
   * Curves shorter than this (in world units) are dropped. Default 0.
   */
  vtkSetClampMacro(MinimumLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumLength, double);
  ///@}

  ///@{
  /**
   * Curves whose mean strength (deviator magnitude along the curve) is below
   * this fraction of the maximum deviator magnitude of the data are dropped.
   * Default 0.
   */
  vtkSetClampMacro(MinimumStrength, double, 0.0, 1.0);
  vtkGetMacro(MinimumStrength, double);
  ///@}

  ///@{
  /**
   * Largest gap, in cell sizes, that is closed between two curve ends. The
   * extraction works cell by cell and can miss a crossing where the field is
   * nearly isotropic inside a cell or placed non-generically, leaving a curve
   * broken into open pieces whose ends lie inside the domain; degenerate
   * curves of a generic field are closed or end on the boundary (thesis
   * 2.2.2). Two such ends (inside the searched domain, not junctions, both
   * linear or both planar) are joined by a segment when they are the closest
   * remaining pair and at most this far apart; the two ends of one curve only
   * when it is longer than twice the gap. Open pieces shorter than the gap
   * with both ends inside the domain (what the cells resolve of a loop
   * smaller than a cell) are removed, and so is, whatever its length, a
   * two-point piece whose segment both tetrahedra beside a face found (a
   * loop crossing that face twice): such face loops are never joined to each
   * other, only as a bridge between two other ends. Before the gaps, the
   * branches a non-generic curve grows are pruned (a curve lying in a face,
   * tangent to its degenerate plane, found in the face and beside it): of
   * two branches between the same two junctions the longer goes when it
   * lies within the gap of the other, and a branch from a junction to a free
   * end no longer than the gap goes while the junction keeps two
   * (tensorscope::PruneBranches). Cell data "JoinedGaps" counts the joins on
   * each curve; field data "JoinedGaps", "RemovedFragments",
   * "RemovedDuplicateBranches", "RemovedSpurs" and "DanglingEnds" (ends of
   * output curves still inside the domain) the totals. 0 disables all of
   * these repairs. Default 2.
   *
   * Linear and planar curves meet only at triple-degenerate points, where
   * the deviator vanishes, which the cells cannot resolve: a linear and a
   * planar end at most the gap apart, each within half the gap of a zero of
   * the deviator by the first-order estimate ||A|| / ||grad A||, are such an
   * end (EndType TRIPLE_DEGENERATE_END, field data "TripleDegenerateEnds"),
   * not dangling. An end within the gap of the domain's boundary (a curve
   * leaving the domain whose last crossing was missed) is NEAR_BOUNDARY_END
   * ("NearBoundaryEnds"), not dangling: the boundary is the box of image
   * data and rectilinear grids, else the data set's boundary surface
   * (vtkDataSetSurfaceFilter, built only when an end needs it). Pieces of a
   * distributed data set other than boxes cannot tell their cut faces from
   * the boundary and do not type such ends.
   */
  vtkSetClampMacro(MaximumGap, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumGap, double);
  ///@}

  ///@{
  /**
   * The noise floor: the typical spectral norm of the noise in the deviator
   * (eigenvalue units). Negative (the default, -1): the input's field data
   * "NoiseFloor" when it has one (written by vtkRateOfStrainTensor or
   * vtkTensorSmoothing), else estimated from the tensors' independent
   * components (tensorscope::EstimateNoise; white noise assumed). 0: an
   * exact field (every curve with a positive robustness is significant).
   */
  vtkSetMacro(NoiseFloor, double);
  vtkGetMacro(NoiseFloor, double);
  ///@}

  ///@{
  /**
   * Curves whose significance (median over their points of the robustness
   * over the noise floor) is below this are dropped. A curve of
   * significance s cannot be removed by noise of the floor's size, and moves
   * under it by at most 1/s of the circle that proved it, so the default 3
   * keeps what stands three noise levels above the noise. 0 keeps every
   * curve (with the "Significance" arrays, to threshold later). Default 3.
   */
  vtkSetClampMacro(MinimumSignificance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumSignificance, double);
  ///@}

  ///@{
  /**
   * Tetrahedra with a vertex whose deviator magnitude is below this times
   * the noise floor are not searched (their field is indistinguishable from
   * noise). 0 searches everywhere the TripleDegenerateThreshold allows.
   * Default 3.
   */
  vtkSetClampMacro(MinimumSignalToNoise, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumSignalToNoise, double);
  ///@}

  ///@{
  /**
   * The largest circle of the robustness, in cell sizes (the circles have
   * radii 0.5, 1, 2, 4, ... cells up to it). Distributed pieces ask for
   * this many ghost levels and one more. Default 4.
   */
  vtkSetClampMacro(MaximumSignificanceRadius, double, 0.5, 16.0);
  vtkGetMacro(MaximumSignificanceRadius, double);
  ///@}

protected:
  vtkDegenerateCurves();
  ~vtkDegenerateCurves() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int MaximumSubdivisionLevel = 3;
  double TripleDegenerateThreshold = 1e-3;
  double MinimumLength = 0.0;
  double MinimumStrength = 0.0;
  double MaximumGap = 2.0;
  double NoiseFloor = -1.0;
  double MinimumSignificance = 3.0;
  double MinimumSignalToNoise = 3.0;
  double MaximumSignificanceRadius = 4.0;

private:
  vtkDegenerateCurves(const vtkDegenerateCurves&) = delete;
  void operator=(const vtkDegenerateCurves&) = delete;
};

#endif
