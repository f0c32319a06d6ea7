/**
 * @class   vtkHyperstreamlines
 * @brief   lines tangent to the major, medium or minor eigenvector field of a 3D tensor field
 *
 * vtkHyperstreamlines traces hyperstreamlines (thesis 6.3): curves tangent to
 * one eigenvector field (EigenvectorField: MAJOR, MEDIUM or MINOR; eigenvalues
 * sorted l1 >= l2 >= l3) of a symmetric tensor field given as a 9- or
 * 6-component point array (6: ParaView's XX, YY, ZZ, XY, YZ, XZ) on any
 * vtkDataSet with 3D cells (SetInputArrayToProcess(0, ...); default the
 * active point tensors, else the first 9- or 6-component point array).
 *
 * Integration (tsHyperstreamline.h): the embedded Dormand-Prince 5(4)
 * Runge-Kutta pair with error control, in arc length, on the interpolated
 * tensor (each stage decomposes the tensor interpolated at its point;
 * trilinear on vtkImageData, the cells' own interpolation elsewhere, cells
 * found with a vtkStaticCellLocator). Eigenvectors have no sign: every stage
 * takes the sign closest to the current tangent, and the tangent never
 * reverses between consecutive points. Lengths (StepSize, MinimumStep,
 * MaximumStep, Tolerance) are in units of the mean cell size (field data
 * "CellSize" of the output). A line ends at the boundary, at a degenerate
 * point (the relative gap of the followed eigenvalue to its nearest
 * neighbour, over the deviator magnitude, below DegenerateThreshold: the
 * factor of the discriminant of eq. 2.22 that vanishes when that eigenvalue
 * is repeated; zero tensors are degenerate), at MaximumLength, after
 * MaximumNumberOfSteps, when the eigenvalue leaves EigenvalueRange (with
 * UseEigenvalueRange on), or, with evenly spaced seeding, closer than the test
 * distance to another line. Noise: where the deviator falls below
 * MinimumSignalToNoise times the noise floor (NoiseFloor; by default the
 * input's field data, else estimated from the tensors, see
 * vtkDegenerateCurves) a line ends with BELOW_NOISE: the eigenvectors
 * there are the noise's. Missing values (NaN/Inf tensors) end lines as the
 * boundary does.
 *
 * Closed orbits (DetectClosedOrbits, on by default; tsHyperstreamline.h): a
 * line that, after a meaningful arc length (at least 4 steps, farther than
 * 2 tau from its seed, its tangent turned by half a turn), passes within tau
 * of its seed with the seed's tangent in the same sense (cosine >= 0.99)
 * is a closed orbit: it ends exactly on its seed, its other direction (the
 * same orbit) is not integrated, both stop reasons are CLOSED_ORBIT, and its
 * polyline starts and ends on the seed's point id (ArcLength 0 there; along
 * the orbit it runs to +-Length, negative for an orbit traced backward, the
 * direction traced first). A line that comes within tau of its own earlier
 * turn elsewhere, tangent parallel in the same sense, having turned by half
 * a turn since, winds onto a closed curve that misses its seed (a limit
 * cycle, or a focus its turns shrink into): that direction stops there with
 * LIMIT_CYCLE (the line is not closed). tau = ClosedOrbitTolerance cell
 * sizes (default 0.1), with evenly spaced seeding at most a tenth of the
 * test distance; field data "ClosedOrbitTolerance" holds it in world units.
 * Evenly spaced lines do not stop as too close to themselves while they run
 * back along their own start towards their seed, so closed orbits close
 * there too.
 *
 * Seeds (SeedingMode): SOURCE, the points of a data set on input port 1
 * (SetSourceConnection), traced in parallel with vtkSMPTools, output in seed
 * order and bit-identical for any number of threads; or EVENLY_SPACED, the
 * method of Jobard and Lefer adapted to volumes (thesis 5.5.2): lines at
 * SeparationDistance from each other, candidates at that distance along the
 * two other eigenvectors of the lines already traced, a line stopping closer
 * than TestDistanceRatio x SeparationDistance to another. Evenly spaced
 * placement is sequential (each line depends on all before it); the points of
 * a connected source are its first seeds (else the centre of the bounds).
 *
 * Output: one polyline per line (ordered from its backward to its forward
 * end), point data "Eigenvalues" (l1, l2, l3), "Tangent" (the followed
 * eigenvector, oriented along the polyline), "TransverseEigenvector1" and
 * "TransverseEigenvector2" (the two other eigenvectors, in the order major,
 * medium, minor, with signs continuous along the line and (Tangent, T1, T2) a
 * right-handed frame: the cross-sections of vtkHyperstreamlineTubes),
 * "TransverseEigenvalues" (their eigenvalues), "ArcLength" (signed, 0 at the
 * seed); cell data "SeedId", "EigenvectorField" (0 major, 1 medium, 2 minor),
 * "StopReasonBackward", "StopReasonForward" (StopReasons values), "Closed"
 * (1 for a closed orbit, else 0) and "Length"; field data
 * "EigenvectorField", "CellSize", "SeparationDistance", "ClosedOrbitTolerance"
 * (world units; 0 with detection off) and "RejectedSeeds" (seeds outside the
 * domain or degenerate). Composite input is processed block by block.
 *
 * Distributed pipelines (pvbatch or pvserver under MPI): the filter asks
 * for two ghost layers. With SOURCE seeding the lines are those of one
 * process: the seeds of all pieces are gathered, the lowest rank owning a
 * seed's cell traces it, and a line entering another rank's cells is
 * continued there from its exact integration state (the same steps as in
 * one process), in rounds of exchange until every line has ended. Each rank
 * outputs the parts of lines it traced (polylines in the order of SeedId and
 * ArcLength; a hand-over point ends one part and starts the next), with the
 * whole line's stop reasons, Closed and Length; lengths in cell sizes refer
 * to the whole data set. Closed-orbit detection gives the same lines as in
 * one process: a handed-over line carries its seed and turning, and the
 * points it traced on the way are sent to every rank once (the limit-cycle
 * test looks at all of them); both directions of a seed are traced at once,
 * and where one closes the other's parts are dropped. A closed line split
 * between ranks has parts that end on its seed rather than a repeated id.
 *
 * @warning Bad input (no tensor array, a wrong component count, cell data,
 * NaN/Inf tensors, a tensor field that is zero everywhere, an empty or 2D data
 * set, source seeding without a source, or no seed inside the domain) is
 * rejected with an error and an empty output (on every rank of a distributed
 * pipeline). EVENLY_SPACED seeding is sequential by nature: in a distributed
 * pipeline each piece places evenly spaced lines in the cells it owns, which
 * stop at its ghost cells (stop reason PIECE_BOUNDARY); the separation is
 * kept within each piece, not across piece boundaries.
 *
 * @sa vtkHyperstreamlineTubes vtkTensorInvariants vtkDegenerateCurves
 */
#ifndef vtkHyperstreamlines_h
#define vtkHyperstreamlines_h

#include "TensorScopeFiltersStreamlinesModule.h"
#include "vtkPolyDataAlgorithm.h"

class TENSORSCOPEFILTERSSTREAMLINES_EXPORT vtkHyperstreamlines : public vtkPolyDataAlgorithm
{
public:
  static vtkHyperstreamlines* New();
  vtkTypeMacro(vtkHyperstreamlines, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum EigenvectorFields
  {
    MAJOR = 0,
    MEDIUM = 1,
    MINOR = 2
  };
  enum SeedingModes
  {
    SOURCE = 0,
    EVENLY_SPACED = 1
  };
  enum IntegrationDirections
  {
    FORWARD = 0,
    BACKWARD = 1,
    BOTH = 2
  };
  /// Values of the "StopReasonBackward" / "StopReasonForward" cell arrays.
  enum StopReasons
  {
    NOT_INTEGRATED = 0,
    OUT_OF_DOMAIN = 1,
    DEGENERATE = 2,
    MAXIMUM_LENGTH = 3,
    MAXIMUM_STEPS = 4,
    EIGENVALUE_RANGE = 5,
    TOO_CLOSE = 6,
    PIECE_BOUNDARY = 7,
    CLOSED_ORBIT = 8, ///< back on its seed with the seed's tangent: closed, ended on the seed
    LIMIT_CYCLE = 9,  ///< wound onto its own earlier turn away from the seed: stopped there
    BELOW_NOISE = 10  ///< the deviator fell below MinimumSignalToNoise noise floors
  };

  /// The seeds (points of any data set) for SeedingMode SOURCE.
  void SetSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSourceData(vtkDataObject* seeds) { this->SetInputData(1, seeds); }

  ///@{
  /** The eigenvector field followed: MAJOR (default), MEDIUM or MINOR. */
  vtkSetClampMacro(EigenvectorField, int, MAJOR, MINOR);
  vtkGetMacro(EigenvectorField, int);
  void SetEigenvectorFieldToMajor() { this->SetEigenvectorField(MAJOR); }
  void SetEigenvectorFieldToMedium() { this->SetEigenvectorField(MEDIUM); }
  void SetEigenvectorFieldToMinor() { this->SetEigenvectorField(MINOR); }
  ///@}

  ///@{
  /** SOURCE (the points of input 1) or EVENLY_SPACED (default). */
  vtkSetClampMacro(SeedingMode, int, SOURCE, EVENLY_SPACED);
  vtkGetMacro(SeedingMode, int);
  void SetSeedingModeToSource() { this->SetSeedingMode(SOURCE); }
  void SetSeedingModeToEvenlySpaced() { this->SetSeedingMode(EVENLY_SPACED); }
  ///@}

  ///@{
  /**
   * d_sep of evenly spaced seeding, in world units; 0 (the default) means
   * 1/20 of the input's bounding-box diagonal.
   */
  vtkSetClampMacro(SeparationDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SeparationDistance, double);
  ///@}

  ///@{
  /** d_test / d_sep of evenly spaced seeding, in (0, 1]. Default 0.5. */
  vtkSetClampMacro(TestDistanceRatio, double, 0.01, 1.0);
  vtkGetMacro(TestDistanceRatio, double);
  ///@}

  ///@{
  /** Initial step, in cell sizes. Default 0.5. */
  vtkSetClampMacro(StepSize, double, 1e-6, VTK_DOUBLE_MAX);
  vtkGetMacro(StepSize, double);
  ///@}

  ///@{
  /** Smallest step, in cell sizes (lines end within it of the boundary). Default 0.01. */
  vtkSetClampMacro(MinimumStep, double, 1e-9, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumStep, double);
  ///@}

  ///@{
  /**
   * Largest step, in cell sizes. Default 1. Evenly spaced seeding also caps
   * it at half the test distance.
   */
  vtkSetClampMacro(MaximumStep, double, 1e-9, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumStep, double);
  ///@}

  ///@{
  /** Largest local error of a step, in cell sizes. Default 1e-4. */
  vtkSetClampMacro(Tolerance, double, 1e-14, 1.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /** Largest length of each direction of a line, in world units; 0 (default): unlimited. */
  vtkSetClampMacro(MaximumLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumLength, double);
  ///@}

  ///@{
  /** Largest number of steps of each direction of a line. Default 10000. */
  vtkSetClampMacro(MaximumNumberOfSteps, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaximumNumberOfSteps, int);
  ///@}

  ///@{
  /**
   * Lines stop where the gap between the followed eigenvalue and its nearest
   * neighbour, over the deviator magnitude, is below this. Default 0.01.
   */
  vtkSetClampMacro(DegenerateThreshold, double, 0.0, 1.0);
  vtkGetMacro(DegenerateThreshold, double);
  ///@}

  ///@{
  /** Stop lines where the followed eigenvalue leaves EigenvalueRange. Default off. */
  vtkSetMacro(UseEigenvalueRange, bool);
  vtkGetMacro(UseEigenvalueRange, bool);
  vtkBooleanMacro(UseEigenvalueRange, bool);
  ///@}

  ///@{
  /** The allowed range of the followed eigenvalue. Default [0, 1]. */
  vtkSetVector2Macro(EigenvalueRange, double);
  vtkGetVector2Macro(EigenvalueRange, double);
  ///@}

  ///@{
  /** FORWARD, BACKWARD or BOTH (default) from each seed. */
  vtkSetClampMacro(IntegrationDirection, int, FORWARD, BOTH);
  vtkGetMacro(IntegrationDirection, int);
  ///@}

  ///@{
  /**
   * Stop lines that close on their seed (CLOSED_ORBIT, closed polylines) or
   * wind onto their own earlier turn (LIMIT_CYCLE). Default on.
   */
  vtkSetMacro(DetectClosedOrbits, bool);
  vtkGetMacro(DetectClosedOrbits, bool);
  vtkBooleanMacro(DetectClosedOrbits, bool);
  ///@}

  ///@{
  /**
   * tau of closed-orbit detection: how close a line must come back to its
   * seed, or to its earlier turn, in cell sizes, in (0, 1]. Default 0.1.
   * Evenly spaced seeding also caps it at a tenth of the test distance.
   */
  vtkSetClampMacro(ClosedOrbitTolerance, double, 1e-6, 1.0);
  vtkGetMacro(ClosedOrbitTolerance, double);
  ///@}

  ///@{
  /**
   * The noise floor of the deviator (eigenvalue units; see vtkDegenerateCurves):
   * negative (default -1) the input's field data "NoiseFloor", else estimated
   * from the tensors; 0: an exact field. Field data "NoiseFloor" and
   * "NoiseFloorSource" record it.
   */
  vtkSetMacro(NoiseFloor, double);
  vtkGetMacro(NoiseFloor, double);
  ///@}

  ///@{
  /**
   * Lines stop (BELOW_NOISE) where the deviator's magnitude falls below this
   * times the noise floor: its eigenvectors there are the noise's, and so
   * would the line be. 0: never. Default 3.
   */
  vtkSetClampMacro(MinimumSignalToNoise, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumSignalToNoise, double);
  ///@}

protected:
  vtkHyperstreamlines();
  ~vtkHyperstreamlines() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int EigenvectorField = MAJOR;
  int SeedingMode = EVENLY_SPACED;
  double SeparationDistance = 0.0;
  double TestDistanceRatio = 0.5;
  double StepSize = 0.5;
  double MinimumStep = 0.01;
  double MaximumStep = 1.0;
  double Tolerance = 1e-4;
  double MaximumLength = 0.0;
  int MaximumNumberOfSteps = 10000;
  double DegenerateThreshold = 0.01;
  bool UseEigenvalueRange = false;
  double EigenvalueRange[2] = { 0.0, 1.0 };
  int IntegrationDirection = BOTH;
  bool DetectClosedOrbits = true;
  double ClosedOrbitTolerance = 0.1;
  double NoiseFloor = -1.0;
  double MinimumSignalToNoise = 3.0;

private:
  vtkHyperstreamlines(const vtkHyperstreamlines&) = delete;
  void operator=(const vtkHyperstreamlines&) = delete;
};

#endif
