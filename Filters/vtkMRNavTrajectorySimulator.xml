<ServerManagerConfiguration>
  <ProxyGroup name="filters">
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
        
        <Documentation>Blood dynamic viscosity, mPa·s: the Newtonian blood's, and the controller's model of shear-thinning blood.</Documentation>
        
      </DoubleVectorProperty>
      <IntVectorProperty name="BloodModel" command="SetBloodModel" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum"><Entry value="0" text="Newtonian" /><Entry value="1" text="Carreau-Yasuda" /></EnumerationDomain>
        <Documentation>The simulated blood. Newtonian: the viscosity above throughout. Carreau-Yasuda: shear-thinning (Cho and Kensey: 56 mPa·s at rest, 6.0 at 33 1/s, 4.0 at 333 1/s, 3.45 at high shear), the drag's viscosity following the shear rate the sphere sees at each sample (the flow profile's across its diameter and its own slip's); the controller still plans with the viscosity above, so the difference is a model error the verdict judges.</Documentation>
      </IntVectorProperty>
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
      <DoubleVectorProperty name="WallFriction" command="SetWallFriction" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="2" />
        <Documentation>A sphere on the wall (gravity pins it to the floor of the lumen) slides against Coulomb friction of this coefficient (0.1–0.3) and the lubrication drag of the film under it (Goldman, Cox and Brenner: 3.4 times the drag for a film of 1 % of the radius). 0: frictionless contact.</Documentation>
      </DoubleVectorProperty>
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
        <Documentation>Fraction of each interleave period in which the propulsion gradients are on; the rest, with no propulsion gradient, images the sphere (the tracked position is the one imaged there). The plant is pushed in the propulsion windows only, switched in and out by ramps that the slew, dB/dt, PNS and RMS checks judge; the controller plans with the mean force, so the command is divided by the duty cycle, within G_max. 1: continuous propulsion, the positions from a tracker outside the gradients.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GradientNonlinearity" command="SetGradientNonlinearity" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="-0.99" max="1" />
        <Documentation>The coils' gradient off isocentre, a radial model: at a distance r from the isocentre the gradient played is the command times 1 + K (r / 20 cm)^2, so K is the relative error at 20 cm (more than 0.1 on clinical coils). The simulated sphere feels it; the controller assumes linear coils, so it is a model error the verdict must hold against. 0: linear coils.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Isocentre" command="SetIsocentre" number_of_elements="3" default_values="0 0 0" panel_visibility="advanced">
        <Documentation>Where the coils' gradient is exact, mm in patient LPS. DICOM's patient coordinates have their origin at the isocentre on most scanners, so the default suits images straight from the scanner.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="InterleavePeriod" command="SetInterleavePeriod" number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0.001" max="1" />
        <Documentation>The interleave period, s: a propulsion window of duty cycle times the period, then the imaging window. The gradient update period must be a whole number of interleave periods.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumImagingFraction" command="SetMinimumImagingFraction" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.99" />
        <Documentation>The least share of each interleave period kept for imaging when the duty cycle is below 1: a duty cycle above one minus it is refused, and the suggestion search does not go above it.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StartOffset" command="SetStartOffset" number_of_elements="3" default_values="0 0 0" panel_visibility="advanced">
        <Documentation>The sphere starts this far from the path's first point, mm in patient LPS (a test of the controller's correction).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CurvatureWidth" command="SetCurvatureWidth" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Width of the C2 fit of the centerline that curvature is taken from (the setpoint's slow-down in bends, the time series and the report), mm. 0: automatic, comparable to the lumen radius.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DisturbanceObserverGain" command="SetDisturbanceObserverGain" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>The disturbance observer's gain per sample, 0 to 1; 0: off. The velocity the controller's own prediction of the sphere does not explain is a force the model lacks (a magnetisation or gradient error, more drag); low-passed with this gain, the controller answers it with the force that cancels it. Measured on a straight gravity hold with 3 % less magnetisation than assumed: the sag 2.57 mm without, 0.69 mm at 0.8; tracking noise 0.05 mm raises the nominal RMS deviation from 0.027 to 0.046 mm at 0.5.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="Mismatch" command="SetMismatch" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>What the plant knows and the controller does not (PHYSICS.md, model error): NAME=VALUE terms separated by commas, magnetisation, drag, sphere-radius, flow-amplitude and gradient as relative changes (-3% or -0.03), flow-phase in s; empty or none: the nominal plant. The controller, the setpoint and the corridor stay nominal.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="EnsembleMembers" command="SetEnsembleMembers" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Plant members the plan is judged over besides its nominal run, each drawn uniformly from the uncertainty set with its own tracking-noise seed; the verdict is safe (every member succeeds), marginal (the nominal run succeeds, some member fails) or unsafe, with the success probability and its Wilson 95 % interval and the worst member. 0: the nominal run alone.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="Uncertainty" command="SetUncertainty" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>The members' spreads, NAME=SPREAD terms over the default set (magnetisation 5%, drag 20%, sphere-radius 5%, flow-amplitude 20%, flow-phase 0.05 s, gradient 5%); empty: that set.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="EnsembleShare" command="SetEnsembleShare" number_of_elements="1" default_values="0" panel_visibility="never">
        <IntRangeDomain name="range" min="0" />
        <Documentation>With Ensemble Shares above 1, judge only the members k with k mod Ensemble Shares equal to this (one MPI rank's share, mrnav plan --np N): they are listed in the field data (EnsembleMember...), with no verdict.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EnsembleShares" command="SetEnsembleShares" number_of_elements="1" default_values="1" panel_visibility="never">
        <IntRangeDomain name="range" min="1" />
        <Documentation>The number of shares the members are split into; 1: all members here.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EnsembleThreads" command="SetEnsembleThreads" number_of_elements="1" default_values="0" panel_visibility="never">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Threads the members run on; 0: every core. Several MPI ranks on one machine share its cores.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="EnsembleOutcomes" command="SetEnsembleOutcomes" number_of_elements="1" default_values="" panel_visibility="never">
        <Documentation>Every member's judgement made elsewhere (the ranks' shares merged), as a JSON array of {"member", "succeeded", "max_deviation_mm", "at_mm", "reason" and optionally "mismatch", checked against this ensemble's plant}: the verdict is given from them instead of running the members here. Empty: the members run here.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="SuggestChanges" command="SetSuggestChanges" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>When the plan is not safe, find the smallest single change that makes it safe (G_max, sphere radius, Tp, flow rate, duty cycle, disturbance observer gain), each by bisection with the simulation itself (with Ensemble Members set, judged over every member), and show it in the Plan panel and the report. Each suggestion costs several runs.</Documentation>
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
      <DoubleVectorProperty name="KalmanForceUncertainty" command="SetKalmanForceUncertainty" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="50" />
        <Documentation>Kalman filter: the relative error of the magnetic force (the sphere's moment times the gradient) it allows for, one sigma, %. 0: the force model is trusted. The velocity bias then starts with that share of the velocity the command's force makes, and follows the command as it changes. With the model-error set's 4.1 % (magnetisation and gradient each within +-5 %) a plant 3 % weaker than the model, held against gravity, gives innovations the size the filter expects (mean normalised innovation squared 2.4 for 3; 8.3 with 0).</Documentation>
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
        <Property name="FlowProfile" /><Property name="FlowRate" /><Property name="HeartRate" /><Property name="FlowPeriod" /><Property name="FlowWithTravel" /><Property name="RadialProfile" /><Property name="BloodDensity" /><Property name="BloodViscosity" /><Property name="BloodModel" />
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
        <Property name="DragLaw" /><Property name="WallEffect" /><Property name="WallFriction" /><Property name="Gravity" /><Property name="GravityDirection" /><Property name="B0" />
      </PropertyGroup>
      <PropertyGroup label="Scanner and tracking">
        <Property name="MaximumGradient" /><Property name="MaximumSlewRate" /><Property name="PatientPosition" /><Property name="DutyCycle" /><Property name="InterleavePeriod" /><Property name="MinimumImagingFraction" /><Property name="GradientNonlinearity" /><Property name="Isocentre" /><Property name="MaximumRmsFraction" /><Property name="RmsWindow" /><Property name="SafetyMargin" /><Property name="TrackingNoise" /><Property name="TrackingLatency" /><Property name="Seed" /><Property name="TrackingFilter" /><Property name="KalmanProcessNoise" /><Property name="KalmanMeasurementNoise" /><Property name="KalmanForceUncertainty" /><Property name="SuggestChanges" /><Property name="DisturbanceObserverGain" /><Property name="Mismatch" /><Property name="EnsembleMembers" /><Property name="Uncertainty" />
      </PropertyGroup>
      <PropertyGroup label="Navigator (wall clock)">
        
      </PropertyGroup>
      <Hints>
        <View type="XYChartView" port="1" />
        <ShowInMenu category="MRNav" icon=":/MRNav/Icons/simulator.svg" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
