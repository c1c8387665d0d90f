"""Loading the MRNav plugin into paraview.simple."""

import os


class MRNavError(RuntimeError):
    """A problem with the user's input or environment, reported in one line."""


def plugin_path():
    """The built MRNav.so: $MRNAV_PLUGIN (set by ./mrnav), else the build tree."""
    path = os.environ.get("MRNAV_PLUGIN")
    if not path:
        root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
        path = os.path.join(root, "build", "lib", "paraview-plugins", "MRNav", "MRNav.so")
    return path


def load_plugin(ns=None, quiet=True):
    """Makes the MRNav proxies available in paraview.simple (and in ``ns``).

    PV_PLUGIN_PATH may already have loaded the plugin; loading twice fails in
    ParaView 5.11, so it is loaded only when its proxies are missing. With
    `quiet` VTK's own output goes (quiet_vtk_errors); without, Python's
    standard streams still reach the terminal (the command line's parser,
    which reads its defaults from the proxies, prints help and usage errors).
    """
    from paraview import simple

    if not hasattr(simple, "MRNavVesselPhantom"):
        path = plugin_path()
        if not os.path.isfile(path):
            raise MRNavError("the MRNav plugin is not built (%s is missing): run 'make build'" % path)
        simple.LoadPlugin(path, remote=False, ns=vars(simple))
    if ns is not None:
        for name in dir(simple):
            if name.startswith("MRNav"):
                ns[name] = getattr(simple, name)
    # Every command that runs a filter says its failure once, in one line:
    # never VTK's executive dump (the session exists now, see below).
    if quiet:
        quiet_vtk_errors()
    return simple


def quiet_vtk_errors():
    """VTK's own error output (with pipeline dumps) is off: the command line
    reports each problem once, in one line. Called after the session exists,
    which turns the display back on."""
    from vtkmodules.vtkCommonCore import vtkLogger, vtkObject, vtkOutputWindow

    vtkObject.GlobalWarningDisplayOff()
    vtkOutputWindow.GetInstance().SetDisplayModeToNever()
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)


def progress(text):
    """A progress line on the real standard error, so that standard output
    keeps the results (the verdict, the files written) for scripts."""
    import sys

    print(text, file=sys.__stderr__, flush=True)


class StageProgress:
    """Relays a filter's progress (vtkAlgorithm::UpdateProgress and its
    progress text) to standard error as '<prefix>: <stage> NN %', a line when
    the stage changes or at most once a second, for work that takes longer
    than a glance. Use as a context manager around the update."""

    def __init__(self, proxy, prefix, every_s=1.0):
        self._algorithm = proxy.GetClientSideObject()
        self._prefix, self._every = prefix, every_s
        self._stage, self._last, self._tag = None, 0.0, None

    def _report(self, algorithm, _event):
        import time

        stage = algorithm.GetProgressText() or "working"
        now = time.time()
        if stage != self._stage or now - self._last >= self._every:
            self._stage, self._last = stage, now
            progress("%s: %s %3.0f %%" % (self._prefix, stage, 100.0 * algorithm.GetProgress()))

    def __enter__(self):
        self._tag = self._algorithm.AddObserver("ProgressEvent", self._report)
        return self

    def __exit__(self, *_):
        self._algorithm.RemoveObserver(self._tag)
        return False


def say(text):
    """A progress line on the real standard output: pvbatch routes Python's
    sys.stdout through VTK's output window, which quiet_vtk_errors silences."""
    import sys

    print(text, file=sys.__stdout__, flush=True)


def child_environment(for_launcher):
    """This process's environment for a child process, without this pvbatch's
    own MPI singleton variables: a child mpirun or pvbatch would take them for
    its own. For the ./mrnav launcher (`for_launcher`) the expat preload goes
    too. The launcher adds it again for ParaView, and its X server must not
    get it."""
    import os

    env = {key: value for key, value in os.environ.items()
           if not key.startswith(("OMPI_", "PMIX_", "OPAL_", "PRTE_"))
           or key.startswith("OMPI_ALLOW_RUN_AS_ROOT")}
    if for_launcher:
        env.pop("LD_PRELOAD", None)
    return env
