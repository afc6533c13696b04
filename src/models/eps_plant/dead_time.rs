//! The motor's exact dead time T_t (eq. 2e): T_em,r(t - T_t) for a reference that the master
//! holds constant over each communication step.
//!
//! Every step's reference is recorded with its start time; the delayed signal changes exactly at
//! record time + T_t, also inside a step and for T_t not a multiple of the step. Records equal to
//! the one before are merged. The buffer is allocated once at initialisation.

use std::collections::VecDeque;

/// Records kept at most: a communication step of T_t / CAPACITY or longer always fits.
pub const CAPACITY: usize = 1 << 14;

#[derive(Clone, Debug)]
pub struct DeadTime {
    delay: f64,
    /// (time the value was applied, value), oldest first. The front is the record in force.
    records: VecDeque<(f64, f64)>,
}

fn eps(t: f64) -> f64 {
    1e-12 * t.abs().max(1.0)
}

impl DeadTime {
    pub fn new(delay: f64) -> Self {
        DeadTime { delay, records: VecDeque::with_capacity(CAPACITY) }
    }

    /// Records that `value` is applied from time `t` on.
    pub fn push(&mut self, t: f64, value: f64) -> Result<(), String> {
        if self.records.back().is_some_and(|r| r.1 == value) {
            return Ok(());
        }
        if self.records.len() == CAPACITY {
            return Err(format!(
                "the dead-time buffer holds {CAPACITY} changes of T_em_ref within T_t = {} s: the communication step is too small for this dead time",
                self.delay
            ));
        }
        self.records.push_back((t, value));
        Ok(())
    }

    /// The delayed value in force at time `s` (0 before the first record takes effect).
    pub fn value_at(&self, s: f64) -> f64 {
        self.records.iter().take_while(|r| r.0 + self.delay <= s + eps(s)).last().map_or(0.0, |r| r.1)
    }

    /// The first time after `s` at which the delayed value changes.
    pub fn next_change_after(&self, s: f64) -> Option<f64> {
        self.records.iter().map(|r| r.0 + self.delay).find(|b| *b > s + eps(s))
    }

    /// Drops records that no longer matter at time `s` and later.
    pub fn prune(&mut self, s: f64) {
        while self.records.len() >= 2 && self.records[1].0 + self.delay <= s + eps(s) {
            self.records.pop_front();
        }
    }

    pub fn save(&self, out: &mut Vec<f64>) {
        out.push(self.records.len() as f64);
        for (t, v) in &self.records {
            out.extend([*t, *v]);
        }
    }

    pub fn load(&mut self, data: &[f64]) -> Result<usize, String> {
        let n = *data.first().ok_or("dead-time state missing")? as usize;
        if n > CAPACITY || data.len() < 1 + 2 * n {
            return Err("dead-time state truncated or too long".into());
        }
        self.records.clear();
        for i in 0..n {
            self.records.push_back((data[1 + 2 * i], data[2 + 2 * i]));
        }
        Ok(1 + 2 * n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delay_inside_a_step() {
        let mut d = DeadTime::new(1.5e-3);
        d.push(0.0, 0.0).unwrap();
        d.push(1e-3, 2.0).unwrap();
        assert_eq!(d.value_at(2.4e-3), 0.0);
        assert_eq!(d.next_change_after(2.0e-3), Some(1e-3 + 1.5e-3));
        assert_eq!(d.value_at(2.5e-3), 2.0);
        d.prune(3e-3);
        assert_eq!(d.records.len(), 1);
        assert_eq!(d.value_at(3e-3), 2.0);
    }

    #[test]
    fn zero_delay_is_immediate_and_equal_values_merge() {
        let mut d = DeadTime::new(0.0);
        for k in 0..10 {
            d.push(k as f64 * 1e-3, 1.0).unwrap();
        }
        assert_eq!(d.records.len(), 1);
        assert_eq!(d.value_at(0.0), 1.0);
    }
}
