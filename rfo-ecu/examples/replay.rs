//! The host's side of `validation/ecu.py`: the core through its C API on linux64, on the files
//! ecu/run.c reads on the target (FOLDER/params.bin, FOLDER/inputs.bin; writes
//! FOLDER/outputs.bin, one rfo_outputs per sample). With `--f32` the f32 observer around the
//! f64 design's tables rounded (rfo_init_tables_f32; the paper's observer by rfo_init_f32), the
//! inputs rounded to float: writes
//! FOLDER/outputs-f32.bin, one rfo_outputs_f32 per sample.

use std::path::PathBuf;

use rfo_core::{single, Design, Params};
use rfo_ecu::capi::{
    rfo_init, rfo_init_f32, rfo_init_tables_f32, rfo_step, rfo_step_f32, RfoInputs, RfoInputsF32, RfoObserver,
    RfoObserverF32, RfoOutputs, RfoOutputsF32, RfoTablesF32, RFO_OK, TABLES_F32_MAGIC,
};

fn words(bytes: &[u8]) -> Vec<f64> {
    bytes.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().unwrap())).collect()
}

/// A rotor angle as an f32 base of whole turns and the rest: what ecu/run.c's `split_angle`
/// computes, bit for bit (IEEE doubles, floor; TAU is the double 6.283185307179586).
fn split_angle(phi: f64) -> (f32, f32) {
    const TURN: f64 = std::f64::consts::TAU;
    let base = (TURN * (phi / TURN + 0.5).floor()) as f32;
    (base, (phi - base as f64) as f32)
}

/// The f32 observer over the record: its outputs' bytes.
fn replay_f32(params: &Params, u: &[f64]) -> Vec<u8> {
    let design = Design::new(params).expect("the parameters are refused");
    let mut storage = Box::new(RfoObserverF32::UNINIT);
    let mut message = [0u8; 160];
    let rc = match design.extended() {
        Some(two) => {
            let mut tables = Box::new(RfoTablesF32 {
                magic: TABLES_F32_MAGIC,
                params_hash: params.fingerprint(),
                tables: single::two_mass::Tables::zeros(),
            });
            tables.tables.round_from(&two.tables);
            let tables: &'static RfoTablesF32 = Box::leak(tables);
            // SAFETY: every pointer is to a live value of its type (the C API's contract).
            unsafe { rfo_init_tables_f32(&mut *storage, params, tables, message.as_mut_ptr(), message.len()) }
        }
        // The paper's observer: designed by the library, as on the target.
        // SAFETY: as above.
        None => unsafe { rfo_init_f32(&mut *storage, params, message.as_mut_ptr(), message.len()) },
    };
    assert_eq!(rc, RFO_OK, "the f32 init: {}", String::from_utf8_lossy(&message));
    let mut out = Vec::new();
    for s in u.chunks_exact(7) {
        let f = |x: f64| x as f32;
        let (base, phi) = split_angle(s[2]);
        let inputs = RfoInputsF32 {
            t_em: f(s[0]),
            t_sen: f(s[1]),
            phi_ro: phi,
            omega_ro: f(s[3]),
            v_x: f(s[4]),
            a_y: f(s[5]),
            omega_z: f(s[6]),
            phi_ro_base: base,
        };
        let mut y = RfoOutputsF32::default();
        // SAFETY: as above.
        let rc = unsafe { rfo_step_f32(&mut *storage, &inputs, &mut y) };
        assert!(rc >= 0, "rfo_step_f32: {rc}");
        out.extend_from_slice(&y.le_bytes());
    }
    out
}

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let f32 = args.iter().any(|a| a == "--f32");
    args.retain(|a| a != "--f32");
    let folder = PathBuf::from(args.first().expect("usage: replay [--f32] FOLDER"));
    let params = Params::from_le_bytes(&std::fs::read(folder.join("params.bin")).expect("params.bin"))
        .expect("params.bin is not an rfo_params");
    let u = words(&std::fs::read(folder.join("inputs.bin")).expect("inputs.bin"));
    let n = u[0] as usize;
    assert_eq!(u.len(), 1 + 7 * n, "inputs.bin has the wrong size");
    if f32 {
        std::fs::write(folder.join("outputs-f32.bin"), replay_f32(&params, &u[1..])).expect("outputs-f32.bin");
        return;
    }
    let mut storage = Box::new(RfoObserver::UNINIT);
    let mut message = [0u8; 160];
    // SAFETY: every pointer is to a live value of its type (the C API's contract).
    let rc = unsafe { rfo_init(&mut *storage, &params, message.as_mut_ptr(), message.len()) };
    assert_eq!(rc, RFO_OK, "rfo_init: {}", String::from_utf8_lossy(&message));
    let mut out = Vec::with_capacity(n * std::mem::size_of::<RfoOutputs>());
    for s in u[1..].chunks_exact(7) {
        let inputs =
            RfoInputs { t_em: s[0], t_sen: s[1], phi_ro: s[2], omega_ro: s[3], v_x: s[4], a_y: s[5], omega_z: s[6] };
        let mut y = RfoOutputs::default();
        // SAFETY: as above.
        let rc = unsafe { rfo_step(&mut *storage, &inputs, &mut y) };
        assert!(rc >= 0, "rfo_step: {rc}");
        out.extend_from_slice(&y.le_bytes());
    }
    std::fs::write(folder.join("outputs.bin"), out).expect("outputs.bin");
}
