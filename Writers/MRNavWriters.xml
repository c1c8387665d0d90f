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
  </ProxyGroup>
</ServerManagerConfiguration>
