"""The degenerate curves of the shared real data sets (../shared/data/fields;
skipped when absent) with the CLI's defaults (docs/noise.md):

- stability: each data set analysed twice, the second time with 1% white
  noise added (of the RMS speed for velocities, of the RMS Frobenius norm for
  the notch's stress, in its six independent components; fixed seeds): the
  significant curves of the two runs match, recall >= 0.8 each way (points
  within one cell, the mean edge length, of the other run's significant
  curves). The added noise raises the noise floor, and the clean run's
  curves that are weaker than 3 times the noisy run's floor are then, by
  construction, indistinguishable from it: the clean-to-noisy recall is
  measured on the clean significant curves that stay significant at the
  noisy floor (their robustness, and that of each point, at least 3 times
  it), as Python.NoiseRobustness does; the plain recall is printed too;
- missing values: the office flow with 1% of its velocities NaN (fixed seed)
  gives the significant curves of the clean one away from the holes: recall
  >= 0.9 of the clean curves' points farther than one cell from a hole, and
  the holes are counted.

Run as a script (python3 test_noise_real_data.py [stability|missing]) it
prints the counts."""
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet, vtkDataSet
from vtkmodules.vtkFiltersCore import vtkAppendFilter
from vtkmodules.vtkIOXML import (vtkXMLMultiBlockDataReader, vtkXMLMultiBlockDataWriter,
                                 vtkXMLPolyDataReader, vtkXMLDataObjectWriter)

CLI = os.environ.get("TENSORSCOPE_CLI", "tensorscope")
DATA = os.path.join(os.environ.get("TENSORSCOPE_DATA", ""), "fields")
TEMP = os.environ.get("TENSORSCOPE_TEMP", tempfile.gettempdir())

# name, CLI input arguments, the analysed array
CASES = [
    ("office", ["office.binary.vtk"], "vectors"),
    ("disk_out_ref", ["disk_out_ref.ex2"], "V"),
    ("notch", ["notch_stress.vtk"], "Nodal Stress"),
    ("bluntfin", ["bluntfinxyz.bin", "--plot3d-q", "bluntfinq.bin"], "Velocity"),
]


def run(args, out_dir):
    p = subprocess.run([CLI, *args, "--out", out_dir, "--no-picture", "--quiet", "--no-neutral",
                        "--no-traceless", "--no-glyphs"], capture_output=True, text=True, timeout=900)
    if p.returncode != 0:
        sys.exit("FAIL: tensorscope %s: %s" % (" ".join(args), p.stderr))
    return p.stdout


def leaves(data):
    if isinstance(data, vtkCompositeDataSet):
        it = data.NewIterator()
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            obj = it.GetCurrentDataObject()
            if isinstance(obj, vtkDataSet) and obj.GetNumberOfPoints() > 0:
                yield obj
            it.GoToNextItem()
    elif data is not None:
        yield data


def curves_data(out_dir):
    name = os.path.join(out_dir, "degenerate-curves.vtp")
    reader = vtkXMLPolyDataReader() if os.path.exists(name) else vtkXMLMultiBlockDataReader()
    reader.SetFileName(name if os.path.exists(name) else name.replace(".vtp", ".vtm"))
    reader.Update()
    return reader.GetOutputDataObject(0)


def noise_floor(out_dir):
    for poly in leaves(curves_data(out_dir)):
        a = poly.GetFieldData().GetArray("NoiseFloor")
        if a:
            return a.GetValue(0)
    return 0.0


def robust_points(out_dir, floor, threshold=3.0):
    """The points of the significant curves whose curve and own robustness reach
    threshold times floor."""
    pts = []
    for poly in leaves(curves_data(out_dir)):
        if poly.GetNumberOfCells() == 0:
            continue
        sig = vtk_to_numpy(poly.GetCellData().GetArray("Significance"))
        crob = vtk_to_numpy(poly.GetCellData().GetArray("Robustness"))
        prob = vtk_to_numpy(poly.GetPointData().GetArray("Robustness"))
        P = vtk_to_numpy(poly.GetPoints().GetData())
        for c in range(poly.GetNumberOfCells()):
            if sig[c] >= threshold and crob[c] >= threshold * floor:
                cell = poly.GetCell(c)
                ids = np.array([cell.GetPointId(k) for k in range(cell.GetNumberOfPoints())])
                pts.append(P[ids[prob[ids] >= threshold * floor]])
    return np.concatenate(pts) if pts else np.zeros((0, 3))


def significant_points(out_dir, threshold=3.0):
    name = os.path.join(out_dir, "degenerate-curves.vtp")
    reader = vtkXMLPolyDataReader() if os.path.exists(name) else vtkXMLMultiBlockDataReader()
    reader.SetFileName(name if os.path.exists(name) else name.replace(".vtp", ".vtm"))
    reader.Update()
    pts = []
    for poly in leaves(reader.GetOutputDataObject(0)):
        if poly.GetNumberOfCells() == 0:
            continue
        sig = vtk_to_numpy(poly.GetCellData().GetArray("Significance"))
        P = vtk_to_numpy(poly.GetPoints().GetData())
        for c in range(poly.GetNumberOfCells()):
            if sig[c] >= threshold:
                cell = poly.GetCell(c)
                pts.append(P[[cell.GetPointId(k) for k in range(cell.GetNumberOfPoints())]])
    return np.concatenate(pts) if pts else np.zeros((0, 3))


def nearest(a, b):
    if len(b) == 0:
        return np.full(len(a), np.inf)
    out = np.empty(len(a))
    for s in range(0, len(a), 512):
        out[s:s + 512] = np.sqrt(((a[s:s + 512, None, :] - b[None, :, :]) ** 2).sum(-1).min(axis=1))
    return out


def tensors_file(out_dir):
    for ext in (".vti", ".vts", ".vtu", ".vtr", ".vtm"):
        if os.path.exists(os.path.join(out_dir, "tensors" + ext)):
            return os.path.join(out_dir, "tensors" + ext)
    sys.exit("FAIL: no tensors file in " + out_dir)


def read_tensors(out_dir):
    from vtkmodules.vtkIOXML import vtkXMLGenericDataObjectReader
    r = vtkXMLGenericDataObjectReader()
    r.SetFileName(tensors_file(out_dir))
    r.Update()
    return r.GetOutputDataObject(0)


def mean_edge(data):
    total, count = 0.0, 0
    for ds in leaves(data):
        P = vtk_to_numpy(ds.GetPoints().GetData()) if hasattr(ds, "GetPoints") and ds.GetPoints() else None
        for c in range(0, ds.GetNumberOfCells(), max(1, ds.GetNumberOfCells() // 2000)):
            cell = ds.GetCell(c)
            for e in range(cell.GetNumberOfEdges()):
                edge = cell.GetEdge(e)
                a, b = np.array(ds.GetPoint(edge.GetPointId(0))), np.array(ds.GetPoint(edge.GetPointId(1)))
                total += np.linalg.norm(a - b)
                count += 1
    return total / max(count, 1)


def with_noise(data, array, level, seed, nan_fraction=0.0):
    """A copy of the data (as read by the CLI, written by it to tensors.*)
    with noise or NaN holes in the analysed array; returns the file and the
    hole points."""
    rng = np.random.default_rng(seed)
    holes = []
    data.GetFieldData().Initialize()  # the first run's noise floor is not this data's
    for ds in leaves(data):
        ds.GetFieldData().Initialize()
        a = ds.GetPointData().GetArray(array)
        v = vtk_to_numpy(a).astype(float).copy()
        if level > 0:
            if v.shape[1] == 3:
                rms = np.sqrt((v ** 2).sum(1).mean())
                v += rng.normal(0.0, level * rms / np.sqrt(3.0), v.shape)
            else:
                rms = np.sqrt((v ** 2).sum(1).mean())
                e = rng.normal(0.0, level * rms / np.sqrt(v.shape[1]), (len(v), 6))
                if v.shape[1] == 6:
                    v += e
                else:
                    for k, (i, j) in enumerate(((0, 0), (1, 1), (2, 2), (0, 1), (1, 2), (0, 2))):
                        v[:, 3 * i + j] += e[:, k]
                        if i != j:
                            v[:, 3 * j + i] += e[:, k]
        if nan_fraction > 0:
            idx = rng.choice(len(v), int(round(nan_fraction * len(v))), replace=False)
            v[idx] = np.nan
            P = vtk_to_numpy(ds.GetPoints().GetData()) if ds.GetPoints() else None
            holes.append(P[idx])
        b = numpy_to_vtk(np.ascontiguousarray(v), deep=1)
        b.SetName(array)
        ds.GetPointData().AddArray(b)
    return holes


def write(data, path):
    if isinstance(data, vtkCompositeDataSet):
        w = vtkXMLMultiBlockDataWriter()
        path += ".vtm"
    else:
        w = vtkXMLDataObjectWriter()
        path += "." + {"vtkStructuredGrid": "vts", "vtkUnstructuredGrid": "vtu", "vtkImageData": "vti",
                       "vtkRectilinearGrid": "vtr"}[data.GetClassName()]
    w.SetFileName(path)
    w.SetInputData(data)
    w.SetDataModeToBinary()
    w.Write()
    return path


def inputs(args):
    return ["--input"] + [a if a.startswith("--") else os.path.join(DATA, a) for a in args]


def stability():
    failures = []
    print("| data set | width clean / noisy | noise floor clean / noisy | significant points clean / noisy | "
          "recall clean -> noisy (plain) | recall noisy -> clean |")
    print("|---|---|---|---|---|---|")
    for k, (name, args, array) in enumerate(CASES):
        clean_dir = os.path.join(TEMP, "real-%s-clean" % name)
        clean_summary = run(inputs(args), clean_dir)
        data = read_tensors(clean_dir)
        cell = mean_edge(data)
        with_noise(data, array, 0.01, seed=7 + k)
        path = write(data, os.path.join(TEMP, "real-%s-noisy" % name))
        noisy_dir = os.path.join(TEMP, "real-%s-noisy" % name)
        noisy_summary = run(["--input", path, "--array", array], noisy_dir)
        a, b = significant_points(clean_dir), significant_points(noisy_dir)
        floor = noise_floor(noisy_dir)
        r = robust_points(clean_dir, floor)
        plain = (nearest(a, b) <= cell).mean() if len(a) else float("nan")
        ab = (nearest(r, b) <= cell).mean() if len(r) else float("nan")
        ba = (nearest(b, a) <= cell).mean() if len(b) else float("nan")
        width = lambda text: re.search(r"smoothing width ([0-9.]+) cells|no smoothing", text).group(1) or "0"
        print("| %s | %s / %s | %.3g / %.3g | %d / %d | %s (%s) | %s |" % (
            name, width(clean_summary), width(noisy_summary), noise_floor(clean_dir), floor, len(a), len(b),
            "-" if np.isnan(ab) else "%.3f" % ab, "-" if np.isnan(plain) else "%.3f" % plain,
            "-" if np.isnan(ba) else "%.3f" % ba), flush=True)
        if len(r) and not ab >= 0.8:
            failures.append("%s: recall clean -> noisy %.3f" % (name, ab))
        if len(b) and not ba >= 0.8:
            failures.append("%s: recall noisy -> clean %.3f" % (name, ba))
    if failures:
        sys.exit("FAIL: " + "; ".join(failures))


def missing():
    name, args, array = CASES[0]
    clean_dir = os.path.join(TEMP, "real-office-clean")
    run(inputs(args), clean_dir)
    data = read_tensors(clean_dir)
    cell = mean_edge(data)
    holes = np.concatenate(with_noise(data, array, 0.0, seed=3, nan_fraction=0.01))
    path = write(data, os.path.join(TEMP, "real-office-holes"))
    out_dir = os.path.join(TEMP, "real-office-holes")
    summary = run(["--input", path, "--array", array], out_dir)
    m = re.search(r"missing values:\s+(\d+) input samples", summary)
    if not m or int(m.group(1)) != len(holes):
        sys.exit("FAIL: missing values not reported (%d holes):\n%s" % (len(holes), summary))
    a, b = significant_points(clean_dir), significant_points(out_dir)
    away = nearest(a, holes) > cell
    recall = (nearest(a[away], b) <= cell).mean() if away.any() else float("nan")
    print("office with %d NaN velocities: %d clean significant points, %d away from the holes; "
          "recall %.3f; %d significant points with the holes" % (len(holes), len(a), away.sum(), recall, len(b)))
    if away.any() and not recall >= 0.9:
        sys.exit("FAIL: office with holes: recall %.3f < 0.9" % recall)


if __name__ == "__main__":
    if not all(os.path.exists(os.path.join(DATA, a)) for _, args, _ in CASES for a in args
               if not a.startswith("--")):
        print("skip: the shared fields are absent")
        sys.exit(125)
    what = sys.argv[1] if len(sys.argv) > 1 else "stability"
    {"stability": stability, "missing": missing}[what]()
