"""The parts of a rig or a car that the master supplies around the two FMUs."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


@dataclass
class Sweep:
    """Linear sine sweep: amplitude, start and end frequency (Hz), duration (s)."""
    amplitude: float
    f0: float
    f1: float
    duration: float

    def frequency(self, t: float) -> float:
        return self.f0 + (self.f1 - self.f0) * min(t, self.duration) / self.duration

    def __call__(self, t: float) -> float:
        t = min(t, self.duration)
        rate = (self.f1 - self.f0) / self.duration
        return self.amplitude * math.sin(2 * math.pi * (self.f0 * t + 0.5 * rate * t * t))


@dataclass
class BenchSpring:
    """Test-bench linear motor emulating a spring-damper on the rack: F_r = k x_r + d v_r."""
    k: float = 9.0e4
    d: float = 2.9e3

    def force(self, x_r: float, v_r: float) -> float:
        return self.k * x_r + self.d * v_r


@dataclass
class MotorLoad:
    """The EPS motor working as a spring-damper load on the rotor (rack-force sweep bench):
    T_em_ref = -k phi_ro - d omega_ro. Defaults hold the rack like a 90 kN/m, 2.9 kN s/m bench."""
    k: float = 9.0e4 / 2468.4 ** 2
    d: float = 2.9e3 / 2468.4 ** 2

    def torque(self, phi_ro: float, omega_ro: float) -> float:
        return -self.k * phi_ro - self.d * omega_ro


@dataclass
class SteeringRobot:
    """Stiff PD position control of the steering wheel angle, producing T_ha."""
    kp: float = 60.0     # N m/rad
    kd: float = 1.2      # N m s/rad

    def torque(self, target: float, target_rate: float, phi_sw: float, omega_sw: float) -> float:
        return self.kp * (target - phi_sw) + self.kd * (target_rate - omega_sw)


@dataclass
class AssistLaw:
    """EPS boost curve: T_em_ref from the torque sensor and vehicle speed. Assist gain falls
    with speed; a dead band around zero and saturation at the motor limit. At the rack, the
    assist force is i_APA K / i_pi = 19.6 K times the driver's: about 7x when parking (K grows
    with the torque) and 1.2x at 120 km/h."""
    gain_standstill: float = 0.25  # N m of motor torque per N m of sensor torque at 0 km/h
    gain_fast: float = 0.06        # at 120 km/h and above
    dead_band: float = 0.3         # N m
    t_max: float = 5.0             # N m

    def __call__(self, t_sen: float, speed_kmh: float) -> float:
        s = min(max(speed_kmh / 120.0, 0.0), 1.0)
        gain = self.gain_standstill + (self.gain_fast - self.gain_standstill) * s
        excess = math.copysign(max(abs(t_sen) - self.dead_band, 0.0), t_sen)
        boost = gain * excess * (1.0 + 0.15 * abs(excess))
        return max(-self.t_max, min(self.t_max, boost))


@dataclass
class SingleTrackVehicle:
    """Single-track vehicle with tyre lag, aligning moment about the kingpins and a Dahl-type
    parking torque (shared/spec/manoeuvres.md). State: sideslip, yaw rate, tyre forces and
    parking torque; integrated with explicit substeps (its dynamics are slow)."""
    speed: float                   # m/s
    m: float = 1550.0
    i_z: float = 2500.0
    l_f: float = 1.40
    l_r: float = 1.41
    c_f: float = 110e3
    c_r: float = 180e3
    sigma: float = 0.4
    mu: float = 1.0
    n_c: float = 0.025
    n_p0: float = 0.030
    k_w: float = 120.0
    f_zw: float = 3.8e3
    pressure: float = 2.5e5
    kappa: float = 2.2
    k_p: float = 6000.0
    sigma_p: float = 0.3
    i_li0: float = 8.6
    i_li2: float = 229.0
    state: np.ndarray = field(default_factory=lambda: np.zeros(5))  # beta, r, F_yf, F_yr, M_p

    def linkage(self, x_r: float) -> float:
        return self.i_li0 + self.i_li2 * x_r * x_r

    def rack_force(self, x_r: float, v_r: float, h: float, substeps: int = 4) -> float:
        """Advances the vehicle by h with the rack held at (x_r, v_r); returns F_r."""
        g = 9.81
        f_zf = self.m * g * self.l_r / (self.l_f + self.l_r)
        f_zr = self.m * g * self.l_f / (self.l_f + self.l_r)
        i_li = self.linkage(x_r)
        delta = i_li * x_r
        delta_rate = (self.i_li0 + 3 * self.i_li2 * x_r * x_r) * v_r
        r_c = math.sqrt(self.f_zw / (math.pi * self.pressure))
        m_p_max = 2 * (2 / 3) * self.mu * self.f_zw * r_c * self.kappa
        v = max(self.speed, 0.0)
        dt = h / substeps
        beta, r, f_yf, f_yr, m_p = self.state
        alpha_f = 0.0
        for _ in range(substeps):
            if v > 0.5:
                alpha_f = delta - beta - self.l_f * r / v
                alpha_r = -beta + self.l_r * r / v
                lim_f, lim_r = self.mu * f_zf, self.mu * f_zr
                target_f = max(-lim_f, min(lim_f, self.c_f * alpha_f))
                target_r = max(-lim_r, min(lim_r, self.c_r * alpha_r))
                f_yf += dt * (v / self.sigma) * (target_f - f_yf)
                f_yr += dt * (v / self.sigma) * (target_r - f_yr)
                beta += dt * ((f_yf + f_yr) / (self.m * v) - r)
                r += dt * (self.l_f * f_yf - self.l_r * f_yr) / self.i_z
            else:
                beta = r = f_yf = f_yr = 0.0
                alpha_f = 0.0
            # Parking torque, Dahl form; exact decay of the rolling part.
            sgn = math.copysign(1.0, delta_rate) if delta_rate != 0.0 else 0.0
            m_p += dt * self.k_p * delta_rate * (1.0 - sgn * m_p / m_p_max)
            m_p *= math.exp(-dt * v / self.sigma_p)
        self.state[:] = (beta, r, f_yf, f_yr, m_p)
        alpha_sl = 3 * self.mu * f_zf / self.c_f
        n_p = self.n_p0 * max(0.0, 1.0 - abs(alpha_f) / alpha_sl)
        m_kp = (self.n_c + n_p) * f_yf + self.k_w * delta
        return i_li * (m_kp + m_p)

    def lateral_acceleration(self) -> float:
        beta, r, f_yf, f_yr, _ = self.state
        return (f_yf + f_yr) / self.m
