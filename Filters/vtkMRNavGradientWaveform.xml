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
  </ProxyGroup>
</ServerManagerConfiguration>
