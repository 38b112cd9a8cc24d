<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="NpsAuvInverse" instantiationToken="{9f6c7b52-7947-af24-12a4-5ad8daace918}" description="Inverse simulation of the NPS AUV II by high-gain feedback: the actuator histories that fly a required manoeuvre, with actuator limits in the loop. Exported for case paper-5.1a: u -&gt; n, psi -&gt; delta_r, theta -&gt; delta_s" author="the invsim authors" version="0.1.0" copyright="Copyright (c) 2026 the invsim authors" license="MIT (documentation/LICENSE.txt)" generationTool="invsim 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="NpsAuvInverse" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad/m">
      <BaseUnit m="-1" rad="1"/>
    </Unit>
    <Unit name="rad/m/s">
      <BaseUnit m="-1" s="-1" rad="1"/>
    </Unit>
    <Unit name="rad.s/m">
      <BaseUnit m="-1" s="1" rad="1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
      <DisplayUnit name="rpm/s" factor="9.549296585513721"/>
    </Unit>
    <Unit name="N/s">
      <BaseUnit kg="1" m="1" s="-3"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m/rad">
      <BaseUnit m="1" rad="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Angle.deg" quantity="Angle" unit="rad" displayUnit="deg"/>
    <Float64Type name="AngularVelocity.rpm" quantity="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    <Float64Type name="Force" quantity="Force" unit="N"/>
    <Float64Type name="Velocity" quantity="Velocity" unit="m/s"/>
    <Float64Type name="AngularVelocity.deg/s" quantity="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="Length" quantity="Length" unit="m"/>
    <Float64Type name="Torque" quantity="Torque" unit="N.m"/>
    <Float64Type name="Power" quantity="Power" unit="W"/>
    <Float64Type name="Energy" quantity="Energy" unit="J"/>
    <Float64Type name="rad/m" unit="rad/m"/>
    <Float64Type name="rad/m/s" unit="rad/m/s"/>
    <Float64Type name="rad.s/m" unit="rad.s/m"/>
    <Float64Type name="Dimensionless" quantity="Dimensionless" unit="1"/>
    <Float64Type name="Frequency" quantity="Frequency" unit="1/s"/>
    <Float64Type name="Time" quantity="Time" unit="s"/>
    <Float64Type name="AngularAcceleration.rpm/s" quantity="AngularAcceleration" unit="rad/s2" displayUnit="rpm/s"/>
    <Float64Type name="ForceRate" quantity="ForceRate" unit="N/s"/>
    <Float64Type name="Density" quantity="Density" unit="kg/m3"/>
    <Float64Type name="Mass" quantity="Mass" unit="kg"/>
    <Float64Type name="MomentOfInertia" quantity="MomentOfInertia" unit="kg.m2"/>
    <Float64Type name="m/rad" unit="m/rad"/>
    <EnumerationType name="Propulsion">
      <Item name="bilinear" value="1" description="Murray-Smith bilinear thrust (default)"/>
      <Item name="original" value="2" description="Healey &amp; Lienard / MSS propulsion"/>
    </EnumerationType>
    <EnumerationType name="MassMatrix">
      <Item name="exact" value="1" description="exact inverse of M_RB + M_A (default)"/>
      <Item name="mss" value="2" description="MSS classic hard-coded 4-digit inverse"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Discarded steps (a numerical fault: the cause and the last good time)"/>
    <Category name="logStatusError" description="Errors"/>
    <Category name="logAll" description="Everything, including each call"/>
    <Category name="logSaturation" description="An actuator reaching or leaving a limit"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" tolerance="1e-6" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="delta_r" valueReference="0" description="Inverse solution: the delta_r the manoeuvre needs (after the actuator limits)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Angle.deg"/>
    <Float64 name="delta_s" valueReference="1" description="Inverse solution: the delta_s the manoeuvre needs (after the actuator limits)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Angle.deg"/>
    <Float64 name="delta_bp" valueReference="2" description="Inverse solution: the delta_bp the manoeuvre needs (after the actuator limits)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Angle.deg"/>
    <Float64 name="delta_bs" valueReference="3" description="Inverse solution: the delta_bs the manoeuvre needs (after the actuator limits)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Angle.deg"/>
    <Float64 name="n" valueReference="4" description="Inverse solution: the n the manoeuvre needs (after the actuator limits)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="AngularVelocity.rpm"/>
    <Float64 name="B" valueReference="5" description="Inverse solution: the B the manoeuvre needs (after the actuator limits)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Force"/>
    <Float64 name="u" valueReference="6" description="State u of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Velocity"/>
    <Float64 name="v" valueReference="7" description="State v of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Velocity"/>
    <Float64 name="w" valueReference="8" description="State w of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Velocity"/>
    <Float64 name="p" valueReference="9" description="State p of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="AngularVelocity.deg/s"/>
    <Float64 name="q" valueReference="10" description="State q of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="AngularVelocity.deg/s"/>
    <Float64 name="r" valueReference="11" description="State r of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="AngularVelocity.deg/s"/>
    <Float64 name="x" valueReference="12" description="State x of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Length"/>
    <Float64 name="y" valueReference="13" description="State y of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Length"/>
    <Float64 name="z" valueReference="14" description="State z of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Length"/>
    <Float64 name="phi" valueReference="15" description="State phi of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Angle.deg"/>
    <Float64 name="theta" valueReference="16" description="State theta of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Angle.deg"/>
    <Float64 name="psi" valueReference="17" description="State psi of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Angle.deg"/>
    <Float64 name="loop1_reference" valueReference="18" description="Loop 1: the required u now" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="loop1_error" valueReference="19" description="Loop 1: required minus achieved u" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="loop2_reference" valueReference="20" description="Loop 2: the required psi now" causality="output" variability="continuous" initial="calculated" declaredType="Angle.deg"/>
    <Float64 name="loop2_error" valueReference="21" description="Loop 2: required minus achieved psi" causality="output" variability="continuous" initial="calculated" declaredType="Angle.deg"/>
    <Float64 name="loop3_reference" valueReference="22" description="Loop 3: the required theta now" causality="output" variability="continuous" initial="calculated" declaredType="Angle.deg"/>
    <Float64 name="loop3_error" valueReference="23" description="Loop 3: required minus achieved theta" causality="output" variability="continuous" initial="calculated" declaredType="Angle.deg"/>
    <Boolean name="delta_r_at_limit" valueReference="24" description="True while delta_r sits at its amplitude or rate limit" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="delta_s_at_limit" valueReference="25" description="True while delta_s sits at its amplitude or rate limit" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="delta_bp_at_limit" valueReference="26" description="True while delta_bp sits at its amplitude or rate limit" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="delta_bs_at_limit" valueReference="27" description="True while delta_bs sits at its amplitude or rate limit" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="n_at_limit" valueReference="28" description="True while n sits at its amplitude or rate limit" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="B_at_limit" valueReference="29" description="True while B sits at its amplitude or rate limit" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="shaft_torque" valueReference="30" description="Shaft torque the motor must supply" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="shaft_power" valueReference="31" description="Shaft power: torque times n" causality="output" variability="continuous" initial="calculated" declaredType="Power"/>
    <Float64 name="shaft_energy" valueReference="32" description="Shaft energy since the start" causality="output" variability="continuous" initial="calculated" declaredType="Energy"/>
    <Float64 name="rise" valueReference="33" description="Running figure: z(0) minus the least z sampled so far (how far the vehicle rose)" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="max_abs_y" valueReference="34" description="Running figure: the largest |y| sampled so far (lateral displacement)" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="loop1_max_error" valueReference="35" description="Running figure: the largest |loop1_error| sampled so far" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="loop2_max_error" valueReference="36" description="Running figure: the largest |loop2_error| sampled so far" causality="output" variability="continuous" initial="calculated" declaredType="Angle.deg"/>
    <Float64 name="loop3_max_error" valueReference="37" description="Running figure: the largest |loop3_error| sampled so far" causality="output" variability="continuous" initial="calculated" declaredType="Angle.deg"/>
    <Boolean name="start_at_trim" valueReference="38" description="Start at the closed-loop trim of the initial references (the states the case holds keep their initial_&lt;state&gt;); false: start at the initial_&lt;state&gt; values" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="initial_u" valueReference="39" description="Initial u, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="1.9994387540339553"/>
    <Float64 name="initial_v" valueReference="40" description="Initial v, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="-8.983190508449072e-22"/>
    <Float64 name="initial_w" valueReference="41" description="Initial w, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="-4.499830220545793e-22"/>
    <Float64 name="initial_p" valueReference="42" description="Initial p, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.deg/s" start="5.5315758451007965e-21"/>
    <Float64 name="initial_q" valueReference="43" description="Initial q, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.deg/s" start="-2.5728623753365455e-20"/>
    <Float64 name="initial_r" valueReference="44" description="Initial r, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.deg/s" start="2.1951302823498894e-22"/>
    <Float64 name="initial_x" valueReference="45" description="Initial x, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="initial_y" valueReference="46" description="Initial y, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="initial_z" valueReference="47" description="Initial z, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="initial_phi" valueReference="48" description="Initial phi, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" start="-1.7250436200687274e-20"/>
    <Float64 name="initial_theta" valueReference="49" description="Initial theta, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" start="4.502377154282438e-19"/>
    <Float64 name="initial_psi" valueReference="50" description="Initial psi, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" start="-1.839959875047641e-22"/>
    <Float64 name="loop1_gain" valueReference="51" description="Loop 1: gain magnitude (n per u)" causality="parameter" variability="fixed" initial="exact" declaredType="rad/m" min="0.0" start="100000.0"/>
    <Int32 name="loop1_sign" valueReference="52" description="Loop 1: 0 = sign from the control effectiveness at the trim; +1 or -1 overrides it" causality="parameter" variability="fixed" initial="exact" min="-1" max="1" start="0"/>
    <Float64 name="loop1_integral_gain" valueReference="53" description="Loop 1: integral gain (0 = proportional, the paper&apos;s method)" causality="parameter" variability="fixed" initial="exact" declaredType="rad/m/s" min="0.0" start="0.0"/>
    <Float64 name="loop1_rate_gain" valueReference="54" description="Loop 1: output-rate gain, adds rate_gain (reference&apos; - u&apos;) (0 = none, the paper&apos;s method; positions and angles only)" causality="parameter" variability="fixed" initial="exact" declaredType="rad.s/m" min="0.0" start="0.0"/>
    <Float64 name="loop1_value" valueReference="55" description="Loop 1: reference constant part (value)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="2.0"/>
    <Float64 name="loop2_gain" valueReference="56" description="Loop 2: gain magnitude (delta_r per psi)" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" start="10.0"/>
    <Int32 name="loop2_sign" valueReference="57" description="Loop 2: 0 = sign from the control effectiveness at the trim; +1 or -1 overrides it" causality="parameter" variability="fixed" initial="exact" min="-1" max="1" start="0"/>
    <Float64 name="loop2_integral_gain" valueReference="58" description="Loop 2: integral gain (0 = proportional, the paper&apos;s method)" causality="parameter" variability="fixed" initial="exact" declaredType="Frequency" min="0.0" start="0.0"/>
    <Float64 name="loop2_rate_gain" valueReference="59" description="Loop 2: output-rate gain, adds rate_gain (reference&apos; - psi&apos;) (0 = none, the paper&apos;s method; positions and angles only)" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="0.0"/>
    <Float64 name="loop2_value" valueReference="60" description="Loop 2: reference constant part (value)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="loop3_gain" valueReference="61" description="Loop 3: gain magnitude (delta_s per theta)" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" start="100.0"/>
    <Int32 name="loop3_sign" valueReference="62" description="Loop 3: 0 = sign from the control effectiveness at the trim; +1 or -1 overrides it" causality="parameter" variability="fixed" initial="exact" min="-1" max="1" start="0"/>
    <Float64 name="loop3_integral_gain" valueReference="63" description="Loop 3: integral gain (0 = proportional, the paper&apos;s method)" causality="parameter" variability="fixed" initial="exact" declaredType="Frequency" min="0.0" start="0.0"/>
    <Float64 name="loop3_rate_gain" valueReference="64" description="Loop 3: output-rate gain, adds rate_gain (reference&apos; - theta&apos;) (0 = none, the paper&apos;s method; positions and angles only)" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="0.0"/>
    <Float64 name="loop3_value" valueReference="65" description="Loop 3: reference constant part (value)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="loop3_start" valueReference="66" description="Loop 3: reference start time of its term (start)" causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="0.0"/>
    <Float64 name="loop3_peak" valueReference="67" description="Loop 3: reference bell peak (peak)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" start="0.5235987755982988"/>
    <Float64 name="loop3_duration" valueReference="68" description="Loop 3: reference duration of its term (duration)" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="40.0"/>
    <Float64 name="interval" valueReference="69" description="Sampling interval of the running figures (a multiple of step; the CLI&apos;s output interval)" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="0.1"/>
    <Enumeration name="propulsion" valueReference="70" description="Propulsion model: bilinear (default) or original" causality="parameter" variability="fixed" initial="exact" declaredType="Propulsion" start="1"/>
    <Enumeration name="mass_matrix" valueReference="71" description="Inverse mass matrix: exact (default) or mss" causality="parameter" variability="fixed" initial="exact" declaredType="MassMatrix" start="1"/>
    <Float64 name="delta_r_max" valueReference="72" description="Amplitude limit of delta_r: |delta_r| &lt;= this" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.3490658503988659"/>
    <Float64 name="delta_r_rate_max" valueReference="73" description="Rate limit of delta_r (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.deg/s" min="0.0" start="0.0"/>
    <Float64 name="delta_r_dead_zone" valueReference="74" description="Dead-zone half-width on the delta_r command (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.0"/>
    <Float64 name="delta_s_max" valueReference="75" description="Amplitude limit of delta_s: |delta_s| &lt;= this" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.3490658503988659"/>
    <Float64 name="delta_s_rate_max" valueReference="76" description="Rate limit of delta_s (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.deg/s" min="0.0" start="0.0"/>
    <Float64 name="delta_s_dead_zone" valueReference="77" description="Dead-zone half-width on the delta_s command (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.0"/>
    <Float64 name="delta_bp_max" valueReference="78" description="Amplitude limit of delta_bp: |delta_bp| &lt;= this" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.3490658503988659"/>
    <Float64 name="delta_bp_rate_max" valueReference="79" description="Rate limit of delta_bp (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.deg/s" min="0.0" start="0.0"/>
    <Float64 name="delta_bp_dead_zone" valueReference="80" description="Dead-zone half-width on the delta_bp command (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.0"/>
    <Float64 name="delta_bs_max" valueReference="81" description="Amplitude limit of delta_bs: |delta_bs| &lt;= this" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.3490658503988659"/>
    <Float64 name="delta_bs_rate_max" valueReference="82" description="Rate limit of delta_bs (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.deg/s" min="0.0" start="0.0"/>
    <Float64 name="delta_bs_dead_zone" valueReference="83" description="Dead-zone half-width on the delta_bs command (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.0"/>
    <Float64 name="n_max" valueReference="84" description="Amplitude limit of n: |n| &lt;= this" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.rpm" min="0.0" start="157.07963267948966"/>
    <Float64 name="n_rate_max" valueReference="85" description="Rate limit of n (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularAcceleration.rpm/s" min="0.0" start="0.0"/>
    <Float64 name="n_dead_zone" valueReference="86" description="Dead-zone half-width on the n command (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.rpm" min="0.0" start="0.0"/>
    <Float64 name="B_rate_max" valueReference="87" description="Rate limit of B (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="ForceRate" min="0.0" start="0.0"/>
    <Float64 name="B_dead_zone" valueReference="88" description="Dead-zone half-width on the B command (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="Force" min="0.0" start="0.0"/>
    <Float64 name="step" valueReference="89" description="Internal fixed RK4 step; the internal grid is start + k step, and a communication step ending off it ends with a shorter step" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="0.01"/>
    <Float64 name="L" valueReference="90" description="Vehicle length" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.0" start="5.3"/>
    <Float64 name="rho" valueReference="91" description="Water density (MSS classic; current MSS uses 1025)" causality="parameter" variability="fixed" initial="exact" declaredType="Density" min="0.0" start="1000.0"/>
    <Float64 name="m" valueReference="92" description="Vehicle mass" causality="parameter" variability="fixed" initial="exact" declaredType="Mass" min="0.0" start="5454.54"/>
    <Float64 name="W" valueReference="93" description="Vehicle weight (separate from m)" causality="parameter" variability="fixed" initial="exact" declaredType="Force" min="0.0" start="53400.0"/>
    <Float64 name="xG" valueReference="94" description="Centre of gravity, x" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="yG" valueReference="95" description="Centre of gravity, y" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="zG" valueReference="96" description="Centre of gravity, z (positive down)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.061"/>
    <Float64 name="xB" valueReference="97" description="Centre of buoyancy, x" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="yB" valueReference="98" description="Centre of buoyancy, y" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="zB" valueReference="99" description="Centre of buoyancy, z" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="Ix" valueReference="100" description="Roll moment of inertia" causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" min="0.0" start="2038.0"/>
    <Float64 name="Iy" valueReference="101" description="Pitch moment of inertia" causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" min="0.0" start="13587.0"/>
    <Float64 name="Iz" valueReference="102" description="Yaw moment of inertia" causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" min="0.0" start="13587.0"/>
    <Float64 name="Ixy" valueReference="103" description="Product of inertia xy" causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" start="-13.58"/>
    <Float64 name="Iyz" valueReference="104" description="Product of inertia yz" causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" start="-13.58"/>
    <Float64 name="Ixz" valueReference="105" description="Product of inertia xz" causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" start="-13.58"/>
    <Float64 name="Cd0" valueReference="106" description="Drag coefficient of the original propulsion model" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.00385"/>
    <Float64 name="k_eta" valueReference="107" description="Propeller advance ratio constant: eta = k_eta n / u (original: u* = k_eta n)" causality="parameter" variability="fixed" initial="exact" declaredType="m/rad" min="0.0" start="0.012"/>
    <Float64 name="k_ct" valueReference="108" description="Thrust loading constant: C_t = k_ct L^2 |eta| eta / 2" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.008"/>
    <Float64 name="D" valueReference="109" description="Propeller diameter (bilinear model)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.0" start="0.3"/>
    <Float64 name="alpha1" valueReference="110" description="Bilinear thrust coefficient of |n| n: Tm = rho D^4 alpha1" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.019"/>
    <Float64 name="alpha2" valueReference="111" description="Bilinear thrust coefficient of |n| u: Tnu = rho D^3 alpha2" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.16"/>
    <Float64 name="eta_p" valueReference="112" description="Propeller efficiency: surge force = eta_p T (bilinear model)" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" start="0.7"/>
    <Float64 name="C_D" valueReference="113" description="Propeller shaft torque coefficient" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" start="0.001369"/>
    <Float64 name="R_disc" valueReference="114" description="Propeller disc radius for the shaft load (assumed D/2)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.0" start="0.15"/>
    <Float64 name="I_o" valueReference="115" description="Shaft and propeller rotational inertia (assumed)" causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" min="0.0" start="0.05"/>
    <Float64 name="Xpp" valueReference="116" description="Surge coefficient Xpp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.007"/>
    <Float64 name="Xqq" valueReference="117" description="Surge coefficient Xqq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.015"/>
    <Float64 name="Xrr" valueReference="118" description="Surge coefficient Xrr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.004"/>
    <Float64 name="Xpr" valueReference="119" description="Surge coefficient Xpr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.00075"/>
    <Float64 name="Xudot" valueReference="120" description="Surge added mass Xudot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0076"/>
    <Float64 name="Xwq" valueReference="121" description="Surge coefficient Xwq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.2"/>
    <Float64 name="Xvp" valueReference="122" description="Surge coefficient Xvp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.003"/>
    <Float64 name="Xvr" valueReference="123" description="Surge coefficient Xvr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.02"/>
    <Float64 name="Xqds" valueReference="124" description="Surge coefficient Xqds" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.025"/>
    <Float64 name="Xqdb2" valueReference="125" description="Surge coefficient Xqdb/2" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0013"/>
    <Float64 name="Xrdr" valueReference="126" description="Surge coefficient Xrdr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.001"/>
    <Float64 name="Xvv" valueReference="127" description="Surge coefficient Xvv" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.053"/>
    <Float64 name="Xww" valueReference="128" description="Surge coefficient Xww" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.17"/>
    <Float64 name="Xvdr" valueReference="129" description="Surge coefficient Xvdr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0017"/>
    <Float64 name="Xwds" valueReference="130" description="Surge coefficient Xwds" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.046"/>
    <Float64 name="Xwdb2" valueReference="131" description="Surge coefficient Xwdb/2" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.005"/>
    <Float64 name="Xdsds" valueReference="132" description="Surge coefficient Xdsds" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.01"/>
    <Float64 name="Xdrdr" valueReference="133" description="Surge coefficient Xdrdr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.01"/>
    <Float64 name="Xqdsn" valueReference="134" description="Surge coefficient Xqdsn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.002"/>
    <Float64 name="Xwdsn" valueReference="135" description="Surge coefficient Xwdsn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0035"/>
    <Float64 name="Xdsdsn" valueReference="136" description="Surge coefficient Xdsdsn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0016"/>
    <Float64 name="Ypdot" valueReference="137" description="Sway added mass Ypdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.00012"/>
    <Float64 name="Yrdot" valueReference="138" description="Sway added mass Yrdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0012"/>
    <Float64 name="Ypq" valueReference="139" description="Sway coefficient Ypq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.004"/>
    <Float64 name="Yqr" valueReference="140" description="Sway coefficient Yqr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0065"/>
    <Float64 name="Yvdot" valueReference="141" description="Sway added mass Yvdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.055"/>
    <Float64 name="Yp" valueReference="142" description="Sway coefficient Yp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.003"/>
    <Float64 name="Yr" valueReference="143" description="Sway coefficient Yr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.03"/>
    <Float64 name="Yvq" valueReference="144" description="Sway coefficient Yvq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.024"/>
    <Float64 name="Ywp" valueReference="145" description="Sway coefficient Ywp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.23"/>
    <Float64 name="Ywr" valueReference="146" description="Sway coefficient Ywr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.019"/>
    <Float64 name="Yv" valueReference="147" description="Sway coefficient Yv" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.1"/>
    <Float64 name="Yvw" valueReference="148" description="Sway coefficient Yvw" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.068"/>
    <Float64 name="Ydr" valueReference="149" description="Sway coefficient Ydr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.027"/>
    <Float64 name="Zqdot" valueReference="150" description="Heave added mass Zqdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0068"/>
    <Float64 name="Zpp" valueReference="151" description="Heave coefficient Zpp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.00013"/>
    <Float64 name="Zpr" valueReference="152" description="Heave coefficient Zpr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0067"/>
    <Float64 name="Zrr" valueReference="153" description="Heave coefficient Zrr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0074"/>
    <Float64 name="Zwdot" valueReference="154" description="Heave added mass Zwdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.24"/>
    <Float64 name="Zq" valueReference="155" description="Heave coefficient Zq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.14"/>
    <Float64 name="Zvp" valueReference="156" description="Heave coefficient Zvp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.048"/>
    <Float64 name="Zvr" valueReference="157" description="Heave coefficient Zvr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.045"/>
    <Float64 name="Zw" valueReference="158" description="Heave coefficient Zw" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.3"/>
    <Float64 name="Zvv" valueReference="159" description="Heave coefficient Zvv" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.068"/>
    <Float64 name="Zds" valueReference="160" description="Heave coefficient Zds" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.073"/>
    <Float64 name="Zdb2" valueReference="161" description="Heave coefficient Zdb/2" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.013"/>
    <Float64 name="Zqn" valueReference="162" description="Heave coefficient Zqn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0029"/>
    <Float64 name="Zwn" valueReference="163" description="Heave coefficient Zwn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0051"/>
    <Float64 name="Zdsn" valueReference="164" description="Heave coefficient Zdsn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.01"/>
    <Float64 name="Kpdot" valueReference="165" description="Roll added inertia Kpdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.001"/>
    <Float64 name="Krdot" valueReference="166" description="Roll added inertia Krdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-3.4e-5"/>
    <Float64 name="Kpq" valueReference="167" description="Roll coefficient Kpq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-6.9e-5"/>
    <Float64 name="Kqr" valueReference="168" description="Roll coefficient Kqr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.017"/>
    <Float64 name="Kvdot" valueReference="169" description="Roll added inertia Kvdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.00012"/>
    <Float64 name="Kp" valueReference="170" description="Roll coefficient Kp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.011"/>
    <Float64 name="Kr" valueReference="171" description="Roll coefficient Kr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.00084"/>
    <Float64 name="Kvq" valueReference="172" description="Roll coefficient Kvq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0051"/>
    <Float64 name="Kwp" valueReference="173" description="Roll coefficient Kwp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.00013"/>
    <Float64 name="Kwr" valueReference="174" description="Roll coefficient Kwr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.014"/>
    <Float64 name="Kv" valueReference="175" description="Roll coefficient Kv" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0031"/>
    <Float64 name="Kvw" valueReference="176" description="Roll coefficient Kvw" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.19"/>
    <Float64 name="Kdb2" valueReference="177" description="Roll coefficient Kdb/2" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0"/>
    <Float64 name="Kpn" valueReference="178" description="Roll coefficient Kpn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.00057"/>
    <Float64 name="Kprop" valueReference="179" description="Roll propeller torque coefficient Kprop (multiplies u^3, as MSS)" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0"/>
    <Float64 name="Mqdot" valueReference="180" description="Pitch added inertia Mqdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.017"/>
    <Float64 name="Mpp" valueReference="181" description="Pitch coefficient Mpp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="5.3e-5"/>
    <Float64 name="Mpr" valueReference="182" description="Pitch coefficient Mpr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.005"/>
    <Float64 name="Mrr" valueReference="183" description="Pitch coefficient Mrr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0029"/>
    <Float64 name="Mwdot" valueReference="184" description="Pitch added inertia Mwdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0068"/>
    <Float64 name="Muq" valueReference="185" description="Pitch coefficient Muq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.068"/>
    <Float64 name="Mvp" valueReference="186" description="Pitch coefficient Mvp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0012"/>
    <Float64 name="Mvr" valueReference="187" description="Pitch coefficient Mvr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.017"/>
    <Float64 name="Muw" valueReference="188" description="Pitch coefficient Muw" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.1"/>
    <Float64 name="Mvv" valueReference="189" description="Pitch coefficient Mvv" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.026"/>
    <Float64 name="Mds" valueReference="190" description="Pitch coefficient Mds" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.041"/>
    <Float64 name="Mdb2" valueReference="191" description="Pitch coefficient Mdb/2" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0035"/>
    <Float64 name="Mqn" valueReference="192" description="Pitch coefficient Mqn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0016"/>
    <Float64 name="Mwn" valueReference="193" description="Pitch coefficient Mwn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0029"/>
    <Float64 name="Mdsn" valueReference="194" description="Pitch coefficient Mdsn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0052"/>
    <Float64 name="Npdot" valueReference="195" description="Yaw added inertia Npdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-3.4e-5"/>
    <Float64 name="Nrdot" valueReference="196" description="Yaw added inertia Nrdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0034"/>
    <Float64 name="Npq" valueReference="197" description="Yaw coefficient Npq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.021"/>
    <Float64 name="Nqr" valueReference="198" description="Yaw coefficient Nqr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0027"/>
    <Float64 name="Nvdot" valueReference="199" description="Yaw added inertia Nvdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0012"/>
    <Float64 name="Np" valueReference="200" description="Yaw coefficient Np" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.00084"/>
    <Float64 name="Nr" valueReference="201" description="Yaw coefficient Nr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.016"/>
    <Float64 name="Nvq" valueReference="202" description="Yaw coefficient Nvq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.01"/>
    <Float64 name="Nwp" valueReference="203" description="Yaw coefficient Nwp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.017"/>
    <Float64 name="Nwr" valueReference="204" description="Yaw coefficient Nwr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0074"/>
    <Float64 name="Nv" valueReference="205" description="Yaw coefficient Nv" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0074"/>
    <Float64 name="Nvw" valueReference="206" description="Yaw coefficient Nvw" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.027"/>
    <Float64 name="Ndr" valueReference="207" description="Yaw coefficient Ndr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.013"/>
    <Float64 name="Nprop" valueReference="208" description="Yaw propeller torque coefficient Nprop" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0"/>
    <Float64 name="current_speed" valueReference="209" description="Ocean current speed (0 to 3 m/s)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" min="0.0" max="3.0" start="0.0"/>
    <Float64 name="current_direction" valueReference="210" description="Direction the current flows towards, from north, clockwise" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" start="0.0"/>
    <String name="sensitivity_parameter" valueReference="211" description="A model parameter (e.g. Mds, alpha1): the outputs d_&lt;variable&gt;_d_parameter give the inverse solution&apos;s sensitivity to it (sensitivity models, dual numbers); empty = none" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Float64 name="d_delta_r_d_parameter" valueReference="212" description="Sensitivity of delta_r [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_delta_s_d_parameter" valueReference="213" description="Sensitivity of delta_s [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_delta_bp_d_parameter" valueReference="214" description="Sensitivity of delta_bp [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_delta_bs_d_parameter" valueReference="215" description="Sensitivity of delta_bs [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_n_d_parameter" valueReference="216" description="Sensitivity of n [rad/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_B_d_parameter" valueReference="217" description="Sensitivity of B [N] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_u_d_parameter" valueReference="218" description="Sensitivity of u [m/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_v_d_parameter" valueReference="219" description="Sensitivity of v [m/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_w_d_parameter" valueReference="220" description="Sensitivity of w [m/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_p_d_parameter" valueReference="221" description="Sensitivity of p [rad/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_q_d_parameter" valueReference="222" description="Sensitivity of q [rad/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_r_d_parameter" valueReference="223" description="Sensitivity of r [rad/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_x_d_parameter" valueReference="224" description="Sensitivity of x [m] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_y_d_parameter" valueReference="225" description="Sensitivity of y [m] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_z_d_parameter" valueReference="226" description="Sensitivity of z [m] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_phi_d_parameter" valueReference="227" description="Sensitivity of phi [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_theta_d_parameter" valueReference="228" description="Sensitivity of theta [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_psi_d_parameter" valueReference="229" description="Sensitivity of psi [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="states" valueReference="230" description="The 12 states (u, v, w [m/s], p, q, r [rad/s], x, y, z [m], phi, theta, psi [rad]) as one array" causality="output" variability="continuous" initial="calculated" declaredType="Velocity" intermediateUpdate="true">
      <Dimension start="12"/>
    </Float64>
    <Float64 name="actuators" valueReference="231" description="The 6 actuators (delta_r, delta_s, delta_bp, delta_bs [rad], n [rad/s], B [N]) as one array" causality="output" variability="continuous" initial="calculated" declaredType="Angle.deg" intermediateUpdate="true">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="time" valueReference="232" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies=""/>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="29" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="212" dependencies=""/>
    <Output valueReference="213" dependencies=""/>
    <Output valueReference="214" dependencies=""/>
    <Output valueReference="215" dependencies=""/>
    <Output valueReference="216" dependencies=""/>
    <Output valueReference="217" dependencies=""/>
    <Output valueReference="218" dependencies=""/>
    <Output valueReference="219" dependencies=""/>
    <Output valueReference="220" dependencies=""/>
    <Output valueReference="221" dependencies=""/>
    <Output valueReference="222" dependencies=""/>
    <Output valueReference="223" dependencies=""/>
    <Output valueReference="224" dependencies=""/>
    <Output valueReference="225" dependencies=""/>
    <Output valueReference="226" dependencies=""/>
    <Output valueReference="227" dependencies=""/>
    <Output valueReference="228" dependencies=""/>
    <Output valueReference="229" dependencies=""/>
    <Output valueReference="230" dependencies=""/>
    <Output valueReference="231" dependencies=""/>
    <InitialUnknown valueReference="0"/>
    <InitialUnknown valueReference="1"/>
    <InitialUnknown valueReference="2"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="214"/>
    <InitialUnknown valueReference="215"/>
    <InitialUnknown valueReference="216"/>
    <InitialUnknown valueReference="217"/>
    <InitialUnknown valueReference="218"/>
    <InitialUnknown valueReference="219"/>
    <InitialUnknown valueReference="220"/>
    <InitialUnknown valueReference="221"/>
    <InitialUnknown valueReference="222"/>
    <InitialUnknown valueReference="223"/>
    <InitialUnknown valueReference="224"/>
    <InitialUnknown valueReference="225"/>
    <InitialUnknown valueReference="226"/>
    <InitialUnknown valueReference="227"/>
    <InitialUnknown valueReference="228"/>
    <InitialUnknown valueReference="229"/>
    <InitialUnknown valueReference="230"/>
    <InitialUnknown valueReference="231"/>
  </ModelStructure>
</fmiModelDescription>
