"""What the scale does to the degenerate curves of clean analytic flows
(docs/noise.md#scale): the Sullivan vortex, the tornado and the ABC flow at
64^3, without noise, analysed at the widths 0.5, 1 and 2 cells
(vtkRateOfStrainTensor SmoothingWidth) against the native gradient (width 0).

Smoothing changes the tensor field by some local amount (the spectral norm
of the change of the deviator, the largest within the robustness radius of
4 cells around a point); a curve point whose robustness exceeds it cannot
be removed by that change (tsCurveSignificance.h: no perturbation smaller
than the robustness removes the curve from the disc of its radius), so it
must stay, and should stay close: the share of those points of the native
curves within one cell of a curve at the scale (protected recall) must be
>= 0.98 for every flow and width. The curves of
the Sullivan vortex and the ABC flow, smooth on the scale of a few cells,
must stay within a cell altogether (recall of all their points >= 0.99),
the Sullivan vortex's degenerate circles in its symmetry plane z = 0 (the
domain's boundary) included; the tornado's fine structure, weaker than the
change, may go.

Run as a script it prints the table (python3 test_smoothing_bias.py)."""
import sys

import numpy as np

import tensorscope
from vtkmodules.util.numpy_support import vtk_to_numpy

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from test_noise_robustness import SOURCES, clean, curves_at, lines, nearest  # noqa: E402

N = 64
RADIUS = 4  # cells: vtkDegenerateCurves' MaximumSignificanceRadius


def deviator(image, width):
    ros = tensorscope.vtkRateOfStrainTensor()
    ros.SetInputData(image)
    ros.SetInputArrayToProcess(0, 0, 0, 0, "Velocity")
    ros.SetSmoothingWidth(width)
    ros.SetEstimateNoise(False)
    ros.Update()
    t = vtk_to_numpy(ros.GetOutput().GetPointData().GetArray("RateOfStrain")).reshape(-1, 3, 3)
    return t - (np.trace(t, axis1=1, axis2=2) / 3.0)[:, None, None] * np.eye(3)


def local_maximum(volume, radius):
    """The maximum over the (2 radius + 1)^3 box around every voxel."""
    out = volume
    for axis in range(3):
        padded = np.moveaxis(out, axis, 0)
        best = padded.copy()
        for s in range(1, radius + 1):
            best[s:] = np.maximum(best[s:], padded[:-s])
            best[:-s] = np.maximum(best[:-s], padded[s:])
        out = np.moveaxis(best, 0, axis)
    return out


def case(name, width):
    image = clean(name)
    cell = image.GetSpacing()[0]
    origin = np.array(image.GetOrigin())
    native = curves_at(image, 0.0)
    p0, l0 = lines(native)
    robustness = vtk_to_numpy(native.GetPointData().GetArray("Robustness"))
    p, _ = lines(curves_at(image, width))
    change = np.linalg.norm(deviator(image, width) - deviator(image, 0.0), ord=2, axis=(1, 2))
    change = local_maximum(change.reshape(N, N, N), RADIUS)
    ijk = np.clip(np.rint((p0 - origin) / cell).astype(int), 0, N - 1)
    protected = robustness > change[ijk[:, 2], ijk[:, 1], ijk[:, 0]]
    near = nearest(p0, p) <= cell
    return dict(curves=len(l0), points=len(p0), recall=float(near.mean()),
                protected=float(protected.mean()), protected_recall=float(near[protected].mean()))


def main():
    failures = []
    print("| flow | width (cells) | native curves | recall | protected share | protected recall |")
    print("|---|---|---|---|---|---|")
    for name in SOURCES:
        for width in (0.5, 1.0, 2.0):
            c = case(name, width)
            print("| %s | %g | %d | %.3f | %.3f | %.3f |" % (
                name, width, c["curves"], c["recall"], c["protected"], c["protected_recall"]), flush=True)
            if not c["protected_recall"] >= 0.98:
                failures.append("%s %g: protected recall %.3f < 0.98" % (name, width, c["protected_recall"]))
            if name != "tornado" and not c["recall"] >= 0.99:
                failures.append("%s %g: recall %.3f < 0.99" % (name, width, c["recall"]))
    if failures:
        sys.exit("FAIL: " + "; ".join(failures))


if __name__ == "__main__":
    main()
