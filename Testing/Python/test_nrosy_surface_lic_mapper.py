"""vtkNRoSySurfaceLICMapper (issue #9, thesis 4.1.3, 4.2): N-RoSy LIC painted
on surfaces on the GPU, from Python.

  sphere   a 3-RoSy on a sphere (vtkNRoSyMeshSource) against
           TestNRoSySurfaceLICMapperSphere3.png
  torus    a 6-RoSy on a torus with its singularities (positive yellow,
           negative cyan) and separatrices (red) from
           vtkNRoSySurfaceLICOverlays (Fig. 4.9), against
           TestNRoSySurfaceLICMapperTorus6.png; also the naive mode's picture
           (TestNRoSySurfaceLICMapperTorus6Naive.png)
  bunny    a 4-RoSy on the shared bunny (TENSORSCOPE_DATA/meshes/bunny.off;
           skips without it) against TestNRoSySurfaceLICMapperBunny4.png
  planar   a planar 4-RoSy seen head-on (parallel projection, no lighting)
           against vtkNRoSyLIC2D's CPU image of the same field: mean near
           0.5, contrast-corrected standard deviation within 15% of the
           CPU's, blending lowers it by about 1/sqrt(M) before correction,
           and the orientation of the streaks (directional variogram) follows the
           field within a few degrees (both images); the naive mode too
  bad      no array, wrong components, N <= 0, non-triangle cells, zero
           field, NaN: an error each, nothing painted, no crash

On a mismatch the new image is left in TENSORSCOPE_TEMP. Needs an X server
(run under xvfb-run)."""
import math
import os
import sys

import numpy as np

import tensorscope
from ts_baseline import compare
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkRenderWindow, vtkRenderer,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

TEMP = os.environ["TENSORSCOPE_TEMP"]
DATA = os.environ.get("TENSORSCOPE_DATA", "")
SKIP = 125


def with_member(mesh, vectors, name="member"):
    a = numpy_to_vtk(np.ascontiguousarray(vectors, dtype=np.float64), deep=True)
    a.SetName(name)
    mesh.GetPointData().AddArray(a)
    return mesh


def mesh_source(kind, resolution):
    s = tensorscope.vtkNRoSyMeshSource()
    s.SetMeshType(kind)
    s.SetResolution(resolution)
    s.Update()
    out = vtkPolyData()
    out.DeepCopy(s.GetOutput())
    return out


def points_normals(mesh):
    f = vtkPolyDataNormals()
    f.SetInputData(mesh)
    f.SplittingOff()
    f.ConsistencyOff()
    f.Update()
    p = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    n = vtk_to_numpy(f.GetOutput().GetPointData().GetNormals()).astype(float)
    return p, n


def tangent_part(mesh, direction):
    p, n = points_normals(mesh)
    d = np.tile(np.asarray(direction, dtype=float), (len(p), 1))
    return d - (d * n).sum(1)[:, None] * n


def sphere():
    mesh = mesh_source(tensorscope.vtkNRoSyMeshSource.SPHERE, 4)
    p = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    return with_member(mesh, np.cross(p, [0.3, 0.2, 1.0]))


def torus():
    """A 6-RoSy on the torus (radii 1, 0.4) with two singularities of index
    +1/6 and two of -1/6: the member turns by the sum of +-arg(z - z_i) / 6
    in the (along the ring, around the tube) frame, z = u + 0.4 i v."""
    mesh = mesh_source(tensorscope.vtkNRoSyMeshSource.TORUS, 24)
    p = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    u = np.arctan2(p[:, 1], p[:, 0])
    rho = np.hypot(p[:, 0], p[:, 1])
    v = np.arctan2(p[:, 2], rho - 1.0)
    along = np.stack([-np.sin(u), np.cos(u), 0 * u], 1)
    radial = np.stack([np.cos(u) * np.cos(v), np.sin(u) * np.cos(v), np.sin(v)], 1)
    around = np.cross(radial, along)
    z = u + 0.4j * v
    theta = np.zeros_like(u)
    for (uc, vc, sign) in ((0.9, 0.5, 1), (1.5, -0.4, -1), (-1.6, 0.9, 1), (-0.9, -0.3, -1)):
        theta += sign * np.angle(z - (uc + 0.4j * vc)) / 6.0
    return with_member(mesh, np.cos(theta)[:, None] * along + np.sin(theta)[:, None] * around)


def read_off(path):
    with open(path) as f:
        words = [w for line in f for w in line.split("#")[0].split()]
    nv, nf = int(words[1]), int(words[2])
    xyz = np.array(words[4:4 + 3 * nv], dtype=float).reshape(nv, 3)
    from vtkmodules.vtkCommonCore import vtkPoints
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(xyz), deep=True))
    cells = vtkCellArray()
    i = 4 + 3 * nv
    for _ in range(nf):
        k = int(words[i])
        cells.InsertNextCell(k, [int(w) for w in words[i + 1:i + 1 + k]])
        i += 1 + k
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(cells)
    return mesh


def bunny():
    path = os.path.join(DATA, "meshes", "bunny.off")
    if not os.path.exists(path):
        print("no %s: skipped" % path)
        sys.exit(SKIP)
    mesh = read_off(path)
    return with_member(mesh, tangent_part(mesh, [1.0, 0.35, 0.2]))


class Scene:
    """An off-screen window with one renderer."""

    def __init__(self, size=(400, 400), background=(0.1, 0.1, 0.12)):
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetSize(*size)
        self.renderer = vtkRenderer()
        self.renderer.SetBackground(*background)
        self.window.AddRenderer(self.renderer)

    def lic_actor(self, mesh, n, array="member", **settings):
        mapper = tensorscope.vtkNRoSySurfaceLICMapper()
        mapper.SetInputData(mesh)
        mapper.SetInputArrayToProcess(0, 0, 0, 0, array)
        mapper.SetOrder(n)
        for key, value in settings.items():
            getattr(mapper, "Set" + key)(value)
        actor = vtkActor()
        actor.SetMapper(mapper)
        self.renderer.AddActor(actor)
        return mapper, actor

    def grab(self):
        self.window.Render()
        w2i = vtkWindowToImageFilter()
        w2i.SetInput(self.window)
        w2i.ReadFrontBufferOff()
        w2i.Update()
        img = w2i.GetOutput()
        d = img.GetDimensions()
        rgb = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(d[1], d[0], -1)[..., :3]
        return img, rgb.astype(float) / 255.0

    def png(self, path):
        img, _ = self.grab()
        writer = vtkPNGWriter()
        writer.SetFileName(path)
        writer.SetInputData(img)
        writer.Write()

    def close(self):
        self.window.Finalize()






def check(cond, message, failed):
    print(("ok   " if cond else "FAIL ") + message)
    if not cond:
        failed.append(message)


def surface_stats(rgb, background):
    """Gray values of the surface pixels (those differing from the background)."""
    mask = np.abs(rgb - np.asarray(background)[None, None, :]).sum(2) > 0.03
    return rgb[..., 0][mask], mask


def picture(name, mesh, n, camera, failed, overlays=False, naive=False, background=(0.1, 0.1, 0.12)):
    scene = Scene(background=background)
    mapper, actor = scene.lic_actor(mesh, n, NaiveLIC=naive)
    actor.GetProperty().SetColor(1.0, 1.0, 1.0)
    if overlays:
        o = tensorscope.vtkNRoSySurfaceLICOverlays()
        o.SetInputData(mesh)
        o.SetInputArrayName("member")
        o.SetOrder(n)
        o.SetSeparatrixMaximumLength(0.6)
        check(o.Update(), "%s: overlays computed" % name, failed)
        print("%s: %d positive, %d negative singularities, %d separatrices" % (
            name, o.GetNumberOfPositiveSingularities(), o.GetNumberOfNegativeSingularities(),
            o.GetNumberOfSeparatrices()))
        check(o.GetNumberOfPositiveSingularities() == 2 and o.GetNumberOfNegativeSingularities() == 2,
              "%s: two positive and two negative singularities (index +-1/6)" % name, failed)
        check(o.GetNumberOfSeparatrices() > 0, "%s: separatrices traced" % name, failed)
        o.AddToRenderer(scene.renderer)
    scene.renderer.ResetCamera()
    if camera:
        camera(scene.renderer.GetActiveCamera())
    scene.renderer.ResetCameraClippingRange()
    out = os.path.join(TEMP, name)
    scene.png(out)
    check(mapper.GetLastRenderPainted(), "%s: painted" % name, failed)
    m = n // 2 if n % 2 == 0 else n
    check(mapper.GetNumberOfMemberFields() == m, "%s: M = %d member fields" % (name, m), failed)
    check(mapper.GetNumberOfLICPasses() == (1 if naive else 2 * m),
          "%s: %d LIC passes" % (name, 1 if naive else 2 * m), failed)
    _, rgb = scene.grab()
    gray, mask = surface_stats(rgb, background)
    # The LIC texture: a spread of gray values on the surface, not a flat shade.
    check(mask.mean() > 0.15 and gray.std() > 0.08,
          "%s: LIC texture on the surface (coverage %.2f, std %.3f)" % (name, mask.mean(), gray.std()), failed)
    scene.close()
    compare(out, name, failed)


def tilt(camera):
    camera.Elevation(35)
    camera.OrthogonalizeViewUp()
    camera.Zoom(1.3)


# ---------------------------------------------------------------------------
# Planar comparison with the CPU core
def planar_field(n):
    mesh = mesh_source(tensorscope.vtkNRoSyMeshSource.PLANE, 64)
    p = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    theta = 0.5 * p[:, 0] + 0.35 * p[:, 1] + 0.2
    return with_member(mesh, np.stack([np.cos(theta), np.sin(theta), 0 * theta], 1)), theta


def bilinear(img, x, y):
    h, w = img.shape
    x = np.clip(x, 0, w - 1.001); y = np.clip(y, 0, h - 1.001)
    i = np.floor(x).astype(int); j = np.floor(y).astype(int); fx = x - i; fy = y - j
    return (img[j, i] * (1 - fx) * (1 - fy) + img[j, i + 1] * fx * (1 - fy) + img[j + 1, i] * (1 - fx) * fy + img[j + 1, i + 1] * fx * fy)

def orientation_error(img, n, interior, block=64, r=3.0):
    """Mean and max |theta_est - theta| (degrees, modulo the symmetry of the
    streaks: 2 pi / f with f = N for even N, 2N for odd N) over blocks.
    theta_est: the direction alpha minimizing the directional variogram
    E(alpha) = mean (I(p + r u_alpha) - I(p))^2 summed over the f/2 streak
    directions alpha + k 2 pi / f (the image varies least along its
    streaks). The structure tensor (a quadratic form) only sees the 2-fold
    part of the orientation and cannot resolve N > 2 streak families."""
    f = n if n % 2 == 0 else 2 * n
    period = 2 * math.pi / f
    size = img.shape[0]
    alphas = np.radians(np.arange(0.0, 180.0, 1.0))
    errors = []
    for y0 in range(interior, size - interior - block + 1, block):
        for x0 in range(interior, size - interior - block + 1, block):
            ys, xs = np.mgrid[y0:y0 + block, x0:x0 + block].astype(float)
            base = img[y0:y0 + block, x0:x0 + block]
            E = np.array([np.mean((bilinear(img, xs + r * math.cos(a), ys + r * math.sin(a)) - base) ** 2) for a in alphas])
            # streaks at theta + k period (mod pi): sum the variogram over them
            S = np.array([sum(np.interp((a + k * period) % math.pi, alphas, E, period=math.pi) for k in range(f // 2)) for a in alphas])
            est = alphas[np.argmin(S)]
            xc = -1.0 + 2.0 * (x0 + block / 2 - 0.5) / (size - 1)
            yc = -1.0 + 2.0 * (y0 + block / 2 - 0.5) / (size - 1)
            truth = 0.5 * xc + 0.35 * yc + 0.2
            d = (est - truth) % period
            errors.append(math.degrees(min(d, period - d)))
    return float(np.mean(errors)), float(np.max(errors))

def cpu_lic(mesh, n, size, naive=False, correction=True):
    f = tensorscope.vtkNRoSyLIC2D()
    f.SetInputData(mesh)
    f.SetInputArrayToProcess(0, 0, 0, 0, "member")
    f.SetOrder(n)
    f.SetResolution(size)
    f.SetKernelLength(20.0)
    f.SetStepSize(0.5)
    f.SetNaive(naive)
    f.SetContrastCorrection(correction)
    f.Update()
    out = f.GetOutput()
    d = out.GetDimensions()
    return vtk_to_numpy(out.GetPointData().GetArray("LIC")).reshape(d[1], d[0]).astype(float)


def gpu_lic(mesh, n, size, naive=False, correction=True):
    scene = Scene(size=(size, size), background=(0, 0, 0))
    mapper, actor = scene.lic_actor(mesh, n, Lighting=False, NaiveLIC=naive, ContrastCorrection=correction,
                                    KernelLength=20.0, StepSize=0.5)
    cam = scene.renderer.GetActiveCamera()
    cam.ParallelProjectionOn()
    cam.SetPosition(0, 0, 5)
    cam.SetFocalPoint(0, 0, 0)
    cam.SetViewUp(0, 1, 0)
    cam.SetParallelScale(1.0)
    scene.renderer.ResetCameraClippingRange()
    _, rgb = scene.grab()
    painted = mapper.GetLastRenderPainted()
    scene.close()
    return rgb[..., 0], painted


def planar(failed):
    size, interior = 512, 32
    inner = (slice(interior, size - interior), slice(interior, size - interior))
    for n in (2, 3, 4):
        m = n // 2 if n % 2 == 0 else n
        mesh, _ = planar_field(n)
        cpu = cpu_lic(mesh, n, size)
        gpu, painted = gpu_lic(mesh, n, size)
        check(painted, "planar N=%d: painted" % n, failed)
        gi, ci = gpu[inner], cpu[inner]
        print("planar N=%d: mean GPU %.3f CPU %.3f, std GPU %.4f CPU %.4f" % (n, gi.mean(), ci.mean(), gi.std(), ci.std()))
        check(abs(gi.mean() - 0.5) < 0.04, "planar N=%d: GPU mean %.3f near 0.5" % (n, gi.mean()), failed)
        check(abs(gi.std() / ci.std() - 1.0) < 0.15,
              "planar N=%d: GPU contrast-corrected std %.4f within 15%% of the CPU's %.4f" % (n, gi.std(), ci.std()),
              failed)
        ge, gmax = orientation_error(gpu, n, interior)
        ce, cmax = orientation_error(cpu, n, interior)
        print("planar N=%d: orientation error GPU mean %.2f max %.2f deg, CPU mean %.2f max %.2f deg" % (
            n, ge, gmax, ce, cmax))
        check(ge < 5.0 and gmax < 15.0, "planar N=%d: GPU streaks follow the field (mean %.2f, max %.2f deg)" % (
            n, ge, gmax), failed)
        if m > 1:
            raw, _ = gpu_lic(mesh, n, size, correction=False)
            ratio = raw[inner].std() / gi.std()
            expected = 1.0 / (1.4 * math.sqrt(m))
            print("planar N=%d: std before / after correction %.3f (1/(1.4 sqrt M) = %.3f)" % (n, ratio, expected))
            check(abs(ratio / expected - 1.0) < 0.2,
                  "planar N=%d: blending lowers std by about 1/sqrt(M), the correction restores it" % n, failed)
    # The naive mode on the GPU against the CPU's naive LIC.
    n = 4
    mesh, _ = planar_field(n)
    cpu = cpu_lic(mesh, n, size, naive=True)
    gpu, painted = gpu_lic(mesh, n, size, naive=True)
    check(painted, "planar naive: painted", failed)
    gi, ci = gpu[inner], cpu[inner]
    ge, gmax = orientation_error(gpu, n, interior)
    print("planar naive N=4: mean GPU %.3f CPU %.3f, std GPU %.4f CPU %.4f, orientation error mean %.2f max %.2f" % (
        gi.mean(), ci.mean(), gi.std(), ci.std(), ge, gmax))
    check(abs(gi.mean() - 0.5) < 0.04 and abs(gi.std() / ci.std() - 1.0) < 0.15,
          "planar naive N=4: GPU statistics match the CPU's naive LIC", failed)
    check(ge < 5.0, "planar naive N=4: streaks follow the field", failed)


# ---------------------------------------------------------------------------
def bad(failed):
    # One window for all cases (one X connection: opening a dozen in quick
    # succession failed now and then on a loaded machine), a new actor each.
    scene = Scene(size=(64, 64))

    def render(mesh, n=4, array="member", **settings):
        mapper, actor = scene.lic_actor(mesh, n, array=array, **settings)
        errors = []
        mapper.AddObserver("ErrorEvent", lambda obj, ev: errors.append(ev))
        scene.grab()
        painted = mapper.GetLastRenderPainted()
        scene.renderer.RemoveActor(actor)
        return painted, len(errors)

    def case(label, *args, **kw):
        painted, errors = render(*args, **kw)
        check(not painted and errors >= 1, "bad input, %s: error (%d), nothing painted" % (label, errors), failed)

    good = sphere()
    painted, errors = render(good, n=3)
    check(painted and errors == 0, "good input paints without errors", failed)
    case("no array", sphere(), array="nothing")
    two = mesh_source(tensorscope.vtkNRoSyMeshSource.SPHERE, 2)
    a = vtkFloatArray()
    a.SetName("member")
    a.SetNumberOfComponents(2)
    a.SetNumberOfTuples(two.GetNumberOfPoints())
    a.Fill(1.0)
    two.GetPointData().AddArray(a)
    case("2 components", two)
    case("N = 0 without RoSyOrder", sphere(), n=0)
    case("N < 0", sphere(), n=-3)
    lines = sphere()
    cells = vtkCellArray()
    cells.InsertNextCell(2, (0, 1))
    lines.SetLines(cells)
    case("a line cell", lines)
    quad = sphere()
    polys = vtkCellArray()
    polys.DeepCopy(quad.GetPolys())
    polys.InsertNextCell(4, (0, 1, 2, 3))
    quad.SetPolys(polys)
    case("a quad", quad)
    zero = mesh_source(tensorscope.vtkNRoSyMeshSource.SPHERE, 3)
    case("zero field", with_member(zero, np.zeros((zero.GetNumberOfPoints(), 3))))
    normal = mesh_source(tensorscope.vtkNRoSyMeshSource.SPHERE, 3)
    _, nrm = points_normals(normal)  # the normals the mapper computes (same settings)
    case("field normal to the surface", with_member(normal, 2.0 * nrm))
    # Normal up to single-precision rounding (normals computed elsewhere, or
    # summed in another order, differ from the mapper's by ~1e-7).
    wobble = np.random.default_rng(7).uniform(-3e-7, 3e-7, nrm.shape)
    case("field normal to the surface up to rounding", with_member(normal, 2.0 * nrm + wobble))
    nan = sphere()
    v = vtk_to_numpy(nan.GetPointData().GetArray("member"))
    v[5] = np.nan
    nan.GetPointData().GetArray("member").Modified()
    case("NaN", nan)
    painted, errors = render(vtkPolyData())
    check(not painted, "empty polydata: nothing painted, no crash (%d errors)" % errors, failed)
    scene.close()


def main():
    mode = sys.argv[1] if len(sys.argv) > 1 else "sphere"
    failed = []
    if mode == "sphere":
        picture("TestNRoSySurfaceLICMapperSphere3.png", sphere(), 3, lambda c: c.Zoom(1.5), failed)
    elif mode == "torus":
        picture("TestNRoSySurfaceLICMapperTorus6.png", torus(), 6, tilt, failed, overlays=True)
        picture("TestNRoSySurfaceLICMapperTorus6Naive.png", torus(), 6, tilt, failed, naive=True)
    elif mode == "bunny":
        def front(camera):
            camera.Zoom(1.4)
        picture("TestNRoSySurfaceLICMapperBunny4.png", bunny(), 4, front, failed)
    elif mode == "planar":
        planar(failed)
    elif mode == "bad":
        bad(failed)
    else:
        print("unknown mode %s" % mode)
        return 2
    if failed:
        print("FAILED:\n  " + "\n  ".join(failed))
        return 1
    print("passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
