"""A family of inputs for the plant's accuracy promise: random members, each run against a
tight-tolerance run of the same FMU on the same inputs.

A member (`member(seed)`) is 2 s at 1 ms communication steps of one of six kinds:

* `multi-sine`: sines of random amplitude and frequency on all three inputs;
* `steps`: a step in each input at a random instant;
* `end stop`: a motor torque that drives the rack into the end stop at speed, then lets go;
* `sticking`: inputs too small to overcome friction for long stretches, with short pushes;
* `reversals`: the rack driven to and fro at up to 12 Hz;
* `mixed`: a multi-sine with steps on top;

with a dead time off the 1 ms grid (0.2-2.9 ms), a random motor lag, and one of the packaged
parameter sets. The inputs are held over each step; the reference is RODAS4 at rel_tol 1e-10.
The error is the largest deviation of any output from the reference over that output's range.
`tests/python/test_plant_property.py` runs 50 members in `make test`, `make plant-family` more.
"""
from __future__ import annotations

import math
import sys
import xml.etree.ElementTree as ET

import numpy as np

import cosim

KINDS = ("multi-sine", "steps", "end stop", "sticking", "reversals", "mixed")
SETS = ("nominal", "suv_heavy_rack", "worn_gear")
OUTPUTS = ["phi_sw", "omega_sw", "T_sen", "x_r", "v_r", "phi_ba", "omega_ba", "phi_ro", "omega_ro", "T_em"]
REFERENCE = {"solver": 3, "rel_tol": 1e-10}
H, DURATION = 1e-3, 2.0


def parameter_set(name: str) -> dict:
    """The plant's start values of a packaged parameter set (its SSV file)."""
    if name == "nominal":
        return {}
    path = cosim.package_dir() / "parameter-sets" / name / "EpsPlant.ssv"
    ns = {"ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
    out = {}
    for par in ET.parse(path).getroot().iterfind(".//ssv:Parameter", ns):
        value = list(par)[0]
        if value.tag.endswith("Real"):
            out[par.get("name")] = float(value.get("value"))
    return out


def member(seed: int) -> dict:
    """Member `seed` of the family: kind, parameters and the input function t -> (T_ha, T_em_ref, F_r)."""
    rng = np.random.default_rng([25, seed])
    kind = KINDS[seed % len(KINDS)]
    set_name = SETS[(seed // len(KINDS)) % len(SETS)]
    start = dict(parameter_set(set_name))
    start["T_t"] = round(float(rng.uniform(0.2e-3, 2.9e-3)), 6)
    if abs(start["T_t"] / H - round(start["T_t"] / H)) < 0.05:
        start["T_t"] += 0.3e-3  # off the grid
    start["tau_em"] = round(float(rng.uniform(0.5e-3, 2e-3)), 6)

    def sines(count, amplitude, f_lo, f_hi):
        a = rng.uniform(0.2, 1.0, count) * amplitude / count
        f = np.exp(rng.uniform(math.log(f_lo), math.log(f_hi), count))
        phase = rng.uniform(0, 2 * math.pi, count)
        return lambda t: float(np.sum(a * np.sin(2 * math.pi * f * t + phase)))

    if kind in ("multi-sine", "mixed"):
        ha, em, fr = sines(3, 3.0, 0.3, 5.0), sines(4, 2.5, 0.5, 30.0), sines(4, 1500.0, 0.5, 20.0)
    elif kind == "reversals":
        ha, em, fr = sines(2, 1.0, 0.5, 3.0), sines(3, 2.0, 4.0, 12.0), sines(2, 400.0, 1.0, 8.0)
    elif kind == "sticking":
        ha, em, fr = sines(2, 0.3, 0.2, 2.0), sines(2, 0.05, 0.2, 3.0), sines(2, 60.0, 0.2, 2.0)
    else:
        ha = em = fr = (lambda t: 0.0)
    steps = []
    if kind in ("steps", "mixed"):
        for k, height in enumerate((float(rng.uniform(-3, 3)), float(rng.uniform(-2, 2)), float(rng.uniform(-800, 800)))):
            steps.append((k, round(float(rng.uniform(0.2, 1.6)), 3) + 0.0004, height))
    if kind == "sticking":
        # short pushes between long still stretches
        for k in range(3):
            steps.append((1, round(0.3 + 0.6 * k, 3), 0.6 * (-1) ** k))
            steps.append((1, round(0.32 + 0.6 * k, 3), -0.6 * (-1) ** k))
    push = float(rng.uniform(3.0, 5.0)) * (1 if rng.uniform() > 0.5 else -1)

    def inputs(t):
        u = [ha(t), em(t), fr(t)]
        for k, t_step, height in steps:
            if t >= t_step:
                u[k] += height
        if kind == "end stop":
            # full motor torque until the rack reaches its stop, then nothing (it bounces back)
            u[1] += push if t < 0.6 else 0.0
        return u

    return {"seed": seed, "kind": kind, "set": set_name, "start": start, "inputs": inputs}


def run(m: dict, extra: dict | None = None, duration: float = DURATION, h: float = H) -> np.ndarray:
    """The outputs (rows: communication points after each step of h; columns: OUTPUTS)."""
    p = cosim.plant(dict(m["start"], **(extra or {})))
    rows = []
    try:
        for k in range(int(round(duration / h))):
            p.set_reals(["T_ha", "T_em_ref", "F_r"], m["inputs"](k * h))
            p.step(h)
            rows.append(p.get(*OUTPUTS))
    finally:
        p.free()
    return np.array(rows)


def error(candidate: np.ndarray, reference: np.ndarray) -> tuple[float, str]:
    """The largest deviation of any output over its range in the reference, and which output."""
    worst, name = 0.0, ""
    for j, n in enumerate(OUTPUTS):
        span = np.ptp(reference[:, j])
        if span <= 0:
            continue
        e = float(np.max(np.abs(candidate[:, j] - reference[:, j])) / span)
        if not math.isfinite(e) or e > worst:
            worst, name = (e if math.isfinite(e) else math.inf), n
    return worst, name


# The configurations `python validation/plant_family.py` compares (docs/plant.md's table).
CANDIDATES = {
    "RODAS3, rel_tol 1e-4 (the default until 2026-12-17)": {"solver": 2, "rel_tol": 1e-4},
    "RODAS3, rel_tol 1e-5": {"solver": 2, "rel_tol": 1e-5},
    "RODAS3, rel_tol 1e-6": {"solver": 2, "rel_tol": 1e-6},
    "RODAS4, rel_tol 1e-4": {"solver": 3, "rel_tol": 1e-4},
    "RODAS4, rel_tol 1e-5": {"solver": 3, "rel_tol": 1e-5},
    "RODAS4, rel_tol 1e-6 (the default)": {"solver": 3, "rel_tol": 1e-6},
    **{f"real-time mode, {name} x {n}": {"realtime": True, "realtime_substeps": n, "solver": s}
       for s, name, counts in ((1, "ROS2", (1, 4)), (2, "RODAS3", (1, 4, 8)), (3, "RODAS4", (1, 2, 3, 4, 6)))
       for n in counts},
}


def compare(members: int, candidates: dict = CANDIDATES) -> str:
    """The worst and median error of each candidate over the first `members` members."""
    errors = {k: [] for k in candidates}
    for seed in range(members):
        m = member(seed)
        reference = run(m, REFERENCE)
        for k, extra in candidates.items():
            errors[k].append((*error(run(m, extra), reference), seed))
        print(f"member {seed} ({m['kind']}, {m['set']}) done", file=sys.stderr, flush=True)
    lines = ["| configuration | worst error / range (output, member) | median | members over 1e-3 |", "|---|---|---|---|"]
    for k, e in errors.items():
        worst = max(e)
        lines.append(f"| {k} | {worst[0]:.1e} ({worst[1]}, {worst[2]}) | {np.median([x[0] for x in e]):.1e} | "
                     f"{sum(x[0] > 1e-3 for x in e)} of {members} |")
    return "\n".join(lines)


BEGIN = "<!-- plant family table: generated by make plant-family -->"
END = "<!-- end of plant family table -->"
README_BEGIN = "<!-- plant family worst: generated by make plant-family -->"
README_END = "<!-- end of plant family worst -->"


def promise(members: int) -> tuple[str, float]:
    """The default against the reference on `members` members: a sentence with the worst seen."""
    results = []
    for seed in range(members):
        m = member(seed)
        e, output = error(run(m), run(m, REFERENCE))
        results.append((e, seed, m["kind"], m["set"], output))
        if (seed + 1) % 50 == 0:
            print(f"{seed + 1} of {members} members, worst so far {max(results)[0]:.1e}", file=sys.stderr, flush=True)
    e, seed, kind, set_name, output = max(results)
    over = sum(r[0] >= 1e-3 for r in results)
    return (f"the worst of {members} members of the family was {e:.1e} of {output}'s range (member {seed}: "
            f"{kind}, {set_name}), {over} over 1e-3, median {np.median([r[0] for r in results]):.1e}"), e


def replace_between(path, begin: str, end: str, text: str) -> None:
    s = path.read_text()
    head, rest = s.split(begin, 1)
    _, tail = rest.split(end, 1)
    path.write_text(f"{head}{begin}\n{text}\n{end}{tail}")
    print(f"written into {path}")


if __name__ == "__main__":
    import argparse
    import time
    from pathlib import Path
    ap = argparse.ArgumentParser(description="The default's worst error on the property family, and solver "
                                             "configurations compared on part of it.")
    ap.add_argument("--members", type=int, default=36, help="members for the comparison")
    ap.add_argument("--promise-members", type=int, default=500, help="members for the default's worst error")
    ap.add_argument("--write-docs", action="store_true", help="write docs/plant.md's table and the README's line")
    args = ap.parse_args()
    said, worst = promise(args.promise_members)
    print(f"default: {said}")
    table = compare(args.members)
    print(table)
    if args.write_docs:
        root = Path(__file__).resolve().parent.parent
        day = time.strftime("%Y-%m-%d")
        replace_between(root / "docs" / "plant.md", BEGIN, END, (
            f"The default: {said} (`make plant-family`, {day}).\n\n{table}\n\nEach configuration on the first "
            f"{args.members} members, each output against RODAS4 at rel_tol 1e-10 over its range ({day}). The "
            f"real-time rows are at the family's 1 ms communication step."))
        replace_between(root / "README.md", README_BEGIN, README_END, (
            f"* On a family of random inputs (multi-sines, steps in each input, end-stop hits, long sticking, "
            f"rapid reversals; dead times off the step grid; every parameter set) {said}, at the default "
            f"(RODAS4, `rel_tol` 1e-6) against a rel_tol 1e-10 run (`make plant-family`, {day})."))
