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
class LogSweep:
    """Exponential sine sweep: amplitude, start and end frequency (Hz), duration (s). Equal time
    per octave, so a frequency response over decades has as many cycles at its low end as at its
    high end (a linear sweep from 0.2 to 30 Hz over 60 s passes 0.2-0.7 Hz in its first second)."""
    amplitude: float
    f0: float
    f1: float
    duration: float

    def frequency(self, t: float) -> float:
        return self.f0 * (self.f1 / self.f0) ** (min(t, self.duration) / self.duration)

    def __call__(self, t: float) -> float:
        t = min(t, self.duration)
        growth = math.log(self.f1 / self.f0) / self.duration
        return self.amplitude * math.sin(2 * math.pi * self.f0 * math.expm1(growth * t) / growth)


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


def boost_curve(t_sen: float, gain: float, dead_band: float, progression: float) -> float:
    """Assist torque of the boost curve: gain times the sensor torque beyond the dead band,
    growing progressively (1 + progression |excess|) toward large torques."""
    excess = math.copysign(max(abs(t_sen) - dead_band, 0.0), t_sen)
    return gain * excess * (1.0 + progression * abs(excess))


@dataclass
class LeadFilter:
    """(1 + s/wz) / ((1 + s/wp) (1 + s/wl)) discretised by Tustin at ts: a lead with unity DC
    gain and a low-pass that ends its rise. State: the last input and the two stages' outputs."""
    zero_hz: float
    pole_hz: float
    low_pass_hz: float
    ts: float
    _x: float | None = None
    _y1: float = 0.0
    _y2: float = 0.0

    @staticmethod
    def _tustin(b, a, k):
        # (b0 + b1 s) / (a0 + a1 s) -> coefficients in z^-1
        n0, n1 = b[0] + b[1] * k, b[0] - b[1] * k
        d0, d1 = a[0] + a[1] * k, a[0] - a[1] * k
        return n0 / d0, n1 / d0, d1 / d0

    def frequency_response(self, z):
        """The discrete filter's response at z = exp(j w ts): the continuous filter at the
        Tustin map s = (2 / ts) (z - 1) / (z + 1)."""
        s = (2.0 / self.ts) * (z - 1.0) / (z + 1.0)
        wz, wp, wl = (2 * math.pi * f for f in (self.zero_hz, self.pole_hz, self.low_pass_hz))
        return (1 + s / wz) / ((1 + s / wp) * (1 + s / wl))

    def __call__(self, x: float) -> float:
        if self._x is None:
            self._x, self._y1, self._y2 = x, x, x
            return x
        k = 2.0 / self.ts
        wz, wp, wl = (2 * math.pi * f for f in (self.zero_hz, self.pole_hz, self.low_pass_hz))
        b0, b1, a1 = self._tustin((1.0, 1.0 / wz), (1.0, 1.0 / wp), k)
        y1 = b0 * x + b1 * self._x - a1 * self._y1
        c0, c1, e1 = self._tustin((1.0, 0.0), (1.0, 1.0 / wl), k)
        y2 = c0 * y1 + c1 * self._y1 - e1 * self._y2
        self._x, self._y1, self._y2 = x, y1, y2
        return y2


@dataclass
class SampleClock:
    """The instants of a task sampled every `period` on a host that steps at t = k h: each the
    sample count times the period, not a running sum of periods. A sum drifts from the host's
    t by more than the tolerance: the ECU task's (1 ms) at 7.984 s, which skipped a sample, the
    bus's (10 ms) at 2172.52 s, which shifted every later one."""
    period: float
    samples: int = 0

    def due(self, t: float) -> bool:
        """Whether a sample is due at t (and counts it: each instant once)."""
        if t >= self.samples * self.period - 1e-9 * self.period:
            self.samples += 1
            return True
        return False


@dataclass
class EcuAssist:
    """The EPS ECU's assist task, discrete at its own sample period like an ECU task: every
    `ts` it reads T_sen and the rotor speed and holds its torque command until the next sample.

    T_em_ref = limit( boost(C(T_sen), K(v)) - d(v) LP_d(omega_ro) )

    * torque-sensor compensation C = w Lead + (1 - w) LP, unity at DC: the share `w` passes a
      lead filter (`lead`: zero, pole and a low-pass, Hz), the rest a low-pass at
      `split_low_pass_hz`. The assist loop (driver robot, torsion bar, assist, a rack-equivalent
      mass of about 1070 kg, and 2.5 ms of motor dead time, motor lag and ECU hold) is unstable
      at the standstill gain with a bare boost curve (about 16 Hz): the delay leaves no phase at
      a crossover above about 25 Hz, and the crossover climbs with the gain. So the gain is
      split: only the share w acts at the crossover (15-30 Hz), where the lead gives it phase,
      while the full static assist acts at the frequencies a driver steers at;
    * boost curve over the compensated torque: dead band, then the gain K(v) with a mild
      progression; K falls from `gain_standstill` toward `gain_fast` with vehicle speed
      (exponentially over `gain_speed_kmh`). At the rack the assist force is i_APA K / i_pi =
      19.6 K times the driver's;
    * active damping: a motor torque against the low-passed rotor speed (`damping_filter_hz`,
      so that it does not feed the 97 Hz ball-screw mode, where dead time and lag would turn it
      into negative damping), larger at higher speed;
    * the motor torque limit.
    Inertia compensation is left out: it lowers the rack-equivalent mass and so raises the
    crossover into the range without phase; with 2.5 ms of loop delay it costs margin.
    One set of defaults serves every scenario. `EcuAssist.boost_only()` is the bare boost curve
    of the first release."""
    gain_standstill: float = 0.6   # N m of motor torque per N m of sensor torque at 0 km/h
    gain_fast: float = 0.09        # at high speed
    gain_speed_kmh: float = 25.0   # speed over which the gain falls by 1/e of the difference
    dead_band: float = 0.1         # N m
    progression: float = 0.0       # 1/(N m)
    lead_share: float | None = 1.0 / 3.0          # w; None: no compensation
    lead: tuple = (8.0, 150.0, 120.0)             # zero, pole, low-pass (Hz)
    split_low_pass_hz: float = 1.5
    damping_standstill: float = 1.0e-3   # N m s/rad at the rotor
    damping_fast: float = 3.0e-3         # N m s/rad at high speed
    damping_filter_hz: float = 20.0      # low-pass on the rotor speed of the damping term
    t_max: float = 5.0             # N m
    ts: float = 1e-3               # s, the ECU task period
    linear_speed_gain: bool = False  # the first release's gain: linear in speed to 120 km/h
    # state
    _clock: SampleClock = field(init=False, repr=False)
    _out: float = field(default=0.0, repr=False)
    _lead: LeadFilter | None = field(default=None, repr=False)
    _split: float | None = field(default=None, repr=False)
    _omega_filtered: float | None = field(default=None, repr=False)
    last_compensated: float = field(default=0.0, repr=False)

    def __post_init__(self):
        self._clock = SampleClock(self.ts)

    def gain(self, speed_kmh: float) -> float:
        if self.linear_speed_gain:
            s = min(max(speed_kmh / 120.0, 0.0), 1.0)
            return self.gain_standstill + (self.gain_fast - self.gain_standstill) * s
        return self.gain_fast + (self.gain_standstill - self.gain_fast) * math.exp(-max(speed_kmh, 0.0) / self.gain_speed_kmh)

    def damping(self, speed_kmh: float) -> float:
        s = 1.0 - math.exp(-max(speed_kmh, 0.0) / self.gain_speed_kmh)
        return self.damping_standstill + (self.damping_fast - self.damping_standstill) * s

    def _low_pass(self, state: float | None, x: float, hz: float) -> float:
        if state is None:
            return x
        return state + (1.0 - math.exp(-2 * math.pi * hz * self.ts)) * (x - state)

    def _low_pass_response(self, z, hz):
        a = 1.0 - math.exp(-2 * math.pi * hz * self.ts)
        return a / (1.0 - (1.0 - a) / z)

    def local_gain(self, compensated: float, speed_kmh: float) -> float:
        """d boost / d C(T_sen) at a compensated torque: 0 in the dead band or at the limit."""
        excess = abs(compensated) - self.dead_band
        if excess <= 0.0:
            return 0.0
        return self.gain(speed_kmh) * (1.0 + 2.0 * self.progression * excess)

    def frequency_response(self, f, compensated: float, speed_kmh: float):
        """The ECU's linearisation at an operating point, per sample: the responses of its
        command to T_sen and to omega_ro at the frequencies f (Hz), z = exp(j 2 pi f ts)."""
        z = np.exp(1j * 2 * np.pi * np.asarray(f) * self.ts)
        if self.lead_share is None:
            c = np.ones_like(z)
        else:
            lead = LeadFilter(*self.lead, ts=self.ts).frequency_response(z)
            c = self.lead_share * lead + (1.0 - self.lead_share) * self._low_pass_response(z, self.split_low_pass_hz)
        k = self.local_gain(compensated, speed_kmh)
        if self._out >= self.t_max or self._out <= -self.t_max:
            k = 0.0
        return k * c, -self.damping(speed_kmh) * self._low_pass_response(z, self.damping_filter_hz)

    def compensate(self, t_sen: float) -> float:
        """C(T_sen): the split of lead and low-pass paths (unity at DC)."""
        if self.lead_share is None:
            return t_sen
        if self._lead is None:
            self._lead = LeadFilter(*self.lead, ts=self.ts)
        self._split = self._low_pass(self._split, t_sen, self.split_low_pass_hz)
        return self.lead_share * self._lead(t_sen) + (1.0 - self.lead_share) * self._split

    def command(self, t_sen: float, omega_ro: float, speed_kmh: float) -> float:
        """One ECU sample: the torque command from the sensor signals."""
        self.last_compensated = self.compensate(t_sen)
        torque = boost_curve(self.last_compensated, self.gain(speed_kmh), self.dead_band, self.progression)
        self._omega_filtered = self._low_pass(self._omega_filtered, omega_ro, self.damping_filter_hz)
        torque -= self.damping(speed_kmh) * self._omega_filtered
        return max(-self.t_max, min(self.t_max, torque))

    def __call__(self, t: float, t_sen: float, omega_ro: float, speed_kmh: float) -> float:
        """The command in force at time t: a new sample at each multiple of ts (SampleClock),
        held between."""
        if self._clock.due(t):
            self._out = self.command(t_sen, omega_ro, speed_kmh)
        return self._out

    @classmethod
    def boost_only(cls, ts: float = 1e-3) -> "EcuAssist":
        """The bare boost curve of the first release (no compensation or damping, gain 0.25 at
        standstill falling linearly to 0.06 at 120 km/h, progression 0.15)."""
        return cls(gain_standstill=0.25, gain_fast=0.06, dead_band=0.3, progression=0.15, lead_share=None, damping_standstill=0.0,
                   damping_fast=0.0, linear_speed_gain=True, ts=ts)


@dataclass
class SingleTrackVehicle:
    """Single-track vehicle with tyre lag, aligning moment about the kingpins and a Dahl-type
    parking torque (shared/spec/manoeuvres.md). State: sideslip, yaw rate, tyre forces and
    parking torque; integrated with explicit substeps (its dynamics are slow).

    Tyres: `tyre = "spec"` the spec's linear force saturated at mu F_z with a pneumatic trail
    falling linearly to 0 at alpha_sl; `tyre = "magic_formula"` Pacejka's Magic Formula for the
    lateral force, F_y = D sin(C atan(B alpha - E (B alpha - atan(B alpha)))), D = mu F_z,
    B C D = the cornering stiffness, and for the pneumatic trail,
    n_p = n_p0 cos(C_t atan(B_t alpha)), B_t = mf_bt B (the trail passes 0 near the force's peak
    and turns negative beyond): not the brush model that the observer's grip estimate assumes."""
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
    tyre: str = "spec"
    mf_c: float = 1.3
    mf_e: float = -0.5
    mf_ct: float = 1.15
    mf_bt: float = 2.26
    # beta, r, F_yf, F_yr, M_p, heading psi, lateral position y (for the path of a lane change)
    state: np.ndarray = field(default_factory=lambda: np.zeros(7))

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
        # Python floats, not numpy scalars (the same IEEE doubles, the same operations in the same
        # order: the same bits, a third less time), and the parameters as locals.
        beta, r, f_yf, f_yr, m_p, psi, y = self.state.tolist()
        l_f, l_r, m, i_z, c_f, c_r, sigma = self.l_f, self.l_r, self.m, self.i_z, self.c_f, self.c_r, self.sigma
        k_p, sigma_p, lateral_force = self.k_p, self.sigma_p, self.lateral_force
        sgn = math.copysign(1.0, delta_rate) if delta_rate != 0.0 else 0.0
        alpha_f = 0.0
        for _ in range(substeps):
            if v > 0.5:
                alpha_f = delta - beta - l_f * r / v
                alpha_r = -beta + l_r * r / v
                target_f = lateral_force(alpha_f, c_f, f_zf)
                target_r = lateral_force(alpha_r, c_r, f_zr)
                f_yf += dt * (v / sigma) * (target_f - f_yf)
                f_yr += dt * (v / sigma) * (target_r - f_yr)
                y += dt * v * math.sin(psi + beta)
                psi += dt * r
                beta += dt * ((f_yf + f_yr) / (m * v) - r)
                r += dt * (l_f * f_yf - l_r * f_yr) / i_z
            else:
                beta = r = f_yf = f_yr = 0.0
                alpha_f = 0.0
            # Parking torque, Dahl form; exact decay of the rolling part.
            m_p += dt * k_p * delta_rate * (1.0 - sgn * m_p / m_p_max)
            m_p *= math.exp(-dt * v / sigma_p)
        self.state[:] = (beta, r, f_yf, f_yr, m_p, psi, y)
        n_p = self.pneumatic_trail(alpha_f, f_zf)
        self.alpha_f = alpha_f
        m_kp = (self.n_c + n_p) * f_yf + self.k_w * delta
        return i_li * (m_kp + m_p)

    def _mf_b(self, c_alpha: float, f_z: float) -> float:
        return c_alpha / (self.mf_c * self.mu * f_z)

    def lateral_force(self, alpha: float, c_alpha: float, f_z: float) -> float:
        """The tyre's steady-state lateral force of one axle (N) at slip angle alpha (rad)."""
        if self.tyre == "magic_formula":
            bx = self._mf_b(c_alpha, f_z) * alpha
            return self.mu * f_z * math.sin(self.mf_c * math.atan(bx - self.mf_e * (bx - math.atan(bx))))
        lim = self.mu * f_z
        return max(-lim, min(lim, c_alpha * alpha))

    def pneumatic_trail(self, alpha: float, f_zf: float) -> float:
        """The front tyres' pneumatic trail (m) at slip angle alpha."""
        if self.tyre == "magic_formula":
            return self.n_p0 * math.cos(self.mf_ct * math.atan(self.mf_bt * self._mf_b(self.c_f, f_zf) * abs(alpha)))
        alpha_sl = 3 * self.mu * f_zf / self.c_f
        return self.n_p0 * max(0.0, 1.0 - abs(alpha) / alpha_sl)

    def front_load(self) -> float:
        return self.m * 9.81 * self.l_r / (self.l_f + self.l_r)

    def front_utilisation(self) -> float:
        """|F_yf| / (mu F_zf): how much of the front axle's friction its lateral force uses."""
        return abs(self.state[2]) / (self.mu * self.front_load())

    def lateral_acceleration(self) -> float:
        return (self.state[2] + self.state[3]) / self.m

    def pose(self) -> tuple[float, float, float]:
        """Heading psi (rad), course angle psi + beta (rad) and lateral position y (m)."""
        beta, psi, y = self.state[0], self.state[5], self.state[6]
        return psi, psi + beta, y


@dataclass
class VehicleBus:
    """The ESC's signals as the EPS ECU gets them over the vehicle bus: v_x, a_y and the yaw
    rate sampled every `period`, delivered `latency` later and held in between, with sensor
    noise (issue 23: 10 ms, 20 ms, a_y 0.05 m/s^2, yaw rate 0.002 rad/s). Seeded."""
    period: float = 0.010
    latency: float = 0.020
    noise_a_y: float = 0.05
    noise_yaw_rate: float = 0.002
    noise_v_x: float = 0.02
    seed: int = 11
    rng: np.random.Generator = field(init=False)
    _queue: list = field(default_factory=list)
    _held: tuple = (0.0, 0.0, 0.0)
    clock: SampleClock = field(init=False)

    def __post_init__(self):
        self.rng = np.random.default_rng(self.seed)
        self.clock = SampleClock(self.period)

    def __call__(self, t: float, v_x: float, a_y: float, yaw_rate: float) -> tuple[float, float, float]:
        """What the observer sees at t, given the vehicle's true signals at t; the bus samples
        on its SampleClock."""
        if self.clock.due(t):
            noisy = (max(0.0, v_x + self.rng.normal(0.0, self.noise_v_x)) if v_x > 0.0 else 0.0,
                     a_y + self.rng.normal(0.0, self.noise_a_y), yaw_rate + self.rng.normal(0.0, self.noise_yaw_rate))
            self._queue.append((t + self.latency, noisy))
        while self._queue and self._queue[0][0] <= t + 1e-9:
            self._held = self._queue.pop(0)[1]
        return self._held


@dataclass
class RackPulse:
    """A half-sine rack-force pulse (pothole or kickback on one wheel): `peak` N for
    `duration` s from `start` s, added to the vehicle's rack force."""
    peak: float = 1500.0
    duration: float = 0.02
    start: float = 2.0

    def __call__(self, t: float) -> float:
        if self.start <= t < self.start + self.duration:
            return self.peak * math.sin(math.pi * (t - self.start) / self.duration)
        return 0.0


def lane_change_path(x: float) -> float:
    """ISO 3888-1 double lane change: lateral offset (m) over travelled distance x (m) from the
    entry: 0 to 3.5 m over 30 m (cosine blend), held for 25 m, back to 0 over the next 25 m."""
    x0 = 15.0  # straight lead-in before the first section
    def blend(u):
        return 0.5 - 0.5 * math.cos(math.pi * min(max(u, 0.0), 1.0))
    if x < x0 + 30.0:
        return 3.5 * blend((x - x0) / 30.0)
    if x < x0 + 55.0:
        return 3.5
    return 3.5 * (1.0 - blend((x - x0 - 55.0) / 25.0))


@dataclass
class PreviewDriver:
    """A preview driver: it looks `preview` s ahead along its course and sets the steering wheel
    angle proportional to the lateral error between the path there and where the car would be
    (rad of steering wheel per m of error). The steering robot follows that angle."""
    path: object = lane_change_path
    speed: float = 22.2
    preview: float = 1.0
    gain: float = 0.12
    max_angle: float = 3.0

    def target(self, x: float, course: float, y: float) -> float:
        look = self.speed * self.preview
        error = self.path(x + look) - (y + look * math.sin(course))
        return max(-self.max_angle, min(self.max_angle, self.gain * error))
