<ServerManagerConfiguration>
  <ProxyGroup name="filters">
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
        <Documentation>Point array holding the lumen radius (in the file's unit); the output's radius (mm) has the same name.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="EquivalentRadiusArrayName" command="SetEquivalentRadiusArrayName" number_of_elements="1" default_values="EquivalentRadius" panel_visibility="advanced">
        <Documentation>Point array holding the lumen's area-equivalent radius (MRNav Vessel Centerline's, in the file's unit), for the flow; when the input has it, the output carries it (mm, never below the lumen radius) under the same name.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="AbscissaArrayName" command="SetAbscissaArrayName" number_of_elements="1" default_values="Abscissas" panel_visibility="advanced">
        <Documentation>Name of the output's arc length from the inlet (mm) array (VMTK's name by default), computed from the points. A tree's inlet is told by the input's Path or Abscissas array, the names SimVascular and VMTK write.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="CurvatureArrayName" command="SetCurvatureArrayName" number_of_elements="1" default_values="Curvature" panel_visibility="advanced">
        <Documentation>Name of the output's curvature (1/mm) array (VMTK's name by default).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TorsionArrayName" command="SetTorsionArrayName" number_of_elements="1" default_values="Torsion" panel_visibility="advanced">
        <Documentation>Name of the output's torsion (1/mm) array (VMTK's name by default).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="FrenetTangentArrayName" command="SetFrenetTangentArrayName" number_of_elements="1" default_values="FrenetTangent" panel_visibility="advanced">
        <Documentation>Name of the output's unit tangent array (VMTK's name by default).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="FrenetNormalArrayName" command="SetFrenetNormalArrayName" number_of_elements="1" default_values="FrenetNormal" panel_visibility="advanced">
        <Documentation>Name of the output's unit principal normal array (VMTK's name by default).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="FrenetBinormalArrayName" command="SetFrenetBinormalArrayName" number_of_elements="1" default_values="FrenetBinormal" panel_visibility="advanced">
        <Documentation>Name of the output's unit binormal array (VMTK's name by default).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="PathEndsArrayName" command="SetPathEndsArrayName" number_of_elements="1" default_values="PathEnds" panel_visibility="advanced">
        <Documentation>Name of the field data array of every path's end (LPS mm), one tuple per path in the order of Path Index.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="PathLengthsArrayName" command="SetPathLengthsArrayName" number_of_elements="1" default_values="PathLengths" panel_visibility="advanced">
        <Documentation>Name of the field data array of every path's length (mm), one value per path in the order of Path Index.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LastErrorMessage" command="GetLastErrorMessage" information_only="1" number_of_elements="1" panel_visibility="never">
        <Documentation>Why the last run failed (empty after success), for scripts.</Documentation>
      </StringVectorProperty>
      <PropertyGroup label="Arrays">
        <Property name="RadiusArrayName" />
        <Property name="EquivalentRadiusArrayName" />
        <Property name="AbscissaArrayName" />
        <Property name="CurvatureArrayName" />
        <Property name="TorsionArrayName" />
        <Property name="FrenetTangentArrayName" />
        <Property name="FrenetNormalArrayName" />
        <Property name="FrenetBinormalArrayName" />
        <Property name="PathEndsArrayName" />
        <Property name="PathLengthsArrayName" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MRNav" icon=":/MRNav/Icons/centerline.svg" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
