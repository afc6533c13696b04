//! The design of the extended observer ([`crate::two_mass`]): the continuous 2-mass model at each
//! rack-friction slope of the grid, its exact discretisation and the Kalman gains of the gain
//! schedule, in f64 whatever the step's precision.

use core::borrow::Borrow;

use nalgebra::{SMatrix, SVector};

use crate::dare::{filter_gain, solve_filter_dare};
use crate::error::Error;
use crate::expm::expm;
use crate::math;
use crate::poles;
use crate::two_mass::{slope_grid, Physical, Spec, Tables, TwoMass, Weights, INPUTS, N, STICK_SLOPE};

type Ad = SMatrix<f64, N, N>;
type Bd = SMatrix<f64, N, INPUTS>;
type Gain3 = SMatrix<f64, N, 3>;

/// The continuous model of the module doc at a rack-friction slope s: (A, B).
pub(crate) fn continuous(p: &Physical, slope: f64, decay: [f64; 2]) -> (Ad, Bd) {
    let (mm, m2, c, b) = (p.rotor_mass, p.rack_mass, p.stiffness, p.damping);
    let mut a = Ad::zeros();
    a[(0, 1)] = 1.0;
    a[(2, 3)] = 1.0;
    a[(1, 0)] = -c / mm;
    a[(1, 1)] = -b / mm;
    a[(1, 2)] = c / mm;
    a[(1, 3)] = b / mm;
    a[(3, 0)] = c / m2;
    a[(3, 1)] = b / m2;
    a[(3, 2)] = -c / m2;
    a[(3, 3)] = -(b + slope) / m2;
    a[(3, 4)] = -1.0 / m2;
    a[(4, 4)] = -decay[0];
    a[(4, 5)] = 1.0;
    a[(5, 5)] = -decay[1];
    let mut bm = Bd::zeros();
    bm[(1, 0)] = p.i_apa / mm;
    bm[(1, 3)] = -p.i_apa / mm;
    bm[(3, 1)] = p.i_pi / m2;
    bm[(3, 2)] = -1.0 / m2;
    (a, bm)
}

/// Zero-order-hold discretisation over ts by the exponential of the augmented matrix.
pub(crate) fn discretise(a: &Ad, b: &Bd, ts: f64) -> Result<(Ad, Bd), Error> {
    let mut m = SMatrix::<f64, { N + INPUTS }, { N + INPUTS }>::zeros();
    m.fixed_view_mut::<N, N>(0, 0).copy_from(&(a * ts));
    m.fixed_view_mut::<N, INPUTS>(0, N).copy_from(&(b * ts));
    let e = expm(&m).ok_or("the 2-mass model's discretisation is not finite for these parameters")?;
    Ok((e.fixed_view::<N, N>(0, 0).into_owned(), e.fixed_view::<N, INPUTS>(0, N).into_owned()))
}

/// phi_ro = i_APA x_m, omega_ro = i_APA v_m in the design's coordinates [x_m, v_m, x, v, F_r, F_r'].
fn measurement(p: &Physical) -> SMatrix<f64, 2, N> {
    let mut c = SMatrix::<f64, 2, N>::zeros();
    c[(0, 0)] = p.i_apa;
    c[(1, 1)] = p.i_apa;
    c
}

/// T M for the step's coordinates z = T x = [x_m - x, v_m - v, x, v, F_r, F_r'] (the rows of a
/// matrix that maps into the state).
fn rows<const C: usize>(mut m: SMatrix<f64, N, C>) -> SMatrix<f64, N, C> {
    for j in 0..C {
        m[(0, j)] -= m[(2, j)];
        m[(1, j)] -= m[(3, j)];
    }
    m
}

/// M T^-1 (the columns of a matrix that maps from the state): x_m = z_0 + z_2, v_m = z_1 + z_3.
fn columns<const R: usize>(mut m: SMatrix<f64, R, N>) -> SMatrix<f64, R, N> {
    for i in 0..R {
        m[(i, 2)] += m[(i, 0)];
        m[(i, 3)] += m[(i, 1)];
    }
    m
}

impl Tables {
    /// The tables of the 2-mass model `p` at sample period `ts` with weights `w`; with
    /// `load_noise` (learning: the load model's noise in N) also the load model's gains. Entry by
    /// entry into `self`: no copy of the 17 kB on the stack.
    pub fn design_into(&mut self, p: &Physical, ts: f64, w: &Weights, load_noise: Option<f64>) -> Result<(), Error> {
        let grid = slope_grid();
        let c = measurement(p);
        let q = SMatrix::<f64, N, N>::from_diagonal(&SVector::from_fn(|i, _| w.process[i] * w.process[i]));
        let r = SMatrix::<f64, 2, 2>::new(math::powi(w.measurement[0], 2), 0.0, 0.0, math::powi(w.measurement[1], 2));
        let mut c3 = SMatrix::<f64, 3, N>::zeros();
        c3.fixed_view_mut::<2, N>(0, 0).copy_from(&c);
        c3[(2, 4)] = 1.0;
        for (k, s) in grid.iter().enumerate() {
            let (a, b) = continuous(p, *s, w.decay);
            let (a_d, b_d) = discretise(&a, &b, ts)?;
            let mut q = q;
            q[(3, 3)] += math::powi(ts * (s * w.stick_speed).min(p.rack.stiction) / p.rack_mass, 2);
            let pr = solve_filter_dare(&a_d, &c, &q, &r).map_err(|e| e.at_slope(*s, false))?;
            // Designed in [x_m, v_m, x, v, ...], tabulated in the step's coordinates (rows, columns).
            self.gain[k] = rows(filter_gain(&c, &r, &pr).ok_or("C P C' + R is singular")?);
            self.s_inv[k] = (c * pr * c.transpose() + r).try_inverse().ok_or("C P C' + R is singular")?;
            // The load model measures F_r only where the rack sticks (the steering signals tell
            // it from friction everywhere else, better than the load model does).
            match load_noise.filter(|_| *s >= STICK_SLOPE) {
                Some(noise) => {
                    let r3 = SMatrix::<f64, 3, 3>::from_diagonal(&nalgebra::Vector3::new(
                        r[(0, 0)],
                        r[(1, 1)],
                        noise * noise,
                    ));
                    let p3 = solve_filter_dare(&a_d, &c3, &q, &r3).map_err(|e| e.at_slope(*s, true))?;
                    let l3 = filter_gain(&c3, &r3, &p3).ok_or("C P C' + R with the load model is singular")?;
                    // The estimate's DC response to the load measurement: x = (I - A (I - L C))^-1 A L y.
                    let closed = Ad::identity() - a_d * (Ad::identity() - l3 * c3);
                    let dc = closed.try_inverse().ok_or("the filter with the load model has a pole at 1")? * a_d * l3;
                    self.load_share[k] = dc[(4, 2)];
                    self.load_gain[k] = rows(l3);
                }
                None => {
                    self.load_share[k] = 0.0;
                    self.load_gain[k] = Gain3::zeros();
                    self.load_gain[k].fixed_view_mut::<N, 2>(0, 0).copy_from(&self.gain[k]);
                }
            }
            self.ad[k] = columns(rows(a_d));
            self.bd[k] = rows(b_d);
        }
        self.log_slopes = grid.map(math::ln_1p);
        if !self.all_finite() {
            return Err("the 2-mass design is not finite for these parameters and weights".into());
        }
        Ok(())
    }
}

impl TwoMass {
    /// The tabulated design; with learning also the gains with the load model as a third
    /// measurement.
    pub fn design(spec: &Spec, ts: f64) -> Result<TwoMass, Error> {
        let mut t = TwoMass::empty();
        t.design_into(spec, ts)?;
        Ok(t)
    }

    /// [`TwoMass::design`] into `self`, table entry by table entry: no copy of the tables on the
    /// stack (they are 17 kB). On an error `self` is left partly designed; design it again.
    pub fn design_into(&mut self, spec: &Spec, ts: f64) -> Result<(), Error> {
        self.tables.design_into(&spec.phys, ts, &spec.weights, spec.learning.as_ref().map(|l| l.2))?;
        self.set_parts(spec);
        Ok(())
    }
}

impl<T: Borrow<Tables>> TwoMass<T> {
    /// The poles of the predictor A_d - A_d L C at the sliding (slope 0) gain, for the
    /// calculated parameters.
    pub fn sliding_poles(&self, ts: f64) -> [f64; N] {
        let m = self.t().ad[0] - self.t().ad[0] * self.t().gain[0] * self.c;
        poles::frequencies(poles::balance(&m).complex_eigenvalues().as_slice(), ts)
    }
}
