<fmiModelDescription author="wmr-fmi tests" description="y = k*u + b (feedthrough)" fmiVersion="2.0" modelName="CosimGain" variableNamingConvention="structured">
  <CoSimulation canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canSerializeFMUstate="false" modelIdentifier="CosimGain" needsExecutionTool="true" />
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
    <ScalarVariable causality="parameter" name="b" valueReference="1" variability="tunable">
      <Real start="0" />
    </ScalarVariable>
    <ScalarVariable causality="input" name="u" valueReference="2">
      <Real start="0" />
    </ScalarVariable>
    <ScalarVariable causality="output" name="y" valueReference="3">
      <Real />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown dependencies="3" index="4" />
    </Outputs>
    <InitialUnknowns>
      <Unknown dependencies="3" index="4" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
