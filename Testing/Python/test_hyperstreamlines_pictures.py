"""Hyperstreamlines as square streamtubes (issue #6), from Python.

  images   regression images against Testing/Data/Baseline: evenly spaced
           minor lines of the Sullivan vortex' rate of strain
           (TestHyperstreamlinesSullivan.png) and circular major lines of a
           tensor field on a sphere-shaped tetrahedral mesh
           (TestHyperstreamlinesBall.png). On a mismatch the new image is
           left in TENSORSCOPE_TEMP.
  notch    principal stress trajectories (major and minor) of the notched
           plate (../shared/data/fields/notch_stress.vtk; skips without it):
           checks and pictures notch-major.png, notch-minor.png in
           TENSORSCOPE_PICTURES (default TENSORSCOPE_TEMP).

Needs an X server (run under xvfb-run)."""
import math
import os
import sys

import tensorscope
from ts_baseline import compare
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkLookupTable, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkFiltersModeling import vtkOutlineFilter
from vtkmodules.vtkFiltersCore import vtkDelaunay3D
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderWindow,
                                         vtkRenderer, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
import vtkmodules.vtkRenderingFreeType  # noqa: F401

TEMP = os.environ["TENSORSCOPE_TEMP"]
DATA = os.environ.get("TENSORSCOPE_DATA", "")
PICTURES = os.environ.get("TENSORSCOPE_PICTURES", TEMP)
SKIP = 125
SIZE = (640, 480)


def render(lines, domain, field, filename, azimuth=30.0, elevation=25.0, radius=0.0,
           shape="square", zoom=1.05, view_up=(0, 0, 1)):
    tubes = tensorscope.vtkHyperstreamlineTubes()
    tubes.SetInputData(lines)
    tubes.SetRadius(radius)
    if shape == "elliptical":
        tubes.SetTubeShapeToElliptical()
    tubes.Update()
    surface = tubes.GetOutput()
    values = surface.GetPointData().GetArray("Eigenvalues")
    lo, hi = values.GetRange(field) if values else (0.0, 1.0)
    if not hi > lo:
        hi = lo + 1.0
    lut = vtkLookupTable()
    lut.SetHueRange(0.667, 0.0)
    lut.SetTableRange(lo, hi)
    lut.SetVectorModeToComponent()
    lut.SetVectorComponent(field)
    lut.Build()
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(surface)
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray("Eigenvalues")
    mapper.SetLookupTable(lut)
    mapper.SetScalarRange(lo, hi)
    mapper.ScalarVisibilityOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetSpecular(0.3)
    actor.GetProperty().SetSpecularPower(20)
    outline = vtkOutlineFilter()
    outline.SetInputData(domain)
    outline_mapper = vtkPolyDataMapper()
    outline_mapper.SetInputConnection(outline.GetOutputPort())
    outline_actor = vtkActor()
    outline_actor.SetMapper(outline_mapper)
    outline_actor.GetProperty().SetColor(0.85, 0.85, 0.85)
    renderer = vtkRenderer()
    renderer.SetBackground(0.11, 0.13, 0.17)
    renderer.AddActor(actor)
    renderer.AddActor(outline_actor)
    bar = vtkScalarBarActor()
    bar.SetLookupTable(lut)
    bar.SetTitle(("major", "medium", "minor")[field] + " eigenvalue")
    bar.SetNumberOfLabels(4)
    bar.SetWidth(0.1)
    bar.SetHeight(0.5)
    bar.SetPosition(0.88, 0.25)
    renderer.AddViewProp(bar)
    b = domain.GetBounds()
    center = [0.5 * (b[2 * a] + b[2 * a + 1]) for a in range(3)]
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(center)
    if tuple(view_up) == (0, 0, 1):
        camera.SetPosition(center[0], center[1] - 1.0, center[2])
    else:
        camera.SetPosition(center[0], center[1], center[2] + 1.0)
    camera.SetViewUp(*view_up)
    camera.Azimuth(azimuth)
    camera.Elevation(elevation)
    renderer.ResetCamera(b)
    camera.Zoom(zoom)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(*SIZE)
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
    return surface






def ball(shells=6):
    """A ball of radius 1 filled with tetrahedra, tensor field with circular
    major eigenvector lines about z: T = v v^T + 0.1 e_z e_z^T, v = (-y, x, 0)."""
    points = vtkPoints()
    points.InsertNextPoint(0, 0, 0)
    for s in range(1, shells + 1):
        rings = 3 * s + 2
        for i in range(rings + 1):
            theta = math.pi * i / rings
            around = max(1, int(round(2 * rings * math.sin(theta))))
            for j in range(around):
                phi = 2 * math.pi * (j + 0.5 * (i % 2)) / around
                r = 1.0 if s == shells else (s + 0.2 * math.sin(7.0 * i + 3.0 * j + s)) / shells
                points.InsertNextPoint(r * math.sin(theta) * math.cos(phi),
                                       r * math.sin(theta) * math.sin(phi), r * math.cos(theta))
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    delaunay = vtkDelaunay3D()
    delaunay.SetInputData(cloud)
    delaunay.Update()
    grid = delaunay.GetOutput()
    t = vtkDoubleArray()
    t.SetName("T")
    t.SetNumberOfComponents(9)
    t.SetNumberOfTuples(grid.GetNumberOfPoints())
    for i in range(grid.GetNumberOfPoints()):
        x, y, z = grid.GetPoint(i)
        v = (-y, x, 0.0)
        c = [v[a] * v[b] for a in range(3) for b in range(3)]
        c[8] += 0.1
        t.SetTuple(i, c)
    grid.GetPointData().SetTensors(t)
    return grid


def images():
    failed = []
    # Sullivan vortex: evenly spaced major lines of the rate of strain.
    source = tensorscope.vtkSullivanVortexSource()
    source.SetDimensions(32, 32, 32)
    strain = tensorscope.vtkRateOfStrainTensor()
    strain.SetInputConnection(source.GetOutputPort())
    lines = tensorscope.vtkHyperstreamlines()
    lines.SetInputConnection(strain.GetOutputPort())
    lines.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
    lines.SetEigenvectorFieldToMinor()
    strain.Update()
    lines.SetSeparationDistance(0.1 * strain.GetOutput().GetLength())
    lines.Update()
    out = lines.GetOutput()
    print("Sullivan: %d minor lines, %d points" % (out.GetNumberOfCells(), out.GetNumberOfPoints()))
    if out.GetNumberOfCells() < 20:
        failed.append("Sullivan: only %d lines" % out.GetNumberOfCells())
    strain.Update()
    image = os.path.join(TEMP, "hyperstreamlines-sullivan.png")
    render(out, strain.GetOutput(), 2, image)
    compare(image, "TestHyperstreamlinesSullivan.png", failed)

    # Sphere-shaped tetrahedral mesh: circular major lines.
    grid = ball()
    lines = tensorscope.vtkHyperstreamlines()
    lines.SetInputData(grid)
    lines.SetSeparationDistance(0.15)
    lines.Update()
    out = lines.GetOutput()
    print("ball: %d major lines, %d points on %d tetrahedra" % (out.GetNumberOfCells(), out.GetNumberOfPoints(),
                                                                grid.GetNumberOfCells()))
    if out.GetNumberOfCells() < 10:
        failed.append("ball: only %d lines" % out.GetNumberOfCells())
    image = os.path.join(TEMP, "hyperstreamlines-ball.png")
    render(out, grid, 0, image, elevation=35.0)
    compare(image, "TestHyperstreamlinesBall.png", failed)
    if failed:
        sys.exit("\n".join(failed))


def notch():
    path = os.path.join(DATA, "fields", "notch_stress.vtk")
    if not os.path.exists(path):
        print("no %s; skipped" % path)
        sys.exit(SKIP)
    reader = vtkUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    os.makedirs(PICTURES, exist_ok=True)
    failed = []
    b = grid.GetBounds()
    for field, name in ((0, "major"), (2, "minor")):
        lines = tensorscope.vtkHyperstreamlines()
        lines.SetInputData(grid)
        lines.SetInputArrayToProcess(0, 0, 0, 0, "Nodal Stress")  # 6 components: XX YY ZZ XY YZ XZ
        lines.SetEigenvectorField(field)
        lines.SetSeparationDistance(0.01)
        lines.Update()
        out = lines.GetOutput()
        print("notch %s: %d lines, %d points" % (name, out.GetNumberOfCells(), out.GetNumberOfPoints()))
        if out.GetNumberOfCells() < 20:
            failed.append("notch %s: only %d lines" % (name, out.GetNumberOfCells()))
        ob = out.GetBounds()
        eps = 1e-6 * grid.GetLength()
        if not all(ob[2 * a] >= b[2 * a] - eps and ob[2 * a + 1] <= b[2 * a + 1] + eps for a in range(3)):
            failed.append("notch %s: lines leave the domain %s vs %s" % (name, ob, b))
        # Plane stress (the plate is 0.01 thick): mostly in-plane trajectories;
        # where both in-plane stresses are compressive the major is e_z.
        tangent = out.GetPointData().GetArray("Tangent")
        n = out.GetNumberOfPoints()
        inplane = sum(1 for i in range(n) if abs(tangent.GetComponent(i, 2)) < 0.1) / max(n, 1)
        print("notch %s: %.1f%% of the points with an in-plane tangent" % (name, 100 * inplane))
        if inplane < 0.5:
            failed.append("notch %s: only %.1f%% in-plane tangents" % (name, 100 * inplane))
        image = os.path.join(PICTURES, "notch-%s.png" % name)
        render(out, grid, field, image, azimuth=0.0, elevation=0.0, radius=0.0015,
               zoom=1.25, view_up=(0, 1, 0))
        print("wrote %s" % image)
    if failed:
        sys.exit("\n".join(failed))


if __name__ == "__main__":
    {"images": images, "notch": notch}[sys.argv[1]]()
