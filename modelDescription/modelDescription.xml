<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TractorSemitrailer" guid="{4a3de767-1e96-f08e-5ad3-d9bed699fc5d}" description="Tractor-semitrailer, 9-DOF pitch-plane model: road roughness to the dynamic vertical kingpin force F" version="0.1.0" generationTool="kingpin 0.1.0 (fmu-gen, tools/src/fmi2_xml.rs)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TractorSemitrailer" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m3/rad">
      <BaseUnit m="3" rad="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/m">
      <BaseUnit m="-1" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: bad arguments, bad parameter values, illegal call sequences"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logCalls" description="Every FMI function call with its arguments (debug)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1, vr 1 -->
    <ScalarVariable name="zeta_1" valueReference="1" description="Road height under axle 1, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 2, vr 2 -->
    <ScalarVariable name="zeta_2" valueReference="2" description="Road height under axle 2, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 3, vr 3 -->
    <ScalarVariable name="zeta_3" valueReference="3" description="Road height under axle 3, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 4, vr 4 -->
    <ScalarVariable name="zeta_4" valueReference="4" description="Road height under axle 4, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 5, vr 5 -->
    <ScalarVariable name="zeta_5" valueReference="5" description="Road height under axle 5, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 6, vr 6 -->
    <ScalarVariable name="zeta_6" valueReference="6" description="Road height under axle 6, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 7, vr 100 -->
    <ScalarVariable name="F" valueReference="100" description="Dynamic vertical force of the fifth wheel on the semitrailer, positive up, eq. (58)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 8, vr 101 -->
    <ScalarVariable name="z_1" valueReference="101" description="Generalized coordinate q_1 = z_1, from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 9, vr 102 -->
    <ScalarVariable name="z_2" valueReference="102" description="Generalized coordinate q_2 = z_2, from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 10, vr 103 -->
    <ScalarVariable name="z_T" valueReference="103" description="Generalized coordinate q_3 = z_T, from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 11, vr 104 -->
    <ScalarVariable name="z_11" valueReference="104" description="Generalized coordinate q_4 = z_11, from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 12, vr 105 -->
    <ScalarVariable name="z_12" valueReference="105" description="Generalized coordinate q_5 = z_12, from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 13, vr 106 -->
    <ScalarVariable name="z_13" valueReference="106" description="Generalized coordinate q_6 = z_13, from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 14, vr 107 -->
    <ScalarVariable name="z_14" valueReference="107" description="Generalized coordinate q_7 = z_14, from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 15, vr 108 -->
    <ScalarVariable name="z_15" valueReference="108" description="Generalized coordinate q_8 = z_15, from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 16, vr 109 -->
    <ScalarVariable name="z_16" valueReference="109" description="Generalized coordinate q_9 = z_16, from static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 17, vr 110 -->
    <ScalarVariable name="der(z_1)" valueReference="110" description="Velocity of z_1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 18, vr 111 -->
    <ScalarVariable name="der(z_2)" valueReference="111" description="Velocity of z_2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 19, vr 112 -->
    <ScalarVariable name="der(z_T)" valueReference="112" description="Velocity of z_T" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 20, vr 113 -->
    <ScalarVariable name="der(z_11)" valueReference="113" description="Velocity of z_11" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 21, vr 114 -->
    <ScalarVariable name="der(z_12)" valueReference="114" description="Velocity of z_12" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 22, vr 115 -->
    <ScalarVariable name="der(z_13)" valueReference="115" description="Velocity of z_13" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 23, vr 116 -->
    <ScalarVariable name="der(z_14)" valueReference="116" description="Velocity of z_14" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 24, vr 117 -->
    <ScalarVariable name="der(z_15)" valueReference="117" description="Velocity of z_15" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 25, vr 118 -->
    <ScalarVariable name="der(z_16)" valueReference="118" description="Velocity of z_16" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 26, vr 119 -->
    <ScalarVariable name="z_S" valueReference="119" description="Vertical displacement of the tractor centre of mass S, eq. (3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 27, vr 120 -->
    <ScalarVariable name="alpha_S" valueReference="120" description="Tractor pitch angle, eq. (4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 28, vr 121 -->
    <ScalarVariable name="alpha_T" valueReference="121" description="Semitrailer pitch angle, eq. (5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 29, vr 122 -->
    <ScalarVariable name="z_B" valueReference="122" description="Vertical displacement of the fifth wheel / kingpin B" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 30, vr 123 -->
    <ScalarVariable name="z_3" valueReference="123" description="Body point above axle 3, eq. (6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 31, vr 124 -->
    <ScalarVariable name="z_4" valueReference="124" description="Body point above axle 4, eq. (7)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 32, vr 125 -->
    <ScalarVariable name="z_5" valueReference="125" description="Body point above axle 5, eq. (8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 33, vr 126 -->
    <ScalarVariable name="z_6" valueReference="126" description="Body point above axle 6, eq. (9)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 34, vr 127 -->
    <ScalarVariable name="u_1" valueReference="127" description="Suspension deflection u_1 = z_11 - z_1, eq. (14)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 35, vr 128 -->
    <ScalarVariable name="u_2" valueReference="128" description="Suspension deflection u_2 = z_12 - z_2, eq. (15)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 36, vr 129 -->
    <ScalarVariable name="u_3" valueReference="129" description="Suspension deflection u_3 = z_13 - z_3, eq. (16)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 37, vr 130 -->
    <ScalarVariable name="u_4" valueReference="130" description="Suspension deflection u_4 = z_14 - z_4, eq. (17)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 38, vr 131 -->
    <ScalarVariable name="u_5" valueReference="131" description="Suspension deflection u_5 = z_15 - z_5, eq. (18)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 39, vr 132 -->
    <ScalarVariable name="u_6" valueReference="132" description="Suspension deflection u_6 = z_16 - z_6, eq. (19)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 40, vr 133 -->
    <ScalarVariable name="u_11" valueReference="133" description="Tire deflection u_11 = zeta_1 - z_11, eq. (20)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 41, vr 134 -->
    <ScalarVariable name="u_12" valueReference="134" description="Tire deflection u_12 = zeta_2 - z_12, eq. (21)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 42, vr 135 -->
    <ScalarVariable name="u_13" valueReference="135" description="Tire deflection u_13 = zeta_3 - z_13, eq. (22)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 43, vr 136 -->
    <ScalarVariable name="u_14" valueReference="136" description="Tire deflection u_14 = zeta_4 - z_14, eq. (23)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 44, vr 137 -->
    <ScalarVariable name="u_15" valueReference="137" description="Tire deflection u_15 = zeta_5 - z_15, eq. (24)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 45, vr 138 -->
    <ScalarVariable name="u_16" valueReference="138" description="Tire deflection u_16 = zeta_6 - z_16, eq. (25)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 46, vr 139 -->
    <ScalarVariable name="road_1" valueReference="139" description="Road height applied under axle 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 47, vr 140 -->
    <ScalarVariable name="road_2" valueReference="140" description="Road height applied under axle 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 48, vr 141 -->
    <ScalarVariable name="road_3" valueReference="141" description="Road height applied under axle 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 49, vr 142 -->
    <ScalarVariable name="road_4" valueReference="142" description="Road height applied under axle 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 50, vr 143 -->
    <ScalarVariable name="road_5" valueReference="143" description="Road height applied under axle 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 51, vr 144 -->
    <ScalarVariable name="road_6" valueReference="144" description="Road height applied under axle 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 52, vr 200 -->
    <ScalarVariable name="F_total" valueReference="200" description="Total vertical force of the fifth wheel on the semitrailer, F_stat + F, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 53, vr 201 -->
    <ScalarVariable name="N_1" valueReference="201" description="Total tire contact force of axle 1 (static load N0 + dynamic part), &gt;= 0 with tire_liftoff; the linear tire may give &lt; 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 54, vr 202 -->
    <ScalarVariable name="N_2" valueReference="202" description="Total tire contact force of axle 2 (static load N0 + dynamic part), &gt;= 0 with tire_liftoff; the linear tire may give &lt; 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 55, vr 203 -->
    <ScalarVariable name="N_3" valueReference="203" description="Total tire contact force of axle 3 (static load N0 + dynamic part), &gt;= 0 with tire_liftoff; the linear tire may give &lt; 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 56, vr 204 -->
    <ScalarVariable name="N_4" valueReference="204" description="Total tire contact force of axle 4 (static load N0 + dynamic part), &gt;= 0 with tire_liftoff; the linear tire may give &lt; 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 57, vr 205 -->
    <ScalarVariable name="N_5" valueReference="205" description="Total tire contact force of axle 5 (static load N0 + dynamic part), &gt;= 0 with tire_liftoff; the linear tire may give &lt; 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 58, vr 206 -->
    <ScalarVariable name="N_6" valueReference="206" description="Total tire contact force of axle 6 (static load N0 + dynamic part), &gt;= 0 with tire_liftoff; the linear tire may give &lt; 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 59, vr 207 -->
    <ScalarVariable name="B_1" valueReference="207" description="Bump-stop force of suspension 1 (compression &gt; 0; 0 between the gaps gap_r_1 and gap_c_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 60, vr 208 -->
    <ScalarVariable name="B_2" valueReference="208" description="Bump-stop force of suspension 2 (compression &gt; 0; 0 between the gaps gap_r_2 and gap_c_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 61, vr 209 -->
    <ScalarVariable name="B_3" valueReference="209" description="Bump-stop force of suspension 3 (compression &gt; 0; 0 between the gaps gap_r_3 and gap_c_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 62, vr 210 -->
    <ScalarVariable name="B_4" valueReference="210" description="Bump-stop force of suspension 4 (compression &gt; 0; 0 between the gaps gap_r_4 and gap_c_4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 63, vr 211 -->
    <ScalarVariable name="B_5" valueReference="211" description="Bump-stop force of suspension 5 (compression &gt; 0; 0 between the gaps gap_r_5 and gap_c_5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 64, vr 212 -->
    <ScalarVariable name="B_6" valueReference="212" description="Bump-stop force of suspension 6 (compression &gt; 0; 0 between the gaps gap_r_6 and gap_c_6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 65, vr 213 -->
    <ScalarVariable name="contact_1" valueReference="213" description="Tire 1 is on the ground (N_1 &gt; 0); always true without tire_liftoff (the linear tire cannot lift off)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 66, vr 214 -->
    <ScalarVariable name="contact_2" valueReference="214" description="Tire 2 is on the ground (N_2 &gt; 0); always true without tire_liftoff (the linear tire cannot lift off)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 67, vr 215 -->
    <ScalarVariable name="contact_3" valueReference="215" description="Tire 3 is on the ground (N_3 &gt; 0); always true without tire_liftoff (the linear tire cannot lift off)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 68, vr 216 -->
    <ScalarVariable name="contact_4" valueReference="216" description="Tire 4 is on the ground (N_4 &gt; 0); always true without tire_liftoff (the linear tire cannot lift off)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 69, vr 217 -->
    <ScalarVariable name="contact_5" valueReference="217" description="Tire 5 is on the ground (N_5 &gt; 0); always true without tire_liftoff (the linear tire cannot lift off)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 70, vr 218 -->
    <ScalarVariable name="contact_6" valueReference="218" description="Tire 6 is on the ground (N_6 &gt; 0); always true without tire_liftoff (the linear tire cannot lift off)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 71, vr 219 -->
    <ScalarVariable name="lifted_any" valueReference="219" description="Some tire is off the ground: not every contact_i is true (with tire_liftoff: some N_i &lt;= 0); always false without tire_liftoff and in mode 2 (the linear tire cannot lift off)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 72, vr 301 -->
    <ScalarVariable name="f_1" valueReference="301" description="Undamped natural frequency number 1 (ascending), eqs. (71)-(73)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 73, vr 302 -->
    <ScalarVariable name="f_2" valueReference="302" description="Undamped natural frequency number 2 (ascending), eqs. (71)-(73)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 74, vr 303 -->
    <ScalarVariable name="f_3" valueReference="303" description="Undamped natural frequency number 3 (ascending), eqs. (71)-(73)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 75, vr 304 -->
    <ScalarVariable name="f_4" valueReference="304" description="Undamped natural frequency number 4 (ascending), eqs. (71)-(73)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 76, vr 305 -->
    <ScalarVariable name="f_5" valueReference="305" description="Undamped natural frequency number 5 (ascending), eqs. (71)-(73)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 77, vr 306 -->
    <ScalarVariable name="f_6" valueReference="306" description="Undamped natural frequency number 6 (ascending), eqs. (71)-(73)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 78, vr 307 -->
    <ScalarVariable name="f_7" valueReference="307" description="Undamped natural frequency number 7 (ascending), eqs. (71)-(73)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 79, vr 308 -->
    <ScalarVariable name="f_8" valueReference="308" description="Undamped natural frequency number 8 (ascending), eqs. (71)-(73)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 80, vr 309 -->
    <ScalarVariable name="f_9" valueReference="309" description="Undamped natural frequency number 9 (ascending), eqs. (71)-(73)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 81, vr 310 -->
    <ScalarVariable name="F_stat" valueReference="310" description="Static load of the fifth wheel on the semitrailer, positive up" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 82, vr 311 -->
    <ScalarVariable name="sigma_F" valueReference="311" description="Standard deviation of F from the spectral analysis for the current v and road, eq. (68)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 83, vr 312 -->
    <ScalarVariable name="F_max" valueReference="312" description="F_stat + 3 sigma_F, eq. (70)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 84, vr 313 -->
    <ScalarVariable name="F_min" valueReference="313" description="F_stat - 3 sigma_F, eq. (70)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 85, vr 314 -->
    <ScalarVariable name="DEL_dirlik" valueReference="314" description="Damage-equivalent load range (Dirlik 1985) of F for the current v and road: (sum n dF^k / N_ref)^(1/k) with k = k_SN over the cycles of T_DEL (docs/fatigue.md)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 86, vr 1000 -->
    <ScalarVariable name="m_S" valueReference="1000" description="Tractor body mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="5470" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 87, vr 1001 -->
    <ScalarVariable name="m_T" valueReference="1001" description="Semitrailer body mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="25035" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 88, vr 1002 -->
    <ScalarVariable name="I_S" valueReference="1002" description="Tractor body pitch moment of inertia about S" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="10500" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 89, vr 1003 -->
    <ScalarVariable name="I_T" valueReference="1003" description="Semitrailer body pitch moment of inertia about T" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="244800" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 90, vr 1004 -->
    <ScalarVariable name="m_11" valueReference="1004" description="Unsprung mass of tractor axle 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="430" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 91, vr 1005 -->
    <ScalarVariable name="m_12" valueReference="1005" description="Unsprung mass of tractor axle 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1100" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 92, vr 1006 -->
    <ScalarVariable name="m_13" valueReference="1006" description="Unsprung mass of tractor axle 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1100" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 93, vr 1007 -->
    <ScalarVariable name="m_14" valueReference="1007" description="Unsprung mass of semitrailer axle 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="600" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 94, vr 1008 -->
    <ScalarVariable name="m_15" valueReference="1008" description="Unsprung mass of semitrailer axle 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="600" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 95, vr 1009 -->
    <ScalarVariable name="m_16" valueReference="1009" description="Unsprung mass of semitrailer axle 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="600" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 96, vr 1010 -->
    <ScalarVariable name="k_1" valueReference="1010" description="Suspension stiffness, axle 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="411800" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 97, vr 1011 -->
    <ScalarVariable name="k_2" valueReference="1011" description="Suspension stiffness, axle 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="715550" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 98, vr 1012 -->
    <ScalarVariable name="k_3" valueReference="1012" description="Suspension stiffness, axle 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="715550" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 99, vr 1013 -->
    <ScalarVariable name="k_4" valueReference="1013" description="Suspension stiffness, axle 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="385140" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 100, vr 1014 -->
    <ScalarVariable name="k_5" valueReference="1014" description="Suspension stiffness, axle 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="385140" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 101, vr 1015 -->
    <ScalarVariable name="k_6" valueReference="1015" description="Suspension stiffness, axle 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="385140" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 102, vr 1016 -->
    <ScalarVariable name="k_11" valueReference="1016" description="Tire radial stiffness, axle 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="2140000" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 103, vr 1017 -->
    <ScalarVariable name="k_12" valueReference="1017" description="Tire radial stiffness, axle 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="4542000" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 104, vr 1018 -->
    <ScalarVariable name="k_13" valueReference="1018" description="Tire radial stiffness, axle 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="4542000" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 105, vr 1019 -->
    <ScalarVariable name="k_14" valueReference="1019" description="Tire radial stiffness, axle 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="2500000" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 106, vr 1020 -->
    <ScalarVariable name="k_15" valueReference="1020" description="Tire radial stiffness, axle 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="2500000" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 107, vr 1021 -->
    <ScalarVariable name="k_16" valueReference="1021" description="Tire radial stiffness, axle 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="2500000" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 108, vr 1022 -->
    <ScalarVariable name="c_1" valueReference="1022" description="Suspension damping, axle 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="23225" min="0"/>
    </ScalarVariable>
    <!-- index 109, vr 1023 -->
    <ScalarVariable name="c_2" valueReference="1023" description="Suspension damping, axle 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="52560" min="0"/>
    </ScalarVariable>
    <!-- index 110, vr 1024 -->
    <ScalarVariable name="c_3" valueReference="1024" description="Suspension damping, axle 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="52560" min="0"/>
    </ScalarVariable>
    <!-- index 111, vr 1025 -->
    <ScalarVariable name="c_4" valueReference="1025" description="Suspension damping, axle 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="43440" min="0"/>
    </ScalarVariable>
    <!-- index 112, vr 1026 -->
    <ScalarVariable name="c_5" valueReference="1026" description="Suspension damping, axle 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="43440" min="0"/>
    </ScalarVariable>
    <!-- index 113, vr 1027 -->
    <ScalarVariable name="c_6" valueReference="1027" description="Suspension damping, axle 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="43440" min="0"/>
    </ScalarVariable>
    <!-- index 114, vr 1028 -->
    <ScalarVariable name="c_11" valueReference="1028" description="Tire radial damping, axle 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1000" min="0"/>
    </ScalarVariable>
    <!-- index 115, vr 1029 -->
    <ScalarVariable name="c_12" valueReference="1029" description="Tire radial damping, axle 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1800" min="0"/>
    </ScalarVariable>
    <!-- index 116, vr 1030 -->
    <ScalarVariable name="c_13" valueReference="1030" description="Tire radial damping, axle 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1800" min="0"/>
    </ScalarVariable>
    <!-- index 117, vr 1031 -->
    <ScalarVariable name="c_14" valueReference="1031" description="Tire radial damping, axle 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1200" min="0"/>
    </ScalarVariable>
    <!-- index 118, vr 1032 -->
    <ScalarVariable name="c_15" valueReference="1032" description="Tire radial damping, axle 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1200" min="0"/>
    </ScalarVariable>
    <!-- index 119, vr 1033 -->
    <ScalarVariable name="c_16" valueReference="1033" description="Tire radial damping, axle 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1200" min="0"/>
    </ScalarVariable>
    <!-- index 120, vr 1034 -->
    <ScalarVariable name="L_1S" valueReference="1034" description="Horizontal distance from point 1 (axle 1) to S" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.502"/>
    </ScalarVariable>
    <!-- index 121, vr 1035 -->
    <ScalarVariable name="L_S2" valueReference="1035" description="Horizontal distance from S to point 2 (axle 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.798"/>
    </ScalarVariable>
    <!-- index 122, vr 1036 -->
    <ScalarVariable name="L_23" valueReference="1036" description="Horizontal distance from point 2 to point 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.35"/>
    </ScalarVariable>
    <!-- index 123, vr 1037 -->
    <ScalarVariable name="L_SB" valueReference="1037" description="Horizontal distance from S to the kingpin B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.473"/>
    </ScalarVariable>
    <!-- index 124, vr 1038 -->
    <ScalarVariable name="L_B4" valueReference="1038" description="Horizontal distance from B to point 4 (axle 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="4.89"/>
    </ScalarVariable>
    <!-- index 125, vr 1039 -->
    <ScalarVariable name="L_4T" valueReference="1039" description="Horizontal distance from point 4 to T (negative: T is ahead of axle 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1.047"/>
    </ScalarVariable>
    <!-- index 126, vr 1040 -->
    <ScalarVariable name="L_T5" valueReference="1040" description="Horizontal distance from T to point 5 (axle 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.357"/>
    </ScalarVariable>
    <!-- index 127, vr 1041 -->
    <ScalarVariable name="L_56" valueReference="1041" description="Horizontal distance from point 5 to point 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.31"/>
    </ScalarVariable>
    <!-- index 128, vr 1042 -->
    <ScalarVariable name="v" valueReference="1042" description="Forward speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="20" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 129, vr 1043 -->
    <ScalarVariable name="l_op" valueReference="1043" description="Half-length of the tire footprint, eq. (64)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 130, vr 1044 -->
    <ScalarVariable name="g" valueReference="1044" description="Gravitational acceleration (static load F_stat only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 131, vr 1045 -->
    <ScalarVariable name="S_d0" valueReference="1045" description="Road PSD S_d(Omega_0), eq. (63); default ISO 8608 class C; 0 = take it from road_class (4^(k-1)e-6 m3/rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/rad" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 132, vr 1046 -->
    <ScalarVariable name="Omega_0" valueReference="1046" description="Reference angular spatial frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m" start="1" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 133, vr 1047 -->
    <ScalarVariable name="w" valueReference="1047" description="Road waviness exponent" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2"/>
    </ScalarVariable>
    <!-- index 134, vr 1048 -->
    <ScalarVariable name="L_min" valueReference="1048" description="Shortest road wavelength" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 135, vr 1049 -->
    <ScalarVariable name="L_max" valueReference="1049" description="Longest road wavelength" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="100" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 136, vr 1100 -->
    <ScalarVariable name="f_max" valueReference="1100" description="Upper frequency of the spectral band for sigma_F and the road generator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="20" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 137, vr 1101 -->
    <ScalarVariable name="df" valueReference="1101" description="Line spacing of the periodic road realization (road_source 3 with mode 2 or road_generator 2); it repeats after 1/df, refined to 1/(stopTime - startTime) when that is longer" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="0.01951219512195122" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 138, vr 1102 -->
    <ScalarVariable name="k_SN" valueReference="1102" description="S-N exponent k of N dF^k = C (ranges) for DEL_dirlik" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="5" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 139, vr 1103 -->
    <ScalarVariable name="N_ref" valueReference="1103" description="Reference cycle count of DEL_dirlik (the DEL does that damage in N_ref cycles)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1000000" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 140, vr 1104 -->
    <ScalarVariable name="T_DEL" valueReference="1104" description="Duration whose cycles DEL_dirlik counts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="3600" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 141, vr 1105 -->
    <ScalarVariable name="gap_c_1" valueReference="1105" description="Compression gap to the bump stop from the static position (INF, the default: none), suspension 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="INF" min="0"/>
    </ScalarVariable>
    <!-- index 142, vr 1106 -->
    <ScalarVariable name="gap_c_2" valueReference="1106" description="Compression gap to the bump stop from the static position (INF, the default: none), suspension 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="INF" min="0"/>
    </ScalarVariable>
    <!-- index 143, vr 1107 -->
    <ScalarVariable name="gap_c_3" valueReference="1107" description="Compression gap to the bump stop from the static position (INF, the default: none), suspension 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="INF" min="0"/>
    </ScalarVariable>
    <!-- index 144, vr 1108 -->
    <ScalarVariable name="gap_c_4" valueReference="1108" description="Compression gap to the bump stop from the static position (INF, the default: none), suspension 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="INF" min="0"/>
    </ScalarVariable>
    <!-- index 145, vr 1109 -->
    <ScalarVariable name="gap_c_5" valueReference="1109" description="Compression gap to the bump stop from the static position (INF, the default: none), suspension 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="INF" min="0"/>
    </ScalarVariable>
    <!-- index 146, vr 1110 -->
    <ScalarVariable name="gap_c_6" valueReference="1110" description="Compression gap to the bump stop from the static position (INF, the default: none), suspension 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="INF" min="0"/>
    </ScalarVariable>
    <!-- index 147, vr 1111 -->
    <ScalarVariable name="gap_r_1" valueReference="1111" description="Rebound gap to the rebound stop from the static position (INF, the default: none), suspension 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="INF" min="0"/>
    </ScalarVariable>
    <!-- index 148, vr 1112 -->
    <ScalarVariable name="gap_r_2" valueReference="1112" description="Rebound gap to the rebound stop from the static position (INF, the default: none), suspension 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="INF" min="0"/>
    </ScalarVariable>
    <!-- index 149, vr 1113 -->
    <ScalarVariable name="gap_r_3" valueReference="1113" description="Rebound gap to the rebound stop from the static position (INF, the default: none), suspension 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="INF" min="0"/>
    </ScalarVariable>
    <!-- index 150, vr 1114 -->
    <ScalarVariable name="gap_r_4" valueReference="1114" description="Rebound gap to the rebound stop from the static position (INF, the default: none), suspension 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="INF" min="0"/>
    </ScalarVariable>
    <!-- index 151, vr 1115 -->
    <ScalarVariable name="gap_r_5" valueReference="1115" description="Rebound gap to the rebound stop from the static position (INF, the default: none), suspension 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="INF" min="0"/>
    </ScalarVariable>
    <!-- index 152, vr 1116 -->
    <ScalarVariable name="gap_r_6" valueReference="1116" description="Rebound gap to the rebound stop from the static position (INF, the default: none), suspension 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="INF" min="0"/>
    </ScalarVariable>
    <!-- index 153, vr 1117 -->
    <ScalarVariable name="k_bs_1" valueReference="1117" description="Bump-stop stiffness, suspension 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="5000000" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 154, vr 1118 -->
    <ScalarVariable name="k_bs_2" valueReference="1118" description="Bump-stop stiffness, suspension 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="5000000" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 155, vr 1119 -->
    <ScalarVariable name="k_bs_3" valueReference="1119" description="Bump-stop stiffness, suspension 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="5000000" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 156, vr 1120 -->
    <ScalarVariable name="k_bs_4" valueReference="1120" description="Bump-stop stiffness, suspension 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="5000000" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 157, vr 1121 -->
    <ScalarVariable name="k_bs_5" valueReference="1121" description="Bump-stop stiffness, suspension 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="5000000" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 158, vr 1122 -->
    <ScalarVariable name="k_bs_6" valueReference="1122" description="Bump-stop stiffness, suspension 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="5000000" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 159, vr 1123 -->
    <ScalarVariable name="c_reb_1" valueReference="1123" description="Rebound damping (du_1/dt &lt; 0) of suspension 1; not set, it is c_1 (and follows a change of c_1); set, it is kept" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="23225" min="0"/>
    </ScalarVariable>
    <!-- index 160, vr 1124 -->
    <ScalarVariable name="c_reb_2" valueReference="1124" description="Rebound damping (du_2/dt &lt; 0) of suspension 2; not set, it is c_2 (and follows a change of c_2); set, it is kept" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="52560" min="0"/>
    </ScalarVariable>
    <!-- index 161, vr 1125 -->
    <ScalarVariable name="c_reb_3" valueReference="1125" description="Rebound damping (du_3/dt &lt; 0) of suspension 3; not set, it is c_3 (and follows a change of c_3); set, it is kept" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="52560" min="0"/>
    </ScalarVariable>
    <!-- index 162, vr 1126 -->
    <ScalarVariable name="c_reb_4" valueReference="1126" description="Rebound damping (du_4/dt &lt; 0) of suspension 4; not set, it is c_4 (and follows a change of c_4); set, it is kept" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="43440" min="0"/>
    </ScalarVariable>
    <!-- index 163, vr 1127 -->
    <ScalarVariable name="c_reb_5" valueReference="1127" description="Rebound damping (du_5/dt &lt; 0) of suspension 5; not set, it is c_5 (and follows a change of c_5); set, it is kept" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="43440" min="0"/>
    </ScalarVariable>
    <!-- index 164, vr 1128 -->
    <ScalarVariable name="c_reb_6" valueReference="1128" description="Rebound damping (du_6/dt &lt; 0) of suspension 6; not set, it is c_6 (and follows a change of c_6); set, it is kept" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="43440" min="0"/>
    </ScalarVariable>
    <!-- index 165, vr 1129 -->
    <ScalarVariable name="F_fr_1" valueReference="1129" description="Dry friction force amplitude of the suspension, suspension 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 166, vr 1130 -->
    <ScalarVariable name="F_fr_2" valueReference="1130" description="Dry friction force amplitude of the suspension, suspension 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 167, vr 1131 -->
    <ScalarVariable name="F_fr_3" valueReference="1131" description="Dry friction force amplitude of the suspension, suspension 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 168, vr 1132 -->
    <ScalarVariable name="F_fr_4" valueReference="1132" description="Dry friction force amplitude of the suspension, suspension 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 169, vr 1133 -->
    <ScalarVariable name="F_fr_5" valueReference="1133" description="Dry friction force amplitude of the suspension, suspension 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 170, vr 1134 -->
    <ScalarVariable name="F_fr_6" valueReference="1134" description="Dry friction force amplitude of the suspension, suspension 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 171, vr 1135 -->
    <ScalarVariable name="v_fr" valueReference="1135" description="Dry-friction regularization velocity: R_i = F_fr_i tanh(du_i/dt / v_fr)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.01" min="2.2250738585072014e-308"/>
    </ScalarVariable>
    <!-- index 172, vr 2000 -->
    <ScalarVariable name="road_source" valueReference="2000" description="1 = six inputs zeta_1..zeta_6; 2 = zeta_1 only, delayed to axles 2-6 by eqs. (26)-(30); 3 = internal seeded ISO 8608 generator" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="3"/>
    </ScalarVariable>
    <!-- index 173, vr 2001 -->
    <ScalarVariable name="road_class" valueReference="2001" description="ISO 8608 road class 1..8 = A..H (used when S_d0 = 0)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3" min="1" max="8"/>
    </ScalarVariable>
    <!-- index 174, vr 2002 -->
    <ScalarVariable name="seed" valueReference="2002" description="Seed of the road generator (road_source 3, mode 2): 0..2147483647, as the CLI&apos;s --seed" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- index 175, vr 2003 -->
    <ScalarVariable name="mode" valueReference="2003" description="1 = time-domain integration; 2 = spectral IDFT playback" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 176, vr 2004 -->
    <ScalarVariable name="road_generator" valueReference="2004" description="Generated road of mode 1 (road_source 3): 1 = streaming overlap-add of independent seeded blocks, never repeats; 2 = the periodic line spectrum of mode 2 (period 1/df)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 177, vr 2005 -->
    <ScalarVariable name="nonlinear_step_budget" valueReference="2005" description="Work units one communication step (DoStep) of the nonlinear model (mode 1, some nonlinear option on) may take: evaluations of the characteristics + Jacobian factorizations + 256 per step-matrix exponential; a step that would take more returns an error naming this parameter instead of overrunning (docs/nonlinear.md, Work budget); 0 = no budget" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="2147483647"/>
    </ScalarVariable>
    <!-- index 178, vr 3000 -->
    <ScalarVariable name="tire_liftoff" valueReference="3000" description="Tires may lift off: N_i = max(0, N0_i + k_1i u_1i + c_1i du_1i/dt) while in contact (docs/nonlinear.md); false = linear tires" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies="1 2 3 4 5 6"/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies="1"/>
      <Unknown index="21" dependencies="1 2"/>
      <Unknown index="22" dependencies="1 3"/>
      <Unknown index="23" dependencies="1 4"/>
      <Unknown index="24" dependencies="1 5"/>
      <Unknown index="25" dependencies="1 6"/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies="1"/>
      <Unknown index="41" dependencies="1 2"/>
      <Unknown index="42" dependencies="1 3"/>
      <Unknown index="43" dependencies="1 4"/>
      <Unknown index="44" dependencies="1 5"/>
      <Unknown index="45" dependencies="1 6"/>
      <Unknown index="46" dependencies="1"/>
      <Unknown index="47" dependencies="1 2"/>
      <Unknown index="48" dependencies="1 3"/>
      <Unknown index="49" dependencies="1 4"/>
      <Unknown index="50" dependencies="1 5"/>
      <Unknown index="51" dependencies="1 6"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6"/>
      <Unknown index="53" dependencies="1"/>
      <Unknown index="54" dependencies="1 2"/>
      <Unknown index="55" dependencies="1 3"/>
      <Unknown index="56" dependencies="1 4"/>
      <Unknown index="57" dependencies="1 5"/>
      <Unknown index="58" dependencies="1 6"/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies="1"/>
      <Unknown index="66" dependencies="1 2"/>
      <Unknown index="67" dependencies="1 3"/>
      <Unknown index="68" dependencies="1 4"/>
      <Unknown index="69" dependencies="1 5"/>
      <Unknown index="70" dependencies="1 6"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7" dependencies="1 2 3 4 5 6 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="8" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="9" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="10" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="11" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="12" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="13" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="14" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="15" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="16" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="17" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="18" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="19" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="20" dependencies="1 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="21" dependencies="1 2 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="22" dependencies="1 3 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="23" dependencies="1 4 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="24" dependencies="1 5 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="25" dependencies="1 6 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="26" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="27" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="28" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="29" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="30" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="31" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="32" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="33" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="34" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="35" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="36" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="37" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="38" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="39" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="40" dependencies="1 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="41" dependencies="1 2 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="42" dependencies="1 3 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="43" dependencies="1 4 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="44" dependencies="1 5 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="45" dependencies="1 6 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="46" dependencies="1 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="47" dependencies="1 2 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="48" dependencies="1 3 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="49" dependencies="1 4 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="50" dependencies="1 5 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="51" dependencies="1 6 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="53" dependencies="1 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="54" dependencies="1 2 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="55" dependencies="1 3 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="56" dependencies="1 4 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="57" dependencies="1 5 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="58" dependencies="1 6 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="59" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="60" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="61" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="62" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="63" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="64" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="65" dependencies="1 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="66" dependencies="1 2 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="67" dependencies="1 3 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="68" dependencies="1 4 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="69" dependencies="1 5 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="70" dependencies="1 6 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178"/>
      <Unknown index="72" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 120 121 122 123 124 125 126 127"/>
      <Unknown index="73" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 120 121 122 123 124 125 126 127"/>
      <Unknown index="74" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 120 121 122 123 124 125 126 127"/>
      <Unknown index="75" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 120 121 122 123 124 125 126 127"/>
      <Unknown index="76" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 120 121 122 123 124 125 126 127"/>
      <Unknown index="77" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 120 121 122 123 124 125 126 127"/>
      <Unknown index="78" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 120 121 122 123 124 125 126 127"/>
      <Unknown index="79" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 120 121 122 123 124 125 126 127"/>
      <Unknown index="80" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 120 121 122 123 124 125 126 127"/>
      <Unknown index="81" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 120 121 122 123 124 125 126 127 130"/>
      <Unknown index="82" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 131 132 133 134 135 136 173"/>
      <Unknown index="83" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 173"/>
      <Unknown index="84" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 173"/>
      <Unknown index="85" dependencies="86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 131 132 133 134 135 136 138 139 140 173"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
