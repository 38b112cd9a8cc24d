<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Remus100" instantiationToken="{93e4c373-ea91-5193-1fe0-cdc69b1a0e26}" description="REMUS 100 AUV: nonlinear 6-DOF forward model built from its dimensions (Fossen 2021, propeller of Allen, Vorus and Prestero 2000), fin and propeller lags, ocean current, fixed-step RK4" author="the invsim authors" version="0.1.0" copyright="Copyright (c) 2026 the invsim authors" license="MIT (documentation/LICENSE.txt)" generationTool="invsim 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="Remus100" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="Remus100" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
      <DisplayUnit name="rpm/s" factor="9.549296585513721"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Velocity" quantity="Velocity" unit="m/s"/>
    <Float64Type name="AngularVelocity.deg/s" quantity="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="Length" quantity="Length" unit="m"/>
    <Float64Type name="Angle.deg" quantity="Angle" unit="rad" displayUnit="deg"/>
    <Float64Type name="AngularVelocity.rpm" quantity="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    <Float64Type name="Torque" quantity="Torque" unit="N.m"/>
    <Float64Type name="Power" quantity="Power" unit="W"/>
    <Float64Type name="Force" quantity="Force" unit="N"/>
    <Float64Type name="Time" quantity="Time" unit="s"/>
    <Float64Type name="Density" quantity="Density" unit="kg/m3"/>
    <Float64Type name="Acceleration" quantity="Acceleration" unit="m/s2"/>
    <Float64Type name="Dimensionless" quantity="Dimensionless" unit="1"/>
    <Float64Type name="Area" quantity="Area" unit="m2"/>
    <Float64Type name="1/rad" unit="1/rad"/>
    <Float64Type name="AngularAcceleration.deg/s2" quantity="AngularAcceleration" unit="rad/s2" displayUnit="deg/s2"/>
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
    <Float64 name="delta_r_actual" valueReference="12" description="State: rudder angle, the servo&apos;s own (follows delta_r with lag T_delta); its start value is the initial state" causality="output" variability="continuous" initial="exact" intermediateUpdate="true" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="delta_s_actual" valueReference="13" description="State: stern-plane angle, the servo&apos;s own (follows delta_s with lag T_delta); its start value is the initial state" causality="output" variability="continuous" initial="exact" intermediateUpdate="true" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="n_actual" valueReference="14" description="State: propeller speed, the motor&apos;s own (follows n with lag T_n); its start value is the initial state" causality="output" variability="continuous" initial="exact" intermediateUpdate="true" declaredType="AngularVelocity.rpm" start="0.0"/>
    <Float64 name="shaft_torque" valueReference="15" description="Propeller torque" causality="output" variability="continuous" initial="calculated" declaredType="Torque"/>
    <Float64 name="shaft_power" valueReference="16" description="Shaft power: torque times n_actual" causality="output" variability="continuous" initial="calculated" declaredType="Power"/>
    <Float64 name="thrust" valueReference="17" description="Propeller thrust" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="delta_r" valueReference="18" description="Rudder command (positive: turn to starboard)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="delta_s" valueReference="19" description="Stern-plane command (positive: nose down)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="n" valueReference="20" description="Propeller speed command" causality="input" variability="continuous" intermediateUpdate="true" declaredType="AngularVelocity.rpm" start="0.0"/>
    <Float64 name="step" valueReference="21" description="Internal fixed RK4 step; the internal grid is start + k step, and a communication step ending off it ends with a shorter step" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="0.01"/>
    <Float64 name="rho" valueReference="22" description="Water density" causality="parameter" variability="fixed" initial="exact" declaredType="Density" min="0.0" start="1026.0"/>
    <Float64 name="g" valueReference="23" description="Acceleration of gravity" causality="parameter" variability="fixed" initial="exact" declaredType="Acceleration" min="0.0" start="9.81"/>
    <Float64 name="L" valueReference="24" description="Hull length (a spheroid: semi-axis a = L/2; &gt; diam)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.0" start="1.6"/>
    <Float64 name="diam" valueReference="25" description="Hull diameter (semi-axis b = diam/2)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.0" start="0.19"/>
    <Float64 name="xg" valueReference="26" description="Centre of gravity from the body origin, x" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="yg" valueReference="27" description="Centre of gravity from the body origin, y" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="zg" valueReference="28" description="Centre of gravity from the body origin, z (positive down; &gt; zb)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.02"/>
    <Float64 name="xb" valueReference="29" description="Centre of buoyancy from the body origin, x" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="yb" valueReference="30" description="Centre of buoyancy from the body origin, y" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="zb" valueReference="31" description="Centre of buoyancy from the body origin, z" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.0"/>
    <Float64 name="Cd" valueReference="32" description="Hull drag coefficient on the frontal area (Allen et al.)" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" start="0.42"/>
    <Float64 name="S_fin" valueReference="33" description="Area of one fin" causality="parameter" variability="fixed" initial="exact" declaredType="Area" min="0.0" start="0.00665"/>
    <Float64 name="CL_delta_r" valueReference="34" description="Rudder lift coefficient" causality="parameter" variability="fixed" initial="exact" declaredType="1/rad" start="0.5"/>
    <Float64 name="CL_delta_s" valueReference="35" description="Stern-plane lift coefficient" causality="parameter" variability="fixed" initial="exact" declaredType="1/rad" start="0.7"/>
    <Float64 name="T_surge" valueReference="36" description="Time constant of the linear surge damping" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="20.0"/>
    <Float64 name="T_sway" valueReference="37" description="Time constant of the linear sway damping" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="20.0"/>
    <Float64 name="T_heave" valueReference="38" description="Time constant of the linear heave damping" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="20.0"/>
    <Float64 name="zeta_roll" valueReference="39" description="Relative damping of the roll mode" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" start="0.3"/>
    <Float64 name="zeta_pitch" valueReference="40" description="Relative damping of the pitch mode" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" start="0.8"/>
    <Float64 name="T_yaw" valueReference="41" description="Time constant of the linear yaw damping" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="1.0"/>
    <Float64 name="delta_r_max" valueReference="42" description="Rudder limit" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.2617993877991494"/>
    <Float64 name="delta_s_max" valueReference="43" description="Stern-plane limit" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" min="0.0" start="0.2617993877991494"/>
    <Float64 name="n_max" valueReference="44" description="Propeller speed limit" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity.rpm" min="0.0" start="159.69762655748116"/>
    <Float64 name="T_delta" valueReference="45" description="Time constant of the fins&apos; servos" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="0.1"/>
    <Float64 name="T_n" valueReference="46" description="Time constant of the propeller&apos;s motor" causality="parameter" variability="fixed" initial="exact" declaredType="Time" min="0.0" start="1.0"/>
    <Float64 name="D_prop" valueReference="47" description="Propeller diameter" causality="parameter" variability="fixed" initial="exact" declaredType="Length" min="0.0" start="0.14"/>
    <Float64 name="t_prop" valueReference="48" description="Thrust deduction" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.1"/>
    <Float64 name="wake" valueReference="49" description="Advance speed over vehicle speed: Va = wake U" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" start="0.944"/>
    <Float64 name="Ja_max" valueReference="50" description="Advance ratio where thrust vanishes" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" min="0.0" start="0.6632"/>
    <Float64 name="KT_0" valueReference="51" description="Thrust coefficient at advance ratio 0" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.4566"/>
    <Float64 name="KQ_0" valueReference="52" description="Torque coefficient at advance ratio 0" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.07"/>
    <Float64 name="KT_max" valueReference="53" description="Thrust coefficient at the largest advance ratio" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.1798"/>
    <Float64 name="KQ_max" valueReference="54" description="Torque coefficient at the largest advance ratio" causality="parameter" variability="fixed" initial="exact" declaredType="Dimensionless" start="0.0312"/>
    <Float64 name="current_speed" valueReference="55" description="Ocean current speed (0 to 3 m/s)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" min="0.0" max="3.0" start="0.0"/>
    <Float64 name="current_direction" valueReference="56" description="Direction the current flows towards, from north, clockwise" causality="parameter" variability="fixed" initial="exact" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="der(u)" valueReference="57" description="Time derivative of surge velocity (u)" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="0"/>
    <Float64 name="der(v)" valueReference="58" description="Time derivative of sway velocity (v)" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="1"/>
    <Float64 name="der(w)" valueReference="59" description="Time derivative of heave velocity (w)" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="2"/>
    <Float64 name="der(p)" valueReference="60" description="Time derivative of roll rate (p)" causality="local" variability="continuous" initial="calculated" declaredType="AngularAcceleration.deg/s2" derivative="3"/>
    <Float64 name="der(q)" valueReference="61" description="Time derivative of pitch rate (q)" causality="local" variability="continuous" initial="calculated" declaredType="AngularAcceleration.deg/s2" derivative="4"/>
    <Float64 name="der(r)" valueReference="62" description="Time derivative of yaw rate (r)" causality="local" variability="continuous" initial="calculated" declaredType="AngularAcceleration.deg/s2" derivative="5"/>
    <Float64 name="der(x)" valueReference="63" description="Time derivative of North position (x)" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="6"/>
    <Float64 name="der(y)" valueReference="64" description="Time derivative of East position (y)" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="7"/>
    <Float64 name="der(z)" valueReference="65" description="Time derivative of Down position (positive down) (z)" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="8"/>
    <Float64 name="der(phi)" valueReference="66" description="Time derivative of roll angle (phi)" causality="local" variability="continuous" initial="calculated" declaredType="AngularVelocity.deg/s" derivative="9"/>
    <Float64 name="der(theta)" valueReference="67" description="Time derivative of pitch angle (theta)" causality="local" variability="continuous" initial="calculated" declaredType="AngularVelocity.deg/s" derivative="10"/>
    <Float64 name="der(psi)" valueReference="68" description="Time derivative of yaw angle (psi)" causality="local" variability="continuous" initial="calculated" declaredType="AngularVelocity.deg/s" derivative="11"/>
    <Float64 name="der(delta_r_actual)" valueReference="69" description="Time derivative of rudder angle, the servo&apos;s own (follows delta_r with lag T_delta) (delta_r_actual)" causality="local" variability="continuous" initial="calculated" declaredType="AngularVelocity.deg/s" derivative="12"/>
    <Float64 name="der(delta_s_actual)" valueReference="70" description="Time derivative of stern-plane angle, the servo&apos;s own (follows delta_s with lag T_delta) (delta_s_actual)" causality="local" variability="continuous" initial="calculated" declaredType="AngularVelocity.deg/s" derivative="13"/>
    <Float64 name="der(n_actual)" valueReference="71" description="Time derivative of propeller speed, the motor&apos;s own (follows n with lag T_n) (n_actual)" causality="local" variability="continuous" initial="calculated" declaredType="AngularAcceleration.deg/s2" derivative="14"/>
    <Float64 name="states" valueReference="72" description="The 12 states (u, v, w [m/s], p, q, r [rad/s], x, y, z [m], phi, theta, psi [rad]) as one array" causality="output" variability="continuous" initial="exact" declaredType="Velocity" intermediateUpdate="true" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="12"/>
    </Float64>
    <Float64 name="time" valueReference="73" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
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
    <Output valueReference="72" dependencies=""/>
    <ContinuousStateDerivative valueReference="57"/>
    <ContinuousStateDerivative valueReference="58"/>
    <ContinuousStateDerivative valueReference="59"/>
    <ContinuousStateDerivative valueReference="60"/>
    <ContinuousStateDerivative valueReference="61"/>
    <ContinuousStateDerivative valueReference="62"/>
    <ContinuousStateDerivative valueReference="63"/>
    <ContinuousStateDerivative valueReference="64"/>
    <ContinuousStateDerivative valueReference="65"/>
    <ContinuousStateDerivative valueReference="66"/>
    <ContinuousStateDerivative valueReference="67"/>
    <ContinuousStateDerivative valueReference="68"/>
    <ContinuousStateDerivative valueReference="69"/>
    <ContinuousStateDerivative valueReference="70"/>
    <ContinuousStateDerivative valueReference="71"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
  </ModelStructure>
</fmiModelDescription>
