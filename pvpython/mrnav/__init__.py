"""MRNav pvpython package: pipeline helpers, workflows and the command line.

Import it from pvpython or pvbatch (the ./mrnav launcher sets PYTHONPATH and
the plugin path); ``load_plugin()`` makes the MRNav proxies available in
paraview.simple.
"""

__version__ = "0.1.0"

from .plugin import load_plugin  # noqa: E402,F401
