/**
 * @class   vtkNRoSyGlyphs
 * @brief   N line segments or arrows per sample point showing an N-RoSy field
 *
 * Same input as vtkNRoSySingularities (a triangle surface with the field as a
 * 3-component point array, Order or field data "RoSyOrder"). At every Stride-th
 * point the N member vectors (thesis eq. 3.1) are drawn as line segments
 * from the point (or as arrows with two short head strokes), tangent to the
 * surface, of length Scale x (mean edge length) x (R / largest R when
 * ScaleByStrength is on). Output: polylines with cell array "Member" (the
 * member index k) and field data RoSyOrder.
 */
#ifndef vtkNRoSyGlyphs_h
#define vtkNRoSyGlyphs_h

#include "TensorScopeFiltersNRoSyModule.h"
#include "vtkPolyDataAlgorithm.h"

class vtkNRoSyGlyphsInternals;

class TENSORSCOPEFILTERSNROSY_EXPORT vtkNRoSyGlyphs : public vtkPolyDataAlgorithm
{
public:
  static vtkNRoSyGlyphs* New();
  vtkTypeMacro(vtkNRoSyGlyphs, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Order N of the field; 0 (the default) takes field data "RoSyOrder". */
  vtkSetMacro(Order, int);
  vtkGetMacro(Order, int);
  ///@}

  ///@{
  /** Glyph length in mean edge lengths. Default 0.8. */
  vtkSetClampMacro(Scale, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Scale, double);
  ///@}

  ///@{
  /** Use every Stride-th point. Default 1. */
  vtkSetClampMacro(Stride, int, 1, VTK_INT_MAX);
  vtkGetMacro(Stride, int);
  ///@}

  ///@{
  /** Scale the glyphs by strength relative to the largest. Default off. */
  vtkSetMacro(ScaleByStrength, bool);
  vtkGetMacro(ScaleByStrength, bool);
  vtkBooleanMacro(ScaleByStrength, bool);
  ///@}

  ///@{
  /** Arrow heads (needed to tell odd N apart). Default on. */
  vtkSetMacro(Arrows, bool);
  vtkGetMacro(Arrows, bool);
  vtkBooleanMacro(Arrows, bool);
  ///@}

protected:
  vtkNRoSyGlyphs();
  ~vtkNRoSyGlyphs() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Order = 0;
  double Scale = 0.8;
  int Stride = 1;
  bool ScaleByStrength = false;
  bool Arrows = true;

private:
  // The prepared surface (mesh, frames), reused while the input's points
  // and triangles are unchanged (tsNRoSyInput.h).
  vtkNRoSyGlyphsInternals* Internals;

  vtkNRoSyGlyphs(const vtkNRoSyGlyphs&) = delete;
  void operator=(const vtkNRoSyGlyphs&) = delete;
};

#endif
