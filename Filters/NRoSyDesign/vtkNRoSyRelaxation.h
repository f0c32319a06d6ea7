/**
 * @class   vtkNRoSyRelaxation
 * @brief   smooth N-RoSy field on a surface from design constraints (thesis 3.3.1, eq. 3.15-3.16)
 *
 * Solves the discrete Laplace equation on the representation vectors with
 * parallel transport (the representation turns by N times the edge's
 * transport angle), see tsNRoSyRelaxation.h: by default the Dirichlet energy
 * with symmetrised mean-value weights (complex Hermitian positive definite),
 * solved by sparse Cholesky up to 2e4 unknowns and by conjugate gradients
 * with a smoothed-aggregation multigrid preconditioner above (Solver
 * AUTOMATIC); optionally eq. 3.15 literally with BiCGSTAB and cotangent
 * weights (Weights).
 *
 * Input: a vtkPolyData of triangles. Constraints:
 *  - direction constraints: point array ConstraintMaskArrayName (default
 *    "ConstraintMask"; non-zero = constrained) and input array 0, a
 *    3-component point array of constraint vectors (default name
 *    "ConstraintVectors"; tangent direction is a member of the constrained
 *    N-RoSy, length its strength). Optional point array
 *    ConstraintWeightArrayName (default "ConstraintWeight"): > 0 makes the
 *    constraint soft with that weight (1: as strong as the neighbours), absent
 *    or <= 0: hard, reproduced exactly.
 *  - first-order (or any order) singular elements around triangles:
 *    AddSingularElement(triangleId, order, angle).
 * Local relaxation (LocalRelaxation on): only the vertices with a non-zero
 * value in point array RegionArrayName (default "RelaxationRegion") are
 * solved for; all others keep the input field (input array 1, a 3-component
 * point array of member vectors, default "RoSyField").
 *
 * Output: the input with point array OutputArrayName (default "RoSyField",
 * member vector 0 per vertex, length |w| unless NormalizeOutput) and field
 * data "RoSyOrder".
 *
 * Errors (vtkErrorMacro, empty output): no triangles, non-manifold or
 * inconsistently oriented meshes, degenerate triangles, constraint arrays of
 * the wrong size, no constraint, a connected free region that no constraint
 * reaches (e.g. a component without constraints), bad singular elements.
 *
 * @sa vtkNRoSyTopologyEditor vtkGeometryAwareNRoSy vtkNRoSySingularities
 */
#ifndef vtkNRoSyRelaxation_h
#define vtkNRoSyRelaxation_h

#include "TensorScopeFiltersNRoSyDesignModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>
#include <vector>

class TENSORSCOPEFILTERSNROSYDESIGN_EXPORT vtkNRoSyRelaxation : public vtkPolyDataAlgorithm
{
public:
  static vtkNRoSyRelaxation* New();
  vtkTypeMacro(vtkNRoSyRelaxation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SolverType
  {
    LDLT = 0,
    BICGSTAB = 1,
    CONJUGATE_GRADIENT = 2,
    MULTIGRID = 3,
    AUTOMATIC = 4
  };
  enum WeightType
  {
    MEAN_VALUE = 0,
    COTANGENT = 1
  };

  ///@{
  /** Order N of the field. Default 4. */
  vtkSetClampMacro(Order, int, 1, 64);
  vtkGetMacro(Order, int);
  ///@}

  ///@{
  /** Solver: AUTOMATIC (default: LDLT up to 2e4 unknowns, MULTIGRID above),
   *  LDLT (sparse Cholesky, exact), BICGSTAB (eq. 3.15 literally),
   *  CONJUGATE_GRADIENT (the LDLT system, diagonal preconditioner) or
   *  MULTIGRID (the LDLT system, CG with a smoothed-aggregation V-cycle:
   *  2.5-4x faster than LDLT from 5.6e4 unknowns on, same field to 1e-10). */
  vtkSetClampMacro(Solver, int, LDLT, AUTOMATIC);
  vtkGetMacro(Solver, int);
  ///@}

  ///@{
  /** Edge weights: MEAN_VALUE (default, the thesis) or COTANGENT. */
  vtkSetClampMacro(Weights, int, MEAN_VALUE, COTANGENT);
  vtkGetMacro(Weights, int);
  ///@}

  ///@{
  /** Relative residual of BiCGSTAB and CG. Default 1e-10. */
  vtkSetClampMacro(Tolerance, double, 1e-16, 1.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /** Unit-length output vectors. Default off (length |w|). */
  vtkSetMacro(NormalizeOutput, bool);
  vtkGetMacro(NormalizeOutput, bool);
  vtkBooleanMacro(NormalizeOutput, bool);
  ///@}

  ///@{
  /** Relax only inside RegionArrayName, the input field fixed outside. Default off. */
  vtkSetMacro(LocalRelaxation, bool);
  vtkGetMacro(LocalRelaxation, bool);
  vtkBooleanMacro(LocalRelaxation, bool);
  ///@}

  ///@{
  /** Array names (see the class description). */
  vtkSetStdStringFromCharMacro(ConstraintMaskArrayName);
  vtkGetCharFromStdStringMacro(ConstraintMaskArrayName);
  vtkSetStdStringFromCharMacro(ConstraintWeightArrayName);
  vtkGetCharFromStdStringMacro(ConstraintWeightArrayName);
  vtkSetStdStringFromCharMacro(RegionArrayName);
  vtkGetCharFromStdStringMacro(RegionArrayName);
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

  /** A singular element of @p order (+1/-1: first order) around triangle
   *  @p triangle, its phase @p angle (radians). */
  void AddSingularElement(vtkIdType triangle, int order, double angle);
  /** AddSingularElement with three doubles (ParaView's repeated
   *  DoubleVectorProperty: its client-server stream does not convert
   *  doubles to integers); the triangle id and order are rounded. */
  void AddSingularElementValues(double triangle, double order, double angle);
  void RemoveAllSingularElements();
  int GetNumberOfSingularElements() const { return static_cast<int>(this->Elements.size()); }

protected:
  vtkNRoSyRelaxation();
  ~vtkNRoSyRelaxation() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Order = 4;
  int Solver = AUTOMATIC;
  int Weights = MEAN_VALUE;
  double Tolerance = 1e-10;
  bool NormalizeOutput = false;
  bool LocalRelaxation = false;
  std::string ConstraintMaskArrayName = "ConstraintMask";
  std::string ConstraintWeightArrayName = "ConstraintWeight";
  std::string RegionArrayName = "RelaxationRegion";
  std::string OutputArrayName = "RoSyField";
  struct Element
  {
    vtkIdType Triangle;
    int Order;
    double Angle;
  };
  std::vector<Element> Elements;

private:
  vtkNRoSyRelaxation(const vtkNRoSyRelaxation&) = delete;
  void operator=(const vtkNRoSyRelaxation&) = delete;
};

#endif
