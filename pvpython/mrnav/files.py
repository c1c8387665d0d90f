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


def _last_error(writer):
    writer.UpdatePropertyInformation()
    return writer.GetProperty("LastErrorMessage").GetData()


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
