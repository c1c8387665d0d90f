"""The plan's pipeline, built in one place for every workflow (plan, sweep,
paper-figures, the states, the tests): a centerline into MRNav Corridor
Tube, its centerline output into MRNav Trajectory Simulator, the simulator's
time series into MRNav Gradient Waveform.

Settings come from a namespace of `mrnav plan` options (plan.plan_parser),
whose defaults are the filters' (defaults.py). Each setting is given once:
the tube makes the corridor (the simulator takes the tube's CorridorRadius
array, so the corridor drawn is the corridor simulated), the sphere radius
is given to both from the one option, and the waveform filter's limits are
the ones the report, the sweep and the writer's interlock judge with.
Enumerations are set by the labels of the filter's own table for the
options' names (defaults.label).
"""

from . import defaults
from .centerline import parse_point
from .defaults import SIMULATOR
from .plugin import MRNavError, load_plugin

# --flow-direction: the simulator's FlowWithTravel.
FLOW_DIRECTIONS = ("with", "against")
FROM_PRESET = "preset"
# GravityDirection (0, 0, 0): from the patient position.
GRAVITY_FROM_POSITION = [0.0, 0.0, 0.0]
RADIUS_ARRAY = "MaximumInscribedSphereRadius"


def is_named_flow(flow):
    """A named profile (constant, normal, high); anything else is a flow file."""
    return flow in defaults.names(SIMULATOR, "FlowProfile", without=("table",))


def check_centerline(polydata, path):
    """A centerline the plan can run on: at least two points and the lumen
    radius. Raises MRNavError naming the file and the problem."""
    if polydata is None or polydata.GetNumberOfPoints() < 2:
        count = polydata.GetNumberOfPoints() if polydata is not None else 0
        raise MRNavError("centerline '%s' has %s: a path needs at least two"
                         % (path, "no points" if count == 0 else "only one point"))
    radius = polydata.GetPointData().GetArray(RADIUS_ARRAY)
    if radius is None:
        raise MRNavError("centerline '%s' has no %s point array (the lumen radius in mm)"
                         % (path, RADIUS_ARRAY))
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy

    points = vtk_to_numpy(polydata.GetPoints().GetData())
    bad = numpy.flatnonzero(~numpy.isfinite(points).all(axis=1))
    if bad.size:
        raise MRNavError("centerline '%s': point %d of %d is not a finite number (%s)"
                         % (path, bad[0], len(points), ", ".join("%g" % v for v in points[bad[0]])))
    radii = vtk_to_numpy(radius)
    bad = numpy.flatnonzero(~(numpy.isfinite(radii) & (radii > 0)))
    if bad.size:
        raise MRNavError("centerline '%s': the %s of point %d is %g; the lumen radius must be "
                         "a positive number of mm" % (path, RADIUS_ARRAY, bad[0], radii[bad[0]]))


class FlowFiles:
    """One MRNavFlowWaveformReader per flow file, read once. With `whole`
    (MPI ranks, where a reader gives each rank only its piece of the file)
    this process reads the whole table into a producer of its own."""

    def __init__(self, whole=False):
        self._readers = {}
        self._whole = whole

    def reader(self, path):
        if path in self._readers:
            return self._readers[path]
        simple = load_plugin()
        reader = simple.MRNavFlowWaveformReader(FileName=path)
        if self._whole:
            from vtkmodules.vtkCommonDataModel import vtkTable

            algorithm = reader.GetClientSideObject()
            algorithm.UpdatePiece(0, 1, 0)
            table = vtkTable()
            table.ShallowCopy(algorithm.GetOutputDataObject(0))
            rows = table.GetNumberOfRows()
            source = simple.PVTrivialProducer()
            source.GetClientSideObject().SetOutput(table)
        else:
            reader.UpdatePipeline()
            rows = reader.GetDataInformation().GetNumberOfRows()
            source = reader
        if rows < 2:
            reader.UpdatePropertyInformation()
            message = reader.GetProperty("LastErrorMessage").GetData()
            # The reader's own message names the line at fault: pass it on.
            raise MRNavError("flow file '%s': %s" % (path, message or
                                                     "no time, flow (ml/s) rows could be read"))
        self._readers[path] = source
        return source


def _last_error(proxy):
    proxy.UpdatePropertyInformation()
    return proxy.GetProperty("LastErrorMessage").GetData()


class PlanPipeline:
    """Corridor, simulator and waveform on `centerline` (a proxy or output
    port), with `registration` names for a saved state when given."""

    def __init__(self, centerline, flow_files=None, registration=None):
        simple = load_plugin()
        names = registration or {}

        def named(key):
            return {"registrationName": names[key]} if key in names else {}

        self.flow_files = flow_files or FlowFiles()
        self.corridor = simple.MRNavCorridorTube(Input=centerline, **named("corridor"))
        self.simulator = simple.MRNavTrajectorySimulator(
            Input=simple.OutputPort(self.corridor, 1), **named("simulator"))
        self.waveform = simple.MRNavGradientWaveform(
            Input=simple.OutputPort(self.simulator, 1), **named("waveform"))

    def configure(self, plan, suggest=False):
        """Sets every filter from the plan options `plan`. With `suggest` the
        simulator searches, for an unsafe plan, the smallest single change
        that makes it safe (`mrnav plan`; a sweep's members never do)."""
        self.corridor.SphereRadius = plan.sphere_radius
        s = self.simulator

        def label(prop, name):
            return defaults.label(SIMULATOR, prop, name)

        s.Preset = label("Preset", plan.preset)
        s.FlowRate = plan.flow_rate
        # A plan whose options lack flow_direction ran with the flow.
        s.FlowWithTravel = 0 if getattr(plan, "flow_direction", "with") == "against" else 1
        s.HeartRate = plan.heart_rate
        s.SamplePeriod = plan.tp
        # Plans written before these options ran with the proxies' defaults.
        if getattr(plan, "update_period", None) is not None:
            s.UpdatePeriod = plan.update_period
        s.SphereRadius = plan.sphere_radius
        s.MaximumGradient = plan.gmax
        s.MaximumSlewRate = plan.slew
        s.GravityDirection = (GRAVITY_FROM_POSITION if plan.gravity_direction is None
                              else parse_point(plan.gravity_direction, "--gravity-direction"))
        s.Gravity = label("Gravity", "off" if plan.no_gravity else FROM_PRESET)
        s.PatientPosition = label("PatientPosition", plan.patient_position.upper())
        s.StartOffset = parse_point(plan.start_offset, "--start-offset")
        s.B0 = plan.b0
        s.DutyCycle = plan.duty_cycle
        s.InterleavePeriod = plan.interleave_period
        s.MinimumImagingFraction = plan.min_imaging_fraction
        s.WallFriction = plan.wall_friction
        s.GradientNonlinearity = plan.gradient_nonlinearity
        s.Isocentre = parse_point(plan.isocentre, "--isocentre")
        s.Magnetisation = plan.magnetisation
        s.SphereDensity = plan.sphere_density
        s.BloodViscosity = plan.blood_viscosity
        s.BloodModel = label("BloodModel", plan.blood_model)
        s.GainDesign = label("GainDesign", plan.gains)
        s.CurvatureWidth = plan.curvature_width
        s.SuggestChanges = 1 if suggest else 0
        s.DragLaw = label("DragLaw", plan.drag or FROM_PRESET)
        s.WallEffect = label("WallEffect", plan.wall_effect or FROM_PRESET)
        s.TrackingNoise = plan.tracking_noise
        s.TrackingLatency = plan.tracking_latency
        s.Seed = plan.seed
        s.TrackingFilter = label("TrackingFilter", plan.tracking_filter)
        s.KalmanProcessNoise = plan.kalman_process_noise
        s.KalmanMeasurementNoise = plan.kalman_measurement_noise
        if getattr(plan, "kalman_force_uncertainty", None) is not None:
            s.KalmanForceUncertainty = plan.kalman_force_uncertainty
        s.DisturbanceObserverGain = getattr(plan, "disturbance_observer", None) or 0.0
        s.Mismatch = getattr(plan, "mismatch", None) or ""
        s.EnsembleMembers = getattr(plan, "ensemble", None) or 0
        s.Uncertainty = getattr(plan, "uncertainty", None) or ""
        if is_named_flow(plan.flow):
            s.FlowProfile = label("FlowProfile", plan.flow)
            s.FlowWaveform = None
        else:
            s.FlowProfile = label("FlowProfile", "table")
            s.FlowWaveform = self.flow_files.reader(plan.flow)
            s.FlowPeriod = plan.flow_period
        self.waveform.MaximumGradient = plan.gmax
        self.waveform.MaximumSlewRate = plan.slew
        self.waveform.MaximumRmsFraction = plan.rms_fraction
        self.waveform.RmsWindow = plan.rms_window
        # The simulator's search for suggestions judges with the same limits.
        s.MaximumRmsFraction = plan.rms_fraction
        s.RmsWindow = plan.rms_window
        return self

    def _check(self, plan):
        for proxy, what in ((self.corridor, "corridor"), (self.simulator, "simulation")):
            message = _last_error(proxy)
            if message:
                if what == "simulation" and not is_named_flow(plan.flow) and "period" in message:
                    message += ": with --flow-period S"
                raise MRNavError("%s: %s" % (what, message))

    @staticmethod
    def _stopped_at_once(summary):
        """The error of a run with no time series: why it stopped (its summary)."""
        return MRNavError("the navigation stopped at once: %s"
                          % summary.GetAbstractArray("Termination").GetValue(1))

    def run(self, plan):
        """Runs the plan through the proxies (this process holds the result):
        the simulation to its last time step, then the waveform. Raises
        MRNavError with the filter's own message."""
        return self.simulate(plan).assess()

    def simulate(self, plan):
        """The corridor and the whole run (see run)."""
        from paraview import servermanager

        self.corridor.UpdatePipeline()
        self._check(plan)
        self.simulator.UpdatePipeline()
        self._check(plan)
        if self.simulator.GetDataInformation(1).GetNumberOfRows() < 2:
            raise self._stopped_at_once(servermanager.Fetch(self.simulator).GetFieldData())
        # The simulator is time-aware (the animation plays the run);
        # everything below is of the whole run, its last time step.
        self.simulator.UpdatePipeline(time=self.simulator.TimestepValues[-1])
        return self

    def assess(self):
        """The waveform and its verdict, once simulate has run."""
        self.waveform.UpdatePipeline()
        message = _last_error(self.waveform)
        if message:
            raise MRNavError("gradient waveform: %s" % message)
        return self

    def run_locally(self, plan):
        """Runs the plan on this process's own VTK objects, piece 0 of 1,
        gathering nothing across MPI ranks (the sweep's members). Returns the
        waveform's field data."""
        for proxy in (self.corridor, self.simulator, self.waveform):
            proxy.UpdateVTKObjects()
        # MRNav filters give a parallel pipeline's later pieces nothing
        # (rank 0 holds the result); in symmetric mode a proxy's update asks
        # for this rank's piece, so the whole run is asked for here.
        self.waveform.GetClientSideObject().UpdatePiece(0, 1, 0)
        self._check(plan)
        simulated = self.simulator.GetClientSideObject()
        if simulated.GetOutputDataObject(1).GetNumberOfRows() < 2:
            raise self._stopped_at_once(simulated.GetOutputDataObject(0).GetFieldData())
        message = _last_error(self.waveform)
        if message:
            raise MRNavError("gradient waveform: %s" % message)
        return self.waveform.GetClientSideObject().GetOutputDataObject(0).GetFieldData()

