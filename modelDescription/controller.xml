<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable list in code by crates/fmi2; do not edit by hand. -->
<fmiModelDescription fmiVersion="2.0" modelName="controller" guid="{76acb29e-0e17-52a3-a152-44e69bde17a7}" description="Controller of the meat-cutting cell (Long, Khalil &amp; Martinet, ICAR 2013): vision guide line, passage sequencer, Cartesian computed torque for the cutter, impedance for the puller" author="meat-cutting-cell developers" version="0.1.0" generationTool="fmi2 (Rust) 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="controller" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="1/kg"/>
    <Unit name="1/s"/>
    <Unit name="1/s2"/>
    <Unit name="N"/>
    <Unit name="N.m"/>
    <Unit name="N.m.s/rad"/>
    <Unit name="N.s/m"/>
    <Unit name="N/m"/>
    <Unit name="m"/>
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
  <DefaultExperiment startTime="0.0" stopTime="45.0" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="cutter.kp" valueReference="0" description="Cutting robot: proportional gain K_p of eq. (15), every Cartesian axis" causality="parameter" variability="fixed">
      <Real unit="1/s2" start="2500.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="cutter.kd" valueReference="1" description="Cutting robot: derivative gain K_d of eq. (15)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="100.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="cutter.kn" valueReference="2" description="Cutting robot: null-space damping k_n, Z = -k_n qd (eq. 16)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="10.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="puller.lambda_y" valueReference="3" description="Pulling robot: inverse desired inertia Lambda along y (eq. 20)" causality="parameter" variability="fixed">
      <Real unit="1/kg" start="0.5"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="puller.kd_y" valueReference="4" description="Pulling robot: damping K_d along y" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="180.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="puller.kf_y" valueReference="5" description="Pulling robot: force gain K_f along y" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="puller.lambda" valueReference="6" description="Pulling robot: Lambda on the other five axes (x, z, rotations)" causality="parameter" variability="fixed">
      <Real unit="1/kg" start="1.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="puller.kp" valueReference="7" description="Pulling robot: K_p on the other five axes" causality="parameter" variability="fixed">
      <Real unit="N/m" start="2500.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="puller.kd" valueReference="8" description="Pulling robot: K_d on the other five axes" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="100.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="puller.kf" valueReference="9" description="Pulling robot: K_f on the other five axes (0: position hold, the set point is along y only)" causality="parameter" variability="fixed">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="puller.dead_zone" valueReference="10" description="Pulling robot: half-width of the dead zone of the y position spring" causality="parameter" variability="fixed">
      <Real unit="m" start="0.04"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="puller.dead_zone_stiffness" valueReference="11" description="Pulling robot: stiffness of the y position spring beyond the dead zone" causality="parameter" variability="fixed">
      <Real unit="N/m" start="5000.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="puller.kn" valueReference="12" description="Pulling robot: null-space damping k_n" causality="parameter" variability="fixed">
      <Real unit="1/s" start="10.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="pull_force" valueReference="13" description="Pull set point along +y (the wrench the robot exerts on the meat)" causality="parameter" variability="fixed">
      <Real unit="N" start="100.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="pull_ramp" valueReference="14" description="Time over which the pull ramps (quintic) from 0 to pull_force" causality="parameter" variability="fixed">
      <Real unit="s" start="1.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="duration.move" valueReference="15" description="Approach move to above the start extremity" causality="parameter" variability="fixed">
      <Real unit="s" start="1.5"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="duration.descend" valueReference="16" description="Descent to the passage depth" causality="parameter" variability="fixed">
      <Real unit="s" start="1.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="duration.cut" valueReference="17" description="Cut along the guide curve" causality="parameter" variability="fixed">
      <Real unit="s" start="4.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="duration.rise" valueReference="18" description="Rise above the meat after the cut" causality="parameter" variability="fixed">
      <Real unit="s" start="1.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="duration.return" valueReference="19" description="Return to home" causality="parameter" variability="fixed">
      <Real unit="s" start="1.5"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="depth[1]" valueReference="20" description="Knife-tip height of passage 1 (Table II)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.35"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="depth[2]" valueReference="21" description="Knife-tip height of passage 2 (Table II)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.33"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="depth[3]" valueReference="22" description="Knife-tip height of passage 3 (Table II)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.31"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="depth[4]" valueReference="23" description="Knife-tip height of passage 4 (Table II)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.29"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="depth[5]" valueReference="24" description="Knife-tip height of passage 5 (Table II)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.27"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="block.x_start" valueReference="25" description="Low-x extremity of the block" causality="parameter" variability="fixed">
      <Real unit="m" start="0.38"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="block.x_end" valueReference="26" description="High-x extremity of the block" causality="parameter" variability="fixed">
      <Real unit="m" start="0.62"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="approach_margin" valueReference="27" description="The cut runs from x_start - margin to x_end + margin" causality="parameter" variability="fixed">
      <Real unit="m" start="0.02"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="safe_height" valueReference="28" description="Knife-tip height of the approach, rise and return moves" causality="parameter" variability="fixed">
      <Real unit="m" start="0.45"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="home.x" valueReference="29" description="Home knife-tip position x (heading 0)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.36"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="home.y" valueReference="30" description="Home knife-tip position y" causality="parameter" variability="fixed">
      <Real unit="m" start="0.21"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="home.z" valueReference="31" description="Home knife-tip position z" causality="parameter" variability="fixed">
      <Real unit="m" start="0.45"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="vision_period" valueReference="32" description="Camera sample period (sample-and-hold)" causality="parameter" variability="fixed">
      <Real unit="s" start="0.04"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="dy_filter" valueReference="33" description="Time constant of the first-order low-pass on the local update dy (Experiment 2)" causality="parameter" variability="fixed">
      <Real unit="s" start="0.1"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="mass_scale" valueReference="34" description="Scale of every link&apos;s mass and inertia in the controller&apos;s robot model (1 = exact)" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="friction" valueReference="35" description="Viscous joint friction in the controller&apos;s robot model (the plant&apos;s nominal 0.1)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.1"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="local_update" valueReference="36" description="Experiment 2 (online local update of the desired y, eqs. 18-19) when true; Experiment 1 (guide fitted once per passage) when false" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="passages" valueReference="37" description="Number of passages to run (1..5, the first ones of Table II)" causality="parameter" variability="fixed">
      <Integer start="5"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="cutter.q[1]" valueReference="38" description="Cutting robot joint position, joint 1" causality="input" variability="continuous">
      <Real unit="rad" start="0.5102743244629676"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="cutter.q[2]" valueReference="39" description="Cutting robot joint position, joint 2" causality="input" variability="continuous">
      <Real unit="rad" start="-0.08829304218091415"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="cutter.q[3]" valueReference="40" description="Cutting robot joint position, joint 3" causality="input" variability="continuous">
      <Real unit="rad" start="0.01916186327451524"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="cutter.q[4]" valueReference="41" description="Cutting robot joint position, joint 4" causality="input" variability="continuous">
      <Real unit="rad" start="1.691582599425269"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="cutter.q[5]" valueReference="42" description="Cutting robot joint position, joint 5" causality="input" variability="continuous">
      <Real unit="rad" start="-0.0017271669228484331"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="cutter.q[6]" valueReference="43" description="Cutting robot joint position, joint 6" causality="input" variability="continuous">
      <Real unit="rad" start="-1.361733439810532"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="cutter.q[7]" valueReference="44" description="Cutting robot joint position, joint 7" causality="input" variability="continuous">
      <Real unit="rad" start="0.5297200269457707"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="cutter.qd[1]" valueReference="45" description="Cutting robot joint velocity, joint 1" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="cutter.qd[2]" valueReference="46" description="Cutting robot joint velocity, joint 2" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="cutter.qd[3]" valueReference="47" description="Cutting robot joint velocity, joint 3" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="cutter.qd[4]" valueReference="48" description="Cutting robot joint velocity, joint 4" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="cutter.qd[5]" valueReference="49" description="Cutting robot joint velocity, joint 5" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="cutter.qd[6]" valueReference="50" description="Cutting robot joint velocity, joint 6" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="cutter.qd[7]" valueReference="51" description="Cutting robot joint velocity, joint 7" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="puller.q[1]" valueReference="52" description="Pulling robot joint position, joint 1" causality="input" variability="continuous">
      <Real unit="rad" start="-0.16814879114099862"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="puller.q[2]" valueReference="53" description="Pulling robot joint position, joint 2" causality="input" variability="continuous">
      <Real unit="rad" start="-0.3645370066842294"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="puller.q[3]" valueReference="54" description="Pulling robot joint position, joint 3" causality="input" variability="continuous">
      <Real unit="rad" start="-0.012954326549673018"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="puller.q[4]" valueReference="55" description="Pulling robot joint position, joint 4" causality="input" variability="continuous">
      <Real unit="rad" start="1.5630839105940288"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="puller.q[5]" valueReference="56" description="Pulling robot joint position, joint 5" causality="input" variability="continuous">
      <Real unit="rad" start="0.004928726052423443"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="puller.q[6]" valueReference="57" description="Pulling robot joint position, joint 6" causality="input" variability="continuous">
      <Real unit="rad" start="-1.2140036600326034"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="puller.q[7]" valueReference="58" description="Pulling robot joint position, joint 7" causality="input" variability="continuous">
      <Real unit="rad" start="-0.1819734328388283"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="puller.qd[1]" valueReference="59" description="Pulling robot joint velocity, joint 1" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="puller.qd[2]" valueReference="60" description="Pulling robot joint velocity, joint 2" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="puller.qd[3]" valueReference="61" description="Pulling robot joint velocity, joint 3" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="puller.qd[4]" valueReference="62" description="Pulling robot joint velocity, joint 4" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="puller.qd[5]" valueReference="63" description="Pulling robot joint velocity, joint 5" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="puller.qd[6]" valueReference="64" description="Pulling robot joint velocity, joint 6" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="puller.qd[7]" valueReference="65" description="Pulling robot joint velocity, joint 7" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="puller.wrench[1]" valueReference="66" description="fx the puller exerts on the meat (world axes, moment about the tool point)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="puller.wrench[2]" valueReference="67" description="fy the puller exerts on the meat (world axes, moment about the tool point)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="puller.wrench[3]" valueReference="68" description="fz the puller exerts on the meat (world axes, moment about the tool point)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="puller.wrench[4]" valueReference="69" description="mx the puller exerts on the meat (world axes, moment about the tool point)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="puller.wrench[5]" valueReference="70" description="my the puller exerts on the meat (world axes, moment about the tool point)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="puller.wrench[6]" valueReference="71" description="mz the puller exerts on the meat (world axes, moment about the tool point)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="link[1].x" valueReference="72" description="Midpoint of aponeurosis link 1 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.38"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="link[1].y" valueReference="73" description="Midpoint of aponeurosis link 1 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23827"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="link[1].z" valueReference="74" description="Midpoint of aponeurosis link 1 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.365"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="link[1].intact" valueReference="75" description="Whether aponeurosis link 1 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="link[2].x" valueReference="76" description="Midpoint of aponeurosis link 2 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.38"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="link[2].y" valueReference="77" description="Midpoint of aponeurosis link 2 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23677"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="link[2].z" valueReference="78" description="Midpoint of aponeurosis link 2 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.355"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="link[2].intact" valueReference="79" description="Whether aponeurosis link 2 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="link[3].x" valueReference="80" description="Midpoint of aponeurosis link 3 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.38"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="link[3].y" valueReference="81" description="Midpoint of aponeurosis link 3 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23527"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="link[3].z" valueReference="82" description="Midpoint of aponeurosis link 3 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.345"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="link[3].intact" valueReference="83" description="Whether aponeurosis link 3 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="link[4].x" valueReference="84" description="Midpoint of aponeurosis link 4 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.38"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="link[4].y" valueReference="85" description="Midpoint of aponeurosis link 4 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23377"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="link[4].z" valueReference="86" description="Midpoint of aponeurosis link 4 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.33499999999999996"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="link[4].intact" valueReference="87" description="Whether aponeurosis link 4 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="link[5].x" valueReference="88" description="Midpoint of aponeurosis link 5 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.38"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="link[5].y" valueReference="89" description="Midpoint of aponeurosis link 5 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23227"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="link[5].z" valueReference="90" description="Midpoint of aponeurosis link 5 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.325"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="link[5].intact" valueReference="91" description="Whether aponeurosis link 5 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="link[6].x" valueReference="92" description="Midpoint of aponeurosis link 6 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.38"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="link[6].y" valueReference="93" description="Midpoint of aponeurosis link 6 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23077"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="link[6].z" valueReference="94" description="Midpoint of aponeurosis link 6 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.315"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="link[6].intact" valueReference="95" description="Whether aponeurosis link 6 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="link[7].x" valueReference="96" description="Midpoint of aponeurosis link 7 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.38"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="link[7].y" valueReference="97" description="Midpoint of aponeurosis link 7 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22927"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="link[7].z" valueReference="98" description="Midpoint of aponeurosis link 7 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.305"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="link[7].intact" valueReference="99" description="Whether aponeurosis link 7 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="link[8].x" valueReference="100" description="Midpoint of aponeurosis link 8 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.38"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="link[8].y" valueReference="101" description="Midpoint of aponeurosis link 8 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22777"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="link[8].z" valueReference="102" description="Midpoint of aponeurosis link 8 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.295"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="link[8].intact" valueReference="103" description="Whether aponeurosis link 8 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="link[9].x" valueReference="104" description="Midpoint of aponeurosis link 9 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.38"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="link[9].y" valueReference="105" description="Midpoint of aponeurosis link 9 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22627"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="link[9].z" valueReference="106" description="Midpoint of aponeurosis link 9 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.285"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="link[9].intact" valueReference="107" description="Whether aponeurosis link 9 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="link[10].x" valueReference="108" description="Midpoint of aponeurosis link 10 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.38"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="link[10].y" valueReference="109" description="Midpoint of aponeurosis link 10 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22477"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="link[10].z" valueReference="110" description="Midpoint of aponeurosis link 10 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.275"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="link[10].intact" valueReference="111" description="Whether aponeurosis link 10 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="link[11].x" valueReference="112" description="Midpoint of aponeurosis link 11 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.4"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="link[11].y" valueReference="113" description="Midpoint of aponeurosis link 11 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23475000000000001"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="link[11].z" valueReference="114" description="Midpoint of aponeurosis link 11 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.365"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="link[11].intact" valueReference="115" description="Whether aponeurosis link 11 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="link[12].x" valueReference="116" description="Midpoint of aponeurosis link 12 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.4"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="link[12].y" valueReference="117" description="Midpoint of aponeurosis link 12 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23325"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="link[12].z" valueReference="118" description="Midpoint of aponeurosis link 12 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.355"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="link[12].intact" valueReference="119" description="Whether aponeurosis link 12 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="link[13].x" valueReference="120" description="Midpoint of aponeurosis link 13 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.4"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="link[13].y" valueReference="121" description="Midpoint of aponeurosis link 13 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23175"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="link[13].z" valueReference="122" description="Midpoint of aponeurosis link 13 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.345"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="link[13].intact" valueReference="123" description="Whether aponeurosis link 13 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="link[14].x" valueReference="124" description="Midpoint of aponeurosis link 14 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.4"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="link[14].y" valueReference="125" description="Midpoint of aponeurosis link 14 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23025"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="link[14].z" valueReference="126" description="Midpoint of aponeurosis link 14 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.33499999999999996"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="link[14].intact" valueReference="127" description="Whether aponeurosis link 14 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="link[15].x" valueReference="128" description="Midpoint of aponeurosis link 15 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.4"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="link[15].y" valueReference="129" description="Midpoint of aponeurosis link 15 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22875"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="link[15].z" valueReference="130" description="Midpoint of aponeurosis link 15 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.325"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="link[15].intact" valueReference="131" description="Whether aponeurosis link 15 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="link[16].x" valueReference="132" description="Midpoint of aponeurosis link 16 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.4"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="link[16].y" valueReference="133" description="Midpoint of aponeurosis link 16 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22725"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="link[16].z" valueReference="134" description="Midpoint of aponeurosis link 16 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.315"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="link[16].intact" valueReference="135" description="Whether aponeurosis link 16 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="link[17].x" valueReference="136" description="Midpoint of aponeurosis link 17 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.4"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="link[17].y" valueReference="137" description="Midpoint of aponeurosis link 17 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22575"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="link[17].z" valueReference="138" description="Midpoint of aponeurosis link 17 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.305"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="link[17].intact" valueReference="139" description="Whether aponeurosis link 17 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="link[18].x" valueReference="140" description="Midpoint of aponeurosis link 18 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.4"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="link[18].y" valueReference="141" description="Midpoint of aponeurosis link 18 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22425"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="link[18].z" valueReference="142" description="Midpoint of aponeurosis link 18 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.295"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="link[18].intact" valueReference="143" description="Whether aponeurosis link 18 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="link[19].x" valueReference="144" description="Midpoint of aponeurosis link 19 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.4"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="link[19].y" valueReference="145" description="Midpoint of aponeurosis link 19 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22275"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="link[19].z" valueReference="146" description="Midpoint of aponeurosis link 19 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.285"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="link[19].intact" valueReference="147" description="Whether aponeurosis link 19 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="link[20].x" valueReference="148" description="Midpoint of aponeurosis link 20 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.4"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="link[20].y" valueReference="149" description="Midpoint of aponeurosis link 20 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22125"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="link[20].z" valueReference="150" description="Midpoint of aponeurosis link 20 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.275"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="link[20].intact" valueReference="151" description="Whether aponeurosis link 20 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="link[21].x" valueReference="152" description="Midpoint of aponeurosis link 21 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.42"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="link[21].y" valueReference="153" description="Midpoint of aponeurosis link 21 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23187000000000002"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="link[21].z" valueReference="154" description="Midpoint of aponeurosis link 21 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.365"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="link[21].intact" valueReference="155" description="Whether aponeurosis link 21 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="link[22].x" valueReference="156" description="Midpoint of aponeurosis link 22 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.42"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="link[22].y" valueReference="157" description="Midpoint of aponeurosis link 22 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23037000000000002"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="link[22].z" valueReference="158" description="Midpoint of aponeurosis link 22 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.355"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="link[22].intact" valueReference="159" description="Whether aponeurosis link 22 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="link[23].x" valueReference="160" description="Midpoint of aponeurosis link 23 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.42"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="link[23].y" valueReference="161" description="Midpoint of aponeurosis link 23 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22887000000000002"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="link[23].z" valueReference="162" description="Midpoint of aponeurosis link 23 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.345"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="link[23].intact" valueReference="163" description="Whether aponeurosis link 23 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="link[24].x" valueReference="164" description="Midpoint of aponeurosis link 24 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.42"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="link[24].y" valueReference="165" description="Midpoint of aponeurosis link 24 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22737000000000002"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="link[24].z" valueReference="166" description="Midpoint of aponeurosis link 24 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.33499999999999996"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="link[24].intact" valueReference="167" description="Whether aponeurosis link 24 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="link[25].x" valueReference="168" description="Midpoint of aponeurosis link 25 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.42"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="link[25].y" valueReference="169" description="Midpoint of aponeurosis link 25 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22587000000000002"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="link[25].z" valueReference="170" description="Midpoint of aponeurosis link 25 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.325"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="link[25].intact" valueReference="171" description="Whether aponeurosis link 25 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="link[26].x" valueReference="172" description="Midpoint of aponeurosis link 26 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.42"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="link[26].y" valueReference="173" description="Midpoint of aponeurosis link 26 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22437"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="link[26].z" valueReference="174" description="Midpoint of aponeurosis link 26 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.315"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="link[26].intact" valueReference="175" description="Whether aponeurosis link 26 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="link[27].x" valueReference="176" description="Midpoint of aponeurosis link 27 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.42"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="link[27].y" valueReference="177" description="Midpoint of aponeurosis link 27 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22287"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="link[27].z" valueReference="178" description="Midpoint of aponeurosis link 27 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.305"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="link[27].intact" valueReference="179" description="Whether aponeurosis link 27 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="link[28].x" valueReference="180" description="Midpoint of aponeurosis link 28 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.42"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="link[28].y" valueReference="181" description="Midpoint of aponeurosis link 28 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22137"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="link[28].z" valueReference="182" description="Midpoint of aponeurosis link 28 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.295"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="link[28].intact" valueReference="183" description="Whether aponeurosis link 28 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="link[29].x" valueReference="184" description="Midpoint of aponeurosis link 29 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.42"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="link[29].y" valueReference="185" description="Midpoint of aponeurosis link 29 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21987"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="link[29].z" valueReference="186" description="Midpoint of aponeurosis link 29 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.285"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="link[29].intact" valueReference="187" description="Whether aponeurosis link 29 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="link[30].x" valueReference="188" description="Midpoint of aponeurosis link 30 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.42"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="link[30].y" valueReference="189" description="Midpoint of aponeurosis link 30 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21837"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="link[30].z" valueReference="190" description="Midpoint of aponeurosis link 30 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.275"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="link[30].intact" valueReference="191" description="Whether aponeurosis link 30 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="link[31].x" valueReference="192" description="Midpoint of aponeurosis link 31 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.44"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="link[31].y" valueReference="193" description="Midpoint of aponeurosis link 31 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22963"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="link[31].z" valueReference="194" description="Midpoint of aponeurosis link 31 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.365"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="link[31].intact" valueReference="195" description="Whether aponeurosis link 31 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="link[32].x" valueReference="196" description="Midpoint of aponeurosis link 32 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.44"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="link[32].y" valueReference="197" description="Midpoint of aponeurosis link 32 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22813"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="link[32].z" valueReference="198" description="Midpoint of aponeurosis link 32 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.355"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="link[32].intact" valueReference="199" description="Whether aponeurosis link 32 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="link[33].x" valueReference="200" description="Midpoint of aponeurosis link 33 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.44"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="link[33].y" valueReference="201" description="Midpoint of aponeurosis link 33 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22663"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="link[33].z" valueReference="202" description="Midpoint of aponeurosis link 33 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.345"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="link[33].intact" valueReference="203" description="Whether aponeurosis link 33 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="link[34].x" valueReference="204" description="Midpoint of aponeurosis link 34 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.44"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="link[34].y" valueReference="205" description="Midpoint of aponeurosis link 34 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22513"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="link[34].z" valueReference="206" description="Midpoint of aponeurosis link 34 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.33499999999999996"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="link[34].intact" valueReference="207" description="Whether aponeurosis link 34 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="link[35].x" valueReference="208" description="Midpoint of aponeurosis link 35 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.44"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="link[35].y" valueReference="209" description="Midpoint of aponeurosis link 35 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22363"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="link[35].z" valueReference="210" description="Midpoint of aponeurosis link 35 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.325"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="link[35].intact" valueReference="211" description="Whether aponeurosis link 35 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="link[36].x" valueReference="212" description="Midpoint of aponeurosis link 36 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.44"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="link[36].y" valueReference="213" description="Midpoint of aponeurosis link 36 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22213"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="link[36].z" valueReference="214" description="Midpoint of aponeurosis link 36 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.315"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="link[36].intact" valueReference="215" description="Whether aponeurosis link 36 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="link[37].x" valueReference="216" description="Midpoint of aponeurosis link 37 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.44"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="link[37].y" valueReference="217" description="Midpoint of aponeurosis link 37 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22063"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="link[37].z" valueReference="218" description="Midpoint of aponeurosis link 37 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.305"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="link[37].intact" valueReference="219" description="Whether aponeurosis link 37 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="link[38].x" valueReference="220" description="Midpoint of aponeurosis link 38 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.44"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="link[38].y" valueReference="221" description="Midpoint of aponeurosis link 38 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21913"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="link[38].z" valueReference="222" description="Midpoint of aponeurosis link 38 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.295"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="link[38].intact" valueReference="223" description="Whether aponeurosis link 38 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="link[39].x" valueReference="224" description="Midpoint of aponeurosis link 39 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.44"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="link[39].y" valueReference="225" description="Midpoint of aponeurosis link 39 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21763"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="link[39].z" valueReference="226" description="Midpoint of aponeurosis link 39 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.285"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="link[39].intact" valueReference="227" description="Whether aponeurosis link 39 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="link[40].x" valueReference="228" description="Midpoint of aponeurosis link 40 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.44"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="link[40].y" valueReference="229" description="Midpoint of aponeurosis link 40 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21613"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="link[40].z" valueReference="230" description="Midpoint of aponeurosis link 40 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.275"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="link[40].intact" valueReference="231" description="Whether aponeurosis link 40 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="link[41].x" valueReference="232" description="Midpoint of aponeurosis link 41 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.46"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="link[41].y" valueReference="233" description="Midpoint of aponeurosis link 41 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22803"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="link[41].z" valueReference="234" description="Midpoint of aponeurosis link 41 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.365"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="link[41].intact" valueReference="235" description="Whether aponeurosis link 41 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="link[42].x" valueReference="236" description="Midpoint of aponeurosis link 42 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.46"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="link[42].y" valueReference="237" description="Midpoint of aponeurosis link 42 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22653"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="link[42].z" valueReference="238" description="Midpoint of aponeurosis link 42 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.355"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="link[42].intact" valueReference="239" description="Whether aponeurosis link 42 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="link[43].x" valueReference="240" description="Midpoint of aponeurosis link 43 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.46"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="link[43].y" valueReference="241" description="Midpoint of aponeurosis link 43 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22503"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="link[43].z" valueReference="242" description="Midpoint of aponeurosis link 43 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.345"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="link[43].intact" valueReference="243" description="Whether aponeurosis link 43 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="link[44].x" valueReference="244" description="Midpoint of aponeurosis link 44 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.46"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="link[44].y" valueReference="245" description="Midpoint of aponeurosis link 44 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22353"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="link[44].z" valueReference="246" description="Midpoint of aponeurosis link 44 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.33499999999999996"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="link[44].intact" valueReference="247" description="Whether aponeurosis link 44 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="link[45].x" valueReference="248" description="Midpoint of aponeurosis link 45 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.46"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="link[45].y" valueReference="249" description="Midpoint of aponeurosis link 45 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22203"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="link[45].z" valueReference="250" description="Midpoint of aponeurosis link 45 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.325"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="link[45].intact" valueReference="251" description="Whether aponeurosis link 45 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="link[46].x" valueReference="252" description="Midpoint of aponeurosis link 46 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.46"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="link[46].y" valueReference="253" description="Midpoint of aponeurosis link 46 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22053"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="link[46].z" valueReference="254" description="Midpoint of aponeurosis link 46 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.315"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="link[46].intact" valueReference="255" description="Whether aponeurosis link 46 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="link[47].x" valueReference="256" description="Midpoint of aponeurosis link 47 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.46"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="link[47].y" valueReference="257" description="Midpoint of aponeurosis link 47 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21903"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="link[47].z" valueReference="258" description="Midpoint of aponeurosis link 47 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.305"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="link[47].intact" valueReference="259" description="Whether aponeurosis link 47 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="link[48].x" valueReference="260" description="Midpoint of aponeurosis link 48 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.46"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="link[48].y" valueReference="261" description="Midpoint of aponeurosis link 48 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21753"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="link[48].z" valueReference="262" description="Midpoint of aponeurosis link 48 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.295"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="link[48].intact" valueReference="263" description="Whether aponeurosis link 48 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="link[49].x" valueReference="264" description="Midpoint of aponeurosis link 49 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.46"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="link[49].y" valueReference="265" description="Midpoint of aponeurosis link 49 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21603"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="link[49].z" valueReference="266" description="Midpoint of aponeurosis link 49 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.285"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="link[49].intact" valueReference="267" description="Whether aponeurosis link 49 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="link[50].x" valueReference="268" description="Midpoint of aponeurosis link 50 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.46"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="link[50].y" valueReference="269" description="Midpoint of aponeurosis link 50 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21453"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="link[50].z" valueReference="270" description="Midpoint of aponeurosis link 50 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.275"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="link[50].intact" valueReference="271" description="Whether aponeurosis link 50 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="link[51].x" valueReference="272" description="Midpoint of aponeurosis link 51 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.48"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="link[51].y" valueReference="273" description="Midpoint of aponeurosis link 51 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22707"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="link[51].z" valueReference="274" description="Midpoint of aponeurosis link 51 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.365"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="link[51].intact" valueReference="275" description="Whether aponeurosis link 51 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="link[52].x" valueReference="276" description="Midpoint of aponeurosis link 52 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.48"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="link[52].y" valueReference="277" description="Midpoint of aponeurosis link 52 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22557"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="link[52].z" valueReference="278" description="Midpoint of aponeurosis link 52 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.355"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="link[52].intact" valueReference="279" description="Whether aponeurosis link 52 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="link[53].x" valueReference="280" description="Midpoint of aponeurosis link 53 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.48"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="link[53].y" valueReference="281" description="Midpoint of aponeurosis link 53 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22407"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="link[53].z" valueReference="282" description="Midpoint of aponeurosis link 53 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.345"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="link[53].intact" valueReference="283" description="Whether aponeurosis link 53 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="link[54].x" valueReference="284" description="Midpoint of aponeurosis link 54 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.48"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="link[54].y" valueReference="285" description="Midpoint of aponeurosis link 54 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22257"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="link[54].z" valueReference="286" description="Midpoint of aponeurosis link 54 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.33499999999999996"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="link[54].intact" valueReference="287" description="Whether aponeurosis link 54 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="link[55].x" valueReference="288" description="Midpoint of aponeurosis link 55 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.48"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="link[55].y" valueReference="289" description="Midpoint of aponeurosis link 55 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22107"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="link[55].z" valueReference="290" description="Midpoint of aponeurosis link 55 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.325"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="link[55].intact" valueReference="291" description="Whether aponeurosis link 55 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="link[56].x" valueReference="292" description="Midpoint of aponeurosis link 56 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.48"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="link[56].y" valueReference="293" description="Midpoint of aponeurosis link 56 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21957"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="link[56].z" valueReference="294" description="Midpoint of aponeurosis link 56 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.315"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="link[56].intact" valueReference="295" description="Whether aponeurosis link 56 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="link[57].x" valueReference="296" description="Midpoint of aponeurosis link 57 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.48"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="link[57].y" valueReference="297" description="Midpoint of aponeurosis link 57 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21806999999999999"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="link[57].z" valueReference="298" description="Midpoint of aponeurosis link 57 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.305"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="link[57].intact" valueReference="299" description="Whether aponeurosis link 57 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="link[58].x" valueReference="300" description="Midpoint of aponeurosis link 58 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.48"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="link[58].y" valueReference="301" description="Midpoint of aponeurosis link 58 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21656999999999998"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="link[58].z" valueReference="302" description="Midpoint of aponeurosis link 58 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.295"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="link[58].intact" valueReference="303" description="Whether aponeurosis link 58 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="link[59].x" valueReference="304" description="Midpoint of aponeurosis link 59 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.48"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="link[59].y" valueReference="305" description="Midpoint of aponeurosis link 59 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21506999999999998"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="link[59].z" valueReference="306" description="Midpoint of aponeurosis link 59 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.285"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="link[59].intact" valueReference="307" description="Whether aponeurosis link 59 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="link[60].x" valueReference="308" description="Midpoint of aponeurosis link 60 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.48"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="link[60].y" valueReference="309" description="Midpoint of aponeurosis link 60 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21356999999999998"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="link[60].z" valueReference="310" description="Midpoint of aponeurosis link 60 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.275"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="link[60].intact" valueReference="311" description="Whether aponeurosis link 60 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="link[61].x" valueReference="312" description="Midpoint of aponeurosis link 61 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="link[61].y" valueReference="313" description="Midpoint of aponeurosis link 61 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22675"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="link[61].z" valueReference="314" description="Midpoint of aponeurosis link 61 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.365"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="link[61].intact" valueReference="315" description="Whether aponeurosis link 61 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="link[62].x" valueReference="316" description="Midpoint of aponeurosis link 62 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="link[62].y" valueReference="317" description="Midpoint of aponeurosis link 62 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22525"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="link[62].z" valueReference="318" description="Midpoint of aponeurosis link 62 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.355"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="link[62].intact" valueReference="319" description="Whether aponeurosis link 62 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="link[63].x" valueReference="320" description="Midpoint of aponeurosis link 63 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="link[63].y" valueReference="321" description="Midpoint of aponeurosis link 63 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22375"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="link[63].z" valueReference="322" description="Midpoint of aponeurosis link 63 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.345"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="link[63].intact" valueReference="323" description="Whether aponeurosis link 63 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="link[64].x" valueReference="324" description="Midpoint of aponeurosis link 64 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="link[64].y" valueReference="325" description="Midpoint of aponeurosis link 64 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22225"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="link[64].z" valueReference="326" description="Midpoint of aponeurosis link 64 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.33499999999999996"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="link[64].intact" valueReference="327" description="Whether aponeurosis link 64 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="link[65].x" valueReference="328" description="Midpoint of aponeurosis link 65 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="link[65].y" valueReference="329" description="Midpoint of aponeurosis link 65 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22075"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="link[65].z" valueReference="330" description="Midpoint of aponeurosis link 65 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.325"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="link[65].intact" valueReference="331" description="Whether aponeurosis link 65 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="link[66].x" valueReference="332" description="Midpoint of aponeurosis link 66 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="link[66].y" valueReference="333" description="Midpoint of aponeurosis link 66 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21925"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="link[66].z" valueReference="334" description="Midpoint of aponeurosis link 66 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.315"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="link[66].intact" valueReference="335" description="Whether aponeurosis link 66 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="link[67].x" valueReference="336" description="Midpoint of aponeurosis link 67 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="link[67].y" valueReference="337" description="Midpoint of aponeurosis link 67 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21775"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="link[67].z" valueReference="338" description="Midpoint of aponeurosis link 67 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.305"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="link[67].intact" valueReference="339" description="Whether aponeurosis link 67 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="link[68].x" valueReference="340" description="Midpoint of aponeurosis link 68 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="link[68].y" valueReference="341" description="Midpoint of aponeurosis link 68 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21625"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="link[68].z" valueReference="342" description="Midpoint of aponeurosis link 68 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.295"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="link[68].intact" valueReference="343" description="Whether aponeurosis link 68 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="link[69].x" valueReference="344" description="Midpoint of aponeurosis link 69 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="link[69].y" valueReference="345" description="Midpoint of aponeurosis link 69 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21475"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="link[69].z" valueReference="346" description="Midpoint of aponeurosis link 69 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.285"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="link[69].intact" valueReference="347" description="Whether aponeurosis link 69 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="link[70].x" valueReference="348" description="Midpoint of aponeurosis link 70 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="link[70].y" valueReference="349" description="Midpoint of aponeurosis link 70 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21325"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="link[70].z" valueReference="350" description="Midpoint of aponeurosis link 70 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.275"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="link[70].intact" valueReference="351" description="Whether aponeurosis link 70 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="link[71].x" valueReference="352" description="Midpoint of aponeurosis link 71 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.52"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="link[71].y" valueReference="353" description="Midpoint of aponeurosis link 71 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22707"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="link[71].z" valueReference="354" description="Midpoint of aponeurosis link 71 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.365"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="link[71].intact" valueReference="355" description="Whether aponeurosis link 71 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="link[72].x" valueReference="356" description="Midpoint of aponeurosis link 72 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.52"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="link[72].y" valueReference="357" description="Midpoint of aponeurosis link 72 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22557"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="link[72].z" valueReference="358" description="Midpoint of aponeurosis link 72 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.355"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="link[72].intact" valueReference="359" description="Whether aponeurosis link 72 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="link[73].x" valueReference="360" description="Midpoint of aponeurosis link 73 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.52"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="link[73].y" valueReference="361" description="Midpoint of aponeurosis link 73 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22407"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="link[73].z" valueReference="362" description="Midpoint of aponeurosis link 73 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.345"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="link[73].intact" valueReference="363" description="Whether aponeurosis link 73 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="link[74].x" valueReference="364" description="Midpoint of aponeurosis link 74 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.52"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="link[74].y" valueReference="365" description="Midpoint of aponeurosis link 74 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22257"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="link[74].z" valueReference="366" description="Midpoint of aponeurosis link 74 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.33499999999999996"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="link[74].intact" valueReference="367" description="Whether aponeurosis link 74 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="link[75].x" valueReference="368" description="Midpoint of aponeurosis link 75 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.52"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="link[75].y" valueReference="369" description="Midpoint of aponeurosis link 75 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22107"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="link[75].z" valueReference="370" description="Midpoint of aponeurosis link 75 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.325"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="link[75].intact" valueReference="371" description="Whether aponeurosis link 75 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="link[76].x" valueReference="372" description="Midpoint of aponeurosis link 76 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.52"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="link[76].y" valueReference="373" description="Midpoint of aponeurosis link 76 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21957"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="link[76].z" valueReference="374" description="Midpoint of aponeurosis link 76 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.315"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="link[76].intact" valueReference="375" description="Whether aponeurosis link 76 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="link[77].x" valueReference="376" description="Midpoint of aponeurosis link 77 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.52"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="link[77].y" valueReference="377" description="Midpoint of aponeurosis link 77 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21806999999999999"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="link[77].z" valueReference="378" description="Midpoint of aponeurosis link 77 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.305"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="link[77].intact" valueReference="379" description="Whether aponeurosis link 77 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="link[78].x" valueReference="380" description="Midpoint of aponeurosis link 78 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.52"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="link[78].y" valueReference="381" description="Midpoint of aponeurosis link 78 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21656999999999998"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="link[78].z" valueReference="382" description="Midpoint of aponeurosis link 78 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.295"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="link[78].intact" valueReference="383" description="Whether aponeurosis link 78 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="link[79].x" valueReference="384" description="Midpoint of aponeurosis link 79 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.52"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="link[79].y" valueReference="385" description="Midpoint of aponeurosis link 79 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21506999999999998"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="link[79].z" valueReference="386" description="Midpoint of aponeurosis link 79 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.285"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="link[79].intact" valueReference="387" description="Whether aponeurosis link 79 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="link[80].x" valueReference="388" description="Midpoint of aponeurosis link 80 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.52"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="link[80].y" valueReference="389" description="Midpoint of aponeurosis link 80 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21356999999999998"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="link[80].z" valueReference="390" description="Midpoint of aponeurosis link 80 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.275"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="link[80].intact" valueReference="391" description="Whether aponeurosis link 80 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="link[81].x" valueReference="392" description="Midpoint of aponeurosis link 81 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.54"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="link[81].y" valueReference="393" description="Midpoint of aponeurosis link 81 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22803"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="link[81].z" valueReference="394" description="Midpoint of aponeurosis link 81 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.365"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="link[81].intact" valueReference="395" description="Whether aponeurosis link 81 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="link[82].x" valueReference="396" description="Midpoint of aponeurosis link 82 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.54"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="link[82].y" valueReference="397" description="Midpoint of aponeurosis link 82 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22653"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="link[82].z" valueReference="398" description="Midpoint of aponeurosis link 82 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.355"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="link[82].intact" valueReference="399" description="Whether aponeurosis link 82 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="link[83].x" valueReference="400" description="Midpoint of aponeurosis link 83 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.54"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="link[83].y" valueReference="401" description="Midpoint of aponeurosis link 83 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22503"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="link[83].z" valueReference="402" description="Midpoint of aponeurosis link 83 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.345"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="link[83].intact" valueReference="403" description="Whether aponeurosis link 83 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="link[84].x" valueReference="404" description="Midpoint of aponeurosis link 84 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.54"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="link[84].y" valueReference="405" description="Midpoint of aponeurosis link 84 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22353"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="link[84].z" valueReference="406" description="Midpoint of aponeurosis link 84 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.33499999999999996"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="link[84].intact" valueReference="407" description="Whether aponeurosis link 84 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="link[85].x" valueReference="408" description="Midpoint of aponeurosis link 85 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.54"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="link[85].y" valueReference="409" description="Midpoint of aponeurosis link 85 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22203"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="link[85].z" valueReference="410" description="Midpoint of aponeurosis link 85 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.325"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="link[85].intact" valueReference="411" description="Whether aponeurosis link 85 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="link[86].x" valueReference="412" description="Midpoint of aponeurosis link 86 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.54"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="link[86].y" valueReference="413" description="Midpoint of aponeurosis link 86 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22053"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="link[86].z" valueReference="414" description="Midpoint of aponeurosis link 86 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.315"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="link[86].intact" valueReference="415" description="Whether aponeurosis link 86 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="link[87].x" valueReference="416" description="Midpoint of aponeurosis link 87 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.54"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="link[87].y" valueReference="417" description="Midpoint of aponeurosis link 87 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21903"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="link[87].z" valueReference="418" description="Midpoint of aponeurosis link 87 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.305"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="link[87].intact" valueReference="419" description="Whether aponeurosis link 87 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="link[88].x" valueReference="420" description="Midpoint of aponeurosis link 88 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.54"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="link[88].y" valueReference="421" description="Midpoint of aponeurosis link 88 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21753"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="link[88].z" valueReference="422" description="Midpoint of aponeurosis link 88 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.295"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="link[88].intact" valueReference="423" description="Whether aponeurosis link 88 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="link[89].x" valueReference="424" description="Midpoint of aponeurosis link 89 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.54"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="link[89].y" valueReference="425" description="Midpoint of aponeurosis link 89 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21603"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="link[89].z" valueReference="426" description="Midpoint of aponeurosis link 89 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.285"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="link[89].intact" valueReference="427" description="Whether aponeurosis link 89 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="link[90].x" valueReference="428" description="Midpoint of aponeurosis link 90 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.54"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="link[90].y" valueReference="429" description="Midpoint of aponeurosis link 90 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21453"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="link[90].z" valueReference="430" description="Midpoint of aponeurosis link 90 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.275"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="link[90].intact" valueReference="431" description="Whether aponeurosis link 90 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="link[91].x" valueReference="432" description="Midpoint of aponeurosis link 91 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.56"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="link[91].y" valueReference="433" description="Midpoint of aponeurosis link 91 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22963"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="link[91].z" valueReference="434" description="Midpoint of aponeurosis link 91 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.365"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="link[91].intact" valueReference="435" description="Whether aponeurosis link 91 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="link[92].x" valueReference="436" description="Midpoint of aponeurosis link 92 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.56"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="link[92].y" valueReference="437" description="Midpoint of aponeurosis link 92 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22813"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="link[92].z" valueReference="438" description="Midpoint of aponeurosis link 92 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.355"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="link[92].intact" valueReference="439" description="Whether aponeurosis link 92 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="link[93].x" valueReference="440" description="Midpoint of aponeurosis link 93 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.56"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="link[93].y" valueReference="441" description="Midpoint of aponeurosis link 93 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22663"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="link[93].z" valueReference="442" description="Midpoint of aponeurosis link 93 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.345"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="link[93].intact" valueReference="443" description="Whether aponeurosis link 93 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="link[94].x" valueReference="444" description="Midpoint of aponeurosis link 94 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.56"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="link[94].y" valueReference="445" description="Midpoint of aponeurosis link 94 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22513"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="link[94].z" valueReference="446" description="Midpoint of aponeurosis link 94 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.33499999999999996"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="link[94].intact" valueReference="447" description="Whether aponeurosis link 94 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="link[95].x" valueReference="448" description="Midpoint of aponeurosis link 95 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.56"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="link[95].y" valueReference="449" description="Midpoint of aponeurosis link 95 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22363"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="link[95].z" valueReference="450" description="Midpoint of aponeurosis link 95 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.325"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="link[95].intact" valueReference="451" description="Whether aponeurosis link 95 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="link[96].x" valueReference="452" description="Midpoint of aponeurosis link 96 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.56"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="link[96].y" valueReference="453" description="Midpoint of aponeurosis link 96 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22213"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="link[96].z" valueReference="454" description="Midpoint of aponeurosis link 96 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.315"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="link[96].intact" valueReference="455" description="Whether aponeurosis link 96 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="link[97].x" valueReference="456" description="Midpoint of aponeurosis link 97 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.56"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="link[97].y" valueReference="457" description="Midpoint of aponeurosis link 97 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22063"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="link[97].z" valueReference="458" description="Midpoint of aponeurosis link 97 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.305"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="link[97].intact" valueReference="459" description="Whether aponeurosis link 97 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="link[98].x" valueReference="460" description="Midpoint of aponeurosis link 98 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.56"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="link[98].y" valueReference="461" description="Midpoint of aponeurosis link 98 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21913"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="link[98].z" valueReference="462" description="Midpoint of aponeurosis link 98 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.295"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="link[98].intact" valueReference="463" description="Whether aponeurosis link 98 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="link[99].x" valueReference="464" description="Midpoint of aponeurosis link 99 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.56"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="link[99].y" valueReference="465" description="Midpoint of aponeurosis link 99 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21763"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="link[99].z" valueReference="466" description="Midpoint of aponeurosis link 99 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.285"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="link[99].intact" valueReference="467" description="Whether aponeurosis link 99 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="link[100].x" valueReference="468" description="Midpoint of aponeurosis link 100 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.56"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="link[100].y" valueReference="469" description="Midpoint of aponeurosis link 100 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21613"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="link[100].z" valueReference="470" description="Midpoint of aponeurosis link 100 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.275"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="link[100].intact" valueReference="471" description="Whether aponeurosis link 100 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="link[101].x" valueReference="472" description="Midpoint of aponeurosis link 101 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5800000000000001"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="link[101].y" valueReference="473" description="Midpoint of aponeurosis link 101 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23187000000000002"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="link[101].z" valueReference="474" description="Midpoint of aponeurosis link 101 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.365"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="link[101].intact" valueReference="475" description="Whether aponeurosis link 101 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="link[102].x" valueReference="476" description="Midpoint of aponeurosis link 102 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5800000000000001"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="link[102].y" valueReference="477" description="Midpoint of aponeurosis link 102 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23037000000000002"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="link[102].z" valueReference="478" description="Midpoint of aponeurosis link 102 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.355"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="link[102].intact" valueReference="479" description="Whether aponeurosis link 102 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="link[103].x" valueReference="480" description="Midpoint of aponeurosis link 103 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5800000000000001"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="link[103].y" valueReference="481" description="Midpoint of aponeurosis link 103 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22887000000000002"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="link[103].z" valueReference="482" description="Midpoint of aponeurosis link 103 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.345"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="link[103].intact" valueReference="483" description="Whether aponeurosis link 103 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="link[104].x" valueReference="484" description="Midpoint of aponeurosis link 104 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5800000000000001"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="link[104].y" valueReference="485" description="Midpoint of aponeurosis link 104 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22737000000000002"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="link[104].z" valueReference="486" description="Midpoint of aponeurosis link 104 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.33499999999999996"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="link[104].intact" valueReference="487" description="Whether aponeurosis link 104 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="link[105].x" valueReference="488" description="Midpoint of aponeurosis link 105 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5800000000000001"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="link[105].y" valueReference="489" description="Midpoint of aponeurosis link 105 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22587000000000002"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="link[105].z" valueReference="490" description="Midpoint of aponeurosis link 105 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.325"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="link[105].intact" valueReference="491" description="Whether aponeurosis link 105 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="link[106].x" valueReference="492" description="Midpoint of aponeurosis link 106 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5800000000000001"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="link[106].y" valueReference="493" description="Midpoint of aponeurosis link 106 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22437"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="link[106].z" valueReference="494" description="Midpoint of aponeurosis link 106 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.315"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="link[106].intact" valueReference="495" description="Whether aponeurosis link 106 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="link[107].x" valueReference="496" description="Midpoint of aponeurosis link 107 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5800000000000001"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="link[107].y" valueReference="497" description="Midpoint of aponeurosis link 107 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22287"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="link[107].z" valueReference="498" description="Midpoint of aponeurosis link 107 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.305"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="link[107].intact" valueReference="499" description="Whether aponeurosis link 107 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="link[108].x" valueReference="500" description="Midpoint of aponeurosis link 108 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5800000000000001"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="link[108].y" valueReference="501" description="Midpoint of aponeurosis link 108 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22137"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="link[108].z" valueReference="502" description="Midpoint of aponeurosis link 108 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.295"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="link[108].intact" valueReference="503" description="Whether aponeurosis link 108 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="link[109].x" valueReference="504" description="Midpoint of aponeurosis link 109 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5800000000000001"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="link[109].y" valueReference="505" description="Midpoint of aponeurosis link 109 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21987"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="link[109].z" valueReference="506" description="Midpoint of aponeurosis link 109 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.285"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="link[109].intact" valueReference="507" description="Whether aponeurosis link 109 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="link[110].x" valueReference="508" description="Midpoint of aponeurosis link 110 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.5800000000000001"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="link[110].y" valueReference="509" description="Midpoint of aponeurosis link 110 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.21837"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="link[110].z" valueReference="510" description="Midpoint of aponeurosis link 110 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.275"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="link[110].intact" valueReference="511" description="Whether aponeurosis link 110 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="link[111].x" valueReference="512" description="Midpoint of aponeurosis link 111 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="link[111].y" valueReference="513" description="Midpoint of aponeurosis link 111 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23475000000000001"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="link[111].z" valueReference="514" description="Midpoint of aponeurosis link 111 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.365"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="link[111].intact" valueReference="515" description="Whether aponeurosis link 111 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="link[112].x" valueReference="516" description="Midpoint of aponeurosis link 112 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="link[112].y" valueReference="517" description="Midpoint of aponeurosis link 112 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23325"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="link[112].z" valueReference="518" description="Midpoint of aponeurosis link 112 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.355"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="link[112].intact" valueReference="519" description="Whether aponeurosis link 112 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="link[113].x" valueReference="520" description="Midpoint of aponeurosis link 113 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="link[113].y" valueReference="521" description="Midpoint of aponeurosis link 113 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23175"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="link[113].z" valueReference="522" description="Midpoint of aponeurosis link 113 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.345"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="link[113].intact" valueReference="523" description="Whether aponeurosis link 113 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="link[114].x" valueReference="524" description="Midpoint of aponeurosis link 114 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="link[114].y" valueReference="525" description="Midpoint of aponeurosis link 114 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23025"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="link[114].z" valueReference="526" description="Midpoint of aponeurosis link 114 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.33499999999999996"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="link[114].intact" valueReference="527" description="Whether aponeurosis link 114 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="link[115].x" valueReference="528" description="Midpoint of aponeurosis link 115 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="link[115].y" valueReference="529" description="Midpoint of aponeurosis link 115 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22875"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="link[115].z" valueReference="530" description="Midpoint of aponeurosis link 115 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.325"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="link[115].intact" valueReference="531" description="Whether aponeurosis link 115 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="link[116].x" valueReference="532" description="Midpoint of aponeurosis link 116 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="link[116].y" valueReference="533" description="Midpoint of aponeurosis link 116 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22725"/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="link[116].z" valueReference="534" description="Midpoint of aponeurosis link 116 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.315"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="link[116].intact" valueReference="535" description="Whether aponeurosis link 116 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="link[117].x" valueReference="536" description="Midpoint of aponeurosis link 117 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="link[117].y" valueReference="537" description="Midpoint of aponeurosis link 117 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22575"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="link[117].z" valueReference="538" description="Midpoint of aponeurosis link 117 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.305"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="link[117].intact" valueReference="539" description="Whether aponeurosis link 117 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="link[118].x" valueReference="540" description="Midpoint of aponeurosis link 118 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="link[118].y" valueReference="541" description="Midpoint of aponeurosis link 118 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22425"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="link[118].z" valueReference="542" description="Midpoint of aponeurosis link 118 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.295"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="link[118].intact" valueReference="543" description="Whether aponeurosis link 118 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="link[119].x" valueReference="544" description="Midpoint of aponeurosis link 119 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="link[119].y" valueReference="545" description="Midpoint of aponeurosis link 119 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22275"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="link[119].z" valueReference="546" description="Midpoint of aponeurosis link 119 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.285"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="link[119].intact" valueReference="547" description="Whether aponeurosis link 119 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="link[120].x" valueReference="548" description="Midpoint of aponeurosis link 120 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="link[120].y" valueReference="549" description="Midpoint of aponeurosis link 120 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22125"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="link[120].z" valueReference="550" description="Midpoint of aponeurosis link 120 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.275"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="link[120].intact" valueReference="551" description="Whether aponeurosis link 120 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="link[121].x" valueReference="552" description="Midpoint of aponeurosis link 121 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.62"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="link[121].y" valueReference="553" description="Midpoint of aponeurosis link 121 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23827"/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="link[121].z" valueReference="554" description="Midpoint of aponeurosis link 121 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.365"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="link[121].intact" valueReference="555" description="Whether aponeurosis link 121 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="link[122].x" valueReference="556" description="Midpoint of aponeurosis link 122 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.62"/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="link[122].y" valueReference="557" description="Midpoint of aponeurosis link 122 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23677"/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="link[122].z" valueReference="558" description="Midpoint of aponeurosis link 122 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.355"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="link[122].intact" valueReference="559" description="Whether aponeurosis link 122 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="link[123].x" valueReference="560" description="Midpoint of aponeurosis link 123 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.62"/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="link[123].y" valueReference="561" description="Midpoint of aponeurosis link 123 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23527"/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="link[123].z" valueReference="562" description="Midpoint of aponeurosis link 123 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.345"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="link[123].intact" valueReference="563" description="Whether aponeurosis link 123 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="link[124].x" valueReference="564" description="Midpoint of aponeurosis link 124 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.62"/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="link[124].y" valueReference="565" description="Midpoint of aponeurosis link 124 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23377"/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="link[124].z" valueReference="566" description="Midpoint of aponeurosis link 124 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.33499999999999996"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="link[124].intact" valueReference="567" description="Whether aponeurosis link 124 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="link[125].x" valueReference="568" description="Midpoint of aponeurosis link 125 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.62"/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="link[125].y" valueReference="569" description="Midpoint of aponeurosis link 125 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23227"/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="link[125].z" valueReference="570" description="Midpoint of aponeurosis link 125 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.325"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="link[125].intact" valueReference="571" description="Whether aponeurosis link 125 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="link[126].x" valueReference="572" description="Midpoint of aponeurosis link 126 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.62"/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="link[126].y" valueReference="573" description="Midpoint of aponeurosis link 126 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.23077"/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="link[126].z" valueReference="574" description="Midpoint of aponeurosis link 126 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.315"/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="link[126].intact" valueReference="575" description="Whether aponeurosis link 126 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="link[127].x" valueReference="576" description="Midpoint of aponeurosis link 127 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.62"/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="link[127].y" valueReference="577" description="Midpoint of aponeurosis link 127 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22927"/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="link[127].z" valueReference="578" description="Midpoint of aponeurosis link 127 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.305"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="link[127].intact" valueReference="579" description="Whether aponeurosis link 127 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="link[128].x" valueReference="580" description="Midpoint of aponeurosis link 128 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.62"/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="link[128].y" valueReference="581" description="Midpoint of aponeurosis link 128 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22777"/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="link[128].z" valueReference="582" description="Midpoint of aponeurosis link 128 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.295"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="link[128].intact" valueReference="583" description="Whether aponeurosis link 128 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="link[129].x" valueReference="584" description="Midpoint of aponeurosis link 129 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.62"/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="link[129].y" valueReference="585" description="Midpoint of aponeurosis link 129 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22627"/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="link[129].z" valueReference="586" description="Midpoint of aponeurosis link 129 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.285"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="link[129].intact" valueReference="587" description="Whether aponeurosis link 129 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="link[130].x" valueReference="588" description="Midpoint of aponeurosis link 130 (world x)" causality="input" variability="continuous">
      <Real unit="m" start="0.62"/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="link[130].y" valueReference="589" description="Midpoint of aponeurosis link 130 (world y)" causality="input" variability="continuous">
      <Real unit="m" start="0.22477"/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="link[130].z" valueReference="590" description="Midpoint of aponeurosis link 130 (world z)" causality="input" variability="continuous">
      <Real unit="m" start="0.275"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="link[130].intact" valueReference="591" description="Whether aponeurosis link 130 is intact" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="cutter.tau[1]" valueReference="592" description="Cutting robot joint torque 1 (eq. 17)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="cutter.tau[2]" valueReference="593" description="Cutting robot joint torque 2 (eq. 17)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="cutter.tau[3]" valueReference="594" description="Cutting robot joint torque 3 (eq. 17)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="cutter.tau[4]" valueReference="595" description="Cutting robot joint torque 4 (eq. 17)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="cutter.tau[5]" valueReference="596" description="Cutting robot joint torque 5 (eq. 17)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="cutter.tau[6]" valueReference="597" description="Cutting robot joint torque 6 (eq. 17)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="cutter.tau[7]" valueReference="598" description="Cutting robot joint torque 7 (eq. 17)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="puller.tau[1]" valueReference="599" description="Pulling robot joint torque 1 (eq. 20)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="puller.tau[2]" valueReference="600" description="Pulling robot joint torque 2 (eq. 20)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="puller.tau[3]" valueReference="601" description="Pulling robot joint torque 3 (eq. 20)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="puller.tau[4]" valueReference="602" description="Pulling robot joint torque 4 (eq. 20)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 604 -->
    <ScalarVariable name="puller.tau[5]" valueReference="603" description="Pulling robot joint torque 5 (eq. 20)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 605 -->
    <ScalarVariable name="puller.tau[6]" valueReference="604" description="Pulling robot joint torque 6 (eq. 20)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 606 -->
    <ScalarVariable name="puller.tau[7]" valueReference="605" description="Pulling robot joint torque 7 (eq. 20)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 607 -->
    <ScalarVariable name="target.x" valueReference="606" description="Desired knife-tip position x" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 608 -->
    <ScalarVariable name="target.y" valueReference="607" description="Desired knife-tip position y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 609 -->
    <ScalarVariable name="target.z" valueReference="608" description="Desired knife-tip position z" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 610 -->
    <ScalarVariable name="guide.a0" valueReference="609" description="Coefficient a0 of the latest camera guide line y = a2 x^2 + a1 x + a0 (eq. 7; units m^(1-0))" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 611 -->
    <ScalarVariable name="guide.a1" valueReference="610" description="Coefficient a1 of the latest camera guide line y = a2 x^2 + a1 x + a0 (eq. 7; units m^(1-1))" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 612 -->
    <ScalarVariable name="guide.a2" valueReference="611" description="Coefficient a2 of the latest camera guide line y = a2 x^2 + a1 x + a0 (eq. 7; units m^(1-2))" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 613 -->
    <ScalarVariable name="guide.dy" valueReference="612" description="Filtered local update dy added to the desired y during the cut (eqs. 18-19; 0 in Experiment 1)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 614 -->
    <ScalarVariable name="passage" valueReference="613" description="Current passage, 1-based (0 before the first guide line, passages+1 when done)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 615 -->
    <ScalarVariable name="phase" valueReference="614" description="Phase: 0 hold/retract, 1 approach, 2 descend, 3 cut, 4 rise, 5 return, 6 done" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 616 -->
    <ScalarVariable name="plan_feasible" valueReference="615" description="False from the first passage whose plan failed a check (the cut out of the cutting robot&apos;s reach, intact links outside the cut&apos;s x range, the approach height not above the links, a depth that cuts no link) or whose cut went where the camera sees no guide line near the knife; the log says which" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
