<fmiModelDescription author="wmr-fmi" description="Longitudinal wheel traction F_t = mu(slip) * N (one wheel)" fmiVersion="2.0" modelName="WheelTraction" variableNamingConvention="structured">
  <CoSimulation canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUstate="true" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" canNotUseMemoryManagementFunctions="true" canSerializeFMUstate="true" modelIdentifier="WheelTraction" needsExecutionTool="true" />
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit />
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2" />
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1" />
    </Unit>
    <Unit name="N.s/rad">
      <BaseUnit kg="1" m="1" rad="-1" s="-1" />
    </Unit>
    <Unit name="m">
      <BaseUnit m="1" />
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1" />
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
  <DefaultExperiment startTime="0.0" stepSize="0.00025" stopTime="16.755" />
  <ModelVariables>
    <ScalarVariable causality="parameter" description="wheel radius (&gt; 0)" name="r" valueReference="0" variability="fixed">
      <Real max="10.0" min="0.0" start="0.1" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="adhesion model: 0 peaked (lecture), 1 Burckhardt, 2 Pacejka, 3 Dugoff" name="model" valueReference="1" variability="fixed">
      <Integer max="3" min="0" start="0" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="peak adhesion (models 0, 2, 3; &gt; 0)" name="mu_peak" valueReference="2" variability="fixed">
      <Real max="2.0" min="0.0" start="0.8" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="slip at the peak (model 0; in (0, 1))" name="slip_peak" valueReference="3" variability="fixed">
      <Real max="1.0" min="0.0" start="0.1" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="mu(1)/mu_peak (model 0; in (0, 1])" name="slide_ratio" valueReference="4" variability="fixed">
      <Real max="1.0" min="0.0" start="0.7" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="Burckhardt c1 (model 1; &gt; 0)" name="c1" valueReference="5" variability="fixed">
      <Real max="10.0" min="0.0" start="1.2801" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="Burckhardt c2 (model 1; &gt; 0)" name="c2" valueReference="6" variability="fixed">
      <Real max="1000.0" min="0.0" start="23.99" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="Burckhardt c3 (model 1)" name="c3" valueReference="7" variability="fixed">
      <Real max="10.0" min="0.0" start="0.52" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="Pacejka stiffness factor (model 2; &gt; 0)" name="B" valueReference="8" variability="fixed">
      <Real max="1000.0" min="0.0" start="10" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="Pacejka shape factor (model 2; in (0, 2])" name="C" valueReference="9" variability="fixed">
      <Real max="2.0" min="0.0" start="1.9" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="Pacejka curvature factor (model 2; &lt;= 1)" name="E" valueReference="10" variability="fixed">
      <Real max="1.0" min="-100.0" start="0.97" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="Dugoff stiffness per unit load (model 3; &gt; 0)" name="c_stiff" valueReference="11" variability="fixed">
      <Real max="1000.0" min="0.0" start="10" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="Dugoff friction decay with slip (model 3; in [0, 1))" name="decay" valueReference="12" variability="fixed">
      <Real max="1.0" min="0.0" start="0" unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="slip regularisation speed (&gt; 0): denominator max(|r omega|, |v|, v_eps)" name="v_eps" valueReference="13" variability="fixed">
      <Real max="100.0" min="0.0" start="0.1" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="parameter" description="relaxation length of the transient slip (0: the lecture's algebraic slip; &gt; 0: slip is a state, F_t does not feed through from omega, v_roll)" name="sigma" valueReference="14" variability="fixed">
      <Real max="100.0" min="0.0" start="0" unit="m" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel spin rate" name="omega" valueReference="15" variability="continuous">
      <Real start="0" unit="rad/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="wheel-centre velocity along the rolling direction" name="v_roll" valueReference="16" variability="continuous">
      <Real start="0" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="normal load (negative: lifted off, no force)" name="N" valueReference="17" variability="continuous">
      <Real start="0" unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="input" description="lateral sliding velocity of the contact point (combined slip on a friction circle; 0: the longitudinal model, bit for bit)" name="v_lat" valueReference="18" variability="continuous">
      <Real start="0" unit="m/s" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="tractive force along the rolling direction" name="F_t" valueReference="19" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="slip ratio lambda in [-1, 1] (longitudinal, also with v_lat != 0)" name="slip" valueReference="20" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="adhesion coefficient used" name="mu" valueReference="21" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="lateral force, opposing v_lat (0 when v_lat = 0 or sigma &gt; 0)" name="F_lat" valueReference="22" variability="continuous">
      <Real unit="N" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="dF_t/domega at the current inputs (interface Jacobian for OmniPlatform's and WMR3Platform's linearised couplings; 0 when sigma &gt; 0)" name="dF_t_domega" valueReference="23" variability="continuous">
      <Real unit="N.s/rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="dF_t/dv_roll at the current inputs (0 when sigma &gt; 0)" name="dF_t_dv_roll" valueReference="24" variability="continuous">
      <Real unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="dF_t/dv_lat of the combined-slip law at the current inputs (WMR3Platform's linearised coupling; 0 when sigma &gt; 0)" name="dF_t_dv_lat" valueReference="25" variability="continuous">
      <Real unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="dF_lat/domega of the combined-slip law at the current inputs (WMR3Platform's linearised coupling; 0 when sigma &gt; 0)" name="dF_lat_domega" valueReference="26" variability="continuous">
      <Real unit="N.s/rad" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="dF_lat/dv_roll of the combined-slip law at the current inputs (WMR3Platform's linearised coupling; 0 when sigma &gt; 0)" name="dF_lat_dv_roll" valueReference="27" variability="continuous">
      <Real unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="dF_lat/dv_lat of the combined-slip law at the current inputs (WMR3Platform's linearised coupling; 0 when sigma &gt; 0)" name="dF_lat_dv_lat" valueReference="28" variability="continuous">
      <Real unit="N.s/m" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="dF_t/dN (the traction coefficient) of the combined-slip law at the current inputs (WMR3Platform's linearised coupling; 0 when sigma &gt; 0)" name="dF_t_dN" valueReference="29" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="dF_lat/dN of the combined-slip law at the current inputs (WMR3Platform's linearised coupling; 0 when sigma &gt; 0)" name="dF_lat_dN" valueReference="30" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
    <ScalarVariable causality="output" description="largest adhesion coefficient of the curve (the coupling's clip)" name="mu_max" valueReference="31" variability="continuous">
      <Real unit="1" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown dependencies="16 17 18 19" index="20" />
      <Unknown dependencies="16 17" index="21" />
      <Unknown dependencies="16 17 19" index="22" />
      <Unknown dependencies="16 17 18 19" index="23" />
      <Unknown dependencies="16 17 18 19" index="24" />
      <Unknown dependencies="16 17 18 19" index="25" />
      <Unknown dependencies="16 17 18 19" index="26" />
      <Unknown dependencies="16 17 18 19" index="27" />
      <Unknown dependencies="16 17 18 19" index="28" />
      <Unknown dependencies="16 17 18 19" index="29" />
      <Unknown dependencies="16 17 19" index="30" />
      <Unknown dependencies="16 17 19" index="31" />
      <Unknown dependencies="" index="32" />
    </Outputs>
    <InitialUnknowns>
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19" index="20" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" index="21" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 19" index="22" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19" index="23" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19" index="24" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19" index="25" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19" index="26" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19" index="27" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19" index="28" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19" index="29" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 19" index="30" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 19" index="31" />
      <Unknown dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15" index="32" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
