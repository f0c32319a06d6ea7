"""MPI.RateOfStrainGhosts: RateOfStrainTensor distributed over 2 pvbatch ranks
equals the serial result at every point, the piece boundary included.

Run as `mpirun -np 2 pvbatch --force-offscreen-rendering <this>`; rank 0 runs
the script, the pipeline executes on both ranks, one piece each.

vtkRateOfStrainTensor asks its input for one extra ghost level so that the
central differences at a piece boundary use the neighbour's layer, as in a
serial run. For every case below:
  - the run really has 2 partitions, and piece k comes from rank k
    (ProcessIdScalars) with distinct extents that together cover the grid;
  - each piece's own points (vtkGhostType 0; the shared boundary plane is own
    in both pieces) match the serial `tensorscope` result:
    max |S_mpi - S_serial| <= 1e-12 max |S| (also Vorticity, Divergence);
  - the same filter applied to each piece's own extent without ghosts
    (vtkExtractVOI, serial) differs on the boundary plane, i.e. the comparison
    would catch missing ghosts (asserted where the field is not linear across
    the boundary).
Cases: SullivanVortex 32^3 (the pieces split along z, across which the
Sullivan velocity is linear, so one-sided and central differences agree
there and missing ghosts would go unnoticed: reported, not asserted);
SullivanVortex 34x32x32 (split along x, where it is not linear); ABCFlow 32^3
(split along z, sin/cos in z). The Sullivan 32^3 result is also written with
SaveData to a .pvti in TENSORSCOPE_TEMP, read back with
vtkXMLPImageDataReader and compared at every point."""
import os
import sys
import time

import numpy as np

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkImagingCore import vtkExtractVOI
from vtkmodules.vtkIOXML import vtkXMLPImageDataReader

import tensorscope

from tsmpi import check, finish, start  # noqa: E402

ranks = start(globals())

ARRAYS = ("RateOfStrain", "Vorticity", "Divergence")


def np_array(data, name):
    a = data.GetPointData().GetArray(name)
    return None if a is None else vtk_to_numpy(a).astype(np.float64)


def as_grid(flat, extent):
    """Point array (x fastest) -> array indexed [k, j, i, component]."""
    nx, ny, nz = (extent[1] - extent[0] + 1, extent[3] - extent[2] + 1, extent[5] - extent[4] + 1)
    return flat.reshape(nz, ny, nx, -1)


def serial(vtk_class, params, voi=None):
    """The filter on one process; on the sub-extent voi without ghosts if given."""
    src = vtk_class()
    for setter, value in params.items():
        getattr(src, setter)(*value)
    upstream = src
    if voi is not None:
        extract = vtkExtractVOI()
        extract.SetInputConnection(src.GetOutputPort())
        extract.SetVOI(*voi)
        upstream = extract
    ros = tensorscope.vtkRateOfStrainTensor()
    ros.SetInputConnection(upstream.GetOutputPort())
    ros.Update()
    return ros.GetOutput()


def run_case(label, proxy_name, params, proxy_params, must_differ_without_ghosts):
    print("\n== %s" % label)
    t0 = time.time()
    src = globals()[proxy_name](**proxy_params)
    ros = RateOfStrainTensor(src)
    ros.Vectors = ["POINTS", "Velocity"]
    pid = ProcessIdScalars(ros)
    pid.UpdatePipeline()
    pieces = [servermanager.Fetch(pid, k) for k in range(ranks)]
    t1 = time.time()
    vtk_class = getattr(tensorscope, "vtk%sSource" % proxy_name)
    full = serial(vtk_class, params)
    t2 = time.time()
    print("pvbatch on %d ranks + Fetch: %.3f s; serial tensorscope: %.3f s" % (ranks, t1 - t0, t2 - t1))
    whole = full.GetExtent()
    ref = {a: as_grid(np_array(full, a), whole) for a in ARRAYS}
    scale = {a: max(float(np.max(np.abs(ref[a]))), 1e-300) for a in ARRAYS}

    owned_extents = []
    covered = np.zeros(ref["RateOfStrain"].shape[:3], dtype=np.int32)
    for k, piece in enumerate(pieces):
        e = piece.GetExtent()
        ids = np_array(piece, "ProcessId")
        check(piece.IsA("vtkImageData") and piece.GetNumberOfPoints() > 0,
              "%s: piece %d is empty or not an image" % (label, k))
        if ids is None or piece.GetNumberOfPoints() == 0:
            continue
        check(bool(np.all(ids == k)), "%s: piece %d was not computed on rank %d (ProcessId %s)"
              % (label, k, k, np.unique(ids)))
        ghosts = piece.GetPointData().GetArray("vtkGhostType")
        check(ghosts is not None, "%s: piece %d has no vtkGhostType array" % (label, k))
        g = as_grid(vtk_to_numpy(ghosts), e)[..., 0] if ghosts is not None else None
        own = np.argwhere(g == 0)  # (k, j, i) relative to e
        lo = own.min(axis=0)
        hi = own.max(axis=0)
        check(len(own) == int(np.prod(hi - lo + 1)), "%s: piece %d's own points are not a box" % (label, k))
        oe = (e[0] + lo[2], e[0] + hi[2], e[2] + lo[1], e[2] + hi[1], e[4] + lo[0], e[4] + hi[0])
        owned_extents.append(oe)
        ghost_layers = [a for a in range(3) if (e[2 * a], e[2 * a + 1]) != (oe[2 * a], oe[2 * a + 1])]
        print("piece %d (rank %d): extent %s, own extent %s, ghost layer along %s"
              % (k, k, e, oe, ["xyz"[a] for a in ghost_layers]))
        check(len(ghost_layers) >= 1, "%s: piece %d has no ghost layer: the extra ghost level was not "
              "delivered" % (label, k))
        sl = (slice(oe[4], oe[5] + 1), slice(oe[2], oe[3] + 1), slice(oe[0], oe[1] + 1))
        covered[sl] += 1
        for a in ARRAYS:
            got = as_grid(np_array(piece, a), e)
            mine = got[lo[0]:hi[0] + 1, lo[1]:hi[1] + 1, lo[2]:hi[2] + 1]
            diff = float(np.max(np.abs(mine - ref[a][sl])))
            print("  %-12s own points: max |mpi - serial| = %.3g (max |%s| = %.4g)"
                  % (a, diff, a, float(np.max(np.abs(ref[a])))))
            check(diff <= 1e-12 * scale[a], "%s: piece %d, %s differs from serial by %.3g relative"
                  % (label, k, a, diff / scale[a]))
            if a == "RateOfStrain":
                gmask = g != 0
                gd = float(np.max(np.abs(got - ref[a][e[4]:e[5] + 1, e[2]:e[3] + 1, e[0]:e[1] + 1])
                                  [gmask])) if gmask.any() else 0.0
                print("  %-12s ghost points (vtkGhostType != 0, one-sided there): max |mpi - serial| = %.3g"
                      % (a, gd))
    check(bool(np.all(covered >= 1)), "%s: the pieces' own points do not cover the grid" % label)
    if len(owned_extents) != 2:
        return
    check(owned_extents[0] != owned_extents[1], "%s: both pieces have the same extent" % label)

    # The piece boundary: the axis along which the own extents differ, and the
    # plane(s) both own (or the two adjacent planes).
    axis = [a for a in range(3) if owned_extents[0][2 * a:2 * a + 2] != owned_extents[1][2 * a:2 * a + 2]][0]
    first, second = sorted(owned_extents, key=lambda o: o[2 * axis])
    planes = sorted({first[2 * axis + 1], second[2 * axis]})
    print("piece boundary: %s = %s (index), %s" % ("xyz"[axis], planes,
          "a plane shared by both pieces" if len(planes) == 1 else "adjacent planes"))
    S = ref["RateOfStrain"]

    def plane(arr, index):
        sl = [slice(None)] * 3
        sl[2 - axis] = slice(index, index + 1)
        return arr[tuple(sl)]

    # Parallel result on the boundary plane(s), from both pieces.
    for k, piece in enumerate(pieces):
        e = piece.GetExtent()
        got = as_grid(np_array(piece, "RateOfStrain"), e)
        full_here = np.full(S.shape, np.nan)
        full_here[e[4]:e[5] + 1, e[2]:e[3] + 1, e[0]:e[1] + 1] = got
        for p in planes:
            vals = plane(full_here, p)
            if np.isnan(vals).any():
                continue
            d = float(np.max(np.abs(vals - plane(S, p)))) / scale["RateOfStrain"]
            print("  boundary plane %s=%d from piece %d: max |mpi - serial| / max |S| = %.3g"
                  % ("xyz"[axis], p, k, d))
            check(d <= 1e-12, "%s: boundary plane %d from piece %d differs by %.3g" % (label, p, k, d))

    # Without ghosts: each piece's own extent alone (one-sided differences at
    # the boundary plane).
    worst = 0.0
    for oe in owned_extents:
        alone = serial(vtk_class, params, voi=oe)
        got = as_grid(np_array(alone, "RateOfStrain"), alone.GetExtent())
        full_here = np.full(S.shape, np.nan)
        full_here[oe[4]:oe[5] + 1, oe[2]:oe[3] + 1, oe[0]:oe[1] + 1] = got
        for p in planes:
            vals = plane(full_here, p)
            if not np.isnan(vals).any():
                worst = max(worst, float(np.max(np.abs(vals - plane(S, p)))) / scale["RateOfStrain"])
    print("  without ghosts (own extents alone): boundary plane differs by %.3g of max |S|" % worst)
    if must_differ_without_ghosts:
        check(worst > 1e-3, "%s: without ghosts the boundary should differ (> 1e-3), got %.3g: this case "
              "does not exercise the ghost layer" % (label, worst))
    else:
        print("  (expected ~0: the velocity is linear across this boundary, so this case alone would not "
              "detect missing ghosts)")
    return ros


n = 32
ros32 = run_case("SullivanVortex 32^3", "SullivanVortex", {"SetDimensions": (n, n, n)},
                 {"Dimensions": [n, n, n]}, must_differ_without_ghosts=False)
run_case("SullivanVortex 34x32x32", "SullivanVortex", {"SetDimensions": (34, 32, 32)},
         {"Dimensions": [34, 32, 32]}, must_differ_without_ghosts=True)
run_case("ABCFlow 32^3", "ABCFlow", {"SetDimensions": (n, n, n)}, {"Dimensions": [n, n, n]},
         must_differ_without_ghosts=True)

# Gathered through a file: SaveData writes one .vti per rank and a .pvti.
# (DataMode Binary, i.e. inline base64: on this system VTK's XML reader cannot
# read appended raw data back, an incompatibility with the patched expat.)
temp = os.environ.get("TENSORSCOPE_TEMP", ".")
pvti = os.path.join(temp, "mpi_rate_of_strain.pvti")
SaveData(pvti, proxy=ros32, DataMode="Binary")
reader = vtkXMLPImageDataReader()
reader.SetFileName(pvti)
reader.Update()
back = reader.GetOutput()
full = serial(tensorscope.vtkSullivanVortexSource, {"SetDimensions": (n, n, n)})
check(reader.GetNumberOfPieces() == 2, ".pvti references %d pieces, expected 2" % reader.GetNumberOfPieces())
check(back.GetExtent() == full.GetExtent(), ".pvti read back with extent %s" % (back.GetExtent(),))
for a in ARRAYS:
    got = np_array(back, a)
    want = np_array(full, a)
    if got is None or got.shape != want.shape:
        check(False, ".pvti: array %s missing" % a)
        continue
    d = float(np.max(np.abs(got - want))) / max(float(np.max(np.abs(want))), 1e-300)
    print(".pvti read back, %-12s: max |file - serial| / max = %.3g" % (a, d))
    check(d <= 1e-12, ".pvti: %s differs from serial by %.3g" % (a, d))

finish("MPI.RateOfStrainGhosts")
