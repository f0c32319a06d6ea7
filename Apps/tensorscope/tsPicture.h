/**
 * @file tsPicture.h
 * @brief The CLI's pictures: a slice through the data colored by tensor mode,
 * the degenerate curves, the neutral surface with the curves.
 */
#ifndef tsPicture_h
#define tsPicture_h

#include <array>
#include <string>

class vtkDataObject;

namespace tensorscope::cli
{

struct PictureOptions
{
  std::string FileName;      ///< PNG to write
  std::string Title;         ///< text at the top
  std::array<int, 2> Size = { { 1024, 768 } };
  char SliceNormal = 'y';    ///< axis normal to the slice through the centre
  double Azimuth = 30.0;     ///< oblique views (curves, hyperstreamlines): camera azimuth
  double Elevation = 25.0;   ///< and elevation, degrees
  /// Mode slice: where "DeviatorMagnitude" is below this (the signal-to-noise
  /// threshold), the slice is dark gray instead of colored by mode; 0: all colored.
  double SignificantDeviator = 0.0;
  std::string Note;          ///< a line of text at the bottom (empty: none)
};

/**
 * Renders offscreen: the slice through the centre of @p data normal to
 * SliceNormal, colored by its point array "Mode" (red planar, gray neutral,
 * green linear; thesis 6.4.1), dark gray where the deviator is below
 * SignificantDeviator (indistinguishable from the noise), with the data's
 * outline, a color legend and the title, and writes the PNG. Returns an empty string or the reason it failed.
 */
std::string RenderModeSlice(vtkDataObject* data, const PictureOptions& options);

/// Bounds of a data set or of all leaves of a composite data set.
void DataBounds(vtkDataObject* data, double bounds[6]);

/**
 * Renders offscreen the degenerate curves @p curves (vtkDegenerateCurves'
 * first output, composite or not) as tubes colored by type (thesis 6.3),
 * the transition points @p transitions as white spheres, inside the outline
 * of @p domain, in an oblique view, with a color key; writes the PNG.
 */
std::string RenderDegenerateCurves(vtkDataObject* curves, vtkDataObject* transitions,
  vtkDataObject* domain, const PictureOptions& options);

/**
 * Renders offscreen the neutral surface @p neutral (vtkNeutralSurface's
 * output, composite or not) semi-transparent, in the style of thesis Fig.
 * 6.1c: opacity rising towards the silhouettes like a smoke surface, colored
 * by "Trace" (diverging, blue contraction, red expansion), or by "Magnitude"
 * when the trace is negligible (incompressible flows), with a color bar;
 * with the degenerate curves @p curves and transition points @p transitions
 * (either may be null) as in RenderDegenerateCurves; writes the PNG.
 */
std::string RenderNeutralSurface(vtkDataObject* neutral, vtkDataObject* curves,
  vtkDataObject* transitions, vtkDataObject* domain, const PictureOptions& options);

/**
 * Renders offscreen the hyperstreamlines @p lines (vtkHyperstreamlines'
 * output, composite or not) as square streamtubes (vtkHyperstreamlineTubes)
 * colored by the followed eigenvalue (component @p field of "Eigenvalues"),
 * with a color bar, inside the outline of @p domain; writes the PNG.
 */
std::string RenderHyperstreamlines(vtkDataObject* lines, vtkDataObject* domain, int field,
  const PictureOptions& options);

/**
 * Renders offscreen the tensor glyphs @p glyphs (vtkTracelessSuperquadricGlyphs'
 * output with its GlyphColors) on the slice through the centre of @p domain
 * normal to SliceNormal, seen along the normal as in thesis Fig. 6.1b, with a
 * color key (green linear, red planar, gray neutral); writes the PNG.
 */
std::string RenderGlyphs(vtkDataObject* glyphs, vtkDataObject* domain, const PictureOptions& options);

} // namespace tensorscope::cli

#endif
