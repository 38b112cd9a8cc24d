<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Types3" instantiationToken="{5b0f3c2e-7d41-4e8a-a6c9-3e2d1f0b7a64}"
    description="One input and one output of every FMI 3 variable type, and arrays of fixed and structural-parameter size: each output its input plus the number of steps taken (C test FMU)">
  <CoSimulation modelIdentifier="Types3" canHandleVariableCommunicationStepSize="true" hasEventMode="true"/>
  <TypeDefinitions>
    <EnumerationType name="Mode">
      <Item name="low" value="1"/>
      <Item name="mid" value="2"/>
      <Item name="high" value="3"/>
    </EnumerationType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.25"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="f64_in" valueReference="1" causality="input" variability="continuous" start="0.5"/>
    <Float64 name="f64_out" valueReference="2" causality="output" variability="continuous"/>
    <Float32 name="f32_in" valueReference="3" causality="input" variability="continuous" start="0.25"/>
    <Float32 name="f32_out" valueReference="4" causality="output" variability="continuous"/>
    <Int8 name="i8_in" valueReference="5" causality="input" variability="discrete" start="-3"/>
    <Int8 name="i8_out" valueReference="6" causality="output" variability="discrete"/>
    <UInt8 name="u8_in" valueReference="7" causality="input" variability="discrete" start="200"/>
    <UInt8 name="u8_out" valueReference="8" causality="output" variability="discrete"/>
    <Int16 name="i16_in" valueReference="9" causality="input" variability="discrete" start="-300"/>
    <Int16 name="i16_out" valueReference="10" causality="output" variability="discrete"/>
    <UInt16 name="u16_in" valueReference="11" causality="input" variability="discrete" start="60000"/>
    <UInt16 name="u16_out" valueReference="12" causality="output" variability="discrete"/>
    <Int32 name="i32_in" valueReference="13" causality="input" variability="discrete" start="-70000"/>
    <Int32 name="i32_out" valueReference="14" causality="output" variability="discrete"/>
    <UInt32 name="u32_in" valueReference="15" causality="input" variability="discrete" start="4000000000"/>
    <UInt32 name="u32_out" valueReference="16" causality="output" variability="discrete"/>
    <Int64 name="i64_in" valueReference="17" causality="input" variability="discrete" start="-5000000000"/>
    <Int64 name="i64_out" valueReference="18" causality="output" variability="discrete"/>
    <UInt64 name="u64_in" valueReference="19" causality="input" variability="discrete" start="9000000000"/>
    <UInt64 name="u64_out" valueReference="20" causality="output" variability="discrete"/>
    <Boolean name="b_in" valueReference="21" causality="input" variability="discrete" start="false"/>
    <Boolean name="b_out" valueReference="22" causality="output" variability="discrete"/>
    <String name="s_in" valueReference="23" causality="input" variability="discrete"><Start value="abc"/></String>
    <String name="s_out" valueReference="24" causality="output" variability="discrete"/>
    <Binary name="bin_in" valueReference="25" causality="input" variability="discrete"><Start value="0aff"/></Binary>
    <Binary name="bin_out" valueReference="26" causality="output" variability="discrete"/>
    <Enumeration name="e_in" valueReference="27" declaredType="Mode" causality="input" variability="discrete" start="2"/>
    <Enumeration name="e_out" valueReference="28" declaredType="Mode" causality="output" variability="discrete"/>
    <Int32 name="steps" valueReference="29" causality="output" variability="discrete" description="fmi3DoStep calls so far"/>
    <Int32 name="updates" valueReference="37" causality="output" variability="discrete" description="fmi3UpdateDiscreteStates calls so far (with eventModeUsed, every step asks for event mode)"/>
    <UInt64 name="n" valueReference="30" causality="structuralParameter" variability="fixed" start="3" description="the size of u and y"/>
    <Float64 name="u" valueReference="31" causality="input" variability="continuous" start="1 2 3"><Dimension valueReference="30"/></Float64>
    <Float64 name="y" valueReference="32" causality="output" variability="continuous" description="u[k] + steps k"><Dimension valueReference="30"/></Float64>
    <Float64 name="A" valueReference="33" causality="parameter" variability="fixed" start="1 2 3 4 5 6"><Dimension start="2"/><Dimension start="3"/></Float64>
    <Float64 name="B" valueReference="34" causality="output" variability="continuous" description="A (steps + 1)"><Dimension start="2"/><Dimension start="3"/></Float64>
    <Float32 name="v" valueReference="35" causality="input" variability="continuous" start="0.5 0.25"><Dimension start="2"/></Float32>
    <Float32 name="w" valueReference="36" causality="output" variability="continuous" description="v + steps"><Dimension start="2"/></Float32>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2"/>
    <Output valueReference="4"/>
    <Output valueReference="6"/>
    <Output valueReference="8"/>
    <Output valueReference="10"/>
    <Output valueReference="12"/>
    <Output valueReference="14"/>
    <Output valueReference="16"/>
    <Output valueReference="18"/>
    <Output valueReference="20"/>
    <Output valueReference="22"/>
    <Output valueReference="24"/>
    <Output valueReference="26"/>
    <Output valueReference="28"/>
    <Output valueReference="29"/>
    <Output valueReference="32"/>
    <Output valueReference="34"/>
    <Output valueReference="36"/>
    <Output valueReference="37"/>
  </ModelStructure>
</fmiModelDescription>
