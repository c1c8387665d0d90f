<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="MRNavVesselPhantom" class="vtkMRNavVesselPhantom" label="MRNav Vessel Phantom">
      <Documentation
        long_help="Synthetic MR angiogram of known geometry, with its exact centerline."
        short_help="Synthetic MR angiogram and exact centerline.">
        Builds a bright vessel (straight tube, helix, S-curve of varying radius, or
        bifurcation) on darker tissue, with partial volume at the wall, Rician noise,
        an optional smooth intensity bias, anisotropic voxels and an arbitrary direction
        matrix and origin. Output 0 is the image; output 1 the exact centerline in patient
        LPS millimetres with the lumen radius (MaximumInscribedSphereRadius, mm) and the
        abscissa (Abscissas, mm). Use it to test centerline extraction and the planning
        pipeline against a known answer.
      </Documentation>
      <OutputPort name="Image" index="0" id="port0" />
      <OutputPort name="Centerline" index="1" id="port1" />

      <IntVectorProperty name="Shape" command="SetShape" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Straight" />
          <Entry value="1" text="Helix" />
          <Entry value="2" text="S-curve" />
          <Entry value="3" text="Bifurcation" />
          <Entry value="4" text="Aneurysm" />
        </EnumerationDomain>
        <Documentation>Vessel shape: straight tube, helix around the third image axis, S-curve whose radius tapers from Radius to End Radius, a trunk that splits into two daughters (Murray's law radii), or a straight tube with a saccular aneurysm (a sphere of 1.5 times Radius whose centre lies 0.75 Radius beyond the wall, halfway along). The centerline output's radius is the inscribed sphere's: the tube's radius, also beside the aneurysm.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Dimensions" command="SetDimensions" number_of_elements="3" default_values="64 64 40">
        <IntRangeDomain name="range" min="4 4 4" />
        <Documentation>Number of voxels along the three index axes.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Spacing" command="SetSpacing" number_of_elements="3" default_values="0.5 0.5 1.2">
        <DoubleRangeDomain name="range" min="0.01 0.01 0.01" />
        <Documentation>Voxel size in mm; the third axis is the slice direction (thick slices are typical of MR angiography).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Origin" command="SetOrigin" number_of_elements="3" default_values="0 0 0">
        <Documentation>Patient LPS position (mm) of the centre of voxel (0, 0, 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Direction" command="SetDirection" number_of_elements="9" default_values="1 0 0 0 1 0 0 0 1">
        <Documentation>Row-major 3x3 direction matrix: its columns are the patient LPS directions of the index axes. Must be orthonormal.</Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="EnumerationTable" command="GetEnumerationTable" information_only="1" number_of_elements="1" panel_visibility="never">
        <Documentation>The enumerations' values, names and labels, a line "Property, value, name, label" (tab-separated) per entry: the names the command line uses.</Documentation>
      </StringVectorProperty>
      <PropertyGroup label="Geometry">
        <Property name="Shape" />
        <Property name="Dimensions" />
        <Property name="Spacing" />
        <Property name="Origin" />
        <Property name="Direction" />
      </PropertyGroup>

      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="3.0">
        <DoubleRangeDomain name="range" min="0.1" max="20" />
        <Documentation>Lumen radius at the injection end, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EndRadius" command="SetEndRadius" number_of_elements="1" default_values="1.8">
        <DoubleRangeDomain name="range" min="0.1" max="20" />
        <Documentation>Lumen radius at the far end of the S-curve, mm.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="2" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HelixRadius" command="SetHelixRadius" number_of_elements="1" default_values="8.0">
        <DoubleRangeDomain name="range" min="0.1" max="100" />
        <Documentation>Helix radius, and the lateral swing of the S-curve, mm.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="or">
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="1" />
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="2" />
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HelixPitch" command="SetHelixPitch" number_of_elements="1" default_values="20.0">
        <DoubleRangeDomain name="range" min="0.1" max="500" />
        <Documentation>Rise of the helix per turn, mm.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BranchAngle" command="SetBranchAngle" number_of_elements="1" default_values="28.6">
        <DoubleRangeDomain name="range" min="1" max="70" />
        <Documentation>Angle between each daughter branch and the trunk at the outlets, degrees.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="3" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CenterlineSpacing" command="SetCenterlineSpacing" number_of_elements="1" default_values="0.25" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="10" />
        <Documentation>Distance between samples of the exact centerline, mm.</Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Vessel">
        <Property name="Radius" />
        <Property name="EndRadius" />
        <Property name="HelixRadius" />
        <Property name="HelixPitch" />
        <Property name="BranchAngle" />
        <Property name="CenterlineSpacing" />
      </PropertyGroup>

      <DoubleVectorProperty name="LumenIntensity" command="SetLumenIntensity" number_of_elements="1" default_values="1000">
        <Documentation>Intensity of blood in the lumen (bright in contrast-enhanced or time-of-flight angiography).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TissueIntensity" command="SetTissueIntensity" number_of_elements="1" default_values="200">
        <Documentation>Intensity of the surrounding tissue; must be below the lumen intensity.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoiseSigma" command="SetNoiseSigma" number_of_elements="1" default_values="20">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Standard deviation of each Gaussian channel before the magnitude is taken (Rician noise of MR magnitude images). 0 gives a noise-free image.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BiasAmplitude" command="SetBiasAmplitude" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="0.9" />
        <Documentation>Peak relative amplitude of a smooth multiplicative intensity bias (coil sensitivity), in [0, 1).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <Documentation>Seed of the noise generator: the same seed gives the same image.</Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Image contrast">
        <Property name="LumenIntensity" />
        <Property name="TissueIntensity" />
        <Property name="NoiseSigma" />
        <Property name="BiasAmplitude" />
        <Property name="Seed" />
      </PropertyGroup>

      <StringVectorProperty name="ScalarArrayName" command="SetScalarArrayName" number_of_elements="1" default_values="MRAngiogram" panel_visibility="advanced">
        <Documentation>Name of the image scalars.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="RadiusArrayName" command="SetRadiusArrayName" number_of_elements="1" default_values="MaximumInscribedSphereRadius" panel_visibility="advanced">
        <Documentation>Name of the centerline's lumen radius array (mm), VMTK's name by default.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="AbscissaArrayName" command="SetAbscissaArrayName" number_of_elements="1" default_values="Abscissas" panel_visibility="advanced">
        <Documentation>Name of the centerline's arc-length array (mm), VMTK's name by default.</Documentation>
      </StringVectorProperty>

      <PropertyGroup label="Output arrays">
        <Property name="ScalarArrayName" />
        <Property name="RadiusArrayName" />
        <Property name="AbscissaArrayName" />
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="MRNav" icon=":/MRNav/Icons/phantom.svg" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
