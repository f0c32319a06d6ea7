/**
 * @class   vtkNRoSyBasisField
 * @brief   create an N-RoSy field: planar design by blending basis fields, or projection onto a surface
 *
 * DESIGN (default): the field in the xy plane blended from design elements
 * (thesis 3.3.1, eq. 3.14): the representation vector is
 * sum_i exp(-d_i rho^2) (cos(L_i theta + N theta0_i), sin(...)), (rho,
 * theta) the polar coordinates about element i's centre, L_i its order (0:
 * a regular element of direction theta0_i; +-1: first-order singular
 * elements; higher orders allowed), d_i its falloff. The input is any data
 * set (a planar mesh, image data); its points' x and y are used.
 *
 * PROJECT: a 3D point array of the input surface (vtkPolyData of triangles)
 * becomes an N-RoSy on its tangent planes: a 3-component vector gives its
 * tangent part as member vector; a symmetric 2-tensor (9 or 6 components)
 * gives the direction of its major eigenvector in the tangent plane as
 * member vector (N = 2: the tensor's line field; N = 4: the cross field of
 * both eigenvectors), strength (lambda1 - lambda2)/2 of the restricted tensor.
 *
 * Output: the input with a 3-component point array (OutputArrayName,
 * default "RoSyField": one member vector per point, its length the
 * strength R, active vectors) and field data "RoSyOrder".
 *
 * @sa vtkNRoSySingularities
 */
#ifndef vtkNRoSyBasisField_h
#define vtkNRoSyBasisField_h

#include "TensorScopeFiltersNRoSyModule.h"
#include "vtkPassInputTypeAlgorithm.h"

#include <string>
#include <vector>

class TENSORSCOPEFILTERSNROSY_EXPORT vtkNRoSyBasisField : public vtkPassInputTypeAlgorithm
{
public:
  static vtkNRoSyBasisField* New();
  vtkTypeMacro(vtkNRoSyBasisField, vtkPassInputTypeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    DESIGN = 0,
    PROJECT = 1
  };

  ///@{
  /** DESIGN (default) or PROJECT. */
  vtkSetClampMacro(Mode, int, DESIGN, PROJECT);
  vtkGetMacro(Mode, int);
  void SetModeToDesign() { this->SetMode(DESIGN); }
  void SetModeToProject() { this->SetMode(PROJECT); }
  ///@}

  ///@{
  /** Order N of the field (>= 1). Default 4. */
  vtkSetMacro(Order, int);
  vtkGetMacro(Order, int);
  ///@}

  ///@{
  /** Name of the output array. Default "RoSyField". */
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

  /**
   * Adds a design element: centre (x, y), order L, phase theta0 (radians),
   * falloff d (eq. 3.14). Elements are used in DESIGN mode.
   */
  void AddElement(double x, double y, double order, double phase, double falloff);
  /** Removes all design elements. */
  void RemoveAllElements();
  int GetNumberOfElements() const { return static_cast<int>(this->Elements.size() / 5); }

protected:
  vtkNRoSyBasisField();
  ~vtkNRoSyBasisField() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Mode = DESIGN;
  int Order = 4;
  std::string OutputArrayName = "RoSyField";
  std::vector<double> Elements; // 5 per element

private:
  vtkNRoSyBasisField(const vtkNRoSyBasisField&) = delete;
  void operator=(const vtkNRoSyBasisField&) = delete;
};

#endif
