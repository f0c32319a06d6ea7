"""Regression images of the CLI's pictures of the Sullivan vortex against
Testing/Data/Baseline: the mode slice (TestCLIAnalyze.png) and the degenerate
curves as tubes with transition points (TestCLIDegenerateCurves.png) and the
semi-transparent neutral surface with the curves (TestCLINeutralSurface.png,
thesis Fig. 6.1c) and the traceless superquadric glyphs on the vertical slice
(TestCLIGlyphs.png, thesis Fig. 6.1b). Needs
an X server (run the suite under xvfb-run). On a mismatch the new image is
left in TENSORSCOPE_TEMP."""
import os
import shutil
import subprocess
import sys

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkImagingCore import vtkImageDifference

CLI = os.environ["TENSORSCOPE_CLI"]
TEMP = os.environ["TENSORSCOPE_TEMP"]
BASELINES = os.environ["TENSORSCOPE_BASELINE"]
THRESHOLD = 10.0  # vtkTesting's default for thresholded image differences

out_dir = os.path.join(TEMP, "cli-picture")
p = subprocess.run([CLI, "--dims", "48", "--size", "800x600", "--out", out_dir, "--quiet"],
                   capture_output=True, text=True, timeout=600)
if p.returncode != 0:
    sys.exit("tensorscope failed: " + p.stderr)


def read(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


failed = []
for picture, baseline_name in (("analysis.png", "TestCLIAnalyze.png"),
                               ("degenerate-curves.png", "TestCLIDegenerateCurves.png"),
                               ("neutral-surface.png", "TestCLINeutralSurface.png"),
                               ("glyphs.png", "TestCLIGlyphs.png")):
    image = os.path.join(out_dir, picture)
    baseline = os.path.join(BASELINES, baseline_name)
    if not os.path.exists(baseline):
        failed.append("no baseline %s; candidate written to %s" % (baseline, image))
        continue
    diff = vtkImageDifference()
    diff.SetInputData(read(image))
    diff.SetImageData(read(baseline))
    diff.Update()
    error = diff.GetThresholdedError()
    print("%s: thresholded image difference %g" % (picture, error))
    if error > THRESHOLD:
        kept = os.path.join(TEMP, baseline_name.replace(".png", "-failed.png"))
        shutil.copy(image, kept)
        failed.append("%s differs from its baseline by %g (> %g); see %s" % (picture, error, THRESHOLD, kept))
if failed:
    sys.exit("\n".join(failed))
