<fmiModelDescription author="wmr-fmi" copyright="See Embedded FMU's copyrights." description="FMUContainer with Trajectory, Controller, OmniPlatform, WheelTraction1, WheelTraction2, WheelTraction3, TerrainContact, StabilityMonitor" fmiVersion="2.0" license="Proprietary" modelName="Omni3Flat" variableNamingConvention="structured">
  <CoSimulation canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="false" canHandleVariableCommunicationStepSize="true" canNotUseMemoryManagementFunctions="true" canSerializeFMUstate="false" modelIdentifier="Omni3Flat" needsExecutionTool="true" providesDirectionalDerivative="false" />
  <LogCategories>
    <Category description="Info log messages." name="Info" />
    <Category description="Error log messages." name="Error" />
  </LogCategories>
  <DefaultExperiment startTime="0.0" stepSize="0.00025" stopTime="16.755" />
  <ModelVariables>
    <ScalarVariable causality="independent" name="time" valueReference="0">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="desired x at the current time" name="trajectory.x_ref" valueReference="1" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="desired y at the current time" name="trajectory.y_ref" valueReference="2" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="desired psi at the current time" name="trajectory.psi_ref" valueReference="3" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="desired vx at the current time" name="trajectory.vx_ref" valueReference="4" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="desired vy at the current time" name="trajectory.vy_ref" valueReference="5" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="desired psi_dot at the current time" name="trajectory.psi_dot_ref" valueReference="6" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="desired ax at the current time" name="trajectory.ax_ref" valueReference="7" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="desired ay at the current time" name="trajectory.ay_ref" valueReference="8" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="desired psi_ddot at the current time" name="trajectory.psi_ddot_ref" valueReference="9" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="x in {0} (state)" name="omniplatform.x" valueReference="10" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="y in {0} (state)" name="omniplatform.y" valueReference="11" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="psi in {0} (state)" name="omniplatform.psi" valueReference="12" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="vx in {0} (state)" name="omniplatform.vx" valueReference="13" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="vy in {0} (state)" name="omniplatform.vy" valueReference="14" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="psi_dot in {0} (state)" name="omniplatform.psi_dot" valueReference="15" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="torque on wheel 1" name="controller.tau[1]" valueReference="16" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="spin rate of wheel 1 (state)" name="omniplatform.omega[1]" valueReference="17" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="wheel 1 centre speed along its rolling direction" name="omniplatform.v_roll[1]" valueReference="18" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="normal load on wheel 1 (negative: the wheel would lift off)" name="terraincontact.N[1]" valueReference="19" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="tractive force along the rolling direction" name="wheeltraction1.F_t" valueReference="20" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="torque on wheel 2" name="controller.tau[2]" valueReference="21" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="spin rate of wheel 2 (state)" name="omniplatform.omega[2]" valueReference="22" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="wheel 2 centre speed along its rolling direction" name="omniplatform.v_roll[2]" valueReference="23" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="normal load on wheel 2 (negative: the wheel would lift off)" name="terraincontact.N[2]" valueReference="24" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="tractive force along the rolling direction" name="wheeltraction2.F_t" valueReference="25" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="torque on wheel 3" name="controller.tau[3]" valueReference="26" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="spin rate of wheel 3 (state)" name="omniplatform.omega[3]" valueReference="27" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="wheel 3 centre speed along its rolling direction" name="omniplatform.v_roll[3]" valueReference="28" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="normal load on wheel 3 (negative: the wheel would lift off)" name="terraincontact.N[3]" valueReference="29" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="tractive force along the rolling direction" name="wheeltraction3.F_t" valueReference="30" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="CoM acceleration x in {0}" name="omniplatform.ax" valueReference="31" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="CoM acceleration y in {0}" name="omniplatform.ay" valueReference="32" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="in-plane gravity x in {0}" name="terraincontact.g_plane.x" valueReference="33" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="in-plane gravity y in {0}" name="terraincontact.g_plane.y" valueReference="34" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="gravity component into the plane" name="terraincontact.g_normal" valueReference="35" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="contact point 1, x in {0}" name="terraincontact.contact[1].x" valueReference="36" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="contact point 1, y in {0}" name="terraincontact.contact[1].y" valueReference="37" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="contact point 1, z in {0} (on the plane)" name="terraincontact.contact[1].z" valueReference="38" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="contact point 2, x in {0}" name="terraincontact.contact[2].x" valueReference="39" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="contact point 2, y in {0}" name="terraincontact.contact[2].y" valueReference="40" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="contact point 2, z in {0} (on the plane)" name="terraincontact.contact[2].z" valueReference="41" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="contact point 3, x in {0}" name="terraincontact.contact[3].x" valueReference="42" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="contact point 3, y in {0}" name="terraincontact.contact[3].y" valueReference="43" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="contact point 3, z in {0} (on the plane)" name="terraincontact.contact[3].z" valueReference="44" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="CoM x in {0}" name="terraincontact.com.x" valueReference="45" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="net force at the CoM, x (support reactions excluded)" name="omniplatform.f_r.x" valueReference="46" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="net moment about the CoM, x (0: planar motion)" name="omniplatform.n_r.x" valueReference="47" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="CoM y in {0}" name="terraincontact.com.y" valueReference="48" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="net force at the CoM, y (support reactions excluded)" name="omniplatform.f_r.y" valueReference="49" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="net moment about the CoM, y (0: planar motion)" name="omniplatform.n_r.y" valueReference="50" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="CoM height above the plane" name="terraincontact.com.z" valueReference="51" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="net force at the CoM, z" name="omniplatform.f_r.z" valueReference="52" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="net moment about the CoM, z" name="omniplatform.n_r.z" valueReference="53" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="input" description="disturbance force x in {0} at the CoM" name="F_dist.x" valueReference="54" variability="continuous">
      <Real start="0" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="disturbance force y in {0} at the CoM" name="F_dist.y" valueReference="55" variability="continuous">
      <Real start="0" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="disturbance moment about z" name="M_dist.z" valueReference="56" variability="continuous">
      <Real start="0" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="x in {0} (state)" name="x" valueReference="57" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="y in {0} (state)" name="y" valueReference="58" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="psi in {0} (state)" name="psi" valueReference="59" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="vx in {0} (state)" name="vx" valueReference="60" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="vy in {0} (state)" name="vy" valueReference="61" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="psi_dot in {0} (state)" name="psi_dot" valueReference="62" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="torque on wheel 1" name="tau[1]" valueReference="63" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="torque on wheel 2" name="tau[2]" valueReference="64" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="torque on wheel 3" name="tau[3]" valueReference="65" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="tractive force along the rolling direction" name="F_t[1]" valueReference="66" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="tractive force along the rolling direction" name="F_t[2]" valueReference="67" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="tractive force along the rolling direction" name="F_t[3]" valueReference="68" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="overall measure min(theta_i) |f_r| (weighted: N.m)" name="xi" valueReference="69" variability="continuous">
      <Real />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="58" />
      <Unknown index="59" />
      <Unknown index="60" />
      <Unknown index="61" />
      <Unknown index="62" />
      <Unknown index="63" />
      <Unknown index="64" />
      <Unknown index="65" />
      <Unknown index="66" />
      <Unknown index="67" />
      <Unknown index="68" />
      <Unknown index="69" />
      <Unknown index="70" />
    </Outputs>
    <InitialUnknowns>
      <Unknown index="58" />
      <Unknown index="59" />
      <Unknown index="60" />
      <Unknown index="61" />
      <Unknown index="62" />
      <Unknown index="63" />
      <Unknown index="64" />
      <Unknown index="65" />
      <Unknown index="66" />
      <Unknown index="67" />
      <Unknown index="68" />
      <Unknown index="69" />
      <Unknown index="70" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
