"""Offscreen pictures against the baselines kept in this folder.

A picture matches when vtkImageDifference, allowing a one-pixel shift (as
VTK's own regression tests do) and ignoring per-pixel colour differences up
to THRESHOLD (anti-aliasing, noise of ±10 levels everywhere gives 0), finds
a thresholded error of at most MAX_ERROR. Measured on the phantom state
(1600 x 900): the path drawn blue instead of red gives 3150, blank charts
30000, another state 40000; the same picture 0; on the aorta state, the path
drawn as lines instead of a tube filter, 25. MAX_ERROR leaves room for another CPU's
software rasteriser while a wrong colour, camera or chart stays far above.

Regenerate the baselines after an intended change of the pictures with

    make baselines

(which runs the render and states tests with MRNAV_UPDATE_BASELINES=1), and
look at every changed PNG before committing it."""

import os
import shutil

from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader

HERE = os.path.dirname(os.path.abspath(__file__))
THRESHOLD = 24
MAX_ERROR = 100.0


def _read(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def compare_to_baseline(picture, name):
    """None when `picture` matches tests/baselines/`name`, else why not. With
    MRNAV_UPDATE_BASELINES=1 the picture becomes the baseline."""
    baseline = os.path.join(HERE, name)
    if os.environ.get("MRNAV_UPDATE_BASELINES") == "1":
        shutil.copyfile(picture, baseline)
        return None
    if not os.path.isfile(baseline):
        return "no baseline %s (run make baselines)" % baseline
    actual, expected = _read(picture), _read(baseline)
    if actual.GetDimensions() != expected.GetDimensions():
        return "%s is %s pixels, the baseline %s" % (
            os.path.basename(picture), actual.GetDimensions()[:2], expected.GetDimensions()[:2])
    difference = vtkImageDifference()
    difference.SetInputData(actual)
    difference.SetImageData(expected)
    difference.SetThreshold(THRESHOLD)
    difference.AllowShiftOn()
    difference.AveragingOff()
    difference.Update()
    error = difference.GetThresholdedError()
    if error > MAX_ERROR:
        return "%s differs from the baseline %s: thresholded error %.2f > %.2f" % (
            os.path.basename(picture), name, error, MAX_ERROR)
    return None
