#!/usr/bin/env python3
"""Error budget of the rack force observer on the bench torque sweep (issue 3).

The question: how much of the RMS error of F_r_est on the 4-mass plant can the paper's
algorithm (friction compensation on the rotor speed in front of a constant-disturbance LDO,
sec. 3) remove at all? The coupled run is open loop for the observer (the bench drives the
motor with the sweep, not with the estimate), so a recorded run can be replayed through
variants of the observer. `Replica` is a numpy/scipy implementation of the FMU's sample
loop (scipy's expm and solve_discrete_are, not the FMU's closed forms); the test suite checks
that it reproduces the FMU's F_r_est sample for sample before any variant is trusted.

Variants: the weights, dead zone and omega_96_1m searched by Nelder-Mead; an oracle friction
compensation (the plant's own friction laws at its bodies' true speeds, which no observer has);
a rigid (1-mass) plant; and, beyond the paper, a rate state in the disturbance model
(F_r'' = 0). Prints a table and writes results/error_budget.md.

The extended observer's budget (observer_model 2) is by ablation through the FMUs: each row
switches one effect off (a body's dry friction in plant and observer, the plant's extra bodies,
the sensor effects, each kind of parameter mismatch) on the bench torque sweep and the car at
70 km/h.

  validation/error_budget.py            full sweep (30 s), about 3 minutes
  validation/error_budget.py --quick    6 s of the sweep, no searches
"""
from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import scipy.linalg as sl
import scipy.optimize as so

import cosim
import scenarios as S

ROOT = Path(__file__).resolve().parent.parent
WEIGHTS = ["sigma_w_phi", "sigma_w_omega", "sigma_w_F", "sigma_v_phi", "sigma_v_omega"]
OBSERVER_PARAMETERS = ["m_r", "J_wh", "i_li0", "J_ba", "i_sc", "J_ro", "i_be", "i_pi", "T_c_1m", "T_s_1m",
                       "omega_s_1m", "omega_96_1m", "b_1m", "omega_dz", "T_s", "T_t", "tau_em", *WEIGHTS]
# Dry friction of each plant body (eq. 4, 5): Coulomb, static, Stribeck speed, speed at 96 %.
PLANT_FRICTION = {"rack": ["F_c_r", "F_s_r", "v_s_r", "v_96_r"], "nut": ["T_c_ba", "T_s_ba", "omega_s_ba", "omega_96_ba"],
                  "rotor": ["T_c_ro", "T_s_ro", "omega_s_ro", "omega_96_ro"]}
RECORDED = ["F_r", "F_r_est", "T_em_ref", "T_sen", "phi_ro", "omega_ro", "v_r", "omega_ba"]
PAPER = {"observer_model": 1}  # the budget is the paper's observer's (sec. 3)


def dry_friction(w, coulomb, static, stribeck_speed, speed_96):
    """Eq. 4 without the viscous part; works on arrays."""
    return (coulomb + (static - coulomb) * np.exp(-np.abs(w) / stribeck_speed)) * np.tanh(2.0 * w / speed_96)


def dead_zone(w, width):
    return np.where(w > width, w - width, np.where(w < -width, w + width, 0.0))


def record(model_order=4, duration=30.0):
    """The coupled bench torque sweep (1 ms) with the FMU observer at its defaults; returns the
    recorded signals, the observer's parameters and the plant's friction parameters."""
    rec = {k: [] for k in ["time", *RECORDED]}
    for t, u, y, f_est, _, _, plant in S.steps(S.SCENARIOS["bench_torque_sweep"], duration=duration,
                                               plant_start={"model_order": model_order}, observer_start=PAPER):
        omega_ba = plant.get("omega_ba")[0]
        for k, v in zip(rec, [t, u[2], f_est, u[1], y["T_sen"], y["phi_ro"], y["omega_ro"], y["v_r"], omega_ba]):
            rec[k].append(v)
        if t == 0.0:
            friction = {body: plant.get(*names) for body, names in PLANT_FRICTION.items()}
            i_be, i_sc, t_em_max = plant.get("i_be", "i_sc", "T_em_max")
    obs = cosim.observer(PAPER)
    params = dict(zip(OBSERVER_PARAMETERS, obs.get(*OBSERVER_PARAMETERS)))
    obs.free()
    rec = {k: np.array(v) for k, v in rec.items()}
    rec["T_em_known"] = np.clip(rec["T_em_ref"], -t_em_max, t_em_max)
    rec["oracle_friction"] = (dry_friction(rec["v_r"], *friction["rack"]) / (i_be * i_sc)
                              + dry_friction(rec["omega_ba"], *friction["nut"]) / i_be
                              + dry_friction(rec["omega_ro"], *friction["rotor"]))
    return rec, params


def one_mass(p, rate_state=False):
    """J_1m (eq. 8a), i_APA (eq. 1g) and the zero-order-hold A_d, B_d of the observer's model
    (eq. 13) by scipy's matrix exponential; state [phi, omega, F_r] (and F_r' with the rate state)."""
    i_apa = p["i_be"] * p["i_sc"]
    j = p["m_r"] / i_apa ** 2 + (p["i_li0"] / i_apa) ** 2 * p["J_wh"] + p["J_ro"] + p["J_ba"] / p["i_be"] ** 2
    n = 4 if rate_state else 3
    a = np.zeros((n + 1, n + 1))  # augmented with the input column for the ZOH
    a[0, 1] = 1.0
    a[1, 1] = -p["b_1m"] / j
    a[1, 2] = -1.0 / (i_apa * j)
    if rate_state:
        a[2, 3] = 1.0
    a[1, n] = 1.0 / j
    e = sl.expm(a * p["T_s"])
    return j, i_apa, e[:n, :n], e[:n, n]


@dataclass
class Replica:
    """The observer's sample loop (one sample per 1 ms step): motor path, eq. 7, friction
    compensation, measurement update, time update. `rate_state` adds F_r' as a fourth state."""
    p: dict
    rate_state: bool = False
    sigma_w_rate: float = 0.0

    def matrices(self):
        p = self.p
        _, i_apa, ad, bd = one_mass(p, self.rate_state)
        n = ad.shape[0]
        c = np.eye(2, n)
        q = np.diag([p[w] ** 2 for w in WEIGHTS[:3]] + ([self.sigma_w_rate ** 2] if self.rate_state else []))
        r = np.diag([p["sigma_v_phi"] ** 2, p["sigma_v_omega"] ** 2])
        pr = sl.solve_discrete_are(ad.T, c.T, q, r)
        gain = pr @ c.T @ np.linalg.inv(c @ pr @ c.T + r)
        return ad, bd, c, gain, p["i_pi"] / i_apa

    def friction(self, rec):
        """Paper's compensation: the 1-mass law at the measured speed behind the dead zone."""
        p = self.p
        return dry_friction(dead_zone(rec["omega_ro"], p["omega_dz"]), p["T_c_1m"], p["T_s_1m"], p["omega_s_1m"],
                            p["omega_96_1m"])

    def run(self, rec, friction=None):
        ad, bd, c, gain, ratio = self.matrices()
        friction = self.friction(rec) if friction is None else friction
        motor = motor_torque(rec["T_em_known"], self.p)
        u = motor + ratio * rec["T_sen"] - friction
        y = np.column_stack([rec["phi_ro"], rec["omega_ro"]])
        x = np.zeros(ad.shape[0])
        x[0], x[1] = y[0]
        out = np.empty(len(u))
        for k in range(len(u)):
            x = ad @ (x + gain @ (y[k] - c @ x)) + bd * u[k]
            out[k] = x[2]
        return out


def motor_torque(command, p):
    """The observer's torque path: dead time in whole samples, then the lag's mean over a sample."""
    delay = int(round(p["T_t"] / p["T_s"]))
    delayed = np.concatenate([np.zeros(delay), command[: len(command) - delay]])
    if p["tau_em"] == 0.0:
        return delayed
    decay = math.exp(-p["T_s"] / p["tau_em"])
    mean = p["tau_em"] / p["T_s"] * (1.0 - decay)
    out, torque = np.empty(len(delayed)), 0.0
    for k, d in enumerate(delayed):
        out[k] = d + (torque - d) * mean
        torque = d + (torque - d) * decay
    return out


def rms_rel(rec, est):
    """RMS of est - F_r over RMS F_r, as the validation suite counts it."""
    return S.error_figures({"time": rec["time"], "F_r": rec["F_r"], "F_r_est": est})["rms_rel"]


def search(rec, p, friction=None, tune_compensation=True, rate_state=False, starts=2, evaluations=160):
    """Nelder-Mead over the log weights (and the dead zone and omega_96_1m when the paper's
    compensation is used) from the defaults and from random starts; returns (error, parameters)."""
    names = WEIGHTS + (["omega_dz", "omega_96_1m"] if tune_compensation else []) + (["sigma_w_rate"] if rate_state else [])
    base = dict(p, sigma_w_rate=3.0)

    def error(logs):
        trial = dict(base, **{n: math.exp(v) for n, v in zip(names, logs)})
        try:
            return rms_rel(rec, Replica(trial, rate_state, trial["sigma_w_rate"]).run(rec, friction))
        except (np.linalg.LinAlgError, ValueError):
            return 1.0

    rng = np.random.default_rng(3)
    x0 = np.log([max(base[n], 1e-6) for n in names])
    best = (error(x0), x0)
    for start in range(starts):
        x = x0 if start == 0 else x0 + rng.normal(0.0, 1.5, len(names))
        r = so.minimize(error, x, method="Nelder-Mead", options={"maxfev": evaluations, "xatol": 1e-2, "fatol": 1e-5})
        if r.fun < best[0]:
            best = (float(r.fun), r.x)
    return best[0], {n: math.exp(v) for n, v in zip(names, best[1])}


def budget(duration, searches):
    rows = []
    rec, p = record(4, duration)
    replica = Replica(p)
    rows.append(("paper observer, defaults (the FMU)", "4-mass", rms_rel(rec, rec["F_r_est"]), ""))
    rows.append(("paper observer, defaults (replica)", "4-mass", rms_rel(rec, replica.run(rec)), ""))
    rows.append(("oracle friction compensation, default weights", "4-mass",
                 rms_rel(rec, replica.run(rec, rec["oracle_friction"])), ""))
    rate = Replica(dict(p, sigma_w_F=1e-3), rate_state=True, sigma_w_rate=3.0)
    rows.append(("beyond the paper: rate state, paper compensation", "4-mass", rms_rel(rec, rate.run(rec)),
                 "sigma_w_F 0.001, sigma_w_rate 3"))
    if searches:
        for label, friction, kw in [("paper observer, weights/dead zone/omega_96 searched", None, {}),
                                    ("oracle friction compensation, weights searched", rec["oracle_friction"],
                                     {"tune_compensation": False}),
                                    ("beyond the paper: rate state + oracle compensation, searched",
                                     rec["oracle_friction"], {"tune_compensation": False, "rate_state": True})]:
            err, found = search(rec, p, friction, **kw)
            rows.append((label, "4-mass", err, ", ".join(f"{k} {v:.3g}" for k, v in found.items())))
    rigid, p1 = record(1, duration)
    rows.append(("paper observer, defaults", "1-mass (rigid)", rms_rel(rigid, rigid["F_r_est"]), ""))
    if searches:
        err, found = search(rigid, p1)
        rows.append(("paper observer, weights/dead zone/omega_96 searched", "1-mass (rigid)", err,
                     ", ".join(f"{k} {v:.3g}" for k, v in found.items())))
    return rows


# The extended observer (observer_model 2, the default): a budget by ablation through the FMUs.
# Each row switches one effect off in the plant and, where the observer models it, in the
# observer too, so what it contributed is the difference to the nominal row.
DRY = {"column": ["T_c_sw", "T_s_sw"], "rack": ["F_c_r", "F_s_r"], "nut": ["T_c_ba", "T_s_ba"],
       "rotor": ["T_c_ro", "T_s_ro"]}
OBSERVER_DRY = {"rack": ["F_c_r", "F_s_r"], "nut": ["T_c_ba", "T_s_ba"], "rotor": ["T_c_ro", "T_s_ro"]}
FRICTION_MISMATCH = [k for k in S.MISMATCH if k[:2] in ("T_", "F_", "b_")]


def off(bodies, table):
    return {k: 0.0 for b in bodies for k in table.get(b, [])}


def extended_rows(scenario, duration):
    """(row, RMS error / RMS F_r) of the extended observer with each effect removed."""
    sc = S.SCENARIOS[scenario]
    run = lambda **kw: S.error_figures(S.cosimulate(sc, duration=duration, **kw))["rms_rel"]  # noqa: E731
    rows = [("nominal: 4-mass plant, observer on nominal parameters", run())]
    rows.append(("plant with rigid ball screw and belt (model_order 2), still modelled compliant by the observer",
                 run(plant_start={"model_order": 2})))
    every = list(DRY)
    rows.append(("no dry friction anywhere (plant and observer): the linear estimator's floor",
                 run(plant_start=off(every, DRY), observer_start=off(every, OBSERVER_DRY))))
    for body in ("rack", "nut", "rotor", "column"):
        rows.append((f"without the {body}'s dry friction (plant{' and observer' if body in OBSERVER_DRY else ''})",
                     run(plant_start=off([body], DRY), observer_start=off([body], OBSERVER_DRY))))
    mismatch = S.Realism().observer_start()
    rows.append(("sensors + mismatch (the validation case)", run(realism=S.Realism())))
    rows.append(("sensors only (quantised angle, differentiated speed, torque noise)",
                 run(realism=S.Realism(mismatch=False))))
    rows.append(("mismatch only: inertias 10 %, friction +10 %, damping -10 %", run(observer_start=mismatch)))
    rows.append(("friction and damping mismatch only",
                 run(observer_start={k: v for k, v in mismatch.items() if k in FRICTION_MISMATCH})))
    rows.append(("inertia mismatch only",
                 run(observer_start={k: v for k, v in mismatch.items() if k not in FRICTION_MISMATCH})))
    # Learning the gear (issue 23): the nominal row learns cold with the vehicle bus's signals.
    fixed = {"learn_gear": False}
    rows.append(("learning off (the calibrated friction)", run(observer_start=fixed)))
    rows.append(("steering-only (no vehicle signals), cold", run(vehicle_signals=False)))
    warm = S.warm_start(sc)
    rows.append(("warm: after the 60 s learning drive, with vehicle signals", run(observer_start=warm)))
    rows.append(("warm, steering-only", run(observer_start=S.warm_start(sc, vehicle_signals=False),
                                          vehicle_signals=False)))
    friction = {k: v for k, v in mismatch.items() if k in FRICTION_MISMATCH}
    rows.append(("friction and damping mismatch only, learning off", run(observer_start=dict(friction, **fixed))))
    rows.append(("friction and damping mismatch only, warm",
                 run(observer_start=dict(friction, **S.warm_start(sc, observer_start=friction)))))
    rows.append(("sensors + mismatch, warm", run(realism=S.Realism(), observer_start=S.warm_start(
        sc, realism=S.Realism(), observer_start=mismatch))))
    return rows


def extended_budget(duration_scale=1.0):
    out = []
    for scenario in ("bench_torque_sweep", "car_sine_sweep_70"):
        sc = S.SCENARIOS[scenario]
        d = sc.duration * duration_scale if duration_scale < 1 else sc.duration
        out += [(scenario, row, e) for row, e in extended_rows(scenario, d)]
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="6 s of the sweep and no searches")
    ap.add_argument("--out", type=Path, default=ROOT / "results", help="folder for error_budget.md")
    args = ap.parse_args(argv)
    try:
        rows = budget(6.0 if args.quick else 30.0, searches=not args.quick)
    except cosim.FmuError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    finally:
        cosim.cleanup()
    lines = ["| observer | plant | RMS error / RMS F_r | found |", "|---|---|---|---|"]
    lines += [f"| {a} | {b} | {100 * c:.2f} % | {d} |" for a, b, c, d in rows]
    text = "\n".join(lines)
    print(text)
    try:
        ext = extended_budget(0.2 if args.quick else 1.0)
    finally:
        cosim.cleanup()
    ext_lines = ["| scenario | extended observer (observer_model 2), with | RMS error / RMS F_r |", "|---|---|---|"]
    ext_lines += [f"| {a} | {b} | {100 * c:.2f} % |" for a, b, c in ext]
    ext_text = "\n".join(ext_lines)
    print()
    print(ext_text)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "error_budget.md").write_text(
        "# Error budget, bench torque sweep 0-3 Hz, 1 ms (validation/error_budget.py)\n\n" + text + "\n\n"
        "## The extended observer, by ablation through the FMUs (full-length scenarios)\n\n" + ext_text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
