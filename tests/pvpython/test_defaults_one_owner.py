"""Each setting has one owner: the core's parameter structs.

The filters' constructors take their defaults from the core; this test
reads them back from freshly made VTK objects (through information-only
copies of the proxies' properties, so no XML default is pushed first) and
compares with

- every default_values of every proxy in the plugin's server-manager XML,
- every enumeration (EnumerationDomain): its proxy's enumeration table
  (GetEnumerationTable, from the core's NamedValues tables) has the same
  values with the same labels,
- every default of every ./mrnav command's options: an option that sets a
  property (mrnav.defaults.OPTION_PROPERTIES) has the constructor's value,
  choices that name an enumeration are its names; any other default belongs
  to its command alone and is listed in COMMAND_OWNED with the reason.
"""

import argparse
import glob
import math
import os
import sys
import xml.etree.ElementTree as ET

from paraview import servermanager
import mrnav
import mrnav.cli
from mrnav import defaults

simple = mrnav.load_plugin()
ROOT = os.environ["MRNAV_ROOT"]
XMLS = sorted(glob.glob(os.path.join(ROOT, "Filters", "*.xml")) +
              glob.glob(os.path.join(ROOT, "Readers", "*.xml")) +
              glob.glob(os.path.join(ROOT, "Writers", "*.xml")) +
              glob.glob(os.path.join(ROOT, "Navigator", "Live", "*.xml")))
PROBE_GROUP = "mrnav_default_probe"
SENTINEL = {"DoubleVectorProperty": "-1.2345e+300", "IntVectorProperty": "-987654321",
            "StringVectorProperty": "(not read)"}

# Options whose default is their command's own, with why.
COMMAND_OWNED = {
    ("demo", "--out"): "the demo's output folder",
    ("paper-figures", "--preset"): "the paper's figures are of the paper's model",
    ("bench", "--members"): "the size of the bench's sweep",
    ("bench", "--navigator-runs"): "the bench's number of navigations",
    ("bench", "--large-size"): "the bench's large synthetic volume",
    ("sweep", "--members"): "Monte Carlo members per grid point, the sweep's",
    ("sweep", "--np"): "MPI ranks, the sweep's",
    ("plan", "--np"): "MPI ranks for the plan's ensemble",
    ("plan", "--ensemble"): "CLI.md's 32 members; the GUI's simulator has 0 (every Apply runs them)",
    ("sweep", "--ensemble"): "the plan's 32 members, per grid point",
    ("routes", "--ensemble"): "the plan's 32 members, per route",
}
# Choices that name a property's enumeration: (command, option) ->
# (proxy, property, names left out: those the option's absence means).
ENUMERATED_CHOICES = {
    ("demo", "--shape"): (defaults.PHANTOM, "Shape", ()),
    ("plan", "--preset"): (defaults.SIMULATOR, "Preset", ()),
    ("plan", "--drag"): (defaults.SIMULATOR, "DragLaw", ("preset",)),
    ("plan", "--wall-effect"): (defaults.SIMULATOR, "WallEffect", ("preset",)),
    ("navigate", "--fault"): (defaults.NAVIGATION, "ScannerFault", ()),
}

failures = []


def proxies():
    """(file, proxy element) of every proxy with a VTK class."""
    for path in XMLS:
        for group in ET.parse(path).getroot():
            for element in group:
                if element.tag.endswith("Proxy") and element.get("class"):
                    yield os.path.relpath(path, ROOT), group.get("name"), element


def defaulted_properties(element):
    """The properties whose default the constructor should hold: a
    default_values and a Set<Name> command whose Get<Name> reads it back."""
    for prop in element:
        if not prop.tag.endswith("VectorProperty") or prop.get("information_only") == "1":
            continue
        command = prop.get("command") or ""
        if prop.get("default_values") is None or not command.startswith("Set") \
                or prop.get("repeat_command") == "1":
            continue
        yield prop


def probe_xml():
    """A proxy per class whose properties are information-only copies,
    read with the getters: they push nothing, so the VTK object keeps its
    constructor's values."""
    root = ET.Element("ServerManagerConfiguration")
    group = ET.SubElement(root, "ProxyGroup", name=PROBE_GROUP)
    made = set()
    for _, _, element in proxies():
        name = element.get("class")
        if name in made:
            continue
        made.add(name)
        probe = ET.SubElement(group, "Proxy", name=name, **{"class": name})
        for prop in defaulted_properties(element):
            count = len(prop.get("default_values").split()) or 1
            ET.SubElement(probe, prop.tag, name=prop.get("name"),
                          command="Get" + prop.get("command")[3:], information_only="1",
                          number_of_elements=str(count),
                          default_values=" ".join([SENTINEL[prop.tag]] * count))
    return ET.tostring(root, encoding="unicode")


manager = servermanager.ProxyManager().SMProxyManager
manager.GetProxyDefinitionManager().LoadConfigurationXMLFromString(probe_xml())
constructed = {}


def constructor_values(cls):
    """{property: [values]} of a new VTK object of `cls`."""
    if cls not in constructed:
        probe = manager.NewProxy(PROBE_GROUP, cls)
        probe.UpdateVTKObjects()
        probe.UpdatePropertyInformation()
        values = {}
        iterator = probe.NewPropertyIterator()
        iterator.Begin()
        while not iterator.IsAtEnd():
            prop = iterator.GetProperty()
            values[iterator.GetKey()] = [prop.GetElement(i)
                                         for i in range(prop.GetNumberOfElements())]
            iterator.Next()
        constructed[cls] = values
    return constructed[cls]


def unread(tag, value):
    """The probe's sentinel: the getter did not answer."""
    if tag == "StringVectorProperty":
        return value == SENTINEL[tag]
    return float(value) == float(SENTINEL[tag])


def same(tag, text, value):
    if tag == "StringVectorProperty":
        return text == value
    expected = float(text)
    return value == expected or math.isclose(value, expected, rel_tol=1e-12, abs_tol=1e-300)


# 1. Every XML default is the constructor's.
checked = 0
for path, group, element in proxies():
    values = constructor_values(element.get("class"))
    for prop in defaulted_properties(element):
        name = prop.get("name")
        texts = prop.get("default_values").split() if prop.tag != "StringVectorProperty" \
            else [prop.get("default_values")]
        got = values.get(name)
        where = "%s: %s.%s" % (path, element.get("name"), name)
        if not got or any(unread(prop.tag, v) for v in got):
            failures.append("%s: the class has no Get%s to read its default"
                            % (where, prop.get("command")[3:]))
            continue
        if len(got) != len(texts) or not all(same(prop.tag, t, v) for t, v in zip(texts, got)):
            failures.append("%s: default_values=\"%s\" but the constructor sets %s"
                            % (where, prop.get("default_values"), " ".join(map(str, got))))
        checked += 1

# 2. Every enumeration is its proxy's table's.
enumerations = 0
for path, group, element in proxies():
    has_table = any(p.get("name") == "EnumerationTable" for p in element)
    for prop in element:
        entries = prop.findall("./EnumerationDomain/Entry")
        if not entries:
            continue
        name = "%s: %s.%s" % (path, element.get("name"), prop.get("name"))
        if not has_table:
            failures.append("%s: an enumeration of a proxy without an EnumerationTable" % name)
            continue
        try:
            table = defaults.enumeration(element.get("name"), prop.get("name"))
        except KeyError:
            failures.append("%s: not in the filter's enumeration table" % name)
            continue
        xml_entries = [(int(e.get("value")), e.get("text")) for e in entries]
        table_entries = [(value, label) for value, _, label in table]
        if xml_entries != table_entries:
            failures.append("%s: the XML's entries %s are not the table's %s"
                            % (name, xml_entries, table_entries))
        enumerations += 1

# 3. Every command-line default.
cli_checked = 0
choices_checked = 0
parser = mrnav.cli._parser()
commands = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction)).choices
for command, sub in commands.items():
    for action in sub._actions:
        if not action.option_strings:
            continue
        option = action.option_strings[0]
        key = (command, option)
        where = "mrnav %s %s" % (command, option)
        if key in ENUMERATED_CHOICES or (command == "sweep" and ("plan", option)
                                         in ENUMERATED_CHOICES):
            proxy, prop, without = ENUMERATED_CHOICES.get(key) or ENUMERATED_CHOICES[
                ("plan", option)]
            if list(action.choices or []) != defaults.names(proxy, prop, without):
                failures.append("%s: choices %s are not %s.%s's names %s"
                                % (where, action.choices, proxy, prop,
                                   defaults.names(proxy, prop, without)))
            choices_checked += 1
        if action.default in (None, False, argparse.SUPPRESS) or key in COMMAND_OWNED:
            continue
        spec = defaults.OPTION_PROPERTIES.get(key)
        if spec is None:
            failures.append("%s: default %r has no owner: name its property in "
                            "mrnav.defaults.OPTION_PROPERTIES, or list it as the command's own"
                            % (where, action.default))
            continue
        proxy, prop, kind = spec
        cls = next(e.get("class") for _, _, e in proxies() if e.get("name") == proxy)
        value = constructor_values(cls)[prop]
        value = value[0] if len(value) == 1 else value
        if kind == "name":
            expected = defaults.name_of(proxy, prop, value)
        elif kind == "point":
            expected = ",".join("%g" % v for v in value)
        elif kind == "direction":
            expected = "with" if value else "against"
        else:
            expected = value
        if isinstance(expected, float) and isinstance(action.default, (int, float)):
            ok = math.isclose(action.default, expected, rel_tol=1e-12, abs_tol=0.0)
        else:
            ok = action.default == expected
        if not ok:
            failures.append("%s: default %r but %s.%s's constructor says %r"
                            % (where, action.default, proxy, prop, expected))
        cli_checked += 1

# The counts keep the test honest: it read every XML default there is, and
# as many enumerations and options as the plugin and the CLI have today.
every = sum(1 for _, _, element in proxies() for prop in element
            if prop.tag.endswith("VectorProperty") and prop.get("information_only") != "1"
            and prop.get("default_values") is not None)
if checked != every:
    failures.append("%d XML defaults were checked of %d: a property whose command is not "
                    "Set<Name> cannot be read back" % (checked, every))
for what, count, least in (("enumerations", enumerations, 14),
                           ("command-line defaults", cli_checked, 50),
                           ("command-line choices", choices_checked, 8)):
    if count < least:
        failures.append("only %d %s were checked (expected at least %d)" % (count, what, least))

print("checked %d XML defaults, %d enumerations, %d command-line defaults and %d choices "
      "against the constructors and their tables"
      % (checked, enumerations, cli_checked, choices_checked), file=sys.__stdout__)
if failures:
    for failure in failures:
        print("FAIL: " + failure, file=sys.__stderr__)
    sys.exit(1)
