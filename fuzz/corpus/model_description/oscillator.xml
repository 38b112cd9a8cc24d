<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Oscillator" guid="{8c4e810f-3df3-4a00-8276-176fa3c9f000}"
    description="Damped oscillator (C test FMU)" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Oscillator" completedIntegratorStepNotNeeded="true"/>
  <CoSimulation modelIdentifier="Oscillator" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="m"/>
    <Unit name="m/s"/>
    <Unit name="m/s2"/>
    <Unit name="rad/s"><DisplayUnit name="Hz" factor="0.15915494309189535"/></Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.05"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous" initial="exact"><Real start="1.0" unit="m"/></ScalarVariable>
    <ScalarVariable name="v" valueReference="1" causality="output" variability="continuous" initial="exact"><Real start="0.0" unit="m/s"/></ScalarVariable>
    <ScalarVariable name="u" valueReference="2" causality="input" variability="continuous"><Real start="0.0" unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="omega" valueReference="3" causality="parameter" variability="fixed" initial="exact"><Real start="2.0" unit="rad/s" displayUnit="Hz"/></ScalarVariable>
    <ScalarVariable name="zeta" valueReference="4" causality="parameter" variability="fixed" initial="exact"><Real start="0.1"/></ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="5" causality="local" variability="continuous" initial="calculated"><Real unit="m/s" derivative="1"/></ScalarVariable>
    <ScalarVariable name="der(v)" valueReference="6" causality="local" variability="continuous" initial="calculated"><Real unit="m/s2" derivative="2"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1"/><Unknown index="2"/></Outputs>
    <Derivatives><Unknown index="6"/><Unknown index="7"/></Derivatives>
    <InitialUnknowns><Unknown index="6"/><Unknown index="7"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
