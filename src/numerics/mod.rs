//! Numerical methods shared by the models: a stiff integrator, a Riccati solver, the poles of
//! an error dynamics.

pub mod dare;
pub mod lu;
pub mod poles;
pub mod rosenbrock;
