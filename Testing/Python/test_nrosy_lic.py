"""N-RoSy LIC (thesis 4.1, 4.2) from Python and the CLI.

  filter   vtkNRoSyLIC2D from the `tensorscope` package: a constant 4-RoSy
           gives mean 0.5; contrast correction with factor 1 restores the
           standard deviation of the member images (eq. 4.3) within 5%;
           N = 1 equals the naive method (plain vector LIC); bad input (zero
           field, N <= 0, missing array, non-planar mesh) gives an error
           naming the problem and an empty output.
  cli      `tensorscope lic -s 256 -k 16` writes the Fig. 4.1 picture equal
           to Testing/Data/Baseline/TestNRoSyLICPlanar4RoSy.png (the C++
           regression test's baseline); bad options exit with code 2.
"""
import os
import subprocess
import sys

import numpy as np
import tensorscope
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkImageData, vtkPolyData
from vtkmodules.vtkIOImage import vtkPNGReader

FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)
        print("FAIL: " + message)


class Errors:
    def __init__(self, obj):
        self.messages = []

        @calldata_type(VTK_STRING)
        def on_error(caller, event, calldata):
            self.messages.append(str(calldata))

        self.callback = on_error
        obj.AddObserver(vtkCommand.ErrorEvent, on_error)
        obj.GetExecutive().AddObserver(vtkCommand.ErrorEvent, on_error)

    def has(self, text):
        return any(text in m for m in self.messages)


def image(member, name="member"):
    h, w = member.shape[:2]
    img = vtkImageData()
    img.SetDimensions(w, h, 1)
    a = numpy_to_vtk(np.ascontiguousarray(member.reshape(-1, member.shape[-1])), deep=True)
    a.SetName(name)
    img.GetPointData().AddArray(a)
    return img


def run(data, order, **props):
    lic = tensorscope.vtkNRoSyLIC2D()
    errors = Errors(lic)
    lic.SetInputData(data)
    lic.SetOrder(order)
    for k, v in props.items():
        getattr(lic, "Set" + k)(v)
    ok = lic.GetExecutive().Update()
    return lic, ok, errors


def filter_tests():
    size = 128
    angle = 0.3
    const = np.zeros((size, size, 3))
    const[..., 0], const[..., 1] = np.cos(angle), np.sin(angle)
    lic, ok, _ = run(image(const), 4, KernelLength=40.0, ContrastCorrection=False, OutputIntermediates=True)
    check(ok == 1, "constant field: update failed")
    pd = lic.GetOutput().GetPointData()
    inner = lambda name: vtk_to_numpy(pd.GetArray(name)).reshape(size, size)[20:-20, 20:-20]
    final = inner("LIC")
    check(abs(final.mean() - 0.5) < 0.01, "mean %.4f, expected 0.5" % final.mean())
    member_std = 0.5 * (inner("I0").std() + inner("I1").std())
    check(abs(inner("I").std() * np.sqrt(2) / member_std - 1) < 0.1,
          "blending 2 images: std ratio %.3f" % (inner("I").std() * np.sqrt(2) / member_std))
    lic, ok, _ = run(image(const), 4, KernelLength=40.0, ContrastEnhancement=1.0)
    corrected = vtk_to_numpy(lic.GetOutput().GetPointData().GetArray("LIC")).reshape(size, size)[20:-20, 20:-20]
    check(abs(corrected.std() / member_std - 1) < 0.05, "corrected std ratio %.3f" % (corrected.std() / member_std))

    # N = 1: our method and the naive one are the same vector LIC.
    ys, xs = np.mgrid[0:64, 0:64].astype(float)
    circ = np.zeros((64, 64, 3))
    circ[..., 0], circ[..., 1] = -(ys - 30.3), xs - 31.6
    a, _, _ = run(image(circ), 1, ContrastCorrection=False)
    b, _, _ = run(image(circ), 1, ContrastCorrection=False, Naive=True)
    da = vtk_to_numpy(a.GetOutput().GetPointData().GetArray("LIC"))
    db = vtk_to_numpy(b.GetOutput().GetPointData().GetArray("LIC"))
    check(np.abs(da - db).mean() < 0.01, "N=1 ours vs naive: mean difference %.4f" % np.abs(da - db).mean())

    # Bad input.
    for what, data, order, text in (
            ("zero field", image(np.zeros((16, 16, 3))), 4, "zero everywhere"),
            ("N = 0", image(const[:16, :16]), 0, "order N is not set"),
            ("N < 0", image(const[:16, :16]), -3, "must be positive"),
            ("missing array", vtkImageData(), 4, "N-RoSy LIC")):
        lic, ok, errors = run(data, order)
        check(ok == 0, "%s: update succeeded" % what)
        check(errors.has(text), "%s: messages %s" % (what, errors.messages))
        check(lic.GetOutput().GetNumberOfPoints() == 0, "%s: output not empty" % what)
    mesh = vtkPolyData()
    pts = vtkPoints()
    for p in ((0, 0, 0), (1, 0, 0), (0, 1, 0.5)):
        pts.InsertNextPoint(p)
    cells = vtkCellArray()
    cells.InsertNextCell(3, (0, 1, 2))
    mesh.SetPoints(pts)
    mesh.SetPolys(cells)
    arr = numpy_to_vtk(np.ones((3, 3)), deep=True)
    arr.SetName("member")
    mesh.GetPointData().AddArray(arr)
    lic, ok, errors = run(mesh, 4, Resolution=16)
    check(ok == 0 and errors.has("not planar"), "non-planar mesh: %s" % errors.messages)


def cli_tests():
    cli = os.environ["TENSORSCOPE_CLI"]
    temp = os.environ["TENSORSCOPE_TEMP"]
    baseline = os.path.join(os.environ["TENSORSCOPE_BASELINE"], "TestNRoSyLICPlanar4RoSy.png")
    out = os.path.join(temp, "cli-nrosy-lic.png")
    if os.path.exists(out):
        os.remove(out)
    r = subprocess.run([cli, "lic", "-s", "256", "-k", "16", "-o", out], capture_output=True, text=True)
    check(r.returncode == 0, "tensorscope lic failed: %s %s" % (r.stdout, r.stderr))
    check(os.path.exists(out), "no picture written")
    if os.path.exists(out):
        def read(path):
            reader = vtkPNGReader()
            reader.SetFileName(path)
            reader.Update()
            img = reader.GetOutput()
            return vtk_to_numpy(img.GetPointData().GetScalars()).astype(int), img.GetDimensions()
        got, dims = read(out)
        want, wdims = read(baseline)
        check(dims == wdims, "picture %s, baseline %s" % (dims, wdims))
        if dims == wdims:
            diff = np.abs(got - want)
            check(diff.mean() < 1.0 and (diff > 40).mean() < 0.005,
                  "picture differs from the baseline: mean %.3f" % diff.mean())
        # Colours of the overlay: yellow and cyan pixels exist.
        yellow = np.all(got == [255, 255, 0], axis=1).sum()
        cyan = np.all(got == [0, 255, 255], axis=1).sum()
        check(yellow > 50 and cyan > 30, "overlay: %d yellow, %d cyan pixels" % (yellow, cyan))
    for args, what in ((["lic", "--order", "-2"], "N < 0"), (["lic", "--bogus"], "unknown option"),
                       (["lic", "-k"], "missing number")):
        r = subprocess.run([cli] + args + ["-o", os.path.join(temp, "bad.png")], capture_output=True, text=True)
        check(r.returncode == 2, "%s: exit code %d (%s)" % (what, r.returncode, r.stderr))
    r = subprocess.run([cli, "lic", "-i", os.path.join(temp, "does-not-exist.vti")], capture_output=True, text=True)
    check(r.returncode == 1 and "no such file" in r.stderr, "missing input: %d %s" % (r.returncode, r.stderr))


def cli_surface_tests():
    """tensorscope lic --surface: the GPU mapper's picture of the cube's
    natural 4-RoSy (8 singularities of index 1/4) and of the torus' twisting
    field (none): the PNG exists, has the requested size, the surface carries
    a LIC texture (spread of gray values), the cube shows yellow (positive)
    singularities and red separatrices and no cyan, the torus no overlay; the
    cube against the baseline TestCLINRoSySurfaceLICCube4.png; bad usage."""
    import shutil
    from vtkmodules.vtkImagingCore import vtkImageDifference
    cli = os.environ["TENSORSCOPE_CLI"]
    temp = os.environ["TENSORSCOPE_TEMP"]
    baseline_name = "TestCLINRoSySurfaceLICCube4.png"

    def read(path):
        reader = vtkPNGReader()
        reader.SetFileName(path)
        reader.Update()
        img = reader.GetOutput()
        return img, vtk_to_numpy(img.GetPointData().GetScalars()).astype(int), img.GetDimensions()

    for mesh, size, extra in (("cube", 320, []), ("torus", 256, ["--elevation", "50", "--zoom", "1.3"])):
        out = os.path.join(temp, "cli-nrosy-surface-lic-%s.png" % mesh)
        if os.path.exists(out):
            os.remove(out)
        r = subprocess.run([cli, "lic", "--surface", mesh, "-s", str(size), "-o", out] + extra,
                           capture_output=True, text=True)
        print(r.stdout.strip())
        check(r.returncode == 0, "tensorscope lic --surface %s failed: %s %s" % (mesh, r.stdout, r.stderr))
        check(os.path.exists(out), "%s: no picture written" % mesh)
        if not os.path.exists(out):
            continue
        img, rgb, dims = read(out)
        check(dims == (size, size, 1), "%s: picture %s, not %d x %d" % (mesh, dims, size, size))
        check("4 LIC passes" in r.stdout and "M = 2" in r.stdout, "%s: M = 2, 4 LIC passes: %s" % (mesh, r.stdout))
        rgb = rgb[:, :3]
        background = np.all(np.abs(rgb - [26, 26, 31]) <= 2, axis=1)
        gray = rgb[(rgb[:, 0] == rgb[:, 1]) & (rgb[:, 1] == rgb[:, 2]) & ~background][:, 0]
        check(1.0 - background.mean() > 0.2 and gray.std() > 20,
              "%s: LIC texture (coverage %.2f, gray std %.1f)" % (mesh, 1.0 - background.mean(), gray.std()))
        yellow = ((rgb[:, 0] > 150) & (rgb[:, 1] > 150) & (rgb[:, 2] < 60)).sum()
        cyan = ((rgb[:, 0] < 60) & (rgb[:, 1] > 150) & (rgb[:, 2] > 150)).sum()
        red = ((rgb[:, 0] > 150) & (rgb[:, 1] < 60) & (rgb[:, 2] < 60)).sum()
        print("%s: %d yellow, %d cyan, %d red pixels" % (mesh, yellow, cyan, red))
        if mesh == "cube":
            check("singularities +8 -0" in r.stdout, "cube: 8 positive singularities: %s" % r.stdout)
            check(yellow > 50 and red > 100 and cyan == 0, "cube overlays: %d yellow, %d red, %d cyan pixels"
                  % (yellow, red, cyan))
            baseline = os.path.join(os.environ["TENSORSCOPE_BASELINE"], baseline_name)
            if check(os.path.exists(baseline), "no baseline %s (candidate %s)" % (baseline, out)):
                diff = vtkImageDifference()
                diff.SetInputData(img)
                diff.SetImageData(read(baseline)[0])
                diff.Update()
                error = diff.GetThresholdedError()
                print("cube: thresholded image difference %g" % error)
                if not check(error <= 10.0, "cube picture differs from %s by %g" % (baseline_name, error)):
                    shutil.copy(out, os.path.join(temp, baseline_name.replace(".png", "-failed.png")))
        else:
            check("singularities +0 -0" in r.stdout, "torus: no singularity: %s" % r.stdout)
            check(yellow + cyan + red == 0, "torus: no overlay pixels")
    for args, what, code in ((["--order", "-2"], "N < 0", 2), (["--zoom", "0"], "zoom 0", 2),
                             (["--fast"], "--fast", 2), (["-a", "nothing"], "missing array", 1)):
        r = subprocess.run([cli, "lic", "--surface", "cube", "-s", "64"] + args + ["-o", os.path.join(temp, "bad.png")],
                           capture_output=True, text=True)
        check(r.returncode == code, "--surface %s: exit code %d, not %d (%s)" % (what, r.returncode, code, r.stderr))
    r = subprocess.run([cli, "lic", "--surface", os.path.join(temp, "does-not-exist.vtp")], capture_output=True, text=True)
    check(r.returncode == 1 and "no such file" in r.stderr, "missing mesh: %d %s" % (r.returncode, r.stderr))


mode = sys.argv[1] if len(sys.argv) > 1 else "filter"
{"filter": filter_tests, "cli": cli_tests, "cli-surface": cli_surface_tests}[mode]()
if FAILURES:
    print("%d failures" % len(FAILURES))
    sys.exit(1)
print("all checks passed")
