"""``mrnav centerline``: the vessel centerline between an injection site and
targets, from an image (MetaImage, NIfTI, VTK image, DICOM folder) or a closed
lumen surface (.vtp, .stl, .vtk)."""

import os
import time

from .files import read_whole, write_polydata
from .plugin import MRNavError, StageProgress, load_plugin, progress, quiet_vtk_errors, say

IMAGE_SUFFIXES = (".mha", ".mhd", ".nii", ".nii.gz", ".vti", ".vtk", ".dcm")
SURFACE_SUFFIXES = (".vtp", ".stl", ".vtk")


def parse_point(text, what):
    """'X,Y,Z' in mm to three floats, or a clear error."""
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        values = []
    if len(values) != 3 or any(v != v for v in values):
        raise MRNavError("%s must be X,Y,Z in mm (got '%s')" % (what, text))
    return values


def open_image(path):
    """The MRNav image reader on `path`, read and checked: a corrupt or
    truncated file raises MRNavError with the reader's message."""
    simple = load_plugin()
    # The reader checks the file as soon as its proxy exists; its errors are
    # reported once, below, in one line.
    quiet_vtk_errors()
    if not os.path.exists(path):
        raise MRNavError("image '%s' does not exist" % path)
    if os.path.isdir(path):
        return read_whole(simple.MRNavDICOMSeriesReader(FileName=path), path)
    lower = path.lower()
    if lower.endswith((".mha", ".mhd", ".nii", ".nii.gz", ".vti", ".vtk", ".dcm")):
        return read_whole(simple.MRNavImageReader(FileName=path), path)
    raise MRNavError("image '%s': unknown format (expected .mha, .mhd, .nii, .nii.gz, .vti, "
                     ".vtk, a DICOM file or a DICOM folder)" % path)


def open_surface(path):
    simple = load_plugin()
    if not os.path.isfile(path):
        raise MRNavError("surface '%s' does not exist" % path)
    lower = path.lower()
    if lower.endswith(".vtp"):
        return simple.XMLPolyDataReader(FileName=[path])
    if lower.endswith(".stl"):
        return simple.STLReader(FileNames=[path])
    if lower.endswith(".vtk"):
        return simple.LegacyVTKReader(FileNames=[path])
    raise MRNavError("surface '%s': unknown format (expected .vtp, .stl or .vtk)" % path)


def extract_centerline(source_proxy, source, targets, spacing=0.5, ras=False, unit_scale=1.0,
                       voxel_size=None, restrict_to_vessel=True, find_ends=False):
    """Runs MRNavVesselCenterline; returns the proxy, or raises MRNavError
    with the filter's own message. With `find_ends` the paths go to every
    end of the source's lumen (`targets` unused)."""
    simple = load_plugin()
    options = dict(Input=source_proxy, SourcePoint=source,
                   TargetPoint=targets[0] if targets else source,
                   ResampleSpacing=spacing, UseRAS=int(ras), UnitScale=unit_scale,
                   RestrictToVessel=int(restrict_to_vessel), FindEnds=int(find_ends))
    if len(targets) > 1 and not find_ends:
        options["AdditionalTargetPoints"] = [c for t in targets[1:] for c in t]
    if voxel_size:
        options["VoxelSize"] = voxel_size
    centerline = simple.MRNavVesselCenterline(**options)
    quiet_vtk_errors()
    with StageProgress(centerline, "mrnav centerline"):
        centerline.UpdatePipeline()
    centerline.UpdatePropertyInformation()
    message = centerline.GetProperty("LastErrorMessage").GetData()
    if message or centerline.GetDataInformation().GetNumberOfPoints() == 0:
        raise MRNavError(message or "no centerline was found")
    return centerline


def run_centerline(args):
    if bool(args.image) == bool(args.surface):
        raise MRNavError("give exactly one of --image and --surface")
    if not args.target:
        raise MRNavError("give at least one --target X,Y,Z")
    if not args.out.lower().endswith(".vtp"):
        raise MRNavError("--out must name a .vtp file (got '%s')" % args.out)
    if args.spacing <= 0:
        raise MRNavError("--spacing must be positive (got %g)" % args.spacing)
    # The filter's seeds are patient LPS (its point handles' frame); --ras
    # gives them, and gets the output, in RAS.
    def seed(text, what):
        x, y, z = parse_point(text, what)
        return [-x, -y, z] if args.ras else [x, y, z]

    source = seed(args.source, "--source")
    targets = [seed(t, "--target") for t in args.target]
    started = time.time()
    if args.image:
        if args.voxel_size:
            raise MRNavError("--voxel-size is for --surface input: an image has its own voxels")
        data = open_image(args.image)
    else:
        if args.unit_scale <= 0:
            raise MRNavError("--unit-scale must be positive (got %g)" % args.unit_scale)
        if not args.voxel_size >= 0:
            raise MRNavError("--voxel-size must be positive, or 0 for automatic (got %g)"
                             % args.voxel_size)
        data = open_surface(args.surface)
    progress("mrnav centerline: extracting %d path(s) ..." % len(targets))
    centerline = extract_centerline(data, source, targets, spacing=args.spacing, ras=args.ras,
                                    unit_scale=args.unit_scale, voxel_size=args.voxel_size)
    out_dir = os.path.dirname(os.path.abspath(args.out))
    if not os.path.isdir(out_dir):
        raise MRNavError("output folder '%s' does not exist" % out_dir)
    if args.surface:
        from .plan import check_lumen_scale

        check_lumen_scale(_fetch_whole(centerline), "surface '%s'" % args.surface,
                          args.unit_scale)
    write_polydata(centerline, args.out)
    summarise(centerline, time.time() - started)
    say("mrnav centerline: wrote %s" % args.out)
    return centerline


def _fetch_whole(proxy):
    from paraview import servermanager

    return servermanager.Fetch(proxy)


def summarise(centerline, seconds):
    from paraview import servermanager

    data = servermanager.Fetch(centerline)
    field = data.GetFieldData()
    lengths = field.GetArray("Length")
    radius_min, radius_max = field.GetArray("MinimumRadius"), field.GetArray("MaximumRadius")
    # Length is measured through the points written, as the plan measures it.
    for n in range(lengths.GetNumberOfTuples()):
        say("mrnav centerline: path %d: %.1f mm, clearance (inscribed radius) %.2f..%.2f mm"
            % (n + 1, lengths.GetValue(n), radius_min.GetValue(n), radius_max.GetValue(n)))
    voxel = field.GetArray("VoxelSize")  # surfaces only
    # A surface's voxelisation has no intensity a user would know: its
    # threshold says nothing, its voxel size does.
    found = ("surface voxelised at %.3g mm" % voxel.GetValue(0)) if voxel else (
        "threshold %.4g" % field.GetArray("Threshold").GetValue(0))
    say("mrnav centerline: %s, %.2f s" % (found, seconds))
