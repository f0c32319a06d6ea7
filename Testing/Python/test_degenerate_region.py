"""The nearly isotropic (triple-degenerate) region of vtkDegenerateCurves.

T(x) = max(x, 0) (G(x) + D), with G(x) = [[y, z, 0], [z, -y, 0], [0, 0, x]] and
D = diag(1, 0, -1), vanishes for x <= 0. With the default
TripleDegenerateThreshold (1e-3 of the largest deviator) exactly the
tetrahedra with a vertex at x <= 0 form the region (output 2): it is
counted in the field data, holds only such tetrahedra, and no curve enters
it, while the curves of the half x > 0 are still found.
"""
import sys

import numpy as np

import tensorscope
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData


def check(condition, message):
    if not condition:
        sys.exit("FAIL: " + message)
    print("ok   " + message)


n = 21
h = 2.0 / (n - 1)
image = vtkImageData()
image.SetDimensions(n, n, n)
image.SetOrigin(-1.0 + 0.5 * h, -1.0, -1.0)  # no grid plane at x = 0
image.SetSpacing(h, h, h)
i, j, k = np.meshgrid(*(np.arange(n),) * 3, indexing="ij")
x = (-1.0 + 0.5 * h + i * h).ravel(order="F")
y = (-1.0 + j * h).ravel(order="F")
z = (-1.0 + k * h).ravel(order="F")
t = np.zeros((x.size, 3, 3))
t[:, 0, 0], t[:, 0, 1], t[:, 1, 0] = y + 1.0, z, z
t[:, 1, 1], t[:, 2, 2] = -y, x - 1.0
t *= np.maximum(x, 0.0)[:, None, None]
a = numpy_to_vtk(t.reshape(-1, 9).copy(), deep=True)
a.SetName("T")
image.GetPointData().SetTensors(a)

dc = tensorscope.vtkDegenerateCurves()
dc.SetInputData(image)
dc.Update()
curves, region = dc.GetOutput(0), dc.GetOutputDataObject(2)
check(region.IsA("vtkUnstructuredGrid"), "output 2 is an unstructured grid")
count = int(curves.GetFieldData().GetArray("TripleDegenerateTetrahedra").GetValue(0))
# Count from the Kuhn pattern (6 tetrahedra per voxel, the path from the
# voxel's first corner along the axes in the order of a permutation p): a
# tetrahedron touches x <= 0 when one of its 4 vertices' x index does.
expected = 0
perms = [(0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)]
for ci in range(n - 1):
    for p in perms:
        xs = [ci] + [ci + (1 if step >= p.index(0) else 0) for step in range(3)]
        touches = any(-1.0 + 0.5 * h + xi * h <= 0.0 for xi in xs)
        expected += touches * (n - 1) ** 2
check(count == expected, "TripleDegenerateTetrahedra %d = tetrahedra touching x <= 0 (%d)" % (count, expected))
check(region.GetNumberOfCells() == count, "region holds them (%d tetrahedra)" % region.GetNumberOfCells())
rp = vtk_to_numpy(region.GetPoints().GetData())
mag = vtk_to_numpy(region.GetPointData().GetArray("DeviatorMagnitude"))
cells = vtk_to_numpy(region.GetCells().GetConnectivityArray()).reshape(-1, 4)
check(all((rp[c, 0] <= 0.0).any() for c in cells), "every region tetrahedron has a vertex at x <= 0")
check(np.all(mag[rp[:, 0] <= 0.0] == 0.0), "DeviatorMagnitude is 0 there")
check(rp[:, 0].min() < -0.9, "the region reaches the far side x = -1")
cp = vtk_to_numpy(curves.GetPoints().GetData()) if curves.GetNumberOfPoints() else np.zeros((0, 3))
check(curves.GetNumberOfCells() > 0, "curves found in x > 0 (%d)" % curves.GetNumberOfCells())
check(cp[:, 0].min() > 0.0, "no curve point in x <= 0 (min x %.3f)" % cp[:, 0].min())
