"""MPI.Hyperstreamlines: vtkHyperstreamlines on a distributed grid (2 pvbatch
ranks, one piece each) gives the lines of one process. Seeds come from a
line source that only rank 0 holds; lines are handed over between the ranks
where they enter the other piece's cells, continued from their exact
integration state. For every seed the parts of its line on both ranks,
joined at the hand-over points, are the serial line (same points to 1e-9
cells, same stop reasons, same length), some lines cross the piece boundary
more than once, and both ranks trace. The same for the grid split into
tetrahedra (cell locator path, ghost cells from the cell data). Evenly
spaced seeding runs piece by piece: its lines stop at the other piece's
cells (stop reason 7, piece boundary). Bad input stops every rank cleanly."""
import builtins
import os
import sys

import numpy as np

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
from vtkmodules.vtkFiltersSources import vtkLineSource

import tensorscope

from tsmpi import check, finish, start  # noqa: E402

ranks = start(globals())

DIMS = [28, 28, 20]
P1, P2, SEEDS = [-2.6, -2.2, 0.6], [2.3, 2.7, 2.6], 24


def lines_by_seed(polydata):
    """{seed id: [(points (n, 3), arc lengths (n,), back, fwd, length), ...]}"""
    out = {}
    if polydata.GetNumberOfCells() == 0:
        return out
    p = vtk_to_numpy(polydata.GetPoints().GetData())
    arc = vtk_to_numpy(polydata.GetPointData().GetArray("ArcLength"))
    cd = polydata.GetCellData()
    seed = vtk_to_numpy(cd.GetArray("SeedId"))
    back = vtk_to_numpy(cd.GetArray("StopReasonBackward"))
    fwd = vtk_to_numpy(cd.GetArray("StopReasonForward"))
    length = vtk_to_numpy(cd.GetArray("Length"))
    offsets = vtk_to_numpy(polydata.GetLines().GetOffsetsArray())
    conn = vtk_to_numpy(polydata.GetLines().GetConnectivityArray())
    for c in range(polydata.GetNumberOfCells()):
        ids = conn[offsets[c]:offsets[c + 1]]
        out.setdefault(int(seed[c]), []).append((p[ids], arc[ids], int(back[c]), int(fwd[c]), float(length[c])))
    return out


def polyline_distance(points, line):
    """Largest distance of @p points to the polyline @p line."""
    a, b = line[:-1], line[1:]
    d = b - a
    dd = np.maximum((d * d).sum(axis=1), 1e-300)
    t = np.clip(((points[:, None, :] - a[None]) * d[None]).sum(axis=2) / dd[None], 0.0, 1.0)
    closest = a[None] + t[..., None] * d[None]
    return float(np.sqrt(((points[:, None, :] - closest) ** 2).sum(axis=2)).min(axis=1).max())


def hausdorff(p, q):
    return builtins.max(polyline_distance(p, q), polyline_distance(q, p))


def compare(label, proxy, serial, cell, tolerance, exact):
    pieces = [servermanager.Fetch(proxy, k) for k in range(ranks)]
    counts = [q.GetNumberOfCells() for q in pieces]
    print("%s: parts per rank %s, serial lines %d" % (label, counts, serial.GetNumberOfCells()))
    check(builtins.min(counts) > 0, "%s: a rank traced nothing (not distributed?)" % label)
    ser = lines_by_seed(serial)
    par = {}
    for q in pieces:
        for s, parts in lines_by_seed(q).items():
            par.setdefault(s, []).extend(parts)
    check(sorted(ser) == sorted(par), "%s: seeds with lines differ: serial %s, parallel %s"
          % (label, sorted(ser), sorted(par)))
    worst, crossings = 0.0, 0
    for s in ser:
        if s not in par:
            continue
        (sp, sarc, sback, sfwd, slen), = ser[s]
        parts = sorted(par[s], key=lambda t: t[1][0])
        crossings = builtins.max(crossings, len(parts) - 1)
        # join the parts, dropping the hand-over point that starts each next part
        joined = np.concatenate([parts[0][0]] + [t[0][1:] for t in parts[1:]])
        jarc = np.concatenate([parts[0][1]] + [t[1][1:] for t in parts[1:]])
        for t0, t1 in zip(parts, parts[1:]):
            check(np.array_equal(t0[0][-1], t1[0][0]), "%s: seed %d parts do not meet" % (label, s))
        if exact:
            if joined.shape != sp.shape:
                check(False, "%s: seed %d has %d points on 2 ranks, %d serial" % (label, s, len(joined), len(sp)))
                continue
            worst = builtins.max(worst, float(np.abs(joined - sp).max()), float(np.abs(jarc - sarc).max()))
        else:
            worst = builtins.max(worst, hausdorff(joined, sp))
        check(builtins.all((t[2], t[3]) == (sback, sfwd) for t in parts),
              "%s: seed %d stop reasons %s, serial %s" % (label, s, [(t[2], t[3]) for t in parts], (sback, sfwd)))
        check(builtins.all(abs(t[4] - slen) <= tolerance * cell for t in parts),
              "%s: seed %d lengths %s, serial %.15g" % (label, s, [t[4] for t in parts], slen))
    print("%s: largest difference to serial %.3g cells; most hand-overs on one line %d" % (label, worst / cell, crossings))
    check(worst <= tolerance * cell, "%s: lines differ from serial by %g cells" % (label, worst / cell))
    check(crossings >= 2, "%s: no line crossed the piece boundary twice" % label)


vortex = SullivanVortex(Dimensions=DIMS)
strain = RateOfStrainTensor(vortex)
seeds = Line(Point1=P1, Point2=P2, Resolution=SEEDS - 1)
lines = Hyperstreamlines(Input=strain, Source=seeds, SeedingMode="Source", EigenvectorField="Major")
lines.UpdatePipeline()

src = tensorscope.vtkSullivanVortexSource()
src.SetDimensions(*DIMS)
ros = tensorscope.vtkRateOfStrainTensor()
ros.SetInputConnection(src.GetOutputPort())
line = vtkLineSource()
line.SetPoint1(P1)
line.SetPoint2(P2)
line.SetResolution(SEEDS - 1)
hl = tensorscope.vtkHyperstreamlines()
hl.SetInputConnection(ros.GetOutputPort())
hl.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
hl.SetSourceConnection(line.GetOutputPort())
hl.SetSeedingModeToSource()
hl.SetEigenvectorFieldToMajor()
hl.Update()
ros.Update()
spacing = ros.GetOutput().GetSpacing()
cell = (spacing[0] * spacing[1] * spacing[2]) ** (1.0 / 3.0)
# Image data: every piece interpolates bit for bit as one process does, so the
# lines are the same, bit for bit.
compare("image", lines, hl.GetOutput(), cell, 0.0, True)

# The same grid as tetrahedra: cells found by the locator, ghosts from cell data.
tets = Tetrahedralize(strain)
# (Lines shorter than the spirals into the vortex core, where rounding
# differences grow along tens of turns.)
tlines = Hyperstreamlines(Input=tets, Source=seeds, SeedingMode="Source", EigenvectorField="Major",
                          MaximumLength=15.0)
tlines.UpdatePipeline()
tri = vtkDataSetTriangleFilter()
tri.SetInputConnection(ros.GetOutputPort())
thl = tensorscope.vtkHyperstreamlines()
thl.SetInputConnection(tri.GetOutputPort())
thl.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
thl.SetSourceConnection(line.GetOutputPort())
thl.SetSeedingModeToSource()
thl.SetEigenvectorFieldToMajor()
thl.SetMaximumLength(15.0)
thl.Update()
tcell = float(thl.GetOutput().GetFieldData().GetArray("CellSize").GetValue(0))
pcell = servermanager.Fetch(tlines, 0).GetFieldData().GetArray("CellSize").GetValue(0)
check(abs(pcell - tcell) <= 1e-9 * tcell, "tetrahedra: cell size %.15g on 2 ranks, %.15g serial" % (pcell, tcell))
# Tetrahedra: a point on a face shared by two cells may be interpolated in
# either (equal values up to rounding), so the lines agree to the accuracy of
# the integration (Hausdorff distance; 1e-4 cells per step), not bit for bit.
compare("tetrahedra", tlines, thl.GetOutput(), tcell, 1e-2, False)

# Evenly spaced: per piece, stopping at the other piece's cells.
even = Hyperstreamlines(Input=strain)
even.UpdatePipeline()
reasons = set()
for k in range(ranks):
    q = servermanager.Fetch(even, k)
    check(q.GetNumberOfCells() > 0, "evenly spaced: rank %d has no lines" % k)
    for name in ("StopReasonBackward", "StopReasonForward"):
        reasons |= set(vtk_to_numpy(q.GetCellData().GetArray(name)).tolist())
check(7 in reasons, "evenly spaced: no line stopped at the piece boundary (reasons %s)" % sorted(reasons))

# Bad input under MPI: every rank reports it and returns, none waits for the
# other (seeds all outside the domain; a cell-data tensor array on one piece
# as on the other).
outside = Line(Point1=[10, 10, 10], Point2=[11, 11, 11], Resolution=3)
lost = Hyperstreamlines(Input=strain, Source=outside, SeedingMode="Source")
lost.UpdatePipeline()
check(lost.GetDataInformation().GetNumberOfCells() == 0, "seeds outside: output not empty")
cells = PointDatatoCellData(strain)
bad = Hyperstreamlines(Input=cells, Source=seeds, SeedingMode="Source")
bad.Tensors = ["CELLS", "RateOfStrain"]
bad.UpdatePipeline()
check(bad.GetDataInformation().GetNumberOfCells() == 0, "cell-data tensors: output not empty")

finish("MPI.Hyperstreamlines")
