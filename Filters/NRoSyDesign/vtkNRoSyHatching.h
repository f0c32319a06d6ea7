/**
 * @class   vtkNRoSyHatching
 * @brief   pen-and-ink hatch strokes guided by a 4-RoSy (or 2-RoSy) field (thesis 3.5.1)
 *
 * Input: a vtkPolyData of triangles with a 3-component point array of member
 * vectors (input array 0, default the active vectors) of order N = 2 or 4
 * (Order, or field data "RoSyOrder" when Order is 0), e.g. the cross field
 * of vtkCurvatureTensor (Hertzmann and Zorin), edited by
 * vtkNRoSyTopologyEditor.
 *
 * The tone is the Lambert shading ambient + (1 - ambient) max(0, n.l) of
 * the vertex normals for the light direction l. Hatches are evenly spaced
 * streamlines (tsNRoSyStrokes.h) of one family everywhere the tone is below
 * WhiteThreshold (at a seed the hatch member is the line direction most
 * nearly perpendicular to the light's tangent part, so strokes run along the
 * shading contours); with CrossHatching, a second family (the other member
 * of a 4-RoSy; the perpendicular line field of a 2-RoSy) where the tone is
 * below CrossThreshold. The spacing grows linearly with the tone from
 * MinimumSeparation (tone 0) to MaximumSeparation (tone WhiteThreshold), so
 * darker regions get more ink. Deterministic.
 *
 * Output: polylines on the surface with cell data Family (0 hatch, 1 cross
 * hatch) and MeanTone, point data Tone and Normals (of the triangle under
 * each point); field data RoSyOrder. Render them
 * as lines over the shaded surface (tensorscope.hatching_picture in Python,
 * `tensorscope rosy-design --hatching` on the command line).
 *
 * Bad input (vtkErrorMacro, empty output): the mesh errors of the N-RoSy
 * filters, no field, N other than 2 and 4, a zero light direction,
 * MinimumSeparation > MaximumSeparation.
 *
 * @sa vtkNRoSyRemeshingLines vtkCurvatureTensor vtkNRoSyStreamlines
 */
#ifndef vtkNRoSyHatching_h
#define vtkNRoSyHatching_h

#include "TensorScopeFiltersNRoSyDesignModule.h"
#include "vtkPolyDataAlgorithm.h"

class TENSORSCOPEFILTERSNROSYDESIGN_EXPORT vtkNRoSyHatching : public vtkPolyDataAlgorithm
{
public:
  static vtkNRoSyHatching* New();
  vtkTypeMacro(vtkNRoSyHatching, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Order N (2 or 4); 0 (default): field data "RoSyOrder". */
  vtkSetClampMacro(Order, int, 0, 64);
  vtkGetMacro(Order, int);
  ///@}

  ///@{
  /** Direction towards the light (need not be unit). Default (1, 1, 1). */
  vtkSetVector3Macro(LightDirection, double);
  vtkGetVector3Macro(LightDirection, double);
  ///@}

  ///@{
  /** Ambient part of the tone. Default 0.1. */
  vtkSetClampMacro(Ambient, double, 0.0, 1.0);
  vtkGetMacro(Ambient, double);
  ///@}

  ///@{
  /** Stroke spacing at tone 0 and at WhiteThreshold, in bounding-box diagonals. Defaults 0.01 and 0.04. */
  vtkSetClampMacro(MinimumSeparation, double, 1e-6, 1.0);
  vtkGetMacro(MinimumSeparation, double);
  vtkSetClampMacro(MaximumSeparation, double, 1e-6, 1.0);
  vtkGetMacro(MaximumSeparation, double);
  ///@}

  ///@{
  /** No strokes where the tone is at least WhiteThreshold. Default 0.9. */
  vtkSetClampMacro(WhiteThreshold, double, 0.0, 1.0);
  vtkGetMacro(WhiteThreshold, double);
  ///@}

  ///@{
  /** Cross hatches where the tone is below CrossThreshold. Default 0.45. */
  vtkSetClampMacro(CrossThreshold, double, 0.0, 1.0);
  vtkGetMacro(CrossThreshold, double);
  vtkSetMacro(CrossHatching, bool);
  vtkGetMacro(CrossHatching, bool);
  vtkBooleanMacro(CrossHatching, bool);
  ///@}

  ///@{
  /** Strokes stop at this fraction of the local spacing from parallel strokes. Default 0.5. */
  vtkSetClampMacro(TestDistanceRatio, double, 0.01, 1.0);
  vtkGetMacro(TestDistanceRatio, double);
  ///@}

  ///@{
  /** Step length, in mean edge lengths. Default 0.25. */
  vtkSetClampMacro(StepLength, double, 1e-3, 10.0);
  vtkGetMacro(StepLength, double);
  ///@}

  ///@{
  /** Maximum length of each half stroke, in bounding-box diagonals. Default 1. */
  vtkSetClampMacro(MaximumLength, double, 1e-6, 1e6);
  vtkGetMacro(MaximumLength, double);
  ///@}

  ///@{
  /** Maximum number of steps of each half stroke. Default 4000. */
  vtkSetClampMacro(MaximumNumberOfSteps, int, 1, 100000000);
  vtkGetMacro(MaximumNumberOfSteps, int);
  ///@}

protected:
  vtkNRoSyHatching();
  ~vtkNRoSyHatching() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Order = 0;
  double LightDirection[3] = { 1.0, 1.0, 1.0 };
  double Ambient = 0.1;
  double MinimumSeparation = 0.01;
  double MaximumSeparation = 0.04;
  double WhiteThreshold = 0.9;
  double CrossThreshold = 0.45;
  bool CrossHatching = true;
  double TestDistanceRatio = 0.5;
  double StepLength = 0.25;
  double MaximumLength = 1.0;
  int MaximumNumberOfSteps = 4000;

private:
  vtkNRoSyHatching(const vtkNRoSyHatching&) = delete;
  void operator=(const vtkNRoSyHatching&) = delete;
};

#endif
