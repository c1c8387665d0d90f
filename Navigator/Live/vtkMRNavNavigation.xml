<ServerManagerConfiguration>
  <ProxyGroup name="misc">
    <Proxy name="MRNavNavigation" class="vtkMRNavNavigation" label="MRNav Navigation">
      <Documentation
        long_help="The real-time navigator on a planned path: flies the model of an MRNav Trajectory Simulator's last run against a scanner over OpenIGTLink, or against the built-in scanner simulator."
        short_help="Fly a planned path on the wall clock.">
        Not a pipeline filter: the offline simulator plans, this proxy flies (./mrnav
        navigate --plan DIR). Fly updates the Simulator and runs the navigation on the
        wall clock: tracked positions from the scanner (TRANSFORM or POSITION, mm, LPS or
        RAS), gradient commands back (NDARRAY "Gradient", mT/m, scanner axes), the
        tracker, controller, fixture monitor and waveform generator of the offline run
        on a real-time control thread. It blocks until the navigation stops; Ctrl-C
        aborts it with the gradients ramped to zero. Report holds the navigator's JSON
        report (CLI.md, navigate --json), Exit Status 0 at the target, 1 after any other
        stop, 2 for a refused start or nothing flown (Error says why).
      </Documentation>
      <ProxyProperty name="Simulator" command="SetSimulator">
        <ProxyGroupDomain name="groups"><Group name="filters" /></ProxyGroupDomain>
        <Documentation>The MRNav Trajectory Simulator whose last run's model is flown.</Documentation>
      </ProxyProperty>
      <StringVectorProperty name="ScannerHost" command="SetScannerHost" number_of_elements="1" default_values="127.0.0.1">
        <Documentation>The scanner's OpenIGTLink server (with Scanner Listen: the address the navigator listens on).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ScannerPort" command="SetScannerPort" number_of_elements="1" default_values="18944">
        <Documentation>The scanner's OpenIGTLink port.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ScannerListen" command="SetScannerListen" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Wait for the scanner to connect instead of connecting to it.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="PositionDevice" command="SetPositionDevice" number_of_elements="1" default_values="">
        <Documentation>The device name of the tracked positions (TRANSFORM or POSITION); empty: any device.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="PositionsInRAS" command="SetPositionsInRAS" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>The tracked positions are in RAS (as 3D Slicer sends them): x and y are negated into LPS.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConnectTimeout" command="SetConnectTimeout" number_of_elements="1" default_values="30">
        <Documentation>How long to wait for the scanner's connection, s.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="SafetyOverride" command="SetSafetyOverride" number_of_elements="1" default_values="" panel_visibility="never">
        <Documentation>Non-empty when the plan's verdict is not safe and the operator overrode it (navigate --override-safety): the reasons, said in the first STATUS message and in the report.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="BuiltInScanner" command="SetBuiltInScanner" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Drive the built-in scanner simulator (this model's sphere behind a loopback OpenIGTLink server, with its tracking noise and latency) instead of a real scanner.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ScannerFault" command="SetScannerFault" number_of_elements="1" default_values="none">
        <Documentation>Built-in scanner: a fault from Fault Time on: none, tracking-loss, disconnect, abort, corridor-exit, garbled or late.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="FaultTime" command="SetFaultTime" number_of_elements="1" default_values="2">
        <Documentation>Built-in scanner: when the fault starts, s after the release.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MonitorPort" command="SetMonitorPort" number_of_elements="1" default_values="-1">
        <Documentation>Serve the operator view (MRNav Navigator Monitor) on this loopback port; -1: none.</Documentation>
      </IntVectorProperty>
      <Property name="Fly" command="Fly">
        <Documentation>Update the simulator and fly its model; returns when the navigation stops.</Documentation>
      </Property>
      <StringVectorProperty name="Report" command="GetReport" information_only="1" number_of_elements="1">
        <Documentation>The navigator's JSON report of the last flight (empty when nothing flew).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ExitStatus" command="GetExitStatus" information_only="1" number_of_elements="1" default_values="2">
        <Documentation>0 at the target, 1 after any other stop, 2 for a refused start or nothing flown.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="Error" command="GetError" information_only="1" number_of_elements="1">
        <Documentation>Why the last Fly flew nothing (one line); empty when it flew.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="EnumerationTable" command="GetEnumerationTable" information_only="1" number_of_elements="1" panel_visibility="never">
        <Documentation>The enumerations' names and labels (ScannerFault), from the navigator's tables.</Documentation>
      </StringVectorProperty>
    </Proxy>
  </ProxyGroup>
</ServerManagerConfiguration>
