#include "vtkBenardConvectionSource.h"

#include "tsAnalyticFlows.h"

#include "vtkObjectFactory.h"

#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkBenardConvectionSource);

namespace
{
tensorscope::BenardConvection Flow(double depth, double k, double amplitude, int pattern)
{
  tensorscope::BenardConvection flow;
  flow.Depth = depth;
  flow.Wavenumber = k;
  flow.Amplitude = amplitude;
  flow.CellPattern = pattern == vtkBenardConvectionSource::HEXAGONS
    ? tensorscope::BenardConvection::Pattern::Hexagons
    : tensorscope::BenardConvection::Pattern::Rolls;
  return flow;
}
}

//------------------------------------------------------------------------------
vtkBenardConvectionSource::vtkBenardConvectionSource()
{
  const double s2 = std::sqrt(2.0);
  const double bounds[6] = { 0.0, 4.0 * s2, 0.0, 2.0 * s2, 0.0, 1.0 };
  this->SetBounds(bounds);
}

//------------------------------------------------------------------------------
void vtkBenardConvectionSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Depth: " << this->Depth << "\n";
  os << indent << "Wavenumber: " << this->Wavenumber << "\n";
  os << indent << "Amplitude: " << this->Amplitude << "\n";
  os << indent << "Pattern: " << (this->Pattern == HEXAGONS ? "Hexagons" : "Rolls") << "\n";
}

//------------------------------------------------------------------------------
double vtkBenardConvectionSource::GetEffectiveWavenumber() const
{
  return Flow(this->Depth, this->Wavenumber, this->Amplitude, this->Pattern).EffectiveWavenumber();
}

//------------------------------------------------------------------------------
std::string vtkBenardConvectionSource::PrepareEvaluation()
{
  if (!(this->Depth > 0.0) || this->Wavenumber < 0.0)
  {
    std::ostringstream msg;
    msg << "Depth must be positive and Wavenumber non-negative (got " << this->Depth << " and "
        << this->Wavenumber << ")";
    return msg.str();
  }
  return {};
}

//------------------------------------------------------------------------------
void vtkBenardConvectionSource::EvaluateVelocity(const double x[3], double v[3]) const
{
  Flow(this->Depth, this->Wavenumber, this->Amplitude, this->Pattern).Evaluate(x, v);
}

//------------------------------------------------------------------------------
double vtkBenardConvectionSource::EvaluateScalarField(int, const double* x) const
{
  return Flow(this->Depth, this->Wavenumber, this->Amplitude, this->Pattern).Temperature(x);
}
