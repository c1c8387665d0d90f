<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MRNavVesselRoutes" class="vtkMRNavVesselRoutes" label="MRNav Vessel Routes">
      <Documentation
        long_help="The routes a sphere can take through a vessel network from the injection site to a target, cheapest first, each ready for the plan chain."
        short_help="Ranked routes through a vessel network to a target.">
        Takes MRNav Vessel Network's output. The source and the target are the network's
        junctions or ends nearest Source Point and Target Point. Up to Number Of Routes loopless
        routes between them (Yen's k shortest paths), ranked by a cost that weighs each branch's
        length by the gradient it needs to hold the sphere at Base Speed against its flow and
        gravity and by its bends, doubles it against the flow, and adds each junction's steering
        demand (the lateral gradient that takes the sphere into the chosen daughter before the
        carina against the blood turning away). A branch without room for the sphere and the
        Safety Margin is never taken. Output: one polyline per route with
        MaximumInscribedSphereRadius, Abscissas and FlowShare (the branch's share of the inlet's
        flow, signed along the route; the simulator scales the flow by it); cell data RouteRank,
        Cost, Length, MinClearance, MaxCurvature, AgainstFlowLength, MaxRequiredGradient,
        WorstJunctionMargin, Steerable and RouteTarget; field data RouteBranches, RouteJunctions
        (JSON) and RouteTable (JSON: every route found, whatever Chosen Route, as the MRNav Plan
        panel's Routes page lists them).
        Set Chosen Route to one of them and feed it to MRNav Centerline Path, the corridor and
        the simulator.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>MRNav Vessel Network's output: a branch per polyline with FlowRate.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="SourcePoint" command="SetSourcePoint" number_of_elements="3" default_values="0 0 0">
        <BoundsDomain name="range" mode="normal" default_mode="min">
          <RequiredProperties><Property function="Input" name="Input" /></RequiredProperties>
        </BoundsDomain>
        <Documentation>The injection site, patient LPS mm: the network's nearest junction or end.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Injection site (patient LPS, mm)" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="SourcePoint" />
      </PropertyGroup>
      <DoubleVectorProperty name="TargetPoint" command="SetTargetPoint" number_of_elements="3" default_values="0 0 0">
        <BoundsDomain name="range" mode="normal" default_mode="max">
          <RequiredProperties><Property function="Input" name="Input" /></RequiredProperties>
        </BoundsDomain>
        <Documentation>The target, patient LPS mm: the network's nearest junction or end. Drag its handle and Apply: the routes are searched again.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Target (patient LPS, mm)" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="TargetPoint" />
      </PropertyGroup>
      <DoubleVectorProperty name="SnapTolerance" command="SetSnapTolerance" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>A source or target farther than this (mm) from every junction and end is refused.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TargetRadius" command="SetTargetRadius" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>0: the target is the network's junction or end nearest Target Point. R &gt; 0 (mm): every end of the network within R of Target Point is a target (a territory reached by any of its branches); the routes are the cheapest to any of them, and each route's RouteTarget names its end.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfRoutes" command="SetNumberOfRoutes" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="1" max="100" />
        <Documentation>Routes at most, cheapest first.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ChosenRoute" command="SetChosenRoute" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="100" />
        <Documentation>0: every route found (colour them by RouteRank, read their measures in a spreadsheet view); N: route N alone, to feed MRNav Centerline Path, the corridor and the simulator (its FlowShare gives each branch its own flow).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Preset" command="SetPreset" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum"><Entry value="0" text="paper" /><Entry value="1" text="physical" /></EnumerationDomain>
        <Documentation>The model the demands are judged with, as the simulator's Preset.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SphereRadius" command="SetSphereRadius" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0.01" max="10" />
        <Documentation>Sphere radius, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Magnetisation" command="SetMagnetisation" number_of_elements="1" default_values="1949600" panel_visibility="advanced">
        <Documentation>Saturation magnetisation of the sphere, A/m.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SphereDensity" command="SetSphereDensity" number_of_elements="1" default_values="8120" panel_visibility="advanced">
        <Documentation>Sphere density, kg/m³.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BaseSpeed" command="SetBaseSpeed" number_of_elements="1" default_values="10" panel_visibility="advanced">
        <Documentation>The travel speed V0 the sphere is held at, mm/s.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumGradient" command="SetMaximumGradient" number_of_elements="1" default_values="40">
        <DoubleRangeDomain name="range" min="0.1" max="1000" />
        <Documentation>Scanner's maximum gradient per axis, mT/m: each junction's steering margin is against it.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SafetyMargin" command="SetSafetyMargin" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>Distance kept from the wall beyond the sphere's radius, mm: a branch narrower is impassable.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Gravity" command="SetGravity" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <EnumerationDomain name="enum"><Entry value="-1" text="preset" /><Entry value="0" text="off" /><Entry value="1" text="on" /></EnumerationDomain>
        <Documentation>Gravity and buoyancy: as the preset, off or on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="GravityDirection" command="SetGravityDirection" number_of_elements="3" default_values="0 0 0" panel_visibility="advanced">
        <Documentation>Direction of gravity in patient LPS. (0, 0, 0): from the patient position.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PatientPosition" command="SetPatientPosition" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum"><Entry value="0" text="HFS" /><Entry value="1" text="HFP" /><Entry value="2" text="FFS" /><Entry value="3" text="FFP" /><Entry value="4" text="HFDL" /><Entry value="5" text="HFDR" /><Entry value="6" text="FFDL" /><Entry value="7" text="FFDR" /></EnumerationDomain>
        <Documentation>How the patient lies in the bore: the direction of gravity when Gravity Direction is (0, 0, 0).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="LastErrorMessage" command="GetLastErrorMessage" information_only="1" number_of_elements="1" panel_visibility="never">
        <Documentation>Why the last run failed (empty after success), for scripts.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="EnumerationTable" command="GetEnumerationTable" information_only="1" number_of_elements="1" panel_visibility="never">
        <Documentation>The enumerations' names and labels, one line each.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="MRNav" icon=":/MRNav/Icons/centerline.svg" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
