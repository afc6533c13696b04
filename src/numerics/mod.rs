//! Numerical methods shared by the models: a stiff integrator and a Riccati solver.

pub mod dare;
pub mod lu;
pub mod rosenbrock;
