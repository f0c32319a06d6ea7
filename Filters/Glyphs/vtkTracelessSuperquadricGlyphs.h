/**
 * @class   vtkTracelessSuperquadricGlyphs
 * @brief   traceless superquadric tensor glyphs (thesis 6.3, Fig. 6.6) and
 *          ellipsoid, box and superquadric glyphs for comparison
 *
 * One glyph per (sampled) input point, oriented by the eigenvectors and shaped
 * by the eigenvalues of the point's symmetric tensor (input array 0: a 9- or
 * 6-component point array, by default the active tensors). The shapes are
 * those of tsTensorGlyphs.h:
 *
 * - TRACELESS_SUPERQUADRIC (default): degenerate tensors are cylinders around
 *   the non-degenerate eigenvector with a band around the middle, neutral
 *   tensors flat disks with normal along the medium eigenvector and two
 *   bands (linear band across the major, planar band across the minor
 *   eigenvector), and in between boxes with rounded corners and edges that
 *   morph continuously with the lune coordinate; convex for any eigenvalue
 *   signs, the same for T and -T up to the linear / planar roles;
 * - SUPERQUADRIC: Kindlmann's superquadrics (sharpness Gamma);
 * - ELLIPSOID, BOX: the classical glyphs.
 *
 * With Traceless (default on) the trace is removed first (Fig. 6.6, fourth
 * row); radii are ScaleFactor x |eigenvalue| (ScaleByMagnitude, default) or
 * ScaleFactor x |eigenvalue| / max |eigenvalue|, at least MinimumRadius times
 * the largest radius; ClampScaling limits the largest radius to MaxRadius.
 *
 * Sampling: ALL points (default), every Stride-th point (STRIDE), a random
 * subset of MaximumNumberOfGlyphs points (RANDOM, reproducible with Seed),
 * or one random point in each of MaximumNumberOfGlyphs consecutive id ranges
 * (JITTERED). For glyphs on a cut plane, put a vtkCutter upstream: it
 * interpolates the tensors onto the plane's points (see `tensorscope
 * analyze`, which glyphs the Sullivan vortex on a vertical plane).
 *
 * Output: closed triangle surfaces (ThetaResolution x PhiResolution grid per
 * glyph), point normals ("Normals", ComputeNormals), colors "GlyphColors"
 * (unsigned char RGB, ColorGlyphs): a light body color (LinearColor,
 * PlanarColor or NeutralColor, blended within NeutralWidth of the neutral
 * tensors) with saturated bands (Bands, BandWidth) on the faces whose
 * eigenvalues share a sign; "GlyphBand" (-1 linear band, +1 planar band, 0
 * none) and, with CopyInvariants (default on), the input point id
 * "InputPointId" and the invariants "Trace", "Magnitude",
 * "DeviatorMagnitude", "Mode", "LuneTheta", "LunePhi", "TensorClass" of each
 * glyph's tensor on all of its points, so the glyphs can be colored by any of
 * them.
 *
 * Zero tensors (zero deviators with Traceless) have no size under
 * ScaleByMagnitude and get no glyph; NaN or Inf tensors are skipped with a
 * warning that counts them; the field data "SkippedGlyphs" holds the number
 * of sampled points without a glyph. Errors (no output): empty input, a
 * missing tensor array, a wrong component count, cell data.
 *
 * The loop over glyphs runs with vtkSMPTools; the output does not depend on
 * the number of threads.
 *
 * @sa vtkTracelessGlyphMapper (the same glyphs drawn on the GPU), vtkTensorGlyph
 */
#ifndef vtkTracelessSuperquadricGlyphs_h
#define vtkTracelessSuperquadricGlyphs_h

#include "TensorScopeFiltersGlyphsModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <vector> // for SampleIds

class TENSORSCOPEFILTERSGLYPHS_EXPORT vtkTracelessSuperquadricGlyphs : public vtkPolyDataAlgorithm
{
public:
  static vtkTracelessSuperquadricGlyphs* New();
  vtkTypeMacro(vtkTracelessSuperquadricGlyphs, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum GlyphTypes
  {
    TRACELESS_SUPERQUADRIC = 0,
    SUPERQUADRIC = 1,
    ELLIPSOID = 2,
    BOX = 3
  };

  enum SamplingModes
  {
    ALL = 0,
    STRIDE = 1,
    RANDOM = 2,
    JITTERED = 3
  };

  ///@{
  /** Glyph family. Default TRACELESS_SUPERQUADRIC. */
  vtkSetClampMacro(GlyphType, int, TRACELESS_SUPERQUADRIC, BOX);
  vtkGetMacro(GlyphType, int);
  void SetGlyphTypeToTracelessSuperquadric() { this->SetGlyphType(TRACELESS_SUPERQUADRIC); }
  void SetGlyphTypeToSuperquadric() { this->SetGlyphType(SUPERQUADRIC); }
  void SetGlyphTypeToEllipsoid() { this->SetGlyphType(ELLIPSOID); }
  void SetGlyphTypeToBox() { this->SetGlyphType(BOX); }
  ///@}

  ///@{
  /** Remove the trace (glyph the deviator). Default on. */
  vtkSetMacro(Traceless, bool);
  vtkGetMacro(Traceless, bool);
  vtkBooleanMacro(Traceless, bool);
  ///@}

  ///@{
  /** Glyph size factor (world units per eigenvalue unit). Default 1. */
  vtkSetClampMacro(ScaleFactor, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ScaleFactor, double);
  ///@}

  ///@{
  /** Scale the radii by the eigenvalues' magnitudes (else the largest radius is ScaleFactor). Default on. */
  vtkSetMacro(ScaleByMagnitude, bool);
  vtkGetMacro(ScaleByMagnitude, bool);
  vtkBooleanMacro(ScaleByMagnitude, bool);
  ///@}

  ///@{
  /** Limit the largest radius to MaxRadius. Default off. */
  vtkSetMacro(ClampScaling, bool);
  vtkGetMacro(ClampScaling, bool);
  vtkBooleanMacro(ClampScaling, bool);
  ///@}

  ///@{
  /** Largest radius with ClampScaling, world units. Default 1. */
  vtkSetClampMacro(MaxRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaxRadius, double);
  ///@}

  ///@{
  /** Smallest radius relative to the largest (thickness of flat glyphs). Default 0.1. */
  vtkSetClampMacro(MinimumRadius, double, 0.001, 1.0);
  vtkGetMacro(MinimumRadius, double);
  ///@}

  ///@{
  /** Grid columns around the glyph axis. Default 16. */
  vtkSetClampMacro(ThetaResolution, int, 4, 512);
  vtkGetMacro(ThetaResolution, int);
  ///@}

  ///@{
  /** Grid rows from pole to pole. Default 8. */
  vtkSetClampMacro(PhiResolution, int, 2, 512);
  vtkGetMacro(PhiResolution, int);
  ///@}

  ///@{
  /** Roundness of the traceless superquadric's edges (1 round, 0.05 sharp). Default 0.3. */
  vtkSetClampMacro(EdgeSharpness, double, 0.05, 1.0);
  vtkGetMacro(EdgeSharpness, double);
  ///@}

  ///@{
  /** Kindlmann's sharpness gamma of SUPERQUADRIC glyphs. Default 3. */
  vtkSetClampMacro(Gamma, double, 0.0, 100.0);
  vtkGetMacro(Gamma, double);
  ///@}

  ///@{
  /** Which points get a glyph: ALL (default), STRIDE, RANDOM, JITTERED. */
  vtkSetClampMacro(SamplingMode, int, ALL, JITTERED);
  vtkGetMacro(SamplingMode, int);
  void SetSamplingModeToAll() { this->SetSamplingMode(ALL); }
  void SetSamplingModeToStride() { this->SetSamplingMode(STRIDE); }
  void SetSamplingModeToRandom() { this->SetSamplingMode(RANDOM); }
  void SetSamplingModeToJittered() { this->SetSamplingMode(JITTERED); }
  ///@}

  ///@{
  /** Point stride of STRIDE sampling. Default 1. */
  vtkSetClampMacro(Stride, int, 1, VTK_INT_MAX);
  vtkGetMacro(Stride, int);
  ///@}

  ///@{
  /** Number of glyphs of RANDOM and JITTERED sampling. Default 1000. */
  vtkSetClampMacro(MaximumNumberOfGlyphs, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(MaximumNumberOfGlyphs, vtkIdType);
  ///@}

  ///@{
  /** Seed of RANDOM and JITTERED sampling. Default 0. */
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /** Point normals "Normals". Default on. */
  vtkSetMacro(ComputeNormals, bool);
  vtkGetMacro(ComputeNormals, bool);
  vtkBooleanMacro(ComputeNormals, bool);
  ///@}

  ///@{
  /** RGB point colors "GlyphColors" and the "GlyphBand" array. Default on. */
  vtkSetMacro(ColorGlyphs, bool);
  vtkGetMacro(ColorGlyphs, bool);
  vtkBooleanMacro(ColorGlyphs, bool);
  ///@}

  ///@{
  /** Bands on the faces whose eigenvalues share a sign. Default on. */
  vtkSetMacro(Bands, bool);
  vtkGetMacro(Bands, bool);
  vtkBooleanMacro(Bands, bool);
  ///@}

  ///@{
  /** Half width of the bands relative to the glyph's radius across them. Default 0.15. */
  vtkSetClampMacro(BandWidth, double, 0.0, 1.0);
  vtkGetMacro(BandWidth, double);
  ///@}

  ///@{
  /** Lune-coordinate width of the neutral color blend and of the two-band glyphs. Default 0.1. */
  vtkSetClampMacro(NeutralWidth, double, 0.0, 1.0);
  vtkGetMacro(NeutralWidth, double);
  ///@}

  ///@{
  /** Colors (RGB in [0, 1]) of linear (default green), planar (red) and neutral (gray) glyphs. */
  vtkSetVector3Macro(LinearColor, double);
  vtkGetVector3Macro(LinearColor, double);
  vtkSetVector3Macro(PlanarColor, double);
  vtkGetVector3Macro(PlanarColor, double);
  vtkSetVector3Macro(NeutralColor, double);
  vtkGetVector3Macro(NeutralColor, double);
  ///@}

  ///@{
  /** How much of white the body color holds (bands are saturated). Default 0.45. */
  vtkSetClampMacro(BodyLightness, double, 0.0, 1.0);
  vtkGetMacro(BodyLightness, double);
  ///@}

  ///@{
  /** Copy the input point id and the tensor invariants to the glyph points. Default on. */
  vtkSetMacro(CopyInvariants, bool);
  vtkGetMacro(CopyInvariants, bool);
  vtkBooleanMacro(CopyInvariants, bool);
  ///@}

  ///@{
  /** vtkAlgorithm::SINGLE_PRECISION (default) or DOUBLE_PRECISION output points. */
  vtkSetClampMacro(OutputPointsPrecision, int, SINGLE_PRECISION, DOUBLE_PRECISION);
  vtkGetMacro(OutputPointsPrecision, int);
  ///@}

  /**
   * The sampled input point ids for @p numberOfPoints input points under the
   * current sampling settings (sorted, distinct); used by the GPU mapper too.
   */
#ifndef __VTK_WRAP__
  void SampleIds(vtkIdType numberOfPoints, std::vector<vtkIdType>& ids) const;
#endif

protected:
  vtkTracelessSuperquadricGlyphs();
  ~vtkTracelessSuperquadricGlyphs() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int GlyphType = TRACELESS_SUPERQUADRIC;
  bool Traceless = true;
  double ScaleFactor = 1.0;
  bool ScaleByMagnitude = true;
  bool ClampScaling = false;
  double MaxRadius = 1.0;
  double MinimumRadius = 0.1;
  int ThetaResolution = 16;
  int PhiResolution = 8;
  double EdgeSharpness = 0.3;
  double Gamma = 3.0;
  int SamplingMode = ALL;
  int Stride = 1;
  vtkIdType MaximumNumberOfGlyphs = 1000;
  int Seed = 0;
  bool ComputeNormals = true;
  bool ColorGlyphs = true;
  bool Bands = true;
  double BandWidth = 0.15;
  double NeutralWidth = 0.1;
  double LinearColor[3] = { 0.13, 0.70, 0.20 };
  double PlanarColor[3] = { 0.85, 0.16, 0.12 };
  double NeutralColor[3] = { 0.55, 0.55, 0.55 };
  double BodyLightness = 0.45;
  bool CopyInvariants = true;
  int OutputPointsPrecision = SINGLE_PRECISION;

private:
  vtkTracelessSuperquadricGlyphs(const vtkTracelessSuperquadricGlyphs&) = delete;
  void operator=(const vtkTracelessSuperquadricGlyphs&) = delete;
};

#endif
