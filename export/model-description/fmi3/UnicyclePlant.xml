<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="UnicyclePlant" instantiationToken="{3192fa48-43ee-0bb2-e813-3dfca88eccf7}" description="Electrical single-wheel robot (Fateh and Keighobadi): 4-DOF omni-wheel unicycle with two DC motors, torque or voltage strategy" author="The unicycle-fmu authors" version="0.1.0" copyright="Copyright (c) 2026 the unicycle-fmu authors" license="MIT OR Apache-2.0" generationTool="unicycle-fmu model-description" generationDateAndTime="2026-12-16T00:00:00Z" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="UnicyclePlant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="UnicyclePlant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m/A">
      <BaseUnit kg="1" m="2" s="-2" A="-1"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="V.s/rad">
      <BaseUnit kg="1" m="2" s="-2" A="-1" rad="-1"/>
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
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, refused values, failed computations (always logged)"/>
    <Category name="logStatusDiscard" description="Discarded steps: a fall, a singular system, a non-finite state (always logged)"/>
    <Category name="logEvents" description="Initialization and step summaries: initial state, integrator statistics"/>
    <Category name="logCalls" description="Every fmi2 function call with its arguments (very verbose; enable explicitly)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.3" tolerance="0.00000001" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="M" valueReference="0" description="Big wheel mass" causality="parameter" variability="fixed" initial="exact" unit="kg" start="15.02" min="0"/>
    <Float64 name="m" valueReference="1" description="Mass of one of the 32 small wheels" causality="parameter" variability="fixed" initial="exact" unit="kg" start="0.1" min="0"/>
    <Float64 name="m_s" valueReference="2" description="Seat plus rider mass" causality="parameter" variability="fixed" initial="exact" unit="kg" start="17.87" min="0"/>
    <Float64 name="R" valueReference="3" description="Big wheel radius" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.25" min="0"/>
    <Float64 name="r" valueReference="4" description="Small wheel radius" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.015" min="0"/>
    <Float64 name="L" valueReference="5" description="Distance from the wheel centre to the seat&apos;s centre of mass" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.28" min="0"/>
    <Float64 name="I_Bz" valueReference="6" description="Big wheel inertia about z (paper I_WBigz)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.15" min="0"/>
    <Float64 name="I_Bx" valueReference="7" description="Big wheel inertia about x (paper I_WBigx)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.13" min="0"/>
    <Float64 name="I_wx" valueReference="8" description="Small wheel inertia about x (paper I_Wsmallx, as printed)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="1.76" min="0"/>
    <Float64 name="I_wz" valueReference="9" description="Small wheel inertia about z (paper I_Wsmallz, as printed; unused by equations = 2)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="1.74" min="0"/>
    <Float64 name="I_Sx" valueReference="10" description="Seat inertia about x" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.000125" min="0"/>
    <Float64 name="I_Sz" valueReference="11" description="Seat inertia about z" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.000625" min="0"/>
    <Float64 name="g" valueReference="12" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact" unit="m/s2" start="9.81" min="0"/>
    <Float64 name="k_m" valueReference="13" description="Motor torque constant (both motors)" causality="parameter" variability="fixed" initial="exact" unit="N.m/A" start="0.26" min="0"/>
    <Float64 name="k_b" valueReference="14" description="Motor back-EMF constant" causality="parameter" variability="fixed" initial="exact" unit="V.s/rad" start="0.01" min="0"/>
    <Float64 name="B_m" valueReference="15" description="Motor viscous friction" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" start="0.001" min="0"/>
    <Float64 name="J_m" valueReference="16" description="Motor rotor inertia" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.00002" min="0"/>
    <Float64 name="R_a" valueReference="17" description="Motor armature resistance" causality="parameter" variability="fixed" initial="exact" unit="Ohm" start="1.6" min="0"/>
    <Float64 name="n_gear" valueReference="18" description="Gear ratio n (the paper&apos;s r): wheel rate = -n x motor shaft speed" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.26" min="0"/>
    <Int32 name="actuation" valueReference="19" description="Integer switch: 1 = torque strategy (inputs T_theta, T_psi); 2 = voltage strategy (inputs v1, v2 drive the DC motors)" causality="parameter" variability="fixed" initial="exact" start="1" min="1" max="2"/>
    <Int32 name="equations" valueReference="20" description="Integer switch: 1 = equations of motion as printed in the paper; 2 = physically consistent variant (motors act on relative angles)" causality="parameter" variability="fixed" initial="exact" start="1" min="1" max="2"/>
    <Float64 name="d_amplitude" valueReference="21" description="Amplitude of the built-in disturbance voltage d_amplitude*sin(d_omega*t) on both motors (voltage strategy)" causality="parameter" variability="fixed" initial="exact" unit="V" start="0"/>
    <Float64 name="d_omega" valueReference="22" description="Angular frequency of the built-in disturbance voltage" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="0" min="0"/>
    <Float64 name="fall_angle" valueReference="23" description="The robot has fallen when |beta| or |xi| exceeds this: fmi2DoStep returns fmi2Discard" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" start="1.5707963267948966" min="0.000001" max="3.141592653589793"/>
    <Float64 name="rtol" valueReference="24" description="Relative tolerance of the Dormand-Prince 5(4) integrator" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.00000001" min="0.00000000000001" max="1"/>
    <Float64 name="atol" valueReference="25" description="Absolute tolerance of the integrator (on angles in rad and rates in rad/s alike)" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.0000000001" min="0.0000000000000001" max="1"/>
    <Float64 name="h_max" valueReference="26" description="Largest internal integrator step when use_h_max is true" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.001" min="0"/>
    <Float64 name="T_theta" valueReference="27" description="Torque on the big wheel (torque strategy)" causality="input" variability="continuous" unit="N.m" start="0"/>
    <Float64 name="T_psi" valueReference="28" description="Torque on the small wheels (torque strategy)" causality="input" variability="continuous" unit="N.m" start="0"/>
    <Float64 name="v1" valueReference="29" description="Voltage of motor 1, which drives the small wheels (roll actuator; voltage strategy)" causality="input" variability="continuous" unit="V" start="0"/>
    <Float64 name="v2" valueReference="30" description="Voltage of motor 2, which drives the big wheel (pitch actuator; voltage strategy)" causality="input" variability="continuous" unit="V" start="0"/>
    <Float64 name="d1" valueReference="31" description="Disturbance voltage on motor 1, added to the built-in one" causality="input" variability="continuous" unit="V" start="0"/>
    <Float64 name="d2" valueReference="32" description="Disturbance voltage on motor 2, added to the built-in one" causality="input" variability="continuous" unit="V" start="0"/>
    <Float64 name="theta" valueReference="33" description="Rotation angle of the big wheel; the run starts from the value set last of this start value and parameter theta_0" causality="output" variability="continuous" initial="approx" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="psi" valueReference="34" description="Rotation angle of the small wheels; the run starts from the value set last of this start value and parameter psi_0" causality="output" variability="continuous" initial="approx" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="beta" valueReference="35" description="Roll: left-right lean; the run starts from the value set last of this start value and parameter beta_0" causality="output" variability="continuous" initial="approx" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="xi" valueReference="36" description="Pitch: forward-back lean; the run starts from the value set last of this start value and parameter xi_0" causality="output" variability="continuous" initial="approx" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="theta_dot" valueReference="37" description="Rate of theta; the run starts from the value set last of this start value and parameter theta_dot_0" causality="output" variability="continuous" initial="approx" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="psi_dot" valueReference="38" description="Rate of psi; the run starts from the value set last of this start value and parameter psi_dot_0" causality="output" variability="continuous" initial="approx" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="beta_dot" valueReference="39" description="Roll rate; the run starts from the value set last of this start value and parameter beta_dot_0" causality="output" variability="continuous" initial="approx" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="xi_dot" valueReference="40" description="Pitch rate; the run starts from the value set last of this start value and parameter xi_dot_0" causality="output" variability="continuous" initial="approx" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="T_theta_applied" valueReference="41" description="Torque actually applied to the big wheel (the input, or the motor&apos;s torque through the gear)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="T_psi_applied" valueReference="42" description="Torque actually applied to the small wheels" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="i1" valueReference="43" description="Armature current of motor 1 (0 in the torque strategy)" causality="output" variability="continuous" initial="calculated" unit="A"/>
    <Float64 name="i2" valueReference="44" description="Armature current of motor 2 (0 in the torque strategy)" causality="output" variability="continuous" initial="calculated" unit="A"/>
    <Int32 name="n_steps" valueReference="45" description="Accepted integrator steps since initialization" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="n_rejected" valueReference="46" description="Rejected integrator steps since initialization (error estimate above the tolerance)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="n_rhs" valueReference="47" description="Evaluations of the equations of motion by the integrator since initialization" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="theta_0" valueReference="48" description="Initial value of theta (Rotation angle of the big wheel); of this parameter and the start value of output theta the one set last wins (any value, 0 included)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="psi_0" valueReference="49" description="Initial value of psi (Rotation angle of the small wheels); of this parameter and the start value of output psi the one set last wins (any value, 0 included)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="beta_0" valueReference="50" description="Initial value of beta (Roll: left-right lean); of this parameter and the start value of output beta the one set last wins (any value, 0 included)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="xi_0" valueReference="51" description="Initial value of xi (Pitch: forward-back lean); of this parameter and the start value of output xi the one set last wins (any value, 0 included)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="theta_dot_0" valueReference="52" description="Initial value of theta_dot (Rate of theta); of this parameter and the start value of output theta_dot the one set last wins (any value, 0 included)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="psi_dot_0" valueReference="53" description="Initial value of psi_dot (Rate of psi); of this parameter and the start value of output psi_dot the one set last wins (any value, 0 included)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="beta_dot_0" valueReference="54" description="Initial value of beta_dot (Roll rate); of this parameter and the start value of output beta_dot the one set last wins (any value, 0 included)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="xi_dot_0" valueReference="55" description="Initial value of xi_dot (Pitch rate); of this parameter and the start value of output xi_dot the one set last wins (any value, 0 included)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Boolean name="use_h_max" valueReference="56" description="Whether h_max bounds the integrator&apos;s internal steps; false = only the communication step does" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="der(theta)" valueReference="57" description="Derivative of theta (= theta_dot)" causality="local" variability="continuous" initial="calculated" derivative="33" unit="rad/s"/>
    <Float64 name="der(psi)" valueReference="58" description="Derivative of psi (= psi_dot)" causality="local" variability="continuous" initial="calculated" derivative="34" unit="rad/s"/>
    <Float64 name="der(beta)" valueReference="59" description="Derivative of beta (= beta_dot)" causality="local" variability="continuous" initial="calculated" derivative="35" unit="rad/s"/>
    <Float64 name="der(xi)" valueReference="60" description="Derivative of xi (= xi_dot)" causality="local" variability="continuous" initial="calculated" derivative="36" unit="rad/s"/>
    <Float64 name="der(theta_dot)" valueReference="61" description="Angular acceleration of the big wheel" causality="local" variability="continuous" initial="calculated" derivative="37" unit="rad/s2"/>
    <Float64 name="der(psi_dot)" valueReference="62" description="Angular acceleration of the small wheels" causality="local" variability="continuous" initial="calculated" derivative="38" unit="rad/s2"/>
    <Float64 name="der(beta_dot)" valueReference="63" description="Roll acceleration" causality="local" variability="continuous" initial="calculated" derivative="39" unit="rad/s2"/>
    <Float64 name="der(xi_dot)" valueReference="64" description="Pitch acceleration" causality="local" variability="continuous" initial="calculated" derivative="40" unit="rad/s2"/>
    <Float64 name="time" valueReference="65" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="fall_margin_beta" valueReference="66" description="fall_angle - |beta|: the robot falls sideways where it crosses 0" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="fall_margin_xi" valueReference="67" description="fall_angle - |xi|: the robot falls forwards or backwards where it crosses 0" causality="local" variability="continuous" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="39" dependencies=""/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies="27 29 30 31 32 33 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="42" dependencies="28 29 30 31 32 33 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="43" dependencies="29 31 38 39" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="44" dependencies="30 32 37 40" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="45" dependencies=""/>
    <Output valueReference="46" dependencies=""/>
    <Output valueReference="47" dependencies=""/>
    <ContinuousStateDerivative valueReference="57" dependencies="37" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="58" dependencies="38" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="59" dependencies="39" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="60" dependencies="40" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="61" dependencies="27 28 29 30 31 32 33 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="62" dependencies="27 28 29 30 31 32 33 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="63" dependencies="27 28 29 30 31 32 33 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="64" dependencies="27 28 29 30 31 32 33 35 36 37 38 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="33" dependencies="48" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="34" dependencies="49" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="35" dependencies="50" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="36" dependencies="51" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="37" dependencies="52" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="38" dependencies="53" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="39" dependencies="54" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="40" dependencies="55" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="41" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 29 30 31 32 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="42" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 28 29 30 31 32 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="43" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 29 31 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="44" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 30 32 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="45" dependencies=""/>
    <InitialUnknown valueReference="46" dependencies=""/>
    <InitialUnknown valueReference="47" dependencies=""/>
    <InitialUnknown valueReference="57" dependencies="52" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="58" dependencies="53" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="59" dependencies="54" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="60" dependencies="55" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="61" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="62" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="63" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="64" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 48 49 50 51 52 53 54 55 56" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <EventIndicator valueReference="66"/>
    <EventIndicator valueReference="67"/>
  </ModelStructure>
</fmiModelDescription>
