<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Remus100Inverse" instantiationToken="{6a9bedf5-2ad8-80c9-af8e-deb8e15f281c}" description="Inverse simulation of the REMUS 100 by high-gain feedback: the command histories that fly a required manoeuvre through the fins&apos; and propeller&apos;s lags, with the limits of their applied positions. Exported for case remus100-turn: u -&gt; n, psi -&gt; delta_r, theta -&gt; delta_s" author="the invsim authors" version="0.1.0" copyright="Copyright (c) 2026 the invsim authors" license="MIT (documentation/LICENSE.txt)" generationTool="invsim 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Remus100Inverse" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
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
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Angle.deg" quantity="Angle" unit="rad" displayUnit="deg"/>
    <Float64Type name="AngularVelocity.rpm" quantity="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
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
    <Float64Type name="Density" quantity="Density" unit="kg/m3"/>
    <Float64Type name="Acceleration" quantity="Acceleration" unit="m/s2"/>
    <Float64Type name="Area" quantity="Area" unit="m2"/>
    <Float64Type name="1/rad" unit="1/rad"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Discarded steps (a numerical fault: the cause and the last good time)"/>
    <Category name="logStatusError" description="Errors"/>
    <Category name="logAll" description="Everything, including each call"/>
    <Category name="logSaturation" description="An actuator reaching or leaving a limit"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="50.0" tolerance="1e-6" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="delta_r" valueReference="0" description="Inverse solution: the delta_r the manoeuvre needs (after the actuator limits)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Angle.deg"/>
    <Float64 name="delta_s" valueReference="1" description="Inverse solution: the delta_s the manoeuvre needs (after the actuator limits)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Angle.deg"/>
    <Float64 name="n" valueReference="2" description="Inverse solution: the n the manoeuvre needs (after the actuator limits)" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="AngularVelocity.rpm"/>
    <Float64 name="u" valueReference="3" description="State u of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Velocity"/>
    <Float64 name="v" valueReference="4" description="State v of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Velocity"/>
    <Float64 name="w" valueReference="5" description="State w of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Velocity"/>
    <Float64 name="p" valueReference="6" description="State p of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="AngularVelocity.deg/s"/>
    <Float64 name="q" valueReference="7" description="State q of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="AngularVelocity.deg/s"/>
    <Float64 name="r" valueReference="8" description="State r of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="AngularVelocity.deg/s"/>
    <Float64 name="x" valueReference="9" description="State x of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Length"/>
    <Float64 name="y" valueReference="10" description="State y of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Length"/>
    <Float64 name="z" valueReference="11" description="State z of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Length"/>
    <Float64 name="phi" valueReference="12" description="State phi of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Angle.deg"/>
    <Float64 name="theta" valueReference="13" description="State theta of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Angle.deg"/>
    <Float64 name="psi" valueReference="14" description="State psi of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Angle.deg"/>
    <Float64 name="delta_r_actual" valueReference="15" description="State delta_r_actual of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Angle.deg"/>
    <Float64 name="delta_s_actual" valueReference="16" description="State delta_s_actual of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="Angle.deg"/>
    <Float64 name="n_actual" valueReference="17" description="State n_actual of the closed loops" causality="output" variability="continuous" initial="calculated" intermediateUpdate="true" declaredType="AngularVelocity.rpm"/>
    <Float64 name="loop1_reference" valueReference="18" description="Loop 1: the required u now" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="loop1_error" valueReference="19" description="Loop 1: required minus achieved u" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="loop2_reference" valueReference="20" description="Loop 2: the required psi now" causality="output" variability="continuous" initial="calculated" declaredType="Angle.deg"/>
    <Float64 name="loop2_error" valueReference="21" description="Loop 2: required minus achieved psi" causality="output" variability="continuous" initial="calculated" declaredType="Angle.deg"/>
    <Float64 name="loop3_reference" valueReference="22" description="Loop 3: the required theta now" causality="output" variability="continuous" initial="calculated" declaredType="Angle.deg"/>
    <Float64 name="loop3_error" valueReference="23" description="Loop 3: required minus achieved theta" causality="output" variability="continuous" initial="calculated" declaredType="Angle.deg"/>
    <Boolean name="delta_r_at_limit" valueReference="24" description="True while delta_r sits at its amplitude or rate limit" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="delta_s_at_limit" valueReference="25" description="True while delta_s sits at its amplitude or rate limit" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="n_at_limit" valueReference="26" description="True while n sits at its amplitude or rate limit" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="shaft_torque" valueReference="27" description="Propeller torque at the motor&apos;s own speed n_actual" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="shaft_power" valueReference="28" description="Shaft power: torque times n_actual" causality="output" variability="continuous" initial="calculated" declaredType="Power"/>
    <Float64 name="shaft_energy" valueReference="29" description="Shaft energy since the start" causality="output" variability="continuous" initial="calculated" declaredType="Energy"/>
    <Float64 name="rise" valueReference="30" description="Running figure: z(0) minus the least z sampled so far (how far the vehicle rose)" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="max_abs_y" valueReference="31" description="Running figure: the largest |y| sampled so far (lateral displacement)" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="loop1_max_error" valueReference="32" description="Running figure: the largest |loop1_error| sampled so far" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="loop2_max_error" valueReference="33" description="Running figure: the largest |loop2_error| sampled so far" causality="output" variability="continuous" initial="calculated" declaredType="Angle.deg"/>
    <Float64 name="loop3_max_error" valueReference="34" description="Running figure: the largest |loop3_error| sampled so far" causality="output" variability="continuous" initial="calculated" declaredType="Angle.deg"/>
    <Boolean name="start_at_trim" valueReference="35" description="Start at the closed-loop trim of the initial references (the states the case holds keep their initial_&lt;state&gt;); false: start at the initial_&lt;state&gt; values" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="initial_u" valueReference="36" description="Initial u, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="1.786035846324644"/>
    <Float64 name="initial_v" valueReference="37" description="Initial v, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="-1.3218189785665877e-18"/>
    <Float64 name="initial_w" valueReference="38" description="Initial w, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="-2.0101862134102381e-22"/>
    <Float64 name="initial_p" valueReference="39" description="Initial p, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.deg/s" start="3.9417890311023936e-23"/>
    <Float64 name="initial_q" valueReference="40" description="Initial q, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.deg/s" start="1.448248657531868e-22"/>
    <Float64 name="initial_r" valueReference="41" description="Initial r, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.deg/s" start="4.473229327784246e-22"/>
    <Float64 name="initial_x" valueReference="42" description="Initial x, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="initial_y" valueReference="43" description="Initial y, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="initial_z" valueReference="44" description="Initial z, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="initial_phi" valueReference="45" description="Initial phi, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" start="0.008702638938824718"/>
    <Float64 name="initial_theta" valueReference="46" description="Initial theta, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" start="-1.7881722294707126e-22"/>
    <Float64 name="initial_psi" valueReference="47" description="Initial psi, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" start="-2.370324819361914e-22"/>
    <Float64 name="initial_delta_r_actual" valueReference="48" description="Initial delta_r_actual, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" start="6.007643280119048e-22"/>
    <Float64 name="initial_delta_s_actual" valueReference="49" description="Initial delta_s_actual, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" start="-2.152872849591718e-22"/>
    <Float64 name="initial_n_actual" valueReference="50" description="Initial n_actual, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.rpm" start="111.71322940284898"/>
    <Float64 name="loop1_gain" valueReference="51" description="Loop 1: gain magnitude (n per u)" causality="parameter" variability="fixed" initial="exact" declaredType="rad/m" min="0.0" start="8000.0"/>
    <Int32 name="loop1_sign" valueReference="52" description="Loop 1: 0 = sign from the control effectiveness at the trim; +1 or -1 overrides it" causality="parameter" variability="fixed" initial="exact" min="-1" max="1" start="0"/>
    <Float64 name="loop1_integral_gain" valueReference="53" description="Loop 1: integral gain (0 = proportional, the paper&apos;s method)" causality="parameter" variability="fixed" initial="exact" declaredType="rad/m/s" min="0.0" start="0.0"/>
    <Float64 name="loop1_rate_gain" valueReference="54" description="Loop 1: output-rate gain, adds rate_gain (reference&apos; - u&apos;) (0 = none, the paper&apos;s method; positions and angles only)" causality="parameter" variability="fixed" initial="exact" declaredType="rad.s/m" min="0.0" start="8000.0"/>
    <Float64 name="loop1_value" valueReference="55" description="Loop 1: reference constant part (value)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="1.8"/>
    <Float64 name="loop2_gain" valueReference="56" description="Loop 2: gain magnitude (delta_r per psi)" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" start="100.0"/>
    <Int32 name="loop2_sign" valueReference="57" description="Loop 2: 0 = sign from the control effectiveness at the trim; +1 or -1 overrides it" causality="parameter" variability="fixed" initial="exact" min="-1" max="1" start="0"/>
    <Float64 name="loop2_integral_gain" valueReference="58" description="Loop 2: integral gain (0 = proportional, the paper&apos;s method)" causality="parameter" variability="fixed" initial="exact" declaredType="Frequency" min="0.0" start="0.0"/>
    <Float64 name="loop2_rate_gain" valueReference="59" description="Loop 2: output-rate gain, adds rate_gain (reference&apos; - psi&apos;) (0 = none, the paper&apos;s method; positions and angles only)" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="10.0"/>
    <Float64 name="loop2_value" valueReference="60" description="Loop 2: reference constant part (value)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="loop2_start" valueReference="61" description="Loop 2: reference start time of its term (start)" causality="parameter" variability="fixed" initial="exact" declaredType="Time" start="5.0"/>
    <Float64 name="loop2_size" valueReference="62" description="Loop 2: reference step size (size)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" start="0.7853981633974483"/>
    <Float64 name="loop2_duration" valueReference="63" description="Loop 2: reference duration of its term (duration)" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="20.0"/>
    <Float64 name="loop3_gain" valueReference="64" description="Loop 3: gain magnitude (delta_s per theta)" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" start="100.0"/>
    <Int32 name="loop3_sign" valueReference="65" description="Loop 3: 0 = sign from the control effectiveness at the trim; +1 or -1 overrides it" causality="parameter" variability="fixed" initial="exact" min="-1" max="1" start="0"/>
    <Float64 name="loop3_integral_gain" valueReference="66" description="Loop 3: integral gain (0 = proportional, the paper&apos;s method)" causality="parameter" variability="fixed" initial="exact" declaredType="Frequency" min="0.0" start="0.0"/>
    <Float64 name="loop3_rate_gain" valueReference="67" description="Loop 3: output-rate gain, adds rate_gain (reference&apos; - theta&apos;) (0 = none, the paper&apos;s method; positions and angles only)" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="10.0"/>
    <Float64 name="loop3_value" valueReference="68" description="Loop 3: reference constant part (value)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="interval" valueReference="69" description="Sampling interval of the running figures (a multiple of step; the CLI&apos;s output interval)" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="0.1"/>
    <Float64 name="step" valueReference="70" description="Internal fixed RK4 step; the internal grid is start + k step, and a communication step ending off it ends with a shorter step" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="0.01"/>
    <Float64 name="rho" valueReference="71" description="Water density" causality="parameter" variability="fixed" initial="exact" declaredType="Density" min="0.0" start="1026.0"/>
    <Float64 name="g" valueReference="72" description="Acceleration of gravity" causality="parameter" variability="fixed" initial="exact" declaredType="Acceleration" min="0.0" start="9.81"/>
    <Float64 name="L" valueReference="73" description="Hull length (a spheroid: semi-axis a = L/2; &gt; diam)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.0" start="1.6"/>
    <Float64 name="diam" valueReference="74" description="Hull diameter (semi-axis b = diam/2)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.0" start="0.19"/>
    <Float64 name="xg" valueReference="75" description="Centre of gravity from the body origin, x" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="yg" valueReference="76" description="Centre of gravity from the body origin, y" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="zg" valueReference="77" description="Centre of gravity from the body origin, z (positive down; &gt; zb)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.02"/>
    <Float64 name="xb" valueReference="78" description="Centre of buoyancy from the body origin, x" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="yb" valueReference="79" description="Centre of buoyancy from the body origin, y" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="zb" valueReference="80" description="Centre of buoyancy from the body origin, z" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="Cd" valueReference="81" description="Hull drag coefficient on the frontal area (Allen et al.)" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" start="0.42"/>
    <Float64 name="S_fin" valueReference="82" description="Area of one fin" causality="parameter" variability="fixed" initial="exact" declaredType="Area" min="0.0" start="0.00665"/>
    <Float64 name="CL_delta_r" valueReference="83" description="Rudder lift coefficient" causality="parameter" variability="fixed" initial="exact" declaredType="1/rad" start="0.5"/>
    <Float64 name="CL_delta_s" valueReference="84" description="Stern-plane lift coefficient" causality="parameter" variability="fixed" initial="exact" declaredType="1/rad" start="0.7"/>
    <Float64 name="T_surge" valueReference="85" description="Time constant of the linear surge damping" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="20.0"/>
    <Float64 name="T_sway" valueReference="86" description="Time constant of the linear sway damping" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="20.0"/>
    <Float64 name="T_heave" valueReference="87" description="Time constant of the linear heave damping" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="20.0"/>
    <Float64 name="zeta_roll" valueReference="88" description="Relative damping of the roll mode" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" start="0.3"/>
    <Float64 name="zeta_pitch" valueReference="89" description="Relative damping of the pitch mode" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" start="0.8"/>
    <Float64 name="T_yaw" valueReference="90" description="Time constant of the linear yaw damping" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="1.0"/>
    <Float64 name="delta_r_max" valueReference="91" description="Rudder limit" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.2617993877991494"/>
    <Float64 name="delta_s_max" valueReference="92" description="Stern-plane limit" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.2617993877991494"/>
    <Float64 name="n_max" valueReference="93" description="Propeller speed limit" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.rpm" min="0.0" start="159.69762655748116"/>
    <Float64 name="T_delta" valueReference="94" description="Time constant of the fins&apos; servos" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="0.1"/>
    <Float64 name="T_n" valueReference="95" description="Time constant of the propeller&apos;s motor" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="1.0"/>
    <Float64 name="D_prop" valueReference="96" description="Propeller diameter" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.0" start="0.14"/>
    <Float64 name="t_prop" valueReference="97" description="Thrust deduction" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.1"/>
    <Float64 name="wake" valueReference="98" description="Advance speed over vehicle speed: Va = wake U" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" start="0.944"/>
    <Float64 name="Ja_max" valueReference="99" description="Advance ratio where thrust vanishes" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" start="0.6632"/>
    <Float64 name="KT_0" valueReference="100" description="Thrust coefficient at advance ratio 0" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.4566"/>
    <Float64 name="KQ_0" valueReference="101" description="Torque coefficient at advance ratio 0" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.07"/>
    <Float64 name="KT_max" valueReference="102" description="Thrust coefficient at the largest advance ratio" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.1798"/>
    <Float64 name="KQ_max" valueReference="103" description="Torque coefficient at the largest advance ratio" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0312"/>
    <Float64 name="current_speed" valueReference="104" description="Ocean current speed (0 to 3 m/s)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" min="0.0" max="3.0" start="0.0"/>
    <Float64 name="current_direction" valueReference="105" description="Direction the current flows towards, from north, clockwise" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" start="0.0"/>
    <String name="sensitivity_parameter" valueReference="106" description="A model parameter (e.g. Mds, alpha1): the outputs d_&lt;variable&gt;_d_parameter give the inverse solution&apos;s sensitivity to it (sensitivity models, dual numbers); empty = none" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Float64 name="d_delta_r_d_parameter" valueReference="107" description="Sensitivity of delta_r [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_delta_s_d_parameter" valueReference="108" description="Sensitivity of delta_s [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_n_d_parameter" valueReference="109" description="Sensitivity of n [rad/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_u_d_parameter" valueReference="110" description="Sensitivity of u [m/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_v_d_parameter" valueReference="111" description="Sensitivity of v [m/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_w_d_parameter" valueReference="112" description="Sensitivity of w [m/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_p_d_parameter" valueReference="113" description="Sensitivity of p [rad/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_q_d_parameter" valueReference="114" description="Sensitivity of q [rad/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_r_d_parameter" valueReference="115" description="Sensitivity of r [rad/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_x_d_parameter" valueReference="116" description="Sensitivity of x [m] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_y_d_parameter" valueReference="117" description="Sensitivity of y [m] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_z_d_parameter" valueReference="118" description="Sensitivity of z [m] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_phi_d_parameter" valueReference="119" description="Sensitivity of phi [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_theta_d_parameter" valueReference="120" description="Sensitivity of theta [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_psi_d_parameter" valueReference="121" description="Sensitivity of psi [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_delta_r_actual_d_parameter" valueReference="122" description="Sensitivity of delta_r_actual [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_delta_s_actual_d_parameter" valueReference="123" description="Sensitivity of delta_s_actual [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="d_n_actual_d_parameter" valueReference="124" description="Sensitivity of n_actual [rad/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="states" valueReference="125" description="The 12 states (u, v, w [m/s], p, q, r [rad/s], x, y, z [m], phi, theta, psi [rad]) as one array" causality="output" variability="continuous" initial="calculated" declaredType="Velocity" intermediateUpdate="true">
      <Dimension start="12"/>
    </Float64>
    <Float64 name="time" valueReference="126" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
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
    <Output valueReference="107" dependencies=""/>
    <Output valueReference="108" dependencies=""/>
    <Output valueReference="109" dependencies=""/>
    <Output valueReference="110" dependencies=""/>
    <Output valueReference="111" dependencies=""/>
    <Output valueReference="112" dependencies=""/>
    <Output valueReference="113" dependencies=""/>
    <Output valueReference="114" dependencies=""/>
    <Output valueReference="115" dependencies=""/>
    <Output valueReference="116" dependencies=""/>
    <Output valueReference="117" dependencies=""/>
    <Output valueReference="118" dependencies=""/>
    <Output valueReference="119" dependencies=""/>
    <Output valueReference="120" dependencies=""/>
    <Output valueReference="121" dependencies=""/>
    <Output valueReference="122" dependencies=""/>
    <Output valueReference="123" dependencies=""/>
    <Output valueReference="124" dependencies=""/>
    <Output valueReference="125" dependencies=""/>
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
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
  </ModelStructure>
</fmiModelDescription>
