/**
 * @class   vtkTornadoSource
 * @brief   Roger Crawfis' procedural tornado sampled on an image
 *
 * The widely used synthetic tornado of R. Crawfis (function gen_tornado of
 * tornadoSrc.c, The Ohio State University): at each height z in [0, 1] the
 * flow swirls around a circle of radius r(z) = 0.1 + 0.4 z^2 + 0.1 z sin(8 z)
 * whose centre (0.5 + 0.1 sin(0.04 t + 10 z), 0.5 + 0.1 cos(0.03 t + 3 z))
 * moves with height and with the time step t, with damping over
 * r2(z) = 0.2 + 0.1 z and an upward component near the axis. The reference
 * samples the unit cube with x = i / (nx - 1) etc.; with the default bounds
 * [0, 1]^3 this source samples the same points and reproduces the reference
 * values (computed here in double precision; the reference uses float). The
 * magnitude is discontinuous where |r - d| crosses r2, as in the reference.
 *
 * Defaults: Time = 0, bounds [0, 1]^3, 64^3 points.
 */
#ifndef vtkTornadoSource_h
#define vtkTornadoSource_h

#include "TensorScopeFiltersSourcesModule.h"
#include "vtkAnalyticFlowSource.h"

class TENSORSCOPEFILTERSSOURCES_EXPORT vtkTornadoSource : public vtkAnalyticFlowSource
{
public:
  static vtkTornadoSource* New();
  vtkTypeMacro(vtkTornadoSource, vtkAnalyticFlowSource);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Time step of the reference function (an integer there). Default 0. */
  vtkSetMacro(Time, double);
  vtkGetMacro(Time, double);
  ///@}

protected:
  vtkTornadoSource() = default;
  ~vtkTornadoSource() override = default;
  void EvaluateVelocity(const double x[3], double v[3]) const override;

  double Time = 0.0;

private:
  vtkTornadoSource(const vtkTornadoSource&) = delete;
  void operator=(const vtkTornadoSource&) = delete;
};

#endif
