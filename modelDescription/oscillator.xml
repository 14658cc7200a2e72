<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable list in code by crates/fmi2; do not edit by hand. -->
<fmiModelDescription fmiVersion="2.0" modelName="oscillator" guid="{939faad1-fc6a-5a32-9195-249de5e3aa62}" description="Damped harmonic oscillator m x&apos;&apos; + c x&apos; + k x = F (test FMU of crates/fmi2)" author="meat-cutting-cell developers" version="0.1.0" generationTool="fmi2 (Rust) 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="oscillator" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="J"/>
    <Unit name="N"/>
    <Unit name="N.s/m"/>
    <Unit name="N/m"/>
    <Unit name="kg"/>
    <Unit name="m"/>
    <Unit name="m/s"/>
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="m" valueReference="0" description="Mass" causality="parameter" variability="fixed">
      <Real unit="kg" min="1e-9" start="1.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="k" valueReference="1" description="Spring stiffness (1 Hz with m = 1)" causality="parameter" variability="fixed">
      <Real unit="N/m" start="39.47841760435743"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="c" valueReference="2" description="Viscous damping" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="0.4"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="x0" valueReference="3" description="Initial position" causality="parameter" variability="fixed">
      <Real unit="m" start="1.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="v0" valueReference="4" description="Initial velocity" causality="parameter" variability="fixed">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="h_int" valueReference="5" description="Internal RK4 step" causality="parameter" variability="fixed">
      <Real unit="s" min="1e-9" max="1.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="F" valueReference="6" description="External force" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="x" valueReference="7" description="Position" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="v" valueReference="8" description="Velocity" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="energy" valueReference="9" description="Kinetic plus elastic energy" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="steps" valueReference="10" description="Internal RK4 steps taken since initialization" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="at_rest" valueReference="11" description="True when |x| and |v| are below 1e-6" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="label" valueReference="12" description="Free text echoed back (exercises String get/set)" causality="parameter" variability="fixed">
      <String start="oscillator"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
