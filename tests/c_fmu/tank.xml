<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Tank" guid="{4f1c2b7e-58a1-4c3e-9d0a-7a1e5c2b9d10}"
    description="Tank with an orifice: A h' = q_in - c sqrt(h) (C test FMU)" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Tank" completedIntegratorStepNotNeeded="true" canGetAndSetFMUstate="true"/>
  <CoSimulation modelIdentifier="Tank" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="m3/s"><BaseUnit m="3" s="-1"/></Unit>
    <Unit name="m2.5/s"/>
  </UnitDefinitions>
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="h" valueReference="0" description="Level" causality="output" variability="continuous" initial="exact"><Real start="1.0" unit="m" min="0.0"/></ScalarVariable>
    <ScalarVariable name="q_in" valueReference="1" description="Inflow" causality="input" variability="continuous"><Real start="0.5" unit="m3/s" min="-2.0" max="2.0"/></ScalarVariable>
    <ScalarVariable name="A" valueReference="2" description="Cross-section" causality="parameter" variability="fixed" initial="exact"><Real start="2.0" unit="m2" min="0.0"/></ScalarVariable>
    <ScalarVariable name="c" valueReference="3" description="Orifice coefficient (outflow c sqrt(h))" causality="parameter" variability="fixed" initial="exact"><Real start="0.5" unit="m2.5/s"/></ScalarVariable>
    <ScalarVariable name="der(h)" valueReference="4" causality="local" variability="continuous" initial="calculated"><Real unit="m/s" derivative="1"/></ScalarVariable>
    <ScalarVariable name="q_valve" valueReference="5" description="The most inflow the valve passes (the inflow saturates inside beyond it)" causality="parameter" variability="fixed" initial="exact"><Real start="1000.0" unit="m3/s"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1" dependencies=""/></Outputs>
    <Derivatives><Unknown index="5"/></Derivatives>
    <InitialUnknowns><Unknown index="5"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
