//! The motor torque path of eq. 2e as the observer sees it, per sample: the commanded torque
//! delayed by whole samples, then the first-order lag solved exactly. The torque handed to the
//! 1-mass model is the lag's mean over the sample, the input that a zero-order-hold model needs.

use super::Real;

use super::math;
use crate::error::{Error, Kind};

/// Longest dead time the delay line holds, in samples.
pub const MAX_DELAY_SAMPLES: usize = 64;

#[derive(Clone, Copy, Debug)]
pub struct MotorPath {
    pub(crate) delay: usize,
    /// exp(-T_s / tau) and the mean factor tau / T_s (1 - a); no lag when tau = 0.
    pub(crate) decay: Real,
    pub(crate) mean: Real,
}

/// Delay line (ring buffer) and lag state.
#[derive(Clone, Copy, Debug)]
pub struct MotorState {
    line: [Real; MAX_DELAY_SAMPLES],
    head: usize,
    torque: Real,
}

impl Default for MotorState {
    fn default() -> Self {
        MotorState { line: [0.0; MAX_DELAY_SAMPLES], head: 0, torque: 0.0 }
    }
}

/// No dead time, no lag.
impl Default for MotorPath {
    fn default() -> Self {
        MotorPath { delay: 0, decay: 0.0, mean: 1.0 }
    }
}

impl MotorPath {
    pub fn initial(&self) -> MotorState {
        MotorState::default()
    }

    /// Takes the commanded torque of this sample; returns the mean motor torque over it.
    pub fn sample(&self, s: &mut MotorState, command: Real) -> Real {
        let slot = s.head;
        s.line[slot] = command;
        let delayed = s.line[(slot + MAX_DELAY_SAMPLES - self.delay) % MAX_DELAY_SAMPLES];
        s.head = (slot + 1) % MAX_DELAY_SAMPLES;
        if self.mean == 1.0 && self.decay == 0.0 {
            s.torque = delayed;
            return delayed;
        }
        let mean = delayed + (s.torque - delayed) * self.mean;
        s.torque = delayed + (s.torque - delayed) * self.decay;
        mean
    }

    pub fn load(&self, words: &[Real]) -> Result<MotorState, Error> {
        if words.len() != MAX_DELAY_SAMPLES + 2 {
            return Err(Error::new(Kind::StateLength {
                what: "observer motor state",
                words: words.len(),
                expected: MAX_DELAY_SAMPLES + 2,
                finite: false,
            }));
        }
        let mut s = MotorState::default();
        s.line.copy_from_slice(&words[..MAX_DELAY_SAMPLES]);
        let head = words[MAX_DELAY_SAMPLES];
        if !(head >= 0.0 && (head as usize) < MAX_DELAY_SAMPLES && math::fract(head) == 0.0) {
            return Err("observer motor state: invalid delay-line position".into());
        }
        s.head = head as usize;
        s.torque = words[MAX_DELAY_SAMPLES + 1];
        Ok(s)
    }
}

impl MotorState {
    pub fn save(&self, out: &mut impl Extend<Real>) {
        out.extend(self.line);
        out.extend([self.head as Real, self.torque]);
    }
}

precision!(crate::motor::MotorPath => MotorPath { delay, decay, mean });

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delays_by_whole_samples_and_lags_exactly() {
        let path = MotorPath::new(2e-3, 1e-3, 1e-3).unwrap();
        let mut s = path.initial();
        let out: Vec<f64> = (0..6).map(|_| path.sample(&mut s, 1.0)).collect();
        assert_eq!(&out[..2], &[0.0, 0.0]);
        // Mean of 1 - exp(-t / tau) over the first sample after the delay: 1 - (1 - e^-1).
        assert!((out[2] - (1.0 - (1.0 - (-1.0f64).exp()))).abs() < 1e-15);
        assert!((s.torque - (1.0 - (-4.0f64).exp())).abs() < 1e-15);
        let none = MotorPath::new(0.0, 0.0, 1e-3).unwrap();
        let mut s = none.initial();
        assert_eq!(none.sample(&mut s, 0.7), 0.7);
    }
}
