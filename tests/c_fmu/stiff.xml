<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Stiff" guid="{5b1f3c2e-7d4a-4e8b-9a61-0c2d3e4f5a6b}"
    description="Stiff linear system, eigenvalues -1e-3 and -1e4 (C test FMU); fails on purpose when asked" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Stiff" completedIntegratorStepNotNeeded="true"/>
  <CoSimulation modelIdentifier="Stiff" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="x1" valueReference="0" causality="output" variability="continuous" initial="exact"><Real start="0.0"/></ScalarVariable>
    <ScalarVariable name="x2" valueReference="1" causality="output" variability="continuous" initial="exact"><Real start="0.0"/></ScalarVariable>
    <ScalarVariable name="a" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="slow eigenvalue's magnitude"><Real start="1e-3"/></ScalarVariable>
    <ScalarVariable name="b" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="fast eigenvalue's magnitude"><Real start="1e4"/></ScalarVariable>
    <ScalarVariable name="der(x1)" valueReference="4" causality="local" variability="continuous" initial="calculated"><Real derivative="1"/></ScalarVariable>
    <ScalarVariable name="der(x2)" valueReference="5" causality="local" variability="continuous" initial="calculated"><Real derivative="2"/></ScalarVariable>
    <ScalarVariable name="evaluations" valueReference="6" causality="output" variability="discrete" initial="calculated" description="fmi2GetDerivatives calls so far"><Integer/></ScalarVariable>
    <ScalarVariable name="fault" valueReference="7" causality="parameter" variability="fixed" initial="exact" description="0 none, 1 segmentation fault, 2 abort, 3 hang"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="fault_time" valueReference="8" causality="parameter" variability="fixed" initial="exact" description="the fault comes in the first step or derivative at or after this time"><Real start="0.5"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1"/><Unknown index="2"/><Unknown index="7"/></Outputs>
    <Derivatives><Unknown index="5"/><Unknown index="6"/></Derivatives>
    <InitialUnknowns><Unknown index="5"/><Unknown index="6"/><Unknown index="7"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
