"""`tensorscope analyze` on the input formats of Apps/tensorscope/tsReaders.h,
each against a known answer:

  plot3d        the shared NASA blunt fin (skipped when absent): the velocity
                momentum / density is analyzed on all 40 x 32 x 32 points, and
                its rate of strain (max |deviator|) matches numpy's finite
                differences on the curvilinear grid; a .g file is PLOT3D, or
                Exodus II when it is netCDF (the shared disk reactor);
  plot3dlinear  u = A x on a skewed PLOT3D grid with a varying density, written
                here (binary double precision with Fortran byte counts, and
                ASCII): S = (A + A^T)/2;
  ensight       u = A x in EnSight Gold case files written here (binary by
                vtkEnSightWriter on tetrahedra, ASCII by hand on two
                curvilinear blocks): S = (A + A^T)/2, every array read;
  raw           u = A x in raw volumes written with numpy (float32, float64,
                big-endian float64 after a header, big-endian int16) and a
                6-component tensor: S = (A + A^T)/2, the tensor's eigenvalues;
  errors        bad raw and PLOT3D input: exit status 2, a message naming the
                problem.
"""
import os
import subprocess
import sys
import tempfile

import numpy as np

CLI = os.environ["TENSORSCOPE_CLI"]
DATA = os.environ.get("TENSORSCOPE_DATA", "")
TEMP = os.environ.get("TENSORSCOPE_TEMP", tempfile.gettempdir())

# A velocity gradient with dyadic entries: u = A x is exact in float32 (and in
# the 6 digits of ASCII EnSight) at dyadic positions.
A = np.array([[0.5, 1.25, -0.75],
              [0.25, -1.0, 0.5],
              [-1.5, 2.0, 0.75]])


def run(*args):
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def check(condition, message):
    if not condition:
        sys.exit("FAIL: " + message)


def leaves(out_dir):
    """The data sets of out_dir/tensors.<ext> (a multiblock's leaves, in order)."""
    from vtkmodules.vtkIOXML import vtkXMLGenericDataObjectReader
    from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet
    files = [f for f in os.listdir(out_dir) if f.startswith("tensors.")]
    check(len(files) == 1, "%s: tensors file: %s" % (out_dir, files))
    r = vtkXMLGenericDataObjectReader()
    r.SetFileName(os.path.join(out_dir, files[0]))
    r.Update()
    data = r.GetOutputDataObject(0)
    if not isinstance(data, vtkCompositeDataSet):
        return [data]
    it = data.NewIterator()
    it.InitTraversal()
    out = []
    while not it.IsDoneWithTraversal():
        out.append(it.GetCurrentDataObject())
        it.GoToNextItem()
    return out


def point_array(ds, name):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    a = ds.GetPointData().GetArray(name)
    check(a is not None, "no point array '%s' in %s" % (name, ds.GetClassName()))
    return vtk_to_numpy(a).reshape(ds.GetNumberOfPoints(), -1)


def summary_value(out, label):
    for line in out.splitlines():
        if line.startswith(label):
            return line[len(label):].strip()
    sys.exit("FAIL: no '%s' in the summary:\n%s" % (label, out))


def check_linear(out_dir, label, points, gradient=A):
    """Every point's RateOfStrain equals (G + G^T)/2 to 1e-6, G the gradient."""
    expected = 0.5 * (gradient + gradient.T)
    total = 0
    for ds in leaves(out_dir):
        strain = point_array(ds, "RateOfStrain").reshape(-1, 3, 3)
        error = np.abs(strain - expected).max()
        check(error < 1e-6, "%s: |S - (A + A^T)/2| = %g" % (label, error))
        total += ds.GetNumberOfPoints()
    check(total == points, "%s: %d points, expected %d" % (label, total, points))


def analyze(label, *args):
    out_dir = os.path.join(TEMP, "cli-readers-" + label)
    rc, out, err = run(*args, "--out", out_dir, "--no-picture", "--quiet")
    check(rc == 0, "%s: exit %d\n%s%s" % (label, rc, out, err))
    return out_dir, out


# ---------------------------------------------------------------- PLOT3D
def plot3d():
    fields = os.path.join(DATA, "fields")
    xyz = os.path.join(fields, "bluntfinxyz.bin")
    q = os.path.join(fields, "bluntfinq.bin")
    if not (os.path.exists(xyz) and os.path.exists(q)):
        print("skipping: the blunt fin is not under", fields)
        sys.exit(125)
    out_dir, out = analyze("bluntfin", "--input", xyz, "--plot3d-q", q)
    check("input array:         Velocity (velocity, point data)\n" in out, out)
    check("samples:             40960\n" in out, out)
    check("blocks:              1\n" in out, out)

    # The velocity read independently: momentum / density of the reader's
    # Q arrays (no function asked for), in numpy.
    from vtkmodules.vtkIOParallel import vtkMultiBlockPLOT3DReader
    reader = vtkMultiBlockPLOT3DReader()
    reader.SetXYZFileName(xyz)
    reader.SetQFileName(q)
    reader.AutoDetectFormatOn()
    reader.Update()
    grid = reader.GetOutput().GetBlock(0)
    dims = [0, 0, 0]
    grid.GetDimensions(dims)
    check(tuple(dims) == (40, 32, 32), "blunt fin dimensions %s" % (dims,))
    velocity = point_array(grid, "Momentum") / point_array(grid, "Density")
    (ds,) = leaves(out_dir)
    check(ds.GetNumberOfPoints() == 40960, "blunt fin: %d points" % ds.GetNumberOfPoints())
    written = point_array(ds, "Velocity")
    check(np.allclose(written, velocity, rtol=1e-6, atol=1e-6 * np.abs(velocity).max()),
          "blunt fin: Velocity is not momentum / density")

    # The rate of strain by numpy: finite differences in index space (central
    # inside, one-sided on the faces) through the inverse Jacobian of the grid.
    from vtkmodules.util.numpy_support import vtk_to_numpy
    shape = (dims[2], dims[1], dims[0], 3)          # k, j, i (i fastest)
    x = vtk_to_numpy(grid.GetPoints().GetData()).astype(float).reshape(shape)
    u = velocity.astype(float).reshape(shape)
    axes = (2, 1, 0)                                # d/dxi, d/deta, d/dzeta
    dx = np.stack([np.gradient(x, axis=a, edge_order=1) for a in axes], axis=-1)  # dx_m/dxi_a
    du = np.stack([np.gradient(u, axis=a, edge_order=1) for a in axes], axis=-1)  # du_i/dxi_a
    # The grid folds one edge onto a line (39 points of zero Jacobian): there
    # vtkGradientFilter gives a zero gradient, and so does this.
    regular = np.abs(np.linalg.det(dx)) > 1e-12
    inverse = np.zeros_like(dx)
    inverse[regular] = np.linalg.inv(dx[regular])
    grad = np.einsum("...ia,...am->...im", du, inverse)  # du_i/dx_m
    strain = 0.5 * (grad + np.swapaxes(grad, -1, -2)).reshape(-1, 3, 3)
    deviator = strain - np.trace(strain, axis1=1, axis2=2)[:, None, None] * np.eye(3) / 3
    magnitude = np.linalg.norm(deviator, axis=(1, 2))
    reported = float(summary_value(out, "max |deviator|:"))
    print("blunt fin max |deviator|: CLI %.6g, numpy %.6g" % (reported, magnitude.max()))
    check(abs(reported - magnitude.max()) <= 1e-4 * magnitude.max(),
          "blunt fin: max |deviator| %.6g, numpy %.6g" % (reported, magnitude.max()))
    cli_strain = point_array(ds, "RateOfStrain").reshape(-1, 3, 3)
    error = np.abs(cli_strain - strain).max() / np.abs(strain).max()
    check(error < 1e-4, "blunt fin: rate of strain differs from numpy's by %g" % error)

    # A .g file is a PLOT3D grid, or an Exodus II (Genesis) file when it is
    # netCDF: the disk reactor copied to a .g name reads as Exodus.
    disk = os.path.join(fields, "disk_out_ref.ex2")
    if os.path.exists(disk):
        genesis = os.path.join(TEMP, "disk_out_ref.g")
        with open(disk, "rb") as f, open(genesis, "wb") as g:
            g.write(f.read())
        out_dir, out = analyze("genesis", "--input", genesis, "--array", "V", "--no-curves",
                               "--no-neutral", "--no-traceless", "--no-glyphs")
        check("input array:         V (velocity, point data)\n" in out, out)
    grid_g = os.path.join(TEMP, "bluntfin.g")
    with open(xyz, "rb") as f, open(grid_g, "wb") as g:
        g.write(f.read())
    rc, _, err = run("--input", grid_g, "--no-picture", "--out", out_dir)
    check(rc == 2 and "is a PLOT3D grid" in err, err)
    out_dir, out = analyze("bluntfin-g", "--input", grid_g, "--plot3d-q", q, "--no-curves",
                           "--no-neutral", "--no-traceless", "--no-glyphs")
    check("samples:             40960\n" in out, out)


def skewed_grid(n):
    """Points of a sheared, stretched n[0] x n[1] x n[2] grid, i fastest."""
    k, j, i = np.meshgrid(*(np.arange(m, dtype=float) for m in n[::-1]), indexing="ij")
    x = 0.5 * i + 0.125 * j * j
    y = 0.25 * j + 0.1 * i
    z = 0.375 * k + 0.05 * i * j
    return np.stack([x, y, z], axis=-1).reshape(-1, 3)


def plot3d_linear():
    n = (7, 6, 5)
    points = skewed_grid(n)
    velocity = points @ A.T
    density = 1.0 + 0.25 * points[:, 0] + 0.125 * points[:, 2] ** 2
    q = np.column_stack([density, density[:, None] * velocity, 2.5 + 0.1 * points[:, 1]])

    # Binary: big-endian, double precision, Fortran records with byte counts.
    def record(f, values, dtype):
        data = np.asarray(values, dtype=dtype).tobytes()
        count = np.array([len(data)], dtype=">i4").tobytes()
        f.write(count + data + count)
    grid, solution = (os.path.join(TEMP, "linear-plot3d." + e) for e in ("xyz", "q"))
    with open(grid, "wb") as f:
        record(f, n, ">i4")
        record(f, points.T.ravel(), ">f8")  # all x, all y, all z
    with open(solution, "wb") as f:
        record(f, n, ">i4")
        record(f, [0.5, 0.0, 1e4, 0.0], ">f8")  # Mach, alpha, Reynolds, time
        record(f, q.T.ravel(), ">f8")
    out_dir, out = analyze("plot3d-binary", "--input", grid, "--plot3d-q", solution)
    check("input array:         Velocity (velocity, point data)\n" in out, out)
    check_linear(out_dir, "PLOT3D binary", np.prod(n))

    # ASCII, any file names once --plot3d-q is given.
    grid, solution = (os.path.join(TEMP, "linear-plot3d-ascii." + e) for e in ("grid", "sol"))
    with open(grid, "w") as f:
        f.write("%d %d %d\n" % n)
        np.savetxt(f, points.T.reshape(-1, 1), fmt="%.17g")
    with open(solution, "w") as f:
        f.write("%d %d %d\n0.5 0.0 1e4 0.0\n" % n)
        np.savetxt(f, q.T.reshape(-1, 1), fmt="%.17g")
    out_dir, out = analyze("plot3d-ascii", "--input", grid, "--plot3d-q", solution)
    check("input array:         Velocity (velocity, point data)\n" in out, out)
    check_linear(out_dir, "PLOT3D ASCII", np.prod(n))


# ---------------------------------------------------------------- EnSight
def ensight():
    from vtkmodules.vtkCommonCore import vtkIntArray
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
    from vtkmodules.vtkIOParallel import vtkEnSightWriter
    from vtkmodules.util.numpy_support import numpy_to_vtk

    # Binary EnSight Gold by vtkEnSightWriter: tetrahedra of a 5 x 4 x 3 image
    # (the writer skips voxels and needs a BlockId cell array).
    folder = os.path.join(TEMP, "ensight-binary")
    os.makedirs(folder, exist_ok=True)
    image = vtkImageData()
    image.SetDimensions(5, 4, 3)
    image.SetOrigin(-1.0, 0.5, 2.0)
    image.SetSpacing(0.5, 0.25, 1.0)
    tets = vtkDataSetTriangleFilter()
    tets.SetInputData(image)
    tets.Update()
    grid = tets.GetOutput()
    points = np.array([grid.GetPoint(i) for i in range(grid.GetNumberOfPoints())])
    velocity = numpy_to_vtk(points @ A.T, deep=1)
    velocity.SetName("velocity")
    grid.GetPointData().AddArray(velocity)
    block = vtkIntArray()
    block.SetName("BlockId")
    block.SetNumberOfTuples(grid.GetNumberOfCells())
    block.Fill(1)
    grid.GetCellData().AddArray(block)
    writer = vtkEnSightWriter()
    writer.SetInputData(grid)
    writer.SetPath(folder)
    writer.SetBaseName("flow")
    writer.SetNumberOfBlocks(1)
    writer.Write()
    # The case file by hand: VTK 9.2's WriteCaseFile leaves it unflushed
    # until the writer is gone.
    case = os.path.join(folder, "flow.case")
    with open(case, "w") as f:
        f.write("FORMAT\ntype: ensight gold\n\nGEOMETRY\nmodel: flow.0.00000.geo\n\n"
                "VARIABLE\nvector per node: velocity flow.0.00000_n.velocity\n")
    out_dir, out = analyze("ensight-binary", "--input", case)
    check("input array:         velocity (velocity, point data)\n" in out, out)
    check_linear(out_dir, "EnSight binary", 60)

    # ASCII EnSight Gold by hand: two curvilinear (sheared) blocks, a vector
    # and a scalar per node, a scalar per element. Positions are multiples of
    # 1/4, velocities of 1/16: exact in the format's 6 digits.
    folder = os.path.join(TEMP, "ensight-ascii")
    os.makedirs(folder, exist_ok=True)
    shear = np.array([[0.5, 0.25, 0.0], [0.0, 0.5, 0.0], [0.25, 0.0, 0.5]])
    parts = [(n, lattice(n, origin, (1, 1, 1)) @ shear.T)
             for n, origin in (((5, 4, 3), (0, 0, 0)), ((4, 3, 3), (4, -2, 1)))]

    def column(f, values):
        for v in values:
            check(float("%12.5e" % v) == v, "EnSight ASCII: %r is not exact in 6 digits" % v)
            f.write("%12.5e\n" % v)
    with open(os.path.join(folder, "flow.geo"), "w") as f:
        f.write("linear flow u = A x\nfor the tensorscope reader test\nnode id off\nelement id off\n")
        for p, (n, xyz) in enumerate(parts, 1):
            f.write("part\n%10d\nblock %d\nblock\n%10d%10d%10d\n" % ((p, p) + n))
            for c in range(3):
                column(f, xyz[:, c])
    with open(os.path.join(folder, "flow.vel"), "w") as f:
        f.write("velocity\n")
        for p, (n, xyz) in enumerate(parts, 1):
            f.write("part\n%10d\nblock\n" % p)
            for c in range(3):
                column(f, (xyz @ A.T)[:, c])
    with open(os.path.join(folder, "flow.pres"), "w") as f:
        f.write("pressure\n")
        for p, (n, xyz) in enumerate(parts, 1):
            f.write("part\n%10d\nblock\n" % p)
            column(f, 1.0 + xyz[:, 2])
    with open(os.path.join(folder, "flow.cell"), "w") as f:
        f.write("cell number\n")
        for p, (n, xyz) in enumerate(parts, 1):
            f.write("part\n%10d\nblock\n" % p)
            column(f, np.arange((n[0] - 1) * (n[1] - 1) * (n[2] - 1)) + 100 * p)
    case = os.path.join(folder, "flow.case")
    with open(case, "w") as f:
        f.write("FORMAT\ntype: ensight gold\n\nGEOMETRY\nmodel: flow.geo\n\nVARIABLE\n"
                "scalar per node: pressure flow.pres\n"
                "vector per node: velocity flow.vel\n"
                "scalar per element: cellnumber flow.cell\n")
    out_dir, out = analyze("ensight-ascii", "--input", case)
    check("input array:         velocity (velocity, point data)\n" in out, out)
    check("blocks:              2\n" in out, out)
    check_linear(out_dir, "EnSight ASCII", 60 + 36)
    for p, ds in enumerate(leaves(out_dir), 1):
        check(np.allclose(point_array(ds, "pressure").ravel(), 1.0 + parts[p - 1][1][:, 2],
                          atol=1e-5), "EnSight ASCII: pressure of part %d" % p)
        cells = ds.GetCellData().GetArray("cellnumber")
        check(cells is not None and cells.GetRange() == (100.0 * p, 100.0 * p + ds.GetNumberOfCells() - 1),
              "EnSight ASCII: cell array of part %d" % p)


# ---------------------------------------------------------------- raw
def lattice(n, origin, spacing):
    """Points of an image, x fastest."""
    k, j, i = np.meshgrid(*(np.arange(m, dtype=float) for m in n[::-1]), indexing="ij")
    ijk = np.stack([i, j, k], axis=-1).reshape(-1, 3)
    return np.asarray(origin) + ijk * np.asarray(spacing)


def raw_option(name, values):
    return ["--raw-" + name, ",".join(str(v) for v in values)]


def raw():
    cases = [
        # label, dtype, dims, origin, spacing, header, gradient
        ("float32", "<f4", (6, 5, 4), (1.0, -2.0, 0.5), (1.0, 0.5, 0.25), 0, A),
        ("float64", "<f8", (5, 6, 4), (-1.1, 0.2, 3.3), (0.3, 0.7, 0.45), 0, A),
        ("float64-big", ">f8", (4, 6, 5), (0.0, 0.0, 0.0), (0.5, 0.5, 2.0), 100, A),
        ("int16-big", ">i2", (5, 5, 5), (-2.0, -2.0, -2.0), (1.0, 1.0, 1.0), 0,
         np.array([[1.0, 3.0, -2.0], [2.0, -1.0, 4.0], [0.0, 1.0, 2.0]])),
    ]
    for label, dtype, n, origin, spacing, header, gradient in cases:
        points = lattice(n, origin, spacing)
        path = os.path.join(TEMP, "linear-%s.raw" % label)
        with open(path, "wb") as f:
            f.write(b"\xab" * header)
            f.write((points @ gradient.T).astype(dtype).tobytes())  # u, v, w per point
        args = ["--input", path, "--raw-type", {"<f4": "float32", "<f8": "float64", ">f8": "float64",
                                                ">i2": "int16"}[dtype],
                "--raw-components", "3"] + raw_option("dims", n) + raw_option("origin", origin) + \
            raw_option("spacing", spacing)
        if dtype.startswith(">"):
            args += ["--raw-endian", "big"]
        if header:
            args += ["--raw-header", str(header)]
        out_dir, out = analyze("raw-" + label, *args)
        check("input array:         Velocity (velocity, point data)\n" in out, label + ":\n" + out)
        (ds,) = leaves(out_dir)
        check(np.allclose(ds.GetBounds(), [origin[a] + s * spacing[a] * (n[a] - 1)
                                           for a in range(3) for s in (0, 1)]), label + " bounds")
        check_linear(out_dir, "raw " + label, np.prod(n), gradient)

    # A constant 6-component tensor, XX YY ZZ XY YZ XZ: its eigenvalues.
    tensor = np.array([[2.0, 0.5, -1.0], [0.5, 1.0, 0.25], [-1.0, 0.25, -0.5]])
    six = [tensor[0, 0], tensor[1, 1], tensor[2, 2], tensor[0, 1], tensor[1, 2], tensor[0, 2]]
    n = (4, 4, 3)
    path = os.path.join(TEMP, "tensor-six.raw")
    np.tile(six, np.prod(n)).astype("<f4").tofile(path)
    out_dir, out = analyze("raw-tensor", "--input", path, "--raw-type", "float32",
                           "--raw-components", "6", "--raw-dims", "4,4,3", "--no-curves",
                           "--no-neutral", "--no-traceless", "--no-glyphs")
    check("input array:         Tensor (tensor, point data)\n" in out, out)
    (ds,) = leaves(out_dir)
    expected = np.sort(np.linalg.eigvalsh(tensor))[::-1]
    error = np.abs(point_array(ds, "Eigenvalues") - expected).max()
    check(error < 1e-5, "raw tensor: eigenvalues off by %g" % error)


# ---------------------------------------------------------------- errors
def errors():
    out_dir = os.path.join(TEMP, "cli-readers-errors")
    path = os.path.join(TEMP, "errors-volume.raw")
    np.zeros((4, 5, 6, 3), dtype="<f4").tofile(path)  # 1440 bytes
    base = ["--input", path, "--out", out_dir, "--no-picture", "--quiet"]

    def fails(args, *words):
        rc, out, err = run(*args)
        check(rc == 2, "%s: exit %d (expected 2)\n%s%s" % (" ".join(args), rc, out, err))
        for w in words:
            check(w in err, "%s: '%s' not in the message:\n%s" % (" ".join(args), w, err))

    # Wrong file size: both numbers named.
    fails(base + ["--raw-dims", "6,5,4", "--raw-components", "3", "--raw-type", "float64"],
          "has 1440 bytes", "need 2880 bytes")
    fails(base + ["--raw-dims", "6,5,4", "--raw-components", "3", "--raw-type", "float32",
                  "--raw-header", "8"], "has 1440 bytes", "need 1448 bytes")
    fails(base + ["--raw-dims", "6,5,4", "--raw-type", "float32"], "has 1440 bytes",
          "need 480 bytes")
    # Unknown type, missing or bad dimensions and values.
    fails(base + ["--raw-dims", "6,5,4", "--raw-type", "float16"], "--raw-type needs one of",
          "float32", "'float16'")
    fails(base + ["--raw-type", "float32", "--raw-components", "3"], "needs --raw-dims")
    fails(base + ["--raw-dims", "6,5,4"], "needs --raw-type")
    fails(base + ["--raw-dims", "6,5", "--raw-type", "float32"], "--raw-dims needs NX,NY,NZ")
    fails(base + ["--raw-dims", "6,5,1", "--raw-type", "float32"], "three integers >= 2")
    fails(base + ["--raw-dims", "6,five,4", "--raw-type", "float32"], "--raw-dims needs")
    fails(base + ["--raw-dims", "6,5,4", "--raw-type", "float32", "--raw-components", "0"],
          "--raw-components needs")
    fails(base + ["--raw-dims", "6,5,4", "--raw-type", "float32", "--raw-spacing", "1,0,1"],
          "--raw-spacing needs")
    fails(base + ["--raw-dims", "6,5,4", "--raw-type", "float32", "--raw-origin", "1,2"],
          "--raw-origin needs")
    fails(base + ["--raw-dims", "6,5,4", "--raw-type", "float32", "--raw-endian", "middle"],
          "--raw-endian needs little or big")
    fails(base + ["--raw-dims", "6,5,4", "--raw-type", "float32", "--raw-header", "-4"],
          "--raw-header needs")
    fails(base, "is a raw volume", "--raw-dims")
    fails(["--raw-dims", "6,5,4", "--raw-type", "float32", "--no-picture"], "--input FILE")
    # PLOT3D: a solution without its grid, a grid without its solution, a
    # solution that is not there, a q file given as the grid.
    grid = os.path.join(TEMP, "errors-grid.xyz")
    with open(grid, "wb") as f:
        f.write(np.array([2, 2, 2], dtype="<i4").tobytes() + np.zeros(24, dtype="<f4").tobytes())
    fails(["--plot3d-q", grid, "--no-picture"], "--plot3d-q needs its grid file")
    fails(["--input", grid, "--no-picture", "--out", out_dir], "is a PLOT3D grid", "--plot3d-q")
    fails(["--input", grid, "--plot3d-q", "/no/such/solution.q", "--no-picture", "--out", out_dir],
          "cannot open PLOT3D solution (q) file '/no/such/solution.q'")
    empty = os.path.join(TEMP, "errors-empty.q")
    open(empty, "w").close()
    fails(["--input", grid, "--plot3d-q", empty, "--no-picture", "--out", out_dir],
          "PLOT3D solution (q) file", "is empty")
    fails(["--input", empty, "--no-picture", "--out", out_dir], "PLOT3D solution (q) file",
          "--input GRID --plot3d-q")
    fails(["--input", grid, "--plot3d-q", empty, "--raw-dims", "2,2,2", "--raw-type", "uint8"],
          "not both")
    fails(["--plot3d-q"], "--plot3d-q needs the PLOT3D solution")


{"plot3d": plot3d, "plot3dlinear": plot3d_linear, "ensight": ensight, "raw": raw,
 "errors": errors}[sys.argv[1]]()
print(sys.argv[1], "OK")
