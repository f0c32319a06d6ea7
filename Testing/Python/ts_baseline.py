"""Regression-image comparison shared by the Python rendering tests.

Baselines are in TENSORSCOPE_BASELINE (Testing/Data/Baseline); a picture
that differs is copied to TENSORSCOPE_TEMP as <name>-failed.png.
"""
import os
import shutil

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkImagingCore import vtkImageDifference

THRESHOLD = 10.0  # vtkTesting's default for thresholded image differences


def read_png(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def difference(a, b):
    """vtkImageDifference's thresholded error between the PNG files a and b."""
    diff = vtkImageDifference()
    diff.SetInputData(read_png(a))
    diff.SetImageData(read_png(b))
    diff.Update()
    return diff.GetThresholdedError()


def compare(image, baseline_name, failed, threshold=THRESHOLD):
    """Compares the PNG `image` with the baseline; appends to `failed` on a mismatch."""
    baseline = os.path.join(os.environ["TENSORSCOPE_BASELINE"], baseline_name)
    if not os.path.exists(baseline):
        failed.append("no baseline %s; candidate written to %s" % (baseline, image))
        return
    error = difference(image, baseline)
    print("%s: thresholded image difference %g" % (baseline_name, error))
    if error > threshold:
        kept = os.path.join(os.environ["TENSORSCOPE_TEMP"], baseline_name.replace(".png", "-failed.png"))
        shutil.copy(image, kept)
        failed.append("%s differs from its baseline by %g (> %g); see %s" % (image, error, threshold, kept))
