/**
 * @file tsCommandLine.h
 * @brief Options of the `tensorscope` program and their parsing.
 */
#ifndef tsCommandLine_h
#define tsCommandLine_h

#include <array>
#include <string>

namespace tensorscope::cli
{

/// Options of `tensorscope analyze`.
struct AnalyzeOptions
{
  std::string Source = "sullivan"; ///< built-in dataset, when no Input is given
  std::string Input;               ///< a file any VTK reader handles
  std::string Array;               ///< input array (velocity or tensor); empty: automatic
  // Input formats that need more than a file name (tsReaders.h, docs/cli.md).
  std::string Plot3DQ;             ///< PLOT3D solution (q) file; Input is then its grid file
  std::array<int, 3> RawDims = { { 0, 0, 0 } }; ///< raw volume: points per axis; 0: not raw
  std::string RawType;             ///< raw value type: float32, float64, int8 ... uint32
  int RawComponents = 1;           ///< raw values per point (interleaved; 3: a velocity)
  std::array<double, 3> RawSpacing = { { 1.0, 1.0, 1.0 } }; ///< raw point spacing
  std::array<double, 3> RawOrigin = { { 0.0, 0.0, 0.0 } };  ///< raw first point
  bool RawBigEndian = false;       ///< raw byte order (default little endian)
  long long RawHeader = 0;         ///< raw bytes skipped at the start of the file
  // Noise, scale and output size (docs/noise.md).
  double SmoothingWidth = -1.0;    ///< Gaussian fit width in cells; -1: chosen from the data (auto)
  double NoiseFloor = -1.0;        ///< the deviator's noise floor (eigenvalue units); -1: estimated
  double MinSignificance = 3.0;    ///< curves drawn and listed from this significance on
  double SignalToNoise = 3.0;      ///< topology only where |dev| reaches this times the noise floor
  std::string Mask;                ///< region of interest "ARRAY>VALUE" (>, >=, <, <=); empty: all
  double MaxOutputMegabytes = 500; ///< the files written at most, in MB; 0: no limit
  int Dimensions = 64;             ///< samples per axis of a built-in dataset
  std::string OutputDirectory = "tensorscope-output";
  bool Picture = true;
  bool Curves = true;              ///< extract degenerate curves (thesis 6.2)
  bool Neutral = true;             ///< extract the neutral surface (thesis 2.2.1, 6.1.1)
  bool Traceless = true;           ///< extract the traceless surface (when there is one)
  double MinCurveLength = 0.0;     ///< drop curves shorter than this fraction of the diagonal
  double MinCurveStrength = 0.0;   ///< drop curves weaker than this fraction of max |dev|
  double MaxCurveGap = 2.0;        ///< join curve ends across gaps of up to this many cells
  double MinNeutralStrength = 0.0; ///< neutral surface only where |dev| reaches this fraction
  double TripleThreshold = 1e-3;   ///< near-isotropic fraction (triple-degenerate regions)
  int Hyperstreamlines = -1;       ///< eigenvector field to trace (0 major, 1 medium, 2 minor); -1 off
  double Separation = 0.05;        ///< evenly spaced hyperstreamlines: d_sep / bounding-box diagonal
  bool Glyphs = true;              ///< traceless superquadric glyphs on the slice (thesis 6.3, Fig. 6.1b)
  std::array<int, 2> PictureSize = { { 1024, 768 } };
  char SliceNormal = 'y';          ///< axis normal to the picture's slice
  bool Quiet = false;
};

/// Result of parsing: what to run, or an exit code with a message.
struct ParseResult
{
  enum class Action
  {
    Analyze,
    Exit
  } What = Action::Analyze;
  int ExitCode = 0;
  std::string Message; ///< printed to stdout when ExitCode is 0, else to stderr
  AnalyzeOptions Analyze;
};

/// Parses argv. No arguments means `analyze` of the built-in Sullivan vortex.
ParseResult Parse(int argc, char* argv[]);

/// The text of `tensorscope --help`.
std::string Usage();

} // namespace tensorscope::cli

#endif
