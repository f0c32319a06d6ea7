"""MPI.TensorSmoothing: TensorSmoothing distributed over 2 pvbatch ranks
equals the serial result at every point a piece owns.

Run as `mpirun -np 2 pvbatch --force-offscreen-rendering <this>`; rank 0 runs
the script, the pipeline executes on both ranks, one piece each.

vtkTensorSmoothing asks its input for ceil(Cutoff * StandardDeviation) ghost
levels, so that the box of every owned point lies in the piece (the ghost
points' values are its neighbours). For every case below:
  - the run really has 2 partitions, piece k comes from rank k
    (ProcessIdScalars), and the ghost layer beyond each piece's own extent
    is at least floor(Cutoff * StandardDeviation) points deep (unless the
    piece ends at the whole extent);
  - each piece's own points (vtkGhostType 0; the shared boundary plane is own
    in both pieces) match the serial `tensorscope` result:
    max |mpi - serial| <= 1e-12 max |value| for the smoothed array and the
    NoiseGain, with NaN exactly where the serial result has NaN;
  - the field data MissingValues and UnfilledValues of every piece equal the
    serial counts (the shared plane counted once);
  - smoothing each piece's own extent alone (vtkExtractVOI, serial) differs
    near the piece boundary, i.e. the comparison would catch missing ghosts.
Cases: SullivanVortex 34x32x32 -> RateOfStrainTensor -> TensorSmoothing of the
rate of strain (9 components, StandardDeviation 1.5: 4 ghost layers needed,
5 asked for), and SullivanVortex 32^3 whose velocity gets NaN holes (a 9^3
block across the piece boundary, of which the middle 3^3 points stay NaN, and
scattered points) -> TensorSmoothing of the velocity (3 components,
StandardDeviation 1)."""
import builtins  # ProgrammableFilter scripts shadow all/max/abs in __main__ (pvbatch)
import sys
import time

import numpy as np

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkImagingCore import vtkExtractVOI

import tensorscope

from tsmpi import check, finish, start  # noqa: E402

ranks = start(globals())

# NaN holes as a function of the global point index (i, j, k): the same on a
# piece as on the whole grid.
HOLES = """
def holes(i, j, k):
    block = (i >= 10) & (i <= 18) & (j >= 10) & (j <= 18) & (k >= 12) & (k <= 20)
    scattered = (i * 7 + j * 13 + k * 29) % 97 == 0
    return block | scattered
"""
exec(HOLES)

PROGRAMMABLE = HOLES + """
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
inp = self.GetInputDataObject(0, 0)
out = self.GetOutputDataObject(0)
out.ShallowCopy(inp)
e = inp.GetExtent()
k, j, i = np.meshgrid(np.arange(e[4], e[5] + 1), np.arange(e[2], e[3] + 1), np.arange(e[0], e[1] + 1),
                      indexing="ij")
v = vtk_to_numpy(inp.GetPointData().GetArray("Velocity")).astype(np.float64).copy()
v[holes(i.ravel(), j.ravel(), k.ravel()), 1] = np.nan
a = numpy_to_vtk(v, deep=1)
a.SetName("Velocity")
out.GetPointData().AddArray(a)
"""


def np_array(data, name):
    a = data.GetPointData().GetArray(name)
    return None if a is None else vtk_to_numpy(a).astype(np.float64)


def field(data, name):
    a = data.GetFieldData().GetArray(name)
    return None if a is None else a.GetTuple1(0)


def as_grid(flat, extent):
    """Point array (x fastest) -> array indexed [k, j, i, component]."""
    nx, ny, nz = (extent[1] - extent[0] + 1, extent[3] - extent[2] + 1, extent[5] - extent[4] + 1)
    return flat.reshape(nz, ny, nx, -1)


def with_holes(image):
    """The serial counterpart of the ProgrammableFilter."""
    e = image.GetExtent()
    k, j, i = np.meshgrid(np.arange(e[4], e[5] + 1), np.arange(e[2], e[3] + 1), np.arange(e[0], e[1] + 1),
                          indexing="ij")
    v = vtk_to_numpy(image.GetPointData().GetArray("Velocity")).astype(np.float64).copy()
    v[holes(i.ravel(), j.ravel(), k.ravel()), 1] = np.nan
    a = numpy_to_vtk(v, deep=1)
    a.SetName("Velocity")
    out = image.NewInstance()
    out.ShallowCopy(image)
    out.GetPointData().AddArray(a)
    return out


def serial(dims, strain, array, sigma, voi=None):
    """The pipeline on one process; on the sub-extent voi (no ghosts) if given."""
    src = tensorscope.vtkSullivanVortexSource()
    src.SetDimensions(*dims)
    src.Update()
    data = src.GetOutput()
    if strain:
        ros = tensorscope.vtkRateOfStrainTensor()
        ros.SetInputData(data)
        ros.Update()
        data = ros.GetOutput()
    else:
        data = with_holes(data)
    if voi is not None:
        extract = vtkExtractVOI()
        extract.SetInputData(data)
        extract.SetVOI(*voi)
        extract.Update()
        data = extract.GetOutput()
    sm = tensorscope.vtkTensorSmoothing()
    sm.SetInputData(data)
    sm.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, array)
    sm.SetStandardDeviation(sigma)
    sm.ComputeNoiseGainOn()
    sm.Update()
    return sm.GetOutput()


def same(got, want, scale):
    """max |got - want| / scale over finite values; inf when the NaNs differ."""
    if got.shape != want.shape or not np.array_equal(np.isnan(got), np.isnan(want)):
        return float("inf")
    finite = ~np.isnan(want)
    return float(np.max(np.abs(got[finite] - want[finite]))) / scale if finite.any() else 0.0


def run_case(label, dims, strain, array, sigma):
    print("\n== %s" % label)
    t0 = time.time()
    src = SullivanVortex(Dimensions=list(dims))
    if strain:
        upstream = RateOfStrainTensor(src)
        upstream.Vectors = ["POINTS", "Velocity"]
    else:
        upstream = ProgrammableFilter(src)
        upstream.Script = PROGRAMMABLE
    sm = TensorSmoothing(upstream)
    sm.Array = ["POINTS", array]
    sm.StandardDeviation = sigma
    sm.ComputeNoiseGain = 1
    pid = ProcessIdScalars(sm)
    pid.UpdatePipeline()
    pieces = [servermanager.Fetch(pid, k) for k in range(ranks)]
    t1 = time.time()
    full = serial(dims, strain, array, sigma)
    t2 = time.time()
    print("pvbatch on %d ranks + Fetch: %.3f s; serial tensorscope: %.3f s" % (ranks, t1 - t0, t2 - t1))
    whole = full.GetExtent()
    ref = {a: as_grid(np_array(full, a), whole) for a in (array, "NoiseGain")}
    scale = {a: builtins.max(float(np.nanmax(np.abs(ref[a]))), 1e-300) for a in ref}
    missing, unfilled = field(full, "MissingValues"), field(full, "UnfilledValues")
    print("serial: MissingValues %d, UnfilledValues %d, SmoothingWidth %g"
          % (missing, unfilled, field(full, "SmoothingWidth")))
    radius = int(np.floor(3.0 * sigma))
    owned_extents = []
    for k, piece in enumerate(pieces):
        e = piece.GetExtent()
        ids = np_array(piece, "ProcessId")
        check(piece.IsA("vtkImageData") and piece.GetNumberOfPoints() > 0,
              "%s: piece %d is empty or not an image" % (label, k))
        if ids is None or piece.GetNumberOfPoints() == 0:
            continue
        check(bool(np.all(ids == k)), "%s: piece %d was not computed on rank %d" % (label, k, k))
        ghosts = piece.GetPointData().GetArray("vtkGhostType")
        check(ghosts is not None, "%s: piece %d has no vtkGhostType array" % (label, k))
        if ghosts is None:
            continue
        g = as_grid(vtk_to_numpy(ghosts), e)[..., 0]
        own = np.argwhere(g == 0)
        lo, hi = own.min(axis=0), own.max(axis=0)
        oe = (e[0] + lo[2], e[0] + hi[2], e[2] + lo[1], e[2] + hi[1], e[4] + lo[0], e[4] + hi[0])
        owned_extents.append(oe)
        depth = []
        for a in range(3):
            if oe[2 * a] > whole[2 * a]:
                depth.append(oe[2 * a] - e[2 * a])
            if oe[2 * a + 1] < whole[2 * a + 1]:
                depth.append(e[2 * a + 1] - oe[2 * a + 1])
        print("piece %d (rank %d): extent %s, own extent %s, ghost layers %s (the kernel needs %d)"
              % (k, k, e, oe, depth, radius))
        check(len(depth) >= 1 and builtins.min(depth) >= radius,
              "%s: piece %d's ghost layers %s are thinner than the kernel radius %d" % (label, k, depth, radius))
        sl = (slice(oe[4], oe[5] + 1), slice(oe[2], oe[3] + 1), slice(oe[0], oe[1] + 1))
        for a in ref:
            got = as_grid(np_array(piece, a), e)[lo[0]:hi[0] + 1, lo[1]:hi[1] + 1, lo[2]:hi[2] + 1]
            d = same(got, ref[a][sl], scale[a])
            print("  %-10s own points: max |mpi - serial| / max = %.3g" % (a, d))
            check(d <= 1e-12, "%s: piece %d, %s differs from serial by %.3g relative" % (label, k, a, d))
        pm, pu = field(piece, "MissingValues"), field(piece, "UnfilledValues")
        print("  MissingValues %s, UnfilledValues %s" % (pm, pu))
        check(pm == missing and pu == unfilled, "%s: piece %d counts %s/%s, serial %s/%s"
              % (label, k, pm, pu, missing, unfilled))
    if len(owned_extents) != 2:
        return
    check(owned_extents[0] != owned_extents[1], "%s: both pieces have the same extent" % label)
    # Without ghosts: each own extent smoothed alone.
    worst = 0.0
    for oe in owned_extents:
        alone = serial(dims, strain, array, sigma, voi=oe)
        got = as_grid(np_array(alone, array), alone.GetExtent())
        want = ref[array][oe[4]:oe[5] + 1, oe[2]:oe[3] + 1, oe[0]:oe[1] + 1]
        finite = ~np.isnan(want) & ~np.isnan(got)
        worst = builtins.max(worst, float(np.max(np.abs(got[finite] - want[finite]))) / scale[array])
    print("  without ghosts (own extents alone): differs by %.3g of max |%s|" % (worst, array))
    check(worst > 1e-6, "%s: without ghosts the result should differ near the piece boundary (got %.3g): "
          "this case does not exercise the ghost layers" % (label, worst))


run_case("SullivanVortex 34x32x32, rate of strain, StandardDeviation 1.5", (34, 32, 32), True,
         "RateOfStrain", 1.5)
run_case("SullivanVortex 32^3, velocity with NaN holes, StandardDeviation 1", (32, 32, 32), False,
         "Velocity", 1.0)

finish("MPI.TensorSmoothing")
