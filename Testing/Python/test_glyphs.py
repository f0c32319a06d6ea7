"""Tensor glyphs (issue #5, thesis 6.3, Fig. 6.6) from Python.

  table    the Fig. 6.6 table as a regression image (TestGlyphsFigure66.png):
           columns linear degenerate, linear anisotropic, neutral, planar
           anisotropic, planar degenerate; rows ellipsoid, box, Kindlmann
           superquadric (tensor with its trace) and traceless superquadric
           (trace removed). Also checks the glyph counts and where the bands are.
  notch    glyphs of the notched plate's stress (../shared/data/fields/
           notch_stress.vtk, 6-component stress on quadratic cells; skips
           without it): TestGlyphsNotch.png, and the picture notch-glyphs.png in
           TENSORSCOPE_PICTURES (default TENSORSCOPE_TEMP).
  mapper   the same table drawn by vtkTracelessGlyphMapper on the GPU
           (TestGlyphMapperFigure66.png), compared with the filter's image too.

On a mismatch the new image is left in TENSORSCOPE_TEMP. Needs an X server
(run under xvfb-run)."""
import math
import os
import shutil
import sys

import tensorscope
from ts_baseline import THRESHOLD, compare, difference
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersModeling import vtkOutlineFilter
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderWindow,
                                         vtkRenderer, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

TEMP = os.environ["TENSORSCOPE_TEMP"]
DATA = os.environ.get("TENSORSCOPE_DATA", "")
PICTURES = os.environ.get("TENSORSCOPE_PICTURES", TEMP)
SKIP = 125

# Fig. 6.6 columns: eigenvalues (positive definite, so that the first three
# rows show the classical glyphs of the tensor itself); lune coordinate
# s = -1, -1/2, 0, +1/2, +1.
COLUMNS = [(3.0, 1.0, 1.0), (3.0, 1.5, 1.0), (3.0, 2.0, 1.0), (3.0, 2.5, 1.0), (3.0, 3.0, 1.0)]
ROWS = [("ELLIPSOID", False), ("BOX", False), ("SUPERQUADRIC", False),
        ("TRACELESS_SUPERQUADRIC", True)]
SPACING = 2.6


def rotation():
    """A fixed rotation so that the glyphs are seen from an oblique direction."""
    ax, ay = math.radians(25.0), math.radians(-35.0)
    rx = [[1, 0, 0], [0, math.cos(ax), -math.sin(ax)], [0, math.sin(ax), math.cos(ax)]]
    ry = [[math.cos(ay), 0, math.sin(ay)], [0, 1, 0], [-math.sin(ay), 0, math.cos(ay)]]
    return [[sum(rx[i][k] * ry[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def table_row(values):
    """Five points on a line with the Fig. 6.6 tensors R diag(l) R^T."""
    r = rotation()
    pts = vtkPoints()
    t = vtkDoubleArray()
    t.SetName("Tensor")
    t.SetNumberOfComponents(9)
    for c, l in enumerate(values):
        pts.InsertNextPoint(SPACING * c, 0.0, 0.0)
        m = [[sum(r[i][k] * l[k] * r[j][k] for k in range(3)) for j in range(3)] for i in range(3)]
        t.InsertNextTuple([m[i][j] for i in range(3) for j in range(3)])
    pd = vtkPolyData()
    pd.SetPoints(pts)
    pd.GetPointData().AddArray(t)
    return pd


def configure(f, kind, traceless):
    f.SetGlyphType(getattr(tensorscope.vtkTracelessSuperquadricGlyphs, kind))
    f.SetTraceless(traceless)
    f.SetScaleByMagnitude(False)
    f.SetScaleFactor(1.0)
    f.SetThetaResolution(48)
    f.SetPhiResolution(32)
    f.SetBands(traceless)
    f.SetInputArrayToProcess(0, 0, 0, 0, "Tensor")


def renderer_for(bounds):
    renderer = vtkRenderer()
    renderer.SetBackground(1.0, 1.0, 1.0)
    camera = renderer.GetActiveCamera()
    center = [0.5 * (bounds[2 * a] + bounds[2 * a + 1]) for a in range(3)]
    camera.SetFocalPoint(center)
    camera.SetPosition(center[0], center[1], center[2] + 10.0)
    camera.SetViewUp(0, 1, 0)
    renderer.ResetCamera(bounds)
    camera.Zoom(1.25)
    return renderer


def snapshot(renderer, filename, size=(800, 640)):
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(*size)
    window.AddRenderer(renderer)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(filename)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    window.Finalize()


def colored_actor(mapper):
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetSpecular(0.25)
    actor.GetProperty().SetSpecularPower(30)
    return actor








TABLE_BOUNDS = (-1.3, SPACING * 4 + 1.3, -SPACING * 3 - 1.3, 1.3, -1.3, 1.3)


def table_filter_actors(failed):
    """Actors of the 4 x 5 table from the filter; checks the geometry."""
    actors = []
    for row, (kind, traceless) in enumerate(ROWS):
        f = tensorscope.vtkTracelessSuperquadricGlyphs()
        configure(f, kind, traceless)
        f.SetInputData(table_row(COLUMNS))
        f.Update()
        out = f.GetOutput()
        ppg = 48 * 33
        if out.GetNumberOfPoints() != 5 * ppg:
            failed.append("%s: %d points, expected %d" % (kind, out.GetNumberOfPoints(), 5 * ppg))
            continue
        bands = out.GetPointData().GetArray("GlyphBand")
        present = [sorted(set(int(bands.GetTuple1(g * ppg + v)) for v in range(ppg)))
                   for g in range(5)]
        if traceless:
            # linear side: linear band; neutral: both; planar side: planar band
            want = [[-1, 0], [-1, 0], [-1, 0, 1], [0, 1], [0, 1]]
        else:
            want = [[0]] * 5
        if present != want:
            failed.append("%s: bands %s, expected %s" % (kind, present, want))
        mapper = vtkPolyDataMapper()
        mapper.SetInputData(out)
        mapper.SetColorModeToDirectScalars()
        mapper.ScalarVisibilityOn()
        actor = colored_actor(mapper)
        actor.SetPosition(0.0, -SPACING * row, 0.0)
        actors.append(actor)
    return actors


def test_table():
    failed = []
    renderer = renderer_for(TABLE_BOUNDS)
    for actor in table_filter_actors(failed):
        renderer.AddActor(actor)
    image = os.path.join(TEMP, "TestGlyphsFigure66.png")
    snapshot(renderer, image)
    compare(image, "TestGlyphsFigure66.png", failed)
    return failed


def test_mapper():
    failed = []
    if not hasattr(tensorscope, "vtkTracelessGlyphMapper"):
        print("vtkTracelessGlyphMapper is not built")
        return None
    renderer = renderer_for(TABLE_BOUNDS)
    for row, (kind, traceless) in enumerate(ROWS):
        mapper = tensorscope.vtkTracelessGlyphMapper()
        configure(mapper.GetGlyphSettings(), kind, traceless)
        mapper.SetInputData(table_row(COLUMNS))
        mapper.SetInputArrayToProcess(0, 0, 0, 0, "Tensor")
        actor = colored_actor(mapper)
        actor.SetPosition(0.0, -SPACING * row, 0.0)
        renderer.AddActor(actor)
    image = os.path.join(TEMP, "TestGlyphMapperFigure66.png")
    snapshot(renderer, image)
    compare(image, "TestGlyphMapperFigure66.png", failed)
    # Bad input: a missing array is an error, nothing is drawn, no crash.
    errors = []
    from vtkmodules.vtkCommonCore import vtkCommand
    bad = tensorscope.vtkTracelessGlyphMapper()
    bad.AddObserver(vtkCommand.ErrorEvent, lambda obj, ev, *a: errors.append(ev))
    bad.SetInputData(table_row(COLUMNS))
    bad.SetInputArrayToProcess(0, 0, 0, 0, "NoSuchArray")
    actor = colored_actor(bad)
    r = vtkRenderer()
    r.AddActor(actor)
    w = vtkRenderWindow()
    w.SetOffScreenRendering(1)
    w.SetSize(64, 64)
    w.AddRenderer(r)
    w.Render()
    w.Finalize()
    if not errors or bad.GetNumberOfGlyphs() != 0:
        failed.append("mapper with a missing array: %d errors, %d glyphs" % (len(errors), bad.GetNumberOfGlyphs()))
    # The same picture as the filter's.
    reference = os.path.join(TEMP, "TestGlyphsFigure66.png")
    if not os.path.exists(reference):
        test_table()
    error = difference(image, reference)
    print("mapper vs filter: thresholded image difference %g" % error)
    if error > THRESHOLD:
        failed.append("the mapper's table differs from the filter's by %g" % error)
    return failed


def test_notch():
    path = os.path.join(DATA, "fields", "notch_stress.vtk")
    if not DATA or not os.path.exists(path):
        print("skipping: %s not found" % path)
        return None
    reader = vtkUnstructuredGridReader()
    reader.SetFileName(path)
    reader.ReadAllTensorsOn()
    reader.ReadAllScalarsOn()
    reader.ReadAllVectorsOn()
    reader.ReadAllFieldsOn()
    reader.Update()
    grid = reader.GetOutput()
    pd = grid.GetPointData()
    name = None
    for i in range(pd.GetNumberOfArrays()):
        a = pd.GetArray(i)
        if a is not None and a.GetNumberOfComponents() in (6, 9):
            name = a.GetName()
            break
    failed = []
    if name is None:
        return ["no 6- or 9-component point array in %s" % path]
    b = grid.GetBounds()
    diagonal = math.sqrt(sum((b[2 * a + 1] - b[2 * a]) ** 2 for a in range(3)))
    f = tensorscope.vtkTracelessSuperquadricGlyphs()
    f.SetInputData(grid)
    f.SetInputArrayToProcess(0, 0, 0, 0, name)
    f.SetSamplingModeToJittered()
    f.SetMaximumNumberOfGlyphs(3000)
    f.SetSeed(1)
    # Size by the deviator's magnitude: the median stress gives 1.1% of the
    # diagonal, clamped at 1.4%.
    inv = tensorscope.vtkTensorInvariants()
    inv.SetInputData(grid)
    inv.SetInputArrayToProcess(0, 0, 0, 0, name)
    inv.Update()
    dm = inv.GetOutput().GetPointData().GetArray("DeviatorMagnitude")
    values = sorted(v for v in (dm.GetTuple1(i) for i in range(dm.GetNumberOfTuples())) if v > 0)
    median = values[len(values) // 2]
    f.SetScaleByMagnitude(True)
    f.SetScaleFactor(0.011 * diagonal / median)
    f.SetClampScaling(True)
    f.SetMaxRadius(0.014 * diagonal)
    f.SetThetaResolution(24)
    f.SetPhiResolution(12)
    f.Update()
    out = f.GetOutput()
    glyphs = out.GetNumberOfPoints() // (24 * 13)
    print("notch: %d points, stress array %s (%d components), %d glyphs"
          % (grid.GetNumberOfPoints(), name, pd.GetArray(name).GetNumberOfComponents(), glyphs))
    zero = sum(1 for i in range(dm.GetNumberOfTuples()) if dm.GetTuple1(i) == 0.0)
    print("notch: %d of %d points have a zero deviator (no glyph)" % (zero, grid.GetNumberOfPoints()))
    skipped = int(out.GetFieldData().GetArray("SkippedGlyphs").GetTuple1(0))
    if glyphs + skipped != 3000 or glyphs < 500:
        failed.append("notch: %d glyphs + %d skipped, expected 3000 samples" % (glyphs, skipped))
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(out)
    mapper.SetColorModeToDirectScalars()
    renderer = vtkRenderer()
    renderer.SetBackground(1.0, 1.0, 1.0)
    renderer.AddActor(colored_actor(mapper))
    outline = vtkOutlineFilter()
    outline.SetInputData(grid)
    om = vtkPolyDataMapper()
    om.SetInputConnection(outline.GetOutputPort())
    oa = vtkActor()
    oa.SetMapper(om)
    oa.GetProperty().SetColor(0.2, 0.2, 0.2)
    renderer.AddActor(oa)
    camera = renderer.GetActiveCamera()
    center = [0.5 * (b[2 * a] + b[2 * a + 1]) for a in range(3)]
    camera.SetFocalPoint(center)
    camera.SetPosition(center[0] + 0.15 * diagonal, center[1] - 0.45 * diagonal, center[2] + 1.2 * diagonal)
    camera.SetViewUp(0, 1, 0)
    renderer.ResetCamera(b)
    camera.Zoom(1.25)
    image = os.path.join(TEMP, "TestGlyphsNotch.png")
    snapshot(renderer, image)
    compare(image, "TestGlyphsNotch.png", failed)
    if PICTURES != TEMP:
        os.makedirs(PICTURES, exist_ok=True)
        shutil.copy(image, os.path.join(PICTURES, "notch-glyphs.png"))
    return failed


def main():
    mode = sys.argv[1] if len(sys.argv) > 1 else "table"
    result = {"table": test_table, "notch": test_notch, "mapper": test_mapper}[mode]()
    if result is None:
        return SKIP
    for f in result:
        print("FAILED:", f)
    return 1 if result else 0


if __name__ == "__main__":
    sys.exit(main())
