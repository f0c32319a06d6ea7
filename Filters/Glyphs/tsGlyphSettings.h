/**
 * @file tsGlyphSettings.h
 * @brief The glyph options and palette of a vtkTracelessSuperquadricGlyphs'
 * properties, shared by the filter and vtkTracelessGlyphMapper so both
 * evaluate the same glyphs (tsTensorGlyphs.h).
 */
#ifndef tsGlyphSettings_h
#define tsGlyphSettings_h

#include "tsTensorGlyphs.h"
#include "vtkTracelessSuperquadricGlyphs.h"

namespace tensorscope
{

inline GlyphOptions GlyphOptionsOf(vtkTracelessSuperquadricGlyphs* f)
{
  GlyphOptions o;
  o.Type = static_cast<GlyphType>(f->GetGlyphType());
  o.Traceless = f->GetTraceless();
  o.EdgeSharpness = f->GetEdgeSharpness();
  o.Gamma = f->GetGamma();
  o.MinimumRadius = f->GetMinimumRadius();
  o.NeutralWidth = f->GetNeutralWidth();
  o.BandWidth = f->GetBands() ? f->GetBandWidth() : 0.0;
  o.ScaleFactor = f->GetScaleFactor();
  o.ScaleByMagnitude = f->GetScaleByMagnitude();
  o.ClampScaling = f->GetClampScaling();
  o.MaxRadius = f->GetMaxRadius();
  return o;
}

inline GlyphPalette GlyphPaletteOf(vtkTracelessSuperquadricGlyphs* f)
{
  GlyphPalette p;
  const double* c = f->GetLinearColor();
  p.Linear = Vector3(c[0], c[1], c[2]);
  c = f->GetPlanarColor();
  p.Planar = Vector3(c[0], c[1], c[2]);
  c = f->GetNeutralColor();
  p.Neutral = Vector3(c[0], c[1], c[2]);
  p.Lightness = f->GetBodyLightness();
  return p;
}

} // namespace tensorscope

#endif
