"""ParaView.RealData.Exodus: real data through the proxies.

$TENSORSCOPE_DATA/fields/disk_out_ref.ex2 (ParaView's sample: an unstructured
hexahedral mesh, point velocity 'V') -> ExodusIIReader -> RateOfStrainTensor
(point array V) -> TensorInvariants. Checks: the multiblock structure is kept,
every array is finite, S is symmetric, Mode in [-1, 1], eigenvalues sorted
and summing to the trace, and RateOfStrain / Vorticity / Divergence equal
those built from ParaView's own Gradient filter on V (both use
vtkGradientFilter; ContributingCellOption "All" as in vtkGradientFilter's
default). Also through CellDatatoPointData after PointDatatoCellData (a cell
velocity made point data again), and with the cell velocity directly.
Exits 125 (skipped) when the file is absent."""
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402

import tspv  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

data_dir = os.environ.get("TENSORSCOPE_DATA", "")
path = os.path.join(data_dir, "fields", "disk_out_ref.ex2")
if not data_dir or not os.path.exists(path):
    print("SKIP: %s not found (set TENSORSCOPE_DATA)" % path)
    sys.exit(tspv.SKIP)

tspv.load_plugin(globals())
T = tspv.Checker("ParaView.RealData.Exodus")

reader = ExodusIIReader(FileName=[path])
reader.PointVariables = ["V"]
reader.ElementBlocks = list(reader.GetProperty("ElementBlocks").Available)
reader.UpdatePipeline()


def leaves(data):
    out = []
    it = data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        out.append(it.GetCurrentDataObject())
        it.GoToNextItem()
    return out


t0 = time.time()
ros = RateOfStrainTensor(reader)
ros.Vectors = ["POINTS", "V"]
ros.ComputeDeviator = 1
ros.UpdatePipeline()
inv = TensorInvariants(ros)
inv.Tensors = ["POINTS", "RateOfStrain"]
inv.UpdatePipeline()
result = inv.GetClientSideObject().GetOutputDataObject(0)
print("disk_out_ref: reader -> RateOfStrainTensor -> TensorInvariants in %.3f s" % (time.time() - t0))
source = reader.GetClientSideObject().GetOutputDataObject(0)
T.check(result.IsA("vtkMultiBlockDataSet") and len(leaves(result)) == len(leaves(source)) >= 1,
        "structure: %s with %d leaves, reader gave %d" % (result.GetClassName(), len(leaves(result)),
                                                          len(leaves(source))))

grad = Gradient(reader)
grad.ScalarArray = ["POINTS", "V"]
grad.ResultArrayName = "G"
grad.ComputeVorticity = 1
grad.ComputeDivergence = 1
grad.ContributingCellOption = "All"
grad.UpdatePipeline()
reference = grad.GetClientSideObject().GetOutputDataObject(0)

for block, ref in zip(leaves(result), leaves(reference)):
    n = block.GetNumberOfPoints()
    print("block %s: %d points, %d cells" % (block.GetClassName(), n, block.GetNumberOfCells()))
    arrays = {}
    for name in ("RateOfStrain", "RateOfStrainDeviator", "Vorticity", "Divergence", "Eigenvalues",
                 "MajorEigenvector", "Trace", "Mode", "LuneTheta", "LPTypeAngle", "Discriminant",
                 "TensorClass"):
        a = tspv.point_array(block, name)
        if T.check(a is not None and a.shape[0] == n, "array %s missing" % name):
            T.check(bool(np.all(np.isfinite(a))), "array %s has non-finite values" % name)
            arrays[name] = a
    if len(arrays) < 12:
        continue
    S = arrays["RateOfStrain"].reshape(n, 3, 3)
    scale = float(np.max(np.abs(S)))
    print("  max |S| = %.4g, max |div u| = %.4g, Mode range [%.4f, %.4f]"
          % (scale, np.max(np.abs(arrays["Divergence"])), arrays["Mode"].min(), arrays["Mode"].max()))
    T.check(scale > 0, "RateOfStrain is identically zero")
    T.check(np.max(np.abs(S - S.transpose(0, 2, 1))) <= 1e-14 * scale, "RateOfStrain is not symmetric")
    ev = arrays["Eigenvalues"]
    T.check(bool(np.all(ev[:, 0] >= ev[:, 1]) and np.all(ev[:, 1] >= ev[:, 2])), "eigenvalues not sorted")
    T.check(np.max(np.abs(ev.sum(axis=1) - np.trace(S, axis1=1, axis2=2))) <= 1e-10 * scale,
            "eigenvalues do not sum to the trace")
    T.check(bool(np.all(np.abs(arrays["Mode"]) <= 1 + 1e-12)), "Mode outside [-1, 1]")
    T.check(set(np.unique(arrays["TensorClass"]).tolist()) <= {0.0, 1.0, 2.0}, "TensorClass not in {0,1,2}")
    # Against ParaView's Gradient filter.
    G = tspv.point_array(ref, "G")
    if T.check(G is not None and G.shape == (n, 9), "Gradient filter gave no 9-component G"):
        G = G.reshape(n, 3, 3)
        S_pv = 0.5 * (G + G.transpose(0, 2, 1))
        rel = tspv.relative_difference(S, S_pv)
        print("  RateOfStrain vs (G + G^T)/2 of ParaView's Gradient: %.3g relative" % rel)
        T.check(rel <= 1e-12, "RateOfStrain differs from ParaView's Gradient by %.3g" % rel)
        for mine, theirs in (("Vorticity", "Vorticity"), ("Divergence", "Divergence")):
            b = tspv.point_array(ref, theirs)
            rel = tspv.relative_difference(arrays[mine], b)
            print("  %s vs ParaView's Gradient: %.3g relative" % (mine, rel))
            T.check(rel <= 1e-12, "%s differs from ParaView's Gradient by %.3g" % (mine, rel))

# A cell velocity, and a point velocity recovered from it (CellDatatoPointData).
cells = PointDatatoCellData(reader)
cells.UpdatePipeline()
ros_cells = RateOfStrainTensor(cells)
ros_cells.Vectors = ["CELLS", "V"]
ros_cells.UpdatePipeline()
for block in leaves(ros_cells.GetClientSideObject().GetOutputDataObject(0)):
    a = tspv.cell_array(block, "RateOfStrain")
    T.check(a is not None and a.shape == (block.GetNumberOfCells(), 9) and bool(np.all(np.isfinite(a))),
            "cell velocity: no finite cell RateOfStrain")
points = CellDatatoPointData(cells)
points.UpdatePipeline()
ros_points = RateOfStrainTensor(points)
ros_points.Vectors = ["POINTS", "V"]
inv_points = TensorInvariants(ros_points)
inv_points.Tensors = ["POINTS", "RateOfStrain"]
inv_points.UpdatePipeline()
for block in leaves(inv_points.GetClientSideObject().GetOutputDataObject(0)):
    for name in ("RateOfStrain", "Eigenvalues", "Mode"):
        a = tspv.point_array(block, name)
        T.check(a is not None and bool(np.all(np.isfinite(a))),
                "CellDatatoPointData path: %s missing or not finite" % name)
T.check(len(leaves(inv_points.GetClientSideObject().GetOutputDataObject(0))) >= 1,
        "CellDatatoPointData path: empty output")

T.finish()
