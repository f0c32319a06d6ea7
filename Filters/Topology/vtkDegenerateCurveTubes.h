/**
 * @class   vtkDegenerateCurveTubes
 * @brief   tubes along degenerate curves and spheres at transition points
 *
 * The rendering helper of vtkDegenerateCurves (thesis 6.3): input 0 is its
 * curves output, optional input 1 its transition points. The output is one
 * polydata of tubes (vtkTubeFilter) around the curves and spheres at the
 * transition points, with an RGB point array "Colors" (the active scalars):
 * linear wedge green, linear trisector blue, planar wedge yellow, planar
 * trisector red, and transition points in white, larger than the tubes.
 * Render it with scalar coloring in direct (RGB) mode.
 *
 * The radii are fractions of the curves' bounding-box diagonal unless given
 * absolutely.
 */
#ifndef vtkDegenerateCurveTubes_h
#define vtkDegenerateCurveTubes_h

#include "TensorScopeFiltersTopologyModule.h"
#include "vtkPolyDataAlgorithm.h"

class TENSORSCOPEFILTERSTOPOLOGY_EXPORT vtkDegenerateCurveTubes : public vtkPolyDataAlgorithm
{
public:
  static vtkDegenerateCurveTubes* New();
  vtkTypeMacro(vtkDegenerateCurveTubes, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The transition points (vtkDegenerateCurves' second output).
  void SetTransitionPointsConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(1, output);
  }

  ///@{
  /** Tube radius; 0 (the default) means 0.004 of the bounding-box diagonal. */
  vtkSetClampMacro(TubeRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TubeRadius, double);
  ///@}
  ///@{
  /** Sphere radius of transition points, relative to the tube radius. Default 3. */
  vtkSetClampMacro(SphereRadiusFactor, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SphereRadiusFactor, double);
  ///@}
  ///@{
  /** Sides of the tubes. Default 12. */
  vtkSetClampMacro(NumberOfSides, int, 3, 256);
  vtkGetMacro(NumberOfSides, int);
  ///@}

protected:
  vtkDegenerateCurveTubes();
  ~vtkDegenerateCurveTubes() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double TubeRadius = 0.0;
  double SphereRadiusFactor = 3.0;
  int NumberOfSides = 12;

private:
  vtkDegenerateCurveTubes(const vtkDegenerateCurveTubes&) = delete;
  void operator=(const vtkDegenerateCurveTubes&) = delete;
};

#endif
