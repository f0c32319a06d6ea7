"""Noise robustness of the degenerate curves with the CLI's defaults
(docs/noise.md): the Sullivan vortex, the tornado and the ABC flow at 64^3
with 1%, 5% and 10% Gaussian noise added to the velocity (noise vector RMS
= that fraction of the RMS speed; fixed seeds).

`tensorscope analyze` runs on each noisy volume with its defaults (the
noise floor estimated, the scale chosen automatically, significance >= 3).
The reference is the clean field analysed at the same scale: its curves
that are significant at the noisy run's noise floor (robustness, the median
over the curve, at least 3 times it), i.e. those the noise leaves
distinguishable (a curve weaker than that can be removed by a perturbation
of the noise's size, so no method can tell it from noise), without their
stretches whose own robustness is below that (which the noise can move
freely: the Sullivan vortex's axis lines where they cross its nearly
degenerate disk at z = 1, for one) and without their stretches lying in a
face of the domain (the Sullivan vortex's circles in its symmetry plane
z = 0: robust for the field's mirror continuation, but noise that is not
symmetric pushes stretches of them out of the domain). Recall: the
share of the reference points within one cell of a significant curve of
the noisy run. Extras: significant noisy curves of which less than half
lies within one cell of any clean curve. Required: recall >= 0.9 where
there is a reference, extras <= 5.

Run as a script it prints the table (python3 test_noise_robustness.py
[--table] [flow ...])."""
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

import tensorscope
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter, vtkXMLPolyDataReader

CLI = os.environ.get("TENSORSCOPE_CLI", "tensorscope")
TEMP = os.environ.get("TENSORSCOPE_TEMP", tempfile.gettempdir())
N = 64
SOURCES = {"sullivan": tensorscope.vtkSullivanVortexSource, "tornado": tensorscope.vtkTornadoSource,
           "abc": tensorscope.vtkABCFlowSource}


def clean(name):
    src = SOURCES[name]()
    src.SetDimensions(N, N, N)
    src.Update()
    image = vtkImageData()
    image.DeepCopy(src.GetOutput())
    return image


def with_noise(image, level, seed):
    u = vtk_to_numpy(image.GetPointData().GetArray("Velocity"))
    rms = np.sqrt((u ** 2).sum(axis=1).mean())
    rng = np.random.default_rng(seed)
    noisy = u + rng.normal(0.0, level * rms / np.sqrt(3.0), u.shape)
    out = vtkImageData()
    out.CopyStructure(image)
    a = numpy_to_vtk(np.ascontiguousarray(noisy), deep=1)
    a.SetName("Velocity")
    out.GetPointData().AddArray(a)
    out.GetPointData().SetActiveVectors("Velocity")
    return out


def curves_at(image, width):
    """The clean field's curves at the given scale, every one with its robustness."""
    ros = tensorscope.vtkRateOfStrainTensor()
    ros.SetInputData(image)
    ros.SetInputArrayToProcess(0, 0, 0, 0, "Velocity")
    ros.SetSmoothingWidth(width)
    dc = tensorscope.vtkDegenerateCurves()
    dc.SetInputConnection(ros.GetOutputPort())
    dc.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
    dc.SetMinimumSignificance(0)
    dc.SetMinimumSignalToNoise(0)
    dc.Update()
    return dc.GetOutput()


def lines(poly):
    pts = vtk_to_numpy(poly.GetPoints().GetData()) if poly.GetNumberOfPoints() else np.zeros((0, 3))
    cells = poly.GetLines()
    conn = vtk_to_numpy(cells.GetConnectivityArray())
    off = vtk_to_numpy(cells.GetOffsetsArray())
    return pts, [conn[off[i]:off[i + 1]] for i in range(len(off) - 1)]


def nearest(a, b):
    """For every point of a, the distance to the nearest point of b."""
    if len(b) == 0:
        return np.full(len(a), np.inf)
    out = np.empty(len(a))
    for s in range(0, len(a), 512):
        d = ((a[s:s + 512, None, :] - b[None, :, :]) ** 2).sum(-1)
        out[s:s + 512] = np.sqrt(d.min(axis=1))
    return out


def case(name, level, seed):
    image = clean(name)
    cell = image.GetSpacing()[0]
    path = os.path.join(TEMP, "noise-%s-%g.vti" % (name, level))
    w = vtkXMLImageDataWriter()
    w.SetFileName(path)
    w.SetInputData(with_noise(image, level, seed))
    w.Write()
    out_dir = os.path.join(TEMP, "noise-%s-%g" % (name, level))
    p = subprocess.run([CLI, "--input", path, "--out", out_dir, "--no-picture", "--quiet",
                        "--no-neutral", "--no-traceless", "--no-glyphs"],
                       capture_output=True, text=True, timeout=900)
    if p.returncode != 0:
        sys.exit("FAIL: tensorscope on %s: %s" % (path, p.stderr))
    m = re.search(r"smoothing width ([0-9.]+) cells", p.stdout)
    width = float(m.group(1)) if m else 0.0
    r = vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(out_dir, "degenerate-curves.vtp"))
    r.Update()
    noisy = r.GetOutput()
    floor = noisy.GetFieldData().GetArray("NoiseFloor").GetValue(0)
    npts, nlines = lines(noisy)
    sig = vtk_to_numpy(noisy.GetCellData().GetArray("Significance")) if nlines else np.zeros(0)
    kept = [l for l, s in zip(nlines, sig) if s >= 3.0]
    kept_pts = np.concatenate([npts[l] for l in kept]) if kept else np.zeros((0, 3))
    ref = curves_at(image, width)
    rpts, rlines = lines(ref)
    rob = vtk_to_numpy(ref.GetPointData().GetArray("Robustness")) if rlines else np.zeros(0)
    curve_rob = vtk_to_numpy(ref.GetCellData().GetArray("Robustness")) if rlines else np.zeros(0)
    # Stretches lying in a face of the domain are left out: their robustness
    # is that of the field's mirror continuation (symmetric perturbations),
    # and noise pushes them out of the domain in places.
    lo, hi = np.array(image.GetBounds()[0::2]), np.array(image.GetBounds()[1::2])
    spacing = np.array(image.GetSpacing())
    inside = (np.minimum(rpts - lo, hi - rpts) >= 0.5 * spacing).all(axis=1) if rlines else np.zeros(0, bool)
    chosen = [l[(rob[l] >= 3.0 * floor) & inside[l]] for l, r_ in zip(rlines, curve_rob) if r_ >= 3.0 * floor]
    ref_pts = rpts[np.concatenate(chosen)] if chosen else np.zeros((0, 3))
    recall = float("nan")
    if len(ref_pts):
        recall = float((nearest(ref_pts, kept_pts) <= cell).mean())
    extras = sum(1 for l in kept if (nearest(npts[l], rpts) <= cell).mean() < 0.5)
    return dict(width=width, floor=floor, noisy=len(nlines), significant=len(kept),
                reference=len(ref_pts), clean=len(rpts), recall=recall, extras=extras)


def main(flows):
    failures = []
    print("| flow | noise | width (cells) | noise floor | curves | significant | reference points | recall | extras |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name in flows:
        for k, level in enumerate((0.01, 0.05, 0.1)):
            c = case(name, level, seed=100 + 10 * k + len(name))
            print("| %s | %g%% | %g | %.3g | %d | %d | %d of %d | %s | %d |" % (
                name, 100 * level, c["width"], c["floor"], c["noisy"], c["significant"], c["reference"],
                c["clean"], "-" if np.isnan(c["recall"]) else "%.3f" % c["recall"], c["extras"]), flush=True)
            if c["reference"] and not c["recall"] >= 0.9:
                failures.append("%s %g: recall %.3f < 0.9" % (name, level, c["recall"]))
            if c["extras"] > 5:
                failures.append("%s %g: %d extra significant curves > 5" % (name, level, c["extras"]))
    if failures:
        sys.exit("FAIL: " + "; ".join(failures))


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    main(args or list(SOURCES))
