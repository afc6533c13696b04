"""Grip from the rack force (issue 28), coupled to the plant on the validation car with its Magic
Formula tyre (not the brush tyre that the observer assumes): the promises of grip_utilisation and
mu_est, each a figure of validation/grip.py. (The laws themselves: rfo-core grip.rs's tests.)"""
import math

import numpy as np
import pytest

import grip as G
import scenarios as S


def run(name, **kw):
    g = G.GRIP_SCENARIOS[name]
    rec = G.run(g, **kw)
    return g, rec, G.grip_figures(g, rec)


def test_a_ramp_steer_warns_well_before_the_front_axle_saturates_and_mu_is_right():
    # Mu 0.6 (measured 2026-12-17: warning 1.6 s before the force peak, 0.19 s after the axle
    # passes 0.8; mu_est P95 error 0.04 once the axle uses half its grip).
    g, rec, fig = run("grip_ramp_mu06")
    assert fig["lead"] is not None and fig["lead"] >= G.LEAD_TARGET, fig
    # Not long before the axle itself is at 0.8 either: a warning, not a guess.
    assert fig["t_warn"] >= fig["t_true"] - 0.1, fig
    assert fig["mu_p95"] <= G.MU_TOLERANCE, fig
    # Nothing is observable before the car steers.
    assert np.all(rec["grip_confidence"][rec["time"] < 0.5] == 0.0)
    # Straight ahead at the start mu_est is its start value.
    assert rec["mu_est"][0] == 1.0


def test_the_front_axle_force_follows_the_truth_in_a_transient():
    # The sine with dwell: yaw accelerations of about 3 rad/s^2 against a_y of 5 m/s^2. F_yf_est
    # is late by the bus (20 ms and the hold) and its filters (about 60 ms); at its best lag it
    # is within 3 % RMS (measured 1.9 % at 82 ms). A yaw term of the wrong sign or size is far off.
    g, rec, fig = run("grip_dwell_mu05")
    assert 0.04 <= fig["f_yf_lag"] <= 0.12, fig
    assert fig["f_yf_rms_error"] <= 0.03, fig


def test_while_the_wheels_turn_fast_the_tyres_damping_is_not_read_as_trail():
    # The sine with dwell turns the wheels at up to 0.4 rad/s: the rolling tyres' damping adds
    # about 30 N m to the aligning moment as the axle saturates. Subtracted (turn_damping),
    # mu_est is within 0.1 of the road once the axle uses half its grip (measured P95 0.044);
    # read as trail, the trail looks long, the utilisation low and mu high (P95 0.196).
    g, rec, fig = run("grip_dwell_mu05")
    assert fig["mu_p95"] <= G.MU_TOLERANCE, fig
    g, rec, fig = run("grip_dwell_mu05", observer_start={"turn_damping": 0.0})
    assert fig["mu_p95"] > 1.5 * G.MU_TOLERANCE, fig


def test_through_the_forces_reversal_mu_est_does_not_fall_below_the_road():
    # The sine with dwell on mu 0.5: from the first saturation on (1 s) mu_est stays within 0.1
    # of the road while the force reverses. Reading the trail while the force falls put it at
    # 0.30 there (measured 2026-12-17, before the unloading gate; 0.46 with it).
    g = G.GRIP_SCENARIOS["grip_dwell_mu05"]
    rec = G.run(g, duration=2.5)
    after = rec["time"] >= 1.0
    assert np.min(rec["mu_est"][after]) > 0.4, np.min(rec["mu_est"][after])


def test_no_warning_in_moderate_manoeuvres_at_mu_1():
    # A ramp to about 3.3 m/s^2 and the ISO 7401 step steer: the estimate stays far below 0.8
    # (measured 0.34 and 0.28), and mu_est does not move off 1.0 by more than 0.1.
    for name in ("grip_moderate_ramp_80", "grip_moderate_step_80"):
        g, rec, fig = run(name)
        assert fig["max_a_y"] < G.MODERATE_A_Y, (name, fig)
        assert fig["warnings"] == 0 and fig["max_est"] < 0.6, (name, fig)
        assert np.max(np.abs(rec["mu_est"] - 1.0)) <= 0.1, name


def test_after_a_mu_jump_mid_corner_mu_est_follows_within_half_a_second():
    g, rec, fig = run("grip_mu_jump")
    assert fig["jump_time"] <= G.JUMP_TARGET, fig
    before = (rec["time"] > 2.5) & (rec["time"] < 4.0)
    assert np.all(np.abs(rec["mu_est"][before] - 1.0) <= 0.1)


def test_mu_est_and_the_trail_scale_carry_over_and_stay_put_straight_ahead():
    # Started from an earlier run's values (mu_start, trail_scale_start), straight ahead at
    # 100 km/h with the bus's noise: nothing observable, both held exactly.
    straight = G.GripScenario("straight", "Straight ahead at 100 km/h", "moderate", 100.0, S.hold_straight, 1.0, 5.0)
    rec = G.run(straight, observer_start={"mu_start": 0.45, "trail_scale_start": 1.2})
    assert np.all(rec["mu_est"] == 0.45) and np.all(rec["trail_scale"] == 1.2)
    assert np.all(rec["grip_confidence"] == 0.0) and np.max(rec["grip_utilisation"]) < 0.1


def test_switched_off_the_grip_outputs_stay_at_their_start():
    g, rec, fig = run("grip_ramp_mu06", duration=4.0, observer_start={"grip_estimation": False})
    assert np.all(rec["grip_utilisation"] == 0.0) and np.all(rec["mu_est"] == 1.0)


def test_the_grip_tables_come_from_these_sources():
    import sources
    recorded = sources.recorded(G.RECORD)
    assert recorded is not None, "docs/data/grip-sources.txt is missing: run `make grip`"
    assert recorded == G.fingerprint(), (
        "the grip table's sources changed since it was written: run `make grip` "
        "(validation/grip.py --population 40 --write-docs) and commit the tables with the change")


def test_the_grip_fingerprint_covers_every_module_grip_py_imports():
    import sources
    local, uncovered = sources.uncovered_imports("grip", G.GRIP_PATTERNS)
    assert local and not uncovered, sorted(uncovered)


@pytest.mark.parametrize("theta", [0.1, 0.4, 0.8])
def test_the_validation_tyre_is_not_the_observers(theta):
    # The Magic Formula tyre's trail against its utilisation is not the brush model's: the
    # estimate is judged on a tyre law it does not contain.
    v = S.SingleTrackVehicle(speed=22.0, tyre="magic_formula")
    f_z = v.front_load()
    alpha_peak = 2.13 / v._mf_b(v.c_f, f_z)
    alpha = theta * alpha_peak
    eta = v.lateral_force(alpha, v.c_f, f_z) / f_z
    rho = v.pneumatic_trail(alpha, f_z) / v.n_p0
    u = (1.0 - eta) ** (1.0 / 3.0)
    brush = 3 * u ** 3 / (1 + u + u * u)
    assert abs(rho - brush) > 0.01 or math.isclose(eta, 1.0), (theta, rho, brush)


@pytest.mark.parametrize("start,named", [({"grip_filter": 1e-4}, "grip_filter"), ({"m_veh": -1.0}, "m_veh"),
                                         ({"mu_start": 0.0}, "mu_start"), ({"grip_delay": 2.0}, "grip_delay")])
def test_a_bad_grip_parameter_is_refused_by_name_and_another_instance_carries_on(start, named):
    import cosim
    log = cosim.MessageLog()
    with pytest.raises(Exception):
        cosim.Slave(cosim.fmu_path("RackForceObserver"), "bad", start, callbacks=log.callbacks).free()
    assert named in log.text(), log.text()
    good = cosim.observer({})
    try:
        good.set_reals(["v_x", "a_y", "omega_z"], [20.0, 3.0, 0.1])
        good.step(1e-3)
        assert good.get("mu_est")[0] == 1.0
    finally:
        good.free()


def test_a_car_that_has_been_at_its_limit_reads_mu_in_a_corner_for_a_tyre_the_brush_misreads():
    # Population sample 18's tyre (shape C 1.37, its trail's zero late: B_t 1.94) reads mu 1.18
    # through the brush's trail curve at 72 % utilisation on mu 1.0 (computed from the two tyre
    # laws). Warm (the learning drive: the trail level known) the mu jump's corner before the
    # jump is read that far off (measured P95 0.23); after the limit drive (a ramp steer past the
    # force's peak on mu 0.45) the tyre's trail at its peak is learned (0.09: half way to the
    # 0.19 that one peak says) and the same corner reads nearly twice as close (0.12).
    kw = G.population_car(18)
    warm = G.warm_start(**kw)
    limit = G.limit_start(warm, **kw)
    assert warm["trail_peak_start"] == 0.0 and limit["trail_peak_start"] > 0.05, limit
    g = G.GRIP_SCENARIOS["grip_mu_jump"]
    before = {}
    for label, start in (("warm", warm), ("limit", limit)):
        rec = G.run(g, duration=g.jump_time, observer_start=start, **kw)
        before[label] = float(np.percentile(G.scored_errors(g, rec), 95))
    assert before["warm"] > 1.5 * G.MU_TOLERANCE and before["limit"] < 0.6 * before["warm"], before
