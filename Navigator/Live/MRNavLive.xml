<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="MRNavNavigatorMonitor" class="vtkMRNavNavigatorMonitor" label="MRNav Navigator Monitor">
      <Documentation
        long_help="Live source: the state of a running navigation (the tracked sphere, the planned path and corridor, the gradient commands), from the navigator's OpenIGTLink monitor server."
        short_help="Watch a running navigation (live).">
        Connects as an OpenIGTLink client to the real-time navigator's monitor server
        (./mrnav navigate --demo --monitor-port 18945) and shows what it publishes, while
        it runs: the GUI refreshes the outputs every 100 ms when new data came (ParaView's
        live sources; the Pause button stops all of them). A background thread receives;
        the GUI never waits on the network. While no navigator listens the outputs are
        empty and the source retries quietly (every 0.1 s, backing off to 1 s); after the
        navigator stops they keep its run until the next one connects or Reset is pressed.
        Output 0 (Sphere Path) is the sphere's tracked path so far, a polyline in patient
        LPS millimetres whose last point is the latest position (also a vertex), with point
        data Time (s since the run's first position), Deviation (mm from the planned path)
        and Abscissas (mm, where along the path the sphere is closest). Output 1 (Planned
        Path) is the planned path, a polyline with point data MaximumInscribedSphereRadius
        (lumen radius, mm), CorridorRadius (mm) and Abscissas (mm): a Tube filter with Vary
        Radius "By Absolute Scalar" on CorridorRadius draws the corridor. Output 2
        (Gradients) is a table of the gradient commands: Time (s), Gx, Gy, Gz (mT/m, patient
        LPS axes), for the line chart. The field data of outputs 0 and 1 hold NavigatorStatus (the
        navigator's last STATUS text: "running", then "stopped: reason: why") and
        NavigatorConnection (connected, no navigator at ..., the navigator left).
      </Documentation>
      <OutputPort name="Sphere Path" index="0" id="port0" />
      <OutputPort name="Planned Path" index="1" id="port1" />
      <OutputPort name="Gradients" index="2" id="port2" />

      <StringVectorProperty name="Host" command="SetHost" number_of_elements="1" default_values="127.0.0.1">
        <Documentation>Address of the navigator's monitor server. Numeric addresses keep every connect attempt within Connect Timeout (a host name is resolved without a bound). The navigator binds 127.0.0.1.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="MonitorPort" command="SetPort" number_of_elements="1" default_values="18945">
        <IntRangeDomain name="range" min="1" max="65535" />
        <Documentation>TCP port of the monitor server (the navigator's --monitor-port). Changing the address drops the connection and what was received. (Not called Port: paraview.simple keeps a proxy's output port index in an attribute of that name, which OutputPort() overwrites.)</Documentation>
      </IntVectorProperty>
      <Property name="Reset" command="Reset" panel_widget="command_button">
        <Documentation>Empties the outputs and reconnects: the display starts over from now (the planned path comes again on connect).</Documentation>
      </Property>
      <Property name="PauseLiveSource" panel_widget="pause_livesource">
        <Documentation>Pauses (and resumes) the refresh of all live sources; the source keeps receiving meanwhile.</Documentation>
      </Property>
      <DoubleVectorProperty name="ConnectTimeout" command="SetConnectTimeout" number_of_elements="1" default_values="0.2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="10" />
        <Documentation>How long one connect attempt may take, s. Deleting the source may wait this long for the client thread.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumSamples" command="SetMaximumSamples" number_of_elements="1" default_values="100000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="2" />
        <Documentation>At most this many positions and gradient samples are kept, the oldest dropped first (100000: about 2.8 h at the navigator's 10 Hz).</Documentation>
      </IntVectorProperty>
      <Property name="Poll" command="Poll" panel_visibility="never">
        <Documentation>For scripts without the GUI's live timer (pvpython): marks the source modified when new data came; then mark the proxy modified and update the pipeline.</Documentation>
      </Property>
      <StringVectorProperty name="NavigatorStatus" command="GetNavigatorStatus" information_only="1" number_of_elements="1">
        <Documentation>The navigator's last STATUS text as of the last update ("running", "stopped: reason: why"); also the NavigatorStatus field array.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ConnectionState" command="GetConnectionState" information_only="1" number_of_elements="1">
        <Documentation>What the client was doing at the last update (connected to, no navigator at, the navigator left); also the NavigatorConnection field array.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="RadiusArrayName" command="SetRadiusArrayName" number_of_elements="1" default_values="MaximumInscribedSphereRadius" panel_visibility="advanced">
        <Documentation>Name of the planned path's lumen radius array (mm).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="CorridorRadiusArrayName" command="SetCorridorRadiusArrayName" number_of_elements="1" default_values="CorridorRadius" panel_visibility="advanced">
        <Documentation>Name of the planned path's corridor radius array (mm), its active scalars.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="AbscissaArrayName" command="SetAbscissaArrayName" number_of_elements="1" default_values="Abscissas" panel_visibility="advanced">
        <Documentation>Name of the abscissa arrays (mm along the planned path) of both paths.</Documentation>
      </StringVectorProperty>

      <PropertyGroup label="Navigator">
        <Property name="Host" /><Property name="MonitorPort" /><Property name="Reset" /><Property name="PauseLiveSource" /><Property name="ConnectTimeout" /><Property name="MaximumSamples" />
      </PropertyGroup>
      <PropertyGroup label="Array names">
        <Property name="RadiusArrayName" /><Property name="CorridorRadiusArrayName" /><Property name="AbscissaArrayName" />
      </PropertyGroup>
      <Hints>
        <LiveSource interval="100" />
        <View type="XYChartView" port="2" />
        <ShowInMenu category="MRNav" icon=":/MRNav/Icons/simulator.svg" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
