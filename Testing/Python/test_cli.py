"""The `tensorscope` program: usage, errors with clear messages and exit
codes, every built-in source, real data (skipped when ../shared/data is absent)."""
import os
import re
import subprocess
import sys
import tempfile

CLI = os.environ["TENSORSCOPE_CLI"]
DATA = os.environ.get("TENSORSCOPE_DATA", "")
TEMP = os.environ.get("TENSORSCOPE_TEMP", tempfile.gettempdir())


def run(*args):
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def check(condition, message):
    if not condition:
        sys.exit("FAIL: " + message)


def usage():
    rc, out, err = run("--help")
    check(rc == 0 and "Usage:" in out and "--source" in out and "--input" in out, out + err)
    rc, out, _ = run("--version")
    check(rc == 0 and out.startswith("tensorscope "), out)
    rc, _, err = run("--bogus")
    check(rc == 2 and "unknown argument '--bogus'" in err, err)
    rc, _, err = run("--source", "nowhere")
    check(rc == 2 and "--source needs one of" in err, err)
    rc, _, err = run("--dims", "two")
    check(rc == 2 and "--dims needs an integer" in err, err)
    rc, _, err = run("--hyperstreamlines", "diagonal")
    check(rc == 2 and "--hyperstreamlines needs major, medium or minor" in err, err)
    rc, _, err = run("--separation", "2")
    check(rc == 2 and "--separation needs a fraction" in err, err)
    rc, _, err = run("--min-neutral-strength", "1.5")
    check(rc == 2 and "--min-neutral-strength needs a fraction" in err, err)


def errors():
    out_dir = os.path.join(TEMP, "cli-errors")
    rc, _, err = run("--input", "/no/such/file.vti", "--out", out_dir, "--no-picture")
    check(rc == 2 and "cannot open input file '/no/such/file.vti'" in err, err)
    # A file that exists but is not data.
    junk = os.path.join(TEMP, "junk.vti")
    with open(junk, "w") as f:
        f.write("this is not a VTK file\n")
    rc, _, err = run("--input", junk, "--out", out_dir, "--no-picture", "--quiet")
    check(rc == 2 and "cannot read" in err, err)
    rc, _, err = run("--input", junk.replace(".vti", ".xyzw"), "--no-picture")
    check(rc == 2, err)
    open(junk.replace(".vti", ".xyzw"), "w").close()
    rc, _, err = run("--input", junk.replace(".vti", ".xyzw"), "--no-picture")
    check(rc == 2 and "unsupported file format" in err, err)
    # Missing array and wrong component count, on a file written here.
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
    img = vtkImageData()
    img.SetDimensions(5, 5, 5)
    a = vtkDoubleArray()
    a.SetName("Flat")
    a.SetNumberOfComponents(2)
    a.SetNumberOfTuples(125)
    a.Fill(1.0)
    img.GetPointData().AddArray(a)
    path = os.path.join(TEMP, "twocomponents.vti")
    w = vtkXMLImageDataWriter()
    w.SetFileName(path)
    w.SetInputData(img)
    w.Write()
    rc, _, err = run("--input", path, "--array", "Velocity", "--no-picture", "--out", out_dir)
    check(rc == 2 and "no point or cell array named 'Velocity'" in err and "Flat" in err, err)
    rc, _, err = run("--input", path, "--array", "Flat", "--no-picture", "--out", out_dir)
    check(rc == 2 and "has 2 components; expected 3" in err, err)
    rc, _, err = run("--input", path, "--no-picture", "--out", out_dir)
    check(rc == 2 and "no velocity (3-component) or tensor" in err, err)


def sources():
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader
    for name in ("sullivan", "twosullivan", "abc", "tornado", "benard"):
        out_dir = os.path.join(TEMP, "cli-" + name)
        rc, out, err = run("--source", name, "--dims", "16", "--out", out_dir, "--no-picture")
        check(rc == 0, name + ": " + err)
        check("linear / planar / neutral" in out and "divergence" in out, out)
        r = vtkXMLImageDataReader()
        r.SetFileName(os.path.join(out_dir, "tensors.vti"))
        r.Update()
        pd = r.GetOutput().GetPointData()
        for array in ("Velocity", "RateOfStrain", "Vorticity", "Divergence", "Eigenvalues",
                      "MajorEigenvector", "Mode", "LuneTheta", "TensorClass"):
            check(pd.GetArray(array) is not None, name + " lacks " + array)
        check(r.GetOutput().GetNumberOfPoints() == 16 ** 3, name)
        check(os.path.exists(os.path.join(out_dir, "summary.txt")), "summary")
        check("degenerate curves:" in out and "transition points:" in out, out)
        for f in ("degenerate-curves.vtp", "transition-points.vtp"):
            check(os.path.exists(os.path.join(out_dir, f)), name + " lacks " + f)
        check(not os.path.exists(os.path.join(out_dir, "hyperstreamlines.vtp")),
              name + ": hyperstreamlines written without --hyperstreamlines")
    # --hyperstreamlines: evenly spaced lines in hyperstreamlines.vtp.
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    out_dir = os.path.join(TEMP, "cli-hyperstreamlines")
    rc, out, err = run("--dims", "16", "--out", out_dir, "--no-picture", "--no-curves",
                       "--hyperstreamlines", "minor", "--separation", "0.1")
    check(rc == 0 and "hyperstreamlines:" in out and "minor eigenvector lines" in out, out + err)
    r = vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(out_dir, "hyperstreamlines.vtp"))
    r.Update()
    lines = r.GetOutput()
    check(lines.GetNumberOfCells() > 5, "hyperstreamlines: %d lines" % lines.GetNumberOfCells())
    field = lines.GetCellData().GetArray("EigenvectorField")
    check(field is not None and field.GetRange() == (2.0, 2.0), "hyperstreamlines: not minor")


def realdata():
    fields = os.path.join(DATA, "fields")
    office = os.path.join(fields, "office.binary.vtk")
    disk = os.path.join(fields, "disk_out_ref.ex2")
    notch = os.path.join(fields, "notch_stress.vtk")
    if not all(os.path.exists(p) for p in (office, disk, notch)):
        print("skipping: real data not found under", fields)
        sys.exit(125)
    from vtkmodules.vtkIOXML import vtkXMLStructuredGridReader, vtkXMLMultiBlockDataReader
    out_dir = os.path.join(TEMP, "cli-office")
    rc, out, err = run("--input", office, "--out", out_dir, "--no-picture")
    check(rc == 0 and "vectors (velocity, point data)" in out, out + err)
    r = vtkXMLStructuredGridReader()
    r.SetFileName(os.path.join(out_dir, "tensors.vts"))
    r.Update()
    check(r.GetOutput().GetNumberOfPoints() == 8400, "office points")
    check(r.GetOutput().GetPointData().GetArray("Mode") is not None, "office mode")

    out_dir = os.path.join(TEMP, "cli-disk")
    rc, out, err = run("--input", disk, "--array", "V", "--out", out_dir, "--no-picture")
    check(rc == 0 and "V (velocity, point data)" in out, out + err)
    m = vtkXMLMultiBlockDataReader()
    m.SetFileName(os.path.join(out_dir, "tensors.vtm"))
    m.Update()
    mb = m.GetOutput()
    check(mb.IsA("vtkMultiBlockDataSet"), "disk: multiblock kept")
    leaf = mb.GetBlock(0).GetBlock(0)
    check(leaf.GetNumberOfPoints() == 8499 and leaf.GetPointData().GetArray("Eigenvalues"),
          "disk leaf")

    out_dir = os.path.join(TEMP, "cli-notch")
    # (curves skipped: this test is about reading; see the curve tests)
    rc, out, err = run("--input", notch, "--out", out_dir, "--no-picture", "--no-curves")
    check(rc == 0 and "Nodal Stress (tensor, point data)" in out, out + err)
    # Its cells list 20 (15) node ids but are VTK_HEXAHEDRON (VTK_WEDGE): the
    # statistics count only the corners, which the cells interpolate (the
    # mid-side nodes hold zero stress).
    from vtkmodules.vtkIOLegacy import vtkDataSetReader
    from vtkmodules.vtkCommonCore import vtkIdList
    reader = vtkDataSetReader()
    reader.SetFileName(notch)
    reader.Update()
    grid = reader.GetOutput()
    corners = set()
    ids = vtkIdList()
    for c in range(grid.GetNumberOfCells()):
        grid.GetCellPoints(c, ids)
        k = {12: 8, 13: 6, 10: 4, 14: 5}.get(grid.GetCellType(c), ids.GetNumberOfIds())
        corners.update(ids.GetId(m) for m in range(k))
    check("samples:             %d\n" % len(corners) in out and len(corners) < grid.GetNumberOfPoints(),
          "notch: %d corner nodes expected in the summary:\n%s" % (len(corners), out))
    rc, out, err = run("--input", office, "--array", "scalars", "--no-picture", "--out", out_dir)
    check(rc == 2 and "has 1 components" in err, err)


def noise():
    """The noise options: the scale, the noise floor, the region of interest,
    the output budget, and their bad values."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLImageDataWriter
    out_dir = os.path.join(TEMP, "cli-noise")
    rc, out, err = run("--dims", "24", "--out", out_dir, "--no-picture", "--smooth", "1.5")
    check(rc == 0 and "smoothing width 1.5 cells" in out and "noise floor:" in out, out + err)
    check("by significance:" in out and "significant region:" in out, out)
    r = vtkXMLImageDataReader()
    r.SetFileName(os.path.join(out_dir, "tensors.vti"))
    r.Update()
    fd = r.GetOutput().GetFieldData()
    check(fd.GetArray("SmoothingWidth") and fd.GetArray("SmoothingWidth").GetValue(0) == 1.5,
          "tensors.vti: SmoothingWidth field data")
    rc, out, err = run("--dims", "24", "--out", out_dir, "--no-picture", "--noise-floor", "0.5")
    check(rc == 0 and re.search(r"noise floor:\s+0\.5 .*given", out), out + err)
    for bad, message in ((["--smooth", "wide"], "--smooth needs a width"),
                         (["--smooth", "-1"], "--smooth needs a width"),
                         (["--noise-floor", "x"], "--noise-floor needs a number"),
                         (["--min-significance", "-2"], "--min-significance needs a number"),
                         (["--max-output", "lots"], "--max-output needs a number"),
                         (["--mask", "Speed"], "--mask needs ARRAY>VALUE")):
        rc, _, err = run(*bad, "--no-picture")
        check(rc == 2 and message in err, " ".join(bad) + ": " + err)
    # The budget: nothing fits into 1 kB; every file is named as skipped.
    rc, out, err = run("--dims", "16", "--out", out_dir + "-budget", "--no-picture", "--max-output", "0.001")
    check(rc == 0 and out.count("skipped:") >= 3 and "--max-output" in out, out + err)
    check(not os.path.exists(os.path.join(out_dir + "-budget", "tensors.vti")), "tensors.vti written")
    # A region of interest from a scalar array.
    src = os.path.join(out_dir, "tensors.vti")
    data = r.GetOutput()
    x = np.array([data.GetPoint(i)[0] for i in range(data.GetNumberOfPoints())])
    mask = numpy_to_vtk((x > 0).astype(float), deep=1)
    mask.SetName("Inside")
    data.GetPointData().AddArray(mask)
    data.GetFieldData().Initialize()
    masked = os.path.join(TEMP, "cli-masked.vti")
    w = vtkXMLImageDataWriter()
    w.SetFileName(masked)
    w.SetInputData(data)
    w.Write()
    rc, out, err = run("--input", masked, "--array", "Velocity", "--out", out_dir + "-mask",
                       "--no-picture", "--mask", "Inside>0.5")
    expected = int((x <= 0).sum())
    check(rc == 0 and "%d points masked out" % expected in out and "missing values:" in out, out + err)
    rc, _, err = run("--input", masked, "--array", "Velocity", "--out", out_dir + "-mask",
                     "--no-picture", "--mask", "Nowhere>0")
    check(rc == 2 and "no point array named 'Nowhere'" in err, err)


{"usage": usage, "errors": errors, "sources": sources, "realdata": realdata, "noise": noise}[sys.argv[1]]()
print(sys.argv[1], "OK")
