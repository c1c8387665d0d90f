<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="MRNavImageReader" class="vtkMRNavImageReader" label="MRNav Image Reader">
      <Documentation
        long_help="Reads MetaImage and NIfTI volumes and DICOM series with their orientation, in patient LPS mm."
        short_help="Orientation-aware MR image reader.">
        Reads .mha/.mhd (MetaImage, with TransformMatrix and Offset) and .nii/.nii.gz
        (NIfTI, sform or else qform, converted from RAS to LPS) into an image whose origin
        and direction matrix place every voxel in patient LPS millimetres. ParaView's
        stock MetaImage reader drops the orientation and no stock NIfTI reader is
        registered; choose this reader for MR angiograms. FileName may also be a VTK
        image (.vti, or a legacy .vtk with structured points), a folder, read as one DICOM
        series (see MRNav DICOM Series Reader), or one DICOM file, read as a single
        oriented slice. Corrupt files are refused with an error that names the file and
        the numbers, and give no image: a header that is malformed or asks for absurd
        sizes, a file that holds fewer voxel bytes than its header announces (a file cut
        short), compressed data (MetaImage CompressedData, .nii.gz) that do not inflate to
        them, a NIfTI vox_offset inside the header, or a VTK file whose arrays do not
        hold one value per voxel.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" animateable="0" number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The image file, or a folder holding one DICOM series.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LastErrorMessage" command="GetLastErrorMessage" information_only="1" number_of_elements="1">
        <Documentation>Why the last read failed (empty after success), naming the file and the numbers, for scripts.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="mha mhd nii nii.gz" file_description="MR image with orientation (MRNav)" />
      </Hints>
    </SourceProxy>
    <!-- The same reader for DICOM folders. UseDirectoryName makes ParaView's
         File > Open hand the reader the folder of the chosen .dcm file, and
         gives the Properties panel a folder chooser; it cannot go on
         MRNavImageReader, whose .mha/.nii files would be replaced by their
         folder as well. -->
    <SourceProxy name="MRNavDICOMSeriesReader" class="vtkMRNavImageReader" label="MRNav DICOM Series Reader">
      <Documentation
        long_help="Reads a folder of DICOM slices as one volume with its orientation, in patient LPS mm."
        short_help="Orientation-aware DICOM series reader.">
        Reads the DICOM files of a folder as one MR series (other files are skipped).
        ParaView's stock DICOM reader drops ImageOrientationPatient; this one keeps it.
        Slices are stacked by their ImagePositionPatient along the slice normal, not by
        file name or InstanceNumber; the slice spacing is the median distance between
        neighbouring slices (with a warning when they differ by more than 1 %). Voxel (i, j, k)
        is DICOM pixel (column i, row j) of the k-th slice: the origin is the first slice's
        ImagePositionPatient, the direction matrix has the row direction, the column
        direction (the two triples of ImageOrientationPatient) and their cross product as
        columns, and the spacing is (PixelSpacing[1], PixelSpacing[0], slice spacing).
        A folder with no DICOM image, or with slices of differing size, orientation or
        pixel spacing, two slices at one position (two series in one folder), a slice
        file cut short, a missing slice (neighbours more than 1.5 times the median
        spacing apart) or unevenly spaced slices (a gap more than 10 % off the median),
        is an error, with the files and the distances in the message. Only uncompressed transfer syntaxes are decoded. In the GUI, choose
        File > Open, pick any slice (.dcm) of the series and this reader; the whole folder
        is read. In Python: MRNavDICOMSeriesReader(FileName='/path/to/series/folder').
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" animateable="0" number_of_elements="1" panel_visibility="default">
        <FileListDomain name="files" />
        <Documentation>The folder holding the DICOM series.</Documentation>
        <Hints>
          <UseDirectoryName />
        </Hints>
      </StringVectorProperty>
      <StringVectorProperty name="LastErrorMessage" command="GetLastErrorMessage" information_only="1" number_of_elements="1">
        <Documentation>Why the last read failed (empty after success), naming the file and the numbers, for scripts.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="dcm DCM" file_description="DICOM series folder with orientation (MRNav)" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="MRNavTubeTreeReader" class="vtkMRNavTubeTreeReader" label="MRNav Tube Tree Reader">
      <Documentation
        long_help="Reads a TubeTK vessel tree (.tre) as centerline polylines with their radii."
        short_help="TubeTK vessel tree reader (.tre).">
        Reads a TubeTK / ITK spatial-object vessel tree: one polyline per tube in world
        (patient LPS) mm, each point's radius as MaximumInscribedSphereRadius, cell data
        TubeId and ParentTubeId. The columns of a tube's points are named by its PointDim
        (x, y, z and r are needed); ElementSpacing, TransformMatrix and Offset take object
        space to the world. A child tube starts near its parent: MRNav Vessel Network joins
        them into one network with the flow in every branch.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" animateable="0" number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The .tre file.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LastErrorMessage" command="GetLastErrorMessage" information_only="1" number_of_elements="1" panel_visibility="never">
        <Documentation>Why the last read failed, naming the line at fault (empty after success).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="tre" file_description="TubeTK vessel tree" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="MRNavFlowWaveformReader" class="vtkMRNavFlowWaveformReader" label="MRNav Flow Waveform Reader">
      <Documentation
        long_help="Reads a flow-rate waveform (time and flow columns) into a table with Time (s) and Flow (ml/s)."
        short_help="Flow waveform reader (time, flow in ml/s).">
        Reads a blood flow-rate waveform from a text file with a time column and a flow
        column, such as SimVascular's .flow (s, cm3/s), openBF's .dat (s, m3/s) or a
        normalised Q/Qmean file, and converts it once to MRNav's units: a table with the
        columns Time (s) and Flow (ml/s = cm3/s), shown as a line chart. Lines starting
        with '#' (and anything after a '#') and blank lines are skipped, and so is a first
        row that is not numeric (a header row). Other columns are ignored. The field data
        record what was read: FileName, SourceFlowUnit, SourceHeader, NumberOfSamples,
        Period (s), MeanFlow, MinimumFlow and MaximumFlow (ml/s; the mean is the trapezoid
        mean over the samples) and SourceMeanValue (the same mean in the file's own unit).
        Fewer than two numeric rows, a non-numeric value after the header, NaN or infinite
        values, time that does not strictly increase, or a column index beyond a row's
        columns is an error, with a message naming the line, and no output. The table
        feeds MRNav Trajectory Simulator's flow waveform input.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" animateable="0" number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The waveform file (.csv, .flow, .dat or any delimited text).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LastErrorMessage" command="GetLastErrorMessage" information_only="1" number_of_elements="1">
        <Documentation>Why the last read failed, naming the line at fault (empty after success), for scripts.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="DelimiterMode" command="SetDelimiterMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto" />
          <Entry value="1" text="Whitespace" />
          <Entry value="2" text="Comma" />
          <Entry value="3" text="Semicolon" />
        </EnumerationDomain>
        <Documentation>
          How the fields of a line are separated. Auto uses ';' if the first data line
          holds one, else ',' if it holds one, else runs of blanks and tabs. Blanks around
          comma or semicolon separated fields are ignored; the decimal mark is always '.'.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TimeColumn" command="SetTimeColumn" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Index of the time column, counted from 0.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FlowColumn" command="SetFlowColumn" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0" />
        <Documentation>Index of the flow column, counted from 0.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimeScale" command="SetTimeScale" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Factor from the file's time unit to seconds: 1 for s, 0.001 for ms. Must be
          positive.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FlowUnit" command="SetFlowUnit" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="m3/s" />
          <Entry value="1" text="ml/s" />
          <Entry value="2" text="l/min" />
          <Entry value="3" text="normalised" />
        </EnumerationDomain>
        <Documentation>
          The unit of the flow column: m3/s (multiplied by 1e6), ml/s = cm3/s (as is),
          l/min (multiplied by 1000/60), or normalised, a waveform divided by its mean,
          which is multiplied by Mean Flow.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MeanFlow" command="SetMeanFlow" number_of_elements="1" default_values="6.5">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Mean flow (ml/s) that a normalised waveform is scaled to: Flow = Q/Qmean x Mean
          Flow. Used only when Flow Unit is normalised, and then must be positive. The
          default, 6.5 ml/s, is typical of a common carotid artery (415 ml/min); a common
          femoral artery carries about 6 ml/s.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowUnit" value="3" />
        </Hints>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="csv flow dat" file_description="Flow waveform, time and flow columns (MRNav)" />
        <!-- A vtkTable would open in a spreadsheet view; the waveform is a line chart.
             The "Time" column is one of the names ParaView's chart representation takes
             for the X axis. -->
        <View type="XYChartView" />
      </Hints>
      <StringVectorProperty name="EnumerationTable" command="GetEnumerationTable" information_only="1" number_of_elements="1" panel_visibility="never">
        <Documentation>The enumerations' values, names and labels, a line "Property, value, name, label" (tab-separated) per entry.</Documentation>
      </StringVectorProperty>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
