//! The per-sample code in f32, for an ECU without a double-precision FPU (a Cortex-M4F): the
//! step modules' source compiled a second time with `Real = f32` ([`crate::precision`]). The
//! design is the f64 one ([`crate::design`]) rounded to f32, the same on the host and the
//! target.

/// The precision of this tree's per-sample code.
pub type Real = f32;

/// As [`crate::RAMP_ROUNDING`]: an f32 angle's steps differ by up to two of its last bits,
/// 2.4e-7 of the angle.
pub const RAMP_ROUNDING: Real = 1e-6;

#[path = "friction.rs"]
pub mod friction;
#[path = "grip.rs"]
pub mod grip;
#[path = "ldo.rs"]
pub mod ldo;
#[path = "learn.rs"]
pub mod learn;
#[path = "math.rs"]
pub mod math;
#[path = "mode.rs"]
pub mod mode;
#[path = "monitor.rs"]
pub mod monitor;
#[path = "motor.rs"]
pub mod motor;
#[path = "observer.rs"]
pub mod observer;
#[path = "smooth.rs"]
pub mod smooth;
#[path = "two_mass.rs"]
pub mod two_mass;

pub use observer::{Design, Estimate, Inputs, Observer, Outputs};

use core::borrow::Borrow;

use crate::{Error, Params};

impl Observer {
    /// The f64 design of `params` ([`crate::Design::new`]) rounded to f32, its tables owned.
    pub fn new(params: &Params) -> Result<Observer, Error> {
        let d = crate::Design::new(params)?;
        let mut o = Observer::empty_with(two_mass::Tables::zeros());
        if let Some(t) = d.extended() {
            o.design.two.tables.round_from(&t.tables);
        }
        o.round_from(&d);
        Ok(o)
    }
}

impl<T: Borrow<two_mass::Tables>> Observer<T> {
    /// The observer for `params` around the f32 gain tables it holds (computed on the host from
    /// the f64 design, [`two_mass::Tables::round_from`], kept in an ECU's flash), its state
    /// reset: the small parts are designed in f64 ([`crate::Design::configure_around_tables`])
    /// and rounded.
    pub fn configure_around_tables(&mut self, params: &Params) -> Result<(), Error> {
        let mut d = crate::Design::empty_with(());
        d.configure_around_tables(params)?;
        self.round_from(&d);
        Ok(())
    }

    /// The paper's observer (`observer_model` 1, no gain tables) for `params`, designed in f64
    /// ([`crate::Design::configure_paper`]) and rounded; the tables this observer holds are not
    /// used.
    pub fn configure_paper(&mut self, params: &Params) -> Result<(), Error> {
        let mut d = crate::Design::empty_with(());
        d.configure_paper(params)?;
        self.round_from(&d);
        Ok(())
    }
}
