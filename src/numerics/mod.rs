//! Numerical methods of the plant: a stiff integrator and its LU solver. The Riccati solver and
//! the poles of an error dynamics are the observer's, in its core ([`rfo_core::dare`],
//! [`rfo_core::poles`]).

pub mod lu;
pub mod rosenbrock;
