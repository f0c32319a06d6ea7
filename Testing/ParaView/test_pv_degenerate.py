"""Degenerate Curves and Degenerate Curve Tubes through the ParaView plugin:
proxies with the TensorScope menu hint, the known curve of a linear field,
the same curves as the `tensorscope` Python package on the Sullivan vortex,
and the tubes fed by both outputs."""
import builtins

import tspv
from paraview import servermanager
from paraview.simple import *

import tensorscope

tspv.load_plugin(globals())
T = tspv.Checker("ParaView.DegenerateCurves")

pxm = servermanager.ProxyManager()
for name, label in (("DegenerateCurves", "Degenerate Curves"),
                    ("DegenerateCurveTubes", "Degenerate Curve Tubes")):
    proxy = pxm.SMProxyManager.GetPrototypeProxy("filters", name)
    T.check(proxy is not None, "proxy filters/%s is not defined" % name)
    if proxy is not None:
        T.check(proxy.GetXMLLabel() == label, "%s label %s" % (name, proxy.GetXMLLabel()))
        hints = proxy.GetHints()
        menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
        T.check(menu is not None and menu.GetAttribute("category") == "TensorScope",
                "%s is not in the TensorScope menu" % name)

# The default linear field: one linear-wedge curve along the z axis.
field = LinearTensorField(Dimensions=[8, 8, 8])  # even: the z axis stays off the grid lines
field.UpdatePipeline()
curves = DegenerateCurves(field)
curves.UpdatePipeline()
out = servermanager.Fetch(curves, arg1=None, arg2=None, idx=0)
T.check(out.GetNumberOfCells() == 1, "linear field: %d curves, expected 1" % out.GetNumberOfCells())
xs = [abs(out.GetPoint(i)[0]) + abs(out.GetPoint(i)[1]) for i in range(out.GetNumberOfPoints())]
T.check(out.GetNumberOfPoints() > 1 and builtins.max(xs) < 1e-9, "linear field: curve off the z axis by %s" % builtins.max(xs))
kind = out.GetPointData().GetArray("DegenerateType")
T.check(kind is not None and kind.GetRange() == (0.0, 0.0), "linear field: not a linear wedge")

# Sullivan vortex: same curves from the plugin as from the Python package.
vortex = SullivanVortex(Dimensions=[24, 24, 16])
vortex.UpdatePipeline()
strain = RateOfStrainTensor(vortex)
strain.UpdatePipeline()
pv_curves = DegenerateCurves(strain)
pv_curves.UpdatePipeline()
pv_out = servermanager.Fetch(pv_curves, arg1=None, arg2=None, idx=0)
pv_region = servermanager.Fetch(pv_curves, arg1=None, arg2=None, idx=2)
T.check(pv_curves.GetOutputPort(2) is not None and pv_region.IsA("vtkUnstructuredGrid")
        and pv_region.GetNumberOfCells() == 0,
        "third port: the (here empty) triple-degenerate region, an unstructured grid")

# The noise floor comes from the rate of strain's field data, through the
# ParaView pipeline, and every curve has its significance.
source_floor = pv_out.GetFieldData().GetArray("NoiseFloorSource")
T.check(source_floor is not None and source_floor.GetValue(0) == 1,
        "Sullivan: NoiseFloorSource %s, expected 1 (Rate Of Strain Tensor's field data)"
        % (source_floor.GetValue(0) if source_floor else None))
strain_out = servermanager.Fetch(strain)
T.check(abs(pv_out.GetFieldData().GetArray("NoiseFloor").GetValue(0)
            - strain_out.GetFieldData().GetArray("NoiseFloor").GetValue(0)) == 0,
        "Sullivan: the curves' noise floor is not the rate of strain's")
T.check(pv_out.GetCellData().GetArray("Significance") is not None
        and pv_out.GetPointData().GetArray("Robustness") is not None, "Sullivan: no significance arrays")

src = tensorscope.vtkSullivanVortexSource()
src.SetDimensions(24, 24, 16)
ros = tensorscope.vtkRateOfStrainTensor()
ros.SetInputConnection(src.GetOutputPort())
dc = tensorscope.vtkDegenerateCurves()
dc.SetInputConnection(ros.GetOutputPort())
dc.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
dc.Update()
py_out = dc.GetOutput(0)
T.check(pv_out.GetNumberOfCells() == py_out.GetNumberOfCells() and pv_out.GetNumberOfCells() > 0,
        "Sullivan: %d curves in ParaView, %d in Python" % (pv_out.GetNumberOfCells(), py_out.GetNumberOfCells()))
T.check(pv_out.GetNumberOfPoints() == py_out.GetNumberOfPoints(),
        "Sullivan: %d curve points in ParaView, %d in Python" % (pv_out.GetNumberOfPoints(), py_out.GetNumberOfPoints()))
worst = 0.0
for i in range(builtins.min(pv_out.GetNumberOfPoints(), py_out.GetNumberOfPoints())):
    a, b = pv_out.GetPoint(i), py_out.GetPoint(i)
    worst = builtins.max([worst] + [abs(a[k] - b[k]) for k in range(3)])
T.check(worst == 0.0, "Sullivan: curve points differ by %g" % worst)

# XML defaults equal the C++ defaults, and every property reaches the VTK object.
props = {"MaximumSubdivisionLevel": 5, "TripleDegenerateThreshold": 0.01, "MinimumLength": 0.25,
         "MinimumStrength": 0.125, "MaximumGap": 1.5, "NoiseFloor": 0.001, "MinimumSignificance": 2.0,
         "MinimumSignalToNoise": 1.0, "MaximumSignificanceRadius": 2.0}
cpp = tensorscope.vtkDegenerateCurves()
for name in props:
    T.check(abs(curves.GetPropertyValue(name) - getattr(cpp, "Get" + name)()) < 1e-15,
            "DegenerateCurves %s default %s, C++ %s" % (name, curves.GetPropertyValue(name),
                                                       getattr(cpp, "Get" + name)()))
for name, value in props.items():
    curves.SetPropertyWithName(name, value)
curves.UpdatePipeline()
vtk_object = curves.GetClientSideObject()
for name, value in props.items():
    T.check(abs(getattr(vtk_object, "Get" + name)() - value) < 1e-15,
            "DegenerateCurves %s did not reach the VTK object" % name)

# Tubes from both outputs.
tubes = DegenerateCurveTubes(Input=OutputPort(pv_curves, 0), TransitionPoints=OutputPort(pv_curves, 1))
tubes.UpdatePipeline()
info = tubes.GetDataInformation()
T.check(info.GetNumberOfCells() > 0, "tubes: empty output")
T.check(tubes.PointData.GetArray("Colors") is not None, "tubes: no Colors array")
cpp_tubes = tensorscope.vtkDegenerateCurveTubes()
tube_props = {"TubeRadius": 0.05, "SphereRadiusFactor": 2.0, "NumberOfSides": 8}
for name, value in tube_props.items():
    T.check(abs(tubes.GetPropertyValue(name) - getattr(cpp_tubes, "Get" + name)()) < 1e-15,
            "DegenerateCurveTubes %s default differs from C++" % name)
    tubes.SetPropertyWithName(name, value)
tubes.UpdatePipeline()
for name, value in tube_props.items():
    T.check(abs(getattr(tubes.GetClientSideObject(), "Get" + name)() - value) < 1e-15,
            "DegenerateCurveTubes %s did not reach the VTK object" % name)
T.finish()
