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
    <Unit name="N.s/rad"><BaseUnit kg="1" m="1" s="-1" rad="-1"/></Unit>
    <Unit name="N/rad"><BaseUnit kg="1" m="1" s="-2" rad="-1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="rad/m"><BaseUnit rad="1" m="-1"/></Unit>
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
    <ScalarVariable name="sigma_v_phi" valueReference="41" causality="parameter" variability="fixed" description="LQE weight: measurement noise (standard deviation) of the angle sensor">
      <Real start="0.00005" unit="rad" displayUnit="deg" min="0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="sigma_v_omega" valueReference="42" causality="parameter" variability="fixed" description="LQE weight: measurement noise (standard deviation) of the speed sensor">
      <Real start="0.05" unit="rad/s" displayUnit="deg/s" min="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="6" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="7" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="8" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="9" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="10" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="11" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="12" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="13" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="14" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="15" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="16" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="17" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="18" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
      <Unknown index="19" dependencies="1 2 3 4 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
