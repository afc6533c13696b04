<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table in src/models by the packaging crate (make model-descriptions); do not edit. -->
<fmiModelDescription fmiVersion="2.0" modelName="RackForceObserver" guid="{3f6c1a52-8e0b-4d1e-9a57-eb5f0c4a2002}" description="Rack force observer for rack-assist EPS: friction compensation with dead zone and a linear disturbance observer on the 1-mass model, gain by LQE (Fankem, Weiskircher, Mueller, sec. 3)" author="eps-fmu developers" version="0.1.0" generationTool="eps-fmu packaging" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="RackForceObserver" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m/s"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="N.m2/rad"><BaseUnit kg="1" m="3" s="-2" rad="-1"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N.s/rad"><BaseUnit kg="1" m="1" s="-1" rad="-1"/></Unit>
    <Unit name="N.s2/m"><BaseUnit kg="1"/></Unit>
    <Unit name="N.s2/rad"><BaseUnit kg="1" m="1" rad="-1"/></Unit>
    <Unit name="N/(s.rad)"><BaseUnit kg="1" m="1" s="-3" rad="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N/m3"><BaseUnit kg="1" m="-2" s="-2"/></Unit>
    <Unit name="N/rad"><BaseUnit kg="1" m="1" s="-2" rad="-1"/></Unit>
    <Unit name="N/s"><BaseUnit kg="1" m="1" s="-3"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="1000"/></Unit>
    <Unit name="m.s/rad"><BaseUnit m="1" s="1" rad="-1"/></Unit>
    <Unit name="m/(s.rad)"><BaseUnit m="1" s="-1" rad="-1"/></Unit>
    <Unit name="m/rad"><BaseUnit m="1" rad="-1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="mm/s" factor="1000"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="rad/m"><BaseUnit rad="1" m="-1"/></Unit>
    <Unit name="rad/m3"><BaseUnit rad="1" m="-3"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/></Unit>
    <Unit name="s"><BaseUnit s="1"/><DisplayUnit name="ms" factor="1000"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad arguments, refused parameters, failed steps (always logged)"/>
    <Category name="logStatusWarning" description="Warnings (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors: the instance cannot continue (always logged)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" tolerance="0.000001" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="T_em" valueReference="0" causality="input" variability="continuous" description="Motor torque known to the ECU (normally the plant's T_em_ref)">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="T_sen" valueReference="1" causality="input" variability="continuous" description="Torque sensor signal">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="phi_ro" valueReference="2" causality="input" variability="continuous" description="Rotor angle sensor">
      <Real start="0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="omega_ro" valueReference="3" causality="input" variability="continuous" description="Rotor speed sensor">
      <Real start="0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="F_r_est" valueReference="4" causality="output" variability="continuous" initial="calculated" description="Estimated rack force: the disturbance state of the observer (eq. 12)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="phi_ro_est" valueReference="5" causality="output" variability="continuous" initial="calculated" description="Estimated rotor angle">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="omega_ro_est" valueReference="6" causality="output" variability="continuous" initial="calculated" description="Estimated rotor speed">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="T_f_est" valueReference="7" causality="output" variability="continuous" initial="calculated" description="Friction torque removed by the compensation, same sign as the speed (eq. 9a with T_1m,c = T_1m - T_f_est)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="J_1m" valueReference="8" causality="calculatedParameter" variability="fixed" initial="calculated" description="Inertia of the 1-mass model referred to the rotor (eq. 8a)">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="i_APA" valueReference="9" causality="calculatedParameter" variability="fixed" initial="calculated" description="Overall ratio rotor angle per rack travel i_be i_sc (eq. 1g)">
      <Real unit="rad/m"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="L_phi_phi" valueReference="10" causality="calculatedParameter" variability="fixed" initial="calculated" description="Kalman gain (LQE): rotor angle row, angle measurement">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="L_omega_phi" valueReference="11" causality="calculatedParameter" variability="fixed" initial="calculated" description="Kalman gain (LQE): rotor speed row, angle measurement">
      <Real unit="1/s"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="L_F_phi" valueReference="12" causality="calculatedParameter" variability="fixed" initial="calculated" description="Kalman gain (LQE): rack force row, angle measurement">
      <Real unit="N/rad"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="L_phi_omega" valueReference="13" causality="calculatedParameter" variability="fixed" initial="calculated" description="Kalman gain (LQE): rotor angle row, speed measurement">
      <Real unit="s" displayUnit="ms"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="L_omega_omega" valueReference="14" causality="calculatedParameter" variability="fixed" initial="calculated" description="Kalman gain (LQE): rotor speed row, speed measurement">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="L_F_omega" valueReference="15" causality="calculatedParameter" variability="fixed" initial="calculated" description="Kalman gain (LQE): rack force row, speed measurement">
      <Real unit="N.s/rad"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="pole_1" valueReference="16" causality="calculatedParameter" variability="fixed" initial="calculated" description="Observer error dynamics: slowest pole, |ln z| / (2 pi T_s)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="pole_2" valueReference="17" causality="calculatedParameter" variability="fixed" initial="calculated" description="Observer error dynamics: middle pole, |ln z| / (2 pi T_s)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="pole_3" valueReference="18" causality="calculatedParameter" variability="fixed" initial="calculated" description="Observer error dynamics: fastest pole, |ln z| / (2 pi T_s)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="m_r" valueReference="19" causality="parameter" variability="fixed" description="Rack and tie rod mass">
      <Real start="5" unit="kg" min="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="J_wh" valueReference="20" causality="parameter" variability="fixed" description="Road wheels and moving suspension about the kingpins">
      <Real start="2" unit="kg.m2" min="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="i_li0" valueReference="21" causality="parameter" variability="fixed" description="Linkage ratio wheel angle per rack travel at centre">
      <Real start="8.6" unit="rad/m" min="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="J_ba" valueReference="22" causality="parameter" variability="fixed" description="Ball nut and driven pulley inertia">
      <Real start="0.0007" unit="kg.m2" min="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="i_sc" valueReference="23" causality="parameter" variability="fixed" description="Ball-screw ratio phi_ba'/v_r">
      <Real start="897.6" unit="rad/m" min="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="J_ro" valueReference="24" causality="parameter" variability="fixed" description="Rotor and drive pulley inertia">
      <Real start="0.00015" unit="kg.m2" min="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="i_be" valueReference="25" causality="parameter" variability="fixed" description="Belt ratio phi_ro'/phi_ba'">
      <Real start="2.75" unit="1" min="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="i_pi" valueReference="26" causality="parameter" variability="fixed" description="Pinion ratio phi_sw'/v_r (eq. 7)">
      <Real start="125.66" unit="rad/m" min="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="T_c_1m" valueReference="27" causality="parameter" variability="fixed" description="Coulomb friction of the 1-mass model: F_c_r / i_APA + T_c_ba / i_be + T_c_ro">
      <Real start="0.119206" unit="N.m" min="0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="T_s_1m" valueReference="28" causality="parameter" variability="fixed" description="Static friction of the 1-mass model: F_s_r / i_APA + T_s_ba / i_be + T_s_ro">
      <Real start="0.176991" unit="N.m" min="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="omega_s_1m" valueReference="29" causality="parameter" variability="fixed" description="Stribeck speed of the 1-mass model at the rotor (plant: 12.34, 12.38, 12.0)">
      <Real start="12.34" unit="rad/s" displayUnit="deg/s" min="0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="omega_96_1m" valueReference="30" causality="parameter" variability="fixed" description="Speed at 96 % of dry friction at the rotor (plant: 1.234, 1.238, 1.2)">
      <Real start="1.234" unit="rad/s" displayUnit="deg/s" min="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="b_1m" valueReference="31" causality="parameter" variability="fixed" description="Viscous damping of the 1-mass model: b_r / i_APA^2 + b_ba / i_be^2 + b_ro">
      <Real start="0.00011246" unit="N.m.s/rad" min="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="omega_dz" valueReference="32" causality="parameter" variability="fixed" description="Dead zone on the speed used by the friction compensation (sec. 3.2)">
      <Real start="0.1" unit="rad/s" displayUnit="deg/s" min="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="tau_em" valueReference="33" causality="parameter" variability="fixed" description="Motor torque time constant (eq. 2e) applied to the T_em input; 0: none (the paper's choice)">
      <Real start="0.001" unit="s" displayUnit="ms" min="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="T_t" valueReference="34" causality="parameter" variability="fixed" description="Motor torque dead time (eq. 2e) applied to the T_em input, rounded to whole samples">
      <Real start="0.001" unit="s" displayUnit="ms" min="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="friction_compensation" valueReference="35" causality="parameter" variability="fixed" description="Friction compensation on (sec. 3.2); off: the LDO sees the raw T_1m">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="T_s" valueReference="36" causality="parameter" variability="fixed" description="Sample period of the observer (ECU task)">
      <Real start="0.001" unit="s" displayUnit="ms" min="0.000001" max="1"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="angle_only" valueReference="37" causality="parameter" variability="fixed" description="Measure the rotor angle only (no speed sensor in the LDO)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="sigma_w_phi" valueReference="38" causality="parameter" variability="fixed" description="LQE weight: process noise (standard deviation per sample) of the rotor angle">
      <Real start="0.000001" unit="rad" displayUnit="deg" min="0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="sigma_w_omega" valueReference="39" causality="parameter" variability="fixed" description="LQE weight: process noise (standard deviation per sample) of the rotor speed">
      <Real start="0.001" unit="rad/s" displayUnit="deg/s" min="0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="sigma_w_F" valueReference="40" causality="parameter" variability="fixed" description="LQE weight: process noise (standard deviation per sample) of the rack force">
      <Real start="1" unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="sigma_v_phi" valueReference="41" causality="parameter" variability="fixed" description="LQE weight (model 1; model 2 has sigma_v_phi_2): measurement noise (standard deviation) of the angle sensor">
      <Real start="0.00005" unit="rad" displayUnit="deg" min="0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="sigma_v_omega" valueReference="42" causality="parameter" variability="fixed" description="LQE weight (model 1; model 2 has sigma_v_omega_2): measurement noise (standard deviation) of the speed sensor">
      <Real start="0.05" unit="rad/s" displayUnit="deg/s" min="0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="observer_model" valueReference="43" causality="parameter" variability="fixed" description="Observer structure: 1 = the paper's (sec. 3: friction compensation, LDO on the 1-mass model); 2 = extended (2-mass model with ball-screw compliance, rate state on F_r, friction at the estimated speeds)">
      <Integer start="2" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="c_sc" valueReference="44" causality="parameter" variability="fixed" description="Ball-screw axial stiffness (model 2)">
      <Real start="50000000" unit="N/m" min="0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="b_sc" valueReference="45" causality="parameter" variability="fixed" description="Ball-screw damping (model 2)">
      <Real start="8700" unit="N.s/m" min="0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="c_be" valueReference="46" causality="parameter" variability="fixed" description="Belt stiffness referred to the nut side (model 2)">
      <Real start="10000" unit="N.m/rad" min="0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="b_be" valueReference="47" causality="parameter" variability="fixed" description="Belt damping referred to the nut side (model 2)">
      <Real start="0.3" unit="N.m.s/rad" min="0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="F_c_r" valueReference="48" causality="parameter" variability="fixed" description="Coulomb friction of the rack (eq. 5; model 2)">
      <Real start="200" unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="F_s_r" valueReference="49" causality="parameter" variability="fixed" description="Static friction of the rack (eq. 5; model 2)">
      <Real start="300" unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="v_s_r" valueReference="50" causality="parameter" variability="fixed" description="Stribeck velocity of the rack (eq. 5; model 2)">
      <Real start="0.005" unit="m/s" displayUnit="mm/s" min="0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="v_96_r" valueReference="51" causality="parameter" variability="fixed" description="Speed at 96 % of dry friction of the rack (eq. 5; model 2)">
      <Real start="0.0005" unit="m/s" displayUnit="mm/s" min="0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="b_r" valueReference="52" causality="parameter" variability="fixed" description="Viscous friction of the rack (eq. 5; model 2)">
      <Real start="300" unit="N.s/m" min="0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="T_c_ba" valueReference="53" causality="parameter" variability="fixed" description="Coulomb friction of the ball nut (eq. 4; model 2)">
      <Real start="0.05" unit="N.m" min="0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="T_s_ba" valueReference="54" causality="parameter" variability="fixed" description="Static friction of the ball nut (eq. 4; model 2)">
      <Real start="0.07" unit="N.m" min="0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="omega_s_ba" valueReference="55" causality="parameter" variability="fixed" description="Stribeck velocity of the ball nut (eq. 4; model 2)">
      <Real start="4.5" unit="rad/s" displayUnit="deg/s" min="0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="omega_96_ba" valueReference="56" causality="parameter" variability="fixed" description="Speed at 96 % of dry friction of the ball nut (eq. 4; model 2)">
      <Real start="0.45" unit="rad/s" displayUnit="deg/s" min="0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="b_ba" valueReference="57" causality="parameter" variability="fixed" description="Viscous friction of the ball nut (eq. 4; model 2)">
      <Real start="0.0001" unit="N.m.s/rad" min="0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="T_c_ro" valueReference="58" causality="parameter" variability="fixed" description="Coulomb friction of the rotor (eq. 4; model 2)">
      <Real start="0.02" unit="N.m" min="0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="T_s_ro" valueReference="59" causality="parameter" variability="fixed" description="Static friction of the rotor (eq. 4; model 2)">
      <Real start="0.03" unit="N.m" min="0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="omega_s_ro" valueReference="60" causality="parameter" variability="fixed" description="Stribeck velocity of the rotor (eq. 4; model 2)">
      <Real start="12" unit="rad/s" displayUnit="deg/s" min="0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="omega_96_ro" valueReference="61" causality="parameter" variability="fixed" description="Speed at 96 % of dry friction of the rotor (eq. 4; model 2)">
      <Real start="1.2" unit="rad/s" displayUnit="deg/s" min="0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="b_ro" valueReference="62" causality="parameter" variability="fixed" description="Viscous friction of the rotor (eq. 4; model 2)">
      <Real start="0.00005" unit="N.m.s/rad" min="0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="sigma_w_xm" valueReference="63" causality="parameter" variability="fixed" description="Model 2 LQE weight: process noise per sample of the rotor-side position (at the rack)">
      <Real start="0.0000000039" unit="m" displayUnit="mm" min="0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="sigma_w_vm" valueReference="64" causality="parameter" variability="fixed" description="Model 2 LQE weight: process noise per sample of the rotor-side speed (at the rack)">
      <Real start="0.0000049" unit="m/s" displayUnit="mm/s" min="0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="sigma_w_xr" valueReference="65" causality="parameter" variability="fixed" description="Model 2 LQE weight: process noise per sample of the rack position">
      <Real start="0.00000000031" unit="m" displayUnit="mm" min="0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="sigma_w_vr" valueReference="66" causality="parameter" variability="fixed" description="Model 2 LQE weight: process noise per sample of the rack speed">
      <Real start="0.000055" unit="m/s" displayUnit="mm/s" min="0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="sigma_w_Fr" valueReference="67" causality="parameter" variability="fixed" description="Model 2 LQE weight: process noise per sample of the rack force">
      <Real start="2.75" unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="sigma_w_dFr" valueReference="68" causality="parameter" variability="fixed" description="Model 2 LQE weight: process noise per sample of the rack force's rate">
      <Real start="1000" unit="N/s" min="0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="sigma_v_omega_2" valueReference="69" causality="parameter" variability="fixed" description="Model 2 LQE weight: measurement noise of the speed sensor">
      <Real start="0.177" unit="rad/s" displayUnit="deg/s" min="0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="adapt_friction" valueReference="70" causality="parameter" variability="fixed" description="Model 2: adapt the friction levels online from the estimate's jump across each rack reversal">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="adapt_gain" valueReference="71" causality="parameter" variability="fixed" description="Model 2: fraction of each reversal's measured friction error applied to the friction scale">
      <Real start="0.1" unit="1" min="0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="adapt_window" valueReference="72" causality="parameter" variability="fixed" description="Model 2: length of the windows before and after a reversal in which the rack force is fitted by a quadratic (at most 64 samples)">
      <Real start="0.02" unit="s" displayUnit="ms" min="0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="v_r_est" valueReference="73" causality="output" variability="continuous" initial="calculated" description="Estimated rack speed (model 1: rotor speed / i_APA)">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="x_r_est" valueReference="74" causality="output" variability="continuous" initial="calculated" description="Estimated rack position (model 1: rotor angle / i_APA)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="F_f_est" valueReference="75" causality="output" variability="continuous" initial="calculated" description="Model 2: rack friction force at the estimated rack speed (eq. 5, scaled); model 1: T_f_est i_APA">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="friction_scale" valueReference="76" causality="output" variability="continuous" initial="calculated" description="Friction level in use relative to the parameters: learned (learn_gear; carry it over as friction_scale_start), adapted (adapt_friction), else 1">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="L2_xm_phi" valueReference="77" causality="calculatedParameter" variability="fixed" initial="calculated" description="Model 2 Kalman gain while sliding: rotor-side position row, angle measurement">
      <Real unit="m/rad"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="L2_vm_phi" valueReference="78" causality="calculatedParameter" variability="fixed" initial="calculated" description="Model 2 Kalman gain while sliding: rotor-side speed row, angle measurement">
      <Real unit="m/(s.rad)"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="L2_xr_phi" valueReference="79" causality="calculatedParameter" variability="fixed" initial="calculated" description="Model 2 Kalman gain while sliding: rack position row, angle measurement">
      <Real unit="m/rad"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="L2_vr_phi" valueReference="80" causality="calculatedParameter" variability="fixed" initial="calculated" description="Model 2 Kalman gain while sliding: rack speed row, angle measurement">
      <Real unit="m/(s.rad)"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="L2_F_phi" valueReference="81" causality="calculatedParameter" variability="fixed" initial="calculated" description="Model 2 Kalman gain while sliding: rack force row, angle measurement">
      <Real unit="N/rad"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="L2_dF_phi" valueReference="82" causality="calculatedParameter" variability="fixed" initial="calculated" description="Model 2 Kalman gain while sliding: rack force rate row, angle measurement">
      <Real unit="N/(s.rad)"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="L2_xm_omega" valueReference="83" causality="calculatedParameter" variability="fixed" initial="calculated" description="Model 2 Kalman gain while sliding: rotor-side position row, speed measurement">
      <Real unit="m.s/rad"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="L2_vm_omega" valueReference="84" causality="calculatedParameter" variability="fixed" initial="calculated" description="Model 2 Kalman gain while sliding: rotor-side speed row, speed measurement">
      <Real unit="m/rad"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="L2_xr_omega" valueReference="85" causality="calculatedParameter" variability="fixed" initial="calculated" description="Model 2 Kalman gain while sliding: rack position row, speed measurement">
      <Real unit="m.s/rad"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="L2_vr_omega" valueReference="86" causality="calculatedParameter" variability="fixed" initial="calculated" description="Model 2 Kalman gain while sliding: rack speed row, speed measurement">
      <Real unit="m/rad"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="L2_F_omega" valueReference="87" causality="calculatedParameter" variability="fixed" initial="calculated" description="Model 2 Kalman gain while sliding: rack force row, speed measurement">
      <Real unit="N.s/rad"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="L2_dF_omega" valueReference="88" causality="calculatedParameter" variability="fixed" initial="calculated" description="Model 2 Kalman gain while sliding: rack force rate row, speed measurement">
      <Real unit="N/rad"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="pole2_1" valueReference="89" causality="calculatedParameter" variability="fixed" initial="calculated" description="Model 2 error dynamics while sliding: slowest pole, |ln z| / (2 pi T_s)">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="pole2_2" valueReference="90" causality="calculatedParameter" variability="fixed" initial="calculated" description="Model 2 error dynamics while sliding: second pole">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="pole2_3" valueReference="91" causality="calculatedParameter" variability="fixed" initial="calculated" description="Model 2 error dynamics while sliding: third pole">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="pole2_4" valueReference="92" causality="calculatedParameter" variability="fixed" initial="calculated" description="Model 2 error dynamics while sliding: fourth pole">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="pole2_5" valueReference="93" causality="calculatedParameter" variability="fixed" initial="calculated" description="Model 2 error dynamics while sliding: fifth pole">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="pole2_6" valueReference="94" causality="calculatedParameter" variability="fixed" initial="calculated" description="Model 2 error dynamics while sliding: fastest pole">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="sigma_v_phi_2" valueReference="95" causality="parameter" variability="fixed" description="Model 2 LQE weight: measurement noise of the angle sensor">
      <Real start="0.000059" unit="rad" displayUnit="deg" min="0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="beta_Fr" valueReference="96" causality="parameter" variability="fixed" description="Model 2 disturbance model: decay rate of F_r (F_r' = -beta_Fr F_r + F_r', a first-order Gauss-Markov force when the rate's weight is small); 0: none">
      <Real start="0" unit="1/s" min="0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="beta_dFr" valueReference="97" causality="parameter" variability="fixed" description="Model 2 disturbance model: decay rate of the rate state (F_r'' = -beta_dFr F_r' + w, a Gauss-Markov rate); 0: F_r'' = w">
      <Real start="15" unit="1/s" min="0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="sigma_v_stick" valueReference="98" causality="parameter" variability="fixed" description="Model 2 LQE weight: uncertainty of the rack speed at which the rack friction is linearised; the friction's slope times it (at most F_s_r) is rack-force noise per sample, large where the rack sticks; 0: none">
      <Real start="0.00053" unit="m/s" displayUnit="mm/s" min="0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="estimate_valid" valueReference="99" causality="output" variability="discrete" initial="calculated" description="False while a sensor fault is detected and until the observer has recovered from it; F_r_est is then held and decays to 0 (fault_decay)">
      <Boolean/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="fault_code" valueReference="100" causality="output" variability="discrete" initial="calculated" description="Which plausibility checks fired in the current fault (0: none): 1 non-finite input, 2 out of range, 4 rotor angle and speed disagree, 8 torque spike, 16 torque noise, 32 torque frozen, 64 innovation">
      <Integer/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="nis" valueReference="101" causality="output" variability="continuous" initial="calculated" description="Normalised innovation squared of the last sample, nu' S^-1 nu with S = C P C' + R of the filter's design (about the number of measurements when model and weights fit the signals)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="fault_detection" valueReference="102" causality="parameter" variability="fixed" description="Plausibility checks of the inputs and the innovations (estimate_valid, fault_code); off: every sample counts as valid">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="T_em_range" valueReference="103" causality="parameter" variability="fixed" description="Largest plausible |T_em| (the ECU's motor torque command)">
      <Real start="10" unit="N.m" min="0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="T_sen_range" valueReference="104" causality="parameter" variability="fixed" description="Range of the torque sensor: a larger |T_sen| is a fault">
      <Real start="20" unit="N.m" min="0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="omega_ro_range" valueReference="105" causality="parameter" variability="fixed" description="Range of the rotor speed sensor: a larger |omega_ro| is a fault">
      <Real start="700" unit="rad/s" displayUnit="deg/s" min="0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="consistency_bound" valueReference="106" causality="parameter" variability="fixed" description="Largest plausible difference between the rotor angle's change and the integral of the rotor speed over the last 20 input sets">
      <Real start="0.01" unit="rad" displayUnit="deg" min="0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="T_sen_rate_max" valueReference="107" causality="parameter" variability="fixed" description="Fastest plausible change of T_sen between two input sets (faster is a spike)">
      <Real start="2000" unit="N.m/s" min="0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="T_sen_noise_max" valueReference="108" causality="parameter" variability="fixed" description="Largest plausible noise of the torque sensor (standard deviation, estimated from the second difference over 20 input sets)">
      <Real start="0.1" unit="N.m" min="0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="frozen_time" valueReference="109" causality="parameter" variability="fixed" description="T_sen exactly unchanged for this long while |omega_ro| &gt; 2 rad/s is a frozen sensor; 0: no frozen check (for a coarsely quantised torque sensor)">
      <Real start="0.02" unit="s" displayUnit="ms" min="0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="nis_max" valueReference="110" causality="parameter" variability="fixed" description="Largest plausible normalised innovation squared of one sample (fault-free runs reach 5e4 with the paper's observer, 600 with the extended one)">
      <Real start="1000000" unit="1" min="0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="nis_mean_max" valueReference="111" causality="parameter" variability="fixed" description="Largest plausible mean of the normalised innovation squared over 20 samples">
      <Real start="200000" unit="1" min="0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="recovery_time" valueReference="112" causality="parameter" variability="fixed" description="How long every input check must pass after a fault before the observer restarts (its estimate is valid again 0.02 s later)">
      <Real start="0.02" unit="s" displayUnit="ms" min="0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="fault_decay" valueReference="113" causality="parameter" variability="fixed" description="Time constant with which the held estimate decays to 0 while the estimate is not valid">
      <Real start="0.5" unit="s" displayUnit="ms" min="0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="v_x" valueReference="114" causality="input" variability="continuous" description="Vehicle speed from the vehicle bus (optional); below 1 m/s (0: not connected, the bench, parking) the observer is steering-only">
      <Real start="0" unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="a_y" valueReference="115" causality="input" variability="continuous" description="Lateral acceleration from the vehicle bus (optional, used when v_x &gt;= 1 m/s)">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="omega_z" valueReference="116" causality="input" variability="continuous" description="Yaw rate from the vehicle bus (optional, used when v_x &gt;= 1 m/s)">
      <Real start="0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="learn_gear" valueReference="117" causality="parameter" variability="fixed" description="Model 2: identify the friction level and a load model of the rack force online (recursive least squares where the rack slides) and use the load model where the rack sticks; off: the calibrated friction and no load model">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="learn_memory" valueReference="118" causality="parameter" variability="fixed" description="Model 2 learning: memory of the friction level (temperature, wear): its random walk per learned sample is its prior variance times T_s / learn_memory; the load model keeps all it learned">
      <Real start="100000" unit="s" displayUnit="ms" min="0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="learn_settle" valueReference="119" causality="parameter" variability="fixed" description="Model 2 learning: how long the rack must slide in one direction before a sample is learned from">
      <Real start="0.03" unit="s" displayUnit="ms" min="0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="learn_residual" valueReference="120" causality="parameter" variability="fixed" description="Model 2 learning: standard deviation of the identification's residual (the load model's misfit where the rack slides)">
      <Real start="20" unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="learn_confidence_min" valueReference="121" causality="parameter" variability="fixed" description="Model 2 learning: with vehicle signals, or on a bench (learn_inertia), the load model serves as a third measurement of F_r where the rack sticks once learn_confidence reaches this">
      <Real start="0.9" unit="1" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="sigma_v_load" valueReference="122" causality="parameter" variability="fixed" description="Model 2 learning: measurement noise of the load model's force as a third measurement of F_r where the rack sticks with vehicle signals (on a bench, learn_inertia on: sigma_v_load_bench)">
      <Real start="300" unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="friction_scale_start" valueReference="123" causality="parameter" variability="fixed" description="Model 2 learning: friction scale to start from (the friction_scale output of an earlier run to carry it over)">
      <Real start="1" unit="1" min="0.3" max="3"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="load_k_x_start" valueReference="124" causality="parameter" variability="fixed" description="Model 2 learning: load model's rack-position coefficient to start from (load_k_x of an earlier run)">
      <Real start="0" unit="N/m"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="load_k_x3_start" valueReference="125" causality="parameter" variability="fixed" description="Model 2 learning: load model's cubic rack-position coefficient to start from (load_k_x3 of an earlier run)">
      <Real start="0" unit="N/m3"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="load_k_ay_start" valueReference="126" causality="parameter" variability="fixed" description="Model 2 learning: load model's lateral-acceleration coefficient to start from (load_k_ay of an earlier run)">
      <Real start="0" unit="N.s2/m"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="load_k_yaw_start" valueReference="127" causality="parameter" variability="fixed" description="Model 2 learning: load model's yaw-acceleration coefficient to start from (load_k_yaw of an earlier run)">
      <Real start="0" unit="N.s2/rad"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="load_b_start" valueReference="128" causality="parameter" variability="fixed" description="Model 2 learning: load model's rack-speed coefficient to start from (load_b of an earlier run)">
      <Real start="0" unit="N.s/m"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="load_k_x" valueReference="129" causality="output" variability="continuous" initial="calculated" description="Model 2 learning: identified load model, rack-position coefficient">
      <Real unit="N/m"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="load_k_x3" valueReference="130" causality="output" variability="continuous" initial="calculated" description="Model 2 learning: identified load model, cubic rack-position coefficient (the linkage's progression)">
      <Real unit="N/m3"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="load_k_ay" valueReference="131" causality="output" variability="continuous" initial="calculated" description="Model 2 learning: identified load model, lateral-acceleration coefficient (front axle side force times trail); without vehicle signals in a car (learn_inertia off) the coefficient of a_y's stand-in, the rack position lagged by 0.1 s times 1000 1/s^2 (1 m/s^2 per mm)">
      <Real unit="N.s2/m"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="load_k_yaw" valueReference="132" causality="output" variability="continuous" initial="calculated" description="Model 2 learning: identified load model, yaw-acceleration coefficient">
      <Real unit="N.s2/rad"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="load_b" valueReference="133" causality="output" variability="continuous" initial="calculated" description="Model 2 learning: identified load model, rack-speed coefficient (the force in phase with the rack speed)">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="F_r_load" valueReference="134" causality="output" variability="continuous" initial="calculated" description="Model 2 learning: the load model's rack force at the present state and vehicle signals (until 500 samples are learned in the run, the start load model's, which learn_confidence checks)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="learn_confidence" valueReference="135" causality="output" variability="continuous" initial="calculated" description="Model 2 learning: 1 - misfit / power of the load model and friction on the unfiltered samples learned from (smoothed over 10 s of them); before 500 samples are learned in the run, the start load model (the carried load_k_*_start) checked against the estimate on the sliding samples (from 200 of them), 0 unless it explains the load to 0.998; the learned friction is used from 0.6 on">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="learn_updates" valueReference="136" causality="output" variability="continuous" initial="calculated" description="Model 2 learning: samples learned from so far">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="learn_filter" valueReference="137" causality="parameter" variability="fixed" description="Model 2 learning: time constant of the critically damped second-order low-pass applied alike to every signal of the identification (takes out the bus's noise and steps)">
      <Real start="0.1" unit="s" displayUnit="ms" min="0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="load_k_r_start" valueReference="138" causality="parameter" variability="fixed" description="Model 2 learning: load model's yaw-rate coefficient to start from (load_k_r of an earlier run)">
      <Real start="0" unit="N.s/rad"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="load_k_r" valueReference="139" causality="output" variability="continuous" initial="calculated" description="Model 2 learning: identified load model, yaw-rate coefficient">
      <Real unit="N.s/rad"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="learn_balance_time" valueReference="140" causality="parameter" variability="fixed" description="Model 2 learning: a sample is learned from only if the rack slid in each direction at least 5 % of this recent time (one way only, friction and load cannot be told apart)">
      <Real start="5" unit="s" displayUnit="ms" min="0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="learn_speed" valueReference="141" causality="parameter" variability="fixed" description="Model 2 learning: the rack speed beyond which it slides for the identification (slower, the friction is in its Stribeck range and the estimate's error is not the friction law's)">
      <Real start="0.0015" unit="m/s" displayUnit="mm/s" min="0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="load_share" valueReference="142" causality="output" variability="continuous" initial="calculated" description="Model 2 learning: how far the estimate rests on the load model (the vehicle path, or a bench's load) rather than the steering signals, the DC gain from the load model's force to F_r_est at the present friction slope (0: not used)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="grip_utilisation" valueReference="143" causality="output" variability="continuous" initial="calculated" description="Front axle's friction utilisation |F_yf| / (mu F_zf), 0..1: from the trail (the aligning moment in F_r_est over F_yf_est, brush tyre model) where |F_yf| &gt; 0.1 F_zf, else |F_yf| / (mu_est F_zf); 0 below v_x 5 m/s">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="mu_est" valueReference="144" causality="output" variability="continuous" initial="calculated" description="Road friction coefficient estimate: |F_yf| / (grip_utilisation F_zf) while observable (grip_confidence &gt; 0), else held (starts at mu_start); never below the friction in use">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="grip_confidence" valueReference="145" causality="output" variability="continuous" initial="calculated" description="How far mu is observable now, 0..1: 0 straight ahead, slowly or below 40 % utilisation, 1 from 60 % on with |F_yf| &gt; 0.2 F_zf">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="F_yf_est" valueReference="146" causality="output" variability="continuous" initial="calculated" description="Front axle's lateral force from a_y and the yaw acceleration (m l_r a_y + I_z_veh omega_z') / (l_f + l_r), filtered (grip_filter)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="trail_est" valueReference="147" causality="output" variability="continuous" initial="calculated" description="Total trail: the aligning moment F_r_est / i_li - k_w delta (delayed by grip_delay, filtered) over F_yf_est; n_c + n_p0 while not read">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="trail_scale" valueReference="148" causality="output" variability="continuous" initial="calculated" description="Trail level learned at low utilisation relative to n_c + n_p0 (tyre, caster and the estimate's gain; carry it over as trail_scale_start)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="grip_estimation" valueReference="149" causality="parameter" variability="fixed" description="Estimate the front axle's grip utilisation and the road's mu from F_r_est and the vehicle bus (v_x, a_y, omega_z)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="m_veh" valueReference="150" causality="parameter" variability="fixed" description="Vehicle mass (nominal)">
      <Real start="1550" unit="kg" min="0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="I_z_veh" valueReference="151" causality="parameter" variability="fixed" description="Vehicle yaw inertia (nominal)">
      <Real start="2500" unit="kg.m2" min="0"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="l_f" valueReference="152" causality="parameter" variability="fixed" description="Centre of gravity to front axle">
      <Real start="1.4" unit="m" displayUnit="mm" min="0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="l_r" valueReference="153" causality="parameter" variability="fixed" description="Centre of gravity to rear axle">
      <Real start="1.41" unit="m" displayUnit="mm" min="0"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="n_c" valueReference="154" causality="parameter" variability="fixed" description="Caster (mechanical) trail">
      <Real start="0.025" unit="m" displayUnit="mm" min="0"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="n_p0" valueReference="155" causality="parameter" variability="fixed" description="Tyre's pneumatic trail at zero slip">
      <Real start="0.03" unit="m" displayUnit="mm" min="0"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="k_w" valueReference="156" causality="parameter" variability="fixed" description="Kingpin moment per wheel angle (jacking), subtracted from the aligning moment">
      <Real start="120" unit="N.m/rad" min="0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="i_li2" valueReference="157" causality="parameter" variability="fixed" description="Linkage progression: i_li(x_r) = i_li0 + i_li2 x_r^2 (as the plant)">
      <Real start="229" unit="rad/m3" min="0"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="grip_filter" valueReference="158" causality="parameter" variability="fixed" description="Time constant of the critically damped second-order low-pass on a_y, omega_z (its rate is the yaw acceleration) and the aligning moment">
      <Real start="0.03" unit="s" displayUnit="ms" min="0"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="grip_delay" valueReference="159" causality="parameter" variability="fixed" description="Delay of the aligning moment to meet the bus signals (their latency and half their period), rounded to samples, at most 63">
      <Real start="0.025" unit="s" displayUnit="ms" min="0"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="trail_memory" valueReference="160" causality="parameter" variability="fixed" description="Time constant of the trail scale's learning (while learning); 0: not learned">
      <Real start="20" unit="s" displayUnit="ms" min="0"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="mu_start" valueReference="161" causality="parameter" variability="fixed" description="mu_est to start from (mu_est of an earlier run to carry it over)">
      <Real start="1" unit="1" min="0.1" max="1.5"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="trail_scale_start" valueReference="162" causality="parameter" variability="fixed" description="Trail scale to start from (trail_scale of an earlier run)">
      <Real start="1" unit="1" min="0.5" max="2"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="inertia_scale" valueReference="163" causality="output" variability="continuous" initial="calculated" description="Model 2 learning: the rotor side's inertia (rotor, belt, ball nut) in use relative to J_ro and J_ba, learned from the acceleration where the rack slides both ways with learn_inertia (0.7-1.5; else and until known to 2 % inertia_scale_start)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="inertia_scale_start" valueReference="164" causality="parameter" variability="fixed" description="Model 2 learning: inertia scale to start from (the inertia_scale output of an earlier run to carry it over)">
      <Real start="1" unit="1" min="0.7" max="1.5"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="learn_inertia" valueReference="165" causality="parameter" variability="fixed" description="Model 2 learning: on a test bench: use the learned inertia scale, and the load model (a static load of x and v) as a measurement of F_r where the rack sticks (in a car the tyres' relaxation is in the rack's acceleration too and biases it; there inertia_scale_start from the bench is used)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="mode_filter" valueReference="166" causality="parameter" variability="fixed" description="Model 2: notch F_r_est at the gear's own mode (the rotor side against the rack side on the ball screw and belt), which rings where the rack slides slowly on its falling friction; the notch follows the ring's frequency (mode_frequency), a lead keeps the phase below it">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="mode_frequency" valueReference="167" causality="output" variability="continuous" initial="calculated" description="Model 2: the frequency F_r_est is notched at: the gear's mode, from the 2-mass model (sqrt(c_s (1/M_m + 1/m_2)) / 2 pi) and then the ring's own (0.5-1.5 times the model's); 0 with mode_filter off or the paper's observer">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="mode_frequency_start" valueReference="168" causality="parameter" variability="fixed" description="Model 2: the notch's frequency to start from (the mode_frequency output of an earlier run to carry it over); 0, or one outside 0.5-1.5 times the model's mode, starts from the model's">
      <Real start="0" unit="Hz" min="0"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="learn_stiffness" valueReference="169" causality="parameter" variability="fixed" description="Model 2 learning: report the ball screw's and belt's stiffness that the gear's own mode says (stiffness_scale, from mode_frequency and the inertia in use) where it is more than 20 % off the model's (fully from 30 %: the ring is a limit cycle's, a few % off the linear mode, and the masses are the model's); needs mode_filter; a later run's design starts from it (stiffness_scale_start)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="stiffness_scale" valueReference="170" causality="output" variability="continuous" initial="calculated" description="Model 2 learning: the ball screw's and belt's stiffness relative to c_sc and c_be in series that the gear's own mode says (stiffness_scale_start times what the tracked mode says of the design's; not used in the run: carry it over)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="stiffness_scale_start" valueReference="171" causality="parameter" variability="fixed" description="Model 2: the ball screw's and belt's stiffness the design is for, relative to c_sc and c_be (the stiffness_scale output of an earlier run, an end-of-line test's, to carry it over)">
      <Real start="1" unit="1" min="0.25" max="2.25"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="friction_scale_sd" valueReference="172" causality="output" variability="continuous" initial="calculated" description="Model 2 learning: standard deviation of the learned friction scale (the fit's, whether or not its scale is in use yet; 0 with learning off); carry it over with friction_scale as friction_scale_sd_start">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="friction_scale_sd_start" valueReference="173" causality="parameter" variability="fixed" description="Model 2 learning: how well the friction scale to start from is known (the friction_scale_sd output of the earlier run that gave friction_scale_start); the run then moves it only as far as its own evidence outweighs that; 0 starts from the prior (knowing nothing, standard deviation 0.5)">
      <Real start="0" unit="1" min="0"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="turn_damping" valueReference="174" causality="parameter" variability="fixed" description="Tyres' torsional damping while rolling: the rack force's part turn_damping delta' / v_x (delta' the wheels' steering rate from the estimated rack speed), subtracted from the aligning moment above v_x 5 m/s (a rolling tyre resists steering like a damper whose rate falls with speed: the torsion k_p's relaxation over sigma_p gives k_p sigma_p); 0: not subtracted">
      <Real start="1800" unit="N.m2/rad" min="0"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="trail_peak" valueReference="175" causality="output" variability="continuous" initial="calculated" description="The tyre's pneumatic trail at its lateral force's peak relative to n_p0 (the brush tyre's 0; a real tyre's trail passes 0 before or after its peak): the trail ratio is read as trail_peak + (1 - trail_peak) times the brush tyre's; learned in a corner whose force falls 3 % from its peak while the driver steers further in, as the value whose readings of mu before the peak meet the peak's (-0.2..0.2); carry it over as trail_peak_start">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="learn_trail_peak" valueReference="176" causality="parameter" variability="fixed" description="Learn trail_peak at the axle force's peaks (else it stays trail_peak_start)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="trail_peak_start" valueReference="177" causality="parameter" variability="fixed" description="trail_peak to start from (the trail_peak output of an earlier run, on any road, to carry it over); 0: the brush tyre's">
      <Real start="0" unit="1" min="-0.2" max="0.2"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="sigma_v_load_bench" valueReference="178" causality="parameter" variability="fixed" description="Model 2 learning on a test bench (learn_inertia on): measurement noise of the load model's force as a third measurement of F_r where the rack sticks (the bench's load is static, a spring and damper of x and v that the load model fits; in a car sigma_v_load)">
      <Real start="100" unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="stick_smoothing" valueReference="179" causality="parameter" variability="fixed" description="Model 2: in a car (v_x at least 5 m/s), where the rack is slow (the 10 ms mean of |v_r_est| below 4 mm/s, fully; none from 8 mm/s) and the estimate rattles (its part above 20 Hz, second-order high-pass, above 6 N RMS over 20 ms, fully from 12 N), F_r_est is low-passed at 10 Hz: a stick-slipping rack's friction switches faster than the friction the filter removes, a rolling car's rack force has next to nothing above 20 Hz; off, or outside those conditions, F_r_est is the notched estimate bit for bit (the grip estimate reads that one always)">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="176" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="6" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="7" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="8" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="9" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="10" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="11" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="12" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="13" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="14" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="15" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="16" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="17" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="18" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="19" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="74" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="75" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="76" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="77" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="78" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="79" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="80" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="81" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="82" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="83" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="84" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="85" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="86" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="87" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="88" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="89" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="90" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="91" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="92" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="93" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="94" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="95" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="100" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="101" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="102" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="130" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="131" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="132" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="133" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="134" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="135" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="136" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="137" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="140" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="143" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="144" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="145" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="146" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="147" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="148" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="149" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="164" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="168" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="171" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="173" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
      <Unknown index="176" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 96 97 98 99 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 138 139 141 142 150 151 152 153 154 155 156 157 158 159 160 161 162 163 165 166 167 169 170 172 174 175 177 178 179 180"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
