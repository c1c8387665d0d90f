<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="MRNavImageWriter" class="vtkMRNavImageWriter" label="MRNav Image Writer">
      <Documentation
        long_help="Writes an image as MetaImage or NIfTI with its orientation."
        short_help="Orientation-preserving image writer.">
        Writes .mha (MetaImage with Offset and TransformMatrix, LPS mm) or .nii/.nii.gz
        (NIfTI with qform and sform, RAS mm), so that the file opens with the same patient
        geometry in ITK-based tools, 3D Slicer and the MRNav Image Reader. The file is
        written under a temporary name and renamed when complete.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>The image to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" panel_visibility="never">
        <Documentation>The file to write; the extension picks the format.</Documentation>
      </StringVectorProperty>
      <Hints>
        <WriterFactory extensions="mha nii nii.gz" file_description="MR image with orientation (MRNav)" />
      </Hints>
    </WriterProxy>
    <WriterProxy name="MRNavGradientWaveformWriter" class="vtkMRNavGradientWaveformWriter" label="MRNav Gradient Waveform Writer">
      <Documentation
        long_help="Exports the coil waveform as Pulseq 1.4.1 (.seq) or CSV, behind a safety interlock."
        short_help="Pulseq / CSV gradient export with safety interlock.">
        Writes output 0 of MRNav Gradient Waveform, ramped from and to zero at the slew limit
        where needed. A .seq file is a Pulseq 1.4.1 sequence for the scanner's interpreter:
        amplitudes in Hz/m, one block per linear piece with extended-trapezoid gradient events,
        the raster times in [DEFINITIONS] and an MD5 [SIGNATURE]. Any other name gives CSV:
        time_s and gx/gy/gz in mT/m at each breakpoint, linear in between, then the constant
        columns frame and patient_position. The axes are the scanner's (Pulseq's x, y, z) for
        the patient position the waveform records, which the .seq file's [DEFINITIONS] state
        (PatientPosition, MRNavGradientFrame). Before writing, the
        plan is judged by MRNav's one safety verdict with the limits the waveform filter used
        (G_max, slew and the moving-window RMS per axis, PNS by the IEC hyperbolic law and the
        nerve-response model)
        and the simulated run (reaching the target, corridor exits, commands clamped at G_max);
        if it is not safe nothing is written and the error lists every reason, unless Override
        Safety Interlock is on, which a .seq file then records.
        The file is written under a temporary name and renamed when complete.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable" />
        </DataTypeDomain>
        <Documentation>Output 0 of MRNav Gradient Waveform.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" panel_visibility="never">
        <Documentation>The file to write: .seq for Pulseq, .csv for CSV.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="OverrideSafetyInterlock" command="SetOverrideSafetyInterlock" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Writes the waveform of a plan that is not safe. The Pulseq file records the override and every reason.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="LastErrorMessage" command="GetLastErrorMessage" information_only="1" panel_visibility="never">
        <Documentation>Why the last write failed (the interlock's violations among them); empty after success.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="RefusedBySafetyInterlock" command="GetRefusedBySafetyInterlock" information_only="1" panel_visibility="never">
        <Documentation>1 when the last write was refused by the safety interlock (nothing was written).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Safety interlock">
        <Property name="OverrideSafetyInterlock" />
      </PropertyGroup>
      <Hints>
        <WriterFactory extensions="seq csv" file_description="Gradient waveform, Pulseq or CSV (MRNav)" />
      </Hints>
    </WriterProxy>
    <WriterProxy name="MRNavReportWriter" class="vtkMRNavReportWriter" label="MRNav Report Writer">
      <Documentation
        long_help="Writes the plan report (report.json) from MRNav Gradient Waveform output 0."
        short_help="Plan report as JSON.">
        Writes report.json in the schema of the MRNav command line: version, preset, inputs
        (every parameter of the simulation, with units in the key names), path (length,
        maximum curvature, minimum vessel and corridor radius), outcome, gradients (maxima per
        scanner axis, slew, dB/dt, PNS, moving-window RMS, the frame and patient position),
        limits, the feasibility verdict, the cues and the simulator's suggestions. It reads all of
        it from the field data of MRNav Gradient Waveform output 0. The file is written under a
        temporary name and renamed when complete.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable" />
        </DataTypeDomain>
        <Documentation>Output 0 of MRNav Gradient Waveform.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" panel_visibility="never">
        <Documentation>The .json file to write.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="InputsJson" command="SetInputsJson" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>A JSON object merged into "inputs" (e.g. the image file and the seeds); empty for none.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TimingJson" command="SetTimingJson" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>A JSON object of stage timings in ms, written as "timing_ms"; empty for none.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LastErrorMessage" command="GetLastErrorMessage" information_only="1" panel_visibility="never">
        <Documentation>Why the last write failed; empty after success.</Documentation>
      </StringVectorProperty>
      <Hints>
        <WriterFactory extensions="json" file_description="Navigation plan report (MRNav)" />
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
