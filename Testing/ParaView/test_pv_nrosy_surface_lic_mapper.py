"""vtkNRoSySurfaceLICMapper (the C++ GPU N-RoSy surface LIC, issue #9) in
pvbatch: the plugin's "N-RoSy Mesh Source" proxy makes a cube (flat-
subdivided) with its natural 4-RoSy field (point array NaturalField, field
data RoSyOrder = 4, one singularity of index 1/4 at each of the 8 corners);
the mesh is fetched and painted by tensorscope.nrosy_surface_lic.
render_surface_lic (the mapper in an off-screen VTK render window of the
pvbatch process; the order comes from RoSyOrder).

  - unlit, no contrast enhancement: the mapper painted, M = 2 member fields,
    2M = 4 LIC passes, the mean mu of P on the surface (LastMean) and the
    mean gray of the surface pixels are 0.5 within 0.05, the standard
    deviation is a LIC texture's (0.08-0.3), LastSurfacePixels matches the
    surface pixels counted in the picture within 3%;
  - lit, with overlays: the 8 positive singularities of index 1/4 (no
    negative one) and their separatrices, the picture against the baseline
    TestPVNRoSySurfaceLICMapperCube4.png (new image kept in TENSORSCOPE_TEMP
    on a mismatch), and the same render done by /usr/bin/python3 (this file
    run with "child", the mesh from tensorscope.vtkNRoSyMeshSource directly)
    is identical to the pvbatch one within a thresholded image difference
    of 1 (bit-identical on Mesa llvmpipe);
  - Order = -1 and a missing array raise ValueError, nothing painted.
"""
import os
import shutil
import subprocess
import sys

import numpy as np

SIZE = (400, 400)
BACKGROUND = (0.1, 0.1, 0.12)
BASELINE_NAME = "TestPVNRoSySurfaceLICMapperCube4.png"


def camera(c):
    c.Azimuth(35)
    c.Elevation(30)
    c.OrthogonalizeViewUp()


def render(mesh, png, info, **settings):
    from tensorscope.nrosy_surface_lic import render_surface_lic
    return render_surface_lic(mesh, "NaturalField", 0, size=SIZE, camera=camera, png=png,
                              background=BACKGROUND, info=info, **settings)


def picture(mesh, png, info):
    """The lit picture with overlays (pvbatch and /usr/bin/python3 alike)."""
    return render(mesh, png, info, overlays=True)


def child(png):
    """Run by /usr/bin/python3: the same picture without ParaView."""
    import tensorscope
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    s = tensorscope.vtkNRoSyMeshSource()
    s.SetMeshType(tensorscope.vtkNRoSyMeshSource.CUBE)
    s.SetResolution(3)
    s.Update()
    mesh = vtkPolyData()
    mesh.DeepCopy(s.GetOutput())
    info = {}
    picture(mesh, png, info)
    print("child:", info)
    return 0


def image_difference(a, b):
    from vtkmodules.vtkImagingCore import vtkImageDifference
    from vtkmodules.vtkIOImage import vtkPNGReader
    readers = []
    for path in (a, b):
        r = vtkPNGReader()
        r.SetFileName(path)
        r.Update()
        readers.append(r)
    d = vtkImageDifference()
    d.SetInputData(readers[0].GetOutput())
    d.SetImageData(readers[1].GetOutput())
    d.Update()
    return d.GetThresholdedError()


def read_rgb(path):
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).astype(int)


def main():
    from paraview import servermanager
    import paraview.simple
    import tspv

    tspv.load_plugin(vars(paraview.simple))
    T = tspv.Checker("ParaView.NRoSySurfaceLICMapper")
    temp = tspv.require_env("TENSORSCOPE_TEMP")
    baselines = tspv.require_env("TENSORSCOPE_BASELINE")

    source = paraview.simple.NRoSyMeshSource(MeshType=7, Resolution=3)  # cube, natural 4-RoSy
    source.UpdatePipeline()
    mesh = servermanager.Fetch(source)
    order = mesh.GetFieldData().GetArray("RoSyOrder")
    T.check(mesh.GetPointData().GetArray("NaturalField") is not None, "the cube has no NaturalField")
    T.check(order is not None and int(order.GetTuple1(0)) == 4, "the cube's RoSyOrder is not 4")
    print("cube: %d points, %d triangles" % (mesh.GetNumberOfPoints(), mesh.GetNumberOfCells()))

    # Statistics: unlit, contrast correction without enhancement.
    info = {}
    rgb = render(mesh, None, info, Lighting=False, ContrastEnhancement=1.0)
    print("unlit:", info)
    mask = np.abs(rgb - np.asarray(BACKGROUND)[None, None, :]).sum(2) > 0.03
    gray = rgb[..., 0][mask]
    T.check(info["LastRenderPainted"], "unlit render not painted")
    T.check(info["NumberOfMemberFields"] == 2, "M = %d, not 2" % info["NumberOfMemberFields"])
    T.check(info["NumberOfLICPasses"] == 4, "%d LIC passes, not 2M = 4" % info["NumberOfLICPasses"])
    T.check(abs(info["LastMean"] - 0.5) < 0.05, "mu = %.3f, not 0.5 +- 0.05" % info["LastMean"])
    print("surface pixels: %d in the picture, %d by the mapper; gray mean %.3f std %.3f"
          % (mask.sum(), info["LastSurfacePixels"], gray.mean(), gray.std()))
    T.check(mask.mean() > 0.2, "the cube covers %.2f of the picture" % mask.mean())
    T.check(abs(gray.mean() - 0.5) < 0.05, "surface gray mean %.3f, not 0.5 +- 0.05" % gray.mean())
    T.check(0.08 < gray.std() < 0.3, "surface gray std %.3f is not a LIC texture's" % gray.std())
    T.check(abs(info["LastSurfacePixels"] - mask.sum()) <= 0.03 * mask.sum(),
            "LastSurfacePixels %d vs %d surface pixels" % (info["LastSurfacePixels"], mask.sum()))

    # The picture: lit, overlays; baseline and the same render in /usr/bin/python3.
    info = {}
    png = os.path.join(temp, BASELINE_NAME)
    picture(mesh, png, info)
    print("picture:", info)
    T.check(info["LastRenderPainted"] and info["NumberOfLICPasses"] == 4, "picture: not painted with 4 LICs")
    T.check(info["PositiveSingularities"] == 8 and info["NegativeSingularities"] == 0,
            "picture: %d positive, %d negative singularities (8 and 0 expected)"
            % (info["PositiveSingularities"], info["NegativeSingularities"]))
    T.check(info["Separatrices"] > 0, "picture: no separatrix")
    baseline = os.path.join(baselines, BASELINE_NAME)
    if T.check(os.path.exists(baseline), "no baseline %s (candidate %s)" % (baseline, png)):
        error = image_difference(png, baseline)
        print("baseline: thresholded image difference %g" % error)
        if not T.check(error <= 10.0, "picture differs from %s by %g (> 10)" % (BASELINE_NAME, error)):
            shutil.copy(png, os.path.join(temp, BASELINE_NAME.replace(".png", "-failed.png")))

    python = os.environ.get("TENSORSCOPE_PYTHON", "/usr/bin/python3")
    other = os.path.join(temp, BASELINE_NAME.replace(".png", "-python3.png"))
    if os.path.exists(other):
        os.remove(other)
    run = subprocess.run([python, os.path.abspath(__file__), "child", other], capture_output=True, text=True)
    print(run.stdout.strip())
    if T.check(run.returncode == 0 and os.path.exists(other),
               "%s child failed (%d): %s" % (python, run.returncode, run.stderr[-2000:])):
        error = image_difference(png, other)
        a, b = read_rgb(png), read_rgb(other)
        print("pvbatch vs python3: thresholded difference %g, max |difference| %d, %d pixels differ"
              % (error, np.abs(a - b).max(), int((np.abs(a - b).sum(1) > 0).sum())))
        T.check(error <= 1.0, "pvbatch and python3 pictures differ by %g (> 1)" % error)

    # Bad input through the package: an error, nothing painted.
    from tensorscope.nrosy_surface_lic import render_surface_lic
    for label, array, order in (("N = -1", "NaturalField", -1), ("missing array", "nothing", 0)):
        try:
            render_surface_lic(mesh, array, order, size=(64, 64))
            T.check(False, "%s: no ValueError" % label)
        except ValueError as e:
            T.check(True, label)
            print("%s: ValueError (%s)" % (label, e))
    T.finish()


if __name__ == "__main__":
    if len(sys.argv) > 2 and sys.argv[1] == "child":
        sys.exit(child(sys.argv[2]))
    main()
