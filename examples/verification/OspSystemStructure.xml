<?xml version="1.0" encoding="UTF-8"?>
<!-- The verification system for libcosim (OSP): NpsAuvInverse exported for case 5.2a
     (invsim export writes it as NpsAuvInverse-paper-5.2a.fmu) drives NpsAuv.
     invsim export copies this file beside the FMUs. -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>0.1</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="inverse" source="NpsAuvInverse-paper-5.2a.fmu"/>
    <Simulator name="forward" source="NpsAuv.fmu">
      <InitialValues>
        <InitialValue variable="u"><Real value="2.999158131050933"/></InitialValue>
      </InitialValues>
    </Simulator>
  </Simulators>
  <Connections>
    <VariableConnection><Variable simulator="inverse" name="delta_r"/><Variable simulator="forward" name="delta_r"/></VariableConnection>
    <VariableConnection><Variable simulator="inverse" name="delta_s"/><Variable simulator="forward" name="delta_s"/></VariableConnection>
    <VariableConnection><Variable simulator="inverse" name="delta_bp"/><Variable simulator="forward" name="delta_bp"/></VariableConnection>
    <VariableConnection><Variable simulator="inverse" name="delta_bs"/><Variable simulator="forward" name="delta_bs"/></VariableConnection>
    <VariableConnection><Variable simulator="inverse" name="n"/><Variable simulator="forward" name="n"/></VariableConnection>
    <VariableConnection><Variable simulator="inverse" name="B"/><Variable simulator="forward" name="B"/></VariableConnection>
  </Connections>
</OspSystemStructure>
