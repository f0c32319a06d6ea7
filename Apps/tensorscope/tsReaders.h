/**
 * @file tsReaders.h
 * @brief The readers of `tensorscope analyze --input`: one place that turns
 * the input options into a VTK reader.
 *
 * Formats (docs/cli.md has an example command line for each):
 * - VTK XML (.vt? .pvt?, vtkXMLGenericDataObjectReader), legacy .vtk
 *   (vtkGenericDataObjectReader, every scalar, vector, tensor and field array);
 * - Exodus II (.ex2 .exo .e .exii, and .g when the file is netCDF or HDF5:
 *   vtkExodusIIReader, every nodal and element-block array);
 * - EnSight (.case: vtkGenericEnSightReader, every point and cell array,
 *   multiblock output, the first time step);
 * - PLOT3D (vtkMultiBlockPLOT3DReader): the grid file in --input (.xyz .x
 *   .g .p3d, or any name when --plot3d-q is given) plus the solution (q) file;
 *   binary files with their format detected (byte order, precision, byte
 *   counts, blanking, 2D/3D, multigrid), ASCII files read as one 3D grid
 *   without blanking, in double precision; the velocity is momentum /
 *   density (the reader's function 200), point array "Velocity", made the
 *   active vectors (the reader itself makes "Momentum" active);
 * - raw binary volumes (vtkImageReader, as ParaView's raw image reader):
 *   NX*NY*NZ points of C interleaved values each, x fastest, then y, then z,
 *   after a header of H bytes; a point array "Velocity" (C = 3), "Tensor"
 *   (C = 6 in the order XX YY ZZ XY YZ XZ, or 9 row-major) or "Scalars".
 */
#ifndef tsReaders_h
#define tsReaders_h

#include "tsCommandLine.h"

#include "vtkSmartPointer.h"

#include <string>

class vtkAlgorithm;

namespace tensorscope::cli
{

/// The reader of @p options.Input (with options.Plot3DQ or the Raw* options
/// where given), set up but not yet updated. nullptr, with the reason in
/// @p problem (a sentence naming the file), when the input cannot be read:
/// an unknown format, a missing or unopenable companion file, a raw file
/// whose size does not match its description.
vtkSmartPointer<vtkAlgorithm> MakeReader(const AnalyzeOptions& options, std::string& problem);

/// Bytes per value of a raw volume's --raw-type name; 0 for an unknown name.
int RawTypeSize(const std::string& type);

/// The --raw-type names, comma separated (for messages and the usage text).
std::string RawTypeNames();

} // namespace tensorscope::cli

#endif
