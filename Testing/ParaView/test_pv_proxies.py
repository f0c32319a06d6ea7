"""ParaView.Proxies: the TensorScope plugin loads (pvbatch or pvpython), every
proxy of its XML exists with its label, menu category and documentation, is
creatable from paraview.simple, its XML defaults equal the C++ defaults, and
every property round-trips: set a non-default value, UpdatePipeline, read it
back from the proxy and from the VTK object behind it, and see its effect on
the output."""
import builtins  # ProgrammableFilter scripts shadow all/max/abs in __main__ (pvbatch)
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import tspv  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

import tensorscope  # noqa: E402

tspv.load_plugin(globals())
T = tspv.Checker("ParaView.Proxies")

# ----------------------------------------------------------------------------
# What the XML must define: group, proxy name -> (label, VTK class).
PROXIES = {
    ("sources", "SullivanVortex"): ("Sullivan Vortex", "vtkSullivanVortexSource"),
    ("sources", "ABCFlow"): ("ABC Flow", "vtkABCFlowSource"),
    ("sources", "Tornado"): ("Tornado", "vtkTornadoSource"),
    ("sources", "BenardConvection"): ("Benard Convection", "vtkBenardConvectionSource"),
    ("sources", "LinearTensorField"): ("Linear Tensor Field", "vtkLinearTensorFieldSource"),
    ("filters", "RateOfStrainTensor"): ("Rate Of Strain Tensor", "vtkRateOfStrainTensor"),
    ("filters", "TensorInvariants"): ("Tensor Invariants", "vtkTensorInvariants"),
    ("filters", "TensorSmoothing"): ("Tensor Smoothing", "vtkTensorSmoothing"),
    ("filters", "NeutralSurface"): ("Neutral Surface", "vtkNeutralSurface"),
    ("filters", "TracelessSurface"): ("Traceless Surface", "vtkTracelessSurface"),
    ("filters", "Hyperstreamlines"): ("Hyperstreamlines", "vtkHyperstreamlines"),
    ("filters", "HyperstreamlineTubes"): ("Hyperstreamline Tubes", "vtkHyperstreamlineTubes"),
}

pxm = servermanager.ProxyManager()
pdm = pxm.SMProxyManager.GetProxyDefinitionManager()


def definitions_of(group):
    names = []
    it = pdm.NewSingleGroupIterator(group)
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        names.append(it.GetProxyName())
        it.GoToNextItem()
    return names


for group in ("sources", "filters"):
    present = definitions_of(group)
    for (g, name) in PROXIES:
        if g == group:
            T.check(name in present, "proxy %s/%s is not defined" % (group, name))


def raw_values(prop):
    """The property's elements as stored (numbers or strings, not enum texts)."""
    sm = prop.SMProperty if hasattr(prop, "SMProperty") else prop
    return [sm.GetElement(i) for i in range(sm.GetNumberOfElements())]


def check_definition(proxy, group, name):
    label, cls = PROXIES[(group, name)]
    sm = proxy.SMProxy
    T.check(sm.GetXMLLabel() == label, "%s: label %r, expected %r" % (name, sm.GetXMLLabel(), label))
    T.check(sm.GetVTKClassName() == cls, "%s: class %r, expected %r" % (name, sm.GetVTKClassName(), cls))
    hints = sm.GetHints()
    menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
    T.check(menu is not None and menu.GetAttribute("category") == "TensorScope",
            "%s: no <ShowInMenu category=\"TensorScope\"/> hint" % name)
    doc = sm.GetDocumentation()
    T.check(bool(doc.GetShortHelp()) and bool(doc.GetLongHelp()) and bool(doc.GetDescription()),
            "%s: documentation short_help/long_help/text missing" % name)
    it = sm.NewPropertyIterator()
    it.Begin()
    while not it.IsAtEnd():
        p = it.GetProperty()
        if not p.GetInformationOnly():
            d = p.GetDocumentation()
            text = d.GetDescription() if d else ""
            T.check(bool(text and text.strip()),
                    "%s.%s: property has no <Documentation>" % (name, it.GetKey()))
        it.Next()


def check_defaults(proxy, name, vtk_object, skip=()):
    """XML default_values == what the C++ constructor sets."""
    for pname in proxy.ListProperties():
        if pname in ("Input",) or pname in skip:
            continue
        sm = proxy.GetProperty(pname).SMProperty
        command = sm.GetCommand()
        getter = getattr(vtk_object, "Get" + command[3:], None)
        if getter is None:
            T.check(False, "%s.%s: VTK object has no Get%s" % (name, pname, command[3:]))
            continue
        expected = getter()
        if isinstance(expected, (tuple, list)):
            expected = list(expected)
        else:
            expected = [expected]
        got = raw_values(sm)
        if isinstance(expected[0], float):
            same = len(got) == len(expected) and builtins.all(
                builtins.abs(a - b) <= 1e-15 * builtins.max(1.0, builtins.abs(b)) for a, b in zip(got, expected))
        elif isinstance(expected[0], bool):
            same = got == [int(e) for e in expected]
        else:
            same = got == expected
        T.check(same, "%s.%s: XML default %r != C++ default %r" % (name, pname, got, expected))


def close(a, b):
    if isinstance(a, (list, tuple)):
        return len(a) == len(b) and builtins.all(close(x, y) for x, y in zip(a, b))
    if isinstance(a, float) or isinstance(b, float):
        return builtins.abs(float(a) - float(b)) <= 1e-15 * builtins.max(1.0, builtins.abs(float(b)))
    return a == b


def round_trip(proxy, name, values, raw):
    """Set each property, update, and read it back from the proxy and the VTK object."""
    tested = set(values)
    missing = [p for p in proxy.ListProperties() if p not in tested and p != "Input"]
    T.check(not missing, "%s: properties not covered by the round-trip test: %s" % (name, missing))
    for pname, value in values.items():
        setattr(proxy, pname, value)
    proxy.UpdatePipeline()
    obj = proxy.GetClientSideObject()
    for pname, value in values.items():
        back = proxy.GetPropertyValue(pname)
        if hasattr(back, "__len__") and not isinstance(back, str):
            back = list(back)
            if len(back) == 1 and not isinstance(value, list):  # enumerations read back as [text]
                back = back[0]
        T.check(close(back, value), "%s.%s: set %r, read back %r" % (name, pname, value, back))
        if pname in raw:  # the VTK object's state
            sm = proxy.GetProperty(pname).SMProperty
            getter = getattr(obj, "Get" + sm.GetCommand()[3:])
            got = getter()
            got = list(got) if isinstance(got, tuple) else got
            want = raw[pname]
            if isinstance(got, bool):
                got = int(got)
            T.check(close(got, want), "%s.%s: VTK object holds %r, expected %r" % (name, pname, got, want))
    return obj.GetOutputDataObject(0)


# ----------------------------------------------------------------------------
# Sources
SOURCE_CASES = {
    "SullivanVortex": (
        tensorscope.vtkSullivanVortexSource,
        {"Dimensions": [7, 6, 5], "Bounds": [-3.0, 3.0, -2.0, 2.5, 0.5, 3.0],
         "VelocityArrayName": "U", "OutputPrecision": "Single", "Alpha": 1.5,
         "Viscosity": 0.75, "Circulation": 12.5, "VortexCenter": [-1.0, 0.25],
         "TwoVortices": 1, "SecondVortexCenter": [1.5, -0.5], "SecondCirculation": -7.0},
        {"OutputPrecision": 0}),
    "ABCFlow": (
        tensorscope.vtkABCFlowSource,
        {"Dimensions": [6, 7, 8], "Bounds": [0.0, 3.0, 0.0, 2.0, 0.0, 1.0],
         "VelocityArrayName": "U", "OutputPrecision": "Single", "A": 0.5, "B": 0.75, "C": 1.25},
        {"OutputPrecision": 0}),
    "Tornado": (
        tensorscope.vtkTornadoSource,
        {"Dimensions": [5, 6, 7], "Bounds": [0.0, 0.5, 0.0, 0.75, 0.0, 1.0],
         "VelocityArrayName": "U", "OutputPrecision": "Single", "Time": 3.0},
        {"OutputPrecision": 0}),
    "BenardConvection": (
        tensorscope.vtkBenardConvectionSource,
        {"Dimensions": [8, 7, 6], "Bounds": [0.0, 4.0, 0.0, 3.0, 0.0, 2.0],
         "VelocityArrayName": "U", "OutputPrecision": "Single", "Depth": 2.0,
         "Wavenumber": 1.5, "Amplitude": 0.5, "Pattern": "Hexagons"},
        {"OutputPrecision": 0, "Pattern": 1}),
    "LinearTensorField": (
        tensorscope.vtkLinearTensorFieldSource,
        {"T0": [1.0, 0.5, 0, 0.5, 2.0, 0, 0, 0, 3.0], "Tx": [0, 1.0, 0, 1.0, 0, 0, 0, 0, 0],
         "Ty": [2.0, 0, 0, 0, -1.0, 0, 0, 0, 0.5], "Tz": [0, 0, 1.0, 0, 0, 0, 1.0, 0, 0],
         "Dimensions": [4, 5, 6], "Bounds": [-2.0, 2.0, -1.0, 1.0, 0.0, 1.0],
         "OutputType": "Tetrahedra", "TensorArrayName": "T"},
        {"OutputType": 1}),
}

for name, (vtk_class, values, raw_override) in SOURCE_CASES.items():
    factory = globals().get(name)
    if not T.check(factory is not None, "paraview.simple has no %s() after LoadPlugin" % name):
        continue
    proxy = factory()
    T.check(proxy is not None, "%s() did not create a proxy" % name)
    check_definition(proxy, "sources", name)
    check_defaults(proxy, name, vtk_class())
    raw = {}
    for pname, value in values.items():
        raw[pname] = raw_override.get(pname, value)
    out = round_trip(proxy, name, values, raw)
    dims = values["Dimensions"]
    npts = dims[0] * dims[1] * dims[2]
    T.check(out is not None and out.GetNumberOfPoints() == npts,
            "%s: output has %s points, expected %d" % (name, out and out.GetNumberOfPoints(), npts))
    if name == "LinearTensorField":
        T.check(out.IsA("vtkUnstructuredGrid") and out.GetNumberOfCells() == 5 * 3 * 4 * 5,
                "LinearTensorField: Tetrahedra output should be an unstructured grid of 5 tets per voxel")
        t = out.GetPointData().GetArray("T")
        T.check(t is not None and t.GetNumberOfComponents() == 9, "LinearTensorField: no 9-component array 'T'")
        # T(x) at the first point (-2, -1, 0): T0 - 2 Tx - Ty
        p = out.GetPoint(0)
        want = [values["T0"][i] + p[0] * values["Tx"][i] + p[1] * values["Ty"][i] + p[2] * values["Tz"][i]
                for i in range(9)]
        T.check(close(list(t.GetTuple(0)), want), "LinearTensorField: T(%s) = %s, expected %s"
                % (p, t.GetTuple(0), want))
    else:
        T.check(out.IsA("vtkImageData"), "%s: output is not image data" % name)
        u = out.GetPointData().GetArray("U")
        T.check(u is not None and u.GetNumberOfComponents() == 3 and u.GetDataType() == 10,  # VTK_FLOAT
                "%s: no single-precision 3-component array 'U'" % name)
        b = values["Bounds"]
        T.check(close(list(out.GetBounds()), b), "%s: output bounds %s, expected %s" % (name, out.GetBounds(), b))
        # The velocity equals the VTK class evaluated directly with the same parameters.
        ref = vtk_class()
        for pname, value in raw.items():
            getattr(ref, "Set" + proxy.GetProperty(pname).SMProperty.GetCommand()[3:])(
                *(value if isinstance(value, list) else [value]))
        i = out.GetNumberOfPoints() // 2
        v = [0.0, 0.0, 0.0]
        ref.EvaluateVelocityAt(out.GetPoint(i), v)
        vmax = builtins.max(1.0, builtins.max(builtins.abs(c) for c in v))
        T.check(builtins.max(builtins.abs(a - c) for a, c in zip(u.GetTuple3(i), v)) <= 1e-6 * vmax,
                "%s: velocity %s at %s, direct evaluation %s" % (name, u.GetTuple3(i), out.GetPoint(i), v))
        if name == "BenardConvection":
            T.check(out.GetPointData().GetArray("Temperature") is not None, "BenardConvection: no Temperature")

# Enumerations expose exactly the documented entries.
src = SullivanVortex()
T.check(list(src.GetProperty("OutputPrecision").Available) == ["Single", "Double"],
        "OutputPrecision entries: %s" % list(src.GetProperty("OutputPrecision").Available))
T.check(list(BenardConvection().GetProperty("Pattern").Available) == ["Rolls", "Hexagons"], "Pattern entries")
T.check(list(LinearTensorField().GetProperty("OutputType").Available) == ["Image Data", "Tetrahedra"],
        "OutputType entries")

# ----------------------------------------------------------------------------
# Filters. Inputs are passed positionally: with a keyword Input=, ParaView
# 5.11's paraview.simple first connects the *active* source, and the first
# filter of a type then takes its array-selection default from that source
# (seen with ParaView's own Gradient filter too).
flow = BenardConvection(Dimensions=[9, 8, 7])  # Velocity (3 components) and Temperature (1)
flow.UpdatePipeline()
ros = RateOfStrainTensor(flow)
check_definition(ros, "filters", "RateOfStrainTensor")
check_defaults(ros, "RateOfStrainTensor", tensorscope.vtkRateOfStrainTensor(), skip=("Vectors",))
# The array list offers 3-, 6- and 9-component point and cell arrays only.
domain = ros.GetProperty("Vectors").SMProperty.GetDomain("array_list")
offered = [domain.GetString(i) for i in range(domain.GetNumberOfStrings())]
T.check("Velocity" in offered and "Temperature" not in offered,
        "RateOfStrainTensor: array list %s should hold Velocity, not Temperature" % offered)
T.check(list(ros.Vectors) == ["POINTS", "Velocity"],
        "RateOfStrainTensor: default Vectors %s, expected the active point vectors" % list(ros.Vectors))
out = round_trip(ros, "RateOfStrainTensor",
                 {"Vectors": ["POINTS", "Velocity"], "ResultArrayName": "S", "ComputeDeviator": 1,
                  "ComputeVorticity": 0, "ComputeDivergence": 0, "SmoothingWidth": 1.5,
                  "EstimateNoise": 1},
                 {"ResultArrayName": "S", "ComputeDeviator": 1, "ComputeVorticity": 0,
                  "ComputeDivergence": 0, "SmoothingWidth": 1.5, "EstimateNoise": 1})
T.check(out.GetFieldData().GetArray("NoiseFloor") is not None
        and out.GetFieldData().GetArray("SmoothingWidth").GetTuple1(0) == 1.5,
        "RateOfStrainTensor: field data NoiseFloor / SmoothingWidth missing")
ros.SmoothingWidth = 0
names = tspv.array_names(out.GetPointData())
T.check("S" in names and "SDeviator" in names and "Vorticity" not in names and "Divergence" not in names,
        "RateOfStrainTensor: output arrays %s after ResultArrayName=S, deviator on, vorticity/divergence off"
        % names)
info = ros.GetClientSideObject().GetInputArrayInformation(0)
from vtkmodules.vtkCommonDataModel import vtkDataObject  # noqa: E402
T.check(info.Get(vtkDataObject.FIELD_NAME()) == "Velocity"
        and info.Get(vtkDataObject.FIELD_ASSOCIATION()) == vtkDataObject.FIELD_ASSOCIATION_POINTS,
        "RateOfStrainTensor: SetInputArrayToProcess did not receive (points, Velocity)")
ros.ComputeVorticity = 1
ros.ComputeDivergence = 1
ros.UpdatePipeline()

# Cell data: the array list offers cell arrays and the outputs are cell arrays.
cells = PointDatatoCellData(flow)
cells.UpdatePipeline()
ros_cells = RateOfStrainTensor(cells)
domain = ros_cells.GetProperty("Vectors").SMProperty.GetDomain("array_list")
offered = [(domain.GetString(i), domain.GetFieldAssociation(i)) for i in range(domain.GetNumberOfStrings())]
T.check(("Velocity", vtkDataObject.FIELD_ASSOCIATION_CELLS) in offered,
        "RateOfStrainTensor: cell array Velocity not offered: %s" % offered)
ros_cells.Vectors = ["CELLS", "Velocity"]
ros_cells.UpdatePipeline()
cout = ros_cells.GetClientSideObject().GetOutputDataObject(0)
T.check(cout.GetCellData().GetArray("RateOfStrain") is not None
        and cout.GetCellData().GetArray("RateOfStrain").GetNumberOfTuples() == cout.GetNumberOfCells(),
        "RateOfStrainTensor: cell velocity did not give a cell RateOfStrain array")

inv = TensorInvariants(ros)
check_definition(inv, "filters", "TensorInvariants")
check_defaults(inv, "TensorInvariants", tensorscope.vtkTensorInvariants(), skip=("Tensors",))
domain = inv.GetProperty("Tensors").SMProperty.GetDomain("array_list")
offered = [domain.GetString(i) for i in range(domain.GetNumberOfStrings())]
T.check("S" in offered and "SDeviator" in offered and "Velocity" not in offered
        and "Vorticity" not in offered and "Temperature" not in offered,
        "TensorInvariants: array list %s should hold the 9-component tensors only" % offered)
T.check(list(inv.Tensors) == ["POINTS", "S"],
        "TensorInvariants: default Tensors %s, expected the active point tensors" % list(inv.Tensors))
out = round_trip(inv, "TensorInvariants",
                 {"Tensors": ["POINTS", "SDeviator"], "ComputeEigenvectors": 0,
                  "ComputeLuneCoordinates": 0, "NeutralTolerance": 0.25},
                 {"ComputeEigenvectors": 0, "ComputeLuneCoordinates": 0, "NeutralTolerance": 0.25})
names = tspv.array_names(out.GetPointData())
T.check("Eigenvalues" in names and "Mode" in names and "TensorClass" in names
        and "MajorEigenvector" not in names and "LuneRho" not in names,
        "TensorInvariants: output arrays %s with eigenvectors and lune coordinates off" % names)
info = inv.GetClientSideObject().GetInputArrayInformation(0)
T.check(info.Get(vtkDataObject.FIELD_NAME()) == "SDeviator", "TensorInvariants: input array not SDeviator")
inv.ComputeEigenvectors = 1
inv.ComputeLuneCoordinates = 1
inv.UpdatePipeline()
names = tspv.array_names(inv.GetClientSideObject().GetOutputDataObject(0).GetPointData())
T.check(builtins.all(n in names for n in ("MajorEigenvector", "MediumEigenvector", "MinorEigenvector",
                                 "LuneRho", "LuneTheta", "LunePhi", "Trace", "Magnitude",
                                 "DeviatorMagnitude", "LPTypeAngle", "Discriminant",
                                 "DeviatorDeterminant")),
        "TensorInvariants: output arrays %s" % names)

# Tensor Smoothing: point arrays of any component count are offered; the
# default is the active point tensors; the smoothed array keeps its name.
sm = TensorSmoothing(ros)
check_definition(sm, "filters", "TensorSmoothing")
check_defaults(sm, "TensorSmoothing", tensorscope.vtkTensorSmoothing(), skip=("Array",))
domain = sm.GetProperty("Array").SMProperty.GetDomain("array_list")
offered = [(domain.GetString(i), domain.GetFieldAssociation(i)) for i in range(domain.GetNumberOfStrings())]
for wanted in ("S", "SDeviator", "Velocity", "Vorticity", "Temperature", "Divergence"):
    T.check((wanted, vtkDataObject.FIELD_ASSOCIATION_POINTS) in offered,
            "TensorSmoothing: point array %s (any component count) not offered: %s" % (wanted, offered))
T.check(list(sm.Array) == ["POINTS", "S"],
        "TensorSmoothing: default Array %s, expected the active point tensors" % list(sm.Array))
out = round_trip(sm, "TensorSmoothing",
                 {"Array": ["POINTS", "Velocity"], "StandardDeviation": 1.5, "Cutoff": 2.5,
                  "KeepUnsmoothed": 1, "ComputeNoiseGain": 1, "EstimateNoise": 0},
                 {"StandardDeviation": 1.5, "Cutoff": 2.5, "KeepUnsmoothed": 1, "ComputeNoiseGain": 1,
                  "EstimateNoise": 0})
names = tspv.array_names(out.GetPointData())
T.check("Velocity" in names and "Velocity_Unsmoothed" in names and "NoiseGain" in names and "S" in names,
        "TensorSmoothing: output arrays %s with KeepUnsmoothed and ComputeNoiseGain on" % names)
info = sm.GetClientSideObject().GetInputArrayInformation(0)
T.check(info.Get(vtkDataObject.FIELD_NAME()) == "Velocity", "TensorSmoothing: input array not Velocity")
fd = out.GetFieldData()
T.check(fd.GetArray("SmoothingWidth") is not None and fd.GetArray("SmoothingWidth").GetTuple1(0) == 1.5
        and fd.GetArray("MissingValues").GetTuple1(0) == 0,
        "TensorSmoothing: field data SmoothingWidth 1.5 and MissingValues 0 expected")
# The smoothed velocity differs from the original and equals the C++ class.
flow_out = flow.GetClientSideObject().GetOutputDataObject(0)
direct = tensorscope.vtkTensorSmoothing()
direct.SetInputData(flow_out)
direct.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "Velocity")
direct.SetStandardDeviation(1.5)
direct.SetCutoff(2.5)
direct.Update()
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
got = vtk_to_numpy(out.GetPointData().GetArray("Velocity"))
want = vtk_to_numpy(direct.GetOutput().GetPointData().GetArray("Velocity"))
orig = vtk_to_numpy(out.GetPointData().GetArray("Velocity_Unsmoothed"))
T.check(got.shape == want.shape and bool((got == want).all()),
        "TensorSmoothing: proxy result differs from vtkTensorSmoothing")
T.check(float(abs(got - orig).max()) > 1e-3, "TensorSmoothing: the velocity was not smoothed")

# 6-component tensors are offered too (XX, YY, ZZ, XY, YZ, XZ).
six = ProgrammableFilter(ros)
six.Script = """
from vtkmodules.numpy_interface import dataset_adapter as dsa
import numpy as np
inp = dsa.WrapDataObject(self.GetInputDataObject(0, 0))
out = self.GetOutputDataObject(0)
out.ShallowCopy(inp.VTKObject)
s = np.asarray(inp.PointData['S']).reshape(-1, 9)
dsa.WrapDataObject(out).PointData.append(np.ascontiguousarray(s[:, [0, 4, 8, 1, 5, 2]]), 'S6')
"""
six.UpdatePipeline()
inv6 = TensorInvariants(six)
domain = inv6.GetProperty("Tensors").SMProperty.GetDomain("array_list")
offered = [domain.GetString(i) for i in range(domain.GetNumberOfStrings())]
T.check("S6" in offered, "TensorInvariants: 6-component array not offered: %s" % offered)

T.finish()
