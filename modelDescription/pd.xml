<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable list in code by crates/fmi2; do not edit by hand. -->
<fmiModelDescription fmiVersion="2.0" modelName="pd" guid="{38bfb023-73fe-5d3f-91c9-17bd03dcb2a0}" description="Joint-space PD controller tau = kp (q_ref - q) - kd qd for two 7-joint arms (test controller of the master)" author="meat-cutting-cell developers" version="0.1.0" generationTool="fmi2 (Rust) 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="pd" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N.m"/>
    <Unit name="N.m.s/rad"/>
    <Unit name="N.m/rad"/>
    <Unit name="rad"/>
    <Unit name="rad/s"/>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Lifecycle and step events of the instance (debug)"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logAll" description="Every message of the FMU"/>
  </LogCategories>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="kp" valueReference="0" description="Proportional gain" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" start="50.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="kd" valueReference="1" description="Derivative gain" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="10.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="cutter.q_ref[1]" valueReference="2" description="Joint position set point" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.1"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="cutter.q_ref[2]" valueReference="3" description="Joint position set point" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="cutter.q_ref[3]" valueReference="4" description="Joint position set point" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.30000000000000004"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="cutter.q_ref[4]" valueReference="5" description="Joint position set point" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.4"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="cutter.q_ref[5]" valueReference="6" description="Joint position set point" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.5"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="cutter.q_ref[6]" valueReference="7" description="Joint position set point" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.6000000000000001"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="cutter.q_ref[7]" valueReference="8" description="Joint position set point" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.7000000000000001"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="puller.q_ref[1]" valueReference="9" description="Joint position set point" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.1"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="puller.q_ref[2]" valueReference="10" description="Joint position set point" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="puller.q_ref[3]" valueReference="11" description="Joint position set point" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.30000000000000004"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="puller.q_ref[4]" valueReference="12" description="Joint position set point" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.4"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="puller.q_ref[5]" valueReference="13" description="Joint position set point" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.5"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="puller.q_ref[6]" valueReference="14" description="Joint position set point" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.6000000000000001"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="puller.q_ref[7]" valueReference="15" description="Joint position set point" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.7000000000000001"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="cutter.q[1]" valueReference="16" description="Measured joint position" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="cutter.q[2]" valueReference="17" description="Measured joint position" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="cutter.q[3]" valueReference="18" description="Measured joint position" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="cutter.q[4]" valueReference="19" description="Measured joint position" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="cutter.q[5]" valueReference="20" description="Measured joint position" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="cutter.q[6]" valueReference="21" description="Measured joint position" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="cutter.q[7]" valueReference="22" description="Measured joint position" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="cutter.qd[1]" valueReference="23" description="Measured joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="cutter.qd[2]" valueReference="24" description="Measured joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="cutter.qd[3]" valueReference="25" description="Measured joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="cutter.qd[4]" valueReference="26" description="Measured joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="cutter.qd[5]" valueReference="27" description="Measured joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="cutter.qd[6]" valueReference="28" description="Measured joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="cutter.qd[7]" valueReference="29" description="Measured joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="puller.q[1]" valueReference="30" description="Measured joint position" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="puller.q[2]" valueReference="31" description="Measured joint position" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="puller.q[3]" valueReference="32" description="Measured joint position" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="puller.q[4]" valueReference="33" description="Measured joint position" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="puller.q[5]" valueReference="34" description="Measured joint position" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="puller.q[6]" valueReference="35" description="Measured joint position" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="puller.q[7]" valueReference="36" description="Measured joint position" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="puller.qd[1]" valueReference="37" description="Measured joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="puller.qd[2]" valueReference="38" description="Measured joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="puller.qd[3]" valueReference="39" description="Measured joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="puller.qd[4]" valueReference="40" description="Measured joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="puller.qd[5]" valueReference="41" description="Measured joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="puller.qd[6]" valueReference="42" description="Measured joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="puller.qd[7]" valueReference="43" description="Measured joint velocity" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="cutter.tau[1]" valueReference="44" description="Joint torque command" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="cutter.tau[2]" valueReference="45" description="Joint torque command" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="cutter.tau[3]" valueReference="46" description="Joint torque command" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="cutter.tau[4]" valueReference="47" description="Joint torque command" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="cutter.tau[5]" valueReference="48" description="Joint torque command" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="cutter.tau[6]" valueReference="49" description="Joint torque command" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="cutter.tau[7]" valueReference="50" description="Joint torque command" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="puller.tau[1]" valueReference="51" description="Joint torque command" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="puller.tau[2]" valueReference="52" description="Joint torque command" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="puller.tau[3]" valueReference="53" description="Joint torque command" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="puller.tau[4]" valueReference="54" description="Joint torque command" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="puller.tau[5]" valueReference="55" description="Joint torque command" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="puller.tau[6]" valueReference="56" description="Joint torque command" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="puller.tau[7]" valueReference="57" description="Joint torque command" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
