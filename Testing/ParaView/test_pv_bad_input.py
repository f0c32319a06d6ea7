"""ParaView.BadInput: bad input through the proxies reports an error, gives an
empty output (no partial garbage) and does not bring pvbatch down; the same
proxy works again once the input is fixed.

Cases: RateOfStrainTensor given a 2-component array, a missing array, a
1-component array, an array with a NaN, a 2D image (not volumetric);
TensorInvariants given a 3-component array and a missing array;
TensorSmoothing given a missing array and an array whose values are all
NaN (a NaN in some values is no error: they are filled and counted in the
field data MissingValues). Errors are
captured with ErrorEvent observers on the VTK object behind the proxy and on
the vtkOutputWindow."""
import builtins  # ProgrammableFilter scripts shadow all/max/abs in __main__ (pvbatch)
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import tspv  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

tspv.load_plugin(globals())
T = tspv.Checker("ParaView.BadInput")

src = SullivanVortex(Dimensions=[10, 10, 10])
src.UpdatePipeline()
# Extra arrays: 'Velocity2' (2 components), 'Speed' (1), 'VelocityNaN' (3, one NaN).
extra = ProgrammableFilter(src)
extra.Script = """
from vtkmodules.numpy_interface import dataset_adapter as dsa
import numpy as np
inp = dsa.WrapDataObject(self.GetInputDataObject(0, 0))
out = self.GetOutputDataObject(0)
out.ShallowCopy(inp.VTKObject)
v = np.asarray(inp.PointData['Velocity'])
o = dsa.WrapDataObject(out)
o.PointData.append(np.ascontiguousarray(v[:, :2]), 'Velocity2')
o.PointData.append(np.ascontiguousarray(np.linalg.norm(v, axis=1)), 'Speed')
bad = v.copy()
bad[17, 1] = np.nan
o.PointData.append(bad, 'VelocityNaN')
o.PointData.append(np.full(len(v), np.nan), 'AllNaN')
"""
extra.UpdatePipeline()


def expect_failure(proxy, selection_property, selection, what, expected_words):
    setattr(proxy, selection_property, selection)
    obj = proxy.GetClientSideObject()
    capture = tspv.ErrorCapture(obj)
    try:
        proxy.UpdatePipeline()  # must not raise nor crash
    finally:
        capture.close()
    text = capture.text()
    lines = [l for l in text.splitlines() if l.strip() and not l.startswith("ERROR: In ")]
    print("%s -> %s" % (what, lines[0] if lines else "(no error)"))
    T.check(text != "", "%s: no error reported" % what)
    low = text.lower()
    T.check(builtins.all(w.lower() in low for w in expected_words),
            "%s: error %r does not mention %s" % (what, text, expected_words))
    out = obj.GetOutputDataObject(0)
    T.check(out is not None and out.GetNumberOfPoints() == 0,
            "%s: output should be empty, has %d points" % (what, out.GetNumberOfPoints() if out else -1))
    info = proxy.GetDataInformation()
    T.check(info.GetNumberOfPoints() == 0, "%s: data information reports %d points"
            % (what, info.GetNumberOfPoints()))


ros = RateOfStrainTensor(extra)
expect_failure(ros, "Vectors", ["POINTS", "Velocity2"], "RateOfStrainTensor, 2-component array",
               ["Velocity2", "2"])
expect_failure(ros, "Vectors", ["POINTS", "NoSuchArray"], "RateOfStrainTensor, missing array",
               ["NoSuchArray"])
expect_failure(ros, "Vectors", ["POINTS", "Speed"], "RateOfStrainTensor, 1-component array", ["Speed"])
expect_failure(ros, "Vectors", ["POINTS", "AllNaN"], "RateOfStrainTensor, every value NaN",
               ["AllNaN", "NaN"])
# (["CELLS", "Velocity"] is no error in ParaView: its post filter converts the
# point array to cell data on request.)

# Recovers once the selection is fixed.
ros.Vectors = ["POINTS", "Velocity"]
ros.UpdatePipeline()
out = ros.GetClientSideObject().GetOutputDataObject(0)
T.check(out.GetNumberOfPoints() == 1000 and out.GetPointData().GetArray("RateOfStrain") is not None,
        "RateOfStrainTensor does not recover after bad input")

# A 2D image: derivatives along z are undefined.
flat = SullivanVortex(Dimensions=[10, 10, 1])
flat.UpdatePipeline()
ros2d = RateOfStrainTensor(flat)
expect_failure(ros2d, "Vectors", ["POINTS", "Velocity"], "RateOfStrainTensor, 2D image", ["2D", "3D"])

inv = TensorInvariants(ros)
expect_failure(inv, "Tensors", ["POINTS", "Velocity"], "TensorInvariants, 3-component array", ["Velocity", "3"])
expect_failure(inv, "Tensors", ["POINTS", "NoSuchTensor"], "TensorInvariants, missing array", ["NoSuchTensor"])
inv.Tensors = ["POINTS", "RateOfStrain"]
inv.UpdatePipeline()
out = inv.GetClientSideObject().GetOutputDataObject(0)
T.check(out.GetNumberOfPoints() == 1000 and out.GetPointData().GetArray("Mode") is not None,
        "TensorInvariants does not recover after bad input")

sm = TensorSmoothing(extra)
expect_failure(sm, "Array", ["POINTS", "NoSuchArray"], "TensorSmoothing, missing array", ["NoSuchArray"])
expect_failure(sm, "Array", ["POINTS", "AllNaN"], "TensorSmoothing, every value NaN", ["AllNaN", "missing"])
sm.Array = ["POINTS", "VelocityNaN"]
sm.UpdatePipeline()
out = sm.GetClientSideObject().GetOutputDataObject(0)
T.check(out.GetNumberOfPoints() == 1000 and out.GetFieldData().GetArray("MissingValues") is not None
        and out.GetFieldData().GetArray("MissingValues").GetTuple1(0) == 1
        and out.GetFieldData().GetArray("UnfilledValues").GetTuple1(0) == 0,
        "TensorSmoothing: one NaN should be filled and counted (MissingValues 1, UnfilledValues 0)")

# Downstream of a failed filter: the error is reported and a TensorInvariants
# fed by the failed RateOfStrainTensor has an empty output. (An existing
# downstream proxy that had already executed keeps its previous output: the
# VTK executive does not call RequestData below a failed filter.)
ros.Vectors = ["POINTS", "Velocity2"]
capture = tspv.ErrorCapture(ros.GetClientSideObject())
inv.UpdatePipeline()
capture.close()
T.check(capture.text() != "", "a failure upstream of TensorInvariants was not reported")
inv_new = TensorInvariants(ros)
inv_new.Tensors = ["POINTS", "RateOfStrain"]
capture = tspv.ErrorCapture(ros.GetClientSideObject(), inv_new.GetClientSideObject())
inv_new.UpdatePipeline()
capture.close()
out = inv_new.GetClientSideObject().GetOutputDataObject(0)
T.check(capture.text() != "" and out.GetNumberOfPoints() == 0,
        "TensorInvariants below a failed RateOfStrainTensor: %d points, errors %r"
        % (out.GetNumberOfPoints(), capture.text()[:200]))

T.finish()
