/**
 * @file tsLicSurface.h
 * @brief `tensorscope lic --surface`: N-RoSy LIC painted on a surface by the
 * GPU mapper vtkNRoSySurfaceLICMapper (thesis 4.1.3) with the overlays of
 * vtkNRoSySurfaceLICOverlays, rendered off-screen into a PNG.
 */
#ifndef tsLicSurface_h
#define tsLicSurface_h

#include <string>

namespace tensorscope::cli
{

struct SurfaceLicOptions
{
  std::string Surface;   ///< a vtkNRoSyMeshSource name, "bunny", or a .off/.obj/.vtp/.vtk file
  std::string Array;     ///< point array of member vectors of a file (empty: natural / smooth field)
  std::string Output;    ///< the PNG
  int Order = 0;         ///< 0: RoSyOrder of the input, the Platonic solid's natural N, else 4
  int Resolution = -1;   ///< of a procedural mesh; -1: per mesh (sphere 4, torus 24, plane 64, else 3)
  int Size = 512;        ///< picture width and height in pixels
  double Kernel = 20.0;  ///< KernelLength, pixels
  double Step = 0.5;     ///< StepSize, pixels
  int Noise = 0;         ///< NoiseTextureSize (0: the viewport)
  int Seed = 1;          ///< NoiseSeed
  double Enhancement = 1.4;
  bool Correction = true;
  bool Naive = false;
  bool Overlays = true;
  bool Lighting = true;
  double Azimuth = 30.0;   ///< camera turns after ResetCamera, degrees
  double Elevation = 30.0;
  double Zoom = 1.0;       ///< camera zoom after ResetCamera
};

/// Renders the picture; returns the exit code (0 written, 1 failure: no
/// display, unreadable mesh, bad field or order, nothing painted, PNG not
/// written; 2 bad options).
int RunSurfaceLic(const SurfaceLicOptions& options);

} // namespace tensorscope::cli

#endif
