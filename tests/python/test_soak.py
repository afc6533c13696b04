"""Long run: the ISO 13674-1 weave at 100 km/h, 1 ms steps, plant and observer coupled, for
EPS_SOAK_MINUTES simulated minutes (default 60, `make soak`; `make test` runs 4): no NaN, the
energy balance closes at the end as it does after a minute, the estimate stays bounded, no
plausibility check fires, and the process's peak memory stays flat from a third into the run
on, rounded to a whole minute (from the 20th minute in the hour, from the 1st in make test's four)."""
import math
import os
import resource

import scenarios as S

MINUTES = float(os.environ.get("EPS_SOAK_MINUTES", "60"))
DURATION = 60.0 * MINUTES
# The memory's reference sample: a third into the run, on a whole minute.
MEMORY_FROM = 60_000 * max(1, round(MINUTES / 3))


def rss_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def test_long_weave():
    assert MINUTES >= 3, "the memory check compares a third into the run with its end"
    sc = S.SCENARIOS["iso13674_weave_100"]
    last = round(DURATION * 1000) - 1
    checks = {}
    worst_err = 0.0
    for t, u, y, f_est, _, rig, plant in S.steps(sc, duration=DURATION):
        if not all(math.isfinite(v) for v in y.values()) or not math.isfinite(f_est):
            raise AssertionError(f"non-finite value at t = {t}: {y}, {f_est}")
        # A fault-free run: no plausibility check may fire (over an hour the host's clock, a sum
        # of steps, once made one fire; see c_abi_host.rs).
        if rig.recorded["fault_code"] != 0:
            raise AssertionError(f"fault_code {rig.recorded['fault_code']} at t = {t} s on a fault-free run")
        if t > 10.0:
            worst_err = max(worst_err, abs(f_est - u[2]))
        k = round(t * 1000)
        if k in (60_000, MEMORY_FROM, last):
            e, w_in, w_diss = plant.get("E_stored", "W_in", "W_diss")
            checks[k] = (e, w_in, w_diss, rss_mb())
    e0 = 0.0  # the plant starts at rest with relaxed springs
    for k, (e, w_in, w_diss, _) in checks.items():
        turnover = abs(w_in) + w_diss
        # Same tolerance as the short energy test: 1e-3 of the work turned over, after a
        # minute and at the end (no drift beyond what the dissipation explains).
        assert abs((e - e0) - (w_in - w_diss)) < 1e-3 * turnover, (k, e, w_in, w_diss)
    growth = checks[last][3] - checks[MEMORY_FROM][3]
    print(f"soak: {MINUTES:.0f} min simulated, worst |F_r_est - F_r| {worst_err:.0f} N, peak RSS "
          f"{checks[MEMORY_FROM][3]:.1f} MB after {MEMORY_FROM // 60_000} min, {checks[last][3]:.1f} MB at the end")
    assert growth < 2.0, (f"memory grew by {growth:.1f} MB between {MEMORY_FROM // 60_000} and {MINUTES:.0f} "
                          "simulated minutes")
    assert worst_err < 1000.0
