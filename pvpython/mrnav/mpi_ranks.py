"""What the commands that run on MPI ranks share (``sweep --np N``, ``plan
--np N``): the mpirun command line, the global controller, and one
collective that brings every rank's {index: row} to rank 0."""

import json
import os
import shutil
import subprocess

from .pipeline import check_centerline
from .plugin import MRNavError


def mpirun_command(ranks):
    """[mpirun, -np, N, ...] ready for the pvbatch command line."""
    mpirun = shutil.which("mpirun") or shutil.which("mpiexec")
    if mpirun is None:
        raise MRNavError("--np %d needs mpirun (apt-get install openmpi-bin)" % ranks)
    launcher = [mpirun, "-np", str(ranks)]
    version = subprocess.run([mpirun, "--version"], capture_output=True, text=True).stdout
    if "Open MPI" in version or "OpenRTE" in version:
        # More ranks than cores is allowed (a laptop, a CI machine).
        launcher.append("--oversubscribe")
    return launcher


def global_controller():
    from vtkmodules.vtkParallelCore import vtkMultiProcessController

    return vtkMultiProcessController.GetGlobalController()


def rank_and_size(controller):
    if controller is None:
        return 0, 1
    return controller.GetLocalProcessId(), controller.GetNumberOfProcesses()


def gather_rows(controller, rows):
    """All ranks' {index: row} on rank 0 (empty elsewhere), as JSON text
    through one GatherV of bytes. Every rank must call it, whatever befell
    its own work, or the others wait for ever."""
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
    import numpy

    text = json.dumps({str(index): row for index, row in rows.items()}).encode()
    send = numpy_to_vtk(numpy.frombuffer(text, dtype=numpy.uint8), deep=1,
                        array_type=vtkUnsignedCharArray().GetDataType())
    receive = vtkUnsignedCharArray()
    controller.GatherV(send, receive, 0)
    if controller.GetLocalProcessId() != 0:
        return {}
    # Each rank's object, one after another: '{...}{...}'.
    gathered, decoder, data, at = {}, json.JSONDecoder(), vtk_to_numpy(receive).tobytes().decode(), 0
    while at < len(data):
        part, at = decoder.raw_decode(data, at)
        gathered.update({int(index): row for index, row in part.items()})
    return gathered


def read_whole_centerline(path):
    """This process's own copy of the whole path. Under MPI a ParaView reader
    gives each rank only its piece of the file, and every member needs the
    whole path."""
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    polydata = reader.GetOutput()
    check_centerline(polydata, path)
    return polydata


def threads_per_rank():
    """This rank's share of its machine's cores: the ranks mpirun put on one
    machine share it (Open MPI and MPICH say how many they are)."""
    local = os.environ.get("OMPI_COMM_WORLD_LOCAL_SIZE") or os.environ.get("MPI_LOCALNRANKS")
    return max(1, (os.cpu_count() or 1) // max(1, int(local or 1)))
