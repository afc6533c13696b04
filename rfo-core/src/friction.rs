//! Friction of one body: Coulomb, static (Stribeck) and viscous parts (eq. 4 and 5); the law of
//! the plant's bodies and of the observers' friction compensation.

use super::Real;

use super::math;

/// T_f(w) = (T_c + (T_s - T_c) exp(-|w| / w_s)) tanh(2 w / w_96) + b w.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Friction {
    /// T_c or F_c (N m or N)
    pub coulomb: Real,
    /// T_s or F_s, breakaway (N m or N)
    pub stiction: Real,
    /// w_s: speed at which stiction - Coulomb has fallen by 63 % (rad/s or m/s)
    pub stribeck_speed: Real,
    /// w_96: speed at which tanh reaches 96 % (rad/s or m/s)
    pub speed_96: Real,
    /// b: viscous coefficient (N m s/rad or N s/m)
    pub viscous: Real,
}

/// tanh from one `exp` (libm's tanh goes through expm1 and costs twice as much; the friction
/// law runs several times per internal step for every body). Series to x^13 below |x| = 0.1
/// (truncation < 2e-17 relative), 1 - 2/(e^2|x| + 1) above (rounding < 4e-15 relative).
#[inline]
pub fn tanh(x: Real) -> Real {
    let a = x.abs();
    let t = if a < 0.1 {
        let a2 = a * a;
        let tail = 62.0 / 2835.0 + a2 * (-1382.0 / 155925.0 + a2 * (21844.0 / 6081075.0));
        a * (1.0 + a2 * (-1.0 / 3.0 + a2 * (2.0 / 15.0 + a2 * (-17.0 / 315.0 + a2 * tail))))
    } else if a < 20.0 {
        1.0 - 2.0 / (math::exp(2.0 * a) + 1.0)
    } else if a.is_nan() {
        a
    } else {
        1.0
    };
    t.copysign(x)
}

/// The law's two factors that depend on the speed and the body's speeds alone, not on its
/// levels: exp(-|w| / w_s) (0 beyond 40 Stribeck speeds) and tanh(2 w / w_96). One evaluation
/// serves the body at any friction scale (the observers evaluate rack and rotor side at the same
/// speeds scaled and unscaled), with the same bits as [`Friction::eval`].
#[derive(Clone, Copy, Debug)]
pub struct Shape {
    /// w (rad/s or m/s)
    pub speed: Real,
    /// exp(-|w| / w_s), 0 beyond 40 w_s
    pub decay: Real,
    /// tanh(2 w / w_96)
    pub tanh: Real,
}

impl Friction {
    /// Friction torque or force at speed `w` and its derivative d/dw (eq. 4, 5).
    #[inline]
    pub fn eval(&self, w: Real) -> (Real, Real) {
        self.at::<true>(&self.shape(w))
    }

    /// Friction torque or force at speed `w` alone (eq. 4, 5): what the integrator's stages
    /// need, which do not use the slope.
    #[inline]
    pub fn force(&self, w: Real) -> Real {
        self.at::<false>(&self.shape(w)).0
    }

    /// The speed's factors of the law (eq. 4): the two exponentials, for this body's speeds.
    #[inline(always)]
    pub fn shape(&self, w: Real) -> Shape {
        let x = w.abs() / self.stribeck_speed;
        // Beyond 40 Stribeck speeds exp(-x) < 4.3e-18: below the last bit of the level.
        let decay = if x < 40.0 { math::exp(-x) } else { 0.0 };
        Shape { speed: w, decay, tanh: tanh(2.0 / self.speed_96 * w) }
    }

    /// The law at a shape of this body's speeds (or of a body with the same Stribeck speed and
    /// w_96: the same body at another friction level), with its slope when `SLOPE` (else 0).
    /// One body of code for every use, so the force with and without the slope is the same
    /// number.
    #[inline(always)]
    pub fn at<const SLOPE: bool>(&self, s: &Shape) -> (Real, Real) {
        let w = s.speed;
        let stribeck = if s.decay > 0.0 { (self.stiction - self.coulomb) * s.decay } else { 0.0 };
        let level = self.coulomb + stribeck;
        let k = 2.0 / self.speed_96;
        let th = s.tanh;
        let force = level * th + self.viscous * w;
        if !SLOPE {
            return (force, 0.0);
        }
        let d_level = -stribeck * w.signum() / self.stribeck_speed;
        let slope = level * k * (1.0 - th * th) + d_level * th + self.viscous;
        (force, slope)
    }
}

precision!(crate::friction::Friction => Friction { coulomb, stiction, stribeck_speed, speed_96, viscous });

#[cfg(test)]
mod tests {
    use super::*;

    fn column() -> Friction {
        Friction { coulomb: 0.15, stiction: 0.25, stribeck_speed: 0.05, speed_96: 0.005, viscous: 0.02 }
    }

    #[test]
    fn levels_of_the_law() {
        let f = column();
        assert_eq!(f.eval(0.0).0, 0.0);
        // At w_96 the dry part is tanh(2) = 96.4 % of its level.
        let dry = Friction { viscous: 0.0, ..f };
        let level = 0.15 + 0.10 * (-0.005f64 / 0.05).exp();
        assert!((dry.eval(0.005).0 / level - 2f64.tanh()).abs() < 1e-12);
        // Far above the Stribeck speed only Coulomb + viscous remain.
        assert!((f.eval(10.0).0 - (0.15 + 0.2)).abs() < 1e-9);
        // Odd and dissipative.
        for w in [-3.0, -0.01, 0.001, 0.2] {
            assert_eq!(f.eval(-w).0, -f.eval(w).0);
            assert!(f.eval(w).0 * w > 0.0);
        }
    }

    #[test]
    fn tanh_matches_libm() {
        let mut x = 1e-12;
        while x < 40.0 {
            for v in [x, -x] {
                let (got, want) = (tanh(v), v.tanh());
                assert!((got - want).abs() <= 5e-15 * want.abs(), "tanh({v}) = {got}, libm {want}");
            }
            x *= 1.07;
        }
        assert_eq!(tanh(0.0), 0.0);
        assert!(tanh(f64::NAN).is_nan());
    }

    #[test]
    fn the_force_alone_is_the_force_with_the_slope_and_the_stribeck_cutoff_is_below_a_bit() {
        let f = column();
        let mut w = 1e-9;
        while w < 1e3 {
            for v in [w, -w] {
                assert_eq!(f.force(v), f.eval(v).0, "w {v}");
            }
            w *= 1.13;
        }
        // At 40 Stribeck speeds the skipped term is far below the level's last bit.
        let at = 40.0 * f.stribeck_speed;
        let full = f.coulomb + (f.stiction - f.coulomb) * (-40.0f64).exp();
        assert_eq!(full, f.coulomb);
        assert_eq!(f.force(at), f.coulomb * tanh(2.0 * at / f.speed_96) + f.viscous * at);
        assert!(f.force(f64::NAN).is_nan());
    }

    #[test]
    fn slope_matches_finite_differences() {
        let f = column();
        for w in [-0.3f64, -0.004, -1e-4, 2e-4, 0.003, 0.04, 1.5] {
            let h = 1e-7 * w.abs().max(1e-4);
            let fd = (f.eval(w + h).0 - f.eval(w - h).0) / (2.0 * h);
            let (_, slope) = f.eval(w);
            assert!((fd - slope).abs() <= 1e-5 * slope.abs().max(1.0), "w {w}: {fd} vs {slope}");
        }
    }
}
