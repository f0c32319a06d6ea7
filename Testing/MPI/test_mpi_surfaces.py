"""MPI.Surfaces: vtkNeutralSurface and vtkTracelessSurface on a distributed
grid (2 pvbatch ranks, one piece each) give the serial surfaces: each rank
outputs the triangles of the cells it owns; together they are the serial
triangles (same count, same triangles, same area), none duplicated at the
piece boundary. Also: the divergence-free Sullivan vortex gives an empty
traceless surface on every rank."""
import os
import sys

import numpy as np

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util.numpy_support import vtk_to_numpy

import tensorscope

from tsmpi import check, finish, start  # noqa: E402

ranks = start(globals())


def triangles(polydata):
    """The triangles as a sorted array of rounded, vertex-sorted coordinates."""
    if polydata.GetNumberOfCells() == 0:
        return np.zeros((0, 9))
    p = vtk_to_numpy(polydata.GetPoints().GetData())
    c = vtk_to_numpy(polydata.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    t = np.round(p[c], 10)  # (n, 3 vertices, 3)
    t = np.array([sorted(map(tuple, tri)) for tri in t]).reshape(-1, 9)
    return t[np.lexsort(t.T[::-1])]


def area(polydata):
    if polydata.GetNumberOfCells() == 0:
        return 0.0
    p = vtk_to_numpy(polydata.GetPoints().GetData())
    c = vtk_to_numpy(polydata.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return 0.5 * float(np.linalg.norm(np.cross(p[c[:, 1]] - p[c[:, 0]], p[c[:, 2]] - p[c[:, 0]]), axis=1).sum())


def compare(label, proxy, serial):
    pieces = [servermanager.Fetch(proxy, k) for k in range(ranks)]
    counts = [p.GetNumberOfCells() for p in pieces]
    print("%s: triangles per rank %s, serial %d" % (label, counts, serial.GetNumberOfCells()))
    check(serial.GetNumberOfCells() > 0, "%s: serial surface empty" % label)
    check(builtins_sum(counts) == serial.GetNumberOfCells(),
          "%s: %d triangles on 2 ranks, %d serial" % (label, builtins_sum(counts), serial.GetNumberOfCells()))
    check(builtins_min(counts) > 0, "%s: a rank holds no triangles (not distributed?)" % label)
    par = np.concatenate([triangles(p) for p in pieces])
    par = par[np.lexsort(par.T[::-1])]
    ser = triangles(serial)
    check(par.shape == ser.shape and np.array_equal(par, ser), "%s: triangles differ from serial" % label)
    a_par, a_ser = builtins_sum(area(p) for p in pieces), area(serial)
    print("%s: area parallel %.12g serial %.12g" % (label, a_par, a_ser))
    check(abs(a_par - a_ser) <= 1e-12 * a_ser, "%s: area differs" % label)


import builtins  # noqa: E402
builtins_sum, builtins_min = builtins.sum, builtins.min

# Neutral surface of the Sullivan vortex's rate of strain.
DIMS = [32, 32, 24]
vortex = SullivanVortex(Dimensions=DIMS)
strain = RateOfStrainTensor(vortex)
neutral = NeutralSurface(strain)
neutral.UpdatePipeline()
src = tensorscope.vtkSullivanVortexSource()
src.SetDimensions(*DIMS)
ros = tensorscope.vtkRateOfStrainTensor()
ros.SetInputConnection(src.GetOutputPort())
ns = tensorscope.vtkNeutralSurface()
ns.SetInputConnection(ros.GetOutputPort())
ns.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
ns.Update()
compare("neutral", neutral, ns.GetOutput())

# With MinimumStrength the threshold is relative to the largest deviator over
# all pieces: the same part of the surface as in one process (the tornado's
# strain is strongest in one corner, so the pieces' own maxima differ).
TDIMS = [24, 24, 24]
tornado_strain = RateOfStrainTensor(Tornado(Dimensions=TDIMS))
strong = NeutralSurface(tornado_strain, MinimumStrength=0.3)
strong.UpdatePipeline()
tsrc = tensorscope.vtkTornadoSource()
tsrc.SetDimensions(*TDIMS)
tros = tensorscope.vtkRateOfStrainTensor()
tros.SetInputConnection(tsrc.GetOutputPort())
tns = tensorscope.vtkNeutralSurface()
tns.SetInputConnection(tros.GetOutputPort())
tns.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
tns.Update()
whole = tns.GetOutput().GetNumberOfCells()
tns.SetMinimumStrength(0.3)
tns.Update()
check(0 < tns.GetOutput().GetNumberOfCells() < whole, "MinimumStrength 0.3 keeps a part of the surface")
compare("tornado neutral, MinimumStrength 0.3", strong, tns.GetOutput())

# Traceless: empty (with a warning) for the divergence-free vortex ...
traceless = TracelessSurface(strain)
traceless.UpdatePipeline()
check(traceless.GetDataInformation().GetNumberOfCells() == 0, "Sullivan: traceless surface not empty")

# ... and the plane of a linear field with trace 3 (0.1 + x + 0.5 y).
T0, TX, TY = [0.1, 0, 0, 0, 0.1, 0, 0, 0, 0.1], [1, 0.2, 0, 0.2, 1, 0, 0, 0, 1], [0.5, 0, 0, 0, 0.5, 0, 0, 0, 0.5]
field = LinearTensorField(Dimensions=[17, 17, 17], T0=T0, Tx=TX, Ty=TY)
plane = TracelessSurface(field)
plane.UpdatePipeline()
lin = tensorscope.vtkLinearTensorFieldSource()
lin.SetDimensions(17, 17, 17)
lin.SetT0(T0)
lin.SetTx(TX)
lin.SetTy(TY)
ts = tensorscope.vtkTracelessSurface()
ts.SetInputConnection(lin.GetOutputPort())
ts.Update()
compare("traceless", plane, ts.GetOutput())

finish("MPI.Surfaces")
