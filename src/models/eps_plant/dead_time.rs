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

/// Model Exchange: the dead time over the importer's own steps. The reference is recorded at
/// each point where the importer's solution is final (initialisation, completed integrator
/// steps, the start and the end of each event) and read back at t - T_t by linear interpolation
/// between records. Two records at one time are a jump (an input changed at an event); the
/// delayed jump is a time event at record time + T_t, announced to the importer, and takes
/// effect there once the event is handled (left-continuous before, right-continuous after), so
/// an input that the importer holds between events is delayed exactly, as in Co-Simulation.
/// Before the first record takes effect the delayed reference is 0, as in Co-Simulation.
#[derive(Clone, Debug)]
pub struct DelayLine {
    delay: f64,
    /// (time, value), in time order.
    records: VecDeque<(f64, f64)>,
    /// Delayed jumps at or before this time have taken effect (the last event's time).
    applied_until: f64,
}

/// Records a delay line holds within T_t; more within one dead time is refused.
pub const LINE_CAPACITY: usize = 1 << 12;

impl DelayLine {
    /// Allocates the buffer (at initialisation, not while stepping).
    pub fn new(delay: f64) -> Self {
        DelayLine { delay, records: VecDeque::with_capacity(LINE_CAPACITY), applied_until: f64::NEG_INFINITY }
    }

    /// Records `value` as the reference at time `t`. A first record is preceded by the 0 in
    /// force before it. Records after `t` (a rolled-back importer) are dropped first.
    pub fn record(&mut self, t: f64, value: f64) -> Result<(), String> {
        while self.records.back().is_some_and(|r| r.0 > t + eps(t)) {
            self.records.pop_back();
        }
        if self.records.is_empty() {
            self.records.push_back((t, 0.0));
        }
        self.prune(t);
        if self.records.len() >= LINE_CAPACITY {
            return Err(format!(
                "the dead-time history holds {LINE_CAPACITY} points within T_t = {} s: the importer's steps are too small for this dead time",
                self.delay
            ));
        }
        // Three equal values in a row: the middle one adds nothing to the interpolation.
        let n = self.records.len();
        if n >= 2 && self.records[n - 1].1 == value && self.records[n - 2].1 == value {
            self.records[n - 1].0 = t;
        } else {
            self.records.push_back((t, value));
        }
        Ok(())
    }

    /// Drops records that no longer matter at time `t` and later (one record at or before
    /// t - T_t stays, for the interpolation).
    fn prune(&mut self, t: f64) {
        let tau = t - self.delay;
        while self.records.len() >= 3 && self.records[1].0 < tau - eps(tau) && self.records[2].0 <= tau {
            self.records.pop_front();
        }
    }

    /// The delayed reference at time `s`, where the importer's current reference is `now` (not
    /// recorded yet: it is when the importer completes its step). Past the last record the
    /// reference is interpolated towards `now`, so a dead time shorter than the importer's step,
    /// or none, sees the current input.
    pub fn value_at(&self, s: f64, now: f64) -> f64 {
        let tau = s - self.delay;
        let r = &self.records;
        if let Some(&(last_t, last_v)) = r.back() {
            if tau > last_t + eps(tau) {
                return if s - last_t <= eps(s) {
                    now
                } else {
                    last_v + (now - last_v) * ((tau - last_t) / (s - last_t))
                };
            }
        }
        // First record later than tau (or at tau, for a jump not yet in effect).
        let applied = s <= self.applied_until + eps(s);
        let j = r.partition_point(|x| x.0 < tau - eps(tau) || ((x.0 - tau).abs() <= eps(tau) && applied));
        if j == 0 {
            return 0.0;
        }
        let a = r[j - 1];
        match r.get(j) {
            None => a.1,
            Some(&b) if b.0 - a.0 <= eps(b.0) => a.1,
            Some(&b) => {
                let w = ((tau - a.0) / (b.0 - a.0)).clamp(0.0, 1.0);
                a.1 + (b.1 - a.1) * w
            }
        }
    }

    /// d value_at(s, now) / d now: the weight of the current reference in the delayed one.
    pub fn weight_of_now(&self, s: f64) -> f64 {
        let tau = s - self.delay;
        match self.records.back() {
            Some(&(last_t, _)) if tau > last_t + eps(tau) => {
                if s - last_t <= eps(s) {
                    1.0
                } else {
                    (tau - last_t) / (s - last_t)
                }
            }
            Some(_) => 0.0,
            None => 1.0,
        }
    }

    /// The first delayed jump after time `s`: the importer's next time event.
    pub fn next_jump_after(&self, s: f64) -> Option<f64> {
        self.records
            .iter()
            .zip(self.records.iter().skip(1))
            .filter(|(a, b)| (b.0 - a.0).abs() <= eps(b.0) && a.1 != b.1)
            .map(|(a, _)| a.0 + self.delay)
            .find(|t| *t > s + eps(s))
    }

    /// An event at `t`: delayed jumps due at `t` take effect.
    pub fn apply_through(&mut self, t: f64) {
        self.applied_until = t;
    }

    pub fn save(&self, out: &mut Vec<f64>) {
        out.extend([self.applied_until, self.records.len() as f64]);
        for (t, v) in &self.records {
            out.extend([*t, *v]);
        }
    }

    pub fn load(&mut self, data: &[f64]) -> Result<usize, String> {
        if data.len() < 2 {
            return Err("dead-time history missing".into());
        }
        let n = data[1] as usize;
        if n > LINE_CAPACITY || data.len() < 2 + 2 * n {
            return Err("dead-time history truncated or too long".into());
        }
        self.applied_until = data[0];
        self.records.clear();
        for i in 0..n {
            self.records.push_back((data[2 + 2 * i], data[3 + 2 * i]));
        }
        Ok(2 + 2 * n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    impl DelayLine {
        /// The tests' importer keeps its last recorded reference.
        fn value_at_(&self, s: f64) -> f64 {
            self.value_at(s, self.records.back().map_or(0.0, |r| r.1))
        }
    }

    #[test]
    fn without_dead_time_the_current_reference_acts_at_once() {
        let mut d = DelayLine::new(0.0);
        d.record(0.0, 1.0).unwrap();
        d.apply_through(0.0);
        assert_eq!(d.value_at(1e-3, 5.0), 5.0, "the reference set for this step, before it is recorded");
        let mut d = DelayLine::new(0.5e-3);
        d.record(0.0, 1.0).unwrap();
        d.apply_through(0.0);
        // A dead time shorter than the importer's step: between the last record and now.
        assert!((d.value_at(1e-3, 3.0) - 2.0).abs() < 1e-12);
    }

    #[test]
    fn a_held_input_is_delayed_exactly_with_its_jump_as_a_time_event() {
        let mut d = DelayLine::new(1.5e-3);
        d.record(0.0, 2.0).unwrap(); // initialisation: 0 before, 2 from t = 0
        d.apply_through(0.0);
        for k in 1..=4 {
            d.record(k as f64 * 2.5e-4, 2.0).unwrap(); // completed steps, input held
        }
        assert_eq!(d.value_at_(1.0e-3), 0.0, "before T_t the delayed reference is 0");
        assert_eq!(d.next_jump_after(0.0), Some(1.5e-3));
        assert_eq!(d.value_at_(1.5e-3), 0.0, "left-continuous until the event is handled");
        d.apply_through(1.5e-3);
        assert_eq!(d.value_at_(1.5e-3), 2.0);
        // An input event at 1 ms: recorded before and after.
        d.record(1.0e-3, 2.0).unwrap();
        d.record(1.0e-3, -1.0).unwrap();
        d.record(1.8e-3, -1.0).unwrap();
        assert_eq!(d.value_at_(2.4e-3), 2.0);
        assert_eq!(d.next_jump_after(1.6e-3), Some(2.5e-3));
        assert_eq!(d.value_at_(2.5e-3), 2.0);
        d.apply_through(2.5e-3);
        assert_eq!(d.value_at_(2.5e-3), -1.0);
        assert_eq!(d.value_at_(3.0e-3), -1.0);
    }

    #[test]
    fn a_changing_input_is_interpolated_and_history_stays_bounded() {
        let mut d = DelayLine::new(1e-3);
        d.record(0.0, 0.0).unwrap();
        for k in 1..100_000 {
            let t = k as f64 * 1e-5;
            d.record(t, t).unwrap(); // a ramp
        }
        let s = 0.999995; // after the last record, as the importer asks (older records are pruned)
        assert!((d.value_at_(s) - (s - 1e-3)).abs() < 1e-12, "{}", d.value_at_(s));
        assert!(d.records.len() < 200, "{} records kept", d.records.len());
        // A rolled-back importer: later records are dropped.
        d.record(0.5, 7.0).unwrap();
        assert!(d.records.iter().all(|r| r.0 <= 0.5), "{:?}", d.records);
        assert_eq!(d.records.back(), Some(&(0.5, 7.0)));
    }

    #[test]
    fn a_held_input_keeps_three_records_and_a_repeated_record_adds_none() {
        let mut d = DelayLine::new(10.0); // nothing is old enough to be pruned
        d.record(0.0, 1.5).unwrap();
        for k in 1..10_000 {
            d.record(k as f64 * 1e-4, 1.5).unwrap();
        }
        // 0 before the start, the jump to 1.5, and the latest time the value still held.
        assert_eq!(d.records.len(), 3, "{:?}", d.records);
        assert_eq!(d.records[2], (9999.0 * 1e-4, 1.5));
        d.record(9999.0 * 1e-4, 1.5).unwrap();
        assert_eq!(d.records.len(), 3, "a repeated record adds nothing");
        d.record(9999.0 * 1e-4, -2.0).unwrap();
        assert_eq!(d.records.len(), 4, "a change at the same time is a jump");
    }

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
