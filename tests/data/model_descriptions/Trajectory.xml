<fmiModelDescription author="wmr-fmi" description="Reference trajectory: hold, straight line, circle, figure eight" fmiVersion="2.0" modelName="Trajectory" variableNamingConvention="structured">
  <CoSimulation canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canSerializeFMUstate="true" modelIdentifier="Trajectory" needsExecutionTool="true" />
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1" />
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2" />
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1" />
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1" />
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit rad="1" s="-2" />
    </Unit>
    <Unit name="s">
      <BaseUnit s="1" />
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
    <ScalarVariable causality="parameter" description="0 hold, 1 straight line, 2 circle, 3 figure eight" name="shape" valueReference="0" variability="fixed">
      <Integer max="3" min="0" start="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="path speed (figure eight: parameter rate)" name="speed" valueReference="1" variability="fixed">
      <Real max="1000.0" min="0.0" start="0.5" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="circle radius / figure-eight half-width (&gt; 0)" name="radius" valueReference="2" variability="fixed">
      <Real max="1000000.0" min="0.0" start="2" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="start point x in {0}" name="x0" valueReference="3" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="start point y in {0}" name="y0" valueReference="4" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="heading reference (constant)" name="psi0" valueReference="5" variability="fixed">
      <Real max="100.0" min="-100.0" start="0" unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="direction of the path at the start" name="heading" valueReference="6" variability="fixed">
      <Real max="100.0" min="-100.0" start="0" unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="smooth speed ramp duration (0: step)" name="ramp_time" valueReference="7" variability="fixed">
      <Real max="1000000.0" min="0.0" start="0" unit="s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="desired x at the current time" name="x_ref" valueReference="8" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="desired y at the current time" name="y_ref" valueReference="9" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="desired psi at the current time" name="psi_ref" valueReference="10" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="desired vx at the current time" name="vx_ref" valueReference="11" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="desired vy at the current time" name="vy_ref" valueReference="12" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="desired psi_dot at the current time" name="psi_dot_ref" valueReference="13" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="desired ax at the current time" name="ax_ref" valueReference="14" variability="continuous">
      <Real unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="desired ay at the current time" name="ay_ref" valueReference="15" variability="continuous">
      <Real unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="desired psi_ddot at the current time" name="psi_ddot_ref" valueReference="16" variability="continuous">
      <Real unit="rad/s2" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown dependencies="" index="9" />
      <Unknown dependencies="" index="10" />
      <Unknown dependencies="" index="11" />
      <Unknown dependencies="" index="12" />
      <Unknown dependencies="" index="13" />
      <Unknown dependencies="" index="14" />
      <Unknown dependencies="" index="15" />
      <Unknown dependencies="" index="16" />
      <Unknown dependencies="" index="17" />
    </Outputs>
    <InitialUnknowns>
      <Unknown dependencies="1 2 3 4 5 6 7 8" index="9" />
      <Unknown dependencies="1 2 3 4 5 6 7 8" index="10" />
      <Unknown dependencies="1 2 3 4 5 6 7 8" index="11" />
      <Unknown dependencies="1 2 3 4 5 6 7 8" index="12" />
      <Unknown dependencies="1 2 3 4 5 6 7 8" index="13" />
      <Unknown dependencies="1 2 3 4 5 6 7 8" index="14" />
      <Unknown dependencies="1 2 3 4 5 6 7 8" index="15" />
      <Unknown dependencies="1 2 3 4 5 6 7 8" index="16" />
      <Unknown dependencies="1 2 3 4 5 6 7 8" index="17" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
