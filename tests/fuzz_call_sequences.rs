//! A proptest state machine: random FMI call sequences with random arguments (NaN, infinities,
//! unknown value references, absurd parameters, truncated and flipped state buffers) against both
//! packaged FMUs through the C ABI. Invariants: no crash, every status is one of fmi2Status, and
//! every value that fmi2GetReal answers OK for is finite.
//!
//! `make test` runs a short deterministic form (fixed seed, 200 sequences). The long run:
//! `FUZZ_SECONDS=600 FUZZ_CASES=20000 cargo test --release --test fuzz_call_sequences -- --nocapture`.

mod host;

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

use host::*;

#[derive(Clone, Debug)]
enum Call {
    Setup(f64),
    Enter,
    Exit,
    Step(f64),
    StepAt(f64, f64),
    SetReal(u32, f64),
    SetInteger(u32, i32),
    SetBoolean(u32, i32),
    GetReal(u32),
    GetState,
    SetState(usize),
    FreeState(usize),
    RoundTrip { truncate: usize, flip: Option<usize> },
    Reset,
    Terminate,
    Debug(bool),
}

fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -10.0..10.0f64,
        1 => Just(0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(-1e300),
        1 => Just(1e300),
        1 => Just(1e-300),
        1 => -1e6..1e6f64,
    ]
}

fn vr() -> impl Strategy<Value = u32> {
    prop_oneof![8 => 0..70u32, 1 => Just(u32::MAX), 1 => 70..1000u32]
}

fn step() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => Just(1e-3),
        2 => 1e-5..2e-2f64,
        1 => Just(0.0),
        1 => Just(-1e-3),
        1 => Just(f64::NAN),
        1 => Just(5.0),
    ]
}

fn call() -> impl Strategy<Value = Call> {
    prop_oneof![
        1 => value().prop_map(Call::Setup),
        2 => Just(Call::Enter),
        2 => Just(Call::Exit),
        8 => step().prop_map(Call::Step),
        1 => (value(), step()).prop_map(|(t, h)| Call::StepAt(t, h)),
        6 => (vr(), value()).prop_map(|(v, x)| Call::SetReal(v, x)),
        1 => (vr(), -3..8i32).prop_map(|(v, x)| Call::SetInteger(v, x)),
        1 => (vr(), -1..3i32).prop_map(|(v, x)| Call::SetBoolean(v, x)),
        3 => vr().prop_map(Call::GetReal),
        1 => Just(Call::GetState),
        1 => (0..4usize).prop_map(Call::SetState),
        1 => (0..4usize).prop_map(Call::FreeState),
        1 => (0..64usize, proptest::option::of(0..400usize)).prop_map(|(truncate, flip)| Call::RoundTrip { truncate, flip }),
        1 => Just(Call::Reset),
        1 => Just(Call::Terminate),
        1 => any::<bool>().prop_map(Call::Debug),
    ]
}

fn valid(s: Status) -> bool {
    (0..=4).contains(&s)
}

fn play(fmu: &Fmu, guid: &str, calls: &[Call]) -> Result<(), TestCaseError> {
    let i = fmu.instantiate(guid);
    let mut time = 0.0;
    let mut states: Vec<*mut std::ffi::c_void> = Vec::new();
    type DebugLogging = unsafe extern "C" fn(Component, i32, usize, *const *const std::ffi::c_char) -> Status;
    let debug: libloading::Symbol<DebugLogging> = fmu.symbol("fmi2SetDebugLogging").unwrap();
    for c in calls {
        let status = match c {
            Call::Setup(t) => i.setup(*t),
            Call::Enter => i.enter_init(),
            Call::Exit => i.exit_init(),
            Call::Step(h) => {
                let s = i.do_step(time, *h);
                if s == OK {
                    time += h;
                }
                s
            }
            Call::StepAt(t, h) => {
                let s = i.do_step(*t, *h);
                if s == OK {
                    time = t + h;
                }
                s
            }
            Call::SetReal(v, x) => i.set_real(&[*v], &[*x]),
            Call::SetInteger(v, x) => i.set_integer(&[*v], &[*x]),
            Call::SetBoolean(v, x) => i.set_boolean(&[*v], &[*x]),
            Call::GetReal(v) => {
                let (s, y) = i.get_real(&[*v]);
                prop_assert!(s != OK || y[0].is_finite(), "GetReal({v}) OK with {}", y[0]);
                s
            }
            Call::GetState => {
                let (s, st) = i.get_state();
                if s == OK {
                    states.push(st);
                }
                s
            }
            Call::SetState(k) => match states.get(*k) {
                Some(st) => i.set_state(*st),
                None => i.set_state(std::ptr::null_mut()),
            },
            Call::FreeState(k) => {
                if *k < states.len() {
                    let st = states.remove(*k);
                    i.free_state(st)
                } else {
                    i.free_state(std::ptr::null_mut())
                }
            }
            Call::RoundTrip { truncate, flip } => match states.last() {
                Some(st) => {
                    let mut bytes = i.serialize(*st);
                    let keep = bytes.len().saturating_sub(*truncate);
                    bytes.truncate(keep);
                    if let Some(f) = flip {
                        if let Some(b) = bytes.get_mut(*f) {
                            *b ^= 0x5a;
                        }
                    }
                    let (s, copy) = i.deserialize(&bytes);
                    if s == OK {
                        states.push(copy);
                    }
                    s
                }
                None => OK,
            },
            Call::Reset => {
                let s = i.reset();
                time = 0.0;
                s
            }
            Call::Terminate => i.terminate(),
            Call::Debug(on) => unsafe { debug(i.c, *on as i32, 0, std::ptr::null()) },
        };
        prop_assert!(valid(status), "{c:?} returned {status}");
        if matches!(c, Call::Setup(_) | Call::Reset) && status == OK {
            time = match c {
                Call::Setup(t) => *t,
                _ => 0.0,
            };
        }
        prop_assert!(status != FATAL, "{c:?} gave fatal: {}", i.last_message());
    }
    for st in states {
        i.free_state(st);
    }
    Ok(())
}

#[test]
fn random_call_sequences_never_crash_or_answer_garbage() {
    // FUZZ_CASES sequences per round (default 200); FUZZ_SECONDS > 0 repeats rounds with new
    // seeds until that much time has passed (the long run), otherwise one round, seed fixed.
    let cases: u32 = std::env::var("FUZZ_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(200);
    let seconds: f64 = std::env::var("FUZZ_SECONDS").ok().and_then(|v| v.parse().ok()).unwrap_or(0.0);
    let fmus = [(Fmu::load("EpsPlant"), EPS_PLANT_GUID), (Fmu::load("RackForceObserver"), OBSERVER_GUID)];
    let strategy = (0..2usize, proptest::collection::vec(call(), 1..60));
    let started = std::time::Instant::now();
    let played = std::cell::Cell::new(0u64);
    let calls_made = std::cell::Cell::new(0u64);
    let mut round = 0u64;
    loop {
        let config = Config { cases, failure_persistence: None, ..Config::default() };
        let mut seed = [42u8; 32];
        seed[..8].copy_from_slice(&round.to_le_bytes());
        let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &seed);
        let mut runner = TestRunner::new_with_rng(config, rng);
        let result = runner.run(&strategy, |(which, calls)| {
            played.set(played.get() + 1);
            calls_made.set(calls_made.get() + calls.len() as u64);
            let (fmu, guid) = &fmus[which];
            play(fmu, guid, &calls)
        });
        result.unwrap();
        round += 1;
        if started.elapsed().as_secs_f64() >= seconds {
            break;
        }
    }
    println!(
        "fuzz: {} sequences, {} calls in {:.1} s, {round} round(s)",
        played.get(),
        calls_made.get(),
        started.elapsed().as_secs_f64()
    );
}
