// `tensorscope rosy-design`: N-RoSy field design on surfaces (thesis 3.3-3.4).
#ifndef tsRoSyDesignJob_h
#define tsRoSyDesignJob_h

namespace tensorscope::cli
{

/// Runs the `rosy-design` subcommand; @p argv[0] is "rosy-design". Returns
/// the exit code (0 success, 1 processing error, 2 usage error).
int RunRoSyDesign(int argc, char* argv[]);

} // namespace tensorscope::cli

#endif
