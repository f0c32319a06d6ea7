// tensorscope: the TensorScope command-line program (see `tensorscope --help`).
#include "tsAnalyzeJob.h"
#include "tsCommandLine.h"

#include <iostream>

int main(int argc, char* argv[])
{
  const tensorscope::cli::ParseResult parsed = tensorscope::cli::Parse(argc, argv);
  if (parsed.What == tensorscope::cli::ParseResult::Action::Exit)
  {
    (parsed.ExitCode == 0 ? std::cout : std::cerr) << parsed.Message << "\n";
    return parsed.ExitCode;
  }
  return tensorscope::cli::RunAnalyze(parsed.Analyze);
}
