//! rfo-core: the rack force observers of the seed paper (Fankem, Weiskircher, Mueller, sec. 3) and
//! the extended, learning observer, without std and without allocation.
//!
//! The RackForceObserver FMU wraps this crate (its variables, parameter checks and log messages
//! live there); an ECU links the same code. Every elementary function is libm's
//! ([`math`]), so the host and a microcontroller compute the same bits.
//!
//! * [`friction`]: the friction law of every body (eq. 4, 5);
//! * [`ldo`]: the paper's linear disturbance observer on the 1-mass model (eq. 10-15);
//! * [`two_mass`]: the extended observer on a 2-mass model with friction, gain tables;
//! * [`learn`]: learning the gear (friction level and the load model);
//! * [`grip`]: the front axle's friction utilisation and the road's mu from the rack force;
//! * [`mode`]: the gear's own mode notched out of the extended observer's estimate;
//! * [`monitor`]: the plausibility checks of the inputs and innovations;
//! * [`observer`]: the design from [`Params`] and the per-sample step of both observers;
//! * [`motor`]: the torque path (dead time and lag of the motor);
//! * [`dare`], [`poles`]: the Riccati solver of the gains and the error dynamics' poles.

#![cfg_attr(not(test), no_std)]
// NaN-aware checks: `!(x > 0.0)` also refuses NaN, which `x <= 0.0` would let through.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

#[macro_use]
mod precision;
pub mod dare;
pub mod design;
pub mod error;
pub mod expm;
pub mod friction;
pub mod grip;
pub mod ldo;
pub mod learn;
pub mod math;
pub mod mode;
pub mod monitor;
pub mod motor;
pub mod observer;
pub mod params;
pub mod poles;
pub mod smooth;
pub mod two_mass;

/// The f32 step on the f64 design (see [`precision`]); not in the unit tests, whose expected
/// values are f64's (the f32 step is tested against the f64 one from the integration tests).
#[cfg(not(test))]
// Loading the step's files a second time is the point: one source, two precisions.
#[allow(clippy::duplicate_mod)]
pub mod single;

/// The precision of the per-sample code at the crate's root (the FMU's).
pub type Real = f64;

/// The relative change of a ramp's steps that is rounding, not a change: an angle sampled in
/// this precision jitters by a few of its last bits ([`monitor`]'s frozen-speed check).
pub const RAMP_ROUNDING: Real = 1e-9;

pub use error::Error;
pub use observer::{Design, Estimate, Inputs, Observer, Outputs};
pub use params::{GripParams, Params, G, P};
pub use precision::{Elementary, ToPrecision};
