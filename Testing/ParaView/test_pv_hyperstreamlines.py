"""Hyperstreamlines and Hyperstreamline Tubes through the ParaView plugin:
proxies with label, TensorScope menu hint and documentation for every
property, XML defaults equal to the C++ defaults, every property reaching the
VTK object, the same lines as the `tensorscope` Python package (seed source
and evenly spaced), and tubes."""
import builtins

import tspv
from paraview import servermanager
from paraview.simple import *

import tensorscope

tspv.load_plugin(globals())
T = tspv.Checker("ParaView.Hyperstreamlines")

pxm = servermanager.ProxyManager()
for name, label in (("Hyperstreamlines", "Hyperstreamlines"),
                    ("HyperstreamlineTubes", "Hyperstreamline Tubes")):
    proxy = pxm.SMProxyManager.GetPrototypeProxy("filters", name)
    T.check(proxy is not None, "proxy filters/%s is not defined" % name)
    if proxy is None:
        continue
    T.check(proxy.GetXMLLabel() == label, "%s label %s" % (name, proxy.GetXMLLabel()))
    hints = proxy.GetHints()
    menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
    T.check(menu is not None and menu.GetAttribute("category") == "TensorScope",
            "%s is not in the TensorScope menu" % name)
    doc = proxy.GetDocumentation()
    T.check(bool(doc.GetShortHelp()) and bool(doc.GetLongHelp()) and bool(doc.GetDescription()),
            "%s: documentation missing" % name)
    it = proxy.NewPropertyIterator()
    it.Begin()
    while not it.IsAtEnd():
        p = it.GetProperty()
        if not p.GetInformationOnly():
            d = p.GetDocumentation()
            T.check(bool(d and d.GetDescription() and d.GetDescription().strip()),
                    "%s.%s: property has no <Documentation>" % (name, it.GetKey()))
        it.Next()


def raw(proxy, pname):
    sm = proxy.GetProperty(pname).SMProperty
    return [sm.GetElement(i) for i in range(sm.GetNumberOfElements())]


def check_defaults_and_round_trip(proxy, cpp, values, name):
    """XML defaults == C++ defaults; every property set reaches the VTK object."""
    covered = set(values)
    listed = [p for p in proxy.ListProperties() if p not in ("Input", "Source", "SelectInputTensors", "Tensors")]
    T.check(sorted(listed) == sorted(covered), "%s: properties %s, tested %s" % (name, listed, sorted(covered)))
    for pname in values:
        got = raw(proxy, pname)
        expected = getattr(cpp, "Get" + pname)()
        expected = list(expected) if isinstance(expected, tuple) else [expected]
        same = len(got) == len(expected) and builtins.all(
            builtins.abs(float(a) - float(b)) <= 1e-15 * builtins.max(1.0, builtins.abs(float(b)))
            for a, b in zip(got, expected))
        T.check(same, "%s.%s: XML default %r != C++ default %r" % (name, pname, got, expected))
    for pname, value in values.items():
        proxy.GetProperty(pname).SetData(value)
    proxy.UpdatePipeline()
    obj = proxy.GetClientSideObject()
    for pname, value in values.items():
        got = getattr(obj, "Get" + pname)()
        got = list(got) if isinstance(got, tuple) else [got]
        want = value if isinstance(value, list) else [value]
        T.check(builtins.all(builtins.abs(float(a) - float(b)) < 1e-15 for a, b in zip(got, want)),
                "%s.%s: set %r, the VTK object has %r" % (name, pname, want, got))


# A field with circular major lines: the default linear field's major is e_z;
# use the Sullivan vortex's rate of strain instead (real structure).
vortex = SullivanVortex(Dimensions=[24, 24, 16])
strain = RateOfStrainTensor(Input=vortex)
strain.UpdatePipeline()
seeds = PointSource(Center=[0.5, 0.5, 0.5], Radius=0.3, NumberOfPoints=20)
# the vortex' bounds: seeds in the middle of the box
info = strain.GetDataInformation().GetBounds()
center = [0.5 * (info[2 * a] + info[2 * a + 1]) for a in range(3)]
seeds.Center = center
seeds.Radius = 0.2 * (info[1] - info[0])

lines = Hyperstreamlines(Input=strain, Source=seeds)
lines.SeedingMode = "Source"
lines.EigenvectorField = "Minor"
lines.UpdatePipeline()
pv_out = servermanager.Fetch(lines)
T.check(pv_out.GetNumberOfCells() > 10, "seeded: %d lines" % pv_out.GetNumberOfCells())

src = tensorscope.vtkSullivanVortexSource()
src.SetDimensions(24, 24, 16)
ros = tensorscope.vtkRateOfStrainTensor()
ros.SetInputConnection(src.GetOutputPort())
seeds.UpdatePipeline()
seed_data = servermanager.Fetch(seeds)
hl = tensorscope.vtkHyperstreamlines()
hl.SetInputConnection(ros.GetOutputPort())
hl.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
hl.SetSourceData(seed_data)
hl.SetSeedingModeToSource()
hl.SetEigenvectorFieldToMinor()
hl.Update()
py_out = hl.GetOutput()
T.check(pv_out.GetNumberOfPoints() == py_out.GetNumberOfPoints() and
        pv_out.GetNumberOfCells() == py_out.GetNumberOfCells(),
        "ParaView %d/%d points/lines, Python %d/%d" % (pv_out.GetNumberOfPoints(), pv_out.GetNumberOfCells(),
                                                       py_out.GetNumberOfPoints(), py_out.GetNumberOfCells()))
worst = 0.0
for i in range(builtins.min(pv_out.GetNumberOfPoints(), py_out.GetNumberOfPoints())):
    a, b = pv_out.GetPoint(i), py_out.GetPoint(i)
    worst = builtins.max([worst] + [builtins.abs(a[k] - b[k]) for k in range(3)])
T.check(worst == 0.0, "ParaView and Python lines differ by %g" % worst)
for array in ("Eigenvalues", "Tangent", "TransverseEigenvector1", "TransverseEigenvector2",
              "TransverseEigenvalues", "ArcLength"):
    T.check(pv_out.GetPointData().GetArray(array) is not None, "no point array %s" % array)
for array in ("SeedId", "EigenvectorField", "StopReasonBackward", "StopReasonForward", "Closed", "Length"):
    T.check(pv_out.GetCellData().GetArray(array) is not None, "no cell array %s" % array)

# Evenly spaced, with the default (unset) array: falls back to the tensors.
even = Hyperstreamlines(Input=strain)
even.UpdatePipeline()
even_out = servermanager.Fetch(even)
T.check(even_out.GetNumberOfCells() > 10, "evenly spaced: %d lines" % even_out.GetNumberOfCells())

# Tubes.
tubes = HyperstreamlineTubes(Input=even)
tubes.UpdatePipeline()
T.check(tubes.GetDataInformation().GetNumberOfCells() > 0, "tubes: empty output")
T.check(tubes.PointData.GetArray("Normals") is not None, "tubes: no normals")
T.check(tubes.PointData.GetArray("Eigenvalues") is not None, "tubes: eigenvalues not passed")

check_defaults_and_round_trip(
    Hyperstreamlines(Input=strain), tensorscope.vtkHyperstreamlines(),
    {"EigenvectorField": 2, "SeedingMode": 1, "SeparationDistance": 1.25, "TestDistanceRatio": 0.75,
     "StepSize": 0.25, "MinimumStep": 0.02, "MaximumStep": 0.5, "Tolerance": 1e-5,
     "MaximumLength": 4.0, "MaximumNumberOfSteps": 500, "DegenerateThreshold": 0.05,
     "UseEigenvalueRange": 1, "EigenvalueRange": [-1.0, 2.0], "IntegrationDirection": 0,
     "DetectClosedOrbits": 0, "ClosedOrbitTolerance": 0.25, "NoiseFloor": 0.125,
     "MinimumSignalToNoise": 2.0},
    "Hyperstreamlines")
check_defaults_and_round_trip(
    HyperstreamlineTubes(Input=even), tensorscope.vtkHyperstreamlineTubes(),
    {"TubeShape": 1, "Radius": 0.05, "NumberOfSides": 8, "MinimumRadiusFactor": 0.25,
     "Tapering": 1, "TaperLength": 4.0, "Capping": 0},
    "HyperstreamlineTubes")

# Bad input: no seeds in Source mode gives an error and no crash.
errors = tspv.ErrorCapture()
bad = Hyperstreamlines(Input=strain)
bad.SeedingMode = "Source"
bad.UpdatePipeline()
T.check("no seed source is connected" in errors.text(), "no error for Source mode without seeds: %r" % errors.text())
T.check(bad.GetDataInformation().GetNumberOfPoints() == 0, "partial output without seeds")
errors.close()
T.finish()
