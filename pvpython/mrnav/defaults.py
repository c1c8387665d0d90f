"""Where the command line's defaults and enumeration names come from.

Each setting has one owner: the core's parameter structs. A filter's
constructor takes its defaults from them, its server-manager XML repeats
them as default_values (ParaView needs them there), and a test
(tests/pvpython/test_defaults_one_owner.py) checks that the XML says what
the constructors set. The command line asks the proxies: an option that
sets a filter property names it in OPTION_PROPERTIES, and its parser's
default is the proxy's. The enumerations' names (what the command line
takes) and labels (what the panels show, and what a proxy is set by) come
from the filters' own tables (their EnumerationTable property, filled from
the core's tables of NamedValues.h).

Options that belong to one command alone (an output folder, a bench's
size, a demo's scenario) keep their default where the command defines
them; the test lists them with the reason.
"""

from .plugin import load_plugin

SIMULATOR = "MRNavTrajectorySimulator"
WAVEFORM = "MRNavGradientWaveform"
CENTERLINE = "MRNavVesselCenterline"
PHANTOM = "MRNavVesselPhantom"
FLOW_READER = "MRNavFlowWaveformReader"
NAVIGATION = "MRNavNavigation"
NETWORK = "MRNavVesselNetwork"
ROUTES = "MRNavVesselRoutes"

# The proxy group of each proxy used here.
GROUPS = {SIMULATOR: "filters", WAVEFORM: "filters", CENTERLINE: "filters", PHANTOM: "sources",
          FLOW_READER: "sources", NAVIGATION: "misc", NETWORK: "filters",
          ROUTES: "filters"}

# (command, option) -> (proxy, property, kind). Kinds: "value" as the
# property holds it; "name": the enumeration name of its value; "point":
# X,Y,Z text; "direction": FlowWithTravel as with|against.
OPTION_PROPERTIES = {
    ("demo", "--shape"): (PHANTOM, "Shape", "name"),
    ("centerline", "--unit-scale"): (CENTERLINE, "UnitScale", "value"),
    ("centerline", "--voxel-size"): (CENTERLINE, "VoxelSize", "value"),
    ("centerline", "--spacing"): (CENTERLINE, "ResampleSpacing", "value"),
    ("plan", "--preset"): (SIMULATOR, "Preset", "name"),
    ("plan", "--flow"): (SIMULATOR, "FlowProfile", "name"),
    ("plan", "--flow-rate"): (SIMULATOR, "FlowRate", "value"),
    ("plan", "--heart-rate"): (SIMULATOR, "HeartRate", "value"),
    ("plan", "--flow-period"): (SIMULATOR, "FlowPeriod", "value"),
    ("plan", "--flow-direction"): (SIMULATOR, "FlowWithTravel", "direction"),
    ("plan", "--tp"): (SIMULATOR, "SamplePeriod", "value"),
    ("plan", "--update-period"): (SIMULATOR, "UpdatePeriod", "value"),
    ("plan", "--sphere-radius"): (SIMULATOR, "SphereRadius", "value"),
    ("plan", "--gmax"): (SIMULATOR, "MaximumGradient", "value"),
    ("plan", "--slew"): (SIMULATOR, "MaximumSlewRate", "value"),
    ("plan", "--patient-position"): (SIMULATOR, "PatientPosition", "name"),
    ("plan", "--start-offset"): (SIMULATOR, "StartOffset", "point"),
    ("plan", "--b0"): (SIMULATOR, "B0", "value"),
    ("plan", "--duty-cycle"): (SIMULATOR, "DutyCycle", "value"),
    ("plan", "--interleave-period"): (SIMULATOR, "InterleavePeriod", "value"),
    ("plan", "--min-imaging-fraction"): (SIMULATOR, "MinimumImagingFraction", "value"),
    ("plan", "--wall-friction"): (SIMULATOR, "WallFriction", "value"),
    ("plan", "--gradient-nonlinearity"): (SIMULATOR, "GradientNonlinearity", "value"),
    ("plan", "--isocentre"): (SIMULATOR, "Isocentre", "point"),
    ("plan", "--magnetisation"): (SIMULATOR, "Magnetisation", "value"),
    ("plan", "--sphere-density"): (SIMULATOR, "SphereDensity", "value"),
    ("plan", "--blood-viscosity"): (SIMULATOR, "BloodViscosity", "value"),
    ("plan", "--blood-model"): (SIMULATOR, "BloodModel", "name"),
    ("plan", "--gains"): (SIMULATOR, "GainDesign", "name"),
    ("plan", "--curvature-width"): (SIMULATOR, "CurvatureWidth", "value"),
    ("plan", "--rms-fraction"): (WAVEFORM, "MaximumRmsFraction", "value"),
    ("plan", "--rms-window"): (WAVEFORM, "RmsWindow", "value"),
    ("plan", "--tracking-noise"): (SIMULATOR, "TrackingNoise", "value"),
    ("plan", "--tracking-latency"): (SIMULATOR, "TrackingLatency", "value"),
    ("plan", "--seed"): (SIMULATOR, "Seed", "value"),
    ("plan", "--tracking-filter"): (SIMULATOR, "TrackingFilter", "name"),
    ("plan", "--kalman-process-noise"): (SIMULATOR, "KalmanProcessNoise", "value"),
    ("plan", "--kalman-measurement-noise"): (SIMULATOR, "KalmanMeasurementNoise", "value"),
    ("plan", "--kalman-force-uncertainty"): (SIMULATOR, "KalmanForceUncertainty", "value"),
    ("plan", "--disturbance-observer"): (SIMULATOR, "DisturbanceObserverGain", "value"),
    ("plan", "--mismatch"): (SIMULATOR, "Mismatch", "value"),
    ("plan", "--uncertainty"): (SIMULATOR, "Uncertainty", "value"),
    ("paper-figures", "--flow-rate"): (SIMULATOR, "FlowRate", "value"),
    ("network", "--flow-rate"): (NETWORK, "InletFlowRate", "value"),
    ("network", "--flow-split"): (NETWORK, "FlowSplit", "name"),
    ("network", "--merge-tolerance"): (NETWORK, "MergeTolerance", "value"),
    ("routes", "--k"): (ROUTES, "NumberOfRoutes", "value"),
    ("routes", "--target-radius"): (ROUTES, "TargetRadius", "value"),
    ("routes", "--flow-split"): (NETWORK, "FlowSplit", "name"),
    ("routes", "--merge-tolerance"): (NETWORK, "MergeTolerance", "value"),
    ("navigate", "--host"): (NAVIGATION, "ScannerHost", "value"),
    ("navigate", "--port"): (NAVIGATION, "ScannerPort", "value"),
    ("navigate", "--device"): (NAVIGATION, "PositionDevice", "value"),
    ("navigate", "--connect-timeout"): (NAVIGATION, "ConnectTimeout", "value"),
    ("navigate", "--fault"): (NAVIGATION, "ScannerFault", "value"),
    ("navigate", "--fault-at"): (NAVIGATION, "FaultTime", "value"),
    ("navigate", "--monitor-port"): (NAVIGATION, "MonitorPort", "value"),
}
# A sweep and the routes take every plan option (sweep.add_sweep_arguments,
# routes.add_routes_arguments).
for _command in ("sweep", "routes"):
    OPTION_PROPERTIES.update({(_command, option): spec for (command, option), spec
                              in list(OPTION_PROPERTIES.items()) if command == "plan"})

_instances = {}
_tables = {}


def proxy(name):
    """An unregistered instance of the proxy `name`: its properties at their
    defaults, its VTK object made (for the enumeration table)."""
    if name not in _instances:
        load_plugin(quiet=False)
        from paraview import servermanager

        instance = getattr(getattr(servermanager, GROUPS[name]), name)()
        instance.UpdateVTKObjects()
        _instances[name] = instance
    return _instances[name]


def enumeration(proxy_name, prop):
    """[(value, name, label)] of an enumerated property, from the filter's
    EnumerationTable."""
    if proxy_name not in _tables:
        instance = proxy(proxy_name)
        instance.UpdatePropertyInformation()
        table = {}
        text = instance.GetProperty("EnumerationTable").GetData() or ""
        for line in text.splitlines():
            key, value, name, label = line.split("\t")
            table.setdefault(key, []).append((int(value), name, label))
        _tables[proxy_name] = table
    return _tables[proxy_name][prop]


def names(proxy_name, prop, without=()):
    """The enumeration's names in the table's order, less `without`."""
    return [name for _, name, _ in enumeration(proxy_name, prop) if name not in without]


def label(proxy_name, prop, name):
    """The label (the panel's text, which sets the property) of a name."""
    for _, entry, text in enumeration(proxy_name, prop):
        if entry == name:
            return text
    raise KeyError("%s.%s has no entry named '%s'" % (proxy_name, prop, name))


def name_of(proxy_name, prop, value):
    """The name of an enumeration value."""
    for entry, name, _ in enumeration(proxy_name, prop):
        if entry == value:
            return name
    raise KeyError("%s.%s has no entry of value %s" % (proxy_name, prop, value))


def property_default(proxy_name, prop):
    """The property's default as the proxy holds it: a number, a string or,
    for a vector, a list."""
    smproperty = proxy(proxy_name).SMProxy.GetProperty(prop)
    values = [smproperty.GetElement(i) for i in range(smproperty.GetNumberOfElements())]
    return values[0] if len(values) == 1 else values


def option_default(proxy_name, prop, kind):
    """The command-line value of a property's default (OPTION_PROPERTIES kinds)."""
    value = property_default(proxy_name, prop)
    if kind == "name":
        return name_of(proxy_name, prop, value)
    if kind == "point":
        return ",".join("%g" % v for v in value)
    if kind == "direction":
        return "with" if value else "against"
    return value


def apply(parser, command):
    """Sets the defaults of `parser`'s options that set a property (see
    OPTION_PROPERTIES) to the proxies' own."""
    for action in parser._actions:
        for option in action.option_strings:
            spec = OPTION_PROPERTIES.get((command, option))
            if spec:
                action.default = option_default(*spec)
