#!/usr/bin/env python3
"""A warm car run on a plant set, taken apart: what the learning drive carried over, the error's
RMS, its spectrum in bands and its course in 2 s segments (with the friction scale and the load
path's share). The measurements of docs/observer.md, "What is left on the worn gear's car".

    .venv/bin/python tools/experiments/worn_car.py                       the worn gear, 70 km/h and weave
    .venv/bin/python tools/experiments/worn_car.py --plant nominal --scenario iso3888_dlc_80
    .venv/bin/python tools/experiments/worn_car.py friction_scale_start=2.0 friction_scale_sd_start=0.001
    .venv/bin/python tools/experiments/worn_car.py --drive learn_speed=0.0025
    EPS_FMU_DIR=/tmp/exp/fmu .venv/bin/python tools/experiments/worn_car.py    another build

key=value: observer start values of the run, over what the drive carried over; --drive
key=value: of the bench run, the drive and the run. Nothing here writes into the docs.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent.parent / "validation"))
import cosim  # noqa: E402
import run as R  # noqa: E402
import scenarios as S  # noqa: E402

BANDS = ((0.0, 0.05), (0.05, 1.0), (1.0, 5.0), (5.0, 20.0), (20.0, 500.0))  # Hz
RECORDED = ("friction_scale", "load_share", "learn_confidence")


def warm_values(plant: dict, start: dict) -> dict:
    """The drive's learned values: the gear's bench run (its inertia and stiffness, the end of
    line), then the car's 60 s learning drive, as run.py's warm cases."""
    bench = S.warm_start(S.SCENARIOS["bench_torque_sweep"], plant_start=plant, observer_start=dict(start))
    car = S.SCENARIOS["car_sine_sweep_70"]
    return S.warm_start(car, plant_start=plant, observer_start={**S.end_of_line(bench), **start})


def run(name: str, plant: dict, start: dict) -> dict:
    rec = {k: [] for k in ("time", "F_r", "F_r_est", "v_r", *RECORDED)}
    for t, u, y, f_est, _, rig, _ in S.steps(S.SCENARIOS[name], plant_start=plant, observer_start=start,
                                              record=RECORDED):
        rec["time"].append(t)
        rec["F_r"].append(u[2])
        rec["F_r_est"].append(f_est)
        rec["v_r"].append(y["v_r"])
        for k in RECORDED:
            rec[k].append(rig.recorded["observed"][k])
    return {k: np.array(v) for k, v in rec.items()}


def report(name: str, r: dict, h: float = 1e-3) -> None:
    t = r["time"]
    m = t >= 0.2
    e, f = (r["F_r_est"] - r["F_r"])[m], r["F_r"][m]
    power = np.abs(np.fft.rfft(e)) ** 2
    freq = np.fft.rfftfreq(len(e), h)
    shares = [power[(freq >= lo) & (freq < hi)].sum() / power.sum() for lo, hi in BANDS]
    print(f"{name}: {100 * np.sqrt(np.mean(e ** 2) / np.mean(f ** 2)):.2f} % of RMS F_r "
          f"({np.sqrt(np.mean(f ** 2)):.0f} N); error power " +
          ", ".join(f"{lo:g}-{hi:g} Hz {100 * s:.0f} %" for (lo, hi), s in zip(BANDS, shares)))
    for a in np.arange(0.0, t[-1], 2.0):
        s = (t >= max(a, 0.2)) & (t < a + 2.0)
        err = r["F_r_est"][s] - r["F_r"][s]
        print(f"  {a:4.0f}-{a + 2:.0f} s: error RMS {np.sqrt(np.mean(err ** 2)):5.1f} N, mean {err.mean():6.1f} N, "
              f"mean |v_r| {1e3 * np.mean(np.abs(r['v_r'][s])):4.1f} mm/s, friction_scale {r['friction_scale'][s][-1]:.4f}, "
              f"load_share {r['load_share'][s].mean():.2f}, learn_confidence {r['learn_confidence'][s][-1]:.3f}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--plant", default="worn_gear", help="plant parameter set (nominal: the defaults)")
    ap.add_argument("--scenario", action="append", help="car scenario (repeatable; default 70 km/h and the weave)")
    ap.add_argument("--drive", action="append", default=[], help="observer start value of every run, key=value")
    ap.add_argument("start", nargs="*", help="observer start values of the scored run, key=value")
    a = ap.parse_args(argv)
    values = lambda pairs: {k: float(v) for k, v in (kv.split("=", 1) for kv in pairs)}  # noqa: E731
    drive, start = values(a.drive), values(a.start)
    plant = {} if a.plant == "nominal" else R.parameter_set(a.plant, cosim.variable_names("EpsPlant"))
    warm = warm_values(plant, drive)
    print("carried over:", ", ".join(f"{k} {v:.5g}" for k, v in warm.items()))
    for name in a.scenario or ["car_sine_sweep_70", "iso13674_weave_100"]:
        report(name, run(name, plant, {**drive, **warm, **start}))
    cosim.cleanup()
    return 0


if __name__ == "__main__":
    sys.exit(main())
