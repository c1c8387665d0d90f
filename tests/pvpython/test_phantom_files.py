"""The phantom's MetaImage and NIfTI files read back with the same geometry:
through ParaView's stock MetaImage reader (voxels, spacing, origin; it drops
the orientation, as ParaView 5.11 does) and through the MRNav reader (the
full patient geometry, orientation included)."""

import math
import os
import sys

import mrnav
from mrnav.files import write_image
from paraview import servermanager

simple = mrnav.load_plugin()
tmp = os.environ.get("MRNAV_TEST_TMP", "/tmp")
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def close(a, b, tol):
    return all(abs(x - y) <= tol for x, y in zip(a, b))


angle = math.radians(30.0)
direction = [math.cos(angle), 0.0, math.sin(angle), 0.0, 1.0, 0.0,
             -math.sin(angle), 0.0, math.cos(angle)]
phantom = simple.MRNavVesselPhantom(Shape=3, Direction=direction, Origin=[5.0, -7.5, 12.25],
                                    Spacing=[0.6, 0.55, 1.5], Dimensions=[56, 48, 36])
phantom.UpdatePipeline()
truth = phantom.GetDataInformation().DataInformation
truth_image = servermanager.Fetch(phantom)

mha = write_image(phantom, os.path.join(tmp, "phantom-files.mha"))
nii = write_image(phantom, os.path.join(tmp, "phantom-files.nii.gz"))

stock = simple.MetaFileSeriesReader(FileNames=[mha])
stock.UpdatePipeline()
stock_image = servermanager.Fetch(stock)
check(stock_image.GetDimensions() == truth_image.GetDimensions(), "stock MetaImage: dimensions differ")
check(close(stock_image.GetSpacing(), truth_image.GetSpacing(), 1e-9), "stock MetaImage: spacing differs")
check(close(stock_image.GetOrigin(), truth_image.GetOrigin(), 1e-9), "stock MetaImage: origin (Offset) differs")
check(stock_image.GetPointData().GetScalars().GetRange() ==
      truth_image.GetPointData().GetScalars().GetRange(), "stock MetaImage: voxel values differ")

for path in (mha, nii):
    reader = simple.MRNavImageReader(FileName=path)
    reader.UpdatePipeline()
    image = servermanager.Fetch(reader)
    name = os.path.basename(path)
    check(image.GetDimensions() == truth_image.GetDimensions(), "%s: dimensions differ" % name)
    check(close(image.GetSpacing(), truth_image.GetSpacing(), 1e-5), "%s: spacing differs" % name)
    check(close(image.GetOrigin(), truth_image.GetOrigin(), 1e-4), "%s: origin differs" % name)
    matrix = [image.GetDirectionMatrix().GetElement(r, c) for r in range(3) for c in range(3)]
    check(close(matrix, direction, 1e-6), "%s: direction matrix differs: %s" % (name, matrix))
    check(close(reader.GetDataInformation().DataInformation.GetBounds(), truth.GetBounds(), 1e-3),
          "%s: patient bounds differ" % name)

for failure in failures:
    print("FAIL:", failure)
sys.exit(1 if failures else 0)
