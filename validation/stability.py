"""Stability of the assist loop in the car scenarios: the loop gain at an operating point, its
gain and phase margins, two ways.

* `linear_loop`: the linearised chain, computed here from the plant's parameters (read from the
  EpsPlant FMU) and the rig's blocks at the operating point: the 4-mass chain of eq. 2 with the
  friction of a sliding body (its viscous part), the driver robot's PD as spring and damper on
  the steering wheel, the vehicle's rack load as a spring (bounded by two stiffnesses), the
  motor's dead time and lag (eq. 2e), the ECU's filters at their sample period with its hold.
* `measured_loop`: a frequency-response measurement through the plant FMU: the scenario runs to
  the operating point, its state is saved (fmi2GetFMUstate), and two branches run from there,
  with and without a pulse added to the ECU's command; the loop gain is -dC/dU of the branches'
  differences. Valid where the plant is linear around its path (a sliding rack); where the rack
  creeps in the Stribeck range its friction makes the response amplitude-dependent, which
  `measured_loop` detects by a second, smaller pulse.

The loop is broken at the motor torque command: L = -(dT_em_ref / dT_em_ref,in).
"""
from __future__ import annotations

import copy
import math
from dataclasses import dataclass

import numpy as np

import cosim
import scenarios as S

PLANT_PARAMETERS = ["J_sw", "c_sen", "b_sen", "i_pi", "b_sw", "m_r", "J_wh", "i_li0", "i_li2", "b_r", "J_ba", "i_sc",
                    "c_sc", "b_sc", "b_ba", "J_ro", "i_be", "c_be", "b_be", "b_ro", "tau_em", "T_t"]
# Rack-load stiffness bounds for the linear model (N/m at the rack): none (parking torque
# saturated, a free-rolling car) and the vehicle's aligning stiffness near the centre,
# i_li0^2 (n_c + n_p0) C_f ~ 4.5e5 N/m; the margins are checked at both.
LOAD_STIFFNESS = (0.0, 4.5e5)
GAIN_MARGIN_DB = 6.0
PHASE_MARGIN_DEG = 30.0


def plant_parameters(plant_start=None) -> dict:
    p = cosim.plant(plant_start or {}, name="parameters")
    try:
        return dict(zip(PLANT_PARAMETERS, p.get(*PLANT_PARAMETERS)))
    finally:
        p.free()


def plant_response(f, p: dict, x_r=0.0, robot=(60.0, 1.2), load=0.0):
    """Responses of T_sen and omega_ro to the motor torque acting on the rotor (before the
    motor dynamics), of the 4-mass chain linearised at rack position x_r: bodies phi_1, x_2,
    phi_3, phi_4 (eq. 2a-2d), viscous friction of each body, the robot's PD on the steering
    wheel, a load spring on the rack."""
    i_li = p["i_li0"] + p["i_li2"] * x_r ** 2
    m = np.diag([p["J_sw"], p["m_r"] + i_li ** 2 * p["J_wh"], p["J_ba"], p["J_ro"]])
    k, d = np.zeros((4, 4)), np.zeros((4, 4))
    for a, b, alpha_a, alpha_b, c, damping in [(0, 1, 1.0, -p["i_pi"], p["c_sen"], p["b_sen"]),
                                              (2, 1, 1.0 / p["i_sc"], -1.0, p["c_sc"], p["b_sc"]),
                                              (3, 2, 1.0 / p["i_be"], -1.0, p["c_be"], p["b_be"])]:
        alpha = np.zeros(4)
        alpha[a], alpha[b] = alpha_a, alpha_b
        k += c * np.outer(alpha, alpha)
        d += damping * np.outer(alpha, alpha)
    d += np.diag([p["b_sw"], p["b_r"], p["b_ba"], p["b_ro"]])
    k[0, 0] += robot[0]
    d[0, 0] += robot[1]
    k[1, 1] += load
    force = np.array([0.0, 0.0, 0.0, 1.0])
    t_sen, omega = [], []
    for w in 2 * np.pi * np.asarray(f):
        x = np.linalg.solve(-w * w * m + 1j * w * d + k, force)
        t_sen.append(p["c_sen"] * (x[0] - p["i_pi"] * x[1]))
        omega.append(1j * w * x[3])
    return np.array(t_sen), np.array(omega)


@dataclass
class OperatingPoint:
    """What the linear model needs of a scenario at time t: the rig (its ECU state) and the
    plant outputs."""
    scenario: S.Scenario
    time: float
    rig: object
    outputs: dict


def operating_point(scenario: S.Scenario, t_op: float, h=1e-3, plant_start=None) -> OperatingPoint:
    plant = cosim.plant(dict(scenario.plant_start, **(plant_start or {})), name="operating-point")
    rig = scenario.rig(scenario.duration)
    try:
        y = None
        for k in range(int(round(t_op / h))):
            y = dict(zip(S.PLANT_OUTPUTS, plant.get(*S.PLANT_OUTPUTS)))
            plant.set_reals(S.PLANT_INPUTS, list(rig.inputs(k * h, y, h)))
            plant.step(h)
        y = dict(zip(S.PLANT_OUTPUTS, plant.get(*S.PLANT_OUTPUTS)))
    finally:
        plant.free()
    return OperatingPoint(scenario, t_op, rig, y)


def linear_loop(op: OperatingPoint, f, p: dict, load=0.0):
    """Loop gain of the linearised chain at an operating point: L = -(ECU) (hold) (motor) (plant)."""
    ecu, h = op.rig.ecu, op.rig.ecu.ts
    c_tsen, c_omega = ecu.frequency_response(f, ecu.last_compensated, op.rig.speed_kmh)
    t_sen, omega = plant_response(f, p, op.outputs["x_r"], (op.rig.robot.kp, op.rig.robot.kd), load)
    s = 2j * np.pi * np.asarray(f)
    hold = (1.0 - np.exp(-s * h)) / (s * h)
    motor = np.exp(-s * p["T_t"]) / (1.0 + s * p["tau_em"])
    return -(c_tsen * t_sen + c_omega * omega) * hold * motor


def measured_loop(scenario: S.Scenario, t_op: float, h=1e-3, record=4.0, pulse=0.05, plant_start=None):
    """The loop gain measured through the plant FMU at time t_op of the scenario.

    The run goes to t_op; the plant's FMU state and the rig are saved. Branch A runs on from
    there; branch B restarts from the saved state with a pulse of `pulse` N m added to the ECU's
    command over the first step; the loop stays closed in both (the open loop of a rack in the
    Stribeck range can be unstable). With c the ECU's command and u = c + pulse the plant's
    input, the differences of the branches give L = -DFT(dc) / DFT(du) of the linearisation
    along the scenario's path (the scenario's own signals cancel). Returns (f, L) from 1/record
    Hz up to the Nyquist frequency."""
    start = dict(scenario.plant_start, rel_tol=1e-9, **(plant_start or {}))
    plant = cosim.plant(start, name="loop-gain")
    rig = scenario.rig(scenario.duration)
    n = int(round(record / h))
    try:
        for k in range(int(round(t_op / h))):
            y = dict(zip(S.PLANT_OUTPUTS, plant.get(*S.PLANT_OUTPUTS)))
            plant.set_reals(S.PLANT_INPUTS, list(rig.inputs(k * h, y, h)))
            plant.step(h)
        saved_state, saved_rig, saved_time = plant.fmu.getFMUState(), copy.deepcopy(rig), plant.time
        branches = []
        for amplitude in (0.0, pulse):
            plant.fmu.setFMUState(saved_state)
            plant.time = saved_time
            branch = copy.deepcopy(saved_rig)
            branch.injection = lambda t, a=amplitude: a if t < t_op + 0.5 * h else 0.0
            c, u = np.zeros(n), np.zeros(n)
            for k in range(n):
                y = dict(zip(S.PLANT_OUTPUTS, plant.get(*S.PLANT_OUTPUTS)))
                inputs = branch.inputs(t_op + k * h, y, h)
                c[k], u[k] = branch.command, inputs[1]
                plant.set_reals(S.PLANT_INPUTS, list(inputs))
                plant.step(h)
            branches.append((c, u))
        plant.fmu.freeFMUState(saved_state)
    finally:
        plant.free()
    dc = np.fft.rfft(branches[1][0] - branches[0][0])
    du = np.fft.rfft(branches[1][1] - branches[0][1])
    return np.fft.rfftfreq(n, h)[1:], (-dc / du)[1:]


def margins(freqs, loop):
    """Stability margins of a loop gain sampled at `freqs`: the phase margin (deg), the smallest
    over the crossings of |L| = 1, and the gain margin (dB), the smallest over the crossings of
    the phase through -180 deg where |L| < 1 (inf where the band holds none). A crossing of
    -180 deg where |L| > 1 lies in the loop's high-gain range: how far the gain may fall there is
    reported as the gain reduction margin."""
    mag = np.maximum(np.abs(loop), 1e-300)
    phase = np.degrees(np.unwrap(np.angle(loop)))
    pm, f_c, gm, f_180, reduction = math.inf, None, math.inf, None, math.inf
    for k in range(len(freqs) - 1):
        lm0, lm1 = math.log(mag[k]), math.log(mag[k + 1])
        if lm0 * lm1 <= 0 and lm0 != lm1:
            w = lm0 / (lm0 - lm1)
            ph = phase[k] + w * (phase[k + 1] - phase[k])
            margin = 180.0 - abs((ph + 180.0) % 360.0 - 180.0)
            if margin < pm:
                pm, f_c = margin, freqs[k] + w * (freqs[k + 1] - freqs[k])
        a, b = phase[k] + 180.0, phase[k + 1] + 180.0
        for turn in range(-4, 5):
            lo, hi = a + 360.0 * turn, b + 360.0 * turn
            if lo * hi <= 0 and lo != hi:
                w = lo / (lo - hi)
                g = -20.0 * (lm0 + w * (lm1 - lm0)) / math.log(10.0)
                if g > 0:
                    if g < gm:
                        gm, f_180 = g, freqs[k] + w * (freqs[k + 1] - freqs[k])
                else:
                    reduction = min(reduction, -g)
    return {"gain_margin_db": gm, "phase_margin_deg": pm, "f_crossover": f_c, "f_phase_crossover": f_180,
            "gain_reduction_margin_db": reduction}


FREQUENCIES = np.linspace(0.25, 480.0, 1920)


def scenario_margins(scenario: S.Scenario, p: dict | None = None, times=None):
    """The linear model's margins at each operating point of a car scenario, the worse of the two
    load stiffnesses: a list of (t, local gain, margins)."""
    p = p or plant_parameters(scenario.plant_start)
    out = []
    for t_op in times or scenario.operating_points:
        op = operating_point(scenario, t_op)
        worst = None
        for load in LOAD_STIFFNESS:
            m = margins(FREQUENCIES, linear_loop(op, FREQUENCIES, p, load))
            if worst is None or (m["gain_margin_db"], m["phase_margin_deg"]) < (worst["gain_margin_db"], worst["phase_margin_deg"]):
                worst = m
        k = op.rig.ecu.local_gain(op.rig.ecu.last_compensated, op.rig.speed_kmh)
        out.append((t_op, k, worst))
    return out
