"""Writing pipeline outputs to files, whole or not at all."""

import os

from .plugin import MRNavError


def write_image(source, path):
    """An image with its orientation: MetaImage (.mha) or NIfTI (.nii, .nii.gz)."""
    from paraview import servermanager

    writer = servermanager.writers.MRNavImageWriter(Input=source, FileName=path)
    writer.UpdatePipeline()
    if not os.path.isfile(path):
        raise MRNavError("could not write %s" % path)
    return path


def write_polydata(source, path):
    """A .vtp with inline base64 binary arrays: opens in any ParaView, including
    those whose expat cannot parse raw appended data."""
    from paraview import simple

    partial = os.path.join(os.path.dirname(path) or ".", ".partial-" + os.path.basename(path))
    simple.SaveData(partial, proxy=source, DataMode="Binary")
    if not os.path.isfile(partial):
        raise MRNavError("could not write %s" % path)
    os.replace(partial, path)
    return path
