<fmiModelDescription author="wmr-fmi tests" description="y = c + A sin(w t)" fmiVersion="2.0" modelName="CosimSource" variableNamingConvention="structured">
  <CoSimulation canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canSerializeFMUstate="false" modelIdentifier="CosimSource" needsExecutionTool="true" />
  <UnitDefinitions>
    <Unit name="km/h">
      <BaseUnit factor="0.2777777777777778" m="1" s="-1" />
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
    <ScalarVariable causality="parameter" name="c" valueReference="0" variability="tunable">
      <Real start="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" name="A" valueReference="1" variability="tunable">
      <Real start="0" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" name="w" valueReference="2" variability="tunable">
      <Real start="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" name="y" valueReference="3">
      <Real unit="km/h" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown dependencies="" index="4" />
    </Outputs>
    <InitialUnknowns>
      <Unknown dependencies="" index="4" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
