"""Checks of what a plan's pictures must show, by colour (the colours of
mrnav.scene and mrnav.charts), for the render tests: each returns a list of
failures (empty when the picture shows it)."""

import sys

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader


def pixels(path):
    """The picture as rows (top first) x columns x RGB ints (numpy)."""
    png = vtkPNGReader()
    png.SetFileName(path)
    png.Update()
    width, height, _ = png.GetOutput().GetDimensions()
    rgb = vtk_to_numpy(png.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
    return rgb.reshape(height, width, 3)[::-1]


def near(rgb, color, tolerance=40):
    """Where `rgb` is within `tolerance` levels of `color` (0-1 floats) on every channel."""
    target = [round(255 * c) for c in color]
    return ((abs(rgb[..., 0] - target[0]) <= tolerance) & (abs(rgb[..., 1] - target[1]) <= tolerance)
            & (abs(rgb[..., 2] - target[2]) <= tolerance))


def dashed_rows(rgb, dark=70):
    """The rows (grouped where adjacent) with a dashed dark line across the
    chart: dark on 20-85 % of the width, in more than 10 dashes."""
    found = []
    for y in range(rgb.shape[0]):
        row = (rgb[y, :, :3] < dark).all(axis=1)
        share = row.mean()
        dashes = int((row[1:] & ~row[:-1]).sum())
        if 0.2 < share < 0.85 and dashes > 10:
            if found and found[-1][-1] == y - 1:
                found[-1].append(y)
            else:
                found.append([y])
    return [sum(group) / len(group) for group in found]


def check_gradient_limits(path, name):
    """Two dashed +-G_max lines, symmetric about the chart's middle."""
    rgb = pixels(path)
    rows = dashed_rows(rgb)
    if len(rows) < 2:
        return ["%s: no +-G_max lines (dashed rows at %s)" % (name, rows)]
    top, bottom = rows[0], rows[-1]
    middle = 0.5 * (top + bottom)
    if not 0.3 * rgb.shape[0] < middle < 0.7 * rgb.shape[0]:
        return ["%s: the +-G_max lines (rows %.0f, %.0f) are not about the middle"
                % (name, top, bottom)]
    return []


def check_3d_annotations(path, name, lumen=True, exits=False):
    """The title, the legend (its pale box, upper right), the scale bar
    (dark, lower right), the source (green) and target (dark blue) marks,
    the translucent lumen, and the corridor exits (magenta) when expected."""
    from mrnav.scene import EXIT_COLOR, SOURCE_COLOR, TARGET_COLOR

    rgb = pixels(path)
    height, width, _ = rgb.shape
    failures = []
    title = rgb[: int(0.05 * height), int(0.05 * width): int(0.95 * width)]
    inked = ((title.max(axis=2) - title.min(axis=2) > 60) | (title.max(axis=2) < 90)).mean()
    if inked < 0.01:
        failures.append("%s: no title (%.2f %% of the title band inked)" % (name, 100 * inked))
    corner = rgb[int(0.05 * height): int(0.45 * height), int(0.6 * width):]
    box = ((corner >= 236) & (corner <= 250)).all(axis=2).mean()
    if box < 0.1:
        failures.append("%s: no legend box upper right (%.1f %%)" % (name, 100 * box))
    bar = rgb[int(0.9 * height):, int(0.75 * width):]
    dark_rows = ((bar < 70).all(axis=2).mean(axis=1) > 0.3).sum()
    if dark_rows < 1:
        failures.append("%s: no scale bar lower right" % name)
    for color, what in ((SOURCE_COLOR, "source"), (TARGET_COLOR, "target")):
        if near(rgb, color, 30).sum() < 20:
            failures.append("%s: no %s mark" % (name, what))
    if exits and near(rgb, EXIT_COLOR, 40).sum() < 20:
        failures.append("%s: the corridor exits are not marked" % name)
    if lumen:
        # The lumen's pink over the grey background or the white corridor:
        # redder than both green and blue, not the path's red.
        vessel = ((rgb[..., 0] > rgb[..., 2] + 6) & (rgb[..., 0] > rgb[..., 1] + 6)
                  & (rgb[..., 1] > 100) & (rgb[..., 0] < 250)).mean()
        if vessel < 0.01:
            failures.append("%s: the translucent lumen is missing (%.2f %%)" % (name, 100 * vessel))
    return failures


def check_curve_spans(path, name, color, share=0.85):
    """The curve of `color` spans at least `share` of the widest run of the
    chart's columns it could (the x axis is the curve's own range)."""
    rgb = pixels(path)
    columns = near(rgb, color, 50).any(axis=0).nonzero()[0]
    if len(columns) == 0:
        return ["%s: no curve" % name]
    if (columns[-1] - columns[0]) < share * 0.9 * rgb.shape[1]:
        return ["%s: the curve spans columns %d-%d of %d: the x axis is wider than the path"
                % (name, columns[0], columns[-1], rgb.shape[1])]
    return []


def check_shaded(path, name, color, opacity):
    """Some of the chart shaded in `color` at `opacity` over white."""
    shade = [1.0 - opacity * (1.0 - c) for c in color]
    if near(pixels(path), shade, 12).sum() < 200:
        return ["%s: no stretch shaded as clamped" % name]
    return []


def path_pixels(rgb):
    """Where the scene shows the path's red tube (PATH_COLOR, shaded): red
    pixels, without the legend's red sample (inside the legend's pale box,
    upper right) and the orientation axes' red L arrow (their viewport, the
    lower left quarter: picture_window.show_axes)."""
    from scipy import ndimage

    height, width, _ = rgb.shape
    red = (rgb[..., 0] > 120) & (rgb[..., 1] < 70) & (rgb[..., 2] < 70)
    red[int(0.75 * height):, : int(0.25 * width)] = False
    top, right = height // 2, width // 2
    pale = ((rgb[:top, right:] >= 236) & (rgb[:top, right:] <= 250)).all(axis=2)
    labels, count = ndimage.label(pale)
    if count:
        sizes = ndimage.sum(pale, labels, range(1, count + 1))
        rows, columns = ndimage.find_objects(labels)[int(sizes.argmax())]
        red[rows.start: rows.stop, right + columns.start: right + columns.stop] = False
    return red


def check_path_in_lumen(path, name, background_share=0.1, least=100, shift=60):
    """The red path is drawn inside the translucent lumen: the band of pixels
    around the path's tube (2 to 3 pixels off it) is the lumen's tint, not
    the white background. The same band moved `shift` pixels sideways, as a
    path drawn beside the vessel would be, must be mostly background, so
    that the picture can tell the two apart."""
    import numpy
    from scipy import ndimage

    rgb = pixels(path)
    tube = path_pixels(rgb)
    if tube.sum() < least:
        return ["%s: the red path is missing (%d pixels)" % (name, tube.sum())]
    background = (rgb > 245).all(axis=2)

    def background_next_to(mask):
        band = ndimage.binary_dilation(mask, iterations=3) & ~ndimage.binary_dilation(mask,
                                                                                     iterations=1)
        return background[band].mean()

    share = background_next_to(tube)
    beside = background_next_to(numpy.roll(tube, shift, axis=1))
    print("%s: %d path pixels, %.1f %% of the band around them is background (%.0f %% %d pixels "
          "beside)" % (name, tube.sum(), 100 * share, 100 * beside, shift), file=sys.__stdout__)
    failures = []
    if share > background_share:
        failures.append("%s: %.0f %% of the pixels next to the red path are the background, not "
                        "the lumen (at most %.0f %%)" % (name, 100 * share, 100 * background_share))
    if beside < 0.5:
        failures.append("%s: %d pixels beside the path the band is only %.0f %% background: the "
                        "picture cannot tell a path in the lumen from one beside it"
                        % (name, shift, 100 * beside))
    return failures


def check_points_in_lumen(image, polydata, isovalue, name):
    """Every point of `polydata` (a centerline, patient mm) lies inside the
    lumen that the scene's surface bounds: the image there (trilinear, in
    the image's own index space through its direction matrix) is at least
    the surface's isovalue. `image` is a vtkImageData."""
    import numpy

    dims = image.GetDimensions()
    values = vtk_to_numpy(image.GetPointData().GetScalars()).astype(float)
    values = values.reshape(dims[2], dims[1], dims[0])
    below, outside, lowest = 0, 0, float("inf")
    for n in range(polydata.GetNumberOfPoints()):
        index = [0.0, 0.0, 0.0]
        image.TransformPhysicalPointToContinuousIndex(polydata.GetPoint(n), index)
        extent = image.GetExtent()
        i, j, k = (index[a] - extent[2 * a] for a in range(3))
        if not all(0 <= c <= d - 1 for c, d in zip((i, j, k), dims)):
            outside += 1
            continue
        i0, j0, k0 = (min(int(c), d - 2) for c, d in zip((i, j, k), dims))
        fi, fj, fk = i - i0, j - j0, k - k0
        cube = values[k0: k0 + 2, j0: j0 + 2, i0: i0 + 2]
        weights = numpy.einsum("k,j,i->kji", [1 - fk, fk], [1 - fj, fj], [1 - fi, fi])
        value = float((cube * weights).sum())
        lowest = min(lowest, value)
        below += value < isovalue
    count = polydata.GetNumberOfPoints()
    print("%s: %d points, lowest image value on the path %.1f, lumen isovalue %.1f"
          % (name, count, lowest, isovalue), file=sys.__stdout__)
    failures = []
    if count == 0:
        failures.append("%s: the path has no points" % name)
    if outside:
        failures.append("%s: %d of %d path points lie outside the image" % (name, outside, count))
    if below:
        failures.append("%s: %d of %d path points lie outside the lumen (image below the "
                        "surface's isovalue %.1f; lowest %.1f)" % (name, below, count, isovalue,
                                                                   lowest))
    return failures
