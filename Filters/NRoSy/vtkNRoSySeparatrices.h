/**
 * @class   vtkNRoSySeparatrices
 * @brief   separatrices of the singularities of an N-RoSy field on a triangle mesh
 *
 * Same input as vtkNRoSySingularities (triangles, a 3-component point array
 * of member vectors, Order or field data "RoSyOrder"). For every singularity
 * the linearization DS of the representation field in its triangle gives the
 * separatrix directions: the roots on the unit circle of an (N+1)-degree
 * polynomial equivalent to eq. 3.10, solved as a companion-matrix eigenvalue
 * problem; for odd N the incoming ones of eq. 3.13 too (thesis 3.2.2). Each
 * separatrix is traced from the point SeedOffset away from the singularity
 * along its direction (outgoing: following the field, incoming: its
 * negative), as in vtkNRoSyStreamlines.
 *
 * Output: one polyline per separatrix, starting at the singularity; cell
 * arrays SingularityId, Incoming (0/1), Order (N), IndexNumerator (k of the
 * singularity) and Length; field data RoSyOrder.
 *
 * The separatrices are traced in parallel (vtkSMPTools), one task per
 * singularity, and output in singularity order: the same for any number of
 * threads. Like vtkNRoSySingularities the filter keeps its prepared mesh
 * (edge map, normals, frames) while the input surface is unchanged.
 *
 * @sa vtkNRoSySingularities vtkNRoSyStreamlines
 */
#ifndef vtkNRoSySeparatrices_h
#define vtkNRoSySeparatrices_h

#include "TensorScopeFiltersNRoSyModule.h"
#include "vtkPolyDataAlgorithm.h"

class vtkNRoSySeparatricesInternals;

class TENSORSCOPEFILTERSNROSY_EXPORT vtkNRoSySeparatrices : public vtkPolyDataAlgorithm
{
public:
  static vtkNRoSySeparatrices* New();
  vtkTypeMacro(vtkNRoSySeparatrices, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Order N of the field; 0 (the default) takes field data "RoSyOrder". */
  vtkSetMacro(Order, int);
  vtkGetMacro(Order, int);
  ///@}

  ///@{
  /** Step length, in mean edge lengths. Default 0.25. */
  vtkSetClampMacro(StepLength, double, 1e-6, 100.0);
  vtkGetMacro(StepLength, double);
  ///@}

  ///@{
  /** Distance of the first traced point from the singularity, in mean edge lengths. Default 0.5. */
  vtkSetClampMacro(SeedOffset, double, 1e-6, 100.0);
  vtkGetMacro(SeedOffset, double);
  ///@}

  ///@{
  /** Maximum length of a separatrix, in bounding-box diagonals. Default 1. */
  vtkSetClampMacro(MaximumLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumLength, double);
  ///@}

  ///@{
  /** Maximum number of steps of a separatrix. Default 10000. */
  vtkSetClampMacro(MaximumNumberOfSteps, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaximumNumberOfSteps, int);
  ///@}

  ///@{
  /** Keep the incoming separatrices of odd N. Default on. */
  vtkSetMacro(IncludeIncoming, bool);
  vtkGetMacro(IncludeIncoming, bool);
  vtkBooleanMacro(IncludeIncoming, bool);
  ///@}

protected:
  vtkNRoSySeparatrices();
  ~vtkNRoSySeparatrices() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Order = 0;
  double StepLength = 0.25;
  double SeedOffset = 0.5;
  double MaximumLength = 1.0;
  int MaximumNumberOfSteps = 10000;
  bool IncludeIncoming = true;

private:
  vtkNRoSySeparatricesInternals* Internals;

  vtkNRoSySeparatrices(const vtkNRoSySeparatrices&) = delete;
  void operator=(const vtkNRoSySeparatrices&) = delete;
};

#endif
