/**
 * @class   vtkHyperstreamlineTubes
 * @brief   square streamtubes and elliptical hyperstreamline tubes around hyperstreamlines
 *
 * The rendering helper of vtkHyperstreamlines. Its input is that filter's
 * output (polylines with the point arrays "Tangent", "TransverseEigenvector1",
 * "TransverseEigenvector2" and "TransverseEigenvalues"); the output is a
 * closed surface around every line with point normals:
 *
 * - SQUARE (default): square streamtubes (thesis 5.5.2, Fig. 5.14) whose four
 *   faces follow the two other eigenvectors (the faces are normal to
 *   TransverseEigenvector1 and TransverseEigenvector2), side 2 x Radius;
 *   each face has its own vertices, so the faces are shaded flat.
 * - ELLIPTICAL: hyperstreamline tubes (Delmarcelle and Hesselink 1993): an
 *   ellipse with NumberOfSides vertices whose semi-axes along the two other
 *   eigenvectors are Radius x |eigenvalue| / (the largest |transverse
 *   eigenvalue| of the input) (at least MinimumRadiusFactor x Radius).
 *
 * Tapering (TaperingOn) narrows the tubes towards both line ends over
 * TaperLength radii (cross-section scaled by sqrt(d / TaperLength), d the arc
 * length to the nearer end), the tapered streamtubes of thesis 5.5.2.
 * Capping closes the ends. All point data of the input ("Eigenvalues",
 * "ArcLength", ...) are passed to the tube vertices and all cell data to the
 * tube faces, so the tubes can be colored by eigenvalue.
 *
 * VTK's vtkTubeFilter builds only circular (or regular polygonal)
 * cross-sections of one radius around a normal; it cannot make elliptical
 * cross-sections or faces aligned with an independent frame, so the
 * cross-sections are swept here along the lines' own eigenvector frames.
 *
 * @sa vtkHyperstreamlines vtkTubeFilter
 */
#ifndef vtkHyperstreamlineTubes_h
#define vtkHyperstreamlineTubes_h

#include "TensorScopeFiltersStreamlinesModule.h"
#include "vtkPolyDataAlgorithm.h"

class TENSORSCOPEFILTERSSTREAMLINES_EXPORT vtkHyperstreamlineTubes : public vtkPolyDataAlgorithm
{
public:
  static vtkHyperstreamlineTubes* New();
  vtkTypeMacro(vtkHyperstreamlineTubes, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum TubeShapes
  {
    SQUARE = 0,
    ELLIPTICAL = 1
  };

  ///@{
  /** SQUARE (default) or ELLIPTICAL cross-sections. */
  vtkSetClampMacro(TubeShape, int, SQUARE, ELLIPTICAL);
  vtkGetMacro(TubeShape, int);
  void SetTubeShapeToSquare() { this->SetTubeShape(SQUARE); }
  void SetTubeShapeToElliptical() { this->SetTubeShape(ELLIPTICAL); }
  ///@}

  ///@{
  /**
   * Half-width of the tubes (the largest semi-axis of elliptical ones), in
   * world units; 0 (the default) means 0.2 times the lines' separation
   * distance (field data "SeparationDistance" of vtkHyperstreamlines) or,
   * without one, 0.005 of the bounding-box diagonal.
   */
  vtkSetClampMacro(Radius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /** Vertices of elliptical cross-sections. Default 12. */
  vtkSetClampMacro(NumberOfSides, int, 3, 256);
  vtkGetMacro(NumberOfSides, int);
  ///@}

  ///@{
  /** Smallest semi-axis of elliptical tubes relative to Radius. Default 0.1. */
  vtkSetClampMacro(MinimumRadiusFactor, double, 0.0, 1.0);
  vtkGetMacro(MinimumRadiusFactor, double);
  ///@}

  ///@{
  /** Narrow the tubes towards the line ends. Default off. */
  vtkSetMacro(Tapering, bool);
  vtkGetMacro(Tapering, bool);
  vtkBooleanMacro(Tapering, bool);
  ///@}

  ///@{
  /** Length of the tapered ends, in radii. Default 10. */
  vtkSetClampMacro(TaperLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TaperLength, double);
  ///@}

  ///@{
  /** Close the tube ends. Default on. */
  vtkSetMacro(Capping, bool);
  vtkGetMacro(Capping, bool);
  vtkBooleanMacro(Capping, bool);
  ///@}

protected:
  vtkHyperstreamlineTubes();
  ~vtkHyperstreamlineTubes() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int TubeShape = SQUARE;
  double Radius = 0.0;
  int NumberOfSides = 12;
  double MinimumRadiusFactor = 0.1;
  bool Tapering = false;
  double TaperLength = 10.0;
  bool Capping = true;

private:
  vtkHyperstreamlineTubes(const vtkHyperstreamlineTubes&) = delete;
  void operator=(const vtkHyperstreamlineTubes&) = delete;
};

#endif
