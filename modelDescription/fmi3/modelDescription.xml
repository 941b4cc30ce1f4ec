<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="TractorSemitrailer" instantiationToken="{65ec513e-46c4-7e3d-aef7-22c74e5b9c90}" description="Tractor-semitrailer, 9-DOF pitch-plane model: road roughness to the dynamic vertical kingpin force F" version="0.1.0" generationTool="kingpin-tools 0.1.0 (tools/src/fmi3_xml.rs)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="TractorSemitrailer" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time" unit="s"/>
    <Float64 name="zeta_1" valueReference="1" description="Road height under axle 1, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="zeta_2" valueReference="2" description="Road height under axle 2, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="zeta_3" valueReference="3" description="Road height under axle 3, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="zeta_4" valueReference="4" description="Road height under axle 4, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="zeta_5" valueReference="5" description="Road height under axle 5, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="zeta_6" valueReference="6" description="Road height under axle 6, from the static level, positive up (road_source 1; road_source 2 uses zeta_1 only)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="F" valueReference="100" description="Dynamic vertical force of the fifth wheel on the semitrailer, positive up, eq. (58)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="z_1" valueReference="101" description="Generalized coordinate q_1 = z_1, from static equilibrium" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z_2" valueReference="102" description="Generalized coordinate q_2 = z_2, from static equilibrium" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z_T" valueReference="103" description="Generalized coordinate q_3 = z_T, from static equilibrium" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z_11" valueReference="104" description="Generalized coordinate q_4 = z_11, from static equilibrium" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z_12" valueReference="105" description="Generalized coordinate q_5 = z_12, from static equilibrium" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z_13" valueReference="106" description="Generalized coordinate q_6 = z_13, from static equilibrium" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z_14" valueReference="107" description="Generalized coordinate q_7 = z_14, from static equilibrium" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z_15" valueReference="108" description="Generalized coordinate q_8 = z_15, from static equilibrium" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z_16" valueReference="109" description="Generalized coordinate q_9 = z_16, from static equilibrium" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="der(z_1)" valueReference="110" description="Velocity of z_1" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="der(z_2)" valueReference="111" description="Velocity of z_2" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="der(z_T)" valueReference="112" description="Velocity of z_T" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="der(z_11)" valueReference="113" description="Velocity of z_11" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="der(z_12)" valueReference="114" description="Velocity of z_12" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="der(z_13)" valueReference="115" description="Velocity of z_13" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="der(z_14)" valueReference="116" description="Velocity of z_14" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="der(z_15)" valueReference="117" description="Velocity of z_15" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="der(z_16)" valueReference="118" description="Velocity of z_16" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="z_S" valueReference="119" description="Vertical displacement of the tractor centre of mass S, eq. (3)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="alpha_S" valueReference="120" description="Tractor pitch angle, eq. (4)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="alpha_T" valueReference="121" description="Semitrailer pitch angle, eq. (5)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="z_B" valueReference="122" description="Vertical displacement of the fifth wheel / kingpin B" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z_3" valueReference="123" description="Body point above axle 3, eq. (6)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z_4" valueReference="124" description="Body point above axle 4, eq. (7)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z_5" valueReference="125" description="Body point above axle 5, eq. (8)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z_6" valueReference="126" description="Body point above axle 6, eq. (9)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="u_1" valueReference="127" description="Suspension deflection u_1 = z_11 - z_1, eq. (14)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="u_2" valueReference="128" description="Suspension deflection u_2 = z_12 - z_2, eq. (15)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="u_3" valueReference="129" description="Suspension deflection u_3 = z_13 - z_3, eq. (16)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="u_4" valueReference="130" description="Suspension deflection u_4 = z_14 - z_4, eq. (17)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="u_5" valueReference="131" description="Suspension deflection u_5 = z_15 - z_5, eq. (18)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="u_6" valueReference="132" description="Suspension deflection u_6 = z_16 - z_6, eq. (19)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="u_11" valueReference="133" description="Tire deflection u_11 = zeta_1 - z_11, eq. (20)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="u_12" valueReference="134" description="Tire deflection u_12 = zeta_2 - z_12, eq. (21)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="u_13" valueReference="135" description="Tire deflection u_13 = zeta_3 - z_13, eq. (22)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="u_14" valueReference="136" description="Tire deflection u_14 = zeta_4 - z_14, eq. (23)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="u_15" valueReference="137" description="Tire deflection u_15 = zeta_5 - z_15, eq. (24)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="u_16" valueReference="138" description="Tire deflection u_16 = zeta_6 - z_16, eq. (25)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="road_1" valueReference="139" description="Road height applied under axle 1" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="road_2" valueReference="140" description="Road height applied under axle 2" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="road_3" valueReference="141" description="Road height applied under axle 3" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="road_4" valueReference="142" description="Road height applied under axle 4" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="road_5" valueReference="143" description="Road height applied under axle 5" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="road_6" valueReference="144" description="Road height applied under axle 6" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="F_total" valueReference="200" description="Total vertical force of the fifth wheel on the semitrailer, F_stat + F, positive up" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="f_1" valueReference="301" description="Undamped natural frequency number 1 (ascending), eqs. (71)-(73)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f_2" valueReference="302" description="Undamped natural frequency number 2 (ascending), eqs. (71)-(73)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f_3" valueReference="303" description="Undamped natural frequency number 3 (ascending), eqs. (71)-(73)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f_4" valueReference="304" description="Undamped natural frequency number 4 (ascending), eqs. (71)-(73)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f_5" valueReference="305" description="Undamped natural frequency number 5 (ascending), eqs. (71)-(73)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f_6" valueReference="306" description="Undamped natural frequency number 6 (ascending), eqs. (71)-(73)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f_7" valueReference="307" description="Undamped natural frequency number 7 (ascending), eqs. (71)-(73)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f_8" valueReference="308" description="Undamped natural frequency number 8 (ascending), eqs. (71)-(73)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="f_9" valueReference="309" description="Undamped natural frequency number 9 (ascending), eqs. (71)-(73)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="F_stat" valueReference="310" description="Static load of the fifth wheel on the semitrailer, positive up" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N"/>
    <Float64 name="sigma_F" valueReference="311" description="Standard deviation of F from the spectral analysis for the current v and road, eq. (68)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N"/>
    <Float64 name="F_max" valueReference="312" description="F_stat + 3 sigma_F, eq. (70)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N"/>
    <Float64 name="F_min" valueReference="313" description="F_stat - 3 sigma_F, eq. (70)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N"/>
    <Float64 name="DEL_dirlik" valueReference="314" description="Damage-equivalent load range (Dirlik 1985) of F for the current v and road: (sum n dF^k / N_ref)^(1/k) with k = k_SN over the cycles of T_DEL (docs/fatigue.md)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N"/>
    <Float64 name="m_S" valueReference="1000" description="Tractor body mass" causality="parameter" variability="fixed" initial="exact" unit="kg" start="5470" min="2.2250738585072014e-308"/>
    <Float64 name="m_T" valueReference="1001" description="Semitrailer body mass" causality="parameter" variability="fixed" initial="exact" unit="kg" start="25035" min="2.2250738585072014e-308"/>
    <Float64 name="I_S" valueReference="1002" description="Tractor body pitch moment of inertia about S" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="10500" min="2.2250738585072014e-308"/>
    <Float64 name="I_T" valueReference="1003" description="Semitrailer body pitch moment of inertia about T" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="244800" min="2.2250738585072014e-308"/>
    <Float64 name="m_11" valueReference="1004" description="Unsprung mass of tractor axle 1" causality="parameter" variability="fixed" initial="exact" unit="kg" start="430" min="2.2250738585072014e-308"/>
    <Float64 name="m_12" valueReference="1005" description="Unsprung mass of tractor axle 2" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1100" min="2.2250738585072014e-308"/>
    <Float64 name="m_13" valueReference="1006" description="Unsprung mass of tractor axle 3" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1100" min="2.2250738585072014e-308"/>
    <Float64 name="m_14" valueReference="1007" description="Unsprung mass of semitrailer axle 4" causality="parameter" variability="fixed" initial="exact" unit="kg" start="600" min="2.2250738585072014e-308"/>
    <Float64 name="m_15" valueReference="1008" description="Unsprung mass of semitrailer axle 5" causality="parameter" variability="fixed" initial="exact" unit="kg" start="600" min="2.2250738585072014e-308"/>
    <Float64 name="m_16" valueReference="1009" description="Unsprung mass of semitrailer axle 6" causality="parameter" variability="fixed" initial="exact" unit="kg" start="600" min="2.2250738585072014e-308"/>
    <Float64 name="k_1" valueReference="1010" description="Suspension stiffness, axle 1" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="411800" min="2.2250738585072014e-308"/>
    <Float64 name="k_2" valueReference="1011" description="Suspension stiffness, axle 2" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="715550" min="2.2250738585072014e-308"/>
    <Float64 name="k_3" valueReference="1012" description="Suspension stiffness, axle 3" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="715550" min="2.2250738585072014e-308"/>
    <Float64 name="k_4" valueReference="1013" description="Suspension stiffness, axle 4" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="385140" min="2.2250738585072014e-308"/>
    <Float64 name="k_5" valueReference="1014" description="Suspension stiffness, axle 5" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="385140" min="2.2250738585072014e-308"/>
    <Float64 name="k_6" valueReference="1015" description="Suspension stiffness, axle 6" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="385140" min="2.2250738585072014e-308"/>
    <Float64 name="k_11" valueReference="1016" description="Tire radial stiffness, axle 1" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="2140000" min="2.2250738585072014e-308"/>
    <Float64 name="k_12" valueReference="1017" description="Tire radial stiffness, axle 2" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="4542000" min="2.2250738585072014e-308"/>
    <Float64 name="k_13" valueReference="1018" description="Tire radial stiffness, axle 3" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="4542000" min="2.2250738585072014e-308"/>
    <Float64 name="k_14" valueReference="1019" description="Tire radial stiffness, axle 4" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="2500000" min="2.2250738585072014e-308"/>
    <Float64 name="k_15" valueReference="1020" description="Tire radial stiffness, axle 5" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="2500000" min="2.2250738585072014e-308"/>
    <Float64 name="k_16" valueReference="1021" description="Tire radial stiffness, axle 6" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="2500000" min="2.2250738585072014e-308"/>
    <Float64 name="c_1" valueReference="1022" description="Suspension damping, axle 1" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="23225" min="0"/>
    <Float64 name="c_2" valueReference="1023" description="Suspension damping, axle 2" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="52560" min="0"/>
    <Float64 name="c_3" valueReference="1024" description="Suspension damping, axle 3" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="52560" min="0"/>
    <Float64 name="c_4" valueReference="1025" description="Suspension damping, axle 4" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="43440" min="0"/>
    <Float64 name="c_5" valueReference="1026" description="Suspension damping, axle 5" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="43440" min="0"/>
    <Float64 name="c_6" valueReference="1027" description="Suspension damping, axle 6" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="43440" min="0"/>
    <Float64 name="c_11" valueReference="1028" description="Tire radial damping, axle 1" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="1000" min="0"/>
    <Float64 name="c_12" valueReference="1029" description="Tire radial damping, axle 2" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="1800" min="0"/>
    <Float64 name="c_13" valueReference="1030" description="Tire radial damping, axle 3" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="1800" min="0"/>
    <Float64 name="c_14" valueReference="1031" description="Tire radial damping, axle 4" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="1200" min="0"/>
    <Float64 name="c_15" valueReference="1032" description="Tire radial damping, axle 5" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="1200" min="0"/>
    <Float64 name="c_16" valueReference="1033" description="Tire radial damping, axle 6" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="1200" min="0"/>
    <Float64 name="L_1S" valueReference="1034" description="Horizontal distance from point 1 (axle 1) to S" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.502"/>
    <Float64 name="L_S2" valueReference="1035" description="Horizontal distance from S to point 2 (axle 2)" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.798"/>
    <Float64 name="L_23" valueReference="1036" description="Horizontal distance from point 2 to point 3" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.35"/>
    <Float64 name="L_SB" valueReference="1037" description="Horizontal distance from S to the kingpin B" causality="parameter" variability="fixed" initial="exact" unit="m" start="2.473"/>
    <Float64 name="L_B4" valueReference="1038" description="Horizontal distance from B to point 4 (axle 4)" causality="parameter" variability="fixed" initial="exact" unit="m" start="4.89"/>
    <Float64 name="L_4T" valueReference="1039" description="Horizontal distance from point 4 to T (negative: T is ahead of axle 4)" causality="parameter" variability="fixed" initial="exact" unit="m" start="-1.047"/>
    <Float64 name="L_T5" valueReference="1040" description="Horizontal distance from T to point 5 (axle 5)" causality="parameter" variability="fixed" initial="exact" unit="m" start="2.357"/>
    <Float64 name="L_56" valueReference="1041" description="Horizontal distance from point 5 to point 6" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.31"/>
    <Float64 name="v" valueReference="1042" description="Forward speed" causality="parameter" variability="fixed" initial="exact" unit="m/s" displayUnit="km/h" start="20" min="2.2250738585072014e-308"/>
    <Float64 name="l_op" valueReference="1043" description="Half-length of the tire footprint, eq. (64)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.125" min="2.2250738585072014e-308"/>
    <Float64 name="g" valueReference="1044" description="Gravitational acceleration (static load F_stat only)" causality="parameter" variability="fixed" initial="exact" unit="m/s2" start="9.81" min="2.2250738585072014e-308"/>
    <Float64 name="S_d0" valueReference="1045" description="Road PSD S_d(Omega_0), eq. (63); default ISO 8608 class C; 0 = take it from road_class (4^(k-1)e-6 m3/rad)" causality="parameter" variability="fixed" initial="exact" unit="m3/rad" start="0" min="0"/>
    <Float64 name="Omega_0" valueReference="1046" description="Reference angular spatial frequency" causality="parameter" variability="fixed" initial="exact" unit="rad/m" start="1" min="2.2250738585072014e-308"/>
    <Float64 name="w" valueReference="1047" description="Road waviness exponent" causality="parameter" variability="fixed" initial="exact" unit="1" start="2"/>
    <Float64 name="L_min" valueReference="1048" description="Shortest road wavelength" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.1" min="2.2250738585072014e-308"/>
    <Float64 name="L_max" valueReference="1049" description="Longest road wavelength" causality="parameter" variability="fixed" initial="exact" unit="m" start="100" min="2.2250738585072014e-308"/>
    <Float64 name="f_max" valueReference="1100" description="Upper frequency of the spectral band for sigma_F and the road generator" causality="parameter" variability="fixed" initial="exact" unit="Hz" start="20" min="2.2250738585072014e-308"/>
    <Float64 name="df" valueReference="1101" description="Line spacing of the periodic road realization (road_source 3 with mode 2 or road_generator 2); it repeats after 1/df, refined to 1/(stopTime - startTime) when that is longer" causality="parameter" variability="fixed" initial="exact" unit="Hz" start="0.01951219512195122" min="2.2250738585072014e-308"/>
    <Float64 name="k_SN" valueReference="1102" description="S-N exponent k of N dF^k = C (ranges) for DEL_dirlik" causality="parameter" variability="fixed" initial="exact" unit="1" start="5" min="2.2250738585072014e-308"/>
    <Float64 name="N_ref" valueReference="1103" description="Reference cycle count of DEL_dirlik (the DEL does that damage in N_ref cycles)" causality="parameter" variability="fixed" initial="exact" unit="1" start="1000000" min="2.2250738585072014e-308"/>
    <Float64 name="T_DEL" valueReference="1104" description="Duration whose cycles DEL_dirlik counts" causality="parameter" variability="fixed" initial="exact" unit="s" start="3600" min="2.2250738585072014e-308"/>
    <Int32 name="road_source" valueReference="2000" description="1 = six inputs zeta_1..zeta_6; 2 = zeta_1 only, delayed to axles 2-6 by eqs. (26)-(30); 3 = internal seeded ISO 8608 generator" causality="parameter" variability="fixed" initial="exact" start="1" min="1" max="3"/>
    <Int32 name="road_class" valueReference="2001" description="ISO 8608 road class 1..8 = A..H (used when S_d0 = 0)" causality="parameter" variability="fixed" initial="exact" start="3" min="1" max="8"/>
    <Int32 name="seed" valueReference="2002" description="Seed of the road generator (road_source 3, mode 2): 0..2147483647, as the CLI&apos;s --seed" causality="parameter" variability="fixed" initial="exact" start="1" min="0" max="2147483647"/>
    <Int32 name="mode" valueReference="2003" description="1 = time-domain integration; 2 = spectral IDFT playback" causality="parameter" variability="fixed" initial="exact" start="1" min="1" max="2"/>
    <Int32 name="road_generator" valueReference="2004" description="Generated road of mode 1 (road_source 3): 1 = streaming overlap-add of independent seeded blocks, never repeats; 2 = the periodic line spectrum of mode 2 (period 1/df)" causality="parameter" variability="fixed" initial="exact" start="1" min="1" max="2"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="100" dependencies="1 2 3 4 5 6"/>
    <Output valueReference="101" dependencies=""/>
    <Output valueReference="102" dependencies=""/>
    <Output valueReference="103" dependencies=""/>
    <Output valueReference="104" dependencies=""/>
    <Output valueReference="105" dependencies=""/>
    <Output valueReference="106" dependencies=""/>
    <Output valueReference="107" dependencies=""/>
    <Output valueReference="108" dependencies=""/>
    <Output valueReference="109" dependencies=""/>
    <Output valueReference="110" dependencies=""/>
    <Output valueReference="111" dependencies=""/>
    <Output valueReference="112" dependencies=""/>
    <Output valueReference="113" dependencies="1"/>
    <Output valueReference="114" dependencies="1 2"/>
    <Output valueReference="115" dependencies="1 3"/>
    <Output valueReference="116" dependencies="1 4"/>
    <Output valueReference="117" dependencies="1 5"/>
    <Output valueReference="118" dependencies="1 6"/>
    <Output valueReference="119" dependencies=""/>
    <Output valueReference="120" dependencies=""/>
    <Output valueReference="121" dependencies=""/>
    <Output valueReference="122" dependencies=""/>
    <Output valueReference="123" dependencies=""/>
    <Output valueReference="124" dependencies=""/>
    <Output valueReference="125" dependencies=""/>
    <Output valueReference="126" dependencies=""/>
    <Output valueReference="127" dependencies=""/>
    <Output valueReference="128" dependencies=""/>
    <Output valueReference="129" dependencies=""/>
    <Output valueReference="130" dependencies=""/>
    <Output valueReference="131" dependencies=""/>
    <Output valueReference="132" dependencies=""/>
    <Output valueReference="133" dependencies="1"/>
    <Output valueReference="134" dependencies="1 2"/>
    <Output valueReference="135" dependencies="1 3"/>
    <Output valueReference="136" dependencies="1 4"/>
    <Output valueReference="137" dependencies="1 5"/>
    <Output valueReference="138" dependencies="1 6"/>
    <Output valueReference="139" dependencies="1"/>
    <Output valueReference="140" dependencies="1 2"/>
    <Output valueReference="141" dependencies="1 3"/>
    <Output valueReference="142" dependencies="1 4"/>
    <Output valueReference="143" dependencies="1 5"/>
    <Output valueReference="144" dependencies="1 6"/>
    <Output valueReference="200" dependencies="1 2 3 4 5 6"/>
    <InitialUnknown valueReference="100" dependencies="1 2 3 4 5 6 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="101" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="102" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="103" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="104" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="105" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="106" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="107" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="108" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="109" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="110" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="111" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="112" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="113" dependencies="1 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="114" dependencies="1 2 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="115" dependencies="1 3 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="116" dependencies="1 4 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="117" dependencies="1 5 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="118" dependencies="1 6 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="119" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="120" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="121" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="122" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="123" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="124" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="125" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="126" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="127" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="128" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="129" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="130" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="131" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="132" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="133" dependencies="1 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="134" dependencies="1 2 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="135" dependencies="1 3 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="136" dependencies="1 4 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="137" dependencies="1 5 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="138" dependencies="1 6 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="139" dependencies="1 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="140" dependencies="1 2 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="141" dependencies="1 3 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="142" dependencies="1 4 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="143" dependencies="1 5 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="144" dependencies="1 6 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="200" dependencies="1 2 3 4 5 6 1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 1101 1102 1103 1104 2000 2001 2002 2003 2004"/>
    <InitialUnknown valueReference="301" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1034 1035 1036 1037 1038 1039 1040 1041"/>
    <InitialUnknown valueReference="302" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1034 1035 1036 1037 1038 1039 1040 1041"/>
    <InitialUnknown valueReference="303" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1034 1035 1036 1037 1038 1039 1040 1041"/>
    <InitialUnknown valueReference="304" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1034 1035 1036 1037 1038 1039 1040 1041"/>
    <InitialUnknown valueReference="305" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1034 1035 1036 1037 1038 1039 1040 1041"/>
    <InitialUnknown valueReference="306" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1034 1035 1036 1037 1038 1039 1040 1041"/>
    <InitialUnknown valueReference="307" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1034 1035 1036 1037 1038 1039 1040 1041"/>
    <InitialUnknown valueReference="308" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1034 1035 1036 1037 1038 1039 1040 1041"/>
    <InitialUnknown valueReference="309" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1034 1035 1036 1037 1038 1039 1040 1041"/>
    <InitialUnknown valueReference="310" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1034 1035 1036 1037 1038 1039 1040 1041 1044"/>
    <InitialUnknown valueReference="311" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1045 1046 1047 1048 1049 1100 2001"/>
    <InitialUnknown valueReference="312" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 2001"/>
    <InitialUnknown valueReference="313" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1044 1045 1046 1047 1048 1049 1100 2001"/>
    <InitialUnknown valueReference="314" dependencies="1000 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041 1042 1043 1045 1046 1047 1048 1049 1100 1102 1103 1104 2001"/>
  </ModelStructure>
</fmiModelDescription>
