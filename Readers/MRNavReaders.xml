<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="MRNavImageReader" class="vtkMRNavImageReader" label="MRNav Image Reader">
      <Documentation
        long_help="Reads MetaImage and NIfTI volumes with their orientation, in patient LPS mm."
        short_help="Orientation-aware MR image reader.">
        Reads .mha/.mhd (MetaImage, with TransformMatrix and Offset) and .nii/.nii.gz
        (NIfTI, sform or else qform, converted from RAS to LPS) into an image whose origin
        and direction matrix place every voxel in patient LPS millimetres. ParaView's
        stock MetaImage reader drops the orientation and no stock NIfTI reader is
        registered; choose this reader for MR angiograms.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" animateable="0" number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The image file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="mha mhd nii nii.gz" file_description="MR image with orientation (MRNav)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
