#include "vtkABCFlowSource.h"

#include "tsAnalyticFlows.h"

#include "vtkObjectFactory.h"

#include <cmath>

vtkStandardNewMacro(vtkABCFlowSource);

//------------------------------------------------------------------------------
vtkABCFlowSource::vtkABCFlowSource()
  : A(std::sqrt(3.0))
  , B(std::sqrt(2.0))
{
  const double twoPi = 8.0 * std::atan(1.0);
  const double bounds[6] = { 0.0, twoPi, 0.0, twoPi, 0.0, twoPi };
  this->SetBounds(bounds);
}

//------------------------------------------------------------------------------
void vtkABCFlowSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "A: " << this->A << "\n";
  os << indent << "B: " << this->B << "\n";
  os << indent << "C: " << this->C << "\n";
}

//------------------------------------------------------------------------------
void vtkABCFlowSource::EvaluateVelocity(const double x[3], double v[3]) const
{
  tensorscope::ABCFlow flow;
  flow.A = this->A;
  flow.B = this->B;
  flow.C = this->C;
  flow.Evaluate(x, v);
}
