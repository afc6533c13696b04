<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table in src/models by the packaging crate (make model-descriptions); do not edit. -->
<fmiModelDescription fmiVersion="3.0" modelName="EpsPlant" instantiationToken="{3f6c1a52-8e0b-4d1e-9a57-eb5f0c4a2001}" description="Rack-assist electric power steering: nonlinear 4-mass model with friction on every body, motor lag and dead time (Fankem, Weiskircher, Mueller, eq. 1-5); 3-, 2- and 1-mass models selectable" author="eps-fmu developers" version="0.1.0" generationTool="eps-fmu packaging" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="EpsPlant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivative="true" providesAdjointDerivatives="false" providesPerElementDependencies="false" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="EpsPlant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivative="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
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
    <Float64 name="time" valueReference="1000000" description="Simulation time (the independent variable)" causality="independent" variability="continuous" unit="s" displayUnit="ms"/>
    <Float64 name="T_ha" valueReference="0" description="Driver torque at the steering wheel" causality="input" variability="continuous" start="0" unit="N.m"/>
    <Float64 name="T_em_ref" valueReference="1" description="Motor torque reference from the EPS ECU (eq. 2e), limited to +-T_em_max" causality="input" variability="continuous" start="0" unit="N.m"/>
    <Float64 name="F_r" valueReference="2" description="Rack force from the tie rods (eq. 3); positive F_r pushes the rack toward negative x_r" causality="input" variability="continuous" start="0" unit="N"/>
    <Float64 name="phi_sw" valueReference="3" description="Steering wheel angle (body 1)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="omega_sw" valueReference="4" description="Steering wheel speed (body 1)" causality="output" variability="continuous" initial="calculated" derivative="3" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="T_sen" valueReference="5" description="Torque sensor signal c_sen (phi_sw - i_pi x_r) (eq. 6); 1-mass model: torque the rigid column transmits" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="x_r" valueReference="6" description="Rack position (body 2)" causality="output" variability="continuous" initial="calculated" unit="m" displayUnit="mm"/>
    <Float64 name="v_r" valueReference="7" description="Rack speed (body 2)" causality="output" variability="continuous" initial="calculated" derivative="6" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="phi_ba" valueReference="8" description="Ball nut angle (body 3)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="omega_ba" valueReference="9" description="Ball nut speed (body 3)" causality="output" variability="continuous" initial="calculated" derivative="8" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="phi_ro" valueReference="10" description="Motor rotor angle (body 4)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="omega_ro" valueReference="11" description="Motor rotor speed (body 4)" causality="output" variability="continuous" initial="calculated" derivative="10" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="T_em" valueReference="12" description="Motor torque acting on the rotor after dead time and lag (eq. 2e)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="E_stored" valueReference="13" description="Kinetic energy of all bodies plus energy in the torsion bar, ball screw, belt and end stop" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="W_in" valueReference="14" description="Work done on the plant since the start by T_ha, T_em and F_r" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="W_diss" valueReference="15" description="Work dissipated since the start by friction, dampers and the end stop" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Int32 name="solver_steps" valueReference="16" description="Internal integrator steps accepted since the start" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="model_order" valueReference="17" description="Number of bodies: 4 (eq. 2), 3 (rigid ball screw), 2 (and rigid belt), 1 (and rigid column) as in sec. 2.2" causality="parameter" variability="fixed" start="4" min="1" max="4"/>
    <Float64 name="x_r_start" valueReference="18" description="Initial rack position; all springs relaxed, all bodies at rest" causality="parameter" variability="fixed" start="0" unit="m" displayUnit="mm"/>
    <Float64 name="rel_tol" valueReference="19" description="Relative tolerance of the integrator's error control (the default with the default solver: within 1e-3 of each output's range on every input of the property family tried, docs/plant.md)" causality="parameter" variability="fixed" start="0.000001" unit="1" min="0.000000000001" max="0.1"/>
    <Float64 name="J_sw" valueReference="20" description="Steering wheel and upper column inertia J_1" causality="parameter" variability="fixed" start="0.04" unit="kg.m2" min="0"/>
    <Float64 name="c_sen" valueReference="21" description="Torsion bar (torque sensor) stiffness" causality="parameter" variability="fixed" start="143" unit="N.m/rad" min="0"/>
    <Float64 name="b_sen" valueReference="22" description="Torsion bar damping" causality="parameter" variability="fixed" start="0.05" unit="N.m.s/rad" min="0"/>
    <Float64 name="i_pi" valueReference="23" description="Pinion ratio phi_sw'/v_r (eq. 1g)" causality="parameter" variability="fixed" start="125.66" unit="rad/m" min="0"/>
    <Float64 name="T_c_sw" valueReference="24" description="Coulomb friction of the column (eq. 4)" causality="parameter" variability="fixed" start="0.15" unit="N.m" min="0"/>
    <Float64 name="T_s_sw" valueReference="25" description="Static (breakaway) friction of the column (eq. 4)" causality="parameter" variability="fixed" start="0.25" unit="N.m" min="0"/>
    <Float64 name="omega_s_sw" valueReference="26" description="Stribeck velocity of the column (eq. 4)" causality="parameter" variability="fixed" start="0.05" unit="rad/s" displayUnit="deg/s" min="0"/>
    <Float64 name="omega_96_sw" valueReference="27" description="Speed at 96 % of dry friction of the column (eq. 4)" causality="parameter" variability="fixed" start="0.005" unit="rad/s" displayUnit="deg/s" min="0"/>
    <Float64 name="b_sw" valueReference="28" description="Viscous friction of the column (eq. 4)" causality="parameter" variability="fixed" start="0.02" unit="N.m.s/rad" min="0"/>
    <Float64 name="m_r" valueReference="29" description="Rack and tie rod mass" causality="parameter" variability="fixed" start="5" unit="kg" min="0"/>
    <Float64 name="J_wh" valueReference="30" description="Road wheels and moving suspension about the kingpins (eq. 1e)" causality="parameter" variability="fixed" start="2" unit="kg.m2" min="0"/>
    <Float64 name="i_li0" valueReference="31" description="Linkage ratio wheel angle per rack travel at centre (eq. 1e)" causality="parameter" variability="fixed" start="8.6" unit="rad/m" min="0"/>
    <Float64 name="i_li2" valueReference="32" description="Linkage ratio growth: i_li(x_r) = i_li0 + i_li2 x_r^2" causality="parameter" variability="fixed" start="229" unit="rad/m3"/>
    <Float64 name="F_c_r" valueReference="33" description="Coulomb friction of the rack (eq. 5)" causality="parameter" variability="fixed" start="200" unit="N" min="0"/>
    <Float64 name="F_s_r" valueReference="34" description="Static friction of the rack (eq. 5)" causality="parameter" variability="fixed" start="300" unit="N" min="0"/>
    <Float64 name="v_s_r" valueReference="35" description="Stribeck velocity of the rack (eq. 5)" causality="parameter" variability="fixed" start="0.005" unit="m/s" displayUnit="mm/s" min="0"/>
    <Float64 name="v_96_r" valueReference="36" description="Speed at 96 % of dry friction of the rack (eq. 5)" causality="parameter" variability="fixed" start="0.0005" unit="m/s" displayUnit="mm/s" min="0"/>
    <Float64 name="b_r" valueReference="37" description="Viscous friction of the rack (eq. 5)" causality="parameter" variability="fixed" start="300" unit="N.s/m" min="0"/>
    <Float64 name="x_r_max" valueReference="38" description="Rack travel to the end stop on either side" causality="parameter" variability="fixed" start="0.075" unit="m" displayUnit="mm" min="0"/>
    <Float64 name="c_stop" valueReference="39" description="End-stop stiffness beyond x_r_max" causality="parameter" variability="fixed" start="2000000" unit="N/m" min="0"/>
    <Float64 name="b_stop" valueReference="40" description="End-stop damping (acts only while in contact)" causality="parameter" variability="fixed" start="2000" unit="N.s/m" min="0"/>
    <Float64 name="J_ba" valueReference="41" description="Ball nut and driven pulley inertia J_3" causality="parameter" variability="fixed" start="0.0007" unit="kg.m2" min="0"/>
    <Float64 name="i_sc" valueReference="42" description="Ball-screw ratio phi_ba'/v_r (eq. 1f)" causality="parameter" variability="fixed" start="897.6" unit="rad/m" min="0"/>
    <Float64 name="c_sc" valueReference="43" description="Ball-screw axial stiffness" causality="parameter" variability="fixed" start="50000000" unit="N/m" min="0"/>
    <Float64 name="b_sc" valueReference="44" description="Ball-screw damping" causality="parameter" variability="fixed" start="8700" unit="N.s/m" min="0"/>
    <Float64 name="T_c_ba" valueReference="45" description="Coulomb friction of the ball nut (eq. 4)" causality="parameter" variability="fixed" start="0.05" unit="N.m" min="0"/>
    <Float64 name="T_s_ba" valueReference="46" description="Static friction of the ball nut (eq. 4)" causality="parameter" variability="fixed" start="0.07" unit="N.m" min="0"/>
    <Float64 name="omega_s_ba" valueReference="47" description="Stribeck velocity of the ball nut (eq. 4)" causality="parameter" variability="fixed" start="4.5" unit="rad/s" displayUnit="deg/s" min="0"/>
    <Float64 name="omega_96_ba" valueReference="48" description="Speed at 96 % of dry friction of the ball nut (eq. 4)" causality="parameter" variability="fixed" start="0.45" unit="rad/s" displayUnit="deg/s" min="0"/>
    <Float64 name="b_ba" valueReference="49" description="Viscous friction of the ball nut (eq. 4)" causality="parameter" variability="fixed" start="0.0001" unit="N.m.s/rad" min="0"/>
    <Float64 name="J_ro" valueReference="50" description="Rotor and drive pulley inertia J_4" causality="parameter" variability="fixed" start="0.00015" unit="kg.m2" min="0"/>
    <Float64 name="i_be" valueReference="51" description="Belt ratio phi_ro'/phi_ba' (eq. 1f)" causality="parameter" variability="fixed" start="2.75" unit="1" min="0"/>
    <Float64 name="c_be" valueReference="52" description="Belt stiffness referred to the nut side" causality="parameter" variability="fixed" start="10000" unit="N.m/rad" min="0"/>
    <Float64 name="b_be" valueReference="53" description="Belt damping referred to the nut side" causality="parameter" variability="fixed" start="0.3" unit="N.m.s/rad" min="0"/>
    <Float64 name="tau_em" valueReference="54" description="Motor torque time constant (eq. 2e)" causality="parameter" variability="fixed" start="0.001" unit="s" displayUnit="ms" min="0"/>
    <Float64 name="T_t" valueReference="55" description="Motor torque dead time (eq. 2e), exact for any value" causality="parameter" variability="fixed" start="0.001" unit="s" displayUnit="ms" min="0"/>
    <Float64 name="T_em_max" valueReference="56" description="Motor torque limit applied to T_em_ref" causality="parameter" variability="fixed" start="5" unit="N.m" min="0"/>
    <Float64 name="T_c_ro" valueReference="57" description="Coulomb friction of the rotor (eq. 4)" causality="parameter" variability="fixed" start="0.02" unit="N.m" min="0"/>
    <Float64 name="T_s_ro" valueReference="58" description="Static friction of the rotor (eq. 4)" causality="parameter" variability="fixed" start="0.03" unit="N.m" min="0"/>
    <Float64 name="omega_s_ro" valueReference="59" description="Stribeck velocity of the rotor (eq. 4)" causality="parameter" variability="fixed" start="12" unit="rad/s" displayUnit="deg/s" min="0"/>
    <Float64 name="omega_96_ro" valueReference="60" description="Speed at 96 % of dry friction of the rotor (eq. 4)" causality="parameter" variability="fixed" start="1.2" unit="rad/s" displayUnit="deg/s" min="0"/>
    <Float64 name="b_ro" valueReference="61" description="Viscous friction of the rotor (eq. 4)" causality="parameter" variability="fixed" start="0.00005" unit="N.m.s/rad" min="0"/>
    <Float64 name="F_stop" valueReference="62" description="End-stop force on the rack beyond |x_r| &gt; x_r_max, signed like F_r (positive pushes the rack toward negative x_r); 0 off the stop" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Int32 name="solver" valueReference="63" description="Integration method: 1 ROS2 (order 2, the first release's), 2 RODAS3 (order 3, the default until 2026-12-17), 3 RODAS4 (order 4, the default); L-stable Rosenbrock methods with embedded error estimates" causality="parameter" variability="fixed" start="3" min="1" max="3"/>
    <Boolean name="realtime" valueReference="64" description="Fixed-cost mode for real-time rigs: realtime_substeps steps of the solver's method per communication step, no error control, no rejected step, so every fmi2DoStep does the same work (Co-Simulation; rel_tol is not used)" causality="parameter" variability="fixed" start="false"/>
    <Int32 name="realtime_substeps" valueReference="65" description="Real-time mode: integrator steps per communication step" causality="parameter" variability="fixed" start="1" min="1" max="64"/>
    <Float64 name="alpha_sw" valueReference="66" description="Steering wheel angular acceleration, derivative of omega_sw (eq. 2a)" causality="local" variability="continuous" initial="calculated" derivative="4" unit="rad/s2"/>
    <Float64 name="a_r" valueReference="67" description="Rack acceleration, derivative of v_r (eq. 2b)" causality="local" variability="continuous" initial="calculated" derivative="7" unit="m/s2"/>
    <Float64 name="alpha_ba" valueReference="68" description="Ball nut angular acceleration, derivative of omega_ba (eq. 2c)" causality="local" variability="continuous" initial="calculated" derivative="9" unit="rad/s2"/>
    <Float64 name="alpha_ro" valueReference="69" description="Rotor angular acceleration, derivative of omega_ro (eq. 2d)" causality="local" variability="continuous" initial="calculated" derivative="11" unit="rad/s2"/>
    <Float64 name="T_em_rate" valueReference="70" description="Rate of the motor torque, derivative of T_em (eq. 2e)" causality="local" variability="continuous" initial="calculated" derivative="12" unit="N.m/s"/>
    <Float64 name="P_in" valueReference="71" description="Input power of T_ha, T_em and F_r, derivative of W_in" causality="local" variability="continuous" initial="calculated" derivative="14" unit="W"/>
    <Float64 name="P_diss" valueReference="72" description="Power dissipated by friction, dampers and the end stop, derivative of W_diss" causality="local" variability="continuous" initial="calculated" derivative="15" unit="W"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies="3 4 6 7 8 9 10 11 12 14 15"/>
    <Output valueReference="4" dependencies="3 4 6 7 8 9 10 11 12 14 15"/>
    <Output valueReference="5" dependencies="3 4 6 7 8 9 10 11 12 14 15"/>
    <Output valueReference="6" dependencies="3 4 6 7 8 9 10 11 12 14 15"/>
    <Output valueReference="7" dependencies="3 4 6 7 8 9 10 11 12 14 15"/>
    <Output valueReference="8" dependencies="3 4 6 7 8 9 10 11 12 14 15"/>
    <Output valueReference="9" dependencies="3 4 6 7 8 9 10 11 12 14 15"/>
    <Output valueReference="10" dependencies="3 4 6 7 8 9 10 11 12 14 15"/>
    <Output valueReference="11" dependencies="3 4 6 7 8 9 10 11 12 14 15"/>
    <Output valueReference="12" dependencies="3 4 6 7 8 9 10 11 12 14 15"/>
    <Output valueReference="13" dependencies="3 4 6 7 8 9 10 11 12 14 15"/>
    <Output valueReference="14" dependencies="3 4 6 7 8 9 10 11 12 14 15"/>
    <Output valueReference="15" dependencies="3 4 6 7 8 9 10 11 12 14 15"/>
    <Output valueReference="16" dependencies="3 4 6 7 8 9 10 11 12 14 15"/>
    <Output valueReference="62" dependencies="3 4 6 7 8 9 10 11 12 14 15"/>
    <ContinuousStateDerivative valueReference="4"/>
    <ContinuousStateDerivative valueReference="7"/>
    <ContinuousStateDerivative valueReference="9"/>
    <ContinuousStateDerivative valueReference="11"/>
    <ContinuousStateDerivative valueReference="66"/>
    <ContinuousStateDerivative valueReference="67"/>
    <ContinuousStateDerivative valueReference="68"/>
    <ContinuousStateDerivative valueReference="69"/>
    <ContinuousStateDerivative valueReference="70"/>
    <ContinuousStateDerivative valueReference="71"/>
    <ContinuousStateDerivative valueReference="72"/>
    <InitialUnknown valueReference="3" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="4" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="5" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="6" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="7" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="8" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="9" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="10" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="11" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="12" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="13" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="14" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="15" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="16" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="62" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="66" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="67" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="68" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="69" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="70" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="71" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
    <InitialUnknown valueReference="72" dependencies="0 1 2 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 63 64 65"/>
  </ModelStructure>
</fmiModelDescription>
