// Helpers shared by the filter tests.
#ifndef tsTestUtilities_h
#define tsTestUtilities_h

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <string>
#include <vector>

namespace tstest
{

/// Records the ErrorEvents (vtkErrorMacro messages) of the objects it watches.
class ErrorObserver
{
public:
  ErrorObserver()
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* self, void* text) {
      static_cast<ErrorObserver*>(self)->Messages.emplace_back(
        text ? static_cast<const char*>(text) : "");
    });
  }
  void Watch(vtkObject* object) { object->AddObserver(vtkCommand::ErrorEvent, this->Callback); }
  bool Contains(const std::string& part) const
  {
    for (const auto& m : this->Messages)
    {
      if (m.find(part) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }
  std::string All() const
  {
    std::string s;
    for (const auto& m : this->Messages)
    {
      s += m;
    }
    return s;
  }
  std::vector<std::string> Messages;

private:
  vtkNew<vtkCallbackCommand> Callback;
};

/// Runs the pipeline; returns what the executive returned (0 on failure).
inline int UpdateAndReport(vtkAlgorithm* algorithm)
{
  return vtkStreamingDemandDrivenPipeline::SafeDownCast(algorithm->GetExecutive())->Update();
}

} // namespace tstest

#endif
