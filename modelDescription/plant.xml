<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable list in code by crates/fmi2; do not edit by hand. -->
<fmiModelDescription fmiVersion="2.0" modelName="plant" guid="{9376e9ad-ea85-5fdb-9e96-a2eaf3a1eaf3}" description="Plant of the meat-cutting cell (Long, Khalil &amp; Martinet, ICAR 2013): two KUKA LWR4+ driven by joint torques, a modal two-muscle meat with 130 aponeurosis links, grasp spring, force sensor, knife cutting, vision primitives" author="meat-cutting-cell developers" version="0.1.0" generationTool="fmi2 (Rust) 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="plant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="J"/>
    <Unit name="N"/>
    <Unit name="N.m"/>
    <Unit name="N.m.s/rad"/>
    <Unit name="N.m/rad"/>
    <Unit name="N.s"/>
    <Unit name="N.s/m"/>
    <Unit name="N/m"/>
    <Unit name="m"/>
    <Unit name="m/s"/>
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
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="cutter.q0[1]" valueReference="0" description="Initial position of joint 1 of the cutter robot (at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.5102743244629676"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="cutter.q0[2]" valueReference="1" description="Initial position of joint 2 of the cutter robot (at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" start="-0.08829304218091415"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="cutter.q0[3]" valueReference="2" description="Initial position of joint 3 of the cutter robot (at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.01916186327451524"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="cutter.q0[4]" valueReference="3" description="Initial position of joint 4 of the cutter robot (at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" start="1.691582599425269"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="cutter.q0[5]" valueReference="4" description="Initial position of joint 5 of the cutter robot (at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" start="-0.0017271669228484331"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="cutter.q0[6]" valueReference="5" description="Initial position of joint 6 of the cutter robot (at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" start="-1.361733439810532"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="cutter.q0[7]" valueReference="6" description="Initial position of joint 7 of the cutter robot (at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.5297200269457707"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="puller.q0[1]" valueReference="7" description="Initial position of joint 1 of the puller robot (at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" start="-0.16814879114099862"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="puller.q0[2]" valueReference="8" description="Initial position of joint 2 of the puller robot (at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" start="-0.3645370066842294"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="puller.q0[3]" valueReference="9" description="Initial position of joint 3 of the puller robot (at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" start="-0.012954326549673018"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="puller.q0[4]" valueReference="10" description="Initial position of joint 4 of the puller robot (at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" start="1.5630839105940288"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="puller.q0[5]" valueReference="11" description="Initial position of joint 5 of the puller robot (at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.004928726052423443"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="puller.q0[6]" valueReference="12" description="Initial position of joint 6 of the puller robot (at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" start="-1.2140036600326034"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="puller.q0[7]" valueReference="13" description="Initial position of joint 7 of the puller robot (at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" start="-0.1819734328388283"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="joint_friction" valueReference="14" description="Viscous friction of every joint of both robots" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="link_stiffness" valueReference="15" description="Stiffness k of each aponeurosis link, same in x, y and z" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="400.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="link_damping" valueReference="16" description="Damping c of each aponeurosis link, same in x, y and z" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="grasp_stiffness" valueReference="17" description="Translational stiffness of the 6-D grasp spring between the puller&apos;s tool point and B&apos;s grasp patch" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="20000.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="grasp_rot_stiffness" valueReference="18" description="Rotational stiffness of the grasp spring" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="0.0" start="50.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="grasp_damping" valueReference="19" description="Translational damping of the grasp spring" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="grasp_rot_damping" valueReference="20" description="Rotational damping of the grasp spring" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="table_friction" valueReference="21" description="Coulomb friction coefficient between muscle B and the table (regularized)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="table_friction_velocity" valueReference="22" description="Regularization velocity of the table friction, f = -mu N v/sqrt(|v|^2 + v_reg^2)" causality="parameter" variability="fixed">
      <Real unit="m/s" min="1e-9" start="0.01"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="modal_damping" valueReference="23" description="Modal damping ratio zeta of the meat&apos;s elastic and correction modes" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="cut_tolerance" valueReference="24" description="Cut tolerance d: distance in the xy plane between the knife tip and a link that cuts it" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="internal_step" valueReference="25" description="Fixed internal integration step (semi-implicit Euler); the last sub-step of a communication step is shortened" causality="parameter" variability="fixed">
      <Real unit="s" min="1e-6" max="0.01" start="0.001"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="knife_drag" valueReference="26" description="Impulse on the knife tip per link cut, opposite to its motion (0: the knife is not slowed)" causality="parameter" variability="fixed">
      <Real unit="N.s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="camera_period" valueReference="27" description="Frame period of the simulated camera: link[k].x/y/z/intact are taken at start + k*period and held (0: at every communication point)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="0.04"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="cut_test" valueReference="28" description="Cut test at every internal step: 0 the knife tip&apos;s swept segment (default; no link skipped at any step size), 1 the paper&apos;s instantaneous test, eqs. (3)-(6)" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="meat_file" valueReference="29" description="The meat&apos;s modal file (written by meat&apos;s reduce), read at initialization: an absolute path, or a file name under the FMU&apos;s resources/; empty: the meat this FMU ships (resources/meat.modes)" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="cutter.tau[1]" valueReference="30" description="Joint torque of joint 1 of the cutter robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="cutter.tau[2]" valueReference="31" description="Joint torque of joint 2 of the cutter robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="cutter.tau[3]" valueReference="32" description="Joint torque of joint 3 of the cutter robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="cutter.tau[4]" valueReference="33" description="Joint torque of joint 4 of the cutter robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="cutter.tau[5]" valueReference="34" description="Joint torque of joint 5 of the cutter robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="cutter.tau[6]" valueReference="35" description="Joint torque of joint 6 of the cutter robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="cutter.tau[7]" valueReference="36" description="Joint torque of joint 7 of the cutter robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="puller.tau[1]" valueReference="37" description="Joint torque of joint 1 of the puller robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="puller.tau[2]" valueReference="38" description="Joint torque of joint 2 of the puller robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="puller.tau[3]" valueReference="39" description="Joint torque of joint 3 of the puller robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="puller.tau[4]" valueReference="40" description="Joint torque of joint 4 of the puller robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="puller.tau[5]" valueReference="41" description="Joint torque of joint 5 of the puller robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="puller.tau[6]" valueReference="42" description="Joint torque of joint 6 of the puller robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="puller.tau[7]" valueReference="43" description="Joint torque of joint 7 of the puller robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="cutter.q[1]" valueReference="44" description="Cutting robot joint position, joint 1" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="cutter.q[2]" valueReference="45" description="Cutting robot joint position, joint 2" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="cutter.q[3]" valueReference="46" description="Cutting robot joint position, joint 3" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="cutter.q[4]" valueReference="47" description="Cutting robot joint position, joint 4" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="cutter.q[5]" valueReference="48" description="Cutting robot joint position, joint 5" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="cutter.q[6]" valueReference="49" description="Cutting robot joint position, joint 6" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="cutter.q[7]" valueReference="50" description="Cutting robot joint position, joint 7" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="cutter.qd[1]" valueReference="51" description="Cutting robot joint velocity, joint 1" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="cutter.qd[2]" valueReference="52" description="Cutting robot joint velocity, joint 2" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="cutter.qd[3]" valueReference="53" description="Cutting robot joint velocity, joint 3" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="cutter.qd[4]" valueReference="54" description="Cutting robot joint velocity, joint 4" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="cutter.qd[5]" valueReference="55" description="Cutting robot joint velocity, joint 5" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="cutter.qd[6]" valueReference="56" description="Cutting robot joint velocity, joint 6" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="cutter.qd[7]" valueReference="57" description="Cutting robot joint velocity, joint 7" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="puller.q[1]" valueReference="58" description="Pulling robot joint position, joint 1" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="puller.q[2]" valueReference="59" description="Pulling robot joint position, joint 2" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="puller.q[3]" valueReference="60" description="Pulling robot joint position, joint 3" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="puller.q[4]" valueReference="61" description="Pulling robot joint position, joint 4" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="puller.q[5]" valueReference="62" description="Pulling robot joint position, joint 5" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="puller.q[6]" valueReference="63" description="Pulling robot joint position, joint 6" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="puller.q[7]" valueReference="64" description="Pulling robot joint position, joint 7" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="puller.qd[1]" valueReference="65" description="Pulling robot joint velocity, joint 1" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="puller.qd[2]" valueReference="66" description="Pulling robot joint velocity, joint 2" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="puller.qd[3]" valueReference="67" description="Pulling robot joint velocity, joint 3" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="puller.qd[4]" valueReference="68" description="Pulling robot joint velocity, joint 4" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="puller.qd[5]" valueReference="69" description="Pulling robot joint velocity, joint 5" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="puller.qd[6]" valueReference="70" description="Pulling robot joint velocity, joint 6" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="puller.qd[7]" valueReference="71" description="Pulling robot joint velocity, joint 7" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="puller.wrench[1]" valueReference="72" description="Force sensor: fx the puller exerts on the meat (world axes, moment about the tool point)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="puller.wrench[2]" valueReference="73" description="Force sensor: fy the puller exerts on the meat (world axes, moment about the tool point)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="puller.wrench[3]" valueReference="74" description="Force sensor: fz the puller exerts on the meat (world axes, moment about the tool point)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="puller.wrench[4]" valueReference="75" description="Force sensor: mx the puller exerts on the meat (world axes, moment about the tool point)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="puller.wrench[5]" valueReference="76" description="Force sensor: my the puller exerts on the meat (world axes, moment about the tool point)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="puller.wrench[6]" valueReference="77" description="Force sensor: mz the puller exerts on the meat (world axes, moment about the tool point)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="link[1].x" valueReference="78" description="Midpoint of aponeurosis link 1 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="link[1].y" valueReference="79" description="Midpoint of aponeurosis link 1 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="link[1].z" valueReference="80" description="Midpoint of aponeurosis link 1 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="link[1].intact" valueReference="81" description="Whether aponeurosis link 1 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="link[2].x" valueReference="82" description="Midpoint of aponeurosis link 2 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="link[2].y" valueReference="83" description="Midpoint of aponeurosis link 2 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="link[2].z" valueReference="84" description="Midpoint of aponeurosis link 2 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="link[2].intact" valueReference="85" description="Whether aponeurosis link 2 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="link[3].x" valueReference="86" description="Midpoint of aponeurosis link 3 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="link[3].y" valueReference="87" description="Midpoint of aponeurosis link 3 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="link[3].z" valueReference="88" description="Midpoint of aponeurosis link 3 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="link[3].intact" valueReference="89" description="Whether aponeurosis link 3 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="link[4].x" valueReference="90" description="Midpoint of aponeurosis link 4 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="link[4].y" valueReference="91" description="Midpoint of aponeurosis link 4 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="link[4].z" valueReference="92" description="Midpoint of aponeurosis link 4 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="link[4].intact" valueReference="93" description="Whether aponeurosis link 4 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="link[5].x" valueReference="94" description="Midpoint of aponeurosis link 5 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="link[5].y" valueReference="95" description="Midpoint of aponeurosis link 5 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="link[5].z" valueReference="96" description="Midpoint of aponeurosis link 5 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="link[5].intact" valueReference="97" description="Whether aponeurosis link 5 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="link[6].x" valueReference="98" description="Midpoint of aponeurosis link 6 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="link[6].y" valueReference="99" description="Midpoint of aponeurosis link 6 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="link[6].z" valueReference="100" description="Midpoint of aponeurosis link 6 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="link[6].intact" valueReference="101" description="Whether aponeurosis link 6 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="link[7].x" valueReference="102" description="Midpoint of aponeurosis link 7 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="link[7].y" valueReference="103" description="Midpoint of aponeurosis link 7 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="link[7].z" valueReference="104" description="Midpoint of aponeurosis link 7 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="link[7].intact" valueReference="105" description="Whether aponeurosis link 7 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="link[8].x" valueReference="106" description="Midpoint of aponeurosis link 8 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="link[8].y" valueReference="107" description="Midpoint of aponeurosis link 8 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="link[8].z" valueReference="108" description="Midpoint of aponeurosis link 8 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="link[8].intact" valueReference="109" description="Whether aponeurosis link 8 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="link[9].x" valueReference="110" description="Midpoint of aponeurosis link 9 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="link[9].y" valueReference="111" description="Midpoint of aponeurosis link 9 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="link[9].z" valueReference="112" description="Midpoint of aponeurosis link 9 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="link[9].intact" valueReference="113" description="Whether aponeurosis link 9 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="link[10].x" valueReference="114" description="Midpoint of aponeurosis link 10 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="link[10].y" valueReference="115" description="Midpoint of aponeurosis link 10 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="link[10].z" valueReference="116" description="Midpoint of aponeurosis link 10 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="link[10].intact" valueReference="117" description="Whether aponeurosis link 10 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="link[11].x" valueReference="118" description="Midpoint of aponeurosis link 11 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="link[11].y" valueReference="119" description="Midpoint of aponeurosis link 11 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="link[11].z" valueReference="120" description="Midpoint of aponeurosis link 11 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="link[11].intact" valueReference="121" description="Whether aponeurosis link 11 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="link[12].x" valueReference="122" description="Midpoint of aponeurosis link 12 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="link[12].y" valueReference="123" description="Midpoint of aponeurosis link 12 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="link[12].z" valueReference="124" description="Midpoint of aponeurosis link 12 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="link[12].intact" valueReference="125" description="Whether aponeurosis link 12 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="link[13].x" valueReference="126" description="Midpoint of aponeurosis link 13 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="link[13].y" valueReference="127" description="Midpoint of aponeurosis link 13 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="link[13].z" valueReference="128" description="Midpoint of aponeurosis link 13 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="link[13].intact" valueReference="129" description="Whether aponeurosis link 13 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="link[14].x" valueReference="130" description="Midpoint of aponeurosis link 14 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="link[14].y" valueReference="131" description="Midpoint of aponeurosis link 14 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="link[14].z" valueReference="132" description="Midpoint of aponeurosis link 14 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="link[14].intact" valueReference="133" description="Whether aponeurosis link 14 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="link[15].x" valueReference="134" description="Midpoint of aponeurosis link 15 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="link[15].y" valueReference="135" description="Midpoint of aponeurosis link 15 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="link[15].z" valueReference="136" description="Midpoint of aponeurosis link 15 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="link[15].intact" valueReference="137" description="Whether aponeurosis link 15 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="link[16].x" valueReference="138" description="Midpoint of aponeurosis link 16 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="link[16].y" valueReference="139" description="Midpoint of aponeurosis link 16 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="link[16].z" valueReference="140" description="Midpoint of aponeurosis link 16 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="link[16].intact" valueReference="141" description="Whether aponeurosis link 16 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="link[17].x" valueReference="142" description="Midpoint of aponeurosis link 17 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="link[17].y" valueReference="143" description="Midpoint of aponeurosis link 17 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="link[17].z" valueReference="144" description="Midpoint of aponeurosis link 17 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="link[17].intact" valueReference="145" description="Whether aponeurosis link 17 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="link[18].x" valueReference="146" description="Midpoint of aponeurosis link 18 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="link[18].y" valueReference="147" description="Midpoint of aponeurosis link 18 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="link[18].z" valueReference="148" description="Midpoint of aponeurosis link 18 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="link[18].intact" valueReference="149" description="Whether aponeurosis link 18 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="link[19].x" valueReference="150" description="Midpoint of aponeurosis link 19 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="link[19].y" valueReference="151" description="Midpoint of aponeurosis link 19 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="link[19].z" valueReference="152" description="Midpoint of aponeurosis link 19 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="link[19].intact" valueReference="153" description="Whether aponeurosis link 19 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="link[20].x" valueReference="154" description="Midpoint of aponeurosis link 20 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="link[20].y" valueReference="155" description="Midpoint of aponeurosis link 20 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="link[20].z" valueReference="156" description="Midpoint of aponeurosis link 20 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="link[20].intact" valueReference="157" description="Whether aponeurosis link 20 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="link[21].x" valueReference="158" description="Midpoint of aponeurosis link 21 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="link[21].y" valueReference="159" description="Midpoint of aponeurosis link 21 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="link[21].z" valueReference="160" description="Midpoint of aponeurosis link 21 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="link[21].intact" valueReference="161" description="Whether aponeurosis link 21 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="link[22].x" valueReference="162" description="Midpoint of aponeurosis link 22 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="link[22].y" valueReference="163" description="Midpoint of aponeurosis link 22 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="link[22].z" valueReference="164" description="Midpoint of aponeurosis link 22 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="link[22].intact" valueReference="165" description="Whether aponeurosis link 22 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="link[23].x" valueReference="166" description="Midpoint of aponeurosis link 23 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="link[23].y" valueReference="167" description="Midpoint of aponeurosis link 23 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="link[23].z" valueReference="168" description="Midpoint of aponeurosis link 23 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="link[23].intact" valueReference="169" description="Whether aponeurosis link 23 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="link[24].x" valueReference="170" description="Midpoint of aponeurosis link 24 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="link[24].y" valueReference="171" description="Midpoint of aponeurosis link 24 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="link[24].z" valueReference="172" description="Midpoint of aponeurosis link 24 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="link[24].intact" valueReference="173" description="Whether aponeurosis link 24 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="link[25].x" valueReference="174" description="Midpoint of aponeurosis link 25 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="link[25].y" valueReference="175" description="Midpoint of aponeurosis link 25 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="link[25].z" valueReference="176" description="Midpoint of aponeurosis link 25 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="link[25].intact" valueReference="177" description="Whether aponeurosis link 25 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="link[26].x" valueReference="178" description="Midpoint of aponeurosis link 26 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="link[26].y" valueReference="179" description="Midpoint of aponeurosis link 26 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="link[26].z" valueReference="180" description="Midpoint of aponeurosis link 26 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="link[26].intact" valueReference="181" description="Whether aponeurosis link 26 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="link[27].x" valueReference="182" description="Midpoint of aponeurosis link 27 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="link[27].y" valueReference="183" description="Midpoint of aponeurosis link 27 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="link[27].z" valueReference="184" description="Midpoint of aponeurosis link 27 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="link[27].intact" valueReference="185" description="Whether aponeurosis link 27 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="link[28].x" valueReference="186" description="Midpoint of aponeurosis link 28 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="link[28].y" valueReference="187" description="Midpoint of aponeurosis link 28 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="link[28].z" valueReference="188" description="Midpoint of aponeurosis link 28 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="link[28].intact" valueReference="189" description="Whether aponeurosis link 28 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="link[29].x" valueReference="190" description="Midpoint of aponeurosis link 29 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="link[29].y" valueReference="191" description="Midpoint of aponeurosis link 29 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="link[29].z" valueReference="192" description="Midpoint of aponeurosis link 29 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="link[29].intact" valueReference="193" description="Whether aponeurosis link 29 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="link[30].x" valueReference="194" description="Midpoint of aponeurosis link 30 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="link[30].y" valueReference="195" description="Midpoint of aponeurosis link 30 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="link[30].z" valueReference="196" description="Midpoint of aponeurosis link 30 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="link[30].intact" valueReference="197" description="Whether aponeurosis link 30 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="link[31].x" valueReference="198" description="Midpoint of aponeurosis link 31 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="link[31].y" valueReference="199" description="Midpoint of aponeurosis link 31 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="link[31].z" valueReference="200" description="Midpoint of aponeurosis link 31 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="link[31].intact" valueReference="201" description="Whether aponeurosis link 31 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="link[32].x" valueReference="202" description="Midpoint of aponeurosis link 32 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="link[32].y" valueReference="203" description="Midpoint of aponeurosis link 32 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="link[32].z" valueReference="204" description="Midpoint of aponeurosis link 32 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="link[32].intact" valueReference="205" description="Whether aponeurosis link 32 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="link[33].x" valueReference="206" description="Midpoint of aponeurosis link 33 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="link[33].y" valueReference="207" description="Midpoint of aponeurosis link 33 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="link[33].z" valueReference="208" description="Midpoint of aponeurosis link 33 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="link[33].intact" valueReference="209" description="Whether aponeurosis link 33 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="link[34].x" valueReference="210" description="Midpoint of aponeurosis link 34 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="link[34].y" valueReference="211" description="Midpoint of aponeurosis link 34 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="link[34].z" valueReference="212" description="Midpoint of aponeurosis link 34 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="link[34].intact" valueReference="213" description="Whether aponeurosis link 34 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="link[35].x" valueReference="214" description="Midpoint of aponeurosis link 35 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="link[35].y" valueReference="215" description="Midpoint of aponeurosis link 35 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="link[35].z" valueReference="216" description="Midpoint of aponeurosis link 35 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="link[35].intact" valueReference="217" description="Whether aponeurosis link 35 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="link[36].x" valueReference="218" description="Midpoint of aponeurosis link 36 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="link[36].y" valueReference="219" description="Midpoint of aponeurosis link 36 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="link[36].z" valueReference="220" description="Midpoint of aponeurosis link 36 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="link[36].intact" valueReference="221" description="Whether aponeurosis link 36 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="link[37].x" valueReference="222" description="Midpoint of aponeurosis link 37 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="link[37].y" valueReference="223" description="Midpoint of aponeurosis link 37 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="link[37].z" valueReference="224" description="Midpoint of aponeurosis link 37 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="link[37].intact" valueReference="225" description="Whether aponeurosis link 37 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="link[38].x" valueReference="226" description="Midpoint of aponeurosis link 38 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="link[38].y" valueReference="227" description="Midpoint of aponeurosis link 38 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="link[38].z" valueReference="228" description="Midpoint of aponeurosis link 38 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="link[38].intact" valueReference="229" description="Whether aponeurosis link 38 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="link[39].x" valueReference="230" description="Midpoint of aponeurosis link 39 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="link[39].y" valueReference="231" description="Midpoint of aponeurosis link 39 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="link[39].z" valueReference="232" description="Midpoint of aponeurosis link 39 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="link[39].intact" valueReference="233" description="Whether aponeurosis link 39 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="link[40].x" valueReference="234" description="Midpoint of aponeurosis link 40 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="link[40].y" valueReference="235" description="Midpoint of aponeurosis link 40 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="link[40].z" valueReference="236" description="Midpoint of aponeurosis link 40 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="link[40].intact" valueReference="237" description="Whether aponeurosis link 40 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="link[41].x" valueReference="238" description="Midpoint of aponeurosis link 41 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="link[41].y" valueReference="239" description="Midpoint of aponeurosis link 41 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="link[41].z" valueReference="240" description="Midpoint of aponeurosis link 41 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="link[41].intact" valueReference="241" description="Whether aponeurosis link 41 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="link[42].x" valueReference="242" description="Midpoint of aponeurosis link 42 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="link[42].y" valueReference="243" description="Midpoint of aponeurosis link 42 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="link[42].z" valueReference="244" description="Midpoint of aponeurosis link 42 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="link[42].intact" valueReference="245" description="Whether aponeurosis link 42 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="link[43].x" valueReference="246" description="Midpoint of aponeurosis link 43 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="link[43].y" valueReference="247" description="Midpoint of aponeurosis link 43 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="link[43].z" valueReference="248" description="Midpoint of aponeurosis link 43 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="link[43].intact" valueReference="249" description="Whether aponeurosis link 43 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="link[44].x" valueReference="250" description="Midpoint of aponeurosis link 44 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="link[44].y" valueReference="251" description="Midpoint of aponeurosis link 44 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="link[44].z" valueReference="252" description="Midpoint of aponeurosis link 44 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="link[44].intact" valueReference="253" description="Whether aponeurosis link 44 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="link[45].x" valueReference="254" description="Midpoint of aponeurosis link 45 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="link[45].y" valueReference="255" description="Midpoint of aponeurosis link 45 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="link[45].z" valueReference="256" description="Midpoint of aponeurosis link 45 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="link[45].intact" valueReference="257" description="Whether aponeurosis link 45 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="link[46].x" valueReference="258" description="Midpoint of aponeurosis link 46 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="link[46].y" valueReference="259" description="Midpoint of aponeurosis link 46 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="link[46].z" valueReference="260" description="Midpoint of aponeurosis link 46 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="link[46].intact" valueReference="261" description="Whether aponeurosis link 46 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="link[47].x" valueReference="262" description="Midpoint of aponeurosis link 47 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="link[47].y" valueReference="263" description="Midpoint of aponeurosis link 47 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="link[47].z" valueReference="264" description="Midpoint of aponeurosis link 47 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="link[47].intact" valueReference="265" description="Whether aponeurosis link 47 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="link[48].x" valueReference="266" description="Midpoint of aponeurosis link 48 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="link[48].y" valueReference="267" description="Midpoint of aponeurosis link 48 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="link[48].z" valueReference="268" description="Midpoint of aponeurosis link 48 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="link[48].intact" valueReference="269" description="Whether aponeurosis link 48 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="link[49].x" valueReference="270" description="Midpoint of aponeurosis link 49 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="link[49].y" valueReference="271" description="Midpoint of aponeurosis link 49 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="link[49].z" valueReference="272" description="Midpoint of aponeurosis link 49 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="link[49].intact" valueReference="273" description="Whether aponeurosis link 49 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="link[50].x" valueReference="274" description="Midpoint of aponeurosis link 50 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="link[50].y" valueReference="275" description="Midpoint of aponeurosis link 50 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="link[50].z" valueReference="276" description="Midpoint of aponeurosis link 50 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="link[50].intact" valueReference="277" description="Whether aponeurosis link 50 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="link[51].x" valueReference="278" description="Midpoint of aponeurosis link 51 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="link[51].y" valueReference="279" description="Midpoint of aponeurosis link 51 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="link[51].z" valueReference="280" description="Midpoint of aponeurosis link 51 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="link[51].intact" valueReference="281" description="Whether aponeurosis link 51 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="link[52].x" valueReference="282" description="Midpoint of aponeurosis link 52 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="link[52].y" valueReference="283" description="Midpoint of aponeurosis link 52 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="link[52].z" valueReference="284" description="Midpoint of aponeurosis link 52 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="link[52].intact" valueReference="285" description="Whether aponeurosis link 52 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="link[53].x" valueReference="286" description="Midpoint of aponeurosis link 53 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="link[53].y" valueReference="287" description="Midpoint of aponeurosis link 53 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="link[53].z" valueReference="288" description="Midpoint of aponeurosis link 53 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="link[53].intact" valueReference="289" description="Whether aponeurosis link 53 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="link[54].x" valueReference="290" description="Midpoint of aponeurosis link 54 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="link[54].y" valueReference="291" description="Midpoint of aponeurosis link 54 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="link[54].z" valueReference="292" description="Midpoint of aponeurosis link 54 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="link[54].intact" valueReference="293" description="Whether aponeurosis link 54 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="link[55].x" valueReference="294" description="Midpoint of aponeurosis link 55 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="link[55].y" valueReference="295" description="Midpoint of aponeurosis link 55 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="link[55].z" valueReference="296" description="Midpoint of aponeurosis link 55 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="link[55].intact" valueReference="297" description="Whether aponeurosis link 55 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="link[56].x" valueReference="298" description="Midpoint of aponeurosis link 56 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="link[56].y" valueReference="299" description="Midpoint of aponeurosis link 56 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="link[56].z" valueReference="300" description="Midpoint of aponeurosis link 56 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="link[56].intact" valueReference="301" description="Whether aponeurosis link 56 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="link[57].x" valueReference="302" description="Midpoint of aponeurosis link 57 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="link[57].y" valueReference="303" description="Midpoint of aponeurosis link 57 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="link[57].z" valueReference="304" description="Midpoint of aponeurosis link 57 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="link[57].intact" valueReference="305" description="Whether aponeurosis link 57 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="link[58].x" valueReference="306" description="Midpoint of aponeurosis link 58 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="link[58].y" valueReference="307" description="Midpoint of aponeurosis link 58 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="link[58].z" valueReference="308" description="Midpoint of aponeurosis link 58 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="link[58].intact" valueReference="309" description="Whether aponeurosis link 58 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="link[59].x" valueReference="310" description="Midpoint of aponeurosis link 59 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="link[59].y" valueReference="311" description="Midpoint of aponeurosis link 59 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="link[59].z" valueReference="312" description="Midpoint of aponeurosis link 59 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="link[59].intact" valueReference="313" description="Whether aponeurosis link 59 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="link[60].x" valueReference="314" description="Midpoint of aponeurosis link 60 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="link[60].y" valueReference="315" description="Midpoint of aponeurosis link 60 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="link[60].z" valueReference="316" description="Midpoint of aponeurosis link 60 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="link[60].intact" valueReference="317" description="Whether aponeurosis link 60 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="link[61].x" valueReference="318" description="Midpoint of aponeurosis link 61 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="link[61].y" valueReference="319" description="Midpoint of aponeurosis link 61 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="link[61].z" valueReference="320" description="Midpoint of aponeurosis link 61 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="link[61].intact" valueReference="321" description="Whether aponeurosis link 61 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="link[62].x" valueReference="322" description="Midpoint of aponeurosis link 62 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="link[62].y" valueReference="323" description="Midpoint of aponeurosis link 62 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="link[62].z" valueReference="324" description="Midpoint of aponeurosis link 62 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="link[62].intact" valueReference="325" description="Whether aponeurosis link 62 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="link[63].x" valueReference="326" description="Midpoint of aponeurosis link 63 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="link[63].y" valueReference="327" description="Midpoint of aponeurosis link 63 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="link[63].z" valueReference="328" description="Midpoint of aponeurosis link 63 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="link[63].intact" valueReference="329" description="Whether aponeurosis link 63 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="link[64].x" valueReference="330" description="Midpoint of aponeurosis link 64 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="link[64].y" valueReference="331" description="Midpoint of aponeurosis link 64 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="link[64].z" valueReference="332" description="Midpoint of aponeurosis link 64 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="link[64].intact" valueReference="333" description="Whether aponeurosis link 64 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="link[65].x" valueReference="334" description="Midpoint of aponeurosis link 65 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="link[65].y" valueReference="335" description="Midpoint of aponeurosis link 65 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="link[65].z" valueReference="336" description="Midpoint of aponeurosis link 65 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="link[65].intact" valueReference="337" description="Whether aponeurosis link 65 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="link[66].x" valueReference="338" description="Midpoint of aponeurosis link 66 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="link[66].y" valueReference="339" description="Midpoint of aponeurosis link 66 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="link[66].z" valueReference="340" description="Midpoint of aponeurosis link 66 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="link[66].intact" valueReference="341" description="Whether aponeurosis link 66 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="link[67].x" valueReference="342" description="Midpoint of aponeurosis link 67 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="link[67].y" valueReference="343" description="Midpoint of aponeurosis link 67 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="link[67].z" valueReference="344" description="Midpoint of aponeurosis link 67 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="link[67].intact" valueReference="345" description="Whether aponeurosis link 67 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="link[68].x" valueReference="346" description="Midpoint of aponeurosis link 68 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="link[68].y" valueReference="347" description="Midpoint of aponeurosis link 68 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="link[68].z" valueReference="348" description="Midpoint of aponeurosis link 68 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="link[68].intact" valueReference="349" description="Whether aponeurosis link 68 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="link[69].x" valueReference="350" description="Midpoint of aponeurosis link 69 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="link[69].y" valueReference="351" description="Midpoint of aponeurosis link 69 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="link[69].z" valueReference="352" description="Midpoint of aponeurosis link 69 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="link[69].intact" valueReference="353" description="Whether aponeurosis link 69 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="link[70].x" valueReference="354" description="Midpoint of aponeurosis link 70 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="link[70].y" valueReference="355" description="Midpoint of aponeurosis link 70 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="link[70].z" valueReference="356" description="Midpoint of aponeurosis link 70 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="link[70].intact" valueReference="357" description="Whether aponeurosis link 70 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="link[71].x" valueReference="358" description="Midpoint of aponeurosis link 71 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="link[71].y" valueReference="359" description="Midpoint of aponeurosis link 71 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="link[71].z" valueReference="360" description="Midpoint of aponeurosis link 71 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="link[71].intact" valueReference="361" description="Whether aponeurosis link 71 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="link[72].x" valueReference="362" description="Midpoint of aponeurosis link 72 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="link[72].y" valueReference="363" description="Midpoint of aponeurosis link 72 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="link[72].z" valueReference="364" description="Midpoint of aponeurosis link 72 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="link[72].intact" valueReference="365" description="Whether aponeurosis link 72 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="link[73].x" valueReference="366" description="Midpoint of aponeurosis link 73 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="link[73].y" valueReference="367" description="Midpoint of aponeurosis link 73 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="link[73].z" valueReference="368" description="Midpoint of aponeurosis link 73 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="link[73].intact" valueReference="369" description="Whether aponeurosis link 73 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="link[74].x" valueReference="370" description="Midpoint of aponeurosis link 74 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="link[74].y" valueReference="371" description="Midpoint of aponeurosis link 74 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="link[74].z" valueReference="372" description="Midpoint of aponeurosis link 74 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="link[74].intact" valueReference="373" description="Whether aponeurosis link 74 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="link[75].x" valueReference="374" description="Midpoint of aponeurosis link 75 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="link[75].y" valueReference="375" description="Midpoint of aponeurosis link 75 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="link[75].z" valueReference="376" description="Midpoint of aponeurosis link 75 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="link[75].intact" valueReference="377" description="Whether aponeurosis link 75 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="link[76].x" valueReference="378" description="Midpoint of aponeurosis link 76 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="link[76].y" valueReference="379" description="Midpoint of aponeurosis link 76 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="link[76].z" valueReference="380" description="Midpoint of aponeurosis link 76 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="link[76].intact" valueReference="381" description="Whether aponeurosis link 76 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="link[77].x" valueReference="382" description="Midpoint of aponeurosis link 77 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="link[77].y" valueReference="383" description="Midpoint of aponeurosis link 77 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="link[77].z" valueReference="384" description="Midpoint of aponeurosis link 77 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="link[77].intact" valueReference="385" description="Whether aponeurosis link 77 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="link[78].x" valueReference="386" description="Midpoint of aponeurosis link 78 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="link[78].y" valueReference="387" description="Midpoint of aponeurosis link 78 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="link[78].z" valueReference="388" description="Midpoint of aponeurosis link 78 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="link[78].intact" valueReference="389" description="Whether aponeurosis link 78 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="link[79].x" valueReference="390" description="Midpoint of aponeurosis link 79 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="link[79].y" valueReference="391" description="Midpoint of aponeurosis link 79 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="link[79].z" valueReference="392" description="Midpoint of aponeurosis link 79 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="link[79].intact" valueReference="393" description="Whether aponeurosis link 79 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="link[80].x" valueReference="394" description="Midpoint of aponeurosis link 80 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="link[80].y" valueReference="395" description="Midpoint of aponeurosis link 80 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="link[80].z" valueReference="396" description="Midpoint of aponeurosis link 80 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="link[80].intact" valueReference="397" description="Whether aponeurosis link 80 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="link[81].x" valueReference="398" description="Midpoint of aponeurosis link 81 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="link[81].y" valueReference="399" description="Midpoint of aponeurosis link 81 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="link[81].z" valueReference="400" description="Midpoint of aponeurosis link 81 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="link[81].intact" valueReference="401" description="Whether aponeurosis link 81 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="link[82].x" valueReference="402" description="Midpoint of aponeurosis link 82 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="link[82].y" valueReference="403" description="Midpoint of aponeurosis link 82 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="link[82].z" valueReference="404" description="Midpoint of aponeurosis link 82 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="link[82].intact" valueReference="405" description="Whether aponeurosis link 82 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="link[83].x" valueReference="406" description="Midpoint of aponeurosis link 83 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="link[83].y" valueReference="407" description="Midpoint of aponeurosis link 83 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="link[83].z" valueReference="408" description="Midpoint of aponeurosis link 83 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="link[83].intact" valueReference="409" description="Whether aponeurosis link 83 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="link[84].x" valueReference="410" description="Midpoint of aponeurosis link 84 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="link[84].y" valueReference="411" description="Midpoint of aponeurosis link 84 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="link[84].z" valueReference="412" description="Midpoint of aponeurosis link 84 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="link[84].intact" valueReference="413" description="Whether aponeurosis link 84 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="link[85].x" valueReference="414" description="Midpoint of aponeurosis link 85 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="link[85].y" valueReference="415" description="Midpoint of aponeurosis link 85 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="link[85].z" valueReference="416" description="Midpoint of aponeurosis link 85 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="link[85].intact" valueReference="417" description="Whether aponeurosis link 85 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="link[86].x" valueReference="418" description="Midpoint of aponeurosis link 86 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="link[86].y" valueReference="419" description="Midpoint of aponeurosis link 86 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="link[86].z" valueReference="420" description="Midpoint of aponeurosis link 86 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="link[86].intact" valueReference="421" description="Whether aponeurosis link 86 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="link[87].x" valueReference="422" description="Midpoint of aponeurosis link 87 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="link[87].y" valueReference="423" description="Midpoint of aponeurosis link 87 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="link[87].z" valueReference="424" description="Midpoint of aponeurosis link 87 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="link[87].intact" valueReference="425" description="Whether aponeurosis link 87 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="link[88].x" valueReference="426" description="Midpoint of aponeurosis link 88 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="link[88].y" valueReference="427" description="Midpoint of aponeurosis link 88 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="link[88].z" valueReference="428" description="Midpoint of aponeurosis link 88 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="link[88].intact" valueReference="429" description="Whether aponeurosis link 88 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="link[89].x" valueReference="430" description="Midpoint of aponeurosis link 89 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="link[89].y" valueReference="431" description="Midpoint of aponeurosis link 89 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="link[89].z" valueReference="432" description="Midpoint of aponeurosis link 89 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="link[89].intact" valueReference="433" description="Whether aponeurosis link 89 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="link[90].x" valueReference="434" description="Midpoint of aponeurosis link 90 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="link[90].y" valueReference="435" description="Midpoint of aponeurosis link 90 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="link[90].z" valueReference="436" description="Midpoint of aponeurosis link 90 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="link[90].intact" valueReference="437" description="Whether aponeurosis link 90 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="link[91].x" valueReference="438" description="Midpoint of aponeurosis link 91 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="link[91].y" valueReference="439" description="Midpoint of aponeurosis link 91 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="link[91].z" valueReference="440" description="Midpoint of aponeurosis link 91 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="link[91].intact" valueReference="441" description="Whether aponeurosis link 91 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="link[92].x" valueReference="442" description="Midpoint of aponeurosis link 92 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="link[92].y" valueReference="443" description="Midpoint of aponeurosis link 92 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="link[92].z" valueReference="444" description="Midpoint of aponeurosis link 92 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="link[92].intact" valueReference="445" description="Whether aponeurosis link 92 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="link[93].x" valueReference="446" description="Midpoint of aponeurosis link 93 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="link[93].y" valueReference="447" description="Midpoint of aponeurosis link 93 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="link[93].z" valueReference="448" description="Midpoint of aponeurosis link 93 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="link[93].intact" valueReference="449" description="Whether aponeurosis link 93 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="link[94].x" valueReference="450" description="Midpoint of aponeurosis link 94 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="link[94].y" valueReference="451" description="Midpoint of aponeurosis link 94 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="link[94].z" valueReference="452" description="Midpoint of aponeurosis link 94 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="link[94].intact" valueReference="453" description="Whether aponeurosis link 94 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="link[95].x" valueReference="454" description="Midpoint of aponeurosis link 95 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="link[95].y" valueReference="455" description="Midpoint of aponeurosis link 95 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="link[95].z" valueReference="456" description="Midpoint of aponeurosis link 95 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="link[95].intact" valueReference="457" description="Whether aponeurosis link 95 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="link[96].x" valueReference="458" description="Midpoint of aponeurosis link 96 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="link[96].y" valueReference="459" description="Midpoint of aponeurosis link 96 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="link[96].z" valueReference="460" description="Midpoint of aponeurosis link 96 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="link[96].intact" valueReference="461" description="Whether aponeurosis link 96 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="link[97].x" valueReference="462" description="Midpoint of aponeurosis link 97 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="link[97].y" valueReference="463" description="Midpoint of aponeurosis link 97 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="link[97].z" valueReference="464" description="Midpoint of aponeurosis link 97 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="link[97].intact" valueReference="465" description="Whether aponeurosis link 97 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="link[98].x" valueReference="466" description="Midpoint of aponeurosis link 98 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="link[98].y" valueReference="467" description="Midpoint of aponeurosis link 98 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="link[98].z" valueReference="468" description="Midpoint of aponeurosis link 98 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="link[98].intact" valueReference="469" description="Whether aponeurosis link 98 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="link[99].x" valueReference="470" description="Midpoint of aponeurosis link 99 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="link[99].y" valueReference="471" description="Midpoint of aponeurosis link 99 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="link[99].z" valueReference="472" description="Midpoint of aponeurosis link 99 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="link[99].intact" valueReference="473" description="Whether aponeurosis link 99 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="link[100].x" valueReference="474" description="Midpoint of aponeurosis link 100 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="link[100].y" valueReference="475" description="Midpoint of aponeurosis link 100 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="link[100].z" valueReference="476" description="Midpoint of aponeurosis link 100 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="link[100].intact" valueReference="477" description="Whether aponeurosis link 100 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="link[101].x" valueReference="478" description="Midpoint of aponeurosis link 101 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="link[101].y" valueReference="479" description="Midpoint of aponeurosis link 101 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="link[101].z" valueReference="480" description="Midpoint of aponeurosis link 101 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="link[101].intact" valueReference="481" description="Whether aponeurosis link 101 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="link[102].x" valueReference="482" description="Midpoint of aponeurosis link 102 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="link[102].y" valueReference="483" description="Midpoint of aponeurosis link 102 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="link[102].z" valueReference="484" description="Midpoint of aponeurosis link 102 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="link[102].intact" valueReference="485" description="Whether aponeurosis link 102 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="link[103].x" valueReference="486" description="Midpoint of aponeurosis link 103 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="link[103].y" valueReference="487" description="Midpoint of aponeurosis link 103 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="link[103].z" valueReference="488" description="Midpoint of aponeurosis link 103 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="link[103].intact" valueReference="489" description="Whether aponeurosis link 103 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="link[104].x" valueReference="490" description="Midpoint of aponeurosis link 104 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="link[104].y" valueReference="491" description="Midpoint of aponeurosis link 104 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="link[104].z" valueReference="492" description="Midpoint of aponeurosis link 104 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="link[104].intact" valueReference="493" description="Whether aponeurosis link 104 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="link[105].x" valueReference="494" description="Midpoint of aponeurosis link 105 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="link[105].y" valueReference="495" description="Midpoint of aponeurosis link 105 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="link[105].z" valueReference="496" description="Midpoint of aponeurosis link 105 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="link[105].intact" valueReference="497" description="Whether aponeurosis link 105 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="link[106].x" valueReference="498" description="Midpoint of aponeurosis link 106 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="link[106].y" valueReference="499" description="Midpoint of aponeurosis link 106 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="link[106].z" valueReference="500" description="Midpoint of aponeurosis link 106 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="link[106].intact" valueReference="501" description="Whether aponeurosis link 106 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="link[107].x" valueReference="502" description="Midpoint of aponeurosis link 107 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="link[107].y" valueReference="503" description="Midpoint of aponeurosis link 107 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="link[107].z" valueReference="504" description="Midpoint of aponeurosis link 107 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="link[107].intact" valueReference="505" description="Whether aponeurosis link 107 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="link[108].x" valueReference="506" description="Midpoint of aponeurosis link 108 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="link[108].y" valueReference="507" description="Midpoint of aponeurosis link 108 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="link[108].z" valueReference="508" description="Midpoint of aponeurosis link 108 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="link[108].intact" valueReference="509" description="Whether aponeurosis link 108 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="link[109].x" valueReference="510" description="Midpoint of aponeurosis link 109 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="link[109].y" valueReference="511" description="Midpoint of aponeurosis link 109 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="link[109].z" valueReference="512" description="Midpoint of aponeurosis link 109 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="link[109].intact" valueReference="513" description="Whether aponeurosis link 109 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="link[110].x" valueReference="514" description="Midpoint of aponeurosis link 110 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="link[110].y" valueReference="515" description="Midpoint of aponeurosis link 110 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="link[110].z" valueReference="516" description="Midpoint of aponeurosis link 110 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="link[110].intact" valueReference="517" description="Whether aponeurosis link 110 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="link[111].x" valueReference="518" description="Midpoint of aponeurosis link 111 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="link[111].y" valueReference="519" description="Midpoint of aponeurosis link 111 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="link[111].z" valueReference="520" description="Midpoint of aponeurosis link 111 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="link[111].intact" valueReference="521" description="Whether aponeurosis link 111 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="link[112].x" valueReference="522" description="Midpoint of aponeurosis link 112 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="link[112].y" valueReference="523" description="Midpoint of aponeurosis link 112 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="link[112].z" valueReference="524" description="Midpoint of aponeurosis link 112 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="link[112].intact" valueReference="525" description="Whether aponeurosis link 112 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="link[113].x" valueReference="526" description="Midpoint of aponeurosis link 113 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="link[113].y" valueReference="527" description="Midpoint of aponeurosis link 113 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="link[113].z" valueReference="528" description="Midpoint of aponeurosis link 113 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="link[113].intact" valueReference="529" description="Whether aponeurosis link 113 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="link[114].x" valueReference="530" description="Midpoint of aponeurosis link 114 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="link[114].y" valueReference="531" description="Midpoint of aponeurosis link 114 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="link[114].z" valueReference="532" description="Midpoint of aponeurosis link 114 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="link[114].intact" valueReference="533" description="Whether aponeurosis link 114 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="link[115].x" valueReference="534" description="Midpoint of aponeurosis link 115 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="link[115].y" valueReference="535" description="Midpoint of aponeurosis link 115 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="link[115].z" valueReference="536" description="Midpoint of aponeurosis link 115 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="link[115].intact" valueReference="537" description="Whether aponeurosis link 115 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="link[116].x" valueReference="538" description="Midpoint of aponeurosis link 116 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="link[116].y" valueReference="539" description="Midpoint of aponeurosis link 116 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="link[116].z" valueReference="540" description="Midpoint of aponeurosis link 116 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="link[116].intact" valueReference="541" description="Whether aponeurosis link 116 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="link[117].x" valueReference="542" description="Midpoint of aponeurosis link 117 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="link[117].y" valueReference="543" description="Midpoint of aponeurosis link 117 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="link[117].z" valueReference="544" description="Midpoint of aponeurosis link 117 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="link[117].intact" valueReference="545" description="Whether aponeurosis link 117 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="link[118].x" valueReference="546" description="Midpoint of aponeurosis link 118 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="link[118].y" valueReference="547" description="Midpoint of aponeurosis link 118 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="link[118].z" valueReference="548" description="Midpoint of aponeurosis link 118 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="link[118].intact" valueReference="549" description="Whether aponeurosis link 118 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="link[119].x" valueReference="550" description="Midpoint of aponeurosis link 119 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="link[119].y" valueReference="551" description="Midpoint of aponeurosis link 119 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="link[119].z" valueReference="552" description="Midpoint of aponeurosis link 119 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="link[119].intact" valueReference="553" description="Whether aponeurosis link 119 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="link[120].x" valueReference="554" description="Midpoint of aponeurosis link 120 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="link[120].y" valueReference="555" description="Midpoint of aponeurosis link 120 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="link[120].z" valueReference="556" description="Midpoint of aponeurosis link 120 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="link[120].intact" valueReference="557" description="Whether aponeurosis link 120 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="link[121].x" valueReference="558" description="Midpoint of aponeurosis link 121 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="link[121].y" valueReference="559" description="Midpoint of aponeurosis link 121 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="link[121].z" valueReference="560" description="Midpoint of aponeurosis link 121 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="link[121].intact" valueReference="561" description="Whether aponeurosis link 121 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="link[122].x" valueReference="562" description="Midpoint of aponeurosis link 122 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="link[122].y" valueReference="563" description="Midpoint of aponeurosis link 122 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="link[122].z" valueReference="564" description="Midpoint of aponeurosis link 122 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="link[122].intact" valueReference="565" description="Whether aponeurosis link 122 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="link[123].x" valueReference="566" description="Midpoint of aponeurosis link 123 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="link[123].y" valueReference="567" description="Midpoint of aponeurosis link 123 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="link[123].z" valueReference="568" description="Midpoint of aponeurosis link 123 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="link[123].intact" valueReference="569" description="Whether aponeurosis link 123 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="link[124].x" valueReference="570" description="Midpoint of aponeurosis link 124 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="link[124].y" valueReference="571" description="Midpoint of aponeurosis link 124 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="link[124].z" valueReference="572" description="Midpoint of aponeurosis link 124 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="link[124].intact" valueReference="573" description="Whether aponeurosis link 124 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="link[125].x" valueReference="574" description="Midpoint of aponeurosis link 125 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="link[125].y" valueReference="575" description="Midpoint of aponeurosis link 125 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="link[125].z" valueReference="576" description="Midpoint of aponeurosis link 125 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="link[125].intact" valueReference="577" description="Whether aponeurosis link 125 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="link[126].x" valueReference="578" description="Midpoint of aponeurosis link 126 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="link[126].y" valueReference="579" description="Midpoint of aponeurosis link 126 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="link[126].z" valueReference="580" description="Midpoint of aponeurosis link 126 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="link[126].intact" valueReference="581" description="Whether aponeurosis link 126 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="link[127].x" valueReference="582" description="Midpoint of aponeurosis link 127 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="link[127].y" valueReference="583" description="Midpoint of aponeurosis link 127 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="link[127].z" valueReference="584" description="Midpoint of aponeurosis link 127 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="link[127].intact" valueReference="585" description="Whether aponeurosis link 127 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="link[128].x" valueReference="586" description="Midpoint of aponeurosis link 128 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="link[128].y" valueReference="587" description="Midpoint of aponeurosis link 128 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="link[128].z" valueReference="588" description="Midpoint of aponeurosis link 128 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="link[128].intact" valueReference="589" description="Whether aponeurosis link 128 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="link[129].x" valueReference="590" description="Midpoint of aponeurosis link 129 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="link[129].y" valueReference="591" description="Midpoint of aponeurosis link 129 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="link[129].z" valueReference="592" description="Midpoint of aponeurosis link 129 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="link[129].intact" valueReference="593" description="Whether aponeurosis link 129 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="link[130].x" valueReference="594" description="Midpoint of aponeurosis link 130 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="link[130].y" valueReference="595" description="Midpoint of aponeurosis link 130 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="link[130].z" valueReference="596" description="Midpoint of aponeurosis link 130 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="link[130].intact" valueReference="597" description="Whether aponeurosis link 130 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="knife.x" valueReference="598" description="Knife tip (the cutter&apos;s tool point), world x" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="knife.y" valueReference="599" description="Knife tip (the cutter&apos;s tool point), world y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="knife.z" valueReference="600" description="Knife tip (the cutter&apos;s tool point), world z" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="links_intact" valueReference="601" description="Number of intact aponeurosis links" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="opening" valueReference="602" description="Mean layer opening: mean over intact links of the y widening of the aponeurosis layer" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 604 -->
    <ScalarVariable name="meat.energy" valueReference="603" description="Meat mechanical energy: modal kinetic + strain + link springs" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 605 -->
    <ScalarVariable name="truth.link[1].x" valueReference="604" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 1 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 606 -->
    <ScalarVariable name="truth.link[1].y" valueReference="605" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 1 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 607 -->
    <ScalarVariable name="truth.link[1].z" valueReference="606" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 1 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 608 -->
    <ScalarVariable name="truth.link[1].intact" valueReference="607" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 1 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 609 -->
    <ScalarVariable name="truth.link[2].x" valueReference="608" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 2 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 610 -->
    <ScalarVariable name="truth.link[2].y" valueReference="609" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 2 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 611 -->
    <ScalarVariable name="truth.link[2].z" valueReference="610" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 2 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 612 -->
    <ScalarVariable name="truth.link[2].intact" valueReference="611" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 2 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 613 -->
    <ScalarVariable name="truth.link[3].x" valueReference="612" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 3 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 614 -->
    <ScalarVariable name="truth.link[3].y" valueReference="613" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 3 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 615 -->
    <ScalarVariable name="truth.link[3].z" valueReference="614" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 3 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 616 -->
    <ScalarVariable name="truth.link[3].intact" valueReference="615" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 3 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 617 -->
    <ScalarVariable name="truth.link[4].x" valueReference="616" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 4 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 618 -->
    <ScalarVariable name="truth.link[4].y" valueReference="617" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 4 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 619 -->
    <ScalarVariable name="truth.link[4].z" valueReference="618" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 4 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 620 -->
    <ScalarVariable name="truth.link[4].intact" valueReference="619" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 4 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 621 -->
    <ScalarVariable name="truth.link[5].x" valueReference="620" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 5 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 622 -->
    <ScalarVariable name="truth.link[5].y" valueReference="621" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 5 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 623 -->
    <ScalarVariable name="truth.link[5].z" valueReference="622" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 5 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 624 -->
    <ScalarVariable name="truth.link[5].intact" valueReference="623" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 5 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 625 -->
    <ScalarVariable name="truth.link[6].x" valueReference="624" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 6 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 626 -->
    <ScalarVariable name="truth.link[6].y" valueReference="625" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 6 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 627 -->
    <ScalarVariable name="truth.link[6].z" valueReference="626" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 6 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 628 -->
    <ScalarVariable name="truth.link[6].intact" valueReference="627" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 6 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 629 -->
    <ScalarVariable name="truth.link[7].x" valueReference="628" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 7 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 630 -->
    <ScalarVariable name="truth.link[7].y" valueReference="629" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 7 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 631 -->
    <ScalarVariable name="truth.link[7].z" valueReference="630" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 7 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 632 -->
    <ScalarVariable name="truth.link[7].intact" valueReference="631" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 7 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 633 -->
    <ScalarVariable name="truth.link[8].x" valueReference="632" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 8 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 634 -->
    <ScalarVariable name="truth.link[8].y" valueReference="633" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 8 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 635 -->
    <ScalarVariable name="truth.link[8].z" valueReference="634" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 8 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 636 -->
    <ScalarVariable name="truth.link[8].intact" valueReference="635" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 8 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 637 -->
    <ScalarVariable name="truth.link[9].x" valueReference="636" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 9 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 638 -->
    <ScalarVariable name="truth.link[9].y" valueReference="637" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 9 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 639 -->
    <ScalarVariable name="truth.link[9].z" valueReference="638" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 9 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 640 -->
    <ScalarVariable name="truth.link[9].intact" valueReference="639" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 9 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 641 -->
    <ScalarVariable name="truth.link[10].x" valueReference="640" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 10 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 642 -->
    <ScalarVariable name="truth.link[10].y" valueReference="641" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 10 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 643 -->
    <ScalarVariable name="truth.link[10].z" valueReference="642" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 10 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 644 -->
    <ScalarVariable name="truth.link[10].intact" valueReference="643" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 10 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 645 -->
    <ScalarVariable name="truth.link[11].x" valueReference="644" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 11 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 646 -->
    <ScalarVariable name="truth.link[11].y" valueReference="645" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 11 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 647 -->
    <ScalarVariable name="truth.link[11].z" valueReference="646" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 11 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 648 -->
    <ScalarVariable name="truth.link[11].intact" valueReference="647" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 11 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 649 -->
    <ScalarVariable name="truth.link[12].x" valueReference="648" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 12 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 650 -->
    <ScalarVariable name="truth.link[12].y" valueReference="649" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 12 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 651 -->
    <ScalarVariable name="truth.link[12].z" valueReference="650" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 12 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 652 -->
    <ScalarVariable name="truth.link[12].intact" valueReference="651" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 12 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 653 -->
    <ScalarVariable name="truth.link[13].x" valueReference="652" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 13 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 654 -->
    <ScalarVariable name="truth.link[13].y" valueReference="653" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 13 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 655 -->
    <ScalarVariable name="truth.link[13].z" valueReference="654" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 13 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 656 -->
    <ScalarVariable name="truth.link[13].intact" valueReference="655" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 13 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 657 -->
    <ScalarVariable name="truth.link[14].x" valueReference="656" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 14 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 658 -->
    <ScalarVariable name="truth.link[14].y" valueReference="657" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 14 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 659 -->
    <ScalarVariable name="truth.link[14].z" valueReference="658" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 14 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 660 -->
    <ScalarVariable name="truth.link[14].intact" valueReference="659" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 14 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 661 -->
    <ScalarVariable name="truth.link[15].x" valueReference="660" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 15 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 662 -->
    <ScalarVariable name="truth.link[15].y" valueReference="661" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 15 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 663 -->
    <ScalarVariable name="truth.link[15].z" valueReference="662" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 15 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 664 -->
    <ScalarVariable name="truth.link[15].intact" valueReference="663" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 15 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 665 -->
    <ScalarVariable name="truth.link[16].x" valueReference="664" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 16 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 666 -->
    <ScalarVariable name="truth.link[16].y" valueReference="665" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 16 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 667 -->
    <ScalarVariable name="truth.link[16].z" valueReference="666" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 16 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 668 -->
    <ScalarVariable name="truth.link[16].intact" valueReference="667" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 16 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 669 -->
    <ScalarVariable name="truth.link[17].x" valueReference="668" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 17 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 670 -->
    <ScalarVariable name="truth.link[17].y" valueReference="669" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 17 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 671 -->
    <ScalarVariable name="truth.link[17].z" valueReference="670" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 17 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 672 -->
    <ScalarVariable name="truth.link[17].intact" valueReference="671" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 17 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 673 -->
    <ScalarVariable name="truth.link[18].x" valueReference="672" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 18 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 674 -->
    <ScalarVariable name="truth.link[18].y" valueReference="673" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 18 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 675 -->
    <ScalarVariable name="truth.link[18].z" valueReference="674" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 18 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 676 -->
    <ScalarVariable name="truth.link[18].intact" valueReference="675" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 18 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 677 -->
    <ScalarVariable name="truth.link[19].x" valueReference="676" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 19 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 678 -->
    <ScalarVariable name="truth.link[19].y" valueReference="677" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 19 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 679 -->
    <ScalarVariable name="truth.link[19].z" valueReference="678" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 19 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 680 -->
    <ScalarVariable name="truth.link[19].intact" valueReference="679" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 19 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 681 -->
    <ScalarVariable name="truth.link[20].x" valueReference="680" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 20 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 682 -->
    <ScalarVariable name="truth.link[20].y" valueReference="681" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 20 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 683 -->
    <ScalarVariable name="truth.link[20].z" valueReference="682" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 20 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 684 -->
    <ScalarVariable name="truth.link[20].intact" valueReference="683" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 20 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 685 -->
    <ScalarVariable name="truth.link[21].x" valueReference="684" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 21 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 686 -->
    <ScalarVariable name="truth.link[21].y" valueReference="685" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 21 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 687 -->
    <ScalarVariable name="truth.link[21].z" valueReference="686" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 21 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 688 -->
    <ScalarVariable name="truth.link[21].intact" valueReference="687" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 21 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 689 -->
    <ScalarVariable name="truth.link[22].x" valueReference="688" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 22 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 690 -->
    <ScalarVariable name="truth.link[22].y" valueReference="689" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 22 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 691 -->
    <ScalarVariable name="truth.link[22].z" valueReference="690" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 22 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 692 -->
    <ScalarVariable name="truth.link[22].intact" valueReference="691" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 22 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 693 -->
    <ScalarVariable name="truth.link[23].x" valueReference="692" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 23 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 694 -->
    <ScalarVariable name="truth.link[23].y" valueReference="693" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 23 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 695 -->
    <ScalarVariable name="truth.link[23].z" valueReference="694" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 23 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 696 -->
    <ScalarVariable name="truth.link[23].intact" valueReference="695" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 23 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 697 -->
    <ScalarVariable name="truth.link[24].x" valueReference="696" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 24 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 698 -->
    <ScalarVariable name="truth.link[24].y" valueReference="697" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 24 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 699 -->
    <ScalarVariable name="truth.link[24].z" valueReference="698" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 24 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 700 -->
    <ScalarVariable name="truth.link[24].intact" valueReference="699" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 24 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 701 -->
    <ScalarVariable name="truth.link[25].x" valueReference="700" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 25 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 702 -->
    <ScalarVariable name="truth.link[25].y" valueReference="701" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 25 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 703 -->
    <ScalarVariable name="truth.link[25].z" valueReference="702" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 25 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 704 -->
    <ScalarVariable name="truth.link[25].intact" valueReference="703" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 25 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 705 -->
    <ScalarVariable name="truth.link[26].x" valueReference="704" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 26 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 706 -->
    <ScalarVariable name="truth.link[26].y" valueReference="705" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 26 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 707 -->
    <ScalarVariable name="truth.link[26].z" valueReference="706" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 26 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 708 -->
    <ScalarVariable name="truth.link[26].intact" valueReference="707" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 26 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 709 -->
    <ScalarVariable name="truth.link[27].x" valueReference="708" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 27 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 710 -->
    <ScalarVariable name="truth.link[27].y" valueReference="709" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 27 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 711 -->
    <ScalarVariable name="truth.link[27].z" valueReference="710" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 27 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 712 -->
    <ScalarVariable name="truth.link[27].intact" valueReference="711" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 27 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 713 -->
    <ScalarVariable name="truth.link[28].x" valueReference="712" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 28 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 714 -->
    <ScalarVariable name="truth.link[28].y" valueReference="713" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 28 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 715 -->
    <ScalarVariable name="truth.link[28].z" valueReference="714" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 28 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 716 -->
    <ScalarVariable name="truth.link[28].intact" valueReference="715" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 28 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 717 -->
    <ScalarVariable name="truth.link[29].x" valueReference="716" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 29 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 718 -->
    <ScalarVariable name="truth.link[29].y" valueReference="717" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 29 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 719 -->
    <ScalarVariable name="truth.link[29].z" valueReference="718" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 29 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 720 -->
    <ScalarVariable name="truth.link[29].intact" valueReference="719" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 29 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 721 -->
    <ScalarVariable name="truth.link[30].x" valueReference="720" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 30 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 722 -->
    <ScalarVariable name="truth.link[30].y" valueReference="721" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 30 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 723 -->
    <ScalarVariable name="truth.link[30].z" valueReference="722" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 30 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 724 -->
    <ScalarVariable name="truth.link[30].intact" valueReference="723" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 30 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 725 -->
    <ScalarVariable name="truth.link[31].x" valueReference="724" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 31 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 726 -->
    <ScalarVariable name="truth.link[31].y" valueReference="725" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 31 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 727 -->
    <ScalarVariable name="truth.link[31].z" valueReference="726" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 31 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 728 -->
    <ScalarVariable name="truth.link[31].intact" valueReference="727" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 31 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 729 -->
    <ScalarVariable name="truth.link[32].x" valueReference="728" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 32 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 730 -->
    <ScalarVariable name="truth.link[32].y" valueReference="729" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 32 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 731 -->
    <ScalarVariable name="truth.link[32].z" valueReference="730" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 32 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 732 -->
    <ScalarVariable name="truth.link[32].intact" valueReference="731" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 32 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 733 -->
    <ScalarVariable name="truth.link[33].x" valueReference="732" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 33 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 734 -->
    <ScalarVariable name="truth.link[33].y" valueReference="733" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 33 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 735 -->
    <ScalarVariable name="truth.link[33].z" valueReference="734" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 33 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 736 -->
    <ScalarVariable name="truth.link[33].intact" valueReference="735" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 33 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 737 -->
    <ScalarVariable name="truth.link[34].x" valueReference="736" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 34 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 738 -->
    <ScalarVariable name="truth.link[34].y" valueReference="737" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 34 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 739 -->
    <ScalarVariable name="truth.link[34].z" valueReference="738" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 34 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 740 -->
    <ScalarVariable name="truth.link[34].intact" valueReference="739" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 34 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 741 -->
    <ScalarVariable name="truth.link[35].x" valueReference="740" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 35 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 742 -->
    <ScalarVariable name="truth.link[35].y" valueReference="741" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 35 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 743 -->
    <ScalarVariable name="truth.link[35].z" valueReference="742" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 35 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 744 -->
    <ScalarVariable name="truth.link[35].intact" valueReference="743" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 35 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 745 -->
    <ScalarVariable name="truth.link[36].x" valueReference="744" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 36 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 746 -->
    <ScalarVariable name="truth.link[36].y" valueReference="745" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 36 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 747 -->
    <ScalarVariable name="truth.link[36].z" valueReference="746" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 36 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 748 -->
    <ScalarVariable name="truth.link[36].intact" valueReference="747" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 36 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 749 -->
    <ScalarVariable name="truth.link[37].x" valueReference="748" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 37 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 750 -->
    <ScalarVariable name="truth.link[37].y" valueReference="749" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 37 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 751 -->
    <ScalarVariable name="truth.link[37].z" valueReference="750" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 37 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 752 -->
    <ScalarVariable name="truth.link[37].intact" valueReference="751" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 37 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 753 -->
    <ScalarVariable name="truth.link[38].x" valueReference="752" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 38 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 754 -->
    <ScalarVariable name="truth.link[38].y" valueReference="753" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 38 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 755 -->
    <ScalarVariable name="truth.link[38].z" valueReference="754" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 38 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 756 -->
    <ScalarVariable name="truth.link[38].intact" valueReference="755" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 38 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 757 -->
    <ScalarVariable name="truth.link[39].x" valueReference="756" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 39 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 758 -->
    <ScalarVariable name="truth.link[39].y" valueReference="757" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 39 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 759 -->
    <ScalarVariable name="truth.link[39].z" valueReference="758" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 39 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 760 -->
    <ScalarVariable name="truth.link[39].intact" valueReference="759" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 39 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 761 -->
    <ScalarVariable name="truth.link[40].x" valueReference="760" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 40 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 762 -->
    <ScalarVariable name="truth.link[40].y" valueReference="761" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 40 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 763 -->
    <ScalarVariable name="truth.link[40].z" valueReference="762" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 40 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 764 -->
    <ScalarVariable name="truth.link[40].intact" valueReference="763" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 40 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 765 -->
    <ScalarVariable name="truth.link[41].x" valueReference="764" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 41 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 766 -->
    <ScalarVariable name="truth.link[41].y" valueReference="765" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 41 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 767 -->
    <ScalarVariable name="truth.link[41].z" valueReference="766" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 41 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 768 -->
    <ScalarVariable name="truth.link[41].intact" valueReference="767" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 41 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 769 -->
    <ScalarVariable name="truth.link[42].x" valueReference="768" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 42 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 770 -->
    <ScalarVariable name="truth.link[42].y" valueReference="769" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 42 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 771 -->
    <ScalarVariable name="truth.link[42].z" valueReference="770" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 42 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 772 -->
    <ScalarVariable name="truth.link[42].intact" valueReference="771" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 42 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 773 -->
    <ScalarVariable name="truth.link[43].x" valueReference="772" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 43 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 774 -->
    <ScalarVariable name="truth.link[43].y" valueReference="773" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 43 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 775 -->
    <ScalarVariable name="truth.link[43].z" valueReference="774" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 43 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 776 -->
    <ScalarVariable name="truth.link[43].intact" valueReference="775" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 43 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 777 -->
    <ScalarVariable name="truth.link[44].x" valueReference="776" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 44 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 778 -->
    <ScalarVariable name="truth.link[44].y" valueReference="777" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 44 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 779 -->
    <ScalarVariable name="truth.link[44].z" valueReference="778" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 44 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 780 -->
    <ScalarVariable name="truth.link[44].intact" valueReference="779" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 44 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 781 -->
    <ScalarVariable name="truth.link[45].x" valueReference="780" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 45 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 782 -->
    <ScalarVariable name="truth.link[45].y" valueReference="781" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 45 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 783 -->
    <ScalarVariable name="truth.link[45].z" valueReference="782" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 45 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 784 -->
    <ScalarVariable name="truth.link[45].intact" valueReference="783" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 45 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 785 -->
    <ScalarVariable name="truth.link[46].x" valueReference="784" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 46 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 786 -->
    <ScalarVariable name="truth.link[46].y" valueReference="785" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 46 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 787 -->
    <ScalarVariable name="truth.link[46].z" valueReference="786" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 46 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 788 -->
    <ScalarVariable name="truth.link[46].intact" valueReference="787" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 46 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 789 -->
    <ScalarVariable name="truth.link[47].x" valueReference="788" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 47 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 790 -->
    <ScalarVariable name="truth.link[47].y" valueReference="789" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 47 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 791 -->
    <ScalarVariable name="truth.link[47].z" valueReference="790" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 47 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 792 -->
    <ScalarVariable name="truth.link[47].intact" valueReference="791" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 47 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 793 -->
    <ScalarVariable name="truth.link[48].x" valueReference="792" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 48 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 794 -->
    <ScalarVariable name="truth.link[48].y" valueReference="793" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 48 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 795 -->
    <ScalarVariable name="truth.link[48].z" valueReference="794" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 48 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 796 -->
    <ScalarVariable name="truth.link[48].intact" valueReference="795" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 48 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 797 -->
    <ScalarVariable name="truth.link[49].x" valueReference="796" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 49 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 798 -->
    <ScalarVariable name="truth.link[49].y" valueReference="797" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 49 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 799 -->
    <ScalarVariable name="truth.link[49].z" valueReference="798" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 49 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 800 -->
    <ScalarVariable name="truth.link[49].intact" valueReference="799" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 49 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 801 -->
    <ScalarVariable name="truth.link[50].x" valueReference="800" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 50 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 802 -->
    <ScalarVariable name="truth.link[50].y" valueReference="801" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 50 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 803 -->
    <ScalarVariable name="truth.link[50].z" valueReference="802" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 50 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 804 -->
    <ScalarVariable name="truth.link[50].intact" valueReference="803" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 50 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 805 -->
    <ScalarVariable name="truth.link[51].x" valueReference="804" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 51 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 806 -->
    <ScalarVariable name="truth.link[51].y" valueReference="805" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 51 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 807 -->
    <ScalarVariable name="truth.link[51].z" valueReference="806" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 51 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 808 -->
    <ScalarVariable name="truth.link[51].intact" valueReference="807" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 51 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 809 -->
    <ScalarVariable name="truth.link[52].x" valueReference="808" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 52 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 810 -->
    <ScalarVariable name="truth.link[52].y" valueReference="809" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 52 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 811 -->
    <ScalarVariable name="truth.link[52].z" valueReference="810" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 52 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 812 -->
    <ScalarVariable name="truth.link[52].intact" valueReference="811" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 52 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 813 -->
    <ScalarVariable name="truth.link[53].x" valueReference="812" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 53 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 814 -->
    <ScalarVariable name="truth.link[53].y" valueReference="813" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 53 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 815 -->
    <ScalarVariable name="truth.link[53].z" valueReference="814" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 53 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 816 -->
    <ScalarVariable name="truth.link[53].intact" valueReference="815" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 53 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 817 -->
    <ScalarVariable name="truth.link[54].x" valueReference="816" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 54 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 818 -->
    <ScalarVariable name="truth.link[54].y" valueReference="817" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 54 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 819 -->
    <ScalarVariable name="truth.link[54].z" valueReference="818" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 54 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 820 -->
    <ScalarVariable name="truth.link[54].intact" valueReference="819" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 54 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 821 -->
    <ScalarVariable name="truth.link[55].x" valueReference="820" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 55 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 822 -->
    <ScalarVariable name="truth.link[55].y" valueReference="821" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 55 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 823 -->
    <ScalarVariable name="truth.link[55].z" valueReference="822" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 55 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 824 -->
    <ScalarVariable name="truth.link[55].intact" valueReference="823" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 55 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 825 -->
    <ScalarVariable name="truth.link[56].x" valueReference="824" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 56 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 826 -->
    <ScalarVariable name="truth.link[56].y" valueReference="825" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 56 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 827 -->
    <ScalarVariable name="truth.link[56].z" valueReference="826" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 56 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 828 -->
    <ScalarVariable name="truth.link[56].intact" valueReference="827" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 56 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 829 -->
    <ScalarVariable name="truth.link[57].x" valueReference="828" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 57 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 830 -->
    <ScalarVariable name="truth.link[57].y" valueReference="829" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 57 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 831 -->
    <ScalarVariable name="truth.link[57].z" valueReference="830" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 57 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 832 -->
    <ScalarVariable name="truth.link[57].intact" valueReference="831" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 57 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 833 -->
    <ScalarVariable name="truth.link[58].x" valueReference="832" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 58 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 834 -->
    <ScalarVariable name="truth.link[58].y" valueReference="833" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 58 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 835 -->
    <ScalarVariable name="truth.link[58].z" valueReference="834" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 58 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 836 -->
    <ScalarVariable name="truth.link[58].intact" valueReference="835" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 58 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 837 -->
    <ScalarVariable name="truth.link[59].x" valueReference="836" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 59 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 838 -->
    <ScalarVariable name="truth.link[59].y" valueReference="837" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 59 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 839 -->
    <ScalarVariable name="truth.link[59].z" valueReference="838" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 59 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 840 -->
    <ScalarVariable name="truth.link[59].intact" valueReference="839" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 59 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 841 -->
    <ScalarVariable name="truth.link[60].x" valueReference="840" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 60 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 842 -->
    <ScalarVariable name="truth.link[60].y" valueReference="841" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 60 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 843 -->
    <ScalarVariable name="truth.link[60].z" valueReference="842" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 60 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 844 -->
    <ScalarVariable name="truth.link[60].intact" valueReference="843" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 60 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 845 -->
    <ScalarVariable name="truth.link[61].x" valueReference="844" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 61 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 846 -->
    <ScalarVariable name="truth.link[61].y" valueReference="845" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 61 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 847 -->
    <ScalarVariable name="truth.link[61].z" valueReference="846" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 61 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 848 -->
    <ScalarVariable name="truth.link[61].intact" valueReference="847" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 61 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 849 -->
    <ScalarVariable name="truth.link[62].x" valueReference="848" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 62 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 850 -->
    <ScalarVariable name="truth.link[62].y" valueReference="849" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 62 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 851 -->
    <ScalarVariable name="truth.link[62].z" valueReference="850" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 62 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 852 -->
    <ScalarVariable name="truth.link[62].intact" valueReference="851" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 62 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 853 -->
    <ScalarVariable name="truth.link[63].x" valueReference="852" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 63 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 854 -->
    <ScalarVariable name="truth.link[63].y" valueReference="853" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 63 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 855 -->
    <ScalarVariable name="truth.link[63].z" valueReference="854" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 63 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 856 -->
    <ScalarVariable name="truth.link[63].intact" valueReference="855" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 63 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 857 -->
    <ScalarVariable name="truth.link[64].x" valueReference="856" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 64 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 858 -->
    <ScalarVariable name="truth.link[64].y" valueReference="857" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 64 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 859 -->
    <ScalarVariable name="truth.link[64].z" valueReference="858" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 64 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 860 -->
    <ScalarVariable name="truth.link[64].intact" valueReference="859" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 64 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 861 -->
    <ScalarVariable name="truth.link[65].x" valueReference="860" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 65 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 862 -->
    <ScalarVariable name="truth.link[65].y" valueReference="861" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 65 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 863 -->
    <ScalarVariable name="truth.link[65].z" valueReference="862" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 65 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 864 -->
    <ScalarVariable name="truth.link[65].intact" valueReference="863" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 65 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 865 -->
    <ScalarVariable name="truth.link[66].x" valueReference="864" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 66 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 866 -->
    <ScalarVariable name="truth.link[66].y" valueReference="865" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 66 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 867 -->
    <ScalarVariable name="truth.link[66].z" valueReference="866" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 66 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 868 -->
    <ScalarVariable name="truth.link[66].intact" valueReference="867" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 66 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 869 -->
    <ScalarVariable name="truth.link[67].x" valueReference="868" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 67 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 870 -->
    <ScalarVariable name="truth.link[67].y" valueReference="869" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 67 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 871 -->
    <ScalarVariable name="truth.link[67].z" valueReference="870" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 67 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 872 -->
    <ScalarVariable name="truth.link[67].intact" valueReference="871" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 67 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 873 -->
    <ScalarVariable name="truth.link[68].x" valueReference="872" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 68 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 874 -->
    <ScalarVariable name="truth.link[68].y" valueReference="873" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 68 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 875 -->
    <ScalarVariable name="truth.link[68].z" valueReference="874" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 68 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 876 -->
    <ScalarVariable name="truth.link[68].intact" valueReference="875" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 68 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 877 -->
    <ScalarVariable name="truth.link[69].x" valueReference="876" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 69 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 878 -->
    <ScalarVariable name="truth.link[69].y" valueReference="877" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 69 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 879 -->
    <ScalarVariable name="truth.link[69].z" valueReference="878" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 69 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 880 -->
    <ScalarVariable name="truth.link[69].intact" valueReference="879" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 69 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 881 -->
    <ScalarVariable name="truth.link[70].x" valueReference="880" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 70 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 882 -->
    <ScalarVariable name="truth.link[70].y" valueReference="881" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 70 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 883 -->
    <ScalarVariable name="truth.link[70].z" valueReference="882" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 70 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 884 -->
    <ScalarVariable name="truth.link[70].intact" valueReference="883" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 70 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 885 -->
    <ScalarVariable name="truth.link[71].x" valueReference="884" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 71 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 886 -->
    <ScalarVariable name="truth.link[71].y" valueReference="885" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 71 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 887 -->
    <ScalarVariable name="truth.link[71].z" valueReference="886" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 71 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 888 -->
    <ScalarVariable name="truth.link[71].intact" valueReference="887" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 71 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 889 -->
    <ScalarVariable name="truth.link[72].x" valueReference="888" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 72 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 890 -->
    <ScalarVariable name="truth.link[72].y" valueReference="889" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 72 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 891 -->
    <ScalarVariable name="truth.link[72].z" valueReference="890" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 72 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 892 -->
    <ScalarVariable name="truth.link[72].intact" valueReference="891" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 72 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 893 -->
    <ScalarVariable name="truth.link[73].x" valueReference="892" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 73 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 894 -->
    <ScalarVariable name="truth.link[73].y" valueReference="893" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 73 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 895 -->
    <ScalarVariable name="truth.link[73].z" valueReference="894" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 73 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 896 -->
    <ScalarVariable name="truth.link[73].intact" valueReference="895" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 73 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 897 -->
    <ScalarVariable name="truth.link[74].x" valueReference="896" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 74 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 898 -->
    <ScalarVariable name="truth.link[74].y" valueReference="897" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 74 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 899 -->
    <ScalarVariable name="truth.link[74].z" valueReference="898" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 74 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 900 -->
    <ScalarVariable name="truth.link[74].intact" valueReference="899" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 74 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 901 -->
    <ScalarVariable name="truth.link[75].x" valueReference="900" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 75 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 902 -->
    <ScalarVariable name="truth.link[75].y" valueReference="901" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 75 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 903 -->
    <ScalarVariable name="truth.link[75].z" valueReference="902" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 75 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 904 -->
    <ScalarVariable name="truth.link[75].intact" valueReference="903" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 75 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 905 -->
    <ScalarVariable name="truth.link[76].x" valueReference="904" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 76 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 906 -->
    <ScalarVariable name="truth.link[76].y" valueReference="905" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 76 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 907 -->
    <ScalarVariable name="truth.link[76].z" valueReference="906" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 76 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 908 -->
    <ScalarVariable name="truth.link[76].intact" valueReference="907" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 76 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 909 -->
    <ScalarVariable name="truth.link[77].x" valueReference="908" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 77 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 910 -->
    <ScalarVariable name="truth.link[77].y" valueReference="909" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 77 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 911 -->
    <ScalarVariable name="truth.link[77].z" valueReference="910" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 77 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 912 -->
    <ScalarVariable name="truth.link[77].intact" valueReference="911" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 77 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 913 -->
    <ScalarVariable name="truth.link[78].x" valueReference="912" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 78 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 914 -->
    <ScalarVariable name="truth.link[78].y" valueReference="913" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 78 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 915 -->
    <ScalarVariable name="truth.link[78].z" valueReference="914" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 78 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 916 -->
    <ScalarVariable name="truth.link[78].intact" valueReference="915" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 78 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 917 -->
    <ScalarVariable name="truth.link[79].x" valueReference="916" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 79 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 918 -->
    <ScalarVariable name="truth.link[79].y" valueReference="917" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 79 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 919 -->
    <ScalarVariable name="truth.link[79].z" valueReference="918" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 79 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 920 -->
    <ScalarVariable name="truth.link[79].intact" valueReference="919" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 79 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 921 -->
    <ScalarVariable name="truth.link[80].x" valueReference="920" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 80 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 922 -->
    <ScalarVariable name="truth.link[80].y" valueReference="921" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 80 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 923 -->
    <ScalarVariable name="truth.link[80].z" valueReference="922" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 80 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 924 -->
    <ScalarVariable name="truth.link[80].intact" valueReference="923" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 80 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 925 -->
    <ScalarVariable name="truth.link[81].x" valueReference="924" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 81 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 926 -->
    <ScalarVariable name="truth.link[81].y" valueReference="925" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 81 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 927 -->
    <ScalarVariable name="truth.link[81].z" valueReference="926" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 81 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 928 -->
    <ScalarVariable name="truth.link[81].intact" valueReference="927" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 81 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 929 -->
    <ScalarVariable name="truth.link[82].x" valueReference="928" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 82 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 930 -->
    <ScalarVariable name="truth.link[82].y" valueReference="929" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 82 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 931 -->
    <ScalarVariable name="truth.link[82].z" valueReference="930" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 82 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 932 -->
    <ScalarVariable name="truth.link[82].intact" valueReference="931" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 82 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 933 -->
    <ScalarVariable name="truth.link[83].x" valueReference="932" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 83 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 934 -->
    <ScalarVariable name="truth.link[83].y" valueReference="933" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 83 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 935 -->
    <ScalarVariable name="truth.link[83].z" valueReference="934" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 83 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 936 -->
    <ScalarVariable name="truth.link[83].intact" valueReference="935" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 83 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 937 -->
    <ScalarVariable name="truth.link[84].x" valueReference="936" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 84 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 938 -->
    <ScalarVariable name="truth.link[84].y" valueReference="937" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 84 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 939 -->
    <ScalarVariable name="truth.link[84].z" valueReference="938" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 84 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 940 -->
    <ScalarVariable name="truth.link[84].intact" valueReference="939" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 84 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 941 -->
    <ScalarVariable name="truth.link[85].x" valueReference="940" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 85 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 942 -->
    <ScalarVariable name="truth.link[85].y" valueReference="941" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 85 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 943 -->
    <ScalarVariable name="truth.link[85].z" valueReference="942" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 85 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 944 -->
    <ScalarVariable name="truth.link[85].intact" valueReference="943" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 85 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 945 -->
    <ScalarVariable name="truth.link[86].x" valueReference="944" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 86 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 946 -->
    <ScalarVariable name="truth.link[86].y" valueReference="945" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 86 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 947 -->
    <ScalarVariable name="truth.link[86].z" valueReference="946" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 86 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 948 -->
    <ScalarVariable name="truth.link[86].intact" valueReference="947" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 86 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 949 -->
    <ScalarVariable name="truth.link[87].x" valueReference="948" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 87 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 950 -->
    <ScalarVariable name="truth.link[87].y" valueReference="949" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 87 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 951 -->
    <ScalarVariable name="truth.link[87].z" valueReference="950" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 87 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 952 -->
    <ScalarVariable name="truth.link[87].intact" valueReference="951" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 87 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 953 -->
    <ScalarVariable name="truth.link[88].x" valueReference="952" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 88 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 954 -->
    <ScalarVariable name="truth.link[88].y" valueReference="953" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 88 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 955 -->
    <ScalarVariable name="truth.link[88].z" valueReference="954" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 88 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 956 -->
    <ScalarVariable name="truth.link[88].intact" valueReference="955" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 88 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 957 -->
    <ScalarVariable name="truth.link[89].x" valueReference="956" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 89 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 958 -->
    <ScalarVariable name="truth.link[89].y" valueReference="957" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 89 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 959 -->
    <ScalarVariable name="truth.link[89].z" valueReference="958" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 89 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 960 -->
    <ScalarVariable name="truth.link[89].intact" valueReference="959" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 89 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 961 -->
    <ScalarVariable name="truth.link[90].x" valueReference="960" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 90 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 962 -->
    <ScalarVariable name="truth.link[90].y" valueReference="961" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 90 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 963 -->
    <ScalarVariable name="truth.link[90].z" valueReference="962" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 90 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 964 -->
    <ScalarVariable name="truth.link[90].intact" valueReference="963" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 90 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 965 -->
    <ScalarVariable name="truth.link[91].x" valueReference="964" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 91 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 966 -->
    <ScalarVariable name="truth.link[91].y" valueReference="965" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 91 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 967 -->
    <ScalarVariable name="truth.link[91].z" valueReference="966" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 91 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 968 -->
    <ScalarVariable name="truth.link[91].intact" valueReference="967" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 91 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 969 -->
    <ScalarVariable name="truth.link[92].x" valueReference="968" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 92 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 970 -->
    <ScalarVariable name="truth.link[92].y" valueReference="969" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 92 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 971 -->
    <ScalarVariable name="truth.link[92].z" valueReference="970" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 92 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 972 -->
    <ScalarVariable name="truth.link[92].intact" valueReference="971" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 92 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 973 -->
    <ScalarVariable name="truth.link[93].x" valueReference="972" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 93 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 974 -->
    <ScalarVariable name="truth.link[93].y" valueReference="973" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 93 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 975 -->
    <ScalarVariable name="truth.link[93].z" valueReference="974" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 93 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 976 -->
    <ScalarVariable name="truth.link[93].intact" valueReference="975" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 93 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 977 -->
    <ScalarVariable name="truth.link[94].x" valueReference="976" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 94 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 978 -->
    <ScalarVariable name="truth.link[94].y" valueReference="977" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 94 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 979 -->
    <ScalarVariable name="truth.link[94].z" valueReference="978" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 94 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 980 -->
    <ScalarVariable name="truth.link[94].intact" valueReference="979" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 94 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 981 -->
    <ScalarVariable name="truth.link[95].x" valueReference="980" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 95 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 982 -->
    <ScalarVariable name="truth.link[95].y" valueReference="981" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 95 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 983 -->
    <ScalarVariable name="truth.link[95].z" valueReference="982" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 95 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 984 -->
    <ScalarVariable name="truth.link[95].intact" valueReference="983" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 95 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 985 -->
    <ScalarVariable name="truth.link[96].x" valueReference="984" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 96 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 986 -->
    <ScalarVariable name="truth.link[96].y" valueReference="985" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 96 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 987 -->
    <ScalarVariable name="truth.link[96].z" valueReference="986" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 96 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 988 -->
    <ScalarVariable name="truth.link[96].intact" valueReference="987" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 96 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 989 -->
    <ScalarVariable name="truth.link[97].x" valueReference="988" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 97 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 990 -->
    <ScalarVariable name="truth.link[97].y" valueReference="989" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 97 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 991 -->
    <ScalarVariable name="truth.link[97].z" valueReference="990" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 97 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 992 -->
    <ScalarVariable name="truth.link[97].intact" valueReference="991" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 97 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 993 -->
    <ScalarVariable name="truth.link[98].x" valueReference="992" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 98 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 994 -->
    <ScalarVariable name="truth.link[98].y" valueReference="993" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 98 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 995 -->
    <ScalarVariable name="truth.link[98].z" valueReference="994" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 98 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 996 -->
    <ScalarVariable name="truth.link[98].intact" valueReference="995" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 98 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 997 -->
    <ScalarVariable name="truth.link[99].x" valueReference="996" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 99 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 998 -->
    <ScalarVariable name="truth.link[99].y" valueReference="997" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 99 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 999 -->
    <ScalarVariable name="truth.link[99].z" valueReference="998" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 99 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1000 -->
    <ScalarVariable name="truth.link[99].intact" valueReference="999" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 99 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1001 -->
    <ScalarVariable name="truth.link[100].x" valueReference="1000" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 100 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1002 -->
    <ScalarVariable name="truth.link[100].y" valueReference="1001" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 100 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1003 -->
    <ScalarVariable name="truth.link[100].z" valueReference="1002" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 100 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1004 -->
    <ScalarVariable name="truth.link[100].intact" valueReference="1003" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 100 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1005 -->
    <ScalarVariable name="truth.link[101].x" valueReference="1004" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 101 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1006 -->
    <ScalarVariable name="truth.link[101].y" valueReference="1005" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 101 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1007 -->
    <ScalarVariable name="truth.link[101].z" valueReference="1006" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 101 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1008 -->
    <ScalarVariable name="truth.link[101].intact" valueReference="1007" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 101 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1009 -->
    <ScalarVariable name="truth.link[102].x" valueReference="1008" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 102 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1010 -->
    <ScalarVariable name="truth.link[102].y" valueReference="1009" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 102 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1011 -->
    <ScalarVariable name="truth.link[102].z" valueReference="1010" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 102 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1012 -->
    <ScalarVariable name="truth.link[102].intact" valueReference="1011" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 102 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1013 -->
    <ScalarVariable name="truth.link[103].x" valueReference="1012" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 103 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1014 -->
    <ScalarVariable name="truth.link[103].y" valueReference="1013" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 103 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1015 -->
    <ScalarVariable name="truth.link[103].z" valueReference="1014" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 103 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1016 -->
    <ScalarVariable name="truth.link[103].intact" valueReference="1015" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 103 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1017 -->
    <ScalarVariable name="truth.link[104].x" valueReference="1016" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 104 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1018 -->
    <ScalarVariable name="truth.link[104].y" valueReference="1017" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 104 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1019 -->
    <ScalarVariable name="truth.link[104].z" valueReference="1018" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 104 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1020 -->
    <ScalarVariable name="truth.link[104].intact" valueReference="1019" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 104 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1021 -->
    <ScalarVariable name="truth.link[105].x" valueReference="1020" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 105 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1022 -->
    <ScalarVariable name="truth.link[105].y" valueReference="1021" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 105 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1023 -->
    <ScalarVariable name="truth.link[105].z" valueReference="1022" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 105 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1024 -->
    <ScalarVariable name="truth.link[105].intact" valueReference="1023" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 105 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1025 -->
    <ScalarVariable name="truth.link[106].x" valueReference="1024" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 106 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1026 -->
    <ScalarVariable name="truth.link[106].y" valueReference="1025" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 106 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1027 -->
    <ScalarVariable name="truth.link[106].z" valueReference="1026" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 106 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1028 -->
    <ScalarVariable name="truth.link[106].intact" valueReference="1027" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 106 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1029 -->
    <ScalarVariable name="truth.link[107].x" valueReference="1028" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 107 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1030 -->
    <ScalarVariable name="truth.link[107].y" valueReference="1029" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 107 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1031 -->
    <ScalarVariable name="truth.link[107].z" valueReference="1030" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 107 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1032 -->
    <ScalarVariable name="truth.link[107].intact" valueReference="1031" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 107 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1033 -->
    <ScalarVariable name="truth.link[108].x" valueReference="1032" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 108 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1034 -->
    <ScalarVariable name="truth.link[108].y" valueReference="1033" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 108 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1035 -->
    <ScalarVariable name="truth.link[108].z" valueReference="1034" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 108 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1036 -->
    <ScalarVariable name="truth.link[108].intact" valueReference="1035" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 108 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1037 -->
    <ScalarVariable name="truth.link[109].x" valueReference="1036" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 109 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1038 -->
    <ScalarVariable name="truth.link[109].y" valueReference="1037" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 109 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1039 -->
    <ScalarVariable name="truth.link[109].z" valueReference="1038" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 109 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1040 -->
    <ScalarVariable name="truth.link[109].intact" valueReference="1039" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 109 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1041 -->
    <ScalarVariable name="truth.link[110].x" valueReference="1040" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 110 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1042 -->
    <ScalarVariable name="truth.link[110].y" valueReference="1041" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 110 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1043 -->
    <ScalarVariable name="truth.link[110].z" valueReference="1042" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 110 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1044 -->
    <ScalarVariable name="truth.link[110].intact" valueReference="1043" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 110 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1045 -->
    <ScalarVariable name="truth.link[111].x" valueReference="1044" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 111 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1046 -->
    <ScalarVariable name="truth.link[111].y" valueReference="1045" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 111 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1047 -->
    <ScalarVariable name="truth.link[111].z" valueReference="1046" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 111 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1048 -->
    <ScalarVariable name="truth.link[111].intact" valueReference="1047" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 111 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1049 -->
    <ScalarVariable name="truth.link[112].x" valueReference="1048" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 112 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1050 -->
    <ScalarVariable name="truth.link[112].y" valueReference="1049" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 112 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1051 -->
    <ScalarVariable name="truth.link[112].z" valueReference="1050" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 112 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1052 -->
    <ScalarVariable name="truth.link[112].intact" valueReference="1051" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 112 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1053 -->
    <ScalarVariable name="truth.link[113].x" valueReference="1052" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 113 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1054 -->
    <ScalarVariable name="truth.link[113].y" valueReference="1053" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 113 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1055 -->
    <ScalarVariable name="truth.link[113].z" valueReference="1054" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 113 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1056 -->
    <ScalarVariable name="truth.link[113].intact" valueReference="1055" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 113 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1057 -->
    <ScalarVariable name="truth.link[114].x" valueReference="1056" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 114 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1058 -->
    <ScalarVariable name="truth.link[114].y" valueReference="1057" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 114 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1059 -->
    <ScalarVariable name="truth.link[114].z" valueReference="1058" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 114 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1060 -->
    <ScalarVariable name="truth.link[114].intact" valueReference="1059" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 114 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1061 -->
    <ScalarVariable name="truth.link[115].x" valueReference="1060" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 115 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1062 -->
    <ScalarVariable name="truth.link[115].y" valueReference="1061" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 115 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1063 -->
    <ScalarVariable name="truth.link[115].z" valueReference="1062" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 115 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1064 -->
    <ScalarVariable name="truth.link[115].intact" valueReference="1063" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 115 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1065 -->
    <ScalarVariable name="truth.link[116].x" valueReference="1064" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 116 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1066 -->
    <ScalarVariable name="truth.link[116].y" valueReference="1065" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 116 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1067 -->
    <ScalarVariable name="truth.link[116].z" valueReference="1066" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 116 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1068 -->
    <ScalarVariable name="truth.link[116].intact" valueReference="1067" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 116 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1069 -->
    <ScalarVariable name="truth.link[117].x" valueReference="1068" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 117 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1070 -->
    <ScalarVariable name="truth.link[117].y" valueReference="1069" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 117 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1071 -->
    <ScalarVariable name="truth.link[117].z" valueReference="1070" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 117 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1072 -->
    <ScalarVariable name="truth.link[117].intact" valueReference="1071" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 117 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1073 -->
    <ScalarVariable name="truth.link[118].x" valueReference="1072" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 118 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1074 -->
    <ScalarVariable name="truth.link[118].y" valueReference="1073" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 118 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1075 -->
    <ScalarVariable name="truth.link[118].z" valueReference="1074" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 118 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1076 -->
    <ScalarVariable name="truth.link[118].intact" valueReference="1075" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 118 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1077 -->
    <ScalarVariable name="truth.link[119].x" valueReference="1076" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 119 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1078 -->
    <ScalarVariable name="truth.link[119].y" valueReference="1077" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 119 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1079 -->
    <ScalarVariable name="truth.link[119].z" valueReference="1078" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 119 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1080 -->
    <ScalarVariable name="truth.link[119].intact" valueReference="1079" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 119 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1081 -->
    <ScalarVariable name="truth.link[120].x" valueReference="1080" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 120 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1082 -->
    <ScalarVariable name="truth.link[120].y" valueReference="1081" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 120 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1083 -->
    <ScalarVariable name="truth.link[120].z" valueReference="1082" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 120 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1084 -->
    <ScalarVariable name="truth.link[120].intact" valueReference="1083" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 120 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1085 -->
    <ScalarVariable name="truth.link[121].x" valueReference="1084" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 121 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1086 -->
    <ScalarVariable name="truth.link[121].y" valueReference="1085" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 121 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1087 -->
    <ScalarVariable name="truth.link[121].z" valueReference="1086" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 121 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1088 -->
    <ScalarVariable name="truth.link[121].intact" valueReference="1087" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 121 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1089 -->
    <ScalarVariable name="truth.link[122].x" valueReference="1088" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 122 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1090 -->
    <ScalarVariable name="truth.link[122].y" valueReference="1089" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 122 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1091 -->
    <ScalarVariable name="truth.link[122].z" valueReference="1090" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 122 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1092 -->
    <ScalarVariable name="truth.link[122].intact" valueReference="1091" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 122 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1093 -->
    <ScalarVariable name="truth.link[123].x" valueReference="1092" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 123 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1094 -->
    <ScalarVariable name="truth.link[123].y" valueReference="1093" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 123 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1095 -->
    <ScalarVariable name="truth.link[123].z" valueReference="1094" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 123 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1096 -->
    <ScalarVariable name="truth.link[123].intact" valueReference="1095" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 123 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1097 -->
    <ScalarVariable name="truth.link[124].x" valueReference="1096" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 124 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1098 -->
    <ScalarVariable name="truth.link[124].y" valueReference="1097" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 124 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1099 -->
    <ScalarVariable name="truth.link[124].z" valueReference="1098" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 124 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1100 -->
    <ScalarVariable name="truth.link[124].intact" valueReference="1099" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 124 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1101 -->
    <ScalarVariable name="truth.link[125].x" valueReference="1100" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 125 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1102 -->
    <ScalarVariable name="truth.link[125].y" valueReference="1101" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 125 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1103 -->
    <ScalarVariable name="truth.link[125].z" valueReference="1102" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 125 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1104 -->
    <ScalarVariable name="truth.link[125].intact" valueReference="1103" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 125 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1105 -->
    <ScalarVariable name="truth.link[126].x" valueReference="1104" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 126 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1106 -->
    <ScalarVariable name="truth.link[126].y" valueReference="1105" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 126 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1107 -->
    <ScalarVariable name="truth.link[126].z" valueReference="1106" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 126 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1108 -->
    <ScalarVariable name="truth.link[126].intact" valueReference="1107" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 126 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1109 -->
    <ScalarVariable name="truth.link[127].x" valueReference="1108" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 127 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1110 -->
    <ScalarVariable name="truth.link[127].y" valueReference="1109" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 127 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1111 -->
    <ScalarVariable name="truth.link[127].z" valueReference="1110" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 127 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1112 -->
    <ScalarVariable name="truth.link[127].intact" valueReference="1111" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 127 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1113 -->
    <ScalarVariable name="truth.link[128].x" valueReference="1112" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 128 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1114 -->
    <ScalarVariable name="truth.link[128].y" valueReference="1113" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 128 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1115 -->
    <ScalarVariable name="truth.link[128].z" valueReference="1114" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 128 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1116 -->
    <ScalarVariable name="truth.link[128].intact" valueReference="1115" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 128 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1117 -->
    <ScalarVariable name="truth.link[129].x" valueReference="1116" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 129 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1118 -->
    <ScalarVariable name="truth.link[129].y" valueReference="1117" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 129 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1119 -->
    <ScalarVariable name="truth.link[129].z" valueReference="1118" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 129 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1120 -->
    <ScalarVariable name="truth.link[129].intact" valueReference="1119" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 129 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 1121 -->
    <ScalarVariable name="truth.link[130].x" valueReference="1120" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 130 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1122 -->
    <ScalarVariable name="truth.link[130].y" valueReference="1121" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 130 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1123 -->
    <ScalarVariable name="truth.link[130].z" valueReference="1122" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Midpoint of aponeurosis link 130 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 1124 -->
    <ScalarVariable name="truth.link[130].intact" valueReference="1123" description="Ground truth at the communication point (not the camera&apos;s: for judging a run, not for control): Whether aponeurosis link 130 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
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
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="779"/>
      <Unknown index="780"/>
      <Unknown index="781"/>
      <Unknown index="782"/>
      <Unknown index="783"/>
      <Unknown index="784"/>
      <Unknown index="785"/>
      <Unknown index="786"/>
      <Unknown index="787"/>
      <Unknown index="788"/>
      <Unknown index="789"/>
      <Unknown index="790"/>
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
      <Unknown index="795"/>
      <Unknown index="796"/>
      <Unknown index="797"/>
      <Unknown index="798"/>
      <Unknown index="799"/>
      <Unknown index="800"/>
      <Unknown index="801"/>
      <Unknown index="802"/>
      <Unknown index="803"/>
      <Unknown index="804"/>
      <Unknown index="805"/>
      <Unknown index="806"/>
      <Unknown index="807"/>
      <Unknown index="808"/>
      <Unknown index="809"/>
      <Unknown index="810"/>
      <Unknown index="811"/>
      <Unknown index="812"/>
      <Unknown index="813"/>
      <Unknown index="814"/>
      <Unknown index="815"/>
      <Unknown index="816"/>
      <Unknown index="817"/>
      <Unknown index="818"/>
      <Unknown index="819"/>
      <Unknown index="820"/>
      <Unknown index="821"/>
      <Unknown index="822"/>
      <Unknown index="823"/>
      <Unknown index="824"/>
      <Unknown index="825"/>
      <Unknown index="826"/>
      <Unknown index="827"/>
      <Unknown index="828"/>
      <Unknown index="829"/>
      <Unknown index="830"/>
      <Unknown index="831"/>
      <Unknown index="832"/>
      <Unknown index="833"/>
      <Unknown index="834"/>
      <Unknown index="835"/>
      <Unknown index="836"/>
      <Unknown index="837"/>
      <Unknown index="838"/>
      <Unknown index="839"/>
      <Unknown index="840"/>
      <Unknown index="841"/>
      <Unknown index="842"/>
      <Unknown index="843"/>
      <Unknown index="844"/>
      <Unknown index="845"/>
      <Unknown index="846"/>
      <Unknown index="847"/>
      <Unknown index="848"/>
      <Unknown index="849"/>
      <Unknown index="850"/>
      <Unknown index="851"/>
      <Unknown index="852"/>
      <Unknown index="853"/>
      <Unknown index="854"/>
      <Unknown index="855"/>
      <Unknown index="856"/>
      <Unknown index="857"/>
      <Unknown index="858"/>
      <Unknown index="859"/>
      <Unknown index="860"/>
      <Unknown index="861"/>
      <Unknown index="862"/>
      <Unknown index="863"/>
      <Unknown index="864"/>
      <Unknown index="865"/>
      <Unknown index="866"/>
      <Unknown index="867"/>
      <Unknown index="868"/>
      <Unknown index="869"/>
      <Unknown index="870"/>
      <Unknown index="871"/>
      <Unknown index="872"/>
      <Unknown index="873"/>
      <Unknown index="874"/>
      <Unknown index="875"/>
      <Unknown index="876"/>
      <Unknown index="877"/>
      <Unknown index="878"/>
      <Unknown index="879"/>
      <Unknown index="880"/>
      <Unknown index="881"/>
      <Unknown index="882"/>
      <Unknown index="883"/>
      <Unknown index="884"/>
      <Unknown index="885"/>
      <Unknown index="886"/>
      <Unknown index="887"/>
      <Unknown index="888"/>
      <Unknown index="889"/>
      <Unknown index="890"/>
      <Unknown index="891"/>
      <Unknown index="892"/>
      <Unknown index="893"/>
      <Unknown index="894"/>
      <Unknown index="895"/>
      <Unknown index="896"/>
      <Unknown index="897"/>
      <Unknown index="898"/>
      <Unknown index="899"/>
      <Unknown index="900"/>
      <Unknown index="901"/>
      <Unknown index="902"/>
      <Unknown index="903"/>
      <Unknown index="904"/>
      <Unknown index="905"/>
      <Unknown index="906"/>
      <Unknown index="907"/>
      <Unknown index="908"/>
      <Unknown index="909"/>
      <Unknown index="910"/>
      <Unknown index="911"/>
      <Unknown index="912"/>
      <Unknown index="913"/>
      <Unknown index="914"/>
      <Unknown index="915"/>
      <Unknown index="916"/>
      <Unknown index="917"/>
      <Unknown index="918"/>
      <Unknown index="919"/>
      <Unknown index="920"/>
      <Unknown index="921"/>
      <Unknown index="922"/>
      <Unknown index="923"/>
      <Unknown index="924"/>
      <Unknown index="925"/>
      <Unknown index="926"/>
      <Unknown index="927"/>
      <Unknown index="928"/>
      <Unknown index="929"/>
      <Unknown index="930"/>
      <Unknown index="931"/>
      <Unknown index="932"/>
      <Unknown index="933"/>
      <Unknown index="934"/>
      <Unknown index="935"/>
      <Unknown index="936"/>
      <Unknown index="937"/>
      <Unknown index="938"/>
      <Unknown index="939"/>
      <Unknown index="940"/>
      <Unknown index="941"/>
      <Unknown index="942"/>
      <Unknown index="943"/>
      <Unknown index="944"/>
      <Unknown index="945"/>
      <Unknown index="946"/>
      <Unknown index="947"/>
      <Unknown index="948"/>
      <Unknown index="949"/>
      <Unknown index="950"/>
      <Unknown index="951"/>
      <Unknown index="952"/>
      <Unknown index="953"/>
      <Unknown index="954"/>
      <Unknown index="955"/>
      <Unknown index="956"/>
      <Unknown index="957"/>
      <Unknown index="958"/>
      <Unknown index="959"/>
      <Unknown index="960"/>
      <Unknown index="961"/>
      <Unknown index="962"/>
      <Unknown index="963"/>
      <Unknown index="964"/>
      <Unknown index="965"/>
      <Unknown index="966"/>
      <Unknown index="967"/>
      <Unknown index="968"/>
      <Unknown index="969"/>
      <Unknown index="970"/>
      <Unknown index="971"/>
      <Unknown index="972"/>
      <Unknown index="973"/>
      <Unknown index="974"/>
      <Unknown index="975"/>
      <Unknown index="976"/>
      <Unknown index="977"/>
      <Unknown index="978"/>
      <Unknown index="979"/>
      <Unknown index="980"/>
      <Unknown index="981"/>
      <Unknown index="982"/>
      <Unknown index="983"/>
      <Unknown index="984"/>
      <Unknown index="985"/>
      <Unknown index="986"/>
      <Unknown index="987"/>
      <Unknown index="988"/>
      <Unknown index="989"/>
      <Unknown index="990"/>
      <Unknown index="991"/>
      <Unknown index="992"/>
      <Unknown index="993"/>
      <Unknown index="994"/>
      <Unknown index="995"/>
      <Unknown index="996"/>
      <Unknown index="997"/>
      <Unknown index="998"/>
      <Unknown index="999"/>
      <Unknown index="1000"/>
      <Unknown index="1001"/>
      <Unknown index="1002"/>
      <Unknown index="1003"/>
      <Unknown index="1004"/>
      <Unknown index="1005"/>
      <Unknown index="1006"/>
      <Unknown index="1007"/>
      <Unknown index="1008"/>
      <Unknown index="1009"/>
      <Unknown index="1010"/>
      <Unknown index="1011"/>
      <Unknown index="1012"/>
      <Unknown index="1013"/>
      <Unknown index="1014"/>
      <Unknown index="1015"/>
      <Unknown index="1016"/>
      <Unknown index="1017"/>
      <Unknown index="1018"/>
      <Unknown index="1019"/>
      <Unknown index="1020"/>
      <Unknown index="1021"/>
      <Unknown index="1022"/>
      <Unknown index="1023"/>
      <Unknown index="1024"/>
      <Unknown index="1025"/>
      <Unknown index="1026"/>
      <Unknown index="1027"/>
      <Unknown index="1028"/>
      <Unknown index="1029"/>
      <Unknown index="1030"/>
      <Unknown index="1031"/>
      <Unknown index="1032"/>
      <Unknown index="1033"/>
      <Unknown index="1034"/>
      <Unknown index="1035"/>
      <Unknown index="1036"/>
      <Unknown index="1037"/>
      <Unknown index="1038"/>
      <Unknown index="1039"/>
      <Unknown index="1040"/>
      <Unknown index="1041"/>
      <Unknown index="1042"/>
      <Unknown index="1043"/>
      <Unknown index="1044"/>
      <Unknown index="1045"/>
      <Unknown index="1046"/>
      <Unknown index="1047"/>
      <Unknown index="1048"/>
      <Unknown index="1049"/>
      <Unknown index="1050"/>
      <Unknown index="1051"/>
      <Unknown index="1052"/>
      <Unknown index="1053"/>
      <Unknown index="1054"/>
      <Unknown index="1055"/>
      <Unknown index="1056"/>
      <Unknown index="1057"/>
      <Unknown index="1058"/>
      <Unknown index="1059"/>
      <Unknown index="1060"/>
      <Unknown index="1061"/>
      <Unknown index="1062"/>
      <Unknown index="1063"/>
      <Unknown index="1064"/>
      <Unknown index="1065"/>
      <Unknown index="1066"/>
      <Unknown index="1067"/>
      <Unknown index="1068"/>
      <Unknown index="1069"/>
      <Unknown index="1070"/>
      <Unknown index="1071"/>
      <Unknown index="1072"/>
      <Unknown index="1073"/>
      <Unknown index="1074"/>
      <Unknown index="1075"/>
      <Unknown index="1076"/>
      <Unknown index="1077"/>
      <Unknown index="1078"/>
      <Unknown index="1079"/>
      <Unknown index="1080"/>
      <Unknown index="1081"/>
      <Unknown index="1082"/>
      <Unknown index="1083"/>
      <Unknown index="1084"/>
      <Unknown index="1085"/>
      <Unknown index="1086"/>
      <Unknown index="1087"/>
      <Unknown index="1088"/>
      <Unknown index="1089"/>
      <Unknown index="1090"/>
      <Unknown index="1091"/>
      <Unknown index="1092"/>
      <Unknown index="1093"/>
      <Unknown index="1094"/>
      <Unknown index="1095"/>
      <Unknown index="1096"/>
      <Unknown index="1097"/>
      <Unknown index="1098"/>
      <Unknown index="1099"/>
      <Unknown index="1100"/>
      <Unknown index="1101"/>
      <Unknown index="1102"/>
      <Unknown index="1103"/>
      <Unknown index="1104"/>
      <Unknown index="1105"/>
      <Unknown index="1106"/>
      <Unknown index="1107"/>
      <Unknown index="1108"/>
      <Unknown index="1109"/>
      <Unknown index="1110"/>
      <Unknown index="1111"/>
      <Unknown index="1112"/>
      <Unknown index="1113"/>
      <Unknown index="1114"/>
      <Unknown index="1115"/>
      <Unknown index="1116"/>
      <Unknown index="1117"/>
      <Unknown index="1118"/>
      <Unknown index="1119"/>
      <Unknown index="1120"/>
      <Unknown index="1121"/>
      <Unknown index="1122"/>
      <Unknown index="1123"/>
      <Unknown index="1124"/>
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
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="779"/>
      <Unknown index="780"/>
      <Unknown index="781"/>
      <Unknown index="782"/>
      <Unknown index="783"/>
      <Unknown index="784"/>
      <Unknown index="785"/>
      <Unknown index="786"/>
      <Unknown index="787"/>
      <Unknown index="788"/>
      <Unknown index="789"/>
      <Unknown index="790"/>
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
      <Unknown index="795"/>
      <Unknown index="796"/>
      <Unknown index="797"/>
      <Unknown index="798"/>
      <Unknown index="799"/>
      <Unknown index="800"/>
      <Unknown index="801"/>
      <Unknown index="802"/>
      <Unknown index="803"/>
      <Unknown index="804"/>
      <Unknown index="805"/>
      <Unknown index="806"/>
      <Unknown index="807"/>
      <Unknown index="808"/>
      <Unknown index="809"/>
      <Unknown index="810"/>
      <Unknown index="811"/>
      <Unknown index="812"/>
      <Unknown index="813"/>
      <Unknown index="814"/>
      <Unknown index="815"/>
      <Unknown index="816"/>
      <Unknown index="817"/>
      <Unknown index="818"/>
      <Unknown index="819"/>
      <Unknown index="820"/>
      <Unknown index="821"/>
      <Unknown index="822"/>
      <Unknown index="823"/>
      <Unknown index="824"/>
      <Unknown index="825"/>
      <Unknown index="826"/>
      <Unknown index="827"/>
      <Unknown index="828"/>
      <Unknown index="829"/>
      <Unknown index="830"/>
      <Unknown index="831"/>
      <Unknown index="832"/>
      <Unknown index="833"/>
      <Unknown index="834"/>
      <Unknown index="835"/>
      <Unknown index="836"/>
      <Unknown index="837"/>
      <Unknown index="838"/>
      <Unknown index="839"/>
      <Unknown index="840"/>
      <Unknown index="841"/>
      <Unknown index="842"/>
      <Unknown index="843"/>
      <Unknown index="844"/>
      <Unknown index="845"/>
      <Unknown index="846"/>
      <Unknown index="847"/>
      <Unknown index="848"/>
      <Unknown index="849"/>
      <Unknown index="850"/>
      <Unknown index="851"/>
      <Unknown index="852"/>
      <Unknown index="853"/>
      <Unknown index="854"/>
      <Unknown index="855"/>
      <Unknown index="856"/>
      <Unknown index="857"/>
      <Unknown index="858"/>
      <Unknown index="859"/>
      <Unknown index="860"/>
      <Unknown index="861"/>
      <Unknown index="862"/>
      <Unknown index="863"/>
      <Unknown index="864"/>
      <Unknown index="865"/>
      <Unknown index="866"/>
      <Unknown index="867"/>
      <Unknown index="868"/>
      <Unknown index="869"/>
      <Unknown index="870"/>
      <Unknown index="871"/>
      <Unknown index="872"/>
      <Unknown index="873"/>
      <Unknown index="874"/>
      <Unknown index="875"/>
      <Unknown index="876"/>
      <Unknown index="877"/>
      <Unknown index="878"/>
      <Unknown index="879"/>
      <Unknown index="880"/>
      <Unknown index="881"/>
      <Unknown index="882"/>
      <Unknown index="883"/>
      <Unknown index="884"/>
      <Unknown index="885"/>
      <Unknown index="886"/>
      <Unknown index="887"/>
      <Unknown index="888"/>
      <Unknown index="889"/>
      <Unknown index="890"/>
      <Unknown index="891"/>
      <Unknown index="892"/>
      <Unknown index="893"/>
      <Unknown index="894"/>
      <Unknown index="895"/>
      <Unknown index="896"/>
      <Unknown index="897"/>
      <Unknown index="898"/>
      <Unknown index="899"/>
      <Unknown index="900"/>
      <Unknown index="901"/>
      <Unknown index="902"/>
      <Unknown index="903"/>
      <Unknown index="904"/>
      <Unknown index="905"/>
      <Unknown index="906"/>
      <Unknown index="907"/>
      <Unknown index="908"/>
      <Unknown index="909"/>
      <Unknown index="910"/>
      <Unknown index="911"/>
      <Unknown index="912"/>
      <Unknown index="913"/>
      <Unknown index="914"/>
      <Unknown index="915"/>
      <Unknown index="916"/>
      <Unknown index="917"/>
      <Unknown index="918"/>
      <Unknown index="919"/>
      <Unknown index="920"/>
      <Unknown index="921"/>
      <Unknown index="922"/>
      <Unknown index="923"/>
      <Unknown index="924"/>
      <Unknown index="925"/>
      <Unknown index="926"/>
      <Unknown index="927"/>
      <Unknown index="928"/>
      <Unknown index="929"/>
      <Unknown index="930"/>
      <Unknown index="931"/>
      <Unknown index="932"/>
      <Unknown index="933"/>
      <Unknown index="934"/>
      <Unknown index="935"/>
      <Unknown index="936"/>
      <Unknown index="937"/>
      <Unknown index="938"/>
      <Unknown index="939"/>
      <Unknown index="940"/>
      <Unknown index="941"/>
      <Unknown index="942"/>
      <Unknown index="943"/>
      <Unknown index="944"/>
      <Unknown index="945"/>
      <Unknown index="946"/>
      <Unknown index="947"/>
      <Unknown index="948"/>
      <Unknown index="949"/>
      <Unknown index="950"/>
      <Unknown index="951"/>
      <Unknown index="952"/>
      <Unknown index="953"/>
      <Unknown index="954"/>
      <Unknown index="955"/>
      <Unknown index="956"/>
      <Unknown index="957"/>
      <Unknown index="958"/>
      <Unknown index="959"/>
      <Unknown index="960"/>
      <Unknown index="961"/>
      <Unknown index="962"/>
      <Unknown index="963"/>
      <Unknown index="964"/>
      <Unknown index="965"/>
      <Unknown index="966"/>
      <Unknown index="967"/>
      <Unknown index="968"/>
      <Unknown index="969"/>
      <Unknown index="970"/>
      <Unknown index="971"/>
      <Unknown index="972"/>
      <Unknown index="973"/>
      <Unknown index="974"/>
      <Unknown index="975"/>
      <Unknown index="976"/>
      <Unknown index="977"/>
      <Unknown index="978"/>
      <Unknown index="979"/>
      <Unknown index="980"/>
      <Unknown index="981"/>
      <Unknown index="982"/>
      <Unknown index="983"/>
      <Unknown index="984"/>
      <Unknown index="985"/>
      <Unknown index="986"/>
      <Unknown index="987"/>
      <Unknown index="988"/>
      <Unknown index="989"/>
      <Unknown index="990"/>
      <Unknown index="991"/>
      <Unknown index="992"/>
      <Unknown index="993"/>
      <Unknown index="994"/>
      <Unknown index="995"/>
      <Unknown index="996"/>
      <Unknown index="997"/>
      <Unknown index="998"/>
      <Unknown index="999"/>
      <Unknown index="1000"/>
      <Unknown index="1001"/>
      <Unknown index="1002"/>
      <Unknown index="1003"/>
      <Unknown index="1004"/>
      <Unknown index="1005"/>
      <Unknown index="1006"/>
      <Unknown index="1007"/>
      <Unknown index="1008"/>
      <Unknown index="1009"/>
      <Unknown index="1010"/>
      <Unknown index="1011"/>
      <Unknown index="1012"/>
      <Unknown index="1013"/>
      <Unknown index="1014"/>
      <Unknown index="1015"/>
      <Unknown index="1016"/>
      <Unknown index="1017"/>
      <Unknown index="1018"/>
      <Unknown index="1019"/>
      <Unknown index="1020"/>
      <Unknown index="1021"/>
      <Unknown index="1022"/>
      <Unknown index="1023"/>
      <Unknown index="1024"/>
      <Unknown index="1025"/>
      <Unknown index="1026"/>
      <Unknown index="1027"/>
      <Unknown index="1028"/>
      <Unknown index="1029"/>
      <Unknown index="1030"/>
      <Unknown index="1031"/>
      <Unknown index="1032"/>
      <Unknown index="1033"/>
      <Unknown index="1034"/>
      <Unknown index="1035"/>
      <Unknown index="1036"/>
      <Unknown index="1037"/>
      <Unknown index="1038"/>
      <Unknown index="1039"/>
      <Unknown index="1040"/>
      <Unknown index="1041"/>
      <Unknown index="1042"/>
      <Unknown index="1043"/>
      <Unknown index="1044"/>
      <Unknown index="1045"/>
      <Unknown index="1046"/>
      <Unknown index="1047"/>
      <Unknown index="1048"/>
      <Unknown index="1049"/>
      <Unknown index="1050"/>
      <Unknown index="1051"/>
      <Unknown index="1052"/>
      <Unknown index="1053"/>
      <Unknown index="1054"/>
      <Unknown index="1055"/>
      <Unknown index="1056"/>
      <Unknown index="1057"/>
      <Unknown index="1058"/>
      <Unknown index="1059"/>
      <Unknown index="1060"/>
      <Unknown index="1061"/>
      <Unknown index="1062"/>
      <Unknown index="1063"/>
      <Unknown index="1064"/>
      <Unknown index="1065"/>
      <Unknown index="1066"/>
      <Unknown index="1067"/>
      <Unknown index="1068"/>
      <Unknown index="1069"/>
      <Unknown index="1070"/>
      <Unknown index="1071"/>
      <Unknown index="1072"/>
      <Unknown index="1073"/>
      <Unknown index="1074"/>
      <Unknown index="1075"/>
      <Unknown index="1076"/>
      <Unknown index="1077"/>
      <Unknown index="1078"/>
      <Unknown index="1079"/>
      <Unknown index="1080"/>
      <Unknown index="1081"/>
      <Unknown index="1082"/>
      <Unknown index="1083"/>
      <Unknown index="1084"/>
      <Unknown index="1085"/>
      <Unknown index="1086"/>
      <Unknown index="1087"/>
      <Unknown index="1088"/>
      <Unknown index="1089"/>
      <Unknown index="1090"/>
      <Unknown index="1091"/>
      <Unknown index="1092"/>
      <Unknown index="1093"/>
      <Unknown index="1094"/>
      <Unknown index="1095"/>
      <Unknown index="1096"/>
      <Unknown index="1097"/>
      <Unknown index="1098"/>
      <Unknown index="1099"/>
      <Unknown index="1100"/>
      <Unknown index="1101"/>
      <Unknown index="1102"/>
      <Unknown index="1103"/>
      <Unknown index="1104"/>
      <Unknown index="1105"/>
      <Unknown index="1106"/>
      <Unknown index="1107"/>
      <Unknown index="1108"/>
      <Unknown index="1109"/>
      <Unknown index="1110"/>
      <Unknown index="1111"/>
      <Unknown index="1112"/>
      <Unknown index="1113"/>
      <Unknown index="1114"/>
      <Unknown index="1115"/>
      <Unknown index="1116"/>
      <Unknown index="1117"/>
      <Unknown index="1118"/>
      <Unknown index="1119"/>
      <Unknown index="1120"/>
      <Unknown index="1121"/>
      <Unknown index="1122"/>
      <Unknown index="1123"/>
      <Unknown index="1124"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
