/**
 * @file tsAnalyzeJob.h
 * @brief `tensorscope analyze`: flow data to tensors, invariants, files and a picture.
 */
#ifndef tsAnalyzeJob_h
#define tsAnalyzeJob_h

#include "tsCommandLine.h"

namespace tensorscope::cli
{

/// Runs the analysis; returns the process exit status (0, 1 or 2).
int RunAnalyze(const AnalyzeOptions& options);

} // namespace tensorscope::cli

#endif
