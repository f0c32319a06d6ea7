/**
 * @class   vtkLinearTensorFieldSource
 * @brief   a linear tensor field T(x) = T0 + x Tx + y Ty + z Tz on an image or tetrahedra
 *
 * vtkLinearTensorFieldSource samples a tensor field that is linear in the
 * position, on a vtkImageData (OutputType IMAGE_DATA) or on a tetrahedral
 * vtkUnstructuredGrid covering the same box (TETRAHEDRA: every voxel split into
 * five tetrahedra with alternating orientation, conforming across voxels, by
 * vtkDataSetTriangleFilter). Piecewise-linear interpolation on the tetrahedra
 * reproduces the field exactly, so topology filters can be tested against
 * closed-form answers. The 9-component point array (default name "Tensor") is
 * the active tensors; the coefficients are used as given (symmetric in most
 * uses; a non-symmetric field can stand for a velocity gradient).
 *
 * Defaults: T0 = diag(0, 0, 1), Tx = diag(1, -1, 0), Ty = e_x e_y^T + e_y e_x^T,
 * Tz = 0, i.e. T = [[x, y, 0], [y, -x, 0], [0, 0, 1]] with eigenvalues 1 and
 * +-sqrt(x^2 + y^2), on bounds [-0.5, 0.5]^3 with 11^3 points. There its only
 * degenerate curve is the z axis (linear degenerate: eigenvalues 1, 0, 0, a
 * wedge); the bounds stay inside the cylinder x^2 + y^2 = 1 on which this
 * field is planar degenerate everywhere (a non-generic degenerate surface).
 *
 * In parallel, image output is split by extent; tetrahedral output gives each
 * piece the tetrahedra of its block of voxels.
 */
#ifndef vtkLinearTensorFieldSource_h
#define vtkLinearTensorFieldSource_h

#include "TensorScopeFiltersSourcesModule.h"
#include "vtkDataObjectAlgorithm.h"

#include <string>

class TENSORSCOPEFILTERSSOURCES_EXPORT vtkLinearTensorFieldSource : public vtkDataObjectAlgorithm
{
public:
  static vtkLinearTensorFieldSource* New();
  vtkTypeMacro(vtkLinearTensorFieldSource, vtkDataObjectAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OutputTypes
  {
    IMAGE_DATA = 0,
    TETRAHEDRA = 1
  };

  ///@{
  /** Constant term T0 (9 components, row-major). Default diag(0, 0, 1). */
  vtkSetVectorMacro(T0, double, 9);
  vtkGetVectorMacro(T0, double, 9);
  ///@}
  ///@{
  /** dT/dx (9 components, row-major). Default diag(1, -1, 0). */
  vtkSetVectorMacro(Tx, double, 9);
  vtkGetVectorMacro(Tx, double, 9);
  ///@}
  ///@{
  /** dT/dy (9 components, row-major). Default [[0,1,0],[1,0,0],[0,0,0]]. */
  vtkSetVectorMacro(Ty, double, 9);
  vtkGetVectorMacro(Ty, double, 9);
  ///@}
  ///@{
  /** dT/dz (9 components, row-major). Default 0. */
  vtkSetVectorMacro(Tz, double, 9);
  vtkGetVectorMacro(Tz, double, 9);
  ///@}

  ///@{
  /** Number of sample points along x, y, z (each >= 2). Default 11^3. */
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}
  ///@{
  /** Sampled box (xmin, xmax, ymin, ymax, zmin, zmax). Default [-0.5, 0.5]^3. */
  vtkSetVector6Macro(Bounds, double);
  vtkGetVector6Macro(Bounds, double);
  ///@}
  ///@{
  /** IMAGE_DATA (default) or TETRAHEDRA. */
  vtkSetClampMacro(OutputType, int, IMAGE_DATA, TETRAHEDRA);
  vtkGetMacro(OutputType, int);
  void SetOutputTypeToImageData() { this->SetOutputType(IMAGE_DATA); }
  void SetOutputTypeToTetrahedra() { this->SetOutputType(TETRAHEDRA); }
  ///@}
  ///@{
  /** Name of the tensor array. Default "Tensor". */
  vtkSetStdStringFromCharMacro(TensorArrayName);
  vtkGetCharFromStdStringMacro(TensorArrayName);
  ///@}

  /** T(x) with the current coefficients, 9 components row-major. */
  void EvaluateTensor(const double x[3], double t[9]);

protected:
  vtkLinearTensorFieldSource();
  ~vtkLinearTensorFieldSource() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double T0[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 1 };
  double Tx[9] = { 1, 0, 0, 0, -1, 0, 0, 0, 0 };
  double Ty[9] = { 0, 1, 0, 1, 0, 0, 0, 0, 0 };
  double Tz[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 0 };
  int Dimensions[3] = { 11, 11, 11 };
  double Bounds[6] = { -0.5, 0.5, -0.5, 0.5, -0.5, 0.5 };
  int OutputType = IMAGE_DATA;
  std::string TensorArrayName = "Tensor";

private:
  vtkLinearTensorFieldSource(const vtkLinearTensorFieldSource&) = delete;
  void operator=(const vtkLinearTensorFieldSource&) = delete;
};

#endif
