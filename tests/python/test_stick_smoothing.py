"""The estimate smoothed where the rack stick-slips in a car (`stick_smoothing`,
rfo-core/src/smooth.rs): on the worn gear's rack, which stick-slips on the mu 0.3 ramp, the
estimate's rattle above 20 Hz (no car's rack force has it) is taken out and the estimate follows
F_r within the issue's 2 %; on a bench nothing changes, bit for bit. (The stage's laws:
smooth.rs's unit tests.)"""
import math

import numpy as np

import cosim
import run as R
import scenarios as S

OFF = {"stick_smoothing": False}


def coupled(sc, duration=None, **kw):
    """F_r and the estimates with the smoothing (the default) and without it, on the same signals."""
    out = {k: [] for k in ("time", "F_r", "on", "off")}
    for t, u, _, f_est, _, rig, _ in S.steps(sc, duration=duration,
                                             also={"off": dict(kw.get("observer_start") or {}, **OFF)}, **kw):
        out["time"].append(t)
        out["F_r"].append(u[2])
        out["on"].append(f_est)
        out["off"].append(rig.recorded["F_r_est off"])
    return {k: np.array(v) for k, v in out.items()}


def rms_rel(r, name, skip=0.2):
    keep = r["time"] >= skip
    return math.sqrt(np.mean((r[name][keep] - r["F_r"][keep]) ** 2) / np.mean(r["F_r"][keep] ** 2))


def above(error, hz=20.0, h=1e-3):
    """The RMS of the part of `error` above `hz`."""
    spectrum = np.fft.rfft(error)
    f = np.fft.rfftfreq(len(error), h)
    return math.sqrt(2.0 * np.sum(np.abs(spectrum[f >= hz]) ** 2)) / len(error)


def test_the_worn_gears_stick_slip_rattle_is_smoothed_in_the_car():
    # Warm (the gear's bench run, then the 60 s country road, learned values carried over), as
    # the validation's row "plant worn_gear, warm" runs it.
    sc = S.SCENARIOS["ramp_steer_low_mu_80"]
    worn = R.parameter_set("worn_gear", cosim.variable_names("EpsPlant"))
    warm = R.run_warm((sc.name, {"plant_start": worn}, 1e-3, False))
    r = coupled(sc, plant_start=worn, observer_start=warm)
    on, off = rms_rel(r, "on"), rms_rel(r, "off")
    # Measured 2026-12-25: 6.05 % without, 1.77 % with it.
    assert off > 0.04, off
    assert on < 0.02, (on, off)
    keep = r["time"] >= 0.2
    rattle_on, rattle_off = (above(r[k][keep] - r["F_r"][keep]) for k in ("on", "off"))
    # What it takes out is the rattle: most of the error above 20 Hz goes, and what is left of
    # the error below is the same within a newton (the smoothing's lag where it acts).
    assert rattle_on < 0.3 * rattle_off, (rattle_on, rattle_off)
    slow_on, slow_off = (math.sqrt(max(0.0, np.mean((r[k][keep] - r["F_r"][keep]) ** 2) - above(r[k][keep] - r["F_r"][keep]) ** 2))
                         for k in ("on", "off"))
    assert abs(slow_on - slow_off) < 1.0, (slow_on, slow_off)


def test_on_a_bench_the_estimate_is_not_smoothed():
    # The bench's force sweep: the rack nearly still under a force of up to 15 Hz, which a
    # smoothing would lag. No vehicle speed, no smoothing: the same bits as with it off.
    for name in ("bench_force_sweep", "bench_torque_sweep"):
        r = coupled(S.SCENARIOS[name], duration=3.0)
        assert np.array_equal(r["on"], r["off"]), name
