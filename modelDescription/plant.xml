<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable list in code by crates/fmi2; do not edit by hand. -->
<fmiModelDescription fmiVersion="2.0" modelName="plant" guid="{f43017fc-6990-5a36-8c58-a00d1decd29e}" description="Plant of the meat-cutting cell (Long, Khalil &amp; Martinet, ICAR 2013): two KUKA LWR4+ driven by joint torques, a modal two-muscle meat with 130 aponeurosis links, grasp spring, force sensor, knife cutting, vision primitives" author="meat-cutting-cell developers" version="0.1.0" generationTool="fmi2 (Rust) 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="cutter.tau[1]" valueReference="29" description="Joint torque of joint 1 of the cutter robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="cutter.tau[2]" valueReference="30" description="Joint torque of joint 2 of the cutter robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="cutter.tau[3]" valueReference="31" description="Joint torque of joint 3 of the cutter robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="cutter.tau[4]" valueReference="32" description="Joint torque of joint 4 of the cutter robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="cutter.tau[5]" valueReference="33" description="Joint torque of joint 5 of the cutter robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="cutter.tau[6]" valueReference="34" description="Joint torque of joint 6 of the cutter robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="cutter.tau[7]" valueReference="35" description="Joint torque of joint 7 of the cutter robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="puller.tau[1]" valueReference="36" description="Joint torque of joint 1 of the puller robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="puller.tau[2]" valueReference="37" description="Joint torque of joint 2 of the puller robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="puller.tau[3]" valueReference="38" description="Joint torque of joint 3 of the puller robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="puller.tau[4]" valueReference="39" description="Joint torque of joint 4 of the puller robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="puller.tau[5]" valueReference="40" description="Joint torque of joint 5 of the puller robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="puller.tau[6]" valueReference="41" description="Joint torque of joint 6 of the puller robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="puller.tau[7]" valueReference="42" description="Joint torque of joint 7 of the puller robot" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="cutter.q[1]" valueReference="43" description="Cutting robot joint position, joint 1" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="cutter.q[2]" valueReference="44" description="Cutting robot joint position, joint 2" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="cutter.q[3]" valueReference="45" description="Cutting robot joint position, joint 3" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="cutter.q[4]" valueReference="46" description="Cutting robot joint position, joint 4" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="cutter.q[5]" valueReference="47" description="Cutting robot joint position, joint 5" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="cutter.q[6]" valueReference="48" description="Cutting robot joint position, joint 6" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="cutter.q[7]" valueReference="49" description="Cutting robot joint position, joint 7" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="cutter.qd[1]" valueReference="50" description="Cutting robot joint velocity, joint 1" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="cutter.qd[2]" valueReference="51" description="Cutting robot joint velocity, joint 2" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="cutter.qd[3]" valueReference="52" description="Cutting robot joint velocity, joint 3" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="cutter.qd[4]" valueReference="53" description="Cutting robot joint velocity, joint 4" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="cutter.qd[5]" valueReference="54" description="Cutting robot joint velocity, joint 5" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="cutter.qd[6]" valueReference="55" description="Cutting robot joint velocity, joint 6" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="cutter.qd[7]" valueReference="56" description="Cutting robot joint velocity, joint 7" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="puller.q[1]" valueReference="57" description="Pulling robot joint position, joint 1" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="puller.q[2]" valueReference="58" description="Pulling robot joint position, joint 2" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="puller.q[3]" valueReference="59" description="Pulling robot joint position, joint 3" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="puller.q[4]" valueReference="60" description="Pulling robot joint position, joint 4" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="puller.q[5]" valueReference="61" description="Pulling robot joint position, joint 5" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="puller.q[6]" valueReference="62" description="Pulling robot joint position, joint 6" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="puller.q[7]" valueReference="63" description="Pulling robot joint position, joint 7" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="puller.qd[1]" valueReference="64" description="Pulling robot joint velocity, joint 1" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="puller.qd[2]" valueReference="65" description="Pulling robot joint velocity, joint 2" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="puller.qd[3]" valueReference="66" description="Pulling robot joint velocity, joint 3" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="puller.qd[4]" valueReference="67" description="Pulling robot joint velocity, joint 4" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="puller.qd[5]" valueReference="68" description="Pulling robot joint velocity, joint 5" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="puller.qd[6]" valueReference="69" description="Pulling robot joint velocity, joint 6" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="puller.qd[7]" valueReference="70" description="Pulling robot joint velocity, joint 7" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="puller.wrench[1]" valueReference="71" description="Force sensor: fx the puller exerts on the meat (world axes, moment about the tool point)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="puller.wrench[2]" valueReference="72" description="Force sensor: fy the puller exerts on the meat (world axes, moment about the tool point)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="puller.wrench[3]" valueReference="73" description="Force sensor: fz the puller exerts on the meat (world axes, moment about the tool point)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="puller.wrench[4]" valueReference="74" description="Force sensor: mx the puller exerts on the meat (world axes, moment about the tool point)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="puller.wrench[5]" valueReference="75" description="Force sensor: my the puller exerts on the meat (world axes, moment about the tool point)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="puller.wrench[6]" valueReference="76" description="Force sensor: mz the puller exerts on the meat (world axes, moment about the tool point)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="link[1].x" valueReference="77" description="Midpoint of aponeurosis link 1 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="link[1].y" valueReference="78" description="Midpoint of aponeurosis link 1 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="link[1].z" valueReference="79" description="Midpoint of aponeurosis link 1 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="link[1].intact" valueReference="80" description="Whether aponeurosis link 1 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="link[2].x" valueReference="81" description="Midpoint of aponeurosis link 2 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="link[2].y" valueReference="82" description="Midpoint of aponeurosis link 2 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="link[2].z" valueReference="83" description="Midpoint of aponeurosis link 2 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="link[2].intact" valueReference="84" description="Whether aponeurosis link 2 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="link[3].x" valueReference="85" description="Midpoint of aponeurosis link 3 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="link[3].y" valueReference="86" description="Midpoint of aponeurosis link 3 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="link[3].z" valueReference="87" description="Midpoint of aponeurosis link 3 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="link[3].intact" valueReference="88" description="Whether aponeurosis link 3 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="link[4].x" valueReference="89" description="Midpoint of aponeurosis link 4 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="link[4].y" valueReference="90" description="Midpoint of aponeurosis link 4 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="link[4].z" valueReference="91" description="Midpoint of aponeurosis link 4 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="link[4].intact" valueReference="92" description="Whether aponeurosis link 4 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="link[5].x" valueReference="93" description="Midpoint of aponeurosis link 5 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="link[5].y" valueReference="94" description="Midpoint of aponeurosis link 5 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="link[5].z" valueReference="95" description="Midpoint of aponeurosis link 5 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="link[5].intact" valueReference="96" description="Whether aponeurosis link 5 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="link[6].x" valueReference="97" description="Midpoint of aponeurosis link 6 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="link[6].y" valueReference="98" description="Midpoint of aponeurosis link 6 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="link[6].z" valueReference="99" description="Midpoint of aponeurosis link 6 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="link[6].intact" valueReference="100" description="Whether aponeurosis link 6 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="link[7].x" valueReference="101" description="Midpoint of aponeurosis link 7 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="link[7].y" valueReference="102" description="Midpoint of aponeurosis link 7 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="link[7].z" valueReference="103" description="Midpoint of aponeurosis link 7 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="link[7].intact" valueReference="104" description="Whether aponeurosis link 7 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="link[8].x" valueReference="105" description="Midpoint of aponeurosis link 8 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="link[8].y" valueReference="106" description="Midpoint of aponeurosis link 8 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="link[8].z" valueReference="107" description="Midpoint of aponeurosis link 8 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="link[8].intact" valueReference="108" description="Whether aponeurosis link 8 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="link[9].x" valueReference="109" description="Midpoint of aponeurosis link 9 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="link[9].y" valueReference="110" description="Midpoint of aponeurosis link 9 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="link[9].z" valueReference="111" description="Midpoint of aponeurosis link 9 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="link[9].intact" valueReference="112" description="Whether aponeurosis link 9 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="link[10].x" valueReference="113" description="Midpoint of aponeurosis link 10 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="link[10].y" valueReference="114" description="Midpoint of aponeurosis link 10 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="link[10].z" valueReference="115" description="Midpoint of aponeurosis link 10 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="link[10].intact" valueReference="116" description="Whether aponeurosis link 10 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="link[11].x" valueReference="117" description="Midpoint of aponeurosis link 11 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="link[11].y" valueReference="118" description="Midpoint of aponeurosis link 11 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="link[11].z" valueReference="119" description="Midpoint of aponeurosis link 11 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="link[11].intact" valueReference="120" description="Whether aponeurosis link 11 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="link[12].x" valueReference="121" description="Midpoint of aponeurosis link 12 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="link[12].y" valueReference="122" description="Midpoint of aponeurosis link 12 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="link[12].z" valueReference="123" description="Midpoint of aponeurosis link 12 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="link[12].intact" valueReference="124" description="Whether aponeurosis link 12 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="link[13].x" valueReference="125" description="Midpoint of aponeurosis link 13 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="link[13].y" valueReference="126" description="Midpoint of aponeurosis link 13 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="link[13].z" valueReference="127" description="Midpoint of aponeurosis link 13 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="link[13].intact" valueReference="128" description="Whether aponeurosis link 13 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="link[14].x" valueReference="129" description="Midpoint of aponeurosis link 14 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="link[14].y" valueReference="130" description="Midpoint of aponeurosis link 14 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="link[14].z" valueReference="131" description="Midpoint of aponeurosis link 14 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="link[14].intact" valueReference="132" description="Whether aponeurosis link 14 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="link[15].x" valueReference="133" description="Midpoint of aponeurosis link 15 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="link[15].y" valueReference="134" description="Midpoint of aponeurosis link 15 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="link[15].z" valueReference="135" description="Midpoint of aponeurosis link 15 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="link[15].intact" valueReference="136" description="Whether aponeurosis link 15 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="link[16].x" valueReference="137" description="Midpoint of aponeurosis link 16 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="link[16].y" valueReference="138" description="Midpoint of aponeurosis link 16 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="link[16].z" valueReference="139" description="Midpoint of aponeurosis link 16 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="link[16].intact" valueReference="140" description="Whether aponeurosis link 16 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="link[17].x" valueReference="141" description="Midpoint of aponeurosis link 17 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="link[17].y" valueReference="142" description="Midpoint of aponeurosis link 17 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="link[17].z" valueReference="143" description="Midpoint of aponeurosis link 17 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="link[17].intact" valueReference="144" description="Whether aponeurosis link 17 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="link[18].x" valueReference="145" description="Midpoint of aponeurosis link 18 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="link[18].y" valueReference="146" description="Midpoint of aponeurosis link 18 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="link[18].z" valueReference="147" description="Midpoint of aponeurosis link 18 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="link[18].intact" valueReference="148" description="Whether aponeurosis link 18 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="link[19].x" valueReference="149" description="Midpoint of aponeurosis link 19 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="link[19].y" valueReference="150" description="Midpoint of aponeurosis link 19 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="link[19].z" valueReference="151" description="Midpoint of aponeurosis link 19 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="link[19].intact" valueReference="152" description="Whether aponeurosis link 19 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="link[20].x" valueReference="153" description="Midpoint of aponeurosis link 20 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="link[20].y" valueReference="154" description="Midpoint of aponeurosis link 20 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="link[20].z" valueReference="155" description="Midpoint of aponeurosis link 20 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="link[20].intact" valueReference="156" description="Whether aponeurosis link 20 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="link[21].x" valueReference="157" description="Midpoint of aponeurosis link 21 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="link[21].y" valueReference="158" description="Midpoint of aponeurosis link 21 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="link[21].z" valueReference="159" description="Midpoint of aponeurosis link 21 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="link[21].intact" valueReference="160" description="Whether aponeurosis link 21 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="link[22].x" valueReference="161" description="Midpoint of aponeurosis link 22 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="link[22].y" valueReference="162" description="Midpoint of aponeurosis link 22 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="link[22].z" valueReference="163" description="Midpoint of aponeurosis link 22 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="link[22].intact" valueReference="164" description="Whether aponeurosis link 22 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="link[23].x" valueReference="165" description="Midpoint of aponeurosis link 23 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="link[23].y" valueReference="166" description="Midpoint of aponeurosis link 23 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="link[23].z" valueReference="167" description="Midpoint of aponeurosis link 23 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="link[23].intact" valueReference="168" description="Whether aponeurosis link 23 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="link[24].x" valueReference="169" description="Midpoint of aponeurosis link 24 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="link[24].y" valueReference="170" description="Midpoint of aponeurosis link 24 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="link[24].z" valueReference="171" description="Midpoint of aponeurosis link 24 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="link[24].intact" valueReference="172" description="Whether aponeurosis link 24 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="link[25].x" valueReference="173" description="Midpoint of aponeurosis link 25 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="link[25].y" valueReference="174" description="Midpoint of aponeurosis link 25 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="link[25].z" valueReference="175" description="Midpoint of aponeurosis link 25 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="link[25].intact" valueReference="176" description="Whether aponeurosis link 25 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="link[26].x" valueReference="177" description="Midpoint of aponeurosis link 26 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="link[26].y" valueReference="178" description="Midpoint of aponeurosis link 26 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="link[26].z" valueReference="179" description="Midpoint of aponeurosis link 26 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="link[26].intact" valueReference="180" description="Whether aponeurosis link 26 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="link[27].x" valueReference="181" description="Midpoint of aponeurosis link 27 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="link[27].y" valueReference="182" description="Midpoint of aponeurosis link 27 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="link[27].z" valueReference="183" description="Midpoint of aponeurosis link 27 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="link[27].intact" valueReference="184" description="Whether aponeurosis link 27 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="link[28].x" valueReference="185" description="Midpoint of aponeurosis link 28 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="link[28].y" valueReference="186" description="Midpoint of aponeurosis link 28 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="link[28].z" valueReference="187" description="Midpoint of aponeurosis link 28 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="link[28].intact" valueReference="188" description="Whether aponeurosis link 28 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="link[29].x" valueReference="189" description="Midpoint of aponeurosis link 29 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="link[29].y" valueReference="190" description="Midpoint of aponeurosis link 29 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="link[29].z" valueReference="191" description="Midpoint of aponeurosis link 29 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="link[29].intact" valueReference="192" description="Whether aponeurosis link 29 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="link[30].x" valueReference="193" description="Midpoint of aponeurosis link 30 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="link[30].y" valueReference="194" description="Midpoint of aponeurosis link 30 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="link[30].z" valueReference="195" description="Midpoint of aponeurosis link 30 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="link[30].intact" valueReference="196" description="Whether aponeurosis link 30 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="link[31].x" valueReference="197" description="Midpoint of aponeurosis link 31 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="link[31].y" valueReference="198" description="Midpoint of aponeurosis link 31 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="link[31].z" valueReference="199" description="Midpoint of aponeurosis link 31 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="link[31].intact" valueReference="200" description="Whether aponeurosis link 31 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="link[32].x" valueReference="201" description="Midpoint of aponeurosis link 32 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="link[32].y" valueReference="202" description="Midpoint of aponeurosis link 32 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="link[32].z" valueReference="203" description="Midpoint of aponeurosis link 32 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="link[32].intact" valueReference="204" description="Whether aponeurosis link 32 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="link[33].x" valueReference="205" description="Midpoint of aponeurosis link 33 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="link[33].y" valueReference="206" description="Midpoint of aponeurosis link 33 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="link[33].z" valueReference="207" description="Midpoint of aponeurosis link 33 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="link[33].intact" valueReference="208" description="Whether aponeurosis link 33 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="link[34].x" valueReference="209" description="Midpoint of aponeurosis link 34 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="link[34].y" valueReference="210" description="Midpoint of aponeurosis link 34 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="link[34].z" valueReference="211" description="Midpoint of aponeurosis link 34 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="link[34].intact" valueReference="212" description="Whether aponeurosis link 34 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="link[35].x" valueReference="213" description="Midpoint of aponeurosis link 35 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="link[35].y" valueReference="214" description="Midpoint of aponeurosis link 35 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="link[35].z" valueReference="215" description="Midpoint of aponeurosis link 35 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="link[35].intact" valueReference="216" description="Whether aponeurosis link 35 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="link[36].x" valueReference="217" description="Midpoint of aponeurosis link 36 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="link[36].y" valueReference="218" description="Midpoint of aponeurosis link 36 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="link[36].z" valueReference="219" description="Midpoint of aponeurosis link 36 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="link[36].intact" valueReference="220" description="Whether aponeurosis link 36 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="link[37].x" valueReference="221" description="Midpoint of aponeurosis link 37 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="link[37].y" valueReference="222" description="Midpoint of aponeurosis link 37 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="link[37].z" valueReference="223" description="Midpoint of aponeurosis link 37 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="link[37].intact" valueReference="224" description="Whether aponeurosis link 37 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="link[38].x" valueReference="225" description="Midpoint of aponeurosis link 38 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="link[38].y" valueReference="226" description="Midpoint of aponeurosis link 38 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="link[38].z" valueReference="227" description="Midpoint of aponeurosis link 38 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="link[38].intact" valueReference="228" description="Whether aponeurosis link 38 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="link[39].x" valueReference="229" description="Midpoint of aponeurosis link 39 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="link[39].y" valueReference="230" description="Midpoint of aponeurosis link 39 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="link[39].z" valueReference="231" description="Midpoint of aponeurosis link 39 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="link[39].intact" valueReference="232" description="Whether aponeurosis link 39 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="link[40].x" valueReference="233" description="Midpoint of aponeurosis link 40 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="link[40].y" valueReference="234" description="Midpoint of aponeurosis link 40 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="link[40].z" valueReference="235" description="Midpoint of aponeurosis link 40 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="link[40].intact" valueReference="236" description="Whether aponeurosis link 40 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="link[41].x" valueReference="237" description="Midpoint of aponeurosis link 41 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="link[41].y" valueReference="238" description="Midpoint of aponeurosis link 41 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="link[41].z" valueReference="239" description="Midpoint of aponeurosis link 41 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="link[41].intact" valueReference="240" description="Whether aponeurosis link 41 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="link[42].x" valueReference="241" description="Midpoint of aponeurosis link 42 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="link[42].y" valueReference="242" description="Midpoint of aponeurosis link 42 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="link[42].z" valueReference="243" description="Midpoint of aponeurosis link 42 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="link[42].intact" valueReference="244" description="Whether aponeurosis link 42 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="link[43].x" valueReference="245" description="Midpoint of aponeurosis link 43 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="link[43].y" valueReference="246" description="Midpoint of aponeurosis link 43 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="link[43].z" valueReference="247" description="Midpoint of aponeurosis link 43 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="link[43].intact" valueReference="248" description="Whether aponeurosis link 43 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="link[44].x" valueReference="249" description="Midpoint of aponeurosis link 44 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="link[44].y" valueReference="250" description="Midpoint of aponeurosis link 44 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="link[44].z" valueReference="251" description="Midpoint of aponeurosis link 44 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="link[44].intact" valueReference="252" description="Whether aponeurosis link 44 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="link[45].x" valueReference="253" description="Midpoint of aponeurosis link 45 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="link[45].y" valueReference="254" description="Midpoint of aponeurosis link 45 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="link[45].z" valueReference="255" description="Midpoint of aponeurosis link 45 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="link[45].intact" valueReference="256" description="Whether aponeurosis link 45 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="link[46].x" valueReference="257" description="Midpoint of aponeurosis link 46 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="link[46].y" valueReference="258" description="Midpoint of aponeurosis link 46 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="link[46].z" valueReference="259" description="Midpoint of aponeurosis link 46 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="link[46].intact" valueReference="260" description="Whether aponeurosis link 46 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="link[47].x" valueReference="261" description="Midpoint of aponeurosis link 47 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="link[47].y" valueReference="262" description="Midpoint of aponeurosis link 47 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="link[47].z" valueReference="263" description="Midpoint of aponeurosis link 47 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="link[47].intact" valueReference="264" description="Whether aponeurosis link 47 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="link[48].x" valueReference="265" description="Midpoint of aponeurosis link 48 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="link[48].y" valueReference="266" description="Midpoint of aponeurosis link 48 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="link[48].z" valueReference="267" description="Midpoint of aponeurosis link 48 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="link[48].intact" valueReference="268" description="Whether aponeurosis link 48 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="link[49].x" valueReference="269" description="Midpoint of aponeurosis link 49 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="link[49].y" valueReference="270" description="Midpoint of aponeurosis link 49 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="link[49].z" valueReference="271" description="Midpoint of aponeurosis link 49 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="link[49].intact" valueReference="272" description="Whether aponeurosis link 49 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="link[50].x" valueReference="273" description="Midpoint of aponeurosis link 50 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="link[50].y" valueReference="274" description="Midpoint of aponeurosis link 50 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="link[50].z" valueReference="275" description="Midpoint of aponeurosis link 50 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="link[50].intact" valueReference="276" description="Whether aponeurosis link 50 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="link[51].x" valueReference="277" description="Midpoint of aponeurosis link 51 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="link[51].y" valueReference="278" description="Midpoint of aponeurosis link 51 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="link[51].z" valueReference="279" description="Midpoint of aponeurosis link 51 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="link[51].intact" valueReference="280" description="Whether aponeurosis link 51 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="link[52].x" valueReference="281" description="Midpoint of aponeurosis link 52 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="link[52].y" valueReference="282" description="Midpoint of aponeurosis link 52 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="link[52].z" valueReference="283" description="Midpoint of aponeurosis link 52 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="link[52].intact" valueReference="284" description="Whether aponeurosis link 52 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="link[53].x" valueReference="285" description="Midpoint of aponeurosis link 53 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="link[53].y" valueReference="286" description="Midpoint of aponeurosis link 53 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="link[53].z" valueReference="287" description="Midpoint of aponeurosis link 53 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="link[53].intact" valueReference="288" description="Whether aponeurosis link 53 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="link[54].x" valueReference="289" description="Midpoint of aponeurosis link 54 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="link[54].y" valueReference="290" description="Midpoint of aponeurosis link 54 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="link[54].z" valueReference="291" description="Midpoint of aponeurosis link 54 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="link[54].intact" valueReference="292" description="Whether aponeurosis link 54 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="link[55].x" valueReference="293" description="Midpoint of aponeurosis link 55 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="link[55].y" valueReference="294" description="Midpoint of aponeurosis link 55 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="link[55].z" valueReference="295" description="Midpoint of aponeurosis link 55 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="link[55].intact" valueReference="296" description="Whether aponeurosis link 55 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="link[56].x" valueReference="297" description="Midpoint of aponeurosis link 56 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="link[56].y" valueReference="298" description="Midpoint of aponeurosis link 56 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="link[56].z" valueReference="299" description="Midpoint of aponeurosis link 56 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="link[56].intact" valueReference="300" description="Whether aponeurosis link 56 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="link[57].x" valueReference="301" description="Midpoint of aponeurosis link 57 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="link[57].y" valueReference="302" description="Midpoint of aponeurosis link 57 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="link[57].z" valueReference="303" description="Midpoint of aponeurosis link 57 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="link[57].intact" valueReference="304" description="Whether aponeurosis link 57 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="link[58].x" valueReference="305" description="Midpoint of aponeurosis link 58 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="link[58].y" valueReference="306" description="Midpoint of aponeurosis link 58 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="link[58].z" valueReference="307" description="Midpoint of aponeurosis link 58 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="link[58].intact" valueReference="308" description="Whether aponeurosis link 58 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="link[59].x" valueReference="309" description="Midpoint of aponeurosis link 59 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="link[59].y" valueReference="310" description="Midpoint of aponeurosis link 59 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="link[59].z" valueReference="311" description="Midpoint of aponeurosis link 59 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="link[59].intact" valueReference="312" description="Whether aponeurosis link 59 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="link[60].x" valueReference="313" description="Midpoint of aponeurosis link 60 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="link[60].y" valueReference="314" description="Midpoint of aponeurosis link 60 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="link[60].z" valueReference="315" description="Midpoint of aponeurosis link 60 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="link[60].intact" valueReference="316" description="Whether aponeurosis link 60 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="link[61].x" valueReference="317" description="Midpoint of aponeurosis link 61 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="link[61].y" valueReference="318" description="Midpoint of aponeurosis link 61 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="link[61].z" valueReference="319" description="Midpoint of aponeurosis link 61 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="link[61].intact" valueReference="320" description="Whether aponeurosis link 61 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="link[62].x" valueReference="321" description="Midpoint of aponeurosis link 62 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="link[62].y" valueReference="322" description="Midpoint of aponeurosis link 62 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="link[62].z" valueReference="323" description="Midpoint of aponeurosis link 62 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="link[62].intact" valueReference="324" description="Whether aponeurosis link 62 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="link[63].x" valueReference="325" description="Midpoint of aponeurosis link 63 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="link[63].y" valueReference="326" description="Midpoint of aponeurosis link 63 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="link[63].z" valueReference="327" description="Midpoint of aponeurosis link 63 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="link[63].intact" valueReference="328" description="Whether aponeurosis link 63 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="link[64].x" valueReference="329" description="Midpoint of aponeurosis link 64 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="link[64].y" valueReference="330" description="Midpoint of aponeurosis link 64 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="link[64].z" valueReference="331" description="Midpoint of aponeurosis link 64 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="link[64].intact" valueReference="332" description="Whether aponeurosis link 64 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="link[65].x" valueReference="333" description="Midpoint of aponeurosis link 65 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="link[65].y" valueReference="334" description="Midpoint of aponeurosis link 65 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="link[65].z" valueReference="335" description="Midpoint of aponeurosis link 65 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="link[65].intact" valueReference="336" description="Whether aponeurosis link 65 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="link[66].x" valueReference="337" description="Midpoint of aponeurosis link 66 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="link[66].y" valueReference="338" description="Midpoint of aponeurosis link 66 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="link[66].z" valueReference="339" description="Midpoint of aponeurosis link 66 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="link[66].intact" valueReference="340" description="Whether aponeurosis link 66 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="link[67].x" valueReference="341" description="Midpoint of aponeurosis link 67 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="link[67].y" valueReference="342" description="Midpoint of aponeurosis link 67 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="link[67].z" valueReference="343" description="Midpoint of aponeurosis link 67 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="link[67].intact" valueReference="344" description="Whether aponeurosis link 67 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="link[68].x" valueReference="345" description="Midpoint of aponeurosis link 68 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="link[68].y" valueReference="346" description="Midpoint of aponeurosis link 68 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="link[68].z" valueReference="347" description="Midpoint of aponeurosis link 68 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="link[68].intact" valueReference="348" description="Whether aponeurosis link 68 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="link[69].x" valueReference="349" description="Midpoint of aponeurosis link 69 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="link[69].y" valueReference="350" description="Midpoint of aponeurosis link 69 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="link[69].z" valueReference="351" description="Midpoint of aponeurosis link 69 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="link[69].intact" valueReference="352" description="Whether aponeurosis link 69 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="link[70].x" valueReference="353" description="Midpoint of aponeurosis link 70 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="link[70].y" valueReference="354" description="Midpoint of aponeurosis link 70 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="link[70].z" valueReference="355" description="Midpoint of aponeurosis link 70 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="link[70].intact" valueReference="356" description="Whether aponeurosis link 70 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="link[71].x" valueReference="357" description="Midpoint of aponeurosis link 71 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="link[71].y" valueReference="358" description="Midpoint of aponeurosis link 71 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="link[71].z" valueReference="359" description="Midpoint of aponeurosis link 71 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="link[71].intact" valueReference="360" description="Whether aponeurosis link 71 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="link[72].x" valueReference="361" description="Midpoint of aponeurosis link 72 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="link[72].y" valueReference="362" description="Midpoint of aponeurosis link 72 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="link[72].z" valueReference="363" description="Midpoint of aponeurosis link 72 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="link[72].intact" valueReference="364" description="Whether aponeurosis link 72 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="link[73].x" valueReference="365" description="Midpoint of aponeurosis link 73 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="link[73].y" valueReference="366" description="Midpoint of aponeurosis link 73 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="link[73].z" valueReference="367" description="Midpoint of aponeurosis link 73 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="link[73].intact" valueReference="368" description="Whether aponeurosis link 73 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="link[74].x" valueReference="369" description="Midpoint of aponeurosis link 74 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="link[74].y" valueReference="370" description="Midpoint of aponeurosis link 74 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="link[74].z" valueReference="371" description="Midpoint of aponeurosis link 74 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="link[74].intact" valueReference="372" description="Whether aponeurosis link 74 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="link[75].x" valueReference="373" description="Midpoint of aponeurosis link 75 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="link[75].y" valueReference="374" description="Midpoint of aponeurosis link 75 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="link[75].z" valueReference="375" description="Midpoint of aponeurosis link 75 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="link[75].intact" valueReference="376" description="Whether aponeurosis link 75 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="link[76].x" valueReference="377" description="Midpoint of aponeurosis link 76 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="link[76].y" valueReference="378" description="Midpoint of aponeurosis link 76 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="link[76].z" valueReference="379" description="Midpoint of aponeurosis link 76 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="link[76].intact" valueReference="380" description="Whether aponeurosis link 76 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="link[77].x" valueReference="381" description="Midpoint of aponeurosis link 77 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="link[77].y" valueReference="382" description="Midpoint of aponeurosis link 77 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="link[77].z" valueReference="383" description="Midpoint of aponeurosis link 77 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="link[77].intact" valueReference="384" description="Whether aponeurosis link 77 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="link[78].x" valueReference="385" description="Midpoint of aponeurosis link 78 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="link[78].y" valueReference="386" description="Midpoint of aponeurosis link 78 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="link[78].z" valueReference="387" description="Midpoint of aponeurosis link 78 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="link[78].intact" valueReference="388" description="Whether aponeurosis link 78 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="link[79].x" valueReference="389" description="Midpoint of aponeurosis link 79 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="link[79].y" valueReference="390" description="Midpoint of aponeurosis link 79 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="link[79].z" valueReference="391" description="Midpoint of aponeurosis link 79 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="link[79].intact" valueReference="392" description="Whether aponeurosis link 79 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="link[80].x" valueReference="393" description="Midpoint of aponeurosis link 80 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="link[80].y" valueReference="394" description="Midpoint of aponeurosis link 80 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="link[80].z" valueReference="395" description="Midpoint of aponeurosis link 80 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="link[80].intact" valueReference="396" description="Whether aponeurosis link 80 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="link[81].x" valueReference="397" description="Midpoint of aponeurosis link 81 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="link[81].y" valueReference="398" description="Midpoint of aponeurosis link 81 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="link[81].z" valueReference="399" description="Midpoint of aponeurosis link 81 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="link[81].intact" valueReference="400" description="Whether aponeurosis link 81 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="link[82].x" valueReference="401" description="Midpoint of aponeurosis link 82 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="link[82].y" valueReference="402" description="Midpoint of aponeurosis link 82 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="link[82].z" valueReference="403" description="Midpoint of aponeurosis link 82 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="link[82].intact" valueReference="404" description="Whether aponeurosis link 82 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="link[83].x" valueReference="405" description="Midpoint of aponeurosis link 83 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="link[83].y" valueReference="406" description="Midpoint of aponeurosis link 83 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="link[83].z" valueReference="407" description="Midpoint of aponeurosis link 83 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="link[83].intact" valueReference="408" description="Whether aponeurosis link 83 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="link[84].x" valueReference="409" description="Midpoint of aponeurosis link 84 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="link[84].y" valueReference="410" description="Midpoint of aponeurosis link 84 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="link[84].z" valueReference="411" description="Midpoint of aponeurosis link 84 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="link[84].intact" valueReference="412" description="Whether aponeurosis link 84 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="link[85].x" valueReference="413" description="Midpoint of aponeurosis link 85 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="link[85].y" valueReference="414" description="Midpoint of aponeurosis link 85 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="link[85].z" valueReference="415" description="Midpoint of aponeurosis link 85 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="link[85].intact" valueReference="416" description="Whether aponeurosis link 85 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="link[86].x" valueReference="417" description="Midpoint of aponeurosis link 86 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="link[86].y" valueReference="418" description="Midpoint of aponeurosis link 86 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="link[86].z" valueReference="419" description="Midpoint of aponeurosis link 86 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="link[86].intact" valueReference="420" description="Whether aponeurosis link 86 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="link[87].x" valueReference="421" description="Midpoint of aponeurosis link 87 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="link[87].y" valueReference="422" description="Midpoint of aponeurosis link 87 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="link[87].z" valueReference="423" description="Midpoint of aponeurosis link 87 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="link[87].intact" valueReference="424" description="Whether aponeurosis link 87 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="link[88].x" valueReference="425" description="Midpoint of aponeurosis link 88 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="link[88].y" valueReference="426" description="Midpoint of aponeurosis link 88 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="link[88].z" valueReference="427" description="Midpoint of aponeurosis link 88 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="link[88].intact" valueReference="428" description="Whether aponeurosis link 88 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="link[89].x" valueReference="429" description="Midpoint of aponeurosis link 89 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="link[89].y" valueReference="430" description="Midpoint of aponeurosis link 89 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="link[89].z" valueReference="431" description="Midpoint of aponeurosis link 89 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="link[89].intact" valueReference="432" description="Whether aponeurosis link 89 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="link[90].x" valueReference="433" description="Midpoint of aponeurosis link 90 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="link[90].y" valueReference="434" description="Midpoint of aponeurosis link 90 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="link[90].z" valueReference="435" description="Midpoint of aponeurosis link 90 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="link[90].intact" valueReference="436" description="Whether aponeurosis link 90 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="link[91].x" valueReference="437" description="Midpoint of aponeurosis link 91 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="link[91].y" valueReference="438" description="Midpoint of aponeurosis link 91 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="link[91].z" valueReference="439" description="Midpoint of aponeurosis link 91 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="link[91].intact" valueReference="440" description="Whether aponeurosis link 91 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="link[92].x" valueReference="441" description="Midpoint of aponeurosis link 92 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="link[92].y" valueReference="442" description="Midpoint of aponeurosis link 92 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="link[92].z" valueReference="443" description="Midpoint of aponeurosis link 92 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="link[92].intact" valueReference="444" description="Whether aponeurosis link 92 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="link[93].x" valueReference="445" description="Midpoint of aponeurosis link 93 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="link[93].y" valueReference="446" description="Midpoint of aponeurosis link 93 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="link[93].z" valueReference="447" description="Midpoint of aponeurosis link 93 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="link[93].intact" valueReference="448" description="Whether aponeurosis link 93 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="link[94].x" valueReference="449" description="Midpoint of aponeurosis link 94 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="link[94].y" valueReference="450" description="Midpoint of aponeurosis link 94 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="link[94].z" valueReference="451" description="Midpoint of aponeurosis link 94 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="link[94].intact" valueReference="452" description="Whether aponeurosis link 94 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="link[95].x" valueReference="453" description="Midpoint of aponeurosis link 95 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="link[95].y" valueReference="454" description="Midpoint of aponeurosis link 95 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="link[95].z" valueReference="455" description="Midpoint of aponeurosis link 95 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="link[95].intact" valueReference="456" description="Whether aponeurosis link 95 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="link[96].x" valueReference="457" description="Midpoint of aponeurosis link 96 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="link[96].y" valueReference="458" description="Midpoint of aponeurosis link 96 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="link[96].z" valueReference="459" description="Midpoint of aponeurosis link 96 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="link[96].intact" valueReference="460" description="Whether aponeurosis link 96 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="link[97].x" valueReference="461" description="Midpoint of aponeurosis link 97 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="link[97].y" valueReference="462" description="Midpoint of aponeurosis link 97 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="link[97].z" valueReference="463" description="Midpoint of aponeurosis link 97 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="link[97].intact" valueReference="464" description="Whether aponeurosis link 97 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="link[98].x" valueReference="465" description="Midpoint of aponeurosis link 98 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="link[98].y" valueReference="466" description="Midpoint of aponeurosis link 98 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="link[98].z" valueReference="467" description="Midpoint of aponeurosis link 98 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="link[98].intact" valueReference="468" description="Whether aponeurosis link 98 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="link[99].x" valueReference="469" description="Midpoint of aponeurosis link 99 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="link[99].y" valueReference="470" description="Midpoint of aponeurosis link 99 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="link[99].z" valueReference="471" description="Midpoint of aponeurosis link 99 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="link[99].intact" valueReference="472" description="Whether aponeurosis link 99 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="link[100].x" valueReference="473" description="Midpoint of aponeurosis link 100 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="link[100].y" valueReference="474" description="Midpoint of aponeurosis link 100 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="link[100].z" valueReference="475" description="Midpoint of aponeurosis link 100 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="link[100].intact" valueReference="476" description="Whether aponeurosis link 100 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="link[101].x" valueReference="477" description="Midpoint of aponeurosis link 101 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="link[101].y" valueReference="478" description="Midpoint of aponeurosis link 101 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="link[101].z" valueReference="479" description="Midpoint of aponeurosis link 101 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="link[101].intact" valueReference="480" description="Whether aponeurosis link 101 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="link[102].x" valueReference="481" description="Midpoint of aponeurosis link 102 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="link[102].y" valueReference="482" description="Midpoint of aponeurosis link 102 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="link[102].z" valueReference="483" description="Midpoint of aponeurosis link 102 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="link[102].intact" valueReference="484" description="Whether aponeurosis link 102 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="link[103].x" valueReference="485" description="Midpoint of aponeurosis link 103 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="link[103].y" valueReference="486" description="Midpoint of aponeurosis link 103 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="link[103].z" valueReference="487" description="Midpoint of aponeurosis link 103 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="link[103].intact" valueReference="488" description="Whether aponeurosis link 103 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="link[104].x" valueReference="489" description="Midpoint of aponeurosis link 104 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="link[104].y" valueReference="490" description="Midpoint of aponeurosis link 104 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="link[104].z" valueReference="491" description="Midpoint of aponeurosis link 104 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="link[104].intact" valueReference="492" description="Whether aponeurosis link 104 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="link[105].x" valueReference="493" description="Midpoint of aponeurosis link 105 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="link[105].y" valueReference="494" description="Midpoint of aponeurosis link 105 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="link[105].z" valueReference="495" description="Midpoint of aponeurosis link 105 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="link[105].intact" valueReference="496" description="Whether aponeurosis link 105 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="link[106].x" valueReference="497" description="Midpoint of aponeurosis link 106 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="link[106].y" valueReference="498" description="Midpoint of aponeurosis link 106 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="link[106].z" valueReference="499" description="Midpoint of aponeurosis link 106 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="link[106].intact" valueReference="500" description="Whether aponeurosis link 106 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="link[107].x" valueReference="501" description="Midpoint of aponeurosis link 107 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="link[107].y" valueReference="502" description="Midpoint of aponeurosis link 107 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="link[107].z" valueReference="503" description="Midpoint of aponeurosis link 107 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="link[107].intact" valueReference="504" description="Whether aponeurosis link 107 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="link[108].x" valueReference="505" description="Midpoint of aponeurosis link 108 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="link[108].y" valueReference="506" description="Midpoint of aponeurosis link 108 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="link[108].z" valueReference="507" description="Midpoint of aponeurosis link 108 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="link[108].intact" valueReference="508" description="Whether aponeurosis link 108 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="link[109].x" valueReference="509" description="Midpoint of aponeurosis link 109 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="link[109].y" valueReference="510" description="Midpoint of aponeurosis link 109 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="link[109].z" valueReference="511" description="Midpoint of aponeurosis link 109 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="link[109].intact" valueReference="512" description="Whether aponeurosis link 109 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="link[110].x" valueReference="513" description="Midpoint of aponeurosis link 110 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="link[110].y" valueReference="514" description="Midpoint of aponeurosis link 110 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="link[110].z" valueReference="515" description="Midpoint of aponeurosis link 110 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="link[110].intact" valueReference="516" description="Whether aponeurosis link 110 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="link[111].x" valueReference="517" description="Midpoint of aponeurosis link 111 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="link[111].y" valueReference="518" description="Midpoint of aponeurosis link 111 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="link[111].z" valueReference="519" description="Midpoint of aponeurosis link 111 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="link[111].intact" valueReference="520" description="Whether aponeurosis link 111 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="link[112].x" valueReference="521" description="Midpoint of aponeurosis link 112 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="link[112].y" valueReference="522" description="Midpoint of aponeurosis link 112 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="link[112].z" valueReference="523" description="Midpoint of aponeurosis link 112 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="link[112].intact" valueReference="524" description="Whether aponeurosis link 112 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="link[113].x" valueReference="525" description="Midpoint of aponeurosis link 113 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="link[113].y" valueReference="526" description="Midpoint of aponeurosis link 113 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="link[113].z" valueReference="527" description="Midpoint of aponeurosis link 113 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="link[113].intact" valueReference="528" description="Whether aponeurosis link 113 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="link[114].x" valueReference="529" description="Midpoint of aponeurosis link 114 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="link[114].y" valueReference="530" description="Midpoint of aponeurosis link 114 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="link[114].z" valueReference="531" description="Midpoint of aponeurosis link 114 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="link[114].intact" valueReference="532" description="Whether aponeurosis link 114 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="link[115].x" valueReference="533" description="Midpoint of aponeurosis link 115 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="link[115].y" valueReference="534" description="Midpoint of aponeurosis link 115 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="link[115].z" valueReference="535" description="Midpoint of aponeurosis link 115 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="link[115].intact" valueReference="536" description="Whether aponeurosis link 115 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="link[116].x" valueReference="537" description="Midpoint of aponeurosis link 116 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="link[116].y" valueReference="538" description="Midpoint of aponeurosis link 116 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="link[116].z" valueReference="539" description="Midpoint of aponeurosis link 116 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="link[116].intact" valueReference="540" description="Whether aponeurosis link 116 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="link[117].x" valueReference="541" description="Midpoint of aponeurosis link 117 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="link[117].y" valueReference="542" description="Midpoint of aponeurosis link 117 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="link[117].z" valueReference="543" description="Midpoint of aponeurosis link 117 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="link[117].intact" valueReference="544" description="Whether aponeurosis link 117 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="link[118].x" valueReference="545" description="Midpoint of aponeurosis link 118 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="link[118].y" valueReference="546" description="Midpoint of aponeurosis link 118 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="link[118].z" valueReference="547" description="Midpoint of aponeurosis link 118 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="link[118].intact" valueReference="548" description="Whether aponeurosis link 118 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="link[119].x" valueReference="549" description="Midpoint of aponeurosis link 119 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="link[119].y" valueReference="550" description="Midpoint of aponeurosis link 119 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="link[119].z" valueReference="551" description="Midpoint of aponeurosis link 119 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="link[119].intact" valueReference="552" description="Whether aponeurosis link 119 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="link[120].x" valueReference="553" description="Midpoint of aponeurosis link 120 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="link[120].y" valueReference="554" description="Midpoint of aponeurosis link 120 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="link[120].z" valueReference="555" description="Midpoint of aponeurosis link 120 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="link[120].intact" valueReference="556" description="Whether aponeurosis link 120 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="link[121].x" valueReference="557" description="Midpoint of aponeurosis link 121 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="link[121].y" valueReference="558" description="Midpoint of aponeurosis link 121 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="link[121].z" valueReference="559" description="Midpoint of aponeurosis link 121 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="link[121].intact" valueReference="560" description="Whether aponeurosis link 121 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="link[122].x" valueReference="561" description="Midpoint of aponeurosis link 122 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="link[122].y" valueReference="562" description="Midpoint of aponeurosis link 122 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="link[122].z" valueReference="563" description="Midpoint of aponeurosis link 122 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="link[122].intact" valueReference="564" description="Whether aponeurosis link 122 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="link[123].x" valueReference="565" description="Midpoint of aponeurosis link 123 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="link[123].y" valueReference="566" description="Midpoint of aponeurosis link 123 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="link[123].z" valueReference="567" description="Midpoint of aponeurosis link 123 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="link[123].intact" valueReference="568" description="Whether aponeurosis link 123 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="link[124].x" valueReference="569" description="Midpoint of aponeurosis link 124 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="link[124].y" valueReference="570" description="Midpoint of aponeurosis link 124 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="link[124].z" valueReference="571" description="Midpoint of aponeurosis link 124 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="link[124].intact" valueReference="572" description="Whether aponeurosis link 124 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="link[125].x" valueReference="573" description="Midpoint of aponeurosis link 125 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="link[125].y" valueReference="574" description="Midpoint of aponeurosis link 125 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="link[125].z" valueReference="575" description="Midpoint of aponeurosis link 125 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="link[125].intact" valueReference="576" description="Whether aponeurosis link 125 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="link[126].x" valueReference="577" description="Midpoint of aponeurosis link 126 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="link[126].y" valueReference="578" description="Midpoint of aponeurosis link 126 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="link[126].z" valueReference="579" description="Midpoint of aponeurosis link 126 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="link[126].intact" valueReference="580" description="Whether aponeurosis link 126 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="link[127].x" valueReference="581" description="Midpoint of aponeurosis link 127 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="link[127].y" valueReference="582" description="Midpoint of aponeurosis link 127 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="link[127].z" valueReference="583" description="Midpoint of aponeurosis link 127 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="link[127].intact" valueReference="584" description="Whether aponeurosis link 127 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="link[128].x" valueReference="585" description="Midpoint of aponeurosis link 128 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="link[128].y" valueReference="586" description="Midpoint of aponeurosis link 128 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="link[128].z" valueReference="587" description="Midpoint of aponeurosis link 128 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="link[128].intact" valueReference="588" description="Whether aponeurosis link 128 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="link[129].x" valueReference="589" description="Midpoint of aponeurosis link 129 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="link[129].y" valueReference="590" description="Midpoint of aponeurosis link 129 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="link[129].z" valueReference="591" description="Midpoint of aponeurosis link 129 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="link[129].intact" valueReference="592" description="Whether aponeurosis link 129 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="link[130].x" valueReference="593" description="Midpoint of aponeurosis link 130 (world x); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="link[130].y" valueReference="594" description="Midpoint of aponeurosis link 130 (world y); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="link[130].z" valueReference="595" description="Midpoint of aponeurosis link 130 (world z); links column-major from low x, top layer first" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="link[130].intact" valueReference="596" description="Whether aponeurosis link 130 is intact (not cut)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="knife.x" valueReference="597" description="Knife tip (the cutter&apos;s tool point), world x" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="knife.y" valueReference="598" description="Knife tip (the cutter&apos;s tool point), world y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="knife.z" valueReference="599" description="Knife tip (the cutter&apos;s tool point), world z" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="links_intact" valueReference="600" description="Number of intact aponeurosis links" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="opening" valueReference="601" description="Mean layer opening: mean over intact links of the y widening of the aponeurosis layer" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="meat.energy" valueReference="602" description="Meat mechanical energy: modal kinetic + strain + link springs" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
