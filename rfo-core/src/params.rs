//! The observers' parameters: one `f64` each, with the FMU's names and nominal values. An ECU
//! fills a [`Params`] (a C struct of doubles, `rfo.h`); the FMU copies its parameter values into
//! one. The names are the RackForceObserver's variable names, and a test of the FMU holds every
//! nominal value to its variable's start value.

/// Declares a parameter enum (one variant per parameter: [`P`], [`G`]), its struct ([`Params`],
/// [`GripParams`]) and the struct's `NOMINAL` from one list.
macro_rules! params {
    ($enum:ident, $struct:ident; $( $(#[$doc:meta])* $name:ident = $nominal:expr, $unit:expr; )*) => {
        /// A parameter's name (its `Debug` is the variable's name).
        #[allow(non_camel_case_types)]
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum $enum {
            $($name,)*
        }

        /// Every parameter, in declaration order (the C struct's field order).
        #[allow(non_snake_case)]
        #[repr(C)]
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct $struct {
            $($(#[$doc])* pub $name: f64,)*
        }

        impl $enum {
            pub const ALL: &'static [$enum] = &[$($enum::$name,)*];

            pub fn name(self) -> &'static str {
                match self {
                    $($enum::$name => stringify!($name),)*
                }
            }

            /// The unit, as in the modelDescription.
            pub fn unit(self) -> &'static str {
                match self {
                    $($enum::$name => $unit,)*
                }
            }
        }

        impl $struct {
            /// The nominal values (the FMU's start values).
            pub const NOMINAL: $struct = $struct { $($name: $nominal,)* };

            pub fn get(&self, p: $enum) -> f64 {
                match p {
                    $($enum::$name => self.$name,)*
                }
            }

            pub fn set(&mut self, p: $enum, value: f64) {
                match p {
                    $($enum::$name => self.$name = value,)*
                }
            }
        }
    };
}

params! {
    P, Params;
    // Physical parameters, same names and defaults as EpsPlant
    m_r = 5.0, "kg";
    J_wh = 2.0, "kg.m2";
    i_li0 = 8.6, "rad/m";
    J_ba = 7.0e-4, "kg.m2";
    i_sc = 897.6, "rad/m";
    J_ro = 1.5e-4, "kg.m2";
    i_be = 2.75, "1";
    i_pi = 125.66, "rad/m";
    // 1-mass friction and damping referred to the rotor (sec. 3.1-3.2)
    T_c_1m = 0.119206, "N.m";
    T_s_1m = 0.176991, "N.m";
    omega_s_1m = 12.34, "rad/s";
    omega_96_1m = 1.234, "rad/s";
    b_1m = 1.1246e-4, "N.m.s/rad";
    omega_dz = 0.1, "rad/s";
    // Motor torque path known to the ECU (eq. 2e): the observer delays and lags its T_em input
    tau_em = 1.0e-3, "s";
    T_t = 1.0e-3, "s";
    friction_compensation = 1.0, "";
    // Linear disturbance observer (sec. 3.3)
    T_s = 1e-3, "s";
    angle_only = 0.0, "";
    sigma_w_phi = 1e-6, "rad";
    sigma_w_omega = 1e-3, "rad/s";
    sigma_w_F = 1.0, "N";
    sigma_v_phi = 5e-5, "rad";
    sigma_v_omega = 0.05, "rad/s";
    // Added after the first release (appended, so earlier value references stay): the extended observer
    observer_model = 2.0, "";
    c_sc = 5.0e7, "N/m";
    b_sc = 8.7e3, "N.s/m";
    c_be = 1.0e4, "N.m/rad";
    b_be = 0.3, "N.m.s/rad";
    F_c_r = 200.0, "N";
    F_s_r = 300.0, "N";
    v_s_r = 5.0e-3, "m/s";
    v_96_r = 5.0e-4, "m/s";
    b_r = 300.0, "N.s/m";
    T_c_ba = 0.05, "N.m";
    T_s_ba = 0.07, "N.m";
    omega_s_ba = 4.5, "rad/s";
    omega_96_ba = 0.45, "rad/s";
    b_ba = 1.0e-4, "N.m.s/rad";
    T_c_ro = 0.02, "N.m";
    T_s_ro = 0.03, "N.m";
    omega_s_ro = 12.0, "rad/s";
    omega_96_ro = 1.2, "rad/s";
    b_ro = 5.0e-5, "N.m.s/rad";
    sigma_w_xm = 3.9e-9, "m";
    sigma_w_vm = 4.9e-6, "m/s";
    sigma_w_xr = 3.1e-10, "m";
    sigma_w_vr = 5.5e-5, "m/s";
    sigma_w_Fr = 2.75, "N";
    sigma_w_dFr = 1000.0, "N/s";
    sigma_v_omega_2 = 0.177, "rad/s";
    adapt_friction = 0.0, "";
    adapt_gain = 0.1, "1";
    adapt_window = 0.02, "s";
    sigma_v_phi_2 = 5.9e-5, "rad";
    beta_Fr = 0.0, "1/s";
    beta_dFr = 15.0, "1/s";
    sigma_v_stick = 5.3e-4, "m/s";
    // Plausibility of the signals (monitor.rs): appended, so earlier value references stay
    fault_detection = 1.0, "";
    T_em_range = 10.0, "N.m";
    T_sen_range = 20.0, "N.m";
    omega_ro_range = 700.0, "rad/s";
    consistency_bound = 0.01, "rad";
    T_sen_rate_max = 2000.0, "N.m/s";
    T_sen_noise_max = 0.1, "N.m";
    frozen_time = 0.02, "s";
    nis_max = 1.0e6, "1";
    nis_mean_max = 2.0e5, "1";
    recovery_time = 0.02, "s";
    fault_decay = 0.5, "s";
    // Learning the gear (learn.rs, issue 23): appended, so earlier value references stay
    learn_gear = 1.0, "";
    learn_memory = 1.0e5, "s";
    learn_settle = 0.03, "s";
    learn_residual = 20.0, "N";
    learn_confidence_min = 0.9, "1";
    sigma_v_load = 300.0, "N";
    friction_scale_start = 1.0, "1";
    load_k_x_start = 0.0, "N/m";
    load_k_x3_start = 0.0, "N/m3";
    load_k_ay_start = 0.0, "N.s2/m";
    load_k_yaw_start = 0.0, "N.s2/rad";
    load_b_start = 0.0, "N.s/m";
    learn_filter = 0.1, "s";
    load_k_r_start = 0.0, "N.s/rad";
    learn_balance_time = 5.0, "s";
    learn_speed = 0.0015, "m/s";
    inertia_scale_start = 1.0, "1";
    learn_inertia = 0.0, "";
    // The gear's own mode notched out of the estimate (mode.rs, issue 23)
    mode_filter = 1.0, "";
    mode_frequency_start = 0.0, "Hz";
    learn_stiffness = 1.0, "";
    stiffness_scale_start = 1.0, "1";
    // How well an earlier run knew the friction scale it hands over (learn.rs, issue 23)
    friction_scale_sd_start = 0.0, "1";
    // The load model's noise on a test bench (learn_inertia), where it is the bench's load (issue 23)
    sigma_v_load_bench = 100.0, "N";
    // The estimate smoothed where the rack stick-slips in a car (smooth.rs, issue 23)
    stick_smoothing = 1.0, "";
}

params! {
    G, GripParams;
    // Grip from the rack force (grip.rs, issue 28)
    grip_estimation = 1.0, "";
    m_veh = 1550.0, "kg";
    I_z_veh = 2500.0, "kg.m2";
    l_f = 1.40, "m";
    l_r = 1.41, "m";
    n_c = 0.025, "m";
    n_p0 = 0.030, "m";
    k_w = 120.0, "N.m/rad";
    i_li2 = 229.0, "rad/m3";
    grip_filter = 0.03, "s";
    grip_delay = 0.025, "s";
    trail_memory = 20.0, "s";
    mu_start = 1.0, "1";
    trail_scale_start = 1.0, "1";
    // The tyres' torsional damping while rolling (grip.rs, issue 28)
    turn_damping = 1800.0, "N.m2/rad";
    // The tyre's trail ratio at its force's peak: learned, and where it starts (grip.rs)
    learn_trail_peak = 1.0, "";
    trail_peak_start = 0.0, "1";
}

impl Params {
    /// The parameters from the bytes of an `rfo_params` (little-endian doubles in declaration
    /// order), or None when there are not exactly that many.
    pub fn from_le_bytes(bytes: &[u8]) -> Option<Params> {
        if bytes.len() != 8 * P::ALL.len() {
            return None;
        }
        let mut params = Params::NOMINAL;
        for (&p, chunk) in P::ALL.iter().zip(bytes.chunks_exact(8)) {
            let mut word = [0u8; 8];
            word.copy_from_slice(chunk);
            params.set(p, f64::from_le_bytes(word));
        }
        Some(params)
    }

    /// FNV-1a (64 bit) over every parameter's bits in declaration order: what a table computed
    /// on the host for these parameters carries, so that an ECU refuses the tables of another set.
    pub fn fingerprint(&self) -> u64 {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for &p in P::ALL {
            for b in self.get(p).to_bits().to_le_bytes() {
                h ^= b as u64;
                h = h.wrapping_mul(0x0000_0100_0000_01b3);
            }
        }
        h
    }
}

impl Default for Params {
    fn default() -> Params {
        Params::NOMINAL
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_parameter_reads_and_writes_its_own_field() {
        let mut p = Params::NOMINAL;
        for (i, &q) in P::ALL.iter().enumerate() {
            p.set(q, i as f64 + 0.5);
        }
        for (i, &q) in P::ALL.iter().enumerate() {
            assert_eq!(p.get(q), i as f64 + 0.5, "{q:?}");
            assert_eq!(q.name(), format!("{q:?}"));
        }
        assert_eq!(core::mem::size_of::<Params>(), 8 * P::ALL.len());
    }

    #[test]
    fn the_bytes_of_an_rfo_params_read_back() {
        let mut p = Params::NOMINAL;
        p.F_c_r = 241.5;
        let bytes: std::vec::Vec<u8> = P::ALL.iter().flat_map(|&q| p.get(q).to_le_bytes()).collect();
        assert_eq!(Params::from_le_bytes(&bytes), Some(p));
        assert_eq!(Params::from_le_bytes(&bytes[1..]), None);
    }

    #[test]
    fn the_fingerprint_sees_every_parameter_and_every_bit() {
        let base = Params::NOMINAL.fingerprint();
        for &q in P::ALL {
            let mut p = Params::NOMINAL;
            p.set(q, f64::from_bits(p.get(q).to_bits() ^ 1));
            assert_ne!(p.fingerprint(), base, "{q:?}");
        }
    }
}
