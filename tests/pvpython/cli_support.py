"""What the command-line tests share: the ./mrnav launcher run as a user
runs it, a clean scratch folder per test, and failures collected and
reported at the end (a skipped part makes the test a skip, status 77)."""

import os
import shutil
import subprocess
import sys

from mrnav.plugin import child_environment

ROOT = os.environ.get("MRNAV_ROOT", os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))))
SHARED_DATA = os.environ.get("MRNAV_SHARED_DATA_DIR", os.path.join(ROOT, "..", "shared", "data"))


def scratch(name):
    """An empty folder of this name under the tests' temporary folder."""
    folder = os.path.join(os.environ.get("MRNAV_TEST_TMP", "/tmp"), name)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    return folder


def run_mrnav(*arguments, timeout=900):
    """./mrnav ARGUMENTS in a child process, without this pvbatch's preload
    (the launcher's X server must not get it) or MPI singleton variables."""
    return subprocess.run([os.path.join(ROOT, "mrnav")] + list(arguments), capture_output=True,
                          text=True, timeout=timeout, env=child_environment(for_launcher=True))


def centerline_polydata(points, cells, arrays):
    """Polylines as another tool would write them: `cells` lists point ids,
    `arrays` maps a point-array name to (VTK array class, values)."""
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

    data = vtkPolyData()
    vtk_points = vtkPoints()
    for p in points:
        vtk_points.InsertNextPoint(p)
    data.SetPoints(vtk_points)
    lines = vtkCellArray()
    for cell in cells:
        lines.InsertNextCell(len(cell))
        for n in cell:
            lines.InsertCellPoint(n)
    data.SetLines(lines)
    for name, (kind, values) in arrays.items():
        array = kind()
        array.SetName(name)
        for v in values:
            array.InsertNextValue(v)
        data.GetPointData().AddArray(array)
    return data


class Failures:
    def __init__(self):
        self.messages, self.skipped = [], []

    def check(self, condition, message):
        if not condition:
            self.messages.append(message)
        return condition

    def add(self, message):
        self.messages.append(message)

    def finish(self, summary=None):
        """Exits: 1 with each failure on stderr, else 77 when a part was
        skipped, else 0 (printing `summary`)."""
        for message in self.messages:
            print("FAIL:", message, file=sys.__stderr__)
        if self.messages:
            sys.exit(1)
        if summary:
            print(summary, file=sys.__stdout__)
        if self.skipped:
            print("SKIPPED: %s" % "; ".join(self.skipped), file=sys.__stdout__)
            sys.exit(77)
        sys.exit(0)
