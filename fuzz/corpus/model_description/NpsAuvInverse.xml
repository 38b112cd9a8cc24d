<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="NpsAuvInverse" guid="{a118dfdb-1913-7d6c-f67a-36e85a90ddce}" description="Inverse simulation of the NPS AUV II by high-gain feedback (Murray-Smith): the actuator histories that fly a required manoeuvre, with actuator limits in the loop" generationTool="invsim 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="NpsAuvInverse" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="m"/>
    <Unit name="m/s"/>
    <Unit name="rad">
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="rad/s2"/>
    <Unit name="N"/>
    <Unit name="N.m"/>
    <Unit name="W"/>
    <Unit name="J"/>
    <Unit name="kg"/>
    <Unit name="kg/m3"/>
    <Unit name="kg.m2"/>
    <Unit name="m/rad"/>
    <Unit name="s"/>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="State">
      <Enumeration>
        <Item name="u" value="1" description="state u [m/s]"/>
        <Item name="v" value="2" description="state v [m/s]"/>
        <Item name="w" value="3" description="state w [m/s]"/>
        <Item name="p" value="4" description="state p [rad/s]"/>
        <Item name="q" value="5" description="state q [rad/s]"/>
        <Item name="r" value="6" description="state r [rad/s]"/>
        <Item name="x" value="7" description="state x [m]"/>
        <Item name="y" value="8" description="state y [m]"/>
        <Item name="z" value="9" description="state z [m]"/>
        <Item name="phi" value="10" description="state phi [rad]"/>
        <Item name="theta" value="11" description="state theta [rad]"/>
        <Item name="psi" value="12" description="state psi [rad]"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Actuator">
      <Enumeration>
        <Item name="delta_r" value="1" description="input delta_r [rad]"/>
        <Item name="delta_s" value="2" description="input delta_s [rad]"/>
        <Item name="delta_bp" value="3" description="input delta_bp [rad]"/>
        <Item name="delta_bs" value="4" description="input delta_bs [rad]"/>
        <Item name="n" value="5" description="input n [rad/s]"/>
        <Item name="B" value="6" description="input B [N]"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Propulsion">
      <Enumeration>
        <Item name="bilinear" value="1" description="Murray-Smith bilinear thrust (default)"/>
        <Item name="original" value="2" description="Healey &amp; Lienard / MSS propulsion"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="MassMatrix">
      <Enumeration>
        <Item name="exact" value="1" description="exact inverse of M_RB + M_A (default)"/>
        <Item name="mss" value="2" description="MSS classic hard-coded 4-digit inverse"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ProfileKind">
      <Enumeration>
        <Item name="constant" value="1" description="value"/>
        <Item name="ramp" value="2" description="value + rate (t - start) after start"/>
        <Item name="step" value="3" description="value + size after start"/>
        <Item name="bell" value="4" description="value + velocity-type bell (eq. 18): peak at start + duration/2"/>
        <Item name="smooth_step" value="5" description="value + position-type smooth step (eq. 17) of size over duration"/>
        <Item name="external" value="6" description="the input loopk_reference"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Discarded steps (a numerical fault: the cause and the last good time)"/>
    <Category name="logStatusError" description="Errors"/>
    <Category name="logAll" description="Everything, including each call"/>
    <Category name="logSaturation" description="An actuator reaching or leaving a limit"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="delta_r" valueReference="0" description="Inverse solution: the delta_r the manoeuvre needs (after the actuator limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s" valueReference="1" description="Inverse solution: the delta_s the manoeuvre needs (after the actuator limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bp" valueReference="2" description="Inverse solution: the delta_bp the manoeuvre needs (after the actuator limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bs" valueReference="3" description="Inverse solution: the delta_bs the manoeuvre needs (after the actuator limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="n" valueReference="4" description="Inverse solution: the n the manoeuvre needs (after the actuator limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="B" valueReference="5" description="Inverse solution: the B the manoeuvre needs (after the actuator limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="6" description="State u of the closed loops (starts at the closed-loop trim)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="7" description="State v of the closed loops (starts at the closed-loop trim)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="8" description="State w of the closed loops (starts at the closed-loop trim)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="p" valueReference="9" description="State p of the closed loops (starts at the closed-loop trim)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="q" valueReference="10" description="State q of the closed loops (starts at the closed-loop trim)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="11" description="State r of the closed loops (starts at the closed-loop trim)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="12" description="State x of the closed loops (starts at the closed-loop trim)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="13" description="State y of the closed loops (starts at the closed-loop trim)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="14" description="State z of the closed loops (starts at the closed-loop trim)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="15" description="State phi of the closed loops (starts at the closed-loop trim)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="16" description="State theta of the closed loops (starts at the closed-loop trim)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="17" description="State psi of the closed loops (starts at the closed-loop trim)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_target" valueReference="18" description="Loop 1: the required output now (in its output&apos;s SI unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_target" valueReference="19" description="Loop 2: the required output now (in its output&apos;s SI unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_target" valueReference="20" description="Loop 3: the required output now (in its output&apos;s SI unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop4_target" valueReference="21" description="Loop 4: the required output now (in its output&apos;s SI unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop5_target" valueReference="22" description="Loop 5: the required output now (in its output&apos;s SI unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop6_target" valueReference="23" description="Loop 6: the required output now (in its output&apos;s SI unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_error" valueReference="24" description="Loop 1: reference minus output" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_error" valueReference="25" description="Loop 2: reference minus output" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_error" valueReference="26" description="Loop 3: reference minus output" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop4_error" valueReference="27" description="Loop 4: reference minus output" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop5_error" valueReference="28" description="Loop 5: reference minus output" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop6_error" valueReference="29" description="Loop 6: reference minus output" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r_at_limit" valueReference="30" description="True while delta_r sits at its amplitude or rate limit" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="delta_s_at_limit" valueReference="31" description="True while delta_s sits at its amplitude or rate limit" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="delta_bp_at_limit" valueReference="32" description="True while delta_bp sits at its amplitude or rate limit" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="delta_bs_at_limit" valueReference="33" description="True while delta_bs sits at its amplitude or rate limit" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="n_at_limit" valueReference="34" description="True while n sits at its amplitude or rate limit" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="B_at_limit" valueReference="35" description="True while B sits at its amplitude or rate limit" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="shaft_torque" valueReference="36" description="Shaft torque the motor must supply" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="shaft_power" valueReference="37" description="Shaft power: torque times n" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="shaft_energy" valueReference="38" description="Shaft energy since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_reference" valueReference="39" description="Loop 1: external reference, used when loop1_kind = external (ramped within a step when its derivative is given)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_reference" valueReference="40" description="Loop 2: external reference, used when loop2_kind = external (ramped within a step when its derivative is given)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_reference" valueReference="41" description="Loop 3: external reference, used when loop3_kind = external (ramped within a step when its derivative is given)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop4_reference" valueReference="42" description="Loop 4: external reference, used when loop4_kind = external (ramped within a step when its derivative is given)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop5_reference" valueReference="43" description="Loop 5: external reference, used when loop5_kind = external (ramped within a step when its derivative is given)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop6_reference" valueReference="44" description="Loop 6: external reference, used when loop6_kind = external (ramped within a step when its derivative is given)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="case" valueReference="45" description="Built-in case giving every default: paper-4.1, paper-4.2, paper-4.3, paper-5.1a, paper-5.1b, paper-5.1-sweep, paper-5.2a, paper-5.2b, paper-5.3; explicit start values override it" causality="parameter" variability="fixed" initial="exact">
      <String start="paper-5.1a"/>
    </ScalarVariable>
    <ScalarVariable name="loop_count" valueReference="46" description="Number of loops in use (1..6)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_output" valueReference="47" description="Loop 1: the output it controls" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="State" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_actuator" valueReference="48" description="Loop 1: the actuator it drives" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Actuator" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_gain" valueReference="49" description="Loop 1: gain magnitude, SI (actuator unit per output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_sign" valueReference="50" description="Loop 1: 0 = sign from the control effectiveness; +1 or -1 overrides it" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_integral_gain" valueReference="51" description="Loop 1: integral gain (0 = proportional, the paper&apos;s method)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_kind" valueReference="52" description="Loop 1: reference profile kind (value plus one term)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ProfileKind" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_value" valueReference="53" description="Loop 1: Constant part of the reference (output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_start" valueReference="54" description="Loop 1: Start time of the profile term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_rate" valueReference="55" description="Loop 1: Ramp rate (output unit per second)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_size" valueReference="56" description="Loop 1: Step or smooth-step size (output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_peak" valueReference="57" description="Loop 1: Bell peak (output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_duration" valueReference="58" description="Loop 1: Bell or smooth-step duration Tm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_output" valueReference="59" description="Loop 2: the output it controls" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="State" start="12"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_actuator" valueReference="60" description="Loop 2: the actuator it drives" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Actuator" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_gain" valueReference="61" description="Loop 2: gain magnitude, SI (actuator unit per output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_sign" valueReference="62" description="Loop 2: 0 = sign from the control effectiveness; +1 or -1 overrides it" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_integral_gain" valueReference="63" description="Loop 2: integral gain (0 = proportional, the paper&apos;s method)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_kind" valueReference="64" description="Loop 2: reference profile kind (value plus one term)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ProfileKind" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_value" valueReference="65" description="Loop 2: Constant part of the reference (output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_start" valueReference="66" description="Loop 2: Start time of the profile term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_rate" valueReference="67" description="Loop 2: Ramp rate (output unit per second)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_size" valueReference="68" description="Loop 2: Step or smooth-step size (output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_peak" valueReference="69" description="Loop 2: Bell peak (output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_duration" valueReference="70" description="Loop 2: Bell or smooth-step duration Tm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_output" valueReference="71" description="Loop 3: the output it controls" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="State" start="11"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_actuator" valueReference="72" description="Loop 3: the actuator it drives" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Actuator" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_gain" valueReference="73" description="Loop 3: gain magnitude, SI (actuator unit per output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_sign" valueReference="74" description="Loop 3: 0 = sign from the control effectiveness; +1 or -1 overrides it" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_integral_gain" valueReference="75" description="Loop 3: integral gain (0 = proportional, the paper&apos;s method)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_kind" valueReference="76" description="Loop 3: reference profile kind (value plus one term)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ProfileKind" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_value" valueReference="77" description="Loop 3: Constant part of the reference (output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_start" valueReference="78" description="Loop 3: Start time of the profile term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_rate" valueReference="79" description="Loop 3: Ramp rate (output unit per second)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_size" valueReference="80" description="Loop 3: Step or smooth-step size (output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_peak" valueReference="81" description="Loop 3: Bell peak (output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_duration" valueReference="82" description="Loop 3: Bell or smooth-step duration Tm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="40.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop4_output" valueReference="83" description="Loop 4: the output it controls" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="State" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop4_actuator" valueReference="84" description="Loop 4: the actuator it drives" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Actuator" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="loop4_gain" valueReference="85" description="Loop 4: gain magnitude, SI (actuator unit per output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop4_sign" valueReference="86" description="Loop 4: 0 = sign from the control effectiveness; +1 or -1 overrides it" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="loop4_integral_gain" valueReference="87" description="Loop 4: integral gain (0 = proportional, the paper&apos;s method)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop4_kind" valueReference="88" description="Loop 4: reference profile kind (value plus one term)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ProfileKind" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop4_value" valueReference="89" description="Loop 4: Constant part of the reference (output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop4_start" valueReference="90" description="Loop 4: Start time of the profile term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop4_rate" valueReference="91" description="Loop 4: Ramp rate (output unit per second)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop4_size" valueReference="92" description="Loop 4: Step or smooth-step size (output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop4_peak" valueReference="93" description="Loop 4: Bell peak (output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop4_duration" valueReference="94" description="Loop 4: Bell or smooth-step duration Tm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop5_output" valueReference="95" description="Loop 5: the output it controls" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="State" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop5_actuator" valueReference="96" description="Loop 5: the actuator it drives" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Actuator" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="loop5_gain" valueReference="97" description="Loop 5: gain magnitude, SI (actuator unit per output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop5_sign" valueReference="98" description="Loop 5: 0 = sign from the control effectiveness; +1 or -1 overrides it" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="loop5_integral_gain" valueReference="99" description="Loop 5: integral gain (0 = proportional, the paper&apos;s method)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop5_kind" valueReference="100" description="Loop 5: reference profile kind (value plus one term)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ProfileKind" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop5_value" valueReference="101" description="Loop 5: Constant part of the reference (output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop5_start" valueReference="102" description="Loop 5: Start time of the profile term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop5_rate" valueReference="103" description="Loop 5: Ramp rate (output unit per second)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop5_size" valueReference="104" description="Loop 5: Step or smooth-step size (output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop5_peak" valueReference="105" description="Loop 5: Bell peak (output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop5_duration" valueReference="106" description="Loop 5: Bell or smooth-step duration Tm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop6_output" valueReference="107" description="Loop 6: the output it controls" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="State" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop6_actuator" valueReference="108" description="Loop 6: the actuator it drives" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Actuator" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="loop6_gain" valueReference="109" description="Loop 6: gain magnitude, SI (actuator unit per output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop6_sign" valueReference="110" description="Loop 6: 0 = sign from the control effectiveness; +1 or -1 overrides it" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="loop6_integral_gain" valueReference="111" description="Loop 6: integral gain (0 = proportional, the paper&apos;s method)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop6_kind" valueReference="112" description="Loop 6: reference profile kind (value plus one term)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ProfileKind" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop6_value" valueReference="113" description="Loop 6: Constant part of the reference (output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop6_start" valueReference="114" description="Loop 6: Start time of the profile term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop6_rate" valueReference="115" description="Loop 6: Ramp rate (output unit per second)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop6_size" valueReference="116" description="Loop 6: Step or smooth-step size (output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop6_peak" valueReference="117" description="Loop 6: Bell peak (output unit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loop6_duration" valueReference="118" description="Loop 6: Bell or smooth-step duration Tm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_u" valueReference="119" description="Initial u, applied when set explicitly (or given by the case); otherwise the closed-loop trim decides" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_v" valueReference="120" description="Initial v, applied when set explicitly (or given by the case); otherwise the closed-loop trim decides" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_w" valueReference="121" description="Initial w, applied when set explicitly (or given by the case); otherwise the closed-loop trim decides" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_p" valueReference="122" description="Initial p, applied when set explicitly (or given by the case); otherwise the closed-loop trim decides" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_q" valueReference="123" description="Initial q, applied when set explicitly (or given by the case); otherwise the closed-loop trim decides" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_r" valueReference="124" description="Initial r, applied when set explicitly (or given by the case); otherwise the closed-loop trim decides" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_x" valueReference="125" description="Initial x, applied when set explicitly (or given by the case); otherwise the closed-loop trim decides" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_y" valueReference="126" description="Initial y, applied when set explicitly (or given by the case); otherwise the closed-loop trim decides" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_z" valueReference="127" description="Initial z, applied when set explicitly (or given by the case); otherwise the closed-loop trim decides" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_phi" valueReference="128" description="Initial phi, applied when set explicitly (or given by the case); otherwise the closed-loop trim decides" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_theta" valueReference="129" description="Initial theta, applied when set explicitly (or given by the case); otherwise the closed-loop trim decides" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="initial_psi" valueReference="130" description="Initial psi, applied when set explicitly (or given by the case); otherwise the closed-loop trim decides" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion" valueReference="131" description="Propulsion model: bilinear (default) or original" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Propulsion" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="mass_matrix" valueReference="132" description="Inverse mass matrix: exact (default) or mss" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="MassMatrix" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r_max" valueReference="133" description="Amplitude limit of delta_r: |delta_r| &lt;= this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r_rate_max" valueReference="134" description="Rate limit of delta_r (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r_dead_zone" valueReference="135" description="Dead-zone half-width on the delta_r command (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s_max" valueReference="136" description="Amplitude limit of delta_s: |delta_s| &lt;= this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s_rate_max" valueReference="137" description="Rate limit of delta_s (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s_dead_zone" valueReference="138" description="Dead-zone half-width on the delta_s command (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bp_max" valueReference="139" description="Amplitude limit of delta_bp: |delta_bp| &lt;= this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bp_rate_max" valueReference="140" description="Rate limit of delta_bp (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bp_dead_zone" valueReference="141" description="Dead-zone half-width on the delta_bp command (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bs_max" valueReference="142" description="Amplitude limit of delta_bs: |delta_bs| &lt;= this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bs_rate_max" valueReference="143" description="Rate limit of delta_bs (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bs_dead_zone" valueReference="144" description="Dead-zone half-width on the delta_bs command (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="n_max" valueReference="145" description="Amplitude limit of n: |n| &lt;= this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="157.07963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="n_rate_max" valueReference="146" description="Rate limit of n (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="n_dead_zone" valueReference="147" description="Dead-zone half-width on the n command (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="B_rate_max" valueReference="148" description="Rate limit of B (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="B_dead_zone" valueReference="149" description="Dead-zone half-width on the B command (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="integration_step" valueReference="150" description="Internal fixed RK4 step; a communication step that is not a multiple ends with a short step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="L" valueReference="151" description="Vehicle length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="5.3"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="152" description="Water density (MSS classic; current MSS uses 1025)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="153" description="Vehicle mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="5454.54"/>
    </ScalarVariable>
    <ScalarVariable name="W" valueReference="154" description="Vehicle weight (separate from m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="53400.0"/>
    </ScalarVariable>
    <ScalarVariable name="xG" valueReference="155" description="Centre of gravity, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="yG" valueReference="156" description="Centre of gravity, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zG" valueReference="157" description="Centre of gravity, z (positive down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.061"/>
    </ScalarVariable>
    <ScalarVariable name="xB" valueReference="158" description="Centre of buoyancy, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="yB" valueReference="159" description="Centre of buoyancy, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zB" valueReference="160" description="Centre of buoyancy, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ix" valueReference="161" description="Roll moment of inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="2038.0"/>
    </ScalarVariable>
    <ScalarVariable name="Iy" valueReference="162" description="Pitch moment of inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="13587.0"/>
    </ScalarVariable>
    <ScalarVariable name="Iz" valueReference="163" description="Yaw moment of inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="13587.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ixy" valueReference="164" description="Product of inertia xy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="-13.58"/>
    </ScalarVariable>
    <ScalarVariable name="Iyz" valueReference="165" description="Product of inertia yz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="-13.58"/>
    </ScalarVariable>
    <ScalarVariable name="Ixz" valueReference="166" description="Product of inertia xz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="-13.58"/>
    </ScalarVariable>
    <ScalarVariable name="Cd0" valueReference="167" description="Drag coefficient of the original propulsion model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.00385"/>
    </ScalarVariable>
    <ScalarVariable name="k_eta" valueReference="168" description="Propeller advance ratio constant: eta = k_eta n / u (original: u* = k_eta n)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/rad" start="0.012"/>
    </ScalarVariable>
    <ScalarVariable name="k_ct" valueReference="169" description="Thrust loading constant: C_t = k_ct L^2 |eta| eta / 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.008"/>
    </ScalarVariable>
    <ScalarVariable name="D" valueReference="170" description="Propeller diameter (bilinear model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="alpha1" valueReference="171" description="Bilinear thrust coefficient of |n| n: Tm = rho D^4 alpha1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.019"/>
    </ScalarVariable>
    <ScalarVariable name="alpha2" valueReference="172" description="Bilinear thrust coefficient of |n| u: Tnu = rho D^3 alpha2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.16"/>
    </ScalarVariable>
    <ScalarVariable name="eta_p" valueReference="173" description="Propeller efficiency: surge force = eta_p T (bilinear model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="C_D" valueReference="174" description="Propeller shaft torque coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.001369"/>
    </ScalarVariable>
    <ScalarVariable name="R_disc" valueReference="175" description="Propeller disc radius for the shaft load (assumed D/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="I_o" valueReference="176" description="Shaft and propeller rotational inertia (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="Xpp" valueReference="177" description="Surge coefficient Xpp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.007"/>
    </ScalarVariable>
    <ScalarVariable name="Xqq" valueReference="178" description="Surge coefficient Xqq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.015"/>
    </ScalarVariable>
    <ScalarVariable name="Xrr" valueReference="179" description="Surge coefficient Xrr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="Xpr" valueReference="180" description="Surge coefficient Xpr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.00075"/>
    </ScalarVariable>
    <ScalarVariable name="Xudot" valueReference="181" description="Surge added mass Xudot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0076"/>
    </ScalarVariable>
    <ScalarVariable name="Xwq" valueReference="182" description="Surge coefficient Xwq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.2"/>
    </ScalarVariable>
    <ScalarVariable name="Xvp" valueReference="183" description="Surge coefficient Xvp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.003"/>
    </ScalarVariable>
    <ScalarVariable name="Xvr" valueReference="184" description="Surge coefficient Xvr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="Xqds" valueReference="185" description="Surge coefficient Xqds" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="Xqdb2" valueReference="186" description="Surge coefficient Xqdb/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0013"/>
    </ScalarVariable>
    <ScalarVariable name="Xrdr" valueReference="187" description="Surge coefficient Xrdr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.001"/>
    </ScalarVariable>
    <ScalarVariable name="Xvv" valueReference="188" description="Surge coefficient Xvv" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.053"/>
    </ScalarVariable>
    <ScalarVariable name="Xww" valueReference="189" description="Surge coefficient Xww" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.17"/>
    </ScalarVariable>
    <ScalarVariable name="Xvdr" valueReference="190" description="Surge coefficient Xvdr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0017"/>
    </ScalarVariable>
    <ScalarVariable name="Xwds" valueReference="191" description="Surge coefficient Xwds" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.046"/>
    </ScalarVariable>
    <ScalarVariable name="Xwdb2" valueReference="192" description="Surge coefficient Xwdb/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="Xdsds" valueReference="193" description="Surge coefficient Xdsds" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.01"/>
    </ScalarVariable>
    <ScalarVariable name="Xdrdr" valueReference="194" description="Surge coefficient Xdrdr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.01"/>
    </ScalarVariable>
    <ScalarVariable name="Xqdsn" valueReference="195" description="Surge coefficient Xqdsn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="Xwdsn" valueReference="196" description="Surge coefficient Xwdsn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="Xdsdsn" valueReference="197" description="Surge coefficient Xdsdsn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0016"/>
    </ScalarVariable>
    <ScalarVariable name="Ypdot" valueReference="198" description="Sway added mass Ypdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.00012"/>
    </ScalarVariable>
    <ScalarVariable name="Yrdot" valueReference="199" description="Sway added mass Yrdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0012"/>
    </ScalarVariable>
    <ScalarVariable name="Ypq" valueReference="200" description="Sway coefficient Ypq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="Yqr" valueReference="201" description="Sway coefficient Yqr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0065"/>
    </ScalarVariable>
    <ScalarVariable name="Yvdot" valueReference="202" description="Sway added mass Yvdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.055"/>
    </ScalarVariable>
    <ScalarVariable name="Yp" valueReference="203" description="Sway coefficient Yp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.003"/>
    </ScalarVariable>
    <ScalarVariable name="Yr" valueReference="204" description="Sway coefficient Yr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="Yvq" valueReference="205" description="Sway coefficient Yvq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.024"/>
    </ScalarVariable>
    <ScalarVariable name="Ywp" valueReference="206" description="Sway coefficient Ywp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.23"/>
    </ScalarVariable>
    <ScalarVariable name="Ywr" valueReference="207" description="Sway coefficient Ywr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.019"/>
    </ScalarVariable>
    <ScalarVariable name="Yv" valueReference="208" description="Sway coefficient Yv" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Yvw" valueReference="209" description="Sway coefficient Yvw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.068"/>
    </ScalarVariable>
    <ScalarVariable name="Ydr" valueReference="210" description="Sway coefficient Ydr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.027"/>
    </ScalarVariable>
    <ScalarVariable name="Zqdot" valueReference="211" description="Heave added mass Zqdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0068"/>
    </ScalarVariable>
    <ScalarVariable name="Zpp" valueReference="212" description="Heave coefficient Zpp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.00013"/>
    </ScalarVariable>
    <ScalarVariable name="Zpr" valueReference="213" description="Heave coefficient Zpr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0067"/>
    </ScalarVariable>
    <ScalarVariable name="Zrr" valueReference="214" description="Heave coefficient Zrr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0074"/>
    </ScalarVariable>
    <ScalarVariable name="Zwdot" valueReference="215" description="Heave added mass Zwdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.24"/>
    </ScalarVariable>
    <ScalarVariable name="Zq" valueReference="216" description="Heave coefficient Zq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.14"/>
    </ScalarVariable>
    <ScalarVariable name="Zvp" valueReference="217" description="Heave coefficient Zvp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.048"/>
    </ScalarVariable>
    <ScalarVariable name="Zvr" valueReference="218" description="Heave coefficient Zvr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.045"/>
    </ScalarVariable>
    <ScalarVariable name="Zw" valueReference="219" description="Heave coefficient Zw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.3"/>
    </ScalarVariable>
    <ScalarVariable name="Zvv" valueReference="220" description="Heave coefficient Zvv" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.068"/>
    </ScalarVariable>
    <ScalarVariable name="Zds" valueReference="221" description="Heave coefficient Zds" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.073"/>
    </ScalarVariable>
    <ScalarVariable name="Zdb2" valueReference="222" description="Heave coefficient Zdb/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.013"/>
    </ScalarVariable>
    <ScalarVariable name="Zqn" valueReference="223" description="Heave coefficient Zqn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0029"/>
    </ScalarVariable>
    <ScalarVariable name="Zwn" valueReference="224" description="Heave coefficient Zwn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0051"/>
    </ScalarVariable>
    <ScalarVariable name="Zdsn" valueReference="225" description="Heave coefficient Zdsn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.01"/>
    </ScalarVariable>
    <ScalarVariable name="Kpdot" valueReference="226" description="Roll added inertia Kpdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.001"/>
    </ScalarVariable>
    <ScalarVariable name="Krdot" valueReference="227" description="Roll added inertia Krdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-3.4e-5"/>
    </ScalarVariable>
    <ScalarVariable name="Kpq" valueReference="228" description="Roll coefficient Kpq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-6.9e-5"/>
    </ScalarVariable>
    <ScalarVariable name="Kqr" valueReference="229" description="Roll coefficient Kqr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.017"/>
    </ScalarVariable>
    <ScalarVariable name="Kvdot" valueReference="230" description="Roll added inertia Kvdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.00012"/>
    </ScalarVariable>
    <ScalarVariable name="Kp" valueReference="231" description="Roll coefficient Kp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.011"/>
    </ScalarVariable>
    <ScalarVariable name="Kr" valueReference="232" description="Roll coefficient Kr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.00084"/>
    </ScalarVariable>
    <ScalarVariable name="Kvq" valueReference="233" description="Roll coefficient Kvq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0051"/>
    </ScalarVariable>
    <ScalarVariable name="Kwp" valueReference="234" description="Roll coefficient Kwp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.00013"/>
    </ScalarVariable>
    <ScalarVariable name="Kwr" valueReference="235" description="Roll coefficient Kwr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.014"/>
    </ScalarVariable>
    <ScalarVariable name="Kv" valueReference="236" description="Roll coefficient Kv" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0031"/>
    </ScalarVariable>
    <ScalarVariable name="Kvw" valueReference="237" description="Roll coefficient Kvw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.19"/>
    </ScalarVariable>
    <ScalarVariable name="Kdb2" valueReference="238" description="Roll coefficient Kdb/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kpn" valueReference="239" description="Roll coefficient Kpn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.00057"/>
    </ScalarVariable>
    <ScalarVariable name="Kprop" valueReference="240" description="Roll propeller torque coefficient Kprop (multiplies u^3, as MSS)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Mqdot" valueReference="241" description="Pitch added inertia Mqdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.017"/>
    </ScalarVariable>
    <ScalarVariable name="Mpp" valueReference="242" description="Pitch coefficient Mpp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="5.3e-5"/>
    </ScalarVariable>
    <ScalarVariable name="Mpr" valueReference="243" description="Pitch coefficient Mpr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="Mrr" valueReference="244" description="Pitch coefficient Mrr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0029"/>
    </ScalarVariable>
    <ScalarVariable name="Mwdot" valueReference="245" description="Pitch added inertia Mwdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0068"/>
    </ScalarVariable>
    <ScalarVariable name="Muq" valueReference="246" description="Pitch coefficient Muq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.068"/>
    </ScalarVariable>
    <ScalarVariable name="Mvp" valueReference="247" description="Pitch coefficient Mvp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0012"/>
    </ScalarVariable>
    <ScalarVariable name="Mvr" valueReference="248" description="Pitch coefficient Mvr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.017"/>
    </ScalarVariable>
    <ScalarVariable name="Muw" valueReference="249" description="Pitch coefficient Muw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Mvv" valueReference="250" description="Pitch coefficient Mvv" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.026"/>
    </ScalarVariable>
    <ScalarVariable name="Mds" valueReference="251" description="Pitch coefficient Mds" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.041"/>
    </ScalarVariable>
    <ScalarVariable name="Mdb2" valueReference="252" description="Pitch coefficient Mdb/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="Mqn" valueReference="253" description="Pitch coefficient Mqn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0016"/>
    </ScalarVariable>
    <ScalarVariable name="Mwn" valueReference="254" description="Pitch coefficient Mwn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0029"/>
    </ScalarVariable>
    <ScalarVariable name="Mdsn" valueReference="255" description="Pitch coefficient Mdsn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0052"/>
    </ScalarVariable>
    <ScalarVariable name="Npdot" valueReference="256" description="Yaw added inertia Npdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-3.4e-5"/>
    </ScalarVariable>
    <ScalarVariable name="Nrdot" valueReference="257" description="Yaw added inertia Nrdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0034"/>
    </ScalarVariable>
    <ScalarVariable name="Npq" valueReference="258" description="Yaw coefficient Npq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.021"/>
    </ScalarVariable>
    <ScalarVariable name="Nqr" valueReference="259" description="Yaw coefficient Nqr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0027"/>
    </ScalarVariable>
    <ScalarVariable name="Nvdot" valueReference="260" description="Yaw added inertia Nvdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0012"/>
    </ScalarVariable>
    <ScalarVariable name="Np" valueReference="261" description="Yaw coefficient Np" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.00084"/>
    </ScalarVariable>
    <ScalarVariable name="Nr" valueReference="262" description="Yaw coefficient Nr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.016"/>
    </ScalarVariable>
    <ScalarVariable name="Nvq" valueReference="263" description="Yaw coefficient Nvq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.01"/>
    </ScalarVariable>
    <ScalarVariable name="Nwp" valueReference="264" description="Yaw coefficient Nwp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.017"/>
    </ScalarVariable>
    <ScalarVariable name="Nwr" valueReference="265" description="Yaw coefficient Nwr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0074"/>
    </ScalarVariable>
    <ScalarVariable name="Nv" valueReference="266" description="Yaw coefficient Nv" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0074"/>
    </ScalarVariable>
    <ScalarVariable name="Nvw" valueReference="267" description="Yaw coefficient Nvw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.027"/>
    </ScalarVariable>
    <ScalarVariable name="Ndr" valueReference="268" description="Yaw coefficient Ndr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.013"/>
    </ScalarVariable>
    <ScalarVariable name="Nprop" valueReference="269" description="Yaw propeller torque coefficient Nprop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sensitivity_parameter" valueReference="270" description="A model parameter (e.g. Mds, alpha1): the outputs d_&lt;variable&gt;_d_parameter give the inverse solution&apos;s sensitivity to it (sensitivity models, dual numbers); empty = none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="d_delta_r_d_parameter" valueReference="271" description="Sensitivity of delta_r [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="d_delta_s_d_parameter" valueReference="272" description="Sensitivity of delta_s [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="d_delta_bp_d_parameter" valueReference="273" description="Sensitivity of delta_bp [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="d_delta_bs_d_parameter" valueReference="274" description="Sensitivity of delta_bs [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="d_n_d_parameter" valueReference="275" description="Sensitivity of n [rad/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="d_B_d_parameter" valueReference="276" description="Sensitivity of B [N] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="d_u_d_parameter" valueReference="277" description="Sensitivity of u [m/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="d_v_d_parameter" valueReference="278" description="Sensitivity of v [m/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="d_w_d_parameter" valueReference="279" description="Sensitivity of w [m/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="d_p_d_parameter" valueReference="280" description="Sensitivity of p [rad/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="d_q_d_parameter" valueReference="281" description="Sensitivity of q [rad/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="d_r_d_parameter" valueReference="282" description="Sensitivity of r [rad/s] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="d_x_d_parameter" valueReference="283" description="Sensitivity of x [m] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="d_y_d_parameter" valueReference="284" description="Sensitivity of y [m] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="d_z_d_parameter" valueReference="285" description="Sensitivity of z [m] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="d_phi_d_parameter" valueReference="286" description="Sensitivity of phi [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="d_theta_d_parameter" valueReference="287" description="Sensitivity of theta [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="d_psi_d_parameter" valueReference="288" description="Sensitivity of psi [rad] to sensitivity_parameter (per its unit)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="summary_interval" valueReference="289" description="Sampling interval of the running figures (a multiple of integration_step; the CLI&apos;s output interval)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="rise" valueReference="290" description="Running figure: z(0) minus the least z sampled so far (how far the vehicle rose)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="max_abs_y" valueReference="291" description="Running figure: the largest |y| sampled so far (lateral displacement)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="loop1_max_error" valueReference="292" description="Running figure: the largest |loop1_error| sampled so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop2_max_error" valueReference="293" description="Running figure: the largest |loop2_error| sampled so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop3_max_error" valueReference="294" description="Running figure: the largest |loop3_error| sampled so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop4_max_error" valueReference="295" description="Running figure: the largest |loop4_error| sampled so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop5_max_error" valueReference="296" description="Running figure: the largest |loop5_error| sampled so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="loop6_max_error" valueReference="297" description="Running figure: the largest |loop6_error| sampled so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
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
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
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
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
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
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
