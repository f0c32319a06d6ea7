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

/// The vector field of `tensorscope rosy --field smooth` at point @p p of a
/// mesh whose bounding-box diagonal is @p length (also the default field of
/// `tensorscope lic --surface` on meshes without one of their own).
void SmoothField(const double p[3], double length, double v[3]);

} // namespace tensorscope::cli

#endif
