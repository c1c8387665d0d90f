"""The large-volume centerline timings of ``mrnav bench``, each in a process
of its own (run by the bench through ``./mrnav exec``), so that what an
earlier scenario left allocated does not hide this one's peak memory:

    bench_large.py phantom OUT.mha [NX,NY,NZ]  the S-curve angiogram, 512 x
                                           512 x 400 voxels unless told, and
                                           its seeds (OUT.mha.seeds)
    bench_large.py measure IMAGE.mha       read it, run the centerline, print
                                           one JSON line of numbers
    bench_large.py upsampled AORTA.mha     the aorta up-sampled 2x per axis
                                           (8x the voxels), then as measure
    bench_large.py network IMAGE.mha       as measure, the centerline traced
                                           from the source to every end of
                                           the lumen (the network's, Find
                                           Ends) instead of to the target

Peak memory is the process's high-water mark (VmHWM) from just after the
image is there: the kernel's mark is reset then (/proc/self/clear_refs), so
what reading or making the image cost is not counted, and only what the
centerline needs above the image is."""

import json
import sys
import time

LARGE_DIMENSIONS = [512, 512, 400]
# The aorta's seeds (bench.AORTA_SOURCE/TARGET), repeated to keep this
# script free of the bench's imports.
AORTA_SEEDS = ([-217.97, -279.5, 24.0], [-268.1, -46.6, 42.0])


def _status_mb(field):
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith(field + ":"):
                return int(line.split()[1]) / 1024.0
    return None


def _reset_peak():
    """Whether the high-water mark could be reset to the current RSS. The
    C heap first gives back what it keeps free, which the centerline would
    otherwise reuse without the RSS showing it."""
    import ctypes

    try:
        ctypes.CDLL("libc.so.6").malloc_trim(0)
    except OSError:
        pass
    try:
        with open("/proc/self/clear_refs", "w") as refs:
            refs.write("5")
        return True
    except OSError:
        return False


def _write_phantom(path, dimensions):
    from paraview import servermanager

    from mrnav.files import write_image
    from mrnav.plugin import load_plugin

    simple = load_plugin()
    phantom = simple.MRNavVesselPhantom(Shape=2, Dimensions=dimensions)
    phantom.UpdatePipeline()
    write_image(phantom, path)
    truth = servermanager.Fetch(phantom, idx=1)
    ends = [list(truth.GetPoint(0)), list(truth.GetPoint(truth.GetNumberOfPoints() - 1))]
    with open(path + ".seeds", "w") as seeds:
        json.dump(ends, seeds)


def _upsampled(image_proxy):
    """The image up-sampled 2x per axis by trilinear interpolation, in the
    same patient space (vtkImageResample keeps origin and spacing, not the
    direction matrix, which is set again)."""
    from paraview import simple
    from vtkmodules.vtkImagingCore import vtkImageResample

    image = image_proxy.GetClientSideObject().GetOutputDataObject(0)
    resample = vtkImageResample()
    resample.SetInputData(image)
    resample.SetInterpolationModeToLinear()
    for axis in range(3):
        resample.SetAxisMagnificationFactor(axis, 2.0)
    resample.Update()
    finer = resample.GetOutput()
    finer.SetDirectionMatrix(image.GetDirectionMatrix())
    del image, resample
    producer = simple.PVTrivialProducer()
    producer.GetClientSideObject().SetOutput(finer)
    producer.UpdatePipeline()
    return producer, finer.GetNumberOfPoints(), finer.GetPointData().GetScalars()


def _measure(image_proxy, voxels, scalars, source, target, seconds_started, find_ends=False):
    from paraview import servermanager

    from mrnav.centerline import extract_centerline

    image_mb = scalars.GetNumberOfTuples() * scalars.GetNumberOfComponents() * \
        scalars.GetDataTypeSize() / 2.0 ** 20
    del scalars
    reset = _reset_peak()
    baseline = _status_mb("VmRSS")
    started = time.time()
    centerline = extract_centerline(image_proxy, source, [] if find_ends else [target],
                                    find_ends=find_ends)
    field = servermanager.Fetch(centerline).GetFieldData()
    wall = time.time() - started
    peak = _status_mb("VmHWM") if reset else None
    numbers = {
        "voxels": voxels,
        "image_mb": image_mb,
        "filter_s": field.GetArray("TimeTotalMs").GetValue(0) / 1e3,
        "wall_s": wall,
        "region_fraction": field.GetArray("RegionVoxelFraction").GetValue(0),
        "peak_above_image_mb": None if peak is None else peak - baseline,
        "image_read_s": seconds_started,
    }
    if find_ends:
        numbers["ends"] = int(field.GetArray("FoundEnds").GetValue(0))
    print(json.dumps(numbers), file=sys.__stdout__, flush=True)


def main(argv):
    if len(argv) < 2 or argv[0] not in ("phantom", "measure", "upsampled", "network") or \
            len(argv) > (3 if argv[0] == "phantom" else 2):
        print("usage: bench_large.py phantom|measure|upsampled|network IMAGE [NX,NY,NZ]",
              file=sys.stderr)
        return 2
    mode, path = argv[:2]
    if mode == "phantom":
        _write_phantom(path, [int(n) for n in argv[2].split(",")] if len(argv) > 2
                       else LARGE_DIMENSIONS)
        return 0
    from mrnav.centerline import open_image
    from mrnav.plugin import load_plugin

    load_plugin()
    started = time.time()
    image = open_image(path)
    image.UpdatePipeline()
    if mode == "upsampled":
        image, voxels, scalars = _upsampled(image)
        source, target = AORTA_SEEDS
    else:
        data = image.GetClientSideObject().GetOutputDataObject(0)
        voxels, scalars = data.GetNumberOfPoints(), data.GetPointData().GetScalars()
        del data
        with open(path + ".seeds") as seeds:
            source, target = json.load(seeds)
    _measure(image, voxels, scalars, source, target, time.time() - started,
             find_ends=mode == "network")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
