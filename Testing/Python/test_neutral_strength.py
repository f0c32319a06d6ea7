"""vtkNeutralSurface's MinimumStrength.

T(x) = (x + 1.5) diag(y, z, -y - z) on [-1, 1]^3: det = -(x + 1.5)^3 y z (y + z),
so the neutral surface is the three planes y = 0, z = 0, y + z = 0 whatever
the scale (the piecewise-linear interpolant's only approximately), while
the deviator magnitude grows with x and with the distance from the x axis.
With MinimumStrength = 0.4 only tetrahedra with a vertex of at least 0.4 of
the largest magnitude are kept: the result is a part of the whole surface
(the same points), with fewer triangles, and every kept point lies in a
voxel with such a corner.
"""
import sys

import numpy as np

import tensorscope
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        sys.exit(1)


n, lo = 17, -1.0
h = 2.0 / (n - 1)
image = vtkImageData()
image.SetDimensions(n, n, n)
image.SetOrigin(lo + 0.013, lo + 0.011, lo + 0.017)  # no grid plane on y = 0 or z = 0
image.SetSpacing(h, h, h)


def strength(x, y, z):
    d = np.stack([y, z, -y - z], -1) * (x + 1.5)[..., None]
    return np.linalg.norm(d - d.mean(-1, keepdims=True), axis=-1)


i, j, k = np.meshgrid(*(np.arange(n),) * 3, indexing="ij")
x, y, z = (o + m.ravel(order="F") * h for o, m in zip(image.GetOrigin(), (i, j, k)))
t = np.zeros((x.size, 3, 3))
t[:, 0, 0], t[:, 1, 1], t[:, 2, 2] = (x + 1.5) * y, (x + 1.5) * z, -(x + 1.5) * (y + z)
arr = numpy_to_vtk(t.reshape(-1, 9).copy(), deep=True)
arr.SetName("T")
image.GetPointData().SetTensors(arr)
top = strength(x, y, z).max()

outputs = {}
for minimum in (0.0, 0.4):
    ns = tensorscope.vtkNeutralSurface()
    ns.SetInputData(image)
    ns.SetMinimumStrength(minimum)
    ns.Update()
    outputs[minimum] = ns.GetOutput()
full, part = outputs[0.0], outputs[0.4]
check(0 < part.GetNumberOfCells() < full.GetNumberOfCells(),
      "fewer triangles with the threshold (%d of %d)" % (part.GetNumberOfCells(), full.GetNumberOfCells()))
fp = vtk_to_numpy(full.GetPoints().GetData())
pp = vtk_to_numpy(part.GetPoints().GetData())
check({tuple(q) for q in pp} <= {tuple(q) for q in fp},
      "the kept surface is a part of the whole one (the same points, bit for bit)")
def strongest_corner(points):
    """The largest magnitude at the corners of the voxels that may hold each
    point (points on a voxel face or edge belong to several)."""
    g = np.floor((points - np.array(image.GetOrigin())) / h).astype(int)
    best = np.zeros(len(points))
    for dx in (-1, 0, 1, 2):
        for dy in (-1, 0, 1, 2):
            for dz in (-1, 0, 1, 2):
                c = (g + [dx, dy, dz]).clip(0, n - 1)
                on = np.abs(points - (np.array(image.GetOrigin()) + c * h)).max(axis=1) <= h * (1 + 1e-9)
                q = c * h + np.array(image.GetOrigin())
                best = np.maximum(best, np.where(on, strength(q[:, 0], q[:, 1], q[:, 2]), 0.0))
    return best


best = strongest_corner(pp)
check(best.min() >= 0.4 * top * (1 - 1e-9),
      "every kept point lies in a voxel with a corner at >= 0.4 of the largest magnitude")
weak = strongest_corner(fp)
check((weak < 0.4 * top).sum() > 0, "the whole surface does reach weak voxels (%d points)" % (weak < 0.4 * top).sum())
