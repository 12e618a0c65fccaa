<fmiModelDescription author="wmr-fmi" description="Computed-torque (model-based) controller of the omni robot (ideal rolling)" fmiVersion="2.0" modelName="ComputedTorqueController" variableNamingConvention="structured">
  <CoSimulation canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canSerializeFMUstate="true" modelIdentifier="ComputedTorqueController" needsExecutionTool="true" />
  <UnitDefinitions>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2" />
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1" />
    </Unit>
    <Unit name="N/(m.s)">
      <BaseUnit kg="1" s="-3" />
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2" />
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1" />
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2" />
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
    <ScalarVariable causality="parameter" description="proportional gain (N/m on x, y; the same number in N.m/rad on psi)" name="Kp" valueReference="0" variability="fixed">
      <Real max="1000000000.0" min="0.0" start="15" unit="N/m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="derivative gain (N.s/m on x, y; N.m.s/rad on psi)" name="Kv" valueReference="1" variability="fixed">
      <Real max="1000000000.0" min="0.0" start="7.745966692414834" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="integral gain (N/(m.s) on x, y; N.m/(rad.s) on psi)" name="Ki" valueReference="2" variability="fixed">
      <Real max="1000000000.0" min="0.0" start="0.1" unit="N/(m.s)" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="torque saturation (&gt; 0)" name="tau_max" valueReference="3" variability="fixed">
      <Real max="1000000000000.0" min="0.0" start="1000000" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="robot mass (&gt; 0), wheels included" name="M_p" valueReference="4" variability="fixed">
      <Real max="1000000.0" min="0.0" start="50" unit="kg" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="yaw inertia about the CoM (&gt; 0)" name="I_p" valueReference="5" variability="fixed">
      <Real max="1000000.0" min="0.0" start="5" unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="spin inertia of each wheel (&gt; 0)" name="I_w" valueReference="6" variability="fixed">
      <Real max="1000000.0" min="0.0" start="2" unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="wheel radius (&gt; 0)" name="r" valueReference="7" variability="fixed">
      <Real max="10.0" min="0.0" start="0.1" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="distance of wheel 1 from the centre" name="L[1]" valueReference="8" variability="fixed">
      <Real max="100.0" min="0.0" start="0.5" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="distance of wheel 2 from the centre" name="L[2]" valueReference="9" variability="fixed">
      <Real max="100.0" min="0.0" start="0.5" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="distance of wheel 3 from the centre" name="L[3]" valueReference="10" variability="fixed">
      <Real max="100.0" min="0.0" start="0.5" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="angular position of wheel 1" name="a[1]" valueReference="11" variability="fixed">
      <Real max="10.0" min="-10.0" start="0" unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="angular position of wheel 2" name="a[2]" valueReference="12" variability="fixed">
      <Real max="10.0" min="-10.0" start="2.094395102393195" unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="angular position of wheel 3" name="a[3]" valueReference="13" variability="fixed">
      <Real max="10.0" min="-10.0" start="4.188790204786391" unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="desired trajectory: x" name="x_ref" valueReference="14" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="desired trajectory: y" name="y_ref" valueReference="15" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="desired trajectory: psi" name="psi_ref" valueReference="16" variability="continuous">
      <Real start="0" unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="desired trajectory: vx" name="vx_ref" valueReference="17" variability="continuous">
      <Real start="0" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="desired trajectory: vy" name="vy_ref" valueReference="18" variability="continuous">
      <Real start="0" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="desired trajectory: psi_dot" name="psi_dot_ref" valueReference="19" variability="continuous">
      <Real start="0" unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="desired trajectory: ax" name="ax_ref" valueReference="20" variability="continuous">
      <Real start="0" unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="desired trajectory: ay" name="ay_ref" valueReference="21" variability="continuous">
      <Real start="0" unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="desired trajectory: psi_ddot" name="psi_ddot_ref" valueReference="22" variability="continuous">
      <Real start="0" unit="rad/s2" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="measured x in {0}" name="x" valueReference="23" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="measured y in {0}" name="y" valueReference="24" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="measured psi in {0}" name="psi" valueReference="25" variability="continuous">
      <Real start="0" unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="measured vx in {0}" name="vx" valueReference="26" variability="continuous">
      <Real start="0" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="measured vy in {0}" name="vy" valueReference="27" variability="continuous">
      <Real start="0" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="measured psi_dot in {0}" name="psi_dot" valueReference="28" variability="continuous">
      <Real start="0" unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="torque on wheel 1" name="tau[1]" valueReference="29" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="torque on wheel 2" name="tau[2]" valueReference="30" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="torque on wheel 3" name="tau[3]" valueReference="31" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" index="30" />
      <Unknown dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" index="31" />
      <Unknown dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" index="32" />
    </Outputs>
    <InitialUnknowns>
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" index="30" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" index="31" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" index="32" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
