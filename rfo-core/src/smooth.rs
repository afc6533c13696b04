//! The estimate smoothed where the rack stick-slips in a rolling car (`stick_smoothing`).
//!
//! A gear with much friction (a worn one: twice the calibration's) stick-slips where its rack
//! moves slowly: its friction switches between sticking and sliding tens of times a second,
//! and the friction the filter removes, a smooth law at the estimated speed, does not switch
//! with it. The estimate then rattles at 20-80 Hz, where a rolling car's rack force has next
//! to nothing: measured on `worn_gear`, warm (2026-12-25), 91 % of the lane change's error power
//! and 98 % of the mu 0.3 ramp's lie above 20 Hz, while below 0.1 % of the true F_r's power is
//! above 5 Hz in every car scenario. So, in a car (the bus's `v_x` at least [`CAR_SPEED`]),
//! where the rack is slow and the estimate rattles, the estimate the observer tells is
//! low-passed:
//!
//! 1. **Slow**: the 10 ms mean of the estimated rack speed's magnitude below [`SLOW`], fully
//!    (from twice [`SLOW`] on nothing is smoothed: a sliding rack's friction is known).
//! 2. **Rattling**: the estimate's part above 20 Hz (a second-order high-pass there: two
//!    first-order residues, so that a slow force's part is its frequency's square over
//!    20 Hz's, 1 % at 2 Hz) above [`RATTLE`] RMS over 20 ms, fully from twice that. A first-order
//!    residue took 5 % of a 1 Hz force for rattle and smoothed the nominal gear's slow sine
//!    sweep (measured offline, without the speed's gate: 70 km/h 0.74 -> 2.8-4.3 %).
//! 3. **Not a pulse**: a road's pulse (the kickback's 1.5 kN in 20 ms) is rattle too by the
//!    measure above, and smoothing its first milliseconds halved the estimate's peak. A
//!    stick-slip's rattle is the friction's swing: this sample's part above 20 Hz at most
//!    [`PULSE`] (the worn gear's largest, 109-174 N over the car scenarios), none from twice
//!    that: a pulse passes from its second sample on (its first step in part).
//! 4. **The low-pass**: first order at [`CUTOFF`] Hz, weighted by all three. Where the weight is
//!    0 the output is the estimate itself, bit for bit, and the low-pass's state follows it.
//!
//! Where the car's speed says no car (a bench, parking, a car without its bus), or
//! `stick_smoothing` is off, the estimate passes unchanged: a bench's load can have any
//! frequency (its force sweep reaches 15 Hz with the rack nearly still). The grip estimate
//! ([`crate::grip`]) reads the estimate before this stage. The constants were chosen on the
//! validation's nominal and worn gear in the car (docs/observer.md, "Where the rack
//! stick-slips"), the population held out.

use super::{math, Real};

/// m/s: the bus's vehicle speed from which on the rack's force is a rolling car's.
pub const CAR_SPEED: Real = 5.0;
/// m/s: the mean rack speed below which the rack counts as slow (fully; none from twice it).
pub const SLOW: Real = 4e-3;
/// N: the estimate's RMS above 20 Hz from which on it rattles (fully from twice it).
pub const RATTLE: Real = 6.0;
/// N: the estimate's part above 20 Hz in a sample from which on it is a pulse, not rattle
/// (fully from twice it).
pub const PULSE: Real = 150.0;
/// Hz: the low-pass where the rack stick-slips.
pub const CUTOFF: Real = 10.0;
/// Hz: the corner of the two first-order high-passes whose output is the estimate's rattle.
pub const RATTLE_CORNER: Real = 20.0;
/// s: the mean of the rack speed's magnitude and of the rattle's power.
pub const SPEED_TIME: Real = 0.01;
pub const RATTLE_TIME: Real = 0.02;

/// The design: on or off, and the per-sample factors of its first-order filters.
#[derive(Clone, Copy, Debug, Default)]
pub struct Design {
    pub on: bool,
    /// 1 - exp(-2 pi CUTOFF T_s): the smoothing low-pass.
    pub cutoff: Real,
    /// 1 - exp(-2 pi RATTLE_CORNER T_s): the low-passes the rattle is the residue of.
    pub corner: Real,
    /// 1 - exp(-T_s / SPEED_TIME), 1 - exp(-T_s / RATTLE_TIME): the two means.
    pub speed_rate: Real,
    pub rattle_rate: Real,
}

/// The stage's state between samples.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct State {
    /// The two low-passes at RATTLE_CORNER: of the estimate, and of its residue (N).
    pub corner: [Real; 2],
    /// The mean power of the estimate above it (N^2).
    pub rattle: Real,
    /// The mean of |v| (m/s).
    pub speed: Real,
    /// The output (N).
    pub out: Real,
}

impl Design {
    /// The stage for samples every `ts` (s), on if `on`: the factors of its first-order
    /// filters. The design calls it in f64 on every target and rounds it for the f32 step
    /// (the same bits on the host and the ECU).
    pub fn new(on: bool, ts: Real) -> Design {
        let at = |hz: Real| -math::exp_m1(-2.0 * core::f64::consts::PI as Real * hz * ts);
        let mean = |time: Real| -math::exp_m1(-ts / time);
        Design {
            on,
            cutoff: at(CUTOFF),
            corner: at(RATTLE_CORNER),
            speed_rate: mean(SPEED_TIME),
            rattle_rate: mean(RATTLE_TIME),
        }
    }

    /// At rest at the estimate `f` (N).
    pub fn rest(&self, s: &mut State, f: Real) {
        *s = State { corner: [f, 0.0], rattle: 0.0, speed: 0.0, out: f };
    }

    /// One sample of the estimate `f` (N) at the estimated rack speed `v` (m/s), the bus's
    /// vehicle speed `v_x` (m/s): the estimate the observer tells.
    pub fn step(&self, s: &mut State, f: Real, v: Real, v_x: Real) -> Real {
        s.corner[0] += self.corner * (f - s.corner[0]);
        let first = f - s.corner[0];
        s.corner[1] += self.corner * (first - s.corner[1]);
        let above = first - s.corner[1];
        s.rattle += self.rattle_rate * (above * above - s.rattle);
        s.speed += self.speed_rate * (v.abs() - s.speed);
        // A NaN weight (a non-finite estimate, which the observer restarts from) smooths nothing.
        let rattles = (super::math::sqrt(s.rattle) / RATTLE - 1.0).clamp(0.0, 1.0);
        let slow = 1.0 - ((s.speed - SLOW) / SLOW).clamp(0.0, 1.0);
        let rattle_not_pulse = 1.0 - (above.abs() / PULSE - 1.0).clamp(0.0, 1.0);
        let weight = if self.on && v_x.abs() >= CAR_SPEED { rattles * slow * rattle_not_pulse } else { 0.0 };
        s.out = if weight > 0.0 { s.out + (1.0 - weight * (1.0 - self.cutoff)) * (f - s.out) } else { f };
        s.out
    }
}

impl State {
    pub const WORDS: usize = 5;

    pub fn save(&self, out: &mut impl Extend<Real>) {
        out.extend(self.corner);
        out.extend([self.rattle, self.speed, self.out]);
    }

    /// The state of `words` (WORDS of them, finite: the caller checks); `None` for a negative
    /// power or speed.
    pub fn load(words: &[Real]) -> Option<State> {
        let s = State { corner: [words[0], words[1]], rattle: words[2], speed: words[3], out: words[4] };
        (s.rattle >= 0.0 && s.speed >= 0.0).then_some(s)
    }
}

precision!(crate::smooth::Design => Design { on, cutoff, corner, speed_rate, rattle_rate });

#[cfg(test)]
mod tests {
    use super::*;

    const TS: f64 = 1e-3;

    fn design() -> Design {
        Design::new(true, TS)
    }

    #[test]
    fn the_factors_are_those_of_first_order_filters_at_the_corners() {
        let d = design();
        // A first-order low-pass's per-sample factor: 1 - exp(-T_s / tau), tau = 1 / (2 pi f).
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-15 * b;
        assert!(close(d.cutoff, 1.0 - (-TS * 2.0 * core::f64::consts::PI * CUTOFF).exp()));
        assert!(close(d.corner, 1.0 - (-TS * 2.0 * core::f64::consts::PI * RATTLE_CORNER).exp()));
        assert!(close(d.speed_rate, 1.0 - (-TS / SPEED_TIME).exp()));
        assert!(close(d.rattle_rate, 1.0 - (-TS / RATTLE_TIME).exp()));
        assert!(d.on && !Design::new(false, TS).on);
    }

    /// The stage's output over `n` samples of f(t) at rack speed v(t) and vehicle speed v_x.
    fn run(d: &Design, f: impl Fn(f64) -> f64, v: impl Fn(f64) -> f64, v_x: f64, n: usize) -> std::vec::Vec<f64> {
        let mut s = State::default();
        d.rest(&mut s, f(0.0));
        (0..n).map(|k| d.step(&mut s, f(k as f64 * TS), v(k as f64 * TS), v_x)).collect()
    }

    fn rms(x: &[f64]) -> f64 {
        (x.iter().map(|e| e * e).sum::<f64>() / x.len() as f64).sqrt()
    }

    const TAU: f64 = 2.0 * core::f64::consts::PI;

    #[test]
    fn a_slow_rattling_rack_in_a_car_is_smoothed_and_nothing_else() {
        let d = design();
        let slow = |_: f64| 500.0;
        let rattle = |t: f64| slow(t) + 40.0 * (TAU * 35.0 * t).sin();
        let error =
            |out: &[f64]| rms(&(1000..3000).map(|k| out[k] - slow(k as f64 * TS)).collect::<std::vec::Vec<_>>());
        // Slow rack (1 mm/s), rattling about a held force, in a car at 80 km/h: the 35 Hz part
        // down to a quarter or so (first order at 10 Hz: 0.27).
        let smoothed = error(&run(&d, rattle, |_| 1e-3, 22.0, 3000));
        assert!(smoothed < 0.4 * 40.0 / 2f64.sqrt(), "{smoothed}");
        assert!(smoothed > 0.1 * 40.0 / 2f64.sqrt(), "{smoothed}: not a low-pass at 10 Hz");
        // The same on a bench (v_x 0), a sliding rack (10 mm/s, once its mean speed from the
        // rest's 0 is there) or with the stage off: unchanged.
        for (v, v_x, on) in [(1e-3, 0.0, true), (1e-2, 22.0, true), (1e-3, 22.0, false)] {
            let out = run(&Design { on, ..d }, rattle, |_| v, v_x, 3000);
            let unchanged = (100..3000).all(|k| out[k].to_bits() == rattle(k as f64 * TS).to_bits());
            assert!(unchanged, "v {v}, v_x {v_x}, on {on}");
        }
        // A pulse of 1.5 kN in 20 ms that pushes the slow rack to 11 mm/s (the kickback's): its
        // first 235 N step is part pulse, part rattle (183 N above 20 Hz); the rest passes, within
        // 30 N of it from its second sample on (smoothed like rattle its rise lags, the peak 1407 N).
        let pulse = |t: f64| if (1.0..1.02).contains(&t) { 1500.0 * (TAU * 25.0 * (t - 1.0)).sin() } else { 0.0 };
        let out = run(&d, pulse, |t| 1e-3 + 1e-2 * pulse(t) / 1500.0, 14.0, 1100);
        let worst = (1002..1020).map(|k| (out[k] - pulse(k as f64 * TS)).abs()).fold(0.0, f64::max);
        assert!(worst < 30.0, "{:?}", &out[1000..1020]);
        // A slow rack's force without rattle (a 2 Hz sine of 400 N: 4 N of it above 20 Hz,
        // 2.8 N RMS) passes bit for bit once the high-pass's start (the sine's slope from rest)
        // has died away.
        let sine = |t: f64| 400.0 * (TAU * 2.0 * t).sin();
        let out = run(&d, sine, |_| 1e-3, 22.0, 3000);
        assert!((300..3000).all(|k| out[k].to_bits() == sine(k as f64 * TS).to_bits()));
    }

    #[test]
    fn the_state_round_trips_and_a_negative_power_or_speed_is_refused() {
        let d = design();
        let mut s = State::default();
        d.rest(&mut s, 100.0);
        for k in 0..500 {
            d.step(&mut s, 100.0 + 30.0 * (TAU * 40.0 * k as f64 * TS).sin(), 2e-3, 20.0);
        }
        let mut words = std::vec::Vec::new();
        s.save(&mut words);
        assert_eq!(words.len(), State::WORDS);
        assert_eq!(State::load(&words), Some(s));
        for i in [2, 3] {
            let mut bad = words.clone();
            bad[i] = -1.0;
            assert_eq!(State::load(&bad), None, "word {i}");
        }
    }
}
