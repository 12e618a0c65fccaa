<fmiModelDescription author="wmr-fmi" description="Plane terrain: wheel normal loads with load transfer, contact points, gravity" fmiVersion="2.0" modelName="TerrainContact" variableNamingConvention="structured">
  <CoSimulation canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canSerializeFMUstate="true" modelIdentifier="TerrainContact" needsExecutionTool="true" />
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2" />
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1" />
    </Unit>
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2" />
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
    <ScalarVariable causality="parameter" description="plane inclination (in [0, pi/2))" name="slope" valueReference="0" variability="fixed">
      <Real max="1.5707963267948966" min="0.0" start="0" unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="direction in {0} of steepest descent of the plane" name="slope_dir" valueReference="1" variability="fixed">
      <Real max="10.0" min="-10.0" start="0" unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="total mass carried by the wheels (&gt; 0)" name="M_total" valueReference="2" variability="fixed">
      <Real max="1000000.0" min="0.0" start="50" unit="kg" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="CoM height above the plane" name="h_com" valueReference="3" variability="fixed">
      <Real max="100.0" min="0.0" start="0.2" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="distance of wheel 1 from the centre" name="L[1]" valueReference="4" variability="fixed">
      <Real max="100.0" min="0.0" start="0.5" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="distance of wheel 2 from the centre" name="L[2]" valueReference="5" variability="fixed">
      <Real max="100.0" min="0.0" start="0.5" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="distance of wheel 3 from the centre" name="L[3]" valueReference="6" variability="fixed">
      <Real max="100.0" min="0.0" start="0.5" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="angular position of wheel 1" name="a[1]" valueReference="7" variability="fixed">
      <Real max="10.0" min="-10.0" start="0" unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="angular position of wheel 2" name="a[2]" valueReference="8" variability="fixed">
      <Real max="10.0" min="-10.0" start="2.094395102393195" unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="angular position of wheel 3" name="a[3]" valueReference="9" variability="fixed">
      <Real max="10.0" min="-10.0" start="4.188790204786391" unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="gravitational acceleration (&gt; 0)" name="g" valueReference="10" variability="fixed">
      <Real max="1000.0" min="0.0" start="9.81" unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="platform centre (CoM) x in {0}" name="x" valueReference="11" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="platform centre (CoM) y in {0}" name="y" valueReference="12" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="platform heading" name="psi" valueReference="13" variability="continuous">
      <Real start="0" unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="CoM acceleration x in {0}" name="ax" valueReference="14" variability="continuous">
      <Real start="0" unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="CoM acceleration y in {0}" name="ay" valueReference="15" variability="continuous">
      <Real start="0" unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="normal load on wheel 1 (negative: the wheel would lift off)" name="N[1]" valueReference="16" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="normal load on wheel 2 (negative: the wheel would lift off)" name="N[2]" valueReference="17" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="normal load on wheel 3 (negative: the wheel would lift off)" name="N[3]" valueReference="18" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="contact point 1, x in {0}" name="contact[1].x" valueReference="19" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="contact point 1, y in {0}" name="contact[1].y" valueReference="20" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="contact point 1, z in {0} (on the plane)" name="contact[1].z" valueReference="21" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="contact point 2, x in {0}" name="contact[2].x" valueReference="22" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="contact point 2, y in {0}" name="contact[2].y" valueReference="23" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="contact point 2, z in {0} (on the plane)" name="contact[2].z" valueReference="24" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="contact point 3, x in {0}" name="contact[3].x" valueReference="25" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="contact point 3, y in {0}" name="contact[3].y" valueReference="26" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="contact point 3, z in {0} (on the plane)" name="contact[3].z" valueReference="27" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="CoM x in {0}" name="com.x" valueReference="28" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="CoM y in {0}" name="com.y" valueReference="29" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="CoM height above the plane" name="com.z" valueReference="30" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="in-plane gravity x in {0}" name="g_plane.x" valueReference="31" variability="continuous">
      <Real unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="in-plane gravity y in {0}" name="g_plane.y" valueReference="32" variability="continuous">
      <Real unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="gravity component into the plane" name="g_normal" valueReference="33" variability="continuous">
      <Real unit="m/s2" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown dependencies="14 15 16" index="17" />
      <Unknown dependencies="14 15 16" index="18" />
      <Unknown dependencies="14 15 16" index="19" />
      <Unknown dependencies="12 14" index="20" />
      <Unknown dependencies="13 14" index="21" />
      <Unknown dependencies="" index="22" />
      <Unknown dependencies="12 14" index="23" />
      <Unknown dependencies="13 14" index="24" />
      <Unknown dependencies="" index="25" />
      <Unknown dependencies="12 14" index="26" />
      <Unknown dependencies="13 14" index="27" />
      <Unknown dependencies="" index="28" />
      <Unknown dependencies="12" index="29" />
      <Unknown dependencies="13" index="30" />
      <Unknown dependencies="" index="31" />
      <Unknown dependencies="" index="32" />
      <Unknown dependencies="" index="33" />
      <Unknown dependencies="" index="34" />
    </Outputs>
    <InitialUnknowns>
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 14 15 16" index="17" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 14 15 16" index="18" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 14 15 16" index="19" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14" index="20" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 13 14" index="21" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11" index="22" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14" index="23" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 13 14" index="24" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11" index="25" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14" index="26" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 13 14" index="27" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11" index="28" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12" index="29" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 13" index="30" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11" index="31" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11" index="32" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11" index="33" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11" index="34" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
