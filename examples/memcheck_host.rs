//! A C-ABI host for valgrind (`make memcheck`): a coupled plant-observer run on the bench
//! spring, then instantiate/initialise/step/state/free cycles of each FMU, FMI 2.0 and FMI 3.0
//! (with Event Mode), and of EpsPlant as Model Exchange: `MEMCHECK_CYCLES` of each (default
//! 1,000; `make test` runs 50, where a leak of one cycle shows as well). valgrind memcheck must
//! find no error and no leak.

#[path = "../tests/host/mod.rs"]
mod host;

use eps_fmu::models::eps_plant::variables::V as P;
use eps_fmu::models::rack_force_observer::variables::V as O;
use host::*;

fn coupled_run(plant_fmu: &Fmu, observer_fmu: &Fmu, seconds: f64) -> f64 {
    let plant = plant_fmu.instantiate(EPS_PLANT_GUID);
    let observer = observer_fmu.instantiate(OBSERVER_GUID);
    plant.initialize();
    observer.initialize();
    let h = 1e-3;
    let outputs = [P::x_r as u32, P::v_r as u32, P::T_sen as u32, P::phi_ro as u32, P::omega_ro as u32];
    let mut worst: f64 = 0.0;
    for k in 0..(seconds / h) as usize {
        let t = k as f64 * h;
        let (_, y) = plant.get_real(&outputs);
        let f_r = 9.0e4 * y[0] + 2.9e3 * y[1];
        let t_em = 0.4 * (2.0 * std::f64::consts::PI * 1.5 * t).sin();
        assert_eq!(plant.set_real(&[P::T_em_ref as u32, P::F_r as u32], &[t_em, f_r]), OK);
        assert_eq!(
            observer.set_real(
                &[O::T_em as u32, O::T_sen as u32, O::phi_ro as u32, O::omega_ro as u32],
                &[t_em, y[2], y[3], y[4]]
            ),
            OK
        );
        assert_eq!(observer.do_step(t, h), OK);
        assert_eq!(plant.do_step(t, h), OK);
        if t > 0.2 {
            worst = worst.max((observer.real(O::F_r_est as u32) - f_r).abs());
        }
    }
    worst
}

fn cycles(fmu: &Fmu, guid: &str, n: usize) {
    for k in 0..n {
        let i = fmu.instantiate(guid);
        i.initialize();
        for s in 0..5 {
            assert_eq!(i.do_step(s as f64 * 1e-3, 1e-3), OK);
        }
        i.state_round_trip();
        if k % 100 == 0 {
            assert_eq!(i.set_real(&[9999], &[1.0]), ERROR); // an error path too
        }
        assert_eq!(i.terminate(), OK);
    }
}

/// The FMI 3.0 FMUs' cycles: Event Mode, steps, state, an error path and a refused instantiation.
fn cycles3(fmu: &fmi3::Fmu3, token: &str, n: usize) {
    for k in 0..n {
        let i = fmu.instantiate(token, k % 2 == 0);
        i.initialize();
        if k % 2 == 0 {
            assert_eq!(i.update_discrete_states().0, OK);
            assert_eq!(i.simple("fmi3EnterStepMode"), OK);
        }
        for s in 0..5 {
            assert_eq!(i.do_step(s as f64 * 1e-3, 1e-3).0, OK);
        }
        i.state_round_trip();
        if k % 100 == 0 {
            assert_eq!(i.set_float64(&[9999], &[1.0]), ERROR);
            assert!(fmu.instantiate_with("bad", "{no}", false, &[], true).0.is_none());
        }
        assert_eq!(i.simple("fmi3Terminate"), OK);
    }
}

/// EpsPlant as FMI 2.0 Model Exchange: events, a few explicit Euler steps through the Model
/// Exchange functions, a state round trip, an error path.
fn cycles_me(fmu: &Fmu, n: usize) {
    type Arr = unsafe extern "C" fn(Component, *mut f64, usize) -> Status;
    let sym = |name: &str| -> libloading::Symbol<'_, Arr> { fmu.symbol(name).unwrap() };
    let call0 = |i: &Instance, name: &str| {
        let f: libloading::Symbol<unsafe extern "C" fn(Component) -> Status> = fmu.symbol(name).unwrap();
        unsafe { f(i.c) }
    };
    let set_time: libloading::Symbol<unsafe extern "C" fn(Component, f64) -> Status> =
        fmu.symbol("fmi2SetTime").unwrap();
    let update: libloading::Symbol<unsafe extern "C" fn(Component, *mut [f64; 4]) -> Status> =
        fmu.symbol("fmi2NewDiscreteStates").unwrap();
    let done: libloading::Symbol<unsafe extern "C" fn(Component, i32, *mut i32, *mut i32) -> Status> =
        fmu.symbol("fmi2CompletedIntegratorStep").unwrap();
    for k in 0..n {
        let (i, _) = fmu.instantiate_with("me", 0, EPS_PLANT_GUID, None);
        let i = i.expect("Model Exchange instance");
        assert_eq!(i.setup(0.0), OK);
        assert_eq!(i.enter_init(), OK);
        assert_eq!(i.exit_init(), OK);
        let mut info = [0.0f64; 4];
        assert_eq!(unsafe { update(i.c, &mut info) }, OK);
        assert_eq!(call0(&i, "fmi2EnterContinuousTimeMode"), OK);
        let (mut x, mut dx) = ([0.0; 11], [0.0; 11]);
        for s in 0..5 {
            assert_eq!(i.set_real(&[P::T_em_ref as u32], &[s as f64]), OK);
            assert_eq!(unsafe { sym("fmi2GetContinuousStates")(i.c, x.as_mut_ptr(), 11) }, OK);
            assert_eq!(unsafe { sym("fmi2GetDerivatives")(i.c, dx.as_mut_ptr(), 11) }, OK);
            for (x, d) in x.iter_mut().zip(&dx) {
                *x += 1e-5 * d;
            }
            assert_eq!(unsafe { set_time(i.c, (s + 1) as f64 * 1e-5) }, OK);
            let set: libloading::Symbol<unsafe extern "C" fn(Component, *const f64, usize) -> Status> =
                fmu.symbol("fmi2SetContinuousStates").unwrap();
            assert_eq!(unsafe { set(i.c, x.as_ptr(), 11) }, OK);
            let (mut a, mut b) = (0, 0);
            assert_eq!(unsafe { done(i.c, 1, &mut a, &mut b) }, OK);
            assert_eq!(call0(&i, "fmi2EnterEventMode"), OK);
            assert_eq!(unsafe { update(i.c, &mut info) }, OK);
            assert_eq!(call0(&i, "fmi2EnterContinuousTimeMode"), OK);
        }
        i.state_round_trip();
        if k % 100 == 0 {
            assert_eq!(unsafe { sym("fmi2GetDerivatives")(i.c, dx.as_mut_ptr(), 3) }, ERROR);
        }
        assert_eq!(i.terminate(), OK);
    }
}

fn main() {
    let n = match std::env::var("MEMCHECK_CYCLES") {
        Ok(text) => text.parse().unwrap_or_else(|_| panic!("MEMCHECK_CYCLES={text:?} is not a count")),
        Err(_) => 1000,
    };
    let plant = Fmu::load("EpsPlant");
    let observer = Fmu::load("RackForceObserver");
    let worst = coupled_run(&plant, &observer, 2.0);
    println!("coupled run: 2 s, largest |F_r_est - F_r| {worst:.1} N");
    cycles(&plant, EPS_PLANT_GUID, n);
    cycles(&observer, OBSERVER_GUID, n);
    println!("{n} instantiate/free cycles of each FMU done");
    cycles3(&fmi3::Fmu3::load("EpsPlant"), EPS_PLANT_GUID, n);
    cycles3(&fmi3::Fmu3::load("RackForceObserver"), OBSERVER_GUID, n);
    println!("{n} instantiate/free cycles of each FMI 3.0 FMU done");
    cycles_me(&plant, n);
    println!("{n} Model Exchange cycles of EpsPlant done");
}
