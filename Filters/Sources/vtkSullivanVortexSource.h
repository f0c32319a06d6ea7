/**
 * @class   vtkSullivanVortexSource
 * @brief   Sullivan's two-cell vortex (one, or two superposed), sampled on an image
 *
 * Sullivan's vortex (R. D. Sullivan, "A two-cell vortex solution of the
 * Navier-Stokes equations", J. Aero/Space Sciences 26, 1959) is an exact
 * solution of the incompressible Navier-Stokes equations and the flow of
 * thesis section 6.4.1 (Figs. 6.1, 6.7). In cylindrical coordinates around the
 * vortex axis (parallel to z through VortexCenter), with
 * eta = Alpha r^2 / (2 Viscosity):
 *
 *   v_r     = -Alpha r + (2 Viscosity / r) f(eta),    f(eta) = 3 (1 - exp(-eta))
 *   v_z     = 2 Alpha z (1 - f'(eta))
 *   v_theta = Circulation / (2 pi r) g(eta) / g(inf),
 *   g(eta)  = int_0^eta exp(-t + 3 int_0^t (1 - exp(-s))/s ds) dt.
 *
 * Near the axis (eta < ln 3) the flow goes outward and down, farther out inward
 * and up, rotating counterclockwise for a positive circulation. g is tabulated
 * once by Gauss-Legendre quadrature (see tsSullivanVortex.h); the sampled
 * velocity agrees with the closed form to about 1e-12.
 *
 * With TwoVortices on, the velocity is the sum of two such vortices, centred at
 * VortexCenter and SecondVortexCenter with circulations Circulation and
 * SecondCirculation (the thesis' "two Sullivan vortices" dataset; a
 * superposition, not itself an exact Navier-Stokes solution).
 *
 * Defaults: Alpha = 1, Viscosity = 1, Circulation = 10, centre (0, 0), bounds
 * [-4, 4] x [-4, 4] x [0, 4] (z = 0 is the ground plane), 64^3 points;
 * second vortex at (2, 0) with circulation 10 (the first then sits at its own
 * VortexCenter, which users usually set to (-2, 0)).
 */
#ifndef vtkSullivanVortexSource_h
#define vtkSullivanVortexSource_h

#include "TensorScopeFiltersSourcesModule.h"
#include "vtkAnalyticFlowSource.h"

#include <memory>

class TENSORSCOPEFILTERSSOURCES_EXPORT vtkSullivanVortexSource : public vtkAnalyticFlowSource
{
public:
  static vtkSullivanVortexSource* New();
  vtkTypeMacro(vtkSullivanVortexSource, vtkAnalyticFlowSource);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Axial strain rate alpha (> 0). Default 1. */
  vtkSetMacro(Alpha, double);
  vtkGetMacro(Alpha, double);
  ///@}

  ///@{
  /** Kinematic viscosity nu (> 0). Default 1. */
  vtkSetMacro(Viscosity, double);
  vtkGetMacro(Viscosity, double);
  ///@}

  ///@{
  /** Circulation Gamma at infinity of the first vortex. Default 10. */
  vtkSetMacro(Circulation, double);
  vtkGetMacro(Circulation, double);
  ///@}

  ///@{
  /** (x, y) of the first vortex axis. Default (0, 0). */
  vtkSetVector2Macro(VortexCenter, double);
  vtkGetVector2Macro(VortexCenter, double);
  ///@}

  ///@{
  /** Superpose a second vortex. Default off. */
  vtkSetMacro(TwoVortices, bool);
  vtkGetMacro(TwoVortices, bool);
  vtkBooleanMacro(TwoVortices, bool);
  ///@}

  ///@{
  /** (x, y) of the second vortex axis. Default (2, 0). */
  vtkSetVector2Macro(SecondVortexCenter, double);
  vtkGetVector2Macro(SecondVortexCenter, double);
  ///@}

  ///@{
  /** Circulation of the second vortex. Default 10. */
  vtkSetMacro(SecondCirculation, double);
  vtkGetMacro(SecondCirculation, double);
  ///@}

protected:
  vtkSullivanVortexSource();
  ~vtkSullivanVortexSource() override;

  std::string PrepareEvaluation() override;
  void EvaluateVelocity(const double x[3], double v[3]) const override;

  double Alpha = 1.0;
  double Viscosity = 1.0;
  double Circulation = 10.0;
  double VortexCenter[2] = { 0.0, 0.0 };
  bool TwoVortices = false;
  double SecondVortexCenter[2] = { 2.0, 0.0 };
  double SecondCirculation = 10.0;

private:
  vtkSullivanVortexSource(const vtkSullivanVortexSource&) = delete;
  void operator=(const vtkSullivanVortexSource&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Vortices;
};

#endif
