<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Recharge" guid="{0d7c5a6e-2b8f-4e61-9c3a-5f1e7b2d4a90}"
    description="A store that discharges as x' = -k x + u and is recharged to 1 when x falls to low (a state event); k switches from k1 to k2 at t_switch (a time event). Strict about its callbacks (C test FMU)"
    numberOfEventIndicators="1">
  <ModelExchange modelIdentifier="Recharge" canGetAndSetFMUstate="true"/>
  <UnitDefinitions>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0.0" stopTime="5.0" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="local" variability="continuous" initial="exact"><Real start="1.0"/></ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="1" causality="local" variability="continuous" initial="calculated"><Real derivative="1"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output" variability="continuous" initial="calculated" description="2 x"><Real/></ScalarVariable>
    <ScalarVariable name="u" valueReference="3" causality="input" variability="continuous"><Real start="0.0"/></ScalarVariable>
    <ScalarVariable name="k1" valueReference="4" causality="parameter" variability="fixed" initial="exact"><Real start="1.0" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="k2" valueReference="5" causality="parameter" variability="fixed" initial="exact"><Real start="2.0" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="t_switch" valueReference="6" causality="parameter" variability="fixed" initial="exact"><Real start="2.5" unit="s"/></ScalarVariable>
    <ScalarVariable name="low" valueReference="7" causality="parameter" variability="fixed" initial="exact"><Real start="0.3"/></ScalarVariable>
    <ScalarVariable name="fail_at" valueReference="8" causality="parameter" variability="fixed" initial="exact" description="fmi2GetDerivatives fails (fmi2Fatal) from this time on (negative: never)"><Real start="-1.0" unit="s"/></ScalarVariable>
    <ScalarVariable name="count" valueReference="9" causality="output" variability="discrete" initial="calculated" description="recharges so far"><Integer/></ScalarVariable>
    <ScalarVariable name="never_settle" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="1: every event after the start asks for another round, for ever"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="stop_after" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="terminate the simulation at this recharge (0: never)"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="rounds" valueReference="12" causality="output" variability="discrete" initial="calculated" description="rounds of fmi2NewDiscreteStates at the last event"><Integer/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="3"/><Unknown index="10"/><Unknown index="13"/></Outputs>
    <Derivatives><Unknown index="2"/></Derivatives>
    <InitialUnknowns><Unknown index="2"/><Unknown index="3"/><Unknown index="10"/><Unknown index="13"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
