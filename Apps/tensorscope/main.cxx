// tensorscope: the TensorScope command-line program (see `tensorscope --help`).
#include "tsAnalyzeJob.h"
#include "tsCommandLine.h"
#include "tsLicCommand.h"
#include "tsRoSyDesignJob.h"
#include "tsRoSyJob.h"

#include "vtkSMPTools.h"

#include <cstdlib>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  // Debian's ParaView VTK defaults to the Sequential vtkSMPTools backend;
  // use its STDThread backend unless the user chose one.
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  if (argc > 1 && std::string(argv[1]) == "lic")
  {
    return tensorscope::cli::RunLic(argc - 1, argv + 1); // tsLicCommand.h
  }
  if (argc > 1 && std::string(argv[1]) == "rosy-design")
  {
    return tensorscope::cli::RunRoSyDesign(argc - 1, argv + 1); // N-RoSy design (tsRoSyDesignJob.cxx)
  }
  if (argc > 1 && std::string(argv[1]) == "rosy")
  {
    return tensorscope::cli::RunRoSy(argc - 1, argv + 1); // N-RoSy fields (tsRoSyJob.cxx)
  }
  const tensorscope::cli::ParseResult parsed = tensorscope::cli::Parse(argc, argv);
  if (parsed.What == tensorscope::cli::ParseResult::Action::Exit)
  {
    (parsed.ExitCode == 0 ? std::cout : std::cerr) << parsed.Message << "\n";
    return parsed.ExitCode;
  }
  return tensorscope::cli::RunAnalyze(parsed.Analyze);
}
