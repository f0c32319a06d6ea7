"""N-RoSy LIC painted on surfaces in image space (thesis 4.1.3), for pvbatch /
pvpython scripts.

Each member-field LIC pass is one render of ParaView's Surface LIC
representation (VTK's RenderingLICOpenGL2: vtkSurfaceLICInterface and
vtkLineIntegralConvolution2D, on the GPU); the decomposition, the blending
of I and I' and the contrast correction are done on the captured images.

Per vertex, with the member vectors m_0 .. m_{N-1} (rotations of each other
by 2 pi/N in the tangent plane, never on the screen: the surface subtlety of
4.1.3) and their screen angles b_j:
  - V_0 is the member whose screen angle is closest to 0 (ties to the
    positive side), V'_0 the one closest to pi/N (breaking angles shifted by
    pi/N, 4.1.1.3); V_k and V'_k are the members k steps further in the
    tangent plane (k < M, M = N for odd N, N/2 for even N);
  - the weight of I is cos^2(N b / 2) with b the screen angle of V_0 (zero on
    the screen-space breaking lines of V_0; approximate away from surfaces
    facing the viewer, as the thesis notes for Fig. 4.8).
Then P = w I + (1 - w) I', P = s sqrt(M)(P - mu) + 1/2 with mu the mean of
the member images on the surface (eq. 4.3, re-centred on gray: the surface
LIC's noise is not centred on 1/2), times diffuse lighting.

    from tensorscope.nrosy_surface_lic import nrosy_surface_lic
    image = nrosy_surface_lic(mesh, "member", 3, size=(512, 512), png="out.png")

`mesh` is a vtkPolyData (triangles) with a 3-component point array of member
vectors (tangent to the surface; the length is ignored). Needs ParaView
(paraview.simple), e.g. under pvbatch or pvpython.
"""
import atexit
import math

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter


_VIEW = None


def release():
    """Deletes the render view kept between calls (also done at exit)."""
    global _VIEW
    if _VIEW is not None:
        from paraview.simple import Delete
        Delete(_VIEW)
        _VIEW = None


atexit.register(release)


def member_fields(points, normals, member, n, right, up):
    """Members V_k, V'_k (k < M) per vertex (arrays of shape (M, P, 3)) and
    the weight of I, from the screen axes @p right and @p up."""
    m = n // 2 if n % 2 == 0 else n
    t = member - (member * normals).sum(1)[:, None] * normals
    length = np.linalg.norm(t, axis=1)
    ok = length > 1e-12
    t[ok] /= length[ok][:, None]
    b = np.cross(normals, t)
    angles = 2 * np.pi * np.arange(n) / n
    # members[j]: m_j = cos(a_j) t + sin(a_j) b, a rotation in the tangent plane.
    members = np.cos(angles)[:, None, None] * t[None] + np.sin(angles)[:, None, None] * b[None]
    screen = np.arctan2((members * up).sum(2), (members * right).sum(2))  # (N, P)

    def closest(phi):
        d = np.angle(np.exp(1j * (screen - phi)))  # (-pi, pi]
        return np.argmin(np.abs(d), axis=0)

    j0, j1 = closest(0.0), closest(np.pi / n)
    idx = np.arange(points.shape[0])
    v = np.stack([members[(j0 + k) % n, idx] for k in range(m)])
    vs = np.stack([members[(j1 + k) % n, idx] for k in range(m)])
    v[:, ~ok] = 0.0
    vs[:, ~ok] = 0.0
    weight = np.cos(0.5 * n * screen[j0, idx]) ** 2
    weight[~ok] = 0.5
    return v, vs, weight


def nrosy_surface_lic(mesh, array, n, size=(512, 512), steps=40, step_size=0.4, enhancement=1.4,
                      camera=None, png=None, intermediates=None):
    """Renders the N-RoSy LIC of @p mesh's member-vector point array @p array
    (order @p n) and returns the image as a float array (height, width) in
    [0, 1] (0 off the surface). @p camera: a function taking the render view
    to set the camera (default: ResetCamera). @p png: file to write.
    @p intermediates: a dict that receives I_k, IPrime_k, I, IPrime, weight,
    mask, light and corrected (before lighting)."""
    from paraview import servermanager
    from paraview.simple import (CreateView, Delete, Render, ResetCamera, Show,
                                 PVTrivialProducer, GetColorTransferFunction)

    if n is None or int(n) <= 0:
        raise ValueError("the order N must be positive (got %r)" % (n,))
    if not isinstance(mesh, vtkPolyData) or mesh.GetNumberOfPolys() == 0:
        raise ValueError("the input must be a vtkPolyData with triangles")
    field = mesh.GetPointData().GetArray(array)
    if field is None or field.GetNumberOfComponents() != 3:
        raise ValueError("the mesh has no 3-component point array %r" % (array,))
    n = int(n)
    m = n // 2 if n % 2 == 0 else n
    normals_filter = vtkPolyDataNormals()
    normals_filter.SetInputData(mesh)
    normals_filter.SplittingOff()
    normals_filter.ComputePointNormalsOn()
    normals_filter.Update()
    surface = vtkPolyData()
    surface.DeepCopy(normals_filter.GetOutput())
    points = vtk_to_numpy(surface.GetPoints().GetData()).astype(float)
    normals = vtk_to_numpy(surface.GetPointData().GetNormals()).astype(float)
    member = vtk_to_numpy(surface.GetPointData().GetArray(array)).astype(float)
    if not np.all(np.isfinite(member)):
        raise ValueError("the field %r has NaN/Inf values" % (array,))
    if not np.any(np.linalg.norm(member, axis=1) > 0):
        raise ValueError("the field %r is zero everywhere" % (array,))

    global _VIEW
    if _VIEW is None:
        # One view for all calls: creating a render window again after
        # deleting one aborts now and then in X (GLX under xvfb).
        _VIEW = CreateView("RenderView")
    view = _VIEW
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    view.Background = [0, 0, 0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    source = PVTrivialProducer()
    source.GetClientSideObject().SetOutput(surface)
    display = Show(source, view)
    display.ColorArrayName = [None, ""]
    display.DiffuseColor = [1, 1, 1]
    display.AmbientColor = [1, 1, 1]
    ResetCamera(view)
    if camera:
        camera(view)
    Render(view)
    cam = view.GetActiveCamera()
    direction = np.array(cam.GetDirectionOfProjection())
    up = np.array(cam.GetViewUp())
    up = up - up.dot(direction) * direction
    up /= np.linalg.norm(up)
    right = np.cross(direction, up)
    v, vs, weight = member_fields(points, normals, member, n, right, up)

    def capture():
        Render(view)
        w2i = vtkWindowToImageFilter()
        w2i.SetInput(view.GetRenderWindow())
        w2i.ReadFrontBufferOff()
        w2i.ShouldRerenderOff()
        w2i.Update()
        img = w2i.GetOutput()
        dims = img.GetDimensions()
        rgb = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(dims[1], dims[0], -1)[..., :3]
        return rgb.astype(float) / 255.0

    def add(name, values):
        a = numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float32), deep=True)
        a.SetName(name)
        surface.GetPointData().AddArray(a)

    for k in range(m):
        add("V%d" % k, v[k])
        add("VPrime%d" % k, vs[k])
    add("WeightI", weight)
    surface.Modified()
    source.MarkModified(source)

    # Unlit passes: mask (white surface) and weight (gray map of WeightI).
    display.SetRepresentationType("Surface")
    display.Ambient = 1.0
    display.Diffuse = 0.0
    mask = capture()[..., 0] > 0.5
    display.ColorArrayName = ["POINTS", "WeightI"]
    lut = GetColorTransferFunction("WeightI")
    lut.RGBPoints = [0.0, 0, 0, 0, 1.0, 1, 1, 1]
    lut.ColorSpace = "RGB"
    lut.AutomaticRescaleRangeMode = "Never"
    display.LookupTable = lut
    display.MapScalars = 1
    wimg = capture()[..., 0]
    # Diffuse lighting of a white surface.
    display.ColorArrayName = [None, ""]
    display.Ambient = 0.0
    display.Diffuse = 1.0
    light = capture()[..., 0]

    # One Surface LIC render per member field (GPU), pure LIC, unlit.
    display.SetRepresentationType("Surface LIC")
    display.Ambient = 1.0
    display.Diffuse = 0.0
    display.LICIntensity = 1.0
    display.EnhanceContrast = "Off"
    display.NumberOfSteps = int(steps)
    display.StepSize = float(step_size)
    display.NormalizeVectors = 1
    images, shifted = [], []
    for k in range(m):
        for name, out in (("V%d" % k, images), ("VPrime%d" % k, shifted)):
            display.SelectInputVectors = ["POINTS", name]
            out.append(capture()[..., 0])
    Delete(display)
    Delete(source)

    I = np.mean(images, axis=0)
    Ip = np.mean(shifted, axis=0)
    blend = wimg * I + (1.0 - wimg) * Ip
    mu = float(np.mean([img[mask].mean() for img in images])) if mask.any() else 0.5
    corrected = np.clip(enhancement * math.sqrt(m) * (blend - mu) + 0.5, 0.0, 1.0)
    final = np.where(mask, corrected * light, 0.0)
    if intermediates is not None:
        intermediates.update(I_k=images, IPrime_k=shifted, I=I, IPrime=Ip, weight=wimg, mask=mask, light=light,
                             corrected=corrected)
    if png:
        write_png(final, png)
    return final


def write_png(gray, path):
    """Writes a (height, width) array in [0, 1] as an 8-bit gray PNG (row 0 at
    the bottom, as captured)."""
    h, w = gray.shape
    img = vtkImageData()
    img.SetDimensions(w, h, 1)
    values = numpy_to_vtk(np.ascontiguousarray((np.clip(gray, 0, 1) * 255 + 0.5).astype(np.uint8).ravel()), deep=True)
    img.GetPointData().SetScalars(values)
    writer = vtkPNGWriter()
    writer.SetInputData(img)
    writer.SetFileName(path)
    writer.Write()


def render_surface_lic(mesh, array, n, size=(512, 512), camera=None, png=None, overlays=False, naive=False,
                       background=(0.1, 0.1, 0.12), info=None, **settings):
    """Renders @p mesh's N-RoSy field (member-vector point array @p array,
    order @p n) with the C++ GPU mapper tensorscope.vtkNRoSySurfaceLICMapper
    (blending and contrast correction in shaders; no ParaView needed, works
    in python3, pvpython and pvbatch) and returns the RGB image as a float
    array (height, width, 3), row 0 at the bottom.

    @p camera: a function taking the vtkCamera (after ResetCamera).
    @p overlays: add singularities (positive yellow, negative cyan) and
    separatrices (red) with tensorscope.vtkNRoSySurfaceLICOverlays.
    @p naive: the naive N-RoSy LIC (4.2) instead of ours. Other keywords set
    mapper properties: KernelLength=30.0, StepSize=0.5, NoiseSeed=3,
    ContrastEnhancement=1.0, Lighting=False, ...
    @p info: a dict, filled with the mapper's diagnostics of the render
    (NumberOfMemberFields, NumberOfLICPasses, LastRenderPainted, LastMean,
    LastSurfacePixels) and, with overlays, the numbers of positive and
    negative singularities and of separatrices.
    Raises ValueError when the mapper rejects the input."""
    import tensorscope
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
    from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderWindow, vtkRenderer

    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(*size)
    renderer = vtkRenderer()
    renderer.SetBackground(*background)
    window.AddRenderer(renderer)
    mapper = tensorscope.vtkNRoSySurfaceLICMapper()
    mapper.SetInputData(mesh)
    mapper.SetInputArrayToProcess(0, 0, 0, 0, array)
    mapper.SetOrder(int(n))
    mapper.SetNaiveLIC(bool(naive))
    for key, value in settings.items():
        getattr(mapper, "Set" + key)(value)
    errors = []
    mapper.AddObserver("ErrorEvent", lambda obj, event: errors.append(event))
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer.AddActor(actor)
    if overlays:
        o = tensorscope.vtkNRoSySurfaceLICOverlays()
        o.SetInputData(mesh)
        o.SetInputArrayName(array)
        o.SetOrder(int(n))
        if not o.Update():
            raise ValueError("the singularities of %r could not be computed" % (array,))
        o.AddToRenderer(renderer)
    renderer.ResetCamera()
    if camera:
        camera(renderer.GetActiveCamera())
    renderer.ResetCameraClippingRange()
    window.Render()
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(window)
    w2i.ReadFrontBufferOff()
    w2i.Update()
    img = w2i.GetOutput()
    painted = mapper.GetLastRenderPainted()
    if info is not None:
        for key in ("NumberOfMemberFields", "NumberOfLICPasses", "LastRenderPainted", "LastMean",
                    "LastSurfacePixels"):
            info[key] = getattr(mapper, "Get" + key)()
        if overlays:
            info["PositiveSingularities"] = o.GetNumberOfPositiveSingularities()
            info["NegativeSingularities"] = o.GetNumberOfNegativeSingularities()
            info["Separatrices"] = o.GetNumberOfSeparatrices()
    window.Finalize()
    if not painted:
        raise ValueError("vtkNRoSySurfaceLICMapper rejected the input (see the error above)")
    if png:
        writer = vtkPNGWriter()
        writer.SetInputData(img)
        writer.SetFileName(png)
        writer.Write()
    dims = img.GetDimensions()
    rgb = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(dims[1], dims[0], -1)[..., :3]
    return rgb.astype(float) / 255.0
