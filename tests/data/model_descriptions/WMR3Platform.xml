<fmiModelDescription author="wmr-fmi" description="Three-wheeled torus robot bodies (no contact constraints), contact forces in" fmiVersion="2.0" modelName="WMR3Platform" variableNamingConvention="structured">
  <CoSimulation canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canSerializeFMUstate="true" modelIdentifier="WMR3Platform" needsExecutionTool="true" />
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit />
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1" />
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2" />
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
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1" />
    </Unit>
    <Unit name="N.s/rad">
      <BaseUnit kg="1" m="1" rad="-1" s="-1" />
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
    <ScalarVariable causality="parameter" description="RK4 sub-steps per communication step" name="n_sub" valueReference="28" variability="fixed">
      <Integer max="10000" min="1" start="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="actuator torque on rear wheel 1" name="tau[1]" valueReference="29" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="actuator torque on rear wheel 2" name="tau[2]" valueReference="30" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="actuator torque on front steering" name="tau[3]" valueReference="31" variability="continuous">
      <Real start="0" unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="contact force on wheel 1, x in {0}" name="F_c[1].x" valueReference="32" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="contact force on wheel 1, y in {0}" name="F_c[1].y" valueReference="33" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="contact force on wheel 1, z in {0}" name="F_c[1].z" valueReference="34" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="contact force on wheel 2, x in {0}" name="F_c[2].x" valueReference="35" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="contact force on wheel 2, y in {0}" name="F_c[2].y" valueReference="36" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="contact force on wheel 2, z in {0}" name="F_c[2].z" valueReference="37" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="contact force on wheel 3, x in {0}" name="F_c[3].x" valueReference="38" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="contact force on wheel 3, y in {0}" name="F_c[3].y" valueReference="39" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="contact force on wheel 3, z in {0}" name="F_c[3].z" valueReference="40" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="point where F_c[1] acts, x in {0}" name="p[1].x" valueReference="41" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="point where F_c[1] acts, y in {0}" name="p[1].y" valueReference="42" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="point where F_c[1] acts, z in {0}" name="p[1].z" valueReference="43" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="point where F_c[2] acts, x in {0}" name="p[2].x" valueReference="44" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="point where F_c[2] acts, y in {0}" name="p[2].y" valueReference="45" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="point where F_c[2] acts, z in {0}" name="p[2].z" valueReference="46" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="point where F_c[3] acts, x in {0}" name="p[3].x" valueReference="47" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="point where F_c[3] acts, y in {0}" name="p[3].y" valueReference="48" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="point where F_c[3] acts, z in {0}" name="p[3].z" valueReference="49" variability="continuous">
      <Real start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="platform centroid x in {0} (state)" name="x_c" valueReference="50" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="platform centroid y in {0} (state)" name="y_c" valueReference="51" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="platform centroid z in {0} (state)" name="z_c" valueReference="52" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="yaw (Z) in {0} (state)" name="gamma" valueReference="53" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="pitch (Y) in {0} (state)" name="beta" valueReference="54" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="roll (X) in {0} (state)" name="alpha" valueReference="55" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 1 rotation (state)" name="theta[1]" valueReference="56" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 2 rotation (state)" name="theta[2]" valueReference="57" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 3 rotation (state)" name="theta[3]" valueReference="58" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 1 rotation rate (state)" name="theta_dot[1]" valueReference="59" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 2 rotation rate (state)" name="theta_dot[2]" valueReference="60" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 3 rotation rate (state)" name="theta_dot[3]" valueReference="61" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="lateral tilt of rear wheel 1 (state)" name="delta[1]" valueReference="62" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="lateral tilt of rear wheel 2 (state)" name="delta[2]" valueReference="63" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="front steering angle (state)" name="phi_3" valueReference="64" variability="continuous">
      <Real unit="rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="front steering rate (state)" name="phi_3_dot" valueReference="65" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 1 centre, x in {0} (state)" name="c[1].x" valueReference="66" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 1 centre, y in {0} (state)" name="c[1].y" valueReference="67" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 1 centre, z in {0} (state)" name="c[1].z" valueReference="68" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 2 centre, x in {0} (state)" name="c[2].x" valueReference="69" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 2 centre, y in {0} (state)" name="c[2].y" valueReference="70" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 2 centre, z in {0} (state)" name="c[2].z" valueReference="71" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 3 centre, x in {0} (state)" name="c[3].x" valueReference="72" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 3 centre, y in {0} (state)" name="c[3].y" valueReference="73" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 3 centre, z in {0} (state)" name="c[3].z" valueReference="74" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 1 axle direction, x in {0} (state)" name="axle[1].x" valueReference="75" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 1 axle direction, y in {0} (state)" name="axle[1].y" valueReference="76" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 1 axle direction, z in {0} (state)" name="axle[1].z" valueReference="77" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 2 axle direction, x in {0} (state)" name="axle[2].x" valueReference="78" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 2 axle direction, y in {0} (state)" name="axle[2].y" valueReference="79" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 2 axle direction, z in {0} (state)" name="axle[2].z" valueReference="80" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 3 axle direction, x in {0} (state)" name="axle[3].x" valueReference="81" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 3 axle direction, y in {0} (state)" name="axle[3].y" valueReference="82" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 3 axle direction, z in {0} (state)" name="axle[3].z" valueReference="83" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 1 centre velocity, x in {0} (state)" name="v_c[1].x" valueReference="84" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 1 centre velocity, y in {0} (state)" name="v_c[1].y" valueReference="85" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 1 centre velocity, z in {0} (state)" name="v_c[1].z" valueReference="86" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 2 centre velocity, x in {0} (state)" name="v_c[2].x" valueReference="87" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 2 centre velocity, y in {0} (state)" name="v_c[2].y" valueReference="88" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 2 centre velocity, z in {0} (state)" name="v_c[2].z" valueReference="89" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 3 centre velocity, x in {0} (state)" name="v_c[3].x" valueReference="90" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 3 centre velocity, y in {0} (state)" name="v_c[3].y" valueReference="91" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 3 centre velocity, z in {0} (state)" name="v_c[3].z" valueReference="92" variability="continuous">
      <Real unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 1 angular velocity, x in {0} (state)" name="w[1].x" valueReference="93" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 1 angular velocity, y in {0} (state)" name="w[1].y" valueReference="94" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 1 angular velocity, z in {0} (state)" name="w[1].z" valueReference="95" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 2 angular velocity, x in {0} (state)" name="w[2].x" valueReference="96" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 2 angular velocity, y in {0} (state)" name="w[2].y" valueReference="97" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 2 angular velocity, z in {0} (state)" name="w[2].z" valueReference="98" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 3 angular velocity, x in {0} (state)" name="w[3].x" valueReference="99" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 3 angular velocity, y in {0} (state)" name="w[3].y" valueReference="100" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="wheel 3 angular velocity, z in {0} (state)" name="w[3].z" valueReference="101" variability="continuous">
      <Real unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of mass of the robot, x" name="com.x" valueReference="102" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of mass of the robot, y" name="com.y" valueReference="103" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="centre of mass of the robot, z" name="com.z" valueReference="104" variability="continuous">
      <Real unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="net force at the CoM (no support reactions), x" name="f_r.x" valueReference="105" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="net force at the CoM (no support reactions), y" name="f_r.y" valueReference="106" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="net force at the CoM (no support reactions), z" name="f_r.z" valueReference="107" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="net moment about the CoM (no reactions), x" name="n_r.x" valueReference="108" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="net moment about the CoM (no reactions), y" name="n_r.y" valueReference="109" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="net moment about the CoM (no reactions), z" name="n_r.z" valueReference="110" variability="continuous">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="1: start at rest in static equilibrium on the contact springs (wmr3_compliant.compliant_equilibrium with k_n); 0: wheels touching (gap 0)" name="start_on_springs" valueReference="111" variability="fixed">
      <Integer max="1" min="0" start="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="contact stiffness of the start on the springs (set it to TorusContact's k_n)" name="k_n" valueReference="112" variability="fixed">
      <Real max="1000000000000.0" min="1e-06" start="100000" unit="N/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="ground normal at p[1], x in {0} (TorusContact n; the linearised coupling's tangent plane)" name="n[1].x" valueReference="113" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="ground normal at p[1], y in {0} (TorusContact n; the linearised coupling's tangent plane)" name="n[1].y" valueReference="114" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="ground normal at p[1], z in {0} (TorusContact n; the linearised coupling's tangent plane)" name="n[1].z" valueReference="115" variability="continuous">
      <Real start="1" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="ground normal at p[2], x in {0} (TorusContact n; the linearised coupling's tangent plane)" name="n[2].x" valueReference="116" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="ground normal at p[2], y in {0} (TorusContact n; the linearised coupling's tangent plane)" name="n[2].y" valueReference="117" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="ground normal at p[2], z in {0} (TorusContact n; the linearised coupling's tangent plane)" name="n[2].z" valueReference="118" variability="continuous">
      <Real start="1" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="ground normal at p[3], x in {0} (TorusContact n; the linearised coupling's tangent plane)" name="n[3].x" valueReference="119" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="ground normal at p[3], y in {0} (TorusContact n; the linearised coupling's tangent plane)" name="n[3].y" valueReference="120" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="ground normal at p[3], z in {0} (TorusContact n; the linearised coupling's tangent plane)" name="n[3].z" valueReference="121" variability="continuous">
      <Real start="1" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 1: TorusContact's dN/dgap on the contact branch (0 on all three wheels: F_c held over the step; else the linearised coupling, see README)" name="dN_dgap[1]" valueReference="122" variability="continuous">
      <Real start="0" unit="N/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 2: TorusContact's dN/dgap on the contact branch (0 on all three wheels: F_c held over the step; else the linearised coupling, see README)" name="dN_dgap[2]" valueReference="123" variability="continuous">
      <Real start="0" unit="N/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 3: TorusContact's dN/dgap on the contact branch (0 on all three wheels: F_c held over the step; else the linearised coupling, see README)" name="dN_dgap[3]" valueReference="124" variability="continuous">
      <Real start="0" unit="N/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 1: TorusContact's dN/dgap_rate on the contact branch" name="dN_dgap_rate[1]" valueReference="125" variability="continuous">
      <Real start="0" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 2: TorusContact's dN/dgap_rate on the contact branch" name="dN_dgap_rate[2]" valueReference="126" variability="continuous">
      <Real start="0" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 3: TorusContact's dN/dgap_rate on the contact branch" name="dN_dgap_rate[3]" valueReference="127" variability="continuous">
      <Real start="0" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 1: WheelTraction dF_t/domega at the step start" name="dF_t_domega[1]" valueReference="128" variability="continuous">
      <Real start="0" unit="N.s/rad" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 2: WheelTraction dF_t/domega at the step start" name="dF_t_domega[2]" valueReference="129" variability="continuous">
      <Real start="0" unit="N.s/rad" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 3: WheelTraction dF_t/domega at the step start" name="dF_t_domega[3]" valueReference="130" variability="continuous">
      <Real start="0" unit="N.s/rad" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 1: WheelTraction dF_t/dv_roll at the step start" name="dF_t_dv_roll[1]" valueReference="131" variability="continuous">
      <Real start="0" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 2: WheelTraction dF_t/dv_roll at the step start" name="dF_t_dv_roll[2]" valueReference="132" variability="continuous">
      <Real start="0" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 3: WheelTraction dF_t/dv_roll at the step start" name="dF_t_dv_roll[3]" valueReference="133" variability="continuous">
      <Real start="0" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 1: WheelTraction dF_t/dv_lat at the step start" name="dF_t_dv_lat[1]" valueReference="134" variability="continuous">
      <Real start="0" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 2: WheelTraction dF_t/dv_lat at the step start" name="dF_t_dv_lat[2]" valueReference="135" variability="continuous">
      <Real start="0" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 3: WheelTraction dF_t/dv_lat at the step start" name="dF_t_dv_lat[3]" valueReference="136" variability="continuous">
      <Real start="0" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 1: WheelTraction dF_lat/domega at the step start" name="dF_lat_domega[1]" valueReference="137" variability="continuous">
      <Real start="0" unit="N.s/rad" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 2: WheelTraction dF_lat/domega at the step start" name="dF_lat_domega[2]" valueReference="138" variability="continuous">
      <Real start="0" unit="N.s/rad" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 3: WheelTraction dF_lat/domega at the step start" name="dF_lat_domega[3]" valueReference="139" variability="continuous">
      <Real start="0" unit="N.s/rad" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 1: WheelTraction dF_lat/dv_roll at the step start" name="dF_lat_dv_roll[1]" valueReference="140" variability="continuous">
      <Real start="0" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 2: WheelTraction dF_lat/dv_roll at the step start" name="dF_lat_dv_roll[2]" valueReference="141" variability="continuous">
      <Real start="0" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 3: WheelTraction dF_lat/dv_roll at the step start" name="dF_lat_dv_roll[3]" valueReference="142" variability="continuous">
      <Real start="0" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 1: WheelTraction dF_lat/dv_lat at the step start" name="dF_lat_dv_lat[1]" valueReference="143" variability="continuous">
      <Real start="0" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 2: WheelTraction dF_lat/dv_lat at the step start" name="dF_lat_dv_lat[2]" valueReference="144" variability="continuous">
      <Real start="0" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 3: WheelTraction dF_lat/dv_lat at the step start" name="dF_lat_dv_lat[3]" valueReference="145" variability="continuous">
      <Real start="0" unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 1: WheelTraction dF_t/dN (traction coefficient) at the step start" name="dF_t_dN[1]" valueReference="146" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 2: WheelTraction dF_t/dN (traction coefficient) at the step start" name="dF_t_dN[2]" valueReference="147" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 3: WheelTraction dF_t/dN (traction coefficient) at the step start" name="dF_t_dN[3]" valueReference="148" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 1: WheelTraction dF_lat/dN at the step start" name="dF_lat_dN[1]" valueReference="149" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 2: WheelTraction dF_lat/dN at the step start" name="dF_lat_dN[2]" valueReference="150" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 3: WheelTraction dF_lat/dN at the step start" name="dF_lat_dN[3]" valueReference="151" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 1: WheelTraction's largest adhesion coefficient (clip)" name="mu_max[1]" valueReference="152" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 2: WheelTraction's largest adhesion coefficient (clip)" name="mu_max[2]" valueReference="153" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 3: WheelTraction's largest adhesion coefficient (clip)" name="mu_max[3]" valueReference="154" variability="continuous">
      <Real start="0" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 1: TorusContact's ground second fundamental form, xx" name="kappa_xx[1]" valueReference="155" variability="continuous">
      <Real start="0" unit="1/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 2: TorusContact's ground second fundamental form, xx" name="kappa_xx[2]" valueReference="156" variability="continuous">
      <Real start="0" unit="1/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 3: TorusContact's ground second fundamental form, xx" name="kappa_xx[3]" valueReference="157" variability="continuous">
      <Real start="0" unit="1/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 1: TorusContact's ground second fundamental form, xy" name="kappa_xy[1]" valueReference="158" variability="continuous">
      <Real start="0" unit="1/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 2: TorusContact's ground second fundamental form, xy" name="kappa_xy[2]" valueReference="159" variability="continuous">
      <Real start="0" unit="1/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 3: TorusContact's ground second fundamental form, xy" name="kappa_xy[3]" valueReference="160" variability="continuous">
      <Real start="0" unit="1/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 1: TorusContact's ground second fundamental form, yy" name="kappa_yy[1]" valueReference="161" variability="continuous">
      <Real start="0" unit="1/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 2: TorusContact's ground second fundamental form, yy" name="kappa_yy[2]" valueReference="162" variability="continuous">
      <Real start="0" unit="1/m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel 3: TorusContact's ground second fundamental form, yy" name="kappa_yy[3]" valueReference="163" variability="continuous">
      <Real start="0" unit="1/m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="kinetic + gravitational + tilt-spring energy of the bodies (contact springs excluded; state)" name="energy" valueReference="164" variability="continuous">
      <Real unit="J" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown dependencies="" index="83" />
      <Unknown dependencies="" index="84" />
      <Unknown dependencies="" index="85" />
      <Unknown dependencies="" index="86" />
      <Unknown dependencies="" index="87" />
      <Unknown dependencies="" index="88" />
      <Unknown dependencies="" index="89" />
      <Unknown dependencies="" index="90" />
      <Unknown dependencies="" index="91" />
      <Unknown dependencies="" index="92" />
      <Unknown dependencies="" index="93" />
      <Unknown dependencies="" index="94" />
      <Unknown dependencies="" index="95" />
      <Unknown dependencies="" index="96" />
      <Unknown dependencies="" index="97" />
      <Unknown dependencies="" index="98" />
      <Unknown dependencies="" index="99" />
      <Unknown dependencies="" index="100" />
      <Unknown dependencies="" index="101" />
      <Unknown dependencies="" index="102" />
      <Unknown dependencies="" index="103" />
      <Unknown dependencies="" index="104" />
      <Unknown dependencies="" index="105" />
      <Unknown dependencies="30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164" index="106" />
      <Unknown dependencies="30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164" index="107" />
      <Unknown dependencies="30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164" index="108" />
      <Unknown dependencies="30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164" index="109" />
      <Unknown dependencies="30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164" index="110" />
      <Unknown dependencies="30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164" index="111" />
      <Unknown dependencies="" index="165" />
    </Outputs>
    <InitialUnknowns>
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="51" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="52" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="53" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="54" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="55" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="56" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="57" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="58" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="59" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="60" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="61" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="62" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="63" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="64" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="65" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="66" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="67" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="68" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="69" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="70" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="71" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="72" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="73" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="74" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="75" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="76" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="77" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="78" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="79" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="80" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="81" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="82" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="83" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="84" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="85" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="86" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="87" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="88" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="89" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="90" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="91" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="92" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="93" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="94" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="95" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="96" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="97" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="98" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="99" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="100" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="101" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="102" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="103" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="104" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="105" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164" index="106" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164" index="107" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164" index="108" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164" index="109" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164" index="110" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164" index="111" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 112 113" index="165" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
