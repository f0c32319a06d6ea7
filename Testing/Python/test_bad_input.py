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


def image(dims, components, name="Velocity", bad=None):
    img = vtkImageData()
    img.SetDimensions(*dims)
    a = vtkDoubleArray()
    a.SetName(name)
    a.SetNumberOfComponents(components)
    a.SetNumberOfTuples(img.GetNumberOfPoints())
    a.Fill(0.5)
    if bad is not None:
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
expect_error(S, image((4, 4, 4), 3, bad=math.nan), "Velocity", "NaN or Inf")
expect_error(S, image((4, 4, 4), 3, bad=math.inf), "Velocity", "NaN or Inf")
expect_error(S, vtkImageData(), "Velocity", "empty")
expect_error(S, image((6, 6, 1), 3), "Velocity", "2D grid")
expect_error(S, cloud, "Velocity", "no cells")
expect_error(I, image((4, 4, 4), 3), "Velocity", "has 3 components; expected 6 or 9")
expect_error(I, image((4, 4, 4), 9, "T", bad=math.nan), "T", "NaN or Inf")
print("bad input handled")
