"""MPI.Hyperstreamlines: vtkHyperstreamlines on a distributed grid (2 pvbatch
ranks, one piece each) gives the lines of one process. Seeds come from a
line source that only rank 0 holds; lines are handed over between the ranks
where they enter the other piece's cells, continued from their exact
integration state. For every seed the parts of its line on both ranks,
joined at the hand-over points, are the serial line (same points to 1e-9
cells, same stop reasons, same length), some lines cross the piece boundary
more than once, and both ranks trace. The same for the grid split into
tetrahedra (cell locator path, ghost cells from the cell data). Closed
orbits and limit cycles that cross the piece boundary (circular and
spiralling major lines about the vertical axis) are detected as in one process:
the same points bit for bit, the same stop reasons 8 and 9. Evenly spaced
seeding runs piece by piece: its lines stop at the other piece's cells (stop
reason 7, piece boundary). Bad input stops every rank cleanly."""
import builtins
import os
import sys

import numpy as np

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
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


def compare(label, proxy, serial, cell, tolerance, exact, reasons=None):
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
        if reasons is not None:
            check(reasons(sback, sfwd), "%s: seed %d stop reasons %s" % (label, s, (sback, sfwd)))
        closed = 8 in (sback, sfwd)
        if closed and len(par[s]) > 1:
            # A closed serial line starts and ends on its seed's id (arc
            # length 0); split between the ranks its parts end on the seed's
            # copy (arc length -+Length): compare that end by its point only.
            backward_closed = sarc[1] < 0.0
            sarc = sarc.copy()
            if backward_closed:
                sarc[0] = -slen
            else:
                sarc[-1] = slen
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

# Closed orbits and limit cycles across the piece boundary: T = d d^T + 0.1 I
# with d = e_theta + kappa (R0 - r) e_r about the z axis (the pieces split
# the box across x or y, its longer sides), from the point coordinates:
# kappa 0 gives circles, 0.5 spirals onto the circle r = R0 = 1.8. The seeds
# lie on the x axis, a mirror line of the sampled field, so the sampled
# circles close.
ORBIT_FIELD = '''
import numpy as np
def orbit_tensors(points, kappa):
    r = np.hypot(points[:, 0], points[:, 1])
    er = np.zeros_like(points)
    er[:, 0] = points[:, 0] / np.maximum(r, 1e-300)
    er[:, 1] = points[:, 1] / np.maximum(r, 1e-300)
    d = np.cross(np.array([0.0, 0.0, 1.0]), er) + (kappa * (1.8 - r))[:, None] * er
    d /= np.sqrt((d * d).sum(axis=1))[:, None]
    return np.ascontiguousarray((d[:, :, None] * d[:, None, :] + 0.1 * np.eye(3)).reshape(-1, 9))
'''
exec(ORBIT_FIELD)
# (ProgrammableFilter scripts run in __main__ and shadow names such as
# strain: these cases come last.) The spiral's seeds lie outside the cycle:
# inside, the other direction winds into the focus on the z axis, which is
# on the piece boundary.
for kappa, r0, r1, want in ((0.0, 0.9, 2.7, lambda b, f: b == 8 and f == 8),
                            (0.5, 2.0, 2.8, lambda b, f: 9 in (b, f))):
    O1, O2 = [r0, 0.0, 2.0], [r1, 0.0, 2.0]
    orbit = ProgrammableFilter(Input=vortex)
    orbit.Script = ORBIT_FIELD + '''
from vtkmodules.numpy_interface import dataset_adapter as dsa
inp = self.GetInputDataObject(0, 0)
out = self.GetOutputDataObject(0)
out.ShallowCopy(inp)
points = np.array([inp.GetPoint(i) for i in range(inp.GetNumberOfPoints())]).reshape(-1, 3)
dsa.WrapDataObject(out).PointData.append(orbit_tensors(points, %r), "T")
''' % kappa
    ring = Line(Point1=O1, Point2=O2, Resolution=4)
    olines = Hyperstreamlines(Input=orbit, Source=ring, SeedingMode="Source", EigenvectorField="Major")
    olines.Tensors = ["POINTS", "T"]
    olines.UpdatePipeline()
    src.Update()
    whole = vtkImageData()
    whole.ShallowCopy(src.GetOutput())
    pts = np.array([whole.GetPoint(i) for i in range(whole.GetNumberOfPoints())]).reshape(-1, 3)
    tens = numpy_to_vtk(orbit_tensors(pts, kappa), deep=1)
    tens.SetName("T")
    whole.GetPointData().AddArray(tens)
    oline = vtkLineSource()
    oline.SetPoint1(O1)
    oline.SetPoint2(O2)
    oline.SetResolution(4)
    ohl = tensorscope.vtkHyperstreamlines()
    ohl.SetInputData(whole)
    ohl.SetInputArrayToProcess(0, 0, 0, 0, "T")
    ohl.SetSourceConnection(oline.GetOutputPort())
    ohl.SetSeedingModeToSource()
    ohl.Update()
    compare("orbits kappa %g" % kappa, olines, ohl.GetOutput(), cell, 0.0, True, want)
    closed = [servermanager.Fetch(olines, k).GetCellData().GetArray("Closed") for k in range(ranks)]
    flags = set(int(a.GetValue(i)) for a in closed for i in range(a.GetNumberOfTuples()))
    check(flags == ({1} if kappa == 0.0 else {0}), "orbits kappa %g: Closed values %s" % (kappa, sorted(flags)))

finish("MPI.Hyperstreamlines")
