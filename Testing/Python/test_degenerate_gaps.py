"""Python.DegenerateCurvesGaps: closing the gaps that the cell-wise extraction
leaves in degenerate curves (vtkDegenerateCurves.MaximumGap).

Degenerate curves of a generic field are closed or end on the boundary
(thesis 2.2.2); missed crossings at nearly isotropic spots and non-generic
placements break them into open pieces whose ends lie inside the domain. For
three analytic flows the number of such ends ("DanglingEnds") must fall
from what it is without joining to none; Benard's rolls are degenerate only where the deviator vanishes, so
their curves lie in the triple-degenerate set and end on its boundary; joins are reported on the curves, no output segment (joins
included) is longer than MaximumGap cells, and joining adds no points. A
linear field whose single curve is whole is left exactly as it is.
"""
import sys

import numpy as np

import tensorscope
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkSMPTools

vtkSMPTools.SetBackend("STDThread")
failures = []


def check(ok, message):
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        failures.append(message)


def curves(source, gap, array="RateOfStrain"):
    dc = tensorscope.vtkDegenerateCurves()
    # The extraction itself (not its significance): every curve.
    dc.SetMinimumSignificance(0)
    if array:
        ros = tensorscope.vtkRateOfStrainTensor()
        ros.SetInputConnection(source.GetOutputPort())
        dc.SetInputConnection(ros.GetOutputPort())
        dc.SetInputArrayToProcess(0, 0, 0, 0, array)
    else:
        dc.SetInputConnection(source.GetOutputPort())
    dc.SetMaximumGap(gap)
    dc.Update()
    return dc.GetOutput()


def field(out, name):
    return out.GetFieldData().GetArray(name).GetValue(0)


def cell_size(source):
    source.Update()
    b = source.GetOutput().GetBounds()
    n = source.GetOutput().GetNumberOfCells()
    return float(np.linalg.norm([b[1] - b[0], b[3] - b[2], b[5] - b[4]]) / np.cbrt(n))


for name, cls, n in (("Sullivan", tensorscope.vtkSullivanVortexSource, 64),
                     ("tornado", tensorscope.vtkTornadoSource, 64),
                     ("ABC", tensorscope.vtkABCFlowSource, 48),
                     ("Benard", tensorscope.vtkBenardConvectionSource, 48)):
    src = cls()
    src.SetDimensions(n, n, n)
    h = cell_size(src)
    raw, joined = curves(src, 0.0), curves(src, 2.0)
    before, after = field(raw, "DanglingEnds"), field(joined, "DanglingEnds")
    joins = field(joined, "JoinedGaps")
    print("%s %d^3: %d curves, %d dangling ends -> %d curves, %d dangling ends (%d gaps joined, %d fragments removed)"
          % (name, n, raw.GetNumberOfCells(), before, joined.GetNumberOfCells(), after, joins,
             field(joined, "RemovedFragments")))
    if name == "Benard":
        # The rolls' rate of strain, [[a, 0, c], [0, 0, 0], [c, 0, -a]] with
        # eigenvalues 0 and +-sqrt(a^2 + c^2), is degenerate only where it
        # vanishes: every curve lies in the triple-degenerate set, and its
        # ends are on that region's boundary, not dangling. Without the
        # threshold (0) the same ends are dangling.
        st = vtk_to_numpy(joined.GetPointData().GetArray("Strength"))
        ros = tensorscope.vtkRateOfStrainTensor()
        ros.SetInputConnection(src.GetOutputPort())
        ros.Update()
        t = vtk_to_numpy(ros.GetOutput().GetPointData().GetArray("RateOfStrain")).reshape(-1, 3, 3)
        dev = t - np.trace(t, axis1=1, axis2=2)[:, None, None] / 3 * np.eye(3)
        top = np.sqrt((dev ** 2).sum(axis=(1, 2))).max()
        dc = tensorscope.vtkDegenerateCurves()
        # The extraction itself (not its significance): every curve.
        dc.SetMinimumSignificance(0)
        dc.SetInputConnection(ros.GetOutputPort())
        dc.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
        dc.SetMaximumGap(0.0)
        dc.SetTripleDegenerateThreshold(0.0)
        dc.SetMinimumSignalToNoise(0.0)  # no search threshold at all
        dc.Update()
        unthresholded = field(dc.GetOutput(), "DanglingEnds")
        check(st.max() < 1e-3 * top and before == 0 and after == 0 and unthresholded > 0,
              "Benard: curves in the triple-degenerate set (strength <= %.1e of the maximum), dangling ends "
              "%d -> %d, %d without the threshold" % (st.max() / top, before, after, unthresholded))
    else:
        check(before > 0 and after == 0, "%s: dangling ends %d -> %d" % (name, before, after))
    # Sullivan's curves need no join: its open pieces inside the domain are
    # loops smaller than a cell crossing one face twice (a segment found from
    # both sides), removed as fragments, and spurs of the ground circle
    # (PruneBranches); the others are joined.
    check((joins > 0) == (name != "Sullivan")
          and vtk_to_numpy(joined.GetCellData().GetArray("JoinedGaps")).sum() <= joins,
          "%s: %d joins, reported on the curves" % (name, joins))
    if name == "Sullivan":
        check(field(raw, "RemovedFragments") == 0 and field(joined, "RemovedFragments") > 0
              and field(joined, "RemovedSpurs") > 0 and field(raw, "RemovedSpurs") == 0,
              "Sullivan: %d face loops removed and %d spurs pruned (none without the repair)"
              % (field(joined, "RemovedFragments"), field(joined, "RemovedSpurs")))
    check(joined.GetNumberOfPoints() <= raw.GetNumberOfPoints(), "%s: joining adds no points" % name)
    # Every segment of the output is at most a gap long (joins included).
    p = vtk_to_numpy(joined.GetPoints().GetData())
    off = vtk_to_numpy(joined.GetLines().GetOffsetsArray())
    con = vtk_to_numpy(joined.GetLines().GetConnectivityArray())
    longest = 0.0
    for c in range(joined.GetNumberOfCells()):
        ids = con[off[c]:off[c + 1]]
        d = np.linalg.norm(np.diff(p[ids], axis=0), axis=1)
        longest = max(longest, float(d.max()) / h if len(d) else 0.0)
    check(longest <= 2.0 + 1e-9, "%s: longest segment %.2f cells (<= 2)" % (name, longest))
    # EndType: the counts agree with the field data; every triple-degenerate
    # end meets an end of the other linear/planar type within the gap (the
    # filter also requires a zero of the deviator within a cell by the
    # first-order estimate; the strength there is printed).
    et = vtk_to_numpy(joined.GetPointData().GetArray("EndType"))
    lp = vtk_to_numpy(joined.GetPointData().GetArray("LinearPlanar"))
    strength = vtk_to_numpy(joined.GetPointData().GetArray("Strength"))
    triple = np.where(et == 3)[0]
    check(np.count_nonzero(et == 4) == after and len(triple) == field(joined, "TripleDegenerateEnds"),
          "%s: EndType counts %s agree with DanglingEnds %d and TripleDegenerateEnds %d"
          % (name, np.bincount(et, minlength=5).tolist(), after, field(joined, "TripleDegenerateEnds")))
    ends = np.where(et > 0)[0]
    near = np.where(et == 5)[0]
    src.Update()
    bb = np.array(src.GetOutput().GetBounds()).reshape(3, 2)
    wall = np.minimum(p[near] - bb[:, 0], bb[:, 1] - p[near]).min(axis=1) if len(near) else np.zeros(0)
    check(len(near) == field(joined, "NearBoundaryEnds") and (wall <= 2.0 * h + 1e-12).all(),
          "%s: %d ends near the boundary (within %.2f cells of it, limit 2)"
          % (name, len(near), wall.max() / h if len(near) else 0.0))
    paired = all(any(lp[j] != lp[i] and et[j] == 3 and np.linalg.norm(p[j] - p[i]) <= 2.0 * h for j in ends)
                 for i in triple)
    check(paired,
          "%s: %d triple-degenerate ends, each meeting one of the other type within the gap (largest "
          "strength %.3f of the maximum)" % (name, len(triple), strength[triple].max() / strength.max() if len(triple) else 0))

# The same fields as curvilinear grids (vtkStructuredGrid: the same points,
# tensors and tetrahedra, but no box): ends near the boundary are found from
# the boundary surface and every end is typed as on the image.
from vtkmodules.vtkFiltersGeneral import vtkImageDataToPointSet
for name, cls, n in (("tornado", tensorscope.vtkTornadoSource, 64), ("ABC", tensorscope.vtkABCFlowSource, 48)):
    src = cls()
    src.SetDimensions(n, n, n)
    ros = tensorscope.vtkRateOfStrainTensor()
    ros.SetInputConnection(src.GetOutputPort())
    grid = vtkImageDataToPointSet()
    grid.SetInputConnection(ros.GetOutputPort())
    on_image, on_grid = curves(ros, 2.0, array=None), curves(grid, 2.0, array=None)
    types = [np.bincount(vtk_to_numpy(c.GetPointData().GetArray("EndType")), minlength=6).tolist()
             for c in (on_image, on_grid)]
    check(types[0] == types[1] and field(on_grid, "NearBoundaryEnds") == field(on_image, "NearBoundaryEnds") > 0,
          "%s as a structured grid: end types %s, as image data %s (%d near the boundary)"
          % (name, types[1], types[0], field(on_image, "NearBoundaryEnds")))

# A whole curve is left alone: the z axis of the linear field.
lin = tensorscope.vtkLinearTensorFieldSource()
lin.SetDimensions(12, 12, 12)
a, b = curves(lin, 0.0, None), curves(lin, 2.0, None)
check(field(b, "JoinedGaps") == 0 and field(b, "DanglingEnds") == 0 and field(b, "TripleDegenerateEnds") == 0
      and a.GetNumberOfCells() == b.GetNumberOfCells() == 1
      and sorted(vtk_to_numpy(b.GetPointData().GetArray("EndType")).tolist())[-2:] == [1, 1]
      and np.array_equal(vtk_to_numpy(a.GetPoints().GetData()), vtk_to_numpy(b.GetPoints().GetData())),
      "linear field: the axis curve unchanged, nothing joined, no dangling end, both ends on the boundary")

# Real data (../shared/data/fields, skipped when absent): the office air
# flow's and the disk's rate of strain, the notch's stress (corner nodes of
# quadratic cells). No dangling end with the repairs; every transition point
# lies on its curve (within a cell: the plate's nearly plane stress once sent
# some far outside the domain).
import os
fields = os.path.join(os.environ.get("TENSORSCOPE_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "..",
                                                                      "shared", "data")), "fields")


def on_curves(out):
    """Largest distance of a transition point (output 1) to its curve, in cells."""
    tp = out.GetOutput(1)
    curves_out = out.GetOutput(0)
    p = vtk_to_numpy(curves_out.GetPoints().GetData())
    off = vtk_to_numpy(curves_out.GetLines().GetOffsetsArray())
    con = vtk_to_numpy(curves_out.GetLines().GetConnectivityArray())
    ids = vtk_to_numpy(tp.GetPointData().GetArray("CurveId"))
    x = vtk_to_numpy(tp.GetPoints().GetData()) if tp.GetNumberOfPoints() else np.zeros((0, 3))
    worst = 0.0
    for k in range(len(x)):
        q = p[con[off[ids[k]]:off[ids[k] + 1]]]
        a, d = q[:-1], np.diff(q, axis=0)
        t = np.clip(((x[k] - a) * d).sum(axis=1) / np.maximum((d * d).sum(axis=1), 1e-300), 0.0, 1.0)
        worst = max(worst, float(np.linalg.norm(a + t[:, None] * d - x[k], axis=1).min()))
    return worst, len(x)


def real(name, producer, array, strain):
    dc = tensorscope.vtkDegenerateCurves()
    # The extraction itself (not its significance): every curve.
    dc.SetMinimumSignificance(0)
    if strain:
        ros = tensorscope.vtkRateOfStrainTensor()
        ros.SetInputConnection(producer.GetOutputPort())
        ros.SetInputArrayToProcess(0, 0, 0, 0, array)
        dc.SetInputConnection(ros.GetOutputPort())
        dc.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
    else:
        dc.SetInputConnection(producer.GetOutputPort())
        dc.SetInputArrayToProcess(0, 0, 0, 0, array)
    dc.Update()
    out = dc.GetOutput()
    data = dc.GetInputDataObject(0, 0)
    b = data.GetBounds()
    h = float(np.linalg.norm([b[1] - b[0], b[3] - b[2], b[5] - b[4]]) / np.cbrt(data.GetNumberOfCells()))
    worst, count = on_curves(dc)
    check(out.GetNumberOfCells() > 0 and field(out, "DanglingEnds") == 0 and count > 0 and worst <= h,
          "%s: %d curves, 0 dangling ends (%d joins, %d fragments, %d spurs, %d duplicate branches removed); "
          "%d transition points, at most %.2g cells from their curve"
          % (name, out.GetNumberOfCells(), field(out, "JoinedGaps"), field(out, "RemovedFragments"),
             field(out, "RemovedSpurs"), field(out, "RemovedDuplicateBranches"), count, worst / h))


for name, cls, n in (("Sullivan", tensorscope.vtkSullivanVortexSource, 64),
                     ("tornado", tensorscope.vtkTornadoSource, 64)):
    src = cls()
    src.SetDimensions(n, n, n)
    dc = tensorscope.vtkDegenerateCurves()
    # The extraction itself (not its significance): every curve.
    dc.SetMinimumSignificance(0)
    ros = tensorscope.vtkRateOfStrainTensor()
    ros.SetInputConnection(src.GetOutputPort())
    dc.SetInputConnection(ros.GetOutputPort())
    dc.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
    dc.Update()
    worst, count = on_curves(dc)
    check(count > 0 and worst <= 0.5 * cell_size(src), "%s: %d transition points, at most %.2g cells from their curve"
          % (name, count, worst / cell_size(src)))
if all(os.path.exists(os.path.join(fields, f)) for f in ("office.binary.vtk", "disk_out_ref.ex2", "notch_stress.vtk")):
    from vtkmodules.vtkIOLegacy import vtkDataSetReader
    from vtkmodules.vtkIOExodus import vtkExodusIIReader
    from vtkmodules.vtkCommonExecutionModel import vtkTrivialProducer
    office = vtkDataSetReader()
    office.SetFileName(os.path.join(fields, "office.binary.vtk"))
    office.ReadAllVectorsOn()
    real("office", office, "vectors", True)
    exodus = vtkExodusIIReader()
    exodus.SetFileName(os.path.join(fields, "disk_out_ref.ex2"))
    exodus.UpdateInformation()
    exodus.SetPointResultArrayStatus("V", 1)
    exodus.Update()
    disk = vtkTrivialProducer()
    disk.SetOutput(exodus.GetOutput().GetBlock(0).GetBlock(0))
    real("disk_out_ref", disk, "V", True)
    notch = vtkDataSetReader()
    notch.SetFileName(os.path.join(fields, "notch_stress.vtk"))
    real("notch", notch, "Nodal Stress", False)
else:
    print("skip real data: not found under", fields)

if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
