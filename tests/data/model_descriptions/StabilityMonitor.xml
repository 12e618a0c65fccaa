<fmiModelDescription author="wmr-fmi" description="Force-angle tip-over stability measure of a three-point support" fmiVersion="2.0" modelName="StabilityMonitor" variableNamingConvention="structured">
  <CoSimulation canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canSerializeFMUstate="true" modelIdentifier="StabilityMonitor" needsExecutionTool="true" />
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2" />
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2" />
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1" />
    </Unit>
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1" />
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category description="Log messages with fmi2Warning status." name="logStatusWarning" />
    <Category description="Log messages with fmi2Discard status." name="logStatusDiscard" />
    <Category description="Log messages with fmi2Error status." name="logStatusError" />
    <Category description="Log messages with fmi2Fatal status." name="logStatusFatal" />
    <Category description="Log all messages." name="logAll" />
  </LogCategories>
  <DefaultExperiment startTime="0.0" stepSize="0.00025" stopTime="16.755" />
  <ModelVariables>
    <ScalarVariable causality="parameter" description="robot mass (&gt; 0; informational: f_r already carries it)" name="mass" valueReference="0" variability="fixed">
      <Real max="1000000.0" min="0.0" start="50" unit="kg" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="1: CoM-height weighted measure min(theta_i |d_i|) |f_r| [N.m]" name="weighted" valueReference="1" variability="fixed">
      <Integer max="1" min="0" start="0" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="support point 1, x in {0}" name="contact[1].x" valueReference="2" variability="continuous">
      <Real start="0.5" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="support point 1, y in {0}" name="contact[1].y" valueReference="3" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="support point 1, z in {0}" name="contact[1].z" valueReference="4" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="support point 2, x in {0}" name="contact[2].x" valueReference="5" variability="continuous">
      <Real start="-0.25" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="support point 2, y in {0}" name="contact[2].y" valueReference="6" variability="continuous">
      <Real start="0.4330127018922193" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="support point 2, z in {0}" name="contact[2].z" valueReference="7" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="support point 3, x in {0}" name="contact[3].x" valueReference="8" variability="continuous">
      <Real start="-0.25" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="support point 3, y in {0}" name="contact[3].y" valueReference="9" variability="continuous">
      <Real start="-0.4330127018922193" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="support point 3, z in {0}" name="contact[3].z" valueReference="10" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="centre of mass, x in {0}" name="com.x" valueReference="11" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="centre of mass, y in {0}" name="com.y" valueReference="12" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="centre of mass, z in {0}" name="com.z" valueReference="13" variability="continuous">
      <Real start="0.2" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="net force at the CoM, x" name="f_r.x" valueReference="14" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="net force at the CoM, y" name="f_r.y" valueReference="15" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="net force at the CoM, z" name="f_r.z" valueReference="16" variability="continuous">
      <Real start="-490.5" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="net moment about the CoM, x" name="n_r.x" valueReference="17" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="net moment about the CoM, y" name="n_r.y" valueReference="18" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="net moment about the CoM, z" name="n_r.z" valueReference="19" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="force angle about tip-over axis 1 (contact 1 to 2)" name="theta[1]" valueReference="20" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="force angle about tip-over axis 2 (contact 2 to 3)" name="theta[2]" valueReference="21" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="force angle about tip-over axis 3 (contact 3 to 1)" name="theta[3]" valueReference="22" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="overall measure min(theta_i) |f_r| (weighted: N.m)" name="xi" valueReference="23" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="1-based axis with the least margin" name="critical_axis" valueReference="24" variability="discrete">
      <Integer />
    </ScalarVariable>
    <ScalarVariable causality="output" description="true when xi &lt;= 0" name="tipover" valueReference="25" variability="discrete">
      <Boolean />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" index="21" />
      <Unknown dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" index="22" />
      <Unknown dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" index="23" />
      <Unknown dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" index="24" />
      <Unknown dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" index="25" />
      <Unknown dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" index="26" />
    </Outputs>
    <InitialUnknowns>
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" index="21" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" index="22" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" index="23" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" index="24" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" index="25" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" index="26" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
