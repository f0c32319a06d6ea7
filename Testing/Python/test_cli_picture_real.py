"""Regression images of the CLI's pictures on real data (../shared/data/fields;
skipped when absent): the office flow and the blunt fin with the defaults
(noise floor estimated, the significant curves drawn, the mode slice grey
below the noise): TestCLIOffice{Analyze,DegenerateCurves,NeutralSurface}.png
and TestCLIBluntFin{Analyze,DegenerateCurves,NeutralSurface}.png. Needs an X
server (xvfb-run). On a mismatch the new image is left in TENSORSCOPE_TEMP
as <baseline>-failed.png."""
import os
import subprocess
import sys

from ts_baseline import compare

CLI = os.environ["TENSORSCOPE_CLI"]
TEMP = os.environ["TENSORSCOPE_TEMP"]
DATA = os.path.join(os.environ.get("TENSORSCOPE_DATA", ""), "fields")

CASES = {
    "Office": ["--input", os.path.join(DATA, "office.binary.vtk")],
    "BluntFin": ["--input", os.path.join(DATA, "bluntfinxyz.bin"), "--plot3d-q",
                 os.path.join(DATA, "bluntfinq.bin")],
}
if not all(os.path.exists(a) for args in CASES.values() for a in args if not a.startswith("--")):
    print("skip: the shared fields are absent")
    sys.exit(125)

failed = []
for name, args in CASES.items():
    out_dir = os.path.join(TEMP, "cli-picture-" + name.lower())
    p = subprocess.run([CLI, *args, "--size", "800x600", "--out", out_dir, "--quiet", "--no-glyphs"],
                       capture_output=True, text=True, timeout=900)
    if p.returncode != 0:
        sys.exit("tensorscope failed on %s: %s" % (name, p.stderr))
    for picture, suffix in (("analysis.png", "Analyze"), ("degenerate-curves.png", "DegenerateCurves"),
                            ("neutral-surface.png", "NeutralSurface")):
        compare(os.path.join(out_dir, picture), "TestCLI%s%s.png" % (name, suffix), failed)
if failed:
    sys.exit("\n".join(failed))
