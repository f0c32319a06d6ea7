"""ParaView.Consistency: the plugin's proxies give the answer of the C++
classes, and a known answer.

1. SullivanVortex -> RateOfStrainTensor -> TensorInvariants at 24^3 through
   the proxies (result fetched with servermanager.Fetch) equals the same
   pipeline built from the `tensorscope` Python package in the same pvbatch:
   RateOfStrain, Vorticity, Divergence, Eigenvalues, Mode, LuneTheta,
   TensorClass, max |difference| <= 1e-12 max |value|. Also with TwoVortices
   on, and through a 6-component (XX, YY, ZZ, XY, YZ, XZ) copy of the tensor.
2. ABC flow at 64^3 on [0, 2 pi]^3: RateOfStrain against the analytic strain
   S_xy = (B cos x - C sin y)/2, S_xz = (A cos z - B sin x)/2,
   S_yz = (C cos y - A sin z)/2, S_ii = 0, at interior points (central
   differences there, error about h^2/6 ~ 1.7e-3 relative): <= 1e-2 relative
   to max |S|; Vorticity against curl u = u, and Divergence ~ 0.
"""
import math
import builtins  # ProgrammableFilter scripts shadow all/max/abs in __main__ (pvbatch)
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402

import tspv  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

import tensorscope  # noqa: E402

tspv.load_plugin(globals())
T = tspv.Checker("ParaView.Consistency")

COMPARED = ["RateOfStrain", "Vorticity", "Divergence", "Eigenvalues", "Mode", "LuneTheta",
            "TensorClass", "MajorEigenvector"]


def direct_pipeline(n, two):
    src = tensorscope.vtkSullivanVortexSource()
    src.SetDimensions(n, n, n)
    if two:
        src.SetTwoVortices(True)
        src.SetVortexCenter(-2.0, 0.0)
    ros = tensorscope.vtkRateOfStrainTensor()
    ros.SetInputConnection(src.GetOutputPort())
    inv = tensorscope.vtkTensorInvariants()
    inv.SetInputConnection(ros.GetOutputPort())
    inv.Update()
    return inv.GetOutput()


def proxy_pipeline(n, two):
    src = SullivanVortex(Dimensions=[n, n, n])
    if two:
        src.TwoVortices = 1
        src.VortexCenter = [-2.0, 0.0]
    src.UpdatePipeline()
    ros = RateOfStrainTensor(src)
    ros.Vectors = ["POINTS", "Velocity"]
    ros.UpdatePipeline()
    inv = TensorInvariants(ros)
    inv.Tensors = ["POINTS", "RateOfStrain"]
    return ros, inv, tspv.fetch(inv)


for two in (False, True):
    n = 24
    label = "two Sullivan vortices" if two else "Sullivan vortex"
    t0 = time.time()
    ros_proxy, inv_proxy, fetched = proxy_pipeline(n, two)
    t1 = time.time()
    direct = direct_pipeline(n, two)
    t2 = time.time()
    print("%s %d^3: proxies + Fetch %.3f s, tensorscope package %.3f s" % (label, n, t1 - t0, t2 - t1))
    T.check(fetched.IsA("vtkImageData") and fetched.GetNumberOfPoints() == n ** 3,
            "%s: fetched %s with %d points" % (label, fetched.GetClassName(), fetched.GetNumberOfPoints()))
    for name in COMPARED:
        a = tspv.point_array(fetched, name)
        b = tspv.point_array(direct, name)
        if not T.check(a is not None and b is not None and a.shape == b.shape,
                       "%s: array %s missing or of another shape" % (label, name)):
            continue
        rel = tspv.relative_difference(a, b)
        print("  %-16s max |proxy - direct| / max |direct| = %.3g (max |direct| = %.4g)"
              % (name, rel, np.max(np.abs(b))))
        T.check(rel <= 1e-12, "%s: %s differs by %.3g relative" % (label, name, rel))
    # Sanity: a traceless strain (incompressible flow, up to discretization).
    S = tspv.point_array(fetched, "RateOfStrain")
    T.check(np.all(np.isfinite(S)) and np.max(np.abs(S)) > 0.1, "%s: RateOfStrain not finite/non-trivial" % label)
    mode = tspv.point_array(fetched, "Mode")
    T.check(np.all(mode >= -1 - 1e-12) and np.all(mode <= 1 + 1e-12), "%s: Mode outside [-1, 1]" % label)

    if not two:
        # The same tensor given as 6 components (ParaView's symmetric order).
        six = ProgrammableFilter(ros_proxy)
        six.Script = """
from vtkmodules.numpy_interface import dataset_adapter as dsa
import numpy as np
inp = dsa.WrapDataObject(self.GetInputDataObject(0, 0))
out = self.GetOutputDataObject(0)
out.ShallowCopy(inp.VTKObject)
s = np.asarray(inp.PointData['RateOfStrain']).reshape(-1, 9)
dsa.WrapDataObject(out).PointData.append(np.ascontiguousarray(s[:, [0, 4, 8, 1, 5, 2]]), 'S6')
"""
        six.UpdatePipeline()
        inv6 = TensorInvariants(six)
        inv6.Tensors = ["POINTS", "S6"]
        out6 = tspv.fetch(inv6)
        for name in ("Eigenvalues", "Mode", "LuneTheta"):
            a = tspv.point_array(out6, name)
            b = tspv.point_array(direct, name)
            rel = tspv.relative_difference(a, b) if a is not None else float("inf")
            print("  6-component %-10s relative difference %.3g" % (name, rel))
            T.check(rel <= 1e-12, "6-component tensors: %s differs by %.3g" % (name, rel))

# ----------------------------------------------------------------------------
# Known answer: ABC flow.
n = 64
abc = ABCFlow(Dimensions=[n, n, n])
A, B, C = abc.A, abc.B, abc.C
T.check(builtins.abs(A - math.sqrt(3)) < 1e-15 and builtins.abs(B - math.sqrt(2)) < 1e-15 and C == 1.0,
        "ABC defaults A, B, C = %s, %s, %s" % (A, B, C))
abc.UpdatePipeline()
ros = RateOfStrainTensor(abc)
ros.Vectors = ["POINTS", "Velocity"]
t0 = time.time()
out = tspv.fetch(ros)
print("ABC flow %d^3: RateOfStrainTensor + Fetch %.3f s" % (n, time.time() - t0))
S = tspv.point_array(out, "RateOfStrain").reshape(n, n, n, 9)  # index [k, j, i]
W = tspv.point_array(out, "Vorticity").reshape(n, n, n, 3)
U = tspv.point_array(out, "Velocity").reshape(n, n, n, 3)
D = tspv.point_array(out, "Divergence").reshape(n, n, n)
h = 2 * math.pi / (n - 1)
x = np.arange(n) * h
Z, Y, X = np.meshgrid(x, x, x, indexing="ij")
exact = np.zeros((n, n, n, 9))
exact[..., 1] = exact[..., 3] = 0.5 * (B * np.cos(X) - C * np.sin(Y))
exact[..., 2] = exact[..., 6] = 0.5 * (A * np.cos(Z) - B * np.sin(X))
exact[..., 5] = exact[..., 7] = 0.5 * (C * np.cos(Y) - A * np.sin(Z))
inner = (slice(1, -1),) * 3  # central differences there; one-sided on the boundary
scale = np.max(np.abs(exact))
err = np.max(np.abs(S[inner] - exact[inner])) / scale
print("ABC: max |S - S_exact| / max |S_exact| at interior points = %.3g (h^2/6 = %.3g)" % (err, h * h / 6))
T.check(err <= 1e-2, "ABC: RateOfStrain differs from the analytic strain by %.3g relative" % err)
for c, (name, comp) in enumerate([("S_xy", 1), ("S_xz", 2), ("S_yz", 5)]):
    e = np.max(np.abs(S[inner][..., comp] - exact[inner][..., comp])) / scale
    print("  %s: %.3g" % (name, e))
T.check(np.max(np.abs(S[..., [0, 4, 8]])) <= 1e-12 * scale,
        "ABC: diagonal of S should vanish exactly (zero diagonal of grad u)")
werr = np.max(np.abs(W[inner] - U[inner])) / np.max(np.abs(U))
print("ABC: max |curl u - u| / max |u| at interior points = %.3g" % werr)
T.check(werr <= 1e-2, "ABC: vorticity differs from u by %.3g relative" % werr)
T.check(np.max(np.abs(D)) <= 1e-12 * scale, "ABC: divergence %.3g, expected 0" % np.max(np.abs(D)))

T.finish()
