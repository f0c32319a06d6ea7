/**
 * @class   vtkNRoSyRemeshingLines
 * @brief   evenly spaced 4-RoSy streamlines with the separatrices included: seeds of quad-dominant remeshing (thesis 3.5.2)
 *
 * Input: a vtkPolyData of triangles with a 3-component point array of member
 * vectors (input array 0, default the active vectors) and the order N
 * (Order, or field data "RoSyOrder"); N = 4 is the quad-remeshing case
 * (Fig. 3.4, 3.15), any N >= 1 works.
 *
 * First the separatrices of every singularity (eq. 3.10, 3.13; as
 * vtkNRoSySeparatrices) are traced, each kept up to where it reaches another
 * singularity (it then ends on it), comes within TestDistanceRatio *
 * SeparationDistance of a nearly parallel line, or leaves the mesh; then
 * evenly spaced streamlines of every family fill the surface around them
 * (Jobard-Lefer placement, tsNRoSyStrokes.h; lines stop near parallel lines,
 * near themselves further back, at singularities and at the boundary).
 * Deterministic.
 *
 * Output: polylines with cell data Family (for N = 4: 0 is the line
 * direction closer to ReferenceDirection at the seed, a labelling
 * convention), IsSeparatrix (1/0), SingularityId (the singularity of a
 * separatrix in vtkNRoSySingularities order, -1 otherwise), StartEnd and
 * EndEnd (why each end ended: 0 singularity, 1 boundary, 2 separation,
 * 4 other: step limit, weak field, sharp turn), point data Normals (of
 * the triangle under each point); field data RoSyOrder,
 * NumberOfSingularities, NumberOfSeparatrices.
 *
 * Bad input (vtkErrorMacro, empty output): the mesh errors of the N-RoSy
 * filters, no field.
 *
 * @sa vtkNRoSySeparatrices vtkNRoSyStreamlines vtkNRoSyHatching
 */
#ifndef vtkNRoSyRemeshingLines_h
#define vtkNRoSyRemeshingLines_h

#include "TensorScopeFiltersNRoSyDesignModule.h"
#include "vtkPolyDataAlgorithm.h"

class TENSORSCOPEFILTERSNROSYDESIGN_EXPORT vtkNRoSyRemeshingLines : public vtkPolyDataAlgorithm
{
public:
  static vtkNRoSyRemeshingLines* New();
  vtkTypeMacro(vtkNRoSyRemeshingLines, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Order N; 0 (default): field data "RoSyOrder". */
  vtkSetClampMacro(Order, int, 0, 64);
  vtkGetMacro(Order, int);
  ///@}

  ///@{
  /** Line separation d_sep, in bounding-box diagonals. Default 0.03. */
  vtkSetClampMacro(SeparationDistance, double, 1e-6, 1.0);
  vtkGetMacro(SeparationDistance, double);
  ///@}

  ///@{
  /** Lines stop at this fraction of d_sep from parallel lines. Default 0.5. */
  vtkSetClampMacro(TestDistanceRatio, double, 0.01, 1.0);
  vtkGetMacro(TestDistanceRatio, double);
  ///@}

  ///@{
  /** Trace the separatrices first and keep them. Default on. */
  vtkSetMacro(IncludeSeparatrices, bool);
  vtkGetMacro(IncludeSeparatrices, bool);
  vtkBooleanMacro(IncludeSeparatrices, bool);
  ///@}

  ///@{
  /** Axis of the Family labels. Default (1, 0, 0). */
  vtkSetVector3Macro(ReferenceDirection, double);
  vtkGetVector3Macro(ReferenceDirection, double);
  ///@}

  ///@{
  /** Step length, in mean edge lengths. Default 0.25. */
  vtkSetClampMacro(StepLength, double, 1e-3, 10.0);
  vtkGetMacro(StepLength, double);
  ///@}

  ///@{
  /** Maximum number of steps of each half line (and separatrix). Default 20000. */
  vtkSetClampMacro(MaximumNumberOfSteps, int, 1, 100000000);
  vtkGetMacro(MaximumNumberOfSteps, int);
  ///@}

protected:
  vtkNRoSyRemeshingLines();
  ~vtkNRoSyRemeshingLines() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Order = 0;
  double SeparationDistance = 0.03;
  double TestDistanceRatio = 0.5;
  bool IncludeSeparatrices = true;
  double ReferenceDirection[3] = { 1.0, 0.0, 0.0 };
  double StepLength = 0.25;
  int MaximumNumberOfSteps = 20000;

private:
  vtkNRoSyRemeshingLines(const vtkNRoSyRemeshingLines&) = delete;
  void operator=(const vtkNRoSyRemeshingLines&) = delete;
};

#endif
