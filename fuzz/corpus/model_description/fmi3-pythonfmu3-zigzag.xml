<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ZigZag3" instantiationToken="b864fe06-fa63-11f1-a8de-02fc00000001" generationTool="PythonFMU3 0.3.4" generationDateAndTime="2026-12-17T21:49:22+00:00" variableNamingConvention="structured">
	<CoSimulation needsExecutionTool="true" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="false" canSerializeFMUState="false" modelIdentifier="ZigZag3" canHandleVariableCommunicationStepSize="true"/>
	<LogCategories>
		<Category name="logStatusWarning" description="Log messages with fmi3Warning status."/>
		<Category name="logStatusDiscard" description="Log messages with fmi3Discard status."/>
		<Category name="logStatusError" description="Log messages with fmi3Error status."/>
		<Category name="logStatusFatal" description="Log messages with fmi3Fatal status."/>
		<Category name="logAll" description="Log all messages."/>
	</LogCategories>
	<ModelVariables>
		<Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
		<Float64 name="amplitude" valueReference="1" description="heading either side of 0 [rad]" causality="parameter" variability="tunable" start="0.3490658503988659"/>
		<Float64 name="first" valueReference="2" description="start of the first switch [s]" causality="parameter" variability="tunable" start="5"/>
		<Float64 name="period" valueReference="3" description="time between switches [s]" causality="parameter" variability="tunable" start="20"/>
		<Float64 name="duration" valueReference="4" description="length of each smoothed switch [s]" causality="parameter" variability="tunable" start="4"/>
		<Float64 name="psi" valueReference="5" description="heading reference [rad]" causality="output"/>
	</ModelVariables>
	<ModelStructure>
		<Output valueReference="5"/>
		<InitialUnknown valueReference="5"/>
	</ModelStructure>
</fmiModelDescription>
