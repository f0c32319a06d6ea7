"""MPI.Surfaces: vtkNeutralSurface and vtkTracelessSurface on a distributed
grid (2 pvbatch ranks, one piece each) give the serial surfaces: each rank
outputs the triangles of the cells it owns; together they are the serial
triangles (same count, same triangles, same area), none duplicated at the
piece boundary. Also: the divergence-free Sullivan vortex gives an empty
traceless surface on every rank, and with a deterministic noise the noise
floors, noise-limited tetrahedra, triangle budget and traceless significance
are the serial ones."""
import os
import sys

import numpy as np

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util.numpy_support import vtk_to_numpy

import tensorscope

from tsmpi import check, finish, start  # noqa: E402

ranks = start(globals())


def triangles(polydata):
    """The triangles as a sorted array of rounded, vertex-sorted coordinates."""
    if polydata.GetNumberOfCells() == 0:
        return np.zeros((0, 9))
    p = vtk_to_numpy(polydata.GetPoints().GetData())
    c = vtk_to_numpy(polydata.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    t = np.round(p[c], 10)  # (n, 3 vertices, 3)
    t = np.array([sorted(map(tuple, tri)) for tri in t]).reshape(-1, 9)
    return t[np.lexsort(t.T[::-1])]


def surface_area(polydata):
    if polydata.GetNumberOfCells() == 0:
        return 0.0
    p = vtk_to_numpy(polydata.GetPoints().GetData())
    c = vtk_to_numpy(polydata.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return 0.5 * float(np.linalg.norm(np.cross(p[c[:, 1]] - p[c[:, 0]], p[c[:, 2]] - p[c[:, 0]]), axis=1).sum())


def compare(label, proxy, serial):
    pieces = [servermanager.Fetch(proxy, k) for k in range(ranks)]
    counts = [p.GetNumberOfCells() for p in pieces]
    print("%s: triangles per rank %s, serial %d" % (label, counts, serial.GetNumberOfCells()))
    check(serial.GetNumberOfCells() > 0, "%s: serial surface empty" % label)
    check(builtins_sum(counts) == serial.GetNumberOfCells(),
          "%s: %d triangles on 2 ranks, %d serial" % (label, builtins_sum(counts), serial.GetNumberOfCells()))
    check(builtins_min(counts) > 0, "%s: a rank holds no triangles (not distributed?)" % label)
    par = np.concatenate([triangles(p) for p in pieces])
    par = par[np.lexsort(par.T[::-1])]
    ser = triangles(serial)
    check(par.shape == ser.shape and np.array_equal(par, ser), "%s: triangles differ from serial" % label)
    a_par, a_ser = builtins_sum(surface_area(p) for p in pieces), surface_area(serial)
    print("%s: area parallel %.12g serial %.12g" % (label, a_par, a_ser))
    check(abs(a_par - a_ser) <= 1e-12 * a_ser, "%s: area differs" % label)


import builtins  # noqa: E402
builtins_sum, builtins_min = builtins.sum, builtins.min

# Neutral surface of the Sullivan vortex's rate of strain.
DIMS = [32, 32, 24]
vortex = SullivanVortex(Dimensions=DIMS)
strain = RateOfStrainTensor(vortex)
neutral = NeutralSurface(strain)
neutral.UpdatePipeline()
src = tensorscope.vtkSullivanVortexSource()
src.SetDimensions(*DIMS)
ros = tensorscope.vtkRateOfStrainTensor()
ros.SetInputConnection(src.GetOutputPort())
ns = tensorscope.vtkNeutralSurface()
ns.SetInputConnection(ros.GetOutputPort())
ns.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
ns.Update()
compare("neutral", neutral, ns.GetOutput())

# With MinimumStrength the threshold is relative to the largest deviator over
# all pieces: the same part of the surface as in one process (the tornado's
# strain is strongest in one corner, so the pieces' own maxima differ).
TDIMS = [24, 24, 24]
tornado_strain = RateOfStrainTensor(Tornado(Dimensions=TDIMS))
strong = NeutralSurface(tornado_strain, MinimumStrength=0.3)
strong.UpdatePipeline()
tsrc = tensorscope.vtkTornadoSource()
tsrc.SetDimensions(*TDIMS)
tros = tensorscope.vtkRateOfStrainTensor()
tros.SetInputConnection(tsrc.GetOutputPort())
tns = tensorscope.vtkNeutralSurface()
tns.SetInputConnection(tros.GetOutputPort())
tns.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
tns.Update()
whole = tns.GetOutput().GetNumberOfCells()
tns.SetMinimumStrength(0.3)
tns.Update()
check(0 < tns.GetOutput().GetNumberOfCells() < whole, "MinimumStrength 0.3 keeps a part of the surface")
compare("tornado neutral, MinimumStrength 0.3", strong, tns.GetOutput())

# Traceless: empty (with a warning) for the divergence-free vortex ...
traceless = TracelessSurface(strain)
traceless.UpdatePipeline()
check(traceless.GetDataInformation().GetNumberOfCells() == 0, "Sullivan: traceless surface not empty")

# ... and the plane of a linear field with trace 3 (0.1 + x + 0.5 y).
T0, TX, TY = [0.1, 0, 0, 0, 0.1, 0, 0, 0, 0.1], [1, 0.2, 0, 0.2, 1, 0, 0, 0, 1], [0.5, 0, 0, 0, 0.5, 0, 0, 0, 0.5]
field = LinearTensorField(Dimensions=[17, 17, 17], T0=T0, Tx=TX, Ty=TY)
plane = TracelessSurface(field)
plane.UpdatePipeline()
lin = tensorscope.vtkLinearTensorFieldSource()
lin.SetDimensions(17, 17, 17)
lin.SetT0(T0)
lin.SetTx(TX)
lin.SetTy(TY)
ts = tensorscope.vtkTracelessSurface()
ts.SetInputConnection(lin.GetOutputPort())
ts.Update()
compare("traceless", plane, ts.GetOutput())

# Noise: a deterministic noise (a function of the position: the same on
# every piece and in serial) on the velocity before the rate of strain, and
# on the tensors of the linear field. The noise floors are estimated over
# both pieces, and the noise-limited tetrahedra, the refinement stopped at
# the noise, the triangle budget and the traceless surface's significance
# are decided as in one process.
NOISE = """
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy, numpy_to_vtk
img = self.GetInputDataObject(0, 0)
out = self.GetOutputDataObject(0)
out.ShallowCopy(img)
noisy = add_noise(img, NAME, AMPLITUDE)
out.GetPointData().AddArray(noisy)
"""
NOISE_FUNCTION = """
def add_noise(img, name, amplitude):
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy, numpy_to_vtk
    e, o, h = img.GetExtent(), img.GetOrigin(), img.GetSpacing()
    k, j, i = np.meshgrid(*[np.arange(e[2 * a], e[2 * a + 1] + 1) for a in (2, 1, 0)], indexing="ij")
    x = [(o[a] + h[a] * idx).ravel() for a, idx in ((0, i), (1, j), (2, k))]
    v = vtk_to_numpy(img.GetPointData().GetArray(name)).astype(np.float64).reshape(len(x[0]), -1).copy()
    nc = v.shape[1]
    pairs = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)] if nc == 9 else [(c, None) for c in range(nc)]
    for c, (r, q) in enumerate(pairs):
        u = np.sin(12.9898 * x[0] + 78.233 * x[1] + 37.719 * x[2] + 11.0 * c) * 43758.5453
        n = amplitude * 2.0 * (u - np.floor(u) - 0.5)
        if q is None:
            v[:, r] += n
        else:
            v[:, 3 * r + q] += n
            if q != r:
                v[:, 3 * q + r] += n
    a = numpy_to_vtk(v, deep=1)
    a.SetName(name)
    return a
"""
exec(NOISE_FUNCTION)


def noisy_proxy(source, name, amplitude):
    f = ProgrammableFilter(source)
    f.Script = NOISE_FUNCTION + NOISE.replace("NAME", repr(name)).replace("AMPLITUDE", repr(amplitude))
    f.CopyArrays = 0
    return f


def noisy_serial(algorithm, name, amplitude):
    algorithm.Update()
    img = algorithm.GetOutputDataObject(0)
    copy = img.NewInstance()
    copy.ShallowCopy(img)
    copy.GetPointData().AddArray(add_noise(img, name, amplitude))
    return copy


noisy_vortex = noisy_proxy(SullivanVortex(Dimensions=DIMS), "Velocity", 0.1)
# (the rate of strain's noise floor off: the neutral surface estimates it
# from the tensors, collectively)
noisy_strain = RateOfStrainTensor(noisy_vortex, EstimateNoise=0)
noisy_strain.Vectors = ["POINTS", "Velocity"]
noisy_neutral = NeutralSurface(noisy_strain)
noisy_neutral.UpdatePipeline()
nsrc = tensorscope.vtkSullivanVortexSource()
nsrc.SetDimensions(*DIMS)
nros = tensorscope.vtkRateOfStrainTensor()
nros.SetEstimateNoise(False)
nros.SetInputData(noisy_serial(nsrc, "Velocity", 0.1))
nros.SetInputArrayToProcess(0, 0, 0, 0, "Velocity")
nns = tensorscope.vtkNeutralSurface()
nns.SetInputConnection(nros.GetOutputPort())
nns.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
nns.Update()
fd = nns.GetOutput().GetFieldData()
print("noisy neutral: noise floor %.6g, %d noise-limited, %d noise tetrahedra, depth %d"
      % (fd.GetArray("NoiseFloor").GetTuple1(0), fd.GetArray("NoiseLimitedTetrahedra").GetTuple1(0),
         fd.GetArray("NoiseTetrahedra").GetTuple1(0), fd.GetArray("RefinementDepthUsed").GetTuple1(0)))
check(fd.GetArray("NoiseFloorSource").GetTuple1(0) == 0 and fd.GetArray("NoiseLimitedTetrahedra").GetTuple1(0) > 0,
      "noisy neutral: an estimated noise floor and noise-limited tetrahedra expected")
piece = servermanager.Fetch(noisy_neutral, 0).GetFieldData()
for name in ("NoiseFloor", "NoiseLimitedTetrahedra", "NoiseTetrahedra", "CrossedTetrahedra", "RefinementDepthUsed"):
    check(piece.GetArray(name).GetTuple1(0) == fd.GetArray(name).GetTuple1(0),
          "noisy neutral: %s %r on rank 0, %r serial" % (name, piece.GetArray(name).GetTuple1(0),
                                                         fd.GetArray(name).GetTuple1(0)))
compare("noisy neutral", noisy_neutral, nns.GetOutput())

T0N, TXN, TYN = [0.4, 0.1, 0, 0.1, 0.1, 0, 0, 0, -0.2], [0.5, 0, 0, 0, 0.2, 0, 0, 0, -0.2], [0.0, 0.3, 0, 0.3, -0.3, 0, 0, 0, 0]
noisy_field = noisy_proxy(LinearTensorField(Dimensions=[17, 17, 17], T0=T0N, Tx=TXN, Ty=TYN), "Tensor", 0.02)
noisy_plane = TracelessSurface(noisy_field)
noisy_plane.Tensors = ["POINTS", "Tensor"]
noisy_plane.UpdatePipeline()
nlin = tensorscope.vtkLinearTensorFieldSource()
nlin.SetDimensions(17, 17, 17)
nlin.SetT0(T0N)
nlin.SetTx(TXN)
nlin.SetTy(TYN)
nts = tensorscope.vtkTracelessSurface()
nts.SetInputData(noisy_serial(nlin, "Tensor", 0.02))
nts.SetInputArrayToProcess(0, 0, 0, 0, "Tensor")
nts.Update()
tfd = nts.GetOutput().GetFieldData()
print("noisy traceless: trace noise floor %.6g, %d triangles dropped"
      % (tfd.GetArray("TraceNoiseFloor").GetTuple1(0), tfd.GetArray("InsignificantTriangles").GetTuple1(0)))
tpiece = servermanager.Fetch(noisy_plane, 0).GetFieldData()
check(tpiece.GetArray("TraceNoiseFloor").GetTuple1(0) == tfd.GetArray("TraceNoiseFloor").GetTuple1(0),
      "noisy traceless: trace noise floor differs from serial")
compare("noisy traceless", noisy_plane, nts.GetOutput())

finish("MPI.Surfaces")
