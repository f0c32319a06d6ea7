"""Traceless Superquadric Glyphs through the ParaView plugin: the proxy with
label, TensorScope menu hint and documentation for every property, XML
defaults equal to the C++ defaults, every property reaching the VTK object,
the same glyphs as the `tensorscope` Python package on a slice of the
Sullivan vortex, the GPU mapper from a pvbatch script, and bad input."""
import builtins
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import tspv  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

import tensorscope  # noqa: E402

tspv.load_plugin(globals())
T = tspv.Checker("ParaView.Glyphs")

NAME = "TracelessSuperquadricGlyphs"
pxm = servermanager.ProxyManager()
proxy = pxm.SMProxyManager.GetPrototypeProxy("filters", NAME)
T.check(proxy is not None, "proxy filters/%s is not defined" % NAME)
if proxy is not None:
    T.check(proxy.GetXMLLabel() == "Traceless Superquadric Glyphs", "label %s" % proxy.GetXMLLabel())
    hints = proxy.GetHints()
    menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
    T.check(menu is not None and menu.GetAttribute("category") == "TensorScope",
            "not in the TensorScope menu")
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


def raw(proxy, pname):
    sm = proxy.GetProperty(pname).SMProperty
    return [sm.GetElement(i) for i in range(sm.GetNumberOfElements())]


# The Sullivan vortex' rate of strain on a vertical slice (Fig. 6.1b).
vortex = SullivanVortex(Dimensions=[24, 24, 16])
strain = RateOfStrainTensor(Input=vortex)
strain.UpdatePipeline()
b = strain.GetDataInformation().GetBounds()
center = [0.5 * (b[2 * a] + b[2 * a + 1]) for a in range(3)]
plane = Slice(Input=strain)
plane.SliceType = "Plane"
plane.SliceType.Origin = center
plane.SliceType.Normal = [0.0, 1.0, 0.0]
glyphs = TracelessSuperquadricGlyphs(Input=plane)
glyphs.ScaleFactor = 0.05
glyphs.SamplingMode = "Stride"
glyphs.Stride = 3
glyphs.UpdatePipeline()
pv_out = servermanager.Fetch(glyphs)
T.check(pv_out.GetNumberOfPoints() > 0, "no glyphs on the slice")

# The same with the Python package.
plane_data = servermanager.Fetch(plane)
f = tensorscope.vtkTracelessSuperquadricGlyphs()
f.SetInputData(plane_data)
f.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
f.SetScaleFactor(0.05)
f.SetSamplingModeToStride()
f.SetStride(3)
f.Update()
py_out = f.GetOutput()
T.check(pv_out.GetNumberOfPoints() == py_out.GetNumberOfPoints(),
        "ParaView %d points, Python %d" % (pv_out.GetNumberOfPoints(), py_out.GetNumberOfPoints()))
worst = 0.0
for i in range(0, builtins.min(pv_out.GetNumberOfPoints(), py_out.GetNumberOfPoints()), 7):
    p, q = pv_out.GetPoint(i), py_out.GetPoint(i)
    worst = builtins.max([worst] + [builtins.abs(p[k] - q[k]) for k in range(3)])
T.check(worst == 0.0, "ParaView and Python glyphs differ by %g" % worst)
for array in ("Normals", "GlyphColors", "GlyphBand", "InputPointId", "Trace", "Magnitude",
              "DeviatorMagnitude", "Mode", "LuneTheta", "LunePhi", "TensorClass"):
    T.check(pv_out.GetPointData().GetArray(array) is not None, "no point array %s" % array)

# XML defaults == C++ defaults; every property reaches the VTK object.
cpp = tensorscope.vtkTracelessSuperquadricGlyphs()
values = {"GlyphType": 2, "Traceless": 0, "ScaleFactor": 0.25, "ScaleByMagnitude": 0,
          "ClampScaling": 1, "MaxRadius": 0.5, "MinimumRadius": 0.2, "ThetaResolution": 12,
          "PhiResolution": 6, "EdgeSharpness": 0.5, "Gamma": 2.0, "SamplingMode": 2, "Stride": 2,
          "MaximumNumberOfGlyphs": 50, "Seed": 3, "ComputeNormals": 0, "ColorGlyphs": 0,
          "Bands": 0, "BandWidth": 0.1, "NeutralWidth": 0.2, "LinearColor": [0.0, 1.0, 0.0],
          "PlanarColor": [1.0, 0.0, 0.0], "NeutralColor": [0.5, 0.5, 0.5], "BodyLightness": 0.3,
          "CopyInvariants": 0, "OutputPointsPrecision": 1}
fresh = TracelessSuperquadricGlyphs(Input=plane)
listed = [p for p in fresh.ListProperties() if p not in ("Input", "SelectInputTensors", "Tensors")]
T.check(sorted(listed) == sorted(values), "properties %s, tested %s" % (sorted(listed), sorted(values)))
for pname in values:
    got = raw(fresh, pname)
    expected = getattr(cpp, "Get" + pname)()
    expected = list(expected) if isinstance(expected, tuple) else [expected]
    same = len(got) == len(expected) and builtins.all(
        builtins.abs(float(a) - float(c)) <= 1e-15 * builtins.max(1.0, builtins.abs(float(c)))
        for a, c in zip(got, expected))
    T.check(same, "%s: XML default %r != C++ default %r" % (pname, got, expected))
for pname, value in values.items():
    fresh.GetProperty(pname).SetData(value)
fresh.UpdatePipeline()
obj = fresh.GetClientSideObject()
for pname, value in values.items():
    got = getattr(obj, "Get" + pname)()
    got = list(got) if isinstance(got, tuple) else [got]
    want = value if isinstance(value, list) else [value]
    T.check(builtins.all(builtins.abs(float(a) - float(c)) < 1e-15 for a, c in zip(got, want)),
            "%s: set %r, the VTK object has %r" % (pname, want, got))
T.check(fresh.GetDataInformation().GetNumberOfPoints() == 50 * 12 * 7,
        "random sampling of 50 glyphs: %d points" % fresh.GetDataInformation().GetNumberOfPoints())

# The GPU mapper from a pvbatch script (plain VTK rendering of the slice).
mapper = tensorscope.vtkTracelessGlyphMapper()
mapper.SetInputData(plane_data)
mapper.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
mapper.GetGlyphSettings().SetScaleFactor(0.05)
mapper.GetGlyphSettings().SetSamplingModeToStride()
mapper.GetGlyphSettings().SetStride(3)
from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer, vtkRenderWindow  # noqa: E402
import vtkmodules.vtkRenderingOpenGL2  # noqa: E402,F401
actor = vtkActor()
actor.SetMapper(mapper)
ren = vtkRenderer()
ren.AddActor(actor)
win = vtkRenderWindow()
win.SetOffScreenRendering(1)
win.SetSize(200, 150)
win.AddRenderer(ren)
win.Render()
glyph_count = pv_out.GetNumberOfPoints() // (16 * 9)
T.check(mapper.GetNumberOfGlyphs() == glyph_count,
        "mapper drew %d glyphs, the filter made %d" % (mapper.GetNumberOfGlyphs(), glyph_count))
T.check(mapper.GetGPUMemorySize() > 0, "mapper uploaded nothing")
win.Finalize()

# Bad input: a data set without tensors gives an error, empty output, no crash.
errors = tspv.ErrorCapture()
bad = TracelessSuperquadricGlyphs(Input=vortex)
bad.UpdatePipeline()
T.check("no input array selected" in errors.text() or "no point data array" in errors.text(),
        "no error for a data set without tensors: %r" % errors.text())
T.check(bad.GetDataInformation().GetNumberOfPoints() == 0, "partial output without tensors")
errors.close()
T.finish()
