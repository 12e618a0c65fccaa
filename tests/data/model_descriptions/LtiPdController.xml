<fmiModelDescription author="wmr-fmi (generated)" description="Linear controller (continuous, 3 states) generated from a python-control model" fmiVersion="2.0" modelName="LtiPdController" variableNamingConvention="structured">
  <CoSimulation canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canSerializeFMUstate="true" modelIdentifier="LtiPdController" needsExecutionTool="true" />
  <UnitDefinitions>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2" />
    </Unit>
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
    <ScalarVariable causality="parameter" description="torque saturation (&gt; 0), applied to y = C x + D u" name="tau_max" valueReference="0" variability="fixed">
      <Real max="1000000000000.0" min="0.0" start="1000000" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="desired trajectory: x" name="x_ref" valueReference="1" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="desired trajectory: y" name="y_ref" valueReference="2" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="desired trajectory: psi" name="psi_ref" valueReference="3" variability="continuous">
      <Real start="0" unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="desired trajectory: vx" name="vx_ref" valueReference="4" variability="continuous">
      <Real start="0" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="desired trajectory: vy" name="vy_ref" valueReference="5" variability="continuous">
      <Real start="0" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="desired trajectory: psi_dot" name="psi_dot_ref" valueReference="6" variability="continuous">
      <Real start="0" unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="desired trajectory: ax" name="ax_ref" valueReference="7" variability="continuous">
      <Real start="0" unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="desired trajectory: ay" name="ay_ref" valueReference="8" variability="continuous">
      <Real start="0" unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="desired trajectory: psi_ddot" name="psi_ddot_ref" valueReference="9" variability="continuous">
      <Real start="0" unit="rad/s2" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="measured x in {0}" name="x" valueReference="10" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="measured y in {0}" name="y" valueReference="11" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="measured psi in {0}" name="psi" valueReference="12" variability="continuous">
      <Real start="0" unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="measured vx in {0}" name="vx" valueReference="13" variability="continuous">
      <Real start="0" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="measured vy in {0}" name="vy" valueReference="14" variability="continuous">
      <Real start="0" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="measured psi_dot in {0}" name="psi_dot" valueReference="15" variability="continuous">
      <Real start="0" unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="torque on wheel 1" name="tau[1]" valueReference="16" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="torque on wheel 2" name="tau[2]" valueReference="17" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="torque on wheel 3" name="tau[3]" valueReference="18" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown dependencies="3 4 6 7 12 13 15 16" index="17" />
      <Unknown dependencies="2 3 4 5 6 7 11 12 13 14 15 16" index="18" />
      <Unknown dependencies="2 3 4 5 6 7 11 12 13 14 15 16" index="19" />
    </Outputs>
    <InitialUnknowns>
      <Unknown dependencies="1 3 4 6 7 12 13 15 16" index="17" />
      <Unknown dependencies="1 2 3 4 5 6 7 11 12 13 14 15 16" index="18" />
      <Unknown dependencies="1 2 3 4 5 6 7 11 12 13 14 15 16" index="19" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
