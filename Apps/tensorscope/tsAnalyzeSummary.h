/**
 * @file tsAnalyzeSummary.h
 * @brief The summary of `tensorscope analyze`: the data set, its noise, the
 * degenerate curves (significant ones first) and the surfaces, as text; and
 * the significant part of the curves, for the pictures.
 */
#ifndef tsAnalyzeSummary_h
#define tsAnalyzeSummary_h

#include "tsAnalyzeSupport.h"

#include "vtkSmartPointer.h"

#include <string>

class vtkDataObject;
class vtkPolyData;

namespace tensorscope::cli
{

/// Sample counts, linear/planar/neutral fractions, mode range, largest
/// deviator and (for velocities) divergence, over all blocks.
std::string Summarize(vtkDataObject* result, const std::string& title, const ArrayChoice& input,
  bool velocity);

/**
 * The noise lines: the velocity's noise, the rate of strain's (or tensor's)
 * noise floor and where it came from, missing values, the significant region
 * (samples whose deviator reaches @p significantDeviator), and @p scaleNote.
 */
std::string SummarizeNoise(vtkDataObject* result, vtkDataObject* curves, double significantDeviator,
  const std::string& scaleNote);

/// Triangles and area of a surface (vtkNeutralSurface/vtkTracelessSurface output), over all blocks.
std::string SummarizeSurface(vtkDataObject* surface);

/**
 * The degenerate curves: how many, how many are significant (cell data
 * "Significance" >= @p minimumSignificance), their types, and a list of the
 * most significant first; what the extraction repaired.
 */
std::string SummarizeCurves(
  vtkDataObject* curves, vtkDataObject* transitions, double minimumSignificance);

/// The curves of significance >= @p minimumSignificance (all blocks merged)
/// and the transition points on them.
void SignificantCurves(vtkDataObject* curves, vtkDataObject* transitions,
  double minimumSignificance, vtkSmartPointer<vtkPolyData>& keptCurves,
  vtkSmartPointer<vtkPolyData>& keptTransitions);

/// Total length of the curves of significance >= @p minimumSignificance.
double SignificantLength(vtkDataObject* curves, double minimumSignificance);

} // namespace tensorscope::cli

#endif
