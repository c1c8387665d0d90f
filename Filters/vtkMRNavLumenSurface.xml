<ServerManagerConfiguration>
  <ProxyGroup name="filters">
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
</ServerManagerConfiguration>
