#!/usr/bin/env python3
"""The extended observer's weights by search, replayed through the FMU (issue 11).

The observer is open loop in every scenario (the ECU's assist works on T_sen and the rotor
speed, not on the estimate), so one coupled run per scenario and case records what the
observer sees (T_em, T_sen, phi_ro, omega_ro after the sensor effects) and the true F_r; each
trial replays those signals through a fresh RackForceObserver instance with the trial's
parameters. A replay with the default parameters gives the coupled run's F_r_est bit for bit
(checked before a search starts).

The objective is the worst ratio of a scenario's RMS error to its target (issue 11's targets),
over the nominal and the sensors + mismatch cases: a search for weights that lower every row
at once, not one scenario at the cost of another.

  validation/tuning.py                 record, check the replay, search (about 20 minutes)
  validation/tuning.py --evaluate      the defaults' figures on the replays only
  validation/tuning.py --objective guarded --also sigma_v_stick=2e-4
                                       the nominal cases, no sensors + mismatch case more than
                                       2 % worse than at the start (see the README on why its
                                       result is not the default)
"""
from __future__ import annotations

import argparse
import math
import multiprocessing as mp
import os
import sys
import time
from pathlib import Path

import numpy as np
import scipy.optimize as so

import cosim
import figures as F
import scenarios as S

ROOT = Path(__file__).resolve().parent.parent
# Model 2's weights (log10-searched), with their defaults from the FMU.
WEIGHTS = ["sigma_w_xm", "sigma_w_vm", "sigma_w_xr", "sigma_w_vr", "sigma_w_Fr", "sigma_w_dFr",
           "sigma_v_phi_2", "sigma_v_omega_2"]
# (scenario, realism, target in % of RMS F_r, duration in s): issue 11's targets; the force
# sweep with sensors + mismatch may be 1.2 times its nominal figure (18 % against 15 %).
CASES = [
    ("bench_torque_sweep", False, 1.5, 30.0),
    ("bench_force_sweep", False, 15.0, 30.0),
    ("car_sine_sweep_70", False, 1.5, 30.0),
    ("iso7401_step_80", False, 2.0, 5.0),
    ("iso13674_weave_100", False, 1.0, 15.0),
    ("parking", False, 3.0, 12.0),
    ("bench_torque_sweep", True, 5.0, 30.0),
    ("bench_force_sweep", True, 18.0, 30.0),
    ("car_sine_sweep_70", True, 5.0, 30.0),
    ("iso13674_weave_100", True, 5.0, 15.0),
    ("iso3888_dlc_80", True, 5.0, 7.0),
    ("ramp_steer_low_mu_80", True, 5.0, 8.0),
]
# The same sensor effects with the observer's parameters right ("sensors only"): no target of
# the issue's, but part of the guarded objective, so that a search cannot buy a sensors +
# mismatch figure with an error that only cancels the mismatch's (README, error budget).
SENSORS_ONLY = "sensors"
CASES += [(sc, SENSORS_ONLY, target, d) for sc, real, target, d in CASES if real is True]


def record(scenario: str, realism: bool, duration: float, h=1e-3, plant_start: dict | None = None) -> dict:
    """One coupled run: the observer's inputs, F_r and the coupled F_r_est."""
    sc = S.SCENARIOS[scenario]
    n = int(round(duration / h))
    inputs = np.zeros((n, len(S.OBSERVER_INPUTS + S.VEHICLE_INPUTS)))
    f_r = np.zeros(n)
    f_est = np.zeros(n)
    real = S.Realism(mismatch=realism is True) if realism else None
    for k, (_, u, _, est, _, rig, _) in enumerate(S.steps(sc, h, duration, realism=real, plant_start=plant_start)):
        inputs[k] = rig.recorded["observer_inputs"]
        f_r[k] = u[2]
        f_est[k] = est
    start = real.observer_start() if real else {}
    return {"inputs": inputs, "F_r": f_r, "F_r_est": f_est, "start": start, "h": h, "time": np.arange(n) * h}


def replay(rec: dict, params: dict) -> np.ndarray:
    """F_r_est of a fresh observer with `params` over the recorded inputs (None if the FMU
    refuses the parameters or the estimate stops being finite)."""
    try:
        obs = cosim.observer(dict(rec["start"], **params), name="replay")
    except Exception:
        return None
    out = np.zeros(len(rec["F_r"]))
    try:
        for k, row in enumerate(rec["inputs"]):
            obs.set_reals(S.OBSERVER_INPUTS + S.VEHICLE_INPUTS, row)
            obs.step(rec["h"])
            out[k] = obs.get("F_r_est")[0]
    except Exception:
        return None
    finally:
        obs.free()
    return out


def rms_error(rec: dict, est) -> float:
    """RMS error over RMS F_r after the start-up (figures.py), % (inf for a failed replay)."""
    if est is None:
        return math.inf
    return 100.0 * F.error_figures({"time": rec["time"], "F_r": rec["F_r"], "F_r_est": est})["rms_rel"]


_RECS: list = []  # the recordings, inherited by the pool's forked workers


def _record_case(case):
    sc, real, _, d = case
    return record(sc, real, d)


def _replay_case(task):
    i, params = task
    return rms_error(_RECS[i], replay(_RECS[i], params))


def evaluate(pool, params):
    # the longest replays first, so that the two workers end together
    order = sorted(range(len(_RECS)), key=lambda i: -len(_RECS[i]["F_r"]))
    figs = dict(zip(order, pool.map(_replay_case, [(i, params) for i in order], chunksize=1)))
    return [figs[i] for i in range(len(_RECS))]


# "guarded": a sensors + mismatch or sensors-only figure more than this much worse than the
# start's is penalised.
GUARD = 0.02


def score(figures, which="both", start=None):
    """The worst figure over its target of the nominal cases, of the sensors + mismatch ones,
    or ("both") the sum of the two worst, so that neither group is given up for the other; or
    ("guarded") the nominal cases' worst while no sensors + mismatch or sensors-only figure
    gets more than GUARD worse than at the start (`start`, the figures there), each excess weighed tenfold."""
    def worst(real):
        return max(f / c[2] for f, c in zip(figures, CASES) if c[1] is real)
    if which == "both":
        return worst(False) + worst(True)
    if which == "guarded":
        start = figures if start is None else start
        excess = sum(max(0.0, f / b - 1.0 - GUARD) for f, b, c in zip(figures, start, CASES) if c[1] is not False)
        return worst(False) + 10.0 * excess
    return worst(which == "realism")


def table(rows):
    head = "| scenario | case | target (%) | " + " | ".join(name for name, _ in rows) + " |"
    lines = [head, "|---|---|---|" + "---|" * len(rows)]
    for i, (sc, real, target, _) in enumerate(CASES):
        vals = " | ".join(f"{figs[i]:.2f}" for _, figs in rows)
        case = {False: "nominal", True: "sensors + mismatch", SENSORS_ONLY: "sensors only"}[real]
        lines.append(f"| {sc} | {case} | {target:g} | {vals} |")
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--evaluate", action="store_true", help="the defaults' figures only, no search")
    ap.add_argument("--evaluations", type=int, default=300, help="Nelder-Mead evaluations")
    ap.add_argument("--objective", choices=["both", "nominal", "realism", "guarded"], default="both",
                    help="the cases whose worst figure / target is minimised (guarded: the nominal cases "
                         "while no case with sensor effects gets worse than at the start)")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="worker processes")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="a further observer parameter for every replay (for example adapt_friction=1)")
    ap.add_argument("--also", action="append", default=[], metavar="NAME=START",
                    help="a further parameter to search (log10), from START (for example beta_dFr=1)")
    ap.add_argument("--only", action="append", default=[], metavar="NAME",
                    help="search these parameters only (default: the weights and every --also)")
    args = ap.parse_args(argv)
    fixed = {k: float(v) for k, v in (s.split("=", 1) for s in args.set)}
    also = {k: float(v) for k, v in (s.split("=", 1) for s in args.also)}
    t0 = time.perf_counter()
    with mp.get_context("fork").Pool(args.workers) as pool:
        _RECS[:] = pool.map(_record_case, CASES, chunksize=1)
    print(f"recorded {len(CASES)} runs ({time.perf_counter() - t0:.0f} s)", flush=True)
    check = replay(_RECS[0], {})
    if not np.array_equal(check, _RECS[0]["F_r_est"]):
        print("error: the replay does not reproduce the coupled run's F_r_est", file=sys.stderr)
        return 2
    print(f"replay reproduces the coupled F_r_est bit for bit ({time.perf_counter() - t0:.0f} s)", flush=True)
    md = cosim.Slave(cosim.fmu_path("RackForceObserver"), "defaults")
    names = args.only or [w for w in WEIGHTS if w not in fixed and w not in also] + list(also)
    defaults = {w: float(also.get(w, fixed.get(w, md.variables[w].start))) for w in names}
    md.free()
    pool = mp.get_context("fork").Pool(args.workers)
    base = evaluate(pool, dict(fixed, **{w: defaults[w] for w in also}))
    rows = [("defaults", base)]
    print(f"defaults: worst figure / target {score(base, args.objective, base):.3f} ({args.objective})", flush=True)
    if not args.evaluate:
        x0 = np.log10([defaults[w] for w in names])
        simplex = np.array([x0] + [x0 + 0.3 * np.eye(len(x0))[i] for i in range(len(x0))])
        count = [0]
        best = [score(base, args.objective, base), x0, base]

        def objective(x):
            params = dict(fixed, **{w: 10.0 ** v for w, v in zip(names, x)})
            figs = evaluate(pool, params)
            s = score(figs, args.objective, base)
            count[0] += 1
            if s < best[0]:
                best[:] = [s, x.copy(), figs]
                print(f"  {count[0]:4d}: {s:.3f}  " + " ".join(f"{w}={10 ** v:.3g}" for w, v in zip(names, x)),
                      flush=True)
            return s

        so.minimize(objective, x0, method="Nelder-Mead",
                    options={"maxfev": args.evaluations, "initial_simplex": simplex, "xatol": 0.02, "fatol": 1e-3})
        rows.append(("searched", best[2]))
        print("searched weights: " + ", ".join(f"{w} = {10 ** v:.3g}" for w, v in zip(names, best[1])))
    pool.close()
    print(table(rows))
    print(f"({time.perf_counter() - t0:.0f} s)")
    cosim.cleanup()
    return 0


if __name__ == "__main__":
    sys.exit(main())
