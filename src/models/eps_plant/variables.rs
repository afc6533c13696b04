//! The EpsPlant's variables (contract: shared/spec/fmu-interface.md; defaults:
//! shared/spec/nominal-parameters.toml). The discriminant of `V` is the value reference.

use crate::model_variables;

model_variables! {
    // Inputs
    T_ha: Real Input Continuous = 0.0, "N.m", "Driver torque at the steering wheel";
    T_em_ref: Real Input Continuous = 0.0, "N.m", "Motor torque reference from the EPS ECU (eq. 2e), limited to +-T_em_max";
    F_r: Real Input Continuous = 0.0, "N", "Rack force from the tie rods (eq. 3); positive F_r pushes the rack toward negative x_r";
    // Outputs (no direct feedthrough: they follow from the state)
    phi_sw: Real Output Continuous = 0.0, "rad", "Steering wheel angle (body 1)";
    omega_sw: Real Output Continuous = 0.0, "rad/s", "Steering wheel speed (body 1)";
    T_sen: Real Output Continuous = 0.0, "N.m", "Torque sensor signal c_sen (phi_sw - i_pi x_r) (eq. 6); 1-mass model: torque the rigid column transmits";
    x_r: Real Output Continuous = 0.0, "m", "Rack position (body 2)";
    v_r: Real Output Continuous = 0.0, "m/s", "Rack speed (body 2)";
    phi_ba: Real Output Continuous = 0.0, "rad", "Ball nut angle (body 3)";
    omega_ba: Real Output Continuous = 0.0, "rad/s", "Ball nut speed (body 3)";
    phi_ro: Real Output Continuous = 0.0, "rad", "Motor rotor angle (body 4)";
    omega_ro: Real Output Continuous = 0.0, "rad/s", "Motor rotor speed (body 4)";
    T_em: Real Output Continuous = 0.0, "N.m", "Motor torque acting on the rotor after dead time and lag (eq. 2e)";
    E_stored: Real Output Continuous = 0.0, "J", "Kinetic energy of all bodies plus energy in the torsion bar, ball screw, belt and end stop";
    W_in: Real Output Continuous = 0.0, "J", "Work done on the plant since the start by T_ha, T_em and F_r";
    W_diss: Real Output Continuous = 0.0, "J", "Work dissipated since the start by friction, dampers and the end stop";
    solver_steps: Integer Output Discrete = 0.0, "", "Internal integrator steps accepted since the start";
    // Structure and initial state
    model_order: Integer Parameter Fixed = 4.0, "", "Number of bodies: 4 (eq. 2), 3 (rigid ball screw), 2 (and rigid belt), 1 (and rigid column) as in sec. 2.2", min = 1.0, max = 4.0;
    x_r_start: Real Parameter Fixed = 0.0, "m", "Initial rack position; all springs relaxed, all bodies at rest";
    rel_tol: Real Parameter Fixed = 1e-6, "1", "Relative tolerance of the integrator's error control (the default with the default solver: within 1e-3 of each output's range on every input of the property family tried, docs/plant.md)", min = 1e-12, max = 0.1;
    // Column, body 1
    J_sw: Real Parameter Fixed = 0.04, "kg.m2", "Steering wheel and upper column inertia J_1", min = 0.0;
    c_sen: Real Parameter Fixed = 143.0, "N.m/rad", "Torsion bar (torque sensor) stiffness", min = 0.0;
    b_sen: Real Parameter Fixed = 0.05, "N.m.s/rad", "Torsion bar damping", min = 0.0;
    i_pi: Real Parameter Fixed = 125.66, "rad/m", "Pinion ratio phi_sw'/v_r (eq. 1g)", min = 0.0;
    T_c_sw: Real Parameter Fixed = 0.15, "N.m", "Coulomb friction of the column (eq. 4)", min = 0.0;
    T_s_sw: Real Parameter Fixed = 0.25, "N.m", "Static (breakaway) friction of the column (eq. 4)", min = 0.0;
    omega_s_sw: Real Parameter Fixed = 0.05, "rad/s", "Stribeck velocity of the column (eq. 4)", min = 0.0;
    omega_96_sw: Real Parameter Fixed = 0.005, "rad/s", "Speed at 96 % of dry friction of the column (eq. 4)", min = 0.0;
    b_sw: Real Parameter Fixed = 0.02, "N.m.s/rad", "Viscous friction of the column (eq. 4)", min = 0.0;
    // Rack, body 2
    m_r: Real Parameter Fixed = 5.0, "kg", "Rack and tie rod mass", min = 0.0;
    J_wh: Real Parameter Fixed = 2.0, "kg.m2", "Road wheels and moving suspension about the kingpins (eq. 1e)", min = 0.0;
    i_li0: Real Parameter Fixed = 8.6, "rad/m", "Linkage ratio wheel angle per rack travel at centre (eq. 1e)", min = 0.0;
    i_li2: Real Parameter Fixed = 229.0, "rad/m3", "Linkage ratio growth: i_li(x_r) = i_li0 + i_li2 x_r^2";
    F_c_r: Real Parameter Fixed = 200.0, "N", "Coulomb friction of the rack (eq. 5)", min = 0.0;
    F_s_r: Real Parameter Fixed = 300.0, "N", "Static friction of the rack (eq. 5)", min = 0.0;
    v_s_r: Real Parameter Fixed = 5.0e-3, "m/s", "Stribeck velocity of the rack (eq. 5)", min = 0.0;
    v_96_r: Real Parameter Fixed = 5.0e-4, "m/s", "Speed at 96 % of dry friction of the rack (eq. 5)", min = 0.0;
    b_r: Real Parameter Fixed = 300.0, "N.s/m", "Viscous friction of the rack (eq. 5)", min = 0.0;
    x_r_max: Real Parameter Fixed = 0.075, "m", "Rack travel to the end stop on either side", min = 0.0;
    c_stop: Real Parameter Fixed = 2.0e6, "N/m", "End-stop stiffness beyond x_r_max", min = 0.0;
    b_stop: Real Parameter Fixed = 2.0e3, "N.s/m", "End-stop damping (acts only while in contact)", min = 0.0;
    // Ball screw, body 3
    J_ba: Real Parameter Fixed = 7.0e-4, "kg.m2", "Ball nut and driven pulley inertia J_3", min = 0.0;
    i_sc: Real Parameter Fixed = 897.6, "rad/m", "Ball-screw ratio phi_ba'/v_r (eq. 1f)", min = 0.0;
    c_sc: Real Parameter Fixed = 5.0e7, "N/m", "Ball-screw axial stiffness", min = 0.0;
    b_sc: Real Parameter Fixed = 8.7e3, "N.s/m", "Ball-screw damping", min = 0.0;
    T_c_ba: Real Parameter Fixed = 0.05, "N.m", "Coulomb friction of the ball nut (eq. 4)", min = 0.0;
    T_s_ba: Real Parameter Fixed = 0.07, "N.m", "Static friction of the ball nut (eq. 4)", min = 0.0;
    omega_s_ba: Real Parameter Fixed = 4.5, "rad/s", "Stribeck velocity of the ball nut (eq. 4)", min = 0.0;
    omega_96_ba: Real Parameter Fixed = 0.45, "rad/s", "Speed at 96 % of dry friction of the ball nut (eq. 4)", min = 0.0;
    b_ba: Real Parameter Fixed = 1.0e-4, "N.m.s/rad", "Viscous friction of the ball nut (eq. 4)", min = 0.0;
    // Motor, body 4
    J_ro: Real Parameter Fixed = 1.5e-4, "kg.m2", "Rotor and drive pulley inertia J_4", min = 0.0;
    i_be: Real Parameter Fixed = 2.75, "1", "Belt ratio phi_ro'/phi_ba' (eq. 1f)", min = 0.0;
    c_be: Real Parameter Fixed = 1.0e4, "N.m/rad", "Belt stiffness referred to the nut side", min = 0.0;
    b_be: Real Parameter Fixed = 0.3, "N.m.s/rad", "Belt damping referred to the nut side", min = 0.0;
    tau_em: Real Parameter Fixed = 1.0e-3, "s", "Motor torque time constant (eq. 2e)", min = 0.0;
    T_t: Real Parameter Fixed = 1.0e-3, "s", "Motor torque dead time (eq. 2e), exact for any value", min = 0.0;
    T_em_max: Real Parameter Fixed = 5.0, "N.m", "Motor torque limit applied to T_em_ref", min = 0.0;
    T_c_ro: Real Parameter Fixed = 0.02, "N.m", "Coulomb friction of the rotor (eq. 4)", min = 0.0;
    T_s_ro: Real Parameter Fixed = 0.03, "N.m", "Static friction of the rotor (eq. 4)", min = 0.0;
    omega_s_ro: Real Parameter Fixed = 12.0, "rad/s", "Stribeck velocity of the rotor (eq. 4)", min = 0.0;
    omega_96_ro: Real Parameter Fixed = 1.2, "rad/s", "Speed at 96 % of dry friction of the rotor (eq. 4)", min = 0.0;
    b_ro: Real Parameter Fixed = 5.0e-5, "N.m.s/rad", "Viscous friction of the rotor (eq. 4)", min = 0.0;
    // Outputs added after the first release (appended, so earlier value references stay)
    F_stop: Real Output Continuous = 0.0, "N", "End-stop force on the rack beyond |x_r| > x_r_max, signed like F_r (positive pushes the rack toward negative x_r); 0 off the stop";
    solver: Integer Parameter Fixed = 3.0, "", "Integration method: 1 ROS2 (order 2, the first release's), 2 RODAS3 (order 3, the default until 2026-12-17), 3 RODAS4 (order 4, the default); L-stable Rosenbrock methods with embedded error estimates", min = 1.0, max = 3.0;
    // The real-time mode (appended, so earlier value references stay)
    realtime: Boolean Parameter Fixed = 0.0, "", "Fixed-cost mode for real-time rigs: realtime_substeps steps of the solver's method per communication step, no error control, no rejected step, so every fmi2DoStep does the same work (Co-Simulation; rel_tol is not used)";
    realtime_substeps: Integer Parameter Fixed = 1.0, "", "Real-time mode: integrator steps per communication step", min = 1.0, max = 64.0;
    // The state derivatives that Model Exchange needs beside the state outputs (also computed in
    // Co-Simulation, at each communication point)
    alpha_sw: Real Local Continuous = 0.0, "rad/s2", "Steering wheel angular acceleration, derivative of omega_sw (eq. 2a)";
    a_r: Real Local Continuous = 0.0, "m/s2", "Rack acceleration, derivative of v_r (eq. 2b)";
    alpha_ba: Real Local Continuous = 0.0, "rad/s2", "Ball nut angular acceleration, derivative of omega_ba (eq. 2c)";
    alpha_ro: Real Local Continuous = 0.0, "rad/s2", "Rotor angular acceleration, derivative of omega_ro (eq. 2d)";
    T_em_rate: Real Local Continuous = 0.0, "N.m/s", "Rate of the motor torque, derivative of T_em (eq. 2e)";
    P_in: Real Local Continuous = 0.0, "W", "Input power of T_ha, T_em and F_r, derivative of W_in";
    P_diss: Real Local Continuous = 0.0, "W", "Power dissipated by friction, dampers and the end stop, derivative of W_diss";
}

/// Model Exchange: the continuous states and their derivatives, in state-vector order. In every
/// model order all four bodies are states; a rigid link keeps its bodies' states proportional
/// (their derivatives are, and an importer's integrator preserves linear invariants).
pub static STATES: &[(u32, u32)] = &[
    (V::phi_sw as u32, V::omega_sw as u32),
    (V::x_r as u32, V::v_r as u32),
    (V::phi_ba as u32, V::omega_ba as u32),
    (V::phi_ro as u32, V::omega_ro as u32),
    (V::omega_sw as u32, V::alpha_sw as u32),
    (V::v_r as u32, V::a_r as u32),
    (V::omega_ba as u32, V::alpha_ba as u32),
    (V::omega_ro as u32, V::alpha_ro as u32),
    (V::T_em as u32, V::T_em_rate as u32),
    (V::W_in as u32, V::P_in as u32),
    (V::W_diss as u32, V::P_diss as u32),
];
