#include "vtkTornadoSource.h"

#include "tsAnalyticFlows.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkTornadoSource);

//------------------------------------------------------------------------------
void vtkTornadoSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Time: " << this->Time << "\n";
}

//------------------------------------------------------------------------------
void vtkTornadoSource::EvaluateVelocity(const double x[3], double v[3]) const
{
  tensorscope::TornadoFlow flow;
  flow.Time = this->Time;
  flow.Evaluate(x, v);
}
