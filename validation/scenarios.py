"""The validation manoeuvres (shared/spec/manoeuvres.md) as co-simulations of EpsPlant and
RackForceObserver, and the master loop that couples them."""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

import cosim
from blocks import AssistLaw, BenchSpring, MotorLoad, SingleTrackVehicle, SteeringRobot, Sweep

PLANT_OUTPUTS = ["phi_sw", "omega_sw", "T_sen", "x_r", "v_r", "phi_ro", "omega_ro", "T_em"]
PLANT_INPUTS = ["T_ha", "T_em_ref", "F_r"]
OBSERVER_INPUTS = ["T_em", "T_sen", "phi_ro", "omega_ro"]
DEG = math.pi / 180.0
T_EM_MAX = 5.0

# Parameters that a parameter mismatch scales (observer side), and by how much.
MISMATCH = {"J_ro": 1.10, "J_ba": 1.10, "m_r": 0.90, "J_wh": 1.10,
            "T_c_1m": 1.10, "T_s_1m": 1.10, "b_1m": 0.90}
OBSERVER_DEFAULTS = {"J_ro": 1.5e-4, "J_ba": 7e-4, "m_r": 5.0, "J_wh": 2.0,
                     "T_c_1m": 0.119206, "T_s_1m": 0.176991, "b_1m": 1.1246e-4}


@dataclass
class Realism:
    """Sensor effects between plant and observer, seeded: rotor angle quantised (the ECU
    differentiates it for the speed), torque sensor noise, and observer parameter mismatch."""
    angle_step: float = 0.01 * DEG
    torque_noise: float = 0.02
    mismatch: bool = True
    seed: int = 7
    rng: np.random.Generator = field(init=False)

    def __post_init__(self):
        self.rng = np.random.default_rng(self.seed)

    def observer_start(self) -> dict:
        if not self.mismatch:
            return {}
        return {k: OBSERVER_DEFAULTS[k] * f for k, f in MISMATCH.items()}


@dataclass
class Scenario:
    name: str
    title: str
    duration: float
    short_duration: float
    # inputs(t, y, h) -> (T_ha, T_em_ref, F_r); y: the plant outputs at t
    make_inputs: Callable[[float], Callable]
    plant_start: dict = field(default_factory=dict)
    extra: Callable | None = None  # records extra signals per step: (t) -> dict


def bench_torque_sweep(duration):
    sweep = Sweep(0.4, 0.0, 3.0, duration)
    spring = BenchSpring()

    def inputs(t, y, h):
        return 0.0, sweep(t), spring.force(y["x_r"], y["v_r"])
    return inputs


def bench_force_sweep(duration):
    sweep = Sweep(750.0, 0.0, 15.0, duration)
    load = MotorLoad()

    def inputs(t, y, h):
        return 0.0, load.torque(y["phi_ro"], y["omega_ro"]), sweep(t)
    return inputs


def car(speed_kmh, angle: Callable[[float], float]):
    """Steering robot on the wheel angle, boost-curve assist, single-track rack load."""
    robot, assist = SteeringRobot(), AssistLaw()
    vehicle = SingleTrackVehicle(speed=speed_kmh / 3.6)

    def inputs(t, y, h):
        target, rate = angle(t), (angle(t + 1e-4) - angle(t - 1e-4)) / 2e-4
        t_ha = robot.torque(target, rate, y["phi_sw"], y["omega_sw"])
        t_em_ref = assist(y["T_sen"], speed_kmh)
        f_r = vehicle.rack_force(y["x_r"], y["v_r"], h)
        inputs.a_y = vehicle.lateral_acceleration()
        return t_ha, t_em_ref, f_r
    inputs.a_y = 0.0
    return inputs


def sine_sweep_angle(duration):
    sweep = Sweep(15.0 * DEG, 0.1, 1.5, duration)
    return lambda t: sweep(t) * min(t / 1.0, 1.0)


def step_angle(t):
    # ISO 7401 step steer: 0 to 25 deg at 200 deg/s from t = 0.5 s.
    return 25.0 * DEG * min(max((t - 0.5) / 0.125, 0.0), 1.0)


def weave_angle(t):
    # ISO 13674-1 weave: 0.2 Hz, about 2 m/s^2 at 100 km/h.
    return 12.0 * DEG * math.sin(2 * math.pi * 0.2 * t) * min(t / 2.5, 1.0)


def parking_angle(t):
    # Lock-to-lock at standstill: +-380 deg, peak rate 300 deg/s.
    return 380.0 * DEG * math.sin(2 * math.pi * t / 8.0)


SCENARIOS = {
    "bench_torque_sweep": Scenario(
        "bench_torque_sweep", "Bench, motor torque sweep 0-3 Hz, 0.4 N m (seed Fig. 4, 8)",
        30.0, 6.0, bench_torque_sweep),
    "bench_force_sweep": Scenario(
        "bench_force_sweep", "Bench, rack force sweep 0-15 Hz, 750 N (seed Fig. 5)",
        150.0, 15.0, bench_force_sweep),
    "car_sine_sweep_70": Scenario(
        "car_sine_sweep_70", "Car at 70 km/h, sine-sweep steering wheel angle (seed Fig. 9)",
        30.0, 6.0, lambda d: car(70.0, sine_sweep_angle(d))),
    "iso7401_step_80": Scenario(
        "iso7401_step_80", "ISO 7401 step steer at 80 km/h", 5.0, 2.5, lambda d: car(80.0, step_angle)),
    "iso13674_weave_100": Scenario(
        "iso13674_weave_100", "ISO 13674-1 weave at 100 km/h, 0.2 Hz", 15.0, 6.0, lambda d: car(100.0, weave_angle)),
    "parking": Scenario(
        "parking", "Parking at standstill, lock to lock", 12.0, 3.0, lambda d: car(0.0, parking_angle)),
}


def steps(scenario: Scenario, h=1e-3, duration=None, realism: Realism | None = None,
          plant_start=None, observer_start=None):
    """Runs the plant and the observer coupled at step h; yields (t, inputs, plant outputs,
    F_r_est, T_f_est, a_y, plant) once per step, before the plant steps."""
    duration = duration or scenario.duration
    inputs = scenario.make_inputs(duration)
    plant = cosim.plant(dict(scenario.plant_start, **(plant_start or {})))
    obs_start = dict(realism.observer_start() if realism else {}, **(observer_start or {}))
    observer = cosim.observer(obs_start)
    last_angle = None
    try:
        for k in range(int(round(duration / h))):
            t = k * h
            y = dict(zip(PLANT_OUTPUTS, plant.get(*PLANT_OUTPUTS)))
            u = inputs(t, y, h)
            plant.set_reals(PLANT_INPUTS, list(u))
            phi, omega, t_sen = y["phi_ro"], y["omega_ro"], y["T_sen"]
            if realism:
                phi = realism.angle_step * round(phi / realism.angle_step)
                omega = 0.0 if last_angle is None else (phi - last_angle) / h
                last_angle = phi
                t_sen = t_sen + realism.rng.normal(0.0, realism.torque_noise)
            t_em_known = max(-T_EM_MAX, min(T_EM_MAX, u[1]))
            observer.set_reals(OBSERVER_INPUTS, [t_em_known, t_sen, phi, omega])
            observer.step(h)
            f_est, t_f = observer.get("F_r_est", "T_f_est")
            yield t, u, y, f_est, t_f, getattr(inputs, "a_y", 0.0), plant
            plant.step(h)
    finally:
        plant.free()
        observer.free()


def cosimulate(scenario: Scenario, h=1e-3, duration=None, **kw):
    """The coupled run of `steps`, recorded: a dict of arrays and the wall time."""
    duration = duration or scenario.duration
    n = int(round(duration / h))
    rec = {k: np.zeros(n) for k in ["time", *PLANT_INPUTS, *PLANT_OUTPUTS, "F_r_est", "T_f_est", "a_y"]}
    wall = time.perf_counter()
    for k, (t, u, y, f_est, t_f, a_y, _) in enumerate(steps(scenario, h, duration, **kw)):
        rec["time"][k] = t
        rec["T_ha"][k], rec["T_em_ref"][k], rec["F_r"][k] = u
        for name in PLANT_OUTPUTS:
            rec[name][k] = y[name]
        rec["F_r_est"][k], rec["T_f_est"][k], rec["a_y"][k] = f_est, t_f, a_y
    rec["wall_time"] = time.perf_counter() - wall
    return rec


def error_figures(rec, skip=0.2):
    """RMS and maximum of F_r_est - F_r after the first `skip` seconds (observer start-up)."""
    m = rec["time"] >= skip
    err = rec["F_r_est"][m] - rec["F_r"][m]
    rms_f = float(np.sqrt(np.mean(rec["F_r"][m] ** 2)))
    rms_e = float(np.sqrt(np.mean(err ** 2)))
    max_e = float(np.max(np.abs(err)))
    return {"rms_F_r": rms_f, "rms_err": rms_e, "max_err": max_e,
            "rms_rel": rms_e / rms_f if rms_f > 0 else float("nan"),
            "max_rel": max_e / rms_f if rms_f > 0 else float("nan")}
