"""The core's layering check fails on what it must refuse and passes the real tree.

Runs scripts/check-core-layers.py on small trees written here (an upward
include, a sideways include into an unlinked layer, a VTK include, a source
at the root, an include of no layer's header) and on Filters/Core with the
layers its CMakeLists.txt declares.
"""

import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CHECK = os.path.join(ROOT, "scripts", "check-core-layers.py")
LAYERS = ["--layer=base:", "--layer=geometry:base", "--layer=io:base",
          "--layer=physics:geometry,base"]


def run(root, layers=LAYERS):
    result = subprocess.run([sys.executable, CHECK, "--root=" + root] + layers,
                            capture_output=True, text=True)
    return result.returncode, result.stderr


def tree(files):
    root = tempfile.mkdtemp(prefix="mrnav-layers-")
    for layer in ("base", "geometry", "io", "physics"):
        os.makedirs(os.path.join(root, layer))
    for path, text in files.items():
        with open(os.path.join(root, path), "w") as stream:
            stream.write(text)
    return root


def expect(condition, message):
    if not condition:
        print("FAIL: " + message)
        sys.exit(1)


CLEAN = {
    "base/Units.h": "#pragma once\n#include <cmath>\n",
    "geometry/Path.h": '#pragma once\n#include "Units.h"\n#include <Eigen/Core>\n',
    "physics/Drag.h": '#pragma once\n#include "Path.h"\n#include "Units.h"\n',
    "physics/Drag.cpp": '#include "Drag.h"\n',
    "io/Table.h": '#pragma once\n#include "Units.h"\n',
}

status, said = run(tree(CLEAN))
expect(status == 0, "a clean tree was refused: " + said)

cases = {
    "upward": ({"base/Units.h": '#pragma once\n#include "Path.h"\n'},
               r"base/Units.h:2: includes Path.h of layer 'geometry', which layer 'base' does not link"),
    "sideways": ({"io/Table.cpp": '#include "Table.h"\n#include "Drag.h"\n'},
                 r"io/Table.cpp:2: includes Drag.h of layer 'physics', which layer 'io' does not link"),
    "vtk": ({"geometry/Path.cpp": '#include "Path.h"\n#include <vtkPolyData.h>\n'},
            r"geometry/Path.cpp:2: includes vtkPolyData.h: the core never uses VTK"),
    "root source": ({"Loose.cpp": "int x;\n"}, r"Loose.cpp: a source at the core's root"),
    "unknown header": ({"physics/Drag.cpp": '#include "Drag.h"\n#include "Gone.h"\n'},
                       r"physics/Drag.cpp:2: includes Gone.h, which no core layer has"),
}
for name, (change, pattern) in cases.items():
    files = dict(CLEAN)
    files.update(change)
    status, said = run(tree(files))
    expect(status == 1, "%s: exit %d, expected 1 (%s)" % (name, status, said))
    expect(re.search(pattern, said), "%s: %r not in %r" % (name, pattern, said))
    expect(len(said.strip().splitlines()) == 1, "%s: one line per problem: %r" % (name, said))

# The real tree with the layers Filters/Core/CMakeLists.txt declares.
cmake = open(os.path.join(ROOT, "Filters", "Core", "CMakeLists.txt")).read()
declared = re.findall(r"^mrnav_core_layer\((\w+)(?: LINKS ([\w ]+))?\)", cmake, re.M)
expect(len(declared) >= 8, "found %d layers in Filters/Core/CMakeLists.txt" % len(declared))
layers = ["--layer=%s:%s" % (name, ",".join(links.split())) for name, links in declared]
status, said = run(os.path.join(ROOT, "Filters", "Core"), layers)
expect(status == 0, "Filters/Core: " + said)
print("check-core-layers: %d refusals as expected, %d layers of Filters/Core pass"
      % (len(cases), len(declared)))

# The offline filters never own the wall clock: no sockets, no signal
# handlers, no navigator (Navigator/ and its MRNavNavigation proxy do).
for folder in ("Filters", "Readers", "Writers"):
    for entry in sorted(os.listdir(os.path.join(ROOT, folder))):
        if not entry.endswith((".cxx", ".h")):
            continue
        text = open(os.path.join(ROOT, folder, entry)).read()
        for word in ("sigaction", "std::signal", "socket(", "IgtlScannerLink", "RealtimeNavigator",
                     "ScannerSimulator", "NavigationSession"):
            expect(word not in text, "%s/%s uses %s: the filters do not fly" % (folder, entry, word))
print("no filter, reader or writer opens a socket or handles a signal")
