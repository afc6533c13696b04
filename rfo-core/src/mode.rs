//! The gear's own mode taken out of the extended observer's estimate (`mode_filter`).
//!
//! Where the rack slides slowly its friction falls with the speed (the Stribeck curve, eq. 5)
//! and damps the gear's own mode negatively: the rotor side (rotor, belt, nut, M_m at the rack)
//! and the rack side (m_2) ring against the ball screw and the belt (c_s) at
//!
//! ```text
//! f_mode = sqrt(c_s (1/M_m + 1/m_2)) / (2 pi)        (95 Hz nominal, 74 Hz on `worn_gear`)
//! ```
//!
//! with the rack's speed swinging between near zero and a few mm/s. The estimate rings with it:
//! its friction law at the estimated speed is steep there, so the speed's small errors are
//! tens of newtons of friction, which the filter puts into F_r (measured, issue 23: 50-120 Hz
//! carries 7.9 of a population sample's 7.95 % on the ramp steer, 13.9 of the worn gear's
//! 15.6 % in the car). No rack force a road puts in rings at the gear's own mode, and the
//! estimate's bandwidth is a third of it, so the output is notched there:
//!
//! 1. **The ring is detected** by two band-passes in series at the tracked frequency (Q 1.5 each,
//!    0 dB at it) on the estimate; its envelope is their output's mean absolute value times
//!    pi/2, smoothed over `ENVELOPE_TIME`.
//! 2. **Its frequency is tracked** from the detector's upward zero crossings (interpolated
//!    within the sample) while the envelope is above `MIN_RING` (10 N): the period moves 2 % of
//!    the way to each measured one at 20 N, 8 % from 50 N on, less for a measured period
//!    farther from the tracked one (nothing from half of it off), within 0.5-1.5 times the
//!    model's period.
//! 3. **The notch** (Q 3) at the tracked frequency, with the first-order lead `1 + tau s`,
//!    tau = 1 / (Q omega): the notch's delay below the mode (0.56 ms at 95 Hz) cancelled to
//!    first order, so what the estimate tells below 30 Hz keeps its phase. The lead's
//!    derivative is the two-sample difference (y_k - y_k-2) / (2 T_s): its gain falls to 0 at
//!    the Nyquist frequency, where the sensors' noise is (the whole filter's gain there 1, not
//!    2.1; 1.02 at 30 Hz, 1.03 at 40 Hz against 1.01 with the one-sample difference).
//!
//! Every coefficient is a polynomial of the period (sin and cos of omega T_s by their series):
//! the same bits on every target. The tracked frequency is an output (`mode_frequency`).

use super::Real;

/// The notch's quality factor (its -3 dB width a third of its frequency).
pub const Q: Real = 3.0;
/// Each of the two detecting band-passes' quality factor.
pub const DETECT_Q: Real = 1.5;
/// The detector's envelope time constant (s).
pub const ENVELOPE_TIME: Real = 0.05;
/// The envelope (N) from which on the detector's zero crossings measure the frequency (fully
/// from twice it).
pub const MIN_RING: Real = 10.0;
/// The share of each measured period the tracked one moves by at twice `MIN_RING`, and the
/// most times that at a stronger ring.
pub const TRACK_GAIN: Real = 0.02;
pub const MAX_WEIGHT: Real = 4.0;
/// The tracked period's range, relative to the model's mode.
pub const MIN_RATIO: Real = 0.5;
pub const MAX_RATIO: Real = 1.5;
/// The stiffness the tracked mode says is used only beyond `STIFFNESS_BAND` of relative
/// deviation from the model's, fully from `STIFFNESS_FULL` ([`Design::stiffness_scale`]): the
/// ring tells it to some 5-10 %, and the model's own masses can be 10 % off (measured with the
/// validation's 10 % mismatch of the inertias: 1.16 read on a nominal gear).
pub const STIFFNESS_BAND: Real = 0.2;
pub const STIFFNESS_FULL: Real = 0.3;
/// A mode with fewer samples per period than this is not resolved by the sampling: no filter.
pub const MIN_SAMPLES: Real = 4.0;

const TAU: Real = 2.0 * core::f64::consts::PI as Real;

/// The design: on or off, the model's mode period in samples and the one to start from.
#[derive(Clone, Copy, Debug, Default)]
pub struct Design {
    pub on: bool,
    /// The 2-mass model's mode period (samples).
    pub period: Real,
    /// The period a run starts from (samples): the model's, or one carried over.
    pub start: Real,
    /// Whether `start` was carried over (then it is known: evidence 1).
    pub carried: bool,
    /// T_s / ENVELOPE_TIME.
    pub envelope_rate: Real,
    /// T_s (s): the frequency output's unit.
    pub ts: Real,
}

/// The coefficients at one period (derived from it, not part of the saved state).
#[derive(Clone, Copy, Debug, Default)]
pub struct Coefficients {
    /// Band-pass: b = [g, 0, -g], a = [1, a1, a2].
    g: Real,
    a1: Real,
    a2: Real,
    /// Notch: b = [n0, n1, n0], a = [1, n1, m2].
    n0: Real,
    n1: Real,
    m2: Real,
    /// tau / T_s of the lead.
    lead: Real,
}

/// The filter's state between samples.
#[derive(Clone, Copy, Debug, Default)]
pub struct State {
    /// The tracked period (samples).
    pub period: Real,
    /// Samples since the detector's last upward zero crossing (-1: none yet).
    pub since: Real,
    pub envelope: Real,
    /// The detector's two band-passes: input and output of the last two samples each.
    pub detect: [Real; 8],
    /// The notch's input and output of the last two samples (the lead's difference reaches
    /// back to the older output).
    pub notch: [Real; 4],
    /// The filter's output.
    pub out: Real,
    /// How much of the tracked period the ring has measured, 0-1: the sum of the tracking's
    /// steps (a start carried over counts as 1); what the gear's stiffness read from it is
    /// weighted by.
    pub evidence: Real,
    coefficients: Coefficients,
}

/// The Taylor coefficients of cos (x^0, x^2, ..., x^16) and sin (x^1, x^3, ..., x^17).
const COS: [Real; 9] = [
    1.0,
    -1.0 / 2.0,
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40_320.0,
    -1.0 / 3_628_800.0,
    1.0 / 479_001_600.0,
    -1.0 / 87_178_291_200.0,
    1.0 / 20_922_789_888_000.0,
];
const SIN: [Real; 9] = [
    1.0,
    -1.0 / 6.0,
    1.0 / 120.0,
    -1.0 / 5_040.0,
    1.0 / 362_880.0,
    -1.0 / 39_916_800.0,
    1.0 / 6_227_020_800.0,
    -1.0 / 1_307_674_368_000.0,
    1.0 / 355_687_428_096_000.0,
];

/// sin and cos of x for |x| <= 1.6 (a period of 4 samples or more) by their Taylor series in
/// Horner's form (error below 1e-12 there).
fn sin_cos(x: Real) -> (Real, Real) {
    let x2 = x * x;
    let (mut s, mut c) = (0.0, 0.0);
    for k in (0..9).rev() {
        s = s * x2 + SIN[k];
        c = c * x2 + COS[k];
    }
    (s * x, c)
}

impl Coefficients {
    // Called from the start, the restart, the tracking and the state's load: one copy (each
    // inlined copy cost the f32 library on the Cortex-M4F 600 B of flash).
    #[inline(never)]
    fn at(period: Real) -> Coefficients {
        let w = TAU / period;
        let (s, c) = sin_cos(w);
        let alpha = s / (2.0 * DETECT_Q);
        let notch = s / (2.0 * Q);
        let n0 = 1.0 / (1.0 + notch);
        Coefficients {
            g: alpha / (1.0 + alpha),
            a1: -2.0 * c / (1.0 + alpha),
            a2: (1.0 - alpha) / (1.0 + alpha),
            n0,
            n1: -2.0 * c * n0,
            m2: (1.0 - notch) * n0,
            lead: period / (TAU * Q),
        }
    }
}

/// One band-pass step on `h` = [x1, x2, y1, y2].
fn band_pass(c: &Coefficients, h: &mut [Real], x: Real) -> Real {
    let y = c.g * (x - h[1]) - c.a1 * h[2] - c.a2 * h[3];
    h[1] = h[0];
    h[0] = x;
    h[3] = h[2];
    h[2] = y;
    y
}

impl Design {
    /// The filter for a mode of `frequency` (Hz) sampled every `ts` (s); off if `on` is false
    /// or the sampling does not resolve the mode.
    pub fn new(on: bool, frequency: Real, ts: Real) -> Design {
        let period = 1.0 / (frequency * ts);
        let on = on && period.is_finite() && period * MIN_RATIO >= MIN_SAMPLES;
        Design { on, period, start: period, carried: false, envelope_rate: (ts / ENVELOPE_TIME).min(1.0), ts }
    }

    /// The design starting from `frequency` (Hz: the `mode_frequency` of an earlier run, carried
    /// over); 0, or one outside the range tracked, starts from the model's.
    pub fn starting_at(self, frequency: Real) -> Design {
        let start = 1.0 / (frequency * self.ts);
        let carried = self.in_range(start);
        Design { start: if carried { start } else { self.period }, carried, ..self }
    }

    /// At rest at the estimate `f` (N), the period and evidence the start's unless `kept`
    /// (period in samples, evidence) has a period in range (a restart keeps the tracked one).
    pub fn rest(&self, s: &mut State, f: Real, kept: Option<(Real, Real)>) {
        let start = (self.start, if self.carried { 1.0 } else { 0.0 });
        let (period, evidence) = kept.filter(|(p, _)| self.in_range(*p)).unwrap_or(start);
        *s = State {
            period,
            since: -1.0,
            envelope: 0.0,
            detect: [f, f, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            notch: [f, f, f, f],
            out: f,
            evidence,
            coefficients: Coefficients::at(period),
        };
    }

    fn in_range(&self, p: Real) -> bool {
        p >= self.period * MIN_RATIO && p <= self.period * MAX_RATIO
    }

    /// The gear's stiffness relative to the model's that the tracked mode says, for a rotor
    /// side of `inertia` times the model's mass: f^2 = c (1 / (inertia M_m) + 1 / m_2) / (2 pi)^2
    /// with the model's masses, so c / c_model = (f / f_model)^2 (1 + r) / (1 / inertia + r),
    /// r = M_m / m_2. Used only where it says the gear is more than `STIFFNESS_BAND` off (fully
    /// from `STIFFNESS_FULL`), and by the evidence: the ring's frequency is the limit cycle's,
    /// not quite the linear mode's (measured: the worn gear's 75 / 71.5 Hz on the bench / in the
    /// car against 73.8 Hz, a population sample's 98-101 against 95), and the rack side's mass
    /// is the model's, so it tells the stiffness to some 5-15 %, which is worth knowing only when
    /// the gear is farther off (a worn one: 40 %). 1 when off.
    pub fn stiffness_scale(&self, s: &State, inertia: Real, mass_ratio: Real) -> Real {
        if !self.on {
            return 1.0;
        }
        let ratio = self.period / s.period;
        let raw = ratio * ratio * (1.0 + mass_ratio) / (1.0 / inertia + mass_ratio);
        let off = (raw - 1.0).abs() - STIFFNESS_BAND;
        let weight = (off / (STIFFNESS_FULL - STIFFNESS_BAND)).clamp(0.0, 1.0) * s.evidence;
        1.0 + weight * (raw - 1.0)
    }

    /// The tracked frequency (Hz).
    pub fn frequency(&self, s: &State) -> Real {
        if self.on {
            1.0 / (s.period * self.ts)
        } else {
            0.0
        }
    }

    /// One sample of the estimate `f` (N): the filtered estimate.
    pub fn step(&self, s: &mut State, f: Real) -> Real {
        if !self.on {
            s.out = f;
            return f;
        }
        let c = s.coefficients;
        let first = band_pass(&c, &mut s.detect[0..4], f);
        let last_d = s.detect[6];
        let d = band_pass(&c, &mut s.detect[4..8], first);
        s.envelope += (d.abs() * (TAU / 4.0) - s.envelope) * self.envelope_rate;
        // The ring's frequency from the detector's upward zero crossings.
        if s.since >= 0.0 {
            s.since += 1.0;
        }
        if last_d < 0.0 && d >= 0.0 {
            let frac = -last_d / (d - last_d);
            let p = s.since - 1.0 + frac;
            // Weighted by the ring's envelope (0 at MIN_RING, MAX_WEIGHT from 5 MIN_RING on) and by
            // how near the measured period is to the tracked one (1 there, 0 from half of it
            // off), so that each weight is continuous: a last-bit difference of a sample moves
            // the step by a last-bit difference, never a crossing taken or not; a strong ring is
            // followed faster, a crossing far off (a transient, a long gap) not at all.
            let ring = ((s.envelope - MIN_RING) / MIN_RING).clamp(0.0, MAX_WEIGHT);
            let near = (1.0 - 2.0 * (p - s.period).abs() / s.period).max(0.0);
            if s.since >= 0.0 && ring * near > 0.0 {
                let step = TRACK_GAIN * ring * near;
                s.evidence = (s.evidence + step).min(1.0);
                let period = s.period + (p - s.period) * step;
                s.period = period.clamp(self.period * MIN_RATIO, self.period * MAX_RATIO);
                s.coefficients = Coefficients::at(s.period);
            }
            s.since = 1.0 - frac;
        } else if s.since > 4.0 * self.period {
            s.since = -1.0;
        }
        // The notch, then the lead that cancels its delay below the mode: its derivative over two
        // samples, (y - y_-2) / 2, whose zero at the Nyquist frequency keeps the lead's gain
        // near 1 there (1 + 2 tau / T_s = 2.1 with the one-sample difference: with the quantised
        // angle and the differentiated speed the estimate's noise above the mode doubled, the
        // weave's error with sensors + mismatch 2.05 -> 3.14 %; with this difference 2.61 %).
        let n = &mut s.notch;
        let y = c.n0 * (f + n[1]) + c.n1 * (n[0] - n[2]) - c.m2 * n[3];
        let before = n[3];
        n[1] = n[0];
        n[0] = f;
        n[3] = n[2];
        n[2] = y;
        let out = y + c.lead * 0.5 * (y - before);
        s.out = out;
        out
    }
}

impl State {
    pub const WORDS: usize = 17;

    pub fn save(&self, out: &mut impl Extend<Real>) {
        out.extend([self.period, self.since, self.envelope]);
        out.extend(self.detect);
        out.extend(self.notch);
        out.extend([self.evidence, self.out]);
    }

    /// The state of `words` (WORDS of them, finite: the caller checks), its coefficients
    /// derived again; `None` if the period is not one the design tracks.
    pub fn load(d: &Design, words: &[Real]) -> Option<State> {
        let period = words[0];
        if d.on && !d.in_range(period) || !(0.0..=1.0).contains(&words[15]) {
            return None;
        }
        let mut s = State {
            period,
            since: words[1],
            envelope: words[2],
            evidence: words[15],
            coefficients: if d.on { Coefficients::at(period) } else { Coefficients::default() },
            ..Default::default()
        };
        s.detect.copy_from_slice(&words[3..11]);
        s.notch.copy_from_slice(&words[11..15]);
        s.out = words[16];
        Some(s)
    }
}

precision!(crate::mode::Design => Design { on, period, start, carried, envelope_rate, ts });

#[cfg(test)]
mod tests {
    use super::*;

    const TS: f64 = 1e-3;

    fn run(d: &Design, s: &mut State, f: impl Fn(f64) -> f64, samples: usize) -> std::vec::Vec<f64> {
        (0..samples).map(|k| d.step(s, f(k as f64 * TS))).collect()
    }

    fn rms(x: &[f64]) -> f64 {
        (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
    }

    #[test]
    fn the_series_are_sin_and_cos() {
        for k in 0..=160 {
            let x = k as f64 * 0.01;
            let (s, c) = sin_cos(x);
            assert!((s - x.sin()).abs() < 1e-12 && (c - x.cos()).abs() < 1e-12, "{x}");
        }
    }

    #[test]
    fn a_ring_at_another_frequency_is_tracked_and_taken_out() {
        // The model's mode at 95 Hz, the gear ringing at 75 Hz (a worn one): 80 N of ring on a
        // slow force.
        let d = Design::new(true, 95.0, TS);
        let mut s = State::default();
        d.rest(&mut s, 0.0, None);
        let slow = |t: f64| 300.0 * (2.0 * core::f64::consts::PI * 0.5 * t).sin();
        let ring = |t: f64| 80.0 * (2.0 * core::f64::consts::PI * 75.0 * t).sin();
        let out = run(&d, &mut s, |t| slow(t) + ring(t), 3000);
        assert!((d.frequency(&s) - 75.0).abs() < 0.5, "tracked {}", d.frequency(&s));
        let err: std::vec::Vec<f64> = (2000..3000).map(|k| out[k] - slow(k as f64 * TS)).collect();
        assert!(rms(&err) < 0.05 * rms(&[80.0 / 2f64.sqrt()]), "left {}", rms(&err));
    }

    #[test]
    fn below_the_mode_the_estimate_passes_with_its_phase() {
        // 10 Hz and 20 Hz, no ring: the output is the input within 1 % of its amplitude, and
        // the frequency stays the model's.
        let d = Design::new(true, 95.0, TS);
        for hz in [10.0, 20.0] {
            let mut s = State::default();
            d.rest(&mut s, 0.0, None);
            let f = |t: f64| 500.0 * (2.0 * core::f64::consts::PI * hz * t).sin();
            let out = run(&d, &mut s, f, 2000);
            let worst = (1000..2000).map(|k| (out[k] - f(k as f64 * TS)).abs()).fold(0.0, f64::max);
            assert!(worst < 5.0, "{hz} Hz: {worst} N");
            assert_eq!(d.frequency(&s), 1.0 / (d.period * TS));
        }
    }

    #[test]
    fn a_run_starts_from_a_carried_over_frequency_when_it_is_in_range() {
        let d = Design::new(true, 95.0, TS);
        let mut s = State::default();
        for (start, expected) in [(75.0, 75.0), (0.0, 95.0), (30.0, 95.0), (200.0, 95.0)] {
            d.starting_at(start).rest(&mut s, 0.0, None);
            assert!((d.frequency(&s) - expected).abs() < 1e-9, "{start}: {}", d.frequency(&s));
        }
    }

    #[test]
    fn off_or_unresolved_it_passes_the_estimate_unchanged() {
        let mut s = State::default();
        for d in [Design::new(false, 95.0, TS), Design::new(true, 300.0, TS)] {
            assert!(!d.on);
            assert_eq!(d.step(&mut s, 123.0), 123.0);
            assert_eq!(d.frequency(&s), 0.0);
        }
    }

    #[test]
    fn the_state_round_trips_and_a_period_out_of_range_is_refused() {
        let d = Design::new(true, 95.0, TS);
        let mut s = State::default();
        d.rest(&mut s, 10.0, None);
        run(&d, &mut s, |t| 100.0 * (2.0 * core::f64::consts::PI * 90.0 * t).sin(), 500);
        let mut words = std::vec::Vec::new();
        s.save(&mut words);
        assert_eq!(words.len(), State::WORDS);
        let mut back = State::load(&d, &words).unwrap();
        assert_eq!(back.out.to_bits(), s.out.to_bits(), "the output restored, not only the state");
        let (a, b) = (d.step(&mut s, 5.0), d.step(&mut back, 5.0));
        assert_eq!(a, b);
        words[0] = 2.0 * d.period;
        assert!(State::load(&d, &words).is_none());
    }
}
