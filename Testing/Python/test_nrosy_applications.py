"""N-RoSy design applications (thesis 3.5) from Python: regression images
against Testing/Data/Baseline (the new image is left in TENSORSCOPE_TEMP on a
mismatch), all on procedural meshes (vtkNRoSyMeshSource). Needs an X server.

  hatching   the principal cross field of a torus (vtkCurvatureTensor,
             N = 4) hatched by vtkNRoSyHatching: both families present,
             cross hatches only where the tone is below CrossThreshold;
             TestNRoSyHatchingTorus.png.
  remeshing  vtkNRoSyRemeshingLines on the geometry-aware 4-RoSy of the two
             rounded cubes of Fig. 3.4: separatrices of every singularity,
             every line ends at a singularity, the boundary or a separation
             stop; TestNRoSyRemeshingTwoCubes.png.
  geometry   the geometry-aware 4-RoSy of the genus-2 surface: evenly spaced
             streamlines and singularities (index sum 4 chi = -8);
             TestNRoSyGeometryAwareGenus2.png.
  cli        `tensorscope rosy-design --hatching / --remeshing --picture`:
             files written, counts printed, bad options refused.
"""
import os
import shutil
import subprocess
import sys

import tensorscope
from tensorscope.nrosy_pictures import render_hatching, render_lines

SKIP = 125
failures = []
M = tensorscope.vtkNRoSyMeshSource


def check(cond, message):
    if not cond:
        failures.append(message)
        print("FAIL:", message)


def mesh(kind, resolution):
    s = M()
    s.SetMeshType(kind)
    s.SetResolution(resolution)
    s.Update()
    return s


def singularities(port):
    s = tensorscope.vtkNRoSySingularities()
    s.SetInputConnection(port)
    s.SetInputArrayToProcess(0, 0, 0, 0, "RoSyField")
    s.Update()
    return s.GetOutput()


def compare(path, name):
    from vtkmodules.vtkImagingCore import vtkImageDifference
    from vtkmodules.vtkIOImage import vtkPNGReader
    baseline = os.path.join(os.environ["TENSORSCOPE_BASELINE"], name)
    if not os.path.exists(baseline):
        check(False, "no baseline %s; candidate %s" % (baseline, path))
        return

    def read(p):
        r = vtkPNGReader()
        r.SetFileName(p)
        r.Update()
        return r.GetOutput()

    diff = vtkImageDifference()
    diff.SetInputData(read(path))
    diff.SetImageData(read(baseline))
    diff.Update()
    error = diff.GetThresholdedError()
    print("%s: thresholded image difference %g" % (name, error))
    if error > 10.0:
        kept = os.path.join(os.environ["TENSORSCOPE_TEMP"], name.replace(".png", "-failed.png"))
        shutil.copy(path, kept)
        check(False, "%s differs from its baseline by %g; see %s" % (name, error, kept))


def out_png(name):
    return os.path.join(os.environ["TENSORSCOPE_TEMP"], name)


def hatching():
    torus = mesh(M.TORUS, 10)
    curv = tensorscope.vtkCurvatureTensor()
    curv.SetInputConnection(torus.GetOutputPort())
    curv.SetOutputRoSyOrder(4)
    hatch = tensorscope.vtkNRoSyHatching()
    hatch.SetInputConnection(curv.GetOutputPort())
    hatch.SetInputArrayToProcess(0, 0, 0, 0, "RoSyField")
    light = (1.0, -0.6, 1.2)
    hatch.SetLightDirection(*light)
    hatch.SetMinimumSeparation(0.006)
    hatch.SetMaximumSeparation(0.03)
    hatch.Update()
    out = hatch.GetOutput()
    fam = out.GetCellData().GetArray("Family")
    tone = out.GetCellData().GetArray("MeanTone")
    counts = [0, 0]
    for c in range(out.GetNumberOfCells()):
        f = int(fam.GetTuple1(c))
        counts[f] += 1
        if f == 1:
            check(tone.GetTuple1(c) < hatch.GetCrossThreshold(), "cross hatch %d in the light (%g)" % (c, tone.GetTuple1(c)))
    print("hatches %d, cross hatches %d" % tuple(counts))
    check(counts[0] > 50 and counts[1] > 5, "hatching: families %s" % counts)
    compare(render_hatching(curv.GetOutput(), out, out_png("TestNRoSyHatchingTorus.png"), light=light, zoom=1.45),
            "TestNRoSyHatchingTorus.png")


def geometry_aware(kind, resolution):
    """The geometry-aware 4-RoSy of a procedural mesh (and its source, which
    the caller must keep: a pipeline connection does not keep it alive)."""
    src = mesh(kind, resolution)
    g = tensorscope.vtkGeometryAwareNRoSy()
    g.SetInputConnection(src.GetOutputPort())
    g.SetOrder(4)
    g.Update()
    return g, src


def remeshing():
    g, src = geometry_aware(M.TWO_CUBES, 3)
    r = tensorscope.vtkNRoSyRemeshingLines()
    r.SetInputConnection(g.GetOutputPort())
    r.SetInputArrayToProcess(0, 0, 0, 0, "RoSyField")
    r.SetSeparationDistance(0.035)
    r.Update()
    out = r.GetOutput()
    s = singularities(g.GetOutputPort())
    ns = s.GetNumberOfPoints()
    check(int(out.GetFieldData().GetArray("NumberOfSingularities").GetTuple1(0)) == ns, "singularity count")
    sid = out.GetCellData().GetArray("SingularityId")
    per = [0] * ns
    ends = [0] * 5
    for c in range(out.GetNumberOfCells()):
        if sid.GetTuple1(c) >= 0:
            per[int(sid.GetTuple1(c))] += 1
        for a in ("StartEnd", "EndEnd"):
            ends[int(out.GetCellData().GetArray(a).GetTuple1(c))] += 1
    print("lines %d, singularities %d, separatrices per singularity %s, ends %s" % (
        out.GetNumberOfCells(), ns, per, ends))
    check(ns > 0 and min(per) >= 1, "a singularity without separatrices: %s" % per)
    check(ends[3] == 0 and ends[4] == 0, "ends other than singularity / boundary / separation: %s" % ends)
    compare(render_lines(g.GetOutput(), out, out_png("TestNRoSyRemeshingTwoCubes.png"), singularities=s,
                         view=(1.2, -3.0, 2.2), zoom=1.2), "TestNRoSyRemeshingTwoCubes.png")


def geometry():
    g, src = geometry_aware(M.GENUS2, 3)
    s = singularities(g.GetOutputPort())
    total = s.GetFieldData().GetArray("IndexNumeratorSum").GetTuple1(0)
    check(total == -8, "genus 2: index numerators sum to %g, expected 4 chi = -8" % total)
    lines = tensorscope.vtkNRoSyStreamlines()
    lines.SetInputConnection(g.GetOutputPort())
    lines.SetInputArrayToProcess(0, 0, 0, 0, "RoSyField")
    lines.SetSeparationDistance(0.025)
    lines.Update()
    print("genus 2: %d singularities, %d streamlines" % (s.GetNumberOfPoints(), lines.GetOutput().GetNumberOfCells()))
    compare(render_lines(g.GetOutput(), lines.GetOutput(), out_png("TestNRoSyGeometryAwareGenus2.png"),
                         singularities=s, view=(0.8, -2.0, 3.2),
                         zoom=1.3),
            "TestNRoSyGeometryAwareGenus2.png")


def cli():
    exe = os.environ.get("TENSORSCOPE_CLI")
    if not exe:
        sys.exit(SKIP)
    d = os.path.join(os.environ["TENSORSCOPE_TEMP"], "rosy-design-apps")
    os.makedirs(d, exist_ok=True)
    hatch, pic = os.path.join(d, "h.vtp"), os.path.join(d, "h.png")
    r = subprocess.run([exe, "rosy-design", "--mesh", "torus", "--method", "curvature", "--order", "4",
                        "--output", os.path.join(d, "f.vtp"), "--hatching", "--light", "1,-0.6,1.2",
                        "--lines", hatch, "--picture", pic], capture_output=True, text=True)
    print(r.stdout, r.stderr)
    check(r.returncode == 0, "hatching: exit code %d" % r.returncode)
    check("hatch strokes:" in r.stdout and os.path.exists(hatch) and os.path.exists(pic), "hatching: output missing")
    lines = os.path.join(d, "r.vtp")
    r = subprocess.run([exe, "rosy-design", "--mesh", "two-cubes", "--order", "4", "--output",
                        os.path.join(d, "g.vtp"), "--remeshing", "--separation", "0.05", "--lines", lines,
                        "--picture", os.path.join(d, "r.png")], capture_output=True, text=True)
    print(r.stdout, r.stderr)
    check(r.returncode == 0, "remeshing: exit code %d" % r.returncode)
    check("remeshing lines:" in r.stdout and os.path.exists(lines), "remeshing: output missing")
    for bad, message in ((["--hatching", "--remeshing"], "exclude each other"),
                         (["--hatching", "--order", "6"], "--order 2 or 4"),
                         (["--picture", "x.png"], "needs --hatching or --remeshing"),
                         (["--hatching", "--light", "1,2"], "X,Y,Z")):
        r = subprocess.run([exe, "rosy-design"] + bad, capture_output=True, text=True)
        check(r.returncode == 2 and message in r.stderr, "%s not refused (%s)" % (bad, r.stderr))


if __name__ == "__main__":
    mode = sys.argv[1] if len(sys.argv) > 1 else "hatching"
    {"hatching": hatching, "remeshing": remeshing, "geometry": geometry, "cli": cli}[mode]()
    if failures:
        print("%d failure(s)" % len(failures))
        sys.exit(1)
    print("OK")
