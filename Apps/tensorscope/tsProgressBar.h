/**
 * @file tsProgressBar.h
 * @brief A text progress bar on stderr driven by VTK ProgressEvents.
 */
#ifndef tsProgressBar_h
#define tsProgressBar_h

#include "vtkNew.h"

#include <map>
#include <string>

class vtkAlgorithm;
class vtkCallbackCommand;
class vtkObject;

namespace tensorscope::cli
{

/**
 * Shows "stage [#####.....]  45%" on stderr. On a terminal the line is
 * redrawn in place; otherwise each stage prints one line when it ends.
 */
class ProgressBar
{
public:
  explicit ProgressBar(bool enabled);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Reports @p algorithm's progress under @p stage while it executes.
  void Watch(vtkAlgorithm* algorithm, const std::string& stage);

  /// Draws @p stage at @p fraction in [0, 1].
  void Update(const std::string& stage, double fraction);

  /// Ends the current stage's line.
  void Done();

private:
  static void OnProgress(vtkObject* caller, unsigned long, void* self, void*);
  bool Enabled;
  bool Terminal;
  std::map<const vtkAlgorithm*, std::string> Stages;
  std::string Stage;
  int LastPercent = -1;
  vtkNew<vtkCallbackCommand> Callback;
};

} // namespace tensorscope::cli

#endif
