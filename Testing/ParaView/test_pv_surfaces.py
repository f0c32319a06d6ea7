"""Neutral Surface and Traceless Surface through the ParaView plugin: proxies
in the TensorScope menu, XML defaults equal to the C++ defaults, every
property reaching the VTK object (the noise floor, signal-to-noise and
triangle budget too), the same surface as the `tensorscope` Python package on
the Sullivan vortex, the traceless plane of a linear field and the warning
(empty output) for a divergence-free flow."""
import builtins

import tspv
from paraview import servermanager
from paraview.simple import *

import tensorscope

tspv.load_plugin(globals())
T = tspv.Checker("ParaView.Surfaces")

pxm = servermanager.ProxyManager()
for name, label in (("NeutralSurface", "Neutral Surface"), ("TracelessSurface", "Traceless Surface")):
    proxy = pxm.SMProxyManager.GetPrototypeProxy("filters", name)
    T.check(proxy is not None, "proxy filters/%s is not defined" % name)
    if proxy is not None:
        T.check(proxy.GetXMLLabel() == label, "%s label %s" % (name, proxy.GetXMLLabel()))
        hints = proxy.GetHints()
        menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
        T.check(menu is not None and menu.GetAttribute("category") == "TensorScope",
                "%s is not in the TensorScope menu" % name)

# Sullivan vortex: the neutral surface from the plugin equals the package's.
vortex = SullivanVortex(Dimensions=[24, 24, 16])
strain = RateOfStrainTensor(vortex)
strain.UpdatePipeline()
neutral = NeutralSurface(strain)
neutral.UpdatePipeline()
pv_out = servermanager.Fetch(neutral)

src = tensorscope.vtkSullivanVortexSource()
src.SetDimensions(24, 24, 16)
ros = tensorscope.vtkRateOfStrainTensor()
ros.SetInputConnection(src.GetOutputPort())
ns = tensorscope.vtkNeutralSurface()
ns.SetInputConnection(ros.GetOutputPort())
ns.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
ns.Update()
py_out = ns.GetOutput()
T.check(py_out.GetNumberOfCells() > 100, "Sullivan: neutral surface has %d triangles" % py_out.GetNumberOfCells())
T.check(pv_out.GetNumberOfCells() == py_out.GetNumberOfCells()
        and pv_out.GetNumberOfPoints() == py_out.GetNumberOfPoints(),
        "Sullivan: %d/%d points/triangles in ParaView, %d/%d in Python"
        % (pv_out.GetNumberOfPoints(), pv_out.GetNumberOfCells(), py_out.GetNumberOfPoints(),
           py_out.GetNumberOfCells()))
worst = 0.0
for i in range(0, builtins.min(pv_out.GetNumberOfPoints(), py_out.GetNumberOfPoints()), 7):
    a, b = pv_out.GetPoint(i), py_out.GetPoint(i)
    worst = builtins.max([worst] + [abs(a[k] - b[k]) for k in range(3)])
T.check(worst == 0.0, "Sullivan: surface points differ by %g" % worst)
names = tspv.array_names(pv_out.GetPointData())
for n in ("Tensor", "Trace", "Magnitude", "Determinant", "Mode", "LinearDirection", "Normals"):
    T.check(n in names, "NeutralSurface: no %s array in %s" % (n, names))

# Traceless: the rate of strain of the (incompressible) Sullivan vortex is
# traceless everywhere: a warning and an empty output, not noise.
traceless = TracelessSurface(strain)
traceless.UpdatePipeline()
T.check(traceless.GetDataInformation().GetNumberOfCells() == 0,
        "Sullivan: traceless surface not empty (%d cells)" % traceless.GetDataInformation().GetNumberOfCells())

# A linear field with trace 3 (0.1 + x): the plane x = -0.1.
field = LinearTensorField(Dimensions=[9, 9, 9])
field.T0 = [0.1, 0, 0, 0, 0.2, 0, 0, 0, 0.0]
field.Tx = [1, 0, 0, 0, 1, 0, 0, 0, 1]
field.Ty = [0, 0.3, 0, 0.3, 0, 0, 0, 0, 0]
plane = TracelessSurface(field)
plane.UpdatePipeline()
out = servermanager.Fetch(plane)
T.check(out.GetNumberOfCells() > 0, "linear field: empty traceless surface")
xs = [out.GetPoint(i)[0] for i in range(out.GetNumberOfPoints())]
T.check(builtins.max(abs(x + 0.1) for x in xs) < 1e-6, "linear field: traceless plane off x = -0.1")
T.check(out.GetPointData().GetScalars() is not None and out.GetPointData().GetScalars().GetName() == "Mode",
        "TracelessSurface: active scalars are not Mode")

# XML defaults equal the C++ defaults; every property reaches the VTK object.
for proxy, cpp, props in (
        (neutral, tensorscope.vtkNeutralSurface(),
         {"SubdivisionLevel": 2, "MaximumSubdivisionLevel": 3, "RefinementTolerance": 0.0625, "MaximumRefinementDepth": 2,
          "ComputeNormals": 0, "NeutralTolerance": 0.25, "MinimumStrength": 0.125, "NoiseFloor": 0.0625,
          "MinimumSignalToNoise": 2.5, "MaximumTrianglesPerTetrahedron": 7}),
        (plane, tensorscope.vtkTracelessSurface(),
         {"TraceTolerance": 0.125, "ComputeNormals": 0, "NoiseFloor": 0.03125, "MinimumSignalToNoise": 1.5})):
    label = cpp.GetClassName()
    for name in props:
        T.check(abs(float(proxy.GetPropertyValue(name)) - float(getattr(cpp, "Get" + name)())) < 1e-15,
                "%s %s default %s, C++ %s" % (label, name, proxy.GetPropertyValue(name),
                                              getattr(cpp, "Get" + name)()))
    for name, value in props.items():
        proxy.SetPropertyWithName(name, value)
    proxy.UpdatePipeline()
    vtk_object = proxy.GetClientSideObject()
    for name, value in props.items():
        T.check(abs(float(getattr(vtk_object, "Get" + name)()) - value) < 1e-15,
                "%s %s did not reach the VTK object" % (label, name))
T.check(servermanager.Fetch(neutral).GetPointData().GetNormals() is None,
        "NeutralSurface: ComputeNormals=0 still gives normals")
T.finish()
