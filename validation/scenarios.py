"""The validation manoeuvres (shared/spec/manoeuvres.md) as co-simulations of EpsPlant and
RackForceObserver: the rigs around the two FMUs, the scenarios as data, and the master loop that
couples them. The figures of a run are computed in `figures.py`."""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

import cosim
from blocks import (BenchSpring, EcuAssist, LogSweep, MotorLoad, PreviewDriver, RackPulse, SingleTrackVehicle,
                    SteeringRobot, Sweep, VehicleBus)

PLANT_OUTPUTS = ["phi_sw", "omega_sw", "T_sen", "x_r", "v_r", "phi_ro", "omega_ro", "T_em", "F_stop"]
PLANT_INPUTS = ["T_ha", "T_em_ref", "F_r"]
OBSERVER_INPUTS = ["T_em", "T_sen", "phi_ro", "omega_ro"]
# The vehicle bus's signals (optional observer inputs; all 0 on the bench and with
# `vehicle_signals=False`: steering-only).
VEHICLE_INPUTS = ["v_x", "a_y", "omega_z"]
DEG = math.pi / 180.0
T_EM_MAX = 5.0

# Parameters that a parameter mismatch scales (observer side), and by how much: inertias and
# masses, and friction levels up and damping down by 10 %, of both observer structures (the
# 1-mass model's friction and the extended observer's plant-named friction).
MISMATCH = {"J_ro": 1.10, "J_ba": 1.10, "m_r": 0.90, "J_wh": 1.10,
            "T_c_1m": 1.10, "T_s_1m": 1.10, "b_1m": 0.90,
            "F_c_r": 1.10, "F_s_r": 1.10, "T_c_ba": 1.10, "T_s_ba": 1.10, "T_c_ro": 1.10, "T_s_ro": 1.10,
            "b_r": 0.90, "b_ba": 0.90, "b_ro": 0.90}
OBSERVER_DEFAULTS = {"J_ro": 1.5e-4, "J_ba": 7e-4, "m_r": 5.0, "J_wh": 2.0,
                     "T_c_1m": 0.119206, "T_s_1m": 0.176991, "b_1m": 1.1246e-4,
                     "F_c_r": 200.0, "F_s_r": 300.0, "T_c_ba": 0.05, "T_s_ba": 0.07, "T_c_ro": 0.02, "T_s_ro": 0.03,
                     "b_r": 300.0, "b_ba": 1e-4, "b_ro": 5e-5}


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


# ----------------------------------------------------------------------------------------------
# Rigs: what the master supplies around the plant. `inputs(t, y, h)` returns (T_ha, T_em_ref, F_r)
# from the plant outputs y at t; `recorded` holds extra signals of the step (a_y, ...).

@dataclass
class BenchTorqueRig:
    """Seed Fig. 4/8: free steering wheel, motor torque sweep, rack on the bench spring."""
    sweep: Sweep
    spring: BenchSpring = field(default_factory=BenchSpring)
    recorded: dict = field(default_factory=dict)

    def inputs(self, t, y, h):
        return 0.0, self.sweep(t), self.spring.force(y["x_r"], y["v_r"])


@dataclass
class BenchForceRig:
    """Seed Fig. 5: rack force sweep, the motor as spring-damper load, free steering wheel."""
    sweep: Sweep
    load: MotorLoad = field(default_factory=MotorLoad)
    recorded: dict = field(default_factory=dict)

    def inputs(self, t, y, h):
        return 0.0, self.load.torque(y["phi_ro"], y["omega_ro"]), self.sweep(t)


@dataclass
class CarRig:
    """The car: a steering robot on the steering wheel angle (from a profile, or from a preview
    driver on a path), the ECU's assist task, and the single-track vehicle's rack force, with an
    optional rack-force pulse on top. `injection(t)` (for loop-gain measurements) is added to the
    ECU's command; `command` keeps the ECU's own output."""
    speed_kmh: float
    angle: Callable[[float], float] | None = None
    driver: PreviewDriver | None = None
    mu: float = 1.0
    # the road's friction over time (a mu jump), else `mu` throughout
    mu_at: Callable[[float], float] | None = None
    tyre: str = "spec"
    pulse: RackPulse | None = None
    robot: SteeringRobot = field(default_factory=SteeringRobot)
    ecu: EcuAssist = field(default_factory=EcuAssist)
    injection: Callable[[float], float] | None = None
    bus: VehicleBus = field(default_factory=VehicleBus)
    vehicle: SingleTrackVehicle = field(init=False)
    recorded: dict = field(default_factory=dict)
    command: float = 0.0
    _last_target: float | None = None

    def __post_init__(self):
        self.vehicle = SingleTrackVehicle(speed=self.speed_kmh / 3.6, mu=self.mu, tyre=self.tyre)

    def target(self, t, h):
        if self.driver is not None:
            _, course, lateral = self.vehicle.pose()
            target = self.driver.target(self.vehicle.speed * t, course, lateral)
            rate = 0.0 if self._last_target is None else (target - self._last_target) / h
            self._last_target = target
            return target, rate
        return self.angle(t), (self.angle(t + 1e-4) - self.angle(t - 1e-4)) / 2e-4

    def inputs(self, t, y, h):
        target, rate = self.target(t, h)
        t_ha = self.robot.torque(target, rate, y["phi_sw"], y["omega_sw"])
        self.command = self.ecu(t, y["T_sen"], y["omega_ro"], self.speed_kmh)
        t_em_ref = self.command + (self.injection(t) if self.injection else 0.0)
        if self.mu_at is not None:
            self.vehicle.mu = self.mu_at(t)
        f_r = self.vehicle.rack_force(y["x_r"], y["v_r"], h)
        if self.pulse is not None:
            f_r += self.pulse(t)
        self.recorded["a_y"] = self.vehicle.lateral_acceleration()
        self.recorded["omega_z"] = self.vehicle.state[1]
        self.recorded["vehicle_signals"] = self.bus(t, self.vehicle.speed, self.recorded["a_y"], self.vehicle.state[1])
        self.recorded["phi_sw_target"] = target
        self.recorded["F_yf"] = self.vehicle.state[2]
        self.recorded["mu"] = self.vehicle.mu
        self.recorded["utilisation"] = self.vehicle.front_utilisation()
        return t_ha, t_em_ref, f_r


@dataclass
class FunctionRig:
    """A rig given as a function inputs(t, y, h) -> (T_ha, T_em_ref, F_r)."""
    function: Callable
    recorded: dict = field(default_factory=dict)

    def inputs(self, t, y, h):
        return self.function(t, y, h)


# ----------------------------------------------------------------------------------------------
# Steering-wheel angle profiles (rad over s).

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


def ramp_angle(t):
    # Ramp steer: 0 at first, then 20 deg/s from t = 0.5 s, up to 140 deg and held.
    return min(max(t - 0.5, 0.0) * 20.0, 140.0) * DEG


def hold_straight(t):
    return 0.0


def end_stop_angle(t):
    # From the centre at 180 deg/s (cosine blend) to 10 deg beyond the lock (540 deg at the
    # nominal x_r_max 75 mm and i_pi), held for 1.5 s, then back to 360 deg.
    lock_plus = 550.0
    ramp = lock_plus / 180.0

    def blend(u):
        return 0.5 - 0.5 * math.cos(math.pi * min(max(u, 0.0), 1.0))
    if t < 0.3 + 1.5 * ramp:
        return lock_plus * DEG * blend((t - 0.3) / (1.5 * ramp))
    hold_end = 0.3 + 1.5 * ramp + 1.5
    return (lock_plus - 190.0 * blend((t - hold_end) / 1.2)) * DEG


# ----------------------------------------------------------------------------------------------
# Scenarios as data.

@dataclass
class Scenario:
    name: str
    title: str
    duration: float
    short_duration: float
    # make_rig(duration) -> a rig (or a function inputs(t, y, h) -> (T_ha, T_em_ref, F_r))
    make_rig: Callable[[float], object]
    plant_start: dict = field(default_factory=dict)
    # the observer's start values of this kind of run (every observer of `steps` gets them first)
    observer_start: dict = field(default_factory=dict)
    # car scenarios: where the assist loop's margins are measured (s), and special figures
    operating_points: tuple = ()
    special: str | None = None

    @property
    def is_car(self) -> bool:
        return bool(self.operating_points)

    def rig(self, duration):
        rig = self.make_rig(duration)
        return rig if hasattr(rig, "inputs") else FunctionRig(rig)


def bench_torque_sweep(duration):
    return BenchTorqueRig(Sweep(0.4, 0.0, 3.0, duration))


def bench_force_sweep(duration):
    return BenchForceRig(Sweep(750.0, 0.0, 15.0, duration))


# On a test bench the observer learns the gear's inertia too (`learn_inertia`): its rack load has
# no dynamics of its own; in a car the tyres' relaxation is in the rack's acceleration as well.
ON_THE_BENCH = {"learn_inertia": True}

SCENARIOS = {s.name: s for s in [
    Scenario("bench_torque_sweep", "Bench, motor torque sweep 0-3 Hz, 0.4 N m (seed Fig. 4, 8)",
             30.0, 6.0, bench_torque_sweep, observer_start=ON_THE_BENCH),
    Scenario("bench_force_sweep", "Bench, rack force sweep 0-15 Hz, 750 N (seed Fig. 5)",
             150.0, 15.0, bench_force_sweep, observer_start=ON_THE_BENCH),
    Scenario("car_sine_sweep_70", "Car at 70 km/h, sine-sweep steering wheel angle (seed Fig. 9)",
             30.0, 6.0, lambda d: CarRig(70.0, sine_sweep_angle(d)), operating_points=(2.0, 4.5)),
    Scenario("iso7401_step_80", "ISO 7401 step steer at 80 km/h", 5.0, 2.5,
             lambda d: CarRig(80.0, step_angle), operating_points=(1.5,)),
    Scenario("iso13674_weave_100", "ISO 13674-1 weave at 100 km/h, 0.2 Hz", 15.0, 6.0,
             lambda d: CarRig(100.0, weave_angle), operating_points=(2.5, 3.75)),
    Scenario("parking", "Parking at standstill, lock to lock", 12.0, 3.0,
             lambda d: CarRig(0.0, parking_angle), operating_points=(0.5, 1.0, 2.0)),
    Scenario("ramp_steer_low_mu_80", "Ramp steer at 80 km/h on a low-friction road (mu 0.3): grip loss",
             8.0, 6.0, lambda d: CarRig(80.0, ramp_angle, mu=0.3), operating_points=(1.5, 4.5), special="grip_loss"),
    Scenario("kickback_50", "Road disturbance at 50 km/h: 1.5 kN, 20 ms rack-force pulse at t = 2 s",
             4.0, 3.0, lambda d: CarRig(50.0, hold_straight, pulse=RackPulse()), operating_points=(1.0,),
             special="pulse"),
    Scenario("iso3888_dlc_80", "ISO 3888-1 double lane change at 80 km/h, preview driver", 7.0, 5.0,
             lambda d: CarRig(80.0, driver=PreviewDriver(speed=80.0 / 3.6)), operating_points=(1.5, 2.5)),
    Scenario("parking_end_stop", "Parking into the end stop: rack at x_r_max for 1.5 s", 9.0, 6.5,
             lambda d: CarRig(0.0, end_stop_angle), operating_points=(1.5,), special="end_stop"),
]}

# Runs for the estimate's own figures, not validation scenarios of their own: its frequency
# response on the bench (rack-force sweep 0.2-30 Hz) and its noise at standstill.
ESTIMATE_RUNS = {
    "bench_force_sweep_30": Scenario(
        "bench_force_sweep_30",
        "Bench, rack force sweep 0.2-30 Hz, exponential, 750 N (estimate's frequency response)", 60.0, 20.0,
        lambda d: BenchForceRig(LogSweep(750.0, 0.2, 30.0, d))),
    "standstill": Scenario(
        "standstill", "Standstill, steering wheel held at the centre (estimate's noise)", 3.0, 2.0,
        lambda d: CarRig(0.0, hold_straight)),
}


def car_scenarios():
    return [s for s in SCENARIOS.values() if s.is_car]


def multisine_angle(t):
    # A country road at 80 km/h: four sines 0.15-1.1 Hz, about 3 m/s^2 at the peaks, faded in
    # over 2 s (the learning drive of issue 23, none of the scored manoeuvres).
    parts = ((6.0, 0.15, 0.0), (3.0, 0.35, 1.3), (2.0, 0.6, 2.1), (1.0, 1.1, 0.7))
    return min(t / 2.0, 1.0) * DEG * sum(a * math.sin(2 * math.pi * f * t + p) for a, f, p in parts)


def bench_multisine(t):
    # The bench's learning run: motor torque, three sines 0.2-2.3 Hz, 0.7 N m at most.
    return min(t / 2.0, 1.0) * (0.4 * math.sin(2 * math.pi * 0.2 * t) + 0.2 * math.sin(2 * math.pi * 0.9 * t + 1.0)
                                + 0.1 * math.sin(2 * math.pi * 2.3 * t + 2.0))


def bench_learning(t):
    # The multi-sine for 40 s, then (blended over 1 s) 0.5 N m at 1.5 Hz: there the rack slides
    # slowly and a worn gear rings at its own mode, which tells its stiffness (mode.rs; the
    # multi-sine alone did not ring the worn gear: 91.7 Hz at its end, nothing learned).
    if t < 40.0:
        return bench_multisine(t)
    w = min(t - 40.0, 1.0)
    return (1.0 - w) * bench_multisine(t) + w * 0.5 * math.sin(2 * math.pi * 1.5 * (t - 40.0))


# The learning drives (issue 23): 60 s on the same gear before a warm run, whose learned values
# the warm run starts from (what an ECU keeps across ignition cycles). Not scored.
WARMUP = {
    "car": Scenario("warmup_car", "Learning drive: country road at 80 km/h, multi-sine steering, 60 s", 60.0, 6.0,
                    lambda d: CarRig(80.0, multisine_angle)),
    "bench": Scenario("warmup_bench", "Learning run on the bench: multi-sine motor torque 40 s, 1.5 Hz 20 s", 60.0, 6.0,
                      lambda d: FunctionRig(lambda t, y, h: (0.0, bench_learning(t),
                                                              BenchSpring().force(y["x_r"], y["v_r"]))),
                      observer_start=ON_THE_BENCH),
}
# What the observer learned (outputs) and the parameters that start a run from it.
LEARNED = {"friction_scale": "friction_scale_start", "inertia_scale": "inertia_scale_start", "load_k_x": "load_k_x_start",
           # how well the friction scale is known: the next run moves it only as far as its own
           # evidence outweighs that (a lane change's few seconds no longer undo a drive's minute)
           "friction_scale_sd": "friction_scale_sd_start",
           "load_k_x3": "load_k_x3_start", "load_k_ay": "load_k_ay_start", "load_k_yaw": "load_k_yaw_start",
           "load_b": "load_b_start", "load_k_r": "load_k_r_start",
           # the grip estimate's trail level (issue 28): the car's, kept; mu is the road's and
           # each run starts from mu_start's default (a dry road)
           "trail_scale": "trail_scale_start",
           # and the tyre's trail at its force's peak, learned the first time the axle saturates
           "trail_peak": "trail_peak_start",
           # the notch's frequency: the gear's own mode, kept like the learned values
           "mode_frequency": "mode_frequency_start",
           # the ball screw's and belt's stiffness that mode says: the next run is designed for it
           "stiffness_scale": "stiffness_scale_start"}


# What a gear's end-of-line test (the bench's learning run) hands on to its car: the rotor side's
# inertia (learned where the load has no dynamics of its own) and the stiffness its mode said.
END_OF_LINE = ("inertia_scale_start", "stiffness_scale_start")


def end_of_line(bench: dict) -> dict:
    """The start values a car's learning drive takes from its gear's bench run (`bench`: the
    bench's warm start values)."""
    return {k: bench[k] for k in END_OF_LINE}


def warm_start(scenario: Scenario, duration=None, **kw) -> dict:
    """The start values of a warm run of `scenario`: the learning drive of its kind (car or
    bench) on the same plant, sensors and observer parameters, its learned values carried over."""
    return warm_starts(scenario, duration, **kw)[""]


def warm_starts(scenario: Scenario, duration=None, **kw) -> dict:
    """warm_start for every observer of `steps` (keyword `also`), by label ("" the first)."""
    drive = WARMUP["car" if scenario.is_car else "bench"]
    final = {}
    for _ in steps(drive, duration=duration or drive.duration, final=final, **kw):
        pass
    return {label: {LEARNED[name]: value for name, value in values.items()} for label, values in final.items()}


# ----------------------------------------------------------------------------------------------
# The master loop.

def start_values(scenario: Scenario, realism: Realism | None = None, start: dict | None = None) -> dict:
    """What an observer of `steps` starts from: the scenario's own start values, the sensor
    effects' mismatch, then `start` (each overriding the one before)."""
    return {**scenario.observer_start, **(realism.observer_start() if realism else {}), **(start or {})}


def steps(scenario: Scenario, h=1e-3, duration=None, realism: Realism | None = None,
          plant_start=None, observer_start=None, rig=None, also: dict | None = None, fault=None,
          vehicle_signals: bool = True, final: dict | None = None, steering_only=(), vehicle: dict | None = None,
          record=()):
    """Runs the plant and the observer coupled at step h; yields (t, inputs, plant outputs,
    F_r_est, T_f_est, rig, plant) once per step, before the plant steps. `also` = {label: start
    values}: further observers fed the same signals (one plant run serves several observer
    configurations); their F_r_est goes into rig.recorded["F_r_est " + label]. `fault`
    (faults.Fault) changes the signals the observers see after the sensor effects. The car's
    vehicle bus (v_x, a_y, yaw rate) reaches the observers unless `vehicle_signals` is False
    (steering-only; `steering_only`: the labels of `also` observers that get none either);
    rig.recorded["observer_inputs"] holds all seven inputs. `final` (a dict) receives each
    observer's learned values (LEARNED's outputs) after the last step, under "" for the first
    observer and under its label for the others. `vehicle`: the car's parameters other than
    its defaults (SingleTrackVehicle's names), for a population of cars. `record`: further outputs
    of the first observer, into rig.recorded["observed"] (a dict) each step."""
    duration = duration or scenario.duration
    rig = rig or scenario.rig(duration)
    if vehicle and hasattr(rig, "vehicle"):
        rig.vehicle = SingleTrackVehicle(speed=rig.vehicle.speed, mu=rig.vehicle.mu,
                                         **dict({"tyre": rig.vehicle.tyre}, **vehicle))
    plant = cosim.plant(dict(scenario.plant_start, **(plant_start or {})))
    observer = cosim.observer(start_values(scenario, realism, observer_start))
    others = {}
    try:
        for label, start in (also or {}).items():
            others[label] = cosim.observer(start_values(scenario, realism, start), name=label)
    except BaseException:
        plant.free()
        observer.free()
        for o in others.values():
            o.free()
        raise
    last_angle = None
    try:
        for k in range(int(round(duration / h))):
            t = k * h
            y = dict(zip(PLANT_OUTPUTS, plant.get(*PLANT_OUTPUTS)))
            u = rig.inputs(t, y, h)
            plant.set_reals(PLANT_INPUTS, list(u))
            phi, omega, t_sen = y["phi_ro"], y["omega_ro"], y["T_sen"]
            if realism:
                phi = realism.angle_step * round(phi / realism.angle_step)
                omega = 0.0 if last_angle is None else (phi - last_angle) / h
                last_angle = phi
                t_sen = t_sen + realism.rng.normal(0.0, realism.torque_noise)
            t_em_known = max(-T_EM_MAX, min(T_EM_MAX, u[1]))
            if fault is not None:
                seen = fault.apply(t, {"T_em": t_em_known, "T_sen": t_sen, "phi_ro": phi, "omega_ro": omega})
                t_em_known, t_sen, phi, omega = (seen[n] for n in ("T_em", "T_sen", "phi_ro", "omega_ro"))
            bus = rig.recorded.get("vehicle_signals", (0.0, 0.0, 0.0)) if vehicle_signals else (0.0, 0.0, 0.0)
            seen = [t_em_known, t_sen, phi, omega, *bus]
            rig.recorded["observer_inputs"] = tuple(seen)
            observer.set_reals(OBSERVER_INPUTS + VEHICLE_INPUTS, seen)
            observer.step(h)
            f_est, t_f, rig.recorded["nis"] = observer.get("F_r_est", "T_f_est", "nis")
            rig.recorded["fault_code"] = observer.get_integer("fault_code")
            if record:
                rig.recorded["observed"] = dict(zip(record, observer.get(*record)))
            for label, other in others.items():
                other.set_reals(OBSERVER_INPUTS + VEHICLE_INPUTS, seen[:4] + [0.0] * 3 if label in steering_only else seen)
                other.step(h)
                rig.recorded["F_r_est " + label] = other.get("F_r_est")[0]
            yield t, u, y, f_est, t_f, rig, plant
            plant.step(h)
        if final is not None:
            for label, o in {"": observer, **others}.items():
                final[label] = dict(zip(LEARNED, o.get(*LEARNED)))
    finally:
        plant.free()
        observer.free()
        for other in others.values():
            other.free()


RECORDED = ["time", *PLANT_INPUTS, *PLANT_OUTPUTS, "F_r_est", "T_f_est", "a_y", "nis", "fault_code"]


def cosimulate(scenario: Scenario, h=1e-3, duration=None, **kw):
    """The coupled run of `steps`, recorded: a dict of arrays and the wall time."""
    duration = duration or scenario.duration
    n = int(round(duration / h))
    rec = {k: np.zeros(n) for k in RECORDED}
    extra = ["F_r_est " + label for label in kw.get("also") or {}]
    for k in extra:
        rec[k] = np.zeros(n)
    wall = time.perf_counter()
    for k, (t, u, y, f_est, t_f, rig, _) in enumerate(steps(scenario, h, duration, **kw)):
        rec["time"][k] = t
        rec["T_ha"][k], rec["T_em_ref"][k], rec["F_r"][k] = u
        for name in PLANT_OUTPUTS:
            rec[name][k] = y[name]
        rec["F_r_est"][k], rec["T_f_est"][k] = f_est, t_f
        rec["a_y"][k] = rig.recorded.get("a_y", 0.0)
        rec["nis"][k] = rig.recorded["nis"]
        rec["fault_code"][k] = rig.recorded["fault_code"]
        for name in extra:
            rec[name][k] = rig.recorded[name]
    rec["wall_time"] = time.perf_counter() - wall
    return rec


def error_figures(rec, skip=0.2):
    """Kept for callers of the first release: the RMS and maximum error (see figures.py)."""
    import figures
    return figures.error_figures(rec, skip)
