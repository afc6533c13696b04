"""Long run: one simulated hour of the ISO 13674-1 weave at 100 km/h, 1 ms steps, plant and
observer coupled: no NaN, the energy balance closes at the end as it does after a minute, the
estimate stays bounded and the process's memory stays flat."""
import math
import resource

import scenarios as S

HOUR = 3600.0


def rss_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def test_one_hour_of_weave():
    sc = S.SCENARIOS["iso13674_weave_100"]
    checks = {}
    worst_err = 0.0
    for t, u, y, f_est, _, _, plant in S.steps(sc, duration=HOUR):
        if not all(math.isfinite(v) for v in y.values()) or not math.isfinite(f_est):
            raise AssertionError(f"non-finite value at t = {t}: {y}, {f_est}")
        if t > 10.0:
            worst_err = max(worst_err, abs(f_est - u[2]))
        k = round(t * 1000)
        if k in (60_000, 600_000, 3_599_999):
            e, w_in, w_diss = plant.get("E_stored", "W_in", "W_diss")
            checks[k] = (e, w_in, w_diss, rss_mb())
    e0 = 0.0  # the plant starts at rest with relaxed springs
    for k, (e, w_in, w_diss, _) in checks.items():
        turnover = abs(w_in) + w_diss
        # Same tolerance as the short energy test: 1e-3 of the work turned over, after a
        # minute and after an hour (no drift beyond what the dissipation explains).
        assert abs((e - e0) - (w_in - w_diss)) < 1e-3 * turnover, (k, e, w_in, w_diss)
    growth = checks[3_599_999][3] - checks[600_000][3]
    print(f"soak: 1 h simulated, worst |F_r_est - F_r| {worst_err:.0f} N, peak RSS "
          f"{checks[600_000][3]:.1f} MB after 10 min, {checks[3_599_999][3]:.1f} MB after 60 min")
    assert growth < 2.0, f"memory grew by {growth:.1f} MB between 10 and 60 simulated minutes"
    assert worst_err < 1000.0
