"""N-RoSy LIC on surfaces (thesis 4.1.3) from pvbatch:
tensorscope.nrosy_surface_lic, one GPU Surface LIC render per member field.

  - a 3-RoSy on a sphere and a 6-RoSy on a torus (Fig. 4.9) against the
    baselines TestNRoSySurfaceLICSphere3.png / TestNRoSySurfaceLICTorus6.png
    (new images kept in TENSORSCOPE_TEMP on a mismatch);
  - blending M member images lowers the standard deviation on the surface,
    the contrast correction brings it back up; the weight of I spans [0, 1];
  - I and I' differ only near their breaking lines: where the weight of I is
    near 1 the final image follows I, where it is near 0 it follows I';
  - bad input: N <= 0, a missing array, a zero field raise ValueError.
With the argument "bunny": a 4-RoSy on the bunny of TENSORSCOPE_DATA
(meshes/bunny.off; the tangent part of a fixed direction) against
TestNRoSySurfaceLICBunny4.png; exit code 125 (skip) without the data.
"""
import os
import sys

import numpy as np
from paraview.simple import *
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOImage import vtkPNGReader

import tspv
from tensorscope.nrosy_surface_lic import nrosy_surface_lic

T = tspv.Checker("ParaView.NRoSySurfaceLIC")
TEMP = tspv.require_env("TENSORSCOPE_TEMP")
BASELINES = tspv.require_env("TENSORSCOPE_BASELINE")


def with_member(mesh, vectors):
    a = numpy_to_vtk(np.ascontiguousarray(vectors), deep=True)
    a.SetName("member")
    mesh.GetPointData().AddArray(a)
    return mesh


def sphere():
    s = vtkSphereSource()
    s.SetThetaResolution(96)
    s.SetPhiResolution(64)
    s.Update()
    mesh = s.GetOutput()
    p = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    return with_member(mesh, np.cross(p, [0.3, 0.2, 1.0]))


def torus(nu=120, nv=48, R=1.0, r=0.4):
    """A closed torus about z without seam duplicates (periodic indices)."""
    u, v = np.meshgrid(2 * np.pi * np.arange(nu) / nu, 2 * np.pi * np.arange(nv) / nv, indexing="ij")
    xyz = np.stack([(R + r * np.cos(v)) * np.cos(u), (R + r * np.cos(v)) * np.sin(u), r * np.sin(v)], -1)
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(xyz.reshape(-1, 3)), deep=True))
    cells = vtkCellArray()
    idx = lambda i, j: (i % nu) * nv + (j % nv)
    for i in range(nu):
        for j in range(nv):
            cells.InsertNextCell(3, (idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)))
            cells.InsertNextCell(3, (idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)))
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(cells)
    p = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    phi = np.arctan2(p[:, 1], p[:, 0])
    along = np.stack([-np.sin(phi), np.cos(phi), np.zeros_like(phi)], axis=1)
    centre = np.stack([np.cos(phi), np.sin(phi), np.zeros_like(phi)], axis=1)
    radial = p - centre
    radial /= np.linalg.norm(radial, axis=1)[:, None]
    around = np.cross(radial, along)
    twist = 2.0 * phi  # the member turns twice along the ring
    return with_member(mesh, np.cos(twist)[:, None] * along + np.sin(twist)[:, None] * around)


def read_off(path):
    """Triangles of an OFF file."""
    with open(path) as f:
        words = [w for line in f for w in line.split("#")[0].split()]
    if words[0] != "OFF":
        raise ValueError("%s is not an OFF file" % path)
    nv, nf = int(words[1]), int(words[2])
    xyz = np.array(words[4:4 + 3 * nv], dtype=float).reshape(nv, 3)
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
    path = os.path.join(os.environ.get("TENSORSCOPE_DATA", ""), "meshes", "bunny.off")
    if not os.path.exists(path):
        print("no %s: skipped" % path)
        sys.exit(tspv.SKIP)
    mesh = read_off(path)
    # The member vector: a fixed direction (its tangent part is taken).
    return with_member(mesh, np.tile([1.0, 0.35, 0.2], (mesh.GetNumberOfPoints(), 1)))


def read_png(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    d = img.GetDimensions()
    return vtk_to_numpy(img.GetPointData().GetScalars()).reshape(d[1], d[0], -1)[..., 0].astype(float) / 255


def tilt(view):
    cam = view.GetActiveCamera()
    cam.Elevation(35)
    cam.OrthogonalizeViewUp()


if len(sys.argv) > 1 and sys.argv[1] == "bunny":
    cases = (("TestNRoSySurfaceLICBunny4.png", bunny(), 4, None),)
else:
    cases = (("TestNRoSySurfaceLICSphere3.png", sphere(), 3, None),
             ("TestNRoSySurfaceLICTorus6.png", torus(), 6, tilt))
for name, mesh, n, camera in cases:
    inter = {}
    out = os.path.join(TEMP, name)
    image = nrosy_surface_lic(mesh, "member", n, size=(400, 400), camera=camera, png=out, intermediates=inter)
    mask = inter["mask"]
    m = n // 2 if n % 2 == 0 else n
    T.check(mask.mean() > 0.15, "%s: surface covers %.2f of the image" % (name, mask.mean()))
    member_std = np.mean([img[mask].std() for img in inter["I_k"]])
    blended_std = inter["I"][mask].std()
    T.check(blended_std < 0.85 * member_std,
            "%s: blending %d images: std %.4f vs members %.4f" % (name, m, blended_std, member_std))
    w = inter["weight"][mask]
    T.check(w.min() < 0.05 and w.max() > 0.95, "%s: weight range [%.3f, %.3f]" % (name, w.min(), w.max()))
    hi, lo = mask & (inter["weight"] > 0.95), mask & (inter["weight"] < 0.05)
    mid = mask & (inter["weight"] > 0.3) & (inter["weight"] < 0.7)
    c = inter["corrected"]
    T.check(np.corrcoef(c[hi], inter["I"][hi])[0, 1] > 0.95, "%s: result follows I where its weight is 1" % name)
    T.check(np.corrcoef(c[lo], inter["IPrime"][lo])[0, 1] > 0.95, "%s: result follows I' where weight is 0" % name)
    # The two sets break in complementary places: I and I' agree better
    # away from both sets' breaking lines than next to one of them.
    near = hi | lo
    c_mid = np.corrcoef(inter["I"][mid], inter["IPrime"][mid])[0, 1]
    c_near = np.corrcoef(inter["I"][near], inter["IPrime"][near])[0, 1]
    print("%s: corr(I, I') %.3f away from the breaking lines, %.3f near them" % (name, c_mid, c_near))
    T.check(c_mid > c_near, "%s: corr(I, I') %.3f away from breaking lines, %.3f near" % (name, c_mid, c_near))
    T.check(c[mask].std() > 1.2 * blended_std, "%s: contrast correction" % name)
    baseline = os.path.join(BASELINES, name)
    if not os.path.exists(baseline):
        T.check(False, "no baseline %s; new image %s" % (baseline, out))
        continue
    base = read_png(baseline)
    got = read_png(out)
    diff = np.abs(base - got) if base.shape == got.shape else np.ones(1)
    T.check(diff.mean() < 0.02 and (diff > 0.25).mean() < 0.01,
            "%s differs from the baseline (mean %.4f); new image %s" % (name, diff.mean(), out))

for what, mesh, array, n in () if len(cases) == 1 else (("N = 0", sphere(), "member", 0), ("missing array", sphere(), "nope", 3),
                             ("zero field", with_member(sphere(), np.zeros((sphere().GetNumberOfPoints(), 3))),
                              "member", 3)):
    try:
        nrosy_surface_lic(mesh, array, n, size=(64, 64))
        T.check(False, "%s: no error" % what)
    except ValueError as e:
        print("%s: %s" % (what, e))
T.finish()
