/**
 * @class   vtkBenardConvectionSource
 * @brief   steady Rayleigh-Benard convection cells (rolls or hexagons) on an image
 *
 * The marginally stable mode of Rayleigh-Benard convection between two
 * stress-free plates z = 0 and z = Depth (Lord Rayleigh 1916; S. Chandrasekhar,
 * Hydrodynamic and Hydromagnetic Stability, 1961, ch. II; thesis 6.4.1):
 *
 *   w   = Amplitude sin(pi z / d) phi(x, y),      laplacian_h phi = -k^2 phi,
 *   u_h = (Amplitude / k^2) (pi / d) cos(pi z / d) grad_h phi,
 *
 * which is divergence-free exactly. Planforms: ROLLS, phi = cos(k x), roll axes
 * along y; HEXAGONS, phi = (cos(k x) + 2 cos(k x/2) cos(sqrt(3) k y/2)) / 3,
 * rising at the cell centres. The wavenumber k defaults to the critical
 * k_c = pi / (sqrt(2) d) (critical Rayleigh number 27 pi^4 / 4). The field is
 * periodic laterally: period 2 pi / k in x for rolls; 4 pi / k in x and
 * 4 pi / (sqrt(3) k) in y for hexagons. A point array "Temperature",
 * T = 1 - z/d + Amplitude sin(pi z / d) phi, accompanies the velocity.
 *
 * Defaults: Depth 1, Wavenumber 0 (= critical), Amplitude 1, ROLLS; bounds
 * [0, 4 sqrt(2)] x [0, 2 sqrt(2)] x [0, 1] (two roll pairs, i.e. two periods in
 * x, one in y), 64^3 points.
 */
#ifndef vtkBenardConvectionSource_h
#define vtkBenardConvectionSource_h

#include "TensorScopeFiltersSourcesModule.h"
#include "vtkAnalyticFlowSource.h"

class TENSORSCOPEFILTERSSOURCES_EXPORT vtkBenardConvectionSource : public vtkAnalyticFlowSource
{
public:
  static vtkBenardConvectionSource* New();
  vtkTypeMacro(vtkBenardConvectionSource, vtkAnalyticFlowSource);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Patterns
  {
    ROLLS = 0,
    HEXAGONS = 1
  };

  ///@{
  /** Distance d between the plates (> 0). Default 1. */
  vtkSetMacro(Depth, double);
  vtkGetMacro(Depth, double);
  ///@}
  ///@{
  /** Horizontal wavenumber k; 0 (the default) selects the critical pi/(sqrt(2) d). */
  vtkSetMacro(Wavenumber, double);
  vtkGetMacro(Wavenumber, double);
  ///@}
  ///@{
  /** Peak vertical velocity of the rolls. Default 1. */
  vtkSetMacro(Amplitude, double);
  vtkGetMacro(Amplitude, double);
  ///@}
  ///@{
  /** Cell planform, ROLLS (default) or HEXAGONS. */
  vtkSetClampMacro(Pattern, int, ROLLS, HEXAGONS);
  vtkGetMacro(Pattern, int);
  void SetPatternToRolls() { this->SetPattern(ROLLS); }
  void SetPatternToHexagons() { this->SetPattern(HEXAGONS); }
  ///@}

  /** The wavenumber in use (the critical one when Wavenumber is 0). */
  double GetEffectiveWavenumber() const;

protected:
  vtkBenardConvectionSource();
  ~vtkBenardConvectionSource() override = default;
  std::string PrepareEvaluation() override;
  void EvaluateVelocity(const double x[3], double v[3]) const override;
  int GetNumberOfScalarFields() const override { return 1; }
  const char* GetScalarFieldName(int) const override { return "Temperature"; }
  double EvaluateScalarField(int, const double* x) const override;

  double Depth = 1.0;
  double Wavenumber = 0.0;
  double Amplitude = 1.0;
  int Pattern = ROLLS;

private:
  vtkBenardConvectionSource(const vtkBenardConvectionSource&) = delete;
  void operator=(const vtkBenardConvectionSource&) = delete;
};

#endif
