/**
 * @class   vtkNRoSyLIC2D
 * @brief   line integral convolution of a planar N-RoSy field (thesis 4.1)
 *
 * vtkNRoSyLIC2D renders a planar N-RoSy field as a LIC texture that shows
 * all N directions at every pixel. The field is one member vector per point
 * (2 or 3 components; only x and y are used; its length is the strength,
 * zero marks a singular point), chosen with SetInputArrayToProcess (default:
 * the active point vectors, else the first 2- or 3-component point array),
 * and the order N (the Order property, or when Order is 0 the field data
 * array "RoSyOrder" of the input).
 *
 * Input:
 * - vtkImageData in the XY plane (one slice): the output has the same
 *   geometry, one LIC pixel per input point. Non-square spacing maps member
 *   vectors into pixel units first;
 * - or a planar triangle mesh (vtkPolyData, all points at one z): its
 *   representation vectors (eq. 3.1) are interpolated linearly over each
 *   triangle onto an image of Resolution x Resolution square pixels whose
 *   side spans the longer side of its bounds (the mesh centred along the
 *   shorter one). Pixels outside the mesh are 0 in "LIC" and in the point
 *   array "vtkValidPointMask".
 *
 * Algorithm (tsNRoSyLIC.h): decomposition into M = N (odd N) or N/2 (even N)
 * member vector fields with the breaking-angle rule of 4.1.1.1 and a second
 * set with breaking angles shifted by pi/N (4.1.1.3); a box-kernel LIC of each
 * member field over one binary white-noise texture (4.1.1.2); uniform
 * blending into I and I'; blending of I and I' with the weights cos^2 and
 * sin^2 of half the representation angle, which vanish on the breaking lines
 * of the respective set (4.1.1.3); contrast correction P = s sqrt(M)(P - 0.5)
 * + 0.5 (eq. 4.3, s = ContrastEnhancement). With Naive on, the naive N-RoSy
 * LIC of 4.2 instead (the benchmark baseline). The result, clamped to
 * [0, 1], is the float point array "LIC" (active scalars). Row-parallel
 * (vtkSMPTools); the result does not depend on the number of threads.
 *
 * With OutputIntermediates on, also: "I0" ... "I<M-1>" (member images),
 * "IPrime0" ... (images of the shifted set), "I", "IPrime" (their uniform
 * blends before contrast correction) and "WeightI" (the weight of I).
 *
 * @warning Empty inputs, missing or non-finite field arrays, arrays with
 * other than 2 or 3 components, N <= 0, fields that are zero everywhere,
 * images that are not one XY slice and meshes that are not planar (or not
 * in a plane of constant z) are rejected with an error and an empty output.
 *
 * @sa vtkNRoSySurfaceLICMapper vtkLineIntegralConvolution2D
 */
#ifndef vtkNRoSyLIC2D_h
#define vtkNRoSyLIC2D_h

#include "TensorScopeFiltersNRoSyLICModule.h"
#include "vtkImageAlgorithm.h"

class TENSORSCOPEFILTERSNROSYLIC_EXPORT vtkNRoSyLIC2D : public vtkImageAlgorithm
{
public:
  static vtkNRoSyLIC2D* New();
  vtkTypeMacro(vtkNRoSyLIC2D, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Order N of the N-RoSy field. 0 (the default) reads it from the input's
   * field data array "RoSyOrder"; negative values are an error.
   */
  vtkSetMacro(Order, int);
  vtkGetMacro(Order, int);
  ///@}

  ///@{
  /**
   * Total length of the box convolution kernel in pixels (half forward,
   * half backward along the streamline). Default 20.
   */
  vtkSetClampMacro(KernelLength, double, 0.0, 1.0e4);
  vtkGetMacro(KernelLength, double);
  ///@}

  ///@{
  /**
   * Integration step in pixels (midpoint rule). Default 0.5.
   */
  vtkSetClampMacro(StepSize, double, 0.01, 100.0);
  vtkGetMacro(StepSize, double);
  ///@}

  ///@{
  /**
   * Noise texels along x; 0 (the default) for one texel per pixel. Smaller
   * values give coarser, wider streaks.
   */
  vtkSetClampMacro(NoiseResolution, int, 0, 1 << 16);
  vtkGetMacro(NoiseResolution, int);
  ///@}

  ///@{
  /**
   * Seed of the white-noise texture. Default 1.
   */
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /**
   * Contrast correction of eq. 4.3 (restores the standard deviation lost by
   * blending M images). Default on.
   */
  vtkSetMacro(ContrastCorrection, bool);
  vtkGetMacro(ContrastCorrection, bool);
  vtkBooleanMacro(ContrastCorrection, bool);
  ///@}

  ///@{
  /**
   * Enhancement factor s of the contrast correction, P = s sqrt(M)(P - 0.5)
   * + 0.5: 1 restores the contrast of a single LIC image, larger values
   * enhance it. Default 1.4 (the thesis' value).
   */
  vtkSetClampMacro(ContrastEnhancement, double, 0.0, 100.0);
  vtkGetMacro(ContrastEnhancement, double);
  ///@}

  ///@{
  /**
   * Also output the intermediate images (see the class description).
   * Default off.
   */
  vtkSetMacro(OutputIntermediates, bool);
  vtkGetMacro(OutputIntermediates, bool);
  vtkBooleanMacro(OutputIntermediates, bool);
  ///@}

  ///@{
  /**
   * Use the naive N-RoSy LIC (4.2: at every step the member closest to the
   * previous direction) instead of the decomposition. Default off.
   */
  vtkSetMacro(Naive, bool);
  vtkGetMacro(Naive, bool);
  vtkBooleanMacro(Naive, bool);
  ///@}

  ///@{
  /**
   * Fast LIC (Stalling and Hege): every traced streamline serves all pixels
   * it crosses instead of one, which the decomposition into plain member
   * vector fields allows; about 4x faster, slightly smoother images. Ignored
   * with Naive. Default off (one kernel per pixel, as in the thesis).
   */
  vtkSetMacro(FastLIC, bool);
  vtkGetMacro(FastLIC, bool);
  vtkBooleanMacro(FastLIC, bool);
  ///@}

  ///@{
  /**
   * Output image size (Resolution x Resolution pixels) for triangle-mesh
   * input. Ignored for image input. Default 512.
   */
  vtkSetClampMacro(Resolution, int, 2, 1 << 14);
  vtkGetMacro(Resolution, int);
  ///@}

protected:
  vtkNRoSyLIC2D();
  ~vtkNRoSyLIC2D() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Order = 0;
  double KernelLength = 20.0;
  double StepSize = 0.5;
  int NoiseResolution = 0;
  int Seed = 1;
  bool ContrastCorrection = true;
  double ContrastEnhancement = 1.4;
  bool OutputIntermediates = false;
  bool Naive = false;
  bool FastLIC = false;
  int Resolution = 512;

private:
  vtkNRoSyLIC2D(const vtkNRoSyLIC2D&) = delete;
  void operator=(const vtkNRoSyLIC2D&) = delete;
};

#endif
