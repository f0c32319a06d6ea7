"""N-RoSy fields on planes and surfaces (issue #7), from Python.

  pipeline  designed planar fields (eq. 3.14): one singularity of index L/N
            per element, N + 1 separatrices of a first-order negative
            element; Poincare-Hopf on the procedural closed meshes (N = 1..6);
            Platonic natural fields; bad input (N <= 0, missing array,
            non-triangle cells) fails with a message.
  image     a 4-RoSy on a sphere (projected rotation plus a tilt) with its
            singularities, separatrices and glyphs against
            Testing/Data/Baseline/TestNRoSySphere.png (the new image is left
            in TENSORSCOPE_TEMP on a mismatch). Needs an X server.
  cli       `tensorscope rosy` on the cube's natural field and a designed
            plane: counts printed, files written, bad options refused.
"""
import math
import os
import shutil
import sys

import tensorscope
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

SKIP = 125
failures = []


def check(cond, message):
    if not cond:
        failures.append(message)
        print("FAIL:", message)


def field_int(data, name):
    a = data.GetFieldData().GetArray(name)
    return int(a.GetTuple1(0)) if a else None


def mesh(kind, resolution=3):
    src = tensorscope.vtkNRoSyMeshSource()
    src.SetMeshType(tensorscope.vtkNRoSyMeshSource.GetMeshTypeFromName(kind))
    src.SetResolution(resolution)
    src.Update()
    return src.GetOutput()


def add_vectors(poly, f, name="V"):
    a = vtkDoubleArray()
    a.SetName(name)
    a.SetNumberOfComponents(3)
    for i in range(poly.GetNumberOfPoints()):
        a.InsertNextTuple3(*f(poly.GetPoint(i)))
    poly.GetPointData().AddArray(a)


def project(poly, n, array="V"):
    p = tensorscope.vtkNRoSyBasisField()
    p.SetInputData(poly)
    p.SetModeToProject()
    p.SetOrder(n)
    p.SetInputArrayToProcess(0, 0, 0, 0, array)
    p.Update()
    return p.GetOutput()


def singularities(field, order=0):
    s = tensorscope.vtkNRoSySingularities()
    s.SetInputData(field)
    s.SetOrder(order)
    s.Update()
    return s.GetOutput()


def pipeline():
    plane = mesh("plane", 32)
    for n in range(1, 7):
        for L in (-1, 1, 2):
            design = tensorscope.vtkNRoSyBasisField()
            design.SetInputData(plane)
            design.SetOrder(n)
            design.AddElement(0.13, -0.21, L, 0.4, 0.5)
            design.Update()
            s = singularities(design.GetOutput())
            total = field_int(s, "IndexNumeratorSum")
            check(total == L, "plane N=%d L=%d: index numerators sum to %s" % (n, L, total))
            for i in range(s.GetNumberOfPoints()):
                x, y, _ = s.GetPoint(i)
                check(math.hypot(x - 0.13, y + 0.21) < 0.2, "plane N=%d L=%d: singularity far from the element" % (n, L))
            if L == -1:
                check(s.GetNumberOfPoints() == 1, "N=%d: one first-order singularity" % n)
                idx = s.GetPointData().GetArray("Index").GetTuple1(0)
                check(abs(idx + 1.0 / n) < 1e-15, "N=%d: index %g != -1/N" % (n, idx))
                sep = tensorscope.vtkNRoSySeparatrices()
                sep.SetInputData(design.GetOutput())
                sep.Update()
                lines = sep.GetOutput()
                want = 2 * (n + 1) if n % 2 else n + 1
                check(lines.GetNumberOfLines() == want,
                      "N=%d: %d separatrices, expected %d" % (n, lines.GetNumberOfLines(), want))
    # Image data input (design mode): the field as a point array of the image.
    from vtkmodules.vtkCommonDataModel import vtkImageData
    img = vtkImageData()
    img.SetDimensions(21, 21, 1)
    img.SetOrigin(-1, -1, 0)
    img.SetSpacing(0.1, 0.1, 1)
    design = tensorscope.vtkNRoSyBasisField()
    design.SetInputData(img)
    design.SetOrder(2)
    design.AddElement(0, 0, 0, 0.5, 0)  # regular element: direction 0.5 rad
    design.Update()
    out = design.GetOutput()
    check(out.IsA("vtkImageData"), "image in, %s out" % out.GetClassName())
    arr = out.GetPointData().GetArray("RoSyField")
    check(arr is not None and arr.GetNumberOfTuples() == 441, "image: no RoSyField")
    if arr is not None:
        x, y, z = arr.GetTuple3(100)
        check(abs(math.atan2(y, x) - 0.5) < 1e-12 and abs(math.hypot(x, y) - 1) < 1e-12 and z == 0,
              "image: regular element direction %g" % math.atan2(y, x))
    for kind, chi in (("sphere", 2), ("torus", 0), ("genus2", -2), ("two-cubes", 2)):
        m = mesh(kind)
        add_vectors(m, lambda p: (math.sin(3 * p[1]) + p[2], math.cos(2 * p[2]) - p[0], math.sin(2.5 * p[0] + 1)))
        for n in range(1, 7):
            s = singularities(project(m, n))
            check(field_int(s, "IndexNumeratorSum") == n * chi,
                  "%s N=%d: sum %s != N chi = %d" % (kind, n, field_int(s, "IndexNumeratorSum"), n * chi))
            check(field_int(s, "EulerCharacteristic") == chi, "%s: Euler characteristic" % kind)
    for kind, corners in (("tetrahedron", 4), ("cube", 8), ("octahedron", 6), ("icosahedron", 12), ("dodecahedron", 20)):
        m = mesh(kind, 2)
        s = singularities(m)
        n = field_int(m, "RoSyOrder")
        check(s.GetNumberOfPoints() == corners, "%s: %d singularities, expected %d" % (kind, s.GetNumberOfPoints(), corners))
        for i in range(s.GetNumberOfPoints()):
            check(abs(s.GetPointData().GetArray("Index").GetTuple1(i) - 1.0 / n) < 1e-15, "%s: index != 1/N" % kind)
    # Bad input.
    sphere = mesh("sphere", 1)
    add_vectors(sphere, lambda p: (1, 0, 0))
    for order, array, what in ((-1, "V", "at least 1"), (0, "V", "RoSyOrder"), (3, "Nope", "Nope")):
        f = tensorscope.vtkNRoSySingularities()
        f.SetInputData(sphere)
        f.SetOrder(order)
        f.SetInputArrayToProcess(0, 0, 0, 0, array)
        f.GlobalWarningDisplayOff()
        check(f.GetExecutive().Update() == 0, "bad input (%s) did not fail" % what)
        check(f.GetOutput().GetNumberOfPoints() == 0, "bad input (%s): partial output" % what)
    quad = vtkPolyData()
    pts = vtkPoints()
    for p in ((0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)):
        pts.InsertNextPoint(p)
    quad.SetPoints(pts)
    cells = vtkCellArray()
    cells.InsertNextCell(4)
    for i in range(4):
        cells.InsertCellPoint(i)
    quad.SetPolys(cells)
    add_vectors(quad, lambda p: (1, 0, 0))
    f = tensorscope.vtkNRoSySingularities()
    f.SetInputData(quad)
    f.SetOrder(4)
    f.GlobalWarningDisplayOff()
    check(f.GetExecutive().Update() == 0, "quad input did not fail")


def sphere_scene():
    """The 4-RoSy of the picture: a rotation about z plus a tilt, on a sphere."""
    m = mesh("sphere", 3)
    add_vectors(m, lambda p: (-p[1] + 0.5 * p[2], p[0], 0.3 * p[0] - 0.5 * p[0] * p[2]))
    return project(m, 4)


def image():
    from vtkmodules.vtkFiltersSources import vtkSphereSource
    from vtkmodules.vtkFiltersCore import vtkGlyph3D, vtkTubeFilter
    from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
    from vtkmodules.vtkImagingCore import vtkImageDifference
    from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderWindow,
                                             vtkRenderer, vtkWindowToImageFilter)
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
    temp = os.environ["TENSORSCOPE_TEMP"]
    baselines = os.environ["TENSORSCOPE_BASELINE"]
    field = sphere_scene()
    s = singularities(field)
    check(field_int(s, "IndexNumeratorSum") == 8, "picture field: sum %s != 8" % field_int(s, "IndexNumeratorSum"))
    sep = tensorscope.vtkNRoSySeparatrices()
    sep.SetInputData(field)
    sep.SetMaximumLength(0.6)
    sep.Update()
    glyphs = tensorscope.vtkNRoSyGlyphs()
    glyphs.SetInputData(field)
    glyphs.SetScale(0.45)
    glyphs.ArrowsOff()
    glyphs.Update()
    renderer = vtkRenderer()
    renderer.SetBackground(1, 1, 1)

    def add(poly, color, width=1.0, port=None):
        mapper = vtkPolyDataMapper()
        if port is not None:
            mapper.SetInputConnection(port)
        else:
            mapper.SetInputData(poly)
        mapper.ScalarVisibilityOff()
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(*color)
        actor.GetProperty().SetLineWidth(width)
        renderer.AddActor(actor)
        return actor

    surface = add(field, (0.85, 0.85, 0.8))
    surface.GetProperty().SetAmbient(0.3)
    add(glyphs.GetOutput(), (0.25, 0.25, 0.3))
    tubes = vtkTubeFilter()
    tubes.SetInputData(sep.GetOutput())
    tubes.SetRadius(0.008)
    tubes.SetNumberOfSides(8)
    add(None, (0.1, 0.55, 0.2), port=tubes.GetOutputPort())
    ball = vtkSphereSource()
    ball.SetRadius(0.035)
    for sign, color in ((1, (0.85, 0.1, 0.1)), (-1, (0.1, 0.2, 0.85))):
        pts = vtkPoints()
        for i in range(s.GetNumberOfPoints()):
            if s.GetPointData().GetArray("Sign").GetTuple1(i) == sign:
                pts.InsertNextPoint(s.GetPoint(i))
        poly = vtkPolyData()
        poly.SetPoints(pts)
        g = vtkGlyph3D()
        g.SetInputData(poly)
        g.SetSourceConnection(ball.GetOutputPort())
        add(None, color, port=g.GetOutputPort())
    camera = renderer.GetActiveCamera()
    camera.SetPosition(1.0, -1.6, 3.4)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetViewUp(0, 0, 1)
    renderer.ResetCamera()
    camera.Zoom(1.3)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(480, 480)
    window.AddRenderer(renderer)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    out = os.path.join(temp, "TestNRoSySphere.png")
    w = vtkPNGWriter()
    w.SetFileName(out)
    w.SetInputConnection(grab.GetOutputPort())
    w.Write()
    window.Finalize()
    baseline = os.path.join(baselines, "TestNRoSySphere.png")
    if not os.path.exists(baseline):
        check(False, "no baseline %s; candidate %s" % (baseline, out))
        return

    def read(path):
        r = vtkPNGReader()
        r.SetFileName(path)
        r.Update()
        return r.GetOutput()

    diff = vtkImageDifference()
    diff.SetInputData(read(out))
    diff.SetImageData(read(baseline))
    diff.Update()
    error = diff.GetThresholdedError()
    print("TestNRoSySphere.png: thresholded image difference %g" % error)
    if error > 10.0:
        kept = os.path.join(temp, "TestNRoSySphere-failed.png")
        shutil.copy(out, kept)
        check(False, "image differs from its baseline by %g; see %s" % (error, kept))


def cli():
    """`tensorscope rosy`: the cube's natural field and a designed plane."""
    import subprocess
    exe = os.environ.get("TENSORSCOPE_CLI")
    if not exe:
        sys.exit(SKIP)
    out_dir = os.path.join(os.environ["TENSORSCOPE_TEMP"], "rosy-cli")
    os.makedirs(out_dir, exist_ok=True)
    r = subprocess.run([exe, "rosy", "--mesh", "cube", "--resolution", "2", "--field", "natural",
                        "--output-dir", out_dir], capture_output=True, text=True)
    print(r.stdout, r.stderr)
    check(r.returncode == 0, "cube: exit code %d" % r.returncode)
    check("singularities: 8, index sum 8/4" in r.stdout, "cube: wrong singularities line")
    for f in ("field.vtp", "singularities.vtp", "separatrices.vtp"):
        check(os.path.exists(os.path.join(out_dir, f)), "cube: %s not written" % f)
    r = subprocess.run([exe, "rosy", "--mesh", "plane", "--resolution", "24", "--field", "design", "--order", "3",
                        "--element", "0.1,-0.2,-1,0.3,0.5", "--streamlines", "--output-dir", out_dir],
                       capture_output=True, text=True)
    print(r.stdout, r.stderr)
    check(r.returncode == 0, "plane: exit code %d" % r.returncode)
    check("singularities: 1, index sum -1/3" in r.stdout and "separatrices: 8" in r.stdout,
          "plane: wrong singularity / separatrix lines")
    r = subprocess.run([exe, "rosy", "--order", "0"], capture_output=True, text=True)
    check(r.returncode == 2 and "--order must be" in r.stderr, "--order 0 not refused")


if __name__ == "__main__":
    mode = sys.argv[1] if len(sys.argv) > 1 else "pipeline"
    {"pipeline": pipeline, "image": image, "cli": cli}[mode]()
    if failures:
        print("%d failure(s)" % len(failures))
        sys.exit(1)
    print("OK")
