"""Offscreen pictures against the baselines kept in this folder.

A picture matches when vtkImageDifference, allowing a one-pixel shift (as
VTK's own regression tests do) and ignoring per-pixel colour differences up
to THRESHOLD (anti-aliasing, noise of +-10 levels everywhere gives 0), finds
a thresholded error of at most MAX_ERROR.

Measured (1600 x 900 states, Mesa llvmpipe under Xvfb), error of the phantom
state / the aorta state against its baseline:
- the same picture again: 0 / 0; llvmpipe limited to 128-bit vectors (a CPU
  without AVX, LP_NATIVE_VECTOR_WIDTH=128) or to one thread: 0 / 0; the
  phantom state composited by 2 MPI ranks (IceT): 0.6;
- the path drawn as lines instead of tubes (RenderLinesAsTubes off): 79 / 40;
- the corridor hidden: 297 / 135; the path blue instead of red: 536 / 375;
- the camera turned by 2 degrees: 721 / 516; zoomed by 5 %: 4311 / 2560;
- one of the four charts blank: 5146 / 4763;
- not caught: the path tube 2 instead of 5 pixels wide: 3.2 / 7.0.
Mesa's softpipe instead of llvmpipe, a different rasteriser altogether,
gives 2465 / 2415: baselines are per rasteriser (make baselines).
MAX_ERROR = 10 is 4 times below the smallest regression caught (lines
instead of tubes on the aorta) and 16 times above the largest difference
between renders that should match (the 2-rank composite).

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
MAX_ERROR = 10.0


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
