"""ParaView.NRoSyDesign: every proxy of TensorScopeNRoSyDesign.xml (N-RoSy
design, thesis 3.3-3.5) through the loaded plugin.

1. Each proxy exists with its label, the TensorScope menu hint and
   documentation on every property; its XML defaults equal the C++ defaults
   of the VTK class (tspv.check_defaults).
2. Each proxy runs with its XML defaults (plus the few settings a pipeline
   needs) and its output equals, bit for bit, the same pipeline built from
   the `tensorscope` Python package in the same pvbatch: points, every point
   and cell array, and the field data numbers:
     sphere -> N-RoSy Relaxation (two singular elements) -> N-RoSy Topology
     Editor (cancel the designed +1/4, -1/4 pair); torus -> Curvature Tensor (cross field) -> N-RoSy
     Hatching; two rounded cubes -> Geometry-Aware N-RoSy -> N-RoSy
     Remeshing Lines.
3. Known answers on the way: the relaxed sphere's indices sum to 4 chi = 8,
   the edit succeeds, hatching gives both families, the remeshing lines
   include separatrices.
"""
import builtins  # ProgrammableFilter scripts shadow all/max/abs in __main__ (pvbatch)
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402

import tspv  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

import tensorscope  # noqa: E402

tspv.load_plugin(globals())
T = tspv.Checker("ParaView.NRoSyDesign")

PROXIES = {
    "NRoSyRelaxation": ("N-RoSy Relaxation", tensorscope.vtkNRoSyRelaxation),
    "CurvatureTensor": ("Curvature Tensor", tensorscope.vtkCurvatureTensor),
    "NRoSyTopologyEditor": ("N-RoSy Topology Editor", tensorscope.vtkNRoSyTopologyEditor),
    "GeometryAwareNRoSy": ("Geometry-Aware N-RoSy", tensorscope.vtkGeometryAwareNRoSy),
    "NRoSyHatching": ("N-RoSy Hatching", tensorscope.vtkNRoSyHatching),
    "NRoSyRemeshingLines": ("N-RoSy Remeshing Lines", tensorscope.vtkNRoSyRemeshingLines),
}
# Properties without a plain getter: the input array selections, the
# repeated AddSingularElement.
SKIP = ("Field", "ConstraintVectors", "SingularElements")

pxm = servermanager.ProxyManager()
for name, (label, cls) in PROXIES.items():
    proto = pxm.SMProxyManager.GetPrototypeProxy("filters", name)
    if not T.check(proto is not None, "proxy filters/%s is not defined" % name):
        continue
    T.check(proto.GetXMLLabel() == label, "%s: label %r" % (name, proto.GetXMLLabel()))
    T.check(proto.GetVTKClassName() == cls.__name__, "%s: class %r" % (name, proto.GetVTKClassName()))
    hints = proto.GetHints()
    menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
    T.check(menu is not None and menu.GetAttribute("category") == "TensorScope", "%s: not in the TensorScope menu" % name)
    doc = proto.GetDocumentation()
    T.check(bool(doc.GetShortHelp()) and bool(doc.GetLongHelp()), "%s: documentation missing" % name)
    it = proto.NewPropertyIterator()
    it.Begin()
    while not it.IsAtEnd():
        p = it.GetProperty()
        if not p.GetInformationOnly() and p.GetXMLName() != "Input":
            d = p.GetDocumentation()
            T.check(d is not None and bool(d.GetDescription().strip()), "%s.%s has no documentation" % (name, it.GetKey()))
        it.Next()


def same_data(a, b, what):
    """Points, point and cell arrays, field data: identical."""
    if not T.check(a.GetNumberOfPoints() == b.GetNumberOfPoints() and a.GetNumberOfCells() == b.GetNumberOfCells(),
                   "%s: %d points / %d cells in ParaView, %d / %d in Python" % (
                       what, a.GetNumberOfPoints(), a.GetNumberOfCells(), b.GetNumberOfPoints(), b.GetNumberOfCells())):
        return
    if a.GetNumberOfPoints():
        T.check(np.array_equal(vtk_to_numpy(a.GetPoints().GetData()), vtk_to_numpy(b.GetPoints().GetData())),
                "%s: points differ" % what)
    for attr in ("GetPointData", "GetCellData"):
        da, db = getattr(a, attr)(), getattr(b, attr)()
        for i in range(db.GetNumberOfArrays()):
            arr = db.GetArray(i)
            if arr is None:
                continue
            other = da.GetArray(arr.GetName())
            if T.check(other is not None, "%s: %s array %s missing in ParaView" % (what, attr[3:], arr.GetName())):
                T.check(np.array_equal(vtk_to_numpy(other), vtk_to_numpy(arr)),
                        "%s: %s array %s differs" % (what, attr[3:], arr.GetName()))
    fa, fb = a.GetFieldData(), b.GetFieldData()
    for i in range(fb.GetNumberOfArrays()):
        arr = fb.GetArray(i)
        if arr is None:
            continue  # strings
        other = fa.GetArray(arr.GetName())
        T.check(other is not None and other.GetTuple1(0) == arr.GetTuple1(0),
                "%s: field data %s differs" % (what, arr.GetName()))


def source(kind, resolution):
    s = tensorscope.vtkNRoSyMeshSource()
    s.SetMeshType(kind)
    s.SetResolution(resolution)
    return s


def py(cls, upstream, **settings):
    f = cls()
    f.SetInputConnection(upstream.GetOutputPort())
    for k, v in settings.items():
        getattr(f, "Set" + k)(*v) if isinstance(v, tuple) else getattr(f, "Set" + k)(v)
    return f


FIELD = ["POINTS", "RoSyField"]
M = tensorscope.vtkNRoSyMeshSource

# --- sphere -> relaxation -> topology editor
ELEMENTS = [40, 1, 0.0, 700, -1, 0.0]
sphere = NRoSyMeshSource(MeshType=M.SPHERE, Resolution=3)
relax = NRoSyRelaxation(sphere, Order=4, SingularElements=ELEMENTS)
p_relax = py(tensorscope.vtkNRoSyRelaxation, source(M.SPHERE, 3), Order=4)
p_relax.AddSingularElement(40, 1, 0.0)
p_relax.AddSingularElement(700, -1, 0.0)
# The designed pair: the ids (singularity order) of a +1/4 and a -1/4.
p_sing = tensorscope.vtkNRoSySingularities()
p_sing.SetInputConnection(p_relax.GetOutputPort())
p_sing.SetInputArrayToProcess(0, 0, 0, 0, "RoSyField")
p_sing.Update()
numerators = vtk_to_numpy(p_sing.GetOutput().GetPointData().GetArray("IndexNumerator"))
PAIR = [int(np.flatnonzero(numerators == 1)[0]), int(np.flatnonzero(numerators == -1)[0])]
edit = NRoSyTopologyEditor(relax, Field=FIELD, SingularityIds=PAIR)
p_edit = py(tensorscope.vtkNRoSyTopologyEditor, p_relax, SingularityIds=tuple(PAIR))
p_edit.SetInputArrayToProcess(0, 0, 0, 0, "RoSyField")

# --- torus -> curvature tensor (cross field) -> hatching
torus = NRoSyMeshSource(MeshType=M.TORUS, Resolution=3)
curv = CurvatureTensor(torus, OutputRoSyOrder=4)
hatch = NRoSyHatching(curv, Field=FIELD)
p_curv = py(tensorscope.vtkCurvatureTensor, source(M.TORUS, 3), OutputRoSyOrder=4)
p_hatch = py(tensorscope.vtkNRoSyHatching, p_curv)
p_hatch.SetInputArrayToProcess(0, 0, 0, 0, "RoSyField")

# --- two rounded cubes -> geometry-aware 4-RoSy -> remeshing lines
cubes = NRoSyMeshSource(MeshType=M.TWO_CUBES, Resolution=2)
geo = GeometryAwareNRoSy(cubes, Order=4)
remesh = NRoSyRemeshingLines(geo, Field=FIELD)
p_geo = py(tensorscope.vtkGeometryAwareNRoSy, source(M.TWO_CUBES, 2), Order=4)
p_remesh = py(tensorscope.vtkNRoSyRemeshingLines, p_geo)
p_remesh.SetInputArrayToProcess(0, 0, 0, 0, "RoSyField")

# Defaults: XML == C++, on untouched proxies (the pipeline's set a few).
for name in PROXIES:
    untouched = globals()[name](Input=sphere)
    tspv.check_defaults(T, untouched, name, PROXIES[name][1](), skip=SKIP)
    Delete(untouched)

for what, proxy, direct in (("relaxation", relax, p_relax), ("topology editor", edit, p_edit),
                            ("curvature tensor", curv, p_curv), ("hatching", hatch, p_hatch),
                            ("geometry-aware", geo, p_geo), ("remeshing lines", remesh, p_remesh)):
    proxy.UpdatePipeline()
    direct.Update()
    same_data(servermanager.Fetch(proxy), direct.GetOutput(), what)

# Known answers.
total = p_sing.GetOutput().GetFieldData().GetArray("IndexNumeratorSum").GetTuple1(0)
T.check(total == 8, "relaxed sphere: index numerators sum to %g, expected 4 chi = 8" % total)
T.check(p_edit.GetOutput().GetFieldData().GetArray("EditSucceeded").GetTuple1(0) == 1, "edit failed")
after = tensorscope.vtkNRoSySingularities()
after.SetInputConnection(p_edit.GetOutputPort())
after.SetInputArrayToProcess(0, 0, 0, 0, "RoSyField")
after.Update()
T.check(after.GetOutput().GetNumberOfPoints() == p_sing.GetOutput().GetNumberOfPoints() - 2,
        "edit: %d singularities before, %d after" % (p_sing.GetOutput().GetNumberOfPoints(),
                                                      after.GetOutput().GetNumberOfPoints()))
fam = vtk_to_numpy(p_hatch.GetOutput().GetCellData().GetArray("Family"))
T.check((fam == 0).sum() > 0 and (fam == 1).sum() > 0, "hatching: families %s" % np.bincount(fam))
T.check(p_remesh.GetOutput().GetFieldData().GetArray("NumberOfSeparatrices").GetTuple1(0) > 0,
        "remeshing lines: no separatrices")

T.finish()
