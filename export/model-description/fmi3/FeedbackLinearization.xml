<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FeedbackLinearization" instantiationToken="{1ddd7047-ce05-9729-75cc-c654a3a335ee}" description="Feedback-linearization controller of the single-wheel robot (torque strategy, Fateh and Keighobadi section 3)" author="The unicycle-fmu authors" version="0.1.0" copyright="Copyright (c) 2026 the unicycle-fmu authors" license="MIT OR Apache-2.0" generationTool="unicycle-fmu model-description" generationDateAndTime="2026-12-16T00:00:00Z" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="FeedbackLinearization" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="FeedbackLinearization" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, refused values, failed computations (always logged)"/>
    <Category name="logStatusDiscard" description="Discarded steps: a fall, a singular system, a non-finite state (always logged)"/>
    <Category name="logEvents" description="Initialization and step summaries: initial state, integrator statistics"/>
    <Category name="logCalls" description="Every fmi2 function call with its arguments (very verbose; enable explicitly)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="5" tolerance="0.00000001" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="kp1" valueReference="0" description="Proportional gain of the roll (beta) loop" causality="parameter" variability="fixed" initial="exact" unit="1/s2" start="81" min="0"/>
    <Float64 name="kd1" valueReference="1" description="Derivative gain of the roll (beta) loop" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="18" min="0"/>
    <Float64 name="kp2" valueReference="2" description="Proportional gain of the pitch (xi) loop" causality="parameter" variability="fixed" initial="exact" unit="1/s2" start="64" min="0"/>
    <Float64 name="kd2" valueReference="3" description="Derivative gain of the pitch (xi) loop" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="16" min="0"/>
    <Float64 name="torque_limit" valueReference="4" description="Each output torque is clamped to +-torque_limit when use_torque_limit is true" causality="parameter" variability="fixed" initial="exact" unit="N.m" start="100" min="0"/>
    <Int32 name="equations" valueReference="5" description="Integer switch, internal model of the law: 1 = equations as printed in the paper; 2 = physically consistent variant" causality="parameter" variability="fixed" initial="exact" start="1" min="1" max="2"/>
    <Float64 name="M" valueReference="6" description="Big wheel mass" causality="parameter" variability="fixed" initial="exact" unit="kg" start="15.02" min="0"/>
    <Float64 name="m" valueReference="7" description="Mass of one of the 32 small wheels" causality="parameter" variability="fixed" initial="exact" unit="kg" start="0.1" min="0"/>
    <Float64 name="m_s" valueReference="8" description="Seat plus rider mass" causality="parameter" variability="fixed" initial="exact" unit="kg" start="17.87" min="0"/>
    <Float64 name="R" valueReference="9" description="Big wheel radius" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.25" min="0"/>
    <Float64 name="r" valueReference="10" description="Small wheel radius" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.015" min="0"/>
    <Float64 name="L" valueReference="11" description="Distance from the wheel centre to the seat&apos;s centre of mass" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.28" min="0"/>
    <Float64 name="I_Bz" valueReference="12" description="Big wheel inertia about z (paper I_WBigz)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.15" min="0"/>
    <Float64 name="I_Bx" valueReference="13" description="Big wheel inertia about x (paper I_WBigx)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.13" min="0"/>
    <Float64 name="I_wx" valueReference="14" description="Small wheel inertia about x (paper I_Wsmallx, as printed)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="1.76" min="0"/>
    <Float64 name="I_wz" valueReference="15" description="Small wheel inertia about z (paper I_Wsmallz, as printed; unused by equations = 2)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="1.74" min="0"/>
    <Float64 name="I_Sx" valueReference="16" description="Seat inertia about x" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.000125" min="0"/>
    <Float64 name="I_Sz" valueReference="17" description="Seat inertia about z" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.000625" min="0"/>
    <Float64 name="g" valueReference="18" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact" unit="m/s2" start="9.81" min="0"/>
    <Float64 name="theta" valueReference="19" description="Rotation angle of the big wheel" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="psi" valueReference="20" description="Rotation angle of the small wheels" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="beta" valueReference="21" description="Roll: left-right lean" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="xi" valueReference="22" description="Pitch: forward-back lean" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="theta_dot" valueReference="23" description="Rate of theta" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="psi_dot" valueReference="24" description="Rate of psi" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="beta_dot" valueReference="25" description="Roll rate" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="xi_dot" valueReference="26" description="Pitch rate" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="beta_ref" valueReference="27" description="Roll reference (held constant between steps)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="xi_ref" valueReference="28" description="Pitch reference (held constant between steps)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="T_theta" valueReference="29" description="Torque on the big wheel" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="T_psi" valueReference="30" description="Torque on the small wheels" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Boolean name="use_torque_limit" valueReference="31" description="Whether torque_limit clamps each output torque; false = no limit" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="time" valueReference="32" description="Simulation time" causality="independent" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="29" dependencies="19 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="30" dependencies="19 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="29" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 21 22 23 24 25 26 27 28 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="30" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 21 22 23 24 25 26 27 28 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
