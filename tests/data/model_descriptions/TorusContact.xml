<fmiModelDescription author="wmr-fmi" description="Torus wheel on a terrain: contact point, gap, compliant normal force, slip" fmiVersion="2.0" modelName="TorusContact" variableNamingConvention="structured">
  <CoSimulation canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canSerializeFMUstate="true" modelIdentifier="TorusContact" needsExecutionTool="true" />
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit />
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1" />
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2" />
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1" />
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2" />
    </Unit>
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1" />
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
  <DefaultExperiment startTime="0.0" stepSize="0.01" stopTime="1.0" />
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
    <ScalarVariable causality="parameter" description="torus tube radius (&gt; 0, &lt; r2)" name="r1" valueReference="11" variability="fixed">
      <Real max="10.0" min="0.0" start="0.05" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="torus centre-circle radius (&gt; r1)" name="r2" valueReference="12" variability="fixed">
      <Real max="10.0" min="0.0" start="0.25" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="contact stiffness (&gt; 0)" name="k_n" valueReference="13" variability="fixed">
      <Real max="1000000000000.0" min="0.0" start="100000" unit="N/m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="contact damping (&gt;= 0)" name="c_n" valueReference="14" variability="fixed">
      <Real max="1000000000000.0" min="0.0" start="300" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel centre, x in {0}" name="c.x" valueReference="15" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel centre, y in {0}" name="c.y" valueReference="16" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel centre, z in {0}" name="c.z" valueReference="17" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="axle direction (any length &gt; 0), x in {0}" name="axle.x" valueReference="18" variability="continuous">
      <Real start="1" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="axle direction (any length &gt; 0), y in {0}" name="axle.y" valueReference="19" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="axle direction (any length &gt; 0), z in {0}" name="axle.z" valueReference="20" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel centre velocity, x in {0}" name="v_c.x" valueReference="21" variability="continuous">
      <Real start="0" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel centre velocity, y in {0}" name="v_c.y" valueReference="22" variability="continuous">
      <Real start="0" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel centre velocity, z in {0}" name="v_c.z" valueReference="23" variability="continuous">
      <Real start="0" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel angular velocity, x in {0}" name="w.x" valueReference="24" variability="continuous">
      <Real start="0" unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel angular velocity, y in {0}" name="w.y" valueReference="25" variability="continuous">
      <Real start="0" unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel angular velocity, z in {0}" name="w.z" valueReference="26" variability="continuous">
      <Real start="0" unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="traction force F_t from WheelTraction (for F)" name="F_t" valueReference="27" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="traction force F_lat from WheelTraction (for F)" name="F_lat" valueReference="28" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point, x in {0}" name="p.x" valueReference="29" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point, y in {0}" name="p.y" valueReference="30" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point, z in {0}" name="p.z" valueReference="31" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground normal at p (towards the wheel), x" name="n.x" valueReference="32" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground normal at p (towards the wheel), y" name="n.y" valueReference="33" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground normal at p (towards the wheel), z" name="n.z" valueReference="34" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="signed distance wheel-ground (negative: penetration)" name="gap" valueReference="35" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="normal force max(0, k_n d + c_n d'), 0 off the ground" name="N" valueReference="36" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="rolling direction n x axle / |n x axle|, x" name="t.x" valueReference="37" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="rolling direction n x axle / |n x axle|, y" name="t.y" valueReference="38" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="rolling direction n x axle / |n x axle|, z" name="t.z" valueReference="39" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="lateral direction t x n, x" name="l.x" valueReference="40" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="lateral direction t x n, y" name="l.y" valueReference="41" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="lateral direction t x n, z" name="l.z" valueReference="42" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel-centre velocity along t (WheelTraction v_roll)" name="v_long" valueReference="43" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="tread surface speed along t, -(w x (p - c)) . t" name="v_surf" valueReference="44" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="v_surf / (r1 + r2): WheelTraction omega for its r = r1 + r2" name="omega_roll" valueReference="45" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="slip velocity of the wheel point at p along t" name="v_slip_long" valueReference="46" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="slip velocity of the wheel point at p along l (WheelTraction v_lat)" name="v_slip_lat" valueReference="47" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="distance of p from the axle line" name="r_eff" valueReference="48" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="contact force on the wheel N n + F_t t + F_lat l, x in {0}" name="F.x" valueReference="49" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="contact force on the wheel N n + F_t t + F_lat l, y in {0}" name="F.y" valueReference="50" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="contact force on the wheel N n + F_t t + F_lat l, z in {0}" name="F.z" valueReference="51" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="dN/dgap on the law's contact branch (-k_n; also off the ground, so that a touch-down inside a step is seen): WMR3Platform's coupling" name="dN_dgap" valueReference="52" variability="continuous">
      <Real unit="N/m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="dN/dgap_rate on the law's contact branch (-c_n)" name="dN_dgap_rate" valueReference="53" variability="continuous">
      <Real unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground's second fundamental form at p, xx component on the x, y components of tangent vectors (terrain graph: h_xx / sqrt(1 + |grad h|^2); 0 on a plane): WMR3Platform's local ground" name="kappa_xx" valueReference="54" variability="continuous">
      <Real unit="1/m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground's second fundamental form at p, xy component on the x, y components of tangent vectors (terrain graph: h_xy / sqrt(1 + |grad h|^2); 0 on a plane): WMR3Platform's local ground" name="kappa_xy" valueReference="55" variability="continuous">
      <Real unit="1/m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground's second fundamental form at p, yy component on the x, y components of tangent vectors (terrain graph: h_yy / sqrt(1 + |grad h|^2); 0 on a plane): WMR3Platform's local ground" name="kappa_yy" valueReference="56" variability="continuous">
      <Real unit="1/m" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown dependencies="16 17 18 19 20 21" index="30" />
      <Unknown dependencies="16 17 18 19 20 21" index="31" />
      <Unknown dependencies="16 17 18 19 20 21" index="32" />
      <Unknown dependencies="16 17 18 19 20 21" index="33" />
      <Unknown dependencies="16 17 18 19 20 21" index="34" />
      <Unknown dependencies="16 17 18 19 20 21" index="35" />
      <Unknown dependencies="16 17 18 19 20 21" index="36" />
      <Unknown dependencies="16 17 18 19 20 21 22 23 24 25 26 27" index="37" />
      <Unknown dependencies="16 17 18 19 20 21" index="38" />
      <Unknown dependencies="16 17 18 19 20 21" index="39" />
      <Unknown dependencies="16 17 18 19 20 21" index="40" />
      <Unknown dependencies="16 17 18 19 20 21" index="41" />
      <Unknown dependencies="16 17 18 19 20 21" index="42" />
      <Unknown dependencies="16 17 18 19 20 21" index="43" />
      <Unknown dependencies="16 17 18 19 20 21 22 23 24 25 26 27" index="44" />
      <Unknown dependencies="16 17 18 19 20 21 22 23 24 25 26 27" index="45" />
      <Unknown dependencies="16 17 18 19 20 21 22 23 24 25 26 27" index="46" />
      <Unknown dependencies="16 17 18 19 20 21 22 23 24 25 26 27" index="47" />
      <Unknown dependencies="16 17 18 19 20 21 22 23 24 25 26 27" index="48" />
      <Unknown dependencies="16 17 18 19 20 21" index="49" />
      <Unknown dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29" index="50" />
      <Unknown dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29" index="51" />
      <Unknown dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29" index="52" />
      <Unknown dependencies="" index="53" />
      <Unknown dependencies="" index="54" />
      <Unknown dependencies="16 17 18 19 20 21" index="55" />
      <Unknown dependencies="16 17 18 19 20 21" index="56" />
      <Unknown dependencies="16 17 18 19 20 21" index="57" />
    </Outputs>
    <InitialUnknowns>
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="30" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="31" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="32" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="33" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="34" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="35" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="36" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" index="37" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="38" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="39" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="40" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="41" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="42" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="43" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" index="44" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" index="45" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" index="46" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" index="47" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27" index="48" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="49" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" index="50" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" index="51" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29" index="52" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15" index="53" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15" index="54" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="55" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="56" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21" index="57" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
