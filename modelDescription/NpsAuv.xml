<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="NpsAuv" guid="{e3d28134-e902-fa0a-b887-c060cd198885}" description="NPS AUV II underwater vehicle: nonlinear 6-DOF forward model (Healey &amp; Lienard 1993, MSS npsauv.m, bilinear propulsion), fixed-step RK4" author="the invsim authors" version="0.1.0" copyright="Copyright (c) 2026 the invsim authors" license="MIT (documentation/LICENSE.txt)" generationTool="invsim 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="NpsAuv" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="NpsAuv" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
      <DisplayUnit name="rpm/s" factor="9.549296585513721"/>
    </Unit>
    <Unit name="N/s">
      <BaseUnit kg="1" m="1" s="-3"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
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
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m/rad">
      <BaseUnit m="1" rad="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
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
    <ScalarVariable name="u" valueReference="0" description="State: surge velocity; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="1" description="State: sway velocity; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="2" description="State: heave velocity; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p" valueReference="3" description="State: roll rate; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q" valueReference="4" description="State: pitch rate; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="5" description="State: yaw rate; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="6" description="State: North position; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="7" description="State: East position; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="8" description="State: Down position (positive down); its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="9" description="State: roll angle; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="10" description="State: pitch angle; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="11" description="State: yaw angle; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="shaft_torque" valueReference="12" description="Shaft torque the motor must supply: I_o dn/dt + 0.5 rho C_D n^2 R_disc^3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="shaft_power" valueReference="13" description="Shaft power: torque times n" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="thrust" valueReference="14" description="Propeller thrust" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r" valueReference="15" description="Rudder angle command (positive: turn to port)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s" valueReference="16" description="Stern plane angle command (negative: nose up)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bp" valueReference="17" description="Port bow plane angle command" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bs" valueReference="18" description="Starboard bow plane angle command" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="n" valueReference="19" description="Propeller speed command" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="B" valueReference="20" description="Buoyancy force (not clipped)" causality="input" variability="continuous">
      <Real unit="N" start="53400.0"/>
    </ScalarVariable>
    <ScalarVariable name="propulsion" valueReference="21" description="Propulsion model: bilinear (default) or original" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Propulsion" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="mass_matrix" valueReference="22" description="Inverse mass matrix: exact (default) or mss" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="MassMatrix" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r_max" valueReference="23" description="Amplitude limit of delta_r: |delta_r| &lt;= this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r_rate_max" valueReference="24" description="Rate limit of delta_r (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r_dead_zone" valueReference="25" description="Dead-zone half-width on the delta_r command (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s_max" valueReference="26" description="Amplitude limit of delta_s: |delta_s| &lt;= this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s_rate_max" valueReference="27" description="Rate limit of delta_s (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s_dead_zone" valueReference="28" description="Dead-zone half-width on the delta_s command (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bp_max" valueReference="29" description="Amplitude limit of delta_bp: |delta_bp| &lt;= this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bp_rate_max" valueReference="30" description="Rate limit of delta_bp (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bp_dead_zone" valueReference="31" description="Dead-zone half-width on the delta_bp command (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bs_max" valueReference="32" description="Amplitude limit of delta_bs: |delta_bs| &lt;= this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bs_rate_max" valueReference="33" description="Rate limit of delta_bs (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bs_dead_zone" valueReference="34" description="Dead-zone half-width on the delta_bs command (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="n_max" valueReference="35" description="Amplitude limit of n: |n| &lt;= this" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" start="157.07963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="n_rate_max" valueReference="36" description="Rate limit of n (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="rpm/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="n_dead_zone" valueReference="37" description="Dead-zone half-width on the n command (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="B_rate_max" valueReference="38" description="Rate limit of B (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="B_dead_zone" valueReference="39" description="Dead-zone half-width on the B command (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="step" valueReference="40" description="Internal fixed RK4 step; the internal grid is start + k step, and a communication step ending off it ends with a shorter step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="L" valueReference="41" description="Vehicle length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="5.3"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="42" description="Water density (MSS classic; current MSS uses 1025)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="43" description="Vehicle mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="5454.54"/>
    </ScalarVariable>
    <ScalarVariable name="W" valueReference="44" description="Vehicle weight (separate from m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" start="53400.0"/>
    </ScalarVariable>
    <ScalarVariable name="xG" valueReference="45" description="Centre of gravity, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="yG" valueReference="46" description="Centre of gravity, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zG" valueReference="47" description="Centre of gravity, z (positive down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.061"/>
    </ScalarVariable>
    <ScalarVariable name="xB" valueReference="48" description="Centre of buoyancy, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="yB" valueReference="49" description="Centre of buoyancy, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zB" valueReference="50" description="Centre of buoyancy, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ix" valueReference="51" description="Roll moment of inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="2038.0"/>
    </ScalarVariable>
    <ScalarVariable name="Iy" valueReference="52" description="Pitch moment of inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="13587.0"/>
    </ScalarVariable>
    <ScalarVariable name="Iz" valueReference="53" description="Yaw moment of inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="13587.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ixy" valueReference="54" description="Product of inertia xy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="-13.58"/>
    </ScalarVariable>
    <ScalarVariable name="Iyz" valueReference="55" description="Product of inertia yz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="-13.58"/>
    </ScalarVariable>
    <ScalarVariable name="Ixz" valueReference="56" description="Product of inertia xz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="-13.58"/>
    </ScalarVariable>
    <ScalarVariable name="Cd0" valueReference="57" description="Drag coefficient of the original propulsion model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.00385"/>
    </ScalarVariable>
    <ScalarVariable name="k_eta" valueReference="58" description="Propeller advance ratio constant: eta = k_eta n / u (original: u* = k_eta n)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/rad" min="0.0" start="0.012"/>
    </ScalarVariable>
    <ScalarVariable name="k_ct" valueReference="59" description="Thrust loading constant: C_t = k_ct L^2 |eta| eta / 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.008"/>
    </ScalarVariable>
    <ScalarVariable name="D" valueReference="60" description="Propeller diameter (bilinear model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="alpha1" valueReference="61" description="Bilinear thrust coefficient of |n| n: Tm = rho D^4 alpha1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.019"/>
    </ScalarVariable>
    <ScalarVariable name="alpha2" valueReference="62" description="Bilinear thrust coefficient of |n| u: Tnu = rho D^3 alpha2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.16"/>
    </ScalarVariable>
    <ScalarVariable name="eta_p" valueReference="63" description="Propeller efficiency: surge force = eta_p T (bilinear model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="C_D" valueReference="64" description="Propeller shaft torque coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="0.001369"/>
    </ScalarVariable>
    <ScalarVariable name="R_disc" valueReference="65" description="Propeller disc radius for the shaft load (assumed D/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="I_o" valueReference="66" description="Shaft and propeller rotational inertia (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="Xpp" valueReference="67" description="Surge coefficient Xpp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.007"/>
    </ScalarVariable>
    <ScalarVariable name="Xqq" valueReference="68" description="Surge coefficient Xqq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.015"/>
    </ScalarVariable>
    <ScalarVariable name="Xrr" valueReference="69" description="Surge coefficient Xrr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="Xpr" valueReference="70" description="Surge coefficient Xpr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.00075"/>
    </ScalarVariable>
    <ScalarVariable name="Xudot" valueReference="71" description="Surge added mass Xudot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0076"/>
    </ScalarVariable>
    <ScalarVariable name="Xwq" valueReference="72" description="Surge coefficient Xwq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.2"/>
    </ScalarVariable>
    <ScalarVariable name="Xvp" valueReference="73" description="Surge coefficient Xvp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.003"/>
    </ScalarVariable>
    <ScalarVariable name="Xvr" valueReference="74" description="Surge coefficient Xvr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="Xqds" valueReference="75" description="Surge coefficient Xqds" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="Xqdb2" valueReference="76" description="Surge coefficient Xqdb/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0013"/>
    </ScalarVariable>
    <ScalarVariable name="Xrdr" valueReference="77" description="Surge coefficient Xrdr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.001"/>
    </ScalarVariable>
    <ScalarVariable name="Xvv" valueReference="78" description="Surge coefficient Xvv" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.053"/>
    </ScalarVariable>
    <ScalarVariable name="Xww" valueReference="79" description="Surge coefficient Xww" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.17"/>
    </ScalarVariable>
    <ScalarVariable name="Xvdr" valueReference="80" description="Surge coefficient Xvdr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0017"/>
    </ScalarVariable>
    <ScalarVariable name="Xwds" valueReference="81" description="Surge coefficient Xwds" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.046"/>
    </ScalarVariable>
    <ScalarVariable name="Xwdb2" valueReference="82" description="Surge coefficient Xwdb/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="Xdsds" valueReference="83" description="Surge coefficient Xdsds" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.01"/>
    </ScalarVariable>
    <ScalarVariable name="Xdrdr" valueReference="84" description="Surge coefficient Xdrdr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.01"/>
    </ScalarVariable>
    <ScalarVariable name="Xqdsn" valueReference="85" description="Surge coefficient Xqdsn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="Xwdsn" valueReference="86" description="Surge coefficient Xwdsn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="Xdsdsn" valueReference="87" description="Surge coefficient Xdsdsn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0016"/>
    </ScalarVariable>
    <ScalarVariable name="Ypdot" valueReference="88" description="Sway added mass Ypdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.00012"/>
    </ScalarVariable>
    <ScalarVariable name="Yrdot" valueReference="89" description="Sway added mass Yrdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0012"/>
    </ScalarVariable>
    <ScalarVariable name="Ypq" valueReference="90" description="Sway coefficient Ypq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="Yqr" valueReference="91" description="Sway coefficient Yqr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0065"/>
    </ScalarVariable>
    <ScalarVariable name="Yvdot" valueReference="92" description="Sway added mass Yvdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.055"/>
    </ScalarVariable>
    <ScalarVariable name="Yp" valueReference="93" description="Sway coefficient Yp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.003"/>
    </ScalarVariable>
    <ScalarVariable name="Yr" valueReference="94" description="Sway coefficient Yr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="Yvq" valueReference="95" description="Sway coefficient Yvq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.024"/>
    </ScalarVariable>
    <ScalarVariable name="Ywp" valueReference="96" description="Sway coefficient Ywp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.23"/>
    </ScalarVariable>
    <ScalarVariable name="Ywr" valueReference="97" description="Sway coefficient Ywr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.019"/>
    </ScalarVariable>
    <ScalarVariable name="Yv" valueReference="98" description="Sway coefficient Yv" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Yvw" valueReference="99" description="Sway coefficient Yvw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.068"/>
    </ScalarVariable>
    <ScalarVariable name="Ydr" valueReference="100" description="Sway coefficient Ydr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.027"/>
    </ScalarVariable>
    <ScalarVariable name="Zqdot" valueReference="101" description="Heave added mass Zqdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0068"/>
    </ScalarVariable>
    <ScalarVariable name="Zpp" valueReference="102" description="Heave coefficient Zpp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.00013"/>
    </ScalarVariable>
    <ScalarVariable name="Zpr" valueReference="103" description="Heave coefficient Zpr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0067"/>
    </ScalarVariable>
    <ScalarVariable name="Zrr" valueReference="104" description="Heave coefficient Zrr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0074"/>
    </ScalarVariable>
    <ScalarVariable name="Zwdot" valueReference="105" description="Heave added mass Zwdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.24"/>
    </ScalarVariable>
    <ScalarVariable name="Zq" valueReference="106" description="Heave coefficient Zq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.14"/>
    </ScalarVariable>
    <ScalarVariable name="Zvp" valueReference="107" description="Heave coefficient Zvp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.048"/>
    </ScalarVariable>
    <ScalarVariable name="Zvr" valueReference="108" description="Heave coefficient Zvr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.045"/>
    </ScalarVariable>
    <ScalarVariable name="Zw" valueReference="109" description="Heave coefficient Zw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.3"/>
    </ScalarVariable>
    <ScalarVariable name="Zvv" valueReference="110" description="Heave coefficient Zvv" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.068"/>
    </ScalarVariable>
    <ScalarVariable name="Zds" valueReference="111" description="Heave coefficient Zds" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.073"/>
    </ScalarVariable>
    <ScalarVariable name="Zdb2" valueReference="112" description="Heave coefficient Zdb/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.013"/>
    </ScalarVariable>
    <ScalarVariable name="Zqn" valueReference="113" description="Heave coefficient Zqn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0029"/>
    </ScalarVariable>
    <ScalarVariable name="Zwn" valueReference="114" description="Heave coefficient Zwn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0051"/>
    </ScalarVariable>
    <ScalarVariable name="Zdsn" valueReference="115" description="Heave coefficient Zdsn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.01"/>
    </ScalarVariable>
    <ScalarVariable name="Kpdot" valueReference="116" description="Roll added inertia Kpdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.001"/>
    </ScalarVariable>
    <ScalarVariable name="Krdot" valueReference="117" description="Roll added inertia Krdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-3.4e-5"/>
    </ScalarVariable>
    <ScalarVariable name="Kpq" valueReference="118" description="Roll coefficient Kpq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-6.9e-5"/>
    </ScalarVariable>
    <ScalarVariable name="Kqr" valueReference="119" description="Roll coefficient Kqr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.017"/>
    </ScalarVariable>
    <ScalarVariable name="Kvdot" valueReference="120" description="Roll added inertia Kvdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.00012"/>
    </ScalarVariable>
    <ScalarVariable name="Kp" valueReference="121" description="Roll coefficient Kp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.011"/>
    </ScalarVariable>
    <ScalarVariable name="Kr" valueReference="122" description="Roll coefficient Kr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.00084"/>
    </ScalarVariable>
    <ScalarVariable name="Kvq" valueReference="123" description="Roll coefficient Kvq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0051"/>
    </ScalarVariable>
    <ScalarVariable name="Kwp" valueReference="124" description="Roll coefficient Kwp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.00013"/>
    </ScalarVariable>
    <ScalarVariable name="Kwr" valueReference="125" description="Roll coefficient Kwr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.014"/>
    </ScalarVariable>
    <ScalarVariable name="Kv" valueReference="126" description="Roll coefficient Kv" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0031"/>
    </ScalarVariable>
    <ScalarVariable name="Kvw" valueReference="127" description="Roll coefficient Kvw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.19"/>
    </ScalarVariable>
    <ScalarVariable name="Kdb2" valueReference="128" description="Roll coefficient Kdb/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kpn" valueReference="129" description="Roll coefficient Kpn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.00057"/>
    </ScalarVariable>
    <ScalarVariable name="Kprop" valueReference="130" description="Roll propeller torque coefficient Kprop (multiplies u^3, as MSS)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Mqdot" valueReference="131" description="Pitch added inertia Mqdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.017"/>
    </ScalarVariable>
    <ScalarVariable name="Mpp" valueReference="132" description="Pitch coefficient Mpp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="5.3e-5"/>
    </ScalarVariable>
    <ScalarVariable name="Mpr" valueReference="133" description="Pitch coefficient Mpr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="Mrr" valueReference="134" description="Pitch coefficient Mrr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0029"/>
    </ScalarVariable>
    <ScalarVariable name="Mwdot" valueReference="135" description="Pitch added inertia Mwdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0068"/>
    </ScalarVariable>
    <ScalarVariable name="Muq" valueReference="136" description="Pitch coefficient Muq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.068"/>
    </ScalarVariable>
    <ScalarVariable name="Mvp" valueReference="137" description="Pitch coefficient Mvp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0012"/>
    </ScalarVariable>
    <ScalarVariable name="Mvr" valueReference="138" description="Pitch coefficient Mvr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.017"/>
    </ScalarVariable>
    <ScalarVariable name="Muw" valueReference="139" description="Pitch coefficient Muw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Mvv" valueReference="140" description="Pitch coefficient Mvv" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.026"/>
    </ScalarVariable>
    <ScalarVariable name="Mds" valueReference="141" description="Pitch coefficient Mds" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.041"/>
    </ScalarVariable>
    <ScalarVariable name="Mdb2" valueReference="142" description="Pitch coefficient Mdb/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="Mqn" valueReference="143" description="Pitch coefficient Mqn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0016"/>
    </ScalarVariable>
    <ScalarVariable name="Mwn" valueReference="144" description="Pitch coefficient Mwn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0029"/>
    </ScalarVariable>
    <ScalarVariable name="Mdsn" valueReference="145" description="Pitch coefficient Mdsn" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0052"/>
    </ScalarVariable>
    <ScalarVariable name="Npdot" valueReference="146" description="Yaw added inertia Npdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-3.4e-5"/>
    </ScalarVariable>
    <ScalarVariable name="Nrdot" valueReference="147" description="Yaw added inertia Nrdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0034"/>
    </ScalarVariable>
    <ScalarVariable name="Npq" valueReference="148" description="Yaw coefficient Npq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.021"/>
    </ScalarVariable>
    <ScalarVariable name="Nqr" valueReference="149" description="Yaw coefficient Nqr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0027"/>
    </ScalarVariable>
    <ScalarVariable name="Nvdot" valueReference="150" description="Yaw added inertia Nvdot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0012"/>
    </ScalarVariable>
    <ScalarVariable name="Np" valueReference="151" description="Yaw coefficient Np" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.00084"/>
    </ScalarVariable>
    <ScalarVariable name="Nr" valueReference="152" description="Yaw coefficient Nr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.016"/>
    </ScalarVariable>
    <ScalarVariable name="Nvq" valueReference="153" description="Yaw coefficient Nvq" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.01"/>
    </ScalarVariable>
    <ScalarVariable name="Nwp" valueReference="154" description="Yaw coefficient Nwp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.017"/>
    </ScalarVariable>
    <ScalarVariable name="Nwr" valueReference="155" description="Yaw coefficient Nwr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0074"/>
    </ScalarVariable>
    <ScalarVariable name="Nv" valueReference="156" description="Yaw coefficient Nv" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.0074"/>
    </ScalarVariable>
    <ScalarVariable name="Nvw" valueReference="157" description="Yaw coefficient Nvw" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.027"/>
    </ScalarVariable>
    <ScalarVariable name="Ndr" valueReference="158" description="Yaw coefficient Ndr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-0.013"/>
    </ScalarVariable>
    <ScalarVariable name="Nprop" valueReference="159" description="Yaw propeller torque coefficient Nprop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="current_speed" valueReference="160" description="Ocean current speed (0 to 3 m/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" max="3.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="current_direction" valueReference="161" description="Direction the current flows towards, from north, clockwise" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="der(u)" valueReference="162" description="Time derivative of surge velocity (u)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(v)" valueReference="163" description="Time derivative of sway velocity (v)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="2"/>
    </ScalarVariable>
    <ScalarVariable name="der(w)" valueReference="164" description="Time derivative of heave velocity (w)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="3"/>
    </ScalarVariable>
    <ScalarVariable name="der(p)" valueReference="165" description="Time derivative of roll rate (p)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="4" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(q)" valueReference="166" description="Time derivative of pitch rate (q)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="5" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(r)" valueReference="167" description="Time derivative of yaw rate (r)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="6" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="168" description="Time derivative of North position (x)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="7"/>
    </ScalarVariable>
    <ScalarVariable name="der(y)" valueReference="169" description="Time derivative of East position (y)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="8"/>
    </ScalarVariable>
    <ScalarVariable name="der(z)" valueReference="170" description="Time derivative of Down position (positive down) (z)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="9"/>
    </ScalarVariable>
    <ScalarVariable name="der(phi)" valueReference="171" description="Time derivative of roll angle (phi)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="10" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(theta)" valueReference="172" description="Time derivative of pitch angle (theta)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="11" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(psi)" valueReference="173" description="Time derivative of yaw angle (psi)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="12" displayUnit="deg/s"/>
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
      <Unknown index="13" dependencies="20" dependenciesKind="dependent"/>
      <Unknown index="14" dependencies="20" dependenciesKind="dependent"/>
      <Unknown index="15" dependencies="20" dependenciesKind="dependent"/>
    </Outputs>
    <Derivatives>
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
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
