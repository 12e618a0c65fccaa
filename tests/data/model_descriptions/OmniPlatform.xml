<fmiModelDescription author="wmr-fmi" description="Three-omni-wheel platform with wheel slip (Balakrishna &amp; Ghosal 1995)" fmiVersion="2.0" modelName="OmniPlatform" variableNamingConvention="structured">
  <CoSimulation canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canSerializeFMUstate="true" modelIdentifier="OmniPlatform" needsExecutionTool="true" />
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2" />
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2" />
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1" />
    </Unit>
    <Unit name="N.s/rad">
      <BaseUnit kg="1" m="1" rad="-1" s="-1" />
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
    <ScalarVariable causality="parameter" description="robot mass (&gt; 0), wheels included" name="M_p" valueReference="0" variability="fixed">
      <Real max="1000000.0" min="0.0" start="50" unit="kg" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="yaw inertia about the CoM (&gt; 0)" name="I_p" valueReference="1" variability="fixed">
      <Real max="1000000.0" min="0.0" start="5" unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="spin inertia of each wheel (&gt; 0)" name="I_w" valueReference="2" variability="fixed">
      <Real max="1000000.0" min="0.0" start="2" unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="wheel radius (&gt; 0)" name="r" valueReference="3" variability="fixed">
      <Real max="10.0" min="0.0" start="0.1" unit="m" />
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
    <ScalarVariable causality="parameter" description="CoM height (informational here: the planar platform does not use it; TerrainContact's h_com sets the load transfer)" name="h_com" valueReference="10" variability="fixed">
      <Real max="100.0" min="0.0" start="0.2" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="initial x in {0}" name="x0" valueReference="11" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="initial y in {0}" name="y0" valueReference="12" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="initial psi in {0}" name="psi0" valueReference="13" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="0" unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="initial vx in {0}" name="vx0" valueReference="14" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="0" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="initial vy in {0}" name="vy0" valueReference="15" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="0" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="initial psi_dot in {0}" name="psi_dot0" valueReference="16" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="0" unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="initial spin rate of wheel 1" name="omega0[1]" valueReference="17" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="0" unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="initial spin rate of wheel 2" name="omega0[2]" valueReference="18" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="0" unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="initial spin rate of wheel 3" name="omega0[3]" valueReference="19" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="0" unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="RK4 sub-steps per communication step (with the traction Jacobian inputs: the minimum, more where stability needs them)" name="n_sub" valueReference="20" variability="fixed">
      <Integer max="100000" min="1" start="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="torque on wheel 1" name="tau[1]" valueReference="21" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="torque on wheel 2" name="tau[2]" valueReference="22" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="torque on wheel 3" name="tau[3]" valueReference="23" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="tractive force of wheel 1 along its rolling direction" name="F_t[1]" valueReference="24" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="tractive force of wheel 2 along its rolling direction" name="F_t[2]" valueReference="25" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="tractive force of wheel 3 along its rolling direction" name="F_t[3]" valueReference="26" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="dF_t[1]/domega[1] at the step start (0: F_t held over the step; else linearised, see README)" name="dF_t_domega[1]" valueReference="27" variability="continuous">
      <Real start="0" unit="N.s/rad" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="dF_t[2]/domega[2] at the step start (0: F_t held over the step; else linearised, see README)" name="dF_t_domega[2]" valueReference="28" variability="continuous">
      <Real start="0" unit="N.s/rad" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="dF_t[3]/domega[3] at the step start (0: F_t held over the step; else linearised, see README)" name="dF_t_domega[3]" valueReference="29" variability="continuous">
      <Real start="0" unit="N.s/rad" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="dF_t[1]/dv_roll[1] at the step start" name="dF_t_dv_roll[1]" valueReference="30" variability="continuous">
      <Real start="0" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="dF_t[2]/dv_roll[2] at the step start" name="dF_t_dv_roll[2]" valueReference="31" variability="continuous">
      <Real start="0" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="dF_t[3]/dv_roll[3] at the step start" name="dF_t_dv_roll[3]" valueReference="32" variability="continuous">
      <Real start="0" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="in-plane gravity x in {0}" name="g_plane.x" valueReference="33" variability="continuous">
      <Real start="0" unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="in-plane gravity y in {0}" name="g_plane.y" valueReference="34" variability="continuous">
      <Real start="0" unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="gravity into the plane (only enters f_r.z)" name="g_normal" valueReference="35" variability="continuous">
      <Real start="9.81" unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="disturbance force x in {0} at the CoM" name="F_dist.x" valueReference="36" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="disturbance force y in {0} at the CoM" name="F_dist.y" valueReference="37" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="disturbance moment about z" name="M_dist.z" valueReference="38" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="x in {0} (state)" name="x" valueReference="39" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="y in {0} (state)" name="y" valueReference="40" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="psi in {0} (state)" name="psi" valueReference="41" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="vx in {0} (state)" name="vx" valueReference="42" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="vy in {0} (state)" name="vy" valueReference="43" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="psi_dot in {0} (state)" name="psi_dot" valueReference="44" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="CoM acceleration x in {0}" name="ax" valueReference="45" variability="continuous">
      <Real unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="CoM acceleration y in {0}" name="ay" valueReference="46" variability="continuous">
      <Real unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="yaw acceleration" name="psi_ddot" valueReference="47" variability="continuous">
      <Real unit="rad/s2" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="spin rate of wheel 1 (state)" name="omega[1]" valueReference="48" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="spin rate of wheel 2 (state)" name="omega[2]" valueReference="49" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="spin rate of wheel 3 (state)" name="omega[3]" valueReference="50" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 1 centre speed along its rolling direction" name="v_roll[1]" valueReference="51" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 2 centre speed along its rolling direction" name="v_roll[2]" valueReference="52" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 3 centre speed along its rolling direction" name="v_roll[3]" valueReference="53" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="sliding (barrel) speed of wheel 1" name="v_slide[1]" valueReference="54" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="sliding (barrel) speed of wheel 2" name="v_slide[2]" valueReference="55" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="sliding (barrel) speed of wheel 3" name="v_slide[3]" valueReference="56" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="net force at the CoM, x (support reactions excluded)" name="f_r.x" valueReference="57" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="net force at the CoM, y (support reactions excluded)" name="f_r.y" valueReference="58" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="net force at the CoM, z" name="f_r.z" valueReference="59" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="net moment about the CoM, x (0: planar motion)" name="n_r.x" valueReference="60" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="net moment about the CoM, y (0: planar motion)" name="n_r.y" valueReference="61" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="net moment about the CoM, z" name="n_r.z" valueReference="62" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown dependencies="" index="40" />
      <Unknown dependencies="" index="41" />
      <Unknown dependencies="" index="42" />
      <Unknown dependencies="" index="43" />
      <Unknown dependencies="" index="44" />
      <Unknown dependencies="" index="45" />
      <Unknown dependencies="25 26 27 34 37" index="46" />
      <Unknown dependencies="25 26 27 35 38" index="47" />
      <Unknown dependencies="25 26 27 39" index="48" />
      <Unknown dependencies="" index="49" />
      <Unknown dependencies="" index="50" />
      <Unknown dependencies="" index="51" />
      <Unknown dependencies="" index="52" />
      <Unknown dependencies="" index="53" />
      <Unknown dependencies="" index="54" />
      <Unknown dependencies="" index="55" />
      <Unknown dependencies="" index="56" />
      <Unknown dependencies="" index="57" />
      <Unknown dependencies="25 26 27" index="58" />
      <Unknown dependencies="25 26 27" index="59" />
      <Unknown dependencies="36" index="60" />
      <Unknown dependencies="" index="61" />
      <Unknown dependencies="" index="62" />
      <Unknown dependencies="25 26 27" index="63" />
    </Outputs>
    <InitialUnknowns>
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="40" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="41" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="42" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="43" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="44" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="45" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 25 26 27 34 37" index="46" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 25 26 27 35 38" index="47" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 25 26 27 39" index="48" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="49" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="50" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="51" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="52" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="53" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="54" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="55" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="56" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="57" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 25 26 27" index="58" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 25 26 27" index="59" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 36" index="60" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="61" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="62" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 25 26 27" index="63" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
