#!/usr/bin/env python3
"""Fail when a core source includes a header from a layer it does not build on.

Usage: check-core-layers.py --root=Filters/Core --layer=NAME:LINK,LINK ...

Each --layer names a folder under the root and the layers its CMake target
links (Filters/Core/CMakeLists.txt passes them, so the check and the build
read one declaration). A source may include headers of its own layer and of
the layers it links, directly or through them; any other core header is an
include that runs up the stack or sideways, and the core never includes VTK.
Every problem is one line, file:line: what and why; the exit status is 1.
"""

import argparse
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^">]+)[">]')


def parse_layers(arguments):
    layers = {}
    for argument in arguments:
        name, _, links = argument.partition(":")
        layers[name] = [link for link in links.split(",") if link]
    for name, links in layers.items():
        for link in links:
            if link not in layers:
                raise SystemExit("check-core-layers: layer %s links unknown layer %s" % (name, link))
    return layers


def reachable(layers, name):
    seen, todo = {name}, [name]
    while todo:
        for link in layers[todo.pop()]:
            if link not in seen:
                seen.add(link)
                todo.append(link)
    return seen


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", required=True)
    parser.add_argument("--layer", action="append", default=[], required=True)
    args = parser.parse_args()
    layers = parse_layers(args.layer)

    problems = []
    owner = {}  # header name -> layer
    for name in layers:
        folder = os.path.join(args.root, name)
        if not os.path.isdir(folder):
            problems.append("%s: layer folder missing" % folder)
            continue
        for entry in sorted(os.listdir(folder)):
            if entry.endswith(".h"):
                if entry in owner:
                    problems.append("%s/%s: header name also in layer %s" % (name, entry, owner[entry]))
                owner[entry] = name
    for entry in sorted(os.listdir(args.root)):
        if entry.endswith((".h", ".cpp")):
            problems.append("%s: a source at the core's root belongs in a layer"
                            % os.path.join(args.root, entry))
        elif os.path.isdir(os.path.join(args.root, entry)) and entry not in layers:
            problems.append("%s: a folder that is no declared layer" % os.path.join(args.root, entry))

    for name in layers:
        allowed = reachable(layers, name)
        folder = os.path.join(args.root, name)
        if not os.path.isdir(folder):
            continue
        for entry in sorted(os.listdir(folder)):
            if not entry.endswith((".h", ".cpp")):
                continue
            path = os.path.join(folder, entry)
            with open(path, encoding="utf-8") as stream:
                for number, line in enumerate(stream, 1):
                    match = INCLUDE.match(line)
                    if not match:
                        continue
                    header = match.group(2)
                    if header.startswith("vtk") or header.startswith("pq"):
                        problems.append("%s:%d: includes %s: the core never uses VTK or ParaView"
                                        % (path, number, header))
                        continue
                    if match.group(1) != '"':
                        continue
                    layer = owner.get(os.path.basename(header))
                    if layer is None:
                        problems.append("%s:%d: includes %s, which no core layer has"
                                        % (path, number, header))
                    elif layer not in allowed:
                        problems.append("%s:%d: includes %s of layer '%s', which layer '%s' does not "
                                        "link (it links: %s)"
                                        % (path, number, header, layer, name,
                                           ", ".join(sorted(allowed - {name})) or "nothing"))
    for problem in problems:
        print("check-core-layers: " + problem, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
