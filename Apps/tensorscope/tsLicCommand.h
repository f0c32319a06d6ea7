/**
 * @file tsLicCommand.h
 * @brief `tensorscope lic`: N-RoSy line integral convolution of a planar
 * field (vtkNRoSyLIC2D, thesis 4.1) written as a PNG picture; with
 * --surface, the GPU surface LIC of tsLicSurface.h (4.1.3).
 */
#ifndef tsLicCommand_h
#define tsLicCommand_h

namespace tensorscope::cli
{

/// Runs `tensorscope lic` with the arguments after "lic" (argv[0] = "lic").
/// Returns the exit code: 0 success, 1 failure of the computation or of
/// writing, 2 bad command line.
int RunLic(int argc, char* argv[]);

/// The text of `tensorscope lic --help`.
const char* LicUsage();

} // namespace tensorscope::cli

#endif
