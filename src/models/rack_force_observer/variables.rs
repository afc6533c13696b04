//! The RackForceObserver's variables (contract: shared/spec/fmu-interface.md). The
//! discriminant of `V` is the value reference.

use crate::model_variables;

model_variables! {
    // Inputs: the ECU's signals
    T_em: Real Input Continuous = 0.0, "N.m", "Motor torque known to the ECU (normally the plant's T_em_ref)";
    T_sen: Real Input Continuous = 0.0, "N.m", "Torque sensor signal";
    phi_ro: Real Input Continuous = 0.0, "rad", "Rotor angle sensor";
    omega_ro: Real Input Continuous = 0.0, "rad/s", "Rotor speed sensor";
    // Outputs
    F_r_est: Real Output Continuous = 0.0, "N", "Estimated rack force: the disturbance state of the observer (eq. 12)";
    phi_ro_est: Real Output Continuous = 0.0, "rad", "Estimated rotor angle";
    omega_ro_est: Real Output Continuous = 0.0, "rad/s", "Estimated rotor speed";
    T_f_est: Real Output Continuous = 0.0, "N.m", "Friction torque removed by the compensation, same sign as the speed (eq. 9a with T_1m,c = T_1m - T_f_est)";
    // Calculated parameters
    J_1m: Real CalculatedParameter Fixed = 0.0, "kg.m2", "Inertia of the 1-mass model referred to the rotor (eq. 8a)";
    i_APA: Real CalculatedParameter Fixed = 0.0, "rad/m", "Overall ratio rotor angle per rack travel i_be i_sc (eq. 1g)";
    L_phi_phi: Real CalculatedParameter Fixed = 0.0, "1", "Kalman gain (LQE): rotor angle row, angle measurement";
    L_omega_phi: Real CalculatedParameter Fixed = 0.0, "1/s", "Kalman gain (LQE): rotor speed row, angle measurement";
    L_F_phi: Real CalculatedParameter Fixed = 0.0, "N/rad", "Kalman gain (LQE): rack force row, angle measurement";
    L_phi_omega: Real CalculatedParameter Fixed = 0.0, "s", "Kalman gain (LQE): rotor angle row, speed measurement";
    L_omega_omega: Real CalculatedParameter Fixed = 0.0, "1", "Kalman gain (LQE): rotor speed row, speed measurement";
    L_F_omega: Real CalculatedParameter Fixed = 0.0, "N.s/rad", "Kalman gain (LQE): rack force row, speed measurement";
    pole_1: Real CalculatedParameter Fixed = 0.0, "Hz", "Observer error dynamics: slowest pole, |ln z| / (2 pi T_s)";
    pole_2: Real CalculatedParameter Fixed = 0.0, "Hz", "Observer error dynamics: middle pole, |ln z| / (2 pi T_s)";
    pole_3: Real CalculatedParameter Fixed = 0.0, "Hz", "Observer error dynamics: fastest pole, |ln z| / (2 pi T_s)";
    // Physical parameters, same names and defaults as EpsPlant
    m_r: Real Parameter Fixed = 5.0, "kg", "Rack and tie rod mass", min = 0.0;
    J_wh: Real Parameter Fixed = 2.0, "kg.m2", "Road wheels and moving suspension about the kingpins", min = 0.0;
    i_li0: Real Parameter Fixed = 8.6, "rad/m", "Linkage ratio wheel angle per rack travel at centre", min = 0.0;
    J_ba: Real Parameter Fixed = 7.0e-4, "kg.m2", "Ball nut and driven pulley inertia", min = 0.0;
    i_sc: Real Parameter Fixed = 897.6, "rad/m", "Ball-screw ratio phi_ba'/v_r", min = 0.0;
    J_ro: Real Parameter Fixed = 1.5e-4, "kg.m2", "Rotor and drive pulley inertia", min = 0.0;
    i_be: Real Parameter Fixed = 2.75, "1", "Belt ratio phi_ro'/phi_ba'", min = 0.0;
    i_pi: Real Parameter Fixed = 125.66, "rad/m", "Pinion ratio phi_sw'/v_r (eq. 7)", min = 0.0;
    // 1-mass friction and damping referred to the rotor (sec. 3.1-3.2)
    T_c_1m: Real Parameter Fixed = 0.119206, "N.m", "Coulomb friction of the 1-mass model: F_c_r / i_APA + T_c_ba / i_be + T_c_ro", min = 0.0;
    T_s_1m: Real Parameter Fixed = 0.176991, "N.m", "Static friction of the 1-mass model: F_s_r / i_APA + T_s_ba / i_be + T_s_ro", min = 0.0;
    omega_s_1m: Real Parameter Fixed = 12.34, "rad/s", "Stribeck speed of the 1-mass model at the rotor (plant: 12.34, 12.38, 12.0)", min = 0.0;
    omega_96_1m: Real Parameter Fixed = 1.234, "rad/s", "Speed at 96 % of dry friction at the rotor (plant: 1.234, 1.238, 1.2)", min = 0.0;
    b_1m: Real Parameter Fixed = 1.1246e-4, "N.m.s/rad", "Viscous damping of the 1-mass model: b_r / i_APA^2 + b_ba / i_be^2 + b_ro", min = 0.0;
    omega_dz: Real Parameter Fixed = 0.1, "rad/s", "Dead zone on the speed used by the friction compensation (sec. 3.2)", min = 0.0;
    // Motor torque path known to the ECU (eq. 2e): the observer delays and lags its T_em input
    tau_em: Real Parameter Fixed = 1.0e-3, "s", "Motor torque time constant (eq. 2e) applied to the T_em input; 0: none (the paper's choice)", min = 0.0;
    T_t: Real Parameter Fixed = 1.0e-3, "s", "Motor torque dead time (eq. 2e) applied to the T_em input, rounded to whole samples", min = 0.0;
    friction_compensation: Boolean Parameter Fixed = 1.0, "", "Friction compensation on (sec. 3.2); off: the LDO sees the raw T_1m";
    // Linear disturbance observer (sec. 3.3)
    T_s: Real Parameter Fixed = 1e-3, "s", "Sample period of the observer (ECU task)", min = 1e-6, max = 1.0;
    angle_only: Boolean Parameter Fixed = 0.0, "", "Measure the rotor angle only (no speed sensor in the LDO)";
    sigma_w_phi: Real Parameter Fixed = 1e-6, "rad", "LQE weight: process noise (standard deviation per sample) of the rotor angle", min = 0.0;
    sigma_w_omega: Real Parameter Fixed = 1e-3, "rad/s", "LQE weight: process noise (standard deviation per sample) of the rotor speed", min = 0.0;
    sigma_w_F: Real Parameter Fixed = 1.0, "N", "LQE weight: process noise (standard deviation per sample) of the rack force", min = 0.0;
    sigma_v_phi: Real Parameter Fixed = 5e-5, "rad", "LQE weight (model 1; model 2 has sigma_v_phi_2): measurement noise (standard deviation) of the angle sensor", min = 0.0;
    sigma_v_omega: Real Parameter Fixed = 0.05, "rad/s", "LQE weight (model 1; model 2 has sigma_v_omega_2): measurement noise (standard deviation) of the speed sensor", min = 0.0;
    // Added after the first release (appended, so earlier value references stay): the extended observer
    observer_model: Integer Parameter Fixed = 2.0, "", "Observer structure: 1 = the paper's (sec. 3: friction compensation, LDO on the 1-mass model); 2 = extended (2-mass model with ball-screw compliance, rate state on F_r, friction at the estimated speeds)", min = 1.0, max = 2.0;
    c_sc: Real Parameter Fixed = 5.0e7, "N/m", "Ball-screw axial stiffness (model 2)", min = 0.0;
    b_sc: Real Parameter Fixed = 8.7e3, "N.s/m", "Ball-screw damping (model 2)", min = 0.0;
    c_be: Real Parameter Fixed = 1.0e4, "N.m/rad", "Belt stiffness referred to the nut side (model 2)", min = 0.0;
    b_be: Real Parameter Fixed = 0.3, "N.m.s/rad", "Belt damping referred to the nut side (model 2)", min = 0.0;
    F_c_r: Real Parameter Fixed = 200.0, "N", "Coulomb friction of the rack (eq. 5; model 2)", min = 0.0;
    F_s_r: Real Parameter Fixed = 300.0, "N", "Static friction of the rack (eq. 5; model 2)", min = 0.0;
    v_s_r: Real Parameter Fixed = 5.0e-3, "m/s", "Stribeck velocity of the rack (eq. 5; model 2)", min = 0.0;
    v_96_r: Real Parameter Fixed = 5.0e-4, "m/s", "Speed at 96 % of dry friction of the rack (eq. 5; model 2)", min = 0.0;
    b_r: Real Parameter Fixed = 300.0, "N.s/m", "Viscous friction of the rack (eq. 5; model 2)", min = 0.0;
    T_c_ba: Real Parameter Fixed = 0.05, "N.m", "Coulomb friction of the ball nut (eq. 4; model 2)", min = 0.0;
    T_s_ba: Real Parameter Fixed = 0.07, "N.m", "Static friction of the ball nut (eq. 4; model 2)", min = 0.0;
    omega_s_ba: Real Parameter Fixed = 4.5, "rad/s", "Stribeck velocity of the ball nut (eq. 4; model 2)", min = 0.0;
    omega_96_ba: Real Parameter Fixed = 0.45, "rad/s", "Speed at 96 % of dry friction of the ball nut (eq. 4; model 2)", min = 0.0;
    b_ba: Real Parameter Fixed = 1.0e-4, "N.m.s/rad", "Viscous friction of the ball nut (eq. 4; model 2)", min = 0.0;
    T_c_ro: Real Parameter Fixed = 0.02, "N.m", "Coulomb friction of the rotor (eq. 4; model 2)", min = 0.0;
    T_s_ro: Real Parameter Fixed = 0.03, "N.m", "Static friction of the rotor (eq. 4; model 2)", min = 0.0;
    omega_s_ro: Real Parameter Fixed = 12.0, "rad/s", "Stribeck velocity of the rotor (eq. 4; model 2)", min = 0.0;
    omega_96_ro: Real Parameter Fixed = 1.2, "rad/s", "Speed at 96 % of dry friction of the rotor (eq. 4; model 2)", min = 0.0;
    b_ro: Real Parameter Fixed = 5.0e-5, "N.m.s/rad", "Viscous friction of the rotor (eq. 4; model 2)", min = 0.0;
    sigma_w_xm: Real Parameter Fixed = 3.9e-9, "m", "Model 2 LQE weight: process noise per sample of the rotor-side position (at the rack)", min = 0.0;
    sigma_w_vm: Real Parameter Fixed = 4.9e-6, "m/s", "Model 2 LQE weight: process noise per sample of the rotor-side speed (at the rack)", min = 0.0;
    sigma_w_xr: Real Parameter Fixed = 3.1e-10, "m", "Model 2 LQE weight: process noise per sample of the rack position", min = 0.0;
    sigma_w_vr: Real Parameter Fixed = 5.5e-5, "m/s", "Model 2 LQE weight: process noise per sample of the rack speed", min = 0.0;
    sigma_w_Fr: Real Parameter Fixed = 2.75, "N", "Model 2 LQE weight: process noise per sample of the rack force", min = 0.0;
    sigma_w_dFr: Real Parameter Fixed = 1000.0, "N/s", "Model 2 LQE weight: process noise per sample of the rack force's rate", min = 0.0;
    sigma_v_omega_2: Real Parameter Fixed = 0.177, "rad/s", "Model 2 LQE weight: measurement noise of the speed sensor", min = 0.0;
    adapt_friction: Boolean Parameter Fixed = 0.0, "", "Model 2: adapt the friction levels online from the estimate's jump across each rack reversal";
    adapt_gain: Real Parameter Fixed = 0.1, "1", "Model 2: fraction of each reversal's measured friction error applied to the friction scale", min = 0.0;
    adapt_window: Real Parameter Fixed = 0.02, "s", "Model 2: length of the windows before and after a reversal in which the rack force is fitted by a quadratic (at most 64 samples)", min = 0.0;
    v_r_est: Real Output Continuous = 0.0, "m/s", "Estimated rack speed (model 1: rotor speed / i_APA)";
    x_r_est: Real Output Continuous = 0.0, "m", "Estimated rack position (model 1: rotor angle / i_APA)";
    F_f_est: Real Output Continuous = 0.0, "N", "Model 2: rack friction force at the estimated rack speed (eq. 5, scaled); model 1: T_f_est i_APA";
    friction_scale: Real Output Continuous = 0.0, "1", "Friction level in use relative to the parameters: learned (learn_gear; carry it over as friction_scale_start), adapted (adapt_friction), else 1";
    L2_xm_phi: Real CalculatedParameter Fixed = 0.0, "m/rad", "Model 2 Kalman gain while sliding: rotor-side position row, angle measurement";
    L2_vm_phi: Real CalculatedParameter Fixed = 0.0, "m/(s.rad)", "Model 2 Kalman gain while sliding: rotor-side speed row, angle measurement";
    L2_xr_phi: Real CalculatedParameter Fixed = 0.0, "m/rad", "Model 2 Kalman gain while sliding: rack position row, angle measurement";
    L2_vr_phi: Real CalculatedParameter Fixed = 0.0, "m/(s.rad)", "Model 2 Kalman gain while sliding: rack speed row, angle measurement";
    L2_F_phi: Real CalculatedParameter Fixed = 0.0, "N/rad", "Model 2 Kalman gain while sliding: rack force row, angle measurement";
    L2_dF_phi: Real CalculatedParameter Fixed = 0.0, "N/(s.rad)", "Model 2 Kalman gain while sliding: rack force rate row, angle measurement";
    L2_xm_omega: Real CalculatedParameter Fixed = 0.0, "m.s/rad", "Model 2 Kalman gain while sliding: rotor-side position row, speed measurement";
    L2_vm_omega: Real CalculatedParameter Fixed = 0.0, "m/rad", "Model 2 Kalman gain while sliding: rotor-side speed row, speed measurement";
    L2_xr_omega: Real CalculatedParameter Fixed = 0.0, "m.s/rad", "Model 2 Kalman gain while sliding: rack position row, speed measurement";
    L2_vr_omega: Real CalculatedParameter Fixed = 0.0, "m/rad", "Model 2 Kalman gain while sliding: rack speed row, speed measurement";
    L2_F_omega: Real CalculatedParameter Fixed = 0.0, "N.s/rad", "Model 2 Kalman gain while sliding: rack force row, speed measurement";
    L2_dF_omega: Real CalculatedParameter Fixed = 0.0, "N/rad", "Model 2 Kalman gain while sliding: rack force rate row, speed measurement";
    pole2_1: Real CalculatedParameter Fixed = 0.0, "Hz", "Model 2 error dynamics while sliding: slowest pole, |ln z| / (2 pi T_s)";
    pole2_2: Real CalculatedParameter Fixed = 0.0, "Hz", "Model 2 error dynamics while sliding: second pole";
    pole2_3: Real CalculatedParameter Fixed = 0.0, "Hz", "Model 2 error dynamics while sliding: third pole";
    pole2_4: Real CalculatedParameter Fixed = 0.0, "Hz", "Model 2 error dynamics while sliding: fourth pole";
    pole2_5: Real CalculatedParameter Fixed = 0.0, "Hz", "Model 2 error dynamics while sliding: fifth pole";
    pole2_6: Real CalculatedParameter Fixed = 0.0, "Hz", "Model 2 error dynamics while sliding: fastest pole";
    sigma_v_phi_2: Real Parameter Fixed = 5.9e-5, "rad", "Model 2 LQE weight: measurement noise of the angle sensor", min = 0.0;
    beta_Fr: Real Parameter Fixed = 0.0, "1/s", "Model 2 disturbance model: decay rate of F_r (F_r' = -beta_Fr F_r + F_r', a first-order Gauss-Markov force when the rate's weight is small); 0: none", min = 0.0;
    beta_dFr: Real Parameter Fixed = 15.0, "1/s", "Model 2 disturbance model: decay rate of the rate state (F_r'' = -beta_dFr F_r' + w, a Gauss-Markov rate); 0: F_r'' = w", min = 0.0;
    sigma_v_stick: Real Parameter Fixed = 5.3e-4, "m/s", "Model 2 LQE weight: uncertainty of the rack speed at which the rack friction is linearised; the friction's slope times it (at most F_s_r) is rack-force noise per sample, large where the rack sticks; 0: none", min = 0.0;
    // Plausibility of the signals (monitor.rs): appended, so earlier value references stay
    estimate_valid: Boolean Output Discrete = 1.0, "", "False while a sensor fault is detected and until the observer has recovered from it; F_r_est is then held and decays to 0 (fault_decay)";
    fault_code: Integer Output Discrete = 0.0, "", "Which plausibility checks fired in the current fault (0: none): 1 non-finite input, 2 out of range, 4 rotor angle and speed disagree, 8 torque spike, 16 torque noise, 32 torque frozen, 64 innovation";
    nis: Real Output Continuous = 0.0, "1", "Normalised innovation squared of the last sample, nu' S^-1 nu with S = C P C' + R of the filter's design (about the number of measurements when model and weights fit the signals)";
    fault_detection: Boolean Parameter Fixed = 1.0, "", "Plausibility checks of the inputs and the innovations (estimate_valid, fault_code); off: every sample counts as valid";
    T_em_range: Real Parameter Fixed = 10.0, "N.m", "Largest plausible |T_em| (the ECU's motor torque command)", min = 0.0;
    T_sen_range: Real Parameter Fixed = 20.0, "N.m", "Range of the torque sensor: a larger |T_sen| is a fault", min = 0.0;
    omega_ro_range: Real Parameter Fixed = 700.0, "rad/s", "Range of the rotor speed sensor: a larger |omega_ro| is a fault", min = 0.0;
    consistency_bound: Real Parameter Fixed = 0.01, "rad", "Largest plausible difference between the rotor angle's change and the integral of the rotor speed over the last 20 input sets", min = 0.0;
    T_sen_rate_max: Real Parameter Fixed = 2000.0, "N.m/s", "Fastest plausible change of T_sen between two input sets (faster is a spike)", min = 0.0;
    T_sen_noise_max: Real Parameter Fixed = 0.1, "N.m", "Largest plausible noise of the torque sensor (standard deviation, estimated from the second difference over 20 input sets)", min = 0.0;
    frozen_time: Real Parameter Fixed = 0.02, "s", "T_sen exactly unchanged for this long while |omega_ro| > 2 rad/s is a frozen sensor; 0: no frozen check (for a coarsely quantised torque sensor)", min = 0.0;
    nis_max: Real Parameter Fixed = 1.0e6, "1", "Largest plausible normalised innovation squared of one sample (fault-free runs reach 5e4 with the paper's observer, 600 with the extended one)", min = 0.0;
    nis_mean_max: Real Parameter Fixed = 2.0e5, "1", "Largest plausible mean of the normalised innovation squared over 20 samples", min = 0.0;
    recovery_time: Real Parameter Fixed = 0.02, "s", "How long every input check must pass after a fault before the observer restarts (its estimate is valid again 0.02 s later)", min = 0.0;
    fault_decay: Real Parameter Fixed = 0.5, "s", "Time constant with which the held estimate decays to 0 while the estimate is not valid", min = 0.0;
    // Learning the gear (learn.rs, issue 23): appended, so earlier value references stay
    v_x: Real Input Continuous = 0.0, "m/s", "Vehicle speed from the vehicle bus (optional); below 1 m/s (0: not connected, the bench, parking) the observer is steering-only";
    a_y: Real Input Continuous = 0.0, "m/s2", "Lateral acceleration from the vehicle bus (optional, used when v_x >= 1 m/s)";
    omega_z: Real Input Continuous = 0.0, "rad/s", "Yaw rate from the vehicle bus (optional, used when v_x >= 1 m/s)";
    learn_gear: Boolean Parameter Fixed = 1.0, "", "Model 2: identify the friction level and a load model of the rack force online (recursive least squares where the rack slides) and use the load model where the rack sticks; off: the calibrated friction and no load model";
    learn_memory: Real Parameter Fixed = 1.0e5, "s", "Model 2 learning: memory of the friction level (temperature, wear): its random walk per learned sample is its prior variance times T_s / learn_memory; the load model keeps all it learned", min = 0.0;
    learn_settle: Real Parameter Fixed = 0.03, "s", "Model 2 learning: how long the rack must slide in one direction before a sample is learned from", min = 0.0;
    learn_residual: Real Parameter Fixed = 20.0, "N", "Model 2 learning: standard deviation of the identification's residual (the load model's misfit where the rack slides)", min = 0.0;
    learn_confidence_min: Real Parameter Fixed = 0.9, "1", "Model 2 learning: with vehicle signals, or on a bench (learn_inertia), the load model serves as a third measurement of F_r where the rack sticks once learn_confidence reaches this", min = 0.0, max = 1.0;
    sigma_v_load: Real Parameter Fixed = 300.0, "N", "Model 2 learning: measurement noise of the load model's force as a third measurement of F_r where the rack sticks with vehicle signals (on a bench, learn_inertia on: sigma_v_load_bench)", min = 0.0;
    friction_scale_start: Real Parameter Fixed = 1.0, "1", "Model 2 learning: friction scale to start from (the friction_scale output of an earlier run to carry it over)", min = 0.3, max = 3.0;
    load_k_x_start: Real Parameter Fixed = 0.0, "N/m", "Model 2 learning: load model's rack-position coefficient to start from (load_k_x of an earlier run)";
    load_k_x3_start: Real Parameter Fixed = 0.0, "N/m3", "Model 2 learning: load model's cubic rack-position coefficient to start from (load_k_x3 of an earlier run)";
    load_k_ay_start: Real Parameter Fixed = 0.0, "N.s2/m", "Model 2 learning: load model's lateral-acceleration coefficient to start from (load_k_ay of an earlier run)";
    load_k_yaw_start: Real Parameter Fixed = 0.0, "N.s2/rad", "Model 2 learning: load model's yaw-acceleration coefficient to start from (load_k_yaw of an earlier run)";
    load_b_start: Real Parameter Fixed = 0.0, "N.s/m", "Model 2 learning: load model's rack-speed coefficient to start from (load_b of an earlier run)";
    load_k_x: Real Output Continuous = 0.0, "N/m", "Model 2 learning: identified load model, rack-position coefficient";
    load_k_x3: Real Output Continuous = 0.0, "N/m3", "Model 2 learning: identified load model, cubic rack-position coefficient (the linkage's progression)";
    load_k_ay: Real Output Continuous = 0.0, "N.s2/m", "Model 2 learning: identified load model, lateral-acceleration coefficient (front axle side force times trail); without vehicle signals in a car (learn_inertia off) the coefficient of a_y's stand-in, the rack position lagged by 0.1 s times 1000 1/s^2 (1 m/s^2 per mm)";
    load_k_yaw: Real Output Continuous = 0.0, "N.s2/rad", "Model 2 learning: identified load model, yaw-acceleration coefficient";
    load_b: Real Output Continuous = 0.0, "N.s/m", "Model 2 learning: identified load model, rack-speed coefficient (the force in phase with the rack speed)";
    F_r_load: Real Output Continuous = 0.0, "N", "Model 2 learning: the load model's rack force at the present state and vehicle signals (until 500 samples are learned in the run, the start load model's, which learn_confidence checks)";
    learn_confidence: Real Output Continuous = 0.0, "1", "Model 2 learning: 1 - misfit / power of the load model and friction on the unfiltered samples learned from (smoothed over 10 s of them); before 500 samples are learned in the run, the start load model (the carried load_k_*_start) checked against the estimate on the sliding samples (from 200 of them), 0 unless it explains the load to 0.998; the learned friction is used from 0.6 on";
    learn_updates: Real Output Continuous = 0.0, "1", "Model 2 learning: samples learned from so far";
    learn_filter: Real Parameter Fixed = 0.1, "s", "Model 2 learning: time constant of the critically damped second-order low-pass applied alike to every signal of the identification (takes out the bus's noise and steps)", min = 0.0;
    load_k_r_start: Real Parameter Fixed = 0.0, "N.s/rad", "Model 2 learning: load model's yaw-rate coefficient to start from (load_k_r of an earlier run)";
    load_k_r: Real Output Continuous = 0.0, "N.s/rad", "Model 2 learning: identified load model, yaw-rate coefficient";
    learn_balance_time: Real Parameter Fixed = 5.0, "s", "Model 2 learning: a sample is learned from only if the rack slid in each direction at least 5 % of this recent time (one way only, friction and load cannot be told apart)", min = 0.0;
    learn_speed: Real Parameter Fixed = 0.0015, "m/s", "Model 2 learning: the rack speed beyond which it slides for the identification (slower, the friction is in its Stribeck range and the estimate's error is not the friction law's)", min = 0.0;
    load_share: Real Output Continuous = 0.0, "1", "Model 2 learning: how far the estimate rests on the load model (the vehicle path, or a bench's load) rather than the steering signals, the DC gain from the load model's force to F_r_est at the present friction slope (0: not used)";
    // Grip from the rack force (rfo-core grip.rs, issue 28): appended, so earlier value references stay
    grip_utilisation: Real Output Continuous = 0.0, "1", "Front axle's friction utilisation |F_yf| / (mu F_zf), 0..1: from the trail (the aligning moment in F_r_est over F_yf_est, brush tyre model) where |F_yf| > 0.1 F_zf, else |F_yf| / (mu_est F_zf); 0 below v_x 5 m/s";
    mu_est: Real Output Continuous = 0.0, "1", "Road friction coefficient estimate: |F_yf| / (grip_utilisation F_zf) while observable (grip_confidence > 0), else held (starts at mu_start); never below the friction in use";
    grip_confidence: Real Output Continuous = 0.0, "1", "How far mu is observable now, 0..1: 0 straight ahead, slowly or below 40 % utilisation, 1 from 60 % on with |F_yf| > 0.2 F_zf";
    F_yf_est: Real Output Continuous = 0.0, "N", "Front axle's lateral force from a_y and the yaw acceleration (m l_r a_y + I_z_veh omega_z') / (l_f + l_r), filtered (grip_filter)";
    trail_est: Real Output Continuous = 0.0, "m", "Total trail: the aligning moment F_r_est / i_li - k_w delta (delayed by grip_delay, filtered) over F_yf_est; n_c + n_p0 while not read";
    trail_scale: Real Output Continuous = 0.0, "1", "Trail level learned at low utilisation relative to n_c + n_p0 (tyre, caster and the estimate's gain; carry it over as trail_scale_start)";
    grip_estimation: Boolean Parameter Fixed = 1.0, "", "Estimate the front axle's grip utilisation and the road's mu from F_r_est and the vehicle bus (v_x, a_y, omega_z)";
    m_veh: Real Parameter Fixed = 1550.0, "kg", "Vehicle mass (nominal)", min = 0.0;
    I_z_veh: Real Parameter Fixed = 2500.0, "kg.m2", "Vehicle yaw inertia (nominal)", min = 0.0;
    l_f: Real Parameter Fixed = 1.40, "m", "Centre of gravity to front axle", min = 0.0;
    l_r: Real Parameter Fixed = 1.41, "m", "Centre of gravity to rear axle", min = 0.0;
    n_c: Real Parameter Fixed = 0.025, "m", "Caster (mechanical) trail", min = 0.0;
    n_p0: Real Parameter Fixed = 0.030, "m", "Tyre's pneumatic trail at zero slip", min = 0.0;
    k_w: Real Parameter Fixed = 120.0, "N.m/rad", "Kingpin moment per wheel angle (jacking), subtracted from the aligning moment", min = 0.0;
    i_li2: Real Parameter Fixed = 229.0, "rad/m3", "Linkage progression: i_li(x_r) = i_li0 + i_li2 x_r^2 (as the plant)", min = 0.0;
    grip_filter: Real Parameter Fixed = 0.03, "s", "Time constant of the critically damped second-order low-pass on a_y, omega_z (its rate is the yaw acceleration) and the aligning moment", min = 0.0;
    grip_delay: Real Parameter Fixed = 0.025, "s", "Delay of the aligning moment to meet the bus signals (their latency and half their period), rounded to samples, at most 63", min = 0.0;
    trail_memory: Real Parameter Fixed = 20.0, "s", "Time constant of the trail scale's learning (while learning); 0: not learned", min = 0.0;
    mu_start: Real Parameter Fixed = 1.0, "1", "mu_est to start from (mu_est of an earlier run to carry it over)", min = 0.1, max = 1.5;
    trail_scale_start: Real Parameter Fixed = 1.0, "1", "Trail scale to start from (trail_scale of an earlier run)", min = 0.5, max = 2.0;
    // The rotor side's inertia learned (issue 23): appended, so earlier value references stay
    inertia_scale: Real Output Continuous = 1.0, "1", "Model 2 learning: the rotor side's inertia (rotor, belt, ball nut) in use relative to J_ro and J_ba, learned from the acceleration where the rack slides both ways with learn_inertia (0.7-1.5; else and until known to 2 % inertia_scale_start)";
    inertia_scale_start: Real Parameter Fixed = 1.0, "1", "Model 2 learning: inertia scale to start from (the inertia_scale output of an earlier run to carry it over)", min = 0.7, max = 1.5;
    learn_inertia: Boolean Parameter Fixed = 0.0, "", "Model 2 learning: on a test bench: use the learned inertia scale, and the load model (a static load of x and v) as a measurement of F_r where the rack sticks (in a car the tyres' relaxation is in the rack's acceleration too and biases it; there inertia_scale_start from the bench is used)";
    // The gear's own mode notched out of the estimate (issue 23): appended, so earlier value references stay
    mode_filter: Boolean Parameter Fixed = 1.0, "", "Model 2: notch F_r_est at the gear's own mode (the rotor side against the rack side on the ball screw and belt), which rings where the rack slides slowly on its falling friction; the notch follows the ring's frequency (mode_frequency), a lead keeps the phase below it";
    mode_frequency: Real Output Continuous = 0.0, "Hz", "Model 2: the frequency F_r_est is notched at: the gear's mode, from the 2-mass model (sqrt(c_s (1/M_m + 1/m_2)) / 2 pi) and then the ring's own (0.5-1.5 times the model's); 0 with mode_filter off or the paper's observer";
    mode_frequency_start: Real Parameter Fixed = 0.0, "Hz", "Model 2: the notch's frequency to start from (the mode_frequency output of an earlier run to carry it over); 0, or one outside 0.5-1.5 times the model's mode, starts from the model's", min = 0.0;
    learn_stiffness: Boolean Parameter Fixed = 1.0, "", "Model 2 learning: report the ball screw's and belt's stiffness that the gear's own mode says (stiffness_scale, from mode_frequency and the inertia in use) where it is more than 20 % off the model's (fully from 30 %: the ring is a limit cycle's, a few % off the linear mode, and the masses are the model's); needs mode_filter; a later run's design starts from it (stiffness_scale_start)";
    stiffness_scale: Real Output Continuous = 1.0, "1", "Model 2 learning: the ball screw's and belt's stiffness relative to c_sc and c_be in series that the gear's own mode says (stiffness_scale_start times what the tracked mode says of the design's; not used in the run: carry it over)";
    stiffness_scale_start: Real Parameter Fixed = 1.0, "1", "Model 2: the ball screw's and belt's stiffness the design is for, relative to c_sc and c_be (the stiffness_scale output of an earlier run, an end-of-line test's, to carry it over)", min = 0.25, max = 2.25;
    // How well the learning knows the friction scale, carried over with it (issue 23): appended
    friction_scale_sd: Real Output Continuous = 0.0, "1", "Model 2 learning: standard deviation of the learned friction scale (the fit's, whether or not its scale is in use yet; 0 with learning off); carry it over with friction_scale as friction_scale_sd_start";
    friction_scale_sd_start: Real Parameter Fixed = 0.0, "1", "Model 2 learning: how well the friction scale to start from is known (the friction_scale_sd output of the earlier run that gave friction_scale_start); the run then moves it only as far as its own evidence outweighs that; 0 starts from the prior (knowing nothing, standard deviation 0.5)", min = 0.0;
    // The tyres' rolling resistance to steering in the aligning moment (issue 28): appended
    turn_damping: Real Parameter Fixed = 1800.0, "N.m2/rad", "Tyres' torsional damping while rolling: the rack force's part turn_damping delta' / v_x (delta' the wheels' steering rate from the estimated rack speed), subtracted from the aligning moment above v_x 5 m/s (a rolling tyre resists steering like a damper whose rate falls with speed: the torsion k_p's relaxation over sigma_p gives k_p sigma_p); 0: not subtracted", min = 0.0;
    // The tyre's trail at its force's peak (issue 28): appended
    trail_peak: Real Output Continuous = 0.0, "1", "The tyre's pneumatic trail at its lateral force's peak relative to n_p0 (the brush tyre's 0; a real tyre's trail passes 0 before or after its peak): the trail ratio is read as trail_peak + (1 - trail_peak) times the brush tyre's; learned in a corner whose force falls 3 % from its peak while the driver steers further in, as the value whose readings of mu before the peak meet the peak's (-0.2..0.2); carry it over as trail_peak_start";
    learn_trail_peak: Boolean Parameter Fixed = 1.0, "", "Learn trail_peak at the axle force's peaks (else it stays trail_peak_start)";
    trail_peak_start: Real Parameter Fixed = 0.0, "1", "trail_peak to start from (the trail_peak output of an earlier run, on any road, to carry it over); 0: the brush tyre's", min = -0.2, max = 0.2;
    // The load model as a measurement on a test bench (issue 23): appended
    sigma_v_load_bench: Real Parameter Fixed = 100.0, "N", "Model 2 learning on a test bench (learn_inertia on): measurement noise of the load model's force as a third measurement of F_r where the rack sticks (the bench's load is static, a spring and damper of x and v that the load model fits; in a car sigma_v_load)", min = 0.0;
    // The estimate smoothed where the rack stick-slips in a car (issue 23): appended
    stick_smoothing: Boolean Parameter Fixed = 1.0, "", "Model 2: in a car (v_x at least 5 m/s), where the rack is slow (the 10 ms mean of |v_r_est| below 4 mm/s, fully; none from 8 mm/s) and the estimate rattles (its part above 20 Hz, second-order high-pass, above 6 N RMS over 20 ms, fully from 12 N), F_r_est is low-passed at 10 Hz: a stick-slipping rack's friction switches faster than the friction the filter removes, a rolling car's rack force has next to nothing above 20 Hz; off, or outside those conditions, F_r_est is the notched estimate bit for bit (the grip estimate reads that one always)";
}
