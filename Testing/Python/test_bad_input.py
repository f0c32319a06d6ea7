"""Bad input from Python: a clear error, a failed update, no crash."""
import math
import sys

import tensorscope
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand, vtkDoubleArray
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPolyData
from vtkmodules.vtkCommonCore import vtkPoints


class Errors:
    """Collects the vtkErrorMacro messages of a filter and its executive."""

    def __init__(self, obj):
        self.messages = []

        @calldata_type(VTK_STRING)
        def on_error(caller, event, calldata):
            self.messages.append(str(calldata))

        self.callback = on_error
        obj.AddObserver(vtkCommand.ErrorEvent, on_error)
        obj.GetExecutive().AddObserver(vtkCommand.ErrorEvent, on_error)


def image(dims, components, name="Velocity", bad=None, everywhere=False):
    img = vtkImageData()
    img.SetDimensions(*dims)
    a = vtkDoubleArray()
    a.SetName(name)
    a.SetNumberOfComponents(components)
    a.SetNumberOfTuples(img.GetNumberOfPoints())
    a.Fill(0.5)
    if bad is not None and everywhere:
        a.Fill(bad)
    elif bad is not None:
        a.SetComponent(3, 0, bad)
    img.GetPointData().AddArray(a)
    return img


def expect_error(filter_class, data, array, text):
    f = filter_class()
    errors = Errors(f)
    f.SetInputData(data)
    f.SetInputArrayToProcess(0, 0, 0, 0, array)
    ok = f.GetExecutive().Update()
    joined = " | ".join(errors.messages)
    assert ok == 0, (filter_class.__name__, text)
    assert text in joined, (text, joined)


cloud = vtkPolyData()
pts = vtkPoints()
for i in range(5):
    pts.InsertNextPoint(i, 2 * i, 3 * i)
cloud.SetPoints(pts)
vel = vtkDoubleArray()
vel.SetName("Velocity")
vel.SetNumberOfComponents(3)
vel.SetNumberOfTuples(5)
vel.Fill(1.0)
cloud.GetPointData().AddArray(vel)

S = tensorscope.vtkRateOfStrainTensor
I = tensorscope.vtkTensorInvariants
expect_error(S, image((4, 4, 4), 3), "Missing", "no point data array 'Missing'")
expect_error(S, image((4, 4, 4), 2), "Velocity", "has 2 components")
# Missing everywhere is an error; a few missing values are not (see below).
expect_error(S, image((4, 4, 4), 3, bad=math.nan, everywhere=True), "Velocity", "nothing is left")
expect_error(S, image((4, 4, 4), 3, bad=math.inf, everywhere=True), "Velocity", "nothing is left")
expect_error(S, vtkImageData(), "Velocity", "empty")
expect_error(S, image((6, 6, 1), 3), "Velocity", "2D grid")
expect_error(S, cloud, "Velocity", "no cells")
expect_error(I, image((4, 4, 4), 3), "Velocity", "has 3 components; expected 6 or 9")
expect_error(I, image((4, 4, 4), 9, "T", bad=math.nan, everywhere=True), "T", "nothing is left")
# A missing value is left out: NaN tensors where the gradient needs it,
# counted, and NaN invariants there.
s = S()
s.SetInputData(image((6, 6, 6), 3, bad=math.nan))
s.SetInputArrayToProcess(0, 0, 0, 0, "Velocity")
s.Update()
fd = s.GetOutput().GetFieldData()
assert fd.GetArray("MissingValues").GetValue(0) == 1, fd.GetArray("MissingValues").GetValue(0)
assert fd.GetArray("MissingTensors").GetValue(0) >= 1
i = I()
i.SetInputConnection(s.GetOutputPort())
i.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
i.Update()
cls = i.GetOutput().GetPointData().GetArray("TensorClass")
assert any(cls.GetValue(k) == -1 for k in range(cls.GetNumberOfTuples()))
print("bad input handled")
