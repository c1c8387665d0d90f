<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MRNavGradientWaveform" class="vtkMRNavGradientWaveform" label="MRNav Gradient Waveform">
      <Documentation
        long_help="The gradient waveform the scanner would play for a simulated run, in the scanner's axes, checked against G_max, the slew limit, the RMS limit and nerve stimulation, with cues that say where a limit is reached."
        short_help="Scanner waveform, safety limits and cues.">
        From the time series of MRNav Trajectory Simulator: the gradient commands (patient LPS)
        are turned into the scanner's gradient axes for the patient position the time series
        records (PatientPosition; head first supine when absent), then each is ramped at the
        slew limit from what the coils carry and held, with breakpoints on the gradient raster.
        Output 0 is the waveform in the scanner frame (breakpoints of G(t) per scanner axis in
        mT/m, with the slew in T/m/s and dB/dt at the evaluation radius in T/s of the segment
        starting there); its field data say whether the run is feasible and give the peaks, the
        moving-window RMS and the PNS percentages (IEC 60601-2-33 hyperbolic law, and the
        nerve-response model, whose axis weights are the scanner's). Output 1 lists the cues:
        where the controller asks for more than G_max, where it comes within the control margin,
        where the RMS over the window exceeds its limit, where the sphere leaves the corridor,
        and the PNS margin.
      </Documentation>
      <OutputPort name="Waveform" index="0" id="port0" />
      <OutputPort name="Cues" index="1" id="port1" />
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable" />
        </DataTypeDomain>
        <Documentation>The time series (output 1) of MRNav Trajectory Simulator.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MaximumGradient" command="SetMaximumGradient" number_of_elements="1" default_values="40">
        <DoubleRangeDomain name="range" min="0.1" max="1000" />
        <Documentation>Scanner's maximum gradient per axis, mT/m.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumSlewRate" command="SetMaximumSlewRate" number_of_elements="1" default_values="200">
        <DoubleRangeDomain name="range" min="1" max="1000" />
        <Documentation>Scanner's slew-rate limit, T/m/s.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PnsMode" command="SetPnsMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="normal (80 %)" />
          <Entry value="1" text="first level (100 %)" />
        </EnumerationDomain>
        <Documentation>IEC 60601-2-33 operating mode: the share of the nerve-stimulation threshold allowed.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EvaluationRadius" command="SetEvaluationRadius" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="2" />
        <Documentation>Distance from isocentre at which dB/dt is evaluated, m (the paper: 0.5 m).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RasterTime" command="SetRasterTime" number_of_elements="1" default_values="1e-5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-7" max="1e-3" />
        <Documentation>Gradient raster time, s (Pulseq default 10 µs).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ControlMargin" command="SetControlMargin" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.9" />
        <Documentation>Fraction of G_max kept for control; commands above the rest are warned of.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumRmsFraction" command="SetMaximumRmsFraction" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1" />
        <Documentation>Coil heating: the RMS gradient over any window of RmsWindow may be at most this fraction of G_max, per axis (from the gradient coil's datasheet; 1, the default, never binds below G_max). A run shorter than the window is judged over its whole length.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RmsWindow" command="SetRmsWindow" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="3600" />
        <Documentation>Length of the sliding window over which the RMS gradient is limited, s.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="LastErrorMessage" command="GetLastErrorMessage" information_only="1" number_of_elements="1">
        <Documentation>Why the last run failed (empty after success), for scripts.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="EnumerationTable" command="GetEnumerationTable" information_only="1" number_of_elements="1" panel_visibility="never">
        <Documentation>The enumerations' values, names and labels, a line "Property, value, name, label" (tab-separated) per entry: the names the command line uses.</Documentation>
      </StringVectorProperty>
      <PropertyGroup label="Scanner limits">
        <Property name="MaximumGradient" /><Property name="MaximumSlewRate" /><Property name="PnsMode" /><Property name="ControlMargin" /><Property name="MaximumRmsFraction" /><Property name="RmsWindow" />
      </PropertyGroup>
      <PropertyGroup label="Evaluation">
        <Property name="EvaluationRadius" /><Property name="RasterTime" />
      </PropertyGroup>
      <Hints>
        <View type="XYChartView" port="0" />
        <View type="SpreadSheetView" port="1" />
        <ShowInMenu category="MRNav" icon=":/MRNav/Icons/waveform.svg" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="MRNavTrajectorySimulator" class="vtkMRNavTrajectorySimulator" label="MRNav Trajectory Simulator">
      <Documentation
        long_help="Closed-loop navigation of the ferromagnetic sphere along a centerline under blood flow: PID with feed-forward drag compensation, sphere dynamics, vessel wall."
        short_help="Simulate the sphere's navigation along a path.">
        The sphere is released at the first point of the centerline and steered along it by
        gradient commands: positions are measured every Tp, the paper's PID on the combined
        velocity and position error plus feed-forward drag (and gravity) compensation gives a
        gradient every update period, clamped to the scanner's maximum with anti-windup and
        ramped at its slew limit; the physics is integrated at a small step with the chosen
        drag law and wall effect, in constant or pulsatile flow with a plug, Poiseuille or
        Womersley profile; the sphere cannot leave the lumen. Output 0 is the simulated path
        with Time, Velocity, Deviation, Gradient, MagneticForce, DragForce, Reynolds and
        InsideCorridor, its field data the summary; output 1 the time series (one row per
        controller sample) for the chart views. The output is time-aware: its time steps are
        the controller samples, and at each time output 0 is the path travelled so far, so the
        animation toolbar plays the run (go to the last time step for the whole path).
      </Documentation>
      <OutputPort name="Trajectory" index="0" id="port0" />
      <OutputPort name="TimeSeries" index="1" id="port1" />
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The centerline (or the corridor's centerline output) with the lumen radius in mm.</Documentation>
      </InputProperty>
      <InputProperty name="FlowWaveform" port_index="1" command="SetInputConnection" null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable" />
        </DataTypeDomain>
        <Documentation>Optional flow waveform table (Time in s, Flow in ml/s), used when Flow Profile is "table".</Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <IntVectorProperty name="Preset" command="SetPreset" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum"><Entry value="0" text="paper" /><Entry value="1" text="physical" /></EnumerationDomain>
        <Documentation>Model preset: paper (Cd 0.47, blood 1025 kg/m³, no gravity, no wall effect, additive setpoint, as the originating paper) or physical (Schiller–Naumann drag, wall effect, gravity and buoyancy, blood 1060 kg/m³, capped product setpoint).</Documentation>
        
      </IntVectorProperty>
      <IntVectorProperty name="FlowProfile" command="SetFlowProfile" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="constant" /><Entry value="1" text="normal" /><Entry value="2" text="high" /><Entry value="3" text="table (input 1)" /></EnumerationDomain>
        <Documentation>Blood flow: constant, normal (70 bpm) or high (120 bpm) heart-rate pulsatile template, or the waveform table on input 1.</Documentation>
        
      </IntVectorProperty>
      <DoubleVectorProperty name="FlowRate" command="SetFlowRate" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Constant flow, or the mean of a pulsatile one, ml/s (the paper's constant case: 1 ml/s; common carotid about 6.5 ml/s).</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HeartRate" command="SetHeartRate" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="220" />
        <Documentation>Heart rate of the pulsatile profiles, bpm; 0 uses 70 (normal) or 120 (high). Systole stays nearly fixed (Weissler) as the rate rises.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowProfile" values="1 2" /></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FlowPeriod" command="SetFlowPeriod" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>Period of the table flow, s: 0 when the samples close it (the last sample repeats the first); otherwise longer than their span, for files that list one period without repeating its first sample (SimVascular's inflow files, for example).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowProfile" value="3" /></Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="FlowWithTravel" command="SetFlowWithTravel" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Blood flows from the injection site towards the target (on) or against the sphere (off).</Documentation>
        
      </IntVectorProperty>
      <IntVectorProperty name="RadialProfile" command="SetRadialProfile" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum"><Entry value="0" text="plug" /><Entry value="1" text="Poiseuille" /><Entry value="2" text="Womersley" /></EnumerationDomain>
        <Documentation>Blood velocity across the lumen: plug, Poiseuille (quasi-steady parabola) or Womersley (pulsatile, from the waveform's harmonics).</Documentation>
        
      </IntVectorProperty>
      <DoubleVectorProperty name="SamplePeriod" command="SetSamplePeriod" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0.001" max="10" />
        <Documentation>Tp: the sphere's position is measured every Tp seconds (the paper compares 0.1 and 0.2 s).</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="UpdatePeriod" command="SetUpdatePeriod" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0.001" max="10" />
        <Documentation>Gradients are updated every this many seconds (the paper: 0.1 s).</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="IntegrationStep" command="SetIntegrationStep" number_of_elements="1" default_values="0.0001">
        <DoubleRangeDomain name="range" min="1e-6" max="0.01" />
        <Documentation>Physics step, s (the paper: 1e-4). Tp and the update period must be multiples of it.</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SphereRadius" command="SetSphereRadius" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0.01" max="10" />
        <Documentation>Sphere radius, mm.</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Magnetisation" command="SetMagnetisation" number_of_elements="1" default_values="1949600" panel_visibility="advanced">
        
        <Documentation>Saturation magnetisation of the sphere, A/m (permendur).</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SphereDensity" command="SetSphereDensity" number_of_elements="1" default_values="8120" panel_visibility="advanced">
        
        <Documentation>Sphere density, kg/m³ (permendur).</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BloodDensity" command="SetBloodDensity" number_of_elements="1" default_values="0" panel_visibility="advanced">
        
        <Documentation>Blood density, kg/m³; 0 uses the preset's (paper 1025, physical 1060).</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BloodViscosity" command="SetBloodViscosity" number_of_elements="1" default_values="3.5" panel_visibility="advanced">
        
        <Documentation>Blood dynamic viscosity, mPa·s.</Documentation>
        
      </DoubleVectorProperty>
      <IntVectorProperty name="GainDesign" command="SetGainDesign" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <EnumerationDomain name="enum"><Entry value="-1" text="preset" /><Entry value="0" text="printed" /><Entry value="1" text="designed for the plant" /></EnumerationDomain>
        <Documentation>Where the PID gains come from: as the preset (paper: the printed gains; physical: designed for the plant), the Kp, Ki, Kd and Kr given here, or designed from the linearised plant (drag and mass at the operating point) so that a sideways error closes in about a second without overshoot.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Kp" command="SetKp" number_of_elements="1" default_values="2" panel_visibility="advanced">
        
        <Documentation>Proportional gain, 1/s (the PID sum is an acceleration times the sphere's mass).</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Ki" command="SetKi" number_of_elements="1" default_values="1" panel_visibility="advanced">
        
        <Documentation>Integral gain, 1/s².</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Kd" command="SetKd" number_of_elements="1" default_values="0.01" panel_visibility="advanced">
        
        <Documentation>Derivative gain.</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Kr" command="SetKr" number_of_elements="1" default_values="0.7" panel_visibility="advanced">
        
        <Documentation>K_r: weight of the position error in the combined error, 1/s.</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BaseSpeed" command="SetBaseSpeed" number_of_elements="1" default_values="10" panel_visibility="advanced">
        
        <Documentation>V0 of the velocity setpoint, mm/s.</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CurvatureScale" command="SetCurvatureScale" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        
        <Documentation>K0 of the velocity setpoint, 1/mm: the sphere slows to half speed where the curvature is K0.</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ClearanceScale" command="SetClearanceScale" number_of_elements="1" default_values="1" panel_visibility="advanced">
        
        <Documentation>R0 of the velocity setpoint, mm.</Documentation>
        
      </DoubleVectorProperty>
      <IntVectorProperty name="SetpointForm" command="SetSetpointForm" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <EnumerationDomain name="enum"><Entry value="-1" text="preset" /><Entry value="0" text="paper additive" /><Entry value="1" text="product, capped" /></EnumerationDomain>
        <Documentation>Velocity setpoint form: as the preset, the paper's additive form, or the capped product form.</Documentation>
        
      </IntVectorProperty>
      <IntVectorProperty name="DragLaw" command="SetDragLaw" number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum"><Entry value="-1" text="preset" /><Entry value="0" text="paper" /><Entry value="1" text="Stokes" /><Entry value="2" text="Schiller-Naumann" /></EnumerationDomain>
        <Documentation>Drag law: as the preset, paper (Cd 0.47, quadratic), Stokes, or Schiller–Naumann.</Documentation>
        
      </IntVectorProperty>
      <IntVectorProperty name="WallEffect" command="SetWallEffect" number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum"><Entry value="-1" text="preset" /><Entry value="0" text="off" /><Entry value="1" text="on" /></EnumerationDomain>
        <Documentation>Haberman–Sayre wall factor on the drag: as the preset, off or on.</Documentation>
        
      </IntVectorProperty>
      <IntVectorProperty name="Gravity" command="SetGravity" number_of_elements="1" default_values="-1">
        <EnumerationDomain name="enum"><Entry value="-1" text="preset" /><Entry value="0" text="off" /><Entry value="1" text="on" /></EnumerationDomain>
        <Documentation>Gravity and buoyancy: as the preset, off or on.</Documentation>
        
      </IntVectorProperty>
      <DoubleVectorProperty name="GravityDirection" command="SetGravityDirection" number_of_elements="3" default_values="0 0 0">
        
        <Documentation>Direction of gravity in patient LPS. (0, 0, 0): from the patient position (scanner +y is down: +Y posterior for a supine patient).</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumRmsFraction" command="SetMaximumRmsFraction" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1" />
        <Documentation>Coil heating: the RMS gradient over any RMS window may be at most this fraction of G_max. Used by the search for suggestions; MRNav Gradient Waveform judges the plan with its own (give it the same).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RmsWindow" command="SetRmsWindow" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="3600" />
        <Documentation>Window of the RMS gradient limit, s.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PatientPosition" command="SetPatientPosition" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="HFS" /><Entry value="1" text="HFP" /><Entry value="2" text="FFS" /><Entry value="3" text="FFP" /><Entry value="4" text="HFDL" /><Entry value="5" text="HFDR" /><Entry value="6" text="FFDL" /><Entry value="7" text="FFDR" /></EnumerationDomain>
        <Documentation>How the patient lies in the bore (head or feet first; supine, prone or decubitus left/right). It maps patient LPS onto the scanner's gradient axes (HFS: x, y, z = L, P, S) and sets the direction of gravity (scanner +y).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="B0" command="SetB0" number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0.05" max="20" />
        <Documentation>Main field B0, T. The sphere is saturated only above mu0·Ms/3 (0.82 T for permendur); below, its magnetisation is 3·B0/mu0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DutyCycle" command="SetDutyCycle" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.01" max="1" />
        <Documentation>Fraction of each period in which the propulsion gradients are on (the rest images the sphere). The mean force is the duty cycle times the command's, so the command is divided by it, within G_max.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StartOffset" command="SetStartOffset" number_of_elements="3" default_values="0 0 0" panel_visibility="advanced">
        <Documentation>The sphere starts this far from the path's first point, mm in patient LPS (a test of the controller's correction).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CurvatureWidth" command="SetCurvatureWidth" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Width of the C2 fit of the centerline that curvature is taken from (the setpoint's slow-down in bends, the time series and the report), mm. 0: automatic, comparable to the lumen radius.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SuggestChanges" command="SetSuggestChanges" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>When the plan is not safe, find the smallest single change that makes it safe (G_max, sphere radius, Tp, flow rate, duty cycle), each by bisection with the simulation itself, and show it in the Plan panel and the report. Each suggestion costs several runs.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumGradient" command="SetMaximumGradient" number_of_elements="1" default_values="40">
        <DoubleRangeDomain name="range" min="0.1" max="1000" />
        <Documentation>Scanner's maximum gradient per axis, mT/m.</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumSlewRate" command="SetMaximumSlewRate" number_of_elements="1" default_values="200">
        <DoubleRangeDomain name="range" min="1" max="1000" />
        <Documentation>Scanner's slew-rate limit, T/m/s.</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SafetyMargin" command="SetSafetyMargin" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>Corridor: distance kept from the wall beyond the sphere's radius, mm. Used only when the input has no corridor radius array (MRNav Corridor Tube's margin applies otherwise).</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TrackingNoise" command="SetTrackingNoise" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="5" />
        <Documentation>Standard deviation of the position measurement per axis, mm.</Documentation>
        
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TrackingLatency" command="SetTrackingLatency" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Age of each position measurement when the controller gets it, s.</Documentation>
        
      </DoubleVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="0" panel_visibility="advanced">
        
        <Documentation>Seed of the measurement noise: the same seed gives the same run.</Documentation>
        
      </IntVectorProperty>
      <IntVectorProperty name="Clock" command="SetClock" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="simulated" /><Entry value="1" text="wall clock" /></EnumerationDomain>
        <Documentation>Which clock the loop runs on. simulated: the offline simulator, the sphere's dynamics in-process (deterministic, fast). wall clock: the real-time navigator, the same tracker, controller, fixture monitor and waveform generator on dedicated threads, with tracked positions from a scanner over OpenIGTLink (TRANSFORM or POSITION, mm, LPS) and gradient commands back (NDARRAY "Gradient", mT/m, scanner axes); the update blocks until the navigation stops, and Ctrl-C aborts it with the gradients ramped to zero.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ScannerHost" command="SetScannerHost" number_of_elements="1" default_values="127.0.0.1" panel_visibility="advanced">
        <Documentation>Wall clock: the scanner's OpenIGTLink server (with Scanner Listen: the address the navigator listens on).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ScannerPort" command="SetScannerPort" number_of_elements="1" default_values="18944" panel_visibility="advanced">
        <Documentation>Wall clock: the scanner's OpenIGTLink port.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ScannerListen" command="SetScannerListen" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Wall clock: wait for the scanner to connect instead of connecting to it.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="PositionDevice" command="SetPositionDevice" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>Wall clock: the device name of the tracked positions (TRANSFORM or POSITION); empty: any device.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="PositionsInRAS" command="SetPositionsInRAS" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Wall clock: the tracked positions are in RAS (as 3D Slicer sends them): x and y are negated into LPS.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConnectTimeout" command="SetConnectTimeout" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <Documentation>Wall clock: how long to wait for the scanner's connection, s; 0: the navigator's default (30 s, kDefaultConnectTimeout_s in Navigator/IgtlScannerLink.h).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="SafetyOverride" command="SetSafetyOverride" number_of_elements="1" default_values="" panel_visibility="never">
        <Documentation>Wall clock: non-empty when the plan's verdict is not safe and the operator overrode it (navigate --override-safety): the reasons, said in the first STATUS message and in the report.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="BuiltInScanner" command="SetBuiltInScanner" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Wall clock: drive the built-in scanner simulator (this model's sphere behind a loopback OpenIGTLink server, with its tracking noise and latency) instead of a real scanner.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ScannerFault" command="SetScannerFault" number_of_elements="1" default_values="none" panel_visibility="advanced">
        <Documentation>Built-in scanner: a fault from Fault Time on: none, tracking-loss, disconnect, abort, corridor-exit, garbled or late.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="FaultTime" command="SetFaultTime" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <Documentation>Built-in scanner: when the fault starts, s after the release.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MonitorPort" command="SetMonitorPort" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <Documentation>Wall clock: serve the operator view (MRNav Navigator Monitor) on this loopback port; -1: none.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TrackingFilter" command="SetTrackingFilter" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="none" /><Entry value="1" text="kalman" /></EnumerationDomain>
        <Documentation>How the controller's position and velocity come from the tracked positions: none (the measurement itself and the difference of consecutive measurements over Tp) or kalman (a Kalman filter that predicts with the motion the controller's last command produces: the blood's velocity plus the steady slip the command holds, with a velocity-bias state for what the model misses; measurement noise below). A dropped sample widens the filter's prediction instead of reading as a jump. Measured with 1 mm tracking noise in a 1 mm corridor (16 seeds): RMS deviation 0.86x (straight) and 0.61x (curved) of the finite difference's, commands 5x quieter; with little noise (0.05 mm) it is no better. Kalman Process Noise applies only before the first command.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="KalmanProcessNoise" command="SetKalmanProcessNoise" number_of_elements="1" default_values="20" panel_visibility="advanced">
        <Documentation>Kalman filter: sigma_a, the sphere's unmodelled acceleration between samples, mm/s² (default 20 = 0.02 m/s²). Larger follows the measurement more closely; smaller smooths more and lags more.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="KalmanMeasurementNoise" command="SetKalmanMeasurementNoise" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="5" />
        <Documentation>Kalman filter: sigma_m, the standard deviation of the tracked position it assumes, mm. 0: the tracking noise, but at least 0.05 mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeLimit" command="SetTimeLimit" number_of_elements="1" default_values="120">
        <DoubleRangeDomain name="range" min="0.1" max="3600" />
        <Documentation>Simulated time at most, s.</Documentation>
        
      </DoubleVectorProperty>
      <IntVectorProperty name="PathIndex" command="SetPathIndex" number_of_elements="1" default_values="0" panel_visibility="advanced">
        
        <Documentation>Which polyline of the input centerline to follow (one per target).</Documentation>
        
      </IntVectorProperty>
      <StringVectorProperty name="RadiusArrayName" command="SetRadiusArrayName" number_of_elements="1" default_values="MaximumInscribedSphereRadius" panel_visibility="advanced">
        <Documentation>Point array of the centerline holding the lumen radius (mm).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="FlowRadiusArrayName" command="SetFlowRadiusArrayName" number_of_elements="1" default_values="EquivalentRadius" panel_visibility="advanced">
        <Documentation>Point array of the lumen's area-equivalent radius (mm), as MRNav Vessel Centerline writes it: the blood's mean speed (flow over area) and its radial profile use it, while the wall (contact, corridor, the drag's wall factor) uses the radius array, the clearance to the nearest wall. Where the lumen is not round the two differ; without this array the flow uses the radius array.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="CorridorRadiusArrayName" command="SetCorridorRadiusArrayName" number_of_elements="1" default_values="CorridorRadius" panel_visibility="advanced">
        <Documentation>Point array holding the corridor radius (mm), as MRNav Corridor Tube makes it. When the input has it, that corridor is simulated (and must have been made for this sphere radius); otherwise the corridor is the lumen radius minus the sphere radius and the safety margin.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LastErrorMessage" command="GetLastErrorMessage" information_only="1" number_of_elements="1">
        <Documentation>Why the last run failed (empty after success), for scripts.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper />
        <Documentation>The controller sample times of the run: the animation plays the path as the sphere advances.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="EnumerationTable" command="GetEnumerationTable" information_only="1" number_of_elements="1" panel_visibility="never">
        <Documentation>The enumerations' values, names and labels, a line "Property, value, name, label" (tab-separated) per entry: the names the command line uses.</Documentation>
      </StringVectorProperty>
      <PropertyGroup label="Blood flow">
        <Property name="FlowProfile" /><Property name="FlowRate" /><Property name="HeartRate" /><Property name="FlowPeriod" /><Property name="FlowWithTravel" /><Property name="RadialProfile" /><Property name="BloodDensity" /><Property name="BloodViscosity" />
      </PropertyGroup>
      <PropertyGroup label="Timing">
        <Property name="SamplePeriod" /><Property name="UpdatePeriod" /><Property name="IntegrationStep" /><Property name="TimeLimit" />
      </PropertyGroup>
      <PropertyGroup label="Sphere">
        <Property name="SphereRadius" /><Property name="Magnetisation" /><Property name="SphereDensity" />
      </PropertyGroup>
      <PropertyGroup label="Controller">
        <Property name="GainDesign" /><Property name="Kp" /><Property name="Ki" /><Property name="Kd" /><Property name="Kr" /><Property name="BaseSpeed" /><Property name="CurvatureScale" /><Property name="ClearanceScale" /><Property name="CurvatureWidth" /><Property name="SetpointForm" /><Property name="StartOffset" />
      </PropertyGroup>
      <PropertyGroup label="Physics">
        <Property name="DragLaw" /><Property name="WallEffect" /><Property name="Gravity" /><Property name="GravityDirection" /><Property name="B0" />
      </PropertyGroup>
      <PropertyGroup label="Scanner and tracking">
        <Property name="MaximumGradient" /><Property name="MaximumSlewRate" /><Property name="PatientPosition" /><Property name="DutyCycle" /><Property name="MaximumRmsFraction" /><Property name="RmsWindow" /><Property name="SafetyMargin" /><Property name="TrackingNoise" /><Property name="TrackingLatency" /><Property name="Seed" /><Property name="TrackingFilter" /><Property name="KalmanProcessNoise" /><Property name="KalmanMeasurementNoise" /><Property name="SuggestChanges" />
      </PropertyGroup>
      <PropertyGroup label="Navigator (wall clock)">
        <Property name="Clock" /><Property name="ScannerHost" /><Property name="ScannerPort" /><Property name="ScannerListen" /><Property name="PositionDevice" /><Property name="PositionsInRAS" /><Property name="ConnectTimeout" /><Property name="BuiltInScanner" /><Property name="ScannerFault" /><Property name="FaultTime" /><Property name="MonitorPort" />
      </PropertyGroup>
      <Hints>
        <View type="XYChartView" port="1" />
        <ShowInMenu category="MRNav" icon=":/MRNav/Icons/simulator.svg" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="MRNavCenterlinePath" class="vtkMRNavCenterlinePath" label="MRNav Centerline Path">
      <Documentation
        long_help="One path of a centerline made by another tool (VMTK, SimVascular, 3D Slicer), in patient LPS mm, as MRNav plans on it."
        short_help="Choose and assemble one path of a centerline file.">
        Takes centerlines as other tools write them: one polyline; several cells that share
        their first point (vmtkcenterlines: one cell per source-target path, the trunk
        repeated); or a tree of short segments (SimVascular), assembled from the common inlet
        to each outlet (the inlet of a tree is where its Path or Abscissas array is smallest,
        else its widest end). Coordinates and radii times Unit Scale are mm (10 for
        SimVascular's centimetres); Input Is RAS turns VMTK's and 3D Slicer's RAS into patient
        LPS. The output is the chosen path from its inlet, with MaximumInscribedSphereRadius,
        Abscissas computed from the points, Curvature, Torsion and the Frenet frame; its field
        data list every path's end (PathEnds, LPS mm) and length (PathLengths, mm). Connect
        MRNav Corridor Tube to it.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>A centerline: polylines with the lumen radius as point data.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="UnitScale" command="SetUnitScale" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-6" max="1e6" />
        <Documentation>The file's coordinates and radii times this are mm: 10 for centimetres (SimVascular), 1000 for metres.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="InputIsRAS" command="SetInputIsRAS" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>The file is in RAS (VMTK, 3D Slicer): x and y are negated into patient LPS.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseTargetPoint" command="SetUseTargetPoint" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Follow the path whose end is nearest the target point (else the path number).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TargetPoint" command="SetTargetPoint" number_of_elements="3" default_values="0 0 0">
        <Documentation>The target, mm after Unit Scale, in the file's frame (RAS with Input Is RAS).</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="UseTargetPoint" value="1" /></Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TargetTolerance" command="SetTargetTolerance" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>A target farther than this many lumen radii (the radius at the nearest path end) from every path end is refused, naming that end and its distance, instead of being matched to the nearest end: a target in the wrong frame or unit is caught. 0 turns the check off.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="UseTargetPoint" value="1" /></Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="PathIndex" command="SetPathIndex" number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1" max="1000" />
        <Documentation>The path by number, in the order the outlets appear in the file; -1 follows the first.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="UseTargetPoint" value="0" /></Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="MergeTolerance" command="SetMergeTolerance" number_of_elements="1" default_values="0.001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>Points closer than this (mm, after Unit Scale) are one, so that segments meet.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CurvatureWidth" command="SetCurvatureWidth" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Width (mm, after Unit Scale) of the smooth fit over arc length that gives Curvature, Torsion and the Frenet frame; the points' pchip interpolant, which is only C1, would give noise. 0: automatic, 1.5 times the path's median lumen radius and at least twice its median point spacing. Wider is smoother but flattens tight bends: by 1 % at a radius of curvature of 2 widths, 5 % at 1.2 widths. The width used is in the field data (CurvatureWidth, mm).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="RadiusArrayName" command="SetRadiusArrayName" number_of_elements="1" default_values="MaximumInscribedSphereRadius" panel_visibility="advanced">
        <Documentation>Point array holding the lumen radius (in the file's unit).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LastErrorMessage" command="GetLastErrorMessage" information_only="1" number_of_elements="1" panel_visibility="never">
        <Documentation>Why the last run failed (empty after success), for scripts.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="MRNav" icon=":/MRNav/Icons/centerline.svg" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="MRNavCorridorTube" class="vtkMRNavCorridorTube" label="MRNav Corridor Tube">
      <Documentation
        long_help="The virtual fixture: the corridor the sphere's centre must stay in so that the sphere never touches the wall."
        short_help="Virtual-fixture corridor around a centerline.">
        Corridor radius = lumen radius (the centerline's MaximumInscribedSphereRadius) minus
        the sphere's radius minus a safety margin. Output 0 is the corridor surface, a capped
        tube of that varying radius; output 1 the centerline with CorridorRadius, Clearance
        (lumen radius minus sphere radius, mm) and Navigable (0/1); output 2 the abscissa
        ranges (mm) where the corridor closes because the sphere plus margin does not fit.
      </Documentation>
      <OutputPort name="Corridor" index="0" id="port0" />
      <OutputPort name="Centerline" index="1" id="port1" />
      <OutputPort name="ClosedSegments" index="2" id="port2" />
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>A centerline with the lumen radius (mm) as point data.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="SphereRadius" command="SetSphereRadius" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0.01" max="10" />
        <Documentation>Radius of the ferromagnetic sphere, mm (the paper's 0.3 mm).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SafetyMargin" command="SetSafetyMargin" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>Distance kept from the wall on top of the sphere's radius, mm.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSides" command="SetNumberOfSides" number_of_elements="1" default_values="24" panel_visibility="advanced">
        <IntRangeDomain name="range" min="3" max="256" />
        <Documentation>Sides of the drawn corridor tube.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="RadiusArrayName" command="SetRadiusArrayName" number_of_elements="1" default_values="MaximumInscribedSphereRadius" panel_visibility="advanced">
        <Documentation>Point array of the centerline holding the lumen radius (mm).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="AbscissaArrayName" command="SetAbscissaArrayName" number_of_elements="1" default_values="Abscissas" panel_visibility="advanced">
        <Documentation>Point array holding the arc length (mm); computed from the points when absent.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LastErrorMessage" command="GetLastErrorMessage" information_only="1" number_of_elements="1">
        <Documentation>Why the last run failed (empty after success), for scripts.</Documentation>
      </StringVectorProperty>
      <Hints>
        <View type="SpreadSheetView" port="2" />
        <ShowInMenu category="MRNav" icon=":/MRNav/Icons/corridor.svg" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="MRNavVesselCenterline" class="vtkMRNavVesselCenterline" label="MRNav Vessel Centerline">
      <Documentation
        long_help="Centerline of the vessels between an injection site and one or more targets, with the lumen radius."
        short_help="Vessel centerline between injection site and targets.">
        From an MR angiogram (bright lumen; DICOM series, NIfTI or MetaImage through the MRNav
        Image Reader, so that the orientation is honoured) or a lumen surface, closed or clipped
        open at its inlet and outlets (VMTK, VaMPy, SimVascular): its open ends are capped after an
        extension of about a radius, so the radius at an opening is the vessel's, and a seed near
        an opening starts or ends its path at the opening's centre. Then multi-scale
        Frangi vesselness and an intensity threshold (automatic: Otsu on the vesselness-weighted
        histogram) give the vascular bed; the connected lumen holding the injection site is kept;
        a minimal path runs from the injection site to each target on a cost that is low deep in
        the lumen (Euclidean distance transform), is centred sub-voxel by circle fits to the wall
        and resampled by pchip. Output 0 is one polyline per target in patient LPS mm with
        MaximumInscribedSphereRadius, Abscissas, Curvature, Torsion and the Frenet frame; field
        data hold the length, tortuosity, radius range, threshold, the number of open ends found
        and of seeds moved to one, and the stage timings. Output 1 is
        the lumen surface, output 2 the label image of the lumen used.
      </Documentation>
      <OutputPort name="Centerline" index="0" id="port0" />
      <OutputPort name="LumenSurface" index="1" id="port1" />
      <OutputPort name="VesselLabel" index="2" id="port2" />
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>An MR angiogram with a bright lumen, or a lumen surface (closed, or open at its inlet and outlets).</Documentation>
      </InputProperty>

      <DoubleVectorProperty name="SourcePoint" command="SetSourcePoint" number_of_elements="3" default_values="0 0 0">
        <BoundsDomain name="range" mode="normal" default_mode="mid">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>Injection site, patient LPS mm, the frame the point handle is drawn in (whatever Use RAS says of the outputs). It may lie up to Seed Tolerance outside the lumen; near an open end of a surface it moves to the opening's centre.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Injection site (patient LPS, mm)" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="SourcePoint" />
      </PropertyGroup>
      <DoubleVectorProperty name="TargetPoint" command="SetTargetPoint" number_of_elements="3" default_values="0 0 0">
        <BoundsDomain name="range" mode="normal" default_mode="max">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>The target, patient LPS mm, the frame the point handle is drawn in.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Target (patient LPS, mm)" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="TargetPoint" />
      </PropertyGroup>
      <DoubleVectorProperty name="AdditionalTargetPoints" command="AddAdditionalTargetPoint" clean_command="RemoveAllAdditionalTargetPoints" repeat_command="1" number_of_elements_per_command="3" number_of_elements="0" panel_visibility="advanced">
        <Documentation>More targets (x y z per target, mm): one path from the injection site to each.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseRAS" command="SetUseRAS" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Outputs (centerline, lumen surface) in RAS for 3D Slicer and VMTK instead of patient LPS (DICOM, ITK). The seeds stay in patient LPS, the frame of the view and its point handles.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SeedTolerance" command="SetSeedTolerance" number_of_elements="1" default_values="3.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="50" />
        <Documentation>How far (mm) a seed may lie outside the lumen; it is moved to the nearest lumen voxel. Farther seeds are an error that says how far the lumen is.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="UseManualThreshold" command="SetUseManualThreshold" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Use the Threshold below instead of the automatic one (Otsu on the vesselness-weighted histogram).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Threshold" command="SetThreshold" number_of_elements="1" default_values="0">
        <Documentation>Lumen intensity threshold (voxels at or above it are lumen).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="UseManualThreshold" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseVesselness" command="SetUseVesselness" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Weight the automatic threshold's histogram by Frangi vesselness.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumScale" command="SetMinimumScale" number_of_elements="1" default_values="1.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.1" max="20" />
        <Documentation>Smallest Gaussian scale of the vesselness, mm (about half the smallest vessel radius of interest).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumScale" command="SetMaximumScale" number_of_elements="1" default_values="3.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.1" max="40" />
        <Documentation>Largest Gaussian scale of the vesselness, mm.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RestrictToVessel" command="SetRestrictToVessel" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Run the vesselness, the threshold, the distance map and the minimal path only in the box around the seeds' vessel (found first at the plain Otsu level: the source's lumen component, the shortest path through it to each target, widened by the lumen's section and the largest scale), not over the whole image. Off: every stage over the whole image; slower on large fields of view.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfScales" command="SetNumberOfScales" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="10" />
        <Documentation>Number of scales between the smallest and the largest (geometric spacing).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Vascular bed">
        <Property name="UseManualThreshold" />
        <Property name="Threshold" />
        <Property name="UseVesselness" />
        <Property name="MinimumScale" />
        <Property name="MaximumScale" />
        <Property name="NumberOfScales" />
        <Property name="RestrictToVessel" />
      </PropertyGroup>

      <DoubleVectorProperty name="ResampleSpacing" command="SetResampleSpacing" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.01" max="20" />
        <Documentation>Distance between centerline points along the path, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SmoothingLength" command="SetSmoothingLength" number_of_elements="1" default_values="0.75" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="20" />
        <Documentation>Gaussian smoothing of the centred path along its length (sigma, mm; 0 for none). Curvature is a second derivative: without it voxel-scale jitter of the centre points dominates the curvature.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SmoothingRadiusFraction" command="SetSmoothingRadiusFraction" number_of_elements="1" default_values="0.75" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="4" />
        <Documentation>The points' smoothing length grows to this fraction of the local lumen radius (0: Smoothing Length everywhere). The centre of a wide vessel with an irregular wall and thick slices is defined only to a fraction of its radius; without this the aorta's curvature is mostly noise. Each radius is reduced by how far its point moved, so the smoothing never widens the corridor.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CurvatureWidth" command="SetCurvatureWidth" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Width (mm) of the smooth fit over arc length that gives Curvature, Torsion and the Frenet frame; the points' pchip interpolant, which is only C1, would give noise. 0: automatic, per path, 1.5 times its median lumen radius and at least twice its median point spacing. Wider is smoother but flattens tight bends: by 1 % at a radius of curvature of 2 widths, 5 % at 1.2 widths. The width used is in the field data (CurvatureWidth, mm, one value per path).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="UnitScale" command="SetUnitScale" number_of_elements="1" default_values="1.0">
        <Documentation>Surface input only: factor from the surface's coordinates to mm (10 for centimetres).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>Surface input only: voxel size of the voxelisation, mm. 0: automatic, the lumen radius at the seeds over 6 (the smallest of the seeds'), found on a first coarse look at the surface; the size used is in the field data (VoxelSize). A finer size costs its cube in time and memory.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GenerateSurface" command="SetGenerateSurface" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Produce the lumen surface on output 1.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Output">
        <Property name="ResampleSpacing" />
        <Property name="SmoothingLength" />
        <Property name="SmoothingRadiusFraction" />
        <Property name="CurvatureWidth" />
        <Property name="UnitScale" />
        <Property name="VoxelSize" />
        <Property name="GenerateSurface" />
      </PropertyGroup>
      <StringVectorProperty name="RadiusArrayName" command="SetRadiusArrayName" number_of_elements="1" default_values="MaximumInscribedSphereRadius" panel_visibility="advanced">
        <Documentation>Name of the lumen radius (mm) array (VMTK's name by default): the radius of the largest sphere centred on the point inside the lumen, i.e. the distance to the nearest wall in 3D (the lumen isosurface at the threshold for an image, the input surface for a surface). The corridor, the cues and the simulator's wall are built from it.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="EquivalentRadiusArrayName" command="SetEquivalentRadiusArrayName" number_of_elements="1" default_values="EquivalentRadius" panel_visibility="advanced">
        <Documentation>Name of the equivalent lumen radius (mm) array: the circle fitted to the wall in the plane normal to the path. Where the lumen is not round (bifurcations, aneurysms, branch origins) it is larger than the distance to the wall; it is the radius for flow and area, not for clearance.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="AbscissaArrayName" command="SetAbscissaArrayName" number_of_elements="1" default_values="Abscissas" panel_visibility="advanced">
        <Documentation>Name of the arc length from the injection site (mm) array (VMTK's name by default).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="CurvatureArrayName" command="SetCurvatureArrayName" number_of_elements="1" default_values="Curvature" panel_visibility="advanced">
        <Documentation>Name of the curvature (1/mm) array (VMTK's name by default).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TorsionArrayName" command="SetTorsionArrayName" number_of_elements="1" default_values="Torsion" panel_visibility="advanced">
        <Documentation>Name of the torsion (1/mm) array (VMTK's name by default).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="FrenetTangentArrayName" command="SetFrenetTangentArrayName" number_of_elements="1" default_values="FrenetTangent" panel_visibility="advanced">
        <Documentation>Name of the unit tangent array (VMTK's name by default).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="FrenetNormalArrayName" command="SetFrenetNormalArrayName" number_of_elements="1" default_values="FrenetNormal" panel_visibility="advanced">
        <Documentation>Name of the unit principal normal array (VMTK's name by default).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="FrenetBinormalArrayName" command="SetFrenetBinormalArrayName" number_of_elements="1" default_values="FrenetBinormal" panel_visibility="advanced">
        <Documentation>Name of the unit binormal array (VMTK's name by default).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LastErrorMessage" command="GetLastErrorMessage" information_only="1" number_of_elements="1">
        <Documentation>Why the last run failed (empty after success), for scripts.</Documentation>
      </StringVectorProperty>
      <PropertyGroup label="Output arrays">
        <Property name="RadiusArrayName" />
        <Property name="EquivalentRadiusArrayName" />
        <Property name="AbscissaArrayName" />
        <Property name="CurvatureArrayName" />
        <Property name="TorsionArrayName" />
        <Property name="FrenetTangentArrayName" />
        <Property name="FrenetNormalArrayName" />
        <Property name="FrenetBinormalArrayName" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MRNav" icon=":/MRNav/Icons/centerline.svg" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="MRNavLumenSurface" class="vtkMRNavLumenSurface" label="MRNav Lumen Surface">
      <Documentation
        long_help="Lumen isosurface of an MR angiogram, placed in patient coordinates."
        short_help="Lumen isosurface honouring the image orientation.">
        Extracts the vessel wall as an isosurface (VTK's flying edges) of a bright-lumen
        angiogram. Unlike ParaView's Contour filter in this version, it honours the image's
        direction matrix, so the surface lines up with centerlines and seeds in patient LPS
        millimetres. By default the isovalue is half-way across the scalar range.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" />
        <Documentation>The angiogram (bright lumen).</Documentation>
      </InputProperty>
      <IntVectorProperty name="UseIsovalue" command="SetUseIsovalue" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Use the Isovalue below instead of the automatic mid-range level.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Isovalue" command="SetIsovalue" number_of_elements="1" default_values="0">
        <Documentation>Intensity of the lumen wall.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="UseIsovalue" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="MRNav" icon=":/MRNav/Icons/lumen.svg" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="sources">
    <SourceProxy name="MRNavVesselPhantom" class="vtkMRNavVesselPhantom" label="MRNav Vessel Phantom">
      <Documentation
        long_help="Synthetic MR angiogram of known geometry, with its exact centerline."
        short_help="Synthetic MR angiogram and exact centerline.">
        Builds a bright vessel (straight tube, helix, S-curve of varying radius, or
        bifurcation) on darker tissue, with partial volume at the wall, Rician noise,
        an optional smooth intensity bias, anisotropic voxels and an arbitrary direction
        matrix and origin. Output 0 is the image; output 1 the exact centerline in patient
        LPS millimetres with the lumen radius (MaximumInscribedSphereRadius, mm) and the
        abscissa (Abscissas, mm). Use it to test centerline extraction and the planning
        pipeline against a known answer.
      </Documentation>
      <OutputPort name="Image" index="0" id="port0" />
      <OutputPort name="Centerline" index="1" id="port1" />

      <IntVectorProperty name="Shape" command="SetShape" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Straight" />
          <Entry value="1" text="Helix" />
          <Entry value="2" text="S-curve" />
          <Entry value="3" text="Bifurcation" />
          <Entry value="4" text="Aneurysm" />
        </EnumerationDomain>
        <Documentation>Vessel shape: straight tube, helix around the third image axis, S-curve whose radius tapers from Radius to End Radius, a trunk that splits into two daughters (Murray's law radii), or a straight tube with a saccular aneurysm (a sphere of 1.5 times Radius whose centre lies 0.75 Radius beyond the wall, halfway along). The centerline output's radius is the inscribed sphere's: the tube's radius, also beside the aneurysm.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Dimensions" command="SetDimensions" number_of_elements="3" default_values="64 64 40">
        <IntRangeDomain name="range" min="4 4 4" />
        <Documentation>Number of voxels along the three index axes.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Spacing" command="SetSpacing" number_of_elements="3" default_values="0.5 0.5 1.2">
        <DoubleRangeDomain name="range" min="0.01 0.01 0.01" />
        <Documentation>Voxel size in mm; the third axis is the slice direction (thick slices are typical of MR angiography).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Origin" command="SetOrigin" number_of_elements="3" default_values="0 0 0">
        <Documentation>Patient LPS position (mm) of the centre of voxel (0, 0, 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Direction" command="SetDirection" number_of_elements="9" default_values="1 0 0 0 1 0 0 0 1">
        <Documentation>Row-major 3x3 direction matrix: its columns are the patient LPS directions of the index axes. Must be orthonormal.</Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="EnumerationTable" command="GetEnumerationTable" information_only="1" number_of_elements="1" panel_visibility="never">
        <Documentation>The enumerations' values, names and labels, a line "Property, value, name, label" (tab-separated) per entry: the names the command line uses.</Documentation>
      </StringVectorProperty>
      <PropertyGroup label="Geometry">
        <Property name="Shape" />
        <Property name="Dimensions" />
        <Property name="Spacing" />
        <Property name="Origin" />
        <Property name="Direction" />
      </PropertyGroup>

      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="3.0">
        <DoubleRangeDomain name="range" min="0.1" max="20" />
        <Documentation>Lumen radius at the injection end, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EndRadius" command="SetEndRadius" number_of_elements="1" default_values="1.8">
        <DoubleRangeDomain name="range" min="0.1" max="20" />
        <Documentation>Lumen radius at the far end of the S-curve, mm.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="2" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HelixRadius" command="SetHelixRadius" number_of_elements="1" default_values="8.0">
        <DoubleRangeDomain name="range" min="0.1" max="100" />
        <Documentation>Helix radius, and the lateral swing of the S-curve, mm.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="or">
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="1" />
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="2" />
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HelixPitch" command="SetHelixPitch" number_of_elements="1" default_values="20.0">
        <DoubleRangeDomain name="range" min="0.1" max="500" />
        <Documentation>Rise of the helix per turn, mm.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BranchAngle" command="SetBranchAngle" number_of_elements="1" default_values="28.6">
        <DoubleRangeDomain name="range" min="1" max="70" />
        <Documentation>Angle between each daughter branch and the trunk at the outlets, degrees.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="3" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CenterlineSpacing" command="SetCenterlineSpacing" number_of_elements="1" default_values="0.25" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="10" />
        <Documentation>Distance between samples of the exact centerline, mm.</Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Vessel">
        <Property name="Radius" />
        <Property name="EndRadius" />
        <Property name="HelixRadius" />
        <Property name="HelixPitch" />
        <Property name="BranchAngle" />
        <Property name="CenterlineSpacing" />
      </PropertyGroup>

      <DoubleVectorProperty name="LumenIntensity" command="SetLumenIntensity" number_of_elements="1" default_values="1000">
        <Documentation>Intensity of blood in the lumen (bright in contrast-enhanced or time-of-flight angiography).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TissueIntensity" command="SetTissueIntensity" number_of_elements="1" default_values="200">
        <Documentation>Intensity of the surrounding tissue; must be below the lumen intensity.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoiseSigma" command="SetNoiseSigma" number_of_elements="1" default_values="20">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Standard deviation of each Gaussian channel before the magnitude is taken (Rician noise of MR magnitude images). 0 gives a noise-free image.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BiasAmplitude" command="SetBiasAmplitude" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="0.9" />
        <Documentation>Peak relative amplitude of a smooth multiplicative intensity bias (coil sensitivity), in [0, 1).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <Documentation>Seed of the noise generator: the same seed gives the same image.</Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Image contrast">
        <Property name="LumenIntensity" />
        <Property name="TissueIntensity" />
        <Property name="NoiseSigma" />
        <Property name="BiasAmplitude" />
        <Property name="Seed" />
      </PropertyGroup>

      <StringVectorProperty name="ScalarArrayName" command="SetScalarArrayName" number_of_elements="1" default_values="MRAngiogram" panel_visibility="advanced">
        <Documentation>Name of the image scalars.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="RadiusArrayName" command="SetRadiusArrayName" number_of_elements="1" default_values="MaximumInscribedSphereRadius" panel_visibility="advanced">
        <Documentation>Name of the centerline's lumen radius array (mm), VMTK's name by default.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="AbscissaArrayName" command="SetAbscissaArrayName" number_of_elements="1" default_values="Abscissas" panel_visibility="advanced">
        <Documentation>Name of the centerline's arc-length array (mm), VMTK's name by default.</Documentation>
      </StringVectorProperty>

      <PropertyGroup label="Output arrays">
        <Property name="ScalarArrayName" />
        <Property name="RadiusArrayName" />
        <Property name="AbscissaArrayName" />
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="MRNav" icon=":/MRNav/Icons/phantom.svg" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
