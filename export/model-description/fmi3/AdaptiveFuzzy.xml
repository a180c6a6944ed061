<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="AdaptiveFuzzy" instantiationToken="{52af0c34-e370-23d6-9ac5-f8c9ef5d95b9}" description="Indirect adaptive fuzzy controller of the single-wheel robot (voltage strategy, Fateh and Keighobadi section 4)" author="The unicycle-fmu authors" version="0.1.0" copyright="Copyright (c) 2026 the unicycle-fmu authors" license="MIT OR Apache-2.0" generationTool="unicycle-fmu model-description" generationDateAndTime="2026-12-16T00:00:00Z" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="AdaptiveFuzzy" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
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
    <Unit name="V.s2/rad">
      <BaseUnit kg="1" m="2" s="-1" A="-1" rad="-1"/>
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
  <DefaultExperiment startTime="0" stopTime="10" tolerance="0.00000001" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="kp1" valueReference="0" description="Proportional gain of the roll (beta) loop" causality="parameter" variability="fixed" initial="exact" unit="1/s2" start="400" min="0"/>
    <Float64 name="kd1" valueReference="1" description="Derivative gain of the roll (beta) loop" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="40" min="0"/>
    <Float64 name="kp2" valueReference="2" description="Proportional gain of the pitch (xi) loop" causality="parameter" variability="fixed" initial="exact" unit="1/s2" start="400" min="0"/>
    <Float64 name="kd2" valueReference="3" description="Derivative gain of the pitch (xi) loop" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="40" min="0"/>
    <Float64 name="gamma1" valueReference="4" description="Adaptation gain of the roll loop (0 = no adaptation); a number in the law&apos;s SI units (rad, s, V)" causality="parameter" variability="fixed" initial="exact" unit="1" start="1000" min="0"/>
    <Float64 name="gamma2" valueReference="5" description="Adaptation gain of the pitch loop (0 = no adaptation); a number in the law&apos;s SI units (rad, s, V)" causality="parameter" variability="fixed" initial="exact" unit="1" start="20" min="0"/>
    <Float64 name="Q11" valueReference="6" description="Q of the Lyapunov equation A&apos;S + SA = -Q, entry (1,1) (both loops); Q is a weight in the law&apos;s SI units (rad, s)" causality="parameter" variability="fixed" initial="exact" unit="1" start="2000" min="0"/>
    <Float64 name="Q12" valueReference="7" description="Q entry (1,2) = (2,1)" causality="parameter" variability="fixed" initial="exact" unit="1" start="10"/>
    <Float64 name="Q22" valueReference="8" description="Q entry (2,2)" causality="parameter" variability="fixed" initial="exact" unit="1" start="398" min="0"/>
    <Float64 name="v_max" valueReference="9" description="Voltage limit of both motors" causality="parameter" variability="fixed" initial="exact" unit="V" start="50" min="0"/>
    <Float64 name="g1" valueReference="10" description="Gain g1 of v1 = F1 + g1 beta_ddot, used when g_from_nominal is false (start: the nominal value for the default parameters)" causality="parameter" variability="fixed" initial="exact" unit="V.s2/rad" start="3.4486000000000008" min="0"/>
    <Float64 name="g2" valueReference="11" description="Gain g2 of v2 = F2 + g2 xi_ddot, used when g_from_nominal is false (start: the nominal value for the default parameters)" causality="parameter" variability="fixed" initial="exact" unit="V.s2/rad" start="2.2418128000000004" min="0"/>
    <Int32 name="mf_sets_angle" valueReference="12" description="Number of Gaussian fuzzy sets on the angle input (beta for loop 1, xi for loop 2)" causality="parameter" variability="fixed" initial="exact" start="5" min="1" max="64"/>
    <Int32 name="mf_sets_rate" valueReference="13" description="Number of Gaussian fuzzy sets on the rate input (beta_dot, xi_dot)" causality="parameter" variability="fixed" initial="exact" start="5" min="1" max="64"/>
    <Float64 name="mf_span_angle" valueReference="14" description="Angle set centres are spread evenly on [-span, span]" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" start="0.3" min="0"/>
    <Float64 name="mf_span_rate" valueReference="15" description="Rate set centres are spread evenly on [-span, span]" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="3" min="0"/>
    <Float64 name="mf_sigma_angle" valueReference="16" description="Width of the angle sets, used when mf_sigma_from_spacing is false (start: the spacing of the default centres)" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.15" min="0"/>
    <Float64 name="mf_sigma_rate" valueReference="17" description="Width of the rate sets, used when mf_sigma_from_spacing is false (start: the spacing of the default centres)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="1.5" min="0"/>
    <Float64 name="mf_centre_angle" valueReference="18" description="Centre of the angle partition: set centres lie on [centre - span, centre + span]" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="mf_centre_rate" valueReference="19" description="Centre of the rate partition" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="0"/>
    <Int32 name="fuzzy_inputs" valueReference="20" description="Integer switch, what the fuzzy systems read: 1 = each loop&apos;s angle and rate (beta, beta_dot) and (xi, xi_dot); 2 = its tracking error and error rate (e, e_dot), e = ref - angle (the mf_* angle/rate sets then partition e and e_dot)" causality="parameter" variability="fixed" initial="exact" start="1" min="1" max="2"/>
    <Float64 name="f_hat_init" valueReference="21" description="Initial value of every fuzzy consequent (both loops)" causality="parameter" variability="fixed" initial="exact" unit="V" start="0"/>
    <Float64 name="projection_bound" valueReference="22" description="Robust modification: keep every consequent within +-projection_bound when use_projection is true" causality="parameter" variability="fixed" initial="exact" unit="V" start="100" min="0"/>
    <Boolean name="freeze_when_saturated" valueReference="23" description="Robust modification: no adaptation while the loop&apos;s voltage saturates" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Int32 name="equations" valueReference="24" description="Integer switch, nominal model for g1, g2: 1 = equations as printed in the paper; 2 = physically consistent variant" causality="parameter" variability="fixed" initial="exact" start="1" min="1" max="2"/>
    <Float64 name="M" valueReference="25" description="Big wheel mass" causality="parameter" variability="fixed" initial="exact" unit="kg" start="15.02" min="0"/>
    <Float64 name="m" valueReference="26" description="Mass of one of the 32 small wheels" causality="parameter" variability="fixed" initial="exact" unit="kg" start="0.1" min="0"/>
    <Float64 name="m_s" valueReference="27" description="Seat plus rider mass" causality="parameter" variability="fixed" initial="exact" unit="kg" start="17.87" min="0"/>
    <Float64 name="R" valueReference="28" description="Big wheel radius" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.25" min="0"/>
    <Float64 name="r" valueReference="29" description="Small wheel radius" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.015" min="0"/>
    <Float64 name="L" valueReference="30" description="Distance from the wheel centre to the seat&apos;s centre of mass" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.28" min="0"/>
    <Float64 name="I_Bz" valueReference="31" description="Big wheel inertia about z (paper I_WBigz)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.15" min="0"/>
    <Float64 name="I_Bx" valueReference="32" description="Big wheel inertia about x (paper I_WBigx)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.13" min="0"/>
    <Float64 name="I_wx" valueReference="33" description="Small wheel inertia about x (paper I_Wsmallx, as printed)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="1.76" min="0"/>
    <Float64 name="I_wz" valueReference="34" description="Small wheel inertia about z (paper I_Wsmallz, as printed; unused by equations = 2)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="1.74" min="0"/>
    <Float64 name="I_Sx" valueReference="35" description="Seat inertia about x" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.000125" min="0"/>
    <Float64 name="I_Sz" valueReference="36" description="Seat inertia about z" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.000625" min="0"/>
    <Float64 name="g" valueReference="37" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact" unit="m/s2" start="9.81" min="0"/>
    <Float64 name="k_m" valueReference="38" description="Motor torque constant (both motors)" causality="parameter" variability="fixed" initial="exact" unit="N.m/A" start="0.26" min="0"/>
    <Float64 name="k_b" valueReference="39" description="Motor back-EMF constant" causality="parameter" variability="fixed" initial="exact" unit="V.s/rad" start="0.01" min="0"/>
    <Float64 name="B_m" valueReference="40" description="Motor viscous friction" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" start="0.001" min="0"/>
    <Float64 name="J_m" valueReference="41" description="Motor rotor inertia" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="0.00002" min="0"/>
    <Float64 name="R_a" valueReference="42" description="Motor armature resistance" causality="parameter" variability="fixed" initial="exact" unit="Ohm" start="1.6" min="0"/>
    <Float64 name="n_gear" valueReference="43" description="Gear ratio n (the paper&apos;s r): wheel rate = -n x motor shaft speed" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.26" min="0"/>
    <Float64 name="theta" valueReference="44" description="Rotation angle of the big wheel" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="psi" valueReference="45" description="Rotation angle of the small wheels" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="beta" valueReference="46" description="Roll: left-right lean" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="xi" valueReference="47" description="Pitch: forward-back lean" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="theta_dot" valueReference="48" description="Rate of theta" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="psi_dot" valueReference="49" description="Rate of psi" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="beta_dot" valueReference="50" description="Roll rate" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="xi_dot" valueReference="51" description="Pitch rate" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0"/>
    <Float64 name="beta_ref" valueReference="52" description="Roll reference (held constant between steps)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="xi_ref" valueReference="53" description="Pitch reference (held constant between steps)" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="v1" valueReference="54" description="Voltage of motor 1 (roll actuator), after the limiter" causality="output" variability="continuous" initial="calculated" unit="V"/>
    <Float64 name="v2" valueReference="55" description="Voltage of motor 2 (pitch actuator), after the limiter" causality="output" variability="continuous" initial="calculated" unit="V"/>
    <Float64 name="F1_hat" valueReference="56" description="Fuzzy estimate F1_hat of the roll loop" causality="output" variability="continuous" initial="calculated" unit="V"/>
    <Float64 name="F2_hat" valueReference="57" description="Fuzzy estimate F2_hat of the pitch loop" causality="output" variability="continuous" initial="calculated" unit="V"/>
    <Float64 name="v1_unsat" valueReference="58" description="Voltage of motor 1 before the limiter" causality="output" variability="continuous" initial="calculated" unit="V"/>
    <Float64 name="v2_unsat" valueReference="59" description="Voltage of motor 2 before the limiter" causality="output" variability="continuous" initial="calculated" unit="V"/>
    <Boolean name="saturated1" valueReference="60" description="Whether v1 is limited to +-v_max" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="saturated2" valueReference="61" description="Whether v2 is limited to +-v_max" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="g_from_nominal" valueReference="62" description="Whether g1, g2 are computed from the nominal parameters (R_a/k_m n A22 and A33 at upright, of the equations chosen); false = the parameters g1, g2" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="mf_sigma_from_spacing" valueReference="63" description="Whether the widths of the sets are the spacing of their centres; false = the parameters mf_sigma_angle, mf_sigma_rate" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="use_projection" valueReference="64" description="Robust modification on or off: whether every consequent is kept within +-projection_bound" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="time" valueReference="65" description="Simulation time" causality="independent" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="54" dependencies=""/>
    <Output valueReference="55" dependencies=""/>
    <Output valueReference="56" dependencies=""/>
    <Output valueReference="57" dependencies=""/>
    <Output valueReference="58" dependencies=""/>
    <Output valueReference="59" dependencies=""/>
    <Output valueReference="60" dependencies=""/>
    <Output valueReference="61" dependencies=""/>
    <InitialUnknown valueReference="54" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 62 63 64" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="55" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 62 63 64" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="56" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 62 63 64" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="57" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 62 63 64" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="58" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 62 63 64" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="59" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 62 63 64" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="60" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 62 63 64" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="61" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 62 63 64" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
