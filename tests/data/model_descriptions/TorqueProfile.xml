<fmiModelDescription author="wmr-fmi" description="Open-loop actuator torques tau_i = a_i + b_i t (three-wheeled robot)" fmiVersion="2.0" modelName="TorqueProfile" variableNamingConvention="structured">
  <CoSimulation canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canSerializeFMUstate="true" modelIdentifier="TorqueProfile" needsExecutionTool="true" />
  <UnitDefinitions>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2" />
    </Unit>
    <Unit name="N.m/s">
      <BaseUnit kg="1" m="2" s="-3" />
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category description="Log messages with fmi2Warning status." name="logStatusWarning" />
    <Category description="Log messages with fmi2Discard status." name="logStatusDiscard" />
    <Category description="Log messages with fmi2Error status." name="logStatusError" />
    <Category description="Log messages with fmi2Fatal status." name="logStatusFatal" />
    <Category description="Log all messages." name="logAll" />
  </LogCategories>
  <DefaultExperiment startTime="0.0" stepSize="0.05" stopTime="10.0" />
  <ModelVariables>
    <ScalarVariable causality="parameter" description="torque 1 at t = 0" name="a[1]" valueReference="0" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="-0.5" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="rate of change of torque 1" name="b[1]" valueReference="1" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="0" unit="N.m/s" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="torque 2 at t = 0" name="a[2]" valueReference="2" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="-0.75" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="rate of change of torque 2" name="b[2]" valueReference="3" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="0" unit="N.m/s" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="torque 3 at t = 0" name="a[3]" valueReference="4" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="rate of change of torque 3" name="b[3]" valueReference="5" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="-0.004" unit="N.m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="torque on rear wheel 1 (theta_1): a_1 + b_1 t" name="tau[1]" valueReference="6" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="torque on rear wheel 2 (theta_2): a_2 + b_2 t" name="tau[2]" valueReference="7" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="torque on front steering (phi_3): a_3 + b_3 t" name="tau[3]" valueReference="8" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="d tau_1 / dt = b_1 (for a first-order hold downstream)" name="tau_rate[1]" valueReference="9" variability="continuous">
      <Real unit="N.m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="d tau_2 / dt = b_2 (for a first-order hold downstream)" name="tau_rate[2]" valueReference="10" variability="continuous">
      <Real unit="N.m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="d tau_3 / dt = b_3 (for a first-order hold downstream)" name="tau_rate[3]" valueReference="11" variability="continuous">
      <Real unit="N.m/s" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown dependencies="" index="7" />
      <Unknown dependencies="" index="8" />
      <Unknown dependencies="" index="9" />
      <Unknown dependencies="" index="10" />
      <Unknown dependencies="" index="11" />
      <Unknown dependencies="" index="12" />
    </Outputs>
    <InitialUnknowns>
      <Unknown dependencies="1 2 3 4 5 6" index="7" />
      <Unknown dependencies="1 2 3 4 5 6" index="8" />
      <Unknown dependencies="1 2 3 4 5 6" index="9" />
      <Unknown dependencies="1 2 3 4 5 6" index="10" />
      <Unknown dependencies="1 2 3 4 5 6" index="11" />
      <Unknown dependencies="1 2 3 4 5 6" index="12" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
