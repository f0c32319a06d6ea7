/**
 * @class   vtkNRoSySurfaceLICMapper
 * @brief   paints the N-RoSy line integral convolution of a field on a
 *          triangle surface, in image space on the GPU (thesis 4.1.3)
 *
 * Input: a vtkPolyData of triangles with a 3-component point array of member
 * vectors (input array 0, by default the active vectors): one tangent member
 * of the N-RoSy per vertex (DESIGN.md, tsNRoSyInput.h); the order N is the
 * Order property or, when it is 0, the input's field data "RoSyOrder".
 *
 * Every render (our method, 4.1):
 *  - the surface is drawn M times (M = N for odd N, N/2 for even N) into an
 *    off-screen framebuffer; the vertex shader forms the N members of each
 *    vertex as rotations by 2 pi j / N *in the tangent plane* (the surface
 *    subtlety of 4.1.3: on the screen they are not rotations of each
 *    other), projects them to the screen (view x, y), takes as V_0 the
 *    member whose screen angle is closest to 0 and as V'_0 the one closest
 *    to pi/N (breaking angles shifted by pi/N, 4.1.1.3), and outputs V_k,
 *    V'_k, the members k steps further in the tangent plane, as unit
 *    screen vectors; the fragment shader writes them, the lit surface color,
 *    the weight of I and the depth;
 *  - each of the 2M member images is convolved by VTK's GPU LIC
 *    (vtkLineIntegralConvolution2D: box kernel, RK4 steps of StepSize pixels,
 *    no enhancement passes) over one shared binary white-noise texture
 *    (tsNRoSyLIC.h's MakeWhiteNoise) and accumulated (additive blending);
 *  - a shader blends the sums uniformly into I and I' and those with the
 *    CPU core's weights (cos^2 and sin^2 of half N times the screen angle of
 *    V_0, see tsNRoSyLIC.h), and writes P and the surface mask into a float
 *    texture; mu, the mean of P over the surface, comes from one read-back
 *    of that texture (2 floats a pixel; GetLastMean);
 *  - the last pass applies the contrast correction P = s sqrt(M)(P - mu) + mu
 *    (eq. 4.3, enhancement s), multiplies by the lit surface color (VTK's
 *    lighting of the actor's property: diffuse shading of a white surface by
 *    default) and writes the result with the surface's depth into the
 *    renderer's framebuffer, so other actors (e.g. vtkNRoSySurfaceLICOverlays)
 *    composite by depth.
 *
 * With NaiveLIC on (the baseline of 4.2) the surface is drawn once with the
 * screen projections of the member V_0 and of its tangent-plane quarter turn,
 * from which a fragment shader rebuilds all N screen members per pixel; per
 * pixel it traces M streamlines (midpoint steps), each step branching to the
 * member closest to the previous direction, over the same noise, then the
 * same blending-free contrast correction and lighting.
 *
 * Bad input (no or wrong array, N <= 0, cells other than triangles, a zero
 * or non-finite field) raises one error per change of input or settings and
 * renders nothing.
 *
 * @warning Screen directions are the view-space x, y of the projected
 * members, as in VTK's Surface LIC: exact for parallel projection,
 * approximate for perspective away from the view axis. Members are chosen
 * per vertex and interpolated: a triangle across a screen-space breaking
 * line mixes two members (the blending removes that artifact, 4.1.1.3).
 * Picking, selection and composite parallel rendering are not supported.
 *
 * @sa vtkNRoSyLIC2D vtkSurfaceLICMapper vtkLineIntegralConvolution2D
 * vtkNRoSySurfaceLICOverlays
 */
#ifndef vtkNRoSySurfaceLICMapper_h
#define vtkNRoSySurfaceLICMapper_h

#include "TensorScopeRenderingNRoSyLICModule.h"
#include "vtkOpenGLPolyDataMapper.h"

class TENSORSCOPERENDERINGNROSYLIC_EXPORT vtkNRoSySurfaceLICMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkNRoSySurfaceLICMapper* New();
  vtkTypeMacro(vtkNRoSySurfaceLICMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Order N of the N-RoSy; 0 (default) takes field data "RoSyOrder". */
  vtkSetMacro(Order, int);
  vtkGetMacro(Order, int);
  ///@}

  ///@{
  /** Total length of the box kernel, in pixels. Default 20 (as vtkNRoSyLIC2D). */
  vtkSetClampMacro(KernelLength, double, 0.0, 10000.0);
  vtkGetMacro(KernelLength, double);
  ///@}

  ///@{
  /**
   * Integration step, in pixels. Default 0.5. The LIC takes
   * floor(KernelLength / (2 StepSize)) steps each way.
   */
  vtkSetClampMacro(StepSize, double, 0.01, 100.0);
  vtkGetMacro(StepSize, double);
  ///@}

  ///@{
  /**
   * Side of the square noise texture in texels, tiled over the image; 0
   * (default): the size of the viewport, one texel per pixel.
   */
  vtkSetClampMacro(NoiseTextureSize, int, 0, 8192);
  vtkGetMacro(NoiseTextureSize, int);
  ///@}

  ///@{
  /** Seed of the binary white noise. Default 1 (as vtkNRoSyLIC2D). */
  vtkSetMacro(NoiseSeed, int);
  vtkGetMacro(NoiseSeed, int);
  ///@}

  ///@{
  /** Contrast correction of eq. 4.3 on or off. Default on. */
  vtkSetMacro(ContrastCorrection, bool);
  vtkGetMacro(ContrastCorrection, bool);
  vtkBooleanMacro(ContrastCorrection, bool);
  ///@}

  ///@{
  /** Enhancement s of P = s sqrt(M)(P - mu) + mu. Default 1.4 (thesis). */
  vtkSetClampMacro(ContrastEnhancement, double, 0.0, 100.0);
  vtkGetMacro(ContrastEnhancement, double);
  ///@}

  ///@{
  /**
   * Multiply the LIC by the lit surface color (VTK's lighting of the actor's
   * property). Default on; off paints the corrected LIC gray values.
   */
  vtkSetMacro(Lighting, bool);
  vtkGetMacro(Lighting, bool);
  vtkBooleanMacro(Lighting, bool);
  ///@}

  ///@{
  /** The naive N-RoSy LIC (4.2) instead of our method. Default off. */
  vtkSetMacro(NaiveLIC, bool);
  vtkGetMacro(NaiveLIC, bool);
  vtkBooleanMacro(NaiveLIC, bool);
  ///@}

  /** M, the number of member fields of the last render (0 before). */
  vtkGetMacro(NumberOfMemberFields, int);

  /** Line integral convolutions run at the last render: 2M, or 1 (naive). */
  vtkGetMacro(NumberOfLICPasses, int);

  /** Whether the last render painted the surface (false on bad input). */
  vtkGetMacro(LastRenderPainted, bool);

  /** mu of the last render: the mean of the blended P over the surface. */
  vtkGetMacro(LastMean, double);

  /** Number of surface pixels of the last render. */
  vtkGetMacro(LastSurfacePixels, vtkIdType);

  void RenderPiece(vtkRenderer* ren, vtkActor* act) override;
  void ReleaseGraphicsResources(vtkWindow* win) override;

protected:
  vtkNRoSySurfaceLICMapper();
  ~vtkNRoSySurfaceLICMapper() override;

  void BuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderValues(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;

  /// Validates the input and builds the drawn surface; false (error) on bad input.
  bool PrepareInput(vtkPolyData* input);

  int Order = 0;
  double KernelLength = 20.0;
  double StepSize = 0.5;
  int NoiseTextureSize = 0;
  int NoiseSeed = 1;
  bool ContrastCorrection = true;
  double ContrastEnhancement = 1.4;
  bool Lighting = true;
  bool NaiveLIC = false;

  int NumberOfMemberFields = 0;
  int NumberOfLICPasses = 0;
  bool LastRenderPainted = false;
  double LastMean = 0.5;
  vtkIdType LastSurfacePixels = 0;

private:
  vtkNRoSySurfaceLICMapper(const vtkNRoSySurfaceLICMapper&) = delete;
  void operator=(const vtkNRoSySurfaceLICMapper&) = delete;

  class Internals;
  Internals* Internal;
};

#endif
