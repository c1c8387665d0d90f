<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MRNavVesselNetwork" class="vtkMRNavVesselNetwork" label="MRNav Vessel Network">
      <Documentation
        long_help="The whole vessel network of a centerline file: one branch per vessel between junctions, junctions shared, and the mean flow in every branch."
        short_help="The vessel network of a centerline, with the flow in each branch.">
        Takes centerline polylines as other tools write them, with MaximumInscribedSphereRadius:
        VMTK's network extraction (one cell per branch, junction points not shared, merged
        within Merge Tolerance), vmtkcenterlines' source-target paths, their tracts from
        vmtkbranchextractor (cell data CenterlineIds and TractIds: each path's tracts laid end to
        end again, blanked ones included), SimVascular's tree of segments, or polylines whose
        branches start on another's interior. Loops (collaterals, the circle of Willis) are kept. The
        inlet is the network end nearest Source Point; every branch runs away from it. Point
        data: MaximumInscribedSphereRadius, Abscissas (mm from the inlet along the shortest
        way) and BranchId; cell data: BranchId, ParentBranchId, Length, MeanRadius and FlowRate
        (ml/s: the inlet flow split by Murray's law or a Poiseuille network solve; negative
        where the flow in a loop runs against the branch). Colour it by FlowRate or MeanRadius.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>A centerline network: polylines with the lumen radius as point data.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="UnitScale" command="SetUnitScale" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-6" max="1e6" />
        <Documentation>The file's coordinates and radii times this are mm: 10 for centimetres (SimVascular).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="InputIsRAS" command="SetInputIsRAS" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>The file is in RAS (VMTK, 3D Slicer): x and y are negated into patient LPS.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MergeTolerance" command="SetMergeTolerance" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-6" />
        <Documentation>Polyline ends closer than this (mm) are one junction; a junction this close to another polyline's interior splits it there.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SourcePoint" command="SetSourcePoint" number_of_elements="3" default_values="0 0 0">
        <Documentation>The injection site, mm in the file's frame: the network end nearest it is the inlet.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SourceTolerance" command="SetSourceTolerance" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>A source farther than this many lumen radii from every end of the network is refused (0: no check).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="InletFlowRate" command="SetInletFlowRate" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>The mean flow entering at the inlet, ml/s, split over the branches.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FlowSplit" command="SetFlowSplit" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="Murray's law" /><Entry value="1" text="Poiseuille network" /></EnumerationDomain>
        <Documentation>Murray's law (daughters share a junction's flow as their radii cubed; trees only) or a Poiseuille network solve (resistance 8 mu L / pi r^4 per branch, flow conserved at every node, the outlets at one pressure; loops included).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BloodViscosity" command="SetBloodViscosity" number_of_elements="1" default_values="3.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.1" max="100" />
        <Documentation>Poiseuille network: the blood's viscosity, mPa s.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowSplit" value="1" /></Hints>
      </DoubleVectorProperty>
      <StringVectorProperty name="OutletResistances" command="SetOutletResistances" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Documentation>Poiseuille network: resistances from outlets to the common pressure, "x y z R" per outlet (mm in the file's frame; R in Pa s/m^3), each the network end nearest its point; other outlets are at the common pressure.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FlowSplit" value="1" /></Hints>
      </StringVectorProperty>
      <DoubleVectorProperty name="MinimumRadius" command="SetMinimumRadius" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Radii below this (mm) are raised to it, for a traced centerline whose points the wall does not enclose; 0: a radius that is not positive is refused.</Documentation>
      </DoubleVectorProperty>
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
