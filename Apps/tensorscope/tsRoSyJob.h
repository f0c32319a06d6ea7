/**
 * @file tsRoSyJob.h
 * @brief `tensorscope rosy ...`: N-RoSy fields on a mesh (issue #7): design
 * or load a field, extract singularities, separatrices and streamlines,
 * write .vtp files and a picture.
 */
#ifndef tsRoSyJob_h
#define tsRoSyJob_h

namespace tensorscope::cli
{

/// Runs the `rosy` subcommand; @p argv[0] is "rosy". Returns the exit code
/// (0 success, 1 processing error, 2 usage error).
int RunRoSy(int argc, char* argv[]);

} // namespace tensorscope::cli

#endif
