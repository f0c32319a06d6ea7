"""N-RoSy LIC 2D through the ParaView plugin (pvbatch): proxy with label,
TensorScope menu hint and documentation for every property, XML defaults
equal to the C++ defaults, every property reaching the VTK object, the same
image as the `tensorscope` Python package bit for bit, and a bad input (N < 0)
giving an error and an empty output without a crash."""
import builtins

import numpy as np
import tspv
from paraview import servermanager
from paraview.simple import *
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData

import tensorscope

tspv.load_plugin(globals())
T = tspv.Checker("ParaView.NRoSyLIC")

pxm = servermanager.ProxyManager()
proxy = pxm.SMProxyManager.GetPrototypeProxy("filters", "NRoSyLIC2D")
T.check(proxy is not None, "proxy filters/NRoSyLIC2D is not defined")
if proxy is not None:
    T.check(proxy.GetXMLLabel() == "N-RoSy LIC 2D", "label %s" % proxy.GetXMLLabel())
    hints = proxy.GetHints()
    menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
    T.check(menu is not None and menu.GetAttribute("category") == "TensorScope", "not in the TensorScope menu")
    doc = proxy.GetDocumentation()
    T.check(bool(doc.GetShortHelp()) and bool(doc.GetLongHelp()) and bool(doc.GetDescription()),
            "documentation missing")
    it = proxy.NewPropertyIterator()
    it.Begin()
    while not it.IsAtEnd():
        p = it.GetProperty()
        if not p.GetInformationOnly():
            d = p.GetDocumentation()
            T.check(bool(d and d.GetDescription() and d.GetDescription().strip()),
                    "%s: property has no <Documentation>" % it.GetKey())
        it.Next()

# A 4-RoSy with a +1/4 and a -1/4 singularity: w = (z - a) conj(z - b).
n, size = 4, 64
ys, xs = np.mgrid[0:size, 0:size].astype(float)
z = (xs - 20.3) + 1j * (ys - 30.1)
zb = (xs - 45.2) + 1j * (ys - 34.7)
w = z * np.conj(zb)
theta = np.angle(w) / n
member = np.zeros((size * size, 3))
member[:, 0] = (np.abs(w) * np.cos(theta)).ravel()
member[:, 1] = (np.abs(w) * np.sin(theta)).ravel()
image = vtkImageData()
image.SetDimensions(size, size, 1)
array = numpy_to_vtk(member, deep=True)
array.SetName("member")
image.GetPointData().AddArray(array)

source = PVTrivialProducer()
source.GetClientSideObject().SetOutput(image)
lic = NRoSyLIC2D(Input=source)
lic.MemberVectors = ["POINTS", "member"]
lic.Order = n
lic.KernelLength = 12.0
lic.OutputIntermediates = 1
lic.UpdatePipeline()
out = servermanager.Fetch(lic)
T.check(out.GetDimensions() == (size, size, 1), "dimensions %s" % (out.GetDimensions(),))
pv = vtk_to_numpy(out.GetPointData().GetArray("LIC"))
for name in ("I0", "I1", "IPrime0", "IPrime1", "I", "IPrime", "WeightI"):
    T.check(out.GetPointData().GetArray(name) is not None, "no intermediate array %s" % name)

cpp = tensorscope.vtkNRoSyLIC2D()
cpp.SetInputData(image)
cpp.SetInputArrayToProcess(0, 0, 0, 0, "member")
cpp.SetOrder(n)
cpp.SetKernelLength(12.0)
cpp.Update()
py = vtk_to_numpy(cpp.GetOutput().GetPointData().GetArray("LIC"))
T.check(np.array_equal(pv, py), "ParaView and Python images differ (max %g)" % float(np.abs(pv - py).max()))
T.check(abs(float(pv.mean()) - 0.5) < 0.05, "mean %g" % float(pv.mean()))
T.check(float(pv.std()) > 0.1, "contrast: std %g" % float(pv.std()))

# Bad input: N < 0 -> error, empty output, no crash.
bad = NRoSyLIC2D(Input=source)
bad.MemberVectors = ["POINTS", "member"]
bad.Order = -1
bad.UpdatePipeline()
T.check(bad.GetDataInformation().GetNumberOfPoints() == 0, "N < 0: output not empty")


def raw(p, pname):
    sm = p.GetProperty(pname).SMProperty
    return [sm.GetElement(i) for i in range(sm.GetNumberOfElements())]


values = {"Order": 3, "KernelLength": 9.0, "StepSize": 0.25, "NoiseResolution": 32, "Seed": 7,
          "ContrastCorrection": 0, "ContrastEnhancement": 1.0, "OutputIntermediates": 1, "Naive": 1,
          "FastLIC": 1, "Resolution": 64}
fresh = NRoSyLIC2D(Input=source)
listed = [p for p in fresh.ListProperties() if p not in ("Input", "MemberVectors")]
T.check(sorted(listed) == sorted(values), "properties %s, tested %s" % (listed, sorted(values)))
reference = tensorscope.vtkNRoSyLIC2D()
for pname in values:
    got = raw(fresh, pname)
    want = getattr(reference, "Get" + pname)()
    T.check(len(got) == 1 and builtins.abs(float(got[0]) - float(want)) < 1e-12,
            "%s: XML default %r != C++ default %r" % (pname, got, want))
fresh.MemberVectors = ["POINTS", "member"]
for pname, value in values.items():
    fresh.GetProperty(pname).SetData(value)
fresh.UpdatePipeline()
obj = fresh.GetClientSideObject()
for pname, value in values.items():
    T.check(builtins.abs(float(getattr(obj, "Get" + pname)()) - float(value)) < 1e-12,
            "%s: set %r, the VTK object has %r" % (pname, value, getattr(obj, "Get" + pname)()))
T.finish()
