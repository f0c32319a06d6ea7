#include "tsCommandLine.h"

#include "tsReaders.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

namespace tensorscope::cli
{

std::string Usage()
{
  return R"(tensorscope - tensor-field analysis of flow data (TensorScope )" TENSORSCOPE_VERSION R"()

Usage:
  tensorscope [analyze] [options]
  tensorscope --help | --version

analyze (the default command) computes the rate-of-strain tensor of a velocity
field (or takes a given 6/9-component tensor field), its eigenvalues,
eigenvectors and invariants (mode, lune coordinates, LP-type angle,
discriminant, linear/planar class) and its topology: the degenerate curves
(classified linear/planar and wedge/trisector, with transition points), the
neutral surface (where the deviator's medium eigenvalue is zero: it separates
linear from planar regions) and the traceless surface (trace zero; skipped with
a note when the field is traceless everywhere, as the rate of strain of an
incompressible flow). It writes them as VTK XML files, prints a summary and
renders three pictures: a slice colored by the tensor mode (green linear, gray
neutral, red planar), the degenerate curves as tubes (green linear wedge, blue
linear trisector, yellow planar wedge, red planar trisector) and the
semi-transparent neutral surface with the curves (thesis Fig. 6.1c). Without
options it analyzes the built-in Sullivan vortex.

Input (one of):
  --source NAME     built-in dataset: sullivan (default), twosullivan, abc,
                    tornado, benard
  --input FILE      a data file, its format chosen by the extension: XML (.vti
                    .vtu .vts .vtr .vtp .vtm .pvti ...), legacy .vtk, Exodus II
                    (.ex2 .exo .e .g), EnSight (.case), a PLOT3D grid (.xyz .x
                    .g .p3d, or any name with --plot3d-q) or a raw volume (any
                    name, with --raw-dims); examples in docs/cli.md
  --array NAME      the point or cell array to analyze: a 3-component velocity
                    or a 6/9-component tensor (default: "Velocity" for built-in
                    data; for files the active vectors, else the first
                    3-component array, else the first tensor array)

PLOT3D and raw input (with --input):
  --plot3d-q FILE   the PLOT3D solution (q) file of the grid in --input (binary:
                    byte order, precision, byte counts, blanking and multigrid
                    detected; ASCII: one 3D grid); the velocity analyzed is
                    momentum / density, array "Velocity"
  --raw-dims NX,NY,NZ  --input is a raw binary volume of NX x NY x NZ points
                    (each >= 2): the values of a point interleaved, x fastest,
                    then y, then z; its size must be H + NX*NY*NZ*C*bytes
  --raw-type TYPE   float32, float64, int8, uint8, int16, uint16, int32, uint32
  --raw-components C  values per point (default 1): 3 is a velocity (array
                    "Velocity"), 6 (XX YY ZZ XY YZ XZ) or 9 (row-major) a tensor
                    ("Tensor"), other counts "Scalars"
  --raw-spacing DX,DY,DZ  distance between points (default 1,1,1)
  --raw-origin X,Y,Z      position of the first point (default 0,0,0)
  --raw-endian E    byte order: little (default) or big
  --raw-header H    bytes to skip at the start of the file (default 0)

Options:
  --dims N          samples per axis of a built-in dataset (default 64)
  --out DIR         output folder (default ./tensorscope-output)
  --slice AXIS      normal of the picture's slice: x, y (default) or z
  --size WxH        picture size in pixels (default 1024x768)
  --no-picture      do not render (no X display needed)
  --no-curves       skip the degenerate curves
  --no-neutral      skip the neutral surface (and its picture)
  --no-traceless    skip the traceless surface
  --no-glyphs       skip the traceless superquadric glyphs on the slice
                    (glyphs.vtp, glyphs.png; thesis 6.3, Fig. 6.1b)
Noise and scale (docs/noise.md):
  --smooth W        analyze the field at a scale: the rate of strain of the
                    Gaussian-weighted quadratic fit of the velocity (a tensor:
                    Gaussian smoothing) of standard deviation W cells; 0:
                    none; auto (default): the width among 0, 1, 2, 3, 4 that
                    makes the most degenerate-curve length significant
  --noise-floor F   the noise floor of the deviator, in its eigenvalues'
                    units (default: estimated from the data and reported)
  --min-significance F  draw and list the curves of at least this
                    significance (robustness over the noise floor; default
                    3); every curve is written, with its "Significance"
  --signal-to-noise F   topology only where the deviator magnitude reaches F
                    times the noise floor (default 3; 0: everywhere)
  --mask 'ARRAY>VALUE'  region of interest: only points where the point array
                    (e.g. a mask or an intensity) compares so with VALUE
                    (> >= < <=); the others are missing values
  --max-output MB   write at most MB megabytes of files (default 500; 0: no
                    limit); what does not fit is skipped and named
  --min-curve-length F    drop curves shorter than F times the data's
                    bounding-box diagonal (default 0)
  --min-curve-strength F  drop curves whose mean deviator magnitude is below
                    F times its maximum (default 0)
  --max-curve-gap F       repair degenerate curves within F cell sizes: prune
                    duplicate branches and spurs, drop face loops, join
                    ends inside the domain across gaps (default 2; 0: off)
  --min-neutral-strength F  keep the neutral surface only in cells with a
                    deviator magnitude of at least F times its maximum
                    (default 0: all of it)
  --triple-threshold F    deviator magnitude (relative to its maximum) below
                    which a region counts as triple degenerate (default 1e-3)
  --hyperstreamlines FIELD  trace evenly spaced hyperstreamlines of the
                    major, medium or minor eigenvector field (thesis 6.3,
                    5.5.2); off by default
  --separation F    their spacing, F times the bounding-box diagonal
                    (default 0.05)
  --quiet           no progress bar
  -h, --help        this text
  --version         the version

Outputs in DIR: tensors.<ext> (input, RateOfStrain, Vorticity, Divergence and
the invariants), degenerate-curves.vtp and transition-points.vtp,
neutral-surface.vtp, traceless-surface.vtp (when the field has one; .vtm for
multiblock input), analysis.png, degenerate-curves.png, neutral-surface.png,
summary.txt; with --hyperstreamlines also hyperstreamlines.vtp and
hyperstreamlines.png (square streamtubes colored by the followed
eigenvalue). Rendering needs an X display; on a headless machine run it
under `xvfb-run -a`.

Exit status: 0 on success, 1 on a failed analysis, 2 on bad usage or input.
)";
}

namespace
{
ParseResult Fail(const std::string& message)
{
  ParseResult r;
  r.What = ParseResult::Action::Exit;
  r.ExitCode = 2;
  r.Message = "tensorscope: " + message + "\nTry 'tensorscope --help'.";
  return r;
}

/// "A,B,C" as three finite numbers.
bool ParseTriple(const std::string& text, std::array<double, 3>& out)
{
  const char* p = text.c_str();
  for (int k = 0; k < 3; ++k)
  {
    char* end = nullptr;
    out[k] = std::strtod(p, &end);
    if (end == p || !std::isfinite(out[k]) || *end != (k < 2 ? ',' : '\0'))
    {
      return false;
    }
    p = end + 1;
  }
  return true;
}

/// "A,B,C" as three integers in [lo, hi].
bool ParseIntTriple(const std::string& text, long long lo, long long hi, std::array<int, 3>& out)
{
  const char* p = text.c_str();
  for (int k = 0; k < 3; ++k)
  {
    char* end = nullptr;
    const long long v = std::strtoll(p, &end, 10);
    if (end == p || *end != (k < 2 ? ',' : '\0') || v < lo || v > hi)
    {
      return false;
    }
    out[k] = static_cast<int>(v);
    p = end + 1;
  }
  return true;
}
}

ParseResult Parse(int argc, char* argv[])
{
  ParseResult result;
  AnalyzeOptions& o = result.Analyze;
  int i = 1;
  if (i < argc && std::string(argv[i]) == "analyze")
  {
    ++i;
  }
  bool haveSource = false;
  for (; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc)
      {
        return false;
      }
      out = argv[++i];
      return true;
    };
    std::string v;
    if (arg == "-h" || arg == "--help")
    {
      result.What = ParseResult::Action::Exit;
      result.Message = Usage();
      return result;
    }
    if (arg == "--version")
    {
      result.What = ParseResult::Action::Exit;
      result.Message = "tensorscope " TENSORSCOPE_VERSION;
      return result;
    }
    if (arg == "--source")
    {
      static const std::set<std::string> known = { "sullivan", "twosullivan", "abc", "tornado",
        "benard" };
      if (!value(v) || !known.count(v))
      {
        return Fail("--source needs one of: sullivan, twosullivan, abc, tornado, benard");
      }
      o.Source = v;
      haveSource = true;
    }
    else if (arg == "--input")
    {
      if (!value(o.Input))
      {
        return Fail("--input needs a file name");
      }
    }
    else if (arg == "--array")
    {
      if (!value(o.Array) || o.Array.empty())
      {
        return Fail("--array needs an array name");
      }
    }
    else if (arg == "--plot3d-q")
    {
      if (!value(o.Plot3DQ) || o.Plot3DQ.empty())
      {
        return Fail("--plot3d-q needs the PLOT3D solution (q) file name");
      }
    }
    else if (arg == "--raw-dims")
    {
      if (!value(v) || !ParseIntTriple(v, 2, 100000, o.RawDims))
      {
        return Fail("--raw-dims needs NX,NY,NZ: three integers >= 2 (points per axis of a "
                    "volume, at most 100000)");
      }
    }
    else if (arg == "--raw-type")
    {
      if (!value(o.RawType) || RawTypeSize(o.RawType) == 0)
      {
        return Fail("--raw-type needs one of: " + RawTypeNames() +
          (o.RawType.empty() ? std::string() : " (not '" + o.RawType + "')"));
      }
    }
    else if (arg == "--raw-components")
    {
      char* end = nullptr;
      long c = 0;
      if (value(v))
      {
        c = std::strtol(v.c_str(), &end, 10);
      }
      if (v.empty() || !end || *end || c < 1 || c > 9)
      {
        return Fail("--raw-components needs an integer between 1 and 9 (3: a velocity)");
      }
      o.RawComponents = static_cast<int>(c);
    }
    else if (arg == "--raw-spacing")
    {
      if (!value(v) || !ParseTriple(v, o.RawSpacing) ||
        !(o.RawSpacing[0] > 0 && o.RawSpacing[1] > 0 && o.RawSpacing[2] > 0))
      {
        return Fail("--raw-spacing needs DX,DY,DZ: three numbers > 0");
      }
    }
    else if (arg == "--raw-origin")
    {
      if (!value(v) || !ParseTriple(v, o.RawOrigin))
      {
        return Fail("--raw-origin needs X,Y,Z: three numbers");
      }
    }
    else if (arg == "--raw-endian")
    {
      if (!value(v) || (v != "little" && v != "big"))
      {
        return Fail("--raw-endian needs little or big");
      }
      o.RawBigEndian = v == "big";
    }
    else if (arg == "--raw-header")
    {
      char* end = nullptr;
      long long h = -1;
      if (value(v))
      {
        h = std::strtoll(v.c_str(), &end, 10);
      }
      if (v.empty() || !end || *end || h < 0)
      {
        return Fail("--raw-header needs a number of bytes >= 0");
      }
      o.RawHeader = h;
    }
    else if (arg == "--dims")
    {
      char* end = nullptr;
      if (!value(v) || (o.Dimensions = static_cast<int>(std::strtol(v.c_str(), &end, 10)), *end) ||
        o.Dimensions < 4 || o.Dimensions > 2048)
      {
        return Fail("--dims needs an integer between 4 and 2048");
      }
    }
    else if (arg == "--out")
    {
      if (!value(o.OutputDirectory) || o.OutputDirectory.empty())
      {
        return Fail("--out needs a folder name");
      }
    }
    else if (arg == "--slice")
    {
      if (!value(v) || v.size() != 1 || std::string("xyz").find(v[0]) == std::string::npos)
      {
        return Fail("--slice needs x, y or z");
      }
      o.SliceNormal = v[0];
    }
    else if (arg == "--size")
    {
      int w = 0, h = 0;
      char extra = 0;
      if (!value(v) || std::sscanf(v.c_str(), "%dx%d%c", &w, &h, &extra) != 2 || w < 16 ||
        h < 16 || w > 8192 || h > 8192)
      {
        return Fail("--size needs WIDTHxHEIGHT, e.g. 1024x768");
      }
      o.PictureSize = { { w, h } };
    }
    else if (arg == "--no-picture")
    {
      o.Picture = false;
    }
    else if (arg == "--min-curve-length" || arg == "--min-curve-strength" ||
      arg == "--min-neutral-strength" || arg == "--triple-threshold")
    {
      char* end = nullptr;
      double f = -1.0;
      if (value(v))
      {
        f = std::strtod(v.c_str(), &end);
      }
      if (v.empty() || !end || *end || !(f >= 0.0 && f <= 1.0))
      {
        return Fail(arg + " needs a fraction between 0 and 1");
      }
      (arg == "--min-curve-length"       ? o.MinCurveLength
          : arg == "--min-curve-strength"  ? o.MinCurveStrength
          : arg == "--min-neutral-strength" ? o.MinNeutralStrength
                                            : o.TripleThreshold) = f;
    }
    else if (arg == "--max-curve-gap")
    {
      char* end = nullptr;
      double f = -1.0;
      if (value(v))
      {
        f = std::strtod(v.c_str(), &end);
      }
      if (v.empty() || !end || *end || !(f >= 0.0 && f <= 1e6))
      {
        return Fail(arg + " needs a number of cell sizes >= 0");
      }
      o.MaxCurveGap = f;
    }
    else if (arg == "--hyperstreamlines")
    {
      if (!value(v) || (v != "major" && v != "medium" && v != "minor"))
      {
        return Fail("--hyperstreamlines needs major, medium or minor");
      }
      o.Hyperstreamlines = v == "major" ? 0 : v == "medium" ? 1 : 2;
    }
    else if (arg == "--separation")
    {
      char* end = nullptr;
      double f = -1.0;
      if (value(v))
      {
        f = std::strtod(v.c_str(), &end);
      }
      if (v.empty() || !end || *end || !(f >= 0.005 && f <= 0.5))
      {
        return Fail("--separation needs a fraction between 0.005 and 0.5");
      }
      o.Separation = f;
    }
    else if (arg == "--no-curves")
    {
      o.Curves = false;
    }
    else if (arg == "--no-neutral")
    {
      o.Neutral = false;
    }
    else if (arg == "--no-traceless")
    {
      o.Traceless = false;
    }
    else if (arg == "--no-glyphs")
    {
      o.Glyphs = false;
    }
    else if (arg == "--smooth")
    {
      char* end = nullptr;
      const double w = value(v) ? std::strtod(v.c_str(), &end) : -1.0;
      if (v == "auto")
      {
        o.SmoothingWidth = -1.0;
      }
      else if (v.empty() || end == v.c_str() || *end != '\0' || !(w >= 0.0 && w <= 16.0))
      {
        return Fail("--smooth needs a width in cells between 0 and 16, or auto");
      }
      else
      {
        o.SmoothingWidth = w;
      }
    }
    else if (arg == "--noise-floor" || arg == "--min-significance" || arg == "--signal-to-noise" ||
      arg == "--max-output")
    {
      char* end = nullptr;
      const double x = value(v) ? std::strtod(v.c_str(), &end) : -1.0;
      if (v.empty() || end == v.c_str() || *end != '\0' || !(x >= 0.0) || !std::isfinite(x))
      {
        return Fail(arg + " needs a number >= 0");
      }
      (arg == "--noise-floor"           ? o.NoiseFloor
          : arg == "--min-significance" ? o.MinSignificance
          : arg == "--signal-to-noise"  ? o.SignalToNoise
                                        : o.MaxOutputMegabytes) = x;
    }
    else if (arg == "--mask")
    {
      if (!value(o.Mask) || o.Mask.find_first_of("<>") == std::string::npos)
      {
        return Fail("--mask needs ARRAY>VALUE, ARRAY>=VALUE, ARRAY<VALUE or ARRAY<=VALUE");
      }
    }
    else if (arg == "--quiet")
    {
      o.Quiet = true;
    }
    else
    {
      return Fail("unknown argument '" + arg + "'");
    }
  }
  if (haveSource && !o.Input.empty())
  {
    return Fail("give either --source or --input, not both");
  }
  {
    // PLOT3D and raw input: companions of --input, complete, not mixed.
    const AnalyzeOptions defaults;
    const bool raw = o.RawDims != defaults.RawDims || o.RawType != defaults.RawType ||
      o.RawComponents != defaults.RawComponents || o.RawSpacing != defaults.RawSpacing ||
      o.RawOrigin != defaults.RawOrigin || o.RawBigEndian != defaults.RawBigEndian ||
      o.RawHeader != defaults.RawHeader;
    if (!o.Plot3DQ.empty() && o.Input.empty())
    {
      return Fail("--plot3d-q needs its grid file: --input GRID --plot3d-q SOLUTION");
    }
    if (raw && o.Input.empty())
    {
      return Fail("the --raw-* options describe a raw volume given with --input FILE");
    }
    if (raw && !o.Plot3DQ.empty())
    {
      return Fail("give either --plot3d-q or the --raw-* options, not both");
    }
    if (raw && o.RawDims[0] == 0)
    {
      return Fail("a raw volume needs --raw-dims NX,NY,NZ");
    }
    if (raw && o.RawType.empty())
    {
      return Fail("a raw volume needs --raw-type TYPE (" + RawTypeNames() + ")");
    }
  }
  return result;
}

} // namespace tensorscope::cli
