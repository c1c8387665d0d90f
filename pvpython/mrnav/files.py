"""Reading input files, whole or refused, and writing pipeline outputs to
files, whole or not at all."""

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


def last_error(proxy):
    """The LastErrorMessage of an MRNav reader, filter or writer proxy: why
    its last run failed, or '' after success."""
    proxy.UpdatePropertyInformation()
    return proxy.GetProperty("LastErrorMessage").GetData() or ""


_last_error = last_error


def read_whole(reader, path):
    """Updates an MRNav reader proxy: returns it once it has read `path`, or
    raises MRNavError with the reader's own message (which names the file
    and the problem: a file cut short, a corrupt header, a missing slice)
    unchanged. A refused file gives no data, so nothing downstream runs on
    a partly read volume."""
    from .plugin import quiet_vtk_errors

    quiet_vtk_errors()
    reader.UpdatePipeline()
    message = last_error(reader)
    if message:
        raise MRNavError(message)
    if reader.GetDataInformation().GetNumberOfPoints() == 0:
        raise MRNavError("'%s' could not be read: no data" % path)
    return reader


def write_waveform(waveform, path, override=False):
    """The coil waveform of an MRNavGradientWaveform as Pulseq (.seq) or CSV,
    behind the writer's safety interlock, which judges with the waveform
    filter's own limits and verdict. Returns None when written, or the
    interlock's refusal (nothing is written then); other failures raise."""
    from paraview import servermanager

    writer = servermanager.writers.MRNavGradientWaveformWriter(
        Input=waveform, FileName=path, OverrideSafetyInterlock=1 if override else 0)
    writer.UpdatePipeline()
    message = _last_error(writer)
    if writer.GetProperty("RefusedBySafetyInterlock").GetData():
        return message
    if message or not os.path.isfile(path):
        raise MRNavError("could not write %s: %s" % (path, message or "unknown error"))
    return None


def write_report(waveform, path, inputs=None, timing_ms=None):
    """report.json (CLI.md) from MRNavGradientWaveform output 0; `inputs`
    adds what the pipeline cannot know (files, seeds). Returns the report."""
    import json

    from paraview import servermanager

    writer = servermanager.writers.MRNavReportWriter(
        Input=waveform, FileName=path, InputsJson=json.dumps(inputs or {}),
        TimingJson=json.dumps(timing_ms or {}))
    writer.UpdatePipeline()
    message = _last_error(writer)
    if message or not os.path.isfile(path):
        raise MRNavError("could not write %s: %s" % (path, message or "unknown error"))
    with open(path) as f:
        return json.load(f)
