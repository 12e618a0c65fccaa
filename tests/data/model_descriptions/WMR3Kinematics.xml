<fmiModelDescription author="wmr-fmi" description="Three-wheeled torus robot on uneven terrain, direct kinematics (lecture 3)" fmiVersion="2.0" modelName="WMR3Kinematics" variableNamingConvention="structured">
  <CoSimulation canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canSerializeFMUstate="true" modelIdentifier="WMR3Kinematics" needsExecutionTool="true" />
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit />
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
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1" />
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
    <ScalarVariable causality="parameter" description="built-in terrain (plane, incline, two-planes, bump, two-hills, lecture) or an elevation file (grid or point CSV, .npy, .npz; relative paths: resources/ first)" name="terrain" valueReference="0" variability="fixed">
      <String start="plane" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="shape parameter of the built-in terrain(s) using it (incline)" name="terrain_slope" valueReference="1" variability="fixed">
      <Real max="1000.0" min="-1000.0" start="0.1" unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="shape parameter of the built-in terrain(s) using it (two-planes)" name="terrain_y0" valueReference="2" variability="fixed">
      <Real max="1000.0" min="-1000.0" start="2" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="shape parameter of the built-in terrain(s) using it (two-planes)" name="terrain_blend" valueReference="3" variability="fixed">
      <Real max="1000.0" min="-1000.0" start="0.5" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="shape parameter of the built-in terrain(s) using it (bump)" name="terrain_bump_x" valueReference="4" variability="fixed">
      <Real max="1000.0" min="-1000.0" start="0.6" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="shape parameter of the built-in terrain(s) using it (bump)" name="terrain_bump_y" valueReference="5" variability="fixed">
      <Real max="1000.0" min="-1000.0" start="1.5" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="shape parameter of the built-in terrain(s) using it (bump)" name="terrain_bump_height" valueReference="6" variability="fixed">
      <Real max="1000.0" min="-1000.0" start="0.1" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="shape parameter of the built-in terrain(s) using it (bump)" name="terrain_bump_sigma" valueReference="7" variability="fixed">
      <Real max="1000.0" min="-1000.0" start="0.35" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="shape parameter of the built-in terrain(s) using it (two-hills)" name="terrain_hill1" valueReference="8" variability="fixed">
      <Real max="1000.0" min="-1000.0" start="0.2" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="shape parameter of the built-in terrain(s) using it (two-hills)" name="terrain_hill2" valueReference="9" variability="fixed">
      <Real max="1000.0" min="-1000.0" start="0.6" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="shape parameter of the built-in terrain(s) using it (lecture)" name="terrain_seed" valueReference="10" variability="fixed">
      <Real max="1000000000.0" min="0.0" start="3" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="rear axle length |C1 C2| (&gt; 2 (r1 + r2))" name="axle_length" valueReference="11" variability="fixed">
      <Real max="100.0" min="0.0" start="1" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="front wheel centre ahead of the rear axle" name="front_offset" valueReference="12" variability="fixed">
      <Real max="100.0" min="0.0" start="1" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="torus tube radius (&lt; r2)" name="r1" valueReference="13" variability="fixed">
      <Real max="10.0" min="0.0" start="0.05" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="torus centre-circle radius" name="r2" valueReference="14" variability="fixed">
      <Real max="10.0" min="0.0" start="0.25" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="mass of each wheel (&gt; 0)" name="wheel_mass" valueReference="15" variability="fixed">
      <Real max="1000000.0" min="0.0" start="1" unit="kg" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="initial platform centroid x in {0}" name="x_c0" valueReference="16" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="initial platform centroid y in {0}" name="y_c0" valueReference="17" variability="fixed">
      <Real max="1000000.0" min="-1000000.0" start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="initial heading (yaw)" name="gamma0" valueReference="18" variability="fixed">
      <Real max="10.0" min="-10.0" start="1.570796326794897" unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="fail a step this close to a terrain edge" name="edge_margin" valueReference="19" variability="fixed">
      <Real max="100.0" min="0.0" start="0.05" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="relative tolerance (step solver)" name="rtol" valueReference="20" variability="fixed">
      <Real max="0.01" min="1e-14" start="1e-10" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="absolute tolerance (step solver)" name="atol" valueReference="21" variability="fixed">
      <Real max="1.0" min="1e-16" start="1e-12" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="rear wheel 1 rotation rate" name="theta_dot[1]" valueReference="22" variability="continuous">
      <Real start="0" unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="rear wheel 2 rotation rate" name="theta_dot[2]" valueReference="23" variability="continuous">
      <Real start="0" unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="front steering rate" name="phi_3_dot" valueReference="24" variability="continuous">
      <Real start="0" unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="platform centroid x in {0} (state)" name="x_c" valueReference="25" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="platform centroid y in {0} (state)" name="y_c" valueReference="26" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="platform centroid z in {0} (state)" name="z_c" valueReference="27" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="yaw (Z) in {0} (state)" name="gamma" valueReference="28" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="pitch (Y) in {0} (state)" name="beta" valueReference="29" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="roll (X) in {0} (state)" name="alpha" valueReference="30" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 1 rotation (state)" name="theta[1]" valueReference="31" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 2 rotation (state)" name="theta[2]" valueReference="32" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 3 rotation (state)" name="theta[3]" valueReference="33" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="front wheel rotation rate (from the constraints)" name="theta_dot[3]" valueReference="34" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="lateral tilt of rear wheel 1 (state)" name="delta[1]" valueReference="35" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="lateral tilt of rear wheel 2 (state)" name="delta[2]" valueReference="36" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="front steering angle (state)" name="phi_3" valueReference="37" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point of wheel 1, x" name="contact[1].x" valueReference="38" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point of wheel 1, y" name="contact[1].y" valueReference="39" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point of wheel 1, z" name="contact[1].z" valueReference="40" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point of wheel 2, x" name="contact[2].x" valueReference="41" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point of wheel 2, y" name="contact[2].y" valueReference="42" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point of wheel 2, z" name="contact[2].z" valueReference="43" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point of wheel 3, x" name="contact[3].x" valueReference="44" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point of wheel 3, y" name="contact[3].y" valueReference="45" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point of wheel 3, z" name="contact[3].z" valueReference="46" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of wheel 1, x" name="centre[1].x" valueReference="47" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of wheel 1, y" name="centre[1].y" valueReference="48" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of wheel 1, z" name="centre[1].z" valueReference="49" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of wheel 2, x" name="centre[2].x" valueReference="50" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of wheel 2, y" name="centre[2].y" valueReference="51" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of wheel 2, z" name="centre[2].z" valueReference="52" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of wheel 3, x" name="centre[3].x" valueReference="53" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of wheel 3, y" name="centre[3].y" valueReference="54" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of wheel 3, z" name="centre[3].z" valueReference="55" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="largest holonomic-constraint residual" name="holonomic_residual" valueReference="56" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown dependencies="" index="26" />
      <Unknown dependencies="" index="27" />
      <Unknown dependencies="" index="28" />
      <Unknown dependencies="" index="29" />
      <Unknown dependencies="" index="30" />
      <Unknown dependencies="" index="31" />
      <Unknown dependencies="" index="32" />
      <Unknown dependencies="" index="33" />
      <Unknown dependencies="" index="34" />
      <Unknown dependencies="23 24 25" index="35" />
      <Unknown dependencies="" index="36" />
      <Unknown dependencies="" index="37" />
      <Unknown dependencies="" index="38" />
      <Unknown dependencies="" index="39" />
      <Unknown dependencies="" index="40" />
      <Unknown dependencies="" index="41" />
      <Unknown dependencies="" index="42" />
      <Unknown dependencies="" index="43" />
      <Unknown dependencies="" index="44" />
      <Unknown dependencies="" index="45" />
      <Unknown dependencies="" index="46" />
      <Unknown dependencies="" index="47" />
      <Unknown dependencies="" index="48" />
      <Unknown dependencies="" index="49" />
      <Unknown dependencies="" index="50" />
      <Unknown dependencies="" index="51" />
      <Unknown dependencies="" index="52" />
      <Unknown dependencies="" index="53" />
      <Unknown dependencies="" index="54" />
      <Unknown dependencies="" index="55" />
      <Unknown dependencies="" index="56" />
      <Unknown dependencies="" index="57" />
    </Outputs>
    <InitialUnknowns>
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="26" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="27" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="28" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="29" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="30" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="31" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="32" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="33" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="34" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25" index="35" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="36" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="37" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="38" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="39" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="40" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="41" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="42" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="43" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="44" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="45" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="46" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="47" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="48" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="49" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="50" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="51" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="52" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="53" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="54" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="55" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="56" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22" index="57" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
