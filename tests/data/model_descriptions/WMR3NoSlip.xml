<fmiModelDescription author="wmr-fmi" description="Three-wheeled torus robot on uneven terrain, no-slip dynamics (lecture 3)" fmiVersion="2.0" modelName="WMR3NoSlip" variableNamingConvention="structured">
  <CoSimulation canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canSerializeFMUstate="true" modelIdentifier="WMR3NoSlip" needsExecutionTool="true" />
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit />
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2" />
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2" />
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" rad="-1" s="-1" />
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" rad="-1" s="-2" />
    </Unit>
    <Unit name="N.m/s">
      <BaseUnit kg="1" m="2" s="-3" />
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
    <ScalarVariable causality="parameter" description="platform mass (&gt; 0)" name="platform_mass" valueReference="19" variability="fixed">
      <Real max="1000000.0" min="0.0" start="10" unit="kg" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="tilt spring stiffness" name="k_s" valueReference="20" variability="fixed">
      <Real max="1000000000.0" min="0.0" start="16.24" unit="N.m/rad" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="tilt damper" name="c_s" valueReference="21" variability="fixed">
      <Real max="1000000000.0" min="0.0" start="0.57" unit="N.m.s/rad" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="steering link about its axis" name="steering_inertia" valueReference="22" variability="fixed">
      <Real max="1000000.0" min="0.0" start="0.02" unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="steering joint viscous friction" name="steering_damping" valueReference="23" variability="fixed">
      <Real max="1000000000.0" min="0.0" start="1" unit="N.m.s/rad" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="reflected rotor inertia of actuator 1 (theta_1, theta_2, phi_3)" name="rotor_inertia[1]" valueReference="24" variability="fixed">
      <Real max="1000000.0" min="0.0" start="0.018" unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="reflected rotor inertia of actuator 2 (theta_1, theta_2, phi_3)" name="rotor_inertia[2]" valueReference="25" variability="fixed">
      <Real max="1000000.0" min="0.0" start="0.018" unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="reflected rotor inertia of actuator 3 (theta_1, theta_2, phi_3)" name="rotor_inertia[3]" valueReference="26" variability="fixed">
      <Real max="1000000.0" min="0.0" start="0.05" unit="kg.m2" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="gravity along -z of {0}" name="g" valueReference="27" variability="fixed">
      <Real max="1000.0" min="0.0" start="9.81" unit="m/s2" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="friction coefficient for the validity test" name="mu" valueReference="28" variability="fixed">
      <Real max="100.0" min="0.0" start="1" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="largest contact slip speed deemed valid" name="slip_limit" valueReference="29" variability="fixed">
      <Real max="1000.0" min="0.0" start="0.001" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="fail a step this close to a terrain edge" name="edge_margin" valueReference="30" variability="fixed">
      <Real max="100.0" min="0.0" start="0.05" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="relative tolerance of the step solver" name="rtol" valueReference="31" variability="fixed">
      <Real max="0.01" min="1e-14" start="1e-09" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="absolute tolerance of the step solver" name="atol" valueReference="32" variability="fixed">
      <Real max="1.0" min="1e-16" start="9.999999999999999e-12" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="actuator torque on rear wheel 1" name="tau[1]" valueReference="33" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="actuator torque on rear wheel 2" name="tau[2]" valueReference="34" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="actuator torque on front steering" name="tau[3]" valueReference="35" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="d tau_1/dt over the step (first-order hold; 0: zero-order hold)" name="tau_rate[1]" valueReference="36" variability="continuous">
      <Real start="0" unit="N.m/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="d tau_2/dt over the step (first-order hold; 0: zero-order hold)" name="tau_rate[2]" valueReference="37" variability="continuous">
      <Real start="0" unit="N.m/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="d tau_3/dt over the step (first-order hold; 0: zero-order hold)" name="tau_rate[3]" valueReference="38" variability="continuous">
      <Real start="0" unit="N.m/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="disturbance force at the CoM, {0}" name="F_dist.x" valueReference="39" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="disturbance force at the CoM, {0}" name="F_dist.y" valueReference="40" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="disturbance force at the CoM, {0}" name="F_dist.z" valueReference="41" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="disturbance moment at the CoM, {0}" name="M_dist.x" valueReference="42" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="disturbance moment at the CoM, {0}" name="M_dist.y" valueReference="43" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="disturbance moment at the CoM, {0}" name="M_dist.z" valueReference="44" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="platform centroid x in {0} (state)" name="x_c" valueReference="45" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="platform centroid y in {0} (state)" name="y_c" valueReference="46" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="platform centroid z in {0} (state)" name="z_c" valueReference="47" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="yaw (Z) in {0} (state)" name="gamma" valueReference="48" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="pitch (Y) in {0} (state)" name="beta" valueReference="49" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="roll (X) in {0} (state)" name="alpha" valueReference="50" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 1 rotation (state)" name="theta[1]" valueReference="51" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 2 rotation (state)" name="theta[2]" valueReference="52" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 3 rotation (state)" name="theta[3]" valueReference="53" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 1 rotation rate (state)" name="theta_dot[1]" valueReference="54" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 2 rotation rate (state)" name="theta_dot[2]" valueReference="55" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 3 rotation rate (state)" name="theta_dot[3]" valueReference="56" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="lateral tilt of rear wheel 1 (state)" name="delta[1]" valueReference="57" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="lateral tilt of rear wheel 2 (state)" name="delta[2]" valueReference="58" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="front steering angle (state)" name="phi_3" valueReference="59" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="front steering rate (state)" name="phi_3_dot" valueReference="60" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point of wheel 1, x" name="contact[1].x" valueReference="61" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point of wheel 1, y" name="contact[1].y" valueReference="62" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point of wheel 1, z" name="contact[1].z" valueReference="63" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point of wheel 2, x" name="contact[2].x" valueReference="64" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point of wheel 2, y" name="contact[2].y" valueReference="65" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point of wheel 2, z" name="contact[2].z" valueReference="66" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point of wheel 3, x" name="contact[3].x" valueReference="67" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point of wheel 3, y" name="contact[3].y" valueReference="68" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="ground contact point of wheel 3, z" name="contact[3].z" valueReference="69" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of wheel 1, x" name="centre[1].x" valueReference="70" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of wheel 1, y" name="centre[1].y" valueReference="71" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of wheel 1, z" name="centre[1].z" valueReference="72" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of wheel 2, x" name="centre[2].x" valueReference="73" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of wheel 2, y" name="centre[2].y" valueReference="74" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of wheel 2, z" name="centre[2].z" valueReference="75" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of wheel 3, x" name="centre[3].x" valueReference="76" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of wheel 3, y" name="centre[3].y" valueReference="77" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of wheel 3, z" name="centre[3].z" valueReference="78" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of mass of the robot, x" name="com.x" valueReference="79" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of mass of the robot, y" name="com.y" valueReference="80" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of mass of the robot, z" name="com.z" valueReference="81" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="net force at the CoM (no support reactions), x" name="f_r.x" valueReference="82" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="net force at the CoM (no support reactions), y" name="f_r.y" valueReference="83" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="net force at the CoM (no support reactions), z" name="f_r.z" valueReference="84" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="net moment about the CoM (no reactions), x" name="n_r.x" valueReference="85" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="net moment about the CoM (no reactions), y" name="n_r.y" valueReference="86" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="net moment about the CoM (no reactions), z" name="n_r.z" valueReference="87" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="normal load on wheel 1 (negative: pulls)" name="N[1]" valueReference="88" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="normal load on wheel 2 (negative: pulls)" name="N[2]" valueReference="89" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="normal load on wheel 3 (negative: pulls)" name="N[3]" valueReference="90" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="|F_t| / |N| at contact 1" name="traction_ratio[1]" valueReference="91" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="|F_t| / |N| at contact 2" name="traction_ratio[2]" valueReference="92" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="|F_t| / |N| at contact 3" name="traction_ratio[3]" valueReference="93" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="false from the first communication point with a load &lt;= 0, a traction ratio &gt; mu or slip &gt; slip_limit" name="valid" valueReference="94" variability="discrete">
      <Boolean />
    </ScalarVariable>
    <ScalarVariable causality="output" description="largest holonomic-constraint residual" name="holonomic_residual" valueReference="95" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="largest contact slip speed (independent check)" name="max_slip_speed" valueReference="96" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="1: carry the DOP853 run across communication steps while the inputs continue the torque profile (no restart per step; wmr_models.wmr3.stepping.CarriedAdvance); 0: restart it at every step" name="carry_solver" valueReference="97" variability="fixed">
      <Integer max="1" min="0" start="0" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="step solver: 0 DOP853 (order 8, the monolithic cases'), 1 RK45 (Dormand-Prince 5(4): fewer right-hand sides at loose rtol)" name="step_method" valueReference="98" variability="fixed">
      <Integer max="1" min="0" start="0" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown dependencies="" index="58" />
      <Unknown dependencies="" index="59" />
      <Unknown dependencies="" index="60" />
      <Unknown dependencies="" index="61" />
      <Unknown dependencies="" index="62" />
      <Unknown dependencies="" index="63" />
      <Unknown dependencies="" index="64" />
      <Unknown dependencies="" index="65" />
      <Unknown dependencies="" index="66" />
      <Unknown dependencies="" index="67" />
      <Unknown dependencies="" index="68" />
      <Unknown dependencies="" index="69" />
      <Unknown dependencies="" index="70" />
      <Unknown dependencies="" index="71" />
      <Unknown dependencies="" index="72" />
      <Unknown dependencies="" index="73" />
      <Unknown dependencies="" index="74" />
      <Unknown dependencies="" index="75" />
      <Unknown dependencies="" index="76" />
      <Unknown dependencies="" index="77" />
      <Unknown dependencies="" index="78" />
      <Unknown dependencies="" index="79" />
      <Unknown dependencies="" index="80" />
      <Unknown dependencies="" index="81" />
      <Unknown dependencies="" index="82" />
      <Unknown dependencies="34 35 36 40 41 42 43 44 45" index="83" />
      <Unknown dependencies="34 35 36 40 41 42 43 44 45" index="84" />
      <Unknown dependencies="34 35 36 40 41 42 43 44 45" index="85" />
      <Unknown dependencies="34 35 36 40 41 42 43 44 45" index="86" />
      <Unknown dependencies="34 35 36 40 41 42 43 44 45" index="87" />
      <Unknown dependencies="34 35 36 40 41 42 43 44 45" index="88" />
      <Unknown dependencies="34 35 36 40 41 42 43 44 45" index="89" />
      <Unknown dependencies="34 35 36 40 41 42 43 44 45" index="90" />
      <Unknown dependencies="34 35 36 40 41 42 43 44 45" index="91" />
      <Unknown dependencies="34 35 36 40 41 42 43 44 45" index="92" />
      <Unknown dependencies="34 35 36 40 41 42 43 44 45" index="93" />
      <Unknown dependencies="34 35 36 40 41 42 43 44 45" index="94" />
      <Unknown dependencies="34 35 36 40 41 42 43 44 45" index="95" />
      <Unknown dependencies="" index="96" />
      <Unknown dependencies="" index="97" />
    </Outputs>
    <InitialUnknowns>
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="46" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="47" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="48" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="49" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="50" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="51" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="52" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="53" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="54" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="55" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="56" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="57" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="58" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="59" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="60" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="61" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="62" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="63" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="64" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="65" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="66" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="67" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="68" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="69" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="70" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="71" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="72" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="73" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="74" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="75" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="76" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="77" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="78" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="79" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="80" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="81" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="82" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 40 41 42 43 44 45 98 99" index="83" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 40 41 42 43 44 45 98 99" index="84" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 40 41 42 43 44 45 98 99" index="85" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 40 41 42 43 44 45 98 99" index="86" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 40 41 42 43 44 45 98 99" index="87" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 40 41 42 43 44 45 98 99" index="88" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 40 41 42 43 44 45 98 99" index="89" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 40 41 42 43 44 45 98 99" index="90" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 40 41 42 43 44 45 98 99" index="91" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 40 41 42 43 44 45 98 99" index="92" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 40 41 42 43 44 45 98 99" index="93" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 40 41 42 43 44 45 98 99" index="94" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 40 41 42 43 44 45 98 99" index="95" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="96" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 98 99" index="97" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
