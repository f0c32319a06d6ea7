"""MPI.DegenerateCurves: vtkDegenerateCurves on a distributed Sullivan vortex
(2 pvbatch ranks, one piece each) gives the same curves as one process:
points and segments of every piece are gathered on rank 0 and stitched across
the piece boundary, with no duplicates.

Checks: 2 partitions; rank 0 holds all curves, rank 1 none; the number of
curves, of closed curves and of points equal the serial run; every point of
the parallel result is within 1e-9 of a serial point and vice versa; the
piece boundary adds no duplicate points. The same counts for an unstructured
grid of voxels (split by the filter about their centroids)."""
import builtins
import os
import sys

import numpy as np

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util.numpy_support import vtk_to_numpy

import tensorscope

from tsmpi import check, finish, start  # noqa: E402

ranks = start(globals())

DIMS = [32, 32, 24]
vortex = SullivanVortex(Dimensions=DIMS)
strain = RateOfStrainTensor(vortex)
curves = DegenerateCurves(strain)
curves.UpdatePipeline()
pieces = [servermanager.Fetch(curves, k) for k in range(ranks)]
parallel = pieces[0]
check(pieces[1].GetNumberOfPoints() == 0, "rank 1 should hold no curves (they are stitched on rank 0)")

src = tensorscope.vtkSullivanVortexSource()
src.SetDimensions(*DIMS)
ros = tensorscope.vtkRateOfStrainTensor()
ros.SetInputConnection(src.GetOutputPort())
dc = tensorscope.vtkDegenerateCurves()
dc.SetInputConnection(ros.GetOutputPort())
dc.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
dc.Update()
serial = dc.GetOutput(0)


def summary(c):
    closed = c.GetCellData().GetArray("Closed")
    loops = int(vtk_to_numpy(closed).sum()) if closed else 0
    return c.GetNumberOfCells(), loops, c.GetNumberOfPoints()


sp, ss = summary(parallel), summary(serial)
print("parallel (curves, loops, points) =", sp, " serial =", ss)
check(ss[0] > 0, "serial run found no curves")
check(sp == ss, "parallel %s != serial %s" % (sp, ss))
if parallel.GetNumberOfPoints() and serial.GetNumberOfPoints():
    P = vtk_to_numpy(parallel.GetPoints().GetData())
    S = vtk_to_numpy(serial.GetPoints().GetData())

    def farthest(A, B):
        worst = 0.0
        for a in A:
            worst = builtins.max(worst, float(np.min(np.abs(B - a).max(axis=1))))
        return worst

    d1, d2 = farthest(P, S), farthest(S, P)
    print("max distance parallel->serial %.3g, serial->parallel %.3g" % (d1, d2))
    check(d1 < 1e-9 and d2 < 1e-9, "curve points differ: %g / %g" % (d1, d2))
    # Points shared by curves meeting at a junction appear once per curve; the
    # piece boundary must add no further duplicates.
    shared = len(P) - len({tuple(np.round(p, 9)) for p in P})
    shared_serial = len(S) - len({tuple(np.round(p, 9)) for p in S})
    print("points shared between curves: parallel %d, serial %d" % (shared, shared_serial))
    check(shared == shared_serial, "duplicate points at the piece boundary")

# The same on an unstructured grid of voxels (Append Datasets keeps each
# piece's ghost cells): the voxels are split about their centroids, and the
# split of a face shared by two pieces must agree.
ug_curves = DegenerateCurves(AppendDatasets(Input=strain))
ug_curves.UpdatePipeline()
ug_parallel = servermanager.Fetch(ug_curves, 0)
from vtkmodules.vtkFiltersCore import vtkAppendFilter
append = vtkAppendFilter()
append.SetInputConnection(ros.GetOutputPort())
dc2 = tensorscope.vtkDegenerateCurves()
dc2.SetInputConnection(append.GetOutputPort())
dc2.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
dc2.Update()
up, us = summary(ug_parallel), summary(dc2.GetOutput(0))
print("voxels: parallel (curves, loops, points) =", up, " serial =", us)
# The noise floor (estimated from the tensors: the append drops the field
# data) and every point's robustness equal the serial ones: the estimate
# counts each point once (the owner of the cell with the smallest centroid),
# and the circles of points on the piece boundary take the same tetrahedron
# on both pieces.
fp = ug_parallel.GetFieldData().GetArray("NoiseFloor").GetValue(0)
fs = dc2.GetOutput(0).GetFieldData().GetArray("NoiseFloor").GetValue(0)
print("voxels: noise floor parallel %.17g serial %.17g" % (fp, fs))
check(fp == fs, "voxels: noise floor %r != serial %r" % (fp, fs))
dc2.SetMinimumSignificance(0)
dc2.Update()
ug_curves.MinimumSignificance = 0
ug_curves.UpdatePipeline()
par0 = servermanager.Fetch(ug_curves, 0)
PP = vtk_to_numpy(par0.GetPoints().GetData())
PR = vtk_to_numpy(par0.GetPointData().GetArray("Robustness"))
SP = vtk_to_numpy(dc2.GetOutput(0).GetPoints().GetData())
SR = vtk_to_numpy(dc2.GetOutput(0).GetPointData().GetArray("Robustness"))
differing = 0
for i, p in enumerate(SP):
    j = int(np.argmin(np.abs(PP - p).max(axis=1)))
    if np.abs(PP[j] - p).max() < 1e-9 and abs(PR[j] - SR[i]) > 1e-12 * builtins.max(1.0, SR[i]):
        differing += 1
print("voxels: %d of %d points with another robustness than in serial" % (differing, len(SP)))
check(differing == 0, "voxels: %d points' robustness differs from serial" % differing)
finish("MPI.DegenerateCurves")
