/**
 * @class   vtkNRoSyStreamlines
 * @brief   streamlines of an N-RoSy field on a triangle mesh
 *
 * Same input as vtkNRoSySingularities on port 0. At every step the curve
 * follows the member vector closest to its previous direction (thesis 3.2.2),
 * with the representation vector interpolated linearly inside each triangle
 * and the curve walking straight across edges (midpoint rule). Seeds are the
 * points of the optional input on port 1 (SetSourceConnection; each is moved
 * to the closest surface point): from each, every distinct line direction
 * (N/2 of them for even N, N for odd N) is traced both ways. Without seeds,
 * or with EvenlySpaced on, evenly spaced streamlines (Jobard-Lefer style):
 * seeds at triangle centroids in a fixed order, curves stop near nearly
 * parallel curves; deterministic.
 *
 * Output: polylines with cell arrays SeedId (the seed point, or the seed
 * triangle of evenly spaced lines) and Family (the member index at the seed;
 * 0 for evenly spaced lines); field data RoSyOrder.
 *
 * @sa vtkNRoSySeparatrices
 */
#ifndef vtkNRoSyStreamlines_h
#define vtkNRoSyStreamlines_h

#include "TensorScopeFiltersNRoSyModule.h"
#include "vtkPolyDataAlgorithm.h"

class vtkNRoSyStreamlinesInternals;

class TENSORSCOPEFILTERSNROSY_EXPORT vtkNRoSyStreamlines : public vtkPolyDataAlgorithm
{
public:
  static vtkNRoSyStreamlines* New();
  vtkTypeMacro(vtkNRoSyStreamlines, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The seed points (optional).
  void SetSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /** Order N of the field; 0 (the default) takes field data "RoSyOrder". */
  vtkSetMacro(Order, int);
  vtkGetMacro(Order, int);
  ///@}

  ///@{
  /** Evenly spaced seeding even when seeds are connected. Default off. */
  vtkSetMacro(EvenlySpaced, bool);
  vtkGetMacro(EvenlySpaced, bool);
  vtkBooleanMacro(EvenlySpaced, bool);
  ///@}

  ///@{
  /** Separation of evenly spaced lines, in bounding-box diagonals. Default 0.03. */
  vtkSetClampMacro(SeparationDistance, double, 1e-6, 1.0);
  vtkGetMacro(SeparationDistance, double);
  ///@}

  ///@{
  /** Lines stop at this fraction of the separation from others. Default 0.5. */
  vtkSetClampMacro(TestDistanceRatio, double, 0.01, 1.0);
  vtkGetMacro(TestDistanceRatio, double);
  ///@}

  ///@{
  /** Step length, in mean edge lengths. Default 0.25. */
  vtkSetClampMacro(StepLength, double, 1e-6, 100.0);
  vtkGetMacro(StepLength, double);
  ///@}

  ///@{
  /** Maximum length of each half line, in bounding-box diagonals. Default 1. */
  vtkSetClampMacro(MaximumLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumLength, double);
  ///@}

  ///@{
  /** Maximum number of steps of each half line. Default 4000. */
  vtkSetClampMacro(MaximumNumberOfSteps, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaximumNumberOfSteps, int);
  ///@}

protected:
  vtkNRoSyStreamlines();
  ~vtkNRoSyStreamlines() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Order = 0;
  bool EvenlySpaced = false;
  double SeparationDistance = 0.03;
  double TestDistanceRatio = 0.5;
  double StepLength = 0.25;
  double MaximumLength = 1.0;
  int MaximumNumberOfSteps = 4000;

private:
  // The prepared surface (mesh, frames), reused while the input's points
  // and triangles are unchanged (tsNRoSyInput.h).
  vtkNRoSyStreamlinesInternals* Internals;

  vtkNRoSyStreamlines(const vtkNRoSyStreamlines&) = delete;
  void operator=(const vtkNRoSyStreamlines&) = delete;
};

#endif
