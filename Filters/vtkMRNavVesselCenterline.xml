<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MRNavVesselCenterline" class="vtkMRNavVesselCenterline" label="MRNav Vessel Centerline">
      <Documentation
        long_help="Centerline of the vessels between an injection site and one or more targets, with the lumen radius."
        short_help="Vessel centerline between injection site and targets.">
        From an MR angiogram (bright lumen; DICOM series, NIfTI or MetaImage through the MRNav
        Image Reader, so that the orientation is honoured) or a lumen surface, closed or clipped
        open at its inlet and outlets (VMTK, VaMPy, SimVascular): its open ends are capped after an
        extension of about a radius, so the radius at an opening is the vessel's, and a seed near
        an opening starts or ends its path at the opening's centre. Then multi-scale
        Frangi vesselness and an intensity threshold (automatic: Otsu on the vesselness-weighted
        histogram) give the vascular bed; the connected lumen holding the injection site is kept;
        a minimal path runs from the injection site to each target on a cost that is low deep in
        the lumen (Euclidean distance transform), is centred sub-voxel by circle fits to the wall
        and resampled by pchip. Output 0 is one polyline per target in patient LPS mm with
        MaximumInscribedSphereRadius, Abscissas, Curvature, Torsion and the Frenet frame; field
        data hold the length, tortuosity, radius range, threshold, the number of open ends found
        and of seeds moved to one, and the stage timings. Output 1 is
        the lumen surface, output 2 the label image of the lumen used.
      </Documentation>
      <OutputPort name="Centerline" index="0" id="port0" />
      <OutputPort name="LumenSurface" index="1" id="port1" />
      <OutputPort name="VesselLabel" index="2" id="port2" />
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>An MR angiogram with a bright lumen, or a lumen surface (closed, or open at its inlet and outlets).</Documentation>
      </InputProperty>

      <DoubleVectorProperty name="SourcePoint" command="SetSourcePoint" number_of_elements="3" default_values="0 0 0">
        <BoundsDomain name="range" mode="normal" default_mode="mid">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>Injection site, patient LPS mm, the frame the point handle is drawn in (whatever Use RAS says of the outputs). It may lie up to Seed Tolerance outside the lumen; near an open end of a surface it moves to the opening's centre.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Injection site (patient LPS, mm)" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="SourcePoint" />
      </PropertyGroup>
      <DoubleVectorProperty name="TargetPoint" command="SetTargetPoint" number_of_elements="3" default_values="0 0 0">
        <BoundsDomain name="range" mode="normal" default_mode="max">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>The target, patient LPS mm, the frame the point handle is drawn in.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Target (patient LPS, mm)" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="TargetPoint" />
      </PropertyGroup>
      <DoubleVectorProperty name="AdditionalTargetPoints" command="AddAdditionalTargetPoint" clean_command="RemoveAllAdditionalTargetPoints" repeat_command="1" number_of_elements_per_command="3" number_of_elements="0" panel_visibility="advanced">
        <Documentation>More targets (x y z per target, mm): one path from the injection site to each.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseRAS" command="SetUseRAS" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Outputs (centerline, lumen surface) in RAS for 3D Slicer and VMTK instead of patient LPS (DICOM, ITK). The seeds stay in patient LPS, the frame of the view and its point handles.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SeedTolerance" command="SetSeedTolerance" number_of_elements="1" default_values="3.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="50" />
        <Documentation>How far (mm) a seed may lie outside the lumen; it is moved to the nearest lumen voxel. Farther seeds are an error that says how far the lumen is.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="UseManualThreshold" command="SetUseManualThreshold" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Use the Threshold below instead of the automatic one (Otsu on the vesselness-weighted histogram).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Threshold" command="SetThreshold" number_of_elements="1" default_values="0">
        <Documentation>Lumen intensity threshold (voxels at or above it are lumen).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="UseManualThreshold" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseVesselness" command="SetUseVesselness" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Weight the automatic threshold's histogram by Frangi vesselness.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumScale" command="SetMinimumScale" number_of_elements="1" default_values="1.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.1" max="20" />
        <Documentation>Smallest Gaussian scale of the vesselness, mm (about half the smallest vessel radius of interest).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumScale" command="SetMaximumScale" number_of_elements="1" default_values="3.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.1" max="40" />
        <Documentation>Largest Gaussian scale of the vesselness, mm.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RestrictToVessel" command="SetRestrictToVessel" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Run the vesselness, the threshold, the distance map and the minimal path only in the box around the seeds' vessel (found first at the plain Otsu level: the source's lumen component, the shortest path through it to each target, widened by the lumen's section and the largest scale), not over the whole image. Off: every stage over the whole image; slower on large fields of view.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FindEnds" command="SetFindEnds" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Trace a path from the injection site to every end of its lumen instead of to the targets (the farthest voxels of each branch, TEASAR's way; spurs shorter than End Spur Factor lumen radii are bumps of the wall, and the vessel's stub behind the seed is left out): the whole vascular bed reachable from the source, for MRNav Vessel Network. Each path stops before the cap where its lumen closes (its radius under half that of its last stretch). Every stage runs over the whole image.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EndSpurFactor" command="SetEndSpurFactor" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>With Find Ends: a branch must leave the vessel it starts from by this many lumen radii to count.</Documentation>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FindEnds" value="1" /></Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfScales" command="SetNumberOfScales" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="10" />
        <Documentation>Number of scales between the smallest and the largest (geometric spacing).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Vascular bed">
        <Property name="UseManualThreshold" />
        <Property name="Threshold" />
        <Property name="UseVesselness" />
        <Property name="MinimumScale" />
        <Property name="MaximumScale" />
        <Property name="NumberOfScales" />
        <Property name="RestrictToVessel" /><Property name="FindEnds" /><Property name="EndSpurFactor" />
      </PropertyGroup>

      <DoubleVectorProperty name="ResampleSpacing" command="SetResampleSpacing" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.01" max="20" />
        <Documentation>Distance between centerline points along the path, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SmoothingLength" command="SetSmoothingLength" number_of_elements="1" default_values="0.75" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="20" />
        <Documentation>Gaussian smoothing of the centred path along its length (sigma, mm; 0 for none). Curvature is a second derivative: without it voxel-scale jitter of the centre points dominates the curvature.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SmoothingRadiusFraction" command="SetSmoothingRadiusFraction" number_of_elements="1" default_values="0.75" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="4" />
        <Documentation>The points' smoothing length grows to this fraction of the local lumen radius (0: Smoothing Length everywhere). The centre of a wide vessel with an irregular wall and thick slices is defined only to a fraction of its radius; without this the aorta's curvature is mostly noise. Each radius is reduced by how far its point moved, so the smoothing never widens the corridor.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CurvatureWidth" command="SetCurvatureWidth" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Width (mm) of the smooth fit over arc length that gives Curvature, Torsion and the Frenet frame; the points' pchip interpolant, which is only C1, would give noise. 0: automatic, per path, 1.5 times its median lumen radius and at least twice its median point spacing. Wider is smoother but flattens tight bends: by 1 % at a radius of curvature of 2 widths, 5 % at 1.2 widths. The width used is in the field data (CurvatureWidth, mm, one value per path).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="UnitScale" command="SetUnitScale" number_of_elements="1" default_values="1.0">
        <Documentation>Surface input only: factor from the surface's coordinates to mm (10 for centimetres).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>Surface input only: voxel size of the voxelisation, mm. 0: automatic, the lumen radius at the seeds over 6 (the smallest of the seeds'), found on a first coarse look at the surface; the size used is in the field data (VoxelSize). A finer size costs its cube in time and memory.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GenerateSurface" command="SetGenerateSurface" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Produce the lumen surface on output 1.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Output">
        <Property name="ResampleSpacing" />
        <Property name="SmoothingLength" />
        <Property name="SmoothingRadiusFraction" />
        <Property name="CurvatureWidth" />
        <Property name="UnitScale" />
        <Property name="VoxelSize" />
        <Property name="GenerateSurface" />
      </PropertyGroup>
      <StringVectorProperty name="RadiusArrayName" command="SetRadiusArrayName" number_of_elements="1" default_values="MaximumInscribedSphereRadius" panel_visibility="advanced">
        <Documentation>Name of the lumen radius (mm) array (VMTK's name by default): the radius of the largest sphere centred on the point inside the lumen, i.e. the distance to the nearest wall in 3D (the lumen isosurface at the threshold for an image, the input surface for a surface). The corridor, the cues and the simulator's wall are built from it.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="EquivalentRadiusArrayName" command="SetEquivalentRadiusArrayName" number_of_elements="1" default_values="EquivalentRadius" panel_visibility="advanced">
        <Documentation>Name of the equivalent lumen radius (mm) array: the circle fitted to the wall in the plane normal to the path. Where the lumen is not round (bifurcations, aneurysms, branch origins) it is larger than the distance to the wall; it is the radius for flow and area, not for clearance.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="AbscissaArrayName" command="SetAbscissaArrayName" number_of_elements="1" default_values="Abscissas" panel_visibility="advanced">
        <Documentation>Name of the arc length from the injection site (mm) array (VMTK's name by default).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="CurvatureArrayName" command="SetCurvatureArrayName" number_of_elements="1" default_values="Curvature" panel_visibility="advanced">
        <Documentation>Name of the curvature (1/mm) array (VMTK's name by default).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TorsionArrayName" command="SetTorsionArrayName" number_of_elements="1" default_values="Torsion" panel_visibility="advanced">
        <Documentation>Name of the torsion (1/mm) array (VMTK's name by default).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="FrenetTangentArrayName" command="SetFrenetTangentArrayName" number_of_elements="1" default_values="FrenetTangent" panel_visibility="advanced">
        <Documentation>Name of the unit tangent array (VMTK's name by default).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="FrenetNormalArrayName" command="SetFrenetNormalArrayName" number_of_elements="1" default_values="FrenetNormal" panel_visibility="advanced">
        <Documentation>Name of the unit principal normal array (VMTK's name by default).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="FrenetBinormalArrayName" command="SetFrenetBinormalArrayName" number_of_elements="1" default_values="FrenetBinormal" panel_visibility="advanced">
        <Documentation>Name of the unit binormal array (VMTK's name by default).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LengthArrayName" command="SetLengthArrayName" number_of_elements="1" default_values="Length" panel_visibility="advanced">
        <Documentation>Name of the field data array of each path's length (mm), measured along the points written, as the corridor, the simulator and the plan measure it.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TortuosityArrayName" command="SetTortuosityArrayName" number_of_elements="1" default_values="Tortuosity" panel_visibility="advanced">
        <Documentation>Name of the field data array of each path's tortuosity: its length over the distance between its ends, minus 1.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MinimumRadiusArrayName" command="SetMinimumRadiusArrayName" number_of_elements="1" default_values="MinimumRadius" panel_visibility="advanced">
        <Documentation>Name of the field data array of each path's smallest inscribed radius (mm).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MaximumRadiusArrayName" command="SetMaximumRadiusArrayName" number_of_elements="1" default_values="MaximumRadius" panel_visibility="advanced">
        <Documentation>Name of the field data array of each path's largest inscribed radius (mm).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LabelArrayName" command="SetLabelArrayName" number_of_elements="1" default_values="VesselLabel" panel_visibility="advanced">
        <Documentation>Name of the label image's scalars (output 2): 1 in the lumen component of the seeds, 0 elsewhere.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LastErrorMessage" command="GetLastErrorMessage" information_only="1" number_of_elements="1">
        <Documentation>Why the last run failed (empty after success), for scripts.</Documentation>
      </StringVectorProperty>
      <PropertyGroup label="Output arrays">
        <Property name="RadiusArrayName" />
        <Property name="EquivalentRadiusArrayName" />
        <Property name="AbscissaArrayName" />
        <Property name="CurvatureArrayName" />
        <Property name="TorsionArrayName" />
        <Property name="FrenetTangentArrayName" />
        <Property name="FrenetNormalArrayName" />
        <Property name="FrenetBinormalArrayName" />
        <Property name="LengthArrayName" />
        <Property name="TortuosityArrayName" />
        <Property name="MinimumRadiusArrayName" />
        <Property name="MaximumRadiusArrayName" />
        <Property name="LabelArrayName" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MRNav" icon=":/MRNav/Icons/centerline.svg" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
