//! Plausibility of the observer's signals: the checks an ECU runs before it trusts its estimate.
//!
//! On the inputs alone ([`Monitor::inputs`], once per new set of inputs: each communication step
//! that holds a sample; with the step equal to T_s, every sample):
//! * non-finite: any input NaN or infinite;
//! * out of range: |T_em| > `T_em_range`, |T_sen| > `T_sen_range`, |omega_ro| > `omega_ro_range`;
//! * inconsistent: the rotor angle's change against the speed sensor's integral (trapezoid)
//!   over the last [`WINDOW`] input sets differs by more than `consistency_bound` plus half a
//!   sample of the speed's change over the window (a stuck or jumping angle, a stuck speed
//!   sensor, a lost frame). The slack covers both ways an ECU gets its speed: a sensor of the
//!   speed at the sample instant, where the trapezoid is exact to O(T_s^3), and the angle's
//!   backward difference, where the trapezoid's sum over the window is exactly half a sample
//!   of that change;
//! * spike: |T_sen(k) - T_sen(k-1)| > `T_sen_rate_max` dt, faster than a torsion bar twists;
//! * noisy: the torque sensor's noise, estimated from the median of the absolute second difference
//!   over the window (0.6745 sqrt(6) times the noise for white noise; the median is deaf to the
//!   few steps a friction jump or a pulse puts into the signal), above `T_sen_noise_max`;
//! * frozen: T_sen repeats its value exactly for `frozen_time` while the speed sensor says the
//!   rotor moves (|omega_ro| > [`MOVING`]), or omega_ro repeats its value exactly for
//!   `frozen_time` while the angle's steps change (a speed that is the angle's difference repeats
//!   only with them): a held value, a dropout;
//!
//! and on the filter's innovations ([`Monitor::innovation`]): the normalised innovation squared
//! nu' S^-1 nu (S = C P C' + R of the Kalman filter's design) above `nis_max` in one sample, or
//! its mean over the window above `nis_mean_max`.
//!
//! What a fault does ([`Phase`]): the estimate is held at its last valid value and decays to 0
//! with the time constant `fault_decay`, the filter neither updates nor learns. Once every input
//! check passes for `recovery_time`, the filter restarts from the measured angle and speed with
//! the held force and settles for [`SETTLE_TIME`] (innovations not judged, the estimate still
//! held); then the estimate is valid again.
//!
//! No allocation, no `std`: plain Real arithmetic on fixed arrays.

use super::Real;

use super::math;

/// Samples in the consistency, noise and innovation windows.
pub const WINDOW: usize = 20;
/// rad/s: the speed above which the rotor counts as moving (a frozen torque signal is implausible).
pub const MOVING: Real = 2.0;
/// s: how long the restarted filter settles before its estimate is valid (its slowest sliding
/// pole is near 10 Hz).
pub const SETTLE_TIME: Real = 0.02;

/// The checks' bits in `fault_code`.
pub const NON_FINITE: u32 = 1;
pub const OUT_OF_RANGE: u32 = 2;
pub const INCONSISTENT: u32 = 4;
pub const SPIKE: u32 = 8;
pub const NOISY: u32 = 16;
pub const FROZEN: u32 = 32;
pub const INNOVATION: u32 = 64;

/// The check of each bit, in words (log messages, documentation).
pub const CHECKS: [(u32, &str); 7] = [
    (NON_FINITE, "an input is not a finite number"),
    (OUT_OF_RANGE, "an input is outside its sensor's range"),
    (INCONSISTENT, "the rotor angle and the rotor speed disagree"),
    (SPIKE, "the torque sensor jumps faster than a torsion bar twists"),
    (NOISY, "the torque sensor is noisier than plausible"),
    (FROZEN, "a sensor is frozen while the others move"),
    (INNOVATION, "the measurements disagree with the observer's prediction"),
];

/// The monitor's parameters (the FMU's names in the docs of each field).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Limits {
    /// `fault_detection`: false turns every check off (the estimate is always valid).
    pub on: bool,
    /// `T_em_range`, `T_sen_range` (N m), `omega_ro_range` (rad/s).
    pub t_em_range: Real,
    pub t_sen_range: Real,
    pub omega_range: Real,
    /// `consistency_bound` (rad over the window).
    pub consistency: Real,
    /// `T_sen_rate_max` (N m/s).
    pub t_sen_rate: Real,
    /// `T_sen_noise_max` (N m).
    pub t_sen_noise: Real,
    /// `frozen_time` (s); 0: no frozen check.
    pub frozen: Real,
    /// `nis_max`, `nis_mean_max`.
    pub nis_max: Real,
    pub nis_mean_max: Real,
    /// `recovery_time` and [`SETTLE_TIME`] in samples.
    pub recovery: u32,
    pub settle: u32,
    /// exp(-T_s / `fault_decay`): the held estimate's factor per sample.
    pub decay: Real,
}

/// Where the monitor stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Phase {
    /// The estimate is valid.
    #[default]
    Valid,
    /// A fault: `agree` samples in a row have passed every input check.
    Faulted { agree: u32 },
    /// The filter restarted and settles for `count` samples so far.
    Settling { count: u32 },
}

/// What changed in a sample, for the log (once per episode).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Event {
    /// A fault began: the checks that fired.
    Fault { code: u32 },
    /// The estimate is valid again after a fault of `samples` samples with every bit of `code`.
    Recovered { code: u32, samples: u64 },
}

/// Keeps `sorted` the sorted copy of a ring whose slot holding `old` now holds `new`: one
/// removal and one insertion (total order, so a NaN has its place too).
fn replace_sorted(sorted: &mut [Real; WINDOW], old: Real, new: Real) {
    // `old` is in the ring, hence in `sorted` (found by bisection: in the total order equal
    // values are equal bits); were it not, the largest value goes instead.
    let first = sorted.partition_point(|x| x.total_cmp(&old).is_lt());
    let mut j = if first < WINDOW && sorted[first].to_bits() == old.to_bits() { first } else { WINDOW - 1 };
    // The hole at old's place moves to new's: after the values not above new, before the rest.
    while j + 1 < WINDOW && sorted[j + 1].total_cmp(&new).is_le() {
        sorted[j] = sorted[j + 1];
        j += 1;
    }
    while j > 0 && sorted[j - 1].total_cmp(&new).is_gt() {
        sorted[j] = sorted[j - 1];
        j -= 1;
    }
    sorted[j] = new;
}

/// The monitor's state between samples.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MonitorState {
    /// The previous input set (T_em, T_sen, phi_ro, omega_ro), whether there is one, and the
    /// sample it came with.
    pub last: [Real; 4],
    pub have_last: bool,
    pub last_sample: u64,
    /// T_sen two samples back (the second difference), and whether there is one.
    pub t_sen_before: Real,
    pub have_before: bool,
    /// Rings over the window: the consistency discrepancy (rad) and the absolute second difference
    /// of T_sen (N m), their next slot and how many slots are filled since the last reset
    /// (slots not filled are 0); the NIS, likewise.
    pub discrepancy: [Real; WINDOW],
    pub roughness: [Real; WINDOW],
    /// `roughness` sorted (total order): kept up to date by one removal and one insertion per
    /// sample, so the median needs no sort. Not serialised; [`MonitorState::load`] rebuilds it.
    pub roughness_sorted: [Real; WINDOW],
    /// The speed of each input set in the window (rad/s).
    pub speeds: [Real; WINDOW],
    pub head: usize,
    pub filled: usize,
    pub nis: [Real; WINDOW],
    pub nis_head: usize,
    pub nis_filled: usize,
    /// How long T_sen has been exactly repeated while the rotor moves (s).
    pub repeats: Real,
    /// How long omega_ro has been exactly repeated, whether the angle's steps changed meanwhile,
    /// and the last angle step (rad).
    pub speed_repeats: Real,
    pub angle_varied: bool,
    pub last_angle_step: Real,
    pub phase: Phase,
    /// The bits of this sample's checks, and of the whole episode.
    pub code: u32,
    pub episode: u32,
    /// Samples since the episode began.
    pub fault_samples: u64,
    /// The estimate held while the monitor is not valid (N).
    pub held: Real,
    /// The last finite motor torque command (what the torque path gets while T_em is not).
    pub last_t_em: Real,
}

impl Default for MonitorState {
    fn default() -> Self {
        MonitorState {
            last: [0.0; 4],
            have_last: false,
            last_sample: 0,
            t_sen_before: 0.0,
            have_before: false,
            discrepancy: [0.0; WINDOW],
            roughness: [0.0; WINDOW],
            roughness_sorted: [0.0; WINDOW],
            speeds: [0.0; WINDOW],
            head: 0,
            filled: 0,
            nis: [0.0; WINDOW],
            nis_head: 0,
            nis_filled: 0,
            repeats: 0.0,
            speed_repeats: 0.0,
            angle_varied: false,
            last_angle_step: 0.0,
            phase: Phase::Valid,
            code: 0,
            episode: 0,
            fault_samples: 0,
            held: 0.0,
            last_t_em: 0.0,
        }
    }
}

impl MonitorState {
    /// Words in the serialised state.
    pub const WORDS: usize = 4 + 4 + 4 * WINDOW + 4 + 8 + 3;

    pub fn save(&self, out: &mut impl Extend<Real>) {
        let (phase, count) = match self.phase {
            Phase::Valid => (0.0, 0.0),
            Phase::Faulted { agree } => (1.0, agree as Real),
            Phase::Settling { count } => (2.0, count as Real),
        };
        out.extend(self.last);
        out.extend([
            self.have_last as u8 as Real,
            self.last_sample as Real,
            self.t_sen_before,
            self.have_before as u8 as Real,
        ]);
        out.extend(self.discrepancy);
        out.extend(self.roughness);
        out.extend(self.speeds);
        out.extend(self.nis);
        out.extend([self.head, self.filled, self.nis_head, self.nis_filled].map(|n| n as Real));
        out.extend([self.repeats, self.speed_repeats, self.angle_varied as u8 as Real, self.last_angle_step]);
        out.extend([phase, count, self.code as Real, self.episode as Real]);
        out.extend([self.fault_samples as Real, self.held, self.last_t_em]);
    }

    /// Restores what [`MonitorState::save`] wrote, or says why it cannot be.
    pub fn load(data: &[Real]) -> Result<MonitorState, &'static str> {
        if data.len() != Self::WORDS {
            return Err("the monitor's state has the wrong length");
        }
        let mut words = data.iter().copied();
        let mut next = || words.next().unwrap_or(Real::NAN);
        // A count in [0, max], whole.
        let count = |x: Real, max: Real| -> Result<Real, &'static str> {
            if x >= 0.0 && x <= max && math::fract(x) == 0.0 {
                Ok(x)
            } else {
                Err("the monitor's state holds an invalid count or flag")
            }
        };
        let w = WINDOW as Real;
        let mut s = MonitorState::default();
        for x in s.last.iter_mut() {
            *x = next();
        }
        s.have_last = count(next(), 1.0)? == 1.0;
        s.last_sample = count(next(), math::powi(2.0, 53))? as u64;
        s.t_sen_before = next();
        s.have_before = count(next(), 1.0)? == 1.0;
        for ring in [&mut s.discrepancy, &mut s.roughness, &mut s.speeds, &mut s.nis] {
            for x in ring.iter_mut() {
                *x = next();
            }
        }
        s.roughness_sorted = s.roughness;
        s.roughness_sorted.sort_unstable_by(Real::total_cmp);
        s.head = count(next(), w - 1.0)? as usize;
        s.filled = count(next(), w)? as usize;
        s.nis_head = count(next(), w - 1.0)? as usize;
        s.nis_filled = count(next(), w)? as usize;
        s.repeats = next();
        s.speed_repeats = next();
        if !(s.repeats >= 0.0 && s.repeats.is_finite() && s.speed_repeats >= 0.0 && s.speed_repeats.is_finite()) {
            return Err("the monitor's state holds an invalid time");
        }
        s.angle_varied = count(next(), 1.0)? == 1.0;
        s.last_angle_step = next();
        let phase = count(next(), 2.0)?;
        let n = count(next(), u32::MAX as Real)? as u32;
        s.phase = match phase as u8 {
            0 => Phase::Valid,
            1 => Phase::Faulted { agree: n },
            _ => Phase::Settling { count: n },
        };
        s.code = count(next(), 127.0)? as u32;
        s.episode = count(next(), 127.0)? as u32;
        s.fault_samples = count(next(), math::powi(2.0, 53))? as u64;
        s.held = next();
        s.last_t_em = next();
        if !(s.held.is_finite() && s.last_t_em.is_finite()) {
            return Err("the monitor's state holds a non-finite estimate");
        }
        Ok(s)
    }

    /// Whether the estimate is valid.
    pub fn valid(&self) -> bool {
        self.phase == Phase::Valid
    }

    fn reset_windows(&mut self) {
        self.have_last = false;
        self.have_before = false;
        self.discrepancy = [0.0; WINDOW];
        self.roughness = [0.0; WINDOW];
        self.roughness_sorted = [0.0; WINDOW];
        self.speeds = [0.0; WINDOW];
        self.head = 0;
        self.filled = 0;
        self.repeats = 0.0;
        self.speed_repeats = 0.0;
        self.angle_varied = false;
        self.last_angle_step = 0.0;
    }

    fn reset_innovations(&mut self) {
        self.nis = [0.0; WINDOW];
        self.nis_head = 0;
        self.nis_filled = 0;
    }
}

/// The monitor: its limits. Stateless; the state is [`MonitorState`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Monitor {
    pub limits: Limits,
    pub ts: Real,
}

impl Monitor {
    /// The input checks of a new input set `u` = (T_em, T_sen, phi_ro, omega_ro), which came
    /// with sample `sample`: updates the windows and returns the bits that fired.
    pub fn inputs(&self, s: &mut MonitorState, u: [Real; 4], sample: u64) -> u32 {
        let l = &self.limits;
        if !l.on {
            return 0;
        }
        if !u.iter().all(|x| x.is_finite()) {
            // Nothing enters the windows; the next finite sample starts them again.
            s.reset_windows();
            return NON_FINITE;
        }
        let [t_em, t_sen, phi, omega] = u;
        let mut code = 0;
        if t_em.abs() > l.t_em_range || t_sen.abs() > l.t_sen_range || omega.abs() > l.omega_range {
            code |= OUT_OF_RANGE;
        }
        if s.have_last {
            let [_, t_sen_last, phi_last, omega_last] = s.last;
            let dt = sample.saturating_sub(s.last_sample).max(1) as Real * self.ts;
            // The angle's change against the speed's trapezoid integral since the last inputs.
            s.discrepancy[s.head] = (phi - phi_last) - 0.5 * dt * (omega + omega_last);
            let step = t_sen - t_sen_last;
            if step.abs() > l.t_sen_rate * dt {
                code |= SPIKE;
            }
            let roughness = if s.have_before { (t_sen - 2.0 * t_sen_last + s.t_sen_before).abs() } else { 0.0 };
            replace_sorted(&mut s.roughness_sorted, s.roughness[s.head], roughness);
            s.roughness[s.head] = roughness;
            // The speed a window ago (0 while the window fills) leaves this slot now.
            let slack = 0.5 * dt * (omega - s.speeds[s.head]).abs();
            s.speeds[s.head] = omega;
            s.head = (s.head + 1) % WINDOW;
            s.filled = (s.filled + 1).min(WINDOW);
            let sum: Real = s.discrepancy.iter().sum();
            if sum.abs() > l.consistency + slack {
                code |= INCONSISTENT;
            }
            if s.filled == WINDOW {
                let sorted = &s.roughness_sorted;
                let median = 0.5 * (sorted[WINDOW / 2 - 1] + sorted[WINDOW / 2]);
                // White noise of standard deviation sigma has a second difference of sqrt(6)
                // sigma, whose absolute value has the median 0.6745 sqrt(6) sigma.
                if median / (0.6745 * math::sqrt(6.0)) > l.t_sen_noise {
                    code |= NOISY;
                }
            }
            s.repeats = if step == 0.0 && omega.abs() > MOVING { s.repeats + dt } else { 0.0 };
            let angle_step = phi - phi_last;
            if omega != omega_last {
                s.speed_repeats = 0.0;
                s.angle_varied = false;
            } else {
                s.speed_repeats += dt;
                // Changed by more than the rounding of a ramp's steps (once there is a step before).
                s.angle_varied |=
                    s.have_before && (angle_step - s.last_angle_step).abs() > super::RAMP_ROUNDING * (1.0 + phi.abs());
            }
            s.last_angle_step = angle_step;
            // (A margin of a tenth of a sample: the repeated time is a sum of whole samples.)
            let frozen = |time: Real| l.frozen > 0.0 && time >= l.frozen - 0.1 * self.ts;
            if frozen(s.repeats) || (frozen(s.speed_repeats) && s.angle_varied) {
                code |= FROZEN;
            }
            s.t_sen_before = t_sen_last;
            s.have_before = true;
        }
        s.last = u;
        s.have_last = true;
        s.last_sample = sample;
        s.last_t_em = t_em;
        code
    }

    /// The innovation check of one sample: records the NIS and returns INNOVATION if it is
    /// implausible, alone or over the window.
    pub fn innovation(&self, s: &mut MonitorState, nis: Real) -> u32 {
        let l = &self.limits;
        if !l.on {
            return 0;
        }
        s.nis[s.nis_head] = if nis.is_finite() { nis } else { Real::MAX };
        s.nis_head = (s.nis_head + 1) % WINDOW;
        s.nis_filled = (s.nis_filled + 1).min(WINDOW);
        let mean = s.nis.iter().sum::<Real>() / s.nis_filled as Real;
        if !(nis <= l.nis_max) || (s.nis_filled == WINDOW && !(mean <= l.nis_mean_max)) {
            INNOVATION
        } else {
            0
        }
    }

    /// The monitor's verdict on a sample whose checks gave `code`, with the observer's
    /// estimate `estimate` (N): what to do with the filter and what to report. `innovation` says
    /// whether `code` holds the innovation check (the filter ran its prediction) or only the
    /// input checks.
    pub fn step(&self, s: &mut MonitorState, code: u32, estimate: Real) -> Verdict {
        s.code = code;
        match s.phase {
            Phase::Valid if code == 0 => Verdict { filter: Filter::Run, event: None },
            Phase::Valid => {
                s.phase = Phase::Faulted { agree: 0 };
                s.episode = code;
                s.fault_samples = 1;
                s.held = if estimate.is_finite() { estimate } else { 0.0 };
                s.reset_innovations();
                Verdict { filter: Filter::Hold, event: Some(Event::Fault { code }) }
            }
            Phase::Faulted { agree } => {
                s.fault_samples += 1;
                s.held *= self.limits.decay;
                s.episode |= code;
                if code != 0 {
                    s.phase = Phase::Faulted { agree: 0 };
                    return Verdict { filter: Filter::Hold, event: None };
                }
                if agree + 1 >= self.limits.recovery {
                    s.phase = Phase::Settling { count: 0 };
                    Verdict { filter: Filter::Restart, event: None }
                } else {
                    s.phase = Phase::Faulted { agree: agree + 1 };
                    Verdict { filter: Filter::Hold, event: None }
                }
            }
            Phase::Settling { count } => {
                s.fault_samples += 1;
                s.held *= self.limits.decay;
                if code != 0 {
                    s.episode |= code;
                    s.phase = Phase::Faulted { agree: 0 };
                    return Verdict { filter: Filter::Hold, event: None };
                }
                if count + 1 >= self.limits.settle {
                    s.phase = Phase::Valid;
                    s.reset_innovations();
                    Verdict {
                        filter: Filter::Run,
                        event: Some(Event::Recovered { code: s.episode, samples: s.fault_samples }),
                    }
                } else {
                    s.phase = Phase::Settling { count: count + 1 };
                    Verdict { filter: Filter::Settle, event: None }
                }
            }
        }
    }
}

/// What the observer does with its filter this sample.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Filter {
    /// Update and predict as usual (innovations judged).
    Run,
    /// Leave the filter as it is: no update, no learning.
    Hold,
    /// Start again from the measurements and the held force.
    Restart,
    /// Update and predict, innovations not judged, estimate still held.
    Settle,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Verdict {
    pub filter: Filter,
    pub event: Option<Event>,
}

/// The checks of `code` in words, joined by "; ".
pub fn describe(code: u32, out: &mut impl core::fmt::Write) -> core::fmt::Result {
    let mut first = true;
    for (bit, text) in CHECKS {
        if code & bit != 0 {
            if !first {
                out.write_str("; ")?;
            }
            out.write_str(text)?;
            first = false;
        }
    }
    Ok(())
}

precision!(crate::monitor::Limits => Limits { on, t_em_range, t_sen_range, omega_range, consistency, t_sen_rate, t_sen_noise, frozen, nis_max, nis_mean_max, recovery, settle, decay });
precision!(crate::monitor::Monitor => Monitor { limits, ts });

#[cfg(test)]
mod tests {
    use super::*;

    const TS: f64 = 1e-3;

    #[test]
    fn the_sorted_roughness_is_the_sorted_ring_after_every_replacement() {
        // Replacements with repeats, zeros and a spread of magnitudes: after each one the kept
        // copy equals the ring sorted afresh, bit for bit, so the median is the sort's.
        let mut ring = [0.0; WINDOW];
        let mut sorted = [0.0; WINDOW];
        let mut x: u64 = 12345;
        for k in 0..5000 {
            x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            let new = match x >> 61 {
                0 => 0.0,
                1 => 0.5,
                _ => ((x >> 11) as f64 / (1u64 << 53) as f64) * 10f64.powi((x % 7) as i32 - 3),
            };
            let slot = k % WINDOW;
            replace_sorted(&mut sorted, ring[slot], new);
            ring[slot] = new;
            let mut want = ring;
            want.sort_unstable_by(f64::total_cmp);
            assert_eq!(sorted.map(f64::to_bits), want.map(f64::to_bits), "after replacement {k}");
        }
    }

    /// The default limits of the FMU's parameters.
    fn monitor() -> Monitor {
        Monitor {
            limits: Limits {
                on: true,
                t_em_range: 10.0,
                t_sen_range: 20.0,
                omega_range: 700.0,
                consistency: 0.01,
                t_sen_rate: 2000.0,
                t_sen_noise: 0.1,
                frozen: 0.02,
                nis_max: 1e6,
                nis_mean_max: 2e5,
                recovery: 20,
                settle: 20,
                decay: (-TS / 0.5f64).exp(),
            },
            ts: TS,
        }
    }

    /// Plausible signals of a rotor swinging at 2 Hz with 30 rad/s: (T_em, T_sen, phi, omega) at
    /// sample k, the speed measured at the instant.
    fn signals(k: u64) -> [f64; 4] {
        let t = k as f64 * TS;
        let w = 2.0 * std::f64::consts::PI * 2.0;
        [
            0.5 * (w * t).sin(),
            2.0 * (w * t).cos() + 0.3 * (3.1 * w * t).sin(),
            30.0 / w * (w * t).sin(),
            30.0 * (w * t).cos(),
        ]
    }

    /// The bits seen over samples `range` of `signal`, through `m`.
    fn run(
        m: &Monitor,
        s: &mut MonitorState,
        range: std::ops::Range<u64>,
        mut signal: impl FnMut(u64) -> [f64; 4],
    ) -> u32 {
        range.map(|k| m.inputs(s, signal(k), k)).fold(0, |a, b| a | b)
    }

    #[test]
    fn plausible_signals_raise_no_check_with_either_kind_of_speed_sensor() {
        let m = monitor();
        let mut s = MonitorState::default();
        assert_eq!(run(&m, &mut s, 0..5000, signals), 0);
        // The speed as the angle's backward difference, the angle quantised to 0.01 deg, the
        // torque with 0.02 N m of noise (the validation's sensor effects).
        let q = 0.01f64.to_radians();
        let quantised = |k: u64| (signals(k)[2] / q).round() * q;
        let mut noise = 0x2545_f491_4f6c_dd1du64;
        let mut s = MonitorState::default();
        let code = run(&m, &mut s, 1..5000, |k| {
            noise ^= noise << 13;
            noise ^= noise >> 7;
            noise ^= noise << 17;
            let u = signals(k);
            let white = (noise >> 11) as f64 / (1u64 << 53) as f64 - 0.5; // uniform, sd 0.29
            [u[0], u[1] + 0.07 * white, quantised(k), (quantised(k) - quantised(k - 1)) / TS]
        });
        assert_eq!(code, 0);
    }

    #[test]
    fn a_non_finite_input_is_flagged_and_the_windows_start_again() {
        let m = monitor();
        for i in 0..4 {
            let mut s = MonitorState::default();
            run(&m, &mut s, 0..100, signals);
            let mut u = signals(100);
            u[i] = if i % 2 == 0 { f64::NAN } else { f64::INFINITY };
            assert_eq!(m.inputs(&mut s, u, 100), NON_FINITE, "input {i}");
            assert!(!s.have_last && s.filled == 0);
            assert_eq!(run(&m, &mut s, 101..200, signals), 0, "input {i}");
        }
    }

    #[test]
    fn each_input_beyond_its_range_is_flagged() {
        let m = monitor();
        for (i, x) in [(0, 10.5), (1, -20.5), (3, 700.5)] {
            let mut s = MonitorState::default();
            let mut u = [0.0; 4];
            assert_eq!(m.inputs(&mut s, u, 0), 0);
            u[i] = x;
            assert_eq!(m.inputs(&mut s, u, 1) & OUT_OF_RANGE, OUT_OF_RANGE, "input {i}");
        }
    }

    #[test]
    fn a_stuck_angle_a_stuck_speed_and_a_lost_frame_are_inconsistent_within_a_few_samples() {
        let m = monitor();
        // The angle stuck where the rotor turns fastest (30 rad/s), the speed where it changes
        // fastest (through 0 at 377 rad/s^2): a stuck speed reading is only wrong once the
        // speed moves away from it.
        for (stuck, at) in [(2usize, 500u64), (3, 625)] {
            let mut s = MonitorState::default();
            run(&m, &mut s, 0..at, signals);
            let held = signals(at - 1);
            let first = (at..at + 100).find(|&k| {
                let mut u = signals(k);
                u[stuck] = held[stuck];
                m.inputs(&mut s, u, k) & INCONSISTENT != 0
            });
            assert!(first.is_some_and(|k| k < at + 10), "signal {stuck}: {first:?}");
        }
        // Every sensor held for 50 ms and then released: flagged, and clean again a window later.
        let mut s = MonitorState::default();
        run(&m, &mut s, 0..300, signals);
        let held = signals(299);
        let during = run(&m, &mut s, 300..350, |_| held);
        assert_ne!(during & INCONSISTENT, 0);
        assert_ne!(run(&m, &mut s, 350..352, signals) & INCONSISTENT, 0);
        run(&m, &mut s, 352..351 + WINDOW as u64, signals);
        assert_eq!(run(&m, &mut s, 351 + WINDOW as u64..600, signals), 0);
    }

    #[test]
    fn a_torque_step_faster_than_a_torsion_bar_twists_is_a_spike() {
        let m = monitor();
        let mut s = MonitorState::default();
        run(&m, &mut s, 0..100, signals);
        let mut u = signals(100);
        u[1] += 2.5;
        assert_ne!(m.inputs(&mut s, u, 100) & SPIKE, 0);
        // 1.5 N m per sample is 1500 N m/s: below the rate bound.
        let mut s = MonitorState::default();
        assert_eq!(run(&m, &mut s, 0..10, |k| [0.0, 1.5 * k as f64, 0.0, 0.0]) & SPIKE, 0);
        // With a step of 4 samples the same rate bound allows 4 times the change.
        let mut s = MonitorState::default();
        m.inputs(&mut s, [0.0; 4], 0);
        assert_eq!(m.inputs(&mut s, [0.0, 7.0, 0.0, 0.0], 4) & SPIKE, 0);
    }

    #[test]
    fn torque_noise_ten_times_the_sensors_is_flagged_and_the_sensors_own_is_not() {
        let m = monitor();
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut gauss = move || {
            // Sum of 12 uniforms minus 6: close enough to a unit normal for a noise level.
            (0..12)
                .map(|_| {
                    state ^= state << 13;
                    state ^= state >> 7;
                    state ^= state << 17;
                    (state >> 11) as f64 / (1u64 << 53) as f64
                })
                .sum::<f64>()
                - 6.0
        };
        for (sigma, noisy) in [(0.02, false), (0.2, true)] {
            let mut s = MonitorState::default();
            let code = run(&m, &mut s, 0..1000, |k| {
                let mut u = signals(k);
                u[1] += sigma * gauss();
                u
            });
            assert_eq!(code & NOISY != 0, noisy, "sigma {sigma}");
        }
    }

    #[test]
    fn a_torque_frozen_while_the_rotor_moves_is_flagged_after_frozen_time_and_not_at_rest() {
        let m = monitor();
        let frozen = |omega: f64| move |k: u64| [0.0, 1.0, omega * k as f64 * TS, omega];
        let mut s = MonitorState::default();
        let first = (0..100u64).find(|&k| m.inputs(&mut s, frozen(5.0)(k), k) & FROZEN != 0);
        assert_eq!(first, Some(20));
        let mut s = MonitorState::default();
        assert_eq!(run(&m, &mut s, 0..100, frozen(0.5)) & FROZEN, 0);
        let off = Monitor { limits: Limits { frozen: 0.0, ..m.limits }, ..m };
        let mut s = MonitorState::default();
        assert_eq!(run(&off, &mut s, 0..100, frozen(5.0)) & FROZEN, 0);
    }

    #[test]
    fn a_speed_frozen_while_the_angle_accelerates_is_flagged_and_a_differentiated_one_is_not() {
        let m = monitor();
        // The speed reads 10 rad/s while the angle speeds up by 100 rad/s^2 (the consistency
        // check would need 100 ms for it, with a bound of 0.01 rad over 20 samples).
        let mut s = MonitorState::default();
        let first = (0..100u64).find(|&k| {
            let t = k as f64 * TS;
            m.inputs(&mut s, [0.0, 1.0 + t, 10.0 * t + 50.0 * t * t, 10.0], k) & FROZEN != 0
        });
        assert_eq!(first, Some(20));
        // A speed that is the quantised angle's difference repeats with the angle's steps only.
        let q = 0.01f64.to_radians();
        let angle = |k: u64| ((k as f64 * 2.0 * q + 0.3 * q) / q).floor() * q;
        let mut s = MonitorState::default();
        let code = run(&m, &mut s, 1..300, |k| [0.0, 1.0 + k as f64 * 1e-3, angle(k), (angle(k) - angle(k - 1)) / TS]);
        assert_eq!(code & FROZEN, 0);
    }

    #[test]
    fn an_implausible_innovation_alone_or_on_average_is_flagged() {
        let m = monitor();
        let mut s = MonitorState::default();
        assert_eq!(m.innovation(&mut s, 1e3), 0);
        assert_eq!(m.innovation(&mut s, 2e6), INNOVATION);
        assert_eq!(m.innovation(&mut s, f64::NAN), INNOVATION);
        let mut s = MonitorState::default();
        let codes: Vec<u32> = (0..WINDOW).map(|_| m.innovation(&mut s, 3e5)).collect();
        assert!(codes[..WINDOW - 1].iter().all(|c| *c == 0) && codes[WINDOW - 1] == INNOVATION, "{codes:?}");
    }

    #[test]
    fn switched_off_nothing_is_flagged() {
        let off = Monitor { limits: Limits { on: false, ..monitor().limits }, ts: TS };
        let mut s = MonitorState::default();
        assert_eq!(off.inputs(&mut s, [f64::NAN, 1e9, 0.0, 1e9], 0), 0);
        assert_eq!(off.innovation(&mut s, 1e30), 0);
    }

    #[test]
    fn a_fault_holds_decays_recovers_and_is_told_once_per_episode() {
        let m = monitor();
        let mut s = MonitorState::default();
        assert_eq!(m.step(&mut s, 0, 100.0), Verdict { filter: Filter::Run, event: None });
        let v = m.step(&mut s, INCONSISTENT, 100.0);
        assert_eq!(v, Verdict { filter: Filter::Hold, event: Some(Event::Fault { code: INCONSISTENT }) });
        assert!(!s.valid() && s.held == 100.0);
        // 30 more faulty samples, one with another check: no further event, the held value decays.
        for k in 0..30 {
            let v = m.step(&mut s, if k == 10 { SPIKE } else { INCONSISTENT }, 5e3);
            assert_eq!(v, Verdict { filter: Filter::Hold, event: None });
        }
        assert!((s.held - 100.0 * m.limits.decay.powi(30)).abs() < 1e-9);
        assert_eq!(s.episode, INCONSISTENT | SPIKE);
        // The inputs agree again: recovery samples, a restart, settling, then valid with one event.
        let mut events = Vec::new();
        let mut filters = Vec::new();
        for _ in 0..(m.limits.recovery + m.limits.settle) {
            let v = m.step(&mut s, 0, 5e3);
            filters.push(v.filter);
            events.extend(v.event);
        }
        assert_eq!(filters.iter().filter(|f| **f == Filter::Restart).count(), 1);
        assert_eq!(filters[m.limits.recovery as usize - 1], Filter::Restart);
        assert_eq!(*filters.last().unwrap(), Filter::Run);
        assert_eq!(events, vec![Event::Recovered { code: INCONSISTENT | SPIKE, samples: 71 }]);
        assert!(s.valid());
        // A fault while settling starts the recovery over.
        let mut s = MonitorState::default();
        m.step(&mut s, NOISY, 1.0);
        for _ in 0..m.limits.recovery {
            m.step(&mut s, 0, 1.0);
        }
        assert_eq!(s.phase, Phase::Settling { count: 0 });
        assert_eq!(m.step(&mut s, FROZEN, 1.0).filter, Filter::Hold);
        assert_eq!(s.phase, Phase::Faulted { agree: 0 });
    }

    #[test]
    fn the_state_round_trips_and_a_damaged_one_is_refused() {
        let m = monitor();
        let mut s = MonitorState::default();
        run(&m, &mut s, 0..57, signals);
        m.innovation(&mut s, 3.5);
        m.step(&mut s, INCONSISTENT, -42.0);
        m.step(&mut s, 0, -42.0);
        let mut words = Vec::new();
        s.save(&mut words);
        assert_eq!(words.len(), MonitorState::WORDS);
        assert_eq!(MonitorState::load(&words), Ok(s));
        assert!(MonitorState::load(&words[1..]).is_err());
        for (at, bad) in [(4, 0.5), (88, 1.5e9), (94, 0.5), (96, 3.0), (words.len() - 2, f64::NAN)] {
            let mut w = words.clone();
            w[at] = bad;
            assert!(MonitorState::load(&w).is_err(), "word {at} = {bad}");
        }
    }

    #[test]
    fn describe_names_every_check_of_a_code() {
        let mut text = String::new();
        describe(NON_FINITE | INNOVATION, &mut text).unwrap();
        assert_eq!(text, "an input is not a finite number; the measurements disagree with the observer's prediction");
    }
}
