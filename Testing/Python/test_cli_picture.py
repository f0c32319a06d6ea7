"""Regression image of the CLI's main picture (Sullivan vortex, mode slice)
against Testing/Data/Baseline/TestCLIAnalyze.png. Needs an X server (run the
suite under xvfb-run). On a mismatch the new image is left in TENSORSCOPE_TEMP."""
import os
import shutil
import subprocess
import sys

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkImagingCore import vtkImageDifference

CLI = os.environ["TENSORSCOPE_CLI"]
TEMP = os.environ["TENSORSCOPE_TEMP"]
BASELINE = os.path.join(os.environ["TENSORSCOPE_BASELINE"], "TestCLIAnalyze.png")
THRESHOLD = 10.0  # vtkTesting's default for thresholded image differences

out_dir = os.path.join(TEMP, "cli-picture")
p = subprocess.run([CLI, "--dims", "48", "--size", "800x600", "--out", out_dir, "--quiet"],
                   capture_output=True, text=True, timeout=600)
if p.returncode != 0:
    sys.exit("tensorscope failed: " + p.stderr)
image = os.path.join(out_dir, "analysis.png")


def read(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


if not os.path.exists(BASELINE):
    sys.exit("no baseline %s; candidate written to %s" % (BASELINE, image))
diff = vtkImageDifference()
diff.SetInputData(read(image))
diff.SetImageData(read(BASELINE))
diff.Update()
error = diff.GetThresholdedError()
print("thresholded image difference:", error)
if error > THRESHOLD:
    kept = os.path.join(TEMP, "TestCLIAnalyze-failed.png")
    shutil.copy(image, kept)
    sys.exit("image differs from baseline by %g (> %g); see %s" % (error, THRESHOLD, kept))
