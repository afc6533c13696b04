#!/usr/bin/env python3
"""Validation suite: EpsPlant and RackForceObserver coupled by an fmpy master on the manoeuvres
of shared/spec/manoeuvres.md. Writes plots, CSV files and results/summary.md.

Examples:
  validation/run.py all                      every scenario, full length
  validation/run.py bench_torque_sweep --short
  validation/run.py parking --step 0.0005 --out /tmp/results
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

import cosim
import scenarios as S

ROOT = Path(__file__).resolve().parent.parent


def write_csv(path: Path, rec: dict, names: list[str]):
    data = np.column_stack([rec["time"]] + [rec[n] for n in names])
    np.savetxt(path, data, delimiter=",", header=",".join(["time", *names]), comments="", fmt="%.10g")


def plot_time(path: Path, title: str, rec: dict, fig: dict):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    f, ax = plt.subplots(3, 1, figsize=(11, 8), sharex=True)
    t = rec["time"]
    ax[0].plot(t, rec["F_r"] / 1e3, label="F_r (plant)")
    ax[0].plot(t, rec["F_r_est"] / 1e3, "--", label="F_r_est (observer)")
    ax[0].set_ylabel("rack force / kN")
    ax[0].legend(loc="upper right")
    ax[0].set_title(title)
    ax[1].plot(t, rec["F_r_est"] - rec["F_r"], color="C3")
    ax[1].set_ylabel("error / N")
    ax[1].set_title(f"RMS {fig['rms_err']:.1f} N ({100 * fig['rms_rel']:.2f} % of RMS F_r), max {fig['max_err']:.0f} N",
                    fontsize=9)
    ax[2].plot(t, rec["x_r"] * 1e3, label="x_r / mm")
    ax[2].plot(t, rec["T_em_ref"], label="T_em_ref / N m")
    ax[2].plot(t, rec["T_sen"], label="T_sen / N m")
    ax[2].set_xlabel("time / s")
    ax[2].legend(loc="upper right")
    for a in ax:
        a.grid(alpha=0.3)
    f.tight_layout()
    f.savefig(path, dpi=90)
    plt.close(f)


def frequency_response(rec, name, skip=1.0, lo=0.3, hi=15.0, n=80):
    """Transfer estimate |X(f)/F_r(f)| from a sweep: ratio of spectra, median in n bands."""
    m = rec["time"] >= skip
    u, y = rec["F_r"][m], rec[name][m]
    h = rec["time"][1] - rec["time"][0]
    freqs = np.fft.rfftfreq(len(u), h)
    ratio = np.fft.rfft(y) / np.where(np.abs(np.fft.rfft(u)) > 0, np.fft.rfft(u), np.nan)
    bands = np.linspace(lo, hi, n)
    out = []
    for lo, hi in zip(bands[:-1], bands[1:]):
        sel = (freqs >= lo) & (freqs < hi)
        out.append(np.nanmedian(np.abs(ratio[sel])) if sel.any() else np.nan)
    return 0.5 * (bands[:-1] + bands[1:]), np.array(out)


def plot_bode(path: Path, responses: dict):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    f, ax = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    for order, (fr, mag_x, mag_est) in responses.items():
        ax[0].semilogy(fr, mag_x * 1e6, label=f"{order}-mass")
        ax[1].plot(fr, mag_est, label=f"{order}-mass")
    ax[0].set_ylabel("|x_r / F_r| / (um/N)")
    ax[0].set_title("Bench rack-force sweep 0-15 Hz, 750 N: frequency response (seed Fig. 5)")
    ax[1].set_ylabel("|F_r_est / F_r|")
    ax[1].set_xlabel("frequency / Hz")
    for a in ax:
        a.grid(alpha=0.3, which="both")
        a.legend()
    f.tight_layout()
    f.savefig(path, dpi=90)
    plt.close(f)


def run_scenario(sc: S.Scenario, out: Path, h: float, short: bool, realism: bool):
    duration = sc.short_duration if short else sc.duration
    rows = []
    rec = S.cosimulate(sc, h=h, duration=duration)
    fig = S.error_figures(rec)
    write_csv(out / f"{sc.name}_in.csv", rec, S.PLANT_INPUTS)
    write_csv(out / f"{sc.name}_out.csv", rec, [*S.PLANT_OUTPUTS, "F_r_est", "T_f_est"])
    plot_time(out / f"{sc.name}.png", sc.title, rec, fig)
    rows.append((sc.name, "nominal", fig, rec["wall_time"]))
    if sc.name == "bench_force_sweep":
        responses = {}
        for order in (4, 3, 2, 1):
            r = rec if order == 4 else S.cosimulate(sc, h=h, duration=duration, plant_start={"model_order": order})
            fr, mag_x = frequency_response(r, "x_r")
            _, mag_est = frequency_response(r, "F_r_est")
            responses[order] = (fr, mag_x, mag_est)
            if order != 4:
                rows.append((sc.name, f"{order}-mass plant", S.error_figures(r), r["wall_time"]))
        plot_bode(out / f"{sc.name}_bode.png", responses)
    if realism:
        r = S.cosimulate(sc, h=h, duration=duration, realism=S.Realism())
        rows.append((sc.name, "sensors + mismatch", S.error_figures(r), r["wall_time"]))
    return rows


def summary_table(rows, h):
    lines = [
        "| scenario | case | RMS F_r (N) | RMS error (N) | RMS error (%) | max error (N) | max error (% of RMS F_r) | wall time (s) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for name, case, f, wall in rows:
        lines.append(f"| {name} | {case} | {f['rms_F_r']:.0f} | {f['rms_err']:.1f} | {100 * f['rms_rel']:.2f} | "
                     f"{f['max_err']:.0f} | {100 * f['max_rel']:.1f} | {wall:.2f} |")
    lines.append("")
    lines.append(f"Communication step {h * 1e3:g} ms. Errors exclude the first 0.2 s (observer start-up). "
                 "'sensors + mismatch': rotor angle quantised to 0.01 deg and differentiated for the speed, "
                 "torque sensor noise 0.02 N m (seed 7), observer inertias and friction off by 10 %.")
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(
        description="Couple EpsPlant and RackForceObserver on the validation manoeuvres.",
        epilog="Scenarios: " + ", ".join(S.SCENARIOS))
    parser.add_argument("scenario", choices=["all", *S.SCENARIOS], help="scenario to run, or all")
    parser.add_argument("--step", type=float, default=1e-3, help="communication step in s (default 0.001)")
    parser.add_argument("--short", action="store_true", help="short forms of the scenarios (tests)")
    parser.add_argument("--no-realism", action="store_true", help="skip the runs with sensor realism and mismatch")
    parser.add_argument("--fmu-dir", type=Path, default=None, help="folder with EpsPlant.fmu and RackForceObserver.fmu")
    parser.add_argument("--out", type=Path, default=ROOT / "results", help="output folder (default results/)")
    args = parser.parse_args(argv)
    if not (0.0 < args.step <= 0.01):
        parser.error(f"--step {args.step} must be in (0, 0.01] s")
    if args.fmu_dir is not None:
        import os
        os.environ["EPS_FMU_DIR"] = str(args.fmu_dir)
    for model in ("EpsPlant", "RackForceObserver"):
        if not cosim.fmu_path(model).is_file():
            print(f"error: {cosim.fmu_path(model)} not found (build the FMUs with `make fmus`, or pass --fmu-dir)",
                  file=sys.stderr)
            return 1
    args.out.mkdir(parents=True, exist_ok=True)
    names = list(S.SCENARIOS) if args.scenario == "all" else [args.scenario]
    rows = []
    start = time.perf_counter()
    try:
        for name in names:
            print(f"running {name} ...", flush=True)
            rows += run_scenario(S.SCENARIOS[name], args.out, args.step, args.short, not args.no_realism)
    except cosim.FmuError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    finally:
        cosim.cleanup()
    table = summary_table(rows, args.step)
    (args.out / "summary.md").write_text("# Rack force estimation: validation summary\n\n" + table + "\n")
    print()
    print(table)
    print(f"\n{len(names)} scenario(s) in {time.perf_counter() - start:.1f} s; results in {args.out}/ "
          f"(summary.md, *.png, *_in.csv, *_out.csv)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
