"""N-RoSy field design on surfaces (issue #8), from Python.

  relaxation  a 4-RoSy relaxed on a sphere from one direction and a +1/-1
              pair of singular elements: constraint reproduced, singularity
              indices sum to chi = 2; the pair is then cancelled with
              vtkNRoSyTopologyEditor (two singularities fewer, sum still 2).
  cli         the same design from `tensorscope rosy-design --method relax`
              (--constraint, --singular-element), then --cancel (Conley and
              rings regions) and --move: two singularities fewer / the same
              number with one at the target, sum still 2; a refused edit
              exits with 3 and writes the field unchanged, bit for bit; bad
              options exit with 2.
  geometry    vtkGeometryAwareNRoSy on ../shared/data/meshes/bumpy.off
              (N = 4 and 6): fewer singularities than the initial field,
              none closer than d_sing, index sum = chi. Skips (125) without
              the data.
"""
import math
import os
import subprocess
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
    """The singularities' positions and their index sum."""
    s = tensorscope.vtkNRoSySingularities()
    s.SetInputData(data)
    s.SetInputArrayToProcess(0, 0, 0, 0, "RoSyField")
    s.SetOrder(n)
    s.Update()
    out = s.GetOutput()
    return [out.GetPoint(i) for i in range(out.GetNumberOfPoints())], field_value(out, "IndexSum")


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
    points, total = singularities(out, 4)
    count = len(points)
    check(abs(total - 2.0) < 1e-12, "relaxation: index sum %s != 2" % total)

    edit = tensorscope.vtkNRoSyTopologyEditor()
    edit.SetInputData(out)
    edit.SetInputArrayToProcess(0, 0, 0, 0, "RoSyField")
    edit.SelectByPositionOn()
    edit.SetPositionA(0, 0, 1)
    edit.SetPositionB(0.35 * r, 0, r)
    edit.Update()
    check(field_value(edit.GetOutput(), "EditSucceeded") == 1, "cancellation failed")
    points2, total2 = singularities(edit.GetOutput(), 4)
    count2 = len(points2)
    check(count2 == count - 2, "cancellation: %d -> %d singularities" % (count, count2))
    check(abs(total2 - 2.0) < 1e-12, "cancellation: index sum %s != 2" % total2)


def read_vtp(path):
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def cli():
    exe = os.environ.get("TENSORSCOPE_CLI")
    if not exe:
        sys.exit(SKIP)
    d = os.path.join(os.environ["TENSORSCOPE_TEMP"], "rosy-design-edit")
    os.makedirs(d, exist_ok=True)
    r = 1.0 / math.hypot(0.35, 1.0)
    plus, minus = (0.0, 0.0, 1.0), (0.35 * r, 0.0, r)
    fmt = lambda *v: ",".join("%.17g" % x for x in v)
    design = ["rosy-design", "--method", "relax", "--order", "4", "--constraint", "0,0,-1,1,0,0",
              "--singular-element", fmt(*plus, 1), "--singular-element", fmt(*minus, -1)]

    def tool(*extra):
        p = subprocess.run([exe, *design, *extra], capture_output=True, text=True, timeout=600)
        print(p.stdout, p.stderr)
        return p

    # The relaxed field: the constraint reproduced (south pole, direction x
    # up to a quarter turn), index sum chi = 2.
    base = os.path.join(d, "relaxed.vtp")
    p = tool("--output", base)
    check(p.returncode == 0 and os.path.exists(base), "relax: exit code %d" % p.returncode)
    field = read_vtp(base)
    south = min(range(field.GetNumberOfPoints()), key=lambda i: field.GetPoint(i)[2])
    x = field.GetPointData().GetArray("RoSyField").GetTuple3(south)
    check(abs(math.remainder(math.atan2(x[1], x[0]), math.pi / 2)) < 1e-9, "relax: constraint not reproduced")
    points, total = singularities(field, 4)
    check(abs(total - 2.0) < 1e-12, "relax: index sum %s != 2" % total)
    count = len(points)

    # Cancellation, with each region.
    for region, name in (("conley", "Conley"), ("rings", "Rings")):
        out = os.path.join(d, "cancel-%s.vtp" % region)
        p = tool("--cancel", fmt(*plus, *minus), "--edit-region", region, "--output", out)
        check(p.returncode == 0 and "cancellation: done (region %s" % name in p.stdout,
              "cancel %s: exit code %d" % (region, p.returncode))
        edited, total = singularities(read_vtp(out), 4)
        check(len(edited) == count - 2 and abs(total - 2.0) < 1e-12,
              "cancel %s: %d -> %d singularities, sum %s" % (region, count, len(edited), total))

    # Move the +1/4 singularity to a target 0.3 away: as many singularities,
    # one of them within a triangle or so of the target (mean edge of this
    # sphere about 0.05).
    target = (0.0, 0.3, math.sqrt(1 - 0.09))
    out = os.path.join(d, "move.vtp")
    p = tool("--move", fmt(*plus, *target), "--output", out)
    check(p.returncode == 0 and "move: done" in p.stdout, "move: exit code %d" % p.returncode)
    moved, total = singularities(read_vtp(out), 4)
    nearest = min(math.dist(q, target) for q in moved) if moved else 1e9
    check(len(moved) == count and abs(total - 2.0) < 1e-12 and nearest < 0.1,
          "move: %d -> %d singularities, nearest to the target %.3f" % (count, len(moved), nearest))

    # A refused edit: both points pick +1/4 singularities; the field is written unchanged.
    out = os.path.join(d, "refused.vtp")
    p = tool("--cancel", fmt(*plus, 0, 0, -1), "--edit-region", "conley", "--output", out)
    check(p.returncode == 3 and "refused, field unchanged" in p.stdout, "refused edit: exit code %d" % p.returncode)
    a = field.GetPointData().GetArray("RoSyField")
    b = read_vtp(out).GetPointData().GetArray("RoSyField")
    check(b is not None and all(a.GetTuple3(i) == b.GetTuple3(i) for i in range(a.GetNumberOfTuples())),
          "refused edit: field changed")

    # Bad options.
    for bad, message in ((["--method", "relax"], "needs at least one --constraint"),
                         (["--constraint", "1,2,3"], "X,Y,Z,DX,DY,DZ"),
                         (["--method", "relax", "--singular-element", "0,0,1,0.5"], "non-zero integer K"),
                         (["--constraint", "0,0,1,1,0,0"], "need --method relax"),
                         (["--method", "relax", "--constraint", "0,0,1,1,0,0", "--cancel", "0,0,1,0,0,1",
                           "--move", "0,0,1,0,1,0"], "exclude each other"),
                         (["--method", "relax", "--constraint", "0,0,1,1,0,0", "--edit-region", "disk"],
                          "conley, rings or auto"),
                         (["--curvature-smoothing", "-1"], "integer K in [0, 1000]"),
                         (["--curvature-smoothing", "2x"], "integer K in [0, 1000]"),
                         (["--method", "relax", "--constraint", "0,0,1,1,0,0", "--curvature-smoothing", "1"],
                          "needs --method geometry or curvature")):
        p = subprocess.run([exe, "rosy-design"] + bad, capture_output=True, text=True)
        check(p.returncode == 2 and message in p.stderr, "%s not refused (%s)" % (bad, p.stderr))
    # A constraint normal to the surface is refused by the filter.
    p = subprocess.run([exe, "rosy-design", "--method", "relax", "--constraint", "0,0,1,0,0,1", "--output",
                        os.path.join(d, "normal.vtp")], capture_output=True, text=True)
    check(p.returncode == 1 and "normal to the surface" in p.stderr, "normal constraint not refused")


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
    elif what == "cli":
        cli()
    elif what == "geometry":
        code = geometry()
    if failures:
        sys.exit(1)
    sys.exit(code)
