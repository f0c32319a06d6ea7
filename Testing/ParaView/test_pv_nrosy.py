"""N-RoSy filters through the ParaView plugin (issue #7): the proxies exist in
the TensorScope menu with documentation; a designed planar field, its
singularity and separatrices match the `tensorscope` package; the natural
field of the cube has eight singularities of index 1/4 summing to chi = 2;
evenly spaced streamlines and glyphs come out; N <= 0 fails with an empty
output."""
import builtins

import tspv
from paraview import servermanager
from paraview.simple import *

import tensorscope

tspv.load_plugin(globals())
T = tspv.Checker("ParaView.NRoSy")

pxm = servermanager.ProxyManager()
for group, name, label in (("sources", "NRoSyMeshSource", "N-RoSy Mesh Source"),
                           ("filters", "NRoSyBasisField", "N-RoSy Basis Field"),
                           ("filters", "NRoSySingularities", "N-RoSy Singularities"),
                           ("filters", "NRoSySeparatrices", "N-RoSy Separatrices"),
                           ("filters", "NRoSyStreamlines", "N-RoSy Streamlines"),
                           ("filters", "NRoSyGlyphs", "N-RoSy Glyphs")):
    proxy = pxm.SMProxyManager.GetPrototypeProxy(group, name)
    T.check(proxy is not None, "proxy %s/%s is not defined" % (group, name))
    if proxy is None:
        continue
    T.check(proxy.GetXMLLabel() == label, "%s label %s" % (name, proxy.GetXMLLabel()))
    hints = proxy.GetHints()
    menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
    T.check(menu is not None and menu.GetAttribute("category") == "TensorScope",
            "%s is not in the TensorScope menu" % name)
    doc = proxy.GetDocumentation()
    T.check(bool(doc.GetShortHelp()) and bool(doc.GetLongHelp()), "%s: documentation missing" % name)
    it = proxy.NewPropertyIterator()
    it.Begin()
    while not it.IsAtEnd():
        p = it.GetProperty()
        if not p.GetIsInternal() and p.GetXMLName() not in ("Input",):
            d = p.GetDocumentation()
            T.check(d is not None and bool(d.GetDescription().strip()),
                    "%s.%s has no documentation" % (name, it.GetKey()))
        it.Next()

# A designed 3-RoSy on the plane: one element of order -1.
plane = NRoSyMeshSource(MeshType=0, Resolution=24)
design = NRoSyBasisField(plane, Order=3, Elements=[0.1, -0.2, -1, 0.3, 0.5])
sing = NRoSySingularities(design)
sing.UpdatePipeline()
pv_sing = servermanager.Fetch(sing)
T.check(pv_sing.GetNumberOfPoints() == 1, "designed field: %d singularities" % pv_sing.GetNumberOfPoints())
if pv_sing.GetNumberOfPoints() == 1:
    idx = pv_sing.GetPointData().GetArray("Index").GetTuple1(0)
    T.check(abs(idx + 1.0 / 3.0) < 1e-15, "designed field: index %g" % idx)
seps = NRoSySeparatrices(design)
seps.UpdatePipeline()
pv_seps = servermanager.Fetch(seps)
T.check(pv_seps.GetNumberOfLines() == 8, "3-RoSy saddle: %d separatrices, expected 8" % pv_seps.GetNumberOfLines())

src = tensorscope.vtkNRoSyMeshSource()
src.SetMeshType(0)
src.SetResolution(24)
bf = tensorscope.vtkNRoSyBasisField()
bf.SetInputConnection(src.GetOutputPort())
bf.SetOrder(3)
bf.AddElement(0.1, -0.2, -1, 0.3, 0.5)
sp = tensorscope.vtkNRoSySeparatrices()
sp.SetInputConnection(bf.GetOutputPort())
sp.Update()
py_seps = sp.GetOutput()
T.check(py_seps.GetNumberOfPoints() == pv_seps.GetNumberOfPoints(),
        "separatrices: %d points in ParaView, %d in Python" % (pv_seps.GetNumberOfPoints(), py_seps.GetNumberOfPoints()))
worst = 0.0
for i in range(0, builtins.min(pv_seps.GetNumberOfPoints(), py_seps.GetNumberOfPoints()), 5):
    a, b = pv_seps.GetPoint(i), py_seps.GetPoint(i)
    worst = builtins.max([worst] + [abs(a[k] - b[k]) for k in range(3)])
T.check(worst == 0.0, "separatrices differ by %g" % worst)

# The cube's natural 4-RoSy.
cube = NRoSyMeshSource(MeshType=7, Resolution=2)
cs = NRoSySingularities(cube)
cs.UpdatePipeline()
out = servermanager.Fetch(cs)
T.check(out.GetNumberOfPoints() == 8, "cube: %d singularities" % out.GetNumberOfPoints())
T.check(int(out.GetFieldData().GetArray("IndexNumeratorSum").GetTuple1(0)) == 8, "cube: index sum")
T.check(int(out.GetFieldData().GetArray("EulerCharacteristic").GetTuple1(0)) == 2, "cube: chi")

# Streamlines and glyphs on a sphere.
sphere = NRoSyMeshSource(MeshType=2, Resolution=3)
calc = Calculator(sphere, ResultArrayName="V", Function="-coordsY*iHat+coordsX*jHat+0.3*kHat")
proj = NRoSyBasisField(calc, Mode=1, Order=4)
proj.ArrayToProject = ["POINTS", "V"]
lines = NRoSyStreamlines(proj, SeparationDistance=0.08)
lines.UpdatePipeline()
T.check(servermanager.Fetch(lines).GetNumberOfLines() > 10, "too few evenly spaced streamlines")
glyphs = NRoSyGlyphs(proj)
glyphs.UpdatePipeline()
T.check(servermanager.Fetch(glyphs).GetNumberOfLines() == 4 * 642, "glyphs: 4 per vertex expected")

# Bad input: N <= 0.
bad = NRoSySingularities(proj, Order=-3)
errors = tspv.ErrorCapture(bad.GetClientSideObject())
bad.UpdatePipeline()
errors.close()
T.check("at least 1" in errors.text(), "N <= 0: no clear error (%s)" % errors.text())
T.check(servermanager.Fetch(bad).GetNumberOfPoints() == 0, "N <= 0: partial output")

T.finish()
