"""`import tensorscope` exposes every wrapped class, and each can be built."""
import sys

import tensorscope

EXPECTED = [
    "vtkRateOfStrainTensor", "vtkTensorInvariants", "vtkTensorSmoothing",
    "vtkAnalyticFlowSource", "vtkSullivanVortexSource", "vtkABCFlowSource",
    "vtkTornadoSource", "vtkBenardConvectionSource", "vtkLinearTensorFieldSource",
    "vtkDegenerateCurves", "vtkDegenerateCurveTubes",
    "vtkTracelessSuperquadricGlyphs", "vtkTracelessGlyphMapper",
]
missing = [name for name in EXPECTED if not hasattr(tensorscope, name)]
if missing:
    sys.exit("missing from tensorscope: %s" % missing)
for name in EXPECTED:
    if name == "vtkAnalyticFlowSource":  # abstract
        continue
    obj = getattr(tensorscope, name)()
    assert obj.GetClassName() == name, obj.GetClassName()
    text = str(obj)  # PrintSelf
    assert name in text
print("tensorscope", tensorscope.__version__, "exposes", len(EXPECTED), "classes")
