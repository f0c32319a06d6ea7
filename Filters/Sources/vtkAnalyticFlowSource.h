/**
 * @class   vtkAnalyticFlowSource
 * @brief   abstract image source sampling a closed-form velocity field
 *
 * vtkAnalyticFlowSource is the base of TensorScope's analytic flow datasets
 * (Sullivan vortex, ABC flow, tornado, Benard convection). It produces a
 * vtkImageData with Dimensions points spanning Bounds, and a 3-component
 * point array (default name "Velocity", the active vectors) filled by the
 * subclass' EvaluateVelocity(). It can produce any sub-extent, so it streams
 * and distributes over MPI ranks (ghost levels included) like any VTK image
 * source. Sampling is parallel (vtkSMPTools).
 *
 * An axis with one point gives a 2D (or 1D) image at the lower bound.
 */
#ifndef vtkAnalyticFlowSource_h
#define vtkAnalyticFlowSource_h

#include "TensorScopeFiltersSourcesModule.h"
#include "vtkImageAlgorithm.h"

#include <string>

class TENSORSCOPEFILTERSSOURCES_EXPORT vtkAnalyticFlowSource : public vtkImageAlgorithm
{
public:
  vtkTypeMacro(vtkAnalyticFlowSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Number of sample points along x, y and z. Default 64 x 64 x 64.
   */
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /**
   * Sampled box (xmin, xmax, ymin, ymax, zmin, zmax). The default depends on
   * the flow (see the subclass).
   */
  vtkSetVector6Macro(Bounds, double);
  vtkGetVector6Macro(Bounds, double);
  ///@}

  ///@{
  /**
   * Name of the velocity array. Default "Velocity".
   */
  vtkSetStdStringFromCharMacro(VelocityArrayName);
  vtkGetCharFromStdStringMacro(VelocityArrayName);
  ///@}

  ///@{
  /**
   * vtkAlgorithm::SINGLE_PRECISION or DOUBLE_PRECISION (the default) for the
   * output arrays.
   */
  vtkSetClampMacro(OutputPrecision, int, SINGLE_PRECISION, DOUBLE_PRECISION);
  vtkGetMacro(OutputPrecision, int);
  ///@}

  /**
   * Velocity at point @p x with the current parameters (for scripts and
   * tests; RequestData samples the same function).
   */
  bool EvaluateVelocityAt(const double x[3], double v[3]);

protected:
  /**
   * Velocity at point @p x; called from several threads at once, after
   * PrepareEvaluation().
   */
  virtual void EvaluateVelocity(const double x[3], double v[3]) const = 0;

  vtkAnalyticFlowSource();
  ~vtkAnalyticFlowSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * Called once before sampling: validate parameters (return an error
   * message, empty if fine) and precompute what EvaluateVelocity needs.
   */
  virtual std::string PrepareEvaluation() { return {}; }

  /**
   * Number of extra scalar point arrays the subclass fills, their names and
   * values (default none).
   */
  virtual int GetNumberOfScalarFields() const { return 0; }
  virtual const char* GetScalarFieldName(int) const { return nullptr; }
  virtual double EvaluateScalarField(int, const double*) const { return 0.0; }

  int Dimensions[3] = { 64, 64, 64 };
  double Bounds[6] = { 0.0, 1.0, 0.0, 1.0, 0.0, 1.0 };
  std::string VelocityArrayName = "Velocity";
  int OutputPrecision = DOUBLE_PRECISION;

private:
  vtkAnalyticFlowSource(const vtkAnalyticFlowSource&) = delete;
  void operator=(const vtkAnalyticFlowSource&) = delete;
};

#endif
