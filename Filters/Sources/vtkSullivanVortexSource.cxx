#include "vtkSullivanVortexSource.h"

#include "tsSullivanVortex.h"

#include "vtkObjectFactory.h"

#include <sstream>

vtkStandardNewMacro(vtkSullivanVortexSource);

struct vtkSullivanVortexSource::Internals
{
  tensorscope::SullivanVortex First, Second;
  bool Two = false;
};

//------------------------------------------------------------------------------
vtkSullivanVortexSource::vtkSullivanVortexSource()
  : Vortices(new Internals)
{
  const double bounds[6] = { -4.0, 4.0, -4.0, 4.0, 0.0, 4.0 };
  this->SetBounds(bounds);
}

vtkSullivanVortexSource::~vtkSullivanVortexSource() = default;

//------------------------------------------------------------------------------
void vtkSullivanVortexSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Alpha: " << this->Alpha << "\n";
  os << indent << "Viscosity: " << this->Viscosity << "\n";
  os << indent << "Circulation: " << this->Circulation << "\n";
  os << indent << "VortexCenter: " << this->VortexCenter[0] << " " << this->VortexCenter[1] << "\n";
  os << indent << "TwoVortices: " << this->TwoVortices << "\n";
  os << indent << "SecondVortexCenter: " << this->SecondVortexCenter[0] << " "
     << this->SecondVortexCenter[1] << "\n";
  os << indent << "SecondCirculation: " << this->SecondCirculation << "\n";
}

//------------------------------------------------------------------------------
std::string vtkSullivanVortexSource::PrepareEvaluation()
{
  if (!(this->Alpha > 0.0) || !(this->Viscosity > 0.0))
  {
    std::ostringstream msg;
    msg << "Alpha and Viscosity must be positive (got " << this->Alpha << " and "
        << this->Viscosity << ")";
    return msg.str();
  }
  auto make = [&](const double center[2], double circulation) {
    tensorscope::SullivanVortex v;
    v.Alpha = this->Alpha;
    v.Viscosity = this->Viscosity;
    v.Circulation = circulation;
    v.CenterX = center[0];
    v.CenterY = center[1];
    return v;
  };
  this->Vortices->First = make(this->VortexCenter, this->Circulation);
  this->Vortices->Second = make(this->SecondVortexCenter, this->SecondCirculation);
  this->Vortices->Two = this->TwoVortices;
  tensorscope::sullivan::GTable::Instance(); // build the table before the threads start
  return {};
}

//------------------------------------------------------------------------------
void vtkSullivanVortexSource::EvaluateVelocity(const double x[3], double v[3]) const
{
  this->Vortices->First.Evaluate(x, v);
  if (this->Vortices->Two)
  {
    double w[3];
    this->Vortices->Second.Evaluate(x, w);
    v[0] += w[0];
    v[1] += w[1];
    v[2] += w[2];
  }
}
