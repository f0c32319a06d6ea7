/**
 * @class   vtkGeometryAwareNRoSy
 * @brief   automatic geometry-aware N-RoSy field with singularity clustering (thesis 3.4)
 *
 * Input: a closed, connected vtkPolyData of triangles. The pipeline of
 * tsGeometryAwareNRoSy.h: directional constraints at the strongly curved
 * (largest rho over StrongAreaFraction = 35% of the area) cylindrical
 * vertices (maximum direction where phi > 0, minimum where phi < 0) of the
 * curvature tensors smoothed over CurvatureTensorSmoothing one-rings; an
 * initial field relaxed under a connection whose triangle holonomies are a
 * smoothed Gauss curvature K-bar (CurvatureSmoothing diffusion steps);
 * the singularity graph (dual of the geodesic Voronoi diagram of the
 * singularities) with edge collapses in order of length while shorter than
 * SingularityDistance (d_sing; 0 = 0.1 x bounding-box diagonal); K-bar from
 * the collapsed nodes and a local re-solve around them, repeated on the new
 * field's singularity clusters (MaximumRounds) until none are closer than
 * d_sing; an adaptive alignment re-solve with soft directional constraints
 * (AlignmentWeight) whose weights are lowered around the singularities that
 * make a tight pair or a pair closer than d_sing (AlignmentIterations,
 * AlignmentRelease); a retry with the large-holonomy triangles kept as
 * cones in K-bar when a pair stays too close (ConeFallback); optionally a
 * global fallback (GlobalFallback); last, opposite singular triangles side
 * by side are cancelled by local smoothing (under the holonomy diffused by
 * PairSmoothingHolonomy steps) where that keeps the clusters
 * (SmoothOppositePairs, PairSmoothingRings, PairSmoothingDeviation); then the swarms that this refuses (their
 * cancellation exposes same-sign singularities closer than d_sing) are
 * cancelled anyway, the exposed singularities collapsed and re-solved, and
 * the smoothing run again, kept only where that leaves fewer pairs and keeps
 * the criteria (SwarmRounds, SwarmDeviation), and the smoothing once more
 * under less and less diffused holonomies (PairSmoothingCascade), a second
 * pass keeping every passing swarm region where pairs are left
 * (SwarmAccumulate); the pairs still left are cancelled on the
 * representation angles, by moving a period jump along the dual path
 * between the two triangles and relaxing the angles around it, each edit
 * kept only when it gives exactly the intended singularities and keeps the
 * criteria (PeriodJumpCancellation, PeriodJumpRings). Optionally higher-order
 * nodes are realised as spirals of first-order zeros (SpreadDiskZeros, off). Any N
 * (4 and 6 are the thesis' cases).
 *
 * Output: the input with point arrays "RoSyField" (final, unit length),
 * "InitialRoSyField", "ConstraintMask" (1 at constrained vertices),
 * "ConstraintVectors", "RelaxationRegion" (re-solved vertices); field data
 * RoSyOrder, InitialSingularities, FinalSingularities (clusters: a
 * higher-order singularity counts once), Collapses, Rounds,
 * AlignmentWeight (kept; 0 none), SingularityDistance,
 * MinimumSingularityDistance, MeanDeviation (degrees from the constraint
 * directions at the constrained vertices), RawMeanDeviation (the same from
 * the raw, unsmoothed principal directions), RawConstraintDeviation (how far
 * the smoothing moved the constraints from the raw directions),
 * Cancellations, PairSmoothings
 * (regions of SmoothOppositePairs kept), SwarmRounds (iterations of the
 * swarm collapse kept), PeriodJumpCancellations (pairs cancelled on the
 * angles), UsedGlobalSolve.
 *
 * Errors: open meshes, several connected components, non-manifold,
 * degenerate triangles.
 *
 * @sa vtkCurvatureTensor vtkNRoSyRelaxation
 */
#ifndef vtkGeometryAwareNRoSy_h
#define vtkGeometryAwareNRoSy_h

#include "TensorScopeFiltersNRoSyDesignModule.h"
#include "vtkPolyDataAlgorithm.h"

class TENSORSCOPEFILTERSNROSYDESIGN_EXPORT vtkGeometryAwareNRoSy : public vtkPolyDataAlgorithm
{
public:
  static vtkGeometryAwareNRoSy* New();
  vtkTypeMacro(vtkGeometryAwareNRoSy, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Order N. Default 4. */
  vtkSetClampMacro(Order, int, 1, 64);
  vtkGetMacro(Order, int);
  ///@}

  ///@{
  /** Fraction of the area labelled strongly curved. Default 0.35. */
  vtkSetClampMacro(StrongAreaFraction, double, 0.0, 1.0);
  vtkGetMacro(StrongAreaFraction, double);
  ///@}

  ///@{
  /** d_sing; 0 (default): 0.1 x the bounding-box diagonal. */
  vtkSetClampMacro(SingularityDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SingularityDistance, double);
  ///@}

  ///@{
  /** Diffusion steps of the initial K-bar. Default 10. */
  vtkSetClampMacro(CurvatureSmoothing, int, 0, 100000);
  vtkGetMacro(CurvatureSmoothing, int);
  ///@}

  ///@{
  /** Area-weighted one-ring passes over the per-vertex curvature tensors
   * (Meyer et al.) before the strongly curved cylindrical vertices and their
   * constraint directions are taken: the raw per-vertex tensors of coarse
   * meshes are noisy, and neighbouring constraints that disagree make
   * opposite singularity pairs. 0: the raw tensors. Default 2 (the value
   * that meets the criteria on every shared mesh with the fewest pairs; see
   * tsGeometryAwareNRoSy.h, step 11). The field data RawMeanDeviation gives
   * the deviation from the raw principal directions. */
  vtkSetClampMacro(CurvatureTensorSmoothing, int, 0, 1000);
  vtkGetMacro(CurvatureTensorSmoothing, int);
  ///@}

  ///@{
  /** Cancel remaining close +-1/N pairs with the topology editor (slow). Default off. */
  vtkSetMacro(CancelClosePairs, bool);
  vtkGetMacro(CancelClosePairs, bool);
  vtkBooleanMacro(CancelClosePairs, bool);
  ///@}

  ///@{
  /** Rounds of clustering + collapse + local re-solve while two singularities
   * are closer than d_sing. Default 10. */
  vtkSetClampMacro(MaximumRounds, int, 1, 1000);
  vtkGetMacro(MaximumRounds, int);
  ///@}

  ///@{
  /** Weight of the soft directional constraints in the final alignment
   * re-solve (halved until the singularities stay; 0: none). Default 1. */
  vtkSetClampMacro(AlignmentWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(AlignmentWeight, double);
  ///@}

  ///@{
  /** Solves of the adaptive alignment (each lowers the constraint weights
   * around the singularities that break the layout; 0: only the uniform,
   * halved AlignmentWeight). Default 100. */
  vtkSetClampMacro(AlignmentIterations, int, 0, 10000);
  vtkGetMacro(AlignmentIterations, int);
  ///@}

  ///@{
  /** Radius (x d_sing, at least 2 mean edge lengths) around an offending
   * singularity within which the alignment lowers the weights. Default 0.1. */
  vtkSetClampMacro(AlignmentRelease, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(AlignmentRelease, double);
  ///@}

  ///@{
  /** Threshold (radians, on N x triangle holonomy) of the cones kept in
   * K-bar by the retry when a pair stays closer than d_sing; 0: no retry.
   * Default 2.5. */
  vtkSetClampMacro(ConeFallback, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ConeFallback, double);
  ///@}

  ///@{
  /** Cancel opposite +-1/N singular triangles closer than 2.5 mean edge
   * lengths by Laplacian smoothing (under the connection of
   * PairSmoothingHolonomy) in small regions
   * around them, each kept only when it cancels and keeps the clusters and
   * their distance (step 8). Default on. */
  vtkSetMacro(SmoothOppositePairs, bool);
  vtkGetMacro(SmoothOppositePairs, bool);
  vtkBooleanMacro(SmoothOppositePairs, bool);
  ///@}

  ///@{
  /** Largest region of SmoothOppositePairs: vertex rings around the
   * corners of the paired triangles. Default 4. */
  vtkSetClampMacro(PairSmoothingRings, int, 0, 1000);
  vtkGetMacro(PairSmoothingRings, int);
  ///@}

  ///@{
  /** How many degrees SmoothOppositePairs may raise the mean deviation
   * from the constraint directions (it releases the constraints inside
   * its regions). Default 4. */
  vtkSetClampMacro(PairSmoothingDeviation, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(PairSmoothingDeviation, double);
  ///@}

  ///@{
  /** The connection SmoothOppositePairs and the swarm collapse smooth
   * under: triangle holonomies the true ones diffused by this many
   * sum-preserving steps (a smooth field under the true transport is itself
   * singular at triangles of large discrete holonomy, which a coarse mesh's
   * sharp vertices have). 0: the true transport. Singularities are always
   * measured with the true transport. Default 3. */
  vtkSetClampMacro(PairSmoothingHolonomy, int, 0, 1000);
  vtkGetMacro(PairSmoothingHolonomy, int);
  ///@}

  ///@{
  /** After the swarm collapse, run SmoothOppositePairs once more under the
   * holonomy diffused by 10, 5, 2, 1 and 0 steps in turn, within what is
   * left of the deviation budget. Default on. */
  vtkSetMacro(PairSmoothingCascade, bool);
  vtkGetMacro(PairSmoothingCascade, bool);
  vtkBooleanMacro(PairSmoothingCascade, bool);
  ///@}

  ///@{
  /** Where opposite pairs are left, run the swarm collapse and the cascade
   * a second time, keeping in each swarm iteration every region that passes
   * (each on the field the earlier ones left) instead of the first, and keep
   * the result with fewer pairs (fandisk, N = 6: 62 -> 36 pairs; about 2x
   * the time where pairs are left). Default on. */
  vtkSetMacro(SwarmAccumulate, bool);
  vtkGetMacro(SwarmAccumulate, bool);
  vtkBooleanMacro(SwarmAccumulate, bool);
  ///@}

  ///@{
  /** Last, cancel the opposite pairs still left on the representation
   * angles: a period jump moved along the dual path between the pair's two
   * triangles, the angles relaxed around that path (0 ... PeriodJumpRings
   * vertex rings; the constraints soft, then released) with the rest of the
   * field fixed; kept only with exactly the intended singularities (the pair
   * gone, every other one in place), fewer pairs, and the clusters, their
   * distance and the deviation budget kept (shared meshes: 171 -> 93
   * opposite pairs). Default on. */
  vtkSetMacro(PeriodJumpCancellation, bool);
  vtkGetMacro(PeriodJumpCancellation, bool);
  vtkBooleanMacro(PeriodJumpCancellation, bool);
  ///@}

  ///@{
  /** Largest region of PeriodJumpCancellation, in vertex rings around the
   * dual path. Default 5. */
  vtkSetClampMacro(PeriodJumpRings, int, 0, 100);
  vtkGetMacro(PeriodJumpRings, int);
  ///@}

  ///@{
  /** Iterations of the swarm collapse after SmoothOppositePairs (step 9:
   * cancel the pairs it refused, collapse and re-solve the singularities
   * that shows closer than d_sing, smooth again; kept only with fewer pairs
   * and the criteria kept; 0: off). Default 3. */
  vtkSetClampMacro(SwarmRounds, int, 0, 1000);
  vtkGetMacro(SwarmRounds, int);
  ///@}

  ///@{
  /** The swarm collapse keeps an iteration only while the mean deviation
   * from the constraint directions stays below this many degrees (besides
   * PairSmoothingDeviation). Default 10. */
  vtkSetClampMacro(SwarmDeviation, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SwarmDeviation, double);
  ///@}

  ///@{
  /** Realise a merged node of order |k| >= 3 as |k| same-sign first-order
   * zeros on a spiral in a disk one ring wider, instead of the sampled
   * singular element whose inner rings alias into zeros of both signs.
   * Default off (on the shared meshes it moves the opposite pairs around
   * rather than removing them; see tsGeometryAwareNRoSy.h). */
  vtkSetMacro(SpreadDiskZeros, bool);
  vtkGetMacro(SpreadDiskZeros, bool);
  vtkBooleanMacro(SpreadDiskZeros, bool);
  ///@}

  ///@{
  /** Re-solve globally with soft constraints when the rounds miss d_sing. Default off. */
  vtkSetMacro(GlobalFallback, bool);
  vtkGetMacro(GlobalFallback, bool);
  vtkBooleanMacro(GlobalFallback, bool);
  ///@}

protected:
  vtkGeometryAwareNRoSy() = default;
  ~vtkGeometryAwareNRoSy() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Order = 4;
  double StrongAreaFraction = 0.35;
  double SingularityDistance = 0.0;
  int CurvatureSmoothing = 10;
  int CurvatureTensorSmoothing = 2;
  bool CancelClosePairs = false;
  int MaximumRounds = 10;
  double AlignmentWeight = 1.0;
  int AlignmentIterations = 100;
  double AlignmentRelease = 0.1;
  double ConeFallback = 2.5;
  bool GlobalFallback = false;
  bool SmoothOppositePairs = true;
  int PairSmoothingRings = 4;
  double PairSmoothingDeviation = 4.0;
  int PairSmoothingHolonomy = 3;
  bool PairSmoothingCascade = true;
  bool SwarmAccumulate = true;
  bool PeriodJumpCancellation = true;
  int PeriodJumpRings = 5;
  int SwarmRounds = 3;
  double SwarmDeviation = 10.0;
  bool SpreadDiskZeros = false;

private:
  vtkGeometryAwareNRoSy(const vtkGeometryAwareNRoSy&) = delete;
  void operator=(const vtkGeometryAwareNRoSy&) = delete;
};

#endif
