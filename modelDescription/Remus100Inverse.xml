<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Remus100Inverse" guid="{6a9bedf5-2ad8-80c9-af8e-deb8e15f281c}" description="Inverse simulation of the REMUS 100 by high-gain feedback: the command histories that fly a required manoeuvre through the fins&apos; and propeller&apos;s lags, with the limits of their applied positions. Exported for case remus100-turn: u -&gt; n, psi -&gt; delta_r, theta -&gt; delta_s" author="the invsim authors" version="0.1.0" copyright="Copyright (c) 2026 the invsim authors" license="MIT (documentation/LICENSE.txt)" generationTool="invsim 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Remus100Inverse" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Discarded steps (a numerical fault: the cause and the last good time)"/>
    <Category name="logStatusError" description="Errors"/>
    <Category name="logAll" description="Everything, including each call"/>
    <Category name="logSaturation" description="An actuator reaching or leaving a limit"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="50.0" tolerance="1e-6" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="delta_r" valueReference="0" description="Inverse solution: the delta_r the manoeuvre needs (after the actuator limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s" valueReference="1" description="Inverse solution: the delta_s the manoeuvre needs (after the actuator limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="n" valueReference="2" description="Inverse solution: the n the manoeuvre needs (after the actuator limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="3" description="State u of the closed loops" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="4" description="State v of the closed loops" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="5" description="State w of the closed loops" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="p" valueReference="6" description="State p of the closed loops" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="q" valueReference="7" description="State q of the closed loops" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="8" description="State r of the closed loops" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="9" description="State x of the closed loops" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="10" description="State y of the closed loops" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="11" description="State z of the closed loops" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="12" description="State phi of the closed loops" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="13" description="State theta of the closed loops" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="14" description="State psi of the closed loops" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r_actual" valueReference="15" description="State delta_r_actual of the closed loops" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s_actual" valueReference="16" description="State delta_s_actual of the closed loops" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="n_actual" valueReference="17" description="State n_actual of the closed loops" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_reference" valueReference="18" description="Loop 1: the required u now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_error" valueReference="19" description="Loop 1: required minus achieved u" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_reference" valueReference="20" description="Loop 2: the required psi now" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_error" valueReference="21" description="Loop 2: required minus achieved psi" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_reference" valueReference="22" description="Loop 3: the required theta now" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_error" valueReference="23" description="Loop 3: required minus achieved theta" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r_at_limit" valueReference="24" description="True while delta_r sits at its amplitude or rate limit" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="delta_s_at_limit" valueReference="25" description="True while delta_s sits at its amplitude or rate limit" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="n_at_limit" valueReference="26" description="True while n sits at its amplitude or rate limit" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="shaft_torque" valueReference="27" description="Propeller torque at the motor&apos;s own speed n_actual" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="shaft_power" valueReference="28" description="Shaft power: torque times n_actual" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="shaft_energy" valueReference="29" description="Shaft energy since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="rise" valueReference="30" description="Running figure: z(0) minus the least z sampled so far (how far the vehicle rose)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="max_abs_y" valueReference="31" description="Running figure: the largest |y| sampled so far (lateral displacement)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_max_error" valueReference="32" description="Running figure: the largest |loop1_error| sampled so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_max_error" valueReference="33" description="Running figure: the largest |loop2_error| sampled so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_max_error" valueReference="34" description="Running figure: the largest |loop3_error| sampled so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="start_at_trim" valueReference="35" description="Start at the closed-loop trim of the initial references (the states the case holds keep their initial_&lt;state&gt;); false: start at the initial_&lt;state&gt; values" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="initial_u" valueReference="36" description="Initial u, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="1.786035846324644"/>
    </ScalarVariable>
    <ScalarVariable name="initial_v" valueReference="37" description="Initial v, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="-1.3218189785665877e-18"/>
    </ScalarVariable>
    <ScalarVariable name="initial_w" valueReference="38" description="Initial w, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="-2.0101862134102381e-22"/>
    </ScalarVariable>
    <ScalarVariable name="initial_p" valueReference="39" description="Initial p, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="3.9417890311023936e-23"/>
    </ScalarVariable>
    <ScalarVariable name="initial_q" valueReference="40" description="Initial q, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="1.448248657531868e-22"/>
    </ScalarVariable>
    <ScalarVariable name="initial_r" valueReference="41" description="Initial r, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="4.473229327784246e-22"/>
    </ScalarVariable>
    <ScalarVariable name="initial_x" valueReference="42" description="Initial x, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_y" valueReference="43" description="Initial y, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_z" valueReference="44" description="Initial z, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_phi" valueReference="45" description="Initial phi, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.008702638938824718"/>
    </ScalarVariable>
    <ScalarVariable name="initial_theta" valueReference="46" description="Initial theta, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.7881722294707126e-22"/>
    </ScalarVariable>
    <ScalarVariable name="initial_psi" valueReference="47" description="Initial psi, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-2.370324819361914e-22"/>
    </ScalarVariable>
    <ScalarVariable name="initial_delta_r_actual" valueReference="48" description="Initial delta_r_actual, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="6.007643280119048e-22"/>
    </ScalarVariable>
    <ScalarVariable name="initial_delta_s_actual" valueReference="49" description="Initial delta_s_actual, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-2.152872849591718e-22"/>
    </ScalarVariable>
    <ScalarVariable name="initial_n_actual" valueReference="50" description="Initial n_actual, used when start_at_trim = false; the start value is the case&apos;s trim" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="111.71322940284898"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_gain" valueReference="51" description="Loop 1: gain magnitude (n per u)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m" min="0.0" start="8000.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_sign" valueReference="52" description="Loop 1: 0 = sign from the control effectiveness at the trim; +1 or -1 overrides it" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_integral_gain" valueReference="53" description="Loop 1: integral gain (0 = proportional, the paper&apos;s method)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_rate_gain" valueReference="54" description="Loop 1: output-rate gain, adds rate_gain (reference&apos; - u&apos;) (0 = none, the paper&apos;s method; positions and angles only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad.s/m" min="0.0" start="8000.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_value" valueReference="55" description="Loop 1: reference constant part (value)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="1.8"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_gain" valueReference="56" description="Loop 2: gain magnitude (delta_r per psi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_sign" valueReference="57" description="Loop 2: 0 = sign from the control effectiveness at the trim; +1 or -1 overrides it" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_integral_gain" valueReference="58" description="Loop 2: integral gain (0 = proportional, the paper&apos;s method)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_rate_gain" valueReference="59" description="Loop 2: output-rate gain, adds rate_gain (reference&apos; - psi&apos;) (0 = none, the paper&apos;s method; positions and angles only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_value" valueReference="60" description="Loop 2: reference constant part (value)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_start" valueReference="61" description="Loop 2: reference start time of its term (start)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_size" valueReference="62" description="Loop 2: reference step size (size)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_duration" valueReference="63" description="Loop 2: reference duration of its term (duration)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_gain" valueReference="64" description="Loop 3: gain magnitude (delta_s per theta)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_sign" valueReference="65" description="Loop 3: 0 = sign from the control effectiveness at the trim; +1 or -1 overrides it" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_integral_gain" valueReference="66" description="Loop 3: integral gain (0 = proportional, the paper&apos;s method)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_rate_gain" valueReference="67" description="Loop 3: output-rate gain, adds rate_gain (reference&apos; - theta&apos;) (0 = none, the paper&apos;s method; positions and angles only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_value" valueReference="68" description="Loop 3: reference constant part (value)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="interval" valueReference="69" description="Sampling interval of the running figures (a multiple of step; the CLI&apos;s output interval)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="step" valueReference="70" description="Internal fixed RK4 step; the internal grid is start + k step, and a communication step ending off it ends with a shorter step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="71" description="Water density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.0" start="1026.0"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="72" description="Acceleration of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="L" valueReference="73" description="Hull length (a spheroid: semi-axis a = L/2; &gt; diam)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="1.6"/>
    </ScalarVariable>
    <ScalarVariable name="diam" valueReference="74" description="Hull diameter (semi-axis b = diam/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.19"/>
    </ScalarVariable>
    <ScalarVariable name="xg" valueReference="75" description="Centre of gravity from the body origin, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="yg" valueReference="76" description="Centre of gravity from the body origin, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zg" valueReference="77" description="Centre of gravity from the body origin, z (positive down; &gt; zb)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="xb" valueReference="78" description="Centre of buoyancy from the body origin, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="yb" valueReference="79" description="Centre of buoyancy from the body origin, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zb" valueReference="80" description="Centre of buoyancy from the body origin, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Cd" valueReference="81" description="Hull drag coefficient on the frontal area (Allen et al.)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.42"/>
    </ScalarVariable>
    <ScalarVariable name="S_fin" valueReference="82" description="Area of one fin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0.0" start="0.00665"/>
    </ScalarVariable>
    <ScalarVariable name="CL_delta_r" valueReference="83" description="Rudder lift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="CL_delta_s" valueReference="84" description="Stern-plane lift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="T_surge" valueReference="85" description="Time constant of the linear surge damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_sway" valueReference="86" description="Time constant of the linear sway damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="T_heave" valueReference="87" description="Time constant of the linear heave damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_roll" valueReference="88" description="Relative damping of the roll mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_pitch" valueReference="89" description="Relative damping of the pitch mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="T_yaw" valueReference="90" description="Time constant of the linear yaw damping" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r_max" valueReference="91" description="Rudder limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.2617993877991494"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s_max" valueReference="92" description="Stern-plane limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.2617993877991494"/>
    </ScalarVariable>
    <ScalarVariable name="n_max" valueReference="93" description="Propeller speed limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" start="159.69762655748116"/>
    </ScalarVariable>
    <ScalarVariable name="T_delta" valueReference="94" description="Time constant of the fins&apos; servos" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="T_n" valueReference="95" description="Time constant of the propeller&apos;s motor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="D_prop" valueReference="96" description="Propeller diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.14"/>
    </ScalarVariable>
    <ScalarVariable name="t_prop" valueReference="97" description="Thrust deduction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="wake" valueReference="98" description="Advance speed over vehicle speed: Va = wake U" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.944"/>
    </ScalarVariable>
    <ScalarVariable name="Ja_max" valueReference="99" description="Advance ratio where thrust vanishes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.6632"/>
    </ScalarVariable>
    <ScalarVariable name="KT_0" valueReference="100" description="Thrust coefficient at advance ratio 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.4566"/>
    </ScalarVariable>
    <ScalarVariable name="KQ_0" valueReference="101" description="Torque coefficient at advance ratio 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.07"/>
    </ScalarVariable>
    <ScalarVariable name="KT_max" valueReference="102" description="Thrust coefficient at the largest advance ratio" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1798"/>
    </ScalarVariable>
    <ScalarVariable name="KQ_max" valueReference="103" description="Torque coefficient at the largest advance ratio" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0312"/>
    </ScalarVariable>
    <ScalarVariable name="current_speed" valueReference="104" description="Ocean current speed (0 to 3 m/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" max="3.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="current_direction" valueReference="105" description="Direction the current flows towards, from north, clockwise" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sensitivity_parameter" valueReference="106" description="A model parameter (e.g. Mds, alpha1): the outputs d_&lt;variable&gt;_d_parameter give the inverse solution&apos;s sensitivity to it (sensitivity models, dual numbers); empty = none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="d_delta_r_d_parameter" valueReference="107" description="Sensitivity of delta_r [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_delta_s_d_parameter" valueReference="108" description="Sensitivity of delta_s [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_n_d_parameter" valueReference="109" description="Sensitivity of n [rad/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_u_d_parameter" valueReference="110" description="Sensitivity of u [m/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_v_d_parameter" valueReference="111" description="Sensitivity of v [m/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_w_d_parameter" valueReference="112" description="Sensitivity of w [m/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_p_d_parameter" valueReference="113" description="Sensitivity of p [rad/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_q_d_parameter" valueReference="114" description="Sensitivity of q [rad/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_r_d_parameter" valueReference="115" description="Sensitivity of r [rad/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_x_d_parameter" valueReference="116" description="Sensitivity of x [m] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_y_d_parameter" valueReference="117" description="Sensitivity of y [m] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_z_d_parameter" valueReference="118" description="Sensitivity of z [m] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_phi_d_parameter" valueReference="119" description="Sensitivity of phi [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_theta_d_parameter" valueReference="120" description="Sensitivity of theta [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_psi_d_parameter" valueReference="121" description="Sensitivity of psi [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_delta_r_actual_d_parameter" valueReference="122" description="Sensitivity of delta_r_actual [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_delta_s_actual_d_parameter" valueReference="123" description="Sensitivity of delta_s_actual [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="d_n_actual_d_parameter" valueReference="124" description="Sensitivity of n_actual [rad/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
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
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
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
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
