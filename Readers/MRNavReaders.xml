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
        registered; choose this reader for MR angiograms. FileName may also be a folder,
        read as one DICOM series (see MRNav DICOM Series Reader), or one DICOM file,
        read as a single oriented slice.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" animateable="0" number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The image file, or a folder holding one DICOM series.</Documentation>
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
        neighbouring slices (with a warning when they are unevenly spaced). Voxel (i, j, k)
        is DICOM pixel (column i, row j) of the k-th slice: the origin is the first slice's
        ImagePositionPatient, the direction matrix has the row direction, the column
        direction (the two triples of ImageOrientationPatient) and their cross product as
        columns, and the spacing is (PixelSpacing[1], PixelSpacing[0], slice spacing).
        A folder with no DICOM image, or with slices of differing size, orientation or
        pixel spacing, or two slices at one position (two series in one folder), is an
        error. Only uncompressed transfer syntaxes are decoded. In the GUI, choose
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
      <Hints>
        <ReaderFactory extensions="dcm DCM" file_description="DICOM series folder with orientation (MRNav)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
