<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable list in code by crates/fmi2; do not edit by hand. -->
<fmiModelDescription fmiVersion="2.0" modelName="wide" guid="{7a3af22f-aba6-5b1d-8d4b-ecfc2ff53c76}" description="300 inputs, 300 outputs, y = gain * u (benchmark FMU of crates/fmi2)" author="meat-cutting-cell developers" version="0.1.0" generationTool="fmi2 (Rust) 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="wide" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="gain" valueReference="0" description="Output gain" causality="parameter" variability="fixed">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="u[1]" valueReference="1" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="u[2]" valueReference="2" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="u[3]" valueReference="3" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="u[4]" valueReference="4" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="u[5]" valueReference="5" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="u[6]" valueReference="6" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="u[7]" valueReference="7" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="u[8]" valueReference="8" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="u[9]" valueReference="9" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="u[10]" valueReference="10" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="u[11]" valueReference="11" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="u[12]" valueReference="12" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="u[13]" valueReference="13" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="u[14]" valueReference="14" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="u[15]" valueReference="15" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="u[16]" valueReference="16" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="u[17]" valueReference="17" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="u[18]" valueReference="18" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="u[19]" valueReference="19" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="u[20]" valueReference="20" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="u[21]" valueReference="21" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="u[22]" valueReference="22" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="u[23]" valueReference="23" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="u[24]" valueReference="24" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="u[25]" valueReference="25" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="u[26]" valueReference="26" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="u[27]" valueReference="27" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="u[28]" valueReference="28" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="u[29]" valueReference="29" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="u[30]" valueReference="30" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="u[31]" valueReference="31" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="u[32]" valueReference="32" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="u[33]" valueReference="33" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="u[34]" valueReference="34" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="u[35]" valueReference="35" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="u[36]" valueReference="36" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="u[37]" valueReference="37" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="u[38]" valueReference="38" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="u[39]" valueReference="39" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="u[40]" valueReference="40" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="u[41]" valueReference="41" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="u[42]" valueReference="42" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="u[43]" valueReference="43" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="u[44]" valueReference="44" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="u[45]" valueReference="45" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="u[46]" valueReference="46" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="u[47]" valueReference="47" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="u[48]" valueReference="48" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="u[49]" valueReference="49" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="u[50]" valueReference="50" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="u[51]" valueReference="51" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="u[52]" valueReference="52" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="u[53]" valueReference="53" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="u[54]" valueReference="54" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="u[55]" valueReference="55" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="u[56]" valueReference="56" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="u[57]" valueReference="57" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="u[58]" valueReference="58" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="u[59]" valueReference="59" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="u[60]" valueReference="60" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="u[61]" valueReference="61" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="u[62]" valueReference="62" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="u[63]" valueReference="63" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="u[64]" valueReference="64" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="u[65]" valueReference="65" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="u[66]" valueReference="66" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="u[67]" valueReference="67" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="u[68]" valueReference="68" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="u[69]" valueReference="69" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="u[70]" valueReference="70" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="u[71]" valueReference="71" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="u[72]" valueReference="72" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="u[73]" valueReference="73" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="u[74]" valueReference="74" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="u[75]" valueReference="75" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="u[76]" valueReference="76" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="u[77]" valueReference="77" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="u[78]" valueReference="78" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="u[79]" valueReference="79" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="u[80]" valueReference="80" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="u[81]" valueReference="81" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="u[82]" valueReference="82" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="u[83]" valueReference="83" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="u[84]" valueReference="84" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="u[85]" valueReference="85" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="u[86]" valueReference="86" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="u[87]" valueReference="87" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="u[88]" valueReference="88" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="u[89]" valueReference="89" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="u[90]" valueReference="90" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="u[91]" valueReference="91" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="u[92]" valueReference="92" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="u[93]" valueReference="93" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="u[94]" valueReference="94" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="u[95]" valueReference="95" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="u[96]" valueReference="96" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="u[97]" valueReference="97" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="u[98]" valueReference="98" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="u[99]" valueReference="99" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="u[100]" valueReference="100" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="u[101]" valueReference="101" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="u[102]" valueReference="102" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="u[103]" valueReference="103" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="u[104]" valueReference="104" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="u[105]" valueReference="105" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="u[106]" valueReference="106" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="u[107]" valueReference="107" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="u[108]" valueReference="108" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="u[109]" valueReference="109" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="u[110]" valueReference="110" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="u[111]" valueReference="111" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="u[112]" valueReference="112" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="u[113]" valueReference="113" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="u[114]" valueReference="114" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="u[115]" valueReference="115" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="u[116]" valueReference="116" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="u[117]" valueReference="117" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="u[118]" valueReference="118" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="u[119]" valueReference="119" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="u[120]" valueReference="120" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="u[121]" valueReference="121" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="u[122]" valueReference="122" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="u[123]" valueReference="123" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="u[124]" valueReference="124" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="u[125]" valueReference="125" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="u[126]" valueReference="126" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="u[127]" valueReference="127" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="u[128]" valueReference="128" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="u[129]" valueReference="129" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="u[130]" valueReference="130" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="u[131]" valueReference="131" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="u[132]" valueReference="132" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="u[133]" valueReference="133" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="u[134]" valueReference="134" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="u[135]" valueReference="135" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="u[136]" valueReference="136" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="u[137]" valueReference="137" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="u[138]" valueReference="138" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="u[139]" valueReference="139" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="u[140]" valueReference="140" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="u[141]" valueReference="141" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="u[142]" valueReference="142" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="u[143]" valueReference="143" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="u[144]" valueReference="144" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="u[145]" valueReference="145" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="u[146]" valueReference="146" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="u[147]" valueReference="147" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="u[148]" valueReference="148" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="u[149]" valueReference="149" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="u[150]" valueReference="150" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="u[151]" valueReference="151" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="u[152]" valueReference="152" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="u[153]" valueReference="153" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="u[154]" valueReference="154" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="u[155]" valueReference="155" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="u[156]" valueReference="156" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="u[157]" valueReference="157" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="u[158]" valueReference="158" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="u[159]" valueReference="159" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="u[160]" valueReference="160" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="u[161]" valueReference="161" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="u[162]" valueReference="162" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="u[163]" valueReference="163" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="u[164]" valueReference="164" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="u[165]" valueReference="165" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="u[166]" valueReference="166" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="u[167]" valueReference="167" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="u[168]" valueReference="168" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="u[169]" valueReference="169" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="u[170]" valueReference="170" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="u[171]" valueReference="171" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="u[172]" valueReference="172" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="u[173]" valueReference="173" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="u[174]" valueReference="174" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="u[175]" valueReference="175" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="u[176]" valueReference="176" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="u[177]" valueReference="177" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="u[178]" valueReference="178" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="u[179]" valueReference="179" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="u[180]" valueReference="180" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="u[181]" valueReference="181" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="u[182]" valueReference="182" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="u[183]" valueReference="183" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="u[184]" valueReference="184" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="u[185]" valueReference="185" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="u[186]" valueReference="186" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="u[187]" valueReference="187" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="u[188]" valueReference="188" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="u[189]" valueReference="189" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="u[190]" valueReference="190" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="u[191]" valueReference="191" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="u[192]" valueReference="192" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="u[193]" valueReference="193" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="u[194]" valueReference="194" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="u[195]" valueReference="195" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="u[196]" valueReference="196" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="u[197]" valueReference="197" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="u[198]" valueReference="198" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="u[199]" valueReference="199" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="u[200]" valueReference="200" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="u[201]" valueReference="201" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="u[202]" valueReference="202" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="u[203]" valueReference="203" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="u[204]" valueReference="204" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="u[205]" valueReference="205" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="u[206]" valueReference="206" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="u[207]" valueReference="207" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="u[208]" valueReference="208" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="u[209]" valueReference="209" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="u[210]" valueReference="210" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="u[211]" valueReference="211" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="u[212]" valueReference="212" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="u[213]" valueReference="213" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="u[214]" valueReference="214" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="u[215]" valueReference="215" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="u[216]" valueReference="216" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="u[217]" valueReference="217" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="u[218]" valueReference="218" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="u[219]" valueReference="219" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="u[220]" valueReference="220" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="u[221]" valueReference="221" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="u[222]" valueReference="222" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="u[223]" valueReference="223" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="u[224]" valueReference="224" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="u[225]" valueReference="225" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="u[226]" valueReference="226" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="u[227]" valueReference="227" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="u[228]" valueReference="228" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="u[229]" valueReference="229" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="u[230]" valueReference="230" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="u[231]" valueReference="231" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="u[232]" valueReference="232" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="u[233]" valueReference="233" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="u[234]" valueReference="234" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="u[235]" valueReference="235" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="u[236]" valueReference="236" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="u[237]" valueReference="237" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="u[238]" valueReference="238" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="u[239]" valueReference="239" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="u[240]" valueReference="240" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="u[241]" valueReference="241" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="u[242]" valueReference="242" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="u[243]" valueReference="243" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="u[244]" valueReference="244" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="u[245]" valueReference="245" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="u[246]" valueReference="246" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="u[247]" valueReference="247" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="u[248]" valueReference="248" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="u[249]" valueReference="249" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="u[250]" valueReference="250" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="u[251]" valueReference="251" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="u[252]" valueReference="252" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="u[253]" valueReference="253" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="u[254]" valueReference="254" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="u[255]" valueReference="255" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="u[256]" valueReference="256" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="u[257]" valueReference="257" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="u[258]" valueReference="258" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="u[259]" valueReference="259" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="u[260]" valueReference="260" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="u[261]" valueReference="261" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="u[262]" valueReference="262" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="u[263]" valueReference="263" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="u[264]" valueReference="264" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="u[265]" valueReference="265" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="u[266]" valueReference="266" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="u[267]" valueReference="267" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="u[268]" valueReference="268" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="u[269]" valueReference="269" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="u[270]" valueReference="270" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="u[271]" valueReference="271" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="u[272]" valueReference="272" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="u[273]" valueReference="273" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="u[274]" valueReference="274" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="u[275]" valueReference="275" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="u[276]" valueReference="276" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="u[277]" valueReference="277" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="u[278]" valueReference="278" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="u[279]" valueReference="279" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="u[280]" valueReference="280" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="u[281]" valueReference="281" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="u[282]" valueReference="282" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="u[283]" valueReference="283" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="u[284]" valueReference="284" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="u[285]" valueReference="285" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="u[286]" valueReference="286" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="u[287]" valueReference="287" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="u[288]" valueReference="288" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="u[289]" valueReference="289" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="u[290]" valueReference="290" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="u[291]" valueReference="291" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="u[292]" valueReference="292" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="u[293]" valueReference="293" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="u[294]" valueReference="294" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="u[295]" valueReference="295" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="u[296]" valueReference="296" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="u[297]" valueReference="297" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="u[298]" valueReference="298" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="u[299]" valueReference="299" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="u[300]" valueReference="300" description="Input" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="y[1]" valueReference="301" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="y[2]" valueReference="302" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="y[3]" valueReference="303" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="y[4]" valueReference="304" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="y[5]" valueReference="305" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="y[6]" valueReference="306" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="y[7]" valueReference="307" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="y[8]" valueReference="308" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="y[9]" valueReference="309" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="y[10]" valueReference="310" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="y[11]" valueReference="311" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="y[12]" valueReference="312" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="y[13]" valueReference="313" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="y[14]" valueReference="314" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="y[15]" valueReference="315" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="y[16]" valueReference="316" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="y[17]" valueReference="317" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="y[18]" valueReference="318" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="y[19]" valueReference="319" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="y[20]" valueReference="320" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="y[21]" valueReference="321" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="y[22]" valueReference="322" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="y[23]" valueReference="323" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="y[24]" valueReference="324" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="y[25]" valueReference="325" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="y[26]" valueReference="326" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="y[27]" valueReference="327" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="y[28]" valueReference="328" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="y[29]" valueReference="329" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="y[30]" valueReference="330" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="y[31]" valueReference="331" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="y[32]" valueReference="332" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="y[33]" valueReference="333" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="y[34]" valueReference="334" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="y[35]" valueReference="335" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="y[36]" valueReference="336" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="y[37]" valueReference="337" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="y[38]" valueReference="338" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="y[39]" valueReference="339" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="y[40]" valueReference="340" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="y[41]" valueReference="341" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="y[42]" valueReference="342" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="y[43]" valueReference="343" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="y[44]" valueReference="344" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="y[45]" valueReference="345" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="y[46]" valueReference="346" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="y[47]" valueReference="347" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="y[48]" valueReference="348" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="y[49]" valueReference="349" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="y[50]" valueReference="350" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="y[51]" valueReference="351" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="y[52]" valueReference="352" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="y[53]" valueReference="353" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="y[54]" valueReference="354" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="y[55]" valueReference="355" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="y[56]" valueReference="356" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="y[57]" valueReference="357" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="y[58]" valueReference="358" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="y[59]" valueReference="359" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="y[60]" valueReference="360" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="y[61]" valueReference="361" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="y[62]" valueReference="362" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="y[63]" valueReference="363" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="y[64]" valueReference="364" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="y[65]" valueReference="365" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="y[66]" valueReference="366" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="y[67]" valueReference="367" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="y[68]" valueReference="368" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="y[69]" valueReference="369" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="y[70]" valueReference="370" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="y[71]" valueReference="371" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="y[72]" valueReference="372" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="y[73]" valueReference="373" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="y[74]" valueReference="374" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="y[75]" valueReference="375" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="y[76]" valueReference="376" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="y[77]" valueReference="377" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="y[78]" valueReference="378" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="y[79]" valueReference="379" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="y[80]" valueReference="380" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="y[81]" valueReference="381" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="y[82]" valueReference="382" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="y[83]" valueReference="383" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="y[84]" valueReference="384" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="y[85]" valueReference="385" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="y[86]" valueReference="386" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="y[87]" valueReference="387" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="y[88]" valueReference="388" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="y[89]" valueReference="389" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="y[90]" valueReference="390" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="y[91]" valueReference="391" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="y[92]" valueReference="392" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="y[93]" valueReference="393" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="y[94]" valueReference="394" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="y[95]" valueReference="395" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="y[96]" valueReference="396" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="y[97]" valueReference="397" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="y[98]" valueReference="398" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="y[99]" valueReference="399" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="y[100]" valueReference="400" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="y[101]" valueReference="401" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="y[102]" valueReference="402" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="y[103]" valueReference="403" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="y[104]" valueReference="404" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="y[105]" valueReference="405" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="y[106]" valueReference="406" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="y[107]" valueReference="407" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="y[108]" valueReference="408" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="y[109]" valueReference="409" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="y[110]" valueReference="410" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="y[111]" valueReference="411" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="y[112]" valueReference="412" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="y[113]" valueReference="413" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="y[114]" valueReference="414" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="y[115]" valueReference="415" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="y[116]" valueReference="416" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="y[117]" valueReference="417" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="y[118]" valueReference="418" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="y[119]" valueReference="419" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="y[120]" valueReference="420" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="y[121]" valueReference="421" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="y[122]" valueReference="422" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="y[123]" valueReference="423" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="y[124]" valueReference="424" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="y[125]" valueReference="425" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="y[126]" valueReference="426" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="y[127]" valueReference="427" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="y[128]" valueReference="428" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="y[129]" valueReference="429" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="y[130]" valueReference="430" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="y[131]" valueReference="431" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="y[132]" valueReference="432" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="y[133]" valueReference="433" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="y[134]" valueReference="434" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="y[135]" valueReference="435" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="y[136]" valueReference="436" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="y[137]" valueReference="437" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="y[138]" valueReference="438" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="y[139]" valueReference="439" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="y[140]" valueReference="440" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="y[141]" valueReference="441" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="y[142]" valueReference="442" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="y[143]" valueReference="443" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="y[144]" valueReference="444" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="y[145]" valueReference="445" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="y[146]" valueReference="446" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="y[147]" valueReference="447" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="y[148]" valueReference="448" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="y[149]" valueReference="449" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="y[150]" valueReference="450" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="y[151]" valueReference="451" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="y[152]" valueReference="452" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="y[153]" valueReference="453" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="y[154]" valueReference="454" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="y[155]" valueReference="455" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="y[156]" valueReference="456" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="y[157]" valueReference="457" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="y[158]" valueReference="458" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="y[159]" valueReference="459" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="y[160]" valueReference="460" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="y[161]" valueReference="461" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="y[162]" valueReference="462" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="y[163]" valueReference="463" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="y[164]" valueReference="464" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="y[165]" valueReference="465" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="y[166]" valueReference="466" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="y[167]" valueReference="467" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="y[168]" valueReference="468" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="y[169]" valueReference="469" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="y[170]" valueReference="470" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="y[171]" valueReference="471" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="y[172]" valueReference="472" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="y[173]" valueReference="473" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="y[174]" valueReference="474" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="y[175]" valueReference="475" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="y[176]" valueReference="476" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="y[177]" valueReference="477" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="y[178]" valueReference="478" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="y[179]" valueReference="479" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="y[180]" valueReference="480" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="y[181]" valueReference="481" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="y[182]" valueReference="482" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="y[183]" valueReference="483" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="y[184]" valueReference="484" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="y[185]" valueReference="485" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="y[186]" valueReference="486" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="y[187]" valueReference="487" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="y[188]" valueReference="488" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="y[189]" valueReference="489" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="y[190]" valueReference="490" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="y[191]" valueReference="491" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="y[192]" valueReference="492" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="y[193]" valueReference="493" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="y[194]" valueReference="494" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="y[195]" valueReference="495" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="y[196]" valueReference="496" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="y[197]" valueReference="497" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="y[198]" valueReference="498" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="y[199]" valueReference="499" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="y[200]" valueReference="500" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="y[201]" valueReference="501" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="y[202]" valueReference="502" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="y[203]" valueReference="503" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="y[204]" valueReference="504" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="y[205]" valueReference="505" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="y[206]" valueReference="506" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="y[207]" valueReference="507" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="y[208]" valueReference="508" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="y[209]" valueReference="509" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="y[210]" valueReference="510" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="y[211]" valueReference="511" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="y[212]" valueReference="512" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="y[213]" valueReference="513" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="y[214]" valueReference="514" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="y[215]" valueReference="515" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="y[216]" valueReference="516" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="y[217]" valueReference="517" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="y[218]" valueReference="518" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="y[219]" valueReference="519" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="y[220]" valueReference="520" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="y[221]" valueReference="521" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="y[222]" valueReference="522" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="y[223]" valueReference="523" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="y[224]" valueReference="524" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="y[225]" valueReference="525" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="y[226]" valueReference="526" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="y[227]" valueReference="527" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="y[228]" valueReference="528" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="y[229]" valueReference="529" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="y[230]" valueReference="530" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="y[231]" valueReference="531" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="y[232]" valueReference="532" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="y[233]" valueReference="533" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="y[234]" valueReference="534" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="y[235]" valueReference="535" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="y[236]" valueReference="536" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="y[237]" valueReference="537" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="y[238]" valueReference="538" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="y[239]" valueReference="539" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="y[240]" valueReference="540" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="y[241]" valueReference="541" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="y[242]" valueReference="542" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="y[243]" valueReference="543" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="y[244]" valueReference="544" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="y[245]" valueReference="545" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="y[246]" valueReference="546" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="y[247]" valueReference="547" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="y[248]" valueReference="548" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="y[249]" valueReference="549" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="y[250]" valueReference="550" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="y[251]" valueReference="551" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="y[252]" valueReference="552" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="y[253]" valueReference="553" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="y[254]" valueReference="554" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="y[255]" valueReference="555" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="y[256]" valueReference="556" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="y[257]" valueReference="557" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="y[258]" valueReference="558" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="y[259]" valueReference="559" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="y[260]" valueReference="560" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="y[261]" valueReference="561" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="y[262]" valueReference="562" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="y[263]" valueReference="563" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="y[264]" valueReference="564" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="y[265]" valueReference="565" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="y[266]" valueReference="566" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="y[267]" valueReference="567" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="y[268]" valueReference="568" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="y[269]" valueReference="569" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="y[270]" valueReference="570" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="y[271]" valueReference="571" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="y[272]" valueReference="572" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="y[273]" valueReference="573" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="y[274]" valueReference="574" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="y[275]" valueReference="575" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="y[276]" valueReference="576" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="y[277]" valueReference="577" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="y[278]" valueReference="578" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="y[279]" valueReference="579" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="y[280]" valueReference="580" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="y[281]" valueReference="581" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="y[282]" valueReference="582" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="y[283]" valueReference="583" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="y[284]" valueReference="584" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="y[285]" valueReference="585" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="y[286]" valueReference="586" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="y[287]" valueReference="587" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="y[288]" valueReference="588" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="y[289]" valueReference="589" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="y[290]" valueReference="590" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="y[291]" valueReference="591" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="y[292]" valueReference="592" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="y[293]" valueReference="593" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="y[294]" valueReference="594" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="y[295]" valueReference="595" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="y[296]" valueReference="596" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="y[297]" valueReference="597" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="y[298]" valueReference="598" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="y[299]" valueReference="599" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="y[300]" valueReference="600" description="gain * u[i] after the last step" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
