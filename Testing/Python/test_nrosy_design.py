"""N-RoSy field design on surfaces (issue #8), from Python.

  relaxation  a 4-RoSy relaxed on a sphere from one direction and a +1/-1
              pair of singular elements: constraint reproduced, singularity
              indices sum to chi = 2; the pair is then cancelled with
              vtkNRoSyTopologyEditor (two singularities fewer, sum still 2).
  geometry    vtkGeometryAwareNRoSy on ../shared/data/meshes/bumpy.off
              (N = 4 and 6): fewer singularities than the initial field,
              none closer than d_sing, index sum = chi. Skips (125) without
              the data.
"""
import math
import os
import sys

import tensorscope
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray

SKIP = 125
failures = []


def check(cond, message):
    if not cond:
        failures.append(message)
        print("FAIL:", message)


def field_value(data, name):
    a = data.GetFieldData().GetArray(name)
    return a.GetTuple1(0) if a else None


def singularities(data, n):
    s = tensorscope.vtkNRoSySingularities()
    s.SetInputData(data)
    s.SetInputArrayToProcess(0, 0, 0, 0, "RoSyField")
    s.SetOrder(n)
    s.Update()
    out = s.GetOutput()
    return out.GetNumberOfPoints(), field_value(out, "IndexSum")


def relaxation():
    src = tensorscope.vtkNRoSyMeshSource()
    src.SetMeshType(tensorscope.vtkNRoSyMeshSource.SPHERE)
    src.SetResolution(4)
    src.Update()
    sphere = src.GetOutput()
    npts = sphere.GetNumberOfPoints()
    mask = vtkIntArray()
    mask.SetName("ConstraintMask")
    mask.SetNumberOfTuples(npts)
    mask.Fill(0)
    vec = vtkDoubleArray()
    vec.SetName("ConstraintVectors")
    vec.SetNumberOfComponents(3)
    vec.SetNumberOfTuples(npts)
    vec.Fill(0.0)
    # The vertex nearest the south pole, direction x.
    south = min(range(npts), key=lambda i: sphere.GetPoint(i)[2])
    mask.SetValue(south, 1)
    vec.SetTuple3(south, 1.0, 0.0, 0.0)
    sphere.GetPointData().AddArray(mask)
    sphere.GetPointData().AddArray(vec)

    def nearest_triangle(p):
        best, bd = -1, 1e300
        for c in range(sphere.GetNumberOfCells()):
            ids = sphere.GetCell(c).GetPointIds()
            q = [sum(sphere.GetPoint(ids.GetId(k))[j] for k in range(3)) / 3 for j in range(3)]
            d = sum((q[j] - p[j]) ** 2 for j in range(3))
            if d < bd:
                best, bd = c, d
        return best

    r = 1.0 / math.hypot(0.35, 1.0)
    relax = tensorscope.vtkNRoSyRelaxation()
    relax.SetInputData(sphere)
    relax.SetOrder(4)
    relax.AddSingularElement(nearest_triangle((0, 0, 1)), 1, 0.0)
    relax.AddSingularElement(nearest_triangle((0.35 * r, 0, r)), -1, 0.0)
    relax.Update()
    out = relax.GetOutput()
    f = out.GetPointData().GetArray("RoSyField")
    check(f is not None, "relaxation: no RoSyField")
    x = f.GetTuple3(south)
    angle = math.atan2(x[1], x[0])
    check(abs(math.remainder(angle, math.pi / 2)) < 1e-9, "relaxation: constraint not reproduced (%g)" % angle)
    count, total = singularities(out, 4)
    check(abs(total - 2.0) < 1e-12, "relaxation: index sum %s != 2" % total)

    edit = tensorscope.vtkNRoSyTopologyEditor()
    edit.SetInputData(out)
    edit.SetInputArrayToProcess(0, 0, 0, 0, "RoSyField")
    edit.SelectByPositionOn()
    edit.SetPositionA(0, 0, 1)
    edit.SetPositionB(0.35 * r, 0, r)
    edit.Update()
    check(field_value(edit.GetOutput(), "EditSucceeded") == 1, "cancellation failed")
    count2, total2 = singularities(edit.GetOutput(), 4)
    check(count2 == count - 2, "cancellation: %d -> %d singularities" % (count, count2))
    check(abs(total2 - 2.0) < 1e-12, "cancellation: index sum %s != 2" % total2)


def geometry():
    data = os.environ.get("TENSORSCOPE_DATA", "")
    path = os.path.join(data, "meshes", "bumpy.off")
    if not data or not os.path.exists(path):
        print("skip: no", path)
        return SKIP
    if True:  # a minimal .off reader (triangles only)
        from vtkmodules.vtkCommonCore import vtkPoints
        from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
        with open(path) as fh:
            tokens = fh.read().split()
        nv, nf = int(tokens[1]), int(tokens[2])
        pts = vtkPoints()
        pos = 4
        for _ in range(nv):
            pts.InsertNextPoint(float(tokens[pos]), float(tokens[pos + 1]), float(tokens[pos + 2]))
            pos += 3
        tris = vtkCellArray()
        for _ in range(nf):
            tris.InsertNextCell(3, [int(tokens[pos + 1]), int(tokens[pos + 2]), int(tokens[pos + 3])])
            pos += 4
        mesh = vtkPolyData()
        mesh.SetPoints(pts)
        mesh.SetPolys(tris)
    for n in (4, 6):
        g = tensorscope.vtkGeometryAwareNRoSy()
        g.SetInputData(mesh)
        g.SetOrder(n)
        g.Update()
        out = g.GetOutput()
        init = field_value(out, "InitialSingularities")
        fin = field_value(out, "FinalSingularities")
        check(fin < init, "N=%d: %s singularities, not fewer than %s" % (n, fin, init))
        check(field_value(out, "MinimumSingularityDistance") >= field_value(out, "SingularityDistance"),
              "N=%d: singularities closer than d_sing" % n)
        _, total = singularities(out, n)
        check(abs(total - 2.0) < 1e-12, "N=%d: index sum %s != chi" % (n, total))
        check(1 <= field_value(out, "Rounds") <= g.GetMaximumRounds(),
              "N=%d: %s clustering rounds" % (n, field_value(out, "Rounds")))
        check(field_value(out, "UsedGlobalSolve") == 0, "N=%d: global fallback without asking" % n)
    # One round only: the distance criterion may be missed, never the index sum.
    g = tensorscope.vtkGeometryAwareNRoSy()
    g.SetInputData(mesh)
    g.SetMaximumRounds(1)
    g.SetAlignmentWeight(0.0)
    g.Update()
    out = g.GetOutput()
    check(field_value(out, "Rounds") <= 1 and field_value(out, "AlignmentWeight") == 0.0,
          "MaximumRounds 1 / AlignmentWeight 0 not honoured")
    _, total = singularities(out, 4)
    check(abs(total - 2.0) < 1e-12, "one round: index sum %s != chi" % total)
    return 0


if __name__ == "__main__":
    what = sys.argv[1] if len(sys.argv) > 1 else "relaxation"
    code = 0
    if what == "relaxation":
        relaxation()
    elif what == "geometry":
        code = geometry()
    if failures:
        sys.exit(1)
    sys.exit(code)
