<fmiModelDescription author="wmr-fmi" copyright="See Embedded FMU's copyrights." description="FMUContainer with TorqueProfile, WMR3NoSlip, StabilityMonitor" fmiVersion="2.0" license="Proprietary" modelName="WMR3NoSlipRobot" variableNamingConvention="structured">
  <CoSimulation canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="false" canHandleVariableCommunicationStepSize="true" canNotUseMemoryManagementFunctions="true" canSerializeFMUstate="false" modelIdentifier="WMR3NoSlipRobot" needsExecutionTool="true" providesDirectionalDerivative="false" />
  <LogCategories>
    <Category description="Info log messages." name="Info" />
    <Category description="Error log messages." name="Error" />
  </LogCategories>
  <DefaultExperiment startTime="0.0" stepSize="0.05" stopTime="10.0" />
  <ModelVariables>
    <ScalarVariable causality="independent" name="time" valueReference="0">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="torque on rear wheel 1 (theta_1): a_1 + b_1 t" name="torqueprofile.tau[1]" valueReference="1" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="d tau_1 / dt = b_1 (for a first-order hold downstream)" name="torqueprofile.tau_rate[1]" valueReference="2" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="ground contact point of wheel 1, x" name="wmr3noslip.contact[1].x" valueReference="3" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="ground contact point of wheel 1, y" name="wmr3noslip.contact[1].y" valueReference="4" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="ground contact point of wheel 1, z" name="wmr3noslip.contact[1].z" valueReference="5" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="torque on rear wheel 2 (theta_2): a_2 + b_2 t" name="torqueprofile.tau[2]" valueReference="6" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="d tau_2 / dt = b_2 (for a first-order hold downstream)" name="torqueprofile.tau_rate[2]" valueReference="7" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="ground contact point of wheel 2, x" name="wmr3noslip.contact[2].x" valueReference="8" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="ground contact point of wheel 2, y" name="wmr3noslip.contact[2].y" valueReference="9" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="ground contact point of wheel 2, z" name="wmr3noslip.contact[2].z" valueReference="10" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="torque on front steering (phi_3): a_3 + b_3 t" name="torqueprofile.tau[3]" valueReference="11" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="d tau_3 / dt = b_3 (for a first-order hold downstream)" name="torqueprofile.tau_rate[3]" valueReference="12" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="ground contact point of wheel 3, x" name="wmr3noslip.contact[3].x" valueReference="13" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="ground contact point of wheel 3, y" name="wmr3noslip.contact[3].y" valueReference="14" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="ground contact point of wheel 3, z" name="wmr3noslip.contact[3].z" valueReference="15" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="centre of mass of the robot, x" name="wmr3noslip.com.x" valueReference="16" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="net force at the CoM (no support reactions), x" name="wmr3noslip.f_r.x" valueReference="17" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="net moment about the CoM (no reactions), x" name="wmr3noslip.n_r.x" valueReference="18" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="centre of mass of the robot, y" name="wmr3noslip.com.y" valueReference="19" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="net force at the CoM (no support reactions), y" name="wmr3noslip.f_r.y" valueReference="20" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="net moment about the CoM (no reactions), y" name="wmr3noslip.n_r.y" valueReference="21" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="centre of mass of the robot, z" name="wmr3noslip.com.z" valueReference="22" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="net force at the CoM (no support reactions), z" name="wmr3noslip.f_r.z" valueReference="23" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="local" description="net moment about the CoM (no reactions), z" name="wmr3noslip.n_r.z" valueReference="24" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="input" description="disturbance force at the CoM, {0}" name="F_dist.x" valueReference="25" variability="continuous">
      <Real start="0" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="disturbance force at the CoM, {0}" name="F_dist.y" valueReference="26" variability="continuous">
      <Real start="0" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="disturbance force at the CoM, {0}" name="F_dist.z" valueReference="27" variability="continuous">
      <Real start="0" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="disturbance moment at the CoM, {0}" name="M_dist.x" valueReference="28" variability="continuous">
      <Real start="0" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="disturbance moment at the CoM, {0}" name="M_dist.y" valueReference="29" variability="continuous">
      <Real start="0" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="disturbance moment at the CoM, {0}" name="M_dist.z" valueReference="30" variability="continuous">
      <Real start="0" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="platform centroid x in {0} (state)" name="x_c" valueReference="31" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="platform centroid y in {0} (state)" name="y_c" valueReference="32" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="platform centroid z in {0} (state)" name="z_c" valueReference="33" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="yaw (Z) in {0} (state)" name="gamma" valueReference="34" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="pitch (Y) in {0} (state)" name="beta" valueReference="35" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="roll (X) in {0} (state)" name="alpha" valueReference="36" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="torque on rear wheel 1 (theta_1): a_1 + b_1 t" name="tau[1]" valueReference="37" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="torque on rear wheel 2 (theta_2): a_2 + b_2 t" name="tau[2]" valueReference="38" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="torque on front steering (phi_3): a_3 + b_3 t" name="tau[3]" valueReference="39" variability="continuous">
      <Real />
    </ScalarVariable>
    <ScalarVariable causality="output" description="overall measure min(theta_i) |f_r| (weighted: N.m)" name="xi" valueReference="40" variability="continuous">
      <Real />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="32" />
      <Unknown index="33" />
      <Unknown index="34" />
      <Unknown index="35" />
      <Unknown index="36" />
      <Unknown index="37" />
      <Unknown index="38" />
      <Unknown index="39" />
      <Unknown index="40" />
      <Unknown index="41" />
    </Outputs>
    <InitialUnknowns>
      <Unknown index="32" />
      <Unknown index="33" />
      <Unknown index="34" />
      <Unknown index="35" />
      <Unknown index="36" />
      <Unknown index="37" />
      <Unknown index="38" />
      <Unknown index="39" />
      <Unknown index="40" />
      <Unknown index="41" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
