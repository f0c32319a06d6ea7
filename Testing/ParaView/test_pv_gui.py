"""Run inside the ParaView GUI (paraview --script=... --exit): the plugin
loads, its sources and filters build a pipeline with their default arrays,
and the result renders colored by the tensor mode."""
import os

from paraview.simple import *

LoadPlugin(os.environ["TENSORSCOPE_PLUGIN"], remote=False, ns=globals())
vortex = SullivanVortex(Dimensions=[24, 24, 24])
strain = RateOfStrainTensor(vortex)          # default array: the velocity
invariants = TensorInvariants(strain)        # default array: the rate of strain
invariants.UpdatePipeline()
info = invariants.GetDataInformation()
points = info.GetNumberOfPoints()
arrays = [invariants.PointData[i].GetName() for i in range(len(invariants.PointData))]
assert points == 24 ** 3, points
for name in ("RateOfStrain", "Mode", "Eigenvalues", "TensorClass"):
    assert name in arrays, (name, arrays)
lo, hi = invariants.PointData["Mode"].GetRange()
assert -1.0 <= lo < 0.0 < hi <= 1.0, (lo, hi)
view = GetActiveViewOrCreate("RenderView")
display = Show(Slice(invariants), view)
ColorBy(display, ("POINTS", "Mode"))
Render(view)
SaveScreenshot(os.path.join(os.environ["TENSORSCOPE_TEMP"], "paraview-gui.png"), view,
               ImageResolution=[640, 480])
print("TensorScope GUI OK: %d points, mode in [%.3f, %.3f]" % (points, lo, hi))
