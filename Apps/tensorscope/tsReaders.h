/**
 * @file tsReaders.h
 * @brief The readers of `tensorscope analyze --input`: one place that turns
 * the input options into a VTK reader.
 *
 * Formats:
 * - VTK XML (.vt? .pvt?, vtkXMLGenericDataObjectReader), legacy .vtk
 *   (vtkGenericDataObjectReader, every scalar, vector, tensor and field array);
 * - Exodus II (.ex2 .exo .e .g .exii: vtkExodusIIReader, every nodal and
 *   element-block array).
 */
#ifndef tsReaders_h
#define tsReaders_h

#include "tsCommandLine.h"

#include "vtkSmartPointer.h"

#include <string>

class vtkAlgorithm;

namespace tensorscope::cli
{

/// The reader of @p options.Input, set up but not yet updated. nullptr, with
/// the reason in @p problem (a sentence naming the file), when the input
/// cannot be read (an unknown format).
vtkSmartPointer<vtkAlgorithm> MakeReader(const AnalyzeOptions& options, std::string& problem);

} // namespace tensorscope::cli

#endif
