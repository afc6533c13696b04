"""The observer under sensor faults (validation/faults.py injected between plant and observer):
every fault but the calibration one is flagged within 50 ms, the estimate stays bounded while it
is flagged, the observer is valid again soon after the fault ends, and the fault-free run flags
nothing. Short forms of the bench and car scenarios of `make demo`'s fault table."""
import math
import sys

import numpy as np
import pytest

import cosim
import faults as FAULTS
import figures as F
import scenarios as S

SCENARIOS = ("bench_torque_sweep", "car_sine_sweep_70")
COUNT = len(FAULTS.fault_set(1.0))


def fault_run(name, index):
    sc = S.SCENARIOS[name]
    duration = sc.short_duration
    fault = FAULTS.fault_set(duration)[index] if index is not None else None
    rec = S.cosimulate(sc, duration=duration, realism=S.Realism(mismatch=False), fault=fault)
    return rec, fault


@pytest.mark.parametrize("name", SCENARIOS)
@pytest.mark.parametrize("index", range(COUNT))
def test_each_fault_is_flagged_within_50_ms_bounded_and_recovered_from(name, index):
    rec, fault = fault_run(name, index)
    f = F.fault_figures(rec, fault)
    print(f"{name}, {fault.name}: {f}")
    assert f["false_flags"] == 0, f
    if fault.calibration:
        # A gain error no check can see: never flagged, and it costs little: at most 5 points
        # over the same window of the fault-free run (measured 2026-12-17, short car sweep with
        # learning: 7.4 % against 3.7 %; learning off 3.4 % against 2.0 %).
        assert np.count_nonzero(rec["fault_code"]) == 0
        clean, _ = fault_run(name, None)
        assert f["rms_rel_after"] < F.fault_figures(clean, fault)["rms_rel_after"] + 0.05, f
        return
    assert 0.0 <= f["t_flag"] <= 0.05, f
    t = rec["time"]
    flagged = rec["fault_code"] != 0
    before = (t > 0.2) & (t < fault.start)
    bound = np.max(np.abs(rec["F_r_est"][before]))
    assert np.all(np.abs(rec["F_r_est"][flagged]) <= bound), "the held estimate stays within what it was"
    assert np.all(np.isfinite(rec["F_r_est"]))
    # Valid again within 100 ms of the fault's end (recovery_time 20 ms, settling 20 ms, and the
    # consistency window of 20 samples after a jump).
    assert 0.0 <= f["t_recover"] <= 0.1, f
    # Each episode's bits name a check that belongs to the fault.
    expected = {"stuck": {4, 32}, "spike": {8}, "dropout": {4, 32}, "noise": {16}, "nan": {1}}[fault.kind]
    bits = {b for c in set(rec["fault_code"][flagged].astype(int)) for b in (1, 2, 4, 8, 16, 32, 64) if c & b}
    assert bits & expected, (fault.name, bits)


@pytest.mark.parametrize("name", SCENARIOS)
def test_the_same_runs_without_a_fault_flag_nothing(name):
    rec, _ = fault_run(name, None)
    assert np.count_nonzero(rec["fault_code"]) == 0


def stuck_angle_case(amplitude, fault_detection=True, seconds=5.0):
    """The issue's case: the rotor angle reads 0 while the speed sensor reads a 20 rad/s sine,
    T_em = 0.5 sin, T_sen = amplitude sin (1 Hz, 1 ms). Returns F_r_est over the run."""
    obs = cosim.observer({"fault_detection": fault_detection})
    out = []
    try:
        for k in range(int(seconds / 1e-3)):
            s = math.sin(2 * math.pi * k * 1e-3)
            obs.set_reals(["T_em", "T_sen", "phi_ro", "omega_ro"], [0.5 * s, amplitude * s, 0.0, 20.0 * s])
            obs.step(1e-3)
            out.append(obs.get("F_r_est")[0])
    finally:
        obs.free()
    return np.array(out)


def test_the_stuck_angle_case_is_no_longer_chaotic():
    # Without the checks a one-ulp change of T_sen's amplitude moved F_r_est after 5 s by over
    # a hundred newtons (issue 24: -193.8, -62.1, -204.0 N). With them the fault is flagged at
    # once, the estimate held and decaying: a one-ulp change moves it by less than 1e-6 of its range.
    runs = [stuck_angle_case(a) for a in (1.0, math.nextafter(1.0, 2.0), math.nextafter(1.0, 0.0))]
    span = np.ptp(runs[0])
    print(f"range {span:.3g} N; at 5 s {[r[-1] for r in runs]}")
    assert span > 0.0
    for other in runs[1:]:
        assert np.max(np.abs(other - runs[0])) < 1e-6 * span


@pytest.mark.parametrize("model", [1, 2])
def test_the_innovation_check_is_wired_in_both_observers(model):
    # With the bounds at the defaults the bench run flags nothing; with a bound below its NIS the
    # innovation check fires (fault_code bit 64), and the NIS output is what it judged.
    sc = S.SCENARIOS["bench_torque_sweep"]
    quiet = S.cosimulate(sc, duration=1.0, observer_start={"observer_model": model})
    assert np.count_nonzero(quiet["fault_code"]) == 0 and np.max(quiet["nis"]) > 0.0
    tight = S.cosimulate(sc, duration=1.0, observer_start={"observer_model": model, "nis_max": 0.5 * np.max(quiet["nis"])})
    codes = tight["fault_code"].astype(int)
    assert np.any(codes & 64) and not np.any(codes & ~(64 | 0)), set(codes)
