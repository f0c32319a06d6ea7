/**
 * @file tsAnalyzeSupport.h
 * @brief The plumbing of `tensorscope analyze`: error collection, walking
 * composite data, choosing the input array, and writing XML files within the
 * job's output budget.
 */
#ifndef tsAnalyzeSupport_h
#define tsAnalyzeSupport_h

#include "vtkDataObject.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <functional>
#include <string>
#include <vector>

class vtkCallbackCommand;
class vtkDataSet;
class vtkObject;

namespace tensorscope::cli
{
class ProgressBar;

/// Collects the ErrorEvents of the algorithms it watches (instead of VTK's
/// output window) so that the program reports them in its own words.
class ErrorCollector
{
public:
  ErrorCollector();
  void Watch(vtkObject* object);
  bool Empty() const { return this->Messages.empty(); }
  /// The messages without VTK's "ERROR: In file, line ... (0x...): " prefix.
  std::string Text() const;

private:
  vtkNew<vtkCallbackCommand> Callback;
  std::vector<std::string> Messages;
};

/// Calls @p f on every non-empty leaf data set of @p data.
void ForEachDataSet(vtkDataObject* data, const std::function<void(vtkDataSet*)>& f);

/// The first non-empty leaf data set of @p data (null: none).
vtkDataSet* FirstDataSet(vtkDataObject* data);

/// The array `analyze` works on.
struct ArrayChoice
{
  std::string Name;
  int Association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  int Components = 0;
};

/// "name (point, 3), ..." of the arrays of @p ds.
std::string ListArrays(vtkDataSet* ds);

/// Finds the array to analyze: @p requested, else the active vectors, else
/// the first 3-, 9- or 6-component array; an empty Name plus @p error on
/// failure.
ArrayChoice ChooseArray(vtkDataSet* ds, const std::string& requested, std::string& error);

/**
 * The job's output budget: files are written while they fit; one that would
 * not is skipped and named (Skipped()). Its size before writing is bounded by
 * 4/3 of the data's memory size (inline binary XML is base64 of at most the
 * uncompressed data), so the files never exceed the limit together.
 */
class OutputBudget
{
public:
  /// @p limitBytes 0: no limit.
  explicit OutputBudget(double limitBytes) : Limit(limitBytes) {}
  double Used() const { return this->Written; }
  double LimitBytes() const { return this->Limit; }
  const std::vector<std::string>& Skipped() const { return this->Skips; }
  /// True (and the estimate reserved) when @p estimate bytes fit.
  bool Reserve(double estimate, const std::string& what);
  /// After writing: the reservation of @p estimate replaced by @p actual.
  void Commit(double estimate, double actual);

private:
  double Limit;
  double Written = 0.0;
  double Reserved = 0.0;
  std::vector<std::string> Skips;
};

/**
 * Writes @p data as XML (inline binary, zlib) to DIR/stem.<ext>, when it fits
 * @p budget. Returns the file name; an empty string with an empty @p error
 * when it was skipped for the budget, with @p error set on failure.
 */
std::string WriteXML(vtkDataObject* data, const std::string& directory, const std::string& stem,
  ErrorCollector& errors, ProgressBar& progress, OutputBudget& budget, std::string& error);

} // namespace tensorscope::cli

#endif
