<ServerManagerConfiguration>
  <ProxyGroup name="filters">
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
      <StringVectorProperty name="CorridorRadiusArrayName" command="SetCorridorRadiusArrayName" number_of_elements="1" default_values="CorridorRadius" panel_visibility="advanced">
        <Documentation>Name of the corridor radius (mm) array of the centerline (output 1) and of the corridor surface (output 0): lumen radius minus sphere radius minus safety margin, never below 0.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ClearanceArrayName" command="SetClearanceArrayName" number_of_elements="1" default_values="Clearance" panel_visibility="advanced">
        <Documentation>Name of the clearance (mm) array of the centerline (output 1): lumen radius minus sphere radius.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="NavigableArrayName" command="SetNavigableArrayName" number_of_elements="1" default_values="Navigable" panel_visibility="advanced">
        <Documentation>Name of the centerline's (output 1) 0/1 array: 1 where the sphere plus the safety margin fits.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LastErrorMessage" command="GetLastErrorMessage" information_only="1" number_of_elements="1">
        <Documentation>Why the last run failed (empty after success), for scripts.</Documentation>
      </StringVectorProperty>
      <Hints>
        <View type="SpreadSheetView" port="2" />
        <ShowInMenu category="MRNav" icon=":/MRNav/Icons/corridor.svg" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
