"""The same answers from Python as from C++: ABC flow's analytic strain,
Sullivan's closed form, composite data, and the invariants' conventions."""
import math
import sys

import tensorscope
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet, vtkImageData
import numpy as np


def analytic_abc_strain(p, a=math.sqrt(3), b=math.sqrt(2), c=1.0):
    x, y, z = p
    sxy = 0.5 * (b * math.cos(x) - c * math.sin(y))
    sxz = 0.5 * (a * math.cos(z) - b * math.sin(x))
    syz = 0.5 * (c * math.cos(y) - a * math.sin(z))
    return np.array([[0, sxy, sxz], [sxy, 0, syz], [sxz, syz, 0]])


# ABC flow at 32^3 through both filters.
abc = tensorscope.vtkABCFlowSource()
abc.SetDimensions(32, 32, 32)
strain = tensorscope.vtkRateOfStrainTensor()
strain.SetInputConnection(abc.GetOutputPort())
strain.SetInputArrayToProcess(0, 0, 0, 0, "Velocity")
invariants = tensorscope.vtkTensorInvariants()
invariants.SetInputConnection(strain.GetOutputPort())
invariants.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
invariants.Update()
out = invariants.GetOutput()
S = vtk_to_numpy(out.GetPointData().GetArray("RateOfStrain")).reshape(-1, 3, 3)
pts = vtk_to_numpy(out.GetPoints().GetData()) if hasattr(out, "GetPoints") and out.GetPoints() else None
dims = out.GetDimensions()
worst, largest = 0.0, 0.0
for k in range(2, dims[2] - 2, 3):
    for j in range(2, dims[1] - 2, 3):
        for i in range(2, dims[0] - 2, 3):
            pid = i + dims[0] * (j + dims[1] * k)
            exact = analytic_abc_strain(out.GetPoint(pid))
            worst = max(worst, np.abs(S[pid] - exact).max())
            largest = max(largest, np.abs(exact).max())
rel = worst / largest
print("ABC 32^3 relative strain error (interior):", rel)
# Central differences: error ~ h^2/6 |u'''| ~ 0.007 at 32^3.
assert 1e-4 < rel < 2e-2, rel
div = vtk_to_numpy(out.GetPointData().GetArray("Divergence"))
assert np.abs(div).max() < 1e-12, np.abs(div).max()

# Invariants: sorted eigenvalues, trace 0, |mode| <= 1, classes in {0,1,2}.
ev = vtk_to_numpy(out.GetPointData().GetArray("Eigenvalues"))
assert np.all(ev[:, 0] >= ev[:, 1]) and np.all(ev[:, 1] >= ev[:, 2])
mode = vtk_to_numpy(out.GetPointData().GetArray("Mode"))
assert np.all(np.abs(mode) <= 1.0)
# Mode from the eigenvalues with eqs. 2.18-2.21, in numpy.
mu1 = ev.mean(axis=1)
mu2 = ((ev - mu1[:, None]) ** 2).mean(axis=1)
mu3 = ((ev - mu1[:, None]) ** 3).mean(axis=1)
ok = mu2 > 1e-8
ref = math.sqrt(2) * mu3[ok] / mu2[ok] ** 1.5
assert np.abs(ref - mode[ok]).max() < 1e-9, np.abs(ref - mode[ok]).max()
cls = vtk_to_numpy(out.GetPointData().GetArray("TensorClass"))
assert set(np.unique(cls)) <= {0, 1, 2}
medium_dev = ev[:, 1] - ev.mean(axis=1)
assert np.all(cls[medium_dev < -1e-9] == 1) and np.all(cls[medium_dev > 1e-9] == 2)

# Sullivan source against the closed form evaluated here (g by quadrature).
def g_of(eta, n=4000):
    # g(eta) = int_0^eta exp(-t + 3 Ein(t)) dt, Ein(t) = int_0^t (1 - e^-s)/s ds
    if eta <= 0:
        return 0.0
    t = np.linspace(0.0, eta, n + 1)
    s = np.where(t > 0, -np.expm1(-t) / np.where(t > 0, t, 1), 1.0)
    ein = np.concatenate([[0.0], np.cumsum(0.5 * (s[1:] + s[:-1]) * np.diff(t))])
    h = np.exp(-t + 3 * ein)
    return float(np.sum(0.5 * (h[1:] + h[:-1]) * np.diff(t)))

g_inf = g_of(40.0, 200000)
sullivan = tensorscope.vtkSullivanVortexSource()
for p in [(1.0, 0.5, 2.0), (-2.5, 1.5, 0.5), (0.2, -0.1, 3.0)]:
    v = [0.0, 0.0, 0.0]
    sullivan.EvaluateVelocityAt(p, v)
    r = math.hypot(p[0], p[1])
    eta = r * r / 2
    vr = -r + (2 / r) * 3 * (1 - math.exp(-eta))
    vt = 10.0 / (2 * math.pi * r) * g_of(eta, 20000) / g_inf
    vz = 2 * p[2] * (1 - 3 * math.exp(-eta))
    exact = [(vr * p[0] - vt * p[1]) / r, (vr * p[1] + vt * p[0]) / r, vz]
    assert max(abs(a - b) for a, b in zip(v, exact)) < 1e-6, (v, exact)

# Composite data through Python: structure and arrays kept.
mb = vtkMultiBlockDataSet()
for index, x0 in enumerate((0.0, 3.0)):
    src = tensorscope.vtkSullivanVortexSource()
    src.SetDimensions(6, 6, 6)
    src.SetBounds(x0, x0 + 2, -1, 1, 0, 2)
    src.Update()
    block = vtkImageData()
    block.ShallowCopy(src.GetOutput())
    mb.SetBlock(index, block)
strain2 = tensorscope.vtkRateOfStrainTensor()
strain2.SetInputData(mb)
strain2.Update()
result = strain2.GetOutputDataObject(0)
assert result.IsA("vtkMultiBlockDataSet") and result.GetNumberOfBlocks() == 2
for index in range(2):
    assert result.GetBlock(index).GetPointData().GetArray("RateOfStrain") is not None
print("python pipeline OK")
