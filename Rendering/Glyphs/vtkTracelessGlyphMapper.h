/**
 * @class   vtkTracelessGlyphMapper
 * @brief   draws the glyphs of vtkTracelessSuperquadricGlyphs on the GPU
 *          without building per-glyph geometry
 *
 * Input: a vtkDataSet with a 9- or 6-component point tensor array (input
 * array 0, by default the active tensors). The glyphs are those of
 * vtkTracelessSuperquadricGlyphs (thesis 6.3, Fig. 6.6), defined by the
 * properties of GetGlyphSettings() (type, trace removal, scaling, sampling,
 * resolution, colors, bands): the mapper computes the same per-glyph shape
 * parameters on the CPU (tsTensorGlyphs.h: frame, radii, superquadric
 * exponents, body color, bands; 96 bytes per glyph), uploads them as
 * per-instance vertex attributes, and draws one shared (theta, phi) grid of
 * unit directions with glDrawElementsInstanced; the vertex shader evaluates
 * the glyph's surface point, normal and band color with the formula of
 * tsTensorGlyphs.h. It renders the same picture as the filter's output drawn
 * with a vtkPolyDataMapper (colors direct, one headlight), with memory per
 * glyph independent of the resolution.
 *
 * The instance data are rebuilt when the input, the selected array, the
 * settings or the mapper change. Lighting follows VTK's single-headlight
 * model (ambient, diffuse and specular of the actor's property); other light
 * set-ups are approximated by the headlight. Picking and selection are not
 * supported.
 *
 * @sa vtkTracelessSuperquadricGlyphs vtkOpenGLGlyph3DMapper
 */
#ifndef vtkTracelessGlyphMapper_h
#define vtkTracelessGlyphMapper_h

#include "TensorScopeRenderingGlyphsModule.h"
#include "vtkMapper.h"
#include "vtkNew.h" // for vtkNew

class vtkDataSet;
class vtkTracelessSuperquadricGlyphs;

class TENSORSCOPERENDERINGGLYPHS_EXPORT vtkTracelessGlyphMapper : public vtkMapper
{
public:
  static vtkTracelessGlyphMapper* New();
  vtkTypeMacro(vtkTracelessGlyphMapper, vtkMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The glyph settings: a vtkTracelessSuperquadricGlyphs whose properties
   * (not its input or output) define the glyphs drawn. Changing them redraws.
   */
  vtkTracelessSuperquadricGlyphs* GetGlyphSettings();

  ///@{
  /** The input data set (points with a tensor array); or SetInputConnection. */
  void SetInputData(vtkDataSet* input);
  vtkDataSet* GetInput();
  ///@}

  void Render(vtkRenderer* ren, vtkActor* act) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  /** Input bounds enlarged by the largest glyph radius. */
  double* GetBounds() override;
  void GetBounds(double bounds[6]) override { this->Superclass::GetBounds(bounds); }

  ///@{
  /** The glyphs are opaque (colors carry no alpha). */
  bool HasOpaqueGeometry() override { return true; }
  bool HasTranslucentPolygonalGeometry() override { return false; }
  ///@}

  /** Number of glyphs drawn at the last render. */
  vtkGetMacro(NumberOfGlyphs, vtkIdType);

  /** Bytes uploaded to the GPU at the last rebuild (instances + shared mesh). */
  vtkGetMacro(GPUMemorySize, vtkIdType);

  /** Seconds spent building the instance data at the last rebuild (CPU). */
  vtkGetMacro(BuildTime, double);

protected:
  vtkTracelessGlyphMapper();
  ~vtkTracelessGlyphMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  /// Recomputes the instance data; false (and an error) on bad input.
  bool BuildInstances(vtkDataSet* input, double bounds[6]);

  vtkTracelessSuperquadricGlyphs* GlyphSettings;
  vtkIdType NumberOfGlyphs = 0;
  vtkIdType GPUMemorySize = 0;
  double BuildTime = 0.0;
  double GlyphBounds[6];

private:
  vtkTracelessGlyphMapper(const vtkTracelessGlyphMapper&) = delete;
  void operator=(const vtkTracelessGlyphMapper&) = delete;

  class Internals;
  Internals* Internal;
};

#endif
