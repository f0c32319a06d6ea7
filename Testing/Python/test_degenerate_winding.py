"""The winding of eq. 5.3 on fields built to have a known one.

Around the unit circle C in the plane z = 0 (cylindrical r, phi, z; rho =
r - 1), the field

    T = e e^T + rho (u u^T - w w^T) + z (u w^T + w u^T),
    e = (cos k phi / 2, sin k phi / 2, 0),  w = e_z,  u = e x w,

has the eigenvalue 1 along e and +-sqrt(rho^2 + z^2) in the plane normal to
e, so it is degenerate exactly on C (a linear loop: the repeated eigenvalue
0 is the smaller one) with non-degenerate eigenvector e. Along C, e turns k
half-turns, so the winding in units of pi is k (for even k, where e, u and
the field are continuous; odd windings need linked curves of the other type
and are what the Sullivan test shows for k = 2 with a real flow). The field
is discontinuous on the z axis (phi undefined), where spurious curves
appear; only the loop around C is checked: found, closed, linear, within a
tenth of a cell of C, and its Winding array equal to k.
"""
import math
import sys

import numpy as np

import tensorscope
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData


def check(condition, message):
    if not condition:
        sys.exit("FAIL: " + message)


def field(k, n=(40, 40, 14)):
    lo = np.array([-1.55, -1.55, -0.43])
    hi = -lo
    spacing = (hi - lo) / (np.array(n) - 1)
    image = vtkImageData()
    image.SetDimensions(*n)
    image.SetOrigin(*lo)
    image.SetSpacing(*spacing)
    i, j, l = np.meshgrid(*(np.arange(m) for m in n), indexing="ij")
    x = (lo[0] + i * spacing[0]).ravel(order="F")
    y = (lo[1] + j * spacing[1]).ravel(order="F")
    z = (lo[2] + l * spacing[2]).ravel(order="F")
    phi = np.arctan2(y, x)
    rho = np.hypot(x, y) - 1.0
    psi = 0.5 * k * phi
    e = np.stack([np.cos(psi), np.sin(psi), np.zeros_like(psi)], axis=1)
    w = np.array([0.0, 0.0, 1.0])
    u = np.cross(e, w)
    t = (np.einsum("ni,nj->nij", e, e)
         + rho[:, None, None] * (np.einsum("ni,nj->nij", u, u) - np.outer(w, w)[None])
         + z[:, None, None] * (np.einsum("ni,j->nij", u, w) + np.einsum("i,nj->nij", w, u)))
    a = numpy_to_vtk(t.reshape(-1, 9).copy(), deep=True)
    a.SetName("T")
    image.GetPointData().SetTensors(a)
    return image, float(np.linalg.norm(spacing))


for k in (0, 2, -2, 4):
    image, cell = field(k)
    curves = tensorscope.vtkDegenerateCurves()
    curves.SetInputData(image)
    curves.Update()
    out = curves.GetOutput()
    pts = vtk_to_numpy(out.GetPoints().GetData())
    cd = out.GetCellData()
    closed = vtk_to_numpy(cd.GetArray("Closed"))
    winding = vtk_to_numpy(cd.GetArray("Winding"))
    lp = vtk_to_numpy(cd.GetArray("LinearPlanar"))
    found = []
    for c in range(out.GetNumberOfCells()):
        ids = out.GetCell(c).GetPointIds()
        p = pts[[ids.GetId(m) for m in range(ids.GetNumberOfIds())]]
        dist = np.hypot(np.hypot(p[:, 0], p[:, 1]) - 1.0, p[:, 2])
        if dist.max() < 0.1 * cell:
            found.append((c, len(p), dist.max()))
    check(len(found) == 1, "k=%d: %d curves on the circle, expected 1" % (k, len(found)))
    c, m, d = found[0]
    check(closed[c] == 1, "k=%d: the loop is open" % k)
    check(lp[c] == 0, "k=%d: the loop is not linear" % k)
    check(m > 100, "k=%d: only %d points" % (k, m))
    check(winding[c] == k, "k=%d: winding %d" % (k, winding[c]))
    print("k=%+d: loop of %d points, max distance %.2e cells, winding %+d"
          % (k, m, d / cell, winding[c]))
print("OK")
