//! The linear disturbance observer of sec. 3.3 on the compensated 1-mass model (eq. 9b-15),
//! discretised exactly (zero-order hold) at the sample period, with its gain from LQE: its
//! per-sample step here, its design in [`crate::design`].

use super::Real;

use nalgebra::{Matrix2x3, Matrix3, Matrix3x2, Vector3};

/// Continuous model of eq. 13 with the state x = [phi_4, omega_4, F_r]:
/// phi' = omega, J omega' = u - b omega - F_r / i_APA, F_r' = 0 (eq. 12).
#[derive(Clone, Copy, Debug, Default)]
pub struct OneMass {
    /// J_1m, kg m^2 (eq. 8a)
    pub inertia: Real,
    /// b_1m, N m s/rad
    pub damping: Real,
    /// i_APA, rad/m
    pub i_apa: Real,
}

/// Measurement model: angle and speed, or angle only.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Sensors {
    #[default]
    AngleAndSpeed,
    AngleOnly,
}

/// The observer's matrices and gain. The gain has two columns; with the angle only the speed
/// column is zero.
#[derive(Clone, Copy, Debug, Default)]
pub struct Ldo {
    pub ad: Matrix3<Real>,
    pub bd: Vector3<Real>,
    /// Filter (measurement-update) gain, columns: angle, speed.
    pub gain: Matrix3x2<Real>,
    pub sensors: Sensors,
    /// The inverse of the innovation covariance S = C P C' + R of the design (angle only: its
    /// speed row and column 0), for the normalised innovation squared.
    pub s_inv: nalgebra::Matrix2<Real>,
}

/// LQE weights: standard deviations of process noise per sample and of measurement noise.
#[derive(Clone, Copy, Debug)]
pub struct Weights {
    pub process: Vector3<Real>,
    pub measurement: [Real; 2],
}

impl Ldo {
    /// Measurement matrix as 2 x 3 (the speed row is zero with the angle only).
    pub fn c(&self) -> Matrix2x3<Real> {
        let speed = if self.sensors == Sensors::AngleAndSpeed { 1.0 } else { 0.0 };
        Matrix2x3::new(1.0, 0.0, 0.0, 0.0, speed, 0.0)
    }

    /// The innovation of the measurements y against the prediction x.
    fn innovation(&self, x: &Vector3<Real>, y: [Real; 2]) -> nalgebra::Vector2<Real> {
        let speed = if self.sensors == Sensors::AngleAndSpeed { y[1] - x[1] } else { 0.0 };
        nalgebra::Vector2::new(y[0] - x[0], speed)
    }

    /// The normalised innovation squared nu' S^-1 nu of the measurements y against the
    /// prediction x (the monitor's innovation check).
    pub fn nis(&self, x: &Vector3<Real>, y: [Real; 2]) -> Real {
        let nu = self.innovation(x, y);
        nu.dot(&(self.s_inv * nu))
    }

    /// One sample: measurement update with y, then time update with u (eq. 15 in discrete form).
    /// `x` is the prediction for this sample on entry and for the next sample on return.
    pub fn sample(&self, x: &mut Vector3<Real>, y: [Real; 2], u: Real) {
        let innovation = self.innovation(x, y);
        let filtered = *x + self.gain * innovation;
        *x = self.ad * filtered + self.bd * u;
    }
}

precision!(crate::ldo::OneMass => OneMass { inertia, damping, i_apa });
impl crate::ToPrecision<Sensors> for crate::ldo::Sensors {
    fn to_precision(&self) -> Sensors {
        match self {
            crate::ldo::Sensors::AngleAndSpeed => Sensors::AngleAndSpeed,
            crate::ldo::Sensors::AngleOnly => Sensors::AngleOnly,
        }
    }
}
precision!(crate::ldo::Ldo => Ldo { ad, bd, gain, sensors, s_inv });
