"""Pictures of the N-RoSy design applications (thesis 3.5) with plain VTK
rendering (offscreen; needs an X server or xvfb-run):

    from tensorscope.nrosy_pictures import render_hatching, render_lines
    render_hatching(surface, strokes, "hatch.png", light=(1, 1, 1))
    render_lines(surface, lines, "remesh.png", singularities=sing)

`render_hatching` draws vtkNRoSyHatching's strokes as black ink over the
surface shaded as white paper by one light from the strokes' light
direction; `render_lines` draws polylines colored by their cell array Family
(blue 0, orange 1) with IsSeparatrix lines in green, over a gray surface,
with optional N-RoSy glyphs and singularities (vtkNRoSySingularities'
output: red positive, blue negative). Lines are lifted off the surface by
`lift` x its diagonal along their point array Normals (the filters' output;
for other lines the normal of the nearest surface vertex).
Both return the path written.
"""
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkGlyph3D
from vtkmodules.vtkFiltersGeneral import vtkWarpVector
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkPolyDataMapper, vtkRenderWindow, vtkRenderer,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

__all__ = ["render_hatching", "render_lines"]


def _actor(renderer, data, color, width=1.0, port=None):
    mapper = vtkPolyDataMapper()
    if port is not None:
        mapper.SetInputConnection(port)
    else:
        mapper.SetInputData(data)
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*color)
    actor.GetProperty().SetLineWidth(width)
    renderer.AddActor(actor)
    return actor


def _camera(renderer, surface, view, zoom):
    b = surface.GetBounds()
    c = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
    cam = renderer.GetActiveCamera()
    cam.SetFocalPoint(*c)
    cam.SetPosition(*[c[k] + view[k] for k in range(3)])
    cam.SetViewUp(0, 0, 1)
    renderer.ResetCamera()
    cam.Zoom(zoom)
    return c


def _write(renderer, png, size):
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
    w = vtkPNGWriter()
    w.SetFileName(png)
    w.SetInputConnection(grab.GetOutputPort())
    w.Write()
    window.Finalize()
    return png


def _lifted(lines, surface, lift):
    """@p lines moved by @p lift x the surface diagonal along their point
    array Normals (so that the surface does not hide them)."""
    if lines is None or lines.GetNumberOfPoints() == 0 or lift == 0.0:
        return lines
    if lines.GetPointData().GetArray("Normals") is None:
        # Lines without normals (e.g. vtkNRoSyStreamlines): the normal of
        # the nearest surface vertex.
        from vtkmodules.vtkCommonCore import vtkDoubleArray
        from vtkmodules.vtkCommonDataModel import vtkStaticPointLocator
        from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
        pn = vtkPolyDataNormals()
        pn.SetInputData(surface)
        pn.SplittingOff()
        pn.ConsistencyOff()
        pn.Update()
        surf_normals = pn.GetOutput().GetPointData().GetNormals()
        locator = vtkStaticPointLocator()
        locator.SetDataSet(pn.GetOutput())
        locator.BuildLocator()
        normals = vtkDoubleArray()
        normals.SetName("Normals")
        normals.SetNumberOfComponents(3)
        for i in range(lines.GetNumberOfPoints()):
            normals.InsertNextTuple(surf_normals.GetTuple3(locator.FindClosestPoint(lines.GetPoint(i))))
        with_normals = vtkPolyData()
        with_normals.ShallowCopy(lines)
        with_normals.GetPointData().AddArray(normals)
        lines = with_normals
    w = vtkWarpVector()
    w.SetInputData(lines)
    w.SetInputArrayToProcess(0, 0, 0, 0, "Normals")
    w.SetScaleFactor(lift * surface.GetLength())
    w.Update()
    out = vtkPolyData()
    out.ShallowCopy(w.GetOutput())
    return out


def _select(lines, keep):
    """The cells c of @p lines with keep(c) as a new vtkPolyData of polylines
    (with their Normals)."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    normals = lines.GetPointData().GetArray("Normals")
    kept = vtkDoubleArray()
    kept.SetName("Normals")
    kept.SetNumberOfComponents(3)
    pts = vtkPoints()
    cells = vtkCellArray()
    for c in range(lines.GetNumberOfCells()):
        if not keep(c):
            continue
        ids = lines.GetCell(c).GetPointIds()
        cells.InsertNextCell(ids.GetNumberOfIds())
        for k in range(ids.GetNumberOfIds()):
            cells.InsertCellPoint(pts.InsertNextPoint(lines.GetPoint(ids.GetId(k))))
            if normals is not None:
                kept.InsertNextTuple(normals.GetTuple3(ids.GetId(k)))
    out = vtkPolyData()
    out.SetPoints(pts)
    out.SetLines(cells)
    if normals is not None:
        out.GetPointData().AddArray(kept)
    return out


def render_hatching(surface, strokes, png, light=(1.0, 1.0, 1.0), size=(600, 600), view=(2.2, -3.0, 2.0),
                    zoom=1.0, width=1.5, lift=0.002):
    """Black hatch strokes over the surface lit as white paper from @p light."""
    renderer = vtkRenderer()
    renderer.SetBackground(1, 1, 1)
    paper = _actor(renderer, surface, (1, 1, 1))
    paper.GetProperty().SetAmbient(0.55)
    paper.GetProperty().SetDiffuse(0.45)
    _actor(renderer, _lifted(strokes, surface, lift), (0.05, 0.05, 0.05), width)
    c = _camera(renderer, surface, view, zoom)
    renderer.RemoveAllLights()
    lamp = vtkLight()
    lamp.SetLightTypeToSceneLight()
    lamp.SetPositional(False)
    lamp.SetFocalPoint(*c)
    lamp.SetPosition(*[c[k] + light[k] for k in range(3)])
    renderer.AddLight(lamp)
    return _write(renderer, png, size)


def render_lines(surface, lines, png, singularities=None, glyphs=None, size=(600, 600), view=(2.2, -3.0, 2.0),
                 zoom=1.0, width=1.5, ball=0.012, lift=0.002):
    """Lines by family (blue 0, orange 1, separatrices green) over a gray
    surface, with optional glyphs (dark gray) and singularities."""
    renderer = vtkRenderer()
    renderer.SetBackground(1, 1, 1)
    _actor(renderer, surface, (0.85, 0.85, 0.8))
    if glyphs is not None:
        _actor(renderer, glyphs, (0.3, 0.3, 0.35), 1.0)
    if lines is not None and lines.GetNumberOfCells():
        fam = lines.GetCellData().GetArray("Family")
        sep = lines.GetCellData().GetArray("IsSeparatrix")

        def is_sep(c):
            return sep is not None and sep.GetTuple1(c) != 0

        def family(c):
            return int(fam.GetTuple1(c)) if fam is not None else 0

        for keep, color, w in ((lambda c: not is_sep(c) and family(c) == 0, (0.15, 0.3, 0.75), width),
                               (lambda c: not is_sep(c) and family(c) != 0, (0.9, 0.5, 0.1), width),
                               (is_sep, (0.1, 0.6, 0.2), 2.0 * width)):
            _actor(renderer, _lifted(_select(lines, keep), surface, lift), color, w)
    if singularities is not None and singularities.GetNumberOfPoints():
        sphere = vtkSphereSource()
        sphere.SetRadius(ball * surface.GetLength())
        sign = singularities.GetPointData().GetArray("Sign")
        for value, color in ((1, (0.85, 0.15, 0.1)), (-1, (0.1, 0.15, 0.85))):
            pts = vtkPoints()
            for i in range(singularities.GetNumberOfPoints()):
                if sign is None or sign.GetTuple1(i) == value:
                    pts.InsertNextPoint(singularities.GetPoint(i))
            poly = vtkPolyData()
            poly.SetPoints(pts)
            g = vtkGlyph3D()
            g.SetInputData(poly)
            g.SetSourceConnection(sphere.GetOutputPort())
            _actor(renderer, None, color, port=g.GetOutputPort())
            if sign is None:
                break
    _camera(renderer, surface, view, zoom)
    return _write(renderer, png, size)
