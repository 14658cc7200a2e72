<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable list in code by crates/fmi2; do not edit by hand. -->
<fmiModelDescription fmiVersion="2.0" modelName="arm" guid="{dffbb2b2-9b1f-5a80-b5a9-070dc3a49b1a}" description="Two 7-joint arms as independent damped joints J q&apos;&apos; = tau - b q&apos; (test plant of the master)" author="meat-cutting-cell developers" version="0.1.0" generationTool="fmi2 (Rust) 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="arm" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N.m"/>
    <Unit name="N.m.s/rad"/>
    <Unit name="kg.m2"/>
    <Unit name="rad"/>
    <Unit name="rad/s"/>
    <Unit name="s"/>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Lifecycle and step events of the instance (debug)"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logAll" description="Every message of the FMU"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="2.0" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="inertia" valueReference="0" description="Joint inertia J, every joint" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-9" start="0.5"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="friction" valueReference="1" description="Viscous joint friction b, every joint" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.1"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="h_int" valueReference="2" description="Internal RK4 step" causality="parameter" variability="fixed">
      <Real unit="s" min="1e-9" max="1.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="fault" valueReference="3" description="Failure injection: 0 none, 1 discard, 2 error, 3 fatal" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="fault_time" valueReference="4" description="With fault &gt; 0, the first step ending after this time fails" causality="parameter" variability="fixed">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="cutter.q0[1]" valueReference="5" description="Initial joint position" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="cutter.q0[2]" valueReference="6" description="Initial joint position" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="cutter.q0[3]" valueReference="7" description="Initial joint position" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="cutter.q0[4]" valueReference="8" description="Initial joint position" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="cutter.q0[5]" valueReference="9" description="Initial joint position" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="cutter.q0[6]" valueReference="10" description="Initial joint position" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="cutter.q0[7]" valueReference="11" description="Initial joint position" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="puller.q0[1]" valueReference="12" description="Initial joint position" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="puller.q0[2]" valueReference="13" description="Initial joint position" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="puller.q0[3]" valueReference="14" description="Initial joint position" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="puller.q0[4]" valueReference="15" description="Initial joint position" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="puller.q0[5]" valueReference="16" description="Initial joint position" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="puller.q0[6]" valueReference="17" description="Initial joint position" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="puller.q0[7]" valueReference="18" description="Initial joint position" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="cutter.tau[1]" valueReference="19" description="Joint torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="cutter.tau[2]" valueReference="20" description="Joint torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="cutter.tau[3]" valueReference="21" description="Joint torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="cutter.tau[4]" valueReference="22" description="Joint torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="cutter.tau[5]" valueReference="23" description="Joint torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="cutter.tau[6]" valueReference="24" description="Joint torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="cutter.tau[7]" valueReference="25" description="Joint torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="puller.tau[1]" valueReference="26" description="Joint torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="puller.tau[2]" valueReference="27" description="Joint torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="puller.tau[3]" valueReference="28" description="Joint torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="puller.tau[4]" valueReference="29" description="Joint torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="puller.tau[5]" valueReference="30" description="Joint torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="puller.tau[6]" valueReference="31" description="Joint torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="puller.tau[7]" valueReference="32" description="Joint torque" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="cutter.q[1]" valueReference="33" description="Joint position" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="cutter.q[2]" valueReference="34" description="Joint position" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="cutter.q[3]" valueReference="35" description="Joint position" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="cutter.q[4]" valueReference="36" description="Joint position" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="cutter.q[5]" valueReference="37" description="Joint position" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="cutter.q[6]" valueReference="38" description="Joint position" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="cutter.q[7]" valueReference="39" description="Joint position" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="cutter.qd[1]" valueReference="40" description="Joint velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="cutter.qd[2]" valueReference="41" description="Joint velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="cutter.qd[3]" valueReference="42" description="Joint velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="cutter.qd[4]" valueReference="43" description="Joint velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="cutter.qd[5]" valueReference="44" description="Joint velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="cutter.qd[6]" valueReference="45" description="Joint velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="cutter.qd[7]" valueReference="46" description="Joint velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="puller.q[1]" valueReference="47" description="Joint position" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="puller.q[2]" valueReference="48" description="Joint position" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="puller.q[3]" valueReference="49" description="Joint position" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="puller.q[4]" valueReference="50" description="Joint position" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="puller.q[5]" valueReference="51" description="Joint position" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="puller.q[6]" valueReference="52" description="Joint position" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="puller.q[7]" valueReference="53" description="Joint position" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="puller.qd[1]" valueReference="54" description="Joint velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="puller.qd[2]" valueReference="55" description="Joint velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="puller.qd[3]" valueReference="56" description="Joint velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="puller.qd[4]" valueReference="57" description="Joint velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="puller.qd[5]" valueReference="58" description="Joint velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="puller.qd[6]" valueReference="59" description="Joint velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="puller.qd[7]" valueReference="60" description="Joint velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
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
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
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
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
