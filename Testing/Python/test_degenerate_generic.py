"""Curves through mesh vertices and along mesh edges (non-generic placements).

The default field of vtkLinearTensorFieldSource, T = [[x, y, 0], [y, -x, 0],
[0, 0, 1]], is degenerate exactly on the z axis. With an odd number of
samples the axis is a line of grid vertices and edges, where every face
around it touches the curve; vtkDegenerateCurves perturbs vertices that are
degenerate to rounding (by 1e-6 of the deviator), so the curve still comes
out whole: one open curve from the bottom to the top, within 1e-4 of a cell
of the axis and ending within 1e-6 of a cell of the bottom and top faces,
on images and on tetrahedral grids, at even and odd sizes. And the Benard
flow's lines, which cross a mesh edge at every grid plane, give no curves of
zero length (face points within a Newton tolerance of an edge are moved onto
it when the edge's own solution is degenerate).
"""
import sys

import numpy as np

import tensorscope
from vtkmodules.util.numpy_support import vtk_to_numpy

failures = 0
for output in ("image", "tetrahedra"):
    for n in (10, 11, 21):
        src = tensorscope.vtkLinearTensorFieldSource()
        src.SetDimensions(n, n, n)
        if output == "tetrahedra":
            src.SetOutputTypeToTetrahedra()
        dc = tensorscope.vtkDegenerateCurves()
        # The extraction itself (not its significance): every curve.
        dc.SetMinimumSignificance(0)
        dc.SetInputConnection(src.GetOutputPort())
        dc.Update()
        out = dc.GetOutput()
        cell = 1.0 / (n - 1)
        ok = out.GetNumberOfCells() == 1
        if ok:
            p = vtk_to_numpy(out.GetPoints().GetData())
            closed = out.GetCellData().GetArray("Closed").GetValue(0)
            ok = (not closed and np.hypot(p[:, 0], p[:, 1]).max() < 1e-4 * cell
                  and abs(p[:, 2].min() + 0.5) < 1e-6 * cell and abs(p[:, 2].max() - 0.5) < 1e-6 * cell)
        print(("ok   " if ok else "FAIL ") + "%s %d^3: %d curve(s) along the z axis"
              % (output, n, out.GetNumberOfCells()))
        failures += not ok
# The Benard rolls' degenerate lines run along y at the roll boundaries,
# through the centres of voxel faces, i.e. across the faces' diagonals (mesh
# edges) at every grid plane. Every face around such an edge meets the curve
# at one point, which the face solver must take from the edge itself: points
# 1e-7 beside it, differently per face, left clusters of unmerged points and
# 77 curves of zero length at 48^3.
src = tensorscope.vtkBenardConvectionSource()
src.SetDimensions(48, 48, 48)
ros = tensorscope.vtkRateOfStrainTensor()
ros.SetInputConnection(src.GetOutputPort())
dc = tensorscope.vtkDegenerateCurves()
# The extraction itself (not its significance): every curve.
dc.SetMinimumSignificance(0)
dc.SetInputConnection(ros.GetOutputPort())
dc.SetInputArrayToProcess(0, 0, 0, 0, "RateOfStrain")
dc.Update()
out = dc.GetOutput()
cell = np.linalg.norm(src.GetOutput().GetSpacing())
lengths = vtk_to_numpy(out.GetCellData().GetArray("Length"))
short = int((lengths < 1e-3 * cell).sum())
ok = out.GetNumberOfCells() > 0 and short == 0
print(("ok   " if ok else "FAIL ") + "Benard 48^3: %d curves, %d shorter than 1e-3 cell"
      % (out.GetNumberOfCells(), short))
failures += not ok
sys.exit(1 if failures else 0)
