<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AdaptiveFuzzy" guid="{06f462d7-047f-a018-5f4c-59072c83ad2b}" description="Indirect adaptive fuzzy controller of the single-wheel robot (voltage strategy, Fateh and Keighobadi section 4)" author="The unicycle-fmu authors" version="0.1.0" copyright="Copyright (c) 2026 the unicycle-fmu authors" license="MIT OR Apache-2.0" generationTool="unicycle-fmu model-description" generationDateAndTime="2026-12-16T00:00:00Z" variableNamingConvention="flat" numberOfEventIndicators="2">
  <ModelExchange modelIdentifier="AdaptiveFuzzy" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="AdaptiveFuzzy" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="V/s">
      <BaseUnit kg="1" m="2" s="-4" A="-1"/>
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
    <!-- index 1 -->
    <ScalarVariable name="kp1" valueReference="0" description="Proportional gain of the roll (beta) loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" start="400" min="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="kd1" valueReference="1" description="Derivative gain of the roll (beta) loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="40" min="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="kp2" valueReference="2" description="Proportional gain of the pitch (xi) loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" start="400" min="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="kd2" valueReference="3" description="Derivative gain of the pitch (xi) loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="40" min="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="gamma1" valueReference="4" description="Adaptation gain of the roll loop (0 = no adaptation); a number in the law&apos;s SI units (rad, s, V)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1000" min="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="gamma2" valueReference="5" description="Adaptation gain of the pitch loop (0 = no adaptation); a number in the law&apos;s SI units (rad, s, V)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="20" min="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="Q11" valueReference="6" description="Q of the Lyapunov equation A&apos;S + SA = -Q, entry (1,1) (both loops); Q is a weight in the law&apos;s SI units (rad, s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2000" min="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="Q12" valueReference="7" description="Q entry (1,2) = (2,1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="10"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="Q22" valueReference="8" description="Q entry (2,2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="398" min="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="v_max" valueReference="9" description="Voltage limit of both motors" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" start="50" min="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="g1" valueReference="10" description="Gain g1 of v1 = F1 + g1 beta_ddot, used when g_from_nominal is false (start: the nominal value for the default parameters)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V.s2/rad" start="3.4486000000000008" min="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="g2" valueReference="11" description="Gain g2 of v2 = F2 + g2 xi_ddot, used when g_from_nominal is false (start: the nominal value for the default parameters)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V.s2/rad" start="2.2418128000000004" min="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="mf_sets_angle" valueReference="12" description="Number of Gaussian fuzzy sets on the angle input (beta for loop 1, xi for loop 2)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5" min="1" max="64"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="mf_sets_rate" valueReference="13" description="Number of Gaussian fuzzy sets on the rate input (beta_dot, xi_dot)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5" min="1" max="64"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="mf_span_angle" valueReference="14" description="Angle set centres are spread evenly on [-span, span]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.3" min="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="mf_span_rate" valueReference="15" description="Rate set centres are spread evenly on [-span, span]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="3" min="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="mf_sigma_angle" valueReference="16" description="Width of the angle sets, used when mf_sigma_from_spacing is false (start: the spacing of the default centres)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.15" min="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="mf_sigma_rate" valueReference="17" description="Width of the rate sets, used when mf_sigma_from_spacing is false (start: the spacing of the default centres)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="1.5" min="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="mf_centre_angle" valueReference="18" description="Centre of the angle partition: set centres lie on [centre - span, centre + span]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="mf_centre_rate" valueReference="19" description="Centre of the rate partition" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="fuzzy_inputs" valueReference="20" description="Integer switch, what the fuzzy systems read: 1 = each loop&apos;s angle and rate (beta, beta_dot) and (xi, xi_dot); 2 = its tracking error and error rate (e, e_dot), e = ref - angle (the mf_* angle/rate sets then partition e and e_dot)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="f_hat_init" valueReference="21" description="Initial value of every fuzzy consequent (both loops)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="projection_bound" valueReference="22" description="Robust modification: keep every consequent within +-projection_bound when use_projection is true" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" start="100" min="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="freeze_when_saturated" valueReference="23" description="Robust modification: no adaptation while the loop&apos;s voltage saturates" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="equations" valueReference="24" description="Integer switch, nominal model for g1, g2: 1 = equations as printed in the paper; 2 = physically consistent variant" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="M" valueReference="25" description="Big wheel mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="15.02" min="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="m" valueReference="26" description="Mass of one of the 32 small wheels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.1" min="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="m_s" valueReference="27" description="Seat plus rider mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="17.87" min="0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="R" valueReference="28" description="Big wheel radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.25" min="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="r" valueReference="29" description="Small wheel radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.015" min="0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="L" valueReference="30" description="Distance from the wheel centre to the seat&apos;s centre of mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.28" min="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="I_Bz" valueReference="31" description="Big wheel inertia about z (paper I_WBigz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.15" min="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="I_Bx" valueReference="32" description="Big wheel inertia about x (paper I_WBigx)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.13" min="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="I_wx" valueReference="33" description="Small wheel inertia about x (paper I_Wsmallx, as printed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1.76" min="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="I_wz" valueReference="34" description="Small wheel inertia about z (paper I_Wsmallz, as printed; unused by equations = 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1.74" min="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="I_Sx" valueReference="35" description="Seat inertia about x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.000125" min="0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="I_Sz" valueReference="36" description="Seat inertia about z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.000625" min="0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="g" valueReference="37" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="k_m" valueReference="38" description="Motor torque constant (both motors)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/A" start="0.26" min="0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="k_b" valueReference="39" description="Motor back-EMF constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V.s/rad" start="0.01" min="0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="B_m" valueReference="40" description="Motor viscous friction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.001" min="0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="J_m" valueReference="41" description="Motor rotor inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.00002" min="0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="R_a" valueReference="42" description="Motor armature resistance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" start="1.6" min="0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="n_gear" valueReference="43" description="Gear ratio n (the paper&apos;s r): wheel rate = -n x motor shaft speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.26" min="0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="theta" valueReference="44" description="Rotation angle of the big wheel" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="psi" valueReference="45" description="Rotation angle of the small wheels" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="beta" valueReference="46" description="Roll: left-right lean" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="xi" valueReference="47" description="Pitch: forward-back lean" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="theta_dot" valueReference="48" description="Rate of theta" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="psi_dot" valueReference="49" description="Rate of psi" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="beta_dot" valueReference="50" description="Roll rate" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="xi_dot" valueReference="51" description="Pitch rate" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="beta_ref" valueReference="52" description="Roll reference (held constant between steps)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="xi_ref" valueReference="53" description="Pitch reference (held constant between steps)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="v1" valueReference="54" description="Voltage of motor 1 (roll actuator), after the limiter" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="v2" valueReference="55" description="Voltage of motor 2 (pitch actuator), after the limiter" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="F1_hat" valueReference="56" description="Fuzzy estimate F1_hat of the roll loop" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="F2_hat" valueReference="57" description="Fuzzy estimate F2_hat of the pitch loop" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="v1_unsat" valueReference="58" description="Voltage of motor 1 before the limiter" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="v2_unsat" valueReference="59" description="Voltage of motor 2 before the limiter" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="saturated1" valueReference="60" description="Whether v1 is limited to +-v_max" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="saturated2" valueReference="61" description="Whether v2 is limited to +-v_max" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="g_from_nominal" valueReference="62" description="Whether g1, g2 are computed from the nominal parameters (R_a/k_m n A22 and A33 at upright, of the equations chosen); false = the parameters g1, g2" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="mf_sigma_from_spacing" valueReference="63" description="Whether the widths of the sets are the spacing of their centres; false = the parameters mf_sigma_angle, mf_sigma_rate" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="use_projection" valueReference="64" description="Robust modification on or off: whether every consequent is kept within +-projection_bound" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="f1_hat[1]" valueReference="65" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="f1_hat[2]" valueReference="66" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="f1_hat[3]" valueReference="67" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="f1_hat[4]" valueReference="68" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="f1_hat[5]" valueReference="69" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="f1_hat[6]" valueReference="70" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="f1_hat[7]" valueReference="71" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="f1_hat[8]" valueReference="72" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="f1_hat[9]" valueReference="73" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="f1_hat[10]" valueReference="74" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="f1_hat[11]" valueReference="75" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="f1_hat[12]" valueReference="76" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="f1_hat[13]" valueReference="77" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="f1_hat[14]" valueReference="78" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="f1_hat[15]" valueReference="79" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="f1_hat[16]" valueReference="80" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="f1_hat[17]" valueReference="81" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="f1_hat[18]" valueReference="82" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="f1_hat[19]" valueReference="83" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="f1_hat[20]" valueReference="84" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="f1_hat[21]" valueReference="85" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="f1_hat[22]" valueReference="86" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="f1_hat[23]" valueReference="87" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="f1_hat[24]" valueReference="88" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="f1_hat[25]" valueReference="89" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="f2_hat[1]" valueReference="90" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="f2_hat[2]" valueReference="91" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="f2_hat[3]" valueReference="92" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="f2_hat[4]" valueReference="93" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="f2_hat[5]" valueReference="94" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="f2_hat[6]" valueReference="95" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="f2_hat[7]" valueReference="96" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="f2_hat[8]" valueReference="97" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="f2_hat[9]" valueReference="98" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="f2_hat[10]" valueReference="99" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="f2_hat[11]" valueReference="100" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="f2_hat[12]" valueReference="101" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="f2_hat[13]" valueReference="102" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="f2_hat[14]" valueReference="103" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="f2_hat[15]" valueReference="104" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="f2_hat[16]" valueReference="105" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="f2_hat[17]" valueReference="106" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="f2_hat[18]" valueReference="107" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="f2_hat[19]" valueReference="108" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="f2_hat[20]" valueReference="109" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="f2_hat[21]" valueReference="110" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="f2_hat[22]" valueReference="111" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="f2_hat[23]" valueReference="112" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="f2_hat[24]" valueReference="113" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="f2_hat[25]" valueReference="114" description="Consequent of one fuzzy rule (its centre&apos;s output), adapted by the law" causality="local" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="der(f1_hat[1])" valueReference="115" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="66" unit="V/s"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="der(f1_hat[2])" valueReference="116" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="67" unit="V/s"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="der(f1_hat[3])" valueReference="117" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="68" unit="V/s"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="der(f1_hat[4])" valueReference="118" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="69" unit="V/s"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="der(f1_hat[5])" valueReference="119" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="70" unit="V/s"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="der(f1_hat[6])" valueReference="120" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="71" unit="V/s"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="der(f1_hat[7])" valueReference="121" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="72" unit="V/s"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="der(f1_hat[8])" valueReference="122" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="73" unit="V/s"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="der(f1_hat[9])" valueReference="123" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="74" unit="V/s"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="der(f1_hat[10])" valueReference="124" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="75" unit="V/s"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="der(f1_hat[11])" valueReference="125" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="76" unit="V/s"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="der(f1_hat[12])" valueReference="126" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="77" unit="V/s"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="der(f1_hat[13])" valueReference="127" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="78" unit="V/s"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="der(f1_hat[14])" valueReference="128" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="79" unit="V/s"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="der(f1_hat[15])" valueReference="129" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="80" unit="V/s"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="der(f1_hat[16])" valueReference="130" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="81" unit="V/s"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="der(f1_hat[17])" valueReference="131" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="82" unit="V/s"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="der(f1_hat[18])" valueReference="132" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="83" unit="V/s"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="der(f1_hat[19])" valueReference="133" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="84" unit="V/s"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="der(f1_hat[20])" valueReference="134" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="85" unit="V/s"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="der(f1_hat[21])" valueReference="135" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="86" unit="V/s"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="der(f1_hat[22])" valueReference="136" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="87" unit="V/s"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="der(f1_hat[23])" valueReference="137" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="88" unit="V/s"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="der(f1_hat[24])" valueReference="138" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="89" unit="V/s"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="der(f1_hat[25])" valueReference="139" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="90" unit="V/s"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="der(f2_hat[1])" valueReference="140" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="91" unit="V/s"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="der(f2_hat[2])" valueReference="141" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="92" unit="V/s"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="der(f2_hat[3])" valueReference="142" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="93" unit="V/s"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="der(f2_hat[4])" valueReference="143" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="94" unit="V/s"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="der(f2_hat[5])" valueReference="144" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="95" unit="V/s"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="der(f2_hat[6])" valueReference="145" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="96" unit="V/s"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="der(f2_hat[7])" valueReference="146" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="97" unit="V/s"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="der(f2_hat[8])" valueReference="147" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="98" unit="V/s"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="der(f2_hat[9])" valueReference="148" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="99" unit="V/s"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="der(f2_hat[10])" valueReference="149" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="100" unit="V/s"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="der(f2_hat[11])" valueReference="150" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="101" unit="V/s"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="der(f2_hat[12])" valueReference="151" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="102" unit="V/s"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="der(f2_hat[13])" valueReference="152" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="103" unit="V/s"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="der(f2_hat[14])" valueReference="153" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="104" unit="V/s"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="der(f2_hat[15])" valueReference="154" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="105" unit="V/s"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="der(f2_hat[16])" valueReference="155" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="106" unit="V/s"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="der(f2_hat[17])" valueReference="156" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="107" unit="V/s"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="der(f2_hat[18])" valueReference="157" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="108" unit="V/s"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="der(f2_hat[19])" valueReference="158" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="109" unit="V/s"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="der(f2_hat[20])" valueReference="159" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="110" unit="V/s"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="der(f2_hat[21])" valueReference="160" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="111" unit="V/s"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="der(f2_hat[22])" valueReference="161" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="112" unit="V/s"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="der(f2_hat[23])" valueReference="162" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="113" unit="V/s"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="der(f2_hat[24])" valueReference="163" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="114" unit="V/s"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="der(f2_hat[25])" valueReference="164" description="Adaptation law: the rate of the consequent" causality="local" variability="continuous" initial="calculated">
      <Real derivative="115" unit="V/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="55" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="116" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="118" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="119" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="120" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="139" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="140" dependencies="47 51 53 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="141" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="154" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="159" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="160" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="162" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="163" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="164" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="165" dependencies="48 52 54 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="67" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="68" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="69" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="70" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="71" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="72" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="73" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="74" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="75" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="76" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="77" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="78" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="79" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="80" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="81" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="82" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="83" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="84" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="85" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="86" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="87" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="88" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="89" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="90" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="91" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="92" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="93" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="94" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="95" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="96" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="97" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="98" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="99" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="100" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="101" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="102" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="103" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="104" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="105" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="106" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="107" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="108" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="109" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="110" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="111" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="112" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="113" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="114" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="115" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 47 51 53 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="159" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="160" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="162" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="163" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="164" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="165" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 48 52 54 63 64 65" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
