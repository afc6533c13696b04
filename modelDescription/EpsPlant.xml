<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table in src/models by the packaging crate (make model-descriptions); do not edit. -->
<fmiModelDescription fmiVersion="2.0" modelName="EpsPlant" guid="{3f6c1a52-8e0b-4d1e-9a57-eb5f0c4a2001}" description="Rack-assist electric power steering: nonlinear 4-mass model with friction on every body, motor lag and dead time (Fankem, Weiskircher, Mueller, eq. 1-5); 3-, 2- and 1-mass models selectable" author="eps-fmu developers" version="0.1.0" generationTool="eps-fmu packaging" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="EpsPlant" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="EpsPlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m/s"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="1000"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="mm/s" factor="1000"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="rad/m"><BaseUnit rad="1" m="-1"/></Unit>
    <Unit name="rad/m3"><BaseUnit rad="1" m="-3"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/></Unit>
    <Unit name="rad/s2"><BaseUnit rad="1" s="-2"/></Unit>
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
    <ScalarVariable name="T_ha" valueReference="0" causality="input" variability="continuous" description="Driver torque at the steering wheel">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="T_em_ref" valueReference="1" causality="input" variability="continuous" description="Motor torque reference from the EPS ECU (eq. 2e), limited to +-T_em_max">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="F_r" valueReference="2" causality="input" variability="continuous" description="Rack force from the tie rods (eq. 3); positive F_r pushes the rack toward negative x_r">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="phi_sw" valueReference="3" causality="output" variability="continuous" initial="calculated" description="Steering wheel angle (body 1)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="omega_sw" valueReference="4" causality="output" variability="continuous" initial="calculated" description="Steering wheel speed (body 1)">
      <Real derivative="4" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="T_sen" valueReference="5" causality="output" variability="continuous" initial="calculated" description="Torque sensor signal c_sen (phi_sw - i_pi x_r) (eq. 6); 1-mass model: torque the rigid column transmits">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="x_r" valueReference="6" causality="output" variability="continuous" initial="calculated" description="Rack position (body 2)">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="v_r" valueReference="7" causality="output" variability="continuous" initial="calculated" description="Rack speed (body 2)">
      <Real derivative="7" unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="phi_ba" valueReference="8" causality="output" variability="continuous" initial="calculated" description="Ball nut angle (body 3)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="omega_ba" valueReference="9" causality="output" variability="continuous" initial="calculated" description="Ball nut speed (body 3)">
      <Real derivative="9" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="phi_ro" valueReference="10" causality="output" variability="continuous" initial="calculated" description="Motor rotor angle (body 4)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="omega_ro" valueReference="11" causality="output" variability="continuous" initial="calculated" description="Motor rotor speed (body 4)">
      <Real derivative="11" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="T_em" valueReference="12" causality="output" variability="continuous" initial="calculated" description="Motor torque acting on the rotor after dead time and lag (eq. 2e)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="E_stored" valueReference="13" causality="output" variability="continuous" initial="calculated" description="Kinetic energy of all bodies plus energy in the torsion bar, ball screw, belt and end stop">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="W_in" valueReference="14" causality="output" variability="continuous" initial="calculated" description="Work done on the plant since the start by T_ha, T_em and F_r">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="W_diss" valueReference="15" causality="output" variability="continuous" initial="calculated" description="Work dissipated since the start by friction, dampers and the end stop">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="solver_steps" valueReference="16" causality="output" variability="discrete" initial="calculated" description="Internal integrator steps accepted since the start">
      <Integer/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="model_order" valueReference="17" causality="parameter" variability="fixed" description="Number of bodies: 4 (eq. 2), 3 (rigid ball screw), 2 (and rigid belt), 1 (and rigid column) as in sec. 2.2">
      <Integer start="4" min="1" max="4"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="x_r_start" valueReference="18" causality="parameter" variability="fixed" description="Initial rack position; all springs relaxed, all bodies at rest">
      <Real start="0" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="rel_tol" valueReference="19" causality="parameter" variability="fixed" description="Relative tolerance of the integrator's error control (the default with the default solver: within 1e-3 of each output's range on every input of the property family tried, docs/plant.md)">
      <Real start="0.000001" unit="1" min="0.000000000001" max="0.1"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="J_sw" valueReference="20" causality="parameter" variability="fixed" description="Steering wheel and upper column inertia J_1">
      <Real start="0.04" unit="kg.m2" min="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="c_sen" valueReference="21" causality="parameter" variability="fixed" description="Torsion bar (torque sensor) stiffness">
      <Real start="143" unit="N.m/rad" min="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="b_sen" valueReference="22" causality="parameter" variability="fixed" description="Torsion bar damping">
      <Real start="0.05" unit="N.m.s/rad" min="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="i_pi" valueReference="23" causality="parameter" variability="fixed" description="Pinion ratio phi_sw'/v_r (eq. 1g)">
      <Real start="125.66" unit="rad/m" min="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="T_c_sw" valueReference="24" causality="parameter" variability="fixed" description="Coulomb friction of the column (eq. 4)">
      <Real start="0.15" unit="N.m" min="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="T_s_sw" valueReference="25" causality="parameter" variability="fixed" description="Static (breakaway) friction of the column (eq. 4)">
      <Real start="0.25" unit="N.m" min="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="omega_s_sw" valueReference="26" causality="parameter" variability="fixed" description="Stribeck velocity of the column (eq. 4)">
      <Real start="0.05" unit="rad/s" displayUnit="deg/s" min="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="omega_96_sw" valueReference="27" causality="parameter" variability="fixed" description="Speed at 96 % of dry friction of the column (eq. 4)">
      <Real start="0.005" unit="rad/s" displayUnit="deg/s" min="0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="b_sw" valueReference="28" causality="parameter" variability="fixed" description="Viscous friction of the column (eq. 4)">
      <Real start="0.02" unit="N.m.s/rad" min="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="m_r" valueReference="29" causality="parameter" variability="fixed" description="Rack and tie rod mass">
      <Real start="5" unit="kg" min="0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="J_wh" valueReference="30" causality="parameter" variability="fixed" description="Road wheels and moving suspension about the kingpins (eq. 1e)">
      <Real start="2" unit="kg.m2" min="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="i_li0" valueReference="31" causality="parameter" variability="fixed" description="Linkage ratio wheel angle per rack travel at centre (eq. 1e)">
      <Real start="8.6" unit="rad/m" min="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="i_li2" valueReference="32" causality="parameter" variability="fixed" description="Linkage ratio growth: i_li(x_r) = i_li0 + i_li2 x_r^2">
      <Real start="229" unit="rad/m3"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="F_c_r" valueReference="33" causality="parameter" variability="fixed" description="Coulomb friction of the rack (eq. 5)">
      <Real start="200" unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="F_s_r" valueReference="34" causality="parameter" variability="fixed" description="Static friction of the rack (eq. 5)">
      <Real start="300" unit="N" min="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="v_s_r" valueReference="35" causality="parameter" variability="fixed" description="Stribeck velocity of the rack (eq. 5)">
      <Real start="0.005" unit="m/s" displayUnit="mm/s" min="0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="v_96_r" valueReference="36" causality="parameter" variability="fixed" description="Speed at 96 % of dry friction of the rack (eq. 5)">
      <Real start="0.0005" unit="m/s" displayUnit="mm/s" min="0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="b_r" valueReference="37" causality="parameter" variability="fixed" description="Viscous friction of the rack (eq. 5)">
      <Real start="300" unit="N.s/m" min="0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="x_r_max" valueReference="38" causality="parameter" variability="fixed" description="Rack travel to the end stop on either side">
      <Real start="0.075" unit="m" displayUnit="mm" min="0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="c_stop" valueReference="39" causality="parameter" variability="fixed" description="End-stop stiffness beyond x_r_max">
      <Real start="2000000" unit="N/m" min="0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="b_stop" valueReference="40" causality="parameter" variability="fixed" description="End-stop damping (acts only while in contact)">
      <Real start="2000" unit="N.s/m" min="0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="J_ba" valueReference="41" causality="parameter" variability="fixed" description="Ball nut and driven pulley inertia J_3">
      <Real start="0.0007" unit="kg.m2" min="0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="i_sc" valueReference="42" causality="parameter" variability="fixed" description="Ball-screw ratio phi_ba'/v_r (eq. 1f)">
      <Real start="897.6" unit="rad/m" min="0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="c_sc" valueReference="43" causality="parameter" variability="fixed" description="Ball-screw axial stiffness">
      <Real start="50000000" unit="N/m" min="0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="b_sc" valueReference="44" causality="parameter" variability="fixed" description="Ball-screw damping">
      <Real start="8700" unit="N.s/m" min="0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="T_c_ba" valueReference="45" causality="parameter" variability="fixed" description="Coulomb friction of the ball nut (eq. 4)">
      <Real start="0.05" unit="N.m" min="0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="T_s_ba" valueReference="46" causality="parameter" variability="fixed" description="Static friction of the ball nut (eq. 4)">
      <Real start="0.07" unit="N.m" min="0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="omega_s_ba" valueReference="47" causality="parameter" variability="fixed" description="Stribeck velocity of the ball nut (eq. 4)">
      <Real start="4.5" unit="rad/s" displayUnit="deg/s" min="0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="omega_96_ba" valueReference="48" causality="parameter" variability="fixed" description="Speed at 96 % of dry friction of the ball nut (eq. 4)">
      <Real start="0.45" unit="rad/s" displayUnit="deg/s" min="0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="b_ba" valueReference="49" causality="parameter" variability="fixed" description="Viscous friction of the ball nut (eq. 4)">
      <Real start="0.0001" unit="N.m.s/rad" min="0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="J_ro" valueReference="50" causality="parameter" variability="fixed" description="Rotor and drive pulley inertia J_4">
      <Real start="0.00015" unit="kg.m2" min="0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="i_be" valueReference="51" causality="parameter" variability="fixed" description="Belt ratio phi_ro'/phi_ba' (eq. 1f)">
      <Real start="2.75" unit="1" min="0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="c_be" valueReference="52" causality="parameter" variability="fixed" description="Belt stiffness referred to the nut side">
      <Real start="10000" unit="N.m/rad" min="0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="b_be" valueReference="53" causality="parameter" variability="fixed" description="Belt damping referred to the nut side">
      <Real start="0.3" unit="N.m.s/rad" min="0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="tau_em" valueReference="54" causality="parameter" variability="fixed" description="Motor torque time constant (eq. 2e)">
      <Real start="0.001" unit="s" displayUnit="ms" min="0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="T_t" valueReference="55" causality="parameter" variability="fixed" description="Motor torque dead time (eq. 2e), exact for any value">
      <Real start="0.001" unit="s" displayUnit="ms" min="0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="T_em_max" valueReference="56" causality="parameter" variability="fixed" description="Motor torque limit applied to T_em_ref">
      <Real start="5" unit="N.m" min="0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="T_c_ro" valueReference="57" causality="parameter" variability="fixed" description="Coulomb friction of the rotor (eq. 4)">
      <Real start="0.02" unit="N.m" min="0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="T_s_ro" valueReference="58" causality="parameter" variability="fixed" description="Static friction of the rotor (eq. 4)">
      <Real start="0.03" unit="N.m" min="0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="omega_s_ro" valueReference="59" causality="parameter" variability="fixed" description="Stribeck velocity of the rotor (eq. 4)">
      <Real start="12" unit="rad/s" displayUnit="deg/s" min="0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="omega_96_ro" valueReference="60" causality="parameter" variability="fixed" description="Speed at 96 % of dry friction of the rotor (eq. 4)">
      <Real start="1.2" unit="rad/s" displayUnit="deg/s" min="0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="b_ro" valueReference="61" causality="parameter" variability="fixed" description="Viscous friction of the rotor (eq. 4)">
      <Real start="0.00005" unit="N.m.s/rad" min="0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="F_stop" valueReference="62" causality="output" variability="continuous" initial="calculated" description="End-stop force on the rack beyond |x_r| &gt; x_r_max, signed like F_r (positive pushes the rack toward negative x_r); 0 off the stop">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="solver" valueReference="63" causality="parameter" variability="fixed" description="Integration method: 1 ROS2 (order 2, the first release's), 2 RODAS3 (order 3, the default until 2026-12-17), 3 RODAS4 (order 4, the default); L-stable Rosenbrock methods with embedded error estimates">
      <Integer start="3" min="1" max="3"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="realtime" valueReference="64" causality="parameter" variability="fixed" description="Fixed-cost mode for real-time rigs: realtime_substeps steps of the solver's method per communication step, no error control, no rejected step, so every fmi2DoStep does the same work (Co-Simulation; rel_tol is not used)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="realtime_substeps" valueReference="65" causality="parameter" variability="fixed" description="Real-time mode: integrator steps per communication step">
      <Integer start="1" min="1" max="64"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="alpha_sw" valueReference="66" causality="local" variability="continuous" initial="calculated" description="Steering wheel angular acceleration, derivative of omega_sw (eq. 2a)">
      <Real derivative="5" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="a_r" valueReference="67" causality="local" variability="continuous" initial="calculated" description="Rack acceleration, derivative of v_r (eq. 2b)">
      <Real derivative="8" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="alpha_ba" valueReference="68" causality="local" variability="continuous" initial="calculated" description="Ball nut angular acceleration, derivative of omega_ba (eq. 2c)">
      <Real derivative="10" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="alpha_ro" valueReference="69" causality="local" variability="continuous" initial="calculated" description="Rotor angular acceleration, derivative of omega_ro (eq. 2d)">
      <Real derivative="12" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="T_em_rate" valueReference="70" causality="local" variability="continuous" initial="calculated" description="Rate of the motor torque, derivative of T_em (eq. 2e)">
      <Real derivative="13" unit="N.m/s"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="P_in" valueReference="71" causality="local" variability="continuous" initial="calculated" description="Input power of T_ha, T_em and F_r, derivative of W_in">
      <Real derivative="15" unit="W"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="P_diss" valueReference="72" causality="local" variability="continuous" initial="calculated" description="Power dissipated by friction, dampers and the end stop, derivative of W_diss">
      <Real derivative="16" unit="W"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="4 5 7 8 9 10 11 12 13 15 16"/>
      <Unknown index="5" dependencies="4 5 7 8 9 10 11 12 13 15 16"/>
      <Unknown index="6" dependencies="4 5 7 8 9 10 11 12 13 15 16"/>
      <Unknown index="7" dependencies="4 5 7 8 9 10 11 12 13 15 16"/>
      <Unknown index="8" dependencies="4 5 7 8 9 10 11 12 13 15 16"/>
      <Unknown index="9" dependencies="4 5 7 8 9 10 11 12 13 15 16"/>
      <Unknown index="10" dependencies="4 5 7 8 9 10 11 12 13 15 16"/>
      <Unknown index="11" dependencies="4 5 7 8 9 10 11 12 13 15 16"/>
      <Unknown index="12" dependencies="4 5 7 8 9 10 11 12 13 15 16"/>
      <Unknown index="13" dependencies="4 5 7 8 9 10 11 12 13 15 16"/>
      <Unknown index="14" dependencies="4 5 7 8 9 10 11 12 13 15 16"/>
      <Unknown index="15" dependencies="4 5 7 8 9 10 11 12 13 15 16"/>
      <Unknown index="16" dependencies="4 5 7 8 9 10 11 12 13 15 16"/>
      <Unknown index="17" dependencies="4 5 7 8 9 10 11 12 13 15 16"/>
      <Unknown index="63" dependencies="4 5 7 8 9 10 11 12 13 15 16"/>
    </Outputs>
    <Derivatives>
      <Unknown index="5"/>
      <Unknown index="8"/>
      <Unknown index="10"/>
      <Unknown index="12"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="4" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="5" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="6" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="7" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="8" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="9" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="10" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="11" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="12" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="13" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="14" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="15" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="16" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="17" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="63" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="67" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="68" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="69" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="70" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="71" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="72" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
      <Unknown index="73" dependencies="1 2 3 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
