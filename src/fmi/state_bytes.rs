//! The byte format of a serialised FMU state (fmi2SerializeFMUstate), little endian:
//!
//! | field | size |
//! |---|---|
//! | magic `EPSFMUST` | 8 |
//! | format version (u32) | 4 |
//! | GUID length (u32), GUID bytes | 4 + n |
//! | life-cycle state (u8) | 1 |
//! | time, start time, stop time, tolerance (f64; NaN = not given) | 32 |
//! | number of values (u32), values (f64) | 4 + 8 n |
//! | length of the model's state (u32), its f64 words | 4 + 8 n |
//! | FNV-1a 64 checksum of everything before | 8 |
//!
//! Decoding checks each field, so a truncated, corrupted or foreign buffer is refused with a
//! message instead of being applied.

use super::instance::LifeCycle;

pub const MAGIC: &[u8; 8] = b"EPSFMUST";
pub const FORMAT_VERSION: u32 = 1;

/// A decoded or to-be-encoded state.
pub struct Snapshot<'a> {
    pub guid: &'a str,
    pub state: LifeCycle,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub values: &'a [f64],
    pub model: &'a [f64],
}

/// An owned decoded state.
#[derive(Debug)]
pub struct Decoded {
    pub state: LifeCycle,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub values: Vec<f64>,
    pub model: Vec<f64>,
}

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ *b as u64).wrapping_mul(0x0100_0000_01b3))
}

pub fn encode(s: &Snapshot) -> Vec<u8> {
    let mut out = Vec::with_capacity(80 + s.guid.len() + 8 * (s.values.len() + s.model.len()));
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(s.guid.len() as u32).to_le_bytes());
    out.extend_from_slice(s.guid.as_bytes());
    out.push(s.state.to_code());
    for x in [s.time, s.start_time, s.stop_time.unwrap_or(f64::NAN), s.tolerance.unwrap_or(f64::NAN)] {
        out.extend_from_slice(&x.to_le_bytes());
    }
    for words in [s.values, s.model] {
        out.extend_from_slice(&(words.len() as u32).to_le_bytes());
        for x in words {
            out.extend_from_slice(&x.to_le_bytes());
        }
    }
    let sum = fnv1a(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        let end = self.at.checked_add(n).filter(|e| *e <= self.bytes.len()).ok_or_else(|| {
            format!("the buffer ends inside the {what} (at byte {} of {})", self.at, self.bytes.len())
        })?;
        let part = &self.bytes[self.at..end];
        self.at = end;
        Ok(part)
    }

    fn u32(&mut self, what: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4, what)?.try_into().unwrap()))
    }

    fn f64(&mut self, what: &str) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.take(8, what)?.try_into().unwrap()))
    }

    fn words(&mut self, what: &str, limit: usize) -> Result<Vec<f64>, String> {
        let n = self.u32(what)? as usize;
        if n > limit {
            return Err(format!("the {what} claims {n} words, more than the buffer holds"));
        }
        (0..n).map(|_| self.f64(what)).collect()
    }
}

fn optional(x: f64) -> Option<f64> {
    if x.is_nan() {
        None
    } else {
        Some(x)
    }
}

/// Decodes and checks a state for the model with `guid` and `n_values` variables.
pub fn decode(bytes: &[u8], guid: &str, n_values: usize) -> Result<Decoded, String> {
    if bytes.len() < MAGIC.len() + 4 + 8 {
        return Err(format!("{} bytes is too short for a serialized FMU state", bytes.len()));
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    let mut r = Reader { bytes: body, at: 0 };
    if r.take(8, "magic")? != MAGIC {
        return Err("not a serialized state of this FMU (wrong magic bytes)".into());
    }
    let version = r.u32("format version")?;
    if version != FORMAT_VERSION {
        return Err(format!("state format version {version}; this FMU reads version {FORMAT_VERSION}"));
    }
    if fnv1a(body) != u64::from_le_bytes(sum.try_into().unwrap()) {
        return Err("checksum mismatch: the serialized state is truncated or corrupted".into());
    }
    let guid_len = r.u32("GUID length")? as usize;
    let stored_guid = r.take(guid_len, "GUID")?;
    if stored_guid != guid.as_bytes() {
        return Err(format!(
            "the state belongs to another model (GUID {}), not {guid}",
            String::from_utf8_lossy(stored_guid)
        ));
    }
    let code = r.take(1, "life-cycle state")?[0];
    let state = LifeCycle::from_code(code)
        .filter(|s| *s != LifeCycle::Fatal)
        .ok_or_else(|| format!("invalid life-cycle state code {code}"))?;
    let time = r.f64("time")?;
    let start_time = r.f64("start time")?;
    let stop_time = optional(r.f64("stop time")?);
    let tolerance = optional(r.f64("tolerance")?);
    let limit = body.len() / 8;
    let values = r.words("variable values", limit)?;
    if values.len() != n_values {
        return Err(format!("the state holds {} variables; this model has {n_values}", values.len()));
    }
    let model = r.words("model state", limit)?;
    if r.at != body.len() {
        return Err(format!("{} unexpected bytes after the state", body.len() - r.at));
    }
    if !time.is_finite() || !start_time.is_finite() {
        return Err("the stored time is not finite".into());
    }
    Ok(Decoded { state, time, start_time, stop_time, tolerance, values, model })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Vec<u8> {
        encode(&Snapshot {
            guid: "{g}",
            state: LifeCycle::StepComplete,
            time: 0.5,
            start_time: 0.0,
            stop_time: None,
            tolerance: Some(1e-6),
            values: &[1.0, 2.0],
            model: &[3.0],
        })
    }

    #[test]
    fn round_trip() {
        let d = decode(&sample(), "{g}", 2).unwrap();
        assert_eq!(d.values, vec![1.0, 2.0]);
        assert_eq!(d.model, vec![3.0]);
        assert_eq!(d.stop_time, None);
        assert_eq!(d.tolerance, Some(1e-6));
        assert_eq!(d.state, LifeCycle::StepComplete);
    }

    #[test]
    fn every_truncation_is_refused() {
        let b = sample();
        for n in 0..b.len() {
            assert!(decode(&b[..n], "{g}", 2).is_err(), "truncated to {n} bytes was accepted");
        }
    }

    #[test]
    fn foreign_and_corrupt_buffers_are_refused() {
        let b = sample();
        assert!(decode(&b, "{other}", 2).unwrap_err().contains("another model"));
        assert!(decode(&b, "{g}", 3).unwrap_err().contains("variables"));
        let mut c = b.clone();
        c[30] ^= 1;
        assert!(decode(&c, "{g}", 2).unwrap_err().contains("checksum"));
        let mut v = b;
        v[8] = 9;
        assert!(decode(&v, "{g}", 2).unwrap_err().contains("version"));
    }
}
