<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="NpsAuv" instantiationToken="{e3d28134-e902-fa0a-b887-c060cd198885}" description="NPS AUV II underwater vehicle: nonlinear 6-DOF forward model (Healey &amp; Lienard 1993, MSS npsauv.m, bilinear propulsion), fixed-step RK4" author="the invsim authors" version="0.1.0" copyright="Copyright (c) 2026 the invsim authors" license="MIT (documentation/LICENSE.txt)" generationTool="invsim 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="NpsAuv" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="NpsAuv" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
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
    <Float64Type name="Velocity" quantity="Velocity" unit="m/s"/>
    <Float64Type name="AngularVelocity.deg/s" quantity="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="Length" quantity="Length" unit="m"/>
    <Float64Type name="Angle.deg" quantity="Angle" unit="rad" displayUnit="deg"/>
    <Float64Type name="Torque" quantity="Torque" unit="N.m"/>
    <Float64Type name="Power" quantity="Power" unit="W"/>
    <Float64Type name="Force" quantity="Force" unit="N"/>
    <Float64Type name="AngularVelocity.rpm" quantity="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    <Float64Type name="AngularAcceleration.rpm/s" quantity="AngularAcceleration" unit="rad/s2" displayUnit="rpm/s"/>
    <Float64Type name="ForceRate" quantity="ForceRate" unit="N/s"/>
    <Float64Type name="Time" quantity="Time" unit="s"/>
    <Float64Type name="Density" quantity="Density" unit="kg/m3"/>
    <Float64Type name="Mass" quantity="Mass" unit="kg"/>
    <Float64Type name="MomentOfInertia" quantity="MomentOfInertia" unit="kg.m2"/>
    <Float64Type name="Dimensionless" quantity="Dimensionless" unit="1"/>
    <Float64Type name="m/rad" unit="m/rad"/>
    <Float64Type name="Acceleration" quantity="Acceleration" unit="m/s2"/>
    <Float64Type name="AngularAcceleration.deg/s2" quantity="AngularAcceleration" unit="rad/s2" displayUnit="deg/s2"/>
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
    <Float64 name="u" valueReference="0" description="State: surge velocity; its start value is the initial state" causality="output" variability="continuous" initial="exact" intermediateUpdate="true" declaredType="Velocity" start="0.0"/>
    <Float64 name="v" valueReference="1" description="State: sway velocity; its start value is the initial state" causality="output" variability="continuous" initial="exact" intermediateUpdate="true" declaredType="Velocity" start="0.0"/>
    <Float64 name="w" valueReference="2" description="State: heave velocity; its start value is the initial state" causality="output" variability="continuous" initial="exact" intermediateUpdate="true" declaredType="Velocity" start="0.0"/>
    <Float64 name="p" valueReference="3" description="State: roll rate; its start value is the initial state" causality="output" variability="continuous" initial="exact" intermediateUpdate="true" declaredType="AngularVelocity.deg/s" start="0.0"/>
    <Float64 name="q" valueReference="4" description="State: pitch rate; its start value is the initial state" causality="output" variability="continuous" initial="exact" intermediateUpdate="true" declaredType="AngularVelocity.deg/s" start="0.0"/>
    <Float64 name="r" valueReference="5" description="State: yaw rate; its start value is the initial state" causality="output" variability="continuous" initial="exact" intermediateUpdate="true" declaredType="AngularVelocity.deg/s" start="0.0"/>
    <Float64 name="x" valueReference="6" description="State: North position; its start value is the initial state" causality="output" variability="continuous" initial="exact" intermediateUpdate="true" declaredType="Length" start="0.0"/>
    <Float64 name="y" valueReference="7" description="State: East position; its start value is the initial state" causality="output" variability="continuous" initial="exact" intermediateUpdate="true" declaredType="Length" start="0.0"/>
    <Float64 name="z" valueReference="8" description="State: Down position (positive down); its start value is the initial state" causality="output" variability="continuous" initial="exact" intermediateUpdate="true" declaredType="Length" start="0.0"/>
    <Float64 name="phi" valueReference="9" description="State: roll angle; its start value is the initial state" causality="output" variability="continuous" initial="exact" intermediateUpdate="true" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="theta" valueReference="10" description="State: pitch angle; its start value is the initial state" causality="output" variability="continuous" initial="exact" intermediateUpdate="true" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="psi" valueReference="11" description="State: yaw angle; its start value is the initial state" causality="output" variability="continuous" initial="exact" intermediateUpdate="true" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="shaft_torque" valueReference="12" description="Shaft torque the motor must supply: I_o dn/dt + 0.5 rho C_D n^2 R_disc^3" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="shaft_power" valueReference="13" description="Shaft power: torque times n" causality="output" variability="continuous" initial="calculated" declaredType="Power"/>
    <Float64 name="thrust" valueReference="14" description="Propeller thrust" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="delta_r" valueReference="15" description="Rudder angle command (positive: turn to port)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="delta_s" valueReference="16" description="Stern plane angle command (negative: nose up)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="delta_bp" valueReference="17" description="Port bow plane angle command" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="delta_bs" valueReference="18" description="Starboard bow plane angle command" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="n" valueReference="19" description="Propeller speed command" causality="input" variability="continuous" intermediateUpdate="true" declaredType="AngularVelocity.rpm" start="0.0"/>
    <Float64 name="B" valueReference="20" description="Buoyancy force (not clipped)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Force" start="53400.0"/>
    <Enumeration name="propulsion" valueReference="21" description="Propulsion model: bilinear (default) or original" causality="parameter" variability="fixed" initial="exact" declaredType="Propulsion" start="1"/>
    <Enumeration name="mass_matrix" valueReference="22" description="Inverse mass matrix: exact (default) or mss" causality="parameter" variability="fixed" initial="exact" declaredType="MassMatrix" start="1"/>
    <Float64 name="delta_r_max" valueReference="23" description="Amplitude limit of delta_r: |delta_r| &lt;= this" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.3490658503988659"/>
    <Float64 name="delta_r_rate_max" valueReference="24" description="Rate limit of delta_r (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.deg/s" min="0.0" start="0.0"/>
    <Float64 name="delta_r_dead_zone" valueReference="25" description="Dead-zone half-width on the delta_r command (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.0"/>
    <Float64 name="delta_s_max" valueReference="26" description="Amplitude limit of delta_s: |delta_s| &lt;= this" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.3490658503988659"/>
    <Float64 name="delta_s_rate_max" valueReference="27" description="Rate limit of delta_s (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.deg/s" min="0.0" start="0.0"/>
    <Float64 name="delta_s_dead_zone" valueReference="28" description="Dead-zone half-width on the delta_s command (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.0"/>
    <Float64 name="delta_bp_max" valueReference="29" description="Amplitude limit of delta_bp: |delta_bp| &lt;= this" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.3490658503988659"/>
    <Float64 name="delta_bp_rate_max" valueReference="30" description="Rate limit of delta_bp (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.deg/s" min="0.0" start="0.0"/>
    <Float64 name="delta_bp_dead_zone" valueReference="31" description="Dead-zone half-width on the delta_bp command (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.0"/>
    <Float64 name="delta_bs_max" valueReference="32" description="Amplitude limit of delta_bs: |delta_bs| &lt;= this" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.3490658503988659"/>
    <Float64 name="delta_bs_rate_max" valueReference="33" description="Rate limit of delta_bs (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.deg/s" min="0.0" start="0.0"/>
    <Float64 name="delta_bs_dead_zone" valueReference="34" description="Dead-zone half-width on the delta_bs command (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.0"/>
    <Float64 name="n_max" valueReference="35" description="Amplitude limit of n: |n| &lt;= this" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.rpm" min="0.0" start="157.07963267948966"/>
    <Float64 name="n_rate_max" valueReference="36" description="Rate limit of n (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularAcceleration.rpm/s" min="0.0" start="0.0"/>
    <Float64 name="n_dead_zone" valueReference="37" description="Dead-zone half-width on the n command (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.rpm" min="0.0" start="0.0"/>
    <Float64 name="B_rate_max" valueReference="38" description="Rate limit of B (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="ForceRate" min="0.0" start="0.0"/>
    <Float64 name="B_dead_zone" valueReference="39" description="Dead-zone half-width on the B command (0 = none)" causality="parameter" variability="fixed" initial="exact" declaredType="Force" min="0.0" start="0.0"/>
    <Float64 name="step" valueReference="40" description="Internal fixed RK4 step; the internal grid is start + k step, and a communication step ending off it ends with a shorter step" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="0.01"/>
    <Float64 name="L" valueReference="41" description="Vehicle length" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.0" start="5.3"/>
    <Float64 name="rho" valueReference="42" description="Water density (MSS classic; current MSS uses 1025)" causality="parameter" variability="fixed" initial="exact" declaredType="Density" min="0.0" start="1000.0"/>
    <Float64 name="m" valueReference="43" description="Vehicle mass" causality="parameter" variability="fixed" initial="exact" declaredType="Mass" min="0.0" start="5454.54"/>
    <Float64 name="W" valueReference="44" description="Vehicle weight (separate from m)" causality="parameter" variability="fixed" initial="exact" declaredType="Force" min="0.0" start="53400.0"/>
    <Float64 name="xG" valueReference="45" description="Centre of gravity, x" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="yG" valueReference="46" description="Centre of gravity, y" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="zG" valueReference="47" description="Centre of gravity, z (positive down)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.061"/>
    <Float64 name="xB" valueReference="48" description="Centre of buoyancy, x" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="yB" valueReference="49" description="Centre of buoyancy, y" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="zB" valueReference="50" description="Centre of buoyancy, z" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="Ix" valueReference="51" description="Roll moment of inertia" causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" min="0.0" start="2038.0"/>
    <Float64 name="Iy" valueReference="52" description="Pitch moment of inertia" causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" min="0.0" start="13587.0"/>
    <Float64 name="Iz" valueReference="53" description="Yaw moment of inertia" causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" min="0.0" start="13587.0"/>
    <Float64 name="Ixy" valueReference="54" description="Product of inertia xy" causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" start="-13.58"/>
    <Float64 name="Iyz" valueReference="55" description="Product of inertia yz" causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" start="-13.58"/>
    <Float64 name="Ixz" valueReference="56" description="Product of inertia xz" causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" start="-13.58"/>
    <Float64 name="Cd0" valueReference="57" description="Drag coefficient of the original propulsion model" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.00385"/>
    <Float64 name="k_eta" valueReference="58" description="Propeller advance ratio constant: eta = k_eta n / u (original: u* = k_eta n)" causality="parameter" variability="fixed" initial="exact" declaredType="m/rad" min="0.0" start="0.012"/>
    <Float64 name="k_ct" valueReference="59" description="Thrust loading constant: C_t = k_ct L^2 |eta| eta / 2" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.008"/>
    <Float64 name="D" valueReference="60" description="Propeller diameter (bilinear model)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.0" start="0.3"/>
    <Float64 name="alpha1" valueReference="61" description="Bilinear thrust coefficient of |n| n: Tm = rho D^4 alpha1" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.019"/>
    <Float64 name="alpha2" valueReference="62" description="Bilinear thrust coefficient of |n| u: Tnu = rho D^3 alpha2" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.16"/>
    <Float64 name="eta_p" valueReference="63" description="Propeller efficiency: surge force = eta_p T (bilinear model)" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" start="0.7"/>
    <Float64 name="C_D" valueReference="64" description="Propeller shaft torque coefficient" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" start="0.001369"/>
    <Float64 name="R_disc" valueReference="65" description="Propeller disc radius for the shaft load (assumed D/2)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.0" start="0.15"/>
    <Float64 name="I_o" valueReference="66" description="Shaft and propeller rotational inertia (assumed)" causality="parameter" variability="fixed" initial="exact" declaredType="MomentOfInertia" min="0.0" start="0.05"/>
    <Float64 name="Xpp" valueReference="67" description="Surge coefficient Xpp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.007"/>
    <Float64 name="Xqq" valueReference="68" description="Surge coefficient Xqq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.015"/>
    <Float64 name="Xrr" valueReference="69" description="Surge coefficient Xrr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.004"/>
    <Float64 name="Xpr" valueReference="70" description="Surge coefficient Xpr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.00075"/>
    <Float64 name="Xudot" valueReference="71" description="Surge added mass Xudot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0076"/>
    <Float64 name="Xwq" valueReference="72" description="Surge coefficient Xwq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.2"/>
    <Float64 name="Xvp" valueReference="73" description="Surge coefficient Xvp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.003"/>
    <Float64 name="Xvr" valueReference="74" description="Surge coefficient Xvr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.02"/>
    <Float64 name="Xqds" valueReference="75" description="Surge coefficient Xqds" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.025"/>
    <Float64 name="Xqdb2" valueReference="76" description="Surge coefficient Xqdb/2" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0013"/>
    <Float64 name="Xrdr" valueReference="77" description="Surge coefficient Xrdr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.001"/>
    <Float64 name="Xvv" valueReference="78" description="Surge coefficient Xvv" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.053"/>
    <Float64 name="Xww" valueReference="79" description="Surge coefficient Xww" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.17"/>
    <Float64 name="Xvdr" valueReference="80" description="Surge coefficient Xvdr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0017"/>
    <Float64 name="Xwds" valueReference="81" description="Surge coefficient Xwds" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.046"/>
    <Float64 name="Xwdb2" valueReference="82" description="Surge coefficient Xwdb/2" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.005"/>
    <Float64 name="Xdsds" valueReference="83" description="Surge coefficient Xdsds" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.01"/>
    <Float64 name="Xdrdr" valueReference="84" description="Surge coefficient Xdrdr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.01"/>
    <Float64 name="Xqdsn" valueReference="85" description="Surge coefficient Xqdsn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.002"/>
    <Float64 name="Xwdsn" valueReference="86" description="Surge coefficient Xwdsn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0035"/>
    <Float64 name="Xdsdsn" valueReference="87" description="Surge coefficient Xdsdsn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0016"/>
    <Float64 name="Ypdot" valueReference="88" description="Sway added mass Ypdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.00012"/>
    <Float64 name="Yrdot" valueReference="89" description="Sway added mass Yrdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0012"/>
    <Float64 name="Ypq" valueReference="90" description="Sway coefficient Ypq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.004"/>
    <Float64 name="Yqr" valueReference="91" description="Sway coefficient Yqr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0065"/>
    <Float64 name="Yvdot" valueReference="92" description="Sway added mass Yvdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.055"/>
    <Float64 name="Yp" valueReference="93" description="Sway coefficient Yp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.003"/>
    <Float64 name="Yr" valueReference="94" description="Sway coefficient Yr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.03"/>
    <Float64 name="Yvq" valueReference="95" description="Sway coefficient Yvq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.024"/>
    <Float64 name="Ywp" valueReference="96" description="Sway coefficient Ywp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.23"/>
    <Float64 name="Ywr" valueReference="97" description="Sway coefficient Ywr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.019"/>
    <Float64 name="Yv" valueReference="98" description="Sway coefficient Yv" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.1"/>
    <Float64 name="Yvw" valueReference="99" description="Sway coefficient Yvw" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.068"/>
    <Float64 name="Ydr" valueReference="100" description="Sway coefficient Ydr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.027"/>
    <Float64 name="Zqdot" valueReference="101" description="Heave added mass Zqdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0068"/>
    <Float64 name="Zpp" valueReference="102" description="Heave coefficient Zpp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.00013"/>
    <Float64 name="Zpr" valueReference="103" description="Heave coefficient Zpr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0067"/>
    <Float64 name="Zrr" valueReference="104" description="Heave coefficient Zrr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0074"/>
    <Float64 name="Zwdot" valueReference="105" description="Heave added mass Zwdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.24"/>
    <Float64 name="Zq" valueReference="106" description="Heave coefficient Zq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.14"/>
    <Float64 name="Zvp" valueReference="107" description="Heave coefficient Zvp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.048"/>
    <Float64 name="Zvr" valueReference="108" description="Heave coefficient Zvr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.045"/>
    <Float64 name="Zw" valueReference="109" description="Heave coefficient Zw" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.3"/>
    <Float64 name="Zvv" valueReference="110" description="Heave coefficient Zvv" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.068"/>
    <Float64 name="Zds" valueReference="111" description="Heave coefficient Zds" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.073"/>
    <Float64 name="Zdb2" valueReference="112" description="Heave coefficient Zdb/2" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.013"/>
    <Float64 name="Zqn" valueReference="113" description="Heave coefficient Zqn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0029"/>
    <Float64 name="Zwn" valueReference="114" description="Heave coefficient Zwn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0051"/>
    <Float64 name="Zdsn" valueReference="115" description="Heave coefficient Zdsn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.01"/>
    <Float64 name="Kpdot" valueReference="116" description="Roll added inertia Kpdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.001"/>
    <Float64 name="Krdot" valueReference="117" description="Roll added inertia Krdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-3.4e-5"/>
    <Float64 name="Kpq" valueReference="118" description="Roll coefficient Kpq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-6.9e-5"/>
    <Float64 name="Kqr" valueReference="119" description="Roll coefficient Kqr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.017"/>
    <Float64 name="Kvdot" valueReference="120" description="Roll added inertia Kvdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.00012"/>
    <Float64 name="Kp" valueReference="121" description="Roll coefficient Kp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.011"/>
    <Float64 name="Kr" valueReference="122" description="Roll coefficient Kr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.00084"/>
    <Float64 name="Kvq" valueReference="123" description="Roll coefficient Kvq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0051"/>
    <Float64 name="Kwp" valueReference="124" description="Roll coefficient Kwp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.00013"/>
    <Float64 name="Kwr" valueReference="125" description="Roll coefficient Kwr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.014"/>
    <Float64 name="Kv" valueReference="126" description="Roll coefficient Kv" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0031"/>
    <Float64 name="Kvw" valueReference="127" description="Roll coefficient Kvw" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.19"/>
    <Float64 name="Kdb2" valueReference="128" description="Roll coefficient Kdb/2" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0"/>
    <Float64 name="Kpn" valueReference="129" description="Roll coefficient Kpn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.00057"/>
    <Float64 name="Kprop" valueReference="130" description="Roll propeller torque coefficient Kprop (multiplies u^3, as MSS)" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0"/>
    <Float64 name="Mqdot" valueReference="131" description="Pitch added inertia Mqdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.017"/>
    <Float64 name="Mpp" valueReference="132" description="Pitch coefficient Mpp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="5.3e-5"/>
    <Float64 name="Mpr" valueReference="133" description="Pitch coefficient Mpr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.005"/>
    <Float64 name="Mrr" valueReference="134" description="Pitch coefficient Mrr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0029"/>
    <Float64 name="Mwdot" valueReference="135" description="Pitch added inertia Mwdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0068"/>
    <Float64 name="Muq" valueReference="136" description="Pitch coefficient Muq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.068"/>
    <Float64 name="Mvp" valueReference="137" description="Pitch coefficient Mvp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0012"/>
    <Float64 name="Mvr" valueReference="138" description="Pitch coefficient Mvr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.017"/>
    <Float64 name="Muw" valueReference="139" description="Pitch coefficient Muw" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.1"/>
    <Float64 name="Mvv" valueReference="140" description="Pitch coefficient Mvv" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.026"/>
    <Float64 name="Mds" valueReference="141" description="Pitch coefficient Mds" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.041"/>
    <Float64 name="Mdb2" valueReference="142" description="Pitch coefficient Mdb/2" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0035"/>
    <Float64 name="Mqn" valueReference="143" description="Pitch coefficient Mqn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0016"/>
    <Float64 name="Mwn" valueReference="144" description="Pitch coefficient Mwn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0029"/>
    <Float64 name="Mdsn" valueReference="145" description="Pitch coefficient Mdsn" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0052"/>
    <Float64 name="Npdot" valueReference="146" description="Yaw added inertia Npdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-3.4e-5"/>
    <Float64 name="Nrdot" valueReference="147" description="Yaw added inertia Nrdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0034"/>
    <Float64 name="Npq" valueReference="148" description="Yaw coefficient Npq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.021"/>
    <Float64 name="Nqr" valueReference="149" description="Yaw coefficient Nqr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0027"/>
    <Float64 name="Nvdot" valueReference="150" description="Yaw added inertia Nvdot" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0012"/>
    <Float64 name="Np" valueReference="151" description="Yaw coefficient Np" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.00084"/>
    <Float64 name="Nr" valueReference="152" description="Yaw coefficient Nr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.016"/>
    <Float64 name="Nvq" valueReference="153" description="Yaw coefficient Nvq" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.01"/>
    <Float64 name="Nwp" valueReference="154" description="Yaw coefficient Nwp" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.017"/>
    <Float64 name="Nwr" valueReference="155" description="Yaw coefficient Nwr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0074"/>
    <Float64 name="Nv" valueReference="156" description="Yaw coefficient Nv" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.0074"/>
    <Float64 name="Nvw" valueReference="157" description="Yaw coefficient Nvw" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.027"/>
    <Float64 name="Ndr" valueReference="158" description="Yaw coefficient Ndr" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="-0.013"/>
    <Float64 name="Nprop" valueReference="159" description="Yaw propeller torque coefficient Nprop" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0"/>
    <Float64 name="current_speed" valueReference="160" description="Ocean current speed (0 to 3 m/s)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" min="0.0" max="3.0" start="0.0"/>
    <Float64 name="current_direction" valueReference="161" description="Direction the current flows towards, from north, clockwise" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="der(u)" valueReference="162" description="Time derivative of surge velocity (u)" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="0"/>
    <Float64 name="der(v)" valueReference="163" description="Time derivative of sway velocity (v)" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="1"/>
    <Float64 name="der(w)" valueReference="164" description="Time derivative of heave velocity (w)" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="2"/>
    <Float64 name="der(p)" valueReference="165" description="Time derivative of roll rate (p)" causality="local" variability="continuous" initial="calculated" declaredType="AngularAcceleration.deg/s2" derivative="3"/>
    <Float64 name="der(q)" valueReference="166" description="Time derivative of pitch rate (q)" causality="local" variability="continuous" initial="calculated" declaredType="AngularAcceleration.deg/s2" derivative="4"/>
    <Float64 name="der(r)" valueReference="167" description="Time derivative of yaw rate (r)" causality="local" variability="continuous" initial="calculated" declaredType="AngularAcceleration.deg/s2" derivative="5"/>
    <Float64 name="der(x)" valueReference="168" description="Time derivative of North position (x)" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="6"/>
    <Float64 name="der(y)" valueReference="169" description="Time derivative of East position (y)" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="7"/>
    <Float64 name="der(z)" valueReference="170" description="Time derivative of Down position (positive down) (z)" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="8"/>
    <Float64 name="der(phi)" valueReference="171" description="Time derivative of roll angle (phi)" causality="local" variability="continuous" initial="calculated" declaredType="AngularVelocity.deg/s" derivative="9"/>
    <Float64 name="der(theta)" valueReference="172" description="Time derivative of pitch angle (theta)" causality="local" variability="continuous" initial="calculated" declaredType="AngularVelocity.deg/s" derivative="10"/>
    <Float64 name="der(psi)" valueReference="173" description="Time derivative of yaw angle (psi)" causality="local" variability="continuous" initial="calculated" declaredType="AngularVelocity.deg/s" derivative="11"/>
    <Float64 name="states" valueReference="174" description="The 12 states (u, v, w [m/s], p, q, r [rad/s], x, y, z [m], phi, theta, psi [rad]) as one array" causality="output" variability="continuous" initial="exact" declaredType="Velocity" intermediateUpdate="true" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="12"/>
    </Float64>
    <Float64 name="actuators" valueReference="175" description="The 6 actuators (delta_r, delta_s, delta_bp, delta_bs [rad], n [rad/s], B [N]) as one array" causality="input" variability="continuous" declaredType="Angle.deg" intermediateUpdate="true" start="0.0 0.0 0.0 0.0 0.0 53400.0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="time" valueReference="176" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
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
    <Output valueReference="12" dependencies="19" dependenciesKind="dependent"/>
    <Output valueReference="13" dependencies="19" dependenciesKind="dependent"/>
    <Output valueReference="14" dependencies="19" dependenciesKind="dependent"/>
    <Output valueReference="174" dependencies=""/>
    <ContinuousStateDerivative valueReference="162"/>
    <ContinuousStateDerivative valueReference="163"/>
    <ContinuousStateDerivative valueReference="164"/>
    <ContinuousStateDerivative valueReference="165"/>
    <ContinuousStateDerivative valueReference="166"/>
    <ContinuousStateDerivative valueReference="167"/>
    <ContinuousStateDerivative valueReference="168"/>
    <ContinuousStateDerivative valueReference="169"/>
    <ContinuousStateDerivative valueReference="170"/>
    <ContinuousStateDerivative valueReference="171"/>
    <ContinuousStateDerivative valueReference="172"/>
    <ContinuousStateDerivative valueReference="173"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="162"/>
    <InitialUnknown valueReference="163"/>
    <InitialUnknown valueReference="164"/>
    <InitialUnknown valueReference="165"/>
    <InitialUnknown valueReference="166"/>
    <InitialUnknown valueReference="167"/>
    <InitialUnknown valueReference="168"/>
    <InitialUnknown valueReference="169"/>
    <InitialUnknown valueReference="170"/>
    <InitialUnknown valueReference="171"/>
    <InitialUnknown valueReference="172"/>
    <InitialUnknown valueReference="173"/>
  </ModelStructure>
</fmiModelDescription>
