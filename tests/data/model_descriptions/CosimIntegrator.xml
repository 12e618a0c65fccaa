<fmiModelDescription author="wmr-fmi tests" description="y' = k*u (exact under ZOH input)" fmiVersion="2.0" modelName="CosimIntegrator" variableNamingConvention="structured">
  <CoSimulation canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canSerializeFMUstate="false" modelIdentifier="CosimIntegrator" needsExecutionTool="true" />
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1" />
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category description="Log messages with fmi2Warning status." name="logStatusWarning" />
    <Category description="Log messages with fmi2Discard status." name="logStatusDiscard" />
    <Category description="Log messages with fmi2Error status." name="logStatusError" />
    <Category description="Log messages with fmi2Fatal status." name="logStatusFatal" />
    <Category description="Log all messages." name="logAll" />
  </LogCategories>
  <ModelVariables>
    <ScalarVariable causality="parameter" name="k" valueReference="0" variability="tunable">
      <Real start="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" name="y0" valueReference="1" variability="tunable">
      <Real start="0" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" name="fail_time" valueReference="2" variability="tunable">
      <Real start="-1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" name="fail_mode" valueReference="3" variability="tunable">
      <Integer start="0" />
    </ScalarVariable>
    <ScalarVariable causality="input" name="u" valueReference="4">
      <Real start="0" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" name="y" valueReference="5">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" name="steps" valueReference="6" variability="discrete">
      <Integer />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown dependencies="" index="6" />
      <Unknown dependencies="" index="7" />
    </Outputs>
    <InitialUnknowns>
      <Unknown dependencies="" index="6" />
      <Unknown dependencies="" index="7" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
