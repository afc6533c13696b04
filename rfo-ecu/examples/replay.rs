//! The host's side of `validation/ecu.py`: the core through its C API on linux64, on the files
//! ecu/run.c reads on the target (FOLDER/params.bin, FOLDER/inputs.bin; writes
//! FOLDER/outputs.bin, one rfo_outputs per sample).

use std::path::PathBuf;

use rfo_core::Params;
use rfo_ecu::capi::{rfo_init, rfo_step, RfoInputs, RfoObserver, RfoOutputs, RFO_OK};

fn words(bytes: &[u8]) -> Vec<f64> {
    bytes.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().unwrap())).collect()
}

fn main() {
    let folder = PathBuf::from(std::env::args().nth(1).expect("usage: replay FOLDER"));
    let params = Params::from_le_bytes(&std::fs::read(folder.join("params.bin")).expect("params.bin"))
        .expect("params.bin is not an rfo_params");
    let u = words(&std::fs::read(folder.join("inputs.bin")).expect("inputs.bin"));
    let n = u[0] as usize;
    assert_eq!(u.len(), 1 + 7 * n, "inputs.bin has the wrong size");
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
